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
  if (m > max_rows) return false;
  const int k = static_cast<int>(candidates.size());
  if (k == 0) {
    for (int i = 0; i < m; ++i) slack_rows.push_back(i);
    return true;
  }
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(m, k);
  for (int j = 0; j < k; ++j)
    for (const Entry& e : candidates[static_cast<std::size_t>(j)]) b(e.index, j) += e.value;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(b);
  lu.setThreshold(1e-9);
  const int r = static_cast<int>(lu.rank());
  // P B Q = L U: the first r columns of B Q are independent, and they are
  // nonsingular on the rows that P moves to the first r positions.
  for (int j = 0; j < r; ++j) kept.push_back(lu.permutationQ().indices()(j));
  for (int i = 0; i < m; ++i)
    if (lu.permutationP().indices()(i) >= r) slack_rows.push_back(i);
  return true;
}

}  // namespace exsched::mip::detail
