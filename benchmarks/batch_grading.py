"""Benchmark: our sandboxed batch grader against a sequential ``otter run`` loop, and the floor.

One run, on this machine, side by side:

- **ours**: ``grader.grading.grade`` on N submissions of one assignment (default 100 of
  ``rotations``), sandbox on, ``--jobs`` = cores; and once more with ``--jobs 1`` on a subset, for
  the time one submission takes;
- **otter**: ``otter run -a <assignment>-autograder.zip sub.ipynb`` in a sequential loop, on a
  subset of K submissions (default 6), extrapolated to N and marked ``~``;
- **floor**: a plain Python process (no sandbox) that imports numpy and ``kinlab.checks``, runs the
  submission's own cells and evaluates the graded calls, sequentially on a subset: what no grader
  that starts a fresh process per submission can beat.

The submissions cycle through the four honest samples (correct, blank, partial, float32) with a
cell that makes each one unique. Then it splits one submission's time: sandbox start-up,
interpreter start-up and imports inside, the submission's cells and calls, and the trusted parent
(reading, judging, feedback, journal, gradebook).

    python benchmarks/batch_grading.py                   # 100 submissions, 6 otter runs
    python benchmarks/batch_grading.py --quick           # 12 submissions, 2 otter runs
    python benchmarks/batch_grading.py --assignment arm2r --n 200 --otter 10
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from grader import grade as grading  # noqa: E402

from grader.exercises import samples  # noqa: E402

from grader.grade import sandbox  # noqa: E402
from grader.grade.limits import Limits  # noqa: E402
from grader.exercises.assign import otter_run  # noqa: E402
from grader.bank import all_cases  # noqa: E402

FLOOR = r"""
import json, sys
sys.path[:0] = json.loads(sys.argv[1])
import numpy
from kinlab.checks import evaluate
from runner import strip_plumbing
job = json.loads(sys.stdin.read())
ns = {"__name__": "__main__", "display": lambda *a, **k: None}
for cell in job["cells"]:
    code = strip_plumbing(cell)
    try:
        exec(compile(code, "<cell>", "exec"), ns) if code else None
    except BaseException:
        pass
for call in job["calls"]:
    f = ns.get(call["function"])
    if callable(f):
        evaluate(f, call)
"""


def log(*args):
    print(*args, file=sys.stderr, flush=True)


def prepare(name, tmp):
    """The autograder zip and the sample folder (building them with otter assign if needed)."""
    build = ROOT / "_build"
    zip_path = build / "autograder" / f"{name}-autograder.zip"
    if not zip_path.exists() or not (build / "student" / name / f"{name}.ipynb").exists():
        from grader.exercises.assign import assign_one

        log(f"building {name} with otter assign (no _build output yet)")
        build = tmp / "build"
        zip_path = assign_one(name, build)[1]
    return zip_path, samples.write(name, build, tmp / "samples")


def make_submissions(folder, n, out):
    out.mkdir()
    files = []
    for i in range(n):
        kind = samples.KINDS[i % len(samples.KINDS)]
        nb = json.loads((folder / f"{kind}.ipynb").read_text())
        nb["cells"].append(
            {
                "cell_type": "code",
                "metadata": {},
                "outputs": [],
                "execution_count": None,
                "source": f"student_number = {i}",
            }
        )
        path = out / f"s{i:03d}-{kind}.ipynb"
        path.write_text(json.dumps(nb))
        files.append(path)
    return files


def time_ours(name, paths, out, jobs, count):
    start = time.perf_counter()
    run = grading.grade(name, paths, out, jobs=jobs, progress=False, summary=False)
    wall = time.perf_counter() - start
    if (
        run.graded_now != count
        or set(run.statuses) - {"graded"}
        and any(n for s, n in run.statuses.items() if s != "graded")
    ):
        raise RuntimeError(f"expected {count} graded submissions, got {run.statuses}")
    return wall, run


def time_otter(zip_path, files, tmp):
    times, scores = [], {}
    for i, f in enumerate(files):
        start = time.perf_counter()
        tests = otter_run(zip_path, f, tmp / f"otter-{i}", timeout=None)["tests"]
        times.append(time.perf_counter() - start)
        scores[f.name] = sum(float(t["score"]) for t in tests if "score" in t)
        log(f"otter run {i + 1}/{len(files)}: {times[-1]:.1f} s")
    return times, scores


def time_floor(name, files):
    calls = grading.calls_of(all_cases(name))
    paths = json.dumps([str(ROOT / "book"), str(ROOT / "grader")] + sandbox.python_roots()[1:])
    times = []
    for f in files:
        job = json.dumps({"cells": grading.read_submission(f, name), "calls": calls})
        start = time.perf_counter()
        done = subprocess.run(
            [sandbox.python_path(), "-I", "-S", "-c", FLOOR, paths],
            input=job,
            capture_output=True,
            text=True,
        )
        times.append(time.perf_counter() - start)
        if done.returncode:
            raise RuntimeError(f"floor process failed: {done.stderr[-2000:]}")
    return times


def breakdown(name, files, reps):
    """Median seconds of each stage of one submission, measured separately."""
    py = sandbox.python_path()
    roots = sandbox.python_paths_inside()[1:]
    stages = {}

    def median_of(fn):
        values = []
        for _ in range(reps):
            start = time.perf_counter()
            fn()
            values.append(time.perf_counter() - start)
        return statistics.median(values)

    stages["sandbox: start Python (-I -S), no imports"] = median_of(
        lambda: sandbox.run([py, "-I", "-S", "-c", "0"])
    )
    stages["plain (no sandbox): start Python (-I -S), no imports"] = median_of(
        lambda: subprocess.run([py, "-I", "-S", "-c", "0"])
    )
    code = (
        f"import sys; sys.path[:0] = {['/opt/grader/lib'] + roots!r}; import numpy; "
        f"import kinlab.checks"
    )
    stages["sandbox: start Python + import numpy, kinlab.checks"] = median_of(
        lambda: sandbox.run(
            [py, "-I", "-S", "-c", code], binds=[(str(grading.KINLAB), "/opt/grader/lib/kinlab")]
        )
    )
    questions = all_cases(name)
    calls = grading.calls_of(questions)
    cells = grading.read_submission(files[0], name)
    inside = []
    outcomes = []
    for _ in range(reps):
        task = grading.task_for("k", cells, calls, Limits.grading(60))
        start = time.perf_counter()
        [(_, outcome)] = list(sandbox.run_many([task], 1))
        outcomes.append(time.perf_counter() - start)
        inside.append(json.loads(outcome.channel)["timing"])
    stages["sandbox: the whole runner job (all of the above + cells + calls)"] = statistics.median(
        outcomes
    )
    stages["  inside: imports after start-up (numpy, kinlab.checks)"] = statistics.median(
        t["imports"] for t in inside
    )
    stages["  inside: worker fork, the cells and the calls"] = statistics.median(
        t["grading"] for t in inside
    )
    stages["parent: read + validate the notebook"] = median_of(
        lambda: grading.read_submission(files[0], name)
    )
    graded = grading.assess("s", files[0], "0", questions, calls, outcome, 0.0)
    stages["parent: parse the report + judge every case + feedback text"] = median_of(
        lambda: grading.assess("s", files[0], "0", questions, calls, outcome, 0.0)
    )
    with tempfile.TemporaryDirectory() as tmp:
        journal = grading.Journal(Path(tmp) / "journal.jsonl")
        counter = iter(range(10**6))

        def record():  # what grade() does once a submission is judged, with 100 rows
            (Path(tmp) / "feedback.md").write_text(graded.feedback)
            journal.add(f"key-{next(counter)}", graded)
            rows = list(journal.done.values())[-100:]
            grading.write_gradebook(Path(tmp) / "gradebook.csv", questions, rows)

        stages["parent: feedback file + journal line (fsync) + gradebook rewrite (100 rows)"] = (
            median_of(record)
        )
        journal.close()
    return stages


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--assignment", default="rotations")
    p.add_argument("--n", type=int, default=100, help="submissions graded by ours")
    p.add_argument("--otter", type=int, default=6, help="submissions run through otter run")
    p.add_argument("--serial", type=int, default=24, help="submissions for --jobs 1 and floor")
    p.add_argument("--jobs", type=int, default=os.cpu_count())
    p.add_argument("--quick", action="store_true", help="12 submissions, 2 otter runs")
    args = p.parse_args(argv)
    if args.quick:
        args.n, args.otter, args.serial = 12, 2, 8
    name = args.assignment
    sandbox.ensure_bwrap()
    load = os.getloadavg()
    with tempfile.TemporaryDirectory(prefix="bench-grading-") as tmp:
        tmp = Path(tmp)
        zip_path, folder = prepare(name, tmp)
        files = make_submissions(folder, args.n, tmp / "subs")
        serial = files[: args.serial]
        log(f"ours: {len(files)} submissions, --jobs {args.jobs}")
        wall, run = time_ours(name, [tmp / "subs"], tmp / "ours", args.jobs, args.n)
        log(f"ours: {wall:.1f} s; --jobs 1 on {len(serial)}")
        wall1, _ = time_ours(name, serial, tmp / "ours1", 1, len(serial))
        log(f"floor on {len(serial)}")
        floor = time_floor(name, serial)
        log(f"otter run on {args.otter}")
        otter_times, otter_scores = time_otter(zip_path, files[: args.otter], tmp)
        ours_scores = {Path(e["submission"]).name: e["total"] for e in run.entries}
        agree = all(float(ours_scores[k]) == v for k, v in otter_scores.items())
        stages = breakdown(name, files, reps=5)

    otter_each = statistics.mean(otter_times)
    otter_total = otter_each * args.n
    floor_each = statistics.mean(floor)
    rows = [
        (
            f"ours, sandbox on, --jobs {args.jobs}",
            f"{args.n}",
            f"{wall:.1f}",
            f"{wall / args.n:.3f}",
            f"{args.n / wall:.2f}",
        ),
        (
            "ours, sandbox on, --jobs 1",
            f"{len(serial)}",
            f"{wall1:.1f}",
            f"{wall1 / len(serial):.3f}",
            f"{len(serial) / wall1:.2f}",
        ),
        (
            "floor: python + numpy + the student's code, no sandbox, sequential",
            f"{len(serial)}",
            f"{sum(floor):.1f}",
            f"{floor_each:.3f}",
            f"{1 / floor_each:.2f}",
        ),
        (
            "`otter run` loop, sequential",
            f"{args.otter} (~{args.n} extrapolated)",
            f"~{otter_total:.0f}",
            f"{otter_each:.2f}",
            f"{1 / otter_each:.3f}",
        ),
    ]
    print(
        f"### Batch grading: {args.n} submissions of `{name}` "
        f"({os.cpu_count()} cores, load average {load[0]:.1f} at the start and "
        f"{os.getloadavg()[0]:.1f} at the end; {sandbox.describe()})\n"
    )
    print("| grader | submissions | wall (s) | per submission (s) | submissions/s |")
    print("|---|---|---|---|---|")
    for r in rows:
        print("| " + " | ".join(r) + " |")
    ratio = (args.n / wall) / (1 / otter_each)
    print(
        f"\nThroughput ours / otter run: **{ratio:.0f}x** (target >= 10x). "
        f"One submission alone (--jobs 1): {wall1 / len(serial):.3f} s against a floor of "
        f"{floor_each:.3f} s ({wall1 / len(serial) / floor_each:.1f}x the floor; otter: "
        f"{otter_each / floor_each:.0f}x). Scores of the {args.otter} submissions run through "
        f"both: {'identical' if agree else 'DIFFERENT'}.\n"
    )
    print("Where one submission's time goes (medians of 5, measured separately):\n")
    print("| stage | seconds |")
    print("|---|---|")
    for k, v in stages.items():
        print(f"| {k} | {v:.4f} |")
    return 0 if agree else 1


if __name__ == "__main__":
    sys.exit(main())
