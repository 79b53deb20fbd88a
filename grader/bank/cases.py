"""Graded cases from the reference: expected values and mistake values, as plain data.

A case is what :mod:`kinlab.checks` runs (see its docstring for the format). A question's builder
adds its cases to a :class:`Cases`, which computes them from the reference (:mod:`solutions`) and
the question's mistakes, so no expected value is ever typed by hand.

>>> from grader.bank import ASSIGNMENTS
>>> rotations = ASSIGNMENTS["rotations"]
>>> case = make_case(rotations.question_of("rotz"), "rotz", rotations.reference("rotz"), 0.5)
>>> case["expect"]["shape"], [m["name"] for m in case["mistakes"]]
([3, 3], ['transpose', 'degrees', 'sin and cos swapped'])
"""

import json
import zlib
from pathlib import Path

import numpy as np

from kinlab.checks import _matches, answer, encode
from solutions import rotations

from .question import PUBLIC


class Cases:
    """Collects the cases of one function (or value question) ``part`` of ``question``, whose
    reference is ``reference`` (None for a value question); ``rng`` is seeded from ``part``, so
    every build draws the same inputs."""

    def __init__(self, question, part, reference=None):
        self.question, self.part, self.reference = question, part, reference
        self.cases = []
        self.rng = np.random.default_rng(zlib.crc32(part.encode()))

    def add(self, group, *args, points=1, note=None, **kwargs):
        """A case of the function: its inputs ``args``, ``kwargs``, in ``group``."""
        case = make_case(
            self.question,
            self.part,
            self.reference,
            *args,
            points=points,
            hidden=group != PUBLIC,
            note=note,
            **kwargs,
        )
        case["group"] = group
        self.cases.append(case)

    def value(
        self,
        group,
        variable,
        expect,
        data=None,
        mistakes=None,
        points=1,
        note=None,
        form=None,
        compare=None,
    ):
        """A case of a value question: ``variable`` against ``expect``; the wrong answers are
        those its question's mistakes [``mistakes`` or ``variable``] give on ``data``. With
        ``form`` only the form is checked (no answer in the case)."""
        wrong = (
            [
                (m.name, m.hint, m.wrong(data))
                for m in self.question.mistakes.get(mistakes or variable, ())
            ]
            if form is None
            else []
        )
        case = make_value_case(
            variable,
            expect,
            wrong,
            points=points,
            hidden=group != PUBLIC,
            note=note,
            form=form,
            compare=compare,
        )
        case["group"] = group
        self.cases.append(case)

    def practice(self, variable, expect, data, mistakes, compare=None):
        """A practice case: ``variable`` holds the answer to a second instance of the question
        (its ``data``: other numbers, another drawing or option set), checked in the notebook
        against ``expect``, the mistakes of the graded variable ``mistakes`` worked out on ``data``
        and named when the answer shows one. Worth a requirement's points: its answer is public.
        """
        self.value(PUBLIC, variable, expect, data, mistakes=mistakes, compare=compare)
        self.cases[-1]["practice"] = True

    def angles(self, n=None, low=-np.pi, high=np.pi):
        """``n`` random angles (one float for None) in [low, high)."""
        return self.rng.uniform(low, high, n)

    def rotation(self):
        """A random 3D rotation, from random roll, pitch and yaw."""
        return rotations.rpy(*self.rng.uniform(-np.pi, np.pi, 3))


def _outcome(func, args, kwargs):
    """Encoded result of a trusted call, or the exception type it raised."""
    try:
        return encode(func(*args, **kwargs))
    except (ValueError, TypeError) as err:
        return {"kind": "error", "type": type(err).__name__, "message": str(err)}


def make_case(question, function, reference, *args, points=1, hidden=False, note=None, **kwargs):
    """One case of ``function`` (of ``question``, computed by ``reference``) on ``args``: expected
    value, comparison, and mistake values."""
    if function not in question.names:
        raise ValueError(
            f"function must be one of {', '.join(question.names)} (the functions of "
            f"{question.name}); got {function!r}"
        )
    expect = _outcome(reference, args, kwargs)
    compare = question.case_compare(args if expect["kind"] != "error" else None, kwargs)
    mistakes = []
    for m in question.mistakes[function] if expect["kind"] != "error" else ():  # bad input: none
        value = _outcome(m.wrong, args, kwargs)
        if value["kind"] != "error" and not _matches(value, expect, compare):
            mistakes.append({"name": m.name, "hint": m.hint, "value": value})
    case = {
        "function": function,
        "args": [encode(a) for a in args],
        "kwargs": {k: encode(v) for k, v in kwargs.items()},
        "points": points,
        "hidden": hidden,
        "expect": expect,
        "compare": compare,
        "mistakes": mistakes,
    }
    if note:
        case["note"] = note
    return case


def number_cases(questions):
    """Give every case a stable id ``<question>-<n>`` (in place) and return ``questions``."""
    for q, cases in questions.items():
        for n, case in enumerate(cases, 1):
            case["id"] = f"{q}-{n}"
    return questions


def write_cases(assignment, questions, path, hidden):
    """Write the public (``hidden=False``) or hidden cases of an assignment as JSON."""
    chosen = {q: [c for c in cases if c["hidden"] == hidden] for q, cases in questions.items()}
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    Path(path).write_text(json.dumps({"assignment": assignment, "questions": chosen}, indent=1))
    return path


def make_value_case(
    variable, expect, mistakes=(), points=1, hidden=False, note=None, form=None, compare=None
):
    """One case of a value question: the student's ``variable`` against ``expect``.

    ``mistakes`` are ``(name, hint, wrong answer)`` triples (the answers usual misconceptions
    give); one that equals the answer is dropped. With ``form`` (see
    :func:`kinlab.checks.form_problem`) the case checks only the form of the answer and carries
    neither the answer nor the mistakes: fit for a public case whose answer stays hidden.

    >>> case = make_value_case("dof_human", 7, [("joints", "count DoF, not joints", 3)])
    >>> case["kind"], case["expect"], [m["name"] for m in case["mistakes"]]
    ('value', {'kind': 'number', 'value': 7.0}, ['joints'])
    >>> make_value_case("dof_human", 7, form={"type": "count"})["expect"]
    {'kind': 'form'}
    """
    case = {
        "function": variable,
        "kind": "value",
        "args": [],
        "kwargs": {},
        "points": points,
        "hidden": hidden,
    }
    if form is not None:
        case.update(expect={"kind": "form"}, compare=dict(form, how="form"), mistakes=[])
    else:
        compare = compare or {"how": "exact"}
        want = encode(answer(expect))
        wrong = [
            {"name": name, "hint": hint, "value": encode(answer(value))}
            for name, hint, value in mistakes
        ]
        case.update(
            expect=want,
            compare=compare,
            mistakes=[m for m in wrong if not _matches(m["value"], want, compare)],
        )
    if note:
        case["note"] = note
    return case
