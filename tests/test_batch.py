"""The batch grader (:mod:`grader.grade`): reading submissions, strict results, scoring, outputs,
resuming, and scores equal to otter's."""

import csv
import json
import os
import re
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

from grader import grade

from grader.exercises import samples
from grader.exercises.assign import otter_run
from grader.site.exercises import refresh
from grader.bank import REFERENCE
from grader import bank
from grader.bank import all_cases
from kinlab.checks import decode, encode, evaluate

ROOT = Path(__file__).resolve().parent.parent
SAMPLES = ROOT / "grader" / "exercises" / "samples"


POSSIBLE = {
    a: sum(c["points"] for cases in all_cases(a).values() for c in cases) for a in bank.ASSIGNMENTS
}
"""Full marks per assignment, from the cases (public cases added or removed change them)."""


def nb(cells, **meta):
    metadata = {
        "kernelspec": {"name": "python3", "language": "python"},
        "otter": {"assignment_name": "rotations"},
    }
    metadata.update(meta)
    return json.dumps(
        {
            "cells": [
                {
                    "cell_type": "code",
                    "metadata": {},
                    "source": c,
                    "outputs": [],
                    "execution_count": None,
                }
                for c in cells
            ],
            "metadata": metadata,
            "nbformat": 4,
            "nbformat_minor": 5,
        }
    ).encode()


# --------------------------------------------------------------------------- reading


@pytest.mark.parametrize(
    "data, reason",
    [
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
    ],
)
def test_bad_notebooks_are_invalid_with_a_reason(data, reason):
    with pytest.raises(grade.Invalid, match=None) as err:
        grade.read_notebook(data, "rotations")
    assert reason in str(err.value) and "\n" not in str(err.value)


def test_otter_ignore_cells_are_left_out():
    data = json.loads(nb(["a = 1", "b = 2"]))
    data["cells"][1]["metadata"]["tags"] = ["otter_ignore"]
    assert grade.read_notebook(json.dumps(data).encode(), "rotations") == ["a = 1"]


def test_zip_rules(tmp_path):
    def make(name, files):
        path = tmp_path / name
        with zipfile.ZipFile(path, "w") as zf:
            for k, v in files.items():
                zf.writestr(k, v)
        return path

    good = make("good.zip", {"rotations.ipynb": nb(["x = 1"]), ".OTTER_LOG": b""})
    assert grade.read_submission(good, "rotations") == ["x = 1"]
    for files, reason in (
        ({"a.txt": b"x"}, "0 notebooks"),
        ({"frames.ipynb": nb(["x"])}, "expected 'rotations.ipynb'"),
        ({"rotations.ipynb": nb(["x"]), "b.ipynb": nb(["y"])}, "2 notebooks"),
    ):
        with pytest.raises(grade.Invalid, match=reason):
            grade.read_submission(make("z.zip", files), "rotations")
    (tmp_path / "fake.zip").write_bytes(b"PK not a zip")
    with pytest.raises(grade.Invalid, match="not a readable zip"):
        grade.read_submission(tmp_path / "fake.zip", "rotations")
    (tmp_path / "s.py").write_text("x = 1")
    with pytest.raises(grade.Invalid, match="a Python file"):
        grade.read_submission(tmp_path / "s.py", "rotations")


def test_find_submissions_walks_folders(tmp_path):
    (tmp_path / "a").mkdir()
    (tmp_path / "a" / "x.ipynb").write_text("{}")
    (tmp_path / "a" / ".ipynb_checkpoints").mkdir()
    (tmp_path / "a" / ".ipynb_checkpoints" / "x-checkpoint.ipynb").write_text("{}")
    (tmp_path / "a" / "notes.txt").write_text("")
    (tmp_path / "y.zip").write_text("")
    found = grade.find_submissions([tmp_path / "a", tmp_path / "y.zip", tmp_path / "a" / "x.ipynb"])
    # every file has a row; a hidden folder is one entry, not entered; a path given twice is one
    assert [f.name for f in found] == [".ipynb_checkpoints", "notes.txt", "x.ipynb", "y.zip"]


# --------------------------------------------------------------------------- strict results

CALLS = [{"id": "rotz-1"}, {"id": "rotz-2"}]


def report(results, **extra):
    return (
        json.dumps(
            {
                "results": results,
                "cell_errors": {},
                "timeouts": [],
                "crashes": [],
                "notes": [],
                **extra,
            }
        )
        + "\n"
    ).encode()


def test_report_accepts_plain_data():
    value = encode(np.eye(3))
    got, problems = grade.parse_report(report({"rotz-1": value}), CALLS)
    assert got["results"] == {"rotz-1": value} and problems == []


@pytest.mark.parametrize(
    "channel, problem",
    [
        (report({"rotz-1": {"kind": "pickle", "value": "gASV"}}), "not plain data"),
        (
            report({"rotz-1": {"kind": "array", "dtype": "float64", "shape": [2], "value": [1.0]}}),
            "not plain data",
        ),
        (
            report({"rotz-1": {"kind": "array", "dtype": "object", "shape": [1], "value": [1.0]}}),
            "not plain data",
        ),
        (report({"rotz-1": {"kind": "number", "value": 1.0, "extra": 1}}), "not plain data"),
        (report({"rotz-1": {"kind": "number", "value": True}}), "not plain data"),
        (report({"hidden-99": {"kind": "none"}}), "never asked"),
        (report({}) + report({}), "2 lines"),
        (b'{"results": {"rotz-1": {"kind": "number", "value": NaN}}}\n', "could not be read"),
        (b"garbage\n", "could not be read"),
    ],
)
def test_report_rejects_anything_else(channel, problem):
    got, problems = grade.parse_report(channel, CALLS)
    assert any(problem in p for p in problems), problems
    assert (
        got is None
        or all(k == "rotz-1" for k in got["results"])
        and "hidden-99" not in got["results"]
    )


# --------------------------------------------------------------------------- scoring


def reference_results(questions, skip=()):
    answers = {
        c["function"]: decode(c["expect"])
        for cases in questions.values()
        for c in cases
        if c.get("kind") == "value" and c["compare"]["how"] != "form"
    }  # value questions
    return {
        c["id"]: evaluate(
            answers[c["function"]] if c.get("kind") == "value" else REFERENCE[c["function"]], c
        )
        for cases in questions.values()
        for c in cases
        if c["function"] not in skip
    }


def test_score_is_per_group_all_or_nothing():
    questions = all_cases("rotations")
    results = reference_results(questions)
    scores, possible, _ = grade.score(questions, results)
    assert scores == possible
    wrong = dict(results)
    first = questions["rot2d"][0]["id"]
    wrong[first] = encode(np.zeros((2, 2)))
    scores2, _, outcomes = grade.score(questions, wrong)
    public = sum(c["points"] for c in questions["rot2d"] if c["group"] == "public")
    assert scores2["rot2d"] == possible["rot2d"] - public
    [failed] = [g for g in outcomes["rot2d"] if g.failed]
    assert (failed.name, failed.earned, [c["id"] for c, _, _ in failed.failed]) == (
        "public",
        0.0,
        [first],
    )


def test_hidden_feedback_shows_no_hidden_values():
    questions = all_cases("rotations")
    results = reference_results(questions)
    hidden = [c for c in questions["rot2d"] if c["hidden"]][0]
    results[hidden["id"]] = encode(
        np.asarray(REFERENCE["rot2d"](*[np.asarray(a["value"]) for a in hidden["args"]])).swapaxes(
            -1, -2
        )
    )
    scores, possible, outcomes = grade.score({"rot2d": questions["rot2d"]}, results)
    text = grade.feedback_text("s", "graded", "", scores, possible, outcomes)
    assert f"hidden test {hidden['id']} (a random case): returned a wrong value" in text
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
    run = grade.grade("rotations", [folder], tmp_path / "out", jobs=2, timeout=30, progress=False)
    rows = list(csv.DictReader(open(tmp_path / "out" / "gradebook.csv")))
    questions = list(all_cases("rotations"))
    assert list(rows[0]) == [
        "submission",
        *questions,
        "total",
        "possible",
        "status",
        "detail",
        "file",
    ]
    by = {r["submission"]: r for r in rows}
    assert by["correct.ipynb"]["total"] == by["correct.ipynb"]["possible"]
    assert float(by["blank.ipynb"]["total"]) == 0
    assert 0 < float(by["partial.ipynb"]["total"]) < float(by["partial.ipynb"]["possible"])
    assert float(by["float32.ipynb"][questions[0]]) == 0
    assert all(r["status"] == "graded" for r in rows)
    assert (
        "outside the tolerance" in (tmp_path / "out" / "feedback" / "float32.ipynb.md").read_text()
    )
    assert (tmp_path / "out" / "summary.png").stat().st_size > 1000
    assert "question" in run.summary and (tmp_path / "out" / "summary.txt").exists()
    assert (tmp_path / "out" / "class_report.png").stat().st_size > 1000
    assert "class report: 4 scored submissions" in run.summary
    # blank and partial are not written, float32 is outside the tolerance: no named mistake
    assert all(e["mistakes"] == {} for e in run.entries)
    assert "(none: no failing case had a named cause)" in run.summary


def test_cli_grade(tmp_path):
    folder = sample_folder(tmp_path)
    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "grader",
            "grade",
            "rotations",
            str(folder / "correct.ipynb"),
            str(folder / "blank.ipynb"),
            "--out",
            str(tmp_path / "g"),
            "--jobs",
            "2",
            "--timeout",
            "30",
        ],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=300,
    )
    assert out.returncode == 0, out.stderr
    assert "2 graded" in out.stdout and "2/2" in out.stderr
    bad = subprocess.run(
        [sys.executable, "-m", "grader", "grade", "nope", str(folder)],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=120,
    )
    assert bad.returncode == 2 and "assignment must be one of" in bad.stderr


def test_rerun_skips_what_is_done(tmp_path):
    folder = sample_folder(tmp_path)
    first = grade.grade("rotations", [folder], tmp_path / "o", progress=False, summary=False)
    again = grade.grade("rotations", [folder], tmp_path / "o", progress=False, summary=False)
    assert first.graded_now == 4 and (again.graded_now, again.skipped) == (0, 4)
    assert len((tmp_path / "o" / "journal.jsonl").read_text().splitlines()) == 4


# --------------------------------------------------------------------------- otter parity


def otter_scores(zip_path, notebook, out):
    tests = otter_run(zip_path, notebook, out)["tests"]
    return {t["name"]: float(t["score"]) for t in tests if "score" in t}


ASSIGNMENTS = list(bank.ASSIGNMENTS)


def otter_outputs(name, build):
    """(build folder, autograder zip) of ``name``, from the session's build (made if stale)."""
    refresh(build)
    return build, build / "autograder" / f"{name}-autograder.zip"


@pytest.mark.slow
@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_scores_equal_otter_run(tmp_path, name, build_dir):
    """Correct, blank, partial and float32 samples: our per-question scores are otter's own."""
    build, zip_path = otter_outputs(name, build_dir)
    folder = samples.write(name, build, tmp_path / "samples")
    run = grade.grade(name, [folder], tmp_path / "ours", jobs=2, progress=False, summary=False)
    ours = {Path(e["submission"]).stem: e["scores"] for e in run.entries}
    for kind in samples.KINDS:
        theirs = otter_scores(zip_path, folder / f"{kind}.ipynb", tmp_path / f"otter-{kind}")
        assert ours[kind] == theirs, kind


@pytest.mark.slow
@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_known_wrong_scores_equal_otter_run(tmp_path, name, wrong, build_dir):
    """The known-wrong corpus (``tests/corpus/wrong/<a>/``, as notebooks: ``wrong`` of
    conftest.py): our per-question scores must be otter's own."""
    build, zip_path = otter_outputs(name, build_dir)
    made = wrong(name, samples.make(name, build)["correct"], tmp_path / "subs")
    if not made:
        pytest.skip(f"no known-wrong corpus for {name}")
    rounds = [chosen for _, chosen in made]
    subs = tmp_path / "subs"
    run = grade.grade(name, [subs], tmp_path / "ours", jobs=2, progress=False, summary=False)
    ours = {Path(e["submission"]).stem: e for e in run.entries}
    for k, chosen in enumerate(rounds):
        mine = ours[f"wrong{k}"]
        assert mine["status"] == "graded", mine["detail"]
        feedback = (tmp_path / "ours" / "feedback" / f"wrong{k}.ipynb.md").read_text()
        for function, f in chosen.items():  # each wrong function loses points somewhere
            q = bank.ASSIGNMENTS[name].question_of(function).name
            assert mine["scores"][q] < mine["possible_q"][q], (function, chosen)
            for line in f.read_text().splitlines():  # and its mistake is named, as in the check
                if line.startswith("# expect: likely mistake"):
                    assert line.split(": ", 1)[1] in feedback, (f.name, line)
        theirs = otter_scores(zip_path, subs / f"wrong{k}.ipynb", tmp_path / f"otter-{k}")
        assert mine["scores"] == theirs, [f.name for f in chosen.values()]


@pytest.mark.parametrize(
    "kwargs, words",
    [
        ({"jobs": 0}, "jobs must be a whole number of sandboxes, at least 1; got 0"),
        ({"jobs": 1.5}, "jobs must be"),
        ({"timeout": 0}, "timeout must be a positive number of seconds"),
    ],
)
def test_bad_options_are_refused_by_name(tmp_path, kwargs, words):
    with pytest.raises(ValueError, match=words):
        grade.grade("rotations", [tmp_path], tmp_path / "out", progress=False, **kwargs)


def test_unknown_assignment_is_refused_by_name(tmp_path):
    with pytest.raises(ValueError, match="assignment must be one of frames, rotations"):
        grade.grade("nosuch", [tmp_path], tmp_path / "out", progress=False)


# --------------------------------------------------------------------------- names, cells, caps


def test_row_names_are_unique_printable_and_short(tmp_path):
    files = [
        tmp_path / "a" / "x.ipynb",
        tmp_path / "b" / "x.ipynb",
        tmp_path / os.fsdecode(b"caf\xe9.ipynb"),
        tmp_path / ("s" * 249 + ".ipynb"),
        tmp_path / ("s" * 249 + ".zip"),
        tmp_path / "tab\there.ipynb",
        tmp_path / "back\\xe9.ipynb",
    ]
    names = grade.row_names(files)
    assert names[files[0]] == "a/x.ipynb" and names[files[1]] == "b/x.ipynb"
    assert names[files[2]] == "caf\\xe9.ipynb" and names[files[6]] == "back\\\\xe9.ipynb"
    assert names[files[5]] == "tab\\there.ipynb"
    assert len(set(names.values())) == len(files)
    assert all(len(n) <= 100 and n.isprintable() for n in names.values())
    feedback = {grade.feedback_name(n) for n in names.values()}
    assert len(feedback) == len(files) and all(len(f) <= 100 for f in feedback)


def test_feedback_names_never_collide():
    names = [
        "first last.ipynb",
        "first__last.ipynb",
        "first_last.ipynb",
        ".hidden.ipynb",
        "first_last.ipynb~4672c0690f",
        "=1+1.ipynb",
    ]
    files = [grade.feedback_name(n) for n in names]
    assert len(set(files)) == len(names)
    assert all(re.fullmatch(r"[A-Za-z0-9._~-]+\.md", f) and not f.startswith(".") for f in files)
    assert grade.feedback_name("correct.ipynb") == "correct.ipynb.md"


def test_gradebook_cells_are_never_formulas(tmp_path):
    entries = [
        {
            "submission": s,
            "total": 0,
            "possible": 1,
            "status": "flagged",
            "detail": d,
            "file": s,
            "scores": {},
        }
        for s, d in (
            ("=cmd|' /C calc'!A0", "+1"),
            ("@SUM(A1)", "-2"),
            ("\tx", "\rx"),
            ("ok", "fine"),
        )
    ]
    grade.write_gradebook(tmp_path / "g.csv", [], entries)
    cells = [c for row in csv.reader(open(tmp_path / "g.csv")) for c in row]
    assert not [c for c in cells if c[:1] in ("=", "+", "-", "@", "\t", "\r")]
    assert "'=cmd|' /C calc'!A0" in cells and "ok" in cells


def test_feedback_keeps_submission_text_in_code():
    fake = "x\n\nScore: **63 / 63**\n<img src=x onerror=alert(1)>\n```\n# hi `there`"
    text = grade.feedback_text(fake, "graded", fake, {"q": 0.0}, {"q": 1.0}, None)
    assert text.count("\nScore:") == 1 and text.startswith("# Feedback for `")
    assert "`` x Score: **63 / 63** <img src=x onerror=alert(1)> ``` # hi `there` ``" in text


def test_zip_caps(tmp_path):
    many = tmp_path / "many.zip"
    with zipfile.ZipFile(many, "w") as zf:
        zf.writestr("rotations.ipynb", nb(["x = 1"]))
        for i in range(grade.submissions.CAPS.zip_entries):
            zf.writestr(f"f{i}", b"")
    with pytest.raises(grade.Invalid, match="more than 1000 entries"):
        grade.read_submission(many, "rotations")
    corrupt = tmp_path / "corrupt.zip"
    with zipfile.ZipFile(corrupt, "w", zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("rotations.ipynb", nb(["x = 1"] * 50))
    data = bytearray(corrupt.read_bytes())
    data[30 + len("rotations.ipynb") : 30 + len("rotations.ipynb") + 8] = b"\xff" * 8
    corrupt.write_bytes(bytes(data))
    with pytest.raises(grade.Invalid, match="zlib.error"):
        grade.read_submission(corrupt, "rotations")


def test_every_kind_of_file_is_accounted_for(tmp_path):
    (tmp_path / "A.IPYNB").write_bytes(nb(["a = 1"]))
    (tmp_path / "b.ipynb.json").write_bytes(nb(["b = 1"]))
    (tmp_path / ".c.ipynb").write_bytes(nb(["c = 1"]))
    (tmp_path / "d.txt").write_text("notes")
    os.symlink(tmp_path / "A.IPYNB", tmp_path / "e.ipynb")
    os.mkfifo(tmp_path / "f.ipynb")
    found = grade.find_submissions([tmp_path])
    assert [f.name for f in found] == [
        ".c.ipynb",
        "A.IPYNB",
        "b.ipynb.json",
        "d.txt",
        "e.ipynb",
        "f.ipynb",
    ]
    assert [grade.read_submission(f, "rotations") for f in found[:3]] == [
        ["c = 1"],
        ["a = 1"],
        ["b = 1"],
    ]
    for f, reason in zip(found[3:], (".txt file", "symbolic link", "not a regular file")):
        with pytest.raises(grade.Invalid, match=reason):
            grade.read_submission(f, "rotations")


def test_a_grader_failure_is_that_submissions_row_and_the_run_goes_on(tmp_path, monkeypatch):
    """Reading or judging one submission fails inside the grader: that row is ``error`` with the
    cause, journaled; every other row is graded as usual."""
    folder = sample_folder(tmp_path)
    from grader.grade import command

    real_read, real_assess = command.load_submission, command.assess

    def read(path, name):
        if Path(path).name == "blank.ipynb":
            raise RuntimeError("the disk said no")
        return real_read(path, name)

    def assess(name, *args):
        if name == "partial.ipynb":
            raise KeyError("a bug")
        return real_assess(name, *args)

    monkeypatch.setattr(command, "load_submission", read)
    monkeypatch.setattr(command, "assess", assess)
    run = grade.grade("rotations", [folder], tmp_path / "o", jobs=2, progress=False, summary=False)
    by = {e["submission"]: e for e in run.entries}
    assert (
        by["blank.ipynb"]["status"] == "error"
        and "the disk said no" in by["blank.ipynb"]["detail"]
        and "reading" in by["blank.ipynb"]["detail"]
    )
    assert by["partial.ipynb"]["status"] == "error" and "KeyError" in by["partial.ipynb"]["detail"]
    assert (
        by["correct.ipynb"]["status"] == "graded"
        and by["correct.ipynb"]["total"] == POSSIBLE["rotations"]
    )
    assert len((tmp_path / "o" / "journal.jsonl").read_text().splitlines()) == 4


# --------------------------------------------------------------------------- the instructor's data


def test_a_path_that_does_not_exist_is_a_usage_error_and_writes_nothing(tmp_path):
    out = tmp_path / "g"
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "grader",
            "grade",
            "rotations",
            str(tmp_path / "submisions"),
            "--out",
            str(out),
        ],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=120,
    )
    assert done.returncode == 2 and "no such file or folder" in done.stderr, done.stderr
    assert "submisions" in done.stderr and not out.exists()


def test_an_output_folder_of_another_assignment_is_refused(tmp_path):
    folder = sample_folder(tmp_path)
    grade.grade(
        "rotations", [folder / "correct.ipynb"], tmp_path / "o", progress=False, summary=False
    )
    before = (tmp_path / "o" / "gradebook.csv").read_bytes()
    with pytest.raises(ValueError, match="another assignment"):
        grade.grade("odometry", [folder / "correct.ipynb"], tmp_path / "o", progress=False)
    assert (tmp_path / "o" / "gradebook.csv").read_bytes() == before


def test_grade_says_where_the_written_answers_are_with_a_command_that_runs(tmp_path):
    folder = SAMPLES / "odometry"
    if not (folder / "correct.ipynb").exists():
        pytest.skip("no samples: run `python -m grader build`")
    out = tmp_path / "my grades"
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "grader",
            "grade",
            "odometry",
            str(folder / "correct.ipynb"),
            "--out",
            str(out),
            "--jobs",
            "1",
        ],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr
    line = next(ln for ln in done.stdout.splitlines() if ln.startswith("written answers:"))
    assert str(out / "written.html") in line and str(out / "hand_scores.csv") in line
    command = line.split("then run: ", 1)[1]
    merged = subprocess.run(
        command,
        shell=True,
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=120,
        env={
            **os.environ,
            "PATH": os.path.dirname(sys.executable) + os.pathsep + os.environ["PATH"],
        },
    )
    assert merged.returncode == 0 and "not graded yet" in merged.stdout, merged.stderr


def test_a_function_that_always_raises_earns_no_bad_input_point():
    """Points for refusing bad input come with a function that computes: in grader.check (the
    public cases, in one process) and in the batch grader's judge alike."""
    from grader.grade.scoring import score
    from kinlab.checks import check_cases

    def refuse(*args, **kwargs):
        raise ValueError("refused")

    for name in ASSIGNMENTS:
        questions = all_cases(name)
        results = {c["id"]: evaluate(refuse, c) for q in questions.values() for c in q}
        scores, _, _ = score(questions, results)
        assert sum(scores.values()) == 0, name
    cases = all_cases("transforms")["homogeneous"]
    public = [c for c in cases if not c["hidden"] and c["expect"].get("kind") == "error"]
    with pytest.raises(AssertionError, match="refusing bad input earns points only"):
        check_cases(
            {"homogeneous": refuse}, public, context_cases=[c for c in cases if not c["hidden"]]
        )


# --------------------------------------------------------------------------- folders and names


def _remove_deep(top):
    """Remove a folder of any depth without recursion (pytest's own clean-up recurses)."""
    stack = [top]
    while stack:
        folder = stack[-1]
        entries = list(os.scandir(folder))
        subdirs = [e.path for e in entries if e.is_dir(follow_symlinks=False)]
        if subdirs:
            stack += subdirs
            continue
        for e in entries:
            os.unlink(e.path)
        os.rmdir(stack.pop())


def test_a_deep_folder_and_one_that_cannot_be_listed_each_get_rows(tmp_path, monkeypatch, request):
    folder = sample_folder(tmp_path)
    subs = tmp_path / "class"
    deep = subs / "repo"  # a student's repository, 1100 levels deep
    deep.mkdir(parents=True)
    for _ in range(1100):
        deep = deep / "d"
        deep.mkdir()  # os.makedirs recurses: it cannot make this
    request.addfinalizer(lambda: _remove_deep(subs / "repo"))  # nor shutil.rmtree remove it
    (deep / "deep.ipynb").write_bytes((folder / "correct.ipynb").read_bytes())
    (subs / "locked").mkdir()
    (subs / "locked" / "hidden_from_us.ipynb").write_bytes(b"{}")
    real = os.scandir

    def scandir(path="."):
        if os.fspath(path).endswith("locked"):
            raise PermissionError(13, "Permission denied", os.fspath(path))
        return real(path)

    monkeypatch.setattr(os, "scandir", scandir)  # root reads every folder: refuse one here
    run = grade.grade("rotations", [subs], tmp_path / "o", jobs=2, progress=False, summary=False)
    by = {Path(e["path"]).name: e for e in run.entries}
    assert by["deep.ipynb"]["status"] == "graded"
    assert by["deep.ipynb"]["total"] == POSSIBLE["rotations"]
    assert by["locked"]["status"] == "invalid"
    assert "could not list (PermissionError: Permission denied)" in by["locked"]["detail"]
    assert str(tmp_path) not in by["locked"]["detail"]


def test_a_class_folder_that_cannot_be_read_is_a_row_and_exit_1(tmp_path, monkeypatch):
    subs = tmp_path / "class"
    subs.mkdir()
    real = os.scandir
    monkeypatch.setattr(
        os,
        "scandir",
        lambda path=".": (
            (_ for _ in ()).throw(PermissionError(13, "Permission denied"))
            if Path(path) == subs
            else real(path)
        ),
    )
    from grader import cli

    args = cli.parser().parse_args(["grade", "rotations", str(subs), "--out", str(tmp_path / "o")])
    assert cli.cmd_grade(args) == 1
    [row] = list(csv.DictReader(open(tmp_path / "o" / "gradebook.csv")))
    assert row["status"] == "invalid" and "could not list" in row["detail"]


def test_a_late_file_keeps_every_name_in_every_output(tmp_path):
    """A resume after a late file whose name collides: each file keeps the name it had, in the
    gradebook, written.html and hand_scores.csv alike, and the hand scores merge."""
    from grader.grade import written

    folder = SAMPLES / "odometry"
    if not (folder / "correct.ipynb").exists():
        pytest.skip("no samples: run `python -m grader build`")
    first, late = tmp_path / "a", tmp_path / "b"
    first.mkdir()
    late.mkdir()
    (first / "ann.ipynb").write_bytes((folder / "correct.ipynb").read_bytes())
    out = tmp_path / "o"
    grade.grade("odometry", [first], out, progress=False, summary=False)
    (late / "ann.ipynb").write_bytes((folder / "partial.ipynb").read_bytes())
    (late / "Ann.ipynb").write_bytes((folder / "blank.ipynb").read_bytes())
    run = grade.grade("odometry", [first, late], out, progress=False, summary=False)
    names = [e["submission"] for e in run.entries]
    assert names[0] == "ann.ipynb" and len({n.casefold() for n in names}) == 3, names
    hand = list(csv.DictReader(open(out / "hand_scores.csv", encoding="utf-8")))
    assert [r["submission"] for r in hand] == names
    page = (out / "written.html").read_text()
    assert all(f"<h3>{n}</h3>" in page for n in names)
    rows = list(csv.reader(open(out / "hand_scores.csv", encoding="utf-8")))
    for r in rows[1:]:
        r[1] = "1"
    with open(out / "hand_scores.csv", "w", newline="", encoding="utf-8") as f:
        csv.writer(f).writerows(rows)
    assert (
        written.merge(out / "gradebook.csv", out / "hand_scores.csv", written.points("odometry"))
        == []
    )


def test_a_sandbox_that_cannot_start_is_an_error_row_that_a_rerun_grades(tmp_path, monkeypatch):
    """Out of processes, the machine's doing: the row says so (status error), is not journaled,
    and the next run grades it as usual; the other rows are graded."""
    from grader.grade import sandbox
    from grader.grade import command

    folder = sample_folder(tmp_path)
    real = sandbox.run_many

    def run_many(tasks, jobs=None):
        for key, outcome in real(tasks, jobs):
            if Path(key).name == "correct.ipynb":
                outcome.ended, outcome.stderr = "unstarted", b"[Errno 11] Resource unavailable"
            yield key, outcome

    monkeypatch.setattr(command.sandbox, "run_many", run_many)
    out = tmp_path / "o"
    run = grade.grade("rotations", [folder], out, jobs=2, progress=False, summary=False)
    by = {e["submission"]: e for e in run.entries}
    assert by["correct.ipynb"]["status"] == "error"
    assert "could not start" in by["correct.ipynb"]["detail"]
    assert "again" in by["correct.ipynb"]["detail"]
    assert len((out / "journal.jsonl").read_text().splitlines()) == 3
    monkeypatch.setattr(command.sandbox, "run_many", real)
    again = grade.grade("rotations", [folder], out, jobs=2, progress=False, summary=False)
    assert (again.graded_now, again.skipped) == (1, 3)
    assert {e["submission"]: e for e in again.entries}["correct.ipynb"]["total"] == POSSIBLE[
        "rotations"
    ]


BLANK = r"not written yet|is not set"


def test_a_blank_answer_is_told_once_per_question(tmp_path):
    """Issue 23: a blank answer repeated "not written yet" in every group of its question (on
    Gradescope too, which shows the same text). It is told in the first group; the later ones
    say it in a few words; and every count agrees with its noun."""
    blanks = tmp_path / "subs"
    blanks.mkdir()
    for name in bank.ASSIGNMENTS:
        (blanks / f"{name}.ipynb").write_bytes((SAMPLES / name / "blank.ipynb").read_bytes())
        run = grade.grade(name, [blanks / f"{name}.ipynb"], tmp_path / name, jobs=1, progress=False)
        assert run.entries[0]["total"] == 0
        text = (tmp_path / name / "feedback" / f"{name}.ipynb.md").read_text()
        assert not re.search(r"\b1 (points|cases)\b", text)
        for section in text.split("\n## ")[1:]:
            question = bank.question(name, section.split(":", 1)[0])
            lines = section.splitlines()
            told = [l for l in lines if l.startswith("  ") and re.search(BLANK, l)]
            assert len(told) == len(question.names), (question.name, told)
            for k, line in enumerate(lines):
                if line.startswith("- `"):
                    assert line.endswith(", as above") or lines[k + 1] == "  ```", line
