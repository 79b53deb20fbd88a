"""The steered bases (solutions.steered): the wheel constraints the chapter derives them from."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from solutions.steered import car_velocity, drive_segments, tricycle_velocity


@settings(max_examples=60)
@given(v=st.floats(-2, 2), alpha=st.floats(-np.pi / 2, np.pi / 2), L=st.floats(0.1, 3))
def test_tricycle_front_wheel_rolls_along_itself_and_does_not_slide(v, alpha, L):
    v_body, omega = tricycle_velocity(v, alpha, L)
    front = np.array([v_body, L * omega])  # the front wheel's velocity in {R}
    along = np.array([np.cos(alpha), np.sin(alpha)])
    assert front @ along == pytest.approx(v, abs=1e-12)  # it rolls at its own speed
    assert front @ [-along[1], along[0]] == pytest.approx(0.0, abs=1e-12)  # and never slides


def test_car_and_tricycle_agree_where_the_same_wheel_speed_means_the_same_motion():
    # a rear-driven car at v and a tricycle whose front wheel does v / cos(alpha): one motion
    alpha = np.linspace(-1.2, 1.2, 7)
    np.testing.assert_allclose(
        car_velocity(1.0, alpha, 2.0),
        tricycle_velocity(1.0 / np.cos(alpha), alpha, 2.0),
        atol=1e-12,
    )


def test_car_refuses_a_wheel_turned_across_and_segments_must_match():
    with pytest.raises(ValueError, match="alpha"):
        car_velocity(1.0, np.pi / 2, 2.0)
    with pytest.raises(ValueError, match="L must be positive"):
        tricycle_velocity(1.0, 0.1, 0.0)
    with pytest.raises(ValueError, match="must match"):
        drive_segments([0, 0, 0], [[1.0, 0.0]], [1.0, 2.0])


def test_segments_integrate_arcs_exactly():
    # a full circle of radius 1 at 1 m/s comes back to the start
    end = drive_segments([0.0, 0.0, 0.0], [[1.0, 1.0]] * 4, [np.pi / 2] * 4)[-1]
    np.testing.assert_allclose(end, [0.0, 0.0, 2 * np.pi], atol=1e-12)
