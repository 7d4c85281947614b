// MipModel helpers and the MIP status names (the layer below our
// branch-and-bound and the reference solvers, which both use them).
#include "exsched/mip/mip_model.hpp"

#include <algorithm>
#include <cmath>

namespace exsched::mip {

const char* to_string(MipStatus s) {
  switch (s) {
    case MipStatus::optimal: return "optimal";
    case MipStatus::infeasible: return "infeasible";
    case MipStatus::unbounded: return "unbounded";
    case MipStatus::time_limit: return "time_limit";
    case MipStatus::node_limit: return "node_limit";
    case MipStatus::error: return "error";
  }
  return "?";
}

double max_integrality_violation(const MipModel& model, const std::vector<double>& x) {
  double v = 0.0;
  for (std::size_t j = 0; j < model.integer.size(); ++j)
    if (model.integer[j]) v = std::max(v, std::abs(x[j] - std::round(x[j])));
  return v;
}

}  // namespace exsched::mip
