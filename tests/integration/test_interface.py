"""The soil-base interface of fix sph/wall with a shear strength: a block pushed along the
base by a body force is held below the force the interface can carry, tau times the contact
area, and slides above it, in 2D and 3D, along the force and with the acceleration Newton's
law leaves, (F - tau A) / M; and a shrinking layer on it carries the stress that builds up
from its ends at tau / h."""

import numpy as np
import pytest

from conftest import EXAMPLES
from sphsoil.lammps_output import last_frame, thermo_runs

RHO, TAU = 1330.0, 100.0
YOUNGS, POISSON = 4.0e6, 0.2
LENGTH, WIDTH, HEIGHT, DX = 0.02, 0.004, 0.004, 1e-3
# the acceleration the interface can just hold: tau A = M a, with M = rho A h
HOLD = TAU / (RHO * HEIGHT)


def preamble(dimension, boundary, lattice, box):
    """The set-up every input here starts with: SI units, the box on a lattice of DX."""
    return f"""
units           si
dimension       {dimension}
atom_style      sph/solid
atom_modify     map array
comm_modify     vel yes
boundary        {boundary}
lattice         {lattice} {DX} origin 0.5 0.5 {0.0 if dimension == 2 else 0.5}
region          box block {box} units box
create_box      2 box
"""


def block(dimension, push, direction):
    """A block of soil on the base, pushed by a body force push along direction."""
    margin, below = 12 * DX, 3 * DX
    if dimension == 2:
        lattice, normal = "sq", "y"
        box = f"{-margin} {LENGTH + margin} {-below} {HEIGHT} {-0.5 * DX} {0.5 * DX}"
        soil = f"0 {LENGTH} 0 {HEIGHT} INF INF"
        base = f"{-margin} {LENGTH + margin} {-below} 0.0 INF INF"
        boundary, volume = "s s p", DX ** 2
    else:
        lattice, normal = "sc", "z"
        box = f"{-margin} {LENGTH + margin} {-margin} {WIDTH + margin} {-below} {HEIGHT}"
        soil = f"0 {LENGTH} 0 {WIDTH} 0 {HEIGHT}"
        base = f"{-margin} {LENGTH + margin} {-margin} {WIDTH + margin} {-below} 0.0"
        boundary, volume = "s s s", DX ** 3
    return preamble(dimension, boundary, lattice, box) + f"""region          soil block {soil} units box
region          base block {base} units box
create_atoms    1 region soil
create_atoms    2 region base
group           soil type 1
group           base type 2
set             group all mass {RHO * volume}
set             group all sph/rho {RHO}
pair_style      sph/solid {DX}
neighbor        {0.3 * DX} bin
neigh_modify    every 1 delay 0 check yes
pair_coeff      * * {YOUNGS} {POISSON} {RHO}
neigh_modify    exclude group base base
fix             integrate soil sph/solid
fix             base base sph/wall {normal}lo 0.0 shear_strength {TAU}
fix             push soil gravity {push} vector {direction[0]} {direction[1]} 0
timestep        $(0.9*f_integrate)
variable        vx equal vcm(soil,x)
variable        vy equal vcm(soil,y)
variable        xcm equal xcm(soil,x)
thermo_style    custom step time v_xcm v_vx v_vy f_base[1] f_base[2] f_base[3]
thermo_modify   format float %.10g
thermo          200
run             1600
"""


def push_block(lmp_run, push, dimension=2, direction=(1, 0), nprocs=1):
    lmp_run.script(block(dimension, push * HOLD, direction), name="in.block", nprocs=nprocs)
    return thermo_runs(lmp_run.workdir / "log.lammps")[-1]


@pytest.mark.parametrize("dimension, direction, nprocs", [(2, (1, 0), 1), (2, (1, 0), 2),
                                                          (3, (3, 4), 1)])
def test_block_slides_at_the_acceleration_the_strength_leaves(lmp_run, dimension, direction,
                                                              nprocs):
    thermo = push_block(lmp_run, 2.0, dimension, direction, nprocs)
    time = thermo["Time"]
    speed = np.hypot(thermo["v_vx"], thermo["v_vy"])
    # past the first steps, while every particle of the first row slips
    late = time > 0.002
    acceleration = np.polyfit(time[late], speed[late], 1)[0]
    heading = np.arctan2(thermo["v_vy"][-1], thermo["v_vx"][-1])
    contact = round(LENGTH / DX) * (1 if dimension == 2 else round(WIDTH / DX))
    print(f"{dimension}D, {nprocs} ranks: acceleration {acceleration:.4f} m/s^2, analytic "
          f"{HOLD:.4f}; held {thermo['f_base[1]'][-1]:.0f} of {contact}, slipping "
          f"{thermo['f_base[2]'][-1]:.0f}, mean traction {thermo['f_base[3]'][-1]:.3f} Pa")
    assert acceleration == pytest.approx((2.0 - 1.0) * HOLD, rel=0.02)
    # it slides along the push
    assert heading == pytest.approx(np.arctan2(direction[1], direction[0]), abs=1e-3)
    assert thermo["f_base[1]"][-1] == contact
    assert thermo["f_base[2]"][-1] == contact
    assert thermo["f_base[3]"][-1] == pytest.approx(TAU, rel=1e-6)


def test_block_is_held_below_the_strength(lmp_run):
    thermo = push_block(lmp_run, 0.5)
    moved = thermo["v_xcm"][-1] - thermo["v_xcm"][0]
    print(f"moved {moved:.3e} m, slipping {thermo['f_base[2]'][-1]:.0f}, mean traction "
          f"{thermo['f_base[3]'][-1]:.3f} Pa")
    assert thermo["f_base[2]"].max() == 0
    # the springs of the interface stretch by a micrometre at most (k = 2 G / dx)
    assert abs(moved) < 1e-3 * DX
    # the block comes to rest with the interface carrying the whole push
    assert thermo["f_base[3]"][-1] == pytest.approx(0.5 * TAU, rel=0.02)


def test_mould_stress_builds_up_at_tau_over_h(lmp_run):
    """The elastic 2D mould (h = 8 mm) on an interface of 500 Pa, shrunk by 0.15 %: restrained,
    the layer would carry 4.5 kPa; the interface holds only tau per unit length, so the whole
    layer slips and the mean stress across its thickness rises from each end at tau / h to
    tau L / (2 h) = 3.1 kPa in the middle (Kelly-Tyson's tent)."""
    h, tau, length, dx = 0.008, 500.0, 0.1, 1e-3
    lmp_run(EXAMPLES / "desiccation" / "in.desiccation2d",
            variables={"h": h, "dx": dx, "tau": tau, "model": "none", "strain": 0.0015,
                       "control": 0.005, "law": "hold", "hourglass": 0, "images": "no"})
    _, _, d = last_frame(lmp_run.workdir / "soil.dump")
    column = np.rint(d["c_props[5]"] / dx - 0.5).astype(int)
    mean = np.array([d["c_props[2]"][column == k].mean() for k in range(column.max() + 1)])
    x = (np.arange(len(mean)) + 0.5) * dx
    distance = np.minimum(x, length - x)
    slope = np.polyfit(distance, mean, 1)[0]
    print(f"mean stress against the distance from the nearer end: {slope:.4g} Pa/m, tau / h "
          f"{tau / h:.4g}; in the middle {mean.max():.0f} Pa, tau L / (2 h) "
          f"{tau * length / (2 * h):.0f}")
    assert slope == pytest.approx(tau / h, rel=0.10)
    assert mean.max() == pytest.approx(tau * length / (2 * h), rel=0.10)


# the tensile strength of the interface, and the pull off the base that would just reach it
# at the plane: sigma_n = rho a h
TENSION = 100.0
BREAK = TENSION / (RHO * HEIGHT)


def pull_block(lmp_run, pull, strength=TENSION, dimension=2):
    """The block pulled off the base by a body force along the normal that grows to pull
    over 2 ms (7 of the block's periods on the base, so that it barely overshoots)."""
    text = block(dimension, pull * BREAK, (0, 0))
    normal = "y" if dimension == 2 else "z"
    keyword = f" tensile_strength {strength}" if strength else ""
    text = text.replace(f"shear_strength {TAU}\n", f"shear_strength {TAU}{keyword}\n")
    up = "0 1 0" if dimension == 2 else "0 0 1"
    text = text.replace(f"fix             push soil gravity {pull * BREAK} vector 0 0 0",
                        f"variable        pull equal {pull * BREAK}*ternary(time<2e-3,time/2e-3,1)\n"
                        f"fix             push soil gravity v_pull vector {up}")
    text = text.replace("variable        vy equal vcm(soil,y)",
                        f"variable        vy equal vcm(soil,{normal})")
    if strength:
        text = text.replace("f_base[3]\n", "f_base[3] f_base[4]\n")
    text = text.replace("thermo          200", "thermo          10")
    lmp_run.script(text, name="in.pull")
    return thermo_runs(lmp_run.workdir / "log.lammps")[-1]


@pytest.mark.parametrize("dimension", [2, 3])
def test_block_is_held_below_the_tensile_strength(lmp_run, dimension):
    """Pulled off the base at 0.8 times the pull the tensile strength holds, the block stays:
    no bond breaks, and it keeps still."""
    thermo = pull_block(lmp_run, 0.8, dimension=dimension)
    print(f"{dimension}D: broken {thermo['f_base[4]'].max():.0f}, speed off the base at the end "
          f"{thermo['v_vy'][-1]:.3e} m/s")
    assert thermo["f_base[4]"].max() == 0
    # a free block would be moving off at 0.8 BREAK (t - 1 ms), 0.13 m/s
    assert abs(thermo["v_vy"][-1]) < 1e-3 * 0.8 * BREAK * (thermo["Time"][-1] - 1e-3)


@pytest.mark.parametrize("dimension", [2, 3])
def test_block_lets_go_above_the_tensile_strength(lmp_run, dimension):
    """At 1.25 times that pull every bond of the first row breaks, and the block leaves the
    base with the whole pull's acceleration: nothing holds it back.  The bonds are judged on
    the normal stress the first row carries, which in the middle of the block is 1.05 times
    the traction at the plane (rho a h): the last bond breaks before the pull reaches the
    strength at the plane, the first ones (at the ends, where the stress concentrates) after
    0.8 of it, the pull that the interface holds."""
    thermo = pull_block(lmp_run, 1.25, dimension=dimension)
    time = thermo["Time"]
    late = time > 0.004
    acceleration = np.polyfit(time[late], thermo["v_vy"][late], 1)[0]
    contact = round(LENGTH / DX) * (1 if dimension == 2 else round(WIDTH / DX))
    print(f"{dimension}D: broken {thermo['f_base[4]'][-1]:.0f} of {contact}, acceleration "
          f"{acceleration:.3f} m/s^2, the pull {1.25 * BREAK:.3f}")
    first, last = np.argmax(thermo["f_base[4]"] > 0), np.argmax(thermo["f_base[4]"] == contact)
    first_at, last_at = (1.25 * min(1.0, time[k] / 2e-3) for k in (first, last))
    print(f"{dimension}D: the first bond broken at a pull of {first_at:.3f}, the last at "
          f"{last_at:.3f} times sigma_n / (rho h)")
    assert thermo["f_base[4]"][-1] == contact
    assert 0.8 < first_at <= last_at <= 1.0
    assert acceleration == pytest.approx(1.25 * BREAK, rel=0.02)


def test_block_without_tensile_strength_holds_the_same_pull(lmp_run):
    """Without a tensile strength the interface carries any tension (the soil's strength
    alone limits it, fix sph/damage): the pull that lifts the block above leaves it still."""
    thermo = pull_block(lmp_run, 1.25, strength=0)
    assert abs(thermo["v_vy"][-1]) < 1e-3 * 1.25 * BREAK * (thermo["Time"][-1] - 1e-3)


@pytest.mark.parametrize("dimension, tau", [(2, 0.0), (3, 0.0), (3, TAU)])
def test_a_particle_that_carries_no_stress_rests_on_the_plane(lmp_run, dimension, tau):
    """A particle that no pair reaches (as a fully cracked one cut from its neighbours in a
    crack), falling onto the base under gravity, is stopped by the plane's contact instead of
    passing through it, and rests where the penalty 2 M / dp of the quarter-spacing gap
    carries its weight: dp / 4 - rho g dp^2 / (2 M) above the plane; on a bonded and on a
    slipping base."""
    g = 9.81
    bulk = YOUNGS / (3 * (1 - 2 * POISSON))
    shear = YOUNGS / (2 * (1 + POISSON))
    sag = RHO * g * DX ** 2 / (2 * (bulk + 4 * shear / 3))
    if dimension == 2:
        lattice, normal, boundary = "sq", "y", "s s p"
        box, base = "-0.003 0.003 -0.003 0.001 -0.0005 0.0005", "INF INF -0.003 0.0 INF INF"
        start, down = "0.0005 0.0006 0.0", "0 -1 0"
    else:
        lattice, normal, boundary = "sc", "z", "s s s"
        box, base = "-0.003 0.003 -0.003 0.003 -0.003 0.001", "INF INF INF INF -0.003 0.0"
        start, down = "0.0005 0.0005 0.0006", "0 0 -1"
    slip = f" shear_strength {tau}" if tau > 0 else ""
    lmp_run.script(preamble(dimension, boundary, lattice, box) + f"""region          base block {base} units box
create_atoms    2 region base
create_atoms    1 single {start} units box
group           soil type 1
group           base type 2
set             group all mass {RHO * DX ** dimension}
set             group all sph/rho {RHO}
pair_style      sph/solid {DX}
neighbor        {0.3 * DX} bin
neigh_modify    every 1 delay 0 check yes exclude type 1 2 exclude type 2 2
pair_coeff      * * {YOUNGS} {POISSON} {RHO}
fix             integrate soil sph/solid
fix             base base sph/wall {normal}lo 0.0{slip}
fix             weight soil gravity {g} vector {down}
fix             damp soil viscous {RHO * DX ** dimension / 2e-3}
timestep        $(0.9*f_integrate)
variable        height equal xcm(soil,{normal})
thermo_style    custom step time v_height
thermo_modify   format float %.15g
thermo          1000
run             12000
""", name="in.contact")
    height = thermo_runs(lmp_run.workdir / "log.lammps")[-1]["v_height"]
    print(f"{dimension}D, tau {tau}: lowest {height.min():.9e} m, rests {DX / 4 - height[-1]:.5e} m "
          f"into the gap, expected {sag:.5e} m")
    assert height.min() > 0.0
    assert DX / 4 - height[-1] == pytest.approx(sag, rel=0.01)
