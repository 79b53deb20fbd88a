"""What a graded question is: its record, how its cases are compared, and its points.

A question is what ``grader.check("<name>")`` runs and what the gradebook has a column for. Its
*kind* is ``"function"`` (the student writes one or more functions; cases call them) or
``"value"`` (the student assigns one or more variables; cases read them: see
:mod:`kinlab.checks`). A :class:`Question` holds the names the student writes, the builder of its
cases (a function of its assignment's module, called with a :class:`grader.bank.cases.Cases`),
its mistakes and, for a function, how its results are compared and named.

>>> q = function("fk_2r", None, components=("px", "py", "theta"))
>>> q.kind, q.names, q.case_compare((0.1, 0.2, 1.0, 0.5))["item_ndim"]
('function', ('fk_2r',), 1)
"""

from collections.abc import Callable
from dataclasses import dataclass, field

from kinlab.diagnose import TOLERANCE as _TOL

from .. import ROOT

TOLERANCE = {"how": "allclose", "rtol": _TOL, "atol": _TOL}
"""The comparison of every function question that names none (kinlab's default tolerance)."""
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
PUBLIC = "public"
"""Group name of the cases shipped to students (every other group is hidden)."""
TOLERANCE_HAND = {"how": "allclose", "rtol": 1e-3, "atol": 1e-6}
"""Answers a student may compute by hand: three significant digits."""


@dataclass(frozen=True)
class Question:
    """One graded question: its name, kind, the names the student writes, the builder of its
    cases, its mistakes, and for a function question how its results are compared and named in
    the feedback."""

    name: str
    kind: str
    names: tuple
    builder: Callable
    """``builder(cases)`` adds the question's cases to a :class:`grader.bank.cases.Cases`."""
    compare: dict | None = None
    item_ndim: int = 1
    """Axes of one result (the rest are batch axes): a matrix 2, a vector or pose 1, a number 0;
    the diagnosis (:mod:`kinlab.diagnose`) names entries and permutations over these axes."""
    components: tuple = ()
    """Names of a result's entries along its last axis (``px, py, theta``), for the feedback."""
    rows: tuple = ()
    """Names of the rows of a result with two item axes (``base, elbow, tip``)."""
    steps: str | None = None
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
    mistakes: dict = field(default_factory=dict)
    """``{name: [Mistake, ...]}``: the catalogued mistakes (:class:`grader.bank.mistake.Mistake`)
    of each function or variable it asks for (a value question's cases may name a shared entry,
    such as ``dof_pose``)."""

    def __post_init__(self):
        if self.asks not in ASKS:
            raise ValueError(
                f"{self.name}: asks must be one of {', '.join(ASKS)}; got {self.asks!r}"
            )

    def case_compare(self, args=None, kwargs=None):
        """The comparison of a case of this (function) question: its tolerance, the result's axes
        and entry names, steps, and what :attr:`per_case` adds from the case's inputs ``args``,
        ``kwargs`` (None for a case that must raise).

        >>> function("fk", None, components=("px", "py")).case_compare((0.1,))["components"]
        ['px', 'py']
        """
        compare = dict(self.compare or TOLERANCE, item_ndim=self.item_ndim)
        compare.update(
            {k: list(v) for k, v in (("components", self.components), ("rows", self.rows)) if v}
        )
        if self.steps:
            compare["steps"] = self.steps
        if self.per_case and args is not None:
            compare.update(self.per_case(*args, **(kwargs or {})))
        return compare


def _pick(mistakes, keys, required):
    """The entries ``keys`` of the catalogue ``mistakes`` (those in ``required`` must be there)."""
    missing = [k for k in required if k not in mistakes]
    if missing:
        raise ValueError(f"no mistakes catalogued for {', '.join(missing)}")
    return {k: list(mistakes.get(k, ())) for k in keys}


def function(name, builder, compare=None, item_ndim=1, names=None, mistakes=None, **details):
    """A question that asks for the function ``name`` (or for the functions ``names``, graded as
    one question), whose one result has ``item_ndim`` axes, with the entries of the catalogue
    ``mistakes`` for its functions; ``details`` are the other fields of :class:`Question`
    (``components``, ``rows``, ``steps``, ``per_case``, ``module``, ``asks``)."""
    names = tuple(names or (name,))
    return Question(
        name,
        "function",
        names,
        builder,
        compare,
        item_ndim,
        mistakes=_pick(mistakes or {}, names, ()),
        **details,
    )


def values(name, variables, builder, mistakes=None, keys=None):
    """A question that asks for the values of ``variables``: reasoning (see :attr:`Question.asks`).
    It holds the entries of the catalogue ``mistakes`` for its variables, or for ``keys`` (shared
    entries its cases name, which must be catalogued)."""
    return Question(
        name,
        "value",
        tuple(variables),
        builder,
        asks="reason",
        mistakes=_pick(mistakes or {}, keys or variables, keys or ()),
    )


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

        >>> from grader.bank import ASSIGNMENTS
        >>> ASSIGNMENTS["rotations"].question_of("roty").name
        'elementary'
        """
        for q in self.questions:
            if name in q.names:
                return q
        raise ValueError(f"{self.name} grades no function or variable {name!r}")

    @property
    def functions(self):
        """The graded functions, in order."""
        return [f for q in self.questions if q.kind == "function" for f in q.names]

    @property
    def value_questions(self):
        """The names of its value questions, in order."""
        return [q.name for q in self.questions if q.kind == "value"]

    def reference(self, function):
        """The reference implementation of the graded ``function``.

        >>> from grader.bank import ASSIGNMENTS
        >>> ASSIGNMENTS["arm2r"].reference("fk_2r").__module__
        'solutions.arm2r'
        """
        q = self.question_of(function)
        return getattr(q.module or self.module, function)


def is_requirement(case):
    """True for a case that checks a requirement rather than the kinematics (see
    :data:`REQUIREMENT_POINTS`): a batch, an expected error, or only the form of a value."""
    return (
        case.get("group") == "batch"
        or case["expect"].get("kind") == "error"
        or case["compare"].get("how") == "form"
    )


def is_practice(case):
    """True for a practice case: a second instance of a value question (other numbers, another
    drawing or option set) whose answer the public check tells, so that the student learns from it
    before the hidden instance is graded (:meth:`grader.bank.cases.Cases.practice`)."""
    return bool(case.get("practice"))


def points(q, case):
    """The points of ``case`` of question ``q``: its builder's points times :data:`WEIGHT`, at most
    :data:`REQUIREMENT_POINTS` for a requirement or a practice case (the check tells its answer),
    in quarters of a point (at least one quarter).

    >>> points(function("rot2d", None), {"group": "random", "points": 1,
    ...        "expect": {"kind": "array"}, "compare": {"how": "allclose"}})
    0.25
    """
    value = float(case["points"]) * WEIGHT[q.asks]
    if is_requirement(case) or is_practice(case):
        value = min(value, REQUIREMENT_POINTS)
    value = max(0.25, round(value * 4) / 4)
    return int(value) if value.is_integer() else value
