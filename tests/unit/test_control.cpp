// Unit tests of the quasi-static control's law (sph_control.h).

#include "sph_control.h"

#include <gtest/gtest.h>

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
