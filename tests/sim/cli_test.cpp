// `exsched simulate` on the command line: a small run writes the documented
// lines; bad arguments are one line on stderr and exit code 2, with no file.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;

struct Ran {
  int code = -1;
  std::string err;
};

fs::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path d = fs::temp_directory_path() /
               ("exsched-sim-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs the CLI with `args` (shell words, no quoting needed here); stderr to a file.
Ran run(const fs::path& dir, const std::string& args) {
  const fs::path err = dir / "stderr.txt";
  const std::string cmd = exsched::testing::cli_path() + " simulate " + args + " >" +
                          (dir / "stdout.txt").string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  Ran r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = read_text(err);
  return r;
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n' ? 1 : 0;
  return n;
}

TEST(SimulateCli, SmallRunWritesOneLinePerTrialAlgorithmInterval) {
  const fs::path d = scratch();
  const fs::path out = d / "sim.jsonl";
  const Ran r = run(d,
                    "--algorithms informed,none --trials 2 --intervals 3 --test-every 3 --test-requests 50 "
                    "--threads 2 --seed 5 --quiet -o " +
                        out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("schedules rejected by the checker: 0"), std::string::npos) << r.err;
  std::ifstream in(out);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j.at("schema"), "exsched-simulate/1");
    EXPECT_EQ(j.at("seed"), 5);
    EXPECT_EQ(j.at("trial"), n / 6);
    EXPECT_EQ(j.at("algorithm"), (n / 3) % 2 == 0 ? "informed" : "none");
    EXPECT_EQ(j.at("interval"), n % 3 + 1);
    EXPECT_EQ(j.at("rejected"), false);
    EXPECT_EQ(j.at("success_rate").is_null(), n % 3 != 2);
    EXPECT_EQ(j.at("door_observations").is_null(), n % 3 != 2);
    if (n % 3 == 2) {
      EXPECT_EQ(j.at("door_observations").size(), 203U);
    }
    ++n;
  }
  EXPECT_EQ(n, 2 * 2 * 3);
  // The same command gives the same bytes with one thread.
  const fs::path again = d / "again.jsonl";
  ASSERT_EQ(run(d,
                "--algorithms informed,none --trials 2 --intervals 3 --test-every 3 --test-requests 50 "
                "--threads 1 --seed 5 --quiet -o " +
                    again.string())
                .code,
            0);
  EXPECT_EQ(read_text(out), read_text(again));
  fs::remove_all(d);
}

TEST(SimulateCli, BadArgumentsAreOneLineAndExitTwo) {
  const fs::path d = scratch();
  const fs::path out = d / "never.jsonl";
  const std::string o = " -o " + out.string();
  struct Case {
    std::string args, needle;
  };
  const Case cases[] = {
      {"--algorithms informed,bogus" + o, "unknown algorithm 'bogus'"},
      {"--trials 0" + o, "--trials"},
      {"--intervals -3" + o, "--intervals"},
      {"--threads 0" + o, "--threads"},
      {"--test-every 0" + o, "--test-every"},
      {"--trials many" + o, "--trials"},
      {"--algorithms none,none" + o, "given twice"},
      {"--trials 1", "--output"},
      {"--trials 1 --intervals 1 --algorithms none -o " + (d / "no-such-dir" / "x.jsonl").string(),
       "x.jsonl"},
      {"--learner svm" + o, "--learner: unknown learner 'svm'"},
      {"--truth flat" + o, "--truth: unknown truth 'flat'"},
      {"--door-model " + exsched::testing::source_path("tests/data/bad/door_model_duplicate_door.txt").string() + o,
       "door_model_duplicate_door.txt: line 4: door D7-01 given twice (first on line 3)"},
      {"--door-model /no/such/file.txt" + o, "/no/such/file.txt: cannot open"},
  };
  for (const Case& c : cases) {
    const Ran r = run(d, c.args);
    EXPECT_EQ(r.code, 2) << c.args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << c.args << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
  // No temporary file is left behind by the failed write either.
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_TRUE(e.path().filename() == "stderr.txt" || e.path().filename() == "stdout.txt") << e.path();
  fs::remove_all(d);
}

}  // namespace
