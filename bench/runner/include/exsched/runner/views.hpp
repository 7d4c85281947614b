#pragma once
// The views of `exsched bench report --view V` other than the per-family
// summary (docs/bench.md, "Views"). Each is a list of tables computed from
// the records alone, rendered as text, markdown or CSV.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace exsched::runner {

struct Table {
  std::string title;
  std::vector<std::string> head;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> notes;  // lines under the table
};

struct ViewOptions {
  std::string view = "families";  // families | per-instance | optw | speedup | gaps | anytime | limits
  std::string baseline;           // speedup: the backend label the others are compared with; gaps: whose shortfall
  std::string latency = "median"; // a cell's latency over its runs: median | min
  std::string family;             // only this family (empty: all)
};

/// The view names, "families" (the default summary, report.cpp) first.
const std::vector<std::string>& view_names();

/// The tables of a view other than "families", family by family in suite
/// order. Throws InputError on an unknown view, latency, baseline or family.
std::vector<Table> make_view(const std::vector<nlohmann::ordered_json>& records, const ViewOptions& o);

std::string table_text(const std::vector<Table>& tables);
std::string table_markdown(const std::vector<Table>& tables);
/// One block per table (a blank line between): a header line starting with
/// "table", then one line per row whose first field is the table's title.
std::string table_csv(const std::vector<Table>& tables);

}  // namespace exsched::runner
