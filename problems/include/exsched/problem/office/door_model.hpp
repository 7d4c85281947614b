#pragma once
// Door-open models: the truths (Eq. 3, and beyond the paper two bumps or a
// piecewise-linear curve per door read from a file), the "no learning"
// constant 0.5, and the interface the learners (door_learner.hpp) also
// implement. Times are minutes of the 30-minute interval (the paper's truth
// lives on t in [0, 30]).
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "exsched/problem/office/building.hpp"

namespace exsched::office {

/// What a model believes: the probability that a door is open at minute t.
class DoorOpenModel {
 public:
  virtual ~DoorOpenModel() = default;
  virtual double p_open(DoorId door, Time t) const = 0;
  virtual std::size_t door_count() const = 0;
};

/// Eq. 3's parameters of one door.
struct DoorTruth {
  double a = 1.0;      // peak probability, in [0.75, 1]
  double mu = 15.0;    // minute of the peak, in [0, 30]
  double sigma = 5.0;  // spread in minutes, in [2, 17]
  friend bool operator==(const DoorTruth&, const DoorTruth&) = default;
};

/// The ranges Eq. 3's parameters are drawn from (Section 6.1).
struct TruthRanges {
  double a_min = 0.75, a_max = 1.0;
  double mu_min = 0.0, mu_max = 30.0;
  double sigma_min = 2.0, sigma_max = 17.0;
};

/// Beyond the paper: a door open for either of two independent reasons, each
/// an Eq. 3 bump: p = 1 - (1 - p1)(1 - p2). Drawn per door: a1, mu1, sigma1,
/// a2, mu2, sigma2 uniform in the ranges of TwoBumpRanges (an early and a late bump).
struct TwoBumpDoor {
  DoorTruth first, second;
  friend bool operator==(const TwoBumpDoor&, const TwoBumpDoor&) = default;
};
struct TwoBumpRanges {
  double a_min = 0.75, a_max = 1.0;
  double mu1_min = 0.0, mu1_max = 12.0;
  double mu2_min = 18.0, mu2_max = 30.0;
  double sigma_min = 2.0, sigma_max = 5.0;
};

/// One point of a piecewise-linear open probability (a --door-model file).
struct CurvePoint {
  Time t = 0.0;
  double p = 0.0;
  friend bool operator==(const CurvePoint&, const CurvePoint&) = default;
};

/// The families of truths a trial can draw (`--truth`).
enum class TruthFamily { eq3, two_bump };
std::string to_string(TruthFamily f);  // "eq3", "two-bump"
/// InputError "<option>: unknown truth 'x' (known: eq3, two-bump)".
TruthFamily parse_truth_family(const std::string& name, const std::string& option = "--truth");

/// The true door-open probabilities: Eq. 3 per door (the paper's), two bumps
/// per door, or a piecewise-linear curve per door.
class Truth final : public DoorOpenModel {
 public:
  enum class Form { eq3, two_bump, piecewise };
  /// Eq. 3: p(open | t) = a exp(-(t - mu)^2 / (2 sigma^2)).
  explicit Truth(std::vector<DoorTruth> doors) : doors_(std::move(doors)) {}
  static Truth two_bump(const std::vector<TwoBumpDoor>& doors);
  /// Linear between the points (increasing t, p in [0, 1]; at least one per
  /// door), constant before the first and after the last. InputError otherwise.
  static Truth piecewise(std::vector<std::vector<CurvePoint>> doors);
  /// Draws a, mu, sigma uniformly for each door, in that order, door after
  /// door, from `rng` (one trial's world).
  static Truth draw(std::size_t doors, std::mt19937_64& rng, const TruthRanges& ranges = {});
  static Truth draw(std::size_t doors, std::uint64_t seed, const TruthRanges& ranges = {});
  static Truth draw_two_bump(std::size_t doors, std::mt19937_64& rng, const TwoBumpRanges& ranges = {});
  /// draw() or draw_two_bump().
  static Truth draw(TruthFamily family, std::size_t doors, std::mt19937_64& rng);

  double p_open(DoorId door, Time t) const override;
  std::size_t door_count() const override;
  Form form() const { return form_; }
  /// Eq. 3's parameters of a door (form() == eq3 only; InputError otherwise).
  const DoorTruth& params(DoorId door) const;
  /// One observation of the door at minute t: open with probability p_open.
  bool observe(DoorId door, Time t, std::mt19937_64& rng) const;

 private:
  Truth() = default;
  Form form_ = Form::eq3;
  std::vector<DoorTruth> doors_;              // eq3: one per door; two_bump: two per door
  std::vector<std::vector<CurvePoint>> curves_;  // piecewise
};

/// The "no learning" model of Section 6.2: every door open with probability 0.5.
class ConstantModel final : public DoorOpenModel {
 public:
  explicit ConstantModel(std::size_t doors, double p = 0.5) : doors_(doors), p_(p) {}
  double p_open(DoorId, Time) const override { return p_; }
  std::size_t door_count() const override { return doors_; }

 private:
  std::size_t doors_;
  double p_;
};

/// Figure 6's model error: the mean of |model - truth| over every door and
/// every whole minute 0, 1, ..., `minutes` (31 points for the paper's interval).
double mean_abs_error(const DoorOpenModel& model, const Truth& truth, int minutes = 30);

}  // namespace exsched::office
