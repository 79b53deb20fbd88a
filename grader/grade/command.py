"""The ``grade`` command: every submission read, run in a sandbox, judged, written, journaled.

One exception boundary per submission: reading, running, judging and writing the feedback of one
submission may fail in any way; the failure becomes that submission's row (status ``error``, a
one-line reason naming the cause), it is journaled, and the run goes on. Files are read one at a
time as sandboxes free up, so every finished row is in the gradebook at once. The exit code of
``python -m grader grade`` is 0 when every row is ``graded``, 1 when some row needs a look, 2 for
a bad command line.
"""

import csv
import hashlib
import json
import logging
import os
import time
from dataclasses import dataclass, field
from pathlib import Path

from .. import ROOT
from ..bank import REFERENCE, all_cases, assignment
from . import sandbox, written
from .class_report import mistakes_of, report_figure, report_text
from .limits import Limits
from .protocol import calls_of, parse_report, task_for
from .reports import (
    Graded,
    Journal,
    Progress,
    feedback_text,
    gradebook_columns,
    one_line,
    summary_figure,
    summary_table,
    write_gradebook,
)
from .scoring import STATUSES, score, status_of, unstarted
from .submissions import (
    Invalid,
    code_cells,
    error_text,
    feedback_name,
    file_hash,
    find_submissions,
    load_submission,
    printable,
    row_names,
)

log = logging.getLogger(__name__)


def _zero(questions):
    scores = {q: 0.0 for q in questions}
    possible = {q: sum(float(c["points"]) for c in cases) for q, cases in questions.items()}
    return scores, possible


def not_graded(name, path, sha, questions, status, detail):
    """The row of a submission that was not run: ``invalid`` (it cannot be read) or ``error``."""
    scores, possible = _zero(questions)
    detail = one_line(detail)
    return Graded(
        name,
        printable(str(path)),
        sha,
        scores,
        possible,
        status,
        detail,
        feedback_text(name, status, detail, scores, possible, None),
    )


def assess(name, path, sha, questions, calls, outcome, seconds):
    """Judge one sandbox outcome: scores, status, one-line detail, feedback (trusted code)."""
    report, problems = parse_report(outcome.channel, calls)
    why = unstarted(outcome, report)
    if why:  # the machine's doing, not the submission's: not journaled
        graded = not_graded(
            name,
            path,
            sha,
            questions,
            "error",
            (
                f"the grader could not start this submission ({why}); "
                f"run the same grade command again to grade it"
            ),
        )
        graded.retry = True
        return graded
    status, reasons = status_of(outcome, report, problems)
    scores, possible, outcomes = score(questions, report["results"] if report else {}, REFERENCE)
    detail = one_line("; ".join(reasons))
    text = feedback_text(
        name, status, detail, scores, possible, outcomes, report["cell_errors"] if report else None
    )
    return Graded(
        name,
        printable(str(path)),
        sha,
        scores,
        possible,
        status,
        detail,
        text,
        seconds,
        mistakes_of(outcomes),
    )


def _grader_error(stage, err):
    return (
        f"the grader failed while {stage} this submission ({printable(error_text(err))}); "
        f"a bug in the grader: please report it"
    )


def check_out(out, questions, written_names):
    """Refuse an output folder that holds another assignment's grades (its gradebook has other
    question columns): grading into it would replace them. Raises ``ValueError``."""
    book = Path(out) / "gradebook.csv"
    if not book.is_file():
        return
    with open(book, newline="", encoding="utf-8") as f:
        header = next(csv.reader(f), [])
    ours = gradebook_columns(questions)
    if set(ours) - set(header) or set(header) - set(ours) - set(written_names):
        raise ValueError(
            f"{out} holds the grades of another assignment (its gradebook's "
            f"columns are {', '.join(header[1:-5])}): give another --out"
        )


def kept_names(journal):
    """``{absolute path: row name}`` of every file an earlier run journaled: a file keeps its
    name across resumes, whatever files come late."""
    return {key.rsplit("|", 2)[0]: entry["submission"] for key, entry in journal.done.items()}


GRADING_INPUTS = (
    "book/kinlab/checks.py",
    "book/kinlab/schema.py",
    "book/kinlab/diagnose.py",
    "grader/grade",
)
"""The code that grades, besides the cases: kinlab's checks, schema and diagnosis (which writes
the feedback) and every ``.py`` file of this package (the runner and the sandbox included)."""


def grading_files(root=ROOT):
    """The files :func:`grader_version` reads under ``root``, in a fixed order."""
    files = []
    for entry in GRADING_INPUTS:
        path = Path(root) / entry
        files += [path] if path.is_file() else sorted(path.rglob("*.py"))
    return files


def grader_version(questions, root=ROOT):
    """A hash of the cases and of the code that grades (:func:`grading_files`): part of every
    journal key, so new hidden tests or a fixed grader regrade."""
    h = hashlib.sha256(json.dumps(questions, sort_keys=True).encode())
    for path in grading_files(root):
        h.update(str(path.relative_to(root)).encode())
        h.update(path.read_bytes())
    return h.hexdigest()[:16]


@dataclass
class Run:
    """What :func:`grade` did: the output folder, the entries in submission order, counts."""

    out: Path
    entries: list
    graded_now: int
    skipped: int
    seconds: float
    summary: str = ""
    statuses: dict = field(default_factory=dict)
    written: Path | None = None
    """``written.html``, when the assignment has written questions (``hand_scores.csv`` beside)."""


LIVE_GRADEBOOK = 5.0
"""Seconds between rewrites of the gradebook while a run goes on (a live view). The journal is
the durable record: the gradebook is rewritten from it at the end of every run, a rerun of a
killed run included, so writing it after every submission (O(n^2) for n submissions) buys
nothing."""


def grade(name, submissions, out=None, jobs=None, timeout=60.0, progress=True, summary=True):
    """Grade ``submissions`` (files or folders) of assignment ``name`` into ``out``; returns a
    :class:`Run`. Raises ``ValueError`` only for bad arguments, never for a bad submission.

    Each file's way: read it (:meth:`Grading.read`, the sandbox task, or its row if it cannot be
    read), run it in a sandbox (:func:`~grader.grade.sandbox.run_many`, as sandboxes free up),
    judge what came back (:meth:`Grading.judge`), write its feedback and journal its row
    (:meth:`Grading.record`); every step inside the boundary of that one submission."""
    assignment(name)
    if isinstance(timeout, bool) or not isinstance(timeout, (int, float)) or not timeout > 0:
        raise ValueError(f"timeout must be a positive number of seconds, got {timeout!r}")
    if jobs is not None and not (isinstance(jobs, int) and jobs >= 1):
        raise ValueError(f"jobs must be a whole number of sandboxes, at least 1; got {jobs!r}")
    try:
        files = find_submissions(submissions)  # first: a typo writes nothing
    except FileNotFoundError as err:
        raise ValueError(str(err)) from None
    grading = Grading(
        name,
        files,
        Path(out) if out else ROOT / "_build" / "grades" / name,
        Limits.grading(timeout),
        progress,
    )
    try:
        for f, outcome in sandbox.run_many(grading.tasks(), jobs):
            grading.record(f, grading.judge(f, outcome))
    finally:
        grading.journal.close()
    return grading.finish(summary)


class Grading:
    """One ``grade`` run of assignment ``name`` over ``files`` into ``out``: the cases, the journal
    (what is done already), each file's row name and journal key, and what is collected as the
    files go through (:func:`grade` drives it)."""

    def __init__(self, name, files, out, limits, progress):
        self.name, self.files, self.out, self.limits = name, files, out, limits
        self.questions = all_cases(name)
        self.asked = written.points(name)  # the written questions, whose answers are hand graded
        check_out(out, self.questions, self.asked)
        (out / "feedback").mkdir(parents=True, exist_ok=True)
        self.calls = calls_of(self.questions)
        self.journal = Journal(out / "journal.jsonl")
        kept = kept_names(self.journal)
        self.names = row_names(
            files, {f: kept[os.path.abspath(f)] for f in files if os.path.abspath(f) in kept}
        )
        self.start = time.monotonic()
        version = grader_version(self.questions)
        self.keys = {}
        for f in files:
            sha = file_hash(f)
            self.keys[f] = (f"{os.path.abspath(f)}|{sha}|{version}", sha)
        self.todo = [f for f in files if self.keys[f][0] not in self.journal.done]
        self.bar = Progress(len(files), f"grading {name}") if progress else None
        for _ in range(len(files) - len(self.todo)):
            if self.bar:
                self.bar.update("done before", ran=False)
        self.retry = {}  # rows not journaled: the grader could not start them, a rerun grades them
        self.answers = {}  # the written answers of each file read now (journaled with its row)
        self.written_at = time.monotonic()

    def row(self, f, status, detail):
        """The row of a file that was not run (``invalid`` or ``error``)."""
        return not_graded(self.names[f], f, self.keys[f][1], self.questions, status, detail)

    def read(self, f):
        """The sandbox task of file ``f``, its written answers kept; ``None`` (its row recorded)
        if it cannot be read."""
        try:
            nb = load_submission(f, self.name)
            self.answers[f] = written.answers_of(nb, self.asked) if self.asked else None
            return task_for(f, code_cells(nb), self.calls, self.limits)
        except Invalid as err:
            self.answers[f] = written.unreadable(err)
            self.record(f, self.row(f, "invalid", str(err)))
        except Exception as err:  # noqa: BLE001 - the boundary: one row, the run goes on
            self.answers[f] = written.unreadable("the grader failed in reading the file")
            self.record(f, self.row(f, "error", _grader_error("reading", err)))
        return None

    def tasks(self):
        """The tasks of the files still to grade, each read when a sandbox is free for it."""
        for f in self.todo:
            task = self.read(f)
            if task is not None:
                yield task

    def judge(self, f, outcome):
        """The row of file ``f`` from its sandbox ``outcome``."""
        try:
            return assess(
                self.names[f], f, self.keys[f][1], self.questions, self.calls, outcome, outcome.wall
            )
        except Exception as err:  # noqa: BLE001 - the boundary: one row, the run goes on
            return self.row(f, "error", _grader_error("judging", err))

    def record(self, f, graded):
        """Write the feedback of file ``f`` and journal its row (the gradebook, live, now and then)."""
        graded.written = self.answers.pop(f, None)
        try:
            (self.out / "feedback" / feedback_name(graded.name)).write_text(
                graded.feedback, encoding="utf-8"
            )
        except (OSError, ValueError) as err:
            graded.status, graded.detail = "error", one_line(_grader_error("writing", err))
        if not graded.retry:
            self.journal.add(self.keys[f][0], graded)
        else:
            self.retry[f] = self.journal.entry(self.keys[f][0], graded)
        if time.monotonic() - self.written_at >= LIVE_GRADEBOOK:
            write_gradebook(self.out / "gradebook.csv", self.questions, self.entries())
            self.written_at = time.monotonic()
        if self.bar:
            self.bar.update(graded.status)

    def entry(self, f):
        """The row recorded for file ``f`` (journaled, or to grade again), or None."""
        return self.journal.done.get(self.keys[f][0]) or self.retry.get(f)

    def entries(self):
        """The rows recorded so far, in file order."""
        return [e for e in map(self.entry, self.files) if e]

    def finish(self, summary):
        """Write the gradebook, the written answers' page and the summaries; the :class:`Run`."""
        entries = self.entries()
        write_gradebook(self.out / "gradebook.csv", self.questions, entries)
        rows = {f: self.entry(f) for f in self.files if _regular(f)}
        page = (
            _collect_written(
                self.name,
                {self.names[f]: e["written"] for f, e in rows.items() if e},
                self.out,
            )
            if self.asked
            else None
        )
        run = Run(
            self.out,
            entries,
            len(self.todo),
            len(self.files) - len(self.todo),
            time.monotonic() - self.start,
            written=page,
        )
        run.statuses = {s: sum(e["status"] == s for e in entries) for s in STATUSES}
        if summary and entries:
            run.summary = (
                summary_table(self.questions, entries) + "\n" + report_text(self.questions, entries)
            )
            (self.out / "summary.txt").write_text(run.summary, encoding="utf-8")
            summary_figure(self.out / "summary.png", self.name, self.questions, entries)
            report_figure(self.out / "class_report.png", self.name, self.questions, entries)
        return run


def _regular(path):
    """A regular file that is not a link (links are never followed, not even for written answers)."""
    return not os.path.islink(path) and os.path.isfile(path)


def _collect_written(name, answers, out):
    """The page of the written ``answers`` for hand grading (:mod:`grader.grade.written`); a
    failure there is reported and never costs the gradebook."""
    try:
        return written.collect(name, answers, out)
    except Exception as err:  # noqa: BLE001 - hand-grading pages are extra: the grades stand
        log.error("written answers of %s not collected: %s", name, _grader_error("collecting", err))
        return None


def grade_samples(names=None, build=ROOT / "_build", jobs=None):
    """Regenerate and grade the bundled samples (:mod:`grader.exercises.samples`) of every assignment into
    ``build/grades/<a>/`` (the last step of ``python -m grader build``); returns the number of
    assignments whose samples could not be graded."""
    from ..bank import ASSIGNMENTS
    from ..exercises import samples

    failures = 0
    for name in names or ASSIGNMENTS:
        try:
            folder = samples.write(name, build)
        except (OSError, ValueError, KeyError) as err:
            log.error("samples of %s: %s", name, err)
            failures += 1
            continue
        run = grade(name, [folder], build / "grades" / name, jobs=jobs, progress=False)
        totals = ", ".join(
            f"{Path(e['submission']).stem} {e['total']}/{e['possible']} {e['status']}"
            for e in run.entries
        )
        log.info("grade ok: %s: %s -> %s", name, totals, run.out / "gradebook.csv")
    return failures
