"""Tests of solutions.rotations: elementary rotations, RPY, R from axes, checks, compose, inverse."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from solutions.rotations import (
    compose,
    invert_rotation,
    is_rotation,
    require_rotation,
    rot2d,
    rotation_from_axes,
    rotx,
    roty,
    rotz,
    rpy,
)

# The lecture's matrices ("Example: Composing Rotations").
R_SB = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
R_BC = np.array([[0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]])
R_SC = np.array([[0.0, -1.0, 0.0], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0]])

angles = st.floats(-4 * np.pi, 4 * np.pi)
ELEMENTARY = {"rotx": (rotx, 0), "roty": (roty, 1), "rotz": (rotz, 2)}


def assert_rotation(R, n):
    """R^T R = I and det R = +1 for every matrix of a batch, to 1e-12."""
    assert R.shape[-2:] == (n, n)
    gram = np.swapaxes(R, -1, -2) @ R
    np.testing.assert_allclose(gram, np.broadcast_to(np.eye(n), gram.shape), rtol=0, atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(R), 1.0, rtol=0, atol=1e-12)


# ---------------------------------------------------------------------------------------- examples


def test_lecture_rotation_from_the_axes():
    # In {S}: x_C = z_S, y_C = -x_S, z_C = -y_S (rows of axes_C, in S coordinates).
    axes_S = np.eye(3)
    axes_C = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])
    R = rotation_from_axes(axes_S, axes_C)
    np.testing.assert_array_equal(R, R_SC)
    # The lecture reads the rows: "X-axis of S is the negative-Y-axis of C", and so on.
    np.testing.assert_array_equal(R[0], [0, -1, 0])
    np.testing.assert_array_equal(R[1], [0, 0, -1])
    np.testing.assert_array_equal(R[2], [1, 0, 0])
    # and the columns are C's axes in S.
    np.testing.assert_array_equal(R.T, axes_C)


def test_lecture_point_in_new_frame():
    np.testing.assert_array_equal(R_SC @ np.array([1.0, 0.0, 0.0]), [0.0, 0.0, 1.0])


def test_lecture_composition():
    np.testing.assert_array_equal(R_SB @ R_BC, R_SC)
    np.testing.assert_array_equal(compose(R_SB, R_BC), R_SC)
    np.testing.assert_array_equal(compose(R_SB, R_BC, invert_rotation(R_BC)), R_SB)


def test_lecture_inverse_maps_back():
    R_CS = invert_rotation(R_SC)
    np.testing.assert_array_equal(R_CS, R_SC.T)
    np.testing.assert_array_equal(R_CS @ [0.0, 0.0, 1.0], [1.0, 0.0, 0.0])
    np.testing.assert_array_equal(R_CS @ R_SC, np.eye(3))


def test_rotation_from_axes_matrix_of_dot_products():
    A = rotz(0.4)
    B = rpy(0.1, -0.7, 2.0)
    R = rotation_from_axes(A.T, B.T)  # rows = axes expressed in the common frame
    expected = np.array([[A[:, i] @ B[:, j] for j in range(3)] for i in range(3)])
    np.testing.assert_allclose(R, expected, rtol=0, atol=1e-15)
    np.testing.assert_allclose(R, A.T @ B, rtol=0, atol=1e-15)  # R_AB = R_WA^T R_WB


def test_planar_rotation_from_axes():
    np.testing.assert_allclose(rotation_from_axes(np.eye(2), rot2d(0.3).T), rot2d(0.3), atol=1e-15)


@pytest.mark.parametrize(
    "theta, col", [(0.0, [1, 0]), (np.pi / 2, [0, 1]), (np.pi, [-1, 0]), (-np.pi / 2, [0, -1])]
)
def test_rot2d_turns_x_counter_clockwise(theta, col):
    np.testing.assert_allclose(rot2d(theta)[:, 0], col, rtol=0, atol=1e-15)
    np.testing.assert_allclose(rot2d(theta) @ [1.0, 0.0], col, rtol=0, atol=1e-15)


def test_quarter_turns_about_each_axis():
    # Right-handed: x -> y about z, y -> z about x, z -> x about y.
    e = np.eye(3)
    np.testing.assert_allclose(rotz(np.pi / 2) @ e[0], e[1], atol=1e-15)
    np.testing.assert_allclose(rotx(np.pi / 2) @ e[1], e[2], atol=1e-15)
    np.testing.assert_allclose(roty(np.pi / 2) @ e[2], e[0], atol=1e-15)


@pytest.mark.parametrize("name", ELEMENTARY)
def test_elementary_rotation_keeps_its_axis(name):
    func, axis = ELEMENTARY[name]
    R = func(0.83)
    np.testing.assert_array_equal(R[:, axis], np.eye(3)[axis])
    np.testing.assert_array_equal(R[axis, :], np.eye(3)[axis])


def test_elementary_entries():
    c, s = np.cos(0.3), np.sin(0.3)
    np.testing.assert_array_equal(rotx(0.3), [[1, 0, 0], [0, c, -s], [0, s, c]])
    np.testing.assert_array_equal(roty(0.3), [[c, 0, s], [0, 1, 0], [-s, 0, c]])
    np.testing.assert_array_equal(rotz(0.3), [[c, -s, 0], [s, c, 0], [0, 0, 1]])
    np.testing.assert_array_equal(rot2d(0.3), [[c, -s], [s, c]])


def test_rpy_is_yaw_pitch_roll_about_fixed_axes():
    np.testing.assert_allclose(
        rpy(0.1, 0.2, 0.3), rotz(0.3) @ roty(0.2) @ rotx(0.1), rtol=0, atol=1e-15
    )
    np.testing.assert_allclose(rpy(0.5, 0, 0), rotx(0.5), atol=1e-15)
    np.testing.assert_allclose(rpy(0, 0.5, 0), roty(0.5), atol=1e-15)
    np.testing.assert_allclose(rpy(0, 0, 0.5), rotz(0.5), atol=1e-15)


def test_is_rotation_examples():
    assert is_rotation(rotz(0.3)) is True
    assert is_rotation(-np.eye(3)) is False  # det -1
    assert is_rotation(2 * np.eye(2)) is False  # not orthonormal
    assert is_rotation(np.diag([1.0, -1.0])) is False  # a reflection in the plane
    assert is_rotation(rotz(0.3) + 1e-10) is True  # within the default tol
    assert is_rotation(rotz(0.3) + 1e-6) is False
    assert is_rotation(rotz(0.3) + 1e-6, tol=1e-3) is True
    out = is_rotation(np.stack([np.eye(3), -np.eye(3), rotx(1.0)]))
    assert out.dtype == bool and out.tolist() == [True, False, True]


def test_require_rotation_returns_the_array():
    R = require_rotation("R", [[1, 0], [0, 1]])
    assert R.dtype == float
    np.testing.assert_array_equal(R, np.eye(2))


# ------------------------------------------------------------------------------------ broadcasting


@pytest.mark.parametrize("func", [rotx, roty, rotz, rot2d])
def test_elementary_batch_shapes(func):
    n = 2 if func is rot2d else 3
    assert func(0.1).shape == (n, n)
    assert func(np.zeros(5)).shape == (5, n, n)
    assert func(np.zeros((4, 2))).shape == (4, 2, n, n)
    assert func(np.zeros(0)).shape == (0, n, n)
    t = np.linspace(-3, 3, 7)
    np.testing.assert_array_equal(func(t)[4], func(t[4]))


def test_rpy_broadcasts_its_angles():
    R = rpy(np.zeros((3, 1)), np.linspace(0, 1, 4), 0.2)
    assert R.shape == (3, 4, 3, 3)
    np.testing.assert_allclose(R[2, 1], rpy(0.0, 1 / 3, 0.2), rtol=0, atol=1e-15)


def test_batched_compose_and_inverse():
    a = np.linspace(-2, 2, 6)
    np.testing.assert_allclose(compose(rotz(a), rotz(2 * a)), rotz(3 * a), rtol=0, atol=1e-14)
    np.testing.assert_allclose(compose(rotz(a), R_SC), rotz(a) @ R_SC, rtol=0, atol=1e-15)
    np.testing.assert_allclose(invert_rotation(rotx(a)), rotx(-a), rtol=0, atol=1e-15)


def test_rotation_from_axes_batch():
    R = rotation_from_axes(np.eye(3), np.swapaxes(rotz(np.linspace(0, 1, 4)), -1, -2))
    np.testing.assert_allclose(R, rotz(np.linspace(0, 1, 4)), rtol=0, atol=1e-15)


# ---------------------------------------------------------------------------------------- errors


@pytest.mark.parametrize("func", [rot2d, rotx, roty, rotz])
def test_non_finite_angle(func):
    with pytest.raises(
        ValueError, match=r"theta must be finite; got 1 non-finite value\(s\) \(nan\)"
    ):
        func([0.0, np.nan])
    with pytest.raises(ValueError, match=r"theta must be finite.*\(inf\)"):
        func(np.inf)


@pytest.mark.parametrize("bad", ["0.5", None, {"a": 1}, 1j, [0.1, [0.2]], True, object()])
@pytest.mark.parametrize("func", [rot2d, rotx, roty, rotz])
def test_angle_that_is_not_a_number(func, bad):
    with pytest.raises(TypeError, match=r"^theta must"):
        func(bad)


@pytest.mark.parametrize("arg", ["roll", "pitch", "yaw"])
def test_rpy_names_the_bad_angle(arg):
    kwargs = {"roll": 0.1, "pitch": 0.2, "yaw": 0.3}
    kwargs[arg] = np.nan
    with pytest.raises(ValueError, match=rf"^{arg} must be finite"):
        rpy(**kwargs)
    kwargs[arg] = "x"
    with pytest.raises(TypeError, match=rf"^{arg} must"):
        rpy(**kwargs)


def test_rpy_angles_that_do_not_broadcast():
    with pytest.raises(
        ValueError, match=r"shapes do not broadcast together: roll \(2,\), pitch \(3,\), yaw \(\)"
    ):
        rpy(np.zeros(2), np.zeros(3), 0.0)


@pytest.mark.parametrize("arg", ["axes_A", "axes_B"])
def test_rotation_from_axes_refuses_bad_axes(arg):
    good = np.eye(3)
    bad = np.diag([1.0, 1.0, 2.0])
    args = {"axes_A": good, "axes_B": good, arg: bad}
    with pytest.raises(ValueError, match=rf"^{arg} is not a rotation matrix: R\^T R differs"):
        rotation_from_axes(**args)
    args[arg] = np.diag([1.0, -1.0, 1.0])  # left-handed axes
    with pytest.raises(ValueError, match=rf"^{arg} is not a rotation matrix: det R = -1"):
        rotation_from_axes(**args)


def test_rotation_from_axes_mixed_dimensions():
    with pytest.raises(
        ValueError,
        match=r"axes_A and axes_B must be of the same dimension; "
        r"got shapes \(2, 2\) and \(3, 3\)",
    ):
        rotation_from_axes(np.eye(2), np.eye(3))


def test_require_rotation_says_which_property_failed():
    with pytest.raises(
        ValueError, match=r"^R_AB is not a rotation matrix: det R = -1 \(an improper rotation"
    ):
        require_rotation("R_AB", np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(
        ValueError, match=r"^R_AB is not a rotation matrix: R\^T R differs from the identity by 3"
    ):
        require_rotation("R_AB", 2 * np.eye(3))
    with pytest.raises(
        ValueError, match=r"^R_AB is not a rotation matrix \(matrix at index \(2,\)\): det"
    ):
        require_rotation("R_AB", np.stack([np.eye(3), np.eye(3), -np.eye(3)]))
    with pytest.raises(
        ValueError, match=r"^R_AB is not a rotation matrix \(matrix at index \(1,\)\): R\^T R"
    ):
        require_rotation("R_AB", np.stack([np.eye(2), [[1, 1], [0, 1]]]))
    with pytest.raises(
        ValueError,
        match=r"^R_AB must have shape \(\.\.\., 2, 2\) or \(\.\.\., 3, 3\); "
        r"got shape \(4, 4\)",
    ):
        require_rotation("R_AB", np.eye(4))


def test_invert_rotation_refuses_a_matrix_that_is_not_orthonormal():
    with pytest.raises(ValueError, match=r"^R is not a rotation matrix: R\^T R differs"):
        invert_rotation([[1.0, 0.1, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    with pytest.raises(ValueError, match=r"^R is not a rotation matrix: det R = -1"):
        invert_rotation(np.diag([-1.0, 1.0]))
    with pytest.raises(ValueError, match=r"^R must be finite"):
        invert_rotation([[np.nan, 0.0], [0.0, 1.0]])
    with pytest.raises(TypeError, match=r"^R must"):
        invert_rotation("identity")


@pytest.mark.parametrize("tol", [0.0, -1e-9])
def test_is_rotation_tolerance_must_be_positive(tol):
    with pytest.raises(ValueError, match=r"^tol must be positive"):
        is_rotation(np.eye(3), tol=tol)


def test_is_rotation_tolerance_must_be_a_number():
    with pytest.raises(ValueError, match=r"^tol must be finite"):
        is_rotation(np.eye(3), tol=np.nan)
    with pytest.raises(TypeError, match=r"^tol must"):
        is_rotation(np.eye(3), tol="small")


def test_compose_errors():
    with pytest.raises(TypeError, match="compose needs at least one rotation matrix"):
        compose()
    with pytest.raises(
        ValueError, match=r"Rs must all have the same size; got shapes \(3, 3\), \(2, 2\)"
    ):
        compose(np.eye(3), np.eye(2))
    with pytest.raises(
        ValueError,
        match=r"Rs\[1\] of shape \(4, 3, 3\) does not broadcast with the "
        r"product so far, of shape \(3, 3, 3\)",
    ):
        compose(rotz(np.zeros(3)), rotz(np.zeros(4)))
    with pytest.raises(ValueError, match=r"Rs\[2\] must be finite"):
        compose(np.eye(3), np.eye(3), np.full((3, 3), np.inf))


# -------------------------------------------------------------------------------------- properties


@pytest.mark.parametrize("func", [rot2d, rotx, roty, rotz])
@given(theta=angles)
def test_elementary_rotations_are_rotations(func, theta):
    n = 2 if func is rot2d else 3
    R = func(theta)
    assert_rotation(R, n)
    assert is_rotation(R)


@given(st.lists(angles, min_size=1, max_size=8))
def test_batches_of_rotations_are_rotations(thetas):
    for func in (rot2d, rotx, roty, rotz):
        assert_rotation(func(thetas), 2 if func is rot2d else 3)


@given(angles, angles, angles)
def test_rpy_is_a_rotation(roll, pitch, yaw):
    assert_rotation(rpy(roll, pitch, yaw), 3)


@given(angles, angles, angles, angles, angles, angles)
def test_rotation_from_axes_is_a_rotation(a1, a2, a3, b1, b2, b3):
    axes_A = rpy(a1, a2, a3).T
    axes_B = rpy(b1, b2, b3).T
    R_AB = rotation_from_axes(axes_A, axes_B)
    assert_rotation(R_AB, 3)
    # R_AB maps B-coordinates to A-coordinates: B's x axis has coordinates R_AB[:, 0] in A.
    np.testing.assert_allclose(axes_A.T @ R_AB[:, 0], axes_B[0], rtol=0, atol=1e-12)


@given(angles, angles)
def test_planar_rotation_from_axes_is_a_rotation(a, b):
    assert_rotation(rotation_from_axes(rot2d(a).T, rot2d(b).T), 2)
    np.testing.assert_allclose(rotation_from_axes(rot2d(a).T, rot2d(b).T), rot2d(b - a), atol=1e-12)


@given(angles, angles, angles)
def test_invert_rotation_round_trip(roll, pitch, yaw):
    R = rpy(roll, pitch, yaw)
    Rinv = invert_rotation(R)
    np.testing.assert_allclose(Rinv @ R, np.eye(3), rtol=0, atol=1e-12)
    np.testing.assert_allclose(R @ Rinv, np.eye(3), rtol=0, atol=1e-12)
    np.testing.assert_allclose(invert_rotation(Rinv), R, rtol=0, atol=0)
    assert Rinv is not R and not np.shares_memory(Rinv, R)


@pytest.mark.parametrize("func", [rot2d, rotx, roty, rotz])
@given(a=angles, b=angles)
def test_rotations_about_one_axis_add_their_angles(func, a, b):
    np.testing.assert_allclose(compose(func(a), func(b)), func(a + b), rtol=0, atol=1e-12)
    np.testing.assert_allclose(invert_rotation(func(a)), func(-a), rtol=0, atol=1e-15)


@given(angles, angles, angles, st.floats(1e-7, 0.5))
def test_perturbed_rotation_is_refused(roll, pitch, yaw, eps):
    R = rpy(roll, pitch, yaw)
    R[0, 0] += eps
    assert not is_rotation(R)
    with pytest.raises(ValueError, match="R is not a rotation matrix"):
        invert_rotation(R)


# ------------------------------------------------------------- regressions (found by test_fuzz.py)


def test_empty_batch_is_a_valid_batch_of_rotations():
    assert invert_rotation(np.zeros((0, 3, 3))).shape == (0, 3, 3)
    assert require_rotation("R", np.zeros((0, 2, 2))).shape == (0, 2, 2)
    assert is_rotation(np.zeros((0, 3, 3))).shape == (0,)
    assert rotation_from_axes(np.zeros((0, 3, 3)), np.eye(3)).shape == (0, 3, 3)


@pytest.mark.parametrize("func", [is_rotation, lambda R, tol: require_rotation("R", R, tol)])
def test_tolerance_is_a_single_positive_number(func):
    with pytest.raises(ValueError, match=r"^tol must be a single number; got shape \(2,\)"):
        func(np.eye(3), tol=[1e-9, 1e-3])
    with pytest.raises(
        ValueError, match=r"^tol must be finite"
    ):  # a NaN tol used to accept anything
        func(2 * np.eye(3), tol=np.nan)
    with pytest.raises(ValueError, match=r"^tol must be positive; got -1.0"):
        func(np.eye(3), tol=-1.0)


@pytest.mark.filterwarnings("ignore:overflow encountered:RuntimeWarning")
def test_compose_overflow_is_an_error_not_inf():
    with pytest.raises(ValueError, match=r"^the product of Rs overflowed"):
        compose(np.full((3, 3), 1e308), np.full((3, 3), 1e308))


# ------------------------------------------------------------------- axis-angle and Rodrigues

from hypothesis import settings  # noqa: E402

from solutions.rotations import axis_angle, rodrigues, skew  # noqa: E402


def test_skew_is_the_cross_product():
    w, v = np.array([0.3, -1.2, 2.0]), np.array([1.5, 0.2, -0.7])
    np.testing.assert_allclose(skew(w) @ v, np.cross(w, v), atol=1e-15)
    assert skew(np.ones((4, 3))).shape == (4, 3, 3)


def test_rodrigues_about_the_coordinate_axes_is_the_elementary_rotations():
    for axis, rot in (((1, 0, 0), rotx), ((0, 1, 0), roty), ((0, 0, 1), rotz)):
        np.testing.assert_allclose(rodrigues(axis, 0.7), rot(0.7), atol=1e-15)


@settings(max_examples=80)
@given(axis=st.tuples(*[st.floats(-5, 5)] * 3), angle=st.floats(-7, 7))
def test_rodrigues_is_a_rotation_that_keeps_its_axis(axis, angle):
    n = np.asarray(axis)
    if np.linalg.norm(n) < 1e-3:
        return
    R = rodrigues(n, angle)
    assert is_rotation(R)
    np.testing.assert_allclose(R @ n, n, atol=1e-12)
    np.testing.assert_allclose(np.trace(R), 1 + 2 * np.cos(angle), atol=1e-12)


@settings(max_examples=80)
@given(roll=st.floats(-np.pi, np.pi), pitch=st.floats(-np.pi, np.pi), yaw=st.floats(-np.pi, np.pi))
def test_axis_angle_then_rodrigues_gives_the_rotation_back(roll, pitch, yaw):
    R = rpy(roll, pitch, yaw)
    n, angle = axis_angle(R)
    assert 0 <= angle <= np.pi
    np.testing.assert_allclose(np.linalg.norm(n), 1.0, atol=1e-12)
    np.testing.assert_allclose(rodrigues(n, angle), R, atol=1e-9)


@pytest.mark.parametrize("angle", [0.0, 1e-9, 0.5, np.pi / 2, 3.0, np.pi - 1e-9, np.pi])
def test_axis_angle_near_zero_and_half_turn(angle):
    axis = np.array([2.0, -1.0, 0.5]) / np.linalg.norm([2.0, -1.0, 0.5])
    R = rodrigues(axis, angle)
    n, a = axis_angle(R)
    np.testing.assert_allclose(a, angle, atol=1e-9)
    np.testing.assert_allclose(rodrigues(n, a), R, atol=1e-12)
    if angle > 1e-6:
        assert abs(np.dot(n, axis)) == pytest.approx(1.0, abs=1e-9)


def test_axis_angle_of_the_identity_has_angle_zero():
    n, a = axis_angle(np.eye(3))
    assert a == 0.0 and n.tolist() == [0.0, 0.0, 1.0]


def test_axis_angle_batch():
    R = rodrigues([[1, 0, 0], [0, 1, 0], [0, 0, 1]], [0.1, 2.0, np.pi])
    n, a = axis_angle(R)
    assert n.shape == (3, 3) and a.shape == (3,)
    np.testing.assert_allclose(a, [0.1, 2.0, np.pi], atol=1e-12)
    np.testing.assert_allclose(np.abs(n), np.eye(3), atol=1e-12)


def test_rodrigues_and_axis_angle_refuse_bad_input():
    with pytest.raises(ValueError, match="axis must be a non-zero"):
        rodrigues([0, 0, 0], 1.0)
    with pytest.raises(ValueError, match=r"axis must have shape \(\.\.\., 3\)"):
        rodrigues([1, 0], 1.0)
    with pytest.raises(ValueError, match="angle must be finite"):
        rodrigues([1, 0, 0], np.nan)
    with pytest.raises(TypeError, match="angle must be a real number"):
        rodrigues([1, 0, 0], "90")
    with pytest.raises(ValueError, match="do not broadcast"):
        rodrigues(np.ones((3, 3)), [1.0, 2.0])
    with pytest.raises(ValueError, match="R is not a rotation matrix"):
        axis_angle(np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(ValueError, match=r"R must have shape \(\.\.\., 3, 3\)"):
        axis_angle(np.eye(2))
