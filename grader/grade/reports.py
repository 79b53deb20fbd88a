"""What a grading run writes: the journal, the gradebook, the feedback files, the summary and the
progress bar (trusted code; the text a submission controls is data here, never markup).

- ``journal.jsonl``: one fsync'd JSON line per finished submission (:class:`Journal`);
- ``gradebook.csv``: one row per submission, every cell safe to open in a spreadsheet and to
  print on a terminal (controls escaped; a text starting with ``= + - @``, or holding one after a
  ``;``, gets a ``'`` there: :func:`csv_cell`);
- ``feedback/<name>.md``: the submission's text (file name, exception messages, notes) only
  inside code spans and fenced blocks longer than any run of backticks in it, so it can neither
  add markdown (a fake score) nor raw HTML (:func:`feedback_text`);
- ``summary.txt``, ``summary.png``: per-question statistics (and the class report of
  :mod:`.class_report`, ``class_report.png``).

>>> csv_cell("=HYPERLINK(1)"), csv_cell("-3"), csv_cell(2.5)
("'=HYPERLINK(1)", "'-3", 2.5)
>>> md_code("a `b` c")
'``a `b` c``'
"""

import csv
import io
import json
import math
import os
import re
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import TypedDict

from kinlab.checks import NOT_WRITTEN, counted, hidden_feedback, joined
from kinlab.schema import text as schema_text

from .runner import NOT_DEFINED
from .scoring import STATUSES


def num(x):
    """A score as the gradebook shows it: whole numbers without ``.0``."""
    return int(x) if float(x).is_integer() else round(float(x), 3)


def visible(text, newlines=False):
    """``text`` with every character that a terminal, a spreadsheet or a browser could act on
    instead of showing written as an escape: C0 and C1 controls (ESC, BEL, CSI...), DEL, bidi
    overrides and isolates, zero-width and other format characters, line and paragraph
    separators, lone surrogates; where ``newlines`` (a block of text), ``\\n`` kept and tabs shown
    as spaces. The one rule for submission text in every output (CSV cells, feedback, HTML
    pages, the console).

    >>> visible("ok \\x1b]0;owned\\x07 \\x9b31m \\u202egnp.exe")
    'ok \\\\x1b]0;owned\\\\x07 \\\\x9b31m \\\\u202egnp.exe'
    """
    text = schema_text(text, 1 << 22)  # valid Unicode, whatever came in
    text = text.expandtabs(4) if newlines else text
    return "".join(
        ch if ch.isprintable() or (newlines and ch == "\n") else ascii(ch)[1:-1] for ch in text
    )


def one_line(text, limit=300):
    """``text`` on one line, at most ``limit`` characters, every control escaped
    (:func:`visible`)."""
    text = visible(" ".join(schema_text(text, 1 << 20).split()))
    return text if len(text) <= limit else text[: limit - 3] + "..."


@dataclass
class Graded:
    """One submission's outcome: the gradebook row and the feedback text."""

    name: str
    path: str
    sha256: str
    scores: dict
    possible: dict
    status: str
    detail: str
    feedback: str
    seconds: float = 0.0
    mistakes: dict = field(default_factory=dict)
    """``{question: {label: cause}}``: the named mistakes of its failing cases
    (:func:`grader.grade.class_report.mistakes_of`), for the class report."""
    retry: bool = False
    """The grader could not run it (no sandbox could start): shown, never journaled, so the next
    run grades it."""
    written: dict | str | None = None
    """Its written answers ``{question: answer}`` (or why they could not be read), taken from the
    notebook read for grading; ``None`` where the assignment has no written question."""

    @property
    def total(self):
        return sum(self.scores.values())

    def row(self):
        return {
            "submission": self.name,
            **{q: num(v) for q, v in self.scores.items()},
            "total": num(self.total),
            "possible": num(sum(self.possible.values())),
            "status": self.status,
            "detail": self.detail,
            "file": self.path,
        }


# --------------------------------------------------------------------------- markdown


def _fence(text, least):
    runs = [len(r) for r in re.findall(r"`+", text)]
    return "`" * max(least, max(runs, default=0) + 1)


def md_code(text):
    """``text`` on one line as an inline code span that nothing inside can close."""
    text = one_line(visible(text, newlines=True), 400)
    fence = _fence(text, 1)
    pad = " " if text.startswith("`") or text.endswith("`") or not text.strip() else ""
    return f"{fence}{pad}{text}{pad}{fence}"


def md_block(text, indent="  "):
    """``text`` as a fenced code block (indented under a list item) that nothing inside closes."""
    text = visible(text, newlines=True)
    fence = _fence(text, 3)
    return [indent + fence, *(indent + line for line in text.splitlines()), indent + fence]


def missing(case, got):
    """Why ``case`` failed if its function or variable is not there yet (a stub left ``...``, a
    name no cell defines, an answer left ``...``), else None.

    >>> missing({"function": "rot2d"}, {"kind": "error", "type": "NotWritten"})
    'is not written yet'
    >>> missing({"function": "rot2d"}, {"kind": "error", "type": "ValueError"}) is None
    True
    """
    if not isinstance(got, dict):
        return None
    if got.get("kind") == "error" and got.get("type") == NOT_WRITTEN:
        return "is not written yet"
    if got.get("kind") == "error" and got.get("message") == f"{case['function']} {NOT_DEFINED}":
        return "is not defined"
    if case.get("kind") == "value" and (got.get("kind") == "none" or got.get("type") == "ellipsis"):
        return "is not set"
    return None


def _group_lines(group, told):
    """The lines of one group; ``told`` holds the functions whose absence an earlier group of
    the question has shown (a later group then says so in a few words, not in a block again)."""
    hidden = " hidden," if group.hidden else ""
    head = f"- `{group.name}` ({counted(num(group.points), 'point')},{hidden} "
    head += f"{counted(group.size, 'case')})"
    if not group.failed:
        return [f"{head}: passed"]
    lines = [f"{head}: **failed** ({len(group.failed)} of {group.size})"]
    first = {}  # the first failing case of each function (a group may test several)
    for case, got, verdict in group.failed:
        first.setdefault(case["function"], (case, got, verdict))
    why = {f: missing(case, got) for f, (case, got, _) in first.items()}
    if all(why.values()) and set(why) <= told:
        return [f"{lines[0]}: {joined(f'{f} {w}' for f, w in why.items())}, as above"]
    for case, got, verdict in first.values():
        lines += md_block(
            hidden_feedback(case, got, verdict) if case["hidden"] else verdict.message
        )
    told.update(f for f, w in why.items() if w)
    return lines


def feedback_text(name, status, detail, scores, possible, outcomes, cell_errors=None):
    """The feedback file of one submission (markdown). ``outcomes`` is the third value of
    :func:`grader.grade.scoring.score` (``None`` for a submission that was not run)."""
    lines = [
        f"# Feedback for {md_code(name)}",
        "",
        f"Score: **{num(sum(scores.values()))} / {num(sum(possible.values()))}** "
        f"(status: {status})",
        "",
    ]
    if detail:
        lines += [f"Why: {md_code(detail)}", ""]
    if outcomes is None:
        return "\n".join(lines)
    lines += ["| question | score | possible |", "|---|---|---|"]
    lines += [f"| {q} | {num(scores[q])} | {num(possible[q])} |" for q in scores] + [""]
    if cell_errors:
        lines += ["Cells that raised an error (counting code cells from 0):", ""]
        lines += [
            f"- cell {k}: {md_code(v)}"
            for k, v in sorted(cell_errors.items(), key=lambda kv: int(kv[0]))
        ] + [""]
    for q, groups in outcomes.items():
        lines += [f"## {q}: {num(scores[q])} / {num(possible[q])}", "", *question_lines(groups), ""]
    return "\n".join(lines)


def question_lines(groups):
    """The feedback of one question (markdown): each of its groups, passed or failed, with the
    first failing case of each function (a hidden one by :func:`kinlab.checks.hidden_feedback`).
    The same text in the feedback file and on Gradescope."""
    told = set()
    return [line for group in groups for line in _group_lines(group, told)]


# --------------------------------------------------------------------------- journal, gradebook


class Entry(TypedDict):
    """One finished submission as the journal keeps it, one JSON line: what the gradebook, the
    summaries, the class report and the written answers' page are written from."""

    key: str
    """``<absolute path>|<content sha256>|<grader version>``: a rerun skips what it finds."""
    submission: str
    """The row's name (unique, printable; kept across resumes)."""
    total: float
    possible: float
    status: str
    detail: str
    file: str
    path: str
    scores: dict[str, float]
    """Points per question."""
    possible_q: dict[str, float]
    """Points possible per question."""
    sha256: str
    seconds: float
    mistakes: dict[str, dict[str, str]]
    written: dict[str, str] | str | None


ENTRY_KEYS = frozenset(Entry.__annotations__)


class Journal:
    """Append-only record of finished submissions, one fsync'd JSON line each (:class:`Entry`)."""

    def __init__(self, path):
        self.path = Path(path)
        self.done = {}
        if self.path.exists():
            for line in self.path.read_bytes().splitlines():
                try:
                    entry = json.loads(line)
                    if not isinstance(entry, dict) or not ENTRY_KEYS <= set(entry):
                        continue  # a line cut short by a kill, or of another grader
                    self.done[entry["key"]] = entry
                except (ValueError, TypeError):
                    continue
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        if self.path.stat().st_size and not self.path.read_bytes().endswith(b"\n"):
            os.write(self._fd, b"\n")  # end a torn line so the next entry starts clean

    @staticmethod
    def entry(key, graded) -> "Entry":
        """The journal entry of one finished submission (what the gradebook is written from)."""
        return Entry(
            key=key,
            submission=graded.name,
            total=num(graded.total),
            possible=num(sum(graded.possible.values())),
            status=graded.status,
            detail=graded.detail,
            file=graded.path,
            path=graded.path,
            scores=graded.scores,
            possible_q=graded.possible,
            sha256=graded.sha256,
            seconds=round(graded.seconds, 3),
            mistakes=graded.mistakes,
            written=graded.written,
        )

    def add(self, key, graded):
        entry = self.entry(key, graded)
        os.write(self._fd, (json.dumps(entry) + "\n").encode())
        os.fsync(self._fd)
        self.done[key] = entry

    def close(self):
        os.close(self._fd)


_FORMULA = re.compile(r"(^|;)(\s*)(?=[=+\-@])")
"""Where a spreadsheet would start a formula: the cell's start, and after each ``;``, which is
the list separator of Excel in German, French or Italian (it splits an unquoted cell there)."""


def csv_cell(value):
    """A gradebook cell that a spreadsheet shows as text, never runs as a formula, in any locale:
    controls escaped (:func:`visible`; a tab or CR cannot start a cell), and a ``'`` before
    ``= + - @`` at the start and after every ``;``.

    >>> csv_cell("semicolon;=1+2*3; @SUM(A1)")
    "semicolon;'=1+2*3; '@SUM(A1)"
    """
    return _FORMULA.sub(r"\1\2'", visible(value)) if isinstance(value, str) else value


def gradebook_columns(questions):
    return ["submission", *questions, "total", "possible", "status", "detail", "file"]


def write_gradebook(path, questions, entries):
    """Rewrite the gradebook (atomically) from journal entries."""
    cols = gradebook_columns(questions)
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=cols, extrasaction="ignore", lineterminator="\n")
    w.writeheader()
    for e in entries:
        row = {
            **{q: num(e["scores"].get(q, 0.0)) for q in questions},
            "submission": e["submission"],
            "total": e["total"],
            "possible": e["possible"],
            "status": e["status"],
            "detail": e["detail"],
            "file": e["file"],
        }
        w.writerow({c: csv_cell(row.get(c, "")) for c in cols})
    tmp = Path(path).with_suffix(".csv.tmp")
    tmp.write_text(buf.getvalue(), encoding="utf-8")
    os.replace(tmp, path)


# --------------------------------------------------------------------------- summary, progress


def _scored(entries):
    return [e for e in entries if e["status"] not in ("invalid", "error")]


def summary_table(questions, entries):
    """The text summary: per question possible, mean, median, full marks, zeros; status counts."""
    import statistics

    graded = _scored(entries)
    rows = [("question", "possible", "mean", "median", "full", "zero")]
    for q in [*questions, "total"]:
        vals = [float(e["total"] if q == "total" else e["scores"][q]) for e in graded]
        cap = (
            float(entries[0]["possible"] if q == "total" else entries[0]["possible_q"][q])
            if entries
            else 0.0
        )
        if vals:
            rows.append(
                (
                    q,
                    f"{num(cap)}",
                    f"{statistics.mean(vals):.2f}",
                    f"{statistics.median(vals):.2f}",
                    str(sum(v == cap for v in vals)),
                    str(sum(v == 0 for v in vals)),
                )
            )
        else:
            rows.append((q, f"{num(cap)}", "-", "-", "0", "0"))
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    text = "\n".join(
        "  ".join(c.ljust(w) if i == 0 else c.rjust(w) for i, (c, w) in enumerate(zip(r, widths)))
        for r in rows
    )
    counts = {s: sum(e["status"] == s for e in entries) for s in STATUSES}
    return (
        f"{len(entries)} submission{'s' * (len(entries) != 1)}: "
        + ", ".join(f"{n} {s}" for s, n in counts.items() if n)
        + f" ({len(graded)} scored)\n"
        + text
        + "\n"
    )


def summary_figure(path, name, questions, entries):
    """Per-question score distributions as a matplotlib figure (PNG)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator

    graded = _scored(entries)
    keys = [*questions, "total"]
    cols = min(4, len(keys))
    rows = math.ceil(len(keys) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 2.4 * rows), squeeze=False)
    for ax, q in zip(axes.flat, keys):
        vals = [float(e["total"] if q == "total" else e["scores"][q]) for e in graded]
        cap = (
            float(entries[0]["possible"] if q == "total" else entries[0]["possible_q"][q])
            if entries
            else 1.0
        )
        ax.hist(
            vals,
            bins=min(12, max(1, int(cap)) + 1),
            range=(0, cap or 1),
            color="#0072B2",
            edgecolor="white",
        )
        ax.set_title(f"{q} (of {num(cap)})", fontsize=9)
        ax.set_xlabel("points", fontsize=8)
        ax.set_ylabel("submissions", fontsize=8)
        ax.yaxis.set_major_locator(MaxNLocator(integer=True))  # counts are whole numbers
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[len(keys) :]:
        ax.axis("off")
    fig.suptitle(f"{name}: score distribution of {len(graded)} graded submissions", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


class Progress:
    """A progress bar on stderr: counts per status and the estimated time left."""

    def __init__(self, total, label, stream=None):
        self.total, self.label = total, label
        self.stream = stream or sys.stderr
        self.counts = {}
        self.done = 0
        self.timed = 0
        self.start = time.monotonic()
        self.last = 0.0
        self.tty = getattr(self.stream, "isatty", lambda: False)()

    def update(self, status, ran=True):
        self.done += 1
        self.timed += ran
        self.counts[status] = self.counts.get(status, 0) + 1
        now = time.monotonic()
        if self.tty or now - self.last >= 2 or self.done == self.total:
            self.last = now
            self.draw(now)

    def draw(self, now):
        elapsed = now - self.start
        left = self.total - self.done
        eta = elapsed / self.done * left if self.done else float("nan")
        width = 24
        fill = int(width * self.done / max(1, self.total))
        counts = " ".join(f"{s} {n}" for s, n in sorted(self.counts.items()))
        text = (
            f"{self.label} [{'#' * fill}{'.' * (width - fill)}] {self.done}/{self.total} "
            f"{counts}  {_clock(elapsed)} elapsed, ETA {_clock(eta)}"
        )
        self.stream.write(("\r" + text + "\x1b[K") if self.tty else text + "\n")
        if self.tty and self.done == self.total:
            self.stream.write("\n")
        self.stream.flush()


def _clock(seconds):
    if not math.isfinite(seconds):
        return "--:--"
    m, s = divmod(int(round(seconds)), 60)
    return f"{m}:{s:02d}"
