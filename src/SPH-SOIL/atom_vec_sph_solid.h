/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#ifdef ATOM_CLASS
// clang-format off
AtomStyle(sph/solid,AtomVecSPHSolid);
// clang-format on
#else

#ifndef LMP_ATOM_VEC_SPH_SOLID_H
#define LMP_ATOM_VEC_SPH_SOLID_H

#include "atom_vec.h"

namespace LAMMPS_NS {

class AtomVecSPHSolid : virtual public AtomVec {
 public:
  AtomVecSPHSolid(class LAMMPS *);

  void grow_pointers() override;
  void create_atom_post(int) override;
  void data_atom_post(int) override;
  void pack_data(double **) override;
  void write_data(FILE *, int, double **) override;
  void pack_vel(double **) override;
  int property_atom(const std::string &) override;
  void pack_property_atom(int, double *, int, int) override;

 private:
  double **x, **x0, **stress;
  double *rmass, *rho, *drho, *damage;

  bool stress_is_effective() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
