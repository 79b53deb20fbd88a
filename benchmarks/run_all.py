"""What a student waits for: Run All of the blank student notebook, and its export cell alone.

Each assignment's student folder (``_build/student/<a>/``, made by ``python -m grader assign``)
is copied to a temporary folder and its notebook run top to bottom in a fresh kernel with
nbclient, as JupyterLab's Run All runs it (the student requirements' packages; each cell timed
from the kernel's own execution timestamps). Reported per assignment: the whole run, the export
cell (``grader.export``) and the slowest other cell, median of ``--rounds`` runs, and the same
notebook with otter's ``run_tests=True`` in its export cell side by side in one run (the ratio is
what grading the export again in the notebook would cost; the student notebook leaves it off).

    python benchmarks/run_all.py [--rounds 3] [--names rotations odometry]
"""

import argparse
import shutil
import statistics
import sys
import tempfile
import time
from datetime import datetime
from pathlib import Path

import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "book")]

from grader.bank import ASSIGNMENTS  # noqa: E402


def _seconds(cell):
    """The kernel's own time for one executed cell (its iopub timestamps), or None."""
    timing = cell.get("metadata", {}).get("execution", {})
    start, end = timing.get("iopub.execute_input"), timing.get("shell.execute_reply")
    if not (start and end):
        return None
    return (_time(end) - _time(start)).total_seconds()


def _time(stamp):
    return datetime.fromisoformat(stamp.replace("Z", "+00:00"))


def run_once(name, run_tests):
    """(whole run, export cell, slowest other cell, its first line) of one Run All, seconds."""
    source = ROOT / "_build" / "student" / name
    with tempfile.TemporaryDirectory(prefix=f"run-all-{name}-") as tmp:
        folder = Path(tmp) / name
        shutil.copytree(source, folder)
        path = folder / f"{name}.ipynb"
        nb = nbformat.read(path, as_version=4)
        for cell in nb.cells:
            if "grader.export(" in cell.source:  # the student notebook's: run_tests left off
                cell.source = cell.source.replace(
                    "grader.export(pdf=False)", f"grader.export(pdf=False, run_tests={run_tests})"
                )
        client = NotebookClient(
            nb,
            timeout=300,
            kernel_name="python3",
            allow_errors=True,
            record_timing=True,
            resources={"metadata": {"path": str(folder)}},
        )
        start = time.perf_counter()
        client.execute()
        whole = time.perf_counter() - start
    export, slowest, line = 0.0, 0.0, ""
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        took = _seconds(cell) or 0.0
        if "grader.export(" in cell.source:
            export = took
        elif took > slowest:
            slowest, line = took, cell.source.splitlines()[0][:50] if cell.source else ""
    return whole, export, slowest, line


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--names", nargs="*", default=list(ASSIGNMENTS))
    args = p.parse_args(argv)
    print(
        "| assignment | Run All (s) | export (s) | slowest other cell (s) | Run All, export with "
        "run_tests (s) | export with tests / without |"
    )
    print("|---|---|---|---|---|---|")
    for name in args.names:
        with_tests, without = [], []
        for _ in range(args.rounds):  # side by side: the two kinds interleaved in one run
            with_tests.append(run_once(name, True))
            without.append(run_once(name, False))
            print(f"{name}: {with_tests[-1][:3]} / {without[-1][:3]}", file=sys.stderr)
        ours = [statistics.median(r[k] for r in without) for k in range(3)]
        tested = [statistics.median(r[k] for r in with_tests) for k in range(2)]
        line = max(without, key=lambda r: r[2])[3]
        print(
            f"| {name} | {ours[0]:.1f} | {ours[1]:.2f} | {ours[2]:.1f} (`{line}`) | "
            f"{tested[0]:.1f} | {tested[1] / max(ours[1], 1e-3):.0f} |"
        )


if __name__ == "__main__":
    main()
