/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sph/wall,FixSPHWall);
// clang-format on
#else

#ifndef LMP_FIX_SPH_WALL_H
#define LMP_FIX_SPH_WALL_H

#include "fix.h"

namespace LAMMPS_NS {

class FixSPHWall : public Fix {
 public:
  FixSPHWall(class LAMMPS *, int, char **);

  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void reset_dt() override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  // distance of a real particle from the plane, positive on the material side
  double distance_inside(const double *x) const { return side * (x[axis] - plane); }
  // distance of a virtual particle from the plane, positive outside the material
  double distance_outside(const double *x) const { return side * (plane - x[axis]); }
  const double *velocity() const { return wall_velocity; }
  double beta_max() const { return max_beta; }
  int normal_axis() const { return axis; }
  double shear_strength() const { return interface_shear; }    // 0: bonded, never slips

 private:
  int axis;       // 0, 1, 2 for x, y, z
  int side;       // +1: material above the plane (lo face), -1: below (hi face)
  double plane;
  double wall_velocity[3];
  double max_beta;
  double interface_shear;
  double dtv;

  void hold_virtual_particles();
};

}    // namespace LAMMPS_NS

#endif
#endif
