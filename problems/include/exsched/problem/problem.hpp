#pragma once
// The one instance type. The paper's exploration-scheduling instance, one gap
// between two user requests, an OPTW benchmark file and a TSPTW file are all a
// Problem; they differ in which visits are required and which objectives apply.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "exsched/problem/reward.hpp"
#include "exsched/problem/types.hpp"

namespace exsched {

struct Site {
  std::string name;
  double x = 0.0;  // coordinates, used by euclidean travel and plots only
  double y = 0.0;
  friend bool operator==(const Site&, const Site&) = default;
};

/// How the travel matrix was obtained; kept so that writers reproduce the source.
struct TravelSpec {
  enum class Kind {
    matrix,     // given explicitly
    euclidean,  // from site coordinates, rounded down to `decimals` decimals
    graph,      // shortest paths over `edges` (undirected)
  };
  struct Edge {
    SiteId a{};
    SiteId b{};
    Time time = 0.0;
    friend bool operator==(const Edge&, const Edge&) = default;
  };
  Kind kind = Kind::matrix;
  int decimals = 0;         // euclidean only; -1 means no rounding
  std::vector<Edge> edges;  // graph only
  friend bool operator==(const TravelSpec&, const TravelSpec&) = default;
};

/// The travel-time oracle: a dense matrix, travel(a, b) in time units.
/// Shared (immutable) between a problem and its gap sub-problems.
class TravelMatrix {
 public:
  TravelMatrix() = default;
  explicit TravelMatrix(std::size_t n, Time fill = 0.0) : n_(n), d_(n * n, fill) {}
  std::size_t size() const { return n_; }
  Time operator()(SiteId a, SiteId b) const { return d_[idx(a) * n_ + idx(b)]; }
  Time& at(SiteId a, SiteId b) { return d_[idx(a) * n_ + idx(b)]; }
  const std::vector<Time>& data() const { return d_; }
  friend bool operator==(const TravelMatrix&, const TravelMatrix&) = default;

 private:
  std::size_t n_ = 0;
  std::vector<Time> d_;
};

struct Travel {
  TravelSpec spec;
  TravelMatrix matrix;
};

/// Builds the matrix for a spec over `sites`. Throws InputError naming the field.
Travel make_travel(const std::vector<Site>& sites, TravelSpec spec,
                   std::optional<TravelMatrix> explicit_matrix = std::nullopt);

struct Robot {
  std::string name = "robot";
  SiteId start{};
  SiteId end{};
  Time t_begin = 0.0;  // interval of operation
  Time t_end = 0.0;
  friend bool operator==(const Robot&, const Robot&) = default;
};

/// One thing a robot can do. It starts at `from` at a time in
/// [window_open, window_close], lasts `duration`, and ends at `to`.
struct Visit {
  std::string name;
  SiteId from{};
  SiteId to{};           // == from for a point visit; the far end of a traversal
  Time duration = 0.0;
  Time window_open = -kInfTime;  // earliest start
  Time window_close = kInfTime;  // latest start
  Reward reward;                 // of the start time
  bool required = false;         // user request (true) or optional exploration task
  int mutex = -1;                // group: at most one visit of a group is scheduled; -1 none
  friend bool operator==(const Visit&, const Visit&) = default;
};

enum class Sense { maximize, minimize };

enum class ObjectiveKind {
  required_reward,     // max sum of reward(start) over required visits (paper soft constraint 1)
  required_start_sum,  // min sum of start times of required visits (paper soft constraint 2)
  optional_reward,     // max sum of reward(start) over optional visits (paper 3; OPTW prize)
  total_reward,        // max sum of reward(start) over all visits
  travel_time,         // min total travel time (TSPTW)
};

struct Objective {
  ObjectiveKind kind = ObjectiveKind::optional_reward;
  std::string name;  // as reported, e.g. "prize"
  friend bool operator==(const Objective&, const Objective&) = default;
};
Sense sense_of(ObjectiveKind k);
const char* to_string(ObjectiveKind k);
std::optional<ObjectiveKind> objective_kind_from_string(std::string_view s);

struct Problem {
  std::string name;
  std::vector<Site> sites;
  std::shared_ptr<const Travel> travel;  // never null in a valid problem
  std::vector<Robot> robots;             // a team: 1 to kMaxRobots, names unique
  std::vector<Visit> visits;
  std::vector<Objective> objectives;     // lexicographic, highest priority first

  Time t(SiteId a, SiteId b) const { return travel->matrix(a, b); }
  const Visit& visit(VisitId v) const { return visits[idx(v)]; }
  bool has_required() const;
  /// The paper's three objectives, in order.
  static std::vector<Objective> paper_objectives();
};

/// Largest team a problem may hold.
inline constexpr std::size_t kMaxRobots = 64;

/// A team of `m` identical robots made from `p`'s only robot (the Team OPTW:
/// every robot leaves the depot at its window's open and returns by its
/// close). Robot r is named "<name><r+1>"; m = 1 returns `p` unchanged.
/// Throws InputError prefixed by `where` when m is not in 1..kMaxRobots or
/// `p` does not have exactly one robot.
Problem with_robots(Problem p, std::size_t m, const std::string& where = "problem");

/// Every consistency rule of the model; throws InputError whose message names
/// the field (e.g. "visits[3].window: close 10 < open 12"). `where` prefixes it.
void validate(const Problem& p, const std::string& where = "problem");

}  // namespace exsched
