/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// No-slip virtual boundary particles (Bui et al. 2008, after Morris et al. 1997): in the
// interaction of real particle A with virtual particle B the relative velocity is
// beta (v_A - v_wall), extrapolating the velocity field linearly to zero at the wall plane;
// an interface with a shear strength lets a particle slip once its shear traction reaches it.

#ifndef LMP_SPH_SOIL_WALL_H
#define LMP_SPH_SOIL_WALL_H

#include "sph_tensor.h"

#include <cmath>

namespace LAMMPS_NS {
namespace SPHSoil {

  // distance_real (d_A) and distance_virtual (d_B) are the distances of the two particles
  // to the wall plane.  A real particle on the plane would make 1 + d_B/d_A infinite:
  // beta_max caps it.
  inline double no_slip_beta(double distance_real, double distance_virtual, double beta_max)
  {
    if (distance_real * (beta_max - 1.0) <= distance_virtual) return beta_max;
    return 1.0 + distance_virtual / distance_real;
  }

  // An interface that slips: the shear traction a real particle puts on the wall plane
  // (normal along axis) is capped at the interface's shear strength.  Returns the share of
  // its shear stress the wall takes, 1 while it holds, below 1 once it slips.
  inline double interface_shear_share(const double sigma[6], int axis, double strength)
  {
    constexpr int shear[3][2] = {{XY, XZ}, {XY, YZ}, {XZ, YZ}};    // the plane x, y or z
    const double a = sigma[shear[axis][0]], b = sigma[shear[axis][1]];
    const double traction = std::sqrt(a * a + b * b);
    return traction > strength ? strength / traction : 1.0;
  }

}    // namespace SPHSoil
}    // namespace LAMMPS_NS

#endif
