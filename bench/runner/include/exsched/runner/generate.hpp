#pragma once
// The generator families a suite can name, with their parameter tables.
// Parameter names and ranges mirror `exsched generate` (dashes become
// underscores: --window-width -> window_width).
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "exsched/problem/problem.hpp"

namespace exsched::runner {

/// Known generator names, in a fixed order.
const std::vector<std::string>& generator_names();

/// Throws InputError "<where>.<key>: ..." unless `key` is a parameter of
/// `generator` and `value` has its type and range.
void validate_generator_param(const std::string& generator, const std::string& key,
                              const nlohmann::json& value, const std::string& where);

/// One concrete point of a grid: (key, scalar value) pairs, keys sorted.
using GridPoint = std::vector<std::pair<std::string, nlohmann::json>>;

/// Runs the generator in-process. Same arguments -> identical Problem.
/// Not for generators that make one instance per gap (generate_gaps).
Problem generate(const std::string& generator, const GridPoint& params, std::uint64_t seed);

/// "office-gaps": a (grid point, seed) is an office interval (the `office`
/// generator's parameters), and each of its non-empty gaps is an instance.
bool one_instance_per_gap(const std::string& generator);

struct GeneratedGap {
  std::size_t gap = 0;  // index among all the interval's gaps (empty ones included)
  Problem problem;      // the gap as interval_gaps() forms it: optional visits only
};
/// The non-empty gaps of the interval, in time order, each built by
/// interval_gaps() (solvers/pipeline/gaps.hpp) exactly as the pipeline forms
/// them, with only the requests marked used. Throws InputError when the
/// interval's requests cannot be scheduled.
std::vector<GeneratedGap> generate_gaps(const std::string& generator, const GridPoint& params, std::uint64_t seed);

/// "visits=50,window_width=100,seed=3" (the instance id within the family).
std::string grid_point_id(const GridPoint& params, std::uint64_t seed);

}  // namespace exsched::runner
