#!/usr/bin/env python3
"""Thickness study of the drying mould, driven through LAMMPS's Python module: runs the 2D
section of in.drying at h = 4, 8, 12 mm (one LAMMPS instance per process), then writes a
table (time and water content at first crack, cracks against time, curl) and a plot of each
into doc/.

    /usr/bin/python3 study.py                       # dx = 1 mm, 24 h of drying, ~4 min
    /usr/bin/python3 study.py --dx 0.5e-3 --every 40   # the paper's resolution, ~30 min

Needs the build (build/python holds the lammps module) and Debian's python3-numpy and
python3-matplotlib.
"""

import argparse
import multiprocessing
import os
import pathlib
import sys
import time

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "build" / "python"))
sys.path.insert(0, str(ROOT / "tools"))
from sphsoil.lammps_output import dump_frames, loop_times  # noqa: E402
from sphsoil.pictures import drying_pictures  # noqa: E402

COLUMNS = ("hours mean_w top_w top_shrinkage cracks through_cracks mean_gap gap_spread "
           "debonded_length tip_uplift cracked_fraction held_share").split()


def run_case(job):
    """One thickness in its own LAMMPS instance; returns the drying record and the time."""
    import lammps

    h, args, out = job
    out.mkdir(parents=True, exist_ok=True)
    os.environ.setdefault("LAMMPS_POTENTIALS", str(ROOT / "potentials"))
    variables = {"h": h, "dx": args.dx, "every": args.every, "hours": args.hours,
                 "D": args.diffusivity, "flux": args.flux, "out": out, "dumps": "yes"}
    cmdargs = ["-log", str(out / "log.lammps"), "-screen", "none", "-nocite"]
    for name, value in variables.items():
        cmdargs += ["-var", name, str(value)]
    start = time.time()
    lmp = lammps.lammps(cmdargs=cmdargs)
    lmp.file(str(HERE / "in.drying"))
    lmp.close()
    record = np.loadtxt(out / "drying.dat", ndmin=2)
    return h, {c: record[:, k] for k, c in enumerate(COLUMNS)}, time.time() - start


def first_crack(record):
    cracked = np.nonzero(record["cracks"] > 0)[0]
    return (record["hours"][cracked[0]], record["mean_w"][cracked[0]],
            record["top_w"][cracked[0]]) if len(cracked) else (np.nan, np.nan, np.nan)


def before_the_base_lets_go(record, debonded=0.02):
    """Drying time, cracks and mean gap when the debonded length first exceeds 20 mm: the
    pattern the layer makes while its base holds."""
    let_go = np.nonzero(record["debonded_length"] > debonded)[0]
    k = let_go[0] if len(let_go) else len(record["hours"]) - 1
    return record["hours"][k], int(record["cracks"][k]), record["mean_gap"][k]


def section_pictures(h, out, record, picture):
    """Damage and water content at 3 h, 6 h and the end, from the run's dump."""
    dump = out / "soil.dump"
    if not dump.exists():
        return False
    frames = list(dump_frames(dump))
    chosen = [frames[1], frames[2], frames[-1]]
    # drying.dat has one row every 20 drying steps of the record's 'every' steps
    steps_per_row = record_steps(out)
    hours = [record["hours"][min(len(record["hours"]) - 1, round(f[0] / steps_per_row))]
             for f in chosen]
    drying_pictures(chosen, 2, picture, hours, title=f"h = {h * 1e3:g} mm")
    return True


def record_steps(out):
    """Steps between the rows of drying.dat: the print fix's period in the log."""
    for line in (out / "log.lammps").read_text().splitlines():
        words = line.split()
        if line.startswith("fix             record all print") and words[4].isdigit():
            return int(words[4])
    raise RuntimeError(f"no record fix in {out / 'log.lammps'}")


def write_report(results, args, doc):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    tag = f"dx{args.dx * 1e3:g}mm"
    images = doc / "images"
    images.mkdir(exist_ok=True)
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for h, record, _ in results:
        label = f"h = {h * 1e3:g} mm"
        axes[0].plot(record["hours"], record["mean_w"], label=label)
        axes[0].plot(record["hours"], record["top_w"], "--", color=axes[0].lines[-1].get_color())
        axes[1].step(record["hours"], record["cracks"], where="post", label=label)
        axes[2].plot(record["hours"], record["tip_uplift"] * 1e3, label=label)
    axes[0].set(xlabel="drying time (h)", ylabel="water content (mean; top dashed)")
    axes[1].set(xlabel="drying time (h)", ylabel="cracks")
    axes[2].set(xlabel="drying time (h)", ylabel="tip uplift (mm)")
    for ax in axes:
        ax.legend()
    fig.tight_layout()
    picture = images / f"drying_study_{tag}.png"
    fig.savefig(picture, dpi=110)

    lines = [f"# Drying mould, 2D section, dx = {args.dx * 1e3:g} mm ({tag})", "",
             f"Written by examples/drying/study.py: {args.hours:g} h of drying, D = "
             f"{args.diffusivity:g} m^2/s, evaporation {args.flux:g} kg/m^2/s, "
             f"{args.every} steps per drying step.", "",
             "| h (mm) | first crack (h) | mean w then | top w then | base lets go (h) | "
             "cracks then | mean gap then (mm) | cracks at end | through | mean gap (mm) | "
             "debonded (mm) | tip uplift (mm) | run (s) |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for h, record, seconds in results:
        t, w_mean, w_top = first_crack(record)
        t_go, cracks_go, gap_go = before_the_base_lets_go(record)
        lines.append(f"| {h * 1e3:g} | {t:.2f} | {w_mean:.3f} | {w_top:.3f} | {t_go:.1f} | "
                     f"{cracks_go} | {gap_go * 1e3:.1f} | "
                     f"{int(record['cracks'][-1])} | {int(record['through_cracks'][-1])} | "
                     f"{record['mean_gap'][-1] * 1e3:.1f} | "
                     f"{record['debonded_length'][-1] * 1e3:.0f} | "
                     f"{record['tip_uplift'][-1] * 1e3:.3f} | {seconds:.0f} |")
    lines += ["", f"![cracks against drying time](images/{picture.name})", ""]
    for h, record, _ in results:
        section = images / f"drying_section_h{h * 1e3:g}mm_{tag}.png"
        if section_pictures(h, pathlib.Path(args.out).resolve() / f"h{h * 1e3:g}mm", record,
                            section):
            lines += [f"![damage and water content, h = {h * 1e3:g} mm](images/{section.name})",
                      ""]
    (doc / f"drying_study_{tag}.md").write_text("\n".join(lines))
    print("\n".join(lines))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dx", type=float, default=1e-3)
    parser.add_argument("--every", type=int, default=20)
    parser.add_argument("--hours", type=float, default=24)
    parser.add_argument("--diffusivity", type=float, default=1e-9)
    parser.add_argument("--flux", type=float, default=3.5e-5)
    parser.add_argument("--processes", type=int, default=2)
    parser.add_argument("--out", default="drying_study")
    parser.add_argument("--report", action="store_true",
                        help="write the report from the runs already in --out")
    args = parser.parse_args()

    jobs = [(h, args, pathlib.Path(args.out).resolve() / f"h{h * 1e3:g}mm")
            for h in (0.004, 0.008, 0.012)]
    if args.report:
        results = []
        for h, _, out in jobs:
            record = np.loadtxt(out / "drying.dat", ndmin=2)
            seconds = sum(loop_times(out / "log.lammps"))    # time in the runs
            results.append((h, {c: record[:, k] for k, c in enumerate(COLUMNS)}, seconds))
    else:
        with multiprocessing.Pool(args.processes) as pool:
            results = sorted(pool.map(run_case, jobs), key=lambda r: r[0])
    write_report(results, args, ROOT / "doc")


if __name__ == "__main__":
    main()
