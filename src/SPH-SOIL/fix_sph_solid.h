/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sph/solid,FixSPHSolid);
// clang-format on
#else

#ifndef LMP_FIX_SPH_SOLID_H
#define LMP_FIX_SPH_SOLID_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

class FixSPHDamage;
class FixSPHShrink;
class FixSPHMoisture;
class PairSPHSolid;

class FixSPHSolid : public Fix {
 public:
  FixSPHSolid(class LAMMPS *, int, char **);

  int setmask() override;
  void init() override;
  void initial_integrate(int) override;
  void pre_force(int) override;
  void final_integrate() override;
  void reset_dt() override;
  double compute_scalar() override;

  double stable_timestep() const;

 protected:
  // the per-atom work of a step on local atoms [from, to); the loops run it over all local
  // atoms, and fix sph/solid/omp splits them among threads
  int drift_atoms(int, int);
  void advance_atoms(int, int, int &, int &);
  void kick_atoms(int, int);
  virtual int drift_loop();
  virtual void advance_loop(int &, int &);
  virtual void damage_loop(FixSPHDamage *);
  virtual void kick_loop();

 private:
  double dtv, dtf;
  double cfl;
  PairSPHSolid *pair;
  std::vector<FixSPHShrink *> shrinks;
  std::vector<double> shrink_increments;    // this step's shrinkage, one per shrink fix
  std::vector<FixSPHMoisture *> moistures;
  std::vector<const double *> drying_increments;        // this step's, per atom; nullptr: none
  const double *const *velocity_gradients = nullptr;    // this step's, the pair's first pass
  std::vector<FixSPHDamage *> damages;
  int rate_scaled_groupbits;    // atoms whose stress rate the paper's rule scales by 1 - d

  void check_timestep();
  void advance_state();
  void report_blow_up(int, const char *);
};

}    // namespace LAMMPS_NS

#endif
#endif
