// Every results file of tests/data/bad/ (*.jsonl: fuzz findings of the
// results reader, docs/reliability.md) is rejected with its one-line
// message, by the library (what `bench report` computes) and by `exsched
// bench report FILE` (exit 2, one line on stderr, never "internal error").
#include <gtest/gtest.h>

#include <set>

#include "bench_util.hpp"
#include "exsched/problem/types.hpp"
#include "exsched/runner/jsonl.hpp"
#include "exsched/runner/report.hpp"

namespace exsched::bench_test {
namespace {

struct BadResults {
  const char* file;
  const char* message;  // what follows "<path>: "
};

// clang-format off
const BadResults kBadResults[] = {
  {"results_check_valid_number.jsonl", "line 1: a field has the wrong type ([json.exception.type_error.302] type must be boolean, but is number)"},
  {"results_format_number.jsonl", "line 1: not an exsched-bench-result record"},
  {"results_job_number.jsonl", "line 1: job: expected a string (the job id)"},
};
// clang-format on

void PrintTo(const BadResults& b, std::ostream* os) { *os << b.file; }

std::string bad_path(const char* file) { return exsched::testing::source_path("tests/data/bad/" + std::string(file)).string(); }

class BadResultsFiles : public ::testing::TestWithParam<BadResults> {};

TEST_P(BadResultsFiles, LibraryMessage) {
  const std::string path = bad_path(GetParam().file);
  std::string msg = "(no error)";
  try {
    const runner::RecordSet set = runner::report_records(runner::read_jsonl(path, [](const std::string&) {}), path);
    (void)runner::summarize(set, 1.0);
    for (const auto& v : runner::view_names()) {
      if (v == "families") continue;
      runner::ViewOptions o;
      o.view = v;
      (void)runner::make_view(set, o);
    }
  } catch (const InputError& e) {
    msg = e.what();
  }
  EXPECT_EQ(msg, path + ": " + GetParam().message);
}

TEST_P(BadResultsFiles, ReportExitsTwoWithOneLine) {
  Scratch tmp;
  const std::string path = bad_path(GetParam().file);
  const Ran r = cli({"bench", "report", path}, tmp.path());
  EXPECT_EQ(r.code, 2) << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line:\n" << r.err;
  EXPECT_NE(r.err.find(path + ": " + GetParam().message), std::string::npos) << r.err;
}

std::string test_name(const ::testing::TestParamInfo<BadResults>& info) {
  std::string n = info.param.file;
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Files, BadResultsFiles, ::testing::ValuesIn(kBadResults), test_name);

TEST(BadResultsTable, CoversEveryResultsFileOfTheFolder) {
  std::set<std::string> listed, present;
  for (const BadResults& b : kBadResults) EXPECT_TRUE(listed.insert(b.file).second) << "twice: " << b.file;
  for (const auto& e : fs::directory_iterator(exsched::testing::source_path("tests/data/bad")))
    if (e.path().extension() == ".jsonl") present.insert(e.path().filename().string());
  EXPECT_EQ(listed, present);
}

}  // namespace
}  // namespace exsched::bench_test
