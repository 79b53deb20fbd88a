"""The usual mistakes, as wrong versions of the graded functions (instructor side).

Each :class:`Mistake` computes what a student who made that mistake would return, built from the
reference. The case generator (:mod:`grader.cases`) evaluates them on every case, so feedback can
say "likely mistake: ..." by matching a student's answer against these values; the hint never
shows reference code.

>>> [m.name for m in MISTAKES["rotz"]]
['transpose', 'degrees', 'sin and cos swapped']
"""

import inspect
from dataclasses import dataclass
from collections.abc import Callable

import numpy as np

from solutions import arm2r, diffdrive, frames, mobility, rotations, scara, steered, transforms


@dataclass(frozen=True)
class Mistake:
    """A named mistake: ``wrong(*args, **kwargs)`` returns what that mistake returns."""

    name: str
    hint: str
    wrong: Callable


def _swap_last(M):
    return np.swapaxes(M, -1, -2)


def _transposed(ref):
    return lambda *a, **k: _swap_last(ref(*a, **k))


def _angle_in_degrees(ref):
    return lambda theta, *a, **k: ref(np.radians(theta), *a, **k)


# Where the minus sign of each elementary rotation sits (row, column): on the sine above the
# diagonal for rot2d, rotx and rotz, below it for roty.
_MINUS_AT = {"rot2d": (0, 1), "rotz": (0, 1), "rotx": (1, 2), "roty": (2, 0)}


def transpose_hint(function):
    """The hint for a transposed elementary rotation, with where *its* minus sign belongs.

    >>> transpose_hint("roty").endswith("row 2, column 0)")
    True
    """
    row, col = _MINUS_AT[function]
    return ("your matrix is the transpose of the expected one: the passive rotation instead of the "
            "active one, or the angle with the opposite sign (for " + function + " the minus sign "
            f"belongs on the sine at row {row}, column {col})")


DEGREES_HINT = ("the angle was treated as degrees; all angles in code are radians (do not call "
                "np.radians/np.deg2rad on them)")
SIN_COS_HINT = ("sin and cos are swapped: the result is the value at pi/2 - theta; the cosine "
                "goes on the diagonal (x uses cos, y uses sin)")


def _at_angle(ref, change):
    """``ref`` with its first argument (an angle) replaced by ``change(angle)``."""
    return lambda theta, *a, **k: ref(change(np.asarray(theta, float)), *a, **k)


def _rotation_mistakes(ref):
    return [Mistake("transpose", transpose_hint(ref.__name__), _transposed(ref)),
            Mistake("degrees", DEGREES_HINT, _angle_in_degrees(ref)),
            Mistake("sin and cos swapped", SIN_COS_HINT, _at_angle(ref, lambda t: np.pi / 2 - t))]


def _fk_q2_for_sum(q1, q2, l1, l2):
    q1, q2 = np.asarray(q1, float), np.asarray(q2, float)
    return np.stack(np.broadcast_arrays(l1 * np.cos(q1) + l2 * np.cos(q2),
                                        l1 * np.sin(q1) + l2 * np.sin(q2), q1 + q2), axis=-1)


def _fk_theta_q2(q1, q2, l1, l2):
    out = arm2r.fk_2r(q1, q2, l1, l2).copy()
    out[..., 2] = np.broadcast_to(q2, out[..., 2].shape)
    return out


def _joints_q2_for_sum(q1, q2, l1, l2):
    out = arm2r.joint_positions_2r(q1, q2, l1, l2).copy()
    elbow = out[..., 1, :]
    q2 = np.broadcast_to(np.asarray(q2, float), elbow.shape[:-1])
    out[..., 2, :] = elbow + np.stack([l2 * np.cos(q2), l2 * np.sin(q2)], axis=-1)
    return out


def _ik_other_branch(px, py, l1, l2, elbow="down", unreachable="raise"):
    return arm2r.ik_2r(px, py, l1, l2, "up" if elbow == "down" else "down", unreachable)


# ----------------------------------------------------------------------------- the planar 3R arm

def _fk_3r_variant(q1, q2, q3, l1, l2, l3, absolute=False, phi_q3=False, tool=True):
    """fk_3r with a mistake: joint angles used as ``absolute`` link directions, the tool angle
    taken as q3 alone (``phi_q3``), or the tool link left out (``tool`` False)."""
    q1, q2, q3 = (np.asarray(q, float) for q in (q1, q2, q3))
    a1, a2, a3 = (q1, q2, q3) if absolute else (q1, q1 + q2, q1 + q2 + q3)
    reach = l3 if tool else 0.0
    px = l1 * np.cos(a1) + l2 * np.cos(a2) + reach * np.cos(a3)
    py = l1 * np.sin(a1) + l2 * np.sin(a2) + reach * np.sin(a3)
    phi = q3 if phi_q3 or absolute else a3
    return np.stack(np.broadcast_arrays(px, py, phi), axis=-1)


def _ik_3r_variant(px, py, phi, l1, l2, l3, elbow="down", wrist=-1.0, q3_is_phi=False):
    """ik_3r with a mistake: the 2R target at ``p + wrist l3 (cos phi, sin phi)`` (right: -1;
    the tool tip itself: 0; the wrong side: +1), or q3 returned as phi (``q3_is_phi``)."""
    phi = np.asarray(phi, float)
    q1, q2 = arm2r.ik_2r(px + wrist * l3 * np.cos(phi), py + wrist * l3 * np.sin(phi), l1, l2,
                         elbow)
    q3 = phi if q3_is_phi else np.pi - np.mod(np.pi - (phi - q1 - q2), 2 * np.pi)
    return np.stack(np.broadcast_arrays(q1, q2, q3), axis=-1)


# ----------------------------------------------------------------------------- rotation sequences

def _sequence_as(steps, kind, swap=False):
    """The sequence with every turn taken about ``kind`` axes, or with fixed and moving swapped."""
    flip = {"fixed": "moving", "moving": "fixed"}
    return rotations.turn_sequence([(flip[k] if swap else kind, axis, angle)
                                    for k, axis, angle in steps])


def _sequence_in_degrees(steps):
    return rotations.turn_sequence([(k, axis, np.degrees(a)) for k, axis, a in steps])


def _rpy_by_atan(R):
    roll, pitch, yaw = rotations.rpy_angles(R)
    R = np.asarray(R, float)
    return np.array([np.arctan(R[2, 1] / R[2, 2]), pitch, np.arctan(R[1, 0] / R[0, 0])])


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
    return np.array([sum(v * np.cos(a) * t for v, a, t in segments), 0.0,
                     _trace_end(segments, L)[2]])


def _front_wheel(pose, L):
    return np.array([pose[0] + L * np.cos(pose[2]), pose[1] + L * np.sin(pose[2]), pose[2]])


def _scara_q2_absolute(q1, q2, d3, q4, a1, a2, h):
    """fk_scara with link 2 (and the tool) turned by q2 from x_0, not by q1 + q2."""
    T = scara.fk_scara(q1, q2, d3, q4, a1, a2, h).copy()
    q1, q2 = np.asarray(q1, float), np.asarray(q2, float)
    T[..., 0, 3] = a1 * np.cos(q1) + a2 * np.cos(q2)
    T[..., 1, 3] = a1 * np.sin(q1) + a2 * np.sin(q2)
    T[..., :3, :3] = rotations.rotz(q2 + np.asarray(q4, float))
    return T


def _rotation_block_transposed(T):
    T = np.array(T, float)
    T[..., :3, :3] = np.swapaxes(T[..., :3, :3], -1, -2)
    return T


def _jacobian_q2_for_sum(q1, q2, l1, l2):
    """The 2R Jacobian of a student whose link 2 points along q2 (not q1 + q2)."""
    q1, q2 = np.broadcast_arrays(np.asarray(q1, float), np.asarray(q2, float))
    return np.stack([np.stack([-l1 * np.sin(q1) - l2 * np.sin(q2), -l2 * np.sin(q2)], -1),
                     np.stack([l1 * np.cos(q1) + l2 * np.cos(q2), l2 * np.cos(q2)], -1)], -2)


def _homogeneous_row(R, p):
    return _swap_last(transforms.homogeneous(_swap_last(R), p))


def _transform_no_translation(T, q):
    T = np.asarray(T, float)
    n = T.shape[-1] - 1  # 3 for 4x4 transforms, 2 for planar 3x3 ones
    return np.einsum("...ij,...j->...i", T[..., :n, :n], q)


def _invert_minus_p(T):
    out = transforms.invert_transform(T)
    n = out.shape[-1] - 1
    out[..., :n, n] = -np.asarray(T, float)[..., :n, n]
    return out


def _invert_plus(T):
    out = transforms.invert_transform(T)
    n = out.shape[-1] - 1
    out[..., :n, n] *= -1
    return out


def _not_rotated(xi_R, theta):
    return np.broadcast_to(np.asarray(xi_R, float),
                           np.broadcast_shapes(np.shape(xi_R), np.shape(theta) + (3,))).copy()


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
        chord = ds * (np.sinc(dtheta / (2 * np.pi)) if heading != "sinc unnormalised"
                      else np.sinc(dtheta / 2))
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
        ds, dtheta = _increments(np.asarray(dphi_l, float), np.asarray(dphi_r, float), r, d,
                                 ds_factor, r_in_turn)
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
        Mistake("not rotated", f"{each} step's displacement must be rotated into the inertial "
                "frame by the heading theta", variant(heading="none")),
        Mistake("rotated by -theta", f"{each} step's displacement is rotated by the heading "
                "theta, not by -theta (rotz(theta), not its transpose)",
                variant(heading="negated")),
        Mistake("heading at the end of the step", f"{each} step moved along the heading it ends "
                "with; Euler uses the heading at the START of the step (theta before adding "
                "dtheta)", variant(heading="end")),
        Mistake("sin and cos swapped", "dx and dy are swapped: dx = ds cos(heading), "
                "dy = ds sin(heading)", variant(swap_xy=True)),
        Mistake("missing 1/2", "the distance of a step is ds = r (dphi_l + dphi_r) / 2: the "
                "factor 1/2 is missing", variant(ds_factor=2.0)),
        Mistake("r left out of the turn", "the heading change is dtheta = r (dphi_r - dphi_l) / d: "
                "the wheel radius r is missing", variant(r_in_turn=False)),
        Mistake("exact, heading at the start", "method='exact' moves along the chord at the "
                "heading halfway through the turn, theta + dtheta/2, not theta",
                variant(heading="chord at start")),
        Mistake("exact, heading at the end", "method='exact' moves along the chord at the "
                "heading halfway through the turn, theta + dtheta/2, not theta + dtheta",
                variant(heading="chord at end")),
        Mistake("np.sinc is normalised", "np.sinc(x) is sin(pi x) / (pi x): the chord factor "
                "sin(u) / u for u = dtheta/2 is np.sinc(dtheta / (2 pi))",
                variant(heading="sinc unnormalised")),
    ]


def _euler_for_exact(ref):
    """The Euler update where method='exact' was asked for (the method argument ignored)."""
    def wrong(*a, **k):
        if _method(ref, a, k) != "exact":  # another method: a different mistake (or none)
            raise ValueError("not this mistake")
        k = dict(k, method="euler")
        return ref(*a[:5], **k)  # method is the sixth argument of both odometry functions
    return wrong


def _orthogonal_only(R, tol=1e-9):
    """is_rotation that checks R^T R = I but not det R = +1 (accepts reflections)."""
    R = np.asarray(R, float)
    ortho, _ = rotations._rotation_defects(R, tol)
    ok = ortho <= tol
    return bool(ok) if ok.ndim == 0 else ok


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
        Mistake("half axle", "theta_dot is twice too large: d is the full distance between the "
                "wheels, do not halve it", lambda *a, **k: _call_axle(ref, 0.5, list(a), k)),
        Mistake("double axle", "theta_dot is half the expected value: divide by d, the full axle "
                "length, not by 2 d", lambda *a, **k: _call_axle(ref, 2.0, list(a), k)),
        Mistake("turn sign", "the turn has the wrong sign: theta_dot = r (phi_dot_r - phi_dot_l) "
                "/ d, right wheel minus left, so a faster right wheel turns left (the wheels "
                "swapped, or the difference taken the other way round)", _swap_wheels(ref)),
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


def _swap_xy(out):
    return out[..., [1, 0, 2]] if out.shape[-1] == 3 else out[..., ::-1]


def _partial_degrees(ref):
    """One joint angle treated as degrees, the other not (a conversion applied to one only)."""
    return [Mistake(f"degrees ({q} only)", f"{q} was converted with np.radians/np.deg2rad (the "
                    "other angle was not): all angles in code are radians already",
                    lambda q1, q2, l1, l2, i=i: ref(*(np.radians(q) if j == i else q
                                                     for j, q in enumerate((q1, q2))), l1, l2))
            for i, q in enumerate(("q1", "q2"))]


def _ik_q1(direction):
    """ik_2r whose q1 uses ``direction(py, px)`` for the direction of the target, not atan2."""
    def wrong(px, py, l1, l2, elbow="down", unreachable="raise"):
        q1, q2 = arm2r.ik_2r(px, py, l1, l2, elbow, unreachable)
        px, py = np.asarray(px, float), np.asarray(py, float)
        with np.errstate(divide="ignore", invalid="ignore"):
            q1 = q1 - np.arctan2(py, px) + direction(py, px)
        return q1, q2
    return wrong


def _ik_q2(change):
    """ik_2r whose q2 is ``change(q2)`` (q1 computed from the right s2, c2)."""
    def wrong(*a, **k):
        q1, q2 = arm2r.ik_2r(*a, **k)
        return q1, change(q2)
    return wrong


MISTAKES = {
    "from_coords": [Mistake("rows as basis", "you combined the rows of B; the basis vectors are "
                            "its columns (p = B @ c)", lambda B, c: frames.from_coords(_swap_last(
                                np.asarray(B, float)), c))],
    "to_coords": [Mistake("no transpose", "coordinates are projections on the basis vectors: "
                          "c = B.T @ p (for an orthonormal basis the inverse is the transpose)",
                          lambda B, p: frames.from_coords(B, p))],
    "rot2d": _rotation_mistakes(rotations.rot2d),
    "rotx": _rotation_mistakes(rotations.rotx),
    "roty": _rotation_mistakes(rotations.roty),
    "rotz": _rotation_mistakes(rotations.rotz),
    "is_rotation": [Mistake("determinant not checked", "an improper rotation (det R = -1: a "
                            "reflection, maybe combined with a rotation) has orthonormal columns "
                            "too: also check det R = +1", _orthogonal_only)],
    "rotation_from_axes": [Mistake("transpose", "you built R_BA (B_i . A_j); R_AB[i, j] = A_i . B_j: "
                                   "columns are B's axes expressed in A",
                                   lambda A, B: rotations.rotation_from_axes(B, A))],
    "homogeneous": [Mistake("translation in the last row", "the translation p goes in the last "
                            "column; the last row is [0, 0, 0, 1]", _homogeneous_row)],
    "transform_point": [Mistake("translation missing", "you rotated the point but did not add the "
                                "translation: Q_A = R Q_B + p", _transform_no_translation)],
    "invert_transform": [
        Mistake("transposed the whole matrix", "only the rotation block is transposed; the "
                "translation of the inverse is -R^T p", lambda T: _swap_last(np.asarray(T, float))),
        Mistake("translation not rotated", "the translation of the inverse is -R^T p, not -p",
                _invert_minus_p),
        Mistake("translation sign", "the translation of the inverse is -R^T p (note the minus)",
                _invert_plus),
    ],
    "fk_2r": [
        Mistake("angle sign", "the arm turns the wrong way: positive joint angles turn "
                "counter-clockwise (check the signs in front of the sines)",
                lambda q1, q2, l1, l2: arm2r.fk_2r(-np.asarray(q1, float), -np.asarray(q2, float),
                                                   l1, l2)),
        Mistake("link lengths missing", "the link lengths are missing: px = l1 cos q1 + "
                "l2 cos(q1 + q2), not cos q1 + cos(q1 + q2)",
                lambda q1, q2, l1, l2: arm2r.fk_2r(q1, q2, 1.0, 1.0)),
        Mistake("q2 for q1 + q2", "the second link's direction is q1 + q2 (angles add along the "
                "chain), not q2", _fk_q2_for_sum),
        Mistake("theta = q2", "the tip's orientation is the second link's direction, which "
                "turns with both joints", _fk_theta_q2),
        Mistake("l1 and l2 swapped", "l1 is the first link (from the base), l2 the second",
                lambda q1, q2, l1, l2: arm2r.fk_2r(q1, q2, l2, l1)),
        Mistake("degrees", DEGREES_HINT,
                lambda q1, q2, l1, l2: arm2r.fk_2r(np.radians(q1), np.radians(q2), l1, l2)),
        *_partial_degrees(arm2r.fk_2r),
        Mistake("q2 left out", "the second link's direction turns with both joints, and so does "
                "the tip's orientation: q2 is missing",
                lambda q1, q2, l1, l2: arm2r.fk_2r(q1, 0 * np.asarray(q2, float), l1, l2)),
        Mistake("sin and cos swapped", "px and py are swapped: px uses the cosines, py the sines",
                lambda *a: _swap_xy(arm2r.fk_2r(*a))),
    ],
    "joint_positions_2r": [
        Mistake("q2 for q1 + q2", "the second link's direction is q1 + q2, not q2",
                _joints_q2_for_sum),
        Mistake("l1 and l2 swapped", "l1 is the first link (from the base), l2 the second",
                lambda q1, q2, l1, l2: arm2r.joint_positions_2r(q1, q2, l2, l1)),
        Mistake("link lengths missing", "the link lengths are missing: the elbow is at "
                "l1 (cos q1, sin q1), not (cos q1, sin q1)",
                lambda q1, q2, l1, l2: arm2r.joint_positions_2r(q1, q2, 1.0, 1.0)),
        Mistake("degrees", DEGREES_HINT, lambda q1, q2, l1, l2: arm2r.joint_positions_2r(
            np.radians(q1), np.radians(q2), l1, l2)),
        *_partial_degrees(arm2r.joint_positions_2r),
        Mistake("sin and cos swapped", "x and y are swapped: x uses the cosines, y the sines",
                lambda *a: _swap_xy(arm2r.joint_positions_2r(*a))),
    ],
    "ik_2r": [Mistake("other elbow", "you returned the other elbow branch: elbow='down' has "
                      "q2 >= 0, elbow='up' has q2 <= 0", _ik_other_branch),
              Mistake("degrees", "the joint angles came back in degrees; return radians (do not "
                      "call np.degrees/np.rad2deg)", lambda *a, **k: tuple(
                          np.degrees(q) for q in arm2r.ik_2r(*a, **k))),
              Mistake("atan for atan2", "np.arctan(py / px) loses the quadrant (it is off by pi "
                      "when px < 0): use np.arctan2(py, px)", _ik_q1(lambda py, px: np.arctan(
                          py / px))),
              Mistake("atan2 arguments swapped", "np.arctan2 takes (y, x): the direction of the "
                      "target is np.arctan2(py, px), not np.arctan2(px, py)",
                      _ik_q1(lambda py, px: np.arctan2(px, py))),
              Mistake("atan for atan2 (q2)", "np.arctan(s2 / c2) loses the quadrant of q2 (off "
                      "by pi when cos q2 < 0): use np.arctan2(s2, c2)",
                      _ik_q2(lambda q2: np.arctan(np.tan(q2)))),
              Mistake("atan2 arguments swapped (q2)", "np.arctan2 takes the sine first: the "
                      "angle of (c2, s2) is np.arctan2(s2, c2)",
                      _ik_q2(lambda q2: np.arctan2(np.cos(q2), np.sin(q2))))],
    "jacobian_2r": [
        Mistake("transpose", "column j of J is the tip's velocity when joint j alone turns at unit "
                "rate; your matrix has them as rows", _transposed(arm2r.jacobian_2r)),
        Mistake("q2 for q1 + q2", "link 2 points along q1 + q2 (angles add along the chain), so "
                "its terms depend on both joints", lambda q1, q2, l1, l2: _jacobian_q2_for_sum(
                    q1, q2, l1, l2)),
        Mistake("derivative sign", "the derivative of cos is -sin: the px row carries the minus "
                "signs", lambda *a: arm2r.jacobian_2r(*a) * [[-1.0], [-1.0]]),
        Mistake("degrees", DEGREES_HINT, lambda q1, q2, l1, l2: arm2r.jacobian_2r(
            np.radians(q1), np.radians(q2), l1, l2)),
    ],
    "fk_scara": [
        Mistake("quill sign", "the quill moves the tool DOWN, against z_0: its travel lowers the "
                "tool", lambda q1, q2, d3, q4, *a: scara.fk_scara(
                    q1, q2, -np.asarray(d3, float), q4, *a)),
        Mistake("tool turn left out", "the last joint turns the tool about the quill: the tool's "
                "axes turn with it", lambda q1, q2, d3, q4, *a: scara.fk_scara(
                    q1, q2, d3, 0 * np.asarray(q4, float), *a)),
        Mistake("link 2 along q2", "a joint turns everything after it: link 2 points along the "
                "sum of the joint angles before it, not q2 alone",
                lambda q1, q2, d3, q4, a1, a2, h: _scara_q2_absolute(q1, q2, d3, q4, a1, a2, h)),
        Mistake("shoulder height left out", "the shoulder sits h above the base frame's origin: "
                "the chain starts with that lift", lambda *a: scara.fk_scara(*a[:6], 0.0)),
        Mistake("transpose", "the rotation block is transposed: its COLUMNS are the tool's axes "
                "written in {0}", lambda *a: _rotation_block_transposed(scara.fk_scara(*a))),
        Mistake("degrees", DEGREES_HINT, lambda q1, q2, d3, q4, *a: scara.fk_scara(
            np.radians(q1), np.radians(q2), d3, np.radians(q4), *a)),
    ],
    "fk_3r": [
        Mistake("joint angles as link directions", "a joint turns everything after it, so a "
                "link's direction is not its own joint angle alone (the 2R chain's rule, one "
                "joint further)", lambda *a: _fk_3r_variant(*a, absolute=True)),
        Mistake("tool angle = q3", "the tool turns with every joint before it, not only with the "
                "last one", lambda *a: _fk_3r_variant(*a, phi_q3=True)),
        Mistake("tool link left out", "the pose asked for is the tool's, at the far end of the "
                "last link, not the wrist's", lambda *a: _fk_3r_variant(*a, tool=False)),
        Mistake("degrees", DEGREES_HINT, lambda q1, q2, q3, *a: arm2r.fk_3r(
            *(np.radians(q) for q in (q1, q2, q3)), *a)),
    ],
    "ik_3r": [
        Mistake("tool tip as the 2R target", "the first two links must bring joint 3 (the wrist) "
                "to its place, not the tool tip: the wrist is one tool length away from the tip",
                lambda *a, **k: _ik_3r_variant(*a, **k, wrist=0.0)),
        Mistake("wrist point on the wrong side", "the wrist point lies behind the tool tip, "
                "against the tool's direction phi, not ahead of it",
                lambda *a, **k: _ik_3r_variant(*a, **k, wrist=1.0)),
        Mistake("q3 = phi", "q3 is the wrist's angle relative to link 2; phi is the tool's "
                "direction from x_0, which all three joints turn",
                lambda *a, **k: _ik_3r_variant(*a, **k, q3_is_phi=True)),
        Mistake("other elbow", "you returned the other elbow branch: elbow='down' has q2 >= 0, "
                "elbow='up' has q2 <= 0", lambda *a, elbow="down": arm2r.ik_3r(
                    *a, elbow="up" if elbow == "down" else "down")),
        Mistake("degrees", "the joint angles came back in degrees; return radians (do not call "
                "np.degrees/np.rad2deg)", lambda *a, **k: np.degrees(arm2r.ik_3r(*a, **k))),
    ],
    "tricycle_velocity": [
        Mistake("rear-driven formula", "here the FRONT wheel drives, along its own direction "
                "turned by alpha: only part of its speed is along the robot's x axis",
                lambda v, a, L: _rear_driven(v, a, L)),
        Mistake("sin and cos swapped", "the part of the wheel's speed along x_R goes with the "
                "cosine of the steering angle, the part across with the sine",
                lambda v, a, L: steered.tricycle_velocity(v, np.pi / 2 - np.asarray(a, float), L)),
        Mistake("wheelbase left out", "the turn rate is the front wheel's sideways speed over "
                "its distance from the rear axle", lambda v, a, L: steered.tricycle_velocity(
                    v, a, L) * np.stack(np.broadcast_arrays(1.0, np.asarray(L, float)), -1)),
        Mistake("degrees", DEGREES_HINT,
                lambda v, a, L: steered.tricycle_velocity(v, np.radians(a), L)),
    ],
    "body_velocity": _axle_mistakes(diffdrive.body_velocity) + [
        Mistake("missing 1/2", "x_dot = r (phi_dot_l + phi_dot_r) / 2, the mean of the two wheel "
                "speeds: the factor 1/2 is missing", _body_velocity_scaled(2.0, 1.0)),
        Mistake("r left out of the turn", "theta_dot = r (phi_dot_r - phi_dot_l) / d: the wheel "
                "radius r is missing", _body_velocity_scaled(1.0, None)),
    ],
    "body_to_inertial": [
        Mistake("not rotated", "the body velocity must be rotated into the inertial frame: "
                "rotz(theta) @ xi_R", _not_rotated),
        Mistake("rotated by -theta", "you rotated by -theta (the transpose of rotz(theta)); "
                "the inertial velocity is rotz(theta) @ xi_R",
                lambda xi_R, theta: diffdrive.body_to_inertial(xi_R, -np.asarray(theta, float))),
        Mistake("sin and cos swapped", SIN_COS_HINT, lambda xi_R, theta: diffdrive.body_to_inertial(
            xi_R, np.pi / 2 - np.asarray(theta, float))),
    ],
    "odometry_step": _axle_mistakes(diffdrive.odometry_step)
    + _odometry_mistakes(_step_variant, "the") + [
        Mistake("euler for exact", "this is the Euler update; method='exact' follows the arc: "
                "heading theta + dtheta/2 and chord ds * sinc(dtheta/2)",
                _euler_for_exact(diffdrive.odometry_step)),
    ],
    "integrate_odometry": _axle_mistakes(diffdrive.integrate_odometry)
    + _odometry_mistakes(_integrate_variant, "each") + [
        Mistake("start position left out", "the path starts at pose0: add x0 and y0 to the "
                "summed displacements", lambda dl, dr, r, d, pose0=(0.0, 0.0, 0.0), method="exact":
                diffdrive.integrate_odometry(dl, dr, r, d, [0.0, 0.0, np.asarray(pose0, float)[2]],
                                             method)),
        Mistake("euler for exact", "these are Euler steps; method='exact' (the default) follows "
                "the arc: heading theta + dtheta/2 and chord ds * sinc(dtheta/2)",
                _euler_for_exact(diffdrive.integrate_odometry)),
    ],
}
"""Mistakes to look for, per graded function."""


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


for _f in (diffdrive.odometry_step, diffdrive.integrate_odometry):
    MISTAKES[_f.__name__] = MISTAKES[_f.__name__] + [
        Mistake("euler for midpoint", "this is the Euler update; method='midpoint' moves along "
                "the heading halfway through the step, theta + dtheta/2",
                _as_method(_f, "midpoint", "euler")),
        Mistake("midpoint for exact", "this is the midpoint rule; method='exact' follows the "
                "arc: its chord is shorter than ds, by the factor sinc(dtheta/2)",
                _as_method(_f, "exact", "midpoint")),
    ]


# ----------------------------------------------------------------------------- value questions
# A value question's mistakes are wrong *answers*: ``wrong(data)`` gives what a student who holds
# that misconception answers for the question's data (the same data the builder in
# grader.exercises computes the right answer from).

def _letters(options, keep):
    """The set of option letters whose item passes ``keep``."""
    return {letter for letter, item in options.items() if keep(item)}


def _axes_defects(M):
    """(columns unit, columns perpendicular, det > 0) of a matrix whose columns are axes."""
    M = np.asarray(M, float)
    gram = M.T @ M
    unit = np.allclose(np.diag(gram), 1.0, atol=1e-9)
    perpendicular = np.allclose(gram - np.diag(np.diag(gram)), 0.0, atol=1e-9)
    return unit, perpendicular, np.linalg.det(M) > 0


def _ik_count_rule(px, py, l1, l2, boundary=1, inner=True):
    """Number of IK solutions by a (possibly wrong) rule: ``boundary`` solutions on a circle of
    the workspace's edge (0, 1 or 2), the inner circle ignored when ``inner`` is False."""
    dist = np.hypot(px, py)
    outer, hole = l1 + l2, abs(l1 - l2) if inner else -1.0
    on_edge = np.isclose(dist, outer, atol=1e-9) | np.isclose(dist, hole, atol=1e-9)
    inside = (dist < outer) & (dist > hole)
    return np.where(on_edge, boundary, np.where(inside, 2, 0)).astype(float)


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
    Mistake("half axle", "d is the full distance between the two wheels; how far is each wheel "
            "from the centre the robot turns about?", _wheel_speeds_by(axle=2.0)),
    Mistake("wheels swapped", "turning left (counter-clockwise) needs the RIGHT wheel "
            "faster; for clockwise the left one", _wheel_speeds_by(swapped=True)),
    Mistake("not divided by r", "these are the rims' speeds in m/s: the wheel speed is "
            "that divided by the wheel radius r (rad/s)", _wheel_speeds_by(divide_r=False)),
]
"""The slips of the drive's inverse kinematics, ``(v, omega, r, d) -> (phi_dot_l, phi_dot_r)``:
those of the function question ``wheel_speeds`` and of the value question ``circle_wheels``."""


VALUE_MISTAKES = {
    "right_handed": [
        Mistake("left-handed frames accepted", "a frame whose axes are orthonormal but with "
                "x × y = -z is left-handed: a right-handed frame has x × y = +z (det = +1)",
                lambda options: _letters(options, lambda M: all(_axes_defects(M)[:2]))),
        Mistake("unit length not checked", "the axes of a frame are unit vectors: perpendicular "
                "axes of another length do not make an orthonormal frame",
                lambda options: _letters(options, lambda M: all(_axes_defects(M)[1:]))),
        Mistake("perpendicularity not checked", "the axes of a frame are perpendicular to each "
                "other (x · y = 0): unit length alone is not enough",
                lambda options: _letters(options, lambda M: _axes_defects(M)[0]
                                         and _axes_defects(M)[2])),
    ],
    "R_AB_drawn": [
        Mistake("transpose", "you wrote B's axes as the rows: the COLUMNS of R_AB are B's axes "
                "expressed in A (that matrix is R_BA)", lambda R: _swap_last(R)),
        Mistake("z = y × x", "the third axis of a right-handed frame is z = x × y (right-hand "
                "rule), not y × x", lambda R: np.asarray(R) * [1.0, 1.0, -1.0]),
    ],
    "R_sequence": [
        Mistake("every turn about the fixed axes", "a turn about the body's own (moving) axis "
                "acts on the body's frame, not the room's: it goes on the other side of the "
                "product", lambda steps: _sequence_as(steps, "fixed")),
        Mistake("every turn about the moving axes", "a turn about an axis fixed in the room "
                "acts on the room's frame, not the body's: it goes on the other side of the "
                "product", lambda steps: _sequence_as(steps, "moving")),
        Mistake("fixed and moving swapped", "each factor is on the wrong side: which side a turn "
                "multiplies from depends on whose axis it is", lambda steps: _sequence_as(
                    steps, None, swap=True)),
        Mistake("transpose", "your matrix is the transpose: the COLUMNS of ^S_B R are the body's "
                "axes written in {S}", lambda steps: rotations.turn_sequence(steps).T),
        Mistake("degrees", "the angles went into the rotation functions in degrees; they take "
                "radians", lambda steps: _sequence_in_degrees(steps)),
    ],
    "rpy_R1": [
        Mistake("degrees", "angles in radians, as everywhere in code",
                lambda R: np.degrees(rotations.rpy_angles(R))),
        Mistake("atan for atan2", "a plain arctan of a ratio loses the quadrant (yaw and yaw "
                "+- pi have the same tangent): atan2 keeps it", lambda R: _rpy_by_atan(R)),
        Mistake("pitch sign", "the pitch's sine sits in the matrix with a minus sign "
                "(chapter: Reading the angles back)",
                lambda R: rotations.rpy_angles(R) * [1.0, -1.0, 1.0]),
        Mistake("rows for columns", "the angles were read off the transposed matrix: the "
                "entries of column 1 and row 3 trade places", lambda R: rotations.rpy_angles(
                    np.swapaxes(R, -1, -2))),
    ],
    "gimbal_determined": [
        Mistake("the +90° case carried over", "at pitch -90° the roll and yaw axes line up the "
                "other way round than at +90°: work out the product for this pitch",
                lambda options: "D"),
        Mistake("nothing lost at the lock", "at gimbal lock roll and yaw turn about one line: "
                "only one combination of them shows in the matrix",
                lambda options: "E"),
    ],
    "gimbal_value": [
        Mistake("degrees", "angles in radians, as everywhere in code",
                lambda R: np.degrees(rotations.rpy_angles(R)[2])),
        Mistake("sign of the sine", "the sine of the angle sits in the matrix with a minus sign "
                "(read the second column)", lambda R: -rotations.rpy_angles(R)[2]),
    ],
    "angle_R3": [
        Mistake("degrees", "the angle in radians, as everywhere in code",
                lambda R: np.degrees(rotations.axis_angle(R)[1])),
        Mistake("trace without the 1", "the trace of a rotation is 1 + 2 cos(angle): the 1 is the "
                "axis itself, which stays put", lambda R: float(np.arccos(np.clip(
                    np.trace(R) / 2, -1, 1)))),
    ],
    "axis_R3": [
        Mistake("axis sign flipped", "the antisymmetric part is (R - R^T) / 2, not (R^T - R) / 2: "
                "the axis came out reversed", lambda R: -rotations.axis_angle(R)[0]),
        Mistake("axis not normalised", "the antisymmetric part gives sin(angle) times the axis: "
                "divide by its length to get a unit axis",
                lambda R: np.sin(rotations.axis_angle(R)[1]) * rotations.axis_angle(R)[0]),
    ],
    "origin_B_in_A": [
        Mistake("inverse taken", "the origin of B, written in A, is the translation p of T_AB "
                "itself: T_AB @ [0, 0, 0, 1]; no inverse is needed",
                lambda T: transforms.invert_transform(T)[:3, 3]),
    ],
    "origin_A_in_B": [
        Mistake("translation not rotated", "the origin of A in B is -R^T p: the vector -p is "
                "written in A's axes and must be rotated into B's", lambda T: _invert_minus_p(T)[:3, 3]),
        Mistake("translation sign", "the origin of A in B is -R^T p (note the minus)",
                lambda T: _invert_plus(T)[:3, 3]),
        Mistake("rotated by R instead of R^T", "-R p rotates the wrong way: from B to A you "
                "rotate by R^T (the inverse of R)",
                lambda T: -np.asarray(T, float)[:3, :3] @ np.asarray(T, float)[:3, 3]),
    ],
    "dof_human_arm": [
        Mistake("joints counted instead of DoF", "count the independent ways the joints turn: the "
                "shoulder is a ball joint, the elbow bends, the forearm twists, the wrist bends "
                "two ways", lambda data: 3),
        Mistake("task DoF for robot DoF", "6 is what a hand pose in space needs (the task); "
                "the arm itself has more: count its joints' DoF", lambda data: 6),
    ],
    "redundant": [
        Mistake("redundant only above 6", "redundancy compares the robot's DoF with the TASK's "
                "DoF, not with 6: a planar 3R arm placing a point (2 DoF) is redundant",
                lambda options: _letters(options, lambda rt: rt[0] > 6)),
        Mistake("equal counts called redundant", "redundant means MORE robot DoF than the task "
                "needs (strictly): with as many as it needs, no DoF is spare",
                lambda options: _letters(options, lambda rt: rt[0] >= rt[1])),
        Mistake("orientation left out", "a task that fixes the orientation too needs those "
                "DoF: a pose in the plane is 3 (x, y, theta), a pose in space 6",
                lambda options: _letters(options, lambda rt: rt[0] > rt[2])),
    ],
    "ik_solutions": [
        Mistake("boundary counted as two", "on a circle of the workspace's edge the two elbow "
                "branches coincide (q2 = 0 or pi): one solution, not two",
                lambda t: _ik_count_rule(*t, boundary=2)),
        Mistake("boundary out of reach", "a target exactly at distance l1 + l2 or |l1 - l2| "
                "is reachable (|cos q2| = 1): one solution, not none",
                lambda t: _ik_count_rule(*t, boundary=0)),
        Mistake("inner circle forgotten", "the workspace is a ring: a target closer than "
                "|l1 - l2| to the base is out of reach too",
                lambda t: _ik_count_rule(*t, inner=False)),
    ],
    "singular": [
        Mistake("the base angle decides", "the first joint turns the whole arm rigidly: it "
                "changes where the arm points, never whether the joints can move the tip in "
                "every direction", lambda arms: _letters(arms, lambda a: abs(np.sin(a[1])) < 1e-9)),
        Mistake("only 0 and pi themselves", "angles are periodic: a joint angle of 2 pi is the "
                "same shape as 0", lambda arms: _letters(arms, lambda a: (
                    a[0] == "2R" and min(abs(a[2]), abs(abs(a[2]) - np.pi)) < 1e-9) or (
                    a[0] == "RP" and abs(a[2]) < 1e-9))),
        Mistake("the RP arm judged by the 2R rule", "the RP arm has its own Jacobian: derive it "
                "from its forward kinematics; what makes it singular is not where the 2R arm's "
                "singularities are", lambda arms: _letters(arms, lambda a: abs(np.sin(
                    a[2] if a[0] == "2R" else a[1])) < 1e-9)),
    ],
    "joint_rates": [
        Mistake("J instead of its inverse", "J maps joint rates to tip velocities; here the tip "
                "velocity is given and the joint rates are wanted",
                lambda t: arm2r.jacobian_2r(*t[:4]) @ np.asarray(t[4], float)),
        Mistake("Jacobian transposed", "the columns of J are the tip velocities of each joint "
                "moving alone; built by rows, it is the transpose",
                lambda t: np.linalg.solve(arm2r.jacobian_2r(*t[:4]).T, np.asarray(t[4], float))),
        Mistake("degrees per second", "joint rates in rad/s, as every angle in code is in radians",
                lambda t: np.degrees(arm2r.joint_rates_2r(*t))),
    ],
    "mobility": [
        Mistake("joints counted as DoF", "in a closed chain the joints do not move independently: "
                "each loop takes freedoms away; count bodies and joints with Grübler's formula",
                lambda ms: [len(j) for _, _, j in ms]),
        Mistake("ground forgotten", "the ground is one of the N bodies of Grübler's formula, "
                "though it does not move", lambda ms: [
                    mobility.grubler(space, n, j) - mobility.SPACE[space] for space, n, j in ms]),
        Mistake("planar m for a spatial mechanism", "a free rigid body in space has 6 DoF, not 3: "
                "m depends on the space the mechanism moves in",
                lambda ms: [mobility.grubler("planar", n, j) for _, n, j in ms]),
        Mistake("every joint one freedom", "a universal joint leaves 2 freedoms and a spherical "
                "joint 3, not 1", lambda ms: [mobility.grubler(space, n, "R" * len(j))
                                              for space, n, j in ms]),
    ],
    "tricycle_trace": [
        Mistake("wheelbase left out", "the turn rate is the front wheel's sideways speed over "
                "its distance from the rear axle", lambda t: _trace_end(t[0], 1.0)),
        Mistake("degrees", "the heading in radians, as every angle in code",
                lambda t: _trace_end(*t) * [1.0, 1.0, 180 / np.pi]),
        Mistake("heading not applied", "after the turn the tricycle drives along its new heading, "
                "not along the world's x axis", lambda t: _trace_without_heading(*t)),
        Mistake("front wheel tracked", "the pose is the rear axle's middle, not the front wheel's "
                "position", lambda t: _front_wheel(_trace_end(*t), t[1])),
    ],
    "tricycle_constraints": [
        Mistake("the allowed motion taken as a constraint", "a Pfaffian row a(q) says which "
                "velocity is FORBIDDEN (a . q_dot = 0); the tricycle may drive along its x axis",
                lambda rows: _letters(rows, lambda r: r in ("rear no-slip", "front no-slip",
                                                            "combination", "forward motion"))),
        Mistake("the turn's part left out", "the front wheel sits L ahead of the reference point: "
                "when the tricycle turns, the wheel moves sideways with the turn too",
                lambda rows: _letters(rows, lambda r: r in ("rear no-slip", "front, turn left out",
                                                            "combination"))),
        Mistake("a combination is not a constraint", "a combination of two constraints that "
                "hold for every motion holds for every motion too", lambda rows: _letters(
                    rows, lambda r: r in ("rear no-slip", "front no-slip"))),
    ],
    "tricycle_holonomic": [
        Mistake("each constraint removes a DoF", "a holonomic constraint confines the pose to a "
                "surface; the tricycle reaches every pose on the floor (chapter: Holonomic or "
                "non-holonomic?)", lambda rows: 2),
        Mistake("the rear wheels' constraint integrable", "the rear wheels' constraint is the "
                "e-puck's, which the chapter shows is not integrable", lambda rows: 1),
    ],
    "holonomic": [
        Mistake("every velocity constraint non-holonomic", "a constraint on velocities is "
                "holonomic when it integrates to one on positions: x_dot = r phi_dot gives "
                "x = r phi + const", lambda options: _letters(options, lambda o: o == "position")),
        Mistake("reachable means holonomic", "reaching every pose (turn, drive, turn) does not "
                "make a constraint holonomic: the e-puck and the car still cannot move sideways, "
                "and where they end depends on the path",
                lambda options: set(options)),
    ],
    "dof_pose": [
        Mistake("inputs counted", "count the numbers that say where the robot is on the floor "
                "(x, y and heading), not its motors", lambda data: 2),
        Mistake("pose in space", "on the floor a rigid body has 3 DoF (x, y, heading), not the "
                "6 of a body in space", lambda data: 6),
    ],
    "dof_control": [
        Mistake("pose DoF for controllable DoF", "it cannot move sideways: only its inputs "
                "(two wheel speeds; a car's speed and steering) are controllable",
                lambda data: 3),
    ],
    "circle_wheels": [Mistake(m.name, m.hint, lambda c, m=m: np.asarray(m.wrong(*c)).tolist())
                      for m in WHEEL_SPEED_MISTAKES] + [
        Mistake("omega = v R", "on a circle of radius R at speed v the turn rate is omega = "
                "v / R", lambda c: _wheel_rule(c[0], c[0] * c[0] / c[1] if c[1] else 0.0,
                                               *c[2:])),
    ],
}
"""Wrong answers to look for, per value-question variable (``wrong(data)``; see the builders)."""


# ----------------------------------------------------------------------------- lecture examples
# Mistakes of the function questions on the lecture's worked examples: composing and inverting
# rotations, the world -> robot -> camera chain, encoder odometry and calibration.

def _chain_wrong(order):
    """camera_to_world with the chain ``order`` (a function of T_WR, T_RC) in place of T_WR T_RC."""
    def wrong(T_WR, T_RC, p_C):
        return transforms.transform_point(order(np.asarray(T_WR, float), np.asarray(T_RC, float)),
                                          p_C)
    return wrong


def _ticks_wrong(scale=2 * np.pi, method="midpoint"):
    """odometry_from_ticks with increments of ``scale * steps / steps_per_rev`` and ``method``."""
    def wrong(ticks_l, ticks_r, r, d, steps_per_rev=1000, pose0=(0.0, 0.0, 0.0),
              method_asked="midpoint"):
        inc = [scale * np.diff(np.asarray(t, float)) / steps_per_rev for t in (ticks_l, ticks_r)]
        return diffdrive.integrate_odometry(*inc, r, d, pose0, method)
    return wrong


def _calibrate_wrong(rolled_factor=0.5, axle_factor=1.0, angle_scale=2 * np.pi):
    """calibrate_drive with the wheel angle sum times ``rolled_factor`` (not 1/2), the axle
    scaled by ``axle_factor``, and ``angle_scale`` radians per revolution."""
    def wrong(straight_ticks, distance, spin_ticks, angle, steps_per_rev=1000):
        (sl, sr), (tl, tr) = np.asarray(straight_ticks, float), np.asarray(spin_ticks, float)
        r = distance / (angle_scale * (sl + sr) / steps_per_rev * rolled_factor)
        return r, axle_factor * r * angle_scale * (tr - tl) / steps_per_rev / angle
    return wrong


_inverse = transforms.invert_transform
LECTURE_MISTAKES = {
    "compose": [
        Mistake("wrong order", "matrix products do not commute: each matrix maps the frame of its "
                "right index to that of its left one, so chain them where the indices meet",
                lambda R_AB, R_BC: rotations.compose(
                    np.asarray(R_BC, float), np.asarray(R_AB, float))),
        Mistake("elementwise product", "`*` multiplies entry by entry; the composition is the "
                "matrix product `@`", lambda R_AB, R_BC: np.asarray(R_AB, float) * R_BC),
    ],
    "invert_rotation": [
        Mistake("negated", "the inverse of a rotation is its transpose, not its negative",
                lambda R: -np.asarray(R, float)),
        Mistake("not inverted", "R_BA maps A coordinates back to B: it is R_AB's inverse, the "
                "transpose, not R_AB itself", lambda R: np.asarray(R, float).copy()),
    ],
    "camera_to_world": [
        Mistake("wrong order", "matrix products do not commute: the point starts in the camera "
                "frame, so the matrix that takes camera coordinates must act on it first",
                _chain_wrong(lambda WR, RC: RC @ WR)),
        Mistake("camera offset ignored", "the point is sensed in the camera frame, which is not "
                "the robot's: it has to reach the robot's frame before the world's",
                _chain_wrong(lambda WR, RC: WR)),
        Mistake("robot pose inverted", "T_WR already maps robot coordinates to world ones; do "
                "not invert it", _chain_wrong(lambda WR, RC: _inverse(WR) @ RC)),
    ],
    "world_to_camera": [
        Mistake("not inverted", "this maps camera coordinates to the world's; the question asks "
                "for the way back", _chain_wrong(lambda WR, RC: WR @ RC)),
        Mistake("inverses in the wrong order", "undoing a chain of motions undoes the last one "
                "first (shoes off before socks): check the order of your inverses",
                _chain_wrong(lambda WR, RC: _inverse(WR) @ _inverse(RC))),
        Mistake("camera offset ignored", "the camera is not at the robot's centre: undo T_RC too",
                _chain_wrong(lambda WR, RC: _inverse(WR))),
    ],
    "odometry_from_ticks": [
        Mistake("steps as radians", "encoder readings count steps, not radians: how many steps "
                "make one turn of the wheel, and how many radians is a turn?",
                _ticks_wrong(scale=1000.0)),
        Mistake("revolutions as radians", "steps / steps_per_rev is in revolutions; times 2 pi "
                "for radians", _ticks_wrong(scale=1.0)),
        Mistake("euler for midpoint", "this is the Euler update; the midpoint rule moves along the "
                "heading halfway through each step, theta + dtheta/2", _ticks_wrong(method="euler")),
    ],
    "wheel_speeds": WHEEL_SPEED_MISTAKES,
    "calibrate_drive": [
        Mistake("sum not halved", "the centre travels the mean of the two wheels' distances, not "
                "their sum", _calibrate_wrong(rolled_factor=1.0)),
        Mistake("half axle", "your d is half the one the chapter uses: d is the full distance "
                "between the wheels, and in a spin each wheel is d/2 from the centre",
                _calibrate_wrong(axle_factor=0.5)),
        Mistake("revolutions as radians", "steps / steps_per_rev is in revolutions; times 2 pi "
                "for the wheel angle in radians", _calibrate_wrong(angle_scale=1.0)),
    ],
}
"""Mistakes of the function questions on the lecture's worked examples."""
MISTAKES.update(LECTURE_MISTAKES)
