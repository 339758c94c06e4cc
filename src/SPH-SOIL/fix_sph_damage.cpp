/* ----------------------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Tensile damage of the particles of a group, in one of two models (sph_damage.h):
//   softening: a crack band with a fracture energy.  The atoms' stress is then their
//     effective stress and their damage the history: the stress they carry, the effective
//     stress less d times its tensile part, follows from the two (pair sph/solid and the
//     atom style's outputs derive it), so that restart and data files hold the whole state.
//     Cracks cut the pair interactions (pair sph/solid, sph_crack.h).
//   brittle: the paper's rule of section 2.2, on the stress itself.
// Fix sph/solid advances the stress and calls update() after it each step.  With a nonlocal
// onset (keyword nonlocal) an intact particle starts to crack only when the opening stress
// averaged over a radius R reaches its strength (sph_damage.h); the average takes a full
// neighbour list to R of its own, and fix sph/solid asks for it before update().  With a
// crack speed (keyword speed) the softening grows by at most speed dt / l_c a step
// (sph_damage.h), and fix sph/shrink's control holds the load while a particle lags behind.

#include "fix_sph_damage.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "pair_sph_solid.h"
#include "sph_elastic.h"
#include "sph_fixed_crack.h"
#include "sph_input.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace SPHSoil;

namespace {
// l_c = 2 dp: under cut through a crack between two particle layers softens both of them
// to the end, and the bar pulled apart at three resolutions dissipates G_f with this width
// (doc/fracture.md)
constexpr double DEFAULT_BAND_FACTOR = 2.0;
constexpr double MAX_BAND_FACTOR = 100.0;
// below two spacings the average of the nonlocal onset is over too few particles to differ
// from the particle's own stress
constexpr double MIN_ONSET_RADIUS_SPACINGS = 2.0;
// forwarded to ghosts for the nonlocal onset: the opening stress and the volume
constexpr int NFORWARD = 2;
enum { DAMAGED = 0, DAMAGED_FRACTION, CRACKED, DISSIPATED, CRACKING, NVALUES };
}    // namespace

/* ----------------------------------------------------------------------
   fix ID group sph/damage [model softening|brittle] [law linear|exponential]
       [strength types sigma_t] [strength_field d_name] [energy types G_f]
       [energy_field d_name] [band factor] [cut yes|no] [residual keep|release]
       [nonlocal R] [speed v] [split rotating|fixed beta] [friction mu]
------------------------------------------------------------------------- */

FixSPHDamage::FixSPHDamage(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), model(Model::SOFTENING), law(SofteningLaw::LINEAR),
    band_factor(DEFAULT_BAND_FACTOR), cut_pairs(-1), see_through_own_cut(false),
    effective_stress(0), keep_residual(false), crack_frame(nullptr), band_width(0.0),
    strength_field(nullptr), strength_index(-1), energy_field(nullptr), energy_index(-1),
    released(0.0), onset_radius(0.0), crack_speed(0.0), softened_bits(0), cracking_here(0),
    cracking_step(-1), list(nullptr), pair(nullptr)
{
  if (!atom->style_match("sph/solid"))
    error->all(FLERR, "Fix sph/damage requires atom_style sph/solid");
  strength_overrides.assign(atom->ntypes + 1, 0.0);
  energy_overrides.assign(atom->ntypes + 1, 0.0);

  int residual_given = 0, friction_given = 0;
  bool fixed_split = false;
  const char *softening_keyword = nullptr;    // a keyword only the crack band reads
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "model") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/damage model", error);
      if (strcmp(arg[iarg + 1], "softening") == 0)
        model = Model::SOFTENING;
      else if (strcmp(arg[iarg + 1], "brittle") == 0)
        model = Model::BRITTLE;
      else
        error->all(FLERR, "Fix sph/damage: model {} must be 'softening' or 'brittle'",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "law") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/damage law", error);
      softening_keyword = "law";
      if (strcmp(arg[iarg + 1], "linear") == 0)
        law = SofteningLaw::LINEAR;
      else if (strcmp(arg[iarg + 1], "exponential") == 0)
        law = SofteningLaw::EXPONENTIAL;
      else
        error->all(FLERR, "Fix sph/damage: law {} must be 'linear' or 'exponential'",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "strength") == 0) {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix sph/damage strength", error);
      parse_per_type("strength", arg[iarg + 1], arg[iarg + 2], strength_overrides);
      iarg += 3;
    } else if (strcmp(arg[iarg], "strength_field") == 0 || strcmp(arg[iarg], "energy_field") == 0) {
      const bool strength = strcmp(arg[iarg], "strength_field") == 0;
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, std::string("fix sph/damage ") + arg[iarg], error);
      if (!utils::strmatch(arg[iarg + 1], "^d_"))
        error->all(FLERR,
                   "Fix sph/damage: {} {} must name a per-atom vector d_name of fix "
                   "property/atom",
                   arg[iarg], arg[iarg + 1]);
      char *&name = strength ? strength_field : energy_field;
      delete[] name;
      name = utils::strdup(arg[iarg + 1] + 2);
      iarg += 2;
    } else if (strcmp(arg[iarg], "energy") == 0) {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix sph/damage energy", error);
      parse_per_type("energy", arg[iarg + 1], arg[iarg + 2], energy_overrides);
      softening_keyword = "energy";
      iarg += 3;
    } else if (strcmp(arg[iarg], "band") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/damage band", error);
      band_factor = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      softening_keyword = "band";
      if (!(band_factor > 0.0 && band_factor <= MAX_BAND_FACTOR))
        error->all(FLERR, "Fix sph/damage: band {} must lie in (0, {}] particle spacings",
                   arg[iarg + 1], MAX_BAND_FACTOR);
      iarg += 2;
    } else if (strcmp(arg[iarg], "cut") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/damage cut", error);
      see_through_own_cut = strcmp(arg[iarg + 1], "through") == 0;
      cut_pairs = see_through_own_cut ? 1 : logical_word(arg[iarg + 1]);
      if (cut_pairs < 0)
        error->all(FLERR, "Fix sph/damage: cut {} must be yes, no or through", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "nonlocal") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/damage nonlocal", error);
      onset_radius = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(onset_radius >= 0.0) || !std::isfinite(onset_radius))
        error->all(FLERR, "Fix sph/damage: nonlocal {} must be a radius >= 0 (0: local onset)",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "speed") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/damage speed", error);
      crack_speed = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(crack_speed >= 0.0) || !std::isfinite(crack_speed))
        error->all(FLERR, "Fix sph/damage: speed {} must be a crack speed >= 0 (0: no bound)",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "split") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/damage split", error);
      softening_keyword = "split";
      if (strcmp(arg[iarg + 1], "rotating") == 0) {
        fixed_split = false;
        iarg += 2;
      } else if (strcmp(arg[iarg + 1], "fixed") == 0) {
        if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix sph/damage split fixed", error);
        fixed_split = true;
        crack_faces.retention = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
        if (!(crack_faces.retention >= 0.0 && crack_faces.retention <= 1.0))
          error->all(FLERR,
                     "Fix sph/damage: split fixed retention {} must lie in [0, 1] (the share "
                     "of shear an open crack keeps)",
                     arg[iarg + 2]);
        iarg += 3;
      } else {
        error->all(FLERR, "Fix sph/damage: split {} must be 'rotating' or 'fixed'", arg[iarg + 1]);
      }
    } else if (strcmp(arg[iarg], "friction") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/damage friction", error);
      friction_given = 1;
      crack_faces.friction = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(crack_faces.friction >= 0.0) || !std::isfinite(crack_faces.friction))
        error->all(FLERR,
                   "Fix sph/damage: friction {} must be a friction coefficient >= 0 (of the "
                   "faces of a crack pressed shut)",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "residual") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/damage residual", error);
      if (strcmp(arg[iarg + 1], "keep") == 0)
        keep_residual = true;
      else if (strcmp(arg[iarg + 1], "release") == 0)
        keep_residual = false;
      else
        error->all(FLERR, "Fix sph/damage: residual {} must be 'keep' or 'release'", arg[iarg + 1]);
      residual_given = 1;
      iarg += 2;
    } else {
      error->all(FLERR, "Fix sph/damage: unknown keyword {}", arg[iarg]);
    }
  }
  if (model == Model::BRITTLE && crack_speed > 0.0)
    error->all(FLERR,
               "Fix sph/damage: 'speed' belongs to model softening (the paper's rule "
               "fails a particle at once)");
  if (model == Model::BRITTLE && softening_keyword)
    error->all(FLERR,
               "Fix sph/damage: '{}' belongs to model softening (the paper's rule has "
               "no softening law, fracture energy, band or split)",
               softening_keyword);
  if (friction_given && !fixed_split)
    error->all(FLERR,
               "Fix sph/damage: 'friction' belongs to split fixed (the faces of its cracks "
               "hold shear by friction)");
  if (model == Model::SOFTENING && residual_given)
    error->all(FLERR,
               "Fix sph/damage: 'residual' belongs to model brittle; the softening "
               "model keeps the compressive part of a cracked particle's stress");
  // the paper's rule cuts nothing unless asked; the crack band cuts pairs, seen past its
  // own cut, unless told otherwise (under cut yes its crack stalls: doc/fracture.md)
  if (cut_pairs < 0) {
    cut_pairs = model == Model::SOFTENING ? 1 : 0;
    see_through_own_cut = model == Model::SOFTENING;
  }
  effective_stress = model == Model::SOFTENING;

  // the atoms' stress means one thing in a run: both models at once are refused
  for (auto &fix : modify->get_fix_by_style("^sph/damage")) {
    if (strcmp(fix->id, id) == 0) continue;    // the fix this one replaces
    auto other = dynamic_cast<FixSPHDamage *>(fix);
    if (other && other->stress_is_effective() != (effective_stress != 0))
      error->all(FLERR,
                 "Fix sph/damage {}: fix sph/damage {} runs the other model; one run "
                 "takes one damage model",
                 id, fix->id);
  }

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = NVALUES;
  global_freq = 1;
  extscalar = 0;
  extlist = new int[NVALUES]{1, 0, 1, 1, 1};
  restart_global = 1;    // the energy the paper's rule has taken away
  comm_forward = NFORWARD;

  if (fixed_split) {
    // the frames are per-atom state: they grow, sort, migrate and restart with the atoms,
    // and a dump reads them (f_ID[1..9])
    FixSPHDamage::grow_arrays(atom->nmax);
    atom->add_callback(Atom::GROW);
    atom->add_callback(Atom::RESTART);
    for (int i = 0; i < atom->nlocal; i++) FixSPHDamage::set_arrays(i);
    restart_peratom = 1;
    create_attribute = 1;    // atoms created later start intact (set_arrays)
    maxexchange = CRACK_FRAME_SIZE;
    peratom_flag = 1;
    size_peratom_cols = CRACK_FRAME_SIZE;
    peratom_freq = 1;
  }
}

/* ---------------------------------------------------------------------- */

FixSPHDamage::~FixSPHDamage()
{
  if (crack_frame) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
    memory->destroy(crack_frame);
  }
  delete[] extlist;
  delete[] strength_field;
  delete[] energy_field;
}

/* ---------------------------------------------------------------------- */

void FixSPHDamage::parse_per_type(const char *keyword, const char *types, const char *text,
                                  std::vector<double> &values)
{
  int lo, hi;
  utils::bounds(FLERR, types, 1, atom->ntypes, lo, hi, error);
  const double value = utils::numeric(FLERR, text, false, lmp);
  if (!(value > 0.0) || !std::isfinite(value))
    error->all(FLERR, "Fix sph/damage: {} {} must be > 0", keyword, text);
  for (int t = lo; t <= hi; t++) values[t] = value;
}

/* ---------------------------------------------------------------------- */

int FixSPHDamage::setmask()
{
  return 0;
}

/* ---------------------------------------------------------------------- */

void *FixSPHDamage::extract(const char *name, int &dim)
{
  dim = 0;
  if (strcmp(name, "effective_stress") == 0) return &effective_stress;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

void FixSPHDamage::init()
{
  pair = dynamic_cast<PairSPHSolid *>(force->pair_match("^sph/solid", 0));
  if (!pair) error->all(FLERR, "Fix sph/damage requires pair_style sph/solid");
  if (modify->get_fix_by_style("^sph/solid").empty())
    error->all(FLERR, "Fix sph/damage requires fix sph/solid, which applies the damage rule");

  strengths.assign(atom->ntypes + 1, 0.0);
  for (int t = 1; t <= atom->ntypes; t++)
    strengths[t] = strength_overrides[t] > 0.0 ? strength_overrides[t] : pair->tensile_strength(t);

  bands.assign(atom->ntypes + 1, CrackBand());
  cracked_planes.assign(atom->ntypes + 1, CrackedElasticity());
  for (int t = 1; t <= atom->ntypes; t++) cracked_planes[t] = CrackedElasticity(pair->material(t));
  band_width = band_factor * pair->particle_spacing();
  if (model == Model::SOFTENING)
    for (int t = 1; t <= atom->ntypes; t++) {
      // with per-atom fields the type's band gives only what the fields do not
      double energy = energy_overrides[t] > 0.0 ? energy_overrides[t] : pair->fracture_energy(t);
      if (!(energy > 0.0) && energy_field) energy = 1.0;
      const double strength = strengths[t] > 0.0 ? strengths[t] : (strength_field ? 1.0 : 0.0);
      if (strength > 0.0 && energy > 0.0)
        bands[t] = CrackBand(law, pair->material(t).youngs_modulus, strength, energy, band_width);
    }
  if (energy_field && model != Model::SOFTENING)
    error->all(FLERR,
               "Fix sph/damage {}: energy_field belongs to model softening (the paper's "
               "rule has no fracture energy)",
               id);
  strength_index = strength_field ? find_positive_field("strength_field", strength_field) : -1;
  energy_index = energy_field ? find_positive_field("energy_field", energy_field) : -1;
  check_types_present();
  if (crack_frame) check_frames();
  if (onset_radius > 0.0) init_nonlocal_onset();
  softened_bits = 0;
  cracking_step = -1;
}

/* ----------------------------------------------------------------------
   split fixed: a damaged atom must have the frame its damage lies across
   (a data file gives damage, not frames)
------------------------------------------------------------------------- */

void FixSPHDamage::check_frames()
{
  int bad = 0, any_bad = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && atom->damage[i] > 0.0 && !frame_fixed(crack_frame[i]))
      bad = 1;
  MPI_Allreduce(&bad, &any_bad, 1, MPI_INT, MPI_MAX, world);
  if (any_bad)
    error->all(FLERR,
               "Fix sph/damage {}: split fixed: an atom of the group is damaged but has no "
               "crack frame (its damage came from a data file, which holds no frames, or "
               "from a run before this fix was defined again; a restart file holds them)",
               id);
}

/* ----------------------------------------------------------------------
   the nonlocal onset: its weight, its neighbour list, and ghosts to R
------------------------------------------------------------------------- */

void FixSPHDamage::init_nonlocal_onset()
{
  const double spacing = pair->particle_spacing();
  if (onset_radius < MIN_ONSET_RADIUS_SPACINGS * spacing && comm->me == 0)
    error->warning(FLERR,
                   "Fix sph/damage {}: nonlocal radius {:.4g} is less than {} particle "
                   "spacings ({:.4g}): the onset is averaged over too few particles to differ "
                   "from the local rule",
                   id, onset_radius, MIN_ONSET_RADIUS_SPACINGS, spacing);
  // ghosts reach the pair's cutoff plus the skin, or farther if the user asked (the
  // neighbour lists, which set the former, are set up after the fixes)
  const double reach = onset_radius + neighbor->skin;
  const double ghosts = MAX(comm->get_comm_cutoff(), force->pair->cutforce + neighbor->skin);
  if (ghosts < reach)
    error->all(FLERR,
               "Fix sph/damage {}: nonlocal radius {:.4g} needs ghost atoms to {:.4g} "
               "(R + neighbor skin), beyond the communication cutoff {:.4g}: add "
               "'comm_modify cutoff {:.4g}' before the run",
               id, onset_radius, reach, ghosts, reach);
  // occasional, rebuilt after each re-neighbouring, with the skin that a perpetual list
  // has: a perpetual list longer than the pair's would become the parent of the others,
  // which LAMMPS then trims to nothing
  neighbor->add_request(this, NeighConst::REQ_FULL | NeighConst::REQ_OCCASIONAL)->set_cutoff(reach);
}

/* ---------------------------------------------------------------------- */

void FixSPHDamage::init_list(int /*id*/, NeighList *ptr)
{
  list = ptr;
}

/* ----------------------------------------------------------------------
   index of the per-atom vector d_name, whose values for the group must be
   > 0 and finite
------------------------------------------------------------------------- */

int FixSPHDamage::find_positive_field(const char *keyword, const char *name)
{
  int is_double = 0, cols = 0;
  const int index = atom->find_custom(name, is_double, cols);
  if (index < 0 || !is_double || cols != 0)
    error->all(FLERR,
               "Fix sph/damage {}: {} d_{} is not a per-atom vector of floating-point "
               "values (fix property/atom d_{})",
               id, keyword, name, name);
  const double *field = atom->dvector[index];
  int bad = 0, any_bad = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && !(field[i] > 0.0 && std::isfinite(field[i]))) bad = 1;
  MPI_Allreduce(&bad, &any_bad, 1, MPI_INT, MPI_MAX, world);
  if (any_bad)
    error->all(FLERR,
               "Fix sph/damage {}: {} d_{} holds a value that is not > 0 for an atom "
               "of the group",
               id, keyword, name);
  return index;
}

/* ----------------------------------------------------------------------
   the crack band of local atom i: its type's, or with per-atom fields one
   of its own strength and fracture energy
------------------------------------------------------------------------- */

CrackBand FixSPHDamage::band_of(int i) const
{
  const CrackBand &typed = bands[atom->type[i]];
  if (strength_index < 0 && energy_index < 0) return typed;
  const double energy = energy_index >= 0 ? atom->dvector[energy_index][i]
                                          : typed.energy_per_volume() * band_width;
  return CrackBand(law, typed.youngs_modulus(), strength_of(i), energy, band_width);
}

/* ---------------------------------------------------------------------- */

double FixSPHDamage::strength_lost(int i) const
{
  const double d = atom->damage[i];
  if (model == Model::BRITTLE || !(d > 0.0)) return d;
  const CrackBand band = band_of(i);
  return band.softened_share(band.history(d));
}

/* ----------------------------------------------------------------------
   tensile strength of local atom i: its own with a strength field
------------------------------------------------------------------------- */

double FixSPHDamage::strength_of(int i) const
{
  return strength_index >= 0 ? atom->dvector[strength_index][i] : strengths[atom->type[i]];
}

/* ----------------------------------------------------------------------
   every type present in the group needs a strength, and for the crack band
   a fracture energy large enough for its band not to snap back
------------------------------------------------------------------------- */

void FixSPHDamage::check_types_present()
{
  std::vector<int> present(atom->ntypes + 1, 0), all_present(atom->ntypes + 1, 0);
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) present[atom->type[i]] = 1;
  MPI_Allreduce(present.data(), all_present.data(), atom->ntypes + 1, MPI_INT, MPI_MAX, world);

  for (int t = 1; t <= atom->ntypes; t++) {
    if (!all_present[t]) continue;
    if (!(strengths[t] > 0.0) && !strength_field)
      error->all(FLERR,
                 "Fix sph/damage {}: no tensile strength for atom type {}: give it in "
                 "pair_coeff (sigma_t), with 'strength {} <value>' or a strength_field",
                 id, t, t);
    if (model != Model::SOFTENING) continue;
    const double energy = energy_overrides[t] > 0.0 ? energy_overrides[t]
                                                    : pair->fracture_energy(t);
    if (!(energy > 0.0) && !energy_field)
      error->all(FLERR,
                 "Fix sph/damage {}: no fracture energy for atom type {}: give it in "
                 "pair_coeff (G_f after sigma_t), with 'energy {} <value>', an energy_field, "
                 "or use 'model brittle' for the paper's rule",
                 id, t, t);
    // the faces of a crack must not part (leave each other's kernel) before it has taken
    // G_f: its opening at failure, about 2 G_f / sigma_t, must stay below the spacing
    const double opening = strengths[t] > 0.0 ? 2.0 * energy / strengths[t] : 0.0;
    if (opening > pair->particle_spacing() && comm->me == 0)
      error->warning(FLERR,
                     "Fix sph/damage {}: a crack of atom type {} opens {:.3g} (2 G_f / "
                     "sigma_t) before it carries no stress, more than the particle spacing "
                     "{:.3g}: its faces part early and it takes less than G_f (doc/fracture.md)",
                     id, t, opening, pair->particle_spacing());
    if (!strength_field && !energy_field && bands[t].snaps_back()) {
      const double lch =
          CrackBand::characteristic_length(pair->material(t).youngs_modulus, strengths[t], energy);
      error->all(FLERR,
                 "Fix sph/damage {}: the crack band of atom type {} would snap back: its "
                 "width l_c = {:.4g} (band {} x dp) must be below 2 l_ch = 2 E G_f / sigma_t^2 = "
                 "{:.4g}; refine the particles or raise G_f",
                 id, t, band_width, band_factor, 2.0 * lch);
    }
  }
  // with per-atom fields every particle's own band must hold
  if (model == Model::SOFTENING && (strength_field || energy_field)) {
    tagint snapping = 0, any_snapping = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((atom->mask[i] & groupbit) && band_of(i).snaps_back())
        snapping = MAX(snapping, atom->tag[i]);
    MPI_Allreduce(&snapping, &any_snapping, 1, MPI_LMP_TAGINT, MPI_MAX, world);
    if (any_snapping)
      error->all(FLERR,
                 "Fix sph/damage {}: the crack band of atom {} (its strength and "
                 "fracture energy from the per-atom fields) would snap back: its width l_c = "
                 "{:.4g} must be below 2 l_ch = 2 E G_f / sigma_t^2; raise G_f or refine the "
                 "particles",
                 id, any_snapping, band_width);
  }
}

/* ---------------------------------------------------------------------- */

void FixSPHDamage::prepare_update(int integrated)
{
  // an atom of the group that no fix sph/solid integrates never softens: it must not count
  // as cracking, or the control would wait for it
  softened_bits |= integrated;
  // the first fix sph/solid of a step starts its count of atoms still cracking
  if (cracking_step != lmp->update->ntimestep) {
    cracking_step = lmp->update->ntimestep;
    cracking_here = 0;
  }
  if (crack_frame) turn_frames(integrated);
  average_opening_stress(integrated);
}

/* ----------------------------------------------------------------------
   split fixed, after the stress update of a step: the frames fixed at
   earlier steps turn by the spin that turned the effective stress (the
   Jaumann update of fix sph/solid), before anything reads them
------------------------------------------------------------------------- */

void FixSPHDamage::turn_frames(int integrated)
{
  const double *const *gradients = pair->velocity_gradients();
  // this fix's update() hides LAMMPS's Update, which holds the timestep
  const double dt = lmp->update->dt;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit) || !(mask[i] & integrated) || !frame_fixed(crack_frame[i])) continue;
    const double *g = gradients[i];
    const double L[3][3] = {{g[0], g[1], g[2]}, {g[3], g[4], g[5]}, {g[6], g[7], g[8]}};
    double Q[3][3];
    spin_rotation(L, dt, Q);
    rotate_crack_frame(Q, crack_frame[i]);
  }
}

/* ----------------------------------------------------------------------
   with a nonlocal onset, after the stress update of a step: the carried
   opening stress of the group averaged over R, for the intact local atoms
   the average can hold (those loaded past their own strength; for all
   others the gate is open or shut whatever the average)
------------------------------------------------------------------------- */

void FixSPHDamage::average_opening_stress(int integrated)
{
  if (!(onset_radius > 0.0)) return;
  // the list is built right after each re-neighbouring (a no-op on other steps): built
  // later, it would miss pairs that come within R before the next one, since the skin
  // bounds the motion since the last re-neighbouring, not since its own build
  neighbor->build_one(list);
  const int nlocal = atom->nlocal;
  double **x = atom->x;
  double **stress = atom->smd_stress;
  const double *damage = atom->damage;
  const double *rmass = atom->rmass;
  const double *rho = atom->rho;
  const int *mask = atom->mask;
  const bool planar = domain->dimension == 2;
  const bool effective = effective_stress != 0;

  opening.resize(atom->nmax);
  volumes.resize(atom->nmax);
  averaged.resize(nlocal);
  // particles outside the group weigh nothing; the gate can hold only the intact ones
  // loaded past their own strength, and with none of those anywhere there is nothing to do
  int held = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) {
      opening[i] = volumes[i] = 0.0;
      continue;
    }
    volumes[i] = rmass[i] / rho[i];
    if (crack_frame) {
      double carried[6];
      carried_stress(i, carried);
      opening[i] = planar ? largest_opening_stress<2>(carried) : largest_opening_stress<3>(carried);
    } else {
      opening[i] = planar ? carried_opening_stress<2>(stress[i], damage[i], effective)
                          : carried_opening_stress<3>(stress[i], damage[i], effective);
    }
    averaged[i] = opening[i];
    if (damage[i] <= 0.0 && opening[i] >= strength_of(i) && (mask[i] & integrated)) held = 1;
  }
  int any_held = 0;
  MPI_Allreduce(&held, &any_held, 1, MPI_INT, MPI_MAX, world);
  if (!any_held) return;
  comm->forward_comm(this);
  if (!held) return;

  const double inv_radius_sq = 1.0 / (onset_radius * onset_radius);
  const int inum = list->inum;
  const int *ilist = list->ilist;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    if (!(mask[i] & groupbit) || !(mask[i] & integrated)) continue;
    if (damage[i] > 0.0 || opening[i] < strength_of(i)) continue;
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    double sum = volumes[i] * opening[i], weights = volumes[i];
    const int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = xi - x[j][0], dy = yi - x[j][1], dz = zi - x[j][2];
      const double w = bell_weight(dx * dx + dy * dy + dz * dz, inv_radius_sq) * volumes[j];
      sum += w * opening[j];
      weights += w;
    }
    averaged[i] = sum / weights;
  }
}

/* ----------------------------------------------------------------------
   whether local atom i may start to crack this step
------------------------------------------------------------------------- */

bool FixSPHDamage::may_start(int i) const
{
  return !(onset_radius > 0.0) || onset_allowed(atom->damage[i], averaged[i], strength_of(i));
}

/* ----------------------------------------------------------------------
   after the stress update of a step: the damage of the local atoms
   [from, to) of the group (and under the paper's rule their stress)
------------------------------------------------------------------------- */

void FixSPHDamage::update(int from, int to, int integrated)
{
  if (model == Model::BRITTLE)
    fail_atoms(from, to, integrated);
  else if (crack_frame && domain->dimension == 2)
    soften_fixed_crack_atoms<2>(from, to, integrated);
  else if (crack_frame)
    soften_fixed_crack_atoms<3>(from, to, integrated);
  else if (domain->dimension == 2)
    soften_atoms<2>(from, to, integrated);
  else
    soften_atoms<3>(from, to, integrated);
}

/* ---------------------------------------------------------------------- */

template <int DIM> void FixSPHDamage::soften_atoms(int from, int to, int integrated)
{
  double **stress = atom->smd_stress;
  double *damage = atom->damage;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const double growth = max_increment();
  int cracking = 0;
  for (int i = from; i < to; i++) {
    if (!(mask[i] & groupbit) || !(mask[i] & integrated)) continue;
    if (!may_start(i)) continue;
    const SofteningStep step = strength_index < 0 && energy_index < 0
        ? soften_step<DIM>(bands[type[i]], stress[i], damage[i], growth)
        : soften_step<DIM>(band_of(i), stress[i], damage[i], growth);
    damage[i] = step.damage;
    if (still_cracking(step.target, step.damage, growth)) cracking++;
  }
  if (cracking) {
#if defined(_OPENMP)
#pragma omp atomic
#endif
    cracking_here += cracking;
  }
}

/* ----------------------------------------------------------------------
   split fixed: each plane softens on its own normal stress; the atom's
   damage is that of its most damaged plane
------------------------------------------------------------------------- */

template <int DIM> void FixSPHDamage::soften_fixed_crack_atoms(int from, int to, int integrated)
{
  double **stress = atom->smd_stress;
  double *damage = atom->damage;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const double growth = max_increment();
  const bool per_atom_band = strength_index >= 0 || energy_index >= 0;
  int cracking = 0;
  for (int i = from; i < to; i++) {
    if (!(mask[i] & groupbit) || !(mask[i] & integrated)) continue;
    if (!may_start(i)) continue;
    const FixedCrackStep step = per_atom_band
        ? soften_fixed_cracks<DIM>(band_of(i), cracked_planes[type[i]], stress[i], crack_frame[i],
                                   growth)
        : soften_fixed_cracks<DIM>(bands[type[i]], cracked_planes[type[i]], stress[i],
                                   crack_frame[i], growth);
    damage[i] = step.damage;
    if (step.cracking) cracking++;
  }
  if (cracking) {
#if defined(_OPENMP)
#pragma omp atomic
#endif
    cracking_here += cracking;
  }
}

/* ----------------------------------------------------------------------
   the paper's rule on the stress itself; in 2d on the in-plane principal
   stresses (sph_damage.h)
------------------------------------------------------------------------- */

void FixSPHDamage::fail_atoms(int from, int to, int integrated)
{
  double **stress = atom->smd_stress;
  double *damage = atom->damage;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const bool planar = domain->dimension == 2;
  for (int i = from; i < to; i++) {
    if (!(mask[i] & groupbit) || !(mask[i] & integrated) || damage[i] >= 1.0) continue;
    if (!may_start(i)) continue;
    const double strength = strength_of(i);
    double before[6];
    for (int c = 0; c < 6; c++) before[c] = stress[i][c];
    if (planar ? apply_tensile_failure_2d(stress[i], strength)
               : apply_tensile_failure(stress[i], strength)) {
      damage[i] = 1.0;
      // eq. (5) with d = 1: a completely damaged particle carries no stress at all
      if (!keep_residual)
        for (int c = 0; c < 6; c++) stress[i][c] = 0.0;
      // the elastic energy the failure took away
      const ElasticMaterial &m = pair->material(type[i]);
      const double lost = atom->rmass[i] / atom->rho[i] *
          (strain_energy_density(before, m.bulk_modulus(), m.shear_modulus()) -
           strain_energy_density(stress[i], m.bulk_modulus(), m.shear_modulus()));
#if defined(_OPENMP)
#pragma omp atomic
#endif
      released += lost;
    }
  }
}

/* ----------------------------------------------------------------------
   under a crack speed, the damage one step may add
------------------------------------------------------------------------- */

double FixSPHDamage::max_increment() const
{
  // lmp->update: update() names this fix's own method
  return crack_speed > 0.0 ? crack_speed * lmp->update->dt / band_width : HUGE_VAL;
}

/* ----------------------------------------------------------------------
   whether local atom i of the group is still cracking: softened by update(),
   its damage more than one step's growth behind what its stress calls for
------------------------------------------------------------------------- */

bool FixSPHDamage::lags(int i, const CrackBand &band) const
{
  if (!(atom->mask[i] & softened_bits)) return false;
  if (crack_frame) {
    const CrackedElasticity &planes = cracked_planes[atom->type[i]];
    return domain->dimension == 2
        ? fixed_cracks_lag<2>(band, planes, atom->smd_stress[i], crack_frame[i], max_increment())
        : fixed_cracks_lag<3>(band, planes, atom->smd_stress[i], crack_frame[i], max_increment());
  }
  const double d = atom->damage[i];
  const double target = domain->dimension == 2 ? soften<2>(band, atom->smd_stress[i], d)
                                               : soften<3>(band, atom->smd_stress[i], d);
  return still_cracking(target, d, max_increment());
}

/* ---------------------------------------------------------------------- */

bool FixSPHDamage::any_cracking()
{
  // counted by this step's update(), which has each atom's target at hand: the stress stays
  // as it left it until the step ends
  const int cracking = cracking_step == lmp->update->ntimestep && cracking_here > 0;
  int anywhere = 0;
  MPI_Allreduce(&cracking, &anywhere, 1, MPI_INT, MPI_MAX, world);
  return anywhere != 0;
}

/* ----------------------------------------------------------------------
   damaged (d > 0) and cracked particles of the group, and the energy the
   crack band has dissipated
------------------------------------------------------------------------- */

void FixSPHDamage::count(double *totals)
{
  double local[NVALUES + 1] = {0.0}, all[NVALUES + 1];
  const double *damage = atom->damage;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    local[NVALUES] += 1.0;
    if (!(damage[i] > 0.0)) continue;
    local[DAMAGED] += 1.0;
    if (model == Model::BRITTLE) {
      if (damage[i] >= CRACKED_SHARE) local[CRACKED] += 1.0;
      continue;
    }
    // the band's history once, for both its cracked state and its dissipation
    const CrackBand band = band_of(i);
    const double kappa = band.history(damage[i]);
    if (band.softened_share(kappa) >= CRACKED_SHARE) local[CRACKED] += 1.0;
    // under a crack speed, a particle whose damage is still catching up with its stress
    if (crack_speed > 0.0 && lags(i, band)) local[CRACKING] += 1.0;
    // per unit reference volume, the measure l_c is taken in: a cracked particle's current
    // volume grows with the crack's opening, which its continuity equation sees
    const double reference_volume =
        atom->rmass[i] / pair->material(atom->type[i]).reference_density;
    local[DISSIPATED] += reference_volume * dissipated(i, band, kappa);
  }
  if (model == Model::BRITTLE) local[DISSIPATED] = released;
  MPI_Allreduce(local, all, NVALUES + 1, MPI_DOUBLE, MPI_SUM, world);
  for (int k = 0; k < NVALUES; k++) totals[k] = all[k];
  totals[DAMAGED_FRACTION] = all[NVALUES] > 0.0 ? all[DAMAGED] / all[NVALUES] : 0.0;
}

/* ----------------------------------------------------------------------
   energy per unit volume the crack band of local atom i has dissipated, its
   history kappa at hand: under split fixed the sum over the planes of its
   frame
------------------------------------------------------------------------- */

double FixSPHDamage::dissipated(int i, const CrackBand &band, double kappa) const
{
  if (!crack_frame) return band.dissipated(kappa);
  double sum = 0.0;
  for (int k = 0; k < 3; k++) {
    const double d = crack_frame[i][PLANE_DAMAGE + k];
    if (d > 0.0) sum += band.dissipated(band.history(d));
  }
  return sum;
}

/* ----------------------------------------------------------------------
   the stress local atom i of the group carries
------------------------------------------------------------------------- */

void FixSPHDamage::carried_stress(int i, double out[6]) const
{
  const double *stress = atom->smd_stress[i];
  const bool planar = domain->dimension == 2;
  if (crack_frame) {
    const CrackedElasticity &planes = cracked_planes[atom->type[i]];
    if (planar)
      degrade_fixed_cracks<2>(stress, crack_frame[i], crack_faces, planes, out);
    else
      degrade_fixed_cracks<3>(stress, crack_frame[i], crack_faces, planes, out);
  } else {
    const double d = effective_stress ? atom->damage[i] : 0.0;
    if (planar)
      degrade_tension<2>(stress, d, out);
    else
      degrade_tension<3>(stress, d, out);
  }
}

/* ----------------------------------------------------------------------
   fraction of the group's particles that are damaged
------------------------------------------------------------------------- */

double FixSPHDamage::compute_scalar()
{
  double totals[NVALUES];
  count(totals);
  return totals[DAMAGED_FRACTION];
}

/* ----------------------------------------------------------------------
   1: damaged particles, 2: their fraction, 3: cracked particles (those that
   have lost CRACKED_SHARE of their strength, strength_lost()),
   4: energy dissipated: by the crack band, or under the paper's rule the
   elastic energy its failures took away, 5: particles cracking, whose
   damage lags what their stress calls for under a crack speed
------------------------------------------------------------------------- */

double FixSPHDamage::compute_vector(int n)
{
  double totals[NVALUES];
  count(totals);
  return totals[n];
}

/* ----------------------------------------------------------------------
   the energy taken away so far: rank 0 keeps the sum of all ranks
------------------------------------------------------------------------- */

void FixSPHDamage::write_restart(FILE *fp)
{
  double total = 0.0;
  MPI_Allreduce(&released, &total, 1, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me != 0) return;
  const int size = sizeof(double);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(&total, sizeof(double), 1, fp);
}

/* ---------------------------------------------------------------------- */

void FixSPHDamage::restart(char *buf)
{
  released = comm->me == 0 ? *reinterpret_cast<const double *>(buf) : 0.0;
}

/* ---------------------------------------------------------------------- */

int FixSPHDamage::pack_forward_comm(int n, int *list_, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    buf[m++] = opening[list_[k]];
    buf[m++] = volumes[list_[k]];
  }
  return m;
}

/* ---------------------------------------------------------------------- */

void FixSPHDamage::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int k = first; k < first + n; k++) {
    opening[k] = buf[m++];
    volumes[k] = buf[m++];
  }
}

/* ----------------------------------------------------------------------
   the crack frames of split fixed, per atom
------------------------------------------------------------------------- */

void FixSPHDamage::grow_arrays(int nmax)
{
  memory->grow(crack_frame, nmax, CRACK_FRAME_SIZE, "sph/damage:crack_frame");
  array_atom = crack_frame;
}

/* ---------------------------------------------------------------------- */

void FixSPHDamage::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < CRACK_FRAME_SIZE; k++) crack_frame[j][k] = crack_frame[i][k];
}

/* ----------------------------------------------------------------------
   a new atom is intact: no frame yet
------------------------------------------------------------------------- */

void FixSPHDamage::set_arrays(int i)
{
  for (int k = 0; k < CRACK_FRAME_SIZE; k++) crack_frame[i][k] = 0.0;
}

/* ---------------------------------------------------------------------- */

int FixSPHDamage::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < CRACK_FRAME_SIZE; k++) buf[k] = crack_frame[i][k];
  return CRACK_FRAME_SIZE;
}

/* ---------------------------------------------------------------------- */

int FixSPHDamage::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < CRACK_FRAME_SIZE; k++) crack_frame[nlocal][k] = buf[k];
  return CRACK_FRAME_SIZE;
}

/* ----------------------------------------------------------------------
   per-atom restart: the count of values first, as LAMMPS's restart files
   chain the fixes' per-atom values
------------------------------------------------------------------------- */

int FixSPHDamage::pack_restart(int i, double *buf)
{
  buf[0] = CRACK_FRAME_SIZE + 1;
  for (int k = 0; k < CRACK_FRAME_SIZE; k++) buf[k + 1] = crack_frame[i][k];
  return CRACK_FRAME_SIZE + 1;
}

/* ---------------------------------------------------------------------- */

void FixSPHDamage::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < CRACK_FRAME_SIZE; k++) crack_frame[nlocal][k] = extra[nlocal][m++];
}

/* ---------------------------------------------------------------------- */

int FixSPHDamage::size_restart(int /*nlocal*/)
{
  return CRACK_FRAME_SIZE + 1;
}

/* ---------------------------------------------------------------------- */

int FixSPHDamage::maxsize_restart()
{
  return crack_frame ? CRACK_FRAME_SIZE + 1 : 0;
}

/* ---------------------------------------------------------------------- */

double FixSPHDamage::memory_usage()
{
  return crack_frame ? static_cast<double>(atom->nmax) * CRACK_FRAME_SIZE * sizeof(double) : 0.0;
}
