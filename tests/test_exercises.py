"""The exercises' cases and masters, in-process (fast): the otter runs are in test_assign.py."""

import json

import nbformat
import numpy as np
import pytest

from grader.exercises.assign import (
    master_config,
    master_in_sync,
    read_master,
    render_tests,
    solution_cells,
    solution_source,
)
from grader.bank import ASSIGNMENTS, REFERENCE, all_cases
from grader.bank.question import PUBLIC
from kinlab.checks import groups
from grader.bank import question as question_record
from kinlab.checks import evaluate, judge

NAMES = list(ASSIGNMENTS)


def test_assignments_match_the_graded_functions_and_chapters():
    assert NAMES == list(ASSIGNMENTS)
    for a in ASSIGNMENTS.values():
        assert a.folder.is_dir(), a.folder
        assert a.master.is_file(), a.master
        assert a.master.name.endswith("-master.ipynb")  # the site build excludes this pattern


@pytest.mark.parametrize("name", NAMES)
def test_cases_are_deterministic_and_well_formed(name):
    first, second = all_cases(name), all_cases(name)
    assert json.dumps(first, sort_keys=True) == json.dumps(second, sort_keys=True)
    assert list(first) == [q.name for q in ASSIGNMENTS[name].questions]
    ids = [c["id"] for cases in first.values() for c in cases]
    assert len(ids) == len(set(ids))
    for question, cases in first.items():
        kinds = {g for g, _, _ in groups(cases)}
        if (
            question in ASSIGNMENTS[name].value_questions
        ):  # tests/test_value_questions.py has the rest
            assert PUBLIC in kinds and all(c["kind"] == "value" and not c["args"] for c in cases)
            assert json.loads(json.dumps(cases)) == cases
            continue
        assert PUBLIC in kinds and len(kinds) >= 3, (question, kinds)
        assert all(c["hidden"] == (c["group"] != PUBLIC) for c in cases)
        names = question_record(name, question).names
        assert all(c["points"] > 0 and c["function"] in names for c in cases)
        assert json.loads(json.dumps(cases)) == cases  # plain data


def test_hidden_cases_cover_the_edge_cases_of_the_issue():
    arm = all_cases("arm2r")
    q2s = [c["args"][1].get("value") for c in arm["fk_2r"]]
    assert 0.0 in q2s and np.pi in q2s
    assert any(c["args"][0]["kind"] == "array" for c in arm["fk_2r"] if c["group"] == "batch")
    assert any(c["expect"]["kind"] == "error" and c["hidden"] for c in arm["ik_2r"])
    rot = [c for c in all_cases("rotations")["elementary"] if c["function"] == "rotz"]
    angles = [c["args"][0].get("value") for c in rot if c["args"][0]["kind"] == "number"]
    assert any(a > 2 * np.pi for a in angles) and any(a < 0 for a in angles)
    notes = " ".join(c.get("note", "") for cases in all_cases("odometry").values() for c in cases)
    assert "straight driving" in notes and "turning on the spot" in notes


@pytest.mark.parametrize("name", NAMES)
def test_reference_scores_full_marks(name):
    for question, cases in all_cases(name).items():
        for case in (
            cases if question not in ASSIGNMENTS[name].value_questions else ()
        ):  # values: elsewhere
            verdict = judge(case, evaluate(REFERENCE[case["function"]], case), REFERENCE)
            assert verdict.passed, verdict.message


@pytest.mark.parametrize("name", NAMES)
def test_master_is_in_sync_with_the_cases(name):
    assert master_in_sync(name), (
        f"{name}: run `python -m grader assign --sync` to regenerate the master's test cells"
    )


@pytest.mark.parametrize("name", NAMES)
def test_master_layout(name):
    nb = read_master(name)
    config = master_config(nb)
    assert config["name"] == name
    assert "kinlab" in config["files"] and "hidden" in config["autograder_files"]
    assert "hidden" not in config["files"] and "solutions" not in config["files"]
    assert config["tests"] == {"files": True, "ok_format": False}
    defs = {src.split("(")[0][4:]: src for src in solution_cells(nb) if src.startswith("def ")}
    assert set(ASSIGNMENTS[name].functions) <= set(defs), (
        "every graded function has a solution cell"
    )
    for cell in nb.cells:
        if cell.cell_type == "code":
            assert not cell.outputs, "masters are committed without outputs"
        if "otter_ignore" in cell.metadata.get("tags", []):  # widget cells: guarded, skipped
            assert "try:" in cell.source and "except Exception" in cell.source
    assert list(render_tests(name)) == [q.name for q in ASSIGNMENTS[name].questions]


@pytest.mark.parametrize("name", NAMES)
def test_master_solutions_score_full_marks_in_process(name):
    """The same check otter runs on the solutions notebook, without a kernel."""
    from grader.exercises.assign import TRUSTED_TIP_2R

    namespace = {}
    exec(solution_source(name), namespace)
    exec(TRUSTED_TIP_2R, namespace)  # what the hidden IK tests bring
    for cases in all_cases(name).values():
        for case in cases:
            verdict = judge(
                case,
                evaluate(namespace[case["function"]], case),
                {"fk_2r": namespace["tip_2r"]} if case["hidden"] else None,
            )
            assert verdict.passed, verdict.message


def test_masters_are_valid_notebooks():
    for a in ASSIGNMENTS.values():
        nbformat.validate(nbformat.read(a.master, as_version=4))


def _ndim(encoded):
    """Dimensions of an encoded value (a tuple: the most of its items; an error: None)."""
    if encoded["kind"] == "tuple":
        return max(_ndim(item) for item in encoded["items"])
    if encoded["kind"] == "error":
        return None
    return len(encoded.get("shape", ()))


@pytest.mark.parametrize("name", NAMES)
def test_public_checks_show_batches_and_bad_input_before_the_hidden_tests_grade_them(name):
    """What a hidden test grades (a batch, an error for bad input), a public case shows first."""
    for question, cases in all_cases(name).items():
        public = [c for c in cases if c["group"] == PUBLIC]
        hidden = {c["group"] for c in cases if c["hidden"]}
        dims = [_ndim(c["expect"]) for c in public if _ndim(c["expect"]) is not None]
        if "batch" in hidden:
            assert max(dims) > min(dims), f"{question}: no public batch case"
        if any(c["expect"]["kind"] == "error" for c in cases if c["hidden"]):
            assert any(c["expect"]["kind"] == "error" for c in public), (
                f"{question}: no public case with bad input"
            )


def test_the_hidden_ik_tests_bring_a_tip_formula_that_is_the_reference_fk():
    from hypothesis import given, strategies as st
    from hypothesis.extra.numpy import arrays

    from grader.exercises.assign import TRUSTED_TIP_2R

    namespace = {}
    exec(TRUSTED_TIP_2R, namespace)
    tip = namespace["tip_2r"]
    angles = arrays(float, 5, elements=st.floats(-10, 10))
    lengths = st.floats(0.01, 10)

    @given(angles, angles, lengths, lengths)
    def agrees(q1, q2, l1, l2):
        want = REFERENCE["fk_2r"](q1, q2, l1, l2)[..., :2]
        np.testing.assert_allclose(tip(q1, q2, l1, l2), want, rtol=0, atol=1e-12 * (l1 + l2))
        np.testing.assert_allclose(
            tip(q1[0], q2[0], l1, l2), want[0], rtol=0, atol=1e-12 * (l1 + l2)
        )

    agrees()
    cells = render_tests("arm2r")["ik_2r"]
    assert all("solutions" not in cell for cell in cells)
    assert sum('reference={"fk_2r": tip_2r}' in cell for cell in cells) == 3


def test_masters_agree_with_the_reference_on_the_drifts_of_issue_9():
    """The prompt, the master's solution, the reference and a hidden case say the same thing:
    invert_transform refuses a reflection, rotation_from_axes refuses left-handed axes, and the
    odometry functions accept the midpoint rule that the chapter teaches."""
    import re

    for name, function, phrase in (
        ("transforms", "invert_transform", "a reflection is refused"),
        ("rotations", "rotation_from_axes", "left-handed axes"),
        ("odometry", "odometry_step", 'method="midpoint"'),
        ("odometry", "integrate_odometry", '"midpoint"'),
    ):
        prompts = " ".join(c.source for c in read_master(name).cells if c.cell_type == "markdown")
        assert phrase in re.sub(r"\s+", " ", prompts), (name, phrase)
        namespace = {}
        exec(solution_source(name), namespace)
        cases = all_cases(name)[function]
        drift = [
            c
            for c in cases
            if c["hidden"]
            and (
                "reflection" in c.get("note", "")
                or "left-handed" in c.get("note", "")
                or c["kwargs"].get("method", {}).get("value") == "midpoint"
            )
        ]
        assert drift, function
        for case in drift:
            assert judge(case, evaluate(namespace[function], case), REFERENCE).passed, case["id"]
            assert judge(case, evaluate(REFERENCE[function], case), REFERENCE).passed, case["id"]


def _student_code(nb):
    """What the student notebook shows of the master's code cells: everything but the lines
    between ``# BEGIN SOLUTION`` and ``# END SOLUTION`` and those marked ``# SOLUTION``."""
    shown = []
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        inside = False
        for line in cell.source.splitlines():
            if line.strip() == "# BEGIN SOLUTION":
                inside = True
            elif line.strip() == "# END SOLUTION":
                inside = False
            elif not inside and not line.rstrip().endswith("# SOLUTION"):
                shown.append(line)
    return shown


# The formulas that the prompts used to print (issue 9): the student derives them from the chapter.
ANSWERS_NOT_IN_PROMPTS = {
    "frames": ["B^T p", "B @ c", "= B c"],
    "rotations": [
        r"\cos\theta & -\sin\theta",
        "minus sign sits in the bottom row",
        r"\hat A_i \cdot \hat B_j",
        "A_i . B_j",
    ],
    "transforms": ["-R^T p", r"R q + p", "[[R^T", r"R\,Q_B + p"],
    "arm2r": [
        r"l_1\cos q_1 + l_2\cos(q_1+q_2)",
        r"\arccos",
        r"\cos q_2 = \frac",
        r"l_1(\cos q_1, \sin q_1)",
    ],
    "odometry": [
        r"\frac{r(\dot\phi_l + \dot\phi_r)}{2}",
        r"R_z(\theta)\,\xi_R",
        "rotz(theta) @",
        r"\Delta s = r(\Delta\phi_l",
        r"\operatorname{sinc}(\Delta\theta/2)$ (with",
    ],
}


@pytest.mark.parametrize("name", list(ANSWERS_NOT_IN_PROMPTS))
def test_prompts_point_at_the_chapter_instead_of_printing_the_answer(name):
    """Neither the prompts nor what the student sees of the answer cells (the ``def`` line and
    the docstring of a stub) print the formula the question asks for."""
    prompts = [c.source for c in read_master(name).cells if c.cell_type == "markdown"]
    text = "\n".join(prompts + _student_code(read_master(name)))
    for formula in ANSWERS_NOT_IN_PROMPTS[name]:
        assert formula not in text, (name, formula)
    graded = [p for p in prompts if p.startswith("## ") and "(written" not in p]
    assert all("chapter" in p or "question" in p for p in graded), [
        p.splitlines()[0] for p in graded if "chapter" not in p and "question" not in p
    ]


@pytest.mark.parametrize("name", NAMES)
def test_prompt_tables_have_named_columns(name):
    """A table's header cells have words a screen reader can read: not empty, not math alone
    (axe-core's empty-table-header, seen on the exercise pages of the site)."""
    for cell in read_master(name).cells:
        lines = cell.source.splitlines() if cell.cell_type == "markdown" else []
        for head, rule in zip(lines, lines[1:]):
            if head.startswith("|") and set(rule) <= set("|-: ") and "---" in rule:
                names = [h.strip() for h in head.strip("|").split("|")]
                bare = [
                    h
                    for h in names
                    if not h.replace("$", "").strip() or (h.startswith("$") and h.endswith("$"))
                ]
                assert not bare, (name, head)


@pytest.mark.parametrize("name", NAMES)
def test_the_introduction_has_no_math(name):
    """The first screen of an exercise page on a phone is its introduction: math there is raw
    TeX until MathJax has typeset it, and the paragraphs reflow (a layout shift of 0.1-0.2 at
    390 px). Code names (`q1`, `theta`) say the same without it."""
    intro = next(c.source for c in read_master(name).cells if c.cell_type == "markdown")
    assert "$" not in intro, name
