"""Benchmark: what one Gradescope submission costs with the zip's trusted grading, against the zip
before it (otter's in-kernel ``run_autograder``), measured side by side in one run.

Both zips are the same otter zip of one assignment (default ``rotations``) with a different
``run_otter.py``: **trusted** is this checkout's (:mod:`grader.exercises.gradescope_run`: the batch
grader's runner, the code run as a uid of its own when run as root), **in-kernel** is the one of
commit 0ea06df (otter's ``run_autograder`` in the student's kernel). Each sample submission
(correct, blank, partial, float32) is graded by each zip in turn, ``--rounds`` times, with
``python -m grader try-zip``'s own function (:func:`grader.gradescope.run_like_gradescope`, the
same pip-only venv for both), so the machine's load falls on both alike. Also checks that the
two give the same total on every sample.

    python benchmarks/gradescope_zip.py            # 3 rounds of the 4 samples
    python benchmarks/gradescope_zip.py --rounds 1 --assignment arm2r
"""

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from _readme import write_section  # noqa: E402

from grader.exercises import samples  # noqa: E402
from grader.exercises.gradescope import grading_venv, run_like_gradescope, zip_requirements  # noqa: E402

BEFORE = "0ea06df"
"""The last commit whose zip graded in the student's kernel (otter's run_autograder)."""


def log(*args):
    print(*args, file=sys.stderr, flush=True)


def before_zip(zip_path, target):
    """``zip_path`` with the ``run_otter.py`` of :data:`BEFORE` (otter's in-kernel grading)."""
    old = subprocess.run(
        ["git", "show", f"{BEFORE}:grader/exercises/gradescope_run.py"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    with zipfile.ZipFile(zip_path) as src, zipfile.ZipFile(target, "w") as dst:
        for item in src.infolist():
            dst.writestr(item, old if item.filename == "run_otter.py" else src.read(item))
    return target


def total(results):
    return sum(t.get("score", 0) for t in results["tests"] if "max_score" in t)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--assignment", default="rotations")
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--no-readme", action="store_true", help="print only")
    args = p.parse_args(argv)
    name = args.assignment
    with tempfile.TemporaryDirectory(prefix="bench-gradescope-") as tmp:
        tmp = Path(tmp)
        from grader.exercises.assign import assign_one

        log(f"building {name} with otter assign")
        trusted = assign_one(name, tmp / "build")[1]
        zips = {"trusted": trusted, "in-kernel": before_zip(trusted, tmp / "before.zip")}
        folder = samples.write(name, tmp / "build", tmp / "samples")
        python = grading_venv(zip_requirements(trusted), progress=True)
        times = {k: [] for k in zips}
        totals = {k: {} for k in zips}
        for r in range(args.rounds):
            for kind in samples.KINDS:
                for label, zip_path in zips.items():
                    start = time.perf_counter()
                    results = run_like_gradescope(zip_path, folder / f"{kind}.ipynb", python)
                    times[label].append(time.perf_counter() - start)
                    totals[label][kind] = total(results)
            log(
                f"round {r + 1}/{args.rounds}: "
                + ", ".join(f"{k} {statistics.median(v):.2f} s" for k, v in times.items())
            )
    med = {k: statistics.median(v) for k, v in times.items()}
    same = totals["trusted"] == totals["in-kernel"]
    load = os.getloadavg()
    body = "\n".join(
        [
            f"One run, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, {name}, "
            f"{args.rounds} rounds of the {len(samples.KINDS)} samples, as "
            f"{'root (the code run as a uid of its own)' if os.geteuid() == 0 else 'a user'}; "
            f"load average {load[0]:.1f}.",
            "",
            "| zip's run_otter.py | median s per submission | min | max | x in-kernel |",
            "|---|---|---|---|---|",
            *(
                f"| {k} | {med[k]:.2f} | {min(v):.2f} | {max(v):.2f} | "
                f"{med[k] / med['in-kernel']:.2f} |"
                for k, v in times.items()
            ),
            "",
            f"Same totals on every sample: {'yes' if same else 'NO'} "
            f"({', '.join(f'{k} {v:g}' for k, v in totals['trusted'].items())}).",
        ]
    )
    print(body)
    if not args.no_readme:
        write_section(
            "gradescope",
            "## Gradescope zip, per submission (`benchmarks/gradescope_zip.py`)\n\n" + body,
        )
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
