"""Benchmark of the batch kernels in ``solutions/`` against loops, oracles and the trig limit.

One run measures, side by side and on this machine:

- ``arm2r.fk_2r`` on N configurations (4 trig evaluations per item: cos/sin of q1 and of q1 + q2);
- ``rotations.rotz``, ``rot2d`` (2 trig evaluations per angle) and ``rpy`` (6) on N angles;
- ``diffdrive.integrate_odometry`` on N steps: euler and midpoint (2), exact (3: sinc is a sine);

each against (a) a plain Python loop with the ``math`` module, (b) the per-object loops of oracle
libraries (spatialmath, roboticstoolbox, modern_robotics, pytransform3d), both run on a smaller N
and extrapolated to the kernel's N (marked ``~``), and (c) the practical limit: float64
``np.sin`` + ``np.cos`` throughput times k, the number of trig evaluations the kernel needs per
item. The limit is given two ways: on angles uniform in [-pi, pi] ("limit") and on the very
arguments the kernel feeds to its trig functions ("own-argument limit"; sin/cos cost more on
larger arguments, such as q1 + q2 or the cumulative headings of a long odometry run). A "floor"
adds to that what the kernel cannot skip besides its trig: for FK and the rotations, filling a
fresh array of the output's shape once; for the odometry, the prefix sums (np.cumsum of theta and
of x + iy, which write its output).

Times are the CPU time of the benchmark's thread (``--clock wall`` for elapsed time), which leaves
out the time slices that a shared machine gives to other processes. Every case runs once per
round; a kernel's limit is timed right before it, so that both see the
same load of the shared machine; the kernels take turns at going first. The tables give medians
over the rounds, and every ratio is the median of the per-round ratios. Before timing, every
alternative is checked to compute the same numbers as the kernel (rtol = atol = 1e-9).

    python benchmarks/solutions_kernels.py                 # the full run (1-2 minutes)
    python benchmarks/solutions_kernels.py --quick         # small sizes, a smoke test
    python benchmarks/solutions_kernels.py --repeats 11 --n-fk 200000 --n-oracle 500
    mkdir -p /tmp/old && git archive HEAD solutions | tar -x -C /tmp/old
    python benchmarks/solutions_kernels.py --baseline /tmp/old    # A/B against the last commit
"""

import argparse
import gc
import importlib.util
import math
import os
import platform
import statistics
import sys
import time
import warnings
from dataclasses import dataclass, field

import numpy as np

import solutions
from solutions import arm2r, diffdrive

L1, L2 = 1.0, 1.0  # roboticstoolbox's Planar2 has unit links
EPUCK = diffdrive.EPUCK


@dataclass
class Case:
    """One timed computation: ``run()`` processes ``n`` items of a kernel whose batch has ``N``."""

    label: str
    run: object
    n: int
    kind: str  # "kernel", "limit", "own", "floor", "loop" or "oracle"
    times: list = field(default_factory=list)

    def per_item(self):
        return statistics.median(self.times) / self.n


@dataclass
class Group:
    """A kernel, its batch size N, its trig count k and the cases compared with it."""

    name: str
    N: int
    k: int
    cases: list
    kernel_of: object  # kernel_of(package) runs this kernel of another copy of solutions/


CLOCKS = {"cpu": time.thread_time, "wall": time.perf_counter}


def timed(fn, clock=time.thread_time):
    """Seconds taken by one call of ``fn`` with the garbage collector off (as timeit does).

    The default clock is this thread's CPU time: on a shared machine the wall time also counts
    the time slices given to other processes (measured here: 2-4x noise with the load at 4).
    """
    gc.collect()
    gc.disable()
    try:
        start = clock()
        fn()
        return clock() - start
    finally:
        gc.enable()


def check_same(label, got, want):
    """Refuse to time an alternative that does not compute what the kernel computes."""
    got, want = np.asarray(got, dtype=float), np.asarray(want, dtype=float)
    if got.shape != want.shape or not np.allclose(got, want, rtol=1e-9, atol=1e-9):
        err = np.max(np.abs(got - want)) if got.shape == want.shape else f"shape {got.shape}"
        raise AssertionError(
            f"{label} disagrees with the kernel (max error {err}, want shape {want.shape})"
        )


def trig_limit(angle_arrays):
    """The limit case: np.sin and np.cos over each array the kernel evaluates."""

    def run():
        for a in angle_arrays:
            np.sin(a)
            np.cos(a)

    return run


def output_floor(angle_arrays, shape):
    """The own-argument limit plus writing the kernel's output once: a fresh array, filled.

    Any kernel that returns a new array of that shape pays at least this much.
    """
    trig = trig_limit(angle_arrays)

    def run():
        trig()
        np.empty(shape).fill(0.0)

    return run


def wrapped(theta):
    return (np.asarray(theta) + np.pi) % (2 * np.pi) - np.pi


# --- forward kinematics of the 2R arm -------------------------------------------------------------


def fk_group(rng, N, n_loop, n_oracle):
    q1 = rng.uniform(-np.pi, np.pi, N)
    q2 = rng.uniform(-np.pi, np.pi, N)
    want = arm2r.fk_2r(q1, q2, L1, L2)
    theta = q1 + q2
    q1_list, q2_list = q1[:n_loop].tolist(), q2[:n_loop].tolist()

    def python_loop():
        cos, sin = math.cos, math.sin
        return [
            (L1 * cos(a) + L2 * cos(a + b), L1 * sin(a) + L2 * sin(a + b), a + b)
            for a, b in zip(q1_list, q2_list)
        ]

    check_same("python loop", python_loop(), want[:n_loop])

    def kernel_of(pkg):
        return lambda: pkg.arm2r.fk_2r(q1, q2, L1, L2)

    cases = [
        Case("solutions.arm2r.fk_2r", kernel_of(solutions), N, "kernel"),
        Case("python loop (math)", python_loop, n_loop, "loop"),
    ]
    cases += fk_oracles(q1[:n_oracle], q2[:n_oracle], want[:n_oracle])
    cases.append(
        Case("own-argument limit: sin+cos of q1 and q1+q2", trig_limit([q1, theta]), N, "own")
    )
    cases.append(
        Case(
            f"floor: own-argument limit + filling a fresh ({fmt_n(N)}, 3) output",
            output_floor([q1, theta], want.shape),
            N,
            "floor",
        )
    )
    return Group("fk_2r", N, 4, cases, kernel_of)


def fk_oracles(q1, q2, want):
    """Per-configuration loops of the oracle libraries, each checked against the kernel."""
    n = q1.size
    pairs = list(zip(q1.tolist(), q2.tolist()))
    cases = []

    def as_pose(T):
        return [T[0, -1], T[1, -1], math.atan2(T[1, 0], T[0, 0])]

    def check(label, poses):
        poses = np.array(poses)
        check_same(label, poses[:, :2], want[:, :2])
        check_same(label + " (theta, wrapped)", wrapped(poses[:, 2] - want[:, 2]), np.zeros(n))

    try:
        import spatialmath as sm
    except ImportError:
        sm = None
    if sm is not None:

        def se2_chain():
            return [
                (sm.SE2(0.0, 0.0, a) * sm.SE2(L1, 0.0, b) * sm.SE2(L2, 0.0, 0.0)).A
                for a, b in pairs
            ]

        check("spatialmath SE2", [as_pose(T) for T in se2_chain()])
        cases.append(Case("spatialmath SE2 chain, per config", se2_chain, n, "oracle"))
    try:
        import roboticstoolbox as rtb
    except ImportError:
        rtb = None
    if rtb is not None:
        planar2 = rtb.models.DH.Planar2()

        def rtb_fkine():
            return [planar2.fkine([a, b]).A for a, b in pairs]

        check("roboticstoolbox Planar2", [as_pose(T) for T in rtb_fkine()])
        cases.append(Case("roboticstoolbox DH.Planar2().fkine, per config", rtb_fkine, n, "oracle"))
    try:
        import modern_robotics as mr
    except ImportError:
        mr = None
    if mr is not None:
        M = np.array([[1, 0, 0, L1 + L2], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
        S = np.array([[0, 0, 1, 0, 0, 0], [0, 0, 1, 0, -L1, 0]], dtype=float).T

        def mr_fk():
            return [mr.FKinSpace(M, S, [a, b]) for a, b in pairs]

        check("modern_robotics FKinSpace", [as_pose(T) for T in mr_fk()])
        cases.append(Case("modern_robotics FKinSpace, per config", mr_fk, n, "oracle"))
    return cases


# --- rotations ------------------------------------------------------------------------------------


def rotation_groups(rng, N, n_loop, n_oracle):
    theta = rng.uniform(-np.pi, np.pi, N)
    roll = rng.uniform(-np.pi, np.pi, N)
    pitch = rng.uniform(-np.pi / 2, np.pi / 2, N)
    th_list = theta[:n_loop].tolist()
    rpy_list = list(zip(roll[:n_loop].tolist(), pitch[:n_loop].tolist(), theta[:n_loop].tolist()))
    cos, sin = math.cos, math.sin
    try:
        import spatialmath as sm
    except ImportError:
        sm = None
    try:
        import pytransform3d.rotations as pr
    except ImportError:
        pr = None
    own = trig_limit([theta])
    few = theta[:n_oracle].tolist()

    def rotz_loop():
        out = []
        for t in th_list:
            c, s = cos(t), sin(t)
            out.append([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        return out

    def rot2d_loop():
        out = []
        for t in th_list:
            c, s = cos(t), sin(t)
            out.append([[c, -s], [s, c]])
        return out

    def rpy_loop():
        out = []
        for r, p, y in rpy_list:
            cr, sr, cp, sp, cy, sy = cos(r), sin(r), cos(p), sin(p), cos(y), sin(y)
            out.append(
                [
                    [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                    [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                    [-sp, cp * sr, cp * cr],
                ]
            )
        return out

    groups = []
    for name, args, loop, k in [
        ("rotz", (theta,), rotz_loop, 2),
        ("rot2d", (theta,), rot2d_loop, 2),
        ("rpy", (roll, pitch, theta), rpy_loop, 6),
    ]:

        def kernel_of(pkg, name=name, args=args):
            return lambda: getattr(pkg.rotations, name)(*args)

        kernel = kernel_of(solutions)
        want = kernel()
        check_same(f"{name} python loop", loop(), want[:n_loop])
        cases = [
            Case(f"solutions.rotations.{name}", kernel, N, "kernel"),
            Case("python loop (math)", loop, n_loop, "loop"),
        ]
        for label, oracle in rotation_oracles(
            name, sm, pr, few, roll[:n_oracle].tolist(), pitch[:n_oracle].tolist()
        ):
            check_same(label, oracle(), want[:n_oracle])
            cases.append(Case(label, oracle, n_oracle, "oracle"))
        angles = [roll, pitch, theta] if name == "rpy" else [theta]
        if name == "rpy":
            cases.append(
                Case(
                    "own-argument limit: sin+cos of roll, pitch, yaw", trig_limit(angles), N, "own"
                )
            )
        else:
            cases.append(Case("own-argument limit: sin+cos of theta", own, N, "own"))
        shape = ", ".join([fmt_n(N)] + [str(n) for n in want.shape[1:]])
        cases.append(
            Case(
                f"floor: own-argument limit + filling a fresh ({shape}) output",
                output_floor(angles, want.shape),
                N,
                "floor",
            )
        )
        groups.append(Group(name, N, k, cases, kernel_of))
    return groups


def rotation_oracles(name, sm, pr, theta, roll, pitch):
    """(label, loop) pairs of the oracle libraries that compute rotation ``name``."""
    out = []
    if name == "rotz":
        if sm is not None:
            out.append(("spatialmath SO3.Rz, per angle", lambda: [sm.SO3.Rz(t).A for t in theta]))
        if pr is not None:
            out.append(
                (
                    "pytransform3d active_matrix_from_angle, per angle",
                    lambda: [pr.active_matrix_from_angle(2, t) for t in theta],
                )
            )
    elif name == "rot2d":
        if sm is not None:
            out.append(("spatialmath SO2, per angle", lambda: [sm.SO2(t).A for t in theta]))
    elif name == "rpy":
        angles = list(zip(roll, pitch, theta))
        if sm is not None:
            out.append(
                (
                    "spatialmath SO3.RPY, per angle triple",
                    lambda: [sm.SO3.RPY(r, p, y).A for r, p, y in angles],
                )
            )
        if pr is not None:
            out.append(
                (
                    "pytransform3d matrix_from_euler (extrinsic xyz), per triple",
                    lambda: [pr.matrix_from_euler([r, p, y], 0, 1, 2, True) for r, p, y in angles],
                )
            )
    return out


# --- odometry -------------------------------------------------------------------------------------


def wheel_increments(rng, N, dt=0.064):
    """Encoder increments (rad) of an e-puck tour: wheel speeds vary smoothly below top speed."""
    top = EPUCK.max_wheel_speed
    drift = rng.normal(0.0, 0.05 * top, (N, 2)).cumsum(axis=0)
    speeds = 0.6 * top + 0.4 * top * np.sin(drift)  # mostly forward, turning both ways
    return speeds[:, 0] * dt, speeds[:, 1] * dt


def step_length(method, ds, half_turn):
    """Length of a step's straight move: the arc length ds, or for "exact" its chord."""
    if method == "exact" and half_turn != 0:
        return ds * math.sin(half_turn) / half_turn
    return ds


def odometry_groups(rng, N, n_loop, n_oracle):
    dl, dr = wheel_increments(rng, N)
    r, d = EPUCK.wheel_radius, EPUCK.axle_length
    dl_list, dr_list = dl[:n_loop].tolist(), dr[:n_loop].tolist()
    dtheta = r * (dr - dl) / d
    heading_start = np.cumsum(dtheta) - dtheta  # the heading at the start of each step
    half_turn = dtheta / 2
    heading_mid = heading_start + half_turn
    try:
        import spatialmath as sm
    except ImportError:
        sm = None

    def python_loop(method):
        def run():
            x = y = th = 0.0
            out = [(x, y, th)]
            for a, b in zip(dl_list, dr_list):
                ds, dth = r * (a + b) / 2, r * (b - a) / d
                u = dth / 2
                heading = th if method == "euler" else th + u
                length = step_length(method, ds, u)
                x += length * math.cos(heading)
                y += length * math.sin(heading)
                th += dth
                out.append((x, y, th))
            return out

        return run

    def se2_loop(method):
        """Odometry as a product of SE2 steps: T_k+1 = T_k * SE2(the step's chord, dtheta)."""
        pairs = list(zip(dl[:n_oracle].tolist(), dr[:n_oracle].tolist()))

        def run():
            T = sm.SE2()
            out = [T.xyt()]
            for a, b in pairs:
                ds, dth = r * (a + b) / 2, r * (b - a) / d
                u = dth / 2
                if method == "euler":
                    step = sm.SE2(ds, 0.0, dth)
                else:  # the chord leaves at half the turn
                    chord = step_length(method, ds, u)
                    step = sm.SE2(chord * math.cos(u), chord * math.sin(u), dth)
                T = T * step
                out.append(T.xyt())
            return out

        return run

    groups = []
    for method in diffdrive.METHODS:

        def kernel_of(pkg, method=method):
            return lambda: pkg.diffdrive.integrate_odometry(dl, dr, r, d, method=method)

        kernel = kernel_of(solutions)
        want = kernel()
        loop = python_loop(method)
        check_same(f"odometry {method} python loop", loop(), want[: n_loop + 1])
        cases = [
            Case(f"solutions.diffdrive.integrate_odometry {method}", kernel, N, "kernel"),
            Case("python loop (math)", loop, n_loop, "loop"),
        ]
        if sm is not None:
            oracle = se2_loop(method)
            got = np.array(oracle())
            check_same(f"odometry {method} SE2", got[:, :2], want[: n_oracle + 1, :2])
            check_same(
                f"odometry {method} SE2 theta",
                wrapped(got[:, 2] - want[: n_oracle + 1, 2]),
                np.zeros(n_oracle + 1),
            )
            cases.append(Case("spatialmath SE2 product, per step", oracle, n_oracle, "oracle"))
        arrays = [heading_start if method == "euler" else heading_mid]
        if method == "exact":
            arrays.append(half_turn)  # sinc: one more sine (np.sin alone, not sin + cos)
        cases.append(
            Case(
                "own-argument limit: sin+cos of the headings"
                + (" + sin of dtheta/2" if method == "exact" else ""),
                odometry_limit(arrays),
                N,
                "own",
            )
        )
        cases.append(
            Case(
                "floor: own-argument limit + np.cumsum of theta and of x + iy",
                odometry_limit(arrays, prefix_sums=True),
                N,
                "floor",
            )
        )
        groups.append(
            Group(
                f"integrate_odometry {method}", N, 3 if method == "exact" else 2, cases, kernel_of
            )
        )
    return groups


def odometry_limit(arrays, prefix_sums=False):
    """sin + cos of the headings; for the exact arc also one sine of the half turns (its sinc).

    With ``prefix_sums``, also the running sums that no odometry can skip: np.cumsum of the
    headings and of x + iy (numpy's cumsum is a sequential chain of additions).
    """
    heading, *rest = arrays
    theta = np.empty_like(heading)
    xy = np.zeros(heading.shape, dtype=complex)  # zeros: no garbage subnormals or NaNs to add

    def run():
        np.sin(heading)
        np.cos(heading)
        for a in rest:
            np.sin(a)
        if prefix_sums:
            np.cumsum(heading, out=theta)
            np.cumsum(xy, out=xy)

    return run


# --- running and reporting ------------------------------------------------------------------------


def load_baseline(folder):
    """Import ``folder/solutions`` (an older copy, e.g. from ``git archive``) as another package."""
    init = os.path.join(folder, "solutions", "__init__.py")
    if not os.path.isfile(init):
        raise SystemExit(f"--baseline {folder}: there is no solutions/__init__.py in it")
    spec = importlib.util.spec_from_file_location(
        "baseline_solutions", init, submodule_search_locations=[os.path.dirname(init)]
    )
    pkg = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = pkg
    spec.loader.exec_module(pkg)
    return pkg


def add_baseline(groups, pkg, folder):
    """Time the baseline's kernels right after ours, checked to give the same numbers."""
    for g in groups:
        run = g.kernel_of(pkg)
        check_same(f"baseline {g.name}", run(), g.cases[0].run())
        g.cases.insert(1, Case(f"baseline: the same kernel from {folder}", run, g.N, "baseline"))


def add_limits(groups, rng):
    """Give every kernel its own limit case (np.sin + np.cos over N angles uniform in [-pi, pi]),
    timed right before the kernel in every round, so that the two see the same machine load."""
    angles = {}
    for g in groups:
        if g.N not in angles:
            angles[g.N] = rng.uniform(-np.pi, np.pi, g.N)
        g.cases.insert(0, Case("limit", trig_limit([angles[g.N]]), 2 * g.N, "limit"))


def run_rounds(groups, repeats, clock):
    """Time every case once per round; the kernels take turns at going first."""
    for k in range(repeats):
        for g in groups[k % len(groups) :] + groups[: k % len(groups)]:
            for case in g.cases:
                case.times.append(timed(case.run, clock))
        print(f"  round {k + 1}/{repeats} done", file=sys.stderr)


def median_ratio(a, b, scale=1.0):
    """Median over rounds of (a's time per item) / (b's time per item * scale)."""
    return statistics.median((ta / a.n) / (tb / b.n * scale) for ta, tb in zip(a.times, b.times))


def fmt_n(n):
    """1000000 -> 1e6, 20000 -> 2e4, 2500 -> 2.5e3."""
    mantissa, exponent = f"{n:.2g}".split("e+") if n >= 1000 else (str(n), None)
    return f"{mantissa}e{int(exponent)}" if exponent else mantissa


def fmt_ns(ns):
    return f"{ns:,.0f}" if ns >= 100 else f"{ns:.3g}"


def fmt_x(x):
    return f"{x:,.0f}" if x >= 100 else f"{x:.3g}"


def fmt_time(seconds):
    for unit, f in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6)):
        if seconds >= f:
            return f"{seconds / f:.3g} {unit}"
    return f"{seconds * 1e9:.3g} ns"


def report(groups):
    """Markdown: one table per kernel, then a summary of each kernel against its limit."""
    lines, summary = [], []
    for g in groups:
        lim = g.cases[0]
        kernel = next(c for c in g.cases if c.kind == "kernel")
        own = next(c for c in g.cases if c.kind == "own")
        floor = next((c for c in g.cases if c.kind == "floor"), None)
        per_eval = lim.per_item()
        lines += [
            f"### {g.name}: N = {fmt_n(g.N)}, k = {g.k} trig evaluations per item",
            "",
            "| case | N timed | time for N | ns/item | × limit | × own-argument limit | × kernel |",
            "|---|---:|---:|---:|---:|---:|---:|",
            f"| limit: k × {per_eval * 1e9:.3g} ns (np.sin + np.cos of N angles in "
            f"[-pi, pi], per evaluation) | {fmt_n(g.N)} | {fmt_time(g.k * per_eval * g.N)} "
            f"| {fmt_ns(g.k * per_eval * 1e9)} | 1 | | |",
        ]
        for c in g.cases[1:]:
            t = ("~" if c.n != g.N else "") + fmt_time(c.per_item() * g.N)
            name = f"**{c.label}**" if c.kind == "kernel" else c.label
            lines.append(
                f"| {name} | {fmt_n(c.n)} | {t} | {fmt_ns(c.per_item() * 1e9)} "
                f"| {fmt_x(median_ratio(c, lim, g.k))} | {fmt_x(median_ratio(c, own))} "
                f"| {fmt_x(median_ratio(c, kernel))} |"
            )
        lines.append("")
        summary.append(
            (
                g,
                kernel.per_item() * 1e9,
                median_ratio(kernel, lim, g.k),
                median_ratio(kernel, own),
                floor and median_ratio(kernel, floor),
            )
        )
    lines += [
        "### summary: each kernel against its limit",
        "",
        "| kernel | N | ns/item | × limit | × own-argument limit "
        "| × floor | within 1.3× of the limit |",
        "|---|---:|---:|---:|---:|---:|---|",
    ]
    for g, ns, x_lim, x_own, x_floor in summary:
        lines.append(
            f"| {g.name} | {fmt_n(g.N)} | {fmt_ns(ns)} | {x_lim:.2f} | {x_own:.2f} "
            f"| {'' if x_floor is None else f'{x_floor:.2f}'} "
            f"| {'yes' if x_lim <= 1.3 else 'no'} |"
        )
    return "\n".join(lines)


def machine_header(args, load):
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    blas = "unknown (threadpoolctl not installed)"
    try:
        import threadpoolctl

        info = [i for i in threadpoolctl.threadpool_info() if i.get("user_api") == "blas"]
        blas = (
            ", ".join(
                f"{i['internal_api']} {i.get('version')} ({i.get('architecture')})" for i in info
            )
            or "none loaded"
        )
    except ImportError:
        pass
    coretype = os.environ.get("OPENBLAS_CORETYPE", "unset")
    return (
        f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; {cpu}, {os.cpu_count()} cores; "
        f"Python {platform.python_version()}, numpy {np.__version__}; BLAS: {blas}; "
        f"OPENBLAS_CORETYPE {coretype}; load average {load[0]:.1f} before, "
        f"{load[1]:.1f} after; "
        f"{args.clock} clock; {args.repeats} interleaved rounds, medians; "
        f"`~` = extrapolated from the N timed."
    )


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--n-fk", type=int, default=1_000_000, help="configurations for fk_2r")
    p.add_argument("--n-rot", type=int, default=100_000, help="angles for the rotations")
    p.add_argument("--n-odo", type=int, default=1_000_000, help="odometry steps")
    p.add_argument(
        "--n-loop",
        type=int,
        default=100_000,
        help="items for the plain Python loops (at most each kernel's N; extrapolated)",
    )
    p.add_argument(
        "--n-oracle",
        type=int,
        default=1000,
        help="items for the oracle libraries' loops (extrapolated)",
    )
    p.add_argument("--repeats", type=int, default=11, help="interleaved rounds (median taken)")
    p.add_argument(
        "--clock",
        choices=sorted(CLOCKS),
        default="cpu",
        help="cpu: this thread's CPU time (default; robust on a shared machine); "
        "wall: elapsed time",
    )
    p.add_argument(
        "--baseline",
        metavar="FOLDER",
        help="also time the kernels of FOLDER/solutions (an older version) for an A/B",
    )
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--quick", action="store_true", help="small sizes and 3 rounds (smoke test)")
    args = p.parse_args(argv)
    if args.quick:
        args.n_fk = args.n_odo = 20_000
        args.n_rot = 5_000
        args.n_oracle = min(args.n_oracle, 100)
        args.n_loop = min(args.n_loop, 5_000)
        args.repeats = 3
    for name in ("n_fk", "n_rot", "n_odo", "n_loop", "n_oracle", "repeats"):
        if getattr(args, name) < 1:
            p.error(f"--{name.replace('_', '-')} must be at least 1; got {getattr(args, name)}")

    def loop_n(N):
        return min(N, args.n_loop)

    rng = np.random.default_rng(args.seed)
    warnings.simplefilter("ignore")  # the oracle libraries warn about optional dependencies
    print("setting up and checking every case against the kernels ...", file=sys.stderr)
    groups = [fk_group(rng, args.n_fk, loop_n(args.n_fk), min(args.n_oracle, args.n_fk))]
    groups += rotation_groups(rng, args.n_rot, loop_n(args.n_rot), min(args.n_oracle, args.n_rot))
    groups += odometry_groups(rng, args.n_odo, loop_n(args.n_odo), min(args.n_oracle, args.n_odo))
    if args.baseline:
        add_baseline(groups, load_baseline(args.baseline), args.baseline)
    add_limits(groups, rng)
    load = os.getloadavg()[0]
    run_rounds(groups, args.repeats, CLOCKS[args.clock])
    print("## Reference kernels (`benchmarks/solutions_kernels.py`)\n")
    print(machine_header(args, (load, os.getloadavg()[0])) + "\n")
    print(report(groups))


if __name__ == "__main__":
    main()
