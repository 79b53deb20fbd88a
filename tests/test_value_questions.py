"""Questions of values (numbers, choices, counts): graded both ways, every misconception named,
in-process (what ``grader.check`` runs) and in the batch grader alike; hidden answers stay hidden.
"""

import json
import re
from pathlib import Path

import numpy as np
import pytest

from grader import grade as batch
from grader.exercises.assign import otter_run, read_master, solution_cells
from grader.bank import ASSIGNMENTS, REFERENCE, all_cases
from grader.bank.cases import write_cases
from kinlab.checks import check_cases, decode, evaluate, judge

ROOT = Path(__file__).resolve().parent.parent
SAMPLES = ROOT / "grader" / "exercises" / "samples"
VALUES = [
    (a, q) for a, qs in ((a.name, a.value_questions) for a in ASSIGNMENTS.values()) for q in qs
]


def master_answers(name):
    """The values that the master's solution cells of ``name`` assign (the reference answers)."""
    namespace = {"np": np}
    for source in solution_cells(read_master(name)):
        if not source.startswith("def "):
            exec(source, namespace)
    return namespace


def literal(value):
    """Python source that a student would type for a (decoded) answer."""
    if isinstance(value, list) and all(isinstance(v, str) for v in value):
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
            with pytest.raises(
                AssertionError, match=re.escape(f"likely mistake ({mistake['name']})")
            ):
                check_cases({case["function"]: decode(mistake["value"])}, [case], REFERENCE)


@pytest.mark.parametrize("name, question", VALUES)
def test_a_misconception_is_named_only_where_it_explains_the_whole_answer(name, question):
    """An answer wrong in some of the places a misconception is wrong (one of the options it
    adds or leaves out, one of its counts) does not name it: the feedback says which options or
    entries are wrong instead, an option chosen told apart from one left out. The misconception's
    whole answer with one more, unrelated error names it still."""
    checked = 0
    for case in all_cases(name)[question]:
        want = decode(case["expect"]) if case["compare"]["how"] != "form" else None
        for mistake in case["mistakes"]:
            wrong = decode(mistake["value"])
            if isinstance(want, list):
                footprint = set(wrong) ^ set(want)
                parts = [{option} for option in footprint] if len(footprint) > 1 else []
                others = [o for o in "ABCDEFGH" if o not in footprint][:1]
                plus = set(wrong) ^ set(others) if others else None
            elif isinstance(want, np.ndarray) and want.ndim == 1:
                footprint = np.flatnonzero(~np.isclose(wrong, want))
                parts = [[k] for k in footprint] if len(footprint) > 1 else []
                rest = [k for k in range(want.size) if k not in footprint][:1]
                plus = None
                if rest:
                    plus = np.array(wrong, float)
                    plus[rest[0]] += 7.0
            else:
                continue
            for part in parts:
                answer = set(want) ^ part if isinstance(want, list) else want.copy()
                if not isinstance(want, list):
                    answer[part[0]] = wrong[part[0]]
                text = named(case, answer)
                assert f"({mistake['name']})" not in text, (case["id"], part, text)
                assert any(
                    w in text
                    for w in (
                        "chosen but not right",
                        "right but not chosen",
                        "wrong: entr",
                        "likely mistake (",
                    )
                ), (case["id"], part, text)  # where it is wrong, or a mistake that fits it all
                checked += 1
            if plus is not None:
                assert f"({mistake['name']})" in named(case, plus), (case["id"], "plus one")
    if question in ("right_handed", "ik_solutions", "redundant", "singular", "holonomic"):
        assert checked, question


def test_a_missing_option_is_told_apart_from_an_extra_one():
    case = next(c for c in all_cases("frames")["right_handed"] if not c["hidden"])
    want = set(decode(case["expect"]))
    missing, extra = sorted(want)[0], next(o for o in "ABCDEFG" if o not in want)
    text = named(case, (want - {missing}) | {extra})
    assert f"chosen but not right: {extra}" in text and f"right but not chosen: {missing}" in text


def test_student_forms_are_accepted():
    """Sets, lists and tuples of letters in any order and case; lists or tuples of numbers."""
    answers = master_answers("odometry")
    case = next(c for c in all_cases("odometry")["holonomic"] if c["hidden"])
    for answer in (
        answers["holonomic"],
        sorted(answers["holonomic"], reverse=True),
        tuple(a.lower() for a in answers["holonomic"]),
    ):
        assert judge(case, evaluate(answer, case)).passed, answer
    case = next(c for c in all_cases("arm2r")["ik_solutions"] if c["hidden"])
    assert judge(case, evaluate(tuple(master_answers("arm2r")["ik_solutions"]), case)).passed
    form = next(
        c
        for c in all_cases("arm2r")["ik_solutions"]
        if c["compare"]["how"] == "form" and c["function"] == "ik_solutions"
    )
    assert "should be a list of 6 numbers" in named(form, [1, 2])


# --------------------------------------------------------------------------- numbers are numbers
# Issue 23: numpy scalars, np.int64 counts and the tuple that wheel_speeds returns were refused as
# "not numbers"; after the form is accepted, the value check names the real mistake.


def case_of(spec):
    """The value case ``"<variable>:<form|hidden|practice>"`` (practice when only the variable is
    named): looked up by what it checks, not by its number, which a new case would shift."""
    variable, _, which = spec.partition(":")

    def kind(c):
        return (
            "form" if c["compare"].get("how") == "form" else "hidden" if c["hidden"] else "practice"
        )

    return next(
        c
        for a in ASSIGNMENTS
        for q in ASSIGNMENTS[a].value_questions
        for c in all_cases(a)[q]
        if c["function"] == variable and kind(c) == (which or "practice")
    )


def told(spec, value):
    """(passed, message) of the answer ``value`` on the case ``spec`` (see :func:`case_of`)."""
    verdict = judge(case_of(spec), evaluate(value, case_of(spec)), REFERENCE)
    return verdict.passed, verdict.message


T_AB = np.array([[0.0, -1, 0, 2], [1, 0, 0, 1], [0, 0, 1, 0.5], [0, 0, 0, 1]])


def test_numpy_scalars_in_a_list_are_an_origin():
    """origin_B_in_A = list(T_AB[:3, 3]): numpy floats in a list, as indexing gives them."""
    answer = list(T_AB[:3, 3])
    assert type(answer[0]) is np.float64
    assert told("origin_B_in_A:form", answer) == (
        True,
        "origin_B_in_A: the form is right (the value is checked by the autograder)",
    )
    assert told("origin_B_in_A:hidden", answer)[0]
    assert (
        told("origin_B_in_A:hidden", tuple(answer))[0]
        and told("origin_B_in_A:hidden", T_AB[:3, 3])[0]
    )
    passed, message = told(
        "origin_B_in_A:hidden", list(np.linalg.inv(T_AB)[:3, 3])
    )  # the inverse's p
    assert not passed and "likely mistake (inverse taken)" in message
    assert "should be" not in message and "numpy array" not in message


def test_numpy_integers_are_counts_and_a_bool_is_not():
    assert told("dof_epuck:form", np.int64(3))[0] and told("dof_epuck:hidden", np.int64(3))[0]
    assert told("dof_epuck:hidden", np.float64(3.0))[0] and told("dof_epuck:hidden", np.array(3))[0]
    assert told("ik_solutions_practice", [np.int64(2), np.int64(1), np.int64(0)])[0]
    passed, message = told("dof_epuck:hidden", np.int64(2))  # the motors counted
    assert not passed and "likely mistake (ways to drive it counted)" in message
    assert told("dof_epuck:form", True) == (
        False,
        "dof_epuck: should be a whole number from 0 to "
        "20; you gave True: True and False are not "
        "numbers here",
    )
    assert not told("dof_epuck:hidden", True)[0] and not told("dof_epuck:hidden", np.True_)[0]
    assert told("dof_epuck:form", [np.int64(3)])[1].endswith(
        "you gave a list of 1 number: write the number alone"
    )
    assert told("dof_epuck:form", 2.5)[1].endswith("you gave 2.5")
    assert told("dof_epuck:form", 25)[1].endswith("from 0 to 20; you gave 25")
    assert told("dof_epuck:form", "3")[1].endswith(
        "you gave the text '3': write numbers without quotes"
    )


def test_a_tuple_from_wheel_speeds_is_two_numbers_and_its_real_error_is_told():
    """circle_wheels = wheel_speeds(...), as the prompt suggests: a tuple of numpy floats."""
    from solutions.diffdrive import wheel_speeds

    v, radius = 0.1, 0.2
    right = wheel_speeds(v, v / radius, 0.0205, 0.052)
    assert type(right) is tuple and type(right[0]) is np.float64
    assert told("circle_wheels_practice", right)[0]
    assert told("circle_wheels_practice", tuple(np.atleast_1d(w)[0] for w in right))[0]
    assert told("circle_wheels_practice", (np.asarray(right[0]), np.asarray(right[1])))[
        0
    ]  # 0-d arrays
    millimetres = wheel_speeds(v, v / radius, 20.5, 52)  # r and d in mm, v in m/s
    passed, message = told("circle_wheels_practice", millimetres)
    assert (
        not passed and message == "circle_wheels_practice: [-0.629268, 0.639024] is not the answer"
    )
    passed, message = told("circle_wheels_practice", wheel_speeds(v, v * radius, 0.0205, 0.052))
    assert not passed and "likely mistake (omega = v R)" in message
    cw = wheel_speeds(0.05, -0.05 / 0.5, 20.5, 52)
    assert told("circle_wheels_cw:form", cw)[0]  # the public case checks the form only: it is right
    assert not told("circle_wheels_cw:hidden", cw)[0]
    assert told("circle_wheels_cw:hidden", wheel_speeds(0.05, -0.05 / 0.5, 0.0205, 0.052))[0]


def test_a_refusal_says_what_to_change():
    assert told("circle_wheels_cw:form", (2.5659, 2.3122, 1.0)) == (
        False,
        "circle_wheels_cw: should be a list of 2 numbers, e.g. [0.5, -0.3]; you gave 3 "
        "numbers: [2.5659, 2.3122, 1]",
    )
    assert told("circle_wheels_cw:form", 2.5659)[1].endswith("you gave the single number 2.5659")
    assert told("circle_wheels_cw:form", [2.5659, True])[1].endswith(
        "you gave a list whose item 1 is True: True and False are not numbers here"
    )
    assert told("circle_wheels_cw:form", [2.5659, None])[1].endswith(
        "you gave a list whose item 1 is None, not a number"
    )
    assert told("circle_wheels_cw:form", {2.5659, 2.3122})[1].endswith(
        "you gave a set: a set has no order, write a list [...] instead"
    )
    assert told("circle_wheels_cw:form", (np.array([2.5]), np.array([2.3])))[1].endswith(
        "you gave an array of shape (2, 1): flatten it with np.ravel(...)"
    )
    assert told("circle_wheels_cw:form", [2.5, np.nan])[1] == (
        "circle_wheels_cw: contains NaN or infinity: [2.5, nan]; give finite numbers"
    )
    assert told("R_AB_drawn:form", [[0, 0, -1], [-1, 0, 0], [0, 1, 0]])[0]  # rows as lists
    assert told("R_AB_drawn:form", np.zeros(9))[1].endswith(
        "reshape it with np.reshape(..., (3, 3))"
    )
    assert "put the options in a set, e.g. {'B'}" in told("redundant:form", "B")[1]


def numeric_forms(value):
    """An answer of numbers written every way the prompts allow."""
    forms = [value, value.tolist(), tuple(value.tolist()), list(value), tuple(value)]
    if value.ndim == 1 and np.all(value == np.round(value)):
        forms.append([np.int64(x) for x in value])
    if value.ndim == 2:
        forms += [[tuple(row) for row in value], list(value)]
    return forms


NUMERIC = [
    c
    for a in ASSIGNMENTS
    for q in ASSIGNMENTS[a].value_questions
    for c in all_cases(a)[q]
    if c["expect"].get("kind") in ("array", "number")
]


@pytest.mark.parametrize("case", NUMERIC, ids=lambda c: c["id"])
def test_every_numeric_answer_passes_in_every_form_and_its_mistakes_still_show(case):
    want = decode(case["expect"])
    if isinstance(want, float):
        forms = [want, np.float64(want), np.array(want)]
        if want.is_integer():  # a count may come as an int too
            forms += [int(want), np.int64(want)]
    else:
        forms = numeric_forms(want)
    for form in forms:
        assert judge(case, evaluate(form, case)).passed, (case["id"], form)
    for mistake in case["mistakes"]:
        wrong = decode(mistake["value"])
        for form in [np.float64(wrong)] if isinstance(wrong, float) else numeric_forms(wrong):
            assert f"likely mistake ({mistake['name']})" in named(case, form), (case["id"], form)
    bools = True if isinstance(want, float) else np.ones(want.shape, bool).tolist()
    assert "True and False are not numbers here" in named(case, bools)


FORM_PAIRS = [
    (public, hidden)
    for a in ASSIGNMENTS
    for q in ASSIGNMENTS[a].value_questions
    for public in all_cases(a)[q]
    if public["compare"]["how"] == "form"
    for hidden in all_cases(a)[q]
    if hidden["hidden"] and hidden["function"] == public["function"]
]


@pytest.mark.parametrize("public, hidden", FORM_PAIRS, ids=lambda c: c["id"])
def test_the_public_form_and_the_hidden_value_check_agree_on_the_form(public, hidden):
    """One rule: what the public case accepts as a form, the hidden case judges by its value
    (never "should be ..."); what it refuses, the hidden case refuses with the same words."""
    shape = np.shape(decode(hidden["expect"]))
    numbers = np.full(shape, 1.0) if shape else 1.0
    attempts = [
        numbers,
        np.float64(2.0),
        [1.0],
        True,
        "1",
        [True] * 2,
        (1.0,) * 7,
        {"A"},
        ["A", "b"],
        "A",
        [[1.0] * 3] * 3,
        [1.0, None, 2.0],
        np.int64(4),
        40,
    ]
    if shape:
        attempts += [tuple(np.ravel(numbers)), list(np.ravel(numbers).astype(np.int64))]
    for attempt in attempts:
        form = judge(public, evaluate(attempt, public))
        value = judge(hidden, evaluate(attempt, hidden))
        if form.passed:
            assert "should be" not in value.message, (attempt, value.message)
            continue
        assert not value.passed, (attempt, value.message)
        gave = form.message.partition("; you gave ")[2]  # what is wrong with it, what to change
        assert gave in value.message or (
            public["compare"]["type"] == "count" and value.message.endswith("is not the answer")
        ), (attempt, form.message, value.message)


def test_value_questions_are_a_fifth_of_the_points_and_in_every_assignment():
    total = value = 0.0
    for name in ASSIGNMENTS:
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
    for name in ASSIGNMENTS:
        questions = all_cases(name)
        public = json.loads(
            write_cases(name, questions, tmp_path / f"{name}.json", hidden=False).read_text()
        )["questions"]
        for cases in public.values():
            for case in cases:
                if case.get("kind") == "value" and case["compare"]["how"] == "form":
                    assert case["expect"] == {"kind": "form"} and case["mistakes"] == []
                    assert set(case["compare"]) <= {
                        "how",
                        "type",
                        "options",
                        "length",
                        "shape",
                        "low",
                        "high",
                    }
        form_only = {
            c["function"]
            for cases in public.values()
            for c in cases
            if c.get("kind") == "value" and c["compare"]["how"] == "form"
        }
        value_checked = {
            c["function"]
            for cases in public.values()
            for c in cases
            if c.get("kind") == "value" and c["compare"]["how"] != "form"
        }
        assert not form_only & value_checked, name


@pytest.mark.parametrize("name", list(ASSIGNMENTS))
def test_student_notebook_holds_no_answer(name):
    blank = json.loads((SAMPLES / name / "blank.ipynb").read_text())
    answers = master_answers(name)
    variables = {
        c["function"] for q in ASSIGNMENTS[name].value_questions for c in all_cases(name)[q]
    }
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
    for q in ASSIGNMENTS[name].value_questions:
        for case in all_cases(name)[q]:
            for m in case["mistakes"]:
                by_group.setdefault((q, case["group"]), []).append((case, m))
    rounds = []
    for k in range(max(len(v) for v in by_group.values())):
        chosen = [found[k] for found in by_group.values() if k < len(found)]
        source = "\n".join(
            f"{case['function']} = {literal(decode(m['value']))}" for case, m in chosen
        )
        rounds.append((source, {(case["id"], m["name"]) for case, m in chosen}))
    return rounds


def correct_with(name, source):
    """The correct sample notebook of ``name`` with one more code cell, ``source``, at its end."""
    nb = json.loads((SAMPLES / name / "correct.ipynb").read_text())
    cell = {"cell_type": "code", "metadata": {}, "outputs": [], "execution_count": None}
    nb["cells"].append(dict(cell, source=source))
    return nb


@pytest.mark.parametrize("name", list(ASSIGNMENTS))
def test_batch_grader_names_the_same_misconceptions(tmp_path, name):
    subs = tmp_path / "subs"
    subs.mkdir()
    rounds = wrong_rounds(name)
    for k, (source, _) in enumerate(rounds):
        (subs / f"wrong{k}.ipynb").write_text(json.dumps(correct_with(name, source)))
    (subs / "correct.ipynb").write_bytes(SAMPLES.joinpath(name, "correct.ipynb").read_bytes())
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
def test_otter_gives_the_same_scores_on_wrong_values(tmp_path, build_dir):
    """otter's own grading of a notebook with wrong values agrees with the batch grader."""
    from grader.site.exercises import refresh

    name = "arm2r"
    refresh(build_dir)
    zip_path = build_dir / "autograder" / f"{name}-autograder.zip"
    correct = correct_with(name, wrong_rounds(name)[0][0])
    sub = tmp_path / "subs" / "wrong.ipynb"
    sub.parent.mkdir()
    sub.write_text(json.dumps(correct))
    run = batch.grade(name, [sub.parent], tmp_path / "out", jobs=1, progress=False, summary=False)
    ours = run.entries[0]["scores"]
    theirs = {
        t["name"]: float(t["score"])
        for t in otter_run(zip_path, sub, tmp_path / "o")["tests"]
        if "score" in t
    }
    assert ours == theirs


# --------------------------------------------------------------------------- practice attempts
# tests/corpus/values/<assignment>/: realistic first attempts at the practice instances, each
# with the lines ``# expect:`` of what grader.check must say to it (issue 23: "what the student
# wrote, what the check says").

VALUE_CORPUS = ROOT / "tests" / "corpus" / "values"
ATTEMPTS = sorted(VALUE_CORPUS.glob("*/*.py"))


def attempt(path):
    """(expected phrases, the variables it assigns) of a corpus file of practice attempts."""
    text = path.read_text()
    first = text.splitlines()[0]
    assert first.startswith("# ") and len(first) > 10, f"{path}: no description line"
    expect = [l.split(":", 1)[1].strip() for l in text.splitlines() if l.startswith("# expect:")]
    assert expect, f"{path}: no '# expect:' line"
    namespace = {}
    exec(compile(text, str(path), "exec"), namespace)
    variables = {
        c["function"]: namespace[c["function"]]
        for q in ASSIGNMENTS[path.parent.name].value_questions
        for c in all_cases(path.parent.name)[q]
        if c["function"] in namespace
    }
    assert variables, f"{path} assigns no variable of {path.parent.name}"
    return expect, variables


def practice_cases(name, variables):
    return [
        c
        for q in ASSIGNMENTS[name].value_questions
        for c in all_cases(name)[q]
        if c.get("practice") and c["function"] in variables
    ]


def test_every_practice_instance_has_an_attempt_in_the_corpus():
    tried = {v for path in ATTEMPTS for v in attempt(path)[1]}
    practices = {
        c["function"]
        for a in ASSIGNMENTS
        for q in ASSIGNMENTS[a].value_questions
        for c in all_cases(a)[q]
        if c.get("practice")
    }
    assert practices - tried == set()


@pytest.mark.parametrize("path", ATTEMPTS, ids=lambda p: f"{p.parent.name}/{p.stem}")
def test_a_practice_attempt_is_told_what_is_wrong(path):
    """grader.check's own loop (the public cases) fails the attempt and says what the file
    expects; the reference's practice answer passes the same cases."""
    expect, variables = attempt(path)
    cases = practice_cases(path.parent.name, variables)
    with pytest.raises(AssertionError) as err:
        check_cases(variables, cases, REFERENCE)
    for phrase in expect:
        assert phrase in str(err.value), (phrase, str(err.value))
    check_cases(master_answers(path.parent.name), cases, REFERENCE)


@pytest.mark.parametrize("name", sorted({p.parent.name for p in ATTEMPTS}))
def test_the_batch_grader_tells_the_practice_attempts_the_same(tmp_path, name):
    """Each attempt appended to the correct notebook: the batch grader's feedback says the same,
    and only the public test of its question fails (the practice and the forms checked with it:
    the hidden graded answers keep their points)."""
    subs = tmp_path / "subs"
    subs.mkdir()
    paths = sorted((VALUE_CORPUS / name).glob("*.py"))
    for path in paths:
        (subs / f"{path.stem}.ipynb").write_text(json.dumps(correct_with(name, path.read_text())))
    run = batch.grade(name, [subs], tmp_path / "out", jobs=2, progress=False, summary=False)
    entries = {Path(e["submission"]).stem: e for e in run.entries}
    for path in paths:
        entry = entries[path.stem]
        assert entry["status"] == "graded", entry["detail"]
        feedback = (tmp_path / "out" / "feedback" / f"{path.stem}.ipynb.md").read_text()
        for phrase in attempt(path)[0]:
            assert phrase in feedback, (path.name, phrase)
        lost = {q: entry["possible_q"][q] - s for q, s in entry["scores"].items()}
        public = {
            q: sum(c["points"] for c in all_cases(name)[q] if not c["hidden"])
            for q in {c["id"].rsplit("-", 1)[0] for c in practice_cases(name, attempt(path)[1])}
        }
        assert {q: v for q, v in lost.items() if v} == public, path.name
