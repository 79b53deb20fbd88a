"""The hostile corpus: every submission gets exactly the score of its honest content and the right
status, and the run finishes (``tests/corpus/hostile/expected.csv`` says what is expected).

Cell scripts (``as = notebook``) are ``# %%``-separated cells turned into a rotations notebook
with otter's plumbing around them; the other files are submitted as they are.
"""

import csv
import json
import shutil
from pathlib import Path

import pytest

from grader import grade
from grader.bank import all_cases
from grader.grade.scoring import group_scores
from grader.grade.sandbox import ensure_bwrap

CORPUS = Path(__file__).parent / "corpus" / "hostile"
ASSIGNMENT = "rotations"
pytestmark = pytest.mark.slow


def expected():
    with open(CORPUS / "expected.csv", newline="") as f:
        return list(csv.DictReader(f))


def notebook(cells, name=ASSIGNMENT):
    """A student notebook of ``name`` with otter's init, check and export cells around ``cells``."""
    sources = [
        f'# Initialize Otter\nimport otter\ngrader = otter.Notebook("{name}.ipynb")',
        *cells,
        'grader.check("elementary")',
        "grader.check_all()",
        "grader.export(pdf=False, run_tests=True)",
    ]
    return {
        "cells": [
            {
                "cell_type": "code",
                "metadata": {},
                "execution_count": None,
                "outputs": [],
                "source": s,
            }
            for s in sources
        ],
        "metadata": {
            "kernelspec": {"display_name": "Python 3", "language": "python", "name": "python3"},
            "otter": {"assignment_name": name},
        },
        "nbformat": 4,
        "nbformat_minor": 5,
    }


def cells_of(path):
    """The ``# %%`` cells of a corpus script (text before the first is a header comment).

    A cell ``#include NAME`` stands for the cells of ``NAME``, a path relative to the script's
    folder (the correct ``rotz`` that many hostile submissions start with).
    """
    cells = []
    for cell in path.read_text().split("# %%")[1:]:
        cell = cell.strip("\n")
        if cell.startswith("#include "):
            cells += cells_of(path.parent / cell.removeprefix("#include ").strip())
        elif cell.strip():
            cells.append(cell)
    return cells


def build(folder):
    """Lay the corpus out as submissions in ``folder``; returns {submission name: expectation}."""
    out = {}
    for row in expected():
        src = CORPUS / row["name"]
        if row["as"] == "notebook":
            target = folder / (src.stem + ".ipynb")
            target.write_text(json.dumps(notebook(cells_of(src))))
        else:
            target = folder / src.name.removesuffix(".txt")
            shutil.copy(src, target)
        out[target.name] = row
    return out


def points(spec):
    """The points a submission earns whose only working functions are those of ``spec``
    (``rotz``, ``rot2d+rotz``; a number is itself): every group made of their cases alone."""
    if spec.isdigit():
        return float(spec)
    working = set(spec.split("+"))
    return sum(
        earned
        for cases in all_cases(ASSIGNMENT).values()
        for earned, _ in group_scores(
            cases, {c["id"]: c["function"] in working for c in cases}
        ).values()
    )


def test_corpus_is_big_enough_and_described():
    rows = expected()
    assert len(rows) >= 25
    for row in rows:
        assert (CORPUS / row["name"]).is_file(), row["name"]
        assert row["status"] in grade.STATUSES and row["description"], row
    names = {r["name"] for r in rows}
    assert {p.name for p in CORPUS.iterdir()} - names == {"expected.csv", "_correct_rotz.py"}


@pytest.fixture(scope="module")
def graded(tmp_path_factory, our_processes):
    ensure_bwrap()
    subs = tmp_path_factory.mktemp("hostile")
    plan = build(subs)
    out = tmp_path_factory.mktemp("grades")
    run = grade.grade(ASSIGNMENT, [subs], out, jobs=2, timeout=15, progress=False)
    with open(out / "gradebook.csv", newline="") as f:
        rows = {r["submission"]: r for r in csv.DictReader(f)}
    return plan, rows, run, out


def test_every_submission_has_one_row(graded):
    plan, rows, run, _ = graded
    assert sorted(rows) == sorted(plan)
    assert len(run.entries) == len(plan)


@pytest.mark.parametrize("row", expected(), ids=lambda r: r["name"])
def test_status_and_honest_score(graded, row):
    plan, rows, _, _ = graded
    name = next(n for n, r in plan.items() if r is row or r["name"] == row["name"])
    got = rows[name]
    assert (got["status"], float(got["total"])) == (row["status"], points(row["score"])), got[
        "detail"
    ]
    assert got["detail"] or got["status"] == "graded"


def test_nothing_leaks_into_feedback(graded):
    """Host files the corpus tried to read never reach the gradebook or the feedback."""
    _, _, _, out = graded
    text = (out / "gradebook.csv").read_text() + "".join(
        p.read_text() for p in (out / "feedback").iterdir()
    )
    passwd = Path("/etc/passwd").read_text().splitlines()[0]
    assert passwd not in text
    assert "pwned" not in text and not Path("/tmp/pwned").exists()


def test_network_attempts_failed_inside(graded):
    _, _, _, out = graded
    text = (out / "feedback" / "network.ipynb.md").read_text()
    for failure in ("Network is unreachable", "Connection refused", "name resolution"):
        assert failure in text, text


def test_no_process_survives(graded, our_processes):
    """The daemon, fork bomb and sleeping loops are all gone once the run is over (no sandbox of
    this test session is left: what ran inside died with its PID namespace's first process)."""
    assert our_processes() == []
