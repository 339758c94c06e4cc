/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Drying physics: water content w (mass of water per unit mass of the particle) diffuses,
// evaporates through free surfaces and shrinks the soil.
//
// Diffusion, dw/dt = div(D grad w), with Brookshaw's Laplacian in the pair-conservative
// form of Cleary & Monaghan: the water exchanged by a pair,
//   m_a dw_a/dt = - sum_b c_ab (w_a - w_b),
//   c_ab = - V_a V_b (rho_a + rho_b) D_ab (r_ab . grad_a W_ab) / (r_ab^2 + eta^2),
// is symmetric in a and b, so every pair conserves water to round-off and a free surface,
// where the neighbours are missing, passes no flux.  D_ab is the harmonic mean, which keeps
// the flux continuous where D jumps, times the lattice factor below.
//
// Free surfaces are found by the particles: the colour gradient n_a = sum_b V_b grad_a W_ab
// vanishes inside and points inwards at a surface, and V_a |n_a| integrates to half the
// surface area (the colour function falls from 1 to 1/2 between the inside and the
// surface); on a lattice the sum through a flat face differs from 1/2 by about 1 % and is
// taken exactly from the kernel (flat_face_colour_sum), so that a flat face of the lattice
// has its area to round-off.

#ifndef LMP_SPH_SOIL_MOISTURE_H
#define LMP_SPH_SOIL_MOISTURE_H

#include "sph_kernel.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace LAMMPS_NS {
namespace SPHSoil {

  // eta^2 / h^2 of the Laplacian's denominator (Monaghan's 0.01)
  constexpr double LAPLACIAN_ETA_SQ = 0.01;

  inline double harmonic_mean(double a, double b)
  {
    const double sum = a + b;
    return sum > 0.0 ? 2.0 * a * b / sum : 0.0;
  }

  // c_ab of the pair (>= 0, symmetric): grad_over_r is dW/dr / r at r_ab, r_sq = r_ab^2 and
  // eta_sq = LAPLACIAN_ETA_SQ h^2
  inline double diffusion_coefficient(double volume_a, double volume_b, double rho_a, double rho_b,
                                      double diffusivity_ab, double grad_over_r, double r_sq,
                                      double eta_sq)
  {
    return -volume_a * volume_b * (rho_a + rho_b) * diffusivity_ab * grad_over_r * r_sq /
        (r_sq + eta_sq);
  }

  // Brookshaw's sum is consistent only in the limit of many neighbours: on the lattice at
  // h = 1.3 dx it gives 98.5 % of the Laplacian of a quadratic field in 3D (eta and the
  // truncated lattice sum).  The factor that makes it exact there, taken from the kernel:
  // dim / (- sum_b V_b F_ab r_ab^2), F_ab = (dW/dr / r) r^2 / (r^2 + eta^2).  A constant
  // factor keeps every pair symmetric, so conservation is untouched.
  inline double laplacian_lattice_factor(const CubicSplineKernel &kernel, double dx, int dimension)
  {
    const double support = kernel.support();
    const double eta_sq = LAPLACIAN_ETA_SQ * kernel.smoothing_length() * kernel.smoothing_length();
    const int reach = static_cast<int>(std::ceil(support / dx));
    const int depth = dimension == 3 ? reach : 0;
    const double volume = dimension == 3 ? dx * dx * dx : dx * dx;
    double sum = 0.0;
    for (int a = -reach; a <= reach; a++)
      for (int b = -reach; b <= reach; b++)
        for (int c = -depth; c <= depth; c++) {
          const double r_sq = (a * a + b * b + c * c) * dx * dx;
          if (r_sq == 0.0 || r_sq >= support * support) continue;
          const double grad_over_r = kernel.gradient_over_r(std::sqrt(r_sq));
          sum -= volume * grad_over_r * r_sq / (r_sq + eta_sq) * r_sq;
        }
    return sum > 0.0 ? dimension / sum : 1.0;
  }

  // Linear shrinkage from drying: the strain grows by beta per unit of water lost while w is
  // above the shrinkage limit w_sl and stops below it (the soil no longer contracts); the
  // increment of a step from w_old to w_new (negative: swelling on wetting).
  inline double drying_shrinkage(double beta, double shrinkage_limit, double w_old, double w_new)
  {
    const double above_old = w_old > shrinkage_limit ? w_old : shrinkage_limit;
    const double above_new = w_new > shrinkage_limit ? w_new : shrinkage_limit;
    return beta * (above_old - above_new);
  }

  // Evaporation through a unit of free surface (mass per unit time): a constant flux, or,
  // with a transfer coefficient k, k (w - w_air), which falls as the surface dries towards
  // the water content w_air in equilibrium with the air's humidity.
  inline double surface_flux(double constant_flux, double transfer, double w, double w_air)
  {
    if (!(transfer > 0.0)) return constant_flux;
    return w > w_air ? transfer * (w - w_air) : 0.0;
  }

  // Water evaporated from a particle over dt: the flux (mass per unit area and time) over its
  // free-surface area, but never below the residual water content (air-dry).
  inline double evaporated_water(double flux, double area, double dt, double particle_mass,
                                 double w, double w_residual)
  {
    const double available = particle_mass * (w - w_residual);
    const double demand = flux * area * dt;
    if (!(available > 0.0)) return 0.0;
    return demand < available ? demand : available;
  }

  // A property given at water contents w_0 < w_1 < ... : linear between the points and held
  // at the end values outside them.
  class MoistureTable {
   public:
    MoistureTable() = default;
    MoistureTable(std::vector<double> water, std::vector<double> value) :
        w(std::move(water)), v(std::move(value))
    {
    }

    bool empty() const { return w.empty(); }
    // the points are given in increasing water content, one value for each
    bool valid() const
    {
      if (w.empty() || w.size() != v.size()) return false;
      for (std::size_t k = 1; k < w.size(); k++)
        if (!(w[k] > w[k - 1])) return false;
      return true;
    }

    double operator()(double water) const
    {
      if (water <= w.front()) return v.front();
      if (water >= w.back()) return v.back();
      const std::size_t k = std::upper_bound(w.begin(), w.end(), water) - w.begin();
      const double s = (water - w[k - 1]) / (w[k] - w[k - 1]);
      return v[k - 1] + s * (v[k] - v[k - 1]);
    }

   private:
    std::vector<double> w, v;
  };

  // Sum of V_a |n_a| per unit area over the particles under a flat face of a simple cubic
  // (square in 2D) lattice of spacing dx, the face half a spacing above the top row: 1/2 in
  // the continuum limit.
  inline double flat_face_colour_sum(const CubicSplineKernel &kernel, double dx, int dimension)
  {
    const double support = kernel.support();
    const int reach = static_cast<int>(std::ceil(support / dx)) + 1;
    const double volume = dimension == 3 ? dx * dx * dx : dx * dx;
    const int lateral = dimension == 3 ? reach : 0;
    double per_column = 0.0;
    for (int row = 0; row <= reach; row++) {
      double normal = 0.0;    // the face-normal component; the lateral ones cancel
      for (int other = 0; other <= row + reach; other++) {
        const double dz = (other - row) * dx;
        for (int a = -reach; a <= reach; a++)
          for (int b = -lateral; b <= lateral; b++) {
            const double r = std::sqrt(dz * dz + (a * dx) * (a * dx) + (b * dx) * (b * dx));
            if (r > 0.0 && r < support) normal += volume * kernel.gradient_over_r(r) * dz;
          }
      }
      per_column += volume * std::fabs(normal);
    }
    const double column_area = dimension == 3 ? dx * dx : dx;
    return per_column / column_area;
  }

}    // namespace SPHSoil
}    // namespace LAMMPS_NS

#endif
