// Paper-scale office gaps (Section 6 intervals, requests scheduled as the
// pipeline does): `ils` and `sails` give checker-valid gap schedules, and in
// total at least as much exploration reward as hill-climbing.
#include <gtest/gtest.h>

#include "exsched/orienteering/insertion.hpp"
#include "exsched/problem/check.hpp"
#include "exsched/problem/generators.hpp"
#include "exsched/solvers/pipeline/earliest.hpp"
#include "exsched/solvers/pipeline/flexibility.hpp"
#include "exsched/solvers/pipeline/gaps.hpp"
#include "exsched/solvers/registry.hpp"

namespace exsched {
namespace {

std::vector<Problem> office_gaps(std::uint64_t seed, ExplorationReward reward) {
  OfficeParams op;
  op.seed = seed;
  op.exploration_reward = reward;
  const Problem p = generate_office(op);
  const RestrictedRequests rr = restrict_requests(p, FlexibilityParams{}, EarliestOptions{});
  EXPECT_EQ(rr.status, Status::optimal) << rr.message;
  const EarliestResult er = schedule_earliest(p, rr.windows);
  UsedVisits used(p);
  for (const ScheduledVisit& sv : er.route) used.take(p, sv.visit);
  std::vector<Problem> out;
  for (const Gap& g : gaps_between(p, er.route)) {
    GapProblem gp = make_gap_problem(p, g, used);
    if (!gp.problem.visits.empty()) out.push_back(std::move(gp.problem));
  }
  return out;
}

TEST(OfficeGaps, ValidAndAtLeastHillClimbingInTotal) {
  std::map<std::string, double> total;
  int gaps = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    for (ExplorationReward er : {ExplorationReward::informed, ExplorationReward::uniform}) {
      for (const Problem& g : office_gaps(seed, er)) {
        ++gaps;
        for (const std::string b : {"hill-climb", "ils", "sails"}) {
          SolveOptions o;
          o.seed = seed;
          if (b == "sails") o.params["max_no_improve"] = "500";
          const Result r = make_gap_solver(b)->solve(g, o);
          ASSERT_TRUE(r.status == Status::feasible || r.status == Status::optimal) << b << ": " << r.message;
          const CheckReport rep = check(g, r.schedule);
          ASSERT_TRUE(rep.valid()) << b << ": " << rep.violations.front().message;
          EXPECT_NEAR(rep.objective.at(0), r.objective.at(0), 1e-9) << b;
          total[b] += rep.objective.at(0);
        }
      }
    }
  }
  ASSERT_GT(gaps, 10);
  EXPECT_GE(total["ils"], total["hill-climb"]);
  EXPECT_GE(total["sails"], total["ils"]);
}

TEST(OfficeGaps, SkippingMisfitsInsertsWhatAFullGreedyInserts) {
  // Office travel is by shortest paths and a traversal takes at least the
  // travel between its ends, so an insertion never makes room for a visit
  // that fitted nowhere before it: with skip_misfits the insertion step
  // builds the same tours as one that tries every candidate in every pass.
  using namespace orienteering;
  int gaps = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    for (const Problem& g : office_gaps(seed, ExplorationReward::informed)) {
      const GapData d(g);
      Solution fast(d), plain(d);
      InsertOptions o;
      o.shift_at_least_duration = true;
      o.skip_misfits = true;
      insert_greedy(fast, Deadline(1e9), o);
      o.skip_misfits = false;
      insert_greedy(plain, Deadline(1e9), o);
      EXPECT_EQ(fast.tour(0).visits(), plain.tour(0).visits()) << "office seed " << seed;
      ++gaps;
    }
  }
  EXPECT_GT(gaps, 30);
}

TEST(OfficeGaps, IlsFindsTheChainThatTheFirstLongHallwayBlocks) {
  // Seed 11's first gap: 3 minutes from the E1 end of floor 8's south
  // hallway. S>SW (11 doors, 1 minute) and N>NW (11 doors) tie at ratio
  // 11^2 / 1 once Shift counts as at least the duration; the paper's ratio
  // and tie-breaking always take S>SW first, which leaves no time for the
  // better chain E1>E2, E2>N, N>NW, NW>SW (23, the optimum `mip` proves).
  // Random tie-breaking finds it, for every seed.
  const std::vector<Problem> gaps = office_gaps(11, ExplorationReward::informed);
  ASSERT_FALSE(gaps.empty());
  const Problem& g = gaps.front();
  ASSERT_EQ(g.visits.size(), 9u);
  SolveOptions no_ties;
  no_ties.params["random_ties"] = "false";
  const Result a = make_gap_solver("ils")->solve(g, no_ties);
  ASSERT_TRUE(check(g, a.schedule).valid());
  EXPECT_DOUBLE_EQ(a.objective.at(0), 16.0);
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    SolveOptions o;
    o.seed = seed;
    const Result r = make_gap_solver("ils")->solve(g, o);
    ASSERT_TRUE(check(g, r.schedule).valid());
    EXPECT_DOUBLE_EQ(r.objective.at(0), 23.0) << "seed " << seed;
  }
}

}  // namespace
}  // namespace exsched
