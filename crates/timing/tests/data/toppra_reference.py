"""Generate reference figures from the Python package `toppra` (TOPP-RA,
Pham & Pham 2018) for the Rust `timing` crate's tests.

Regenerate (from the repository root, /work/main):

    python3 -m venv /tmp/toppraenv && /tmp/toppraenv/bin/pip install toppra
    /tmp/toppraenv/bin/python crates/timing/tests/data/toppra_reference.py \
        > crates/timing/tests/data/toppra_reference.txt

Everything except the '#' comment lines (date, timings) is deterministic.
"""
import datetime
import logging
import math
import platform
import statistics
import sys
import time
from importlib.metadata import version

import numpy as np
import scipy
import toppra
import toppra.algorithm as algo
import toppra.constraint as constraint
from scipy.interpolate import CubicSpline

SEED = 2026
N_WAYPOINTS = 10
DOF = 6
VLIM = np.array([3.0, 3.0, 3.0, 6.0, 6.0, 6.0])
ALIM = np.array([10.0, 10.0, 10.0, 20.0, 20.0, 20.0])
POINTS = [100, 1000, 10000]
SD_POINTS = 100  # full sd array printed only for this grid size
TIMING_POINTS = [100, 1000]
TIMING_RUNS = 21
SCHEMES = [
    ("interpolation", constraint.DiscretizationType.Interpolation),
    ("collocation", constraint.DiscretizationType.Collocation),
]


class _Collect(logging.Handler):
    """Collect toppra's log records (warnings) instead of printing them."""

    def __init__(self):
        super().__init__(level=logging.WARNING)
        self.records = []

    def emit(self, record):
        self.records.append(record.getMessage().replace("\n", " "))


def make_instance(path, scheme, points):
    gridpoints = np.linspace(0.0, 1.0, points)
    pc_vel = constraint.JointVelocityConstraint(VLIM)  # symmetric: [-v, v]
    pc_acc = constraint.JointAccelerationConstraint(ALIM, discretization_scheme=scheme)
    # solver_wrapper=None -> toppra picks the first available one ("seidel").
    return algo.TOPPRA([pc_vel, pc_acc], path, gridpoints=gridpoints)


def duration_from_sd(gridpoints, sd):
    """sum_i 2*(s_{i+1}-s_i)/(sd_i+sd_{i+1}), summed sequentially left to right."""
    total = 0.0
    for i in range(len(gridpoints) - 1):
        total += 2.0 * (gridpoints[i + 1] - gridpoints[i]) / (sd[i] + sd[i + 1])
    return total


def _cpu_name():
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def median_time(fn, runs):
    ts = []
    for _ in range(runs):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts)


def main():
    handler = _Collect()
    tlog = logging.getLogger("toppra")
    tlog.addHandler(handler)
    tlog.propagate = False

    rng = np.random.default_rng(SEED)
    waypoints = rng.uniform(-1.0, 1.0, size=(N_WAYPOINTS, DOF))
    ss_waypoints = np.linspace(0.0, 1.0, N_WAYPOINTS)
    path = toppra.SplineInterpolator(ss_waypoints, waypoints)  # bc_type="not-a-knot"
    # Sanity check: the path is exactly scipy's not-a-knot CubicSpline; toppra
    # evaluates q' and q'' through CubicSpline.derivative() objects (which can
    # differ from ref(s, nu) in the last bits).
    ref = CubicSpline(ss_waypoints, waypoints, bc_type="not-a-knot")
    refd = ref.derivative()
    refdd = refd.derivative()
    probe = np.linspace(0.0, 1.0, 37)
    for order, fn in enumerate([ref, refd, refdd]):
        assert np.array_equal(path(probe, order), fn(probe))

    out = []
    w = out.append
    w("# Reference figures from toppra (TOPP-RA, Pham & Pham 2018).")
    w("# Regenerate from /work/main with:")
    w("#   /tmp/toppraenv/bin/python crates/timing/tests/data/toppra_reference.py"
      " > crates/timing/tests/data/toppra_reference.txt")
    w("#   (venv: python3 -m venv /tmp/toppraenv && /tmp/toppraenv/bin/pip install toppra)")
    w("# generated: %s" % datetime.date.today().isoformat())
    w("# python %s, toppra %s, numpy %s, scipy %s, %s"
      % (platform.python_version(), version("toppra"), np.__version__,
         scipy.__version__, platform.machine()))
    w("#")
    w("# Problem:")
    w("#   waypoints = numpy.random.default_rng(%d).uniform(-1, 1, size=(%d, %d)) [rad]"
      % (SEED, N_WAYPOINTS, DOF))
    w("#   path = toppra.SplineInterpolator(numpy.linspace(0, 1, %d), waypoints)"
      % N_WAYPOINTS)
    w("#        = scipy.interpolate.CubicSpline(..., bc_type='not-a-knot'), s in [0, 1]")
    w("#   constraints = [JointVelocityConstraint(vlim), JointAccelerationConstraint(alim,"
      " discretization_scheme=<scheme>)]")
    w("#     limits are symmetric: -vlim <= qdot <= vlim, -alim <= qddot <= alim")
    w("#   gridpoints = numpy.linspace(0, 1, points)  (points includes both ends)")
    w("#   toppra.algorithm.TOPPRA(constraints, path, gridpoints=gridpoints) with default")
    w("#   solver wrapper (seidel) and default parametrizer (ParametrizeSpline);")
    w("#   sd_start = sd_end = 0.")
    w("#")
    w("# toppra internals that affect the numbers (toppra 0.6.x source):")
    w("#   - velocity bound: x_i <= f32(f32(min_k vlim_k/|q_k'(s_i)|)^2) (cdef float in")
    w("#     _CythonUtils._create_velocity_constraint), lower bound 0; at s_i only.")
    w("#   - interpolation scheme adds alim at s_{i+1} with x_{i+1} = x_i + 2*ds_i*u_i:")
    w("#     |q'(s_{i+1}) u + q''(s_{i+1}) (x + 2 ds_i u)| <= alim; collocation: s_i only.")
    w("#   - forward pass (ReachabilityAlgorithm.compute_parameterization): u_i = max u,")
    w("#     x_{i+1} = clip(max(x_n - 1e-8, 0.9999*x_n), K_{i+1}), x_n = x_i + 2*ds_i*u_i.")
    w("#")
    w("# Format (whitespace separated tokens, numbers printed with Python repr()):")
    w("#   waypoints <rows> <cols>      followed by <rows> lines of <cols> numbers")
    w("#   velocity_limits <6 numbers>  acceleration_limits <6 numbers>")
    w("#   case scheme=<interpolation|collocation> points=<N> return_code=<name>"
      " duration_sd=<x> duration_trajectory=<x> warnings=<count>")
    w("#     duration_sd = sum_i 2*(s[i+1]-s[i])/(sd[i]+sd[i+1]) (sequential sum) using")
    w("#                   the sd returned by compute_parameterization(0, 0)")
    w("#     duration_trajectory = compute_trajectory(0, 0).duration")
    w("#   sd <N numbers>   path speed ds/dt at each grid point (only for points=%d),"
      % SD_POINTS)
    w("#                    follows its case line")
    w("#   Lines starting with '#' are comments (timings there are machine-dependent).")
    w("waypoints %d %d" % waypoints.shape)
    for row in waypoints:
        w(" ".join(repr(float(v)) for v in row))
    w("velocity_limits " + " ".join(repr(float(v)) for v in VLIM))
    w("acceleration_limits " + " ".join(repr(float(v)) for v in ALIM))

    timing_lines = []
    for points in POINTS:
        for name, scheme in SCHEMES:
            handler.records.clear()
            inst = make_instance(path, scheme, points)
            res = inst.compute_parameterization(0.0, 0.0)
            code = inst.problem_data.return_code
            sd = res[1]
            gridpoints = inst.problem_data.gridpoints
            d_sd = duration_from_sd(gridpoints, sd) if sd is not None else float("nan")
            traj = inst.compute_trajectory(0.0, 0.0)
            d_traj = traj.duration if traj is not None else float("nan")
            warns = list(handler.records)
            w("case scheme=%s points=%d return_code=%s duration_sd=%r duration_trajectory=%r"
              " warnings=%d" % (name, points, code.name, float(d_sd), float(d_traj), len(warns)))
            for msg in warns[:5]:
                w("#   toppra warning: " + msg)
            if points == SD_POINTS and sd is not None:
                w("sd " + " ".join(repr(float(v)) for v in sd))

            if points in TIMING_POINTS:
                t_build = median_time(lambda: make_instance(path, scheme, points), TIMING_RUNS)
                t_param = median_time(lambda: inst.compute_parameterization(0.0, 0.0),
                                      TIMING_RUNS)
                t_traj = median_time(lambda: inst.compute_trajectory(0.0, 0.0), TIMING_RUNS)
                timing_lines.append(
                    "#   scheme=%-13s points=%-5d TOPPRA(...)=%.3f ms"
                    "  compute_parameterization=%.3f ms  compute_trajectory=%.3f ms"
                    % (name, points, 1e3 * t_build, 1e3 * t_param, 1e3 * t_traj))

    w("#")
    w("# Timings (MACHINE-DEPENDENT; median wall time of %d runs, time.perf_counter)."
      % TIMING_RUNS)
    w("#   TOPPRA(...) = constructor (evaluates path derivatives, builds LP coefficients);")
    w("#   compute_parameterization / compute_trajectory run on an already built instance;")
    w("#   compute_trajectory includes compute_parameterization + spline fit.")
    w("#   cpu: %s" % _cpu_name())
    out.extend(timing_lines)
    sys.stdout.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
