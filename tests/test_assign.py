"""``grader assign`` end to end: otter assign, otter run, and the student notebook in a fresh venv.

Slow (otter runs ~6.5 s per notebook; a fresh venv the first time, cached under ``_build/``):
one otter run per assignment for the solutions, one for the untouched student notebook and one
for a notebook made of the corpus's wrong implementations.
"""

import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import nbformat
import pytest

from grader.exercises import assign
from grader.exercises.assign import STUDENT_REQUIREMENTS, render_tests, solution_source
from grader.bank import ASSIGNMENTS, all_cases
from grader.site.exercises import refresh, view_paths

pytestmark = pytest.mark.slow
NAMES = list(ASSIGNMENTS)
QUESTIONS = {name: list(all_cases(name)) for name in NAMES}
"""The graded questions of each assignment (functions and values), as otter names its tests."""
CORPUS = Path(__file__).parent / "corpus" / "wrong"


@pytest.fixture(scope="module")
def built(build_dir):
    """The student folders and autograders of the session's build (regenerated if stale)."""
    refresh(build_dir)
    return build_dir


def otter_run(zip_path, notebook, out):
    """Grade ``notebook`` with ``otter run``; returns {question: (score, max)} and the output."""
    results = assign.otter_run(zip_path, notebook, out)
    scores = {
        t["name"]: (t["score"], t["max_score"])
        for t in results["tests"]
        if t.get("max_score") is not None
    }
    return scores, json.dumps(results)


@pytest.mark.parametrize("name", NAMES)
def test_layout_of_student_and_autograder_outputs(built, name):
    student = built / "student" / name
    assert (student / f"{name}.ipynb").is_file() and (student / "kinlab" / "checks.py").is_file()
    assert (student / "cases" / f"{name}.json").is_file()
    assert not (student / "hidden").exists() and not (student / "solutions").exists()
    assert (student / "requirements.txt").read_text().split() == STUDENT_REQUIREMENTS
    assert sorted(p.stem for p in (student / "tests").glob("*.py")) == sorted(QUESTIONS[name])
    nb = nbformat.read(student / f"{name}.ipynb", as_version=4)
    assert set(nb.metadata) <= {"kernelspec", "language_info", "otter"}
    assert nb.metadata["otter"] == {"assignment_name": name}
    assert all(not c.get("outputs") for c in nb.cells)
    nbformat.validate(nb)
    nbformat.validate(nbformat.read(built / "autograder" / name / f"{name}.ipynb", as_version=4))
    export = [c.source for c in nb.cells if "grader.export(" in c.source]
    assert len(export) == 1 and "run_tests" not in export[0]  # a second, not ten: no grading
    with zipfile.ZipFile(built / "autograder" / f"{name}-autograder.zip") as zf:
        members = set(zf.namelist())
        text = {m: zf.read(m).decode() for m in members}
    kinlab = {f"files/kinlab/{p.name}" for p in assign.KINLAB.glob("*.py")}
    assert members == {
        "run_autograder",
        "run_otter.py",
        "setup.sh",
        "environment.yml",
        "otter_config.json",
        "written.json",
        f"files/cases/{name}.json",
        f"files/hidden/{name}.json",
        *kinlab,
        *(f"tests/{q}.py" for q in QUESTIONS[name]),
        *(f"grading/{m}" for m in assign.KIT),
        "grading/cases.json",
    }
    assert not [m for m, t in text.items() if re.search(r"(import|from) solutions\b", t)]
    assert text["run_otter.py"] == assign.RUN_PROGRAM.read_text()
    assert text["grading/runner.py"] == (assign.GRADE / "runner.py").read_text()
    assert json.loads(text["grading/cases.json"]) == json.loads(
        json.dumps({"assignment": name, "questions": all_cases(name)})
    )
    assert text["setup.sh"].endswith(assign.SETUP)
    with zipfile.ZipFile(built / "student" / f"{name}.zip") as zf:
        assert f"{name}/{name}.ipynb" in zf.namelist()
    exercise, download = view_paths(name)
    view = nbformat.read(exercise, as_version=4)
    assert view.metadata["mystnb"] == {"execution_mode": "off"}
    assert any("{download}" in c.source for c in view.cells) and download.is_file()


HARNESS = (
    "Error at line",
    "check_group",
    "cases/",
    "hidden/",
    ".json",
    "AssertionError",
    "Traceback",
    "the line above",
)
"""What otter's own rendering of a failed check shows and the student must not see."""


@pytest.mark.parametrize("name", NAMES)
def test_grader_check_shows_the_feedback_alone(built, name, tmp_path, monkeypatch):
    """``grader.check`` in the student's folder, on a wrong answer to every question: the text
    is the feedback alone, no harness line, test or case file, with its quotes kept."""
    import otter

    student = tmp_path / name
    shutil.copytree(built / "student" / name, student)
    monkeypatch.chdir(student)
    notebook = otter.Notebook(f"{name}.ipynb")
    for question, cases in all_cases(name).items():
        env = {
            c["function"]: (lambda *a, **k: 0.0) if c.get("kind") != "value" else "ACD"
            for c in cases
        }
        shown = repr(notebook.check(question, global_env=env))
        assert "❌" in shown and "your " in shown, (question, shown)
        assert not [h for h in HARNESS if h in shown], (question, shown)
        if any(c.get("kind") == "value" for c in cases):
            assert "'ACD'" in shown, (question, shown)


def _replace_definitions(nb, definitions):
    """Replace the cell that defines each function in ``definitions`` with the given source."""
    for cell in nb.cells:
        for name, source in definitions.items():
            if cell.cell_type == "code" and cell.source.startswith(f"def {name}("):
                cell.source = source
    return nb


def _wrong_definitions(name):
    """{function: (corpus source, expected phrases)}: the first corpus file per function."""
    out = {}
    for path in sorted((CORPUS / name).glob("*.py")):
        src = path.read_text()
        expect = [l.split(":", 1)[1].strip() for l in src.splitlines() if l.startswith("# expect:")]
        for function in QUESTIONS[name]:
            if f"\ndef {function}(" in src and function not in out:
                out[function] = (
                    "\n".join(l for l in src.splitlines() if not l.startswith("#")),
                    expect,
                )
    return out


@pytest.mark.parametrize("name", NAMES)
def test_otter_scores_solutions_full_blank_zero_and_wrong_less(built, name, tmp_path):
    zip_path = built / "autograder" / f"{name}-autograder.zip"
    solved = built / "autograder" / name / f"{name}.ipynb"
    scores, _ = otter_run(zip_path, solved, tmp_path / "solved")
    assert set(scores) == set(QUESTIONS[name])
    assert all(s == m and m > 0 for s, m in scores.values()), scores

    blank = built / "student" / name / f"{name}.ipynb"
    scores, _ = otter_run(zip_path, blank, tmp_path / "blank")
    assert set(scores) == set(QUESTIONS[name]) and all(s == 0 for s, _ in scores.values()), scores

    wrong = _wrong_definitions(name)
    assert wrong, f"no corpus file for {name}"
    nb = _replace_definitions(
        nbformat.read(solved, as_version=4), {f: src for f, (src, _) in wrong.items()}
    )
    (tmp_path / "wrong").mkdir()
    nbformat.write(nb, tmp_path / "wrong" / f"{name}.ipynb")
    scores, text = otter_run(zip_path, tmp_path / "wrong" / f"{name}.ipynb", tmp_path / "graded")
    for function, (score, most) in scores.items():
        assert (score < most) == (function in wrong), (function, score, most)
    for function, (_, expect) in wrong.items():
        for phrase in expect:
            assert json.dumps(phrase)[1:-1] in text, f"{function}: {phrase!r} not in otter's output"


# ----------------------------------------------------------------------------- fresh venv


def student_venv(build):
    """A venv with only the student requirements, cached in the build folder by their hash."""
    req = "\n".join(STUDENT_REQUIREMENTS) + "\n"
    venv = build / f".student-venv-{hashlib.sha256(req.encode()).hexdigest()[:12]}"
    python = venv / "bin" / "python"
    if not (venv / ".complete").is_file():
        subprocess.run([sys.executable, "-m", "venv", "--clear", str(venv)], check=True)
        (venv / "requirements.txt").write_text(req)
        subprocess.run(
            [str(python), "-m", "pip", "install", "--quiet", "-r", str(venv / "requirements.txt")],
            check=True,
            timeout=1800,
        )
        (venv / ".complete").write_text("ok\n")
    return python


RUNNER = r"""
import json, sys, nbformat, nbclient
path, solutions = sys.argv[1], sys.argv[2]
nb = nbformat.read(path, as_version=4)
probe = '''
import importlib.util, json
assert importlib.util.find_spec("solutions") is None, "solutions importable in the student venv"
QUESTIONS = %r
blank = {q: grader.check(q) for q in QUESTIONS}
print("BLANK", json.dumps({q: [r.passed for r in t.test_case_results] for q, t in blank.items()}))
print("FEEDBACK", json.dumps({q: str(t) for q, t in blank.items()}))
'''
nb.cells.append(nbformat.v4.new_code_cell(probe % (sys.argv[3].split(","),)))
nb.cells.append(nbformat.v4.new_code_cell(open(solutions).read()))
nb.cells.append(nbformat.v4.new_code_cell(
    'print("SOLVED", json.dumps({q: all(r.passed for r in grader.check(q).test_case_results)'
    ' for q in QUESTIONS}))'))
client = nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                                 resources={"metadata": {"path": sys.argv[4]}})
client.execute()
for cell in nb.cells:
    for out in cell.get("outputs", []):
        if out.get("name") == "stdout":
            sys.stdout.write(out["text"])
export = [c for c in nb.cells if "grader.export(" in c.source]
print("EXPORT", json.dumps([o.get("name") or o["output_type"] for c in export for o in c.outputs]))
print("EXPORT_ERR", json.dumps([o["text"] for c in export for o in c.outputs if o.get("name") == "stderr"]))
"""


@pytest.mark.parametrize("name", NAMES)
def test_student_notebook_runs_in_a_fresh_venv_with_only_its_requirements(built, name, tmp_path):
    python = student_venv(built)
    work = tmp_path / name
    shutil.copytree(built / "student" / name, work)
    (tmp_path / "solutions.py").write_text(solution_source(name))
    (tmp_path / "run.py").write_text(RUNNER)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    proc = subprocess.run(
        [
            str(python),
            str(tmp_path / "run.py"),
            str(work / f"{name}.ipynb"),
            str(tmp_path / "solutions.py"),
            ",".join(render_tests(name)),
            str(work),
        ],
        capture_output=True,
        text=True,
        timeout=900,
        env=env,
        cwd=work,
    )
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    lines = {
        l.split(" ", 1)[0]: json.loads(l.split(" ", 1)[1])
        for l in proc.stdout.splitlines()
        if l.split(" ", 1)[0] in ("BLANK", "FEEDBACK", "SOLVED", "EXPORT", "EXPORT_ERR")
    }
    assert set(lines["BLANK"]) == set(QUESTIONS[name])
    assert all(not any(r) for r in lines["BLANK"].values()), lines["BLANK"]
    assert all(
        "is not written yet" in text or "is not set" in text for text in lines["FEEDBACK"].values()
    )
    assert lines["SOLVED"] == {q: True for q in QUESTIONS[name]}
    assert "display_data" in lines["EXPORT"], lines["EXPORT"]  # the download link: exported
    assert "stderr" not in lines["EXPORT"], lines["EXPORT_ERR"]  # and no red warning under it
