"""What Gradescope runs in each autograder zip (shipped as its ``run_otter.py``; stdlib only).

Gradescope's ``run_autograder`` calls ``python /autograder/source/run_otter.py``. This program
runs otter's own grading (``otter.run.run_autograder.main``) and then, in
``results/results.json``:

- makes every question's entry (score and text) ``"visible"``: otter 7.0.0 can only give them
  ``"hidden"`` or, with ``show_hidden: true``, ``"after_published"``
  (``GradingResults.to_gradescope_dict``), so a student would learn which function lost points
  only after the instructor publishes. The text is otter's summary of the question's tests, in
  which a hidden case names the function and the likely mistake but never shows its inputs
  (:mod:`kinlab.checks` writes hidden-case messages that way);
- adds one entry per written question (listed in ``written.json`` next to this file) holding the
  student's answer, for whoever grades it by hand (a manually graded question on Gradescope).

``python run_otter.py ROOT`` grades in ``ROOT`` (laid out like ``/autograder``) instead:
:mod:`grader.gradescope` uses that to try a zip locally.

>>> nb = {"cells": [{"cell_type": "markdown", "source": "<!-- BEGIN QUESTION -->\\n\\n## DoF"},
...                 {"cell_type": "markdown", "source": "Two: q1 and q2."},
...                 {"cell_type": "markdown", "source": "<!-- END QUESTION -->\\n\\n## FK"}]}
>>> written_answers(nb, ["dof"])
{'dof': 'Two: q1 and q2.'}
"""

import json
import sys
from pathlib import Path

WRITTEN = "written.json"
"""The written questions of the assignment, ``[{"name": ..., "points": ...}, ...]``."""

PLACEHOLDER = "_Type your answer here, replacing this text._"
"""What otter puts in a written answer cell of the student notebook."""

MAX_ANSWER = 20_000
"""Characters of one written answer kept in results.json (the rest is cut, and says so)."""


def _text(cell):
    source = cell.get("source", "")
    return "".join(source) if isinstance(source, list) else str(source)


def written_answers(nb, questions):
    """``{question: answer}``: the cells between each ``<!-- BEGIN QUESTION -->`` prompt of a
    written question and its ``<!-- END QUESTION -->`` (otter's markers in the student notebook),
    matched to ``questions`` in order. An untouched or empty answer gives ``""``. Raises
    ``ValueError`` if the notebook has not as many written questions as ``questions``."""
    begin, end = "<!-- BEGIN QUESTION -->", "<!-- END QUESTION -->"
    blocks, current = [], None
    for cell in nb.get("cells", ()):
        text = _text(cell).lstrip()
        if text.startswith(end) and current is not None:
            blocks.append(current)
            current = None
        if text.removeprefix(end).lstrip().startswith(begin):  # a prompt (maybe right after one)
            current = []
        elif current is not None:
            answer = text.replace(PLACEHOLDER, "").strip()
            if answer:
                current.append(answer)
    if len(blocks) != len(questions):
        raise ValueError(f"the notebook has {len(blocks)} written question(s), the assignment "
                         f"{len(questions)} ({', '.join(questions)}): were cells deleted?")
    return {q: "\n\n".join(b) for q, b in zip(questions, blocks)}


def _written_entries(submission, written):
    names = [w["name"] for w in written]
    try:
        notebooks = sorted(Path(submission).glob("*.ipynb"))
        if len(notebooks) != 1:
            raise ValueError(f"the submission holds {len(notebooks)} notebooks, not 1")
        answers = written_answers(json.loads(notebooks[0].read_text(encoding="utf-8")), names)
        problem = None
    except Exception as err:  # noqa: BLE001 - a broken submission still gets its grade, and says why
        answers, problem = {}, f"The written answers could not be read: {err}"
    entries = []
    for w in written:
        answer = answers.get(w["name"], "")
        if len(answer) > MAX_ANSWER:
            answer = answer[:MAX_ANSWER] + f"\n\n[... cut at {MAX_ANSWER} characters]"
        entries.append({"name": f"{w['name']} (written answer, {w['points']} points, graded by "
                                f"hand)", "visibility": "visible", "output_format": "text",
                        "output": problem or answer or "(no answer)"})
    return entries


def visible_results(results, written_entries=()):
    """``results`` (otter's results.json) with every question's entry visible, followed by the
    written-answer entries."""
    tests = []
    for test in results.get("tests", ()):
        if "max_score" in test:  # one otter test file = one question
            test = dict(test, visibility="visible")
        tests.append(test)
    return dict(results, tests=tests + list(written_entries))


def main(root="/autograder"):
    """Grade like Gradescope in ``root``, then make the results readable (see above)."""
    try:
        from otter.run.run_autograder import main as run_autograder
    except ModuleNotFoundError as err:
        raise RuntimeError("otter could not be imported: the grading environment was not built "
                           "(see the image build log)") from err
    root = Path(root).resolve()
    written_file = Path(__file__).resolve().parent / WRITTEN
    written = json.loads(written_file.read_text()) if written_file.is_file() else []
    try:
        run_autograder(str(root))
    finally:  # otter writes results.json even when it stops on an error
        path = root / "results" / "results.json"
        if path.is_file():
            results = json.loads(path.read_text(encoding="utf-8"))
            entries = _written_entries(root / "submission", written)
            path.write_text(json.dumps(visible_results(results, entries), indent=4),
                            encoding="utf-8")


if __name__ == "__main__":
    main(*sys.argv[1:2])
