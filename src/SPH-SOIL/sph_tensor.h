/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Symmetric 3x3 tensors stored as six components in LAMMPS's Voigt order
// (xx, yy, zz, xy, xz, yz), and their principal decomposition.

#ifndef LMP_SPH_SOIL_TENSOR_H
#define LMP_SPH_SOIL_TENSOR_H

#include "math_eigen.h"

#include <cmath>

namespace LAMMPS_NS {
namespace SPHSoil {

  enum Voigt { XX = 0, YY = 1, ZZ = 2, XY = 3, XZ = 4, YZ = 5 };

  inline void to_matrix(const double s[6], double m[3][3])
  {
    m[0][0] = s[XX];
    m[1][1] = s[YY];
    m[2][2] = s[ZZ];
    m[0][1] = m[1][0] = s[XY];
    m[0][2] = m[2][0] = s[XZ];
    m[1][2] = m[2][1] = s[YZ];
  }

  inline double trace(const double s[6])
  {
    return s[XX] + s[YY] + s[ZZ];
  }

  // Gershgorin bound: no eigenvalue of s exceeds the value returned.  Lets callers skip a
  // decomposition when the stress cannot hold a principal value above a threshold.
  inline double max_eigenvalue_bound(const double s[6])
  {
    const double axy = std::fabs(s[XY]), axz = std::fabs(s[XZ]), ayz = std::fabs(s[YZ]);
    const double bx = s[XX] + axy + axz;
    const double by = s[YY] + axy + ayz;
    const double bz = s[ZZ] + axz + ayz;
    return bx > by ? (bx > bz ? bx : bz) : (by > bz ? by : bz);
  }

  // Gershgorin bound: no eigenvalue of s lies below the value returned.
  inline double min_eigenvalue_bound(const double s[6])
  {
    const double axy = std::fabs(s[XY]), axz = std::fabs(s[XZ]), ayz = std::fabs(s[YZ]);
    const double bx = s[XX] - axy - axz;
    const double by = s[YY] - axy - ayz;
    const double bz = s[ZZ] - axz - ayz;
    return bx < by ? (bx < bz ? bx : bz) : (by < bz ? by : bz);
  }

  // Principal decomposition s = V diag(lambda) V^T by LAMMPS's Jacobi rotations
  // (math_eigen.h), which keep full relative accuracy for zero, repeated and nearly
  // repeated eigenvalues, where closed-form cubic solutions lose digits.  lambda is sorted
  // in descending order; column i of V (V[k][i]) is the unit eigenvector of lambda[i].
  inline void eigen_decompose(const double s[6], double lambda[3], double V[3][3])
  {
    double a[3][3];
    to_matrix(s, a);
    // a symmetric 3x3 converges in a few sweeps; the result of the last one is kept if not
    MathEigen::jacobi3(a, lambda, V, -1);
  }

  // s = V diag(lambda) V^T
  inline void from_principal(const double lambda[3], const double V[3][3], double s[6])
  {
    constexpr int row[6] = {0, 1, 2, 0, 0, 1};
    constexpr int col[6] = {0, 1, 2, 1, 2, 2};
    for (int c = 0; c < 6; c++) {
      const int i = row[c], j = col[c];
      s[c] = lambda[0] * V[i][0] * V[j][0] + lambda[1] * V[i][1] * V[j][1] +
          lambda[2] * V[i][2] * V[j][2];
    }
  }

  // Unit eigenvector of a simple eigenvalue lambda of s: the rows of s - lambda I span the
  // plane normal to it, so the largest cross product of two rows is parallel to it.
  // Returns false when no pair of rows spans a plane (lambda not simple).
  inline bool simple_eigenvector(const double s[6], double lambda, double v[3])
  {
    const double r0[3] = {s[XX] - lambda, s[XY], s[XZ]};
    const double r1[3] = {s[XY], s[YY] - lambda, s[YZ]};
    const double r2[3] = {s[XZ], s[YZ], s[ZZ] - lambda};
    const double c01[3] = {r0[1] * r1[2] - r0[2] * r1[1], r0[2] * r1[0] - r0[0] * r1[2],
                           r0[0] * r1[1] - r0[1] * r1[0]};
    const double c02[3] = {r0[1] * r2[2] - r0[2] * r2[1], r0[2] * r2[0] - r0[0] * r2[2],
                           r0[0] * r2[1] - r0[1] * r2[0]};
    const double c12[3] = {r1[1] * r2[2] - r1[2] * r2[1], r1[2] * r2[0] - r1[0] * r2[2],
                           r1[0] * r2[1] - r1[1] * r2[0]};
    const double n01 = c01[0] * c01[0] + c01[1] * c01[1] + c01[2] * c01[2];
    const double n02 = c02[0] * c02[0] + c02[1] * c02[1] + c02[2] * c02[2];
    const double n12 = c12[0] * c12[0] + c12[1] * c12[1] + c12[2] * c12[2];
    const double *best = c01;
    double nbest = n01;
    if (n02 > nbest) {
      best = c02;
      nbest = n02;
    }
    if (n12 > nbest) {
      best = c12;
      nbest = n12;
    }
    const double scale = r0[0] * r0[0] + r1[1] * r1[1] + r2[2] * r2[2] +
        2.0 * (s[XY] * s[XY] + s[XZ] * s[XZ] + s[YZ] * s[YZ]);
    if (!(nbest > 1e-20 * scale * scale)) return false;
    const double inv = 1.0 / std::sqrt(nbest);
    for (int k = 0; k < 3; k++) v[k] = best[k] * inv;
    return true;
  }

  // Largest principal value of s in closed form (Smith 1961): accurate to a few ulps of
  // the tensor's size, which is what a threshold on it needs.
  inline double largest_principal(const double s[6])
  {
    const double mean = trace(s) / 3.0;
    const double b[6] = {s[XX] - mean, s[YY] - mean, s[ZZ] - mean, s[XY], s[XZ], s[YZ]};
    const double p2 = (b[XX] * b[XX] + b[YY] * b[YY] + b[ZZ] * b[ZZ] +
                       2.0 * (b[XY] * b[XY] + b[XZ] * b[XZ] + b[YZ] * b[YZ])) /
        6.0;
    if (!(p2 > 0.0)) return mean;
    const double p = std::sqrt(p2);
    const double det = b[XX] * (b[YY] * b[ZZ] - b[YZ] * b[YZ]) -
        b[XY] * (b[XY] * b[ZZ] - b[YZ] * b[XZ]) + b[XZ] * (b[XY] * b[YZ] - b[YY] * b[XZ]);
    double q = 0.5 * det / (p2 * p);
    q = q > 1.0 ? 1.0 : (q < -1.0 ? -1.0 : q);
    return mean + 2.0 * p * std::cos(std::acos(q) / 3.0);
  }

  // The in-plane (xy) principal values of s, largest first: a 2D section's stresses
  inline void principal_in_plane(const double s[6], double &largest, double &smallest)
  {
    const double mean = 0.5 * (s[XX] + s[YY]);
    const double radius = std::hypot(0.5 * (s[XX] - s[YY]), s[XY]);
    largest = mean + radius;
    smallest = mean - radius;
  }

  // Positive part of the in-plane block of s (xx, yy, xy); the other components of out are
  // zero.  Returns false when the block has no positive principal value.
  inline bool positive_part_in_plane(const double s[6], double out[6])
  {
    for (int c = 0; c < 6; c++) out[c] = 0.0;
    double s1, s2;
    principal_in_plane(s, s1, s2);
    if (s1 <= 0.0) return false;
    if (s2 >= 0.0) {
      out[XX] = s[XX];
      out[YY] = s[YY];
      out[XY] = s[XY];
      return true;
    }
    // only s1 > 0: s1 n n^T with n its unit eigenvector, n n^T = (s - s2 I) / (s1 - s2)
    const double scale = s1 / (s1 - s2);
    out[XX] = scale * (s[XX] - s2);
    out[YY] = scale * (s[YY] - s2);
    out[XY] = scale * s[XY];
    return true;
  }

  // Positive part of s: sum of lambda_i v_i v_i^T over the positive eigenvalues.  Fast: no
  // decomposition when Gershgorin bounds settle the signs, closed-form eigenvalues (Smith
  // 1961) and a single eigenvector otherwise, with Jacobi only for degenerate cases.  The
  // closed form loses half the digits of an eigenvalue next to a repeated pair; the
  // Rayleigh quotient of the eigenvector gives them back.
  // Returns false when s has no positive eigenvalue (out is zero).
  inline bool positive_part(const double s[6], double out[6])
  {
    if (max_eigenvalue_bound(s) <= 0.0) {
      for (int c = 0; c < 6; c++) out[c] = 0.0;
      return false;
    }
    if (min_eigenvalue_bound(s) >= 0.0) {
      for (int c = 0; c < 6; c++) out[c] = s[c];
      return true;
    }
    const double mean = trace(s) / 3.0;
    const double b[6] = {s[XX] - mean, s[YY] - mean, s[ZZ] - mean, s[XY], s[XZ], s[YZ]};
    const double p2 = (b[XX] * b[XX] + b[YY] * b[YY] + b[ZZ] * b[ZZ] +
                       2.0 * (b[XY] * b[XY] + b[XZ] * b[XZ] + b[YZ] * b[YZ])) /
        6.0;
    const double p = std::sqrt(p2);    // > 0: a multiple of I is settled by the bounds
    const double det = b[XX] * (b[YY] * b[ZZ] - b[YZ] * b[YZ]) -
        b[XY] * (b[XY] * b[ZZ] - b[YZ] * b[XZ]) + b[XZ] * (b[XY] * b[YZ] - b[YY] * b[XZ]);
    double q = 0.5 * det / (p2 * p);
    q = q > 1.0 ? 1.0 : (q < -1.0 ? -1.0 : q);
    constexpr double third_turn = 2.0943951023931954923;    // 2 pi / 3
    const double phi = std::acos(q) / 3.0;
    const double largest = mean + 2.0 * p * std::cos(phi);
    const double smallest = mean + 2.0 * p * std::cos(phi + third_turn);
    const double middle = 3.0 * mean - largest - smallest;

    double v[3];
    if (smallest >= 0.0) {
      for (int c = 0; c < 6; c++) out[c] = s[c];
      return true;
    }
    if (largest <= 0.0) {
      for (int c = 0; c < 6; c++) out[c] = 0.0;
      return false;
    }
    // exactly one eigenvalue has a sign of its own: use its eigenvector
    const bool one_positive = middle <= 0.0;
    const double lone = one_positive ? largest : smallest;
    if (!simple_eigenvector(s, lone, v)) {
      double lambda[3], V[3][3];
      eigen_decompose(s, lambda, V);
      for (int i = 0; i < 3; i++) lambda[i] = lambda[i] > 0.0 ? lambda[i] : 0.0;
      from_principal(lambda, V, out);
      return true;
    }
    const double outer[6] = {v[0] * v[0], v[1] * v[1], v[2] * v[2],
                             v[0] * v[1], v[0] * v[2], v[1] * v[2]};
    const double refined = s[XX] * outer[XX] + s[YY] * outer[YY] + s[ZZ] * outer[ZZ] +
        2.0 * (s[XY] * outer[XY] + s[XZ] * outer[XZ] + s[YZ] * outer[YZ]);
    if (one_positive)
      for (int c = 0; c < 6; c++) out[c] = refined * outer[c];
    else
      for (int c = 0; c < 6; c++) out[c] = s[c] - refined * outer[c];
    return true;
  }

}    // namespace SPHSoil
}    // namespace LAMMPS_NS

#endif
