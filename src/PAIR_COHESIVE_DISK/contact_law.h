/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: the interaction law of Gilabert, Roux & Castellanos (2007), section II.B.

   Conventions, stated once for the whole law:
   - Disks i and j; r_ij = r_j - r_i, n = r_ij / |r_ij| (from i to j), t = z x n, so (n, t)
     is a direct basis of the plane.
   - h = |r_ij| - (R_i + R_j) is the gap: h > 0 apart, h < 0 overlapping (in contact).
   - Forces are those exerted by i onto j, F_ij = N n + T t.  Repulsion is positive: N > 0
     pushes j away from i.  Moments are about the z axis, counter-clockwise positive.
   - Units are the user's; the paper's are a (largest diameter), F0 and T0 = sqrt(m a / F0).

   Each equation of the paper lives in exactly one function below.  These are plain inline
   functions of scalars: the pair style composes them in a template kernel (contact_kernel.h).
------------------------------------------------------------------------- */

#ifndef COHESIVE_DISK_CONTACT_LAW_H
#define COHESIVE_DISK_CONTACT_LAW_H

#include <algorithm>
#include <cmath>

namespace CohesiveDisk {

// Coefficients of one pair of disk types, in the form the kernel uses them.
struct ContactCoefficients {
  double kn = 0.0;      // normal stiffness K_N
  double kt = 0.0;      // tangential stiffness K_T
  double kr = 0.0;      // rolling stiffness K_r
  double f0 = 0.0;      // maximal tensile force F0
  double d0 = 0.0;      // attraction range D0
  double mu = 0.0;      // friction coefficient
  double mur = 0.0;     // rolling friction length mu_r
  double zeta = 0.0;    // damping, fraction of the critical value
  // derived by make_coefficients()
  double damping_prefactor = 0.0;        // 2 zeta sqrt(K_N): eta = prefactor * sqrt(m_eff)
  double tangential_compliance = 0.0;    // 1/K_T, 0 when K_T = 0
  double rolling_compliance = 0.0;       // 1/K_r, 0 when K_r = 0
  double interaction_range = 0.0;        // largest gap with a force: D0 if F0 > 0, else 0
};

// Whether two type pairs follow the same law (every coefficient, input and derived, equal).
// A coefficient added to ContactCoefficients must be compared here too:
static_assert(sizeof(ContactCoefficients) == 12 * sizeof(double),
              "same_coefficients() compares twelve coefficients");
inline bool same_coefficients(const ContactCoefficients &a, const ContactCoefficients &b)
{
  return a.kn == b.kn && a.kt == b.kt && a.kr == b.kr && a.f0 == b.f0 && a.d0 == b.d0 &&
         a.mu == b.mu && a.mur == b.mur && a.zeta == b.zeta &&
         a.damping_prefactor == b.damping_prefactor &&
         a.tangential_compliance == b.tangential_compliance &&
         a.rolling_compliance == b.rolling_compliance && a.interaction_range == b.interaction_range;
}

// Inverse of a spring stiffness, 0 for no spring.
inline double compliance(double stiffness)
{
  return stiffness > 0.0 ? 1.0 / stiffness : 0.0;
}

// The coefficients of a type pair from its pair_coeff values, with the derived ones.
inline ContactCoefficients make_coefficients(double kn, double kt, double zeta, double mu,
                                             double f0, double d0, double kr, double mur)
{
  ContactCoefficients c;
  c.kn = kn;
  c.kt = kt;
  c.zeta = zeta;
  c.mu = mu;
  c.f0 = f0;
  c.d0 = d0;
  c.kr = kr;
  c.mur = mur;
  c.damping_prefactor = 2.0 * zeta * std::sqrt(kn);
  c.tangential_compliance = compliance(kt);
  c.rolling_compliance = compliance(kr);
  c.interaction_range = f0 > 0.0 ? d0 : 0.0;
  return c;
}

// Distant attraction, 0 <= h <= D0: N^a = -F0 (1 - h/D0).                       eq. (attrac)
inline double attraction_force(double h, double f0, double d0)
{
  return -f0 * (1.0 - h / d0);
}

// Potential of the distant attraction, zero at h = D0: N^a = -dU/dh.             eq. (attrac)
inline double attraction_energy(double h, double f0, double d0)
{
  const double reach = 1.0 - h / d0;
  return -0.5 * f0 * d0 * reach * reach;
}

// Unilateral linear elastic repulsion in contact, h < 0: N^e = -K_N h.     eq. (totalforce)
inline double elastic_normal(double h, double kn)
{
  return -kn * h;
}

// Potential of the contact, h < 0: elastic spring plus the constant attraction -F0,
// continuous with attraction_energy() at h = 0.                            eq. (totalforce)
inline double contact_normal_energy(double h, double kn, double f0, double d0)
{
  return 0.5 * kn * h * h + f0 * h - 0.5 * f0 * d0;
}

// Damping coefficient, a fraction zeta of the critical one:
// eta = zeta sqrt(4 K_N m_i m_j / (m_i + m_j)) = damping_prefactor sqrt(m_eff).  eq. (damping)
// Its mass part, sqrt(m_eff), fixed for a pair (the pair style keeps it per neighbor):
inline double root_effective_mass(double mi, double mj)
{
  return std::sqrt(mi * mj / (mi + mj));
}
inline double damping_coefficient(double damping_prefactor, double root_effective_mass)
{
  return damping_prefactor * root_effective_mass;
}

// Viscous normal force opposing the normal relative (receding) velocity n.(v_j - v_i).
inline double viscous_normal(double eta, double normal_velocity)
{
  return -eta * normal_velocity;
}

// Coulomb condition on the elastic repulsive part alone: |T| <= mu N^e.        eq. (coulomb)
inline double coulomb_limit(double mu, double elastic_normal_force)
{
  return mu * elastic_normal_force;
}

// Rate of the relative tangential displacement of the contact points, j's relative to i's,
// along t: d(Delta u^T)/dt = t.(v_j - v_i) - (omega_i R_i + omega_j R_j).      section II.B
inline double slip_rate(double tangential_velocity, double omega_i, double radius_i, double omega_j,
                        double radius_j)
{
  return tangential_velocity - (omega_i * radius_i + omega_j * radius_j);
}

// Moments of a contact about z: of i on j, Gamma_ij = -T R_j + Gamma^r; of j on i (its
// reaction), -T R_i - Gamma^r.                                                    eq. (gamma)
inline double moment_on_j(double tangential, double radius_j, double rolling_moment)
{
  return -tangential * radius_j + rolling_moment;
}

inline double moment_on_i(double tangential, double radius_i, double rolling_moment)
{
  return -tangential * radius_i - rolling_moment;
}

// Rolling friction condition: |Gamma^r| <= mu_r N^e.                          eq. (ineqRR)
inline double rolling_limit(double mur, double elastic_normal_force)
{
  return mur * elastic_normal_force;
}

// Equilibrium deflection of an isolated pair under the adhesion: h0 = F0/K_N.      eq. (h0)
inline double equilibrium_deflection(double f0, double kn)
{
  return f0 / kn;
}

// Normal restitution coefficient of a binary collision without cohesion (F0 = 0).
inline double restitution_coefficient(double zeta)
{
  return std::exp(-M_PI * zeta / std::sqrt(1.0 - zeta * zeta));
}

// Characteristic velocity of the adhesion, V* = sqrt(F0 D0).                     eq. (vsep)
inline double adhesion_velocity(double f0, double d0)
{
  return std::sqrt(f0 * d0);
}

// Shortest period of a pair's oscillations, tau = 2 pi / omega_max, over every stiffness of the
// law (disk inertia I = m R^2 / 2, m_eff = m_i m_j / (m_i + m_j)):
// - normal: K_N in contact, or F0/D0 across the gap (larger than K_N when D0 < F0/K_N), on m_eff;
// - tangential: the contact points move with the centres and the spins,
//   1/m_t = 1/m_i + 1/m_j + R_i^2/I_i + R_j^2/I_j = 3/m_eff, so omega^2 = 3 K_T / m_eff;
// - rolling: the relative rotation, omega^2 = K_r (1/I_i + 1/I_j).
// The time step must resolve it (docs: dt <= tau/50 for the normal mode).
inline double largest_normal_stiffness(double kn, double f0, double d0)
{
  return (f0 > 0.0 && d0 > 0.0 && f0 / d0 > kn) ? f0 / d0 : kn;
}

inline double shortest_period(const ContactCoefficients &c, double mi, double mj, double ri,
                              double rj)
{
  const double m_eff = mi * mj / (mi + mj);
  const double inverse_inertia = 2.0 / (mi * ri * ri) + 2.0 / (mj * rj * rj);
  const double normal = largest_normal_stiffness(c.kn, c.f0, c.d0) / m_eff;
  const double tangential = c.mu > 0.0 ? 3.0 * c.kt / m_eff : 0.0;
  const double rolling = c.mur > 0.0 ? c.kr * inverse_inertia : 0.0;
  const double omega_sq = std::max(normal, std::max(tangential, rolling));
  return 2.0 * M_PI / std::sqrt(omega_sq);
}

}    // namespace CohesiveDisk

#endif
