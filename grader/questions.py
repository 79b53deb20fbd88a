"""The graded questions, one record each: name, kind, points, what it names, what its check checks.

A question is what ``grader.check("<name>")`` runs and what the gradebook has a column for. Its
*kind* is ``"function"`` (the student writes a function; cases call it) or ``"value"`` (the
student assigns one or more variables; cases read them: see :mod:`kinlab.checks`). Everything here
is read from the cases (:func:`grader.exercises.all_cases`), so it cannot drift from what is
graded; :func:`table` renders the instructor's overview that the README carries.

>>> q = questions("arm2r")["ik_solutions"]
>>> q.kind, q.names, q.instant
('value', ('ik_solutions_example', 'ik_solutions'), 'value (example) + form')
>>> "other elbow" in questions("arm2r")["ik_2r"].misconceptions
True
"""

from dataclasses import dataclass

from .exercises import ASSIGNMENTS, PUBLIC, all_cases, groups


@dataclass(frozen=True)
class Question:
    """One graded question of an assignment, as its cases define it."""

    name: str
    assignment: str
    kind: str
    names: tuple
    points: float
    misconceptions: tuple
    instant: str

    @property
    def hidden_points(self):
        """Points of the hidden cases (the autograder's, beyond what ``grader.check`` runs)."""
        return sum(p for _, p, hidden in groups(all_cases(self.assignment)[self.name]) if hidden)


def _instant(cases):
    """What the public cases (``grader.check``) verify: the values, or only the form."""
    public = [c for c in cases if c["group"] == PUBLIC]
    if public[0].get("kind") != "value":
        return "value (public inputs)"
    forms = {c["function"]: c["compare"]["how"] == "form" for c in public}
    if not any(forms.values()):
        return "value"
    return "form" if all(forms.values()) else "value (example) + form"


def questions(assignment):
    """``{name: Question}`` of an assignment, in notebook-grading order."""
    out = {}
    for name, cases in all_cases(assignment).items():
        named = dict.fromkeys(m["name"] for c in cases for m in c["mistakes"])
        out[name] = Question(name=name, assignment=assignment,
                             kind=cases[0].get("kind", "function"),
                             names=tuple(dict.fromkeys(c["function"] for c in cases)),
                             points=sum(float(c["points"]) for c in cases),
                             misconceptions=tuple(named), instant=_instant(cases))
    return out


def _points(x):
    return f"{x:g}"


def table():
    """The instructor's overview as Markdown: per assignment, each question's kind, points,
    the misconceptions its feedback names, and what the instant check verifies.

    >>> print(table().splitlines()[0])
    | assignment | question | kind | points (hidden) | misconceptions named | instant check |
    """
    lines = ["| assignment | question | kind | points (hidden) | misconceptions named | "
             "instant check |", "|---|---|---|---|---|---|"]
    totals = {"function": 0.0, "value": 0.0}
    for assignment in ASSIGNMENTS:
        for q in questions(assignment).values():
            totals[q.kind] += q.points
            what = f"`{q.name}`" if q.names == (q.name,) else \
                f"`{q.name}` ({', '.join(f'`{n}`' for n in q.names)})"
            lines.append(f"| {assignment} | {what} | {q.kind} | {_points(q.points)} "
                         f"({_points(q.hidden_points)}) | {'; '.join(q.misconceptions) or '-'} "
                         f"| {q.instant} |")
    total = sum(totals.values())
    lines += ["", f"Auto-graded points: {_points(total)}, of which {_points(totals['value'])} "
                  f"({100 * totals['value'] / total:.0f} %) for values (numbers, choices, counts)."]
    return "\n".join(lines)
