/* ----------------------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Virtual boundary particles of Bui et al. (2008): fixed layers below a plane that fill
// the kernel support of the real particles near it.  This fix holds them (they move only
// with the wall's velocity); pair sph/solid gives them the no-slip velocity and the
// mirrored stress of the real particle they interact with.

#include "fix_sph_wall.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "pair_sph_solid.h"
#include "sph_wall.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
// the cap on the no-slip factor beta = 1 + d_B / d_A.  Bui et al. (2008) cap it at 1.5, which
// leaves the virtual layers of a first row at dx/2 (beta 2, 4, 6) under-enforced; 6 lets
// three layers extrapolate linearly (doc/fix_sph_wall.rst)
constexpr double DEFAULT_BETA_MAX = 6.0;
// a particle is on the interface within this many spacings of the plane: the first row sits
// at dp/2, and one lifted by a quarter of a spacing has let go (as compute sph/cracks counts)
constexpr double CONTACT_DEPTH = 0.75;
// the interface's default stiffness per unit area is 2 G / dp, the shear stiffness of the
// half spacing of soil between the first row and the plane
constexpr double DEFAULT_STIFFNESS_FACTOR = 2.0;
// no particle of the material comes nearer the plane than this many spacings: half of the
// first row's dp/2, so that an intact layer, which the virtual particles hold at its place,
// never reaches it; the penalty's stiffness per unit area, 2 M / dp with M the P-wave
// modulus, is the normal stiffness of that half spacing of soil, stable at the CFL step
constexpr double CONTACT_GAP = 0.25;
constexpr double CONTACT_STIFFNESS_FACTOR = 2.0;
}    // namespace

/* ----------------------------------------------------------------------
   fix ID group sph/wall face coord [velocity vx vy vz] [beta_max value]
                         [shear_strength tau] [shear_stiffness k]
------------------------------------------------------------------------- */

FixSPHWall::FixSPHWall(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), axis(2), side(1), plane(0.0), wall_velocity{0.0, 0.0, 0.0},
    max_beta(DEFAULT_BETA_MAX), interface_shear(0.0), stiffness_given(0.0), spacing(0.0),
    material_groupbits(0), anchor(nullptr), anchor_rows(0), held_local{0.0, 0.0, 0.0}, dtv(0.0),
    neighbor_build_count(0)
{
  if (narg < 5) utils::missing_cmd_args(FLERR, "fix sph/wall", error);
  restart_global = 1;    // a moving wall's plane is state

  const std::string face = arg[3];
  if (face.size() != 3 || face[0] < 'x' || face[0] > 'z' ||
      (face.substr(1) != "lo" && face.substr(1) != "hi"))
    error->all(FLERR, "Fix sph/wall: face {} must be one of xlo xhi ylo yhi zlo zhi", face);
  axis = face[0] - 'x';
  side = face.substr(1) == "lo" ? 1 : -1;
  if (axis == 2 && domain->dimension == 2)
    error->all(FLERR, "Fix sph/wall: face {} is not available in a 2d simulation", face);
  plane = utils::numeric(FLERR, arg[4], false, lmp);

  int iarg = 5;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "velocity") == 0) {
      if (iarg + 4 > narg) utils::missing_cmd_args(FLERR, "fix sph/wall velocity", error);
      for (int k = 0; k < 3; k++)
        wall_velocity[k] = utils::numeric(FLERR, arg[iarg + 1 + k], false, lmp);
      if (domain->dimension == 2 && wall_velocity[2] != 0.0)
        error->all(FLERR, "Fix sph/wall: velocity vz must be 0 in a 2d simulation");
      iarg += 4;
    } else if (strcmp(arg[iarg], "beta_max") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/wall beta_max", error);
      max_beta = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(max_beta >= 1.0))
        error->all(FLERR, "Fix sph/wall: beta_max {} must be >= 1", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "shear_strength") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/wall shear_strength", error);
      interface_shear = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(interface_shear > 0.0) || !std::isfinite(interface_shear))
        error->all(FLERR, "Fix sph/wall: shear_strength {} must be > 0", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "shear_stiffness") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/wall shear_stiffness", error);
      stiffness_given = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(stiffness_given > 0.0) || !std::isfinite(stiffness_given))
        error->all(FLERR, "Fix sph/wall: shear_stiffness {} must be > 0", arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "Fix sph/wall: unknown keyword {}", arg[iarg]);
    }
  }
  if (stiffness_given > 0.0 && !slips())
    error->all(FLERR,
               "Fix sph/wall: shear_stiffness needs shear_strength: a bonded base has "
               "no interface of its own");

  if (slips()) {
    // the anchors are per-atom state: they move with the atoms and go into restart files
    restart_peratom = 1;
    create_attribute = 1;
    vector_flag = 1;
    size_vector = 3;
    global_freq = 1;
    extvector = 0;
    FixSPHWall::grow_arrays(atom->nmax);
    atom->add_callback(Atom::GROW);
    atom->add_callback(Atom::RESTART);
  }
}

/* ---------------------------------------------------------------------- */

FixSPHWall::~FixSPHWall()
{
  if (anchor) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
    memory->destroy(anchor);
  }
}

/* ---------------------------------------------------------------------- */

int FixSPHWall::setmask()
{
  return INITIAL_INTEGRATE | POST_NEIGHBOR | MIN_POST_NEIGHBOR | POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixSPHWall::init()
{
  dtv = update->dt;
  if (!atom->style_match("sph/solid"))
    error->all(FLERR, "Fix sph/wall requires atom_style sph/solid");
  const auto *pair = dynamic_cast<PairSPHSolid *>(force->pair_match("^sph/solid", 0));
  if (!pair) error->all(FLERR, "Fix sph/wall requires pair_style sph/solid");

  material_groupbits = 0;
  for (auto &fix : modify->get_fix_by_style("^sph/solid")) {
    material_groupbits |= fix->groupbit;
    if (group->count(igroup) > 0) {
      int overlap = 0;
      for (int i = 0; i < atom->nlocal; i++)
        if ((atom->mask[i] & groupbit) && (atom->mask[i] & fix->groupbit)) overlap = 1;
      int any = 0;
      MPI_Allreduce(&overlap, &any, 1, MPI_INT, MPI_MAX, world);
      if (any)
        error->all(FLERR,
                   "Fix sph/wall {}: its virtual particles are also integrated by fix "
                   "sph/solid {}; keep the two groups apart",
                   id, fix->id);
    }
  }

  // every virtual particle must lie outside the material, and the layers should be deep
  // enough to fill the kernel support of a real particle on the plane; and every particle
  // of the material must lie on its side, else it starts (or, in a later run, ended up)
  // inside the wall
  tagint misplaced[2] = {MAXTAGINT, MAXTAGINT};
  double deepest = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    const double d = distance_outside(atom->x[i]);
    if (atom->mask[i] & groupbit) {
      if (d <= 0.0) misplaced[0] = MIN(misplaced[0], atom->tag[i]);
      deepest = MAX(deepest, d);
    } else if ((atom->mask[i] & material_groupbits) && !(d < 0.0)) {
      misplaced[1] = MIN(misplaced[1], atom->tag[i]);
    }
  }
  tagint first_misplaced[2];
  double all_deepest;
  MPI_Allreduce(misplaced, first_misplaced, 2, MPI_LMP_TAGINT, MPI_MIN, world);
  MPI_Allreduce(&deepest, &all_deepest, 1, MPI_DOUBLE, MPI_MAX, world);
  if (first_misplaced[0] != MAXTAGINT)
    error->all(FLERR,
               "Fix sph/wall {}: virtual particle {} lies on the material side of the "
               "wall plane {} = {}",
               id, first_misplaced[0], "xyz"[axis], plane);
  if (first_misplaced[1] != MAXTAGINT)
    error->all(FLERR,
               "Fix sph/wall {}: particle {} of the material lies on or behind the "
               "wall plane {} = {}",
               id, first_misplaced[1], "xyz"[axis], plane);
  const double support = force->pair->cutforce;
  if (group->count(igroup) > 0 && all_deepest < 0.75 * support && comm->me == 0)
    error->warning(FLERR,
                   "Fix sph/wall {}: virtual layers reach {:.4g} below the plane, less "
                   "than 3/4 of the kernel support {:.4g}",
                   id, all_deepest, support);

  spacing = pair->particle_spacing();
  contact_stiffness.assign(atom->ntypes + 1, 0.0);
  for (int t = 1; t <= atom->ntypes; t++)
    contact_stiffness[t] = CONTACT_STIFFNESS_FACTOR * pair->material(t).p_wave_modulus() / spacing;
  if (slips()) {
    stiffness.assign(atom->ntypes + 1, stiffness_given);
    if (!(stiffness_given > 0.0))
      for (int t = 1; t <= atom->ntypes; t++)
        stiffness[t] = DEFAULT_STIFFNESS_FACTOR * pair->material(t).shear_modulus() / spacing;
  }
}

/* ---------------------------------------------------------------------- */

void FixSPHWall::setup(int vflag)
{
  hold_virtual_particles();
  post_force(vflag);
}

/* ----------------------------------------------------------------------
   virtual particles move rigidly with the wall
------------------------------------------------------------------------- */

void FixSPHWall::initial_integrate(int /*vflag*/)
{
  double **x = atom->x;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit)
      for (int k = 0; k < 3; k++) x[i][k] += dtv * wall_velocity[k];
  plane += dtv * wall_velocity[axis];
  hold_virtual_particles();
  // the interface moves with the wall
  if (slips())
    for (int i = 0; i < atom->nlocal; i++)
      if (!std::isnan(anchor[i][0]))
        for (int k = 0; k < 3; k++) anchor[i][k] += dtv * wall_velocity[k];
}

/* ----------------------------------------------------------------------
   the plane's push on particles of the material within the contact gap, and
   the interface's traction on the particles on it (sph_wall.h): each is held
   to its anchor, set where it first touched the plane, up to tau
------------------------------------------------------------------------- */

void FixSPHWall::post_force(int /*vflag*/)
{
  double **x = atom->x;
  double **f = atom->f;
  const double *rmass = atom->rmass;
  const double *rho = atom->rho;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const imageint *image = atom->image;
  const double contact = CONTACT_DEPTH * spacing, inv_spacing = 1.0 / spacing;
  const double gap = CONTACT_GAP * spacing;
  double held = 0.0, slipping = 0.0, traction_sum = 0.0;

  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & material_groupbits)) continue;
    const double distance = distance_inside(x[i]);
    // the particle's share of the plane: its volume over the spacing
    const double area = rmass[i] / rho[i] * inv_spacing;
    f[i][axis] +=
        side * area * SPHSoil::contact_pressure(distance, gap, contact_stiffness[type[i]]);
    if (!slips()) continue;
    if (!(distance < contact)) {
      release_anchors(i, i + 1);    // lifted off: it lets go
      continue;
    }
    double *held_at = anchor[i];
    double unwrapped[3];
    domain->unmap(x[i], image[i], unwrapped);
    if (std::isnan(held_at[0]))
      for (int k = 0; k < 3; k++) held_at[k] = unwrapped[k];    // first touch: no traction
    double offset[3] = {0.0, 0.0, 0.0}, traction[3];
    for (int k = 0; k < domain->dimension; k++)
      if (k != axis) offset[k] = unwrapped[k] - held_at[k];
    if (SPHSoil::interface_traction(offset, stiffness[type[i]], interface_shear, traction)) {
      slipping += 1.0;
      for (int k = 0; k < domain->dimension; k++)
        if (k != axis) held_at[k] = unwrapped[k] - offset[k];
    }
    for (int k = 0; k < 3; k++) f[i][k] += area * traction[k];
    held += 1.0;
    traction_sum +=
        sqrt(traction[0] * traction[0] + traction[1] * traction[1] + traction[2] * traction[2]);
  }
  held_local[0] = held;
  held_local[1] = slipping;
  held_local[2] = traction_sum;
}

/* ---------------------------------------------------------------------- */

void FixSPHWall::reset_dt()
{
  dtv = update->dt;
}

/* ---------------------------------------------------------------------- */

void FixSPHWall::hold_virtual_particles()
{
  double **v = atom->v;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit)
      for (int k = 0; k < 3; k++) v[i][k] = wall_velocity[k];
}

/* ---------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   1: particles the interface holds, 2: how many of them slip, 3: their mean
   traction (pressure units)
------------------------------------------------------------------------- */

double FixSPHWall::compute_vector(int n)
{
  double all[3];
  MPI_Allreduce(held_local, all, 3, MPI_DOUBLE, MPI_SUM, world);
  if (n == 2) return all[0] > 0.0 ? all[2] / all[0] : 0.0;
  return all[n];
}

/* ---------------------------------------------------------------------- */

void FixSPHWall::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const int size = sizeof(double);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(&plane, sizeof(double), 1, fp);
}

/* ---------------------------------------------------------------------- */

void FixSPHWall::restart(char *buf)
{
  plane = *reinterpret_cast<const double *>(buf);
}

/* ---------------------------------------------------------------------- */

void FixSPHWall::release_anchors(int from, int to)
{
  for (int i = from; i < to; i++) anchor[i][0] = anchor[i][1] = anchor[i][2] = NAN;
}

/* ---------------------------------------------------------------------- */

void FixSPHWall::grow_arrays(int nmax)
{
  memory->grow(anchor, nmax, 3, "sph/wall:anchor");
  if (nmax > anchor_rows) release_anchors(anchor_rows, nmax);
  anchor_rows = nmax;
}

/* ---------------------------------------------------------------------- */

void FixSPHWall::set_arrays(int i)
{
  release_anchors(i, i + 1);
}

/* ---------------------------------------------------------------------- */

void FixSPHWall::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < 3; k++) anchor[j][k] = anchor[i][k];
}

/* ---------------------------------------------------------------------- */

int FixSPHWall::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < 3; k++) buf[k] = anchor[i][k];
  return 3;
}

/* ---------------------------------------------------------------------- */

int FixSPHWall::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < 3; k++) anchor[nlocal][k] = buf[k];
  return 3;
}

/* ---------------------------------------------------------------------- */

int FixSPHWall::pack_restart(int i, double *buf)
{
  // buf[0] is the count, the way every fix's per-atom restart data is laid out
  buf[0] = 4;
  for (int k = 0; k < 3; k++) buf[1 + k] = anchor[i][k];
  return 4;
}

/* ---------------------------------------------------------------------- */

void FixSPHWall::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < 3; k++) anchor[nlocal][k] = extra[nlocal][m++];
}

/* ---------------------------------------------------------------------- */

int FixSPHWall::maxsize_restart()
{
  return 4;
}

/* ---------------------------------------------------------------------- */

int FixSPHWall::size_restart(int /*nlocal*/)
{
  return 4;
}

/* ---------------------------------------------------------------------- */

double FixSPHWall::memory_usage()
{
  return anchor ? 3.0 * atom->nmax * sizeof(double) : 0.0;
}
