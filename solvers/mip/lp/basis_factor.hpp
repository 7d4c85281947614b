#pragma once
// LU factorisation of the simplex basis B (m x m) with product-form updates.
//
// A fresh factorisation B0 = LU is computed with Eigen's PartialPivLU on the
// dense matrix (small bases) or with SuiteSparse KLU (large sparse bases).
// Each basis change (column at position p replaced by a_q, alpha = B^-1 a_q)
// appends an eta matrix E = I + (alpha - e_p) e_p^T, so that
// B_k = B0 E_1 ... E_k  and  B_k^-1 = E_k^-1 ... E_1^-1 B0^-1
// (the product form of the inverse). The caller refactorises after
// LpOptions::refactor_interval updates or when an update looks unstable.
//
// Rows added to the LP (cuts) with their slacks basic do not need a fresh
// LU: the basis becomes [B_k 0; C -I] = [B0 0; D -I] E_1 ... E_k (the etas
// padded with the identity) with D = C (E_1 ... E_k)^-1, so B0 gets a border
// row d per new row and the etas stay as they are.
#include <cstddef>
#include <memory>
#include <vector>

#include "exsched/mip/lp_model.hpp"
#include "exsched/mip/lp_solver.hpp"

namespace exsched::mip::detail {

/// One basis column in sparse form (row index, value).
using SparseColumn = std::vector<Entry>;

class BasisFactor {
 public:
  BasisFactor();
  ~BasisFactor();
  BasisFactor(BasisFactor&&) noexcept;
  BasisFactor& operator=(BasisFactor&&) noexcept;

  /// Factorises the m x m matrix whose columns are `cols`. Returns false when
  /// the matrix is numerically singular (nothing usable is kept then).
  bool factor(int m, const std::vector<SparseColumn>& cols, FactorKind kind, int dense_limit);

  /// x := B^-1 x, x dense of size m.
  void ftran(std::vector<double>& x) const;
  /// x := B^-T x.
  void btran(std::vector<double>& x) const;
  /// Records the replacement of the column at position p; alpha = B^-1 a_q
  /// (before the change). Returns false when |alpha[p]| is too small to trust.
  bool update(int p, const std::vector<double>& alpha);

  /// Rows added to the LP with their slacks basic in new last positions:
  /// `coeffs[i]` holds new row i's coefficients on the basic variables, by
  /// basis position (< size() at its turn; the other new rows' slacks have
  /// none). The factorisation grows by a border instead of being computed
  /// again (see the .cpp); size() grows by coeffs.size().
  void add_border_rows(const std::vector<SparseColumn>& coeffs);
  int size() const { return m_; }
  int num_border_rows() const { return static_cast<int>(border_.size()); }

  int num_updates() const { return static_cast<int>(etas_.size()); }
  /// Nonzeros stored in the eta file, to trigger early refactorisation.
  std::size_t eta_nonzeros() const { return eta_entries_.size() + etas_.size(); }
  bool is_sparse() const { return sparse_ != nullptr; }
  /// The base is -I (the all-slack basis in natural order, FactorKind::automatic):
  /// no LU, base solves negate.
  bool is_slack_identity() const { return neg_identity_; }

 private:
  struct Eta {
    int p;
    double pivot;
    std::size_t begin, end;  // its (i, alpha_i), i != p, in eta_entries_
  };
  struct Dense;
  struct Sparse;
  struct Border {
    std::size_t begin, end;  // its d (position, value) in border_entries_
  };
  // Base solves on the first m0_ entries, then the border rows (positions
  // m0_, m0_ + 1, ... in order).
  void base_ftran(std::vector<double>& x) const;
  void base_btran(std::vector<double>& x) const;
  // x := E_1^-T ... E_k^-T x (the etas, last first).
  void eta_btran(std::vector<double>& x) const;
  int m_ = 0;   // current dimension
  int m0_ = 0;  // dimension of the LU
  std::vector<Border> border_;
  std::vector<Entry> border_entries_;
  std::unique_ptr<Dense> dense_;
  std::unique_ptr<Sparse> sparse_;
  bool neg_identity_ = false;
  std::vector<Eta> etas_;
  std::vector<Entry> eta_entries_;  // one pool for every eta (no allocation per update)
};

/// Picks a nonsingular basis among `candidates` (column vectors of the full
/// matrix [A -I], m rows): returns the positions in `candidates` kept, and the
/// rows whose slack completes the basis. Peels the column and row singletons
/// off first (triangular parts) and uses a dense full-pivoting LU on the
/// kernel left; returns false when that kernel has more than `max_rows` rows.
bool select_independent(int m, const std::vector<SparseColumn>& candidates, int max_rows,
                        std::vector<int>& kept, std::vector<int>& slack_rows);

}  // namespace exsched::mip::detail
