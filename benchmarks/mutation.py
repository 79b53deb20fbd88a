"""Mutation testing of the graded checks: how many generated mutants lose points, what their
feedback says, and a sample graded through ``python -m grader grade`` to show that the batch
grader gives the same scores and causes as the in-process judging.

    python benchmarks/mutation.py              # all mutants in-process, 2 per assignment graded
    python benchmarks/mutation.py --sample 5   # 5 per assignment through the sandboxed grader
    python benchmarks/mutation.py --write      # also update the table in benchmarks/README.md

Prints markdown. Not timed: the numbers are counts (the run takes about 20 s in-process plus
a few seconds per sandboxed submission).
"""

import argparse
import json
import random
import re
import sys
import tempfile
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from grader.grade.mutants import KINDS, run, summary  # noqa: E402
from grader.exercises.samples import FOLDER, _answer_cells, _set  # noqa: E402

README = Path(__file__).with_name("README.md")
START, END = "<!-- mutation:start -->", "<!-- mutation:end -->"


def notebook_with(mutant):
    """The correct sample notebook of the mutant's assignment, its function replaced by the
    mutant's source."""
    nb = json.loads((FOLDER / mutant.assignment / "correct.ipynb").read_text())
    for index, function in _answer_cells(nb):
        if function == mutant.function:
            _set(nb["cells"][index], mutant.source)
            return nb
    raise LookupError(f"{mutant.function} has no answer cell in the correct sample")


def graded_sample(outcomes, per_assignment, seed=0):
    """Grade a random sample of killed mutants (``per_assignment`` each) with the batch grader;
    returns rows (mutant, in-process points, batch points, in-process cause shown in the batch
    feedback?)."""
    from grader.bank import ASSIGNMENTS
    from grader.grade import feedback_name, grade

    rng = random.Random(seed)
    rows = []
    by_assignment = {}
    for o in outcomes:
        by_assignment.setdefault(o.mutant.assignment, []).append(o)
    for name, group in by_assignment.items():
        chosen = rng.sample(group, min(per_assignment, len(group)))
        with tempfile.TemporaryDirectory() as tmp:
            subs = Path(tmp) / "subs"
            subs.mkdir()
            for k, o in enumerate(chosen):
                (subs / f"m{k}.ipynb").write_text(json.dumps(notebook_with(o.mutant)))
            result = grade(name, [subs], Path(tmp) / "out", progress=False, summary=False)
            for e in result.entries:
                o = chosen[int(Path(e["submission"]).stem[1:])]
                feedback = Path(tmp) / "out" / "feedback" / feedback_name(e["submission"])
                question = ASSIGNMENTS[name].question_of(o.mutant.function).name
                rows.append(
                    (
                        o,
                        float(e["scores"][question]),
                        feedback.read_text() if feedback.exists() else "",
                    )
                )
    return rows


def table(s, sample):
    killed = s["killed"]
    lines = [
        "`python benchmarks/mutation.py --sample 6 --write` (about a minute). The same "
        'counts are asserted by `tests/test_mutants.py` in the test pass. "Equivalent" is '
        "judged by an oracle: the cases of the same builders with three other seeds; it "
        "can only see the kinds of input the builders make (reading the 30 it first called "
        "equivalent found two that were not, a batched `axes_B` and one `R` with N "
        "translations, now hidden cases).",
        "",
        f"{s['mutants']} mutants (generated from the masters' solutions by "
        f"`grader.grade.mutants`): **{killed} killed**, {s['equivalent']} equivalent (the same "
        f"outcome as the reference on the graded cases and on the cases of three more "
        f"seeds), **{len(s['survivors'])} survivors**.",
        "",
        "| feedback of a killed mutant | mutants | share |",
        "|---|---:|---:|",
    ]
    words = {
        "mistake": "a catalogued mistake (`likely mistake (...)`)",
        "relation": "a relation that explains every failing case",
        "located": "which entries are wrong and which are right",
        "check": "a missing check, or the student's own check refusing a valid input",
        "shape": "a shape problem with its likely cause",
        "exception explained": "an exception, with the student's line and a hint at its "
        "likely cause",
        "exception": "an exception, with the student's line that raised it",
        "numbers": "only expected and returned values",
    }
    for k in KINDS:
        lines.append(f"| {words[k]} | {s['kinds'][k]} | {s['kinds'][k] / killed:.0%} |")
    lines += [
        "",
        f"Explained (the first six rows): **{s['named']:.0%}**; a cause named "
        f"(all but the third row of those): {s['cause']:.0%}. Named causes "
        f"contradicted by another failing case of the same function: "
        f"**{len(s['contradicted'])}**.",
    ]
    if sample:
        agree = sum(abs(batch - o.earned) < 1e-9 for o, batch, _ in sample if batch is not None)
        named = [(o, text) for o, _, text in sample if o.causes]
        shown = sum(all(c.split(": ", 1)[-1] in text for c in o.causes) for o, text in named)
        lines += [
            "",
            f"Through `python -m grader grade` (sandboxed, {len(sample)} killed mutants, "
            f"chosen at random): the same points as in-process for **{agree} of "
            f"{len(sample)}**; of the {len(named)} with a named cause, its text is in the "
            f"batch feedback for **{shown}** (that feedback shows the first failing case of "
            f"each function in each group only, and a cause named for a later case is not "
            f"shown).",
        ]
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--sample",
        type=int,
        default=2,
        help="killed mutants per assignment graded by the batch grader",
    )
    parser.add_argument("--write", action="store_true", help="update benchmarks/README.md")
    args = parser.parse_args(argv)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        outcomes = run()
    s = summary(outcomes)
    sample = graded_sample([o for o in outcomes if o.killed], args.sample) if args.sample else []
    text = "## Mutation testing (`benchmarks/mutation.py`)\n\n" + table(s, sample)
    print(text)
    for o, batch, _feedback in sample:
        if batch is None or abs(batch - o.earned) > 1e-9:
            print(
                f"DISAGREE {o.mutant.function} {o.mutant.operator}: in-process {o.earned}, "
                f"batch {batch}",
                file=sys.stderr,
            )
    if args.write:
        old = README.read_text()
        block = f"{START}\n{text}\n{END}"
        new = (
            re.sub(re.escape(START) + ".*?" + re.escape(END), lambda m: block, old, flags=re.S)
            if START in old
            else old.rstrip() + "\n\n" + block + "\n"
        )
        README.write_text(new)
    return 0 if not s["survivors"] and not s["contradicted"] else 1


if __name__ == "__main__":
    sys.exit(main())
