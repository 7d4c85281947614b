// The office-gaps instance source, repeats, and the known-value CSV reader:
// each gap of a generated office interval is its own instance, built exactly
// as interval_gaps() builds it; repeats are separate jobs; every bad line of a
// known.csv is one error naming the file and the line.
#include <gtest/gtest.h>

#include "bench_util.hpp"
#include "exsched/problem/formats.hpp"
#include "exsched/problem/generators.hpp"
#include "exsched/problem/types.hpp"
#include "exsched/runner/jobs.hpp"
#include "exsched/runner/suite.hpp"
#include "exsched/solvers/pipeline/gaps.hpp"

namespace exsched::bench_test {
namespace {

TEST(BenchGaps, OfficeGapsSourceMakesEveryNonEmptyGapAsIntervalGapsDoes) {
  Scratch tmp;
  const runner::Suite s = runner::parse_suite(nlohmann::json::parse(R"({"format": "exsched-suite", "version": 1,
    "instances": [{"generator": "office-gaps", "seeds": [1, 2]}], "backends": ["none"], "time_limit_s": 1})"),
                                              "s.json");
  const auto jobs = runner::expand(s, expand_context(tmp));
  std::size_t expected = 0;
  for (std::uint64_t seed : {1u, 2u}) {
    OfficeParams op;
    op.seed = seed;
    const IntervalGaps between = interval_gaps(generate_office(op));
    ASSERT_EQ(between.status, Status::optimal) << between.message;
    for (std::size_t k = 0; k < between.problems.size(); ++k) {
      const Problem& gp = between.problems[k].problem;
      if (gp.visits.empty()) continue;
      ASSERT_LT(expected, jobs.size());
      const auto& inst = *jobs[expected].instance;
      EXPECT_EQ(inst.id, "office-gaps/seed=" + std::to_string(seed) + "/gap=" + std::to_string(k));
      EXPECT_EQ(inst.family, "office-gaps");
      EXPECT_EQ(inst.format, "json");
      // The file the child reads is the gap problem itself, and reads back as it.
      EXPECT_EQ(read_text(inst.path), problem_to_json(gp).dump(1) + "\n") << inst.id;
      const Problem back = read_problem(inst.path);
      EXPECT_EQ(back.visits.size(), gp.visits.size());
      EXPECT_FALSE(back.has_required());
      ++expected;
    }
  }
  EXPECT_GT(expected, 4u);
  EXPECT_EQ(jobs.size(), expected);
  // Office parameters are checked as for the office generator.
  Scratch t2;
  write_text(t2 / "bad.json", R"({"format": "exsched-suite", "version": 1, "time_limit_s": 1, "backends": ["none"],
    "instances": [{"generator": "office-gaps", "params": {"visits": 3}, "seeds": [1]}]})");
  const Ran r = cli({"bench", "run", (t2 / "bad.json").string(), "-o", (t2 / "r.jsonl").string()}, t2.path());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown parameter 'visits' of generator 'office-gaps'"), std::string::npos) << r.err;
}

TEST(BenchGaps, GeneratedInstancesTakeKnownValuesBesideTheSuiteByTheirId) {
  Scratch tmp;
  write_text(tmp / "ref.csv", "instance,value,proven\n\"office-gaps/seed=1/gap=1\",23,yes\n");
  write_text(tmp / "s.json", R"({"format": "exsched-suite", "version": 1, "name": "g", "known": "./ref.csv",
    "instances": [{"generator": "office-gaps", "seeds": [1]}], "backends": ["hill-climb"], "time_limit_s": 1})");
  const Ran r = cli({"bench", "run", (tmp / "s.json").string(), "-o", (tmp / "r.jsonl").string()}, tmp.path());
  ASSERT_EQ(r.code, 0) << r.err;
  std::size_t with_known = 0;
  for (const auto& rec : read_records(tmp / "r.jsonl")) {
    EXPECT_TRUE(rec["check"]["valid"].get<bool>()) << rec;
    EXPECT_EQ(rec["repeat"], 1);
    if (rec["instance"] == "office-gaps/seed=1/gap=1") {
      ++with_known;
      EXPECT_EQ(rec["known"], 23.0);
      EXPECT_EQ(rec["known_proven"], true);
      EXPECT_TRUE(rec["gap"].is_number());
    } else {
      EXPECT_TRUE(rec["known"].is_null()) << rec["instance"];
    }
  }
  EXPECT_EQ(with_known, 1u);
}

TEST(BenchGaps, RepeatsAreSeparateJobsAndTheFirstKeepsTheIdOfARunWithoutRepeats) {
  Scratch tmp;
  const char* one = R"({"format": "exsched-suite", "version": 1,
    "instances": [{"generator": "optw-random", "params": {"visits": 6}, "seeds": [1]}],
    "backends": ["none", {"name": "hill-climb", "seeds": [1, 2]}], "time_limit_s": 1})";
  std::string three = one;
  three.replace(three.find("\"time_limit_s\""), 0, "\"repeats\": 3, ");
  const auto a = runner::expand(runner::parse_suite(nlohmann::json::parse(one), "a.json"), expand_context(tmp));
  const auto b = runner::expand(runner::parse_suite(nlohmann::json::parse(three), "b.json"), expand_context(tmp));
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 9u);
  // none x 3, then hill-climb seed 1 x 3, seed 2 x 3.
  EXPECT_EQ(b[0].id, a[0].id);
  EXPECT_EQ(b[3].id, a[1].id);
  EXPECT_EQ(b[6].id, a[2].id);
  EXPECT_EQ(b[4].seed, 1u);
  EXPECT_EQ(b[4].repeat, 2u);
  EXPECT_EQ(b[8].seed, 2u);
  EXPECT_EQ(b[8].repeat, 3u);
  std::set<std::string> ids;
  for (const auto& j : b) ids.insert(j.id);
  EXPECT_EQ(ids.size(), 9u);
  // A backend's own repeats override the suite's; 0 is refused.
  std::string own = one;
  own.replace(own.find("\"seeds\": [1, 2]}"), 0, "\"repeats\": 2, ");
  EXPECT_EQ(runner::expand(runner::parse_suite(nlohmann::json::parse(own), "c.json"), expand_context(tmp)).size(), 5u);
  std::string zero = one;
  zero.replace(zero.find("\"time_limit_s\""), 0, "\"repeats\": 0, ");
  try {
    runner::parse_suite(nlohmann::json::parse(zero), "z.json");
    ADD_FAILURE() << "repeats 0 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("z.json: repeats: expected an integer in 1..1000"), std::string::npos) << e.what();
  }
}

TEST(BenchGaps, WarmupSolvesRunInTheChildAndChangeTheJobId) {
  Scratch tmp;
  const char* cold = R"({"format": "exsched-suite", "version": 1, "name": "w",
    "instances": [{"generator": "office-gaps", "seeds": [1]}], "backends": ["hill-climb"], "time_limit_s": 1})";
  std::string warm = cold;
  warm.replace(warm.find("\"time_limit_s\""), 0, "\"warmup\": 2, ");
  // The jobs point into their suites: the suites outlive them.
  const runner::Suite sa = runner::parse_suite(nlohmann::json::parse(cold), "a.json");
  const runner::Suite sb = runner::parse_suite(nlohmann::json::parse(warm), "b.json");
  const auto a = runner::expand(sa, expand_context(tmp));
  const auto b = runner::expand(sb, expand_context(tmp));
  ASSERT_EQ(a.size(), b.size());
  EXPECT_NE(a[0].id, b[0].id);
  EXPECT_EQ(b[0].backend->warmup, 2);
  write_text(tmp / "s.json", warm);
  const Ran r = cli({"bench", "run", (tmp / "s.json").string(), "-o", (tmp / "r.jsonl").string()}, tmp.path());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto recs = read_records(tmp / "r.jsonl");
  ASSERT_EQ(recs.size(), b.size());
  for (const auto& rec : recs) {
    EXPECT_EQ(rec["warmup"], 2);
    EXPECT_TRUE(rec["check"]["valid"].get<bool>()) << rec;
  }
  std::string bad = cold;
  bad.replace(bad.find("\"time_limit_s\""), 0, "\"warmup\": -1, ");
  EXPECT_THROW(runner::parse_suite(nlohmann::json::parse(bad), "c.json"), InputError);
}

TEST(BenchGaps, KnownCsvReaderNamesTheFileAndLineOfEveryBadLine) {
  Scratch tmp;
  struct Case {
    const char* what;
    std::string text;
    std::string expect;  // after "k.csv:"
  };
  const std::string head = "instance,set,value,proven\n";
  const std::vector<Case> cases = {
      {"empty file", "", "1: missing header"},
      {"no value column", "instance,set,proven\nc101,solomon,yes\n", "1: header needs columns 'instance' and 'value'"},
      {"missing columns", head + "c101,solomon,320,yes\nr101,solomon\n", "3: expected at least 4 columns (2 given)"},
      {"value not a number", head + "c101,solomon,lots,yes\n", "2: value: expected a number, got 'lots'"},
      {"value with trailing text", head + "c101,solomon,320x,yes\n", "2: value: expected a number, got '320x'"},
      {"empty value", head + "c101,solomon,,yes\n", "2: value: expected a number, got ''"},
      {"proven not yes/no", head + "c101,solomon,320,maybe\n", "2: proven: expected yes or no, got 'maybe'"},
      {"proven empty", head + "c101,solomon,320,\n", "2: proven: expected yes or no, got ''"},
      {"duplicate instance", head + "c101,solomon,320,yes\nr101,solomon,198,yes\nc101,solomon,321,no\n",
       "4: instance 'c101' listed twice (first on line 2)"},
      {"unterminated quote", head + "\"c101,solomon,320,yes\n", "2: unterminated quote"},
  };
  for (const auto& c : cases) {
    write_text(tmp / "k.csv", c.text);
    try {
      runner::read_known((tmp / "k.csv").string());
      ADD_FAILURE() << c.what << ": accepted";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find((tmp / "k.csv").string() + ":" + c.expect), std::string::npos) << c.what << ": " << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << c.what << ": one line: " << msg;
    }
  }
  // Good lines: extra columns ignored, CRLF, blank lines, quoted fields with commas and quotes.
  write_text(tmp / "k.csv", "instance,value,proven,source\r\nc101,320,yes,a, b, c\r\n\r\n\"x,\"\"y\"\"\",7,no,q\n");
  const auto k = runner::read_known((tmp / "k.csv").string());
  ASSERT_EQ(k.size(), 2u);
  EXPECT_EQ(k.at("c101").value, 320.0);
  EXPECT_TRUE(k.at("c101").proven);
  EXPECT_EQ(k.at("x,\"y\"").value, 7.0);
  // Without a proven column every value is a best known one.
  write_text(tmp / "k.csv", "instance,value\nc101,320\n");
  EXPECT_FALSE(runner::read_known((tmp / "k.csv").string()).at("c101").proven);
  // Through the CLI: exit 2, one line naming the file and line.
  write_text(tmp / "bad.csv", head + "c101,solomon,320,perhaps\n");
  write_text(tmp / "s.json", R"({"format": "exsched-suite", "version": 1, "known": ")" + (tmp / "bad.csv").string() +
                                 R"(", "instances": [{"generator": "optw-random", "seeds": [1]}], "backends": ["none"],
    "time_limit_s": 1})");
  const Ran r = cli({"bench", "run", (tmp / "s.json").string(), "-o", (tmp / "r.jsonl").string()}, tmp.path());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(count_lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("bad.csv:2: proven: expected yes or no, got 'perhaps'"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace exsched::bench_test
