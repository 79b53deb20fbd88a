"""The question bank (grader.bank): masters, cases and samples agree with its records; each
assignment's catalogue of mistakes belongs to its questions; the overview table and the README's
copy of it."""

import ast
import json
from pathlib import Path

import pytest
import yaml

from grader.bank import (
    ASSIGNMENTS,
    all_cases,
    arm2r,
    frames,
    odometry,
    question,
    rotations,
    transforms,
)
from grader.bank.overview import summary, table
from grader.exercises import samples
from grader.exercises.assign import read_master

README = Path(__file__).resolve().parent.parent / "README.md"
SAMPLES = Path(samples.__file__).parent
START, END = "<!-- questions table -->\n", "<!-- end of questions table -->"


def test_readme_carries_the_current_table():
    text = README.read_text()
    assert START in text and END in text
    shown = text.split(START, 1)[1].split(END, 1)[0]
    assert shown.strip() == table().strip(), (
        "README: paste grader.bank.overview.table() between the questions-table markers"
    )


def test_every_question_is_listed_with_its_points_and_what_it_names():
    for name in ASSIGNMENTS:
        listed = summary(name)
        assert list(listed) == list(all_cases(name))
        for q in listed.values():
            assert q.points == sum(c["points"] for c in all_cases(name)[q.name]) > 0
            assert q.misconceptions, f"{q.name} names no misconception"
            assert q.instant in ("value (public inputs)", "value", "form", "practice + form")


def _question_blocks(nb):
    """{question name: [code cell sources inside its solution blocks]} of a master (graded ones)."""
    out, current, inside = {}, None, False
    for cell in nb.cells:
        text = cell.source
        if cell.cell_type == "raw" and text.startswith("# BEGIN QUESTION"):
            config = yaml.safe_load(text.partition("\n")[2]) or {}
            current = None if config.get("manual") else config["name"]
            if current:
                out[current] = []
        elif cell.cell_type == "raw" and text.startswith("# END QUESTION"):
            current = None
        elif cell.cell_type == "raw" and text.startswith("# BEGIN SOLUTION"):
            inside = True
        elif cell.cell_type == "raw" and text.startswith("# END SOLUTION"):
            inside = False
        elif inside and current and cell.cell_type == "code":
            out[current].append(text)
    return out


def _defined(sources):
    """Names that code defines at top level: functions and assigned variables."""
    names = []
    for source in sources:
        for node in ast.parse(source).body:
            if isinstance(node, ast.FunctionDef):
                names.append(node.name)
            elif isinstance(node, ast.Assign):
                names += [t.id for t in node.targets if isinstance(t, ast.Name)]
    return names


@pytest.mark.parametrize("name", list(ASSIGNMENTS))
def test_every_master_registry_entry_and_sample_agree(name):
    """The registry says which questions an assignment has and what each asks for; the master
    has exactly those questions, each answer cell defines exactly those names, every case
    exercises one of them, and the samples' answer cells are the same."""
    entry = ASSIGNMENTS[name]
    blocks = _question_blocks(read_master(name))
    assert sorted(blocks) == sorted(q.name for q in entry.questions)
    cases = all_cases(name)
    assert list(cases) == [q.name for q in entry.questions]
    for q in entry.questions:
        assert _defined(blocks[q.name]) == list(q.names), q.name
        assert {c["function"] for c in cases[q.name]} == set(q.names), q.name
        assert all(c.get("kind", "function") == q.kind for c in cases[q.name]), q.name
    for kind in ("correct", "blank"):
        sample = json.loads((SAMPLES / name / f"{kind}.ipynb").read_text())
        answers = [f for _, f in samples._answer_cells(sample)]
        firsts = [
            q.names[0] if q.kind == "value" else f
            for q in entry.questions
            for f in q.names
            if q.kind == "function" or f == q.names[0]
        ]
        assert sorted(answers) == sorted(firsts), kind


MODULES = (frames, rotations, transforms, arm2r, odometry)


def test_each_assignment_module_holds_its_questions_builders_and_mistakes():
    """A question's builder is a function of its assignment's module, and its mistakes are that
    module's catalogue entries (the objects themselves)."""
    assert list(ASSIGNMENTS) == [m.ASSIGNMENT.name for m in MODULES]
    for module in MODULES:
        for q in module.ASSIGNMENT.questions:
            assert callable(q.builder) and vars(module)[q.builder.__name__] is q.builder, q.name
            for key, mistakes in q.mistakes.items():
                assert mistakes == list(module.MISTAKES.get(key, ())), (q.name, key)


NEW_IN_ISSUE_9 = (
    "elementary",
    "compose",
    "invert_rotation",
    "camera_to_world",
    "world_to_camera",
    "wheel_speeds",
    "odometry_from_ticks",
    "calibrate_drive",
)
"""The function questions the exercises gained for understanding (the value questions too)."""


def test_every_question_names_its_misconceptions():
    """Every question's feedback names at least one misconception; the new ones (and every value
    question) at least two, each reached through the registry record."""
    for name, a in ASSIGNMENTS.items():
        for q in a.questions:
            named = summary(name)[q.name].misconceptions
            catalogued = {m.name for ms in q.mistakes.values() for m in ms}
            assert named, q.name
            if q.kind == "value" or q.name in NEW_IN_ISSUE_9:
                assert len(named) >= 2, (q.name, named)
            if q.kind == "function":  # value questions may share a catalogue entry by kind
                assert set(named) == catalogued, (q.name, set(named) ^ catalogued)


def test_no_catalogued_mistake_without_its_question():
    for module in MODULES:
        held = {k for q in module.ASSIGNMENT.questions for k in q.mistakes}
        assert set(module.MISTAKES) <= held, set(module.MISTAKES) - held


def test_points_are_where_the_kinematics_is():
    """At most a tenth of the points on batches and bad input, at most a quarter on transcribing
    a formula the book prints, at least half on applying its method or reasoning."""
    total, requirements, asks = 0.0, 0.0, dict.fromkeys(("transcribe", "apply", "reason"), 0.0)
    for name in ASSIGNMENTS:
        for q, cases in all_cases(name).items():
            for case in cases:
                total += case["points"]
                asks[question(name, q).asks] += case["points"]
                if case["group"] == "batch" or case["expect"].get("kind") == "error":
                    requirements += case["points"]
    assert requirements <= total / 10, (requirements, total)
    assert asks["transcribe"] <= total / 4, asks
    assert asks["apply"] + asks["reason"] >= total / 2, asks
