#include "exsched/mip/write_model.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "exsched/mip/gap_model.hpp"
#include "exsched/mip/mps.hpp"
#include "exsched/mip/request_model.hpp"

namespace exsched {

std::string write_model_mps(const Problem& p, const std::string& path, const std::string& formulation,
                            double window_split) {
  std::string text, what;
  mip::GapFormulation f = mip::GapFormulation::time_flow;
  if (formulation == "big-m" || formulation == "budget") f = mip::GapFormulation::big_m;
  else if (formulation != "auto" && formulation != "time-flow")
    throw InputError("--write-model " + path + ": unknown formulation '" + formulation +
                     "' (auto, big-m, time-flow or budget)");
  if (!p.has_required()) {
    const std::string why = mip::GapModel::unsupported_reason(p);
    if (!why.empty()) throw InputError("--write-model " + path + ": " + why);
    const mip::GapModel g(p, f, /*names=*/true, window_split);
    text = mip::to_mps(g.mip());
    what = std::string("gap orienteering model (") + (f == mip::GapFormulation::time_flow ? "time-flow" : "big-M");
    if (g.visits_split() > 0) what += ", " + std::to_string(g.visits_split()) + " visits split into copies";
    what += ")";
    if (g.infeasible()) what += " (infeasible: the start cannot reach the end in time)";
  } else {
    if (p.robots.size() != 1) throw InputError("--write-model " + path + ": request models need exactly one robot");
    std::vector<mip::RequestItem> items;
    for (std::size_t i = 0; i < p.visits.size(); ++i)
      if (p.visits[i].required) items.push_back({visit_id(i), p.visits[i].window_open, p.visits[i].window_close});
    const mip::RequestModel r(p, items);
    text = mip::to_mps(r.mip());
    what = "request-scheduling model";
    if (r.infeasible()) what += " (infeasible: " + r.infeasible_reason() + ")";
  }
  // Written beside the target and renamed into place: never a half-written file.
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw InputError("--write-model " + path + ": cannot open for writing");
    out << text;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw InputError("--write-model " + path + ": write failed");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError("--write-model " + path + ": cannot rename " + tmp + " into place");
  }
  const auto lines = static_cast<long>(std::count(text.begin(), text.end(), '\n'));
  return what + " written to " + path + " (" + std::to_string(lines) + " lines)";
}

}  // namespace exsched
