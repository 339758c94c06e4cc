/* ----------------------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#include "fix_sph_solid_omp.h"

#include "atom.h"
#include "comm.h"
#include "fix_sph_damage.h"

#include <algorithm>

#if defined(_OPENMP)
#include <omp.h>
#endif

using namespace LAMMPS_NS;

namespace {
// the share [from, to) of n atoms that the calling thread takes: contiguous blocks, as
// schedule(static) would give
void thread_share(int n, int &from, int &to)
{
#if defined(_OPENMP)
  const int nthreads = omp_get_num_threads(), tid = omp_get_thread_num();
#else
  const int nthreads = 1, tid = 0;
#endif
  const int chunk = (n + nthreads - 1) / nthreads;
  from = std::min(n, tid * chunk);
  to = std::min(n, (tid + 1) * chunk);
}

// runs work(from, to) on each thread's share of n atoms
template <typename Work> void on_thread_shares(int nthreads, int n, Work work)
{
#if defined(_OPENMP)
#pragma omp parallel num_threads(nthreads)
#endif
  {
    int from, to;
    thread_share(n, from, to);
    work(from, to);
  }
}
}    // namespace

/* ---------------------------------------------------------------------- */

int FixSPHSolidOMP::drift_loop()
{
  const int nlocal = atom->nlocal;
  int blown = -1;
#if defined(_OPENMP)
#pragma omp parallel num_threads(comm->nthreads) reduction(max : blown)
#endif
  {
    int from, to;
    thread_share(nlocal, from, to);
    blown = std::max(blown, drift_atoms(from, to));
  }
  return blown;
}

/* ---------------------------------------------------------------------- */

void FixSPHSolidOMP::advance_loop(int &bad_density, int &bad_stress)
{
  const int nlocal = atom->nlocal;
  int density = bad_density, stress = bad_stress;
#if defined(_OPENMP)
#pragma omp parallel num_threads(comm->nthreads) reduction(max : density, stress)
#endif
  {
    int from, to;
    thread_share(nlocal, from, to);
    advance_atoms(from, to, density, stress);
  }
  bad_density = density;
  bad_stress = stress;
}

/* ---------------------------------------------------------------------- */

void FixSPHSolidOMP::damage_loop(FixSPHDamage *damage)
{
  on_thread_shares(comm->nthreads, atom->nlocal, [&](int from, int to) {
    damage->update(from, to, groupbit);
  });
}

/* ---------------------------------------------------------------------- */

void FixSPHSolidOMP::kick_loop()
{
  on_thread_shares(comm->nthreads, atom->nlocal, [&](int from, int to) {
    kick_atoms(from, to);
  });
}
