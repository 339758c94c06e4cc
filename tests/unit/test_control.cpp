// Unit tests of the quasi-static control's law (sph_control.h) and of the ramp's taper
// (sph_ramp.h).

#include "sph_control.h"
#include "sph_ramp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS::SPHSoil;

TEST(ControlLaw, BothLoadAtFullRateAtOrBelowTheLimit)
{
  for (ControlLaw law : {ControlLaw::HOLD, ControlLaw::SCALE}) {
    EXPECT_EQ(withheld_share(law, 0.0, 1e-3), 0.0);
    EXPECT_EQ(withheld_share(law, 0.5e-3, 1e-3), 0.0);
    EXPECT_EQ(withheld_share(law, 1e-3, 1e-3), 0.0);
  }
}

TEST(ControlLaw, HoldWithholdsAllOfTheRateAboveTheLimit)
{
  for (double ratio : {1.0000001e-3, 2e-3, 1.0, 1e6}) EXPECT_EQ(withheld_share(ControlLaw::HOLD, ratio, 1e-3), 1.0);
}

TEST(ControlLaw, ScaleLoadsAtLimitOverRatioOfTheRate)
{
  // the rate left is limit / ratio: half at twice the limit, a thousandth at a thousand times
  EXPECT_DOUBLE_EQ(1.0 - withheld_share(ControlLaw::SCALE, 2e-3, 1e-3), 0.5);
  EXPECT_DOUBLE_EQ(1.0 - withheld_share(ControlLaw::SCALE, 1.0, 1e-3), 1e-3);
  // continuous at the limit, and never all of the rate withheld
  EXPECT_NEAR(withheld_share(ControlLaw::SCALE, 1e-3 * (1.0 + 1e-9), 1e-3), 0.0, 1e-8);
  EXPECT_LT(withheld_share(ControlLaw::SCALE, 1e12, 1e-3), 1.0);
}

TEST(ControlLaw, NamesRoundTrip)
{
  ControlLaw law = ControlLaw::HOLD;
  EXPECT_TRUE(control_law_named("scale", law));
  EXPECT_EQ(law, ControlLaw::SCALE);
  EXPECT_STREQ(control_law_name(law), "scale");
  EXPECT_TRUE(control_law_named("hold", law));
  EXPECT_EQ(law, ControlLaw::HOLD);
  EXPECT_FALSE(control_law_named("Scale", law));
  EXPECT_FALSE(control_law_named("", law));
}

namespace {
// the control's running mean of a sampled signal, as fix sph/shrink keeps it per atom
template <typename Signal> double departure_after(Signal signal, double interval, double memory,
                                                  int samples, double *mean_out = nullptr)
{
  const double weight = running_mean_weight(interval, memory);
  double mean = signal(0.0), departure = 0.0;
  for (int k = 1; k <= samples; k++) {
    const double value = signal(k * interval);
    departure = value - mean;
    mean += weight * departure;
  }
  if (mean_out) *mean_out = mean;
  return departure;
}
}    // namespace

TEST(RunningMean, WeightIsTheSampleIntervalOverTheMemoryAndAtMostOne)
{
  EXPECT_DOUBLE_EQ(running_mean_weight(1e-5, 2e-3), 5e-3);
  EXPECT_EQ(running_mean_weight(2e-3, 2e-3), 1.0);
  EXPECT_EQ(running_mean_weight(1.0, 2e-3), 1.0);
}

TEST(RunningMean, SteadyMotionDepartsFromItsMeanByNothing)
{
  // a layer slipping at a constant rate: its velocity is its own mean
  EXPECT_NEAR(departure_after([](double) { return 3.7e-3; }, 1e-5, 2e-3, 5000), 0.0, 1e-18);
}

TEST(RunningMean, SteadyAccelerationDepartsByItsRateTimesTheMemory)
{
  // v = a t: a running mean updated after each sample advances by a times the interval per
  // sample once settled, which takes a departure of a times the memory
  const double a = 0.4, interval = 1e-5, memory = 2e-3;
  const double departure = departure_after([a](double t) { return a * t; }, interval, memory,
                                           20000);
  EXPECT_NEAR(departure, a * memory, 1e-9 * a * memory);
}

TEST(RunningMean, RingingFasterThanTheMemoryIsCountedWhole)
{
  // a ringing of period P under a memory of 5 P: the mean follows it with an amplitude of
  // 1 / sqrt(1 + (2 pi 5)^2) = 3.2 %, a quarter period behind, so the departure keeps
  // 1 / sqrt(1 + (2 pi 5)^-2) = 99.9 % of the amplitude
  const double period = 1e-3, memory = 5e-3, interval = 1e-5;
  const double omega = 2.0 * 3.14159265358979323846 / period;
  double largest_mean = 0.0, largest_departure = 0.0;
  for (int samples = 40000; samples < 40100; samples++) {
    double mean;
    const double departure = departure_after([omega](double t) { return std::sin(omega * t); },
                                             interval, memory, samples, &mean);
    largest_mean = std::max(largest_mean, std::fabs(mean));
    largest_departure = std::max(largest_departure, std::fabs(departure));
  }
  EXPECT_NEAR(largest_mean, 1.0 / std::sqrt(1.0 + std::pow(omega * memory, 2)), 2e-3);
  EXPECT_NEAR(largest_departure, 1.0 / std::sqrt(1.0 + std::pow(omega * memory, -2)), 2e-3);
}

TEST(LaggedShare, NoSmoothingTakesTheLawsShareAtOnce)
{
  EXPECT_EQ(lagged_share(0.0, 0.75, 1e-4, 0.0), 0.75);
  EXPECT_EQ(lagged_share(0.75, 0.0, 1e-4, 0.0), 0.0);
}

TEST(LaggedShare, RiseOfTheLawsShareIsTakenAtOnce)
{
  // a crack that starts to run (the ratio jumps) cuts the rate at the same check
  EXPECT_EQ(lagged_share(0.0, 1.0, 1e-5, 2e-3), 1.0);
  EXPECT_EQ(lagged_share(0.2, 0.7, 1e-5, 2e-3), 0.7);
  EXPECT_EQ(lagged_share(0.7, 0.7, 1e-5, 2e-3), 0.7);
}

TEST(LaggedShare, FallOfTheLawsShareIsFollowedAsAFirstOrderLag)
{
  // after the law's share falls from 1 to 0 the share withheld at t is (1 - w)^(t/dt), which
  // tends to exp(-t / S) for small w = dt / S: 37 % after S, 5 % after 3 S
  const double interval = 1e-5, smoothing = 2e-3;
  double share = 1.0;
  const int per_time = static_cast<int>(std::lround(smoothing / interval));
  for (int k = 0; k < per_time; k++) share = lagged_share(share, 0.0, interval, smoothing);
  EXPECT_NEAR(share, std::exp(-1.0), 2e-3);
  for (int k = 0; k < 2 * per_time; k++) share = lagged_share(share, 0.0, interval, smoothing);
  EXPECT_NEAR(share, std::exp(-3.0), 2e-3);
  // and it stays within the law's range
  EXPECT_GT(share, 0.0);
  EXPECT_LT(lagged_share(0.2, 0.0, interval, smoothing), 0.2);
}

TEST(LaggedShare, ShareThatBeatsWithARingingIsLoadedWithItsEnvelope)
{
  // the law's share swinging between 0 and 1 every other check (a ratio that crosses the limit
  // twice per period of a fast ringing): the share withheld rises to 1 at each peak and falls
  // by w between them, so the rate moves by w a check, not by the whole swing
  const double interval = 1e-5, smoothing = 2e-3, weight = interval / smoothing;
  double share = 0.0, largest_step = 0.0;
  for (int k = 0; k < 4000; k++) {
    const double next = lagged_share(share, k % 2 ? 1.0 : 0.0, interval, smoothing);
    // after the first peak
    if (k > 1) largest_step = std::max(largest_step, std::fabs(next - share));
    share = next;
  }
  EXPECT_GE(share, 1.0 - weight - 1e-12);
  EXPECT_NEAR(largest_step, weight, 1e-12);
  // a smoothing shorter than the interval between checks is no smoothing
  EXPECT_EQ(lagged_share(1.0, 0.3, 1e-3, 1e-4), 0.3);
}

TEST(RampTaper, NoTaperIsTheLinearRamp)
{
  for (double t : {-1.0, 0.0, 0.013, 0.05, 0.07})
    EXPECT_EQ(tapered_ramp_strain(t, 0.05, 0.05, 0.0),
              0.05 * std::min(1.0, std::max(0.0, t / 0.05)));
}

TEST(RampTaper, RateFallsLinearlyToZeroAndTheTargetComesHalfATaperLater)
{
  const double length = 0.05, target = 0.05, taper = 0.01, rate = target / length;
  const double knee = length - 0.5 * taper, end = length + 0.5 * taper;
  // the ramp's own strain and rate up to the knee, then a rate r (1 - s / T)
  EXPECT_DOUBLE_EQ(tapered_ramp_strain(knee, length, target, taper), rate * knee);
  const double h = 1e-7;    // at the knee the difference straddles it: off by r h / 4T
  for (double s : {0.0, 0.25 * taper, 0.5 * taper, 0.9 * taper}) {
    const double t = knee + s;
    const double slope = (tapered_ramp_strain(t + h, length, target, taper) -
                          tapered_ramp_strain(t - h, length, target, taper)) /
        (2.0 * h);
    EXPECT_NEAR(slope, rate * (1.0 - s / taper), 1e-5 * rate);
  }
  EXPECT_DOUBLE_EQ(tapered_ramp_strain(end, length, target, taper), target);
  EXPECT_EQ(tapered_ramp_strain(end + 1e-3, length, target, taper), target);
  EXPECT_LT(tapered_ramp_strain(end - 1e-4, length, target, taper), target);
}

TEST(RampTaper, ShareOfTheStrainLeftGivesTheTaperedRampInTime)
{
  // a rate r taper_share(remaining) integrated in small steps retraces the tapered ramp in
  // time and reaches its target in finite time, half a taper after the untapered ramp would
  const double length = 0.05, target = 0.05, taper = 0.01, rate = target / length, dt = 1e-6;
  double strain = 0.0, t = 0.0, largest_gap = 0.0;
  while (strain < target && t < 2.0 * length) {
    strain = std::min(target, strain + rate * taper_share(target - strain, rate, taper) * dt);
    t += dt;
    largest_gap =
        std::max(largest_gap, std::fabs(strain - tapered_ramp_strain(t, length, target, taper)));
  }
  EXPECT_EQ(strain, target);
  EXPECT_NEAR(t, length + 0.5 * taper, 2e-3 * taper);
  EXPECT_LT(largest_gap, 1e-3 * target);
  // the whole rate away from the end, none at it, none without a taper
  EXPECT_EQ(taper_share(0.5 * rate * taper, rate, taper), 1.0);
  EXPECT_DOUBLE_EQ(taper_share(0.125 * rate * taper, rate, taper), 0.5);
  EXPECT_EQ(taper_share(0.0, rate, taper), 0.0);
  EXPECT_EQ(taper_share(1e-12, rate, 0.0), 1.0);
}
