// Small helpers shared by the unit tests.

#ifndef SPH_SOIL_TEST_HELPERS_H
#define SPH_SOIL_TEST_HELPERS_H

#include "sph_tensor.h"

#include <cmath>

namespace sph_soil_test {

// rotation matrix about a (not normalised) axis by an angle
inline void rotation(const double axis[3], double angle, double R[3][3])
{
  const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  const double x = axis[0] / n, y = axis[1] / n, z = axis[2] / n;
  const double c = std::cos(angle), s = std::sin(angle), C = 1 - c;
  const double M[3][3] = {{c + x * x * C, x * y * C - z * s, x * z * C + y * s},
                          {y * x * C + z * s, c + y * y * C, y * z * C - x * s},
                          {z * x * C - y * s, z * y * C + x * s, c + z * z * C}};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) R[i][j] = M[i][j];
}

// s = R diag(l) R^T
inline void rotated_diagonal(const double l[3], const double R[3][3], double s[6])
{
  LAMMPS_NS::SPHSoil::from_principal(l, R, s);
}

// s = R m R^T, a tensor given by its components in the frame of R's columns, in the lab
inline void turned(const double R[3][3], const double m[3][3], double s[6])
{
  constexpr int row[6] = {0, 1, 2, 0, 0, 1}, col[6] = {0, 1, 2, 1, 2, 2};
  for (int c = 0; c < 6; c++) {
    s[c] = 0.0;
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) s[c] += R[row[c]][a] * m[a][b] * R[col[c]][b];
  }
}

// the same for a symmetric tensor in Voigt order
inline void turned(const double R[3][3], const double voigt[6], double s[6])
{
  double m[3][3];
  LAMMPS_NS::SPHSoil::to_matrix(voigt, m);
  turned(R, m, s);
}

// the velocity gradient of a rigid spin omega about the unit axis n: L = W, W x = omega n x x
inline void spin_gradient(const double n[3], double omega, double L[3][3])
{
  const double w[3] = {omega * n[0], omega * n[1], omega * n[2]};
  const double W[3][3] = {{0, -w[2], w[1]}, {w[2], 0, -w[0]}, {-w[1], w[0], 0}};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) L[i][j] = W[i][j];
}

inline void principal_values(const double s[6], double lambda[3])
{
  double V[3][3];
  LAMMPS_NS::SPHSoil::eigen_decompose(s, lambda, V);
}

}    // namespace sph_soil_test

#endif
