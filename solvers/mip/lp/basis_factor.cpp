#include "lp/basis_factor.hpp"

#include <klu.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace exsched::mip::detail {

namespace {
// A factor whose smallest pivot is below this fraction of its largest is
// treated as singular: the solves would lose every significant digit.
constexpr double kSingularRatio = 1e-11;
// Eta entries smaller than this are dropped (they only carry round-off).
constexpr double kEtaDrop = 1e-14;
// An update whose pivot is smaller than this is refused; the caller refactorises.
constexpr double kMinUpdatePivot = 1e-11;
}  // namespace

struct BasisFactor::Dense {
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  mutable Eigen::VectorXd tmp;
};

struct BasisFactor::Sparse {
  mutable klu_common common{};
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
  ~Sparse() {
    if (numeric) klu_free_numeric(&numeric, &common);
    if (symbolic) klu_free_symbolic(&symbolic, &common);
  }
};

BasisFactor::BasisFactor() = default;
BasisFactor::~BasisFactor() = default;
BasisFactor::BasisFactor(BasisFactor&&) noexcept = default;
BasisFactor& BasisFactor::operator=(BasisFactor&&) noexcept = default;

bool BasisFactor::factor(int m, const std::vector<SparseColumn>& cols, FactorKind kind,
                         int dense_limit) {
  m_ = m;
  m0_ = m;
  border_.clear();
  border_entries_.clear();
  etas_.clear();
  eta_entries_.clear();
  dense_.reset();
  sparse_.reset();
  neg_identity_ = false;
  if (m == 0) return true;
  if (kind == FactorKind::automatic) {
    // The slack basis (-I in natural order), where every LP starts: nothing
    // to factorise, and the solves until the next refactorisation are the
    // eta file alone.
    bool identity = true;
    for (int j = 0; j < m && identity; ++j) {
      const SparseColumn& c = cols[static_cast<std::size_t>(j)];
      identity = c.size() == 1 && c[0].index == j && c[0].value == -1.0;
    }
    if (identity) {
      neg_identity_ = true;
      return true;
    }
  }
  const bool use_dense = kind == FactorKind::dense || (kind == FactorKind::automatic && m < dense_limit);
  if (use_dense) {
    auto d = std::make_unique<Dense>();
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(m, m);
    for (int j = 0; j < m; ++j)
      for (const Entry& e : cols[static_cast<std::size_t>(j)]) b(e.index, j) += e.value;
    d->lu.compute(b);
    const auto diag = d->lu.matrixLU().diagonal().cwiseAbs();
    if (!(diag.minCoeff() > kSingularRatio * std::max(1.0, diag.maxCoeff()))) return false;
    d->tmp.resize(m);
    dense_ = std::move(d);
    return true;
  }
  auto s = std::make_unique<Sparse>();
  klu_defaults(&s->common);
  std::vector<int> ap(static_cast<std::size_t>(m) + 1, 0);
  std::vector<int> ai;
  std::vector<double> ax;
  for (int j = 0; j < m; ++j) {
    // KLU wants sorted, duplicate-free row indices per column.
    SparseColumn c = cols[static_cast<std::size_t>(j)];
    std::sort(c.begin(), c.end(), [](const Entry& a, const Entry& b) { return a.index < b.index; });
    for (const Entry& e : c) {
      if (!ai.empty() && static_cast<int>(ai.size()) > ap[static_cast<std::size_t>(j)] &&
          ai.back() == e.index) {
        ax.back() += e.value;
      } else {
        ai.push_back(e.index);
        ax.push_back(e.value);
      }
    }
    ap[static_cast<std::size_t>(j) + 1] = static_cast<int>(ai.size());
  }
  s->symbolic = klu_analyze(m, ap.data(), ai.data(), &s->common);
  if (!s->symbolic) return false;
  s->numeric = klu_factor(ap.data(), ai.data(), ax.data(), s->symbolic, &s->common);
  if (!s->numeric || s->common.status != KLU_OK) return false;
  if (klu_rcond(s->symbolic, s->numeric, &s->common) != 1 || !(s->common.rcond > kSingularRatio))
    return false;
  sparse_ = std::move(s);
  return true;
}

void BasisFactor::base_ftran(std::vector<double>& x) const {
  // [B0 0; D -I] z = x: z1 = B0^-1 x1, then z_b = d_b^T z - x_b row by row.
  if (neg_identity_) {
    for (int i = 0; i < m0_; ++i) x[static_cast<std::size_t>(i)] = -x[static_cast<std::size_t>(i)];
  } else if (m0_ > 0) {
    if (dense_) {
      Eigen::Map<Eigen::VectorXd> v(x.data(), m0_);
      dense_->tmp = dense_->lu.solve(v);
      v = dense_->tmp;
    } else {
      klu_solve(sparse_->symbolic, sparse_->numeric, m0_, 1, x.data(), &sparse_->common);
    }
  }
  const Entry* pool = border_entries_.data();
  for (std::size_t b = 0; b < border_.size(); ++b) {
    double s = -x[static_cast<std::size_t>(m0_) + b];
    for (const Entry* a = pool + border_[b].begin; a != pool + border_[b].end; ++a) s += a->value * x[static_cast<std::size_t>(a->index)];
    x[static_cast<std::size_t>(m0_) + b] = s;
  }
}

void BasisFactor::base_btran(std::vector<double>& x) const {
  // [B0^T D^T; 0 -I] y = x: the border rows last to first (y_b = -x_b, and
  // x loses d_b y_b), then y1 = B0^-T x1.
  const Entry* pool = border_entries_.data();
  for (std::size_t b = border_.size(); b-- > 0;) {
    const double y = -x[static_cast<std::size_t>(m0_) + b];
    x[static_cast<std::size_t>(m0_) + b] = y;
    if (y == 0.0) continue;
    for (const Entry* a = pool + border_[b].begin; a != pool + border_[b].end; ++a) x[static_cast<std::size_t>(a->index)] -= a->value * y;
  }
  if (neg_identity_) {
    for (int i = 0; i < m0_; ++i) x[static_cast<std::size_t>(i)] = -x[static_cast<std::size_t>(i)];
  } else if (m0_ > 0) {
    if (dense_) {
      Eigen::Map<Eigen::VectorXd> v(x.data(), m0_);
      dense_->tmp = dense_->lu.transpose().solve(v);
      v = dense_->tmp;
    } else {
      klu_tsolve(sparse_->symbolic, sparse_->numeric, m0_, 1, x.data(), &sparse_->common);
    }
  }
}

void BasisFactor::add_border_rows(const std::vector<SparseColumn>& coeffs) {
  std::vector<double> d;
  for (const SparseColumn& c : coeffs) {
    // d = E_1^-T ... E_k^-T c: the eta half of a btran.
    d.assign(static_cast<std::size_t>(m_), 0.0);
    for (const Entry& e : c) d[static_cast<std::size_t>(e.index)] += e.value;
    eta_btran(d);
    const std::size_t begin = border_entries_.size();
    for (int i = 0; i < m_; ++i)
      if (std::abs(d[static_cast<std::size_t>(i)]) > kEtaDrop) border_entries_.push_back({i, d[static_cast<std::size_t>(i)]});
    border_.push_back({begin, border_entries_.size()});
    ++m_;
  }
}

void BasisFactor::ftran(std::vector<double>& x) const {
  if (m_ == 0) return;
  base_ftran(x);
  const Entry* pool = eta_entries_.data();
  for (const Eta& e : etas_) {
    const auto p = static_cast<std::size_t>(e.p);
    const double xp = x[p] / e.pivot;
    x[p] = xp;
    if (xp == 0.0) continue;
    for (const Entry* a = pool + e.begin; a != pool + e.end; ++a) x[static_cast<std::size_t>(a->index)] -= a->value * xp;
  }
}

void BasisFactor::eta_btran(std::vector<double>& x) const {
  const Entry* pool = eta_entries_.data();
  for (auto it = etas_.rbegin(); it != etas_.rend(); ++it) {
    const auto p = static_cast<std::size_t>(it->p);
    double s = x[p];
    for (const Entry* a = pool + it->begin; a != pool + it->end; ++a) s -= a->value * x[static_cast<std::size_t>(a->index)];
    x[p] = s / it->pivot;
  }
}

void BasisFactor::btran(std::vector<double>& x) const {
  if (m_ == 0) return;
  eta_btran(x);
  base_btran(x);
}

bool BasisFactor::update(int p, const std::vector<double>& alpha) {
  const double pivot = alpha[static_cast<std::size_t>(p)];
  if (!(std::abs(pivot) > kMinUpdatePivot)) return false;
  const std::size_t begin = eta_entries_.size();
  for (int i = 0; i < m_; ++i) {
    const double a = alpha[static_cast<std::size_t>(i)];
    if (i != p && std::abs(a) > kEtaDrop) eta_entries_.push_back({i, a});
  }
  etas_.push_back({p, pivot, begin, eta_entries_.size()});
  return true;
}

bool select_independent(int m, const std::vector<SparseColumn>& candidates, int max_rows,
                        std::vector<int>& kept, std::vector<int>& slack_rows) {
  kept.clear();
  slack_rows.clear();
  const int k = static_cast<int>(candidates.size());
  // The columns with duplicate entries summed, and the largest magnitude.
  std::vector<SparseColumn> cols(static_cast<std::size_t>(k));
  double amax = 0.0;
  for (int j = 0; j < k; ++j) {
    SparseColumn c = candidates[static_cast<std::size_t>(j)];
    std::sort(c.begin(), c.end(), [](const Entry& a, const Entry& b) { return a.index < b.index; });
    SparseColumn& out = cols[static_cast<std::size_t>(j)];
    for (const Entry& e : c) {
      if (!out.empty() && out.back().index == e.index) out.back().value += e.value;
      else out.push_back(e);
    }
    for (const Entry& e : out) amax = std::max(amax, std::abs(e.value));
  }
  // Entries at most this are zeros here (FullPivLU's relative threshold).
  const double zero = 1e-9 * amax;
  // A singleton is pivoted on only when it is not small beside the rest of
  // its column (row); otherwise it is left to the dense kernel.
  constexpr double kSingletonShare = 1e-2;
  const auto mu = static_cast<std::size_t>(m);
  std::vector<std::vector<std::pair<int, double>>> rows(mu);  // (column, value)
  std::vector<double> col_max(static_cast<std::size_t>(k), 0.0), row_max(mu, 0.0);
  std::vector<int> col_count(static_cast<std::size_t>(k), 0), row_count(mu, 0);
  for (int j = 0; j < k; ++j)
    for (const Entry& e : cols[static_cast<std::size_t>(j)]) {
      if (std::abs(e.value) <= zero) continue;
      const auto i = static_cast<std::size_t>(e.index);
      rows[i].push_back({j, e.value});
      ++col_count[static_cast<std::size_t>(j)];
      ++row_count[i];
      col_max[static_cast<std::size_t>(j)] = std::max(col_max[static_cast<std::size_t>(j)], std::abs(e.value));
      row_max[i] = std::max(row_max[i], std::abs(e.value));
    }
  // Triangular peeling: a column with one entry in the rows left (a column
  // singleton) pivots there and leaves with its row; so does a row with one
  // entry in the columns left (a row singleton). In the order [column
  // singletons, kernel, row singletons] the matrix is block upper triangular
  // with nonsingular triangular corners, so only the kernel (what is left)
  // needs the dense rank-revealing LU. A column left with no entry lies in
  // the span of the column singletons (its rows all went with them) and is
  // dropped. On network-like bases the kernel is a small part of the basis.
  std::vector<char> col_alive(static_cast<std::size_t>(k), 1), row_alive(mu, 1);
  std::vector<int> col_queue, row_queue;
  for (int j = 0; j < k; ++j)
    if (col_count[static_cast<std::size_t>(j)] <= 1) col_queue.push_back(j);
  for (int i = 0; i < m; ++i)
    if (row_count[static_cast<std::size_t>(i)] == 1) row_queue.push_back(i);
  auto remove_row = [&](int i) {
    row_alive[static_cast<std::size_t>(i)] = 0;
    for (const auto& [c, v] : rows[static_cast<std::size_t>(i)]) {
      const auto cu = static_cast<std::size_t>(c);
      if (!col_alive[cu]) continue;
      if (--col_count[cu] <= 1) col_queue.push_back(c);
    }
  };
  auto remove_col = [&](int j) {
    col_alive[static_cast<std::size_t>(j)] = 0;
    for (const Entry& e : cols[static_cast<std::size_t>(j)]) {
      const auto iu = static_cast<std::size_t>(e.index);
      if (std::abs(e.value) <= zero || !row_alive[iu]) continue;
      if (--row_count[iu] == 1) row_queue.push_back(e.index);
    }
  };
  while (!col_queue.empty() || !row_queue.empty()) {
    if (!col_queue.empty()) {
      const int j = col_queue.back();
      col_queue.pop_back();
      const auto ju = static_cast<std::size_t>(j);
      if (!col_alive[ju] || col_count[ju] > 1) continue;
      if (col_count[ju] == 0) {
        remove_col(j);  // dependent
        continue;
      }
      for (const Entry& e : cols[ju]) {
        const auto iu = static_cast<std::size_t>(e.index);
        if (std::abs(e.value) <= zero || !row_alive[iu]) continue;
        if (std::abs(e.value) >= kSingletonShare * col_max[ju]) {
          kept.push_back(j);
          remove_col(j);
          remove_row(e.index);
        }
        break;
      }
      continue;
    }
    const int i = row_queue.back();
    row_queue.pop_back();
    const auto iu = static_cast<std::size_t>(i);
    if (!row_alive[iu] || row_count[iu] != 1) continue;
    for (const auto& [c, v] : rows[iu]) {
      if (!col_alive[static_cast<std::size_t>(c)]) continue;
      if (std::abs(v) >= kSingletonShare * row_max[iu]) {
        kept.push_back(c);
        remove_col(c);
        remove_row(i);
      }
      break;
    }
  }
  // The kernel: dense full-pivoting LU of the rows and columns left.
  std::vector<int> krows, kcols;
  for (int i = 0; i < m; ++i)
    if (row_alive[static_cast<std::size_t>(i)]) krows.push_back(i);
  for (int j = 0; j < k; ++j)
    if (col_alive[static_cast<std::size_t>(j)]) kcols.push_back(j);
  if (static_cast<int>(krows.size()) > max_rows) {
    kept.clear();
    return false;
  }
  if (!kcols.empty() && !krows.empty()) {
    std::vector<int> local(mu, -1);
    for (std::size_t r = 0; r < krows.size(); ++r) local[static_cast<std::size_t>(krows[r])] = static_cast<int>(r);
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(krows.size()), static_cast<Eigen::Index>(kcols.size()));
    for (std::size_t c = 0; c < kcols.size(); ++c)
      for (const Entry& e : cols[static_cast<std::size_t>(kcols[c])]) {
        const int r = local[static_cast<std::size_t>(e.index)];
        if (r >= 0) b(r, static_cast<Eigen::Index>(c)) = e.value;
      }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(b);
    lu.setThreshold(1e-9);
    const int r = static_cast<int>(lu.rank());
    // P B Q = L U: the first r columns of B Q are independent, and they are
    // nonsingular on the rows that P moves to the first r positions.
    for (int c = 0; c < r; ++c) kept.push_back(kcols[static_cast<std::size_t>(lu.permutationQ().indices()(c))]);
    for (std::size_t q = 0; q < krows.size(); ++q)
      if (lu.permutationP().indices()(static_cast<Eigen::Index>(q)) >= r) slack_rows.push_back(krows[q]);
  } else {
    slack_rows = krows;
  }
  std::sort(kept.begin(), kept.end());
  std::sort(slack_rows.begin(), slack_rows.end());
  return true;
}

}  // namespace exsched::mip::detail
