#pragma once
// The robot's door learners behind one interface (docs/learning.md):
// - `kernel`: Eq. 4 of the paper (learner.hpp), the default;
// - `gaussian`: per door, the maximum-likelihood Eq. 3 curve (gaussian_learner.hpp);
// - `spline`: per door, the logistic of a penalised cubic B-spline (spline_learner.hpp).
// Every learner keeps the same store of observations (the kernel learner's),
// and Eq. 5's informed exploration reward is always computed from that store:
// it depends on where the robot has looked, not on the fitted curve.
#include <memory>
#include <string>
#include <vector>

#include "exsched/problem/office/door_model.hpp"

namespace exsched::office {

class Learner;

enum class LearnerKind { kernel, gaussian, spline };

/// "kernel", "gaussian", "spline".
std::string to_string(LearnerKind k);
/// The names above; InputError "<option>: unknown learner 'x' (known: kernel, gaussian, spline)".
LearnerKind parse_learner_kind(const std::string& name, const std::string& option = "--learner");

class DoorLearner : public DoorOpenModel {
 public:
  /// Stores one observation of `door` at minute t (InputError for a door out
  /// of range or a time that is not finite).
  virtual void observe(DoorId door, Time t, bool open) = 0;
  /// Brings the model up to date with every observation so far, refitting only
  /// the doors that have new ones. The kernel learner is always up to date (a
  /// no-op); the fitted learners answer p_open() from their last refit().
  virtual void refit() = 0;
  /// p_open(door, m) at whole minute m in [0, samples().minutes()], from a cache.
  virtual double p_open_at_minute(DoorId door, int m) const = 0;
  /// The observations and the Eq. 4/5 kernel sums (for Eq. 5's informed reward).
  virtual const Learner& samples() const = 0;
  virtual LearnerKind kind() const = 0;
};

/// A learner of kind `k` for `doors` doors over minutes 0..`minutes`.
std::unique_ptr<DoorLearner> make_learner(LearnerKind k, std::size_t doors, int minutes = 30);

}  // namespace exsched::office
