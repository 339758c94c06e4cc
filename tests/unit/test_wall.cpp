// Unit tests of the no-slip extrapolation factor of virtual boundary particles and of the
// traction of an interface that slips.

#include "sph_wall.h"

#include <gtest/gtest.h>

#include <cmath>

using LAMMPS_NS::SPHSoil::no_slip_beta;

TEST(NoSlipBeta, LinearExtrapolationBelowTheCap)
{
  EXPECT_DOUBLE_EQ(no_slip_beta(1.0, 0.2, 1.5), 1.2);
  EXPECT_DOUBLE_EQ(no_slip_beta(2.0, 0.5, 1.5), 1.25);
}

TEST(NoSlipBeta, CappedAtBetaMax)
{
  EXPECT_DOUBLE_EQ(no_slip_beta(0.5e-3, 1.5e-3, 1.5), 1.5);
  EXPECT_DOUBLE_EQ(no_slip_beta(0.0, 1e-3, 1.5), 1.5);
  EXPECT_DOUBLE_EQ(no_slip_beta(-1e-4, 1e-3, 1.5), 1.5);
}

using LAMMPS_NS::SPHSoil::interface_traction;

TEST(InterfaceTraction, ElasticBelowTheStrength)
{
  double offset[3] = {2e-6, -1e-6, 0.0}, traction[3];
  EXPECT_FALSE(interface_traction(offset, 1e8, 1000.0, traction));
  EXPECT_DOUBLE_EQ(traction[0], -200.0);
  EXPECT_DOUBLE_EQ(traction[1], 100.0);
  EXPECT_DOUBLE_EQ(traction[2], 0.0);
  EXPECT_DOUBLE_EQ(offset[0], 2e-6);    // the anchor stays
}

TEST(InterfaceTraction, SlipsAtTheStrengthAlongTheOffset)
{
  // trial traction 5000 along (3, 4)/5: capped at 1000, the anchor dragged to 1/5 of the way
  double offset[3] = {3e-5, 4e-5, 0.0}, traction[3];
  EXPECT_TRUE(interface_traction(offset, 1e8, 1000.0, traction));
  EXPECT_NEAR(traction[0], -600.0, 1e-9);
  EXPECT_NEAR(traction[1], -800.0, 1e-9);
  EXPECT_NEAR(std::hypot(traction[0], traction[1]), 1000.0, 1e-9);
  EXPECT_NEAR(offset[0], 6e-6, 1e-18);
  EXPECT_NEAR(offset[1], 8e-6, 1e-18);
  // the next step from the dragged anchor starts at the strength, no further
  double again[3];
  EXPECT_FALSE(interface_traction(offset, 1e8, 1000.0 * (1 + 1e-12), again));
}

using LAMMPS_NS::SPHSoil::contact_pressure;

TEST(ContactPressure, NoneOutsideTheGap)
{
  EXPECT_EQ(contact_pressure(0.5e-3, 0.25e-3, 1e10), 0.0);
  EXPECT_EQ(contact_pressure(0.25e-3, 0.25e-3, 1e10), 0.0);
}

TEST(ContactPressure, LinearInTheGapAndBehindThePlane)
{
  EXPECT_DOUBLE_EQ(contact_pressure(0.15e-3, 0.25e-3, 1e10), 1e6);
  EXPECT_DOUBLE_EQ(contact_pressure(0.0, 0.25e-3, 1e10), 2.5e6);
  EXPECT_DOUBLE_EQ(contact_pressure(-0.1e-3, 0.25e-3, 1e10), 3.5e6);
}
