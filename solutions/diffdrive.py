"""Differential-drive kinematics and odometry of the e-puck (lecture: "Forward Kinematics of a
differential wheel robot", "Odometry").

Wheel radius ``r``, axle length ``d`` (the full distance between the two wheels). Robot frame {R}:
x forward. Body velocity ``xi_R = [r (phi_dot_l + phi_dot_r) / 2, 0, r (phi_dot_r - phi_dot_l) / d]``;
in the inertial frame ``xi_I = rotz(theta) @ xi_R``.
"""

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from ._blocks import BLOCK
from ._validate import broadcast, choice, finite_result, positive_array, positive_scalar, real_array
from .rotations import rotz

__all__ = [
    "DiffDrive",
    "EPUCK",
    "wheel_distance",
    "body_velocity",
    "body_to_inertial",
    "ticks_to_radians",
    "odometry_step",
    "integrate_odometry",
    "METHODS",
    "turning_radius",
    "icc",
    "wheel_speeds",
    "wheel_speeds_for_circle",
    "simulate_drives",
    "odometry_from_ticks",
    "calibrate_drive",
]

METHODS = ("euler", "midpoint", "exact")


@dataclass(frozen=True)
class DiffDrive:
    """Parameters of a differential-drive robot, in metres, steps and rad/s."""

    wheel_radius: float
    axle_length: float
    steps_per_rev: int
    max_wheel_speed: float

    def __post_init__(self):
        for field in ("wheel_radius", "axle_length", "steps_per_rev", "max_wheel_speed"):
            positive_scalar(field, getattr(self, field))


EPUCK = DiffDrive(wheel_radius=0.0205, axle_length=0.052, steps_per_rev=1000, max_wheel_speed=6.28)
"""The e-puck: r = 20.5 mm, d = 52 mm, 1000 encoder steps per revolution, 6.28 rad/s top speed."""


def wheel_distance(phi: npt.ArrayLike, r: npt.ArrayLike) -> np.ndarray:
    """Distance rolled by a wheel of radius ``r`` turned by ``phi`` radians: ``x = r phi``.

    >>> float(wheel_distance(2 * np.pi, EPUCK.wheel_radius))
    0.12880529879718153
    """
    return finite_result("wheel_distance", real_array("phi", phi) * positive_array("r", r))


def body_velocity(
    phi_dot_l: npt.ArrayLike, phi_dot_r: npt.ArrayLike, r: npt.ArrayLike, d: npt.ArrayLike
) -> np.ndarray:
    """Velocity ``[x_dot_R, y_dot_R, theta_dot]`` in the robot frame from the wheel speeds (rad/s).

    >>> body_velocity(1.0, 1.0, 0.02, 0.05)  # both wheels alike: straight ahead
    array([0.02, 0.  , 0.  ])
    >>> body_velocity(0.0, 1.0, 0.02, 0.05)  # right wheel only: half the speed, turning left
    array([0.01, 0.  , 0.4 ])
    """
    wl, wr, r, d = broadcast(
        phi_dot_l=real_array("phi_dot_l", phi_dot_l),
        phi_dot_r=real_array("phi_dot_r", phi_dot_r),
        r=positive_array("r", r),
        d=positive_array("d", d),
    )
    out = np.stack([r * (wl + wr) / 2, np.zeros_like(wl), r * (wr - wl) / d], axis=-1)
    return finite_result("body_velocity", out)


def body_to_inertial(xi_R: npt.ArrayLike, theta: npt.ArrayLike) -> np.ndarray:
    """Rotate a body velocity into the inertial frame: ``rotz(theta) @ xi_R`` (theta_dot passes).

    >>> body_to_inertial([1.0, 0.0, 0.5], np.pi / 2).round(12)
    array([0. , 1. , 0.5])
    """
    xi_R = real_array("xi_R", xi_R, tail=(3,))
    theta = real_array("theta", theta)
    try:
        np.broadcast_shapes(xi_R.shape[:-1], theta.shape)
    except ValueError:
        raise ValueError(
            f"batch shapes do not broadcast: xi_R {xi_R.shape}, theta {theta.shape}"
        ) from None
    return finite_result("body_to_inertial", np.einsum("...ij,...j->...i", rotz(theta), xi_R))


def ticks_to_radians(ticks: npt.ArrayLike, steps_per_rev: int = EPUCK.steps_per_rev) -> np.ndarray:
    """Wheel angle in radians from encoder steps: ``2 pi ticks / steps_per_rev``.

    >>> float(ticks_to_radians(500))
    3.141592653589793
    """
    return finite_result(
        "ticks_to_radians",
        2 * np.pi * real_array("ticks", ticks) / positive_array("steps_per_rev", steps_per_rev),
    )


def _increments(dphi_l, dphi_r, r, d):
    """Distance travelled and heading change of one step, from the wheel increments."""
    dl, dr, r, d = broadcast(
        dphi_l=real_array("dphi_l", dphi_l),
        dphi_r=real_array("dphi_r", dphi_r),
        r=positive_array("r", r),
        d=positive_array("d", d),
    )
    return _step_increments(dl, dr, r, d)


def _step_increments(dl, dr, r, d):
    """``ds = r (dl + dr) / 2`` and ``dtheta = r (dr - dl) / d``, of inputs already checked.

    The constant factors ``r / 2`` and ``r / d`` come first, as in :func:`_integrate_block`.
    """
    return (dl + dr) * (r / 2), (dr - dl) * (r / d)


def _displacement(ds, dtheta, theta, method, out=(None, None), scratch=(None, None)):
    """Inertial (dx, dy) of a step that starts at heading ``theta`` (into ``out`` if given).

    ``scratch``: two arrays (the heading halfway, a cosine or sine) to compute in; fresh if None.
    """
    heading_mid, trig = scratch
    heading, length = theta, ds
    if method != "euler":
        half_turn = np.multiply(dtheta, 0.5, out=heading_mid)
        if (
            method == "exact"
        ):  # the arc's chord: ds * sinc(dtheta / 2); np.sinc(x) = sin(pi x)/(pi x)
            length = ds * np.sinc(half_turn / np.pi)
        heading = np.add(theta, half_turn, out=heading_mid)
    return (
        np.multiply(length, np.cos(heading, out=trig), out=out[0]),
        np.multiply(length, np.sin(heading, out=trig), out=out[1]),
    )


def odometry_step(
    pose: npt.ArrayLike,
    dphi_l: npt.ArrayLike,
    dphi_r: npt.ArrayLike,
    r: npt.ArrayLike,
    d: npt.ArrayLike,
    method: str = "euler",
) -> np.ndarray:
    """One odometry update of ``pose = [x, y, theta]`` from the wheel increments ``dphi`` (rad).

    ``method``: ``"euler"`` (heading at the start of the step), ``"midpoint"`` (heading halfway) or
    ``"exact"`` (the circular arc driven at constant wheel speeds).

    >>> odometry_step([0.0, 0.0, 0.0], 1.0, 1.0, 0.02, 0.05)
    array([0.02, 0.  , 0.  ])
    >>> odometry_step([0.0, 0.0, 0.0], -1.0, 1.0, 0.02, 0.05, method="exact")  # turn on the spot
    array([0. , 0. , 0.8])
    """
    choice("method", method, METHODS)
    pose = real_array("pose", pose, tail=(3,))
    ds, dtheta = _increments(dphi_l, dphi_r, r, d)
    try:
        np.broadcast_shapes(pose.shape[:-1], ds.shape)
    except ValueError:
        raise ValueError(
            f"batch shapes do not broadcast: pose {pose.shape}, wheel increments {ds.shape}"
        ) from None
    theta = pose[..., 2]
    dx, dy = _displacement(ds, dtheta, theta, method)
    return finite_result("odometry_step", pose + np.stack([dx, dy, dtheta + 0 * theta], axis=-1))


def _step_sequences(dphi_l, dphi_r):
    """The wheel increments of a drive: two 1-D arrays of the same length, one entry per step."""
    dl = real_array("dphi_l", dphi_l)
    dr = real_array("dphi_r", dphi_r)
    if dl.ndim != 1 or dr.shape != dl.shape:
        raise ValueError(
            f"dphi_l and dphi_r must be 1-D arrays of the same length (one increment "
            f"per step); got shapes {dl.shape} and {dr.shape}"
        )
    return dl, dr


def _start_pose(pose0):
    pose0 = real_array("pose0", pose0)
    if pose0.shape != (3,):
        raise ValueError(f"pose0 must have shape (3,) = [x, y, theta]; got shape {pose0.shape}")
    return pose0


def integrate_odometry(
    dphi_l: npt.ArrayLike,
    dphi_r: npt.ArrayLike,
    r: npt.ArrayLike,
    d: npt.ArrayLike,
    pose0: npt.ArrayLike = (0.0, 0.0, 0.0),
    method: str = "exact",
) -> np.ndarray:
    """Poses ``(N + 1, 3)`` from N wheel increments, starting at ``pose0``; vectorised, no loop.

    Headings are cumulative sums of the heading changes; each step's displacement then follows.

    >>> integrate_odometry([1.0, 1.0], [1.0, 1.0], 0.02, 0.05)
    array([[0.  , 0.  , 0.  ],
           [0.02, 0.  , 0.  ],
           [0.04, 0.  , 0.  ]])
    """
    choice("method", method, METHODS)
    dl, dr = _step_sequences(dphi_l, dphi_r)
    pose0 = _start_pose(pose0)
    r = positive_array("r", r)
    d = positive_array("d", d)
    if r.ndim or d.ndim:
        raise ValueError(f"r and d must be scalars here; got shapes {r.shape} and {d.shape}")
    poses = np.empty((dl.size + 1, 3))
    poses[0] = pose0
    scratch = np.empty(
        (4, min(dl.size, _BLOCK_STEPS) + 1)
    )  # the temporaries, reused block by block
    factors = float(r) / 2, float(r) / float(d)  # Python floats: cheaper per call than 0-d arrays
    for start in range(0, dl.size, _BLOCK_STEPS):  # blocks of steps keep the temporaries in cache
        steps = slice(start, start + _BLOCK_STEPS)
        _integrate_block(
            poses[start : start + _BLOCK_STEPS + 1], dl[steps], dr[steps], *factors, method, scratch
        )
    finite_result("integrate_odometry", poses[-1])  # a NaN or inf carries on to the last pose
    return poses


_BLOCK_STEPS = 4 * BLOCK  # longer blocks than elsewhere: measured fastest from 16384 steps on


def _integrate_block(poses, dl, dr, half_r, r_over_d, method, scratch):
    """Fill ``poses[1:]`` from ``poses[0]`` and the wheel increments of each step in between.

    The cumulative sums run in order from ``poses[0]``, so integrating block after block gives
    exactly the numbers of one pass over all the steps. The temporaries are contiguous rows of
    ``scratch``, computed in place: numpy's elementwise loops run fastest on those. Cumulative
    sums call ``np.add.accumulate``, the loop behind ``np.cumsum`` without its Python wrapper.
    """
    n = dl.size
    theta_steps = scratch[0, : n + 1]
    ds, heading_mid, trig = scratch[1:, :n]
    theta_steps[0] = poses[0, 2]
    dtheta = np.subtract(dr, dl, out=theta_steps[1:])  # as in _step_increments
    dtheta *= r_over_d
    np.add.accumulate(theta_steps, out=poses[:, 2])
    np.add(dl, dr, out=ds)
    ds *= half_r
    _displacement(
        ds,
        dtheta,
        poses[:-1, 2],
        method,
        out=(poses[1:, 0], poses[1:, 1]),
        scratch=(heading_mid, trig),
    )
    # x and y summed as one complex x + iy: the same additions, in half the time of two cumsums
    xy = poses[:, :2].view(np.complex128)[:, 0]
    np.add.accumulate(xy, out=xy)


def turning_radius(
    phi_dot_l: npt.ArrayLike, phi_dot_r: npt.ArrayLike, r: npt.ArrayLike, d: npt.ArrayLike
) -> np.ndarray:
    """Signed radius ``R = v / omega = (d / 2) (phi_dot_r + phi_dot_l) / (phi_dot_r - phi_dot_l)``.

    The distance from the robot's centre to the instantaneous centre of rotation (ICC), positive
    when the ICC lies to the left (on +y_R). Equal wheel speeds give +-inf (straight ahead or back),
    opposite ones 0 (a spin on the spot), both wheels still NaN (no motion, no centre).

    >>> float(turning_radius(0.0, 1.0, 0.02, 0.05))  # right wheel only: pivot on the left wheel
    0.025
    >>> float(turning_radius(1.0, 1.0, 0.02, 0.05))
    inf
    """
    return _turning_radius("turning_radius", phi_dot_l, phi_dot_r, r, d)


def _turning_radius(caller, phi_dot_l, phi_dot_r, r, d):
    wl, wr, r, d = broadcast(
        phi_dot_l=real_array("phi_dot_l", phi_dot_l),
        phi_dot_r=real_array("phi_dot_r", phi_dot_r),
        r=positive_array("r", r),
        d=positive_array("d", d),
    )
    v, omega = _step_increments(wl, wr, r, d)  # per second instead of per step: v and omega
    finite_result(caller, np.stack([v, omega]))
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        R = v / omega
    finite_result(caller, R[omega != 0])  # a turn too slow for float64 overflows
    return R


def icc(
    pose: npt.ArrayLike,
    phi_dot_l: npt.ArrayLike,
    phi_dot_r: npt.ArrayLike,
    r: npt.ArrayLike,
    d: npt.ArrayLike,
) -> np.ndarray:
    """The instantaneous centre of rotation ``(x, y)`` of a robot at ``pose = [x, y, theta]``.

    It lies on the axle line, ``R`` to the left of the centre: ``(x - R sin theta, y + R cos theta)``
    with ``R`` from :func:`turning_radius`. Where the robot drives straight or stands still there is
    no finite centre: NaN.

    >>> icc([0.0, 0.0, 0.0], 0.0, 1.0, 0.02, 0.05).round(12)
    array([0.   , 0.025])
    """
    pose = real_array("pose", pose, tail=(3,))
    R = _turning_radius("icc", phi_dot_l, phi_dot_r, r, d)
    try:
        np.broadcast_shapes(pose.shape[:-1], R.shape)
    except ValueError:
        raise ValueError(
            f"batch shapes do not broadcast: pose {pose.shape}, wheel speeds {R.shape}"
        ) from None
    R = np.where(np.isfinite(R), R, np.nan)
    x, y, theta = np.moveaxis(pose, -1, 0)
    centre = np.stack([x - R * np.sin(theta), y + R * np.cos(theta)], axis=-1)
    finite_result("icc", centre[np.broadcast_to(~np.isnan(R), centre.shape[:-1])])
    return centre


def wheel_speeds(
    v: npt.ArrayLike, omega: npt.ArrayLike, r: npt.ArrayLike, d: npt.ArrayLike
) -> tuple[np.ndarray, np.ndarray]:
    """Inverse kinematics of the drive: wheel speeds ``(phi_dot_l, phi_dot_r)`` (rad/s) for a
    forward speed ``v`` (m/s) and turn rate ``omega`` (rad/s): ``(v -+ omega d / 2) / r``.

    >>> [round(float(w), 12) for w in wheel_speeds(0.02, 0.4, 0.02, 0.05)]
    [0.5, 1.5]
    """
    return _wheel_speeds("wheel_speeds", v, omega, r, d)


def _wheel_speeds(caller, v, omega, r, d):
    v, omega, r, d = broadcast(
        v=real_array("v", v),
        omega=real_array("omega", omega),
        r=positive_array("r", r),
        d=positive_array("d", d),
    )
    half_turn = omega * d / 2
    return finite_result(caller, (v - half_turn) / r), finite_result(caller, (v + half_turn) / r)


def wheel_speeds_for_circle(
    radius: npt.ArrayLike, v: npt.ArrayLike, r: npt.ArrayLike, d: npt.ArrayLike
) -> tuple[np.ndarray, np.ndarray]:
    """Wheel speeds that drive a circle of signed ``radius`` (m, > 0 turning left) at speed ``v``.

    ``omega = v / radius``, then :func:`wheel_speeds`. A zero radius is refused (a spin on the
    spot has v = 0: ask :func:`wheel_speeds` for it).

    >>> [round(float(w), 12) for w in wheel_speeds_for_circle(0.025, 0.01, 0.02, 0.05)]
    [0.0, 1.0]
    """
    radius = real_array("radius", radius)
    if (radius == 0).any():
        raise ValueError(
            "radius must be non-zero (m, positive turning left); got 0. A spin on the "
            "spot has v = 0: use wheel_speeds(0, omega, r, d)"
        )
    v = real_array("v", v)
    radius, v = broadcast(radius=radius, v=v)
    with np.errstate(over="ignore"):
        omega = finite_result("wheel_speeds_for_circle", v / radius)
    return _wheel_speeds("wheel_speeds_for_circle", v, omega, r, d)


def simulate_drives(
    dphi_l: npt.ArrayLike,
    dphi_r: npt.ArrayLike,
    r: npt.ArrayLike,
    d: npt.ArrayLike,
    runs: int = 100,
    noise: float = 0.0,
    slip: float = 0.0,
    seed: int = 0,
    method: str = "exact",
    pose0: npt.ArrayLike = (0.0, 0.0, 0.0),
) -> np.ndarray:
    """Where the robot really goes, ``runs`` times, when its motors turn by ``dphi_l, dphi_r``.

    The step counts (what odometry integrates) are the commanded increments; the ground does not
    follow them exactly. Per step and wheel, the distance rolled is the increment times
    ``(1 + noise * N(0, 1)) * (1 - slip * U(0, 1))``: a random error of relative size ``noise``
    (uneven floor, squashing tyres, lost motor steps) and a random slip losing up to the fraction
    ``slip``. Random numbers from ``numpy.random.default_rng(seed)``: the same seed gives the same
    runs. Returns the poses, shape ``(runs, N + 1, 3)``; with no noise and no slip every run equals
    ``integrate_odometry`` of the increments.

    >>> ends = simulate_drives(np.full(100, 0.1), np.full(100, 0.1), 0.02, 0.05, runs=3)[:, -1]
    >>> ends.round(12).tolist()
    [[0.2, 0.0, 0.0], [0.2, 0.0, 0.0], [0.2, 0.0, 0.0]]
    """
    choice("method", method, METHODS)
    dl, dr = _step_sequences(dphi_l, dphi_r)
    runs = positive_scalar("runs", runs)
    if runs != int(runs):
        raise ValueError(f"runs must be a whole number; got {runs}")
    noise, slip = real_array("noise", noise), real_array("slip", slip)
    if noise.ndim or slip.ndim:
        raise ValueError(
            f"noise and slip must be single numbers; got shapes {noise.shape} and {slip.shape}"
        )
    if noise < 0:
        raise ValueError(f"noise must be >= 0 (a relative standard deviation); got {noise}")
    if not 0 <= slip <= 1:
        raise ValueError(
            f"slip must be in [0, 1] (the largest fraction of a step lost); got {slip}"
        )
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise TypeError(f"seed must be an integer; got {type(seed).__name__} {seed!r:.40}")
    pose0 = _start_pose(pose0)
    r = float(positive_scalar("r", r))
    d = float(positive_scalar("d", d))
    rng = np.random.default_rng(seed)
    shape = (int(runs), 2, dl.size)
    factor = (1 + noise * rng.standard_normal(shape)) * (1 - slip * rng.random(shape))
    ground_l, ground_r = dl * factor[:, 0], dr * factor[:, 1]
    ds, dtheta = _step_increments(ground_l, ground_r, r, d)
    poses = np.empty((int(runs), dl.size + 1, 3))
    poses[:, 0] = pose0
    np.cumsum(dtheta, axis=-1, out=poses[:, 1:, 2])
    poses[:, 1:, 2] += pose0[2]
    dx, dy = _displacement(ds, dtheta, poses[:, :-1, 2], method)
    poses[:, 1:, 0] = pose0[0] + np.cumsum(dx, axis=-1)
    poses[:, 1:, 1] = pose0[1] + np.cumsum(dy, axis=-1)
    return finite_result("simulate_drives", poses)


# ----------------------------------------------------------------------------- encoders, calibration
# The e-puck's encoders count whole motor steps, steps_per_rev per wheel revolution, read as running
# totals: odometry differences consecutive readings into wheel increments and integrates them. Its
# two parameters are best measured by driving: a straight run of known length gives r, spinning on
# the spot by a known angle then gives d (chapter: "Step counts and calibration matter more").


def _readings(name, ticks):
    ticks = real_array(name, ticks)
    if ticks.ndim != 1 or ticks.size < 1:
        raise ValueError(
            f"{name} must be a 1-D array of encoder readings (running totals, one per "
            f"sample); got shape {ticks.shape}"
        )
    return ticks


def odometry_from_ticks(
    ticks_l,
    ticks_r,
    r,
    d,
    steps_per_rev=EPUCK.steps_per_rev,
    pose0=(0.0, 0.0, 0.0),
    method="midpoint",
):
    """Poses ``(N, 3)`` at the N encoder readings (running totals of steps), from ``pose0``.

    Consecutive readings give the wheel increments ``2 pi (ticks[k+1] - ticks[k]) /
    steps_per_rev``; the midpoint rule (by default) integrates them.

    Two half turns of both wheels: two steps straight ahead, 2 pi r in all.

    >>> odometry_from_ticks([0, 500, 1000], [0, 500, 1000], 0.02, 0.05)[-1].round(6)
    array([0.125664, 0.      , 0.      ])
    """
    tl, tr = _readings("ticks_l", ticks_l), _readings("ticks_r", ticks_r)
    if tl.shape != tr.shape:
        raise ValueError(
            f"ticks_l and ticks_r must have the same length (one reading of each "
            f"wheel per sample); got shapes {tl.shape} and {tr.shape}"
        )
    steps = positive_scalar("steps_per_rev", steps_per_rev)
    return integrate_odometry(
        ticks_to_radians(np.diff(tl), steps),
        ticks_to_radians(np.diff(tr), steps),
        r,
        d,
        pose0,
        method,
    )


def calibrate_drive(straight_ticks, distance, spin_ticks, angle, steps_per_rev=EPUCK.steps_per_rev):
    """``(r, d)`` from two test drives: straight by ``distance`` (m), then on the spot by ``angle``.

    ``straight_ticks`` and ``spin_ticks`` are the (left, right) steps each wheel counted in each
    drive; ``angle`` (rad) is the measured turn, positive to the left. Straight: the centre
    travels ``r (phi_l + phi_r) / 2 = distance``; spin: ``r (phi_r - phi_l) / d = angle``.

    One revolution straight ahead rolled 128.8 mm; 1000 steps back and forth turned it 280.1°:

    >>> r, d = calibrate_drive((1000, 1000), 0.1288, (-1000, 1000), np.radians(280.1))
    >>> round(r, 5), round(d, 4)
    (0.0205, 0.0527)
    """
    straight = real_array("straight_ticks", straight_ticks, tail=(2,))
    spin = real_array("spin_ticks", spin_ticks, tail=(2,))
    distance = positive_array("distance", distance)
    angle = real_array("angle", angle)
    steps = positive_scalar("steps_per_rev", steps_per_rev)
    rolled = ticks_to_radians(straight.sum(axis=-1), steps) / 2
    if not np.all(rolled > 0):
        raise ValueError(
            f"straight_ticks must add up to a forward drive (positive steps); got "
            f"{straight.tolist()}"
        )
    spun = ticks_to_radians(spin[..., 1] - spin[..., 0], steps)
    if not np.all(spun * angle > 0):
        raise ValueError(
            f"spin_ticks and angle must turn the same way (right wheel ahead for a "
            f"left turn, angle > 0); got spin_ticks {spin.tolist()} and angle "
            f"{angle.tolist()}"
        )
    try:
        r, spun, angle = np.broadcast_arrays(distance / rolled, spun, angle)
    except ValueError:
        raise ValueError(
            f"batch shapes do not broadcast: straight_ticks {straight.shape}, "
            f"distance {distance.shape}, spin_ticks {spin.shape}, angle "
            f"{angle.shape}"
        ) from None
    r = finite_result("calibrate_drive", r)
    d = finite_result("calibrate_drive", r * spun / angle)
    return (float(r), float(d)) if r.ndim == 0 else (r, d)
