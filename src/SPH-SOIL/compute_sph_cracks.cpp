/* ----------------------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Crack measures of a drying layer, from the reference (initial) positions x0 of its
// particles and their damage:
//   the top layer = particles whose reference height lies within half a bin of the top;
//   bins of the given width along the layer's length; a bin is cracked when at least
//   `threshold` of its top particles are damaged, and a crack is a run of cracked bins;
//   spacing = mean length of the pieces between cracks: length / (interior cracks + 1);
//   tip uplift = mean vertical displacement of the top particles in the two end bins minus
//   that of the top particles in the middle bin.

#include "compute_sph_cracks.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "pair_sph_solid.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

namespace {
constexpr double BIG = 1.0e300;
// a particle is cracked from this damage on (as for fix sph/damage; the exponential law of
// the crack band never reaches 1)
constexpr double CRACKED_DAMAGE = 0.99;
enum { CRACKS = 0, SPACING, DAMAGED_FRACTION, TIP_UPLIFT, NVALUES };
// per bin: top particles, damaged top particles, summed vertical displacement of the top
constexpr int PER_BIN = 3;
}    // namespace

/* ----------------------------------------------------------------------
   compute ID group sph/cracks [axis x|y] [bin width] [threshold f]
------------------------------------------------------------------------- */

ComputeSPHCracks::ComputeSPHCracks(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), along(0), up(2), bin_width(0.0), threshold(0.5), lo(0.0), hi(0.0),
    top(0.0), nbins(0)
{
  if (!atom->style_match("sph/solid"))
    error->all(FLERR, "Compute sph/cracks requires atom_style sph/solid");
  up = domain->dimension - 1;

  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "axis") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "compute sph/cracks axis", error);
      if (strcmp(arg[iarg + 1], "x") == 0) along = 0;
      else if (strcmp(arg[iarg + 1], "y") == 0 && domain->dimension == 3) along = 1;
      else
        error->all(FLERR, "Compute sph/cracks: axis {} must be x{}", arg[iarg + 1],
                   domain->dimension == 3 ? " or y" : " in 2d");
      iarg += 2;
    } else if (strcmp(arg[iarg], "bin") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "compute sph/cracks bin", error);
      bin_width = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(bin_width > 0.0))
        error->all(FLERR, "Compute sph/cracks: bin width {} must be > 0", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "threshold") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "compute sph/cracks threshold", error);
      threshold = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(threshold > 0.0 && threshold <= 1.0))
        error->all(FLERR, "Compute sph/cracks: threshold {} must lie in (0, 1]", arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "Compute sph/cracks: unknown keyword {}", arg[iarg]);
    }
  }

  vector_flag = 1;
  size_vector = NVALUES;
  extvector = 0;
  vector = new double[NVALUES];
}

/* ---------------------------------------------------------------------- */

void ComputeSPHCracks::init()
{
  if (bin_width == 0.0) {
    auto pair = dynamic_cast<PairSPHSolid *>(force->pair_match("^sph/solid", 0));
    if (!pair)
      error->all(FLERR, "Compute sph/cracks needs a bin width or pair_style sph/solid, whose "
                 "particle spacing is the default");
    bin_width = pair->particle_spacing();
  }
  find_extent();
}

/* ----------------------------------------------------------------------
   extent of the group in its reference configuration: length and top
------------------------------------------------------------------------- */

void ComputeSPHCracks::find_extent()
{
  double **x0 = atom->x0;
  const int *mask = atom->mask;
  double local[3] = {-BIG, -BIG, -BIG}, global[3];    // -lo, hi, top
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) {
      local[0] = MAX(local[0], -x0[i][along]);
      local[1] = MAX(local[1], x0[i][along]);
      local[2] = MAX(local[2], x0[i][up]);
    }
  MPI_Allreduce(local, global, 3, MPI_DOUBLE, MPI_MAX, world);
  if (global[1] == -BIG) error->all(FLERR, "Compute sph/cracks: group {} is empty", group->names[igroup]);
  lo = -global[0];
  hi = global[1];
  top = global[2];
  nbins = MAX(1, static_cast<int>(std::floor((hi - lo) / bin_width)) + 1);
  local_counts.assign(PER_BIN * nbins, 0.0);
  counts.assign(PER_BIN * nbins, 0.0);
}

/* ---------------------------------------------------------------------- */

void ComputeSPHCracks::compute_vector()
{
  invoked_vector = update->ntimestep;

  double **x = atom->x;
  double **x0 = atom->x0;
  const double *damage = atom->damage;
  const int *mask = atom->mask;
  const imageint *image = atom->image;
  std::fill(local_counts.begin(), local_counts.end(), 0.0);

  double local_damaged[2] = {0.0, 0.0}, all_damaged[2];
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    local_damaged[0] += 1.0;
    if (damage[i] >= CRACKED_DAMAGE) local_damaged[1] += 1.0;
    if (x0[i][up] < top - 0.5 * bin_width) continue;
    const int bin = MIN(nbins - 1, static_cast<int>((x0[i][along] - lo) / bin_width));
    double unwrapped[3];
    domain->unmap(x[i], image[i], unwrapped);
    local_counts[PER_BIN * bin] += 1.0;
    if (damage[i] >= CRACKED_DAMAGE) local_counts[PER_BIN * bin + 1] += 1.0;
    local_counts[PER_BIN * bin + 2] += unwrapped[up] - x0[i][up];
  }
  MPI_Allreduce(local_counts.data(), counts.data(), PER_BIN * nbins, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(local_damaged, all_damaged, 2, MPI_DOUBLE, MPI_SUM, world);

  // cracks: runs of cracked bins; those reaching an end bin do not split the layer
  int cracks = 0, interior = 0;
  bool in_crack = false;
  int run_start = 0;
  for (int b = 0; b <= nbins; b++) {
    const bool cracked = b < nbins && counts[PER_BIN * b] > 0.0 &&
        counts[PER_BIN * b + 1] >= threshold * counts[PER_BIN * b];
    if (cracked && !in_crack) {
      in_crack = true;
      run_start = b;
    } else if (!cracked && in_crack) {
      in_crack = false;
      cracks++;
      if (run_start > 0 && b < nbins) interior++;
    }
  }

  auto mean_uplift = [this](int b) {
    return counts[PER_BIN * b] > 0.0 ? counts[PER_BIN * b + 2] / counts[PER_BIN * b] : 0.0;
  };
  const double length = hi - lo + bin_width;
  vector[CRACKS] = cracks;
  vector[SPACING] = length / (interior + 1);
  vector[DAMAGED_FRACTION] = all_damaged[0] > 0.0 ? all_damaged[1] / all_damaged[0] : 0.0;
  vector[TIP_UPLIFT] =
      0.5 * (mean_uplift(0) + mean_uplift(nbins - 1)) - mean_uplift(nbins / 2);
}
