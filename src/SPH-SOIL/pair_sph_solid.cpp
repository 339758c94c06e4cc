/* ----------------------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// SPH solid of Bui et al. (soil cracking with mesh-free SPH): continuity (eq. 3), momentum
// (eq. 4) with artificial viscosity and 3D artificial stress, velocity gradient for the
// Jaumann-Hooke update (eqs. 7, 9, 10).  The force pass is a pure function of the state:
// density and stress are advanced by fix sph/solid, which calls the gradient pass.

#include "pair_sph_solid.h"

#include "atom.h"
#include "citeme.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "fix_sph_damage.h"
#include "fix_sph_wall.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "potential_file_reader.h"
#include "sph_correction.h"
#include "sph_crack.h"
#include "sph_momentum.h"
#include "sph_stabilisation.h"
#include "sph_wall.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace SPHSoil;

namespace {
const char cite_sph_soil[] =
    "pair_style sph/solid, SPH-SOIL package: doi:10.48550/arXiv.1503.01172\n\n"
    "@inproceedings{Bui2015,\n"
    " author = {Bui, H. H. and Nguyen, G. D. and Kodikara, J. and Sanchez, M.},\n"
    " title = {Soil cracking modelling using the mesh-free {SPH} method},\n"
    " booktitle = {{ANZ} 2015: 12th Australia New Zealand Conference on Geomechanics},\n"
    " publisher = {ISSMGE},\n"
    " pages = {122--129},\n"
    " year = {2015}\n"
    "}\n\n";

// One scratch row per atom serves both passes.  First pass: velocity gradient, then the
// moment matrix M (its inverse after the pass); with the hourglass control then the
// displacement gradient and the walls' share of M, which the first pass keeps apart from the
// soil's (M is their sum, the soil's share alone corrects the displacement gradient, whose
// virtual particles have no displacement of their own).  Force pass: the force terms of
// sph_momentum.h: (sigma / rho^2) M^-1 and Gray's R, over the velocity gradient and M.  The
// gradient is spent by then (fix sph/solid has advanced the stress with it) and M^-1 is read
// out before P overwrites it; the displacement gradient stays where it is for the force pass.
constexpr int GRADIENT = 0, NGRADIENT = 9, MOMENT = 9;
constexpr int DISPLACEMENT_GRADIENT = 15, WALL_MOMENT = 24;
static_assert(MOMENT + 6 == PairSPHSolid::NFIRST_PASS, "the first pass's row: gradient, moment");
static_assert(DISPLACEMENT_GRADIENT == PairSPHSolid::NFIRST_PASS &&
                  DISPLACEMENT_GRADIENT >= NTERMS &&
                  WALL_MOMENT + 6 == PairSPHSolid::NFIRST_PASS_HOURGLASS,
              "the hourglass row: the first pass's, displacement gradient, walls' moment");
static_assert(PairSPHSolid::NFIRST_PASS >= NTERMS, "the force terms fit a first-pass row");
constexpr int PAIR_BLOCK = 16;    // neighbours computed together in one SIMD loop

// The force pass's packed neighbour values: one row of PAIR_BLOCK columns per quantity.
// x_i - x_j, |x_i - x_j|^2, m_i m_j, rho_j, the force terms; v_i - v_j and the pair's mean
// sound speed (viscosity); u_j, its gradient and the pair's hourglass modulus (hourglass
// control); whether the pair may be cracked, c_j and the crack field of j (cut pairs).
constexpr int PACK_DEL = 0, PACK_RSQ = 3, PACK_MASSES = 4, PACK_RHO = 5, PACK_TERMS = 6;
constexpr int PACK_VELOCITY = PACK_TERMS + NTERMS, PACK_SOUND_SPEED = PACK_VELOCITY + 3;
constexpr int PACK_DISPLACEMENT = PACK_SOUND_SPEED + 1;
constexpr int PACK_DISPLACEMENT_GRADIENT = PACK_DISPLACEMENT + 3;
constexpr int PACK_HOURGLASS_MODULUS = PACK_DISPLACEMENT_GRADIENT + NGRADIENT;
constexpr int PACK_CUT_PAIR = PACK_HOURGLASS_MODULUS + 1, PACK_CUT = PACK_CUT_PAIR + 1;
constexpr int PACK_CRACK_FIELD = PACK_CUT + 1;
constexpr int NPACKED = PACK_CRACK_FIELD + PairSPHSolid::NCRACK_FIELD;

// the N values of lane k from rows row.. of a packed block, into a per-lane array that the
// compiler keeps in registers once the copy is unrolled
template <int N>
inline void unpack(const double (*packed)[PAIR_BLOCK], int row, int k, double *values)
{
#pragma GCC unroll 16
  for (int c = 0; c < N; c++) values[c] = packed[row + c][k];
}
constexpr double VISCOSITY_GUARD = 0.01;    // Monaghan's 0.01 h^2 against coincident pairs
// below h = dp the support holds only nearest neighbours; far above it the cubic spline
// pairs particles up (the pairing instability)
constexpr double MIN_H_OVER_DX = 1.0, MAX_H_OVER_DX = 3.0;
// dp and the particles' own size m/rho must agree within this factor: dp sets the kernel
// width, so a unit slip in either silently changes the model
constexpr double SPACING_TOLERANCE = 2.0;
// the defaults of pair_style sph/solid (doc/pair_sph_solid.rst)
constexpr double DEFAULT_H_OVER_DX = 1.3;
constexpr double DEFAULT_ALPHA = 1.0, DEFAULT_BETA = 1.0;
constexpr double DEFAULT_STRESS_EPSILON = 0.3;
constexpr int DEFAULT_STRESS_EXPONENT = 4;
constexpr double DEFAULT_HOURGLASS = 0.0;    // off: the paper's scheme
// at alpha E the control is as stiff as the soil on the particle-scale mode; beyond that it
// would set the particles' response instead of the material (the mould's bottom rows fail
// already at 1, doc/desiccation.md)
constexpr double MAX_HOURGLASS = 1.0;

// del = x_a - x_b of a wall pair (in 2D the out-of-plane z stays out), and its square
inline double wall_separation(const double *xa, const double *xb, bool planar, double del[3])
{
  del[0] = xa[0] - xb[0];
  del[1] = xa[1] - xb[1];
  del[2] = planar ? 0.0 : xa[2] - xb[2];
  return del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
}
}    // namespace

/* ---------------------------------------------------------------------- */

PairSPHSolid::PairSPHSolid(LAMMPS *lmp) :
    Pair(lmp), spacing(0.0), stress_offset(0.0), mean_sound_speed(nullptr),
    hourglass_modulus(nullptr), cutoff(0.0), inv_kernel_at_spacing(0.0), viscosity_h_sq_eps(0.0),
    nmax(0), scratch(nullptr), first_pass_width(NFIRST_PASS), displacement(nullptr),
    hourglass_active(0), volume(nullptr), moments_current(0), scratch_holds(SCRATCH_EMPTY),
    last_gradient_step(-1), crack_flag(0), through_own_cut(0.0), crack_active(0),
    effective_stress_flag(0), crack_cut(nullptr), crack_field(nullptr), crack_zone(nullptr),
    crack_field_step(-1), comm_stage(COMM_TERMS), wall_groupbits(0), list_epoch(0),
    wall_pairs_build({-1, -1})
{
  if (lmp->citeme) lmp->citeme->add(cite_sph_soil);
  set_defaults();
  single_enable = 0;
  restartinfo = 1;
  writedata = 1;
  manybody_flag = 1;                 // forces depend on per-atom state, not on pair distances alone
  comm_forward = NTERMS + 3;         // terms, density, damage and cut
  comm_reverse = NFIRST_PASS + 1;    // first-pass sums and the density rate
}

/* ---------------------------------------------------------------------- */

void PairSPHSolid::set_defaults()
{
  h_over_dx = DEFAULT_H_OVER_DX;
  viscosity_flag = 1;
  alpha = DEFAULT_ALPHA;
  beta = DEFAULT_BETA;
  hourglass_alpha = DEFAULT_HOURGLASS;
  artificial_stress_flag = 1;
  stress_epsilon = DEFAULT_STRESS_EPSILON;
  stress_exponent = DEFAULT_STRESS_EXPONENT;
  stress_form = MEAN_FREE;
  continuity_flag = 1;
  correction_flag = 1;
}

/* ---------------------------------------------------------------------- */

PairSPHSolid::~PairSPHSolid()
{
  if (copymode) return;
  memory->destroy(scratch);
  memory->destroy(volume);
  memory->destroy(displacement);
  memory->destroy(crack_field);
  memory->destroy(crack_zone);
  memory->destroy(crack_cut);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(mean_sound_speed);
    memory->destroy(hourglass_modulus);
  }
}

/* ---------------------------------------------------------------------- */

void PairSPHSolid::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(mean_sound_speed, n + 1, n + 1, "pair:mean_sound_speed");
  memory->create(hourglass_modulus, n + 1, n + 1, "pair:hourglass_modulus");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 0;
  materials.assign(n + 1, ElasticMaterial());
  strengths.assign(n + 1, 0.0);
  fracture_energies.assign(n + 1, 0.0);
  material_set.assign(n + 1, 0);
}

/* ----------------------------------------------------------------------
   pair_style sph/solid dp [hdx value] [viscosity alpha beta | off]
                           [artificial_stress eps n | off] [continuity yes/no]
                           [gradient_correction yes/no] [hourglass alpha]
------------------------------------------------------------------------- */

void PairSPHSolid::settings(int narg, char **arg)
{
  if (narg < 1) utils::missing_cmd_args(FLERR, "pair_style sph/solid", error);

  set_defaults();    // a repeated pair_style command starts again from the defaults

  spacing = utils::numeric(FLERR, arg[0], false, lmp);
  if (!(spacing > 0.0))
    error->all(FLERR, "Pair style sph/solid: particle spacing {} must be > 0", arg[0]);

  int iarg = 1;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "hdx") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style sph/solid hdx", error);
      h_over_dx = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(h_over_dx >= MIN_H_OVER_DX && h_over_dx <= MAX_H_OVER_DX))
        error->all(FLERR, "Pair style sph/solid: hdx {} must lie in [{}, {}]", arg[iarg + 1],
                   MIN_H_OVER_DX, MAX_H_OVER_DX);
      iarg += 2;
    } else if (strcmp(arg[iarg], "viscosity") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style sph/solid viscosity", error);
      if (strcmp(arg[iarg + 1], "off") == 0) {
        viscosity_flag = 0;
        iarg += 2;
      } else {
        if (iarg + 3 > narg)
          utils::missing_cmd_args(FLERR, "pair_style sph/solid viscosity", error);
        viscosity_flag = 1;
        alpha = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        beta = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
        if (!(alpha >= 0.0) || !(beta >= 0.0))
          error->all(FLERR, "Pair style sph/solid: viscosity alpha {} and beta {} must be >= 0",
                     arg[iarg + 1], arg[iarg + 2]);
        iarg += 3;
      }
    } else if (strcmp(arg[iarg], "hourglass") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style sph/solid hourglass", error);
      hourglass_alpha = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(hourglass_alpha >= 0.0 && hourglass_alpha <= MAX_HOURGLASS))
        error->all(FLERR, "Pair style sph/solid: hourglass alpha {} must lie in [0, {}]",
                   arg[iarg + 1], MAX_HOURGLASS);
      iarg += 2;
    } else if (strcmp(arg[iarg], "artificial_stress") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style sph/solid artificial_stress", error);
      if (strcmp(arg[iarg + 1], "off") == 0) {
        artificial_stress_flag = 0;
        iarg += 2;
      } else {
        if (iarg + 3 > narg)
          utils::missing_cmd_args(FLERR, "pair_style sph/solid artificial_stress", error);
        artificial_stress_flag = 1;
        stress_epsilon = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        stress_exponent = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
        if (!(stress_epsilon > 0.0 && stress_epsilon <= 1.0))
          error->all(FLERR, "Pair style sph/solid: artificial_stress epsilon {} must lie in (0, 1]",
                     arg[iarg + 1]);
        if (stress_exponent < 1 || stress_exponent > MAX_STRESS_EXPONENT)
          error->all(FLERR, "Pair style sph/solid: artificial_stress exponent {} must be 1 to {}",
                     arg[iarg + 2], MAX_STRESS_EXPONENT);
        iarg += 3;
        if (iarg < narg && strcmp(arg[iarg], "gray") == 0) {
          stress_form = GRAY;
          iarg++;
        } else if (iarg < narg && strcmp(arg[iarg], "mean_free") == 0) {
          stress_form = MEAN_FREE;
          iarg++;
        }
      }
    } else if (strcmp(arg[iarg], "gradient_correction") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style sph/solid gradient_correction", error);
      correction_flag = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "continuity") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style sph/solid continuity", error);
      continuity_flag = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else {
      error->all(FLERR, "Pair style sph/solid: unknown keyword {}", arg[iarg]);
    }
  }

  setup_kernel();
}

/* ----------------------------------------------------------------------
   kernel and the constants derived from it
------------------------------------------------------------------------- */

void PairSPHSolid::setup_kernel()
{
  kernel = CubicSplineKernel(h_over_dx * spacing, domain->dimension);
  inv_kernel_at_spacing = 1.0 / kernel.value(spacing);
  viscosity_h_sq_eps = VISCOSITY_GUARD * smoothing_length() * smoothing_length();
  cutoff = kernel.support();
  stress_offset = stress_form == MEAN_FREE
      ? artificial_stress_lattice_mean(kernel, spacing, domain->dimension, stress_exponent)
      : 0.0;
}

/* ----------------------------------------------------------------------
   pair_coeff I I E nu rho0 [sigma_t [G_f]]
   pair_coeff I I file <material file> <material name>
   materials belong to atom types, so I and J must name the same types
------------------------------------------------------------------------- */

void PairSPHSolid::coeff(int narg, char **arg)
{
  if (narg < 3) utils::missing_cmd_args(FLERR, "pair_coeff sph/solid", error);
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  if (ilo != jlo || ihi != jhi) {
    // a cross pair follows from its two types' materials; 'from_types' is what
    // write_data pair ij and write_coeff write for it, so that their files read back
    if (narg == 3 && strcmp(arg[2], "from_types") == 0) return;
    error->all(FLERR,
               "Pair coeff sph/solid: materials are per atom type, so the two type arguments "
               "{} {} must name the same types (e.g. pair_coeff 1 1 or pair_coeff * *); a "
               "cross pair takes only 'from_types'",
               arg[0], arg[1]);
  }

  ElasticMaterial m;
  double strength = 0.0, energy = 0.0;
  if (strcmp(arg[2], "file") == 0) {
    if (narg < 5) utils::missing_cmd_args(FLERR, "pair_coeff sph/solid file", error);
    if (narg > 5)
      error->all(FLERR,
                 "Pair coeff sph/solid: unexpected argument {} after 'file <file> "
                 "<material>'",
                 arg[5]);
    read_material_file(arg[3], arg[4], m, strength, energy);
  } else {
    if (narg < 5)
      error->all(FLERR,
                 "Pair coeff sph/solid: expected 'pair_coeff I I E nu rho0 [sigma_t [G_f]]', "
                 "got {} arguments",
                 narg);
    if (narg > 7)
      error->all(FLERR,
                 "Pair coeff sph/solid: unexpected argument {} after "
                 "'E nu rho0 sigma_t G_f'",
                 arg[7]);
    m.youngs_modulus = utils::numeric(FLERR, arg[2], false, lmp);
    m.poisson_ratio = utils::numeric(FLERR, arg[3], false, lmp);
    m.reference_density = utils::numeric(FLERR, arg[4], false, lmp);
    if (narg >= 6) {
      strength = utils::numeric(FLERR, arg[5], false, lmp);
      if (!(strength > 0.0))
        error->all(FLERR, "Pair coeff sph/solid: tensile strength {} must be > 0", arg[5]);
    }
    if (narg == 7) {
      energy = utils::numeric(FLERR, arg[6], false, lmp);
      if (!(energy > 0.0))
        error->all(FLERR, "Pair coeff sph/solid: fracture energy {} must be > 0", arg[6]);
    }
  }
  for (int i = ilo; i <= ihi; i++) set_material(i, m, strength, energy);
}

/* ---------------------------------------------------------------------- */

void PairSPHSolid::set_material(int type, const ElasticMaterial &m, double strength, double energy)
{
  if (!(m.youngs_modulus > 0.0))
    error->all(FLERR, "Pair coeff sph/solid: Young's modulus {} must be > 0", m.youngs_modulus);
  if (!(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5))
    error->all(FLERR, "Pair coeff sph/solid: Poisson's ratio {} must lie in (-1, 0.5)",
               m.poisson_ratio);
  if (!(m.reference_density > 0.0))
    error->all(FLERR, "Pair coeff sph/solid: reference density {} must be > 0",
               m.reference_density);

  materials[type] = m;
  strengths[type] = strength;
  fracture_energies[type] = energy;
  material_set[type] = 1;
  // only the diagonal: pairs of different types follow from the two materials, like mixing
  setflag[type][type] = 1;
}

/* ----------------------------------------------------------------------
   material file: one line per material, "name E nu rho0 sigma_t [G_f]"
------------------------------------------------------------------------- */

void PairSPHSolid::read_material_file(const char *file, const char *name, ElasticMaterial &m,
                                      double &strength, double &energy)
{
  // E nu rho0 sigma_t G_f, and whether the line gives G_f
  double values[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  int found = 0;
  if (comm->me == 0) {
    PotentialFileReader reader(lmp, file, "sph/solid material");
    char *line;
    while ((line = reader.next_line(5))) {
      try {
        ValueTokenizer words(line);
        if (words.next_string() != name) continue;
        for (int k = 0; k < 4; k++) values[k] = words.next_double();
        if (words.has_next()) {
          values[4] = words.next_double();
          values[5] = 1.0;
        }
        if (words.has_next())
          error->one(FLERR,
                     "Pair coeff sph/solid: material {} in file {} has more than the "
                     "five values E nu rho0 sigma_t G_f",
                     name, file);
        found = 1;
        break;
      } catch (TokenizerException &e) {
        error->one(FLERR, "Pair coeff sph/solid: bad line in material file {}: {}", file, e.what());
      }
    }
  }
  MPI_Bcast(&found, 1, MPI_INT, 0, world);
  if (!found)
    error->all(FLERR, "Pair coeff sph/solid: material {} not found in file {}", name, file);
  MPI_Bcast(values, 6, MPI_DOUBLE, 0, world);
  m.youngs_modulus = values[0];
  m.poisson_ratio = values[1];
  m.reference_density = values[2];
  strength = values[3];
  energy = values[4];
  if (!(strength > 0.0))
    error->all(FLERR, "Pair coeff sph/solid: tensile strength {} of material {} must be > 0",
               strength, name);
  if (values[5] > 0.0 && !(energy > 0.0))
    error->all(FLERR,
               "Pair coeff sph/solid: fracture energy {} of material {} in file {} "
               "must be > 0",
               energy, name, file);
}

/* ---------------------------------------------------------------------- */

void PairSPHSolid::init_style()
{
  if (!atom->style_match("sph/solid"))
    error->all(FLERR, "Pair style sph/solid requires atom_style sph/solid");
  if (!comm->ghost_velocity)
    error->all(FLERR, "Pair style sph/solid requires ghost velocities: use 'comm_modify vel yes'");
  if (update->whichflag == 2)
    error->all(FLERR, "Pair style sph/solid has no potential energy of positions to minimize");
  if (update->whichflag == 1 && update->nsteps > 0 &&
      modify->get_fix_by_style("^sph/solid").empty())
    error->all(FLERR,
               "Pair style sph/solid: a run needs fix sph/solid to advance density and stress");

  // the walls, and the atoms, may have changed since the last run: nothing kept per build
  // of the list serves
  list_epoch++;
  walls.clear();
  wall_groupbits = 0;
  for (auto &fix : modify->get_fix_by_style("^sph/wall")) {
    auto wall = dynamic_cast<FixSPHWall *>(fix);
    walls.push_back(wall);
    if (wall_groupbits & wall->groupbit)
      error->all(FLERR, "Pair style sph/solid: fix sph/wall {} shares atoms with another wall",
                 fix->id);
    wall_groupbits |= wall->groupbit;
  }

  // fix sph/damage asks for cracks that cut pairs, and under the crack band model the atoms'
  // stress is their effective stress; each fix owns the strength of its atoms
  crack_flag = effective_stress_flag = 0;
  int through_fixes = 0, cutting_fixes = 0;
  damage_fixes.clear();
  fixed_crack_fixes.clear();
  for (auto &fix : modify->get_fix_by_style("^sph/damage")) {
    auto damage_fix = dynamic_cast<FixSPHDamage *>(fix);
    damage_fixes.push_back(damage_fix);
    if (damage_fix->has_fixed_cracks()) fixed_crack_fixes.push_back(damage_fix);
    if (damage_fix->cuts_pairs()) crack_flag = 1;
    if (damage_fix->stress_is_effective()) effective_stress_flag = 1;
    cutting_fixes += damage_fix->cuts_pairs();
    through_fixes += damage_fix->sees_through_own_cut();
  }
  // a pair of two groups' particles takes one rule
  if (through_fixes > 0 && through_fixes < cutting_fixes)
    error->all(FLERR,
               "Pair sph/solid: the fix sph/damage commands that cut pairs must all "
               "give cut through, or none");
  through_own_cut = through_fixes > 0 ? 1.0 : 0.0;
  if (crack_flag && !crack_field) nmax = 0;    // regrow with the crack arrays
  if (hourglass_on() && !correction_flag)
    error->all(FLERR,
               "Pair style sph/solid: hourglass needs gradient_correction yes, which "
               "makes the displacement gradient exact for a linear field");
  const int width = hourglass_on() ? NFIRST_PASS_HOURGLASS : NFIRST_PASS;
  if (width != first_pass_width || (hourglass_on() && !displacement)) nmax = 0;    // regrow
  first_pass_width = width;
  hourglass_active = 0;
  // first-pass sums and the density rate back; forward the force terms, density, damage and
  // cut, and for the hourglass control the displacement gradient
  comm_reverse = first_pass_width + 1;
  comm_forward = NTERMS + 3 + (hourglass_on() ? NGRADIENT : 0);
  crack_active = 0;

  check_atoms();
  last_gradient_step = -1;
  neighbor->add_request(this);
}

/* ----------------------------------------------------------------------
   every atom needs a mass and a density before the first pass divides by them
------------------------------------------------------------------------- */

void PairSPHSolid::check_atoms()
{
  const double *rmass = atom->rmass;
  const double *rho = atom->rho;
  const int *type = atom->type;
  tagint bad_mass = MAXTAGINT, bad_density = MAXTAGINT, bad_type = MAXTAGINT;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(rmass[i] > 0.0)) bad_mass = MIN(bad_mass, atom->tag[i]);
    if (!(rho[i] > 0.0)) bad_density = MIN(bad_density, atom->tag[i]);
    if (!material_set[type[i]]) bad_type = MIN(bad_type, atom->tag[i]);
  }
  tagint bad[3] = {bad_mass, bad_density, bad_type}, all_bad[3];
  MPI_Allreduce(bad, all_bad, 3, MPI_LMP_TAGINT, MPI_MIN, world);
  if (all_bad[0] != MAXTAGINT)
    error->all(FLERR,
               "Pair style sph/solid: atom {} has no positive mass; set it with "
               "'set ... mass'",
               all_bad[0]);
  if (all_bad[1] != MAXTAGINT)
    error->all(FLERR,
               "Pair style sph/solid: atom {} has no positive density; set it with "
               "'set ... sph/rho'",
               all_bad[1]);
  if (all_bad[2] != MAXTAGINT)
    error->all(FLERR, "Pair style sph/solid: atom {} has a type without pair_coeff material",
               all_bad[2]);

  double local_volume = 0.0, volume = 0.0;
  for (int i = 0; i < atom->nlocal; i++) local_volume += rmass[i] / rho[i];
  MPI_Allreduce(&local_volume, &volume, 1, MPI_DOUBLE, MPI_SUM, world);
  if (atom->natoms > 0) {
    const int dim = domain->dimension;
    const double particle_size = std::pow(volume / static_cast<double>(atom->natoms), 1.0 / dim);
    if (!(spacing <= SPACING_TOLERANCE * particle_size &&
          particle_size <= SPACING_TOLERANCE * spacing))
      error->all(FLERR,
                 "Pair style sph/solid: particle spacing dp = {:.6g} disagrees with the "
                 "particles' size (m/rho)^(1/{}) = {:.6g}; dp must be the spacing the masses "
                 "were set for",
                 spacing, dim, particle_size);
  }
}

/* ---------------------------------------------------------------------- */

double PairSPHSolid::init_one(int i, int j)
{
  if (!material_set[i] || !material_set[j])
    error->all(FLERR, "Pair style sph/solid: no material for atom type {} (pair_coeff {} {})",
               material_set[i] ? j : i, material_set[i] ? j : i, material_set[i] ? j : i);
  mean_sound_speed[i][j] = mean_sound_speed[j][i] =
      0.5 * (materials[i].sound_speed() + materials[j].sound_speed());
  hourglass_modulus[i][j] = hourglass_modulus[j][i] =
      hourglass_alpha * 0.5 * (materials[i].youngs_modulus + materials[j].youngs_modulus);
  return cutoff;
}

/* ---------------------------------------------------------------------- */

double PairSPHSolid::max_sound_speed() const
{
  double c = 0.0;
  for (int t = 1; t <= atom->ntypes; t++)
    if (material_set[t]) c = MAX(c, materials[t].sound_speed());
  return c;
}

/* ---------------------------------------------------------------------- */

void PairSPHSolid::grow_atom_arrays()
{
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(scratch);
    memory->destroy(volume);
    memory->destroy(displacement);
    memory->destroy(crack_field);
    memory->destroy(crack_zone);
    memory->destroy(crack_cut);
    crack_field_step = -1;
    memory->create(scratch, nmax, first_pass_width, "pair:scratch");
    memory->create(volume, nmax, "pair:volume");
    if (hourglass_on()) memory->create(displacement, nmax, 3, "pair:displacement");
    if (crack_flag) {
      memory->create(crack_field, nmax, NCRACK_FIELD, "pair:crack_field");
      memory->create(crack_zone, nmax, "pair:crack_zone");
      memory->create(crack_cut, nmax, "pair:crack_cut");
    }
  }
}

/* ----------------------------------------------------------------------
   index of the wall holding a virtual atom with this mask
------------------------------------------------------------------------- */

int PairSPHSolid::find_wall(int mask) const
{
  for (int w = 0; w < (int) walls.size(); w++)
    if (mask & walls[w]->groupbit) return w;
  return -1;
}

/* ----------------------------------------------------------------------
   a run's setup, after its neighbour build: counted, so that data kept per
   build are taken again (neighbor->ncalls starts again from 0)
------------------------------------------------------------------------- */

void PairSPHSolid::setup()
{
  list_epoch++;
}

/* ---------------------------------------------------------------------- */

PairSPHSolid::NeighborBuild PairSPHSolid::neighbor_build() const
{
  return {list_epoch, neighbor->ncalls, neighbor->lastcall};
}

/* ----------------------------------------------------------------------
   v_a - v_wall of a real atom a, of which a virtual partner b takes the
   no-slip share: v_a - v_b = beta_ab (v_a - v_wall)
------------------------------------------------------------------------- */

void PairSPHSolid::wall_velocity_difference(int a, const FixSPHWall *wall, double dv[3]) const
{
  const double *va = atom->v[a];
  const double *vw = wall->velocity();
  for (int k = 0; k < 3; k++) dv[k] = va[k] - vw[k];
  // an interface with a shear strength holds the particles by its own traction (fix
  // sph/wall): the virtual particles keep only the normal part of the no-slip condition
  if (wall->slips())
    for (int k = 0; k < 3; k++)
      if (k != wall->normal_axis()) dv[k] = 0.0;
}

/* ----------------------------------------------------------------------
   the wall pairs of the current neighbour list, grouped by real atom and
   wall (a counting sort of the list's pairs with one virtual atom); once
   per build
------------------------------------------------------------------------- */

void PairSPHSolid::update_wall_pairs()
{
  const std::array<bigint, 2> build = {list_epoch,
                                       walls.empty() ? -1 : walls[0]->neighbor_builds()};
  if (wall_pairs_build == build) return;
  wall_pairs_build = build;
  wall_group_atom.clear();
  wall_group_wall.clear();
  wall_first.assign(1, 0);
  wall_partners.clear();
  if (!wall_groupbits) return;

  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  const int walls_present = wall_groupbits;

  // a pair of two virtual atoms has no force; without Newton's third law a ghost's owner
  // has the pair in its own list
  auto partner_of = [&](int i, int j, int &real, int &virt) {
    const bool virtual_i = mask[i] & walls_present, virtual_j = mask[j] & walls_present;
    if (virtual_i == virtual_j) return false;
    real = virtual_j ? i : j;
    virt = virtual_j ? j : i;
    return newton_pair || real < nlocal;
  };

  wall_count.assign(nall + 1, 0);
  for (int pass = 0; pass < 2; pass++) {
    for (int ii = 0; ii < list->inum; ii++) {
      const int i = ilist[ii];
      const int *jlist = firstneigh[i];
      for (int jj = 0; jj < numneigh[i]; jj++) {
        int real, virt;
        if (!partner_of(i, jlist[jj] & NEIGHMASK, real, virt)) continue;
        if (pass == 0)
          wall_count[real + 1]++;
        else
          wall_partners[wall_count[real]++] = virt;
      }
    }
    if (pass == 0) {
      for (int a = 0; a < nall; a++) wall_count[a + 1] += wall_count[a];
      // wall_count[a]: where atom a's partners start; the fill moves it to where they end
      wall_partners.resize(wall_count[nall]);
    }
  }

  // wall_count[a] is now where atom a's partners end; group them by wall
  int start = 0;
  for (int a = 0; a < nall; a++) {
    const int end = wall_count[a];
    if (end == start) continue;
    int *partners = wall_partners.data();
    if (walls.size() > 1)
      std::stable_sort(partners + start, partners + end, [&](int b, int c) {
        return find_wall(mask[b]) < find_wall(mask[c]);
      });
    for (int n = start; n < end; n++) {
      const int wall = find_wall(mask[partners[n]]);
      if (n == start || wall != wall_group_wall.back()) {
        if (n > start) wall_first.push_back(n);
        wall_group_atom.push_back(a);
        wall_group_wall.push_back(wall);
      }
    }
    wall_first.push_back(end);
    start = end;
  }
}

/* ----------------------------------------------------------------------
   first-pass sums of the wall groups [from, to): only the real atom a gains,
   with v_b - v_a = -beta_ab (v_a - v_wall), so that L_a and drho_a take the
   wall's velocity difference times sums over the partners
------------------------------------------------------------------------- */

void PairSPHSolid::wall_gradient_sums(int from, int to, double **rows, double *drho)
{
  double **x = atom->x;
  const double *rmass = atom->rmass;
  const double *vol = volume;
  const CubicSplineKernel w_kernel = kernel;
  const double cutoff_sq = cutoff * cutoff;
  const bool planar = domain->dimension == 2;
  // with the hourglass control the walls' share of M stays apart from the soil's
  const int share = hourglass_on() ? WALL_MOMENT : MOMENT;
  constexpr int vrow[6] = {0, 1, 2, 0, 0, 1}, vcol[6] = {0, 1, 2, 1, 2, 2};

  for (int k = from; k < to; k++) {
    const int a = wall_group_atom[k];
    const FixSPHWall *wall = walls[wall_group_wall[k]];
    const double *xa = x[a];
    const double inside = wall->distance_inside(xa), beta_max = wall->beta_max();
    // sums of V_b beta_ab grad_a W_ab, m_b beta_ab grad_a W_ab and V_b gw del (x) del
    double volume_sum[3] = {0.0, 0.0, 0.0}, mass_sum[3] = {0.0, 0.0, 0.0};
    double moment[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    for (int n = wall_first[k]; n < wall_first[k + 1]; n++) {
      const int b = wall_partners[n];
      const double *xb = x[b];
      double del[3];
      const double rsq = wall_separation(xa, xb, planar, del);
      if (rsq >= cutoff_sq) continue;
      const double gw = w_kernel.gradient_over_r(sqrt(rsq));
      const double no_slip = no_slip_beta(inside, wall->distance_outside(xb), beta_max);
      const double volume_weight = vol[b] * gw;
      const double velocity_weight = no_slip * gw;
      for (int c = 0; c < 3; c++) {
        volume_sum[c] += vol[b] * velocity_weight * del[c];
        mass_sum[c] += rmass[b] * velocity_weight * del[c];
      }
      if (correction_flag)
        for (int m = 0; m < 6; m++) moment[m] += volume_weight * del[vrow[m]] * del[vcol[m]];
    }

    double dv[3];
    wall_velocity_difference(a, wall, dv);
    double *La = rows[a] + GRADIENT;
    for (int r = 0; r < 3; r++)
      for (int c = 0; c < 3; c++) La[3 * r + c] -= dv[r] * volume_sum[c];
    drho[a] += dv[0] * mass_sum[0] + dv[1] * mass_sum[1] + dv[2] * mass_sum[2];
    if (correction_flag) {
      // a virtual particle's velocity is relative to a alone and carries none of the
      // stretching along the plane: next to an interface that slips, where that stretching is
      // free, it stays out of the moment matrix's tangential block, which would otherwise
      // scale the first row's stretching down to 77 % and leave it in tension while the layer
      // slides
      const int normal = wall->slips() ? wall->normal_axis() : -1;
      for (int m = 0; m < 6; m++)
        if (normal < 0 || vrow[m] == normal || vcol[m] == normal) rows[a][share + m] -= moment[m];
    }
  }
}

/* ----------------------------------------------------------------------
   first pass: L_a = sum_b V_b (v_b - v_a) (x) grad_a W_ab, V_b = m_b / rho_b,
   drho_a/dt = sum_b m_b (v_a - v_b) . grad_a W_ab, and with the gradient
   correction the moment matrix M_a, by which L_a is then right-divided
------------------------------------------------------------------------- */

void PairSPHSolid::compute_velocity_gradient()
{
  grow_atom_arrays();

  const double *rho = atom->rho;
  const double *rmass = atom->rmass;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;

  for (int i = 0; i < nall; i++) volume[i] = rmass[i] / rho[i];
  if (hourglass_on()) update_displacements();
  // the cracks of the damage the step starts from: the last force pass saw that damage
  // and stress, and its crack field serves while the atoms and ghosts are the same ones
  // (the positions have moved by one step since, far less than a particle)
  crack_active = crack_flag && any_damage();
  if (crack_active && !crack_field_current()) {
    update_crack_cuts(0, nlocal);
    comm_stage = COMM_CUTS;
    comm->forward_comm(this);
    scan_cracks();
  }

  update_wall_pairs();
  gradient_loops();

  if (newton_pair) {
    comm_stage = COMM_FIRST_PASS;
    comm->reverse_comm(this);
  }
  if (correction_flag) correction_loops();
  last_gradient_step = update->ntimestep;
  moments_current = 1;
  scratch_holds = SCRATCH_FIRST_PASS;
}

/* ----------------------------------------------------------------------
   u = x - x0 of the local atoms (unwrapped across periodic boundaries), then
   to the ghosts: an image carries its owner's displacement
------------------------------------------------------------------------- */

void PairSPHSolid::update_displacements()
{
  double **x = atom->x;
  double **x0 = atom->x0;
  const imageint *image = atom->image;
  for (int i = 0; i < atom->nlocal; i++) {
    double unwrapped[3];
    domain->unmap(x[i], image[i], unwrapped);
    for (int c = 0; c < 3; c++) displacement[i][c] = unwrapped[c] - x0[i][c];
  }
  comm_stage = COMM_DISPLACEMENT;
  comm->forward_comm(this);
}

/* ---------------------------------------------------------------------- */

const double *const *PairSPHSolid::velocity_gradients() const
{
  if (scratch_holds != SCRATCH_FIRST_PASS || last_gradient_step != update->ntimestep)
    error->all(FLERR,
               "Pair sph/solid: the velocity gradient of step {} is read outside the first "
               "pass's lifetime (after the force pass took its storage, or before the pass "
               "ran); read it between fix sph/solid's pre_force and the force pass",
               update->ntimestep);
  return scratch;
}

/* ---------------------------------------------------------------------- */

int PairSPHSolid::any_damage() const
{
  const double *damage = atom->damage;
  int local = 0, global = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (damage[i] > 0.0) {
      local = 1;
      break;
    }
  MPI_Allreduce(&local, &global, 1, MPI_INT, MPI_MAX, world);
  return global;
}

/* ----------------------------------------------------------------------
   the fix sph/damage with split fixed whose group holds local atom i, or
   nullptr (the rotating split, or no damage)
------------------------------------------------------------------------- */

const FixSPHDamage *PairSPHSolid::fixed_crack_owner(int i) const
{
  return FixSPHDamage::fixed_crack_owner(fixed_crack_fixes, atom->mask[i]);
}

/* ----------------------------------------------------------------------
   the cut of local atoms [from, to): how much of their pairs a crack through
   them takes (sph_crack.h)
------------------------------------------------------------------------- */

void PairSPHSolid::update_crack_cuts(int from, int to)
{
  double **stress = atom->smd_stress;
  const double *damage = atom->damage;
  const int *mask = atom->mask;
  const bool planar = domain->dimension == 2;
  for (int i = from; i < to; i++) {
    const FixSPHDamage *owner = nullptr;
    if (damage[i] > 0.0 && effective_stress_flag)
      for (const auto damage_fix : damage_fixes)
        if (mask[i] & damage_fix->groupbit) owner = damage_fix;
    if (!owner) {
      crack_cut[i] = damage[i];    // the paper's rule: a failed particle is a crack
      continue;
    }
    double largest = 0.0, smallest;
    if (planar)
      principal_in_plane(stress[i], largest, smallest);
    else
      largest = largest_principal(stress[i]);
    crack_cut[i] = crack_band_cut(damage[i], largest, owner->strength_of(i));
  }
}

/* ----------------------------------------------------------------------
   the damage field seen by each atom (sph_crack.h): its gradient, the
   largest damage among the neighbours, and the crack zone where pairs can
   be cracked, for local atoms and ghosts
------------------------------------------------------------------------- */

void PairSPHSolid::scan_cracks()
{
  const double *rmass = atom->rmass;
  const double *rho = atom->rho;
  const int nall = atom->nlocal + atom->nghost;
  // the volumes of the state this pass reads (in the force pass, the advanced density)
  for (int i = 0; i < nall; i++) volume[i] = rmass[i] / rho[i];

  crack_scan_loops();

  comm_stage = COMM_CRACKS;
  if (force->newton_pair) comm->reverse_comm(this);
  comm->forward_comm(this);
  for (int i = 0; i < nall; i++) crack_zone[i] = MAX(crack_field[i][CRACK_LARGEST], crack_cut[i]);
  crack_field_step = update->ntimestep;
}

/* ---------------------------------------------------------------------- */

void PairSPHSolid::crack_scan_loops()
{
  clear_crack_field(0, first_pass_atoms(), crack_field);
  scan_crack_pairs(list->ilist, list->inum, crack_field);
}

/* ---------------------------------------------------------------------- */

void PairSPHSolid::clear_crack_field(int from, int to, double **field)
{
  for (int i = from; i < to; i++)
    for (int k = 0; k < NCRACK_FIELD; k++) field[i][k] = 0.0;
}

/* ----------------------------------------------------------------------
   the pairs of the natoms atoms listed in atoms into field: the gradient of the cut,
   sum_b V_b (c_b - c_a) grad_a W_ab, and the largest neighbouring cut
------------------------------------------------------------------------- */

void PairSPHSolid::scan_crack_pairs(const int *atoms, int natoms, double **field)
{
  double **x = atom->x;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int dim = domain->dimension;
  const double cutoff_sq = cutoff * cutoff;
  const CubicSplineKernel w_kernel = kernel;
  const double *vol = volume;
  const double *cut = crack_cut;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  for (int ii = 0; ii < natoms; ii++) {
    const int i = atoms[ii];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const double cut_i = cut[i];
    double *field_i = field[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (cut_i == 0.0 && cut[j] == 0.0) continue;
      const double del[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1],
                             dim == 3 ? x[j][2] - x[i][2] : 0.0};
      const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
      if (rsq >= cutoff_sq) continue;
      // grad_a W_ab = -gw (x_b - x_a) for both atoms
      const double gw = -w_kernel.gradient_over_r_fast(sqrt(rsq));
      const double rise = (cut[j] - cut_i) * gw;
      const double to_i = vol[j] * rise;
      for (int k = 0; k < 3; k++) field_i[k] += to_i * del[k];
      field_i[CRACK_LARGEST] = MAX(field_i[CRACK_LARGEST], cut[j]);
      if (newton_pair || j < nlocal) {
        double *field_j = field[j];
        const double to_j = vol[i] * rise;
        for (int k = 0; k < 3; k++) field_j[k] += to_j * del[k];
        field_j[CRACK_LARGEST] = MAX(field_j[CRACK_LARGEST], cut_i);
      }
    }
  }
}

/* ----------------------------------------------------------------------
   whether the crack field of the last force pass still serves this step's
   first pass: it was computed on the step before, from the damage and
   stress this step starts from, and no neighbour build has since renumbered
   atoms or ghosts
------------------------------------------------------------------------- */

int PairSPHSolid::crack_field_current() const
{
  return crack_field_step >= 0 && crack_field_step == update->ntimestep - 1 &&
      neighbor->lastcall < update->ntimestep;
}

void PairSPHSolid::correction_loops()
{
  correct_gradients(0, atom->nlocal);
}

/* ----------------------------------------------------------------------
   M_a becomes M_a^-1 and L_a becomes L_a M_a^-1
------------------------------------------------------------------------- */

void PairSPHSolid::correct_gradients(int from, int to)
{
  const int dimension = domain->dimension;
  for (int i = from; i < to; i++) {
    double inverse[6], raw[9];
    double *row = scratch[i];
    if (hourglass_on()) {
      // the pass summed the soil's pairs into M and the walls' apart
      invert_moment(row + MOMENT, dimension, inverse);
      for (int k = 0; k < NGRADIENT; k++) raw[k] = row[DISPLACEMENT_GRADIENT + k];
      multiply_symmetric_right(raw, inverse, row + DISPLACEMENT_GRADIENT);
      for (int k = 0; k < 6; k++) row[MOMENT + k] += row[WALL_MOMENT + k];
    }
    invert_moment(row + MOMENT, dimension, inverse);
    for (int k = 0; k < 6; k++) row[MOMENT + k] = inverse[k];
    for (int k = 0; k < NGRADIENT; k++) raw[k] = row[GRADIENT + k];
    multiply_symmetric_right(raw, inverse, row + GRADIENT);
  }
}

/* ----------------------------------------------------------------------
   the first pass over all local atoms, into the pair's own arrays
------------------------------------------------------------------------- */

void PairSPHSolid::gradient_loops()
{
  clear_first_pass(0, first_pass_atoms(), scratch, atom->drho);
  run_gradient_pass(list->ilist, list->inum, scratch, atom->drho);
  wall_gradient_sums(0, wall_groups(), scratch, atom->drho);
}

/* ----------------------------------------------------------------------
   the atoms whose first-pass sums the pass adds to: the ghosts too with
   Newton's third law (their sums go back to their owners)
------------------------------------------------------------------------- */

int PairSPHSolid::first_pass_atoms() const
{
  return force->newton_pair ? atom->nlocal + atom->nghost : atom->nlocal;
}

/* ---------------------------------------------------------------------- */

void PairSPHSolid::clear_first_pass(int from, int to, double **rows, double *drho)
{
  for (int i = from; i < to; i++) {
    for (int k = 0; k < first_pass_width; k++) rows[i][k] = 0.0;
    drho[i] = 0.0;
  }
}

/* ----------------------------------------------------------------------
   first pass over the natoms atoms listed in atoms, accumulating into rows and drho:
   every switch of the inner loop is a template argument
------------------------------------------------------------------------- */

void PairSPHSolid::run_gradient_pass(const int *atoms, int natoms, double **rows, double *drho)
{
  const int key =
      (domain->dimension == 3) << 2 | (force->newton_pair != 0) << 1 | (correction_flag != 0);
  switch (key) {
#define SPH_SOIL_GRADIENT_CASE(D, N, C)                          \
  case (D == 3) << 2 | N << 1 | C:                               \
    if (hourglass_on()) {                                        \
      if (crack_active)                                          \
        gradient_pass<D, N, C, 1, 1>(atoms, natoms, rows, drho); \
      else                                                       \
        gradient_pass<D, N, C, 0, 1>(atoms, natoms, rows, drho); \
    } else {                                                     \
      if (crack_active)                                          \
        gradient_pass<D, N, C, 1, 0>(atoms, natoms, rows, drho); \
      else                                                       \
        gradient_pass<D, N, C, 0, 0>(atoms, natoms, rows, drho); \
    }                                                            \
    break;
    SPH_SOIL_GRADIENT_CASE(2, 0, 0)
    SPH_SOIL_GRADIENT_CASE(2, 0, 1)
    SPH_SOIL_GRADIENT_CASE(2, 1, 0)
    SPH_SOIL_GRADIENT_CASE(2, 1, 1)
    SPH_SOIL_GRADIENT_CASE(3, 0, 0)
    SPH_SOIL_GRADIENT_CASE(3, 0, 1)
    SPH_SOIL_GRADIENT_CASE(3, 1, 0)
    SPH_SOIL_GRADIENT_CASE(3, 1, 1)
#undef SPH_SOIL_GRADIENT_CASE
  }
}

/* ----------------------------------------------------------------------
   the pair loop of the first pass; DIM components of vectors, DIM x DIM of
   tensors (in 2D the z row and column stay zero: plane strain)
------------------------------------------------------------------------- */

template <int DIM, int NEWTON, int CORRECT, int CRACK, int HOURGLASS>
void PairSPHSolid::gradient_pass(const int *atoms, int natoms, double **rows, double *drho)
{
  // flat views of the contiguous per-atom arrays: no row pointer to load per neighbour
  const double *xf = atom->x[0];
  const double *vf = atom->v[0];
  double *rowf = natoms > 0 ? rows[0] : nullptr;
  const int stride = first_pass_width;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  // local copies: the stores into rows of j could alias members, which would reload them
  const CubicSplineKernel w_kernel = kernel;
  const int walls_present = wall_groupbits;
  const double *vol = volume;
  const double cutoff_sq = cutoff * cutoff;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  // moment components in Voigt order that exist in DIM dimensions
  constexpr int NMOMENT = DIM == 2 ? 3 : 6;
  constexpr int mrow[6] = {0, 1, DIM == 2 ? 0 : 2, 0, 0, 1};
  constexpr int mcol[6] = {0, 1, DIM == 2 ? 1 : 2, 1, 2, 2};
  constexpr int mslot[6] = {0, 1, DIM == 2 ? 3 : 2, 3, 4, 5};

  const double *cut = crack_cut;
  const double *zone = crack_zone;
  const double through = through_own_cut;
  // the hourglass control's sums: the displacement gradient and the soil's moment matrix
  const double *uf = HOURGLASS ? displacement[0] : nullptr;

  for (int ii = 0; ii < natoms; ii++) {
    const int i = atoms[ii];
    const double *xi = xf + 3 * i;
    const double *vi = vf + 3 * i;
    const double volume_i = vol[i], mass_i = rmass[i];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const bool cracked_i = CRACK && zone[i] > 0.0;
    double Li[DIM][DIM] = {}, Gi[DIM][DIM] = {}, Mi[NMOMENT] = {}, drho_i = 0.0;

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      double del[DIM], rsq = 0.0;
      for (int k = 0; k < DIM; k++) {
        del[k] = xi[k] - xf[3 * j + k];
        rsq += del[k] * del[k];
      }
      // wall pairs take their own loop, wall_gradient_sums()
      if (rsq >= cutoff_sq || ((mask[i] | mask[j]) & walls_present)) continue;
      const double gw = w_kernel.gradient_over_r(sqrt(rsq));

      double g[DIM], dv[DIM], dvdotg = 0.0;
      for (int k = 0; k < DIM; k++) {
        g[k] = gw * del[k];
        dv[k] = vf[3 * j + k] - vi[k];
        dvdotg += dv[k] * g[k];
      }
      // near a crack each atom weighs the other by w (sph_crack.h): an intact particle stops
      // seeing the opening of a crack next to it, a cracked one keeps seeing both faces
      double volume_j = vol[j], volume_ij = volume_i, mass_j = rmass[j], mass_ij = mass_i;
      if (CRACK && cracked_i && zone[j] > 0.0) {
        double to_j[3] = {0.0, 0.0, 0.0};
        for (int k = 0; k < DIM; k++) to_j[k] = -del[k];
        const double crossing = pair_crossing(i, j, to_j);
        const double weight_i = pair_weight(through * cut[i], cut[j], crossing);
        const double weight_j = pair_weight(through * cut[j], cut[i], crossing);
        volume_j *= weight_i;
        mass_j *= weight_i;
        volume_ij *= weight_j;
        mass_ij *= weight_j;
      }
      // (v_j - v_i) (x) grad_i W_ij serves both atoms: from j both factors change sign
      double *row_j = rowf + stride * j;
      double *Lj = row_j + GRADIENT;
      for (int r = 0; r < DIM; r++)
        for (int c = 0; c < DIM; c++) {
          const double outer = dv[r] * g[c];
          Li[r][c] += volume_j * outer;
          if (NEWTON || j < nlocal) Lj[3 * r + c] += volume_ij * outer;
        }
      drho_i -= mass_j * dvdotg;
      if (NEWTON || j < nlocal) drho[j] -= mass_ij * dvdotg;

      if (CORRECT) {
        // (x_j - x_i) (x) grad_i W_ij = -gw del (x) del, symmetric and the same from j
        double *Mj = row_j + MOMENT;
        for (int k = 0; k < NMOMENT; k++) {
          const double dd = -gw * del[mrow[k]] * del[mcol[k]];
          Mi[k] += volume_j * dd;
          if (NEWTON || j < nlocal) Mj[mslot[k]] += volume_ij * dd;
        }
      }
      if (HOURGLASS) {
        // the displacement gradient, summed as L is
        double *Gj = row_j + DISPLACEMENT_GRADIENT;
        for (int r = 0; r < DIM; r++) {
          const double du = uf[3 * j + r] - uf[3 * i + r];
          for (int c = 0; c < DIM; c++) {
            const double outer = du * g[c];
            Gi[r][c] += volume_j * outer;
            if (NEWTON || j < nlocal) Gj[3 * r + c] += volume_ij * outer;
          }
        }
      }
    }

    for (int r = 0; r < DIM; r++)
      for (int c = 0; c < DIM; c++) {
        rows[i][GRADIENT + 3 * r + c] += Li[r][c];
        if (HOURGLASS) rows[i][DISPLACEMENT_GRADIENT + 3 * r + c] += Gi[r][c];
      }
    drho[i] += drho_i;
    if (CORRECT)
      for (int k = 0; k < NMOMENT; k++) rows[i][MOMENT + mslot[k]] += Mi[k];
  }
}

/* ----------------------------------------------------------------------
   per-atom terms of the force pass for local atoms, then copied to ghosts
   with the density: P_a = (sigma_a / rho_a^2) M_a^-1 (M = I without the
   gradient correction) and Gray's artificial stress R_a
------------------------------------------------------------------------- */

void PairSPHSolid::prepare_force_terms()
{
  grow_atom_arrays();
  // the correction needs M at the current positions; outside a run step (setup,
  // run 0) the first pass has not run yet: it only fills scratch arrays and rates
  if (correction_flag && !moments_current) compute_velocity_gradient();
  moments_current = 0;
  // the cracks of the state just advanced, which the force pass sees
  crack_active = crack_flag && any_damage();
  // the hourglass control needs this step's displacement gradients
  hourglass_active = hourglass_on() && scratch_holds == SCRATCH_FIRST_PASS;

  scratch_holds = SCRATCH_FORCE_TERMS;
  force_term_loops();
  comm_stage = COMM_TERMS;
  comm->forward_comm(this);
  if (crack_active) scan_cracks();
}

/* ---------------------------------------------------------------------- */

void PairSPHSolid::force_term_loops()
{
  compute_force_terms(0, atom->nlocal);
}

/* ---------------------------------------------------------------------- */

void PairSPHSolid::compute_force_terms(int from, int to)
{
  double **stress = atom->smd_stress;
  const double *rho = atom->rho;
  const double *damage = atom->damage;
  const double epsilon = artificial_stress_flag ? stress_epsilon : 0.0;
  const bool split = effective_stress_flag;
  const bool planar = domain->dimension == 2;

  for (int i = from; i < to; i++) {
    double *terms = scratch[i];
    // M^-1 sits where P goes: copy it out first
    double inverse[6];
    if (correction_flag)
      for (int k = 0; k < 6; k++) inverse[k] = terms[MOMENT + k];
    const double *moment = correction_flag ? inverse : nullptr;
    const FixSPHDamage *fixed_cracks = fixed_crack_owner(i);
    if (fixed_cracks) {
      // the frame's split gives the carried stress, whose tensile part the artificial
      // stress takes, as the rotating split's does
      double carried[6];
      fixed_cracks->carried_stress(i, carried);
      if (planar)
        force_terms<2>(carried, 0.0, false, rho[i], moment, epsilon, terms);
      else
        force_terms<3>(carried, 0.0, false, rho[i], moment, epsilon, terms);
    } else if (planar) {
      force_terms<2>(stress[i], damage[i], split, rho[i], moment, epsilon, terms);
    } else {
      force_terms<3>(stress[i], damage[i], split, rho[i], moment, epsilon, terms);
    }
  }
  if (crack_active) update_crack_cuts(from, to);
}

/* ----------------------------------------------------------------------
   force pass, eq. (4): m_a dv_a/dt = sum_b m_a m_b (sigma_a/rho_a^2 +
   sigma_b/rho_b^2 - Pi_ab I + f_ab^n (R_a + R_b)) . grad_a W_ab
------------------------------------------------------------------------- */

void PairSPHSolid::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  prepare_force_terms();

  if (eflag_either) tally_strain_energy();

  update_wall_pairs();
  run_force_pass(list->ilist, list->inum, atom->f, nullptr);
  run_wall_forces(0, wall_groups(), atom->f, nullptr);

  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   force pass over the natoms atoms listed in atoms, forces into f; every switch of
   the inner loop becomes a template argument: one specialised loop each
------------------------------------------------------------------------- */

void PairSPHSolid::run_force_pass(const int *atoms, int natoms, double **f, void *tally_context)
{
  // per-pair tallies serve the virial only (the energy is per atom, tally_strain_energy())
  const int tally = vflag_either && !vflag_fdotr;
  const int key = (domain->dimension == 3) << 4 | (force->newton_pair != 0) << 3 | tally << 2 |
      (viscosity_flag != 0) << 1 | (artificial_stress_flag != 0);
  switch (key) {
#define SPH_SOIL_FORCE_CASE(D, N, T, V, S)                                \
  case (D == 3) << 4 | N << 3 | T << 2 | V << 1 | S:                      \
    if (hourglass_active) {                                               \
      if (crack_active)                                                   \
        force_pass<D, N, T, V, S, 1, 1>(atoms, natoms, f, tally_context); \
      else                                                                \
        force_pass<D, N, T, V, S, 0, 1>(atoms, natoms, f, tally_context); \
    } else {                                                              \
      if (crack_active)                                                   \
        force_pass<D, N, T, V, S, 1, 0>(atoms, natoms, f, tally_context); \
      else                                                                \
        force_pass<D, N, T, V, S, 0, 0>(atoms, natoms, f, tally_context); \
    }                                                                     \
    break;
    // clang-format off
#define SPH_SOIL_FORCE_CASES(D, N, T) \
  SPH_SOIL_FORCE_CASE(D, N, T, 0, 0)  \
  SPH_SOIL_FORCE_CASE(D, N, T, 0, 1)  \
  SPH_SOIL_FORCE_CASE(D, N, T, 1, 0)  \
  SPH_SOIL_FORCE_CASE(D, N, T, 1, 1)
    // clang-format on
    SPH_SOIL_FORCE_CASES(2, 0, 0)
    SPH_SOIL_FORCE_CASES(2, 0, 1)
    SPH_SOIL_FORCE_CASES(2, 1, 0)
    SPH_SOIL_FORCE_CASES(2, 1, 1)
    SPH_SOIL_FORCE_CASES(3, 0, 0)
    SPH_SOIL_FORCE_CASES(3, 0, 1)
    SPH_SOIL_FORCE_CASES(3, 1, 0)
    SPH_SOIL_FORCE_CASES(3, 1, 1)
#undef SPH_SOIL_FORCE_CASES
#undef SPH_SOIL_FORCE_CASE
  }
}

/* ----------------------------------------------------------------------
   virial of one pair (used without f dot r); the /omp variant tallies into
   its thread's arrays
------------------------------------------------------------------------- */

void PairSPHSolid::tally_pair(void * /*context*/, int i, int j, int nlocal, int newton, double fx,
                              double fy, double fz, double delx, double dely, double delz)
{
  ev_tally_xyz(i, j, nlocal, newton, 0.0, 0.0, fx, fy, fz, delx, dely, delz);
}

/* ---------------------------------------------------------------------- */

void PairSPHSolid::tally_one(void * /*context*/, int i, double fx, double fy, double fz,
                             double delx, double dely, double delz)
{
  ev_tally_xyz_full(i, 0.0, 0.0, fx, fy, fz, delx, dely, delz);
}

/* ----------------------------------------------------------------------
   pair energy: the elastic energy of the stress state, sum_a V_a w(sigma_a)
------------------------------------------------------------------------- */

void PairSPHSolid::tally_strain_energy()
{
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (mask[i] & wall_groupbits) continue;
    const double e = strain_energy(i);
    if (eflag_global) eng_vdwl += e;
    if (eflag_atom) eatom[i] += e;
  }
}

/* ----------------------------------------------------------------------
   elastic energy of local atom i: what it gives back unloading at its present damage
------------------------------------------------------------------------- */

double PairSPHSolid::strain_energy(int i) const
{
  const ElasticMaterial &m = materials[atom->type[i]];
  const double d = effective_stress_flag ? atom->damage[i] : 0.0;
  double carried[6];
  const FixSPHDamage *fixed_cracks = fixed_crack_owner(i);
  if (fixed_cracks)
    fixed_cracks->carried_stress(i, carried);
  else if (domain->dimension == 2)
    degrade_tension<2>(atom->smd_stress[i], d, carried);
  else
    degrade_tension<3>(atom->smd_stress[i], d, carried);
  // per current volume: the stress is Cauchy's, whose power sigma:D is per current volume
  return atom->rmass[i] / atom->rho[i] *
      stress_work_density(carried, atom->smd_stress[i], m.bulk_modulus(), m.shear_modulus());
}

/* ---------------------------------------------------------------------- */

double PairSPHSolid::kinetic_over_strain_energy(int groupbit, double moving,
                                                const double *const *reference) const
{
  double **v = atom->v;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  double local[2] = {0.0, 0.0}, all[2];
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) {
      double speed_sq = 0.0;
      for (int k = 0; k < 3; k++) {
        const double u = reference ? v[i][k] - reference[i][k] : v[i][k];
        speed_sq += u * u;
      }
      local[0] += 0.5 * rmass[i] * speed_sq;
      local[1] += strain_energy(i);
    }
  MPI_Allreduce(local, all, 2, MPI_DOUBLE, MPI_SUM, world);
  return all[1] > 0.0 ? all[0] / all[1] : (all[0] > 0.0 ? moving : 0.0);
}

/* ---------------------------------------------------------------------- */

template <int DIM, int NEWTON, int TALLY, int VISCOUS, int STABILISED, int CRACK, int HOURGLASS>
void PairSPHSolid::force_pass(const int *atoms, int natoms, double **f, void *tally_context)
{
  // flat views of LAMMPS's contiguous per-atom arrays, read by the packing loop
  const double *xf = atom->x[0];
  const double *vf = atom->v[0];
  const double *rho = atom->rho;
  const double *rmass = atom->rmass;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  // local copies: the stores into f[j] could alias members, which would reload them per pair
  const CubicSplineKernel w_kernel = kernel;
  const double cutoff_sq = cutoff * cutoff;
  const double h = smoothing_length(), h_sq_eps = viscosity_h_sq_eps;
  const double visc_alpha = alpha, visc_beta = beta;
  const double inv_w_spacing = inv_kernel_at_spacing, offset = stress_offset;
  const int exponent = stress_exponent, walls_present = wall_groupbits;
  const double *tf = scratch[0];
  const int stride = first_pass_width;
  const double *uf = HOURGLASS ? displacement[0] : nullptr;
  const double *zone = crack_zone;
  const double through = through_own_cut;
  const double *cut = crack_cut;
  const double *field = CRACK ? crack_field[0] : nullptr;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  for (int ii = 0; ii < natoms; ii++) {
    const int i = atoms[ii];
    const double xi[3] = {xf[3 * i], xf[3 * i + 1], xf[3 * i + 2]};
    const double vi[3] = {vf[3 * i], vf[3 * i + 1], vf[3 * i + 2]};
    const double *terms_i = tf + stride * i;
    const double mass_i = rmass[i], rho_i = rho[i];
    const int mask_i = mask[i];
    // pairs of two atoms in the crack zone may be cracked: they carry the weights of sph_crack.h
    const bool cracked_i = CRACK && zone[i] > 0.0;
    const double *field_i = CRACK ? field + NCRACK_FIELD * i : nullptr;
    const double cut_i = CRACK ? cut[i] : 0.0;
    const double *speed_i = mean_sound_speed[type[i]];
    const double *hourglass_modulus_i = HOURGLASS ? hourglass_modulus[type[i]] : nullptr;
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    double fi[3] = {0.0, 0.0, 0.0};

    // neighbours in blocks: a scalar loop packs the values of the next PAIR_BLOCK
    // neighbours inside the cutoff into a block's columns (structure of arrays, as LAMMPS's
    // INTEL package packs its neighbours), a branch-free loop with unit-stride reads
    // computes the pair forces (one SIMD lane per pair), and a short scalar loop hands them
    // out.  Only the soil's pairs inside the cutoff take a lane: wall pairs take their own
    // loop (wall_forces()), and those of the list's skin none (on a cubic lattice, 12 of a particle's
    // 92 neighbours at the examples' skin of 0.3 dx).
    for (int jj = 0; jj < jnum;) {
      int nblock = 0;
      int js[PAIR_BLOCK];
      double nb[NPACKED][PAIR_BLOCK];
      double out[3][PAIR_BLOCK];
      // the packing is a scalar loop: the gathers a vectorised packing would take are slower
      // than scalar loads
      for (; jj < jnum && nblock < PAIR_BLOCK; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        const double *x_j = xf + 3 * j;
        double del[3] = {0.0, 0.0, 0.0}, rsq = 0.0;
        for (int c = 0; c < DIM; c++) {
          del[c] = xi[c] - x_j[c];
          rsq += del[c] * del[c];
        }
        // wall pairs take their own loop, wall_forces()
        if (rsq >= cutoff_sq || ((mask_i | mask[j]) & walls_present)) continue;
        const int k = nblock++;
        js[k] = j;
        for (int c = 0; c < DIM; c++) nb[PACK_DEL + c][k] = del[c];
        nb[PACK_RSQ][k] = rsq;
        nb[PACK_MASSES][k] = mass_i * rmass[j];
        nb[PACK_RHO][k] = rho[j];
        const double *terms_j = tf + stride * j;
        for (int c = 0; c < NTERMS; c++) nb[PACK_TERMS + c][k] = terms_j[c];
        if (VISCOUS) {
          const double *v_j = vf + 3 * j;
          for (int c = 0; c < DIM; c++) nb[PACK_VELOCITY + c][k] = vi[c] - v_j[c];
          nb[PACK_SOUND_SPEED][k] = speed_i[type[j]];
        }
        if (HOURGLASS) {
          const double *u_j = uf + 3 * j;
          for (int c = 0; c < DIM; c++) nb[PACK_DISPLACEMENT + c][k] = u_j[c];
          for (int c = 0; c < NGRADIENT; c++)
            nb[PACK_DISPLACEMENT_GRADIENT + c][k] = terms_j[DISPLACEMENT_GRADIENT + c];
          nb[PACK_HOURGLASS_MODULUS][k] = hourglass_modulus_i[type[j]];
        }
        if (CRACK) {
          // pairs of two atoms in the crack zone may be cracked
          nb[PACK_CUT_PAIR][k] = cracked_i && zone[j] > 0.0 ? 1.0 : 0.0;
          nb[PACK_CUT][k] = cut[j];
          const double *field_j = field + NCRACK_FIELD * j;
          for (int c = 0; c < NCRACK_FIELD; c++) nb[PACK_CRACK_FIELD + c][k] = field_j[c];
        }
      }

      for (int k = 0; k < nblock; k++) {
        double del[3] = {0.0, 0.0, 0.0};
        unpack<DIM>(nb, PACK_DEL, k, del);
        const double rsq = nb[PACK_RSQ][k];
        double terms_j[NTERMS];
        unpack<NTERMS>(nb, PACK_TERMS, k, terms_j);

        const double r = sqrt(rsq);
        double w = 0.0, gw;
        if (STABILISED)
          w_kernel.evaluate(r, w, gw);
        else
          gw = w_kernel.gradient_over_r_fast(r);

        double pi_ab = 0.0, fn = 0.0;
        if (VISCOUS) {
          double vdotx = 0.0;
          for (int c = 0; c < DIM; c++) vdotx += nb[PACK_VELOCITY + c][k] * del[c];
          pi_ab = artificial_viscosity(vdotx, rsq, h, h_sq_eps, nb[PACK_SOUND_SPEED][k],
                                       rho_i + nb[PACK_RHO][k], visc_alpha, visc_beta);
        }
        // the hourglass control's pair tension enters T as a negative pressure
        double hourglass_t = 0.0;
        if (HOURGLASS) {
          double u_j[3], gradient_j[NGRADIENT];
          unpack<DIM>(nb, PACK_DISPLACEMENT, k, u_j);
          unpack<NGRADIENT>(nb, PACK_DISPLACEMENT_GRADIENT, k, gradient_j);
          const double along = unresolved_along<DIM>(uf + 3 * i, u_j, del,
                                                     terms_i + DISPLACEMENT_GRADIENT, gradient_j);
          hourglass_t = hourglass_tension(along, rsq + h_sq_eps, nb[PACK_HOURGLASS_MODULUS][k],
                                          rho_i, nb[PACK_RHO][k]);
        }
        if (STABILISED) fn = artificial_stress_factor(w * inv_w_spacing, exponent) - offset;
        double t[3][3];
        if (CRACK) {
          // near a crack each pair carries the weights of sph_crack.h: w_ij for the stress
          // of i, w_ji for that of j, 1 - max(c_i, c_j, crossing) for the artificial
          // stress; 1 out of the crack zone.  The weights are computed for every pair and
          // selected after, so that the loop has no branch.
          const double to_j[3] = {-del[0], -del[1], DIM == 3 ? -del[2] : 0.0};
          const bool cut_pair = nb[PACK_CUT_PAIR][k] > 0.0;
          const double cut_j = nb[PACK_CUT][k];
          double field_j[NCRACK_FIELD];
          unpack<NCRACK_FIELD>(nb, PACK_CRACK_FIELD, k, field_j);
          const double crossing =
              crossing_cut(field_i, field_i[CRACK_LARGEST], field_j, field_j[CRACK_LARGEST], to_j);
          const double weight_i = pair_weight(through * cut_i, cut_j, crossing);
          const double weight_j = pair_weight(through * cut_j, cut_i, crossing);
          const double weight_stabilised = 1.0 - max3(cut_i, cut_j, crossing);
          const double share_i = cut_pair ? weight_i : 1.0;
          const double share_j = cut_pair ? weight_j : 1.0;
          const double share_stabilised = cut_pair ? weight_stabilised : 1.0;
          // the opening of a crack is no hourglass mode: the control takes the
          // stabilisation's share, none across a crack
          const double viscous = HOURGLASS ? pi_ab - share_stabilised * hourglass_t : pi_ab;
          momentum_pair_tensor<DIM, STABILISED, 1>(terms_i, terms_j, viscous, fn, share_i, share_j,
                                                   share_stabilised, t);
        } else {
          const double viscous = HOURGLASS ? pi_ab - hourglass_t : pi_ab;
          momentum_pair_tensor<DIM, STABILISED, 0>(terms_i, terms_j, viscous, fn, 1.0, 1.0, 1.0, t);
        }
        // force on i: m_i m_j T grad_i W_ij with grad_i W_ij = gw del
        const double scale = nb[PACK_MASSES][k] * gw;
        for (int a = 0; a < DIM; a++) {
          double sum = 0.0;
          for (int b = 0; b < DIM; b++) sum += t[a][b] * del[b];
          out[a][k] = scale * sum;
        }
      }

      for (int k = 0; k < nblock; k++) {
        const int j = js[k];
        for (int a = 0; a < DIM; a++) fi[a] += out[a][k];
        if (NEWTON || j < nlocal)
          for (int a = 0; a < DIM; a++) f[j][a] -= out[a][k];
        if (TALLY)
          tally_pair(tally_context, i, j, nlocal, NEWTON, out[0][k], out[1][k],
                     DIM == 3 ? out[2][k] : 0.0, nb[PACK_DEL][k], nb[PACK_DEL + 1][k],
                     DIM == 3 ? nb[PACK_DEL + 2][k] : 0.0);
      }
    }
    for (int a = 0; a < DIM; a++) f[i][a] += fi[a];
  }
}

/* ----------------------------------------------------------------------
   force-pass contribution of the wall groups [from, to): the virtual
   particle b mirrors the stress of the real one a (no spurious wall
   traction) and moves with the no-slip velocity; it takes no reaction,
   fix sph/wall holds it.  The mirrored terms make the force of a group
   three sums over its partners (sph_momentum.h); a per-pair virial takes
   them pair by pair.
------------------------------------------------------------------------- */

void PairSPHSolid::run_wall_forces(int from, int to, double **f, void *tally_context)
{
  if (vflag_either && !vflag_fdotr)
    wall_forces<1>(from, to, f, tally_context);
  else
    wall_forces<0>(from, to, f, tally_context);
}

template <int TALLY>
void PairSPHSolid::wall_forces(int from, int to, double **f, void *tally_context)
{
  double **x = atom->x;
  const double *rho = atom->rho;
  const double *rmass = atom->rmass;
  const int *type = atom->type;
  const CubicSplineKernel w_kernel = kernel;
  const double cutoff_sq = cutoff * cutoff;
  const double h = smoothing_length();
  const bool planar = domain->dimension == 2;
  constexpr int voigt[3][3] = {{XX, XY, XZ}, {XY, YY, YZ}, {XZ, YZ, ZZ}};

  for (int k = from; k < to; k++) {
    const int a = wall_group_atom[k];
    const FixSPHWall *wall = walls[wall_group_wall[k]];
    const double *xa = x[a];
    const double inside = wall->distance_inside(xa), beta_max = wall->beta_max();
    const double *speed_a = mean_sound_speed[type[a]];
    double dv[3];
    wall_velocity_difference(a, wall, dv);

    // the virtual particles mirror a: its stress, and the damage that stress carries; an
    // interface with a shear strength takes none of its shear (fix sph/wall gives its
    // traction), of the stress term and of Gray's artificial stress alike
    const double *terms = scratch[a];
    double mirrored[NTERMS];
    if (wall->slips()) {
      for (int c = 0; c < NTERMS; c++) mirrored[c] = terms[c];
      const int n = wall->normal_axis();
      for (int c = 0; c < 3; c++)
        if (c != n) {
          mirrored[PTERM + 3 * n + c] = mirrored[PTERM + 3 * c + n] = 0.0;
          mirrored[RTERM + voigt[n][c]] = 0.0;
        }
      terms = mirrored;
    }

    // sums of m_b g_ab, m_b Pi_ab g_ab and m_b f_ab g_ab, g_ab = grad_a W_ab
    double sum_a[3] = {0.0, 0.0, 0.0}, sum_b[3] = {0.0, 0.0, 0.0}, sum_c[3] = {0.0, 0.0, 0.0};
    for (int n = wall_first[k]; n < wall_first[k + 1]; n++) {
      const int b = wall_partners[n];
      const double *xb = x[b];
      double del[3];
      const double rsq = wall_separation(xa, xb, planar, del);
      if (rsq >= cutoff_sq) continue;
      const double r = sqrt(rsq);
      double w, gw;
      w_kernel.evaluate(r, w, gw);
      double pi_ab = 0.0, fn = 0.0;
      if (viscosity_flag) {
        const double no_slip = no_slip_beta(inside, wall->distance_outside(xb), beta_max);
        const double vdotx = no_slip * (dv[0] * del[0] + dv[1] * del[1] + dv[2] * del[2]);
        pi_ab = artificial_viscosity(vdotx, rsq, h, viscosity_h_sq_eps, speed_a[type[b]],
                                     rho[a] + rho[b], alpha, beta);
      }
      if (artificial_stress_flag)
        fn = artificial_stress_factor(w * inv_kernel_at_spacing, stress_exponent) - stress_offset;
      const double weight = rmass[b] * gw;
      for (int c = 0; c < 3; c++) {
        sum_a[c] += weight * del[c];
        sum_b[c] += weight * pi_ab * del[c];
        sum_c[c] += weight * fn * del[c];
      }
      if (TALLY) {
        double fa[3];
        mirrored_pair_sum(terms, sum_a, sum_b, sum_c, fa);
        for (int c = 0; c < 3; c++) {
          fa[c] *= rmass[a];
          f[a][c] += fa[c];
          sum_a[c] = sum_b[c] = sum_c[c] = 0.0;
        }
        tally_one(tally_context, a, fa[0], fa[1], fa[2], del[0], del[1], del[2]);
      }
    }
    if (!TALLY) {
      double fa[3];
      mirrored_pair_sum(terms, sum_a, sum_b, sum_c, fa);
      for (int c = 0; c < 3; c++) f[a][c] += rmass[a] * fa[c];
    }
  }
}

/* ---------------------------------------------------------------------- */

double PairSPHSolid::crossing_share(int i, int j) const
{
  if (!crack_active || !(crack_zone[i] > 0.0) || !(crack_zone[j] > 0.0)) return 1.0;
  double **x = atom->x;
  const double to_j[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
  return 1.0 - pair_crossing(i, j, to_j);
}

/* ---------------------------------------------------------------------- */

int PairSPHSolid::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  int m = 0;
  if (comm_stage == COMM_CRACKS) {
    for (int k = 0; k < n; k++)
      for (int c = 0; c < NCRACK_FIELD; c++) buf[m++] = crack_field[list[k]][c];
    return m;
  }
  if (comm_stage == COMM_CUTS) {
    for (int k = 0; k < n; k++) buf[m++] = crack_cut[list[k]];
    return m;
  }
  if (comm_stage == COMM_DISPLACEMENT) {
    for (int k = 0; k < n; k++)
      for (int c = 0; c < 3; c++) buf[m++] = displacement[list[k]][c];
    return m;
  }
  // the force terms with the density and damage they were computed from
  for (int k = 0; k < n; k++) {
    const int j = list[k];
    for (int c = 0; c < NTERMS; c++) buf[m++] = scratch[j][c];
    buf[m++] = atom->rho[j];
    if (crack_flag) {
      buf[m++] = atom->damage[j];
      buf[m++] = crack_active ? crack_cut[j] : 0.0;
    }
    if (hourglass_active)
      for (int c = 0; c < NGRADIENT; c++) buf[m++] = scratch[j][DISPLACEMENT_GRADIENT + c];
  }
  return m;
}

/* ---------------------------------------------------------------------- */

void PairSPHSolid::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  if (comm_stage == COMM_CRACKS) {
    for (int i = first; i < first + n; i++)
      for (int c = 0; c < NCRACK_FIELD; c++) crack_field[i][c] = buf[m++];
    return;
  }
  if (comm_stage == COMM_CUTS) {
    for (int i = first; i < first + n; i++) crack_cut[i] = buf[m++];
    return;
  }
  if (comm_stage == COMM_DISPLACEMENT) {
    for (int i = first; i < first + n; i++)
      for (int c = 0; c < 3; c++) displacement[i][c] = buf[m++];
    return;
  }
  for (int i = first; i < first + n; i++) {
    for (int c = 0; c < NTERMS; c++) scratch[i][c] = buf[m++];
    atom->rho[i] = buf[m++];
    if (crack_flag) {
      atom->damage[i] = buf[m++];
      crack_cut[i] = buf[m++];
    }
    if (hourglass_active)
      for (int c = 0; c < NGRADIENT; c++) scratch[i][DISPLACEMENT_GRADIENT + c] = buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

int PairSPHSolid::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  if (comm_stage == COMM_CRACKS) {
    for (int i = first; i < first + n; i++)
      for (int c = 0; c < NCRACK_FIELD; c++) buf[m++] = crack_field[i][c];
    return m;
  }
  const int n_values = correction_flag ? first_pass_width : NGRADIENT;
  for (int i = first; i < first + n; i++) {
    for (int k = 0; k < n_values; k++) buf[m++] = scratch[i][k];
    buf[m++] = atom->drho[i];
  }
  return m;
}

/* ---------------------------------------------------------------------- */

void PairSPHSolid::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  if (comm_stage == COMM_CRACKS) {
    // gradients add up, the largest neighbouring damage is the largest of the two
    for (int k = 0; k < n; k++) {
      double *field = crack_field[list[k]];
      for (int c = 0; c < 3; c++) field[c] += buf[m++];
      const double largest = buf[m++];    // not inside MAX, which evaluates twice
      if (largest > field[CRACK_LARGEST]) field[CRACK_LARGEST] = largest;
    }
    return;
  }
  const int n_values = correction_flag ? first_pass_width : NGRADIENT;
  for (int k = 0; k < n; k++) {
    const int j = list[k];
    for (int c = 0; c < n_values; c++) scratch[j][c] += buf[m++];
    atom->drho[j] += buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

void PairSPHSolid::write_restart_settings(FILE *fp)
{
  fwrite(&spacing, sizeof(double), 1, fp);
  fwrite(&h_over_dx, sizeof(double), 1, fp);
  fwrite(&viscosity_flag, sizeof(int), 1, fp);
  fwrite(&alpha, sizeof(double), 1, fp);
  fwrite(&beta, sizeof(double), 1, fp);
  fwrite(&artificial_stress_flag, sizeof(int), 1, fp);
  fwrite(&stress_epsilon, sizeof(double), 1, fp);
  fwrite(&stress_exponent, sizeof(int), 1, fp);
  fwrite(&continuity_flag, sizeof(int), 1, fp);
  fwrite(&correction_flag, sizeof(int), 1, fp);
  fwrite(&stress_form, sizeof(int), 1, fp);
  fwrite(&hourglass_alpha, sizeof(double), 1, fp);
}

/* ---------------------------------------------------------------------- */

void PairSPHSolid::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &spacing, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &h_over_dx, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &viscosity_flag, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &alpha, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &beta, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &artificial_stress_flag, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &stress_epsilon, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &stress_exponent, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &continuity_flag, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &correction_flag, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &stress_form, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &hourglass_alpha, sizeof(double), 1, fp, nullptr, error);
  }
  MPI_Bcast(&spacing, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&h_over_dx, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&viscosity_flag, 1, MPI_INT, 0, world);
  MPI_Bcast(&alpha, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&beta, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&artificial_stress_flag, 1, MPI_INT, 0, world);
  MPI_Bcast(&stress_epsilon, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&stress_exponent, 1, MPI_INT, 0, world);
  MPI_Bcast(&continuity_flag, 1, MPI_INT, 0, world);
  MPI_Bcast(&correction_flag, 1, MPI_INT, 0, world);
  MPI_Bcast(&stress_form, 1, MPI_INT, 0, world);
  MPI_Bcast(&hourglass_alpha, 1, MPI_DOUBLE, 0, world);

  setup_kernel();
}

/* ---------------------------------------------------------------------- */

void PairSPHSolid::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++) {
    fwrite(&material_set[i], sizeof(int), 1, fp);
    if (material_set[i]) {
      const double values[5] = {materials[i].youngs_modulus, materials[i].poisson_ratio,
                                materials[i].reference_density, strengths[i], fracture_energies[i]};
      fwrite(values, sizeof(double), 5, fp);
    }
  }
}

/* ---------------------------------------------------------------------- */

void PairSPHSolid::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  for (int i = 1; i <= atom->ntypes; i++) {
    int set = 0;
    if (comm->me == 0) utils::sfread(FLERR, &set, sizeof(int), 1, fp, nullptr, error);
    MPI_Bcast(&set, 1, MPI_INT, 0, world);
    if (!set) continue;
    double values[5];
    if (comm->me == 0) utils::sfread(FLERR, values, sizeof(double), 5, fp, nullptr, error);
    MPI_Bcast(values, 5, MPI_DOUBLE, 0, world);
    ElasticMaterial m;
    m.youngs_modulus = values[0];
    m.poisson_ratio = values[1];
    m.reference_density = values[2];
    set_material(i, m, values[3], values[4]);
  }
}

/* ----------------------------------------------------------------------
   one type's material as pair_coeff reads it after the type arguments:
   E nu rho0 [sigma_t [G_f]]
------------------------------------------------------------------------- */

void PairSPHSolid::write_material(FILE *fp, int type) const
{
  const ElasticMaterial &m = materials[type];
  utils::print(fp, "{:.16g} {:.16g} {:.16g}", m.youngs_modulus, m.poisson_ratio,
               m.reference_density);
  if (strengths[type] > 0.0) utils::print(fp, " {:.16g}", strengths[type]);
  if (strengths[type] > 0.0 && fracture_energies[type] > 0.0)
    utils::print(fp, " {:.16g}", fracture_energies[type]);
  utils::print(fp, "\n");
}

/* ----------------------------------------------------------------------
   "Pair Coeffs" section of a data file: type E nu rho0 [sigma_t [G_f]]
------------------------------------------------------------------------- */

void PairSPHSolid::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++) {
    if (!material_set[i]) continue;
    utils::print(fp, "{} ", i);
    write_material(fp, i);
  }
}

/* ----------------------------------------------------------------------
   "PairIJ Coeffs" section and write_coeff: the materials on the diagonal,
   'from_types' for the cross pairs, which have no coefficients of their own
------------------------------------------------------------------------- */

void PairSPHSolid::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++) {
    if (!material_set[i]) continue;
    for (int j = i; j <= atom->ntypes; j++) {
      if (!material_set[j]) continue;
      utils::print(fp, "{} {} ", i, j);
      if (i == j)
        write_material(fp, i);
      else
        utils::print(fp, "from_types\n");
    }
  }
}

/* ---------------------------------------------------------------------- */

double PairSPHSolid::memory_usage()
{
  double bytes = Pair::memory_usage();
  bytes += (double) nmax * (first_pass_width + 1) * sizeof(double);
  if (hourglass_on()) bytes += (double) nmax * 3 * sizeof(double);
  if (crack_flag) bytes += (double) nmax * (NCRACK_FIELD + 2) * sizeof(double);
  bytes += (double) (wall_group_atom.capacity() + wall_group_wall.capacity() +
                     wall_first.capacity() + wall_partners.capacity() + wall_count.capacity()) *
      sizeof(int);
  return bytes;
}
