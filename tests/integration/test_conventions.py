"""Latent defects a maintainer found: two integrators sharing one shrinkage, and write_data's
'pair ij' mode."""

import numpy as np
import pytest

from conftest import lammps_error

BLOCK = """
units si
atom_style sph/solid
atom_modify map array
comm_modify vel yes
boundary p p p
lattice sc 0.001 origin 0.5 0.5 0.5
region box block 0 6 0 6 0 6
create_box 1 box
create_atoms 1 box
set group all mass $(1330*1e-9)
set group all sph/rho 1330
pair_style sph/solid 0.001
pair_coeff * * 4e6 0.2 1330
neighbor 0.0003 bin
"""


def test_two_integrators_both_shrink(lmp_run):
    """A periodic block that cannot move takes the shrinkage as stress, E eps_s on the
    diagonal under the paper's rule: in both halves, each integrated by its own fix."""
    strain = 1e-4
    text = BLOCK + f"""
region left block INF 3 INF INF INF INF
group left region left
group right subtract all left
fix a left sph/solid
fix b right sph/solid
fix dry all sph/shrink ramp steps 10 strain {strain}
compute s all property/atom sxx syy x
timestep 1e-7
run 20
write_dump all custom final.dump c_s[*]
"""
    lmp_run.script(text)
    from sphsoil.lammps_output import dump_frames
    d = list(dump_frames(lmp_run.workdir / "final.dump"))[-1][2]
    left = d["c_s[3]"] < 0.003
    for half, name in ((left, "left"), (~left, "right")):
        sxx = d["c_s[1]"][half]
        print(f"{name}: sxx {sxx.mean():.4f} Pa, expected {4e6 * strain:.4f}")
        assert np.allclose(sxx, 4e6 * strain, rtol=1e-6)


def test_write_data_pair_ij_is_a_clear_error(lmp_run):
    output = lmp_run.script(BLOCK + "write_data out.data pair ij\n", expect_error=True)
    assert "materials belong to atom types and have no cross terms" in lammps_error(output)
    lmp_run.script(BLOCK + "write_data out.data pair ii\n")
    assert "Pair Coeffs" in (lmp_run.workdir / "out.data").read_text()
