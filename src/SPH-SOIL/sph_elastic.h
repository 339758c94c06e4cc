/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Linear elastic material and the stress update of the paper's eq. (10): Hooke's law in
// rate form with the Jaumann rate, scaled by (1 - d).

#ifndef LMP_SPH_SOIL_ELASTIC_H
#define LMP_SPH_SOIL_ELASTIC_H

#include "sph_tensor.h"

#include <cmath>
#include <cstring>

namespace LAMMPS_NS {
namespace SPHSoil {

  struct ElasticMaterial {
    double youngs_modulus = 0.0;
    double poisson_ratio = 0.0;
    double reference_density = 0.0;

    double bulk_modulus() const { return youngs_modulus / (3.0 * (1.0 - 2.0 * poisson_ratio)); }
    double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
    // K + 4G/3: the modulus of a laterally confined (P) wave
    double p_wave_modulus() const { return bulk_modulus() + 4.0 / 3.0 * shear_modulus(); }
    double sound_speed() const { return std::sqrt(p_wave_modulus() / reference_density); }
  };

  // The rotation of one step of spin W = (L - L^T) / 2: the Hughes-Winget (Cayley) rotation
  // Q = (I - dt W/2)^-1 (I + dt W/2), which is exactly orthogonal, so that a rigid spin of any
  // size and any number of steps leaves the principal stresses untouched, where a forward
  // Euler step of the rotation terms would inflate them by (1 + (2 w dt)^2)^(1/2) per step.
  // To first order in dt it is the Jaumann rate's rotation.  A vector that turns with the
  // material, as a crack's normal, goes to Q n over the step, a stress to Q sigma Q^T.
  inline void spin_rotation(const double L[3][3], double dt, double Q[3][3])
  {
    // half-step spin A = dt W / 2 and its axial vector a (A x = a cross x)
    const double ax = 0.25 * dt * (L[2][1] - L[1][2]);
    const double ay = 0.25 * dt * (L[0][2] - L[2][0]);
    const double az = 0.25 * dt * (L[1][0] - L[0][1]);
    const double A[3][3] = {{0.0, -az, ay}, {az, 0.0, -ax}, {-ay, ax, 0.0}};
    // Cayley transform in closed form: Q = I + 2 (A + A^2) / (1 + |a|^2)
    const double a2 = ax * ax + ay * ay + az * az;
    const double f = 2.0 / (1.0 + a2);
    const double aa[3] = {ax, ay, az};
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) {
        const double A2ij = aa[i] * aa[j] - (i == j ? a2 : 0.0);
        Q[i][j] = (i == j ? 1.0 : 0.0) + f * (A[i][j] + A2ij);
      }
  }

  // One explicit step of d(sigma)/dt = (1 - d) (2G e' + K tr(D) I + sigma W^T + W sigma).
  // L[a][b] = dv_a/dx_b; D and W are its symmetric and skew parts; the rotation terms are
  // integrated with spin_rotation.  In 2D the z row and column of L are zero: plane strain.
  inline void jaumann_hooke_update(const double L[3][3], double dt, double bulk, double shear,
                                   double intact_fraction, double sigma[6])
  {
    if (intact_fraction <= 0.0) return;    // fully damaged: eq. (10) freezes the stress

    double Q[3][3];
    spin_rotation(L, dt, Q);
    double s[3][3], qs[3][3];
    to_matrix(sigma, s);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        qs[i][j] = Q[i][0] * s[0][j] + Q[i][1] * s[1][j] + Q[i][2] * s[2][j];
    constexpr int row[6] = {0, 1, 2, 0, 0, 1};
    constexpr int col[6] = {0, 1, 2, 1, 2, 2};
    double rotated[6];
    for (int c = 0; c < 6; c++) {
      const int i = row[c], j = col[c];
      rotated[c] = qs[i][0] * Q[j][0] + qs[i][1] * Q[j][1] + qs[i][2] * Q[j][2];
    }

    const double tr = L[0][0] + L[1][1] + L[2][2];
    const double volumetric = (bulk - 2.0 / 3.0 * shear) * tr * dt;
    const double two_g_dt = 2.0 * shear * dt;
    const double strain_increment[6] = {
        two_g_dt * L[0][0] + volumetric,  two_g_dt * L[1][1] + volumetric,
        two_g_dt * L[2][2] + volumetric,  shear * dt * (L[0][1] + L[1][0]),
        shear * dt * (L[0][2] + L[2][0]), shear * dt * (L[1][2] + L[2][1])};
    for (int c = 0; c < 6; c++)
      sigma[c] += intact_fraction * (rotated[c] - sigma[c] + strain_increment[c]);
  }

  // Half the work of stress sigma on the elastic strain of stress strain_of, C^-1 strain_of:
  // p_a p_b / (2K) + s_a:s_b / (4G), p the mean stresses and s the deviators.  With the
  // stress a damaged particle carries and its effective stress (sigma_eff = C eps), the
  // energy it gives back unloading at its present damage: (1 - d) E eps^2 / 2 in uniaxial
  // tension, where the energy of the carried stress alone, (1 - d)^2 E eps^2 / 2, misses a
  // share d.
  inline double stress_work_density(const double sigma[6], const double strain_of[6], double bulk,
                                    double shear)
  {
    const double pa = trace(sigma) / 3.0, pb = trace(strain_of) / 3.0;
    double dev = 0.0;
    for (int c = 0; c < 3; c++) dev += (sigma[c] - pa) * (strain_of[c] - pb);
    for (int c = 3; c < 6; c++) dev += 2.0 * sigma[c] * strain_of[c];
    return 0.5 * pa * pb / bulk + 0.25 * dev / shear;
  }

  // Energy per unit volume of an elastic stress state: p^2 / (2K) + s:s / (4G).
  inline double strain_energy_density(const double sigma[6], double bulk, double shear)
  {
    return stress_work_density(sigma, sigma, bulk, shear);
  }

  // Shrinkage loading (paper section 3).  A linear shrinkage increment d(eps_s) adds an
  // isotropic tensile stress increment: modulus * d(eps_s) on the diagonal, where the
  // modulus is E in the paper's rule and 3K for an eigenstrain -d(eps_s) I.
  enum class ShrinkageRule { PAPER, EIGENSTRAIN };

  // the rule an input names ('paper' or 'eigenstrain'); false for any other name
  inline bool shrinkage_rule_named(const char *name, ShrinkageRule &rule)
  {
    if (std::strcmp(name, "paper") == 0)
      rule = ShrinkageRule::PAPER;
    else if (std::strcmp(name, "eigenstrain") == 0)
      rule = ShrinkageRule::EIGENSTRAIN;
    else
      return false;
    return true;
  }

  inline const char *shrinkage_rule_name(ShrinkageRule rule)
  {
    return rule == ShrinkageRule::PAPER ? "paper" : "eigenstrain";
  }

  inline double shrinkage_modulus(ShrinkageRule rule, const ElasticMaterial &m)
  {
    return rule == ShrinkageRule::PAPER ? m.youngs_modulus : 3.0 * m.bulk_modulus();
  }

  inline void add_shrinkage(double modulus, double strain_increment, double intact_fraction,
                            double sigma[6])
  {
    const double ds = intact_fraction * modulus * strain_increment;
    sigma[XX] += ds;
    sigma[YY] += ds;
    sigma[ZZ] += ds;
  }

}    // namespace SPHSoil
}    // namespace LAMMPS_NS

#endif
