// BasisFactor: dense (Eigen) and sparse (KLU) LU with product-form updates
// solve B x = b and B' y = c after many column replacements; singular bases
// are reported; select_independent() completes a deficient basis.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "lp/basis_factor.hpp"

namespace exsched::mip::detail {
namespace {

std::vector<SparseColumn> random_columns(std::mt19937_64& rng, int m, int count) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<SparseColumn> cols(static_cast<std::size_t>(count));
  for (int j = 0; j < count; ++j) {
    // A strong diagonal-like entry keeps the matrices comfortably nonsingular.
    cols[static_cast<std::size_t>(j)].push_back({j % m, 4.0 + u(rng)});
    for (int i = 0; i < m; ++i)
      if (i != j % m && rng() % 5 == 0) cols[static_cast<std::size_t>(j)].push_back({i, u(rng)});
  }
  return cols;
}

Eigen::MatrixXd dense(int m, const std::vector<SparseColumn>& cols) {
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(m, m);
  for (int j = 0; j < m; ++j)
    for (const Entry& e : cols[static_cast<std::size_t>(j)]) b(e.index, j) += e.value;
  return b;
}

void expect_solves(const BasisFactor& f, const Eigen::MatrixXd& b, std::mt19937_64& rng) {
  const auto m = static_cast<int>(b.rows());
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> rhs(static_cast<std::size_t>(m));
  for (double& v : rhs) v = u(rng);
  std::vector<double> x = rhs, y = rhs;
  f.ftran(x);
  f.btran(y);
  const Eigen::Map<const Eigen::VectorXd> r(rhs.data(), m), xv(x.data(), m), yv(y.data(), m);
  EXPECT_LT((b * xv - r).norm(), 1e-9 * (1.0 + r.norm()));
  EXPECT_LT((b.transpose() * yv - r).norm(), 1e-9 * (1.0 + r.norm()));
}

// Replaces a random column of the basis by a fresh one (alpha = B^-1 a_new,
// then the eta update); false when the pivot is too small to trust.
bool replace_random_column(BasisFactor& f, std::vector<SparseColumn>& cols, int m, std::mt19937_64& rng) {
  auto fresh = random_columns(rng, m, m);
  const int p = static_cast<int>(rng() % static_cast<std::uint64_t>(m));
  SparseColumn a = fresh[static_cast<std::size_t>(p)];
  std::vector<double> alpha(static_cast<std::size_t>(m), 0.0);
  for (const Entry& e : a) alpha[static_cast<std::size_t>(e.index)] += e.value;
  f.ftran(alpha);
  if (!f.update(p, alpha)) return false;
  cols[static_cast<std::size_t>(p)] = a;
  return true;
}

TEST(BasisFactor, DenseAndSparseStayExactThroughThirtyUpdates) {
  for (FactorKind kind : {FactorKind::dense, FactorKind::sparse}) {
    for (int m : {1, 7, 40, 120}) {
      std::mt19937_64 rng(static_cast<std::uint64_t>(m) * 31 + static_cast<std::uint64_t>(kind));
      auto cols = random_columns(rng, m, m);
      BasisFactor f;
      ASSERT_TRUE(f.factor(m, cols, kind, 64));
      EXPECT_EQ(f.is_sparse(), kind == FactorKind::sparse);
      for (int k = 0; k < 30; ++k)
        if (replace_random_column(f, cols, m, rng)) expect_solves(f, dense(m, cols), rng);
      EXPECT_GT(f.num_updates(), 0);
    }
  }
}

// The all-slack basis -I (where every LP starts) needs no LU under
// FactorKind::automatic: its solves are negations plus the eta file, exact
// through updates and a border; any other basis, or an explicit kind, is
// factorised.
TEST(BasisFactor, SlackBasisNeedsNoLuAndStaysExact) {
  for (int m : {1, 5, 40, 300}) {
    std::mt19937_64 rng(9000 + static_cast<std::uint64_t>(m));
    std::vector<SparseColumn> cols(static_cast<std::size_t>(m));
    for (int i = 0; i < m; ++i) cols[static_cast<std::size_t>(i)] = {{i, -1.0}};
    BasisFactor f;
    ASSERT_TRUE(f.factor(m, cols, FactorKind::automatic, 16));
    EXPECT_TRUE(f.is_slack_identity());
    expect_solves(f, dense(m, cols), rng);
    for (int k = 0; k < 20; ++k)
      if (replace_random_column(f, cols, m, rng)) expect_solves(f, dense(m, cols), rng);
    EXPECT_GT(f.num_updates(), 0);
    BasisFactor g;
    ASSERT_TRUE(g.factor(m, cols, FactorKind::automatic, 16));  // no longer -I
    EXPECT_FALSE(g.is_slack_identity());
    expect_solves(g, dense(m, cols), rng);
    std::vector<SparseColumn> slack(static_cast<std::size_t>(m));
    for (int i = 0; i < m; ++i) slack[static_cast<std::size_t>(i)] = {{i, -1.0}};
    ASSERT_TRUE(g.factor(m, slack, FactorKind::sparse, 16));
    EXPECT_FALSE(g.is_slack_identity());
    EXPECT_TRUE(g.is_sparse());
    // A border on the identity: [-I 0; D -I].
    BasisFactor h;
    ASSERT_TRUE(h.factor(m, slack, FactorKind::automatic, 16));
    SparseColumn d;
    for (int i = 0; i < m; ++i)
      if (rng() % 3 == 0) d.push_back({i, 0.5 + static_cast<double>(i % 4)});
    h.add_border_rows({d});
    std::vector<SparseColumn> grown = slack;
    for (const Entry& e : d) grown[static_cast<std::size_t>(e.index)].push_back({m, e.value});
    grown.push_back({{m, -1.0}});
    expect_solves(h, dense(m + 1, grown), rng);
  }
}

// Rows added with their slacks basic (what cut rounds do): the factor grows
// a border instead of a fresh LU, and stays exact for the grown basis
// [B 0; C -I] through further column replacements and further borders.
TEST(BasisFactor, BorderRowsInterleavedWithUpdatesStayExact) {
  for (FactorKind kind : {FactorKind::dense, FactorKind::sparse}) {
    for (int m0 : {1, 6, 30, 80}) {
      std::mt19937_64 rng(static_cast<std::uint64_t>(m0) * 17 + static_cast<std::uint64_t>(kind));
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      int m = m0;
      auto cols = random_columns(rng, m, m);
      BasisFactor f;
      ASSERT_TRUE(f.factor(m, cols, kind, 64));
      for (int round = 0; round < 6; ++round) {
        // A few column replacements...
        for (int k = 0; k < 5; ++k) replace_random_column(f, cols, m, rng);
        // ...then 1-3 new rows: a coefficient on some basic columns, and the
        // new slack -e_i basic in the new last position.
        const int add = 1 + static_cast<int>(rng() % 3);
        std::vector<SparseColumn> coeffs(static_cast<std::size_t>(add));
        for (int r = 0; r < add; ++r) {
          for (int p = 0; p < m; ++p)
            if (rng() % 3 == 0) {
              const double v = u(rng);
              coeffs[static_cast<std::size_t>(r)].push_back({p, v});
              cols[static_cast<std::size_t>(p)].push_back({m + r, v});
            }
        }
        for (int r = 0; r < add; ++r) cols.push_back({{m + r, -1.0}});
        f.add_border_rows(coeffs);
        m += add;
        ASSERT_EQ(f.size(), m);
        expect_solves(f, dense(m, cols), rng);
      }
      EXPECT_GT(f.num_border_rows(), 5);
      EXPECT_GT(f.num_updates(), 0);
    }
  }
}

TEST(BasisFactor, SingularBasisIsReportedAndRepaired) {
  const int m = 6;
  std::mt19937_64 rng(5);
  auto cols = random_columns(rng, m, m);
  cols[4] = cols[1];  // two equal columns
  for (FactorKind kind : {FactorKind::dense, FactorKind::sparse}) {
    BasisFactor f;
    EXPECT_FALSE(f.factor(m, cols, kind, 64));
  }
  std::vector<int> kept, slack_rows;
  ASSERT_TRUE(select_independent(m, cols, 100, kept, slack_rows));
  EXPECT_EQ(kept.size() + slack_rows.size(), static_cast<std::size_t>(m));
  EXPECT_EQ(kept.size(), 5u);
  // The kept columns with the slacks (-e_i) of the other rows: nonsingular.
  std::vector<SparseColumn> repaired;
  for (int p : kept) repaired.push_back(cols[static_cast<std::size_t>(p)]);
  for (int r : slack_rows) repaired.push_back({{r, -1.0}});
  BasisFactor f;
  EXPECT_TRUE(f.factor(m, repaired, FactorKind::dense, 64));
  // The size limit applies to the kernel left after the triangular peeling:
  // a dense matrix is all kernel.
  std::vector<SparseColumn> full(static_cast<std::size_t>(m));
  std::uniform_real_distribution<double> u(1.0, 2.0);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) full[static_cast<std::size_t>(j)].push_back({i, u(rng)});
  EXPECT_FALSE(select_independent(m, full, 3, kept, slack_rows));
  EXPECT_TRUE(select_independent(m, full, 6, kept, slack_rows));
}

// Sparse candidate sets with planted dependencies (repeated columns, sums of
// two, empty and tiny columns, more or fewer candidates than rows): the kept
// columns are as many as the rank of all candidates (a maximal independent
// set), and with the slacks of the other rows they make a nonsingular basis.
TEST(BasisFactor, RepairKeepsAMaximalIndependentSet) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int peeled_small_kernel = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int m = 4 + static_cast<int>(rng() % 37);
    const int k = std::max(1, m - 4 + static_cast<int>(rng() % 9));
    std::vector<SparseColumn> cols;
    for (int j = 0; j < k; ++j) {
      SparseColumn c;
      const int kind = static_cast<int>(rng() % 10);
      if (kind == 0 && cols.size() >= 1) {
        c = cols[rng() % cols.size()];  // a repeated column
      } else if (kind == 1 && cols.size() >= 2) {
        const auto& a = cols[rng() % cols.size()];
        const auto& b = cols[rng() % cols.size()];
        c = a;
        for (const Entry& e : b) c.push_back({e.index, 0.5 * e.value});  // duplicates summed
      } else if (kind == 2) {
        if (rng() % 2) c.push_back({static_cast<int>(rng() % m), 1e-14});  // numerically empty
      } else if (kind == 3) {
        c.push_back({static_cast<int>(rng() % m), -1.0});  // a slack
      } else {
        const int nnz = 1 + static_cast<int>(rng() % 3);
        for (int t = 0; t < nnz; ++t) c.push_back({static_cast<int>(rng() % m), u(rng) + (u(rng) > 0 ? 1.0 : -1.0)});
      }
      cols.push_back(std::move(c));
    }
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(m, k);
    for (int j = 0; j < k; ++j)
      for (const Entry& e : cols[static_cast<std::size_t>(j)]) b(e.index, j) += e.value;
    Eigen::FullPivLU<Eigen::MatrixXd> lu(b);
    lu.setThreshold(1e-9);
    std::vector<int> kept, slack_rows;
    ASSERT_TRUE(select_independent(m, cols, m, kept, slack_rows)) << "trial " << trial;
    EXPECT_EQ(static_cast<int>(kept.size()), static_cast<int>(lu.rank())) << "trial " << trial;
    ASSERT_EQ(kept.size() + slack_rows.size(), static_cast<std::size_t>(m)) << "trial " << trial;
    std::vector<SparseColumn> basis;
    for (int p : kept) basis.push_back(cols[static_cast<std::size_t>(p)]);
    for (int r : slack_rows) basis.push_back({{r, -1.0}});
    BasisFactor f;
    EXPECT_TRUE(f.factor(m, basis, FactorKind::dense, 64)) << "trial " << trial;
    std::vector<int> kept2, slack2;
    if (select_independent(m, cols, 2, kept2, slack2)) {
      ++peeled_small_kernel;
      EXPECT_EQ(kept2, kept);
    }
  }
  EXPECT_GE(peeled_small_kernel, 10);  // the peeling leaves a kernel of <= 2 rows on some of them (25 of 300)
}

}  // namespace
}  // namespace exsched::mip::detail
