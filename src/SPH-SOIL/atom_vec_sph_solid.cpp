/* ----------------------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#include "atom_vec_sph_solid.h"

#include "atom.h"
#include "domain.h"
#include "fix.h"
#include "fix_sph_damage.h"
#include "modify.h"
#include "sph_damage.h"

#include <cfloat>
#include <cmath>
#include <vector>

using namespace LAMMPS_NS;

namespace {
// Names understood by compute property/atom (and so by dump custom), in this order: sxx ...
// are the stress a particle carries, sxx_eff ... the stored field (under the crack band
// model of fix sph/damage the effective stress, of which a particle carries the part its
// damage leaves; otherwise the same)
const char *const property_names[] = {
    "rho", "drho", "damage", "sxx",     "syy",     "szz",     "sxy",     "sxz",     "syz",
    "x0",  "y0",   "z0",     "sxx_eff", "syy_eff", "szz_eff", "sxy_eff", "sxz_eff", "syz_eff"};
constexpr int nproperties = sizeof(property_names) / sizeof(property_names[0]);
enum {
  RHO = 0,
  DRHO,
  DAMAGE,
  STRESS_FIRST,
  STRESS_LAST = STRESS_FIRST + 5,
  X0_FIRST,
  X0_LAST = X0_FIRST + 2,
  STORED_FIRST
};

// read_data rejects subnormal numbers: values below DBL_MIN in magnitude are written as zero
void flush_subnormal(double **buf, int n, int first, int last)
{
  for (int i = 0; i < n; i++)
    for (int c = first; c <= last; c++)
      if (std::fabs(buf[i][c]) < DBL_MIN) buf[i][c] = 0.0;
}
}    // namespace

/* ---------------------------------------------------------------------- */

AtomVecSPHSolid::AtomVecSPHSolid(LAMMPS *lmp) : AtomVec(lmp)
{
  molecular = Atom::ATOMIC;
  mass_type = PER_ATOM;

  atom->rmass_flag = 1;
  atom->rho_flag = 1;
  atom->x0_flag = 1;
  atom->smd_stress_flag = 1;
  atom->damage_flag = 1;

  // Ghosts carry what the pair style's two passes read: mass and density (density changes
  // every step, so it also rides forward communication).  Stress reaches ghosts through
  // the pair style's own communication of stress/rho^2 and artificial stress.
  fields_grow = {"rmass", "rho", "drho", "x0", "smd_stress", "damage"};
  fields_copy = {"rmass", "rho", "drho", "x0", "smd_stress", "damage"};
  fields_comm = {"rho"};
  fields_comm_vel = {"rho"};
  fields_reverse = {};
  // damage reaches ghosts: where cracks cut pairs, the pair style reads it there
  fields_border = {"rmass", "rho", "damage"};
  fields_border_vel = {"rmass", "rho", "damage"};
  fields_exchange = {"rmass", "rho", "x0", "smd_stress", "damage"};
  fields_restart = {"rmass", "rho", "x0", "smd_stress", "damage"};
  fields_create = {"rmass", "rho", "drho", "x0", "smd_stress", "damage"};
  // read_data takes lines of at most 256 characters: the stress rides in the Velocities
  // section, so that every field round-trips at full precision
  fields_data_atom = {"id", "type", "rmass", "rho", "damage", "x0", "x"};
  fields_data_vel = {"id", "v", "smd_stress"};

  atom->add_peratom_change_columns("smd_stress", 6);
  setup_fields();
  // write_data sizes the Velocities section by size_velocity, which setup_fields() takes from
  // the fields communicated with velocities (here only rho); comm only uses it as an upper
  // bound for buffer sizes, so the larger value is safe there
  size_velocity = size_data_vel - 1;
}

/* ---------------------------------------------------------------------- */

void AtomVecSPHSolid::grow_pointers()
{
  x = atom->x;
  x0 = atom->x0;
  stress = atom->smd_stress;
  rmass = atom->rmass;
  rho = atom->rho;
  drho = atom->drho;
  damage = atom->damage;
}

/* ----------------------------------------------------------------------
   created atoms start undeformed at their own reference position; mass and
   density stay zero until set, so that a forgotten "set" is caught by the
   pair style instead of silently using a default material
------------------------------------------------------------------------- */

void AtomVecSPHSolid::create_atom_post(int ilocal)
{
  for (int k = 0; k < 3; k++) x0[ilocal][k] = x[ilocal][k];
}

/* ----------------------------------------------------------------------
   the data file holds x0, damage and (Velocities section) stress, so
   write_data / read_data round-trip a deformed, damaged state; only the
   rate is reset
------------------------------------------------------------------------- */

void AtomVecSPHSolid::data_atom_post(int ilocal)
{
  drho[ilocal] = 0.0;
}

/* ----------------------------------------------------------------------
   Atoms: id type mass rho damage x0(3) x(3) [image]; Velocities: id v(3) stress(6)
------------------------------------------------------------------------- */

void AtomVecSPHSolid::pack_data(double **buf)
{
  AtomVec::pack_data(buf);
  flush_subnormal(buf, atom->nlocal, 2, 10);
}

/* ----------------------------------------------------------------------
   every value in its shortest exact form (the generic writer gives scalar
   fields 16 digits, which can lose the last bit of density and mass)
------------------------------------------------------------------------- */

void AtomVecSPHSolid::write_data(FILE *fp, int n, double **buf)
{
  // type labels are private to AtomVec's own writer: use it, with its 16-digit scalars
  if (atom->labelmapflag) {
    AtomVec::write_data(fp, n, buf);
    return;
  }
  for (int i = 0; i < n; i++) {
    utils::print(fp, "{} {}", ubuf(buf[i][0]).i, ubuf(buf[i][1]).i);
    for (int c = 2; c <= 10; c++) utils::print(fp, " {}", buf[i][c]);
    utils::print(fp, " {} {} {}\n", ubuf(buf[i][11]).i, ubuf(buf[i][12]).i, ubuf(buf[i][13]).i);
  }
}

/* ---------------------------------------------------------------------- */

void AtomVecSPHSolid::pack_vel(double **buf)
{
  AtomVec::pack_vel(buf);
  flush_subnormal(buf, atom->nlocal, 1, 9);
}

/* ---------------------------------------------------------------------- */

int AtomVecSPHSolid::property_atom(const std::string &name)
{
  for (int index = 0; index < nproperties; index++)
    if (name == property_names[index]) return index;
  return -1;
}

/* ---------------------------------------------------------------------- */

void AtomVecSPHSolid::pack_property_atom(int index, double *buf, int nvalues, int groupbit)
{
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const bool split = stress_is_effective();
  const bool planar = domain->dimension == 2;
  // under split fixed the fix's frames give the stress its atoms carry
  std::vector<const FixSPHDamage *> fixed_cracks;
  if (index >= STRESS_FIRST && index <= STRESS_LAST)
    for (auto &fix : modify->get_fix_by_style("^sph/damage")) {
      auto damage_fix = dynamic_cast<const FixSPHDamage *>(fix);
      if (damage_fix && damage_fix->has_fixed_cracks()) fixed_cracks.push_back(damage_fix);
    }

  for (int i = 0, n = 0; i < nlocal; i++, n += nvalues) {
    if (!(mask[i] & groupbit)) {
      buf[n] = 0.0;
      continue;
    }
    if (index == RHO)
      buf[n] = rho[i];
    else if (index == DRHO)
      buf[n] = drho[i];
    else if (index == DAMAGE)
      buf[n] = damage[i];
    else if (index <= STRESS_LAST) {
      double carried[6];
      const FixSPHDamage *owner = FixSPHDamage::fixed_crack_owner(fixed_cracks, mask[i]);
      const double d = split ? damage[i] : 0.0;
      if (owner)
        owner->carried_stress(i, carried);
      else if (planar)
        SPHSoil::degrade_tension<2>(stress[i], d, carried);
      else
        SPHSoil::degrade_tension<3>(stress[i], d, carried);
      buf[n] = carried[index - STRESS_FIRST];
    } else if (index <= X0_LAST) {
      buf[n] = x0[i][index - X0_FIRST];
    } else {
      buf[n] = stress[i][index - STORED_FIRST];
    }
  }
}

/* ----------------------------------------------------------------------
   under the crack band model of fix sph/damage the stress field is the
   effective stress
------------------------------------------------------------------------- */

bool AtomVecSPHSolid::stress_is_effective() const
{
  for (auto &fix : modify->get_fix_by_style("^sph/damage")) {
    int dim = 0;
    auto effective = static_cast<int *>(fix->extract("effective_stress", dim));
    if (effective && *effective) return true;
  }
  return false;
}
