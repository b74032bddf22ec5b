#!/usr/bin/env python3
"""Figures of a formation run (upwash-lab formation): the formation where the ESCs end, in plan
view (x-y) and front view (y-z), with each aircraft's two trailing wake lines; and each
follower's offset over time.

The wake model is a continuous horseshoe sheet (eqs. (1), (2), (3)); its lines are drawn where that
sheet's vorticity is centred for an elliptic loading, y = +-pi b / 8 about each aircraft's centre
line, trailing along the flight direction (world -x) at the aircraft's height. Hollow markers: the
joint optimum (upwash-lab formation's find_joint_optimum).

usage: plot_formation.py DIR  -> DIR/formation.png, DIR/offsets.png
"""
import csv
import json
import math
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main(run_dir):
    with open(f"{run_dir}/formation.json") as f:
        form = json.load(f)
    b = form["span_m"]
    tip = math.pi / 8  # [spans]
    aircraft = [(l["id"], l["end_world_m"], None) for l in form["leaders"]]
    aircraft += [(f["id"], f["end_world_m"], f["joint_world_m"]) for f in form["followers"]]
    ref = aircraft[0][1]
    xs = [(p[0] - ref[0]) / b for _, p, _ in aircraft]
    x_tail = min(xs) - 2.0

    fig, (ax_plan, ax_front) = plt.subplots(1, 2, figsize=(13, 5.5), constrained_layout=True)
    for k, (name, p, joint) in enumerate(aircraft):
        x, y, z = ((p[0] - ref[0]) / b, (p[1] - ref[1]) / b, (p[2] - ref[2]) / b)
        colour = f"C{k % 10}"
        for side in (-1, 1):
            ax_plan.plot([x, x_tail], [y + side * tip] * 2, color=colour, lw=0.8, alpha=0.6)
            ax_front.plot(y + side * tip, z, "o", color=colour, ms=3)
        ax_plan.plot([x, x], [y - 0.5, y + 0.5], color=colour, lw=3)
        ax_plan.annotate(name, (x, y + 0.55), fontsize=7, ha="center")
        ax_front.plot([y - 0.5, y + 0.5], [z, z], color=colour, lw=3, label=name)
        if joint:
            jx, jy, jz = ((joint[0] - ref[0]) / b, (joint[1] - ref[1]) / b, (joint[2] - ref[2]) / b)
            ax_plan.plot(jx, jy, "o", mfc="none", mec=colour, ms=7)
            ax_front.plot(jy, jz, "o", mfc="none", mec=colour, ms=7)
    ax_plan.set_xlabel("x [spans] (flight direction ->)")
    ax_plan.set_ylabel("y [spans] (left)")
    ax_plan.set_title(f"{form['scenario']}: plan view at the end, wake lines at +-pi b/8")
    ax_plan.set_aspect("equal", adjustable="datalim")
    ax_front.set_xlabel("y [spans] (left), world frame")
    ax_front.set_ylabel("z [spans] (up)")
    ax_front.set_title("front view (dots: wake lines; hollow: joint optimum)")
    zs = [(p[2] - ref[2]) / b for _, p, _ in aircraft]
    ax_front.set_ylim(min(zs) - 0.3, max(zs) + 0.3)  # world z: the optima sit near the wake's height
    ax_front.legend(fontsize=7, ncol=2)
    fig.savefig(f"{run_dir}/formation.png", dpi=110)

    series = defaultdict(lambda: ([], [], []))
    with open(f"{run_dir}/offsets.csv") as f:
        for row in csv.DictReader(f):
            t, y, z = series[row["id"]]
            t.append(float(row["t"]))
            y.append(float(row["y_b"]))
            z.append(float(row["z_b"]))
    fig, (ax_y, ax_z) = plt.subplots(2, 1, figsize=(10, 7), sharex=True, constrained_layout=True)
    for k, f in enumerate(form["followers"]):
        t, y, z = series[f["id"]]
        colour = f"C{k % 10}"
        label = f"{f['id']} (depth {f['depth']})"
        ax_y.plot(t, y, color=colour, lw=0.9, label=label)
        ax_z.plot(t, z, color=colour, lw=0.9)
        ax_y.axhline(f["own_optimum_b"][0], color=colour, ls=":", lw=0.8)
        ax_z.axhline(f["own_optimum_b"][1], color=colour, ls=":", lw=0.8)
    ax_y.set_ylabel("y offset from the aircraft followed [spans]")
    ax_z.set_ylabel("z offset [spans]")
    ax_z.set_xlabel("time [s]")
    ax_y.set_title(f"{form['scenario']}: each follower's offset (dotted: its own optimum at the end)")
    ax_y.legend(fontsize=7, ncol=2)
    fig.savefig(f"{run_dir}/offsets.png", dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
