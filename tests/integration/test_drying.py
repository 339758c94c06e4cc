"""fix sph/moisture against theory: diffusion, evaporation, drying shrinkage and curl.

- Diffusion in a column held at a surface water content against the analytic series.
- Water conserved to round-off with no evaporation; the mass evaporated through flat faces and
  through the faces of a pre-cut crack equal to the imposed flux times their area.
- Uniform drying loads the soil as the uniform shrinkage of fix sph/shrink does.
- A free strip dried from its top curls with Timoshenko's curvature for its shrinkage profile.
- Restarts continue bitwise, data files hold the water content; 1, 2 and 3 ranks agree.
"""

import math

import numpy as np
import pytest

from conftest import EXAMPLES
from sphsoil.lammps_output import last_frame, thermo_runs

# the commands every 2D test input starts with
SETUP_2D = """units           si
dimension       2
atom_style      sph/solid
atom_modify     map array
comm_modify     vel yes
"""

COLUMN = SETUP_2D + """boundary        p s p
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
    """The last frame of a text dump, its columns side by side."""
    _, _, columns = last_frame(path)
    return np.column_stack(list(columns.values()))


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


def test_surface_field_holds_each_particles_share_of_the_face(lmp_run):
    """surface d_name: each particle's area A_a, the same in every column of the lattice
    under the flat top, nothing deeper than the kernel's reach, and over the soil the free
    surface that the fix reports."""
    script = SLAB.format(height="6e-3", cut="", evaporation="evaporation flux 2e-5 "
                         "surface d_area")
    script = script.replace("fix             dry soil",
                            "fix             area soil property/atom d_area\n"
                            "fix             dry soil")
    script = script.replace("run             200", "run             200\n"
                            "write_dump soil custom area.dump id z d_area "
                            "modify format float %.17g")
    lmp_run.script(script)
    _, _, _, surface = drying_record(lmp_run)
    d = read_dump(lmp_run.workdir / "area.dump")
    z, area = d[:, 1], d[:, 2]
    assert area.sum() == pytest.approx(surface[-1], rel=1e-12)
    assert area.sum() == pytest.approx(8e-3 * 6e-3, rel=1e-6)
    # the particles that miss neighbours above the face within 2h = 2.6 spacings: two rows
    rows = np.rint((6e-3 - 0.5e-3 - z) / 1e-3).astype(int)
    assert np.all(area[rows >= 2] < 1e-12 * area.max())
    for r in range(2):
        layer = area[rows == r]
        assert layer.size == 48
        assert np.allclose(layer, layer[0], rtol=1e-9, atol=0.0), (r, layer)
    assert area[rows == 0][0] > area[rows == 1][0] > 0.0


def test_evaporation_by_transfer_to_the_air(lmp_run):
    """evaporation transfer k w_air: the flux k (w - w_air) through the flat top of a layer
    at w = 0.3, and with a large k a surface held near w_air and never below it."""
    k, w_air = 1e-4, 0.05
    script = SLAB.format(height="6e-3", cut="", evaporation=f"evaporation transfer {k} {w_air}")
    script = script.replace("variable        profile atom 0.1+0.2*z/6e-3",
                            "variable        profile atom 0.3")
    script = script.replace("thermo          50\nrun             200",
                            "thermo          1\nrun             1\n"
                            "fix fast soil sph/moisture field d_w diffusivity * 1e-8 "
                            f"dt 10 evaporation transfer 1e-1 {w_air}\nunfix dry\n"
                            "variable w atom d_w\ncompute w soil reduce min v_w\n"
                            "thermo_style custom step f_fast f_fast[2] f_fast[3] c_w\n"
                            "thermo 100\nrun 400")
    lmp_run.script(script)
    first, later = thermo_runs(lmp_run.workdir / "log.lammps")[-2:]
    area = 8e-3 * 6e-3
    assert first["f_dry[3]"][-1] == pytest.approx(k * (0.3 - w_air) * area * 10.0, rel=1e-12)
    # a large k holds the surface near w_air, which diffusion from below keeps it above
    assert np.all(later["c_w"] >= w_air)
    assert later["c_w"][-1] < w_air + 1e-3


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


PULLED = SETUP_2D + """boundary        s p p
lattice         sq 1e-3 origin 0.5 0.5 0.0
region          box block 0 30 0 8 -0.5 0.5
create_box      2 box
create_atoms    1 box
region          weak block 0.015 0.016 EDGE EDGE EDGE EDGE units box
set             region weak type 2
set             group all mass 1.33e-3
set             group all sph/rho 1330
region          left block EDGE 0.003 EDGE EDGE EDGE EDGE units box
region          right block 0.027 EDGE EDGE EDGE EDGE EDGE units box
region          gauge block 0.009 0.021 EDGE EDGE EDGE EDGE units box
group           left region left
group           right region right
group           gauge region gauge
pair_style      sph/solid 1e-3
neighbor        3e-4 bin
pair_coeff      * * file mining_waste.sphsoil mining_waste
fix             integrate all sph/solid
fix             damage gauge sph/damage energy * 0.1 strength 2 3900.0
fix             water all property/atom d_w
set             group all d_w 0.3
fix             dry all sph/moisture field d_w diffusivity * 1e-9 dt 1 every 100
variable        u atom (2*x-0.03)/0.024
variable        vx atom 1e-3*ternary(abs(v_u)>1,v_u/abs(v_u),v_u)
velocity        all set v_vx 0 0
fix             gl left setforce 0.0 NULL NULL
fix             gr right setforce 0.0 NULL NULL
velocity        left set -1e-3 0 0 units box
velocity        right set 1e-3 0 0 units box
timestep        $(0.9*f_integrate)
thermo_style    custom step f_dry[4]
thermo          2000
run             14000
"""


def test_faces_of_a_crack_that_the_damage_opens_dry(lmp_run):
    """A 2D strip 8 mm high, periodic across, pulled apart until a crack band has cut it at
    its weak section: the two faces (8 mm each) join the free surface, the two ends."""
    lmp_run.script(PULLED)
    surface = thermo_runs(lmp_run.workdir / "log.lammps")[-1]["f_dry[4]"]
    assert surface[0] == pytest.approx(2 * 8e-3, rel=1e-9)
    assert np.allclose(surface[2:], 4 * 8e-3, rtol=0.06, atol=0.0), surface


def test_only_open_cracks_dry_under_crack_faces_open(lmp_run):
    """The same strip, its cracked particles seeing past their own cut (fix sph/damage cut
    through) so that the crack opens to the end, judged open by compute sph/cracks' share of
    strength lost.  Until the crack has lost 99 % of its strength, crack_faces open cuts no
    pair: its free surface is that of crack_faces no to round-off (the ends, and the kernel
    deficit of the stretched band), while crack_faces yes, which cuts the partly cracked
    pairs by their cut, adds the softening band's area; once open, its two faces join the
    ends."""
    watched = ("compute         cracks all sph/cracks axis x\n"
               "compute         lost all reduce max c_cracks\n"
               "thermo_style    custom step f_dry[4] c_lost\n"
               "thermo          250\nrun             14000")
    script = PULLED.replace("thermo_style    custom step f_dry[4]\nthermo          2000\n"
                            "run             14000", watched)
    script = script.replace("strength 2 3900.0", "strength 2 3900.0 cut through")
    runs = {}
    for faces in ("yes", "open", "no"):
        lmp_run.script(script.replace("every 100", f"every 100 crack_faces {faces}"),
                       name=f"in.{faces}")
        runs[faces] = thermo_runs(lmp_run.workdir / "log.lammps")[-1]
    lost = runs["open"]["c_lost"]
    for faces in ("yes", "no"):
        assert np.array_equal(lost, runs[faces]["c_lost"])    # the faces do not change the crack
    before = lost < 0.99
    assert before.any() and lost[-1] >= 0.99
    surface = {faces: run["f_dry[4]"] for faces, run in runs.items()}
    assert np.allclose(surface["open"][before], surface["no"][before], rtol=1e-9, atol=0.0)
    assert (surface["yes"][before] > 1.2 * surface["open"][before]).any()
    assert surface["open"][-1] == pytest.approx(4 * 8e-3, rel=0.06)


def test_energy_field_is_the_typed_fracture_energy(lmp_run):
    """fix sph/damage energy_field: a per-atom G_f equal everywhere to the type's gives the
    same crack, bit for bit."""
    dump = "\nwrite_dump all custom {name} id x y c_d modify sort id format float %.17g\n"
    typed = PULLED.replace("run             14000", "compute d all property/atom damage\n"
                           "run             6000" + dump.format(name="typed.dump"))
    lmp_run.script(typed, name="in.typed")
    field = typed.replace("fix             damage gauge sph/damage energy * 0.1 strength 2 3900.0",
                          "fix             g gauge property/atom d_g\nset group gauge d_g 0.1\n"
                          "fix             damage gauge sph/damage energy_field d_g strength 2 3900.0")
    lmp_run.script(field.replace("typed.dump", "field.dump"), name="in.field")
    a, b = (read_dump(lmp_run.workdir / n) for n in ("typed.dump", "field.dump"))
    assert a[:, 3].max() > 0.9            # the crack has formed
    assert np.array_equal(a, b)


UNIFORM = SETUP_2D + """boundary        p s p
lattice         sq 1e-3 origin 0.5 0.5 0.0
region          box block 0 20e-3 0 2e-3 -0.5 0.5 units box
create_box      1 box
create_atoms    1 box
set             group all mass 1.33e-3
set             group all sph/rho 1330
pair_style      sph/solid 1e-3
neighbor        3e-4 nsq
pair_coeff      * * file mining_waste.sphsoil mining_waste
fix             water all property/atom d_w
set             group all d_w 0.3
fix             integrate all sph/solid
{load}
compute         stress all property/atom sxx syy szz
compute         mean all reduce ave c_stress[1] c_stress[3]
timestep        1e-6
thermo_style    custom step c_mean[1] c_mean[2] {water}
thermo_modify   format float %.17g
thermo          500
run             2000
"""


def test_uniform_drying_is_the_uniform_shrinkage(lmp_run):
    """A sheet two particles thick, periodic along its length, dries through both faces
    alike: every particle loses the same water, so fix sph/moisture must load it as fix
    sph/shrink does with the same shrinkage (the paper's rule), to round-off at the end and
    within the small difference of their rates (the drying slows as the faces contract)."""
    lmp_run.script(UNIFORM.format(load="fix dry all sph/moisture field d_w diffusivity * 1e-8 "
                                       "dt 1 evaporation flux 1e-4 shrinkage 0.2 0.1",
                                  water="f_dry[5]"), name="in.moisture")
    drying = thermo_runs(lmp_run.workdir / "log.lammps")[-1]
    strain = 0.2 * (0.3 - drying["f_dry[5]"][-1])
    assert strain > 0.02
    lmp_run.script(UNIFORM.format(load=f"fix dry all sph/shrink ramp steps 2000 strain {strain!r}",
                                  water="f_dry"), name="in.shrink")
    ramp = thermo_runs(lmp_run.workdir / "log.lammps")[-1]
    assert ramp["f_dry"][-1] == pytest.approx(strain, rel=1e-12)
    for column in ("c_mean[1]", "c_mean[2]"):
        assert drying[column][-1] == pytest.approx(ramp[column][-1], rel=1e-5)
        assert np.allclose(drying[column][1:], ramp[column][1:], rtol=0.01)


STRIP = SETUP_2D + """boundary        s s p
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


def test_the_drying_mould_cracks_from_the_top_down(lmp_run):
    """The drying example (h = 8 mm, dx = 1 mm) after 0.6 h, when the first cracks have
    formed: under the uniform ramp the restrained bottom row fails first (doc/desiccation.md);
    dried from its surface, the layer cracks from the top, and the bottom row holds."""
    lmp_run(EXAMPLES / "drying" / "in.drying", variables={"hours": 0.6})
    _, _, atoms = last_frame(lmp_run.workdir / "soil.dump")
    y0, damage, water = atoms["c_props[5]"], atoms["c_props[1]"], atoms["d_w"]
    cracked = damage > 0.5
    assert cracked.sum() > 50
    assert np.mean(y0[cracked] > 0.004) > 0.7
    bottom, top = y0 < 1e-3, y0 > 7e-3
    assert np.mean(cracked[bottom]) < 0.05
    assert water[top].mean() < water[bottom].mean() - 0.01


def test_properties_follow_the_water_content(lmp_run):
    """property d_name: sigma_t(w) and G_f(w) written after every update from their tables,
    read by fix sph/damage as strength_field and energy_field."""
    extra = ("fix sigma soil property/atom d_sigma\nfix gf soil property/atom d_gf\n"
             "set group soil d_sigma 4000\nset group soil d_gf 0.05\n"
             "fix damage soil sph/damage strength_field d_sigma energy_field d_gf\n")
    script = SLAB.format(height="6e-3", cut="", evaporation="evaporation flux 2e-5 "
                         "property d_sigma 2 0.15 12000 0.25 4000 property d_gf 1 0.2 0.08")
    script = script.replace("fix             dry soil", extra + "fix             dry soil")
    script = script.replace("run             200", "run             200\n"
                            "write_dump soil custom props.dump id d_w d_sigma d_gf "
                            "modify format float %.17g")
    lmp_run.script(script)
    d = read_dump(lmp_run.workdir / "props.dump")
    w, sigma, gf = d[:, 1], d[:, 2], d[:, 3]
    assert np.sum((w > 0.15) & (w < 0.25)) > 100     # most of them between the points
    expected = np.interp(w, [0.15, 0.25], [12000.0, 4000.0])
    assert np.allclose(sigma, expected, rtol=1e-12, atol=0.0)
    assert np.all(gf == 0.08)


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


def test_data_file_round_trip(lmp_run):
    """write_data holds the water content (fix property/atom's section, named after its ID);
    read_data ... fix water NULL water gives it back bit for bit."""
    header = SETUP_2D + "boundary p s p\n"
    lmp_run.script(header + """lattice sq 1e-3 origin 0.5 0.5 0.0
region box block 0 8e-3 0 6e-3 -0.5 0.5 units box
create_box 1 box
create_atoms 1 box
set group all mass 1.33e-3
set group all sph/rho 1330
pair_style sph/solid 1e-3
neighbor 3e-4 bin
pair_coeff * * file mining_waste.sphsoil mining_waste
fix water all property/atom d_w
variable profile atom 0.1+0.2*y/6e-3
set group all d_w v_profile
fix integrate all sph/solid
fix dry all sph/moisture field d_w diffusivity * 1e-8 dt 10 evaporation flux 2e-5
timestep 1e-6
run 50
write_data dried.data
write_dump all custom before.dump id d_w modify sort id format float %.17g
clear
""" + header + """pair_style sph/solid 1e-3
fix water all property/atom d_w
read_data dried.data fix water NULL water
write_dump all custom after.dump id d_w modify sort id format float %.17g
""")
    before, after = (read_dump(lmp_run.workdir / n) for n in ("before.dump", "after.dump"))
    assert before[:, 1].max() - before[:, 1].min() > 0.02    # a profile, not a constant
    assert np.array_equal(before, after)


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


def test_totals_are_extensive_under_thermo_norm(lmp_run):
    """Under thermo_modify norm yes LAMMPS divides a fix's extensive values by the atom
    count: the water in the group (value 2) is a total, so it prints as one particle's
    water, m w; the mean water content (value 5) is intensive and prints as w."""
    mass, water, atoms = 1330 * 1e-6, 0.3, 4 * 6
    output = lmp_run.script(SETUP_2D + f"""boundary p s p
lattice sq 1e-3 origin 0.5 0.5 0.0
region box block 0 4 0 6 -0.5 0.5
create_box 1 box
create_atoms 1 box
set group all mass {mass}
set group all sph/rho 1330
pair_style sph/solid 1e-3
pair_coeff * * file mining_waste.sphsoil mining_waste
fix water all property/atom d_w
set group all d_w {water}
fix integrate all sph/solid
fix dry all sph/moisture field d_w diffusivity * 1e-8 dt 1
timestep 1e-6
thermo_style custom step atoms f_dry[2] f_dry[5]
thermo_modify norm yes format float %.10g
run 0
""")
    lines = output.splitlines()
    header = next(i for i, line in enumerate(lines) if line.split()[:2] == ["Step", "Atoms"])
    step, count, total, mean = lines[header + 1].split()
    assert int(count) == atoms
    assert float(total) == pytest.approx(mass * water, rel=1e-9)
    assert float(mean) == pytest.approx(water, rel=1e-9)
