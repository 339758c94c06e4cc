"""The hourglass control of pair sph/solid: it holds the particle-scale mode that the kernel
sums do not see, at the frequency its pair tension predicts, and leaves smooth fields alone."""

import math

import numpy as np
import pytest

from conftest import cubic_spline_gradient_over_r
from sphsoil.plate import zero_crossings
from test_pwave import C_P, DX as PWAVE_DX, INPUT as PWAVE, WAVELENGTH_CELLS

E, NU, RHO = 4.0e6, 0.2, 1330.0
DX, HDX, SIDE = 1.0e-3, 1.3, 16
V0 = 1.0e-4

# a periodic square lattice whose particles move by turns along +x and -x: the kernel sums
# of the velocity gradient and of the density rate cancel pair by pair, so the mode stresses
# nothing; only the hourglass control can hold it
MODE = f"""
units           si
dimension       2
atom_style      sph/solid
atom_modify     map array
comm_modify     vel yes
boundary        p p p
lattice         sq {DX}
region          box block 0 {SIDE} 0 {SIDE} -0.5 0.5
create_box      1 box
create_atoms    1 box
set             group all mass {RHO * DX**2}
set             group all sph/rho {RHO}
pair_style      sph/solid {DX} hdx {HDX} viscosity off artificial_stress off @HOURGLASS@
pair_coeff      1 1 {E} {NU} {RHO}
variable        parity atom 1-2*((round(x/{DX})+round(y/{DX}))%2)
variable        vmode atom {V0}*v_parity
velocity        all set v_vmode 0 0
fix             integrate all sph/solid
variable        mode atom vx*v_parity
compute         mode all reduce ave v_mode
compute         s all property/atom sxx
variable        sabs atom abs(c_s)
compute         stress all reduce max v_sabs
variable        t equal time
fix             out all print 1 "${{t}} $(c_mode:%.12g) $(c_stress:%.6g)" file mode.dat screen no
timestep        $(0.9*f_integrate)
run             $(round(@TIME@/dt))
"""


def mode_frequency(alpha):
    """omega of the alternating mode under the control, summed over the lattice here: a pair
    of opposite parity is compressed by 2 A i dp / (r^2 + 0.01 h^2) along x, its tension
    alpha E s / rho^2 pulls with m^2 T grad W, and m A'' = -k A."""
    h = HDX * DX
    mass = RHO * DX**2
    k = 0.0
    for i in range(-3, 4):
        for j in range(-3, 4):
            r = DX * math.hypot(i, j)
            if r == 0.0 or r >= 2.0 * h or (i + j) % 2 == 0:
                continue
            gw = cubic_spline_gradient_over_r(r, h, 2)
            k -= mass**2 * alpha * E / RHO**2 * 2.0 * (i * DX) ** 2 * gw / (r * r + 0.01 * h * h)
    return math.sqrt(k / mass)


def run_mode(lmp_run, hourglass, duration):
    text = MODE.replace("@HOURGLASS@", hourglass).replace("@TIME@", repr(duration))
    lmp_run.script(text)
    return np.loadtxt(lmp_run.workdir / "mode.dat", unpack=True)


def test_without_the_control_the_alternating_mode_costs_nothing(lmp_run):
    t, mode, stress = run_mode(lmp_run, "", 1e-3)
    # no force on it: the mode keeps its velocity, and the particles, displaced by
    # A = V0 t by turns, carry less than 1e-4 of the stress a strain of A / dx would give
    assert np.allclose(mode, V0, rtol=1e-6, atol=0.0)
    assert np.max(np.abs(stress)) < 1e-4 * E * V0 * t[-1] / DX


@pytest.mark.parametrize("alpha", [0.1, 0.3])
def test_the_control_holds_the_mode_at_its_lattice_frequency(lmp_run, alpha):
    omega = mode_frequency(alpha)
    # five periods
    t, mode, _ = run_mode(lmp_run, f"hourglass {alpha}", 5 * 2 * math.pi / omega)
    crossings = zero_crossings(t, mode)
    assert len(crossings) >= 8, f"the mode velocity crossed zero {len(crossings)} times"
    # cos(omega t): crossings at T/4, 3T/4, ...
    period = 2.0 * np.polyfit(np.arange(len(crossings)), crossings, 1)[0]
    error = period * omega / (2 * math.pi) - 1.0
    print(f"hourglass {alpha}: mode period {period:.4e} s, lattice theory "
          f"{2 * math.pi / omega:.4e} s, error {100 * error:+.2f} %")
    assert abs(error) < 0.02
    # held, not damped away: the amplitude stays that of the start
    assert 0.9 * V0 < np.max(np.abs(mode[len(mode) // 2:])) < 1.05 * V0


def p_wave_speed(lmp_run, hourglass):
    """test_pwave's standing wave (80 particles long) with the gradient correction: its speed
    over theory"""
    lmp_run.script(PWAVE.replace("@CORRECTION@", "yes " + hourglass))
    t, mode = np.loadtxt(lmp_run.workdir / "mode.dat", unpack=True)
    crossings = zero_crossings(t, mode)
    period = 2.0 * np.polyfit(np.arange(len(crossings)), crossings, 1)[0]
    return WAVELENGTH_CELLS * PWAVE_DX / period / C_P


def test_a_smooth_wave_does_not_feel_the_control(lmp_run):
    """A P wave 80 particles long: the control sees only what a linear field leaves out."""
    plain = p_wave_speed(lmp_run, "")
    held = p_wave_speed(lmp_run, "hourglass 0.3")
    print(f"P-wave speed / theory: {plain:.5f} without, {held:.5f} with the control")
    assert abs(held - 1.0) < 0.02
    assert abs(held / plain - 1.0) < 0.002
