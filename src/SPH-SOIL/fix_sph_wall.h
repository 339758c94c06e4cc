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

#include <vector>

namespace LAMMPS_NS {

class FixSPHWall : public Fix {
 public:
  FixSPHWall(class LAMMPS *, int, char **);
  ~FixSPHWall() override;

  int setmask() override;
  void init() override;
  void setup(int) override;
  void setup_post_neighbor() override { neighbor_build_count++; }
  void post_neighbor() override { neighbor_build_count++; }
  void min_post_neighbor() override { neighbor_build_count++; }
  void initial_integrate(int) override;
  void post_force(int) override;
  void reset_dt() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int maxsize_restart() override;
  int size_restart(int) override;
  double memory_usage() override;

  // distance of a real particle from the plane, positive on the material side
  double distance_inside(const double *x) const { return side * (x[axis] - plane); }
  // distance of a virtual particle from the plane, positive outside the material
  double distance_outside(const double *x) const { return side * (plane - x[axis]); }
  const double *velocity() const { return wall_velocity; }
  double beta_max() const { return max_beta; }
  int normal_axis() const { return axis; }
  // the interface holds the particles on it by its own traction, which slips at its shear
  // strength; false: the base is bonded
  bool slips() const { return interface_shear > 0.0; }
  // neighbour builds since the fix was made, counted after each build of every run, rerun
  // or minimization (neighbor->ncalls starts again from 0 at each setup): pair sph/solid
  // takes its wall pairs from the list again after each
  bigint neighbor_builds() const { return neighbor_build_count; }

 private:
  int axis;    // 0, 1, 2 for x, y, z
  int side;    // +1: material above the plane (lo face), -1: below (hi face)
  double plane;
  double wall_velocity[3];
  double max_beta;
  double interface_shear;
  double stiffness_given;                   // k of the shear_stiffness keyword, 0: 2 G / dp
  std::vector<double> stiffness;            // per type, k of the interface (pressure / length)
  std::vector<double> contact_stiffness;    // per type, the plane's normal penalty
  double spacing;                           // dp of pair sph/solid
  int material_groupbits;                   // the particles the interface can hold
  double **anchor;                          // per atom, where the interface holds it (NaN: nowhere)
  int anchor_rows;                          // rows of anchor allocated
  // this rank's particles held and slipping, and the sum of their tractions' magnitudes
  double held_local[3];
  double dtv;
  bigint neighbor_build_count;

  void hold_virtual_particles();
  void release_anchors(int, int);
};

}    // namespace LAMMPS_NS

#endif
#endif
