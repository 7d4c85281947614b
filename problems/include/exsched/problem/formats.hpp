#pragma once
// Readers and writers. Every reader validates and throws InputError with a
// one-line message naming the file, the line (text formats) or the field (JSON).
#include <iosfwd>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "exsched/problem/problem.hpp"
#include "exsched/problem/schedule.hpp"

namespace exsched {

enum class Format { automatic, json, optw, tsptw };
/// "auto", "json", "optw", "tsptw"; throws InputError for anything else.
Format format_from_string(const std::string& s);

/// Reads a problem file. `automatic` picks by content: '{' or '[' -> json,
/// a first line starting with "!!" -> tsptw, otherwise optw. `optw_decimals`
/// is passed to read_optw (-1: detect), to override the OPTW rounding.
Problem read_problem(const std::string& path, Format format = Format::automatic, int optw_decimals = -1);

/// `source` names the input in error messages ("file.json").
Problem read_json_problem(std::istream& in, const std::string& source);
/// KU Leuven OPTW format (see ../shared/instances/optw/README.md). `decimals`
/// is the rounding-down of travel times: 1 for Solomon files, 2 for Cordeau;
/// -1 picks it from the file: 1 when the header's type code k is 4 (Solomon's
/// VRPTW, "4 v 100 1"), else 2 (Cordeau's sets, "5 3 48 4"); see docs/formats.md.
Problem read_optw(std::istream& in, const std::string& source, int decimals = -1);
/// TSPTW Dumas format: "!! name ..." header, Solomon-like rows (row 1 depot),
/// "999" ends the list; Euclidean travel rounded down to integers.
Problem read_tsptw(std::istream& in, const std::string& source);

/// Native JSON (format "exsched-problem", version 1), documented in docs/formats.md.
nlohmann::ordered_json problem_to_json(const Problem& p);
Problem problem_from_json(const nlohmann::json& j, const std::string& source);

/// Schedules refer to visits by name: {"routes": [[{"visit": "T12", "start": 0}, ...]]}.
nlohmann::ordered_json schedule_to_json(const Problem& p, const Schedule& s);
/// Throws InputError naming the field (unknown visit name, bad number ...).
Schedule schedule_from_json(const Problem& p, const nlohmann::json& j, const std::string& source);

/// The path of member `key` inside `path`, as error messages write it:
/// "visits[2]" + "reward" -> "visits[2].reward"; a key that is not a plain name
/// (letters, digits, '_' and '-') is written in JSON quotes: `params["a b"]`.
std::string json_field_path(const std::string& path, std::string_view key);

/// Parses a whole JSON file; throws InputError "file: line L column C: ..." on syntax errors.
nlohmann::json read_json_file(const std::string& path);
/// Writes `content` to `path` through a temporary file in the same folder and a
/// rename, so that a reader never sees a half-written file. Throws InputError.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace exsched
