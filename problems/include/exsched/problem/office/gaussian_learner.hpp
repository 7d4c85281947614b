#pragma once
// `learner=gaussian`: per door, the Eq. 3 curve p(t) = a exp(-(t - mu)^2 /
// (2 sigma^2)) whose (a, mu, sigma), inside Eq. 3's ranges, maximise the
// Bernoulli likelihood of the door's observations plus a weak prior (docs/learning.md).
// NLopt's L-BFGS with bounds and analytic gradients, from several starts.
#include <span>
#include <vector>

#include "exsched/problem/office/fitted_learner.hpp"

namespace exsched::office {

/// One weighted Bernoulli term of an objective: label y in [0, 1] (an
/// observation's 0 or 1, or a prior's fractional target) at minute t.
struct WeightedLabel {
  Time t = 0.0;
  double y = 0.0;
  double w = 1.0;
};

struct GaussianLearnerOptions {
  TruthRanges ranges;         // the box of (a, mu, sigma): Eq. 3's
  int starts = 7;             // mu values of the coarse start grid (times two sigma values)
  int local_starts = 1;       // L-BFGS runs from the best grid points (plus one from the previous fit)
  double prior_weight = 0.5;  // pseudo-observations at the prior mean curve, spread over the minutes
  int max_evals = 200;        // per start
  double xtol_rel = 1e-6;
  double ftol_rel = 1e-10;
};

/// Probabilities are clamped to [kClamp, 1 - kClamp] inside the logarithms.
inline constexpr double kGaussianClamp = 1e-9;

/// sum_i w_i (y_i log p(t_i) + (1 - y_i) log(1 - p(t_i))) for Eq. 3 with
/// parameters x = (a, mu, sigma); when `grad` is non-null it receives the
/// three partial derivatives (zero for a term whose p is clamped).
double gaussian_log_likelihood(const DoorTruth& x, std::span<const WeightedLabel> terms, double* grad);

/// Eq. 3's mean curve over `ranges` (a, mu, sigma uniform and independent) at
/// whole minutes 0..minutes: the prior the Gaussian learner shrinks towards.
std::vector<double> eq3_prior_mean(const TruthRanges& ranges, int minutes);

class GaussianLearner final : public FittedLearner {
 public:
  explicit GaussianLearner(std::size_t doors, int minutes = 30, GaussianLearnerOptions options = {});
  LearnerKind kind() const override { return LearnerKind::gaussian; }
  const DoorTruth& params(DoorId door) const { return fit_[idx(door)]; }

  /// The maximum of the penalised likelihood over the box from the starts
  /// (mu grid, and `previous` when given); `previous` (or the box's centre)
  /// when every start fails.
  static DoorTruth fit(std::span<const Observation> obs, const DoorTruth* previous,
                       const GaussianLearnerOptions& options, std::span<const double> prior_curve);

 protected:
  void fit_door(DoorId door, std::span<const Observation> obs) override;
  double curve(DoorId door, Time t) const override;

 private:
  GaussianLearnerOptions options_;
  std::vector<double> prior_;  // eq3_prior_mean at minutes 0..minutes
  std::vector<DoorTruth> fit_;
};

}  // namespace exsched::office
