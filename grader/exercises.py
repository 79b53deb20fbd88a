"""The five exercises: where their masters live, and every graded case, public and hidden.

The questions are those of the registry (:mod:`grader.questions`); each names its builder here.
A question's cases come in *groups*; one group is one otter test (public tests: group ``"public"``, hidden tests:
``"random"``, ``"edge"``, ``"batch"``, ``"errors"``...), worth the sum of its cases' points.
Expected values and mistake values come from :func:`grader.cases.make_case`, so nothing here is
typed by hand except the inputs. Random inputs use fixed seeds: every call returns the same cases.

>>> cases = all_cases("rotations")
>>> list(cases) == [q.name for q in ASSIGNMENTS["rotations"].questions]
True
>>> [(c["id"], c["function"], c["group"]) for c in cases["elementary"][:3]]
[('elementary-1', 'rotx', 'public'), ('elementary-2', 'rotx', 'public'), ('elementary-3', 'rotx', 'rotx')]
"""

import zlib
from functools import cache
from pathlib import Path

import numpy as np

from solutions import rotations as R_
from solutions.diffdrive import EPUCK

from .cases import make_case, make_value_case, number_cases

ROOT = Path(__file__).resolve().parent.parent


from .questions import ASSIGNMENTS, Assignment  # noqa: E402,F401  (the registry)
from .questions import points as case_points  # noqa: E402

PUBLIC = "public"
"""Group name of the cases shipped to students (every other group is hidden)."""


def assignment(name):
    """The :class:`Assignment` called ``name``; a clear error for an unknown name."""
    if name not in ASSIGNMENTS:
        raise ValueError(f"assignment must be one of {', '.join(ASSIGNMENTS)}; got {name!r}")
    return ASSIGNMENTS[name]


class _Cases:
    """Collects the cases of one question; ``rng`` is seeded from the question's name."""

    def __init__(self, question):
        self.question = question
        self.cases = []
        self.rng = np.random.default_rng(zlib.crc32(question.encode()))

    def add(self, group, *args, points=1, note=None, **kwargs):
        case = make_case(self.question, *args, points=points, hidden=group != PUBLIC, note=note,
                         **kwargs)
        case["group"] = group
        self.cases.append(case)

    def value(self, group, variable, expect, data=None, mistakes=None, points=1, note=None,
              form=None, compare=None):
        """A case of a value question: ``variable`` against ``expect``; the wrong answers are
        those of :data:`grader.mistakes.VALUE_MISTAKES` [``mistakes`` or ``variable``] on
        ``data``. With ``form`` only the form is checked (no answer in the case)."""
        from .mistakes import VALUE_MISTAKES
        wrong = [(m.name, m.hint, m.wrong(data))
                 for m in VALUE_MISTAKES.get(mistakes or variable, ())] if form is None else []
        case = make_value_case(variable, expect, wrong, points=points, hidden=group != PUBLIC,
                               note=note, form=form, compare=compare)
        case["group"] = group
        self.cases.append(case)

    def angles(self, n=None, low=-np.pi, high=np.pi):
        return self.rng.uniform(low, high, n)

    def rotation(self):
        """A random 3D rotation, from random roll, pitch and yaw."""
        return R_.rpy(*self.rng.uniform(-np.pi, np.pi, 3))


# ----------------------------------------------------------------------------- frames

def _from_coords(c):
    B90 = np.array([[0.0, -1.0], [1.0, 0.0]])
    B3 = R_.rotz(0.4) @ R_.rotx(0.3)
    c.add(PUBLIC, np.eye(3), [1.0, 2.0, 3.0])
    c.add(PUBLIC, B90, [1.0, 0.0], note="the columns of B are the basis vectors")
    c.add(PUBLIC, np.array([[1.0, 1.0], [0.0, 1.0]]), [2.0, -1.0],
          note="a basis need not be orthonormal: p = c_1 b_1 + c_2 b_2")
    c.add(PUBLIC, B90, np.array([[1.0, 0.0], [2.0, -1.0]]),
          note="a batch: N coordinate rows give N vectors, shape (N, 2)")
    c.add(PUBLIC, np.eye(2), [1.0, 2.0, 3.0],
          note="c must have as many entries as B has columns: raise ValueError")
    for _ in range(3):
        c.add("random", c.rng.normal(size=(3, 3)), c.rng.normal(size=3))
    c.add("random", c.rotation(), c.rng.normal(size=3))
    c.add("edge", B3, [0.0, 0.0, 0.0])
    c.add("edge", B90, [-2.5, 4.0])
    c.add("batch", np.stack([R_.rotz(a) for a in c.angles(5)]), c.rng.normal(size=(5, 3)),
          points=2,
        note="a batch: B of shape (N, 3, 3) and c of shape (N, 3) give N vectors")
    c.add("batch", B3, c.rng.normal(size=(4, 3)), points=2,
          note="one basis, N coordinate rows: the result has shape (N, 3)")
    c.add("errors", np.eye(3), [1.0, 2.0], note="c must have as many entries as B has columns")
    c.add("errors", np.eye(3), [1.0], note="c must have as many entries as B has columns (one "
          "entry would broadcast silently: check the size)")


def _to_coords(c):
    B90 = np.array([[0.0, -1.0], [1.0, 0.0]])
    c.add(PUBLIC, np.eye(2), [3.0, -1.0])
    c.add(PUBLIC, B90, [0.0, 1.0])
    c.add(PUBLIC, R_.rotz(0.5), [1.0, 2.0, 3.0])
    c.add(PUBLIC, B90, np.array([[0.0, 1.0], [3.0, -1.0]]),
          note="a batch: N points as rows give N coordinate rows, shape (N, 2)")
    c.add(PUBLIC, np.array([[1.0, 1.0], [0.0, 1.0]]), [1.0, 0.0],
          note="c = B^T p holds only for an orthonormal basis: raise ValueError for any other B")
    for _ in range(3):
        c.add("random", c.rotation(), c.rng.normal(size=3))
    c.add("random", R_.rot2d(c.angles()), c.rng.normal(size=2))
    c.add("edge", R_.rotx(np.pi), [0.0, 0.0, 1.0])
    c.add("batch", np.stack([R_.rot2d(a) for a in c.angles(5)]), c.rng.normal(size=(5, 2)),
          points=2)
    c.add("batch", R_.roty(0.7), c.rng.normal(size=(4, 3)), points=2)
    c.add("errors", np.array([[1.0, 0.0], [0.0, 2.0]]), [1.0, 1.0],
          note="c = B^T p holds only for an orthonormal basis: refuse any other B with ValueError")
    c.add("errors", np.eye(3), [1.0, 2.0], note="p must have as many entries as B has columns")
    c.add("errors", np.eye(3), [1.0], note="p must have as many entries as B has columns (one "
          "entry would broadcast silently: check the size)")


# ----------------------------------------------------------------------------- rotations

def _elementary(c):
    """rot2d: a quarter turn, angles of any sign and size, batches."""
    c.add(PUBLIC, np.pi / 2)
    c.add(PUBLIC, 0.3)
    c.add(PUBLIC, np.array([0.0, np.pi / 2]),
          note="a batch of N angles gives N matrices: shape (N, n, n)")
    for a in c.angles(3):
        c.add("random", float(a))
    c.add("edge", 0.0)
    c.add("edge", -0.7, note="negative angles turn clockwise")
    c.add("edge", 7.5, note="angles beyond 2 pi are fine: no wrapping needed")
    c.add("edge", np.pi)
    c.add("batch", c.angles(6, -3 * np.pi, 3 * np.pi), points=2,
          note="a batch of N angles gives N matrices: shape (N, n, n)")


def _elementary_xyz(c):
    """rotx, roty, rotz (one question): public cases of each, then one hidden group per function
    (named after it), so that each function earns its points on its own."""
    c.add(PUBLIC, np.pi / 2, note="a quarter turn: column j is where the j-th axis lands")
    c.add(PUBLIC, np.array([0.3, -0.7]),
          note="a batch of N angles gives N matrices, shape (N, 3, 3); negative angles turn the "
          "other way")
    c.add(c.question, float(c.angles()))
    c.add(c.question, -2.2, note="a negative angle")
    c.add(c.question, 7.5, note="an angle beyond 2 pi: no wrapping needed")
    c.add(c.question, c.angles(5, -3 * np.pi, 3 * np.pi),
          note="a batch of N angles, some beyond 2 pi, gives N matrices")


def _rotation_from_axes(c):
    axes_C = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])
    c.add(PUBLIC, np.eye(3), axes_C, note="lecture example: x_C = z_S, y_C = -x_S, z_C = -y_S")
    c.add(PUBLIC, np.eye(2), R_.rot2d(0.5).T, note="the rows of axes_B are B's axes")
    c.add(PUBLIC, np.stack([np.eye(3), axes_C]), np.eye(3),
          note="a batch: axes_A of shape (N, 3, 3) gives N matrices")
    c.add(PUBLIC, np.eye(2), np.array([[1.0, 0.0], [1.0, 1.0]]),
          note="axes must be orthonormal unit vectors: raise ValueError for others")
    for _ in range(3):
        c.add("random", c.rotation(), c.rotation())
    c.add("edge", axes_C, axes_C, note="a frame seen from itself: the identity")
    c.add("batch", np.stack([c.rotation() for _ in range(4)]), np.eye(3), points=2,
          note="a batch: axes_A of shape (N, 3, 3) gives N matrices")
    c.add("errors", np.eye(3), np.diag([1.0, 2.0, 1.0]),
          note="axes must be orthonormal unit vectors: refuse others with ValueError")
    c.add("batch", np.eye(3), np.stack([c.rotation() for _ in range(5)]), points=2,
          note="a batch of N frames B: axes_B of shape (N, 3, 3) gives N matrices")
    c.add("errors", np.eye(3), np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]),
          note="left-handed axes (x × y = -z) are not a frame: refuse them with ValueError")


def _is_rotation(c):
    c.add(PUBLIC, R_.rotz(0.3))
    c.add(PUBLIC, -np.eye(3), note="det(-I) = -1 in 3D")
    c.add(PUBLIC, 2 * np.eye(2))
    c.add(PUBLIC, np.stack([R_.rotz(0.3), -np.eye(3)]),
          note="a batch of N matrices gives N booleans (a numpy array)")
    c.add("random", c.rotation())
    c.add("random", R_.rot2d(c.angles()))
    c.add("edge", np.diag([1.0, 1.0, -1.0]), note="a reflection: orthonormal columns, det = -1")
    c.add("edge", R_.rotz(0.2) + 1e-6, note="off by 1e-6: not a rotation (tolerance 1e-9)")
    c.add("edge", R_.rotx(0.4) @ R_.roty(-1.2) + 1e-12, note="rounding noise of 1e-12 is fine")
    c.add("batch", np.stack([R_.rotz(0.1), np.diag([1.0, -1.0, 1.0]), R_.roty(2.0),
                             1.01 * np.eye(3)]), points=2,
          note="a batch of N matrices gives N booleans (a numpy array)")


# ----------------------------------------------------------------------------- transforms

def _homogeneous(c):
    c.add(PUBLIC, np.eye(3), [1.0, 2.0, 3.0])
    c.add(PUBLIC, R_.rotz(np.pi / 2), [0.5, 0.0, -1.0])
    c.add(PUBLIC, R_.rot2d(0.3), [1.0, 2.0], note="planar: a 2x2 R and 2-vector p give 3x3")
    c.add(PUBLIC, np.stack([np.eye(3), R_.rotz(np.pi / 2)]),
          np.array([[1.0, 2.0, 3.0], [0.5, 0.0, -1.0]]),
          note="a batch: R of shape (N, 3, 3) and p of shape (N, 3) give N transforms")
    c.add(PUBLIC, 2 * np.eye(3), [0.0, 0.0, 0.0],
          note="R must be a rotation matrix: raise ValueError for others")
    for _ in range(3):
        c.add("random", c.rotation(), c.rng.normal(size=3))
    c.add("batch", np.stack([c.rotation() for _ in range(4)]), c.rng.normal(size=(4, 3)),
          points=2)
    c.add("errors", np.diag([1.0, 1.0, -1.0]), [0.0, 0.0, 0.0],
          note="R must be a rotation matrix: refuse others with ValueError")
    c.add("batch", np.stack([c.rotation() for _ in range(5)]), c.rng.normal(size=(5, 3)),
          points=2, note="a batch of N = 5 (no matrix size): R (N, 3, 3) and p (N, 3)")
    c.add("batch", np.stack([R_.rot2d(a) for a in c.angles(2)]), c.rng.normal(size=(2, 2)),
          points=2, note="a planar batch of N = 2: R (N, 2, 2) and p (N, 2) give (N, 3, 3)")
    c.add("batch", c.rotation(), c.rng.normal(size=(5, 3)), points=2,
          note="one rotation and N = 5 translations: N transforms, shape (N, 4, 4)")


def _transform_point(c):
    T = np.array([[0.0, -1, 0, 1], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    c.add(PUBLIC, T, [1.0, 0.0, 0.0])
    c.add(PUBLIC, T, [0.0, 0.0, 0.0], note="the origin of {B} lands on the translation p")
    c.add(PUBLIC, T, np.array([[1.0, 0.0, 0.0], [0.0, 2.0, 0.0]]),
          note="a batch: N points as rows, shape (N, 3), give N points")
    c.add(PUBLIC, np.diag([1.0, 1.0, 1.0, 2.0]), [1.0, 0.0, 0.0],
          note="T must have last row [0, 0, 0, 1]: raise ValueError for others")
    planar = np.eye(3)
    planar[:2, :2], planar[:2, 2] = R_.rot2d(0.5), [2.0, -1.0]
    c.add(PUBLIC, planar, [1.0, 1.0])
    for _ in range(3):
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = c.rotation(), c.rng.normal(size=3)
        c.add("random", T, c.rng.normal(size=3))
    c.add("batch", T, c.rng.normal(size=(5, 3)), points=2,
          note="N points as rows, shape (N, 3): transform every row")
    c.add("errors", np.zeros((4, 4)), [1.0, 0.0, 0.0],
          note="T must have last row [0, 0, 0, 1]: refuse others with ValueError")
    Ts = np.tile(np.eye(4), (5, 1, 1))
    Ts[:, :3, :3] = np.stack([c.rotation() for _ in range(5)])
    Ts[:, :3, 3] = c.rng.normal(size=(5, 3))
    c.add("batch", Ts, c.rng.normal(size=(5, 3)), points=2,
          note="a batch of N transforms (N, 4, 4) and N points (N, 3): point k by transform k")
    c.add("batch", Ts[0], c.rng.normal(size=(2, 3)), points=2,
          note="one transform, N = 2 points as rows (N, 3)")


def _invert_transform(c):
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R_.rotz(np.pi / 2), [1.0, 2.0, 3.0]
    c.add(PUBLIC, T)
    c.add(PUBLIC, np.stack([T, np.eye(4)]), note="a batch of N transforms gives N inverses")
    c.add(PUBLIC, np.diag([2.0, 1.0, 1.0, 1.0]),
          note="the rotation block must be a rotation: raise ValueError for others")
    planar = np.eye(3)
    planar[:2, :2], planar[:2, 2] = R_.rot2d(0.5), [2.0, -1.0]
    c.add(PUBLIC, planar)
    for _ in range(3):
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = c.rotation(), c.rng.normal(size=3)
        c.add("random", T)
    Ts = np.tile(np.eye(4), (4, 1, 1))
    Ts[:, :3, :3] = np.stack([c.rotation() for _ in range(4)])
    Ts[:, :3, 3] = c.rng.normal(size=(4, 3))
    c.add("batch", Ts, points=2)
    bad = np.eye(4)
    bad[:3, :3] = np.diag([2.0, 1.0, 1.0])
    c.add("errors", bad, note="the rotation block must be a rotation: refuse others (ValueError)")
    Ts = np.tile(np.eye(4), (5, 1, 1))
    Ts[:, :3, :3] = np.stack([c.rotation() for _ in range(5)])
    Ts[:, :3, 3] = c.rng.normal(size=(5, 3))
    c.add("batch", Ts, points=2, note="a batch of N = 5 transforms (N differs from every matrix "
          "size): shape (N, 4, 4)")
    planar = np.tile(np.eye(3), (5, 1, 1))
    planar[:, :2, :2] = np.stack([R_.rot2d(a) for a in c.angles(5)])
    planar[:, :2, 2] = c.rng.normal(size=(5, 2))
    c.add("batch", planar, points=2, note="a batch of N = 5 planar transforms, shape (N, 3, 3)")
    reflection = np.eye(4)
    reflection[:3, :3], reflection[:3, 3] = np.diag([1.0, 1.0, -1.0]), [0.5, 0.0, 1.0]
    c.add("errors", reflection, note="a reflection (det = -1) is not a rotation: refuse it too")


SCARA = (0.4, 0.3, 0.5)
"""Links a1, a2 and shoulder height h (m) of the SCARA arm of fk_scara."""


def _fk_scara(c):
    c.add(PUBLIC, 0.0, 0.0, 0.0, 0.0, *SCARA, note="stretched along x_0, the quill up")
    c.add(PUBLIC, 0.3, 0.5, 0.1, 0.2, *SCARA)
    c.add(PUBLIC, np.array([0.0, 0.3]), np.array([np.pi / 2, 0.5]), np.array([0.05, 0.1]),
          np.array([0.0, 0.2]), *SCARA, note="arrays of N configurations give N transforms")
    c.add(PUBLIC, 0.3, 0.5, 0.1, 0.2, 0.4, -0.3, 0.5, points=0.5,
          note="a link length must be positive: raise ValueError")
    for q1, q2, q4 in c.angles((3, 3)):
        c.add("random", float(q1), float(q2), float(c.rng.uniform(0, 0.3)), float(q4), *SCARA)
    c.add("edge", 2.5, 2.9, 0.45, -3.0, 0.25, 0.45, 0.2, note="the quill below the base frame")
    c.add("batch", *c.angles((2, 3)), c.rng.uniform(0, 0.3, 3), c.angles(3), *SCARA, points=0.5)


# ----------------------------------------------------------------------------- arm2r

L1, L2 = 1.0, 0.6


def _arm_inputs(c, public_note):
    c.add(PUBLIC, 0.0, np.pi / 2, 1.0, 0.5, note=public_note)
    c.add(PUBLIC, np.pi / 4, np.pi / 3, L1, L2)
    c.add(PUBLIC, np.array([0.0, np.pi / 4]), np.array([np.pi / 2, np.pi / 3]), L1, L2,
          note="arrays of N joint angles give a batch (leading axis N)")
    c.add(PUBLIC, 0.0, 0.0, 1.0, 0.0, note="a link length must be positive: raise ValueError")
    for q1, q2 in c.angles((3, 2)):
        c.add("random", float(q1), float(q2), L1, L2)
    c.add("edge", 0.4, 0.0, L1, L2, note="q2 = 0: the arm stretched out")
    c.add("edge", 0.4, np.pi, L1, L2, note="q2 = pi: the arm folded back")
    c.add("edge", -0.8, -1.1, 0.7, 1.3, note="negative angles; l2 longer than l1")
    c.add("edge", 7.0, -6.5, L1, L2, note="angles beyond 2 pi")
    c.add("batch", c.angles(6), c.angles(6), L1, L2, points=2,
          note="arrays of N joint angles give a batch (leading axis N)")
    c.add("errors", 0.1, 0.2, -1.0, L2, note="a link length must be positive: raise ValueError")


def _fk_2r(c):
    _arm_inputs(c, "fk_2r returns [px, py, theta]")


def _joint_positions_2r(c):
    _arm_inputs(c, "rows: base, elbow, tip")


def _ik_2r(c):
    c.add(PUBLIC, 1.0, 0.5, 1.0, 0.5, note="elbow='down' is the branch with q2 >= 0")
    c.add(PUBLIC, 0.2, 1.1, L1, L2, elbow="up")
    c.add(PUBLIC, 3.0, 0.0, 1.0, 0.5, note="out of reach: raise ValueError")
    c.add(PUBLIC, np.array([1.0, 0.2]), np.array([0.5, 1.1]), L1, L2,
          note="arrays px, py of N targets give arrays q1, q2 of N angles")
    for (r, a), elbow in zip(np.column_stack([c.rng.uniform(0.5, 1.55, 4), c.angles(4)]),
                             ["down", "up", "down", "up"]):
        c.add("random", float(r * np.cos(a)), float(r * np.sin(a)), L1, L2, elbow=elbow)
    c.add("edge", 0.0, -1.2, L1, L2, note="a target straight below the base")
    c.add("edge", -1.3, 0.4, L1, L2, elbow="up", note="a target behind the base (px < 0)")
    c.add("batch", *c.rng.uniform(0.3, 0.9, (2, 5)), L1, L2, points=2,
          note="arrays px, py of N targets give arrays q1, q2 of N angles")
    c.add("errors", 0.1, 0.1, L1, L2, note="closer than |l1 - l2| is out of reach too")
    c.add("errors", 2.0, 0.0, L1, L2, note="farther than l1 + l2 is out of reach")
    c.add("edge", L1 + L2, 0.0, L1, L2, note="a target exactly on the outer boundary (rounding "
          "makes cos q2 a hair above 1: clip it to [-1, 1])")
    c.add("edge", abs(0.7 - 1.3), 0.0, 0.7, 1.3, note="a target exactly on the inner boundary "
          "(rounding makes cos q2 a hair below -1: clip it to [-1, 1])")


def _jacobian_2r(c):
    _arm_inputs(c, "rows: px, py; columns: q1, q2")


L3 = 0.3
"""The tool link of the planar 3R arm of fk_3r and ik_3r (the 2R arm's links are L1, L2)."""


def _fk_3r(c):
    """The planar 3R arm: a mechanism the chapter has not worked (its 2R chain is the method)."""
    c.add(PUBLIC, 0.0, 0.0, 0.0, L1, L2, L3, note="the arm stretched along x_0")
    c.add(PUBLIC, 0.3, 0.5, -0.4, L1, L2, L3)
    c.add(PUBLIC, np.array([0.0, 0.3]), np.array([np.pi / 2, 0.5]), np.array([0.2, -0.4]),
          L1, L2, L3, note="arrays of N joint angles give N rows [px, py, phi]")
    for q in c.angles((3, 3)):
        c.add("random", *map(float, q), L1, L2, L3)
    c.add("edge", 2.0, 2.5, 2.0, 0.5, 0.8, 0.2, note="angles summing past 2 pi; l2 longest")
    c.add("edge", 0.4, np.pi, 0.0, L1, L2, L3, note="the elbow folded back")
    c.add("batch", *c.angles((3, 4)), L1, L2, L3, note="arrays of N joint angles give N rows")
    c.add(PUBLIC, 0.1, 0.2, 0.3, L1, L2, 0.0, points=0.5,
          note="a link length must be positive: raise ValueError")


def _ik_3r(c):
    """Tool poses reached by known configurations (so every target is reachable on its branch)."""
    from solutions.arm2r import fk_3r

    def pose(q1, q2, q3, l1=L1, l2=L2, l3=L3):
        return [float(v) for v in fk_3r(q1, q2, q3, l1, l2, l3)]

    c.add(PUBLIC, L1 + L2 + L3, 0.0, 0.0, L1, L2, L3, note="the arm stretched along x_0")
    c.add(PUBLIC, *pose(0.5, 2.0, -1.5), L1, L2, L3, note="elbow='down' is the branch with q2 >= 0")
    c.add(PUBLIC, *pose(0.6, -2.0, 1.9), L1, L2, L3, elbow="up")
    c.add(PUBLIC, *np.array([pose(0.5, 2.0, -1.5), pose(1.0, 1.7, 0.4)]).T, L1, L2, L3,
          note="arrays px, py, phi of N tool poses give N rows [q1, q2, q3]")
    for q, elbow in zip(c.angles((4, 3)), ["down", "up", "down", "up"]):
        q[1] = abs(q[1]) * (1 if elbow == "down" else -1)
        c.add("random", *pose(*q), L1, L2, L3, elbow=elbow)
    c.add("edge", *pose(2.5, 1.0, 2.9), L1, L2, L3, note="a tool pose behind the base")
    c.add("edge", *pose(-0.7, 0.4, 0.0, 0.5, 0.8, 0.2), 0.5, 0.8, 0.2, elbow="down",
          note="l2 longer than l1")
    q = c.angles((3, 4))
    q[1] = np.abs(q[1])
    c.add("batch", *np.array([pose(*k) for k in q.T]).T, L1, L2, L3,
          note="arrays px, py, phi of N tool poses give N rows [q1, q2, q3]")
    c.add(PUBLIC, 2.5, 0.0, 0.0, L1, L2, L3, points=0.5,
          note="a tool pose out of reach: raise ValueError")


# ----------------------------------------------------------------------------- odometry

R_E, D_E = EPUCK.wheel_radius, EPUCK.axle_length


def _body_velocity(c):
    c.add(PUBLIC, 1.0, 1.0, 0.02, 0.05, note="both wheels alike: straight ahead")
    c.add(PUBLIC, 0.0, 1.0, 0.02, 0.05, note="right wheel only: turning left")
    c.add(PUBLIC, np.array([1.0, 0.0]), np.array([1.0, 1.0]), 0.02, 0.05,
          note="arrays of N wheel speeds give N rows [x_dot, y_dot, theta_dot]")
    c.add(PUBLIC, 1.0, 1.0, 0.02, -0.05, note="the axle length must be positive: raise ValueError")
    for wl, wr in c.rng.uniform(-6.28, 6.28, (3, 2)):
        c.add("random", float(wl), float(wr), R_E, D_E)
    c.add("edge", 3.0, 3.0, R_E, D_E, note="straight driving: theta_dot = 0")
    c.add("edge", -2.0, 2.0, R_E, D_E, note="turning on the spot: x_dot = 0")
    c.add("batch", *c.rng.uniform(-6, 6, (2, 5)), R_E, D_E, points=2)
    c.add("errors", 1.0, 1.0, 0.0, D_E, note="the wheel radius must be positive (ValueError)")


def _wheel_speeds(c):
    c.add(PUBLIC, 0.02, 0.0, 0.02, 0.05, note="straight ahead: both wheels alike")
    c.add(PUBLIC, 0.0, 1.0, 0.02, 0.05,
          note="turning left on the spot: the wheels turn opposite ways, the right one forwards")
    c.add(PUBLIC, np.array([0.02, 0.0]), np.array([0.4, -1.0]), 0.02, 0.05,
          note="arrays of N (v, omega) give two arrays of N wheel speeds")
    c.add(PUBLIC, 0.02, 0.4, 0.0, 0.05, note="the wheel radius must be positive: raise ValueError")
    for v, omega in zip(c.rng.uniform(-0.13, 0.13, 3), c.rng.uniform(-4.0, 4.0, 3)):
        c.add("random", float(v), float(omega), R_E, D_E)
    c.add("edge", -0.05, 0.0, R_E, D_E, note="backwards: both wheels turn backwards alike")
    c.add("edge", 0.05, -1.0, R_E, D_E, note="turning right: the left wheel is the faster")
    c.add("edge", 0.026, 1.0, R_E, 0.052, note="v = omega d / 2: the left wheel stands still")
    c.add("batch", c.rng.uniform(-0.1, 0.1, 5), c.rng.uniform(-3, 3, 5), R_E, D_E, points=2)
    c.add("batch", 0.05, c.rng.uniform(-3, 3, 4), R_E, D_E,
          note="one speed v, N turn rates: v and omega broadcast, N wheel speeds each")
    c.add("errors", 0.02, 0.4, R_E, -D_E, note="the axle length must be positive (ValueError)")


def _body_to_inertial(c):
    c.add(PUBLIC, [1.0, 0.0, 0.5], np.pi / 2)
    c.add(PUBLIC, [0.1, 0.0, -0.2], 0.3)
    c.add(PUBLIC, np.array([[1.0, 0.0, 0.5], [0.1, 0.0, -0.2]]), np.array([np.pi / 2, 0.3]),
          note="a batch: N velocities (N, 3) and N headings give N rows")
    for th in c.angles(3):
        c.add("random", [float(c.rng.uniform(-0.2, 0.2)), 0.0, float(c.rng.normal())], float(th))
    c.add("edge", [0.1, 0.0, 0.0], 0.0, note="heading 0: the frames agree")
    c.add("edge", [0.1, 0.0, 0.3], -2.0, note="a negative heading")
    c.add("edge", [0.1, 0.0, 0.3], 9.0, note="a heading beyond 2 pi")
    c.add("batch", c.rng.normal(size=(5, 3)), c.angles(5), points=2)


def _odometry_step(c):
    pose = [0.1, -0.2, 0.6]
    c.add(PUBLIC, [0.0, 0.0, 0.0], 1.0, 1.0, 0.02, 0.05, note="Euler, straight ahead")
    c.add(PUBLIC, pose, 0.5, 0.9, R_E, D_E, note="Euler: heading at the start of the step")
    c.add(PUBLIC, pose, 0.5, 0.9, R_E, D_E, method="exact",
          note="exact: the chord of the arc, heading theta + dtheta/2")
    c.add(PUBLIC, pose, 0.5, 0.5, R_E, D_E, method="exact",
          note="exact, driving straight (dtheta = 0): no division by zero")
    c.add(PUBLIC, np.array([[0.0, 0.0, 0.0], pose]), np.array([1.0, 0.5]), np.array([1.0, 0.9]),
          R_E, D_E, method="exact", note="a batch: N poses (N, 3) and N increments give N poses")
    c.add(PUBLIC, pose, 0.1, 0.1, R_E, D_E, method="runge-kutta",
          note="method must be 'euler', 'midpoint' or 'exact': raise ValueError for anything "
          "else")
    for _ in range(2):
        p = [*c.rng.normal(size=2), float(c.angles())]
        c.add("euler", p, *c.rng.uniform(-0.4, 0.4, 2), R_E, D_E)
    for _ in range(2):
        p = [*c.rng.normal(size=2), float(c.angles())]
        c.add("exact", p, *c.rng.uniform(-0.4, 0.4, 2), R_E, D_E, method="exact")
    c.add("edge", pose, 0.3, 0.3, R_E, D_E, method="exact",
          note="straight driving (dtheta = 0) with method='exact': no division by zero")
    c.add("edge", pose, -0.3, 0.3, R_E, D_E, method="exact", note="turning on the spot")
    c.add("edge", [0.0, 0.0, -7.0], 0.2, 0.4, R_E, D_E, note="a heading beyond -2 pi")
    c.add("batch", np.column_stack([c.rng.normal(size=(5, 2)), c.angles(5)]),
          *c.rng.uniform(-0.4, 0.4, (2, 5)), R_E, D_E, method="exact", points=2)
    c.add("errors", pose, 0.1, 0.1, R_E, D_E, method="rk4",
          note="method must be 'euler', 'midpoint' or 'exact': raise ValueError for anything else")
    for _ in range(2):
        p = [*c.rng.normal(size=2), float(c.angles())]
        c.add("midpoint", p, *c.rng.uniform(-0.4, 0.4, 2), R_E, D_E, method="midpoint",
              note="midpoint: a straight step of length ds along the heading theta + dtheta/2")


def _integrate_odometry(c):
    c.add(PUBLIC, [1.0, 1.0], [1.0, 1.0], 0.02, 0.05, note="N steps give N + 1 poses")
    c.add(PUBLIC, [0.2, 0.2, 0.2], [0.4, 0.4, 0.4], R_E, D_E, note="a left curve, exact arcs")
    c.add(PUBLIC, [0.1, 0.2, 0.3], [0.1, 0.2], 0.02, 0.05,
          note="dphi_l and dphi_r must have the same length: raise ValueError")
    n = 25
    c.add("random", *c.rng.uniform(0, 0.4, (2, n)), R_E, D_E)
    c.add("random", *c.rng.uniform(-0.4, 0.4, (2, n)), R_E, D_E, pose0=[0.5, -0.3, 2.0])
    c.add("euler", *c.rng.uniform(0, 0.4, (2, n)), R_E, D_E, method="euler")
    c.add("edge", np.full(10, 0.3), np.full(10, 0.3), R_E, D_E, note="straight driving")
    c.add("edge", np.full(10, -0.3), np.full(10, 0.3), R_E, D_E, note="turning on the spot")
    c.add("edge", np.full(40, 0.1), np.full(40, 0.5), R_E, D_E, pose0=[0.0, 0.0, -7.0],
          note="more than a full circle, starting at a heading beyond -2 pi")
    c.add("errors", [0.1, 0.2], [0.1], R_E, D_E,
          note="dphi_l and dphi_r must have the same length: raise ValueError")
    c.add("errors", [0.1, 0.2], [0.1, 0.3], R_E, D_E, method="rk4",
          note="method must be 'euler', 'midpoint' or 'exact': raise ValueError for anything else")
    c.add("midpoint", *c.rng.uniform(-0.4, 0.4, (2, n)), R_E, D_E, method="midpoint",
          pose0=[0.2, 0.1, 1.0], note="midpoint steps: heading theta + dtheta/2, length ds")


@cache
def _all_cases(name):
    questions = {}
    for q in assignment(name).questions:  # the registry, grader.questions
        questions[q.name] = []
        for part in q.names if q.kind == "function" else (q.name,):
            builder = _Cases(part)  # one random stream per function (or value question)
            globals()[q.builder](builder)
            for case in builder.cases:  # the registry's rule: where the points are
                case["points"] = case_points(q, case)
            questions[q.name] += builder.cases
    return number_cases(questions)


def all_cases(name):
    """``{question: [case, ...]}`` for the assignment ``name``: every graded question's public and
    hidden cases, with ids ``<question>-<n>``, points and a ``group`` each. Deterministic."""
    import copy
    return copy.deepcopy(_all_cases(name))


def cases_of(name, function):
    """The cases of one graded function (or value variable) of assignment ``name``, whichever
    question grades it (``elementary`` grades rotx, roty and rotz).

    >>> sorted({c["group"] for c in cases_of("rotations", "roty")})
    ['public', 'roty']
    """
    found = [c for cases in all_cases(name).values() for c in cases if c["function"] == function]
    if not found:
        raise ValueError(f"{name} grades no function or variable {function!r}")
    return found


# ----------------------------------------------------------------------------- value questions
# Questions whose answer is a number, a choice or a set of choices, not a function. Each builder
# computes its answer from the reference (or, for a definition, from the data that the prompt
# shows) and its wrong answers from grader.mistakes.VALUE_MISTAKES. A public case either checks
# the value (the answer is then in the student's files: practice) or only the form (the value is
# checked by the hidden cases alone, and no student file holds it).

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


def _right_handed(c):
    answer = {k for k, M in FRAMES.items() if R_.is_rotation(M)}
    c.value(PUBLIC, "right_handed", answer, FRAMES, points=9)


R_AB_DRAWN = np.array([[0.0, 0, -1], [-1, 0, 0], [0, 1, 0]])
"""^A_B R of the question R_AB_drawn: x_B = -y_A, y_B = z_A (given), z_B = x_B × y_B = -x_A."""


def _R_AB_drawn(c):
    answer = R_.rotation_from_axes(np.eye(3), R_AB_DRAWN.T)  # rows: B's axes in A
    c.value(PUBLIC, "R_AB_drawn", answer, form={"type": "matrix", "shape": [3, 3]})
    c.value("value", "R_AB_drawn", answer, answer, points=8, compare=dict(TOLERANCE_HAND))


TOLERANCE_HAND = {"how": "allclose", "rtol": 1e-3, "atol": 1e-6}
"""Answers a student may compute by hand: three significant digits."""

SEQUENCE = (("moving", "x", np.pi / 2), ("moving", "z", np.pi), ("fixed", "y", np.pi / 2))
"""The turns of the sequence question, in order: (axes, axis, angle), starting from {S}."""


def _sequence(c):
    c.value(PUBLIC, "R_sequence", None, form={"type": "matrix", "shape": [3, 3]})
    c.value("R_sequence", "R_sequence", R_.turn_sequence(SEQUENCE), SEQUENCE, points=8,
            compare=dict(TOLERANCE_HAND))


RPY_R1 = R_.rpy(0.7, -0.4, 2.3)
RPY_LOCKED = R_.rpy(0.3, -np.pi / 2, 0.9)
"""The matrices of the rpy_angles question (the prompt prints them to 6 decimals)."""
GIMBAL_OPTIONS = {"A": "the roll alone", "B": "the yaw alone", "C": "roll + yaw",
                  "D": "yaw - roll", "E": "roll and yaw, each"}
"""What the locked matrix determines: the options of gimbal_determined (the answer is C)."""


def _rpy_angles(c):
    c.value(PUBLIC, "rpy_R1", None, form={"type": "numbers", "length": 3})
    c.value(PUBLIC, "gimbal_determined", None, form={"type": "choice",
                                                      "options": sorted(GIMBAL_OPTIONS)})
    c.value(PUBLIC, "gimbal_value", None, form={"type": "number"})
    c.value("rpy_R1", "rpy_R1", R_.rpy_angles(RPY_R1), RPY_R1, points=5,
            compare=dict(TOLERANCE_HAND, angle_index=[0, 1, 2]))
    c.value("gimbal_determined", "gimbal_determined", "C", GIMBAL_OPTIONS, points=3)
    c.value("gimbal_value", "gimbal_value", R_.rpy_angles(RPY_LOCKED)[2], RPY_LOCKED, points=2,
            compare=dict(TOLERANCE_HAND, angles=True))


AXIS_ANGLE_R3 = R_.rodrigues(np.array([2.0, -3.0, 6.0]) / 7, 2.1)
"""The matrix of the axis_angle_of question (printed to 6 decimals in the prompt)."""


def _axis_angle_of(c):
    c.value(PUBLIC, "angle_R3", None, form={"type": "number"})
    c.value(PUBLIC, "axis_R3", None, form={"type": "numbers", "length": 3})
    axis, angle = R_.axis_angle(AXIS_ANGLE_R3)
    c.value("angle_R3", "angle_R3", float(angle), AXIS_ANGLE_R3, points=4,
            compare=dict(TOLERANCE_HAND))
    c.value("axis_R3", "axis_R3", axis, AXIS_ANGLE_R3, points=4, compare=dict(TOLERANCE_HAND))

T_AB_GIVEN = np.array([[0.0, -1, 0, 2], [1, 0, 0, 1], [0, 0, 1, 0.5], [0, 0, 0, 1]])
"""T_AB of the question origins (a quarter turn about z, then p = (2, 1, 0.5))."""


def _origins(c):
    from solutions import transforms
    numbers = {"type": "numbers", "length": 3}
    c.value(PUBLIC, "origin_B_in_A", None, form=numbers)
    c.value(PUBLIC, "origin_A_in_B", None, form=numbers)
    c.value("origin_B_in_A", "origin_B_in_A", transforms.transform_point(T_AB_GIVEN, [0, 0, 0]),
            T_AB_GIVEN, points=4, compare=dict(TOLERANCE_HAND))
    c.value("origin_A_in_B", "origin_A_in_B", transforms.invert_transform(T_AB_GIVEN)[:3, 3],
            T_AB_GIVEN, points=5, compare=dict(TOLERANCE_HAND))


ROBOTS = {  # (robot DoF, task DoF, task DoF counting position only)
    "A": (2, 2, 2),  # planar 2R arm: tip at a point in the plane
    "B": (3, 2, 2),  # planar 3R arm: tip at a point in the plane
    "C": (3, 3, 2),  # planar 3R arm: tip position and orientation in the plane
    "D": (6, 6, 3),  # 6R arm: gripper pose in space
    "E": (6, 3, 3),  # 6R arm: tip at a point in space, any orientation
    "F": (7, 6, 3),  # human arm, shoulder to wrist: hand pose in space
}
"""The robot-and-task pairs of the redundant question."""

DOF_HUMAN_ARM = 3 + 1 + 3
"""Shoulder (ball joint) 3, elbow 1, forearm twist and wrist 3: the chapter's count."""


def _dof(c):
    c.value(PUBLIC, "dof_human_arm", None, form={"type": "count", "low": 0, "high": 50})
    c.value(PUBLIC, "redundant", None, form={"type": "choices", "options": sorted(ROBOTS)})
    c.value("human", "dof_human_arm", DOF_HUMAN_ARM, points=3)
    c.value("redundant", "redundant", {k for k, (n, task, _) in ROBOTS.items() if n > task},
            ROBOTS, points=8)


IK_EXAMPLE = (np.array([1.2, 1.6, 0.1]), np.array([0.5, 0.0, 0.2]))
IK_TARGETS = (np.array([0.0, 0.24, -0.9, 1.5, 0.0, 0.3]), np.array([1.6, 0.32, 0.6, 1.0, -0.5, 0.1]))
"""Targets (px, py) of the ik_solutions questions, for the arm l1 = 1, l2 = 0.6 (L1, L2)."""


def _ik_count(px, py):
    """How many joint configurations reach each target: the reference IK's distinct branches."""
    from solutions import arm2r
    out = []
    for x, y in zip(px, py):
        try:
            down, up = (np.array(arm2r.ik_2r(x, y, L1, L2, elbow)) for elbow in ("down", "up"))
        except ValueError:  # out of reach
            out.append(0.0)
            continue
        same = abs(np.sin((down[1] - up[1]) / 2)) < 1e-6  # the branches coincide at |cos q2| = 1
        out.append(1.0 if same else 2.0)
    return np.array(out)


def _ik_solutions(c):
    c.value(PUBLIC, "ik_solutions_example", _ik_count(*IK_EXAMPLE), (*IK_EXAMPLE, L1, L2),
            mistakes="ik_solutions", points=2)
    c.value(PUBLIC, "ik_solutions", None, form={"type": "numbers", "length": len(IK_TARGETS[0])})
    c.value("targets", "ik_solutions", _ik_count(*IK_TARGETS), (*IK_TARGETS, L1, L2), points=8)


ARMS = {  # (arm, first joint's value, second joint's value) of the singular question
    "A": ("2R", 0.0, 0.0),
    "B": ("2R", 0.0, np.pi / 2),
    "C": ("2R", 1.2, np.pi),
    "D": ("2R", 0.7, 2 * np.pi),
    "E": ("RP", 0.0, 0.8),
    "F": ("RP", 1.0, 0.0),
    "G": ("RP", np.pi / 2, 0.5),
}
"""The configurations of the singular question: the 2R arm (l1 = 1, l2 = 0.6) at (q1, q2), and
the RP arm at (q1, d), whose tip is at (d cos q1, d sin q1)."""


def _rp_jacobian(q1, d):
    """d(px, py) / d(q1, d) of the RP arm, by central differences of its tip (an oracle that
    shares no formula with the chapter's 2R Jacobian)."""
    def tip(a, b):
        return np.array([b * np.cos(a), b * np.sin(a)])
    h = 1e-6
    return np.column_stack([(tip(q1 + h, d) - tip(q1 - h, d)) / (2 * h),
                            (tip(q1, d + h) - tip(q1, d - h)) / (2 * h)])


def _is_singular(arm, a, b):
    from solutions import arm2r
    if arm == "2R":
        return bool(arm2r.is_singular_2r(a, b, L1, L2))
    return abs(np.linalg.det(_rp_jacobian(a, b))) < 1e-6


def _singular(c):
    c.value(PUBLIC, "singular", None, form={"type": "choices", "options": sorted(ARMS)})
    c.value("singular", "singular", {k for k, arm in ARMS.items() if _is_singular(*arm)}, ARMS,
            points=8)


RATES_P_DOT = (0.0, 0.1)
RATES_AT = {"rates_bent": (0.2, 1.6), "rates_near": (0.2, 0.05)}
"""Tip velocity (m/s) and configurations (q1, q2) of the joint_rates question (arm L1, L2)."""


def _joint_rates(c):
    from solutions import arm2r
    for variable in RATES_AT:
        c.value(PUBLIC, variable, None, form={"type": "numbers", "length": 2})
    for variable, q in RATES_AT.items():
        c.value(variable, variable, arm2r.joint_rates_2r(*q, L1, L2, RATES_P_DOT),
                (*q, L1, L2, RATES_P_DOT), mistakes="joint_rates", points=4,
                compare=dict(TOLERANCE_HAND))


MECHANISMS = {  # (space, bodies with the ground, joints) of the mobility question
    "four-bar": ("planar", 4, "RRRR"),
    "slider-crank": ("planar", 4, "RRRP"),
    "five-bar": ("planar", 5, "RRRRR"),
    "3-RPR": ("planar", 8, "RPR" * 3),
    "Stewart-Gough (6-UPS)": ("spatial", 14, "UPS" * 6),
}
"""The mechanisms of the mobility question, in the order of its list."""


def _mobility(c):
    from solutions.mobility import grubler
    c.value(PUBLIC, "mobility", None, form={"type": "numbers", "length": len(MECHANISMS)})
    c.value("mobility", "mobility", [grubler(*m) for m in MECHANISMS.values()],
            list(MECHANISMS.values()), points=10)


CONSTRAINTS = {  # what kind of constraint each option of the holonomic question is
    "A": "position",       # 2R arm with its tip held at a fixed point: an equation on q1, q2
    "B": "nonintegrable",  # e-puck: no sideways motion, y_dot_R = 0
    "C": "integrable",     # wheel on a straight rail without slipping: x_dot = r phi_dot
    "D": "nonintegrable",  # car: no sideways sliding
    "E": "position",       # bead on a circular wire: x^2 + y^2 = R^2
    "F": "integrable",     # e-puck heading: theta_dot = r (phi_dot_r - phi_dot_l) / d
}
"""The constraints of the holonomic question: holonomic unless their velocity form does not
integrate to an equation on positions and angles."""


def _holonomic(c):
    c.value(PUBLIC, "holonomic", None, form={"type": "choices", "options": sorted(CONSTRAINTS)})
    c.value("holonomic", "holonomic", {k for k, v in CONSTRAINTS.items() if v != "nonintegrable"},
            CONSTRAINTS, points=9)


def _mobile_dof(c):
    count = {"type": "count", "low": 0, "high": 20}
    for robot in ("epuck", "car"):
        c.value(PUBLIC, f"dof_{robot}", None, form=count, points=0.5)
        c.value(PUBLIC, f"controls_{robot}", None, form=count, points=0.5)
    for robot in ("epuck", "car"):
        c.value(robot, f"dof_{robot}", 3, mistakes="dof_pose", points=2)  # x, y, heading
        c.value(robot, f"controls_{robot}", 2, mistakes="dof_control", points=2)


CIRCLE_EXAMPLE = (0.2, 0.1)
CIRCLE_HIDDEN = (-0.5, 0.05)
"""(signed radius in m, positive turning left; speed in m/s) of the circle_wheels questions."""


def _wheels_for(radius, v):
    """(phi_dot_l, phi_dot_r) for a circle: the reference forward map inverted (it is linear)."""
    from solutions import diffdrive
    M = np.column_stack([diffdrive.body_velocity(1.0, 0.0, R_E, D_E)[[0, 2]],
                         diffdrive.body_velocity(0.0, 1.0, R_E, D_E)[[0, 2]]])
    return np.linalg.solve(M, [v, v / radius])


def _circle_wheels(c):
    for variable, (radius, v), group, points in (("circle_wheels", CIRCLE_EXAMPLE, PUBLIC, 2),
                                                 ("circle_wheels_cw", CIRCLE_HIDDEN, "cw", 4)):
        if group != PUBLIC:
            c.value(PUBLIC, variable, None, form={"type": "numbers", "length": 2})
        c.value(group, variable, _wheels_for(radius, v), (v, v / radius, R_E, D_E),
                mistakes="circle_wheels", points=points, compare=dict(TOLERANCE_HAND))





L_TRICYCLE = 0.4
"""Wheelbase (m) of the tricycle of tricycle_velocity."""


def _tricycle_velocity(c):
    c.add(PUBLIC, 0.5, 0.0, L_TRICYCLE, note="the front wheel straight: straight ahead")
    c.add(PUBLIC, 0.5, 0.6, L_TRICYCLE)
    c.add(PUBLIC, np.array([0.5, -0.3]), np.array([0.6, 1.2]), L_TRICYCLE,
          note="arrays of N wheel speeds and angles give N rows [v, omega]")
    c.add(PUBLIC, 0.5, 0.6, 0.0, points=0.5, note="the wheelbase must be positive: ValueError")
    for v, alpha in zip(c.rng.uniform(-1, 1, 3), c.angles(3, -np.pi / 2, np.pi / 2)):
        c.add("random", float(v), float(alpha), L_TRICYCLE)
    c.add("edge", 0.3, np.pi / 2, L_TRICYCLE, note="the wheel turned across: a turn on the spot")
    c.add("edge", -0.4, -0.8, 1.2, note="backwards, steered right, a longer wheelbase")
    c.add("batch", c.rng.uniform(-1, 1, 4), c.angles(4, -1.5, 1.5), L_TRICYCLE, points=0.5)


ROWS = {  # the rows a(q) of the tricycle_constraints question: (what it is, a(theta, alpha, L))
    "A": ("rear no-slip", lambda th, a, L: [-np.sin(th), np.cos(th), 0.0]),
    "B": ("front no-slip", lambda th, a, L: [-np.sin(th + a), np.cos(th + a), L * np.cos(a)]),
    "C": ("forward motion", lambda th, a, L: [np.cos(th), np.sin(th), 0.0]),
    "D": ("front, turn left out", lambda th, a, L: [-np.sin(th + a), np.cos(th + a), 0.0]),
    "E": ("combination", lambda th, a, L: [np.sin(a) * np.cos(th), np.sin(a) * np.sin(th),
                                           -L * np.cos(a)]),
    "F": ("no turning", lambda th, a, L: [0.0, 0.0, 1.0]),
}
"""The options of tricycle_constraints; the answer is computed, not typed (see below)."""


def _holds_for_every_motion(row, samples=200):
    """True if ``a(q) . q_dot = 0`` on random tricycle motions of the reference."""
    from solutions.steered import tricycle_velocity
    rng = np.random.default_rng(7)
    for th, a, v, L in zip(*rng.uniform([-3, -1.5, -1, 0.2], [3, 1.5, 1, 2], (samples, 4)).T):
        speed, omega = tricycle_velocity(v, a, L)
        q_dot = [speed * np.cos(th), speed * np.sin(th), omega]
        if abs(np.dot(row(th, a, L), q_dot)) > 1e-9:
            return False
    return True


def _tricycle_constraints(c):
    kinds = {k: kind for k, (kind, _) in ROWS.items()}
    c.value(PUBLIC, "tricycle_constraints", None,
            form={"type": "choices", "options": sorted(ROWS)})
    c.value("tricycle_constraints", "tricycle_constraints",
            {k for k, (_, row) in ROWS.items() if _holds_for_every_motion(row)}, kinds, points=6)
    c.value(PUBLIC, "tricycle_holonomic", None, form={"type": "count", "low": 0, "high": 6})
    c.value("tricycle_holonomic", "tricycle_holonomic", 0, kinds, points=3)  # chapter's argument


TRICYCLE_TRACE = ((0.5, 0.0, 2.0), (0.5, np.pi / 2, 1.0), (0.5, 0.0, 2.0))
TRICYCLE_L = 0.5
"""The tricycle_trace question: (front wheel speed m/s, steering angle rad, seconds) per
segment, from the pose (0, 0, 0), wheelbase 0.5 m."""


def _tricycle_trace(c):
    c.value(PUBLIC, "tricycle_trace", None, form={"type": "numbers", "length": 3})
    from solutions.steered import tricycle_trace
    c.value("tricycle_trace", "tricycle_trace", tricycle_trace(TRICYCLE_TRACE, TRICYCLE_L)[-1],
            (TRICYCLE_TRACE, TRICYCLE_L), points=8, compare=dict(TOLERANCE_HAND, angle_index=[2]))


# ----------------------------------------------------------------------------- lecture examples
# Function questions on the lecture's worked examples: compose and invert its rotations, chain
# world -> robot -> camera and back, odometry from encoder readings, calibrating r and d.

R_SB = np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])
R_BC = np.array([[0.0, 0, -1], [0, 1, 0], [1, 0, 0]])
"""The lecture's ^S_B R and ^B_C R (its ^S_C R = ^S_B R ^B_C R example)."""


def _compose(c):
    c.add(PUBLIC, R_SB, R_BC, note="the lecture's example: R_SC = R_SB @ R_BC")
    c.add(PUBLIC, R_.rotz(0.3), R_.rotx(0.5))
    c.add(PUBLIC, np.stack([R_.rotz(0.3), R_.rotx(0.5)]), np.stack([R_.roty(0.2), R_.rotz(-1.0)]),
          note="a batch: (N, 3, 3) and (N, 3, 3) compose pairwise")
    c.add(PUBLIC, np.eye(2), np.eye(3), note="a 2x2 and a 3x3 rotation do not compose: raise "
          "ValueError")
    for _ in range(3):
        c.add("random", c.rotation(), c.rotation())
    c.add("random", R_.rot2d(c.angles()), R_.rot2d(c.angles()), note="planar rotations too")
    c.add("edge", np.eye(3), R_BC, note="composing with the identity changes nothing")
    c.add("batch", np.stack([c.rotation() for _ in range(4)]),
          np.stack([c.rotation() for _ in range(4)]), points=2,
          note="batches (N, 3, 3) compose pairwise: shape (N, 3, 3)")
    c.add("batch", R_SB, np.stack([c.rotation() for _ in range(3)]), points=2,
          note="one R_AB with N matrices R_BC gives N matrices")
    c.add("errors", np.eye(2), np.eye(3), note="a 2x2 and a 3x3 rotation do not compose")


def _invert_rotation(c):
    c.add(PUBLIC, R_SB, note="the lecture's R_SB: its inverse is R_BS")
    c.add(PUBLIC, R_.rot2d(0.5))
    c.add(PUBLIC, np.stack([R_.rotz(0.3), R_.rotx(-1.2)]), note="a batch (N, 3, 3) gives N inverses")
    c.add(PUBLIC, 2 * np.eye(3), note="not a rotation: refuse it with ValueError")
    for _ in range(3):
        c.add("random", c.rotation())
    c.add("edge", R_SB @ R_BC, note="the inverse of R_SC is R_CS = R_BC^T R_SB^T")
    c.add("batch", np.stack([c.rotation() for _ in range(4)]), points=2)
    c.add("errors", 2 * np.eye(3), note="not a rotation: refuse it with ValueError")
    c.add("errors", np.diag([1.0, -1.0, 1.0]), note="a reflection is not a rotation either")


def _pose(R, p):
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, p
    return T


T_WR_EX = _pose(R_.rotz(np.pi / 2), [1.0, 2.0, 0.0])
T_RC_EX = _pose(np.eye(3), [0.03, 0.0, 0.02])
"""Public example: the robot at (1, 2) facing +y; its camera 3 cm ahead, 2 cm up."""


def _chain_cases(c, point_of):
    """Cases of camera_to_world / world_to_camera; ``point_of(T_WR, T_RC, p_C)`` is the point
    each is given (the camera point itself, or its world coordinates)."""
    c.add(PUBLIC, T_WR_EX, T_RC_EX, point_of(T_WR_EX, T_RC_EX, [0.1, 0.0, 0.0]),
          note="a point 10 cm in front of the camera: this camera's axes are the robot's, and it "
          "looks along its own +x, the robot's forward +x")
    camera_down = _pose(R_.roty(np.pi / 2), [0.03, 0.0, 0.05])
    c.add(PUBLIC, T_WR_EX, camera_down, point_of(T_WR_EX, camera_down, [0.0, 0.0, 0.2]),
          note="a camera turned by roty(pi/2), looking down: its x axis (the way it looks) is the "
          "robot's -z, its y the robot's y, its z the robot's +x; the point, 20 cm along the "
          "camera's z, is 20 cm ahead of the camera, not below it")
    c.add(PUBLIC, T_WR_EX, T_RC_EX, point_of(T_WR_EX, T_RC_EX, [[0.1, 0.0, 0.0], [0.0, 0.2, 0.0]]),
          note="a batch: N points as rows (N, 3) give N points")
    c.add(PUBLIC, T_WR_EX, np.diag([1.0, 1.0, -1.0, 1.0]), [0.1, 0.0, 0.0],
          note="the rotation block of T_RC must be a rotation: refuse a reflection (ValueError)")
    for _ in range(3):
        T_WR = _pose(R_.rotz(c.angles()), [*c.rng.normal(size=2), 0.0])
        T_RC = _pose(c.rotation(), c.rng.normal(0, 0.05, 3))
        c.add("random", T_WR, T_RC, point_of(T_WR, T_RC, c.rng.normal(size=3)))
    c.add("edge", np.eye(4), T_RC_EX, point_of(np.eye(4), T_RC_EX, [0.0, 0.0, 0.0]),
          note="the robot at the origin, the camera's own origin")
    points = c.rng.normal(size=(5, 3))
    c.add("batch", T_WR_EX, camera_down, point_of(T_WR_EX, camera_down, points), points=2,
          note="N points as rows (N, 3) give N points")
    c.add("errors", T_WR_EX, np.diag([1.0, 1.0, -1.0, 1.0]), [0.1, 0.0, 0.0],
          note="the rotation block of T_RC must be a rotation (a reflection is refused)")
    c.add(PUBLIC, T_WR_EX, np.diag([1.0, 1.0, 2.0, 1.0]), [0.1, 0.0, 0.0],
          note="a scaled block is no rotation either, though its det is +2: ValueError")
    sheared = np.eye(4)
    sheared[0, 1] = 0.3
    c.add("errors", T_WR_EX, sheared, [0.1, 0.0, 0.0],
          note="the rotation block of T_RC must be a rotation (a sheared block is refused)")


def _camera_to_world(c):
    _chain_cases(c, lambda T_WR, T_RC, p_C: np.asarray(p_C, float))


def _world_to_camera(c):
    from solutions import transforms
    _chain_cases(c, transforms.camera_to_world)


def _odometry_from_ticks(c):
    c.add(PUBLIC, [0, 500, 1000], [0, 500, 1000], 0.02, 0.05, note="straight: N readings give "
          "N poses, the first one pose0")
    c.add(PUBLIC, [0, 100, 200, 300], [0, 300, 600, 900], R_E, D_E, note="a left curve")
    c.add(PUBLIC, [0, 10, 20], [0, 10], R_E, D_E,
          note="ticks_l and ticks_r must have the same length: raise ValueError")
    for _ in range(2):
        tl, tr = np.cumsum(c.rng.integers(0, 60, (2, 30)), axis=1)
        c.add("random", tl, tr, R_E, D_E)
    tl, tr = np.cumsum(c.rng.integers(-40, 40, (2, 30)), axis=1)
    c.add("random", tl, tr, R_E, D_E, 1000, [0.3, -0.2, 2.5], note="from a given pose0")
    c.add("edge", np.full(5, 1234), np.full(5, 1234), R_E, D_E,
          note="readings that do not change: the robot stands still (the totals need not start at 0)")
    c.add("edge", np.arange(0, 500, 50), np.arange(0, -500, -50), R_E, D_E,
          note="turning on the spot")
    c.add("edge", np.arange(0, 4000, 400), np.arange(0, 4000, 400), R_E, D_E, 4000,
          note="another encoder: 4000 steps per revolution")
    c.add("errors", [0, 10, 20], [0, 10], R_E, D_E,
          note="ticks_l and ticks_r must have the same length: raise ValueError")


def _drive(r, d, straight, spin):
    """(distance, angle) that the model robot of radius r, axle d gives for these tick pairs."""
    from solutions import diffdrive
    phi = diffdrive.ticks_to_radians(np.asarray([straight, spin], float))
    return r * phi[0].sum() / 2, r * (phi[1, 1] - phi[1, 0]) / d


def _calibrate_drive(c):
    dist, angle = _drive(R_E, D_E, (1000, 1000), (-1000, 1000))
    c.add(PUBLIC, (1000, 1000), dist, (-1000, 1000), angle,
          note="one revolution straight, then 1000 steps back and forth")
    c.add(PUBLIC, (2000, 2000), 0.26, (-1500, 1500), np.radians(840.0))
    c.add(PUBLIC, (1000, 1000), 0.13, (-1000, 1000), -5.0,
          note="spin_ticks and angle turn opposite ways: raise ValueError")
    for _ in range(3):
        r, d = c.rng.uniform(0.019, 0.022), c.rng.uniform(0.05, 0.055)
        straight, spin = (int(n) for n in c.rng.integers(800, 4000, 2))
        dist, angle = _drive(r, d, (straight, straight), (-spin, spin))
        c.add("random", (straight, straight), dist, (-spin, spin), angle)
    dist, angle = _drive(R_E, D_E, (1990, 2010), (-1200, 1180))
    c.add("edge", (1990, 2010), dist, (-1200, 1180), angle,
          note="real drives: the wheels never count exactly alike")
    dist, angle = _drive(R_E, D_E, (1000, 1000), (1000, -1000))
    c.add("edge", (1000, 1000), dist, (1000, -1000), angle, note="a spin to the right (angle < 0)")
    c.add("edge", (4000, 4000), 0.5, (-4000, 4000), 10.0, 4000, note="4000 steps per revolution")
    c.add("errors", (1000, 1000), 0.13, (1000, -1000), 5.0,
          note="spin_ticks and angle turn opposite ways: raise ValueError")
    c.add("errors", (1000, 1000), 0.13, (0, 0), 1.0,
          note="a spin of no steps measures nothing: raise ValueError")
    c.add(PUBLIC, (1000, 1000), 0.13, (-1000, 1000), 0.0,
          note="a spin by no angle measures nothing: raise ValueError")


# ----------------------------------------------------------------------------- views of the registry

_BUILDERS = {f: globals()[q.builder] for a in ASSIGNMENTS.values() for q in a.questions
             if q.kind == "function" for f in q.names}
"""The cases builder of each graded function (a view of :mod:`grader.questions`)."""

VALUE_QUESTIONS = {a.name: [q.name for q in a.questions if q.kind == "value"]
                   for a in ASSIGNMENTS.values()}
"""The value questions of each assignment (a view of :mod:`grader.questions`)."""
