// Unit tests of the fixed orthogonal cracks (sph_fixed_crack.h): the carried stress against
// the rotating split and against the frame's own components, its closed and open cracks,
// the shear retention, rotation, and the softening of each plane on its own normal stress.

#include "sph_damage.h"
#include "sph_fixed_crack.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace LAMMPS_NS::SPHSoil;
using sph_soil_test::rotated_diagonal;
using sph_soil_test::rotation;

namespace {
constexpr double E = 4.0e6, SIGMA_T = 4.0e3;    // the paper's soil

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

// Where the frame is the stress's own principal frame and every tensile plane has the same
// damage, there is no shear to keep: the fixed split is the rotating one.
TEST(FixedCrack, PrincipalFrameEqualsTheRotatingSplit)
{
  const double axis[3] = {0.3, -1.0, 0.7};
  double R[3][3];
  rotation(axis, 0.83, R);
  const double lambda[3] = {9e3, 2e3, -5e3};
  double effective[6], frame[CRACK_FRAME_SIZE], fixed[6], rotating[6];
  rotated_diagonal(lambda, R, effective);
  for (const double d : {0.2, 0.7, 1.0}) {
    frame_of(R, d, d, d, frame);
    for (const double beta : {0.0, 0.4, 1.0}) {
      degrade_fixed_cracks<3>(effective, frame, beta, fixed);
      degrade_tension<3>(effective, d, rotating);
      for (int c = 0; c < 6; c++) EXPECT_NEAR(fixed[c], rotating[c], 1e-9 * 9e3) << d << " " << c;
    }
  }
}

// In the frame: the open plane's normal stress times 1 - d, its shear times
// 1 - (1 - beta) d, everything else as it was.
TEST(FixedCrack, OpenPlaneLosesItsTensionAndShearByTheRetention)
{
  const double axis[3] = {1.0, 2.0, -0.5};
  double R[3][3];
  rotation(axis, 0.4, R);
  // a stress given by its frame components: tension 6 kPa across plane 1, compression
  // across plane 2, shear on every pair of planes
  const double local[3][3] = {{6e3, 1.5e3, -0.8e3}, {1.5e3, -2e3, 0.6e3}, {-0.8e3, 0.6e3, 1e3}};
  double effective[6];
  constexpr int row[6] = {0, 1, 2, 0, 0, 1}, col[6] = {0, 1, 2, 1, 2, 2};
  for (int c = 0; c < 6; c++) {
    effective[c] = 0.0;
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) effective[c] += local[a][b] * R[row[c]][a] * R[col[c]][b];
  }
  const double d = 0.6, beta = 0.25;
  double frame[CRACK_FRAME_SIZE], nominal[6];
  frame_of(R, d, 0.0, 0.0, frame);
  degrade_fixed_cracks<3>(effective, frame, beta, nominal);
  const double keep = 1.0 - (1.0 - beta) * d;
  EXPECT_NEAR(component(nominal, R, 0, 0), (1.0 - d) * 6e3, 1e-9);
  EXPECT_NEAR(component(nominal, R, 0, 1), keep * 1.5e3, 1e-9);
  EXPECT_NEAR(component(nominal, R, 0, 2), keep * -0.8e3, 1e-9);
  EXPECT_NEAR(component(nominal, R, 1, 1), -2e3, 1e-9);
  EXPECT_NEAR(component(nominal, R, 1, 2), 0.6e3, 1e-9);
  EXPECT_NEAR(component(nominal, R, 2, 2), 1e3, 1e-9);
  // full retention keeps all of the shear, none keeps 1 - d of it
  frame_of(R, 1.0, 0.0, 0.0, frame);
  degrade_fixed_cracks<3>(effective, frame, 1.0, nominal);
  EXPECT_NEAR(component(nominal, R, 0, 0), 0.0, 1e-9);
  EXPECT_NEAR(component(nominal, R, 0, 1), 1.5e3, 1e-9);
  degrade_fixed_cracks<3>(effective, frame, 0.0, nominal);
  EXPECT_NEAR(component(nominal, R, 0, 1), 0.0, 1e-9);
  EXPECT_NEAR(component(nominal, R, 0, 2), 0.0, 1e-9);
  EXPECT_NEAR(component(nominal, R, 1, 2), 0.6e3, 1e-9);
}

// A crack pressed shut carries its compression and its shear in full, however damaged.
TEST(FixedCrack, ClosedCrackCarriesEverything)
{
  const double axis[3] = {0.0, 0.0, 1.0};
  double R[3][3];
  rotation(axis, 0.3, R);
  const double effective[6] = {-3e3, 1e3, 0.0, 0.5e3, 0.0, 0.0};
  // plane 1 of the frame sees compression, and shear
  ASSERT_LT(component(effective, R, 0, 0), 0.0);
  ASSERT_GT(std::fabs(component(effective, R, 0, 1)), 100.0);
  double frame[CRACK_FRAME_SIZE], nominal[6];
  frame_of(R, 1.0, 0.0, 0.0, frame);
  degrade_fixed_cracks<3>(effective, frame, 0.0, nominal);
  for (int c = 0; c < 6; c++) EXPECT_NEAR(nominal[c], effective[c], 1e-9) << c;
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
  degrade_fixed_cracks<3>(effective, frame, 0.5, nominal);

  // Q s Q^T and the frame Q R
  auto turn = [&](const double s[6], double out[6]) {
    double m[3][3], t[3][3];
    to_matrix(s, m);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) {
        t[i][j] = 0.0;
        for (int a = 0; a < 3; a++)
          for (int b = 0; b < 3; b++) t[i][j] += Q[i][a] * m[a][b] * Q[j][b];
      }
    out[XX] = t[0][0], out[YY] = t[1][1], out[ZZ] = t[2][2];
    out[XY] = t[0][1], out[XZ] = t[0][2], out[YZ] = t[1][2];
  };
  double QR[3][3];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      QR[i][j] = 0.0;
      for (int a = 0; a < 3; a++) QR[i][j] += Q[i][a] * R[a][j];
    }
  double turned_effective[6], turned_nominal[6], frame_turned[CRACK_FRAME_SIZE], nominal_turned[6];
  turn(effective, turned_effective);
  turn(nominal, turned_nominal);
  frame_of(QR, 0.8, 0.3, 0.0, frame_turned);
  degrade_fixed_cracks<3>(turned_effective, frame_turned, 0.5, nominal_turned);
  for (int c = 0; c < 6; c++) EXPECT_NEAR(nominal_turned[c], turned_nominal[c], 1e-9 * 5e3) << c;
}

// The first crack fixes the frame on the principal axes; each plane then softens on its own
// normal stress, by the crack band's law, and a tension that later grows across another
// plane cracks that plane too (no stress locked in past the strength).
TEST(FixedCrack, EachPlaneSoftensOnItsOwnNormalStress)
{
  const CrackBand band(SofteningLaw::LINEAR, E, SIGMA_T, 0.02, 1e-3);
  double frame[CRACK_FRAME_SIZE] = {0.0};
  // below the strength nothing happens and no frame is fixed
  const double low[6] = {3.9e3, 1e3, 0.0, 0.0, 0.0, 0.0};
  FixedCrackStep step = soften_fixed_cracks<3>(band, low, frame, HUGE_VAL);
  EXPECT_EQ(step.damage, 0.0);
  EXPECT_FALSE(frame_fixed(frame));

  // tension along a tilted axis: the frame's first normal is that axis, its others the
  // other principal axes
  const double axis[3] = {0.0, 0.3, 1.0};
  double R[3][3];
  rotation(axis, 0.5, R);
  const double uniaxial[3] = {5e3, 1e3, -2e3};
  double effective[6];
  rotated_diagonal(uniaxial, R, effective);
  step = soften_fixed_cracks<3>(band, effective, frame, HUGE_VAL);
  ASSERT_TRUE(frame_fixed(frame));
  EXPECT_NEAR(std::fabs(frame[NORMAL1] * R[0][0] + frame[NORMAL1 + 1] * R[1][0] +
                        frame[NORMAL1 + 2] * R[2][0]),
              1.0, 1e-12);
  const double d1 = band.damage(5e3 / E);
  EXPECT_NEAR(frame[PLANE_DAMAGE], d1, 1e-14);
  EXPECT_EQ(frame[PLANE_DAMAGE + 1], 0.0);
  EXPECT_NEAR(step.damage, d1, 1e-14);

  // the tension then turns to the frame's second normal and grows past the strength: that
  // plane cracks by its own normal stress; the first keeps its damage (the history)
  const double across[3] = {0.0, 6e3, 0.0};
  rotated_diagonal(across, R, effective);
  step = soften_fixed_cracks<3>(band, effective, frame, HUGE_VAL);
  const double d2 = band.damage(6e3 / E);
  EXPECT_NEAR(frame[PLANE_DAMAGE], d1, 1e-14);
  EXPECT_NEAR(frame[PLANE_DAMAGE + 1], d2, 1e-12);
  EXPECT_NEAR(step.damage, std::fmax(d1, d2), 1e-12);
  double nominal[6];
  degrade_fixed_cracks<3>(effective, frame, 1.0, nominal);
  EXPECT_NEAR(component(nominal, R, 1, 1), (1.0 - d2) * 6e3, 1e-9);
  EXPECT_NEAR(component(nominal, R, 1, 1), band.stress(6e3 / E), 1e-9);

  // under a bound each plane grows by at most one step's increment
  double slow[CRACK_FRAME_SIZE] = {0.0};
  rotated_diagonal(uniaxial, R, effective);
  step = soften_fixed_cracks<3>(band, effective, slow, 1e-3);
  EXPECT_TRUE(step.cracking);
  EXPECT_NEAR(slow[PLANE_DAMAGE], damage_at_strength(5e3, SIGMA_T), 1e-14);
}

// In 2D the frame lies in the plane and only its two in-plane planes crack: an
// out-of-plane tension (plane strain's) is left alone.
TEST(FixedCrack, PlaneStrainCracksInPlaneOnly)
{
  const CrackBand band(SofteningLaw::LINEAR, E, SIGMA_T, 0.02, 1e-3);
  const double effective[6] = {5e3, -1e3, 8e3, 2e3, 0.0, 0.0};
  double frame[CRACK_FRAME_SIZE] = {0.0};
  soften_fixed_cracks<2>(band, effective, frame, HUGE_VAL);
  ASSERT_TRUE(frame_fixed(frame));
  EXPECT_EQ(frame[NORMAL1 + 2], 0.0);
  EXPECT_EQ(frame[NORMAL2 + 2], 0.0);
  EXPECT_EQ(frame[PLANE_DAMAGE + 2], 0.0);
  // the in-plane principal stress cracks plane 1
  double largest, smallest;
  principal_in_plane(effective, largest, smallest);
  EXPECT_NEAR(frame[PLANE_DAMAGE], band.damage(largest / E), 1e-12);
  double nominal[6];
  degrade_fixed_cracks<2>(effective, frame, 0.0, nominal);
  EXPECT_EQ(nominal[ZZ], effective[ZZ]);
  double rotating[6];
  degrade_tension<2>(effective, frame[PLANE_DAMAGE], rotating);
  // a frame on the principal axes with one plane cracked: the rotating split, to round-off
  for (int c = 0; c < 6; c++) EXPECT_NEAR(nominal[c], rotating[c], 1e-9 * largest_abs(effective));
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
  EXPECT_TRUE(fixed_cracks_lag<3>(band, effective, frame, increment));
  int steps = 0;
  for (; steps < 10000; steps++) {
    const FixedCrackStep step = soften_fixed_cracks<3>(band, effective, frame, increment);
    double after[CRACK_FRAME_SIZE];
    for (int k = 0; k < CRACK_FRAME_SIZE; k++) after[k] = frame[k];
    EXPECT_EQ(fixed_cracks_lag<3>(band, effective, frame, increment), step.cracking) << steps;
    for (int k = 0; k < CRACK_FRAME_SIZE; k++) EXPECT_EQ(frame[k], after[k]);    // unchanged
    if (!step.cracking) break;
  }
  // the first step to 1 - sigma_t / sigma_1 = 1/3, then 1e-3 a step: after i more, d = 1/3 +
  // i 1e-3, which stops cracking at the first i with 10/27 - d <= 1e-3, i = 37
  EXPECT_EQ(steps, 37);
  soften_fixed_cracks<3>(band, effective, frame, increment);
  EXPECT_NEAR(frame[PLANE_DAMAGE], band.damage(6e3 / E), 1e-12);
  EXPECT_FALSE(fixed_cracks_lag<3>(band, effective, frame, increment));
}
