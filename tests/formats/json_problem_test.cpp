// The native JSON problem format: defaults, every field, round trips, and the
// exact wording of the field-naming errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "exsched/problem/formats.hpp"
#include "problem_testing.hpp"

namespace exsched {
namespace {

using nlohmann::json;

json minimal() {
  return json::parse(R"({
    "format": "exsched-problem", "version": 1,
    "sites": [{"name": "A", "x": 0, "y": 0}, {"name": "B", "x": 3, "y": 4}],
    "travel": {"kind": "euclidean", "decimals": 0},
    "robots": [{"start": "A", "end": "A", "interval": [0, 100]}],
    "visits": [{"name": "v", "from": "B"}]
  })");
}

std::string error_of(const json& j, const std::string& source = "p.json") {
  try {
    problem_from_json(j, source);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(JsonProblem, DefaultsOfOptionalFields) {
  const Problem p = problem_from_json(minimal(), "dir/minimal.json");
  EXPECT_EQ(p.name, "minimal");  // the file stem when "name" is absent
  ASSERT_EQ(p.sites.size(), 2u);
  EXPECT_EQ(p.t(site_id(0), site_id(1)), 5.0);
  ASSERT_EQ(p.robots.size(), 1u);
  EXPECT_EQ(p.robots[0].name, "robot");
  const Visit& v = p.visits.at(0);
  EXPECT_EQ(v.to, v.from);  // a point visit
  EXPECT_EQ(v.duration, 0.0);
  EXPECT_EQ(v.window_open, -kInfTime);  // unbounded
  EXPECT_EQ(v.window_close, kInfTime);
  EXPECT_EQ(v.reward, Reward::constant(0.0));
  EXPECT_FALSE(v.required);
  EXPECT_EQ(v.mutex, -1);
  EXPECT_EQ(p.objectives, Problem::paper_objectives());
}

TEST(JsonProblem, EveryVisitField) {
  json j = minimal();
  j["visits"] = json::parse(R"([
    {"name": "a", "from": "A", "to": "B", "duration": 2.5, "window": [1, 9],
     "reward": {"piecewise": [[0, 1], [10, 3]]}, "required": true, "mutex": "hall"},
    {"name": "b", "from": "B", "to": "A", "window": [null, 50], "reward": 4, "mutex": "hall"},
    {"name": "c", "from": "B", "window": [7, null], "mutex": "other"},
    {"name": "d", "from": "B", "window": null, "mutex": 3}
  ])");
  j["objectives"] = json::parse(R"([{"kind": "total_reward"}, {"kind": "travel_time", "name": "t"}])");
  const Problem p = problem_from_json(j, "p.json");
  const Visit& a = p.visits[0];
  EXPECT_EQ(p.sites[idx(a.to)].name, "B");
  EXPECT_EQ(a.duration, 2.5);
  EXPECT_EQ(a.window_open, 1.0);
  EXPECT_EQ(a.window_close, 9.0);
  EXPECT_DOUBLE_EQ(a.reward.at(5), 2.0);
  EXPECT_TRUE(a.required);
  EXPECT_EQ(p.visits[1].window_open, -kInfTime);
  EXPECT_EQ(p.visits[1].window_close, 50.0);
  EXPECT_EQ(p.visits[2].window_open, 7.0);
  EXPECT_EQ(p.visits[2].window_close, kInfTime);
  // Named groups are numbered after the largest explicit number (3), in order.
  EXPECT_EQ(p.visits[0].mutex, 4);
  EXPECT_EQ(p.visits[1].mutex, 4);
  EXPECT_EQ(p.visits[2].mutex, 5);
  EXPECT_EQ(p.visits[3].mutex, 3);
  ASSERT_EQ(p.objectives.size(), 2u);
  EXPECT_EQ(p.objectives[0].name, "total_reward");  // the kind when "name" is absent
  EXPECT_EQ(p.objectives[1].kind, ObjectiveKind::travel_time);
}

TEST(JsonProblem, MatrixAndGraphTravel) {
  json j = minimal();
  j["travel"] = json::parse(R"({"kind": "matrix", "matrix": [[0, 2.25], [null, 0]]})");
  j["visits"] = json::array();
  j["robots"][0]["end"] = "B";
  const Problem m = problem_from_json(j, "p.json");
  EXPECT_EQ(m.t(site_id(0), site_id(1)), 2.25);
  EXPECT_EQ(m.t(site_id(1), site_id(0)), kInfTime);  // null = unreachable
  const Problem back = testing::json_round_trip(m);
  testing::expect_same_problem(m, back);
  EXPECT_TRUE(problem_to_json(m)["travel"]["matrix"][1][0].is_null());

  j["travel"] = json::parse(R"({"kind": "graph", "edges": [{"a": "A", "b": "B", "time": 7}]})");
  const Problem g = problem_from_json(j, "p.json");
  EXPECT_EQ(g.t(site_id(1), site_id(0)), 7.0);  // undirected
  EXPECT_EQ(g.travel->spec.edges.size(), 1u);
}

TEST(JsonProblem, WriterKeepsTheTravelKind) {
  const Problem p = problem_from_json(minimal(), "p.json");
  const auto out = problem_to_json(p);
  EXPECT_EQ(out["travel"]["kind"], "euclidean");
  EXPECT_EQ(out["travel"]["decimals"], 0);
  EXPECT_FALSE(out["travel"].contains("matrix"));  // recomputed from the sites, never written
  EXPECT_EQ(out["format"], "exsched-problem");
  EXPECT_EQ(out["version"], 1);
}

TEST(JsonProblem, RoundTripOfRandomProblems) {
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Problem p = testing::random_problem(seed);
    testing::expect_same_problem(p, testing::json_round_trip(p));
    if (::testing::Test::HasFailure()) break;
  }
}

TEST(JsonProblem, RoundTripOfTheExample) {
  const Problem p = read_problem(testing::source_path("problems/examples/paper-figure3.json").string());
  testing::expect_same_problem(p, testing::json_round_trip(p));
}

TEST(JsonProblem, RoundTripKeepsDoublesExactly) {
  json j = minimal();
  j["visits"][0]["duration"] = 0.1 + 0.2;  // 0.30000000000000004
  j["sites"][1]["x"] = 1.0 / 3.0;
  const Problem p = problem_from_json(j, "p.json");
  const Problem back = testing::json_round_trip(p);
  EXPECT_EQ(back.visits[0].duration, 0.1 + 0.2);
  EXPECT_EQ(back.sites[1].x, 1.0 / 3.0);
}

TEST(JsonProblem, ErrorsNameTheField) {
  json j = minimal();
  j["visits"][0]["rewrd"] = 1;
  EXPECT_EQ(error_of(j, "fig.json"), "fig.json: visits[0].rewrd: unknown field");

  j = minimal();
  j["visits"][0].erase("from");
  EXPECT_EQ(error_of(j), "p.json: visits[0].from: missing required field");

  j = minimal();
  j["visits"][0]["duration"] = "5";
  EXPECT_EQ(error_of(j), "p.json: visits[0].duration: expected a number, got string");

  j = minimal();
  j["robots"][0]["end"] = "Z";
  EXPECT_EQ(error_of(j), "p.json: robots[0].end: unknown site \"Z\"");

  j = minimal();
  j["version"] = 2;
  EXPECT_EQ(error_of(j), "p.json: version: unsupported version 2 (this build reads version 1)");

  j = minimal();
  j["format"] = "exsched-solution";
  EXPECT_EQ(error_of(j), "p.json: format: expected \"exsched-problem\", got \"exsched-solution\"");

  EXPECT_EQ(error_of(json::array()), "p.json: expected a JSON object, got array");

  j = minimal();
  j["travel"] = json::parse(R"({"kind": "matrix", "matrix": [[0, 1], [1]]})");
  EXPECT_EQ(error_of(j), "p.json: travel.matrix[1]: has 1 entries but there are 2 sites");

  j = minimal();
  j["travel"] = json::parse(R"({"kind": "matrix", "matrix": [[0, -1], [1, 0]]})");
  EXPECT_EQ(error_of(j), "p.json: travel.matrix[0][1]: must be >= 0, got -1");

  j = minimal();
  j["travel"] = json::parse(R"({"kind": "manhattan"})");
  EXPECT_EQ(error_of(j),
            "p.json: travel.kind: unknown travel kind \"manhattan\" (expected matrix, "
            "euclidean or graph)");

  j = minimal();
  j["travel"]["edges"] = json::array();  // a field of another kind
  EXPECT_EQ(error_of(j), "p.json: travel.edges: unknown field");

  j = minimal();
  j["sites"][1]["name"] = "A";
  EXPECT_EQ(error_of(j), "p.json: sites[1].name: duplicate site name \"A\"");

  j = minimal();
  j["visits"][0]["reward"] = json::parse(R"({"piecewise": [[5, 1], [5, 2]]})");
  EXPECT_EQ(error_of(j), "p.json: visits[0].reward.piecewise[1]: breakpoint times must increase strictly");

  j = minimal();
  j["visits"][0]["window"] = json::parse("[1]");
  EXPECT_EQ(error_of(j), "p.json: visits[0].window: expected an array of 2 elements, got 1");

  j = minimal();
  j["visits"][0]["mutex"] = true;
  EXPECT_EQ(error_of(j),
            "p.json: visits[0].mutex: expected a group name (string) or a group number, "
            "got boolean");
}

TEST(JsonProblem, ValidationErrorsNameTheSource) {
  json j = minimal();
  j["visits"][0]["window"] = json::parse("[12, 10]");
  EXPECT_EQ(error_of(j), "p.json: visits[0].window: close 10 < open 12");
  j = minimal();
  j["robots"] = json::array();
  EXPECT_EQ(error_of(j), "p.json: robots: at least one robot is needed, got 0");
}

TEST(JsonProblem, WriterRejectsAmbiguousSiteNames) {
  Problem p = problem_from_json(minimal(), "p.json");
  p.sites[1].name = "A";
  EXPECT_THROW(problem_to_json(p), InputError);
}

}  // namespace
}  // namespace exsched

namespace exsched {
namespace {

// Every JSON problem shown in docs/formats.md reads without error, so the
// documentation cannot drift from the reader.
TEST(JsonProblem, ExamplesInTheDocumentation) {
  std::ifstream in(testing::source_path("docs/formats.md"));
  ASSERT_TRUE(in) << "docs/formats.md missing";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  int problems = 0;
  for (std::size_t at = doc.find("```json\n"); at != std::string::npos; at = doc.find("```json\n", at)) {
    at += 8;
    const std::size_t end = doc.find("```", at);
    ASSERT_NE(end, std::string::npos);
    const std::string block = doc.substr(at, end - at);
    at = end + 3;
    if (block.find("\"exsched-problem\"") == std::string::npos) continue;
    SCOPED_TRACE(block.substr(0, 80));
    EXPECT_NO_THROW(problem_from_json(nlohmann::json::parse(block), "docs/formats.md"));
    ++problems;
  }
  EXPECT_GE(problems, 2);
}

}  // namespace
}  // namespace exsched
