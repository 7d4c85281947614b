#pragma once
// A sparse linear program in the bounded form every solver of the MIP stack
// (ours, CBC, GLPK) reads:
//
//   minimise    cost^T x + offset
//   subject to  row_lb <= A x <= row_ub
//               col_lb <=  x  <= col_ub
//
// Bounds may be infinite (kInf / -kInf); an equality row has row_lb == row_ub.
// The matrix is stored row by row because models (and cuts) are built a row
// at a time; the solvers build the column copy they need.
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace exsched::mip {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// One nonzero of a row (column index, coefficient) or of a column (row index, coefficient).
struct Entry {
  int index = 0;
  double value = 0.0;
};

class LpModel {
 public:
  /// Appends a column with no nonzeros yet; returns its index.
  /// Throws std::invalid_argument when lb > ub or a bound is NaN.
  int add_col(double cost, double lb, double ub, std::string name = {});
  /// Appends the row lb <= sum value*x[index] <= ub; duplicate indices are
  /// summed and zeros dropped. Throws std::invalid_argument on a bad index or
  /// lb > ub. Returns the row index.
  int add_row(double lb, double ub, std::span<const Entry> entries, std::string name = {});
  int add_row(double lb, double ub, std::initializer_list<Entry> entries, std::string name = {}) {
    return add_row(lb, ub, std::span<const Entry>(entries.begin(), entries.size()), std::move(name));
  }

  int num_cols() const { return static_cast<int>(cost_.size()); }
  int num_rows() const { return static_cast<int>(row_lb_.size()); }
  std::size_t num_nonzeros() const { return entries_.size(); }

  double cost(int j) const { return cost_[static_cast<std::size_t>(j)]; }
  /// min c'x + c0 over the column bounds alone (no rows): a valid lower bound
  /// of any LP or MIP on this model; -inf when a cost runs to an infinite bound.
  double box_bound() const;
  double col_lb(int j) const { return col_lb_[static_cast<std::size_t>(j)]; }
  double col_ub(int j) const { return col_ub_[static_cast<std::size_t>(j)]; }
  double row_lb(int i) const { return row_lb_[static_cast<std::size_t>(i)]; }
  double row_ub(int i) const { return row_ub_[static_cast<std::size_t>(i)]; }
  std::span<const Entry> row(int i) const;
  /// The name given to add_col / add_row, or c<j> / r<i> when none was.
  std::string col_name(int j) const;
  std::string row_name(int i) const;
  /// The name given to add_col / add_row as stored: empty when none was (a
  /// copy of the model keeps an unnamed row unnamed, not named r<old index>).
  const std::string& given_col_name(int j) const { return col_names_[static_cast<std::size_t>(j)]; }
  const std::string& given_row_name(int i) const { return row_names_[static_cast<std::size_t>(i)]; }

  void set_cost(int j, double c);
  void set_col_bounds(int j, double lb, double ub);
  void set_row_bounds(int i, double lb, double ub);

  double offset() const { return offset_; }
  void set_offset(double v) { offset_ = v; }

  /// cost^T x + offset.
  double objective(std::span<const double> x) const;
  /// A x (row activities).
  std::vector<double> activities(std::span<const double> x) const;
  /// Largest violation of a row or column bound by x (0 when feasible).
  double max_violation(std::span<const double> x) const;

  /// Column-wise copy of A: col_start (size num_cols+1), then (row, value) entries.
  void column_copy(std::vector<int>& col_start, std::vector<Entry>& entries) const;

 private:
  std::vector<double> cost_, col_lb_, col_ub_;
  std::vector<std::string> col_names_;
  std::vector<double> row_lb_, row_ub_;
  std::vector<std::string> row_names_;
  std::vector<std::size_t> row_start_{0};
  std::vector<Entry> entries_;
  double offset_ = 0.0;
};

}  // namespace exsched::mip
