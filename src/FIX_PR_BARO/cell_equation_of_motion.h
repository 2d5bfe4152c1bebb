/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: the equation of motion of the periodic cell under diagonal stress control
   (Gilabert, Roux & Castellanos, Phys. Rev. E 75, 011303 (2007), eq. (cell)), one function per term.

   Conventions (the paper's): compressive stresses and strains are positive. The strain of
   axis alpha is eps_alpha with eps_dot_alpha = -Ldot_alpha / L0_alpha (engineering strain, the
   paper's and the default), L0_alpha the length when the stress control started, or
   eps_dot_alpha = -Ldot_alpha / L_alpha (true, logarithmic strain: eps = ln(L0/L)), chosen by
   the fix's 'strain' keyword. A measured stress above the imposed one makes the cell grow.
   Disk velocities u are peculiar (relative to the homogeneous deformation Ldot/L (r - c) about
   the cell centre c); the 'inertia' keyword chooses the frame term that the deformation adds
   to their equation of motion (frame_acceleration).
   Per-axis control (the paper's) has one equation per axis; coupled (iso) control has one
   strain eps for both axes, driven by the mean stress, so that L_a = L0_a (1 - eps) for both.
------------------------------------------------------------------------- */

#ifndef COHESIVE_DISK_CELL_EQUATION_OF_MOTION_H
#define COHESIVE_DISK_CELL_EQUATION_OF_MOTION_H

#include <cmath>

namespace CohesiveDisk {

// sigma^M_aa = (1/A) [sum_i m_i v_ia^2 + sum_pairs F_ij^a r_ij^a] (eq. (cell)): the kinetic
// (ballistic) sum, in mass*velocity^2, plus the contact virial already divided by the area
inline double measured_stress(double kinetic_sum, double area, double virial_stress)
{
  return kinetic_sum / area + virial_stress;
}

// M d^2 eps_a/dt^2 = sigma^I_aa - sigma^M_aa (eq. (cell))
inline double strain_acceleration(double imposed_stress, double measured_stress, double cell_mass)
{
  return (imposed_stress - measured_stress) / cell_mass;
}

// iso: M d^2 eps/dt^2 = P - sigma^M_mean, the mean of the diagonal: (sigma_xx + sigma_yy)/2
inline double mean_stress(double stress_xx, double stress_yy)
{
  return 0.5 * (stress_xx + stress_yy);
}

// |eps_dot_a| <= eps_dot_max; a cap <= 0 means no cap
inline double capped_strain_rate(double strain_rate, double cap)
{
  if (cap <= 0.0 || std::fabs(strain_rate) <= cap) return strain_rate;
  return std::copysign(cap, strain_rate);
}

// what the cap limits: each axis's |eps_dot_a| (AXIS, the paper's definition of eps_dot), or
// the areal rate |Adot/A| = |sum_a Ldot_a/L_a| (AREA: the reading of the paper's reported
// rates adopted in studies/compaction/report.md, under which its uncapped 0.15 T0^-1 is ours)
enum class CapMeasure { AXIS, AREA };

// the compaction rate of the area, -Adot/A = -sum_a Ldot_a/L_a (positive when it shrinks)
inline double areal_strain_rate(const double *ldot, const double *length, int naxes)
{
  double rate = 0.0;
  for (int a = 0; a < naxes; a++) rate -= ldot[a] / length[a];
  return rate;
}

// the factor that scales every axis's strain rate so that |Adot/A| <= cap (1 below the cap);
// Ldot_a is linear in eps_dot_a in both strain measures, so the scaled rates meet it exactly
inline double areal_cap_factor(double areal_rate, double cap)
{
  if (cap <= 0.0 || std::fabs(areal_rate) <= cap) return 1.0;
  return cap / std::fabs(areal_rate);
}

// the strain measure: engineering eps_dot = -Ldot/L0 (the paper's), true eps_dot = -Ldot/L
enum class StrainMeasure { ENGINEERING, TRUE_STRAIN };

// Ldot_a = -L0_a eps_dot_a (engineering) or -L_a eps_dot_a (true)
inline double length_rate(double strain_rate, double initial_length, double length,
                          StrainMeasure measure)
{
  const double reference = measure == StrainMeasure::TRUE_STRAIN ? length : initial_length;
  return -reference * strain_rate;
}

// the strain acceleration the cell actually has after a capped half kick: 0 while the cap holds
// the rate and the stress pushes it further
inline double effective_strain_acceleration(double strain_acceleration, double capped_rate,
                                            double cap)
{
  const bool held =
      cap > 0.0 && std::fabs(capped_rate) >= cap && strain_acceleration * capped_rate > 0.0;
  return held ? 0.0 : strain_acceleration;
}

// Lddot_a = -L0_a eps_ddot_a (engineering); true: L = L0 exp(-eps), Lddot = -L (eps_ddot -
// eps_dot^2)
inline double length_acceleration(double strain_acceleration, double strain_rate,
                                  double initial_length, double length, StrainMeasure measure)
{
  if (measure == StrainMeasure::TRUE_STRAIN)
    return -length * (strain_acceleration - strain_rate * strain_rate);
  return -initial_length * strain_acceleration;
}

// what the homogeneous deformation does to the peculiar velocities u (see frame_acceleration)
enum class Inertia { REMAP, PARRINELLO_RAHMAN, LAB };

// du_a/dt - F_a/m, per axis, with l1 = Ldot_a/L_a, l2 = Lddot_a/L_a and r_a the position
// relative to the fixed point of the lab frame:
//   REMAP: 0 (peculiar velocities untouched by the deformation);
//   PARRINELLO_RAHMAN: -l1 u_a (u = L ds/dt with m L^2 ds/dt the momentum conjugate to the
//     scaled coordinate s, Andersen / Parrinello-Rahman);
//   LAB: -l2 r_a - l1 u_a, Newton's law for the lab velocity w = u + l1 r, m dw/dt = F: a disk
//     at rest in the lab keeps still while the cell (and its images) move.
inline double frame_acceleration(Inertia inertia, double ldot_over_l, double lddot_over_l,
                                 double position, double velocity)
{
  switch (inertia) {
    case Inertia::PARRINELLO_RAHMAN:
      return -ldot_over_l * velocity;
    case Inertia::LAB:
      return -lddot_over_l * position - ldot_over_l * velocity;
    default:
      return 0.0;
  }
}

}    // namespace CohesiveDisk

#endif
