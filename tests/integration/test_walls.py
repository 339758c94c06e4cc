"""Two virtual-particle walls that meet at a corner: a block in the corner of a floor (zlo)
and a side wall (xlo), pressed into it by a body force along the corner's diagonal, is the
same block mirrored in the plane x = z.  The particles near the corner have partners on both
walls, each taken with its own wall's plane, velocity and interface; a wall taken for the
other would break the mirror."""

import numpy as np
import pytest

from sphsoil.lammps_output import last_frame

# the set-up both inputs start with: a block on a lattice of 1 mm, periodic along y
PREAMBLE = """
units           si
atom_style      sph/solid
atom_modify     map array
comm_modify     vel yes
boundary        s p s
lattice         sc 1e-3 origin 0.5 0.5 0.5
"""

INPUT = PREAMBLE + """region          box block -3 6 0 4 -3 6
create_box      2 box
region          soil block 0 6 INF INF 0 6
region          side block -3 0 INF INF 0 6
region          floor block 0 6 INF INF -3 0
create_atoms    1 region soil
create_atoms    2 region side
create_atoms    2 region floor
group           soil type 1
group           side region side
group           floor region floor
group           virtual type 2
set             group all mass $(1330*1e-9)
set             group all sph/rho 1330
pair_style      sph/solid 1e-3
pair_coeff      * * 4e6 0.2 1330
neighbor        3e-4 bin
neigh_modify    exclude group virtual virtual
fix             integrate soil sph/solid
fix             side side sph/wall xlo 0.0 ${interface}
fix             floor floor sph/wall zlo 0.0 ${interface}
fix             press soil gravity 2000.0 vector -1 0 -1
timestep        $(0.9*f_integrate)
compute         s soil property/atom sxx szz sxz x0 y0 z0
dump            out soil custom 400 final.dump id xu yu zu c_s[*]
dump_modify     out sort id format float %.17g
run             400
"""


@pytest.mark.parametrize("interface", ["", "shear_strength 100"])
def test_block_in_a_corner_is_its_own_mirror(lmp_run, interface):
    lmp_run.script(INPUT.replace("${interface}", interface))
    step, _, s = last_frame(lmp_run.workdir / "final.dump")
    assert step == 400
    x0, y0, z0 = s["c_s[4]"], s["c_s[5]"], s["c_s[6]"]
    # each particle's mirror: the one whose reference position has x and z swapped
    key = {(round(a * 1e4), round(b * 1e4), round(c * 1e4)): n
           for n, (a, b, c) in enumerate(zip(x0, y0, z0))}
    mirror = np.array([key[(round(c * 1e4), round(b * 1e4), round(a * 1e4))]
                       for a, b, c in zip(x0, y0, z0)])
    ux, uz = s["xu"] - x0, s["zu"] - z0
    scale = np.abs(ux).max()
    assert scale > 1e-7    # the block was pressed into the corner
    print(f"largest displacement {scale:.3e} m")
    assert np.abs(ux - uz[mirror]).max() <= 1e-8 * scale
    assert np.abs(s["yu"] - y0 - (s["yu"] - y0)[mirror]).max() <= 1e-8 * scale
    stress = np.abs(s["c_s[1]"]).max()
    assert stress > 1.0
    assert np.abs(s["c_s[1]"] - s["c_s[2]"][mirror]).max() <= 1e-8 * stress
    assert np.abs(s["c_s[3]"] - s["c_s[3]"][mirror]).max() <= 1e-8 * stress


KEPT = PREAMBLE + """region          box block 0 8 0 4 -3 4
create_box      2 box
region          soil block INF INF INF INF 0 4
region          base block INF INF INF INF -3 0
region          notch block 2 5 INF INF 0 2
create_atoms    1 region soil
create_atoms    2 region base
group           soil type 1
group           base type 2
set             group all mass $(1330*1e-9)
set             group all sph/rho 1330
pair_style      sph/solid 1e-3
pair_coeff      * * 4e6 0.2 1330
neighbor        3e-4 bin
neigh_modify    exclude group base base
fix             integrate soil sph/solid
fix             base base sph/wall zlo 0.0
velocity        soil set 0.01 0.0 -0.02
timestep        1e-6
${before}
run             0
${between}
run             0
write_dump      soil custom forces.dump id fx fy fz modify sort id format float %.17g
"""


def test_wall_pairs_follow_the_atoms_between_runs(lmp_run):
    """Atoms deleted between two runs at the same step renumber the rest: the second run's
    wall forces are those of a run that deleted them before its first (the wall pairs are
    taken again, not kept from the first run's list)."""
    delete = "delete_atoms region notch compress no"
    forces = []
    for before, between in ((delete, ""), ("", delete)):
        lmp_run.script(KEPT.replace("${before}", before).replace("${between}", between))
        _, _, f = last_frame(lmp_run.workdir / "forces.dump")
        forces.append(f)
    fresh, kept = forces
    assert np.array_equal(fresh["id"], kept["id"])
    scale = np.abs(fresh["fz"]).max()
    assert scale > 0.0    # the base's viscosity acts on the moving soil
    for c in ("fx", "fy", "fz"):
        assert np.abs(kept[c] - fresh[c]).max() <= 1e-10 * scale, c
