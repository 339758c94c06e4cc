// Unit tests of the regularised damage (crack band), its tension-only degradation, the
// crossing rule by which cracks cut pairs, and the pair tensor of the momentum equation.

#include "sph_crack.h"
#include "sph_damage.h"
#include "sph_elastic.h"
#include "sph_momentum.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace LAMMPS_NS::SPHSoil;
using sph_soil_test::rotated_diagonal;
using sph_soil_test::rotation;

namespace {
constexpr double E = 4.0e6, SIGMA_T = 4.0e3;    // the paper's soil

// the work of the uniaxial curve up to strain eps, by the trapezoidal rule on each side of
// the peak (the kink there)
double work_to(const CrackBand &band, double eps, int n = 200000)
{
  double work = 0.0;
  const double k0 = band.onset();
  const double pieces[2][2] = {{0.0, eps < k0 ? eps : k0}, {k0, eps}};
  for (const auto &piece : pieces) {
    const double from = piece[0], to = piece[1];
    if (!(to > from)) continue;
    double previous = band.stress(from);
    for (int k = 1; k <= n; k++) {
      const double e = from + (to - from) * k / n, s = band.stress(e);
      work += 0.5 * (s + previous) * (to - from) / n;
      previous = s;
    }
  }
  return work;
}
}    // namespace

TEST(CrackBand, PeakAtTheStrengthForBothLaws)
{
  for (auto law : {SofteningLaw::LINEAR, SofteningLaw::EXPONENTIAL}) {
    const CrackBand band(law, E, SIGMA_T, 0.5, 1e-3);
    const double k0 = SIGMA_T / E;
    EXPECT_DOUBLE_EQ(band.onset(), k0);
    EXPECT_EQ(band.damage(0.5 * k0), 0.0);
    EXPECT_EQ(band.damage(k0), 0.0);
    EXPECT_NEAR(band.stress(k0), SIGMA_T, 1e-9 * SIGMA_T);
    // softening right after the peak: no stress above sigma_t anywhere
    for (double f : {1.001, 1.1, 2.0, 10.0, 100.0}) EXPECT_LT(band.stress(f * k0), SIGMA_T);
  }
}

TEST(CrackBand, DissipatesTheFractureEnergyPerBandWidth)
{
  // the whole curve encloses g_f = G_f / l_c, for every G_f and band width that does not
  // snap back; the linear law reaches zero stress at kappa_f = 2 g_f / sigma_t
  for (auto law : {SofteningLaw::LINEAR, SofteningLaw::EXPONENTIAL})
    for (double gf : {0.1, 0.5, 5.0})
      for (double lc : {0.25e-3, 1e-3, 4e-3}) {
        const CrackBand band(law, E, SIGMA_T, gf, lc);
        ASSERT_FALSE(band.snaps_back());
        const double density = gf / lc;
        const double end = law == SofteningLaw::LINEAR ? 2.0 * density / SIGMA_T
                                                       : 60.0 * density / SIGMA_T;
        EXPECT_NEAR(work_to(band, end), density, 1e-5 * density) << gf << " " << lc;
        EXPECT_NEAR(band.dissipated(end), density, 1e-9 * density);
        if (law == SofteningLaw::LINEAR) {
          EXPECT_EQ(band.damage(end), 1.0);
          EXPECT_EQ(band.stress(1.5 * end), 0.0);
        }
      }
}

TEST(CrackBand, DissipationIsWorkLessTheElasticEnergyGivenBack)
{
  for (auto law : {SofteningLaw::LINEAR, SofteningLaw::EXPONENTIAL}) {
    const CrackBand band(law, E, SIGMA_T, 0.5, 1e-3);
    for (double f : {1.5, 5.0, 30.0}) {
      const double kappa = f * band.onset();
      const double expected = work_to(band, kappa) - 0.5 * band.stress(kappa) * kappa;
      EXPECT_NEAR(band.dissipated(kappa), expected, 1e-5 * expected);
    }
  }
}

TEST(CrackBand, HistoryInvertsTheDamageLaw)
{
  for (auto law : {SofteningLaw::LINEAR, SofteningLaw::EXPONENTIAL}) {
    const CrackBand band(law, E, SIGMA_T, 0.5, 1e-3);
    double previous = 0.0;
    for (double f : {1.0001, 1.01, 1.5, 3.0, 20.0, 100.0}) {
      const double kappa = f * band.onset(), d = band.damage(kappa);
      EXPECT_GT(d, previous);    // strictly increasing: d is the history
      previous = d;
      if (d < 1.0) {
        EXPECT_NEAR(band.history(d), kappa, 1e-10 * kappa);
      }
    }
  }
}

TEST(CrackBand, SoftenedShareIsTheStrengthLostAndTheOpeningOverTheCritical)
{
  for (auto law : {SofteningLaw::LINEAR, SofteningLaw::EXPONENTIAL}) {
    const CrackBand band(law, E, SIGMA_T, 0.5, 1e-3);
    EXPECT_EQ(band.softened_share(0.5 * band.onset()), 0.0);
    for (double f : {1.01, 1.5, 3.0, 20.0, 100.0}) {
      const double kappa = f * band.onset();
      EXPECT_NEAR(band.softened_share(kappa), 1.0 - band.stress(kappa) / SIGMA_T, 1e-12);
    }
  }
  // linear law: bands of different widths opened by the same w lose the same share, w / w_c,
  // while their damage differs; the band strains by w / l_c beyond its elastic strain
  const double gf = 0.02, critical_opening = 2.0 * gf / SIGMA_T;
  for (double share : {0.3, 0.9, 0.99}) {
    const double widths[2] = {1e-3, 0.25e-3};
    double damages[2];
    for (int k = 0; k < 2; k++) {
      const double lc = widths[k];
      const CrackBand band(SofteningLaw::LINEAR, E, SIGMA_T, gf, lc);
      const double opening = share * critical_opening;
      // the band's strain: its elastic part at the stress it still carries plus w / l_c
      const double kappa = (1.0 - share) * band.onset() + opening / lc;
      EXPECT_NEAR(band.softened_share(kappa), share, 1e-12) << lc;
      damages[k] = band.damage(kappa);
    }
    EXPECT_LT(damages[0], damages[1]) << share;
  }
  // a band fully failed (d = 1, which the exponential law reaches in round-off) has lost all
  // its strength and dissipated its whole g_f
  for (auto law : {SofteningLaw::LINEAR, SofteningLaw::EXPONENTIAL}) {
    const CrackBand band(law, E, SIGMA_T, 0.02, 1.7e-3);
    EXPECT_EQ(band.softened_share(band.history(1.0)), 1.0);
    EXPECT_DOUBLE_EQ(band.dissipated(band.history(1.0)), band.energy_per_volume());
  }
  const CrackBand exponential(SofteningLaw::EXPONENTIAL, E, SIGMA_T, 0.02, 1.7e-3);
  EXPECT_EQ(exponential.damage(0.2), 1.0);    // d = 1 in double precision at kappa = 0.2
  // the damage that counts as cracked under the paper's rule, d = 0.99, leaves strength in a
  // band (a band as wide as dx here)
  // linear law: d = 1 - kappa_0 / kappa (kappa_f - kappa) / (kappa_f - kappa_0), so
  // kappa = kappa_f kappa_0 / (kappa_f - d (kappa_f - kappa_0)) and the share lost is
  // (kappa - kappa_0) / (kappa_f - kappa_0), with kappa_0 = sigma_t / E, kappa_f = 2 g_f / sigma_t
  for (double width : {1e-3, 0.25e-3}) {
    const CrackBand band(SofteningLaw::LINEAR, E, SIGMA_T, 0.02, width);
    const double kappa0 = SIGMA_T / E, kappaf = 2.0 * 0.02 / width / SIGMA_T;
    const double kappa = kappaf * kappa0 / (kappaf - 0.99 * (kappaf - kappa0));
    const double share = (kappa - kappa0) / (kappaf - kappa0);
    EXPECT_NEAR(band.softened_share(band.history(0.99)), share, 1e-12) << width;
    EXPECT_NEAR(band.damage(kappa), 0.99, 1e-12) << width;    // the law itself at that kappa
    EXPECT_LT(share, 0.95) << width;    // strength is left: 0.908 at 1 mm, 0.712 at 0.25 mm
  }
}

TEST(CrackBand, SnapBackBeyondTwiceTheCharacteristicLength)
{
  const double gf = 0.5, lch = CrackBand::characteristic_length(E, SIGMA_T, gf);
  EXPECT_NEAR(lch, E * gf / (SIGMA_T * SIGMA_T), 1e-15);
  for (auto law : {SofteningLaw::LINEAR, SofteningLaw::EXPONENTIAL}) {
    EXPECT_FALSE(CrackBand(law, E, SIGMA_T, gf, 1.99 * lch).snaps_back());
    EXPECT_TRUE(CrackBand(law, E, SIGMA_T, gf, 2.01 * lch).snaps_back());
  }
}

TEST(TensionOnly, CompressionKeepsTheIntactStress)
{
  const double axis[3] = {0.3, -1.0, 0.6};
  double Q[3][3];
  rotation(axis, 0.9, Q);
  const double l[3] = {3000.0, -2000.0, -5000.0}, expected_l[3] = {3000.0 * 0.25, -2000.0, -5000.0};
  double s[6], out[6], expected[6];
  rotated_diagonal(l, Q, s);
  rotated_diagonal(expected_l, Q, expected);
  degrade_tension<3>(s, 0.75, out);
  for (int c = 0; c < 6; c++) EXPECT_NEAR(out[c], expected[c], 1e-9 * 5000.0);
  // wholly compressive: untouched by any damage
  const double comp[3] = {-1.0, -2000.0, -5000.0};
  rotated_diagonal(comp, Q, s);
  degrade_tension<3>(s, 1.0, out);
  for (int c = 0; c < 6; c++) EXPECT_EQ(out[c], s[c]);
}

// The energy a damaged particle gives back unloading at fixed damage, 1/2 sigma:eps with
// eps = C^-1 sigma_eff from Young's modulus and Poisson's ratio: (1 - d) of the intact
// energy in uniaxial tension, all of it for a closed crack.
TEST(TensionOnly, StoredEnergyIsHalfTheCarriedStressOnTheStrain)
{
  const double nu = 0.2, K = E / (3.0 * (1.0 - 2.0 * nu)), G = E / (2.0 * (1.0 + nu));
  // 1/2 carried : eps, eps = ((1 + nu) sigma_eff - nu tr(sigma_eff) I) / E
  auto half_work = [nu](const double carried[6], const double eff[6]) {
    const double trace_eff = eff[XX] + eff[YY] + eff[ZZ];
    double work = 0.0;
    for (int c = 0; c < 6; c++) {
      const double strain = ((1.0 + nu) * eff[c] - (c < 3 ? nu * trace_eff : 0.0)) / E;
      work += (c < 3 ? 1.0 : 2.0) * carried[c] * strain;
    }
    return 0.5 * work;
  };
  const double d = 0.75, sig = 3000.0, scale = 5000.0 * 5000.0 / E;
  const double axis[3] = {0.3, -1.0, 0.6};
  double Q[3][3], eff[6], carried[6];
  rotation(axis, 0.9, Q);
  const double uniaxial[3] = {sig, 0.0, 0.0};
  rotated_diagonal(uniaxial, Q, eff);
  degrade_tension<3>(eff, d, carried);
  EXPECT_NEAR(stress_work_density(carried, eff, K, G), (1.0 - d) * sig * sig / (2.0 * E),
              1e-12 * scale);
  // the energy of the carried stress alone misses a share d of it
  EXPECT_NEAR(strain_energy_density(carried, K, G), (1.0 - d) * (1.0 - d) * sig * sig / (2.0 * E),
              1e-12 * scale);

  // closed (wholly compressive), and tension along one axis with compression along the others
  const double closed[3] = {-1.0, -2000.0, -5000.0}, mixed[3] = {3000.0, -2000.0, -5000.0};
  for (const double *state : {closed, mixed}) {
    rotated_diagonal(state, Q, eff);
    degrade_tension<3>(eff, d, carried);
    EXPECT_NEAR(stress_work_density(carried, eff, K, G), half_work(carried, eff), 1e-12 * scale);
  }
}

TEST(TensionOnly, InPlaneOnlyIn2D)
{
  const double theta = 0.4, c = std::cos(theta), sn = std::sin(theta);
  const double s1 = 5000.0, s2 = -1000.0;
  const double s[6] = {s1 * c * c + s2 * sn * sn, s1 * sn * sn + s2 * c * c, 7000.0,
                       (s1 - s2) * c * sn, 0.0, 0.0};
  double out[6];
  degrade_tension<2>(s, 1.0, out);
  EXPECT_NEAR(out[XX], s2 * sn * sn, 1e-9);
  EXPECT_NEAR(out[YY], s2 * c * c, 1e-9);
  EXPECT_NEAR(out[XY], -s2 * c * sn, 1e-9);
  EXPECT_EQ(out[ZZ], 7000.0);    // the out-of-plane stress of plane strain stays
}

TEST(Soften, DamageFollowsTheLargestPrincipalEffectiveStress)
{
  const CrackBand band(SofteningLaw::LINEAR, E, SIGMA_T, 0.5, 1e-3);
  const double axis[3] = {1.0, 2.0, -1.0};
  double Q[3][3], s[6];
  rotation(axis, 0.7, Q);
  const double below[3] = {3999.0, 3000.0, -1e4};
  rotated_diagonal(below, Q, s);
  EXPECT_EQ(soften<3>(band, s, 0.0), 0.0);
  const double above[3] = {8000.0, 3000.0, -1e4};
  rotated_diagonal(above, Q, s);
  const double d = soften<3>(band, s, 0.0);
  EXPECT_NEAR(d, band.damage(8000.0 / E), 1e-9);
  // no healing: a lower stress leaves the damage
  rotated_diagonal(below, Q, s);
  EXPECT_EQ(soften<3>(band, s, d), d);
  // 2D: the in-plane principal stress, not sigma_zz
  const double planar[6] = {6000.0, 0.0, 9e4, 0.0, 0.0, 0.0};
  EXPECT_NEAR(soften<2>(band, planar, 0.0), band.damage(6000.0 / E), 1e-12);
}

TEST(CrackSpeed, SofteningGrowsAtMostTheBoundAStepAndNeverCarriesMoreThanTheStrength)
{
  // a band 1 mm wide (G_f 0.02 J/m^2: kappa_f = 0.01) at twice its strength, whose crack band
  // damage is 5/9; bounded to 0.01 a step (0.1 m/s, steps of 1e-4 s)
  const CrackBand band(SofteningLaw::LINEAR, E, SIGMA_T, 0.02, 1e-3);
  const double increment = 0.1 * 1e-4 / 1e-3;
  const double axis[3] = {1.0, -2.0, 0.5};
  const double principal[3] = {2.0 * SIGMA_T, 1000.0, -3000.0};
  double Q[3][3], s[6];
  rotation(axis, 0.4, Q);
  rotated_diagonal(principal, Q, s);
  const double target = soften<3>(band, s, 0.0);
  ASSERT_NEAR(target, 5.0 / 9.0, 1e-12);
  // the first step takes the damage at which it carries its strength, 1/2; then it softens
  // by the bound a step to the crack band's value
  double d = soften_step<3>(band, s, 0.0, increment).damage;
  EXPECT_NEAR(d, 0.5, 1e-12);
  EXPECT_NEAR((1.0 - d) * 2.0 * SIGMA_T, SIGMA_T, 1e-9);
  int steps = 1;
  while (d < target && steps < 100) {
    const double next = soften_step<3>(band, s, d, increment).damage;
    EXPECT_LE(next - d, increment * (1.0 + 1e-12));
    d = next;
    steps++;
  }
  EXPECT_EQ(steps, 7);    // 0.5, 0.51, ..., 0.55, then 5/9
  EXPECT_EQ(d, target);
  // a particle that unloads keeps its damage
  const double below[3] = {0.5 * SIGMA_T, 0.0, 0.0};
  rotated_diagonal(below, Q, s);
  EXPECT_EQ(soften_step<3>(band, s, 0.3, increment).damage, 0.3);
  // 2D: the in-plane principal stress, not sigma_zz
  const double planar[6] = {2.0 * SIGMA_T, 0.0, 9e4, 0.0, 0.0, 0.0};
  EXPECT_NEAR(soften_step<2>(band, planar, 0.0, increment).damage, 0.5, 1e-12);
  // no bound: the crack band alone
  EXPECT_EQ(soften_step<2>(band, planar, 0.0, HUGE_VAL).damage, soften<2>(band, planar, 0.0));
  // over both laws and a sweep of stresses: between the damage at the strength and the crack
  // band's, never less than before, and the carried stress at most the strength
  for (auto law : {SofteningLaw::LINEAR, SofteningLaw::EXPONENTIAL}) {
    const CrackBand swept(law, E, SIGMA_T, 0.02, 1e-3);
    for (double ratio = 0.5; ratio < 20.0; ratio *= 1.17) {
      const double uniaxial[6] = {ratio * SIGMA_T, 0.0, 0.0, 0.0, 0.0, 0.0};
      for (double before : {0.0, 0.2, 0.7}) {
        const double full = soften<3>(swept, uniaxial, before);
        const double next = soften_step<3>(swept, uniaxial, before, increment).damage;
        EXPECT_GE(next, before);
        EXPECT_LE(next, full);
        // the principal stress of the eigensolver: the given one to round-off
        const double at_strength = damage_at_strength(ratio * SIGMA_T, SIGMA_T);
        EXPECT_GE(next, at_strength - 1e-12);
        EXPECT_LE((1.0 - next) * ratio * SIGMA_T, SIGMA_T * (1.0 + 1e-12));
        // more than one step's growth only up to the damage at the strength
        if (next > before + increment * (1.0 + 1e-12)) {
          EXPECT_NEAR(next, at_strength, 1e-12);
        }
      }
    }
  }
  EXPECT_EQ(rate_bounded(0.3, 0.9, 0.05, 0.0), 0.35);
  EXPECT_EQ(rate_bounded(0.3, 0.9, 0.05, 0.6), 0.6);
  EXPECT_EQ(rate_bounded(0.3, 0.33, 0.05, 0.0), 0.33);
}

TEST(NonlocalOnset, CarriedOpeningStressIsTheLargestPrincipalOfTheDegradedStress)
{
  const double axis[3] = {-0.4, 1.0, 0.8};
  double Q[3][3], s[6], nominal[6];
  rotation(axis, 1.1, Q);
  const double l[3] = {6000.0, 3000.0, -1e4};
  rotated_diagonal(l, Q, s);
  for (const double d : {0.0, 0.4, 1.0}) {
    degrade_tension<3>(s, d, nominal);
    const double expected = (1.0 - d) * 6000.0;
    EXPECT_NEAR(carried_opening_stress<3>(s, d, true), expected, 1e-9 * 6000.0);
    EXPECT_NEAR(largest_principal(nominal), expected, 1e-9 * 6000.0);
  }
  // the paper's rule: the stress is what the particle carries
  EXPECT_NEAR(carried_opening_stress<3>(s, 0.4, false), 6000.0, 1e-9 * 6000.0);
  // under compression the damage takes nothing off
  const double comp[3] = {-500.0, -2000.0, -1e4};
  rotated_diagonal(comp, Q, s);
  EXPECT_NEAR(carried_opening_stress<3>(s, 0.7, true), -500.0, 1e-9 * 1e4);
  // 2D: the in-plane principal stress, not the plane-strain sigma_zz
  const double planar[6] = {2000.0, -1000.0, 9e4, 0.0, 0.0, 0.0};
  EXPECT_NEAR(carried_opening_stress<2>(planar, 0.5, true), 1000.0, 1e-12);
}

TEST(NonlocalOnset, BellWeightFallsFromOneAtTheCentreToZeroAtTheRadius)
{
  const double R = 3e-3, inv = 1.0 / (R * R);
  EXPECT_EQ(bell_weight(0.0, inv), 1.0);
  EXPECT_NEAR(bell_weight(0.25 * R * R, inv), 0.5625, 1e-15);    // (1 - 1/4)^2 at R/2
  EXPECT_EQ(bell_weight(R * R, inv), 0.0);
  EXPECT_EQ(bell_weight(4.0 * R * R, inv), 0.0);    // beyond R, not (1 - 4)^2
}

TEST(NonlocalOnset, TheGateHoldsOnlyIntactParticlesBelowTheAveragedStrength)
{
  EXPECT_FALSE(onset_allowed(0.0, 0.999 * SIGMA_T, SIGMA_T));
  EXPECT_TRUE(onset_allowed(0.0, SIGMA_T, SIGMA_T));
  // a crack that has started goes on by its own strain whatever the average
  EXPECT_TRUE(onset_allowed(0.05, 0.0, SIGMA_T));
}

TEST(LargestPrincipal, AgreesWithJacobi)
{
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 2000; trial++) {
    double s[6], lambda[3], V[3][3];
    for (double &c : s) c = 1e4 * u(gen);
    eigen_decompose(s, lambda, V);
    EXPECT_NEAR(largest_principal(s), lambda[0], 1e-8 * 3e4);
  }
  const double diagonal[6] = {5.0, 5.0, 5.0, 0.0, 0.0, 0.0};
  EXPECT_EQ(largest_principal(diagonal), 5.0);
}

TEST(PositivePartInPlane, AgreesWithThe3DPartOfABlockDiagonalTensor)
{
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 2000; trial++) {
    const double s[6] = {1e4 * u(gen), 1e4 * u(gen), -5e4, 1e4 * u(gen), 0.0, 0.0};
    double planar[6], full[6];
    positive_part_in_plane(s, planar);
    positive_part(s, full);    // sigma_zz < 0 adds nothing
    for (int c = 0; c < 6; c++) EXPECT_NEAR(planar[c], full[c], 1e-8 * 3e4);
  }
}

TEST(CrackCut, OpenCracksCutClosedOnesDoNot)
{
  EXPECT_EQ(crack_band_cut(0.0, 5e3, SIGMA_T), 0.0);
  EXPECT_EQ(crack_band_cut(1.0, 2.0 * SIGMA_T, SIGMA_T), 1.0);
  // d = 0.8 at twice the strength carries 0.4 sigma_t: the softening took 60 % of it
  EXPECT_DOUBLE_EQ(crack_band_cut(0.8, 2.0 * SIGMA_T, SIGMA_T), 0.6);
  EXPECT_DOUBLE_EQ(crack_band_cut(0.8, 0.5 * SIGMA_T, SIGMA_T), 0.9 * 0.5);    // closing
  EXPECT_DOUBLE_EQ(crack_band_cut(1.0, 0.5 * SIGMA_T, SIGMA_T), 0.5);          // closing
  EXPECT_EQ(crack_band_cut(1.0, -100.0, SIGMA_T), 0.0);                  // closed
}

TEST(CrackCut, CrossingOfACrackedLayerOnALattice)
{
  // a cracked layer x = 0 with cut 1: an intact particle at x = -1 sees the cut rise along
  // +x, one at x = +1 along -x
  const double left[3] = {2.0, 0.0, 0.0}, right[3] = {-2.0, 0.0, 0.0};
  const double across[3] = {2.0, 0.0, 0.0}, diagonal[3] = {2.0, 1.0, 1.0};
  EXPECT_EQ(crossing_cut(left, 1.0, right, 1.0, across), 1.0);
  EXPECT_EQ(crossing_cut(left, 1.0, right, 0.6, diagonal), 0.6);    // the smaller of the two
  // parallel to the crack face, or away from it: not cut
  const double along[3] = {0.0, 1.0, 0.0}, away[3] = {-1.0, 0.0, 0.0};
  EXPECT_EQ(crossing_cut(left, 1.0, left, 1.0, along), 0.0);
  EXPECT_EQ(crossing_cut(left, 1.0, left, 1.0, away), 0.0);
  // a steep pair (63 degrees off the gradient) is not cut
  const double steep[3] = {1.0, 2.0, 0.0};
  EXPECT_EQ(crossing_cut(left, 1.0, right, 1.0, steep), 0.0);
  const double none[3] = {0.0, 0.0, 0.0};
  EXPECT_EQ(crossing_cut(none, 0.0, right, 1.0, across), 0.0);
}

TEST(CrackCut, PairWeight)
{
  EXPECT_EQ(pair_weight(0.0, 0.0, 0.0), 1.0);    // out of any crack
  // an intact particle beside an open crack sees nothing across it
  EXPECT_EQ(pair_weight(0.0, 0.0, 1.0), 0.0);
  EXPECT_EQ(pair_weight(0.0, 1.0, 0.0), 0.0);    // nor the fully cracked particle itself
  // seeing past none of its own cut (cut yes), a particle sees 1 - max(c_b, X)
  EXPECT_DOUBLE_EQ(pair_weight(0.0, 0.6, 0.3), 0.4);
  EXPECT_DOUBLE_EQ(pair_weight(0.0, 0.2, 0.7), 0.3);
  // under cut through a cracked particle keeps the far face and its cracked neighbours in
  // view in proportion to its own cut, so that its strain follows the opening to the end
  EXPECT_DOUBLE_EQ(pair_weight(0.4, 0.0, 1.0), 0.4);
  EXPECT_EQ(pair_weight(1.0, 0.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(pair_weight(0.5, 0.6, 0.0), 0.7);    // a crack between two cracked ones
  EXPECT_EQ(pair_weight(1.0, 0.7, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(pair_weight(0.5, 0.2, 0.8), 0.6);
}

TEST(MomentumPairTensor, IntactPairIsTheSymmetricSPHForm)
{
  double ta[NTERMS], tb[NTERMS];
  for (int k = 0; k < NTERMS; k++) {
    ta[k] = 1.0 + k;
    tb[k] = 0.5 - 0.1 * k;
  }
  double t[3][3], cut[3][3];
  momentum_pair_tensor<3, 1, 0>(ta, tb, 0.25, 0.4, 1.0, 1.0, 1.0, t);
  // a cracked pair with full weights is the same pair
  momentum_pair_tensor<3, 1, 1>(ta, tb, 0.25, 0.4, 1.0, 1.0, 1.0, cut);
  constexpr int slot[3][3] = {{XX, XY, XZ}, {XY, YY, YZ}, {XZ, YZ, ZZ}};
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) {
      const double expected = ta[PTERM + 3 * a + b] + tb[PTERM + 3 * a + b] - (a == b ? 0.25 : 0.0) +
          0.4 * (ta[RTERM + slot[a][b]] + tb[RTERM + slot[a][b]]);
      EXPECT_DOUBLE_EQ(t[a][b], expected);
      EXPECT_DOUBLE_EQ(cut[a][b], expected);
    }
  // an intact particle across an open crack: only the cracked particle's stress
  momentum_pair_tensor<3, 0, 1>(ta, tb, 0.0, 0.0, 0.0, 1.0, 0.0, cut);
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) EXPECT_DOUBLE_EQ(cut[a][b], tb[PTERM + 3 * a + b]);
}

TEST(MirroredPairSum, EqualsTheSumOfThePairTensors)
{
  // a particle and three virtual particles that mirror its terms, each pair with its own
  // kernel gradient, viscosity and artificial stress factor: the three sums give the force
  // that the pair tensors give pair by pair
  double terms[NTERMS];
  for (int k = 0; k < NTERMS; k++) terms[k] = 0.3 + 0.7 * k - 0.05 * k * k;
  const double mass[3] = {1.5, 0.75, 2.0}, viscous[3] = {0.2, -0.1, 0.0};
  const double factor[3] = {0.05, 0.3, -0.02};
  const double gradient[3][3] = {{1.0, -2.0, 0.5}, {0.25, 0.0, -1.5}, {-0.7, 0.4, 0.9}};
  double expected[3] = {0.0, 0.0, 0.0}, sum_a[3] = {}, sum_b[3] = {}, sum_c[3] = {};
  for (int n = 0; n < 3; n++) {
    double t[3][3];
    momentum_pair_tensor<3, 1, 0>(terms, terms, viscous[n], factor[n], 1.0, 1.0, 1.0, t);
    for (int p = 0; p < 3; p++) {
      for (int q = 0; q < 3; q++) expected[p] += mass[n] * t[p][q] * gradient[n][q];
      sum_a[p] += mass[n] * gradient[n][p];
      sum_b[p] += mass[n] * viscous[n] * gradient[n][p];
      sum_c[p] += mass[n] * factor[n] * gradient[n][p];
    }
  }
  double out[3];
  mirrored_pair_sum(terms, sum_a, sum_b, sum_c, out);
  for (int p = 0; p < 3; p++) EXPECT_NEAR(out[p], expected[p], 1e-12 * std::fabs(expected[p]) + 1e-13);
}

TEST(ForceTerms, SplitCarriesTheDegradedStress)
{
  // a particle with damage 0.6 and a uniaxial effective tension carries 0.4 of it, and its
  // artificial stress is that of the carried tension; M = I
  const double eff[6] = {5000.0, -1000.0, 0.0, 0.0, 0.0, 0.0}, rho = 1330.0;
  double terms[NTERMS];
  force_terms<3>(eff, 0.6, true, rho, nullptr, 0.3, terms);
  const double inv = 1.0 / (rho * rho);
  EXPECT_NEAR(terms[PTERM + 0], 0.4 * 5000.0 * inv, 1e-15);
  EXPECT_NEAR(terms[PTERM + 4], -1000.0 * inv, 1e-15);
  EXPECT_NEAR(terms[RTERM + XX], -0.3 * 0.4 * 5000.0 * inv, 1e-15);
  EXPECT_EQ(terms[RTERM + YY], 0.0);
  // without the split (the paper's rule) the stress is carried as it is
  force_terms<3>(eff, 0.6, false, rho, nullptr, 0.3, terms);
  EXPECT_NEAR(terms[PTERM + 0], 5000.0 * inv, 1e-15);
  EXPECT_NEAR(terms[RTERM + XX], -0.3 * 5000.0 * inv, 1e-15);
}
