#pragma once
// `exsched bench report` and `exsched bench merge`: everything is computed
// from the JSON Lines alone.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "exsched/runner/jsonl.hpp"
#include "exsched/runner/views.hpp"

namespace exsched::runner {

/// One row: one backend label on one instance family.
struct ReportRow {
  std::string family, label;
  std::size_t jobs = 0;
  std::size_t instances = 0;
  std::size_t with_schedule = 0;   // a schedule was returned (and re-checked)
  std::size_t valid = 0;           // ... and the checker accepted it
  std::size_t optimal = 0;         // status optimal (proven)
  std::size_t failed = 0;          // error, memory_limit, or killed by the watchdog
  std::vector<double> mean_objective;  // over valid runs, per objective
  std::size_t gap_count = 0;
  double mean_gap = 0.0, worst_gap = 0.0;  // relative; worst = largest
  double sgm_time_s = 0.0;         // shifted geometric mean
  double mean_time_s = 0.0, max_time_s = 0.0;
  std::size_t wins = 0;
};

struct FamilyTable {
  std::string family;
  std::vector<std::string> objective_names;
  std::vector<std::string> senses;  // "max" | "min"
  std::vector<ReportRow> rows;
};

/// Shifted geometric mean exp(mean(log(t + shift))) - shift, the usual time
/// summary of MIP benchmarking (e.g. Achterberg's thesis, 2007): the shift
/// keeps very short runs from dominating the ratios between backends.
double shifted_geometric_mean(const std::vector<double>& times, double shift);

/// Groups records by family and label, both in suite order (smallest job index).
/// A record's time is its solve_time_s (the harness's measurement) when the
/// child wrote one, else the runner's wall_time_s. Wins: on each instance, the
/// labels whose mean objective vector over their valid runs is
/// lexicographically best (ties all win).
std::vector<FamilyTable> summarize(const std::vector<nlohmann::ordered_json>& records, double time_shift_s);

/// The records of a results file as `bench report` reads them: every line
/// must be an exsched-bench-result record; of several records of one job id
/// the first is kept (`duplicates` counts the others).
struct RecordSet {
  std::string source;                          // the file, for messages
  std::vector<nlohmann::ordered_json> records;
  std::vector<std::size_t> lines;              // each record's line in `source`
  std::size_t duplicates = 0;
};
RecordSet report_records(std::vector<JsonLine> lines, const std::string& source);

/// summarize and make_view on a record set. A record whose field has the
/// wrong type (hand-edited or corrupted) is an InputError naming the file
/// and the first line that shows it, never an internal error.
std::vector<FamilyTable> summarize(const RecordSet& set, double time_shift_s);
std::vector<Table> make_view(const RecordSet& set, const ViewOptions& o);

struct ReportOptions {
  std::string input;
  std::string markdown_path;  // empty: none
  std::string csv_path;
  double time_shift_s = 1.0;
  std::string note;           // a line for the markdown header (e.g. the command)
  ViewOptions view;           // which tables (default: the per-family summary)
};
/// Prints the tables; returns 1 when any returned schedule was rejected by
/// the checker (after writing every output), else 0.
int report(const ReportOptions& opt);

/// Joins results files: one record per job id; identical outcomes of a job
/// seen twice are deduplicated, different ones are an InputError naming both
/// places. Output sorted by (suite, index).
void merge(const std::vector<std::string>& inputs, const std::string& output);

}  // namespace exsched::runner
