"""Cross-checks of solutions/ against libraries nobody here wrote; agreement to 1e-12.

Oracle functions used:
- scipy.spatial.transform: ``Rotation.from_euler`` (``"x"``, ``"y"``, ``"z"`` with batch angles of
  shape (N, 1), as scipy 1.17 requires; extrinsic ``"xyz"`` and intrinsic ``"ZYX"`` for rpy),
  ``Rotation.as_matrix``, ``Rotation.as_euler("ZYX")`` (rpy_angles, on matrices built from
  angles), ``RigidTransform.from_components``, ``.as_matrix``, ``.inv``, ``*``
  (composition), ``.apply``. ``Rotation.from_matrix`` is never used to judge a matrix: it silently
  orthonormalises its input. Oracle objects are built from angles and translations only.
- spatialmath: ``SO2(theta)``, ``SE2(x, y, theta)`` (``.A``, ``.inv()``, ``*``, ``* point``),
  ``SO3.Rx/Ry/Rz``, ``SO3.RPY(..., order="zyx")``, ``SE3.Rt(R, t, check=False)``, ``SE3.inv()``,
  ``SE3 * SE3``, ``SE3 * point``; ``SE3.Tz``, ``SE3.Tx``, ``SE3.Rz`` chained for fk_scara.
- pytransform3d: ``rotations.active_matrix_from_angle``,
  ``rotations.matrix_from_euler`` (extrinsic x, y, z), ``rotations.check_matrix``,
  ``transformations.transform_from``, ``transformations.invert_transform``,
  ``transformations.concat``, ``transformations.transform``, ``transformations.vector_to_point``.
- roboticstoolbox: ``models.DH.Planar2`` (``.links[i].a``, ``.fkine``, ``.jacob0``) against
  fk_2r / fk_2r_chain / jacobian_2r; ``models.DH.Planar3`` (``.fkine``) against fk_3r and, through
  it, ik_3r; ``mobile.DiffSteer(W=d)`` (``.deriv(x, u, limits=False)``)
  against body_velocity / body_to_inertial; ``mobile.Bicycle(L=...)`` (``.deriv``) against
  car_velocity.
"""

# Every oracle is pinned in requirements.txt and installs here, so they are plain imports, not
# pytest.importorskip: a missing oracle must fail this module, never skip it quietly.
import numpy as np
import pytest
import pytransform3d.rotations as pr
import pytransform3d.transformations as pt
import spatialmath as sm
from hypothesis import given, settings
from hypothesis import strategies as st
from roboticstoolbox import mobile as rtb_mobile
from roboticstoolbox import models as rtb_models
from scipy.spatial.transform import RigidTransform, Rotation

from solutions.arm2r import fk_2r, fk_2r_chain, fk_3r, ik_3r, jacobian_2r
from solutions.diffdrive import EPUCK, body_to_inertial, body_velocity
from solutions.scara import fk_scara
from solutions.steered import car_velocity
from solutions.rotations import (
    invert_rotation,
    is_rotation,
    rot2d,
    rotx,
    roty,
    rotz,
    rpy,
    rpy_angles,
)
from solutions.transforms import compose_transforms, homogeneous, invert_transform, transform_point

TOL = dict(rtol=0, atol=1e-12)
angles = st.floats(-np.pi, np.pi)
vec3 = st.tuples(*[st.floats(-10, 10)] * 3)
vec2 = st.tuples(*[st.floats(-10, 10)] * 2)
AXES = {"x": rotx, "y": roty, "z": rotz}


# ------------------------------------------------------------------------------------------ scipy


@pytest.mark.parametrize("axis", AXES)
@given(theta=angles)
def test_elementary_vs_scipy(axis, theta):
    np.testing.assert_allclose(
        AXES[axis](theta), Rotation.from_euler(axis, theta).as_matrix(), **TOL
    )


@pytest.mark.parametrize("axis", AXES)
@given(thetas=st.lists(angles, min_size=1, max_size=10))
def test_elementary_batch_vs_scipy(axis, thetas):
    thetas = np.array(thetas)
    expected = Rotation.from_euler(axis, thetas[:, None]).as_matrix()
    np.testing.assert_allclose(AXES[axis](thetas), expected, **TOL)


@given(angles, angles, angles)
def test_rpy_vs_scipy(roll, pitch, yaw):
    R = rpy(roll, pitch, yaw)
    # roll about x, then pitch about the fixed y, then yaw about the fixed z: extrinsic "xyz" ...
    np.testing.assert_allclose(R, Rotation.from_euler("xyz", [roll, pitch, yaw]).as_matrix(), **TOL)
    # ... which is the intrinsic z-y'-x'' sequence (yaw, pitch, roll)
    np.testing.assert_allclose(R, Rotation.from_euler("ZYX", [yaw, pitch, roll]).as_matrix(), **TOL)


def _scipy_pose(angles3, t):
    """scipy's rigid transform from (roll, pitch, yaw) and a translation."""
    return RigidTransform.from_components(t, Rotation.from_euler("xyz", angles3))


@given(st.tuples(angles, angles, angles), vec3)
def test_homogeneous_and_inverse_vs_scipy(a, t):
    X = _scipy_pose(a, t)
    T = homogeneous(rpy(*a), t)
    np.testing.assert_allclose(T, X.as_matrix(), **TOL)
    np.testing.assert_allclose(invert_transform(T), X.inv().as_matrix(), **TOL)
    np.testing.assert_allclose(
        invert_rotation(rpy(*a)), Rotation.from_euler("xyz", a).inv().as_matrix(), **TOL
    )


@given(st.tuples(angles, angles, angles), vec3, st.tuples(angles, angles, angles), vec3, vec3)
def test_compose_and_apply_vs_scipy(a1, t1, a2, t2, q):
    X1, X2 = _scipy_pose(a1, t1), _scipy_pose(a2, t2)
    T1, T2 = homogeneous(rpy(*a1), t1), homogeneous(rpy(*a2), t2)
    np.testing.assert_allclose(
        compose_transforms(T1, T2), (X1 * X2).as_matrix(), rtol=0, atol=1e-11
    )
    np.testing.assert_allclose(transform_point(T1, q), X1.apply(q), rtol=0, atol=1e-11)


def test_batched_transforms_vs_scipy():
    rng = np.random.default_rng(7)
    yaw = rng.uniform(-np.pi, np.pi, 20)
    t = rng.uniform(-5, 5, (20, 3))
    q = rng.uniform(-5, 5, (20, 3))
    X = RigidTransform.from_components(t, Rotation.from_euler("z", yaw[:, None]))
    T = homogeneous(rotz(yaw), t)
    np.testing.assert_allclose(T, X.as_matrix(), **TOL)
    np.testing.assert_allclose(invert_transform(T), X.inv().as_matrix(), **TOL)
    np.testing.assert_allclose(transform_point(T, q), X.apply(q), rtol=0, atol=1e-11)


# ------------------------------------------------------------------------------------ spatialmath


@given(angles, vec2, vec2)
def test_planar_vs_spatialmath(theta, t, q):
    np.testing.assert_allclose(rot2d(theta), sm.SO2(theta).A, **TOL)
    S = sm.SE2(t[0], t[1], theta)
    T = homogeneous(rot2d(theta), t)
    np.testing.assert_allclose(T, S.A, **TOL)
    np.testing.assert_allclose(invert_transform(T), S.inv().A, **TOL)
    np.testing.assert_allclose(transform_point(T, q), (S * np.array(q)).ravel(), rtol=0, atol=1e-11)


@given(angles, vec2, angles, vec2)
def test_planar_composition_vs_spatialmath(a, ta, b, tb):
    S = sm.SE2(ta[0], ta[1], a) * sm.SE2(tb[0], tb[1], b)
    T = compose_transforms(homogeneous(rot2d(a), ta), homogeneous(rot2d(b), tb))
    np.testing.assert_allclose(T, S.A, rtol=0, atol=1e-11)


@given(angles, angles, angles)
def test_rotations_vs_spatialmath(roll, pitch, yaw):
    np.testing.assert_allclose(rotx(roll), sm.SO3.Rx(roll).A, **TOL)
    np.testing.assert_allclose(roty(pitch), sm.SO3.Ry(pitch).A, **TOL)
    np.testing.assert_allclose(rotz(yaw), sm.SO3.Rz(yaw).A, **TOL)
    np.testing.assert_allclose(
        rpy(roll, pitch, yaw), sm.SO3.RPY(roll, pitch, yaw, order="zyx").A, **TOL
    )


@given(st.tuples(angles, angles, angles), vec3, st.tuples(angles, angles, angles), vec3, vec3)
def test_transforms_vs_spatialmath(a1, t1, a2, t2, q):
    S1 = sm.SE3.Rt(sm.SO3.RPY(*a1, order="zyx"), t1, check=False)
    S2 = sm.SE3.Rt(sm.SO3.RPY(*a2, order="zyx"), t2, check=False)
    T1, T2 = homogeneous(rpy(*a1), t1), homogeneous(rpy(*a2), t2)
    np.testing.assert_allclose(T1, S1.A, **TOL)
    np.testing.assert_allclose(invert_transform(T1), S1.inv().A, rtol=0, atol=1e-11)
    np.testing.assert_allclose(compose_transforms(T1, T2), (S1 * S2).A, rtol=0, atol=1e-11)
    np.testing.assert_allclose(
        transform_point(T1, q), (S1 * np.array(q)).ravel(), rtol=0, atol=1e-11
    )


# ---------------------------------------------------------------------------------- pytransform3d


@given(angles)
def test_elementary_vs_pytransform3d(theta):
    for basis, func in enumerate((rotx, roty, rotz)):
        np.testing.assert_allclose(func(theta), pr.active_matrix_from_angle(basis, theta), **TOL)


@given(angles, angles, angles)
def test_rpy_vs_pytransform3d(roll, pitch, yaw):
    expected = pr.matrix_from_euler([roll, pitch, yaw], 0, 1, 2, extrinsic=True)
    np.testing.assert_allclose(rpy(roll, pitch, yaw), expected, **TOL)


@given(st.tuples(angles, angles, angles), vec3, st.tuples(angles, angles, angles), vec3, vec3)
def test_transforms_vs_pytransform3d(a1, t1, a2, t2, q):
    # pytransform3d names a transform "A2B" when it maps A-coordinates to B-coordinates: its A2B is
    # our T_BA, so concat(A2B, B2C) = B2C @ A2B is compose_transforms(T_CB, T_BA).
    P1 = pt.transform_from(pr.matrix_from_euler(a1, 0, 1, 2, extrinsic=True), t1)
    P2 = pt.transform_from(pr.matrix_from_euler(a2, 0, 1, 2, extrinsic=True), t2)
    T1, T2 = homogeneous(rpy(*a1), t1), homogeneous(rpy(*a2), t2)
    np.testing.assert_allclose(T1, P1, **TOL)
    np.testing.assert_allclose(invert_transform(T1), pt.invert_transform(P1), rtol=0, atol=1e-11)
    np.testing.assert_allclose(compose_transforms(T2, T1), pt.concat(P1, P2), rtol=0, atol=1e-11)
    np.testing.assert_allclose(
        transform_point(T1, q), pt.transform(P1, pt.vector_to_point(q))[:3], rtol=0, atol=1e-11
    )


@given(angles, angles, angles, st.sampled_from(["scale", "shear", "reflect"]), st.floats(1e-4, 0.5))
def test_is_rotation_agrees_with_pytransform3d_check_matrix(roll, pitch, yaw, defect, eps):
    R = rpy(roll, pitch, yaw)
    assert is_rotation(R)
    pr.check_matrix(R, strict_check=True)  # raises if pytransform3d disagrees
    bad = {
        "scale": R * (1 + eps),
        "shear": R @ np.array([[1, eps, 0], [0, 1, 0], [0, 0, 1]]),
        "reflect": R @ np.diag([1.0, 1.0, -1.0]),
    }[defect]
    assert not is_rotation(bad)
    with pytest.raises(ValueError):
        pr.check_matrix(bad, strict_check=True)


# -------------------------------------------------------------------------------- roboticstoolbox


@pytest.fixture(scope="module")
def planar2():
    robot = rtb_models.DH.Planar2()
    # Its links: a = 1, 1 with d = 0 and alpha = 0, and no base or tool offsets, so it is our
    # 2R arm with l1 = l2 = 1 and the standard DH chain Rz(q1) Tx(a1) Rz(q2) Tx(a2).
    assert [link.a for link in robot.links] == [1.0, 1.0]
    assert [link.d for link in robot.links] == [0.0, 0.0]
    assert [link.alpha for link in robot.links] == [0.0, 0.0]
    np.testing.assert_array_equal(robot.base.A, np.eye(4))
    np.testing.assert_array_equal(robot.tool.A, np.eye(4))
    return robot


@settings(max_examples=40)
@given(q1=st.floats(-2 * np.pi, 2 * np.pi), q2=st.floats(-2 * np.pi, 2 * np.pi))
def test_2r_vs_planar2(planar2, q1, q2):
    A = planar2.fkine([q1, q2]).A
    np.testing.assert_allclose(fk_2r_chain(q1, q2, 1.0, 1.0), A, **TOL)
    px, py, theta = fk_2r(q1, q2, 1.0, 1.0)
    np.testing.assert_allclose([px, py], A[:2, 3], **TOL)
    np.testing.assert_allclose(rotz(theta), A[:3, :3], **TOL)
    J = planar2.jacob0([q1, q2])
    np.testing.assert_allclose(jacobian_2r(q1, q2, 1.0, 1.0), J[:2], **TOL)
    np.testing.assert_allclose(J[5], [1.0, 1.0], **TOL)  # both joints turn the tip about z


def test_2r_batch_vs_planar2(planar2):
    q = np.random.default_rng(3).uniform(-np.pi, np.pi, (25, 2))
    A = np.array(planar2.fkine(q).A)
    np.testing.assert_allclose(fk_2r_chain(q[:, 0], q[:, 1], 1.0, 1.0), A, **TOL)
    np.testing.assert_allclose(fk_2r(q[:, 0], q[:, 1], 1.0, 1.0)[:, :2], A[:, :2, 3], **TOL)


@pytest.fixture(scope="module")
def planar3():
    robot = rtb_models.DH.Planar3()
    assert [link.a for link in robot.links] == [1, 1, 1]  # the oracle's link lengths
    return robot


@settings(max_examples=40)
@given(q=st.tuples(angles, angles, angles), elbow=st.sampled_from(["down", "up"]))
def test_3r_and_its_ik_vs_planar3(planar3, q, elbow):
    A = planar3.fkine(list(q)).A
    px, py, phi = fk_3r(*q, 1.0, 1.0, 1.0)
    np.testing.assert_allclose([px, py], A[:2, 3], **TOL)
    np.testing.assert_allclose(rotz(phi), A[:3, :3], **TOL)
    if abs(np.sin(q[1])) > 1e-3:  # away from the 2R part's singularity, where IK is ill-posed
        back = planar3.fkine(list(ik_3r(px, py, phi, 1.0, 1.0, 1.0, elbow))).A
        np.testing.assert_allclose(back, A, rtol=0, atol=1e-9)


@settings(max_examples=40)
@given(
    w_l=st.floats(-6.28, 6.28),
    w_r=st.floats(-6.28, 6.28),
    pose=st.tuples(vec2, angles),
    r=st.floats(0.005, 0.1),
    d=st.floats(0.02, 0.2),
)
def test_diffdrive_vs_diffsteer(w_l, w_r, pose, r, d):
    # DiffSteer(W) takes the linear wheel (track) speeds u = (v_L, v_R) in m/s and the wheel
    # separation W: v = (v_R + v_L) / 2, omega = (v_R - v_L) / W. Ours takes wheel angular speeds,
    # so v_L = r phi_dot_l, v_R = r phi_dot_r and W = d (the full axle length). Its deriv() is the
    # inertial velocity (x_dot, y_dot, theta_dot) at the state (x, y, theta).
    (x, y), theta = pose
    model = rtb_mobile.DiffSteer(W=d)
    u = np.array([r * w_l, r * w_r])
    xi_R = body_velocity(w_l, w_r, r, d)
    np.testing.assert_allclose(xi_R, model.deriv(np.array([x, y, 0.0]), u, limits=False), **TOL)
    np.testing.assert_allclose(
        body_to_inertial(xi_R, theta), model.deriv(np.array([x, y, theta]), u, limits=False), **TOL
    )


def test_epuck_vs_diffsteer():
    model = rtb_mobile.DiffSteer(W=EPUCK.axle_length)
    r = EPUCK.wheel_radius
    u = np.array([r * 2.0, r * 5.0])
    np.testing.assert_allclose(
        body_to_inertial(body_velocity(2.0, 5.0, r, EPUCK.axle_length), 1.2),
        model.deriv(np.array([0.0, 0.0, 1.2]), u, limits=False),
        **TOL,
    )


# ------------------------------------------------------- axis-angle, manipulability (issue 10)


@settings(max_examples=60)
@given(axis=vec3, angle=st.floats(-2 * np.pi, 2 * np.pi))
def test_rodrigues_vs_scipy_rotvec(axis, angle):
    from solutions.rotations import rodrigues

    n = np.asarray(axis)
    if np.linalg.norm(n) < 1e-3:
        return
    unit = n / np.linalg.norm(n)
    np.testing.assert_allclose(
        rodrigues(n, angle), Rotation.from_rotvec(angle * unit).as_matrix(), **TOL
    )


@settings(max_examples=60)
@given(rotvec=vec3)
def test_axis_angle_vs_scipy_as_rotvec(rotvec):
    from solutions.rotations import axis_angle

    R = Rotation.from_rotvec(rotvec).as_matrix()  # built from numbers, never from a matrix
    n, angle = axis_angle(R)
    oracle = Rotation.from_matrix(R).as_rotvec()  # R is exactly a rotation here
    if np.linalg.norm(oracle) < np.pi - 1e-6:  # at pi, n and -n are the same rotation
        np.testing.assert_allclose(angle * n, oracle, rtol=0, atol=1e-9)
    else:
        np.testing.assert_allclose(angle, np.pi, rtol=0, atol=1e-6)
        assert np.isclose(abs(np.dot(n, oracle / np.linalg.norm(oracle))), 1.0, atol=1e-9)


def test_batched_rodrigues_vs_scipy():
    from solutions.rotations import rodrigues

    rotvecs = np.random.default_rng(5).normal(size=(30, 3))
    angles = np.linalg.norm(rotvecs, axis=1)
    np.testing.assert_allclose(
        rodrigues(rotvecs, angles), Rotation.from_rotvec(rotvecs).as_matrix(), **TOL
    )


@settings(max_examples=40)
@given(q1=st.floats(-np.pi, np.pi), q2=st.floats(-np.pi, np.pi))
def test_manipulability_vs_planar2(planar2, q1, q2):
    from solutions.arm2r import manipulability_2r

    oracle = planar2.manipulability([q1, q2], axes=[True, True, False, False, False, False])
    np.testing.assert_allclose(manipulability_2r(q1, q2, 1.0, 1.0), oracle, rtol=0, atol=1e-9)


@settings(max_examples=60)
@given(roll=angles, pitch=st.floats(-1.5, 1.5), yaw=angles)
def test_rpy_angles_vs_scipy_as_euler(roll, pitch, yaw):
    scipy_rotation = Rotation.from_euler("ZYX", [yaw, pitch, roll])  # intrinsic z-y'-x''
    got = rpy_angles(scipy_rotation.as_matrix())
    np.testing.assert_allclose(got, scipy_rotation.as_euler("ZYX")[::-1], rtol=0, atol=1e-9)


@pytest.mark.parametrize("pitch", [np.pi / 2, -np.pi / 2])
def test_rpy_angles_at_gimbal_lock_give_the_same_matrix(pitch):
    for roll, yaw in np.random.default_rng(5).uniform(-np.pi, np.pi, (20, 2)):
        R = Rotation.from_euler("ZYX", [yaw, pitch, roll]).as_matrix()
        got = rpy_angles(R)
        assert got[0] == 0.0 and abs(got[1] - pitch) < 1e-7
        np.testing.assert_allclose(rpy(*got), R, rtol=0, atol=1e-9)


@settings(max_examples=40)
@given(v=st.floats(-3, 3), alpha=st.floats(-1.4, 1.4), theta=angles, L=st.floats(0.2, 4))
def test_car_vs_bicycle(v, alpha, theta, L):
    v_body, omega = car_velocity(v, alpha, L)
    want = rtb_mobile.Bicycle(L=L).deriv(np.r_[0.0, 0.0, theta], [v, alpha], limits=False)
    np.testing.assert_allclose(
        [v_body * np.cos(theta), v_body * np.sin(theta), omega], want, rtol=0, atol=1e-12
    )


@settings(max_examples=40)
@given(
    q1=angles,
    q2=angles,
    d3=st.floats(0, 0.4),
    q4=angles,
    a1=st.floats(0.1, 1),
    a2=st.floats(0.1, 1),
    h=st.floats(-1, 1),
)
def test_scara_vs_spatialmath_chain(q1, q2, d3, q4, a1, a2, h):
    chain = (
        sm.SE3.Tz(h)
        * sm.SE3.Rz(q1)
        * sm.SE3.Tx(a1)
        * sm.SE3.Rz(q2)
        * sm.SE3.Tx(a2)
        * sm.SE3.Tz(-d3)
        * sm.SE3.Rz(q4)
    )
    np.testing.assert_allclose(fk_scara(q1, q2, d3, q4, a1, a2, h), chain.A, **TOL)
