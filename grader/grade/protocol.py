"""What crosses the sandbox boundary: the job that goes in (inputs only) and the report that
comes out, checked strictly (:mod:`kinlab.schema`) before anything trusted reads it.

The job and the report are described in :mod:`grader.runner`, the program at the other end. The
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

from kinlab.schema import MAX_MESSAGE, Malformed, check_text, text, validate

from .. import sandbox
from ..exercises import ROOT

RUNNER = Path(__file__).resolve().parent.parent / "runner.py"
"""The program that runs inside the sandbox."""
KINLAB = ROOT / "book" / "kinlab"
"""The student-side package the runner imports inside the sandbox (``kinlab.checks``)."""
MAX_CELL_ERRORS = 500
MAX_NOTES = 50
_CELL = re.compile(r"[0-9]{1,6}")


def calls_of(questions):
    """The inputs of every case, and nothing else (no expected values, no mistakes); a value
    question's case also says ``"kind": "value"`` (its variable is encoded, not called)."""
    return [{k: case[k] for k in ("id", "function", "args", "kwargs", "kind") if k in case}
            for cases in questions.values() for case in cases]


def task_for(key, cells, calls, timeout):
    """The sandbox task that runs ``cells`` and evaluates ``calls`` within ``timeout`` seconds."""
    inside = sandbox.python_paths_inside()
    job = {"uid": sandbox.sandbox_uid(), "paths": ["/opt/grader/lib"] + inside[1:],
           "allowed": inside + ["/opt/grader"], "cells": cells, "calls": calls,
           "cell_timeout": min(20.0, timeout / 2), "call_timeout": min(5.0, timeout / 4),
           "budget": max(0.5, timeout * 0.9 - 0.5), "output": 1 << 20}
    limits = sandbox.Limits(wall=timeout, cpu=int(timeout) + 2, output=2 << 20)
    argv = [sandbox.python_path(), "-I", "-S", "/opt/grader/runner.py", sandbox.CHANNEL]
    binds = ((str(RUNNER), "/opt/grader/runner.py"), (str(KINLAB), "/opt/grader/lib/kinlab"))
    return sandbox.Task(key, argv, json.dumps(job).encode(), binds, limits)


def _reject_constant(name):
    raise Malformed(f"{name} is not plain JSON")


def _texts(value, what, problems, limit=MAX_NOTES):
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


def parse_report(channel, calls):
    """The sandbox's report, checked strictly; returns ``(report, problems)``.

    ``report`` has ``results`` (id -> validated encoded value; only ids of ``calls``), and
    ``cell_errors`` (cell number -> text), ``timeouts``, ``crashes``, ``notes``; ``None`` if
    nothing readable came back. ``problems`` lists what was wrong (each one a reason to flag).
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
    except (ValueError, RecursionError) as err:  # Malformed is a ValueError
        return None, problems + [f"the report could not be read ({text(err, 80)})"]
    errors = raw.get("cell_errors", {})
    cell_errors = {}
    if type(errors) is not dict:
        problems.append("the report's cell errors are not a mapping")
    elif not all(type(k) is str and _CELL.fullmatch(k) for k in errors):
        problems.append("cell errors are not keyed by cell numbers")
    else:
        for k, v in list(errors.items())[:MAX_CELL_ERRORS]:
            try:
                cell_errors[k] = check_text(v, MAX_MESSAGE + 100, "a cell error")
            except Malformed as err:
                problems.append(str(err))
    report = {"cell_errors": cell_errors, "results": {},
              **{k: _texts(raw.get(k, []), k, problems) for k in ("timeouts", "crashes", "notes")}}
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
