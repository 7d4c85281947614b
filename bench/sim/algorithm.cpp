// Names -> algorithms (Section 6.2 and the registered gap backends).
#include "exsched/sim/algorithm.hpp"

#include <set>

#include "exsched/problem/types.hpp"
#include "exsched/solvers/registry.hpp"

namespace exsched::sim {

std::vector<std::string> paper_algorithms() {
  return {"informed", "uninformed", "random", "none", "no-learning"};
}

namespace {

std::string known_names() {
  std::string s = "informed, uninformed, random, none, no-learning, paper";
  for (const auto& b : backends())
    if (b.kind == BackendKind::gap) s += ", " + b.name + ", informed-" + b.name + ", uninformed-" + b.name;
  return s;
}

bool is_gap_backend(const std::string& name) {
  const BackendInfo* b = find_backend(name);
  return b != nullptr && b->kind == BackendKind::gap;
}

[[noreturn]] void unknown(const std::string& name) {
  throw InputError("--algorithms: unknown algorithm '" + name + "' (known: " + known_names() + ")");
}

}  // namespace

Algorithm resolve_algorithm(const std::string& name) {
  Algorithm a;
  a.name = name;
  if (name == "informed" || name == "uninformed") {
    a.backend = "hill-climb";
    a.reward = name == "informed" ? ExplorationReward::informed : ExplorationReward::uniform;
    return a;
  }
  if (name == "random") {
    // The random baseline ignores task rewards; uniform rewards are the cheaper build.
    a.backend = "random";
    a.reward = ExplorationReward::uniform;
    return a;
  }
  if (name == "none" || name == "no-learning") {
    a.backend = "none";
    a.reward = ExplorationReward::uniform;
    a.exploration_tasks = false;
    a.learns = name == "none";
    return a;
  }
  const std::string informed = "informed-", uninformed = "uninformed-";
  if (name.rfind(informed, 0) == 0 && is_gap_backend(name.substr(informed.size()))) {
    a.backend = name.substr(informed.size());
    return a;
  }
  if (name.rfind(uninformed, 0) == 0 && is_gap_backend(name.substr(uninformed.size()))) {
    a.backend = name.substr(uninformed.size());
    a.reward = ExplorationReward::uniform;
    return a;
  }
  if (is_gap_backend(name)) {
    a.backend = name;
    return a;
  }
  unknown(name);
}

std::vector<Algorithm> resolve_algorithms(const std::string& list) {
  std::vector<std::string> names;
  std::size_t pos = 0;
  while (true) {
    const std::size_t comma = list.find(',', pos);
    const std::string item = list.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    if (item.empty()) throw InputError("--algorithms: empty name in '" + list + "'");
    if (item == "paper") {
      for (const auto& n : paper_algorithms()) names.push_back(n);
    } else {
      names.push_back(item);
    }
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  std::vector<Algorithm> out;
  std::set<std::string> seen;
  for (const auto& n : names) {
    if (!seen.insert(n).second) throw InputError("--algorithms: '" + n + "' given twice");
    out.push_back(resolve_algorithm(n));
  }
  return out;
}

}  // namespace exsched::sim
