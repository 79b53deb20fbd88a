"""Written answers for hand grading, and hand scores merged into ``gradebook.csv``.

The written questions of an exercise (``manual: true`` in its master, e.g. the degrees of freedom
of a human arm) are graded by a person. For the batch grader's output folder of an assignment:

- :func:`collect` writes ``written.html`` (every submission's answer, question by question, every
  character shown: controls and bidi marks as escapes (:func:`~grader.grade.reports.visible`), a
  submission's HTML or script never runs in the grader's browser; the page ends with the exact
  ``python -m grader hand-scores ASSIGNMENT FOLDER`` command) and ``hand_scores.csv``
  (``submission,<written questions>``, blank cells to fill in; a file that exists keeps its
  scores and only gains rows for new submissions);
- :func:`merge` adds the filled-in scores to ``gradebook.csv``
  (``submission,<questions>...,total,possible,status,detail``): one column per written question
  before ``total``, with ``total`` and ``possible`` updated; merging again replaces them.

``hand_scores.csv`` is read as a spreadsheet saves it (:func:`read_scores`): UTF-8 with or
without a BOM, or UTF-16 with a BOM (Excel's "Unicode text"); LF or CRLF line ends; ``,``, ``;``
or a tab between cells (the one after which the header's first cell is ``submission``); a score
may have a decimal comma (``1,5``) where the separator is not ``,``. A file that cannot be read
so, a row with more cells than the header, a row without a name and a submission listed twice
are refused with the file and the line.

:func:`collect` never writes ``hand_scores.csv`` without its names: a file that cannot be read is
left as it is (``ValueError``; ``written.html`` is still written); a file with no new submission
or question is not touched; otherwise it is written again in the format it was found in
(encoding, BOM, separator, line ends) with every row and cell as typed, new rows at the end. A
new file is ``,``-separated UTF-8 with LF line ends.

A score is a plain decimal number of ASCII digits (``2``, ``0.5``, ``1,5`` where a decimal comma
is allowed; no sign, exponent, ``_``, ``nan``, ``inf``) in ``0..points``. It goes into the
gradebook as typed (a decimal comma as a point); ``total`` and ``possible`` are exact decimal
sums (:class:`decimal.Decimal`).

``python -m grader grade`` calls :func:`collect`; ``python -m grader hand-scores ASSIGNMENT DIR``
merges.

>>> import csv, io, tempfile
>>> folder = Path(tempfile.mkdtemp())
>>> _ = (folder / "gradebook.csv").write_text(
...     "submission,fk_2r,total,possible,status,detail\\nann.ipynb,12,12,12,ok,\\n")
>>> _ = (folder / "hand_scores.csv").write_text("submission,dof\\nann.ipynb,1.5\\n")
>>> merge(folder / "gradebook.csv", folder / "hand_scores.csv", {"dof": 2})
[]
>>> print((folder / "gradebook.csv").read_text(), end="")
submission,fk_2r,dof,total,possible,status,detail
ann.ipynb,12,1.5,13.5,14,ok,

Saved by a German Excel (BOM, ``;``, decimal comma, CRLF):

>>> _ = (folder / "hand_scores.csv").write_bytes(
...     "\\ufeffsubmission;dof\\r\\nann.ipynb;0,25\\r\\n".encode("utf-8"))
>>> merge(folder / "gradebook.csv", folder / "hand_scores.csv", {"dof": 2})
[]
>>> print((folder / "gradebook.csv").read_text(), end="")
submission,fk_2r,dof,total,possible,status,detail
ann.ipynb,12,0.25,12.25,14,ok,
"""

import codecs
import csv
import html
import io
import re
import shlex
from dataclasses import dataclass
from decimal import Decimal, InvalidOperation
from pathlib import Path

from ..exercises.assign import read_master, written_questions
from kinlab.checks import counted

from .reports import csv_cell, visible
from .submissions import Invalid, load_submission, written_answers

HTML = "written.html"
SCORES = "hand_scores.csv"
SEPARATORS = (",", ";", "\t")
"""The separators of a hand-scores file, tried in this order on its header."""

_BOMS = (
    (codecs.BOM_UTF8, "utf-8"),
    (codecs.BOM_UTF16_LE, "utf-16-le"),
    (codecs.BOM_UTF16_BE, "utf-16-be"),
)
_PLAIN = re.compile(r"[0-9]+(?:\.[0-9]+)?")
_PLAIN_COMMA = re.compile(r"[0-9]+(?:[.,][0-9]+)?")


def points(name):
    """``{question: points}`` of the written questions of assignment ``name``.

    >>> points("odometry")
    {'nonholonomic': 2}
    """
    return {w["name"]: w["points"] for w in written_questions(read_master(name))}


def answers_of(nb, questions):
    """``{question: answer}`` of a submission's parsed notebook ``nb`` for the written
    ``questions``, or the text saying why they cannot be read (what the page shows instead).

    >>> answers_of({"cells": []}, ["dof"])[:58]
    '(the written answers could not be read: the notebook has 0'
    """
    try:
        return written_answers(nb, list(questions))
    except (ValueError, KeyError, AttributeError, TypeError, RecursionError) as err:
        return unreadable(str(err)[:200])


def unreadable(reason):
    """What the page shows for a submission whose written answers cannot be read."""
    return f"(the written answers could not be read: {reason})"


def read_answers(path, name, questions):
    """``{question: answer}`` of one submission file (a notebook or otter export zip), read as
    the batch grader reads it (:func:`grader.grade.submissions.load_submission`: the same
    refusals and caps), or the text saying why they cannot be read."""
    try:
        return answers_of(load_submission(path, name), questions)
    except Invalid as err:
        return unreadable(err)


# --------------------------------------------------------------------------- written.html


def _shown(text):
    """``text`` for the page: every character visible, nothing markup.

    >>> _shown("<b>\\x1b[31m\\u202e</b>\\nok")
    '&lt;b&gt;\\\\x1b[31m\\\\u202e&lt;/b&gt;\\nok'
    """
    return html.escape(visible(text, newlines=True))


def hand_scores_command(name, out):
    """The command that merges the hand scores of ``out``, to run as written.

    >>> hand_scores_command("odometry", "/tmp/my grades")
    "python -m grader hand-scores odometry '/tmp/my grades'"
    """
    return f"python -m grader hand-scores {shlex.quote(name)} {shlex.quote(str(out))}"


def _page(name, questions, answers, out):
    command = hand_scores_command(name, Path(out).resolve())
    parts = [
        f"<!doctype html><meta charset='utf-8'><title>{_shown(name)}: written answers</title>",
        "<style>body{font:15px/1.5 sans-serif;max-width:60em;margin:2em auto}"
        "pre{white-space:pre-wrap;background:#f4f4f4;padding:.6em;border-left:4px solid #888}"
        "</style>",
        f"<h1>{_shown(name)}: written answers</h1>",
        f"<p>{counted(len(answers), 'submission')}. Enter the scores in <code>{SCORES}</code>, then run "
        f"<code class='command'>{html.escape(command)}</code></p>",
    ]
    for q, most in questions.items():
        parts.append(f"<h2>{_shown(q)} ({counted(most, 'point')})</h2>")
        for sub, got in answers.items():
            text = got if isinstance(got, str) else got.get(q) or "(no answer)"
            parts.append(f"<h3>{_shown(sub)}</h3><pre>{_shown(text)}</pre>")
    return "\n".join(parts) + "\n"


def collect(name, answers, out):
    """Write ``out/written.html`` and ``out/hand_scores.csv`` for the written ``answers`` of the
    submissions (``{gradebook name: {question: answer}``, or the text of why they could not be
    read: see :func:`answers_of`); returns the HTML path (``None``: no written questions).
    Raises ``ValueError`` naming the file and the reason, and leaves it as it is, if an existing
    ``hand_scores.csv`` cannot be read."""
    questions = points(name)
    if not questions:
        return None
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    answers = {
        sub: got if got is not None else unreadable("they were not read")
        for sub, got in answers.items()
    }
    page = _page(name, questions, answers, out)
    (out / HTML).write_text(page, encoding="utf-8")
    # names as the gradebook writes them (a leading = + - @ quoted), so that merge finds them
    _add_rows(out / SCORES, questions, [csv_cell(s) for s in answers])
    return out / HTML


# --------------------------------------------------------------------------- hand_scores.csv


@dataclass
class Table:
    """A hand-scores file: its header, its rows ``(line, {column: text})`` and the format it was
    saved in (written again in the same format by :func:`_write_scores`)."""

    fields: list
    rows: list
    sep: str = ","
    encoding: str = "utf-8"
    bom: bool = False
    newline: str = "\n"


def _decode(data, path):
    """``(text, encoding, bom)`` of the bytes of ``path``: UTF-8 (with a BOM or not) or UTF-16
    with a BOM; raises ``ValueError`` naming the line of the first character that is neither.

    >>> _decode("submission\\n".encode("utf-8-sig"), "h.csv")
    ('submission\\n', 'utf-8', True)
    >>> _decode("\\ufeffsubmission\\n".encode("utf-16-le"), "h.csv")
    ('submission\\n', 'utf-16-le', True)
    >>> _decode(b"submission\\nb\\xf6b,1\\n", "h.csv")
    Traceback (most recent call last):
    ValueError: h.csv, line 2: not UTF-8 (byte 0xf6): save it as "CSV UTF-8"
    """
    bom, encoding = next(((b, e) for b, e in _BOMS if data.startswith(b)), (b"", "utf-8"))
    body = data[len(bom) :]
    try:
        return body.decode(encoding), encoding, bool(bom)
    except UnicodeDecodeError as err:
        line = body[: err.start].decode(encoding, "replace").count("\n") + 1
        what = "UTF-8" if encoding == "utf-8" else "UTF-16"
        raise ValueError(
            f"{path}, line {line}: not {what} (byte 0x{body[err.start]:02x}): "
            'save it as "CSV UTF-8"'
        ) from None


def _separator(text):
    """The separator after which the first cell of the header is ``submission`` (``None``: not
    a hand-scores header).

    >>> _separator("submission;dof\\r\\n"), _separator("submission,dof\\n"), _separator("a,dof")
    (';', ',', None)
    """
    first = re.split(r"\r\n|\r|\n", text, maxsplit=1)[0]
    for sep in SEPARATORS:
        try:
            if next(csv.reader([first], delimiter=sep), [])[:1] == ["submission"]:
                return sep
        except csv.Error:
            continue
    return None


def _lines(reader):
    """``(first line, cells)`` of every record of ``reader`` after the header."""
    while True:
        start = reader.line_num + 1
        try:
            cells = next(reader)
        except StopIteration:
            return
        yield start, cells


def _header(cells, path):
    fields = list(cells)
    while fields and not fields[-1].strip():  # empty columns at the end of a spreadsheet row
        fields.pop()
    twice = sorted({f for f in fields if fields.count(f) > 1})
    if twice:
        raise ValueError(f"{path}, line 1: column(s) {', '.join(map(visible, twice))} twice")
    return fields


def _row(fields, cells, path, line):
    """``{column: text}`` of one record (missing cells blank; ``None``: a blank line)."""
    if not any(c.strip() for c in cells):
        return None
    if any(c.strip() for c in cells[len(fields) :]):
        raise ValueError(f"{path}, line {line}: more cells than the header has columns")
    row = dict(zip(fields, cells))
    if not row["submission"].strip():
        raise ValueError(f"{path}, line {line}: scores without a submission name")
    return row


def read_scores(path):
    """The :class:`Table` of hand-scores file ``path``, read as a spreadsheet saves it (see the
    module docstring); raises ``ValueError`` naming the file and the line at fault.

    >>> import tempfile
    >>> p = Path(tempfile.mkdtemp()) / "h.csv"
    >>> _ = p.write_bytes(b"submission;dof\\r\\nann.ipynb;1,5\\r\\n\\r\\nbob.ipynb;\\r\\n")
    >>> t = read_scores(p)
    >>> t.fields, t.rows, t.sep, t.newline
    (['submission', 'dof'], [(2, {'submission': 'ann.ipynb', 'dof': '1,5'}), \
(4, {'submission': 'bob.ipynb', 'dof': ''})], ';', '\\r\\n')
    >>> _ = p.write_bytes(b"submission,dof\\nann.ipynb,1\\nann.ipynb,2\\n")
    >>> read_scores(p)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ValueError: ...h.csv: ann.ipynb is on line 2 and on line 3
    """
    try:
        data = Path(path).read_bytes()
    except OSError as err:
        raise ValueError(f"{path}: cannot be read: {err.strerror or err}") from None
    text, encoding, bom = _decode(data, path)
    sep = _separator(text)
    if sep is None:
        raise ValueError(
            f"{path}, line 1: the header must start with 'submission' "
            "(then the questions, separated by ',' or ';')"
        )
    newline = "\r\n" if re.match(r"[^\r\n]*\r\n", text) else "\n"
    reader = csv.reader(io.StringIO(text, newline=""), delimiter=sep, strict=True)
    rows, seen = [], {}
    try:
        fields = _header(next(reader), path)
        for line, cells in _lines(reader):
            row = _row(fields, cells, path, line)
            if row is None:
                continue
            name = row["submission"]
            if name in seen:
                raise ValueError(
                    f"{path}: {visible(name)} is on line {seen[name]} and on line {line}"
                )
            seen[name] = line
            rows.append((line, row))
    except csv.Error as err:
        raise ValueError(f"{path}, line {reader.line_num}: {visible(str(err))}") from None
    return Table(fields, rows, sep, encoding, bom, newline)


def _write_scores(path, table):
    """Write ``table`` to ``path`` (atomically) in the format it was read in."""
    buf = io.StringIO()
    w = csv.writer(buf, delimiter=table.sep, lineterminator=table.newline)
    w.writerow(table.fields)
    w.writerows([row.get(f) or "" for f in table.fields] for _, row in table.rows)
    data = (("\ufeff" if table.bom else "") + buf.getvalue()).encode(table.encoding)
    tmp = Path(path).with_suffix(".tmp")
    tmp.write_bytes(data)
    tmp.replace(path)


def _add_rows(path, questions, names):
    """Give hand-scores file ``path`` a column per question and a row per name it lacks; the
    file is not touched if it lacks none, or cannot be read (``ValueError``)."""
    exists = path.exists() or path.is_symlink()
    table = read_scores(path) if exists else Table(["submission"], [])
    fields = table.fields + [q for q in questions if q not in table.fields]
    known = {row["submission"] for _, row in table.rows}
    new = [n for n in dict.fromkeys(names) if n not in known]
    if exists and fields == table.fields and not new:
        return
    table.fields = fields
    table.rows += [(None, {"submission": n}) for n in new]
    _write_scores(path, table)


# --------------------------------------------------------------------------- merge


def _text(value):
    """A decimal as the gradebook writes it: exact, no exponent, no trailing zeros.

    >>> _text(Decimal("0.1") + Decimal("0.2")), _text(Decimal("30.0")), _text(Decimal("1E+1"))
    ('0.3', '30', '10')
    """
    return format(value.normalize(), "f") if value else "0"


def _decimal(text, where):
    """The gradebook number ``text`` as a :class:`~decimal.Decimal`."""
    try:
        value = Decimal(str(text).strip())
    except InvalidOperation:
        value = None
    if value is None or not value.is_finite():
        raise ValueError(f"{where}: '{visible(str(text))}' is not a number")
    return value


def _score(text, most, comma, where):
    """The gradebook text of hand score ``text`` (a decimal comma allowed where ``comma``) of a
    question worth ``most`` points; raises ``ValueError`` starting with ``where``.

    >>> _score("1.23456789", 2, False, "h.csv, line 2"), _score("1,5", 2, True, "h.csv, line 2")
    ('1.23456789', '1.5')
    >>> _score("1e0", 2, False, "h.csv, line 2: submission ann.ipynb, question dof")
    Traceback (most recent call last):
    ValueError: h.csv, line 2: submission ann.ipynb, question dof: '1e0' is not a number in plain \
decimals (ASCII digits and at most one decimal point, no sign or exponent: 1.5)
    """
    if not (_PLAIN_COMMA if comma else _PLAIN).fullmatch(text):
        raise ValueError(
            f"{where}: '{visible(text)}' is not a number in plain decimals (ASCII "
            "digits and at most one decimal point, no sign or exponent: 1.5)"
        )
    value = text.replace(",", ".")
    if Decimal(value) > Decimal(str(most)):
        raise ValueError(f"{where}: '{visible(text)}' is outside 0..{most}")
    return value


def _read_gradebook(path):
    """``(rows, fields)`` of a gradebook as the grader wrote it, or as a spreadsheet saved it
    again (a BOM, ``;`` with decimal commas, CRLF: read as :func:`read_scores` reads a file);
    the numbers with a decimal point. :func:`merge` writes it back in the grader's format."""
    table = read_scores(path)
    if "total" not in table.fields or "possible" not in table.fields:
        raise ValueError(f"{path}: not a gradebook (no total and possible columns)")
    rows = [row for _, row in table.rows]
    if table.sep != ",":  # a decimal comma, where the spreadsheet wrote one
        for row in rows:
            for key, cell in row.items():
                if key != "submission" and _PLAIN_COMMA.fullmatch(cell or ""):
                    row[key] = cell.replace(",", ".")
    return rows, table.fields


def _by_name(table, names, path):
    """``{submission: (line, row)}`` of ``table``; raises ``ValueError`` for a submission that
    is not one of ``names`` (the gradebook's)."""
    unknown = [
        (line, row["submission"]) for line, row in table.rows if row["submission"] not in names
    ]
    if unknown:
        raise ValueError(
            f"{path}: not in the gradebook: "
            + ", ".join(f"{visible(n)} (line {line})" for line, n in unknown[:10])
            + (f" and {len(unknown) - 10} more" if len(unknown) > 10 else "")
        )
    return {row["submission"]: (line, row) for line, row in table.rows}


def merge(gradebook, hand_scores, questions):
    """Add the hand scores of ``questions`` (``{question: points}``) to ``gradebook`` in place;
    returns the ``(submission, question)`` pairs not graded yet (blank: counted as 0). Raises
    ``ValueError`` (and changes nothing) for a hand-scores file that cannot be read, a score
    that is not a plain decimal number in ``0..points`` or a submission that is not in the
    gradebook."""
    rows, fields = _read_gradebook(gradebook)
    table = read_scores(hand_scores)
    hand = _by_name(table, {r["submission"] for r in rows}, hand_scores)
    ungraded = []
    for row in rows:
        line, scores = hand.get(row["submission"], (None, {}))
        book = f"{gradebook}: {visible(row['submission'])}"
        total, possible = _decimal(row["total"], book), _decimal(row["possible"], book)
        for q, most in questions.items():
            if q in fields:  # merged before: take the old score out first
                total -= _decimal(row[q] or "0", book)
                possible -= Decimal(str(most))
            text = (scores.get(q) or "").strip(" \t")
            where = (
                f"{hand_scores}, line {line}: submission {visible(row['submission'])}, "
                f"question {visible(q)}"
            )
            row[q] = _score(text, most, table.sep != ",", where) if text else ""
            if not text:
                ungraded.append((row["submission"], q))
            total, possible = total + Decimal(row[q] or "0"), possible + Decimal(str(most))
        row["total"], row["possible"] = _text(total), _text(possible)
    at = fields.index("total")
    fields = [f for f in fields[:at] if f not in questions] + list(questions) + fields[at:]
    _write(gradebook, fields, rows)
    return ungraded


def _write(path, fields, rows):
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=fields, extrasaction="ignore", lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
    tmp = Path(path).with_suffix(".tmp")
    tmp.write_text(buf.getvalue(), encoding="utf-8")
    tmp.replace(path)
