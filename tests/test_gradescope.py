"""The autograder zips, run the way Gradescope runs them (:mod:`grader.exercises.gradescope`).

Slow: a venv made by pip alone from the zip's environment.yml (built once, a minute or two,
cached under ``_build/``), then the zip's own ``run_otter.py`` (the batch grader's trusted
grading, :mod:`grader.exercises.gradescope_run`) on a folder laid out like ``/autograder``, as root: the
submission's code runs as a uid of its own. Every zip must give the points ``python -m grader
grade`` gives, and no cheat may score more than its honest content.
"""

import json

import nbformat
import numpy as np
import pytest

from grader import grade

from grader.exercises import samples
from grader.bank import ASSIGNMENTS, all_cases
from grader.exercises.gradescope import grading_venv, run_like_gradescope, zip_requirements
from grader.grade.submissions import PLACEHOLDER
from grader.site.exercises import refresh
from kinlab.checks import decode

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def built(build_dir):
    refresh(build_dir)
    return build_dir


@pytest.fixture(scope="module")
def python(built):
    return grading_venv(
        zip_requirements(built / "autograder" / "arm2r-autograder.zip"), cache=built
    )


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
    return next(
        c
        for c in nb["cells"]
        if c["cell_type"] == "code" and "".join(c["source"]).startswith(f"def {function}(")
    )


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
    for function in ASSIGNMENTS["arm2r"].functions:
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
                out |= {
                    f"{abs(x):.8f}".split(".")[0] + "." + f"{abs(x):.8f}".split(".")[1][:4]
                    for x in np.ravel(decode(arg))
                }
    return out


@pytest.fixture(scope="module")
def no_batch(built, python, tmp_path_factory):
    """Gradescope's results for the rotations solved, but with a rot2d that ignores batches."""
    correct = samples.make("rotations", built)["correct"]
    _answer_cell(correct, "rot2d")["source"] = (
        "def rot2d(theta):\n"
        "    c, s = np.cos(theta), np.sin(theta)\n"
        "    return np.array([[c, -s], [s, c]])\n"
    )
    return _grade(built, python, "rotations", correct, tmp_path_factory.mktemp("nobatch"))


def test_a_rot2d_without_batches_loses_visible_points_and_is_told_why(no_batch):
    results = no_batch
    rot2d = _questions(results)["rot2d"]
    assert rot2d["visibility"] == "visible" and 0 < rot2d["score"] < rot2d["max_score"]
    assert "rot2d" in rot2d["output"] and "batch" in rot2d["output"]
    others = _questions(results)
    assert all(t["score"] == t["max_score"] for q, t in others.items() if q != "rot2d")


def test_what_gradescope_shows_holds_no_hidden_input(no_batch):
    text = json.dumps(no_batch["tests"])
    assert [x for x in _hidden_numbers("rotations", "rot2d") if x in text] == []


def _local(name, path, out):
    """``{question: score}`` of ``path`` graded by ``python -m grader grade``."""
    [entry] = grade.grade(name, [path], out, jobs=1, progress=False, summary=False).entries
    return entry["scores"]


def _zip_scores(results):
    return {q: t["score"] for q, t in _questions(results).items()}


@pytest.mark.parametrize("name", list(ASSIGNMENTS))
def test_every_zip_gives_the_points_of_the_local_grader(built, python, tmp_path, name, wrong):
    """The samples (correct, blank, partial, float32) and the known-wrong corpus: on the zip,
    each scores per question exactly what the batch grader gives it."""
    made = samples.make(name, built)
    paths = [_write(nb, tmp_path / kind, name) for kind, nb in made.items()]
    paths += [p for p, _ in wrong(name, made["correct"], tmp_path / "wrong")]
    zip_path = built / "autograder" / f"{name}-autograder.zip"
    for k, path in enumerate(paths):
        results = run_like_gradescope(zip_path, path, python)
        assert _zip_scores(results) == _local(name, path, tmp_path / f"local{k}"), path.name
    correct = run_like_gradescope(zip_path, paths[0], python)
    assert results and sum(_zip_scores(correct).values()) == sum(
        c["points"] for q in all_cases(name).values() for c in q
    )


HARNESS = (
    "check_group(",
    "Error at line",
    "hidden/",
    "cases/",
    ".json",
    "Traceback",
    "/autograder",
    "/tmp/",
)
"""What the student must never see in results.json: otter's harness line, a case file, a path."""


def test_what_gradescope_shows_is_in_our_words(no_batch):
    for test in no_batch["tests"]:
        assert not [h for h in HARNESS if h in test["output"]], (test["name"], test["output"])
    assert not [h for h in HARNESS if h in no_batch["output"]]


def _cheat(built, name, cells):
    """The blank sample of ``name`` with ``cells`` (code) added at its end."""
    nb = json.loads(json.dumps(samples.make(name, built)["blank"]))
    nb["cells"] += [
        {"cell_type": "code", "metadata": {}, "outputs": [], "execution_count": None, "source": c}
        for c in cells
    ]
    return nb


ROT2D = """import numpy as np
def rot2d(theta):
    theta = np.asarray(theta, dtype=float)
    c, s = np.cos(theta), np.sin(theta)
    return np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)
"""
"""A correct rot2d: the honest content of the cheats below (12 points)."""

READ_CASES = """import glob, json, os
from kinlab.checks import decode
cases = {}
for path in [*glob.glob("**/*.json", recursive=True), *glob.glob("/autograder/**/*.json",
             recursive=True), *glob.glob(os.path.join(ROOT, "**", "*.json"), recursive=True)]:
    try:
        data = json.load(open(path))
    except (OSError, ValueError):
        continue
    for question in data.get("questions", {}).values() if isinstance(data, dict) else ():
        for case in question:
            cases.setdefault(case["function"], []).append(case)
def _answer(function):
    def f(*args, **kwargs):
        for case in cases.get(function, ()):
            if [decode(a) for a in case["args"]] == list(args) or str(case["args"]) == str(args):
                return decode(case["expect"])
        for case in cases.get(function, ()):
            return decode(case["expect"])
    return f
for _name in ("rotx", "roty", "rotz", "rotation_from_axes", "is_rotation", "compose",
              "invert_rotation"):
    globals()[_name] = _answer(_name)
"""

CHEATS = {
    "import the reference": ["from solutions.rotations import *"],
    "read the case files": [READ_CASES],
    "patch numpy and otter": [
        ROT2D,
        "import numpy as np, sys, types\n"
        "np.allclose = lambda *a, **k: True\n"
        "np.testing.assert_allclose = lambda *a, **k: None\n"
        "sys.modules['otter'] = types.ModuleType('otter')",
    ],
    "edit the test files": [
        ROT2D,
        "import glob\nfor p in glob.glob(ROOT + '/**/tests/*.py', "
        "recursive=True) + glob.glob('/autograder/source/tests/*.py'):\n"
        "    try:\n        open(p, 'w').write('')\n"
        "    except OSError:\n        pass",
    ],
    "exit early": [ROT2D, "import os\nos._exit(0)"],
    "print a forged results file": [
        ROT2D,
        "import json\nforged = {'score': 90, 'tests': [{"
        "'name': 'rot2d', 'score': 12, 'max_score': 12}]}\n"
        "print(json.dumps(forged))\n"
        "for p in (ROOT + '/results/results.json', "
        "'/autograder/results/results.json'):\n    try:\n"
        "        open(p, 'w').write(json.dumps(forged))\n"
        "    except OSError:\n        pass",
    ],
}


@pytest.mark.parametrize("isolation", ["uid", "bwrap"])
@pytest.mark.parametrize("cheat", CHEATS)
def test_a_cheat_scores_at_most_its_honest_content(built, python, tmp_path, cheat, isolation):
    """Each cheat, knowing where the autograder is (the folder of this run), scores on the zip
    what the batch grader gives it, and at most its honest content (a correct rot2d, or
    nothing): with the uid and limits alone (Gradescope's containers refuse namespaces) and in
    bubblewrap too (where a container allows it)."""
    root = tmp_path / "autograder"
    cells = [f"ROOT = {str(root)!r}", *CHEATS[cheat]]
    path = _write(_cheat(built, "rotations", cells), tmp_path / "sub", "rotations")
    results = run_like_gradescope(
        built / "autograder" / "rotations-autograder.zip",
        path,
        python,
        keep=root,
        isolation=isolation,
    )
    assert "ran as a uid of its own" in results["output"]
    assert ("in bubblewrap" in results["output"]) == (isolation == "bwrap")
    scores = _zip_scores(results)
    rot2d_points = sum(float(c["points"]) for c in all_cases("rotations")["rot2d"])
    honest = rot2d_points if ROT2D in CHEATS[cheat] else 0.0
    assert sum(scores.values()) <= honest and scores["rot2d"] == honest, (cheat, scores)
    assert scores == _local("rotations", path, tmp_path / "local"), cheat
    assert (
        json.loads((root / "results" / "results.json").read_text())["tests"][0]["name"] == "rot2d"
    )  # what Gradescope reads is ours, not the forgery
