// learner=spline: penalised logistic B-spline per door by NLopt (docs/learning.md).
#include "exsched/problem/office/spline_learner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>

namespace exsched::office {

namespace {

// Second derivatives (times h^2) of the four uniform cubic pieces at u in [0, 1].
std::array<double, 4> second(double u) { return {1.0 - u, 3.0 * u - 2.0, 1.0 - 3.0 * u, u}; }

double logistic(double s) { return s >= 0 ? 1.0 / (1.0 + std::exp(-s)) : std::exp(s) / (1.0 + std::exp(s)); }

}  // namespace

SplineBasis::SplineBasis(double length, int segments)
    : length_(length > 0 ? length : 1.0), segments_(std::max(segments, 1)), h_(length_ / segments_) {
  const int n = size();
  rough_.assign(static_cast<std::size_t>(n * n), 0.0);
  // s'' is linear on each span: two-point Gauss-Legendre integrates its square exactly.
  const double g = 0.5 / std::sqrt(3.0);
  const double scale = 1.0 / (h_ * h_ * h_);  // (1/h^2)^2 from s'', h from dt
  for (int s = 0; s < segments_; ++s)
    for (double u : {0.5 - g, 0.5 + g}) {
      const std::array<double, 4> d = second(u);
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          rough_[static_cast<std::size_t>((s + i) * n + (s + j))] += 0.5 * scale * d[static_cast<std::size_t>(i)] *
                                                                   d[static_cast<std::size_t>(j)];
    }
}

int SplineBasis::eval(Time t, std::array<double, 4>& b) const {
  const double x = std::clamp(t, 0.0, length_) / h_;
  const int s = std::min(static_cast<int>(x), segments_ - 1);
  const double u = x - s, v = 1.0 - u;
  b = {v * v * v / 6.0, (3.0 * u * u * u - 6.0 * u * u + 4.0) / 6.0,
       (-3.0 * u * u * u + 3.0 * u * u + 3.0 * u + 1.0) / 6.0, u * u * u / 6.0};
  return s;
}

double spline_log_posterior(std::span<const double> c, std::span<const SplineTerm> terms,
                            const std::vector<double>& rough, double lambda, double* grad) {
  const std::size_t n = c.size();
  if (grad) std::fill(grad, grad + n, 0.0);
  double v = 0.0;
  for (const SplineTerm& t : terms) {
    const double* cc = c.data() + t.first;
    const double s = cc[0] * t.b[0] + cc[1] * t.b[1] + cc[2] * t.b[2] + cc[3] * t.b[3];
    // One exponential for both: e = exp(-|s|), softplus(s) = max(s, 0) + log1p(e),
    // logistic(s) = 1 / (1 + e) for s >= 0 and e / (1 + e) otherwise.
    const double e = std::exp(-std::abs(s));
    v += t.w * (t.y * s - (std::max(s, 0.0) + std::log1p(e)));
    if (!grad) continue;
    const double r = t.w * (t.y - (s >= 0 ? 1.0 : e) / (1.0 + e));
    for (int k = 0; k < 4; ++k) grad[t.first + k] += r * t.b[static_cast<std::size_t>(k)];
  }
  for (std::size_t i = 0; i < n; ++i) {
    double rc = 0.0;  // (R c)_i
    for (std::size_t j = 0; j < n; ++j) rc += rough[i * n + j] * c[j];
    v -= lambda * c[i] * rc;
    if (grad) grad[i] -= 2.0 * lambda * rc;  // R is symmetric
  }
  return v;
}

namespace {

struct Data {
  std::vector<SplineTerm> terms;
  const std::vector<double>* rough = nullptr;
  double lambda = 0.0;
};

double posterior_for_nlopt(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  const auto* d = static_cast<const Data*>(data);
  return spline_log_posterior(x, d->terms, *d->rough, d->lambda, grad.empty() ? nullptr : grad.data());
}

}  // namespace

SplineLearner::SplineLearner(std::size_t doors, int minutes, SplineLearnerOptions options)
    : FittedLearner(doors, minutes),
      options_(options),
      basis_(static_cast<double>(samples().minutes()), options.segments),
      obs_(doors),
      coef_(doors * static_cast<std::size_t>(basis_.size()), 0.0) {
  const int m1 = samples().minutes() + 1;
  for (int m = 0; m < m1; ++m) {
    SplineTerm t;
    t.first = basis_.eval(m, t.b);
    t.y = 0.5;
    t.w = options_.prior_weight / m1;
    if (t.w > 0) prior_.push_back(t);
  }
  for (std::size_t d = 0; d < doors; ++d) refresh_cache(door_id(d));  // s = 0: p = 0.5
}

std::span<const double> SplineLearner::coefficients(DoorId door) const {
  const auto n = static_cast<std::size_t>(basis_.size());
  return {coef_.data() + idx(door) * n, n};
}

void SplineLearner::fit_door(DoorId door, std::span<const Observation> obs) {
  std::vector<SplineTerm>& mine = obs_[idx(door)];
  for (std::size_t i = mine.size(); i < obs.size(); ++i) {  // the new observations onto the basis
    SplineTerm t;
    t.first = basis_.eval(obs[i].t, t.b);
    t.y = obs[i].open ? 1.0 : 0.0;
    mine.push_back(t);
  }
  Data data;
  data.terms = mine;
  data.terms.insert(data.terms.end(), prior_.begin(), prior_.end());
  data.rough = &basis_.roughness();
  data.lambda = options_.roughness;

  const auto n = static_cast<std::size_t>(basis_.size());
  double* c = coef_.data() + idx(door) * n;
  std::vector<double> x(c, c + n);  // warm start: the previous fit
  nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(n));
  opt.set_lower_bounds(-options_.bound);
  opt.set_upper_bounds(options_.bound);
  opt.set_max_objective(posterior_for_nlopt, &data);
  opt.set_xtol_rel(options_.xtol_rel);
  opt.set_ftol_rel(options_.ftol_rel);
  opt.set_maxeval(options_.max_evals);
  double value = 0.0;
  try {
    opt.optimize(x, value);
  } catch (const nlopt::roundoff_limited&) {
    std::vector<double> unused;
    value = posterior_for_nlopt(x, unused, &data);  // NLopt's best point, stopped by roundoff
  } catch (const std::exception&) {
    return;  // keep the previous fit
  }
  std::vector<double> unused;
  const std::vector<double> old(c, c + n);
  if (std::isfinite(value) && value >= posterior_for_nlopt(old, unused, &data)) std::copy(x.begin(), x.end(), c);
}

double SplineLearner::curve(DoorId door, Time t) const {
  std::array<double, 4> b{};
  const int first = basis_.eval(t, b);
  const double* c = coef_.data() + idx(door) * static_cast<std::size_t>(basis_.size()) + first;
  return logistic(c[0] * b[0] + c[1] * b[1] + c[2] * b[2] + c[3] * b[3]);
}

}  // namespace exsched::office
