"""Tests of solutions.frames: a vector as a combination of basis vectors, ``p = B c``, and back."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from solutions.frames import from_coords, require_orthonormal, to_coords
from solutions.rotations import rot2d, rpy

# The lecture's example: the axes of {C} in {S} are the columns of ^S_C R.
R_SC = np.array([[0.0, -1.0, 0.0], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0]])

angles = st.floats(-np.pi, np.pi)
coords3 = st.lists(st.floats(-10, 10), min_size=3, max_size=3)


# ---------------------------------------------------------------------------------------- examples


def test_lecture_point_expressed_in_new_frame():
    # ^C p = [1, 0, 0] (one unit along x_C); ^S p = ^S_C R ^C p = [0, 0, 1] since x_C = z_S.
    np.testing.assert_array_equal(from_coords(R_SC, [1.0, 0.0, 0.0]), [0.0, 0.0, 1.0])
    np.testing.assert_array_equal(to_coords(R_SC, [0.0, 0.0, 1.0]), [1.0, 0.0, 0.0])


def test_standard_basis_leaves_coordinates_alone():
    np.testing.assert_array_equal(from_coords(np.eye(3), [1.0, 2.0, 3.0]), [1.0, 2.0, 3.0])
    np.testing.assert_array_equal(to_coords(np.eye(2), [4.0, -5.0]), [4.0, -5.0])


def test_coordinates_weight_the_basis_vectors():
    # b_1 = (1, 1), b_2 = (0, 2): 3 b_1 - 1 b_2 = (3, 1). The basis need not be orthonormal.
    B = np.array([[1.0, 0.0], [1.0, 2.0]])
    np.testing.assert_allclose(from_coords(B, [3.0, -1.0]), [3.0, 1.0], rtol=0, atol=1e-15)


def test_each_coordinate_is_a_projection_on_a_basis_vector():
    B = rot2d(0.7)
    p = np.array([0.3, -1.2])
    c = to_coords(B, p)
    assert c[0] == pytest.approx(B[:, 0] @ p, abs=1e-15)
    assert c[1] == pytest.approx(B[:, 1] @ p, abs=1e-15)


def test_require_orthonormal_returns_the_array():
    out = require_orthonormal("B", [[0, -1], [1, 0]])
    assert isinstance(out, np.ndarray) and out.dtype == float
    np.testing.assert_array_equal(out, [[0.0, -1.0], [1.0, 0.0]])


# ------------------------------------------------------------------------------------ broadcasting


def test_batch_of_bases_with_one_vector():
    B = rot2d(np.linspace(0, np.pi, 5))
    p = from_coords(B, [1.0, 0.0])
    assert p.shape == (5, 2)
    np.testing.assert_allclose(p, B[:, :, 0], rtol=0, atol=1e-15)


def test_one_basis_with_a_batch_of_vectors():
    c = np.arange(12.0).reshape(4, 3)
    p = from_coords(R_SC, c)
    assert p.shape == (4, 3)
    np.testing.assert_allclose(p, c @ R_SC.T, rtol=0, atol=1e-15)
    np.testing.assert_allclose(to_coords(R_SC, p), c, rtol=0, atol=1e-13)


def test_batches_broadcast_together():
    B = rot2d(np.linspace(-1, 1, 3))[:, None]  # (3, 1, 2, 2)
    c = np.ones((4, 2))  # (4, 2)
    assert from_coords(B, c).shape == (3, 4, 2)
    assert to_coords(B, c).shape == (3, 4, 2)


# ---------------------------------------------------------------------------------------- errors


@pytest.mark.parametrize(
    "B, match",
    [
        (
            np.eye(3)[:2],
            r"B must have shape \(\.\.\., 2, 2\) or \(\.\.\., 3, 3\); got shape \(2, 3\)",
        ),
        (np.eye(4), r"B must have shape .*got shape \(4, 4\)"),
        ([1.0, 2.0, 3.0], r"B must have shape .*got shape \(3,\)"),
        ([[np.nan, 0], [0, 1]], r"B must be finite"),
    ],
)
def test_bad_basis(B, match):
    with pytest.raises(ValueError, match=match):
        from_coords(B, [1.0, 0.0])


@pytest.mark.parametrize("func, name", [(from_coords, "c"), (to_coords, "p")])
def test_vector_of_the_wrong_length_is_named(func, name):
    with pytest.raises(
        ValueError,
        match=rf"{name} must have shape \(\.\.\., 3\) to match the 3x3 "
        r"basis B; got shape \(2,\)",
    ):
        func(np.eye(3), [1.0, 2.0])
    with pytest.raises(ValueError, match=rf"{name} must have shape \(\.\.\., 3\).*got shape \(\)"):
        func(np.eye(3), 1.0)


@pytest.mark.parametrize("func, name", [(from_coords, "c"), (to_coords, "p")])
def test_non_finite_vector_is_named(func, name):
    with pytest.raises(ValueError, match=rf"{name} must be finite; got 1 non-finite"):
        func(np.eye(2), [np.inf, 0.0])


@pytest.mark.parametrize(
    "bad", ["B", None, {"x": 1}, [[1, 0], [0]], [[1j, 0], [0, 1]], [[True, False], [False, True]]]
)
def test_basis_that_is_not_numbers(bad):
    with pytest.raises(TypeError, match=r"^B must"):
        from_coords(bad, [1.0, 0.0])


def test_batch_shapes_that_do_not_broadcast():
    with pytest.raises(
        ValueError, match=r"batch shapes do not broadcast: B \(3, 2, 2\), c \(4, 2\)"
    ):
        from_coords(rot2d(np.zeros(3)), np.ones((4, 2)))


def test_to_coords_refuses_a_basis_that_is_not_orthonormal():
    with pytest.raises(
        ValueError,
        match=r"B must have orthonormal columns \(B\^T B = I\); B\^T B differs from I by 3",
    ):
        to_coords([[1.0, 0.0], [0.0, 2.0]], [1.0, 1.0])


def test_require_orthonormal_names_its_argument_and_the_defect():
    with pytest.raises(ValueError, match=r"^axes must have orthonormal columns.*by 0\.21"):
        require_orthonormal("axes", np.diag([1.0, 1.1, 1.0]))
    with pytest.raises(
        ValueError, match=r"^M must have orthonormal"
    ):  # a batch: the worst matrix counts
        require_orthonormal("M", np.stack([np.eye(3), 2 * np.eye(3)]))


# -------------------------------------------------------------------------------------- properties


@given(angles, angles, angles, coords3)
def test_from_and_to_coords_are_inverse(roll, pitch, yaw, c):
    B = rpy(roll, pitch, yaw)
    p = from_coords(B, c)
    np.testing.assert_allclose(to_coords(B, p), c, rtol=0, atol=1e-12)
    assert np.linalg.norm(p) == pytest.approx(
        np.linalg.norm(c), rel=1e-12, abs=1e-12
    )  # lengths kept


@given(angles, angles, angles)
def test_a_reflection_is_orthonormal_too(roll, pitch, yaw):
    # Frames only need orthonormal columns; handedness is the rotations module's business.
    B = rpy(roll, pitch, yaw) @ np.diag([1.0, 1.0, -1.0])
    np.testing.assert_array_equal(require_orthonormal("B", B), B)


@given(st.floats(1e-6, 1.0), angles)
def test_scaled_basis_is_refused_by_to_coords(eps, theta):
    with pytest.raises(ValueError, match="orthonormal"):
        to_coords((1 + eps) * rot2d(theta), [1.0, 0.0])


# ------------------------------------------------------------- regressions (found by test_fuzz.py)


@pytest.mark.filterwarnings("ignore:overflow encountered:RuntimeWarning")
def test_overflow_is_an_error_not_inf():
    with pytest.raises(ValueError, match=r"^from_coords overflowed"):
        from_coords([[1.0, 1.0], [1.0, 1.0]], [1e308, 1e308])
    with pytest.raises(ValueError, match=r"^to_coords overflowed"):
        to_coords(rot2d(np.pi / 4), [1.7e308, 1.7e308])


def test_require_orthonormal_tolerance():
    with pytest.raises(ValueError, match=r"^tol must be a single number"):
        require_orthonormal("B", np.eye(2), tol=[1.0, 2.0])
    with pytest.raises(ValueError, match=r"^tol must be positive"):
        require_orthonormal("B", np.eye(2), tol=0.0)
    np.testing.assert_array_equal(
        require_orthonormal("B", 1.001 * np.eye(2), tol=0.01), 1.001 * np.eye(2)
    )
    assert require_orthonormal("B", np.zeros((0, 3, 3))).shape == (0, 3, 3)
