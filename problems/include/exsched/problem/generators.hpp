#pragma once
// Seeded instance generators. Same parameters and seed -> identical Problem.
#include <cstdint>
#include <string>

#include "exsched/problem/problem.hpp"

namespace exsched {

enum class ExplorationReward {
  informed,  // Eq. 5 with the robot's observations (none yet: every door worth 1)
  uniform,   // 1.0 per task (the paper's uninformed hill-climbing)
};

/// The world of the paper's Section 6: three floors, three elevators, ~203
/// doors, one exploration task per hallway and direction (a mutex pair), four
/// requests to random offices with random windows, redrawn until jointly feasible.
struct OfficeParams {
  std::uint64_t seed = 1;
  int requests = 4;         // user requests per interval
  double interval = 30.0;   // minutes of operation
  double min_window = 5.0;  // request window length range, minutes
  double max_window = 30.0;
  ExplorationReward exploration_reward = ExplorationReward::informed;
  /// The truth's family: "eq3" (the paper's) or "two-bump" (office/door_model.hpp).
  std::string truth = "eq3";
  /// When set, a door-model file (docs/formats.md) is the truth; no truth is drawn.
  std::string door_model;
  /// Robots sharing the building (1..kMaxRobots), all from the home lobby over
  /// the same interval (with_robots); the requests are the same as for one
  /// robot (drawn jointly feasible for one), so figures compare across teams.
  int robots = 1;
};
/// Section 6.1's interval: the building is office::default_building(), the
/// robot leaves its home (the E1 lobby of floor 8) at 0 and returns by
/// `interval`; the request rewards are the true probabilities (Eq. 3, or the
/// family `truth`, or the file `door_model`) of a truth drawn from `seed`
/// (sampled at every whole minute); requests are
/// redrawn until jointly feasible (exact test). The visit layout is that of
/// office::make_interval_problem() (office/interval_problem.hpp).
/// Throws InputError naming the field ("office.max_window: ...").
Problem generate_office(const OfficeParams& params);

/// A seeded OPTW family for scaling studies: site 0 is the depot at (50, 50),
/// the start and the end; sites 1..`visits` are random points with integer
/// coordinates in [0, 100] (as the Solomon files), each one optional point
/// visit with service time `service`, a constant prize uniform in
/// 1..`max_reward`, and a start window of width `window_width` around a centre
/// uniform in [0, budget], clipped to [0, budget]. Per visit the draws are, in
/// this order: x, y, prize, centre. The robot works over [0, budget]; travel is
/// Euclidean rounded down to 1 decimal (as Solomon OPTW files); the one
/// objective is "prize" (optional_reward). Passes validate(). Throws
/// InputError naming the field ("optw-random.budget: ...").
struct OptwRandomParams {
  std::uint64_t seed = 1;
  int visits = 50;
  double window_width = 100.0;
  double budget = 400.0;
  double service = 10.0;  // service time of every visit
  int max_reward = 10;
};
Problem generate_optw_random(const OptwRandomParams& params);

/// TSPTW instances built as Dumas et al. (1995) built theirs (the n20w20 ...
/// n200w100 sets): every visit required, travel minimised, windows of width
/// 0..`width` around a random tour's arrival times (so the tour fits).
struct TsptwRandomParams {
  std::uint64_t seed = 1;
  int visits = 20;
  double width = 20.0;
};
Problem generate_tsptw_random(const TsptwRandomParams& params);

}  // namespace exsched
