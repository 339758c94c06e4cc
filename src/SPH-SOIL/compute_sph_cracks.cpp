/* ----------------------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Crack measures of a drying layer, from the reference (initial) positions x0 of its
// particles and their damage.  The reference configuration is cut into cells: columns of
// the bin width along the layer's length (all of its width in 3D) and rows of the same
// height, each centred on a lattice plane of particles.  A particle is cracked once it has
// lost `open` of its strength (fix sph/damage's strength_lost: under the crack band's linear
// law an opening, the same at any spacing; under the paper's rule or without the fix its
// damage), a cell once at least `threshold` of its particles are.  Cracked cells that
// touch, sides or corners, form a cluster: the path of a crack, which may wander from column
// to column.  A crack is a run of columns whose top cells are cracked; its depth is as far
// down as its cluster reaches, and it runs through when that is the bottom row; it counts
// from `depth` on; its position is the run's middle.  The base has let go under a column
// whose bottom cell is cracked or has lifted by a quarter bin; the two are also counted apart.
// In 3D the same count runs again along each lane, a bin wide, across the width, on cells
// that touch across lanes too: a crack that wanders across the width, as in a mould wider
// than the layer is thick, cracks few of each whole-width column's particles, but crosses
// every lane, as it crosses an experimenter's scan line (the line-intercept count).  The
// pieces are the layer's fragments: intact cells that touch by a face, so that a crack
// separates them only where its cracked cells, touching by sides, edges or corners, cut the
// section from face to face; a crack that stops short of a side face, or two that pass each
// other unlinked, leave one piece.  Pieces smaller than a slice `piece` long are debris.
// See doc/compute_sph_cracks.rst for the outputs.

#include "compute_sph_cracks.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix_sph_damage.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "pair_sph_solid.h"
#include "sph_damage.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

namespace {
constexpr double BIG = 1.0e300;
// a bottom cell that has lifted by this share of the bin width has let go of the base
constexpr double LIFTED = 0.25;
enum {
  CRACKS = 0,
  SPACING,
  CRACKED_FRACTION,
  TIP_UPLIFT,
  THROUGH_CRACKS,
  MEAN_GAP,
  GAP_SPREAD,
  DEBONDED_LENGTH,
  LONGEST_GAP,
  BASE_CRACKED_LENGTH,
  LIFTED_LENGTH,
  LANE_CRACKS,
  LANE_SPACING,
  LANE_THROUGH_CRACKS,
  LANE_MEAN_GAP,
  LANE_GAP_SPREAD,
  PIECES,
  SHORTEST_PIECE,
  NVALUES
};
// per cell: particles, cracked particles, summed vertical displacement
enum { PARTICLES = 0, CRACKED_PARTICLES, UPLIFT, PER_CELL };
// per crack: position along the layer, depth as a share of the thickness, runs through
enum { POSITION = 0, DEPTH, THROUGH, PER_CRACK };
}    // namespace

/* ----------------------------------------------------------------------
   compute ID group sph/cracks [axis x|y] [bin width] [threshold f] [open s] [depth d]
   [piece length]
------------------------------------------------------------------------- */

ComputeSPHCracks::ComputeSPHCracks(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), along(0), up(2), across(-1), bin_width(0.0), threshold(0.5),
    open_share(SPHSoil::CRACKED_SHARE), min_depth(0.0), min_piece(-1.0), lo(0.0), hi(0.0),
    bottom(0.0), top(0.0), side(0.0), ncolumns(0), nrows(0), nlanes(1), max_cracks(0), nmax(0),
    strength_lost(nullptr), counted_step(-1)
{
  if (!atom->style_match("sph/solid"))
    error->all(FLERR, "Compute sph/cracks requires atom_style sph/solid");
  up = domain->dimension - 1;

  int iarg = 3;
  // the value of a keyword that takes a length >= 0
  auto length_value = [&](const char *keyword) {
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, std::string("compute sph/cracks ") + keyword, error);
    const double value = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (!(value >= 0.0) || !std::isfinite(value))
      error->all(FLERR, "Compute sph/cracks: {} {} must be a length >= 0", keyword, arg[iarg + 1]);
    iarg += 2;
    return value;
  };
  while (iarg < narg) {
    if (strcmp(arg[iarg], "axis") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "compute sph/cracks axis", error);
      if (strcmp(arg[iarg + 1], "x") == 0)
        along = 0;
      else if (strcmp(arg[iarg + 1], "y") == 0 && domain->dimension == 3)
        along = 1;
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
    } else if (strcmp(arg[iarg], "open") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "compute sph/cracks open", error);
      open_share = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(open_share > 0.0 && open_share <= 1.0))
        error->all(FLERR, "Compute sph/cracks: open {} must lie in (0, 1]", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "depth") == 0) {
      min_depth = length_value("depth");
    } else if (strcmp(arg[iarg], "piece") == 0) {
      min_piece = length_value("piece");
    } else {
      error->all(FLERR, "Compute sph/cracks: unknown keyword {}", arg[iarg]);
    }
  }
  if (domain->dimension == 3) across = 1 - along;

  vector_flag = 1;
  size_vector = NVALUES;
  extvector = 0;
  vector = new double[NVALUES];
  // one row per possible crack (at most one in two columns); the count is known only at
  // init, when the layer is, so it is declared variable: fix ave/time then reads it from
  // lock_length() at each output instead of keeping the value it saw when it was defined
  array_flag = 1;
  size_array_cols = PER_CRACK;
  size_array_rows = 1;
  size_array_rows_variable = 1;
  extarray = 0;
  array = nullptr;
  // per atom: the share of its strength each particle has lost (1: a crack open through it)
  peratom_flag = 1;
  size_peratom_cols = 0;
}

/* ---------------------------------------------------------------------- */

ComputeSPHCracks::~ComputeSPHCracks()
{
  delete[] vector;
  memory->destroy(array);
  memory->destroy(strength_lost);
}

/* ---------------------------------------------------------------------- */

void ComputeSPHCracks::init()
{
  if (bin_width == 0.0) {
    auto pair = dynamic_cast<PairSPHSolid *>(force->pair_match("^sph/solid", 0));
    if (!pair)
      error->all(FLERR,
                 "Compute sph/cracks needs a bin width or pair_style sph/solid, whose "
                 "particle spacing is the default");
    bin_width = pair->particle_spacing();
  }
  find_extent();
}

/* ----------------------------------------------------------------------
   the fixes sph/damage that say which particles are cracked, looked up at
   each invocation: the library interface may invoke the compute after an
   unfix without a new init()
------------------------------------------------------------------------- */

void ComputeSPHCracks::find_damage_fixes()
{
  damage_fixes.clear();
  for (auto *fix : modify->get_fix_by_style("^sph/damage$"))
    damage_fixes.push_back(dynamic_cast<FixSPHDamage *>(fix));
}

/* ----------------------------------------------------------------------
   the share of its strength local atom i has lost, as the fix sph/damage of
   its group says, or without one its damage
------------------------------------------------------------------------- */

double ComputeSPHCracks::lost_share(int i) const
{
  for (const auto *fix : damage_fixes)
    if (atom->mask[i] & fix->groupbit) return fix->strength_lost(i);
  return atom->damage[i];
}

/* ----------------------------------------------------------------------
   extent of the group in its reference configuration, and its cells
------------------------------------------------------------------------- */

void ComputeSPHCracks::find_extent()
{
  double **x0 = atom->x0;
  const int *mask = atom->mask;
  // -lo, hi, -bottom, top, -side and the upper side (3D)
  double local[6] = {-BIG, -BIG, -BIG, -BIG, -BIG, -BIG}, global[6];
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) {
      local[0] = MAX(local[0], -x0[i][along]);
      local[1] = MAX(local[1], x0[i][along]);
      local[2] = MAX(local[2], -x0[i][up]);
      local[3] = MAX(local[3], x0[i][up]);
      if (across >= 0) {
        local[4] = MAX(local[4], -x0[i][across]);
        local[5] = MAX(local[5], x0[i][across]);
      }
    }
  MPI_Allreduce(local, global, 6, MPI_DOUBLE, MPI_MAX, world);
  if (global[1] == -BIG)
    error->all(FLERR, "Compute sph/cracks: group {} is empty", group->names[igroup]);
  lo = -global[0];
  hi = global[1];
  bottom = -global[2];
  top = global[3];
  ncolumns = column_of(hi) + 1;
  nrows = row_of(top) + 1;
  nlanes = 1;
  if (across >= 0) {
    side = -global[4];
    nlanes = lane_of(global[5]) + 1;
  }
  const int nlane_cells = ncolumns * nlanes * nrows;
  local_cells.assign(PER_CELL * nlane_cells, 0.0);
  lane_cells.assign(PER_CELL * nlane_cells, 0.0);
  cells.assign(PER_CELL * ncolumns * nrows, 0.0);
  cluster.assign(nlane_cells, -1);
  cluster_depth.reserve(nlane_cells);
  pending.reserve(nlane_cells);
  positions.reserve(ncolumns);
  gaps.reserve(nlane_cells / nrows);
  found.reserve(ncolumns);
  const int rows = ncolumns / 2 + 1;
  if (rows != max_cracks) {
    max_cracks = rows;
    memory->destroy(array);
    memory->create(array, max_cracks, PER_CRACK, "sph/cracks:array");
    size_array_rows = max_cracks;
  }
  counted_step = -1;
}

/* ----------------------------------------------------------------------
   the cell of a reference coordinate: particles sit on the cell centres
------------------------------------------------------------------------- */

int ComputeSPHCracks::column_of(double coord) const
{
  return MAX(0, static_cast<int>(std::floor((coord - lo) / bin_width + 0.5)));
}

int ComputeSPHCracks::row_of(double coord) const
{
  return MAX(0, static_cast<int>(std::floor((coord - bottom) / bin_width + 0.5)));
}

int ComputeSPHCracks::lane_of(double coord) const
{
  return MAX(0, static_cast<int>(std::floor((coord - side) / bin_width + 0.5)));
}

/* ----------------------------------------------------------------------
   mean and standard deviation of a set of gaps; both 0 for none
------------------------------------------------------------------------- */

static void gap_statistics(const std::vector<double> &gaps, double &mean, double &spread)
{
  mean = spread = 0.0;
  if (gaps.empty()) return;
  for (double gap : gaps) mean += gap;
  mean /= gaps.size();
  for (double gap : gaps) spread += (gap - mean) * (gap - mean);
  spread = std::sqrt(spread / gaps.size());
}

/* ----------------------------------------------------------------------
   the cells, the cracks and every measure, once a step
------------------------------------------------------------------------- */

void ComputeSPHCracks::count()
{
  if (counted_step == update->ntimestep) return;
  counted_step = update->ntimestep;
  find_damage_fixes();

  double **x = atom->x;
  double **x0 = atom->x0;
  const int *mask = atom->mask;
  const imageint *image = atom->image;
  std::fill(local_cells.begin(), local_cells.end(), 0.0);

  double local_cracked[2] = {0.0, 0.0}, all_cracked[2];
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    local_cracked[0] += 1.0;
    const bool is_cracked = lost_share(i) >= open_share;
    if (is_cracked) local_cracked[1] += 1.0;
    const int c = MIN(ncolumns - 1, column_of(x0[i][along]));
    const int l = across >= 0 ? MIN(nlanes - 1, lane_of(x0[i][across])) : 0;
    const int r = MIN(nrows - 1, row_of(x0[i][up]));
    double unwrapped[3];
    domain->unmap(x[i], image[i], unwrapped);
    double *cell = &local_cells[PER_CELL * ((c * nlanes + l) * nrows + r)];
    cell[PARTICLES] += 1.0;
    if (is_cracked) cell[CRACKED_PARTICLES] += 1.0;
    cell[UPLIFT] += unwrapped[up] - x0[i][up];
  }
  MPI_Allreduce(local_cells.data(), lane_cells.data(), static_cast<int>(local_cells.size()),
                MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(local_cracked, all_cracked, 2, MPI_DOUBLE, MPI_SUM, world);
  // a column's cells over the whole width: the sums of its lanes' cells
  std::fill(cells.begin(), cells.end(), 0.0);
  for (int c = 0; c < ncolumns; c++)
    for (int l = 0; l < nlanes; l++)
      for (int r = 0; r < nrows; r++)
        for (int v = 0; v < PER_CELL; v++)
          cells[PER_CELL * (c * nrows + r) + v] +=
              lane_cells[PER_CELL * ((c * nlanes + l) * nrows + r) + v];

  auto uplift = [this](int c, int r) {
    const double *v = &cells[PER_CELL * (c * nrows + r)];
    return v[PARTICLES] > 0.0 ? v[UPLIFT] / v[PARTICLES] : 0.0;
  };
  // the base lets go where the soil's bottom cell cracks or lifts off it
  int debonded = 0, base_cracked = 0, lifted = 0;
  for (int c = 0; c < ncolumns; c++) {
    const bool cracked = cracked_cell(cells, c * nrows), off = uplift(c, 0) > LIFTED * bin_width;
    if (cracked || off) debonded++;
    if (cracked) base_cracked++;
    if (off) lifted++;
  }

  // cracks over the whole width: their positions, depths, and the gaps between them
  label_clusters(cells, 1);
  find_cracks(1, 0);
  for (int k = 0; k < max_cracks; k++)
    for (int v = 0; v < PER_CRACK; v++) array[k][v] = 0.0;
  int interior = 0, through = 0;
  positions.clear();
  for (const auto &crack : found) {
    const int k = static_cast<int>(positions.size());
    if (k < max_cracks) {
      array[k][POSITION] = crack.position;
      array[k][DEPTH] = static_cast<double>(crack.depth) / nrows;
      array[k][THROUGH] = crack.depth == nrows ? 1.0 : 0.0;
    }
    positions.push_back(crack.position);
    if (crack.depth == nrows) through++;
    if (crack.interior) interior++;
  }
  const int cracks = static_cast<int>(positions.size());
  gaps.clear();
  for (int k = 1; k < cracks; k++) gaps.push_back(positions[k] - positions[k - 1]);
  double mean_gap, spread;
  gap_statistics(gaps, mean_gap, spread);
  const double longest = gaps.empty() ? 0.0 : *std::max_element(gaps.begin(), gaps.end());

  // the same along each lane: cracks crossing it, their gaps pooled over the lanes
  label_clusters(lane_cells, nlanes);
  int lane_cracks = 0, lane_interior = 0, lane_through = 0;
  gaps.clear();
  for (int l = 0; l < nlanes; l++) {
    find_cracks(nlanes, l);
    for (std::size_t k = 0; k < found.size(); k++) {
      if (found[k].depth == nrows) lane_through++;
      if (found[k].interior) lane_interior++;
      if (k > 0) gaps.push_back(found[k].position - found[k - 1].position);
    }
    lane_cracks += static_cast<int>(found.size());
  }
  double lane_mean_gap, lane_spread;
  gap_statistics(gaps, lane_mean_gap, lane_spread);

  const double length = ncolumns * bin_width;
  // a piece counts from the particles of a slice min_piece long (default: one column's)
  const double piece_length = min_piece >= 0.0 ? min_piece : bin_width;
  int shortest_columns = 0;
  const int pieces = count_pieces(all_cracked[0] * piece_length / length, shortest_columns);
  vector[CRACKS] = cracks;
  vector[SPACING] = length / (interior + 1);
  vector[CRACKED_FRACTION] = all_cracked[0] > 0.0 ? all_cracked[1] / all_cracked[0] : 0.0;
  vector[TIP_UPLIFT] = 0.5 * (uplift(0, nrows - 1) + uplift(ncolumns - 1, nrows - 1)) -
      uplift(ncolumns / 2, nrows - 1);
  vector[THROUGH_CRACKS] = through;
  vector[MEAN_GAP] = mean_gap;
  vector[GAP_SPREAD] = spread;
  vector[DEBONDED_LENGTH] = debonded * bin_width;
  vector[LONGEST_GAP] = longest;
  vector[BASE_CRACKED_LENGTH] = base_cracked * bin_width;
  vector[LIFTED_LENGTH] = lifted * bin_width;
  vector[LANE_CRACKS] = static_cast<double>(lane_cracks) / nlanes;
  vector[LANE_SPACING] = length / (static_cast<double>(lane_interior) / nlanes + 1.0);
  vector[LANE_THROUGH_CRACKS] = static_cast<double>(lane_through) / nlanes;
  vector[LANE_MEAN_GAP] = lane_mean_gap;
  vector[LANE_GAP_SPREAD] = lane_spread;
  vector[PIECES] = pieces;
  vector[SHORTEST_PIECE] = shortest_columns * bin_width;
}

/* ---------------------------------------------------------------------- */

bool ComputeSPHCracks::cracked_cell(const std::vector<double> &grid, int index) const
{
  const double *v = &grid[PER_CELL * index];
  return v[PARTICLES] > 0.0 && v[CRACKED_PARTICLES] >= threshold * v[PARTICLES];
}

/* ----------------------------------------------------------------------
   clusters of cracked cells of a grid of columns x lanes x rows that touch
   by a side, an edge or a corner, each with the number of rows it reaches
   down from the top row; every rank labels the same summed cells alike
------------------------------------------------------------------------- */

void ComputeSPHCracks::label_clusters(const std::vector<double> &grid, int lanes)
{
  const int ncells = ncolumns * lanes * nrows;
  std::fill(cluster.begin(), cluster.begin() + ncells, -1);
  cluster_depth.clear();
  auto member = [this, &grid](int cell) {
    return cracked_cell(grid, cell);
  };
  for (int seed = 0; seed < ncells; seed++) {
    if (cluster[seed] >= 0 || !member(seed)) continue;
    int lowest = nrows - 1;
    fill_cluster(seed, static_cast<int>(cluster_depth.size()), member, [&](int here, int *next) {
      const int r = here % nrows, l = (here / nrows) % lanes, c = here / (nrows * lanes);
      lowest = MIN(lowest, r);
      int count = 0;
      for (int dc = -1; dc <= 1; dc++)
        for (int dl = -1; dl <= 1; dl++)
          for (int dr = -1; dr <= 1; dr++) {
            const int nc = c + dc, nl = l + dl, nr = r + dr;
            if ((dc || dl || dr) && nc >= 0 && nc < ncolumns && nl >= 0 && nl < lanes && nr >= 0 &&
                nr < nrows)
              next[count++] = (nc * lanes + nl) * nrows + nr;
          }
      return count;
    });
    cluster_depth.push_back(nrows - lowest);
  }
}

/* ----------------------------------------------------------------------
   the pieces of the layer: clusters of occupied lane cells that are not
   cracked and touch by a face, holding at least min_particles particles;
   shortest_columns: the fewest columns one of them spans (0 for none)
------------------------------------------------------------------------- */

int ComputeSPHCracks::count_pieces(double min_particles, int &shortest_columns)
{
  const int ncells = ncolumns * nlanes * nrows;
  auto member = [this](int cell) {
    return lane_cells[PER_CELL * cell + PARTICLES] > 0.0 && !cracked_cell(lane_cells, cell);
  };
  // the face neighbours of a cell: one step along one of the grid's axes
  const int steps[3] = {nlanes * nrows, nrows, 1}, extents[3] = {ncolumns, nlanes, nrows};
  std::fill(cluster.begin(), cluster.begin() + ncells, -1);
  int pieces = 0, label = 0;
  shortest_columns = 0;
  for (int seed = 0; seed < ncells; seed++) {
    if (cluster[seed] >= 0 || !member(seed)) continue;
    double particles = 0.0;
    int first = ncolumns, last = -1;
    fill_cluster(seed, label++, member, [&](int here, int *next) {
      particles += lane_cells[PER_CELL * here + PARTICLES];
      const int index[3] = {here / steps[0], (here / nrows) % nlanes, here % nrows};
      first = MIN(first, index[0]);
      last = MAX(last, index[0]);
      int count = 0;
      for (int axis = 0; axis < 3; axis++)
        for (int dir = -1; dir <= 1; dir += 2) {
          const int moved = index[axis] + dir;
          if (moved >= 0 && moved < extents[axis]) next[count++] = here + dir * steps[axis];
        }
      return count;
    });
    // a piece of exactly the slice's particles counts, whatever the round-off of their number
    if (particles < min_particles * (1.0 - 1e-9)) continue;
    const int span = last - first + 1;
    shortest_columns = pieces == 0 ? span : MIN(shortest_columns, span);
    pieces++;
  }
  return pieces;
}

/* ----------------------------------------------------------------------
   flood fill from cell seed: label every cell that member() accepts and
   that seed reaches through such cells; visit(cell, next) writes a
   cell's neighbours into next and returns how many
------------------------------------------------------------------------- */

template <typename Member, typename Visit>
void ComputeSPHCracks::fill_cluster(int seed, int label, Member member, Visit visit)
{
  int next[26];    // the most a cell has: sides, edges and corners in 3D
  pending.clear();
  pending.push_back(seed);
  cluster[seed] = label;
  while (!pending.empty()) {
    const int here = pending.back();
    pending.pop_back();
    const int count = visit(here, next);
    for (int k = 0; k < count; k++) {
      if (cluster[next[k]] >= 0 || !member(next[k])) continue;
      cluster[next[k]] = label;
      pending.push_back(next[k]);
    }
  }
}

/* ----------------------------------------------------------------------
   the cracks along lane `lane` of the grid last labelled: runs of columns
   cracked at the top, as deep as asked.  A run too shallow is no crack, so
   that counts compare across resolutions (a finer lattice sees shallower
   cracks); a run that reaches an end column does not split the layer.
------------------------------------------------------------------------- */

void ComputeSPHCracks::find_cracks(int lanes, int lane)
{
  // how deep the crack under the top of column c reaches; 0 where the top is intact
  auto depth = [this, lanes, lane](int c) {
    const int k = cluster[(c * lanes + lane) * nrows + nrows - 1];
    return k < 0 ? 0 : cluster_depth[k];
  };
  found.clear();
  for (int c = 0; c < ncolumns;) {
    if (depth(c) == 0) {
      c++;
      continue;
    }
    int end = c, deepest = 0;
    for (; end < ncolumns && depth(end) > 0; end++) deepest = MAX(deepest, depth(end));
    // the cells have the bin's height; a small share of it absorbs round-off
    if (deepest * bin_width >= min_depth - 1e-9 * bin_width)
      found.push_back({lo + 0.5 * (c + end - 1) * bin_width, deepest, c > 0 && end < ncolumns});
    c = end;
  }
}

/* ---------------------------------------------------------------------- */

void ComputeSPHCracks::compute_vector()
{
  invoked_vector = update->ntimestep;
  count();
}

/* ---------------------------------------------------------------------- */

void ComputeSPHCracks::compute_array()
{
  invoked_array = update->ntimestep;
  count();
}

/* ---------------------------------------------------------------------- */

void ComputeSPHCracks::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(strength_lost);
    memory->create(strength_lost, nmax, "sph/cracks:strength_lost");
    vector_atom = strength_lost;
  }
  find_damage_fixes();
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    strength_lost[i] = mask[i] & groupbit ? lost_share(i) : 0.0;
}

/* ---------------------------------------------------------------------- */

double ComputeSPHCracks::memory_usage()
{
  return static_cast<double>(nmax + max_cracks * PER_CRACK) * sizeof(double) +
      static_cast<double>(local_cells.capacity() + lane_cells.capacity() + cells.capacity() +
                          positions.capacity() + gaps.capacity()) *
      sizeof(double) +
      static_cast<double>(found.capacity()) * sizeof(Crack) +
      static_cast<double>(cluster.capacity() + cluster_depth.capacity() + pending.capacity()) *
      sizeof(int);
}
