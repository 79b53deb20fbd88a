"""The arm2r assignment: the planar 2R arm's forward and inverse kinematics, its Jacobian, the
planar 3R arm, and the counting questions (DoF, IK solutions, singularities, mobility).

Each question is one record at the end (:data:`ASSIGNMENT`): its case builder and its
mistakes, defined above it.
"""

import numpy as np

from solutions import arm2r, mobility

from .mistake import DEGREES_HINT, Mistake, letters, transposed
from .question import HEADING, PUBLIC, TOLERANCE, TOLERANCE_HAND, Assignment, function, values

L1, L2 = 1.0, 0.6
"""The links of the 2R arm of the function questions (m)."""
RATES = ("rates_bent", "rates_near")
"""The variables of the joint_rates question (see :data:`RATES_AT`)."""


def ik_residual(px, py, l1, l2, elbow="down"):
    """IK is graded by where the returned angles put the tip (the FK residual), not by the angles:
    the comparison carries the targets (rows [px, py]), the links and the elbow asked for.

    >>> ik_residual(1.0, 0.5, 1.0, 1.0)["target"]
    [1.0, 0.5]
    """
    plain = [float(a) if not hasattr(a, "tolist") else a.tolist() for a in (px, py, l1, l2)]
    target = np.stack(np.broadcast_arrays(*(np.asarray(a, float) for a in plain[:2])), -1)
    return {
        "how": "ik_2r",
        "angles": True,
        "target": target.tolist(),
        "l1": plain[2],
        "l2": plain[3],
        "elbow": elbow,
    }


# ----------------------------------------------------------------------------- mistakes


def _fk_q2_for_sum(q1, q2, l1, l2):
    q1, q2 = np.asarray(q1, float), np.asarray(q2, float)
    return np.stack(
        np.broadcast_arrays(
            l1 * np.cos(q1) + l2 * np.cos(q2), l1 * np.sin(q1) + l2 * np.sin(q2), q1 + q2
        ),
        axis=-1,
    )


def _fk_theta_q2(q1, q2, l1, l2):
    out = arm2r.fk_2r(q1, q2, l1, l2).copy()
    out[..., 2] = np.broadcast_to(q2, out[..., 2].shape)
    return out


def _joints_q2_for_sum(q1, q2, l1, l2):
    out = arm2r.joint_positions_2r(q1, q2, l1, l2).copy()
    elbow = out[..., 1, :]
    q2 = np.broadcast_to(np.asarray(q2, float), elbow.shape[:-1])
    out[..., 2, :] = elbow + np.stack([l2 * np.cos(q2), l2 * np.sin(q2)], axis=-1)
    return out


def _ik_other_branch(px, py, l1, l2, elbow="down", unreachable="raise"):
    return arm2r.ik_2r(px, py, l1, l2, "up" if elbow == "down" else "down", unreachable)


# ----------------------------------------------------------------------------- the planar 3R arm


def _fk_3r_variant(q1, q2, q3, l1, l2, l3, absolute=False, phi_q3=False, tool=True):
    """fk_3r with a mistake: joint angles used as ``absolute`` link directions, the tool angle
    taken as q3 alone (``phi_q3``), or the tool link left out (``tool`` False)."""
    q1, q2, q3 = (np.asarray(q, float) for q in (q1, q2, q3))
    a1, a2, a3 = (q1, q2, q3) if absolute else (q1, q1 + q2, q1 + q2 + q3)
    reach = l3 if tool else 0.0
    px = l1 * np.cos(a1) + l2 * np.cos(a2) + reach * np.cos(a3)
    py = l1 * np.sin(a1) + l2 * np.sin(a2) + reach * np.sin(a3)
    phi = q3 if phi_q3 or absolute else a3
    return np.stack(np.broadcast_arrays(px, py, phi), axis=-1)


def _ik_3r_variant(px, py, phi, l1, l2, l3, elbow="down", wrist=-1.0, q3_is_phi=False):
    """ik_3r with a mistake: the 2R target at ``p + wrist l3 (cos phi, sin phi)`` (right: -1;
    the tool tip itself: 0; the wrong side: +1), or q3 returned as phi (``q3_is_phi``)."""
    phi = np.asarray(phi, float)
    q1, q2 = arm2r.ik_2r(
        px + wrist * l3 * np.cos(phi), py + wrist * l3 * np.sin(phi), l1, l2, elbow
    )
    q3 = phi if q3_is_phi else np.pi - np.mod(np.pi - (phi - q1 - q2), 2 * np.pi)
    return np.stack(np.broadcast_arrays(q1, q2, q3), axis=-1)


def _jacobian_q2_for_sum(q1, q2, l1, l2):
    """The 2R Jacobian of a student whose link 2 points along q2 (not q1 + q2)."""
    q1, q2 = np.broadcast_arrays(np.asarray(q1, float), np.asarray(q2, float))
    return np.stack(
        [
            np.stack([-l1 * np.sin(q1) - l2 * np.sin(q2), -l2 * np.sin(q2)], -1),
            np.stack([l1 * np.cos(q1) + l2 * np.cos(q2), l2 * np.cos(q2)], -1),
        ],
        -2,
    )


def _swap_xy(out):
    return out[..., [1, 0, 2]] if out.shape[-1] == 3 else out[..., ::-1]


def _partial_degrees(ref):
    """One joint angle treated as degrees, the other not (a conversion applied to one only)."""
    return [
        Mistake(
            f"degrees ({q} only)",
            f"{q} was converted with np.radians/np.deg2rad (the "
            "other angle was not): all angles in code are radians already",
            lambda q1, q2, l1, l2, i=i: ref(
                *(np.radians(q) if j == i else q for j, q in enumerate((q1, q2))), l1, l2
            ),
        )
        for i, q in enumerate(("q1", "q2"))
    ]


def _ik_q1(direction):
    """ik_2r whose q1 uses ``direction(py, px)`` for the direction of the target, not atan2."""

    def wrong(px, py, l1, l2, elbow="down", unreachable="raise"):
        q1, q2 = arm2r.ik_2r(px, py, l1, l2, elbow, unreachable)
        px, py = np.asarray(px, float), np.asarray(py, float)
        with np.errstate(divide="ignore", invalid="ignore"):
            q1 = q1 - np.arctan2(py, px) + direction(py, px)
        return q1, q2

    return wrong


def _ik_q2(change):
    """ik_2r whose q2 is ``change(q2)`` (q1 computed from the right s2, c2)."""

    def wrong(*a, **k):
        q1, q2 = arm2r.ik_2r(*a, **k)
        return q1, change(q2)

    return wrong


def _ik_count_rule(px, py, l1, l2, boundary=1, inner=True):
    """Number of IK solutions by a (possibly wrong) rule: ``boundary`` solutions on a circle of
    the workspace's edge (0, 1 or 2), the inner circle ignored when ``inner`` is False."""
    dist = np.hypot(px, py)
    outer, hole = l1 + l2, abs(l1 - l2) if inner else -1.0
    on_edge = np.isclose(dist, outer, atol=1e-9) | np.isclose(dist, hole, atol=1e-9)
    inside = (dist < outer) & (dist > hole)
    return np.where(on_edge, boundary, np.where(inside, 2, 0)).astype(float)


MISTAKES = {
    "fk_2r": [
        Mistake(
            "angle sign",
            "the arm turns the wrong way: positive joint angles turn "
            "counter-clockwise (check the signs in front of the sines)",
            lambda q1, q2, l1, l2: arm2r.fk_2r(
                -np.asarray(q1, float), -np.asarray(q2, float), l1, l2
            ),
        ),
        Mistake(
            "link lengths missing",
            "the link lengths are missing: each link "
            "moves the tip by its length along its direction, not by 1",
            lambda q1, q2, l1, l2: arm2r.fk_2r(q1, q2, 1.0, 1.0),
        ),
        Mistake(
            "q2 for q1 + q2",
            "a joint turns everything after it: the second link's "
            "direction counts both joints' angles",
            _fk_q2_for_sum,
        ),
        Mistake(
            "theta = q2",
            "the tip's orientation is the second link's direction, which turns with both joints",
            _fk_theta_q2,
        ),
        Mistake(
            "l1 and l2 swapped",
            "l1 is the first link (from the base), l2 the second",
            lambda q1, q2, l1, l2: arm2r.fk_2r(q1, q2, l2, l1),
        ),
        Mistake(
            "degrees",
            DEGREES_HINT,
            lambda q1, q2, l1, l2: arm2r.fk_2r(np.radians(q1), np.radians(q2), l1, l2),
        ),
        *_partial_degrees(arm2r.fk_2r),
        Mistake(
            "q2 left out",
            "the second link's direction turns with both joints, and so does "
            "the tip's orientation: q2 is missing",
            lambda q1, q2, l1, l2: arm2r.fk_2r(q1, 0 * np.asarray(q2, float), l1, l2),
        ),
        Mistake(
            "sin and cos swapped",
            "px and py are swapped: px uses the cosines, py the sines",
            lambda *a: _swap_xy(arm2r.fk_2r(*a)),
        ),
    ],
    "joint_positions_2r": [
        Mistake(
            "q2 for q1 + q2",
            "a joint turns everything after it: the second link's direction counts both joints",
            _joints_q2_for_sum,
        ),
        Mistake(
            "l1 and l2 swapped",
            "l1 is the first link (from the base), l2 the second",
            lambda q1, q2, l1, l2: arm2r.joint_positions_2r(q1, q2, l2, l1),
        ),
        Mistake(
            "link lengths missing",
            "the link lengths are missing: the elbow is at "
            "l1 (cos q1, sin q1), not (cos q1, sin q1)",
            lambda q1, q2, l1, l2: arm2r.joint_positions_2r(q1, q2, 1.0, 1.0),
        ),
        Mistake(
            "degrees",
            DEGREES_HINT,
            lambda q1, q2, l1, l2: arm2r.joint_positions_2r(np.radians(q1), np.radians(q2), l1, l2),
        ),
        *_partial_degrees(arm2r.joint_positions_2r),
        Mistake(
            "sin and cos swapped",
            "x and y are swapped: x uses the cosines, y the sines",
            lambda *a: _swap_xy(arm2r.joint_positions_2r(*a)),
        ),
    ],
    "ik_2r": [
        Mistake(
            "other elbow",
            "you returned the other elbow branch: elbow='down' has q2 >= 0, elbow='up' has q2 <= 0",
            _ik_other_branch,
        ),
        Mistake(
            "degrees",
            "the joint angles came back in degrees; return radians (do not "
            "call np.degrees/np.rad2deg)",
            lambda *a, **k: tuple(np.degrees(q) for q in arm2r.ik_2r(*a, **k)),
        ),
        Mistake(
            "atan for atan2",
            "np.arctan of a ratio loses the quadrant (it is off by pi "
            "when px < 0): numpy's two-argument arctangent keeps it",
            _ik_q1(lambda py, px: np.arctan(py / px)),
        ),
        Mistake(
            "atan2 arguments swapped",
            "np.arctan2 takes (y, x): the direction of the "
            "target is np.arctan2(py, px), not np.arctan2(px, py)",
            _ik_q1(lambda py, px: np.arctan2(px, py)),
        ),
        Mistake(
            "atan for atan2 (q2)",
            "np.arctan of a ratio loses the quadrant of q2 (off "
            "by pi when cos q2 < 0): numpy's two-argument arctangent keeps it",
            _ik_q2(lambda q2: np.arctan(np.tan(q2))),
        ),
        Mistake(
            "atan2 arguments swapped (q2)",
            "np.arctan2 takes the sine first: the angle of (c2, s2) is np.arctan2(s2, c2)",
            _ik_q2(lambda q2: np.arctan2(np.cos(q2), np.sin(q2))),
        ),
    ],
    "jacobian_2r": [
        Mistake(
            "transpose",
            "column j of J is the tip's velocity when joint j alone turns at unit "
            "rate; your matrix has them as rows",
            transposed(arm2r.jacobian_2r),
        ),
        Mistake(
            "q2 for q1 + q2",
            "a joint turns everything after it: link 2's direction "
            "counts both joints' angles, so its terms depend on both",
            lambda q1, q2, l1, l2: _jacobian_q2_for_sum(q1, q2, l1, l2),
        ),
        Mistake(
            "derivative sign",
            "the derivative of cos is -sin: the px row carries the minus signs",
            lambda *a: arm2r.jacobian_2r(*a) * [[-1.0], [-1.0]],
        ),
        Mistake(
            "degrees",
            DEGREES_HINT,
            lambda q1, q2, l1, l2: arm2r.jacobian_2r(np.radians(q1), np.radians(q2), l1, l2),
        ),
    ],
    "fk_3r": [
        Mistake(
            "joint angles as link directions",
            "a joint turns everything after it, so a "
            "link's direction is not its own joint angle alone (the 2R chain's rule, one "
            "joint further)",
            lambda *a: _fk_3r_variant(*a, absolute=True),
        ),
        Mistake(
            "tool angle = q3",
            "the tool turns with every joint before it, not only with the last one",
            lambda *a: _fk_3r_variant(*a, phi_q3=True),
        ),
        Mistake(
            "tool link left out",
            "the pose asked for is the tool's, at the far end of the last link, not the wrist's",
            lambda *a: _fk_3r_variant(*a, tool=False),
        ),
        Mistake(
            "degrees",
            DEGREES_HINT,
            lambda q1, q2, q3, *a: arm2r.fk_3r(*(np.radians(q) for q in (q1, q2, q3)), *a),
        ),
    ],
    "ik_3r": [
        Mistake(
            "tool tip as the 2R target",
            "the first two links must bring joint 3 (the wrist) "
            "to its place, not the tool tip: the wrist is one tool length away from the tip",
            lambda *a, **k: _ik_3r_variant(*a, **k, wrist=0.0),
        ),
        Mistake(
            "wrist point on the wrong side",
            "the wrist point lies behind the tool tip, "
            "against the tool's direction phi, not ahead of it",
            lambda *a, **k: _ik_3r_variant(*a, **k, wrist=1.0),
        ),
        Mistake(
            "q3 = phi",
            "q3 is the wrist's angle relative to link 2; phi is the tool's "
            "direction from x_0, which all three joints turn",
            lambda *a, **k: _ik_3r_variant(*a, **k, q3_is_phi=True),
        ),
        Mistake(
            "other elbow",
            "you returned the other elbow branch: elbow='down' has q2 >= 0, elbow='up' has q2 <= 0",
            lambda *a, elbow="down": arm2r.ik_3r(*a, elbow="up" if elbow == "down" else "down"),
        ),
        Mistake(
            "degrees",
            "the joint angles came back in degrees; return radians (do not call "
            "np.degrees/np.rad2deg)",
            lambda *a, **k: np.degrees(arm2r.ik_3r(*a, **k)),
        ),
    ],
    "dof_human_arm": [
        Mistake(
            "joints counted instead of DoF",
            "count the independent ways the joints turn: the "
            "shoulder is a ball joint, the elbow bends, the forearm twists, the wrist bends "
            "two ways",
            lambda data: 3,
        ),
        Mistake(
            "task DoF for robot DoF",
            "6 is what a hand pose in space needs (the task); "
            "the arm itself has more: count its joints' DoF",
            lambda data: 6,
        ),
    ],
    "redundant": [
        Mistake(
            "redundant only above 6",
            "redundancy compares the robot's DoF with the TASK's "
            "DoF, not with 6: a planar 3R arm placing a point (2 DoF) is redundant",
            lambda options: letters(options, lambda rt: rt[0] > 6),
        ),
        Mistake(
            "equal counts called redundant",
            "redundant means MORE robot DoF than the task "
            "needs (strictly): with as many as it needs, no DoF is spare",
            lambda options: letters(options, lambda rt: rt[0] >= rt[1]),
        ),
        Mistake(
            "orientation left out",
            "a task that fixes the orientation too needs those "
            "DoF: a pose in the plane is 3 (x, y, theta), a pose in space 6",
            lambda options: letters(options, lambda rt: rt[0] > rt[2]),
        ),
    ],
    "ik_solutions": [
        Mistake(
            "boundary counted as two",
            "on a circle of the workspace's edge the two elbow "
            "branches coincide (q2 = 0 or pi): one solution, not two",
            lambda t: _ik_count_rule(*t, boundary=2),
        ),
        Mistake(
            "boundary out of reach",
            "a target exactly on the outer or the inner circle "
            "of the workspace is reachable, with the arm stretched or folded: one solution, "
            "not none",
            lambda t: _ik_count_rule(*t, boundary=0),
        ),
        Mistake(
            "inner circle forgotten",
            "the workspace is a ring: a target too close to the base is out of reach too",
            lambda t: _ik_count_rule(*t, inner=False),
        ),
    ],
    "singular": [
        Mistake(
            "the base angle decides",
            "the first joint turns the whole arm rigidly: it "
            "changes where the arm points, never whether the joints can move the tip in "
            "every direction",
            lambda arms: letters(arms, lambda a: abs(np.sin(a[1])) < 1e-9),
        ),
        Mistake(
            "only 0 and pi themselves",
            "angles are periodic: a joint angle of 2 pi is the same shape as 0",
            lambda arms: letters(
                arms,
                lambda a: (
                    (a[0] == "2R" and min(abs(a[2]), abs(abs(a[2]) - np.pi)) < 1e-9)
                    or (a[0] == "RP" and abs(a[2]) < 1e-9)
                ),
            ),
        ),
        Mistake(
            "the RP arm judged by the 2R rule",
            "the RP arm has its own Jacobian: derive it "
            "from its forward kinematics; what makes it singular is not where the 2R arm's "
            "singularities are",
            lambda arms: letters(
                arms, lambda a: abs(np.sin(a[2] if a[0] == "2R" else a[1])) < 1e-9
            ),
        ),
    ],
    "joint_rates": [
        Mistake(
            "J instead of its inverse",
            "J maps joint rates to tip velocities; here the tip "
            "velocity is given and the joint rates are wanted",
            lambda t: arm2r.jacobian_2r(*t[:4]) @ np.asarray(t[4], float),
        ),
        Mistake(
            "Jacobian transposed",
            "the columns of J are the tip velocities of each joint "
            "moving alone; built by rows, it is the transpose",
            lambda t: np.linalg.solve(arm2r.jacobian_2r(*t[:4]).T, np.asarray(t[4], float)),
        ),
        Mistake(
            "degrees per second",
            "joint rates in rad/s, as every angle in code is in radians",
            lambda t: np.degrees(arm2r.joint_rates_2r(*t)),
        ),
    ],
    "mobility": [
        Mistake(
            "joints counted as DoF",
            "in a closed chain the joints do not move independently: "
            "each loop takes freedoms away; count bodies and joints with Grübler's formula",
            lambda ms: [len(j) for _, _, j in ms],
        ),
        Mistake(
            "ground forgotten",
            "the ground is one of the N bodies of Grübler's formula, though it does not move",
            lambda ms: [
                mobility.grubler(space, n, j) - mobility.SPACE[space] for space, n, j in ms
            ],
        ),
        Mistake(
            "planar m for a spatial mechanism",
            "a free rigid body in space has 6 DoF, not 3: "
            "m depends on the space the mechanism moves in",
            lambda ms: [mobility.grubler("planar", n, j) for _, n, j in ms],
        ),
        Mistake(
            "every joint one freedom",
            "a universal joint leaves 2 freedoms and a spherical joint 3, not 1",
            lambda ms: [mobility.grubler(space, n, "R" * len(j)) for space, n, j in ms],
        ),
    ],
}
"""The catalogue of this assignment: wrong versions of its functions, wrong answers to its
value questions (``wrong(data)``, the data its builder computes the answer from)."""


# ----------------------------------------------------------------------------- cases


def _arm_inputs(cases, public_note):
    cases.add(PUBLIC, 0.0, np.pi / 2, 1.0, 0.5, note=public_note)
    cases.add(PUBLIC, np.pi / 4, np.pi / 3, L1, L2)
    cases.add(
        PUBLIC,
        np.array([0.0, np.pi / 4]),
        np.array([np.pi / 2, np.pi / 3]),
        L1,
        L2,
        note="arrays of N joint angles give a batch (leading axis N)",
    )
    cases.add(PUBLIC, 0.0, 0.0, 1.0, 0.0, note="a link length must be positive: raise ValueError")
    for q1, q2 in cases.angles((3, 2)):
        cases.add("random", float(q1), float(q2), L1, L2)
    cases.add("edge", 0.4, 0.0, L1, L2, note="q2 = 0: the arm stretched out")
    cases.add("edge", 0.4, np.pi, L1, L2, note="q2 = pi: the arm folded back")
    cases.add("edge", -0.8, -1.1, 0.7, 1.3, note="negative angles; l2 longer than l1")
    cases.add("edge", 7.0, -6.5, L1, L2, note="angles beyond 2 pi")
    cases.add(
        "batch",
        cases.angles(6),
        cases.angles(6),
        L1,
        L2,
        points=2,
        note="arrays of N joint angles give a batch (leading axis N)",
    )
    cases.add("errors", 0.1, 0.2, -1.0, L2, note="a link length must be positive: raise ValueError")


def _fk_2r(cases):
    _arm_inputs(cases, "fk_2r returns [px, py, theta]")


def _joint_positions_2r(cases):
    _arm_inputs(cases, "rows: base, elbow, tip")


def _ik_2r(cases):
    cases.add(PUBLIC, 1.0, 0.5, 1.0, 0.5, note="elbow='down' is the branch with q2 >= 0")
    cases.add(PUBLIC, 0.2, 1.1, L1, L2, elbow="up")
    cases.add(PUBLIC, 3.0, 0.0, 1.0, 0.5, note="out of reach: raise ValueError")
    cases.add(
        PUBLIC,
        np.array([1.0, 0.2]),
        np.array([0.5, 1.1]),
        L1,
        L2,
        note="arrays px, py of N targets give arrays q1, q2 of N angles",
    )
    for (r, a), elbow in zip(
        np.column_stack([cases.rng.uniform(0.5, 1.55, 4), cases.angles(4)]),
        ["down", "up", "down", "up"],
    ):
        cases.add("random", float(r * np.cos(a)), float(r * np.sin(a)), L1, L2, elbow=elbow)
    cases.add("edge", 0.0, -1.2, L1, L2, note="a target straight below the base")
    cases.add("edge", -1.3, 0.4, L1, L2, elbow="up", note="a target behind the base (px < 0)")
    cases.add(
        "batch",
        *cases.rng.uniform(0.3, 0.9, (2, 5)),
        L1,
        L2,
        points=2,
        note="arrays px, py of N targets give arrays q1, q2 of N angles",
    )
    cases.add("errors", 0.1, 0.1, L1, L2, note="closer than |l1 - l2| is out of reach too")
    cases.add("errors", 2.0, 0.0, L1, L2, note="farther than l1 + l2 is out of reach")
    cases.add(
        "edge",
        L1 + L2,
        0.0,
        L1,
        L2,
        note="a target exactly on the outer boundary (rounding "
        "makes cos q2 a hair above 1: clip it to [-1, 1])",
    )
    cases.add(
        "edge",
        abs(0.7 - 1.3),
        0.0,
        0.7,
        1.3,
        note="a target exactly on the inner boundary "
        "(rounding makes cos q2 a hair below -1: clip it to [-1, 1])",
    )


def _jacobian_2r(cases):
    _arm_inputs(cases, "rows: px, py; columns: q1, q2")


L3 = 0.3
"""The tool link of the planar 3R arm of fk_3r and ik_3r (the 2R arm's links are L1, L2)."""


def _fk_3r(cases):
    """The planar 3R arm: a mechanism the chapter has not worked (its 2R chain is the method)."""
    cases.add(PUBLIC, 0.0, 0.0, 0.0, L1, L2, L3, note="the arm stretched along x_0")
    cases.add(PUBLIC, 0.3, 0.5, -0.4, L1, L2, L3)
    cases.add(
        PUBLIC,
        np.array([0.0, 0.3]),
        np.array([np.pi / 2, 0.5]),
        np.array([0.2, -0.4]),
        L1,
        L2,
        L3,
        note="arrays of N joint angles give N rows [px, py, phi]",
    )
    for q in cases.angles((3, 3)):
        cases.add("random", *map(float, q), L1, L2, L3)
    cases.add("edge", 2.0, 2.5, 2.0, 0.5, 0.8, 0.2, note="angles summing past 2 pi; l2 longest")
    cases.add("edge", 0.4, np.pi, 0.0, L1, L2, L3, note="the elbow folded back")
    cases.add(
        "batch", *cases.angles((3, 4)), L1, L2, L3, note="arrays of N joint angles give N rows"
    )
    cases.add(
        PUBLIC,
        0.1,
        0.2,
        0.3,
        L1,
        L2,
        0.0,
        points=0.5,
        note="a link length must be positive: raise ValueError",
    )


def _ik_3r(cases):
    """Tool poses reached by known configurations (so every target is reachable on its branch)."""
    from solutions.arm2r import fk_3r

    def pose(q1, q2, q3, l1=L1, l2=L2, l3=L3):
        return [float(v) for v in fk_3r(q1, q2, q3, l1, l2, l3)]

    cases.add(PUBLIC, L1 + L2 + L3, 0.0, 0.0, L1, L2, L3, note="the arm stretched along x_0")
    cases.add(
        PUBLIC, *pose(0.5, 2.0, -1.5), L1, L2, L3, note="elbow='down' is the branch with q2 >= 0"
    )
    cases.add(PUBLIC, *pose(0.6, -2.0, 1.9), L1, L2, L3, elbow="up")
    cases.add(
        PUBLIC,
        *np.array([pose(0.5, 2.0, -1.5), pose(1.0, 1.7, 0.4)]).T,
        L1,
        L2,
        L3,
        note="arrays px, py, phi of N tool poses give N rows [q1, q2, q3]",
    )
    for q, elbow in zip(cases.angles((4, 3)), ["down", "up", "down", "up"]):
        q[1] = abs(q[1]) * (1 if elbow == "down" else -1)
        cases.add("random", *pose(*q), L1, L2, L3, elbow=elbow)
    cases.add("edge", *pose(2.5, 1.0, 2.9), L1, L2, L3, note="a tool pose behind the base")
    cases.add(
        "edge",
        *pose(-0.7, 0.4, 0.0, 0.5, 0.8, 0.2),
        0.5,
        0.8,
        0.2,
        elbow="down",
        note="l2 longer than l1",
    )
    q = cases.angles((3, 4))
    q[1] = np.abs(q[1])
    cases.add(
        "batch",
        *np.array([pose(*k) for k in q.T]).T,
        L1,
        L2,
        L3,
        note="arrays px, py, phi of N tool poses give N rows [q1, q2, q3]",
    )
    cases.add(
        PUBLIC,
        2.5,
        0.0,
        0.0,
        L1,
        L2,
        L3,
        points=0.5,
        note="a tool pose out of reach: raise ValueError",
    )


ROBOTS = {  # (robot DoF, task DoF, task DoF counting position only)
    "A": (2, 2, 2),  # planar 2R arm: tip at a point in the plane
    "B": (3, 2, 2),  # planar 3R arm: tip at a point in the plane
    "C": (3, 3, 2),  # planar 3R arm: tip position and orientation in the plane
    "D": (6, 6, 3),  # 6R arm: gripper pose in space
    "E": (6, 3, 3),  # 6R arm: tip at a point in space, any orientation
    "F": (7, 6, 3),  # human arm, shoulder to wrist: hand pose in space
}
"""The robot-and-task pairs of the redundant question."""


ROBOTS_PRACTICE = {  # the same, for its practice (redundant_practice)
    "G": (4, 3, 2),  # planar 4R arm: tip position and orientation in the plane
    "H": (2, 3, 2),  # planar 2R arm: tip position and orientation in the plane
    "I": (3, 3, 3),  # 3R arm in space: tip at a point in space
    "J": (7, 3, 3),  # 7R arm: tip at a point in space, any orientation
    "K": (5, 6, 3),  # 5R arm: gripper pose in space
}


DOF_HUMAN_ARM = 3 + 1 + 3
"""Shoulder (ball joint) 3, elbow 1, forearm twist and wrist 3: the chapter's count."""


def _redundant(robots):
    return {k for k, (n, task, _) in robots.items() if n > task}


def _dof(cases):
    practice = ROBOTS_PRACTICE
    cases.practice("redundant_practice", _redundant(practice), practice, "redundant")
    cases.value(PUBLIC, "dof_human_arm", None, form={"type": "count", "low": 0, "high": 50})
    cases.value(PUBLIC, "redundant", None, form={"type": "choices", "options": sorted(ROBOTS)})
    cases.value("human", "dof_human_arm", DOF_HUMAN_ARM, points=3)
    cases.value(
        "redundant",
        "redundant",
        _redundant(ROBOTS),
        ROBOTS,
        points=8,
    )


IK_PRACTICE = (np.array([1.2, 1.6, 0.1]), np.array([0.5, 0.0, 0.2]))


IK_TARGETS = (
    np.array([0.0, 0.24, -0.9, 1.5, 0.0, 0.3]),
    np.array([1.6, 0.32, 0.6, 1.0, -0.5, 0.1]),
)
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


def _ik_solutions(cases):
    cases.practice(
        "ik_solutions_practice", _ik_count(*IK_PRACTICE), (*IK_PRACTICE, L1, L2), "ik_solutions"
    )
    cases.value(
        PUBLIC, "ik_solutions", None, form={"type": "numbers", "length": len(IK_TARGETS[0])}
    )
    cases.value("targets", "ik_solutions", _ik_count(*IK_TARGETS), (*IK_TARGETS, L1, L2), points=8)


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


ARMS_PRACTICE = {  # the same, for its practice (singular_practice)
    "H": ("2R", 0.5, -np.pi),
    "I": ("2R", 0.0, 0.3),
    "J": ("2R", np.pi / 2, np.pi / 2),
    "K": ("RP", 0.0, 0.3),
    "L": ("RP", 2.0, 0.0),
    "M": ("2R", 1.0, -2 * np.pi),
}


def _rp_jacobian(q1, d):
    """d(px, py) / d(q1, d) of the RP arm, by central differences of its tip (an oracle that
    shares no formula with the chapter's 2R Jacobian)."""

    def tip(a, b):
        return np.array([b * np.cos(a), b * np.sin(a)])

    h = 1e-6
    return np.column_stack(
        [(tip(q1 + h, d) - tip(q1 - h, d)) / (2 * h), (tip(q1, d + h) - tip(q1, d - h)) / (2 * h)]
    )


def _is_singular(arm, a, b):
    from solutions import arm2r

    if arm == "2R":
        return bool(arm2r.is_singular_2r(a, b, L1, L2))
    return abs(np.linalg.det(_rp_jacobian(a, b))) < 1e-6


def _singular_letters(arms):
    return {k for k, arm in arms.items() if _is_singular(*arm)}


def _singular(cases):
    practice = ARMS_PRACTICE
    cases.practice("singular_practice", _singular_letters(practice), practice, "singular")
    cases.value(PUBLIC, "singular", None, form={"type": "choices", "options": sorted(ARMS)})
    cases.value("singular", "singular", _singular_letters(ARMS), ARMS, points=8)


RATES_P_DOT = (0.0, 0.1)


RATES_AT = {"rates_bent": (0.2, 1.6), "rates_near": (0.2, 0.05)}
"""Tip velocity (m/s) and configurations (q1, q2) of the joint_rates question (arm L1, L2)."""


RATES_PRACTICE = (0.5, 1.0, L1, L2, (0.1, 0.0))
"""Its practice: (q1, q2, l1, l2, tip velocity)."""


def _joint_rates(cases):
    from solutions import arm2r

    cases.practice(
        "rates_practice",
        arm2r.joint_rates_2r(*RATES_PRACTICE),
        RATES_PRACTICE,
        "joint_rates",
        dict(TOLERANCE_HAND),
    )
    for variable in RATES_AT:
        cases.value(PUBLIC, variable, None, form={"type": "numbers", "length": 2})
    for variable, q in RATES_AT.items():
        cases.value(
            variable,
            variable,
            arm2r.joint_rates_2r(*q, L1, L2, RATES_P_DOT),
            (*q, L1, L2, RATES_P_DOT),
            mistakes="joint_rates",
            points=4,
            compare=dict(TOLERANCE_HAND),
        )


MECHANISMS = {  # (space, bodies with the ground, joints) of the mobility question
    "four-bar": ("planar", 4, "RRRR"),
    "slider-crank": ("planar", 4, "RRRP"),
    "five-bar": ("planar", 5, "RRRRR"),
    "3-RPR": ("planar", 8, "RPR" * 3),
    "Stewart-Gough (6-UPS)": ("spatial", 14, "UPS" * 6),
}
"""The mechanisms of the mobility question, in the order of its list."""


MECHANISMS_PRACTICE = {  # the same, for its practice (mobility_practice)
    "six-bar": ("planar", 6, "R" * 7),
    "3-RPS": ("spatial", 8, "RPS" * 3),
}


def _mobility(cases):
    from solutions.mobility import grubler

    practice = list(MECHANISMS_PRACTICE.values())
    cases.practice("mobility_practice", [grubler(*m) for m in practice], practice, "mobility")
    cases.value(PUBLIC, "mobility", None, form={"type": "numbers", "length": len(MECHANISMS)})
    cases.value(
        "mobility",
        "mobility",
        [grubler(*m) for m in MECHANISMS.values()],
        list(MECHANISMS.values()),
        points=10,
    )


ASSIGNMENT = Assignment(
    "arm2r",
    "05-arm2r",
    arm2r,
    (
        function("fk_2r", _fk_2r, HEADING, components=("px", "py", "theta"), mistakes=MISTAKES),
        function(
            "joint_positions_2r",
            _joint_positions_2r,
            item_ndim=2,
            components=("x", "y"),
            rows=("base", "elbow", "tip"),
            mistakes=MISTAKES,
        ),
        function("ik_2r", _ik_2r, components=("q1", "q2"), per_case=ik_residual, mistakes=MISTAKES),
        values("dof", ["redundant_practice", "dof_human_arm", "redundant"], _dof, MISTAKES),
        values(
            "ik_solutions",
            ["ik_solutions_practice", "ik_solutions"],
            _ik_solutions,
            mistakes=MISTAKES,
        ),
        function("jacobian_2r", _jacobian_2r, item_ndim=2, mistakes=MISTAKES),
        function(
            "fk_3r",
            _fk_3r,
            HEADING,
            components=("px", "py", "phi"),
            asks="apply",
            mistakes=MISTAKES,
        ),
        function(
            "ik_3r",
            _ik_3r,
            dict(TOLERANCE, angle_index=[0, 1, 2]),
            components=("q1", "q2", "q3"),
            asks="apply",
            mistakes=MISTAKES,
        ),
        values("singular", ["singular_practice", "singular"], _singular, MISTAKES),
        values(
            "joint_rates",
            ["rates_practice", *RATES],
            _joint_rates,
            mistakes=MISTAKES,
            keys=("joint_rates",),
        ),
        values("mobility", ["mobility_practice", "mobility"], _mobility, MISTAKES),
    ),
)
