// The learner names and the factory of door_learner.hpp.
#include "exsched/problem/office/door_learner.hpp"

#include "exsched/problem/office/gaussian_learner.hpp"
#include "exsched/problem/office/learner.hpp"
#include "exsched/problem/office/spline_learner.hpp"

namespace exsched::office {

std::string to_string(LearnerKind k) {
  switch (k) {
    case LearnerKind::kernel: return "kernel";
    case LearnerKind::gaussian: return "gaussian";
    case LearnerKind::spline: return "spline";
  }
  return "?";
}

LearnerKind parse_learner_kind(const std::string& name, const std::string& option) {
  for (LearnerKind k : {LearnerKind::kernel, LearnerKind::gaussian, LearnerKind::spline})
    if (name == to_string(k)) return k;
  throw InputError(option + ": unknown learner '" + name + "' (known: kernel, gaussian, spline)");
}

std::unique_ptr<DoorLearner> make_learner(LearnerKind k, std::size_t doors, int minutes) {
  switch (k) {
    case LearnerKind::kernel: return std::make_unique<Learner>(doors, minutes);
    case LearnerKind::gaussian: return std::make_unique<GaussianLearner>(doors, minutes);
    case LearnerKind::spline: return std::make_unique<SplineLearner>(doors, minutes);
  }
  throw InputError("learner: unknown kind");
}

}  // namespace exsched::office
