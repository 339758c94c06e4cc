/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sph/moisture,FixSPHMoisture);
// clang-format on
#else

#ifndef LMP_FIX_SPH_MOISTURE_H
#define LMP_FIX_SPH_MOISTURE_H

#include "fix.h"
#include "sph_elastic.h"
#include "sph_kernel.h"
#include "sph_moisture.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixSPHMoisture : public Fix {
 public:
  FixSPHMoisture(class LAMMPS *, int, char **);
  ~FixSPHMoisture() override;

  int setmask() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void setup(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double memory_usage() override;

  // The drying of the current step, done when the first fix sph/solid asks (after its
  // gradient pass): the shrinkage strain increment of each local atom over this step, or
  // nullptr when the fix shrinks nothing.  Valid until the end of the step.
  const double *shrinkage_increments();
  double modulus(int type) const { return moduli[type]; }

 private:
  // settings
  std::string field;                            // name of the per-atom water content (d_name)
  std::vector<double> diffusivities;            // per type
  SPHSoil::MoistureTable diffusivity_factor;    // f(w), D = D_type f(w); empty: 1
  double drying_step;                           // drying time per update
  double evaporation_flux;                      // mass per unit area and time
  double transfer_coefficient;                  // flux per unit of w above the air's; 0: flux
  double residual_water;                        // evaporation stops at this water content (air's)
  std::string region_id;                        // evaporation only inside; empty: everywhere
  class Region *region;
  int fixed_groupbit;    // water content held (a reservoir)
  bool sealed;           // atoms outside the group close the surface
  // how cracks cut the pairs, so that their faces dry: not at all, by their cut (a
  // partly cut pair partly dries), or once open
  enum { FACES_NONE, FACES_CUT, FACES_OPEN };
  int crack_faces;
  double shrinkage_coefficient;    // beta: strain per unit of water lost; 0: none
  double shrinkage_limit;
  SPHSoil::ShrinkageRule rule;
  // per-atom vectors that follow the water content (sigma_t(w), G_f(w) for fix sph/damage)
  struct Property {
    std::string name;
    SPHSoil::MoistureTable table;
    int index;    // among atom->dvector, set in init()
  };
  std::vector<Property> properties;
  double kinetic_ratio;         // drying holds while KE > ratio SE; 0: never
  int max_hold_updates;         // at most so many held updates in a row
  std::string surface_field;    // per-atom vector that receives A_a; empty: none

  // state
  double drying_time;    // elapsed drying time
  double evaporated;     // water evaporated so far (all ranks)
  double held_updates, done_updates;
  int holding_for;    // updates held in a row
  double last_ratio;

  // per step
  bigint drying_step_done;    // step whose drying was last done
  bool shrank_this_step;
  std::vector<double> increments, new_water, outflow, area;
  std::vector<double> volumes, own_diffusivity;    // local and ghost atoms
  double surface_area, stable_step;                // all ranks, at the last update

  int field_index;
  int surface_index;    // among atom->dvector, set in init(); -1: none
  SPHSoil::CubicSplineKernel kernel;
  double area_factor;         // 1 / flat_face_colour_sum
  double laplacian_factor;    // laplacian_lattice_factor
  double eta_sq;
  std::vector<double> moduli;
  class PairSPHSolid *pair;
  class NeighList *list;

  double *water() const;
  double diffusivity(int type, double w) const;
  double crack_passing(int i, int j) const;
  void dry(bool advance);
  void update_properties();
  void check_water(const char *when);
  void check_stable_step();
};

}    // namespace LAMMPS_NS

#endif
#endif
