/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sph/shrink,FixSPHShrink);
// clang-format on
#else

#ifndef LMP_FIX_SPH_SHRINK_H
#define LMP_FIX_SPH_SHRINK_H

#include "fix.h"
#include "sph_control.h"
#include "sph_elastic.h"

#include <vector>

namespace LAMMPS_NS {

class FixSPHShrink : public Fix {
 public:
  FixSPHShrink(class LAMMPS *, int, char **);

  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  // the shrinkage increment of the current step, the same for every caller (fix sph/solid)
  double increment();
  double modulus(int type) const { return moduli[type]; }

 private:
  double target_strain;
  int ramp_by_time;           // 1: ramp over simulated time, 0: over steps
  double ramp_length;         // steps or time units
  SPHSoil::ShrinkageRule rule;
  int started;
  double ramp_start;          // step or time at which the ramp began
  double applied_strain;      // shrinkage applied so far
  std::vector<double> moduli;

  // quasi-static control: the shrinkage holds (law hold) or slows (law scale) while the
  // group's kinetic energy exceeds kinetic_ratio times its strain energy, for at most
  // max_hold time units in a row
  double kinetic_ratio;       // 0: no control, the plain ramp
  int check_every;
  double max_hold;
  SPHSoil::ControlLaw law;
  double withheld;            // share of the ramp's rate withheld until the next check
  double hold_start;          // time at which the present hold began
  double last_ratio;          // kinetic over strain energy at the last check
  double steps_held, steps_loaded, forced_resumes;
  bigint increment_step;      // step whose increment was last handed out
  double step_increment;
  class PairSPHSolid *pair;

  double elapsed() const;
  double now() const;
  double energy_ratio();
};

}    // namespace LAMMPS_NS

#endif
#endif
