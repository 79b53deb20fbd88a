"""Honest sample submissions for every assignment, made from otter's own outputs.

``grader/exercises/samples/<assignment>/`` holds, for each assignment:

- ``correct.ipynb``: the solution notebook (otter's autograder copy of the master), as a student
  who solved everything would hand it in: full marks;
- ``blank.ipynb``: the student notebook untouched: zero;
- ``partial.ipynb``: the first half of the graded functions solved, the rest left blank;
- ``float32.ipynb``: everything solved, but the first graded function returns float32 (a real
  mistake: close to the answer, outside the 1e-9 tolerance).

They are regenerated from ``_build/autograder/<a>/<a>.ipynb`` and ``_build/student/<a>/<a>.ipynb``
(``python -m grader assign``), rewritten only when their content changes, and graded by
``python -m grader build``.

>>> sorted(KINDS)
['blank', 'correct', 'float32', 'partial']
"""

import json
import re
from pathlib import Path

import nbformat

FOLDER = Path(__file__).resolve().parent
KINDS = ("correct", "blank", "partial", "float32")
_MARKER = re.compile(r"^\s*# (BEGIN|END) SOLUTION\s*$|\s*# SOLUTION\s*$")


def _answer_cells(nb):
    """Indexes of the answer cells and the graded function (``def f(``) or the first variable of
    a value question (``name = ...``) each one sets, in order."""
    out = []
    for i, cell in enumerate(nb["cells"]):
        src = "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]
        m = re.match(r"def (\w+)\(|(\w+) = ", src)
        if cell["cell_type"] == "code" and m:
            out.append((i, m.group(1) or m.group(2)))
    return out


def _source(cell):
    return "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]


def _set(cell, text):
    cell["source"] = text
    cell["outputs"], cell["execution_count"] = [], None
    tags = [
        t
        for t in cell.get("metadata", {}).get("tags", [])
        if t not in ("otter_assign_solution_cell", "otter_answer_cell")
    ]
    cell.setdefault("metadata", {})["tags"] = tags + ["otter_answer_cell"]  # once: nbformat
    # refuses a notebook whose cell carries the same tag twice


def make(name, build):
    """``{kind: notebook}`` for assignment ``name`` from otter's outputs under ``build``."""
    build = Path(build)
    solved = json.loads((build / "autograder" / name / f"{name}.ipynb").read_text())
    blank = json.loads((build / "student" / name / f"{name}.ipynb").read_text())
    for cell in solved["cells"]:
        if cell["cell_type"] == "code":
            lines = [
                re.sub(r"\s*# SOLUTION\s*$", "", ln)
                for ln in _source(cell).splitlines()
                if not _MARKER.match(ln)
            ]
            _set(cell, "\n".join(lines))
    answers = dict((f, i) for i, f in _answer_cells(solved))
    blanks = dict((f, i) for i, f in _answer_cells(blank))
    if list(answers) != list(blanks):
        raise ValueError(
            f"{name}: the solution and student notebooks define different functions "
            f"({list(answers)} vs {list(blanks)}): rebuild with `python -m grader "
            f"assign`"
        )
    correct = json.loads(json.dumps(blank))
    for f in answers:
        _set(correct["cells"][blanks[f]], _source(solved["cells"][answers[f]]))
    partial = json.loads(json.dumps(correct))
    for f in list(answers)[(len(answers) + 1) // 2 :]:
        partial["cells"][blanks[f]] = json.loads(json.dumps(blank["cells"][blanks[f]]))
    wrong = json.loads(json.dumps(correct))
    first = next(f for f in answers if _source(wrong["cells"][blanks[f]]).startswith("def "))
    cell = wrong["cells"][blanks[first]]
    _set(
        cell,
        _source(cell) + f"\n\n\n_{first}_float64 = {first}\n\n\n"
        f"def {first}(*args, **kwargs):\n"
        f"    return np.asarray(_{first}_float64(*args, **kwargs), dtype=np.float32)\n",
    )
    for nb in (correct, blank, partial, wrong):
        for c in nb["cells"]:
            if c["cell_type"] == "code":
                c["outputs"], c["execution_count"] = [], None
    return {"correct": correct, "blank": blank, "partial": partial, "float32": wrong}


def write(name, build, folder=None):
    """Write the samples of ``name`` into ``folder`` (default ``grader/exercises/samples/<name>/``), touching
    only files whose content changed; returns the folder."""
    folder = Path(folder) if folder else FOLDER / name
    folder.mkdir(parents=True, exist_ok=True)
    for kind, nb in make(name, build).items():
        nbformat.validate(nbformat.from_dict(nb))  # refuse to write an invalid notebook
        path = folder / f"{kind}.ipynb"
        text = json.dumps(nb, indent=1, ensure_ascii=False) + "\n"
        if not path.exists() or path.read_text() != text:
            path.write_text(text)
    return folder
