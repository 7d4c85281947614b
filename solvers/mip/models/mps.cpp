#include "exsched/mip/mps.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>
#include <sstream>

namespace exsched::mip {

namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// MPS names may not contain blanks.
std::string clean(const std::string& s) {
  std::string r = s;
  for (char& c : r)
    if (c == ' ' || c == '\t') c = '_';
  return r.empty() ? "_" : r;
}

char row_type(double lb, double ub) {
  if (lb == ub) return 'E';
  if (std::isfinite(lb)) return 'G';  // ranged rows too, with a RANGES entry
  if (std::isfinite(ub)) return 'L';
  return 'N';
}

}  // namespace

void write_mps(const MipModel& model, std::ostream& out) {
  const LpModel& lp = model.lp;
  const int n = lp.num_cols(), m = lp.num_rows();
  out << "* exsched model '" << model.name << "': " << n << " columns (" << model.num_integer()
      << " integer), " << m << " rows\n";
  if (model.objective_scale != 1.0)
    out << "* the reported objective is " << num(model.objective_scale) << " x this (minimised) objective\n";
  out << "NAME " << clean(model.name) << "\nROWS\n N obj\n";
  for (int i = 0; i < m; ++i) out << ' ' << row_type(lp.row_lb(i), lp.row_ub(i)) << ' ' << clean(lp.row_name(i)) << '\n';
  out << "COLUMNS\n";
  std::vector<int> start;
  std::vector<Entry> entries;
  lp.column_copy(start, entries);
  bool in_int = false;
  int markers = 0;
  for (int j = 0; j < n; ++j) {
    const bool is_int = model.integer[static_cast<std::size_t>(j)] != 0;
    if (is_int != in_int) {
      out << " MARKER" << markers++ << " 'MARKER' " << (is_int ? "'INTORG'" : "'INTEND'") << '\n';
      in_int = is_int;
    }
    const std::string name = clean(lp.col_name(j));
    if (lp.cost(j) != 0.0) out << ' ' << name << " obj " << num(lp.cost(j)) << '\n';
    for (int e = start[static_cast<std::size_t>(j)]; e < start[static_cast<std::size_t>(j) + 1]; ++e) {
      const Entry& en = entries[static_cast<std::size_t>(e)];
      out << ' ' << name << ' ' << clean(lp.row_name(en.index)) << ' ' << num(en.value) << '\n';
    }
    // A column without any entry must still be declared.
    if (lp.cost(j) == 0.0 && start[static_cast<std::size_t>(j)] == start[static_cast<std::size_t>(j) + 1])
      out << ' ' << name << " obj 0\n";
  }
  if (in_int) out << " MARKER" << markers++ << " 'MARKER' 'INTEND'\n";
  out << "RHS\n";
  if (lp.offset() != 0.0) out << " RHS obj " << num(-lp.offset()) << '\n';
  for (int i = 0; i < m; ++i) {
    const char t = row_type(lp.row_lb(i), lp.row_ub(i));
    const double rhs = t == 'L' ? lp.row_ub(i) : t == 'N' ? 0.0 : lp.row_lb(i);
    if (rhs != 0.0) out << " RHS " << clean(lp.row_name(i)) << ' ' << num(rhs) << '\n';
  }
  bool ranges = false;
  for (int i = 0; i < m; ++i)
    if (std::isfinite(lp.row_lb(i)) && std::isfinite(lp.row_ub(i)) && lp.row_lb(i) != lp.row_ub(i)) {
      if (!ranges) out << "RANGES\n";
      ranges = true;
      out << " RNG " << clean(lp.row_name(i)) << ' ' << num(lp.row_ub(i) - lp.row_lb(i)) << '\n';
    }
  out << "BOUNDS\n";
  for (int j = 0; j < n; ++j) {
    const std::string name = clean(lp.col_name(j));
    const double lb = lp.col_lb(j), ub = lp.col_ub(j);
    const bool is_int = model.integer[static_cast<std::size_t>(j)] != 0;
    if (lb == ub) {
      out << " FX BND " << name << ' ' << num(lb) << '\n';
      continue;
    }
    if (!std::isfinite(lb) && !std::isfinite(ub)) {
      out << " FR BND " << name << '\n';
      continue;
    }
    if (!std::isfinite(lb)) out << " MI BND " << name << '\n';
    else if (lb != 0.0 || is_int) out << " LO BND " << name << ' ' << num(lb) << '\n';
    if (std::isfinite(ub)) out << " UP BND " << name << ' ' << num(ub) << '\n';
    else if (is_int) out << " PL BND " << name << '\n';
  }
  out << "ENDATA\n";
}

std::string to_mps(const MipModel& model) {
  std::ostringstream os;
  write_mps(model, os);
  return os.str();
}

}  // namespace exsched::mip
