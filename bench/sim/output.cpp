// The JSON Lines records of output.hpp.
#include "exsched/sim/output.hpp"

#include "exsched/problem/formats.hpp"

namespace exsched::sim {

namespace {
const char* reward_name(ExplorationReward r) {
  return r == ExplorationReward::informed ? "informed" : "uniform";
}
}  // namespace

nlohmann::ordered_json to_json(const SimulationConfig& c, const IntervalRecord& r) {
  const Algorithm& a = c.algorithms.at(r.algorithm);
  nlohmann::ordered_json j;
  j["schema"] = kSchema;
  j["seed"] = c.seed;
  j["trial"] = r.trial;
  j["algorithm"] = a.name;
  j["backend"] = a.backend;
  j["reward"] = a.exploration_tasks ? reward_name(a.reward) : "none";
  j["learns"] = a.learns;
  j["learner"] = office::to_string(c.learner);
  j["truth"] = c.door_model ? "door-model" : office::to_string(c.truth);
  j["interval"] = r.interval;
  j["intervals"] = c.intervals;
  j["model_error"] = r.model_error;
  if (r.success_rate) {
    j["success_rate"] = *r.success_rate;
    j["test"] = {{"requests", c.test_requests}, {"reward", r.test_reward}, {"optimal", r.test_optimal}};
  } else {
    j["success_rate"] = nullptr;
    j["test"] = nullptr;
  }
  j["status"] = r.status;
  j["rejected"] = r.rejected;
  j["no_schedule"] = r.no_schedule;
  j["objective"] = {{"request_reward", r.objective_request_reward},
                    {"request_start_sum", r.objective_start_sum},
                    {"exploration_reward", r.objective_exploration}};
  j["tasks"] = r.tasks;
  j["passes"] = {{"travel", r.travel_passes}, {"explore", r.explore_passes}, {"deliver", r.deliver_passes}};
  j["deliveries"] = r.requests;
  j["delivered"] = r.delivered;
  j["expected_delivered"] = r.expected_delivered;
  j["observations"] = r.total_observations;
  j["request_timing"] = c.request_timing;
  j["robots"] = c.robots;
  j["options"] = c.params;
  if (r.door_observations.empty())
    j["door_observations"] = nullptr;
  else
    j["door_observations"] = r.door_observations;
  if (r.minute_observations.empty())
    j["minute_observations"] = nullptr;
  else
    j["minute_observations"] = r.minute_observations;
  return j;
}

std::string to_jsonl(const SimulationConfig& c, const std::vector<IntervalRecord>& records) {
  std::string out;
  for (const auto& r : records) {
    out += to_json(c, r).dump();
    out += '\n';
  }
  return out;
}

void write_jsonl(const std::string& path, const SimulationConfig& c,
                 const std::vector<IntervalRecord>& records) {
  write_file_atomically(path, to_jsonl(c, records));
}

}  // namespace exsched::sim
