/* ----------------------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// OpenMP variant of pair sph/solid (-sf omp): both passes deal the neighbour list's atoms
// to the threads.  Forces go to LAMMPS's per-thread force arrays (fix omp); the first pass's
// sums (velocity gradient, moment matrix, density rate) to per-thread copies reduced after
// it.  The wall groups are split evenly among the threads after their share of the list.  The
// pair loops themselves are those of pair sph/solid.

#include "pair_sph_solid_omp.h"

#include "sph_deal.h"

#include "atom.h"
#include "comm.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "suffix.h"

#include "omp_compat.h"

using namespace LAMMPS_NS;

namespace {
int this_thread()
{
#if defined(_OPENMP)
  return omp_get_thread_num();
#else
  return 0;
#endif
}
}    // namespace

/* ---------------------------------------------------------------------- */

PairSPHSolidOMP::PairSPHSolidOMP(LAMMPS *lmp) :
    PairSPHSolid(lmp), ThrOMP(lmp, THR_PAIR), thread_nmax(0), thread_width(0),
    deal_build({-1, -1, -1})
{
  suffix_flag |= Suffix::OMP;
  respa_enable = 0;
}

/* ---------------------------------------------------------------------- */

PairSPHSolidOMP::~PairSPHSolidOMP()
{
  free_thread_arrays();
}

/* ---------------------------------------------------------------------- */

void PairSPHSolidOMP::free_thread_arrays()
{
  for (auto &rows : thread_rows) memory->destroy(rows);
  for (auto &drho : thread_drho) memory->destroy(drho);
  thread_rows.clear();
  thread_drho.clear();
  thread_nmax = 0;
}

/* ---------------------------------------------------------------------- */

void PairSPHSolidOMP::grow_thread_arrays(int nthreads)
{
  if (atom->nmax <= thread_nmax && (int) thread_rows.size() == nthreads - 1 &&
      thread_width == first_pass_width)
    return;
  free_thread_arrays();
  thread_nmax = atom->nmax;
  thread_width = first_pass_width;
  thread_rows.assign(nthreads - 1, nullptr);
  thread_drho.assign(nthreads - 1, nullptr);
  for (int t = 0; t < nthreads - 1; t++) {
    memory->create(thread_rows[t], thread_nmax, first_pass_width, "pair:thread_rows");
    memory->create(thread_drho[t], thread_nmax, "pair:thread_drho");
  }
}

/* ----------------------------------------------------------------------
   the list's atoms dealt to the threads by kind (sph_deal.h): those with a
   pair on a wall apart from the rest, each atom's work counted by the pairs
   the pair loops compute (its wall pairs are the wall groups', split apart).
   An even split by atoms would not do either: a half list holds its pairs
   unevenly (57 % of them in the first half of the atoms of bench/'s block).
------------------------------------------------------------------------- */

void PairSPHSolidOMP::deal_list_to_threads(int nthreads)
{
  const int inum = list->inum;
  // the deal names the atoms of one build of the list: a new build needs a new deal
  if (deal_build == neighbor_build() && (int) thread_first.size() == nthreads + 1 &&
      thread_first[nthreads] == inum)
    return;
  deal_build = neighbor_build();
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  const int *mask = atom->mask;

  atom_kind.resize(inum);
  loop_pairs.assign(atom->nlocal, 0);
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const bool virtual_i = mask[i] & wall_groupbits;
    bool on_wall = virtual_i;
    int soil_pairs = 0;
    for (int jj = 0; jj < numneigh[i]; jj++) {
      const bool wall_pair = virtual_i || (mask[firstneigh[i][jj] & NEIGHMASK] & wall_groupbits);
      on_wall = on_wall || wall_pair;
      soil_pairs += wall_pair ? 0 : 1;
    }
    loop_pairs[i] = soil_pairs;
    atom_kind[ii] = on_wall ? 1 : 0;
  }
  SPHSoil::deal_by_kind(inum, ilist, loop_pairs.data(), atom_kind.data(), nthreads, atom_thread,
                        thread_next, thread_first, thread_atoms);
}

/* ---------------------------------------------------------------------- */

void PairSPHSolidOMP::gradient_loops()
{
  const int nthreads = comm->nthreads;
  const int nclear = first_pass_atoms();
  grow_thread_arrays(nthreads);
  deal_list_to_threads(nthreads);

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(nclear)
#endif
  {
    const int tid = this_thread();
    const int *atoms = thread_atoms.data() + thread_first[tid];
    const int natoms = thread_first[tid + 1] - thread_first[tid];
    double **rows = tid == 0 ? scratch : thread_rows[tid - 1];
    double *drho = tid == 0 ? atom->drho : thread_drho[tid - 1];
    // every thread clears its own copy, the first thread the pair's, so all start together
    clear_first_pass(0, nclear, rows, drho);
    run_gradient_pass(atoms, natoms, rows, drho);
    int first_group, last_group, group_tid;
    loop_setup_thr(first_group, last_group, group_tid, wall_groups(), nthreads);
    wall_gradient_sums(first_group, last_group, rows, drho);

#if defined(_OPENMP)
#pragma omp barrier
#endif
    // each thread adds the other threads' sums for its own slice of atoms
    int from, to, slice_tid;
    loop_setup_thr(from, to, slice_tid, nclear, nthreads);
    for (int t = 0; t < nthreads - 1; t++)
      for (int i = from; i < to; i++) {
        for (int k = 0; k < first_pass_width; k++) scratch[i][k] += thread_rows[t][i][k];
        atom->drho[i] += thread_drho[t][i];
      }
  }
}

/* ----------------------------------------------------------------------
   the crack scan split as the first pass: the threads' fields sit in the
   first pass's per-thread rows, which are free between the passes
------------------------------------------------------------------------- */

void PairSPHSolidOMP::crack_scan_loops()
{
  static_assert(NCRACK_FIELD <= NFIRST_PASS, "a crack field row fits a first-pass row");
  const int nthreads = comm->nthreads;
  const int nclear = first_pass_atoms();
  grow_thread_arrays(nthreads);
  deal_list_to_threads(nthreads);

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(nclear)
#endif
  {
    const int tid = this_thread();
    const int *atoms = thread_atoms.data() + thread_first[tid];
    const int natoms = thread_first[tid + 1] - thread_first[tid];
    double **field = tid == 0 ? crack_field : thread_rows[tid - 1];
    clear_crack_field(0, nclear, field);
    scan_crack_pairs(atoms, natoms, field);

#if defined(_OPENMP)
#pragma omp barrier
#endif
    // gradients add up, the largest neighbouring cut is the largest of the threads'
    int from, to, slice_tid;
    loop_setup_thr(from, to, slice_tid, nclear, nthreads);
    for (int t = 0; t < nthreads - 1; t++)
      for (int i = from; i < to; i++) {
        const double *other = thread_rows[t][i];
        for (int k = 0; k < CRACK_LARGEST; k++) crack_field[i][k] += other[k];
        crack_field[i][CRACK_LARGEST] = MAX(crack_field[i][CRACK_LARGEST], other[CRACK_LARGEST]);
      }
  }
}

/* ---------------------------------------------------------------------- */

void PairSPHSolidOMP::force_term_loops()
{
  threaded_over_local_atoms(&PairSPHSolidOMP::compute_force_terms);
}

/* ---------------------------------------------------------------------- */

void PairSPHSolidOMP::correction_loops()
{
  threaded_over_local_atoms(&PairSPHSolidOMP::correct_gradients);
}

/* ----------------------------------------------------------------------
   a per-atom loop of the base style over the local atoms, split among threads
------------------------------------------------------------------------- */

void PairSPHSolidOMP::threaded_over_local_atoms(void (PairSPHSolidOMP::*loop)(int, int))
{
  const int nthreads = comm->nthreads;
  const int nlocal = atom->nlocal;
#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(nlocal, loop)
#endif
  {
    int from, to, tid;
    loop_setup_thr(from, to, tid, nlocal, nthreads);
    (this->*loop)(from, to);
  }
}

/* ---------------------------------------------------------------------- */

void PairSPHSolidOMP::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  prepare_force_terms();

  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  deal_list_to_threads(nthreads);
  update_wall_pairs();

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(eflag, vflag, nthreads)
#endif
  {
    const int tid = this_thread();
    const int *atoms = thread_atoms.data() + thread_first[tid];
    const int natoms = thread_first[tid + 1] - thread_first[tid];
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);
    run_force_pass(atoms, natoms, thr->get_f(), thr);
    int first_group, last_group, group_tid;
    loop_setup_thr(first_group, last_group, group_tid, wall_groups(), nthreads);
    run_wall_forces(first_group, last_group, thr->get_f(), thr);
    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  }

  // the energy of the stress state is per atom, added once the threads are reduced
  if (eflag_either) tally_strain_energy();
}

/* ---------------------------------------------------------------------- */

void PairSPHSolidOMP::tally_pair(void *context, int i, int j, int nlocal, int newton, double fx,
                                 double fy, double fz, double delx, double dely, double delz)
{
  ev_tally_xyz_thr(this, i, j, nlocal, newton, 0.0, 0.0, fx, fy, fz, delx, dely, delz,
                   static_cast<ThrData *>(context));
}

/* ---------------------------------------------------------------------- */

void PairSPHSolidOMP::tally_one(void *context, int i, double fx, double fy, double fz, double delx,
                                double dely, double delz)
{
  ev_tally_xyz_full_thr(this, i, 0.0, 0.0, fx, fy, fz, delx, dely, delz,
                        static_cast<ThrData *>(context));
}

/* ---------------------------------------------------------------------- */

double PairSPHSolidOMP::memory_usage()
{
  double bytes = memory_usage_thr();
  bytes += PairSPHSolid::memory_usage();
  bytes += (double) thread_rows.size() * thread_nmax * (first_pass_width + 1) * sizeof(double);
  bytes += (double) atom_thread.capacity() * (2 * sizeof(int) + sizeof(unsigned char));
  bytes += (double) loop_pairs.capacity() * sizeof(int);
  return bytes;
}
