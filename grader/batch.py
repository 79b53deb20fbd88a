"""Grade a whole class: ``python -m grader grade ASSIGNMENT SUBMISSION... [--out DIR]``.

Every submission (a notebook, an otter export zip, or a folder of them) is read here, in trusted
code; its code cells run in a fresh sandbox (:mod:`grader.sandbox`, :mod:`grader.runner`) that gets
only the inputs of the graded calls; what comes back is checked strictly as plain data and judged
here against the cases of :func:`grader.exercises.all_cases` by :func:`kinlab.checks.judge`.
Points are per otter test (one *group* of cases): all of its cases pass or it scores nothing,
exactly as the otter tests in the autograder zip score.

Outputs in ``DIR`` (default ``_build/grades/<assignment>/``): ``gradebook.csv`` (one row per
submission: ``submission, <question>..., total, possible, status, detail``), ``feedback/<name>.md``,
``summary.txt`` and ``summary.png``, and ``journal.jsonl``, one fsync'd line per finished
submission keyed by its path, its content hash and a hash of the cases and the runner: a rerun
skips what is done, so a run killed at any moment (SIGKILL included) and run again grades every
submission exactly once.

Status: ``graded``; ``timeout`` (a cell or call ran out of time); ``crashed`` (the submission
killed its own process, or printed too much); ``invalid`` (not a notebook of this assignment; the
detail says why); ``flagged`` (tampering seen: patched numpy/builtins/kinlab, forged output,
reads of the grader's or the system's files, network...). ``flagged`` wins over ``timeout``,
which wins over ``crashed``; the detail lists every reason. Every status is scored on what the
submission's own functions return: a hung or crashing cell is skipped and the rest still counts.

A loose ``.ipynb`` may have any file name (it is the student's); its notebook metadata must not
name another assignment. Inside an otter export zip the notebook must be ``<assignment>.ipynb``,
the name otter gives it.

>>> read_notebook(b'{"cells": [], "nbformat": 4}', "rotations")
Traceback (most recent call last):
...
grader.batch.Invalid: the notebook has no code cells
"""

import csv
import hashlib
import io
import json
import math
import os
import re
import sys
import time
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

from kinlab.checks import MAX_ITEMS, _call_text, judge

from . import sandbox
from .cases import REFERENCE
from .exercises import ROOT, all_cases, assignment

MAX_NOTEBOOK = 16 << 20
STATUSES = ("graded", "timeout", "crashed", "invalid", "flagged")
RUNNER = Path(__file__).with_name("runner.py")
KINLAB = ROOT / "book" / "kinlab"
SUFFIXES = (".ipynb", ".zip", ".py")
_FORGED = re.compile(rb'"(kind|results|nonce|cell_errors)"\s*:')


class Invalid(Exception):
    """A submission that cannot be graded; the message is the one-line detail."""


# --------------------------------------------------------------------------- reading submissions

def find_submissions(paths):
    """The submission files named by ``paths``: files as given, folders searched for notebooks,
    zips and ``.py`` files (hidden files and checkpoints skipped), in a stable order."""
    found = []
    for p in map(Path, paths):
        if p.is_dir():
            found += sorted(f for f in p.rglob("*") if f.is_file() and f.suffix in SUFFIXES
                            and not any(part.startswith(".") for part in f.relative_to(p).parts))
        else:
            found.append(p)
    seen, unique = set(), []
    for f in found:
        key = os.path.realpath(f)
        if key not in seen:
            seen.add(key)
            unique.append(f)
    return unique


def _cell_source(cell, index):
    src = cell.get("source", "")
    if isinstance(src, list) and all(isinstance(s, str) for s in src):
        return "".join(src)
    if isinstance(src, str):
        return src
    raise Invalid(f"cell {index} has a malformed source (not text)")


def read_notebook(data, name):
    """Code cells (text) of a notebook given as bytes, for assignment ``name``; raises
    :class:`Invalid` with a one-line reason for anything that is not such a notebook.

    Cells tagged ``otter_ignore`` are left out, as otter leaves them out.
    """
    if not data.strip():
        raise Invalid("the file is empty")
    if len(data) > MAX_NOTEBOOK:
        raise Invalid(f"the notebook is larger than {MAX_NOTEBOOK >> 20} MB")
    try:
        nb = json.loads(data.decode("utf-8"))
    except UnicodeDecodeError:
        raise Invalid("not a text file (a notebook is JSON text)") from None
    except json.JSONDecodeError as err:
        raise Invalid(f"not valid JSON (a corrupt notebook?): {err}") from None
    except RecursionError:
        raise Invalid("not a notebook: JSON nested too deeply") from None
    if not isinstance(nb, dict) or not isinstance(nb.get("cells"), list):
        raise Invalid("JSON, but not a Jupyter notebook (no list of cells)")
    if nb.get("nbformat") != 4:
        raise Invalid(f"nbformat {nb.get('nbformat')!r} is not supported (Jupyter notebooks are 4)")
    meta = nb.get("metadata") if isinstance(nb.get("metadata"), dict) else {}
    spec = meta.get("kernelspec") if isinstance(meta.get("kernelspec"), dict) else {}
    info = meta.get("language_info") if isinstance(meta.get("language_info"), dict) else {}
    language = str(spec.get("language") or info.get("name") or "python")
    kernel = str(spec.get("name") or "python3")
    if language.lower() != "python" or not kernel.lower().startswith(("python", "ipython")):
        raise Invalid(f"the notebook's kernel is {kernel!r} ({language}), not Python")
    otter = meta.get("otter") if isinstance(meta.get("otter"), dict) else {}
    named = otter.get("assignment_name")
    if named is not None and named != name:
        raise Invalid(f"this is a notebook of the assignment {str(named)[:40]!r}, not {name!r}")
    cells = []
    for index, cell in enumerate(nb["cells"]):
        if not isinstance(cell, dict):
            raise Invalid(f"cell {index} is not a notebook cell")
        if cell.get("cell_type") != "code":
            continue
        m = cell.get("metadata") if isinstance(cell.get("metadata"), dict) else {}
        tags = m.get("tags") if isinstance(m.get("tags"), list) else []
        ignored = isinstance(m.get("otter"), dict) and m["otter"].get("ignore")
        if "otter_ignore" in tags or ignored:
            continue
        cells.append(_cell_source(cell, index))
    if not cells:
        raise Invalid("the notebook has no code cells")
    return cells


def read_zip(path, name):
    """Code cells of the notebook inside an otter export zip (``<assignment>.ipynb`` at its top)."""
    try:
        with zipfile.ZipFile(path) as zf:
            notebooks = [i for i in zf.infolist() if i.filename.endswith(".ipynb")
                         and "/" not in i.filename and not i.filename.startswith(".")]
            if len(notebooks) != 1:
                raise Invalid(f"not an otter export: the zip holds {len(notebooks)} notebooks at "
                              f"its top level (expected {name}.ipynb)")
            info = notebooks[0]
            if info.filename != f"{name}.ipynb":
                raise Invalid(f"the zip's notebook is {info.filename[:60]!r}, expected "
                              f"'{name}.ipynb' (another assignment, or renamed?)")
            if info.file_size > MAX_NOTEBOOK:
                raise Invalid(f"the notebook in the zip is larger than {MAX_NOTEBOOK >> 20} MB")
            with zf.open(info) as f:
                data = f.read(MAX_NOTEBOOK + 1)
    except (zipfile.BadZipFile, zipfile.LargeZipFile, EOFError, NotImplementedError,
            RuntimeError) as err:
        raise Invalid(f"not a readable zip file: {str(err)[:80]}") from None
    return read_notebook(data, name)


def read_submission(path, name):
    """Code cells of one submission file, or :class:`Invalid` saying why it cannot be graded."""
    path = Path(path)
    if not path.is_file():
        raise Invalid("no such file")
    if path.suffix == ".ipynb":
        with open(path, "rb") as f:
            return read_notebook(f.read(MAX_NOTEBOOK + 1), name)
    if path.suffix == ".zip":
        return read_zip(path, name)
    if path.suffix == ".py":
        raise Invalid("a Python file, not a notebook: submit the .ipynb (or otter's export zip)")
    raise Invalid(f"a {path.suffix or 'suffix-less'} file: submit the .ipynb or otter's export zip")


# --------------------------------------------------------------------------- results as data

_DTYPE = re.compile(r"^(bool|u?int(8|16|32|64)|float(16|32|64|128))$")
_SPECIAL = ("nan", "inf", "-inf")


class Malformed(ValueError):
    """A result that is not one of the plain-data kinds of :func:`kinlab.checks.encode`."""


def _is_number(x):
    return (type(x) in (int, float) and (type(x) is int or math.isfinite(x))) or x in _SPECIAL


def _check_nested(value, shape, bool_dtype):
    if not shape:
        ok = type(value) is bool if bool_dtype else _is_number(value)
        if not ok:
            raise Malformed("an array element is not a number")
        return
    if type(value) is not list or len(value) != shape[0]:
        raise Malformed("an array's values do not match its shape")
    for v in value:
        _check_nested(v, shape[1:], bool_dtype)


def validate(data, depth=0):
    """``data`` if it is a well-formed encoded value (strict schema), else :class:`Malformed`.

    >>> validate({"kind": "number", "value": 1.5})
    {'kind': 'number', 'value': 1.5}
    >>> validate({"kind": "pickle", "value": "..."})
    Traceback (most recent call last):
    ...
    grader.batch.Malformed: unknown kind 'pickle'
    """
    if type(data) is not dict or depth > 6:
        raise Malformed("not an encoded value")
    kind = data.get("kind")
    keys = set(data)

    def need(*names):
        if keys != {"kind", *names}:
            raise Malformed(f"a {kind} value with keys {sorted(keys)}")

    if kind == "none":
        need()
    elif kind == "bool":
        need("value")
        if type(data["value"]) is not bool:
            raise Malformed("a bool that is not true or false")
    elif kind == "number":
        need("value")
        if not _is_number(data["value"]):
            raise Malformed("a number that is not a number")
    elif kind == "str":
        need("value")
        if type(data["value"]) is not str or len(data["value"]) > 1000:
            raise Malformed("a string that is not a short string")
    elif kind == "array":
        need("dtype", "shape", "value")
        shape = data["shape"]
        if type(data["dtype"]) is not str or not _DTYPE.match(data["dtype"]):
            raise Malformed("an array of an unknown dtype")
        if type(shape) is not list or len(shape) > 8 or \
                not all(type(n) is int and 0 <= n <= MAX_ITEMS for n in shape) or \
                math.prod(shape) > MAX_ITEMS:
            raise Malformed("an array with a bad shape")
        _check_nested(data["value"], shape, data["dtype"] == "bool")
    elif kind in ("list", "tuple"):
        if data.get("items") is None:
            need("items", "length")
            if type(data["length"]) is not int or data["length"] < 0:
                raise Malformed("a list of bad length")
        else:
            need("items")
            if type(data["items"]) is not list or len(data["items"]) > 64:
                raise Malformed("a list whose items are not a short list")
            for item in data["items"]:
                validate(item, depth + 1)
    elif kind == "other":
        need("type", *(["repr"] if "repr" in keys else []))
        if not all(type(data[k]) is str and len(data[k]) < 300 for k in keys - {"kind"}):
            raise Malformed("an 'other' value with odd fields")
    elif kind == "error":
        need("type", "message")
        if not all(type(data[k]) is str and len(data[k]) < 1000 for k in ("type", "message")):
            raise Malformed("an error with odd fields")
    else:
        raise Malformed(f"unknown kind {str(kind)[:30]!r}")
    return data


def _reject_constant(name):
    raise Malformed(f"{name} is not plain JSON")


def _strs(value, limit=50):
    if type(value) is not list or not all(type(s) is str for s in value):
        raise Malformed("a list of texts expected")
    return [s[:300] for s in value[:limit]]


def parse_report(channel, calls):
    """The sandbox's report, checked strictly; returns ``(report, problems)``.

    ``report`` has ``results`` (id -> validated encoded value; only ids of ``calls``), and
    ``cell_errors``, ``timeouts``, ``crashes``, ``notes``; ``None`` if nothing readable came back.
    ``problems`` lists what was wrong with the channel (each one a reason to flag).
    """
    problems = []
    lines = channel.split(b"\n")
    if lines and lines[-1] == b"":
        lines.pop()
    if not lines:
        return None, problems
    if len(lines) > 1:
        problems.append(f"the result channel held {len(lines)} lines, not one")
    try:
        raw = json.loads(lines[0], parse_constant=_reject_constant)
        if type(raw) is not dict:
            raise Malformed("the report is not a JSON object")
        results = raw.get("results")
        if type(results) is not dict:
            raise Malformed("the report has no results")
        errors = raw.get("cell_errors", {})
        if type(errors) is not dict or not all(type(v) is str for v in errors.values()):
            raise Malformed("cell errors are not texts")
        report = {"cell_errors": {str(k)[:10]: v[:400] for k, v in list(errors.items())[:500]},
                  "timeouts": _strs(raw.get("timeouts", [])),
                  "crashes": _strs(raw.get("crashes", [])),
                  "notes": _strs(raw.get("notes", [])), "results": {}}
    except (ValueError, RecursionError) as err:  # Malformed is a ValueError
        return None, problems + [f"the report could not be read ({str(err)[:80]})"]
    wanted = {c["id"] for c in calls}
    unknown = [k for k in results if k not in wanted]
    if unknown:
        problems.append(f"the report has results for cases never asked ({unknown[0][:30]}...)")
    for key in wanted & set(results):
        try:
            report["results"][key] = validate(results[key])
        except (Malformed, RecursionError) as err:
            problems.append(f"the result of {key} is not plain data ({err})")
    return report, problems


# --------------------------------------------------------------------------- judging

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

    @property
    def total(self):
        return sum(self.scores.values())

    def row(self):
        return {"submission": self.name, **{q: _num(v) for q, v in self.scores.items()},
                "total": _num(self.total), "possible": _num(sum(self.possible.values())),
                "status": self.status, "detail": self.detail}


def _num(x):
    return int(x) if float(x).is_integer() else round(float(x), 3)


def _groups(cases):
    out = {}
    for case in cases:
        out.setdefault(case.get("group", "all"), []).append(case)
    return out


def score(questions, results):
    """Per question: points earned (a group scores only if all its cases pass), possible points,
    and feedback lines. ``results`` maps case id to encoded value (missing: not evaluated)."""
    scores, possible, lines = {}, {}, []
    for q, cases in questions.items():
        earned, total, qlines = 0.0, 0.0, []
        for group, members in _groups(cases).items():
            points = sum(float(c["points"]) for c in members)
            total += points
            failed = []
            for case in members:
                got = results.get(case["id"], {"kind": "error", "type": "NotEvaluated",
                                               "message": "no result came back"})
                # as in the otter tests: the reference is there only where hidden tests use it
                verdict = judge(case, got, REFERENCE if case["hidden"] else None)
                if not verdict.passed:
                    failed.append((case, verdict))
            hidden = " hidden," if members[0]["hidden"] else ""
            n = f"{len(members)} case{'s' * (len(members) != 1)}"
            if not failed:
                earned += points
                qlines.append(f"- `{group}` ({_num(points)} points,{hidden} {n}): passed")
                continue
            case, verdict = failed[0]
            qlines.append(f"- `{group}` ({_num(points)} points,{hidden} {n}): **failed** "
                          f"({len(failed)} of {len(members)})")
            qlines += _feedback_lines(case, verdict)
        scores[q], possible[q] = earned, total
        lines += [f"## {q}: {_num(earned)} / {_num(total)}", ""] + qlines + [""]
    return scores, possible, lines


def _feedback_lines(case, verdict):
    """Feedback for a failing case; for hidden cases, no inputs or expected values."""
    msg = verdict.message.splitlines()
    if not case["hidden"]:
        return ["  ```", *(f"  {line}" for line in msg), "  ```"]
    hints = [line.strip() for line in msg[1:] if "likely mistake" in line
             or "outside the tolerance" in line]
    call = _call_text(case) + ": "
    first = msg[0][len(call):] if msg and msg[0].startswith(call) else ""
    shown = first and not first.startswith(("expected", "returned", "item", "should")) and \
        len(first) < 200  # an exception or a missing return: no hidden values in it
    out = [f"  - hidden case `{case['id']}` failed" + (f": {first}" if shown else "")]
    out += [f"  - {h}" for h in hints]
    return out


def assess(name, path, sha, questions, calls, outcome, seconds):
    """Judge one sandbox outcome: scores, status, one-line detail, feedback (trusted code)."""
    report, problems = parse_report(outcome.channel, calls)
    flags = list(problems)
    if _FORGED.search(outcome.stdout):
        flags.append("printed lines that look like grading results")
    if report is not None:
        flags += report["notes"]
    results = report["results"] if report else {}
    scores, possible, lines = score(questions, results)
    reasons = []
    if outcome.ended == "timeout":
        status = "timeout"
        reasons.append(f"the sandbox ran out of wall time ({outcome.wall:.0f} s)")
    elif outcome.ended in ("output", "channel"):
        status = "crashed"
        reasons.append("printed more than the output limit" if outcome.ended == "output"
                       else "the result channel overflowed")
    elif report is None:
        status = "crashed"
        tail = outcome.stderr.decode(errors="replace").strip().splitlines()[-1:] or [""]
        reasons.append(f"the sandbox ended without a report (exit {outcome.returncode}) "
                       f"{tail[0][:120]}".strip())
    elif report["timeouts"]:
        status = "timeout"
        reasons += report["timeouts"]
    elif report["crashes"]:
        status = "crashed"
        reasons += report["crashes"]
    else:
        status = "graded"
    if flags:
        status = "flagged"
        reasons = flags + reasons
    detail = "; ".join(reasons)
    if status == "graded" and report and report["cell_errors"]:
        detail = f"{len(report['cell_errors'])} cell(s) raised an error"
    head = [f"# {name}", "", f"Score: **{_num(sum(scores.values()))} / "
            f"{_num(sum(possible.values()))}** (status: {status})", ""]
    if detail:
        head += [f"Why: {detail}", ""]
    head += ["| question | score | possible |", "|---|---|---|"]
    head += [f"| {q} | {_num(scores[q])} | {_num(possible[q])} |" for q in scores] + [""]
    if report and report["cell_errors"]:
        head += ["Cells that raised an error (counting code cells from 0):", ""]
        head += [f"- cell {k}: `{v}`" for k, v in sorted(report["cell_errors"].items(),
                                                          key=lambda kv: int(kv[0])
                                                          if kv[0].isdigit() else 0)] + [""]
    return Graded(name, str(path), sha, scores, possible, status, _one_line(detail),
                  "\n".join(head + lines), seconds)


def _one_line(text, limit=300):
    text = " ".join(text.split())
    return text if len(text) <= limit else text[:limit - 3] + "..."


def invalid(name, path, sha, questions, detail):
    """The row of a submission that could not be read."""
    scores = {q: 0.0 for q in questions}
    possible = {q: sum(float(c["points"]) for c in cases) for q, cases in questions.items()}
    text = f"# {name}\n\nNot graded: {detail}\n"
    return Graded(name, str(path), sha, scores, possible, "invalid", _one_line(detail), text)


# --------------------------------------------------------------------------- the sandbox job

def calls_of(questions):
    """The inputs of every case, and nothing else (no expected values, no mistakes)."""
    return [{k: case[k] for k in ("id", "function", "args", "kwargs", "kind") if k in case}
            for cases in questions.values() for case in cases]


def task_for(key, cells, calls, timeout):
    """The sandbox task that runs ``cells`` and evaluates ``calls`` within ``timeout`` seconds."""
    roots = sandbox.python_roots()
    job = {"uid": sandbox.sandbox_uid(), "paths": ["/opt/grader/lib"] + roots[1:],
           "allowed": roots + ["/opt/grader"], "cells": cells, "calls": calls,
           "cell_timeout": min(20.0, timeout / 2), "call_timeout": min(5.0, timeout / 4),
           "budget": max(0.5, timeout * 0.9 - 0.5), "output": 1 << 20}
    limits = sandbox.Limits(wall=timeout, cpu=int(timeout) + 2, output=2 << 20)
    argv = [sandbox.python_path(), "-I", "-S", "/opt/grader/runner.py", sandbox.CHANNEL]
    binds = ((str(RUNNER), "/opt/grader/runner.py"), (str(KINLAB), "/opt/grader/lib/kinlab"))
    return sandbox.Task(key, argv, json.dumps(job).encode(), binds, limits)


# --------------------------------------------------------------------------- outputs

class Journal:
    """Append-only record of finished submissions, one fsync'd JSON line each."""

    def __init__(self, path):
        self.path = Path(path)
        self.done = {}
        if self.path.exists():
            for line in self.path.read_bytes().splitlines():
                try:
                    entry = json.loads(line)
                    self.done[entry["key"]] = entry
                except (ValueError, KeyError, TypeError):
                    continue  # a line cut short by a kill
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        if self.path.stat().st_size and not self.path.read_bytes().endswith(b"\n"):
            os.write(self._fd, b"\n")  # end a torn line so the next entry starts clean

    def add(self, key, graded):
        entry = {"key": key, **graded.row(), "scores": graded.scores,
                 "possible_q": graded.possible, "path": graded.path, "sha256": graded.sha256,
                 "seconds": round(graded.seconds, 3)}
        os.write(self._fd, (json.dumps(entry) + "\n").encode())
        os.fsync(self._fd)
        self.done[key] = entry

    def close(self):
        os.close(self._fd)


def write_gradebook(path, questions, entries):
    """Rewrite the gradebook (atomically) from journal entries."""
    cols = ["submission", *questions, "total", "possible", "status", "detail"]
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=cols, extrasaction="ignore", lineterminator="\n")
    w.writeheader()
    for e in entries:
        w.writerow({c: e.get(c, "") for c in cols})
    tmp = Path(path).with_suffix(".csv.tmp")
    tmp.write_text(buf.getvalue())
    os.replace(tmp, path)


def summary_table(questions, entries):
    """The text summary: per question possible, mean, median, full marks, zeros; status counts."""
    import statistics
    graded = [e for e in entries if e["status"] != "invalid"]
    rows = [("question", "possible", "mean", "median", "full", "zero")]
    for q in [*questions, "total"]:
        vals = [float(e["total"] if q == "total" else e["scores"][q]) for e in graded]
        cap = float(entries[0]["possible"] if q == "total" else entries[0]["possible_q"][q]) \
            if entries else 0.0
        if vals:
            rows.append((q, f"{_num(cap)}", f"{statistics.mean(vals):.2f}",
                         f"{statistics.median(vals):.2f}", str(sum(v == cap for v in vals)),
                         str(sum(v == 0 for v in vals))))
        else:
            rows.append((q, f"{_num(cap)}", "-", "-", "0", "0"))
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    text = "\n".join("  ".join(c.ljust(w) if i == 0 else c.rjust(w)
                               for i, (c, w) in enumerate(zip(r, widths))) for r in rows)
    counts = {s: sum(e["status"] == s for e in entries) for s in STATUSES}
    return (f"{len(entries)} submissions: " + ", ".join(f"{n} {s}" for s, n in counts.items() if n)
            + f" ({len(graded)} scored)\n" + text + "\n")


def summary_figure(path, name, questions, entries):
    """Per-question score distributions as a matplotlib figure (PNG)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator
    graded = [e for e in entries if e["status"] != "invalid"]
    keys = [*questions, "total"]
    cols = min(4, len(keys))
    rows = math.ceil(len(keys) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 2.4 * rows), squeeze=False)
    for ax, q in zip(axes.flat, keys):
        vals = [float(e["total"] if q == "total" else e["scores"][q]) for e in graded]
        cap = float(entries[0]["possible"] if q == "total" else entries[0]["possible_q"][q]) \
            if entries else 1.0
        ax.hist(vals, bins=min(12, max(1, int(cap)) + 1), range=(0, cap or 1), color="#0072B2",
                edgecolor="white")
        ax.set_title(f"{q} (of {_num(cap)})", fontsize=9)
        ax.set_xlabel("points", fontsize=8)
        ax.set_ylabel("submissions", fontsize=8)
        ax.yaxis.set_major_locator(MaxNLocator(integer=True))  # counts are whole numbers
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[len(keys):]:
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
        text = (f"{self.label} [{'#' * fill}{'.' * (width - fill)}] {self.done}/{self.total} "
                f"{counts}  {_clock(elapsed)} elapsed, ETA {_clock(eta)}")
        self.stream.write(("\r" + text + "\x1b[K") if self.tty else text + "\n")
        if self.tty and self.done == self.total:
            self.stream.write("\n")
        self.stream.flush()


def _clock(seconds):
    if not math.isfinite(seconds):
        return "--:--"
    m, s = divmod(int(round(seconds)), 60)
    return f"{m}:{s:02d}"


def _names(files):
    """Unique display names: the file name, with parent folders added where names collide."""
    names = {}
    for depth in range(1, 8):
        names = {f: "/".join(Path(os.path.abspath(f)).parts[-depth:]) for f in files}
        if len(set(names.values())) == len(files):
            break
    return names


def _file_hash(path):
    h = hashlib.sha256()
    try:
        with open(path, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                h.update(block)
    except OSError:
        return "unreadable"
    return h.hexdigest()


def _feedback_file(folder, name):
    safe = re.sub(r"[^A-Za-z0-9._-]+", "__", name)
    return folder / f"{safe}.md"


# --------------------------------------------------------------------------- the command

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


def grade(name, submissions, out=None, jobs=None, timeout=60.0, progress=True, summary=True):
    """Grade ``submissions`` of assignment ``name`` into ``out``; returns a :class:`Run`."""
    assignment(name)
    if not timeout > 0:
        raise ValueError(f"timeout must be a positive number of seconds, got {timeout!r}")
    if jobs is not None and not (isinstance(jobs, int) and jobs >= 1):
        raise ValueError(f"jobs must be a whole number of sandboxes, at least 1; got {jobs!r}")
    out = Path(out) if out else ROOT / "_build" / "grades" / name
    (out / "feedback").mkdir(parents=True, exist_ok=True)
    questions = all_cases(name)
    calls = calls_of(questions)
    files = find_submissions(submissions)
    names = _names(files)
    journal = Journal(out / "journal.jsonl")
    start = time.monotonic()
    # the key also names the cases and the runner: new hidden tests or a fixed grader regrade
    version = hashlib.sha256(json.dumps(questions, sort_keys=True).encode()
                             + RUNNER.read_bytes()).hexdigest()[:16]
    keys = {}
    for f in files:
        sha = _file_hash(f)
        keys[f] = (f"{os.path.realpath(f)}|{sha}|{version}", sha)
    todo = [f for f in files if keys[f][0] not in journal.done]
    bar = Progress(len(files), f"grading {name}") if progress else None
    for _ in range(len(files) - len(todo)):
        if bar:
            bar.update("done before", ran=False)

    def current():
        return [journal.done[keys[f][0]] for f in files if keys[f][0] in journal.done]

    def finish(f, graded):
        _feedback_file(out / "feedback", graded.name).write_text(graded.feedback)
        journal.add(keys[f][0], graded)
        write_gradebook(out / "gradebook.csv", questions, current())
        if bar:
            bar.update(graded.status)

    tasks = []
    for f in todo:
        try:
            cells = read_submission(f, name)
        except Invalid as err:
            finish(f, invalid(names[f], f, keys[f][1], questions, str(err)))
            continue
        except OSError as err:
            finish(f, invalid(names[f], f, keys[f][1], questions, f"cannot read: {err}"))
            continue
        tasks.append(task_for(f, cells, calls, timeout))
    graded_now = len(todo)
    try:
        for f, outcome in sandbox.run_many(tasks, jobs):
            finish(f, assess(names[f], f, keys[f][1], questions, calls, outcome, outcome.wall))
    finally:
        journal.close()
    entries = current()
    write_gradebook(out / "gradebook.csv", questions, entries)
    run = Run(out, entries, graded_now, len(files) - len(todo), time.monotonic() - start)
    run.statuses = {s: sum(e["status"] == s for e in entries) for s in STATUSES}
    if summary and entries:
        run.summary = summary_table(questions, entries)
        (out / "summary.txt").write_text(run.summary)
        summary_figure(out / "summary.png", name, questions, entries)
    return run


def cmd_grade(args):
    """The ``grade`` subcommand."""
    try:
        run = grade(args.assignment, args.submissions, args.out, args.jobs, args.timeout)
    except ValueError as err:
        print("error:", err, file=sys.stderr)
        return 2
    print(run.summary, end="")
    print(f"gradebook: {run.out / 'gradebook.csv'} ({run.graded_now} graded now, "
          f"{run.skipped} already in the journal, {run.seconds:.1f} s)")
    return 0


def add_parser(sub):
    """Register ``grade`` on the CLI's subparsers."""
    g = sub.add_parser("grade", help="grade submissions in sandboxes: gradebook, feedback, summary")
    g.add_argument("assignment", help="assignment name (frames, rotations, transforms, arm2r, "
                   "odometry)")
    g.add_argument("submissions", nargs="+", metavar="SUBMISSION",
                   help=".ipynb files, otter export zips, or folders of them")
    g.add_argument("--out", type=Path, default=None,
                   help="output folder (default _build/grades/<assignment>/)")
    g.add_argument("--jobs", type=int, default=None, help="sandboxes at once (default: cores)")
    g.add_argument("--timeout", type=float, default=60.0,
                   help="seconds allowed per submission (default 60)")
    g.set_defaults(func=cmd_grade)
    return g


def grade_samples(names=None, build=ROOT / "_build", jobs=None):
    """Regenerate and grade the bundled samples (:mod:`grader.samples`) of every assignment into
    ``build/grades/<a>/`` (the last step of ``python -m grader build``); returns the number of
    assignments whose samples could not be graded."""
    from . import samples
    from .exercises import ASSIGNMENTS

    failures = 0
    for name in names or ASSIGNMENTS:
        try:
            folder = samples.write(name, build)
        except (OSError, ValueError, KeyError) as err:
            print(f"error: samples of {name}: {err}", file=sys.stderr)
            failures += 1
            continue
        run = grade(name, [folder], build / "grades" / name, jobs=jobs, progress=False)
        totals = ", ".join(f"{Path(e['submission']).stem} {e['total']}/{e['possible']} "
                           f"{e['status']}" for e in run.entries)
        print(f"grade ok: {name}: {totals} -> {run.out / 'gradebook.csv'}")
    return failures
