// The backend contract, for every registered backend (backends(): a new
// backend is tested here without editing any list). On each instance of a
// mixed set -- an OPTW file, an office interval with requests, time-dependent
// rewards, mutex groups with (shortcut) traversals, an OPTW-like problem --
// the backend, run as the CLI runs it (make_solver: gap backends inside the
// pipeline), returns a checker-valid schedule whose reported objective is the
// checker's, the same schedule for the same seed under a node limit, a bound
// on the right side of its objective, `unsupported` with a reason exactly
// when supports() says so, `error` with a one-line message for a bad option,
// and (CLI) exit code 2 for a bad option. The time limit is checked with a
// generous bound here; the measured overrun is recorded by the benchmarks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include "../mip/random_gap.hpp"
#include "exsched/problem/check.hpp"
#include "exsched/problem/formats.hpp"
#include "exsched/problem/generators.hpp"
#include "exsched/solvers/registry.hpp"
#include "test_support.hpp"

namespace exsched {
namespace {

struct ContractInstance {
  std::string name;
  Problem problem;
};

std::vector<ContractInstance> contract_instances() {
  std::vector<ContractInstance> out;
  out.push_back({"optw-file", read_problem(exsched::testing::source_path("tests/data/good/tiny-solomon.txt").string())});
  OfficeParams op;
  op.seed = 3;
  out.push_back({"office-interval", generate_office(op)});
  mip::testing::GapShape g;
  g.visits = 9;
  Problem td = mip::testing::random_gap(11, g);
  for (std::size_t i = 0; i < td.visits.size(); ++i)
    td.visits[i].reward = Reward::piecewise({{0.0, 1.0 + static_cast<double>(i % 3)}, {60.0, 8.0}, {150.0, 2.0}});
  out.push_back({"time-dependent", td});
  // Mutex pairs, traversals and (with these seeds) shortcut traversals: a
  // traversal shorter than the travel between its ends.
  for (std::uint64_t seed : {21u, 22u}) {
    Problem m = mip::testing::random_gap(seed, g);
    out.push_back({"mutex-traversals-" + std::to_string(seed), m});
  }
  OptwRandomParams orp;
  orp.visits = 25;
  orp.seed = 5;
  out.push_back({"optw-random", generate_optw_random(orp)});
  return out;
}

bool has_shortcut(const Problem& p) {
  for (const Visit& v : p.visits)
    if (v.duration < p.t(v.from, v.to) - 1e-9) return true;
  return false;
}

std::vector<std::string> registered() {
  std::vector<std::string> names;
  for (const BackendInfo& b : backends()) names.push_back(b.name);
  return names;
}

class Contract : public ::testing::TestWithParam<std::string> {};

TEST(ContractInstances, CoverWhatTheContractPromises) {
  const auto set = contract_instances();
  bool mutex = false, traversal = false, shortcut = false, time_dependent = false, requests = false;
  for (const ContractInstance& in : set) {
    for (const Visit& v : in.problem.visits) {
      mutex = mutex || v.mutex >= 0;
      traversal = traversal || v.from != v.to;
      time_dependent = time_dependent || !v.reward.is_constant();
      requests = requests || v.required;
    }
    shortcut = shortcut || has_shortcut(in.problem);
  }
  EXPECT_TRUE(mutex && traversal && shortcut && time_dependent && requests);
}

TEST_P(Contract, ValidCheckedDeterministicAndBounded) {
  const std::string name = GetParam();
  auto solver = make_solver(name);
  int solved = 0;
  for (const ContractInstance& in : contract_instances()) {
    SCOPED_TRACE(name + " on " + in.name);
    SolveOptions o;
    o.seed = 7;
    o.node_limit = 40;  // determinism under a node/iteration limit, not a time limit
    // A safety net only, and large: the pipeline gives each gap a share of
    // what is left, and cbc stops early when its first LP solve shows the
    // rest cannot fit, so a tight net made the status depend on the load
    // (time_limit in one run, node_limit in the other, under the sanitizers).
    o.time_limit_s = 600.0;
    const Result a = solver->solve(in.problem, o);
    EXPECT_EQ(a.backend, name);
    EXPECT_GE(a.wall_time_s, 0.0);
    const Support s = solver->supports(in.problem);
    if (!s.ok) {
      EXPECT_EQ(a.status, Status::unsupported) << a.message;
      EXPECT_FALSE(a.message.empty());
      continue;
    }
    ASSERT_TRUE(has_schedule(a)) << to_string(a.status) << ": " << a.message;
    ++solved;
    const CheckReport rep = check(in.problem, a.schedule);
    ASSERT_TRUE(rep.valid()) << rep.violations.front().message;
    ASSERT_EQ(a.objective.size(), in.problem.objectives.size());
    for (std::size_t i = 0; i < a.objective.size(); ++i) EXPECT_NEAR(a.objective[i], rep.objective[i], 1e-6) << i;
    if (a.bound) {
      ASSERT_GE(a.bound_objective, 0);
      const auto k = static_cast<std::size_t>(a.bound_objective);
      if (sense_of(in.problem.objectives[k].kind) == Sense::maximize) EXPECT_GE(*a.bound, a.objective[k] - 1e-6);
      else EXPECT_LE(*a.bound, a.objective[k] + 1e-6);
    }
    const Result b = solver->solve(in.problem, o);
    EXPECT_EQ(b.status, a.status) << to_string(a.status) << ": " << a.message << " / " << to_string(b.status) << ": "
                                  << b.message;
    EXPECT_EQ(b.schedule, a.schedule) << "same seed, same node limit: the same schedule";
  }
  EXPECT_GE(solved, 4) << name << " must solve most of the contract's instances";
}

// Teams (the Team OPTW: m copies of the file's robot): a backend either
// says `unsupported` with a one-line reason, exactly when supports() does, or
// returns m routes the checker accepts (no visit or mutex group on two
// robots), its objective the checker's, the same schedule for the same seed.
TEST_P(Contract, TeamsAreValidOrUnsupported) {
  const std::string name = GetParam();
  auto solver = make_solver(name);
  OptwRandomParams orp;
  orp.visits = 25;
  orp.seed = 5;
  const std::vector<ContractInstance> files = {
      {"optw-file", read_problem(exsched::testing::source_path("tests/data/good/tiny-solomon.txt").string())},
      {"optw-random", generate_optw_random(orp)}};
  for (const ContractInstance& in : files)
    for (std::size_t m = 2; m <= 4; ++m) {
      SCOPED_TRACE(name + " on " + in.name + " with " + std::to_string(m) + " robots");
      const Problem p = with_robots(in.problem, m, in.name);
      SolveOptions o;
      o.seed = 7;
      o.node_limit = 40;
      o.time_limit_s = 60.0;
      const Result a = solver->solve(p, o);
      const Support s = solver->supports(p);
      if (!s.ok) {
        EXPECT_EQ(a.status, Status::unsupported) << a.message;
        EXPECT_FALSE(a.message.empty());
        EXPECT_EQ(a.message.find('\n'), std::string::npos);
        continue;
      }
      ASSERT_TRUE(has_schedule(a)) << to_string(a.status) << ": " << a.message;
      ASSERT_EQ(a.schedule.routes.size(), m);
      const CheckReport rep = check(p, a.schedule);
      ASSERT_TRUE(rep.valid()) << rep.violations.front().message;
      ASSERT_EQ(a.objective.size(), p.objectives.size());
      for (std::size_t i = 0; i < a.objective.size(); ++i) EXPECT_NEAR(a.objective[i], rep.objective[i], 1e-6) << i;
      const Result b = solver->solve(p, o);
      EXPECT_EQ(b.schedule, a.schedule) << "same seed, same node limit: the same schedule";
    }
}

TEST_P(Contract, UnsupportedProblemsSayWhy) {
  // A gap backend cannot minimise travel; whole backends say what they can.
  Problem p = read_problem(exsched::testing::source_path("tests/data/good/tiny-solomon.txt").string());
  p.objectives = {{ObjectiveKind::travel_time, "travel"}};
  auto solver = make_solver(GetParam());
  const Support s = solver->supports(p);
  const Result r = solver->solve(p, {});
  if (find_backend(GetParam())->kind == BackendKind::gap) {
    EXPECT_FALSE(s.ok) << GetParam();
  }
  if (!s.ok) {
    EXPECT_EQ(r.status, Status::unsupported);
    EXPECT_FALSE(r.message.empty());
    EXPECT_EQ(r.message.find('\n'), std::string::npos);
    EXPECT_FALSE(has_schedule(r));
  }
}

TEST_P(Contract, BadOptionIsAOneLineError) {
  auto solver = make_solver(GetParam());
  SolveOptions o;
  o.params = {{"no-such-option", "1"}};
  const Result r = solver->solve(contract_instances().front().problem, o);
  EXPECT_EQ(r.status, Status::error);
  EXPECT_NE(r.message.find("unknown option 'no-such-option'"), std::string::npos) << r.message;
  EXPECT_EQ(r.message.find('\n'), std::string::npos);
  EXPECT_FALSE(has_schedule(r));
  // Every key is kebab-case (one style everywhere), every default validates.
  Params defaults;
  for (const OptionSpec& spec : solver->options()) {
    EXPECT_EQ(spec.name.find('_'), std::string::npos) << GetParam() << ": " << spec.name;
    defaults[spec.name] = spec.default_value;
  }
  EXPECT_NO_THROW(validate_params(GetParam(), solver->options(), defaults));
}

TEST_P(Contract, CliRejectsABadOptionWithExitCode2) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("exsched_contract_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string err = (dir / (GetParam() + ".err")).string();
  const std::string cmd = "'" + exsched::testing::cli_path() + "' solve '" +
                          exsched::testing::source_path("tests/data/good/tiny-solomon.txt").string() + "' --backend " +
                          GetParam() + " --opt no-such-option=1 >/dev/null 2>'" + err + "'";
  const int st = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 2);
  std::ifstream in(err);
  std::string first, second;
  std::getline(in, first);
  EXPECT_NE(first.find("no-such-option"), std::string::npos) << first;
  EXPECT_FALSE(std::getline(in, second)) << "one line only; then: " << second;
  fs::remove_all(dir);
}

TEST_P(Contract, TimeLimitIsHonouredOnALargeInstance) {
  // 150 visits with wide windows: the exact backends do not finish by
  // themselves in 0.5 s (the heuristics may, which is as good). The bound
  // asserted is generous (the machine may be loaded, and the exact backends
  // build their model before they can stop); the benchmarks record the overrun.
  OptwRandomParams big;
  big.visits = 150;
  big.window_width = 400.0;
  big.budget = 600.0;
  big.service = 2.0;
  const Problem p = generate_optw_random(big);
  SolveOptions o;
  o.time_limit_s = 0.5;
  const Result r = make_solver(GetParam())->solve(p, o);
  // (CBC needs its deadline handlers here: on its own it took 15.6 to 20.5 s
  // in its root LP on this instance.)
  EXPECT_LE(r.wall_time_s, 2.0 * o.time_limit_s + 1.0) << GetParam();
  if (has_schedule(r)) {
    EXPECT_TRUE(check(p, r.schedule).valid());
  }
}

INSTANTIATE_TEST_SUITE_P(EveryBackend, Contract, ::testing::ValuesIn(registered()), [](const auto& param_info) {
  std::string n = param_info.param;
  for (char& c : n)
    if (c == '-') c = '_';
  return n;
});

}  // namespace
}  // namespace exsched
