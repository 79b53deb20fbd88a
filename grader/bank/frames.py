"""The frames assignment: coordinates in a basis (from_coords, to_coords) and which axis
triples are right-handed frames.

Each question is one record at the end (:data:`ASSIGNMENT`): its case builder and its
mistakes, defined above it.
"""

import numpy as np

from solutions import frames, rotations

from .mistake import Mistake, letters, swap_last
from .question import PUBLIC, Assignment, function, values

# ----------------------------------------------------------------------------- mistakes


def _axes_defects(M):
    """(columns unit, columns perpendicular, det > 0) of a matrix whose columns are axes."""
    M = np.asarray(M, float)
    gram = M.T @ M
    unit = np.allclose(np.diag(gram), 1.0, atol=1e-9)
    perpendicular = np.allclose(gram - np.diag(np.diag(gram)), 0.0, atol=1e-9)
    return unit, perpendicular, np.linalg.det(M) > 0


MISTAKES = {
    "from_coords": [
        Mistake(
            "rows as basis",
            "you combined the rows of B; the basis vectors are "
            "its columns: which axis does each coordinate scale?",
            lambda B, c: frames.from_coords(swap_last(np.asarray(B, float)), c),
        )
    ],
    "to_coords": [
        Mistake(
            "no transpose",
            "coordinates undo from_coords: each one is the "
            "projection of p on one basis vector (what undoes an orthonormal B?)",
            lambda B, p: frames.from_coords(B, p),
        )
    ],
    "right_handed": [
        Mistake(
            "left-handed frames accepted",
            "a frame whose axes are orthonormal but with "
            "x × y = -z is left-handed: a right-handed frame has x × y = +z (det = +1)",
            lambda options: letters(options, lambda M: all(_axes_defects(M)[:2])),
        ),
        Mistake(
            "unit length not checked",
            "the axes of a frame are unit vectors: perpendicular "
            "axes of another length do not make an orthonormal frame",
            lambda options: letters(options, lambda M: all(_axes_defects(M)[1:])),
        ),
        Mistake(
            "perpendicularity not checked",
            "the axes of a frame are perpendicular to each "
            "other (x · y = 0): unit length alone is not enough",
            lambda options: letters(options, lambda M: _axes_defects(M)[0] and _axes_defects(M)[2]),
        ),
    ],
}
"""The catalogue of this assignment: wrong versions of its functions, wrong answers to its
value questions (``wrong(data)``, the data its builder computes the answer from)."""


# ----------------------------------------------------------------------------- cases

# ----------------------------------------------------------------------------- frames


def _from_coords(cases):
    B90 = np.array([[0.0, -1.0], [1.0, 0.0]])
    B3 = rotations.rotz(0.4) @ rotations.rotx(0.3)
    cases.add(PUBLIC, np.eye(3), [1.0, 2.0, 3.0])
    cases.add(PUBLIC, B90, [1.0, 0.0], note="the columns of B are the basis vectors")
    cases.add(
        PUBLIC,
        np.array([[1.0, 1.0], [0.0, 1.0]]),
        [2.0, -1.0],
        note="a basis need not be orthonormal: p = c_1 b_1 + c_2 b_2",
    )
    cases.add(
        PUBLIC,
        B90,
        np.array([[1.0, 0.0], [2.0, -1.0]]),
        note="a batch: N coordinate rows give N vectors, shape (N, 2)",
    )
    cases.add(
        PUBLIC,
        np.eye(2),
        [1.0, 2.0, 3.0],
        note="c must have as many entries as B has columns: raise ValueError",
    )
    for _ in range(3):
        cases.add("random", cases.rng.normal(size=(3, 3)), cases.rng.normal(size=3))
    cases.add("random", cases.rotation(), cases.rng.normal(size=3))
    cases.add("edge", B3, [0.0, 0.0, 0.0])
    cases.add("edge", B90, [-2.5, 4.0])
    cases.add(
        "batch",
        np.stack([rotations.rotz(a) for a in cases.angles(5)]),
        cases.rng.normal(size=(5, 3)),
        points=2,
        note="a batch: B of shape (N, 3, 3) and c of shape (N, 3) give N vectors",
    )
    cases.add(
        "batch",
        B3,
        cases.rng.normal(size=(4, 3)),
        points=2,
        note="one basis, N coordinate rows: the result has shape (N, 3)",
    )
    cases.add("errors", np.eye(3), [1.0, 2.0], note="c must have as many entries as B has columns")
    cases.add(
        "errors",
        np.eye(3),
        [1.0],
        note="c must have as many entries as B has columns (one "
        "entry would broadcast silently: check the size)",
    )


def _to_coords(cases):
    B90 = np.array([[0.0, -1.0], [1.0, 0.0]])
    cases.add(PUBLIC, np.eye(2), [3.0, -1.0])
    cases.add(PUBLIC, B90, [0.0, 1.0])
    cases.add(PUBLIC, rotations.rotz(0.5), [1.0, 2.0, 3.0])
    cases.add(
        PUBLIC,
        B90,
        np.array([[0.0, 1.0], [3.0, -1.0]]),
        note="a batch: N points as rows give N coordinate rows, shape (N, 2)",
    )
    cases.add(
        PUBLIC,
        np.array([[1.0, 1.0], [0.0, 1.0]]),
        [1.0, 0.0],
        note="c = B^T p holds only for an orthonormal basis: raise ValueError for any other B",
    )
    for _ in range(3):
        cases.add("random", cases.rotation(), cases.rng.normal(size=3))
    cases.add("random", rotations.rot2d(cases.angles()), cases.rng.normal(size=2))
    cases.add("edge", rotations.rotx(np.pi), [0.0, 0.0, 1.0])
    cases.add(
        "batch",
        np.stack([rotations.rot2d(a) for a in cases.angles(5)]),
        cases.rng.normal(size=(5, 2)),
        points=2,
    )
    cases.add("batch", rotations.roty(0.7), cases.rng.normal(size=(4, 3)), points=2)
    cases.add(
        "errors",
        np.array([[1.0, 0.0], [0.0, 2.0]]),
        [1.0, 1.0],
        note="c = B^T p holds only for an orthonormal basis: refuse any other B with ValueError",
    )
    cases.add("errors", np.eye(3), [1.0, 2.0], note="p must have as many entries as B has columns")
    cases.add(
        "errors",
        np.eye(3),
        [1.0],
        note="p must have as many entries as B has columns (one "
        "entry would broadcast silently: check the size)",
    )


# ----------------------------------------------------------------------------- value questions
# Questions whose answer is a number, a choice or a set of choices, not a function. Each builder
# computes its answer from the reference (or, for a definition, from the data that the prompt
# shows) and its wrong answers from the question's mistakes. A public case either checks
# the value of a practice instance (other numbers: its answer is in the student's files, so it is
# worth a requirement's points) or only the form (the graded value is checked by the hidden cases
# alone, and no student file holds it).

FRAMES = {  # the axes x, y, z of a frame {B} written in {A}, as the columns of a matrix
    "A": np.eye(3),
    "B": np.array([[0.0, 1, 0], [1, 0, 0], [0, 0, 1]]),
    "C": np.array([[0.0, 1, 0], [0, 0, 1], [1, 0, 0]]),
    "D": np.array([[0.6, -0.8, 0], [0.8, 0.6, 0], [0, 0, 1]]),
    "E": np.array([[1.0, -1, 0], [1, 1, 0], [0, 0, 1]]),
    "F": np.array([[1.0, 0.6, 0], [0, 0.8, 0], [0, 0, 1]]),
    "G": np.array([[1.0, 0, 0], [0, 0, 1], [0, 1, 0]]),
}
"""The axis triples of the right_handed question (column j: axis j of {B} in {A})."""


FRAMES_PRACTICE = {  # the same, for its practice (right_handed_practice)
    "H": np.array([[0.0, 0, 1], [0, 1, 0], [1, 0, 0]]),
    "I": np.array([[0.0, 0, 1], [1, 0, 0], [0, 1, 0]]),
    "J": np.array([[0.8, 0, -0.6], [0, 1, 0], [0.6, 0, 0.8]]),
    "K": np.diag([2.0, 2.0, 4.0]),
    "L": np.array([[1.0, 0.8, 0], [0, 0.6, 0], [0, 0, 1]]),
}


def _frames(options):
    return {k for k, M in options.items() if rotations.is_rotation(M)}


def _right_handed(cases):
    practice = FRAMES_PRACTICE
    cases.practice("right_handed_practice", _frames(practice), practice, "right_handed")
    cases.value(PUBLIC, "right_handed", None, form={"type": "choices", "options": sorted(FRAMES)})
    cases.value("right_handed", "right_handed", _frames(FRAMES), FRAMES, points=9)


ASSIGNMENT = Assignment(
    "frames",
    "02-frames",
    frames,
    (
        function("from_coords", _from_coords, mistakes=MISTAKES),
        function("to_coords", _to_coords, mistakes=MISTAKES),
        values("right_handed", ["right_handed_practice", "right_handed"], _right_handed, MISTAKES),
    ),
)
