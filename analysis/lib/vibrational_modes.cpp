#include "vibrational_modes.h"

#include <Eigen/Dense>
#include <Spectra/SymEigsShiftSolver.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

#include "ldlt_factorization.h"
#include "stiffness_rows.h"

namespace cohesive_disk {

double participation_ratio(const std::vector<double> &psi, long dofs_per_disk)
{
  const long disks = static_cast<long>(psi.size()) / dofs_per_disk;
  double sum2 = 0.0, sum4 = 0.0;
  for (long d = 0; d < disks; ++d) {
    double w = 0.0;
    for (long c = 0; c < dofs_per_disk; ++c)
      w += psi[dofs_per_disk * d + c] * psi[dofs_per_disk * d + c];
    sum2 += w;
    sum4 += w * w;
  }
  return sum4 > 0.0 ? sum2 * sum2 / (disks * sum4) : 0.0;
}

namespace {

// Mass of every DOF: m for the translations, I / a^2 = m d^2 / (8 a^2) for a dtheta.
std::vector<double> dof_masses(const State &state, long dofs_per_disk, double a)
{
  std::vector<double> mass;
  for (const Disk &disk : state.disks) {
    const double d = 2.0 * disk.radius;
    const double m = state.has_mass ? disk.mass : d * d / (a * a);
    if (!(m > 0.0))
      throw std::invalid_argument("disk " + std::to_string(disk.id) + " has mass " +
                                  std::to_string(m) + " (must be > 0)");
    mass.push_back(m);
    mass.push_back(m);
    if (dofs_per_disk == 3) mass.push_back(m * d * d / (8.0 * a * a));
  }
  return mass;
}

// Upper triangle of K - s M.
SparseMatrix shifted(const SparseMatrix &k, const std::vector<double> &mass, double s)
{
  SparseMatrix out = k;
  for (long c = 0; c < k.rows; ++c)
    out.entries.push_back({c, c, -s * mass[c]});
  return out;
}

// LDL^T of K - s M for the inertia and the shift-invert: only an exactly zero pivot is one (the
// shift keeps the others away from round-off).
std::unique_ptr<LdltFactorization> shifted_factorization(const SparseMatrix &k,
                                                         const std::vector<double> &mass, double s)
{
  LdltOptions exact;
  exact.zero_pivot_tolerance = 0.0;
  auto f = std::make_unique<LdltFactorization>(shifted(k, mass, s), exact);
  if (f->zero_pivots() > 0) {
    std::ostringstream why;
    why << "K - s M is singular at s = " << s << ": change --zero-tolerance";
    throw std::runtime_error(why.str());
  }
  return f;
}

long negative_eigenvalues_below(const SparseMatrix &k, const std::vector<double> &mass, double s)
{
  return shifted_factorization(k, mass, s)->negative_pivots();
}

// Mass-weighted orthonormal basis of the null space of K found by the pinned factorisation: for
// a pinned unknown p, z = e_p - K_rr^-1 K_rp (r: the unknowns kept) solves K z = 0 exactly when
// the pivot was a true zero; each z is checked, |K z| <= tolerance max K_jj |z|.
Eigen::MatrixXd mass_weighted_null_space(const SparseMatrix &k, const std::vector<double> &mass,
                                         double pivot_tolerance, double tolerance)
{
  LdltOptions lopt;
  lopt.zero_pivot_tolerance = pivot_tolerance;
  lopt.pin_zero_pivots = true;
  const LdltFactorization f(k, lopt);
  const long n = k.rows;
  double largest = 0.0;
  for (const Triplet &e : k.entries)
    if (e.row == e.col) largest = std::max(largest, std::abs(e.value));
  std::vector<Eigen::VectorXd> found;
  for (long p : f.pinned()) {
    std::vector<double> unit(n, 0.0);
    unit[p] = 1.0;
    std::vector<double> b = f.multiply(unit);
    for (double &x : b)
      x = -x;
    std::vector<double> z = f.solve(b);
    z[p] = 1.0;
    const std::vector<double> kz = f.multiply(z);
    Eigen::Map<const Eigen::VectorXd> zv(z.data(), n), kzv(kz.data(), n);
    if (kzv.norm() > tolerance * largest * zv.norm()) continue;
    Eigen::VectorXd w(n);
    for (long c = 0; c < n; ++c)
      w[c] = std::sqrt(mass[c]) * z[c];
    found.push_back(w);
  }
  Eigen::MatrixXd w(n, static_cast<long>(found.size()));
  for (std::size_t c = 0; c < found.size(); ++c)
    w.col(c) = found[c];
  if (found.empty()) return w;
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(w);
  return qr.householderQ() * Eigen::MatrixXd::Identity(n, w.cols());
}

// y = P (M^-1/2 K M^-1/2 - sigma)^-1 P x = P M^1/2 (K - sigma M)^-1 M^1/2 P x for Spectra, with P
// the projection out of the null space found beforehand (so that a degenerate zero eigenvalue,
// hard for Lanczos, needs no iterations).
class ShiftInvert {
 public:
  using Scalar = double;
  ShiftInvert(const SparseMatrix &k, const std::vector<double> &mass, const Eigen::MatrixXd &null) :
      k_(k), mass_(mass), null_(null)
  {
    for (double m : mass)
      root_mass_.push_back(std::sqrt(m));
  }
  Eigen::Index rows() const { return k_.rows; }
  Eigen::Index cols() const { return k_.rows; }
  void set_shift(double sigma) { factor_ = shifted_factorization(k_, mass_, sigma); }
  void project(double *v) const
  {
    if (null_.cols() == 0) return;
    Eigen::Map<Eigen::VectorXd> x(v, k_.rows);
    x -= null_ * (null_.transpose() * x);
  }
  void perform_op(const double *x, double *y) const
  {
    std::vector<double> b(x, x + k_.rows);
    project(b.data());
    for (long c = 0; c < k_.rows; ++c)
      b[c] *= root_mass_[c];
    const std::vector<double> s = factor_->solve(b);
    for (long c = 0; c < k_.rows; ++c)
      y[c] = root_mass_[c] * s[c];
    project(y);
  }

 private:
  const SparseMatrix &k_;
  const std::vector<double> &mass_;
  const Eigen::MatrixXd &null_;
  std::vector<double> root_mass_;
  std::unique_ptr<LdltFactorization> factor_;
};

}    // namespace

ModeSpectrum compute_vibrational_modes(const State &state, const ModeOptions &opt)
{
  const auto start = std::chrono::steady_clock::now();
  ModeSpectrum out;
  out.N = static_cast<long>(state.disks.size());
  out.mass_source = state.has_mass ? "dump" : "d^2/a^2";
  long dpd = 0;
  const std::vector<StiffnessRows> rows = stiffness_rows(state, opt.rigidity, opt.prestress, &dpd);
  out.dofs_per_disk = dpd;
  out.dofs = dpd * out.N;
  const long n = out.dofs;
  long kept = 0;
  const std::vector<long> column = kept_columns(n, {}, &kept);
  const SparseMatrix k = upper_stiffness(rows, column, kept);
  const std::vector<double> mass = dof_masses(state, dpd, opt.rigidity.length_unit);

  std::vector<double> diag(n, 0.0);
  for (const Triplet &e : k.entries)
    if (e.row == e.col) diag[e.row] += e.value;
  for (long c = 0; c < n; ++c)
    out.scale = std::max(out.scale, std::abs(diag[c]) / mass[c]);
  if (!(out.scale > 0.0)) throw std::runtime_error("the stiffness matrix is zero");
  const double delta = opt.zero_tolerance * out.scale;
  out.zero_threshold = delta;
  const long below_minus = negative_eigenvalues_below(k, mass, -delta);
  out.negative_modes_inertia = below_minus;
  out.zero_modes_inertia = negative_eigenvalues_below(k, mass, delta) - below_minus;

  Eigen::VectorXd values;
  Eigen::MatrixXd psi;    // mass-weighted eigenvectors, one per column
  const long wanted = out.zero_modes_inertia + out.negative_modes_inertia + opt.modes;
  if (n <= opt.dense_limit || 2 * wanted >= n) {
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
    for (const Triplet &e : k.entries) {
      const double v = e.value / std::sqrt(mass[e.row] * mass[e.col]);
      a(e.row, e.col) += v;
      if (e.row != e.col) a(e.col, e.row) += v;
    }
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(a);
    if (solver.info() != Eigen::Success) throw std::runtime_error("dense eigensolver failed");
    values = solver.eigenvalues();
    psi = solver.eigenvectors();
    out.method = "dense";
    out.complete = true;
  } else {
    const Eigen::MatrixXd null =
        mass_weighted_null_space(k, mass, opt.pivot_tolerance, opt.zero_tolerance);
    ShiftInvert op(k, mass, null);
    const long nev = std::max(1L, wanted - null.cols());
    const long ncv = std::min(n, std::max(2 * nev + 1, nev + 20));
    Spectra::SymEigsShiftSolver<ShiftInvert> solver(op, nev, ncv, -delta);
    Eigen::VectorXd start_vector = Eigen::VectorXd::Ones(n) + Eigen::VectorXd::Random(n);
    op.project(start_vector.data());
    solver.init(start_vector.data());
    solver.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10);
    if (solver.info() != Spectra::CompInfo::Successful)
      throw std::runtime_error("shift-invert eigensolver did not converge (" +
                               std::to_string(solver.num_iterations()) + " iterations)");
    // the null space first, with omega^2 = 0, then the modes found
    values = Eigen::VectorXd::Zero(null.cols() + nev);
    values.tail(nev) = solver.eigenvalues();
    psi.resize(n, null.cols() + nev);
    psi << null, solver.eigenvectors();
    out.iterations = solver.num_iterations();
    out.method = "shift-invert";
  }
  std::vector<long> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](long p, long q) {
    return values[p] < values[q];
  });
  for (long m : order) {
    out.omega2.push_back(values[m]);
    const Eigen::VectorXd col = psi.col(m);
    out.participation.push_back(
        participation_ratio(std::vector<double>(col.data(), col.data() + n), dpd));
    if (std::abs(values[m]) < delta)
      ++out.zero_modes;
    else if (values[m] < 0.0)
      ++out.negative_modes;
    else if (static_cast<long>(out.vectors.size()) < opt.vectors) {
      std::vector<double> u(n);
      double largest = 0.0;
      for (long c = 0; c < n; ++c)
        u[c] = col[c] / std::sqrt(mass[c]);
      for (long d = 0; d < out.N; ++d)
        largest = std::max(largest, std::hypot(u[dpd * d], u[dpd * d + 1]));
      for (double &x : u)
        x /= largest > 0.0 ? largest : 1.0;
      out.vector_modes.push_back(static_cast<long>(out.omega2.size()) - 1);
      out.vectors.push_back(u);
    }
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

DensityOfStates density_of_states(const ModeSpectrum &s, long bins)
{
  if (bins < 1)
    throw std::invalid_argument("density of states: bins must be >= 1, got " +
                                std::to_string(bins));
  DensityOfStates out;
  std::vector<double> omega;
  for (double w2 : s.omega2)
    if (w2 >= s.zero_threshold) omega.push_back(std::sqrt(w2));
  out.modes = static_cast<long>(omega.size());
  out.omega_max = omega.empty() ? 0.0 : *std::max_element(omega.begin(), omega.end());
  const double width = out.omega_max > 0.0 ? out.omega_max / bins : 1.0;
  out.density.assign(bins, 0.0);
  for (long b = 0; b < bins; ++b) {
    out.omega_lo.push_back(b * width);
    out.omega_hi.push_back((b + 1) * width);
  }
  for (double w : omega)
    out.density[std::min(bins - 1, static_cast<long>(w / width))] += 1.0 / (s.dofs * width);
  return out;
}

}    // namespace cohesive_disk
