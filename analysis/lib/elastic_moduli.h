// Macroscopic elastic moduli of a state in its periodic cell by static condensation of the
// stiffness matrix (eq. (defstiff)). A homogeneous strain eps imposes the relative displacements
// d(eps) on the rows of G; the disks relax by U, the solution of K U = F with
// F = -G^T Kc d(eps); the stress increment is the virtual work of the force increments,
// A dsigma_a = d_a^T Kc (G U_b + d_b), so that the elastic energy per unit area is
// (1/2) eps^T C eps, with C_ab = (d_a^T Kc d_b - F_a^T U_b) / A. The affine (Voigt) estimate
// leaves U = 0.
//
// Conventions: strain and stress of elasticity (extension and tension positive; C does not
// depend on that choice), Voigt order (xx, yy, xy) with gamma_xy = 2 eps_xy, 2D moduli (force
// per unit length, like the 2D pressure), A the cell area.
//
// Singular K. Rattlers (disks without any pair) are removed first. The mechanisms left (and the
// two global translations of the periodic cell) show up as zero pivots of the LDL^T
// factorisation; their unknowns are pinned, which leaves the exact solution whenever F is in the
// range of K (always when every stiffness is positive, since then range K = range G^T). A soft
// but non-zero mode with a pivot below the tolerance, once pinned, leaves a residual: the
// factorisation is then tried again with tolerances 100 times smaller, down to 1e-14. The
// moduli are reported only when the residual of the full system, |K U - F| over the norm of the
// summed magnitudes of the terms of F, is small and the pivots of the reduced matrix are well
// separated from zero (rcond); otherwise `solved` is false, the moduli are not given and
// `failure` says why.
#pragma once

#include <array>
#include <string>

#include "rigidity_matrix.h"
#include "state.h"

namespace cohesive_disk {

using VoigtMatrix = std::array<std::array<double, 3>, 3>;

// 2D bulk modulus: dP / (dA/A) under an isotropic strain, (C11 + C22 + 2 C12) / 4.
double bulk_modulus(const VoigtMatrix &c);
// Pure-shear modulus: d(sigma_xx - sigma_yy)/2 over d(eps_xx - eps_yy), (C11 + C22 - 2 C12) / 4.
double pure_shear_modulus(const VoigtMatrix &c);
// Shear modulus averaged over the orientations of the shear, (pure shear + C33) / 2; equal to
// both for an isotropic material.
double shear_modulus(const VoigtMatrix &c);

struct ElasticOptions {
  RigidityOptions rigidity;                   // model, length unit, stiffnesses (the cell is fixed)
  bool prestress = false;                     // add the geometric term -N/l (prestress_stiffness.h)
  double zero_pivot_tolerance = 1e-10;        // |D_j| / K_jj, first try
  double smallest_pivot_tolerance = 1e-14;    // retries down to it, by factors of 100
  double max_residual = 1e-8;                 // accepted relative residual of K U = F
  double min_rcond = 1e-13;                   // accepted min |D| / max |D| of the reduced matrix
};

struct ElasticModuli {
  bool solved = false;
  std::string failure;    // why the moduli are not given (solved = false)
  VoigtMatrix C{}, C_affine{};
  double bulk = 0, shear = 0, pure_shear = 0;    // from C
  double bulk_affine = 0, shear_affine = 0, pure_shear_affine = 0;
  long N = 0, n_contacts = 0, n_distant = 0;
  long rattlers = 0;             // disks without any pair, removed
  long dofs = 0;                 // unknowns of K after the removal of the rattlers
  long zero_pivots = 0;          // pinned unknowns: mechanisms + the 2 global translations
  long mechanisms = 0;           // zero_pivots - 2 (0 if nothing is left)
  long negative_pivots = 0;      // negative eigenvalues of the reduced K: unstable if > 0
  double pivot_tolerance = 0;    // of the accepted (or last) attempt
  double rcond = 0;              // of the reduced matrix
  double residual = 0;           // max over the three strains, relative (see above)
  double asymmetry = 0;          // max |C_ab - C_ba| / max |C_affine_ab|: a round-off check
  double area = 0;
  double seconds_assemble = 0, seconds_factorize = 0, seconds_solve = 0;
};

ElasticModuli compute_elastic_moduli(const State &state, const ElasticOptions &options);

}    // namespace cohesive_disk
