"""Graded cases from the reference: expected values and mistake values, as plain data.

A case is what :mod:`kinlab.checks` runs (see its docstring for the format). This module computes
it from :mod:`solutions` and :mod:`grader.mistakes`, so no expected value is ever typed by hand.

>>> case = make_case("rotz", 0.5)
>>> case["expect"]["shape"], [m["name"] for m in case["mistakes"]]
([3, 3], ['transpose', 'degrees', 'sin and cos swapped'])
"""

import json
from pathlib import Path

import numpy as np

from kinlab.checks import _matches, answer, encode
from .mistakes import MISTAKES
from .questions import ASSIGNMENTS, TOLERANCE

GRADED = {a.name: (a.module, a.functions) for a in ASSIGNMENTS.values()}
"""Graded functions per assignment, and the reference module that defines them (a view of the
registry, :mod:`grader.questions`)."""

REFERENCE = {name: getattr(module, name) for module, names in GRADED.values() for name in names}
"""Reference callables by graded function name (trusted runners pass this to ``judge``)."""

COMPARE = {f: q.compare for a in ASSIGNMENTS.values() for q in a.questions if q.compare
           for f in q.names}
"""How the results of each graded function are compared, where not :data:`TOLERANCE` (a view
of the registry)."""

ITEM_NDIM = {f: q.item_ndim for a in ASSIGNMENTS.values() for q in a.questions
             if q.kind == "function" for f in q.names}
"""Axes of one result per graded function (a view of the registry's questions): the diagnosis
(:mod:`kinlab.diagnose`) names entries and permutations over these axes."""

STEPS = {"odometry_step": "pose + step", "integrate_odometry": "cumulative"}
"""Results made of steps (the new pose is the input pose plus a step; a path is the start pose
plus the sum of its steps): the diagnosis also looks for what is wrong with the steps."""


def _outcome(func, args, kwargs):
    """Encoded result of a trusted call, or the exception type it raised."""
    try:
        return encode(func(*args, **kwargs))
    except (ValueError, TypeError) as err:
        return {"kind": "error", "type": type(err).__name__, "message": str(err)}


def make_case(function, *args, points=1, hidden=False, note=None, **kwargs):
    """One case of ``function`` on ``args``: expected value, comparison, and mistake values."""
    if function not in REFERENCE:
        raise ValueError(f"function must be one of the graded functions {sorted(REFERENCE)}; "
                         f"got {function!r}")
    expect = _outcome(REFERENCE[function], args, kwargs)
    compare = dict(COMPARE.get(function, TOLERANCE), item_ndim=ITEM_NDIM[function])
    if function in STEPS:
        compare["steps"] = STEPS[function]
    if function == "ik_2r" and expect["kind"] != "error":
        px, py, l1, l2 = (float(a) if not hasattr(a, "tolist") else a.tolist() for a in args[:4])
        compare = dict(compare, how="ik_2r", angles=True, target=_stack_xy(px, py), l1=l1, l2=l2,
                       elbow=kwargs.get("elbow", args[4] if len(args) > 4 else "down"))
    mistakes = []
    for m in MISTAKES.get(function, ()) if expect["kind"] != "error" else ():  # bad input: none
        value = _outcome(m.wrong, args, kwargs)
        if value["kind"] != "error" and not _matches(value, expect, compare):
            mistakes.append({"name": m.name, "hint": m.hint, "value": value})
    case = {"function": function, "args": [encode(a) for a in args],
            "kwargs": {k: encode(v) for k, v in kwargs.items()}, "points": points,
            "hidden": hidden, "expect": expect, "compare": compare, "mistakes": mistakes}
    if note:
        case["note"] = note
    return case


def _stack_xy(px, py):
    """The IK targets as rows [px, py] (plain lists, for the case's JSON)."""
    return np.stack(np.broadcast_arrays(np.asarray(px, float), np.asarray(py, float)), -1).tolist()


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


def make_value_case(variable, expect, mistakes=(), points=1, hidden=False, note=None, form=None,
                    compare=None):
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
    case = {"function": variable, "kind": "value", "args": [], "kwargs": {}, "points": points,
            "hidden": hidden}
    if form is not None:
        case.update(expect={"kind": "form"}, compare=dict(form, how="form"), mistakes=[])
    else:
        compare = compare or {"how": "exact"}
        want = encode(answer(expect))
        wrong = [{"name": name, "hint": hint, "value": encode(answer(value))}
                 for name, hint, value in mistakes]
        case.update(expect=want, compare=compare,
                    mistakes=[m for m in wrong if not _matches(m["value"], want, compare)])
    if note:
        case["note"] = note
    return case
