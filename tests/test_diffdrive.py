"""Tests of solutions.diffdrive: e-puck wheel kinematics, inertial velocity and odometry."""

import dataclasses

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from solutions import diffdrive
from solutions.diffdrive import (
    EPUCK,
    METHODS,
    DiffDrive,
    body_to_inertial,
    body_velocity,
    integrate_odometry,
    odometry_step,
    ticks_to_radians,
    wheel_distance,
)
from solutions.rotations import rotz

R, D = EPUCK.wheel_radius, EPUCK.axle_length
speeds = st.floats(-EPUCK.max_wheel_speed, EPUCK.max_wheel_speed)
headings = st.floats(-np.pi, np.pi)
poses = st.tuples(st.floats(-2, 2), st.floats(-2, 2), headings)
increments = st.floats(
    -2.0, 2.0
)  # wheel turns per step, rad (an e-puck at top speed: 0.4 rad in 64 ms)


def left_wheel(pose, d):
    """Where the left wheel touches the ground: d/2 to the left of the centre (+y_R)."""
    x, y, theta = pose
    return np.array([x - d / 2 * np.sin(theta), y + d / 2 * np.cos(theta)])


def unicycle_truth(pose0, w_l, w_r, dt, r, d):
    """Pose after ``dt`` s at constant wheel speeds, by solve_ivp on the unicycle ODE (rtol=atol=1e-12)."""
    v, omega = r * (w_l + w_r) / 2, r * (w_r - w_l) / d

    def rhs(_, s):
        return [v * np.cos(s[2]), v * np.sin(s[2]), omega]

    sol = solve_ivp(
        rhs, (0.0, dt), pose0, method="DOP853", rtol=1e-12, atol=1e-12, max_step=dt / 20
    )
    assert sol.success
    return sol.y[:, -1]


def circle_truth(pose0, w_l, w_r, T, r, d):
    """Closed form: constant wheel speeds drive a circle of radius v / omega (omega != 0)."""
    x, y, theta = pose0
    v, omega = r * (w_l + w_r) / 2, r * (w_r - w_l) / d
    rho = v / omega
    theta_T = theta + omega * T
    return np.array(
        [
            x + rho * (np.sin(theta_T) - np.sin(theta)),
            y - rho * (np.cos(theta_T) - np.cos(theta)),
            theta_T,
        ]
    )


# ---------------------------------------------------------------------------------------- examples


def test_epuck_parameters():
    assert EPUCK == DiffDrive(
        wheel_radius=0.0205, axle_length=0.052, steps_per_rev=1000, max_wheel_speed=6.28
    )
    assert METHODS == ("euler", "midpoint", "exact")


def test_wheel_distance_is_r_phi():
    assert wheel_distance(2 * np.pi, R) == pytest.approx(2 * np.pi * 0.0205, rel=1e-15)
    np.testing.assert_allclose(
        wheel_distance([0.0, 1.0, -2.0], 0.5), [0.0, 0.5, -1.0], rtol=0, atol=0
    )


def test_ticks_to_radians():
    assert ticks_to_radians(1000) == pytest.approx(2 * np.pi, rel=1e-15)
    assert ticks_to_radians(500) == pytest.approx(np.pi, rel=1e-15)
    assert ticks_to_radians(-250, steps_per_rev=500) == pytest.approx(-np.pi, rel=1e-15)
    assert ticks_to_radians(np.arange(3)).shape == (3,)


def test_one_wheel_moving_moves_the_centre_by_half():
    # Lecture: only the right wheel turns by phi: the centre moves r phi / 2, the heading r phi / d.
    w = 3.0
    xi = body_velocity(0.0, w, R, D)
    np.testing.assert_allclose(xi, [R * w / 2, 0.0, R * w / D], rtol=1e-15, atol=0)
    phi = 0.2
    step = odometry_step([0.0, 0.0, 0.0], 0.0, phi, R, D, method="euler")
    assert np.hypot(step[0], step[1]) == pytest.approx(wheel_distance(phi, R) / 2, rel=1e-15)
    assert step[2] == pytest.approx(R * phi / D, rel=1e-15)


def test_theta_dot_formula():
    for wl, wr in [(1.0, 2.0), (2.0, 1.0), (-3.0, 3.0), (4.0, 4.0)]:
        assert body_velocity(wl, wr, R, D)[2] == pytest.approx(R * (wr - wl) / D, rel=1e-15, abs=0)
        assert body_velocity(wl, wr, R, D)[0] == pytest.approx(R * (wl + wr) / 2, rel=1e-15, abs=0)


def test_straight_and_spinning():
    np.testing.assert_array_equal(body_velocity(1.0, 1.0, 0.02, 0.05), [0.02, 0.0, 0.0])
    np.testing.assert_allclose(body_velocity(-1.0, 1.0, 0.02, 0.05), [0.0, 0.0, 0.8], rtol=1e-15)
    np.testing.assert_allclose(body_velocity(1.0, -1.0, 0.02, 0.05), [0.0, 0.0, -0.8], rtol=1e-15)


def test_inertial_velocity_is_the_body_velocity_rotated():
    # Lecture: x_I = cos(theta) x_R - sin(theta) y_R, y_I = sin(theta) x_R + cos(theta) y_R, theta passes.
    np.testing.assert_allclose(
        body_to_inertial([1.0, 0.0, 0.5], np.pi / 2), [0.0, 1.0, 0.5], atol=1e-15
    )
    xi_R = np.array([0.3, -0.2, 0.7])
    th = 2.1
    expected = [np.cos(th) * 0.3 + np.sin(th) * 0.2, np.sin(th) * 0.3 - np.cos(th) * 0.2, 0.7]
    np.testing.assert_allclose(body_to_inertial(xi_R, th), expected, rtol=0, atol=1e-15)
    np.testing.assert_allclose(body_to_inertial(xi_R, th), rotz(th) @ xi_R, rtol=0, atol=1e-15)


def test_odometry_examples():
    np.testing.assert_allclose(odometry_step([0.0, 0.0, 0.0], 1.0, 1.0, 0.02, 0.05), [0.02, 0, 0])
    np.testing.assert_allclose(
        odometry_step([0.0, 0.0, 0.0], -1.0, 1.0, 0.02, 0.05, method="exact"),
        [0.0, 0.0, 0.8],
        rtol=0,
        atol=1e-15,
    )
    np.testing.assert_allclose(
        integrate_odometry([1.0, 1.0], [1.0, 1.0], 0.02, 0.05),
        [[0, 0, 0], [0.02, 0, 0], [0.04, 0, 0]],
        rtol=0,
        atol=1e-15,
    )


@pytest.mark.parametrize("method", METHODS)
def test_straight_driving_is_exact_for_every_method(method):
    pose = odometry_step([1.0, 2.0, np.pi / 3], 0.5, 0.5, R, D, method=method)
    ds = R * 0.5
    np.testing.assert_allclose(
        pose,
        [1 + ds * np.cos(np.pi / 3), 2 + ds * np.sin(np.pi / 3), np.pi / 3],
        rtol=0,
        atol=1e-15,
    )


@pytest.mark.parametrize("method", METHODS)
def test_turning_on_the_spot_does_not_move_the_centre(method):
    pose = odometry_step([1.0, 2.0, 0.3], -0.7, 0.7, R, D, method=method)
    np.testing.assert_allclose(pose, [1.0, 2.0, 0.3 + 2 * R * 0.7 / D], rtol=0, atol=1e-15)


def test_methods_differ_on_a_curve():
    a = odometry_step([0.0, 0.0, 0.0], 0.0, 1.0, R, D, method="euler")
    b = odometry_step([0.0, 0.0, 0.0], 0.0, 1.0, R, D, method="midpoint")
    c = odometry_step([0.0, 0.0, 0.0], 0.0, 1.0, R, D, method="exact")
    assert a[1] == 0.0 and b[1] > 0 and c[1] > 0  # Euler keeps the start heading
    assert np.hypot(*c[:2]) < np.hypot(*b[:2])  # the chord is shorter than the arc
    assert a[2] == b[2] == c[2]


def test_exact_arc_pivots_about_the_still_wheel():
    # Left wheel at rest: the robot turns about it, so that wheel's contact point does not move.
    pose0 = np.array([0.3, -0.1, 1.0])
    pose = odometry_step(pose0, 0.0, 3.0, R, D, method="exact")
    np.testing.assert_allclose(left_wheel(pose, D), left_wheel(pose0, D), rtol=0, atol=1e-15)


# ------------------------------------------------------------------------------------ broadcasting


def test_batch_shapes():
    w = np.linspace(-1, 1, 5)
    assert body_velocity(w, 1.0, R, D).shape == (5, 3)
    assert body_velocity(w[:, None], w, R, D).shape == (5, 5, 3)
    assert body_to_inertial(np.ones((5, 3)), w).shape == (5, 3)
    assert body_to_inertial([1.0, 0.0, 0.0], w).shape == (5, 3)
    assert odometry_step([0.0, 0.0, 0.0], w, w, R, D).shape == (5, 3)
    assert odometry_step(np.zeros((5, 3)), w, 0.0, R, D).shape == (5, 3)
    assert odometry_step(np.zeros((5, 3)), 0.1, 0.2, R, D).shape == (5, 3)
    assert integrate_odometry(w, w, R, D).shape == (6, 3)
    assert integrate_odometry([], [], R, D).shape == (1, 3)


def test_batched_step_equals_single_steps():
    poses = np.array([[0.0, 0.0, 0.0], [1.0, -1.0, 2.0], [0.5, 0.5, -3.0]])
    dl, dr = np.array([0.1, -0.4, 1.0]), np.array([0.3, 0.4, 1.0])
    for method in METHODS:
        batch = odometry_step(poses, dl, dr, R, D, method=method)
        for k in range(3):
            np.testing.assert_array_equal(
                batch[k], odometry_step(poses[k], dl[k], dr[k], R, D, method)
            )


# ---------------------------------------------------------------------------------------- errors


@pytest.mark.parametrize("arg", ["r", "d"])
@pytest.mark.parametrize("value", [0.0, -0.02])
def test_non_positive_radius_or_axle(arg, value):
    args = {"phi_dot_l": 1.0, "phi_dot_r": 1.0, "r": R, "d": D, arg: value}
    with pytest.raises(ValueError, match=rf"^{arg} must be positive"):
        body_velocity(**args)
    args = {"pose": [0.0, 0.0, 0.0], "dphi_l": 1.0, "dphi_r": 1.0, "r": R, "d": D, arg: value}
    with pytest.raises(ValueError, match=rf"^{arg} must be positive"):
        odometry_step(**args)
    args = {"dphi_l": [1.0], "dphi_r": [1.0], "r": R, "d": D, arg: value}
    with pytest.raises(ValueError, match=rf"^{arg} must be positive"):
        integrate_odometry(**args)
    with pytest.raises(ValueError, match=r"^r must be positive"):
        wheel_distance(1.0, value)


@pytest.mark.parametrize("arg", ["phi_dot_l", "phi_dot_r"])
def test_non_finite_wheel_speed(arg):
    args = {"phi_dot_l": 1.0, "phi_dot_r": 1.0, "r": R, "d": D, arg: np.nan}
    with pytest.raises(ValueError, match=rf"^{arg} must be finite"):
        body_velocity(**args)
    args[arg] = "fast"
    with pytest.raises(TypeError, match=rf"^{arg} must"):
        body_velocity(**args)


@pytest.mark.parametrize("method", ["rk4", "Euler", "", None])
def test_unknown_method(method):
    with pytest.raises(
        ValueError, match=r"^method must be one of 'euler', 'midpoint', 'exact'; got"
    ):
        odometry_step([0.0, 0.0, 0.0], 1.0, 1.0, R, D, method=method)
    with pytest.raises(ValueError, match=r"^method must be one of"):
        integrate_odometry([1.0], [1.0], R, D, method=method)


def test_odometry_step_errors():
    with pytest.raises(ValueError, match=r"^pose must have shape \(\.\.\., 3\); got shape \(2,\)"):
        odometry_step([0.0, 0.0], 1.0, 1.0, R, D)
    with pytest.raises(ValueError, match=r"^pose must be finite"):
        odometry_step([0.0, 0.0, np.inf], 1.0, 1.0, R, D)
    with pytest.raises(ValueError, match=r"^dphi_r must be finite"):
        odometry_step([0.0, 0.0, 0.0], 1.0, np.nan, R, D)
    with pytest.raises(
        ValueError, match=r"batch shapes do not broadcast: pose \(4, 3\), wheel increments \(5,\)"
    ):
        odometry_step(np.zeros((4, 3)), np.zeros(5), 0.0, R, D)
    with pytest.raises(
        ValueError, match=r"shapes do not broadcast together: dphi_l \(2,\), dphi_r \(3,\)"
    ):
        odometry_step([0.0, 0.0, 0.0], np.zeros(2), np.zeros(3), R, D)


def test_integrate_odometry_errors():
    with pytest.raises(
        ValueError,
        match=r"dphi_l and dphi_r must be 1-D arrays of the same length "
        r".*got shapes \(2,\) and \(3,\)",
    ):
        integrate_odometry([1.0, 1.0], [1.0, 1.0, 1.0], R, D)
    with pytest.raises(
        ValueError, match=r"dphi_l and dphi_r must be 1-D .*got shapes \(\) and \(\)"
    ):
        integrate_odometry(1.0, 1.0, R, D)
    with pytest.raises(
        ValueError, match=r"^pose0 must have shape \(3,\) = \[x, y, theta\]; got shape \(2,\)"
    ):
        integrate_odometry([1.0], [1.0], R, D, pose0=(0.0, 0.0))
    with pytest.raises(
        ValueError, match=r"^r and d must be scalars here; got shapes \(2,\) and \(\)"
    ):
        integrate_odometry([1.0], [1.0], [R, R], D)
    with pytest.raises(ValueError, match=r"^dphi_l must be finite"):
        integrate_odometry([np.nan], [1.0], R, D)
    with pytest.raises(TypeError, match=r"^dphi_r must"):
        integrate_odometry([1.0], ["x"], R, D)


def test_other_errors():
    with pytest.raises(ValueError, match=r"^xi_R must have shape \(\.\.\., 3\); got shape \(2,\)"):
        body_to_inertial([1.0, 0.0], 0.0)
    with pytest.raises(ValueError, match=r"^theta must be finite"):
        body_to_inertial([1.0, 0.0, 0.0], np.nan)
    with pytest.raises(
        ValueError, match=r"batch shapes do not broadcast: xi_R \(2, 3\), theta \(3,\)"
    ):
        body_to_inertial(np.zeros((2, 3)), np.zeros(3))
    with pytest.raises(ValueError, match=r"^steps_per_rev must be positive"):
        ticks_to_radians(10, steps_per_rev=0)
    with pytest.raises(TypeError, match=r"^ticks must"):
        ticks_to_radians(None)
    with pytest.raises(ValueError, match=r"^phi must be finite"):
        wheel_distance(np.inf, R)


# -------------------------------------------------------------------------------------- properties


@given(speeds, speeds, headings, st.floats(0.001, 1.0))
def test_euler_step_is_the_inertial_velocity_times_dt(w_l, w_r, theta, dt):
    xi_I = body_to_inertial(body_velocity(w_l, w_r, R, D), theta)
    step = odometry_step([0.0, 0.0, theta], w_l * dt, w_r * dt, R, D, method="euler")
    np.testing.assert_allclose(step - [0.0, 0.0, theta], xi_I * dt, rtol=0, atol=1e-15)


@given(speeds, speeds, headings)
def test_rotating_into_the_inertial_frame_keeps_the_speed(w_l, w_r, theta):
    xi_R = body_velocity(w_l, w_r, R, D)
    xi_I = body_to_inertial(xi_R, theta)
    assert np.hypot(xi_I[0], xi_I[1]) == pytest.approx(abs(xi_R[0]), rel=1e-12, abs=1e-15)
    assert xi_I[2] == xi_R[2]
    # the velocity points along the robot's heading
    assert xi_I[0] * np.sin(theta) - xi_I[1] * np.cos(theta) == pytest.approx(0.0, abs=1e-15)


@pytest.mark.parametrize("method", METHODS)
@settings(max_examples=40)
@given(
    steps=st.lists(st.tuples(increments, increments), min_size=0, max_size=30),
    pose0=poses,
    r=st.floats(0.005, 0.1),
    d=st.floats(0.02, 0.2),
)
def test_integrate_equals_a_loop_of_steps(method, steps, pose0, r, d):
    dl = np.array([s[0] for s in steps])
    dr = np.array([s[1] for s in steps])
    poses = integrate_odometry(dl, dr, r, d, pose0=pose0, method=method)
    pose = np.array(pose0, dtype=float)
    np.testing.assert_array_equal(poses[0], pose)
    for k in range(len(steps)):
        pose = odometry_step(pose, dl[k], dr[k], r, d, method=method)
        np.testing.assert_array_equal(poses[k + 1], pose)  # the same operations in the same order


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("block", [1, 2, 7])
def test_integration_in_blocks_is_one_pass(method, block, monkeypatch):
    """Block boundaries change no bit: the running sums carry on from the last pose of a block."""
    rng = np.random.default_rng(block)
    dl, dr = rng.normal(0.3, 0.2, (2, 40))
    dr[:3] = dl[:3]  # straight steps too
    args = (dl, dr, 0.0205, 0.052, (0.5, -1.0, 3.0), method)
    one_pass = integrate_odometry(*args)
    monkeypatch.setattr(diffdrive, "_BLOCK_STEPS", block)
    np.testing.assert_array_equal(integrate_odometry(*args), one_pass)


@settings(max_examples=40)
@given(speeds, speeds, poses, st.floats(0.01, 2.0))
@example(w_l=3.0, w_r=3.0, pose0=(0.1, -0.2, 0.5), dt=1.0)  # straight
@example(w_l=-4.0, w_r=4.0, pose0=(0.1, -0.2, 0.5), dt=1.0)  # on the spot
@example(w_l=0.0, w_r=6.28, pose0=(0.0, 0.0, 0.0), dt=2.0)  # about one wheel, more than a half turn
def test_exact_arc_matches_the_ode(w_l, w_r, pose0, dt):
    exact = odometry_step(pose0, w_l * dt, w_r * dt, R, D, method="exact")
    truth = unicycle_truth(pose0, w_l, w_r, dt, R, D)
    np.testing.assert_allclose(exact, truth, rtol=0, atol=1e-9)


@settings(max_examples=15)
@given(st.lists(st.tuples(speeds, speeds, st.floats(0.01, 0.5)), min_size=1, max_size=12), poses)
def test_exact_integration_of_piecewise_constant_speeds_matches_the_ode(segments, pose0):
    w_l, w_r, dt = map(np.array, zip(*segments))
    poses = integrate_odometry(w_l * dt, w_r * dt, R, D, pose0=pose0, method="exact")
    truth = np.array(pose0, dtype=float)
    for k in range(len(segments)):
        truth = unicycle_truth(truth, w_l[k], w_r[k], dt[k], R, D)
        np.testing.assert_allclose(poses[k + 1], truth, rtol=0, atol=1e-9)


@pytest.mark.parametrize("w_l, w_r", [(2.0, 5.0), (6.0, -1.0), (-3.0, -4.5)])
def test_convergence_order(w_l, w_r):
    """Euler's end-point error halves when the step halves; midpoint's quarters; exact stays exact."""
    T, pose0 = 4.0, (0.2, -0.3, 0.4)
    truth = circle_truth(pose0, w_l, w_r, T, R, D)
    steps = np.array([16, 32, 64, 128, 256])
    errors = {m: [] for m in METHODS}
    for n in steps:
        dl, dr = np.full(n, w_l * T / n), np.full(n, w_r * T / n)
        for m in METHODS:
            end = integrate_odometry(dl, dr, R, D, pose0=pose0, method=m)[-1]
            errors[m].append(np.hypot(*(end[:2] - truth[:2])))
            assert end[2] == pytest.approx(truth[2], abs=1e-12)  # headings are exact for all
    h = T / steps
    order = {m: np.polyfit(np.log(h), np.log(errors[m]), 1)[0] for m in ("euler", "midpoint")}
    assert 0.9 < order["euler"] < 1.1, order
    assert 1.9 < order["midpoint"] < 2.1, order
    assert max(errors["exact"]) < 1e-12
    assert errors["midpoint"][0] < errors["euler"][0]


# ------------------------------------------------------------- regressions (found by test_fuzz.py)


@pytest.mark.parametrize(
    "field, value, match",
    [
        ("wheel_radius", np.nan, r"^wheel_radius must be finite"),
        ("axle_length", -0.05, r"^axle_length must be positive"),
        ("steps_per_rev", "1000", r"^steps_per_rev must"),
        ("max_wheel_speed", [6.28, 6.28], r"^max_wheel_speed must be a single number"),
    ],
)
def test_diffdrive_parameters_are_checked(field, value, match):
    params = dataclasses.asdict(EPUCK) | {field: value}
    with pytest.raises((ValueError, TypeError), match=match):
        DiffDrive(**params)


@pytest.mark.filterwarnings("ignore:overflow encountered:RuntimeWarning")
def test_overflow_is_an_error_not_inf():
    with pytest.raises(ValueError, match=r"^wheel_distance overflowed"):
        wheel_distance(1e308, 1e308)
    with pytest.raises(ValueError, match=r"^ticks_to_radians overflowed"):
        ticks_to_radians(1e308)
    with pytest.raises(ValueError, match=r"^body_to_inertial overflowed"):
        body_to_inertial([1.7e308, 1.7e308, 0.0], np.pi / 4)


# ----------------------------------------------- ICC, inverse kinematics, noisy drives

from solutions.diffdrive import (  # noqa: E402
    icc,
    simulate_drives,
    turning_radius,
    wheel_speeds,
    wheel_speeds_for_circle,
)


def test_turning_radius_special_cases():
    assert turning_radius(1.0, 1.0, R, D) == np.inf
    assert turning_radius(-1.0, -1.0, R, D) == -np.inf
    assert turning_radius(-1.0, 1.0, R, D) == 0.0
    assert np.isnan(turning_radius(0.0, 0.0, R, D))
    np.testing.assert_allclose(turning_radius(0.0, 2.0, R, D), D / 2)  # pivot on the left wheel
    np.testing.assert_allclose(turning_radius(2.0, 0.0, R, D), -D / 2)  # on the right wheel


@settings(max_examples=60)
@given(w_l=speeds, w_r=speeds, pose=poses)
def test_exact_arc_stays_on_the_icc_circle(w_l, w_r, pose):
    if abs(w_r - w_l) < 1e-2:
        return
    centre = icc(pose, w_l, w_r, R, D)
    radius = abs(turning_radius(w_l, w_r, R, D))
    path = integrate_odometry(
        np.full(50, w_l * 0.064), np.full(50, w_r * 0.064), R, D, pose, method="exact"
    )
    np.testing.assert_allclose(np.hypot(*(path[:, :2] - centre).T), radius, atol=1e-12)


def test_icc_is_nan_when_driving_straight_and_batches():
    assert np.isnan(icc([0.0, 0.0, 0.3], 2.0, 2.0, R, D)).all()
    out = icc(np.zeros((4, 3)), np.array([0.0, 1.0, 2.0, 3.0]), 4.0, R, D)
    assert out.shape == (4, 2)
    np.testing.assert_allclose(out[:, 0], 0.0, atol=1e-15)  # on the axle line


@settings(max_examples=60)
@given(v=st.floats(-0.13, 0.13), omega=st.floats(-5, 5))
def test_wheel_speeds_invert_body_velocity(v, omega):
    np.testing.assert_allclose(
        body_velocity(*wheel_speeds(v, omega, R, D), R, D), [v, 0, omega], atol=1e-12
    )


@settings(max_examples=60)
@given(radius=st.floats(0.01, 2.0), sign=st.sampled_from([-1, 1]), v=st.floats(0.01, 0.1))
def test_wheel_speeds_for_a_circle_drive_that_circle(radius, sign, v):
    w_l, w_r = wheel_speeds_for_circle(sign * radius, v, R, D)
    np.testing.assert_allclose(turning_radius(w_l, w_r, R, D), sign * radius, rtol=1e-9)
    np.testing.assert_allclose(body_velocity(w_l, w_r, R, D)[0], v, rtol=1e-12)


def test_new_drive_functions_refuse_bad_input():
    with pytest.raises(ValueError, match="radius must be non-zero"):
        wheel_speeds_for_circle(0.0, 0.1, R, D)
    with pytest.raises(ValueError, match="d must be positive"):
        wheel_speeds(0.1, 0.0, R, -D)
    with pytest.raises(ValueError, match="omega must be finite"):
        wheel_speeds(0.1, np.inf, R, D)
    with pytest.raises(ValueError, match="pose must have shape"):
        icc([0.0, 0.0], 1.0, 2.0, R, D)
    steps = np.full(10, 0.1)
    with pytest.raises(ValueError, match="noise must be >= 0"):
        simulate_drives(steps, steps, R, D, noise=-0.1)
    with pytest.raises(ValueError, match=r"slip must be in \[0, 1\]"):
        simulate_drives(steps, steps, R, D, slip=1.5)
    with pytest.raises(TypeError, match="seed must be an integer"):
        simulate_drives(steps, steps, R, D, seed=1.5)
    with pytest.raises(ValueError, match="runs must be a whole number"):
        simulate_drives(steps, steps, R, D, runs=2.5)
    with pytest.raises(ValueError, match="same length"):
        simulate_drives(steps, steps[:5], R, D)


def test_drives_without_noise_are_the_odometry():
    rng = np.random.default_rng(1)
    dl, dr = rng.uniform(-0.4, 0.4, (2, 200))
    runs = simulate_drives(dl, dr, R, D, runs=3, pose0=(0.1, -0.2, 0.5))
    for method in METHODS:
        np.testing.assert_allclose(
            simulate_drives(dl, dr, R, D, runs=1, method=method, pose0=(0.1, -0.2, 0.5))[0],
            integrate_odometry(dl, dr, R, D, (0.1, -0.2, 0.5), method),
            atol=1e-12,
        )
    assert runs.shape == (3, 201, 3) and np.array_equal(runs[0], runs[2])


def test_drives_are_seeded_and_spread_grows_with_distance():
    steps = np.full(300, 0.3)
    a = simulate_drives(steps, steps, R, D, runs=200, noise=0.05, seed=7)
    b = simulate_drives(steps, steps, R, D, runs=200, noise=0.05, seed=7)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, simulate_drives(steps, steps, R, D, runs=200, noise=0.05, seed=8))
    spread = a[:, [50, 100, 200, 300], :2].std(axis=0).max(axis=-1)
    assert np.all(np.diff(spread) > 0)
    # the mean end stays near the noise-free end; a slip only ever shortens the drive
    np.testing.assert_allclose(a[:, -1, 0].mean(), 300 * 0.3 * R, rtol=0.01)
    slipped = simulate_drives(steps, steps, R, D, runs=50, slip=0.1, seed=1)
    assert np.all(slipped[:, -1, 0] < 300 * 0.3 * R)
