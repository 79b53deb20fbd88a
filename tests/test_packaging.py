"""What pip installs, and when built outputs are stale.

The wheel built from ``pyproject.toml`` holds every package of the rooms and every asset they read
(found next to their modules, not through a checkout's layout); installed alone, it imports and
says clearly what it cannot do without the book. Each staleness digest (:func:`grader.exercises.
assign.source_hash`, which decides whether ``python -m grader build`` reruns otter assign, and
:func:`grader.grade.command.grader_version`, part of every journal key) is computed from one
declared list of inputs, and changes when any file of it changes.
"""

import os
import shutil
import subprocess
import sys
import zipfile

import pytest

from grader import ROOT
from grader.exercises.assign import INPUTS, input_files, source_hash
from grader.grade.command import GRADING_INPUTS, grader_version, grading_files

PROJECT = ("pyproject.toml", "README.md", "solutions", "grader", "book/kinlab")
"""What a wheel is built from."""


def _copy(paths, dest):
    for rel in paths:
        src = ROOT / rel
        if src.is_dir():
            shutil.copytree(src, dest / rel, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            (dest / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / rel)


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    """The project's wheel, built with no network from a copy of what it is built from."""
    src, out = tmp_path_factory.mktemp("project"), tmp_path_factory.mktemp("wheel")
    _copy(PROJECT, src)
    subprocess.run(
        [
            sys.executable,
            "-m",
            "build",
            "--wheel",
            "--no-isolation",
            "--outdir",
            str(out),
            str(src),
        ],
        check=True,
        capture_output=True,
        text=True,
    )
    (built,) = out.glob("*.whl")
    return built


def _packages(folder):
    return {
        str(p.parent.relative_to(ROOT))
        for p in (ROOT / folder).rglob("__init__.py")
        if "__pycache__" not in p.parts
    }


def test_the_wheel_holds_every_package_and_asset(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    packages = _packages("grader") | _packages("solutions")
    packages |= {"kinlab" + p.removeprefix("book/kinlab") for p in _packages("book/kinlab")}
    assert {"grader/grade", "grader/bank", "grader/site", "grader/exercises"} <= packages
    missing = [p for p in packages if f"{p}/__init__.py" not in names]
    assert not missing, missing
    sources = [
        p
        for p in (ROOT / "grader").rglob("*")
        if p.is_file()
        and "__pycache__" not in p.parts
        and p.suffix in (".py", ".json", ".js", ".html", ".ipynb")
    ]
    assert len(sources) > 60
    absent = [str(p.relative_to(ROOT)) for p in sources if str(p.relative_to(ROOT)) not in names]
    assert not absent, absent
    assert not [n for n in names if n.startswith(("tests/", "book/0", "_build/", "benchmarks/"))]


def test_the_installed_wheel_imports_alone_and_refuses_to_build_without_the_book(wheel, tmp_path):
    target = tmp_path / "site-packages"
    subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "install",
            "--quiet",
            "--no-deps",
            "--no-index",
            "--target",
            str(target),
            str(wheel),
        ],
        check=True,
        capture_output=True,
    )
    env = dict(os.environ, PYTHONPATH=str(target))
    probe = (
        "import grader, kinlab, solutions, grader.bank, grader.site.math as m, "
        "grader.exercises.samples as s; from grader.grade import protocol as p; "
        "print(grader.__file__, kinlab.__file__, m.SCRIPT.is_file(), p.RUNNER.is_file(), "
        "len(list(s.FOLDER.glob('*/*.ipynb'))), len(grader.bank.all_cases('frames')))"
    )
    done = subprocess.run(
        [sys.executable, "-c", probe], cwd=tmp_path, env=env, capture_output=True, text=True
    )
    assert done.returncode == 0, done.stderr
    grader_file, kinlab_file, script, runner, samples, questions = done.stdout.split()
    assert grader_file.startswith(str(target)) and kinlab_file.startswith(str(target))
    assert (script, runner, samples) == ("True", "True", "20") and int(questions) == 3
    refused = subprocess.run(
        [sys.executable, "-m", "grader", "assign", "frames"],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
    )
    assert refused.returncode == 2 and "holds no book/" in refused.stderr, refused.stderr


def _changes_each(files, copy_root, digest):
    """For every file, an edit of it (one byte appended) changes ``digest()``; a new ``.py`` file
    in each declared folder does too. Returns the number of files edited."""
    before = digest()
    for f in files:
        data = f.read_bytes()
        f.write_bytes(data + b"\n")
        assert digest() != before, f"an edit of {f.relative_to(copy_root)} leaves the digest"
        f.write_bytes(data)
        assert digest() == before
    return len(files)


def test_the_exercise_digest_changes_with_each_declared_input(tmp_path):
    rel = [f.relative_to(ROOT) for f in input_files()]
    _copy(rel, tmp_path)
    assert source_hash(root=tmp_path) == source_hash()  # the same inputs, the same digest
    files = input_files(root=tmp_path)
    assert {str(f.relative_to(tmp_path)) for f in files} == {str(r) for r in rel}
    assert _changes_each(files, tmp_path, lambda: source_hash(root=tmp_path)) > 50
    for folder in (e for e in INPUTS if (ROOT / e).is_dir()):
        new = tmp_path / folder / "added.py"
        before = source_hash(root=tmp_path)
        new.write_text("x = 1\n")
        assert source_hash(root=tmp_path) != before, folder
        new.unlink()
    for rel_path in (
        "grader/bank/question.py",
        "book/kinlab/diagnose.py",
        "grader/exercises/gradescope_run.py",
        "grader/grade/runner.py",
    ):
        assert tmp_path / rel_path in files, rel_path  # what issue 21 found left out


def test_the_grading_digest_changes_with_each_declared_input(tmp_path):
    rel = [f.relative_to(ROOT) for f in grading_files()]
    _copy(rel, tmp_path)
    questions = {"q": [{"id": "q-1"}]}
    assert grader_version(questions, root=tmp_path) == grader_version(questions)
    files = grading_files(root=tmp_path)
    assert _changes_each(files, tmp_path, lambda: grader_version(questions, root=tmp_path)) > 10
    assert grader_version({"q": [{"id": "q-2"}]}, root=tmp_path) != grader_version(
        questions, root=tmp_path
    )
    assert {"book/kinlab/diagnose.py", "grader/grade/runner.py"} <= {
        str(f.relative_to(tmp_path)) for f in files
    }
    assert GRADING_INPUTS[-1] == "grader/grade"
