/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sph/solid/omp,FixSPHSolidOMP);
// clang-format on
#else

#ifndef LMP_FIX_SPH_SOLID_OMP_H
#define LMP_FIX_SPH_SOLID_OMP_H

#include "fix_sph_solid.h"

namespace LAMMPS_NS {

// fix sph/solid with its per-atom loops split among the OpenMP threads of package omp: the
// particles are independent there, so the threads give the same state as one
class FixSPHSolidOMP : public FixSPHSolid {
 public:
  FixSPHSolidOMP(class LAMMPS *lmp, int narg, char **arg) : FixSPHSolid(lmp, narg, arg) {}

 protected:
  int drift_loop() override;
  void advance_loop(int &, int &) override;
  void damage_loop(FixSPHDamage *) override;
  void kick_loop() override;
};

}    // namespace LAMMPS_NS

#endif
#endif
