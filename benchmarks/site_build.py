"""Time the site build: clean, no-change and one-page-edit rebuilds, for cache and force execution.

Works on a temporary copy of the project (``grader.site.copy_project``), never the real one. For
each execution mode it times a clean build, a rebuild with nothing changed, a rebuild after a text
edit of one page (both the median of ``--repeat`` runs), one after a code edit of that page, and
one after a change in ``book/kinlab/`` (which must re-execute every page). Prints a table and
writes it into ``benchmarks/README.md`` between its own markers, leaving the other sections alone.

Usage: ``python benchmarks/site_build.py [--root DIR] [--modes cache force] [--repeat N]
[--no-readme]``

The README section is written by ``benchmarks/_readme.py`` (shared by the benchmark scripts).
"""

import argparse
import datetime
import os
import platform
import re
import resource
import statistics
import sys
import tempfile
from pathlib import Path

from _readme import README, write_section
from grader import site

EXERCISE_EXTENSION = ["grader.site_exercises"]
EXTRA_CELL = "\n```{code-cell} python3\nbenchmark_edit = 1 + 1\n```\n"


def _set_mode(root, mode):
    config = root / "_config.yml"
    text, n = re.subn(r"(?m)^(\s*execute_notebooks:\s*)\S+", rf"\g<1>{mode}", config.read_text())
    if n != 1:
        raise SystemExit(f"{config}: expected one execute_notebooks line, found {n}")
    config.write_text(text)


def _largest_page(root):
    pages = [root / f"{name}.md" for name in site.toc_pages(root)]
    pages = [p for p in pages if p.is_file()]
    if not pages:
        raise SystemExit(f"{root}: no .md page in the toc to edit")
    return max(pages, key=lambda p: p.stat().st_size)


def _children_cpu():
    """User + system CPU seconds of all finished child processes (builds, kernels) so far."""
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def run_mode(source, mode, repeat=3):
    """Rows (step, seconds) for one execution mode; quick steps take the median of ``repeat``."""
    with tempfile.TemporaryDirectory(prefix=f"site-bench-{mode}-") as tmp:
        # grader.site_exercises writes into the original repo: the copy keeps the views it has
        root = site.copy_project(Path(tmp) / "proj", source, drop_extensions=EXERCISE_EXTENSION)
        _set_mode(root, mode)
        page = _largest_page(root)
        rows = []

        def step(name, times=1, before=lambda: None):
            wall, cpu = [], []
            for _ in range(times):
                before()
                used = _children_cpu()
                wall.append(site.build_site(root).seconds)
                cpu.append(_children_cpu() - used)
            rows.append((name, statistics.median(wall), statistics.median(cpu)))
            print(f"  {mode:5s} {name:32s} {rows[-1][1]:7.1f} s wall {rows[-1][2]:7.1f} s cpu "
                  "(wall of each run: " + ", ".join(f"{x:.1f}" for x in wall) + ")", flush=True)

        def text_edit():
            page.write_text(page.read_text() + "\n\nOne more sentence, for the benchmark.\n")

        def code_edit():
            page.write_text(page.read_text() + EXTRA_CELL)

        def kinlab_edit():
            kinlab = root / "book" / "kinlab" / "__init__.py"
            kinlab.write_text(kinlab.read_text() + "\n# benchmark edit\n")

        step("clean build")
        step("no-change rebuild", repeat)
        step(f"text edit of {page.stem}", repeat, text_edit)
        step(f"code edit of {page.stem}", 1, code_edit)
        step("kinlab change (all re-run)", 1, kinlab_edit)
        return rows, len(site.toc_pages(root))


def table(results, pages):
    modes = list(results)
    steps = [row[0] for row in results[modes[0]]]
    load = ", ".join(f"{x:.1f}" for x in os.getloadavg())
    lines = [f"Site build of {pages} pages, {datetime.date.today()}, {os.cpu_count()} cores "
             f"(load average at the end {load}: the machine is shared), Python "
             f"{platform.python_version()}; wall seconds (CPU seconds of the build and its "
             "kernels), lower is better:", "",
             "| step | " + " | ".join(f"`{m}`" for m in modes) + " |",
             "|---|" + "---:|" * len(modes)]
    for i, name in enumerate(steps):
        lines.append(f"| {re.sub(r' of .*', ' of one page', name)} | "
                     + " | ".join(f"{results[m][i][1]:.1f} ({results[m][i][2]:.1f})"
                                  for m in modes) + " |")
    return "\n".join(lines)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--root", type=Path, default=site.REPO, help="project to copy (default: repo)")
    p.add_argument("--modes", nargs="+", default=["cache", "force"], choices=["cache", "force"])
    p.add_argument("--repeat", type=int, default=3, help="runs of the quick steps (median)")
    p.add_argument("--no-readme", action="store_true", help="print only, do not edit README.md")
    args = p.parse_args(argv)
    results, pages = {}, 0
    for mode in args.modes:
        results[mode], pages = run_mode(args.root, mode, args.repeat)
    text = table(results, pages)
    print("\n" + text)
    if not args.no_readme:
        write_section("site_build", "## Site build (`benchmarks/site_build.py`)\n\n" + text
                      + "\n\n" + NOTES, README)
        print(f"\nwrote the site build section of {README}")
    return 0


NOTES = """\
What the rows mean: *clean* is a first build (every page executed); *no-change* and *text edit*
(a sentence appended to the largest page) are the medians of `--repeat` runs; *code edit* adds a
code cell to that page; *kinlab change* edits `book/kinlab/__init__.py`, which must re-execute
every page. The copy leaves out `grader.site_exercises` (it writes into the original repo), so
no row includes regenerating the exercises (otter assign, about a minute, only when a master or
the cases change).

Why `cache` (the configured mode) and not `force`: in both modes Sphinx re-reads only the pages
whose files changed, so neither mode by itself notices a change in `solutions/` or `book/kinlab/`
(the page is not re-read and its old output ships). `grader.site.build_site` therefore hashes
those folders and, when the hash changes, wipes the jupyter cache and rebuilds every page
(`--all`); the last row is that cost. With that in place, `cache` re-executes a page only when
its code cells change, while `force` re-executes every page it re-reads, so a text edit costs a
kernel run of the page. Tested in
`tests/test_site_build.py::test_dependency_change_refreshes_outputs`.

Every build also globs all files under the repo (sphinx-external-toc, for
`only_build_toc_files`), hidden folders excepted: keep big trees (npm installs, virtual
environments) out of the repo or in hidden folders. `npm ci` for the site assets runs in a
temporary folder for that reason (a `node_modules` of 12,000 files cost about 9 s a build)."""


if __name__ == "__main__":
    sys.exit(main())
