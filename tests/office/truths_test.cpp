// Truths the learners do not assume: two bumps per door, and the
// piecewise-linear curves of a door-model file (docs/formats.md), with every
// malformed file rejected by one line naming the file and the line.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "exsched/problem/formats.hpp"
#include "exsched/problem/generators.hpp"
#include "exsched/problem/office/door_model_file.hpp"
#include "test_support.hpp"

namespace exsched::office {
namespace {

TEST(TwoBumpTruth, EitherBumpOpensTheDoor) {
  const Truth t = Truth::two_bump({{{0.9, 5.0, 3.0}, {0.8, 25.0, 2.0}}});
  EXPECT_EQ(t.form(), Truth::Form::two_bump);
  EXPECT_EQ(t.door_count(), 1U);
  const auto g = [](double a, double mu, double s, double x) { return a * std::exp(-(x - mu) * (x - mu) / (2 * s * s)); };
  for (double x : {0.0, 5.0, 12.3, 25.0, 30.0})
    EXPECT_NEAR(t.p_open(door_id(0), x), 1 - (1 - g(0.9, 5, 3, x)) * (1 - g(0.8, 25, 2, x)), 1e-15) << x;
  EXPECT_THROW(t.params(door_id(0)), InputError);
}

TEST(TwoBumpTruth, DrawsInTheirRangesAndSeeded) {
  std::mt19937_64 a(5), b(5);
  const Truth x = Truth::draw(TruthFamily::two_bump, 203, a);
  const Truth y = Truth::draw(TruthFamily::two_bump, 203, b);
  for (std::size_t d = 0; d < 203; ++d)
    for (int m = 0; m <= 30; ++m) {
      const double p = x.p_open(door_id(d), m);
      EXPECT_EQ(p, y.p_open(door_id(d), m));
      EXPECT_TRUE(p >= 0.0 && p <= 1.0);
    }
  // Every door has a late bump and an early one: high near one of each end.
  double early = 0, late = 0, middle = 0;
  for (std::size_t d = 0; d < 203; ++d) {
    early += x.p_open(door_id(d), 6) / 203;
    middle += x.p_open(door_id(d), 15) / 203;
    late += x.p_open(door_id(d), 24) / 203;
  }
  EXPECT_GT(early, middle);
  EXPECT_GT(late, middle);
  EXPECT_EQ(parse_truth_family("two-bump"), TruthFamily::two_bump);
  EXPECT_EQ(to_string(TruthFamily::eq3), "eq3");
  EXPECT_THROW(parse_truth_family("gauss"), InputError);
}

TEST(DoorModelFile, PiecewiseLinearWithDefault) {
  const std::string path = testing::source_path("tests/data/good/door_model.txt").string();
  const Truth t = read_door_model(path, default_building(), 30.0);
  ASSERT_EQ(t.door_count(), default_building().doors().size());
  EXPECT_EQ(t.form(), Truth::Form::piecewise);
  // D7-01: 0 0.1, 10 0.9, 30 0.2; D7-02: 5 1, 6 0 (constant outside); the others 0.5.
  const DoorId d1 = door_id(0), d2 = door_id(1);
  ASSERT_EQ(default_building().door(d1).name, "D7-01");
  EXPECT_DOUBLE_EQ(t.p_open(d1, 0.0), 0.1);
  EXPECT_DOUBLE_EQ(t.p_open(d1, 5.0), 0.5);
  EXPECT_DOUBLE_EQ(t.p_open(d1, 20.0), 0.55);
  EXPECT_DOUBLE_EQ(t.p_open(d2, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(t.p_open(d2, 5.25), 0.75);
  EXPECT_DOUBLE_EQ(t.p_open(d2, 29.0), 0.0);
  EXPECT_DOUBLE_EQ(t.p_open(door_id(100), 17.0), 0.5);
}

TEST(DoorModelFile, TheGeneratorTakesItAsTheTruth) {
  OfficeParams op;
  op.door_model = testing::source_path("tests/data/good/door_model.txt").string();
  const Problem p = generate_office(op);
  // Request rewards are the file's probabilities: 0.5 except at D7-01 and D7-02.
  for (const Visit& v : p.visits) {
    if (v.required && v.name.find("D7-01") == std::string::npos && v.name.find("D7-02") == std::string::npos) {
      EXPECT_EQ(v.reward.at(v.window_open), 0.5) << v.name;
    }
  }
  OfficeParams two;
  two.truth = "two-bump";
  EXPECT_NE(problem_to_json(generate_office(two)), problem_to_json(generate_office(OfficeParams{})));
  two.truth = "bogus";
  EXPECT_THROW(generate_office(two), InputError);
}

struct BadFile {
  const char* file;
  const char* message;  // after "<path>: "
};
// clang-format off
const BadFile kBad[] = {
  {"door_model_no_header.txt", "line 1: expected the header 'exsched-door-model 1'"},
  {"door_model_wrong_version.txt", "line 1: expected the header 'exsched-door-model 1'"},
  {"door_model_bad_probability.txt", "line 2: probability (token 5): 1.5 outside [0, 1]"},
  {"door_model_unknown_door.txt", "line 3: unknown door \"D7-99\""},
  {"door_model_odd_numbers.txt", "line 2: expected pairs 'minute probability' (got 3 numbers)"},
  {"door_model_not_increasing.txt", "line 3: minute (token 5): 10 does not increase"},
  {"door_model_missing_door.txt", "line 3: door D7-02 has no curve and there is no 'default' line"},
  {"door_model_duplicate_door.txt", "line 4: door D7-01 given twice (first on line 3)"},
  {"door_model_minute_outside.txt", "line 2: minute (token 4): 31 outside the interval [0, 30]"},
  {"door_model_non_numeric.txt", "line 2: probability (token 3): not a number: \"O.5\""},
};
// clang-format on

TEST(DoorModelFile, MalformedFilesAreOneLineNamingFileAndLine) {
  for (const BadFile& b : kBad) {
    const std::string path = testing::source_path(std::string("tests/data/bad/") + b.file).string();
    std::string msg = "(no error)";
    try {
      read_door_model(path, default_building(), 30.0);
    } catch (const InputError& e) {
      msg = e.what();
    }
    EXPECT_EQ(msg, path + ": " + b.message);
    EXPECT_EQ(msg.find('\n'), std::string::npos);
  }
  EXPECT_THROW(read_door_model("/no/such/door-model.txt", default_building(), 30.0), InputError);
}

}  // namespace
}  // namespace exsched::office
