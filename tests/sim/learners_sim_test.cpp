// The simulation with every learner and truth (docs/learning.md): the same
// seed gives the same bytes whatever the number of threads, the learners
// share the world (same truth, same requests), and the kernel learner's run is
// the paper's.
#include <gtest/gtest.h>

#include <memory>

#include "exsched/problem/office/door_model_file.hpp"
#include "exsched/sim/output.hpp"
#include "exsched/sim/simulate.hpp"
#include "test_support.hpp"

namespace exsched::sim {
namespace {

SimulationConfig small(office::LearnerKind learner, office::TruthFamily truth) {
  SimulationConfig c;
  c.algorithms = resolve_algorithms("informed,uninformed");
  c.trials = 2;
  c.intervals = 6;
  c.seed = 77;
  c.test_every = 3;
  c.test_requests = 50;
  c.learner = learner;
  c.truth = truth;
  return c;
}

TEST(LearnersSim, SameSeedSameBytesForEveryLearnerAndThreadCount) {
  for (auto learner : {office::LearnerKind::kernel, office::LearnerKind::gaussian, office::LearnerKind::spline})
    for (auto truth : {office::TruthFamily::eq3, office::TruthFamily::two_bump}) {
      SimulationConfig c = small(learner, truth);
      c.threads = 1;
      const std::vector<IntervalRecord> rs = simulate(c);
      const std::string one = to_jsonl(c, rs);
      c.threads = 3;
      const std::string three = to_jsonl(c, simulate(c));
      EXPECT_EQ(one, three) << office::to_string(learner) << " " << office::to_string(truth);
      EXPECT_NE(one.find("\"learner\":\"" + office::to_string(learner) + "\""), std::string::npos);
      EXPECT_EQ(summarise(rs).rejected, 0);
    }
}

TEST(LearnersSim, LearnersSeeTheSameWorldAndDifferOnlyInTheirModel) {
  SimulationConfig k = small(office::LearnerKind::kernel, office::TruthFamily::eq3);
  SimulationConfig g = small(office::LearnerKind::gaussian, office::TruthFamily::eq3);
  const auto a = run_trial(k, 0, 0);
  const auto b = run_trial(g, 0, 0);
  ASSERT_EQ(a.size(), b.size());
  // The first interval is planned before any observation: Eq. 5 is the same
  // (no samples), and the request rewards are the two priors, so the
  // first schedules may differ only in the requests' timing. The test requests
  // and the truth are the same: the optimal reward of the test is equal.
  EXPECT_EQ(a[2].test_optimal, b[2].test_optimal);
  bool model_differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) model_differs = model_differs || a[i].model_error != b[i].model_error;
  EXPECT_TRUE(model_differs);
}

TEST(LearnersSim, ADoorModelFileIsEveryTrialsTruth) {
  SimulationConfig c = small(office::LearnerKind::spline, office::TruthFamily::eq3);
  c.door_model = std::make_shared<const office::Truth>(office::read_door_model(
      testing::source_path("tests/data/good/door_model.txt").string(), office::default_building(), 30.0));
  const auto rs = simulate(c);
  EXPECT_EQ(summarise(rs).rejected, 0);
  // Both trials share the truth: the tests' optimal rewards differ only by their requests,
  // and every door but two is 0.5 all the time, so the optimum is near 0.5 a request.
  for (const IntervalRecord& r : rs)
    if (r.success_rate) {
      EXPECT_NEAR(r.test_optimal / 50.0, 0.5, 0.05);
    }
  EXPECT_NE(to_jsonl(c, rs).find("\"truth\":\"door-model\""), std::string::npos);
}

}  // namespace
}  // namespace exsched::sim
