"""Time the site build: clean, no-change and one-page-edit rebuilds, for cache and force execution.

Works on a temporary copy of the project (``grader.site.copy_project``), never the real one. For
each execution mode it times a clean build, a rebuild with nothing changed, a rebuild after a text
edit of one page (both the median of ``--repeat`` runs), one after a code edit of that page, and
one after a change in ``book/kinlab/`` (which must re-execute every page). Prints a table and
writes it into ``benchmarks/README.md`` between its own markers, leaving the other sections alone.

Usage: ``python benchmarks/site_build.py [--root DIR] [--modes cache force] [--repeat N]
[--no-readme]``; ``python benchmarks/site_build.py page-weight [--root DIR] [--no-readme]`` reports
the bytes per page of the already built site (:func:`page_weights`) in its own README section.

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
from grader.site import build as site

EXERCISE_EXTENSION = ["grader.site.exercises"]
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
        # grader.site.exercises writes into the original repo: the copy keeps the views it has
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
            print(
                f"  {mode:5s} {name:32s} {rows[-1][1]:7.1f} s wall {rows[-1][2]:7.1f} s cpu "
                "(wall of each run: " + ", ".join(f"{x:.1f}" for x in wall) + ")",
                flush=True,
            )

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
    lines = [
        f"Site build of {pages} pages, {datetime.date.today()}, {os.cpu_count()} cores "
        f"(load average at the end {load}: the machine is shared), Python "
        f"{platform.python_version()}; wall seconds (CPU seconds of the build and its "
        "kernels), lower is better:",
        "",
        "| step | " + " | ".join(f"`{m}`" for m in modes) + " |",
        "|---|" + "---:|" * len(modes),
    ]
    for i, name in enumerate(steps):
        lines.append(
            f"| {re.sub(r' of .*', ' of one page', name)} | "
            + " | ".join(f"{results[m][i][1]:.1f} ({results[m][i][2]:.1f})" for m in modes)
            + " |"
        )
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
        write_section(
            "site_build",
            "## Site build (`benchmarks/site_build.py`)\n\n" + text + "\n\n" + NOTES,
            README,
        )
        print(f"\nwrote the site build section of {README}")
    return 0


NOTES = """\
What the rows mean: *clean* is a first build (every page executed); *no-change* and *text edit*
(a sentence appended to the largest page) are the medians of `--repeat` runs; *code edit* adds a
code cell to that page; *kinlab change* edits `book/kinlab/__init__.py`, which must re-execute
every page. The copy leaves out `grader.site.exercises` (it writes into the original repo), so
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


# ------------------------------------------------------------------------------- page weight

WEIGHT_START, WEIGHT_END = "<!-- page_weight:start -->", "<!-- page_weight:end -->"


def page_weights(html_dir, docnames):
    """Bytes a reader downloads for each page beyond the assets all pages share.

    That is the page's HTML (widget frames and their state are embedded in it) plus the local
    images it references (each once). JavaScript, CSS and fonts are the same for every page and
    cached after the first, so they are left out. Returns ``[(docname, html bytes, image bytes)]``,
    heaviest first.

    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     _ = (Path(tmp) / "a.png").write_bytes(b"x" * 10)
    ...     _ = (Path(tmp) / "p.html").write_text('<img src="a.png"><img src="a.png">')
    ...     page_weights(tmp, ["p"])
    [('p', 34, 10)]
    """
    html_dir = Path(html_dir)
    rows = []
    for name in docnames:
        page = html_dir / f"{name}.html"
        text = page.read_text(encoding="utf-8")
        images = {
            (page.parent / src).resolve()
            for src in re.findall(r'<img[^>]*\ssrc="([^"]+)"', text)
            if not src.startswith(("data:", "http:", "https:"))
        }
        rows.append(
            (name, page.stat().st_size, sum(f.stat().st_size for f in images if f.is_file()))
        )
    return sorted(rows, key=lambda row: -(row[1] + row[2]))


def page_weight_main(argv=None):
    """Report the page weights of an already built site (``python -m grader site`` first)."""
    p = argparse.ArgumentParser(description="page weights of the built site")
    p.add_argument("--root", type=Path, default=site.REPO, help="project whose _build/html to read")
    p.add_argument("--no-readme", action="store_true", help="print only, do not edit README.md")
    args = p.parse_args(argv)
    html = args.root / "_build" / "html"
    rows = page_weights(html, site.toc_pages(args.root))
    name, page, images = rows[0]
    lines = [
        f"Built site, {datetime.date.today()}: bytes per page beyond the shared JavaScript, "
        "CSS and fonts (HTML with its embedded widget frames, plus its own images). "
        f"Heaviest page: `{name}`, {(page + images) / 1e3:.0f} KB.",
        "",
        "| page | HTML (KB) | images (KB) | total (KB) |",
        "|---|---:|---:|---:|",
    ]
    lines += [f"| {n} | {h / 1e3:.0f} | {i / 1e3:.0f} | {(h + i) / 1e3:.0f} |" for n, h, i in rows]
    text = "\n".join(lines)
    print(text)
    if not args.no_readme:
        old = README.read_text() if README.is_file() else "# Benchmarks\n"
        section = (
            f"{WEIGHT_START}\n## Page weight (`benchmarks/site_build.py page-weight`)\n\n"
            f"{text}\n{WEIGHT_END}"
        )
        if WEIGHT_START in old and WEIGHT_END in old:
            new = re.sub(
                re.escape(WEIGHT_START) + ".*?" + re.escape(WEIGHT_END),
                lambda _: section,
                old,
                flags=re.S,
            )
        else:
            new = old.rstrip("\n") + "\n\n" + section + "\n"
        README.write_text(new)
    return 0


if __name__ == "__main__":
    sys.exit(page_weight_main(sys.argv[2:]) if sys.argv[1:2] == ["page-weight"] else main())
