/* ----------------------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Shrinkage loading of the paper's section 3: a linear contraction eps_s that grows along a
// linear ramp to its target, applied as an isotropic tensile stress increment.  Fix
// sph/solid applies the increment after the Jaumann-Hooke update and before the damage
// check; this fix keeps the ramp and its progress (thermo output, restart files).  With
// 'control kinetic R' the ramp becomes a rate that holds while the group moves: loading goes
// on at the ramp's rate only while its kinetic energy stays below R times its strain energy,
// so the shrinkage grows while the layer is in equilibrium and waits while a crack runs
// (law hold), or slows to R over the ratio of its rate (law scale, sph_control.h).  With
// 'steady M' the kinetic energy counted is that of the motion departing from each atom's
// running mean velocity over M: a layer that slips on its base at the rate its shrinkage
// drives is in equilibrium, though it moves.  With 'smooth S' the rate recovers along a lag
// over S (it falls at once), so that the rate does not beat with the ringing it measures.
// With 'taper T' the rate falls to zero over the ramp's last T, so that the layer is not left
// moving at the rate the shrinkage drove when it stops (sph_ramp.h).

#include "fix_sph_shrink.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_sph_damage.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "pair_sph_solid.h"
#include "sph_ramp.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace SPHSoil;

namespace {
constexpr double DEFAULT_TARGET_STRAIN = 0.05;    // the paper's 5 % contraction
constexpr int DEFAULT_CHECK_EVERY = 10;           // steps between the control's checks
enum { APPLIED = 0, ENERGY_RATIO, HELD_SHARE, FORCED_RESUMES, NVALUES };
constexpr int NSTATE = 8;    // restart values
// hold_start while no hold runs: no simulated time (a sentinel that survives fast-math,
// unlike a NaN)
constexpr double NO_HOLD = -std::numeric_limits<double>::max();
}    // namespace

/* ----------------------------------------------------------------------
   fix ID group sph/shrink ramp steps N | ramp time T [strain eps] [rule paper|eigenstrain]
       [taper T]
       [control kinetic R [every N] [hold T] [law hold|scale] [steady M] [smooth S]]
------------------------------------------------------------------------- */

FixSPHShrink::FixSPHShrink(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), target_strain(DEFAULT_TARGET_STRAIN), ramp_by_time(0), ramp_length(0.0),
    taper(0.0), rule(ShrinkageRule::PAPER), started(0), ramp_start(0.0), applied_strain(0.0),
    kinetic_ratio(0.0), check_every(DEFAULT_CHECK_EVERY), max_hold(-1.0), law(ControlLaw::HOLD),
    withheld(0.0), hold_start(NO_HOLD), last_ratio(0.0), steps_held(0.0), steps_loaded(0.0),
    forced_resumes(0.0), steady_memory(0.0), smoothing(0.0), mean_velocity(nullptr),
    increment_step(-1), step_increment(0.0), pair(nullptr)
{
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "ramp") == 0) {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix sph/shrink ramp", error);
      if (strcmp(arg[iarg + 1], "steps") == 0) {
        ramp_by_time = 0;
        ramp_length = utils::bnumeric(FLERR, arg[iarg + 2], false, lmp);
      } else if (strcmp(arg[iarg + 1], "time") == 0) {
        ramp_by_time = 1;
        ramp_length = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      } else {
        error->all(FLERR, "Fix sph/shrink: ramp {} must be 'steps' or 'time'", arg[iarg + 1]);
      }
      if (!(ramp_length > 0.0))
        error->all(FLERR, "Fix sph/shrink: ramp length {} must be > 0", arg[iarg + 2]);
      iarg += 3;
    } else if (strcmp(arg[iarg], "strain") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/shrink strain", error);
      target_strain = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(target_strain > 0.0 && target_strain < 1.0))
        error->all(FLERR, "Fix sph/shrink: strain {} must lie in (0, 1)", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "taper") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/shrink taper", error);
      taper = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(taper >= 0.0) || !std::isfinite(taper))
        error->all(FLERR, "Fix sph/shrink: taper {} must be >= 0 (0: none)", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "rule") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/shrink rule", error);
      if (!shrinkage_rule_named(arg[iarg + 1], rule))
        error->all(FLERR, "Fix sph/shrink: rule {} must be 'paper' or 'eigenstrain'",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "control") == 0) {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix sph/shrink control", error);
      if (strcmp(arg[iarg + 1], "kinetic") != 0)
        error->all(FLERR, "Fix sph/shrink: control {} must be 'kinetic'", arg[iarg + 1]);
      kinetic_ratio = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (!(kinetic_ratio > 0.0 && kinetic_ratio <= 1.0))
        error->all(FLERR, "Fix sph/shrink: control kinetic ratio {} must lie in (0, 1]",
                   arg[iarg + 2]);
      iarg += 3;
      while (iarg < narg) {
        if (strcmp(arg[iarg], "every") == 0) {
          if (iarg + 2 > narg)
            utils::missing_cmd_args(FLERR, "fix sph/shrink control every", error);
          check_every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
          if (check_every < 1)
            error->all(FLERR, "Fix sph/shrink: control every {} must be >= 1", arg[iarg + 1]);
          iarg += 2;
        } else if (strcmp(arg[iarg], "hold") == 0) {
          if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/shrink control hold", error);
          max_hold = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
          if (!(max_hold > 0.0) || !std::isfinite(max_hold))
            error->all(FLERR, "Fix sph/shrink: control hold {} must be > 0", arg[iarg + 1]);
          iarg += 2;
        } else if (strcmp(arg[iarg], "law") == 0) {
          if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/shrink control law", error);
          if (!control_law_named(arg[iarg + 1], law))
            error->all(FLERR, "Fix sph/shrink: control law {} must be 'hold' or 'scale'",
                       arg[iarg + 1]);
          iarg += 2;
        } else if (strcmp(arg[iarg], "steady") == 0) {
          if (iarg + 2 > narg)
            utils::missing_cmd_args(FLERR, "fix sph/shrink control steady", error);
          steady_memory = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
          if (!(steady_memory > 0.0) || !std::isfinite(steady_memory))
            error->all(FLERR, "Fix sph/shrink: control steady {} must be > 0", arg[iarg + 1]);
          iarg += 2;
        } else if (strcmp(arg[iarg], "smooth") == 0) {
          if (iarg + 2 > narg)
            utils::missing_cmd_args(FLERR, "fix sph/shrink control smooth", error);
          smoothing = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
          if (!(smoothing >= 0.0) || !std::isfinite(smoothing))
            error->all(FLERR, "Fix sph/shrink: control smooth {} must be >= 0 (0: none)",
                       arg[iarg + 1]);
          iarg += 2;
        } else {
          break;
        }
      }
    } else {
      error->all(FLERR, "Fix sph/shrink: unknown keyword {}", arg[iarg]);
    }
  }
  if (ramp_length == 0.0)
    error->all(FLERR, "Fix sph/shrink: the ramp is required ('ramp steps N' or 'ramp time T')");
  // the rate falls from the ramp's: a taper longer than the ramp would start before it
  if (taper > ramp_length)
    error->all(FLERR, "Fix sph/shrink: taper {} must be no longer than the ramp ({} {})", taper,
               ramp_length, ramp_by_time ? "time units" : "steps");

  restart_global = 1;
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = NVALUES;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;
  if (kinetic_ratio > 0.0) nevery = check_every;

  if (steady_memory > 0.0) {
    // the mean velocities move with the atoms, go into restart files and dumps (f_ID[1-3])
    restart_peratom = 1;
    create_attribute = 1;
    peratom_flag = 1;
    size_peratom_cols = 3;
    peratom_freq = 1;    // the means as of the last check
    FixSPHShrink::grow_arrays(atom->nmax);
    atom->add_callback(Atom::GROW);
    atom->add_callback(Atom::RESTART);
    // read_restart's atoms start from their velocity, unless the file holds their means
    for (int i = 0; i < atom->nlocal; i++) FixSPHShrink::set_arrays(i);
  }
}

/* ---------------------------------------------------------------------- */

FixSPHShrink::~FixSPHShrink()
{
  if (mean_velocity) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
    memory->destroy(mean_velocity);
  }
}

/* ---------------------------------------------------------------------- */

int FixSPHShrink::setmask()
{
  return kinetic_ratio > 0.0 ? END_OF_STEP : 0;
}

/* ---------------------------------------------------------------------- */

void FixSPHShrink::init()
{
  pair = dynamic_cast<PairSPHSolid *>(force->pair_match("^sph/solid", 0));
  if (!pair) error->all(FLERR, "Fix sph/shrink requires pair_style sph/solid");
  if (modify->get_fix_by_style("^sph/solid").empty())
    error->all(FLERR, "Fix sph/shrink requires fix sph/solid, which applies the shrinkage");
  moduli.assign(atom->ntypes + 1, 0.0);
  for (int t = 1; t <= atom->ntypes; t++)
    if (pair->material(t).youngs_modulus > 0.0)
      moduli[t] = shrinkage_modulus(rule, pair->material(t));
  bounded_damage.clear();
  for (auto &fix : modify->get_fix_by_style("^sph/damage")) {
    auto damage = dynamic_cast<FixSPHDamage *>(fix);
    if (damage && damage->bounds_crack_speed()) bounded_damage.push_back(damage);
  }
  // the default hold: as long as the ramp
  if (max_hold < 0.0) max_hold = ramp_by_time ? ramp_length : ramp_length * update->dt;

  // what the target means for a free body: the paper's rule contracts it by (1 - 2 nu) eps_s
  if (comm->me != 0) return;
  for (int t = 1; t <= atom->ntypes; t++) {
    if (!(moduli[t] > 0.0)) continue;
    const double free = target_strain * moduli[t] / (3.0 * pair->material(t).bulk_modulus());
    utils::logmesg(lmp,
                   "Fix sph/shrink {}: rule {}, target eps_s {}: a free body of type {} "
                   "contracts by {:.4g} ({:.3g} %){}\n",
                   id, shrinkage_rule_name(rule), target_strain, t, free, 100.0 * free,
                   rule == ShrinkageRule::PAPER ? " = (1 - 2 nu) eps_s" : "");
  }
  if (taper > 0.0)
    utils::logmesg(lmp,
                   "Fix sph/shrink {}: the rate falls to zero over the ramp's last {:.6g} {}, "
                   "which reaches its target {:.6g} {} later than the untapered ramp (without "
                   "control)\n",
                   id, taper, ramp_by_time ? "time units" : "steps", 0.5 * taper,
                   ramp_by_time ? "time units" : "steps");
  if (kinetic_ratio > 0.0)
    utils::logmesg(lmp,
                   "Fix sph/shrink {}: control kinetic {} every {} steps, law {}, holds of "
                   "at most {:.6g} time units\n",
                   id, kinetic_ratio, check_every, control_law_name(law), max_hold);
  if (kinetic_ratio > 0.0 && smoothing > 0.0) {
    utils::logmesg(lmp,
                   "Fix sph/shrink {}: the rate falls with the law at once and recovers along "
                   "a lag over {:.6g} time units\n",
                   id, smoothing);
    if (!(check_every * update->dt < smoothing))
      error->warning(FLERR,
                     "Fix sph/shrink: control smooth {} is no longer than the {} steps "
                     "between checks: the rate follows the law at once",
                     smoothing, check_every);
  }
  if (steady_memory > 0.0) {
    utils::logmesg(lmp,
                   "Fix sph/shrink {}: kinetic energy of the departure from each atom's "
                   "mean velocity over {:.6g} time units (steady motion is not counted)\n",
                   id, steady_memory);
    if (steady_memory < check_every * update->dt)
      error->warning(FLERR,
                     "Fix sph/shrink: control steady {} is shorter than the {} steps "
                     "between checks: the measure is the velocity's change between checks",
                     steady_memory, check_every);
  }
}

/* ---------------------------------------------------------------------- */

void FixSPHShrink::setup(int /*vflag*/)
{
  if (!started) {
    started = 1;
    ramp_start = ramp_by_time ? now() : (double) update->ntimestep;
    start_mean_velocity();
  }
  if (kinetic_ratio > 0.0) last_ratio = energy_ratio();
}

/* ---------------------------------------------------------------------- */

double FixSPHShrink::now() const
{
  return update->atime + (update->ntimestep - update->atimestep) * update->dt;
}

/* ---------------------------------------------------------------------- */

double FixSPHShrink::elapsed() const
{
  if (ramp_by_time) return now() - ramp_start;
  return (double) update->ntimestep - ramp_start;
}

/* ----------------------------------------------------------------------
   the step's increment, computed once whoever asks first: without control
   along the ramp, with control at the share of the ramp's rate not withheld
------------------------------------------------------------------------- */

double FixSPHShrink::increment()
{
  if (increment_step == update->ntimestep) return step_increment;
  increment_step = update->ntimestep;
  double target;
  if (kinetic_ratio > 0.0) {
    const double rate = target_strain / ramp_length;    // per step or per time unit
    const double step = ramp_by_time ? rate * update->dt : rate;
    const double tapered = taper_share(target_strain - applied_strain, rate, taper);
    target = MIN(target_strain, applied_strain + (1.0 - withheld) * tapered * step);
    if (applied_strain < target_strain) {
      steps_held += withheld;
      steps_loaded += 1.0 - withheld;
    }
  } else {
    target = tapered_ramp_strain(elapsed(), ramp_length, target_strain, taper);
  }
  step_increment = target - applied_strain;
  applied_strain = target;
  return step_increment;
}

/* ----------------------------------------------------------------------
   kinetic over strain energy of the group; moving without strain energy
   counts as above the control's ratio
------------------------------------------------------------------------- */

double FixSPHShrink::energy_ratio()
{
  return pair->kinetic_over_strain_energy(groupbit, 1.0 / kinetic_ratio, mean_velocity);
}

/* ---------------------------------------------------------------------- */

void FixSPHShrink::start_mean_velocity()
{
  if (mean_velocity)
    for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

/* ----------------------------------------------------------------------
   the running mean takes in the velocity of a check after it was measured, so that
   the departure is from the motion before it
------------------------------------------------------------------------- */

void FixSPHShrink::update_mean_velocity()
{
  if (!mean_velocity) return;
  const double weight = running_mean_weight(check_every * update->dt, steady_memory);
  double **v = atom->v;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < 3; k++) mean_velocity[i][k] += weight * (v[i][k] - mean_velocity[i][k]);
}

/* ----------------------------------------------------------------------
   withhold (part of) the rate while the group moves, for at most max_hold
   in a row
------------------------------------------------------------------------- */

void FixSPHShrink::end_of_step()
{
  last_ratio = energy_ratio();
  update_mean_velocity();
  // a crack that runs at a bounded speed releases little kinetic energy: the load waits for
  // it to arrest, as it would at a fixed moisture
  const bool running = cracks_running();
  double share = running ? 1.0 : withheld_share(law, last_ratio, kinetic_ratio);
  if (share == 0.0) {
    hold_start = NO_HOLD;
  } else if (hold_start == NO_HOLD) {
    hold_start = now();
  } else if (now() - hold_start > max_hold) {
    // a layer that never comes to rest (loose pieces moving) must not stop the drying
    share = 0.0;
    hold_start = NO_HOLD;
    forced_resumes += 1.0;
  }
  // a rise of the share (a running crack's hold among them) is at once; its fall is lagged
  withheld = lagged_share(withheld, share, check_every * update->dt, smoothing);
}

/* ---------------------------------------------------------------------- */

bool FixSPHShrink::cracks_running()
{
  for (auto damage : bounded_damage)
    if (damage->any_cracking()) return true;
  return false;
}

/* ---------------------------------------------------------------------- */

double FixSPHShrink::compute_scalar()
{
  return applied_strain;
}

/* ----------------------------------------------------------------------
   1: shrinkage applied, 2: kinetic over strain energy at the last check,
   3: share of the loading rate withheld (of the steps held, under law hold unsmoothed),
   4: holds cut short by the hold limit
------------------------------------------------------------------------- */

double FixSPHShrink::compute_vector(int n)
{
  if (n == APPLIED) return applied_strain;
  if (n == ENERGY_RATIO) return last_ratio;
  if (n == HELD_SHARE) {
    const double steps = steps_held + steps_loaded;
    return steps > 0.0 ? steps_held / steps : 0.0;
  }
  return forced_resumes;
}

/* ---------------------------------------------------------------------- */

void FixSPHShrink::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const double state[NSTATE] = {(double) started, ramp_start, applied_strain, withheld,
                                hold_start,       steps_held, steps_loaded,   forced_resumes};
  const int size = sizeof(state);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(state, sizeof(double), NSTATE, fp);
}

/* ---------------------------------------------------------------------- */

void FixSPHShrink::restart(char *buf)
{
  const auto *state = reinterpret_cast<const double *>(buf);
  started = static_cast<int>(state[0]);
  ramp_start = state[1];
  applied_strain = state[2];
  withheld = state[3];    // 0 or 1 in files written before the scaled law
  // files written before the smoothing marked no hold by nothing withheld
  hold_start = withheld == 0.0 ? NO_HOLD : state[4];
  steps_held = state[5];
  steps_loaded = state[6];
  forced_resumes = state[7];
}

/* ---------------------------------------------------------------------- */

void FixSPHShrink::grow_arrays(int nmax)
{
  memory->grow(mean_velocity, nmax, 3, "sph/shrink:mean_velocity");
  array_atom = mean_velocity;
}

/* ----------------------------------------------------------------------
   an atom created during the run starts from its own velocity: steady so far
------------------------------------------------------------------------- */

void FixSPHShrink::set_arrays(int i)
{
  for (int k = 0; k < 3; k++) mean_velocity[i][k] = atom->v[i][k];
}

/* ---------------------------------------------------------------------- */

void FixSPHShrink::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < 3; k++) mean_velocity[j][k] = mean_velocity[i][k];
}

/* ---------------------------------------------------------------------- */

int FixSPHShrink::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < 3; k++) buf[k] = mean_velocity[i][k];
  return 3;
}

/* ---------------------------------------------------------------------- */

int FixSPHShrink::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < 3; k++) mean_velocity[nlocal][k] = buf[k];
  return 3;
}

/* ---------------------------------------------------------------------- */

int FixSPHShrink::pack_restart(int i, double *buf)
{
  // buf[0] is the count, the way every fix's per-atom restart data is laid out
  buf[0] = 4;
  for (int k = 0; k < 3; k++) buf[1 + k] = mean_velocity[i][k];
  return 4;
}

/* ---------------------------------------------------------------------- */

void FixSPHShrink::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < 3; k++) mean_velocity[nlocal][k] = extra[nlocal][m++];
}

/* ---------------------------------------------------------------------- */

int FixSPHShrink::maxsize_restart()
{
  return 4;
}

/* ---------------------------------------------------------------------- */

int FixSPHShrink::size_restart(int /*nlocal*/)
{
  return 4;
}

/* ---------------------------------------------------------------------- */

double FixSPHShrink::memory_usage()
{
  return mean_velocity ? 3.0 * atom->nmax * sizeof(double) : 0.0;
}
