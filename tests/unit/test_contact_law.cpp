// The interaction law's pieces against the paper's equations and against each other.
#include "contact_kernel.h"
#include "kernel_index.h"
#include "verlet_stability.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace CohesiveDisk;

namespace {

// the paper's table I values, through the function init_one() uses
ContactCoefficients paper_coefficients()
{
  return make_coefficients(/*kn*/ 1e4, /*kt*/ 1e4, /*zeta*/ 0.8, /*mu*/ 0.5, /*f0*/ 1.0,
                           /*d0*/ 1e-3, /*kr*/ 1.0, /*mur*/ 0.005);
}

PairState at_rest(double gap, double ri = 0.5, double rj = 0.5)
{
  const double r = ri + rj + gap;
  return PairState{r,  0.0, r * r,
                   ri, rj,  {root_effective_mass(4 * ri * ri, 4 * rj * rj), 0.0, 0.0, 0.0, 0.0}};
}

using All = Features<true, true, true, true>;

}    // namespace

TEST(ContactLaw, pull_off_force_is_F0_at_contact_and_vanishes_at_D0)
{
  EXPECT_DOUBLE_EQ(attraction_force(0.0, 2.0, 1e-3), -2.0);
  EXPECT_DOUBLE_EQ(attraction_force(1e-3, 2.0, 1e-3), 0.0);
  EXPECT_DOUBLE_EQ(attraction_force(0.25e-3, 2.0, 1e-3), -1.5);
}

TEST(ContactLaw, normal_force_is_minus_derivative_of_energy)
{
  const auto c = paper_coefficients();
  const double step = 1e-9;
  for (double h : {-3e-4, -1e-4, -1e-5, 1e-5, 3e-4, 9e-4}) {
    auto energy = [&](double g) {
      return g < 0 ? contact_normal_energy(g, c.kn, c.f0, c.d0) : attraction_energy(g, c.f0, c.d0);
    };
    const double force = h < 0 ? elastic_normal(h, c.kn) - c.f0 : attraction_force(h, c.f0, c.d0);
    EXPECT_NEAR(-(energy(h + step) - energy(h - step)) / (2 * step), force, 1e-6) << "h=" << h;
  }
}

TEST(ContactLaw, force_and_energy_are_continuous_where_the_contact_opens)
{
  const auto c = paper_coefficients();
  double t = 0, r = 0;
  const Interaction closed = interact<All>(c, at_rest(-1e-14), 1e-4, false, &t, &r);
  const Interaction open = interact<All>(c, at_rest(1e-14), 1e-4, false, &t, &r);
  EXPECT_NEAR(closed.normal, open.normal, 1e-9);
  EXPECT_NEAR(closed.energy, open.energy, 1e-12);
  EXPECT_EQ(closed.kind, PairKind::contact);
  EXPECT_EQ(open.kind, PairKind::distant);
}

TEST(ContactLaw, equilibrium_deflection_is_F0_over_KN)
{
  const auto c = paper_coefficients();
  const double h0 = -equilibrium_deflection(c.f0, c.kn);
  double t = 0, r = 0;
  EXPECT_NEAR(interact<All>(c, at_rest(h0), 1e-4, false, &t, &r).normal, 0.0, 1e-12);
}

TEST(ContactLaw, damping_uses_reduced_mass)
{
  const double zeta = 0.8, kn = 1e4, mi = 1.0, mj = 0.25;
  EXPECT_DOUBLE_EQ(damping_coefficient(2 * zeta * std::sqrt(kn), root_effective_mass(mi, mj)),
                   zeta * std::sqrt(4 * kn * mi * mj / (mi + mj)));
  auto c = paper_coefficients();
  PairState p = at_rest(-1e-4, 0.5, 0.25);
  p.kinematics.dvx = 0.01;    // receding along n
  double t = 0, r = 0;
  const Interaction it = interact<All>(c, p, 1e-4, false, &t, &r);
  EXPECT_NEAR(it.viscous_normal, -zeta * std::sqrt(4 * kn * mi * mj / (mi + mj)) * 0.01, 1e-12);
}

TEST(ContactLaw, restitution_coefficient_of_the_paper)
{
  EXPECT_NEAR(restitution_coefficient(0.8), std::exp(-M_PI * 0.8 / 0.6), 1e-15);
  EXPECT_DOUBLE_EQ(restitution_coefficient(0.0), 1.0);
}

TEST(ElasticPlasticSpring, follows_the_motion_below_the_limit_and_saturates_above)
{
  // stiffness 10: compliance 0.1
  EXPECT_DOUBLE_EQ(advance_elastic_part(0.0, 1.0, 0.1, 0.1, 5.0), 0.1);
  EXPECT_DOUBLE_EQ(advance_elastic_part(0.45, 1.0, 0.1, 0.1, 5.0), 0.5);
  EXPECT_DOUBLE_EQ(advance_elastic_part(-0.45, -1.0, 0.1, 0.1, 5.0), -0.5);
  // the limit falls: the elastic part shrinks to it, keeping its sign
  EXPECT_DOUBLE_EQ(advance_elastic_part(-0.5, 0.0, 0.1, 0.1, 2.0), -0.2);
  // no load, no spring force; no stiffness, no NaN and no spring
  EXPECT_DOUBLE_EQ(advance_elastic_part(0.3, 1.0, 0.1, 0.1, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(advance_elastic_part(0.3, 1.0, 0.1, compliance(0.0), 5.0), 0.0);
  EXPECT_DOUBLE_EQ(spring_force(10.0, 0.2), -2.0);
}

TEST(ContactKernel, coulomb_cone_tip_at_minus_F0)
{
  // a contact at rest under no load: N = 0 but N^e = F0, so |T| saturates at mu F0
  const auto c = paper_coefficients();
  PairState p = at_rest(-c.f0 / c.kn);
  p.kinematics.dvy = 1.0;    // slides along t
  double tangential = 0.0, rolling = 0.0;
  Interaction it;
  for (int step = 0; step < 100; step++)
    it = interact<All>(c, p, 1e-4, true, &tangential, &rolling);
  EXPECT_NEAR(it.normal, 0.0, 1e-12);
  EXPECT_NEAR(it.tangential, -c.mu * c.f0, 1e-12);
}

TEST(ContactKernel, moments_follow_eq_gamma)
{
  const auto c = paper_coefficients();
  PairState p = at_rest(-1e-4, 0.5, 0.3);
  p.kinematics.dvy = 0.01;
  p.kinematics.omega_j = 0.3;
  double tangential = 0.0, rolling = 0.0;
  const Interaction it = interact<All>(c, p, 1e-3, true, &tangential, &rolling);
  EXPECT_NE(it.tangential, 0.0);
  EXPECT_NE(it.rolling_moment, 0.0);
  EXPECT_DOUBLE_EQ(it.torque_j, -it.tangential * 0.3 + it.rolling_moment);
  EXPECT_DOUBLE_EQ(it.torque_i, -it.tangential * 0.5 - it.rolling_moment);
}

TEST(ContactKernel, features_switched_off_cost_nothing_and_change_nothing_when_zero)
{
  auto c = paper_coefficients();
  c.mu = 0.0;
  c.mur = 0.0;
  PairState p = at_rest(-2e-4);
  p.kinematics.dvx = -0.01;
  double t = 0, r = 0;
  const Interaction full = interact<All>(c, p, 1e-4, true, &t, &r);
  const Interaction lean =
      interact<Features<true, true, false, false>>(c, p, 1e-4, true, nullptr, nullptr);
  EXPECT_DOUBLE_EQ(full.fx, lean.fx);
  EXPECT_DOUBLE_EQ(full.fy, lean.fy);
  EXPECT_DOUBLE_EQ(full.energy, lean.energy);
  EXPECT_EQ(lean.tangential, 0.0);
}

TEST(ContactKernel, head_on_elastic_collision_conserves_energy)
{
  // two unit disks, zeta = 0, F0 = 0, integrated here with velocity Verlet along x
  auto c = paper_coefficients();
  c.f0 = 0.0;
  c.zeta = 0.0;
  c.interaction_range = 0.0;
  c.damping_prefactor = 0.0;
  const double dt = 2 * M_PI * std::sqrt(0.5 / c.kn) / 1000;
  double x = 1.0 + 1e-3, v = -0.1;    // relative coordinate and velocity, reduced mass 1/2
  auto force = [&](double gap) {
    double t = 0, r = 0;
    PairState p = at_rest(gap);
    return interact<Features<false, false, false, false>>(c, p, dt, false, &t, &r).normal;
  };
  const double e0 = 0.25 * v * v;
  double f = force(x - 1.0);
  double emax_error = 0.0;
  for (int step = 0; step < 20000; step++) {
    v += dt * f / 0.5 * 0.5;
    x += dt * v;
    f = force(x - 1.0);
    v += dt * f / 0.5 * 0.5;
    const double gap = x - 1.0;
    const double e = 0.25 * v * v + (gap < 0 ? 0.5 * c.kn * gap * gap : 0.0);
    emax_error = std::max(emax_error, std::fabs(e - e0) / e0);
  }
  EXPECT_GT(v, 0.0);    // bounced
  EXPECT_NEAR(v, 0.1, 1e-6);
  EXPECT_LT(emax_error, 1e-4);
}

TEST(ContactLaw, derived_coefficients_follow_the_paper)
{
  const auto c = paper_coefficients();
  // eta = zeta sqrt(4 K_N m_eff): the prefactor of sqrt(m_eff) is 2 zeta sqrt(K_N)
  EXPECT_DOUBLE_EQ(damping_coefficient(c.damping_prefactor, root_effective_mass(2.0, 2.0)),
                   0.8 * std::sqrt(4.0 * 1e4 * 1.0));
  EXPECT_DOUBLE_EQ(c.tangential_compliance, 1e-4);
  EXPECT_DOUBLE_EQ(c.rolling_compliance, 1.0);
  EXPECT_DOUBLE_EQ(c.interaction_range, 1e-3);
  EXPECT_DOUBLE_EQ(make_coefficients(1e4, 0, 0, 0, 0.0, 1e-3, 0, 0).interaction_range, 0.0);
  EXPECT_DOUBLE_EQ(make_coefficients(1e4, 0, 0, 0, 0, 0, 0, 0).tangential_compliance, 0.0);
}

TEST(ContactLaw, shortest_period_counts_every_stiffness)
{
  // equal disks m = 1, R = 1/2: m_eff = 1/2, 1/I_i + 1/I_j = 2 * 2 / (m R^2) = 16
  const double m = 1.0, r = 0.5;
  auto period = [&](double omega_sq) {
    return 2.0 * M_PI / std::sqrt(omega_sq);
  };
  // normal only (no friction, no rolling): omega^2 = K_N / m_eff
  EXPECT_DOUBLE_EQ(shortest_period(make_coefficients(1e4, 1e8, 0, 0, 0, 0, 0, 0), m, m, r, r),
                   period(2e4));
  // F0/D0 > K_N across the gap
  EXPECT_DOUBLE_EQ(shortest_period(make_coefficients(1e2, 0, 0, 0, 1.0, 1e-3, 0, 0), m, m, r, r),
                   period(2e3));
  // tangential with the spins: 1/m_t = 1/m + 1/m + R^2/I + R^2/I = 6 = 3/m_eff
  EXPECT_DOUBLE_EQ(shortest_period(make_coefficients(1e4, 1e8, 0, 0.5, 0, 0, 0, 0), m, m, r, r),
                   period(6e8));
  // rolling: K_r (1/I_i + 1/I_j)
  EXPECT_DOUBLE_EQ(shortest_period(make_coefficients(1e4, 0, 0, 0, 0, 0, 1e5, 0.1), m, m, r, r),
                   period(1.6e6));
}

TEST(ContactHistory, layout_packs_the_parts_a_scene_keeps)
{
  constexpr auto none = history_layout(false, false);
  constexpr auto friction = history_layout(true, false);
  constexpr auto rolling = history_layout(false, true);
  constexpr auto both = history_layout(true, true);
  static_assert(none.size == 0 && none.tangential() < 0 && none.rolling() < 0);
  static_assert(friction.size == 1 && friction.tangential() == 0 && friction.rolling() < 0);
  static_assert(rolling.size == 1 && rolling.rolling() == 0 && rolling.tangential() < 0);
  static_assert(both.size == 2 && both.tangential() == 0 && both.rolling() == 1);
  EXPECT_EQ((Features<true, true, true, true>::history.size), 2);
}

TEST(ContactHistory, swap_signs_follow_from_the_kinematics_of_the_exchange)
{
  // exchange i <-> j: n, t -> -n, -t, v_j - v_i -> -(v_j - v_i), omega_i <-> omega_j
  const double tx = 0.6, ty = 0.8, dvx = 0.3, dvy = -0.2, wi = 1.5, wj = -0.7, ri = 0.4, rj = 0.25;
  const double forward = slip_rate(tx * dvx + ty * dvy, wi, ri, wj, rj);
  const double backward = slip_rate((-tx) * (-dvx) + (-ty) * (-dvy), wj, rj, wi, ri);
  EXPECT_DOUBLE_EQ(backward, SWAP_SIGN[static_cast<int>(HistoryPart::tangential)] * forward);
  EXPECT_DOUBLE_EQ(wi - wj, SWAP_SIGN[static_cast<int>(HistoryPart::rolling)] * (wj - wi));
}

namespace {

// The growth of |(x, u)| over many steps of LAMMPS's velocity Verlet, written out step by step
// (not the matrix of verlet_stability.h): a force -omega^2 x - c v with the viscous part from
// the half-step velocity.
double verlet_growth(double omega, double c, double dt, int steps)
{
  double x = 1.0, v = 0.0;
  double a = -omega * omega * x - c * v;
  for (int n = 0; n < steps; n++) {
    const double half = v + 0.5 * dt * a;
    x += dt * half;
    a = -omega * omega * x - c * half;
    v = half + 0.5 * dt * a;
  }
  return std::hypot(x, v / omega);
}

}    // namespace

TEST(VerletStability, drag_is_stable_up_to_rate_dt_2)
{
  const double dt = 1e-3;
  EXPECT_LT(verlet_growth(1e-8, 0.99 * STABLE_DRAG_STEP / dt, dt, 5000) * 1e-8, 1.0);
  EXPECT_FALSE(verlet_growth(1e-8, 1.01 * STABLE_DRAG_STEP / dt, dt, 5000) * 1e-8 < 1e10);
}

TEST(VerletStability, damped_oscillator_bound_on_both_sides)
{
  const double dt = 1e-3;
  for (const double zeta : {0.0, 0.1, 0.8, 10.0, 1e6}) {
    const double omega = stable_damped_step(zeta) / dt;
    const double c = 2.0 * zeta * omega;
    const double below = verlet_growth(0.99 * omega, 0.99 * c, dt, 20000);
    const double above = verlet_growth(1.01 * omega, 1.01 * c, dt, 20000);
    EXPECT_LT(below, 2.0) << zeta;
    EXPECT_FALSE(above < 1e3) << zeta;    // grown, or overflowed to inf or NaN
  }
  EXPECT_DOUBLE_EQ(stable_damped_step(0.0), 2.0);
  EXPECT_NEAR(stable_damped_step(0.8), 0.961, 1e-3);
}

// The declarations of law_declaration.h and what is derived from them.
TEST(LawDeclaration, history_follows_the_features_that_declare_parts)
{
  for (FeatureSet set = 0; set < NFEATURE_SETS; set++) {
    const HistoryLayout layout = history_layout(set);
    EXPECT_EQ(layout.tangential() >= 0, has(set, Feature::friction)) << set;
    EXPECT_EQ(layout.rolling() >= 0, has(set, Feature::rolling)) << set;
    EXPECT_EQ(features_kept_by(layout), keeping_history(set)) << set;
  }
}

TEST(LawDeclaration, a_feature_is_on_where_its_coefficient_is_positive)
{
  double values[NCOEFF] = {1e4, 1e4, 0.8, 0.0, 1.0, 1e-3, 0.0, 0.0};
  EXPECT_EQ(features_of(values, false), feature_set(true, true, false, false));
  // the viscous force depends on velocities, which a minimizer does not have
  EXPECT_EQ(features_of(values, true), feature_set(true, false, false, false));
  values[MUR] = 0.01;
  EXPECT_EQ(features_of(values, false), feature_set(true, true, false, true));
  EXPECT_EQ(switch_name(first_feature(feature_set(false, false, true, true))), std::string("mu"));
}

TEST(LawDeclaration, law_coefficients_read_every_declared_value)
{
  const double values[NCOEFF] = {1e4, 2e4, 0.8, 0.5, 1.0, 1e-3, 3.0, 0.005};
  EXPECT_TRUE(same_coefficients(law_coefficients(values),
                                make_coefficients(1e4, 2e4, 0.8, 0.5, 1.0, 1e-3, 3.0, 0.005)));
}

TEST(KernelIndex, every_key_has_one_index_features_first)
{
  EXPECT_EQ(NKERNELS, static_cast<int>(NFEATURE_SETS) * NTALLIES * 8);
  for (int index = 0; index < NKERNELS; index++)
    EXPECT_EQ(kernel_index(kernel_key(index)), index);
  const KernelKey key{feature_set(true, false, true, false), Tally::virial, true, false, true};
  EXPECT_EQ(kernel_key(kernel_index(key)).features, key.features);
  EXPECT_EQ(kernel_index(key) % static_cast<int>(NFEATURE_SETS), static_cast<int>(key.features));
}
