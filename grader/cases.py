"""Graded cases from the reference: expected values and mistake values, as plain data.

A case is what :mod:`kinlab.checks` runs (see its docstring for the format). This module computes
it from :mod:`solutions` and :mod:`grader.mistakes`, so no expected value is ever typed by hand.

>>> case = make_case("rotz", 0.5)
>>> case["expect"]["shape"], [m["name"] for m in case["mistakes"]]
([3, 3], ['transpose', 'degrees', 'sin and cos swapped'])
"""

import json
from pathlib import Path


from kinlab.checks import _matches, answer, encode
from .questions import ASSIGNMENTS, TOLERANCE  # noqa: F401  (TOLERANCE: re-exported)

GRADED = {a.name: (a.module, a.functions) for a in ASSIGNMENTS.values()}
"""Graded functions per assignment, and the reference module that defines them (a view of the
registry, :mod:`grader.questions`)."""

REFERENCE = {name: a.reference(name) for a in ASSIGNMENTS.values() for name in a.functions}
"""Reference callables by graded function name (trusted runners pass this to ``judge``)."""

QUESTION_OF = {f: q for a in ASSIGNMENTS.values() for q in a.questions if q.kind == "function"
               for f in q.names}
"""The registry's question of each graded function."""

COMPARE = {f: q.compare for f, q in QUESTION_OF.items() if q.compare}
"""How the results of each graded function are compared, where not :data:`TOLERANCE` (a view
of the registry)."""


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
    question = QUESTION_OF[function]
    compare = question.case_compare(args if expect["kind"] != "error" else None, kwargs)
    mistakes = []
    for m in question.mistakes[function] if expect["kind"] != "error" else ():  # bad input: none
        value = _outcome(m.wrong, args, kwargs)
        if value["kind"] != "error" and not _matches(value, expect, compare):
            mistakes.append({"name": m.name, "hint": m.hint, "value": value})
    case = {"function": function, "args": [encode(a) for a in args],
            "kwargs": {k: encode(v) for k, v in kwargs.items()}, "points": points,
            "hidden": hidden, "expect": expect, "compare": compare, "mistakes": mistakes}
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
