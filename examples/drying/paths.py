#!/usr/bin/env python3
"""Pictures of the crack paths and of where the soil dries, from the dumps of in.drying runs.

    python3 paths.py picture.png LABEL:FOLDER:DX [LABEL:FOLDER:DX ...] [--from X0 --to X1]

For each run, the last frame of FOLDER/soil.dump over the stretch X0 < x < X1 (metres) in two
strips: the share of its strength each particle has lost (compute sph/cracks' per-atom vector,
1 on an open crack, the same measure at every dx) and its free-surface area over dx (fix
sph/moisture's surface field: about 0.9 on the outer row of a flat face and 0.1 on the next,
1 over both; the top, crack faces and damaged zones).  2D runs only (a 3D dump is a block,
not a section).  Needs the dump columns c_cracks and d_area (in.drying writes both) and
python3-matplotlib.
"""

import argparse
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt    # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
from sphsoil.lammps_output import last_frame    # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("picture")
    parser.add_argument("runs", nargs="+", help="LABEL:FOLDER:DX")
    parser.add_argument("--from", dest="start", type=float, default=0.03)
    parser.add_argument("--to", dest="end", type=float, default=0.07)
    args = parser.parse_args()

    runs = []
    for run in args.runs:
        try:
            label, folder, dx = run.rsplit(":", 2)
            runs.append((label, Path(folder), float(dx)))
        except ValueError:
            sys.exit(f"paths.py: {run} is not LABEL:FOLDER:DX")

    fig, axes = plt.subplots(len(runs), 2, figsize=(14, 1.6 * len(runs) + 0.6), squeeze=False)
    for (label, folder, dx), row in zip(runs, axes):
        try:
            _, _, atoms = last_frame(folder / "soil.dump")
        except (OSError, ValueError) as problem:
            sys.exit(f"paths.py: {problem}")
        for name in ("c_cracks", "d_area"):
            if name not in atoms:
                sys.exit(f"paths.py: {folder}/soil.dump has no column {name}")
        if "z" in atoms and atoms["z"].max() - atoms["z"].min() > 0.5 * dx:
            sys.exit(f"paths.py: {folder}/soil.dump is a 3D run; it draws 2D sections only")
        x, y = atoms["x"], atoms["y"]
        inside = (x > args.start) & (x < args.end)
        # a square marker one spacing wide: each strip is about 6 inches of 72 points
        size = (dx * 6.0 * 72.0 / (args.end - args.start)) ** 2
        fields = ((atoms["c_cracks"], "share of strength lost", "viridis"),
                  (atoms["d_area"] / dx, "free surface / dx", "magma"))
        for ax, (values, title, colours) in zip(row, fields):
            shown = ax.scatter(x[inside] * 1e3, y[inside] * 1e3, c=values[inside], s=size,
                               marker="s", cmap=colours, vmin=0.0, vmax=1.0, linewidths=0)
            ax.set_aspect("equal")
            ax.set_title(f"{label}: {title}", fontsize=9)
            ax.tick_params(labelsize=7)
            fig.colorbar(shown, ax=ax, fraction=0.02, pad=0.01)
    for ax in axes[-1]:
        ax.set_xlabel("x (mm)", fontsize=8)
    fig.savefig(args.picture, dpi=110, bbox_inches="tight")


if __name__ == "__main__":
    main()
