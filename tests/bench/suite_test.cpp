// Suite files: malformed ones are refused with one clear line and exit 2;
// expansion is deterministic, shards partition it, ids depend on what matters.
#include <gtest/gtest.h>

#include "bench_util.hpp"
#include "exsched/problem/types.hpp"
#include "exsched/runner/jobs.hpp"
#include "exsched/runner/suite.hpp"

namespace exsched::bench_test {
namespace {

const char* kGood = R"({"format": "exsched-suite", "version": 1, "name": "t",
  "instances": [{"generator": "optw-random", "params": {"visits": [6, 8]}, "seeds": [1, 2]}],
  "backends": ["none", {"name": "hill-climb", "seeds": [1, 2]}], "time_limit_s": 1})";

struct Bad {
  const char* what;
  std::string text;
  const char* expect;  // a piece of the one-line message
};

std::string with(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(BenchSuite, MalformedSuitesGiveOneLineAndExit2) {
  Scratch tmp;
  const std::vector<Bad> cases = {
      {"not json", "{\"format\": ", "line"},
      {"not an object", "[1, 2]", "expected a JSON object"},
      {"wrong format", with("exsched-suite", "exsched-problem"), "format: expected \"exsched-suite\""},
      {"wrong version", with("\"version\": 1", "\"version\": 7"), "version: expected 1"},
      {"unknown field", with("\"name\": \"t\"", "\"name\": \"t\", \"colour\": 3"), "colour: unknown field"},
      {"unknown field with a line break", with("\"name\": \"t\"", "\"name\": \"t\", \"a\\nb\": 3"),
       "[\"a\\nb\"]: unknown field"},
      {"no time limit", with(", \"time_limit_s\": 1", ""), "time_limit_s: missing"},
      {"negative time limit", with("\"time_limit_s\": 1", "\"time_limit_s\": -1"), "time_limit_s: -1 is out of range"},
      {"unknown backend", with("\"none\",", "\"no-such-backend\","), "backends[0]: unknown backend 'no-such-backend'"},
      {"bad backend option", with("\"name\": \"hill-climb\",", "\"name\": \"hill-climb\", \"options\": {\"nope\": 1},"),
       "backends[1].options"},
      {"duplicate label", with("\"none\",", "\"hill-climb\", \"hill-climb\","), "used twice"},
      {"unknown generator", with("optw-random", "tsp-random"), "instances[0].generator: unknown generator"},
      {"unknown generator param", with("\"visits\"", "\"vists\""), "unknown parameter 'vists'"},
      {"param out of range", with("[6, 8]", "[6, 0]"), "instances[0].params.visits: 0 is out of range"},
      {"param wrong type", with("[6, 8]", "[6, \"many\"]"), "expected a number"},
      {"empty grid list", with("[6, 8]", "[]"), "instances[0].params.visits: empty list"},
      {"seed list empty", with("\"seeds\": [1, 2]}]", "\"seeds\": []}]"), "instances[0].seeds: empty list"},
      {"negative seed", with("\"seeds\": [1, 2]}]", "\"seeds\": [-3]}]"), "non-negative integer seed"},
      {"duplicate seed", with("\"seeds\": [1, 2]}]", "\"seeds\": [2, 2]}]"), "seed 2 listed twice"},
      {"files and generator", with("\"generator\"", "\"files\": \"x\", \"generator\""), "exactly one of"},
      {"backends not a list", with("\"backends\": [\"none\", {\"name\": \"hill-climb\", \"seeds\": [1, 2]}]", "\"backends\": 3"),
       "backends: expected \"all\" or a list, got 3"},
      {"backends all misspelt", with("\"backends\": [\"none\", {\"name\": \"hill-climb\", \"seeds\": [1, 2]}]", "\"backends\": \"every\""),
       "expected \"all\" or a list"},
      {"bad file format", R"({"format": "exsched-suite", "version": 1, "time_limit_s": 1, "backends": "all",
          "instances": [{"files": "a/*.txt", "format": "xml"}]})", "instances[0].format: unknown format 'xml'"},
  };
  for (const auto& c : cases) {
    const auto suite = tmp / "bad.json";
    write_text(suite, c.text);
    const Ran r = cli({"bench", "run", suite.string(), "-o", (tmp / "r.jsonl").string()}, tmp.path());
    EXPECT_EQ(r.code, 2) << c.what << ": " << r.err;
    EXPECT_EQ(count_lines(r.err), 1u) << c.what << ": " << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.what << ": got " << r.err;
    EXPECT_NE(r.err.find("bad.json"), std::string::npos) << c.what << ": message must name the file: " << r.err;
    EXPECT_FALSE(fs::exists(tmp / "r.jsonl")) << c.what << ": nothing may run";
  }
}

TEST(BenchSuite, BadShardAndMissingSuite) {
  Scratch tmp;
  write_text(tmp / "s.json", kGood);
  for (const char* shard : {"0/3", "4/3", "1/0", "x", "1/2/3", "2"}) {
    const Ran r = cli({"bench", "run", (tmp / "s.json").string(), "-o", (tmp / "r.jsonl").string(), "--shard", shard},
                      tmp.path());
    EXPECT_EQ(r.code, 2) << shard;
    EXPECT_NE(r.err.find("--shard"), std::string::npos) << r.err;
  }
  const Ran r = cli({"bench", "run", (tmp / "absent.json").string(), "-o", (tmp / "r.jsonl").string()}, tmp.path());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(count_lines(r.err), 1u) << r.err;
}

TEST(BenchSuite, ExpansionIsOrderedDeterministicAndShardsPartitionIt) {
  Scratch tmp;
  const runner::Suite s = runner::parse_suite(nlohmann::json::parse(kGood), "s.json");
  runner::ExpandContext ctx;
  ctx.cache_dir = (tmp / "instances").string();
  ctx.note = [](const std::string&) {};
  const auto all = runner::expand(s, ctx);
  // 2 sizes x 2 seeds = 4 instances; none x 1 seed + hill-climb x 2 seeds = 3 jobs each.
  ASSERT_EQ(all.size(), 12u);
  for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(all[i].index, i);
  EXPECT_EQ(all[0].instance->id, "optw-random/visits=6,seed=1");
  EXPECT_EQ(all[3].instance->id, "optw-random/visits=6,seed=2");
  EXPECT_EQ(all[11].instance->id, "optw-random/visits=8,seed=2");
  EXPECT_EQ(all[0].backend->label, "none");
  EXPECT_EQ(all[2].backend->label, "hill-climb");
  EXPECT_EQ(all[2].seed, 2u);
  std::set<std::string> ids;
  for (const auto& j : all) ids.insert(j.id);
  EXPECT_EQ(ids.size(), all.size()) << "job ids must be distinct";
  // Same suite again: identical ids (instances regenerated from the cache's content).
  const auto again = runner::expand(s, ctx);
  for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(all[i].id, again[i].id);
  // Shards 1/3..3/3 partition the list.
  std::multiset<std::string> from_shards;
  for (std::size_t k = 1; k <= 3; ++k) {
    ctx.shard = runner::Shard{k, 3};
    for (const auto& j : runner::expand(s, ctx)) {
      EXPECT_EQ(j.index % 3, k - 1);
      from_shards.insert(j.id);
    }
  }
  EXPECT_EQ(from_shards, std::multiset<std::string>(ids.begin(), ids.end()));
}

TEST(BenchSuite, JobIdDependsOnInstanceBackendOptionsSeedAndLimits) {
  runner::Instance inst;
  inst.hash = "0123456789abcdef";
  inst.format = "json";
  runner::BackendEntry b;
  b.name = "hill-climb";
  runner::Limits l;
  l.time_limit_s = 1.0;
  const std::string base = runner::job_id(inst, b, 1, l);
  EXPECT_EQ(base, runner::job_id(inst, b, 1, l));
  EXPECT_NE(base, runner::job_id(inst, b, 2, l));
  runner::Limits l2 = l;
  l2.time_limit_s = 2.0;
  EXPECT_NE(base, runner::job_id(inst, b, 1, l2));
  l2 = l;
  l2.memory_mb = 100;
  EXPECT_NE(base, runner::job_id(inst, b, 1, l2));
  runner::BackendEntry b2 = b;
  b2.options["x"] = "1";
  EXPECT_NE(base, runner::job_id(inst, b2, 1, l));
  b2 = b;
  b2.command = {"/bin/true"};
  EXPECT_NE(base, runner::job_id(inst, b2, 1, l));
  runner::Instance other = inst;
  other.hash = "fedcba9876543210";
  EXPECT_NE(base, runner::job_id(other, b, 1, l));
  // The grace period is not a limit on the solver: it does not change the id.
  l2 = l;
  l2.grace_s = 30;
  EXPECT_EQ(base, runner::job_id(inst, b, 1, l2));
}

TEST(BenchSuite, KnownValuesCsv) {
  Scratch tmp;
  write_text(tmp / "k.csv", "instance,set,value,proven\nc101,solomon,320,yes\nx104,solomon,303,no\n");
  const auto k = runner::read_known((tmp / "k.csv").string());
  ASSERT_EQ(k.size(), 2u);
  EXPECT_EQ(k.at("c101").value, 320.0);
  EXPECT_TRUE(k.at("c101").proven);
  EXPECT_FALSE(k.at("x104").proven);  // a made-up name: the real r104 is proven
  write_text(tmp / "bad.csv", "instance,value\nc101,lots\n");
  EXPECT_THROW(runner::read_known((tmp / "bad.csv").string()), InputError);
}

}  // namespace
}  // namespace exsched::bench_test
