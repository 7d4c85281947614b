#include "bnb/branching.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

namespace exsched::mip::detail {

Pseudocosts::Pseudocosts(int num_cols)
    : sum_down_(static_cast<std::size_t>(num_cols), 0.0),
      sum_up_(static_cast<std::size_t>(num_cols), 0.0),
      n_down_(static_cast<std::size_t>(num_cols), 0),
      n_up_(static_cast<std::size_t>(num_cols), 0) {}

void Pseudocosts::observe(int j, bool up, double frac, double delta) {
  const auto k = static_cast<std::size_t>(j);
  const double unit = std::max(delta, 0.0) / std::max(up ? 1.0 - frac : frac, 1e-6);
  if (up) {
    sum_up_[k] += unit;
    ++n_up_[k];
    total_up_ += unit;
    ++count_up_;
  } else {
    sum_down_[k] += unit;
    ++n_down_[k];
    total_down_ += unit;
    ++count_down_;
  }
}

double Pseudocosts::down(int j) const {
  const auto k = static_cast<std::size_t>(j);
  if (n_down_[k] > 0) return sum_down_[k] / n_down_[k];
  return count_down_ > 0 ? total_down_ / count_down_ : 1.0;
}

double Pseudocosts::up(int j) const {
  const auto k = static_cast<std::size_t>(j);
  if (n_up_[k] > 0) return sum_up_[k] / n_up_[k];
  return count_up_ > 0 ? total_up_ / count_up_ : 1.0;
}

bool Pseudocosts::reliable(int j, int min_observations) const {
  const auto k = static_cast<std::size_t>(j);
  return n_down_[k] >= min_observations && n_up_[k] >= min_observations;
}

int select_branching_column(const MipModel& model, const std::vector<int>& priority, const std::vector<double>& x,
                            const Pseudocosts& pc, double integrality_tol, int reliability) {
  int top = INT_MIN;
  std::vector<int> cand;
  for (int j = 0; j < model.lp.num_cols(); ++j) {
    const auto k = static_cast<std::size_t>(j);
    if (!model.integer[k]) continue;
    const double f = x[k] - std::floor(x[k]);
    if (f <= integrality_tol || f >= 1.0 - integrality_tol) continue;
    const int prio = priority[k];
    if (prio > top) {
      top = prio;
      cand.clear();
    }
    if (prio == top) cand.push_back(j);
  }
  if (cand.empty()) return -1;
  const bool use_pc = std::all_of(cand.begin(), cand.end(), [&](int j) { return pc.reliable(j, reliability); });
  int best = -1;
  double best_score = -1.0;
  for (int j : cand) {
    const double f = x[static_cast<std::size_t>(j)] - std::floor(x[static_cast<std::size_t>(j)]);
    double score;
    if (use_pc) {
      constexpr double eps = 1e-6;
      score = std::max(eps, pc.down(j) * f) * std::max(eps, pc.up(j) * (1.0 - f));
    } else {
      score = 0.5 - std::abs(f - 0.5);
    }
    if (score > best_score) {
      best_score = score;
      best = j;
    }
  }
  return best;
}

}  // namespace exsched::mip::detail
