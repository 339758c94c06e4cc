#!/usr/bin/env python3
"""Thickness, resolution and rate study of the desiccation mould: runs h = 4, 8, 12 mm (3D or
the 2D section) at one or more particle spacings and ramps, then writes into doc/ a table and
a plot of crack count and spacing against h for each spacing and ramp, with the crack
pictures, and with more than one spacing or ramp a table of the same measures and the
cracks' positions against dx and ramp: a count is a result once it holds between the two
finest spacings and the two slowest ramps.

    /usr/bin/python3 study.py --dim 3 --dx 1e-3 --np 2          # coarse 3D, ~15 min
    /usr/bin/python3 study.py --dim 2 --dx 0.5e-3               # 2D section, ~20 min
    /usr/bin/python3 study.py --dim 3 --dx 0.5e-3 --np 2        # the paper's resolution, hours
    /usr/bin/python3 study.py --dim 2 --h 0.008 --dx 1e-3 0.5e-3 0.25e-3 --jobs 2
                                                   # resolution study, ~1 h on 2 cores
    /usr/bin/python3 study.py --dim 2 --h 0.004 --dx 0.5e-3 0.25e-3 --ramp 0.05 0.2 \
        --set tau=1000 weibull=10 --jobs 2        # dx and rate on a strength field, ~20 min
    (times under the examples' default drying, doc/desiccation.md; --set control=0.005
    law=hold hourglass=0 tau=0 for the faster drying of earlier versions)

Needs the build (build/lmp) and Debian's python3-numpy and python3-matplotlib.
"""

import argparse
import os
import pathlib
import re
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "tools"))
from sphsoil.launch import mpirun  # noqa: E402
from sphsoil.lammps_output import dump_frames, last_crack_positions, loop_times  # noqa: E402
from sphsoil.pictures import layer_pictures  # noqa: E402


def run_case(lmp, args, h, dx, ramp, folder):
    folder.mkdir(parents=True, exist_ok=True)
    script = HERE / ("in.desiccation" if args.dim == 3 else "in.desiccation2d")
    cmd = [lmp, "-in", str(script), "-log", "log.lammps", "-screen", "none", "-nocite",
           "-var", "h", str(h), "-var", "dx", str(dx), "-var", "rule", args.rule,
           "-var", "ramp", str(ramp), "-var", "settle", str(args.settle)]
    for setting in args.set:
        name, value = setting.split("=", 1)
        cmd += ["-var", name, value]
    if args.np > 1:
        cmd = mpirun(args.np) + cmd
    env = dict(os.environ, LAMMPS_POTENTIALS=str(ROOT / "potentials"), OMP_NUM_THREADS="1")
    start = time.time()
    subprocess.run(cmd, cwd=folder, env=env, check=True)
    wall = time.time() - start
    last = np.loadtxt(folder / "cracks.dat")[-1]
    log = (folder / "log.lammps").read_text()
    natoms = next(int(l.split()[1]) for l in log.splitlines()
                  if l.startswith("Created") and "atoms" in l)
    # the interface's shear strength as the run set it (none: a bonded base)
    interface = re.search(r"^\s*fix\s+base base sph/wall .*shear_strength ([-+.\deE]+)\s*$", log,
                          re.M)
    positions = last_crack_positions(folder / "crack_positions.dat")[:, 0]
    return {"h": h, "dx": dx, "ramp": ramp, "positions": np.sort(positions),
            "cracks": int(last[2]), "spacing": last[3], "damaged": last[4],
            "uplift": last[5], "through": int(last[6]), "mean_gap": last[7], "spread": last[8],
            "debonded": last[9], "base_cracked": last[11], "lifted": last[12],
            "lane_cracks": last[13], "lane_spacing": last[14], "lane_through": last[15],
            "lane_mean_gap": last[16], "lane_spread": last[17], "pieces": int(last[18]),
            "shortest_piece": last[19], "wall": wall,
            "loop": sum(loop_times(folder / "log.lammps")),
            "soil_particles": natoms, "tau": float(interface.group(1)) if interface else 0.0}


def tensile_strength(material="mining_waste"):
    """sigma_t (Pa) of the examples' soil, from the material file they read."""
    for line in open(ROOT / "potentials" / "mining_waste.sphsoil"):
        words = line.split()
        if words and words[0] == material:
            return float(words[4])
    raise ValueError(f"no material {material} in potentials/mining_waste.sphsoil")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dim", type=int, default=3, choices=[2, 3])
    parser.add_argument("--dx", type=float, nargs="+", default=[1e-3])
    parser.add_argument("--h", type=float, nargs="+", default=[0.004, 0.008, 0.012])
    parser.add_argument("--rule", default="paper")
    parser.add_argument("--ramp", type=float, nargs="+", default=[0.05])
    parser.add_argument("--settle", type=float, default=0.01)
    parser.add_argument("--np", type=int, default=1)
    parser.add_argument("--jobs", type=int, default=1, help="cases run at once, each on --np ranks")
    parser.add_argument("--set", nargs="*", default=[], metavar="NAME=VALUE",
                        help="further -var settings of the input (model=brittle, energy=0.05, ...)")
    parser.add_argument("--lmp", default=str(ROOT / "build" / "lmp"))
    parser.add_argument("--out", default=str(HERE / "out"))
    parser.add_argument("--doc", default=str(ROOT / "doc"))
    args = parser.parse_args()

    doc = pathlib.Path(args.doc)
    (doc / "images").mkdir(parents=True, exist_ok=True)
    sets = "".join(f"_{setting.replace('=', '')}" for setting in args.set)
    # the ramp is named in the tags only when the study has several (earlier tables' names)
    def tag(dx, ramp):
        rate = f"_ramp{ramp:g}s" if len(args.ramp) > 1 else ""
        return f"{args.dim}d_dx{dx * 1e3:g}mm_{args.rule}{rate}{sets}"

    def case(h, dx, ramp):
        folder = pathlib.Path(args.out) / tag(dx, ramp) / f"h{h * 1e3:g}mm"
        print(f"running h = {h * 1e3:g} mm, dx = {dx * 1e3:g} mm, ramp {ramp:g} s in {folder} ...",
              flush=True)
        result = run_case(args.lmp, args, h, dx, ramp, folder)
        frames = list(dump_frames(folder / "soil.dump"))
        layer_pictures(frames, args.dim,
                       doc / "images" / f"cracks_{tag(dx, ramp)}_h{h * 1e3:g}mm.png",
                       title=f"{args.dim}D, h = {h * 1e3:g} mm, dx = {dx * 1e3:g} mm, "
                             f"ramp {ramp:g} s")
        print(f"  {result}", flush=True)
        return result

    # the finest spacings and slowest ramps first: they take longest
    cases = [(h, dx, ramp) for dx in sorted(args.dx) for ramp in sorted(args.ramp, reverse=True)
             for h in args.h]
    with ThreadPoolExecutor(args.jobs) as pool:
        results = dict(zip(cases, pool.map(lambda c: case(*c), cases)))
    # a thickness table needs thicknesses: one h at several dx or ramps is a convergence study
    if len(args.h) > 1 or (len(args.dx) == 1 and len(args.ramp) == 1):
        for dx in args.dx:
            for ramp in args.ramp:
                write_thickness_table(args, dx, ramp, tag(dx, ramp),
                                      [results[(h, dx, ramp)] for h in args.h], doc)
    if len(args.dx) > 1 or len(args.ramp) > 1:
        write_convergence_table(args, sets, results, doc)


def write_thickness_table(args, dx, ramp, tag, rows, doc):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    hs = np.array([r["h"] for r in rows]) * 1e3
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 3.5))
    a1.plot(hs, [r["cracks"] for r in rows], "o-", label="cracks")
    a1.plot(hs, [r["pieces"] for r in rows], "s--", label="pieces")
    a1.set_xlabel("layer thickness h (mm)")
    length = float(dict(setting.split("=", 1) for setting in args.set).get("length", 0.1))
    a1.set_ylabel(f"along the {length:g} m mould")
    a1.legend(fontsize=8)
    # the length over the pieces, which the slip bound speaks of (cracks that cut nothing,
    # partial or unlinked, do not shorten a piece)
    a2.plot(hs, [1e3 * length / r["pieces"] if r["pieces"] else np.nan for r in rows], "o-",
            label="SPH: length / pieces")
    # saturated spacing of bonded layers (doc/references.md section 7)
    a2.fill_between(hs, 0.8 * hs, 1.2 * hs, alpha=0.2,
                    label="saturated (layered rock): 0.8 to 1.2 h")
    taus = {r["tau"] for r in rows}
    if len(taus) == 1 and min(taus) > 0:
        # a slipping base: a piece longer than 2 h sigma_t / tau cracks again, so the pieces
        # lie between half that and that
        slip = 2 * hs * tensile_strength() / taus.pop()
        a2.fill_between(hs, slip / 2, slip, alpha=0.2,
                        label=f"slip bound on {rows[0]['tau']:g} Pa: l_c / 2 to l_c")
    a2.set_xlabel("layer thickness h (mm)")
    a2.set_ylabel("mean piece length (mm)")
    a2.legend(fontsize=8)
    fig.suptitle(f"{args.dim}D, dx = {dx * 1e3:g} mm, ramp {ramp:g} s, shrinkage rule {args.rule}")
    fig.tight_layout()
    plot = doc / "images" / f"trend_{tag}.png"
    fig.savefig(plot, dpi=110)
    plt.close(fig)

    table = doc / f"desiccation_{tag}.md"
    with open(table, "w") as f:
        f.write(f"# Mould study: {args.dim}D, dx = {dx * 1e3:g} mm, rule {args.rule}\n\n")
        f.write(f"Written by `examples/desiccation/study.py --dim {args.dim} --dx {dx:g} "
                f"--rule {args.rule} --ramp {ramp:g} --settle {args.settle:g} --np {args.np}"
                + (f" --set {' '.join(args.set)}" if args.set else "") + "`.\n"
                "Measures of `compute sph/cracks` (see doc/compute_sph_cracks.rst) at the end of "
                "the run, 5 % shrinkage.\n\n")
        f.write("| h (mm) | particles | cracks | through | mean gap (mm) | gap spread (mm) | "
                "spacing (mm) | spacing / h | cracks per lane | mean gap along lanes (mm) | pieces | "
                "shortest piece (mm) | cracked fraction | tip uplift (mm) | debonded (mm) | "
                "wall time (s) |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            f.write(f"| {r['h'] * 1e3:g} | {r['soil_particles']} | {r['cracks']} | "
                    f"{r['through']} | {r['mean_gap'] * 1e3:.2f} | {r['spread'] * 1e3:.2f} | "
                    f"{r['spacing'] * 1e3:.2f} | {r['spacing'] / r['h']:.2f} | "
                    f"{r['lane_cracks']:.2f} | {r['lane_mean_gap'] * 1e3:.2f} | {r['pieces']} | "
                    f"{r['shortest_piece'] * 1e3:.1f} | "
                    f"{r['damaged']:.3f} | {r['uplift'] * 1e3:.3f} | {r['debonded'] * 1e3:.1f} | "
                    f"{r['wall']:.0f} |\n")
        f.write(f"\n![trend](images/{plot.name})\n\n")
        for r in rows:
            f.write(f"![h = {r['h'] * 1e3:g} mm](images/cracks_{tag}_h{r['h'] * 1e3:g}mm.png)\n\n")
    print(f"wrote {table} and {plot}")


def write_convergence_table(args, sets, results, doc):
    """the measures and the cracks' positions against dx and ramp for each h, and how far the
    two finest spacings (at the slowest ramp) and the two slowest ramps (at the finest
    spacing) differ: in count, in mean gap, and in the largest shift of a crack where the
    counts agree (the convergence the study is for)"""
    rate = "_ramps" if len(args.ramp) > 1 else ""
    table = doc / f"desiccation_{args.dim}d_resolution_{args.rule}{rate}{sets}.md"
    spacings = sorted(args.dx, reverse=True)
    ramps = sorted(args.ramp)
    with open(table, "w") as f:
        f.write(f"# Mould study: {args.dim}D, resolution and rate, rule {args.rule}\n\n")
        f.write(f"Written by `examples/desiccation/study.py --dim {args.dim} --h "
                f"{' '.join(f'{h:g}' for h in args.h)} --dx {' '.join(f'{dx:g}' for dx in spacings)} "
                f"--rule {args.rule} --ramp {' '.join(f'{r:g}' for r in ramps)} "
                f"--settle {args.settle:g} --np {args.np}"
                + (f" --set {' '.join(args.set)}" if args.set else "") + "`.\n"
                "Measures of `compute sph/cracks` at the end of the run, 5 % shrinkage.\n\n")
        f.write("| h (mm) | dx (mm) | ramp (s) | particles | cracks | through | cracks at (mm) | "
                "mean gap (mm) | gap spread (mm) | cracks per lane | mean gap along lanes (mm) | "
                "pieces | debonded (mm) | cracked fraction | wall time (s) |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n")
        for h in args.h:
            for dx in spacings:
                for ramp in ramps:
                    r = results[(h, dx, ramp)]
                    where = ", ".join(f"{1e3 * x:.1f}" for x in r["positions"]) or "-"
                    f.write(f"| {h * 1e3:g} | {dx * 1e3:g} | {ramp:g} | {r['soil_particles']} | "
                            f"{r['cracks']} | {r['through']} | {where} | "
                            f"{r['mean_gap'] * 1e3:.2f} | {r['spread'] * 1e3:.2f} | "
                            f"{r['lane_cracks']:.2f} | {r['lane_mean_gap'] * 1e3:.2f} | "
                            f"{r['pieces']} | {r['debonded'] * 1e3:.1f} | {r['damaged']:.3f} | "
                            f"{r['wall']:.0f} |\n")
        pairs = []
        if len(spacings) > 1:
            pairs.append((f"The two finest spacings, dx {spacings[-2] * 1e3:g} and "
                          f"{spacings[-1] * 1e3:g} mm, at the slowest ramp, {ramps[-1]:g} s",
                          [(dx, ramps[-1]) for dx in spacings[-2:]]))
        if len(ramps) > 1:
            pairs.append((f"The two slowest ramps, {ramps[-2]:g} and {ramps[-1]:g} s, at the "
                          f"finest spacing, dx {spacings[-1] * 1e3:g} mm",
                          [(spacings[-1], ramp) for ramp in ramps[-2:]]))
        for title, (first, second) in pairs:
            f.write(f"\n{title}:\n\n")
            for h in args.h:
                a, b = results[(h, *first)], results[(h, *second)]
                line = f"- h = {h * 1e3:g} mm: {a['cracks']} and {b['cracks']} cracks"
                if b["mean_gap"] > 0:
                    change = abs(a["mean_gap"] - b["mean_gap"]) / b["mean_gap"]
                    line += (f", mean gap {a['mean_gap'] * 1e3:.2f} and {b['mean_gap'] * 1e3:.2f} mm "
                             f"({100 * change:.0f} %)")
                if len(a["positions"]) == len(b["positions"]) and len(a["positions"]):
                    shift = np.max(np.abs(a["positions"] - b["positions"]))
                    line += f", the largest shift of a crack {1e3 * shift:.2f} mm"
                line += f"; along lanes {a['lane_cracks']:.2f} and {b['lane_cracks']:.2f} cracks"
                if b["lane_mean_gap"] > 0:
                    change = abs(a["lane_mean_gap"] - b["lane_mean_gap"]) / b["lane_mean_gap"]
                    line += (f", mean gap {a['lane_mean_gap'] * 1e3:.2f} and "
                             f"{b['lane_mean_gap'] * 1e3:.2f} mm ({100 * change:.0f} %)")
                line += f"; {a['pieces']} and {b['pieces']} pieces"
                f.write(line + "\n")
    print(f"wrote {table}")


if __name__ == "__main__":
    main()
