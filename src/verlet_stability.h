/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: where LAMMPS's velocity Verlet stops being stable under a viscous force.

   The scheme (fix nve/disk, fix nve/sphere): v(n+1/2) = v(n) + dt/2 a(n), x(n+1) = x(n) +
   dt v(n+1/2), forces a(n+1) from x(n+1) and, for a viscous force, from the half-step velocity
   v(n+1/2) (forces are evaluated between the two half kicks), v(n+1) = v(n+1/2) + dt/2 a(n+1).
   With u = v(n+1/2), one step maps (x, u) linearly; its eigenvalues decide stability.
------------------------------------------------------------------------- */

#ifndef COHESIVE_DISK_VERLET_STABILITY_H
#define COHESIVE_DISK_VERLET_STABILITY_H

#include <cmath>

namespace CohesiveDisk {

// Pure drag a = -rate v: u(n+1) = (1 - rate dt) u(n), stable while rate dt <= 2 (beyond 1 the
// velocity changes sign at every step).  The largest stable rate dt:
constexpr double STABLE_DRAG_STEP = 2.0;

// Damped oscillator a = -omega^2 x - 2 zeta omega v (a contact of stiffness k = m_eff omega^2,
// eta = zeta sqrt(4 k m_eff)): x(n+1) = (1 - w^2) x + dt (1 - c) u, dt u(n+1) = -w^2 x +
// (1 - c) dt u with w = omega dt, c = 2 zeta w; trace 2 - w^2 - c, determinant 1 - c.  Both
// eigenvalues lie in the unit circle while c < 2 and w^2 + 2 c < 4 (Jury), i.e. while
// w < 2 / (zeta + sqrt(1 + zeta^2)): 2 undamped, 0.961 at the paper's zeta = 0.8, ~1/zeta
// for a large zeta.
inline double stable_damped_step(double zeta)
{
  return 2.0 / (zeta + std::sqrt(1.0 + zeta * zeta));
}

}    // namespace CohesiveDisk

#endif
