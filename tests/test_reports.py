"""The class report (:mod:`grader.grade.class_report`) on a generated class: its counts are the
generator's plan, known without grading (each wrong version's ``# expect:`` line names its
catalogued mistake), and a rerun that grades nothing writes the same report from the journal."""

import collections
import importlib.util
from pathlib import Path

import pytest

from grader import grade
from grader.bank import all_cases
from grader.grade.class_report import label_of, mistakes_of, report_text, tally
from grader.grade.scoring import Group
from kinlab.checks import Verdict

ROOT = Path(__file__).resolve().parent.parent
_spec = importlib.util.spec_from_file_location("_class", ROOT / "benchmarks" / "_class.py")
generated = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(generated)


@pytest.mark.parametrize("name", ["transforms", "odometry", "rotations"])
def test_generated_class_report_counts_exactly(tmp_path, name):
    plan = generated.write_class(name, 12, tmp_path / "class", seed=3, named_only=True)
    questions = list(all_cases(name))
    swapped = collections.Counter(f for chosen in plan.values() for f in chosen)
    assert len(swapped) >= 2 and all(0 < swapped[f] < len(plan) for f in swapped), swapped
    run = grade.grade(
        name, [tmp_path / "class"], tmp_path / "out", jobs=2, timeout=30, progress=False
    )
    assert run.statuses["graded"] == len(plan)
    counts = tally(questions, run.entries)
    for q in questions:
        wrong = [chosen[q] for chosen in plan.values() if q in chosen]
        assert counts[q]["full"] == len(plan) - len(wrong), q
        assert counts[q]["some"] + counts[q]["none"] == len(wrong), q
        assert counts[q]["unnamed"] == 0, q  # every wrong version here is a catalogued one
        expected = collections.Counter(generated.expected_label(p) for p in wrong)
        assert {label: k for label, k, _ in counts[q]["mistakes"]} == dict(expected), q
        ranks = [k for _, k, _ in counts[q]["mistakes"]]
        assert ranks == sorted(ranks, reverse=True)
    text = (tmp_path / "out" / "summary.txt").read_text()
    assert report_text(questions, run.entries) in text and "student0" not in text
    assert (tmp_path / "out" / "class_report.png").stat().st_size > 5000
    again = grade.grade(name, [tmp_path / "class"], tmp_path / "out", jobs=2, progress=False)
    assert again.graded_now == 0 and (tmp_path / "out" / "summary.txt").read_text() == text


def test_a_student_counts_once_per_question_and_mistake():
    case = {
        "id": "x-1",
        "mistakes": [
            {"name": n, "hint": "h", "value": {"kind": "none"}} for n in ("transpose", "degrees")
        ],
    }
    wrong = Verdict(False, 0.0, "...", "transpose: rows and columns swapped")
    other = Verdict(False, 0.0, "...", "the result is 2 times the expected value")
    outcomes = {
        "rotz": [
            Group("random", 0.0, 2.0, False, 3, [(case, {}, wrong)] * 3),
            Group("edge", 0.0, 1.0, True, 1, [(case, {}, wrong), (case, {}, other)]),
        ],
        "rotx": [Group("random", 2.0, 2.0, False, 3, [])],
    }
    found = mistakes_of(outcomes)
    assert found == {
        "rotz": {
            "the result is 2 times the expected value": "the result is 2 times the expected value",
            "transpose": "transpose: rows and columns swapped",
        }
    }
    entry = {
        "status": "graded",
        "scores": {"rotz": 0.0, "rotx": 2.0},
        "possible_q": {"rotz": 3.0, "rotx": 2.0},
        "mistakes": found,
    }
    blank = dict(entry, mistakes={}, scores={"rotz": 1.0, "rotx": 0.0})
    counts = tally(["rotz", "rotx"], [entry, entry, blank, dict(entry, status="invalid")])
    assert counts["rotz"]["mistakes"] == [
        ("the result is 2 times the expected value", 2, ""),
        ("transpose", 2, "rows and columns swapped"),
    ]
    assert [counts[q][k] for q in ("rotz", "rotx") for k in ("full", "some", "none")] == [
        0,
        1,
        2,
        2,
        0,
        1,
    ]
    assert (counts["rotz"]["unnamed"], counts["rotx"]["unnamed"]) == (1, 1)
    assert label_of("a or b: hint", {"a", "b"}) == ("a or b", "hint")
