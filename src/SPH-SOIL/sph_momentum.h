/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// The momentum equation (4) as pair terms: per particle, once a step, the terms
//   P_a = (sigma_a / rho_a^2) M_a^-1       (M = I without the kernel gradient correction)
//   R_a = Gray's artificial stress, -eps <sigma_a>+ / rho_a^2
// of the stress sigma_a the particle carries, and per pair the tensor T_ab of
//   m_a dv_a/dt = sum_b m_a m_b T_ab . grad_a W_ab,
//   T_ab = w_ab P_a + w_ba P_b - Pi_ab I + w f_ab^n (R_a + R_b),
// where w_ab = 1 for an intact pair and, across a crack, the weight by which particle a sees
// b (sph_crack.h); the first pass weighs its sums by the same w_ab, so the pair forces stay
// conservative and do the work sigma_a : L_a of each particle.  One function serves a pair
// of particles, a particle and a virtual wall particle (which mirrors it), and a cracked
// pair, so the physics is written once.

#ifndef LMP_SPH_SOIL_MOMENTUM_H
#define LMP_SPH_SOIL_MOMENTUM_H

#include "sph_correction.h"
#include "sph_damage.h"
#include "sph_stabilisation.h"
#include "sph_tensor.h"

namespace LAMMPS_NS {
namespace SPHSoil {

  // layout of a particle's force terms: P (general 3x3, row-major), R (Voigt)
  constexpr int PTERM = 0, RTERM = 9, NTERMS = 15;

  // The terms of one particle.  sigma: its stress, or with split its effective stress, of
  // which it carries sigma - d <sigma>+ (sph_damage.h; one principal decomposition serves
  // the split and R).  inverse_moment: M^-1 (Voigt), or nullptr for M = I; epsilon: Gray's
  // coefficient, 0 for no artificial stress.
  template <int DIM>
  inline void force_terms(const double sigma[6], double damage, bool split, double rho,
                          const double *inverse_moment, double epsilon, double terms[])
  {
    double carried[6], tensile[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    for (int c = 0; c < 6; c++) carried[c] = sigma[c];
    const bool degrade = split && damage > 0.0;
    if (degrade || epsilon > 0.0) tensile_part<DIM>(sigma, tensile);
    if (degrade)
      for (int c = 0; c < 6; c++) carried[c] -= damage * tensile[c];

    const double inv_rho_sq = 1.0 / (rho * rho);
    const double scaled[9] = {
        carried[XX] * inv_rho_sq, carried[XY] * inv_rho_sq, carried[XZ] * inv_rho_sq,
        carried[XY] * inv_rho_sq, carried[YY] * inv_rho_sq, carried[YZ] * inv_rho_sq,
        carried[XZ] * inv_rho_sq, carried[YZ] * inv_rho_sq, carried[ZZ] * inv_rho_sq};
    if (inverse_moment)
      multiply_symmetric_right(scaled, inverse_moment, terms + PTERM);
    else
      for (int k = 0; k < 9; k++) terms[PTERM + k] = scaled[k];

    // the artificial stress of the carried tension
    const double carried_share = degrade ? 1.0 - damage : 1.0;
    artificial_stress_of_tensile(tensile, carried_share * inv_rho_sq, epsilon, terms + RTERM);
  }

  // T_ab for the DIM x DIM block.  viscous: Pi_ab (0 for none); stress_factor: f_ab^n less
  // the lattice offset (ignored unless STABILISED); share_a, share_b: w_ab and w_ba, and
  // stabilised the weight of the artificial stress (ignored unless CRACKED).
  template <int DIM, int STABILISED, int CRACKED>
  inline void momentum_pair_tensor(const double *terms_a, const double *terms_b, double viscous,
                                   double stress_factor, double share_a, double share_b,
                                   double stabilised, double t[3][3])
  {
    for (int a = 0; a < DIM; a++)
      for (int b = 0; b < DIM; b++) {
        const int k = PTERM + 3 * a + b;
        t[a][b] = CRACKED ? share_a * terms_a[k] + share_b * terms_b[k] : terms_a[k] + terms_b[k];
      }
    for (int c = 0; c < DIM; c++) t[c][c] -= viscous;
    if (STABILISED) {
      const double fn = CRACKED ? stabilised * stress_factor : stress_factor;
      const double *Ra = terms_a + RTERM, *Rb = terms_b + RTERM;
      const double rs[6] = {Ra[0] + Rb[0], Ra[1] + Rb[1], Ra[2] + Rb[2],
                            Ra[3] + Rb[3], Ra[4] + Rb[4], Ra[5] + Rb[5]};
      t[0][0] += fn * rs[XX];
      t[1][1] += fn * rs[YY];
      t[0][1] += fn * rs[XY];
      t[1][0] += fn * rs[XY];
      if (DIM == 3) {
        t[2][2] += fn * rs[ZZ];
        t[0][2] += fn * rs[XZ];
        t[2][0] += fn * rs[XZ];
        t[1][2] += fn * rs[YZ];
        t[2][1] += fn * rs[YZ];
      }
    }
  }

  // The pairs of a particle with virtual particles that mirror its terms (terms_b = terms_a,
  // an intact pair): T_ab = T0 - Pi_ab I + f_ab TR is linear in Pi_ab and f_ab, so that
  //   sum_b m_b T_ab . g_ab = T0 . A - B + TR . C,
  //   A = sum_b m_b g_ab,  B = sum_b m_b Pi_ab g_ab,  C = sum_b m_b f_ab g_ab,
  // with g_ab = grad_a W_ab: three sums per particle in place of a tensor per pair.  T0 and
  // T0 + TR are those of momentum_pair_tensor, so the physics stays written once there.
  inline void mirrored_pair_sum(const double *terms, const double sum_a[3], const double sum_b[3],
                                const double sum_c[3], double out[3])
  {
    double t0[3][3], t0_plus_tr[3][3];
    momentum_pair_tensor<3, 0, 0>(terms, terms, 0.0, 0.0, 1.0, 1.0, 1.0, t0);
    momentum_pair_tensor<3, 1, 0>(terms, terms, 0.0, 1.0, 1.0, 1.0, 1.0, t0_plus_tr);
    // T0 . A + TR . C = T0 . (A - C) + (T0 + TR) . C
    const double rest[3] = {sum_a[0] - sum_c[0], sum_a[1] - sum_c[1], sum_a[2] - sum_c[2]};
    for (int p = 0; p < 3; p++)
      out[p] = t0[p][0] * rest[0] + t0[p][1] * rest[1] + t0[p][2] * rest[2] +
          t0_plus_tr[p][0] * sum_c[0] + t0_plus_tr[p][1] * sum_c[1] + t0_plus_tr[p][2] * sum_c[2] -
          sum_b[p];
  }

}    // namespace SPHSoil
}    // namespace LAMMPS_NS

#endif
