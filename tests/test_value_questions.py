"""Questions of values (numbers, choices, counts): graded both ways, every misconception named,
in-process (what ``grader.check`` runs) and in the batch grader alike; hidden answers stay hidden.
"""

import json
import re
from pathlib import Path

import numpy as np
import pytest

from grader import batch
from grader.assign import otter_run, read_master, solution_cells
from grader.cases import REFERENCE, write_cases
from grader.exercises import VALUE_QUESTIONS, all_cases
from kinlab.checks import check_cases, decode, evaluate, judge

ROOT = Path(__file__).resolve().parent.parent
VALUES = [(a, q) for a, qs in VALUE_QUESTIONS.items() for q in qs]


def master_answers(name):
    """The values that the master's solution cells of ``name`` assign (the reference answers)."""
    namespace = {"np": np}
    for source in solution_cells(read_master(name)):
        if not source.startswith("def "):
            exec(source, namespace)
    return namespace


def literal(value):
    """Python source that a student would type for a (decoded) answer."""
    if isinstance(value, list):
        return repr(set(value)) if value else "set()"
    if isinstance(value, np.ndarray):
        return f"np.array({value.tolist()!r})"
    return repr(value)


def named(case, answer):
    verdict = judge(case, evaluate(answer, case), REFERENCE)
    assert not verdict.passed
    return verdict.message


@pytest.mark.parametrize("name, question", VALUES)
def test_reference_full_marks_blank_and_unset_zero(name, question):
    answers = master_answers(name)
    for case in all_cases(name)[question]:
        assert judge(case, evaluate(answers[case["function"]], case), REFERENCE).passed, case["id"]
        assert "is not set" in named(case, ...)  # the blank student cell: `x = ...`
        assert "is not set" in named(case, None)
    check_cases(answers, all_cases(name)[question], REFERENCE)  # grader.check's own loop


@pytest.mark.parametrize("name, question", VALUES)
def test_every_misconception_is_named(name, question):
    cases = all_cases(name)[question]
    names = {m["name"] for c in cases for m in c["mistakes"]}
    assert len(names) >= 2, f"{question}: fewer than two named misconceptions ({names})"
    for case in cases:
        for mistake in case["mistakes"]:
            message = named(case, decode(mistake["value"]))
            assert f"likely mistake ({mistake['name']})" in message, (case["id"], message)
            with pytest.raises(AssertionError, match=re.escape(f"likely mistake ({mistake['name']})")):
                check_cases({case["function"]: decode(mistake["value"])}, [case], REFERENCE)


@pytest.mark.parametrize("name, question", VALUES)
def test_each_single_wrong_option_or_count_names_its_misconception(name, question):
    """Not just the misconception's whole answer: one wrong option (or one wrong count) that it
    produces is enough to name it."""
    for case in all_cases(name)[question]:
        want = decode(case["expect"]) if case["compare"]["how"] != "form" else None
        for mistake in case["mistakes"]:
            wrong = decode(mistake["value"])
            if isinstance(want, list):
                for option in set(wrong) ^ set(want):
                    answer = set(want) ^ {option}
                    assert f"({mistake['name']})" in named(case, answer), (case["id"], option)
            elif isinstance(want, np.ndarray) and want.ndim == 1:
                for k in np.flatnonzero(~np.isclose(wrong, want)):
                    answer = want.copy()
                    answer[k] = wrong[k]
                    assert f"({mistake['name']})" in named(case, answer), (case["id"], k)


def test_student_forms_are_accepted():
    """Sets, lists and tuples of letters in any order and case; lists or tuples of numbers."""
    answers = master_answers("odometry")
    case = next(c for c in all_cases("odometry")["holonomic"] if c["hidden"])
    for answer in (answers["holonomic"], sorted(answers["holonomic"], reverse=True),
                   tuple(a.lower() for a in answers["holonomic"])):
        assert judge(case, evaluate(answer, case)).passed, answer
    case = next(c for c in all_cases("arm2r")["ik_solutions"] if c["hidden"])
    assert judge(case, evaluate(tuple(master_answers("arm2r")["ik_solutions"]), case)).passed
    form = next(c for c in all_cases("arm2r")["ik_solutions"] if c["compare"]["how"] == "form"
                and c["function"] == "ik_solutions")
    assert "should be a list of 6 numbers" in named(form, [1, 2])


def test_value_questions_are_a_fifth_of_the_points_and_in_every_assignment():
    total = value = 0.0
    for name in VALUE_QUESTIONS:
        questions = all_cases(name)
        kinds = {q: cases[0].get("kind", "function") for q, cases in questions.items()}
        assert "value" in kinds.values(), name
        for q, cases in questions.items():
            points = sum(float(c["points"]) for c in cases)
            total += points
            value += points if kinds[q] == "value" else 0.0
    assert value >= total / 5, (value, total)


# --------------------------------------------------------------------------- what students see

def test_hidden_answers_are_in_no_public_case(tmp_path):
    """A variable whose public case checks only the form: its answer and its mistakes are in the
    hidden cases only; the public file holds nothing but the form."""
    for name in VALUE_QUESTIONS:
        questions = all_cases(name)
        public = json.loads(write_cases(name, questions, tmp_path / f"{name}.json",
                                        hidden=False).read_text())["questions"]
        for cases in public.values():
            for case in cases:
                if case.get("kind") == "value" and case["compare"]["how"] == "form":
                    assert case["expect"] == {"kind": "form"} and case["mistakes"] == []
                    assert set(case["compare"]) <= {"how", "type", "options", "length", "shape",
                                                     "low", "high"}
        form_only = {c["function"] for cases in public.values() for c in cases
                     if c.get("kind") == "value" and c["compare"]["how"] == "form"}
        value_checked = {c["function"] for cases in public.values() for c in cases
                         if c.get("kind") == "value" and c["compare"]["how"] != "form"}
        assert not form_only & value_checked, name


@pytest.mark.parametrize("name", list(VALUE_QUESTIONS))
def test_student_notebook_holds_no_answer(name):
    blank = json.loads((ROOT / "grader" / "samples" / name / "blank.ipynb").read_text())
    answers = master_answers(name)
    variables = {c["function"] for q in VALUE_QUESTIONS[name] for c in all_cases(name)[q]}
    cells = ["".join(c["source"]) for c in blank["cells"] if c["cell_type"] == "code"]
    for variable in variables:
        assert f"{variable} = ...\n" in "\n".join(cells) + "\n", variable
        assert f"{variable} = {literal(answers[variable])}" not in "\n".join(cells)


# --------------------------------------------------------------------------- the batch grader

def wrong_rounds(name):
    """Notebook cells that assign misconceptions' answers: round k gives one variable of each
    group (one otter test; the batch feedback shows its first failure) its k-th mistake; returns
    ``[(cell source, {(case id, mistake name), ...}), ...]``."""
    by_group = {}
    for q in VALUE_QUESTIONS[name]:
        for case in all_cases(name)[q]:
            for m in case["mistakes"]:
                by_group.setdefault((q, case["group"]), []).append((case, m))
    rounds = []
    for k in range(max(len(v) for v in by_group.values())):
        chosen = [found[k] for found in by_group.values() if k < len(found)]
        source = "\n".join(f"{case['function']} = {literal(decode(m['value']))}"
                           for case, m in chosen)
        rounds.append((source, {(case["id"], m["name"]) for case, m in chosen}))
    return rounds


@pytest.mark.parametrize("name", list(VALUE_QUESTIONS))
def test_batch_grader_names_the_same_misconceptions(tmp_path, name):
    correct = json.loads((ROOT / "grader" / "samples" / name / "correct.ipynb").read_text())
    subs = tmp_path / "subs"
    subs.mkdir()
    rounds = wrong_rounds(name)
    for k, (source, _) in enumerate(rounds):
        nb = json.loads(json.dumps(correct))
        nb["cells"].append({"cell_type": "code", "metadata": {}, "outputs": [],
                            "execution_count": None, "source": source})
        (subs / f"wrong{k}.ipynb").write_text(json.dumps(nb))
    (subs / "correct.ipynb").write_text(json.dumps(correct))
    run = batch.grade(name, [subs], tmp_path / "out", jobs=2, progress=False, summary=False)
    entries = {Path(e["submission"]).stem: e for e in run.entries}
    assert entries["correct"]["scores"] == entries["correct"]["possible_q"]
    for k, (source, expected) in enumerate(rounds):
        entry = entries[f"wrong{k}"]
        assert entry["status"] == "graded", entry["detail"]
        feedback = (tmp_path / "out" / "feedback" / f"wrong{k}.ipynb.md").read_text()
        for case_id, mistake in expected:
            assert f"likely mistake ({mistake})" in feedback, (case_id, mistake, source)
        for q in {case_id.rsplit("-", 1)[0] for case_id, _ in expected}:
            assert entry["scores"][q] < entry["possible_q"][q], (q, source)


@pytest.mark.slow
def test_otter_gives_the_same_scores_on_wrong_values(tmp_path):
    """otter's own grading of a notebook with wrong values agrees with the batch grader."""
    name = "arm2r"
    zip_path = ROOT / "_build" / "autograder" / f"{name}-autograder.zip"
    if not zip_path.exists():
        from grader.assign import assign_one
        zip_path = assign_one(name, tmp_path / "build")[1]
    correct = json.loads((ROOT / "grader" / "samples" / name / "correct.ipynb").read_text())
    source, _ = wrong_rounds(name)[0]
    correct["cells"].append({"cell_type": "code", "metadata": {}, "outputs": [],
                             "execution_count": None, "source": source})
    sub = tmp_path / "subs" / "wrong.ipynb"
    sub.parent.mkdir()
    sub.write_text(json.dumps(correct))
    run = batch.grade(name, [sub.parent], tmp_path / "out", jobs=1, progress=False, summary=False)
    ours = run.entries[0]["scores"]
    theirs = {t["name"]: float(t["score"]) for t in otter_run(zip_path, sub, tmp_path / "o")["tests"]
              if "score" in t}
    assert ours == theirs
