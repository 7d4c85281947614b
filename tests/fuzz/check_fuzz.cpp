// libFuzzer target: the independent checker on a fuzzed schedule (any visit
// ids, including out-of-range and negative ones; any start times, including
// NaN and infinities) against valid problems. The checker must never crash or
// throw; it reports one-line violations, and a schedule it accepts has one
// finite value per objective. The same schedule checks the same twice.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstring>

#include "exsched/problem/check.hpp"
#include "exsched/problem/formats.hpp"
#include "fuzz_support.hpp"

namespace {

const std::vector<exsched::Problem>& problems() {
  static const std::vector<exsched::Problem> ps = [] {
    using exsched::read_problem;
    return std::vector<exsched::Problem>{
        read_problem(exsched::fuzz::good_file("tiny-solomon.txt")),
        read_problem(exsched::fuzz::good_file("tiny-cordeau.txt")),
        read_problem(exsched::fuzz::good_file("tiny.tsptw")),
        read_problem(std::string(EXSCHED_SOURCE_DIR) + "/problems/examples/paper-figure3.json"),
    };
  }();
  return ps;
}

double fuzzed_time(FuzzedDataProvider& in, const exsched::Problem& p) {
  switch (in.ConsumeIntegralInRange<int>(0, 3)) {
    case 0: {  // any bit pattern: NaN, infinities, denormals
      const auto bits = in.ConsumeIntegral<std::uint64_t>();
      double x;
      std::memcpy(&x, &bits, sizeof x);
      return x;
    }
    case 1:
      return static_cast<double>(in.ConsumeIntegralInRange<int>(-10, 2000));
    default: {  // near a window edge of some visit
      if (p.visits.empty()) return 0.0;
      const auto& v = p.visits[in.ConsumeIntegralInRange<std::size_t>(0, p.visits.size() - 1)];
      const double edge = in.ConsumeBool() ? v.window_open : v.window_close;
      return std::isfinite(edge) ? edge + in.ConsumeFloatingPointInRange<double>(-1.0, 1.0) : edge;
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace exsched;
  FuzzedDataProvider in(data, size);
  const Problem& p = problems()[in.ConsumeIntegralInRange<std::size_t>(0, problems().size() - 1)];
  Schedule s;
  s.routes.resize(in.ConsumeIntegralInRange<std::size_t>(0, p.robots.size() + 1));
  const auto n = static_cast<std::int32_t>(p.visits.size());
  while (in.remaining_bytes() > 0 && !s.routes.empty()) {
    Route& r = s.routes[in.ConsumeIntegralInRange<std::size_t>(0, s.routes.size() - 1)];
    const std::int32_t id = in.ConsumeBool() ? in.ConsumeIntegral<std::int32_t>() : in.ConsumeIntegralInRange<std::int32_t>(0, n);
    r.visits.push_back({static_cast<VisitId>(id), fuzzed_time(in, p)});
  }
  CheckReport rep;
  try {
    rep = check(p, s);
  } catch (const std::exception& e) {
    fuzz::finding(std::string("check threw: ") + e.what());
  }
  for (const Violation& v : rep.violations)
    if (v.message.empty() || v.message.find('\n') != std::string::npos)
      fuzz::finding("violation message is empty or not one line: " + v.message);
  if (rep.valid()) {
    if (rep.objective.size() != p.objectives.size()) fuzz::finding("valid schedule without one value per objective");
    for (double x : rep.objective)
      if (!std::isfinite(x)) fuzz::finding("valid schedule with a non-finite objective");
  }
  const CheckReport again = check(p, s);
  if (again.violations.size() != rep.violations.size()) fuzz::finding("check is not deterministic");
  return 0;
}
