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
  ~FixSPHShrink() override;

  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  // the running mean velocity of the 'steady' measure: per-atom state
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  double memory_usage() override;

  // the shrinkage increment of the current step, the same for every caller (fix sph/solid)
  double increment();
  double modulus(int type) const { return moduli[type]; }

 private:
  double target_strain;
  int ramp_by_time;      // 1: ramp over simulated time, 0: over steps
  double ramp_length;    // steps or time units
  double taper;          // the rate falls linearly to zero over the ramp's last taper (0: at once)
  SPHSoil::ShrinkageRule rule;
  int started;
  double ramp_start;        // step or time at which the ramp began
  double applied_strain;    // shrinkage applied so far
  std::vector<double> moduli;

  // quasi-static control: the shrinkage holds (law hold) or slows (law scale) while the
  // group's kinetic energy exceeds kinetic_ratio times its strain energy, for at most
  // max_hold time units in a row
  double kinetic_ratio;    // 0: no control, the plain ramp
  int check_every;
  double max_hold;
  SPHSoil::ControlLaw law;
  double withheld;      // share of the ramp's rate withheld until the next check
  double hold_start;    // time at which the present hold began, NO_HOLD while none runs
  double last_ratio;    // kinetic over strain energy at the last check
  double steps_held, steps_loaded, forced_resumes;
  // 'steady M': the kinetic energy is that of each atom's departure from its running mean
  // velocity over M time units, sampled at the checks (0: of the whole velocity)
  double steady_memory;
  // 'smooth S': the withheld share rises to the law's at once and falls to it over S time
  // units (0: at once)
  double smoothing;
  double **mean_velocity;
  bigint increment_step;    // step whose increment was last handed out
  double step_increment;
  class PairSPHSolid *pair;
  // the damage fixes with a crack speed: the control also holds the load while a crack runs
  std::vector<class FixSPHDamage *> bounded_damage;
  bool cracks_running();

  double elapsed() const;
  double now() const;
  double energy_ratio();
  void start_mean_velocity();
  void update_mean_velocity();
};

}    // namespace LAMMPS_NS

#endif
#endif
