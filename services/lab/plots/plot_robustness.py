#!/usr/bin/env python3
"""Figures of upwash-lab robustness --out DIR: the success rate of each controller against the noise
level (and under the 1 rad/s autopilot and the turn), and example centre trajectories.

usage: plot_robustness.py DIR  -> DIR/robustness_success.png, DIR/robustness_paths.png
"""
import csv
import json
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main(out_dir):
    with open(f"{out_dir}/robustness.json") as f:
        summary = json.load(f)
    conditions = {c["name"]: c for c in summary["conditions"]}
    cells = {(c["controller"], c["condition"]): c for c in summary["cells"]}
    controllers = summary["controllers"]
    colours = dict(zip(controllers, ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple"]))

    fig, ax = plt.subplots(figsize=(8, 4.8), constrained_layout=True)
    for ctl in controllers:
        # The noise ladder: second-order 2 rad/s autopilot and the meander.
        ladder = sorted((c["noise_fraction"], name) for name, c in conditions.items()
                        if c["autopilot"] == "second-order" and c["autopilot_rps"] == 2.0 and c["leader"] == "meander")
        xs = [100 * n for n, name in ladder if (ctl, name) in cells]
        ys = [100 * cells[(ctl, name)]["success_rate"] for n, name in ladder if (ctl, name) in cells]
        ax.plot(xs, ys, "o-", color=colours[ctl], label=f"{ctl}: 2 rad/s autopilot, meander")
        for name, c in conditions.items():
            if (ctl, name) not in cells or (c["autopilot_rps"] == 2.0 and c["leader"] == "meander"
                                            and c["autopilot"] == "second-order"):
                continue
            marker = {"ideal": "*", "turn": "^"}.get("ideal" if c["autopilot"] == "ideal" else c["leader"], "s")
            x = max(100 * c["noise_fraction"], 0.03)
            ax.plot(x, 100 * cells[(ctl, name)]["success_rate"], marker, ms=9, mfc="none", color=colours[ctl])
    ax.plot([], [], "*", color="gray", mfc="none", ms=9, label="ideal (no noise, ideal autopilot, straight; at 0.03 %)")
    ax.plot([], [], "s", color="gray", mfc="none", ms=9, label="1 rad/s autopilot, meander")
    ax.plot([], [], "^", color="gray", mfc="none", ms=9, label="2 rad/s autopilot, 3 deg/s turn")
    ax.set_xscale("log")
    ax.set_xlabel("drag-measurement noise per sample [% of the follower's own induced drag]")
    ax.set_ylabel("success rate [%]")
    ax.set_ylim(-3, 103)
    ax.grid(True, alpha=0.3, which="both")
    ax.set_title(f"Success: centre within {summary['radius_b']} b by the deadline and after, "
                 f">= {int(100 * summary['min_saving_kept'])} % of the saving kept, envelope kept "
                 f"({summary['runs_per_cell']} runs per point, {summary['duration_s']:.0f} s)", fontsize=8)
    ax.legend(fontsize=7)
    fig.savefig(f"{out_dir}/robustness_success.png", dpi=130)

    paths = defaultdict(list)
    with open(f"{out_dir}/paths.csv") as f:
        for r in csv.DictReader(f):
            paths[(r["controller"], r["condition"])].append((float(r["t_s"]), float(r["y_b"]), float(r["z_b"])))
    names = list(conditions)
    cols = 3
    rows = (len(names) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(13, 4.2 * rows), constrained_layout=True, squeeze=False)
    oy, oz = summary["optimum_b"]
    for k, name in enumerate(names):
        a = axes[k // cols][k % cols]
        for ctl in controllers:
            p = paths.get((ctl, name))
            if not p:
                continue
            a.plot([q[1] for q in p], [q[2] for q in p], color=colours[ctl], lw=0.9, label=ctl)
            a.plot(p[0][1], p[0][2], "o", color=colours[ctl], mfc="none")
        a.plot(oy, oz, "k*", ms=12)
        a.add_patch(plt.Circle((oy, oz), summary["radius_b"], fill=False, color="k", lw=0.6, ls="--"))
        a.set_title(name, fontsize=9)
        a.set_xlabel("y [spans]")
        a.set_ylabel("z [spans]")
        a.grid(True, alpha=0.3)
        if k == 0:
            a.legend(fontsize=7)
    for k in range(len(names), rows * cols):
        axes[k // cols][k % cols].axis("off")
    fig.suptitle("Run 0 of each condition: the controller's centre (command without dither); star: optimum, "
                 "dashed: the convergence radius", fontsize=9)
    fig.savefig(f"{out_dir}/robustness_paths.png", dpi=110)


if __name__ == "__main__":
    main(sys.argv[1])
