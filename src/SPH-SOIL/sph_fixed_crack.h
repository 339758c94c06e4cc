/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Fixed orthogonal cracks (a smeared crack model after Rots 1988): the crack band's damage
// acts across the planes of a frame fixed at a particle's first crack, the principal axes
// of its effective stress then.  Across each plane of the frame the normal tension is
// degraded by that plane's own damage, which the normal stress across it drives, so that a
// second and a third crack can open across the other planes.  The shear on the frame's
// planes is kept where they are closed, and kept by the retention factor beta where one of
// them is open.  The rotating split of sph_damage.h takes the tensile principal part off
// whatever its direction, and with it the shear that a stress with a tensile principal
// value holds: a row of particles cracked across by a tension along it then lets go of the
// shear across the rows above and below as well, as a crack along it would.
//
// A particle's crack state, per atom: the frame's first two normals (n3 = n1 x n2) and the
// damage across each of the three planes.  In 2D the frame's first two normals lie in the
// plane and only they crack (a section represents cracks across its plane).

#ifndef LMP_SPH_SOIL_FIXED_CRACK_H
#define LMP_SPH_SOIL_FIXED_CRACK_H

#include "sph_damage.h"
#include "sph_tensor.h"

#include <cmath>

namespace LAMMPS_NS {
namespace SPHSoil {

  enum CrackFrameLayout { NORMAL1 = 0, NORMAL2 = 3, PLANE_DAMAGE = 6, CRACK_FRAME_SIZE = 9 };

  // whether the frame has been fixed: a particle fixes it at its first crack
  inline bool frame_fixed(const double frame[])
  {
    return frame[PLANE_DAMAGE] > 0.0 || frame[PLANE_DAMAGE + 1] > 0.0 ||
        frame[PLANE_DAMAGE + 2] > 0.0;
  }

  // the damage a particle reports: that of its most damaged plane
  inline double largest_plane_damage(const double frame[])
  {
    const double *d = frame + PLANE_DAMAGE;
    return d[0] > d[1] ? (d[0] > d[2] ? d[0] : d[2]) : (d[1] > d[2] ? d[1] : d[2]);
  }

  // rows n[k] are the frame's unit normals, n3 = n1 x n2
  inline void frame_normals(const double frame[], double n[3][3])
  {
    const double *a = frame + NORMAL1, *b = frame + NORMAL2;
    for (int k = 0; k < 3; k++) {
      n[0][k] = a[k];
      n[1][k] = b[k];
    }
    n[2][0] = a[1] * b[2] - a[2] * b[1];
    n[2][1] = a[2] * b[0] - a[0] * b[2];
    n[2][2] = a[0] * b[1] - a[1] * b[0];
  }

  // a . s . b
  inline double frame_component(const double s[6], const double a[3], const double b[3])
  {
    return a[0] * (s[XX] * b[0] + s[XY] * b[1] + s[XZ] * b[2]) +
        a[1] * (s[XY] * b[0] + s[YY] * b[1] + s[YZ] * b[2]) +
        a[2] * (s[XZ] * b[0] + s[YZ] * b[1] + s[ZZ] * b[2]);
  }

  // The frame of a first crack: the principal axes of the effective stress, the largest
  // first; in 2D those of the in-plane block, n3 along z.  The damages start at zero.
  template <int DIM> inline void fix_crack_frame(const double effective[6], double frame[])
  {
    double *a = frame + NORMAL1, *b = frame + NORMAL2;
    if (DIM == 2) {
      const double theta = 0.5 * std::atan2(effective[XY], 0.5 * (effective[XX] - effective[YY]));
      const double c = std::cos(theta), s = std::sin(theta);
      a[0] = c, a[1] = s, a[2] = 0.0;
      b[0] = -s, b[1] = c, b[2] = 0.0;
    } else {
      double lambda[3], V[3][3];
      eigen_decompose(effective, lambda, V);
      for (int k = 0; k < 3; k++) {
        a[k] = V[k][0];
        b[k] = V[k][1];
      }
    }
    for (int k = 0; k < 3; k++) frame[PLANE_DAMAGE + k] = 0.0;
  }

  // The stress a particle carries: in the frame, each open plane's normal stress times
  // 1 - d of its plane; the shear between two planes times 1 - (1 - beta) d of the more
  // damaged open one of the two (a closed plane carries shear in full); compression across
  // a plane in full.
  template <int DIM>
  inline void degrade_fixed_cracks(const double effective[6], const double frame[],
                                   double retention, double nominal[6])
  {
    for (int c = 0; c < 6; c++) nominal[c] = effective[c];
    if (!frame_fixed(frame)) return;
    double n[3][3], local[3][3];
    frame_normals(frame, n);
    for (int a = 0; a < 3; a++)
      for (int b = a; b < 3; b++)
        local[a][b] = local[b][a] = frame_component(effective, n[a], n[b]);
    double open[3];
    for (int k = 0; k < 3; k++)
      open[k] = k < DIM && local[k][k] > 0.0 ? frame[PLANE_DAMAGE + k] : 0.0;
    for (int k = 0; k < 3; k++) local[k][k] *= 1.0 - open[k];
    for (int a = 0; a < 3; a++)
      for (int b = a + 1; b < 3; b++) {
        const double loss = open[a] > open[b] ? open[a] : open[b];
        local[a][b] = local[b][a] = local[a][b] * (1.0 - (1.0 - retention) * loss);
      }
    // back to the lab frame: sum over a, b of local[a][b] n[a] n[b]^T
    constexpr int row[6] = {0, 1, 2, 0, 0, 1};
    constexpr int col[6] = {0, 1, 2, 1, 2, 2};
    for (int c = 0; c < 6; c++) {
      double sum = 0.0;
      for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) sum += local[a][b] * n[a][row[c]] * n[b][col[c]];
      nominal[c] = sum;
    }
  }

  // one step of softening of all the planes: the largest damage reached, and whether any
  // plane still cracks (its damage more than one step's growth behind its target)
  struct FixedCrackStep {
    double damage;
    bool cracking;
  };

  // After the effective stress was advanced: an intact particle cracks as under the
  // rotating split, on its largest principal stress, and fixes its frame there; from then
  // on each plane softens on the normal stress across it.
  template <int DIM>
  inline FixedCrackStep soften_fixed_cracks(const CrackBand &band, const double effective[6],
                                            double frame[], double max_increment)
  {
    if (!frame_fixed(frame)) {
      if (!(soften_step<DIM>(band, effective, 0.0, max_increment).damage > 0.0))
        return {0.0, false};
      fix_crack_frame<DIM>(effective, frame);
    }
    double n[3][3];
    frame_normals(frame, n);
    bool cracking = false;
    for (int k = 0; k < DIM; k++) {
      double &d = frame[PLANE_DAMAGE + k];
      const SofteningStep step =
          soften_on(band, frame_component(effective, n[k], n[k]), d, max_increment);
      if (still_cracking(step.target, step.damage, max_increment)) cracking = true;
      d = step.damage;
    }
    // the two principal solvers may part in round-off at the strength: a frame whose planes
    // all stayed intact is no frame
    if (!frame_fixed(frame))
      for (int k = 0; k < CRACK_FRAME_SIZE; k++) frame[k] = 0.0;
    return {largest_plane_damage(frame), cracking};
  }

  // Whether a particle still cracks: the damage of one of its planes more than one step's
  // growth behind what the plane's normal stress calls for (an intact particle: its largest
  // principal stress), without advancing anything.
  template <int DIM>
  inline bool fixed_cracks_lag(const CrackBand &band, const double effective[6],
                               const double frame[], double max_increment)
  {
    if (!frame_fixed(frame)) {
      const SofteningStep first = soften_step<DIM>(band, effective, 0.0, HUGE_VAL);
      return still_cracking(first.target, 0.0, max_increment);
    }
    double n[3][3];
    frame_normals(frame, n);
    for (int k = 0; k < DIM; k++) {
      const double d = frame[PLANE_DAMAGE + k];
      const SofteningStep step =
          soften_on(band, frame_component(effective, n[k], n[k]), d, HUGE_VAL);
      if (still_cracking(step.target, d, max_increment)) return true;
    }
    return false;
  }

}    // namespace SPHSoil
}    // namespace LAMMPS_NS

#endif
