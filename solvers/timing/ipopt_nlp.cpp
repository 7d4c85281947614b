// The route timing NLP as an Ipopt TNLP, several routes (or starts) side by
// side: per block of n start times, n - 1 linear separation constraints (a
// sparse Jacobian of 2 (n - 1) constant entries); a separable objective (a
// diagonal Hessian), exact derivatives.
#include "ipopt_nlp.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <cmath>
#include <mutex>
#include <sstream>

namespace exsched::timing {

namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr double kIpoptInf = 2e19;  // beyond Ipopt's nlp_upper_bound_inf (1e19): no bound

// The blocks flattened: variable i is a start time with its bounds and
// reward; constraint j is x[first[j] + 1] - x[first[j]] >= sep[j].
class StackedNlp final : public Ipopt::TNLP {
 public:
  StackedNlp(std::span<const IpoptBlock> blocks, bool inject_nan) : nan_(inject_nan) {
    for (const IpoptBlock& b : blocks) {
      const std::size_t base = steps_.size();
      for (std::size_t i = 0; i < b.steps.size(); ++i) {
        steps_.push_back(&b.steps[i]);
        x0_.push_back(b.x0[i]);
        if (i + 1 < b.steps.size()) first_.push_back(static_cast<Index>(base + i));
      }
      size_.push_back(b.steps.size());
    }
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = static_cast<Index>(steps_.size());
    m = static_cast<Index>(first_.size());
    nnz_jac_g = 2 * m;
    nnz_h_lag = n;
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      const TimedStep& s = *steps_[static_cast<std::size_t>(i)];
      x_l[i] = std::isfinite(s.lo) ? s.lo : -kIpoptInf;
      x_u[i] = std::isfinite(s.hi) ? s.hi : kIpoptInf;
    }
    for (Index j = 0; j < m; ++j) {
      g_l[j] = steps_[static_cast<std::size_t>(first_[static_cast<std::size_t>(j)])]->sep;
      g_u[j] = kIpoptInf;
    }
    return true;
  }

  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    for (Index i = 0; i < n; ++i) x[i] = x0_[static_cast<std::size_t>(i)];
    return true;
  }

  // Ipopt minimises: f = -sum reward.
  bool eval_f(Index n, const Number* x, bool, Number& obj) override {
    obj = 0.0;
    for (Index i = 0; i < n; ++i) {
      double v, d1, d2;
      if (eval(i, x[i], v, d1, d2)) obj -= v;
    }
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    for (Index i = 0; i < n; ++i) {
      double v = 0, d1 = 0, d2 = 0;
      eval(i, x[i], v, d1, d2);
      grad[i] = -d1;
    }
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    for (Index j = 0; j < m; ++j) {
      const Index a = first_[static_cast<std::size_t>(j)];
      g[j] = x[a + 1] - x[a];
    }
    return true;
  }

  bool eval_jac_g(Index, const Number*, bool, Index m, Index, Index* row, Index* col, Number* values) override {
    if (values == nullptr) {
      for (Index j = 0; j < m; ++j) {
        const Index a = first_[static_cast<std::size_t>(j)];
        row[2 * j] = j, col[2 * j] = a;
        row[2 * j + 1] = j, col[2 * j + 1] = a + 1;
      }
    } else {
      for (Index j = 0; j < m; ++j) values[2 * j] = -1.0, values[2 * j + 1] = 1.0;
    }
    return true;
  }

  // The constraints are linear: only the objective's diagonal.
  bool eval_h(Index n, const Number* x, bool, Number obj_factor, Index, const Number*, bool, Index, Index* row,
              Index* col, Number* values) override {
    if (values == nullptr) {
      for (Index i = 0; i < n; ++i) row[i] = i, col[i] = i;
    } else {
      for (Index i = 0; i < n; ++i) {
        double v = 0, d1 = 0, d2 = 0;
        eval(i, x[i], v, d1, d2);
        values[i] = -obj_factor * d2;
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    result.clear();
    if (static_cast<std::size_t>(n) != steps_.size()) return;
    std::size_t at = 0;
    for (const std::size_t k : size_) {
      result.emplace_back(x + at, x + at + k);
      at += k;
    }
  }

  std::vector<std::vector<Time>> result;

 private:
  bool eval(Index i, double t, double& v, double& d1, double& d2) const {
    const Curve* c = steps_[static_cast<std::size_t>(i)]->reward;
    if (c == nullptr) {
      v = d1 = d2 = 0.0;
      return false;
    }
    c->smooth(t, v, d1, d2);
    if (nan_) v = d1 = d2 = std::nan("");
    return true;
  }

  std::vector<const TimedStep*> steps_;
  std::vector<Time> x0_;
  std::vector<Index> first_;
  std::vector<std::size_t> size_;
  bool nan_;
};

const char* status_text(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "solve_succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "solved_to_acceptable_level";
    case Ipopt::Infeasible_Problem_Detected: return "infeasible_problem_detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "search_direction_becomes_too_small";
    case Ipopt::Diverging_Iterates: return "diverging_iterates";
    case Ipopt::User_Requested_Stop: return "user_requested_stop";
    case Ipopt::Feasible_Point_Found: return "feasible_point_found";
    case Ipopt::Maximum_Iterations_Exceeded: return "maximum_iterations_exceeded";
    case Ipopt::Restoration_Failed: return "restoration_failed";
    case Ipopt::Error_In_Step_Computation: return "error_in_step_computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "maximum_cpu_time_exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "not_enough_degrees_of_freedom";
    case Ipopt::Invalid_Problem_Definition: return "invalid_problem_definition";
    case Ipopt::Invalid_Option: return "invalid_option";
    case Ipopt::Invalid_Number_Detected: return "invalid_number_detected";
    default: return "ipopt_internal_error";
  }
}

// One application for the process, made and initialised on first use (an
// empty options stream: no ipopt.opt file is read, no output file written).
Ipopt::IpoptApplication& application() {
  static Ipopt::SmartPtr<Ipopt::IpoptApplication> app = [] {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> a = IpoptApplicationFactory();
    a->Options()->SetIntegerValue("print_level", 0);
    a->Options()->SetStringValue("sb", "yes");
    a->Options()->SetStringValue("print_user_options", "no");
    a->Options()->SetStringValue("jac_c_constant", "yes");
    a->Options()->SetStringValue("jac_d_constant", "yes");
    a->Options()->SetNumericValue("constr_viol_tol", 1e-9);
    a->Options()->SetNumericValue("bound_relax_factor", 0.0);  // bounds are the windows: keep them exactly
    // MUMPS's default of 1000 % extra workspace is most of the cost of a tiny factorisation.
    a->Options()->SetIntegerValue("mumps_mem_percent", 5);
    // Iterative refinement only when the residual asks for it (Ipopt's
    // default is at least one step): one MUMPS solve per iteration, not two.
    a->Options()->SetIntegerValue("min_refinement_steps", 0);
    // Rewards are probabilities (sums of order 1 to 10): scaled by 10 against
    // the barrier term, the stacked solves of the benchmark's intervals take
    // 31 iterations instead of 34 (3 and 30: 32.4, 31.1; 100: 36).
    a->Options()->SetNumericValue("obj_scaling_factor", 10.0);
    std::istringstream none;
    a->Initialize(none);
    return a;
  }();
  return *app;
}

std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

IpoptRun solve_stacked(std::span<const IpoptBlock> blocks, const RouteTimingOptions& o) {
  IpoptRun out;
  const std::lock_guard<std::mutex> lock(ipopt_mutex());
  Ipopt::SmartPtr<StackedNlp> nlp = new StackedNlp(blocks, o.inject_nan);
  Ipopt::IpoptApplication& app = application();
  app.Options()->SetIntegerValue("max_iter", o.max_iter);
  app.Options()->SetNumericValue("max_cpu_time", o.max_cpu_s > 1e-6 ? o.max_cpu_s : 1e-6);
  app.Options()->SetNumericValue("tol", o.tol);
  app.Options()->SetStringValue("hessian_approximation",
                                o.hessian == Hessian::exact ? "exact" : "limited-memory");
  Ipopt::ApplicationReturnStatus s = Ipopt::Internal_Error;
  try {
    s = app.OptimizeTNLP(Ipopt::GetRawPtr(nlp));
  } catch (...) {
    s = Ipopt::NonIpopt_Exception_Thrown;
  }
  out.status = status_text(s);
  out.converged = (s == Ipopt::Solve_Succeeded || s == Ipopt::Solved_To_Acceptable_Level) &&
                  nlp->result.size() == blocks.size();
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> st = app.Statistics(); Ipopt::IsValid(st))
    out.iterations = st->IterationCount();
  out.x = std::move(nlp->result);
  return out;
}

}  // namespace exsched::timing
