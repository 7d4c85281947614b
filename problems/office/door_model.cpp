// The truths (Eq. 3, two bumps, piecewise linear) and the model error of Figure 6.
#include "exsched/problem/office/door_model.hpp"

#include <algorithm>
#include <cmath>

#include "exsched/problem/office/seeded_random.hpp"

namespace exsched::office {

Truth Truth::draw(std::size_t doors, std::mt19937_64& rng, const TruthRanges& r) {
  std::vector<DoorTruth> out(doors);
  for (DoorTruth& d : out) {
    d.a = uniform_real(rng, r.a_min, r.a_max);
    d.mu = uniform_real(rng, r.mu_min, r.mu_max);
    d.sigma = uniform_real(rng, r.sigma_min, r.sigma_max);
  }
  return Truth(std::move(out));
}

Truth Truth::draw(std::size_t doors, std::uint64_t seed, const TruthRanges& ranges) {
  std::mt19937_64 rng(seed);
  return draw(doors, rng, ranges);
}

std::string to_string(TruthFamily f) { return f == TruthFamily::eq3 ? "eq3" : "two-bump"; }

TruthFamily parse_truth_family(const std::string& name, const std::string& option) {
  if (name == "eq3") return TruthFamily::eq3;
  if (name == "two-bump") return TruthFamily::two_bump;
  throw InputError(option + ": unknown truth '" + name + "' (known: eq3, two-bump)");
}

Truth Truth::two_bump(const std::vector<TwoBumpDoor>& doors) {
  Truth t;
  t.form_ = Form::two_bump;
  for (const TwoBumpDoor& d : doors) {
    t.doors_.push_back(d.first);
    t.doors_.push_back(d.second);
  }
  return t;
}

Truth Truth::piecewise(std::vector<std::vector<CurvePoint>> doors) {
  for (std::size_t d = 0; d < doors.size(); ++d) {
    const auto& c = doors[d];
    const std::string where = "door model: door " + std::to_string(d) + ": ";
    if (c.empty()) throw InputError(where + "no points");
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (!std::isfinite(c[i].t) || !(c[i].p >= 0.0 && c[i].p <= 1.0))
        throw InputError(where + "point " + std::to_string(i) + ": t must be finite and p in [0, 1]");
      if (i > 0 && !(c[i].t > c[i - 1].t)) throw InputError(where + "times must increase");
    }
  }
  Truth t;
  t.form_ = Form::piecewise;
  t.curves_ = std::move(doors);
  return t;
}

Truth Truth::draw_two_bump(std::size_t doors, std::mt19937_64& rng, const TwoBumpRanges& r) {
  std::vector<TwoBumpDoor> out(doors);
  for (TwoBumpDoor& d : out) {
    d.first.a = uniform_real(rng, r.a_min, r.a_max);
    d.first.mu = uniform_real(rng, r.mu1_min, r.mu1_max);
    d.first.sigma = uniform_real(rng, r.sigma_min, r.sigma_max);
    d.second.a = uniform_real(rng, r.a_min, r.a_max);
    d.second.mu = uniform_real(rng, r.mu2_min, r.mu2_max);
    d.second.sigma = uniform_real(rng, r.sigma_min, r.sigma_max);
  }
  return two_bump(out);
}

Truth Truth::draw(TruthFamily family, std::size_t doors, std::mt19937_64& rng) {
  return family == TruthFamily::eq3 ? draw(doors, rng) : draw_two_bump(doors, rng);
}

std::size_t Truth::door_count() const {
  switch (form_) {
    case Form::eq3: return doors_.size();
    case Form::two_bump: return doors_.size() / 2;
    case Form::piecewise: return curves_.size();
  }
  return 0;
}

const DoorTruth& Truth::params(DoorId door) const {
  if (form_ != Form::eq3) throw InputError("truth: not an Eq. 3 truth");
  return doors_[idx(door)];
}

namespace {
double eq3(const DoorTruth& d, Time t) {
  const double z = t - d.mu;
  return d.a * std::exp(-(z * z) / (2.0 * d.sigma * d.sigma));  // Eq. 3
}
}  // namespace

double Truth::p_open(DoorId door, Time t) const {
  switch (form_) {
    case Form::eq3: return eq3(doors_[idx(door)], t);
    case Form::two_bump: {
      const std::size_t i = 2 * idx(door);
      return 1.0 - (1.0 - eq3(doors_[i], t)) * (1.0 - eq3(doors_[i + 1], t));
    }
    case Form::piecewise: {
      const std::vector<CurvePoint>& c = curves_[idx(door)];
      if (t <= c.front().t) return c.front().p;
      if (t >= c.back().t) return c.back().p;
      const auto hi = std::upper_bound(c.begin(), c.end(), t, [](Time x, const CurvePoint& q) { return x < q.t; });
      const CurvePoint& b = *hi;
      const CurvePoint& a = *(hi - 1);
      return a.p + (b.p - a.p) * (t - a.t) / (b.t - a.t);
    }
  }
  return 0.0;
}

bool Truth::observe(DoorId door, Time t, std::mt19937_64& rng) const {
  return uniform01(rng) < p_open(door, t);
}

double mean_abs_error(const DoorOpenModel& model, const Truth& truth, int minutes) {
  const std::size_t n = truth.door_count();
  if (n == 0 || minutes < 0) return 0.0;
  double sum = 0.0;
  for (std::size_t d = 0; d < n; ++d)
    for (int m = 0; m <= minutes; ++m)
      sum += std::abs(model.p_open(door_id(d), m) - truth.p_open(door_id(d), m));
  return sum / (static_cast<double>(n) * (minutes + 1));
}

}  // namespace exsched::office
