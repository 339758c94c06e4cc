// Unit tests of artificial viscosity and the 3D principal-frame artificial stress.

#include "sph_kernel.h"
#include "sph_stabilisation.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace LAMMPS_NS::SPHSoil;
using sph_soil_test::rotated_diagonal;
using sph_soil_test::rotation;

TEST(ArtificialViscosity, ZeroWhenSeparating)
{
  EXPECT_EQ(artificial_viscosity(0.3, 1e-6, 1e-3, 1e-8, 50.0, 2000.0, 1.0, 1.0), 0.0);
  EXPECT_EQ(artificial_viscosity(0.0, 1e-6, 1e-3, 1e-8, 50.0, 2000.0, 1.0, 1.0), 0.0);
}

TEST(ArtificialViscosity, MonaghanFormForApproachingPair)
{
  const double h = 1.3e-3, r = 1e-3, vdotx = -0.02 * r, c = 57.8, rho = 1330.0;
  const double mu = h * vdotx / (r * r + 0.01 * h * h);
  const double expected = (-1.0 * c * mu + 2.0 * mu * mu) / rho;
  // rho_a + rho_b = 2 rho: rhobar = rho
  const double pi = artificial_viscosity(vdotx, r * r, h, 0.01 * h * h, c, 2.0 * rho, 1.0, 2.0);
  EXPECT_NEAR(pi, expected, 1e-14 * expected);
  EXPECT_GT(pi, 0.0);    // repulsive
  EXPECT_EQ(artificial_viscosity(vdotx, r * r, h, 0.01 * h * h, c, 2.0 * rho, 0.0, 0.0), 0.0);
}

TEST(ArtificialStress, NoneUnderCompression)
{
  const double s[6] = {-100, -20, -3, 1, 2, -4};
  double R[6];
  EXPECT_FALSE(artificial_stress(s, 1.0, 0.3, R));
  for (double c : R) EXPECT_EQ(c, 0.0);
  // compressive in every principal direction though Gershgorin cannot tell
  const double axis[3] = {1, 1, 1}, l[3] = {-1, -2, -50};
  double Rm[3][3], t[6];
  rotation(axis, 0.7, Rm);
  rotated_diagonal(l, Rm, t);
  EXPECT_FALSE(artificial_stress(t, 1.0, 0.3, R));
  for (double c : R) EXPECT_EQ(c, 0.0);
}

TEST(ArtificialStress, UniaxialTensionInRotatedFrame)
{
  const double rho = 1330.0, eps = 0.3, tension = 4000.0;
  const double axis[3] = {0.2, 1.0, -0.4}, l[3] = {tension, -100.0, -300.0};
  double Q[3][3], s[6], R[6];
  rotation(axis, 1.1, Q);
  rotated_diagonal(l, Q, s);
  EXPECT_TRUE(artificial_stress(s, 1.0 / (rho * rho), eps, R));
  const double rbar = -eps * tension / (rho * rho);
  const int row[6] = {0, 1, 2, 0, 0, 1}, col[6] = {0, 1, 2, 1, 2, 2};
  for (int c = 0; c < 6; c++)
    EXPECT_NEAR(R[c], rbar * Q[row[c]][0] * Q[col[c]][0], 1e-12 * std::fabs(rbar));
}

TEST(ArtificialStress, TriaxialTensionIsIsotropicScaling)
{
  const double axis[3] = {1, 0, 0}, l[3] = {3.0, 2.0, 1.0};
  double Q[3][3], s[6], R[6];
  rotation(axis, 0.3, Q);
  rotated_diagonal(l, Q, s);
  artificial_stress(s, 0.5, 0.3, R);
  for (int c = 0; c < 6; c++) EXPECT_NEAR(R[c], -0.15 * s[c], 1e-14);
}

TEST(ArtificialStress, PairFactorPowers)
{
  EXPECT_DOUBLE_EQ(artificial_stress_factor(1.0, 4), 1.0);
  EXPECT_DOUBLE_EQ(artificial_stress_factor(0.5, 4), 0.0625);
  EXPECT_DOUBLE_EQ(artificial_stress_factor(0.5, 1), 0.5);
}

// the branch-free square-and-multiply is LAMMPS's MathSpecial::powint bit for bit, for every
// exponent the pair style takes, and std::pow to the rounding of its few products
TEST(ArtificialStress, PairFactorForEveryAllowedExponent)
{
  for (int n = 1; n <= MAX_STRESS_EXPONENT; n++) {
    EXPECT_EQ(artificial_stress_factor(0.5, n), std::ldexp(1.0, -n)) << "n = " << n;
    for (double ratio : {0.0, 0.3, 0.77, 1.0, 1.3}) {
      EXPECT_EQ(artificial_stress_factor(ratio, n), LAMMPS_NS::MathSpecial::powint(ratio, n))
          << "ratio " << ratio << ", n = " << n;
      EXPECT_NEAR(artificial_stress_factor(ratio, n), std::pow(ratio, n),
                  1e-15 * std::pow(ratio, n)) << "ratio " << ratio << ", n = " << n;
    }
  }
}

TEST(ArtificialStress, LatticeMeanOfThePairFactor)
{
  // kappa = sum_b f^n x^2 (-W'/r) / sum_b x^2 (-W'/r) on the simple cubic lattice, summed here
  // over the lattice independently, term by term
  const CubicSplineKernel w3(1.3, 3);
  const double inv_w1 = 1.0 / w3.value(1.0);
  double weighted = 0.0, plain = 0.0, nearest = 0.0;
  for (int i = -3; i <= 3; i++)
    for (int j = -3; j <= 3; j++)
      for (int k = -3; k <= 3; k++) {
        const double r = std::sqrt(double(i * i + j * j + k * k));
        if (r == 0.0 || r >= 2.6) continue;
        const double m = -w3.gradient_over_r(r) * i * i;
        const double f = std::pow(w3.value(r) * inv_w1, 4);
        weighted += f * m;
        plain += m;
        if (r == 1.0) nearest += m;
      }
  const double kappa3 = artificial_stress_lattice_mean(w3, 1.0, 3, 4);
  EXPECT_NEAR(kappa3, weighted / plain, 1e-12);
  // nearest neighbours carry most of it; the diagonal ones add a few percent
  EXPECT_GT(kappa3, nearest / plain);
  EXPECT_LT(kappa3, 1.1 * nearest / plain);
  EXPECT_NEAR(kappa3, 0.231, 0.001);
  // scale free: the same on a lattice of another spacing with the same h / dp
  const CubicSplineKernel w3s(1.3e-3, 3);
  EXPECT_NEAR(artificial_stress_lattice_mean(w3s, 1e-3, 3, 4), kappa3, 1e-12);
  // the square lattice has fewer neighbours beside the nearest ones: a larger share for them
  const CubicSplineKernel w2(1.3, 2);
  EXPECT_GT(artificial_stress_lattice_mean(w2, 1.0, 2, 4), kappa3);
}

TEST(HourglassControl, LinearFieldHasNoUnresolvedStretch)
{
  // u = G x + t with a general G (stretching, shear and rotation): any pair's displacement is
  // what the gradients predict
  const double G[9] = {0.013, -0.2, 0.05, 0.2, -0.004, 0.03, -0.05, -0.03, 0.02};
  const double t[3] = {1e-3, -2e-3, 5e-4};
  const double xa[3] = {0.3e-3, -0.1e-3, 0.7e-3}, xb[3] = {-0.6e-3, 0.4e-3, 0.2e-3};
  double ua[3], ub[3], del[3], rsq = 0.0;
  for (int c = 0; c < 3; c++) {
    ua[c] = t[c];
    ub[c] = t[c];
    for (int d = 0; d < 3; d++) {
      ua[c] += G[3 * c + d] * xa[d];
      ub[c] += G[3 * c + d] * xb[d];
    }
    del[c] = xa[c] - xb[c];
    rsq += del[c] * del[c];
  }
  EXPECT_NEAR(unresolved_along<3>(ua, ub, del, G, G) / rsq, 0.0, 1e-15);
  // a pair stretched beyond the gradients' prediction by 1 % of its length
  for (int c = 0; c < 3; c++) ua[c] += 0.01 * del[c];
  EXPECT_NEAR(unresolved_along<3>(ua, ub, del, G, G) / rsq, 0.01, 1e-15);
  EXPECT_NEAR(hourglass_tension(0.01 * rsq, rsq, 0.1 * 4e6, 1330.0, 1300.0),
              0.01 * 0.1 * 4e6 / (1330.0 * 1300.0), 1e-12);
}

TEST(HourglassControl, AlternatingModeIsWhatTheGradientMisses)
{
  // on the square lattice a displacement a (-1)^(i + j) along x: the corrected kernel sums of
  // the displacement gradient at a particle add up to zero (the mode costs no strain energy),
  // while each nearest pair along x is compressed by 2 a / dp
  const double dp = 1e-3, a = 1e-6;
  const CubicSplineKernel w(1.3 * dp, 2);
  const double volume = dp * dp;
  double G[4] = {0.0, 0.0, 0.0, 0.0}, M[3] = {0.0, 0.0, 0.0};
  for (int i = -3; i <= 3; i++)
    for (int j = -3; j <= 3; j++) {
      const double r = dp * std::sqrt(double(i * i + j * j));
      if (i == 0 && j == 0) continue;
      if (r >= 2.6 * dp) continue;
      const double gw = w.gradient_over_r(r);
      const double del[2] = {-i * dp, -j * dp};    // x_a - x_b, a at the origin
      const double du = a * (((i + j) % 2 == 0) ? 1.0 : -1.0) - a;
      for (int c = 0; c < 2; c++) G[c] += volume * du * gw * del[c];
      M[0] += -volume * gw * del[0] * del[0];
      M[1] += -volume * gw * del[1] * del[1];
      M[2] += -volume * gw * del[0] * del[1];
    }
  EXPECT_NEAR(G[0] / M[0], 0.0, 1e-12);
  EXPECT_NEAR(G[1], 0.0, 1e-18);
  const double gradient[9] = {G[0] / M[0], 0, 0, 0, 0, 0, 0, 0, 0};
  const double ua[3] = {a, 0.0, 0.0}, ub[3] = {-a, 0.0, 0.0}, del[3] = {-dp, 0.0, 0.0};
  const double along = unresolved_along<2>(ua, ub, del, gradient, gradient);
  EXPECT_NEAR(along / (dp * dp), -2.0 * a / dp, 1e-12 * a / dp);
  // the pair pushes a back: T < 0 along grad_a W = gw x_ab, with gw < 0 and x_ab along -x
  const double T = hourglass_tension(along, dp * dp, 0.3 * 4e6, 1330.0, 1330.0);
  const double force_on_a = T * w.gradient_over_r(dp) * del[0];
  EXPECT_LT(force_on_a, 0.0);
}
