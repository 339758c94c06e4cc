"""Shared fixtures of the integration tests: where lmp is, and how to run it."""

import math
import os
import pathlib
import re
import subprocess

import pytest
from sphsoil.launch import mpirun  # noqa: F401 (the tests import it from here)

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
POTENTIALS = ROOT / "potentials"
LMP = os.environ.get("SPH_SOIL_LMP", str(ROOT / "build" / "lmp"))

# A 3D block on a virtual-particle base, set moving by a smooth velocity field, up to its
# time step: variables newton, px, py, pz (processors), correction; @PAIR_EXTRA@ and
# ${damage} are replaced by the tests (test_mpi.py, test_fracture.py)
MOVING_BLOCK = """# a 3D block on a virtual-particle base, set moving by a smooth velocity field
units           si
atom_style      sph/solid
atom_modify     map array
comm_modify     vel yes
newton          ${newton}
processors      ${px} ${py} ${pz}
boundary        s p s
lattice         sc 1e-3 origin 0.5 0.5 0.5
region          box block 0 12 0 6 -3 6
create_box      2 box
region          soil block INF INF INF INF 0 6
region          base block INF INF INF INF -3 0
create_atoms    1 region soil
create_atoms    2 region base
group           soil type 1
group           base type 2
set             group all mass $(1330*1e-9)
set             group all sph/rho 1330
pair_style      sph/solid 1e-3 gradient_correction ${correction} @PAIR_EXTRA@
pair_coeff      * * 4e6 0.2 1330
variable        vx atom 0.05*sin(x/0.004)*z/0.006
variable        vz atom 0.03*cos(y/0.003)*z/0.006
velocity        soil set v_vx 0 v_vz
fix             integrate soil sph/solid
fix             wall base sph/wall zlo 0.0
${damage}
timestep        5e-6
"""


class LammpsRun:
    """Runs lmp on an input file in a scratch folder and keeps what it printed."""

    def __init__(self, workdir):
        self.workdir = pathlib.Path(workdir)

    def __call__(self, input_file, variables=None, nprocs=1, expect_error=False, timeout=1500,
                 log="log.lammps", extra_args=()):
        cmd = (mpirun(nprocs) if nprocs > 1 else []) + [LMP, "-in", str(input_file), "-log", log,
                                                         "-nocite", *extra_args]
        for name, value in (variables or {}).items():
            cmd += ["-var", name, str(value)]
        proc = subprocess.run(cmd, cwd=self.workdir, capture_output=True, text=True,
                              timeout=timeout)
        output = proc.stdout + proc.stderr
        if expect_error:
            assert proc.returncode != 0, f"lmp succeeded where it should fail:\n{output[-3000:]}"
        else:
            assert proc.returncode == 0, f"lmp failed ({proc.returncode}):\n{output[-3000:]}"
        return output

    def script(self, text, name="in.test", **kwargs):
        """Write an input script into the scratch folder and run it."""
        path = self.workdir / name
        path.write_text(text)
        return self(path, **kwargs)


@pytest.fixture
def lmp_run(tmp_path):
    return LammpsRun(tmp_path)


def lammps_error(output):
    """The text of the ERROR line LAMMPS printed, or '' if there is none."""
    match = re.search(r"ERROR(?: on proc \d+)?: (.*)", output)
    return match.group(1) if match else ""


def cubic_spline_gradient_over_r(r, h, dim):
    """dW/dr / r of the cubic spline (Monaghan and Lattanzio), support 2h, in 2 or 3
    dimensions: the tests' own reference, written apart from the package's kernel."""
    sigma = 10.0 / (7.0 * math.pi * h * h) if dim == 2 else 1.0 / (math.pi * h ** 3)
    q = r / h
    if q < 1.0:
        dwdr = sigma / h * (-3.0 * q + 2.25 * q * q)
    elif q < 2.0:
        dwdr = -0.75 * sigma / h * (2.0 - q) ** 2
    else:
        dwdr = 0.0
    return dwdr / r

