#!/usr/bin/env python3
"""Accuracy against cost for the oscillating plate: period error and wall time for
dx = H/5, H/10, H/20 (2D and 3D) and for the method's options, written as a table and a chart
into doc/.

    /usr/bin/python3 convergence.py                 # the default set, ~45 minutes on 2 cores
    /usr/bin/python3 convergence.py --quick         # 2D only

Each case runs examples/plate/in.plate (or in.plate_tlsph, the MACHDYN peer) for 2.3
periods; the period comes from the tip's zero crossings (tools/sphsoil/plate.py), the cost
is LAMMPS's loop time.
"""

import argparse
import json
import os
import pathlib
import subprocess
import sys


HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "tools"))
from sphsoil.launch import mpirun  # noqa: E402
from sphsoil.lammps_output import loop_times  # noqa: E402
from sphsoil.plate import theory_period, tip_period  # noqa: E402

DEFAULT = {"correction": "yes", "asform": "mean_free", "clamp": "wall"}
CASES = (
    [dict(DEFAULT, dim=2, resolution=r, label="2D") for r in (5, 10, 20)]
    + [dict(DEFAULT, dim=3, resolution=r, label="3D") for r in (5, 10, 20)]
    + [dict(DEFAULT, dim=2, resolution=r, correction="no", asform="gray",
            label="2D, paper's equations (no gradient correction, Gray's pair factor)")
       for r in (10, 20)]
    + [dict(DEFAULT, dim=2, resolution=r, asform="gray", label="2D, Gray's pair factor")
       for r in (10, 20)]
    + [dict(DEFAULT, dim=2, resolution=r, clamp="rigid", label="2D, rigid clamp")
       for r in (10, 20)]
    + [dict(dim=2, resolution=r, script="in.plate_tlsph", label="2D, MACHDYN smd/tlsph")
       for r in (5, 10)]
)
# long enough for four tip zero crossings (two periods) with a period up to 12 % long
PERIODS = 2.3


def run(case, args, folder):
    folder.mkdir(parents=True, exist_ok=True)
    # in.plate_tlsph is 2D only and reads no dim: LAMMPS would take -var dim silently
    skipped = ("label", "script", "dim") if "script" in case else ("label", "script")
    variables = {k: v for k, v in case.items() if k not in skipped}
    variables["periods"] = PERIODS
    script = HERE / case.get("script", "in.plate")
    cmd = [args.lmp, "-in", str(script), "-log", "log.lammps", "-screen", "none", "-nocite"]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    if args.np > 1:
        cmd = mpirun(args.np) + cmd
    log = folder / "log.lammps"
    if not (args.reuse and log.exists() and "Total wall time" in log.read_text()):
        subprocess.run(cmd, cwd=folder, check=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
    period, crossings = tip_period(folder / "tip.dat")
    if period is None:
        raise RuntimeError(f"{folder}: the tip crossed zero fewer than 3 times")
    return {"period": period, "error": period / theory_period() - 1.0,
            "wall": sum(loop_times(log)), "ranks": args.np, "crossings": crossings}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="2D cases only")
    parser.add_argument("--no-tlsph", action="store_true", help="leave out the smd/tlsph peer")
    parser.add_argument("--reuse", action="store_true",
                        help="keep the results of cases whose runs finished before")
    parser.add_argument("--np", type=int, default=2)
    parser.add_argument("--lmp", default=str(ROOT / "build" / "lmp"))
    parser.add_argument("--out", default=str(HERE / "out" / "convergence"))
    parser.add_argument("--doc", default=str(ROOT / "doc"))
    parser.add_argument("--extra", default="", help="json file of further rows to chart")
    args = parser.parse_args()

    rows = []
    for case in CASES:
        if args.quick and case["dim"] == 3:
            continue
        if args.no_tlsph and "script" in case:
            continue
        name = "_".join(f"{k}{v}" for k, v in case.items() if k not in ("label", "script"))
        name += "_tlsph" if "script" in case else ""
        result = run(case, args, pathlib.Path(args.out) / name)
        rows.append(dict(case, **result))
        print(f"{case['label']}, H/{case['resolution']}: period {result['period']:.5f} s, "
              f"error {100 * result['error']:+.2f} %, {result['wall']:.1f} s", flush=True)
    if args.extra:
        rows += json.load(open(args.extra))

    doc = pathlib.Path(args.doc)
    (doc / "images").mkdir(parents=True, exist_ok=True)
    json.dump(rows, open(doc / "plate_convergence.json", "w"), indent=1)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for label in dict.fromkeys(r["label"] for r in rows):
        sel = [r for r in rows if r["label"] == label]
        ax.loglog([r["wall"] for r in sel], [100 * abs(r["error"]) for r in sel], "o-",
                  label=label)
        for r in sel:
            ax.annotate(f"H/{r['resolution']}", (r["wall"], 100 * abs(r["error"])), fontsize=7,
                        xytext=(3, 3), textcoords="offset points")
    ax.axhline(3.0, color="k", lw=0.8, ls="--")
    ax.set_xlabel(f"wall time (s, {args.np} MPI ranks)")
    ax.set_ylabel("|period error| (%)")
    ax.set_title("Oscillating plate: accuracy against cost")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(doc / "images" / "plate_accuracy_cost.png", dpi=110)

    with open(doc / "plate_convergence.md", "w") as f:
        f.write("| case | dx | period (s) | error | wall time (s) |\n|---|---|---|---|---|\n")
        for r in rows:
            f.write(f"| {r['label']} | H/{r['resolution']} | {r['period']:.5f} | "
                    f"{100 * r['error']:+.2f} % | {r['wall']:.1f} |\n")
    print(f"wrote {doc / 'plate_convergence.md'} and the chart")


if __name__ == "__main__":
    main()
