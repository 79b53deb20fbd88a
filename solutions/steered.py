"""Wheeled bases steered by turning a wheel: the rear-driven car (the chapter's example) and the
front-driven tricycle (the exercise's), both with the reference point at the middle of the rear
axle and wheelbase ``L`` (rear axle to front wheel).

The rear wheels cannot slide sideways, so the reference point moves along the robot's x axis; the
front wheel cannot slide across its own direction, turned by the steering angle ``alpha``. A body
velocity ``[v, omega]`` (forward speed, turn rate) then follows from one wheel's speed and alpha.
"""

import numpy as np
import numpy.typing as npt

from ._validate import broadcast, finite_result, positive_array, positive_scalar, real_array

__all__ = ["car_velocity", "tricycle_velocity", "drive_segments", "tricycle_trace"]


def car_velocity(v_rear: npt.ArrayLike, alpha: npt.ArrayLike, L: npt.ArrayLike) -> np.ndarray:
    """``[v, omega]`` of a car driven by its rear wheels at ``v_rear`` (m/s), steered by ``alpha``:
    ``v = v_rear`` and ``omega = v_rear tan(alpha) / L``; alpha within (-pi/2, pi/2).

    >>> car_velocity(1.0, np.pi / 4, 2.0).round(12)
    array([1. , 0.5])
    """
    v, alpha, L = broadcast(
        v_rear=real_array("v_rear", v_rear),
        alpha=real_array("alpha", alpha),
        L=positive_array("L", L),
    )
    if np.any(np.abs(alpha) >= np.pi / 2):
        raise ValueError(
            f"a rear-driven car steers by |alpha| < pi/2; got {float(np.max(np.abs(alpha))):.6g}"
        )
    return finite_result("car_velocity", np.stack([v, v * np.tan(alpha) / L], axis=-1))


def tricycle_velocity(v_front: npt.ArrayLike, alpha: npt.ArrayLike, L: npt.ArrayLike) -> np.ndarray:
    """``[v, omega]`` of a tricycle whose steered front wheel drives at ``v_front`` (m/s) along
    its own direction ``alpha``: ``v = v_front cos(alpha)``, ``omega = v_front sin(alpha) / L``.

    >>> tricycle_velocity(1.0, np.pi / 2, 0.5).round(12)   # wheel across: a turn on the spot
    array([0., 2.])
    """
    v, alpha, L = broadcast(
        v_front=real_array("v_front", v_front),
        alpha=real_array("alpha", alpha),
        L=positive_array("L", L),
    )
    return finite_result(
        "tricycle_velocity", np.stack([v * np.cos(alpha), v * np.sin(alpha) / L], axis=-1)
    )


def drive_segments(
    pose0: npt.ArrayLike, twists: npt.ArrayLike, durations: npt.ArrayLike
) -> np.ndarray:
    """Poses ``[x, y, theta]`` after each segment of constant body velocity ``[v, omega]``,
    integrated exactly (a straight line or an arc); shape (segments, 3).

    >>> drive_segments([0, 0, 0], [[1.0, 0.0], [0.0, np.pi]], [2.0, 0.5]).round(12)
    array([[2.        , 0.        , 0.        ],
           [2.        , 0.        , 1.57079633]])
    """
    pose = real_array("pose0", pose0, tail=(3,)).copy()
    if pose.shape != (3,):
        raise ValueError(f"pose0 must be one pose [x, y, theta]; got shape {pose.shape}")
    twists = real_array("twists", twists, tail=(2,))
    durations = real_array("durations", durations)
    if twists.ndim != 2 or durations.shape != twists.shape[:1] or np.any(durations < 0):
        raise ValueError(
            f"twists (n, 2) and durations (n,) >= 0 must match; got {twists.shape} "
            f"and {durations.shape}"
        )
    out = []
    for (v, omega), t in zip(twists, durations):
        dtheta = omega * t
        chord = v * t * np.sinc(dtheta / (2 * np.pi))  # np.sinc(x) = sin(pi x) / (pi x)
        heading = pose[2] + dtheta / 2
        pose = pose + [chord * np.cos(heading), chord * np.sin(heading), dtheta]
        out.append(pose)
    return finite_result("drive_segments", np.array(out))


def tricycle_trace(
    segments: npt.ArrayLike, L: npt.ArrayLike, pose0: npt.ArrayLike = (0.0, 0.0, 0.0)
) -> np.ndarray:
    """Poses of a tricycle (:func:`tricycle_velocity`) after each segment ``[v_front, alpha,
    duration]`` of constant front-wheel speed (m/s) and steering angle (rad); shape (n, 3).

    >>> tricycle_trace([[0.5, 0.0, 2.0], [0.5, np.pi / 2, 1.0]], 0.5)[-1].round(12)
    array([1., 0., 1.])
    """
    segments = real_array("segments", segments, tail=(3,))
    if segments.ndim != 2:
        raise ValueError(f"segments must have shape (n, 3); got {segments.shape}")
    L = positive_scalar("L", L)
    try:
        twists = tricycle_velocity(segments[:, 0], segments[:, 1], L)
        return drive_segments(pose0, twists, segments[:, 2])
    except ValueError as err:  # durations < 0, pose0's shape, an overflow: name this function
        raise ValueError(f"tricycle_trace: {err}") from None
