// orienteering_bench: the benchmarks of issue 4 (docs/orienteering.md).
//   orienteering_bench optw --dir ../shared/instances/optw --backend ils --seeds 10 --time-limit 1 ...
//   orienteering_bench office --instances 20 --backend hill-climb --backend ils ...
#include <CLI/CLI.hpp>
#include <iostream>

#include "exsched/problem/types.hpp"
#include "exsched/solvers/registry.hpp"
#include "suites.hpp"

namespace exsched::bench {

BackendRun parse_backend(const std::string& text) {
  BackendRun b;
  b.label = text;
  const auto colon = text.find(':');
  b.name = text.substr(0, colon);
  if (const auto at = b.name.find('@'); at != std::string::npos) {
    try {
      b.time_limit_s = std::stod(b.name.substr(at + 1));
    } catch (const std::exception&) {
      throw InputError("--backend " + text + ": expected a number of seconds after '@'");
    }
    b.name = b.name.substr(0, at);
  }
  if (colon != std::string::npos) {
    std::string rest = text.substr(colon + 1);
    std::size_t at = 0;
    while (at <= rest.size()) {
      const std::size_t comma = std::min(rest.find(',', at), rest.size());
      const std::string kv = rest.substr(at, comma - at);
      const auto eq = kv.find('=');
      if (eq == std::string::npos) throw InputError("--backend " + text + ": expected key=value, got '" + kv + "'");
      b.params[kv.substr(0, eq)] = kv.substr(eq + 1);
      at = comma + 1;
    }
  }
  validate_params(b.name, make_gap_solver(b.name)->options(), b.params);
  return b;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace exsched::bench

int main(int argc, char** argv) {
  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
  CLI::App app{"orienteering_bench: OPTW files vs known values, and office gaps"};
  app.require_subcommand(1, 1);

  exsched::bench::OptwSuite optw;
  optw.command = command;
  std::vector<std::string> optw_params;
  auto* o = app.add_subcommand("optw", "every OPTW file of --dir against its known.csv value");
  o->add_option("--dir", optw.dir, "folder with known.csv, solomon/ and cordeau/")->required();
  o->add_option("--backend", optw.backends, "gap backend, name[:key=value,...] (repeatable)")->required();
  o->add_option("--seeds", optw.seeds, "seeds 1..N per file")->check(CLI::PositiveNumber);
  o->add_option("--time-limit", optw.time_limit_s, "seconds per run")->check(CLI::PositiveNumber);
  o->add_option("--param", optw_params, "key=value for the backends (repeatable)");
  o->add_option("--only", optw.only, "instance names to run (repeatable)");
  o->add_option("--csv", optw.csv, "per-run CSV output")->required();
  o->add_option("--summary", optw.summary, "Markdown summary output")->required();

  exsched::bench::OfficeSuite office;
  office.command = command;
  auto* f = app.add_subcommand("office", "gaps of generated office intervals (Section 6 scale)");
  f->add_option("--instances", office.instances, "office intervals")->check(CLI::PositiveNumber);
  f->add_option("--first-seed", office.first_seed, "seed of the first interval");
  f->add_option("--backend", office.backends, "gap backend, name[:key=value,...] (repeatable)")->required();
  f->add_option("--time-limit", office.time_limit_s, "seconds per gap and backend")->check(CLI::PositiveNumber);
  f->add_option("--repeats", office.repeats, "latency: fastest of N solves")->check(CLI::PositiveNumber);
  f->add_option("--reference", office.reference, "backend for the best-found reference value");
  f->add_option("--reference-time-limit", office.reference_time_limit_s, "seconds per gap for it");
  f->add_option("--reference-csv", office.reference_csv,
                "take the reference of every gap from this earlier --csv output instead of running --reference");
  f->add_option("--csv", office.csv, "per-gap CSV output")->required();
  f->add_option("--summary", office.summary, "Markdown summary output")->required();

  try {
    app.parse(argc, argv);
    if (o->parsed()) {
      for (const std::string& kv : optw_params) {
        const auto eq = kv.find('=');
        if (eq == std::string::npos) throw exsched::InputError("--param: expected key=value, got '" + kv + "'");
        optw.params[kv.substr(0, eq)] = kv.substr(eq + 1);
      }
      return exsched::bench::run_optw(optw);
    }
    return exsched::bench::run_office(office);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const exsched::InputError& e) {
    std::cerr << "orienteering_bench: " << e.what() << '\n';
    return 2;
  }
}
