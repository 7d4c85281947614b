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
    EXPECT_EQ(j.at("minute_observations").is_null(), n % 3 != 2);
    EXPECT_EQ(j.at("robots"), 1);
    if (n % 3 == 2) {
      EXPECT_EQ(j.at("door_observations").size(), 203U);
      // Both views count every stored observation once.
      int by_door = 0, by_minute = 0;
      for (const auto& x : j.at("door_observations")) by_door += x.get<int>();
      for (const auto& x : j.at("minute_observations")) by_minute += x.get<int>();
      EXPECT_EQ(j.at("minute_observations").size(), 30U);
      EXPECT_EQ(by_minute, by_door);
      EXPECT_EQ(static_cast<std::size_t>(by_door), j.at("observations").get<std::size_t>());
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
      {"--robots 0" + o, "--robots: must be in 1..64"},
      {"--robots 65" + o, "--robots: must be in 1..64"},
      {"--opt reward-at-start" + o, "--opt: expected KEY=VALUE"},
      {"--opt no-such-option=1" + o, "no algorithm's backend has the option 'no-such-option'"},
      {"--algorithms informed --opt reward-at-start=maybe" + o, "reward-at-start"},
      {"--request-timing ipopt --opt request-timing=earliest" + o, "give one of them"},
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

// Runs scripts/SCRIPT from the source tree with this build's exsched, the
// environment ENV and OUT=d, its output in d/log.txt; true when it exits 0.
bool run_script(const std::string& script, const std::string& env, const fs::path& d) {
  const std::string cmd = "cd " + exsched::testing::source_path(".").string() +
                          " && EXSCHED_CLI=" + exsched::testing::cli_path() + " " + env + " OUT=" + d.string() +
                          " ./scripts/" + script + " >" + (d / "log.txt").string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

TEST(SimulateCli, TeamScriptWritesTheTableAndFigures) {
  // scripts/team-simulation.sh end to end on a tiny protocol: one run per team
  // size and one with the --opt variant, then scripts/team_figures.py.
  const fs::path d = scratch();
  ASSERT_TRUE(run_script("team-simulation.sh",
                         "ROBOTS='1 2' ALGORITHMS=informed,none TRIALS=2 INTERVALS=4 VARIANT_TRIALS=1 THREADS=1", d))
      << read_text(d / "log.txt");
  for (const char* f : {"m1.jsonl.gz", "m2.jsonl.gz", "m1-retime-ipopt.jsonl.gz", "m2-retime-ipopt.jsonl.gz",
                        "run.json", "team.csv", "team_error.png", "team_success.png", "team_minutes.png"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  const std::string readme = read_text(d / "README.md");
  for (const char* row : {"| 1 | informed | 2 |", "| 2 | informed | 2 |", "| 1 | none | 2 |", "| 2 | none | 2 |",
                          "| 1 | informed, retime=ipopt | 1 |", "| 2 | informed, retime=ipopt | 1 |"})
    EXPECT_NE(readme.find(row), std::string::npos) << row << "\n" << readme;
  EXPECT_NE(readme.find("solves without a schedule: **0**"), std::string::npos) << readme;
  fs::remove_all(d);
}

TEST(SimulateCli, PaperScriptWritesEveryFigureAndTable) {
  // scripts/reproduce-paper.sh end to end on a tiny protocol: the paper's
  // runs, the learner runs and the request-timing runs, each with its figures.
  const fs::path d = scratch();
  ASSERT_TRUE(run_script("reproduce-paper.sh", "ALGORITHMS=informed,none TRIALS=2 INTERVALS=10 LEARNER_TRIALS=1 THREADS=1",
                         d))
      << read_text(d / "log.txt");
  for (const char* f : {"simulation.jsonl.gz", "run.json", "fig6.png", "fig7.png", "fig8.png", "README.md",
                        "learners/run.json", "learners/learners.csv", "learners/learners_error.png",
                        "learners/gaussian-eq3.jsonl.gz", "learners/spline-two-bump.jsonl.gz",
                        "request-timing/run.json", "request-timing/earliest.jsonl.gz",
                        "request-timing/ipopt.jsonl.gz", "request-timing/request_timing.png",
                        "request-timing/request_timing.csv"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  const std::string learners = read_text(d / "learners" / "README.md");
  EXPECT_NE(learners.find("| eq3 | gaussian | informed | 1 |"), std::string::npos) << learners;
  EXPECT_NE(learners.find("What Eq. 3's family can reach"), std::string::npos) << learners;
  EXPECT_NE(learners.find("schedules rejected by the checker: **0**"), std::string::npos) << learners;
  const std::string timing = read_text(d / "request-timing" / "README.md");
  EXPECT_NE(timing.find("**informed**"), std::string::npos) << timing;
  EXPECT_NE(timing.find("**none**"), std::string::npos) << timing;
  EXPECT_NE(timing.find("| achieved success per delivery |"), std::string::npos) << timing;
  EXPECT_NE(timing.find("schedules rejected by the checker or missing: **0**"), std::string::npos) << timing;
  EXPECT_NE(timing.find("--request-timing ipopt --trials 2"), std::string::npos) << timing;
  fs::remove_all(d);
}

}  // namespace
