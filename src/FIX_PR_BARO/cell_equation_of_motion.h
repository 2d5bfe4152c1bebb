/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: the equation of motion of the periodic cell under diagonal stress control
   (Gilabert, Roux & Castellanos 2006, eq. cell), one function per term.

   Conventions (the paper's): compressive stresses and strains are positive. The strain of
   axis alpha is eps_alpha with eps_dot_alpha = -Ldot_alpha / L0_alpha, L0_alpha the length
   when the stress control started. A measured stress above the imposed one makes the cell grow.
   Per-axis control (the paper's) has one equation per axis; coupled (iso) control has one
   strain eps for both axes, driven by the mean stress, so that L_a = L0_a (1 - eps) for both.
------------------------------------------------------------------------- */

#ifndef COHESIVE_DISK_CELL_EQUATION_OF_MOTION_H
#define COHESIVE_DISK_CELL_EQUATION_OF_MOTION_H

#include <cmath>

namespace CohesiveDisk {

// sigma^M_aa = (1/A) [sum_i m_i v_ia^2 + sum_pairs F_ij^a r_ij^a] (eq. cell): the kinetic
// (ballistic) sum, in mass*velocity^2, plus the contact virial already divided by the area
inline double measured_stress(double kinetic_sum, double area, double virial_stress)
{
  return kinetic_sum / area + virial_stress;
}

// M d^2 eps_a/dt^2 = sigma^I_aa - sigma^M_aa (eq. cell)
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

// Ldot_a = -L0_a eps_dot_a
inline double length_rate(double strain_rate, double initial_length)
{
  return -initial_length * strain_rate;
}

}    // namespace CohesiveDisk

#endif
