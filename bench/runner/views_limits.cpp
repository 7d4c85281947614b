// The `limits` view: how well each backend keeps its time limit, over every
// record of the results whatever its family. Per (backend label, time
// limit): jobs, the worst solve time over the limit (the clock the backend
// answers for: from the call of solve, reading aside), the worst process
// wall time over the limit (the runner's clock: start, reading, writing
// included), the jobs past the target solve time <= 1.05 x limit + 50 ms,
// and the largest peak resident memory of a job.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "views_data.hpp"

namespace exsched::runner::views_detail {

Table limits_table(const std::vector<ojson>& records) {
  struct Cell {
    std::size_t jobs = 0, over = 0, killed = 0;
    double worst_solve = 0.0, worst_wall = 0.0, peak_mb = 0.0;
    std::string worst_instance;
  };
  std::vector<std::string> labels;
  std::map<std::pair<std::string, double>, Cell> cells;
  std::vector<double> limits;
  for (const ojson& r : records) {
    const auto limit = number(field(r, "time_limit_s"));
    if (!limit || *limit <= 0.0) continue;
    const std::string label = r.value("label", r.value("backend", "?"));
    if (std::find(labels.begin(), labels.end(), label) == labels.end()) labels.push_back(label);
    if (std::find(limits.begin(), limits.end(), *limit) == limits.end()) limits.push_back(*limit);
    Cell& c = cells[{label, *limit}];
    ++c.jobs;
    const double wall = number(field(r, "wall_time_s")).value_or(0.0);
    // A killed child wrote no solve time: its wall time is the only clock.
    const double solve = number(field(r, "solve_time_s")).value_or(wall);
    if (!field(r, "killed").is_null()) ++c.killed;
    if (solve > 1.05 * *limit + 0.05) ++c.over;
    if (solve / *limit > c.worst_solve) {
      c.worst_solve = solve / *limit;
      c.worst_instance = r.value("instance", "?");
    }
    c.worst_wall = std::max(c.worst_wall, wall / *limit);
    c.peak_mb = std::max(c.peak_mb, number(field(r, "peak_memory_mb")).value_or(0.0));
  }
  std::sort(limits.begin(), limits.end());
  Table t;
  t.title = "Time limits: worst solve time / limit per backend (target: solve time <= 1.05 x limit + 50 ms)";
  t.head = {"backend"};
  for (double l : limits) {
    const std::string s = num(l) + " s";
    for (const char* h :
         {"jobs", "worst solve/limit", "worst wall/limit", "past target", "killed", "peak MB", "worst on"})
      t.head.push_back(s + ": " + h);
  }
  for (const std::string& label : labels) {
    std::vector<std::string> row = {label};
    for (double l : limits) {
      const auto it = cells.find({label, l});
      if (it == cells.end()) {
        row.insert(row.end(), 7, "-");
        continue;
      }
      const Cell& c = it->second;
      row.push_back(num(static_cast<double>(c.jobs)));
      row.push_back(fmt("%.3f", c.worst_solve));
      row.push_back(fmt("%.3f", c.worst_wall));
      row.push_back(num(static_cast<double>(c.over)));
      row.push_back(num(static_cast<double>(c.killed)));
      row.push_back(fmt("%.0f", c.peak_mb));
      row.push_back(c.worst_instance);
    }
    t.rows.push_back(std::move(row));
  }
  t.notes.push_back("solve time: from the call of solve to its return (the child's solve_time_s); wall: the "
                    "child process as the runner timed it (start, reading and writing included); peak MB: the "
                    "largest peak resident memory of a job (peak_memory_mb)");
  return t;
}

}  // namespace exsched::runner::views_detail
