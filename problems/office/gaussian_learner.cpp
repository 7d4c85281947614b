// learner=gaussian: maximum likelihood of Eq. 3 per door by NLopt (docs/learning.md).
#include "exsched/problem/office/gaussian_learner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>

namespace exsched::office {

double gaussian_log_likelihood(const DoorTruth& x, std::span<const WeightedLabel> terms, double* grad) {
  const double inv_s2 = 1.0 / (x.sigma * x.sigma);
  const double log_a = std::log(x.a);
  double ll = 0.0, ga = 0.0, gm = 0.0, gs = 0.0;
  for (const WeightedLabel& w : terms) {
    const double z = w.t - x.mu;
    const double g = std::exp(-0.5 * z * z * inv_s2);
    const double p = x.a * g;
    if (p < kGaussianClamp || p > 1.0 - kGaussianClamp) [[unlikely]] {
      const double pc = std::clamp(p, kGaussianClamp, 1.0 - kGaussianClamp);
      ll += w.w * (w.y * std::log(pc) + (1.0 - w.y) * std::log(1.0 - pc));
      continue;  // constant in x here: no gradient
    }
    // log p = log a - z^2 / (2 sigma^2): no logarithm per term for the open part.
    const double log_p = log_a - 0.5 * z * z * inv_s2;
    ll += w.w * (w.y == 0.0 ? std::log1p(-p) : w.y == 1.0 ? log_p : w.y * log_p + (1.0 - w.y) * std::log1p(-p));
    if (!grad) continue;
    const double dp = w.w * (w.y / p - (1.0 - w.y) / (1.0 - p));  // d term / d p
    ga += dp * g;                                                // d p / d a = g
    gm += dp * p * z * inv_s2;                                   // d p / d mu = p z / sigma^2
    gs += dp * p * z * z * inv_s2 / x.sigma;                     // d p / d sigma = p z^2 / sigma^3
  }
  if (grad) {
    grad[0] = ga;
    grad[1] = gm;
    grad[2] = gs;
  }
  return ll;
}

std::vector<double> eq3_prior_mean(const TruthRanges& r, int minutes) {
  // E[a] E[exp(-(t - mu)^2 / (2 sigma^2))]: the mu integral in closed form
  // (erf), the sigma integral by the midpoint rule on 400 cells.
  std::vector<double> out(static_cast<std::size_t>(std::max(minutes, 0) + 1), 0.5);
  const double mean_a = 0.5 * (r.a_min + r.a_max);
  const double dmu = r.mu_max - r.mu_min, ds = r.sigma_max - r.sigma_min;
  constexpr int kCells = 400;
  for (std::size_t m = 0; m < out.size(); ++m) {
    const double t = static_cast<double>(m);
    double sum = 0.0;
    for (int i = 0; i < kCells; ++i) {
      const double s = ds > 0 ? r.sigma_min + (i + 0.5) * ds / kCells : r.sigma_min;
      const double k = s * std::sqrt(2.0);
      const double in_mu = dmu > 0 ? s * std::sqrt(M_PI / 2.0) *
                                         (std::erf((r.mu_max - t) / k) - std::erf((r.mu_min - t) / k)) / dmu
                                   : std::exp(-0.5 * (t - r.mu_min) * (t - r.mu_min) / (s * s));
      sum += in_mu / kCells;
    }
    out[m] = mean_a * sum;
  }
  return out;
}

namespace {

double likelihood_for_nlopt(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  const auto* terms = static_cast<const std::vector<WeightedLabel>*>(data);
  double g[3];
  const double v = gaussian_log_likelihood({x[0], x[1], x[2]}, *terms, grad.empty() ? nullptr : g);
  if (!grad.empty()) std::copy(g, g + 3, grad.begin());
  return v;
}

}  // namespace

DoorTruth GaussianLearner::fit(std::span<const Observation> obs, const DoorTruth* previous,
                               const GaussianLearnerOptions& o, std::span<const double> prior_curve) {
  const TruthRanges& r = o.ranges;
  std::vector<WeightedLabel> terms;
  terms.reserve(obs.size() + prior_curve.size());
  for (const Observation& x : obs) terms.push_back({x.t, x.open ? 1.0 : 0.0, 1.0});
  const double w = prior_curve.empty() ? 0.0 : o.prior_weight / static_cast<double>(prior_curve.size());
  if (w > 0)
    for (std::size_t m = 0; m < prior_curve.size(); ++m) terms.push_back({static_cast<double>(m), prior_curve[m], w});

  const std::vector<double> lo{r.a_min, r.mu_min, r.sigma_min}, hi{r.a_max, r.mu_max, r.sigma_max};
  // Starts: the previous fit, and the best `local_starts` points of a coarse
  // grid (mu at `starts` values, sigma at a quarter and at three quarters of
  // its range, a at its midpoint) by the objective's value.
  std::vector<std::pair<double, std::vector<double>>> grid;
  const int n = std::max(o.starts, 1);
  for (int k = 0; k < n; ++k)
    for (double f : {0.25, 0.75}) {
      std::vector<double> x{0.5 * (r.a_min + r.a_max), r.mu_min + (k + 0.5) * (r.mu_max - r.mu_min) / n,
                            r.sigma_min + f * (r.sigma_max - r.sigma_min)};
      std::vector<double> unused;
      const double v = likelihood_for_nlopt(x, unused, &terms);
      grid.emplace_back(std::isfinite(v) ? v : -std::numeric_limits<double>::infinity(), std::move(x));
    }
  std::stable_sort(grid.begin(), grid.end(), [](const auto& p, const auto& q) { return p.first > q.first; });
  std::vector<std::vector<double>> starts;
  if (previous) starts.push_back({previous->a, previous->mu, previous->sigma});
  for (std::size_t i = 0; i < grid.size() && i < static_cast<std::size_t>(std::max(o.local_starts, 1)); ++i)
    starts.push_back(grid[i].second);

  nlopt::opt opt(nlopt::LD_LBFGS, 3);
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_max_objective(likelihood_for_nlopt, &terms);
  opt.set_xtol_rel(o.xtol_rel);
  opt.set_ftol_rel(o.ftol_rel);
  opt.set_maxeval(o.max_evals);

  double best_value = -std::numeric_limits<double>::infinity();
  DoorTruth best = previous ? *previous
                            : DoorTruth{0.5 * (r.a_min + r.a_max), 0.5 * (r.mu_min + r.mu_max),
                                        0.5 * (r.sigma_min + r.sigma_max)};
  for (std::vector<double>& x : starts) {
    for (int i = 0; i < 3; ++i) x[static_cast<std::size_t>(i)] = std::clamp(x[static_cast<std::size_t>(i)], lo[i], hi[i]);
    double value = 0.0;
    try {
      opt.optimize(x, value);
    } catch (const nlopt::roundoff_limited&) {
      // Stopped by roundoff near the optimum: x is NLopt's best point.
      std::vector<double> unused;
      value = likelihood_for_nlopt(x, unused, &terms);
    } catch (const std::exception&) {
      continue;  // this start failed (forced stop, invalid arguments, ...): drop it
    }
    if (std::isfinite(value) && value > best_value) {
      best_value = value;
      best = {x[0], x[1], x[2]};
    }
  }
  return best;
}

GaussianLearner::GaussianLearner(std::size_t doors, int minutes, GaussianLearnerOptions options)
    : FittedLearner(doors, minutes), options_(options), prior_(eq3_prior_mean(options.ranges, samples().minutes())) {
  // No observations yet: every door is the prior's own fit.
  const DoorTruth none = fit({}, nullptr, options_, prior_);
  fit_.assign(doors, none);
  for (std::size_t d = 0; d < doors; ++d) refresh_cache(door_id(d));
}

void GaussianLearner::fit_door(DoorId door, std::span<const Observation> obs) {
  DoorTruth& f = fit_[idx(door)];
  f = fit(obs, &f, options_, prior_);
}

double GaussianLearner::curve(DoorId door, Time t) const {
  const DoorTruth& x = fit_[idx(door)];
  const double z = t - x.mu;
  return x.a * std::exp(-(z * z) / (2.0 * x.sigma * x.sigma));
}

}  // namespace exsched::office
