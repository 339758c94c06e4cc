// Unit tests of the elastic material, the Jaumann-Hooke stress update and shrinkage.

#include "sph_elastic.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace LAMMPS_NS::SPHSoil;
using sph_soil_test::principal_values;
using sph_soil_test::rotated_diagonal;
using sph_soil_test::rotation;
using sph_soil_test::spin_gradient;

namespace {
const ElasticMaterial soil{4.0e6, 0.2, 1330.0};    // the paper's Table 1
constexpr double pi = 3.14159265358979323846;
}    // namespace

TEST(ElasticMaterial, ModuliAndPWaveSpeedOfThePapersSoil)
{
  EXPECT_NEAR(soil.bulk_modulus(), 4.0e6 / 1.8, 1e-6);
  EXPECT_NEAR(soil.shear_modulus(), 4.0e6 / 2.4, 1e-6);
  EXPECT_NEAR(soil.sound_speed(), 57.8, 0.05);    // physics.md section 2
  EXPECT_NEAR(soil.p_wave_modulus(), 4.0e6 * 0.8 / (1.2 * 0.6), 1e-6);
}

TEST(JaumannHookeUpdate, UniaxialStrainRate)
{
  double L[3][3] = {{1e-2, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  double s[6] = {0, 0, 0, 0, 0, 0};
  const double dt = 1e-3, K = soil.bulk_modulus(), G = soil.shear_modulus();
  jaumann_hooke_update(L, dt, K, G, 1.0, s);
  EXPECT_NEAR(s[XX], (K + 4.0 * G / 3.0) * 1e-5, 1e-9);
  EXPECT_NEAR(s[YY], (K - 2.0 * G / 3.0) * 1e-5, 1e-9);
  EXPECT_NEAR(s[ZZ], (K - 2.0 * G / 3.0) * 1e-5, 1e-9);
  EXPECT_EQ(s[XY], 0.0);
}

TEST(JaumannHookeUpdate, PureShearAndPlaneStrain)
{
  const double dt = 1e-3, K = soil.bulk_modulus(), G = soil.shear_modulus();
  double shear[3][3] = {{0, 2e-2, 0}, {2e-2, 0, 0}, {0, 0, 0}};
  double s[6] = {0, 0, 0, 0, 0, 0};
  jaumann_hooke_update(shear, dt, K, G, 1.0, s);
  EXPECT_NEAR(s[XY], 2.0 * G * 2e-2 * dt, 1e-9);
  EXPECT_NEAR(s[XX], 0.0, 1e-12);

  // in-plane biaxial stretch of a 2D (plane strain) body: sigma_zz from eps_zz = 0
  double biaxial[3][3] = {{1e-2, 0, 0}, {0, 1e-2, 0}, {0, 0, 0}};
  double p[6] = {0, 0, 0, 0, 0, 0};
  jaumann_hooke_update(biaxial, dt, K, G, 1.0, p);
  EXPECT_NEAR(p[ZZ], (K - 2.0 * G / 3.0) * 2e-5, 1e-9);
  EXPECT_NEAR(p[XX], (2.0 * K + 2.0 * G / 3.0) * 1e-5, 1e-9);
}

TEST(JaumannHookeUpdate, DamageScalesAndFullDamageFreezes)
{
  double L[3][3] = {{1e-2, 3e-3, 0}, {-1e-3, 0, 2e-3}, {0, 4e-3, -1e-2}};
  const double dt = 1e-3, K = soil.bulk_modulus(), G = soil.shear_modulus();
  const double s0[6] = {100, -50, 20, 10, -5, 3};
  double frozen[6], intact[6], half[6];
  for (int c = 0; c < 6; c++) frozen[c] = intact[c] = half[c] = s0[c];
  jaumann_hooke_update(L, dt, K, G, 0.0, frozen);
  jaumann_hooke_update(L, dt, K, G, 1.0, intact);
  jaumann_hooke_update(L, dt, K, G, 0.5, half);
  for (int c = 0; c < 6; c++) {
    EXPECT_EQ(frozen[c], s0[c]);
    EXPECT_NEAR(half[c] - s0[c], 0.5 * (intact[c] - s0[c]), 1e-9);
  }
}

TEST(JaumannHookeUpdate, FirstOrderRateIsThePapersJaumannRate)
{
  // d(sigma)/dt = 2G e' + K tr(D) I + sigma W^T + W sigma, eq. (10) with d = 0
  const double L[3][3] = {{1e-2, 3e-3, -2e-3}, {-1e-3, 4e-3, 2e-3}, {5e-3, 4e-3, -1e-2}};
  const double K = soil.bulk_modulus(), G = soil.shear_modulus();
  const double s0[6] = {1000, -500, 200, 100, -50, 30};
  double m[3][3], W[3][3], D[3][3];
  to_matrix(s0, m);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      W[i][j] = 0.5 * (L[i][j] - L[j][i]);
      D[i][j] = 0.5 * (L[i][j] + L[j][i]);
    }
  const double trD = D[0][0] + D[1][1] + D[2][2];
  double rate[3][3];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      rate[i][j] = 2.0 * G * (D[i][j] - (i == j ? trD / 3.0 : 0.0)) + (i == j ? K * trD : 0.0);
      for (int k = 0; k < 3; k++) rate[i][j] += m[i][k] * W[j][k] + W[i][k] * m[k][j];
    }
  for (double dt : {1e-4, 1e-5}) {
    double s[6];
    for (int c = 0; c < 6; c++) s[c] = s0[c];
    jaumann_hooke_update(L, dt, K, G, 1.0, s);
    const int row[6] = {0, 1, 2, 0, 0, 1}, col[6] = {0, 1, 2, 1, 2, 2};
    for (int c = 0; c < 6; c++) {
      const double expected = s0[c] + dt * rate[row[c]][col[c]];
      // the Cayley rotation differs from Euler at O(dt^2)
      EXPECT_NEAR(s[c], expected, 10.0 * dt * dt * 1000.0 * 1e-4 + 1e-12);
    }
  }
}

TEST(JaumannHookeUpdate, RigidRotationIsObjective)
{
  // a pre-stressed state spun rigidly by a quarter turn keeps its principal stresses, and
  // turns with the body: Cayley rotates by exactly 2 atan(w dt / 2) per step
  const double axis[3] = {0.3, -0.5, 0.8};
  const double n0 = std::sqrt(0.09 + 0.25 + 0.64);
  const double n[3] = {axis[0] / n0, axis[1] / n0, axis[2] / n0};
  const double l[3] = {3.0e3, -1.0e3, 0.5e3};
  double R0[3][3], s[6];
  rotation(axis, 0.4, R0);
  rotated_diagonal(l, R0, s);
  double start[6];
  for (int c = 0; c < 6; c++) start[c] = s[c];

  const double omega = 7.0;
  const int steps = 400;
  const double dt = 0.5 * pi / omega / steps;
  double L[3][3];
  spin_gradient(n, omega, L);
  for (int k = 0; k < steps; k++)
    jaumann_hooke_update(L, dt, soil.bulk_modulus(), soil.shear_modulus(), 1.0, s);

  double lambda[3];
  principal_values(s, lambda);
  EXPECT_NEAR(lambda[0], 3.0e3, 1e-12 * 3.0e3);
  EXPECT_NEAR(lambda[1], 0.5e3, 1e-12 * 3.0e3);
  EXPECT_NEAR(lambda[2], -1.0e3, 1e-12 * 3.0e3);

  const double turned = steps * 2.0 * std::atan(0.5 * omega * dt);
  double Rt[3][3], expected[6];
  rotation(axis, turned, Rt);
  sph_soil_test::turned(Rt, start, expected);
  for (int c = 0; c < 6; c++) EXPECT_NEAR(s[c], expected[c], 1e-10 * 3.0e3);
  EXPECT_NEAR(turned, 0.5 * pi, 1e-5);
}

TEST(StrainEnergy, UniaxialStressIsSigmaSquaredOverTwoE)
{
  const double sig = 2500.0;
  const double s[6] = {0, sig, 0, 0, 0, 0};
  EXPECT_NEAR(strain_energy_density(s, soil.bulk_modulus(), soil.shear_modulus()),
              sig * sig / (2.0 * soil.youngs_modulus), 1e-12);
  const double hydro[6] = {-sig, -sig, -sig, 0, 0, 0};
  EXPECT_NEAR(strain_energy_density(hydro, soil.bulk_modulus(), soil.shear_modulus()),
              sig * sig / (2.0 * soil.bulk_modulus()), 1e-12);
}

TEST(Shrinkage, PaperAndEigenstrainRules)
{
  EXPECT_DOUBLE_EQ(shrinkage_modulus(ShrinkageRule::PAPER, soil), 4.0e6);
  EXPECT_NEAR(shrinkage_modulus(ShrinkageRule::EIGENSTRAIN, soil), 4.0e6 / 0.6, 1e-6);
  double s[6] = {-10, 0, 5, 7, 0, 0};
  add_shrinkage(4.0e6, 1e-4, 1.0, s);
  EXPECT_DOUBLE_EQ(s[XX], 390.0);
  EXPECT_DOUBLE_EQ(s[YY], 400.0);
  EXPECT_DOUBLE_EQ(s[ZZ], 405.0);
  EXPECT_DOUBLE_EQ(s[XY], 7.0);
  double damaged[6] = {1, 2, 3, 4, 5, 6};
  add_shrinkage(4.0e6, 1e-4, 0.0, damaged);
  EXPECT_DOUBLE_EQ(damaged[XX], 1.0);
}

TEST(Shrinkage, RulesAreNamedAsTheInputsNameThem)
{
  using LAMMPS_NS::SPHSoil::ShrinkageRule;
  ShrinkageRule rule = ShrinkageRule::PAPER;
  EXPECT_TRUE(LAMMPS_NS::SPHSoil::shrinkage_rule_named("eigenstrain", rule));
  EXPECT_EQ(rule, ShrinkageRule::EIGENSTRAIN);
  EXPECT_TRUE(LAMMPS_NS::SPHSoil::shrinkage_rule_named("paper", rule));
  EXPECT_EQ(rule, ShrinkageRule::PAPER);
  EXPECT_FALSE(LAMMPS_NS::SPHSoil::shrinkage_rule_named("moisture", rule));
  EXPECT_EQ(rule, ShrinkageRule::PAPER);
  EXPECT_STREQ(LAMMPS_NS::SPHSoil::shrinkage_rule_name(ShrinkageRule::EIGENSTRAIN), "eigenstrain");
}
