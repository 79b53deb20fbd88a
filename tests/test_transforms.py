"""Tests of solutions.transforms: homogeneous transforms T_AB = [[R_AB, p_A], [0, 1]]."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from solutions.rotations import rot2d, rotx, rotz, rpy
from solutions.transforms import (
    compose_transforms,
    homogeneous,
    invert_transform,
    require_transform,
    transform_point,
)

R_SC = np.array([[0.0, -1.0, 0.0], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0]])

angles = st.floats(-np.pi, np.pi)
vec3 = st.lists(st.floats(-100, 100), min_size=3, max_size=3)
vec2 = st.lists(st.floats(-100, 100), min_size=2, max_size=2)


# ---------------------------------------------------------------------------------------- examples


def test_homogeneous_layout():
    T = homogeneous(R_SC, [1.0, 2.0, 3.0])
    np.testing.assert_array_equal(T[:3, :3], R_SC)
    np.testing.assert_array_equal(T[:3, 3], [1.0, 2.0, 3.0])
    np.testing.assert_array_equal(T[3], [0.0, 0.0, 0.0, 1.0])
    T2 = homogeneous(rot2d(0.5), [4.0, 5.0])
    assert T2.shape == (3, 3)
    np.testing.assert_array_equal(T2[2], [0.0, 0.0, 1.0])


def test_point_known_in_B_expressed_in_A():
    # ^A Q = ^A_B R ^B Q + ^A P (lecture), which is the single product T [^B Q; 1].
    R_AB, p_A, q_B = rotz(np.pi / 2), np.array([1.0, 0.0, 0.0]), np.array([1.0, 0.0, 0.0])
    T_AB = homogeneous(R_AB, p_A)
    np.testing.assert_allclose(transform_point(T_AB, q_B), [1.0, 1.0, 0.0], rtol=0, atol=1e-15)
    np.testing.assert_allclose(transform_point(T_AB, q_B), R_AB @ q_B + p_A, rtol=0, atol=1e-15)
    np.testing.assert_allclose(
        transform_point(T_AB, q_B), (T_AB @ np.append(q_B, 1))[:3], atol=1e-15
    )


def test_lecture_inverse_transform_formula():
    # T^-1 = [[R^T, -R^T p], [0, 1]]
    R, p = R_SC, np.array([0.5, -2.0, 1.5])
    Tinv = invert_transform(homogeneous(R, p))
    np.testing.assert_array_equal(Tinv[:3, :3], R.T)
    np.testing.assert_array_equal(Tinv[:3, 3], -R.T @ p)
    np.testing.assert_array_equal(Tinv[3], [0, 0, 0, 1])
    np.testing.assert_allclose(Tinv @ homogeneous(R, p), np.eye(4), rtol=0, atol=1e-15)


def test_inverse_of_a_pure_translation():
    np.testing.assert_array_equal(
        invert_transform(homogeneous(np.eye(3), [1.0, 2.0, 3.0]))[:3, 3], [-1.0, -2.0, -3.0]
    )


def test_compose_chains_frames():
    T_AB = homogeneous(rotz(np.pi / 2), [1.0, 0.0, 0.0])
    T_BC = homogeneous(np.eye(3), [0.0, 2.0, 0.0])
    T_AC = compose_transforms(T_AB, T_BC)
    np.testing.assert_allclose(T_AC, T_AB @ T_BC, rtol=0, atol=1e-15)
    np.testing.assert_allclose(
        T_AC[:3, 3], [-1.0, 0.0, 0.0], rtol=0, atol=1e-15
    )  # 2 along y_B = -x_A
    np.testing.assert_array_equal(compose_transforms(T_AB), T_AB)


def test_planar_transform():
    T = homogeneous(rot2d(np.pi / 2), [1.0, 1.0])
    np.testing.assert_allclose(transform_point(T, [1.0, 0.0]), [1.0, 2.0], rtol=0, atol=1e-15)
    np.testing.assert_allclose(invert_transform(T) @ T, np.eye(3), rtol=0, atol=1e-15)


def test_require_transform_accepts_and_returns():
    T = require_transform("T", [[1, 0, 2], [0, 1, 3], [0, 0, 1]])
    assert T.dtype == float and T.shape == (3, 3)
    np.testing.assert_array_equal(
        require_transform("T", homogeneous(R_SC, [1, 2, 3]), rotation=True),
        homogeneous(R_SC, [1, 2, 3]),
    )


def test_transform_point_does_not_check_the_rotation_block():
    # Only the inverse needs a rigid transform; a scaling transform still maps points.
    T = np.diag([2.0, 2.0, 2.0, 1.0])
    np.testing.assert_array_equal(transform_point(T, [1.0, 2.0, 3.0]), [2.0, 4.0, 6.0])


# ------------------------------------------------------------------------------------ broadcasting


def test_batch_of_rotations_one_translation():
    T = homogeneous(rotz(np.linspace(0, 1, 5)), [1.0, 2.0, 3.0])
    assert T.shape == (5, 4, 4)
    np.testing.assert_array_equal(T[:, :3, 3], np.tile([1.0, 2.0, 3.0], (5, 1)))
    np.testing.assert_array_equal(T[:, 3], np.tile([0.0, 0.0, 0.0, 1.0], (5, 1)))


def test_one_rotation_batch_of_translations():
    p = np.arange(12.0).reshape(4, 3)
    T = homogeneous(R_SC, p)
    assert T.shape == (4, 4, 4)
    np.testing.assert_array_equal(T[2, :3, 3], p[2])


def test_batch_of_points():
    T = homogeneous(R_SC, [1.0, 0.0, 0.0])
    q = np.arange(15.0).reshape(5, 3)
    out = transform_point(T, q)
    assert out.shape == (5, 3)
    np.testing.assert_allclose(out, q @ R_SC.T + [1.0, 0.0, 0.0], rtol=0, atol=1e-13)


def test_batched_inverse_and_compose():
    a = np.linspace(-3, 3, 7)
    T = homogeneous(rotx(a), np.stack([a, 2 * a, -a], -1))
    Tinv = invert_transform(T)
    assert Tinv.shape == (7, 4, 4)
    np.testing.assert_allclose(
        compose_transforms(T, Tinv), np.broadcast_to(np.eye(4), (7, 4, 4)), rtol=0, atol=1e-14
    )
    assert compose_transforms(T, homogeneous(R_SC, [0.0, 0.0, 1.0])).shape == (7, 4, 4)


# ---------------------------------------------------------------------------------------- errors


def test_homogeneous_refuses_a_non_rotation():
    with pytest.raises(ValueError, match=r"^R is not a rotation matrix: R\^T R differs"):
        homogeneous(2 * np.eye(3), [0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"^R is not a rotation matrix: det R = -1"):
        homogeneous(np.diag([1.0, -1.0]), [0.0, 0.0])
    with pytest.raises(ValueError, match=r"^R must have shape"):
        homogeneous(np.eye(4), [0.0, 0.0, 0.0, 0.0])


@pytest.mark.parametrize(
    "p, match",
    [
        ([1.0, 2.0], r"p must have shape \(\.\.\., 3\); got shape \(2,\)"),
        (1.0, r"p must have shape \(\.\.\., 3\); got shape \(\)"),
        ([1.0, np.nan, 0.0], r"p must be finite"),
    ],
)
def test_homogeneous_bad_translation(p, match):
    with pytest.raises(ValueError, match=match):
        homogeneous(np.eye(3), p)


def test_homogeneous_translation_that_is_not_numbers():
    with pytest.raises(TypeError, match=r"^p must"):
        homogeneous(np.eye(3), ["a", "b", "c"])


def test_homogeneous_batches_that_do_not_broadcast():
    with pytest.raises(
        ValueError, match=r"batch shapes do not broadcast: R \(2, 3, 3\), p \(3, 3\)"
    ):
        homogeneous(rotz(np.zeros(2)), np.zeros((3, 3)))


def test_require_transform_last_row():
    with pytest.raises(
        ValueError, match=r"^T must have last row \[0, 0, 0, 1\]; got \[0\.0, 0\.0, 0\.0, 0\.0\]"
    ):
        require_transform("T", np.zeros((4, 4)))
    with pytest.raises(
        ValueError, match=r"^T_AB must have last row \[0, 0, 1\]; got \[0\.0, 1\.0, 1\.0\]"
    ):
        require_transform("T_AB", [[1, 0, 0], [0, 1, 0], [0, 1, 1]])
    batch = np.stack([np.eye(4), np.eye(4)])
    batch[1, 3, 0] = 5.0
    with pytest.raises(ValueError, match=r"^T must have last row .*got \[5\.0, 0\.0, 0\.0, 1\.0\]"):
        require_transform("T", batch)
    with pytest.raises(
        ValueError,
        match=r"^T must have shape \(\.\.\., 3, 3\) or \(\.\.\., 4, 4\); "
        r"got shape \(2, 2\)",
    ):
        require_transform("T", np.eye(2))


def test_invert_transform_refuses_a_non_rigid_transform():
    with pytest.raises(
        ValueError,
        match=r"^the rotation block T\[:3, :3\] is not a rotation matrix: R\^T R differs",
    ):
        invert_transform(np.diag([2.0, 2.0, 2.0, 1.0]))
    with pytest.raises(
        ValueError, match=r"^the rotation block T\[:2, :2\] is not a rotation matrix: det R = -1"
    ):
        invert_transform(np.diag([1.0, -1.0, 1.0]))
    with pytest.raises(ValueError, match=r"^T must have last row"):
        invert_transform(np.ones((4, 4)))
    with pytest.raises(ValueError, match=r"^T must be finite"):
        invert_transform(np.full((4, 4), np.inf))


def test_transform_point_errors():
    T = homogeneous(np.eye(3), [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match=r"q must have shape \(\.\.\., 3\); got shape \(2,\)"):
        transform_point(T, [1.0, 2.0])
    with pytest.raises(ValueError, match=r"q must have shape \(\.\.\., 3\); got shape \(4,\)"):
        transform_point(T, [1.0, 2.0, 3.0, 1.0])  # a homogeneous point is not accepted
    with pytest.raises(ValueError, match=r"q must be finite"):
        transform_point(T, [1.0, 2.0, np.nan])
    with pytest.raises(
        ValueError, match=r"batch shapes do not broadcast: T \(2, 4, 4\), q \(3, 3\)"
    ):
        transform_point(np.stack([T, T]), np.zeros((3, 3)))
    with pytest.raises(TypeError, match=r"^T must"):
        transform_point(None, [1.0, 2.0, 3.0])


def test_compose_transforms_errors():
    with pytest.raises(TypeError, match="compose_transforms needs at least one transform"):
        compose_transforms()
    with pytest.raises(
        ValueError, match=r"Ts must all have the same size; got shapes \(4, 4\), \(3, 3\)"
    ):
        compose_transforms(np.eye(4), np.eye(3))
    with pytest.raises(ValueError, match=r"^Ts\[1\] must have last row"):
        compose_transforms(np.eye(4), np.zeros((4, 4)))


# -------------------------------------------------------------------------------------- properties


@given(angles, angles, angles, vec3)
def test_invert_transform_round_trip(roll, pitch, yaw, p):
    T = homogeneous(rpy(roll, pitch, yaw), p)
    Tinv = invert_transform(T)
    np.testing.assert_allclose(compose_transforms(T, Tinv), np.eye(4), rtol=0, atol=1e-12)
    np.testing.assert_allclose(compose_transforms(Tinv, T), np.eye(4), rtol=0, atol=1e-12)
    np.testing.assert_allclose(invert_transform(Tinv), T, rtol=0, atol=1e-12)
    np.testing.assert_allclose(Tinv, np.linalg.inv(T), rtol=0, atol=1e-12)


@given(angles, vec2, vec2)
def test_planar_inverse_undoes_the_point_map(theta, p, q):
    T = homogeneous(rot2d(theta), p)
    np.testing.assert_allclose(
        transform_point(invert_transform(T), transform_point(T, q)), q, rtol=0, atol=1e-12
    )


@given(angles, angles, angles, vec3, angles, vec3, vec3)
def test_composition_is_applying_one_after_the_other(r1, p1, y1, t1, y2, t2, q):
    T_AB = homogeneous(rpy(r1, p1, y1), t1)
    T_BC = homogeneous(rotz(y2), t2)
    np.testing.assert_allclose(
        transform_point(compose_transforms(T_AB, T_BC), q),
        transform_point(T_AB, transform_point(T_BC, q)),
        rtol=0,
        atol=1e-11,
    )


@given(angles, vec3, vec3, vec3)
def test_rigid_transforms_keep_distances(theta, p, a, b):
    T = homogeneous(rpy(theta, -theta / 2, 2 * theta), p)
    d_before = np.linalg.norm(np.subtract(a, b))
    d_after = np.linalg.norm(transform_point(T, a) - transform_point(T, b))
    assert d_after == pytest.approx(d_before, rel=1e-12, abs=1e-11)


# ------------------------------------------------------------- regressions (found by test_fuzz.py)


@pytest.mark.filterwarnings("ignore:overflow encountered:RuntimeWarning")
def test_overflow_is_an_error_not_inf():
    T = homogeneous(np.eye(3), [1.7e308, 1.7e308, 1.7e308])
    with pytest.raises(ValueError, match=r"^transform_point overflowed"):
        transform_point(T, [1.7e308, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"^the product of Ts overflowed"):
        compose_transforms(T, T)
    with pytest.raises(ValueError, match=r"^invert_transform overflowed"):
        invert_transform(homogeneous(rotz(np.pi / 4), [1.7e308, 1.7e308, 0.0]))


def test_empty_batches():
    assert invert_transform(np.zeros((0, 4, 4))).shape == (0, 4, 4)
    assert homogeneous(rotz(np.zeros(0)), [0.0, 0.0, 0.0]).shape == (0, 4, 4)


def test_require_transform_tolerance():
    with pytest.raises(ValueError, match=r"^tol must be a single number"):
        require_transform("T", np.eye(4), tol=np.ones(2))
    with pytest.raises(ValueError, match=r"^tol must be finite"):
        require_transform("T", np.zeros((4, 4)), tol=np.nan)


def test_require_transform_rotation_flag_is_a_bool():
    with pytest.raises(TypeError, match=r"^rotation must be True or False; got ndarray"):
        require_transform("T", np.eye(4), rotation=np.array([True, False]))
    with pytest.raises(TypeError, match=r"^rotation must be True or False; got str 'yes'"):
        require_transform("T", np.eye(4), rotation="yes")
