// Unit tests of the kernel gradient correction.

#include "sph_correction.h"
#include "sph_kernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace LAMMPS_NS::SPHSoil;

namespace {
struct Neighbour {
  double d[3];    // x_b - x_a
};

// neighbours of a particle on a simple cubic (or square) lattice, cut to a half space
// x >= 0 when surface is true: the particle sits on a free surface
std::vector<Neighbour> lattice(int dim, bool surface)
{
  std::vector<Neighbour> out;
  const int kz = dim == 3 ? 3 : 0;
  for (int i = surface ? 0 : -3; i <= 3; i++)
    for (int j = -3; j <= 3; j++)
      for (int k = -kz; k <= kz; k++)
        if (i || j || k) out.push_back({{double(i), double(j), double(k)}});
  return out;
}

// plain SPH gradient of the linear field v = A x, and the moment matrix
void plain_gradient(int dim, bool surface, const double A[3][3], double L[9], double M[6])
{
  const CubicSplineKernel w(1.3, dim);
  for (int k = 0; k < 9; k++) L[k] = 0.0;
  for (int k = 0; k < 6; k++) M[k] = 0.0;
  for (const auto &n : lattice(dim, surface)) {
    const double r = std::sqrt(n.d[0] * n.d[0] + n.d[1] * n.d[1] + n.d[2] * n.d[2]);
    const double gw = w.gradient_over_r(r);
    const double g[3] = {-gw * n.d[0], -gw * n.d[1], -gw * n.d[2]};    // grad_a W_ab
    double dv[3];
    for (int p = 0; p < 3; p++) dv[p] = A[p][0] * n.d[0] + A[p][1] * n.d[1] + A[p][2] * n.d[2];
    for (int p = 0; p < 3; p++)
      for (int q = 0; q < 3; q++) L[3 * p + q] += dv[p] * g[q];
    const double dd[6] = {n.d[0] * g[0], n.d[1] * g[1], n.d[2] * g[2],
                          n.d[0] * g[1], n.d[0] * g[2], n.d[1] * g[2]};
    for (int k = 0; k < 6; k++) M[k] += dd[k];
  }
}
}    // namespace

TEST(GradientCorrection, ExactForLinearFieldsAtASurface)
{
  const double A[3][3] = {{0.3, -1.2, 0.5}, {0.7, 0.1, -0.4}, {-0.2, 0.9, 0.6}};
  for (int dim = 2; dim <= 3; dim++) {
    double L[9], M[6], Minv[6], corrected[9];
    plain_gradient(dim, true, A, L, M);
    // the plain gradient is visibly wrong on the surface row
    EXPECT_GT(std::fabs(L[0] - A[0][0]), 0.05);
    ASSERT_TRUE(invert_moment(M, dim, Minv));
    multiply_symmetric_right(L, Minv, corrected);
    for (int p = 0; p < dim; p++)
      for (int q = 0; q < dim; q++) EXPECT_NEAR(corrected[3 * p + q], A[p][q], 1e-12);
  }
}

TEST(GradientCorrection, BulkMomentIsNearlyIdentity)
{
  const double A[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  double L[9], M[6];
  plain_gradient(3, false, A, L, M);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(M[k], 1.0, 0.02);
  for (int k = 3; k < 6; k++) EXPECT_NEAR(M[k], 0.0, 1e-14);
}

TEST(GradientCorrection, InverseOfSymmetricMatrix)
{
  const double M[6] = {2.0, 3.0, 4.0, 0.5, -0.3, 0.7};
  double Minv[6], product[9];
  ASSERT_TRUE(invert_moment(M, 3, Minv));
  const double full[9] = {M[XX], M[XY], M[XZ], M[XY], M[YY], M[YZ], M[XZ], M[YZ], M[ZZ]};
  multiply_symmetric_right(full, Minv, product);
  for (int p = 0; p < 3; p++)
    for (int q = 0; q < 3; q++) EXPECT_NEAR(product[3 * p + q], p == q ? 1.0 : 0.0, 1e-14);
}

TEST(GradientCorrection, DegenerateNeighbourhoodKeepsPlainGradient)
{
  // a particle with neighbours along one line only: M has rank 1
  const double line[6] = {0.8, 0.0, 0.0, 0.0, 0.0, 0.0};
  double Minv[6];
  EXPECT_FALSE(invert_moment(line, 3, Minv));
  EXPECT_FALSE(invert_moment(line, 2, Minv));
  for (int k = 0; k < 3; k++) EXPECT_EQ(Minv[k], 1.0);
  for (int k = 3; k < 6; k++) EXPECT_EQ(Minv[k], 0.0);
  const double empty[6] = {0, 0, 0, 0, 0, 0};
  EXPECT_FALSE(invert_moment(empty, 3, Minv));
}

TEST(GradientCorrection, CubeCornerIsStillCorrected)
{
  // neighbours in one octant only: the worst corner of a block, still well conditioned.
  // Corrected, the one-sided sum gives the gradient of a linear field f = g . x exactly:
  // M^-1 sum_b (f_b - f_a) (-grad W) (x_b - x_a)
  const CubicSplineKernel w(1.3, 3);
  const double g[3] = {0.7, -1.3, 2.1};
  double M[6] = {0, 0, 0, 0, 0, 0};
  double plain[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i <= 3; i++)
    for (int j = 0; j <= 3; j++)
      for (int k = 0; k <= 3; k++) {
        if (!(i || j || k)) continue;
        const double d[3] = {double(i), double(j), double(k)};
        const double gw = -w.gradient_over_r(std::sqrt(double(i * i + j * j + k * k)));
        const double dd[6] = {d[0] * d[0], d[1] * d[1], d[2] * d[2], d[0] * d[1], d[0] * d[2], d[1] * d[2]};
        for (int c = 0; c < 6; c++) M[c] += gw * dd[c];
        const double df = g[0] * d[0] + g[1] * d[1] + g[2] * d[2];
        for (int a = 0; a < 3; a++) plain[a] += df * gw * d[a];
      }
  double Minv[6];
  ASSERT_TRUE(invert_moment(M, 3, Minv));
  const double Mfull[3][3] = {{Minv[0], Minv[3], Minv[4]},
                              {Minv[3], Minv[1], Minv[5]},
                              {Minv[4], Minv[5], Minv[2]}};
  for (int a = 0; a < 3; a++) {
    const double grad = Mfull[a][0] * plain[0] + Mfull[a][1] * plain[1] + Mfull[a][2] * plain[2];
    EXPECT_NEAR(grad, g[a], 1e-12 * std::fabs(g[a]));
  }
}
