// The budget formulation of the gap model: where it is exact (no binding
// window, constant rewards, separations that obey the triangle inequality).
#include "exsched/mip/gap_model.hpp"

#include <cstddef>

#include "models/gap_model_detail.hpp"

namespace exsched::mip {

using detail::kTimeEps;

bool GapModel::budget_is_exact(bool windows) const {
  // Without binding windows a route is feasible exactly when its separations
  // fit the budget, provided they obey the triangle inequality
  // s_ab + s_bc >= s_ac (start a, visits b, end c): then no visit waits, and
  // every prefix (suffix) of the route is at least the direct separation
  // from the start (to the end), which is what e_i and l_i ask.
  // A team's budget row is the sum of m intervals: not one robot's, so the
  // budget formulation is exact for one robot only.
  if (robots_ != 1 || windows || !triangle_) return false;
  for (const Node& nd : nodes_)
    if (!p_->visit(nd.visit).reward.is_constant()) return false;
  return true;
}

bool GapModel::separations_obey_triangle() {
  // Rows of sep_: a in start, 0..k-1 (row a + 1); columns c in 0..k-1, end (k).
  const std::size_t k = nodes_.size(), w = sep_stride_;
  for (std::size_t ra = 0; ra <= k; ++ra) {
    const double* from_a = sep_.data() + ra * w;
    for (std::size_t b = 0; b < k; ++b) {
      tick(k);
      if (ra == b + 1) continue;
      const double ab = from_a[b];
      const double* from_b = sep_.data() + (b + 1) * w;
      for (std::size_t c = 0; c <= k; ++c)
        if (ab + from_b[c] < from_a[c] - kTimeEps && c != b && c + 1 != ra) return false;
    }
  }
  return true;
}

}  // namespace exsched::mip
