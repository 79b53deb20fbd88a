"""What crosses the sandbox boundary: the job that goes in (inputs only) and the report that
comes out, checked strictly (:mod:`kinlab.schema`) before anything trusted reads it.

The job and the report are described in :mod:`grader.grade.runner`, the program at the other end. The
report is untrusted: everything in it is checked (one JSON line; results only for the cases
asked, each a valid encoded value; cell errors keyed by cell numbers in ASCII digits; texts of
bounded length and valid Unicode). What fails a check is left out and becomes a *problem*, a
reason to flag the submission.

>>> report, problems = parse_report(b'{"results": {"rotz-1": {"kind": "none"}}}\\n',
...                                  [{"id": "rotz-1"}])
>>> report["results"], problems
({'rotz-1': {'kind': 'none'}}, [])
>>> parse_report(b'{"results": {}, "cell_errors": {"\\xc2\\xb2": "x"}}', [])[1]
['cell errors are not keyed by cell numbers']
"""

import json
import re
from pathlib import Path
from typing import NotRequired, TypedDict

from kinlab.schema import MAX_MESSAGE, Malformed, check_text, text, validate

from .limits import Limits

RUNNER = Path(__file__).resolve().with_name("runner.py")
"""The program that runs inside the sandbox."""
KINLAB = Path(__file__).resolve().parents[2] / "book" / "kinlab"
"""The student-side package the runner imports inside the sandbox (``kinlab.checks``)."""
_CELL = re.compile(r"[0-9]{1,6}")


def calls_of(questions):
    """The inputs of every case, and nothing else (no expected values, no mistakes); a value
    question's case also says ``"kind": "value"`` (its variable is encoded, not called). Every
    public case comes before every hidden one (``"hidden": true``), so a function cannot keep a
    hidden case's inputs and show them in the message of a public case called later."""
    calls = [
        {
            k: case[k]
            for k in ("id", "function", "args", "kwargs", "kind", "hidden")
            if case.get(k) is not None
        }
        for cases in questions.values()
        for case in cases
    ]
    return sorted(calls, key=lambda call: bool(call.get("hidden")))


def job_for(cells, calls, limits, uid, paths, allowed):
    """The job the runner reads (:mod:`grader.grade.runner`): the cells, the calls, and the
    runner's share of ``limits`` (a :class:`~grader.grade.limits.Limits`: the time each step may
    take...); the worker runs as ``uid``, with ``paths`` first on ``sys.path``, and may open
    files under ``allowed`` without a note.

    >>> job_for(["x = 1"], [], Limits.grading(60), 1234567, [], [])["call_timeout"]
    5.0
    """
    return {
        "uid": uid,
        "paths": list(paths),
        "allowed": list(allowed),
        "cells": cells,
        "calls": calls,
        **limits.job(),
    }


def task_for(key, cells, calls, limits):
    """The sandbox task that runs ``cells`` and evaluates ``calls`` within ``limits``.

    The runner and kinlab are mounted from copies staged once per process in a temporary folder
    (:func:`grader.grade.sandbox.staged_sources`; kinlab's ``.py`` files only, compiled for
    ``/opt/grader/lib/kinlab``), never from the checkout: its ``__pycache__`` names the
    checkout's path, and so would the sandbox's ``/proc/self/mountinfo``, which shows where each
    mount comes from."""
    from . import sandbox  # here: this module also grades on Gradescope, where there is none

    inside = sandbox.python_paths_inside()
    job = job_for(
        cells,
        calls,
        limits,
        sandbox.sandbox_uid(),
        ["/opt/grader/lib"] + inside[1:],
        inside + ["/opt/grader"],
    )
    job["pid_namespace"] = True  # bwrap --unshare-pid: the runner may kill every process it sees
    argv = [sandbox.python_path(), "-I", "-S", "/opt/grader/runner.py", sandbox.CHANNEL]
    runner = sandbox.staged_sources(str(RUNNER), "/opt/grader/runner.py")
    kinlab = sandbox.staged_sources(str(KINLAB), "/opt/grader/lib/kinlab")
    binds = ((runner, "/opt/grader/runner.py"), (kinlab, "/opt/grader/lib/kinlab"))
    return sandbox.Task(key, argv, json.dumps(job).encode(), binds, limits)


class Report(TypedDict):
    """A sandbox's report once checked (:func:`parse_report`): only what passed the checks."""

    results: dict[str, dict]
    """Case id -> the encoded value the submission's function returned (ids of the calls only)."""
    cell_errors: dict[str, str]
    """Cell number (ASCII digits) -> the error text of a cell that raised."""
    timeouts: list[str]
    crashes: list[str]
    notes: list[str]
    """What the runner saw the submission do to itself (patched modules, reads...): flags."""
    could_not_start: NotRequired[str]


def _reject_constant(name):
    raise Malformed(f"{name} is not plain JSON")


def _texts(value, what, problems, limit):
    """The list of short texts ``value``; what is not one is left out and noted in ``problems``."""
    if type(value) is not list:
        problems.append(f"the report's {what} are not a list of texts")
        return []
    out = []
    for item in value[:limit]:
        try:
            out.append(check_text(item, MAX_MESSAGE, f"one of the report's {what}"))
        except Malformed as err:
            problems.append(str(err))
    return out


def parse_report(channel, calls, limits=None) -> tuple[Report | None, list[str]]:
    """The sandbox's report, checked strictly, within ``limits`` (default: :class:`~grader.grade.
    limits.Limits`'s); returns ``(report, problems)``.

    ``report`` has ``results`` (id -> validated encoded value; only ids of ``calls``), and
    ``cell_errors`` (cell number -> text), ``timeouts``, ``crashes``, ``notes``; ``None`` if
    nothing readable came back. ``problems`` lists what was wrong (each one a reason to flag).
    """
    limits = limits or Limits()
    problems: list[str] = []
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
    except (ValueError, RecursionError) as err:  # Malformed is a ValueError
        return None, problems + [f"the report could not be read ({text(err, 80)})"]
    errors = raw.get("cell_errors", {})
    cell_errors = {}
    if type(errors) is not dict:
        problems.append("the report's cell errors are not a mapping")
    elif not all(type(k) is str and _CELL.fullmatch(k) for k in errors):
        problems.append("cell errors are not keyed by cell numbers")
    else:
        for k, v in list(errors.items())[: limits.cell_errors]:
            try:
                cell_errors[k] = check_text(v, MAX_MESSAGE + 100, "a cell error")
            except Malformed as err:
                problems.append(str(err))
    report = Report(
        cell_errors=cell_errors,
        results={},
        timeouts=_texts(raw.get("timeouts", []), "timeouts", problems, limits.notes),
        crashes=_texts(raw.get("crashes", []), "crashes", problems, limits.notes),
        notes=_texts(raw.get("notes", []), "notes", problems, limits.notes),
    )
    if raw.get("could_not_start") is not None:
        try:
            report["could_not_start"] = check_text(raw["could_not_start"], 200, "a start failure")
        except Malformed as err:
            problems.append(str(err))
    wanted = {c["id"] for c in calls}
    unknown = [k for k in results if k not in wanted]
    if unknown:
        problems.append(f"the report has results for cases never asked ({text(unknown[0], 30)}...)")
    for key in sorted(wanted & set(results)):
        try:
            report["results"][key] = validate(results[key])
        except (Malformed, RecursionError) as err:
            problems.append(f"the result of {key} is not plain data ({text(err, 120)})")
    return report, problems
