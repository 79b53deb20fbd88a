"""Grade a whole class: ``python -m grader grade ASSIGNMENT SUBMISSION... [--out DIR]``.

Every submission (a notebook, an otter export zip, or a folder of them) is read in trusted code
(:mod:`.submissions`); its code cells run in a fresh sandbox (:mod:`grader.grade.sandbox`,
:mod:`grader.grade.runner`) that gets only the inputs of the graded calls; what comes back is checked
strictly as plain data (:mod:`.protocol`, :mod:`kinlab.schema`) and judged here against the cases
of :func:`grader.bank.all_cases` by :func:`kinlab.checks.judge`, with the one scoring rule
of :mod:`.scoring`: points are per otter test (one *group* of cases), all of its cases pass or it
scores nothing, exactly as the otter tests in the autograder zip score. :mod:`.reports` writes
the results and :mod:`.command` is the command itself.

Outputs in ``DIR`` (default ``_build/grades/<assignment>/``): ``gradebook.csv`` (one row per
file given: ``submission, <question>..., total, possible, status, detail, file``),
``feedback/<name>.md``, ``summary.txt``, ``summary.png`` and ``class_report.png`` (per question:
who got it, and the named mistakes by how many students made them: :mod:`.class_report`), and
``journal.jsonl``, one fsync'd
line per finished submission keyed by its path, its content hash and a hash of the cases and the
grading code (:func:`.command.grader_version`): a rerun skips what is done, so a run killed at
any moment (SIGKILL included) and run again grades every submission exactly once.

Status: ``graded``; ``timeout`` (a cell or call ran out of time); ``crashed`` (the submission
killed its own process, or printed too much); ``invalid`` (not a notebook of this assignment, a
symbolic link, another kind of file; the detail says why); ``flagged`` (tampering seen: patched
numpy/builtins/kinlab, forged or malformed results, reads of the grader's or the system's files,
network...); ``error`` (the grader failed on this submission: a bug, the detail names it).
``flagged`` wins over ``timeout``, which wins over ``crashed``; the detail lists every reason.
Every status is scored on what the submission's own functions return: a hung or crashing cell is
skipped and the rest still counts.

A loose ``.ipynb`` may have any file name (it is the student's); its notebook metadata must not
name another assignment. Inside an otter export zip the notebook must be ``<assignment>.ipynb``,
the name otter gives it.
"""

from .command import Run, assess, grade, grade_samples, not_graded
from .protocol import KINLAB, RUNNER, calls_of, parse_report, task_for
from .reports import Graded, Journal, csv_cell, feedback_text, summary_table, write_gradebook
from .scoring import STATUSES, group_scores, score, status_of
from .submissions import (
    Invalid,
    feedback_name,
    find_submissions,
    read_notebook,
    read_submission,
    row_names,
)

__all__ = [
    "Run",
    "assess",
    "grade",
    "grade_samples",
    "not_graded",
    "KINLAB",
    "RUNNER",
    "calls_of",
    "parse_report",
    "task_for",
    "Graded",
    "Journal",
    "csv_cell",
    "feedback_text",
    "summary_table",
    "write_gradebook",
    "STATUSES",
    "group_scores",
    "score",
    "status_of",
    "Invalid",
    "feedback_name",
    "find_submissions",
    "read_notebook",
    "read_submission",
    "row_names",
]
