"""Tests of solutions.arm2r: forward and inverse kinematics of the planar 2R arm."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from solutions.arm2r import (
    fk_2r,
    fk_2r_chain,
    ik_2r,
    is_singular_2r,
    jacobian_2r,
    joint_positions_2r,
)
from solutions.rotations import rotz

angles = st.floats(-2 * np.pi, 2 * np.pi)
lengths = st.floats(0.05, 5.0)


def wrapped(a):
    """An angle difference wrapped to [-pi, pi)."""
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


# ---------------------------------------------------------------------------------------- examples


@pytest.mark.parametrize(
    "q1, q2, expected",
    [
        (0.0, 0.0, [1.5, 0.0, 0.0]),  # stretched along x
        (np.pi / 2, 0.0, [0.0, 1.5, np.pi / 2]),  # stretched along y
        (0.0, np.pi / 2, [1.0, 0.5, np.pi / 2]),  # elbow bent up
        (np.pi / 2, -np.pi / 2, [0.5, 1.0, 0.0]),  # first link up, second along x
        (0.0, np.pi, [0.5, 0.0, np.pi]),  # folded back
    ],
)
def test_fk_examples(q1, q2, expected):
    np.testing.assert_allclose(fk_2r(q1, q2, 1.0, 0.5), expected, rtol=0, atol=1e-15)


def test_fk_is_the_lecture_formula():
    q1, q2, l1, l2 = 0.3, -1.1, 0.7, 0.4
    px = l1 * np.cos(q1) + l2 * np.cos(q1 + q2)
    py = l1 * np.sin(q1) + l2 * np.sin(q1 + q2)
    np.testing.assert_allclose(fk_2r(q1, q2, l1, l2), [px, py, q1 + q2], rtol=1e-15, atol=1e-15)


def test_joint_positions():
    P = joint_positions_2r(np.pi / 2, -np.pi / 2, 1.0, 0.5)
    np.testing.assert_allclose(P, [[0, 0], [0, 1], [0.5, 1]], rtol=0, atol=1e-15)


def test_chain_is_rotations_and_translations_along_x():
    T = fk_2r_chain(np.pi / 2, -np.pi / 2, 1.0, 0.5)
    np.testing.assert_allclose(
        T, [[1, 0, 0, 0.5], [0, 1, 0, 1], [0, 0, 1, 0], [0, 0, 0, 1]], rtol=0, atol=1e-15
    )


def test_ik_examples():
    q1, q2 = ik_2r(1.0, 0.5, 1.0, 0.5)
    assert (q1, q2) == pytest.approx((0.0, np.pi / 2), abs=1e-12)
    q1, q2 = ik_2r(1.0, 0.5, 1.0, 0.5, elbow="up")  # the mirror image about the line to the target
    np.testing.assert_allclose(fk_2r(q1, q2, 1.0, 0.5)[:2], [1.0, 0.5], rtol=0, atol=1e-12)
    assert q2 == pytest.approx(-np.pi / 2, abs=1e-12)
    q1, q2 = ik_2r(1.5, 0.0, 1.0, 0.5)  # at the outer boundary: stretched
    assert (q1, q2) == pytest.approx((0.0, 0.0), abs=1e-12)
    q1, q2 = ik_2r(-0.5, 0.0, 1.0, 0.5)  # at the inner boundary: folded
    assert abs(wrapped(q1 - np.pi)) < 1e-12 and q2 == pytest.approx(np.pi, abs=1e-12)


def test_ik_q1_is_wrapped():
    q1, _ = ik_2r(-1.5, -1e-300, 1.0, 0.5)
    assert -np.pi < q1 <= np.pi


def test_ik_unreachable_nan_mode():
    q1, q2 = ik_2r([1.0, 3.0, 0.1], [0.5, 0.0, 0.0], 1.0, 0.5, unreachable="nan")
    assert np.isnan(q1).tolist() == [False, True, True]
    assert np.isnan(q2).tolist() == [False, True, True]
    assert q2[0] == pytest.approx(np.pi / 2, abs=1e-12)


def test_jacobian_examples():
    np.testing.assert_allclose(
        jacobian_2r(0.0, np.pi / 2, 1.0, 1.0), [[-1, -1], [1, 0]], atol=1e-15
    )
    q1, q2, l1, l2 = 0.4, 0.9, 1.2, 0.7
    J = jacobian_2r(q1, q2, l1, l2)
    assert np.linalg.det(J) == pytest.approx(l1 * l2 * np.sin(q2), rel=1e-12)


def test_singular_configurations():
    assert is_singular_2r(0.3, 0.0, 1.0, 1.0) is True
    assert is_singular_2r(0.3, np.pi, 1.0, 1.0) is True
    assert is_singular_2r(0.3, 1.0, 1.0, 1.0) is False
    out = is_singular_2r(0.0, [0.0, 1e-12, 0.1, -np.pi], 2.0, 0.5)
    assert out.tolist() == [True, True, False, True]


# ------------------------------------------------------------------------------------ broadcasting


def test_batch_shapes():
    q = np.linspace(-3, 3, 6)
    assert fk_2r(q, 0.1, 1.0, 1.0).shape == (6, 3)
    assert fk_2r(q.reshape(2, 3), q.reshape(2, 3), 1.0, 1.0).shape == (2, 3, 3)
    assert fk_2r(q[:, None], q[None, :4], 1.0, 1.0).shape == (6, 4, 3)
    assert fk_2r(0.1, 0.2, [1.0, 2.0], 1.0).shape == (2, 3)
    assert joint_positions_2r(q, q, 1.0, 1.0).shape == (6, 3, 2)
    assert fk_2r_chain(q, q, 1.0, 1.0).shape == (6, 4, 4)
    assert jacobian_2r(q, q, 1.0, 1.0).shape == (6, 2, 2)
    assert is_singular_2r(q, q, 1.0, 1.0).shape == (6,)
    assert fk_2r([], [], 1.0, 1.0).shape == (0, 3)
    q1, q2 = ik_2r(np.full(6, 0.5), q * 0.1, 1.0, 1.0)
    assert q1.shape == q2.shape == (6,)


def test_batch_rows_equal_single_calls():
    q1 = np.array([0.1, -2.0, 3.0])
    q2 = np.array([1.0, 0.0, -0.5])
    batch = fk_2r(q1, q2, 1.0, 0.6)
    for k in range(3):
        np.testing.assert_array_equal(batch[k], fk_2r(q1[k], q2[k], 1.0, 0.6))


# ---------------------------------------------------------------------------------------- errors

FK_FUNCS = [fk_2r, joint_positions_2r, fk_2r_chain, jacobian_2r, is_singular_2r]


@pytest.mark.parametrize("func", FK_FUNCS)
@pytest.mark.parametrize("arg", ["l1", "l2"])
@pytest.mark.parametrize("value", [0.0, -1.0])
def test_non_positive_link_length(func, arg, value):
    args = {"q1": 0.1, "q2": 0.2, "l1": 1.0, "l2": 1.0, arg: value}
    with pytest.raises(
        ValueError, match=rf"^{arg} must be positive \(a length or radius in metres\); got {value}"
    ):
        func(**args)


@pytest.mark.parametrize("func", FK_FUNCS)
@pytest.mark.parametrize("arg", ["q1", "q2", "l1", "l2"])
def test_non_finite_argument(func, arg):
    args = {"q1": 0.1, "q2": 0.2, "l1": 1.0, "l2": 1.0, arg: [1.0, np.inf]}
    with pytest.raises(ValueError, match=rf"^{arg} must be finite"):
        func(**args)


@pytest.mark.parametrize("func", FK_FUNCS)
@pytest.mark.parametrize("bad", ["1.0", None, [1.0, [2.0]], 1 + 0j, {"q": 1}])
def test_argument_that_is_not_a_number(func, bad):
    with pytest.raises(TypeError, match=r"^q2 must"):
        func(0.0, bad, 1.0, 1.0)


@pytest.mark.parametrize("func", FK_FUNCS)
def test_arguments_that_do_not_broadcast(func):
    with pytest.raises(
        ValueError,
        match=r"shapes do not broadcast together: q1 \(2,\), q2 \(3,\), l1 \(\), l2 \(\)",
    ):
        func(np.zeros(2), np.zeros(3), 1.0, 1.0)


def test_ik_unreachable_target_is_named():
    with pytest.raises(
        ValueError,
        match=r"target \(px, py\) = \(3, 0\) is out of reach: "
        r"its distance 3 from the base is outside \[0\.5, 1\.5\]",
    ):
        ik_2r(3.0, 0.0, 1.0, 0.5)
    with pytest.raises(
        ValueError, match=r"target \(px, py\) = \(0\.1, 0\.2\) at index \(1,\) is out of reach"
    ):
        ik_2r([1.0, 0.1], [0.0, 0.2], 1.0, 0.5)


@pytest.mark.parametrize("elbow", ["left", "Up", "", None, 1])
def test_ik_unknown_elbow(elbow):
    with pytest.raises(ValueError, match=r"^elbow must be one of 'down', 'up'; got"):
        ik_2r(1.0, 0.5, 1.0, 0.5, elbow=elbow)


def test_ik_unknown_unreachable_mode():
    with pytest.raises(ValueError, match=r"^unreachable must be one of 'raise', 'nan'; got 'clip'"):
        ik_2r(1.0, 0.5, 1.0, 0.5, unreachable="clip")


@pytest.mark.parametrize(
    "arg, value, exc, match",
    [
        ("px", np.nan, ValueError, r"^px must be finite"),
        ("py", "0.5", TypeError, r"^py must"),
        ("l1", 0.0, ValueError, r"^l1 must be positive"),
        ("l2", -0.5, ValueError, r"^l2 must be positive"),
    ],
)
def test_ik_bad_arguments(arg, value, exc, match):
    args = {"px": 1.0, "py": 0.5, "l1": 1.0, "l2": 0.5, arg: value}
    with pytest.raises(exc, match=match):
        ik_2r(**args)


def test_singularity_tolerance_must_be_positive():
    with pytest.raises(ValueError, match=r"^tol must be positive"):
        is_singular_2r(0.0, 0.0, 1.0, 1.0, tol=0.0)


@pytest.mark.filterwarnings("ignore:overflow encountered:RuntimeWarning")
def test_huge_lengths_overflow_with_a_clear_error():
    with pytest.raises(ValueError, match=r"^fk_2r overflowed"):
        fk_2r(0.0, 0.0, 1e308, 1e308)


# -------------------------------------------------------------------------------------- properties


@st.composite
def reachable_targets(draw):
    """(l1, l2, px, py): a target inside the annulus |l1 - l2| <= |p| <= l1 + l2."""
    l1, l2 = draw(lengths), draw(lengths)
    u = draw(st.floats(0.0, 1.0))
    rho = abs(l1 - l2) + u * (l1 + l2 - abs(l1 - l2))
    phi = draw(st.floats(-np.pi, np.pi))
    return l1, l2, rho * np.cos(phi), rho * np.sin(phi)


@settings(max_examples=200)
@given(reachable_targets(), st.sampled_from(["down", "up"]))
def test_ik_then_fk_returns_the_target(target, elbow):
    l1, l2, px, py = target
    q1, q2 = ik_2r(px, py, l1, l2, elbow=elbow)
    residual = np.hypot(*(fk_2r(q1, q2, l1, l2)[:2] - [px, py]))
    assert residual <= 1e-9 * (l1 + l2)
    # the branch is the sign of q2
    assert (q2 >= 0) if elbow == "down" else (q2 <= 0)
    assert -np.pi < q1 <= np.pi


@given(st.lists(reachable_targets(), min_size=1, max_size=10))
def test_ik_batch_then_fk(targets):
    l1, l2, px, py = map(np.array, zip(*targets))
    for elbow, sign in (("down", 1), ("up", -1)):
        q1, q2 = ik_2r(px, py, l1, l2, elbow=elbow)
        residual = np.hypot(*(fk_2r(q1, q2, l1, l2)[..., :2] - np.stack([px, py], -1)).T)
        assert (residual <= 1e-9 * (l1 + l2)).all()
        assert (sign * q2 >= 0).all()


@given(angles, st.floats(0.01, np.pi - 0.01), lengths, lengths, st.sampled_from([1, -1]))
def test_fk_then_ik_recovers_the_joint_angles(q1, q2, l1, l2, sign):
    # Away from the singularities (q2 = 0, pi) each branch is unique.
    px, py, _ = fk_2r(q1, sign * q2, l1, l2)
    r1, r2 = ik_2r(px, py, l1, l2, elbow="down" if sign > 0 else "up")
    assert abs(wrapped(r1 - q1)) < 1e-6 and abs(wrapped(r2 - sign * q2)) < 1e-6


@given(
    st.floats(0.0, 1.0),
    st.floats(-np.pi, np.pi),
    lengths,
    lengths,
    st.floats(1e-6, 10.0),
    st.booleans(),
)
def test_ik_outside_the_annulus_is_refused(u, phi, l1, l2, gap, outside):
    # Margins well past ik_2r's slack of 1e-12 on cos q2: beyond l1 + l2, or inside the hole.
    rho = (l1 + l2) * (1 + 1e-6) + gap if outside else abs(l1 - l2) * (1 - 1e-3) * u
    if not outside and abs(l1 - l2) < 0.05:
        return  # (next to) no hole to fall into
    with pytest.raises(ValueError, match="out of reach"):
        ik_2r(rho * np.cos(phi), rho * np.sin(phi), l1, l2)


@given(angles, angles, lengths, lengths)
def test_chain_agrees_with_fk(q1, q2, l1, l2):
    T = fk_2r_chain(q1, q2, l1, l2)
    px, py, theta = fk_2r(q1, q2, l1, l2)
    np.testing.assert_allclose(T[:3, 3], [px, py, 0.0], rtol=0, atol=1e-12 * (l1 + l2))
    np.testing.assert_allclose(T[:3, :3], rotz(q1 + q2), rtol=0, atol=1e-12)
    np.testing.assert_array_equal(T[3], [0, 0, 0, 1])
    assert theta == q1 + q2


@given(st.lists(st.tuples(angles, angles), min_size=1, max_size=8), lengths, lengths)
def test_batched_chain_agrees_with_fk(qs, l1, l2):
    q1, q2 = np.array(qs).T
    T = fk_2r_chain(q1, q2, l1, l2)
    np.testing.assert_allclose(
        T[:, :2, 3], fk_2r(q1, q2, l1, l2)[:, :2], rtol=0, atol=1e-12 * (l1 + l2)
    )
    np.testing.assert_allclose(T[:, :3, :3], rotz(q1 + q2), rtol=0, atol=1e-12)


@given(angles, angles, lengths, lengths)
def test_joint_positions_agree_with_fk(q1, q2, l1, l2):
    base, elbow, tip = joint_positions_2r(q1, q2, l1, l2)
    np.testing.assert_array_equal(base, [0.0, 0.0])
    assert np.hypot(*elbow) == pytest.approx(l1, rel=1e-12)
    assert np.hypot(*(tip - elbow)) == pytest.approx(l2, rel=1e-12)
    np.testing.assert_allclose(tip, fk_2r(q1, q2, l1, l2)[:2], rtol=0, atol=1e-12 * (l1 + l2))


@given(angles, angles, lengths, lengths)
def test_jacobian_matches_central_differences(q1, q2, l1, l2):
    h = 1e-6
    J = jacobian_2r(q1, q2, l1, l2)
    dq1 = (fk_2r(q1 + h, q2, l1, l2) - fk_2r(q1 - h, q2, l1, l2))[:2] / (2 * h)
    dq2 = (fk_2r(q1, q2 + h, l1, l2) - fk_2r(q1, q2 - h, l1, l2))[:2] / (2 * h)
    np.testing.assert_allclose(J, np.stack([dq1, dq2], -1), rtol=0, atol=1e-7 * (l1 + l2))


# ------------------------------------------------------------- regressions (found by test_fuzz.py)


@pytest.mark.filterwarnings("ignore::RuntimeWarning")
@pytest.mark.parametrize("unreachable", ["raise", "nan"])
def test_ik_overflow_is_an_error_not_nan(unreachable):
    # inf - inf (huge lengths) or 0 / 0 (tiny ones) used to come back as NaN joint angles.
    with pytest.raises(ValueError, match=r"^ik_2r overflowed"):
        ik_2r(1e200, 0.0, 1e200, 1e200, unreachable=unreachable)
    with pytest.raises(ValueError, match=r"^ik_2r overflowed"):
        ik_2r(0.0, 0.0, 1e-300, 1e-300, unreachable=unreachable)


@pytest.mark.filterwarnings("ignore:overflow encountered:RuntimeWarning")
def test_chain_overflow_and_empty_batch():
    with pytest.raises(ValueError, match=r"^fk_2r_chain overflowed"):
        fk_2r_chain(0.0, 0.0, 1e308, 1e308)
    assert fk_2r_chain([], [], 1.0, 1.0).shape == (0, 4, 4)


def test_singularity_tolerance_is_a_single_number():
    with pytest.raises(ValueError, match=r"^tol must be a single number; got shape \(1,\)"):
        is_singular_2r(0.0, 0.0, 1.0, 1.0, tol=[1e-9])


# ------------------------------------------- manipulability, velocity ellipse, joint rates

from solutions.arm2r import joint_rates_2r, manipulability_2r, velocity_ellipse_2r  # noqa: E402


@settings(max_examples=60)
@given(q1=angles, q2=angles, l1=lengths, l2=lengths)
def test_manipulability_is_l1_l2_abs_sin_q2(q1, q2, l1, l2):
    np.testing.assert_allclose(
        manipulability_2r(q1, q2, l1, l2),
        l1 * l2 * abs(np.sin(q2)),
        rtol=1e-9,
        atol=1e-12 * l1 * l2,
    )


@settings(max_examples=60)
@given(q1=angles, q2=angles, l1=lengths, l2=lengths)
def test_velocity_ellipse_semi_axes_are_the_singular_values(q1, q2, l1, l2):
    pts = velocity_ellipse_2r(q1, q2, l1, l2, samples=720)
    sigma = np.linalg.svd(jacobian_2r(q1, q2, l1, l2), compute_uv=False)
    radii = np.linalg.norm(pts, axis=1)
    np.testing.assert_allclose(radii.max(), sigma[0], rtol=1e-4)
    # 720 samples come within half a degree of the short axis: off by up to sigma0 * pi / 720
    np.testing.assert_allclose(radii.min(), sigma[1], rtol=1e-4, atol=np.pi / 720 * sigma[0])


def test_velocity_ellipse_is_a_segment_at_the_stretched_arm():
    pts = velocity_ellipse_2r(0.4, 0.0, 1.0, 0.7)
    radial = np.array([np.cos(0.4), np.sin(0.4)])
    np.testing.assert_allclose(pts @ radial, 0.0, atol=1e-15)  # no velocity along the arm
    assert velocity_ellipse_2r(np.zeros(5), 1.0, 1.0, 0.7, samples=8).shape == (5, 8, 2)


@settings(max_examples=60)
@given(q1=angles, q2=angles, l1=lengths, l2=lengths, vx=st.floats(-1, 1), vy=st.floats(-1, 1))
def test_joint_rates_give_the_tip_velocity_back(q1, q2, l1, l2, vx, vy):
    if abs(np.sin(q2)) < 1e-3:
        return
    qdot = joint_rates_2r(q1, q2, l1, l2, [vx, vy])
    np.testing.assert_allclose(jacobian_2r(q1, q2, l1, l2) @ qdot, [vx, vy], atol=1e-9)


def test_joint_rates_grow_without_bound_towards_the_stretched_arm():
    q2 = np.radians([30, 10, 3, 1])
    rates = np.linalg.norm(joint_rates_2r(0.0, q2, 1.0, 0.7, [1.0, 0.0]), axis=-1)
    assert np.all(np.diff(rates) > 0)
    np.testing.assert_allclose(rates * np.sin(q2), rates[0] * np.sin(q2[0]), rtol=0.1)


def test_new_2r_functions_refuse_bad_input():
    with pytest.raises(ValueError, match="singular"):
        joint_rates_2r(0.3, 0.0, 1.0, 0.7, [1.0, 0.0])
    with pytest.raises(ValueError, match=r"p_dot must have shape \(\.\.\., 2\)"):
        joint_rates_2r(0.3, 1.0, 1.0, 0.7, [1.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="samples must be a whole number >= 3"):
        velocity_ellipse_2r(0.3, 1.0, 1.0, 0.7, samples=2.5)
    with pytest.raises(ValueError, match="l2 must be positive"):
        manipulability_2r(0.3, 1.0, 1.0, -0.7)
    with pytest.raises(TypeError, match="q2 must be a real number"):
        manipulability_2r(0.3, "1", 1.0, 0.7)


def test_3r_ik_is_the_branch_asked_for_and_refuses_what_is_out_of_reach():
    from solutions.arm2r import fk_3r, ik_3r

    q = ik_3r(*fk_3r(0.5, 2.0, -1.5, 1.0, 0.6, 0.3), 1.0, 0.6, 0.3, elbow="up")
    assert q[1] < 0  # the other branch of the same tool pose
    np.testing.assert_allclose(
        fk_3r(*q, 1.0, 0.6, 0.3), fk_3r(0.5, 2.0, -1.5, 1.0, 0.6, 0.3), atol=1e-12
    )
    with pytest.raises(ValueError, match="the tool pose is out of reach: the wrist point"):
        ik_3r(2.5, 0.0, 0.0, 1.0, 0.6, 0.3)
    with pytest.raises(ValueError, match="l1 must be positive"):
        ik_3r(1.0, 0.0, 0.0, -1.0, 0.6, 0.3)


@pytest.mark.parametrize(
    "space, bodies, joints, dof",
    [
        ("planar", 4, "RRRR", 1),  # Modern Robotics, example 2.3: the four-bar
        ("planar", 4, "RRRP", 1),  # the slider-crank
        ("planar", 6, "R" * 7, 1),  # Watt's and Stephenson's six-bars
        ("planar", 5, "RRRRR", 2),  # the five-bar
        ("spatial", 14, "UPS" * 6, 6),  # the Stewart-Gough platform
        ("spatial", 7, "R" * 6, 6),  # a 6R arm: an open chain has its joints' DoF
        ("planar", 3, "RRR", 0),  # a triangle: a structure
    ],
)
def test_grubler_on_textbook_mechanisms(space, bodies, joints, dof):
    from solutions.mobility import grubler

    assert grubler(space, bodies, joints) == dof


def test_grubler_refuses_what_it_cannot_count():
    from solutions.mobility import grubler

    for args, what in (
        (("plane", 4, "RRRR"), "space"),
        (("planar", 0, "R"), "bodies"),
        (("planar", 4.0, "RRRR"), "bodies"),
        (("planar", 4, "RRXR"), "joints"),
        (("planar", 4, ["R"]), "joints"),
    ):
        with pytest.raises(ValueError, match=what):
            grubler(*args)
