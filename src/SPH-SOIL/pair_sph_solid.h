/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(sph/solid,PairSPHSolid);
// clang-format on
#else

#ifndef LMP_PAIR_SPH_SOLID_H
#define LMP_PAIR_SPH_SOLID_H

#include "pair.h"
#include "sph_crack.h"
#include "sph_elastic.h"
#include "sph_kernel.h"

#include <array>
#include <vector>

namespace LAMMPS_NS {

class FixSPHWall;

class PairSPHSolid : public Pair {
 public:
  // first-pass sums per atom: the velocity gradient (9) and the moment matrix (6)
  static constexpr int NFIRST_PASS = 15;
  // with the hourglass control also the displacement gradient (9) and the moment matrix of
  // the soil's pairs alone (6), which corrects it
  static constexpr int NFIRST_PASS_HOURGLASS = 30;
  // a crack field row: the gradient of the cut field and the largest cut among the
  // neighbours (sph_crack.h)
  static constexpr int NCRACK_FIELD = 4, CRACK_LARGEST = 3;

  PairSPHSolid(class LAMMPS *);
  ~PairSPHSolid() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void setup() override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // First pass, called by fix sph/solid before the force pass of each step: the velocity
  // gradient L (eqs. 7 and 9) and, with continuity on, drho/dt (eq. 3) of every local atom.
  void compute_velocity_gradient();
  // this step's velocity gradients, a row-major 3x3 per local atom; an error once the force
  // pass has taken their storage for its terms, or before the first pass of the step
  const double *const *velocity_gradients() const;
  bigint gradient_step() const { return last_gradient_step; }    // step of the last pass

  const SPHSoil::ElasticMaterial &material(int type) const { return materials[type]; }
  double tensile_strength(int type) const { return strengths[type]; }           // 0 if not given
  double fracture_energy(int type) const { return fracture_energies[type]; }    // 0 if not given
  bool continuity() const { return continuity_flag; }
  double smoothing_length() const { return kernel.smoothing_length(); }
  double particle_spacing() const { return spacing; }
  double max_sound_speed() const;
  double strain_energy(int i) const;    // of local atom i, what it gives back unloading
  // kinetic over strain energy of a group (all ranks), the measure of how quasi-static a run
  // is; a group that moves with no strain energy counts as 'moving' (returned); with a
  // reference velocity per local atom, the kinetic energy of the departure from it
  double kinetic_over_strain_energy(int groupbit, double moving,
                                    const double *const *reference = nullptr) const;
  // share of the pair (i, j) that the crack it crosses leaves (1: it crosses none), without
  // the cuts of its two particles; symmetric; valid between the gradient pass of a step and
  // its force pass
  double crossing_share(int i, int j) const;

 protected:
  // settings
  double spacing;    // initial particle spacing dp
  double h_over_dx;
  int viscosity_flag;
  double alpha, beta;        // Monaghan's artificial viscosity
  double hourglass_alpha;    // stiffness of the hourglass control, in units of E; 0: off
  bool hourglass_on() const { return hourglass_alpha > 0.0; }
  int artificial_stress_flag;
  double stress_epsilon;    // Gray's eps
  int stress_exponent;      // Gray's n
  enum { GRAY, MEAN_FREE };
  int stress_form;
  double stress_offset;    // lattice mean of f^n taken out of the pair factor
  int continuity_flag;
  int correction_flag;    // kernel gradient correction (Bonet & Lok)

  // per type: materials[0] unused
  std::vector<SPHSoil::ElasticMaterial> materials;
  std::vector<double> strengths;
  std::vector<double> fracture_energies;
  std::vector<int> material_set;
  double **mean_sound_speed;     // (c_i + c_j) / 2 for each type pair
  double **hourglass_modulus;    // hourglass_alpha (E_i + E_j) / 2 for each type pair

  SPHSoil::CubicSplineKernel kernel;
  double cutoff;                   // kernel support 2h
  double inv_kernel_at_spacing;    // 1 / W(dp)
  double viscosity_h_sq_eps;       // 0.01 h^2

  // per atom (local + ghost), grown with atom->nmax
  int nmax;
  double **scratch;         // per-atom terms of the two passes, see the .cpp
  int first_pass_width;     // NFIRST_PASS, or NFIRST_PASS_HOURGLASS
  double **displacement;    // u = x - x0 (unwrapped), for the hourglass control
  int hourglass_active;     // this force pass has the step's displacement gradients
  double *volume;           // m / rho
  int moments_current;      // M^-1 holds the current positions
  enum { SCRATCH_EMPTY, SCRATCH_FIRST_PASS, SCRATCH_FORCE_TERMS };
  int scratch_holds;    // what the scratch rows hold now
  bigint last_gradient_step;

  // cracks that cut pairs (sph_crack.h), asked for by fix sph/damage
  int crack_flag;               // cut pairs by damage
  double through_own_cut;       // 1 under cut through: a cracked particle sees past its cut
  int crack_active;             // some particle is damaged: the pair damages are on
  int effective_stress_flag;    // atoms carry their effective stress less d <.>+
  double *crack_cut;            // how much of its pairs a crack through the atom takes
  double **crack_field;         // gradient of the cut (3) and largest neighbouring cut
  double *crack_zone;           // > 0 where a pair of the atom can be cut
  bigint crack_field_step;      // step of the force pass that last computed the field
  std::vector<class FixSPHDamage *> damage_fixes;         // they own each atom's strength
  std::vector<class FixSPHDamage *> fixed_crack_fixes;    // those with split fixed
  enum { COMM_TERMS, COMM_FIRST_PASS, COMM_CRACKS, COMM_CUTS, COMM_DISPLACEMENT };
  int comm_stage;

  // virtual-particle walls
  std::vector<FixSPHWall *> walls;
  int wall_groupbits;
  // the wall pairs of one build of the neighbour list, by groups: group k is the real atom
  // wall_group_atom[k] (local, or a ghost with Newton's third law) with its virtual partners
  // on wall wall_group_wall[k], wall_partners[wall_first[k] .. wall_first[k + 1]).  The
  // passes compute them per group, apart from the soil's pairs, in per-atom sums.
  std::vector<int> wall_group_atom, wall_group_wall, wall_first, wall_partners, wall_count;
  // the count of this pair's inits and setups: a run's setup starts neighbor->ncalls again
  // from 0, so data kept from one neighbour build to the next name their build with it
  bigint list_epoch;
  // the build the wall groups were taken from: the epoch and the walls' count of builds
  std::array<bigint, 2> wall_pairs_build;
  // the build of the list, by the epoch, neighbor->ncalls and the build's step (the /omp
  // variant's deal, which a stale key would only unbalance)
  using NeighborBuild = std::array<bigint, 3>;
  NeighborBuild neighbor_build() const;

  void allocate();
  void setup_kernel();
  void grow_atom_arrays();
  void set_material(int, const SPHSoil::ElasticMaterial &, double, double);
  void write_material(FILE *, int) const;
  void read_material_file(const char *, const char *, SPHSoil::ElasticMaterial &, double &,
                          double &);
  void check_atoms();
  int find_wall(int mask) const;
  void wall_velocity_difference(int, const FixSPHWall *, double *) const;
  void update_wall_pairs();
  int wall_groups() const { return (int) wall_group_atom.size(); }
  void wall_gradient_sums(int, int, double **, double *);
  void run_wall_forces(int, int, double **, void *);
  template <int TALLY> void wall_forces(int, int, double **, void *);
  void scan_cracks();
  void clear_crack_field(int, int, double **);
  void scan_crack_pairs(const int *, int, double **);
  void update_crack_cuts(int, int);
  void set_defaults();
  int any_damage() const;
  const class FixSPHDamage *fixed_crack_owner(int) const;
  int crack_field_current() const;
  // the cut of the crack that pair (i, j) crosses (del = x_j - x_i), in the inner loops
  double pair_crossing(int i, int j, const double *del) const
  {
    return SPHSoil::crossing_cut(crack_field[i], crack_field[i][CRACK_LARGEST], crack_field[j],
                                 crack_field[j][CRACK_LARGEST], del);
  }
  void tally_strain_energy();
  void prepare_force_terms();
  void compute_force_terms(int, int);
  void correct_gradients(int, int);
  void update_displacements();

  // the loops over atoms, and where their sums go: the /omp variant threads them
  virtual void gradient_loops();
  virtual void force_term_loops();
  virtual void correction_loops();
  virtual void crack_scan_loops();
  virtual void tally_pair(void *, int, int, int, int, double, double, double, double, double,
                          double);
  virtual void tally_one(void *, int, double, double, double, double, double, double);
  void run_gradient_pass(const int *, int, double **, double *);
  int first_pass_atoms() const;
  void clear_first_pass(int, int, double **, double *);
  void run_force_pass(const int *, int, double **, void *);
  // CRACK: some particle is damaged and cracks cut pairs (crack_active); HOURGLASS: the
  // hourglass control is on and has this step's displacement gradients (hourglass_active)
  template <int DIM, int NEWTON, int CORRECT, int CRACK, int HOURGLASS>
  void gradient_pass(const int *, int, double **, double *);
  template <int DIM, int NEWTON, int TALLY, int VISCOUS, int STABILISED, int CRACK, int HOURGLASS>
  void force_pass(const int *, int, double **, void *);
};

}    // namespace LAMMPS_NS

#endif
#endif
