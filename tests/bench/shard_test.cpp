// Shards 1/3, 2/3, 3/3 merged equal the unsharded run; merge refuses
// conflicting duplicates; report computes its columns from the records alone.
#include <gtest/gtest.h>

#include <cmath>

#include "bench_util.hpp"
#include "exsched/runner/report.hpp"

namespace exsched::bench_test {
namespace {

const char* kShardSuite = R"({"format": "exsched-suite", "version": 1, "name": "shards",
  "instances": [{"generator": "optw-random", "params": {"visits": [6, 9]}, "seeds": [1, 2, 3]},
                {"generator": "office", "seeds": [1]}],
  "backends": ["none", "hill-climb"], "time_limit_s": 2})";

std::map<std::string, nlohmann::json> outcome_by_job(const std::vector<nlohmann::json>& recs) {
  std::map<std::string, nlohmann::json> m;
  for (const auto& r : recs)
    m[r["job"].get<std::string>()] = {r["index"], r["instance_hash"], r["label"], r["seed"], r["status"],
                                      r["objective"], r["check"]["valid"]};
  return m;
}

TEST(BenchShards, ThreeShardsMergedEqualTheUnshardedRun) {
  Scratch tmp;
  write_text(tmp / "s.json", kShardSuite);
  const std::string s = (tmp / "s.json").string();
  Ran r = cli({"bench", "run", s, "-o", (tmp / "all.jsonl").string(), "--jobs", "2"}, tmp.path());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto all = read_records(tmp / "all.jsonl");
  ASSERT_EQ(all.size(), 14u);  // 7 instances x 2 backends
  std::vector<std::string> parts;
  std::size_t total = 0;
  for (int k = 1; k <= 3; ++k) {
    const auto part = (tmp / ("part" + std::to_string(k) + ".jsonl")).string();
    r = cli({"bench", "run", s, "-o", part, "--shard", std::to_string(k) + "/3"}, tmp.path());
    ASSERT_EQ(r.code, 0) << r.err;
    const auto recs = read_records(part);
    for (const auto& rec : recs) EXPECT_EQ(rec["index"].get<std::size_t>() % 3, static_cast<std::size_t>(k - 1));
    total += recs.size();
    parts.push_back(part);
  }
  EXPECT_EQ(total, all.size()) << "shards must not overlap";
  std::vector<std::string> args{"bench", "merge"};
  args.insert(args.end(), parts.begin(), parts.end());
  args.insert(args.end(), {"-o", (tmp / "merged.jsonl").string()});
  r = cli(args, tmp.path());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto merged = read_records(tmp / "merged.jsonl");
  ASSERT_EQ(merged.size(), all.size());
  // Same jobs, same outcomes (both backends are deterministic), in index order.
  EXPECT_EQ(outcome_by_job(merged), outcome_by_job(all));
  for (std::size_t i = 0; i < merged.size(); ++i) EXPECT_EQ(merged[i]["index"].get<std::size_t>(), i);
  // Merging a file with itself dedupes; the generated instances were cached once.
  r = cli({"bench", "merge", (tmp / "all.jsonl").string(), (tmp / "merged.jsonl").string(), "-o",
           (tmp / "twice.jsonl").string()},
          tmp.path());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_records(tmp / "twice.jsonl").size(), all.size());
  EXPECT_NE(r.err.find("14 duplicate(s) dropped"), std::string::npos) << r.err;
  std::size_t cached = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(tmp / "instances")) ++cached;
  EXPECT_EQ(cached, 7u);
}

TEST(BenchShards, MergeRefusesConflictingDuplicatesAndToleratesATornTail) {
  Scratch tmp;
  const std::string a = R"({"format":"exsched-bench-result","job":"00000000000000aa","index":0,"suite":"x","status":"feasible","objective":{"prize":3}})";
  const std::string b = R"({"format":"exsched-bench-result","job":"00000000000000aa","index":0,"suite":"x","status":"feasible","objective":{"prize":4}})";
  write_text(tmp / "a.jsonl", a + "\n");
  write_text(tmp / "b.jsonl", b + "\n{\"format\":\"exsch");
  Ran r = cli({"bench", "merge", (tmp / "a.jsonl").string(), (tmp / "b.jsonl").string(), "-o", (tmp / "m.jsonl").string()},
              tmp.path());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("conflicting records"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("a.jsonl:1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("b.jsonl:1"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "m.jsonl"));
  write_text(tmp / "c.jsonl", "{not json}\n" + a + "\n");
  r = cli({"bench", "merge", (tmp / "c.jsonl").string(), "-o", (tmp / "m.jsonl").string()}, tmp.path());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("c.jsonl: line 1: not a JSON record"), std::string::npos) << r.err;
}

nlohmann::ordered_json rec(const std::string& family, const std::string& label, const std::string& inst, double prize,
                           bool valid, double t, const std::string& status = "feasible") {
  nlohmann::ordered_json r = {{"format", "exsched-bench-result"}, {"job", family + label + inst + std::to_string(prize)},
                              {"family", family}, {"label", label}, {"instance", inst}, {"status", status},
                              {"senses", {"max"}}, {"solve_time_s", t}, {"killed", nullptr}};
  r["objective"] = valid ? nlohmann::ordered_json{{"prize", prize}} : nlohmann::ordered_json::object();
  r["check"] = {{"valid", valid}};
  r["gap"] = valid ? nlohmann::ordered_json((100.0 - prize) / 100.0) : nlohmann::ordered_json(nullptr);
  return r;
}

TEST(BenchReport, RowsAreComputedFromTheRecords) {
  const std::vector<nlohmann::ordered_json> recs = {
      rec("f", "a", "i1", 100, true, 0.5, "optimal"), rec("f", "b", "i1", 90, true, 0.1),
      rec("f", "a", "i2", 80, true, 1.5), rec("f", "b", "i2", 80, true, 0.2), rec("f", "b", "i3", 0, false, 3.0),
  };
  const auto tables = runner::summarize(recs, 1.0);
  ASSERT_EQ(tables.size(), 1u);
  ASSERT_EQ(tables[0].rows.size(), 2u);
  const auto& a = tables[0].rows[0];
  const auto& b = tables[0].rows[1];
  EXPECT_EQ(a.label, "a");
  EXPECT_EQ(a.jobs, 2u);
  EXPECT_EQ(a.valid, 2u);
  EXPECT_EQ(a.optimal, 1u);
  EXPECT_DOUBLE_EQ(a.mean_objective[0], 90.0);
  EXPECT_DOUBLE_EQ(a.mean_gap, 0.1);
  EXPECT_DOUBLE_EQ(a.worst_gap, 0.2);
  EXPECT_EQ(a.wins, 2u);  // i1 outright, i2 tied
  EXPECT_EQ(b.wins, 1u);  // i2 tied; i3 has no valid run of anyone
  EXPECT_EQ(b.jobs, 3u);
  EXPECT_EQ(b.with_schedule, 3u);
  EXPECT_EQ(b.valid, 2u);
  EXPECT_DOUBLE_EQ(b.max_time_s, 3.0);
  EXPECT_NEAR(a.sgm_time_s, std::sqrt(1.5 * 2.5) - 1.0, 1e-12);
  EXPECT_NEAR(runner::shifted_geometric_mean({0.0, 0.0}, 1.0), 0.0, 1e-12);
  EXPECT_NEAR(runner::shifted_geometric_mean({1.0, 4.0}, 0.0), 2.0, 1e-12);
}

TEST(BenchReport, PrintsTablesWritesMarkdownAndCsvAndFlagsRejectedSchedules) {
  Scratch tmp;
  std::string lines;
  for (const auto& r : {rec("fam", "a", "i1", 100, true, 0.5), rec("fam", "b", "i1", 90, true, 0.1)}) lines += r.dump() + "\n";
  write_text(tmp / "r.jsonl", lines);
  Ran r = cli({"bench", "report", (tmp / "r.jsonl").string(), "--markdown", (tmp / "r.md").string(), "--csv",
               (tmp / "r.csv").string(), "--note", "made by a test"},
              tmp.path());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("fam  (objectives: prize (max))"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("+0.00%"), std::string::npos) << r.out;
  const std::string md = read_text(tmp / "r.md");
  EXPECT_NE(md.find("## fam"), std::string::npos);
  EXPECT_NE(md.find("made by a test"), std::string::npos);
  EXPECT_NE(md.find("| a | 1 | 100% | 100% |"), std::string::npos) << md;
  EXPECT_EQ(count_lines(read_text(tmp / "r.csv")), 3u);
  // A schedule the checker rejected: the report says so and exits 1.
  write_text(tmp / "bad.jsonl", lines + rec("fam", "c", "i1", 0, false, 0.1).dump() + "\n");
  r = cli({"bench", "report", (tmp / "bad.jsonl").string()}, tmp.path());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("rejected by the checker"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace exsched::bench_test
