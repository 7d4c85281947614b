// Backend option tables: validate_params on every type, and the choices of
// text options (one table validates for the pipeline, mip, cbc, glpk, random).
#include <gtest/gtest.h>

#include <algorithm>

#include "exsched/problem/types.hpp"
#include "exsched/solvers/options.hpp"
#include "exsched/solvers/registry.hpp"
#include "exsched/solvers/solver.hpp"

namespace exsched {
namespace {

std::string error_of(const std::vector<OptionSpec>& specs, const Params& p) {
  try {
    validate_params("b", specs, p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Options, TextChoicesAreChecked) {
  OptionSpec mode{"mode", OptionSpec::Type::text, "fast", "how"};
  mode.choices = {"fast", "exact"};
  const std::vector<OptionSpec> specs = {mode, {"note", OptionSpec::Type::text, "", "any text"}};
  EXPECT_EQ(error_of(specs, {{"mode", "exact"}, {"note", "whatever"}}), "");
  EXPECT_EQ(error_of(specs, {{"mode", "slow"}}), "backend 'b': option 'mode': unknown value 'slow' (known: fast, exact)");
  EXPECT_EQ(error_of(specs, {{"mode", ""}}), "backend 'b': option 'mode': unknown value '' (known: fast, exact)");
  EXPECT_EQ(error_of(specs, {{"speed", "1"}}), "backend 'b': unknown option 'speed' (known: mode, note)");
}

TEST(Options, NumericAndBooleanValuesAreChecked) {
  const std::vector<OptionSpec> specs = {{"n", OptionSpec::Type::integer, "3", "count", 1, 10},
                                         {"x", OptionSpec::Type::real, "0.5", "share", 0, 1},
                                         {"on", OptionSpec::Type::boolean, "true", "switch"}};
  EXPECT_EQ(error_of(specs, {{"n", "10"}, {"x", "0"}, {"on", "false"}}), "");
  EXPECT_NE(error_of(specs, {{"n", "11"}}).find("option 'n': 11 is out of range"), std::string::npos);
  EXPECT_NE(error_of(specs, {{"n", "2.5"}}).find("option 'n': expected an integer, got '2.5'"), std::string::npos);
  EXPECT_NE(error_of(specs, {{"x", "half"}}).find("option 'x': expected a number, got 'half'"), std::string::npos);
  EXPECT_NE(error_of(specs, {{"on", "yes please"}}).find("option 'on': expected true or false"), std::string::npos);
}

// Every registered backend: defaults validate, a text option's default is one
// of its choices, and a value outside the choices is refused by solve() with
// a one-line error naming the option (no schedule).
TEST(Options, EveryBackendsChoicesIncludeTheDefaultAndRejectOthers) {
  int with_choices = 0;
  for (const auto& b : backends()) {
    auto solver = make_solver(b.name);
    const auto specs = solver->options();
    Params defaults;
    for (const OptionSpec& s : specs) defaults[s.name] = s.default_value;
    EXPECT_EQ(error_of(specs, defaults), "") << b.name;
    for (const OptionSpec& s : specs) {
      if (s.choices.empty()) continue;
      ++with_choices;
      EXPECT_EQ(s.type, OptionSpec::Type::text) << b.name << " " << s.name;
      EXPECT_NE(std::find(s.choices.begin(), s.choices.end(), s.default_value), s.choices.end())
          << b.name << " " << s.name;
      SolveOptions o;
      o.params = {{s.name, "no-such-value"}};
      Problem p;
      const Result r = solver->solve(p, o);
      EXPECT_EQ(r.status, Status::error) << b.name << " " << s.name;
      EXPECT_NE(r.message.find("option '" + s.name + "': unknown value 'no-such-value'"), std::string::npos)
          << b.name << ": " << r.message;
      EXPECT_EQ(r.message.find('\n'), std::string::npos) << r.message;
    }
  }
  // pipelines and random (request-solver), mip/cbc/glpk (formulation, primal-start), mip (factor)
  EXPECT_GE(with_choices, 8);
}

}  // namespace
}  // namespace exsched
