#!/usr/bin/env python3
"""Turns colibri result files into PNG figures.

usage: plot_results.py DIR

Reads DIR/time_history.csv (header of names, second line of units) and every
linear_model*.json in DIR and its subfolders, and writes DIR/time_history.png
and DIR/eigenvalues.png.
"""
import argparse
import csv
import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_history(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names, units, data = rows[0], rows[1], rows[2:]
    cols = {n: [float(r[i]) for r in data] for i, n in enumerate(names)}
    return cols, dict(zip(names, units))


def plot_history(directory):
    path = directory / "time_history.csv"
    if not path.exists():
        return None
    cols, units = read_history(path)
    t = cols["time"]
    wanted = [
        ["lon", "lat", "col", "ped"],
        ["body.theta", "body.phi"],
        ["body.q", "body.p", "body.r"],
        ["body.u", "body.v", "body.w"],
        # The rotors' speeds (the speed-loop states of speed mode control) and,
        # dashed, the commanded speeds (the mixer's effectors rotorN.omega).
        ["rotor1.speed", "rotor2.speed", "rotor3.speed", "rotor4.speed",
         "rotor1.omega", "rotor2.omega", "rotor3.omega", "rotor4.omega"],
    ]
    panels = [[n for n in group if n in cols] for group in wanted]
    panels = [p for p in panels if p]
    fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(8, 2.2 * len(panels)))
    if len(panels) == 1:
        axes = [axes]
    for ax, group in zip(axes, panels):
        for n in group:
            commanded = n.endswith(".omega") and n[: -len(".omega")] + ".speed" in cols
            ax.plot(t, cols[n], label=n + (" (command)" if commanded else ""),
                    ls="--" if commanded else "-", lw=0.8 if commanded else 1.5)
        ax.set_ylabel(f"[{units.get(group[0], '')}]")
        ax.legend(loc="upper right", fontsize=8)
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle("Response from trim")
    fig.tight_layout()
    out = directory / "time_history.png"
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def plot_eigenvalues(directory):
    models = sorted(directory.glob("**/linear_model*.json"))
    if not models:
        return None
    fig, ax = plt.subplots(figsize=(7, 5))
    for path, marker in zip(models, "xo+^sd"):
        with open(path) as f:
            lm = json.load(f)
        re = [e["re"] for e in lm["eigenvalues"]]
        im = [e["im"] for e in lm["eigenvalues"]]
        label = str(path.relative_to(directory).with_suffix(""))
        ax.scatter(re, im, marker=marker, label=label)
    ax.axvline(0.0, color="k", lw=0.8)
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xlabel("Re λ [1/s]")
    ax.set_ylabel("Im λ [rad/s]")
    ax.set_title("Eigenvalues of the linear models")
    ax.legend()
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    out = directory / "eigenvalues.png"
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("directory", type=pathlib.Path, help="a folder of colibri result files")
    directory = ap.parse_args().directory
    if not directory.is_dir():
        sys.exit(f"plot_results.py: no such folder: {directory}")
    for out in (plot_history(directory), plot_eigenvalues(directory)):
        if out:
            print(f"wrote {out}")


if __name__ == "__main__":
    main()
