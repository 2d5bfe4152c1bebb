// Vibrational eigenmodes of a state in a fixed periodic cell: K phi = omega^2 M phi with K the
// stiffness matrix (eq. (defstiff), optionally with the prestress term) and M the diagonal mass
// matrix, solved as the symmetric problem M^-1/2 K M^-1/2 psi = omega^2 psi.
//
// Degrees of freedom as in G: (u_x, u_y) with the mass m of the disk, and a dtheta (a = length
// unit) with the mass I / a^2, I = m d^2 / 8 (a disk); no rotations in the frictionless model.
// Masses come from the dump, or are m = d^2 / a^2 (the paper's unit) when it has none.
//
// All modes by a dense eigensolver for small systems, otherwise the lowest ones by Spectra's
// shift-invert Lanczos iteration with a sparse LDL^T of K - sigma M (sigma slightly below 0, so
// that the zero modes converge first). The null space of K is found beforehand from its pinned
// LDL^T factorisation (ldlt_factorization.h) and projected out of the iteration: a zero
// eigenvalue of high multiplicity (rattlers, mechanisms) is what Lanczos finds worst and
// slowest. Independently of the eigensolver, Sylvester's law of
// inertia counts the zero modes: the negative pivots of K - s M for s = +delta and s = -delta
// differ by the number of eigenvalues in (-delta, delta).
#pragma once

#include <string>
#include <vector>

#include "rigidity_matrix.h"
#include "state.h"

namespace cohesive_disk {

struct ModeOptions {
  RigidityOptions rigidity;    // model, length unit, stiffnesses (the cell is fixed)
  bool prestress = false;
  long modes = 20;                   // non-zero modes wanted beyond the zero and negative ones
  long dense_limit = 2000;           // every mode by a dense solver when the DOFs are fewer
  double zero_tolerance = 1e-10;     // |omega^2| / (largest diagonal of M^-1/2 K M^-1/2)
  double pivot_tolerance = 1e-10;    // zero pivots of K (shift-invert: the null space)
  long vectors = 6;                  // displacement fields kept: the lowest non-zero modes
};

struct ModeSpectrum {
  std::string method;         // "dense" or "shift-invert"
  std::string mass_source;    // "dump" or "d^2/a^2"
  bool complete = false;      // every mode computed
  long N = 0, dofs = 0, dofs_per_disk = 0;
  std::vector<double> omega2;           // ascending
  std::vector<double> participation;    // participation ratio of every mode
  double scale = 0;                     // largest diagonal of M^-1/2 K M^-1/2
  double zero_threshold = 0;            // zero modes: |omega^2| below it (zero_tolerance scale)
  long zero_modes = 0, negative_modes = 0;                    // among the computed eigenvalues
  long zero_modes_inertia = 0, negative_modes_inertia = 0;    // Sylvester's counts
  std::vector<long> vector_modes;              // index in omega2 of every kept vector
  std::vector<std::vector<double>> vectors;    // displacements M^-1/2 psi, max |u_disk| = 1
  long iterations = 0;
  double seconds = 0;
};

ModeSpectrum compute_vibrational_modes(const State &state, const ModeOptions &options);

// Participation ratio (sum_i |psi_i|^2)^2 / (N sum_i |psi_i|^4), |psi_i|^2 the weight of disk i
// (all its components): 1 for a mode shared equally by all N disks, 1/N for one disk.
double participation_ratio(const std::vector<double> &psi, long dofs_per_disk);

struct DensityOfStates {
  std::vector<double> omega_lo, omega_hi, density;    // density: modes per DOF per unit omega
  double omega_max = 0;                               // of the modes counted
  long modes = 0;                                     // counted (positive, non-zero)
};

// Histogram of the positive non-zero frequencies, normalised by the total number of DOFs so
// that a complete spectrum integrates to the fraction of non-zero modes; for a partial one it
// is the density of the complete one in the range computed.
DensityOfStates density_of_states(const ModeSpectrum &spectrum, long bins);

}    // namespace cohesive_disk
