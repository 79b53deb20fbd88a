"""Homogeneous transforms (lecture: "Homogenous Transform").

``T_AB = [[R_AB, p_A], [0, 1]]`` expresses a point known in {B} in {A}:
``Q_A = R_AB @ Q_B + p_A``, where ``p_A`` is the origin of {B} seen from {A}.
Works for 3D (4x4) and planar (3x3) transforms alike.
"""

import numpy as np
import numpy.typing as npt

from ._validate import finite_result, positive_scalar, real_array, square_matrices
from .rotations import _chain, require_rotation

__all__ = [
    "homogeneous",
    "transform_point",
    "invert_transform",
    "compose_transforms",
    "camera_to_world",
    "world_to_camera",
    "require_transform",
]


def homogeneous(R: npt.ArrayLike, p: npt.ArrayLike) -> np.ndarray:
    """The homogeneous transform with rotation ``R`` (n x n) and translation ``p`` (n).

    >>> homogeneous(np.eye(3), [1.0, 2.0, 3.0])
    array([[1., 0., 0., 1.],
           [0., 1., 0., 2.],
           [0., 0., 1., 3.],
           [0., 0., 0., 1.]])
    """
    R = require_rotation("R", R)
    n = R.shape[-1]
    p = real_array("p", p, tail=(n,))
    try:
        batch = np.broadcast_shapes(R.shape[:-2], p.shape[:-1])
    except ValueError:
        raise ValueError(f"batch shapes do not broadcast: R {R.shape}, p {p.shape}") from None
    T = np.zeros(batch + (n + 1, n + 1))
    T[..., :n, :n] = R
    T[..., :n, n] = p
    T[..., n, n] = 1.0
    return T


def require_transform(
    name: str, T: npt.ArrayLike, rotation: bool = False, tol: float = 1e-9
) -> np.ndarray:
    """Return ``T`` if it is a homogeneous transform (last row 0 ... 0 1; optionally a rotation block).

    >>> require_transform("T", np.zeros((4, 4)))
    Traceback (most recent call last):
    ...
    ValueError: T must have last row [0, 0, 0, 1]; got [0.0, 0.0, 0.0, 0.0]
    """
    T = square_matrices(name, T, sizes=(3, 4))
    tol = positive_scalar("tol", tol)
    if not isinstance(rotation, (bool, np.bool_)):
        raise TypeError(
            f"rotation must be True or False; got {type(rotation).__name__} {rotation!r:.60}"
        )
    n = T.shape[-1] - 1
    want = np.zeros(n + 1)
    want[n] = 1.0
    last = T[..., n, :]
    bad = ~(np.abs(last - want).max(axis=-1) <= tol)
    if bad.any():
        got = last[np.unravel_index(np.argmax(bad), bad.shape)] if bad.ndim else last
        raise ValueError(
            f"{name} must have last row [{', '.join(['0'] * n)}, 1]; got {got.tolist()}"
        )
    if rotation:
        require_rotation(f"the rotation block {name}[:{n}, :{n}]", T[..., :n, :n], tol)
    return T


def transform_point(T: npt.ArrayLike, q: npt.ArrayLike) -> np.ndarray:
    """Express a point ``q`` known in {B} in {A}: ``R q + p``. ``q`` is a vector or a batch of rows.

    >>> T_AB = homogeneous(np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]]), [1.0, 0, 0])
    >>> transform_point(T_AB, [1.0, 0, 0])
    array([1., 1., 0.])
    """
    T = require_transform("T", T)
    n = T.shape[-1] - 1
    q = real_array("q", q, tail=(n,))
    try:
        np.broadcast_shapes(T.shape[:-2], q.shape[:-1])
    except ValueError:
        raise ValueError(f"batch shapes do not broadcast: T {T.shape}, q {q.shape}") from None
    return finite_result(
        "transform_point", np.einsum("...ij,...j->...i", T[..., :n, :n], q) + T[..., :n, n]
    )


def invert_transform(T: npt.ArrayLike) -> np.ndarray:
    """Inverse of a rigid transform: ``[[R^T, -R^T p], [0, 1]]``. Refuses a non-rotation block.

    >>> T = homogeneous(np.eye(3), [1.0, 2.0, 3.0])
    >>> invert_transform(T)[:3, 3]
    array([-1., -2., -3.])
    """
    T = require_transform("T", T, rotation=True)
    n = T.shape[-1] - 1
    Rt = np.swapaxes(T[..., :n, :n], -1, -2)
    out = np.zeros_like(T)
    out[..., :n, :n] = Rt
    out[..., :n, n] = -np.einsum("...ij,...j->...i", Rt, T[..., :n, n])
    out[..., n, n] = 1.0
    return finite_result("invert_transform", out)


def compose_transforms(*Ts: npt.ArrayLike) -> np.ndarray:
    """Chain of frames, left to right: ``compose_transforms(T_AB, T_BC) = T_AC``.

    >>> T = compose_transforms(homogeneous(np.eye(3), [1.0, 0, 0]), homogeneous(np.eye(3), [0, 2.0, 0]))
    >>> T[:3, 3]
    array([1., 2., 0.])
    """
    if not Ts:
        raise TypeError("compose_transforms needs at least one transform")
    return _chain("Ts", [require_transform(f"Ts[{k}]", T) for k, T in enumerate(Ts)])


def camera_to_world(T_WR, T_RC, p_C):
    """A point sensed in the camera frame {C}, in the world {W}: ``T_WR T_RC p_C``.

    ``T_WR`` is the robot's pose in the world, ``T_RC`` the camera's pose on the robot; ``p_C``
    one point or a batch of rows.

    >>> T_WR = homogeneous(np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]]), [1.0, 2.0, 0])
    >>> T_RC = homogeneous(np.eye(3), [0.03, 0, 0.02])
    >>> camera_to_world(T_WR, T_RC, [0.1, 0, 0]).round(12)
    array([1.  , 2.13, 0.02])
    """
    return _point_through(_camera_pose(T_WR, T_RC), "p_C", p_C)


def world_to_camera(T_WR, T_RC, p_W):
    """A world point in the camera frame: ``(T_WR T_RC)^-1 p_W = T_RC^-1 T_WR^-1 p_W``.

    >>> T_WR = homogeneous(np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]]), [1.0, 2.0, 0])
    >>> T_RC = homogeneous(np.eye(3), [0.03, 0, 0.02])
    >>> world_to_camera(T_WR, T_RC, [1.0, 2.13, 0.02]).round(12)
    array([0.1, 0. , 0. ])
    """
    return _point_through(invert_transform(_camera_pose(T_WR, T_RC)), "p_W", p_W)


def _camera_pose(T_WR, T_RC):
    """T_WC = T_WR T_RC, its errors naming the arguments."""
    T_WR = require_transform("T_WR", T_WR, rotation=True)
    T_RC = require_transform("T_RC", T_RC, rotation=True)
    try:
        return compose_transforms(T_WR, T_RC)
    except ValueError as problem:
        raise ValueError(f"T_WR @ T_RC: {problem}") from None


def _point_through(T, name, point):
    """transform_point(T, point), its errors naming the argument ``name``."""
    point = real_array(name, point, tail=(T.shape[-1] - 1,))
    try:
        return transform_point(T, point)
    except ValueError as problem:
        raise ValueError(f"{name}: {problem}") from None
