// `sails`: simulated annealing around an iterated local search, after the
// SAILS hybrid of Gunawan, Lau & Lu (2017), "Well-tuned algorithms for the
// team orienteering problem with time windows", J. Oper. Res. Soc. 68(8):
// 861-876 (first as SAILS, MISTA 2015). Each iteration
//   1. perturbs a copy of the current solution: in every tour, a run of
//      1..perturb_max*size consecutive visits from a random position is
//      removed (the ILS shake with random S and R, shake.hpp);
//   2. repairs it with the insertion step, each ratio scaled by a random
//      factor in [1 - insert_noise, 1] so the repair does not simply put the
//      same visits back, then runs the local search of local_search.hpp
//      (insert, replace, 2-opt, swap, relocate) to a local optimum;
//   3. accepts it as the current solution when it is at least as good, or
//      else with probability exp(delta / T) (Metropolis);
//   4. cools T by `cooling`; when T falls below final_temperature * T0 the
//      search reheats to T0 and restarts from the best solution.
// T0 is initial_temperature times the mean best reward of a usable visit, so
// the parameters do not depend on the instance's reward scale. It stops at
// the time limit, after max_no_improve iterations without a better best,
// after node_limit iterations, or when the best reaches the trivial bound of
// gap_backend.hpp (then optimal). Every random choice uses one
// std::mt19937_64 seeded with SolveOptions::seed.
//
// Our own choices, not the paper's: the noisy repair, the perturbation of
// step 1, the acceptance of ties, the restart at reheating, and the default
// values (tuned on a few OPTW files, see docs/orienteering.md). With several
// robots the local search also moves visits between tours (team_moves.hpp).
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "exsched/orienteering/gap_backend.hpp"
#include "exsched/orienteering/local_search.hpp"
#include "exsched/orienteering/shake.hpp"
#include "exsched/orienteering/timing.hpp"
#include "exsched/solvers/collaborators.hpp"
#include "exsched/solvers/log.hpp"

namespace exsched {

namespace {

using namespace orienteering;

struct SailsParams {
  long long max_no_improve = 10000;
  double initial_temperature = 0.3;
  double cooling = 0.995;
  double final_temperature = 0.01;
  double perturb_max = 0.8;
  long long max_chain = 3;
  double insert_noise = 0.5;
  double tabu_repair = 0.5;
  long long segment_length = 3;
  long long perturb_tours = 1;
  bool between_tours = true;
};

class SailsSolver final : public Backend<SailsParams> {
 public:
  std::string name() const override { return "sails"; }
  Support supports(const Problem& p) const override { return gap_support(p); }

 protected:
  const OptionTable<SailsParams>& table() const override {
    static const OptionTable<SailsParams> built = [] {
      using O = SailsParams;
      OptionTable<O> t;
      t.number("max-no-improve", &O::max_no_improve, 1, 1e12,
               "stop after this many iterations without a better best solution")
          .number("initial-temperature", &O::initial_temperature, 0, 1e6,
                  "T0 as a multiple of the mean reward of a usable visit (0: accept no worse solution)")
          .number("cooling", &O::cooling, 0, 1, "T is multiplied by this after every iteration")
          .number("final-temperature", &O::final_temperature, 0, 1,
                  "reheat to T0 and restart from the best once T < final-temperature * T0")
          .number("perturb-max", &O::perturb_max, 0, 1,
                  "the perturbation removes up to this fraction of a tour's visits (at least one)")
          .number("max-chain", &O::max_chain, 1, 100, "longest chain of visits the relocate move moves")
          .number("insert-noise", &O::insert_noise, 0, 1,
                  "after a perturbation, each insertion ratio is scaled by a random factor in [1 - noise, 1]")
          .number("tabu-repair", &O::tabu_repair, 0, 1,
                  "probability that the visits a perturbation removed may not come back in the repair that "
                  "follows it (the local search may re-insert them later)")
          .number("segment-length", &O::segment_length, 0, 10,
                  "longest segment that moves as one between tours (trade) and that swaps places with another "
                  "segment of its own tour (1: one visit between tours and no segment swap; 0: neither)")
          .number("perturb-tours", &O::perturb_tours, 0, 64,
                  "the perturbation works on this many of the tours, drawn at random (0: every tour; one robot: "
                  "its tour either way)")
          .flag("between-tours", &O::between_tours,
                "with several robots, relocate, swap and exchange segments between tours (trade) and exchange "
                "their tails (2-opt*)");
      return t;
    }();
    return built;
  }

  Result do_solve(const Problem& p, const SolveOptions& opt, const SailsParams& given, const Deadline& clock) override {
    SailsParams prm = given;
    if (opt.idle_limit >= 0) prm.max_no_improve = std::max<long long>(1, opt.idle_limit);

    const GapData data(p);
    Solution current(data);
    if (auto failed = prepare_start(current, opt, name())) return std::move(*failed);

    std::mt19937_64 rng(opt.seed);
    LocalSearchOptions ls;
    ls.max_chain = static_cast<std::size_t>(prm.max_chain);
    ls.segment_length = static_cast<std::size_t>(prm.segment_length);
    ls.between_tours = prm.between_tours;
    MoveCounts counts;
    local_search(current, clock, ls, counts);  // deterministic start
    ls.repair.noise = prm.insert_noise;
    ls.repair.rng = &rng;
    std::vector<char> tabu(data.size(), 0);
    ls.repair.tabu = &tabu;
    double current_value = value(current);
    Incumbent inc(current, current_value, clock);

    double mean_reward = 0.0;
    for (Node v : data.candidates()) mean_reward += data.best_reward(v);
    if (!data.candidates().empty()) mean_reward /= static_cast<double>(data.candidates().size());
    const double t0 = prm.initial_temperature * mean_reward;
    double temperature = t0;

    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const std::size_t perturb_tours =
        prm.perturb_tours > 0 ? static_cast<std::size_t>(prm.perturb_tours) : data.robots();
    std::vector<char> perturbed(data.robots(), 1);
    long long iterations = 0, no_improve = 0, accepted = 0, reheats = 0;
    double removed = 0;
    Status status = Status::feasible;
    const double bound = reward_bound(data);
    while (no_improve < prm.max_no_improve) {
      if (const auto stop = stop_reason(inc, bound, clock, iterations, opt)) {
        status = *stop;
        break;
      }
      ++iterations;
      Solution candidate = current;
      // The tours to perturb: all, or perturb-tours of them drawn at random.
      std::fill(perturbed.begin(), perturbed.end(), 1);
      if (perturb_tours < candidate.tours()) {
        std::fill(perturbed.begin(), perturbed.end(), 0);
        for (std::size_t k = 0; k < perturb_tours; ++k) {
          std::size_t pick = std::uniform_int_distribution<std::size_t>(0, candidate.tours() - 1 - k)(rng);
          for (std::size_t r = 0;; ++r) {
            if (perturbed[r]) continue;
            if (pick-- == 0) {
              perturbed[r] = 1;
              break;
            }
          }
        }
      }
      for (std::size_t r = 0; r < candidate.tours(); ++r) {
        if (!perturbed[r]) continue;
        const std::size_t n = candidate.tour(r).size();
        if (n == 0) continue;
        const auto most = std::max<std::size_t>(
            1, static_cast<std::size_t>(std::lround(prm.perturb_max * static_cast<double>(n))));
        const std::size_t length = std::uniform_int_distribution<std::size_t>(1, most)(rng);
        const std::size_t first = std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
        removed += static_cast<double>(remove_wrapped(candidate, r, first, length));
      }
      // The removed visits sit out the repair (only), so that it cannot just
      // put them back; the local search may re-insert them afterwards.
      const bool sit_out = unit(rng) < prm.tabu_repair;
      for (Node v : data.candidates())
        tabu[static_cast<std::size_t>(v)] = sit_out && current.scheduled(v) && !candidate.scheduled(v);
      local_search(candidate, clock, ls, counts);
      const double v = value(candidate);
      // Metropolis acceptance; ties are accepted so the search can drift.
      const double delta = v - current_value;
      if (delta >= -kEps || (temperature > 0.0 && unit(rng) < std::exp(delta / temperature))) {
        current = std::move(candidate);
        current_value = v;
        ++accepted;
      }
      if (inc.offer(current, current_value)) {
        no_improve = 0;
        log(opt.log_level, LogLevel::debug,
            "sails: iteration " + std::to_string(iterations) + " best " + std::to_string(inc.value()));
      } else {
        ++no_improve;
      }
      temperature *= prm.cooling;
      if (temperature < prm.final_temperature * t0) {
        temperature = t0;
        current = inc.best();
        current_value = inc.value();
        ++reheats;
      }
    }
    return make_result(name(), p, inc, status,
                       {{"iterations", static_cast<double>(iterations)},
                        {"accepted", static_cast<double>(accepted)},
                        {"reheats", static_cast<double>(reheats)},
                        {"removals", removed},
                        {"insertions", counts.insert},
                        {"replace_moves", counts.replace},
                        {"two_opt_moves", counts.two_opt},
                        {"swap_moves", counts.swap},
                        {"relocate_moves", counts.relocate},
                        {"segment_swap_moves", counts.segment_swap},
                        {"trade_moves", counts.trade},
                        {"two_opt_star_moves", counts.two_opt_star}},
                       "");
  }
};

}  // namespace

std::unique_ptr<Solver> make_sails(const Collaborators&) { return std::make_unique<SailsSolver>(); }

}  // namespace exsched
