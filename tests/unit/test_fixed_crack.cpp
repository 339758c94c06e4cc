// Unit tests of the fixed orthogonal cracks (sph_fixed_crack.h): a plane pulled in uniaxial
// tension follows the band's law, the openings as strains against a strain-space reference,
// an open crack across a stretch carries nothing, closed cracks and their faces' friction,
// the stress continuous as a crack shuts, the shear retention, rotation, the frame turned by
// the material's spin, and the softening of each plane on its own normal stress.

#include "sph_damage.h"
#include "sph_elastic.h"
#include "sph_fixed_crack.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace LAMMPS_NS::SPHSoil;
using sph_soil_test::rotated_diagonal;
using sph_soil_test::rotation;
using sph_soil_test::spin_gradient;
using sph_soil_test::turned;

namespace {
constexpr double E = 4.0e6, NU = 0.2, SIGMA_T = 4.0e3;    // the paper's soil
const ElasticMaterial soil{E, NU, 1330.0};
const CrackedElasticity planes(soil);
const double LAME = E * NU / ((1.0 + NU) * (1.0 - 2.0 * NU)), MU = E / (2.0 * (1.0 + NU));

// the stress of a strain given by its frame components: R (lambda tr(eps) I + 2 mu eps) R^T
void stress_of_strain(const double R[3][3], const double strain[3][3], double s[6],
                      double lame = LAME, double mu = MU)
{
  const double tr = strain[0][0] + strain[1][1] + strain[2][2];
  double local[3][3];
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) local[a][b] = 2.0 * mu * strain[a][b] + (a == b ? lame * tr : 0.0);
  turned(R, local, s);
}

// the linear law's history on its softening branch for a plane whose normal stress were it
// shut is A, written out: A - M kappa + (M / E - 1) sigma_t (kappa_f - kappa) / (kappa_f -
// kappa_0) = 0, kappa_0 = sigma_t / E, kappa_f = 2 G_f / (l_c sigma_t)
double linear_history(double shut, double fracture_energy, double band_width)
{
  const double M = LAME + 2.0 * MU, kappa0 = SIGMA_T / E;
  const double kappaf = 2.0 * fracture_energy / band_width / SIGMA_T;
  const double slope = (M / E - 1.0) * SIGMA_T / (kappaf - kappa0);
  return (shut + slope * kappaf) / (M + slope);
}

// a frame of the columns of R, with the given damages
void frame_of(const double R[3][3], double d1, double d2, double d3, double frame[])
{
  for (int k = 0; k < 3; k++) {
    frame[NORMAL1 + k] = R[k][0];
    frame[NORMAL2 + k] = R[k][1];
  }
  frame[PLANE_DAMAGE] = d1;
  frame[PLANE_DAMAGE + 1] = d2;
  frame[PLANE_DAMAGE + 2] = d3;
}

double component(const double s[6], const double R[3][3], int a, int b)
{
  const double na[3] = {R[0][a], R[1][a], R[2][a]}, nb[3] = {R[0][b], R[1][b], R[2][b]};
  return frame_component(s, na, nb);
}

double largest_abs(const double s[6])
{
  double m = 0.0;
  for (int c = 0; c < 6; c++) m = std::fmax(m, std::fabs(s[c]));
  return m;
}
}    // namespace

// A plane pulled in uniaxial tension across it (its other planes free of stress) follows
// the band's law: the stress it carries at strain eps along its normal is the law's
// (1 - d(eps)) E eps, through the peak and the softening to nothing, and its damage the
// law's d(eps), whatever the frame's tilt.  The lateral strain that leaves the other planes
// free is found here by bisection; a damaged effective stress would carry across them the
// Poisson stress of the opening, and the plane would not follow the law.
TEST(FixedCrack, UniaxialTensionFollowsTheBandsLaw)
{
  const double axis[3] = {0.3, -1.0, 0.7};
  double R[3][3];
  rotation(axis, 0.83, R);
  for (const SofteningLaw law : {SofteningLaw::LINEAR, SofteningLaw::EXPONENTIAL})
    for (const double nu : {0.2, 0.45}) {
      const CrackBand band(law, E, SIGMA_T, 0.02, 1e-3);
      const CrackedElasticity skeleton(ElasticMaterial{E, nu, 1330.0});
      const double lame = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)), mu = E / (2.0 * (1.0 + nu));
      double frame[CRACK_FRAME_SIZE] = {0.0};
      for (int step = 1; step <= 120; step++) {
        const double strain = 1e-4 * step;    // to 1.2 %, past the linear law's kappa_f = 1 %
        double lo = -strain, hi = 0.0, trial[CRACK_FRAME_SIZE], nominal[6], effective[6];
        for (int bisection = 0; bisection < 200; bisection++) {
          const double lateral = 0.5 * (lo + hi);
          const double eps[3][3] = {{strain, 0.0, 0.0}, {0.0, lateral, 0.0}, {0.0, 0.0, lateral}};
          stress_of_strain(R, eps, effective, lame, mu);
          for (int k = 0; k < CRACK_FRAME_SIZE; k++) trial[k] = frame[k];
          soften_fixed_cracks<3>(band, skeleton, effective, trial, HUGE_VAL);
          degrade_fixed_cracks<3>(effective, trial, CrackFaces{0.0, 0.0}, skeleton, nominal);
          // the lateral stress grows with the lateral strain
          if (component(nominal, R, 1, 1) > 0.0)
            hi = lateral;
          else
            lo = lateral;
        }
        for (int k = 0; k < CRACK_FRAME_SIZE; k++) frame[k] = trial[k];
        EXPECT_NEAR(component(nominal, R, 0, 0), band.stress(strain), 1e-6 * SIGMA_T)
            << strain << " " << nu;
        EXPECT_NEAR(component(nominal, R, 2, 2), 0.0, 1e-6 * SIGMA_T) << strain << " " << nu;
        EXPECT_NEAR(largest_plane_damage(frame), band.damage(strain), 1e-9) << strain << " " << nu;
      }
      if (law == SofteningLaw::LINEAR) EXPECT_NEAR(largest_plane_damage(frame), 1.0, 1e-12);
    }
}

// Two planes open and a damaged one pressed shut, for a soil nearly incompressible too:
// the strain the carried stress leaves to the cracks, eps - C^-1 sigma, is a sum of openings
// e_k n_k n_k, each open plane carries its secant's k e_k and the shut one no tension (the
// conditions the openings solve, checked on the stress alone).
TEST(FixedCrack, OpeningsMeetTheirConditions)
{
  const double axis[3] = {-0.4, 1.0, 0.3};
  double R[3][3];
  rotation(axis, 0.7, R);
  const double strain[3][3] = {
      {2.0e-3, 0.3e-3, -0.1e-3}, {0.3e-3, 1.5e-3, 0.2e-3}, {-0.1e-3, 0.2e-3, -2.5e-3}};
  const double d[3] = {0.7, 0.4, 0.9};
  for (const double nu : {0.2, 0.45, 0.49}) {
    const CrackedElasticity skeleton(ElasticMaterial{E, nu, 1330.0});
    const double lame = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)), mu = E / (2.0 * (1.0 + nu));
    double effective[6], frame[CRACK_FRAME_SIZE], nominal[6];
    stress_of_strain(R, strain, effective, lame, mu);
    frame_of(R, d[0], d[1], d[2], frame);
    degrade_fixed_cracks<3>(effective, frame, CrackFaces{1.0, 0.0}, skeleton, nominal);
    // the elastic strain of the carried stress, in the frame: (sigma - lambda tr / (3 lambda
    // + 2 mu) I) / (2 mu)
    double local[3][3];
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) local[a][b] = component(nominal, R, a, b);
    const double tr = local[0][0] + local[1][1] + local[2][2];
    double opening[3][3];
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) {
        const double elastic =
            (local[a][b] - (a == b ? lame * tr / (3.0 * lame + 2.0 * mu) : 0.0)) / (2.0 * mu);
        opening[a][b] = strain[a][b] - elastic;
      }
    const double scale = 1e-9 * 2e-3;
    for (int a = 0; a < 3; a++)
      for (int b = a + 1; b < 3; b++) EXPECT_NEAR(opening[a][b], 0.0, scale) << nu;
    EXPECT_GT(opening[0][0], 1e-5) << nu;
    EXPECT_GT(opening[1][1], 1e-5) << nu;
    EXPECT_NEAR(opening[2][2], 0.0, scale) << nu;
    for (int k = 0; k < 2; k++)
      EXPECT_NEAR(local[k][k], (1.0 - d[k]) * E / d[k] * opening[k][k], 1e-9 * SIGMA_T) << nu;
    EXPECT_LT(local[2][2], 0.0) << nu;
  }
}

// The openings as strains: a plane of damage d opened by e carries C (eps - e n1 n1) with e
// the opening at which that stress across it is the secant's k e, k = (1 - d) E / d; checked
// against that strain-space statement with e found by bisection.  The shear between the
// open plane and the others keeps 1 - (1 - beta) d of itself, the rest is as it was.
TEST(FixedCrack, OpeningIsAStrainOfItsOwn)
{
  const double axis[3] = {1.0, 2.0, -0.5};
  double R[3][3];
  rotation(axis, 0.4, R);
  const double strain[3][3] = {
      {1.6e-3, 0.4e-3, -0.2e-3}, {0.4e-3, -0.3e-3, 0.15e-3}, {-0.2e-3, 0.15e-3, 0.5e-3}};
  double effective[6];
  stress_of_strain(R, strain, effective);
  for (const double d : {0.3, 0.6, 0.95}) {
    const double beta = 0.25;
    double frame[CRACK_FRAME_SIZE], nominal[6];
    frame_of(R, d, 0.0, 0.0, frame);
    degrade_fixed_cracks<3>(effective, frame, CrackFaces{beta, 0.0}, planes, nominal);
    const double k = (1.0 - d) * E / d;
    double lo = 0.0, hi = strain[0][0];
    for (int bisection = 0; bisection < 200; bisection++) {
      const double e = 0.5 * (lo + hi);
      const double across = LAME * (strain[0][0] - e + strain[1][1] + strain[2][2]) +
          2.0 * MU * (strain[0][0] - e);
      (across > k * e ? lo : hi) = e;
    }
    const double e = 0.5 * (lo + hi);
    double elastic[3][3];
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) elastic[a][b] = strain[a][b] - (a == 0 && b == 0 ? e : 0.0);
    double expected[6];
    stress_of_strain(R, elastic, expected);
    const double keep = 1.0 - (1.0 - beta) * d;
    for (int a = 0; a < 3; a++)
      for (int b = a; b < 3; b++) {
        const double factor = a == 0 && b > 0 ? keep : 1.0;
        EXPECT_NEAR(component(nominal, R, a, b), factor * component(expected, R, a, b),
                    1e-9 * SIGMA_T)
            << d << " " << a << b;
      }
    EXPECT_NEAR(component(nominal, R, 0, 0), k * e, 1e-9 * SIGMA_T);
  }
}

// A fully open crack across a stretch along its normal carries nothing at all, shear or
// normal: the body is cut.  (The effective stress's share pulled across the other planes by
// the Poisson coupling, lambda eps, is the opening's, not the skeleton's.)  Under full
// retention its shear stays; under none it goes.
TEST(FixedCrack, OpenCrackAcrossAStretchCarriesNothing)
{
  const double axis[3] = {0.2, 0.5, 1.0};
  double R[3][3];
  rotation(axis, 1.1, R);
  const double stretch[3][3] = {{0.02, 1e-4, 0.0}, {1e-4, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  double effective[6], frame[CRACK_FRAME_SIZE], nominal[6];
  stress_of_strain(R, stretch, effective);
  frame_of(R, 1.0, 0.0, 0.0, frame);
  degrade_fixed_cracks<3>(effective, frame, CrackFaces{0.0, 0.0}, planes, nominal);
  for (int c = 0; c < 6; c++) EXPECT_NEAR(nominal[c], 0.0, 1e-9 * largest_abs(effective)) << c;
  degrade_fixed_cracks<3>(effective, frame, CrackFaces{1.0, 0.0}, planes, nominal);
  EXPECT_NEAR(component(nominal, R, 0, 1), 2.0 * MU * 1e-4, 1e-9 * largest_abs(effective));
  EXPECT_NEAR(component(nominal, R, 1, 1), 0.0, 1e-9 * largest_abs(effective));
}

// A crack pressed shut carries its compression in full, and its faces hold the shear by
// friction up to mu times that pressure: with no limit to the friction, everything.
TEST(FixedCrack, ClosedCrackHoldsShearByFriction)
{
  const double axis[3] = {0.0, 0.0, 1.0};
  double R[3][3];
  rotation(axis, 0.3, R);
  const double effective[6] = {-3e3, 1e3, 0.0, 0.5e3, 0.0, 0.0};
  // plane 1 of the frame sees compression, and shear
  const double pressure = -component(effective, R, 0, 0), tau = component(effective, R, 0, 1);
  ASSERT_GT(pressure, 0.0);
  ASSERT_GT(std::fabs(tau), 100.0);
  double frame[CRACK_FRAME_SIZE], nominal[6];
  frame_of(R, 1.0, 0.0, 0.0, frame);
  degrade_fixed_cracks<3>(effective, frame, CrackFaces{0.0, HUGE_VAL}, planes, nominal);
  for (int c = 0; c < 6; c++) EXPECT_NEAR(nominal[c], effective[c], 1e-9) << c;

  // a friction that slips: the shear falls to mu p, all else stays
  const double mu = 0.05;
  ASSERT_LT(mu * pressure, 0.5 * std::fabs(tau));
  degrade_fixed_cracks<3>(effective, frame, CrackFaces{0.0, mu}, planes, nominal);
  for (int a = 0; a < 3; a++)
    for (int b = a; b < 3; b++) {
      const double expected = a == 0 && b == 1 ? std::copysign(mu * pressure, tau)
                                               : component(effective, R, a, b);
      EXPECT_NEAR(component(nominal, R, a, b), expected, 1e-9) << a << b;
    }
  // a retention keeps its share of the shear, and the friction holds of the rest
  degrade_fixed_cracks<3>(effective, frame, CrackFaces{0.4, mu}, planes, nominal);
  EXPECT_NEAR(component(nominal, R, 0, 1), 0.4 * tau + std::copysign(mu * pressure, tau), 1e-9);
}

// The carried stress is continuous as a crack shuts: the shear an open crack let slide is
// no strain its faces give back once they touch.  (Faces that carried the effective
// stress's shear in full once shut gave it back within a step, the kick that threw cracked
// particles off the mould's top.)
TEST(FixedCrack, StressIsContinuousAsACrackShuts)
{
  const double axis[3] = {0.3, -1.0, 0.6};
  double R[3][3];
  rotation(axis, 0.9, R);
  // in the frame: a large shear slid through by the open crack, and across it a normal
  // strain that passes through zero
  for (const double d : {1.0, 0.7}) {
    double carried[2][6];
    const double sign[2] = {1.0, -1.0};
    for (int side = 0; side < 2; side++) {
      const double strain[3][3] = {
          {sign[side] * 1e-9, 0.03, 0.0}, {0.03, 0.0, 0.0}, {0.0, 0.0, 0.0}};
      double effective[6], frame[CRACK_FRAME_SIZE];
      stress_of_strain(R, strain, effective);
      frame_of(R, d, 0.0, 0.0, frame);
      degrade_fixed_cracks<3>(effective, frame, CrackFaces{0.0, 0.6}, planes, carried[side]);
    }
    const double shear = 2.0 * MU * 0.03;
    for (int c = 0; c < 6; c++)
      EXPECT_NEAR(carried[0][c], carried[1][c], 1e-6 * shear) << d << " " << c;
  }
}

// The split turns with the frame: rotating the stress and the frame together rotates the
// carried stress.
TEST(FixedCrack, RotatesWithTheFrame)
{
  const double axis[3] = {0.2, 0.5, 1.0};
  double R[3][3], Q[3][3];
  rotation(axis, 1.1, R);
  const double spin[3] = {-1.0, 0.4, 0.3};
  rotation(spin, 0.7, Q);
  const double effective[6] = {5e3, -1e3, 2e3, 1.2e3, -0.7e3, 0.4e3};
  double frame[CRACK_FRAME_SIZE], nominal[6];
  frame_of(R, 0.8, 0.3, 0.0, frame);
  degrade_fixed_cracks<3>(effective, frame, CrackFaces{0.5, 0.6}, planes, nominal);

  // Q s Q^T and the frame Q R
  double QR[3][3];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      QR[i][j] = 0.0;
      for (int a = 0; a < 3; a++) QR[i][j] += Q[i][a] * R[a][j];
    }
  double turned_effective[6], turned_nominal[6], frame_turned[CRACK_FRAME_SIZE], nominal_turned[6];
  turned(Q, effective, turned_effective);
  turned(Q, nominal, turned_nominal);
  frame_of(QR, 0.8, 0.3, 0.0, frame_turned);
  degrade_fixed_cracks<3>(turned_effective, frame_turned, CrackFaces{0.5, 0.6}, planes,
                          nominal_turned);
  for (int c = 0; c < 6; c++) EXPECT_NEAR(nominal_turned[c], turned_nominal[c], 1e-9 * 5e3) << c;
}

// A cracked particle spun rigidly: its effective stress turns by the Jaumann update and its
// frame by the same step's rotation, so that after a quarter turn it carries its first
// carried stress turned by a quarter turn (a frame left where it was would now see the
// turned tension as a shear and a tension across its closed planes), and its normals stay
// orthonormal and turned by the rotation's exact angle, 2 atan(w dt / 2) a step.
TEST(FixedCrack, FrameTurnsWithTheMaterialsSpin)
{
  const double axis[3] = {0.3, -0.5, 0.8}, axis_norm = std::sqrt(0.09 + 0.25 + 0.64);
  const double n[3] = {axis[0] / axis_norm, axis[1] / axis_norm, axis[2] / axis_norm};
  double R0[3][3];
  rotation(axis, 0.4, R0);
  double R[3][3];
  const double tilt[3] = {1.0, 2.0, -0.5};
  rotation(tilt, 0.9, R);
  const double lambda[3] = {6e3, 1e3, -2e3};
  double effective[6], frame[CRACK_FRAME_SIZE], carried[6];
  rotated_diagonal(lambda, R0, effective);
  frame_of(R, 0.6, 0.2, 0.0, frame);    // a frame at an angle to the principal axes
  degrade_fixed_cracks<3>(effective, frame, CrackFaces{0.3, 0.6}, planes, carried);

  const double omega = 5.0, pi = 3.14159265358979323846;
  const int steps = 2000;
  const double dt = 0.5 * pi / omega / steps;
  double L[3][3], Q[3][3];
  spin_gradient(n, omega, L);
  spin_rotation(L, dt, Q);
  for (int k = 0; k < steps; k++) {
    jaumann_hooke_update(L, dt, soil.bulk_modulus(), soil.shear_modulus(), 1.0, effective);
    rotate_crack_frame(Q, frame);
  }
  const double angle = steps * 2.0 * std::atan(0.5 * omega * dt);
  double Rt[3][3];
  rotation(axis, angle, Rt);
  for (int k = 0; k < 3; k++) {
    double expected1 = 0.0, expected2 = 0.0;
    for (int a = 0; a < 3; a++) {
      expected1 += Rt[k][a] * R[a][0];
      expected2 += Rt[k][a] * R[a][1];
    }
    EXPECT_NEAR(frame[NORMAL1 + k], expected1, 1e-12) << k;
    EXPECT_NEAR(frame[NORMAL2 + k], expected2, 1e-12) << k;
  }
  for (int k = 0; k < 3; k++) EXPECT_EQ(frame[PLANE_DAMAGE + k], k == 0 ? 0.6 : k == 1 ? 0.2 : 0.0);

  double carried_now[6], expected[6];
  degrade_fixed_cracks<3>(effective, frame, CrackFaces{0.3, 0.6}, planes, carried_now);
  turned(Rt, carried, expected);
  for (int c = 0; c < 6; c++) EXPECT_NEAR(carried_now[c], expected[c], 1e-9 * 6e3) << c;
}

// A frame not yet fixed stays empty under any spin, and a plane-strain spin (about z) keeps
// a 2D frame in the plane to the last bit.
TEST(FixedCrack, SpinLeavesAnEmptyFrameAndThePlane)
{
  const double z[3] = {0.0, 0.0, 1.0};
  double L[3][3], Q[3][3];
  spin_gradient(z, 40.0, L);
  spin_rotation(L, 1e-3, Q);
  double empty[CRACK_FRAME_SIZE] = {};
  rotate_crack_frame(Q, empty);
  for (int k = 0; k < CRACK_FRAME_SIZE; k++) EXPECT_EQ(empty[k], 0.0) << k;

  const double in_plane[6] = {5e3, 1e3, 2e3, 1.5e3, 0.0, 0.0};
  double frame[CRACK_FRAME_SIZE];
  fix_crack_frame<2>(in_plane, frame);
  frame[PLANE_DAMAGE] = 0.5;
  for (int k = 0; k < 1000; k++) rotate_crack_frame(Q, frame);
  EXPECT_EQ(frame[NORMAL1 + 2], 0.0);
  EXPECT_EQ(frame[NORMAL2 + 2], 0.0);
  EXPECT_NEAR(frame[NORMAL1] * frame[NORMAL1] + frame[NORMAL1 + 1] * frame[NORMAL1 + 1], 1.0, 1e-14);
}

// The first crack fixes the frame on the principal axes; each plane then opens on its own
// normal stress, by the crack band's law, and a tension that later grows across another
// plane cracks that plane too (no stress locked in past the strength).  The damages are
// the linear law's, solved apart (linear_history).
TEST(FixedCrack, EachPlaneSoftensOnItsOwnNormalStress)
{
  const CrackBand band(SofteningLaw::LINEAR, E, SIGMA_T, 0.02, 1e-3);
  double frame[CRACK_FRAME_SIZE] = {0.0};
  // below the strength nothing happens and no frame is fixed
  const double low[6] = {3.9e3, 1e3, 0.0, 0.0, 0.0, 0.0};
  FixedCrackStep step = soften_fixed_cracks<3>(band, planes, low, frame, HUGE_VAL);
  EXPECT_EQ(step.damage, 0.0);
  EXPECT_FALSE(frame_fixed(frame));

  // tension along a tilted axis: the frame's first normal is that axis, its others the
  // other principal axes
  const double axis[3] = {0.0, 0.3, 1.0};
  double R[3][3];
  rotation(axis, 0.5, R);
  const double principal[3] = {5e3, 1e3, -2e3};
  double effective[6];
  rotated_diagonal(principal, R, effective);
  step = soften_fixed_cracks<3>(band, planes, effective, frame, HUGE_VAL);
  ASSERT_TRUE(frame_fixed(frame));
  EXPECT_NEAR(std::fabs(frame[NORMAL1] * R[0][0] + frame[NORMAL1 + 1] * R[1][0] +
                        frame[NORMAL1 + 2] * R[2][0]),
              1.0, 1e-12);
  const double d1 = band.damage(linear_history(5e3, 0.02, 1e-3));
  EXPECT_GT(d1, 0.1);
  EXPECT_NEAR(frame[PLANE_DAMAGE], d1, 1e-12);
  EXPECT_EQ(frame[PLANE_DAMAGE + 1], 0.0);
  EXPECT_NEAR(step.damage, d1, 1e-12);
  double nominal[6];
  degrade_fixed_cracks<3>(effective, frame, CrackFaces{1.0, 0.0}, planes, nominal);
  EXPECT_NEAR(component(nominal, R, 0, 0), band.stress(linear_history(5e3, 0.02, 1e-3)), 1e-8);

  // the tension then turns to the frame's second normal and grows past the strength: that
  // plane cracks by its own normal stress, the first is shut and keeps its damage (the
  // history)
  const double across[3] = {0.0, 6e3, 0.0};
  rotated_diagonal(across, R, effective);
  step = soften_fixed_cracks<3>(band, planes, effective, frame, HUGE_VAL);
  const double kappa2 = linear_history(6e3, 0.02, 1e-3);
  EXPECT_NEAR(frame[PLANE_DAMAGE], d1, 1e-14);
  EXPECT_NEAR(frame[PLANE_DAMAGE + 1], band.damage(kappa2), 1e-12);
  EXPECT_NEAR(step.damage, std::fmax(d1, band.damage(kappa2)), 1e-12);
  degrade_fixed_cracks<3>(effective, frame, CrackFaces{1.0, 0.0}, planes, nominal);
  EXPECT_NEAR(component(nominal, R, 1, 1), band.stress(kappa2), 1e-8);

  // under a bound each plane grows by at most one step's increment past the damage whose
  // secant carries the strength: k = sigma_t M / (A - sigma_t), d = E / (E + k)
  double slow[CRACK_FRAME_SIZE] = {0.0};
  rotated_diagonal(principal, R, effective);
  step = soften_fixed_cracks<3>(band, planes, effective, slow, 1e-3);
  EXPECT_TRUE(step.cracking);
  const double M = LAME + 2.0 * MU;
  const double at_strength = E / (E + SIGMA_T * M / (5e3 - SIGMA_T));
  EXPECT_NEAR(slow[PLANE_DAMAGE], at_strength, 1e-14);
  degrade_fixed_cracks<3>(effective, slow, CrackFaces{1.0, 0.0}, planes, nominal);
  EXPECT_NEAR(component(nominal, R, 0, 0), SIGMA_T, 1e-8);
}

// In 2D the frame lies in the plane and only its two in-plane planes crack: an
// out-of-plane tension (plane strain's) does not crack, and loses the Poisson share of the
// in-plane opening, lambda e.
TEST(FixedCrack, PlaneStrainCracksInPlaneOnly)
{
  const CrackBand band(SofteningLaw::LINEAR, E, SIGMA_T, 0.02, 1e-3);
  const double effective[6] = {5e3, -1e3, 8e3, 2e3, 0.0, 0.0};
  double frame[CRACK_FRAME_SIZE] = {0.0};
  soften_fixed_cracks<2>(band, planes, effective, frame, HUGE_VAL);
  ASSERT_TRUE(frame_fixed(frame));
  EXPECT_EQ(frame[NORMAL1 + 2], 0.0);
  EXPECT_EQ(frame[NORMAL2 + 2], 0.0);
  EXPECT_EQ(frame[PLANE_DAMAGE + 2], 0.0);
  // the in-plane principal stress cracks plane 1
  double largest, smallest;
  principal_in_plane(effective, largest, smallest);
  const double kappa = linear_history(largest, 0.02, 1e-3);
  EXPECT_NEAR(frame[PLANE_DAMAGE], band.damage(kappa), 1e-12);
  double nominal[6];
  degrade_fixed_cracks<2>(effective, frame, CrackFaces{0.0, 0.0}, planes, nominal);
  // on the law: carried s(kappa) at the opening kappa - s / E
  const double opening = kappa - band.stress(kappa) / E;
  EXPECT_NEAR(nominal[ZZ], effective[ZZ] - LAME * opening, 1e-8);
  const double n[3] = {frame[NORMAL1], frame[NORMAL1 + 1], 0.0};
  EXPECT_NEAR(frame_component(nominal, n, n), band.stress(kappa), 1e-8);
}

// A particle still cracks while one of its planes lags what its normal stress calls for by
// more than one step's growth after the step: the softening step's own answer, asked again
// without advancing the frame (as output 5 asks it between steps).
TEST(FixedCrack, LagIsTheSofteningStepsOwnAnswer)
{
  const CrackBand band(SofteningLaw::LINEAR, E, SIGMA_T, 0.02, 1e-3);
  const double axis[3] = {1.0, 0.0, 0.2};
  double R[3][3];
  rotation(axis, 0.6, R);
  const double principal[3] = {6e3, 1e3, -1e3};
  double effective[6];
  rotated_diagonal(principal, R, effective);
  const double increment = 1e-3;
  double frame[CRACK_FRAME_SIZE] = {0.0};
  // intact and loaded past its strength: a step would not catch up
  EXPECT_TRUE(fixed_cracks_lag<3>(band, planes, effective, frame, increment));
  int steps = 0;
  for (; steps < 10000; steps++) {
    const FixedCrackStep step = soften_fixed_cracks<3>(band, planes, effective, frame, increment);
    double after[CRACK_FRAME_SIZE];
    for (int k = 0; k < CRACK_FRAME_SIZE; k++) after[k] = frame[k];
    EXPECT_EQ(fixed_cracks_lag<3>(band, planes, effective, frame, increment), step.cracking)
        << steps;
    for (int k = 0; k < CRACK_FRAME_SIZE; k++) EXPECT_EQ(frame[k], after[k]);    // unchanged
    if (!step.cracking) break;
  }
  // the first step to the damage whose secant carries the strength, then 1e-3 a step: after
  // i more, d = d_s + i 1e-3, which stops cracking at the first i with target - d <= 1e-3
  // (plane 2, at 1 kPa less the opening's Poisson share, stays intact)
  const double M = LAME + 2.0 * MU;
  const double at_strength = E / (E + SIGMA_T * M / (6e3 - SIGMA_T));
  const double target = band.damage(linear_history(6e3, 0.02, 1e-3));
  int expected = 0;
  while (target - (at_strength + expected * increment) > increment) expected++;
  EXPECT_GT(expected, 10);
  EXPECT_EQ(steps, expected);
  soften_fixed_cracks<3>(band, planes, effective, frame, increment);
  EXPECT_NEAR(frame[PLANE_DAMAGE], target, 1e-12);
  EXPECT_FALSE(fixed_cracks_lag<3>(band, planes, effective, frame, increment));

  // two planes cracking together, each opening easing the other: the same answer
  const double biaxial[3] = {6e3, 5.5e3, -1e3};
  rotated_diagonal(biaxial, R, effective);
  double both[CRACK_FRAME_SIZE] = {0.0};
  for (steps = 0; steps < 10000; steps++) {
    const FixedCrackStep step = soften_fixed_cracks<3>(band, planes, effective, both, increment);
    EXPECT_EQ(fixed_cracks_lag<3>(band, planes, effective, both, increment), step.cracking)
        << steps;
    if (!step.cracking) break;
  }
  EXPECT_GT(both[PLANE_DAMAGE + 1], 0.0);
  EXPECT_LT(steps, 10000);
}
