// Thin wrappers of SuiteSparse: numerical rank by SuiteSparseQR (rank-revealing sparse QR) and
// a positive-definiteness test by CHOLMOD (sparse Cholesky).
#pragma once

#include <vector>

namespace cohesive_disk {

struct Triplet {
  long row, col;
  double value;
};

struct SparseMatrix {
  long rows = 0, cols = 0;
  std::vector<Triplet> entries;    // duplicates are summed
};

// Numerical rank, SuiteSparseQR's default tolerance 20 (m + n) eps max_j |A_j|. A dense row
// makes R dense (QR fill), so factorise the orientation whose dense lines are columns.
long sparse_rank(const SparseMatrix &a);

// Numerical rank from the singular values (dense SVD): the number above
// max(m, n) eps sigma_max. Reliable; O(m n min(m, n)) time, for small matrices.
long dense_rank(const SparseMatrix &a);

// Transposed copy.
SparseMatrix transpose(const SparseMatrix &a);

struct CholeskyCheck {
  bool positive_definite = false;
  long failed_column = -1;       // CHOLMOD's first non-positive pivot (permuted order), or -1
  double min_pivot_ratio = 0;    // min_j L_jj^2 / K_jj over the factorised columns
  long small_pivots = 0;         // pivots with L_jj^2 / K_jj below the tolerance
};

// Symmetric matrix given by its upper triangle (row <= col). Positive definite when CHOLMOD
// factorises it and every pivot satisfies L_jj^2 > pivot_tolerance K_jj (a pivot at round-off
// level means a zero eigenvalue, i.e. a floppy mode).
CholeskyCheck cholesky_check(const SparseMatrix &upper, double pivot_tolerance = 1e-10);

}    // namespace cohesive_disk
