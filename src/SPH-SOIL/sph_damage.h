/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Tensile damage.  The brittle rule of the paper's section 2.2: f_D = sigma_I - sigma_t <= 0
// on each principal stress; a principal stress beyond sigma_t fails: it is set to zero, the
// stress is rebuilt from the eigenvectors and the particle is marked damaged (d = 1).  And a
// regularised model, a crack band with a fracture energy (below).

#ifndef LMP_SPH_SOIL_DAMAGE_H
#define LMP_SPH_SOIL_DAMAGE_H

#include "sph_tensor.h"

#include <cmath>

namespace LAMMPS_NS {
namespace SPHSoil {

  // Returns true when sigma violated the criterion (and has been modified).
  inline bool apply_tensile_failure(double sigma[6], double tensile_strength)
  {
    if (max_eigenvalue_bound(sigma) <= tensile_strength) return false;
    double lambda[3], V[3][3];
    eigen_decompose(sigma, lambda, V);
    if (lambda[0] <= tensile_strength) return false;
    for (int i = 0; i < 3; i++)
      if (lambda[i] > tensile_strength) lambda[i] = 0.0;
    from_principal(lambda, V, sigma);
    return true;
  }

  // The same rule for a 2D (plane strain) model, on the in-plane principal stresses only:
  // a section can only represent cracks across its plane, and the out-of-plane stress of
  // plane strain, which no in-plane crack relieves, would otherwise fail every particle.
  inline bool apply_tensile_failure_2d(double sigma[6], double tensile_strength)
  {
    const double mean = 0.5 * (sigma[XX] + sigma[YY]);
    const double half_diff = 0.5 * (sigma[XX] - sigma[YY]);
    const double radius = std::hypot(half_diff, sigma[XY]);
    double s1 = mean + radius, s2 = mean - radius;
    if (s1 <= tensile_strength) return false;
    // principal direction of s1: angle theta with tan(2 theta) = 2 sxy / (sxx - syy)
    const double theta = 0.5 * std::atan2(sigma[XY], half_diff);
    const double c = std::cos(theta), s = std::sin(theta);
    s1 = 0.0;
    if (s2 > tensile_strength) s2 = 0.0;
    sigma[XX] = s1 * c * c + s2 * s * s;
    sigma[YY] = s1 * s * s + s2 * c * c;
    sigma[XY] = (s1 - s2) * c * s;
    return true;
  }

  // ---------------------------------------------------------------------------------------
  // Regularised tensile damage: a crack band (Bazant & Oh 1983) on the Rankine criterion.
  //
  // Each particle's stress is its effective stress, the stress of the undamaged skeleton,
  // which the Jaumann-Hooke update and the shrinkage advance; its damage d never decreases
  // and follows the largest equivalent strain kappa = sigma_1(effective) / E it has reached,
  // d = d(kappa).  The stress it carries is the effective stress with d taken off its tensile
  // part (degrade_tension).  In uniaxial tension the law is sigma = (1 - d(kappa)) E eps with
  //   linear:      sigma falling linearly from sigma_t at kappa_0 = sigma_t / E to 0 at kappa_f
  //   exponential: sigma = sigma_t exp(-(eps - kappa_0) / eps_s)
  // and the energy per unit volume to full failure is g_f = G_f / l_c, so that a band of width
  // l_c dissipates G_f per unit crack area whatever the particle spacing:
  //   linear:      g_f = sigma_t kappa_f / 2                  ->  kappa_f = 2 g_f / sigma_t
  //   exponential: g_f = sigma_t kappa_0 / 2 + sigma_t eps_s   ->  eps_s = g_f / sigma_t - kappa_0 / 2
  // Both need g_f above the elastic energy at the peak, sigma_t^2 / (2E): l_c < 2 l_ch with
  // l_ch = E G_f / sigma_t^2, or the band would snap back.  Since d(kappa) increases strictly
  // until d = 1, d is the history variable itself.
  // ---------------------------------------------------------------------------------------

  enum class SofteningLaw { LINEAR, EXPONENTIAL };

  // A particle counts as cracked once it has lost this share of its strength: under the
  // paper's rule its damage, under the crack band 1 - sigma / sigma_t of its band
  // (CrackBand::softened_share), under the linear law the same crack opening at any spacing.
  // The crack band's damage is not: with the default band of 2.0 dx, d = 0.99 leaves 5 % of
  // the strength at dx = 1 mm and 17 % at 0.25 mm for the paper's soil at G_f = 0.02 J/m^2,
  // 56 % at 1 mm for G_f = 0.5.
  constexpr double CRACKED_SHARE = 0.99;

  class CrackBand {
   public:
    CrackBand() = default;
    CrackBand(SofteningLaw law, double youngs_modulus, double strength, double fracture_energy,
              double band_width) :
        softening(law),
        modulus(youngs_modulus), peak(strength), energy_density(fracture_energy / band_width),
        kappa0(strength / youngs_modulus)
    {
      scale = law == SofteningLaw::LINEAR ? 2.0 * energy_density / strength
                                          : energy_density / strength - 0.5 * kappa0;
    }

    // l_ch = E G_f / sigma_t^2 (Hillerborg): the band must stay below twice it
    static double characteristic_length(double youngs_modulus, double strength,
                                        double fracture_energy)
    {
      return youngs_modulus * fracture_energy / (strength * strength);
    }
    bool snaps_back() const
    {
      return softening == SofteningLaw::LINEAR ? !(scale > kappa0) : !(scale > 0.0);
    }

    double onset() const { return kappa0; }
    double youngs_modulus() const { return modulus; }
    double strength() const { return peak; }
    double energy_per_volume() const { return energy_density; }    // g_f

    // d(kappa) in [0, 1]
    double damage(double kappa) const
    {
      if (!(kappa > kappa0)) return 0.0;
      if (softening == SofteningLaw::LINEAR) {
        if (kappa >= scale) return 1.0;
        return scale * (kappa - kappa0) / (kappa * (scale - kappa0));
      }
      return 1.0 - kappa0 / kappa * std::exp(-(kappa - kappa0) / scale);
    }

    // the history kappa that gives damage d < 1 (d(kappa) inverted); for d = 1 the strain of
    // full failure of the linear law
    double history(double d) const
    {
      if (!(d > 0.0)) return kappa0;
      if (softening == SofteningLaw::LINEAR)
        return d >= 1.0 ? scale : scale * kappa0 / (scale - d * (scale - kappa0));
      // the exponential law reaches d = 1 only in round-off, at a strain beyond any other
      if (d >= 1.0) return HUGE_VAL;
      // exponential: solve kappa0 / kappa exp(-(kappa - kappa0) / eps_s) = 1 - d by Newton's
      // method on its logarithm, which is convex and decreasing in kappa
      const double target = std::log(1.0 - d);
      double kappa = kappa0;
      for (int iteration = 0; iteration < 60; iteration++) {
        const double f = std::log(kappa0 / kappa) - (kappa - kappa0) / scale - target;
        const double slope = -1.0 / kappa - 1.0 / scale;
        const double next = kappa - f / slope;
        if (std::fabs(next - kappa) <= 1e-14 * kappa) return next;
        kappa = next;
      }
      return kappa;
    }

    // the share of its strength that a band of history kappa has lost, 1 - sigma / sigma_t
    // on the monotonic curve: under the linear law the largest opening the crack has reached
    // over the opening at which it carries nothing (w / w_c, w_c = 2 G_f / sigma_t), whatever
    // the band's width
    double softened_share(double kappa) const
    {
      if (!(kappa > kappa0)) return 0.0;
      if (softening == SofteningLaw::LINEAR)
        return kappa >= scale ? 1.0 : (kappa - kappa0) / (scale - kappa0);
      return 1.0 - std::exp(-(kappa - kappa0) / scale);
    }

    // the uniaxial stress along a monotonic loading to strain eps
    double stress(double strain) const { return (1.0 - damage(strain)) * modulus * strain; }

    // its slope d(stress)/d(eps): E before the peak, the softening branch's after it
    double stress_slope(double strain) const
    {
      if (!(strain > kappa0)) return modulus;
      if (softening == SofteningLaw::LINEAR)
        return strain >= scale ? 0.0 : -peak / (scale - kappa0);
      return -stress(strain) / scale;
    }

    // energy per unit volume dissipated by a particle whose history is kappa: the work of the
    // monotonic curve up to kappa less the elastic energy it gives back on unloading to zero
    double dissipated(double kappa) const
    {
      if (!(kappa > kappa0)) return 0.0;
      if (std::isinf(kappa)) return energy_density;
      double work;
      if (softening == SofteningLaw::LINEAR) {
        if (kappa >= scale) return energy_density;
        work = 0.5 * peak * kappa0 +
            peak / (scale - kappa0) *
                (scale * (kappa - kappa0) - 0.5 * (kappa * kappa - kappa0 * kappa0));
      } else {
        work = 0.5 * peak * kappa0 + peak * scale * (1.0 - std::exp(-(kappa - kappa0) / scale));
      }
      return work - 0.5 * stress(kappa) * kappa;
    }

   private:
    SofteningLaw softening = SofteningLaw::LINEAR;
    double modulus = 1.0, peak = 0.0, energy_density = 0.0, kappa0 = 0.0;
    double scale = 0.0;    // linear: kappa_f; exponential: eps_s
  };

  // The tensile part of a stress: in 3D its positive part; in 2D that of the in-plane block
  // (a section represents cracks across its plane; the out-of-plane stress of plane strain,
  // which no in-plane crack relieves, stays).  Returns false if there is none.
  template <int DIM> inline bool tensile_part(const double s[6], double out[6])
  {
    return DIM == 2 ? positive_part_in_plane(s, out) : positive_part(s, out);
  }

  // Tension-only degradation: sigma = sigma_eff - d <sigma_eff>+, the damaged part acting on
  // the tensile principal part of the effective stress, so that a closed crack carries
  // compression with the intact stiffness.
  template <int DIM>
  inline void degrade_tension(const double effective[6], double damage, double nominal[6])
  {
    for (int c = 0; c < 6; c++) nominal[c] = effective[c];
    double tensile[6];
    if (damage > 0.0 && tensile_part<DIM>(effective, tensile))
      for (int c = 0; c < 6; c++) nominal[c] -= damage * tensile[c];
  }

  // the largest principal stress; in 2D the in-plane one
  template <int DIM> inline double largest_opening_stress(const double s[6])
  {
    if (DIM == 3) return largest_principal(s);
    double largest, smallest;
    principal_in_plane(s, largest, smallest);
    return largest;
  }

  // A bound on the damage rate, a delay-damage model (Allix and Deu 1997) on the softening
  // branch only.  The crack band alone lets a particle lose all of its strength in one step,
  // so a crack runs at the speed of the stress waves and releases its energy as kinetic
  // energy, whatever the loading rate.  Bounded, a particle's damage grows by at most
  // max_increment = speed dt / l_c a step towards the value its stress calls for (soften):
  // a band of width l_c takes at least l_c / speed to soften, and a crack runs no faster
  // than about speed at any particle spacing.  The stress it carries, (1 - d) sigma_1, still
  // never exceeds the strength: the damage is at least 1 - sigma_t / sigma_1, which the
  // softening curve never passes, so a particle that cracks slowly carries the strength
  // until its damage has caught up, and a torn particle is not loaded far past it.  A
  // particle that unloads keeps the damage it reached, which stays the history.
  inline double rate_bounded(double damage, double target, double max_increment, double at_strength)
  {
    const double grown = target - damage > max_increment ? damage + max_increment : target;
    return grown > at_strength ? grown : at_strength;
  }

  // the damage at which a particle of largest principal effective stress sigma_1 carries
  // its strength: 1 - sigma_t / sigma_1 past it, 0 below it
  inline double damage_at_strength(double largest, double strength)
  {
    return largest > strength ? 1.0 - strength / largest : 0.0;
  }

  // a particle still cracks while its damage lags the damage its stress calls for (target)
  // by more than one step's growth
  inline bool still_cracking(double target, double damage, double max_increment)
  {
    return target - damage > max_increment;
  }

  // one step of softening: the damage the stress calls for, and the damage reached
  struct SofteningStep {
    double target;
    double damage;
  };

  // The damage across a crack whose opening stress (effective) is given: d never decreases
  // and follows the opening stress, growing by at most max_increment (HUGE_VAL: the crack
  // band alone).
  inline SofteningStep soften_on(const CrackBand &band, double opening, double damage,
                                 double max_increment)
  {
    if (opening <= band.strength()) return {damage, damage};
    const double d = band.damage(opening / band.youngs_modulus());
    const double target = d > damage ? d : damage;
    if (!still_cracking(target, damage, max_increment)) return {target, target};
    return {
        target,
        rate_bounded(damage, target, max_increment, damage_at_strength(opening, band.strength()))};
  }

  // The damage of one particle after its effective stress was advanced, on its largest
  // principal effective stress (the rotating split).  The Gershgorin bound skips every
  // particle whose stress cannot exceed the strength.
  template <int DIM>
  inline SofteningStep soften_step(const CrackBand &band, const double effective[6], double damage,
                                   double max_increment)
  {
    if (DIM == 3 && max_eigenvalue_bound(effective) <= band.strength()) return {damage, damage};
    return soften_on(band, largest_opening_stress<DIM>(effective), damage, max_increment);
  }

  template <int DIM>
  inline double soften(const CrackBand &band, const double effective[6], double damage)
  {
    return soften_step<DIM>(band, effective, damage, HUGE_VAL).damage;
  }

  // ---------------------------------------------------------------------------------------
  // Nonlocal onset (the theory of critical distances, Taylor 2007): a particle may start to
  // crack only when the opening stress averaged over a material radius R around it reaches
  // its strength, not when its own stress does.  Where the stress is uniform over R the gate
  // changes nothing; where it is steep over R (a dried skin, a crack tip) it holds the onset
  // until a material volume, not one particle, is loaded to the strength, so that when and
  // where cracks start no longer depends on the particle spacing once dp is small against R.
  // After the onset the crack band softens on the particle's own strain as before.
  // ---------------------------------------------------------------------------------------

  // The largest principal stress a particle carries: under the crack band its effective
  // stress less d times the tensile part, whose largest principal value is (1 - d) sigma_1;
  // under the paper's rule the stress itself.  In 2D the in-plane value.
  template <int DIM>
  inline double carried_opening_stress(const double stress[6], double damage, bool effective)
  {
    double largest = largest_opening_stress<DIM>(stress);
    if (effective && largest > 0.0) largest *= 1.0 - damage;
    return largest;
  }

  // The weight of the average: the bell-shaped function of Bazant and Jirasek (2002),
  // w = (1 - r^2 / R^2)^2 inside R and 0 outside, a polynomial in r^2 (no square root).
  inline double bell_weight(double rsq, double inv_radius_sq)
  {
    const double q = 1.0 - rsq * inv_radius_sq;
    return q > 0.0 ? q * q : 0.0;
  }

  // The gate itself: an intact particle starts to crack only once the averaged opening
  // stress reaches its strength; a particle already damaged goes on by the local rule.
  inline bool onset_allowed(double damage, double averaged_opening_stress, double strength)
  {
    return damage > 0.0 || averaged_opening_stress >= strength;
  }

}    // namespace SPHSoil
}    // namespace LAMMPS_NS

#endif
