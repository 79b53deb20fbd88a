"""Planar serial arms: the 2R arm of the lecture ("Example: direct kinematics of 2R arm"), and the
3R arm of the exercise (a 2R arm with a wrist joint), solved by reduction to the 2R.

Joint space ``q = (q1, q2)``, operational space ``r = (px, py, theta)``, and ``r = f(q)``:
``px = l1 cos q1 + l2 cos(q1 + q2)``, ``py = l1 sin q1 + l2 sin(q1 + q2)``, ``theta = q1 + q2``.
"""

import numpy as np
import numpy.typing as npt

from ._blocks import blockwise
from ._validate import broadcast, choice, finite_result, positive_array, positive_scalar, real_array
from .rotations import rotz
from .transforms import compose_transforms, homogeneous

__all__ = [
    "fk_2r",
    "joint_positions_2r",
    "fk_2r_chain",
    "ik_2r",
    "jacobian_2r",
    "is_singular_2r",
    "manipulability_2r",
    "velocity_ellipse_2r",
    "joint_rates_2r",
    "fk_3r",
    "ik_3r",
]


def _arm_args(q1, q2, l1, l2):
    return broadcast(
        q1=real_array("q1", q1),
        q2=real_array("q2", q2),
        l1=positive_array("l1", l1),
        l2=positive_array("l2", l2),
    )


def fk_2r(q1: npt.ArrayLike, q2: npt.ArrayLike, l1: npt.ArrayLike, l2: npt.ArrayLike) -> np.ndarray:
    """Forward kinematics: ``[px, py, theta]`` of the tip; a batch gives shape (N, 3).

    >>> fk_2r(0.0, np.pi / 2, 1.0, 0.5).round(12)
    array([1.        , 0.5       , 1.57079633])
    """
    q1, q2, l1, l2 = _arm_args(q1, q2, l1, l2)
    return finite_result("fk_2r", blockwise(_fill_fk_2r, (3,), q1, q2, l1, l2))


def _fill_fk_2r(out, q1, q2, l1, l2):
    """Write the rows ``[px, py, theta]`` of a block of configurations into ``out``."""
    theta = np.add(q1, q2, out=out[:, 2])
    np.add(l1 * np.cos(q1), l2 * np.cos(theta), out=out[:, 0])
    np.add(l1 * np.sin(q1), l2 * np.sin(theta), out=out[:, 1])


def joint_positions_2r(
    q1: npt.ArrayLike, q2: npt.ArrayLike, l1: npt.ArrayLike, l2: npt.ArrayLike
) -> np.ndarray:
    """The base, elbow and tip points, as rows of a (3, 2) array (a batch gives (N, 3, 2)).

    >>> joint_positions_2r(0.0, 0.0, 1.0, 0.5)
    array([[0. , 0. ],
           [1. , 0. ],
           [1.5, 0. ]])
    """
    q1, q2, l1, l2 = _arm_args(q1, q2, l1, l2)
    elbow = np.stack([l1 * np.cos(q1), l1 * np.sin(q1)], axis=-1)
    tip = elbow + np.stack([l2 * np.cos(q1 + q2), l2 * np.sin(q1 + q2)], axis=-1)
    return finite_result("joint_positions_2r", np.stack([np.zeros_like(tip), elbow, tip], axis=-2))


def fk_2r_chain(
    q1: npt.ArrayLike, q2: npt.ArrayLike, l1: npt.ArrayLike, l2: npt.ArrayLike
) -> np.ndarray:
    """The same FK as a chain of homogeneous transforms: ``T_0E = Rz(q1) Tx(l1) Rz(q2) Tx(l2)``.

    Returns the 4x4 pose of the tip frame in the base frame; its translation is (px, py, 0) and its
    rotation is rotz(q1 + q2).

    >>> fk_2r_chain(0.0, np.pi / 2, 1.0, 0.5)[:3, 3].round(12)
    array([1. , 0.5, 0. ])
    """
    q1, q2, l1, l2 = _arm_args(q1, q2, l1, l2)
    finite_result("fk_2r_chain", l1 + l2)  # bounds the tip's distance: no overflow past this
    no_shift = np.zeros(q1.shape + (3,))
    return compose_transforms(
        homogeneous(rotz(q1), no_shift), _along_x(l1), homogeneous(rotz(q2), no_shift), _along_x(l2)
    )


def _along_x(length):
    p = np.zeros(length.shape + (3,))
    p[..., 0] = length
    return homogeneous(np.eye(3), p)


def ik_2r(
    px: npt.ArrayLike,
    py: npt.ArrayLike,
    l1: npt.ArrayLike,
    l2: npt.ArrayLike,
    elbow: str = "down",
    unreachable: str = "raise",
) -> tuple[np.ndarray, np.ndarray]:
    """Inverse kinematics: joint angles ``(q1, q2)`` that put the tip at ``(px, py)``.

    ``elbow="down"`` gives the branch with ``q2 >= 0``, ``elbow="up"`` the one with ``q2 <= 0``.
    A target outside the annulus ``|l1 - l2| <= |p| <= l1 + l2`` raises ``ValueError``, or gives NaN
    with ``unreachable="nan"`` (for workspace plots). ``q1`` is wrapped to (-pi, pi].

    >>> [round(float(q), 12) for q in ik_2r(1.0, 0.5, 1.0, 0.5)]
    [0.0, 1.570796326795]
    >>> ik_2r(3.0, 0.0, 1.0, 0.5)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: target (px, py) = (3, 0) is out of reach: its distance 3 from the base is outside ...
    """
    choice("elbow", elbow, ("down", "up"))
    choice("unreachable", unreachable, ("raise", "nan"))
    px, py, l1, l2 = broadcast(
        px=real_array("px", px),
        py=real_array("py", py),
        l1=positive_array("l1", l1),
        l2=positive_array("l2", l2),
    )
    r2 = px * px + py * py
    c2 = (r2 - l1 * l1 - l2 * l2) / (2 * l1 * l2)
    if np.isnan(c2).any():  # inf - inf or 0 / 0: the inputs over- or underflowed float64
        raise ValueError("ik_2r overflowed: px, py, l1, l2 are too large or too small for float64")
    slack = 1e-12
    out = np.abs(c2) > 1 + slack
    if out.any() and unreachable == "raise":
        k = np.unravel_index(np.argmax(out), out.shape) if out.ndim else ()
        where = f" at index {tuple(map(int, k))}" if out.ndim else ""
        raise ValueError(
            f"target (px, py) = ({px[k]:.6g}, {py[k]:.6g}){where} is out of reach: its distance "
            f"{np.sqrt(r2[k]):.6g} from the base is outside [{abs(l1[k] - l2[k]):.6g}, "
            f"{l1[k] + l2[k]:.6g}] = [|l1 - l2|, l1 + l2]"
        )
    c2 = np.clip(c2, -1.0, 1.0)
    s2 = np.sqrt((1.0 - c2) * (1.0 + c2))
    if elbow == "up":
        s2 = -s2
    q2 = np.arctan2(s2, c2)
    q1 = np.arctan2(py, px) - np.arctan2(l2 * s2, l1 + l2 * c2)
    q1 = np.pi - np.mod(np.pi - q1, 2 * np.pi)
    if out.any():
        q1 = np.where(out, np.nan, q1)
        q2 = np.where(out, np.nan, q2)
    return q1, q2


def jacobian_2r(
    q1: npt.ArrayLike, q2: npt.ArrayLike, l1: npt.ArrayLike, l2: npt.ArrayLike
) -> np.ndarray:
    """Position Jacobian ``d(px, py) / d(q1, q2)``, a 2x2 matrix (a batch gives (N, 2, 2)).

    >>> jacobian_2r(0.0, np.pi / 2, 1.0, 1.0).round(12)
    array([[-1., -1.],
           [ 1.,  0.]])
    """
    q1, q2, l1, l2 = _arm_args(q1, q2, l1, l2)
    s1, c1 = np.sin(q1), np.cos(q1)
    s12, c12 = np.sin(q1 + q2), np.cos(q1 + q2)
    J = np.stack(
        [
            np.stack([-l1 * s1 - l2 * s12, -l2 * s12], -1),
            np.stack([l1 * c1 + l2 * c12, l2 * c12], -1),
        ],
        -2,
    )
    return finite_result("jacobian_2r", J)


def is_singular_2r(
    q1: npt.ArrayLike, q2: npt.ArrayLike, l1: npt.ArrayLike, l2: npt.ArrayLike, tol: float = 1e-9
) -> bool | np.ndarray:
    """True where the arm is singular: ``det J = l1 l2 sin q2`` vanishes (arm straight or folded).

    >>> is_singular_2r(0.3, 0.0, 1.0, 1.0), is_singular_2r(0.3, np.pi, 1.0, 1.0), is_singular_2r(0.3, 1.0, 1.0, 1.0)
    (True, True, False)
    """
    tol = positive_scalar("tol", tol)
    det = np.linalg.det(jacobian_2r(q1, q2, l1, l2))
    _, _, l1, l2 = _arm_args(q1, q2, l1, l2)
    singular = np.abs(det) <= tol * l1 * l2
    return bool(singular) if singular.ndim == 0 else singular


def manipulability_2r(
    q1: npt.ArrayLike, q2: npt.ArrayLike, l1: npt.ArrayLike, l2: npt.ArrayLike
) -> np.ndarray:
    """Yoshikawa's manipulability ``sqrt(det(J J^T))``; for the square 2R Jacobian ``|det J|``,
    which is ``l1 l2 |sin q2|``: the area of the velocity ellipse over pi.

    >>> round(float(manipulability_2r(0.3, np.pi / 2, 1.0, 0.5)), 12)
    0.5
    """
    return finite_result("manipulability_2r", np.abs(np.linalg.det(jacobian_2r(q1, q2, l1, l2))))


def velocity_ellipse_2r(
    q1: npt.ArrayLike, q2: npt.ArrayLike, l1: npt.ArrayLike, l2: npt.ArrayLike, samples: int = 72
) -> np.ndarray:
    """Tip velocities ``J(q) @ (cos t, sin t)`` for ``samples`` angles t: the velocity ellipse.

    Every joint-rate vector of unit length, pushed through the Jacobian; shape ``(samples, 2)``
    (a batch of configurations gives ``(N, samples, 2)``). Its semi-axes are the singular values of
    J. At a singular configuration it flattens into a line segment.

    >>> velocity_ellipse_2r(0.0, np.pi / 2, 1.0, 1.0, samples=4).round(12)
    array([[-1.,  1.],
           [-1.,  0.],
           [ 1., -1.],
           [ 1., -0.]])
    """
    samples = positive_scalar("samples", samples)
    if samples != int(samples) or samples < 3:
        raise ValueError(f"samples must be a whole number >= 3; got {samples}")
    J = jacobian_2r(q1, q2, l1, l2)
    t = np.linspace(0.0, 2 * np.pi, int(samples), endpoint=False)
    unit = np.stack([np.cos(t), np.sin(t)], axis=0)  # (2, samples): unit joint rates as columns
    return finite_result("velocity_ellipse_2r", np.swapaxes(J @ unit, -1, -2))


def joint_rates_2r(
    q1: npt.ArrayLike, q2: npt.ArrayLike, l1: npt.ArrayLike, l2: npt.ArrayLike, p_dot: npt.ArrayLike
) -> np.ndarray:
    """Joint rates ``q_dot`` that move the tip at velocity ``p_dot``: solves ``J(q) q_dot = p_dot``.

    Refuses a singular configuration (``det J = 0``), where no joint rate gives some velocities.

    >>> joint_rates_2r(0.0, np.pi / 2, 1.0, 1.0, [0.0, 1.0]).round(12)
    array([ 1., -1.])
    """
    J = jacobian_2r(q1, q2, l1, l2)
    v = real_array("p_dot", p_dot, tail=(2,))
    singular = is_singular_2r(q1, q2, l1, l2)
    if np.any(singular):
        raise ValueError(
            "the arm is singular there (q2 = 0 or pi: det J = l1 l2 sin q2 = 0); "
            "no joint rates give every tip velocity"
        )
    try:
        shape = np.broadcast_shapes(J.shape[:-2], v.shape[:-1])
    except ValueError:
        raise ValueError(
            f"batch shapes do not broadcast: configurations {J.shape[:-2]}, p_dot {v.shape}"
        ) from None
    J = np.broadcast_to(J, shape + (2, 2))
    v = np.broadcast_to(v, shape + (2,))
    return finite_result("joint_rates_2r", np.linalg.solve(J, v[..., None])[..., 0])


# ----------------------------------------------------------------------------- the planar 3R arm


def fk_3r(
    q1: npt.ArrayLike,
    q2: npt.ArrayLike,
    q3: npt.ArrayLike,
    l1: npt.ArrayLike,
    l2: npt.ArrayLike,
    l3: npt.ArrayLike,
) -> np.ndarray:
    """Tool pose ``[px, py, phi]`` of a planar 3R arm: ``Rz(q1) Tx(l1) Rz(q2) Tx(l2) Rz(q3) Tx(l3)``,
    so the tool angle is ``phi = q1 + q2 + q3``; a batch gives shape (N, 3).

    >>> fk_3r(0.0, np.pi / 2, -np.pi / 2, 1.0, 0.5, 0.2).round(12)
    array([1.2, 0.5, 0. ])
    """
    q1, q2, q3, l1, l2, l3 = broadcast(
        q1=real_array("q1", q1),
        q2=real_array("q2", q2),
        q3=real_array("q3", q3),
        l1=positive_array("l1", l1),
        l2=positive_array("l2", l2),
        l3=positive_array("l3", l3),
    )
    wrist = fk_2r(q1, q2, l1, l2)
    phi = wrist[..., 2] + q3
    return finite_result(
        "fk_3r",
        np.stack(
            [wrist[..., 0] + l3 * np.cos(phi), wrist[..., 1] + l3 * np.sin(phi), phi], axis=-1
        ),
    )


def ik_3r(
    px: npt.ArrayLike,
    py: npt.ArrayLike,
    phi: npt.ArrayLike,
    l1: npt.ArrayLike,
    l2: npt.ArrayLike,
    l3: npt.ArrayLike,
    elbow: str = "down",
) -> np.ndarray:
    """Joint angles ``[q1, q2, q3]`` that put the tool of a planar 3R arm at ``(px, py)`` turned by
    ``phi``: the wrist point ``w = p - l3 (cos phi, sin phi)`` is a 2R target (:func:`ik_2r`, whose
    ``elbow`` branch it takes), and ``q3 = phi - q1 - q2`` (wrapped to (-pi, pi]). A tool pose whose
    wrist point the 2R arm cannot reach raises ``ValueError``.

    >>> ik_3r(1.2, 0.5, 0.0, 1.0, 0.5, 0.2).round(12)
    array([ 0.        ,  1.57079633, -1.57079633])
    """
    px, py, phi, l3 = broadcast(
        px=real_array("px", px),
        py=real_array("py", py),
        phi=real_array("phi", phi),
        l3=positive_array("l3", l3),
    )
    try:
        q1, q2 = ik_2r(px - l3 * np.cos(phi), py - l3 * np.sin(phi), l1, l2, elbow)
    except ValueError as refused:
        if "out of reach" not in str(refused):
            raise
        raise ValueError(
            "the tool pose is out of reach: "
            + str(refused).replace("target (px, py)", "the wrist point p - l3 (cos phi, sin phi)")
        ) from None
    q3 = np.pi - np.mod(np.pi - (phi - q1 - q2), 2 * np.pi)
    return finite_result("ik_3r", np.stack([q1, q2, q3], axis=-1))
