#pragma once
// The door-model file of `--door-model FILE` (docs/formats.md): a
// piecewise-linear open probability over the interval for every door of the
// building, as a Truth of form piecewise.
#include <istream>
#include <string>

#include "exsched/problem/office/building.hpp"
#include "exsched/problem/office/door_model.hpp"

namespace exsched::office {

/// Parses a door-model file for the doors of `b` over minutes [0, length].
/// InputError "source: line L: message" (one line) for any malformed line, an
/// unknown or repeated door, or a door left without a curve.
Truth parse_door_model(std::istream& in, const std::string& source, const Building& b, Time length);
/// parse_door_model() of the file at `path` (InputError when it cannot be read).
Truth read_door_model(const std::string& path, const Building& b, Time length);

}  // namespace exsched::office
