#!/usr/bin/python3
"""Wave transmission past bodies in a flume: gauges, body motions and the coefficients.

    /usr/bin/python3 docs/plots/plot_transmission.py OUT.png RUN_DIR[:LABEL] [RUN_DIR[:LABEL] ...]

One row per run: the surface elevation at the gauges ahead of the bodies (up*) and behind
them (down*), with the window that cases/macagno_fixed_box/analyse_transmission.py splits
shaded and its K_t, K_R in the title; beside it, when a body moves, each body's heave
(y less its start) and roll. When a run is one fixed box, a last panel draws K_t and K_R of linear potential
theory (linear_box_transmission.py) and Macagno's K_t against kd for that box, and the
runs' coefficients as points.
"""
import json
import math
import os
import sys

import matplotlib
import numpy as np
import yaml

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

REPO = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(REPO, "cases", "macagno_fixed_box"))
sys.path.insert(0, os.path.join(REPO, "cases", "wave_flume"))
import linear_box_transmission  # noqa: E402
from analyse_gauges import read_gauges, wavenumber  # noqa: E402
from analyse_transmission import transmission  # noqa: E402
from plot_bodies import read_rows  # noqa: E402


def plot_run(ax_gauges, ax_motion, directory, label, r):
    names, data = read_gauges(directory)
    t = data[:, 0]
    for j, name in enumerate(names):
        style = "-" if name.startswith("up") else "--"
        ax_gauges.plot(t, data[:, j + 1], style, lw=0.8, label=name)
    ax_gauges.axvspan(*r["window"], color="0.9", zorder=0)
    ax_gauges.set_title(f"{label} (T = {r['T']} s, H = {r['H']} m): K_t = {r['K_t']:.3f}, K_R = {r['K_R']:.3f}, "
                        f"K_t² + K_R² = {r['energy']:.3f}\nshaded: the window analyse_transmission.py splits", fontsize=9)
    ax_gauges.set_xlabel("t (s)")
    ax_gauges.set_ylabel("elevation (m)")
    ax_gauges.legend(fontsize=7, ncol=2)
    if ax_motion is None:
        return
    rows = read_rows(os.path.join(directory, "bodies.csv"))
    roll_axis = ax_motion.twinx()
    for n, body in enumerate(sorted({row["body"] for row in rows})):
        mine = [row for row in rows if row["body"] == body]
        tb = [float(row["time"]) for row in mine]
        y0 = float(mine[0]["y"])
        ax_motion.plot(tb, [float(row["y"]) - y0 for row in mine], color=f"C{n}", label=body)
        roll_axis.plot(tb, [math.degrees(float(row["angle"])) for row in mine], ":", color=f"C{n}")
    ax_motion.set_xlabel("t (s)")
    ax_motion.set_ylabel("heave (m), solid")
    roll_axis.set_ylabel("roll (deg), dotted")
    ax_motion.set_title("bodies: heave from the start (solid), roll (dotted)", fontsize=9)
    ax_motion.legend(fontsize=7, loc="upper left")


def plot_coefficients(ax, boxes):
    """Linear theory and Macagno for the first box's geometry, the runs as points."""
    r0 = boxes[0][1]
    d, B, D = r0["L"] * r0["kd"] / (2 * math.pi), r0["B"], r0["D"]
    periods = np.linspace(0.7, 3.0, 60)
    kd, kt, kr, km = [], [], [], []
    for T in periods:
        k = wavenumber(2 * math.pi / T, d)
        lin = linear_box_transmission.solve(d, B, D, T)
        kd.append(k * d)
        kt.append(lin["K_t"])
        kr.append(lin["K_R"])
        km.append(linear_box_transmission.macagno(k, d, B, D))
    ax.plot(kd, kt, "C0-", label="K_t, linear potential theory")
    ax.plot(kd, kr, "C1-", label="K_R, linear potential theory")
    ax.plot(kd, km, "C0:", label="K_t, Macagno (references.md §7)")
    for label, r in boxes:
        ax.plot(r["kd"], r["K_t"], "C0o")
        ax.plot(r["kd"], r["K_R"], "C1s")
        ax.annotate(f"{label}, T = {r['T']} s", (r["kd"], r["K_t"]), fontsize=7, xytext=(4, 4),
                    textcoords="offset points")
    ax.set_xlabel("kd")
    ax.set_ylabel("coefficient")
    ax.set_title(f"fixed box B = {B} m, draft {D:.3f} m, d = {d:.2f} m: runs as points (K_t ●, K_R ■)", fontsize=9)
    ax.set_ylim(0, 1.05)
    ax.legend(fontsize=7)


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    out, runs = argv[0], argv[1:]
    results = []
    for run in runs:
        directory, _, label = run.partition(":")
        label = label or os.path.basename(directory.rstrip("/"))
        status = json.load(open(os.path.join(directory, "summary.json")))["status"]
        if status != "ok":
            sys.exit(f"plot_transmission: {directory} ended with status '{status}'")
        results.append((directory, label, transmission(directory)))
    boxes, moving = [], []
    for directory, label, r in results:
        bodies = yaml.safe_load(open(os.path.join(directory, "case.yaml"))).get("bodies", [])
        moving.append(any(b.get("model", "rigid") != "fixed" for b in bodies))
        if "B" in r and bodies[0].get("model") == "fixed":
            boxes.append((label, r))
    rows = len(results) + (1 if boxes else 0)
    fig = plt.figure(figsize=(14, 3.6 * rows))
    grid = fig.add_gridspec(rows, 2)
    for row, ((directory, label, r), moves) in enumerate(zip(results, moving)):
        if moves:  # the gauges on the left, the bodies' motions on the right
            plot_run(fig.add_subplot(grid[row, 0]), fig.add_subplot(grid[row, 1]), directory, label, r)
        else:  # fixed bodies: the gauges across the row
            plot_run(fig.add_subplot(grid[row, :]), None, directory, label, r)
    if boxes:
        plot_coefficients(fig.add_subplot(grid[rows - 1, 0]), boxes)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1:])
