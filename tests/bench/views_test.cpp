// `bench report --view ...`: the per-instance, optw, speedup, gaps, limits and
// anytime views are computed from the records alone.
#include <gtest/gtest.h>

#include "bench_util.hpp"
#include "exsched/problem/types.hpp"
#include "exsched/runner/report.hpp"
#include "exsched/runner/views.hpp"

namespace exsched::bench_test {
namespace {

using ojson = nlohmann::ordered_json;

struct R {
  std::string label, inst;
  double value;
  double time;
  std::string status = "feasible";
  std::uint64_t seed = 1;
  std::size_t repeat = 1;
  ojson known = nullptr;
  bool proven = false;
  ojson bound = nullptr;
  ojson ttb = nullptr;
  ojson trajectory = ojson::array();
  bool valid = true;
};

ojson rec(const R& x, std::size_t index, const std::string& family = "fam") {
  ojson r = {{"format", "exsched-bench-result"},
             {"job", x.label + "|" + x.inst + "|" + std::to_string(x.seed) + "|" + std::to_string(x.repeat)},
             {"index", index}, {"family", family}, {"label", x.label}, {"instance", family + "/" + x.inst},
             {"seed", x.seed}, {"repeat", x.repeat}, {"status", x.status}, {"senses", {"max"}},
             {"solve_time_s", x.time}, {"killed", nullptr}};
  r["objective"] = x.valid ? ojson{{"prize", x.value}} : ojson::object();
  r["check"] = {{"valid", x.valid}};
  r["known"] = x.known;
  r["known_proven"] = x.known.is_null() ? ojson(nullptr) : ojson(x.proven);
  r["gap"] = x.valid && x.known.is_number() ? ojson((x.known.get<double>() - x.value) / x.known.get<double>())
                                            : ojson(nullptr);
  r["bound"] = x.bound;
  r["stats"] = x.ttb.is_null() ? ojson::object() : ojson{{"time_to_best_s", x.ttb}};
  r["trajectory"] = x.trajectory;
  return r;
}

std::vector<ojson> recs(const std::vector<R>& xs) {
  std::vector<ojson> out;
  for (std::size_t i = 0; i < xs.size(); ++i) out.push_back(rec(xs[i], i));
  return out;
}

const runner::Table& find(const std::vector<runner::Table>& ts, const std::string& title) {
  for (const auto& t : ts)
    if (t.title == title) return t;
  static runner::Table none;
  ADD_FAILURE() << "no table " << title;
  return none;
}

std::string cell(const runner::Table& t, std::size_t row, const std::string& col) {
  for (std::size_t c = 0; c < t.head.size(); ++c)
    if (t.head[c] == col) return row < t.rows.size() ? t.rows[row][c] : "?";
  ADD_FAILURE() << "no column " << col << " in " << t.title;
  return "?";
}

TEST(BenchViews, OptwCountsProvenFilesAtKnownGapsAndWrongBounds) {
  // Two files; "a" over two seeds, "m" one exact run per file.
  const auto rs = recs({
      {"a", "c101", 320, 0.5, "feasible", 1, 1, 320, true, nullptr, 0.1},
      {"a", "c101", 310, 0.7, "feasible", 2, 1, 320, true, nullptr, 0.3},
      {"a", "r108", 308, 1.0, "feasible", 1, 1, 308, true, nullptr, 0.2},
      {"a", "r108", 308, 1.0, "feasible", 2, 1, 308, true, nullptr, 0.4},
      {"m", "c101", 320, 3.0, "optimal", 1, 1, 320, true, 320.0},
      {"m", "r108", 300, 60.0, "time_limit", 1, 1, 308, true, 307.0},  // bound below a proven optimum: wrong
  });
  runner::ViewOptions o;
  o.view = "optw";
  const auto ts = runner::make_view(rs, o);
  ASSERT_EQ(ts.size(), 2u);
  const auto& s = find(ts, "fam: summary");
  ASSERT_EQ(s.rows.size(), 2u);
  EXPECT_EQ(cell(s, 0, "backend"), "a");
  EXPECT_EQ(cell(s, 0, "runs"), "4");
  EXPECT_EQ(cell(s, 0, "checker-valid"), "4/4");
  EXPECT_EQ(cell(s, 0, "proven optimal"), "0");
  EXPECT_EQ(cell(s, 0, "files at known (all runs)"), "1/2");
  EXPECT_EQ(cell(s, 0, "files at known (best run)"), "2/2");
  EXPECT_EQ(cell(s, 0, "mean gap %"), "0.78");   // (0 + 3.125 + 0 + 0) / 4
  EXPECT_EQ(cell(s, 0, "worst gap %"), "3.12");
  EXPECT_EQ(cell(s, 0, "mean ttb s"), "0.250");
  EXPECT_EQ(cell(s, 0, "max time s"), "1.000");
  EXPECT_EQ(cell(s, 1, "proven optimal"), "1");
  EXPECT_EQ(cell(s, 1, "proven = known"), "1/1");
  EXPECT_EQ(cell(s, 1, "bound beyond a proven known"), "1");
  EXPECT_EQ(cell(s, 1, "mean ttb s"), "-");
  const auto& p = find(ts, "fam: per instance");
  ASSERT_EQ(p.rows.size(), 2u);
  EXPECT_EQ(cell(p, 0, "instance"), "c101");
  EXPECT_EQ(cell(p, 0, "known"), "320*");
  EXPECT_EQ(cell(p, 0, "a value"), "315.0 (310..320)");
  EXPECT_EQ(cell(p, 0, "a gap %"), "1.56");
  EXPECT_EQ(cell(p, 0, "m value"), "**320** opt");
  EXPECT_EQ(cell(p, 1, "m value"), "300 (time_limit, bound gap 2.3%)");
  EXPECT_EQ(cell(p, 1, "m time s"), "60.000");
  // per-instance is the second table alone.
  o.view = "per-instance";
  const auto pi = runner::make_view(rs, o);
  ASSERT_EQ(pi.size(), 1u);
  EXPECT_EQ(pi[0].rows, p.rows);
}

TEST(BenchViews, SpeedupTakesTheMedianOrMinimumOverRepeatsPerInstance) {
  std::vector<R> xs;
  // Two gaps, three repeats each; b is the baseline.
  for (std::size_t rep = 1; rep <= 3; ++rep) {
    xs.push_back({"a", "g1", 10, 0.001 * static_cast<double>(rep), "optimal", 1, rep});      // 1, 2, 3 ms
    xs.push_back({"b", "g1", 10, 0.010 * static_cast<double>(rep), "optimal", 1, rep});      // 10, 20, 30 ms
    xs.push_back({"a", "g2", 5, 0.004, "optimal", 1, rep});
    xs.push_back({"b", "g2", rep == 1 ? 4.0 : 9.0, 0.002, "time_limit", 1, rep});  // worse first run
  }
  runner::ViewOptions o;
  o.view = "speedup";
  o.baseline = "b";
  auto ts = runner::make_view(recs(xs), o);
  const auto& lat = find(ts, "fam: latency per instance");
  EXPECT_EQ(cell(lat, 0, "instances"), "2");
  EXPECT_EQ(cell(lat, 0, "optimal"), "2/2");
  EXPECT_EQ(cell(lat, 1, "optimal"), "1/2");
  EXPECT_EQ(cell(lat, 0, "median latency ms"), "3.000");  // medians 2 and 4 ms
  EXPECT_EQ(cell(lat, 0, "max latency ms"), "4.000");
  const auto& sp = find(ts, "fam: speed-up over b");
  ASSERT_EQ(sp.rows.size(), 1u);
  EXPECT_EQ(cell(sp, 0, "backend"), "a");
  EXPECT_EQ(cell(sp, 0, "median speed-up"), "5.25x");  // 20/2 = 10 and 2/4 = 0.5
  EXPECT_EQ(cell(sp, 0, "minimum speed-up"), "0.50x");
  bool said = false;
  for (const auto& n : lat.notes) said = said || n.find("b returned a better schedule than a on 0 and a worse one on 1") != std::string::npos;
  EXPECT_TRUE(said);
  o.latency = "min";
  ts = runner::make_view(recs(xs), o);
  EXPECT_EQ(cell(find(ts, "fam: speed-up over b"), 0, "median speed-up"), "5.25x");  // 10/1 and 2/4
  EXPECT_EQ(cell(find(ts, "fam: latency per instance"), 0, "median latency ms"), "2.500");  // minima 1 and 4 ms
}

TEST(BenchViews, GapsMeasureAgainstTheReferenceAndTheBaselinesShortfall) {
  const auto rs = recs({
      {"hc", "g1", 8, 0.001, "feasible", 1, 1, 10, true},
      {"ils", "g1", 10, 0.002, "feasible", 1, 1, 10, true},
      {"hc", "g2", 4, 0.001, "feasible", 1, 1, 4, false},
      {"ils", "g2", 6, 0.003, "feasible", 1, 1, 4, false},  // beats the known value: it becomes the reference
  });
  runner::ViewOptions o;
  o.view = "gaps";
  o.baseline = "hc";
  const auto ts = runner::make_view(rs, o);
  ASSERT_EQ(ts.size(), 1u);
  const auto& t = ts[0];
  EXPECT_EQ(cell(t, 0, "mean value"), "6.000");
  EXPECT_EQ(cell(t, 0, "% of reference"), "75.00");  // 12 / 16
  EXPECT_EQ(cell(t, 0, "at reference"), "0");
  EXPECT_EQ(cell(t, 1, "at reference"), "2");
  EXPECT_EQ(cell(t, 1, "closes % of hc's shortfall"), "100.0");
  EXPECT_EQ(cell(t, 0, "closes % of hc's shortfall"), "0.0");
  EXPECT_EQ(cell(t, 1, "max latency ms"), "3.000");
}

TEST(BenchViews, AnytimeFollowsTheTrajectories) {
  R a{"a", "i", 10, 0.5};
  a.known = 10;
  a.trajectory = ojson::array({ojson::array({0.00005, 5.0}), ojson::array({0.05, 10.0})});
  R b{"b", "i", 8, 0.002};
  b.known = 10;  // no trajectory: its final value from its solve time on
  runner::ViewOptions o;
  o.view = "anytime";
  const auto ts = runner::make_view(recs({a, b}), o);
  ASSERT_EQ(ts.size(), 1u);
  EXPECT_EQ(cell(ts[0], 0, "t=0.0001 s"), "0.500");
  EXPECT_EQ(cell(ts[0], 0, "t=0.1 s"), "1.000");
  EXPECT_EQ(cell(ts[0], 1, "t=0.001 s"), "0.000");
  EXPECT_EQ(cell(ts[0], 1, "t=0.01 s"), "0.800");
}

TEST(BenchViews, TheCliWritesMarkdownAndCsvAndRefusesUnknownViewsAndBaselines) {
  Scratch tmp;
  std::string lines;
  for (const auto& r : recs({{"a", "i1", 10, 0.001, "optimal"}, {"b", "i1", 10, 0.01, "optimal"}})) lines += r.dump() + "\n";
  write_text(tmp / "r.jsonl", lines);
  Ran r = cli({"bench", "report", (tmp / "r.jsonl").string(), "--view", "speedup", "--baseline", "b", "--markdown",
               (tmp / "r.md").string(), "--csv", (tmp / "r.csv").string(), "--note", "made by a test"},
              tmp.path());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("fam: speed-up over b"), std::string::npos) << r.out;
  const std::string md = read_text(tmp / "r.md");
  EXPECT_NE(md.find("made by a test"), std::string::npos) << md;
  EXPECT_NE(md.find("## fam: speed-up over b"), std::string::npos) << md;
  EXPECT_NE(md.find("| a | b | 1 | 10.00x |"), std::string::npos) << md;
  const std::string csv = read_text(tmp / "r.csv");
  EXPECT_NE(csv.find("fam: speed-up over b,a,b,1,10.00x"), std::string::npos) << csv;
  r = cli({"bench", "report", (tmp / "r.jsonl").string(), "--view", "nope"}, tmp.path());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--view: unknown view 'nope'"), std::string::npos) << r.err;
  r = cli({"bench", "report", (tmp / "r.jsonl").string(), "--view", "speedup", "--baseline", "zz"}, tmp.path());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--baseline: no backend label 'zz'"), std::string::npos) << r.err;
  r = cli({"bench", "report", (tmp / "r.jsonl").string(), "--view", "gaps", "--latency", "mean"}, tmp.path());
  EXPECT_EQ(r.code, 2);
}

}  // namespace
}  // namespace exsched::bench_test

namespace exsched::bench_test {
namespace {

TEST(BenchViews, LimitsCountsJobsPastTheTargetPerBackendAndLimit) {
  auto job = [](const std::string& label, const std::string& inst, double limit, double solve, double wall,
                bool killed) {
    ojson r = {{"label", label}, {"instance", inst}, {"family", "f"}, {"time_limit_s", limit},
               {"wall_time_s", wall}, {"killed", killed ? ojson("time") : ojson(nullptr)},
               {"peak_memory_mb", 10.0 * limit + solve}};
    r["solve_time_s"] = killed ? ojson(nullptr) : ojson(solve);
    return r;
  };
  // Target: solve <= 1.05 limit + 0.05. At 1 s: 1.09 is within, 1.11 past.
  const std::vector<ojson> rs = {job("a", "x", 1.0, 1.09, 1.2, false), job("a", "y", 1.0, 1.11, 1.3, false),
                                 job("a", "x", 0.1, 0.02, 0.05, false), job("b", "x", 1.0, 0.0, 6.0, true)};
  runner::ViewOptions o;
  o.view = "limits";
  const auto ts = runner::make_view(rs, o);
  ASSERT_EQ(ts.size(), 1u);
  const runner::Table& t = ts[0];
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(cell(t, 0, "1 s: jobs"), "2");
  EXPECT_EQ(cell(t, 0, "1 s: past target"), "1");
  EXPECT_EQ(cell(t, 0, "1 s: worst solve/limit"), "1.110");
  EXPECT_EQ(cell(t, 0, "1 s: worst on"), "y");
  EXPECT_EQ(cell(t, 0, "0.1 s: worst solve/limit"), "0.200");
  EXPECT_EQ(cell(t, 0, "0.1 s: past target"), "0");
  EXPECT_EQ(cell(t, 0, "1 s: peak MB"), "11");  // the larger of 11.09 and 11.11
  // A killed job has no solve time: its wall time counts.
  EXPECT_EQ(cell(t, 1, "1 s: killed"), "1");
  EXPECT_EQ(cell(t, 1, "1 s: past target"), "1");
  EXPECT_EQ(cell(t, 1, "1 s: worst wall/limit"), "6.000");
  EXPECT_EQ(cell(t, 1, "0.1 s: jobs"), "-");
}

}  // namespace
}  // namespace exsched::bench_test
