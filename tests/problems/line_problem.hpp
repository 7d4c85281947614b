#pragma once
// The hand-made problem of the checker tests (check_test.cpp, team_test.cpp).
// Sites on a line: H(0) -- A(10) -- B(20); travel = |x difference|. Visits:
//   req   : required point at A, duration 2, window [10, 30], reward 1 - t/100 (piecewise)
//   hall  : optional traversal A -> B, duration 10, reward 3, mutex 0
//   llah  : optional traversal B -> A, duration 10, reward 3, mutex 0
//   late  : optional point at B, window [0, 15], reward 5
// Objectives: the paper's, then travel time.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "exsched/problem/problem.hpp"

namespace exsched::testing {

inline constexpr VisitId kReq{0}, kHall{1}, kLlah{2}, kLate{3};

/// The line problem with `robots` (each with its start, end and interval).
inline Problem line_problem(std::string name, std::vector<Robot> robots) {
  Problem p;
  p.name = std::move(name);
  p.sites = {{"H", 0, 0}, {"A", 10, 0}, {"B", 20, 0}};
  TravelSpec spec;
  spec.kind = TravelSpec::Kind::euclidean;
  spec.decimals = -1;
  p.travel = std::make_shared<Travel>(make_travel(p.sites, spec));
  p.robots = std::move(robots);
  auto visit = [](std::string n, int from, int to, double dur, double o, double c, Reward r, bool req,
                  int mutex) {
    Visit v;
    v.name = std::move(n);
    v.from = SiteId{from};
    v.to = SiteId{to};
    v.duration = dur;
    v.window_open = o;
    v.window_close = c;
    v.reward = std::move(r);
    v.required = req;
    v.mutex = mutex;
    return v;
  };
  p.visits = {visit("req", 1, 1, 2, 10, 30, Reward::piecewise({{0, 1}, {100, 0}}), true, -1),
              visit("hall", 1, 2, 10, 0, 100, Reward::constant(3), false, 0),
              visit("llah", 2, 1, 10, 0, 100, Reward::constant(3), false, 0),
              visit("late", 2, 2, 0, 0, 15, Reward::constant(5), false, -1)};
  p.objectives = Problem::paper_objectives();
  p.objectives.push_back({ObjectiveKind::travel_time, "travel"});
  validate(p);
  return p;
}

}  // namespace exsched::testing
