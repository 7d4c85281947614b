#pragma once
// Branching: which fractional integer column to split. A branching rule is a
// class with select(); docs/mip.md shows how to add one.
#include <cstdint>
#include <vector>

#include "exsched/mip/mip_model.hpp"

namespace exsched::mip::detail {

/// Per-column pseudocosts: the mean objective gain per unit of change seen
/// when the column was branched down (x -> floor) and up (x -> ceil).
class Pseudocosts {
 public:
  explicit Pseudocosts(int num_cols);
  /// Records the gain `delta` (child LP objective - parent's) of a branch on
  /// column j whose fractional part was `frac`.
  void observe(int j, bool up, double frac, double delta);
  /// Mean gain per unit; the average over all columns observed in that
  /// direction when column j has none (1 before anything is observed).
  double down(int j) const;
  double up(int j) const;
  bool reliable(int j, int min_observations) const;

 private:
  std::vector<double> sum_down_, sum_up_;
  std::vector<int> n_down_, n_up_;
  double total_down_ = 0.0, total_up_ = 0.0;
  int count_down_ = 0, count_up_ = 0;
};

/// The rule: candidates are the fractional integer columns of the highest
/// branching priority present (`priority`, per column: the model's, or all
/// alike). If every candidate's pseudocosts are reliable,
/// the product score max(eps, down*f) * max(eps, up*(1-f)) picks; otherwise
/// the most fractional (f closest to 1/2), ties to the lower index.
/// Returns -1 when x is integral.
int select_branching_column(const MipModel& model, const std::vector<int>& priority, const std::vector<double>& x,
                            const Pseudocosts& pc, double integrality_tol, int reliability);

}  // namespace exsched::mip::detail
