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
#include "modify.h"
#include "pair.h"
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
}

/* ----------------------------------------------------------------------
   fix ID group sph/wall face coord [velocity vx vy vz] [beta_max value]
                         [shear_strength tau]
------------------------------------------------------------------------- */

FixSPHWall::FixSPHWall(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), axis(2), side(1), plane(0.0), wall_velocity{0.0, 0.0, 0.0},
    max_beta(DEFAULT_BETA_MAX), interface_shear(0.0), dtv(0.0)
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
    } else {
      error->all(FLERR, "Fix sph/wall: unknown keyword {}", arg[iarg]);
    }
  }
}

/* ---------------------------------------------------------------------- */

int FixSPHWall::setmask()
{
  return INITIAL_INTEGRATE;
}

/* ---------------------------------------------------------------------- */

void FixSPHWall::init()
{
  dtv = update->dt;
  if (!atom->style_match("sph/solid"))
    error->all(FLERR, "Fix sph/wall requires atom_style sph/solid");
  if (!force->pair_match("^sph/solid", 0))
    error->all(FLERR, "Fix sph/wall requires pair_style sph/solid");

  int material_groupbits = 0;
  for (auto &fix : modify->get_fix_by_style("^sph/solid")) {
    material_groupbits |= fix->groupbit;
    if (group->count(igroup) > 0) {
      int overlap = 0;
      for (int i = 0; i < atom->nlocal; i++)
        if ((atom->mask[i] & groupbit) && (atom->mask[i] & fix->groupbit)) overlap = 1;
      int any = 0;
      MPI_Allreduce(&overlap, &any, 1, MPI_INT, MPI_MAX, world);
      if (any)
        error->all(FLERR, "Fix sph/wall {}: its virtual particles are also integrated by fix "
                   "sph/solid {}; keep the two groups apart", id, fix->id);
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
    error->all(FLERR, "Fix sph/wall {}: virtual particle {} lies on the material side of the "
               "wall plane {} = {}", id, first_misplaced[0], "xyz"[axis], plane);
  if (first_misplaced[1] != MAXTAGINT)
    error->all(FLERR, "Fix sph/wall {}: particle {} of the material lies on or behind the "
               "wall plane {} = {}", id, first_misplaced[1], "xyz"[axis], plane);
  const double support = force->pair->cutforce;
  if (group->count(igroup) > 0 && all_deepest < 0.75 * support && comm->me == 0)
    error->warning(FLERR, "Fix sph/wall {}: virtual layers reach {:.4g} below the plane, less "
                   "than 3/4 of the kernel support {:.4g}", id, all_deepest, support);
}

/* ---------------------------------------------------------------------- */

void FixSPHWall::setup(int /*vflag*/)
{
  hold_virtual_particles();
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
