"""Pictures of a drying layer from its dump frames: the top surface (3D) or the section (2D)
coloured by damage, and the side view with its curled tips."""

import numpy as np


def layer_pictures(frames, dim, output, title=""):
    """One row per frame (start, middle, end of the run): damage on the top surface in 3D
    (x-y) or on the section in 2D (x-y with y up), and in 3D also the side view (x-z)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    chosen = [frames[0], frames[len(frames) // 2], frames[-1]]
    columns = 2 if dim == 3 else 1
    fig, axes = plt.subplots(len(chosen), columns, figsize=(7 * columns, 1.7 * len(chosen)),
                             squeeze=False)
    for row, (step, _, d) in enumerate(chosen):
        damage = d["c_props[1]"]
        if dim == 3:
            top = d["c_props[7]"] >= d["c_props[7]"].max() - 1e-9
            ax = axes[row][0]
            ax.scatter(1e3 * d["x"][top], 1e3 * d["y"][top], c=damage[top], s=2, cmap="coolwarm",
                       vmin=0, vmax=1)
            ax.set_title(f"top surface, step {step}", fontsize=8)
            side = axes[row][1]
            order = np.argsort(-d["y"])    # nearest the viewer last
            side.scatter(1e3 * d["x"][order], 1e3 * d["z"][order], c=damage[order], s=2,
                         cmap="coolwarm", vmin=0, vmax=1)
            side.set_title(f"side view (tips curl up), step {step}", fontsize=8)
            side.set_aspect("equal")
        else:
            ax = axes[row][0]
            ax.scatter(1e3 * d["x"], 1e3 * d["y"], c=damage, s=2, cmap="coolwarm", vmin=0, vmax=1)
            ax.set_title(f"section, step {step}", fontsize=8)
        ax.set_aspect("equal")
        for a in axes[row]:
            a.tick_params(labelsize=7)
    fig.suptitle(f"{title} (red: damaged; mm)", fontsize=9)
    fig.tight_layout()
    fig.savefig(output, dpi=110)
    plt.close(fig)


def drying_pictures(frames, dim, output, hours, title=""):
    """Frames of a drying layer (examples/drying/in.drying dumps): one row per frame, damage
    and water content side by side, on the section in 2D (x and up) and on the top surface in
    3D (x-y, the particles of the top row by reference position, c_props[5])."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(frames), 2, figsize=(13, 0.9 * len(frames) + 0.5),
                             squeeze=False)
    for row, ((_, _, d), when) in enumerate(zip(frames, hours)):
        if dim == 3:
            shown = d["c_props[5]"] >= d["c_props[5]"].max() - 1e-9
            across = d["y"][shown]
        else:
            shown = np.ones(len(d["x"]), dtype=bool)
            across = d["y"]
        for col, (field, label, cmap, top) in enumerate(
                [("c_props[1]", "damage", "coolwarm", 1.0), ("d_w", "water content", "viridis", None)]):
            ax = axes[row][col]
            values = d[field][shown]
            ax.scatter(1e3 * d["x"][shown], 1e3 * across, c=values, s=3, cmap=cmap, vmin=0,
                       vmax=top if top else max(values.max(), 1e-12))
            ax.set_title(f"{label}, {when:.1f} h" + (" (top surface)" if dim == 3 else ""),
                         fontsize=8)
            ax.set_aspect("equal")
            ax.tick_params(labelsize=7)
    fig.suptitle(f"{title} (mm)", fontsize=9)
    fig.tight_layout()
    fig.savefig(output, dpi=110)
    plt.close(fig)
