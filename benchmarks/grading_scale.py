"""Benchmark: how the cost of ``python -m grader grade`` grows with the class.

One run, side by side, on generated classes (:mod:`_class`: the correct sample with a seeded mix
of known-wrong functions) of one assignment:

- **sandboxed**: the real command (:func:`grader.grade.grade`, sandbox on, ``--jobs`` 2) at the
  small sizes (default 10 and 100); its sandbox outcomes are recorded;
- **parent**: the same command with the sandbox replaced by those recorded outcomes (replayed in
  turn), at every size (default 10, 100, 1000): what the trusted parent itself costs
  (reading, naming, hashing, judging, feedback, journal, gradebook, summary and class report);
- **parent, gradebook after every submission**: the same with the live gradebook rewritten after
  every row (``LIVE_GRADEBOOK = 0``, what the command did before), up to 1000 submissions.

Each measurement runs in a fresh child process, so its peak resident memory
(``resource.getrusage(...).ru_maxrss``) is its own; the table gives it and its growth over the
child's memory before grading (interpreter, numpy, the cases). Times are wall clock per
submission; the machine's load average is printed with them.

    python benchmarks/grading_scale.py                      # 10/100 sandboxed, parent up to 1000
    python benchmarks/grading_scale.py --sizes 10 100 1000 10000   # parent at 10 000 too (~20 min)
    python benchmarks/grading_scale.py --quick              # 10 sandboxed, parent 10 and 100
    python benchmarks/grading_scale.py --sizes 10 100 1000 --sandboxed 10 --assignment odometry
"""

import argparse
import json
import os
import pickle
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path[:0] = [str(ROOT), str(HERE)]

import _class  # noqa: E402
from _readme import write_section  # noqa: E402


def _peak_mib():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def child(args):
    """One measurement in this process; prints one JSON line."""
    from grader import grade as grading
    from grader.grade import sandbox
    from grader.bank import all_cases
    from grader.grade import command

    all_cases(args.assignment)  # cases loaded before the baseline, as for every run
    base = _peak_mib()
    if args.mode == "sandboxed":
        real, recorded = sandbox.run_many, []

        def run_many(tasks, jobs=None):
            for key, outcome in real(tasks, jobs):
                recorded.append(outcome)
                yield key, outcome
    else:
        with open(args.record, "rb") as fh:
            recorded = pickle.load(fh)

        def run_many(tasks, jobs=None):  # the tasks are read (lazily) as in a real run
            for k, task in enumerate(tasks):
                yield task.key, recorded[k % len(recorded)]

    sandbox.run_many = run_many
    if args.mode == "every":
        command.LIVE_GRADEBOOK = 0.0
    start = time.perf_counter()
    run = grading.grade(args.assignment, [args.folder], args.out, jobs=2, progress=False)
    seconds = time.perf_counter() - start
    if args.mode == "sandboxed" and args.record:
        with open(args.record, "wb") as fh:
            pickle.dump(recorded, fh)
    print(
        json.dumps(
            {
                "n": len(run.entries),
                "seconds": seconds,
                "peak": _peak_mib(),
                "base": base,
                "graded": run.statuses["graded"],
            }
        )
    )


def measure(mode, n, assignment, work, record):
    folder = work / f"class{n}"
    if not folder.exists():
        _class.write_class(assignment, n, folder, seed=n)
    out = work / f"out-{mode}-{n}"
    cmd = [
        sys.executable,
        __file__,
        "--child",
        mode,
        "--assignment",
        assignment,
        "--folder",
        str(folder),
        "--out",
        str(out),
        "--record",
        str(record),
    ]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=7200)
    if done.returncode:
        sys.exit(f"{mode} {n} failed:\n{done.stderr[-3000:]}")
    result = json.loads(done.stdout.strip().splitlines()[-1])
    print(
        f"{mode:>9} {n:>6}: {result['seconds']:.1f} s, "
        f"{1000 * result['seconds'] / n:.2f} ms per submission, peak {result['peak']:.0f} MiB",
        file=sys.stderr,
    )
    return result


def gradebook_cost(assignment, out, sizes, repeats=3):
    """What rewriting the gradebook after every submission cost: one rewrite of n rows (journal
    entries of a real run, repeated), and the sum over a class, n t(n) / 2 for a cost linear in
    the rows."""
    from grader.bank import all_cases
    from grader.grade.reports import write_gradebook

    questions = all_cases(assignment)
    entries = [json.loads(line) for line in (out / "journal.jsonl").read_text().splitlines()]
    lines = [
        "| rows | one gradebook rewrite, ms | after every submission: n t(n)/2, s | "
        "that per submission, ms |",
        "|---:|---:|---:|---:|",
    ]
    for n in sizes:
        rows = [entries[k % len(entries)] for k in range(n)]
        best = float("inf")
        for _ in range(repeats):
            start = time.perf_counter()
            write_gradebook(out / "bench.csv", questions, rows)
            best = min(best, time.perf_counter() - start)
        lines.append(f"| {n} | {1000 * best:.1f} | {n * best / 2:.1f} | {1000 * best / 2:.2f} |")
    return "\n".join(lines)


def table(rows, load, assignment):
    lines = [
        f"Assignment `{assignment}`, load average before / after: {load[0]} / {load[1]} "
        f"(2 cores, shared with other jobs).",
        "",
        "| what | submissions | wall s | ms per submission | x per-submission of the "
        "smallest | peak MiB | growth MiB |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    names = {
        "sandboxed": "sandboxed (real, jobs 2)",
        "parent": "parent only (recorded outcomes)",
        "every": "parent, gradebook after every submission (before)",
    }
    for mode in ("sandboxed", "parent", "every"):
        mine = [r for r in rows if r["mode"] == mode]
        if not mine:
            continue
        first = mine[0]["seconds"] / mine[0]["n"]
        for r in mine:
            per = r["seconds"] / r["n"]
            lines.append(
                f"| {names[mode]} | {r['n']} | {r['seconds']:.1f} | {1000 * per:.2f} | "
                f"{per / first:.2f} | {r['peak']:.0f} | {r['peak'] - r['base']:.0f} |"
            )
    return "\n".join(lines)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--assignment", default="rotations")
    p.add_argument("--sizes", type=int, nargs="+", default=[10, 100, 1000])
    p.add_argument("--sandboxed", type=int, nargs="+", default=[10, 100])
    p.add_argument(
        "--every-up-to",
        type=int,
        default=1000,
        help="largest size for the gradebook-after-every-submission mode",
    )
    p.add_argument("--quick", action="store_true")
    p.add_argument("--readme", action="store_true", help="write the table to benchmarks/README.md")
    p.add_argument("--child", choices=["sandboxed", "parent", "every"], help=argparse.SUPPRESS)
    p.add_argument("--folder", help=argparse.SUPPRESS)
    p.add_argument("--out", help=argparse.SUPPRESS)
    p.add_argument("--record", help=argparse.SUPPRESS)
    args = p.parse_args()
    if args.child:
        args.mode = args.child
        return child(args)
    if args.quick:
        args.sizes, args.sandboxed, args.every_up_to = [10, 100], [10], 100
    load = [f"{os.getloadavg()[0]:.1f}"]
    rows = []
    with tempfile.TemporaryDirectory(prefix="grading-scale-") as tmp:
        work = Path(tmp)
        record = work / "outcomes.pickle"
        for n in args.sandboxed:  # the last one's outcomes are replayed below
            rows.append(
                {"mode": "sandboxed", **measure("sandboxed", n, args.assignment, work, record)}
            )
        for n in args.sizes:
            rows.append({"mode": "parent", **measure("parent", n, args.assignment, work, record)})
            if n <= args.every_up_to:
                rows.append({"mode": "every", **measure("every", n, args.assignment, work, record)})
        rewrite = gradebook_cost(
            args.assignment, work / f"out-parent-{args.sizes[-1]}", sorted({*args.sizes, 10000})
        )
    load.append(f"{os.getloadavg()[0]:.1f}")
    text = table(rows, load, args.assignment) + "\n\n" + rewrite
    print(text)
    if args.readme:
        write_section(
            "grading_scale",
            "## How grading cost grows with the class (`benchmarks/grading_scale.py`)\n\n" + text,
        )


if __name__ == "__main__":
    main()
