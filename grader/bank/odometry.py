"""The odometry assignment: the differential drive (e-puck) forward and inverse kinematics,
odometry from wheel angles and encoder ticks, calibration, the tricycle, and the questions on DoF
and constraints.

Each question is one record at the end (:data:`ASSIGNMENT`): its case builder and its
mistakes, defined above it.
"""

import inspect

import numpy as np

from solutions.diffdrive import EPUCK
from solutions import diffdrive, steered

from .mistake import DEGREES_HINT, SIN_COS_HINT, Mistake, letters
from .question import HEADING, PUBLIC, TOLERANCE_HAND, Assignment, function, values

R_E, D_E = EPUCK.wheel_radius, EPUCK.axle_length
"""The e-puck's wheel radius and axle length (m)."""
POSE, VELOCITY = ("x", "y", "theta"), ("x_dot", "y_dot", "theta_dot")
"""The entries of a pose and of a velocity, for the feedback."""

# ----------------------------------------------------------------------------- mistakes


def _rear_driven(v, alpha, L):
    """The rear-driven car's [v, v tan(alpha) / L] (a zero L gives inf, as the student's would)."""
    v = np.asarray(v, float)
    with np.errstate(divide="ignore"):
        return np.stack(np.broadcast_arrays(v, v * np.tan(alpha) / L), axis=-1)


def _trace_end(segments, L):
    """Where the tricycle of a trace ends (with the wheelbase ``L``: 1 leaves it out)."""
    return steered.tricycle_trace(segments, L)[-1]


def _trace_without_heading(segments, L):
    """The tricycle trace with every leg along the world's x axis (the heading still summed)."""
    return np.array(
        [sum(v * np.cos(a) * t for v, a, t in segments), 0.0, _trace_end(segments, L)[2]]
    )


def _front_wheel(pose, L):
    return np.array([pose[0] + L * np.cos(pose[2]), pose[1] + L * np.sin(pose[2]), pose[2]])


def _not_rotated(xi_R, theta):
    return np.broadcast_to(
        np.asarray(xi_R, float), np.broadcast_shapes(np.shape(xi_R), np.shape(theta) + (3,))
    ).copy()


def _increments(dphi_l, dphi_r, r, d, ds_factor=1.0, r_in_turn=True):
    """(ds, dtheta) of each step, with the factor 1/2 or the r of the turn possibly wrong."""
    ds, dtheta = diffdrive._increments(dphi_l, dphi_r, r, d)
    return ds * ds_factor, dtheta if r_in_turn else dtheta / np.asarray(r, float)


def _moved(ds, dtheta, theta, method, heading="start", swap_xy=False):
    """(dx, dy) of each step; ``heading``: "start" (right), "end" (the end of the step used for
    the step), "negated" (rotated by -theta), "none" (not rotated)."""
    if heading == "end":
        dx, dy = diffdrive._displacement(ds, dtheta, theta + dtheta, "euler")
    elif heading in ("chord at start", "chord at end", "sinc unnormalised"):
        chord = ds * (
            np.sinc(dtheta / (2 * np.pi)) if heading != "sinc unnormalised" else np.sinc(dtheta / 2)
        )
        turn = {"chord at start": 0.0, "chord at end": 1.0, "sinc unnormalised": 0.5}[heading]
        dx, dy = chord * np.cos(theta + turn * dtheta), chord * np.sin(theta + turn * dtheta)
    else:
        sign = {"start": 1, "negated": -1, "none": 0}[heading]
        dx, dy = diffdrive._displacement(ds, sign * dtheta, sign * theta, method)
    return (dy, dx) if swap_xy else (dx, dy)


def _step_variant(ds_factor=1.0, r_in_turn=True, **moved):
    """odometry_step with one of the usual mistakes (see :func:`_increments`, :func:`_moved`)."""

    def wrong(pose, dphi_l, dphi_r, r, d, method="euler"):
        pose = np.asarray(pose, float)
        ds, dtheta = _increments(dphi_l, dphi_r, r, d, ds_factor, r_in_turn)
        dx, dy = _moved(ds, dtheta, pose[..., 2], method, **moved)
        return pose + np.stack(np.broadcast_arrays(dx, dy, dtheta), axis=-1)

    return wrong


def _integrate_variant(ds_factor=1.0, r_in_turn=True, **moved):
    """integrate_odometry with one of the usual mistakes (same changes as :func:`_step_variant`)."""

    def wrong(dphi_l, dphi_r, r, d, pose0=(0.0, 0.0, 0.0), method="exact"):
        ds, dtheta = _increments(
            np.asarray(dphi_l, float), np.asarray(dphi_r, float), r, d, ds_factor, r_in_turn
        )
        pose0 = np.asarray(pose0, float)
        poses = np.empty((ds.size + 1, 3))
        poses[:, 2] = pose0[2] + np.concatenate([[0.0], np.cumsum(dtheta)])
        dx, dy = _moved(ds, dtheta, poses[:-1, 2], method, **moved)
        poses[:, 0] = pose0[0] + np.concatenate([[0.0], np.cumsum(dx)])
        poses[:, 1] = pose0[1] + np.concatenate([[0.0], np.cumsum(dy)])
        return poses

    return wrong


def _odometry_mistakes(variant, each):
    """The mistakes shared by odometry_step and integrate_odometry (``each``: "the" or "each")."""
    return [
        Mistake(
            "not rotated",
            f"{each} step's displacement must be rotated into the inertial "
            "frame by the heading theta",
            variant(heading="none"),
        ),
        Mistake(
            "rotated by -theta",
            f"{each} step's displacement is rotated by the heading "
            "theta, not by -theta (rotz(theta), not its transpose)",
            variant(heading="negated"),
        ),
        Mistake(
            "heading at the end of the step",
            f"{each} step moved along the heading it ends "
            "with; Euler uses the heading at the START of the step (theta before adding "
            "dtheta)",
            variant(heading="end"),
        ),
        Mistake(
            "sin and cos swapped",
            "dx and dy are swapped: at heading 0 the robot moves along x",
            variant(swap_xy=True),
        ),
        Mistake(
            "missing 1/2",
            "the centre travels the MEAN of the two wheels' distances, not their sum",
            variant(ds_factor=2.0),
        ),
        Mistake(
            "r left out of the turn",
            "the turn comes from the difference of the "
            "distances the rims travel (in m): the wheel radius r is missing",
            variant(r_in_turn=False),
        ),
        Mistake(
            "exact, heading at the start",
            "method='exact' moves along the chord at the "
            "heading halfway through the turn, not the heading it starts with",
            variant(heading="chord at start"),
        ),
        Mistake(
            "exact, heading at the end",
            "method='exact' moves along the chord at the "
            "heading halfway through the turn, not the heading it ends with",
            variant(heading="chord at end"),
        ),
        Mistake(
            "np.sinc is normalised",
            "np.sinc is the normalised sinc, with pi inside its sine: "
            "check what you pass it against the chord factor of the chapter",
            variant(heading="sinc unnormalised"),
        ),
    ]


def _euler_for_exact(ref):
    """The Euler update where method='exact' was asked for (the method argument ignored)."""

    def wrong(*a, **k):
        if _method(ref, a, k) != "exact":  # another method: a different mistake (or none)
            raise ValueError("not this mistake")
        k = dict(k, method="euler")
        return ref(*a[:5], **k)  # method is the sixth argument of both odometry functions

    return wrong


# Where the wheel arguments (left, then right) and the axle length d sit in each signature.
_WHEELS_AT = {"body_velocity": 0, "odometry_step": 1, "integrate_odometry": 0}


_AXLE_AT = {"body_velocity": 3, "odometry_step": 4, "integrate_odometry": 3}


def _swap_wheels(ref):
    def wrong(*a, **k):
        a, i = list(a), _WHEELS_AT[ref.__name__]
        a[i], a[i + 1] = a[i + 1], a[i]
        return ref(*a, **k)

    return wrong


def _call_axle(ref, factor, a, k):
    i = _AXLE_AT[ref.__name__]
    a[i] = a[i] * factor
    return ref(*a, **k)


def _axle_mistakes(ref):
    return [
        Mistake(
            "half axle",
            "theta_dot is twice too large: d is the full distance between the "
            "wheels, do not halve it",
            lambda *a, **k: _call_axle(ref, 0.5, list(a), k),
        ),
        Mistake(
            "double axle",
            "theta_dot is half the expected value: divide by d, the full axle length, not by 2 d",
            lambda *a, **k: _call_axle(ref, 2.0, list(a), k),
        ),
        Mistake(
            "turn sign",
            "the turn has the wrong sign: a faster right wheel turns the robot "
            "left, counter-clockwise (the wheels swapped, or the difference taken the other "
            "way round)",
            _swap_wheels(ref),
        ),
    ]


def _body_velocity_scaled(x_factor, turn_factor):
    """body_velocity with x_dot times ``x_factor`` and theta_dot times ``turn_factor`` (None:
    divided by r, i.e. r left out)."""

    def wrong(phi_dot_l, phi_dot_r, r, d):
        out = diffdrive.body_velocity(phi_dot_l, phi_dot_r, r, d).copy()
        out[..., 0] *= x_factor
        out[..., 2] *= turn_factor if turn_factor is not None else 1 / np.asarray(r, float)
        return out

    return wrong


def _wheel_rule(v, omega, r, d, axle=1.0, divide_r=True):
    """(phi_dot_l, phi_dot_r) by a (possibly wrong) rule: ``axle`` scales d, ``divide_r`` False
    gives the wheels' rim speeds in m/s."""
    half = omega * axle * d / 2
    scale = r if divide_r else 1.0
    with np.errstate(divide="ignore", invalid="ignore"):  # r = 0: a bad-input case, inf as typed
        return [(v - half) / scale, (v + half) / scale]


def _wheel_speeds_by(swapped=False, **rule):
    """wheel_speeds by a (possibly wrong) :func:`_wheel_rule`, the wheels swapped if asked."""

    def wrong(v, omega, r, d):
        left, right = _wheel_rule(*(np.asarray(x, float) for x in (v, omega, r, d)), **rule)
        return (right, left) if swapped else (left, right)

    return wrong


WHEEL_SPEED_MISTAKES = [
    Mistake(
        "whole axle for each wheel",
        "d is the full distance between the two wheels; how "
        "far is each wheel from the centre the robot turns about?",
        _wheel_speeds_by(axle=2.0),
    ),
    Mistake(
        "wheels swapped",
        "turning left (counter-clockwise) needs the RIGHT wheel faster; for clockwise the left one",
        _wheel_speeds_by(swapped=True),
    ),
    Mistake(
        "not divided by r",
        "these are the rims' speeds in m/s: the wheel speed is "
        "that divided by the wheel radius r (rad/s)",
        _wheel_speeds_by(divide_r=False),
    ),
]
"""The slips of the drive's inverse kinematics, ``(v, omega, r, d) -> (phi_dot_l, phi_dot_r)``:
those of the function question ``wheel_speeds`` and of the value question ``circle_wheels``."""


def _ticks_wrong(scale=2 * np.pi, method="midpoint"):
    """odometry_from_ticks with increments of ``scale * steps / steps_per_rev`` and ``method``."""

    def wrong(
        ticks_l, ticks_r, r, d, steps_per_rev=1000, pose0=(0.0, 0.0, 0.0), method_asked="midpoint"
    ):
        inc = [scale * np.diff(np.asarray(t, float)) / steps_per_rev for t in (ticks_l, ticks_r)]
        return diffdrive.integrate_odometry(*inc, r, d, pose0, method)

    return wrong


def _calibrate_wrong(rolled_factor=0.5, axle_factor=1.0, angle_scale=2 * np.pi):
    """calibrate_drive with the wheel angle sum times ``rolled_factor`` (not 1/2), the axle
    scaled by ``axle_factor``, and ``angle_scale`` radians per revolution."""

    def wrong(straight_ticks, distance, spin_ticks, angle, steps_per_rev=1000):
        (sl, sr), (tl, tr) = np.asarray(straight_ticks, float), np.asarray(spin_ticks, float)
        r = distance / (angle_scale * (sl + sr) / steps_per_rev * rolled_factor)
        with np.errstate(divide="ignore", invalid="ignore"):  # a zero angle: the student's inf
            return r, axle_factor * r * angle_scale * (tr - tl) / steps_per_rev / angle

    return wrong


# ----------------------------------------------------------------------------- midpoint odometry


def _call(ref, a, k):
    """The arguments of a call of the odometry function ``ref``, defaults filled in."""
    bound = inspect.signature(ref).bind(*a, **k)
    bound.apply_defaults()
    return bound


def _method(ref, a, k):
    """The ``method`` a call of ``ref`` asks for (its default if none)."""
    return _call(ref, a, k).arguments["method"]


def _as_method(ref, asked, used):
    """``ref`` computed with method ``used`` where ``asked`` was asked for (other calls: none)."""

    def wrong(*a, **k):
        bound = _call(ref, a, k)
        if bound.arguments["method"] != asked:
            raise ValueError("not this mistake")
        bound.arguments["method"] = used
        return ref(*bound.args, **bound.kwargs)

    return wrong


def _method_mistakes(ref):
    """The mistakes of the method asked for, shared by odometry_step and integrate_odometry."""
    return [
        Mistake(
            "euler for midpoint",
            "this is the Euler update; method='midpoint' moves along "
            "the heading halfway through the step",
            _as_method(ref, "midpoint", "euler"),
        ),
        Mistake(
            "midpoint for exact",
            "this is the midpoint rule; method='exact' follows the "
            "arc: its chord is shorter than the distance travelled along it",
            _as_method(ref, "exact", "midpoint"),
        ),
    ]


MISTAKES = {
    "tricycle_velocity": [
        Mistake(
            "rear-driven formula",
            "here the FRONT wheel drives, along its own direction "
            "turned by alpha: only part of its speed is along the robot's x axis",
            lambda v, a, L: _rear_driven(v, a, L),
        ),
        Mistake(
            "sin and cos swapped",
            "the part of the wheel's speed along x_R goes with the "
            "cosine of the steering angle, the part across with the sine",
            lambda v, a, L: steered.tricycle_velocity(v, np.pi / 2 - np.asarray(a, float), L),
        ),
        Mistake(
            "wheelbase left out",
            "the turn rate is the front wheel's sideways speed over "
            "its distance from the rear axle",
            lambda v, a, L: (
                steered.tricycle_velocity(v, a, L)
                * np.stack(np.broadcast_arrays(1.0, np.asarray(L, float)), -1)
            ),
        ),
        Mistake(
            "degrees", DEGREES_HINT, lambda v, a, L: steered.tricycle_velocity(v, np.radians(a), L)
        ),
    ],
    "body_velocity": _axle_mistakes(diffdrive.body_velocity)
    + [
        Mistake(
            "missing 1/2",
            "the centre moves at the MEAN of the two wheels' rim speeds, not at their sum",
            _body_velocity_scaled(2.0, 1.0),
        ),
        Mistake(
            "r left out of the turn",
            "the turn comes from the difference of the rims' "
            "speeds (in m/s): the wheel radius r is missing",
            _body_velocity_scaled(1.0, None),
        ),
    ],
    "body_to_inertial": [
        Mistake(
            "not rotated",
            "the body velocity is written in the robot's axes; the "
            "answer needs it in the inertial frame's, turned by the heading",
            _not_rotated,
        ),
        Mistake(
            "rotated by -theta",
            "you turned by -theta: the robot's axes are turned by "
            "+theta from the inertial ones, and so is what is written in them",
            lambda xi_R, theta: diffdrive.body_to_inertial(xi_R, -np.asarray(theta, float)),
        ),
        Mistake(
            "sin and cos swapped",
            SIN_COS_HINT,
            lambda xi_R, theta: diffdrive.body_to_inertial(
                xi_R, np.pi / 2 - np.asarray(theta, float)
            ),
        ),
    ],
    "odometry_step": _axle_mistakes(diffdrive.odometry_step)
    + _odometry_mistakes(_step_variant, "the")
    + [
        Mistake(
            "euler for exact",
            "this is the Euler update; method='exact' follows the arc "
            "of the step, whose chord is shorter and turned by half the step's turn",
            _euler_for_exact(diffdrive.odometry_step),
        ),
    ]
    + _method_mistakes(diffdrive.odometry_step),
    "integrate_odometry": _axle_mistakes(diffdrive.integrate_odometry)
    + _odometry_mistakes(_integrate_variant, "each")
    + [
        Mistake(
            "start position left out",
            "the path starts at pose0: add x0 and y0 to the summed displacements",
            lambda dl, dr, r, d, pose0=(0.0, 0.0, 0.0), method="exact": (
                diffdrive.integrate_odometry(
                    dl, dr, r, d, [0.0, 0.0, np.asarray(pose0, float)[2]], method
                )
            ),
        ),
        Mistake(
            "euler for exact",
            "these are Euler steps; method='exact' (the default) follows "
            "the arc of each step, whose chord is shorter and turned by half its turn",
            _euler_for_exact(diffdrive.integrate_odometry),
        ),
    ]
    + _method_mistakes(diffdrive.integrate_odometry),
    "tricycle_trace": [
        Mistake(
            "wheelbase left out",
            "the turn rate is the front wheel's sideways speed over "
            "its distance from the rear axle",
            lambda t: _trace_end(t[0], 1.0),
        ),
        Mistake(
            "degrees",
            "the heading in radians, as every angle in code",
            lambda t: _trace_end(*t) * [1.0, 1.0, 180 / np.pi],
        ),
        Mistake(
            "heading not applied",
            "after the turn the tricycle drives along its new heading, "
            "not along the world's x axis",
            lambda t: _trace_without_heading(*t),
        ),
        Mistake(
            "front wheel tracked",
            "the pose is the rear axle's middle, not the front wheel's position",
            lambda t: _front_wheel(_trace_end(*t), t[1]),
        ),
    ],
    "tricycle_constraints": [
        Mistake(
            "the allowed motion taken as a constraint",
            "a Pfaffian row a(q) says which "
            "velocity is FORBIDDEN (a . q_dot = 0); the tricycle may drive along its x axis",
            lambda rows: letters(
                rows,
                lambda r: r in ("rear no-slip", "front no-slip", "combination", "forward motion"),
            ),
        ),
        Mistake(
            "the turn's part left out",
            "the front wheel sits L ahead of the reference point: "
            "when the tricycle turns, the wheel moves sideways with the turn too",
            lambda rows: letters(
                rows, lambda r: r in ("rear no-slip", "front, turn left out", "combination")
            ),
        ),
        Mistake(
            "a combination is not a constraint",
            "a combination of two constraints that "
            "hold for every motion holds for every motion too",
            lambda rows: letters(rows, lambda r: r in ("rear no-slip", "front no-slip")),
        ),
    ],
    "tricycle_holonomic": [
        Mistake(
            "each constraint removes a DoF",
            "a holonomic constraint confines the pose to a "
            "surface; the tricycle reaches every pose on the floor (chapter: Holonomic or "
            "non-holonomic?)",
            lambda rows: 2,
        ),
        Mistake(
            "the rear wheels' constraint integrable",
            "the rear wheels' constraint is the "
            "e-puck's, which the chapter shows is not integrable",
            lambda rows: 1,
        ),
    ],
    "holonomic": [
        Mistake(
            "every velocity constraint non-holonomic",
            "a constraint on velocities is "
            "holonomic when it integrates to one on positions (a wheel rolling on a rail: "
            "where it is follows from how far it turned)",
            lambda options: letters(options, lambda o: o == "position"),
        ),
        Mistake(
            "reachable means holonomic",
            "reaching every pose (turn, drive, turn) does not "
            "make a constraint holonomic: the e-puck and the car still cannot move sideways, "
            "and where they end depends on the path",
            lambda options: set(options),
        ),
    ],
    "dof_pose": [
        Mistake(
            "ways to drive it counted",
            "count the numbers that say where the robot is on "
            "the floor (x, y and heading), not the ways it can be driven (its motors, or the "
            "directions it can move in at once)",
            lambda data: 2,
        ),
        Mistake(
            "pose in space",
            "on the floor a rigid body has 3 DoF (x, y, heading), not the 6 of a body in space",
            lambda data: 6,
        ),
    ],
    "dof_control": [
        Mistake(
            "pose DoF for controllable DoF",
            "it cannot move sideways: only its inputs "
            "(two wheel speeds; a car's speed and steering) are controllable",
            lambda data: 3,
        ),
    ],
    "circle_wheels": [
        Mistake(m.name, m.hint, lambda c, m=m: np.asarray(m.wrong(*c)).tolist())
        for m in WHEEL_SPEED_MISTAKES
    ]
    + [
        Mistake(
            "omega = v R",
            "on a circle the turn rate is the speed over the radius: a wider circle turns slower",
            lambda c: _wheel_rule(c[0], c[0] * c[0] / c[1] if c[1] else 0.0, *c[2:]),
        ),
    ],
    "odometry_from_ticks": [
        Mistake(
            "steps as radians",
            "encoder readings count steps, not radians: how many steps "
            "make one turn of the wheel, and how many radians is a turn?",
            _ticks_wrong(scale=1000.0),
        ),
        Mistake(
            "revolutions as radians",
            "steps over steps per revolution counts revolutions; how many radians is one?",
            _ticks_wrong(scale=1.0),
        ),
        Mistake(
            "euler for midpoint",
            "this is the Euler update; the midpoint rule moves along the "
            "heading halfway through each step",
            _ticks_wrong(method="euler"),
        ),
    ],
    "wheel_speeds": WHEEL_SPEED_MISTAKES,
    "calibrate_drive": [
        Mistake(
            "sum not halved",
            "the centre travels the mean of the two wheels' distances, not their sum",
            _calibrate_wrong(rolled_factor=1.0),
        ),
        Mistake(
            "half axle",
            "your d is half the one the chapter uses: d is the full distance "
            "between the wheels, and in a spin each wheel is d/2 from the centre",
            _calibrate_wrong(axle_factor=0.5),
        ),
        Mistake(
            "revolutions as radians",
            "steps over steps per revolution counts revolutions; the wheel angle is in radians",
            _calibrate_wrong(angle_scale=1.0),
        ),
    ],
}
"""The catalogue of this assignment: wrong versions of its functions, wrong answers to its
value questions (``wrong(data)``, the data its builder computes the answer from)."""


# ----------------------------------------------------------------------------- cases


def _body_velocity(cases):
    cases.add(PUBLIC, 1.0, 1.0, 0.02, 0.05, note="both wheels alike: straight ahead")
    cases.add(PUBLIC, 0.0, 1.0, 0.02, 0.05, note="right wheel only: turning left")
    cases.add(
        PUBLIC,
        np.array([1.0, 0.0]),
        np.array([1.0, 1.0]),
        0.02,
        0.05,
        note="arrays of N wheel speeds give N rows [x_dot, y_dot, theta_dot]",
    )
    cases.add(
        PUBLIC, 1.0, 1.0, 0.02, -0.05, note="the axle length must be positive: raise ValueError"
    )
    for wl, wr in cases.rng.uniform(-6.28, 6.28, (3, 2)):
        cases.add("random", float(wl), float(wr), R_E, D_E)
    cases.add("edge", 3.0, 3.0, R_E, D_E, note="straight driving: theta_dot = 0")
    cases.add("edge", -2.0, 2.0, R_E, D_E, note="turning on the spot: x_dot = 0")
    cases.add("batch", *cases.rng.uniform(-6, 6, (2, 5)), R_E, D_E, points=2)
    cases.add("errors", 1.0, 1.0, 0.0, D_E, note="the wheel radius must be positive (ValueError)")


def _wheel_speeds(cases):
    cases.add(PUBLIC, 0.02, 0.0, 0.02, 0.05, note="straight ahead: both wheels alike")
    cases.add(
        PUBLIC,
        0.0,
        1.0,
        0.02,
        0.05,
        note="turning left on the spot: the wheels turn opposite ways, the right one forwards",
    )
    cases.add(
        PUBLIC,
        np.array([0.02, 0.0]),
        np.array([0.4, -1.0]),
        0.02,
        0.05,
        note="arrays of N (v, omega) give two arrays of N wheel speeds",
    )
    cases.add(
        PUBLIC, 0.02, 0.4, 0.0, 0.05, note="the wheel radius must be positive: raise ValueError"
    )
    for v, omega in zip(cases.rng.uniform(-0.13, 0.13, 3), cases.rng.uniform(-4.0, 4.0, 3)):
        cases.add("random", float(v), float(omega), R_E, D_E)
    cases.add("edge", -0.05, 0.0, R_E, D_E, note="backwards: both wheels turn backwards alike")
    cases.add("edge", 0.05, -1.0, R_E, D_E, note="turning right: the left wheel is the faster")
    cases.add("edge", 0.026, 1.0, R_E, 0.052, note="v = omega d / 2: the left wheel stands still")
    cases.add(
        "batch", cases.rng.uniform(-0.1, 0.1, 5), cases.rng.uniform(-3, 3, 5), R_E, D_E, points=2
    )
    cases.add(
        "batch",
        0.05,
        cases.rng.uniform(-3, 3, 4),
        R_E,
        D_E,
        note="one speed v, N turn rates: v and omega broadcast, N wheel speeds each",
    )
    cases.add("errors", 0.02, 0.4, R_E, -D_E, note="the axle length must be positive (ValueError)")


def _body_to_inertial(cases):
    cases.add(PUBLIC, [1.0, 0.0, 0.5], np.pi / 2)
    cases.add(PUBLIC, [0.1, 0.0, -0.2], 0.3)
    cases.add(
        PUBLIC,
        np.array([[1.0, 0.0, 0.5], [0.1, 0.0, -0.2]]),
        np.array([np.pi / 2, 0.3]),
        note="a batch: N velocities (N, 3) and N headings give N rows",
    )
    for th in cases.angles(3):
        cases.add(
            "random",
            [float(cases.rng.uniform(-0.2, 0.2)), 0.0, float(cases.rng.normal())],
            float(th),
        )
    cases.add("edge", [0.1, 0.0, 0.0], 0.0, note="heading 0: the frames agree")
    cases.add("edge", [0.1, 0.0, 0.3], -2.0, note="a negative heading")
    cases.add("edge", [0.1, 0.0, 0.3], 9.0, note="a heading beyond 2 pi")
    cases.add("batch", cases.rng.normal(size=(5, 3)), cases.angles(5), points=2)


def _odometry_step(cases):
    pose = [0.1, -0.2, 0.6]
    cases.add(PUBLIC, [0.0, 0.0, 0.0], 1.0, 1.0, 0.02, 0.05, note="Euler, straight ahead")
    cases.add(PUBLIC, pose, 0.5, 0.9, R_E, D_E, note="Euler: heading at the start of the step")
    cases.add(
        PUBLIC,
        pose,
        0.5,
        0.9,
        R_E,
        D_E,
        method="exact",
        note="exact: the chord of the arc, heading theta + dtheta/2",
    )
    cases.add(
        PUBLIC,
        pose,
        0.5,
        0.5,
        R_E,
        D_E,
        method="exact",
        note="exact, driving straight (dtheta = 0): no division by zero",
    )
    cases.add(
        PUBLIC,
        np.array([[0.0, 0.0, 0.0], pose]),
        np.array([1.0, 0.5]),
        np.array([1.0, 0.9]),
        R_E,
        D_E,
        method="exact",
        note="a batch: N poses (N, 3) and N increments give N poses",
    )
    cases.add(
        PUBLIC,
        pose,
        0.1,
        0.1,
        R_E,
        D_E,
        method="runge-kutta",
        note="method must be 'euler', 'midpoint' or 'exact': raise ValueError for anything else",
    )
    for _ in range(2):
        p = [*cases.rng.normal(size=2), float(cases.angles())]
        cases.add("euler", p, *cases.rng.uniform(-0.4, 0.4, 2), R_E, D_E)
    for _ in range(2):
        p = [*cases.rng.normal(size=2), float(cases.angles())]
        cases.add("exact", p, *cases.rng.uniform(-0.4, 0.4, 2), R_E, D_E, method="exact")
    cases.add(
        "edge",
        pose,
        0.3,
        0.3,
        R_E,
        D_E,
        method="exact",
        note="straight driving (dtheta = 0) with method='exact': no division by zero",
    )
    cases.add("edge", pose, -0.3, 0.3, R_E, D_E, method="exact", note="turning on the spot")
    cases.add("edge", [0.0, 0.0, -7.0], 0.2, 0.4, R_E, D_E, note="a heading beyond -2 pi")
    cases.add(
        "batch",
        np.column_stack([cases.rng.normal(size=(5, 2)), cases.angles(5)]),
        *cases.rng.uniform(-0.4, 0.4, (2, 5)),
        R_E,
        D_E,
        method="exact",
        points=2,
    )
    cases.add(
        "errors",
        pose,
        0.1,
        0.1,
        R_E,
        D_E,
        method="rk4",
        note="method must be 'euler', 'midpoint' or 'exact': raise ValueError for anything else",
    )
    for _ in range(2):
        p = [*cases.rng.normal(size=2), float(cases.angles())]
        cases.add(
            "midpoint",
            p,
            *cases.rng.uniform(-0.4, 0.4, 2),
            R_E,
            D_E,
            method="midpoint",
            note="midpoint: a straight step of length ds along the heading theta + dtheta/2",
        )


def _integrate_odometry(cases):
    cases.add(PUBLIC, [1.0, 1.0], [1.0, 1.0], 0.02, 0.05, note="N steps give N + 1 poses")
    cases.add(PUBLIC, [0.2, 0.2, 0.2], [0.4, 0.4, 0.4], R_E, D_E, note="a left curve, exact arcs")
    cases.add(
        PUBLIC,
        [0.1, 0.2, 0.3],
        [0.1, 0.2],
        0.02,
        0.05,
        note="dphi_l and dphi_r must have the same length: raise ValueError",
    )
    n = 25
    cases.add("random", *cases.rng.uniform(0, 0.4, (2, n)), R_E, D_E)
    cases.add("random", *cases.rng.uniform(-0.4, 0.4, (2, n)), R_E, D_E, pose0=[0.5, -0.3, 2.0])
    cases.add("euler", *cases.rng.uniform(0, 0.4, (2, n)), R_E, D_E, method="euler")
    cases.add("edge", np.full(10, 0.3), np.full(10, 0.3), R_E, D_E, note="straight driving")
    cases.add("edge", np.full(10, -0.3), np.full(10, 0.3), R_E, D_E, note="turning on the spot")
    cases.add(
        "edge",
        np.full(40, 0.1),
        np.full(40, 0.5),
        R_E,
        D_E,
        pose0=[0.0, 0.0, -7.0],
        note="more than a full circle, starting at a heading beyond -2 pi",
    )
    cases.add(
        "errors",
        [0.1, 0.2],
        [0.1],
        R_E,
        D_E,
        note="dphi_l and dphi_r must have the same length: raise ValueError",
    )
    cases.add(
        "errors",
        [0.1, 0.2],
        [0.1, 0.3],
        R_E,
        D_E,
        method="rk4",
        note="method must be 'euler', 'midpoint' or 'exact': raise ValueError for anything else",
    )
    cases.add(
        "midpoint",
        *cases.rng.uniform(-0.4, 0.4, (2, n)),
        R_E,
        D_E,
        method="midpoint",
        pose0=[0.2, 0.1, 1.0],
        note="midpoint steps: heading theta + dtheta/2, length ds",
    )


CONSTRAINTS = {  # what kind of constraint each option of the holonomic question is
    "A": "position",  # 2R arm with its tip held at a fixed point: an equation on q1, q2
    "B": "nonintegrable",  # e-puck: no sideways motion, y_dot_R = 0
    "C": "integrable",  # wheel on a straight rail without slipping: x_dot = r phi_dot
    "D": "nonintegrable",  # car: no sideways sliding
    "E": "position",  # bead on a circular wire: x^2 + y^2 = R^2
    "F": "integrable",  # e-puck heading: theta_dot = r (phi_dot_r - phi_dot_l) / d
}
"""The constraints of the holonomic question: holonomic unless their velocity form does not
integrate to an equation on positions and angles."""


CONSTRAINTS_PRACTICE = {  # the same, for its practice (holonomic_practice)
    "G": "position",  # pendulum bob on a rigid rod of length l: x^2 + y^2 = l^2
    "H": "nonintegrable",  # ice skate: no sideways motion, -x_dot sin(theta) + y_dot cos(theta) = 0
    "I": "integrable",  # cart on a straight rail along x: y_dot = 0
    "J": "integrable",  # two gears in mesh: r1 theta1_dot = r2 theta2_dot
}


def _holonomic_letters(constraints):
    return {k for k, v in constraints.items() if v != "nonintegrable"}


def _holonomic(cases):
    practice = CONSTRAINTS_PRACTICE
    cases.practice("holonomic_practice", _holonomic_letters(practice), practice, "holonomic")
    cases.value(PUBLIC, "holonomic", None, form={"type": "choices", "options": sorted(CONSTRAINTS)})
    cases.value(
        "holonomic",
        "holonomic",
        _holonomic_letters(CONSTRAINTS),
        CONSTRAINTS,
        points=9,
    )


def _mobile_dof(cases):
    count = {"type": "count", "low": 0, "high": 20}
    for robot in ("epuck", "car"):
        cases.value(PUBLIC, f"dof_{robot}", None, form=count, points=0.5)
        cases.value(PUBLIC, f"controls_{robot}", None, form=count, points=0.5)
    for robot in ("epuck", "car"):
        cases.value(robot, f"dof_{robot}", 3, mistakes="dof_pose", points=2)  # x, y, heading
        cases.value(robot, f"controls_{robot}", 2, mistakes="dof_control", points=2)


CIRCLE_PRACTICE = (0.2, 0.1)


CIRCLE_HIDDEN = (-0.5, 0.05)
"""(signed radius in m, positive turning left; speed in m/s) of the circle_wheels questions."""


def _wheels_for(radius, v):
    """(phi_dot_l, phi_dot_r) for a circle: the reference forward map inverted (it is linear)."""
    from solutions import diffdrive

    M = np.column_stack(
        [
            diffdrive.body_velocity(1.0, 0.0, R_E, D_E)[[0, 2]],
            diffdrive.body_velocity(0.0, 1.0, R_E, D_E)[[0, 2]],
        ]
    )
    return np.linalg.solve(M, [v, v / radius])


def _circle(radius, v):
    """(wheel speeds, the data of the circle_wheels mistakes) of the circle (radius, speed v)."""
    return _wheels_for(radius, v), (v, v / radius, R_E, D_E)


def _circle_wheels(cases):
    hand = dict(TOLERANCE_HAND)
    cases.practice("circle_wheels_practice", *_circle(*CIRCLE_PRACTICE), "circle_wheels", hand)
    cases.value(PUBLIC, "circle_wheels_cw", None, form={"type": "numbers", "length": 2})
    cases.value(
        "cw",
        "circle_wheels_cw",
        *_circle(*CIRCLE_HIDDEN),
        mistakes="circle_wheels",
        points=4,
        compare=hand,
    )


L_TRICYCLE = 0.4
"""Wheelbase (m) of the tricycle of tricycle_velocity."""


def _tricycle_velocity(cases):
    cases.add(PUBLIC, 0.5, 0.0, L_TRICYCLE, note="the front wheel straight: straight ahead")
    cases.add(PUBLIC, 0.5, 0.6, L_TRICYCLE)
    cases.add(
        PUBLIC,
        np.array([0.5, -0.3]),
        np.array([0.6, 1.2]),
        L_TRICYCLE,
        note="arrays of N wheel speeds and angles give N rows [v, omega]",
    )
    cases.add(PUBLIC, 0.5, 0.6, 0.0, points=0.5, note="the wheelbase must be positive: ValueError")
    for v, alpha in zip(cases.rng.uniform(-1, 1, 3), cases.angles(3, -np.pi / 2, np.pi / 2)):
        cases.add("random", float(v), float(alpha), L_TRICYCLE)
    cases.add(
        "edge", 0.3, np.pi / 2, L_TRICYCLE, note="the wheel turned across: a turn on the spot"
    )
    cases.add("edge", -0.4, -0.8, 1.2, note="backwards, steered right, a longer wheelbase")
    cases.add(
        "batch", cases.rng.uniform(-1, 1, 4), cases.angles(4, -1.5, 1.5), L_TRICYCLE, points=0.5
    )


ROWS = {  # the rows a(q) of the tricycle_constraints question: (what it is, a(theta, alpha, L))
    "A": ("rear no-slip", lambda th, a, L: [-np.sin(th), np.cos(th), 0.0]),
    "B": ("front no-slip", lambda th, a, L: [-np.sin(th + a), np.cos(th + a), L * np.cos(a)]),
    "C": ("forward motion", lambda th, a, L: [np.cos(th), np.sin(th), 0.0]),
    "D": ("front, turn left out", lambda th, a, L: [-np.sin(th + a), np.cos(th + a), 0.0]),
    "E": (
        "combination",
        lambda th, a, L: [np.sin(a) * np.cos(th), np.sin(a) * np.sin(th), -L * np.cos(a)],
    ),
    "F": ("no turning", lambda th, a, L: [0.0, 0.0, 1.0]),
}
"""The options of tricycle_constraints; the answer is computed, not typed (see below)."""


def _holds_for_every_motion(row, samples=200):
    """True if ``a(q) . q_dot = 0`` on random tricycle motions of the reference."""
    from solutions.steered import tricycle_velocity

    rng = np.random.default_rng(7)
    for th, a, v, L in zip(*rng.uniform([-3, -1.5, -1, 0.2], [3, 1.5, 1, 2], (samples, 4)).T):
        speed, omega = tricycle_velocity(v, a, L)
        q_dot = [speed * np.cos(th), speed * np.sin(th), omega]
        if abs(np.dot(row(th, a, L), q_dot)) > 1e-9:
            return False
    return True


def _tricycle_constraints(cases):
    kinds = {k: kind for k, (kind, _) in ROWS.items()}
    cases.value(
        PUBLIC, "tricycle_constraints", None, form={"type": "choices", "options": sorted(ROWS)}
    )
    cases.value(
        "tricycle_constraints",
        "tricycle_constraints",
        {k for k, (_, row) in ROWS.items() if _holds_for_every_motion(row)},
        kinds,
        points=6,
    )
    cases.value(PUBLIC, "tricycle_holonomic", None, form={"type": "count", "low": 0, "high": 6})
    cases.value(
        "tricycle_holonomic", "tricycle_holonomic", 0, kinds, points=3
    )  # chapter's argument


TRICYCLE_TRACE = ((0.5, 0.0, 2.0), (0.5, np.pi / 2, 1.0), (0.5, 0.0, 2.0))


TRICYCLE_L = 0.5
"""The tricycle_trace question: (front wheel speed m/s, steering angle rad, seconds) per
segment, from the pose (0, 0, 0), wheelbase 0.5 m."""


TRICYCLE_PRACTICE = ((0.5, 0.0, 1.0), (0.5, np.pi / 2, 2.0), (0.5, 0.0, 1.0))
"""Its practice, on the same tricycle."""


def _tricycle_trace(cases):
    from solutions.steered import tricycle_trace

    cases.practice(
        "tricycle_trace_practice",
        tricycle_trace(TRICYCLE_PRACTICE, TRICYCLE_L)[-1],
        (TRICYCLE_PRACTICE, TRICYCLE_L),
        "tricycle_trace",
        dict(TOLERANCE_HAND, angle_index=[2]),
    )
    cases.value(PUBLIC, "tricycle_trace", None, form={"type": "numbers", "length": 3})

    cases.value(
        "tricycle_trace",
        "tricycle_trace",
        tricycle_trace(TRICYCLE_TRACE, TRICYCLE_L)[-1],
        (TRICYCLE_TRACE, TRICYCLE_L),
        points=8,
        compare=dict(TOLERANCE_HAND, angle_index=[2]),
    )


def _odometry_from_ticks(cases):
    cases.add(
        PUBLIC,
        [0, 500, 1000],
        [0, 500, 1000],
        0.02,
        0.05,
        note="straight: N readings give N poses, the first one pose0",
    )
    cases.add(PUBLIC, [0, 100, 200, 300], [0, 300, 600, 900], R_E, D_E, note="a left curve")
    cases.add(
        PUBLIC,
        [0, 10, 20],
        [0, 10],
        R_E,
        D_E,
        note="ticks_l and ticks_r must have the same length: raise ValueError",
    )
    for _ in range(2):
        tl, tr = np.cumsum(cases.rng.integers(0, 60, (2, 30)), axis=1)
        cases.add("random", tl, tr, R_E, D_E)
    tl, tr = np.cumsum(cases.rng.integers(-40, 40, (2, 30)), axis=1)
    cases.add("random", tl, tr, R_E, D_E, 1000, [0.3, -0.2, 2.5], note="from a given pose0")
    cases.add(
        "edge",
        np.full(5, 1234),
        np.full(5, 1234),
        R_E,
        D_E,
        note="readings that do not change: the robot stands still (the totals need not start at 0)",
    )
    cases.add(
        "edge", np.arange(0, 500, 50), np.arange(0, -500, -50), R_E, D_E, note="turning on the spot"
    )
    cases.add(
        "edge",
        np.arange(0, 4000, 400),
        np.arange(0, 4000, 400),
        R_E,
        D_E,
        4000,
        note="another encoder: 4000 steps per revolution",
    )
    cases.add(
        "errors",
        [0, 10, 20],
        [0, 10],
        R_E,
        D_E,
        note="ticks_l and ticks_r must have the same length: raise ValueError",
    )


def _drive(r, d, straight, spin):
    """(distance, angle) that the model robot of radius r, axle d gives for these tick pairs."""
    from solutions import diffdrive

    phi = diffdrive.ticks_to_radians(np.asarray([straight, spin], float))
    return r * phi[0].sum() / 2, r * (phi[1, 1] - phi[1, 0]) / d


def _calibrate_drive(cases):
    dist, angle = _drive(R_E, D_E, (1000, 1000), (-1000, 1000))
    cases.add(
        PUBLIC,
        (1000, 1000),
        dist,
        (-1000, 1000),
        angle,
        note="one revolution straight, then 1000 steps back and forth",
    )
    cases.add(PUBLIC, (2000, 2000), 0.26, (-1500, 1500), np.radians(840.0))
    cases.add(
        PUBLIC,
        (1000, 1000),
        0.13,
        (-1000, 1000),
        -5.0,
        note="spin_ticks and angle turn opposite ways: raise ValueError",
    )
    for _ in range(3):
        r, d = cases.rng.uniform(0.019, 0.022), cases.rng.uniform(0.05, 0.055)
        straight, spin = (int(n) for n in cases.rng.integers(800, 4000, 2))
        dist, angle = _drive(r, d, (straight, straight), (-spin, spin))
        cases.add("random", (straight, straight), dist, (-spin, spin), angle)
    dist, angle = _drive(R_E, D_E, (1990, 2010), (-1200, 1180))
    cases.add(
        "edge",
        (1990, 2010),
        dist,
        (-1200, 1180),
        angle,
        note="real drives: the wheels never count exactly alike",
    )
    dist, angle = _drive(R_E, D_E, (1000, 1000), (1000, -1000))
    cases.add(
        "edge", (1000, 1000), dist, (1000, -1000), angle, note="a spin to the right (angle < 0)"
    )
    cases.add(
        "edge", (4000, 4000), 0.5, (-4000, 4000), 10.0, 4000, note="4000 steps per revolution"
    )
    cases.add(
        "errors",
        (1000, 1000),
        0.13,
        (1000, -1000),
        5.0,
        note="spin_ticks and angle turn opposite ways: raise ValueError",
    )
    cases.add(
        "errors",
        (1000, 1000),
        0.13,
        (0, 0),
        1.0,
        note="a spin of no steps measures nothing: raise ValueError",
    )
    cases.add(
        PUBLIC,
        (1000, 1000),
        0.13,
        (-1000, 1000),
        0.0,
        note="a spin by no angle measures nothing: raise ValueError",
    )


ASSIGNMENT = Assignment(
    "odometry",
    "06-odometry",
    diffdrive,
    (
        function("body_velocity", _body_velocity, components=VELOCITY, mistakes=MISTAKES),
        function("body_to_inertial", _body_to_inertial, components=VELOCITY, mistakes=MISTAKES),
        function(
            "odometry_step",
            _odometry_step,
            HEADING,
            components=POSE,
            steps="pose + step",
            mistakes=MISTAKES,
        ),
        function(
            "integrate_odometry",
            _integrate_odometry,
            HEADING,
            components=POSE,
            steps="cumulative",
            mistakes=MISTAKES,
        ),
        values(
            "mobile_dof",
            ["dof_epuck", "controls_epuck", "dof_car", "controls_car"],
            _mobile_dof,
            mistakes=MISTAKES,
            keys=("dof_pose", "dof_control"),
        ),
        values("holonomic", ["holonomic_practice", "holonomic"], _holonomic, MISTAKES),
        function("wheel_speeds", _wheel_speeds, item_ndim=0, mistakes=MISTAKES),
        values(
            "circle_wheels",
            ["circle_wheels_practice", "circle_wheels_cw"],
            _circle_wheels,
            MISTAKES,
            ["circle_wheels"],
        ),
        function("odometry_from_ticks", _odometry_from_ticks, HEADING, mistakes=MISTAKES),
        function("calibrate_drive", _calibrate_drive, item_ndim=0, mistakes=MISTAKES),
        function(
            "tricycle_velocity",
            _tricycle_velocity,
            components=("v", "omega"),
            module=steered,
            asks="apply",
            mistakes=MISTAKES,
        ),
        values(
            "tricycle_trace",
            ["tricycle_trace_practice", "tricycle_trace"],
            _tricycle_trace,
            MISTAKES,
        ),
        values(
            "tricycle_constraints",
            ["tricycle_constraints", "tricycle_holonomic"],
            _tricycle_constraints,
            mistakes=MISTAKES,
        ),
    ),
)
