"""The site on a phone: Lighthouse (mobile) and axe-core on every page, before and after a change.

Serves a built site's HTML from 127.0.0.1 with gzip, as any static host does, and measures each
page with Lighthouse 12 (its default mobile emulation: simulated slow 4G, 4x slower CPU, a
412 px Moto G Power screen; Debian's Chromium) and, at 390 x 844 in Chromium driven by
Playwright, with axe-core 4.14 and a count of display equations and code blocks wider than their
box. Lighthouse also runs with its desktop preset for the layout shift. The audit tools are
pinned in ``benchmarks/page_speed_tools/package-lock.json`` and installed with ``npm ci`` into
``.page-speed-tools/`` (hidden: Jupyter Book globs every visible file of the repo).

With ``--before DIR`` (the HTML folder of another build, e.g. of an older commit) both sites are
measured side by side, page after page, so that the load of the shared machine hits both alike,
and the table goes into ``benchmarks/README.md`` (without ``--before`` it is only printed). The
raw numbers go to ``_build/page-speed.json``.

Usage: ``python benchmarks/page_speed.py [--site DIR] [--before DIR] [--pages DOC ...]
[--no-desktop] [--no-readme] [--from-raw]`` (``--site`` defaults to building this repo's site).
A "before" site of an older commit, built with this venv (``PYTHONPATH`` puts that tree's
packages first, and its own ``grader.site.exercises`` then accepts it)::

    git worktree add /tmp/before 9b1a151
    (cd /tmp/before && PYTHONPATH=/tmp/before:/tmp/before/book python -m grader site)
    python benchmarks/page_speed.py --before /tmp/before/_build/html

>>> _arrow([26.0, 81.0], "{:.0f}")
'26 → **81**'
>>> _arrow([None, 3.5], "{:.1f}")
'3.5'
"""

import argparse
import functools
import gzip
import hashlib
import http.server
import io
import json
import os
import statistics
import subprocess
import sys
import tempfile
import threading
from pathlib import Path

from _readme import write_section
from grader.site import build as site
from grader.site.browser import CHROMIUM_ARGS, ensure_chromium
from grader.site.html import READ_ALL_MATH_JS, WIDE_BLOCKS_JS

TOOLS_SPEC = Path(__file__).with_name("page_speed_tools")  # package.json, package-lock.json
TOOLS = site.REPO / ".page-speed-tools"
RAW = site.REPO / "_build" / "page-speed.json"
PHONE = {"width": 390, "height": 844}
# Files a static host serves compressed (fonts and PNGs are compressed already).
COMPRESSED = (".html", ".js", ".css", ".json", ".svg", ".txt", ".inv", ".map", ".xml")
AUDITS = {
    "lcp": "largest-contentful-paint",
    "fcp": "first-contentful-paint",
    "tbt": "total-blocking-time",
    "cls": "cumulative-layout-shift",
    "bytes": "total-byte-weight",
}


def install_tools():
    """``npm ci`` Lighthouse and axe-core into ``.page-speed-tools`` unless already there."""
    lock = TOOLS_SPEC / "package-lock.json"
    digest = hashlib.sha256(lock.read_bytes()).hexdigest()
    stamp = TOOLS / ".stamp"
    if stamp.is_file() and stamp.read_text().strip() == digest:
        return TOOLS / "node_modules"
    TOOLS.mkdir(exist_ok=True)
    modules = site.npm_ci(TOOLS_SPEC, TOOLS)
    stamp.write_text(digest + "\n")
    return modules


class GzipHandler(http.server.SimpleHTTPRequestHandler):
    """Static files, text types gzip-compressed when the client accepts it (as static hosts do)."""

    _cache = {}

    def log_message(self, *args):
        pass

    def end_headers(self):
        self.send_header("Cache-Control", "max-age=600")  # what GitHub Pages sends
        super().end_headers()

    def send_head(self):
        path = self.translate_path(self.path)
        if (
            not os.path.isfile(path)
            or not path.endswith(COMPRESSED)
            or "gzip" not in self.headers.get("Accept-Encoding", "")
        ):
            return super().send_head()
        key = (path, os.stat(path).st_mtime_ns)
        if key not in self._cache:
            self._cache[key] = gzip.compress(Path(path).read_bytes(), compresslevel=6)
        body = self._cache[key]
        self.send_response(200)
        self.send_header("Content-Type", self.guess_type(path))
        self.send_header("Content-Encoding", "gzip")
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Vary", "Accept-Encoding")
        self.end_headers()
        return io.BytesIO(body)


def serve(folder):
    """Serve ``folder`` on 127.0.0.1 in a thread; returns (server, base URL)."""
    handler = functools.partial(GzipHandler, directory=str(folder))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server, f"http://127.0.0.1:{server.server_address[1]}/"


def lighthouse(modules, url, preset=None, tries=3):
    """Lighthouse on ``url``: scores (0-100), metrics and the failed accessibility audits.

    A run that yields no score (Lighthouse could not read its trace, which happens on a loaded
    machine) is tried again, up to ``tries`` runs.
    """
    for _ in range(tries - 1):
        result = _lighthouse_once(modules, url, preset)
        if None not in result.values():
            return result
    return _lighthouse_once(modules, url, preset)


def _lighthouse_once(modules, url, preset):
    with tempfile.TemporaryDirectory(prefix="lighthouse-") as tmp:
        out = Path(tmp) / "report.json"
        cmd = [
            "node",
            str(modules / "lighthouse" / "cli" / "index.js"),
            url,
            "--quiet",
            "--output=json",
            f"--output-path={out}",
            "--only-categories=performance,accessibility,seo",
            "--chrome-flags=" + " ".join(["--headless=new", *CHROMIUM_ARGS]),
        ]
        if preset:
            cmd.append(f"--preset={preset}")
        env = dict(os.environ, CHROME_PATH=ensure_chromium())
        done = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=600, cwd=tmp)
        if done.returncode or not out.is_file():
            raise RuntimeError(
                f"lighthouse {url} failed ({done.returncode}):\n"
                + (done.stdout + done.stderr)[-2000:]
            )
        report = json.loads(out.read_text())
    audits, cats = report["audits"], report["categories"]
    result = {
        name: None if cat["score"] is None else cat["score"] * 100 for name, cat in cats.items()
    }
    result.update({key: audits[aid].get("numericValue") for key, aid in AUDITS.items()})
    result["requests"] = len(audits["network-requests"]["details"]["items"])
    result["failed"] = sorted(
        ref["id"]
        for name in ("accessibility", "seo")
        for ref in cats[name]["auditRefs"]
        if ref["weight"] > 0 and audits[ref["id"]]["score"] == 0
    )
    return result


PHONE_JS = """async () => {
  // a reader scrolling down the page: lazily loaded figures load on the way
  for (let y = 0; y < document.body.scrollHeight; y += 400) {
    window.scrollTo(0, y);
    await new Promise(r => setTimeout(r, 60));
  }
  const views = document.querySelectorAll(
      'script[type="application/vnd.jupyter.widget-view+json"]').length;
  for (let i = 0; i < 200; i++) {
    if (document.querySelectorAll('.widget-subarea .jupyter-widgets').length >= views) break;
    await new Promise(r => setTimeout(r, 100));
  }
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) await MathJax.startup.promise;
  window.scrollTo(0, 0);
}"""


# Every layout shift of the page from its start, flagged as after input or not (Chrome flags all
# shifts after an emulated viewport so, which Lighthouse counts only within its first 500 ms).
SHIFTS_INIT_JS = """window.kinlabShifts = 0;
new PerformanceObserver(list => list.getEntries().forEach(e => { window.kinlabShifts += e.value; }))
  .observe({type: 'layout-shift', buffered: true});"""
MATH_DONE_JS = (  # math-fit.js is done (a site without it: MathJax is enough)
    "() => !document.querySelector('script[src*=\"math-fit.js\"]') "
    "|| !(window.MathJax && MathJax.startup) "
    "|| document.documentElement.dataset.mathFit === 'done'"
)


def on_phone(browser, modules, url):
    """Layout shift until the math is typeset, axe-core violations and too-wide equations/code
    of ``url`` at 390 x 844."""
    page = browser.new_page(viewport=PHONE)
    try:
        page.add_init_script(SHIFTS_INIT_JS)
        page.goto(url, wait_until="load")
        page.wait_for_function(MATH_DONE_JS)
        page.wait_for_timeout(500)
        shift = page.evaluate("window.kinlabShifts")
        page.evaluate(PHONE_JS)
        page.evaluate(READ_ALL_MATH_JS)  # math a quick scroll passed by (put in place lazily)
        page.wait_for_function(MATH_DONE_JS)
        result = page.evaluate(WIDE_BLOCKS_JS)
        result["phone_shift"] = shift
        result["wide_equations"] = len(result["wide_equations"])
        result["wide_code"] = len(result["wide_code"])
        page.add_script_tag(path=str(modules / "axe-core" / "axe.min.js"))
        violations = page.evaluate(
            "() => axe.run(document, {resultTypes: ['violations']})"
            ".then(r => r.violations.map(v => [v.id, v.nodes.length]))"
        )
    finally:
        page.close()
    result["axe"] = sorted(f"{rule} ({n})" for rule, n in violations)
    return result


def measure(sites, pages, desktop=True):
    """{label: {page: numbers}} for every site (label -> HTML folder), page after page."""
    from playwright.sync_api import sync_playwright

    modules = install_tools()
    servers = {label: serve(folder) for label, folder in sites.items()}
    results = {label: {} for label in sites}
    RAW.parent.mkdir(exist_ok=True)
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=ensure_chromium(), args=CHROMIUM_ARGS)
            for doc in pages:
                for label, (_, base) in servers.items():
                    url = f"{base}{doc}.html"
                    print(f"page_speed: {label} {doc}", file=sys.stderr, flush=True)
                    numbers = lighthouse(modules, url)
                    if desktop:
                        numbers["desktop_cls"] = lighthouse(modules, url, "desktop")["cls"]
                    numbers.update(on_phone(browser, modules, url))
                    results[label][doc] = numbers
                    RAW.write_text(json.dumps(results, indent=1) + "\n")  # so far
            browser.close()
    finally:
        for server, _ in servers.values():
            server.shutdown()
            server.server_close()
    return results


def _arrow(values, fmt):
    """'before → **after**' (after in bold), or just the one value measured."""
    shown = [fmt.format(v) for v in values if v is not None]
    if len(shown) == 2:
        return f"{shown[0]} → **{shown[1]}**"
    return shown[0] if shown else "-"


COLUMNS = [  # header, key, format, scale
    ("performance", "performance", "{:.0f}", 1),
    ("LCP (s)", "lcp", "{:.1f}", 1e-3),
    ("TBT (ms)", "tbt", "{:.0f}", 1),
    ("CLS", "cls", "{:.3f}", 1),
    ("all shifts at 390 px", "phone_shift", "{:.3f}", 1),
    ("total KB", "bytes", "{:.0f}", 1 / 1024),
    ("requests", "requests", "{:.0f}", 1),
    ("accessibility", "accessibility", "{:.0f}", 1),
    ("SEO", "seo", "{:.0f}", 1),
    ("desktop CLS", "desktop_cls", "{:.3f}", 1),
]


def table(results, pages):
    labels = list(results)
    columns = [
        c
        for c in COLUMNS
        if any(results[label][doc].get(c[1]) is not None for label in labels for doc in pages)
    ]
    head = ["page"] + [c[0] for c in columns] + ["wide equations", "wide code", "axe"]
    lines = ["| " + " | ".join(head) + " |", "|---|" + "---:|" * (len(head) - 2) + "---|"]
    for doc in pages:
        rows = [results[label][doc] for label in labels]
        cells = [f"`{doc}`"]
        for _, key, fmt, scale in columns:
            vals = [r.get(key) for r in rows]
            cells.append(_arrow([v * scale if v is not None else None for v in vals], fmt))
        for key, total in (("wide_equations", "equations"), ("wide_code", "code")):
            cells.append(" → ".join(f"{r[key]}/{r[total]}" for r in rows))
        cells.append(" → ".join(", ".join(r["axe"]) or "none" for r in rows))
        lines.append("| " + " | ".join(cells) + " |")
    if len(labels) == 2:
        lines.append("")
        for key, name in (("performance", "performance"), ("accessibility", "accessibility")):
            for label in labels:
                vals = [
                    results[label][doc][key]
                    for doc in pages
                    if results[label][doc][key] is not None
                ]
                lines.append(
                    f"- {name} of `{label}`: min {min(vals):.0f}, median "
                    f"{statistics.median(vals):.0f} over {len(vals)} pages"
                )
    for label in labels:
        failed = sorted({a for doc in pages for a in results[label][doc]["failed"]})
        lines.append(
            f"- Lighthouse accessibility and SEO audits failed on some page of "
            f"`{label}`: {', '.join(failed) or 'none'}"
        )
    return "\n".join(lines)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--site", type=Path, help="HTML folder to measure (default: build this repo)")
    p.add_argument("--before", type=Path, help="HTML folder of another build to compare with")
    p.add_argument("--label", default="after", help="name of --site in the table")
    p.add_argument("--before-label", default="before", help="name of --before in the table")
    p.add_argument(
        "--pages", nargs="+", help="docnames (default: every page of the toc, genindex and search)"
    )
    p.add_argument("--no-desktop", action="store_true", help="skip the desktop run (layout shift)")
    p.add_argument("--no-readme", action="store_true", help="print only, do not edit README.md")
    p.add_argument(
        "--from-raw",
        action="store_true",
        help=f"measure nothing: make the table again from {RAW.name}",
    )
    args = p.parse_args(argv)
    if args.from_raw:
        results = json.loads(RAW.read_text())
        pages = list(next(iter(results.values())))
    else:
        html = args.site or site.build_site().html
        sites = ({args.before_label: args.before} if args.before else {}) | {args.label: html}
        for folder in sites.values():
            if not (Path(folder) / "genindex.html").is_file():
                raise SystemExit(
                    f"{folder} is not the HTML folder of a built site (no genindex.html)"
                )
        pages = args.pages or site.toc_pages() + ["genindex", "search"]
        results = measure(sites, pages, desktop=not args.no_desktop)
    text = table(results, pages)
    print("\n" + text)
    if len(results) == 2 and not args.no_readme:
        write_section(
            "page_speed",
            "## Page speed on a phone (`benchmarks/page_speed.py`)\n\n" + NOTES + "\n\n" + text,
        )
        print("\nwrote the page speed section of benchmarks/README.md")
    return 0


NOTES = """\
Lighthouse 12.2.3 with its default mobile settings (simulated slow 4G: 150 ms round trip,
1.6 Mbit/s; 4x CPU slowdown; Moto G Power screen) and, unless `--no-desktop`, its desktop preset
for the layout shift; Debian's Chromium, headless; the site served from 127.0.0.1 with gzip. The
phone columns come from Chromium at 390 x 844: *all shifts at 390 px* is the sum of every layout
shift from the start until the math is typeset and fitted (what a reader sees jump; Lighthouse's
CLS leaves out the shifts Chrome flags as following input, which after an emulated viewport it
does to all but those within 500 ms of it, so a page done sooner can score worse for the same
jump); then, after scrolling down the page once and then to each equation still waiting (so
that lazily loaded widgets and lazily typeset math are in), *wide equations*, *wide code*
(display equations and `pre` blocks wider than their box, out of all) and *axe* (axe-core 4.14.1
violations with their node counts). One run per page; the two sites are measured in turn, page
by page. Lighthouse simulates the slow network and CPU from what it observes, so a loaded
machine (the 2 cores here are shared by several builds) raises TBT and lowers the performance
score of both sites alike: compare the two columns, not the numbers with another day's. Its
simulated first paint counts every request that started before the observed one: the theme's
156 KB icon font, or MathJax's script when it ran before the first paint, put it at about 2.7 s
or 1.8 s from one run to the next of the same page (a score moves by about 10); the icon font is
now cut to the 28 icons the site shows (2.8 KB) and MathJax no longer loads with the page.

What the site does (grader/site/html.py, fonts.py, math.py, book/_static/
widgets-loader.js, math-fit.js, site.css, grader/site/assets): no script blocks the first paint
(all deferred but the tiny `documentation_options.js`; the theme's 540 KB `fontawesome.js`
dropped, its stylesheet draws the same icons, from its fonts cut to those icons); the widget
state (`<page>.widgets.js`, 16-colour PNG frames) and code
(RequireJS and the 3.6 MB html-manager) load only when a reader comes within 200 px of a widget,
which shows its first picture meanwhile, in the space the widget takes; images carry their size;
every page has a meta description. The math is typeset when the site is built (MathJax 3 in
Node.js: CommonHTML and its MathML for screen readers): about the first screen's math in the
page, the rest as script text that math-fit.js puts in place a screen ahead of the reader (4
per task); display equations fit a phone by the build's stylesheet alone (container queries from
the widths MathJax computes: broken into lines, or scaled down), so nothing is measured and
nothing jumps. MathJax itself (1.1 MB) loads only when a reader opens the context menu on an
equation (its menu, zoom, speech explorer). In the browser, typesetting had cost the math
chapters most of their blocking time: about a second of a phone's CPU on rotations (evaluating
MathJax, then typesetting the first screen), and the paragraphs reflowed when typeset math
replaced the raw TeX."""


if __name__ == "__main__":
    sys.exit(main())
