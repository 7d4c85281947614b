// Every file of tests/data/bad/ is rejected with its specific one-line message,
// both by read_problem() and by `exsched info FILE` (exit code 2, one line on
// stderr). The table must cover the whole folder except the results files
// (*.jsonl), which tests/bench/bad_results_test.cpp covers.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <set>
#include <sstream>

#include "exsched/problem/formats.hpp"
#include "test_support.hpp"

namespace exsched {
namespace {

namespace fs = std::filesystem;

struct BadInput {
  const char* file;
  const char* message;  // what follows "<path>: " in the error
};

// clang-format off
const BadInput kBadInputs[] = {
  {"empty.txt", "empty file"},
  {"whitespace_only.json", "empty file"},
  {"json_syntax_error.json", "line 4 column 8: syntax error while parsing object - unexpected string literal; expected '}'"},
  {"json_not_an_object.json", "expected a JSON object, got array"},
  {"json_wrong_format.json", "format: expected \"exsched-problem\", got \"exsched-solution\""},
  {"json_wrong_version.json", "version: unsupported version 2 (this build reads version 1)"},
  {"json_unknown_field.json", "visits[2].rewrd: unknown field"},
  {"json_missing_field.json", "robots[0].start: missing required field"},
  {"json_wrong_type.json", "visits[1].duration: expected a number, got string"},
  {"json_null_number.json", "robots[0].interval[1]: expected a number, got null"},
  {"json_number_overflow.json", "a number is out of range (beyond about 1.8e308)"},
  {"json_duplicate_key.json", "visits[0].reward: duplicate key"},
  {"json_unknown_site.json", "visits[0].to: unknown site \"L9\""},
  {"json_duplicate_site.json", "sites[1].name: duplicate site name \"L1\""},
  {"json_unknown_travel_kind.json", "travel.kind: unknown travel kind \"manhattan\" (expected matrix, euclidean or graph)"},
  {"json_short_matrix.json", "travel.matrix[1]: has 1 entries but there are 2 sites"},
  {"json_non_square_matrix.json", "travel.matrix: has 3 rows but there are 2 sites"},
  {"json_negative_travel.json", "travel.edges[0].time: must be >= 0, got -3"},
  {"json_bad_piecewise.json", "visits[0].reward.piecewise[2]: breakpoint times must increase strictly"},
  {"json_unknown_objective.json", "objectives[0].kind: unknown objective kind \"prize\" (expected required_reward, required_start_sum, optional_reward, total_reward or travel_time)"},
  {"json_window_reversed.json", "visits[1].window: close 10 < open 20"},
  {"json_negative_duration.json", "visits[0].duration: must be finite and >= 0"},
  {"json_impossible_required.json", "visits[1].window: impossible: required visit 'b' cannot be done inside the interval of operation"},
  {"json_duplicate_visit.json", "visits[2].name: duplicate name 'a'"},
  {"json_interval_too_short.json", "robots[0].interval: too short to travel from start to end"},
  {"optw_bad_header.txt", "line 1: OPTW header must be 'k v N t' (4 numbers), got 3 tokens"},
  {"optw_truncated.txt", "line 4: vertex 1: 9 tokens, but a = 1 announces 10 (i x y d S f a, a codes, O C)"},
  {"optw_short_line.txt", "line 4: vertex line has 7 tokens, needs at least 9 (i x y d S f a ... O C)"},
  {"optw_non_numeric.txt", "line 5: d (token 4): not a number: \"9O.00\""},
  {"optw_vertex_order.txt", "line 4: vertex number 2, expected 1 (vertices are numbered 0..N in order)"},
  {"optw_window_reversed.txt", "line 5: vertex 2: closing time C = 10 < opening time O = 50"},
  {"optw_n_mismatch.txt", "line 7: end of file: missing vertex 3 (the header announces N = 3 customers, so 4 vertex lines)"},
  {"optw_extra_vertex.txt", "line 6: unexpected line after the last vertex (the header announces N = 2 customers)"},
  {"tsptw_no_terminator.tsptw", "line 8: end of file before the '999' line that ends the customer list"},
  {"tsptw_bad_row.tsptw", "line 6: customer row has 6 tokens, needs 7 (CUST NO. XCOORD. YCOORD. DEMAND READY TIME DUE DATE SERVICE TIME)"},
  {"tsptw_numbering.tsptw", "line 7: customer number 4, expected 3 (rows are numbered 1, 2, ... with the depot first)"},
  {"tsptw_non_numeric.tsptw", "line 7: READY TIME (token 5): not a number: \"1O.00\""},
  {"tsptw_due_before_ready.tsptw", "line 7: customer 3: DUE DATE 5 < READY TIME 10"},
  {"tsptw_impossible.tsptw", "line 6: customer 2 cannot be served within the depot's interval [0, 100] (window [0, 20], travel from the depot 50)"},
};
// clang-format on

// Names the parameter in test listings (gtest would print its bytes).
void PrintTo(const BadInput& b, std::ostream* os) { *os << b.file; }

std::string bad_path(const char* file) {
  return testing::source_path("tests/data/bad/" + std::string(file)).string();
}

std::string expected_message(const BadInput& b) { return bad_path(b.file) + ": " + b.message; }

class BadInputs : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputs, LibraryMessage) {
  const BadInput& b = GetParam();
  std::string msg = "(no error)";
  try {
    read_problem(bad_path(b.file));
  } catch (const InputError& e) {
    msg = e.what();
  }
  EXPECT_EQ(msg, expected_message(b));  // names the file, then the line or field
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "not one line";
}

struct CliRun {
  int exit_code = -1;
  std::string err;
};

CliRun run_cli(const std::string& args) {
  // Appended, not '+'-chained: GCC 12 misreports that at -O3 (-Wrestrict).
  std::string name = "exsched-bad-inputs-";
  name += std::to_string(::getpid());
  name += ".err";
  const fs::path err = fs::temp_directory_path() / name;
  const std::string cmd = "'" + testing::cli_path() + "' " + args + " >/dev/null 2>'" + err.string() + "'";
  const int st = std::system(cmd.c_str());
  CliRun r;
  r.exit_code = st != -1 && WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  fs::remove(err);
  return r;
}

// True when the CLI in EXSCHED_CLI (set by ctest) has an `info` subcommand.
bool cli_has_info() {
  static const bool has = run_cli("info --help").exit_code == 0;
  return has;
}

TEST_P(BadInputs, CliExitsTwoWithOneLine) {
  if (!cli_has_info())
    GTEST_SKIP() << "skipped: '" << testing::cli_path()
                 << " info --help' fails (run through ctest, which sets EXSCHED_CLI, with `info` built)";
  const BadInput& b = GetParam();
  const std::string path = bad_path(b.file);
  ASSERT_EQ(path.find('\''), std::string::npos);
  const CliRun r = run_cli("info '" + path + "'");
  EXPECT_EQ(r.exit_code, 2);
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.back(), '\n');
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "stderr is not one line:\n" << r.err;
  EXPECT_NE(r.err.find(expected_message(b)), std::string::npos) << r.err;
}

std::string test_name(const ::testing::TestParamInfo<BadInput>& info) {
  std::string n = info.param.file;
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Files, BadInputs, ::testing::ValuesIn(kBadInputs), test_name);

TEST(BadInputsTable, CoversTheWholeFolder) {
  std::set<std::string> listed;
  for (const BadInput& b : kBadInputs) EXPECT_TRUE(listed.insert(b.file).second) << "twice: " << b.file;
  std::set<std::string> present;
  for (const auto& e : fs::directory_iterator(testing::source_path("tests/data/bad"))) {
    // door-model files: tests/office/truths_test.cpp; results files: tests/bench/bad_results_test.cpp
    const std::string f = e.path().filename().string();
    if (!f.starts_with("door_model_") && e.path().extension() != ".jsonl") present.insert(f);
  }
  EXPECT_EQ(listed, present);
  EXPECT_GE(present.size(), 15u);
}

}  // namespace
}  // namespace exsched
