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
        for (const char* label : {"hill-climb", "ils", "ils-single", "sails"}) {
          const std::string b = label;
          SolveOptions o;
          o.seed = seed;
          std::string backend = b;
          if (b == "sails") o.params["max-no-improve"] = "500";
          if (b == "ils-single") {
            o.params["chain-length"] = "1";  // one visit at a time, the search before chains
            backend = "ils";
          }
          const Result r = make_gap_solver(backend)->solve(g, o);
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
  EXPECT_GE(total["ils-single"], total["hill-climb"]);
  EXPECT_GE(total["sails"], total["ils-single"]);
  // The chain insertion (ils's default) earns more than one visit at a time
  // (and, here, than sails with 500 idle iterations).
  EXPECT_GT(total["ils"], total["ils-single"]);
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
      // The same holds for the chains: one that fits nowhere or holds a
      // visit that may not be added stays out.
      const Chains chains(d, 4);
      o.chains = &chains;
      Solution fast_chains(d), plain_chains(d);
      insert_greedy(plain_chains, Deadline(1e9), o);
      o.skip_misfits = true;
      insert_greedy(fast_chains, Deadline(1e9), o);
      EXPECT_EQ(fast_chains.tour(0).visits(), plain_chains.tour(0).visits()) << "office seed " << seed;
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
  no_ties.params["random-ties"] = "false";
  no_ties.params["chain-length"] = "1";
  const Result a = make_gap_solver("ils")->solve(g, no_ties);
  ASSERT_TRUE(check(g, a.schedule).valid());
  EXPECT_DOUBLE_EQ(a.objective.at(0), 16.0);
  // The chain insertion finds it without random ties too.
  no_ties.params.erase("chain-length");
  const Result c = make_gap_solver("ils")->solve(g, no_ties);
  ASSERT_TRUE(check(g, c.schedule).valid());
  EXPECT_DOUBLE_EQ(c.objective.at(0), 23.0);
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    SolveOptions o;
    o.seed = seed;
    const Result r = make_gap_solver("ils")->solve(g, o);
    ASSERT_TRUE(check(g, r.schedule).valid());
    EXPECT_DOUBLE_EQ(r.objective.at(0), 23.0) << "seed " << seed;
  }
}

TEST(OfficeGaps, ChainLengthOneIsTheSearchBeforeChains) {
  // Per office interval (seeds 1-20, informed reward, solver seed 1, the gaps
  // of results/orienteering/office-gaps.md), the total reward `ils` earned
  // before the chain insertion existed; chain_length=1 must reproduce it.
  const double before[20] = {192, 154, 198, 200, 166, 205, 165, 201, 185, 181,
                             193, 200, 209, 176, 174, 188, 195, 176, 196, 189};
  double single_total = 0, chain_total = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    double single = 0, chained = 0;
    for (const Problem& g : office_gaps(seed, ExplorationReward::informed)) {
      SolveOptions o;
      o.params = {{"chain-length", "1"}};  // one visit at a time
      const Result a = make_gap_solver("ils")->solve(g, o);
      const Result b = make_gap_solver("ils")->solve(g, SolveOptions{});
      ASSERT_TRUE(check(g, a.schedule).valid());
      ASSERT_TRUE(check(g, b.schedule).valid());
      single += a.objective.at(0);
      chained += b.objective.at(0);
    }
    EXPECT_DOUBLE_EQ(single, before[seed - 1]) << "office seed " << seed;
    single_total += single;
    chain_total += chained;
  }
  EXPECT_GT(chain_total, single_total);
}

}  // namespace
}  // namespace exsched
