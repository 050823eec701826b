#!/usr/bin/env python3
"""Re-choose the TRV-80 example's collective, motors and mixer bias (README.md,
"Design point"), from the command-line tool's trims. Redo it whenever the
aerodynamic defaults change (the test Trv80Hover.HoversAtTheNominalSpeed fails
when they move the hover speed).

  examples/trv80/choose_design.py [--cli build/bin/colibri] [--write]

1. Collective: the fixed pitch theta0 (one value for all eight rotors, the
   component components/trv80_rotor.xml) for which the mean of the eight rotor
   speeds of the blade aircraft's hover trim (trv80.urdf, Pitt-Peters inflow,
   coaxial interference) is shared/data/trv80.md's nominal 418 rad/s. Each trial
   is `colibri trim trv80.urdf --set rotorN.theta0=... (N = 1..8)`: col and ped
   are free in the hover trim, so the rotor speeds and torques do not depend on
   the motor constants. A secant iteration, then theta0 rounded to 0.01 deg.
2. Motor: at the rounded theta0, the steady motor equation
   V = K_e Omega + R_a (Q + B Omega) / K_e with the motor's size
   K_m^2 = K_e^2 / R_a held at the reference motor's 0.08^2 / 0.12 (a rewind of
   the same motor: K_e ~ turns, R_a ~ turns^2), so V = K_e (Omega + (Q + B
   Omega) / K_m^2) is linear in K_e: K_e for a mean hover voltage of 75 % of the
   12S pack's nominal 44.4 V, rounded to 0.001 V s/rad; R_a = K_e^2 / K_m^2
   rounded to 0.005 ohm.
3. Mixer bias: the mean hover voltage of the rounded motor, to 0.1 V (col then
   trims near 0; ped keeps the pairs' torque balance).
4. Check: with --write the four files are rewritten (theta0 in both rotor
   components, K_e, R_a and the bias in both aircraft files) and trimmed and
   linearized again; the hover speeds, voltages, margin and the SAS-on body
   modes are printed, with the single-axis SAS gains (attitude loops of 5 rad/s,
   damping 0.7) from the new steady control power, to compare with the file's.

Python 3 standard library only; the command-line tool and the motor plugin must
be built (cmake --build build --target colibri_cli malpica_dc_motor).
"""

import argparse
import json
import math
import os
import re
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
NOMINAL = 418.0            # rad/s, shared/data/trv80.md
PACK_NOMINAL = 44.4        # V, 12S LiPo (3.7 V per cell)
HOVER_FRACTION = 0.75      # mean hover voltage / pack nominal voltage
KM2 = 0.08 ** 2 / 0.12     # N m s/rad: the reference motor's K_e^2 / R_a
B = 5e-5                   # N m s/rad, trv80.urdf
ROTORS = range(1, 9)
INERTIA = (1.509, 3.600, 4.798)  # kg m^2, README.md (I_xx, I_yy, I_zz)


def run(cli, args, out):
    subprocess.run([cli] + args + ["--out", out], check=True, stdout=subprocess.DEVNULL)


def trim(cli, urdf, theta0_deg, tmp):
    sets = []
    if theta0_deg is not None:
        rad = theta0_deg * math.pi / 180.0
        for k in ROTORS:
            sets += ["--set", "rotor%d.theta0=%r" % (k, rad)]
    run(cli, ["trim", urdf] + sets, tmp)
    with open(os.path.join(tmp, "trim.json")) as f:
        t = json.load(f)
    if not t["converged"]:
        raise SystemExit("trim did not converge: " + t["message"])
    return t


def mean_speed(t):
    return sum(r["omega"] for r in t["rotors"]) / len(t["rotors"])


def collective(cli, urdf, tmp, a=16.0, b=17.0):
    fa = mean_speed(trim(cli, urdf, a, tmp)) - NOMINAL
    fb = mean_speed(trim(cli, urdf, b, tmp)) - NOMINAL
    for _ in range(20):
        c = b - fb * (b - a) / (fb - fa)
        fc = mean_speed(trim(cli, urdf, c, tmp)) - NOMINAL
        a, fa, b, fb = b, fb, c, fc
        if abs(fc) < 1e-6:
            break
    slope = (fb - fa) / (b - a)  # rad/s per deg
    return b, slope


def motor(t):
    # V = K_e (Omega + (Q + B Omega) / K_m^2), averaged over the eight motors.
    s = sum(r["omega"] + (r["torque"] + B * r["omega"]) / KM2 for r in t["rotors"]) / 8
    ke = round(HOVER_FRACTION * PACK_NOMINAL / s, 3)
    ra = round(ke * ke / KM2 / 0.005) * 0.005
    return ke, ra


def hover_voltages(t, ke, ra):
    return [ke * r["omega"] + ra * (r["torque"] + B * r["omega"]) / ke for r in t["rotors"]]


def solve(a, b):
    """Gauss elimination with partial pivoting: a x = b, b a list of columns."""
    n = len(a)
    m = [row[:] + [col[i] for col in b] for i, row in enumerate(a)]
    for c in range(n):
        p = max(range(c, n), key=lambda i: abs(m[i][c]))
        m[c], m[p] = m[p], m[c]
        for i in range(n):
            if i != c and m[i][c] != 0.0:
                f = m[i][c] / m[c][c]
                m[i] = [x - f * y for x, y in zip(m[i], m[c])]
    return [[m[i][n + j] / m[i][i] for i in range(n)] for j in range(len(b))]


def control_power(lm):
    """Steady moments per unit lat, lon, ped [N m] of the bare quasi-static
    model: the motor and inflow states settled, the body held."""
    s, a, bm = lm["states"], lm["A"], lm["B"]
    body = [i for i, n in enumerate(s) if n.startswith("body.")]
    oth = [i for i, n in enumerate(s) if not n.startswith("body.")]
    aoo = [[a[i][j] for j in oth] for i in oth]
    out = []
    for inp, row, inertia in (("lat", "body.p", INERTIA[0]), ("lon", "body.q", INERTIA[1]),
                              ("ped", "body.r", INERTIA[2])):
        u = lm["inputs"].index(inp)
        xo = solve(aoo, [[-bm[i][u] for i in oth]])[0]
        r = s.index(row)
        out.append(inertia * (sum(a[r][j] * x for j, x in zip(oth, xo)) + bm[r][u]))
    return out


def rewrite(path, pattern, value):
    with open(path) as f:
        text = f.read()
    new, n = re.subn(pattern, lambda m: m.group(1) + value + m.group(2), text)
    if n == 0:
        raise SystemExit("%s: no match for %s" % (path, pattern))
    with open(path, "w") as f:
        f.write(new)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cli", default=os.path.join(ROOT, "build", "bin", "colibri"))
    ap.add_argument("--write", action="store_true", help="rewrite the example's files")
    args = ap.parse_args()
    blades = os.path.join(HERE, "trv80.urdf")
    disk = os.path.join(HERE, "trv80_disk.urdf")
    with tempfile.TemporaryDirectory() as tmp:
        th, slope = collective(args.cli, blades, tmp)
        th_d, _ = collective(args.cli, disk, tmp)
        th_r = round(th, 2)
        print("collective for a mean hover speed of %.0f rad/s: %.4f deg (disk model %.4f deg); "
              "d(mean speed)/d(theta0) = %.1f rad/s per deg" % (NOMINAL, th, th_d, slope))
        print("  chosen theta0 = %.2f deg (%.2f deg at 0.75 R); rounding moves the mean speed by "
              "%.3f rad/s (at most %.3f for 0.005 deg)"
              % (th_r, th_r - 0.75 * 12.35, slope * (th_r - th), abs(slope) * 0.005))
        t = trim(args.cli, blades, th_r, tmp)
        ke, ra = motor(t)
        v = hover_voltages(t, ke, ra)
        bias = round(sum(v) / 8, 1)
        print("motor: K_e = %.3f V s/rad (%.0f rpm/V), R_a = %.3f ohm (K_e^2/R_a = %.5f); "
              "mixer bias %.1f V" % (ke, 30 / math.pi / ke, ra, ke * ke / ra, bias))
        if not args.write:
            print("(--write rewrites the files with these values and checks them)")
            return
        for f in ("trv80_rotor.xml", "trv80_rotor_disk.xml"):
            rewrite(os.path.join(HERE, "components", f),
                    r'(<colibri:param name="theta0" value=")[^"]*(" unit="deg"/>)', "%.2f" % th_r)
        for f in (blades, disk):
            rewrite(f, r'(<colibri:param name="Ke" value=")[^"]*(")', "%g" % ke)
            rewrite(f, r'(<colibri:param name="Ra" value=")[^"]*(")', "%g" % ra)
            rewrite(f, r'(bias=")[^"]*(")', "%.1f" % bias)
        t = trim(args.cli, blades, None, tmp)
        om = [r["omega"] for r in t["rotors"]]
        volts = [m["voltage"] for m in t["motors"]]
        print("check (the files as written): hover speeds lower %.2f, upper %.2f rad/s, mean %.3f; "
              "voltages %.2f and %.2f V, mean %.1f %% of %.1f V (highest %.1f %%); col %.4f, "
              "ped %.4f" % (om[0], om[1], mean_speed(t), volts[0], volts[1],
                            100 * sum(volts) / 8 / PACK_NOMINAL, PACK_NOMINAL,
                            100 * max(volts) / PACK_NOMINAL, t["inputs"]["col"],
                            t["inputs"]["ped"]))
        run(args.cli, ["linearize", blades], tmp)
        with open(os.path.join(tmp, "linear_model.json")) as f:
            lm = json.load(f)
        print("SAS on, modes slower than 12 rad/s (upper half-plane):")
        for e in lm["eigenvalues"]:
            if 1e-7 < e["frequency"] < 12.0 and e["im"] >= 0.0:
                print("  %9.4f %+9.4fi  %6.3f rad/s  damping %6.3f  %s"
                      % (e["re"], e["im"], e["frequency"], e["damping"],
                         " ".join(e["dominant_states"][:2])))
        unstable = [e for e in lm["eigenvalues"] if e["re"] > 1e-7]
        print("  unstable modes: %d" % len(unstable))
        run(args.cli, ["linearize", blades, "--bare", "--quasi-static-rotors", "--drop-neutral"],
            tmp)
        with open(os.path.join(tmp, "linear_model.json")) as f:
            qs = json.load(f)
        lp, mq, nr = control_power(qs)
        print("steady control power per unit input: roll %.2f, pitch %.2f, yaw %.3f N m" %
              (lp, mq, nr))
        # Single-axis attitude loop I phi'' = L (-(K_p p + K_phi phi)): omega^2 = L K_phi / I,
        # 2 zeta omega = L K_p / I (the rotor's own damping and the motor lag left out).
        for axis, l, i in (("lat", lp, INERTIA[0]), ("lon", mq, INERTIA[1])):
            print("  %s: single-axis gains for 5 rad/s, damping 0.7: rate %.2f, attitude %.2f"
                  % (axis, 2 * 0.7 * 5 * i / l, 25 * i / l))


if __name__ == "__main__":
    main()
