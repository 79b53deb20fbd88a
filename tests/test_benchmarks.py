"""The kernel benchmark still runs, and every loop and oracle it times computes the kernel's numbers.

``benchmarks/solutions_kernels.py`` refuses to time an alternative that disagrees with the kernel
(``check_same``), so its smoke run is also a cross-check of the kernels against plain Python loops
and the oracles' per-object loops. No time is asserted.
"""

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
KERNELS = [
    "fk_2r",
    "rotz",
    "rot2d",
    "rpy",
    "integrate_odometry euler",
    "integrate_odometry midpoint",
    "integrate_odometry exact",
]


def test_kernel_benchmark_smoke_run():
    out = subprocess.run(
        [sys.executable, str(ROOT / "benchmarks" / "solutions_kernels.py"), "--quick"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert out.returncode == 0, out.stderr[-2000:]
    summary = out.stdout.split("### summary")[1]
    for name in KERNELS:
        ratios = r" \| [\d.]+" * 3  # x limit, x own-argument limit, x floor
        row = rf"^\| {re.escape(name)} \| [^|]+ \| [\d.,]+{ratios} \| (yes|no) \|$"
        assert re.search(row, summary, re.MULTILINE), f"no summary row for {name}:\n{summary}"


def test_page_weight_counts_html_and_its_own_images_once(monkeypatch):
    import doctest
    import importlib.util

    monkeypatch.syspath_prepend(str(ROOT / "benchmarks"))  # as a script sees its folder (_readme)
    spec = importlib.util.spec_from_file_location(
        "site_build", ROOT / "benchmarks" / "site_build.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    finder = doctest.DocTestFinder()
    tests = [t for t in finder.find(module.page_weights, globs=vars(module)) if t.examples]
    runner = doctest.DocTestRunner()
    for test in tests:
        runner.run(test)
    assert tests and runner.failures == 0 and runner.tries > 0
