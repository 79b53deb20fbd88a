"""The question bank at a glance, for instructors: per question its points, the misconceptions
its feedback names and what the instant check verifies (README's questions table).

>>> q = summary("arm2r")["ik_solutions"]
>>> q.kind, q.names, q.instant
('value', ('ik_solutions_practice', 'ik_solutions'), 'practice + form')
>>> "other elbow" in summary("arm2r")["ik_2r"].misconceptions
True
"""

from dataclasses import dataclass

from kinlab.checks import groups

from . import ASSIGNMENTS, all_cases, question
from .question import ASKS


@dataclass(frozen=True)
class Summary:
    """What a question's cases grade: points, the misconceptions named, what the public check
    verifies."""

    name: str
    assignment: str
    kind: str
    names: tuple
    points: float
    misconceptions: tuple
    instant: str
    asks: str = "transcribe"

    @property
    def hidden_points(self):
        """Points of the hidden cases (the autograder's, beyond what ``grader.check`` runs)."""
        return sum(p for _, p, hidden in groups(all_cases(self.assignment)[self.name]) if hidden)


def _instant(cases):
    """What the public cases (``grader.check``) verify: the values, only the form, or the value
    of a practice instance and the form of the graded answers."""
    public = [c for c in cases if not c["hidden"]]
    if public[0].get("kind") != "value":
        return "value (public inputs)"
    forms = {c["function"]: c["compare"]["how"] == "form" for c in public}
    if not any(forms.values()):
        return "value"
    return "form" if all(forms.values()) else "practice + form"


def summary(assignment):
    """``{name: Summary}`` of an assignment's questions, in gradebook order."""
    out = {}
    for name, cases in all_cases(assignment).items():
        named = dict.fromkeys(m["name"] for c in cases for m in c["mistakes"])
        out[name] = Summary(
            name=name,
            assignment=assignment,
            kind=cases[0].get("kind", "function"),
            names=tuple(dict.fromkeys(c["function"] for c in cases)),
            points=sum(float(c["points"]) for c in cases),
            misconceptions=tuple(named),
            instant=_instant(cases),
            asks=question(assignment, name).asks,
        )
    return out


def _points(x):
    return f"{x:g}"


def table():
    """The instructor's overview as Markdown: per assignment, each question's kind, points,
    the misconceptions its feedback names, and what the instant check verifies.

    >>> print(table().splitlines()[0])
    | assignment | question | kind | asks | points (hidden) | misconceptions named | instant check |
    """
    lines = [
        "| assignment | question | kind | asks | points (hidden) | misconceptions named | "
        "instant check |",
        "|---|---|---|---|---|---|---|",
    ]
    totals = {"function": 0.0, "value": 0.0}
    asked = dict.fromkeys(ASKS, 0.0)
    for assignment in ASSIGNMENTS:
        for q in summary(assignment).values():
            totals[q.kind] += q.points
            asked[q.asks] += q.points
            what = (
                f"`{q.name}`"
                if q.names == (q.name,)
                else f"`{q.name}` ({', '.join(f'`{n}`' for n in q.names)})"
            )
            lines.append(
                f"| {assignment} | {what} | {q.kind} | {q.asks} | {_points(q.points)} "
                f"({_points(q.hidden_points)}) | {'; '.join(q.misconceptions) or '-'} "
                f"| {q.instant} |"
            )
    total = sum(totals.values())
    lines += [
        "",
        f"Auto-graded points: {_points(total)}, of which {_points(totals['value'])} "
        f"({100 * totals['value'] / total:.0f} %) for values (numbers, choices, counts). "
        "By what they ask: "
        + ", ".join(f"{kind} {_points(p)} ({100 * p / total:.0f} %)" for kind, p in asked.items())
        + ".",
    ]
    return "\n".join(lines)
