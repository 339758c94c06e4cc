// Unit tests of the drying physics (sph_moisture.h) against the analytic values.

#include "sph_moisture.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace LAMMPS_NS::SPHSoil;

namespace {
// dw_a/dt = -(1/m_a) sum_b c_ab (w_a - w_b) at the centre of a simple cubic lattice (3D) or a
// square one (2D) of unit density, spacing dx, h = 1.3 dx, for the field w(x)
template <class Field>
double lattice_rate(int dim, double dx, double diffusivity, Field w, bool corrected = true)
{
  const double h = 1.3 * dx;
  const CubicSplineKernel kernel(h, dim);
  if (corrected) diffusivity *= laplacian_lattice_factor(kernel, dx, dim);
  const double volume = std::pow(dx, dim), rho = 1.0, mass = rho * volume;
  const int reach = 3;
  const double centre[3] = {0.1 * dx, -0.2 * dx, 0.3 * dx};
  double rate = 0.0;
  for (int a = -reach; a <= reach; a++)
    for (int b = -reach; b <= reach; b++)
      for (int c = (dim == 3 ? -reach : 0); c <= (dim == 3 ? reach : 0); c++) {
        const double x[3] = {centre[0] + a * dx, centre[1] + b * dx, centre[2] + c * dx};
        const double del[3] = {centre[0] - x[0], centre[1] - x[1], centre[2] - x[2]};
        const double r_sq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
        if (r_sq == 0.0 || r_sq >= kernel.support() * kernel.support()) continue;
        const double coefficient = diffusion_coefficient(volume, volume, rho, rho, diffusivity,
            kernel.gradient_over_r(std::sqrt(r_sq)), r_sq, LAPLACIAN_ETA_SQ * h * h);
        rate -= coefficient * (w(centre) - w(x)) / mass;
      }
  return rate;
}
}    // namespace

TEST(Moisture, HarmonicMeanIsSymmetricAndVanishesWithEitherSide)
{
  EXPECT_DOUBLE_EQ(harmonic_mean(2e-8, 2e-8), 2e-8);
  EXPECT_DOUBLE_EQ(harmonic_mean(1e-8, 3e-8), harmonic_mean(3e-8, 1e-8));
  EXPECT_DOUBLE_EQ(harmonic_mean(1e-8, 3e-8), 1.5e-8);
  EXPECT_EQ(harmonic_mean(1e-8, 0.0), 0.0);
  EXPECT_EQ(harmonic_mean(0.0, 0.0), 0.0);
}

TEST(Moisture, PairCoefficientIsSymmetricAndNonNegative)
{
  const CubicSplineKernel kernel(1.3e-3, 3);
  for (double r : {1e-4, 1e-3, 1.9e-3, 2.5e-3}) {
    const double g = kernel.gradient_over_r(r);
    const double ab = diffusion_coefficient(1e-9, 2e-9, 1300.0, 1400.0, 1e-8, g, r * r, 1e-8);
    const double ba = diffusion_coefficient(2e-9, 1e-9, 1400.0, 1300.0, 1e-8, g, r * r, 1e-8);
    EXPECT_EQ(ab, ba);
    EXPECT_GT(ab, 0.0);
  }
}

TEST(Moisture, LaplacianOfALinearFieldVanishes)
{
  for (int dim : {2, 3}) {
    const double rate = lattice_rate(dim, 1e-3, 1e-8, [](const double *x) {
      return 0.3 + 20.0 * x[0] - 7.0 * x[1] + 3.0 * x[2];
    });
    EXPECT_NEAR(rate, 0.0, 1e-18) << dim;
  }
}

TEST(Moisture, LaplacianOfAQuadraticFieldIsExactWithTheLatticeFactor)
{
  // w = 0.3 + k |x|^2: D lap(w) = 2 D k dim.  Brookshaw's sum alone falls short by up to
  // 1.6 %; with the lattice factor it is exact on the lattice
  const double k = 1e4, diffusivity = 1e-8;
  for (int dim : {2, 3}) {
    const auto field = [&](const double *x) {
      return 0.3 + k * (x[0] * x[0] + x[1] * x[1] + (dim == 3 ? x[2] * x[2] : 0.0));
    };
    const double exact = 2.0 * diffusivity * k * dim;
    const double raw = lattice_rate(dim, 1e-3, diffusivity, field, false) / exact;
    EXPECT_LT(raw, 1.0) << dim;
    EXPECT_GT(raw, 0.98) << dim;
    EXPECT_NEAR(lattice_rate(dim, 1e-3, diffusivity, field) / exact, 1.0, 1e-12) << dim;
  }
  const CubicSplineKernel kernel(1.3, 3);
  EXPECT_NEAR(laplacian_lattice_factor(kernel, 1.0, 3), 1.0 / 0.985, 0.002);
}

TEST(Moisture, ShrinkageFollowsTheWaterLostAboveTheLimit)
{
  EXPECT_DOUBLE_EQ(drying_shrinkage(0.2, 0.1, 0.30, 0.25), 0.2 * 0.05);
  EXPECT_EQ(drying_shrinkage(0.2, 0.1, 0.08, 0.05), 0.0);        // below the limit
  EXPECT_DOUBLE_EQ(drying_shrinkage(0.2, 0.1, 0.12, 0.05), 0.2 * 0.02);    // across it
  EXPECT_DOUBLE_EQ(drying_shrinkage(0.2, 0.1, 0.20, 0.25), -0.2 * 0.05);   // swelling
  // increments add up to the total, whatever the steps
  double total = 0.0, w = 0.3;
  for (int step = 0; step < 50; step++) {
    const double next = w - 0.0053;
    total += drying_shrinkage(0.2, 0.1, w, next);
    w = next;
  }
  EXPECT_NEAR(total, 0.2 * (0.3 - 0.1), 1e-15);
}

TEST(Moisture, EvaporationTakesTheFluxButStopsAtTheResidual)
{
  // mass 1e-6 kg at w = 0.3: 2.5e-7 kg of water above the residual 0.05
  EXPECT_DOUBLE_EQ(evaporated_water(1e-4, 1e-6, 10.0, 1e-6, 0.3, 0.05), 1e-9);
  EXPECT_DOUBLE_EQ(evaporated_water(1.0, 1e-6, 10.0, 1e-6, 0.3, 0.05), 1e-6 * 0.25);
  EXPECT_EQ(evaporated_water(1e-4, 1e-6, 10.0, 1e-6, 0.05, 0.05), 0.0);
  EXPECT_EQ(evaporated_water(1e-4, 1e-6, 10.0, 1e-6, 0.04, 0.05), 0.0);
  EXPECT_EQ(evaporated_water(1e-4, 0.0, 10.0, 1e-6, 0.3, 0.05), 0.0);
}

TEST(Moisture, SurfaceFluxIsConstantOrFollowsTheAirsWaterContent)
{
  EXPECT_DOUBLE_EQ(surface_flux(3.5e-5, 0.0, 0.3, 0.05), 3.5e-5);
  EXPECT_DOUBLE_EQ(surface_flux(0.0, 1e-4, 0.3, 0.05), 1e-4 * 0.25);
  EXPECT_EQ(surface_flux(0.0, 1e-4, 0.05, 0.05), 0.0);
  EXPECT_EQ(surface_flux(0.0, 1e-4, 0.02, 0.05), 0.0);    // no condensation
}

TEST(Moisture, TableInterpolatesAndHoldsItsEnds)
{
  const MoistureTable table({0.1, 0.2, 0.3}, {8000.0, 6000.0, 4000.0});
  ASSERT_TRUE(table.valid());
  EXPECT_DOUBLE_EQ(table(0.05), 8000.0);
  EXPECT_DOUBLE_EQ(table(0.1), 8000.0);
  EXPECT_DOUBLE_EQ(table(0.15), 7000.0);
  EXPECT_DOUBLE_EQ(table(0.25), 5000.0);
  EXPECT_DOUBLE_EQ(table(0.3), 4000.0);
  EXPECT_DOUBLE_EQ(table(0.5), 4000.0);
  EXPECT_DOUBLE_EQ(MoistureTable({0.2}, {3.0})(0.7), 3.0);
  EXPECT_FALSE(MoistureTable({0.2, 0.1}, {1.0, 2.0}).valid());
  EXPECT_FALSE(MoistureTable({0.1, 0.1}, {1.0, 2.0}).valid());
  EXPECT_FALSE(MoistureTable({0.1, 0.2}, {1.0}).valid());
  EXPECT_FALSE(MoistureTable().valid());
}

TEST(Moisture, FlatFaceColourSumIsHalfTheArea)
{
  // the continuum value 1/2, to within 1.1 % at the package's h = 1.3 dx and closer as the
  // kernel spans more particles
  for (int dim : {2, 3}) {
    const double dx = 1e-3;
    const double at_default = flat_face_colour_sum(CubicSplineKernel(1.3 * dx, dim), dx, dim);
    EXPECT_NEAR(at_default, 0.5, 0.006) << dim;
    const double wide = flat_face_colour_sum(CubicSplineKernel(3.0 * dx, dim), dx, dim);
    EXPECT_NEAR(wide, 0.5, 1e-3) << dim;
    // independent of the units of length
    EXPECT_NEAR(flat_face_colour_sum(CubicSplineKernel(1.3, dim), 1.0, dim), at_default, 1e-12);
  }
}
