/* ----------------------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Kick-drift-kick (velocity Verlet) for an SPH solid whose density and stress are
// advanced like positions, from the half-step velocity:
//   v(n+1/2) = v(n) + dt/2 a(n);  x(n+1) = x(n) + dt v(n+1/2)
//   rho(n+1), sigma(n+1) from L(x(n+1), v(n+1/2))      [pre_force, before the force pass]
//   a(n+1) from x, rho, sigma at n+1;  v(n+1) = v(n+1/2) + dt/2 a(n+1)
// The state update runs in the order the physics needs: Jaumann-Hooke, then shrinkage
// (fix sph/shrink, and the drying of fix sph/moisture), then the tensile damage check (fix
// sph/damage).

#include "fix_sph_solid.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_sph_damage.h"
#include "fix_sph_moisture.h"
#include "fix_sph_shrink.h"
#include "force.h"
#include "modify.h"
#include "pair_sph_solid.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace SPHSoil;

namespace {
constexpr double DEFAULT_CFL = 0.3;    // dt = cfl h / c (Monaghan's 0.3 with viscosity)
}

/* ----------------------------------------------------------------------
   fix ID group sph/solid [cfl C]
------------------------------------------------------------------------- */

FixSPHSolid::FixSPHSolid(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), dtv(0.0), dtf(0.0), cfl(DEFAULT_CFL), pair(nullptr),
    rate_scaled_groupbits(0)
{
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "cfl") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/solid cfl", error);
      cfl = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(cfl > 0.0 && cfl <= 1.0))
        error->all(FLERR, "Fix sph/solid: cfl {} must lie in (0, 1]", arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "Fix sph/solid: unknown keyword {}", arg[iarg]);
    }
  }

  time_integrate = 1;
  scalar_flag = 1;
  global_freq = 1;
  extscalar = 0;
}

/* ---------------------------------------------------------------------- */

int FixSPHSolid::setmask()
{
  return INITIAL_INTEGRATE | PRE_FORCE | FINAL_INTEGRATE;
}

/* ---------------------------------------------------------------------- */

void FixSPHSolid::init()
{
  if (!atom->style_match("sph/solid"))
    error->all(FLERR, "Fix sph/solid requires atom_style sph/solid");
  pair = dynamic_cast<PairSPHSolid *>(force->pair_match("^sph/solid", 0));
  if (!pair) error->all(FLERR, "Fix sph/solid requires pair_style sph/solid");
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix sph/solid does not support run_style respa");

  shrinks.clear();
  for (auto &fix : modify->get_fix_by_style("^sph/shrink"))
    shrinks.push_back(dynamic_cast<FixSPHShrink *>(fix));
  shrink_increments.assign(shrinks.size(), 0.0);
  moistures.clear();
  for (auto &fix : modify->get_fix_by_style("^sph/moisture"))
    moistures.push_back(dynamic_cast<FixSPHMoisture *>(fix));
  drying_increments.assign(moistures.size(), nullptr);
  damages.clear();
  for (auto &fix : modify->get_fix_by_style("^sph/damage"))
    damages.push_back(dynamic_cast<FixSPHDamage *>(fix));
  rate_scaled_groupbits = 0;
  for (auto &dmg : damages)
    if (dmg->scales_rate_by_damage()) rate_scaled_groupbits |= dmg->groupbit;
  // one damage rule per particle
  int overlap = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    int rules = 0;
    for (auto &dmg : damages)
      if (atom->mask[i] & dmg->groupbit) rules++;
    if (rules > 1) overlap = 1;
  }
  int any_overlap = 0;
  MPI_Allreduce(&overlap, &any_overlap, 1, MPI_INT, MPI_MAX, world);
  if (any_overlap)
    error->all(FLERR,
               "Fix sph/solid {}: the groups of two sph/damage fixes share atoms; give "
               "each atom one damage rule",
               id);

  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
  check_timestep();
}

/* ----------------------------------------------------------------------
   dt_stable = cfl h / c_max with c = sqrt((K + 4G/3) / rho0), the P-wave speed
------------------------------------------------------------------------- */

double FixSPHSolid::stable_timestep() const
{
  auto p = dynamic_cast<PairSPHSolid *>(force->pair_match("^sph/solid", 0));
  if (!p) return 0.0;
  const double c = p->max_sound_speed();
  return c > 0.0 ? cfl * p->smoothing_length() / c : 0.0;
}

/* ---------------------------------------------------------------------- */

void FixSPHSolid::check_timestep()
{
  const double stable = stable_timestep();
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "Fix {} {}: P-wave speed {:.6g}, h {:.6g}, stable timestep "
                   "{:.6g} (cfl {}), timestep {:.6g}\n",
                   style, id, pair->max_sound_speed(), pair->smoothing_length(), stable, cfl,
                   update->dt);
  if (update->dt > stable)
    error->all(FLERR,
               "Fix sph/solid {}: timestep {:.6g} exceeds the stable timestep {:.6g} = "
               "cfl h / c with cfl {}, h {:.6g}, c {:.6g}; lower the timestep",
               id, update->dt, stable, cfl, pair->smoothing_length(), pair->max_sound_speed());
}

/* ---------------------------------------------------------------------- */

void FixSPHSolid::initial_integrate(int /*vflag*/)
{
  const int blown = drift_loop();
  if (blown >= 0) report_blow_up(blown, "moves more than a smoothing length in one step");
}

/* ----------------------------------------------------------------------
   half kick and drift of local atoms [from, to).  A particle crossing more
   than a smoothing length in one step (or a non-finite velocity, which
   fails the same test) means the run has blown up: returns the last such
   atom, or -1, so that the run stops before the dumps fill with garbage
------------------------------------------------------------------------- */

int FixSPHSolid::drift_atoms(int from, int to)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  const double limit = pair->smoothing_length() * pair->smoothing_length();
  int blown = -1;
  for (int i = from; i < to; i++)
    if (mask[i] & groupbit) {
      const double dtfm = dtf / rmass[i];
      for (int k = 0; k < 3; k++) {
        v[i][k] += dtfm * f[i][k];
        x[i][k] += dtv * v[i][k];
      }
      const double step_sq =
          dtv * dtv * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
      if (!(step_sq < limit)) blown = MAX(blown, i);
    }
  return blown;
}

int FixSPHSolid::drift_loop()
{
  return drift_atoms(0, atom->nlocal);
}

/* ---------------------------------------------------------------------- */

void FixSPHSolid::report_blow_up(int i, const char *what)
{
  const double *v = atom->v[i];
  error->one(FLERR,
             "Fix sph/solid {}: atom {} {} at step {} (velocity {:.4g} {:.4g} {:.4g}, "
             "density {:.4g}); the run is unstable: lower the timestep (now {:.4g}, stable "
             "{:.4g}) or check the loading",
             id, atom->tag[i], what, update->ntimestep, v[0], v[1], v[2], atom->rho[i], update->dt,
             stable_timestep());
}

/* ---------------------------------------------------------------------- */

void FixSPHSolid::pre_force(int /*vflag*/)
{
  // with several sph/solid fixes the gradient pass runs once per step
  if (pair->gradient_step() != update->ntimestep) pair->compute_velocity_gradient();
  advance_state();
}

/* ---------------------------------------------------------------------- */

void FixSPHSolid::advance_state()
{
  for (std::size_t k = 0; k < shrinks.size(); k++) shrink_increments[k] = shrinks[k]->increment();
  for (std::size_t k = 0; k < moistures.size(); k++)
    drying_increments[k] = moistures[k]->shrinkage_increments();
  velocity_gradients = pair->velocity_gradients();
  // no error may leave a thread of fix sph/solid/omp: a blow-up is reported after the loop
  int bad_density = -1, bad_stress = -1;
  advance_loop(bad_density, bad_stress);
  if (bad_density >= 0) report_blow_up(bad_density, "has a non-positive or non-finite density");
  if (bad_stress >= 0) report_blow_up(bad_stress, "has a non-finite stress");
  for (auto &dmg : damages) {
    dmg->prepare_update(groupbit);
    damage_loop(dmg);
  }
}

/* ----------------------------------------------------------------------
   density and stress of local atoms [from, to) over the step: continuity,
   the Jaumann-Hooke update and the shrinkage; the last atom with a bad
   density or stress, or -1
------------------------------------------------------------------------- */

void FixSPHSolid::advance_atoms(int from, int to, int &bad_density, int &bad_stress)
{
  double **stress = atom->smd_stress;
  double *rho = atom->rho;
  const double *drho = atom->drho;
  const double *damage = atom->damage;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const bool continuity = pair->continuity();
  const int nshrinks = shrinks.size();
  const double *increments = shrink_increments.data();
  const int nmoistures = moistures.size();

  for (int i = from; i < to; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (continuity) rho[i] += dtv * drho[i];

    const ElasticMaterial &m = pair->material(type[i]);
    const double *g = velocity_gradients[i];
    const double L[3][3] = {{g[0], g[1], g[2]}, {g[3], g[4], g[5]}, {g[6], g[7], g[8]}};
    // the paper's rule scales the rate by 1 - d (eq. 10); the crack band advances the
    // effective stress at the intact stiffness
    const double intact = mask[i] & rate_scaled_groupbits ? 1.0 - damage[i] : 1.0;
    jaumann_hooke_update(L, dtv, m.bulk_modulus(), m.shear_modulus(), intact, stress[i]);
    if (!(rho[i] > 0.0)) bad_density = MAX(bad_density, i);
    if (!std::isfinite(stress[i][0] + stress[i][1] + stress[i][2] + stress[i][3] + stress[i][4] +
                       stress[i][5]))
      bad_stress = MAX(bad_stress, i);

    for (int k = 0; k < nshrinks; k++)
      if (mask[i] & shrinks[k]->groupbit)
        add_shrinkage(shrinks[k]->modulus(type[i]), increments[k], intact, stress[i]);
    for (int k = 0; k < nmoistures; k++)
      if (drying_increments[k] && (mask[i] & moistures[k]->groupbit))
        add_shrinkage(moistures[k]->modulus(type[i]), drying_increments[k][i], intact, stress[i]);
  }
}

void FixSPHSolid::advance_loop(int &bad_density, int &bad_stress)
{
  advance_atoms(0, atom->nlocal, bad_density, bad_stress);
}

void FixSPHSolid::damage_loop(FixSPHDamage *damage)
{
  damage->update(0, atom->nlocal, groupbit);
}

/* ----------------------------------------------------------------------
   second half kick of local atoms [from, to)
------------------------------------------------------------------------- */

void FixSPHSolid::kick_atoms(int from, int to)
{
  double **v = atom->v;
  double **f = atom->f;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  for (int i = from; i < to; i++)
    if (mask[i] & groupbit) {
      const double dtfm = dtf / rmass[i];
      for (int k = 0; k < 3; k++) v[i][k] += dtfm * f[i][k];
    }
}

void FixSPHSolid::kick_loop()
{
  kick_atoms(0, atom->nlocal);
}

/* ---------------------------------------------------------------------- */

void FixSPHSolid::final_integrate()
{
  kick_loop();
}

/* ---------------------------------------------------------------------- */

void FixSPHSolid::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
  check_timestep();
}

/* ---------------------------------------------------------------------- */

double FixSPHSolid::compute_scalar()
{
  return stable_timestep();
}
