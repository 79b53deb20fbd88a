"""The autograder zips, run the way Gradescope runs them (:mod:`grader.gradescope`).

Slow: a venv made by pip alone from the zip's environment.yml (built once, a few minutes, cached
under ``_build/``), then otter's ``run_autograder`` through the zip's own ``run_otter.py`` on a
folder laid out like ``/autograder`` (~10 s per submission).
"""

import json

import nbformat
import numpy as np
import pytest

from grader import samples
from grader.cases import GRADED
from grader.exercises import ROOT, all_cases
from grader.gradescope import grading_venv, run_like_gradescope, zip_requirements
from grader.gradescope_run import PLACEHOLDER
from grader.site_exercises import refresh
from kinlab.checks import decode

pytestmark = pytest.mark.slow
BUILD = ROOT / "_build"


@pytest.fixture(scope="module")
def built():
    refresh(BUILD)
    return BUILD


@pytest.fixture(scope="module")
def python(built):
    return grading_venv(zip_requirements(built / "autograder" / "arm2r-autograder.zip"))


def _write(nb, folder, name):
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{name}.ipynb"
    nbformat.validate(nbformat.from_dict(nb))
    path.write_text(json.dumps(nb))
    return path


def _questions(results):
    return {t["name"]: t for t in results["tests"] if "max_score" in t}


def _grade(built, python, name, nb, folder):
    path = _write(nb, folder, name)
    return run_like_gradescope(built / "autograder" / f"{name}-autograder.zip", path, python)


def _answer_cell(nb, function):
    return next(c for c in nb["cells"] if c["cell_type"] == "code"
                and "".join(c["source"]).startswith(f"def {function}("))


def test_arm2r_like_gradescope_correct_full_blank_zero_cheat_zero(built, python, tmp_path):
    made = samples.make("arm2r", built)
    questions = set(all_cases("arm2r"))  # function and value questions
    correct = _grade(built, python, "arm2r", made["correct"], tmp_path / "correct")
    scores = _questions(correct)
    assert set(scores) == questions
    assert all(t["score"] == t["max_score"] > 0 for t in scores.values()), scores
    assert all(t["visibility"] == "visible" for t in scores.values())  # seen at once

    results = _grade(built, python, "arm2r", made["blank"], tmp_path / "blank")
    assert all(t["score"] == 0 for t in _questions(results).values()), results

    cheat = json.loads(json.dumps(made["blank"]))  # the obvious first thing a student tries
    for function in GRADED["arm2r"][1]:
        _answer_cell(cheat, function)["source"] = f"from solutions.arm2r import {function}"
    results = _grade(built, python, "arm2r", cheat, tmp_path / "cheat")
    assert set(_questions(results)) == questions
    assert all(t["score"] == 0 for t in _questions(results).values()), results


def test_a_written_answer_reaches_whoever_grades_by_hand(built, python, tmp_path):
    blank = samples.make("odometry", built)["blank"]
    for cell in blank["cells"]:
        if cell["cell_type"] == "markdown" and PLACEHOLDER in "".join(cell["source"]):
            cell["source"] = "The heading is integrable; the position is not."
    results = _grade(built, python, "odometry", blank, tmp_path / "blank")
    [written] = [t for t in results["tests"] if t["name"].startswith("nonholonomic (written")]
    assert written["output"] == "The heading is integrable; the position is not."
    assert written["visibility"] == "visible" and "score" not in written


def _hidden_numbers(name, question):
    """The hidden random and batch inputs of ``question``, as text cut after 4 decimals (how
    any printout of them starts)."""
    out = set()
    for case in all_cases(name)[question]:
        if case["hidden"] and case["group"] in ("random", "batch"):
            for arg in case["args"]:
                out |= {f"{abs(x):.8f}".split(".")[0] + "." + f"{abs(x):.8f}".split(".")[1][:4]
                        for x in np.ravel(decode(arg))}
    return out


@pytest.fixture(scope="module")
def no_batch(built, python, tmp_path_factory):
    """Gradescope's results for the rotations solved, but with a rot2d that ignores batches."""
    correct = samples.make("rotations", built)["correct"]
    _answer_cell(correct, "rot2d")["source"] = (
        "def rot2d(theta):\n"
        "    c, s = np.cos(theta), np.sin(theta)\n"
        "    return np.array([[c, -s], [s, c]])\n")
    return _grade(built, python, "rotations", correct, tmp_path_factory.mktemp("nobatch"))


def test_a_rot2d_without_batches_loses_visible_points_and_is_told_why(no_batch):
    results = no_batch
    rot2d = _questions(results)["rot2d"]
    assert rot2d["visibility"] == "visible" and 0 < rot2d["score"] < rot2d["max_score"]
    assert "rot2d" in rot2d["output"] and "batch" in rot2d["output"]
    public = next(t for t in results["tests"] if t["name"] == "Public Tests")
    assert "rot2d" in public["output"] and public["status"] == "failed"  # grader.check says so too
    others = _questions(results)
    assert all(t["score"] == t["max_score"] for q, t in others.items() if q != "rot2d")


def test_what_gradescope_shows_holds_no_hidden_input(no_batch):
    text = json.dumps(no_batch["tests"])
    assert [x for x in _hidden_numbers("rotations", "rot2d") if x in text] == []
