#include "exsched/problem/problem.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace exsched {
namespace {

Problem line_problem() {
  Problem p;
  p.name = "line";
  p.sites = {{"A", 0, 0}, {"B", 3, 4}, {"C", 6, 8}};
  TravelSpec spec;
  spec.kind = TravelSpec::Kind::euclidean;
  spec.decimals = 1;
  p.travel = std::make_shared<Travel>(make_travel(p.sites, spec));
  p.robots = {Robot{"r", SiteId{0}, SiteId{2}, 0, 100}};
  Visit v;
  v.name = "b";
  v.from = v.to = SiteId{1};
  v.duration = 1;
  v.window_open = 0;
  v.window_close = 50;
  v.reward = Reward::constant(1);
  p.visits = {v};
  p.objectives = {{ObjectiveKind::optional_reward, "prize"}};
  return p;
}

TEST(Travel, EuclideanRoundsDown) {
  std::vector<Site> s = {{"a", 0, 0}, {"b", 1, 1}};
  TravelSpec spec;
  spec.kind = TravelSpec::Kind::euclidean;
  spec.decimals = 1;
  const Travel t = make_travel(s, spec);
  EXPECT_DOUBLE_EQ(t.matrix(SiteId{0}, SiteId{1}), 1.4);  // sqrt(2) = 1.414...
  spec.decimals = 2;
  EXPECT_DOUBLE_EQ(make_travel(s, spec).matrix(SiteId{0}, SiteId{1}), 1.41);
  spec.decimals = 0;
  EXPECT_DOUBLE_EQ(make_travel(s, spec).matrix(SiteId{0}, SiteId{1}), 1.0);
  spec.decimals = -1;
  EXPECT_DOUBLE_EQ(make_travel(s, spec).matrix(SiteId{0}, SiteId{1}), std::sqrt(2.0));
}

TEST(Travel, EuclideanKeepsExactDecimals) {
  // 3-4-5 triangle: the distance 5 must not be rounded down to 4.9.
  std::vector<Site> s = {{"a", 0, 0}, {"b", 3, 4}};
  TravelSpec spec;
  spec.kind = TravelSpec::Kind::euclidean;
  spec.decimals = 1;
  EXPECT_DOUBLE_EQ(make_travel(s, spec).matrix(SiteId{0}, SiteId{1}), 5.0);
}

TEST(Travel, GraphIsShortestPaths) {
  std::vector<Site> s = {{"L1"}, {"L2"}, {"L3"}};
  TravelSpec spec;
  spec.kind = TravelSpec::Kind::graph;
  spec.edges = {{SiteId{0}, SiteId{1}, 5}, {SiteId{0}, SiteId{2}, 12}, {SiteId{1}, SiteId{2}, 13}};
  const Travel t = make_travel(s, spec);
  EXPECT_DOUBLE_EQ(t.matrix(SiteId{0}, SiteId{2}), 12);
  EXPECT_DOUBLE_EQ(t.matrix(SiteId{2}, SiteId{1}), 13);
  spec.edges = {{SiteId{0}, SiteId{1}, 5}, {SiteId{1}, SiteId{2}, 1}, {SiteId{0}, SiteId{2}, 12}};
  EXPECT_DOUBLE_EQ(make_travel(s, spec).matrix(SiteId{0}, SiteId{2}), 6);
  spec.edges = {{SiteId{0}, SiteId{7}, 5}};
  EXPECT_THROW(make_travel(s, spec), InputError);
}

TEST(Travel, MatrixSizeMustMatch) {
  std::vector<Site> s = {{"a"}, {"b"}};
  EXPECT_THROW(make_travel(s, TravelSpec{}, TravelMatrix(3)), InputError);
  EXPECT_THROW(make_travel(s, TravelSpec{}, std::nullopt), InputError);
  EXPECT_NO_THROW(make_travel(s, TravelSpec{}, TravelMatrix(2)));
}

void expect_invalid(const Problem& p, const std::string& needle) {
  try {
    validate(p, "t.json");
    FAIL() << "expected InputError mentioning " << needle;
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find(needle), std::string::npos) << w;
    EXPECT_EQ(w.find('\n'), std::string::npos) << "message must be one line: " << w;
    EXPECT_EQ(w.rfind("t.json: ", 0), 0u) << w;
  }
}

TEST(Validate, AcceptsConsistentProblem) { EXPECT_NO_THROW(validate(line_problem())); }

TEST(Validate, NamesTheField) {
  Problem p = line_problem();
  p.visits[0].window_close = -1;
  expect_invalid(p, "visits[0].window");
  p = line_problem();
  p.visits[0].duration = -2;
  expect_invalid(p, "visits[0].duration");
  p = line_problem();
  p.visits[0].from = SiteId{9};
  expect_invalid(p, "visits[0].from");
  p = line_problem();
  p.robots[0].t_end = -1;
  expect_invalid(p, "robots[0].interval");
  p = line_problem();
  p.visits.push_back(p.visits[0]);
  expect_invalid(p, "duplicate name");
  p = line_problem();
  p.objectives.clear();
  expect_invalid(p, "objectives");
  p = line_problem();
  p.visits[0].mutex = -3;
  expect_invalid(p, "visits[0].mutex");
  p = line_problem();
  p.robots.clear();
  expect_invalid(p, "robots");
}

TEST(Validate, RejectsImpossibleRequiredWindow) {
  Problem p = line_problem();
  p.visits[0].required = true;
  EXPECT_NO_THROW(validate(p));
  p.visits[0].window_open = 200;  // after the interval of operation
  p.visits[0].window_close = 300;
  expect_invalid(p, "impossible");
  p = line_problem();
  p.visits[0].required = true;
  p.visits[0].window_close = 4.0;  // cannot even arrive (travel 5) before it closes
  expect_invalid(p, "impossible");
}

TEST(Objectives, SensesAndNames) {
  EXPECT_EQ(sense_of(ObjectiveKind::required_start_sum), Sense::minimize);
  EXPECT_EQ(sense_of(ObjectiveKind::travel_time), Sense::minimize);
  EXPECT_EQ(sense_of(ObjectiveKind::optional_reward), Sense::maximize);
  for (auto k : {ObjectiveKind::required_reward, ObjectiveKind::required_start_sum,
                 ObjectiveKind::optional_reward, ObjectiveKind::total_reward, ObjectiveKind::travel_time})
    EXPECT_EQ(objective_kind_from_string(to_string(k)), k);
  EXPECT_FALSE(objective_kind_from_string("prize").has_value());
  const auto paper = Problem::paper_objectives();
  ASSERT_EQ(paper.size(), 3u);
  EXPECT_EQ(paper[0].kind, ObjectiveKind::required_reward);
  EXPECT_EQ(paper[1].kind, ObjectiveKind::required_start_sum);
  EXPECT_EQ(paper[2].kind, ObjectiveKind::optional_reward);
}

TEST(InputError, MessageIsAlwaysOneLine) {
  const InputError e(std::string("f.txt: name \"a\nb\r\tc\x1b\x7f\" is bad"));
  EXPECT_STREQ(e.what(), "f.txt: name \"a\\nb\\r\\tc\\x1b\\x7f\" is bad");
  EXPECT_STREQ(InputError("plain: message").what(), "plain: message");
}

}  // namespace
}  // namespace exsched
