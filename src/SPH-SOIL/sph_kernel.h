/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Cubic spline kernel of Monaghan & Lattanzio (1985), support 2h.

#ifndef LMP_SPH_SOIL_KERNEL_H
#define LMP_SPH_SOIL_KERNEL_H

#include "math_const.h"
#include "math_special.h"

namespace LAMMPS_NS {
namespace SPHSoil {

  class CubicSplineKernel {
   public:
    CubicSplineKernel() = default;

    // dimension is 1, 2 or 3; smoothing length h > 0
    CubicSplineKernel(double smoothing_length, int dimension) :
        h(smoothing_length), inv_h(1.0 / smoothing_length)
    {
      using MathConst::MY_PI;
      double sigma = 1.0 / MY_PI;
      if (dimension == 1)
        sigma = 2.0 / 3.0;
      else if (dimension == 2)
        sigma = 10.0 / (7.0 * MY_PI);
      norm = sigma * MathSpecial::powint(inv_h, dimension);
      grad_norm = norm * inv_h * inv_h;
    }

    double smoothing_length() const { return h; }
    double support() const { return 2.0 * h; }

    // W(r)
    double value(double r) const
    {
      const double q = r * inv_h;
      if (q < 1.0) return norm * (1.0 - q * q * (1.5 - 0.75 * q));
      if (q < 2.0) {
        const double t = 2.0 - q;
        return norm * 0.25 * t * t * t;
      }
      return 0.0;
    }

    // dW/dr divided by r, so that grad_a W_ab = gradient_over_r(r_ab) * (x_a - x_b).
    // Finite at r = 0 (the inner polynomial has no linear term), so no pair needs a guard.
    double gradient_over_r(double r) const
    {
      const double q = r * inv_h;
      if (q < 1.0) return grad_norm * (-3.0 + 2.25 * q);
      if (q < 2.0) {
        const double t = 2.0 - q;
        return -grad_norm * 0.75 * t * t / q;
      }
      return 0.0;
    }

    // dW/dr
    double derivative(double r) const { return gradient_over_r(r) * r; }

    // W(r) and gradient_over_r(r) together, for loops that need both.  Branch-free: in a
    // neighbour loop the shell of each pair is unpredictable, and a select is cheaper
    // than a mispredicted jump.
    void evaluate(double r, double &w, double &grad_over_r) const
    {
      const double q = r * inv_h;
      const double t = 2.0 - q;
      const double t_pos = t > 0.0 ? t : 0.0;
      const double inner_w = 1.0 - q * q * (1.5 - 0.75 * q);
      const double outer_w = 0.25 * t_pos * t_pos * t_pos;
      const double inner_g = -3.0 + 2.25 * q;
      const double outer_g = -0.75 * t_pos * t_pos * h / (r > 0.0 ? r : h);
      w = norm * (q < 1.0 ? inner_w : outer_w);
      grad_over_r = grad_norm * (q < 1.0 ? inner_g : outer_g);
    }

    // gradient_over_r without the kernel value, branch-free like evaluate()
    double gradient_over_r_fast(double r) const
    {
      const double q = r * inv_h;
      const double t = 2.0 - q;
      const double t_pos = t > 0.0 ? t : 0.0;
      const double inner_g = -3.0 + 2.25 * q;
      const double outer_g = -0.75 * t_pos * t_pos * h / (r > 0.0 ? r : h);
      return grad_norm * (q < 1.0 ? inner_g : outer_g);
    }

   private:
    double h = 1.0;
    double inv_h = 1.0;
    double norm = 0.0;         // a_d = sigma_d / h^d
    double grad_norm = 0.0;    // a_d / h^2
  };

}    // namespace SPHSoil
}    // namespace LAMMPS_NS

#endif
