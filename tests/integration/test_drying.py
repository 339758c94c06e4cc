"""fix sph/moisture against theory: diffusion, evaporation, drying shrinkage and curl.

- Diffusion in a column held at a surface water content against the analytic series.
- Water conserved to round-off with no evaporation; the mass evaporated through flat faces and
  through the faces of a pre-cut crack equal to the imposed flux times their area.
- A free strip dried from its top curls with Timoshenko's curvature for its shrinkage profile.
- Restarts continue bitwise; 1, 2 and 3 ranks agree.
"""

import math

import numpy as np
import pytest

from sphsoil.lammps_output import thermo_runs

COLUMN = """
units           si
dimension       2
atom_style      sph/solid
atom_modify     map array
comm_modify     vel yes
boundary        p s p
lattice         sq {dx} origin 0.5 0.5 0.0
region          box block 0 {width} 0 {top} -0.5 0.5 units box
create_box      1 box
create_atoms    1 box
set             group all mass {mass}
set             group all sph/rho 1330
pair_style      sph/solid {dx}
neighbor        {skin} bin
pair_coeff      * * file mining_waste.sphsoil mining_waste
fix             water all property/atom d_w
set             group all d_w 0.3
region          reservoir block INF INF {held_from} INF INF INF units box
group           held region reservoir
set             group held d_w 0.1
fix             integrate all sph/solid
fix             dry all sph/moisture field d_w diffusivity * {D} dt {dtw} fixed held
timestep        1e-6
run             {steps}
write_dump      all custom column.dump id y d_w modify sort id
"""


def series(z, t, length, diffusivity, w0, ws, terms=400):
    """Slab 0 < z < length, no flux at 0, w = ws at length, w = w0 at t = 0."""
    out = np.zeros_like(z)
    for n in range(terms):
        k = (2 * n + 1) * math.pi / (2 * length)
        out += 4 * (-1) ** n / ((2 * n + 1) * math.pi) * np.cos(k * z) * math.exp(-diffusivity * k * k * t)
    return ws + (w0 - ws) * out


def read_dump(path):
    return np.loadtxt(path, skiprows=9)


def column_error(lmp_run, dx, boundary_offset):
    """Largest error over the column, relative to w0 - ws, with the held boundary taken at
    (rows + boundary_offset) dx: 20 mm of soil under three held rows."""
    rows, diffusivity, duration = round(0.02 / dx), 1e-8, 4000.0
    dtw = 10.0 * (dx / 1e-3) ** 2        # the same fraction of the stable step at every dx
    lmp_run.script(COLUMN.format(dx=dx, width=4 * dx, top=(rows + 3) * dx, mass=1330 * dx * dx,
                                 skin=0.3 * dx, held_from=rows * dx, D=diffusivity, dtw=dtw,
                                 steps=round(duration / dtw)))
    d = read_dump(lmp_run.workdir / "column.dump")
    z, w = d[:, 1], d[:, 2]
    soil = z < rows * dx
    ref = series(z[soil], duration, (rows + boundary_offset) * dx, diffusivity, 0.3, 0.1)
    return np.abs(w[soil] - ref).max() / 0.2


def test_column_matches_the_series_within_one_percent(lmp_run):
    # the free face half a spacing below the bottom row, the held value at the first held row
    assert column_error(lmp_run, 1e-3, 0.5) < 0.01


def test_column_converges_at_second_order(lmp_run):
    # the held rows act as a boundary 0.56 dx beyond the last free row (doc/drying.md); there
    # the error falls fourfold when dx is halved
    coarse = column_error(lmp_run, 1e-3, 0.56)
    fine = column_error(lmp_run, 0.5e-3, 0.56)
    assert coarse < 2e-3
    assert coarse / fine > 3.5, (coarse, fine)


SLAB = """
units           si
dimension       3
atom_style      sph/solid
atom_modify     map array
comm_modify     vel yes
boundary        p p s
lattice         sc 1e-3 origin 0.5 0.5 0.5
region          box block 0 8e-3 0 6e-3 -3e-3 {height} units box
create_box      2 box
region          soil block 0 8e-3 0 6e-3 0 {height} units box
region          base block 0 8e-3 0 6e-3 -3e-3 0 units box
create_atoms    1 region soil
create_atoms    2 region base
{cut}
group           soil type 1
group           base type 2
set             group all mass 1.33e-6
set             group all sph/rho 1330
pair_style      sph/solid 1e-3
neighbor        3e-4 bin
pair_coeff      * * file mining_waste.sphsoil mining_waste
neigh_modify    exclude group base base
fix             water all property/atom d_w
variable        profile atom 0.1+0.2*z/{height}
set             group soil d_w v_profile
fix             integrate soil sph/solid
fix             base base sph/wall zlo 0.0
fix             dry soil sph/moisture field d_w diffusivity * 1e-8 dt 10 {evaporation}
timestep        1e-6
thermo_style    custom step f_dry f_dry[2] f_dry[3] f_dry[4]
thermo_modify   format float %.17g
thermo          50
run             200
"""


def drying_record(lmp_run):
    """Drying time, water, evaporated mass and free surface along the last run."""
    run = thermo_runs(lmp_run.workdir / "log.lammps")[-1]
    return run["f_dry"], run["f_dry[2]"], run["f_dry[3]"], run["f_dry[4]"]


def test_water_is_conserved_without_evaporation(lmp_run):
    lmp_run.script(SLAB.format(height="6e-3", cut="", evaporation=""))
    _, water, evaporated, _ = drying_record(lmp_run)
    assert abs(water[-1] - water[0]) <= 1e-13 * water[0], water
    assert evaporated[-1] == 0.0


def test_evaporation_through_a_flat_face(lmp_run):
    # the free top of 8 x 6 mm (the base below is sealed, the sides periodic)
    flux = 2e-5
    lmp_run.script(SLAB.format(height="6e-3", cut="", evaporation=f"evaporation flux {flux}"))
    time, water, evaporated, surface = drying_record(lmp_run)
    area = 8e-3 * 6e-3
    assert surface[0] == pytest.approx(area, rel=1e-9)
    assert evaporated[-1] == pytest.approx(flux * area * time[-1], rel=0.01)
    # what left the soil is what evaporated
    assert water[0] - water[-1] == pytest.approx(evaporated[-1], rel=1e-9)


def test_evaporation_through_the_faces_of_a_pre_cut_crack(lmp_run):
    # a slot 3 mm wide (wider than the kernel's 2.6 mm reach) cut through the layer and the
    # base: its two faces of 6 x 6 mm dry.  The layer's top is closed by a sealing lid of a
    # third type, so that the faces are the only free surface (where a face meets a free top,
    # the edge particles count their area once, not once per face: doc/drying.md)
    cut = ("region lid block 0 8e-3 0 6e-3 6e-3 9e-3 units box\n"
           "create_atoms 3 region lid\n"
           "region slot block 3e-3 6e-3 INF INF INF INF units box\n"
           "delete_atoms region slot\n")
    script = SLAB.format(height="6e-3", cut=cut, evaporation="evaporation flux 2e-5")
    script = script.replace("block 0 8e-3 0 6e-3 -3e-3 6e-3 units box\ncreate_box      2",
                            "block 0 8e-3 0 6e-3 -3e-3 9e-3 units box\ncreate_box      3")
    lmp_run.script(script)
    time, _, evaporated, surface = drying_record(lmp_run)
    faces = 2 * 6e-3 * 6e-3
    assert surface[0] == pytest.approx(faces, rel=0.01)
    assert evaporated[-1] == pytest.approx(2e-5 * faces * time[-1], rel=0.01)


STRIP = """
units           si
dimension       2
atom_style      sph/solid
atom_modify     map array
comm_modify     vel yes
boundary        s s p
lattice         sq {dx} origin 0.5 0.5 0.0
region          box block 0 0.04 0 0.004 -0.5 0.5 units box
create_box      1 box
create_atoms    1 box
set             group all mass $(1330*{dx}^2)
set             group all sph/rho 1330
pair_style      sph/solid {dx}
neighbor        $(0.3*{dx}) bin
pair_coeff      * * file mining_waste.sphsoil mining_waste
fix             water all property/atom d_w
set             group all d_w 0.3
compute         reference all property/atom x0 y0
fix             integrate all sph/solid
# the top dries: the face's area lies on the particles within the kernel's reach of it
region          top block INF INF $(0.004-3*{dx}) INF INF INF units box
fix             dry all sph/moisture field d_w diffusivity * 1e-8 dt 5 every 20 &
                evaporation flux 1e-4 region top shrinkage 0.2 0.0 rule {rule}
fix             damp all viscous $(1330*{dx}^2/0.002)
timestep        $(0.9*f_integrate)
run             4000
unfix           dry
run             20000
write_dump      all custom strip.dump id x y c_reference[1] c_reference[2] d_w modify sort id
"""


@pytest.mark.parametrize("rule,free_strain", [("eigenstrain", 1.2), ("paper", 1.2 * 0.6)])
def test_strip_dried_from_its_top_curls_as_timoshenko(lmp_run, rule, free_strain):
    """Free strip 40 x 4 mm dried from its top for 1000 s; the curvature of the settled strip
    against Timoshenko's for its shrinkage profile, kappa = 12 / H^3 int eps (z - H/2) dz,
    with eps the in-plane free strain of plane strain: (1 + nu) beta (w0 - w) as an
    eigenstrain, (1 + nu)(1 - 2 nu) times that under the paper's rule."""
    dx, height, length, beta = 0.5e-3, 0.004, 0.04, 0.2
    lmp_run.script(STRIP.format(dx=dx, rule=rule))
    d = read_dump(lmp_run.workdir / "strip.dump")
    x, y, y0, w = d[:, 1], d[:, 2], d[:, 4], d[:, 5]
    rows = np.unique(np.round(y0, 9))
    eps = np.array([free_strain * beta * (0.3 - w[np.isclose(y0, r)].mean()) for r in rows])
    predicted = 12 / height ** 3 * np.sum(eps * (rows - height / 2)) * dx
    middle = np.isclose(y0, rows[len(rows) // 2 - 1]) | np.isclose(y0, rows[len(rows) // 2])
    away_from_ends = np.abs(d[:, 3] - length / 2) < length / 2 - height
    fit = np.polyfit(x[middle & away_from_ends], y[middle & away_from_ends], 2)
    measured = 2 * fit[0]
    assert predicted > 0.3          # the profile is steep enough to measure
    assert measured == pytest.approx(predicted, rel=0.05)


RESTART = SLAB.replace("run             200\n", "{runs}")


def dump_values(path):
    d = read_dump(path)
    return d[np.argsort(d[:, 0])]


def test_restart_continues_bitwise(lmp_run):
    evaporation = "evaporation flux 2e-5 shrinkage 0.2 0.0"
    dump = "write_dump soil custom {name} id d_w c_s[*] modify format float %.17g\n"
    stress = "compute s soil property/atom sxx syy szz\n"
    whole = RESTART.format(height="6e-3", cut="", evaporation=evaporation,
                           runs=stress + "run 100\nrun 100\n" + dump.format(name="whole.dump"))
    lmp_run.script(whole, name="in.whole")
    first = RESTART.format(height="6e-3", cut="", evaporation=evaporation,
                           runs=stress + "run 100\nwrite_restart half.restart\n")
    lmp_run.script(first, name="in.first")
    second = f"""
read_restart    half.restart
pair_style      sph/solid 1e-3
pair_coeff      * * file mining_waste.sphsoil mining_waste
neighbor        3e-4 bin
neigh_modify    exclude group base base
comm_modify     vel yes
fix             water all property/atom d_w
fix             integrate soil sph/solid
fix             base base sph/wall zlo 0.0
fix             dry soil sph/moisture field d_w diffusivity * 1e-8 dt 10 {evaporation}
{stress}timestep        1e-6
thermo_style    custom step f_dry f_dry[2] f_dry[3] f_dry[4]
run 100
{dump.format(name="continued.dump")}"""
    lmp_run.script(second, name="in.second")
    assert np.array_equal(dump_values(lmp_run.workdir / "whole.dump"),
                          dump_values(lmp_run.workdir / "continued.dump"))


@pytest.mark.parametrize("nprocs", [2, 3])
def test_ranks_agree(lmp_run, nprocs):
    evaporation = "evaporation flux 2e-5 shrinkage 0.2 0.0"
    text = RESTART.format(height="6e-3", cut="", evaporation=evaporation,
                          runs="run 200\nwrite_dump soil custom {name} id d_w modify format float %.17g\n")
    lmp_run.script(text.replace("{name}", "one.dump"), name="in.one")
    lmp_run.script(text.replace("{name}", "many.dump"), name="in.many", nprocs=nprocs)
    one = dump_values(lmp_run.workdir / "one.dump")
    many = dump_values(lmp_run.workdir / "many.dump")
    assert np.allclose(one, many, rtol=1e-12, atol=0.0)
