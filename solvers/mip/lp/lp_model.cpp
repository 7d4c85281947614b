#include "exsched/mip/lp_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace exsched::mip {

namespace {

// `what` names the caller and `name` the column or row (the message is only
// built on failure: models add thousands of rows).
template <class Name>
void check_bounds(double lb, double ub, const char* what, const Name& name) {
  const char* problem = std::isnan(lb) || std::isnan(ub) ? "NaN bound"
                        : lb > ub                        ? "lower bound above upper bound"
                        : lb == kInf || ub == -kInf      ? "bound excludes every value"
                                                         : nullptr;
  if (problem) throw std::invalid_argument(std::string(what) + " '" + name() + "': " + problem);
}

// "c12" / "r7". (Built by append: GCC 12 warns falsely on "c" + to_string.)
std::string default_name(char prefix, std::size_t k) {
  std::string s(1, prefix);
  s.append(std::to_string(k));
  return s;
}

}  // namespace

int LpModel::add_col(double cost, double lb, double ub, std::string name) {
  check_bounds(lb, ub, "LpModel::add_col", [&] { return name; });
  if (!std::isfinite(cost)) throw std::invalid_argument("LpModel::add_col: cost is not finite");
  cost_.push_back(cost);
  col_lb_.push_back(lb);
  col_ub_.push_back(ub);
  col_names_.push_back(std::move(name));  // empty: col_name() makes the default
  return num_cols() - 1;
}

int LpModel::add_row(double lb, double ub, std::span<const Entry> entries, std::string name) {
  check_bounds(lb, ub, "LpModel::add_row", [&] { return name; });
  std::vector<Entry> row(entries.begin(), entries.end());
  for (const Entry& e : row) {
    if (e.index < 0 || e.index >= num_cols())
      throw std::invalid_argument("LpModel::add_row: column index " + std::to_string(e.index) +
                                  " out of range");
    if (!std::isfinite(e.value)) throw std::invalid_argument("LpModel::add_row: non-finite coefficient");
  }
  std::sort(row.begin(), row.end(), [](const Entry& a, const Entry& b) { return a.index < b.index; });
  std::size_t w = 0;
  for (std::size_t k = 0; k < row.size(); ++k) {
    if (w > 0 && row[w - 1].index == row[k].index) {
      row[w - 1].value += row[k].value;
    } else {
      row[w++] = row[k];
    }
  }
  row.resize(w);
  std::erase_if(row, [](const Entry& e) { return e.value == 0.0; });
  entries_.insert(entries_.end(), row.begin(), row.end());
  row_start_.push_back(entries_.size());
  row_lb_.push_back(lb);
  row_ub_.push_back(ub);
  row_names_.push_back(std::move(name));  // empty: row_name() makes the default
  return num_rows() - 1;
}

std::span<const Entry> LpModel::row(int i) const {
  const auto k = static_cast<std::size_t>(i);
  return {entries_.data() + row_start_[k], row_start_[k + 1] - row_start_[k]};
}

void LpModel::set_cost(int j, double c) {
  if (!std::isfinite(c)) throw std::invalid_argument("LpModel::set_cost: not finite");
  cost_[static_cast<std::size_t>(j)] = c;
}

std::string LpModel::col_name(int j) const {
  const std::string& s = col_names_[static_cast<std::size_t>(j)];
  return s.empty() ? default_name('c', static_cast<std::size_t>(j)) : s;
}

std::string LpModel::row_name(int i) const {
  const std::string& s = row_names_[static_cast<std::size_t>(i)];
  return s.empty() ? default_name('r', static_cast<std::size_t>(i)) : s;
}

void LpModel::set_col_bounds(int j, double lb, double ub) {
  check_bounds(lb, ub, "LpModel::set_col_bounds", [&] { return col_name(j); });
  col_lb_[static_cast<std::size_t>(j)] = lb;
  col_ub_[static_cast<std::size_t>(j)] = ub;
}

void LpModel::set_row_bounds(int i, double lb, double ub) {
  check_bounds(lb, ub, "LpModel::set_row_bounds", [&] { return row_name(i); });
  row_lb_[static_cast<std::size_t>(i)] = lb;
  row_ub_[static_cast<std::size_t>(i)] = ub;
}

double LpModel::objective(std::span<const double> x) const {
  double s = offset_;
  for (std::size_t j = 0; j < cost_.size(); ++j) s += cost_[j] * x[j];
  return s;
}

std::vector<double> LpModel::activities(std::span<const double> x) const {
  std::vector<double> a(row_lb_.size(), 0.0);
  for (int i = 0; i < num_rows(); ++i)
    for (const Entry& e : row(i)) a[static_cast<std::size_t>(i)] += e.value * x[static_cast<std::size_t>(e.index)];
  return a;
}

double LpModel::max_violation(std::span<const double> x) const {
  double v = 0.0;
  for (std::size_t j = 0; j < cost_.size(); ++j)
    v = std::max({v, col_lb_[j] - x[j], x[j] - col_ub_[j]});
  const auto a = activities(x);
  for (std::size_t i = 0; i < a.size(); ++i) v = std::max({v, row_lb_[i] - a[i], a[i] - row_ub_[i]});
  return v;
}

void LpModel::column_copy(std::vector<int>& col_start, std::vector<Entry>& out) const {
  const auto n = static_cast<std::size_t>(num_cols());
  col_start.assign(n + 1, 0);
  for (const Entry& e : entries_) ++col_start[static_cast<std::size_t>(e.index) + 1];
  for (std::size_t j = 0; j < n; ++j) col_start[j + 1] += col_start[j];
  out.resize(entries_.size());
  std::vector<int> fill(col_start.begin(), col_start.end() - 1);
  for (int i = 0; i < num_rows(); ++i)
    for (const Entry& e : row(i)) out[static_cast<std::size_t>(fill[static_cast<std::size_t>(e.index)]++)] = {i, e.value};
}

double LpModel::box_bound() const {
  double box = offset();
  for (int j = 0; j < num_cols(); ++j) {
    const double c = cost(j);
    if (c > 0) box += c * col_lb(j);
    else if (c < 0) box += c * col_ub(j);
  }
  return std::isnan(box) ? -kInf : box;
}

}  // namespace exsched::mip
