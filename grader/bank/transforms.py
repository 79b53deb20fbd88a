"""The transforms assignment: homogeneous transforms, points through them, inverses, the
world -> robot -> camera chain, the origins of two frames and the SCARA's forward kinematics.

Each question is one record at the end (:data:`ASSIGNMENT`): its case builder and its
mistakes, defined above it.
"""

import numpy as np

from solutions import rotations, scara, transforms

from .mistake import DEGREES_HINT, Mistake, swap_last
from .question import PUBLIC, TOLERANCE_HAND, Assignment, function, values

# ----------------------------------------------------------------------------- mistakes


def _scara_q2_absolute(q1, q2, d3, q4, a1, a2, h):
    """fk_scara with link 2 (and the tool) turned by q2 from x_0, not by q1 + q2."""
    T = scara.fk_scara(q1, q2, d3, q4, a1, a2, h).copy()
    q1, q2 = np.asarray(q1, float), np.asarray(q2, float)
    T[..., 0, 3] = a1 * np.cos(q1) + a2 * np.cos(q2)
    T[..., 1, 3] = a1 * np.sin(q1) + a2 * np.sin(q2)
    T[..., :3, :3] = rotations.rotz(q2 + np.asarray(q4, float))
    return T


def _rotation_block_transposed(T):
    T = np.array(T, float)
    T[..., :3, :3] = np.swapaxes(T[..., :3, :3], -1, -2)
    return T


def _homogeneous_row(R, p):
    return swap_last(transforms.homogeneous(swap_last(R), p))


def _transform_no_translation(T, q):
    T = np.asarray(T, float)
    n = T.shape[-1] - 1  # 3 for 4x4 transforms, 2 for planar 3x3 ones
    return np.einsum("...ij,...j->...i", T[..., :n, :n], q)


def _invert_minus_p(T):
    out = transforms.invert_transform(T)
    n = out.shape[-1] - 1
    out[..., :n, n] = -np.asarray(T, float)[..., :n, n]
    return out


def _invert_plus(T):
    out = transforms.invert_transform(T)
    n = out.shape[-1] - 1
    out[..., :n, n] *= -1
    return out


# ----------------------------------------------------------------------------- lecture examples
# Mistakes of the function questions on the lecture's worked examples: composing and inverting
# rotations, the world -> robot -> camera chain, encoder odometry and calibration.


def _chain_wrong(order):
    """camera_to_world with the chain ``order`` (a function of T_WR, T_RC) in place of T_WR T_RC."""

    def wrong(T_WR, T_RC, p_C):
        return transforms.transform_point(
            order(np.asarray(T_WR, float), np.asarray(T_RC, float)), p_C
        )

    return wrong


_inverse = transforms.invert_transform

MISTAKES = {
    "homogeneous": [
        Mistake(
            "translation in the last row",
            "the translation p goes in the last column; the last row is [0, 0, 0, 1]",
            _homogeneous_row,
        )
    ],
    "transform_point": [
        Mistake(
            "translation missing",
            "you rotated the point but did not move it: the origin of B is not at A's origin",
            _transform_no_translation,
        )
    ],
    "invert_transform": [
        Mistake(
            "transposed the whole matrix",
            "only the rotation block of the inverse is the "
            "transpose; its translation says where A's origin is, seen from B",
            lambda T: swap_last(np.asarray(T, float)),
        ),
        Mistake(
            "translation not rotated",
            "-p is written in A's axes; the inverse needs it in B's",
            _invert_minus_p,
        ),
        Mistake(
            "translation sign",
            "the inverse goes back: its translation points "
            "from B's origin to A's, not the other way",
            _invert_plus,
        ),
    ],
    "fk_scara": [
        Mistake(
            "quill sign",
            "the quill moves the tool DOWN, against z_0: its travel lowers the tool",
            lambda q1, q2, d3, q4, *a: scara.fk_scara(q1, q2, -np.asarray(d3, float), q4, *a),
        ),
        Mistake(
            "tool turn left out",
            "the last joint turns the tool about the quill: the tool's axes turn with it",
            lambda q1, q2, d3, q4, *a: scara.fk_scara(q1, q2, d3, 0 * np.asarray(q4, float), *a),
        ),
        Mistake(
            "link 2 along q2",
            "a joint turns everything after it: link 2 points along the "
            "sum of the joint angles before it, not q2 alone",
            lambda q1, q2, d3, q4, a1, a2, h: _scara_q2_absolute(q1, q2, d3, q4, a1, a2, h),
        ),
        Mistake(
            "shoulder height left out",
            "the shoulder sits h above the base frame's origin: the chain starts with that lift",
            lambda *a: scara.fk_scara(*a[:6], 0.0),
        ),
        Mistake(
            "transpose",
            "the rotation block is transposed: its COLUMNS are the tool's axes written in {0}",
            lambda *a: _rotation_block_transposed(scara.fk_scara(*a)),
        ),
        Mistake(
            "degrees",
            DEGREES_HINT,
            lambda q1, q2, d3, q4, *a: scara.fk_scara(
                np.radians(q1), np.radians(q2), d3, np.radians(q4), *a
            ),
        ),
    ],
    "origin_B_in_A": [
        Mistake(
            "inverse taken",
            "T_AB already maps B coordinates to A ones: "
            "B's origin is the point 0 of B; no inverse is needed",
            lambda T: transforms.invert_transform(T)[:3, 3],
        ),
    ],
    "origin_A_in_B": [
        Mistake(
            "translation not rotated",
            "the vector from B's origin to A's is written in A's axes; the answer needs it in B's",
            lambda T: _invert_minus_p(T)[:3, 3],
        ),
        Mistake(
            "translation sign",
            "A's origin seen from B points from B to A, the opposite of p",
            lambda T: _invert_plus(T)[:3, 3],
        ),
        Mistake(
            "rotated by R instead of R^T",
            "R maps B's axes into A's; the answer goes the other way, from A to B",
            lambda T: -np.asarray(T, float)[:3, :3] @ np.asarray(T, float)[:3, 3],
        ),
    ],
    "camera_to_world": [
        Mistake(
            "wrong order",
            "matrix products do not commute: the point starts in the camera "
            "frame, so the matrix that takes camera coordinates must act on it first",
            _chain_wrong(lambda WR, RC: RC @ WR),
        ),
        Mistake(
            "camera offset ignored",
            "the point is sensed in the camera frame, which is not "
            "the robot's: it has to reach the robot's frame before the world's",
            _chain_wrong(lambda WR, RC: WR),
        ),
        Mistake(
            "robot pose inverted",
            "T_WR already maps robot coordinates to world ones; do not invert it",
            _chain_wrong(lambda WR, RC: _inverse(WR) @ RC),
        ),
    ],
    "world_to_camera": [
        Mistake(
            "not inverted",
            "this maps camera coordinates to the world's; the question asks for the way back",
            _chain_wrong(lambda WR, RC: WR @ RC),
        ),
        Mistake(
            "inverses in the wrong order",
            "undoing a chain of motions undoes the last one "
            "first (shoes off before socks): check the order of your inverses",
            _chain_wrong(lambda WR, RC: _inverse(WR) @ _inverse(RC)),
        ),
        Mistake(
            "camera offset ignored",
            "the camera is not at the robot's centre: undo T_RC too",
            _chain_wrong(lambda WR, RC: _inverse(WR)),
        ),
    ],
}
"""The catalogue of this assignment: wrong versions of its functions, wrong answers to its
value questions (``wrong(data)``, the data its builder computes the answer from)."""


# ----------------------------------------------------------------------------- cases

# ----------------------------------------------------------------------------- transforms


def _homogeneous(cases):
    cases.add(PUBLIC, np.eye(3), [1.0, 2.0, 3.0])
    cases.add(PUBLIC, rotations.rotz(np.pi / 2), [0.5, 0.0, -1.0])
    cases.add(
        PUBLIC, rotations.rot2d(0.3), [1.0, 2.0], note="planar: a 2x2 R and 2-vector p give 3x3"
    )
    cases.add(
        PUBLIC,
        np.stack([np.eye(3), rotations.rotz(np.pi / 2)]),
        np.array([[1.0, 2.0, 3.0], [0.5, 0.0, -1.0]]),
        note="a batch: R of shape (N, 3, 3) and p of shape (N, 3) give N transforms",
    )
    cases.add(
        PUBLIC,
        2 * np.eye(3),
        [0.0, 0.0, 0.0],
        note="R must be a rotation matrix: raise ValueError for others",
    )
    for _ in range(3):
        cases.add("random", cases.rotation(), cases.rng.normal(size=3))
    cases.add(
        "batch",
        np.stack([cases.rotation() for _ in range(4)]),
        cases.rng.normal(size=(4, 3)),
        points=2,
    )
    cases.add(
        "errors",
        np.diag([1.0, 1.0, -1.0]),
        [0.0, 0.0, 0.0],
        note="R must be a rotation matrix: refuse others with ValueError",
    )
    cases.add(
        "batch",
        np.stack([cases.rotation() for _ in range(5)]),
        cases.rng.normal(size=(5, 3)),
        points=2,
        note="a batch of N = 5 (no matrix size): R (N, 3, 3) and p (N, 3)",
    )
    cases.add(
        "batch",
        np.stack([rotations.rot2d(a) for a in cases.angles(2)]),
        cases.rng.normal(size=(2, 2)),
        points=2,
        note="a planar batch of N = 2: R (N, 2, 2) and p (N, 2) give (N, 3, 3)",
    )
    cases.add(
        "batch",
        cases.rotation(),
        cases.rng.normal(size=(5, 3)),
        points=2,
        note="one rotation and N = 5 translations: N transforms, shape (N, 4, 4)",
    )


def _transform_point(cases):
    T = np.array([[0.0, -1, 0, 1], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    cases.add(PUBLIC, T, [1.0, 0.0, 0.0])
    cases.add(PUBLIC, T, [0.0, 0.0, 0.0], note="the origin of {B} lands on the translation p")
    cases.add(
        PUBLIC,
        T,
        np.array([[1.0, 0.0, 0.0], [0.0, 2.0, 0.0]]),
        note="a batch: N points as rows, shape (N, 3), give N points",
    )
    cases.add(
        PUBLIC,
        np.diag([1.0, 1.0, 1.0, 2.0]),
        [1.0, 0.0, 0.0],
        note="T must have last row [0, 0, 0, 1]: raise ValueError for others",
    )
    planar = np.eye(3)
    planar[:2, :2], planar[:2, 2] = rotations.rot2d(0.5), [2.0, -1.0]
    cases.add(PUBLIC, planar, [1.0, 1.0])
    for _ in range(3):
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = cases.rotation(), cases.rng.normal(size=3)
        cases.add("random", T, cases.rng.normal(size=3))
    cases.add(
        "batch",
        T,
        cases.rng.normal(size=(5, 3)),
        points=2,
        note="N points as rows, shape (N, 3): transform every row",
    )
    cases.add(
        "errors",
        np.zeros((4, 4)),
        [1.0, 0.0, 0.0],
        note="T must have last row [0, 0, 0, 1]: refuse others with ValueError",
    )
    Ts = np.tile(np.eye(4), (5, 1, 1))
    Ts[:, :3, :3] = np.stack([cases.rotation() for _ in range(5)])
    Ts[:, :3, 3] = cases.rng.normal(size=(5, 3))
    cases.add(
        "batch",
        Ts,
        cases.rng.normal(size=(5, 3)),
        points=2,
        note="a batch of N transforms (N, 4, 4) and N points (N, 3): point k by transform k",
    )
    cases.add(
        "batch",
        Ts[0],
        cases.rng.normal(size=(2, 3)),
        points=2,
        note="one transform, N = 2 points as rows (N, 3)",
    )


def _invert_transform(cases):
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = rotations.rotz(np.pi / 2), [1.0, 2.0, 3.0]
    cases.add(PUBLIC, T)
    cases.add(PUBLIC, np.stack([T, np.eye(4)]), note="a batch of N transforms gives N inverses")
    cases.add(
        PUBLIC,
        np.diag([2.0, 1.0, 1.0, 1.0]),
        note="the rotation block must be a rotation: raise ValueError for others",
    )
    planar = np.eye(3)
    planar[:2, :2], planar[:2, 2] = rotations.rot2d(0.5), [2.0, -1.0]
    cases.add(PUBLIC, planar)
    for _ in range(3):
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = cases.rotation(), cases.rng.normal(size=3)
        cases.add("random", T)
    Ts = np.tile(np.eye(4), (4, 1, 1))
    Ts[:, :3, :3] = np.stack([cases.rotation() for _ in range(4)])
    Ts[:, :3, 3] = cases.rng.normal(size=(4, 3))
    cases.add("batch", Ts, points=2)
    bad = np.eye(4)
    bad[:3, :3] = np.diag([2.0, 1.0, 1.0])
    cases.add(
        "errors", bad, note="the rotation block must be a rotation: refuse others (ValueError)"
    )
    Ts = np.tile(np.eye(4), (5, 1, 1))
    Ts[:, :3, :3] = np.stack([cases.rotation() for _ in range(5)])
    Ts[:, :3, 3] = cases.rng.normal(size=(5, 3))
    cases.add(
        "batch",
        Ts,
        points=2,
        note="a batch of N = 5 transforms (N differs from every matrix size): shape (N, 4, 4)",
    )
    planar = np.tile(np.eye(3), (5, 1, 1))
    planar[:, :2, :2] = np.stack([rotations.rot2d(a) for a in cases.angles(5)])
    planar[:, :2, 2] = cases.rng.normal(size=(5, 2))
    cases.add("batch", planar, points=2, note="a batch of N = 5 planar transforms, shape (N, 3, 3)")
    reflection = np.eye(4)
    reflection[:3, :3], reflection[:3, 3] = np.diag([1.0, 1.0, -1.0]), [0.5, 0.0, 1.0]
    cases.add("errors", reflection, note="a reflection (det = -1) is not a rotation: refuse it too")


SCARA = (0.4, 0.3, 0.5)
"""Links a1, a2 and shoulder height h (m) of the SCARA arm of fk_scara."""


def _fk_scara(cases):
    cases.add(PUBLIC, 0.0, 0.0, 0.0, 0.0, *SCARA, note="stretched along x_0, the quill up")
    cases.add(PUBLIC, 0.3, 0.5, 0.1, 0.2, *SCARA)
    cases.add(
        PUBLIC,
        np.array([0.0, 0.3]),
        np.array([np.pi / 2, 0.5]),
        np.array([0.05, 0.1]),
        np.array([0.0, 0.2]),
        *SCARA,
        note="arrays of N configurations give N transforms",
    )
    cases.add(
        PUBLIC,
        0.3,
        0.5,
        0.1,
        0.2,
        0.4,
        -0.3,
        0.5,
        points=0.5,
        note="a link length must be positive: raise ValueError",
    )
    for q1, q2, q4 in cases.angles((3, 3)):
        cases.add(
            "random", float(q1), float(q2), float(cases.rng.uniform(0, 0.3)), float(q4), *SCARA
        )
    cases.add("edge", 2.5, 2.9, 0.45, -3.0, 0.25, 0.45, 0.2, note="the quill below the base frame")
    cases.add(
        "batch",
        *cases.angles((2, 3)),
        cases.rng.uniform(0, 0.3, 3),
        cases.angles(3),
        *SCARA,
        points=0.5,
    )


T_AB_GIVEN = np.array([[0.0, -1, 0, 2], [1, 0, 0, 1], [0, 0, 1, 0.5], [0, 0, 0, 1]])
"""T_AB of the question origins (a quarter turn about z, then p = (2, 1, 0.5))."""


T_AB_PRACTICE = np.array([[1.0, 0, 0, 1], [0, 0, -1, -2], [0, 1, 0, 3], [0, 0, 0, 1]])
"""T_AB of its practice (a quarter turn about x, then p = (1, -2, 3))."""


def _origins_of(T):
    """``{variable: origin}`` of the origins question for the transform ``T`` = T_AB."""
    from solutions import transforms

    return {
        "origin_B_in_A": transforms.transform_point(T, [0, 0, 0]),
        "origin_A_in_B": transforms.invert_transform(T)[:3, 3],
    }


def _origins(cases):
    hand = dict(TOLERANCE_HAND)
    for variable, origin in _origins_of(T_AB_PRACTICE).items():
        cases.practice(f"{variable}_practice", origin, T_AB_PRACTICE, variable, hand)
    numbers = {"type": "numbers", "length": 3}
    cases.value(PUBLIC, "origin_B_in_A", None, form=numbers)
    cases.value(PUBLIC, "origin_A_in_B", None, form=numbers)
    for (variable, origin), points in zip(_origins_of(T_AB_GIVEN).items(), (4, 5)):
        cases.value(variable, variable, origin, T_AB_GIVEN, points=points, compare=hand)


def _pose(R, p):
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, p
    return T


T_WR_EX = _pose(rotations.rotz(np.pi / 2), [1.0, 2.0, 0.0])


T_RC_EX = _pose(np.eye(3), [0.03, 0.0, 0.02])
"""Public example: the robot at (1, 2) facing +y; its camera 3 cm ahead, 2 cm up."""


def _chain_cases(cases, point_of):
    """Cases of camera_to_world / world_to_camera; ``point_of(T_WR, T_RC, p_C)`` is the point
    each is given (the camera point itself, or its world coordinates)."""
    cases.add(
        PUBLIC,
        T_WR_EX,
        T_RC_EX,
        point_of(T_WR_EX, T_RC_EX, [0.1, 0.0, 0.0]),
        note="a point 10 cm in front of the camera: this camera's axes are the robot's, and it "
        "looks along its own +x, the robot's forward +x",
    )
    camera_down = _pose(rotations.roty(np.pi / 2), [0.03, 0.0, 0.05])
    cases.add(
        PUBLIC,
        T_WR_EX,
        camera_down,
        point_of(T_WR_EX, camera_down, [0.0, 0.0, 0.2]),
        note="a camera turned by roty(pi/2), looking down: its x axis (the way it looks) is the "
        "robot's -z, its y the robot's y, its z the robot's +x; the point, 20 cm along the "
        "camera's z, is 20 cm ahead of the camera, not below it",
    )
    cases.add(
        PUBLIC,
        T_WR_EX,
        T_RC_EX,
        point_of(T_WR_EX, T_RC_EX, [[0.1, 0.0, 0.0], [0.0, 0.2, 0.0]]),
        note="a batch: N points as rows (N, 3) give N points",
    )
    cases.add(
        PUBLIC,
        T_WR_EX,
        np.diag([1.0, 1.0, -1.0, 1.0]),
        [0.1, 0.0, 0.0],
        note="the rotation block of T_RC must be a rotation: refuse a reflection (ValueError)",
    )
    for _ in range(3):
        T_WR = _pose(rotations.rotz(cases.angles()), [*cases.rng.normal(size=2), 0.0])
        T_RC = _pose(cases.rotation(), cases.rng.normal(0, 0.05, 3))
        cases.add("random", T_WR, T_RC, point_of(T_WR, T_RC, cases.rng.normal(size=3)))
    cases.add(
        "edge",
        np.eye(4),
        T_RC_EX,
        point_of(np.eye(4), T_RC_EX, [0.0, 0.0, 0.0]),
        note="the robot at the origin, the camera's own origin",
    )
    points = cases.rng.normal(size=(5, 3))
    cases.add(
        "batch",
        T_WR_EX,
        camera_down,
        point_of(T_WR_EX, camera_down, points),
        points=2,
        note="N points as rows (N, 3) give N points",
    )
    cases.add(
        "errors",
        T_WR_EX,
        np.diag([1.0, 1.0, -1.0, 1.0]),
        [0.1, 0.0, 0.0],
        note="the rotation block of T_RC must be a rotation (a reflection is refused)",
    )
    cases.add(
        PUBLIC,
        T_WR_EX,
        np.diag([1.0, 1.0, 2.0, 1.0]),
        [0.1, 0.0, 0.0],
        note="a scaled block is no rotation either, though its det is +2: ValueError",
    )
    sheared = np.eye(4)
    sheared[0, 1] = 0.3
    cases.add(
        "errors",
        T_WR_EX,
        sheared,
        [0.1, 0.0, 0.0],
        note="the rotation block of T_RC must be a rotation (a sheared block is refused)",
    )


def _camera_to_world(cases):
    _chain_cases(cases, lambda T_WR, T_RC, p_C: np.asarray(p_C, float))


def _world_to_camera(cases):
    from solutions import transforms

    _chain_cases(cases, transforms.camera_to_world)


ASSIGNMENT = Assignment(
    "transforms",
    "04-transforms",
    transforms,
    (
        function("homogeneous", _homogeneous, item_ndim=2, mistakes=MISTAKES),
        function(
            "transform_point", _transform_point, components=("x", "y", "z"), mistakes=MISTAKES
        ),
        function("invert_transform", _invert_transform, item_ndim=2, mistakes=MISTAKES),
        function("camera_to_world", _camera_to_world, mistakes=MISTAKES),
        function("world_to_camera", _world_to_camera, mistakes=MISTAKES),
        values(
            "origins",
            [
                "origin_B_in_A_practice",
                "origin_A_in_B_practice",
                "origin_B_in_A",
                "origin_A_in_B",
            ],
            _origins,
            MISTAKES,
        ),
        function("fk_scara", _fk_scara, item_ndim=2, module=scara, asks="apply", mistakes=MISTAKES),
    ),
)
