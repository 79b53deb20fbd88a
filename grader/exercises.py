"""The five exercises: where their masters live, and every graded case, public and hidden.

Each graded question is one graded function (named as in :data:`grader.cases.GRADED`). Its cases
come in *groups*; one group is one otter test (public tests: group ``"public"``, hidden tests:
``"random"``, ``"edge"``, ``"batch"``, ``"errors"``...), worth the sum of its cases' points.
Expected values and mistake values come from :func:`grader.cases.make_case`, so nothing here is
typed by hand except the inputs. Random inputs use fixed seeds: every call returns the same cases.

>>> cases = all_cases("rotations")
>>> sorted(cases) == sorted(GRADED["rotations"][1])
True
>>> [(c["id"], c["group"], c["hidden"]) for c in cases["rotz"][:2]]
[('rotz-1', 'public', False), ('rotz-2', 'public', False)]
"""

import zlib
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import numpy as np

from solutions import rotations as R_
from solutions.diffdrive import EPUCK

from .cases import GRADED, make_case, number_cases

ROOT = Path(__file__).resolve().parent.parent


@dataclass(frozen=True)
class Assignment:
    """One exercise: its name, its chapter folder under ``book/`` and its otter master."""

    name: str
    chapter: str

    @property
    def folder(self):
        return ROOT / "book" / self.chapter

    @property
    def master(self):
        return self.folder / f"{self.name}-master.ipynb"


ASSIGNMENTS = {a.name: a for a in (Assignment("frames", "02-frames"),
                                   Assignment("rotations", "03-rotations"),
                                   Assignment("transforms", "04-transforms"),
                                   Assignment("arm2r", "05-arm2r"),
                                   Assignment("odometry", "06-odometry"))}
"""The assignments by name, in chapter order."""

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
    """rot2d, rotx, roty, rotz: same kinds of inputs."""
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
          note="method must be 'euler' or 'exact': raise ValueError for anything else")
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
          note="method must be 'euler' or 'exact': raise ValueError for anything else")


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
          note="method must be 'euler' or 'exact': raise ValueError for anything else")


_BUILDERS = {
    "from_coords": _from_coords, "to_coords": _to_coords,
    "rot2d": _elementary, "rotx": _elementary, "roty": _elementary, "rotz": _elementary,
    "rotation_from_axes": _rotation_from_axes, "is_rotation": _is_rotation,
    "homogeneous": _homogeneous, "transform_point": _transform_point,
    "invert_transform": _invert_transform,
    "fk_2r": _fk_2r, "joint_positions_2r": _joint_positions_2r, "ik_2r": _ik_2r,
    "body_velocity": _body_velocity, "body_to_inertial": _body_to_inertial,
    "odometry_step": _odometry_step, "integrate_odometry": _integrate_odometry,
}


@cache
def _all_cases(name):
    questions = {}
    for function in GRADED[assignment(name).name][1]:
        builder = _Cases(function)
        _BUILDERS[function](builder)
        questions[function] = builder.cases
    return number_cases(questions)


def all_cases(name):
    """``{question: [case, ...]}`` for the assignment ``name``: every graded question's public and
    hidden cases, with ids ``<question>-<n>``, points and a ``group`` each. Deterministic."""
    import copy
    return copy.deepcopy(_all_cases(name))


def groups(cases):
    """The groups of a question's cases in order of appearance, with their total points.

    >>> groups(all_cases("frames")["to_coords"])
    [('public', 5.0, False), ('random', 4.0, True), ('edge', 1.0, True), ('batch', 4.0, True), ('errors', 3.0, True)]
    """
    out = {}
    for case in cases:
        points, hidden = out.get(case["group"], (0.0, case["hidden"]))
        out[case["group"]] = (points + float(case["points"]), hidden)
    return [(g, p, h) for g, (p, h) in out.items()]


_KINDS = {"random": "random inputs", "edge": "edge cases", "batch": "batches",
          "errors": "bad input (ValueError)", "euler": "method='euler'", "exact": "method='exact'"}


def pass_note(cases):
    """What a passed public test did and did not check (otter shows it as the success message).

    >>> pass_note(all_cases("frames")["to_coords"])  # doctest: +NORMALIZE_WHITESPACE
    'passed the 5 public cases; the hidden tests also check random inputs, edge cases, batches and
    bad input (ValueError)'
    """
    public = sum(not c["hidden"] for c in cases)
    kinds = [_KINDS.get(g, g) for g, _, hidden in groups(cases) if hidden]
    text = f"passed the {public} public case{'s' * (public != 1)}"
    if not kinds:
        return text
    listed = ", ".join(kinds[:-1]) + " and " + kinds[-1] if len(kinds) > 1 else kinds[0]
    return f"{text}; the hidden tests also check {listed}"
