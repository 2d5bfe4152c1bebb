// Sparse LDL^T factorisation of a symmetric matrix (CHOLMOD, simplicial, fill-reducing order),
// for the elastic moduli and the vibrational modes: solves, the inertia (Sylvester's law: the
// number of negative pivots is the number of negative eigenvalues) and, on request, the removal
// of the zero pivots of a singular matrix.
//
// A zero pivot |D_j| < tolerance K_jj means that column j is, in the elimination order, a linear
// combination of the columns before it: the matrix has a null vector with a non-zero component
// there. Fixing those unknowns at zero ("pinning") leaves a non-singular matrix whose solution
// solves the full system K x = b whenever b is in the range of K (the null vectors restricted
// to the pinned unknowns form an invertible block). The caller checks the full residual.
#pragma once

#include <memory>
#include <vector>

#include "sparse_linear_algebra.h"

namespace cohesive_disk {

struct LdltOptions {
  double zero_pivot_tolerance = 1e-10;    // |D_j| / K_jj below it: a zero pivot
  bool pin_zero_pivots = false;           // remove the zero pivots and factorise again
  int max_rounds = 8;                     // of removal and refactorisation
};

class LdltFactorization {
 public:
  // `upper`: the upper triangle (row <= col) of a symmetric matrix, duplicates summed.
  LdltFactorization(const SparseMatrix &upper, const LdltOptions &options = {});
  ~LdltFactorization();
  LdltFactorization(const LdltFactorization &) = delete;
  LdltFactorization &operator=(const LdltFactorization &) = delete;

  long size() const { return n_; }
  const std::vector<long> &pinned() const { return pinned_; }    // sorted original indices
  long zero_pivots() const { return zero_pivots_; }    // in the last factorisation (0 if pinned)
  long negative_pivots() const { return negative_pivots_; }
  double rcond() const { return rcond_; }    // min |D_j| / max |D_j| of the factorised matrix
  // x with K x = b on the unpinned unknowns and x = 0 on the pinned ones.
  std::vector<double> solve(const std::vector<double> &b) const;
  // y = K x with the full matrix given to the constructor.
  std::vector<double> multiply(const std::vector<double> &x) const;

 private:
  struct Cholmod;
  std::unique_ptr<Cholmod> cm_;
  SparseMatrix upper_;
  long n_ = 0;
  std::vector<long> pinned_, kept_;    // kept_[new index] = original index
  long zero_pivots_ = 0, negative_pivots_ = 0;
  double rcond_ = 0.0;
};

}    // namespace cohesive_disk
