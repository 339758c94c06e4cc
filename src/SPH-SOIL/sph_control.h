/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// The quasi-static control of a load: how much of the loading rate to withhold, given the
// kinetic over strain energy of the loaded body and the ratio above which it counts as
// moving.  Under the law 'hold' a moving body gets no load at all (load/hold); under
// 'scale' the rate is cut by the ratio's excess, to limit / ratio of its full value, so the
// load keeps growing, ever more slowly, while the body settles, and a fine spacing, whose
// ringing decays over many more steps, is not loaded in bursts from rest.

#ifndef LMP_SPH_SOIL_CONTROL_H
#define LMP_SPH_SOIL_CONTROL_H

#include <cstring>

namespace LAMMPS_NS {
namespace SPHSoil {

  enum class ControlLaw { HOLD, SCALE };

  inline bool control_law_named(const char *name, ControlLaw &law)
  {
    if (std::strcmp(name, "hold") == 0)
      law = ControlLaw::HOLD;
    else if (std::strcmp(name, "scale") == 0)
      law = ControlLaw::SCALE;
    else
      return false;
    return true;
  }

  inline const char *control_law_name(ControlLaw law)
  {
    return law == ControlLaw::HOLD ? "hold" : "scale";
  }

  // share of the loading rate withheld, in [0, 1]: 0 at or below the limit
  inline double withheld_share(ControlLaw law, double ratio, double limit)
  {
    if (!(ratio > limit)) return 0.0;
    if (law == ControlLaw::HOLD) return 1.0;
    return 1.0 - limit / ratio;
  }

  // weight of the latest sample in a running mean over 'memory' time units sampled every
  // 'interval': the mean of the velocity that the control's 'steady' measure subtracts, so
  // that a motion steady over that memory (a layer slipping at the rate its shrinkage drives)
  // is not counted as moving; 1 (the sample itself) where the memory is shorter
  inline double running_mean_weight(double interval, double memory)
  {
    return interval < memory ? interval / memory : 1.0;
  }

  // the share withheld after a check whose law asks for 'target': at once where the law asks
  // for more than 'previous', along a first-order lag over 'smoothing' time units sampled
  // every 'interval' where it asks for less (0: at once both ways).  The check samples a
  // ratio that swings twice per period of the layer's slowest ringing; a rate that follows
  // each sample drives that ringing at its own frequency, and a step of the rate is itself a
  // shock to the layer.  A rate that recovers over longer than the ringing's period loads
  // with the ratio's envelope instead.  A rate that also fell along the lag would load a
  // crack that starts to run for about 'smoothing' more: long enough for a second crack to
  // start beside it before the first has relieved the soil around it.
  inline double lagged_share(double previous, double target, double interval, double smoothing)
  {
    if (!(target < previous)) return target;
    // exactly the target where the lag is no longer than a check's interval (weight 1)
    const double weight = running_mean_weight(interval, smoothing);
    return weight < 1.0 ? previous + weight * (target - previous) : target;
  }

}    // namespace SPHSoil
}    // namespace LAMMPS_NS

#endif
