#include "exsched/runner/jobs.hpp"

#include <glob.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "exsched/problem/formats.hpp"
#include "exsched/runner/generate.hpp"
#include "exsched/runner/hash.hpp"
#include "exsched/runner/transform.hpp"
#include "exsched/solvers/registry.hpp"

namespace exsched::runner {

namespace fs = std::filesystem;

namespace {

std::string exact(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// An instance before its file is read or generated.
struct Slot {
  const InstanceSource* src = nullptr;
  std::string file;      // file sources: absolute path
  std::string id;
  std::string family;
  GridPoint point;       // generator sources
  std::uint64_t seed = 0;
  std::size_t gap = 0;   // per-gap generator sources: the gap's index in the interval
  std::size_t robots = 1;
  std::string known_name;  // the known-value key before the team suffix
};

/// One slot per team size of the source ("robots"), the id suffixed "/m=M"
/// for M > 1; the slot itself when the source names none.
void push_per_team(const InstanceSource& src, Slot s, std::vector<Slot>& slots) {
  if (src.robots.empty()) {
    slots.push_back(std::move(s));
    return;
  }
  for (const std::size_t m : src.robots) {
    Slot t = s;
    t.robots = m;
    if (m > 1) t.id += "/m=" + std::to_string(m);
    slots.push_back(std::move(t));
  }
}

std::string factor_text(double f) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", f);
  return buf;
}

/// The gaps of one (grid point, seed) of a per-gap source, made once.
class GapCache {
 public:
  const std::vector<GeneratedGap>& get(const InstanceSource& src, const GridPoint& gp, std::uint64_t seed) {
    const std::string key = src.where + "|" + grid_point_id(gp, seed);
    auto it = items_.find(key);
    if (it == items_.end()) it = items_.emplace(key, generate_gaps(src.generator, gp, seed)).first;
    return it->second;
  }

 private:
  std::map<std::string, std::vector<GeneratedGap>> items_;
};

std::vector<std::string> glob_sorted(const std::string& pattern) {
  glob_t g{};
  std::vector<std::string> out;
  const int rc = ::glob(pattern.c_str(), 0, nullptr, &g);
  if (rc == 0)
    for (std::size_t i = 0; i < g.gl_pathc; ++i)
      if (fs::is_regular_file(g.gl_pathv[i])) out.emplace_back(g.gl_pathv[i]);
  ::globfree(&g);
  std::sort(out.begin(), out.end());  // byte order, not the locale's collation
  return out;
}

std::string file_id(const fs::path& file, const std::optional<std::string>& data_dir) {
  if (data_dir) {
    const fs::path rel = file.lexically_relative(fs::path(*data_dir));
    if (!rel.empty() && *rel.begin() != "..") return (rel.parent_path() / rel.stem()).generic_string();
  }
  return (file.parent_path().filename() / file.stem()).generic_string();
}

void plan_files(const InstanceSource& src, const ExpandContext& ctx, std::vector<Slot>& slots) {
  std::vector<std::string> files;
  for (const auto& pat : src.patterns) {
    const bool absolute = fs::path(pat).is_absolute();
    if (!absolute && !ctx.data_dir) {
      ctx.note(src.where + " '" + pat + "': skipped: data folder absent (give --data DIR or set EXSCHED_DATA)");
      continue;
    }
    const std::string full = absolute ? pat : (fs::path(*ctx.data_dir) / pat).string();
    const auto matched = glob_sorted(full);
    if (matched.empty()) ctx.note(src.where + " '" + pat + "': skipped: matches no file (" + full + ")");
    for (const auto& m : matched)
      if (std::find(files.begin(), files.end(), m) == files.end()) files.push_back(m);
  }
  for (const auto& f : files) {
    Slot s;
    s.src = &src;
    s.file = fs::absolute(f).lexically_normal().string();
    s.id = file_id(fs::path(s.file), ctx.data_dir);
    s.known_name = fs::path(s.file).stem().string();
    if (src.widen_windows > 0) {
      const std::string w = "/widen=" + factor_text(src.widen_windows);
      s.id += w;
      s.known_name += w;
    }
    s.family = src.family.empty() ? fs::path(s.file).parent_path().filename().string() : src.family;
    push_per_team(src, std::move(s), slots);
  }
}

void plan_generator(const InstanceSource& src, GapCache& gaps, std::vector<Slot>& slots) {
  // Odometer over the grid, last key fastest.
  std::vector<std::size_t> at(src.grid.size(), 0);
  while (true) {
    GridPoint gp;
    for (std::size_t i = 0; i < src.grid.size(); ++i) gp.emplace_back(src.grid[i].first, src.grid[i].second[at[i]]);
    for (const auto seed : src.seeds) {
      Slot s;
      s.src = &src;
      s.point = gp;
      s.seed = seed;
      s.family = src.family;
      s.id = src.family + "/" + grid_point_id(gp, seed);
      s.known_name = s.id;
      if (!src.per_gap) {
        push_per_team(src, s, slots);
        continue;
      }
      for (const auto& g : gaps.get(src, gp, seed)) {
        Slot t = s;
        t.gap = g.gap;
        t.id = s.id + "/gap=" + std::to_string(g.gap);
        t.known_name = t.id;
        slots.push_back(std::move(t));
      }
    }
    std::size_t i = src.grid.size();
    while (i > 0) {
      --i;
      if (++at[i] < src.grid[i].second.size()) break;
      at[i] = 0;
      if (i == 0) return;
    }
    if (src.grid.empty()) return;
  }
}

// Writes `text` into the cache as <hash>.json (once) and points `inst` at it.
void cache_json(Instance& inst, const std::string& text, const ExpandContext& ctx) {
  inst.hash = content_hash(text);
  inst.format = "json";
  inst.path = (fs::path(ctx.cache_dir) / (inst.hash + ".json")).string();
  if (!fs::exists(inst.path)) {
    fs::create_directories(ctx.cache_dir);
    write_file_atomically(inst.path, text);
  }
}

std::shared_ptr<const Instance> materialize(const Slot& s, const ExpandContext& ctx,
                                            const std::map<std::string, KnownValue>& known, GapCache& gaps) {
  auto inst = std::make_shared<Instance>();
  inst->id = s.id;
  inst->family = s.family;
  inst->robots = s.robots;
  if (auto it = known.find(known_key(s.known_name, s.robots)); it != known.end()) inst->known = it->second;
  if (!s.src->is_generator() && s.src->widen_windows > 0) {
    const Problem p = read_problem(s.file, format_from_string(s.src->format));
    cache_json(*inst, problem_to_json(widen_windows(p, s.src->widen_windows, s.file)).dump(1) + "\n", ctx);
  } else if (!s.src->is_generator()) {
    inst->path = s.file;
    inst->format = s.src->format;
    inst->hash = content_hash(read_file_bytes(s.file));
  } else if (s.src->per_gap) {
    std::string text;
    for (const auto& g : gaps.get(*s.src, s.point, s.seed))
      if (g.gap == s.gap) text = problem_to_json(g.problem).dump(1) + "\n";
    cache_json(*inst, text, ctx);
  } else {
    cache_json(*inst, problem_to_json(generate(s.src->generator, s.point, s.seed)).dump(1) + "\n", ctx);
  }
  // A team is another instance: resume and dedup must not take m = 2's
  // record for m = 3's. One robot keeps the file's hash (and its old job ids).
  if (s.robots > 1) inst->hash = content_hash(inst->hash + "\nrobots=" + std::to_string(s.robots));
  return inst;
}

}  // namespace

Problem load_instance(const Instance& inst) {
  Problem p = read_problem(inst.path, format_from_string(inst.format));
  if (inst.robots > 1) p = with_robots(std::move(p), inst.robots, inst.path);
  return p;
}

std::string known_key(const std::string& name, std::size_t robots) {
  return robots > 1 ? name + "/m=" + std::to_string(robots) : name;
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  auto parse = [&](std::string_view part, std::size_t& out) {
    const auto r = std::from_chars(part.data(), part.data() + part.size(), out);
    return r.ec == std::errc() && r.ptr == part.data() + part.size() && !part.empty();
  };
  const std::string_view t(text);
  if (slash == std::string::npos || !parse(t.substr(0, slash), s.k) || !parse(t.substr(slash + 1), s.n) ||
      s.n < 1 || s.k < 1 || s.k > s.n)
    throw InputError("--shard: expected K/N with 1 <= K <= N, got '" + text + "'");
  return s;
}

std::string job_id(const Instance& inst, const BackendEntry& b, std::uint64_t seed, const Limits& l,
                   std::size_t repeat) {
  // The canonical text; changing it changes every id, so it carries a version.
  std::string t = "exsched-job/1\ninstance=" + inst.hash + "\nformat=" + inst.format + "\nbackend=" + b.name +
                  "\ncommand=";
  for (const auto& c : b.command) t += c + '\x1f';
  t += "\noptions=";
  for (const auto& [k, v] : b.options) t += k + '=' + v + '\x1f';
  t += "\nseed=" + std::to_string(seed) + "\ntime_limit_s=" + exact(l.time_limit_s) +
       "\nmemory_mb=" + exact(l.memory_mb) + "\nnode_limit=" + std::to_string(l.node_limit) + "\n";
  if (repeat > 1) t += "repeat=" + std::to_string(repeat) + "\n";
  if (b.warmup > 0) t += "warmup=" + std::to_string(b.warmup) + "\n";
  return content_hash(t);
}

namespace {

/// One CSV line: fields split at commas outside double quotes; "" inside
/// quotes is a quote. Returns false on an unterminated quote.
bool split_csv(const std::string& line, std::vector<std::string>& out) {
  out.assign(1, std::string());
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') out.back() += '"', ++i;
      else if (c == '"') quoted = false;
      else out.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return !quoted;
}

}  // namespace

std::map<std::string, KnownValue> read_known(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  auto fail = [&](int lineno, const std::string& what) -> void {
    throw InputError(path + ":" + std::to_string(lineno) + ": " + what);
  };
  std::string line;
  if (!std::getline(in, line)) fail(1, "missing header (expected columns instance,value[,proven])");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::vector<std::string> head;
  if (!split_csv(line, head)) fail(1, "unterminated quote in the header");
  auto col = [&](const std::string& n) -> long {
    const auto it = std::find(head.begin(), head.end(), n);
    return it == head.end() ? -1 : static_cast<long>(it - head.begin());
  };
  const long ci = col("instance"), cv = col("value"), cp = col("proven"), cr = col("robots");
  if (ci < 0 || cv < 0) fail(1, "header needs columns 'instance' and 'value' (got '" + line + "')");
  const std::size_t need = static_cast<std::size_t>(std::max({ci, cv, cp, cr})) + 1;
  std::map<std::string, KnownValue> out;
  std::map<std::string, int> first_line;
  std::vector<std::string> f;
  for (int lineno = 2; std::getline(in, line); ++lineno) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (!split_csv(line, f)) fail(lineno, "unterminated quote");
    if (f.size() < need)
      fail(lineno, "expected at least " + std::to_string(need) + " columns (" + std::to_string(f.size()) +
                       " given): '" + line + "'");
    const auto at = [&](long c) { return f[static_cast<std::size_t>(c)]; };
    const std::string name = at(ci);
    if (name.empty()) fail(lineno, "instance: empty");
    KnownValue kv;
    const std::string v = at(cv);
    const auto r = std::from_chars(v.data(), v.data() + v.size(), kv.value);
    if (v.empty() || r.ec != std::errc() || r.ptr != v.data() + v.size())
      fail(lineno, "value: expected a number, got '" + v + "'");
    if (cp >= 0) {
      const std::string pr = at(cp);
      if (pr != "yes" && pr != "no") fail(lineno, "proven: expected yes or no, got '" + pr + "'");
      kv.proven = pr == "yes";
    }
    std::size_t robots = 1;
    if (cr >= 0) {
      const std::string m = at(cr);
      const auto rr = std::from_chars(m.data(), m.data() + m.size(), robots);
      if (m.empty() || rr.ec != std::errc() || rr.ptr != m.data() + m.size() || robots < 1 || robots > kMaxRobots)
        fail(lineno, "robots: expected a team size in 1.." + std::to_string(kMaxRobots) + ", got '" + m + "'");
    }
    const std::string key = known_key(name, robots);
    if (const auto [it, fresh] = first_line.emplace(key, lineno); !fresh)
      fail(lineno, "instance '" + name + "'" + (cr >= 0 ? " with robots " + std::to_string(robots) : std::string()) +
                       " listed twice (first on line " + std::to_string(it->second) + ")");
    out[key] = kv;
  }
  return out;
}

std::vector<Job> expand(const Suite& suite, const ExpandContext& ctx) {
  std::vector<Slot> slots;
  GapCache gaps;
  for (const auto& src : suite.instances) {
    if (src.is_generator()) plan_generator(src, gaps, slots);
    else plan_files(src, ctx, slots);
  }
  std::map<std::string, KnownValue> known;
  for (const auto& k : suite.known) {
    const bool beside_suite = k.rfind("./", 0) == 0 || k.rfind("../", 0) == 0;
    if (!ctx.data_dir && !fs::path(k).is_absolute() && !beside_suite) continue;  // already said: data folder absent
    const fs::path p = fs::path(k).is_absolute() ? fs::path(k)
                       : beside_suite            ? fs::path(suite.source).parent_path() / k
                                                 : fs::path(*ctx.data_dir) / k;
    if (!fs::exists(p)) {
      ctx.note("known '" + k + "': skipped: no such file (" + p.string() + "); no gaps for those instances");
      continue;
    }
    for (const auto& [name, v] : read_known(p.string())) known.emplace(name, v);  // the first CSV naming it wins
  }

  std::vector<Job> jobs;
  std::map<std::size_t, std::shared_ptr<const Instance>> made;
  std::map<std::string, std::unique_ptr<Solver>> solvers;      // for the "all" supports() filter
  std::map<std::string, std::pair<std::size_t, std::string>> dropped;  // label -> (count, a reason)
  std::size_t index = 0;
  for (std::size_t si = 0; si < slots.size(); ++si) {
    for (const auto& b : suite.backends) {
      for (std::size_t rs = 0; rs < b.seeds.size() * b.repeats; ++rs) {
        const std::uint64_t seed = b.seeds[rs / b.repeats];
        const std::size_t repeat = rs % b.repeats + 1;
        const std::size_t my_index = index++;
        if (!ctx.shard.contains(my_index)) continue;
        auto& inst = made[si];
        if (!inst) inst = materialize(slots[si], ctx, known, gaps);
        if (b.from_all && ctx.load) {
          auto& solver = solvers[b.name];
          if (!solver) solver = make_solver(b.name);
          std::shared_ptr<const Problem> p;
          try {
            p = ctx.load(*inst);
          } catch (const InputError&) {
            // unreadable instance: keep the job, the child reports the error
          }
          if (p) {
            if (const Support sup = solver->supports(*p); !sup.ok) {
              auto& d = dropped[b.label];
              ++d.first;
              if (d.second.empty()) d.second = inst->id + ": " + sup.reason;
              continue;
            }
          }
        }
        Job j;
        j.index = my_index;
        j.instance = inst;
        j.backend = &b;
        j.seed = seed;
        j.repeat = repeat;
        j.limits = b.limits;
        j.id = job_id(*inst, b, seed, j.limits, repeat);
        jobs.push_back(std::move(j));
      }
    }
  }
  for (const auto& [label, d] : dropped)
    ctx.note("backend '" + label + "' (from \"all\") does not support " + std::to_string(d.first) +
             " job(s); left out (e.g. " + d.second + ")");
  return jobs;
}

}  // namespace exsched::runner
