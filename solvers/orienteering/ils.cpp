// `ils`: the iterated local search of Vansteenwegen, Souffriau, Vanden Berghe
// and Van Oudheusden (2009), "Iterated local search for the team orienteering
// problem with time windows", Computers & OR 36(12): 3281-3290, Fig. 1:
//
//   S = 1, R = 1, NoImprovement = 0
//   while NoImprovement < 150 (and time remains):
//     insert until a local optimum (insertion.hpp)
//     if better than the best: best = it, R = 1, NoImprovement = 0
//     else NoImprovement += 1
//     shake: remove R consecutive visits from position S of every tour (shake.hpp)
//     S += R; R += 1
//     if S >= size of the smallest tour: S -= size of the smallest tour
//     if R == n / (3m): R = 1
//
// The shake applies to the current solution. We take "the size of the
// smallest tour" just before the next shake (after the insertion step), so
// that S is a position of the tours it shakes. It also stops, optimal, when
// the best reaches the trivial bound of gap_backend.hpp.
//
// Our changes, each an option that restores the paper when turned off
// (docs/orienteering.md): the paper's S and R are deterministic, and on tours
// of ~10 visits R grows to n/3 ~ 33, so most shakes empty the tour and the
// same greedy tour is rebuilt over and over. By default the shake starts at a
// random position of each tour (random-start), R also returns to 1 when it
// reaches the size of the smallest tour (r-below-tour-size), and after
// `restart-best` idle iterations the search continues from the best solution.
// In the ratio, Shift counts as at least the visit's duration and equal ratios
// are broken at random (duration-floor, random-ties; insertion.hpp): a hallway
// traversal on the robot's path costs no time and would otherwise always go
// in first. The insertion step also inserts chains of up to chain-length
// traversals, each starting where the one before it ends, as one unit
// (insertion.hpp): the good office tours are such chains of hallways, each
// poor alone. With several robots (local-search, auto) each insertion step
// is followed by the local search of sails (local_search.hpp; between tours
// one visit at a time, segment-length 1), to a local optimum. Every random
// choice draws from one std::mt19937_64 seeded with
// SolveOptions::seed: same seed, same schedule (unless the time limit hits).
#include <algorithm>
#include <memory>
#include <random>

#include "exsched/orienteering/gap_backend.hpp"
#include "exsched/orienteering/insertion.hpp"
#include "exsched/orienteering/local_search.hpp"
#include "exsched/orienteering/shake.hpp"
#include "exsched/orienteering/timing.hpp"
#include "exsched/solvers/collaborators.hpp"
#include "exsched/solvers/log.hpp"

namespace exsched {

namespace {

using namespace orienteering;

struct IlsOptions {
  long long max_no_improve = 1000;
  long long remove_divisor = 3;
  bool random_start = true;
  bool r_below_tour_size = true;
  long long restart_best = 10;
  bool duration_floor = true;
  bool random_ties = true;
  long long chain_length = 4;
  long long local_search = -1;
  long long segment_length = 1;
};

class IlsSolver final : public Backend<IlsOptions> {
 public:
  std::string name() const override { return "ils"; }
  Support supports(const Problem& p) const override { return gap_support(p); }

 protected:
  const OptionTable<IlsOptions>& table() const override {
    static const OptionTable<IlsOptions> built = [] {
      using O = IlsOptions;
      OptionTable<O> t;
      t.number("max-no-improve", &O::max_no_improve, 1, 1e9,
               "stop after this many shake-insert iterations without a better solution (the paper: 150)")
          .number("remove-divisor", &O::remove_divisor, 1, 1e6,
                  "the removal length R returns to 1 when it reaches n / (remove-divisor * m), n visits and m "
                  "robots (the paper's 3)")
          .flag("random-start", &O::random_start,
                "the shake starts at a uniformly random position of each tour (seeded) instead of at S (the "
                "paper: false); the deterministic S and R cycle and rebuild the same tours")
          .flag("r-below-tour-size", &O::r_below_tour_size,
                "R also returns to 1 when it reaches the size of the smallest tour, so that a shake never "
                "empties a tour (the paper: false)")
          .number("restart-best", &O::restart_best, 0, 1e9,
                  "after this many iterations in a row without a better solution, continue from the best one "
                  "(0: never, the paper)")
          .flag("duration-floor", &O::duration_floor,
                "the ratio divides by max(Shift, duration of the visit) (the paper: Shift); a traversal on the "
                "robot's path has Shift 0 and would otherwise always go first")
          .flag("random-ties", &O::random_ties,
                "with duration-floor, equal ratios are broken uniformly at random (seeded); false: the smaller "
                "Shift wins")
          .number("chain-length", &O::chain_length, 1, 8,
                  "the insertion step also inserts chains of 2..chain-length traversals (each starting where the "
                  "one before it ends, at most one of a mutex group) as one unit, rated by (chain reward)^2 / "
                  "Shift, with duration-floor Shift at least the chain's duration (1: one visit at a time, the "
                  "paper)")
          .number("local-search", &O::local_search, -1, 2,
                  "after each insertion step: 0 nothing (the paper); 1 the time-saving moves of sails (2-opt, swap, "
                  "relocate, segment swap; between tours trade and 2-opt*), each followed by insertion, to a local "
                  "optimum; 2 also replace; -1 (auto): 2 with several robots, 0 with one")
          .number("segment-length", &O::segment_length, 0, 10,
                  "with local-search: the longest segment that trade moves between tours and segment swap moves "
                  "within a tour (as sails' option)");
      return t;
    }();
    return built;
  }

  Result do_solve(const Problem& p, const SolveOptions& opt, const IlsOptions& o, const Deadline& clock) override {
    const long long max_no_improve = opt.idle_limit >= 0 ? std::max<long long>(1, opt.idle_limit) : o.max_no_improve;
    const long long divisor = o.remove_divisor, restart_best = o.restart_best;
    const bool random_start = o.random_start, r_below_tour_size = o.r_below_tour_size, random_ties = o.random_ties;
    InsertOptions ins;
    ins.skip_misfits = true;  // a visit that fits nowhere is not tried again in the same step (insertion.hpp)
    ins.shift_at_least_duration = o.duration_floor;

    const GapData data(p);
    const Chains chains(data, static_cast<std::size_t>(o.chain_length));
    if (!chains.empty()) ins.chains = &chains;
    const std::vector<Node> order = bounded_order(data);  // the same for every insertion step
    ins.order = &order;
    Solution current(data);
    if (auto failed = prepare_start(current, opt, name())) return std::move(*failed);
    LocalSearchOptions ls;
    ls.repair = ins;
    ls.insert = ins;
    const long long search = o.local_search >= 0 ? o.local_search : p.robots.size() > 1 ? 2 : 0;
    ls.replace = search >= 2;
    ls.segment_length = static_cast<std::size_t>(o.segment_length);
    MoveCounts counts;

    Incumbent inc(current, value(current), clock);
    std::mt19937_64 rng(opt.seed);
    if (random_ties) ins.rng = &rng;
    const std::size_t n = data.size(), m = data.robots();
    const std::size_t r_limit = n / (static_cast<std::size_t>(divisor) * m);
    std::size_t S = 1, R = 1;
    long long no_improve = 0, iterations = 0, since_best = 0, restarts = 0;
    double inserted = 0, removed = 0;
    Status status = Status::feasible;
    const double bound = reward_bound(data);
    while (no_improve < max_no_improve) {
      if (const auto stop = stop_reason(inc, bound, clock, iterations, opt)) {
        status = *stop;
        break;
      }
      ++iterations;
      if (search > 0) {
        local_search(current, clock, ls, counts);
      } else {
        inserted += static_cast<double>(insert_greedy(current, clock, ins));
      }
      if (inc.offer(current, value(current))) {
        R = 1;
        no_improve = 0;
        log(opt.log_level, LogLevel::debug,
            "ils: iteration " + std::to_string(iterations) + " best " + std::to_string(inc.value()));
        since_best = 0;
      } else {
        ++no_improve;
        if (restart_best > 0 && ++since_best >= restart_best) {
          current = inc.best();  // NoImprovement keeps counting: the stopping rule is unchanged
          since_best = 0;
          ++restarts;
        }
      }
      // "If S >= size of the smallest tour, S = S - size of the smallest
      // tour", taken just before the shake, so that S is a position of the
      // tours it shakes (after the shake they are shorter by R).
      const std::size_t smallest = current.smallest_tour();
      if (S >= smallest) S = smallest > 0 ? S - smallest : 1;
      if (S == 0) S = 1;
      if (r_below_tour_size && R >= smallest) R = 1;
      if (random_start) {
        for (std::size_t r = 0; r < current.tours(); ++r) {
          const std::size_t size = current.tour(r).size();
          if (size > 0)
            removed += static_cast<double>(
                remove_wrapped(current, r, std::uniform_int_distribution<std::size_t>(0, size - 1)(rng), R));
        }
      } else {
        removed += static_cast<double>(shake(current, S, R));
      }
      S += R;
      R += 1;
      if (R >= r_limit) R = 1;
    }
    // The time limit can cut the last insertion step short: its partial
    // solution is still feasible and was offered above.
    return make_result(name(), p, inc, status,
                       {{"iterations", static_cast<double>(iterations)},
                        {"insertions", inserted + counts.insert},
                        {"removals", removed},
                        {"restarts", static_cast<double>(restarts)},
                        {"moves", counts.two_opt + counts.swap + counts.relocate + counts.segment_swap +
                                      counts.trade + counts.two_opt_star + counts.replace}},
                       "");
  }
};

}  // namespace

std::unique_ptr<Solver> make_ils(const Collaborators&) { return std::make_unique<IlsSolver>(); }

}  // namespace exsched
