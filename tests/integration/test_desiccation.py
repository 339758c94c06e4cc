"""Tensile damage, shrinkage loading and virtual-particle walls: the bonded layer against
its analytic state, first damage, a bar broken in tension, and the paper's moulds."""

import re

import numpy as np
import pytest

from conftest import EXAMPLES, lammps_error
from plane_strain import BondedLayer
from sphsoil.lammps_output import last_crack_positions, last_frame, thermo_runs

E, NU, SIGMA_T = 4.0e6, 0.2, 4.0e3    # the paper's soil (Table 1)
LAYER = EXAMPLES / "layer" / "in.layer"
BAR = EXAMPLES / "bar" / "in.bar"
WEAK_LAYER = 3900.0                   # in.bar's weakened middle layers (fix sph/damage strength 2)
MOULD_3D = EXAMPLES / "desiccation" / "in.desiccation"
MOULD_2D = EXAMPLES / "desiccation" / "in.desiccation2d"

# in-plane stress of the bonded layer per unit shrinkage, and its first damage
IN_PLANE = {"paper": E * (1 - 2 * NU) / (1 - NU), "eigenstrain": E / (1 - NU)}
FIRST_DAMAGE = {rule: SIGMA_T / modulus for rule, modulus in IN_PLANE.items()}


@pytest.mark.parametrize("rule", ["paper", "eigenstrain"])
def test_bonded_layer_stress(lmp_run, rule):
    strain = 1e-3
    lmp_run(LAYER, variables={"rule": rule, "damage": "no", "strain": strain})
    _, _, d = last_frame(lmp_run.workdir / "layer.dump")
    heights = np.unique(d["c_props[7]"])
    middle = np.abs(d["c_props[7]"] - 0.5 * (heights[0] + heights[-1])) <= 0.5e-3 + 1e-9
    expected = IN_PLANE[rule] * strain
    sxx, syy, szz = (d[f"c_props[{k}]"][middle].mean() for k in (1, 2, 3))
    print(f"{rule}: sxx {sxx:.2f}, syy {syy:.2f}, szz {szz:.3f} Pa, analytic {expected:.2f} Pa")
    assert sxx == pytest.approx(expected, rel=0.02)
    assert syy == pytest.approx(expected, rel=0.02)
    assert abs(szz) < 0.02 * abs(sxx)


@pytest.mark.parametrize("rule", ["paper", "eigenstrain"])
def test_first_damage_of_the_bonded_layer(lmp_run, rule):
    text = LAYER.read_text().replace("thermo          100", "thermo          10")
    lmp_run.script(text, name="in.layer", variables={"rule": rule, "damage": "yes",
                                                     "strain": 2.0 * FIRST_DAMAGE[rule]})
    thermo = thermo_runs(lmp_run.workdir / "log.lammps")[-1]
    first = np.argmax(thermo["c_damaged"] > 0)
    assert first > 0, "no damage"
    shrinkage = thermo["f_dry"][first]
    print(f"{rule}: first damage at shrinkage {shrinkage:.4e}, analytic {FIRST_DAMAGE[rule]:.4e}")
    assert shrinkage == pytest.approx(FIRST_DAMAGE[rule], rel=0.10)


def test_bar_breaks_in_one_band_at_the_strength(lmp_run):
    """The paper's brittle rule on the bar: the peak at the weak layer's strength, then one
    broken band and no load left."""
    lmp_run(BAR, variables={"model": "brittle", "time": 0.04})
    thermo = thermo_runs(lmp_run.workdir / "log.lammps")[0]
    stress = thermo["v_sigma"]
    peak = stress.argmax()
    print(f"peak stress {stress[peak]:.1f} Pa at elongation {thermo['v_elong'][peak]:.3e} m")
    # the weak layer (3900 Pa) fails first: within 2 % of its strength, which excludes the
    # soil's 4000 Pa
    assert stress[peak] == pytest.approx(WEAK_LAYER, rel=0.02)
    assert abs(stress[-1]) < 0.1 * stress[peak]    # unloaded after the break
    _, _, d = last_frame(lmp_run.workdir / "bar.dump")
    broken = d["c_props[2]"][d["c_props[1]"] > 0]
    print(f"{len(broken)} damaged particles between x0 = {broken.min():.4f} and {broken.max():.4f} m")
    assert len(broken) >= 16    # at least one full cross-section of 4 x 4
    assert broken.max() - broken.min() <= 2.0e-3    # a single band of at most three layers


# the paper's trend with the paper's procedure: brittle damage, the plain ramp, a bonded base,
# no damping, gravity or hourglass control
MOULD_TEST = {"ramp": 0.02, "settle": 0.005, "strain": 0.02, "images": "no", "procedure": "paper"}
# the tips curl: they rise above the middle by more than a tenth of the input's default
# spacing (in.desiccation2d 0.5 mm, in.desiccation 1 mm); uplift is tip less middle, so the
# layer's own elastic settlement is taken off
CURL = {2: 0.1 * 0.5e-3, 3: 0.1 * 1e-3}


# a drying short enough to run in seconds, for the tests of the inputs' bookkeeping
SHORT_MOULD = {"dx": 1e-3, "ramp": 0.005, "settle": 0.001, "strain": 0.01, "images": "no"}


# what -var procedure paper stands for, given one by one; the 3D mould's defaults add the
# taper, the strength field and a longer step, which the paper's procedure leaves out
PAPER_PROCEDURE = {"model": "brittle", "control": 0, "damping": 0, "gravity": "no", "tau": 0,
                   "hourglass": 0, "rest": 0}
PAPER_PROCEDURE_3D = {**PAPER_PROCEDURE, "taper": 0, "weibull": 0, "cfl": 0.3}


@pytest.mark.parametrize("mould", [MOULD_2D, MOULD_3D], ids=["2d", "3d"])
def test_paper_procedure_is_its_settings(lmp_run, mould):
    """-var procedure paper runs the mould exactly as its settings given one by one: the same
    record and the same particles, bit for bit."""
    runs = {}
    paper = PAPER_PROCEDURE if mould is MOULD_2D else PAPER_PROCEDURE_3D
    for name, settings in (("switch", {"procedure": "paper"}), ("settings", paper)):
        folder = lmp_run.workdir / name
        folder.mkdir()
        lmp_run(mould, variables={**SHORT_MOULD, **settings, "out": folder},
                log=f"{folder}/log.lammps")
        runs[name] = [(folder / f).read_text() for f in ("cracks.dat", "soil.dump", "log.lammps")]
    # the commands the switch's run executed, variables substituted
    executed = [line.split() for line in runs["switch"][2].splitlines()
                if line.startswith(("fix", "pair_style")) and "$" not in line]
    assert ["sph/damage", "model", "brittle"] in [words[3:6] for words in executed]
    assert not any({"shear_strength", "gravity", "viscous", "control", "halt"} & set(words)
                   for words in executed)
    assert ["pair_style", "sph/solid", "0.001", "hourglass", "0"] in executed
    assert ["fix", "integrate", "soil", "sph/solid", "cfl", "0.3"] in executed
    assert not any("property/atom" in words for words in executed)
    assert runs["switch"][:2] == runs["settings"][:2]


@pytest.mark.parametrize("mould", [MOULD_3D, MOULD_2D], ids=["3d", "2d"])
def test_unknown_procedure_is_an_error(lmp_run, mould):
    output = lmp_run(mould, variables={"procedure": "papers"}, expect_error=True)
    assert lammps_error(output) == f"{mould.name}: procedure papers must be quasistatic or paper"


@pytest.mark.parametrize("mould", [MOULD_3D, MOULD_2D], ids=["3d", "2d"])
def test_unknown_damage_model_is_an_error(lmp_run, mould):
    output = lmp_run(mould, variables={"model": "softenning"}, expect_error=True)
    assert lammps_error(output) == (f"{mould.name}: model softenning must be softening, "
                                    "brittle or none")


@pytest.mark.parametrize("mould", [MOULD_2D, MOULD_3D], ids=["2d", "3d"])
def test_negative_strength_cell_is_an_error(lmp_run, mould):
    output = lmp_run(mould, variables={"weibull": 10, "cell": "-1e-3"}, expect_error=True)
    assert lammps_error(output) == (f"{mould.name}: cell -1e-3 must be a length, or 0 for one "
                                    "strength per particle")


@pytest.mark.parametrize("mould", [MOULD_2D, MOULD_3D], ids=["2d", "3d"])
def test_mould_length_is_an_option(lmp_run, mould):
    """`-var length` sets the mould's length: the soil fills length x (width x) h at dx, and
    the cells of the strength field run along all of it."""
    length, dx, h, width = 0.2, 1e-3, 0.004, 0.02
    setup = mould.read_text().split("# the drying:")[0]
    lmp_run.script(setup + "write_dump soil custom soil.dump id x y z d_strength "
                   "modify format float %.17g\n",
                   name="in.length", variables={"length": length, "dx": dx, "weibull": 10,
                                                "images": "no", "dumps": "no"})
    _, _, atoms = last_frame(lmp_run.workdir / "soil.dump")
    across = round(h / dx) * (1 if mould is MOULD_2D else round(width / dx))
    assert len(atoms["x"]) == round(length / dx) * across
    assert length - dx < atoms["x"].max() < length and 0 < atoms["x"].min() < dx
    # one particle per cell at dx = cell: as many distinct strengths as particles (the
    # hash of the cells' indices repeats past 999 cells along an edge)
    assert len(np.unique(atoms["d_strength"])) == len(atoms["x"])


@pytest.mark.parametrize("mould", [MOULD_2D, MOULD_3D], ids=["2d", "3d"])
def test_bad_mould_length_is_an_error(lmp_run, mould):
    output = lmp_run(mould, variables={"length": 0}, expect_error=True)
    assert lammps_error(output) == f"{mould.name}: length 0 must be positive"
    output = lmp_run(mould, variables={"length": 2, "weibull": 10}, expect_error=True)
    assert lammps_error(output) == (f"{mould.name}: cell 1e-3 gives 1000 or more cells along an "
                                    "edge of the mould (length 2); the strength field numbers "
                                    "at most 999")


def test_mould_width_is_an_option(lmp_run):
    """`-var width` sets the 3D mould's width: the soil fills length x width x h at dx, and
    the base plate reaches past the soil by its three virtual layers on every side."""
    width, dx, h, length, layers = 0.005, 1e-3, 0.004, 0.1, 3
    setup = MOULD_3D.read_text().split("# the drying:")[0]
    lmp_run.script(setup + "write_dump all custom all.dump id type x y z "
                   "modify format float %.17g\n",
                   name="in.width", variables={"width": width, "dx": dx, "images": "no",
                                               "dumps": "no"})
    _, _, atoms = last_frame(lmp_run.workdir / "all.dump")
    soil, base = atoms["type"] == 1, atoms["type"] == 2
    columns = round(length / dx) * round(width / dx)
    assert np.count_nonzero(soil) == columns * round(h / dx)
    assert width - dx < atoms["y"][soil].max() < width and 0 < atoms["y"][soil].min() < dx
    assert np.count_nonzero(base) == (round(length / dx) + 2 * layers) * (
        round(width / dx) + 2 * layers) * layers
    assert atoms["y"][base].max() == pytest.approx(atoms["y"][soil].max() + layers * dx)


@pytest.mark.parametrize("mould", [MOULD_2D, MOULD_3D], ids=["2d", "3d"])
def test_records_sets_how_often_cracks_dat_is_written(lmp_run, mould):
    """`-var records N`: cracks.dat holds a record every 1/N of the ramp and settle time,
    and N must be a positive multiple of 4."""
    short = {**SHORT_MOULD, "dumps": "no", "procedure": "paper"}
    for records in (20, 40):
        folder = lmp_run.workdir / f"records{records}"
        folder.mkdir()
        lmp_run(mould, variables={**short, "records": records, "out": folder},
                log=f"{folder}/log.lammps")
        times = np.loadtxt(folder / "cracks.dat")[:, 0]
        interval = (short["ramp"] + short["settle"]) / records
        assert np.diff(times) == pytest.approx(interval, rel=0.02)
    for records in (0, 6):
        output = lmp_run(mould, variables={"records": records}, expect_error=True)
        assert lammps_error(output) == (f"{mould.name}: records {records} must be a positive "
                                        "multiple of 4")


def test_drying_ends_once_the_shrinkage_is_complete(lmp_run):
    """Under the control the drying's last run stops within 10 steps of the shrinkage's
    completion, where the settling starts: no drying run goes on with nothing to apply. The
    records come every 2 steps here, so that the thermo output dates the completion."""
    strain = 0.01
    lmp_run(MOULD_2D, variables={"dx": 1e-3, "ramp": 0.02, "settle": 0.001, "strain": strain,
                                 "records": 2000, "images": "no", "dumps": "no"})
    runs = thermo_runs(lmp_run.workdir / "log.lammps")
    *drying, settling = runs
    assert all(run["f_dry"][-1] < strain for run in drying[:-1])
    last = drying[-1]
    complete = last["Step"][np.argmax(last["f_dry"] >= strain)]
    print(f"{len(drying)} drying runs; the shrinkage complete by step {complete}, the last "
          f"run stopped at {last['Step'][-1]}")
    assert last["f_dry"][-1] == pytest.approx(strain)
    assert last["Step"][-1] - complete <= 10
    assert settling["Step"][0] == last["Step"][-1]


def test_bad_mould_width_is_an_error(lmp_run):
    output = lmp_run(MOULD_3D, variables={"width": -0.01}, expect_error=True)
    assert lammps_error(output) == f"{MOULD_3D.name}: width -0.01 must be positive"


@pytest.mark.parametrize("mould", [MOULD_2D, MOULD_3D], ids=["2d", "3d"])
def test_nonlocal_onset_and_crack_speed_reach_the_damage(lmp_run, mould):
    """`-var nonlocal R` gives fix sph/damage its nonlocal onset (whose physics
    test_fracture.py checks) with the ghosts it needs; a negative radius is an error.
    `-var speed v` gives it its crack speed (test_fracture.py and test_control.py)."""
    output = lmp_run(mould, variables={"nonlocal": "-1e-3"}, expect_error=True)
    assert lammps_error(output) == (f"{mould.name}: nonlocal -1e-3 must be a radius (m), or 0 "
                                    "for none")
    setup = mould.read_text().split("# the drying:")[0]
    lmp_run.script(setup + "run 0\n", name="in.nonlocal",
                   variables={"nonlocal": 2e-3, "speed": 0.3, "dx": 1e-3, "images": "no",
                              "dumps": "no"})
    log = (lmp_run.workdir / "log.lammps").read_text()
    # the 3D mould's defaults add the fixed split and the strength field
    defaults = r"\s+" if mould is MOULD_2D else " split fixed 0 friction 0 strength_field d_strength "
    assert re.search(rf"^fix\s+damage soil sph/damage energy \* 0.02{defaults}nonlocal 0.002 "
                     r"speed 0.3$", log, re.M)
    assert re.search(r"^comm_modify cutoff 0.0030", log, re.M)

def mould_2d(lmp_run, h, nprocs=1):
    lmp_run(MOULD_2D, variables=dict(MOULD_TEST, h=h), nprocs=nprocs)
    last = np.loadtxt(lmp_run.workdir / "cracks.dat")[-1]
    _, _, d = last_frame(lmp_run.workdir / "soil.dump")
    return {"cracks": last[2], "spacing": last[3], "damaged": last[4], "uplift": last[5],
            "lowest": d["y"].min()}


def test_mould_trend_2d(lmp_run):
    """Thicker layers crack into fewer, wider-spaced pieces, and the tips curl up."""
    results = {}
    for h in (0.004, 0.008, 0.012):
        results[h] = mould_2d(lmp_run, h)
        print(f"h = {1e3 * h:.0f} mm: {results[h]}")
    counts = [results[h]["cracks"] for h in sorted(results)]
    spacings = [results[h]["spacing"] for h in sorted(results)]
    assert counts[0] > counts[1] > counts[2] >= 1
    assert spacings[0] < spacings[1] < spacings[2]
    for h, r in results.items():
        assert r["uplift"] > CURL[2], f"tips did not lift at h = {h}"
        assert r["lowest"] > 0.0, "a soil particle passed through the base"


def test_mould_crack_count_on_one_two_and_three_ranks(lmp_run):
    counts = {n: mould_2d(lmp_run, 0.004, nprocs=n)["cracks"] for n in (1, 2, 3)}
    print(f"cracks by number of ranks: {counts}")
    assert counts[1] > 0
    assert counts[1] == counts[2] == counts[3]


def test_mould_3d_coarse(lmp_run):
    """The coarse 3D mould cracks across its width, its tips lift and nothing passes
    through the base."""
    lmp_run(MOULD_3D, variables=MOULD_TEST, nprocs=2)
    last = np.loadtxt(lmp_run.workdir / "cracks.dat")[-1]
    _, _, d = last_frame(lmp_run.workdir / "soil.dump")
    print(f"3D h = 4 mm: cracks {last[2]:.0f}, spacing {last[3]:.4f} m, damaged {last[4]:.3f}, "
          f"uplift {last[5]:.3e} m, lowest particle z {d['z'].min():.3e} m")
    assert last[2] >= 3
    assert last[5] > CURL[3]
    assert d["z"].min() > 0.0


def test_base_holds_the_layer_without_slip(lmp_run):
    """Elastic mould, damage off: next to the no-slip base the layer moves sideways far less
    than its free top (a frictionless base would let both move alike)."""
    lmp_run(MOULD_3D, variables={"ramp": 0.005, "settle": 0.002, "strain": 0.005,
                                 "images": "no", "procedure": "paper", "model": "none"})
    _, _, d = last_frame(lmp_run.workdir / "soil.dump")
    z0, shift = d["c_props[7]"], d["c_displacement[1]"]
    bottom, top = z0 <= z0.min() + 1e-9, z0 >= z0.max() - 1e-9
    ratio = np.abs(shift[bottom]).mean() / np.abs(shift[top]).mean()
    print(f"sideways movement, lowest row / top: {ratio:.3f}")
    assert ratio < 0.4
    assert d["z"].min() > 0.0


# the elastic section on its bonded base: thickness, shrinkage, and how near the solution
# its first two rows must move at dx = 1 and 0.5 mm
BONDED_H, BONDED_SHRINKAGE = 0.008, 0.002
BONDED_ROWS_WITHIN = {1e-3: 0.10, 0.5e-3: 0.03}


def bonded_section(lmp_run, dx):
    """The elastic 2D mould on its bonded base, with the example's pair and wall settings,
    shrunk and left to settle: its first two rows' sideways displacement by reference x,
    and the top row's reference x and vertical displacement."""
    folder = lmp_run.workdir / f"dx{dx}"
    folder.mkdir()
    lmp_run(MOULD_2D, variables={"h": BONDED_H, "dx": dx, "model": "none", "tau": 0,
                                 "strain": BONDED_SHRINKAGE, "ramp": 0.01, "settle": 0.02,
                                 "rest": 0, "control": 0, "gravity": "no", "images": "no",
                                 "out": folder}, log=f"{folder}/log.lammps")
    _, _, d = last_frame(folder / "soil.dump")
    x0, y0 = d["c_props[5]"], d["c_props[6]"]
    rows = []
    for k in range(2):
        row = np.abs(y0 - (k + 0.5) * dx) < 0.1 * dx
        order = np.argsort(x0[row])
        rows.append((x0[row][order], d["c_displacement[1]"][row][order]))
    top = np.abs(y0 - (BONDED_H - 0.5 * dx)) < 0.1 * dx
    return rows, x0[top], d["c_displacement[2]"][top]


def share_of_solution(u, reference):
    """A row's summed |u_x| over the solution's at the same points."""
    return np.abs(u).sum() / np.abs(reference).sum()


def extrapolated_to_base(first, second, where):
    """|u_x| extrapolated linearly from the rows at dx/2 and 3 dx/2 to the plane, over the
    first row's, summed where asked."""
    return np.abs(1.5 * first - 0.5 * second)[where].sum() / np.abs(first)[where].sum()


def test_bonded_base_against_finite_elements(lmp_run):
    """No slip at the base plane: the elastic section's first two rows move sideways as a
    converged finite-element solution of the same bonded layer does (plane_strain.py), and
    their displacement extrapolated to the base plane approaches the solution's at first
    order in dx away from the ends.  The exact field itself does not extrapolate linearly to
    zero (its profile is curved near the base, and singular at the corners), so the check
    is against it rather than against zero.  Either of two settings fails it (measured,
    doc/fix_sph_wall.rst): Bui et al.'s cap of the no-slip factor (beta_max 1.5) puts the
    first row 60 to 70 % too far, and without the hourglass control the rows zigzag, the
    first 21 to 23 % too far and the second 4 to 11 % short."""
    length = 0.1
    exact = BondedLayer(length, BONDED_H, 0.125e-3, E, NU, BONDED_SHRINKAGE)
    excess = {}
    for dx, within in BONDED_ROWS_WITHIN.items():
        rows, x_top, settlement = bonded_section(lmp_run, dx)
        far = np.abs(x_top - length / 2) < length / 4
        assert settlement[far].mean() == pytest.approx(
            exact.far_field_settlement(BONDED_H - 0.5 * dx), rel=0.01)
        reference = [exact.displacement(x, np.full_like(x, (k + 0.5) * dx))[0]
                     for k, (x, _) in enumerate(rows)]
        shares = [share_of_solution(u, ref) for (_, u), ref in zip(rows, reference)]
        # away from the ends' singular corners: h to 3 h from either end
        from_end = np.minimum(rows[0][0], length - rows[0][0])
        inside = (from_end > BONDED_H) & (from_end < 3 * BONDED_H)
        sph = extrapolated_to_base(rows[0][1], rows[1][1], inside)
        fem = extrapolated_to_base(*reference, inside)
        whole = extrapolated_to_base(rows[0][1], rows[1][1], slice(None))
        excess[dx] = sph - fem
        print(f"dx = {1e3 * dx} mm: rows 1, 2 at {shares[0]:.3f}, {shares[1]:.3f} of the "
              f"solution's; extrapolated to the base, h to 3 h from the ends, {sph:.3f} of the "
              f"first row's against the solution's {fem:.3f}; over the whole length {whole:.3f}")
        assert all(abs(share - 1) < within for share in shares)
    # the departure either way, and first order in dx: halved with dx, within a margin
    assert abs(excess[0.5e-3]) < 0.05
    assert abs(excess[0.5e-3]) < abs(excess[1e-3]) / 1.8


# a strip of the 3D layer, periodic across a width of a few dp, is the plane-strain section
STRIP_SLICES = 4
BONDED_STRIP = """
units           si
atom_style      sph/solid
atom_modify     map array
comm_modify     vel yes
boundary        s p s
lattice         sc ${dx} origin 0.5 0.5 0.5
variable        margin equal 3*${dx}
region          box block $(-v_margin) $(v_length+v_margin) 0 $(v_slices*v_dx) $(-v_margin) ${h} units box
create_box      2 box
region          soil block 0 ${length} INF INF 0 ${h} units box
region          base block INF INF INF INF $(-v_margin) 0.0 units box
create_atoms    1 region soil
create_atoms    2 region base
group           soil type 1
group           base type 2
set             group all mass $(1330*v_dx^3)
set             group all sph/rho 1330
pair_style      sph/solid ${dx} hourglass 0.3
pair_coeff      * * 4e6 0.2 1330
neighbor        $(0.3*v_dx) bin
neigh_modify    every 1 delay 0 check yes exclude group base base
fix             integrate soil sph/solid cfl 0.3
fix             base base sph/wall zlo 0.0
fix             dry soil sph/shrink ramp time 0.01 strain ${shrinkage} rule paper
fix             damp soil viscous $(1330*v_dx^3/0.02)
timestep        $(0.9*f_integrate)
compute         props soil property/atom x0 y0 z0
compute         displacement soil displace/atom
run             $(round(0.03/dt))
write_dump      soil custom strip.dump id c_props[*] c_displacement[1] c_displacement[3]
"""


def test_bonded_base_in_3d_against_finite_elements(lmp_run):
    """The same check in 3D, at dp = 1 mm on a layer 50 mm long: the strip's first two rows
    within 15 % of the solution (measured 11.6 and 2.4 % beyond it; the 2D section's 9.1
    and 2.7 % on the 100 mm mould) and the far-field settlement within 1 %."""
    dx, length = 1e-3, 0.05
    exact = BondedLayer(length, BONDED_H, 0.125e-3, E, NU, BONDED_SHRINKAGE)
    lmp_run.script(BONDED_STRIP, variables={"dx": dx, "length": length, "h": BONDED_H,
                                            "shrinkage": BONDED_SHRINKAGE,
                                            "slices": STRIP_SLICES})
    _, _, d = last_frame(lmp_run.workdir / "strip.dump")
    x0, y0, z0 = d["c_props[1]"], d["c_props[2]"], d["c_props[3]"]
    ux, uz = d["c_displacement[1]"], d["c_displacement[3]"]
    first_slice = np.abs(y0 - 0.5 * dx) < 0.1 * dx
    shares = []
    for k in range(2):
        row = first_slice & (np.abs(z0 - (k + 0.5) * dx) < 0.1 * dx)
        reference = exact.displacement(x0[row], z0[row])[0]
        shares.append(share_of_solution(ux[row], reference))
        # periodic across the width: every slice moves alike
        others = ~first_slice & (np.abs(z0 - (k + 0.5) * dx) < 0.1 * dx)
        assert np.abs(ux[others]).sum() == pytest.approx(
            (STRIP_SLICES - 1) * np.abs(ux[row]).sum(), rel=1e-6)
    top = np.abs(z0 - (BONDED_H - 0.5 * dx)) < 0.1 * dx
    far = np.abs(x0 - length / 2) < length / 4
    print(f"3D strip, dx = 1 mm: rows 1, 2 at {shares[0]:.3f}, {shares[1]:.3f} of the solution's")
    assert all(abs(share - 1) < 0.15 for share in shares)
    assert uz[top & far].mean() == pytest.approx(
        exact.far_field_settlement(BONDED_H - 0.5 * dx), rel=0.01)


# --- the quasi-static drying of the crack band under load/hold ------------------------------

def quasi_static_mould(lmp_run, ramp, tau=0):
    folder = lmp_run.workdir / f"ramp{ramp}_tau{tau}"
    folder.mkdir()
    lmp_run(MOULD_2D, variables={"h": 0.008, "dx": 1e-3, "ramp": ramp, "tau": tau,
                                 "control": 0.005, "law": "hold", "hourglass": 0,
                                 "images": "no", "out": folder}, log=f"{folder}/log.lammps")
    # time shrinkage cracks spacing cracked uplift through mean_gap spread debonded KE/SE
    return np.loadtxt(folder / "cracks.dat")


def test_quasi_static_drying_does_not_follow_the_loading_rate(lmp_run):
    """Two ramps a factor 4 apart crack the coarse 2D mould alike, and the layer stays near
    equilibrium once it cracks: the kinetic energy under 1 % of the strain energy at each of
    cracks.dat's 20 records (at 80 records, one that falls while the first crack runs reads
    1.9 % under the faster ramp: doc/desiccation.md)."""
    series = {ramp: quasi_static_mould(lmp_run, ramp) for ramp in (0.05, 0.2)}
    for ramp, d in series.items():
        first = np.argmax(d[:, 4] > 0)
        print(f"ramp {ramp} s: {d[-1, 2]:.0f} cracks, mean gap {1e3 * d[-1, 7]:.2f} mm, "
              f"first crack at shrinkage {d[first, 1]:.4f}, largest kinetic/strain energy "
              f"after it {d[first:, 10].max():.2e}, counts {sorted(set(d[:, 2].astype(int)))}")
        assert d[-1, 1] == pytest.approx(0.05)    # the drying finished
        assert d[first:, 10].max() < 0.01
        # the cracks come one after another: at least three distinct counts
        assert len(set(d[:, 2].astype(int))) >= 3
    counts = [d[-1, 2] for d in series.values()]
    assert counts[0] >= 2 and abs(counts[0] - counts[1]) <= 1


def test_base_holds_on_an_interface_that_slips(lmp_run):
    """On an interface of shear strength 500 Pa the layer cracks without its first row letting
    go (the build-up of its stress by tau / h per unit length is test_interface.py's):
    under 20 % of the base debonded at the end (a bonded base lets go along 86 % of it), and
    the same count under two ramps a factor 4 apart."""
    series = {ramp: quasi_static_mould(lmp_run, ramp, tau=500) for ramp in (0.05, 0.2)}
    for ramp, d in series.items():
        first = np.argmax(d[:, 4] > 0)
        print(f"ramp {ramp} s: {d[-1, 2]:.0f} cracks, mean gap {1e3 * d[-1, 7]:.2f} mm, "
              f"debonded {1e3 * d[-1, 9]:.1f} mm, largest kinetic/strain energy after the "
              f"first crack {d[first:, 10].max():.2e}")
        assert d[-1, 1] == pytest.approx(0.05)
        assert d[-1, 2] >= 1
        assert d[-1, 9] < 0.2 * 0.1
        assert d[first:, 10].max() < 0.01
    counts = [d[-1, 2] for d in series.values()]
    assert abs(counts[0] - counts[1]) <= 1


def strength_field_cracks(lmp_run, name, **variables):
    """The crack positions (m, sorted) that the coarse 2D mould on 1000 Pa ends with on a
    Weibull field of strength (modulus 10, seed 1, one draw per particle: cell 0, the field
    this was first measured on)."""
    folder = lmp_run.workdir / name
    folder.mkdir()
    lmp_run(MOULD_2D, variables={"dx": 1e-3, "tau": 1000, "weibull": 10, "seed": 1, "cell": 0,
                                 "images": "no", "dumps": "no", "out": folder, **variables},
            log=f"{folder}/log.lammps")
    positions = np.sort(last_crack_positions(folder / "crack_positions.dat")[:, 0])
    print(f"{name}: cracks at {np.round(1e3 * positions, 2)} mm")
    return positions


def test_strength_field_places_the_cracks_whatever_the_rate_and_the_timestep(lmp_run):
    """On the strength field the coarse 2D mould cracks at the same places under two ramps a
    factor 4 apart, and under fix sph/solid's cfl 0.3 (the default) and 0.9, a timestep 3
    times longer: the same count, each crack within one particle spacing (1 mm) of its place
    in the default run.  On the uniform field the same two ramps give 4 and 6 cracks, and so
    do the same two timesteps (doc/desiccation.md): its cracks start together on a plateau of
    equal stress, and the rate or the step picks how many."""
    default = strength_field_cracks(lmp_run, "default", ramp=0.05)
    assert len(default) >= 3
    for name, variables in (("slow_ramp", {"ramp": 0.2}),
                            ("long_step", {"ramp": 0.05, "cfl": 0.9})):
        other = strength_field_cracks(lmp_run, name, **variables)
        assert len(other) == len(default), name
        np.testing.assert_allclose(other, default, atol=1e-3, err_msg=name)


@pytest.mark.parametrize("mould", [MOULD_2D, MOULD_3D], ids=["2d", "3d"])
def test_strength_field_is_the_same_at_every_dx(lmp_run, mould):
    """The Weibull field of strength (modulus 10) is drawn per cell (`-var cell`, 1 mm), not
    per particle: the mould at dx = 0.5 mm holds the field of the mould at dx = 1 mm, each
    particle the strength of the cell it lies in, so that halving dx refines the mechanics
    and not the heterogeneity.  The cells' strengths follow the Weibull law of
    median sigma_t (Kolmogorov-Smirnov distance under its 1 % critical value)."""
    setup = mould.read_text().split("# the drying:")[0]
    fields = {}
    for dx in (1e-3, 0.5e-3):
        lmp_run.script(setup + f"write_dump soil custom field{dx}.dump id x y z d_strength\n",
                       name=f"in.field{dx}", variables={"dx": dx, "weibull": 10, "seed": 2,
                                                        "images": "no", "dumps": "no"})
        _, _, atoms = last_frame(lmp_run.workdir / f"field{dx}.dump")
        cells = np.floor(np.column_stack([atoms["x"], atoms["y"], atoms["z"]]) / 1e-3)
        fields[dx] = {tuple(cell): strength for cell, strength in zip(cells, atoms["d_strength"])}
        dimension = 2 if mould is MOULD_2D else 3
        assert len(fields[dx]) == round(len(atoms["x"]) * (dx / 1e-3) ** dimension)
    coarse, fine = fields[1e-3], fields[0.5e-3]
    assert coarse.keys() == fine.keys()
    assert all(fine[cell] == coarse[cell] for cell in coarse)
    strengths = np.sort(np.array(list(coarse.values())))
    weibull = 1 - np.exp(-np.log(2) * (strengths / SIGMA_T) ** 10)
    n = len(strengths)
    distance = max(np.max(np.arange(1, n + 1) / n - weibull), np.max(weibull - np.arange(n) / n))
    print(f"{n} cells, median {np.median(strengths):.0f} Pa, KS distance {distance:.3f}")
    assert distance < 1.63 / np.sqrt(n)


def test_settling_ends_once_the_layer_is_at_rest(lmp_run):
    """The coarse 2D mould settles only until its kinetic energy falls below rest = 1e-3
    times its strain energy (the default): the settling halts at the first record of
    cracks.dat that finds it at rest, well before its 0.01 s are out, and ends with the cracks
    and debonded length of the full settling (rest 0), which changes nothing measured. Both
    end on a record, so that cracks.dat's last row is the final state."""
    runs = {}
    for name, settings in (("halted", {}), ("full", {"rest": 0})):
        folder = lmp_run.workdir / name
        folder.mkdir()
        output = lmp_run(MOULD_2D, variables={"dx": 1e-3, "images": "no", "dumps": "no",
                                              "out": folder, **settings},
                         log=f"{folder}/log.lammps")
        settling = thermo_runs(folder / "log.lammps")[-1]
        runs[name] = {"record": np.loadtxt(folder / "cracks.dat"), "output": output,
                      "end": settling["Step"][-1], "end_time": settling["Time"][-1],
                      "steps": settling["Step"][-1] - settling["Step"][0],
                      "ratio": settling["KinEng"][-1] / settling["PotEng"][-1]}
    halted, full = runs["halted"], runs["full"]
    match = re.search(r"halt condition for fix-id at_rest met on step (\d+) with value (\S+)",
                      halted["output"])
    print(f"settled in {halted['steps']} steps (full settling {full['steps']}), kinetic/strain "
          f"energy {halted['ratio']:.2e} at the halt, {full['ratio']:.2e} after the full "
          f"settling; last records {halted['record'][-1]} and {full['record'][-1]}")
    assert match and float(match.group(2)) < 1e-3
    assert "at_rest" not in full["output"]
    assert halted["steps"] < 0.5 * full["steps"]
    assert halted["ratio"] < 1e-3
    # the last record is the state at the halt: the shrinkage complete, the pattern settled
    assert int(match.group(1)) == halted["end"]
    assert halted["record"][-1, 1] == pytest.approx(0.05)
    for column in (2, 6, 9):    # cracks, through cracks, debonded length
        assert halted["record"][-1, column] == full["record"][-1, column]
    # the full settling runs on to the next record: its last record is the final state too
    for run in (halted, full):
        assert run["record"][-1, 0] == pytest.approx(run["end_time"], rel=1e-7)  # thermo digits
