/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// The stabilisation term C_ab of the paper's eq. (4): Monaghan's artificial viscosity and
// Gray, Monaghan & Swift's (2001) artificial stress in its full 3D principal-frame form.

#ifndef LMP_SPH_SOIL_STABILISATION_H
#define LMP_SPH_SOIL_STABILISATION_H

#include "sph_kernel.h"
#include "sph_tensor.h"

#include <cmath>

namespace LAMMPS_NS {
namespace SPHSoil {

  // Monaghan (1992): Pi_ab for a pair approaching each other (v_ab . x_ab < 0), else 0,
  // with mu_ab = h v_ab . x_ab / (r_ab^2 + 0.01 h^2) and rhobar = (rho_a + rho_b) / 2.
  // h_sq_eps is the 0.01 h^2 guard against coincident particles.  The two quotients share
  // one division, which sits on the critical path of every approaching pair.
  inline double artificial_viscosity(double vdotx, double rsq, double h, double h_sq_eps,
                                     double mean_sound_speed, double density_sum, double alpha,
                                     double beta)
  {
    // a select rather than an early return: whether a pair approaches is a coin toss
    const double d = rsq + h_sq_eps;
    const double hv = h * (vdotx < 0.0 ? vdotx : 0.0);
    // (-alpha c mu + beta mu^2) / rhobar with mu = hv / d
    return 2.0 * hv * (beta * hv - alpha * mean_sound_speed * d) / (d * d * density_sum);
  }

  // Hourglass control for updated-Lagrangian SPH (after Ganzenmueller's 2015 control for the
  // total-Lagrangian form).  The kernel sums of a gradient barely see a displacement that
  // alternates from one particle to the next, so that mode costs no strain energy: under
  // softening it grows into a checkerboard of stress and damage.  The pair's displacement
  // that the two particles' displacement gradients do not predict,
  //   e_ab = u_a - u_b - (G_a + G_b) x_ab / 2,   x_ab = x_a - x_b,  G[3 c + d] = du_c / dx_d,
  // vanishes for any linear displacement field (stretching, shrinkage, rigid motion); its
  // part along the pair, e_ab . x_ab, is returned.
  template <int DIM>
  inline double unresolved_along(const double *u_a, const double *u_b, const double del[3],
                                 const double *gradient_a, const double *gradient_b)
  {
    double along = 0.0;
    for (int c = 0; c < DIM; c++) {
      double predicted = 0.0;
      for (int d = 0; d < DIM; d++)
        predicted += 0.5 * (gradient_a[3 * c + d] + gradient_b[3 * c + d]) * del[d];
      along += (u_a[c] - u_b[c] - predicted) * del[c];
    }
    return along;
  }

  // The pair tension that resists the unresolved stretch s = e_ab . x_ab / r_ab^2, as a term of
  // T_ab (sph_momentum.h): alpha E s / (rho_a rho_b), one division; a central pair force that
  // keeps momentum and angular momentum and that a linear displacement field does not feel.
  inline double hourglass_tension(double along, double rsq, double alpha_modulus, double rho_a,
                                  double rho_b)
  {
    return alpha_modulus * along / (rsq * rho_a * rho_b);
  }

  // Gray's R of a stress whose tensile (positive) part is given: -eps / rho_a^2 times it
  inline void artificial_stress_of_tensile(const double tensile[6], double inv_rho_sq,
                                           double epsilon, double R[6])
  {
    const double scale = -epsilon * inv_rho_sq;
    for (int c = 0; c < 6; c++) R[c] = scale * tensile[c];
  }

  // R_a = V diag(Rbar_i) V^T with Rbar_i = -eps s_i / rho_a^2 for tensile principal stresses
  // s_i > 0 and 0 otherwise: -eps / rho_a^2 times the positive part of sigma.  Returns false
  // (and zeroes R) when sigma has no tension.
  inline bool artificial_stress(const double sigma[6], double inv_rho_sq, double epsilon,
                                double R[6])
  {
    const bool tensile = positive_part(sigma, R);
    artificial_stress_of_tensile(R, inv_rho_sq, epsilon, R);
    return tensile;
  }

  // the largest exponent pair sph/solid accepts, and the bits it takes
  constexpr int MAX_STRESS_EXPONENT = 16, STRESS_EXPONENT_BITS = 5;
  static_assert(MAX_STRESS_EXPONENT < (1 << STRESS_EXPONENT_BITS), "the exponent fits its bits");

  // f_ab^n = (W(r_ab) / W(dp))^n for an integer exponent 1 <= n <= MAX_STRESS_EXPONENT, by
  // squaring over a fixed number of bits with selects: a loop whose trip count hangs on n
  // (MathSpecial::powint) keeps the force pass's pair loop from vectorising.  The products
  // are powint's, so the result is too, bit for bit.
  inline double artificial_stress_factor(double kernel_ratio, int exponent)
  {
    double result = 1.0, power = kernel_ratio;
    for (int bit = 0; bit < STRESS_EXPONENT_BITS; bit++) {
      result *= (exponent >> bit) & 1 ? power : 1.0;
      power *= power;
    }
    return result;
  }

  // On a regular lattice a smooth stress field makes the pair term f^n (R_a + R_b) act like an
  // extra stress kappa R: sum_b V_b f_ab^n (x_b - x_a) (x) grad_a W_ab = kappa M, with M the
  // same sum without f^n.  Nearly all of it comes from the nearest neighbours, where f = 1:
  // kappa = 0.23 on a simple cubic lattice with h = 1.3 dx, so with eps = 0.3 Gray's term
  // softens the material by 7 % wherever it is in tension (P waves 1.7 % slow).  Using
  // f^n - kappa in the pair term removes that first-order effect and keeps the repulsion of
  // particles that come closer than dp.  kappa is summed here over the simple cubic (3D) or
  // square (2D) lattice of spacing dp.
  inline double artificial_stress_lattice_mean(const CubicSplineKernel &kernel, double spacing,
                                               int dimension, int exponent)
  {
    const double inv_w_spacing = 1.0 / kernel.value(spacing);
    const int reach = static_cast<int>(std::ceil(kernel.support() / spacing));
    double weighted = 0.0, plain = 0.0;
    const int kz = dimension == 3 ? reach : 0;
    for (int i = -reach; i <= reach; i++)
      for (int j = -reach; j <= reach; j++)
        for (int k = -kz; k <= kz; k++) {
          const double x = i * spacing;
          const double r = spacing * std::sqrt(double(i * i + j * j + k * k));
          if (r == 0.0 || r >= kernel.support()) continue;
          const double moment = -kernel.gradient_over_r(r) * x * x;
          weighted += artificial_stress_factor(kernel.value(r) * inv_w_spacing, exponent) * moment;
          plain += moment;
        }
    return weighted / plain;
  }

}    // namespace SPHSoil
}    // namespace LAMMPS_NS

#endif
