#!/usr/bin/env python3
"""The two forms of Gray's artificial stress (gray, mean_free) in 3D: the plate in bending at
H/10 and H/20 (energy kept and period over two periods), and the traction each form carries
across a cracked layer with and without cracks that cut pairs.  Writes doc/plate_asform.md.

    /usr/bin/python3 artificial_stress.py             # H/10 and H/20, about 40 minutes
    /usr/bin/python3 artificial_stress.py --quick     # H/10 only, about 2 minutes

Needs the build (build/lmp, build/python) and Debian's python3-numpy.
"""

import argparse
import os
import pathlib
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "tools"))
from sphsoil.lammps_output import loop_times, thermo_runs  # noqa: E402
from sphsoil.plate import theory_period, tip_period  # noqa: E402

FORMS = ("gray", "mean_free")


def plate(lmp, folder, resolution, form, eps):
    folder.mkdir(parents=True, exist_ok=True)
    cmd = [lmp, "-in", str(HERE / "in.plate"), "-log", "log.lammps", "-screen", "none",
           "-nocite", "-var", "dim", "3", "-var", "width", "2", "-var", "resolution",
           str(resolution), "-var", "eps", str(eps), "-var", "asform", form, "-var", "periods",
           "2.05"]
    subprocess.run(cmd, cwd=folder, check=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
    period, _ = tip_period(folder / "tip.dat")
    thermo = thermo_runs(folder / "log.lammps")[0]
    energy = thermo["TotEng"]
    return {"resolution": resolution, "form": form, "eps": eps,
            "period_error": period / theory_period() - 1.0 if period else float("nan"),
            "energy_kept": energy[-1] / energy[0], "energy_low": energy.min() / energy[0],
            "energy_high": energy.max() / energy[0],
            "wall": sum(loop_times(folder / "log.lammps"))}


CRACKED_BLOCK = """
units si
atom_style sph/solid
atom_modify map array
comm_modify vel yes
boundary s p p
lattice sc 0.001 origin 0.5 0.5 0.5
region box block 0 20 0 6 0 6
create_box 1 box
create_atoms 1 box
set group all mass {mass}
set group all sph/rho 1330
pair_style sph/solid 0.001 artificial_stress 0.3 4 {form}
pair_coeff * * 4e6 0.2 1330 4000 0.1
neighbor 0.0003 bin
fix integrate all sph/solid
fix damage all sph/damage cut {cut}
"""


def traction(form, cut, cracked):
    from lammps import lammps
    lmp = lammps(cmdargs=["-screen", "none", "-log", "none", "-nocite"])
    lmp.commands_string(CRACKED_BLOCK.format(form=form, cut=cut, mass=1330e-9))
    n = lmp.extract_global("nlocal")
    stress = lmp.numpy.extract_atom("smd_stress", nelem=n, dim=6)
    damage = lmp.numpy.extract_atom("damage", nelem=n)
    x = lmp.numpy.extract_atom("x", nelem=n, dim=3)
    stress[:, 0] = 4000.0
    if cracked:
        damage[np.abs(x[:, 0] - 0.0105) < 1e-6] = 1.0
    lmp.command("run 0")
    f = lmp.numpy.extract_atom("f", nelem=n, dim=3)
    value = -f[x[:, 0] > 0.010, 0].sum() / 36e-6
    lmp.close()
    return value


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--jobs", type=int, default=os.cpu_count())
    parser.add_argument("--lmp", default=str(ROOT / "build" / "lmp"))
    parser.add_argument("--out", default=str(HERE / "out" / "asform"))
    parser.add_argument("--doc", default=str(ROOT / "doc"))
    args = parser.parse_args()
    sys.path.insert(0, str(pathlib.Path(args.lmp).parent / "python"))

    cases = [(r, form, 0.3) for r in ((10,) if args.quick else (10, 20)) for form in FORMS]
    cases += [(10, "mean_free", 0.5)]
    out = pathlib.Path(args.out)
    with ThreadPoolExecutor(args.jobs) as pool:
        futures = [pool.submit(plate, args.lmp, out / f"H{r}_{form}_eps{eps:g}", r, form, eps)
                   for r, form, eps in cases]
        rows = [f.result() for f in futures]

    tractions = {(form, cut): traction(form, cut, True) / traction(form, cut, False)
                 for form in FORMS for cut in ("yes", "no")}

    with open(pathlib.Path(args.doc) / "plate_asform.md", "w") as f:
        f.write("# The artificial stress's two forms in 3D\n\nWritten by "
                f"`examples/plate/artificial_stress.py{' --quick' if args.quick else ''}`: "
                "the 3D plate periodic across a width of two particles, wall clamp, V_f = 0.01, "
                "2.05 periods (one process per run, two runs at a time on the 2-core machine).\n\n"
                "| dx | form | eps | period error | energy at the end | lowest | highest | "
                "wall (s) |\n|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            f.write(f"| H/{r['resolution']} | {r['form']} | {r['eps']:g} | "
                    f"{100 * r['period_error']:+.2f} % | {100 * r['energy_kept']:.1f} % | "
                    f"{100 * r['energy_low']:.1f} % | {100 * r['energy_high']:.1f} % | "
                    f"{r['wall']:.0f} |\n")
        f.write("\nTraction a fully cracked layer passes on, as a share of the intact one "
                "(a block in uniform tension 4 kPa, artificial stress 0.3 4):\n\n"
                "| form | cracks cut pairs | no cut |\n|---|---|---|\n")
        for form in FORMS:
            f.write(f"| {form} | {tractions[(form, 'yes')]:.2e} | {tractions[(form, 'no')]:.3f} |\n")
    for r in rows:
        print(r)
    print(tractions)


if __name__ == "__main__":
    main()
