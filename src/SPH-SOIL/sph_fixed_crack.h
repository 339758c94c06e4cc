/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Fixed orthogonal cracks (a smeared crack model after Rots 1988): the crack band's law acts
// across the planes of a frame fixed at a particle's first crack, the principal axes of its
// effective stress then.  Each plane of the frame opens on the normal stress across it, by
// a crack strain that the band's law and its own damage set, so that a second and a third
// crack can open across the other planes; the openings are strains of their own, which take
// off the effective stress the normal stress they relieve and the Poisson stress an opening
// would otherwise pull across the other planes.  Across a cracked plane the shear is kept
// by the retention factor beta, and where the plane is pressed shut its faces hold the rest
// by friction, up to mu times the pressure (Coulomb).
// The rotating split of sph_damage.h takes the tensile principal part off whatever its
// direction, and with it the shear that a stress with a tensile principal value holds: a
// row of particles cracked across by a tension along it then lets go of the shear across
// the rows above and below as well, as a crack along it would.
//
// A particle's crack state, per atom: the frame's first two normals (n3 = n1 x n2) and the
// damage across each of the three planes, from which the openings follow.  The frame turns
// with the material's spin.  In 2D the frame's first two normals lie in the plane and only
// they crack (a section represents cracks across its plane).

#ifndef LMP_SPH_SOIL_FIXED_CRACK_H
#define LMP_SPH_SOIL_FIXED_CRACK_H

#include "sph_damage.h"
#include "sph_elastic.h"
#include "sph_tensor.h"

#include <cmath>

namespace LAMMPS_NS {
namespace SPHSoil {

  enum CrackFrameLayout { NORMAL1 = 0, NORMAL2 = 3, PLANE_DAMAGE = 6, CRACK_FRAME_SIZE = 9 };

  // whether the frame has been fixed: a particle fixes it at its first crack
  inline bool frame_fixed(const double frame[])
  {
    return frame[PLANE_DAMAGE] > 0.0 || frame[PLANE_DAMAGE + 1] > 0.0 ||
        frame[PLANE_DAMAGE + 2] > 0.0;
  }

  // the damage a particle reports: that of its most damaged plane
  inline double largest_plane_damage(const double frame[])
  {
    const double *d = frame + PLANE_DAMAGE;
    return d[0] > d[1] ? (d[0] > d[2] ? d[0] : d[2]) : (d[1] > d[2] ? d[1] : d[2]);
  }

  // rows n[k] are the frame's unit normals, n3 = n1 x n2
  inline void frame_normals(const double frame[], double n[3][3])
  {
    const double *a = frame + NORMAL1, *b = frame + NORMAL2;
    for (int k = 0; k < 3; k++) {
      n[0][k] = a[k];
      n[1][k] = b[k];
    }
    n[2][0] = a[1] * b[2] - a[2] * b[1];
    n[2][1] = a[2] * b[0] - a[0] * b[2];
    n[2][2] = a[0] * b[1] - a[1] * b[0];
  }

  // a . s . b
  inline double frame_component(const double s[6], const double a[3], const double b[3])
  {
    return a[0] * (s[XX] * b[0] + s[XY] * b[1] + s[XZ] * b[2]) +
        a[1] * (s[XY] * b[0] + s[YY] * b[1] + s[YZ] * b[2]) +
        a[2] * (s[XZ] * b[0] + s[YZ] * b[1] + s[ZZ] * b[2]);
  }

  // The frame of a first crack: the principal axes of the effective stress, the largest
  // first; in 2D those of the in-plane block, n3 along z.  The damages start at zero.
  template <int DIM> inline void fix_crack_frame(const double effective[6], double frame[])
  {
    double *a = frame + NORMAL1, *b = frame + NORMAL2;
    if (DIM == 2) {
      const double theta = 0.5 * std::atan2(effective[XY], 0.5 * (effective[XX] - effective[YY]));
      const double c = std::cos(theta), s = std::sin(theta);
      a[0] = c, a[1] = s, a[2] = 0.0;
      b[0] = -s, b[1] = c, b[2] = 0.0;
    } else {
      double lambda[3], V[3][3];
      eigen_decompose(effective, lambda, V);
      for (int k = 0; k < 3; k++) {
        a[k] = V[k][0];
        b[k] = V[k][1];
      }
    }
    for (int k = 0; k < 3; k++) frame[PLANE_DAMAGE + k] = 0.0;
  }

  // A fixed frame turns with the material: over a step its normals go to Q n, Q the step's
  // rotation of the material's spin (spin_rotation of sph_elastic.h), as the effective
  // stress goes to Q sigma Q^T in the Jaumann update, so that a crack stays across the same
  // plane of the material when the body turns, and the split is objective.  The normals are
  // made orthonormal again, against the drift of round-off over many steps.
  inline void rotate_crack_frame(const double Q[3][3], double frame[])
  {
    if (!frame_fixed(frame)) return;
    double *a = frame + NORMAL1, *b = frame + NORMAL2;
    double qa[3], qb[3];
    for (int i = 0; i < 3; i++) {
      qa[i] = Q[i][0] * a[0] + Q[i][1] * a[1] + Q[i][2] * a[2];
      qb[i] = Q[i][0] * b[0] + Q[i][1] * b[1] + Q[i][2] * b[2];
    }
    const double inv_a = 1.0 / std::sqrt(qa[0] * qa[0] + qa[1] * qa[1] + qa[2] * qa[2]);
    for (int i = 0; i < 3; i++) qa[i] *= inv_a;
    const double along = qa[0] * qb[0] + qa[1] * qb[1] + qa[2] * qb[2];
    for (int i = 0; i < 3; i++) qb[i] -= along * qa[i];
    const double inv_b = 1.0 / std::sqrt(qb[0] * qb[0] + qb[1] * qb[1] + qb[2] * qb[2]);
    for (int i = 0; i < 3; i++) {
      a[i] = qa[i];
      b[i] = qb[i] * inv_b;
    }
  }

  // The planes' elasticity: the intact skeleton's Lame modulus lambda and P-wave modulus
  // M = lambda + 2 G couple the crack openings to the stress in the frame, and E sets the
  // secant of the band's law.
  struct CrackedElasticity {
    double lambda = 0.0, p_wave = 1.0, youngs = 1.0;
    CrackedElasticity() = default;
    explicit CrackedElasticity(const ElasticMaterial &m) :
        lambda(m.bulk_modulus() - 2.0 / 3.0 * m.shear_modulus()), p_wave(m.p_wave_modulus()),
        youngs(m.youngs_modulus)
    {
    }
  };

  // The cracks as strains (Rots 1988): the strain is the skeleton's elastic strain plus an
  // opening strain e_k n_k n_k across each open plane, so that in the frame the carried
  // stress is sigma = C (eps - eps_crack):
  //   sigma_ll = sigma_eff_ll - lambda sum_k e_k - 2 G e_l,
  // sigma_eff = C eps the effective stress.  A crack's opening does not pull the skeleton's
  // other planes along by the Poisson coupling, as a damaged effective stress would: across
  // a fully open plane a body strained along its normal carries nothing at all.  A plane of
  // damage d has opened along the band's law as a bar in uniaxial tension does: at history
  // kappa it carries s = (1 - d) E kappa at the opening e = d kappa, so that it unloads and
  // reloads on the secant sigma_kk = k e, k = (1 - d) E / d, and a band of width l_c takes
  // G_f per unit crack area whatever its frame holds.
  inline double crack_secant(const CrackedElasticity &m, double d)
  {
    return d >= 1.0 ? 0.0 : (1.0 - d) * m.youngs / d;
  }

  // the opening of a plane of damage d > 0 on its secant, A its normal stress were it shut:
  // A - M e = k e, and shut (e = 0) under compression
  inline double secant_opening(const CrackedElasticity &m, double d, double shut_stress)
  {
    return shut_stress > 0.0 ? shut_stress / (m.p_wave + crack_secant(m, d)) : 0.0;
  }

  // the plane's normal stress were it shut, the other planes' openings e: sigma_eff_kk less
  // the Poisson share of their openings
  inline double shut_normal_stress(const CrackedElasticity &m, const double local[3][3],
                                   const double e[3], int k)
  {
    return local[k][k] - m.lambda * (e[0] + e[1] + e[2] - e[k]);
  }

  // the frame's components of the effective stress
  inline void frame_stress(const double effective[6], const double n[3][3], double local[3][3])
  {
    for (int a = 0; a < 3; a++)
      for (int b = a; b < 3; b++)
        local[a][b] = local[b][a] = frame_component(effective, n[a], n[b]);
  }

  // The openings on the planes' secants: on the open set O, (2 G + k_i) e_i + lambda
  // sum_O e = sigma_eff_ii, whose sum S = sum_O e is S = sum(A_i / (2 G + k_i)) / (1 +
  // lambda sum 1 / (2 G + k_i)); a cracked plane outside O is shut, its normal stress
  // sigma_eff_kk - lambda S <= 0.  The matrix is diagonal plus lambda 1 1^T, positive
  // definite, so one set of open planes satisfies both; the sets are tried from all the
  // cracked planes down.
  template <int DIM>
  inline void secant_openings(const CrackedElasticity &m, const double local[3][3],
                              const double frame[], double e[3])
  {
    e[0] = e[1] = e[2] = 0.0;
    const double *d = frame + PLANE_DAMAGE;
    int cracked = 0;
    for (int k = 0; k < DIM; k++)
      if (d[k] > 0.0) cracked |= 1 << k;
    const double two_g = m.p_wave - m.lambda;
    for (int open = cracked; open > 0; open = (open - 1) & cracked) {
      double weighted = 0.0, weights = 0.0;
      for (int k = 0; k < DIM; k++)
        if (open & (1 << k)) {
          const double stiffness = two_g + crack_secant(m, d[k]);
          weighted += local[k][k] / stiffness;
          weights += 1.0 / stiffness;
        }
      const double sum = weighted / (1.0 + m.lambda * weights);
      bool consistent = true;
      for (int k = 0; k < DIM && consistent; k++) {
        if (!(cracked & (1 << k))) continue;
        const double shut = local[k][k] - m.lambda * sum;
        consistent = open & (1 << k) ? shut > 0.0 : shut <= 0.0;
      }
      if (!consistent) continue;
      for (int k = 0; k < DIM; k++)
        if (open & (1 << k))
          e[k] = (local[k][k] - m.lambda * sum) / (two_g + crack_secant(m, d[k]));
      return;
    }
  }

  // How a crack's faces carry shear: an open crack keeps the share beta (the retention);
  // faces pressed shut hold the rest by friction, up to mu times the pressure across them.
  struct CrackFaces {
    double retention = 0.0, friction = 0.0;
  };

  // The shear tau that a plane of damage d lets through, pressed shut by the pressure p
  // (0 when open): of the share (1 - beta) tau a crack lets slide, the friction holds up to
  // mu p.  An intact plane carries tau.  What the friction holds goes to zero with p as a
  // crack opens, and grows from it as it shuts, so that the stress is continuous through
  // the crack's closure: faces that held the effective stress's shear in full once shut
  // would give back in one step all the shear strain an open crack slid through.  The
  // friction keeps no history of the slip: it acts on the total shear strain, so faces that
  // slid while open and then shut hold at most mu p of that slip.
  inline double face_shear(double tau, double d, double pressure, const CrackFaces &faces)
  {
    const double sliding = (1.0 - faces.retention) * tau;
    const double grip = pressure > 0.0 ? faces.friction * pressure : 0.0;
    const double held = std::fabs(sliding) < grip ? sliding : std::copysign(grip, sliding);
    return tau - d * (sliding - held);
  }

  // The stress a particle carries, in the frame: the openings' strains taken off the
  // effective stress (above); between two planes the smaller in magnitude of the shears
  // their faces let through (face_shear), the weaker plane's.
  template <int DIM>
  inline void degrade_fixed_cracks(const double effective[6], const double frame[],
                                   const CrackFaces &faces, const CrackedElasticity &m,
                                   double nominal[6])
  {
    for (int c = 0; c < 6; c++) nominal[c] = effective[c];
    if (!frame_fixed(frame)) return;
    double n[3][3], local[3][3], e[3];
    frame_normals(frame, n);
    frame_stress(effective, n, local);
    secant_openings<DIM>(m, local, frame, e);
    const double opened = e[0] + e[1] + e[2];
    for (int k = 0; k < 3; k++) local[k][k] -= m.lambda * opened + (m.p_wave - m.lambda) * e[k];
    // in 2D the plane across n3 does not crack
    const double d[3] = {frame[PLANE_DAMAGE], frame[PLANE_DAMAGE + 1],
                         DIM == 3 ? frame[PLANE_DAMAGE + 2] : 0.0};
    for (int a = 0; a < 3; a++)
      for (int b = a + 1; b < 3; b++) {
        const double across_a = face_shear(local[a][b], d[a], -local[a][a], faces);
        const double across_b = face_shear(local[a][b], d[b], -local[b][b], faces);
        local[a][b] = local[b][a] = std::fabs(across_a) < std::fabs(across_b) ? across_a : across_b;
      }
    // back to the lab frame: sum over a, b of local[a][b] n[a] n[b]^T
    constexpr int row[6] = {0, 1, 2, 0, 0, 1};
    constexpr int col[6] = {0, 1, 2, 1, 2, 2};
    for (int c = 0; c < 6; c++) {
      double sum = 0.0;
      for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) sum += local[a][b] * n[a][row[c]] * n[b][col[c]];
      nominal[c] = sum;
    }
  }

  // The history at which a plane, its normal stress A were it shut, sits on the band's
  // law: A - M e(kappa) = s(kappa), with e = kappa - s / E the opening, that is
  // g(kappa) = A - M kappa + (M / E - 1) s(kappa) = 0, from the history kappa_0 reached
  // (g(kappa_0) > 0).  g falls strictly (s falls past the peak), so Newton's steps kept
  // inside the bracket [kappa_0, (A + (M / E - 1) sigma_t) / M], where g <= 0, find it.
  inline double loaded_history(const CrackBand &band, const CrackedElasticity &m, double shut,
                               double reached)
  {
    const double excess = m.p_wave / m.youngs - 1.0;
    auto g = [&](double kappa) {
      return shut - m.p_wave * kappa + excess * band.stress(kappa);
    };
    double lo = reached, hi = (shut + excess * band.strength()) / m.p_wave;
    double kappa = lo;
    for (int iteration = 0; iteration < 100; iteration++) {
      const double value = g(kappa);
      if (value > 0.0)
        lo = kappa;
      else
        hi = kappa;
      const double slope = -m.p_wave + excess * band.stress_slope(kappa);
      double next = kappa - value / slope;
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (std::fabs(next - kappa) <= 1e-15 * kappa || hi - lo <= 1e-15 * hi) return next;
      kappa = next;
    }
    return kappa;
  }

  // one plane's step: the opening it takes, its damage, and the damage its stress calls for
  struct PlaneStep {
    double opening, damage, target;
  };

  // A plane of damage d at the step's start (the band's history there: history), its normal
  // stress A were it shut: shut under
  // compression; on its secant while that stays inside the band's law (an intact plane:
  // below the strength); else loaded along the law, its damage bounded by max_increment a
  // step past the damage at which it carries its strength (rate_bounded of sph_damage.h).
  inline PlaneStep load_plane(const CrackBand &band, const CrackedElasticity &m, double shut,
                              double d, double history, double max_increment)
  {
    if (!(shut > 0.0)) return {0.0, d, d};
    if (d > 0.0) {
      const double opened = secant_opening(m, d, shut);
      if (d >= 1.0 || shut - m.p_wave * opened <= band.stress(history)) return {opened, d, d};
    } else if (shut <= band.strength()) {
      return {0.0, 0.0, 0.0};
    }
    const double target = std::fmax(d, band.damage(loaded_history(band, m, shut, history)));
    double reached = target;
    if (still_cracking(target, d, max_increment)) {
      // the damage whose secant carries the strength: k = sigma_t M / (A - sigma_t)
      const double excess = shut - band.strength();
      const double at_strength =
          m.youngs * excess / (m.youngs * excess + band.strength() * m.p_wave);
      reached = rate_bounded(d, target, max_increment, at_strength);
    }
    return {secant_opening(m, reached, shut), reached, target};
  }

  // The planes load one another only through the Poisson share of their openings, lambda /
  // (2 G + lambda) or less of a change a pass: the passes end once no damage moves by more
  // than round-off, within a bound that only planes softening together near snap-back reach.
  constexpr int CRACK_PASSES = 60;
  constexpr double DAMAGE_SETTLED = 1e-14;

  // one step of softening of all the planes: the largest damage reached, and whether any
  // plane still cracks (its damage more than one step's growth behind its target)
  struct FixedCrackStep {
    double damage;
    bool cracking;
  };

  // After the effective stress was advanced: an intact particle cracks as under the
  // rotating split, on its largest principal stress, and fixes its frame there; from then
  // on each plane opens and softens on its own normal stress, the planes' openings found
  // together (above).  target: the damage each plane's stress calls for.
  template <int DIM>
  inline FixedCrackStep soften_planes(const CrackBand &band, const CrackedElasticity &m,
                                      const double effective[6], double frame[],
                                      double max_increment, double target[3])
  {
    target[0] = target[1] = target[2] = 0.0;
    if (!frame_fixed(frame)) {
      if (!(soften_step<DIM>(band, effective, 0.0, max_increment).damage > 0.0))
        return {0.0, false};
      fix_crack_frame<DIM>(effective, frame);
    }
    double n[3][3], local[3][3];
    frame_normals(frame, n);
    frame_stress(effective, n, local);
    double *d = frame + PLANE_DAMAGE;
    double start[3], history[3];
    for (int k = 0; k < 3; k++) {
      start[k] = target[k] = d[k];
      history[k] = k < DIM ? band.history(d[k]) : 0.0;
    }
    // each pass loads every plane on the openings of the others' damages so far, until the
    // damages hold (two passes where one plane cracks)
    for (int pass = 0; pass < CRACK_PASSES; pass++) {
      double e[3];
      secant_openings<DIM>(m, local, frame, e);
      bool moved = false;
      for (int k = 0; k < DIM; k++) {
        const PlaneStep step = load_plane(band, m, shut_normal_stress(m, local, e, k), start[k],
                                          history[k], max_increment);
        if (std::fabs(step.damage - d[k]) > DAMAGE_SETTLED) moved = true;
        d[k] = step.damage;
        target[k] = step.target;
      }
      if (!moved) break;
    }
    bool cracking = false;
    for (int k = 0; k < DIM; k++)
      if (still_cracking(target[k], d[k], max_increment)) cracking = true;
    // the two principal solvers may part in round-off at the strength: a frame whose planes
    // all stayed intact is no frame
    if (!frame_fixed(frame))
      for (int k = 0; k < CRACK_FRAME_SIZE; k++) frame[k] = 0.0;
    return {largest_plane_damage(frame), cracking};
  }

  template <int DIM>
  inline FixedCrackStep soften_fixed_cracks(const CrackBand &band, const CrackedElasticity &m,
                                            const double effective[6], double frame[],
                                            double max_increment)
  {
    double target[3];
    return soften_planes<DIM>(band, m, effective, frame, max_increment, target);
  }

  // Whether a particle still cracks: the damage of one of its planes more than one step's
  // growth behind what its normal stress calls for, on the openings of the present damages
  // (the softening step's own answer once its passes have settled), without advancing
  // anything.  An intact particle: on its largest principal stress.
  template <int DIM>
  inline bool fixed_cracks_lag(const CrackBand &band, const CrackedElasticity &m,
                               const double effective[6], const double frame[],
                               double max_increment)
  {
    if (!frame_fixed(frame)) {
      const SofteningStep first = soften_step<DIM>(band, effective, 0.0, HUGE_VAL);
      return still_cracking(first.target, 0.0, max_increment);
    }
    double n[3][3], local[3][3], e[3];
    frame_normals(frame, n);
    frame_stress(effective, n, local);
    secant_openings<DIM>(m, local, frame, e);
    for (int k = 0; k < DIM; k++) {
      const double d = frame[PLANE_DAMAGE + k];
      const PlaneStep step =
          load_plane(band, m, shut_normal_stress(m, local, e, k), d, band.history(d), HUGE_VAL);
      if (still_cracking(step.target, d, max_increment)) return true;
    }
    return false;
  }

}    // namespace SPHSoil
}    // namespace LAMMPS_NS

#endif
