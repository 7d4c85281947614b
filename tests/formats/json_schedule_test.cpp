// Schedules in JSON: round trip, names resolved, errors naming the field.
#include <gtest/gtest.h>

#include "exsched/problem/check.hpp"
#include "exsched/problem/formats.hpp"
#include "test_support.hpp"

namespace exsched {
namespace {

using nlohmann::json;

Problem example() {
  return read_problem(testing::source_path("problems/examples/paper-figure3.json").string());
}

VisitId by_name(const Problem& p, const std::string& name) {
  for (std::size_t i = 0; i < p.visits.size(); ++i)
    if (p.visits[i].name == name) return visit_id(i);
  throw std::logic_error("no visit " + name);
}

std::string error_of(const Problem& p, const json& j) {
  try {
    schedule_from_json(p, j, "s.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(JsonSchedule, RoundTrip) {
  const Problem p = example();
  // The paper's answer: L1, T12, T23, L3.
  Schedule s;
  s.routes.push_back({{{by_name(p, "T12"), 0.0}, {by_name(p, "T23"), 5.0 + 1e-12}}});
  const auto j = schedule_to_json(p, s);
  EXPECT_EQ(j["routes"][0][0]["visit"], "T12");
  EXPECT_EQ(j["routes"][0][1]["start"], 5.0 + 1e-12);
  const Schedule back = schedule_from_json(p, json::parse(j.dump()), "s.json");
  EXPECT_EQ(back, s);
  const CheckReport rep = check(p, back);
  EXPECT_TRUE(rep.valid());
  ASSERT_EQ(rep.objective.size(), 3u);
  EXPECT_EQ(rep.objective[2], 6.0);  // exploration reward 2 + 4
}

TEST(JsonSchedule, EmptyRoutesAndSeveralRoutes) {
  const Problem p = example();
  EXPECT_EQ(schedule_from_json(p, json::parse(R"({"routes": [[]]})"), "s.json").routes.size(), 1u);
  // The number of routes is the checker's business, not the reader's.
  const Schedule two = schedule_from_json(p, json::parse(R"({"routes": [[], []]})"), "s.json");
  EXPECT_EQ(two.routes.size(), 2u);
  EXPECT_FALSE(check(p, two).valid());
}

TEST(JsonSchedule, AcceptsAWholeSolutionFile) {
  const Problem p = example();
  const json sol = json::parse(R"({"format": "exsched-solution", "version": 1, "status": "feasible",
      "schedule": {"routes": [[{"visit": "T13", "start": 0}]]}})");
  const Schedule s = schedule_from_json(p, sol, "sol.json");
  ASSERT_EQ(s.routes.at(0).visits.size(), 1u);
  EXPECT_EQ(s.routes[0].visits[0].visit, by_name(p, "T13"));
}

TEST(JsonSchedule, ErrorsNameTheField) {
  const Problem p = example();
  EXPECT_EQ(error_of(p, json::parse(
                            R"({"routes": [[{"visit": "T12", "start": 0}, {"visit": "T99", "start": 5}]]})")),
            "s.json: routes[0][1].visit: unknown visit \"T99\"");
  EXPECT_EQ(error_of(p, json::parse(R"({"routes": [[{"visit": "T12", "start": "zero"}]]})")),
            "s.json: routes[0][0].start: expected a number, got string");
  EXPECT_EQ(error_of(p, json::parse(R"({"routes": [[{"visit": "T12"}]]})")),
            "s.json: routes[0][0].start: missing required field");
  EXPECT_EQ(error_of(p, json::parse(R"({"routes": [[{"visit": "T12", "start": 0, "end": 5}]]})")),
            "s.json: routes[0][0].end: unknown field");
  EXPECT_EQ(error_of(p, json::parse(R"({"route": []})")), "s.json: route: unknown field");
  // A key that is not a plain name is quoted, so the path stays one line and unambiguous.
  EXPECT_EQ(error_of(p, json::parse(R"({"o\n\\\no": 1})")), R"(s.json: ["o\n\\\no"]: unknown field)");
  EXPECT_EQ(error_of(p, json::parse(R"({"routes": [[{"visit": "T12", "start": 0, "a.b": 1}]]})")),
            R"(s.json: routes[0][0]["a.b"]: unknown field)");
  EXPECT_EQ(error_of(p, json::parse(R"({"routes": {}})")), "s.json: routes: expected an array, got object");
  EXPECT_EQ(error_of(p, json::parse(R"({"format": "exsched-solution"})")),
            "s.json: schedule: missing required field");
}

}  // namespace
}  // namespace exsched
