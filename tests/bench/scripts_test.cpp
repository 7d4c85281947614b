// The scripts around the runner: sweep-parallel.sh with local GNU parallel
// workers, sweep-slurm.sh's shard and merge modes (no Slurm here: the array
// variables are set by hand) and `bash -n`, plots.py on a real results file.
#include <gtest/gtest.h>

#include "bench_util.hpp"

namespace exsched::bench_test {
namespace {

const char* kScriptsSuite = R"({"format": "exsched-suite", "version": 1, "name": "scripts",
  "instances": [{"generator": "optw-random", "params": {"visits": [5, 7]}, "seeds": [1, 2, 3]}],
  "backends": ["none", "hill-climb"], "time_limit_s": 2})";

std::string script(const std::string& name) { return exsched::testing::source_path("scripts/" + name).string(); }

bool have(const std::string& program) {
  return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
}

std::set<std::string> suite_jobs(const Scratch& tmp) {
  const Ran l = cli({"bench", "run", (tmp / "s.json").string(), "-o", (tmp / "unused.jsonl").string(), "--list"},
                    tmp.path());
  EXPECT_EQ(l.code, 0) << l.err;
  return listed_jobs(l.out);
}

TEST(BenchScripts, SweepParallelWithLocalWorkersCoversTheSuite) {
  if (!have("parallel")) GTEST_SKIP() << "skipped: GNU parallel not installed (./scripts/setup.sh installs it)";
  Scratch tmp;
  write_text(tmp / "s.json", kScriptsSuite);
  const auto expected = suite_jobs(tmp);
  ASSERT_EQ(expected.size(), 12u);
  const auto out = tmp / "sweep" / "results.jsonl";
  const Ran r = run({"/bin/bash", script("sweep-parallel.sh"), (tmp / "s.json").string(), out.string(), "--shards", "3",
                     "--workers", "2", "--exsched", exsched::testing::cli_path()},
                    tmp.path());
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  for (int k = 1; k <= 3; ++k)
    EXPECT_TRUE(fs::exists(tmp / "sweep" / "results.jsonl.shards" / ("shard-" + std::to_string(k) + "-of-3.jsonl")));
  const auto recs = read_records(out);
  EXPECT_EQ(recs.size(), expected.size());
  EXPECT_EQ(job_ids(recs), expected);
  // Running it again resumes: nothing is run twice, nothing is lost.
  const Ran again = run({"/bin/bash", script("sweep-parallel.sh"), (tmp / "s.json").string(), out.string(), "--shards",
                         "3", "--workers", "2", "--exsched", exsched::testing::cli_path()},
                        tmp.path());
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(read_records(out).size(), expected.size());
}

TEST(BenchScripts, SlurmScriptParsesAndItsShardAndMergeModesWork) {
  Scratch tmp;
  EXPECT_EQ(run({"/bin/bash", "-n", script("sweep-slurm.sh")}, tmp.path()).code, 0);
  EXPECT_EQ(run({"/bin/bash", "-n", script("sweep-parallel.sh")}, tmp.path()).code, 0);
  EXPECT_EQ(run({"/bin/bash", "-n", script("run.sh")}, tmp.path()).code, 0);
  write_text(tmp / "s.json", kScriptsSuite);
  const auto expected = suite_jobs(tmp);
  const std::string outdir = (tmp / "slurm").string();
  for (int k = 1; k <= 2; ++k) {
    const Ran r = run({"/bin/bash", script("sweep-slurm.sh"), "shard", (tmp / "s.json").string(), outdir}, tmp.path(),
                      {"SLURM_ARRAY_TASK_ID=" + std::to_string(k), "SLURM_ARRAY_TASK_COUNT=2",
                       "EXSCHED=" + exsched::testing::cli_path()});
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const Ran m = run({"/bin/bash", script("sweep-slurm.sh"), "merge", outdir}, tmp.path(),
                    {"EXSCHED=" + exsched::testing::cli_path()});
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_EQ(job_ids(read_records(tmp / "slurm" / "results.jsonl")), expected);
  // Outside an array task the shard mode refuses to guess.
  const Ran no = run({"/bin/bash", script("sweep-slurm.sh"), "shard", (tmp / "s.json").string(), outdir}, tmp.path(),
                     {"SLURM_ARRAY_TASK_ID=", "EXSCHED=" + exsched::testing::cli_path()});
  EXPECT_NE(no.code, 0);
}

TEST(BenchScripts, PlotsFromTheJsonLines) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "skipped: /usr/bin/python3 without matplotlib (./scripts/setup.sh installs python3-matplotlib)";
  Scratch tmp;
  write_text(tmp / "s.json", kScriptsSuite);
  const auto results = tmp / "r.jsonl";
  ASSERT_EQ(cli({"bench", "run", (tmp / "s.json").string(), "-o", results.string()}, tmp.path()).code, 0);
  const Ran r = run({"/usr/bin/python3", script("plots.py"), results.string(), "--out", (tmp / "plots").string()},
                    tmp.path());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* png : {"profile.png", "time_to_target.png", "latency.png", "anytime.png", "scaling.png"})
    EXPECT_GT(fs::file_size(tmp / "plots" / png), 1000u) << png;
}

// README.md's backends table is the output of `exsched backends --markdown`
// (so a new registry line cannot leave the README behind, and the table is
// one block that renders: no blank line inside it).
TEST(ReadmeTable, EqualsTheRegistry) {
  Scratch tmp;
  const Ran r = cli({"backends", "--markdown"}, tmp.path());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string readme = read_text(exsched::testing::source_path("README.md"));
  EXPECT_NE(readme.find(r.out), std::string::npos) << "README.md's table differs from:\n" << r.out;
  EXPECT_EQ(r.out.find("\n\n"), std::string::npos);
}

// Range errors say what is allowed in a few words (CLI11's own checks print
// the largest double in full).
TEST(CliMessages, NumberRangesAreShortOneLiners) {
  Scratch tmp;
  const std::string tiny = exsched::testing::source_path("tests/data/good/tiny-solomon.txt").string();
  const Ran r = cli({"solve", tiny, "--time-limit", "-1"}, tmp.path());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--time-limit: must be a number > 0, got '-1'"), std::string::npos) << r.err;
  EXPECT_LT(r.err.size(), 120u) << r.err;
  const Ran g = cli({"solve", tiny, "--gap", "nan"}, tmp.path());
  EXPECT_EQ(g.code, 2);
  EXPECT_NE(g.err.find("--gap: must be a number >= 0, got 'nan'"), std::string::npos) << g.err;
}

TEST(BenchScripts, VersionNamesTheCommitTheBuildWasMadeFrom) {
  // The commit is read at build time, not when CMake configured the build
  // folder: results carry it as their provenance (`exsched` in every record).
  Scratch tmp;
  const std::string src = exsched::testing::source_path(".").string();
  const Ran head = run({"/usr/bin/env", "git", "-C", src, "rev-parse", "--short=12", "HEAD"}, tmp.path());
  if (head.code != 0 || head.out.size() < 12)
    GTEST_SKIP() << "skipped: the source folder is not a git checkout, the version says 'unknown'";
  const Ran v = cli({"--version"}, tmp.path());
  ASSERT_EQ(v.code, 0) << v.err;
  std::string want = "(";  // "0.1.0 (<commit>)" or "(<commit>+dirty)"
  want.append(head.out, 0, 12);
  EXPECT_NE(v.out.find(want), std::string::npos) << v.out << " vs HEAD " << head.out;
}

}  // namespace
}  // namespace exsched::bench_test
