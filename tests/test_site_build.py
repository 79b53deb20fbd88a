"""The site build: passes under -W, ships no stale output and no source, loads nothing external.

The session fixture builds the real site into ``_build/`` (incremental after the first time). The
stale-output and notebook-error tests build a one-page copy of the project in a temporary folder.
"""

import json
import os
import re
import shutil
import subprocess
import sys
import time
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pytest

from grader.site import build as site
from grader.bank import ASSIGNMENTS
from grader.site.exercises import view_paths
from grader.site.html import read_widget_state

pytestmark = pytest.mark.slow

PAGE_HEADER = """---
jupytext:
  text_representation:
    extension: .md
    format_name: myst
kernelspec:
  display_name: Python 3
  language: python
  name: python3
---
"""


@pytest.fixture(scope="session")
def built(site_built):
    """The real site, built once per session with ``build_site`` (-W), in the session's build."""
    return site_built


def _one_page_project(tmp_path, body):
    """A copy of the project whose toc holds a single page ``book/probe.md`` with ``body``."""
    root = site.copy_project(tmp_path / "proj", drop_extensions=["grader.site.exercises"])
    (root / "_toc.yml").write_text("format: jb-book\nroot: book/probe\n")
    (root / "book" / "probe.md").write_text(PAGE_HEADER + body)
    return root


class _Tags(HTMLParser):
    """Collects (tag, attribute, value) for script src, link href and img src."""

    WANTED = {"script": "src", "link": "href", "img": "src"}

    def __init__(self):
        super().__init__()
        self.found = []

    def handle_starttag(self, tag, attrs):
        attr = self.WANTED.get(tag)
        for name, value in attrs:
            if name == attr and value is not None:
                self.found.append((tag, name, value))


def _html_files(html):
    return sorted(Path(html).rglob("*.html"))


def test_build_passes_with_warnings_as_errors(built):
    assert built.html.is_dir()
    for docname in site.toc_pages():
        assert (built.html / f"{docname}.html").is_file(), f"no page for toc entry {docname}"
    assert re.search(r"WARNING: ", built.log) is None, "the build logged Sphinx warnings"


def test_no_page_shows_an_error_or_a_warning_of_its_code(built):
    """A figure cell whose drawing fails inside matplotlib (a mathtext error) prints a traceback to
    stderr and still 'succeeds' under -W: no page may show such output."""
    for page in _html_files(built.html):
        text = page.read_text(encoding="utf-8")
        shown = re.findall(r'class="output (?:stderr|traceback)[^"]*"', text)
        assert shown == [], f"{page.name}: an error or warning output on the page: {shown[:2]}"
        assert "Traceback (most recent call last)" not in text, f"{page.name}: a traceback"


def test_site_has_only_toc_pages(built):
    """No master notebook, no stray file becomes a page: only the toc and Sphinx's own pages."""
    pages = {
        p.relative_to(built.html).with_suffix("").as_posix()
        for p in _html_files(built.html)
        if "_static" not in p.parts
    }
    assert pages == set(site.toc_pages()) | {"index", "genindex", "search"}


def test_no_sources_published(built):
    html = built.html
    assert not (html / "_sources").exists()
    sources = [
        p
        for p in html.rglob("*")
        if p.suffix in (".ipynb", ".md", ".py", ".txt") and "_static" not in p.parts
    ]
    assert sources == [], f"source files in the site: {sources[:5]}"
    for page in _html_files(html):
        text = page.read_text(encoding="utf-8")
        links = re.findall(r'href="([^"#?]+\.(?:ipynb|md|py))[?#"]', text)
        assert links == [], f"{page} links to sources: {links[:3]}"
        assert "btn-download-source" not in text and "download-source-button" not in text
        launch = re.findall(r"launch-buttons|binderhub|mybinder|colab\.research|thebe", text, re.I)
        assert launch == [], f"{page} has launch machinery: {launch[:3]}"


def test_no_external_urls_in_pages(built):
    """Every script, stylesheet and image comes from the site itself."""
    bad = []
    for page in _html_files(built.html):
        tags = _Tags()
        tags.feed(page.read_text(encoding="utf-8"))
        for tag, attr, value in tags.found:
            if re.match(r"^\s*(https?:)?//", value, re.I):
                bad.append(f"{page.relative_to(built.html)}: <{tag} {attr}={value}>")
    assert bad == [], "\n".join(bad[:10])


def test_no_external_urls_in_stylesheets(built):
    """No CSS pulls fonts or icons from a CDN (@import or url() to http(s))."""
    bad = []
    for css in built.html.rglob("*.css"):
        text = css.read_text(encoding="utf-8", errors="replace")
        text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)  # comments may name a CDN
        for url in re.findall(r"(?:url\(|@import\s+)\s*['\"]?((?:https?:)?//[^'\")\s]+)", text):
            bad.append(f"{css.relative_to(built.html)}: {url}")
    assert bad == [], "\n".join(bad[:10])


def test_offline_assets_are_served(built):
    static = built.html / "_static"
    for rel in (
        "vendor/mathjax/tex-chtml.js",
        "vendor/requirejs/require.js",
        "vendor/html-manager/embed-amd.js",
        "widgets-config.js",
        "mathjax2-bridge.js",
        "widgets-loader.js",
        "math-fit.js",
        "site.css",
        "math.css",
        "vendor/mathjax/output/chtml/fonts/woff-v2/MathJax_Main-Regular.woff",
        "frames3d.js",
        "vendor/three/three.module.min.js",
        "vendor/three/three.core.min.js",
        "vendor/three/OrbitControls.js",
        "vendor/three/LICENSE",
    ):
        assert (static / rel).is_file(), rel
    assert list((static / "vendor" / "html-manager").glob("*.woff2")), "html-manager fonts missing"


def test_widgets_are_embedded_and_kernel_free(built):
    """Widget pages carry their state; their controls drive the figures by jslink (no kernel).

    The state lives in ``<page>.widgets.js`` (loaded with the widget code when a reader nears a
    widget), not in the page: each widget shows its first picture meanwhile.
    """
    widget_pages = 0
    for page in _html_files(built.html):
        text = page.read_text(encoding="utf-8")
        views = text.count("application/vnd.jupyter.widget-view+json")
        if not views:
            continue
        widget_pages += 1
        assert "application/vnd.jupyter.widget-state+json" not in text, (
            f"{page}: the widget state is in the page"
        )
        state_file = page.with_name(page.stem + ".widgets.js")
        assert f'data-state="{state_file.name}"' in text, f"{page}: the loader misses its state"
        models = read_widget_state(state_file)["state"]
        names = {m["model_name"] for m in models.values()}
        assert "LinkModel" in names, f"{page}: widgets without jslink cannot move without a kernel"
        views_ids = [
            json.loads(v)["model_id"]
            for v in re.findall(
                r'<script type="application/vnd.jupyter.widget-view\+json">(.*?)</script>', text
            )
        ]
        assert all(v in models for v in views_ids), f"{page}: a view without its model"
        posters = re.findall(r'<img [^>]*class="jupyter-widget kinlab-poster"[^>]*>', text)
        assert len(posters) == views, f"{page}: {views} widgets, {len(posters)} posters"
        assert all('alt="' in p and 'height="' in p for p in posters), posters[0][-300:]
    assert widget_pages >= 1, "no page of the site has a widget"


def test_3d_views_ship_numbers_and_load_their_script(built):
    """Pages with a 3D view (kinlab.view3d) load frames3d.js, deferred; others do not. A view
    is numbers and words: frames, points and lines of each state, no code; a figure's view
    names a picture of the page, its poster."""
    found = {}
    for page in _html_files(built.html):
        text = page.read_text(encoding="utf-8")
        sources = re.findall(
            r'<script type="application/json" class="kinlab-3d"'
            r'(?: data-poster="([^"]*)")?>(.*?)</script>',
            text,
            re.S,
        )
        loads = re.findall(r"<script\b[^>]*frames3d\.js[^>]*>", text)
        if not sources:
            assert loads == [], f"{page}: frames3d.js without a 3D view"
            continue
        found[page.relative_to(built.html).as_posix()] = len(sources)
        assert len(loads) == 1 and "defer" in loads[0], f"{page}: {loads}"
        for poster, raw in sources:
            data = json.loads(raw)
            assert set(data) <= {
                "label",
                "titles",
                "controls",
                "initial",
                "camera",
                "centre",
                "extent",
                "states",
                "width",
                "aspect",
                "cols",
                "rows",
                "poster",
            }
            assert len(data["states"]) == max(1, int(np.prod(data["controls"] or [1])))
            for state in data["states"]:
                for item in (i for panel in state["panels"] for i in panel):
                    assert item["kind"] in ("frame", "point", "line"), item
                    assert all(
                        isinstance(v, (int, float))
                        for k in ("R", "o", "p", "a", "b")
                        for v in item.get(k, [])
                    ), item
            assert "def " not in raw and "import " not in raw
            if poster:
                assert f'id="{poster}"' in text, f"{page}: no figure {poster} for its view"
    assert found == {
        "book/03-rotations/rotations.html": 5,
        "book/04-transforms/transforms.html": 1,
    }, found


def _pages(html):
    """(name, text) of every page of the site but the root redirect (index.html)."""
    for page in _html_files(html):
        text = page.read_text(encoding="utf-8")
        if "_static" not in page.parts and "</head>" in text:
            yield page.relative_to(html), text


def _head(text):
    return text[: text.index("</head>")]


def test_no_script_blocks_the_first_paint(built):
    """Every script of a page's <head> with a src is deferred (but the tiny options file)."""
    pages = list(_pages(built.html))
    assert len(pages) >= len(site.toc_pages())
    for name, text in pages:
        head = _head(text)
        blocking = [
            tag
            for tag in re.findall(r"<script\b[^>]*\bsrc=[^>]*>", head)
            if not re.search(r"\b(defer|async)\b", tag) and "documentation_options.js" not in tag
        ]
        assert blocking == [], f"{name}: {blocking}"
        assert "embed-amd.js" not in head and "require.js" not in head, (
            f"{name}: the widget code loads with the page, not when a widget is near"
        )


MATH_ELEMENT = re.compile(
    r'<(span|div) class="math notranslate nohighlight"([^>]*)>(.*?)</\1>', re.S
)


def test_math_is_typeset_by_the_build(built):
    """Every math element carries MathJax's CommonHTML and MathML (in the page, or as script
    text math-fit.js puts in place) and its TeX; no page loads MathJax; every font the math
    stylesheet names is served."""
    math_pages = 0
    for name, text in _pages(built.html):
        assert not re.search(r'<script[^>]*\bsrc="[^"]*tex-chtml\.js', text), (
            f"{name} loads MathJax with the page"
        )
        found = MATH_ELEMENT.findall(text)
        if not found:
            continue
        math_pages += 1
        assert "_static/math.css" in _head(text), f"{name}: no math.css"
        for _tag, attrs, content in found:
            assert 'data-tex="' in attrs, f"{name}: a math element without its TeX: {attrs}"
            assert "<mjx-container" in content and "<mjx-assistive-mml" in content, (
                f"{name}: math not typeset by the build: {content[:120]}"
            )
            shown = re.sub(r'<span class="eqno">.*?</span>', "", content, flags=re.S).lstrip()
            assert (
                shown.startswith("<mjx-container")
                or '<script type="text/html" class="kinlab-math">' in shown
            ), f"{name}: {shown[:120]}"
    assert math_pages >= 6, f"only {math_pages} pages with math"
    css = (built.html / "_static" / "math.css").read_text(encoding="utf-8")
    fonts = re.findall(r'url\("([^"]+)"\)', css)
    assert fonts and all((built.html / "_static" / f).is_file() for f in fonts), fonts[:3]
    assert "@container" in css and "container-type: inline-size" in css


def test_tex_error_fails_the_build(tmp_path):
    """A TeX error (an undefined macro too) stops the build and names the page and the TeX."""
    root = _one_page_project(tmp_path, "# Probe\n\nA formula $\\notamacro{x} + 1$ here.\n")
    with pytest.raises(site.SiteBuildError, match=r"probe\.html: TeX error in .*notamacro"):
        site.build_site(root)


def test_pages_have_descriptions_sized_images_and_named_toggles(built):
    """A meta description; width and height on every image; no unnamed sidebar <summary>."""
    for name, text in _pages(built.html):
        found = re.search(r'<meta name="description" content="([^"]{30,})"', _head(text))
        assert found, f"{name}: no meta description of 30 characters or more"
        assert "\\(" not in found.group(1), f"{name}: TeX in the description {found.group(1)}"
        unsized = [
            tag[:120]
            for tag in re.findall(r"<img\b[^>]*>", text)
            if not ("width=" in tag and "height=" in tag)
        ]
        assert unsized == [], f"{name}: images without a size: {unsized[:2]}"
        figures = re.findall(
            r'(<a [^>]*href="([^"]+)">)?<img [^>]*src="([^"]*_images/[^"]+)"', text
        )
        unlinked = [src for link, href, src in figures if href != src]
        assert unlinked == [], f"{name}: figures without a full-size link: {unlinked[:2]}"
        unnamed = re.findall(r"<summary>(?:(?!</summary>).)*?</summary>", text, re.S)
        unnamed = [s for s in unnamed if not re.sub(r"<[^>]+>", "", s).strip()]
        assert unnamed == [], f"{name}: {len(unnamed)} <summary> without a name"
        fields = re.findall(r'<button class="btn search-button-field[^>]*>', text)
        assert fields and not any("aria-label" in b for b in fields), (
            f"{name}: the search field's name (aria-label) does not match its visible text"
        )


def test_vendor_assets_is_idempotent(built):
    start = time.perf_counter()
    assert site.vendor_assets() is False  # the session build vendored already: nothing to do
    assert time.perf_counter() - start < 1.0


def test_dependency_change_refreshes_outputs(tmp_path):
    """A change in book/kinlab/ re-executes pages whose code cells did not change.

    Also shows the problem is real: plain ``jupyter-book build`` (cache mode) keeps the old output.
    """
    root = _one_page_project(
        tmp_path,
        "# Probe\n\n```{code-cell} python3\n"
        "from kinlab._probe import VALUE\n"
        "print('value=' + VALUE)\n```\n",
    )
    probe = root / "book" / "kinlab" / "_probe.py"
    page = root / "_build" / "html" / "book" / "probe.html"

    probe.write_text('VALUE = "alpha"\n')
    first = site.build_site(root)
    assert first.refreshed and "value=alpha" in page.read_text()

    probe.write_text('VALUE = "beta"\n')
    plain = subprocess.run(
        [
            sys.executable,
            "-c",
            "from jupyter_book.cli.main import main; main()",
            "build",
            str(root),
            "-q",
        ],
        cwd=root,
        capture_output=True,
        text=True,
        env=_env(root),
    )
    assert plain.returncode == 0, plain.stdout + plain.stderr
    assert "value=alpha" in page.read_text(), "plain jupyter-book should ship the old output"

    second = site.build_site(root)
    assert second.refreshed
    assert "value=beta" in page.read_text() and "value=alpha" not in page.read_text()

    third = site.build_site(root)  # nothing changed: no refresh
    assert not third.refreshed and "value=beta" in page.read_text()


def _env(root):
    return dict(os.environ, PYTHONPATH=os.pathsep.join([str(root), str(root / "book")]))


def test_static_change_reaches_the_site(tmp_path):
    """Sphinx copies _static only when a page is outdated; build_site must notice a script edit."""
    root = _one_page_project(tmp_path, "# Probe\n\nJust text.\n")
    site.build_site(root)
    script = root / "book" / "_static" / "mathjax2-bridge.js"
    script.write_text(script.read_text() + "\n/* edited by the test */\n")
    site.build_site(root)
    served = root / "_build" / "html" / "_static" / "mathjax2-bridge.js"
    assert served.read_text().endswith("/* edited by the test */\n")


@pytest.mark.parametrize(
    "code, message",
    [
        ("raise RuntimeError('boom in probe')", "boom in probe"),
        ("import sys\nprint('a warning', file=sys.stderr)", "stderr was found in the cell outputs"),
    ],
    ids=["exception", "stderr"],
)
def test_notebook_problem_fails_the_build(tmp_path, code, message):
    """An error in a page, or stderr in its output (a warning shown to readers), fails the build."""
    root = _one_page_project(tmp_path, f"# Broken\n\n```{{code-cell}} python3\n{code}\n```\n")
    with pytest.raises(site.SiteBuildError, match=message):
        site.build_site(root)


def test_virtual_environment_in_the_repo_is_not_read(tmp_path):
    """CI creates .venv inside the clone; its Markdown files must not become (warning) pages."""
    root = _one_page_project(tmp_path, "# Probe\n\nJust text.\n")
    for i in range(20):
        junk = root / ".venv" / "lib" / f"pkg{i % 4}" / f"README{i}.md"
        junk.parent.mkdir(parents=True, exist_ok=True)
        junk.write_text("# Not a page\n\n```{code-cell} python3\nraise SystemExit\n```\n")
    done = site.build_site(root)
    assert not list(done.html.rglob("README*.html"))


def test_missing_config_is_a_clear_error(tmp_path):
    with pytest.raises(site.SiteBuildError, match="no _config.yml"):
        site.build_site(tmp_path)


def test_another_checkout_is_refused_by_the_exercise_extension(tmp_path):
    """Building a second checkout with this checkout's grader would put our exercises in its site."""
    root = site.copy_project(tmp_path / "other")  # keeps grader.site.exercises in _config.yml
    shutil.rmtree(root / "grader")  # a book without a grader of its own: this one's is imported
    before = {p: p.stat().st_mtime_ns for n in ASSIGNMENTS for p in view_paths(n) if p.exists()}
    done = subprocess.run(
        [str(Path(sys.executable).with_name("jupyter-book")), "build", str(root), "-W", "-q"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
    )
    assert done.returncode != 0
    assert (
        f"the book in {root} is built with the grader package of {site.REPO}"
        in done.stdout + done.stderr
    ), (done.stdout + done.stderr)[-2000:]
    after = {p: p.stat().st_mtime_ns for p in before}
    assert after == before, "the exercises of this checkout were rewritten"
