// Native JSON problem format ("exsched-problem", version 1), read and written.
// Field by field documentation: docs/formats.md. Sites and visits are named in
// the file and referred to by name; mutex groups are names (or numbers).
#include <cmath>
#include <filesystem>
#include <istream>
#include <iterator>
#include <map>
#include <set>

#include "exsched/problem/formats.hpp"
#include "json_fields.hpp"

namespace exsched {

using formats_detail::index;
using formats_detail::join;
using formats_detail::Json;
using formats_detail::json_quoted;
using formats_detail::JsonObject;
using formats_detail::JsonValue;

namespace {

constexpr const char* kProblemFormat = "exsched-problem";
constexpr int kProblemVersion = 1;

const char* kind_name(TravelSpec::Kind k) {
  switch (k) {
    case TravelSpec::Kind::matrix:
      return "matrix";
    case TravelSpec::Kind::euclidean:
      return "euclidean";
    case TravelSpec::Kind::graph:
      return "graph";
  }
  return "?";
}

// Site name -> index, filled while reading "sites".
class SiteNames {
 public:
  void add(const JsonValue& name_field, const std::string& name, std::size_t i) {
    if (name.empty()) name_field.fail("empty site name");
    if (!ids_.emplace(name, site_id(i)).second) name_field.fail("duplicate site name " + json_quoted(name));
  }
  SiteId find(const JsonValue& v) const {
    const std::string& name = v.string();
    auto it = ids_.find(name);
    if (it == ids_.end()) v.fail("unknown site " + json_quoted(name));
    return it->second;
  }

 private:
  std::map<std::string, SiteId> ids_;
};

// Format and version come first: a solution file or a future version given
// as a problem should say so, not list its fields as unknown.
void check_header(const JsonValue& root) {
  if (!root.raw().is_object()) root.wrong_type("a JSON object");
  const Json& j = root.raw();
  auto member = [&](const char* key) {
    if (!j.contains(key)) formats_detail::fail(root.source(), key, "missing required field");
    return JsonValue(j.at(key), key, root.source());
  };
  const JsonValue format = member("format");
  if (!format.raw().is_string() || format.string() != kProblemFormat)
    format.fail(std::string("expected \"") + kProblemFormat + "\", got " +
                format.raw().dump(-1, ' ', false, Json::error_handler_t::replace));
  const JsonValue version = member("version");
  const long long v = version.integer();
  if (v != kProblemVersion)
    version.fail("unsupported version " + std::to_string(v) + " (this build reads version " +
                 std::to_string(kProblemVersion) + ")");
}

std::vector<Site> read_sites(const JsonValue& v, SiteNames& names) {
  std::vector<Site> sites;
  const auto& arr = v.array();
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const JsonObject o(v.element(i), {"name", "x", "y"});
    Site s;
    const JsonValue name = o.required("name");
    s.name = name.string();
    names.add(name, s.name, i);
    if (o.has("x")) s.x = o.member("x").number();
    if (o.has("y")) s.y = o.member("y").number();
    sites.push_back(std::move(s));
  }
  return sites;
}

// Explicit matrix: n rows of n numbers; null is "unreachable" (infinite).
// Elements are checked without building a path string each, for large files.
TravelMatrix read_matrix(const JsonValue& v, std::size_t n) {
  const auto& rows = v.array();
  if (rows.size() != n)
    v.fail("has " + std::to_string(rows.size()) + " rows but there are " + std::to_string(n) + " sites");
  TravelMatrix m(n);
  for (std::size_t i = 0; i < n; ++i) {
    const JsonValue row = v.element(i);
    const auto& cells = row.array();
    if (cells.size() != n)
      row.fail("has " + std::to_string(cells.size()) + " entries but there are " + std::to_string(n) +
               " sites");
    for (std::size_t j = 0; j < n; ++j) {
      const Json& c = cells[j];
      Time t = kInfTime;
      if (!c.is_null()) {
        if (!c.is_number()) row.element(j).wrong_type("a number or null (unreachable)");
        t = c.get<double>();
        if (std::isnan(t) || t < 0) row.element(j).fail("must be >= 0, got " + c.dump());
      }
      m.at(site_id(i), site_id(j)) = t;
    }
  }
  return m;
}

std::shared_ptr<const Travel> read_travel(const JsonValue& v, const std::vector<Site>& sites,
                                          const SiteNames& names) {
  if (!v.raw().is_object()) v.wrong_type("an object");
  // The allowed keys depend on the kind, so read it before checking the rest.
  if (!v.raw().contains("kind"))
    formats_detail::fail(v.source(), join(v.path(), "kind"), "missing required field");
  const JsonValue kind(v.raw().at("kind"), join(v.path(), "kind"), v.source());
  const std::string& k = kind.string();
  TravelSpec spec;
  std::optional<TravelMatrix> explicit_matrix;
  if (k == "matrix") {
    const JsonObject o(v, {"kind", "matrix"});
    spec.kind = TravelSpec::Kind::matrix;
    explicit_matrix = read_matrix(o.required("matrix"), sites.size());
  } else if (k == "euclidean") {
    const JsonObject o(v, {"kind", "decimals"});
    spec.kind = TravelSpec::Kind::euclidean;
    spec.decimals = -1;
    if (o.has("decimals")) {
      const JsonValue d = o.member("decimals");
      const long long dec = d.integer();
      if (dec < -1 || dec > 9) d.fail("must be -1 (no rounding) or 0..9, got " + std::to_string(dec));
      spec.decimals = static_cast<int>(dec);
    }
  } else if (k == "graph") {
    const JsonObject o(v, {"kind", "edges"});
    spec.kind = TravelSpec::Kind::graph;
    const JsonValue edges = o.required("edges");
    for (std::size_t e = 0; e < edges.array().size(); ++e) {
      const JsonObject eo(edges.element(e), {"a", "b", "time"});
      TravelSpec::Edge ed;
      ed.a = names.find(eo.required("a"));
      ed.b = names.find(eo.required("b"));
      ed.time = eo.required("time").non_negative();
      spec.edges.push_back(ed);
    }
  } else {
    kind.fail("unknown travel kind " + json_quoted(k) + " (expected matrix, euclidean or graph)");
  }
  try {
    return std::make_shared<const Travel>(make_travel(sites, std::move(spec), std::move(explicit_matrix)));
  } catch (const InputError& e) {
    throw InputError(v.source() + ": " + e.what());
  }
}

// An unnamed robot is "robot" alone, "robot<i+1>" in a team.
Robot read_robot(const JsonValue& v, const SiteNames& names, std::size_t i, std::size_t count) {
  const JsonObject o(v, {"name", "start", "end", "interval"});
  Robot r;
  if (count > 1) r.name += std::to_string(i + 1);
  if (o.has("name")) r.name = o.member("name").string();
  r.start = names.find(o.required("start"));
  r.end = names.find(o.required("end"));
  const JsonValue iv = o.required("interval");
  iv.array_of(2);
  r.t_begin = iv.element(0).number();
  r.t_end = iv.element(1).number();
  return r;
}

Reward read_reward(const JsonValue& v) {
  if (v.raw().is_number()) return Reward::constant(v.number());
  if (!v.raw().is_object()) v.wrong_type("a number or {\"piecewise\": [[t, value], ...]}");
  const JsonObject o(v, {"piecewise"});
  const JsonValue pw = o.required("piecewise");
  std::vector<Reward::Point> points;
  for (std::size_t i = 0; i < pw.array().size(); ++i) {
    const JsonValue pt = pw.element(i);
    pt.array_of(2);
    points.push_back({pt.element(0).number(), pt.element(1).number()});
  }
  return Reward::piecewise(std::move(points), v.source() + ": " + pw.path());
}

// A window bound: a number, or null for "unbounded" on that side.
Time read_bound(const JsonValue& v, Time unbounded) { return v.is_null() ? unbounded : v.number(); }

struct MutexRef {
  long long number = -1;  // explicit group number
  std::string name;       // or a group name, numbered after all explicit ones
};

Visit read_visit(const JsonValue& v, const SiteNames& names, MutexRef& mutex) {
  const JsonObject o(v, {"name", "from", "to", "duration", "window", "reward", "required", "mutex"});
  Visit vis;
  vis.name = o.required("name").string();
  vis.from = names.find(o.required("from"));
  vis.to = o.has("to") ? names.find(o.member("to")) : vis.from;
  if (o.has("duration")) vis.duration = o.member("duration").number();
  if (o.has("window") && !o.member("window").is_null()) {
    const JsonValue w = o.member("window");
    w.array_of(2);
    vis.window_open = read_bound(w.element(0), -kInfTime);
    vis.window_close = read_bound(w.element(1), kInfTime);
  }
  if (o.has("reward")) vis.reward = read_reward(o.member("reward"));
  if (o.has("required")) vis.required = o.member("required").boolean();
  if (o.has("mutex")) {
    const JsonValue m = o.member("mutex");
    if (m.raw().is_string()) {
      mutex.name = m.string();
      if (mutex.name.empty()) m.fail("empty mutex group name");
    } else if (m.raw().is_number()) {
      mutex.number = m.integer();
      if (mutex.number < 0 || mutex.number > 1'000'000'000) m.fail("group number must be in 0..1e9");
    } else {
      m.wrong_type("a group name (string) or a group number");
    }
  }
  return vis;
}

// Group names get the numbers after the largest explicit one, in order of
// first appearance, so that written files (numbers) read back identically.
void number_mutex_groups(std::vector<Visit>& visits, const std::vector<MutexRef>& refs) {
  long long next = 0;
  for (const MutexRef& r : refs) next = std::max(next, r.number + 1);
  std::map<std::string, long long> by_name;
  for (std::size_t i = 0; i < visits.size(); ++i) {
    const MutexRef& r = refs[i];
    if (!r.name.empty()) {
      auto [it, fresh] = by_name.emplace(r.name, next);
      if (fresh) ++next;
      visits[i].mutex = static_cast<int>(it->second);
    } else {
      visits[i].mutex = static_cast<int>(r.number);
    }
  }
}

std::vector<Objective> read_objectives(const JsonValue& v) {
  std::vector<Objective> out;
  for (std::size_t i = 0; i < v.array().size(); ++i) {
    const JsonObject o(v.element(i), {"kind", "name"});
    const JsonValue kind = o.required("kind");
    const auto k = objective_kind_from_string(kind.string());
    if (!k)
      kind.fail("unknown objective kind " + json_quoted(kind.string()) +
                " (expected required_reward, required_start_sum, optional_reward, total_reward or "
                "travel_time)");
    Objective obj{*k, o.has("name") ? o.member("name").string() : std::string(to_string(*k))};
    if (obj.name.empty()) o.member("name").fail("empty objective name");
    out.push_back(std::move(obj));
  }
  return out;
}

// ----------------------------------------------------------------- writing

nlohmann::ordered_json number_or_null(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json write_reward(const Reward& r) {
  const auto& pts = r.points();
  // Reward::constant stores one breakpoint at t = 0; anything else is piecewise.
  if (pts.size() == 1 && pts[0].t == 0.0) return pts[0].value;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& p : pts) list.push_back({p.t, p.value});
  return {{"piecewise", std::move(list)}};
}

}  // namespace

Problem problem_from_json(const nlohmann::json& j, const std::string& source) {
  const JsonValue root(j, "", source);
  check_header(root);
  const JsonObject top(root,
                       {"format", "version", "name", "sites", "travel", "robots", "visits", "objectives"});
  Problem p;
  p.name = top.has("name") ? top.member("name").string() : std::filesystem::path(source).stem().string();
  SiteNames names;
  p.sites = read_sites(top.required("sites"), names);
  p.travel = read_travel(top.required("travel"), p.sites, names);
  const JsonValue robots = top.required("robots");
  for (std::size_t i = 0; i < robots.array().size(); ++i)
    p.robots.push_back(read_robot(robots.element(i), names, i, robots.array().size()));
  if (top.has("visits")) {
    const JsonValue visits = top.member("visits");
    std::vector<MutexRef> mutexes(visits.array().size());
    for (std::size_t i = 0; i < visits.array().size(); ++i)
      p.visits.push_back(read_visit(visits.element(i), names, mutexes[i]));
    number_mutex_groups(p.visits, mutexes);
  }
  p.objectives =
      top.has("objectives") ? read_objectives(top.member("objectives")) : Problem::paper_objectives();
  validate(p, source);
  return p;
}

Problem read_json_problem(std::istream& in, const std::string& source) {
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(source + ": read error");
  return problem_from_json(formats_detail::parse_json_text(text, source), source);
}

nlohmann::ordered_json problem_to_json(const Problem& p) {
  using OJ = nlohmann::ordered_json;
  auto fail = [&](const std::string& field, const std::string& msg) {
    throw InputError("problem_to_json: " + field + ": " + msg);
  };
  if (!p.travel) fail("travel", "missing");
  // Sites are written by name, so names must identify them.
  std::set<std::string> seen;
  for (std::size_t i = 0; i < p.sites.size(); ++i)
    if (p.sites[i].name.empty() || !seen.insert(p.sites[i].name).second)
      fail(index("sites", i) + ".name",
           "empty or duplicate name " + json_quoted(p.sites[i].name) + " cannot be referred to");
  auto site = [&](SiteId s, const std::string& field) -> const std::string& {
    if (static_cast<int>(s) < 0 || idx(s) >= p.sites.size()) fail(field, "site index out of range");
    return p.sites[idx(s)].name;
  };

  OJ out;
  out["format"] = kProblemFormat;
  out["version"] = kProblemVersion;
  out["name"] = p.name;
  OJ sites = OJ::array();
  for (const Site& s : p.sites) sites.push_back({{"name", s.name}, {"x", s.x}, {"y", s.y}});
  out["sites"] = std::move(sites);

  const TravelSpec& spec = p.travel->spec;
  OJ travel;
  travel["kind"] = kind_name(spec.kind);
  switch (spec.kind) {
    case TravelSpec::Kind::matrix: {
      const TravelMatrix& m = p.travel->matrix;
      OJ rows = OJ::array();
      for (std::size_t i = 0; i < m.size(); ++i) {
        OJ row = OJ::array();
        for (std::size_t k = 0; k < m.size(); ++k) row.push_back(number_or_null(m(site_id(i), site_id(k))));
        rows.push_back(std::move(row));
      }
      travel["matrix"] = std::move(rows);
      break;
    }
    case TravelSpec::Kind::euclidean:
      travel["decimals"] = spec.decimals;
      break;
    case TravelSpec::Kind::graph: {
      OJ edges = OJ::array();
      for (std::size_t e = 0; e < spec.edges.size(); ++e) {
        const auto& ed = spec.edges[e];
        const std::string f = index("travel.edges", e);
        edges.push_back({{"a", site(ed.a, f + ".a")}, {"b", site(ed.b, f + ".b")}, {"time", ed.time}});
      }
      travel["edges"] = std::move(edges);
      break;
    }
  }
  out["travel"] = std::move(travel);

  OJ robots = OJ::array();
  for (std::size_t r = 0; r < p.robots.size(); ++r) {
    const Robot& rb = p.robots[r];
    const std::string f = index("robots", r);
    robots.push_back({{"name", rb.name},
                      {"start", site(rb.start, f + ".start")},
                      {"end", site(rb.end, f + ".end")},
                      {"interval", {rb.t_begin, rb.t_end}}});
  }
  out["robots"] = std::move(robots);

  OJ visits = OJ::array();
  for (std::size_t i = 0; i < p.visits.size(); ++i) {
    const Visit& v = p.visits[i];
    const std::string f = index("visits", i);
    OJ o;
    o["name"] = v.name;
    o["from"] = site(v.from, f + ".from");
    if (v.to != v.from) o["to"] = site(v.to, f + ".to");
    o["duration"] = v.duration;
    if (std::isfinite(v.window_open) || std::isfinite(v.window_close))
      o["window"] = {number_or_null(v.window_open), number_or_null(v.window_close)};
    o["reward"] = write_reward(v.reward);
    o["required"] = v.required;
    if (v.mutex >= 0) o["mutex"] = v.mutex;
    visits.push_back(std::move(o));
  }
  out["visits"] = std::move(visits);

  OJ objectives = OJ::array();
  for (const Objective& ob : p.objectives)
    objectives.push_back({{"kind", to_string(ob.kind)}, {"name", ob.name}});
  out["objectives"] = std::move(objectives);
  return out;
}

}  // namespace exsched
