"""1, 2 and 3 MPI ranks on different processor grids, newton on and off, and OpenMP threads:
the same elastic run, and the same crack band run (damage, and cracks that cut pairs)."""

import numpy as np
import pytest

from conftest import MOVING_BLOCK
from sphsoil.lammps_output import last_frame

INPUT = MOVING_BLOCK + """compute         s soil property/atom sxx syy szz sxy sxz syz rho x0 y0 z0 damage
dump            out soil custom 200 final.dump id xu yu zu vx vy vz c_s[*]
dump_modify     out sort id format float %.17g
run             200
"""


# a low strength, so that the block's strain cracks it
CRACK_BAND = "fix damage soil sph/damage strength 1 1000 energy 1 1e-3"


def final_state(lmp_run, nprocs, newton, correction, grid="* * *", extra_args=(), damage="",
                pair_extra=""):
    px, py, pz = grid.split()
    lmp_run.script(INPUT.replace("${damage}", damage).replace("@PAIR_EXTRA@", pair_extra),
                   variables={"newton": newton, "correction": correction,
                              "px": px, "py": py, "pz": pz}, nprocs=nprocs,
                   extra_args=extra_args)
    step, _, data = last_frame(lmp_run.workdir / "final.dump")
    assert step == 200
    # atom IDs depend on how create_atoms split the lattice among ranks: match particles by
    # their reference positions instead
    order = np.lexsort((data["c_s[10]"], data["c_s[9]"], data["c_s[8]"]))
    return {k: v[order] for k, v in data.items()}


def stress_scale_of(state):
    return max(np.abs(state[c]).max() for c in ("c_s[1]", "c_s[3]", "c_s[4]"))


def assert_agrees(other, reference, context, damage=False, stresses=True):
    """other's final state is reference's to round-off: positions to 1e-8 of their largest,
    the six stresses to 1e-8 of the reference's largest, the damage to 1e-8"""
    if damage:
        assert np.abs(other["c_s[11]"] - reference["c_s[11]"]).max() <= 1e-8, context
    for c in ("xu", "yu", "zu"):
        assert np.abs(other[c] - reference[c]).max() <= 1e-8 * np.abs(reference[c]).max(), context
    if stresses:
        scale = stress_scale_of(reference)
        for k in range(1, 7):
            c = f"c_s[{k}]"
            assert np.abs(other[c] - reference[c]).max() <= 1e-8 * scale, (context, c)


@pytest.mark.parametrize("correction", ["no", "yes"])
def test_ranks_and_newton_agree(lmp_run, correction):
    reference = final_state(lmp_run, 1, "on", correction)
    assert stress_scale_of(reference) > 10.0    # the run did strain the block
    cases = ((2, "on", "2 1 1"), (2, "on", "1 1 2"), (3, "on", "3 1 1"), (3, "on", "1 3 1"),
             (1, "off", "* * *"), (2, "off", "* * *"), (3, "off", "1 1 3"))
    for nprocs, newton, grid in cases:
        other = final_state(lmp_run, nprocs, newton, correction, grid)
        for k in (8, 9, 10):
            assert np.array_equal(other[f"c_s[{k}]"], reference[f"c_s[{k}]"])
        assert_agrees(other, reference, (nprocs, newton, grid))
        assert np.abs(other["c_s[7]"] - reference["c_s[7]"]).max() <= 1e-8 * 1330    # density


@pytest.mark.parametrize("ranks", [1, 2])
def test_openmp_variant_agrees(lmp_run, ranks):
    """pair sph/solid/omp and fix sph/solid/omp on two threads (and on two ranks of two
    threads) against the serial styles: the threads only reorder sums."""
    reference = final_state(lmp_run, 1, "on", "yes")
    threaded = final_state(lmp_run, ranks, "on", "yes", extra_args=("-sf", "omp", "-pk", "omp", "2"))
    log = (lmp_run.workdir / "log.lammps").read_text()
    assert "pair sph/solid/omp" in log and "set 2 OpenMP thread(s) per MPI task" in log
    assert "Fix sph/solid/omp" in log    # the fix's own threaded variant
    assert_agrees(threaded, reference, ranks)


# under split fixed the per-atom crack frames, with the lists rebuilt every 10 steps and the
# atoms sorted every 20, so that each rank reorders its atoms (and their frames) its own way
FIXED_CRACK_BAND = (CRACK_BAND + " split fixed 0\nneigh_modify every 10 delay 0 check no\n"
                    "atom_modify sort 20 0.002")


@pytest.mark.parametrize("damage", [CRACK_BAND, FIXED_CRACK_BAND], ids=["rotating", "fixed"])
def test_crack_band_state_agrees_on_one_two_and_three_ranks(lmp_run, damage):
    """Damage, the stress it leaves and the cut pairs are the same whatever the ranks, the
    grid and newton: the damage reaches ghosts, and the cut fields are merged exactly."""
    reference = final_state(lmp_run, 1, "on", "yes", damage=damage)
    damaged = reference["c_s[11]"] > 0
    cracked = reference["c_s[11]"] >= 0.99
    print(f"{damaged.sum()} damaged particles, {cracked.sum()} cracked, of {len(damaged)}")
    assert damaged.sum() > 10 and cracked.sum() > 0
    for nprocs, newton, grid in ((2, "on", "2 1 1"), (3, "on", "1 1 3"), (2, "off", "* * *")):
        other = final_state(lmp_run, nprocs, newton, "yes", grid, damage=damage)
        assert_agrees(other, reference, (nprocs, newton, grid), damage=True)


def test_openmp_crack_band_agrees(lmp_run):
    """The crack band on two threads against the serial styles: the threads split the crack
    scan and both pair passes by pairs, and only reorder sums."""
    reference = final_state(lmp_run, 1, "on", "yes", damage=CRACK_BAND)
    assert (reference["c_s[11]"] >= 0.99).sum() > 0
    threaded = final_state(lmp_run, 1, "on", "yes", damage=CRACK_BAND,
                           extra_args=("-sf", "omp", "-pk", "omp", "2"))
    log = (lmp_run.workdir / "log.lammps").read_text()
    assert "pair sph/solid/omp" in log and "set 2 OpenMP thread(s) per MPI task" in log
    assert_agrees(threaded, reference, "2 threads", damage=True)


# the same crack band with the nonlocal onset: its average reaches across ranks through the
# ghosts of its own neighbour list
NONLOCAL_CRACK_BAND = ("comm_modify cutoff 0.004\n"
                       "fix damage soil sph/damage strength 1 1000 energy 1 1e-3 nonlocal 3e-3")


def test_nonlocal_onset_agrees_on_one_two_and_three_ranks(lmp_run):
    reference = final_state(lmp_run, 1, "on", "yes", damage=NONLOCAL_CRACK_BAND)
    local = final_state(lmp_run, 1, "on", "yes", damage=CRACK_BAND)
    damaged = reference["c_s[11]"] > 0
    print(f"{damaged.sum()} damaged particles with the nonlocal onset, "
          f"{(local['c_s[11]'] > 0).sum()} with the local one, of {len(damaged)}")
    assert damaged.sum() > 10
    assert np.abs(reference["c_s[11]"] - local["c_s[11]"]).max() > 0.01    # the gate acted
    for nprocs, newton, grid in ((2, "on", "2 1 1"), (3, "on", "1 1 3"), (2, "off", "* * *")):
        other = final_state(lmp_run, nprocs, newton, "yes", grid, damage=NONLOCAL_CRACK_BAND)
        assert_agrees(other, reference, (nprocs, newton, grid), damage=True, stresses=False)


def test_hourglass_control_agrees_on_ranks_newton_and_threads(lmp_run):
    """The hourglass control's displacements and displacement gradients reach the ghosts (the
    block is periodic along y, where an image carries its owner's displacement), under the
    crack band: the same state on 1, 2 and 3 ranks, newton off and two threads."""
    control = "hourglass 0.3"
    reference = final_state(lmp_run, 1, "on", "yes", damage=CRACK_BAND, pair_extra=control)
    plain = final_state(lmp_run, 1, "on", "yes", damage=CRACK_BAND)
    # the control acts on this block: the state differs from the one without it
    assert np.abs(reference["xu"] - plain["xu"]).max() > 1e-6 * np.abs(plain["xu"]).max()
    for nprocs, newton, grid in ((2, "on", "1 2 1"), (3, "on", "1 1 3"), (2, "off", "* * *")):
        other = final_state(lmp_run, nprocs, newton, "yes", grid, damage=CRACK_BAND,
                            pair_extra=control)
        assert_agrees(other, reference, (nprocs, newton, grid), damage=True)
    threaded = final_state(lmp_run, 1, "on", "yes", damage=CRACK_BAND, pair_extra=control,
                           extra_args=("-sf", "omp", "-pk", "omp", "2"))
    assert_agrees(threaded, reference, "2 threads", damage=True)
