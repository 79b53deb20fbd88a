"""A generated class: ``n`` submissions of one assignment with a seeded mix of known mistakes.

Each student starts from the bundled correct sample (``grader/exercises/samples/<a>/correct.ipynb``) and,
per graded function, with a probability drawn once per function, swaps in one of the known-wrong
versions of ``tests/corpus/wrong/<a>/`` (a cell appended after the sample's cells: the later
``def`` wins, as in a notebook run top to bottom). Within a function the wrong versions have
weights 1, 1/2, 1/3... in a shuffled order, so the class has common and rare mistakes. A last
cell numbers the student, so every file is different (and hashes differently).

    python benchmarks/_class.py rotations 100 /tmp/class        # writes student000.ipynb ...

The plan that :func:`write_class` returns says which wrong file each student got, and
:func:`expected_label` reads the catalogued mistake a file's ``# expect:`` line names: together
the counts a class report must show, known without grading.
"""

import json
import random
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
WRONG = ROOT / "tests" / "corpus" / "wrong"
SAMPLES = ROOT / "grader" / "exercises" / "samples"


def wrong_versions(name, functions):
    """``{function: [file, ...]}``: the known-wrong versions of each graded function."""
    out = {}
    for f in sorted((WRONG / name).glob("*.py")):
        defined = re.findall(r"^def (\w+)\(", f.read_text(encoding="utf-8"), re.M)
        function = next((d for d in defined if d in functions), None)
        if function:
            out.setdefault(function, []).append(f)
    return out


def expected_label(path):
    """The catalogued mistake that ``path``'s ``# expect: likely mistake (NAME)`` line names."""
    found = re.search(r"^# expect: likely mistake \((.+)\)$", Path(path).read_text("utf-8"), re.M)
    return found.group(1) if found else None


def write_class(name, n, out, seed=0, named_only=False):
    """Write ``n`` notebooks into ``out``; returns ``{file name: {function: wrong file}}``.
    ``named_only``: only the wrong versions whose ``# expect:`` names a catalogued mistake."""
    from grader.bank import all_cases

    rng = random.Random(seed)
    versions = {
        f: kept
        for f, files in wrong_versions(name, list(all_cases(name))).items()
        if (kept := [p for p in files if expected_label(p) or not named_only])
    }
    odds = {}
    for function, files in versions.items():
        order = rng.sample(files, len(files))
        odds[function] = (rng.uniform(0.1, 0.6), order, [1 / (k + 1) for k in range(len(order))])
    correct = json.loads((SAMPLES / name / "correct.ipynb").read_text(encoding="utf-8"))
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    plan = {}
    for k in range(n):
        chosen = {
            f: rng.choices(order, weights)[0]
            for f, (p, order, weights) in odds.items()
            if rng.random() < p
        }
        nb = json.loads(json.dumps(correct))
        nb["cells"] += [_code(path.read_text(encoding="utf-8")) for path in chosen.values()]
        nb["cells"].append(_code(f"student = {k}  # a generated submission"))
        file = f"student{k:03d}.ipynb"
        (out / file).write_text(json.dumps(nb), encoding="utf-8")
        plan[file] = chosen
    return plan


def _code(source):
    return {
        "cell_type": "code",
        "metadata": {},
        "outputs": [],
        "execution_count": None,
        "source": source,
    }


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    if len(sys.argv) not in (4, 5):
        sys.exit("usage: python benchmarks/_class.py ASSIGNMENT N OUT [SEED]")
    made = write_class(
        sys.argv[1], int(sys.argv[2]), sys.argv[3], int(sys.argv[4]) if len(sys.argv) == 5 else 0
    )
    print(f"{len(made)} submissions in {sys.argv[3]}")
