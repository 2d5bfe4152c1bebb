#include "sparse_linear_algebra.h"

#include <Eigen/Dense>
#include <SuiteSparseQR.hpp>
#include <cholmod.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace cohesive_disk {

namespace {

class Cholmod {
 public:
  Cholmod() { cholmod_l_start(&common); }
  ~Cholmod() { cholmod_l_finish(&common); }
  Cholmod(const Cholmod &) = delete;
  Cholmod &operator=(const Cholmod &) = delete;
  cholmod_common common;
};

cholmod_sparse *to_cholmod(const SparseMatrix &a, int stype, cholmod_common *cc)
{
  cholmod_triplet *t = cholmod_l_allocate_triplet(
      a.rows, a.cols, std::max<size_t>(1, a.entries.size()), stype, CHOLMOD_REAL, cc);
  if (!t) throw std::runtime_error("CHOLMOD: out of memory allocating a triplet matrix");
  auto *ti = static_cast<SuiteSparse_long *>(t->i);
  auto *tj = static_cast<SuiteSparse_long *>(t->j);
  auto *tx = static_cast<double *>(t->x);
  for (std::size_t k = 0; k < a.entries.size(); ++k) {
    ti[k] = a.entries[k].row;
    tj[k] = a.entries[k].col;
    tx[k] = a.entries[k].value;
  }
  t->nnz = a.entries.size();
  cholmod_sparse *s = cholmod_l_triplet_to_sparse(t, t->nnz, cc);
  cholmod_l_free_triplet(&t, cc);
  if (!s) throw std::runtime_error("CHOLMOD: cannot build a sparse matrix");
  return s;
}

}    // namespace

SparseMatrix transpose(const SparseMatrix &a)
{
  SparseMatrix t{a.cols, a.rows, a.entries};
  for (Triplet &e : t.entries)
    std::swap(e.row, e.col);
  return t;
}

long sparse_rank(const SparseMatrix &a)
{
  if (a.rows == 0 || a.cols == 0 || a.entries.empty()) return 0;
  Cholmod cm;
  cholmod_sparse *s = to_cholmod(a, 0, &cm.common);
  cholmod_sparse *r = nullptr;
  SuiteSparse_long *e = nullptr;
  const SuiteSparse_long rank =
      SuiteSparseQR<double>(SPQR_ORDERING_DEFAULT, SPQR_DEFAULT_TOL, 0, s, &r, &e, &cm.common);
  cholmod_l_free_sparse(&r, &cm.common);
  if (e) cholmod_l_free(a.cols, sizeof(SuiteSparse_long), e, &cm.common);
  cholmod_l_free_sparse(&s, &cm.common);
  if (rank < 0)
    throw std::runtime_error("SuiteSparseQR failed (status " + std::to_string(cm.common.status) +
                             ")");
  return rank;
}

long dense_rank(const SparseMatrix &a)
{
  if (a.rows == 0 || a.cols == 0) return 0;
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(a.rows, a.cols);
  for (const Triplet &t : a.entries)
    dense(t.row, t.col) += t.value;
  const Eigen::VectorXd sigma = Eigen::BDCSVD<Eigen::MatrixXd>(dense).singularValues();
  const double tol =
      sigma.size() ? sigma[0] * std::max(a.rows, a.cols) * std::numeric_limits<double>::epsilon()
                   : 0.0;
  return (sigma.array() > tol).count();
}

CholeskyCheck cholesky_check(const SparseMatrix &upper, double pivot_tolerance)
{
  CholeskyCheck out;
  if (upper.rows == 0) {
    out.positive_definite = true;
    out.min_pivot_ratio = 1.0;
    return out;
  }
  Cholmod cm;
  cm.common.supernodal = CHOLMOD_SIMPLICIAL;
  cm.common.final_ll = 1;
  cm.common.quick_return_if_not_posdef = 1;
  cm.common.print = 0;
  cm.common.error_handler = nullptr;
  cholmod_sparse *k = to_cholmod(upper, 1, &cm.common);
  cholmod_factor *l = cholmod_l_analyze(k, &cm.common);
  if (!l) {
    cholmod_l_free_sparse(&k, &cm.common);
    throw std::runtime_error("CHOLMOD analyze failed");
  }
  cholmod_l_factorize(k, l, &cm.common);
  const bool not_posdef = cm.common.status == CHOLMOD_NOT_POSDEF;
  if (cm.common.status < 0) {
    cholmod_l_free_factor(&l, &cm.common);
    cholmod_l_free_sparse(&k, &cm.common);
    throw std::runtime_error("CHOLMOD factorize failed (status " +
                             std::to_string(cm.common.status) + ")");
  }
  // Diagonal of K in CHOLMOD's column order.
  std::vector<double> diag(upper.rows, 0.0);
  for (const Triplet &t : upper.entries)
    if (t.row == t.col) diag[t.row] += t.value;
  const long factored = not_posdef ? static_cast<long>(l->minor) : upper.rows;
  const auto *lp = static_cast<const SuiteSparse_long *>(l->p);
  const auto *lx = static_cast<const double *>(l->x);
  const auto *perm = static_cast<const SuiteSparse_long *>(l->Perm);
  out.min_pivot_ratio = std::numeric_limits<double>::infinity();
  if (l->is_ll && !l->is_super) {
    for (long j = 0; j < factored; ++j) {
      const double kjj = diag[perm ? perm[j] : j];
      const double ljj = lx[lp[j]];
      const double ratio = kjj > 0.0 ? ljj * ljj / kjj : 0.0;
      out.min_pivot_ratio = std::min(out.min_pivot_ratio, ratio);
      if (ratio < pivot_tolerance) ++out.small_pivots;
    }
  }
  if (not_posdef) {
    out.failed_column = factored;
    out.min_pivot_ratio = std::min(out.min_pivot_ratio, 0.0);
  }
  out.positive_definite = !not_posdef && out.small_pivots == 0;
  cholmod_l_free_factor(&l, &cm.common);
  cholmod_l_free_sparse(&k, &cm.common);
  return out;
}

}    // namespace cohesive_disk
