"""The oscillating plate (Gray et al. 2001): period against theory, and stability where the
method fails without its artificial stress."""

import numpy as np
import pytest
from scipy.spatial import cKDTree

from conftest import EXAMPLES
from sphsoil.lammps_output import dump_frames, thermo_runs
from sphsoil.plate import period_from_crossings, theory_period

PLATE = EXAMPLES / "plate" / "in.plate"
T_THEORY = theory_period()    # 0.2541 s, plane strain


def tip_period(workdir):
    t, y = np.loadtxt(workdir / "tip.dat", unpack=True)
    # the tip starts from zero deflection: t = 0 is the first zero crossing
    period, crossings = period_from_crossings(np.r_[0.0, t[1:]], np.r_[0.0, y[1:]],
                                              min_crossings=4)
    return period, crossings


def test_theory_period_is_the_published_one():
    assert abs(T_THEORY - 0.2541) < 1e-4


@pytest.mark.parametrize("dim", [2])
def test_period_within_three_percent(lmp_run, dim):
    lmp_run(PLATE, variables={"dim": dim, "resolution": 20, "periods": 2.05}, nprocs=2)
    period, crossings = tip_period(lmp_run.workdir)
    assert period is not None, f"too few tip zero crossings: {crossings}"
    assert crossings[-1] >= 2.0 * T_THEORY * 0.97    # two periods measured
    error = period / T_THEORY - 1.0
    print(f"{dim}D plate period {period:.5f} s, theory {T_THEORY:.5f} s, error {100 * error:+.2f} %")
    assert abs(error) < 0.03


def min_pair_distance(workdir, dump="plate.dump"):
    """Smallest distance between two particles in each frame of the dump."""
    distances = []
    for _, _, data in dump_frames(workdir / dump):
        points = np.column_stack([data["x"], data["y"]])
        d, _ = cKDTree(points).query(points, k=2)
        distances.append(d[:, 1].min())
    return np.array(distances)


DUMP = "dump pos all custom {every} plate.dump id x y\n"


def run_with_dump(lmp_run, variables, every):
    text = PLATE.read_text().replace("run             $(round(",
                                     DUMP.format(every=every) + "run             $(round(")
    return lmp_run.script(text, name="in.plate", variables=variables)


def test_without_artificial_stress_the_plate_clumps(lmp_run):
    """Switched off, the artificial stress no longer stops particles in tension from pairing
    up: the tensile instability.  Its signature within half a period: pairs closing to well
    below dx, and the bending energy draining into particle-scale motion, which the viscosity
    dissipates (with the artificial stress on: closest pair 0.96 dx, 2 % energy lost in five
    periods, next test)."""
    dx = 0.02 / 10
    run_with_dump(lmp_run, {"resolution": 10, "periods": 0.5, "stress": 0}, every=2000)
    closest = min_pair_distance(lmp_run.workdir) / dx
    print("closest pair / dx over time:", np.round(closest, 3))
    assert closest[0] == pytest.approx(1.0)
    assert closest.min() < 0.75
    energy = thermo_runs(lmp_run.workdir / "log.lammps")[-1]["TotEng"]
    print(f"energy lost: {100 * (1 - energy[-1] / energy[0]):.1f} %")
    assert energy[-1] < 0.75 * energy[0]


def test_with_artificial_stress_five_periods_are_stable(lmp_run):
    dx = 0.02 / 10
    run_with_dump(lmp_run, {"resolution": 10, "periods": 5.0}, every=10000)
    closest = min_pair_distance(lmp_run.workdir) / dx
    print("closest pair / dx over time:", np.round(closest, 3))
    assert closest.min() > 0.5
    thermo = thermo_runs(lmp_run.workdir / "log.lammps")[-1]
    energy = thermo["TotEng"]
    growth = energy.max() / energy[0] - 1.0
    print(f"total energy: largest growth {100 * growth:.2f} %, final {100 * (energy[-1] / energy[0] - 1):.2f} %")
    assert growth < 0.05
    assert thermo["Time"][-1] >= 5.0 * T_THEORY * 0.999
    period, _ = tip_period(lmp_run.workdir)
    assert period is not None    # still oscillating after five periods


def test_three_dimensional_plate_matches_plane_strain(lmp_run, tmp_path):
    """The plate in 3D, periodic across its width, is a plane-strain plate: its period at
    H/10 agrees with the 2D one within 1 %, and neither loses more than 5 % of its energy in
    two periods.  Both use the rigid clamp.  What this does not show (doc/plate.md): the 3%
    of theory, which the 2D plate reaches at H/20 and the 3D one does not: at H/20, and at
    H/10 with the virtual-particle clamp, the 3D plate loses energy in bursts from the
    clamped root, an open defect."""
    periods = {}
    for dim in (2, 3):
        run = type(lmp_run)(tmp_path / f"dim{dim}")
        run.workdir.mkdir()
        run(PLATE, variables={"dim": dim, "resolution": 10, "periods": 2.3, "clamp": "rigid"},
            nprocs=2)
        periods[dim], crossings = tip_period(run.workdir)
        assert periods[dim] is not None, f"{dim}D: too few tip zero crossings: {crossings}"
        energy = thermo_runs(run.workdir / "log.lammps")[-1]["TotEng"]
        print(f"{dim}D: period {periods[dim]:.5f} s ({100 * (periods[dim] / T_THEORY - 1):+.2f} % "
              f"of theory), energy {100 * (energy[-1] / energy[0] - 1):+.2f} %")
        assert energy.max() / energy[0] - 1.0 < 0.05
        assert energy[-1] / energy[0] > 0.95
    assert periods[3] == pytest.approx(periods[2], rel=0.01)


def test_three_dimensional_bending_needs_the_stronger_artificial_stress(lmp_run, tmp_path):
    """In 3D the plate at H/10 with the virtual-particle clamp goes tensile-unstable at its
    root with Gray's eps = 0.3 (a fifth of its energy gone by a third of a period); with
    eps = 0.5 it keeps its energy.  The failure is asserted so that a change which cures
    (or worsens) it is seen."""
    energies = {}
    for eps in (0.3, 0.5):
        run = type(lmp_run)(tmp_path / f"eps{eps}")
        run.workdir.mkdir()
        run(PLATE, variables={"dim": 3, "resolution": 10, "periods": 0.35, "eps": eps},
            nprocs=2)
        energy = thermo_runs(run.workdir / "log.lammps")[-1]["TotEng"]
        energies[eps] = energy[-1] / energy[0]
        print(f"eps {eps}: energy after 0.35 periods {100 * (energies[eps] - 1):+.1f} %")
    assert energies[0.3] < 0.85
    assert 0.97 < energies[0.5] < 1.03
