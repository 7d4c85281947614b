// `exsched bench run`: a sweep killed with SIGKILL resumes with exactly one
// record per job; crashing, hanging, memory-hungry and garbage-writing
// children are recorded and the sweep finishes; missing data is skipped.
#include <gtest/gtest.h>

#include "bench_util.hpp"
#include "exsched/problem/types.hpp"
#include "exsched/runner/jsonl.hpp"

namespace exsched::bench_test {
namespace {

std::string fake() { return BENCH_FAKE_CHILD; }

// n optw-random instances x the `none` backend, each job delayed by `delay` s.
std::string slow_suite(int seeds, double delay) {
  return R"({"format": "exsched-suite", "version": 1, "name": "slow",
    "instances": [{"generator": "optw-random", "params": {"visits": 6}, "seeds": {"from": 1, "count": )" +
         std::to_string(seeds) + R"(}}],
    "backends": [{"name": "none", "command": [")" + fake() + R"(", "delay", ")" + std::to_string(delay) + R"(", ")" +
         exsched::testing::cli_path() + R"("]}],
    "time_limit_s": 5})";
}

TEST(BenchRun, KilledPartWayAndResumedGivesExactlyOneLinePerJob) {
  Scratch tmp;
  write_text(tmp / "s.json", slow_suite(16, 0.2));
  const auto results = tmp / "out" / "r.jsonl";
  const Ran listed = cli({"bench", "run", (tmp / "s.json").string(), "-o", results.string(), "--list"}, tmp.path());
  ASSERT_EQ(listed.code, 0) << listed.err;
  const auto expected = listed_jobs(listed.out);
  ASSERT_EQ(expected.size(), 16u);

  const pid_t pid = spawn({exsched::testing::cli_path(), "bench", "run", (tmp / "s.json").string(), "-o",
                           results.string(), "--jobs", "2", "--allow-commands"},
                          tmp / "bg.out", tmp / "bg.err");
  ASSERT_GT(pid, 0);
  // Kill it once a few records are in, while others are running.
  const auto t0 = std::chrono::steady_clock::now();
  while (count_lines(read_text(results)) < 3 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const std::size_t before = count_lines(read_text(results));
  ASSERT_GE(before, 3u);
  ASSERT_LT(before, 16u) << "the sweep finished before it could be killed; make the jobs slower";
  // A write cut short by the kill leaves a torn last line: simulate the worst case.
  {
    std::ofstream out(results, std::ios::app | std::ios::binary);
    out << R"({"format":"exsched-bench-result","version":1,"job":"dead)";
  }
  const Ran resumed = cli({"bench", "run", (tmp / "s.json").string(), "-o", results.string(), "--jobs", "2", "--allow-commands"}, tmp.path());
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("torn last line"), std::string::npos) << resumed.err;
  const auto recs = read_records(results);  // throws if any line is not JSON
  EXPECT_EQ(recs.size(), 16u);
  EXPECT_EQ(job_ids(recs), expected);
  for (const auto& r : recs) {
    EXPECT_EQ(r["status"], "feasible") << r.dump();
    EXPECT_TRUE(r["check"]["valid"].get<bool>()) << r.dump();
  }
  // A third run has nothing left to do and writes nothing.
  const Ran again = cli({"bench", "run", (tmp / "s.json").string(), "-o", results.string(), "--allow-commands"}, tmp.path());
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(read_records(results).size(), 16u);
  EXPECT_NE(again.err.find("16 already in"), std::string::npos) << again.err;
}

// The oom job gets its own long time limit so that on a loaded machine the memory
// watchdog, not the 0.3 s clock, is what stops it (seen: 242 of 256 MB at 0.7 s).
// So does the real backend, which must finish: under ASan on a loaded CI
// machine it once took longer than 0.3 s and was recorded as time_limit.
TEST(BenchRun, CrashesHangsAndMemoryExhaustionAreRecordedAndTheSweepFinishes) {
  Scratch tmp;
  auto entry = [&](const std::string& label, const std::string& mode, const std::string& extra = "") {
    return R"({"name": "none", "label": ")" + label + R"(", "command": [")" + fake() + R"(", ")" + mode + "\"]" + extra +
           "}";
  };
  const std::string suite = R"({"format": "exsched-suite", "version": 1, "name": "faults",
    "instances": [{"generator": "optw-random", "params": {"visits": 6}, "seeds": [1]}],
    "backends": [)" + entry("crash", "crash") + "," + entry("abort", "abort") + "," + entry("hang", "hang") + "," +
                            entry("oom", "oom", R"(, "memory_mb": 256, "time_limit_s": 20)") + "," + entry("fail", "fail") + "," +
                            entry("garbage", "garbage") + "," + entry("missing", "unknown-mode") +
                            R"(, {"name": "none", "label": "exec-fails", "command": ["/no/such/binary"]},
                            {"name": "none", "time_limit_s": 20}],
    "time_limit_s": 0.3, "grace_s": 0.3, "memory_mb": 1024})";
  write_text(tmp / "s.json", suite);
  const auto results = tmp / "r.jsonl";
  const auto t0 = std::chrono::steady_clock::now();
  const Ran r = cli({"bench", "run", (tmp / "s.json").string(), "-o", results.string(), "--jobs", "2", "--allow-commands"}, tmp.path());
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_LT(took, 30.0);
  std::map<std::string, nlohmann::json> by;
  for (const auto& rec : read_records(results)) by[rec["label"].get<std::string>()] = rec;
  ASSERT_EQ(by.size(), 9u) << r.err;

  EXPECT_EQ(by["crash"]["status"], "error");
  EXPECT_EQ(by["crash"]["signal"], 11);
  EXPECT_NE(by["crash"]["message"].get<std::string>().find("about to crash"), std::string::npos) << by["crash"];
  EXPECT_EQ(by["abort"]["status"], "error");
  EXPECT_EQ(by["abort"]["signal"], 6);

  EXPECT_EQ(by["hang"]["status"], "time_limit");
  EXPECT_EQ(by["hang"]["killed"], "time");
  EXPECT_GE(by["hang"]["wall_time_s"].get<double>(), 0.6);
  EXPECT_LT(by["hang"]["wall_time_s"].get<double>(), 5.0);

  EXPECT_EQ(by["oom"]["status"], "memory_limit") << by["oom"];
  EXPECT_LE(by["oom"]["peak_memory_mb"].get<double>(), 256.0 + 128.0) << by["oom"];

  EXPECT_EQ(by["fail"]["status"], "error");
  EXPECT_EQ(by["fail"]["exit_code"], 3);
  EXPECT_NE(by["fail"]["message"].get<std::string>().find("deliberate failure"), std::string::npos);
  EXPECT_EQ(by["garbage"]["status"], "error");
  EXPECT_NE(by["garbage"]["message"].get<std::string>().find("not JSON"), std::string::npos) << by["garbage"];
  EXPECT_EQ(by["missing"]["exit_code"], 2);
  EXPECT_EQ(by["exec-fails"]["status"], "error");
  EXPECT_NE(by["exec-fails"]["message"].get<std::string>().find("cannot execute"), std::string::npos);
  for (const char* l : {"crash", "abort", "hang", "oom", "fail", "garbage", "missing", "exec-fails"})
    EXPECT_TRUE(by[l]["check"].is_null()) << l << ": no schedule, nothing to check";

  // The real backend in the same sweep is unaffected, and its record is complete.
  const auto& ok = by["none"];
  EXPECT_EQ(ok["status"], "feasible");
  EXPECT_TRUE(ok["check"]["valid"].get<bool>());
  for (const char* field : {"job", "instance", "instance_hash", "family", "backend", "options", "seed", "objective",
                            "bound", "gap", "wall_time_s", "cpu_time_s", "peak_memory_mb", "nodes", "iterations",
                            "exsched", "machine", "finished_at"})
    EXPECT_TRUE(ok.contains(field)) << field;
  EXPECT_TRUE(ok["objective"].contains("prize")) << ok;
  EXPECT_FALSE(ok["machine"]["hostname"].get<std::string>().empty());
}

// A real backend, not a fake child: glpk's model of a 1,000-visit gap needs
// about 170 MB, far above the 80 MB given. Under RLIMIT_AS (Release) the
// allocation fails and the backend says "out of memory"; under ASan (no
// RLIMIT_AS) the watchdog kills it on its resident size. Both are recorded as
// memory_limit, and the next job of the sweep runs as usual.
TEST(BenchRun, ARealBackendAboveTheMemoryLimitIsRecordedAsMemoryLimit) {
  Scratch tmp;
  write_text(tmp / "s.json", R"({"format": "exsched-suite", "version": 1, "name": "memory",
    "instances": [{"generator": "optw-random", "params": {"visits": 1000}, "seeds": [1]}],
    "backends": [{"name": "glpk", "memory_mb": 80, "time_limit_s": 60}, {"name": "hill-climb", "memory_mb": 1024}],
    "time_limit_s": 4, "grace_s": 2})");
  const auto results = tmp / "r.jsonl";
  const Ran r = cli({"bench", "run", (tmp / "s.json").string(), "-o", results.string(), "--jobs", "1"}, tmp.path());
  ASSERT_EQ(r.code, 0) << r.err;
  std::map<std::string, nlohmann::json> by;
  for (const auto& rec : read_records(results)) by[rec["label"].get<std::string>()] = rec;
  ASSERT_EQ(by.size(), 2u) << r.err;
  EXPECT_EQ(by["glpk"]["status"], "memory_limit") << by["glpk"];
  EXPECT_TRUE(by["glpk"]["check"].is_null()) << by["glpk"];
  // glpk's limit is far: it reaches 80 MB while building its model however
  // loaded the machine is. The next job runs as usual (hill-climb needs
  // milliseconds and 20 MB here, so the load cannot stop it either).
  EXPECT_EQ(by["hill-climb"]["status"], "feasible") << by["hill-climb"];
  EXPECT_TRUE(by["hill-climb"]["check"]["valid"].get<bool>()) << by["hill-climb"];
}

TEST(BenchRun, MissingDataSkipsThoseSourcesAndRunsTheRest) {
  Scratch tmp;
  fs::create_directories(tmp / "data");
  write_text(tmp / "s.json", R"({"format": "exsched-suite", "version": 1, "name": "partial",
    "instances": [{"family": "optw", "files": ["optw/solomon/*.txt"]},
                  {"generator": "optw-random", "params": {"visits": 5}, "seeds": [1]}],
    "known": "optw/known.csv", "backends": ["none"], "time_limit_s": 1})");
  // An empty data folder: the pattern matches nothing.
  Ran r = cli({"bench", "run", (tmp / "s.json").string(), "-o", (tmp / "a.jsonl").string(), "--data",
               (tmp / "data").string()},
              tmp.path());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("instances[0] 'optw/solomon/*.txt': skipped: matches no file"), std::string::npos) << r.err;
  EXPECT_EQ(read_records(tmp / "a.jsonl").size(), 1u);
  // No data folder at all.
  r = cli({"bench", "run", (tmp / "s.json").string(), "-o", (tmp / "b.jsonl").string()}, tmp.path(),
          {"EXSCHED_DATA=" + (tmp / "absent").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("skipped: data folder absent"), std::string::npos) << r.err;
  EXPECT_EQ(read_records(tmp / "b.jsonl").size(), 1u);
  // --data naming a folder that does not exist is an input error.
  r = cli({"bench", "run", (tmp / "s.json").string(), "-o", (tmp / "c.jsonl").string(), "--data",
           (tmp / "absent").string()},
          tmp.path());
  EXPECT_EQ(r.code, 2);
}

TEST(BenchRun, OptwFilesGetGapsToTheKnownValues) {
  EXSCHED_REQUIRE_DATA(data);
  Scratch tmp;
  // The values and flags come from the test's own CSV, not the shared
  // known.csv (whose proven flags change as values get proven).
  write_text(tmp / "known.csv", "instance,set,nodes,value,proven,source\n"
                                "c101,solomon,100,320,yes,test fixture\n"
                                "r104,solomon,100,300,no,test fixture\n");
  write_text(tmp / "s.json", R"({"format": "exsched-suite", "version": 1, "name": "optw",
    "instances": [{"family": "optw-solomon", "files": ["optw/solomon/c101.txt", "optw/solomon/r104.txt"]}],
    "known": ")" + (tmp / "known.csv").string() + R"(", "backends": ["hill-climb"], "time_limit_s": 2})");
  const Ran r = cli({"bench", "run", (tmp / "s.json").string(), "-o", (tmp / "r.jsonl").string(), "--data",
                     data.string()},
                    tmp.path());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto recs = read_records(tmp / "r.jsonl");
  ASSERT_EQ(recs.size(), 2u);
  for (const auto& rec : recs) {
    ASSERT_TRUE(rec["check"]["valid"].get<bool>()) << rec;
    const double prize = rec["objective"]["prize"].get<double>(), known = rec["known"].get<double>();
    EXPECT_NEAR(rec["gap"].get<double>(), (known - prize) / known, 1e-12);
  }
  EXPECT_EQ(recs[0]["instance"], "optw/solomon/c101");
  EXPECT_EQ(recs[0]["known"], 320.0);
  EXPECT_EQ(recs[0]["known_proven"], true);
  EXPECT_EQ(recs[1]["known"], 300.0);
  EXPECT_EQ(recs[1]["known_proven"], false);
}

TEST(BenchRun, ResultsFileIsLockedAndItsTornTailCutBeforeAppending) {
  Scratch tmp;
  const auto path = (tmp / "r.jsonl").string();
  write_text(path, "{\"job\":\"a\"}\n{\"job\":\"b\"}\n{\"job\":\"c");
  std::vector<std::string> notes;
  {
    runner::ResultsWriter w(path, [&](const std::string& n) { notes.push_back(n); });
    ASSERT_EQ(w.existing().size(), 2u);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("line 3: torn last line"), std::string::npos) << notes[0];
    EXPECT_THROW(runner::ResultsWriter(path, [](const std::string&) {}), InputError) << "a second writer must fail";
    w.append(nlohmann::ordered_json{{"job", "d"}});
  }
  EXPECT_EQ(read_text(path), "{\"job\":\"a\"}\n{\"job\":\"b\"}\n{\"job\":\"d\"}\n");
  // A bad line that is not the last one is corruption, not a torn write: refuse it.
  write_text(path, "{\"job\":\"a\"}\nnot json\n{\"job\":\"b\"}\n");
  EXPECT_THROW(runner::ResultsWriter(path, [](const std::string&) {}), InputError);
}

// A suite is code: command entries run only with --allow-commands, and then
// each distinct command is printed once before the first job.
TEST(BenchRun, CommandEntriesNeedAllowCommandsAndArePrintedOnce) {
  Scratch tmp;
  write_text(tmp / "s.json", slow_suite(3, 0.0));
  const auto results = tmp / "out" / "r.jsonl";
  const Ran refused = cli({"bench", "run", (tmp / "s.json").string(), "-o", results.string()}, tmp.path());
  EXPECT_EQ(refused.code, 2);
  ASSERT_FALSE(refused.err.empty());
  EXPECT_EQ(refused.err.find('\n'), refused.err.size() - 1) << "not one line:\n" << refused.err;
  const std::string command = fake() + " delay " + std::to_string(0.0) + " " + exsched::testing::cli_path();
  EXPECT_NE(refused.err.find((tmp / "s.json").string() + ": backends[0].command: the suite runs its own programs (1 "
                             "command(s), first: " + command + "); read them, then pass --allow-commands to run it"),
            std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(results)) << "refused, yet the results file was created";
  // Listing runs nothing, so it needs no flag.
  EXPECT_EQ(cli({"bench", "run", (tmp / "s.json").string(), "-o", results.string(), "--list"}, tmp.path()).code, 0);

  const Ran r = cli({"bench", "run", (tmp / "s.json").string(), "-o", results.string(), "--allow-commands"}, tmp.path());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string line = "bench: runs command: " + command + "\n";
  const auto at = r.err.find(line);
  ASSERT_NE(at, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(line, at + 1), std::string::npos) << "printed twice:\n" << r.err;
  EXPECT_LT(at, r.err.find("bench: [1/3] ")) << "printed after the first job:\n" << r.err;
  EXPECT_EQ(read_records(results).size(), 3u);
}

TEST(BenchRun, OnATerminalTheProgressIsOneRewrittenLine) {
  if (std::system("command -v script >/dev/null 2>&1") != 0) GTEST_SKIP() << "skipped: util-linux `script` absent";
  Scratch tmp;
  write_text(tmp / "s.json", slow_suite(4, 0.3));
  // script(1) gives the runner a pseudo-terminal; its transcript is the terminal's output.
  const std::string cmd = exsched::testing::cli_path() + " bench run " + (tmp / "s.json").string() + " -o " +
                          (tmp / "r.jsonl").string() + " --allow-commands";
  const Ran r = run({"/usr/bin/script", "-qec", cmd, (tmp / "typescript").string()}, tmp.path());
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const std::string screen = read_text(tmp / "typescript");
  EXPECT_NE(screen.find("\r\x1b[K"), std::string::npos) << screen;
  EXPECT_NE(screen.find("done, 0 failed, ETA"), std::string::npos) << screen;
  EXPECT_EQ(screen.find("bench: [1/4]"), std::string::npos) << "no per-job log lines on a terminal";
  // Not on a terminal: one plain line per job.
  fs::remove(tmp / "r.jsonl");
  const Ran plain = cli({"bench", "run", (tmp / "s.json").string(), "-o", (tmp / "r.jsonl").string(), "--allow-commands"}, tmp.path());
  ASSERT_EQ(plain.code, 0);
  EXPECT_NE(plain.err.find("bench: [4/4] "), std::string::npos) << plain.err;
  EXPECT_EQ(plain.err.find('\r'), std::string::npos);
}

}  // namespace
}  // namespace exsched::bench_test
