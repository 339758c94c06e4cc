/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// The end of a load's ramp.  A ramp that stops at once leaves the body moving at the
// velocity its loading drove (a shrinking layer contracts towards the middle of each piece),
// with nothing to hold that motion: the body overshoots and rings, a shock as large as the
// first crack's.  A taper brings the rate down to zero linearly over its last T (time or
// steps, as the ramp): the rate is the ramp's until the strain left is rate T / 2, and the
// target is reached T / 2 later than the untapered ramp would reach it.

#ifndef LMP_SPH_SOIL_RAMP_H
#define LMP_SPH_SOIL_RAMP_H

#include <cmath>

namespace LAMMPS_NS {
namespace SPHSoil {

  // strain, 'elapsed' after its start, along a ramp to 'target' over 'length' whose rate
  // falls linearly to zero over its last 'taper' (0: none, the linear ramp; at most 'length')
  inline double tapered_ramp_strain(double elapsed, double length, double target, double taper)
  {
    if (!(elapsed > 0.0)) return 0.0;
    if (elapsed <= length - 0.5 * taper) return target * (elapsed / length);
    const double left = length + 0.5 * taper - elapsed;    // time until the target is reached
    if (!(left > 0.0)) return target;
    return target * (1.0 - 0.5 * left * left / (taper * length));
  }

  // share of a ramp's rate left with 'remaining' of its strain to go: on the tapered ramp
  // above, the rate r (1 - s / T) at s into the taper has rate T (1 - s / T)^2 / 2 still to
  // go, so the share is the square root of the remaining over rate T / 2.  As a function of
  // the strain, not of time, it holds under a control that slows the rate: the rate still
  // falls to zero as the target is approached, and the target is reached in finite time.
  inline double taper_share(double remaining, double rate, double taper)
  {
    const double reach = 0.5 * rate * taper;
    if (!(remaining < reach)) return 1.0;
    return remaining > 0.0 ? std::sqrt(remaining / reach) : 0.0;
  }

}    // namespace SPHSoil
}    // namespace LAMMPS_NS

#endif
