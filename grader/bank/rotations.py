"""The rotations assignment: elementary rotations, rotations from axes, the rotation test,
composition and inversion, and the by-hand questions (a drawn frame, a turn sequence, angles read back).

Each question is one record at the end (:data:`ASSIGNMENT`): its case builder and its
mistakes, defined above it.
"""

import numpy as np

from solutions import rotations

from .mistake import DEGREES_HINT, SIN_COS_HINT, Mistake, swap_last, transposed
from .question import PUBLIC, TOLERANCE_HAND, Assignment, function, values

# ----------------------------------------------------------------------------- mistakes


def _angle_in_degrees(ref):
    return lambda theta, *a, **k: ref(np.radians(theta), *a, **k)


# Where the minus sign of each elementary rotation sits (row, column): on the sine above the
# diagonal for rot2d, rotx and rotz, below it for roty.
_MINUS_AT = {"rot2d": (0, 1), "rotz": (0, 1), "rotx": (1, 2), "roty": (2, 0)}


def transpose_hint(function):
    """The hint for a transposed elementary rotation, with where *its* minus sign belongs.

    >>> transpose_hint("roty").endswith("row 2, column 0)")
    True
    """
    row, col = _MINUS_AT[function]
    return (
        "your matrix is the transpose of the expected one: the passive rotation instead of the "
        "active one, or the angle with the opposite sign (for " + function + " the minus sign "
        f"belongs on the sine at row {row}, column {col})"
    )


def _at_angle(ref, change):
    """``ref`` with its first argument (an angle) replaced by ``change(angle)``."""
    return lambda theta, *a, **k: ref(change(np.asarray(theta, float)), *a, **k)


def _rotation_mistakes(ref):
    return [
        Mistake("transpose", transpose_hint(ref.__name__), transposed(ref)),
        Mistake("degrees", DEGREES_HINT, _angle_in_degrees(ref)),
        Mistake("sin and cos swapped", SIN_COS_HINT, _at_angle(ref, lambda t: np.pi / 2 - t)),
    ]


# ----------------------------------------------------------------------------- rotation sequences


def _sequence_as(steps, kind, swap=False):
    """The sequence with every turn taken about ``kind`` axes, or with fixed and moving swapped."""
    flip = {"fixed": "moving", "moving": "fixed"}
    return rotations.turn_sequence(
        [(flip[k] if swap else kind, axis, angle) for k, axis, angle in steps]
    )


def _sequence_in_degrees(steps):
    return rotations.turn_sequence([(k, axis, np.degrees(a)) for k, axis, a in steps])


def _rpy_by_atan(R):
    roll, pitch, yaw = rotations.rpy_angles(R)
    R = np.asarray(R, float)
    return np.array([np.arctan(R[2, 1] / R[2, 2]), pitch, np.arctan(R[1, 0] / R[0, 0])])


def _orthogonal_only(R, tol=1e-9):
    """is_rotation that checks R^T R = I but not det R = +1 (accepts reflections)."""
    R = np.asarray(R, float)
    ortho, _ = rotations._rotation_defects(R, tol)
    ok = ortho <= tol
    return bool(ok) if ok.ndim == 0 else ok


MISTAKES = {
    "rot2d": _rotation_mistakes(rotations.rot2d),
    "rotx": _rotation_mistakes(rotations.rotx),
    "roty": _rotation_mistakes(rotations.roty),
    "rotz": _rotation_mistakes(rotations.rotz),
    "is_rotation": [
        Mistake(
            "determinant not checked",
            "an improper rotation (det R = -1: a "
            "reflection, maybe combined with a rotation) has orthonormal columns "
            "too: also check det R = +1",
            _orthogonal_only,
        )
    ],
    "rotation_from_axes": [
        Mistake(
            "transpose",
            "you built R_BA: the columns of R_AB are B's axes, written in A",
            lambda A, B: rotations.rotation_from_axes(B, A),
        )
    ],
    "R_AB_drawn": [
        Mistake(
            "transpose",
            "you wrote B's axes as the rows: the COLUMNS of R_AB are B's axes "
            "expressed in A (that matrix is R_BA)",
            lambda R: swap_last(R),
        ),
        Mistake(
            "z = y × x",
            "the third axis of a right-handed frame is z = x × y (right-hand rule), not y × x",
            lambda R: np.asarray(R) * [1.0, 1.0, -1.0],
        ),
    ],
    "R_sequence": [
        Mistake(
            "every turn about the fixed axes",
            "a turn about the body's own (moving) axis "
            "acts on the body's frame, not the room's: it goes on the other side of the "
            "product",
            lambda steps: _sequence_as(steps, "fixed"),
        ),
        Mistake(
            "every turn about the moving axes",
            "a turn about an axis fixed in the room "
            "acts on the room's frame, not the body's: it goes on the other side of the "
            "product",
            lambda steps: _sequence_as(steps, "moving"),
        ),
        Mistake(
            "fixed and moving swapped",
            "each factor is on the wrong side: which side a turn "
            "multiplies from depends on whose axis it is",
            lambda steps: _sequence_as(steps, None, swap=True),
        ),
        Mistake(
            "transpose",
            "your matrix is the transpose: the COLUMNS of ^S_B R are the body's "
            "axes written in {S}",
            lambda steps: rotations.turn_sequence(steps).T,
        ),
        Mistake(
            "degrees",
            "the angles went into the rotation functions in degrees; they take radians",
            lambda steps: _sequence_in_degrees(steps),
        ),
    ],
    "rpy_R1": [
        Mistake(
            "degrees",
            "angles in radians, as everywhere in code",
            lambda R: np.degrees(rotations.rpy_angles(R)),
        ),
        Mistake(
            "atan for atan2",
            "a plain arctan of a ratio loses the quadrant (yaw and yaw "
            "+- pi have the same tangent): atan2 keeps it",
            lambda R: _rpy_by_atan(R),
        ),
        Mistake(
            "pitch sign",
            "the pitch's sine sits in the matrix with a minus sign "
            "(chapter: Reading the angles back)",
            lambda R: rotations.rpy_angles(R) * [1.0, -1.0, 1.0],
        ),
        Mistake(
            "rows for columns",
            "the angles were read off the transposed matrix: the "
            "entries of column 1 and row 3 trade places",
            lambda R: rotations.rpy_angles(np.swapaxes(R, -1, -2)),
        ),
    ],
    "gimbal_determined": [
        Mistake(
            "the +90° case carried over",
            "at pitch -90° the roll and yaw axes line up the "
            "other way round than at +90°: work out the product for this pitch",
            lambda options: "D",
        ),
        Mistake(
            "nothing lost at the lock",
            "at gimbal lock roll and yaw turn about one line: "
            "only one combination of them shows in the matrix",
            lambda options: "E",
        ),
    ],
    "gimbal_value": [
        Mistake(
            "degrees",
            "angles in radians, as everywhere in code",
            lambda R: np.degrees(rotations.rpy_angles(R)[2]),
        ),
        Mistake(
            "sign of the sine",
            "the sine of the angle sits in the matrix with a minus sign (read the second column)",
            lambda R: -rotations.rpy_angles(R)[2],
        ),
    ],
    "angle_R3": [
        Mistake(
            "degrees",
            "the angle in radians, as everywhere in code",
            lambda R: np.degrees(rotations.axis_angle(R)[1]),
        ),
        Mistake(
            "trace without the 1",
            "the trace of a rotation also counts its axis, which stays put whatever the angle",
            lambda R: float(np.arccos(np.clip(np.trace(R) / 2, -1, 1))),
        ),
    ],
    "axis_R3": [
        Mistake(
            "axis sign flipped",
            "the antisymmetric part was taken the other way round: "
            "the axis came out reversed (check it against the turn's sense)",
            lambda R: -rotations.axis_angle(R)[0],
        ),
        Mistake(
            "axis not normalised",
            "the antisymmetric part gives sin(angle) times the axis: "
            "divide by its length to get a unit axis",
            lambda R: np.sin(rotations.axis_angle(R)[1]) * rotations.axis_angle(R)[0],
        ),
    ],
    "compose": [
        Mistake(
            "wrong order",
            "matrix products do not commute: each matrix maps the frame of its "
            "right index to that of its left one, so chain them where the indices meet",
            lambda R_AB, R_BC: rotations.compose(np.asarray(R_BC, float), np.asarray(R_AB, float)),
        ),
        Mistake(
            "elementwise product",
            "`*` multiplies entry by entry; the composition is the matrix product `@`",
            lambda R_AB, R_BC: np.asarray(R_AB, float) * R_BC,
        ),
    ],
    "invert_rotation": [
        Mistake(
            "negated",
            "the inverse of a rotation is its transpose, not its negative",
            lambda R: -np.asarray(R, float),
        ),
        Mistake(
            "not inverted",
            "R_BA maps A coordinates back to B: it is R_AB's inverse, the "
            "transpose, not R_AB itself",
            lambda R: np.asarray(R, float).copy(),
        ),
    ],
}
"""The catalogue of this assignment: wrong versions of its functions, wrong answers to its
value questions (``wrong(data)``, the data its builder computes the answer from)."""


# ----------------------------------------------------------------------------- cases

# ----------------------------------------------------------------------------- rotations


def _elementary(cases):
    """rot2d: a quarter turn, angles of any sign and size, batches."""
    cases.add(PUBLIC, np.pi / 2)
    cases.add(PUBLIC, 0.3)
    cases.add(
        PUBLIC,
        np.array([0.0, np.pi / 2]),
        note="a batch of N angles gives N matrices: shape (N, n, n)",
    )
    for a in cases.angles(3):
        cases.add("random", float(a))
    cases.add("edge", 0.0)
    cases.add("edge", -0.7, note="negative angles turn clockwise")
    cases.add("edge", 7.5, note="angles beyond 2 pi are fine: no wrapping needed")
    cases.add("edge", np.pi)
    cases.add(
        "batch",
        cases.angles(6, -3 * np.pi, 3 * np.pi),
        points=2,
        note="a batch of N angles gives N matrices: shape (N, n, n)",
    )


def _elementary_xyz(cases):
    """rotx, roty, rotz (one question): public cases of each, then one hidden group per function
    (named after it), so that each function earns its points on its own."""
    cases.add(PUBLIC, np.pi / 2, note="a quarter turn: column j is where the j-th axis lands")
    cases.add(
        PUBLIC,
        np.array([0.3, -0.7]),
        note="a batch of N angles gives N matrices, shape (N, 3, 3); negative angles turn the "
        "other way",
    )
    cases.add(cases.part, float(cases.angles()))
    cases.add(cases.part, -2.2, note="a negative angle")
    cases.add(cases.part, 7.5, note="an angle beyond 2 pi: no wrapping needed")
    cases.add(
        cases.part,
        cases.angles(5, -3 * np.pi, 3 * np.pi),
        note="a batch of N angles, some beyond 2 pi, gives N matrices",
    )


def _rotation_from_axes(cases):
    axes_C = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])
    cases.add(PUBLIC, np.eye(3), axes_C, note="lecture example: x_C = z_S, y_C = -x_S, z_C = -y_S")
    cases.add(PUBLIC, np.eye(2), rotations.rot2d(0.5).T, note="the rows of axes_B are B's axes")
    cases.add(
        PUBLIC,
        np.stack([np.eye(3), axes_C]),
        np.eye(3),
        note="a batch: axes_A of shape (N, 3, 3) gives N matrices",
    )
    cases.add(
        PUBLIC,
        np.eye(2),
        np.array([[1.0, 0.0], [1.0, 1.0]]),
        note="axes must be orthonormal unit vectors: raise ValueError for others",
    )
    for _ in range(3):
        cases.add("random", cases.rotation(), cases.rotation())
    cases.add("edge", axes_C, axes_C, note="a frame seen from itself: the identity")
    cases.add(
        "batch",
        np.stack([cases.rotation() for _ in range(4)]),
        np.eye(3),
        points=2,
        note="a batch: axes_A of shape (N, 3, 3) gives N matrices",
    )
    cases.add(
        "errors",
        np.eye(3),
        np.diag([1.0, 2.0, 1.0]),
        note="axes must be orthonormal unit vectors: refuse others with ValueError",
    )
    cases.add(
        "batch",
        np.eye(3),
        np.stack([cases.rotation() for _ in range(5)]),
        points=2,
        note="a batch of N frames B: axes_B of shape (N, 3, 3) gives N matrices",
    )
    cases.add(
        "errors",
        np.eye(3),
        np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]),
        note="left-handed axes (x × y = -z) are not a frame: refuse them with ValueError",
    )


def _is_rotation(cases):
    cases.add(PUBLIC, rotations.rotz(0.3))
    cases.add(PUBLIC, -np.eye(3), note="det(-I) = -1 in 3D")
    cases.add(PUBLIC, 2 * np.eye(2))
    cases.add(
        PUBLIC,
        np.stack([rotations.rotz(0.3), -np.eye(3)]),
        note="a batch of N matrices gives N booleans (a numpy array)",
    )
    cases.add("random", cases.rotation())
    cases.add("random", rotations.rot2d(cases.angles()))
    cases.add("edge", np.diag([1.0, 1.0, -1.0]), note="a reflection: orthonormal columns, det = -1")
    cases.add(
        "edge", rotations.rotz(0.2) + 1e-6, note="off by 1e-6: not a rotation (tolerance 1e-9)"
    )
    cases.add(
        "edge",
        rotations.rotx(0.4) @ rotations.roty(-1.2) + 1e-12,
        note="rounding noise of 1e-12 is fine",
    )
    cases.add(
        "batch",
        np.stack(
            [rotations.rotz(0.1), np.diag([1.0, -1.0, 1.0]), rotations.roty(2.0), 1.01 * np.eye(3)]
        ),
        points=2,
        note="a batch of N matrices gives N booleans (a numpy array)",
    )


R_AB_DRAWN = np.array([[0.0, 0, -1], [-1, 0, 0], [0, 1, 0]])
"""^A_B R of the question R_AB_drawn: x_B = -y_A, y_B = z_A (given), z_B = x_B × y_B = -x_A."""


R_AB_PRACTICE = np.array([[0.0, 0, -1], [1, 0, 0], [0, -1, 0]])
"""^A_B R of its practice: x_B = y_A, y_B = -z_A (given), z_B = x_B × y_B = -x_A."""


def _R_AB_drawn(cases):
    practice = rotations.rotation_from_axes(np.eye(3), R_AB_PRACTICE.T)
    cases.practice("R_AB_practice", practice, practice, "R_AB_drawn", dict(TOLERANCE_HAND))
    answer = rotations.rotation_from_axes(np.eye(3), R_AB_DRAWN.T)  # rows: B's axes in A
    cases.value(PUBLIC, "R_AB_drawn", answer, form={"type": "matrix", "shape": [3, 3]})
    cases.value("value", "R_AB_drawn", answer, answer, points=8, compare=dict(TOLERANCE_HAND))


SEQUENCE = (("moving", "x", np.pi / 2), ("moving", "z", np.pi), ("fixed", "y", np.pi / 2))
"""The turns of the sequence question, in order: (axes, axis, angle), starting from {S}."""


SEQUENCE_PRACTICE = (("moving", "y", np.pi / 2), ("fixed", "z", np.pi / 2), ("moving", "x", np.pi))
"""The turns of its practice."""


def _sequence(cases):
    cases.practice(
        "R_sequence_practice",
        rotations.turn_sequence(SEQUENCE_PRACTICE),
        SEQUENCE_PRACTICE,
        "R_sequence",
        dict(TOLERANCE_HAND),
    )
    cases.value(PUBLIC, "R_sequence", None, form={"type": "matrix", "shape": [3, 3]})
    cases.value(
        "R_sequence",
        "R_sequence",
        rotations.turn_sequence(SEQUENCE),
        SEQUENCE,
        points=8,
        compare=dict(TOLERANCE_HAND),
    )


RPY_R1 = rotations.rpy(0.7, -0.4, 2.3)


RPY_LOCKED = rotations.rpy(0.3, -np.pi / 2, 0.9)
"""The matrices of the rpy_angles question (the prompt prints them to 6 decimals)."""


RPY_PRACTICE = rotations.rpy(2.6, 0.3, -2.2)
"""The matrix of its practice (roll and yaw beyond ±90°, where atan loses the quadrant)."""


GIMBAL_OPTIONS = {
    "A": "the roll alone",
    "B": "the yaw alone",
    "C": "roll + yaw",
    "D": "yaw - roll",
    "E": "roll and yaw, each",
}
"""What the locked matrix determines: the options of gimbal_determined (the answer is C)."""


def _rpy_angles(cases):
    angles = dict(TOLERANCE_HAND, angle_index=[0, 1, 2])
    cases.practice(
        "rpy_practice", rotations.rpy_angles(RPY_PRACTICE), RPY_PRACTICE, "rpy_R1", angles
    )
    cases.value(PUBLIC, "rpy_R1", None, form={"type": "numbers", "length": 3})
    cases.value(
        PUBLIC,
        "gimbal_determined",
        None,
        form={"type": "choice", "options": sorted(GIMBAL_OPTIONS)},
    )
    cases.value(PUBLIC, "gimbal_value", None, form={"type": "number"})
    cases.value(
        "rpy_R1",
        "rpy_R1",
        rotations.rpy_angles(RPY_R1),
        RPY_R1,
        points=5,
        compare=angles,
    )
    cases.value("gimbal_determined", "gimbal_determined", "C", GIMBAL_OPTIONS, points=3)
    cases.value(
        "gimbal_value",
        "gimbal_value",
        rotations.rpy_angles(RPY_LOCKED)[2],
        RPY_LOCKED,
        points=2,
        compare=dict(TOLERANCE_HAND, angles=True),
    )


AXIS_ANGLE_R3 = rotations.rodrigues(np.array([2.0, -3.0, 6.0]) / 7, 2.1)
"""The matrix of the axis_angle_of question (printed to 6 decimals in the prompt)."""


AXIS_ANGLE_PRACTICE = rotations.rodrigues(np.array([6.0, 2.0, -3.0]) / 7, 1.3)
"""The matrix of its practice."""


def _axis_angle_of(cases):
    axis, angle = rotations.axis_angle(AXIS_ANGLE_PRACTICE)
    hand = dict(TOLERANCE_HAND)
    cases.practice("angle_practice", float(angle), AXIS_ANGLE_PRACTICE, "angle_R3", hand)
    cases.practice("axis_practice", axis, AXIS_ANGLE_PRACTICE, "axis_R3", hand)
    cases.value(PUBLIC, "angle_R3", None, form={"type": "number"})
    cases.value(PUBLIC, "axis_R3", None, form={"type": "numbers", "length": 3})
    axis, angle = rotations.axis_angle(AXIS_ANGLE_R3)
    cases.value(
        "angle_R3", "angle_R3", float(angle), AXIS_ANGLE_R3, points=4, compare=dict(TOLERANCE_HAND)
    )
    cases.value("axis_R3", "axis_R3", axis, AXIS_ANGLE_R3, points=4, compare=dict(TOLERANCE_HAND))


# ----------------------------------------------------------------------------- lecture examples
# Function questions on the lecture's worked examples: compose and invert its rotations, chain
# world -> robot -> camera and back, odometry from encoder readings, calibrating r and d.

R_SB = np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])


R_BC = np.array([[0.0, 0, -1], [0, 1, 0], [1, 0, 0]])
"""The lecture's ^S_B R and ^B_C R (its ^S_C R = ^S_B R ^B_C R example)."""


def _compose(cases):
    cases.add(PUBLIC, R_SB, R_BC, note="the lecture's example: R_SC = R_SB @ R_BC")
    cases.add(PUBLIC, rotations.rotz(0.3), rotations.rotx(0.5))
    cases.add(
        PUBLIC,
        np.stack([rotations.rotz(0.3), rotations.rotx(0.5)]),
        np.stack([rotations.roty(0.2), rotations.rotz(-1.0)]),
        note="a batch: (N, 3, 3) and (N, 3, 3) compose pairwise",
    )
    cases.add(
        PUBLIC,
        np.eye(2),
        np.eye(3),
        note="a 2x2 and a 3x3 rotation do not compose: raise ValueError",
    )
    for _ in range(3):
        cases.add("random", cases.rotation(), cases.rotation())
    cases.add(
        "random",
        rotations.rot2d(cases.angles()),
        rotations.rot2d(cases.angles()),
        note="planar rotations too",
    )
    cases.add("edge", np.eye(3), R_BC, note="composing with the identity changes nothing")
    cases.add(
        "batch",
        np.stack([cases.rotation() for _ in range(4)]),
        np.stack([cases.rotation() for _ in range(4)]),
        points=2,
        note="batches (N, 3, 3) compose pairwise: shape (N, 3, 3)",
    )
    cases.add(
        "batch",
        R_SB,
        np.stack([cases.rotation() for _ in range(3)]),
        points=2,
        note="one R_AB with N matrices R_BC gives N matrices",
    )
    cases.add("errors", np.eye(2), np.eye(3), note="a 2x2 and a 3x3 rotation do not compose")


def _invert_rotation(cases):
    cases.add(PUBLIC, R_SB, note="the lecture's R_SB: its inverse is R_BS")
    cases.add(PUBLIC, rotations.rot2d(0.5))
    cases.add(
        PUBLIC,
        np.stack([rotations.rotz(0.3), rotations.rotx(-1.2)]),
        note="a batch (N, 3, 3) gives N inverses",
    )
    cases.add(PUBLIC, 2 * np.eye(3), note="not a rotation: refuse it with ValueError")
    for _ in range(3):
        cases.add("random", cases.rotation())
    cases.add("edge", R_SB @ R_BC, note="the inverse of R_SC is R_CS = R_BC^T R_SB^T")
    cases.add("batch", np.stack([cases.rotation() for _ in range(4)]), points=2)
    cases.add("errors", 2 * np.eye(3), note="not a rotation: refuse it with ValueError")
    cases.add("errors", np.diag([1.0, -1.0, 1.0]), note="a reflection is not a rotation either")


ASSIGNMENT = Assignment(
    "rotations",
    "03-rotations",
    rotations,
    (
        function("rot2d", _elementary, item_ndim=2, mistakes=MISTAKES),
        function(
            "elementary",
            _elementary_xyz,
            item_ndim=2,
            names=("rotx", "roty", "rotz"),
            mistakes=MISTAKES,
        ),
        function("rotation_from_axes", _rotation_from_axes, item_ndim=2, mistakes=MISTAKES),
        function("is_rotation", _is_rotation, {"how": "exact"}, item_ndim=0, mistakes=MISTAKES),
        function("compose", _compose, item_ndim=2, mistakes=MISTAKES),
        function("invert_rotation", _invert_rotation, item_ndim=2, mistakes=MISTAKES),
        values("R_AB_drawn", ["R_AB_practice", "R_AB_drawn"], _R_AB_drawn, MISTAKES),
        values("sequence", ["R_sequence_practice", "R_sequence"], _sequence, MISTAKES),
        values(
            "rpy_angles",
            ["rpy_practice", "rpy_R1", "gimbal_determined", "gimbal_value"],
            _rpy_angles,
            MISTAKES,
        ),
        values(
            "axis_angle_of",
            ["angle_practice", "axis_practice", "angle_R3", "axis_R3"],
            _axis_angle_of,
            MISTAKES,
        ),
    ),
)
