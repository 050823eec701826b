#!/usr/bin/env python3
"""Figures of the TRV-80 example (examples/trv80/README.md).

usage: plot_trv80.py DIR

Reads DIR/response_{lat,lon,ped,col}.csv (individual-blade rotors, revolution
means), DIR/response_<input>_disk.csv (disk rotors) and DIR/eigenvalues.csv
written by trv80_example and writes DIR/response_<input>.png (the disk
model's body states dotted in grey) and DIR/eigenvalues.png.
"""
import argparse
import csv
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TITLES = {
    "lat": "lateral doublet (lat +-0.2)",
    "lon": "longitudinal doublet (lon +-0.2)",
    "ped": "pedal doublet (ped +-0.5)",
    "col": "collective step (col +0.2)",
}


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names, units, data = rows[0], rows[1], rows[2:]
    return {n: [float(r[i]) for r in data] for i, n in enumerate(names)}, dict(zip(names, units))


def plot_response(directory, channel):
    path = directory / f"response_{channel}.csv"
    if not path.exists():
        return None
    cols, units = read_csv(path)
    t = cols["time"]
    disk_path = directory / f"response_{channel}_disk.csv"
    disk = read_csv(disk_path)[0] if disk_path.exists() else None
    panels = [
        ([f"d_{channel}"], "input [-]"),
        (["body.phi", "body.theta", "body.psi"], "attitude [rad]"),
        (["body.p", "body.q", "body.r"], "rates [rad/s]"),
        (["body.u", "body.v", "body.w"], "velocity [m/s]"),
        ([f"motor{k}.omega" for k in range(1, 9)], "rotor speed [rad/s]"),
        ([f"motor{k}.voltage" for k in range(1, 9)], "voltage [V]"),
    ]
    fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(8, 12))
    for ax, (group, label) in zip(axes, panels):
        for n in group:
            style = "--" if n[-7:] in (".omega", "voltage") and int(n[5]) % 2 == 0 else "-"
            ax.plot(t, cols[n], style, label=n, linewidth=1.2)
            if disk is not None and n.startswith("body."):
                ax.plot(disk["time"], disk[n], ":", color="0.4", linewidth=1.0)
        ax.set_ylabel(label)
        ax.legend(loc="upper right", fontsize=7, ncol=4 if len(group) > 3 else 1)
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(f"TRV-80 in hover, SAS on: {TITLES[channel]}\n"
                 "individual-blade rotors (revolution means); disk rotors dotted grey")
    fig.tight_layout()
    out = directory / f"response_{channel}.png"
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def plot_eigenvalues(directory):
    path = directory / "eigenvalues.csv"
    if not path.exists():
        return None
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    fig, (full, zoom) = plt.subplots(1, 2, figsize=(11, 4.8))
    styles = (("blades_bare", "x", "tab:red", "blades, bare airframe"),
              ("blades_sas", "o", "tab:blue", "blades, SAS on"),
              ("disk_bare", "+", "tab:gray", "disk, bare airframe"),
              ("disk_sas", "s", "tab:green", "disk, SAS on"))
    for model, marker, color, label in styles:
        re = [float(r["re"]) for r in rows if r["model"] == model]
        im = [float(r["im"]) for r in rows if r["model"] == model]
        for ax in (full, zoom):
            ax.scatter(re, im, marker=marker, color=color, label=label,
                       facecolors="none" if marker in "os" else None)
    zoom.set_xlim(-4.0, 0.5)
    zoom.set_ylim(-1.5, 1.5)
    for ax, title in ((full, "all modes (blade modes: copies + n i Omega)"),
                      (zoom, "near the origin")):
        ax.axvline(0.0, color="k", linewidth=0.8)
        ax.axhline(0.0, color="k", linewidth=0.8)
        ax.set_xlabel("Re [1/s]")
        ax.set_ylabel("Im [rad/s]")
        ax.set_title(title)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("TRV-80 hover eigenvalues")
    fig.tight_layout()
    out = directory / "eigenvalues.png"
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def main():
    ap = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0],
        epilog="Reads the CSV files trv80_example writes into DIR and writes the PNG figures "
               "next to them.")
    ap.add_argument("directory", metavar="DIR", type=pathlib.Path,
                    help="the folder trv80_example wrote (examples/trv80/results)")
    directory = ap.parse_args().directory
    if not directory.is_dir():
        ap.error(f"no such folder: {directory}")  # exit status 2, like a bad argument
    for out in [plot_response(directory, c) for c in TITLES] + [plot_eigenvalues(directory)]:
        if out:
            print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
