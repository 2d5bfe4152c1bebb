/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: one pair interaction, composed at compile time from the features a scene
   switches on.  Conventions are those of contact_law.h (n from i to j, t = z x n, forces of i
   on j, repulsion positive).

   A feature that is off is not evaluated and reads or writes no history:
     Cohesion  - F0 > 0: the attraction across a gap 0 <= h <= D0 and -F0 in contact;
     Damping   - zeta > 0: the viscous normal force in contact;
     Friction  - mu > 0: the tangential spring with the Coulomb limit mu N^e;
     Rolling   - mu_r > 0: the rolling spring with the limit mu_r N^e.
------------------------------------------------------------------------- */

#ifndef COHESIVE_DISK_CONTACT_KERNEL_H
#define COHESIVE_DISK_CONTACT_KERNEL_H

#include "cohesive_disk_hot.h"
#include "contact_history.h"
#include "contact_law.h"
#include "elastic_plastic_spring.h"
#include "law_declaration.h"

#include <cmath>

namespace CohesiveDisk {

// The kernel of the features on and off, in declaration order (law_declaration.h).
template <bool COHESION, bool DAMPING, bool FRICTION, bool ROLLING>
using Features = FeatureKernel<feature_set(COHESION, DAMPING, FRICTION, ROLLING)>;

// What a pair is doing: the value of compute pair/local's p7 and of the state files' column.
enum class PairKind : int { none = -1, distant = 0, contact = 1 };

// Kinematics of a pair, which only a contact reads.
struct PairMotion {
  double root_mass;           // sqrt(m_i m_j / (m_i + m_j)), root_effective_mass()
  double dvx, dvy;            // v_j - v_i
  double omega_i, omega_j;    // angular velocities about z
};

// Geometry and kinematics of a pair, in the plane.  interact() takes any type with the
// geometry as members (dx, dy, rsq, radius_i, radius_j) and the kinematics from motion(), which
// it calls on the contact path only: the pair style's own type reads them from the per-atom
// arrays there (pair_cohesive_disk.cpp), so that pairs out of contact load none of them.
struct PairState {
  double dx, dy;    // r_ij = r_j - r_i (minimum image)
  double rsq;       // |r_ij|^2
  double radius_i, radius_j;
  PairMotion kinematics;
  PairMotion motion() const { return kinematics; }
};

// What one interaction produces.  interact() sets every field on every path (no default
// initialisers: zeroing the whole struct for each pair costs more than the law itself).
struct Interaction {
  double normal;            // N, total normal force of i on j (repulsive > 0)
  double elastic_normal;    // N^e
  double viscous_normal;    // N^v
  double tangential;        // T
  double rolling_moment;    // Gamma^r, on j
  double gap;               // h
  double fx, fy;            // F_ij, the force of i on j
  double torque_i;          // moment on i
  double torque_j;          // moment on j
  double energy;            // potential energy of the pair
  PairKind kind;
};

// Largest centre distance at which a pair interacts.
inline double interaction_cutoff(const ContactCoefficients &c, double radius_sum)
{
  return radius_sum + c.interaction_range;
}

// A pair that is not in contact keeps no history: both elastic parts restart from zero.
template <class F> inline void forget_history(double *tangential_spring, double *rolling_spring)
{
  if constexpr (F::friction) *tangential_spring = 0.0;
  if constexpr (F::rolling) *rolling_spring = 0.0;
}

// Evaluate the law for one pair.  History (the elastic parts of the tangential displacement and
// of the rolling rotation) is advanced by dt when `advance` is set; it is reset when the pair is
// not in contact.  `tangential_spring` and `rolling_spring` may be null when the feature is off.
// The potential energy is evaluated only when ENERGY is set (when LAMMPS tallies it).
template <class F, bool ENERGY = true, class State>
COHESIVE_DISK_BODY Interaction interact(const ContactCoefficients &c, const State &p, double dt,
                                        bool advance, double *tangential_spring,
                                        double *rolling_spring)
{
  Interaction out;
  const double r = std::sqrt(p.rsq);
  const double radius_sum = p.radius_i + p.radius_j;
  const double h = r - radius_sum;
  out.gap = h;

  if (h >= 0.0) {
    forget_history<F>(tangential_spring, rolling_spring);
    out.elastic_normal = out.viscous_normal = out.tangential = out.rolling_moment = 0.0;
    out.torque_i = out.torque_j = 0.0;
    if constexpr (F::cohesion) {
      if (h <= c.interaction_range && c.interaction_range > 0.0) {
        out.kind = PairKind::distant;
        out.normal = attraction_force(h, c.f0, c.d0);
        out.energy = ENERGY ? attraction_energy(h, c.f0, c.d0) : 0.0;
        const double scale = out.normal / r;
        out.fx = scale * p.dx;
        out.fy = scale * p.dy;
        return out;
      }
    }
    out.kind = PairKind::none;
    out.normal = out.energy = out.fx = out.fy = 0.0;
    return out;
  }

  out.kind = PairKind::contact;
  const PairMotion m = p.motion();
  const double inv_r = 1.0 / r;
  const double nx = p.dx * inv_r, ny = p.dy * inv_r;
  const double tx = -ny, ty = nx;

  const double ne = elastic_normal(h, c.kn);
  out.elastic_normal = ne;
  double normal = ne;
  out.energy = 0.0;
  if constexpr (F::cohesion) {
    normal -= c.f0;
    if constexpr (ENERGY) out.energy = contact_normal_energy(h, c.kn, c.f0, c.d0);
  } else {
    if constexpr (ENERGY) out.energy = 0.5 * c.kn * h * h;
  }
  out.viscous_normal = 0.0;
  if constexpr (F::damping) {
    const double eta = damping_coefficient(c.damping_prefactor, m.root_mass);
    out.viscous_normal = viscous_normal(eta, nx * m.dvx + ny * m.dvy);
    normal += out.viscous_normal;
  }
  out.normal = normal;

  double tangential = 0.0;
  out.tangential = 0.0;
  if constexpr (F::friction) {
    if (advance)
      *tangential_spring = advance_elastic_part(
          *tangential_spring,
          slip_rate(tx * m.dvx + ty * m.dvy, m.omega_i, p.radius_i, m.omega_j, p.radius_j), dt,
          c.tangential_compliance, coulomb_limit(c.mu, ne));
    tangential = spring_force(c.kt, *tangential_spring);
    out.tangential = tangential;
    if constexpr (ENERGY) out.energy += spring_energy(c.kt, *tangential_spring);
  }

  double rolling = 0.0;
  out.rolling_moment = 0.0;
  if constexpr (F::rolling) {
    if (advance)
      *rolling_spring = advance_elastic_part(*rolling_spring, m.omega_j - m.omega_i, dt,
                                             c.rolling_compliance, rolling_limit(c.mur, ne));
    rolling = spring_force(c.kr, *rolling_spring);
    out.rolling_moment = rolling;
    if constexpr (ENERGY) out.energy += spring_energy(c.kr, *rolling_spring);
  }

  out.fx = normal * nx + tangential * tx;
  out.fy = normal * ny + tangential * ty;
  out.torque_j = moment_on_j(tangential, p.radius_j, rolling);
  out.torque_i = moment_on_i(tangential, p.radius_i, rolling);
  return out;
}

}    // namespace CohesiveDisk

#endif
