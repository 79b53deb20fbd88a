"""The registry of questions (grader.questions): masters, cases, samples and the old tables agree
with it; the overview table and the README's copy of it."""

import ast
import json
from pathlib import Path

import pytest
import yaml

from grader import exercises, samples
from grader.assign import read_master
from grader.exercises import all_cases
from grader.questions import ASSIGNMENTS, summary, table

README = Path(__file__).resolve().parent.parent / "README.md"
SAMPLES = Path(samples.__file__).parent
START, END = "<!-- questions table -->\n", "<!-- end of questions table -->"


def test_readme_carries_the_current_table():
    text = README.read_text()
    assert START in text and END in text
    shown = text.split(START, 1)[1].split(END, 1)[0]
    assert shown.strip() == table().strip(), "README: paste grader.questions.table() between " \
                                             "the questions-table markers"


def test_every_question_is_listed_with_its_points_and_what_it_names():
    for name in ASSIGNMENTS:
        listed = summary(name)
        assert list(listed) == list(all_cases(name))
        for q in listed.values():
            assert q.points == sum(c["points"] for c in all_cases(name)[q.name]) > 0
            assert q.misconceptions, f"{q.name} names no misconception"
            assert q.instant in ("value (public inputs)", "value", "form",
                                 "value (example) + form")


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
        assert q.builder in vars(exercises) and callable(vars(exercises)[q.builder]), q.builder
    for kind in ("correct", "blank"):
        sample = json.loads((SAMPLES / name / f"{kind}.ipynb").read_text())
        answers = [f for _, f in samples._answer_cells(sample)]
        firsts = [q.names[0] if q.kind == "value" else f for q in entry.questions for f in q.names
                  if q.kind == "function" or f == q.names[0]]
        assert sorted(answers) == sorted(firsts), kind


def test_old_tables_are_views_of_the_registry():
    from grader import cases as cases_module
    for a in ASSIGNMENTS.values():
        assert cases_module.GRADED[a.name] == (a.module, a.functions)
        assert exercises.VALUE_QUESTIONS[a.name] == [q.name for q in a.questions
                                                     if q.kind == "value"]
        for q in a.questions:
            for f in q.names if q.kind == "function" else ():
                assert exercises._BUILDERS[f] is vars(exercises)[q.builder]
                assert cases_module.COMPARE.get(f, cases_module.TOLERANCE) == \
                    (q.compare or cases_module.TOLERANCE)
    assert exercises.ASSIGNMENTS is ASSIGNMENTS


NEW_IN_ISSUE_9 = ("elementary", "compose", "invert_rotation", "camera_to_world", "world_to_camera",
                  "wheel_speeds", "odometry_from_ticks", "calibrate_drive")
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
    from grader.mistakes import MISTAKES
    asked = {f for a in ASSIGNMENTS.values() for q in a.questions if q.kind == "function"
             for f in q.names}
    assert set(MISTAKES) <= asked, set(MISTAKES) - asked


def test_points_are_where_the_kinematics_is():
    """At most a tenth of the points on batches and bad input, at most a quarter on transcribing
    a formula the book prints, at least half on applying its method or reasoning."""
    from grader.questions import question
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
