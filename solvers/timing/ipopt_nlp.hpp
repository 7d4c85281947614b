#pragma once
// One Ipopt solve of the route timing NLP (route_timing.hpp) from one start.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "exsched/solvers/timing/route_timing.hpp"

namespace exsched::timing {

struct IpoptRun {
  std::vector<Time> x;       // Ipopt's final point (meaningful when converged)
  bool converged = false;    // Solve_Succeeded or Solved_To_Acceptable_Level
  std::int64_t iterations = 0;
  std::string status;        // Ipopt's ApplicationReturnStatus, as text
};

/// Ipopt solves of one route's NLP from several starts. The first start is
/// solved with OptimizeTNLP, the next ones with ReOptimizeTNLP on the same
/// TNLP (Ipopt keeps its algorithm objects: the set-up is paid once per
/// route). A session holds a process-wide mutex for its lifetime: MUMPS,
/// Ipopt's linear solver here, is not thread-safe.
class IpoptSession {
 public:
  /// `steps` propagated (kept by reference: they must outlive the session).
  IpoptSession(std::span<const TimedStep> steps, const RouteTimingOptions& o);
  ~IpoptSession();
  IpoptSession(const IpoptSession&) = delete;
  IpoptSession& operator=(const IpoptSession&) = delete;
  /// One solve from `x0` (within the bounds).
  IpoptRun run(std::span<const Time> x0);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace exsched::timing
