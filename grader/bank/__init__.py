"""The question bank: every graded question of the five assignments, its cases and its mistakes.

One module per assignment (:mod:`~grader.bank.frames`, :mod:`~grader.bank.rotations`,
:mod:`~grader.bank.transforms`, :mod:`~grader.bank.arm2r`, :mod:`~grader.bank.odometry`) holds its
questions as one :class:`~grader.bank.question.Assignment` record (``ASSIGNMENT``), each question
with its case builder and its mistakes; :mod:`~grader.bank.question` says what a question is and
what its cases are worth, :mod:`~grader.bank.cases` computes the cases from the reference
(:mod:`solutions`), :mod:`~grader.bank.overview` summarises the bank for instructors and
:mod:`~grader.bank.mutants` tests it. Adding a question is one record in its assignment's module,
its builder and mistakes above it, and its master cell.

A question's cases come in *groups*; one group is one otter test (public tests: group
``"public"``, hidden tests: ``"random"``, ``"edge"``, ``"batch"``, ``"errors"``...), worth the sum
of its cases' points. Random inputs use fixed seeds: every call returns the same cases.

>>> cases = all_cases("rotations")
>>> list(cases) == [q.name for q in ASSIGNMENTS["rotations"].questions]
True
>>> [(c["id"], c["function"], c["group"]) for c in cases["elementary"][:3]]
[('elementary-1', 'rotx', 'public'), ('elementary-2', 'rotx', 'public'), ('elementary-3', 'rotx', 'rotx')]
"""

import copy
from functools import cache

from . import arm2r, frames, odometry, rotations, transforms
from .cases import Cases, number_cases
from .question import points

ASSIGNMENTS = {
    m.ASSIGNMENT.name: m.ASSIGNMENT for m in (frames, rotations, transforms, arm2r, odometry)
}
"""The assignments by name, in chapter order, each with its questions."""

REFERENCE = {name: a.reference(name) for a in ASSIGNMENTS.values() for name in a.functions}
"""The reference callable of every graded function, by name: what the trusted side hands
:func:`kinlab.checks.judge` (the IK residual's forward kinematics, the context of a hidden case)."""


def assignment(name):
    """The :class:`~grader.bank.question.Assignment` called ``name``; a clear error for another.

    >>> assignment("arm2r").chapter
    '05-arm2r'
    """
    if name not in ASSIGNMENTS:
        raise ValueError(f"assignment must be one of {', '.join(ASSIGNMENTS)}; got {name!r}")
    return ASSIGNMENTS[name]


def question(assignment_name, name):
    """The question ``name`` of an assignment; a clear error for an unknown one.

    >>> question("arm2r", "ik_2r").mistakes["ik_2r"][0].name
    'other elbow'
    """
    found = {q.name: q for q in assignment(assignment_name).questions}
    if name not in found:
        raise ValueError(
            f"{assignment_name} has no question {name!r}; its questions: {', '.join(found)}"
        )
    return found[name]


@cache
def _all_cases(name):
    a = assignment(name)
    questions = {}
    for q in a.questions:
        questions[q.name] = []
        for part in q.names if q.kind == "function" else (q.name,):
            cases = Cases(q, part, a.reference(part) if q.kind == "function" else None)
            q.builder(cases)  # one random stream per function (or value question)
            for case in cases.cases:  # the bank's rule: where the points are
                case["points"] = points(q, case)
            questions[q.name] += cases.cases
    return number_cases(questions)


def all_cases(name):
    """``{question: [case, ...]}`` for the assignment ``name``: every graded question's public and
    hidden cases, with ids ``<question>-<n>``, points and a ``group`` each. Deterministic."""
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


def catalogue(name):
    """``{function or variable: [Mistake, ...]}``: the mistakes every question of assignment
    ``name`` holds.

    >>> [m.name for m in catalogue("rotations")["rotz"]]
    ['transpose', 'degrees', 'sin and cos swapped']
    """
    return {k: ms for q in assignment(name).questions for k, ms in q.mistakes.items()}
