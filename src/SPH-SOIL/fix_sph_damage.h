/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sph/damage,FixSPHDamage);
// clang-format on
#else

#ifndef LMP_FIX_SPH_DAMAGE_H
#define LMP_FIX_SPH_DAMAGE_H

#include "fix.h"
#include "sph_damage.h"
#include "sph_fixed_crack.h"

#include <vector>

namespace LAMMPS_NS {

class FixSPHDamage : public Fix {
 public:
  FixSPHDamage(class LAMMPS *, int, char **);
  ~FixSPHDamage() override;

  int setmask() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void *extract(const char *, int &) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  // the per-atom crack frames of split fixed: they move, migrate and restart with the atoms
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

  // Fix sph/solid advances the stress of the atoms of the group (under the crack band model
  // their effective stress; under the paper's rule the stress itself, with its rate scaled
  // by 1 - d, eq. 10) and then calls update() for the local atoms it integrates (mask
  // bits integrated), once a step.
  bool scales_rate_by_damage() const { return model == Model::BRITTLE; }
  void update(int from, int to, int integrated);
  // fix sph/solid calls this once a step, after the stress update and before update(), with
  // the mask bits it integrates: with a nonlocal onset the opening stress of the group is
  // averaged over the radius, and the atoms update() softens are noted for the crack count
  void prepare_update(int integrated);

  // pair sph/solid reads how this fix's cracks cut pairs
  bool cuts_pairs() const { return cut_pairs; }
  // cut through: a cracked particle sees past its own cut (sph_crack.h's pair_weight)
  bool sees_through_own_cut() const { return see_through_own_cut; }
  bool stress_is_effective() const { return effective_stress; }
  // split fixed: the cracks lie across the planes of a frame fixed per atom
  bool has_fixed_cracks() const { return crack_frame != nullptr; }
  // the first of these fixes (split fixed) whose group holds an atom of this mask, or nullptr
  template <class Fixes> static const FixSPHDamage *fixed_crack_owner(const Fixes &fixes, int mask)
  {
    for (const auto fix : fixes)
      if (mask & fix->groupbit) return fix;
    return nullptr;
  }
  // the stress local atom i of the group carries: its stress under the paper's rule; under
  // the crack band its effective stress less the damaged part, by the fix's split
  void carried_stress(int i, double out[6]) const;
  // under a crack speed: whether any particle of the group is still cracking, its damage
  // behind what its stress calls for after this step's update() (collective; false before
  // the step's first update)
  bool bounds_crack_speed() const { return crack_speed > 0.0; }
  bool any_cracking();
  double strength_of(int) const;    // sigma_t of local atom i, valid after init()
  // the share of its strength local atom i of the group has lost: under the paper's rule its
  // damage, under the crack band 1 - sigma / sigma_t of its band, its opening over the
  // critical opening, the same at any spacing (valid after init())
  double strength_lost(int) const;

 private:
  enum class Model { BRITTLE, SOFTENING };

  Model model;
  SPHSoil::SofteningLaw law;
  double band_factor;    // l_c = band_factor * dp
  int cut_pairs;         // cracks cut pair interactions
  bool see_through_own_cut;
  int effective_stress;               // the atoms' stress is effective (crack band)
  bool keep_residual;                 // paper's rule: what a failed particle keeps
  SPHSoil::CrackFaces crack_faces;    // split fixed: the shear a crack's faces carry
  double **crack_frame;               // split fixed: per atom (sph_fixed_crack.h); else nullptr
  std::vector<double> strength_overrides, energy_overrides;    // 0 where pair_coeff's is used
  std::vector<double> strengths;                               // sigma_t per type
  std::vector<SPHSoil::CrackBand> bands;                       // per type
  std::vector<SPHSoil::CrackedElasticity> cracked_planes;      // per type, split fixed
  double band_width;
  char *strength_field;    // d_name of a per-atom strength, or nullptr
  int strength_index;      // its index among atom->dvector
  char *energy_field;      // d_name of a per-atom fracture energy, or nullptr
  int energy_index;
  double released;                 // energy the paper's rule took away, this rank
  double onset_radius;             // R of the nonlocal onset; 0: local
  double crack_speed;              // bound on a crack's speed; 0: none
  int softened_bits;               // mask bits of the atoms update() has softened
  int cracking_here;               // atoms of this rank still cracking after update()
  bigint cracking_step;            // the step of that count
  class NeighList *list;           // full, to R + skin (only with a nonlocal onset)
  std::vector<double> opening;     // carried opening stress, local and ghost atoms
  std::vector<double> volumes;     // m / rho in the group, else 0; local and ghost
  std::vector<double> averaged;    // its average over R, local atoms of the step
  class PairSPHSolid *pair;

  void parse_per_type(const char *, const char *, const char *, std::vector<double> &);
  void check_types_present();
  void check_frames();
  int find_positive_field(const char *keyword, const char *name);
  SPHSoil::CrackBand band_of(int) const;
  template <int DIM> void soften_atoms(int, int, int);
  template <int DIM> void soften_fixed_crack_atoms(int, int, int);
  double dissipated(int i, const SPHSoil::CrackBand &, double kappa) const;
  void fail_atoms(int, int, int);
  bool may_start(int i) const;    // the nonlocal onset's gate for local atom i
  double max_increment() const;
  bool lags(int i, const SPHSoil::CrackBand &) const;
  void init_nonlocal_onset();
  void turn_frames(int integrated);
  void average_opening_stress(int integrated);
  void count(double *);
};

}    // namespace LAMMPS_NS

#endif
#endif
