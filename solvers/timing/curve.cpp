// Curves for the route timing NLP: a Problem's piecewise-linear reward with
// its kinks smoothed for Ipopt, and sums of Gaussians.
#include "exsched/solvers/timing/curve.hpp"

#include <algorithm>
#include <cmath>

namespace exsched::timing {

PiecewiseCurve::PiecewiseCurve(const Reward& r, double half_width) : reward_(&r) {
  const auto& p = r.points();
  if (p.size() <= 1) return;
  double min_gap = kInfTime;
  for (std::size_t k = 0; k < p.size(); ++k) {
    kinks_.push_back(p[k].t);
    slope_.push_back(k + 1 < p.size() ? (p[k + 1].value - p[k].value) / (p[k + 1].t - p[k].t) : 0.0);
    if (k + 1 < p.size()) min_gap = std::min(min_gap, p[k + 1].t - p[k].t);
    if (k > 0 && p[k].value != p[0].value) constant_ = false;
  }
  h_ = std::max(0.0, std::min(half_width, 0.45 * min_gap));
}

void PiecewiseCurve::smooth(Time t, double& value, double& d1, double& d2) const {
  d2 = 0.0;
  if (constant_) {
    value = reward_->at(t);
    d1 = 0.0;
    return;
  }
  // The kink nearest to t (kinks are at least 2h apart, so at most one is within h).
  const auto it = std::lower_bound(kinks_.begin(), kinks_.end(), t);
  std::size_t k = static_cast<std::size_t>(it - kinks_.begin());
  if (k == kinks_.size() || (k > 0 && t - kinks_[k - 1] < kinks_[k] - t)) --k;
  const double left = k == 0 ? 0.0 : slope_[k - 1];
  const double right = slope_[k];
  if (h_ > 0.0 && std::abs(t - kinks_[k]) < h_) {
    const double a = kinks_[k] - h_;
    const double u = t - a;
    const double jump = right - left;
    value = reward_->at(a) + left * u + jump * u * u / (4.0 * h_);
    d1 = left + jump * u / (2.0 * h_);
    d2 = jump / (2.0 * h_);
    return;
  }
  value = reward_->at(t);
  d1 = t < kinks_[k] ? left : right;
}

double GaussianSumCurve::exact(Time t) const {
  double v = c_;
  for (const Bump& b : bumps_) {
    const double z = (t - b.mu) / b.sigma;
    v += b.a * std::exp(-0.5 * z * z);
  }
  return v;
}

void GaussianSumCurve::smooth(Time t, double& value, double& d1, double& d2) const {
  value = c_;
  d1 = 0.0;
  d2 = 0.0;
  for (const Bump& b : bumps_) {
    const double z = (t - b.mu) / b.sigma;
    const double g = b.a * std::exp(-0.5 * z * z);
    value += g;
    d1 += -g * z / b.sigma;
    d2 += g * (z * z - 1.0) / (b.sigma * b.sigma);
  }
}

}  // namespace exsched::timing
