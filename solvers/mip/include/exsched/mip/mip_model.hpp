#pragma once
// A mixed-integer linear program: an LpModel (always a minimisation) with
// integrality marks and branching priorities. Models that maximise store the
// negated objective and objective_scale = -1, so that every solver minimises
// and the caller reports objective_scale * value.
#include <cstdint>
#include <string>
#include <vector>

#include "exsched/mip/lp_model.hpp"

namespace exsched::mip {

struct MipModel {
  std::string name = "model";
  LpModel lp;
  std::vector<char> integer;   // per column: 1 when the column must take an integer value
  std::vector<int> priority;   // per column: branching priority, higher first (default 0)
  double objective_scale = 1.0;  // reported objective = objective_scale * (cost^T x + offset)

  /// Appends a column with its integrality and priority.
  int add_col(double cost, double lb, double ub, bool is_integer, std::string col_name = {},
              int prio = 0) {
    integer.push_back(is_integer ? 1 : 0);
    priority.push_back(prio);
    return lp.add_col(cost, lb, ub, std::move(col_name));
  }
  int num_integer() const {
    int k = 0;
    for (char c : integer) k += c;
    return k;
  }
};

/// Largest distance of an integer column from the nearest integer.
double max_integrality_violation(const MipModel& model, const std::vector<double>& x);

/// How a MIP solve ended (ours and the references share it).
enum class MipStatus {
  optimal,     // proven optimal (within the relative gap)
  infeasible,  // proven infeasible
  unbounded,   // the relaxation is unbounded
  time_limit,  // stopped by the time limit; x is the incumbent when has_solution
  node_limit,  // stopped by the node limit; x is the incumbent when has_solution
  error,       // the solver failed; message says why
};
const char* to_string(MipStatus s);

struct MipResult {
  MipStatus status = MipStatus::error;
  bool has_solution = false;
  std::vector<double> x;           // the incumbent
  double objective = 0.0;          // of the incumbent, in the model's (minimisation) form
  double bound = -kInf;            // proven lower bound, minimisation form
  std::int64_t nodes = 0;
  std::int64_t lp_iterations = 0;
  std::string message;
};

}  // namespace exsched::mip
