#pragma once
// A reward as a function of a start time, as the route timing NLP sees it:
// the exact value a schedule is judged by, and a twice-differentiable version
// of it that Ipopt optimises with exact first and second derivatives.
#include <span>
#include <vector>

#include "exsched/problem/reward.hpp"

namespace exsched::timing {

class Curve {
 public:
  virtual ~Curve() = default;
  /// The value the schedule is judged by (the checker's, for a Problem's reward).
  virtual double exact(Time t) const = 0;
  /// The function Ipopt optimises: value, first and second derivative at t.
  virtual void smooth(Time t, double& value, double& d1, double& d2) const = 0;
  /// Where exact() is not differentiable (sorted); the polish step tries them.
  virtual std::span<const Time> kinks() const { return {}; }
  /// True when the value never changes (nothing to optimise).
  virtual bool is_constant() const { return false; }
};

/// A Problem's Reward: exact() is Reward::at (piecewise linear, clamped). The
/// smooth version replaces each kink b by the quadratic that joins the two
/// lines over [b - h, b + h] (C1, piecewise-constant second derivative), with
/// h = min(`half_width`, 0.45 x the smallest breakpoint spacing); it differs
/// from exact() by at most |slope change| x h / 4, only within h of a kink.
class PiecewiseCurve final : public Curve {
 public:
  explicit PiecewiseCurve(const Reward& r, double half_width = 0.25);
  double exact(Time t) const override { return reward_->at(t); }
  void smooth(Time t, double& value, double& d1, double& d2) const override;
  std::span<const Time> kinks() const override { return kinks_; }
  bool is_constant() const override { return constant_; }
  double half_width() const { return h_; }

 private:
  const Reward* reward_;
  std::vector<Time> kinks_;     // the breakpoints
  std::vector<double> slope_;   // slope_[k]: slope right of breakpoint k (0 after the last)
  double h_ = 0.0;
  bool constant_ = true;
};

/// c + sum_k a_k exp(-(t - mu_k)^2 / (2 sigma_k^2)): Eq. 3's family summed,
/// smooth everywhere (exact() == smooth value). The tests' multi-bump rewards.
class GaussianSumCurve final : public Curve {
 public:
  struct Bump {
    double a = 1.0, mu = 0.0, sigma = 1.0;
  };
  GaussianSumCurve(double c, std::vector<Bump> bumps) : c_(c), bumps_(std::move(bumps)) {}
  double exact(Time t) const override;
  void smooth(Time t, double& value, double& d1, double& d2) const override;
  bool is_constant() const override { return bumps_.empty(); }

 private:
  double c_;
  std::vector<Bump> bumps_;
};

}  // namespace exsched::timing
