/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// The deal of a neighbour list's atoms to threads.  Atoms are of two kinds whose pairs cost
// differently (those with a pair on a wall skip it, which the wall groups take apart) and
// that lie together in a list sorted by bins; each thread takes an equal share of each
// kind's pairs, so that each gets its share of both.  The deal depends on the list alone, so
// a threaded run repeats to the last bit.

#ifndef LMP_SPH_SOIL_DEAL_H
#define LMP_SPH_SOIL_DEAL_H

#include <cstdint>
#include <vector>

namespace LAMMPS_NS {
namespace SPHSoil {

  // Deals the n atoms ilist[0..n) to nthreads threads: atoms[first[t] .. first[t+1]) are
  // thread t's, its kind-1 atoms before its kind-0 ones, each kind in list order.  An atom's
  // work is its pairs (pairs[i] for atom i, its list's pairs or those of them its pair loops
  // compute) and one for itself (its sums, its row); kind[ii] is 0 or 1.
  // An atom whose work begins in the t-th of nthreads equal shares of its kind's work goes
  // to thread t.  thread and next are working space.
  inline void deal_by_kind(int n, const int *ilist, const int *pairs, const unsigned char *kind,
                           int nthreads, std::vector<int> &thread, std::vector<int> &next,
                           std::vector<int> &first, std::vector<int> &atoms)
  {
    int64_t total[2] = {0, 0}, done[2] = {0, 0};
    for (int ii = 0; ii < n; ii++) total[kind[ii]] += pairs[ilist[ii]] + 1;

    thread.resize(n);
    first.assign(nthreads + 1, 0);
    for (int ii = 0; ii < n; ii++) {
      const int k = kind[ii];
      const int64_t share = done[k] * nthreads / total[k];
      const int t = share < nthreads - 1 ? static_cast<int>(share) : nthreads - 1;
      thread[ii] = t;
      first[t + 1]++;
      done[k] += pairs[ilist[ii]] + 1;
    }
    for (int t = 0; t < nthreads; t++) first[t + 1] += first[t];

    atoms.resize(n);
    next.assign(first.begin(), first.end() - 1);
    for (const int k : {1, 0})
      for (int ii = 0; ii < n; ii++)
        if (kind[ii] == k) atoms[next[thread[ii]]++] = ilist[ii];
  }

}    // namespace SPHSoil
}    // namespace LAMMPS_NS

#endif
