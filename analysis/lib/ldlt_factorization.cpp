#include "ldlt_factorization.h"

#include <cholmod.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace cohesive_disk {

struct LdltFactorization::Cholmod {
  Cholmod()
  {
    cholmod_l_start(&common);
    common.supernodal = CHOLMOD_SIMPLICIAL;    // simplicial LDL^T: D on the diagonal of L
    common.final_ll = 0;
    common.print = 0;
    common.error_handler = nullptr;
  }
  ~Cholmod()
  {
    release();
    cholmod_l_finish(&common);
  }
  void release()
  {
    if (factor) cholmod_l_free_factor(&factor, &common);
    if (matrix) cholmod_l_free_sparse(&matrix, &common);
  }
  cholmod_common common;
  cholmod_factor *factor = nullptr;
  cholmod_sparse *matrix = nullptr;
};

namespace {

// Upper triangle restricted to the kept unknowns (column[c] = new index or -1).
cholmod_sparse *reduced_matrix(const SparseMatrix &upper, const std::vector<long> &column, long n,
                               cholmod_common *cc)
{
  cholmod_triplet *t = cholmod_l_allocate_triplet(
      n, n, std::max<std::size_t>(1, upper.entries.size()), 1, CHOLMOD_REAL, cc);
  if (!t) throw std::runtime_error("CHOLMOD: out of memory allocating a triplet matrix");
  auto *ti = static_cast<SuiteSparse_long *>(t->i);
  auto *tj = static_cast<SuiteSparse_long *>(t->j);
  auto *tx = static_cast<double *>(t->x);
  std::size_t nnz = 0;
  for (const Triplet &e : upper.entries) {
    const long r = column[e.row], c = column[e.col];
    if (r < 0 || c < 0) continue;
    ti[nnz] = std::min(r, c);
    tj[nnz] = std::max(r, c);
    tx[nnz] = e.value;
    ++nnz;
  }
  t->nnz = nnz;
  cholmod_sparse *s = cholmod_l_triplet_to_sparse(t, nnz, cc);
  cholmod_l_free_triplet(&t, cc);
  if (!s) throw std::runtime_error("CHOLMOD: cannot build a sparse matrix");
  return s;
}

}    // namespace

LdltFactorization::LdltFactorization(const SparseMatrix &upper, const LdltOptions &opt) :
    cm_(std::make_unique<Cholmod>()), upper_(upper), n_(upper.rows)
{
  if (upper.rows != upper.cols) throw std::invalid_argument("LDL^T of a non-square matrix");
  std::vector<double> diag(n_, 0.0);
  for (const Triplet &e : upper.entries)
    if (e.row == e.col) diag[e.row] += e.value;
  // Unknowns that no entry touches (a disk's rotation with distant pairs only, say) are pinned
  // at once: each would stop a factorisation.
  std::vector<char> touched(n_, 0);
  for (const Triplet &e : upper.entries)
    if (e.value != 0.0) touched[e.row] = touched[e.col] = 1;
  for (long c = 0; c < n_; ++c)
    if (touched[c] || !opt.pin_zero_pivots)
      kept_.push_back(c);
    else
      pinned_.push_back(c);
  // While looking for zero pivots, CHOLMOD replaces |D_j| < dbound by dbound and goes on
  // instead of stopping at the first exact zero (common where a disk has a single pair); a
  // dbound at round-off level keeps the columns after it at round-off level too.
  double largest_diagonal = 0.0;
  for (double x : diag)
    largest_diagonal = std::max(largest_diagonal, std::abs(x));
  const double dbound = opt.pin_zero_pivots ? 1e-13 * largest_diagonal : 0.0;
  std::vector<SuiteSparse_long> order;    // elimination order of the previous round (new indices)
  for (int round = 0;; ++round) {
    cm_->release();
    const long n = static_cast<long>(kept_.size());
    zero_pivots_ = negative_pivots_ = 0;
    rcond_ = 1.0;
    if (n == 0) break;
    std::vector<long> column(n_, -1);
    for (long c = 0; c < n; ++c)
      column[kept_[c]] = c;
    cholmod_common *cc = &cm_->common;
    cm_->matrix = reduced_matrix(upper_, column, n, cc);
    cc->dbound = dbound;
    cc->nmethods = 1;
    cc->method[0].ordering = order.empty() ? CHOLMOD_AMD : CHOLMOD_GIVEN;
    cm_->factor =
        cholmod_l_analyze_p(cm_->matrix, order.empty() ? nullptr : order.data(), nullptr, 0, cc);
    if (!cm_->factor) throw std::runtime_error("CHOLMOD analyze failed");
    cholmod_l_factorize(cm_->matrix, cm_->factor, cc);
    if (cc->status < 0)
      throw std::runtime_error("CHOLMOD factorize failed (status " + std::to_string(cc->status) +
                               ")");
    const cholmod_factor *l = cm_->factor;
    // An exactly zero pivot stops CHOLMOD (status NOT_POSDEF, l->minor): the columns after it
    // are not factorised.
    const long factorised = cc->status == CHOLMOD_NOT_POSDEF ? static_cast<long>(l->minor) : n;
    const auto *lp = static_cast<const SuiteSparse_long *>(l->p);
    const auto *lx = static_cast<const double *>(l->x);
    const auto *perm = static_cast<const SuiteSparse_long *>(l->Perm);
    std::vector<long> zero;
    double dmin = std::numeric_limits<double>::infinity(), dmax = 0.0;
    for (long j = 0; j < factorised; ++j) {
      const double d = lx[lp[j]];
      const double scale = std::abs(diag[kept_[perm[j]]]);
      if (!(std::abs(d) > std::max(opt.zero_pivot_tolerance * scale, 1.000001 * dbound))) {
        zero.push_back(perm[j]);
        continue;
      }
      if (d < 0.0) ++negative_pivots_;
      dmin = std::min(dmin, std::abs(d));
      dmax = std::max(dmax, std::abs(d));
    }
    if (factorised < n) zero.push_back(perm[factorised]);
    zero_pivots_ = static_cast<long>(zero.size());
    rcond_ = dmax > 0.0 ? dmin / dmax : 0.0;
    if (factorised < n) rcond_ = 0.0;
    if (zero.empty() || !opt.pin_zero_pivots) break;
    if (round + 1 >= opt.max_rounds)
      throw std::runtime_error("LDL^T: zero pivots still appear after " +
                               std::to_string(opt.max_rounds) + " rounds of pinning");
    // Pin them; keep the elimination order of the others.
    std::vector<char> drop(n, 0);
    for (long c : zero) {
      drop[c] = 1;
      pinned_.push_back(kept_[c]);
    }
    std::vector<long> renumber(n, -1), kept;
    for (long c = 0; c < n; ++c)
      if (!drop[c]) {
        renumber[c] = static_cast<long>(kept.size());
        kept.push_back(kept_[c]);
      }
    order.clear();
    for (long j = 0; j < n; ++j)
      if (!drop[perm[j]]) order.push_back(renumber[perm[j]]);
    kept_ = kept;
  }
  std::sort(pinned_.begin(), pinned_.end());
}

LdltFactorization::~LdltFactorization() = default;

std::vector<double> LdltFactorization::solve(const std::vector<double> &b) const
{
  if (static_cast<long>(b.size()) != n_) throw std::invalid_argument("LDL^T solve: size mismatch");
  std::vector<double> x(n_, 0.0);
  const long n = static_cast<long>(kept_.size());
  if (n == 0) return x;
  if (rcond_ == 0.0) throw std::runtime_error("LDL^T solve with a singular factor");
  cholmod_common *cc = &cm_->common;
  cholmod_dense *rhs = cholmod_l_allocate_dense(n, 1, n, CHOLMOD_REAL, cc);
  auto *r = static_cast<double *>(rhs->x);
  for (long c = 0; c < n; ++c)
    r[c] = b[kept_[c]];
  cholmod_dense *sol = cholmod_l_solve(CHOLMOD_A, cm_->factor, rhs, cc);
  cholmod_l_free_dense(&rhs, cc);
  if (!sol) throw std::runtime_error("CHOLMOD solve failed");
  const auto *s = static_cast<const double *>(sol->x);
  for (long c = 0; c < n; ++c)
    x[kept_[c]] = s[c];
  cholmod_l_free_dense(&sol, cc);
  return x;
}

std::vector<double> LdltFactorization::multiply(const std::vector<double> &x) const
{
  std::vector<double> y(n_, 0.0);
  for (const Triplet &e : upper_.entries) {
    y[e.row] += e.value * x[e.col];
    if (e.row != e.col) y[e.col] += e.value * x[e.row];
  }
  return y;
}

}    // namespace cohesive_disk
