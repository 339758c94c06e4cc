/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(sph/solid/omp,PairSPHSolidOMP);
// clang-format on
#else

#ifndef LMP_PAIR_SPH_SOLID_OMP_H
#define LMP_PAIR_SPH_SOLID_OMP_H

#include "pair_sph_solid.h"
#include "thr_omp.h"

#include <vector>

namespace LAMMPS_NS {

class PairSPHSolidOMP : public PairSPHSolid, public ThrOMP {
 public:
  PairSPHSolidOMP(class LAMMPS *);
  ~PairSPHSolidOMP() override;

  void compute(int, int) override;
  double memory_usage() override;

 protected:
  void gradient_loops() override;
  void force_term_loops() override;
  void correction_loops() override;
  void crack_scan_loops() override;
  void tally_pair(void *, int, int, int, int, double, double, double, double, double,
                  double) override;
  void tally_one(void *, int, double, double, double, double, double, double) override;

 private:
  // first-pass sums of threads 1..n-1 (thread 0 sums into the pair's own arrays)
  std::vector<double **> thread_rows;
  std::vector<double *> thread_drho;
  int thread_nmax;
  int thread_width;    // the first-pass row width the thread rows were made for
  // thread t runs the atoms thread_atoms[thread_first[t] .. thread_first[t+1]), dealt for
  // the neighbour list of build deal_build (neighbor_build())
  std::vector<int> thread_atoms, thread_first;
  NeighborBuild deal_build;
  // the deal's working arrays (sph_deal.h), per listed atom: its kind (1: a pair on a wall),
  // its thread; and each thread's next free place
  std::vector<unsigned char> atom_kind;
  std::vector<int> loop_pairs;    // per local atom, its pairs that the pair loops compute
  std::vector<int> atom_thread, thread_next;

  void deal_list_to_threads(int nthreads);
  void threaded_over_local_atoms(void (PairSPHSolidOMP::*loop)(int, int));
  void grow_thread_arrays(int nthreads);
  void free_thread_arrays();
};

}    // namespace LAMMPS_NS

#endif
#endif
