// The fitted door learners (docs/learning.md): the likelihoods' gradients
// against finite differences, the maximum-likelihood fits against known
// curves, refits only of doors with new observations, and Eq. 5 kept the same
// for every learner.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "exsched/problem/office/door_learner.hpp"
#include "exsched/problem/office/gaussian_learner.hpp"
#include "exsched/problem/office/learner.hpp"
#include "exsched/problem/office/seeded_random.hpp"
#include "exsched/problem/office/spline_learner.hpp"
#include "test_support.hpp"

namespace exsched::office {
namespace {

// n observations of door 0 of `truth` at uniform random minutes in [0, 30].
std::vector<Observation> sample(const Truth& truth, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Observation> obs;
  for (int i = 0; i < n; ++i) {
    const double t = uniform_real(rng, 0.0, 30.0);
    obs.push_back({t, truth.observe(door_id(0), t, rng)});
  }
  return obs;
}

double max_curve_gap(const DoorOpenModel& a, const DoorOpenModel& b) {
  double gap = 0.0;
  for (double t = 0.0; t <= 30.0; t += 0.25) gap = std::max(gap, std::abs(a.p_open(door_id(0), t) - b.p_open(door_id(0), t)));
  return gap;
}

TEST(GaussianLikelihood, GradientMatchesFiniteDifferences) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<WeightedLabel> terms;
    for (int i = 0; i < 40; ++i)  // labels 0 and 1, and fractional prior-like targets
      terms.push_back({uniform_real(rng, 0, 30), i % 3 == 2 ? uniform01(rng) : double(i % 3), uniform_real(rng, 0.1, 1.0)});
    const DoorTruth x{uniform_real(rng, 0.75, 0.99), uniform_real(rng, 0, 30), uniform_real(rng, 2, 17)};
    double g[3];
    gaussian_log_likelihood(x, terms, g);
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-6;
      DoorTruth lo = x, hi = x;
      double* plo = k == 0 ? &lo.a : k == 1 ? &lo.mu : &lo.sigma;
      double* phi = k == 0 ? &hi.a : k == 1 ? &hi.mu : &hi.sigma;
      *plo -= h;
      *phi += h;
      const double fd = (gaussian_log_likelihood(hi, terms, nullptr) - gaussian_log_likelihood(lo, terms, nullptr)) / (2 * h);
      EXPECT_NEAR(g[k], fd, 1e-5 * std::max(1.0, std::abs(fd))) << "trial " << trial << " parameter " << k;
    }
  }
}

TEST(SplineLikelihood, GradientMatchesFiniteDifferences) {
  const SplineBasis basis(30.0, 6);
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<SplineTerm> terms;
    for (int i = 0; i < 40; ++i) {
      SplineTerm t;
      t.first = basis.eval(uniform_real(rng, 0, 30), t.b);
      t.y = i % 3 == 2 ? uniform01(rng) : double(i % 3);
      t.w = uniform_real(rng, 0.1, 1.0);
      terms.push_back(t);
    }
    std::vector<double> c(static_cast<std::size_t>(basis.size()));
    for (double& x : c) x = uniform_real(rng, -4, 4);
    std::vector<double> g(c.size());
    spline_log_posterior(c, terms, basis.roughness(), 2.5, g.data());
    for (std::size_t k = 0; k < c.size(); ++k) {
      const double h = 1e-6;
      std::vector<double> lo = c, hi = c;
      lo[k] -= h;
      hi[k] += h;
      const double fd = (spline_log_posterior(hi, terms, basis.roughness(), 2.5, nullptr) -
                         spline_log_posterior(lo, terms, basis.roughness(), 2.5, nullptr)) / (2 * h);
      EXPECT_NEAR(g[k], fd, 1e-5 * std::max(1.0, std::abs(fd))) << "trial " << trial << " coefficient " << k;
    }
  }
}

TEST(SplineBasis, PartitionOfUnityAndExactRoughness) {
  const SplineBasis basis(30.0, 6);
  for (double t = 0.0; t <= 30.0; t += 0.7) {
    std::array<double, 4> b{};
    basis.eval(t, b);
    EXPECT_NEAR(b[0] + b[1] + b[2] + b[3], 1.0, 1e-12) << t;
  }
  // s(t) = t^2 / 2 has s'' = 1: its B-spline coefficients (uniform knots, h = 5)
  // are c_j = x_j^2 / 2 - h^2 / 6 at the knots x_j = (j - 1) h; the roughness is 30.
  std::vector<double> c(static_cast<std::size_t>(basis.size()));
  for (std::size_t j = 0; j < c.size(); ++j) {
    const double x = (static_cast<double>(j) - 1.0) * 5.0;
    c[j] = x * x / 2.0 - 25.0 / 6.0;
  }
  const std::size_t n = c.size();
  double r = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) r += c[i] * basis.roughness()[i * n + j] * c[j];
  EXPECT_NEAR(r, 30.0, 1e-9);
}

// Tolerance at 2,000 observations (uniform minutes, seeds 11..13): a within
// 0.06, mu within 0.5 minutes, sigma within 0.7 minutes, and the curve within
// 0.06 of the truth everywhere.
TEST(GaussianLearner, RecoversKnownParametersFrom2000Observations) {
  const DoorTruth cases[] = {{0.9, 12.0, 4.0}, {0.8, 24.5, 8.0}, {1.0, 3.0, 2.5}};
  std::uint64_t seed = 11;
  for (const DoorTruth& want : cases) {
    const Truth truth({want});
    GaussianLearner l(1);
    for (const Observation& o : sample(truth, 2000, seed++)) l.observe(door_id(0), o.t, o.open);
    l.refit();
    const DoorTruth& got = l.params(door_id(0));
    EXPECT_NEAR(got.a, want.a, 0.06) << want.mu;
    EXPECT_NEAR(got.mu, want.mu, 0.5) << want.mu;
    EXPECT_NEAR(got.sigma, want.sigma, 0.7) << want.mu;
    EXPECT_LT(max_curve_gap(l, truth), 0.06) << want.mu;
  }
}

TEST(GaussianLearner, TheFigureScriptsPriorCurveIsThisOne) {
  // scripts/learner_figures.py rebuilds the prior mean curve in numpy for its
  // Eq. 3 reference (eq3_limits); this holds the two the same.
  const std::string cmd = "cd " + exsched::testing::source_path("scripts").string() +
                          " && /usr/bin/python3 -c 'import learner_figures as f; "
                          "print(\" \".join(repr(float(x)) for x in f.eq3_prior_mean()))' 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr) << cmd;
  std::string text;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p) != nullptr) text += buf;
  ASSERT_EQ(::pclose(p), 0) << text;
  std::istringstream in(text);
  std::vector<double> script;
  for (double v = 0; in >> v;) script.push_back(v);
  const std::vector<double> prior = eq3_prior_mean(TruthRanges{}, 30);
  ASSERT_EQ(script.size(), prior.size()) << text;
  for (std::size_t m = 0; m < prior.size(); ++m) EXPECT_NEAR(script[m], prior[m], 1e-12) << "minute " << m;
}

TEST(GaussianLearner, WithoutObservationsFitsThePriorMeanCurve) {
  const GaussianLearner l(2);
  const std::vector<double> prior = eq3_prior_mean(TruthRanges{}, 30);
  // The prior mean curve is symmetric about minute 15 and peaks there.
  EXPECT_NEAR(prior[0], prior[30], 1e-12);
  EXPECT_GT(prior[15], prior[0]);
  EXPECT_EQ(l.params(door_id(0)), l.params(door_id(1)));
  // The prior mean (at most 0.56) is flatter and lower than any Eq. 3 curve
  // (a >= 0.75): the fit is the lowest, widest member of the family.
  EXPECT_LT(prior[15], 0.6);
  EXPECT_NEAR(l.params(door_id(0)).a, 0.75, 1e-6);
  EXPECT_NEAR(l.params(door_id(0)).mu, 15.0, 1e-3);
}

// Tolerance at 2,000 observations: the spline curve within 0.04 of a two-bump
// truth on average over the minutes and within 0.15 everywhere (the roughness
// penalty flattens the peaks a little); Eq. 4 on the same data is three times
// further off.
TEST(SplineLearner, RecoversATwoBumpCurveFrom2000Observations) {
  const Truth truth = Truth::two_bump({{{0.9, 6.0, 3.0}, {0.8, 23.0, 4.0}}});
  SplineLearner l(1);
  Learner kernel(1);
  for (const Observation& o : sample(truth, 2000, 21)) {
    l.observe(door_id(0), o.t, o.open);
    kernel.observe(door_id(0), o.t, o.open);
  }
  l.refit();
  EXPECT_LT(max_curve_gap(l, truth), 0.15);
  EXPECT_LT(mean_abs_error(l, truth), 0.04);
  EXPECT_LT(3.0 * mean_abs_error(l, truth), mean_abs_error(kernel, truth));
}

TEST(FittedLearners, RefitOnlyDoorsWithNewObservations) {
  for (LearnerKind k : {LearnerKind::gaussian, LearnerKind::spline}) {
    const auto l = make_learner(k, 5);
    auto* f = dynamic_cast<FittedLearner*>(l.get());
    ASSERT_NE(f, nullptr);
    l->observe(door_id(1), 3.0, true);
    l->observe(door_id(3), 9.5, false);
    l->observe(door_id(3), 10.0, false);
    l->refit();
    EXPECT_EQ(f->fits(), 2U) << to_string(k);
    const double before = l->p_open(door_id(3), 10.0);
    l->refit();  // nothing new
    EXPECT_EQ(f->fits(), 2U) << to_string(k);
    l->observe(door_id(1), 4.0, true);
    EXPECT_EQ(l->p_open(door_id(3), 10.0), before);  // a model changes only at refit()
    l->refit();
    EXPECT_EQ(f->fits(), 3U) << to_string(k);
  }
}

TEST(FittedLearners, CacheAndEq5AreThoseOfTheSamples) {
  const Truth truth = Truth::draw(4, 8);
  std::mt19937_64 rng(8);
  std::vector<std::unique_ptr<DoorLearner>> ls;
  for (LearnerKind k : {LearnerKind::kernel, LearnerKind::gaussian, LearnerKind::spline}) ls.push_back(make_learner(k, 4));
  for (int i = 0; i < 200; ++i) {
    const DoorId d = door_id(uniform_index(rng, 4));
    const double t = uniform_real(rng, 0, 30);
    const bool open = truth.observe(d, t, rng);
    for (auto& l : ls) l->observe(d, t, open);
  }
  for (auto& l : ls) {
    l->refit();
    for (std::size_t d = 0; d < 4; ++d)
      for (int m = 0; m <= 30; ++m) {
        EXPECT_EQ(l->p_open(door_id(d), m), l->p_open_at_minute(door_id(d), m));
        // Eq. 5 comes from the same observations whatever the learner.
        EXPECT_EQ(l->samples().explore_reward_at_minute(door_id(d), m),
                  ls.front()->samples().explore_reward_at_minute(door_id(d), m));
        const double p = l->p_open(door_id(d), m + 0.5);
        EXPECT_TRUE(p >= 0.0 && p <= 1.0);
      }
  }
}

TEST(LearnerKind, NamesRoundTripAndUnknownIsAnInputError) {
  for (LearnerKind k : {LearnerKind::kernel, LearnerKind::gaussian, LearnerKind::spline})
    EXPECT_EQ(parse_learner_kind(to_string(k)), k);
  try {
    parse_learner_kind("svm");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--learner: unknown learner 'svm' (known: kernel, gaussian, spline)");
  }
}

}  // namespace
}  // namespace exsched::office
