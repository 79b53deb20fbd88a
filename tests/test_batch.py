"""The batch grader: reading submissions, strict results, scoring, outputs, resuming, and scores
equal to otter's."""

import csv
import json
import os
import signal
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest

from grader import batch, samples
from grader.assign import otter_run
from grader.cases import REFERENCE
from grader import exercises
from grader.exercises import all_cases
from kinlab.checks import decode, encode, evaluate

ROOT = Path(__file__).resolve().parent.parent
SAMPLES = ROOT / "grader" / "samples"


def nb(cells, **meta):
    metadata = {"kernelspec": {"name": "python3", "language": "python"},
                "otter": {"assignment_name": "rotations"}}
    metadata.update(meta)
    return json.dumps({"cells": [{"cell_type": "code", "metadata": {}, "source": c,
                                  "outputs": [], "execution_count": None} for c in cells],
                       "metadata": metadata, "nbformat": 4, "nbformat_minor": 5}).encode()


# --------------------------------------------------------------------------- reading

@pytest.mark.parametrize("data, reason", [
    (b"", "empty"),
    (b"\x00\xff\xfe", "not a text file"),
    (b'{"cells": [', "not valid JSON"),
    (b"[1, 2]", "not a Jupyter notebook"),
    (b'{"cells": [], "nbformat": 3}', "nbformat 3"),
    (nb([]), "no code cells"),
    (nb(["x"], kernelspec={"name": "ir", "language": "R"}), "kernel is 'ir' (R)"),
    (nb(["x"], otter={"assignment_name": "frames"}), "assignment 'frames'"),
    (b'{"cells": [{"cell_type": "code", "source": 3}], "nbformat": 4}', "malformed source"),
    (b"[" * 100000 + b"]" * 100000, "nested too deeply"),
])
def test_bad_notebooks_are_invalid_with_a_reason(data, reason):
    with pytest.raises(batch.Invalid, match=None) as err:
        batch.read_notebook(data, "rotations")
    assert reason in str(err.value) and "\n" not in str(err.value)


def test_otter_ignore_cells_are_left_out():
    data = json.loads(nb(["a = 1", "b = 2"]))
    data["cells"][1]["metadata"]["tags"] = ["otter_ignore"]
    assert batch.read_notebook(json.dumps(data).encode(), "rotations") == ["a = 1"]


def test_zip_rules(tmp_path):
    def make(name, files):
        path = tmp_path / name
        with zipfile.ZipFile(path, "w") as zf:
            for k, v in files.items():
                zf.writestr(k, v)
        return path
    good = make("good.zip", {"rotations.ipynb": nb(["x = 1"]), ".OTTER_LOG": b""})
    assert batch.read_submission(good, "rotations") == ["x = 1"]
    for files, reason in (({"a.txt": b"x"}, "0 notebooks"),
                          ({"frames.ipynb": nb(["x"])}, "expected 'rotations.ipynb'"),
                          ({"rotations.ipynb": nb(["x"]), "b.ipynb": nb(["y"])}, "2 notebooks")):
        with pytest.raises(batch.Invalid, match=reason):
            batch.read_submission(make("z.zip", files), "rotations")
    (tmp_path / "fake.zip").write_bytes(b"PK not a zip")
    with pytest.raises(batch.Invalid, match="not a readable zip"):
        batch.read_submission(tmp_path / "fake.zip", "rotations")
    (tmp_path / "s.py").write_text("x = 1")
    with pytest.raises(batch.Invalid, match="a Python file"):
        batch.read_submission(tmp_path / "s.py", "rotations")


def test_find_submissions_walks_folders(tmp_path):
    (tmp_path / "a").mkdir()
    (tmp_path / "a" / "x.ipynb").write_text("{}")
    (tmp_path / "a" / ".ipynb_checkpoints").mkdir()
    (tmp_path / "a" / ".ipynb_checkpoints" / "x-checkpoint.ipynb").write_text("{}")
    (tmp_path / "a" / "notes.txt").write_text("")
    (tmp_path / "y.zip").write_text("")
    found = batch.find_submissions([tmp_path / "a", tmp_path / "y.zip", tmp_path / "a" / "x.ipynb"])
    assert [f.name for f in found] == ["x.ipynb", "y.zip"]


# --------------------------------------------------------------------------- strict results

CALLS = [{"id": "rotz-1"}, {"id": "rotz-2"}]


def report(results, **extra):
    return (json.dumps({"results": results, "cell_errors": {}, "timeouts": [], "crashes": [],
                        "notes": [], **extra}) + "\n").encode()


def test_report_accepts_plain_data():
    value = encode(np.eye(3))
    got, problems = batch.parse_report(report({"rotz-1": value}), CALLS)
    assert got["results"] == {"rotz-1": value} and problems == []


@pytest.mark.parametrize("channel, problem", [
    (report({"rotz-1": {"kind": "pickle", "value": "gASV"}}), "not plain data"),
    (report({"rotz-1": {"kind": "array", "dtype": "float64", "shape": [2], "value": [1.0]}}),
     "not plain data"),
    (report({"rotz-1": {"kind": "array", "dtype": "object", "shape": [1], "value": [1.0]}}),
     "not plain data"),
    (report({"rotz-1": {"kind": "number", "value": 1.0, "extra": 1}}), "not plain data"),
    (report({"rotz-1": {"kind": "number", "value": True}}), "not plain data"),
    (report({"hidden-99": {"kind": "none"}}), "never asked"),
    (report({}) + report({}), "2 lines"),
    (b'{"results": {"rotz-1": {"kind": "number", "value": NaN}}}\n', "could not be read"),
    (b"garbage\n", "could not be read"),
])
def test_report_rejects_anything_else(channel, problem):
    got, problems = batch.parse_report(channel, CALLS)
    assert any(problem in p for p in problems), problems
    assert got is None or all(k == "rotz-1" for k in got["results"]) and \
        "hidden-99" not in got["results"]


# --------------------------------------------------------------------------- scoring

def reference_results(questions, skip=()):
    answers = {c["function"]: decode(c["expect"]) for cases in questions.values() for c in cases
               if c.get("kind") == "value" and c["compare"]["how"] != "form"}  # value questions
    return {c["id"]: evaluate(answers[c["function"]] if c.get("kind") == "value" else
                              REFERENCE[c["function"]], c)
            for cases in questions.values() for c in cases if c["function"] not in skip}


def test_score_is_per_group_all_or_nothing():
    questions = all_cases("rotations")
    results = reference_results(questions)
    scores, possible, _ = batch.score(questions, results)
    assert scores == possible
    wrong = dict(results)
    first = questions["rotz"][0]["id"]
    wrong[first] = encode(np.zeros((3, 3)))
    scores2, _, lines = batch.score(questions, wrong)
    public = sum(c["points"] for c in questions["rotz"] if c["group"] == "public")
    assert scores2["rotz"] == possible["rotz"] - public
    assert any("**failed**" in line for line in lines)


def test_hidden_feedback_shows_no_hidden_values():
    questions = all_cases("rotations")
    results = reference_results(questions)
    hidden = [c for c in questions["rotz"] if c["hidden"]][0]
    results[hidden["id"]] = encode(np.asarray(REFERENCE["rotz"](*[np.asarray(a["value"])
                                              for a in hidden["args"]])).swapaxes(-1, -2))
    _, _, lines = batch.score({"rotz": questions["rotz"]}, results)
    text = "\n".join(lines)
    assert f"hidden case `{hidden['id']}` failed" in text
    assert "likely mistake (transpose)" in text
    after = text.split(hidden["id"])[1]
    assert "expected an array" not in after and ", got" not in after and "[[" not in after


# --------------------------------------------------------------------------- end to end

def sample_folder(tmp_path, name="rotations"):
    folder = SAMPLES / name
    if not (folder / "correct.ipynb").exists():
        pytest.skip(f"no samples in {folder}: run `python -m grader build`")
    return folder


def test_grade_samples_gradebook_feedback_summary(tmp_path):
    folder = sample_folder(tmp_path)
    run = batch.grade("rotations", [folder], tmp_path / "out", jobs=2, timeout=30,
                      progress=False)
    rows = list(csv.DictReader(open(tmp_path / "out" / "gradebook.csv")))
    questions = list(all_cases("rotations"))
    assert list(rows[0]) == ["submission", *questions, "total", "possible", "status", "detail"]
    by = {r["submission"]: r for r in rows}
    assert by["correct.ipynb"]["total"] == by["correct.ipynb"]["possible"]
    assert float(by["blank.ipynb"]["total"]) == 0
    assert 0 < float(by["partial.ipynb"]["total"]) < float(by["partial.ipynb"]["possible"])
    assert float(by["float32.ipynb"][questions[0]]) == 0
    assert all(r["status"] == "graded" for r in rows)
    assert "outside the tolerance" in (tmp_path / "out" / "feedback" /
                                       "float32.ipynb.md").read_text()
    assert (tmp_path / "out" / "summary.png").stat().st_size > 1000
    assert "question" in run.summary and (tmp_path / "out" / "summary.txt").exists()


def test_cli_grade(tmp_path):
    folder = sample_folder(tmp_path)
    out = subprocess.run([sys.executable, "-m", "grader", "grade", "rotations",
                          str(folder / "correct.ipynb"), str(folder / "blank.ipynb"),
                          "--out", str(tmp_path / "g"), "--jobs", "2", "--timeout", "30"],
                         capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert out.returncode == 0, out.stderr
    assert "2 graded" in out.stdout and "2/2" in out.stderr
    bad = subprocess.run([sys.executable, "-m", "grader", "grade", "nope", str(folder)],
                         capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert bad.returncode == 2 and "assignment must be one of" in bad.stderr


def test_rerun_skips_what_is_done(tmp_path):
    folder = sample_folder(tmp_path)
    first = batch.grade("rotations", [folder], tmp_path / "o", progress=False, summary=False)
    again = batch.grade("rotations", [folder], tmp_path / "o", progress=False, summary=False)
    assert first.graded_now == 4 and (again.graded_now, again.skipped) == (0, 4)
    assert len((tmp_path / "o" / "journal.jsonl").read_text().splitlines()) == 4


@pytest.mark.slow
def test_sigkill_mid_run_then_rerun_grades_each_exactly_once(tmp_path):
    folder = sample_folder(tmp_path)
    subs = tmp_path / "subs"
    subs.mkdir()
    for i in range(16):
        src = folder / ("correct.ipynb", "blank.ipynb", "partial.ipynb", "float32.ipynb")[i % 4]
        data = json.loads(src.read_text())
        data["cells"].append({"cell_type": "code", "metadata": {}, "outputs": [],
                              "execution_count": None, "source": f"student = {i}"})
        (subs / f"s{i:02d}.ipynb").write_text(json.dumps(data))
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "grader", "grade", "rotations", str(subs), "--out", str(out),
           "--jobs", "2"]
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    journal = out / "journal.jsonl"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        if journal.exists() and len(journal.read_bytes().splitlines()) >= 4:
            break
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    time.sleep(0.5)  # bwrap's --die-with-parent takes the sandboxes down with the grader
    assert not [p for p in os.listdir("/proc") if p.isdigit() and
                b"/opt/grader/runner.py" in _cmdline(p)]
    done_before = len([x for x in journal.read_bytes().splitlines() if x.strip()])
    assert 4 <= done_before < 16, "the kill came too late to test anything"
    rerun = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert rerun.returncode == 0, rerun.stderr
    rows = list(csv.DictReader(open(out / "gradebook.csv")))
    assert sorted(r["submission"] for r in rows) == [f"s{i:02d}.ipynb" for i in range(16)]
    keys = []
    for line in journal.read_bytes().splitlines():
        try:
            keys.append(json.loads(line)["key"])
        except ValueError:
            pass  # a line torn by the kill
    assert len(keys) == len(set(keys)) == 16
    assert f"{16 - done_before} graded now" in rerun.stdout or \
        f"{16 - done_before + 1} graded now" in rerun.stdout  # + one torn mid-write
    by = {r["submission"]: r for r in rows}
    assert by["s00.ipynb"]["total"] == by["s00.ipynb"]["possible"]
    assert float(by["s01.ipynb"]["total"]) == 0


def _cmdline(pid):
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return b""


# --------------------------------------------------------------------------- otter parity

def otter_scores(zip_path, notebook, out):
    tests = otter_run(zip_path, notebook, out)["tests"]
    return {t["name"]: float(t["score"]) for t in tests if "score" in t}


ASSIGNMENTS = list(exercises.ASSIGNMENTS)
WRONG = ROOT / "tests" / "corpus" / "wrong"


def otter_outputs(name, tmp_path):
    """(build folder, autograder zip) of ``name``: ``_build`` if assigned, else built here."""
    build = ROOT / "_build"
    zip_path = build / "autograder" / f"{name}-autograder.zip"
    if not zip_path.exists() or not (build / "student" / name / f"{name}.ipynb").exists():
        from grader.assign import assign_one
        build = tmp_path / "build"
        zip_path = assign_one(name, build)[1]
    return build, zip_path


@pytest.mark.slow
@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_scores_equal_otter_run(tmp_path, name):
    """Correct, blank, partial and float32 samples: our per-question scores are otter's own."""
    build, zip_path = otter_outputs(name, tmp_path)
    folder = samples.write(name, build, tmp_path / "samples")
    run = batch.grade(name, [folder], tmp_path / "ours", jobs=2, progress=False, summary=False)
    ours = {Path(e["submission"]).stem: e["scores"] for e in run.entries}
    for kind in samples.KINDS:
        theirs = otter_scores(zip_path, folder / f"{kind}.ipynb", tmp_path / f"otter-{kind}")
        assert ours[kind] == theirs, kind


@pytest.mark.slow
@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_known_wrong_scores_equal_otter_run(tmp_path, name):
    """The known-wrong corpus (``tests/corpus/wrong/<a>/``): each wrong definition is appended to
    the correct sample; notebooks hold at most one wrong version of each function, so a handful
    of otter runs covers the corpus. Our per-question scores must be otter's own."""
    files = sorted((WRONG / name).glob("*.py"))
    if not files:
        pytest.skip(f"no known-wrong corpus for {name}")
    build, zip_path = otter_outputs(name, tmp_path)
    correct = samples.make(name, build)["correct"]
    rounds = []
    for f in files:
        function = next(line.split("(")[0][4:] for line in f.read_text().splitlines()
                        if line.startswith("def ") and line.split("(")[0][4:] in
                        all_cases(name))
        spot = next((r for r in rounds if function not in r), None)
        if spot is None:
            spot = {}
            rounds.append(spot)
        spot[function] = f
    subs = tmp_path / "subs"
    subs.mkdir()
    for k, chosen in enumerate(rounds):
        nb_ = json.loads(json.dumps(correct))
        nb_["cells"] += [{"cell_type": "code", "metadata": {}, "outputs": [],
                          "execution_count": None, "source": f.read_text()}
                         for f in chosen.values()]
        (subs / f"wrong{k}.ipynb").write_text(json.dumps(nb_))
    run = batch.grade(name, [subs], tmp_path / "ours", jobs=2, progress=False, summary=False)
    ours = {Path(e["submission"]).stem: e for e in run.entries}
    for k, chosen in enumerate(rounds):
        mine = ours[f"wrong{k}"]
        assert mine["status"] == "graded", mine["detail"]
        for function in chosen:  # each wrong function loses points somewhere
            assert mine["scores"][function] < mine["possible_q"][function], (function, chosen)
        theirs = otter_scores(zip_path, subs / f"wrong{k}.ipynb", tmp_path / f"otter-{k}")
        assert mine["scores"] == theirs, [f.name for f in chosen.values()]


@pytest.mark.parametrize("kwargs, words", [
    ({"jobs": 0}, "jobs must be a whole number of sandboxes, at least 1; got 0"),
    ({"jobs": 1.5}, "jobs must be"),
    ({"timeout": 0}, "timeout must be a positive number of seconds"),
])
def test_bad_options_are_refused_by_name(tmp_path, kwargs, words):
    with pytest.raises(ValueError, match=words):
        batch.grade("rotations", [tmp_path], tmp_path / "out", progress=False, **kwargs)


def test_unknown_assignment_is_refused_by_name(tmp_path):
    with pytest.raises(ValueError, match="assignment must be one of frames, rotations"):
        batch.grade("nosuch", [tmp_path], tmp_path / "out", progress=False)
