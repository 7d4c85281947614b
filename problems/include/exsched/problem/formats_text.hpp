#pragma once
// The readers of formats.hpp on a file's content already in memory (the
// fuzz targets, tests/fuzz/): the same checks and the same one-line
// InputError messages, with `source` in place of the file name.
#include <string>

#include <nlohmann/json.hpp>

#include "exsched/problem/formats.hpp"

namespace exsched {

/// read_problem on `text`.
Problem parse_problem_text(const std::string& text, const std::string& source, Format format = Format::automatic,
                           int optw_decimals = -1);
/// read_json_file on `text`.
nlohmann::json parse_json_text(const std::string& text, const std::string& source);

}  // namespace exsched
