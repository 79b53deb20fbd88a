"""The graded questions, one record each, and what is derived from them.

A question is what ``grader.check("<name>")`` runs and what the gradebook has a column for. Its
*kind* is ``"function"`` (the student writes one or more functions; cases call them) or
``"value"`` (the student assigns one or more variables; cases read them: see
:mod:`kinlab.checks`). A :class:`Question` names the functions or variables the student writes,
the builder of its cases in :mod:`grader.exercises` and, for a function, how its results are
compared and named (tolerance, entry names, steps, per-case entries such as the IK residual's
target); its mistakes are looked up in the catalogue of :mod:`grader.mistakes` by the names it
asks for (:attr:`Question.mistakes`, through which the cases of a function get theirs; a value
case may name a shared entry, such as ``dof_pose``) and its points come from its cases. Adding
a question is one :class:`Question` here, its builder, its mistakes and its master cell;
``tests/test_questions.py`` proves that they agree.

The older per-module tables are views of :data:`ASSIGNMENTS`: ``exercises.ASSIGNMENTS`` (this
dict), ``exercises._BUILDERS``, ``exercises.VALUE_QUESTIONS``, ``cases.GRADED``,
``cases.QUESTION_OF`` and ``cases.COMPARE``.

>>> q = question("arm2r", "ik_solutions")
>>> q.kind, q.names, summary("arm2r")["ik_solutions"].instant
('value', ('ik_solutions_example', 'ik_solutions'), 'value (example) + form')
>>> "other elbow" in summary("arm2r")["ik_2r"].misconceptions
True
"""

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from solutions import arm2r, diffdrive, frames, rotations, scara, steered, transforms

ROOT = Path(__file__).resolve().parent.parent

TOLERANCE = {"how": "allclose", "rtol": 1e-9, "atol": 1e-9}
"""The comparison of every function question that names none."""
HEADING = dict(TOLERANCE, angle_index=[2])
"""Poses [x, y, theta]: the heading compared by its wrapped difference."""
ASKS = ("transcribe", "apply", "reason")
"""What a question can ask (see :attr:`Question.asks`)."""
WEIGHT = {"transcribe": 0.25, "apply": 1.5, "reason": 1.5}
"""Points of a case, per point its builder gives it, by what its question asks: typing a formula
the book prints is worth a sixth of applying the method or reasoning (see :func:`points`)."""
REQUIREMENT_POINTS = 0.25
"""The most a requirement case earns: a batch, a bad input that must raise, or the form of a value
answer; they stay graded, but the points are where the kinematics is."""
POSE, VELOCITY = ("x", "y", "theta"), ("x_dot", "y_dot", "theta_dot")
RATES = ("rates_bent", "rates_near")
"""The variables of the joint_rates question (see ``exercises.RATES_AT``)."""


@dataclass(frozen=True)
class Question:
    """One graded question: its name, kind, the names the student writes, its cases builder (a
    function of :mod:`grader.exercises`, by name), and for a function question how its results
    are compared and named in the feedback. Its mistakes are :attr:`mistakes`."""

    name: str
    kind: str
    names: tuple
    builder: str
    compare: dict = None
    item_ndim: int = 1
    """Axes of one result (the rest are batch axes): a matrix 2, a vector or pose 1, a number 0;
    the diagnosis (:mod:`kinlab.diagnose`) names entries and permutations over these axes."""
    components: tuple = ()
    """Names of a result's entries along its last axis (``px, py, theta``), for the feedback."""
    rows: tuple = ()
    """Names of the rows of a result with two item axes (``base, elbow, tip``)."""
    steps: str = None
    """Results made of steps: ``"pose + step"`` (the new pose is the input pose plus a step) or
    ``"cumulative"`` (a path is the start pose plus the sum of its steps); the diagnosis then also
    looks for what is wrong with the steps."""
    per_case: object = None
    """``per_case(*args, **kwargs)``: comparison entries that depend on a case's inputs (IK,
    graded by the FK residual, needs the target and the links); None for most questions."""
    module: object = None
    """The reference module of its functions, where it is not the assignment's (the tricycle of
    the odometry assignment is :mod:`solutions.steered`, not :mod:`solutions.diffdrive`)."""
    asks: str = "transcribe"
    """What the question asks of the student (one of :data:`ASKS`): to *transcribe* a formula the
    book prints, to *apply* the book's method to something it has not worked, or to *reason*
    (a choice, a count, a number derived by hand)."""

    def __post_init__(self):
        if self.asks not in ASKS:
            raise ValueError(f"{self.name}: asks must be one of {', '.join(ASKS)}; got {self.asks!r}")

    @property
    def mistakes(self):
        """``{name: [Mistake, ...]}``: the catalogued mistakes (:mod:`grader.mistakes`) of each
        function or variable the question asks for.

        >>> [m.name for m in question("arm2r", "ik_2r").mistakes["ik_2r"]][:2]
        ['other elbow', 'degrees']
        """
        from .mistakes import MISTAKES, VALUE_MISTAKES
        table = MISTAKES if self.kind == "function" else VALUE_MISTAKES
        return {n: list(table.get(n, ())) for n in self.names}

    def case_compare(self, args=None, kwargs=None):
        """The comparison of a case of this (function) question: its tolerance, the result's axes
        and entry names, steps, and what :attr:`per_case` adds from the case's inputs ``args``,
        ``kwargs`` (None for a case that must raise).

        >>> question("arm2r", "fk_2r").case_compare((0.1, 0.2, 1.0, 0.5))["components"]
        ['px', 'py', 'theta']
        """
        compare = dict(self.compare or TOLERANCE, item_ndim=self.item_ndim)
        compare.update({k: list(v) for k, v in (("components", self.components),
                                                ("rows", self.rows)) if v})
        if self.steps:
            compare["steps"] = self.steps
        if self.per_case and args is not None:
            compare.update(self.per_case(*args, **(kwargs or {})))
        return compare


def function(name, builder, compare=None, item_ndim=1, names=None, **details):
    """A question that asks for the function ``name`` (or for the functions ``names``, graded as
    one question), whose one result has ``item_ndim`` axes; ``details`` are the other fields of
    :class:`Question` (``components``, ``rows``, ``steps``, ``per_case``, ``asks``)."""
    return Question(name, "function", tuple(names or (name,)), builder, compare, item_ndim,
                    **details)


def ik_residual(px, py, l1, l2, elbow="down"):
    """IK is graded by where the returned angles put the tip (the FK residual), not by the angles:
    the comparison carries the targets (rows [px, py]), the links and the elbow asked for.

    >>> ik_residual(1.0, 0.5, 1.0, 1.0)["target"]
    [1.0, 0.5]
    """
    plain = [float(a) if not hasattr(a, "tolist") else a.tolist() for a in (px, py, l1, l2)]
    target = np.stack(np.broadcast_arrays(*(np.asarray(a, float) for a in plain[:2])), -1)
    return {"how": "ik_2r", "angles": True, "target": target.tolist(), "l1": plain[2],
            "l2": plain[3], "elbow": elbow}


def values(name, variables, builder):
    """A question that asks for the values of ``variables``: reasoning (see :attr:`Question.asks`)."""
    return Question(name, "value", tuple(variables), builder, asks="reason")


@dataclass(frozen=True)
class Assignment:
    """One exercise: its name, its chapter folder under ``book/``, the reference module of its
    functions and its questions in gradebook order."""

    name: str
    chapter: str
    module: object
    questions: tuple

    @property
    def folder(self):
        return ROOT / "book" / self.chapter

    @property
    def master(self):
        return self.folder / f"{self.name}-master.ipynb"

    def question_of(self, name):
        """The question that grades the function or variable ``name``.

        >>> ASSIGNMENTS["rotations"].question_of("roty").name
        'elementary'
        """
        for q in self.questions:
            if name in q.names:
                return q
        raise ValueError(f"{self.name} grades no function or variable {name!r}")

    @property
    def functions(self):
        """The graded functions, in order (what ``cases.GRADED`` lists)."""
        return [f for q in self.questions if q.kind == "function" for f in q.names]

    def reference(self, function):
        """The reference implementation of the graded ``function``.

        >>> ASSIGNMENTS["arm2r"].reference("fk_2r").__module__
        'solutions.arm2r'
        """
        q = self.question_of(function)
        return getattr(q.module or self.module, function)


ASSIGNMENTS = {a.name: a for a in (
    Assignment("frames", "02-frames", frames, (
        function("from_coords", "_from_coords"),
        function("to_coords", "_to_coords"),
        values("right_handed", ["right_handed"], "_right_handed"),
    )),
    Assignment("rotations", "03-rotations", rotations, (
        function("rot2d", "_elementary", item_ndim=2),
        function("elementary", "_elementary_xyz", item_ndim=2, names=("rotx", "roty", "rotz")),
        function("rotation_from_axes", "_rotation_from_axes", item_ndim=2),
        function("is_rotation", "_is_rotation", {"how": "exact"}, item_ndim=0),
        function("compose", "_compose", item_ndim=2),
        function("invert_rotation", "_invert_rotation", item_ndim=2),
        values("R_AB_drawn", ["R_AB_drawn"], "_R_AB_drawn"),
        values("sequence", ["R_sequence"], "_sequence"),
        values("rpy_angles", ["rpy_R1", "gimbal_determined", "gimbal_value"], "_rpy_angles"),
        values("axis_angle_of", ["angle_R3", "axis_R3"], "_axis_angle_of"),
    )),
    Assignment("transforms", "04-transforms", transforms, (
        function("homogeneous", "_homogeneous", item_ndim=2),
        function("transform_point", "_transform_point", components=("x", "y", "z")),
        function("invert_transform", "_invert_transform", item_ndim=2),
        function("camera_to_world", "_camera_to_world"),
        function("world_to_camera", "_world_to_camera"),
        values("origins", ["origin_B_in_A", "origin_A_in_B"], "_origins"),
        function("fk_scara", "_fk_scara", item_ndim=2, module=scara, asks="apply"),
    )),
    Assignment("arm2r", "05-arm2r", arm2r, (
        function("fk_2r", "_fk_2r", HEADING, components=("px", "py", "theta")),
        function("joint_positions_2r", "_joint_positions_2r", item_ndim=2, components=("x", "y"),
                 rows=("base", "elbow", "tip")),
        function("ik_2r", "_ik_2r", components=("q1", "q2"), per_case=ik_residual),
        values("dof", ["dof_human_arm", "redundant"], "_dof"),
        values("ik_solutions", ["ik_solutions_example", "ik_solutions"], "_ik_solutions"),
        function("jacobian_2r", "_jacobian_2r", item_ndim=2),
        function("fk_3r", "_fk_3r", HEADING, components=("px", "py", "phi"), asks="apply"),
        function("ik_3r", "_ik_3r", dict(TOLERANCE, angle_index=[0, 1, 2]),
                 components=("q1", "q2", "q3"), asks="apply"),
        values("singular", ["singular"], "_singular"),
        values("joint_rates", list(RATES), "_joint_rates"),
        values("mobility", ["mobility"], "_mobility"),
    )),
    Assignment("odometry", "06-odometry", diffdrive, (
        function("body_velocity", "_body_velocity", components=VELOCITY),
        function("body_to_inertial", "_body_to_inertial", components=VELOCITY),
        function("odometry_step", "_odometry_step", HEADING, components=POSE, steps="pose + step"),
        function("integrate_odometry", "_integrate_odometry", HEADING, components=POSE,
                 steps="cumulative"),
        values("mobile_dof", ["dof_epuck", "controls_epuck", "dof_car", "controls_car"],
               "_mobile_dof"),
        values("holonomic", ["holonomic"], "_holonomic"),
        function("wheel_speeds", "_wheel_speeds", item_ndim=0),
        values("circle_wheels", ["circle_wheels", "circle_wheels_cw"], "_circle_wheels"),
        function("odometry_from_ticks", "_odometry_from_ticks", HEADING),
        function("calibrate_drive", "_calibrate_drive", item_ndim=0),
        function("tricycle_velocity", "_tricycle_velocity", components=("v", "omega"),
                 module=steered, asks="apply"),
        values("tricycle_trace", ["tricycle_trace"], "_tricycle_trace"),
        values("tricycle_constraints", ["tricycle_constraints", "tricycle_holonomic"],
               "_tricycle_constraints"),
    )),
)}
"""The assignments by name, in chapter order, each with its questions."""


def is_requirement(case):
    """True for a case that checks a requirement rather than the kinematics (see
    :data:`REQUIREMENT_POINTS`): a batch, an expected error, or only the form of a value."""
    return (case.get("group") == "batch" or case["expect"].get("kind") == "error"
            or case["compare"].get("how") == "form")


def points(q, case):
    """The points of ``case`` of question ``q``: its builder's points times :data:`WEIGHT`, at most
    :data:`REQUIREMENT_POINTS` for a requirement, in quarters of a point (at least one quarter).

    >>> points(question("rotations", "rot2d"), {"group": "random", "points": 1,
    ...        "expect": {"kind": "array"}, "compare": {"how": "allclose"}})
    0.25
    """
    value = float(case["points"]) * WEIGHT[q.asks]
    if is_requirement(case):
        value = min(value, REQUIREMENT_POINTS)
    value = max(0.25, round(value * 4) / 4)
    return int(value) if value.is_integer() else value


def question(assignment, name):
    """The :class:`Question` ``name`` of ``assignment``; a clear error for an unknown one."""
    found = {q.name: q for q in ASSIGNMENTS[assignment].questions}
    if name not in found:
        raise ValueError(f"{assignment} has no question {name!r}; its questions: "
                         f"{', '.join(found)}")
    return found[name]


# ----------------------------------------------------------------------------- the overview

@dataclass(frozen=True)
class Summary:
    """What a question's cases grade: points, the misconceptions named, what the public check
    verifies."""

    name: str
    assignment: str
    kind: str
    names: tuple
    points: float
    misconceptions: tuple
    instant: str
    asks: str = "transcribe"

    @property
    def hidden_points(self):
        """Points of the hidden cases (the autograder's, beyond what ``grader.check`` runs)."""
        from kinlab.checks import groups

        from .exercises import all_cases
        return sum(p for _, p, hidden in groups(all_cases(self.assignment)[self.name]) if hidden)


def _instant(cases):
    """What the public cases (``grader.check``) verify: the values, or only the form."""
    public = [c for c in cases if not c["hidden"]]
    if public[0].get("kind") != "value":
        return "value (public inputs)"
    forms = {c["function"]: c["compare"]["how"] == "form" for c in public}
    if not any(forms.values()):
        return "value"
    return "form" if all(forms.values()) else "value (example) + form"


def summary(assignment):
    """``{name: Summary}`` of an assignment's questions, in gradebook order."""
    from .exercises import all_cases
    out = {}
    for name, cases in all_cases(assignment).items():
        named = dict.fromkeys(m["name"] for c in cases for m in c["mistakes"])
        out[name] = Summary(name=name, assignment=assignment,
                             kind=cases[0].get("kind", "function"),
                             names=tuple(dict.fromkeys(c["function"] for c in cases)),
                             points=sum(float(c["points"]) for c in cases),
                             misconceptions=tuple(named), instant=_instant(cases),
                             asks=question(assignment, name).asks)
    return out


def _points(x):
    return f"{x:g}"


def table():
    """The instructor's overview as Markdown: per assignment, each question's kind, points,
    the misconceptions its feedback names, and what the instant check verifies.

    >>> print(table().splitlines()[0])
    | assignment | question | kind | asks | points (hidden) | misconceptions named | instant check |
    """
    lines = ["| assignment | question | kind | asks | points (hidden) | misconceptions named | "
             "instant check |", "|---|---|---|---|---|---|---|"]
    totals = {"function": 0.0, "value": 0.0}
    asked = dict.fromkeys(ASKS, 0.0)
    for assignment in ASSIGNMENTS:
        for q in summary(assignment).values():
            totals[q.kind] += q.points
            asked[q.asks] += q.points
            what = f"`{q.name}`" if q.names == (q.name,) else \
                f"`{q.name}` ({', '.join(f'`{n}`' for n in q.names)})"
            lines.append(f"| {assignment} | {what} | {q.kind} | {q.asks} | {_points(q.points)} "
                         f"({_points(q.hidden_points)}) | {'; '.join(q.misconceptions) or '-'} "
                         f"| {q.instant} |")
    total = sum(totals.values())
    lines += ["", f"Auto-graded points: {_points(total)}, of which {_points(totals['value'])} "
                  f"({100 * totals['value'] / total:.0f} %) for values (numbers, choices, counts). "
                  "By what they ask: " + ", ".join(
                      f"{kind} {_points(p)} ({100 * p / total:.0f} %)" for kind, p in asked.items())
              + "."]
    return "\n".join(lines)
