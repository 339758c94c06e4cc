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
