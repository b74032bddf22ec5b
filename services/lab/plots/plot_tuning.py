#!/usr/bin/env python3
"""Figures of upwash-lab tune --data DIR: the flock of one tuning (Fig. 7) and the optimisers'
best-J convergence (Fig. 8).

usage: plot_tuning.py data DIR              -> DIR/convergence.png, DIR/flock.png (if PIO/IPIO ran)
       plot_tuning.py fig7 DIR OUT.png      -> IPIO flock of DIR's first repeat
       plot_tuning.py fig8 OUT.png DIR...   -> one panel per DIR (each tuned from its own starts)
"""
import csv
import json
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

NAMES = {"ga": "GA", "pso": "PSO", "pio": "PIO", "ipio": "IPIO", "random": "random search"}
COLOURS = {"ga": "tab:orange", "pso": "tab:green", "pio": "tab:blue", "ipio": "tab:red", "random": "tab:gray"}


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def read_meta(data_dir):
    with open(f"{data_dir}/tune.json") as f:
        return json.load(f)


def budget_text(meta):
    return f"population {meta['population']}, {meta['iterations']} iterations, {meta['repeats']} repeat(s)"


def starts_text(meta):
    return ", ".join(f"({y:g} b, {z:g} b)" for y, z in meta["starts_b"])


def histories(data_dir):
    """{algorithm: array [repeat, iteration] of best J so far}"""
    rows = read_csv(f"{data_dir}/history.csv")
    by = defaultdict(lambda: defaultdict(dict))
    for r in rows:
        by[r["algorithm"]][int(r["repeat"])][int(r["iteration"])] = float(r["best_j"])
    out = {}
    for algo, reps in by.items():
        out[algo] = np.array([[its[t] for t in sorted(its)] for _, its in sorted(reps.items())])
    return out


def draw_convergence(ax, data_dir):
    meta = read_meta(data_dir)
    for algo, h in histories(data_dir).items():
        it = np.arange(h.shape[1])
        med = np.median(h, axis=0)
        n = h.shape[0]
        label = NAMES.get(algo, algo) + (f" (median of {n}; band: min-max)" if n > 1 else " (1 repeat)")
        ax.plot(it, med, marker="o", ms=3, color=COLOURS.get(algo), label=label)
        if n > 1:
            ax.fill_between(it, h.min(axis=0), h.max(axis=0), color=COLOURS.get(algo), alpha=0.15)
    ax.set_yscale("log")
    ax.xaxis.get_major_locator().set_params(integer=True)
    ax.set_xlabel("iteration (0 = initial population)")
    ax.set_ylabel("best fitness so far: J of eq. (30) [-]")
    ax.set_title(f"start {starts_text(meta)}\n{budget_text(meta)}", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)


def draw_flock(ax, data_dir, algorithm=None):
    meta = read_meta(data_dir)
    rows = read_csv(f"{data_dir}/flock.csv")
    algos = [a for a in ("ipio", "pio") if any(r["algorithm"] == a for r in rows)]
    algo = algorithm or (algos[0] if algos else rows[0]["algorithm"])
    rows = [r for r in rows if r["algorithm"] == algo and r["repeat"] == "1" and r["evaluated"] == "1"]
    it = np.array([int(r["iteration"]) for r in rows])
    j = np.array([float(r["j"]) for r in rows])
    landmark = np.array([r["phase"] == "landmark" for r in rows])
    jitter = (np.random.default_rng(0).random(len(it)) - 0.5) * 0.3
    ax.scatter(it[~landmark] + jitter[~landmark], j[~landmark], s=9, alpha=0.6, color="tab:blue",
               label="pigeon (map and compass)")
    if landmark.any():
        ax.scatter(it[landmark] + jitter[landmark], j[landmark], s=9, alpha=0.8, color="tab:purple",
                   label="pigeon (landmark)")
    best = np.minimum.accumulate([j[it == t].min() for t in sorted(set(it))])
    ax.plot(sorted(set(it)), best, color="k", lw=1.5, label="best so far")
    ax.set_yscale("log")
    ax.xaxis.get_major_locator().set_params(integer=True)
    ax.set_xlabel("iteration t")
    ax.set_ylabel("fitness of each pigeon: J of eq. (30) [-]")
    ax.set_title(f"{NAMES.get(algo, algo)} flock, starts {starts_text(meta)}\n{budget_text(meta)}, first repeat",
                 fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)


def main(argv):
    if len(argv) >= 2 and argv[0] == "data":
        d = argv[1]
        fig, ax = plt.subplots(figsize=(7, 4.5), constrained_layout=True)
        draw_convergence(ax, d)
        fig.savefig(f"{d}/convergence.png", dpi=90)
        if any(r["algorithm"] in ("pio", "ipio") for r in read_csv(f"{d}/flock.csv")):
            fig, ax = plt.subplots(figsize=(7, 4.5), constrained_layout=True)
            draw_flock(ax, d)
            fig.savefig(f"{d}/flock.png", dpi=90)
    elif len(argv) == 3 and argv[0] == "fig7":
        fig, ax = plt.subplots(figsize=(8, 4.8), constrained_layout=True)
        draw_flock(ax, argv[1], "ipio")
        fig.suptitle("Fig. 7: IPIO's flock over the iterations")
        fig.savefig(argv[2], dpi=90)
    elif len(argv) >= 3 and argv[0] == "fig8":
        dirs = argv[2:]
        fig, axes = plt.subplots(1, len(dirs), figsize=(6.2 * len(dirs), 4.6), constrained_layout=True, squeeze=False)
        for ax, d in zip(axes[0], dirs):
            draw_convergence(ax, d)
        fig.suptitle("Fig. 8: the four optimisers tuning the EKF's Q and R")
        fig.savefig(argv[1], dpi=90)
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
