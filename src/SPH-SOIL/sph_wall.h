/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// No-slip virtual boundary particles (Bui et al. 2008, after Morris et al. 1997): in the
// interaction of real particle A with virtual particle B the relative velocity is
// beta (v_A - v_wall), extrapolating the velocity field linearly to zero at the wall plane;
// an interface with a shear strength holds the particles on it by an elastic-plastic
// traction instead, which lets them slip once it reaches the strength.

#ifndef LMP_SPH_SOIL_WALL_H
#define LMP_SPH_SOIL_WALL_H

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

  // An interface that slips (a rigid-plastic Kelly-Tyson interface made elastic-plastic so
  // that it can be integrated explicitly): a particle in contact with the plane is held to
  // an anchor on it by a spring of stiffness k per unit area, t = -k (x - anchor) in the
  // plane, up to the shear strength tau; past it the anchor is dragged along, so that the
  // particle slips with |t| = tau.  offset: x - anchor, zero along the normal; on return the
  // offset the anchor keeps.  Returns true while the particle slips.
  inline bool interface_traction(double offset[3], double stiffness, double strength,
                                 double traction[3])
  {
    double magnitude_sq = 0.0;
    for (int k = 0; k < 3; k++) {
      traction[k] = -stiffness * offset[k];
      magnitude_sq += traction[k] * traction[k];
    }
    if (!(magnitude_sq > strength * strength)) return false;
    const double keep = strength / std::sqrt(magnitude_sq);
    for (int k = 0; k < 3; k++) {
      traction[k] *= keep;
      offset[k] *= keep;
    }
    return true;
  }

  // No particle of the material crosses the plane: one nearer to it than the contact gap is
  // pushed back along the normal by a penalty of stiffness k per unit area.  The virtual
  // particles alone cannot do it for a particle that carries no stress (fully cracked, cut
  // from its neighbours), which gravity would otherwise pull through the wall.  Returns the
  // pressure, 0 outside the gap.
  inline double contact_pressure(double distance, double gap, double stiffness)
  {
    return distance < gap ? stiffness * (gap - distance) : 0.0;
  }

}    // namespace SPHSoil
}    // namespace LAMMPS_NS

#endif
