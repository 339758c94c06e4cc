"""Driving a run from Python through LAMMPS's lammps module."""

import numpy as np
import pytest

from conftest import cubic_spline_gradient_over_r

lammps = pytest.importorskip("lammps")

E, NU, RHO = 4.0e6, 0.2, 1330.0
K = E / (3 * (1 - 2 * NU))
G = E / (2 * (1 + NU))
DX = 1.0e-3

SETUP = f"""
units           si
atom_style      sph/solid
atom_modify     map array
comm_modify     vel yes
boundary        s s s
lattice         sc {DX}
region          box block 0 16 0 16 0 16
create_box      1 box
create_atoms    1 box
set             group all mass {RHO * DX**3}
set             group all sph/rho {RHO}
pair_style      sph/solid {DX} gradient_correction @CORRECTION@
pair_coeff      1 1 {E} {NU} {RHO}
fix             integrate all sph/solid
fix             hold all setforce 0.0 0.0 0.0
timestep        1e-6
"""


H_OVER_DX = 1.3    # pair sph/solid's default smoothing length


def lattice_sum(h_over_dx):
    """Plain SPH's gradient of a linear field on a simple cubic lattice is the exact one
    times sum_b V_b x_b^2 (-W'(r_b) / r_b), over the neighbours of an interior particle
    (cubic spline, in units of dx; 0.99348 at h = 1.3 dx)."""
    reach = int(np.ceil(2 * h_over_dx))
    total = 0.0
    for offset in np.ndindex(2 * reach + 1, 2 * reach + 1, 2 * reach + 1):
        d = np.array(offset, float) - reach
        r = np.linalg.norm(d)
        if r > 0.0:
            total -= d[0] ** 2 * cubic_spline_gradient_over_r(r, h_over_dx, 3)
    return total


def make_lammps():
    return lammps.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])


@pytest.mark.parametrize("correction", ["no", "yes"])
def test_stress_of_a_uniform_stretch(correction):
    """A velocity field v = D x held fixed (forces cleared) strains the block uniformly:
    after t the stress is Hooke's law, sigma = 2 G D t + lambda tr(D) t I."""
    lmp = make_lammps()
    lmp.commands_string(SETUP.replace("@CORRECTION@", correction))
    D = np.array([[2.0e-2, 1.0e-2, 0.0], [1.0e-2, -0.5e-2, 0.0], [0.0, 0.0, 0.3e-2]])
    x = lmp.numpy.extract_atom("x")
    v = lmp.numpy.extract_atom("v")
    v[:, :] = x @ D.T
    steps, dt = 20, 1e-6
    lmp.command(f"run {steps}")

    n = lmp.extract_global("nlocal")
    stress = lmp.numpy.extract_atom("smd_stress", nelem=n, dim=6)
    x0 = lmp.numpy.extract_atom("x0", nelem=n, dim=3)
    t = steps * dt
    lam = K - 2.0 * G / 3.0
    expected = 2.0 * G * D * t + lam * np.trace(D) * t * np.eye(3)
    expected_voigt = np.array([expected[0, 0], expected[1, 1], expected[2, 2],
                               expected[0, 1], expected[0, 2], expected[1, 2]])
    scale = np.abs(expected_voigt).max()
    if correction == "yes":
        chosen = np.ones(n, bool)    # the corrected gradient is exact at the surface too
    else:
        inside = (x0 > 3 * DX) & (x0 < 12 * DX)
        chosen = inside.all(axis=1)
    # plain SPH gives the interior the lattice's sum times the exact gradient
    factor = 1.0 if correction == "yes" else lattice_sum(H_OVER_DX)
    error = np.abs(stress[chosen] - factor * expected_voigt).max() / scale
    assert chosen.sum() > 100
    assert error < 1e-6, f"stress error {error:.3g} of the analytic value"
    lmp.close()


def test_fields_reach_python_and_dumps(tmp_path):
    """Density, damage, stress and reference position are readable through extract_atom and
    through compute property/atom, which is what dump custom prints."""
    lmp = make_lammps()
    lmp.commands_string(SETUP.replace("@CORRECTION@", "no"))
    lmp.command("compute props all property/atom rho damage sxx syy szz sxy sxz syz x0 y0 z0")
    lmp.command(f"dump out all custom 1 {tmp_path}/fields.dump id c_props[*]")
    lmp.command("run 0")
    n = lmp.extract_global("nlocal")
    rho = lmp.numpy.extract_atom("rho", nelem=n)
    damage = lmp.numpy.extract_atom("damage", nelem=n)
    assert np.allclose(rho, RHO)
    assert np.all(damage == 0.0)
    dumped = np.loadtxt(tmp_path / "fields.dump", skiprows=9)
    assert dumped.shape == (n, 12)
    assert np.allclose(dumped[:, 1], RHO)
    lmp.close()
