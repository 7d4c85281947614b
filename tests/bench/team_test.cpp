// Teams and wide windows in suites: "robots" gives one instance per team size
// (id "/m=M", hash and job id per m, the child gets --robots M), known values
// are matched on (instance, robots), "widen_windows" writes a widened copy
// into the instance cache, the report groups teams per m, and every bad value
// is one line naming the field, exit 2.
#include <gtest/gtest.h>

#include <map>

#include "bench_util.hpp"
#include "exsched/problem/formats.hpp"
#include "exsched/problem/types.hpp"
#include "exsched/runner/jobs.hpp"
#include "exsched/runner/suite.hpp"

namespace exsched::bench_test {
namespace {

// Depot D at the origin, four customers 10 away on the axes, rewards 1..4,
// the robot's interval [0, 45]: one robot serves two neighbours (c and d:
// 7), two robots serve all four (10).
const char* kSquare = R"({"format": "exsched-problem", "version": 1, "name": "square",
  "sites": [{"name": "D", "x": 0, "y": 0}, {"name": "a", "x": 10, "y": 0}, {"name": "b", "x": 0, "y": 10},
            {"name": "c", "x": -10, "y": 0}, {"name": "d", "x": 0, "y": -10}],
  "travel": {"kind": "euclidean", "decimals": -1},
  "robots": [{"start": "D", "end": "D", "interval": [0, 45]}],
  "visits": [{"name": "a", "from": "a", "window": [0, 20], "reward": 1},
             {"name": "b", "from": "b", "window": [10, 30], "reward": 2},
             {"name": "c", "from": "c", "window": [20, 40], "reward": 3},
             {"name": "d", "from": "d", "window": [0, 45], "reward": 4}],
  "objectives": [{"kind": "optional_reward"}]})";

std::string suite_text(const fs::path& problem, const std::string& extra_source, const std::string& known = "") {
  return R"({"format": "exsched-suite", "version": 1, "name": "team",
    "instances": [{"family": "sq", "files": ")" + problem.string() + "\", \"format\": \"json\"" + extra_source + "}]," +
         (known.empty() ? std::string() : "\"known\": \"" + known + "\",") +
         R"("backends": ["ils"], "time_limit_s": 0.3, "grace_s": 60})";
}

TEST(BenchTeam, BadRobotsAndWidenWindowsGiveOneLineNamingTheField) {
  Scratch tmp;
  write_text(tmp / "square.json", kSquare);
  const std::string gen = R"({"format": "exsched-suite", "version": 1, "backends": ["ils"], "time_limit_s": 1,
    "instances": [{"generator": "GEN", "seeds": [1], EXTRA}]})";
  auto generator = [&](const std::string& g, const std::string& extra) {
    std::string s = gen;
    s.replace(s.find("GEN"), 3, g);
    s.replace(s.find("EXTRA"), 5, extra);
    return s;
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {suite_text(tmp / "square.json", ", \"robots\": 0"), "instances[0].robots: expected a team size, an integer in 1..64, got 0"},
      {suite_text(tmp / "square.json", ", \"robots\": [1, 65]"), "instances[0].robots[1]: expected a team size"},
      {suite_text(tmp / "square.json", ", \"robots\": [2, \"three\"]"), "instances[0].robots[1]: expected a team size"},
      {suite_text(tmp / "square.json", ", \"robots\": 1.5"), "instances[0].robots: expected a team size"},
      {suite_text(tmp / "square.json", ", \"robots\": []"), "instances[0].robots: empty list"},
      {suite_text(tmp / "square.json", ", \"robots\": [2, 3, 2]"), "instances[0].robots[2]: 2 listed twice"},
      {suite_text(tmp / "square.json", ", \"widen_windows\": 0.5"), "instances[0].widen_windows: 0.5 is out of range (must be >= 1.0)"},
      {suite_text(tmp / "square.json", ", \"widen_windows\": \"wide\""), "instances[0].widen_windows: expected a number"},
      {generator("optw-random", "\"robots\": [2, -1]"), "instances[0].robots[1]: expected a team size"},
      {generator("optw-random", "\"widen_windows\": 2"), "instances[0].widen_windows: unknown field"},
      {generator("office-gaps", "\"robots\": [2]"), "instances[0].robots: generator 'office-gaps' makes one instance per gap"},
  };
  for (const auto& [text, expect] : cases) {
    write_text(tmp / "bad.json", text);
    const Ran r = cli({"bench", "run", (tmp / "bad.json").string(), "-o", (tmp / "r.jsonl").string()}, tmp.path());
    EXPECT_EQ(r.code, 2) << expect << ": " << r.err;
    EXPECT_EQ(count_lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(expect), std::string::npos) << "want " << expect << ", got " << r.err;
    EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(tmp / "r.jsonl"));
  }
}

TEST(BenchTeam, WidenWindowsOnAnUnreadableFileStopsTheRunWithOneLine) {
  Scratch tmp;
  write_text(tmp / "bad.txt", "garbage\n");
  write_text(tmp / "w.json", R"({"format": "exsched-suite", "version": 1, "backends": ["ils"], "time_limit_s": 1,
    "instances": [{"files": ")" + (tmp / "bad.txt").string() + R"(", "format": "optw", "widen_windows": 2}]})");
  const Ran r = cli({"bench", "run", (tmp / "w.json").string(), "-o", (tmp / "r.jsonl").string()}, tmp.path());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(count_lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("bad.txt: line 1"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "r.jsonl"));
}

TEST(BenchTeam, KnownCsvWithARobotsColumn) {
  Scratch tmp;
  write_text(tmp / "k.csv", "instance,set,nodes,robots,value,proven,source\npr01,c,48,1,308,no,t\npr01,c,48,2,502,no,t\n"
                            "gen/seed=1,x,5,3,9,yes,t\n");
  const auto k = runner::read_known((tmp / "k.csv").string());
  ASSERT_EQ(k.size(), 3u);
  EXPECT_EQ(k.at("pr01").value, 308.0);
  EXPECT_EQ(k.at(runner::known_key("pr01", 2)).value, 502.0);
  EXPECT_EQ(runner::known_key("pr01", 2), "pr01/m=2");
  EXPECT_EQ(runner::known_key("pr01", 1), "pr01");
  EXPECT_TRUE(k.at("gen/seed=1/m=3").proven);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"instance,robots,value\npr01,0,3\n", "k.csv:2: robots: expected a team size in 1..64, got '0'"},
      {"instance,robots,value\npr01,two,3\n", "k.csv:2: robots: expected a team size in 1..64, got 'two'"},
      {"instance,robots,value\npr01,2,3\npr01,2,4\n", "k.csv:3: instance 'pr01' with robots 2 listed twice (first on line 2)"},
      {"instance,robots,value\npr01,1,3\n", ""},
  };
  for (const auto& [text, expect] : bad) {
    write_text(tmp / "k.csv", text);
    std::string got;
    try {
      runner::read_known((tmp / "k.csv").string());
    } catch (const InputError& e) {
      got = e.what();
    }
    if (expect.empty()) EXPECT_EQ(got, "") << text;
    else EXPECT_NE(got.find(expect), std::string::npos) << "want " << expect << ", got " << got;
  }
}

TEST(BenchTeam, OneInstancePerTeamSizeWithItsOwnHashAndKnownValue) {
  Scratch tmp;
  write_text(tmp / "square.json", kSquare);
  // known.csv without a robots column means m = 1; the team CSV gives m = 2.
  write_text(tmp / "known.csv", "instance,value,proven\nsquare,7,yes\n");
  write_text(tmp / "known-team.csv", "instance,robots,value,proven\nsquare,2,10,yes\n");
  const auto json = nlohmann::json::parse(suite_text(tmp / "square.json", ", \"robots\": [1, 2, 3]"));
  auto j = json;
  j["known"] = {(tmp / "known.csv").string(), (tmp / "known-team.csv").string()};
  const runner::Suite s = runner::parse_suite(j, "s.json");
  ASSERT_EQ(s.instances[0].robots, (std::vector<std::size_t>{1, 2, 3}));
  const auto jobs = runner::expand(s, expand_context(tmp));
  ASSERT_EQ(jobs.size(), 3u);
  // Without a data folder the id is the parent folder and the stem.
  const std::string id = tmp.path().filename().string() + "/square";
  EXPECT_EQ(jobs[0].instance->id, id);
  EXPECT_EQ(jobs[1].instance->id, id + "/m=2");
  EXPECT_EQ(jobs[2].instance->id, id + "/m=3");
  std::set<std::string> hashes, ids;
  for (const auto& job : jobs) hashes.insert(job.instance->hash), ids.insert(job.id);
  EXPECT_EQ(hashes.size(), 3u) << "the team size is part of the instance hash";
  EXPECT_EQ(ids.size(), 3u);
  // One robot keeps the file's own hash, so old one-robot job ids stay valid.
  const runner::Suite plain = runner::parse_suite(nlohmann::json::parse(suite_text(tmp / "square.json", "")), "p.json");
  const auto plain_jobs = runner::expand(plain, expand_context(tmp));
  ASSERT_EQ(plain_jobs.size(), 1u);
  EXPECT_EQ(plain_jobs[0].id, jobs[0].id);
  EXPECT_EQ(jobs[0].instance->robots, 1u);
  EXPECT_EQ(jobs[2].instance->robots, 3u);
  ASSERT_TRUE(jobs[0].instance->known && jobs[1].instance->known);
  EXPECT_EQ(jobs[0].instance->known->value, 7.0);
  EXPECT_EQ(jobs[1].instance->known->value, 10.0);
  EXPECT_FALSE(jobs[2].instance->known);
  EXPECT_EQ(runner::load_instance(*jobs[2].instance).robots.size(), 3u);
  EXPECT_EQ(runner::load_instance(*jobs[0].instance).robots.size(), 1u);
}

TEST(BenchTeam, GeneratorSourcesTakeRobotsToo) {
  Scratch tmp;
  const runner::Suite s = runner::parse_suite(nlohmann::json::parse(R"({"format": "exsched-suite", "version": 1,
    "instances": [{"generator": "optw-random", "params": {"visits": 6}, "seeds": [1], "robots": [2, 4]}],
    "backends": ["ils"], "time_limit_s": 1})"), "g.json");
  const auto jobs = runner::expand(s, expand_context(tmp));
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[0].instance->id, "optw-random/visits=6,seed=1/m=2");
  EXPECT_EQ(jobs[1].instance->id, "optw-random/visits=6,seed=1/m=4");
  EXPECT_EQ(jobs[0].instance->path, jobs[1].instance->path) << "one cached file, two team sizes";
  EXPECT_NE(jobs[0].instance->hash, jobs[1].instance->hash);
  EXPECT_EQ(runner::load_instance(*jobs[1].instance).robots.size(), 4u);
}

TEST(BenchTeam, WidenWindowsWritesAWidenedCopyIntoTheCache) {
  Scratch tmp;
  write_text(tmp / "square.json", kSquare);
  const runner::Suite s = runner::parse_suite(
      nlohmann::json::parse(suite_text(tmp / "square.json", ", \"widen_windows\": 2, \"robots\": [1, 2]")), "w.json");
  const auto jobs = runner::expand(s, expand_context(tmp));
  ASSERT_EQ(jobs.size(), 2u);
  const std::string id = tmp.path().filename().string() + "/square";
  EXPECT_EQ(jobs[0].instance->id, id + "/widen=2");
  EXPECT_EQ(jobs[1].instance->id, id + "/widen=2/m=2");
  EXPECT_EQ(jobs[0].instance->format, "json");
  EXPECT_EQ(fs::path(jobs[0].instance->path).parent_path(), tmp / "instances");
  const Problem p = runner::load_instance(*jobs[0].instance);
  ASSERT_EQ(p.visits.size(), 4u);
  // [0, 20] -> [-10, 30] clipped to the interval [0, 45]; [10, 30] -> [0, 40];
  // [20, 40] -> [10, 50] -> [10, 45]; [0, 45] -> [-22.5, 67.5] -> [0, 45].
  const std::vector<std::pair<double, double>> want = {{0, 30}, {0, 40}, {10, 45}, {0, 45}};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(p.visits[i].window_open, want[i].first) << i;
    EXPECT_EQ(p.visits[i].window_close, want[i].second) << i;
  }
  // Factor 1 leaves the windows as they are (a copy with a different id).
  const runner::Suite one = runner::parse_suite(
      nlohmann::json::parse(suite_text(tmp / "square.json", ", \"widen_windows\": 1")), "w1.json");
  const Problem q = runner::load_instance(*runner::expand(one, expand_context(tmp)).at(0).instance);
  EXPECT_EQ(q.visits[2].window_open, 20.0);
  EXPECT_EQ(q.visits[2].window_close, 40.0);
}

TEST(BenchTeam, RunsTeamsEndToEndAndReportsPerTeamSize) {
  Scratch tmp;
  write_text(tmp / "square.json", kSquare);
  write_text(tmp / "known.csv", "instance,robots,value,proven\nsquare,1,7,yes\nsquare,2,10,yes\n");
  write_text(tmp / "s.json", suite_text(tmp / "square.json", ", \"robots\": [1, 2]", (tmp / "known.csv").string()));
  const std::string out = (tmp / "r.jsonl").string();
  const Ran list = cli({"bench", "run", (tmp / "s.json").string(), "-o", out, "--list"}, tmp.path());
  ASSERT_EQ(list.code, 0) << list.err;
  const std::string id = tmp.path().filename().string() + "/square";
  EXPECT_NE(list.out.find("\tsq\t" + id + "/m=2\tils\t"), std::string::npos) << list.out;
  const Ran r = cli({"bench", "run", (tmp / "s.json").string(), "-o", out, "--jobs", "2"}, tmp.path());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto recs = read_records(out);
  ASSERT_EQ(recs.size(), 2u);
  for (const auto& rec : recs) {
    ASSERT_TRUE(rec["check"].is_object()) << rec.dump();
    EXPECT_TRUE(rec["check"]["valid"].get<bool>()) << rec.dump();
    const bool team = rec["instance"] == id + "/m=2";
    EXPECT_EQ(rec.contains("robots"), team) << rec.dump();
    if (team) {
      EXPECT_EQ(rec["robots"], 2);
    }
    EXPECT_EQ(rec["known"], team ? 10 : 7);
    EXPECT_EQ(rec["objective"]["optional_reward"], team ? 10 : 7) << "the checker re-checks the team's schedule";
  }
  // Resume: nothing left to run.
  const Ran again = cli({"bench", "run", (tmp / "s.json").string(), "-o", out}, tmp.path());
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(read_records(out).size(), 2u);
  // The report: one table per team size; the optw view too.
  const Ran rep = cli({"bench", "report", out}, tmp.path());
  ASSERT_EQ(rep.code, 0) << rep.err;
  EXPECT_NE(rep.out.find("\nsq  (objectives"), std::string::npos) << rep.out;
  EXPECT_NE(rep.out.find("\nsq m=2  (objectives"), std::string::npos) << rep.out;
  const Ran optw = cli({"bench", "report", out, "--view", "optw", "--family", "sq"}, tmp.path());
  ASSERT_EQ(optw.code, 0) << optw.err;
  EXPECT_NE(optw.out.find("sq m=2"), std::string::npos) << optw.out;
}

TEST(BenchTeam, CliRobotsOptionOnInfoSolveAndCheck) {
  Scratch tmp;
  write_text(tmp / "square.json", kSquare);
  const std::string f = (tmp / "square.json").string();
  const Ran info = cli({"info", f, "--robots", "3"}, tmp.path());
  ASSERT_EQ(info.code, 0) << info.err;
  EXPECT_NE(info.out.find("robots: 3"), std::string::npos) << info.out;
  const std::string sol = (tmp / "sol.json").string();
  const Ran solve = cli({"solve", f, "--robots", "2", "--backend", "ils", "--time-limit", "0.2", "-o", sol}, tmp.path());
  ASSERT_EQ(solve.code, 0) << solve.err;
  const auto j = nlohmann::json::parse(read_text(sol));
  ASSERT_TRUE(j["schedule"].is_array() || j["schedule"].is_object()) << j.dump();
  const Ran ok = cli({"check", f, sol, "--robots", "2"}, tmp.path());
  EXPECT_EQ(ok.code, 0) << ok.out << ok.err;
  // The same schedule against one robot: the route count is wrong.
  const Ran wrong = cli({"check", f, sol}, tmp.path());
  EXPECT_NE(wrong.code, 0) << wrong.out;
  EXPECT_NE((wrong.out + wrong.err).find("route"), std::string::npos) << wrong.out << wrong.err;
  for (const std::string cmd : {"info", "solve", "check"}) {
    for (const std::string bad : {"65", "-1", "two"}) {
      std::vector<std::string> args{cmd, f, "--robots", bad};
      if (cmd == "check") args.insert(args.begin() + 2, sol);
      const Ran r = cli(args, tmp.path());
      EXPECT_EQ(r.code, 2) << cmd << " --robots " << bad << ": " << r.err;
      EXPECT_EQ(count_lines(r.err), 1u) << cmd << " --robots " << bad << ": " << r.err;
      EXPECT_NE(r.err.find("--robots"), std::string::npos) << r.err;
    }
  }
  // --robots copies a single robot: a file that already holds a team is refused.
  auto two = nlohmann::json::parse(kSquare);
  two["robots"].push_back({{"start", "D"}, {"end", "D"}, {"interval", {0, 45}}});
  write_text(tmp / "two.json", two.dump());
  const Ran team = cli({"info", (tmp / "two.json").string(), "--robots", "2"}, tmp.path());
  EXPECT_EQ(team.code, 2) << team.err;
  EXPECT_EQ(count_lines(team.err), 1u) << team.err;
  EXPECT_NE(team.err.find("already has 2 robots"), std::string::npos) << team.err;
}

}  // namespace
}  // namespace exsched::bench_test

namespace exsched::bench_test {
namespace {

// Every committed suite parses; the default suite holds the team and
// wide-window families, the team suite m = 2, 3, 4 on every OPTW file and
// the office world with 1, 2 and 3 robots.
TEST(BenchTeam, CommittedSuitesParseAndListTheTeamJobs) {
  const fs::path dir = exsched::testing::source_path("suites");
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    EXPECT_NO_THROW(runner::read_suite(e.path().string())) << e.path();
    ++n;
  }
  EXPECT_GT(n, 3u);
  const runner::Suite team = runner::read_suite((dir / "team.json").string());
  ASSERT_EQ(team.instances.size(), 3u);
  for (const auto& src : team.instances)
    EXPECT_EQ(src.robots, src.is_generator() ? (std::vector<std::size_t>{1, 2, 3}) : (std::vector<std::size_t>{2, 3, 4}))
        << src.where;
  EXPECT_DOUBLE_EQ(team.instances[0].widen_windows, 0.0);
  EXSCHED_REQUIRE_DATA(data);
  Scratch tmp;
  auto ctx = expand_context(tmp);
  ctx.data_dir = data.string();
  std::set<std::string> m2;
  std::map<std::size_t, std::size_t> office;  // robots -> jobs
  const auto jobs = runner::expand(team, ctx);
  for (const auto& j : jobs) {
    if (j.instance->family == "office") {
      ++office[j.instance->robots];
      continue;
    }
    EXPECT_GT(j.instance->robots, 1u);
    if (j.instance->robots == 2) m2.insert(j.instance->id);
  }
  EXPECT_EQ(m2.size(), 39u) << "every OPTW file with two robots";
  EXPECT_EQ(office, (std::map<std::size_t, std::size_t>{{1, 10 * team.backends.size()},
                                                        {2, 10 * team.backends.size()},
                                                        {3, 10 * team.backends.size()}}))
      << "the office world, 10 seeds, with 1, 2 and 3 robots";
  EXPECT_EQ(jobs.size(), (39u * 3 + 10u * 3) * team.backends.size());
  std::size_t known = 0;
  for (const auto& j : jobs) known += j.instance->known ? 1 : 0;
  EXPECT_EQ(known, 10u * 3 * team.backends.size()) << "known-team.csv: pr01-pr10";
  const runner::Suite def = runner::read_suite((dir / "default.json").string());
  std::set<std::string> fresh;
  for (const auto& j : runner::expand(def, ctx))
    if (j.instance->family == "optw-team" || j.instance->family == "optw-wide") fresh.insert(j.instance->id);
  EXPECT_EQ(fresh, (std::set<std::string>{"optw/cordeau/pr01/m=2", "optw/cordeau/pr01/m=3", "optw/cordeau/pr02/m=2",
                                          "optw/cordeau/pr02/m=3", "optw/cordeau/pr01/widen=2",
                                          "optw-wide/visits=50,window_width=400,seed=1"}));
}

}  // namespace
}  // namespace exsched::bench_test
