"""No data lost: a desiccation run restarted half way matches the run carried on in one
process, and write_data / read_data round-trip every field of atom_style sph/solid."""

import re

import numpy as np
import pytest

from conftest import EXAMPLES, lammps_error
from sphsoil.lammps_output import dump_frames

# the example's setup (every fix of the default drying: crack band, quasi-static control,
# damping, gravity), without its runs
MOULD_2D = (EXAMPLES / "desiccation" / "in.desiccation2d").read_text().split("# the drying:")[0]
HALF = 1200    # steps: damage starts near step 700 in this loading

# the control's law and ratio are the test's parameters, given to both halves (the example's
# default may change)
SETTINGS = {"h": 0.004, "ramp": 0.004, "settle": 0.001, "strain": 0.004, "images": "no",
            "dumps": "no"}
STATE = ("dump final soil custom 1 final.dump id x y vx vy c_props[*] c_more[*]\n"
         "dump_modify final sort id format float %.17g\n")
MORE = "compute more soil property/atom rho sxy syz sxz\n"


def continued_in_one_process(lmp_run, tau, law, ratio, steady, smooth, taper, hourglass, nprocs,
                             split):
    """The reference: two run commands in one process (on nprocs ranks), the second with the
    same setup a restart gets (re-neighbouring, re-sorting, forces recomputed)."""
    text = MOULD_2D + f"run             {HALF}\n" + MORE + STATE + f"run             {HALF}\n"
    settings = {**SETTINGS, "tau": tau, "law": law, "control": ratio, "steady": steady,
                "smooth": smooth, "taper": taper, "hourglass": hourglass, "split": split,
                "retention": 0}
    lmp_run.script(text, name="in.reference", variables=settings, log="log.reference",
                   nprocs=nprocs)
    return last_state(lmp_run.workdir / "final.dump"), shrinkage(lmp_run.workdir / "log.reference")


def restarted(lmp_run, tau, law, ratio, steady, smooth, taper, hourglass, nprocs, split):
    first = MOULD_2D + f"run             {HALF}\nwrite_restart   half.restart\n"
    settings = {**SETTINGS, "tau": tau, "law": law, "control": ratio, "steady": steady,
                "smooth": smooth, "taper": taper, "hourglass": hourglass, "split": split,
                "retention": 0}
    lmp_run.script(first, name="in.first", variables=settings, log="log.first", nprocs=nprocs)
    # the second half: geometry, atoms, pair style and the fixes' state come from the file;
    # the fixes are given again under their IDs, which hands them their saved state
    dx = 0.5e-3
    lines = ["variable ramp index 0.004", "variable strain index 0.004", "variable rule index paper",
             "read_restart half.restart", "comm_modify vel yes",
             "group soil type 1", "group base type 2", "neigh_modify exclude group base base",
             # neighbour settings are not in restart files: the same as the first half
             "neighbor 1.5e-4 bin", "neigh_modify every 1 delay 0 check yes",
             "fix integrate soil sph/solid",
             "fix base base sph/wall ylo 0.0" + (f" shear_strength {tau}" if tau else ""),
             "fix dry soil sph/shrink ramp time ${ramp} strain ${strain} rule ${rule} "
             f"taper {taper} control kinetic {ratio} law {law}"
             + (f" steady {steady}" if steady else "")
             + f" smooth {smooth}",
             "fix damage soil sph/damage energy * 0.02"
             + (" split fixed 0" if split == "fixed" else ""),
             "fix weight soil gravity 9.81 vector 0 -1 0",
             f"fix damp soil viscous $(1330*{dx!r}^2/0.02)",
             "compute props soil property/atom damage sxx syy szz x0 y0", MORE.strip(),
             "thermo_style custom step time f_dry", "thermo 100",
             STATE.strip(), f"run {HALF}"]
    lmp_run.script("\n".join(lines) + "\n", name="in.second", log="log.second", nprocs=nprocs)
    return last_state(lmp_run.workdir / "final.dump"), shrinkage(lmp_run.workdir / "log.second")


def last_state(path):
    step, _, data = list(dump_frames(path))[-1]
    assert step == 2 * HALF
    return data


def shrinkage(log):
    from sphsoil.lammps_output import thermo_runs
    return thermo_runs(log)[-1]["f_dry"][-1]


# tau: the base bonded, or an interface that slips, whose anchors the restart file holds; law
# and ratio: the control's; under scale at 0.001 the half-way check withholds 0.6 of the rate, a
# share the file holds (under hold smoothed the ratio is 0.05: at 0.001 a rate that rises at
# once holds the ringing strip all run, and nothing cracks); steady: the memory of the mean
# velocities the control's measure subtracts, per-atom state the file holds (0: none); smooth:
# the lag of the rate, whose withheld share and running hold the file holds; taper: the ramp's
# end, which follows from the shrinkage the file holds (in its case the rate is tapered from
# about step 1,100 on, across the restart, and withheld by the control too); hourglass: the
# pair's control, whose stiffness the file holds (the last cases have every piece of the 3D
# example's drying); nprocs: on 2 ranks each rank but the first takes the pair's, the wall's and
# the fixes' global state from rank 0's broadcasts, which one rank never exercises; split: under
# fixed, fix sph/damage's per-atom crack frames, which the restart file holds and the atoms
# carry from rank to rank
@pytest.mark.parametrize("tau, law, ratio, steady, smooth, taper, hourglass, nprocs, split",
                         [(0, "hold", 0.01, 0, 0, 0, 0, 1, "rotating"),
                          (500, "scale", 0.001, 0, 0, 0, 0, 1, "rotating"),
                          (500, "scale", 0.001, 0.001, 0, 0, 0.3, 1, "rotating"),
                          (500, "hold", 0.05, 0.001, 5e-4, 0, 0.3, 1, "rotating"),
                          (500, "scale", 0.01, 0, 0, 0.004, 0, 1, "rotating"),
                          (500, "scale", 0.001, 0.001, 0, 0, 0.3, 2, "rotating"),
                          (500, "scale", 0.001, 0.001, 5e-4, 0, 0.3, 2, "fixed")])
def test_restart_continues_bitwise(lmp_run, tau, law, ratio, steady, smooth, taper, hourglass,
                                   nprocs, split):
    settings = (tau, law, ratio, steady, smooth, taper, hourglass, nprocs, split)
    reference, reference_shrinkage = continued_in_one_process(lmp_run, *settings)
    continued, continued_shrinkage = restarted(lmp_run, *settings)
    assert reference["c_props[1]"].sum() > 0, "the run should have damaged particles"
    assert continued_shrinkage == reference_shrinkage
    for column in reference:
        assert np.array_equal(continued[column], reference[column]), column


def test_data_file_round_trip(lmp_run):
    """Every field of the atom style survives write_data / read_data, and so does the
    material of the Pair Coeffs section."""
    write = """
units si
atom_style sph/solid
atom_modify map array
comm_modify vel yes
lattice sc 0.001
region box block 0 5 0 4 0 3
create_box 2 box
create_atoms 1 box
set type 1 type/fraction 2 0.4 12345
set group all mass 1.3e-6
set group all sph/rho 1330
pair_style sph/solid 0.001
pair_coeff 1 1 4e6 0.2 1330 4000
pair_coeff 2 2 6e6 0.3 1500
displace_atoms all random 1e-5 1e-5 1e-5 777 units box
fix integrate all sph/solid
"""
    # a short run with random velocities gives every particle its own stress, density and
    # position, and a tiny strength damages some of them
    write += """
velocity all create 1e-3 2345 dist gaussian
fix damage all sph/damage model brittle strength * 5e-7 residual keep
timestep 5e-7
run 20
write_data state.data
compute p all property/atom rho damage sxx syy szz sxy sxz syz x0 y0 z0
dump d all custom 1 before.dump id type mass x y z vx vy vz c_p[*]
dump_modify d sort id format float %.17g
run 0
"""
    lmp_run.script(write, name="in.write")
    read = """
units si
atom_style sph/solid
atom_modify map array
comm_modify vel yes
pair_style sph/solid 0.001
read_data state.data
compute p all property/atom rho damage sxx syy szz sxy sxz syz x0 y0 z0
dump d all custom 1 after.dump id type mass x y z vx vy vz c_p[*]
dump_modify d sort id format float %.17g
run 0
"""
    # pair_style again, before read_data (settings are not in data files); the coefficients
    # come from the file's Pair Coeffs section
    lmp_run.script(read, name="in.read")
    before = list(dump_frames(lmp_run.workdir / "before.dump"))[-1][2]
    after = list(dump_frames(lmp_run.workdir / "after.dump"))[-1][2]
    assert np.abs(before["c_p[3]"]).max() > 0, "the run should have stressed the block"
    assert 0 < before["c_p[2]"].sum() < len(before["c_p[2]"]), "some particles damaged"
    assert np.ptp(before["c_p[1]"]) > 0, "densities should differ"
    # read_data takes no subnormal numbers: those (below 2.2e-308) come back as zero
    for column in before:
        expected = np.where(np.abs(before[column]) < np.finfo(float).tiny, 0.0, before[column])
        assert np.array_equal(expected, after[column]), column
    text = (lmp_run.workdir / "state.data").read_text()
    assert "Pair Coeffs" in text and "6000000 0.3 1500" in text.replace("e+06", "000000")
    # the damage of a data file has no crack frames: split fixed refuses it, by name
    refused = read.replace("run 0\n", "fix integrate all sph/solid\n"
                           "fix damage all sph/damage strength * 4000 energy * 0.5 split fixed 0\n"
                           "run 0\n")
    output = lmp_run.script(refused, name="in.refused", expect_error=True)
    assert re.search(r"Fix sph/damage damage: split fixed: an atom of the group is damaged but "
                     r"has no crack frame \(its damage came from a data file", lammps_error(output))
