/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Cracks that cut SPH interactions.  Damage is a per-particle field, but the kernel reaches
// two spacings: two intact particles on either side of a cracked layer still interact
// straight across it, and an intact particle keeps pulling on a cracked neighbour, so that a
// cracked plane carries about half the traction of an intact one.
//
// Each particle gets a cut c in [0, 1]: under the crack band model c = xi * open, with
// xi = 1 - (1 - d) sigma_1 / sigma_t the share of its strength the softening has taken and
// open = sigma_1 / sigma_t (at most 1), sigma_1 the largest principal effective stress;
// under the paper's rule c = d, a failed particle being a crack.
//
// Under fix sph/damage's cut through (the crack band's default) particle a sees its
// neighbour b with the weight w_ab = 1 - (1 - c_a) max(c_b, X_ab), where the crossing X_ab
// is the cut of a crack between them: both particles see the cut rise towards the other
// along the gradient g_a = sum_b V_b (c_b - c_a) grad_a W_ab, and it carries the smaller of
// the two particles' largest neighbouring cut.  The first pass (velocity gradient, density
// rate, moment matrix) and the force pass use the same weights, so the forces stay
// conservative: an intact particle next to an open crack interacts with its own side only,
// both passes alike, while a cracked particle sees past its own cut, keeps both faces and
// its cracked neighbours in view and softens to the end.  Under cut yes,
// w_ab = 1 - max(c_b, X_ab): a crack that runs between two cracked particles is then seen
// by neither, their strain stops following the opening, and they can stall with part of
// their strength left (doc/fracture.md).

#ifndef LMP_SPH_SOIL_CRACK_H
#define LMP_SPH_SOIL_CRACK_H

namespace LAMMPS_NS {
namespace SPHSoil {

  // the cut gradient must point within 60 degrees of the partner: a pair parallel to a
  // crack face (90 degrees) is never cut, the diagonal pairs that straddle a cracked layer
  // of a lattice (27 and 35 degrees) are
  constexpr double CROSSING_COSINE = 0.5;

  // The cut of a crack band particle: damage d, largest principal effective stress
  // sigma_1, strength sigma_t.  xi = 1 - (1 - d) sigma_1 / sigma_t is the share of its
  // strength the softening has taken (0 at the peak, 1 once the crack carries nothing), and
  // open = sigma_1 / sigma_t (at most 1) tells a crack that closes: once its effective
  // stress is no longer tensile it cuts nothing and carries compression again.
  inline double crack_band_cut(double damage, double largest, double strength)
  {
    if (!(damage > 0.0) || !(largest > 0.0)) return 0.0;
    const double open = largest > strength ? 1.0 : largest / strength;
    const double softened = 1.0 - (1.0 - damage) * largest / strength;
    return (softened < 0.0 ? 0.0 : (softened > 1.0 ? 1.0 : softened)) * open;
  }

  // The cut of the crack that pair (a, b) crosses, 0 if none.  ga, gb: gradients of the cut;
  // ma, mb: the largest cut among each particle's neighbours; del = x_b - x_a.
  inline double crossing_cut(const double ga[3], double ma, const double gb[3], double mb,
                             const double del[3])
  {
    // branch-free, so that it runs in the SIMD lanes of the force pass: & rather than &&,
    // since a comparison evaluated under a condition could trap (-ftrapping-math), which
    // keeps the loop from being if-converted
    const double along_a = ga[0] * del[0] + ga[1] * del[1] + ga[2] * del[2];
    const double along_b = gb[0] * del[0] + gb[1] * del[1] + gb[2] * del[2];
    const double del_sq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
    const double ga_sq = ga[0] * ga[0] + ga[1] * ga[1] + ga[2] * ga[2];
    const double gb_sq = gb[0] * gb[0] + gb[1] * gb[1] + gb[2] * gb[2];
    constexpr double cos_sq = CROSSING_COSINE * CROSSING_COSINE;
    const bool towards = (along_a > 0.0) & (along_b < 0.0);
    const bool aligned = !(along_a * along_a < cos_sq * ga_sq * del_sq) &
        !(along_b * along_b < cos_sq * gb_sq * del_sq);
    return towards & aligned ? (ma < mb ? ma : mb) : 0.0;
  }

  // w_ab: the weight with which particle a sees b, of cut cut_other, across a crossing
  // cut crossing; seen_past is the share of its own cut a sees past (c_a under cut through,
  // 0 otherwise)
  inline double pair_weight(double seen_past, double cut_other, double crossing)
  {
    const double blocked = cut_other > crossing ? cut_other : crossing;
    return 1.0 - (1.0 - seen_past) * blocked;
  }

  inline double max3(double a, double b, double c)
  {
    const double ab = a > b ? a : b;
    return ab > c ? ab : c;
  }

}    // namespace SPHSoil
}    // namespace LAMMPS_NS

#endif
