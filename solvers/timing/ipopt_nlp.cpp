// The route timing NLP as an Ipopt TNLP: n start times, n - 1 linear
// separation constraints (a sparse Jacobian of 2 (n - 1) constant entries),
// a separable objective (a diagonal Hessian), exact derivatives.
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

class RouteNlp final : public Ipopt::TNLP {
 public:
  RouteNlp(std::span<const TimedStep> steps, bool inject_nan) : steps_(steps), nan_(inject_nan) {}
  void set_start(std::span<const Time> x0) { x0_ = x0; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = static_cast<Index>(steps_.size());
    m = n - 1;
    nnz_jac_g = 2 * m;
    nnz_h_lag = n;
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = std::isfinite(steps_[i].lo) ? steps_[i].lo : -kIpoptInf;
      x_u[i] = std::isfinite(steps_[i].hi) ? steps_[i].hi : kIpoptInf;
    }
    for (Index j = 0; j < m; ++j) {
      g_l[j] = steps_[j].sep;
      g_u[j] = kIpoptInf;
    }
    return true;
  }

  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    for (Index i = 0; i < n; ++i) x[i] = x0_[i];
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

  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    (void)n;
    for (Index j = 0; j < m; ++j) g[j] = x[j + 1] - x[j];
    return true;
  }

  bool eval_jac_g(Index, const Number*, bool, Index m, Index, Index* row, Index* col, Number* values) override {
    if (values == nullptr) {
      for (Index j = 0; j < m; ++j) {
        row[2 * j] = j, col[2 * j] = j;
        row[2 * j + 1] = j, col[2 * j + 1] = j + 1;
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
    result.assign(x, x + n);
  }

  std::vector<Time> result;

 private:
  bool eval(Index i, double t, double& v, double& d1, double& d2) const {
    const Curve* c = steps_[static_cast<std::size_t>(i)].reward;
    if (c == nullptr) {
      v = d1 = d2 = 0.0;
      return false;
    }
    c->smooth(t, v, d1, d2);
    if (nan_) v = d1 = d2 = std::nan("");
    return true;
  }

  std::span<const TimedStep> steps_;
  std::span<const Time> x0_;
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

struct IpoptSession::Impl {
  std::lock_guard<std::mutex> lock{ipopt_mutex()};
  Ipopt::SmartPtr<RouteNlp> nlp;
  bool first = true;
};

IpoptSession::IpoptSession(std::span<const TimedStep> steps, const RouteTimingOptions& o)
    : impl_(std::make_unique<Impl>()) {
  impl_->nlp = new RouteNlp(steps, o.inject_nan);
  Ipopt::IpoptApplication& app = application();
  app.Options()->SetIntegerValue("max_iter", o.max_iter);
  app.Options()->SetNumericValue("max_cpu_time", o.max_cpu_s > 1e-6 ? o.max_cpu_s : 1e-6);
  app.Options()->SetNumericValue("tol", o.tol);
  app.Options()->SetStringValue("hessian_approximation",
                                o.hessian == Hessian::exact ? "exact" : "limited-memory");
}

IpoptSession::~IpoptSession() = default;

IpoptRun IpoptSession::run(std::span<const Time> x0) {
  IpoptRun out;
  RouteNlp& nlp = *impl_->nlp;
  nlp.set_start(x0);
  nlp.result.clear();
  Ipopt::IpoptApplication& app = application();
  Ipopt::ApplicationReturnStatus s = Ipopt::Internal_Error;
  try {
    const Ipopt::SmartPtr<Ipopt::TNLP> tnlp = Ipopt::GetRawPtr(impl_->nlp);
    s = impl_->first ? app.OptimizeTNLP(tnlp) : app.ReOptimizeTNLP(tnlp);
    impl_->first = false;
  } catch (...) {
    s = Ipopt::NonIpopt_Exception_Thrown;
    impl_->first = true;
  }
  out.status = status_text(s);
  out.converged = (s == Ipopt::Solve_Succeeded || s == Ipopt::Solved_To_Acceptable_Level) &&
                  nlp.result.size() == x0.size();
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> st = app.Statistics(); Ipopt::IsValid(st))
    out.iterations = st->IterationCount();
  out.x = nlp.result;
  return out;
}

}  // namespace exsched::timing
