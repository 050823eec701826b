#!/usr/bin/env python3
"""The MAT-files colibri writes, read by independent readers.

usage: check_mat_files.py WRITER OUT_DIR AIRCRAFT.urdf

Runs WRITER (tests/io/write_result_files.cpp) to write the files into OUT_DIR,
then checks:

- linear_model.mat (version 5) with scipy.io.loadmat: A, B, C, D are double
  matrices of the shapes the names give, equal to linear_model.json's (JSON
  numbers have round-trip digits, so equal means equal); states, inputs and
  outputs are cell arrays of char row vectors holding the JSON's names.
- time_history.mat (version 5) with scipy.io.loadmat and
  time_history_stream.mat (version 7.3, HDF5) with h5py: time, x, xdot, u, y
  (samples in rows, as MATLAB sees them) equal to time_history_reference.json
  and to time_history.csv (17 significant digits), names and units equal to
  the reference's and to the CSV's two header lines.

Every comparison is exact: the same doubles went through different writers.
"""

import argparse
import csv
import json
import pathlib
import subprocess
import sys

import h5py
import numpy as np
import scipy.io
import scipy.signal

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def equal(got, want, what):
    got = np.asarray(got, dtype=float)
    want = np.asarray(want, dtype=float)
    if got.shape != want.shape:
        check(False, f"{what}: shape {got.shape}, expected {want.shape}")
        return
    same = (got == want) | (np.isnan(got) & np.isnan(want))
    check(bool(np.all(same)), f"{what}: values differ (largest difference "
          f"{np.nanmax(np.abs(got - want)) if got.size else 0})")


def cell_strings(value):
    """A MATLAB cell array of char row vectors as loadmat returns it."""
    check(value.dtype == object, f"not a cell array: dtype {value.dtype}")
    check(value.ndim == 2 and (value.shape[1] == 1 or value.size == 0),
          f"cell array of shape {value.shape}, expected n x 1")
    out = []
    for item in value.ravel(order="F"):
        out.append(str(item[0]) if item.size else "")
    return out


def json_matrix(rows, n_rows, n_cols):
    m = np.array([[np.nan if v is None else v for v in r] for r in rows], dtype=float)
    return m.reshape(n_rows, n_cols)


def check_linear_model(out):
    lm = json.loads((out / "linear_model.json").read_text())
    mat = scipy.io.loadmat(out / "linear_model.mat")
    n, m, p = len(lm["states"]), len(lm["inputs"]), len(lm["outputs"])
    check(n > 0 and m > 0 and p > 0, "the linear model has states, inputs and outputs")
    for name, shape in (("A", (n, n)), ("B", (n, m)), ("C", (p, n)), ("D", (p, m))):
        check(mat[name].dtype == np.float64, f"linear_model.mat {name} is double")
        equal(mat[name], json_matrix(lm[name], *shape), f"linear_model.mat {name}")
    for name in ("states", "inputs", "outputs"):
        check(cell_strings(mat[name]) == lm[name], f"linear_model.mat {name} names")
    check(str(mat["colibri_version"][0]) == lm["colibri_version"],
          "linear_model.mat colibri_version")
    # MATLAB's ss(A,B,C,D) needs exactly these shapes; scipy's StateSpace too.
    scipy.signal.StateSpace(mat["A"], mat["B"], mat["C"], mat["D"])


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1], np.array([[float(v) for v in r] for r in rows[2:]])


def check_history(ref, time, x, xdot, u, y, names, what):
    n = len(ref["time"])
    # write_result_files.cpp: 0.5 s at 0.05 s intervals, samples 0, 0.05, ..., 0.5.
    check(n == 11, f"{what}: the reference has 11 samples")
    equal(time, np.array(ref["time"]).reshape(n, 1), f"{what} time")
    for key, value in (("x", x), ("xdot", xdot), ("u", u), ("y", y)):
        cols = len(ref[{"x": "states", "xdot": "states", "u": "inputs", "y": "outputs"}[key]])
        equal(value, np.array(ref[key], dtype=float).reshape(n, cols), f"{what} {key}")
    for key in ("states", "inputs", "outputs", "state_units", "input_units", "output_units"):
        check(names[key] == ref[key], f"{what} {key}")
    check(names["colibri_version"] == ref["colibri_version"], f"{what} colibri_version")


def check_csv(out, ref):
    header, units, data = read_csv(out / "time_history.csv")
    check(header == ["time"] + ref["states"] + ref["inputs"] + ref["outputs"], "CSV header")
    check(units == ["s"] + ref["state_units"] + ref["input_units"] + ref["output_units"],
          "CSV units")
    n = len(ref["time"])
    nx, nu = len(ref["states"]), len(ref["inputs"])
    equal(data[:, 0], ref["time"], "CSV time vs reference")
    equal(data[:, 1:1 + nx], np.array(ref["x"]).reshape(n, nx), "CSV x vs reference")
    equal(data[:, 1 + nx:1 + nx + nu], np.array(ref["u"]).reshape(n, nu), "CSV u vs reference")
    equal(data[:, 1 + nx + nu:], np.array(ref["y"]).reshape(n, -1), "CSV y vs reference")


def check_v5_history(out, ref):
    mat = scipy.io.loadmat(out / "time_history.mat")
    names = {k: cell_strings(mat[k]) for k in
             ("states", "inputs", "outputs", "state_units", "input_units", "output_units")}
    names["colibri_version"] = str(mat["colibri_version"][0])
    check_history(ref, mat["time"], mat["x"], mat["xdot"], mat["u"], mat["y"], names,
                  "time_history.mat (v5, scipy)")


def h5_strings(f, name):
    """A v7.3 cell array: a dataset of object references to char datasets
    (uint16 code units, MATLAB_class 'char')."""
    d = f[name]
    check(d.attrs.get("MATLAB_class") == b"cell", f"{name} is a cell array")
    if d.attrs.get("MATLAB_empty"):
        return []
    out = []
    for ref in d[()].ravel(order="F"):
        s = f[ref]
        check(s.attrs.get("MATLAB_class") == b"char", f"{name}: char elements")
        out.append("" if s.attrs.get("MATLAB_empty") else "".join(map(chr, s[()].ravel())))
    return out


def h5_matrix(f, name, rows, cols):
    """HDF5 holds MATLAB's column-major rows x cols matrix as cols x rows."""
    d = f[name]
    check(d.attrs.get("MATLAB_class") == b"double", f"{name} is double")
    if d.attrs.get("MATLAB_empty"):
        check(list(d[()]) == [rows, cols], f"{name}: empty {rows}x{cols}")
        return np.zeros((rows, cols))
    return d[()].T


def check_v73_history(out, ref):
    path = out / "time_history_stream.mat"
    with open(path, "rb") as raw:
        head = raw.read(128)
    check(head.startswith(b"MATLAB 7.3 MAT-file"), "the stream file's header says 7.3")
    try:
        scipy.io.loadmat(path)
        check(False, "scipy.io.loadmat refuses a v7.3 file (it is HDF5)")
    except NotImplementedError:
        pass
    n = len(ref["time"])
    with h5py.File(path, "r") as f:
        names = {k: h5_strings(f, k) for k in
                 ("states", "inputs", "outputs", "state_units", "input_units", "output_units")}
        v = f["colibri_version"]
        names["colibri_version"] = "".join(map(chr, v[()].ravel()))
        nx, nu, ny = len(ref["states"]), len(ref["inputs"]), len(ref["outputs"])
        check_history(ref, h5_matrix(f, "time", n, 1), h5_matrix(f, "x", n, nx),
                      h5_matrix(f, "xdot", n, nx), h5_matrix(f, "u", n, nu),
                      h5_matrix(f, "y", n, ny), names, "time_history_stream.mat (v7.3, h5py)")


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("writer", help="the program that writes the files (write_result_files)")
    ap.add_argument("out", type=pathlib.Path, help="the folder to write them to")
    ap.add_argument("urdf", help="the aircraft description")
    a = ap.parse_args()
    writer, out, urdf = a.writer, a.out, a.urdf
    subprocess.run([writer, str(out), urdf], check=True)
    ref = json.loads((out / "time_history_reference.json").read_text())
    check_linear_model(out)
    check_csv(out, ref)
    check_v5_history(out, ref)
    check_v73_history(out, ref)
    if failures:
        sys.exit(f"{len(failures)} check(s) failed")
    print("all MAT-file checks passed")


if __name__ == "__main__":
    main()
