"""Rotation matrices (lecture: "Introduction to Rotations", "Nested Coordinate Systems: Projection").

Active rotations acting on column vectors. ``R_AB`` (the lecture's ^A_B R) maps coordinates in {B}
to coordinates in {A}: ``p_A = R_AB @ p_B``; column j of ``R_AB`` is B's j-th axis expressed in A.
"""

import numpy as np
import numpy.typing as npt

from ._blocks import blockwise
from ._validate import broadcast, finite_result, positive_scalar, real_array, square_matrices

__all__ = [
    "rot2d",
    "rotx",
    "roty",
    "rotz",
    "rpy",
    "rpy_angles",
    "turn_sequence",
    "rotation_from_axes",
    "is_rotation",
    "require_rotation",
    "compose",
    "invert_rotation",
    "skew",
    "rodrigues",
    "axis_angle",
]


def rot2d(theta: npt.ArrayLike) -> np.ndarray:
    """2x2 rotation by ``theta`` radians (counter-clockwise); broadcasts over ``theta``.

    >>> rot2d(np.pi / 2).round(12)
    array([[ 0., -1.],
           [ 1.,  0.]])
    """
    theta = real_array("theta", theta)
    R = np.empty(theta.shape + (2, 2))  # sin and cos are written straight into place
    c = np.cos(theta, out=R[..., 0, 0])
    s = np.sin(theta, out=R[..., 1, 0])
    np.negative(s, out=R[..., 0, 1])
    R[..., 1, 1] = c
    return R


def _elementary(theta, axis):
    theta = real_array("theta", theta)
    return blockwise(lambda R, t: _fill_elementary(R, t, axis), (3, 3), theta)


def _fill_elementary(R, theta, axis):
    """Write the rotations by ``theta`` about ``axis`` into the block of matrices ``R``."""
    i, j = [k for k in range(3) if k != axis]
    if axis == 1:  # about y the sine below the diagonal is positive: R[0, 2] = +s, R[2, 0] = -s
        i, j = j, i
    R.fill(0.0)
    R[:, axis, axis] = 1.0
    c = np.cos(theta, out=R[:, i, i])  # sin and cos are written straight into place
    R[:, j, j] = c
    s = np.sin(theta, out=R[:, j, i])
    np.negative(s, out=R[:, i, j])


def rotx(theta: npt.ArrayLike) -> np.ndarray:
    """3x3 rotation by ``theta`` about the x axis.

    >>> rotx(np.pi / 2).round(12)
    array([[ 1.,  0.,  0.],
           [ 0.,  0., -1.],
           [ 0.,  1.,  0.]])
    """
    return _elementary(theta, 0)


def roty(theta: npt.ArrayLike) -> np.ndarray:
    """3x3 rotation by ``theta`` about the y axis.

    >>> roty(np.pi / 2).round(12)
    array([[ 0.,  0.,  1.],
           [ 0.,  1.,  0.],
           [-1.,  0.,  0.]])
    """
    return _elementary(theta, 1)


def rotz(theta: npt.ArrayLike) -> np.ndarray:
    """3x3 rotation by ``theta`` about the z axis.

    >>> rotz(np.pi / 2).round(12)
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    return _elementary(theta, 2)


def rpy(roll: npt.ArrayLike, pitch: npt.ArrayLike, yaw: npt.ArrayLike) -> np.ndarray:
    """Rotation from roll, pitch, yaw angles: ``rotz(yaw) @ roty(pitch) @ rotx(roll)``.

    Roll about x, then pitch about the fixed y, then yaw about the fixed z (the airplane's axes).

    >>> rpy(0, 0, np.pi / 2).round(12)[0]
    array([ 0., -1.,  0.])
    """
    roll, pitch, yaw = broadcast(
        roll=real_array("roll", roll), pitch=real_array("pitch", pitch), yaw=real_array("yaw", yaw)
    )
    return blockwise(_fill_rpy, (3, 3), roll, pitch, yaw)


def _fill_rpy(R, roll, pitch, yaw):
    """Write ``rotz(yaw) @ roty(pitch) @ rotx(roll)``, multiplied out, into the block ``R``.

    ``rotz(yaw) @ roty(pitch)`` has the columns (cy cp, sy cp, -sp), (-sy, cy, 0) and
    (cy sp, sy sp, cp); ``@ rotx(roll)`` keeps the first and turns the other two by the roll.
    """
    cr, sr = np.cos(roll), np.sin(roll)
    cp, sp = np.cos(pitch), np.sin(pitch)
    cy, sy = np.cos(yaw), np.sin(yaw)
    cy_sp, sy_sp = cy * sp, sy * sp
    R[:, 0, 0] = cy * cp
    R[:, 1, 0] = sy * cp
    R[:, 2, 0] = -sp
    R[:, 0, 1] = cy_sp * sr - sy * cr
    R[:, 1, 1] = sy_sp * sr + cy * cr
    R[:, 2, 1] = cp * sr
    R[:, 0, 2] = cy_sp * cr + sy * sr
    R[:, 1, 2] = sy_sp * cr - cy * sr
    R[:, 2, 2] = cp * cr


def rpy_angles(R: npt.ArrayLike, lock_tol: float = 1e-9) -> np.ndarray:
    """Roll, pitch and yaw ``[roll, pitch, yaw]`` of a rotation: the inverse of :func:`rpy`, with
    the pitch in [-pi/2, pi/2] and roll and yaw in (-pi, pi].

    From ``R = rotz(yaw) @ roty(pitch) @ rotx(roll)``: ``R[2, 0] = -sin(pitch)``, the rest of
    column 0 is ``cos(pitch) (cos yaw, sin yaw)`` and the rest of row 2 ``cos(pitch) (sin roll,
    cos roll)``. At gimbal lock (``cos(pitch)`` within ``lock_tol`` of 0) only ``yaw - roll``
    (pitch +pi/2) or ``yaw + roll`` (pitch -pi/2) is determined: the roll is set to 0 and that
    combination is read off ``R[0, 1]`` and ``R[1, 1]``.

    >>> rpy_angles(rpy(0.1, 0.2, 0.3)).round(12)
    array([0.1, 0.2, 0.3])
    >>> rpy_angles(rpy(0.1, np.pi / 2, 0.3)).round(12)   # only yaw - roll = 0.2 is determined
    array([0.        , 1.57079633, 0.2       ])
    """
    lock_tol = positive_scalar("lock_tol", lock_tol)
    R = require_rotation("R", R)
    if R.shape[-1] != 3:
        raise ValueError(f"R must have shape (..., 3, 3); got shape {R.shape}")
    cos_pitch = np.hypot(R[..., 0, 0], R[..., 1, 0])
    pitch = np.arctan2(-R[..., 2, 0], cos_pitch)
    locked = cos_pitch < lock_tol
    roll = np.where(locked, 0.0, np.arctan2(R[..., 2, 1], R[..., 2, 2]))
    # at the lock R = rotz(yaw -+ roll) @ roty(+-pi/2): its column 1 is (-sin, cos, 0) of that angle
    yaw = np.where(
        locked, np.arctan2(-R[..., 0, 1], R[..., 1, 1]), np.arctan2(R[..., 1, 0], R[..., 0, 0])
    )
    return np.stack([roll, pitch, yaw], axis=-1)


def turn_sequence(steps) -> np.ndarray:
    """The orientation of a body that starts aligned with the reference frame and turns by each
    step ``(axes, axis, angle)`` in order: ``axes`` is ``"fixed"`` (a turn about the reference
    frame's axis premultiplies) or ``"moving"`` (about the body's own axis: postmultiplies),
    ``axis`` one of ``"x"``, ``"y"``, ``"z"``, ``angle`` in radians.

    >>> turn_sequence([("moving", "x", np.pi / 2), ("fixed", "z", np.pi / 2)]).round(12)[:, 0]
    array([0., 1., 0.])
    """
    turn = {"x": rotx, "y": roty, "z": rotz}
    if isinstance(steps, (str, bytes, dict)) or not hasattr(steps, "__iter__"):
        raise TypeError(f"steps must be a list of (axes, axis, angle); got {type(steps).__name__}")
    R = np.eye(3)
    for k, step in enumerate(steps):
        if not isinstance(step, (tuple, list)) or len(step) != 3:
            raise ValueError(f"steps[{k}] must be (axes, axis, angle); got {step!r:.60}")
        axes, axis, angle = step
        if axes not in ("fixed", "moving") or axis not in turn:
            raise ValueError(
                f"steps[{k}]: axes must be 'fixed' or 'moving' and axis 'x', 'y' or "
                f"'z'; got {axes!r:.20}, {axis!r:.20}"
            )
        if np.ndim(angle) != 0:
            raise ValueError(f"steps[{k}]: the angle must be one number; got {angle!r:.60}")
        K = turn[axis](angle)
        R = K @ R if axes == "fixed" else R @ K
    return R


def rotation_from_axes(axes_A: npt.ArrayLike, axes_B: npt.ArrayLike) -> np.ndarray:
    """``R_AB`` from the axes of two frames: ``R_AB[i, j] = A_i . B_j`` (the matrix of dot products).

    The rows of ``axes_X`` are the unit x, y (and z) axes of frame X expressed in one common frame.

    Lecture example, with {S} as the common frame: x_C = z_S, y_C = -x_S, z_C = -y_S.

    >>> axes_S = np.eye(3)
    >>> axes_C = np.array([[0, 0, 1], [-1, 0, 0], [0, -1, 0]])
    >>> rotation_from_axes(axes_S, axes_C).astype(int)
    array([[ 0, -1,  0],
           [ 0,  0, -1],
           [ 1,  0,  0]])
    """
    A = require_rotation("axes_A", axes_A)
    B = require_rotation("axes_B", axes_B)
    if A.shape[-1] != B.shape[-1]:
        raise ValueError(
            f"axes_A and axes_B must be of the same dimension; got shapes {A.shape} and {B.shape}"
        )
    return A @ np.swapaxes(B, -1, -2)


def _rotation_defects(R, tol):
    """Per matrix: max |R^T R - I| and det R (for messages and for is_rotation)."""
    n = R.shape[-1]
    gram = np.swapaxes(R, -1, -2) @ R
    ortho = np.abs(gram - np.eye(n)).max(axis=(-2, -1))
    return ortho, np.linalg.det(R)


def is_rotation(R: npt.ArrayLike, tol: float = 1e-9) -> bool | np.ndarray:
    """True where ``R`` is a rotation: R^T R = I and det R = +1, to within ``tol``.

    A batch of matrices (..., n, n) gives an array of booleans.

    >>> is_rotation(rotz(0.3)), is_rotation(-np.eye(3)), is_rotation(2 * np.eye(2))
    (True, False, False)
    """
    R = square_matrices("R", R)
    tol = positive_scalar("tol", tol)
    ortho, det = _rotation_defects(R, tol)
    ok = (ortho <= tol) & (np.abs(det - 1) <= tol)
    return bool(ok) if ok.ndim == 0 else ok


def require_rotation(name: str, R: npt.ArrayLike, tol: float = 1e-9) -> np.ndarray:
    """Return ``R`` as an array if it is a rotation; otherwise say which property failed and by how much.

    >>> require_rotation("R_AB", np.diag([1.0, 1.0, -1.0]))
    Traceback (most recent call last):
    ...
    ValueError: R_AB is not a rotation matrix: det R = -1 (an improper rotation, not a rotation)
    """
    R = square_matrices(name, R)
    tol = positive_scalar("tol", tol)
    if R.size == 0:  # an empty batch holds no bad matrix
        return R
    ortho, det = _rotation_defects(R, tol)
    worst = np.unravel_index(np.argmax(ortho), ortho.shape) if ortho.ndim else ()
    where = f" (matrix at index {tuple(map(int, worst))})" if ortho.ndim else ""
    if not ortho[worst] <= tol:  # written so that a NaN (from overflow) fails too
        raise ValueError(
            f"{name} is not a rotation matrix{where}: R^T R differs from the identity "
            f"by {ortho[worst]:.3g} (columns must be orthonormal)"
        )
    bad = ~(np.abs(det - 1) <= tol)
    if bad.any():
        idx = np.unravel_index(np.argmax(bad), bad.shape) if bad.ndim else ()
        where = f" (matrix at index {tuple(map(int, idx))})" if bad.ndim else ""
        raise ValueError(
            f"{name} is not a rotation matrix{where}: det R = {det[idx]:.6g} "
            f"(an improper rotation, not a rotation)"
        )
    return R


def compose(*Rs: npt.ArrayLike) -> np.ndarray:
    """Product of rotations, left to right: ``compose(R_AB, R_BC) = R_AB @ R_BC = R_AC``.

    >>> compose(rotz(0.1), rotz(0.2)).round(12).tolist() == rotz(0.3).round(12).tolist()
    True
    """
    if not Rs:
        raise TypeError("compose needs at least one rotation matrix")
    mats = [square_matrices(f"Rs[{k}]", R) for k, R in enumerate(Rs)]
    return _chain("Rs", mats)


def _chain(name, mats):
    sizes = {M.shape[-1] for M in mats}
    if len(sizes) > 1:
        raise ValueError(
            f"{name} must all have the same size; got shapes "
            f"{', '.join(str(M.shape) for M in mats)}"
        )
    out = mats[0]
    for k, M in enumerate(mats[1:], 1):
        try:
            out = out @ M
        except ValueError:
            raise ValueError(
                f"{name}[{k}] of shape {M.shape} does not broadcast with the product "
                f"so far, of shape {out.shape}"
            ) from None
    return finite_result(f"the product of {name}", out)


def invert_rotation(R: npt.ArrayLike) -> np.ndarray:
    """Inverse of a rotation: its transpose. Refuses a matrix that is not a rotation.

    >>> invert_rotation(rotz(0.5)).round(12).tolist() == rotz(-0.5).round(12).tolist()
    True
    """
    return np.swapaxes(require_rotation("R", R), -1, -2).copy()


def skew(w: npt.ArrayLike) -> np.ndarray:
    """The matrix ``[w]`` with ``[w] @ v = w x v`` (cross product as a matrix); broadcasts.

    >>> skew([1.0, 2.0, 3.0])
    array([[ 0., -3.,  2.],
           [ 3.,  0., -1.],
           [-2.,  1.,  0.]])
    """
    w = real_array("w", w, tail=(3,))
    K = np.zeros(w.shape + (3,))
    K[..., 0, 1], K[..., 0, 2] = -w[..., 2], w[..., 1]
    K[..., 1, 0], K[..., 1, 2] = w[..., 2], -w[..., 0]
    K[..., 2, 0], K[..., 2, 1] = -w[..., 1], w[..., 0]
    return K


def _unit_axis(axis):
    axis = real_array("axis", axis, tail=(3,))
    norm = np.linalg.norm(axis, axis=-1, keepdims=True)
    if (norm == 0).any():
        raise ValueError(
            "axis must be a non-zero 3-vector (the direction to turn about); got (0, 0, 0)"
        )
    return finite_result("axis / |axis|", axis / norm)


def rodrigues(axis: npt.ArrayLike, angle: npt.ArrayLike) -> np.ndarray:
    """Rotation by ``angle`` about ``axis`` (Rodrigues): ``I + sin(a) [n] + (1 - cos(a)) [n]^2``.

    ``axis`` (..., 3) need not be a unit vector (it is normalised; zero is refused); ``angle`` in
    radians broadcasts with the axes' batch shape.

    >>> rodrigues([0, 0, 2], np.pi / 2).round(12)
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    n = _unit_axis(axis)
    angle = real_array("angle", angle)
    try:
        shape = np.broadcast_shapes(n.shape[:-1], angle.shape)
    except ValueError:
        raise ValueError(
            f"batch shapes do not broadcast: axis {n.shape}, angle {angle.shape}"
        ) from None
    K = skew(np.broadcast_to(n, shape + (3,)))
    s = np.sin(angle)[..., None, None]
    c = np.cos(angle)[..., None, None]
    return np.eye(3) + s * K + (1 - c) * (K @ K)


def axis_angle(R: npt.ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """The axis (unit, (..., 3)) and angle (radians, in [0, pi]) of a rotation: its inverse of
    :func:`rodrigues`. Refuses a matrix that is not a rotation.

    For the identity (angle 0) any axis is right; (0, 0, 1) is returned. At an angle of pi the axis
    and its negative describe the same rotation; either may come back.

    >>> n, a = axis_angle(rotx(0.5))
    >>> n.round(12).tolist(), round(float(a), 12)
    ([1.0, 0.0, 0.0], 0.5)
    """
    R = require_rotation("R", R)
    if R.shape[-1] != 3:
        raise ValueError(f"R must have shape (..., 3, 3); got shape {R.shape}")
    w = 0.5 * np.stack(
        [R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]],
        axis=-1,
    )  # sin(angle) * n
    s = np.linalg.norm(w, axis=-1)
    c = np.clip(0.5 * (np.trace(R, axis1=-2, axis2=-1) - 1), -1.0, 1.0)
    angle = np.arctan2(s, c)
    with np.errstate(invalid="ignore", divide="ignore"):
        n_small = np.where(s[..., None] > 0, w / s[..., None], [0.0, 0.0, 1.0])
        # beyond a quarter turn sin is small near pi: read n from the symmetric part, (1 - c) n n^T
        B = 0.5 * (R + np.swapaxes(R, -1, -2)) - c[..., None, None] * np.eye(3)
        k = np.argmax(np.diagonal(B, axis1=-2, axis2=-1), axis=-1)
        col = np.take_along_axis(B, k[..., None, None], axis=-1)[..., 0]
        n_large = col / np.linalg.norm(col, axis=-1, keepdims=True)
    n_large = np.where(np.sum(n_large * w, axis=-1, keepdims=True) < 0, -n_large, n_large)
    n = np.where((c < 0)[..., None], n_large, n_small)
    return n, angle
