#include "exsched/runner/generate.hpp"

#include <cstdio>

#include "exsched/problem/formats.hpp"
#include "exsched/problem/generators.hpp"
#include "exsched/solvers/pipeline/gaps.hpp"

namespace exsched::runner {

namespace {

enum class Kind { integer, real, text };

struct ParamSpec {
  std::string name;
  Kind kind;
  double min;  // numeric kinds: inclusive range
  double max;
  std::vector<std::string> choices;  // text kind
  bool min_exclusive = false;        // "positive" parameters
};

struct Family {
  std::string name;
  std::vector<ParamSpec> params;
};

// Ranges are those of `exsched generate` (bench/cli/commands.cpp).
const std::vector<Family>& families() {
  static const std::vector<Family> list = {
      {"office",
       {{"requests", Kind::integer, 0, 64, {}},
        {"interval", Kind::real, 0, 1e300, {}, true},
        {"min_window", Kind::real, 0, 1e300, {}, true},
        {"max_window", Kind::real, 0, 1e300, {}, true},
        {"reward", Kind::text, 0, 0, {"informed", "uniform"}}}},
      // The office interval's gaps, each its own instance (generate_gaps).
      {"office-gaps",
       {{"requests", Kind::integer, 0, 64, {}},
        {"interval", Kind::real, 0, 1e300, {}, true},
        {"min_window", Kind::real, 0, 1e300, {}, true},
        {"max_window", Kind::real, 0, 1e300, {}, true},
        {"reward", Kind::text, 0, 0, {"informed", "uniform"}},
        {"max_visits", Kind::integer, 0, 1e6, {}}}},  // leave out gaps with more candidate tasks
      {"optw-random",
       {{"visits", Kind::integer, 1, 1e6, {}},
        {"window_width", Kind::real, 0, 1e300, {}, true},
        {"budget", Kind::real, 0, 1e300, {}, true},
        {"service", Kind::real, 0, 1e300, {}},
        {"max_reward", Kind::integer, 1, 1e6, {}}}},
      {"tsptw-random",
       {{"visits", Kind::integer, 1, 1e5, {}},
        {"width", Kind::real, 0, 1e300, {}}}},
  };
  return list;
}

const Family* find_family(const std::string& name) {
  for (const auto& f : families())
    if (f.name == name) return &f;
  return nullptr;
}

std::string known_params(const Family& f) {
  std::string s;
  for (const auto& p : f.params) s += (s.empty() ? "" : ", ") + p.name;
  return s;
}

double num(const GridPoint& gp, const std::string& key, double fallback) {
  for (const auto& [k, v] : gp)
    if (k == key) return v.get<double>();
  return fallback;
}

std::string text(const GridPoint& gp, const std::string& key, const std::string& fallback) {
  for (const auto& [k, v] : gp)
    if (k == key) return v.get<std::string>();
  return fallback;
}

OfficeParams office_params(const GridPoint& gp, std::uint64_t seed) {
  OfficeParams p;
  p.seed = seed;
  p.requests = static_cast<int>(num(gp, "requests", p.requests));
  p.interval = num(gp, "interval", p.interval);
  p.min_window = num(gp, "min_window", p.min_window);
  p.max_window = num(gp, "max_window", p.max_window);
  if (p.min_window > p.max_window)
    throw InputError("office: min_window " + nlohmann::json(p.min_window).dump() + " > max_window " +
                     nlohmann::json(p.max_window).dump());
  p.exploration_reward = text(gp, "reward", "informed") == "uniform" ? ExplorationReward::uniform
                                                                    : ExplorationReward::informed;
  return p;
}

}  // namespace

const std::vector<std::string>& generator_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& f : families()) n.push_back(f.name);
    return n;
  }();
  return names;
}

void validate_generator_param(const std::string& generator, const std::string& key,
                              const nlohmann::json& value, const std::string& where) {
  const Family* f = find_family(generator);
  if (!f) throw InputError(where + ": unknown generator '" + generator + "'");
  const ParamSpec* spec = nullptr;
  for (const auto& p : f->params)
    if (p.name == key) spec = &p;
  if (!spec)
    throw InputError(where + ": unknown parameter '" + key + "' of generator '" + generator +
                     "' (known: " + known_params(*f) + ")");
  const std::string at = json_field_path(where, key);
  if (spec->kind == Kind::text) {
    if (!value.is_string()) throw InputError(at + ": expected a string, got " + value.dump());
    for (const auto& c : spec->choices)
      if (value.get<std::string>() == c) return;
    std::string cs;
    for (const auto& c : spec->choices) cs += (cs.empty() ? "" : ", ") + c;
    throw InputError(at + ": unknown value " + value.dump() + " (known: " + cs + ")");
  }
  if (!value.is_number())
    throw InputError(at + ": expected a number, got " + value.dump());
  if (spec->kind == Kind::integer && !value.is_number_integer())
    throw InputError(at + ": expected an integer, got " + value.dump());
  const double v = value.get<double>();
  const bool low = spec->min_exclusive ? v <= spec->min : v < spec->min;
  auto g = [](double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return std::string(buf);
  };
  if (low || v > spec->max)
    throw InputError(at + ": " + value.dump() + " is out of range (" +
                     (spec->min_exclusive ? std::string("must be positive") : "min " + g(spec->min)) +
                     (spec->max < 1e299 ? ", max " + g(spec->max) : std::string()) + ")");
}

Problem generate(const std::string& generator, const GridPoint& gp, std::uint64_t seed) {
  if (generator == "office") return generate_office(office_params(gp, seed));
  if (generator == "office-gaps")
    throw InputError("office-gaps: one instance per gap (generate_gaps), not one per seed");
  if (generator == "optw-random") {
    OptwRandomParams p;
    p.seed = seed;
    p.visits = static_cast<int>(num(gp, "visits", p.visits));
    p.window_width = num(gp, "window_width", p.window_width);
    p.budget = num(gp, "budget", p.budget);
    p.service = num(gp, "service", p.service);
    p.max_reward = static_cast<int>(num(gp, "max_reward", p.max_reward));
    return generate_optw_random(p);
  }
  if (generator == "tsptw-random") {
    TsptwRandomParams p;
    p.seed = seed;
    p.visits = static_cast<int>(num(gp, "visits", p.visits));
    p.width = num(gp, "width", p.width);
    return generate_tsptw_random(p);
  }
  throw InputError("unknown generator '" + generator + "'");
}

bool one_instance_per_gap(const std::string& generator) { return generator == "office-gaps"; }

std::vector<GeneratedGap> generate_gaps(const std::string& generator, const GridPoint& gp, std::uint64_t seed) {
  if (!one_instance_per_gap(generator)) throw InputError("generator '" + generator + "' does not make gaps");
  // Exactly as the benchmarks of the gaps did: the office interval of this
  // seed, its requests scheduled as the pipeline does (interval_gaps, no fill:
  // only the requests count as used), and every non-empty gap in time order.
  const Problem p = generate_office(office_params(gp, seed));
  const double max_visits = num(gp, "max_visits", -1);
  IntervalGaps between = interval_gaps(p);
  if (between.status != Status::optimal)
    throw InputError("office-gaps seed " + std::to_string(seed) + ": " + between.message);
  std::vector<GeneratedGap> out;
  for (std::size_t k = 0; k < between.problems.size(); ++k) {
    const std::size_t n = between.problems[k].problem.visits.size();
    if (n == 0 || (max_visits >= 0 && n > static_cast<std::size_t>(max_visits))) continue;
    out.push_back({k, std::move(between.problems[k].problem)});
  }
  return out;
}

std::string grid_point_id(const GridPoint& gp, std::uint64_t seed) {
  std::string s;
  for (const auto& [k, v] : gp) s += k + "=" + (v.is_string() ? v.get<std::string>() : v.dump()) + ",";
  return s + "seed=" + std::to_string(seed);
}

}  // namespace exsched::runner
