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


def test_fixed_crack_frames_turn_with_the_body():
    """Under split fixed a crack stays across the same plane of the material while the body
    turns: the frames fixed at the first step (on the principal axes of the effective
    stress) turn with the block through the quarter turn, so they stay on the principal axes
    of its turned stress; the normal stress across each plane is the same, and so is each
    plane's damage. A frame that stayed where it was fixed would lie 90 degrees off."""
    lmp = lammps.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    lmp.commands_string(SETUP.replace("@CORRECTION@", "yes"))
    # every particle cracks at the first step across its largest principal stress (3.1 kPa);
    # no pair is cut, so the SPH spin stays the body's
    lmp.command("fix damage all sph/damage strength 1 2000 energy 1 1.0 cut no split fixed 0")
    n = lmp.extract_global("nlocal")
    lmp.numpy.extract_atom("smd_stress", nelem=n, dim=6)[:, :] = PRE_STRESS
    lmp.command("run 1")
    frames_fixed = np.array(lmp.numpy.extract_fix("damage", 1, 2, nrow=n, ncol=9), copy=True)
    lmp.command("run 999")
    frames = np.array(lmp.numpy.extract_fix("damage", 1, 2, nrow=n, ncol=9))
    stress = lmp.numpy.extract_atom("smd_stress", nelem=n, dim=6)
    assert np.all(frames_fixed[:, 6] > 0.0) and np.all(frames_fixed[:, 8] == 0.0)
    for voigt, frame, first in zip(stress, frames, frames_fixed):
        s = np.array([[voigt[0], voigt[3], voigt[4]],
                      [voigt[3], voigt[1], voigt[5]],
                      [voigt[4], voigt[5], voigt[2]]])
        _, axes = np.linalg.eigh(s)    # ascending: the largest principal stress last
        assert abs(axes[:, 2] @ frame[0:3]) > 1.0 - 1e-9
        assert abs(axes[:, 1] @ frame[3:6]) > 1.0 - 1e-9
        np.testing.assert_allclose(frame[6:9], first[6:9], rtol=1e-9, atol=0.0)
        # the body turned a quarter turn about (1, 2, 3): so did the frame
        assert np.linalg.norm(frame[0:3] - first[0:3]) > 0.3
    lmp.close()
