#include "commands.hpp"

#include <cmath>
#include <iostream>
#include <set>
#include <sstream>

#include "exsched/harness/solution.hpp"
#include "exsched/problem/check.hpp"
#include "exsched/problem/formats.hpp"
#include "exsched/problem/generators.hpp"
#include "exsched/mip/backend_model.hpp"
#include "exsched/runner/checks.hpp"
#include "exsched/solvers/registry.hpp"

namespace exsched::cli {

int& exit_code() {
  static int code = kExitOk;
  return code;
}

namespace {

LogLevel log_level_from(const std::string& s) {
  if (s == "quiet") return LogLevel::quiet;
  if (s == "warning") return LogLevel::warning;
  if (s == "info") return LogLevel::info;
  if (s == "debug") return LogLevel::debug;
  throw InputError("--log-level: unknown level '" + s + "' (known: quiet, warning, info, debug)");
}

void emit(const std::string& out_path, const std::string& text) {
  if (out_path.empty() || out_path == "-") {
    std::cout << text;
    std::cout.flush();
  } else {
    write_file_atomically(out_path, text);
  }
}

// --robots M (0: the file's robots): a team of M copies of the file's robot.
void add_robots_option(CLI::App* cmd, int& robots) {
  cmd->add_option("--robots", robots,
                  "a team of M identical robots made from the file's only robot (Team OPTW; 0: the robots of "
                  "the file)")
      ->capture_default_str()->check(CLI::Range(0, static_cast<int>(kMaxRobots)).description("0 to 64"));
}

Problem load_problem(const std::string& path, const std::string& fmt, int robots) {
  Problem p = read_problem(path, format_from_string(fmt));
  if (robots > 0) p = with_robots(std::move(p), static_cast<std::size_t>(robots), path);
  return p;
}

const char* type_name(OptionSpec::Type t) {
  switch (t) {
    case OptionSpec::Type::boolean: return "bool";
    case OptionSpec::Type::integer: return "int";
    case OptionSpec::Type::real: return "real";
    case OptionSpec::Type::text: return "text";
  }
  return "?";
}

}  // namespace

void add_backends(CLI::App& app) {
  auto* cmd = app.add_subcommand("backends", "list the registered backends, one per line");
  static bool with_options = false, markdown = false;
  cmd->add_flag("--options", with_options, "also list each backend's options (name, type, default, description)");
  cmd->add_flag("--markdown", markdown, "print the backends as the Markdown table of README.md");
  cmd->callback([] {
    if (markdown) {
      std::cout << "| backend | kind | what |\n|---|---|---|\n";
      for (const auto& b : backends())
        std::cout << "| `" << b.name << "` | " << (b.kind == BackendKind::gap ? "gap" : "whole")
                  << (b.exact ? ", exact" : "") << " | " << b.description << " |\n";
      return;
    }
    for (const auto& b : backends()) {
      std::cout << b.name << "\t" << (b.kind == BackendKind::gap ? "gap" : "whole") << "\t"
                << (b.exact ? "exact" : "heuristic") << "\t" << b.description << '\n';
      if (with_options) {
        auto s = make_solver(b.name);
        for (const auto& o : s->options()) {
          std::string type = type_name(o.type);
          if (!o.choices.empty()) {
            type = "one of";
            for (std::size_t i = 0; i < o.choices.size(); ++i) type += (i ? "|" : " ") + o.choices[i];
          }
          std::cout << "    " << o.name << " (" << type << ", default " << o.default_value << "): " << o.description
                    << '\n';
        }
      }
    }
  });
}

void add_info(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "read an instance, validate it and print a summary");
  static std::string path, fmt = "auto";
  static int robots = 0;
  cmd->add_option("INSTANCE", path, "instance file")->required();
  cmd->add_option("--format", fmt, "auto|json|optw|tsptw")->capture_default_str();
  add_robots_option(cmd, robots);
  cmd->callback([] {
    const Problem p = load_problem(path, fmt, robots);
    std::size_t req = 0, traversals = 0;
    std::set<int> groups;
    for (const auto& v : p.visits) {
      req += v.required ? 1 : 0;
      traversals += v.from != v.to ? 1 : 0;
      if (v.mutex >= 0) groups.insert(v.mutex);
    }
    std::cout << "name: " << p.name << "\nsites: " << p.sites.size() << "\nvisits: " << p.visits.size()
              << " (" << req << " required, " << p.visits.size() - req << " optional, " << traversals
              << " traversals)\nmutex groups: " << groups.size() << '\n';
    if (p.robots.size() > 1) std::cout << "robots: " << p.robots.size() << '\n';
    for (const Robot& r : p.robots)
      std::cout << "robot" << (p.robots.size() > 1 ? " " + r.name : std::string()) << ": "
                << p.sites[idx(r.start)].name << " -> " << p.sites[idx(r.end)].name << " over [" << r.t_begin
                << ", " << r.t_end << "]\n";
    std::cout << "objectives:";
    for (const auto& o : p.objectives)
      std::cout << ' ' << o.name << '(' << (sense_of(o.kind) == Sense::maximize ? "max " : "min ")
                << to_string(o.kind) << ')';
    std::cout << '\n';
  });
}

void add_solve(CLI::App& app) {
  auto* cmd = app.add_subcommand("solve", "solve an instance with one backend; writes one solution JSON");
  static std::string path, fmt = "auto", backend = "hill-climb", out, level = "warning", model_out;
  static double time_limit = 60.0, gap = 1e-9;
  static std::uint64_t seed = 1;
  static long long nodes = -1;
  static int warmup = 0, robots = 0;
  static std::vector<std::string> opts;
  cmd->add_option("INSTANCE", path, "instance file (json, optw or tsptw)")->required();
  cmd->add_option("--backend,-b", backend, "backend name (see `exsched backends`)")->capture_default_str();
  cmd->add_option("--time-limit", time_limit, "wall-clock limit in seconds for the whole solve")
      ->capture_default_str()->check(cli_checks::positive());
  cmd->add_option("--seed", seed, "seed of every random choice")->capture_default_str();
  cmd->add_option("--node-limit", nodes, "exact backends: branch-and-bound node limit (-1: none)")
      ->capture_default_str();
  cmd->add_option("--gap", gap, "exact backends: relative gap at which to stop")
      ->capture_default_str()->check(cli_checks::non_negative());
  cmd->add_option("--format", fmt, "auto|json|optw|tsptw")->capture_default_str();
  add_robots_option(cmd, robots);
  cmd->add_option("--opt", opts, "backend option KEY=VALUE (repeatable; see `exsched backends --options`)");
  cmd->add_option("--log-level", level, "quiet|warning|info|debug")->capture_default_str();
  cmd->add_option("--warmup", warmup,
                  "solve this many times first (same options, each at most min(time limit, 0.25 s), a fresh "
                  "backend object each, results discarded), so that the measured solve runs in a warm process")
      ->capture_default_str()->check(CLI::Range(0, 100));
  cmd->add_option("-o,--output", out, "solution file (default: stdout)");
  cmd->add_option("--write-model", model_out,
                  "also write the MIP our exact backends solve (the gap orienteering model, or the request "
                  "model when the instance has requests) as free MPS to this file, for outside solvers");
  cmd->callback([] {
    const Problem p = load_problem(path, fmt, robots);
    auto solver = make_solver(backend);
    SolveOptions so;
    so.time_limit_s = time_limit;
    so.seed = seed;
    so.node_limit = nodes;
    so.relative_gap = gap;
    so.log_level = log_level_from(level);
    so.params = parse_params(opts);
    validate_params(backend, solver->options(), so.params);
    if (!model_out.empty()) {
      // The model the backend would build from its --opt values (validated above).
      const std::string written = write_gap_backend_model(p, model_out, backend, so.params);  // throws InputError
      std::cerr << "exsched: " << written << '\n';
    }
    CheckedResult cr;
    if (Support s = solver->supports(p); !s.ok) {
      cr.result.status = Status::unsupported;
      cr.result.backend = backend;
      cr.result.message = s.reason;
    } else {
      SolveOptions warm = so;
      warm.time_limit_s = std::min(so.time_limit_s, 0.25);
      for (int i = 0; i < warmup; ++i) (void)make_solver(backend)->solve(p, warm);
      cr = solve_and_check(*solver, p, so);
    }
    const auto j = solution_to_json(p, cr.result, cr.checked ? &cr.report : nullptr);
    emit(out, j.dump(2) + "\n");
    if (cr.checked && !cr.report.valid()) {
      std::cerr << "exsched: backend '" << backend << "' returned a schedule the checker rejects: "
                << cr.report.violations.front().message << '\n';
      exit_code() = kExitFailure;
    } else if (cr.result.status == Status::error || cr.result.status == Status::unsupported) {
      std::cerr << "exsched: backend '" << backend << "': " << to_string(cr.result.status) << ": "
                << cr.result.message << '\n';
      exit_code() = kExitFailure;
    }
  });
}

void add_check(CLI::App& app) {
  auto* cmd = app.add_subcommand("check", "verify a solution against an instance with the independent checker");
  static std::string path, sol, fmt = "auto";
  static int robots = 0;
  cmd->add_option("INSTANCE", path, "instance file")->required();
  cmd->add_option("SOLUTION", sol, "solution JSON (as written by `exsched solve`) or a bare schedule")->required();
  cmd->add_option("--format", fmt, "instance format: auto|json|optw|tsptw")->capture_default_str();
  add_robots_option(cmd, robots);
  cmd->callback([] {
    const Problem p = load_problem(path, fmt, robots);
    const nlohmann::json j = read_json_file(sol);
    const bool wrapped = j.is_object() && j.contains("schedule");
    if (wrapped && j["schedule"].is_null())
      throw InputError(sol + ": schedule: the solution holds no schedule (status " +
                       (j.contains("status") ? j["status"].dump() : std::string("?")) + ")");
    const Schedule s = schedule_from_json(p, wrapped ? j["schedule"] : j, sol);
    const CheckReport rep = check(p, s);
    if (rep.valid()) {
      std::cout << "valid\n";
      for (std::size_t i = 0; i < p.objectives.size(); ++i)
        std::cout << p.objectives[i].name << ' ' << rep.objective[i] << '\n';
      exit_code() = kExitOk;
    } else {
      std::cout << "invalid: " << rep.violations.size() << " violation(s)\n";
      for (const auto& v : rep.violations) std::cout << to_string(v.kind) << ": " << v.message << '\n';
      exit_code() = kExitInvalid;
    }
  });
}

void add_generate(CLI::App& app) {
  auto* cmd = app.add_subcommand("generate", "write a seeded generated instance as native JSON");
  cmd->require_subcommand(1, 1);
  static std::string out;
  static OfficeParams op;
  static std::string reward = "informed";
  auto* office = cmd->add_subcommand("office", "the paper's Section 6 office world, one interval");
  office->add_option("--seed", op.seed, "seed")->capture_default_str();
  office->add_option("--requests", op.requests, "user requests")->capture_default_str()->check(CLI::Range(0, 64));
  office->add_option("--interval", op.interval, "minutes of operation")->capture_default_str()->check(cli_checks::positive());
  office->add_option("--min-window", op.min_window, "shortest request window, minutes")->capture_default_str()->check(cli_checks::positive());
  office->add_option("--max-window", op.max_window, "longest request window, minutes")->capture_default_str()->check(cli_checks::positive());
  office->add_option("--reward", reward, "exploration reward: informed (Eq. 5) or uniform (1.0)")->capture_default_str();
  office->add_option("--truth", op.truth, "the truth's family: eq3 (the paper's) or two-bump")->capture_default_str();
  office->add_option("--door-model", op.door_model, "a door-model file as the truth (docs/formats.md)");
  office->add_option("--robots", op.robots, "robots sharing the building, all from the home lobby (the same requests)")
      ->capture_default_str()->check(CLI::Range(1, static_cast<int>(kMaxRobots)));
  office->add_option("-o,--output", out, "output file (default: stdout)");
  office->callback([] {
    if (reward == "informed") op.exploration_reward = ExplorationReward::informed;
    else if (reward == "uniform") op.exploration_reward = ExplorationReward::uniform;
    else throw InputError("--reward: unknown value '" + reward + "' (known: informed, uniform)");
    if (op.min_window > op.max_window) throw InputError("--min-window: larger than --max-window");
    emit(out, problem_to_json(generate_office(op)).dump(1) + "\n");
  });
  static OptwRandomParams rp;
  auto* optw = cmd->add_subcommand("optw-random", "a seeded random OPTW instance for scaling studies");
  optw->add_option("--seed", rp.seed, "seed")->capture_default_str();
  optw->add_option("--visits", rp.visits, "number of visits")->capture_default_str()->check(CLI::Range(1, 1000000));
  optw->add_option("--window-width", rp.window_width, "time-window width")->capture_default_str()->check(cli_checks::positive());
  optw->add_option("--budget", rp.budget, "time budget Tmax")->capture_default_str()->check(cli_checks::positive());
  optw->add_option("--service", rp.service, "service time per visit")->capture_default_str()->check(cli_checks::non_negative());
  optw->add_option("--max-reward", rp.max_reward, "rewards drawn in 1..max")->capture_default_str()->check(CLI::Range(1, 1000000));
  optw->add_option("-o,--output", out, "output file (default: stdout)");
  optw->callback([] { emit(out, problem_to_json(generate_optw_random(rp)).dump(1) + "\n"); });
  static TsptwRandomParams tp;
  auto* tsptw = cmd->add_subcommand("tsptw-random", "a seeded TSPTW instance built as Dumas et al. (1995) built theirs");
  tsptw->add_option("--seed", tp.seed, "seed")->capture_default_str();
  tsptw->add_option("--visits", tp.visits, "number of customers")->capture_default_str()->check(CLI::Range(1, 100000));
  tsptw->add_option("--width", tp.width, "largest window width w")->capture_default_str()->check(cli_checks::non_negative());
  tsptw->add_option("-o,--output", out, "output file (default: stdout)");
  tsptw->callback([] { emit(out, problem_to_json(generate_tsptw_random(tp)).dump(1) + "\n"); });
}

}  // namespace exsched::cli
