"""Reference values for knotpath-splines' InterpolatingCubic from scipy.interpolate.CubicSpline.

Prints, for each case, the knots, the boundary and the spline's value and first three
derivatives at sample times (every knot, and points inside every interval), each number as
Python's repr (the shortest string that reads back as the same double). The Rust test
crates/splines/tests/interpolating.rs parses the output and compares to 1e-12 of each
derivative's scale.

    python3 -m venv /tmp/scipyenv && /tmp/scipyenv/bin/pip install scipy numpy
    /tmp/scipyenv/bin/python crates/splines/tests/data/scipy_cubic_spline.py \
        > crates/splines/tests/data/scipy_cubic_spline.txt
"""

import math

import numpy as np
import scipy
from scipy.interpolate import CubicSpline

# Fractions of each interval sampled besides its knots.
FRACTIONS = [0.13, 0.5, 0.77]


def twelve():
    """Twelve knots, intervals from 0.05 to 0.9 s (ratios up to 7), a smooth joint motion
    with an added wiggle, starting at t = 50 s."""
    h = [0.3, 0.05, 0.35, 0.9, 0.4, 0.1, 0.6, 0.25, 0.8, 0.15, 0.5]
    t = [50.0]
    for d in h:
        t.append(t[-1] + d)
    y = [math.sin(1.3 * (x - 50.0)) + 0.2 * math.cos(7.0 * (x - 50.0)) - 2.9 for x in t]
    return t, y


CASES = []


def case(name, t, y, boundaries):
    for kind, bc in boundaries:
        CASES.append((f"{name}-{kind}", t, y, kind, bc))


ALL = [
    ("not-a-knot", "not-a-knot"),
    ("natural", "natural"),
    ("clamped-rest", "clamped"),
]

case("two", [0.5, 2.0], [1.0, -0.5], ALL + [("clamped", ((1, 0.7), (1, -1.3)))])
case(
    "three",
    [0.0, 0.4, 1.5],
    [0.2, 1.0, -0.3],
    ALL + [("clamped", ((1, -0.8), (1, 2.1)))],
)
case(
    "four",
    [0.0, 1.0, 1.3, 3.0],
    [0.0, 1.0, 0.5, 2.0],
    ALL + [("clamped", ((1, 0.5), (1, -1.0)))],
)
case(
    "five",
    [-1.0, -0.2, 0.1, 1.4, 1.6],
    [0.3, -0.4, 0.9, 0.2, 1.1],
    ALL + [("clamped", ((1, 1.5), (1, 0.25)))],
)
t12, y12 = twelve()
case("twelve", t12, y12, ALL + [("clamped", ((1, -0.6), (1, 3.2)))])


def main():
    print(f"# scipy {scipy.__version__}, numpy {np.__version__}: scipy.interpolate.CubicSpline")
    print("# case NAME / boundary KIND [START END] / times ... / values ... /")
    print("# sample t q q' q'' q''' (q and its derivatives at t, scipy's nu = 0 .. 3)")
    for name, t, y, kind, bc in CASES:
        spline = CubicSpline(np.array(t), np.array(y), bc_type=bc)
        print(f"case {name}")
        if kind == "clamped":
            print(f"boundary clamped {bc[0][1]!r} {bc[1][1]!r}")
        elif kind == "clamped-rest":
            print("boundary clamped 0.0 0.0")
        else:
            print(f"boundary {kind}")
        print("times " + " ".join(repr(float(v)) for v in t))
        print("values " + " ".join(repr(float(v)) for v in y))
        samples = []
        for a, b in zip(t[:-1], t[1:]):
            samples.append(a)
            samples.extend(a + f * (b - a) for f in FRACTIONS)
        samples.append(t[-1])
        for s in samples:
            d = [float(spline(s, nu)) for nu in range(4)]
            print("sample " + " ".join(repr(v) for v in [float(s)] + d))
    print("end")


main()
