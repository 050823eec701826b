#!/usr/bin/env python3
"""Writes data/airfoils/generic_symmetric.csv: generic symmetric-section polars
c_l(alpha), c_d(alpha) over the full +-180 deg range for several thicknesses,
the default table of colibri's BladeElementRotor (airfoil="generic").

The polars are built from textbook formulas, not from measurements of a
particular section; they stand for a NACA 00xx-like symmetric section at a
chord Reynolds number of about 3e6 (turbulent boundary layer).

Formulas (t = thickness / chord, alpha in rad):
  * Lift slope.  Thin-airfoil theory gives 2*pi (Abbott & von Doenhoff,
    "Theory of Wing Sections", 1959, sec. 4.3); the potential-flow thickness
    correction of Joukowski-type sections is (1 + 0.77 t) (McCormick,
    "Aerodynamics, Aeronautics and Flight Mechanics", 2nd ed., 1995, ch. 3);
    the boundary layer lowers the measured slope to about 0.9 of the
    theoretical one for NACA 00xx sections near Re = 3e6 (Abbott & von
    Doenhoff, appendix IV data):  a = 0.9 * 2*pi * (1 + 0.77 t).
  * Stall angle.  Linear trend read from the NACA 00xx data of Abbott & von
    Doenhoff (appendix IV, Re ~ 3e6): about 16 deg at 12 %, falling by 2 deg
    per 10 % of thickness:  alpha_s = 16 deg - 20 deg * (t - 0.12).
  * Blend attached -> post-stall with the sigmoid of Beard & McLain, "Small
    Unmanned Aircraft: Theory and Practice", 2012, eqs. 4.9-4.10:
        s(a) = (1 + e^{-M(a-a_s)} + e^{M(a+a_s)}) / ((1 + e^{-M(a-a_s)})(1 + e^{M(a+a_s)})),
        c_l = (1 - s) a_l a + s * 2 sign(a) sin^2(a) cos(a),   M = 50 /rad.
    The post-stall term is the flat plate of the same reference (Newtonian
    normal force 2 sin^2 a); Hoerner, "Fluid-Dynamic Drag", 1965, ch. 3,
    gives the normal-force coefficient of a long flat plate at 90 deg as 1.98:
        c_d = c_d0 + (1 - s) k a^2 + s * 1.98 sin^2(a),   k = 0.8 c_d0 / (0.1745^2),
    i.e. the attached-flow profile drag grows by 80 % of c_d0 at 10 deg
    (a quadratic polar like the one of Harrington's NACA TN-2318 theory).
  * Zero-lift drag: skin friction times Hoerner's form factor for airfoil
    sections (Hoerner, "Fluid-Dynamic Drag", ch. 6, eq. 6):
        c_d0 = 2 C_f (1 + 2 t + 60 t^4),
    with the Prandtl-Schlichting turbulent flat-plate friction coefficient
    C_f = 0.455 / (log10 Re)^2.58 (Schlichting, "Boundary-Layer Theory", ch. 21).
  * Reverse flow (|alpha| > 90 deg): the section meets the air trailing edge
    first. The same blend is used about alpha' = alpha -+ 180 deg with half the
    lift slope and half the stall angle (an assumption: reverse-flow data are
    scarce, see Leishman, "Principles of Helicopter Aerodynamics", 2nd ed.,
    sec. 7.11), and twice the zero-lift drag (blunt leading edge).
The two branches meet at +-90 deg where both are the flat plate (the attached
part is below 1e-12 there), and the table starts and ends at -180/+180 deg
with equal values, as colibri's periodic interpolation requires.

Usage: scripts/make_generic_airfoil.py [output.csv]
"""
import argparse
import math

REYNOLDS = 3.0e6
THICKNESSES = [0.12, 0.15, 0.18, 0.21, 0.24, 0.30]
M_BLEND = 50.0  # 1/rad, sharpness of the stall blend


def sigmoid(a, a_s):
    # Written with exponents clipped so that it never overflows.
    def ex(x):
        return math.exp(min(x, 700.0))
    e1 = ex(-M_BLEND * (a - a_s))
    e2 = ex(M_BLEND * (a + a_s))
    return (1.0 + e1 + e2) / ((1.0 + e1) * (1.0 + e2))


def branch(a, slope, a_s, cd0):
    s = sigmoid(a, a_s)
    sign = 1.0 if a >= 0 else -1.0
    k = 0.8 * cd0 / (math.radians(10.0) ** 2)
    cl = (1.0 - s) * slope * a + s * 2.0 * sign * math.sin(a) ** 2 * math.cos(a)
    cd = cd0 + (1.0 - s) * k * a * a + s * 1.98 * math.sin(a) ** 2
    return cl, cd


def polar(t, alpha_deg):
    cf = 0.455 / math.log10(REYNOLDS) ** 2.58
    cd0 = 2.0 * cf * (1.0 + 2.0 * t + 60.0 * t ** 4)
    slope = 0.9 * 2.0 * math.pi * (1.0 + 0.77 * t)
    a_s = math.radians(16.0 - 20.0 * (t - 0.12))
    a = math.radians(alpha_deg)
    if abs(alpha_deg) <= 90.0:
        return branch(a, slope, a_s, cd0)
    ar = a - math.copysign(math.pi, a)
    cl, cd = branch(ar, 0.5 * slope, 0.5 * a_s, 2.0 * cd0)
    # The flat-plate term already has the right sign for alpha' (see docstring);
    # only the drag's zero-lift part changes.
    return cl, cd


def main():
    ap = argparse.ArgumentParser(description="Writes the generic symmetric airfoil table.")
    ap.add_argument("out", nargs="?", default="data/airfoils/generic_symmetric.csv",
                    help="the CSV file to write (default: %(default)s)")
    out = ap.parse_args().out
    alphas = list(range(-180, 181))
    with open(out, "w", encoding="ascii") as f:
        f.write("# Generic symmetric airfoil polars for colibri (written by scripts/make_generic_airfoil.py).\n")
        f.write("# NOT measured data: NACA 00xx-like sections at Re = 3e6 built from textbook formulas:\n")
        f.write("#  lift slope 0.9*2pi*(1+0.77t) (Abbott & von Doenhoff 1959; McCormick 1995),\n")
        f.write("#  stall 16 deg - 20 deg*(t-0.12), sigmoid blend to a flat plate (Beard & McLain 2012, eqs. 4.9-4.10),\n")
        f.write("#  c_d0 = 2 C_f (1 + 2t + 60t^4) (Hoerner, Fluid-Dynamic Drag, 1965), C_f = 0.455/(log10 Re)^2.58,\n")
        f.write("#  flat-plate normal force 1.98 (Hoerner), reverse flow: half slope and stall angle, twice c_d0.\n")
        f.write("# Columns: thickness (t/c), alpha [deg], c_l, c_d. One block per thickness, alpha from -180 to 180.\n")
        f.write("thickness,alpha_deg,cl,cd\n")
        for t in THICKNESSES:
            for a in alphas:
                cl, cd = polar(t, float(a))
                if abs(a) == 180:
                    cl = 0.0  # both ends are the same (reverse-flow zero lift)
                f.write(f"{t:.2f},{a},{cl:.6f},{cd:.6f}\n")


if __name__ == "__main__":
    main()
