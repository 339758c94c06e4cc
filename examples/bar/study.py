#!/usr/bin/env python3
"""Fracture study of the bar of in.bar: the crack band at three resolutions against its
fracture energy, the paper's brittle rule beside it, and the sensitivity to G_f.  Writes the
tables into doc/fracture_bar.md and the load-elongation curves into doc/images/.

    /usr/bin/python3 study.py                # about 15 minutes on 2 cores
    /usr/bin/python3 study.py --quick        # dx = 1 and 0.5 mm only, G_f 0.1 and 1

Needs the build (build/lmp) and Debian's python3-numpy and python3-matplotlib.
"""

import argparse
import os
import pathlib
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "tools"))
from sphsoil.lammps_output import thermo_runs  # noqa: E402

SECTION = 4    # particles across each side of the bar (in.bar)


def pull(lmp, folder, dx, **variables):
    folder.mkdir(parents=True, exist_ok=True)
    cmd = [lmp, "-in", str(HERE / "in.bar"), "-log", "log.lammps", "-screen", "none",
           "-nocite", "-var", "dx", str(dx), "-var", "out", "."]
    for name, value in variables.items():
        cmd += ["-var", name, str(value)]
    env = dict(os.environ, LAMMPS_POTENTIALS=str(ROOT / "potentials"), OMP_NUM_THREADS="1")
    start = time.time()
    subprocess.run(cmd, cwd=folder, env=env, check=True)
    wall = time.time() - start
    t = thermo_runs(folder / "log.lammps")[0]
    area = (SECTION * dx) ** 2
    kinetic = t["KinEng"] - t["KinEng"][0]
    dissipated = t["v_work"] - t["PotEng"] - kinetic
    sigma, elong = t["v_sigma"], t["v_elong"]
    peak = sigma.argmax()
    falls = {}
    for q in (0.7, 0.5, 0.3):
        after = np.where((np.arange(len(sigma)) > peak) & (sigma < q * sigma[peak]))[0]
        falls[q] = elong[after[0]] if len(after) else np.nan
    return {"dx": dx, "elong": elong, "sigma": sigma, "peak": sigma[peak],
            "dissipated": dissipated[-1] / area, "own_account": t["f_damage[4]"][-1] / area,
            "stored": t["PotEng"][-1] / area,
            "kinetic": np.max(kinetic[5:] / np.maximum(t["v_work"][5:], 1e-30)),
            "cracked": int(t["f_damage[3]"][-1]), "damaged": int(t["f_damage[1]"][-1]),
            "final": sigma[-1], "falls": falls, "wall": wall, **variables}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--jobs", type=int, default=os.cpu_count())
    parser.add_argument("--lmp", default=str(ROOT / "build" / "lmp"))
    parser.add_argument("--out", default=str(HERE / "out"))
    parser.add_argument("--doc", default=str(ROOT / "doc"))
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    doc = pathlib.Path(args.doc)
    (doc / "images").mkdir(parents=True, exist_ok=True)

    resolutions = (1e-3, 0.5e-3) if args.quick else (1e-3, 0.5e-3, 0.25e-3)
    energies = (0.1, 1.0) if args.quick else (0.1, 0.3, 1.0, 3.0, 5.0)
    jobs = []
    for dx in resolutions:
        jobs.append(("band", dx, dict(model="softening", energy=0.1)))
        jobs.append(("brittle", dx, dict(model="brittle", time=0.04)))
    for gf in energies:
        # slower to break for a larger G_f: the opening to full failure grows with it, so the
        # pull is faster (still hundreds of wave transits) and longer
        scale = max(1.0, gf / 0.4)
        jobs.append(("energy", 1e-3, dict(model="softening", energy=gf, speed=1e-3 * scale,
                                           time=0.08 * gf / 0.1 / scale)))
    with ThreadPoolExecutor(args.jobs) as pool:
        futures = [(kind, pool.submit(pull, args.lmp, out / f"{kind}_dx{dx * 1e3:g}mm_"
                                      f"{'_'.join(f'{k}{v:g}' if isinstance(v, float) else f'{k}{v}' for k, v in var.items())}",
                                      dx, **var)) for kind, dx, var in jobs]
        results = [(kind, f.result()) for kind, f in futures]
    band = [r for k, r in results if k == "band"]
    brittle = [r for k, r in results if k == "brittle"]
    sensitivity = [r for k, r in results if k == "energy"]

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 3.8))
    for r in band:
        a1.plot(1e6 * r["elong"], 1e-3 * r["sigma"], label=f"crack band, dx = {r['dx'] * 1e3:g} mm")
    for r in brittle:
        a1.plot(1e6 * r["elong"], 1e-3 * r["sigma"], "--", label=f"brittle, dx = {r['dx'] * 1e3:g} mm")
    a1.set_xlim(0, 100)
    a1.set_xlabel("elongation of the 30 mm bar (um)")
    a1.set_ylabel("stress (kPa)")
    a1.set_title("G_f = 0.1 J/m^2, weak layer 3.9 kPa")
    a1.legend(fontsize=7)
    for r in sensitivity:
        a2.plot(1e6 * r["elong"], 1e-3 * r["sigma"], label=f"G_f = {r['energy']:g} J/m^2")
    a2.set_xscale("log")
    a2.set_xlim(10, None)
    a2.set_xlabel("elongation (um)")
    a2.set_ylabel("stress (kPa)")
    a2.set_title("crack band, dx = 1 mm")
    a2.legend(fontsize=7)
    fig.tight_layout()
    plot = doc / "images" / "bar_load_elongation.png"
    fig.savefig(plot, dpi=110)

    with open(doc / "fracture_bar.md", "w") as f:
        f.write("# The bar pulled apart: tables\n\nWritten by `examples/bar/study.py"
                f"{' --quick' if args.quick else ''}` (2-core machine).  Dissipated = work of "
                "the grips less the strain and kinetic energy, per unit cross-section; "
                "'model' = the crack band's own account (fix sph/damage, value 4); stored = the "
                "strain energy left at the end of the pull; "
                "kinetic / work = the largest ratio during the pull.\n\n")
        f.write("## Crack band (G_f = 0.1 J/m^2) and the brittle rule, three resolutions\n\n"
                "| model | dx (mm) | peak (Pa) | dissipated (J/m^2) | / G_f | model (J/m^2) | "
                "stored (J/m^2) | kinetic / work | elongation at 70 / 50 / 30 % of the peak "
                "(um) | cracked | wall (s) |\n|---|---|---|---|---|---|---|---|---|---|---|\n")
        for r in band + brittle:
            falls = " / ".join(f"{1e6 * r['falls'][q]:.1f}" for q in (0.7, 0.5, 0.3))
            ratio = f"{r['dissipated'] / 0.1:.3f}" if r["model"] == "softening" else "-"
            f.write(f"| {r['model']} | {r['dx'] * 1e3:g} | {r['peak']:.0f} | "
                    f"{r['dissipated']:.4f} | {ratio} | {r['own_account']:.4f} | "
                    f"{r['stored']:.4f} | {r['kinetic']:.3f} | {falls} | {r['cracked']} | "
                    f"{r['wall']:.0f} |\n")
        f.write("\n## Sensitivity to the fracture energy (crack band, dx = 1 mm)\n\n"
                "| G_f (J/m^2) | 2 l_ch (m) | peak (Pa) | dissipated (J/m^2) | / G_f | "
                "stored / G_f | kinetic / work | wall (s) |\n|---|---|---|---|---|---|---|---|\n")
        for r in sensitivity:
            lch = 4.0e6 * r["energy"] / 4.0e3 ** 2
            f.write(f"| {r['energy']:g} | {2 * lch:.3g} | {r['peak']:.0f} | "
                    f"{r['dissipated']:.4f} | {r['dissipated'] / r['energy']:.3f} | "
                    f"{r['stored'] / r['energy']:.3f} | {r['kinetic']:.3f} | {r['wall']:.0f} |\n")
        f.write(f"\n![load-elongation](images/{plot.name})\n")
    print(f"wrote {doc / 'fracture_bar.md'} and {plot}")


if __name__ == "__main__":
    main()
