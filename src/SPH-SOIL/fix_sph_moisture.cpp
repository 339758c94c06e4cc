/* ----------------------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Drying on its own clock (sph_moisture.h for the physics).  Every N mechanical steps the
// water content advances by one drying step T of diffusion and evaporation, explicit in
// time; the mechanics then have N steps to come to equilibrium with the new shrinkage, so
// that hours of drying take as many updates as T allows while the stress stays
// quasi-static.  The water content lives in a per-atom vector of fix property/atom, which
// carries it through restarts, data files, migration and dumps; this fix is its only writer.
// Its shrinkage enters the stress through fix sph/solid, at the same place and by the same
// rule as that of fix sph/shrink.

#include "fix_sph_moisture.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_sph_solid.h"
#include "region.h"
#include "sph_control.h"
#include "sph_damage.h"
#include "sph_input.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace SPHSoil;

namespace {
constexpr int DEFAULT_MAX_HOLD_UPDATES = 100;    // held updates in a row before drying resumes
enum { TIME = 0, WATER, EVAPORATED, SURFACE, MEAN_WATER, STABLE_STEP, HELD_SHARE, NVALUES };
constexpr int NSTATE = 5;    // restart values

// N w_1 v_1 ... w_N v_N; the values must be >= 0 (or > 0 with positive)
MoistureTable parse_table(const char *keyword, int &iarg, int narg, char **arg, bool positive,
                          LAMMPS *lmp)
{
  if (iarg + 2 > narg)
    utils::missing_cmd_args(FLERR, std::string("fix sph/moisture ") + keyword, lmp->error);
  const int n = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
  if (n < 1)
    lmp->error->all(FLERR, "Fix sph/moisture: {} needs at least one point, not {}", keyword,
                    arg[iarg + 1]);
  if (iarg + 2 + 2 * n > narg)
    utils::missing_cmd_args(FLERR, std::string("fix sph/moisture ") + keyword, lmp->error);
  std::vector<double> w(n), v(n);
  for (int k = 0; k < n; k++) {
    w[k] = utils::numeric(FLERR, arg[iarg + 2 + 2 * k], false, lmp);
    v[k] = utils::numeric(FLERR, arg[iarg + 3 + 2 * k], false, lmp);
    if (!std::isfinite(w[k]) || !std::isfinite(v[k]) || (positive ? !(v[k] > 0.0) : v[k] < 0.0))
      lmp->error->all(FLERR,
                      "Fix sph/moisture: {} point {} ({} {}) must have a finite water "
                      "content and a value {}",
                      keyword, k + 1, arg[iarg + 2 + 2 * k], arg[iarg + 3 + 2 * k],
                      positive ? "> 0" : ">= 0");
  }
  MoistureTable table(w, v);
  if (!table.valid())
    lmp->error->all(FLERR, "Fix sph/moisture: the water contents of {} must increase", keyword);
  iarg += 2 + 2 * n;
  return table;
}
}    // namespace

/* ----------------------------------------------------------------------
   fix ID group sph/moisture field d_name diffusivity types D [diffusivity ...] dt T
       [every N] [diffusivity_factor N w f ...]
       [evaporation flux E [residual w_r] [region ID] | evaporation transfer k w_air [region ID]]
       [fixed group] [sealed yes|no] [crack_faces yes|no|open]
       [shrinkage beta w_sl [rule paper|eigenstrain]] [property d_name N w v ...]
       [control kinetic R [hold N]] [surface d_name]
------------------------------------------------------------------------- */

FixSPHMoisture::FixSPHMoisture(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), drying_step(0.0), evaporation_flux(0.0), transfer_coefficient(0.0),
    residual_water(0.0), region(nullptr), fixed_groupbit(0), sealed(true), crack_faces(FACES_CUT),
    shrinkage_coefficient(0.0), shrinkage_limit(0.0), rule(ShrinkageRule::PAPER),
    kinetic_ratio(0.0), max_hold_updates(DEFAULT_MAX_HOLD_UPDATES), drying_time(0.0),
    evaporated(0.0), held_updates(0.0), done_updates(0.0), holding_for(0), last_ratio(0.0),
    drying_step_done(-1), shrank_this_step(false), surface_area(0.0), stable_step(0.0),
    field_index(-1), surface_index(-1), area_factor(0.0), laplacian_factor(1.0), eta_sq(0.0),
    pair(nullptr), list(nullptr)
{
  if (!atom->style_match("sph/solid"))
    error->all(FLERR, "Fix sph/moisture requires atom_style sph/solid");
  diffusivities.assign(atom->ntypes + 1, -1.0);
  nevery = 1;

  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "field") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/moisture field", error);
      if (!utils::strmatch(arg[iarg + 1], "^d_"))
        error->all(FLERR,
                   "Fix sph/moisture: field {} must name a per-atom vector d_name of "
                   "fix property/atom",
                   arg[iarg + 1]);
      field = arg[iarg + 1] + 2;
      iarg += 2;
    } else if (strcmp(arg[iarg], "diffusivity") == 0) {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix sph/moisture diffusivity", error);
      int lo, hi;
      utils::bounds(FLERR, arg[iarg + 1], 1, atom->ntypes, lo, hi, error);
      const double d = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (!(d >= 0.0) || !std::isfinite(d))
        error->all(FLERR, "Fix sph/moisture: diffusivity {} must be >= 0", arg[iarg + 2]);
      for (int t = lo; t <= hi; t++) diffusivities[t] = d;
      iarg += 3;
    } else if (strcmp(arg[iarg], "diffusivity_factor") == 0) {
      diffusivity_factor = parse_table("diffusivity_factor", iarg, narg, arg, false, lmp);
    } else if (strcmp(arg[iarg], "dt") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/moisture dt", error);
      drying_step = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(drying_step > 0.0) || !std::isfinite(drying_step))
        error->all(FLERR, "Fix sph/moisture: dt {} must be > 0", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "every") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/moisture every", error);
      nevery = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nevery < 1) error->all(FLERR, "Fix sph/moisture: every {} must be >= 1", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "evaporation") == 0) {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix sph/moisture evaporation", error);
      if (strcmp(arg[iarg + 1], "flux") == 0) {
        evaporation_flux = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
        if (!(evaporation_flux >= 0.0) || !std::isfinite(evaporation_flux))
          error->all(FLERR, "Fix sph/moisture: evaporation flux {} must be >= 0", arg[iarg + 2]);
        iarg += 3;
      } else if (strcmp(arg[iarg + 1], "transfer") == 0) {
        if (iarg + 4 > narg)
          utils::missing_cmd_args(FLERR, "fix sph/moisture evaporation transfer", error);
        transfer_coefficient = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
        if (!(transfer_coefficient > 0.0) || !std::isfinite(transfer_coefficient))
          error->all(FLERR, "Fix sph/moisture: evaporation transfer coefficient {} must be > 0",
                     arg[iarg + 2]);
        residual_water = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
        if (!(residual_water >= 0.0) || !std::isfinite(residual_water))
          error->all(FLERR,
                     "Fix sph/moisture: evaporation transfer air water content {} must "
                     "be >= 0",
                     arg[iarg + 3]);
        iarg += 4;
      } else {
        error->all(FLERR, "Fix sph/moisture: evaporation {} must be 'flux' or 'transfer'",
                   arg[iarg + 1]);
      }
      while (iarg < narg) {
        if (strcmp(arg[iarg], "residual") == 0 && transfer_coefficient == 0.0) {
          if (iarg + 2 > narg)
            utils::missing_cmd_args(FLERR, "fix sph/moisture evaporation residual", error);
          residual_water = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
          if (!(residual_water >= 0.0) || !std::isfinite(residual_water))
            error->all(FLERR, "Fix sph/moisture: evaporation residual {} must be >= 0",
                       arg[iarg + 1]);
          iarg += 2;
        } else if (strcmp(arg[iarg], "region") == 0) {
          if (iarg + 2 > narg)
            utils::missing_cmd_args(FLERR, "fix sph/moisture evaporation region", error);
          if (!domain->get_region_by_id(arg[iarg + 1]))
            error->all(FLERR, "Fix sph/moisture: evaporation region {} does not exist",
                       arg[iarg + 1]);
          region_id = arg[iarg + 1];
          iarg += 2;
        } else {
          break;
        }
      }
    } else if (strcmp(arg[iarg], "fixed") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/moisture fixed", error);
      const int igroup_fixed = group->find(arg[iarg + 1]);
      if (igroup_fixed < 0)
        error->all(FLERR, "Fix sph/moisture: fixed group {} does not exist", arg[iarg + 1]);
      fixed_groupbit = group->bitmask[igroup_fixed];
      iarg += 2;
    } else if (strcmp(arg[iarg], "sealed") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/moisture sealed", error);
      sealed = utils::logical(FLERR, arg[iarg + 1], false, lmp) != 0;
      iarg += 2;
    } else if (strcmp(arg[iarg], "crack_faces") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/moisture crack_faces", error);
      const int faces = logical_word(arg[iarg + 1]);
      if (strcmp(arg[iarg + 1], "open") == 0)
        crack_faces = FACES_OPEN;
      else if (faces >= 0)
        crack_faces = faces ? FACES_CUT : FACES_NONE;
      else
        error->all(FLERR, "Fix sph/moisture crack_faces must be yes, no or open, not {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "shrinkage") == 0) {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix sph/moisture shrinkage", error);
      shrinkage_coefficient = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      shrinkage_limit = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (!(shrinkage_coefficient > 0.0) || !std::isfinite(shrinkage_coefficient))
        error->all(FLERR, "Fix sph/moisture: shrinkage coefficient {} must be > 0", arg[iarg + 1]);
      if (!(shrinkage_limit >= 0.0) || !std::isfinite(shrinkage_limit))
        error->all(FLERR, "Fix sph/moisture: shrinkage limit {} must be >= 0", arg[iarg + 2]);
      iarg += 3;
      if (iarg < narg && strcmp(arg[iarg], "rule") == 0) {
        if (iarg + 2 > narg)
          utils::missing_cmd_args(FLERR, "fix sph/moisture shrinkage rule", error);
        if (!shrinkage_rule_named(arg[iarg + 1], rule))
          error->all(FLERR, "Fix sph/moisture: shrinkage rule {} must be 'paper' or 'eigenstrain'",
                     arg[iarg + 1]);
        iarg += 2;
      }
    } else if (strcmp(arg[iarg], "property") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/moisture property", error);
      if (!utils::strmatch(arg[iarg + 1], "^d_"))
        error->all(FLERR,
                   "Fix sph/moisture: property {} must name a per-atom vector d_name of "
                   "fix property/atom",
                   arg[iarg + 1]);
      const std::string name = arg[iarg + 1] + 2;
      for (const auto &other : properties)
        if (other.name == name)
          error->all(FLERR, "Fix sph/moisture: property d_{} is given twice", name);
      iarg += 1;
      properties.push_back({name, parse_table("property", iarg, narg, arg, true, lmp), -1});
    } else if (strcmp(arg[iarg], "surface") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/moisture surface", error);
      if (!utils::strmatch(arg[iarg + 1], "^d_"))
        error->all(FLERR,
                   "Fix sph/moisture: surface {} must name a per-atom vector d_name of "
                   "fix property/atom",
                   arg[iarg + 1]);
      surface_field = arg[iarg + 1] + 2;
      iarg += 2;
    } else if (strcmp(arg[iarg], "control") == 0) {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix sph/moisture control", error);
      if (strcmp(arg[iarg + 1], "kinetic") != 0)
        error->all(FLERR, "Fix sph/moisture: control {} must be 'kinetic'", arg[iarg + 1]);
      kinetic_ratio = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (!(kinetic_ratio > 0.0 && kinetic_ratio <= 1.0))
        error->all(FLERR, "Fix sph/moisture: control kinetic ratio {} must lie in (0, 1]",
                   arg[iarg + 2]);
      iarg += 3;
      if (iarg < narg && strcmp(arg[iarg], "hold") == 0) {
        if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/moisture control hold", error);
        max_hold_updates = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
        if (max_hold_updates < 1)
          error->all(FLERR, "Fix sph/moisture: control hold {} must be >= 1", arg[iarg + 1]);
        iarg += 2;
      }
    } else {
      error->all(FLERR, "Fix sph/moisture: unknown keyword {}", arg[iarg]);
    }
  }
  if (field.empty())
    error->all(FLERR, "Fix sph/moisture: the water content is required ('field d_name')");
  if (drying_step == 0.0)
    error->all(FLERR, "Fix sph/moisture: the drying step is required ('dt T')");
  for (const auto &property : properties)
    if (property.name == field)
      error->all(FLERR, "Fix sph/moisture: property d_{} cannot be the water content field", field);
  if (surface_field == field)
    error->all(FLERR, "Fix sph/moisture: surface d_{} cannot be the water content field", field);
  for (const auto &property : properties)
    if (property.name == surface_field)
      error->all(FLERR, "Fix sph/moisture: surface d_{} is also a property", surface_field);

  restart_global = 1;
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = NVALUES;
  global_freq = 1;
  extscalar = 0;
  // the water, the water evaporated and the free surface are totals over the group
  extlist = new int[NVALUES]{0, 1, 1, 1, 0, 0, 0};
  comm_forward = 1;    // the water content of ghosts
}

/* ---------------------------------------------------------------------- */

FixSPHMoisture::~FixSPHMoisture()
{
  delete[] extlist;
}

/* ---------------------------------------------------------------------- */

int FixSPHMoisture::setmask()
{
  return 0;    // fix sph/solid asks for the drying of each step after its gradient pass
}

/* ---------------------------------------------------------------------- */

void FixSPHMoisture::init()
{
  pair = dynamic_cast<PairSPHSolid *>(force->pair_match("^sph/solid", 0));
  if (!pair) error->all(FLERR, "Fix sph/moisture requires pair_style sph/solid");
  // fix sph/solid runs the drying of each step once its gradient pass has cut the cracked pairs
  if (modify->get_fix_by_style("^sph/solid").empty())
    error->all(FLERR, "Fix sph/moisture requires fix sph/solid, which advances the drying");

  int is_double, cols;
  field_index = atom->find_custom(field.c_str(), is_double, cols);
  if (field_index < 0 || !is_double || cols != 0)
    error->all(FLERR,
               "Fix sph/moisture {}: field d_{} is not a per-atom vector of "
               "floating-point values (fix property/atom d_{})",
               id, field, field);
  for (auto &property : properties) {
    property.index = atom->find_custom(property.name.c_str(), is_double, cols);
    if (property.index < 0 || !is_double || cols != 0)
      error->all(FLERR,
                 "Fix sph/moisture {}: property d_{} is not a per-atom vector of "
                 "floating-point values (fix property/atom d_{})",
                 id, property.name, property.name);
  }
  surface_index = -1;
  if (!surface_field.empty()) {
    surface_index = atom->find_custom(surface_field.c_str(), is_double, cols);
    if (surface_index < 0 || !is_double || cols != 0)
      error->all(FLERR,
                 "Fix sph/moisture {}: surface d_{} is not a per-atom vector of "
                 "floating-point values (fix property/atom d_{})",
                 id, surface_field, surface_field);
  }

  // every type of the group needs its diffusivity
  int missing = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && diffusivities[atom->type[i]] < 0.0)
      missing = MAX(missing, atom->type[i]);
  int any_missing = 0;
  MPI_Allreduce(&missing, &any_missing, 1, MPI_INT, MPI_MAX, world);
  if (any_missing)
    error->all(FLERR,
               "Fix sph/moisture {}: no diffusivity for atom type {} of the group "
               "('diffusivity {} D')",
               id, any_missing, any_missing);

  moduli.assign(atom->ntypes + 1, 0.0);
  for (int t = 1; t <= atom->ntypes; t++)
    if (pair->material(t).youngs_modulus > 0.0)
      moduli[t] = shrinkage_modulus(rule, pair->material(t));

  region = nullptr;
  if (!region_id.empty()) {
    region = domain->get_region_by_id(region_id);
    if (!region)
      error->all(FLERR, "Fix sph/moisture {}: evaporation region {} does not exist", id, region_id);
  }

  kernel = CubicSplineKernel(pair->smoothing_length(), domain->dimension);
  eta_sq = LAPLACIAN_ETA_SQ * pair->smoothing_length() * pair->smoothing_length();
  area_factor = 1.0 / flat_face_colour_sum(kernel, pair->particle_spacing(), domain->dimension);
  laplacian_factor = laplacian_lattice_factor(kernel, pair->particle_spacing(), domain->dimension);

  neighbor->add_request(this, NeighConst::REQ_FULL);
  check_water("at the start of the run");
}

/* ---------------------------------------------------------------------- */

void FixSPHMoisture::init_list(int /*id*/, NeighList *ptr)
{
  list = ptr;
}

/* ---------------------------------------------------------------------- */

double *FixSPHMoisture::water() const
{
  return atom->dvector[field_index];
}

/* ---------------------------------------------------------------------- */

double FixSPHMoisture::diffusivity(int type, double w) const
{
  return diffusivity_factor.empty() ? diffusivities[type]
                                    : diffusivities[type] * diffusivity_factor(w);
}

/* ----------------------------------------------------------------------
   a water content that is negative or not finite is an input error
------------------------------------------------------------------------- */

void FixSPHMoisture::check_water(const char *when)
{
  const double *w = water();
  tagint bad = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && !(w[i] >= 0.0 && std::isfinite(w[i])))
      bad = MAX(bad, atom->tag[i]);
  tagint any_bad = 0;
  MPI_Allreduce(&bad, &any_bad, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (any_bad)
    error->all(FLERR,
               "Fix sph/moisture {}: atom {} has a water content d_{} that is negative or "
               "not finite {}",
               id, any_bad, field, when);
}

/* ----------------------------------------------------------------------
   the free surface and the stable drying step before the first update, so
   that both are known at step 0 and a drying step too large stops the run
   before it starts
------------------------------------------------------------------------- */

void FixSPHMoisture::setup(int /*vflag*/)
{
  drying_step_done = update->ntimestep;
  shrank_this_step = false;
  dry(false);
  check_stable_step();
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "Fix sph/moisture {}: drying step {:.6g} every {} steps (stable {:.6g}), "
                   "free surface {:.6g}\n",
                   id, drying_step, nevery, stable_step, surface_area);
  update_properties();
}

/* ---------------------------------------------------------------------- */

const double *FixSPHMoisture::shrinkage_increments()
{
  if (drying_step_done != update->ntimestep) {
    drying_step_done = update->ntimestep;
    shrank_this_step = false;
    if (update->ntimestep % nevery == 0) {
      bool hold = false;
      if (kinetic_ratio > 0.0) {
        last_ratio = pair->kinetic_over_strain_energy(groupbit, 1.0 / kinetic_ratio);
        // a drying update is whole: it is held, never scaled
        hold = withheld_share(ControlLaw::HOLD, last_ratio, kinetic_ratio) > 0.0 &&
            holding_for < max_hold_updates;
      }
      if (hold) {
        holding_for++;
        held_updates += 1.0;
      } else {
        holding_for = 0;
        done_updates += 1.0;
        dry(true);
        drying_time += drying_step;
        shrank_this_step = shrinkage_coefficient > 0.0;
        update_properties();
      }
    }
  }
  return shrank_this_step ? increments.data() : nullptr;
}

/* ----------------------------------------------------------------------
   one drying step: diffusion between pairs, evaporation through the free
   surface, and the shrinkage increments of the change; without advance only
   the free surface and the stable step
------------------------------------------------------------------------- */

void FixSPHMoisture::dry(bool advance)
{
  comm->forward_comm(this);

  double **x = atom->x;
  const double *rmass = atom->rmass;
  const double *rho = atom->rho;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  double *w = water();
  const double cutsq = kernel.support() * kernel.support();

  increments.assign(nlocal, 0.0);
  new_water.assign(nlocal, 0.0);
  outflow.assign(nlocal, 0.0);
  area.assign(nlocal, 0.0);
  // each pair reads its two particles' volume and D(w): once per particle, ghosts included
  const int nall = nlocal + atom->nghost;
  volumes.resize(nall);
  own_diffusivity.resize(nall);
  for (int i = 0; i < nall; i++) {
    volumes[i] = rmass[i] / rho[i];
    own_diffusivity[i] = mask[i] & groupbit ? diffusivity(type[i], w[i]) : 0.0;
  }

  double local_stable = HUGE_VAL;
  const int inum = list->inum;
  const int *ilist = list->ilist;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    if (!(mask[i] & groupbit)) continue;
    const double volume_i = volumes[i];
    double colour[3] = {0.0, 0.0, 0.0};
    double flow = 0.0, coupling = 0.0;
    const int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const bool soil = mask[j] & groupbit;
      if (!soil && !sealed) continue;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      if (rsq >= cutsq) continue;
      const double grad_over_r = kernel.gradient_over_r(std::sqrt(rsq));
      const double volume_j = volumes[j];
      // a pair across a crack sees empty space, so the crack's faces dry, and passes no
      // water; a cracked particle is still soil: it dries through its own faces and
      // exchanges water with the soil on its side of the crack
      const double passing = crack_passing(i, j);
      const double g = passing * volume_j * grad_over_r;
      colour[0] += g * dx;
      colour[1] += g * dy;
      colour[2] += g * dz;
      if (!soil) continue;    // no water through the base
      const double c = passing *
          diffusion_coefficient(volume_i, volume_j, rho[i], rho[j],
                                laplacian_factor *
                                    harmonic_mean(own_diffusivity[i], own_diffusivity[j]),
                                grad_over_r, rsq, eta_sq);
      flow += c * (w[i] - w[j]);
      coupling += c;
    }
    outflow[i] = flow;
    area[i] = area_factor * volume_i *
        std::sqrt(colour[0] * colour[0] + colour[1] * colour[1] + colour[2] * colour[2]);
    if (coupling > 0.0 && !(mask[i] & fixed_groupbit))
      local_stable = MIN(local_stable, rmass[i] / coupling);
  }

  double local_area = 0.0;
  for (int i = 0; i < nlocal; i++)
    if ((mask[i] & groupbit) && !(mask[i] & fixed_groupbit)) local_area += area[i];
  if (surface_index >= 0) {
    double *surface = atom->dvector[surface_index];
    for (int i = 0; i < nlocal; i++)
      if (mask[i] & groupbit) surface[i] = area[i];
  }
  MPI_Allreduce(&local_area, &surface_area, 1, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&local_stable, &stable_step, 1, MPI_DOUBLE, MPI_MIN, world);
  if (!advance) return;
  check_stable_step();

  if (region) region->prematch();
  double local_evaporated = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || (mask[i] & fixed_groupbit)) {
      new_water[i] = w[i];
      continue;
    }
    double updated = w[i] - drying_step * outflow[i] / rmass[i];
    if ((evaporation_flux > 0.0 || transfer_coefficient > 0.0) &&
        (!region || region->match(x[i][0], x[i][1], x[i][2]))) {
      const double flux =
          surface_flux(evaporation_flux, transfer_coefficient, updated, residual_water);
      const double lost =
          evaporated_water(flux, area[i], drying_step, rmass[i], updated, residual_water);
      // a particle dried to the residual stays there exactly
      updated = lost < rmass[i] * (updated - residual_water) ? updated - lost / rmass[i]
                                                             : residual_water;
      local_evaporated += lost;
    }
    new_water[i] = updated;
    if (shrinkage_coefficient > 0.0)
      increments[i] = drying_shrinkage(shrinkage_coefficient, shrinkage_limit, w[i], updated);
  }
  for (int i = 0; i < nlocal; i++) w[i] = new_water[i];

  double all_evaporated = 0.0;
  MPI_Allreduce(&local_evaporated, &all_evaporated, 1, MPI_DOUBLE, MPI_SUM, world);
  evaporated += all_evaporated;
}

/* ----------------------------------------------------------------------
   explicit diffusion is stable (and keeps w between its neighbours' values)
   while dt <= min over atoms of m_a / sum_b c_ab
------------------------------------------------------------------------- */

void FixSPHMoisture::check_stable_step()
{
  if (drying_step > stable_step)
    error->all(FLERR,
               "Fix sph/moisture {}: drying step dt {:.6g} exceeds the stable step "
               "{:.6g} of explicit diffusion (the least m_a / sum_b c_ab) at step {}; lower dt",
               id, drying_step, stable_step, update->ntimestep);
}

/* ---------------------------------------------------------------------- */

void FixSPHMoisture::update_properties()
{
  const double *w = water();
  for (const auto &property : properties) {
    double *values = atom->dvector[property.index];
    for (int i = 0; i < atom->nlocal; i++)
      if (atom->mask[i] & groupbit) values[i] = property.table(w[i]);
  }
}

/* ---------------------------------------------------------------------- */

double FixSPHMoisture::compute_scalar()
{
  return drying_time;
}

/* ----------------------------------------------------------------------
   1: drying time, 2: water in the group (mass), 3: water evaporated,
   4: free surface (area, length in 2D), 5: mean water content,
   6: stable drying step, 7: share of the updates held by the control
------------------------------------------------------------------------- */

double FixSPHMoisture::compute_vector(int n)
{
  if (n == TIME) return drying_time;
  if (n == WATER || n == MEAN_WATER) {
    const double *w = water();
    double local[2] = {0.0, 0.0}, all[2];
    for (int i = 0; i < atom->nlocal; i++)
      if (atom->mask[i] & groupbit) {
        local[0] += atom->rmass[i] * w[i];
        local[1] += atom->rmass[i];
      }
    MPI_Allreduce(local, all, 2, MPI_DOUBLE, MPI_SUM, world);
    if (n == WATER) return all[0];
    return all[1] > 0.0 ? all[0] / all[1] : 0.0;
  }
  if (n == EVAPORATED) return evaporated;
  if (n == SURFACE) return surface_area;
  if (n == STABLE_STEP) return stable_step;
  const double updates = held_updates + done_updates;
  return updates > 0.0 ? held_updates / updates : 0.0;
}

/* ---------------------------------------------------------------------- */

int FixSPHMoisture::pack_forward_comm(int n, int *list_, double *buf, int /*pbc_flag*/,
                                      int * /*pbc*/)
{
  const double *w = water();
  for (int k = 0; k < n; k++) buf[k] = w[list_[k]];
  return n;
}

/* ---------------------------------------------------------------------- */

void FixSPHMoisture::unpack_forward_comm(int n, int first, double *buf)
{
  double *w = water();
  for (int k = 0; k < n; k++) w[first + k] = buf[k];
}

/* ---------------------------------------------------------------------- */

void FixSPHMoisture::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const double state[NSTATE] = {drying_time, evaporated, held_updates, done_updates,
                                (double) holding_for};
  const int size = sizeof(state);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(state, sizeof(double), NSTATE, fp);
}

/* ---------------------------------------------------------------------- */

void FixSPHMoisture::restart(char *buf)
{
  const auto *state = reinterpret_cast<const double *>(buf);
  drying_time = state[0];
  evaporated = state[1];
  held_updates = state[2];
  done_updates = state[3];
  holding_for = static_cast<int>(state[4]);
}

/* ---------------------------------------------------------------------- */

double FixSPHMoisture::memory_usage()
{
  return (double) sizeof(double) *
      (increments.capacity() + new_water.capacity() + outflow.capacity() + area.capacity() +
       volumes.capacity() + own_diffusivity.capacity());
}

/* ----------------------------------------------------------------------
   share of pair (i, j) that is soil, not the empty space of a crack: under
   crack_faces yes the uncut share, under open none once the crack between
   them is open (it has lost CRACKED_SHARE of its strength) and all before
------------------------------------------------------------------------- */

double FixSPHMoisture::crack_passing(int i, int j) const
{
  if (crack_faces == FACES_NONE) return 1.0;
  const double passing = pair->crossing_share(i, j);
  if (crack_faces == FACES_CUT) return passing;
  return 1.0 - passing >= CRACKED_SHARE ? 0.0 : 1.0;
}
