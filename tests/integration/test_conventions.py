"""Latent defects a maintainer found: two integrators sharing one shrinkage, and the
materials written by write_data (pair ii and pair ij) and write_coeff."""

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


TWO_TYPES = """
units si
atom_style sph/solid
atom_modify map array
comm_modify vel yes
boundary p p p
"""

TWO_MATERIALS = """
pair_style sph/solid 0.001
neighbor 0.0003 bin
"""


@pytest.mark.parametrize("mode", ["pair ii", "pair ij", "coeff"])
def test_materials_of_two_types_read_back(lmp_run, mode):
    """write_data (pair ii and pair ij) and write_coeff must write files that read back
    into the same materials: the diagonal carries each type's material, a cross pair
    'from_types'.  A cross pair with coefficients stays an error."""
    write = {"pair ii": "write_data out.data pair ii",
             "pair ij": "write_data out.data pair ij",
             "coeff": "write_data out.data nocoeff\nwrite_coeff out.coeff"}[mode]
    lmp_run.script(TWO_TYPES + """
lattice sc 0.001 origin 0.5 0.5 0.5
region box block 0 4 0 4 0 4
create_box 2 box
create_atoms 1 box
set group all type/fraction 2 0.5 7
set group all mass $(1330*1e-9)
set group all sph/rho 1330
""" + TWO_MATERIALS + """
pair_coeff 1 1 4e6 0.2 1330 5000 0.3
pair_coeff 2 2 2e6 0.3 1500
run 0
write_data reference.data pair ii
""" + write + "\n")
    readback = TWO_TYPES + TWO_MATERIALS + "read_data out.data\n"
    if mode == "coeff":
        assert "pair_coeff 1 2 from_types" in (lmp_run.workdir / "out.coeff").read_text()
        readback += "include out.coeff\n"
    lmp_run.script(readback + "write_data back.data pair ii\n")

    def materials(name):
        text = (lmp_run.workdir / name).read_text()
        return [line.strip() for line in
                text.split("Pair Coeffs")[1].split("Atoms")[0].splitlines() if line.strip()]

    reference = materials("reference.data")
    assert reference[1:] == ["1 4000000 0.2 1330 5000 0.3", "2 2000000 0.3 1500"]
    assert materials("back.data") == reference


def test_cross_pair_coefficients_are_a_clear_error(lmp_run):
    output = lmp_run.script(BLOCK.replace("create_box 1", "create_box 2") +
                            "pair_coeff 1 2 4e6 0.2 1330\n", expect_error=True)
    assert "a cross pair takes only 'from_types'" in lammps_error(output)
