"""Feedback that names the mistake: the corpus of known-wrong implementations, in-process.

Every file in ``tests/corpus/wrong/<assignment>/`` is a one-line description, ``# expect:``
lines (text the student's ``grader.check`` must print), and student-style wrong definitions.
Each must lose points on the assignment's cases, and the feedback of the *public* cases (what
``grader.check`` runs) must contain every expected phrase. The same files are run through otter
in ``tests/test_assign.py``.
"""

from pathlib import Path

import numpy as np
import pytest

from grader.cases import GRADED, REFERENCE, make_case
from grader.exercises import all_cases
from kinlab.checks import check_cases, evaluate, judge

CORPUS = Path(__file__).parent / "corpus" / "wrong"
FILES = sorted(CORPUS.glob("*/*.py"))

# The issue's list of mistakes, and text that proves the feedback recognised each one.
ISSUE_MISTAKES = {
    "the transpose (passive instead of active)": "the passive rotation instead of the active one",
    "the opposite angle sign": "the angle with the opposite sign",
    "degrees instead of radians": "likely mistake (degrees)",
    "q2 where q1 + q2 belongs": "likely mistake (q2 for q1 + q2)",
    "a missing l1/l2": "likely mistake (link lengths missing)",
    "swapped l1/l2": "likely mistake (l1 and l2 swapped)",
    "body velocity not rotated into the inertial frame": "rotated into the inertial frame",
    "the rotation applied with -theta": "likely mistake (rotated by -theta)",
    "half the axle length": "likely mistake (half axle)",
    "double the axle length": "likely mistake (double axle)",
    "left and right wheels swapped": "likely mistake (turn sign)",
    "returning a list": "returned a list",
    "the wrong shape": "returned shape",
    "NaN": "the result contains NaN",
    "None": "returned None",
}


def parse(path):
    """(description, expected phrases, namespace with the wrong definitions) of a corpus file."""
    lines = path.read_text().splitlines()
    assert lines[0].startswith("# ") and len(lines[0]) > 10, f"{path}: no description line"
    expect = [l.split(":", 1)[1].strip() for l in lines if l.startswith("# expect:")]
    assert expect, f"{path}: no '# expect:' line"
    namespace = {}
    exec(compile(path.read_text(), str(path), "exec"), namespace)
    return lines[0][2:], expect, namespace


def _defined(path, namespace):
    assignment = path.parent.name
    names = [n for n in GRADED[assignment][1] if callable(namespace.get(n))]
    assert names, f"{path} defines none of {GRADED[assignment][1]}"
    return assignment, names


def _feedback(namespace, cases):
    try:
        check_cases(namespace, cases)
    except AssertionError as err:
        return str(err)
    return ""


@pytest.mark.parametrize("path", FILES, ids=lambda p: f"{p.parent.name}/{p.stem}")
def test_wrong_implementation_fails_and_is_named(path):
    _, expect, namespace = parse(path)
    assignment, names = _defined(path, namespace)
    questions = all_cases(assignment)
    for name in names:
        cases = questions[name]
        verdicts = [judge(c, evaluate(namespace[name], c), REFERENCE) for c in cases]
        earned = sum(v.points for v in verdicts)
        assert earned < sum(c["points"] for c in cases), f"{path.name}: {name} got full marks"
    public = [c for n in names for c in questions[n] if not c["hidden"]]
    text = _feedback(namespace, public)
    assert text, f"{path.name}: the public checks (grader.check) passed a wrong implementation"
    for phrase in expect:
        assert phrase in text, f"{path.name}: {phrase!r} not in the feedback:\n{text}"


def test_corpus_covers_every_mistake_of_the_issue():
    phrases = [p for f in FILES for p in parse(f)[1]]
    missing = [m for m, text in ISSUE_MISTAKES.items() if not any(text in p for p in phrases)]
    assert not missing, f"no corpus file shows: {missing}"


def test_every_catalogued_mistake_is_recognisable_in_some_case():
    from grader.mistakes import MISTAKES
    for assignment in GRADED:
        for question, cases in all_cases(assignment).items():
            named = {m["name"] for c in cases for m in c["mistakes"]}
            catalogue = {m.name for m in MISTAKES.get(question, ())}
            assert catalogue <= named, f"{question}: no case tells apart {catalogue - named}"


def test_feedback_never_shows_reference_code():
    import inspect
    for path in FILES:
        _, _, namespace = parse(path)
        assignment, names = _defined(path, namespace)
        text = _feedback(namespace, [c for n in names for c in all_cases(assignment)[n]])
        for name in names:
            body = inspect.getsource(REFERENCE[name]).splitlines()[1:]
            code = [l.strip() for l in body if len(l.strip()) > 25 and not l.strip()[0] in "#\"'>"]
            assert not [l for l in code if l in text], f"{path.name}: reference code in feedback"


def test_expected_exception_passes_and_other_exceptions_fail():
    case = make_case("ik_2r", 3.0, 0.0, 1.0, 0.5)

    def raises(exc):
        def ik(*a, **k):
            raise exc("out of reach")
        return ik
    assert judge(case, evaluate(raises(ValueError), case)).passed
    verdict = judge(case, evaluate(raises(TypeError), case))
    assert not verdict.passed and "expected ValueError" in verdict.message
    verdict = judge(case, evaluate(lambda *a, **k: (0.0, 0.0), case))
    assert not verdict.passed and "should raise ValueError" in verdict.message


def test_ik_residual_grading_accepts_equivalent_angles_and_survives_bad_ones():
    case = make_case("ik_2r", 1.0, 0.5, 1.0, 0.5)
    q1, q2 = REFERENCE["ik_2r"](1.0, 0.5, 1.0, 0.5)
    assert judge(case, evaluate(lambda *a, **k: (q1 + 2 * np.pi, q2), case), REFERENCE).passed
    huge = judge(case, evaluate(lambda *a, **k: (1e308, np.inf), case), REFERENCE)
    assert not huge.passed
