"""Objectivity: a pre-stressed block turned rigidly by a quarter turn keeps its principal
stresses (Jaumann rate, integrated with an exactly orthogonal rotation)."""

import numpy as np
import pytest

lammps = pytest.importorskip("lammps")

DX = 1.0e-3
SETUP = f"""
units           si
atom_style      sph/solid
atom_modify     map array
comm_modify     vel yes
boundary        s s s
lattice         sc {DX}
region          box block 0 8 0 8 0 8
create_box      1 box
create_atoms    1 box
set             group all mass $(1330*{DX}^3)
set             group all sph/rho 1330
pair_style      sph/solid {DX} gradient_correction @CORRECTION@
pair_coeff      1 1 4e6 0.2 1330
fix             integrate all sph/solid
# the motion is prescribed: fix move turns the block, fix sph/solid advances its stress
fix             turn all move rotate $(4*{DX}) $(4*{DX}) $(4*{DX}) 1 2 3 0.02
fix             still all setforce 0.0 0.0 0.0
timestep        5e-6
"""
PRE_STRESS = np.array([3000.0, -1000.0, 500.0, 800.0, -400.0, 200.0])    # Pa


def principal(voigt):
    s = np.array([[voigt[0], voigt[3], voigt[4]],
                  [voigt[3], voigt[1], voigt[5]],
                  [voigt[4], voigt[5], voigt[2]]])
    return np.linalg.eigvalsh(s)


@pytest.mark.parametrize("correction", ["yes", "no"])
def test_quarter_turn_keeps_principal_stresses(correction):
    lmp = lammps.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    lmp.commands_string(SETUP.replace("@CORRECTION@", correction))
    n = lmp.extract_global("nlocal")
    stress = lmp.numpy.extract_atom("smd_stress", nelem=n, dim=6)
    stress[:, :] = PRE_STRESS
    lmp.command("run 1000")    # a quarter of the 0.02 s period: 0.005 s
    stress = lmp.numpy.extract_atom("smd_stress", nelem=n, dim=6)
    x0 = lmp.numpy.extract_atom("x0", nelem=n, dim=3)
    expected = principal(PRE_STRESS)
    scale = np.abs(expected).max()
    if correction == "yes":
        chosen = np.ones(n, bool)
    else:
        # plain SPH sees a rigid spin as a strain rate where the kernel is cut by a surface:
        # only particles whose support lies inside the block keep the exact spin
        chosen = ((x0 > 2.5 * DX) & (x0 < 5.5 * DX)).all(axis=1)
    errors = np.array([np.abs(principal(s) - expected).max() for s in stress[chosen]]) / scale
    # the body has turned: the stress tensor itself is no longer the initial one
    assert np.abs(stress[chosen][0] - PRE_STRESS).max() > 0.5 * scale
    # the Hughes-Winget rotation is orthogonal: round-off only (a forward Euler step of the
    # rotation terms would drift by about (omega dt)^2 per step, 0.25 % over the 1000 steps)
    assert errors.max() < 1e-9, f"principal stresses off by {errors.max():.3e} of the largest"
    lmp.close()
