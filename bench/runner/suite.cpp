#include "exsched/runner/suite.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "exsched/problem/formats.hpp"
#include "exsched/problem/problem.hpp"
#include "exsched/runner/generate.hpp"
#include "exsched/solvers/registry.hpp"

namespace exsched::runner {

namespace {

using nlohmann::json;

// Every message is "<file>: <field path>: <what>".
struct Ctx {
  std::string source;
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError(source + ": " + field + ": " + what);
  }
};

void reject_unknown(const Ctx& c, const json& obj, const std::string& where,
                    const std::set<std::string>& known) {
  for (const auto& [k, v] : obj.items()) {
    if (known.count(k)) continue;
    std::string ks;
    for (const auto& n : known) ks += (ks.empty() ? "" : ", ") + n;
    c.fail(json_field_path(where, k), "unknown field (known: " + ks + ")");
  }
}

std::string get_string(const Ctx& c, const json& j, const std::string& where) {
  if (!j.is_string()) c.fail(where, "expected a string, got " + j.dump());
  const auto s = j.get<std::string>();
  if (s.empty()) c.fail(where, "must not be empty");
  return s;
}

double get_number(const Ctx& c, const json& j, const std::string& where, double min, bool exclusive) {
  if (!j.is_number()) c.fail(where, "expected a number, got " + j.dump());
  const double v = j.get<double>();
  if (!std::isfinite(v) || (exclusive ? v <= min : v < min))
    c.fail(where, j.dump() + " is out of range (must be " + (exclusive ? "> " : ">= ") +
                      json(min).dump() + ")");
  return v;
}

std::vector<std::string> get_string_list(const Ctx& c, const json& j, const std::string& where) {
  std::vector<std::string> out;
  if (j.is_string()) {
    out.push_back(get_string(c, j, where));
  } else if (j.is_array()) {
    if (j.empty()) c.fail(where, "empty list");
    for (std::size_t i = 0; i < j.size(); ++i)
      out.push_back(get_string(c, j[i], where + "[" + std::to_string(i) + "]"));
  } else {
    c.fail(where, "expected a string or a list of strings, got " + j.dump());
  }
  return out;
}

std::uint64_t get_seed(const Ctx& c, const json& j, const std::string& where) {
  if (!j.is_number_integer() || (j.is_number_integer() && !j.is_number_unsigned() && j.get<std::int64_t>() < 0))
    c.fail(where, "expected a non-negative integer seed, got " + j.dump());
  return j.get<std::uint64_t>();
}

// [1, 2, 3] or {"from": 1, "count": 10}.
std::vector<std::uint64_t> get_seeds(const Ctx& c, const json& j, const std::string& where) {
  std::vector<std::uint64_t> out;
  if (j.is_array()) {
    if (j.empty()) c.fail(where, "empty list");
    for (std::size_t i = 0; i < j.size(); ++i) out.push_back(get_seed(c, j[i], where + "[" + std::to_string(i) + "]"));
  } else if (j.is_object()) {
    reject_unknown(c, j, where, {"from", "count"});
    if (!j.contains("from") || !j.contains("count")) c.fail(where, "expected {\"from\": N, \"count\": K}");
    const std::uint64_t from = get_seed(c, j["from"], where + ".from");
    if (!j["count"].is_number_integer() || j["count"].get<std::int64_t>() < 1 || j["count"].get<std::int64_t>() > 1000000)
      c.fail(where + ".count", "expected an integer in 1..1000000, got " + j["count"].dump());
    const auto count = j["count"].get<std::uint64_t>();
    for (std::uint64_t i = 0; i < count; ++i) out.push_back(from + i);
  } else {
    c.fail(where, "expected a list of seeds or {\"from\": N, \"count\": K}, got " + j.dump());
  }
  std::set<std::uint64_t> seen;
  for (auto s : out)
    if (!seen.insert(s).second) c.fail(where, "seed " + std::to_string(s) + " listed twice");
  return out;
}

// Option values become the strings `--opt K=V` would carry.
std::string option_text(const Ctx& c, const json& v, const std::string& where) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number()) return v.dump();
  c.fail(where, "expected a string, number or boolean, got " + v.dump());
}

Limits parse_limits(const Ctx& c, const json& j, const std::string& where, Limits base) {
  const std::string pre = where.empty() ? "" : where + ".";
  if (j.contains("time_limit_s")) base.time_limit_s = get_number(c, j["time_limit_s"], pre + "time_limit_s", 0, true);
  if (j.contains("memory_mb")) base.memory_mb = get_number(c, j["memory_mb"], pre + "memory_mb", 0, false);
  if (j.contains("grace_s")) base.grace_s = get_number(c, j["grace_s"], pre + "grace_s", 0, false);
  if (j.contains("node_limit")) {
    if (!j["node_limit"].is_number_integer() || j["node_limit"].get<std::int64_t>() < -1)
      c.fail(pre + "node_limit", "expected an integer >= -1, got " + j["node_limit"].dump());
    base.node_limit = j["node_limit"].get<std::int64_t>();
  }
  return base;
}

// "robots": 2 or [1, 2, 3, 4]: team sizes in 1..kMaxRobots, each once.
std::vector<std::size_t> get_robots(const Ctx& c, const json& j, const std::string& where) {
  const json list = j.is_array() ? j : json::array({j});
  if (list.empty()) c.fail(where, "empty list");
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = j.is_array() ? where + "[" + std::to_string(i) + "]" : where;
    const json& x = list[i];
    if (!x.is_number_integer() || x.get<std::int64_t>() < 1 || x.get<std::int64_t>() > static_cast<std::int64_t>(kMaxRobots))
      c.fail(at, "expected a team size, an integer in 1.." + std::to_string(kMaxRobots) + ", got " + x.dump());
    const auto m = x.get<std::size_t>();
    if (std::find(out.begin(), out.end(), m) != out.end()) c.fail(at, std::to_string(m) + " listed twice");
    out.push_back(m);
  }
  return out;
}

InstanceSource parse_source(const Ctx& c, const json& j, const std::string& where) {
  if (!j.is_object()) c.fail(where, "expected an object, got " + j.dump());
  InstanceSource s;
  s.where = where;
  if (j.contains("family")) s.family = get_string(c, j["family"], where + ".family");
  const bool files = j.contains("files"), gen = j.contains("generator");
  if (files == gen) c.fail(where, "give exactly one of \"files\" or \"generator\"");
  if (files) {
    reject_unknown(c, j, where, {"family", "files", "format", "robots", "widen_windows"});
    s.patterns = get_string_list(c, j["files"], where + ".files");
    if (j.contains("robots")) s.robots = get_robots(c, j["robots"], where + ".robots");
    if (j.contains("widen_windows"))
      s.widen_windows = get_number(c, j["widen_windows"], where + ".widen_windows", 1, false);
    if (j.contains("format")) {
      s.format = get_string(c, j["format"], where + ".format");
      try {
        (void)format_from_string(s.format);
      } catch (const InputError&) {
        c.fail(where + ".format", "unknown format '" + s.format + "' (known: auto, json, optw, tsptw)");
      }
    }
    return s;
  }
  reject_unknown(c, j, where, {"family", "generator", "params", "seeds", "robots"});
  s.generator = get_string(c, j["generator"], where + ".generator");
  if (j.contains("robots")) s.robots = get_robots(c, j["robots"], where + ".robots");
  const auto& names = generator_names();
  if (std::find(names.begin(), names.end(), s.generator) == names.end()) {
    std::string ns;
    for (const auto& n : names) ns += (ns.empty() ? "" : ", ") + n;
    c.fail(where + ".generator", "unknown generator '" + s.generator + "' (known: " + ns + ")");
  }
  if (s.family.empty()) s.family = s.generator;
  s.per_gap = one_instance_per_gap(s.generator);
  if (s.per_gap && !s.robots.empty())
    c.fail(where + ".robots", "generator '" + s.generator + "' makes one instance per gap of one robot; no teams");
  if (!j.contains("seeds")) c.fail(where, "missing field \"seeds\" (instance seeds of the generator)");
  s.seeds = get_seeds(c, j["seeds"], where + ".seeds");
  if (j.contains("params")) {
    const json& p = j["params"];
    if (!p.is_object()) c.fail(where + ".params", "expected an object of name: value or [values]");
    for (const auto& [k, v] : p.items()) {  // nlohmann::json keeps keys sorted
      const std::string at = where + ".params";
      std::vector<json> values;
      if (v.is_array()) {
        if (v.empty()) c.fail(json_field_path(at, k), "empty list");
        for (const auto& x : v) values.push_back(x);
      } else {
        values.push_back(v);
      }
      for (const auto& x : values) {
        try {
          validate_generator_param(s.generator, k, x, at);
        } catch (const InputError& e) {
          throw InputError(c.source + ": " + e.what());
        }
      }
      s.grid.emplace_back(k, std::move(values));
    }
  }
  return s;
}

std::size_t get_repeats(const Ctx& c, const json& j, const std::string& where) {
  if (!j.is_number_integer() || j.get<std::int64_t>() < 1 || j.get<std::int64_t>() > 1000)
    c.fail(where, "expected an integer in 1..1000, got " + j.dump());
  return j.get<std::size_t>();
}

int get_warmup(const Ctx& c, const json& j, const std::string& where) {
  if (!j.is_number_integer() || j.get<std::int64_t>() < 0 || j.get<std::int64_t>() > 100)
    c.fail(where, "expected an integer in 0..100, got " + j.dump());
  return j.get<int>();
}

std::string registered_names() {
  std::string s;
  for (const auto& b : backends()) s += (s.empty() ? "" : ", ") + b.name;
  return s.empty() ? "none" : s;
}

BackendEntry parse_backend(const Ctx& c, const json& j, const std::string& where, const Limits& limits,
                           const std::vector<std::uint64_t>& seeds, std::size_t repeats, int warmup) {
  BackendEntry b;
  b.where = where;
  b.limits = limits;
  b.seeds = seeds;
  b.repeats = repeats;
  b.warmup = warmup;
  if (j.is_string()) {
    b.name = get_string(c, j, where);
  } else if (j.is_object()) {
    reject_unknown(c, j, where, {"name", "label", "options", "command", "seeds", "repeats", "warmup",
                                 "time_limit_s", "memory_mb", "grace_s", "node_limit"});
    if (!j.contains("name")) c.fail(where, "missing field \"name\"");
    b.name = get_string(c, j["name"], where + ".name");
    if (j.contains("label")) b.label = get_string(c, j["label"], where + ".label");
    if (j.contains("options")) {
      if (!j["options"].is_object()) c.fail(where + ".options", "expected an object of name: value");
      for (const auto& [k, v] : j["options"].items())
        b.options[k] = option_text(c, v, where + ".options." + k);
    }
    if (j.contains("command")) b.command = get_string_list(c, j["command"], where + ".command");
    if (j.contains("seeds")) b.seeds = get_seeds(c, j["seeds"], where + ".seeds");
    if (j.contains("repeats")) b.repeats = get_repeats(c, j["repeats"], where + ".repeats");
    if (j.contains("warmup")) b.warmup = get_warmup(c, j["warmup"], where + ".warmup");
    b.limits = parse_limits(c, j, where, limits);
  } else {
    c.fail(where, "expected a backend name or an object, got " + j.dump());
  }
  if (b.command.empty()) {
    if (!find_backend(b.name))
      c.fail(where, "unknown backend '" + b.name + "' (registered: " + registered_names() + ")");
    try {
      validate_params(b.name, make_solver(b.name)->options(), b.options);
    } catch (const InputError& e) {
      c.fail(where + ".options", e.what());
    }
  }
  if (b.label.empty()) b.label = default_label(b.name, b.options);
  return b;
}

}  // namespace

std::string default_label(const std::string& name, const Params& options) {
  if (options.empty()) return name;
  std::string s = name + "[";
  bool first = true;
  for (const auto& [k, v] : options) {  // std::map: sorted keys
    s += (first ? "" : ",") + k + "=" + v;
    first = false;
  }
  return s + "]";
}

Suite parse_suite(const json& j, const std::string& source) {
  const Ctx c{source};
  if (!j.is_object()) throw InputError(source + ": expected a JSON object (an exsched suite)");
  reject_unknown(c, j, "", {"format", "version", "name", "description", "instances", "known", "backends", "seeds",
                            "repeats", "warmup", "time_limit_s", "memory_mb", "grace_s", "node_limit"});
  if (!j.contains("format") || j["format"] != "exsched-suite")
    c.fail("format", "expected \"exsched-suite\"");
  if (!j.contains("version") || j["version"] != 1) c.fail("version", "expected 1 (the only suite version)");
  Suite s;
  s.source = source;
  s.name = j.contains("name") ? get_string(c, j["name"], "name") : std::string("suite");
  if (j.contains("description") && !j["description"].is_string()) c.fail("description", "expected a string");
  if (!j.contains("time_limit_s")) c.fail("time_limit_s", "missing (the per-job wall-clock limit in seconds)");
  const Limits limits = parse_limits(c, j, "", Limits{});
  const std::vector<std::uint64_t> seeds = j.contains("seeds") ? get_seeds(c, j["seeds"], "seeds")
                                                                : std::vector<std::uint64_t>{1};
  const std::size_t repeats = j.contains("repeats") ? get_repeats(c, j["repeats"], "repeats") : 1;
  const int warmup = j.contains("warmup") ? get_warmup(c, j["warmup"], "warmup") : 0;
  if (!j.contains("instances") || !j["instances"].is_array() || j["instances"].empty())
    c.fail("instances", "expected a non-empty list of instance sources");
  for (std::size_t i = 0; i < j["instances"].size(); ++i)
    s.instances.push_back(parse_source(c, j["instances"][i], "instances[" + std::to_string(i) + "]"));
  if (j.contains("known")) s.known = get_string_list(c, j["known"], "known");
  if (!j.contains("backends")) c.fail("backends", "missing (\"all\" or a list of backends)");
  const json& bj = j["backends"];
  if (bj.is_string()) {
    if (bj != "all") c.fail("backends", "expected \"all\" or a list, got " + bj.dump());
    for (const auto& info : backends()) {
      BackendEntry b = parse_backend(c, json(info.name), "backends(all:" + info.name + ")", limits, seeds, repeats, warmup);
      b.from_all = true;
      s.backends.push_back(std::move(b));
    }
    if (s.backends.empty()) c.fail("backends", "\"all\", but no backend is registered in this build");
  } else if (bj.is_array()) {
    if (bj.empty()) c.fail("backends", "empty list");
    for (std::size_t i = 0; i < bj.size(); ++i)
      s.backends.push_back(parse_backend(c, bj[i], "backends[" + std::to_string(i) + "]", limits, seeds, repeats, warmup));
  } else {
    c.fail("backends", "expected \"all\" or a list, got " + bj.dump());
  }
  std::set<std::string> labels;
  for (const auto& b : s.backends)
    if (!labels.insert(b.label).second)
      c.fail(b.where, "label '" + b.label + "' used twice (give each entry a distinct \"label\")");
  return s;
}

Suite read_suite(const std::string& path) { return parse_suite(read_json_file(path), path); }

}  // namespace exsched::runner
