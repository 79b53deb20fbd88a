"""Sphinx extension: the site's math typeset when the site is built, not in the reader's browser.

Typesetting in the browser cost a phone about a second of blocked CPU on a math chapter
(evaluating MathJax's 1.1 MB script, then typesetting the first screen), and the paragraphs
jumped when the typeset math replaced the raw TeX. So:

- every page with math loses its MathJax script and gets ``_static/math.css`` instead (the
  CommonHTML styles, MathJax's fonts and the rules that fit each display equation to its box);
  ``book/_static/math-fit.js`` gets the script's path (``data-mathjax``) and loads MathJax only
  when a reader opens the context menu on an equation (or a widget label has TeX);
- when the build is finished, ``grader/site/assets/typeset-math.js`` (Node.js, with the
  vendored MathJax and its ``node-main.js``) typesets every math element of every page, with
  its MathML for screen readers: the first screens' math in place, the rest as script text
  that math-fit.js puts in place as the reader comes near; and writes that stylesheet. A TeX
  error fails the build, naming the page and the equation.

>>> math_files("vendor/mathjax/tex-chtml.js", ["book/_static"], "/repo")[1]
'vendor/mathjax/output/chtml/fonts/woff-v2'
"""

import shutil
import subprocess
from pathlib import Path

from sphinx.errors import ExtensionError

from .html import mark_script

MATH_FIT = "math-fit.js"  # loads MathJax when a reader asks for its menu
STYLESHEET = "math.css"  # in _static
SCRIPT = Path(__file__).with_name("assets") / "typeset-math.js"
MARKER = 'class="math notranslate nohighlight"'  # Sphinx's math elements (sphinx.ext.mathjax)


def math_files(mathjax_path, static_paths, confdir):
    """(the vendored MathJax folder holding ``node-main.js``, or None; the fonts' URL relative
    to ``_static``) for Sphinx's ``mathjax_path`` and ``html_static_path``."""
    folder = Path(mathjax_path).parent.as_posix()
    fonts = f"{folder}/output/chtml/fonts/woff-v2"
    for entry in static_paths:
        candidate = Path(confdir, entry, folder)
        if (candidate / "node-main.js").is_file():
            return candidate, fonts
    return None, fonts


def on_page(app, pagename, templatename, context, doctree):
    """A page with math: no MathJax script, the typeset math's stylesheet instead."""
    scripts = context.get("script_files")
    if app.builder.format != "html" or scripts is None:
        return
    source = f"_static/{app.config.mathjax_path}"
    if not any(js.filename == source for js in scripts):
        return
    scripts[:] = [js for js in scripts if js.filename != source]
    mark_script(scripts, MATH_FIT, mathjax=app.config.mathjax_path)
    app.builder.add_css_file(STYLESHEET)


def pages_with_math(outdir):
    """The HTML files of the built site ``outdir`` that have math elements."""
    return sorted(
        p
        for p in Path(outdir).rglob("*.html")
        if MARKER in p.read_text(encoding="utf-8", errors="replace")
    )


def typeset_pages(outdir, pages, mathjax, fonts):
    """Run typeset-math.js on ``pages`` of ``outdir``; returns its summary line."""
    node = shutil.which("node")
    if node is None:
        raise ExtensionError(
            "node was not found on PATH: the site's math is typeset when it "
            "is built, by Node.js (Debian: `apt-get install -y nodejs npm`)"
        )
    css = Path(outdir) / "_static" / STYLESHEET
    done = subprocess.run(
        [node, str(SCRIPT), str(mathjax), str(css), fonts, *map(str, pages)],
        capture_output=True,
        text=True,
    )
    if done.returncode:
        raise ExtensionError(
            "typesetting the math of the site failed:\n" + (done.stderr or done.stdout)[-3000:]
        )
    return done.stdout.strip()


def on_finished(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    pages = pages_with_math(app.builder.outdir)
    if not pages:
        return
    mathjax, fonts = math_files(app.config.mathjax_path, app.config.html_static_path, app.confdir)
    if mathjax is None:
        raise ExtensionError(
            f"no node-main.js next to {app.config.mathjax_path} in "
            f"{app.config.html_static_path}: run `python -m grader site` "
            "(it vendors MathJax)"
        )
    typeset_pages(app.builder.outdir, pages, mathjax, fonts)


def setup(app):
    app.connect("html-page-context", on_page, priority=900)
    app.connect("build-finished", on_finished)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
