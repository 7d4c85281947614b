#pragma once
// The one logger: backends never print; they call log() and the sink decides.
#include <functional>
#include <string>

#include "exsched/solvers/solver.hpp"

namespace exsched {

/// Default sink writes "[level] message" to stderr. Thread-safe.
void set_log_sink(std::function<void(LogLevel, const std::string&)> sink);
/// Emits when `level` <= `threshold` (the SolveOptions' log_level).
void log(LogLevel threshold, LogLevel level, const std::string& message);

}  // namespace exsched
