/* ----------------------------------------------------------------------
   cohesive-disk: fix pr/baro, diagonal stress control of a periodic 2D cell.

   fix ID all pr/baro x SXX y SYY [mass M] [erate EMAX] [cap axis|area]
                      [strain engineering|true] [inertia remap|pr|lab] [kinetic yes|no]
   fix ID all pr/baro aniso P [...]
   fix ID all pr/baro iso P [...]

   Per-axis control (x, y, aniso = x P y P): each stress-controlled axis a obeys
   M d^2 eps_a/dt^2 = sigma^I_aa - sigma^M_aa with eps_dot_a = -Ldot_a / L0_a (paper eq. (cell)).
   Coupled control (iso): one strain for both axes, M d^2 eps/dt^2 = P - (sigma^M_xx +
   sigma^M_yy)/2, both lengths scaled by the same factor.

   The cell is advanced by velocity Verlet around the particle integrator: in initial_integrate
   a half kick with the stress of the previous step, then the cell lengths change by Ldot dt
   with all positions remapped homogeneously; in final_integrate (after the particle
   integrator's, which must be defined before this fix) the stress of this step's forces and
   velocities, then the second half kick. Particle
   velocities are peculiar: the remap does not add the affine velocity to them; Ldot is
   published in domain->h_rate (as fix deform does), from which pair cohesive/disk adds the
   affine relative velocity of each pair.

   The readings of the cell dynamics (issue 12), all defaulting to the above: 'strain true'
   uses eps_dot = -Ldot/L in the equation and the cap; 'inertia pr' and 'inertia lab' add the
   frame term of the peculiar velocities (frame_acceleration) as a force in post_force; 'kinetic
   no' leaves the kinetic sum out of sigma^M. 'cap area' applies erate to the areal rate
   |Adot/A| instead of each axis's |eps_dot_a| (the reading of the paper's reported rates
   adopted in docs/compaction.md).
------------------------------------------------------------------------- */

#include "fix_pr_baro.h"

#include "cohesive_disk_citation.h"

#include "cell_equation_of_motion.h"

#include "atom.h"
#include "citeme.h"
#include "comm.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "modify.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;
using CohesiveDisk::CapMeasure;
using CohesiveDisk::capped_strain_rate;
using CohesiveDisk::effective_strain_acceleration;
using CohesiveDisk::Inertia;
using CohesiveDisk::length_acceleration;
using CohesiveDisk::length_rate;
using CohesiveDisk::StrainMeasure;

static constexpr double DEFAULT_MASS_FRACTION = 0.3;    // M = 0.3 sum_i m_i a / L (paper II.A)
// restart format 2: tag, coupled, eps_dot_x, eps_dot_y, L0_x, L0_y, M.  Format 1 (5 values:
// eps_dot_x, eps_dot_y, L0_x, L0_y, M) began with a strain rate, which is never the tag.
static constexpr int RESTART_SIZE = 7;
static constexpr double RESTART_TAG = -2.0e6;    // "format 2"
static const char *const AXIS_NAME[2] = {"x", "y"};

/* ---------------------------------------------------------------------- */

FixPRBaro::FixPRBaro(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), coupled(false), cell_mass(0.0), strain_rate_cap(0.0),
    cap_measure(CapMeasure::AXIS), mass_given(false),
    strain_measure(StrainMeasure::ENGINEERING), inertia(Inertia::REMAP), kinetic_term(true),
    imposed_mean(0.0), measured_mean(0.0), id_virial(nullptr), virial(nullptr)
{
  if (lmp->citeme) lmp->citeme->add(CohesiveDisk::CITATION);
  if (domain->dimension != 2)
    error->all(FLERR, "Fix pr/baro requires 'dimension 2' (it controls the stress of a 2D cell)");
  if (domain->triclinic)
    error->all(FLERR, "Fix pr/baro requires an orthogonal (not triclinic) box");
  if (igroup != 0)
    error->all(FLERR,
               "Fix pr/baro: group must be 'all', got '{}' (the cell stress and the homogeneous "
               "remap involve every disk)",
               arg[1]);

  for (int a = 0; a < NAXES; a++) {
    controlled[a] = 0;
    imposed[a] = measured[a] = strain_rate[a] = strain_acceleration[a] = 0.0;
  }

  int iarg = 3;
  while (iarg < narg) {
    const std::string keyword = arg[iarg];
    if (keyword == "z")
      error->all(FLERR,
                 "Fix pr/baro: keyword 'z' sets a z stress, which a 2D simulation does not have");
    if (keyword != "x" && keyword != "y" && keyword != "aniso" && keyword != "iso" &&
        keyword != "mass" && keyword != "erate" && keyword != "strain" && keyword != "inertia" &&
        keyword != "kinetic" && keyword != "cap")
      error->all(FLERR,
                 "Fix pr/baro: unknown keyword '{}' (expected x, y, aniso, iso, mass, erate, "
                 "cap, strain, inertia or kinetic)",
                 keyword);
    if (iarg + 1 >= narg) error->all(FLERR, "Fix pr/baro: keyword '{}' needs a value", keyword);
    if (keyword == "strain" || keyword == "inertia" || keyword == "kinetic" ||
        keyword == "cap") {
      parse_choice(keyword, arg[iarg + 1]);
      iarg += 2;
      continue;
    }
    // a stress may be an equal-style variable, v_name, evaluated every step (a ramp like fix
    // npt's Pstart Pstop: variable p equal ramp(0.01,0.1))
    const bool stress_keyword =
        keyword == "x" || keyword == "y" || keyword == "aniso" || keyword == "iso";
    const std::string text = arg[iarg + 1];
    const bool variable_stress = stress_keyword && utils::strmatch(text, "^v_");
    const double value = variable_stress ? 0.0 : utils::numeric(FLERR, text, false, lmp);
    if (variable_stress) {
      for (int a = 0; a < NAXES; a++)
        if (keyword == AXIS_NAME[a] || keyword == "aniso" || keyword == "iso")
          stress_variable[a] = text.substr(2);
    }
    if (keyword == "x" || keyword == "y") {
      const int a = keyword == "x" ? 0 : 1;
      if (controlled[a])
        error->all(FLERR, "Fix pr/baro: the {} stress is given twice (by 'iso', 'aniso' or '{}')",
                   keyword, keyword);
      controlled[a] = 1;
      imposed[a] = value;
    } else if (keyword == "aniso" || keyword == "iso") {
      if (controlled[0] || controlled[1])
        error->all(FLERR,
                   "Fix pr/baro: '{}' sets both axes: do not combine it with 'x', 'y', 'aniso' "
                   "or 'iso'",
                   keyword);
      controlled[0] = controlled[1] = 1;
      imposed[0] = imposed[1] = value;
      coupled = keyword == "iso";
    } else if (keyword == "mass") {
      if (value <= 0.0) error->all(FLERR, "Fix pr/baro: mass must be > 0, got {}", value);
      cell_mass = value;
      mass_given = true;
    } else {
      if (value <= 0.0)
        error->all(FLERR, "Fix pr/baro: erate (the strain-rate cap) must be > 0, got {}", value);
      strain_rate_cap = value;
    }
    iarg += 2;
  }
  if (!controlled[0] && !controlled[1])
    error->all(FLERR,
               "Fix pr/baro: no axis is stress controlled: give 'x SXX', 'y SYY', 'aniso P' or "
               "'iso P'");
  check_periodic_axes();

  update_imposed_mean();

  initial_length[0] = domain->xprd;
  initial_length[1] = domain->yprd;
  if (!mass_given) {
    // the paper's M = 0.3 sum_i m_i / L has L in its unit of length a (the largest diameter):
    // M = 0.3 sum_i m_i a / L is a mass, as M d^2 eps/dt^2 = sigma with a 2D stress needs
    double local[2] = {0.0, 0.0};    // sum of masses, largest diameter
    for (int i = 0; i < atom->nlocal; i++) {
      local[0] += atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
      if (atom->radius) local[1] = std::max(local[1], 2.0 * atom->radius[i]);
    }
    double total[2];
    MPI_Allreduce(&local[0], &total[0], 1, MPI_DOUBLE, MPI_SUM, world);
    MPI_Allreduce(&local[1], &total[1], 1, MPI_DOUBLE, MPI_MAX, world);
    if (total[0] <= 0.0 || total[1] <= 0.0)
      error->all(FLERR,
                 "Fix pr/baro: the default mass 0.3 sum(m) a/L needs the disks (masses and "
                 "diameters): define the fix after creating them, or give 'mass'");
    cell_mass = DEFAULT_MASS_FRACTION * total[0] * total[1] /
        std::sqrt(domain->xprd * domain->yprd);
  }

  box_change |= (controlled[0] ? BOX_CHANGE_X : 0) | (controlled[1] ? BOX_CHANGE_Y : 0);
  no_change_box = 1;
  restart_global = 1;
  vector_flag = 1;
  size_vector = 10;
  global_freq = 1;
  extvector = 0;

  // the contact part of sigma^M; the kinetic part is summed here from rmass and v
  id_virial = utils::strdup(std::string(id) + "_virial");
  modify->add_compute(fmt::format("{} all pressure NULL virial", id_virial));
}

/* ---------------------------------------------------------------------- */

FixPRBaro::~FixPRBaro()
{
  if (modify && id_virial) modify->delete_compute(id_virial);
  delete[] id_virial;
  // the cell stops deforming with this fix (as fix deform does)
  if (domain)
    for (int a = 0; a < NAXES; a++)
      if (controlled[a]) domain->h_rate[a] = domain->h_ratelo[a] = 0.0;
}

/* ----------------------------------------------------------------------
   strain engineering|true, inertia remap|pr|lab, kinetic yes|no, cap axis|area
------------------------------------------------------------------------- */

void FixPRBaro::parse_choice(const std::string &keyword, const std::string &value)
{
  if (keyword == "strain") {
    if (value != "engineering" && value != "true")
      error->all(FLERR, "Fix pr/baro: strain must be 'engineering' or 'true', got '{}'", value);
    strain_measure = value == "true" ? StrainMeasure::TRUE_STRAIN : StrainMeasure::ENGINEERING;
  } else if (keyword == "inertia") {
    if (value != "remap" && value != "pr" && value != "lab")
      error->all(FLERR, "Fix pr/baro: inertia must be 'remap', 'pr' or 'lab', got '{}'", value);
    inertia = value == "pr" ? Inertia::PARRINELLO_RAHMAN
                            : (value == "lab" ? Inertia::LAB : Inertia::REMAP);
  } else if (keyword == "cap") {
    if (value != "axis" && value != "area")
      error->all(FLERR, "Fix pr/baro: cap must be 'axis' or 'area', got '{}'", value);
    cap_measure = value == "area" ? CapMeasure::AREA : CapMeasure::AXIS;
  } else {
    if (value != "yes" && value != "no")
      error->all(FLERR, "Fix pr/baro: kinetic must be 'yes' or 'no', got '{}'", value);
    kinetic_term = value == "yes";
  }
}

/* ---------------------------------------------------------------------- */

int FixPRBaro::setmask()
{
  int mask = INITIAL_INTEGRATE | FINAL_INTEGRATE;
  if (inertia != Inertia::REMAP) mask |= POST_FORCE;
  return mask;
}

/* ---------------------------------------------------------------------- */

void FixPRBaro::init()
{
  check_periodic_axes();    // change_box may have changed the boundaries since the constructor
  for (int a = 0; a < NAXES; a++) {
    stress_variable_index[a] = -1;
    if (stress_variable[a].empty()) continue;
    const int ivar = input->variable->find(stress_variable[a].c_str());
    if (ivar < 0)
      error->all(FLERR, "Fix pr/baro: variable {} for the {} stress does not exist",
                 stress_variable[a], AXIS_NAME[a]);
    if (!input->variable->equalstyle(ivar))
      error->all(FLERR, "Fix pr/baro: variable {} for the {} stress must be equal-style",
                 stress_variable[a], AXIS_NAME[a]);
    stress_variable_index[a] = ivar;
  }
  update_imposed();
  publish_cell_rate();
  virial = modify->get_compute_by_id(id_virial);
  if (!virial) error->all(FLERR, "Fix pr/baro: its virial compute {} was deleted", id_virial);

  // sigma^M needs this step's velocities: every particle integrator must run before this fix
  const auto &fixes = modify->get_fix_list();
  bool after_this = false;
  for (const auto &ifix : fixes) {
    if (ifix == this) {
      after_this = true;
    } else if (after_this && ifix->time_integrate) {
      error->all(FLERR,
                 "Fix pr/baro must be defined after the time integration fix {} ({}): it "
                 "measures the stress with the velocities that fix completes in final_integrate",
                 ifix->id, ifix->style);
    }
  }
}

/* ----------------------------------------------------------------------
   a stress-controlled axis must be periodic: a fixed or shrink-wrapped boundary has no
   cell stress to control, and its length would still be changed
------------------------------------------------------------------------- */

void FixPRBaro::check_periodic_axes() const
{
  static const char BOUNDARY_LETTER[] = "pfsm";    // domain->boundary codes 0..3
  for (int a = 0; a < NAXES; a++)
    if (controlled[a] && !domain->periodicity[a])
      error->all(FLERR,
                 "Fix pr/baro: the {} axis is stress controlled but not periodic (boundary {}{}); "
                 "make it periodic or control only the periodic axes",
                 AXIS_NAME[a], BOUNDARY_LETTER[domain->boundary[a][0]],
                 BOUNDARY_LETTER[domain->boundary[a][1]]);
}

/* ---------------------------------------------------------------------- */

void FixPRBaro::setup(int vflag)
{
  cell_advanced_step = kinetic_step = -1;    // the velocities may have changed since a run
  peak_axis_rate = peak_areal_rate = 0.0;    // the peaks are those of this run
  measure_stress();
  virial->addstep(update->ntimestep + 1);
  if (inertia == Inertia::REMAP) return;
  // the cell's acceleration under this stress, for the frame term of the first step
  const double to_strain_acceleration = force->ftm2v / force->nktv2p;
  for (int a = 0; a < NAXES; a++)
    if (controlled[a])
      strain_acceleration[a] = effective_strain_acceleration(
          to_strain_acceleration *
              CohesiveDisk::strain_acceleration(coupled ? imposed_mean : imposed[a],
                                                coupled ? measured_mean : measured[a], cell_mass),
          strain_rate[a], cap_measure == CapMeasure::AXIS ? strain_rate_cap : 0.0);
  if (cap_measure == CapMeasure::AREA) cap_areal_rate();
  post_force(vflag);
}

/* ---------------------------------------------------------------------- */

void FixPRBaro::initial_integrate(int /*vflag*/)
{
  if (cell_advanced_step == update->ntimestep) return;    // fix nve/disk did it in its pass
  advance_cell();
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++) remap.apply(x[i]);
}

/* ----------------------------------------------------------------------
   folding into fix nve/disk (deforming_cell.h): with constant imposed stresses only, whose
   update does not depend on when in the step it runs (a v_name may read the positions)
------------------------------------------------------------------------- */

bool FixPRBaro::foldable() const
{
  return stress_variable_index[0] < 0 && stress_variable_index[1] < 0;
}

const CohesiveDisk::CellRemap &FixPRBaro::advance_cell()
{
  update_imposed();
  half_kick();
  deform_cell();
  cell_advanced_step = update->ntimestep;
  return remap;
}

void FixPRBaro::take_kinetic_sums(const double *local_kinetic)
{
  for (int a = 0; a < NAXES; a++) integrator_kinetic[a] = local_kinetic[a];
  kinetic_step = update->ntimestep;
}

/* ----------------------------------------------------------------------
   inertia pr|lab: the frame term of the peculiar velocities as a force, m (du/dt - F/m) of
   frame_acceleration, with Ldot of the half-kicked cell and Lddot of the last half kick (one
   step old: the stress of this step is measured in final_integrate). The lab frame's fixed
   point is the centre of mass of the disks (positions as wrapped in the cell), so that the
   frame term exerts no net force.
------------------------------------------------------------------------- */

void FixPRBaro::post_force(int /*vflag*/)
{
  double ldot_over_l[NAXES] = {0.0, 0.0}, lddot_over_l[NAXES] = {0.0, 0.0};
  for (int a = 0; a < NAXES; a++) {
    if (!controlled[a]) continue;
    const double length = domain->prd[a];
    ldot_over_l[a] = cell_length_rate(a) / length;
    lddot_over_l[a] = length_acceleration(strain_acceleration[a], strain_rate[a], initial_length[a],
                                          length, strain_measure) /
        length;
  }

  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  double centre[NAXES] = {0.0, 0.0};
  if (inertia == Inertia::LAB) {
    double local[NAXES + 1] = {0.0, 0.0, 0.0}, sum[NAXES + 1];
    for (int i = 0; i < nlocal; i++) {
      const double m = rmass ? rmass[i] : mass[type[i]];
      for (int a = 0; a < NAXES; a++) local[a] += m * x[i][a];
      local[NAXES] += m;
    }
    MPI_Allreduce(local, sum, NAXES + 1, MPI_DOUBLE, MPI_SUM, world);
    for (int a = 0; a < NAXES; a++) centre[a] = sum[a] / sum[NAXES];
  }
  // force = mass * acceleration / ftm2v
  for (int i = 0; i < nlocal; i++) {
    const double m = (rmass ? rmass[i] : mass[type[i]]) / force->ftm2v;
    for (int a = 0; a < NAXES; a++)
      f[i][a] += m * CohesiveDisk::frame_acceleration(inertia, ldot_over_l[a], lddot_over_l[a],
                                                      x[i][a] - centre[a], v[i][a]);
  }
}

/* ---------------------------------------------------------------------- */

void FixPRBaro::final_integrate()
{
  measure_stress();
  update_imposed();
  half_kick();
  virial->addstep(update->ntimestep + 1);
}

/* ----------------------------------------------------------------------
   sigma^M_aa (eq. (cell)), over every disk, in pressure units
------------------------------------------------------------------------- */

void FixPRBaro::measure_stress()
{
  virial->compute_vector();

  double **v = atom->v;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int *type = atom->type;
  double local_kinetic[NAXES] = {0.0, 0.0};
  if (kinetic_step == update->ntimestep) {    // summed by fix nve/disk in its second half kick
    for (int a = 0; a < NAXES; a++) local_kinetic[a] = integrator_kinetic[a];
  } else {
    for (int i = 0; i < atom->nlocal; i++) {
      const double m = rmass ? rmass[i] : mass[type[i]];
      for (int a = 0; a < NAXES; a++) local_kinetic[a] += m * v[i][a] * v[i][a];
    }
  }
  double kinetic[NAXES];
  MPI_Allreduce(local_kinetic, kinetic, NAXES, MPI_DOUBLE, MPI_SUM, world);

  const double area = domain->xprd * domain->yprd;
  const double to_pressure = force->mvv2e * force->nktv2p;
  double measured_sum = 0.0;
  int ncontrolled = 0;
  for (int a = 0; a < NAXES; a++) {
    const double kinetic_sum = kinetic_term ? to_pressure * kinetic[a] : 0.0;
    measured[a] = CohesiveDisk::measured_stress(kinetic_sum, area, virial->vector[a]);
    if (controlled[a]) {
      measured_sum += measured[a];
      ncontrolled++;
    }
  }
  measured_mean =
      coupled ? CohesiveDisk::mean_stress(measured[0], measured[1]) : measured_sum / ncontrolled;
}

/* ----------------------------------------------------------------------
   eps_dot_a += dt/2 (sigma^I_aa - sigma^M_aa)/M, then the cap; iso: eps_dot += dt/2
   (P - sigma^M_mean)/M, the same for both axes
------------------------------------------------------------------------- */

void FixPRBaro::half_kick()
{
  // stress/M in pressure units per mass -> strain per time^2
  const double to_strain_acceleration = force->ftm2v / force->nktv2p;
  const double half_dt = 0.5 * update->dt;
  const double axis_cap = cap_measure == CapMeasure::AXIS ? strain_rate_cap : 0.0;
  for (int a = 0; a < NAXES; a++) {
    if (!controlled[a]) continue;
    if (coupled && a > 0) {
      strain_rate[a] = strain_rate[0];
      strain_acceleration[a] = strain_acceleration[0];
      continue;
    }
    const double stress_over_mass =
        CohesiveDisk::strain_acceleration(coupled ? imposed_mean : imposed[a],
                                          coupled ? measured_mean : measured[a], cell_mass);
    const double acceleration = to_strain_acceleration * stress_over_mass;
    strain_rate[a] = capped_strain_rate(
        strain_rate[a] + half_dt * to_strain_acceleration * stress_over_mass, axis_cap);
    strain_acceleration[a] = effective_strain_acceleration(acceleration, strain_rate[a], axis_cap);
  }
  if (cap_measure == CapMeasure::AREA) cap_areal_rate();
  for (int a = 0; a < NAXES; a++)
    if (controlled[a]) peak_axis_rate = std::max(peak_axis_rate, std::fabs(strain_rate[a]));
  peak_areal_rate = std::max(peak_areal_rate, std::fabs(areal_rate()));
}

/* ----------------------------------------------------------------------
   cap area: every axis's strain rate scaled by one factor so that |Adot/A| <= erate; while
   the cap holds, an axis whose acceleration pushes its rate further has none
------------------------------------------------------------------------- */

void FixPRBaro::cap_areal_rate()
{
  const double factor = CohesiveDisk::areal_cap_factor(areal_rate(), strain_rate_cap);
  if (factor >= 1.0) return;
  for (int a = 0; a < NAXES; a++) {
    if (!controlled[a]) continue;
    strain_rate[a] *= factor;
    if (strain_acceleration[a] * strain_rate[a] > 0.0) strain_acceleration[a] = 0.0;
  }
}

/* ----------------------------------------------------------------------
   -Adot/A = -sum_a Ldot_a/L_a of the cell now
------------------------------------------------------------------------- */

double FixPRBaro::areal_rate() const
{
  double ldot[NAXES], length[NAXES];
  for (int a = 0; a < NAXES; a++) {
    ldot[a] = controlled[a] ? cell_length_rate(a) : 0.0;
    length[a] = domain->prd[a];
  }
  return CohesiveDisk::areal_strain_rate(ldot, length, NAXES);
}

/* ----------------------------------------------------------------------
   L_a += Ldot_a dt about the cell centre, and the remap of the positions that goes with it
   (CellRemap: fix press/berendsen's x2lamda, new box, lamda2x in one pass, with their
   arithmetic), applied by initial_integrate or by the integrator
------------------------------------------------------------------------- */

void FixPRBaro::deform_cell()
{
  for (int a = 0; a < NAXES; a++) {
    remap.deformed[a] = controlled[a];
    remap.old_lo[a] = domain->boxlo[a];
    remap.old_inverse_length[a] = domain->h_inv[a];
    if (!controlled[a]) continue;
    const double centre = 0.5 * (domain->boxlo[a] + domain->boxhi[a]);
    const double length = domain->boxhi[a] - domain->boxlo[a] +
        update->dt * cell_length_rate(a);
    if (length <= 0.0)
      error->one(FLERR, "Fix pr/baro: the {} length of the cell became {}: the cell collapsed",
                 AXIS_NAME[a], length);
    domain->boxlo[a] = centre - 0.5 * length;
    domain->boxhi[a] = centre + 0.5 * length;
  }
  domain->set_global_box();
  domain->set_local_box();
  for (int a = 0; a < NAXES; a++) {
    remap.lo[a] = domain->boxlo[a];
    remap.length[a] = domain->h[a];
  }
  publish_cell_rate();
}

/* ----------------------------------------------------------------------
   domain->h_rate = Ldot of the controlled axes (the box changes about its centre: the lower
   bound moves at -Ldot/2), as fix deform does: pair cohesive/disk adds the affine relative
   velocity Ldot/L (x_j - x_i) to the contact kinematics, so that the contact damping and the
   tangential history see the homogeneous deformation, and the cell's motion is damped.
------------------------------------------------------------------------- */

void FixPRBaro::publish_cell_rate()
{
  for (int a = 0; a < NAXES; a++) {
    if (!controlled[a]) continue;
    domain->h_rate[a] = cell_length_rate(a);
    domain->h_ratelo[a] = -0.5 * domain->h_rate[a];
  }
}

/* ----------------------------------------------------------------------
   Ldot of axis a from its strain rate in the chosen strain measure
------------------------------------------------------------------------- */

double FixPRBaro::cell_length_rate(int a) const
{
  return length_rate(strain_rate[a], initial_length[a], domain->prd[a], strain_measure);
}

/* ----------------------------------------------------------------------
   the cell's state: the coupling, strain rates, L0, M (the stress is measured again at setup)
------------------------------------------------------------------------- */

void FixPRBaro::write_restart(FILE *fp)
{
  const double list[RESTART_SIZE] = {RESTART_TAG,    coupled ? 1.0 : 0.0, strain_rate[0],
                                     strain_rate[1], initial_length[0],   initial_length[1],
                                     cell_mass};
  if (comm->me == 0) {
    const int size = RESTART_SIZE * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), RESTART_SIZE, fp);
  }
}

void FixPRBaro::restart(char *buf)
{
  const auto *list = reinterpret_cast<const double *>(buf);
  if (list[0] != RESTART_TAG)
    error->all(FLERR,
               "Fix pr/baro {}: the restart file was written by an older fix pr/baro (restart "
               "format 1), which this version does not read; define the fix with another ID to "
               "start the cell afresh",
               id);
  const bool written_coupled = list[1] != 0.0;
  if (written_coupled != coupled)
    error->all(FLERR,
               "Fix pr/baro {}: the restart file holds a cell under {} control, the fix now asks "
               "for {}: define it with the same coupling, or with another ID to start afresh",
               id, written_coupled ? "iso (coupled)" : "per-axis (x, y, aniso)",
               coupled ? "iso (coupled)" : "per-axis (x, y, aniso)");
  const double *rate = list + 2;
  const double *length = rate + NAXES;
  for (int a = 0; a < NAXES; a++) {
    strain_rate[a] = controlled[a] ? rate[a] : 0.0;
    initial_length[a] = length[a];
  }
  if (!mass_given) cell_mass = length[NAXES];
}

/* ----------------------------------------------------------------------
   the imposed stresses given as v_name: their values now (equal-style variables may use
   computes, hence the clear/add of their invocation steps, as fix adapt does)
------------------------------------------------------------------------- */

void FixPRBaro::update_imposed()
{
  bool any = false;
  for (int a = 0; a < NAXES; a++) any |= stress_variable_index[a] >= 0;
  if (!any) return;
  modify->clearstep_compute();
  for (int a = 0; a < NAXES; a++) {
    if (stress_variable_index[a] < 0) continue;
    imposed[a] = input->variable->compute_equal(stress_variable_index[a]);
    if (!std::isfinite(imposed[a]))
      error->all(FLERR, "Fix pr/baro: variable {} gave the {} stress {}", stress_variable[a],
                 AXIS_NAME[a], imposed[a]);
  }
  modify->addstep_compute(update->ntimestep + 1);
  update_imposed_mean();
}

void FixPRBaro::update_imposed_mean()
{
  int ncontrolled = 0;
  double sum = 0.0;
  for (int a = 0; a < NAXES; a++)
    if (controlled[a]) {
      sum += imposed[a];
      ncontrolled++;
    }
  imposed_mean = sum / ncontrolled;
}

/* ----------------------------------------------------------------------
   [1..10] = eps_dot_x, eps_dot_y, sigma^M_xx, sigma^M_yy, L_x, L_y, the imposed mean stress,
   the areal rate -Adot/A, the peaks of |eps_dot_a| and |Adot/A| since the run started
------------------------------------------------------------------------- */

double FixPRBaro::compute_vector(int n)
{
  switch (n) {
    case 0:
    case 1:
      return strain_rate[n];
    case 2:
    case 3:
      return measured[n - 2];
    case 4:
      return domain->xprd;
    case 5:
      return domain->yprd;
    case 6:
      return imposed_mean;
    case 7:
      return areal_rate();
    case 8:
      return peak_axis_rate;
    default:
      return peak_areal_rate;
  }
}

/* ----------------------------------------------------------------------
   "pressure": imposed mean stress, "measured_pressure": measured mean stress, both over the
   controlled axes (for compute cohesive/equilibrium)
------------------------------------------------------------------------- */

void *FixPRBaro::extract(const char *str, int &dim)
{
  dim = 0;
  if (std::strcmp(str, "pressure") == 0) return &imposed_mean;
  if (std::strcmp(str, "measured_pressure") == 0) return &measured_mean;
  return nullptr;
}
