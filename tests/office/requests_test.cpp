// Request draws, the exact joint-feasibility test (against brute force over
// all orders), and the 500-request test of Section 6.3.2.
#include "exsched/problem/office/requests.hpp"
#include "office_test_util.hpp"
#include "building_lookup.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

namespace exsched::office {
namespace {

using testing::B;

// All orders, each request as early as possible: written apart from the DP.
bool brute_force_feasible(const std::vector<Request>& r, SiteId start, SiteId end, Time length) {
  std::vector<std::size_t> order(r.size());
  std::iota(order.begin(), order.end(), 0);
  do {
    SiteId here = start;
    Time t = 0;
    bool ok = true;
    for (std::size_t i : order) {
      const SiteId s = B().door(r[i].door).site;
      t = std::max(r[i].open, t + B().travel_time(here, s));
      if (t > r[i].close) {
        ok = false;
        break;
      }
      here = s;
    }
    if (ok && t + B().travel_time(here, end) <= length) return true;
  } while (std::next_permutation(order.begin(), order.end()));
  return false;
}

TEST(Requests, DrawnInTheirRanges) {
  std::mt19937_64 rng(1);
  const RequestDrawParams p;
  for (int i = 0; i < 500; ++i) {
    const auto r = draw_requests(B(), rng, p);
    ASSERT_EQ(r.size(), 4u);
    for (const Request& q : r) {
      EXPECT_LT(idx(q.door), 203u);
      EXPECT_GE(q.open, 0.0);
      EXPECT_LE(q.close, 30.0 + 1e-12);
      EXPECT_GE(q.close - q.open, 5.0 - 1e-12);
      EXPECT_LE(q.close - q.open, 30.0);
    }
  }
}

TEST(Requests, ExactFeasibilityAgreesWithBruteForce) {
  // Short windows and five requests make infeasible sets common.
  RequestDrawParams p;
  p.count = 5;
  p.min_window = 1.0;
  p.max_window = 8.0;
  std::mt19937_64 rng(2);
  int feasible = 0, infeasible = 0;
  for (int i = 0; i < 400; ++i) {
    const auto r = draw_requests(B(), rng, p);
    const bool f = requests_feasible(B(), r, B().home(), B().home(), 30.0);
    EXPECT_EQ(f, brute_force_feasible(r, B().home(), B().home(), 30.0)) << "draw " << i;
    (f ? feasible : infeasible) += 1;
  }
  EXPECT_GT(feasible, 20);
  EXPECT_GT(infeasible, 20);
  // No request: only the trip from start to end matters.
  EXPECT_TRUE(requests_feasible(B(), {}, B().home(), B().home(), 0.0));
  EXPECT_FALSE(requests_feasible(B(), {}, B().lobby(7, 0), B().lobby(9, 0), 1.0));
}

TEST(Requests, FeasibleDrawsAreFeasibleAndSeeded) {
  const RequestDrawParams p;
  std::mt19937_64 a(9), b(9);
  for (int i = 0; i < 50; ++i) {
    const auto r = draw_feasible_requests(B(), a, p, B().home(), B().home());
    EXPECT_EQ(r, draw_feasible_requests(B(), b, p, B().home(), B().home()));
    EXPECT_TRUE(brute_force_feasible(r, B().home(), B().home(), 30.0));
  }
  // Floor 7 to floor 9 takes 2.5 minutes: a 2-minute interval never fits.
  RequestDrawParams impossible = p;
  impossible.length = 2.0;
  impossible.min_window = impossible.max_window = 1.0;
  impossible.max_attempts = 50;
  EXPECT_THROW(draw_feasible_requests(B(), a, impossible, B().lobby(7, 0), B().lobby(9, 0)), InputError);
}

TEST(Requests, BadParametersNamed) {
  RequestDrawParams p;
  p.max_window = 40.0;
  try {
    validate(p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("office.max_window"), std::string::npos) << e.what();
  }
  p = {};
  p.min_window = 10;
  p.max_window = 5;
  EXPECT_THROW(validate(p), InputError);
}

TEST(Requests, BestMinuteIsTheModelsArgmaxOverWholeMinutes) {
  const Truth t({DoorTruth{1.0, 12.4, 3.0}});
  EXPECT_EQ(best_minute(t, door_id(0), 3.5, 20.0), 12.0);
  EXPECT_EQ(best_minute(t, door_id(0), 14.2, 20.0), 15.0);  // peak before the window: its first minute
  EXPECT_EQ(best_minute(t, door_id(0), 2.1, 2.9), 2.1);     // no whole minute: the opening
  EXPECT_EQ(best_minute(ConstantModel(1), door_id(0), 3.5, 20.0), 4.0);  // ties: the earliest
}

TEST(Requests, FiveHundredRequestTest) {
  const Truth truth = Truth::draw(203, 5);
  RequestDrawParams p;
  p.count = 500;
  std::mt19937_64 r1(3), r2(3);
  const RequestTestResult perfect = request_test(truth, truth, B(), r1, p);
  EXPECT_EQ(perfect.requests, 500);
  EXPECT_DOUBLE_EQ(perfect.ratio(), 1.0);
  const RequestTestResult blind = request_test(ConstantModel(203), truth, B(), r2, p);
  EXPECT_DOUBLE_EQ(blind.optimal, perfect.optimal);  // same seed: same 500 requests
  EXPECT_LT(blind.ratio(), 0.95);
  EXPECT_GT(blind.ratio(), 0.3);
}

}  // namespace
}  // namespace exsched::office
