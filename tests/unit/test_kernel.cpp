// Unit tests of the cubic spline kernel against its analytic properties.

#include "sph_kernel.h"

#include <gtest/gtest.h>

#include <cmath>

using LAMMPS_NS::SPHSoil::CubicSplineKernel;

namespace {
constexpr double pi = 3.14159265358979323846;

// integral of W over all space: int_0^2h W(r) * surface(r) dr, composite Simpson
double integrate_radially(const CubicSplineKernel &w, int dim)
{
  const int n = 20000;
  const double b = w.support(), dr = b / n;
  double sum = 0.0;
  for (int i = 0; i <= n; i++) {
    const double r = i * dr;
    double surface = 2.0;    // 1D: both sides
    if (dim == 2) surface = 2.0 * pi * r;
    if (dim == 3) surface = 4.0 * pi * r * r;
    const double weight = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += weight * w.value(r) * surface;
  }
  return sum * dr / 3.0;
}
}    // namespace

TEST(CubicSplineKernel, ValueAtOriginForUnitSmoothingLength)
{
  EXPECT_NEAR(CubicSplineKernel(1.0, 1).value(0.0), 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(CubicSplineKernel(1.0, 2).value(0.0), 10.0 / (7.0 * pi), 1e-15);
  EXPECT_NEAR(CubicSplineKernel(1.0, 3).value(0.0), 1.0 / pi, 1e-15);
}

TEST(CubicSplineKernel, ScalesAsInverseSmoothingLengthToTheDimension)
{
  for (int dim = 1; dim <= 3; dim++) {
    const double h = 0.013;
    EXPECT_NEAR(CubicSplineKernel(h, dim).value(0.7 * h) * std::pow(h, dim),
                CubicSplineKernel(1.0, dim).value(0.7), 1e-12);
  }
}

TEST(CubicSplineKernel, IntegratesToOne)
{
  for (int dim = 1; dim <= 3; dim++)
    for (double h : {1.0, 2.6e-3}) EXPECT_NEAR(integrate_radially(CubicSplineKernel(h, dim), dim), 1.0, 1e-10);
}

TEST(CubicSplineKernel, LatticeSumIsCloseToOne)
{
  // sum_b W(x_b) dx^3 over a simple cubic lattice: the discrete partition of unity holds
  // to a few 1e-3 for h = 1.2 to 1.5 dx (0.9973 at the package's default h = 1.3 dx)
  const double dx = 1.0;
  for (double h : {1.2, 1.3, 1.5}) {
    const CubicSplineKernel w(h * dx, 3);
    double sum = 0.0;
    for (int i = -3; i <= 3; i++)
      for (int j = -3; j <= 3; j++)
        for (int k = -3; k <= 3; k++) sum += w.value(dx * std::sqrt(double(i * i + j * j + k * k)));
    EXPECT_NEAR(sum, 1.0, 3e-3);
  }
}

TEST(CubicSplineKernel, VanishesAtAndBeyondSupport)
{
  const CubicSplineKernel w(0.5, 3);
  EXPECT_EQ(w.value(1.0), 0.0);
  EXPECT_EQ(w.value(1.7), 0.0);
  EXPECT_EQ(w.gradient_over_r(1.0), 0.0);
  EXPECT_EQ(w.gradient_over_r(5.0), 0.0);
}

TEST(CubicSplineKernel, ContinuousWithContinuousDerivativeAtShellBoundary)
{
  const CubicSplineKernel w(1.0, 3);
  const double e = 1e-9;
  EXPECT_NEAR(w.value(1.0 - e), w.value(1.0 + e), 1e-8);
  EXPECT_NEAR(w.derivative(1.0 - e), w.derivative(1.0 + e), 1e-8);
  EXPECT_NEAR(w.value(1.0), 0.25 / pi, 1e-15);
}

TEST(CubicSplineKernel, DerivativeMatchesFiniteDifference)
{
  for (int dim = 1; dim <= 3; dim++) {
    const CubicSplineKernel w(0.8, dim);
    for (double r = 0.05; r < 1.6; r += 0.0731) {
      const double e = 1e-6;
      const double fd = (w.value(r + e) - w.value(r - e)) / (2 * e);
      EXPECT_NEAR(w.derivative(r), fd, 1e-7 * std::fabs(w.value(0.0)));
    }
  }
}

TEST(CubicSplineKernel, GradientIsAntisymmetricAndCentral)
{
  // grad_a W_ab = gradient_over_r * (x_a - x_b): swapping a and b flips the sign
  const CubicSplineKernel w(1.3, 3);
  const double xa[3] = {0.1, -0.4, 0.7}, xb[3] = {0.9, 0.2, 0.3};
  double d[3], rsq = 0.0;
  for (int k = 0; k < 3; k++) {
    d[k] = xa[k] - xb[k];
    rsq += d[k] * d[k];
  }
  const double r = std::sqrt(rsq);
  // each side's gradient against a central difference of W(|x_a - x_b|) moved along axis k
  const double step = 1e-6;
  auto value_at = [&](const double *from, const double *to, int k, double shift) {
    double s = 0.0;
    for (int c = 0; c < 3; c++) {
      const double dc = from[c] + (c == k ? shift : 0.0) - to[c];
      s += dc * dc;
    }
    return w.value(std::sqrt(s));
  };
  for (int k = 0; k < 3; k++) {
    const double gab = w.gradient_over_r(r) * d[k];
    const double gba = w.gradient_over_r(r) * (-d[k]);
    const double fd_ab = (value_at(xa, xb, k, step) - value_at(xa, xb, k, -step)) / (2 * step);
    const double fd_ba = (value_at(xb, xa, k, step) - value_at(xb, xa, k, -step)) / (2 * step);
    EXPECT_NEAR(gab, fd_ab, 1e-7 * std::fabs(fd_ab) + 1e-12);
    EXPECT_NEAR(gba, fd_ba, 1e-7 * std::fabs(fd_ba) + 1e-12);
    EXPECT_LT(gab * d[k], 0.0);    // W decreases with distance: gradient points toward b
  }
  EXPECT_LT(w.gradient_over_r(0.0), 0.0);
  EXPECT_TRUE(std::isfinite(w.gradient_over_r(0.0)));
}

TEST(CubicSplineKernel, EvaluateMatchesValueAndGradient)
{
  for (int dim = 1; dim <= 3; dim++) {
    const CubicSplineKernel w(0.9, dim);
    for (double r = 0.0; r < 2.0; r += 0.0137) {
      double value, gradient;
      w.evaluate(r, value, gradient);
      EXPECT_NEAR(value, w.value(r), 1e-14);
      EXPECT_NEAR(gradient, w.gradient_over_r(r), 1e-13);
      EXPECT_NEAR(w.gradient_over_r_fast(r), w.gradient_over_r(r), 1e-13);
    }
  }
}
