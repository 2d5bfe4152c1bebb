/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: the half-step kick factors of a disk, dt/2 / m and dt/2 / I with I = m R^2/2,
   memoised per local index by the mass and radius they were computed from.

   Two divisions per disk and half step cost about a sixth of fix nve/disk's time (method 1,
   N = 1400: Modify 3.36 s with them, 2.85 s with the memo, over 4e5 steps).  The memo keeps,
   for each local index, the mass and radius it last saw there and the two factors computed
   from them with the integrator's own expressions; a disk whose mass and radius are those of
   its slot reuses them, any other (atoms sorted or migrated, a mass or diameter set or
   adapted) recomputes them.  The factors are functions of (dt, m, R) alone, so a reused
   factor is the one the division would give, bit for bit, whichever atom sits in the slot.
------------------------------------------------------------------------- */

#ifndef COHESIVE_DISK_KICK_FACTORS_H
#define COHESIVE_DISK_KICK_FACTORS_H

#include <limits>
#include <vector>

namespace CohesiveDisk {

class KickFactors {
 public:
  struct Factors {
    double translation;    // dt/2 / m (velocity change per unit force)
    double rotation;       // dt/2 / I (spin change per unit torque)
  };

  // dtf = dt/2 in force-to-velocity units, inertia = I / (m R^2); forgets every factor
  void reset(double dtf, double inertia)
  {
    half_step = dtf;
    half_step_rotation = dtf / inertia;
    slots.assign(slots.size(), Slot{});
  }

 private:
  struct Slot {
    // NaN compares unequal to every mass: an empty slot always computes
    double mass = std::numeric_limits<double>::quiet_NaN();
    double radius = 0.0;
    Factors factors{0.0, 0.0};
  };

 public:
  // a pass's view of the memo, for local indices below n: a value to keep in registers
  class Table {
   public:
    // the factors of the disk of mass m and radius r at local index i < n
    const Factors &of(int i, double m, double r) const
    {
      Slot &s = slots[i];
      if (s.mass != m || s.radius != r) {
        s.mass = m;
        s.radius = r;
        s.factors.translation = half_step / m;
        s.factors.rotation = half_step_rotation / (r * r * m);
      }
      return s.factors;
    }

   private:
    friend class KickFactors;
    Table(Slot *s, double h, double hr) : slots(s), half_step(h), half_step_rotation(hr) {}
    Slot *slots;
    double half_step, half_step_rotation;
  };

  // the memo for local indices below n (new slots start empty)
  Table table(int n)
  {
    if (n > static_cast<int>(slots.size())) slots.resize(n);
    return Table(slots.data(), half_step, half_step_rotation);
  }

 private:
  double half_step = 0.0, half_step_rotation = 0.0;
  std::vector<Slot> slots;
};

}    // namespace CohesiveDisk

#endif
