#pragma once
// `learner=spline`: per door, p(t) = logistic(s(t)) with s a uniform cubic
// B-spline on the interval; its coefficients maximise the Bernoulli
// likelihood of the door's observations minus a roughness penalty
// lambda * integral of s''(t)^2, plus a weak pull towards p = 0.5
// (docs/learning.md). The objective is concave in the coefficients: one start
// (the previous fit) suffices. NLopt's L-BFGS with analytic gradients.
#include <array>
#include <span>
#include <vector>

#include "exsched/problem/office/fitted_learner.hpp"

namespace exsched::office {

struct SplineLearnerOptions {
  int segments = 10;          // knot spans over the interval: segments + 3 coefficients
  double roughness = 3.0;     // lambda
  double prior_weight = 2.0;  // pseudo-observations at p = 0.5, spread over the minutes
  double bound = 20.0;        // |coefficient| <= bound (p within about 2e-9 of 0 and 1)
  int max_evals = 300;
  double xtol_rel = 1e-4;
  double ftol_rel = 1e-7;
};

/// The uniform cubic B-spline basis on [0, length] with `segments` spans.
class SplineBasis {
 public:
  SplineBasis(double length, int segments);
  int size() const { return segments_ + 3; }
  /// The first of the four basis functions non-zero at t (clamped into
  /// [0, length]) and their values.
  int eval(Time t, std::array<double, 4>& b) const;
  /// The roughness matrix: integral over [0, length] of s''(t)^2 = c' R c (row-major, size() x size()).
  const std::vector<double>& roughness() const { return rough_; }

 private:
  double length_;
  int segments_;
  double h_;
  std::vector<double> rough_;
};

/// One observation on the basis: the first basis index, the four values, the label and weight.
struct SplineTerm {
  int first = 0;
  std::array<double, 4> b{};
  double y = 0.0;
  double w = 1.0;
};

/// sum_i w_i (y_i s_i - log(1 + e^{s_i})) - lambda c' R c, s_i = sum_k c_{first+k} b_k;
/// `grad` (size c.size()) receives the gradient when non-null.
double spline_log_posterior(std::span<const double> c, std::span<const SplineTerm> terms,
                            const std::vector<double>& rough, double lambda, double* grad);

class SplineLearner final : public FittedLearner {
 public:
  explicit SplineLearner(std::size_t doors, int minutes = 30, SplineLearnerOptions options = {});
  LearnerKind kind() const override { return LearnerKind::spline; }
  std::span<const double> coefficients(DoorId door) const;
  const SplineBasis& basis() const { return basis_; }

 protected:
  void fit_door(DoorId door, std::span<const Observation> obs) override;
  double curve(DoorId door, Time t) const override;

 private:
  SplineLearnerOptions options_;
  SplineBasis basis_;
  std::vector<SplineTerm> prior_;             // the pseudo-observations
  std::vector<std::vector<SplineTerm>> obs_;  // each door's observations on the basis, in order
  std::vector<double> coef_;                  // [door * basis.size() + k]
};

}  // namespace exsched::office
