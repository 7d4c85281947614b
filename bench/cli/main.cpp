// exsched — the command line. Errors are one line on stderr with exit code 2.
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"
#include "exsched/commit.hpp"  // generated: EXSCHED_GIT_COMMIT
#include "exsched/harness/solution.hpp"
#include "exsched/problem/types.hpp"
#include "exsched/runner/cli.hpp"
#include "exsched/sim/cli.hpp"

int main(int argc, char** argv) {
  CLI::App app{"exsched: constrained exploration scheduling benchmark harness"};
  app.set_version_flag("--version", std::string(EXSCHED_VERSION) + " (" + EXSCHED_GIT_COMMIT + ")");
  app.require_subcommand(1, 1);
  exsched::cli::add_backends(app);
  exsched::cli::add_info(app);
  exsched::cli::add_solve(app);
  exsched::cli::add_check(app);
  exsched::cli::add_generate(app);
  exsched::runner::add_bench(app, exsched::cli::exit_code());
  exsched::sim::add_simulate(app, exsched::cli::exit_code());
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "exsched: " << e.what() << " (see --help)\n";
    return exsched::kExitBadInput;
  } catch (const exsched::InputError& e) {
    std::cerr << "exsched: " << e.what() << '\n';
    return exsched::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "exsched: internal error: " << e.what() << '\n';
    return exsched::kExitFailure;
  }
  return exsched::cli::exit_code();
}
