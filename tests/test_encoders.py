"""Encoder odometry and calibration (solutions.diffdrive), and the camera chain of
solutions.transforms: oracles and properties."""

import numpy as np
import pytest
import pytransform3d.transformations as pt
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from solutions.diffdrive import (
    EPUCK,
    calibrate_drive,
    integrate_odometry,
    odometry_from_ticks,
    ticks_to_radians,
)
from solutions.transforms import camera_to_world, homogeneous, world_to_camera


def simulate(left, right, r, d):
    """Final pose after driving the wheel angles ``left``, ``right`` (rad) in 1000 exact steps."""
    return integrate_odometry(np.full(1000, left / 1000), np.full(1000, right / 1000), r, d)[-1]


@given(
    r=st.floats(0.015, 0.025),
    d=st.floats(0.04, 0.07),
    steps=st.integers(200, 3000),
    turn=st.integers(200, 3000),
)
def test_calibration_recovers_r_and_d_from_simulated_drives(r, d, steps, turn):
    straight = simulate(*ticks_to_radians([steps, steps]), r, d)
    spin = simulate(*ticks_to_radians([-turn, turn]), r, d)
    r_hat, d_hat = calibrate_drive((steps, steps), np.hypot(*straight[:2]), (-turn, turn), spin[2])
    assert r_hat == pytest.approx(r, rel=1e-9) and d_hat == pytest.approx(d, rel=1e-9)


@pytest.mark.parametrize(
    "kwargs, words",
    [
        (dict(straight_ticks=(0, 0)), "straight_ticks must add up to a forward drive"),
        (dict(spin_ticks=(1000, -1000)), "must turn the same way"),
        (dict(distance=-1.0), "distance must be positive"),
        (dict(straight_ticks=(1, 2, 3)), "straight_ticks"),
    ],
)
def test_calibration_refuses_bad_drives_by_name(kwargs, words):
    args = dict(straight_ticks=(1000, 1000), distance=0.1288, spin_ticks=(-1000, 1000), angle=4.9)
    with pytest.raises(ValueError, match=words):
        calibrate_drive(**{**args, **kwargs})


def test_ticks_odometry_is_the_midpoint_rule_on_differenced_readings():
    rng = np.random.default_rng(9)
    tl, tr = np.cumsum(rng.integers(0, 40, (2, 50)), axis=1)
    poses = odometry_from_ticks(tl, tr, EPUCK.wheel_radius, EPUCK.axle_length)
    dl, dr = (np.diff(t) * 2 * np.pi / 1000 for t in (tl, tr))
    # the midpoint rule written out step by step, independently of integrate_odometry
    pose, out = np.zeros(3), [np.zeros(3)]
    for a, b in zip(dl, dr):
        ds, dth = EPUCK.wheel_radius * (a + b) / 2, EPUCK.wheel_radius * (b - a) / EPUCK.axle_length
        pose = pose + [ds * np.cos(pose[2] + dth / 2), ds * np.sin(pose[2] + dth / 2), dth]
        out.append(pose)
    np.testing.assert_allclose(poses, out, rtol=1e-12, atol=1e-12)
    assert poses.shape == (50, 3)
    with pytest.raises(ValueError, match="same length"):
        odometry_from_ticks([0, 1], [0, 1, 2], 0.02, 0.05)
    with pytest.raises(ValueError, match="ticks_l must be a 1-D array"):
        odometry_from_ticks([[0, 1]], [[0, 1]], 0.02, 0.05)


def _random_transform(rng):
    return homogeneous(Rotation.random(random_state=rng).as_matrix(), rng.normal(size=3))


def test_camera_chain_against_pytransform3d():
    rng = np.random.default_rng(3)
    for _ in range(20):
        T_WR, T_RC = _random_transform(rng), _random_transform(rng)
        p_C = rng.normal(size=3)
        T_WC = pt.concat(T_RC, T_WR)  # pytransform3d: concat(A2B, B2C) = B2C @ A2B
        want = pt.transform(T_WC, np.r_[p_C, 1.0])[:3]
        np.testing.assert_allclose(camera_to_world(T_WR, T_RC, p_C), want, atol=1e-12)
        back = pt.transform(pt.invert_transform(T_WC), np.r_[want, 1.0])[:3]
        np.testing.assert_allclose(world_to_camera(T_WR, T_RC, want), back, atol=1e-12)
        np.testing.assert_allclose(world_to_camera(T_WR, T_RC, want), p_C, atol=1e-12)


def test_camera_chain_broadcasts_and_refuses_a_reflection():
    rng = np.random.default_rng(4)
    T_WR, T_RC = _random_transform(rng), _random_transform(rng)
    points = rng.normal(size=(6, 3))
    np.testing.assert_allclose(
        camera_to_world(T_WR, T_RC, points),
        [camera_to_world(T_WR, T_RC, p) for p in points],
        atol=1e-14,
    )
    bad = np.diag([1.0, 1.0, -1.0, 1.0])
    with pytest.raises(ValueError, match="T_RC"):
        camera_to_world(T_WR, bad, points)
