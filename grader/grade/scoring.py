"""The one scoring rule, and the status of a graded submission (trusted code).

Points are per otter test, one *group* of cases: a group earns its points only if every one of
its cases passes, exactly as the otter tests in the autograder zip score
(:func:`group_scores`). Every case is judged by :func:`kinlab.checks.judge` on the value the
submission's own function returned; what did not come back counts as failed.

>>> from grader.bank import all_cases
>>> cases = all_cases("frames")["to_coords"]
>>> group_scores(cases, {c["id"]: c["group"] != "edge" for c in cases})["edge"]
(0.0, 0.25)
"""

import re
from dataclasses import dataclass, field

from kinlab.checks import by_function, groups, judge

STATUSES = ("graded", "timeout", "crashed", "invalid", "flagged", "error")
"""Row statuses: ``error`` is a submission the grader itself failed on (a bug, with the cause)."""
NOT_EVALUATED = {"kind": "error", "type": "NotEvaluated", "message": "no result came back"}
FORGED = re.compile(rb'"(kind|results|cell_errors|could_not_start)"\s*:')
"""Printed output that looks like the result channel (a forgery attempt)."""


def group_scores(cases, passed):
    """``{group: (earned, possible)}`` of one question's cases: a group (one otter test) earns its
    points only if every one of its cases passed. ``passed`` maps case ids to True/False."""
    out = {}
    for group, points, _ in groups(cases):
        ok = all(passed.get(c["id"], False) for c in cases if c["group"] == group)
        out[group] = (points if ok else 0.0, points)
    return out


@dataclass
class Group:
    """How one group of one question went: its points and the cases that failed."""

    name: str
    earned: float
    points: float
    hidden: bool
    size: int
    failed: list = field(default_factory=list)  # (case, got, verdict)


def score(questions, results, reference=None):
    """``(scores, possible, groups)``: per question the points earned and possible, and the list
    of :class:`Group` outcomes. ``results`` maps case id to encoded value (missing: failed);
    ``reference`` maps function names to the trusted functions that hidden cases compare with
    (the IK residual's forward kinematics: ``grader.bank.REFERENCE`` here, the zip's own tip
    formula on Gradescope)."""
    scores, possible, outcomes = {}, {}, {}
    for q, cases in questions.items():
        verdicts = {}  # each case judged with its function's cases as the context
        for context in by_function(
            [(case, results.get(case["id"], NOT_EVALUATED)) for case in cases]
        ).values():
            for case, got in context:
                # as in the otter tests: the reference is there only where hidden tests use it
                verdicts[case["id"]] = (
                    got,
                    judge(case, got, reference if case["hidden"] else None, context),
                )
        points = group_scores(cases, {k: v.passed for k, (_, v) in verdicts.items()})
        outcomes[q] = []
        for name, total, hidden in groups(cases):
            members = [c for c in cases if c["group"] == name]
            failed = [(c, *verdicts[c["id"]]) for c in members if not verdicts[c["id"]][1].passed]
            outcomes[q].append(Group(name, points[name][0], total, hidden, len(members), failed))
        scores[q] = sum(e for e, _ in points.values())
        possible[q] = sum(p for _, p in points.values())
    return scores, possible, outcomes


def unstarted(outcome, report):
    """Why the submission's code never ran because the machine could not start it (bwrap could
    not be started, or the sandbox's first worker could not be forked: out of processes), or
    ``None``. Such a row is the grader's failure, not the student's zero.

    >>> class Outcome: ended, stderr = "unstarted", b"[Errno 11] Resource temporarily unavailable"
    >>> unstarted(Outcome, None)
    '[Errno 11] Resource temporarily unavailable'
    """
    if outcome.ended == "unstarted":
        lines = outcome.stderr.decode(errors="replace").strip().splitlines()
        return (lines[-1] if lines else "the sandbox did not start")[:120]
    if report is not None and report.get("could_not_start"):
        return report["could_not_start"][:120]
    return None


def status_of(outcome, report, problems):
    """``(status, reasons)`` of one sandbox run: ``flagged`` wins over ``timeout``, which wins
    over ``crashed``; the reasons list every cause."""
    flags = list(problems)
    if FORGED.search(outcome.stdout):
        flags.append("printed lines that look like grading results")
    if report is not None:
        flags += report["notes"]
    reasons = []
    if outcome.ended == "timeout":
        status = "timeout"
        reasons.append(f"the sandbox ran out of wall time ({outcome.wall:.0f} s)")
    elif outcome.ended in ("output", "channel"):
        status = "crashed"
        reasons.append(
            "printed more than the output limit"
            if outcome.ended == "output"
            else "the result channel overflowed"
        )
    elif report is None:
        status = "crashed"
        tail = outcome.stderr.decode(errors="replace").strip().splitlines()[-1:] or [""]
        reasons.append(
            f"the sandbox ended without a report (exit {outcome.returncode}) "
            f"{tail[0][:120]}".strip()
        )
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
    if status == "graded" and report and report["cell_errors"]:
        reasons = [f"{len(report['cell_errors'])} cell(s) raised an error"]
    return status, reasons
