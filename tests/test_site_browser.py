"""Every page of the built site in headless Chromium, served from 127.0.0.1 with no network.

Checks per page: math is typeset by MathJax (no raw TeX left), every widget renders, moving each
widget control changes the widget's figure, no request fails or leaves 127.0.0.1, no console
error. Saves a full-page screenshot of every page to ``_build/screenshots/``.
"""

import functools
import http.server
import threading
from urllib.parse import urlsplit

import pytest

from grader import site
from grader.browser import CHROMIUM_ARGS, ensure_chromium

pytestmark = pytest.mark.slow

ROOT = site.REPO
TOC = site.toc_pages(ROOT)
PAGES = TOC + ["index", "genindex", "search"]
REDIRECTS = {"index": TOC[0]}  # sphinx-external-toc writes index.html as a redirect to the root
SCREENSHOTS = ROOT / "_build" / "screenshots"

# Text left on the page after removing code, scripts and typeset math: none of it may be TeX.
VISIBLE_TEXT_JS = """() => {
  const main = document.querySelector('main') || document.body;
  const copy = main.cloneNode(true);
  copy.querySelectorAll('pre, code, script, style, mjx-container, .widget-subarea')
      .forEach(e => e.remove());
  document.body.appendChild(copy);
  copy.style.position = 'absolute';
  const text = copy.innerText;
  copy.remove();
  return text;
}"""

MATH_STATE_JS = """async () => {
  const math = Array.from(document.querySelectorAll('.math'));
  if (math.length && window.MathJax && MathJax.startup && MathJax.startup.promise) {
    await MathJax.startup.promise;
  }
  return {
    math: math.length,
    typeset: math.filter(e => e.querySelector('mjx-container')).length,
    loaded: !!(window.MathJax && MathJax.version),
  };
}"""

# Control elements a reader moves, in the widget's DOM (ipywidgets 8).
CONTROLS = ".noUi-handle, select, .widget-toggle-buttons, .widget-checkbox input"
# A widget's figure: the visible images (Image frames in a Stack), SVGs and canvases.
FIGURE_BOX_JS = """(root) => {
  const controls = Array.from(root.querySelectorAll('.widget-slider, .widget-dropdown, '
      + '.widget-toggle-buttons, .widget-checkbox, .widget-readout, .widget-label'));
  const boxes = Array.from(root.querySelectorAll('img, svg, canvas'))
    .filter(e => !controls.some(c => c.contains(e)))
    .map(e => e.getBoundingClientRect())
    .filter(r => r.width > 4 && r.height > 4);
  if (!boxes.length) return null;
  const x0 = Math.min(...boxes.map(r => r.left)), y0 = Math.min(...boxes.map(r => r.top));
  const x1 = Math.max(...boxes.map(r => r.right)), y1 = Math.max(...boxes.map(r => r.bottom));
  return {x: x0 + window.scrollX, y: y0 + window.scrollY, width: x1 - x0, height: y1 - y0};
}"""


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="session")
def served():
    """Build the site once (-W), serve its HTML on 127.0.0.1; yields the base URL."""
    built = site.build_site(ROOT)
    handler = functools.partial(_QuietHandler, directory=str(built.html))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}/"
    server.shutdown()
    server.server_close()


@pytest.fixture(scope="session")
def browser():
    from playwright.sync_api import sync_playwright

    executable = ensure_chromium()
    with sync_playwright() as p:
        chromium = p.chromium.launch(executable_path=executable, args=CHROMIUM_ARGS)
        yield chromium
        chromium.close()


class _Watch:
    """Records every request, failure and console error of a page."""

    def __init__(self, page, base):
        self.origin = urlsplit(base).netloc
        self.outside, self.failed, self.errors = [], [], []
        page.on("request", self._request)
        page.on("requestfailed", lambda r: self.failed.append(f"{r.url}: {r.failure}"))
        page.on("response",
                lambda r: r.status >= 400 and self.failed.append(f"{r.url}: {r.status}"))
        page.on("console", lambda m: m.type == "error" and self.errors.append(m.text))
        page.on("pageerror", lambda e: self.errors.append(f"uncaught: {e}"))

    def assert_clean(self):
        """No request left 127.0.0.1, none failed, no console error."""
        assert self.outside == [], f"requests outside 127.0.0.1: {self.outside[:5]}"
        assert self.failed == [], f"failed requests: {self.failed[:5]}"
        assert self.errors == [], f"console errors: {self.errors[:5]}"

    def _request(self, request):
        url = request.url
        if url.startswith("data:"):
            return
        if url.startswith("blob:"):
            url = url[len("blob:"):]
        parts = urlsplit(url)
        if parts.scheme != "http" or parts.netloc != self.origin:
            self.outside.append(request.url)


def _figure_shot(page, widget):
    box = widget.evaluate(FIGURE_BOX_JS)
    assert box is not None, "widget has no visible figure (img, svg or canvas)"
    return page.screenshot(clip=box, full_page=True)


def _move(page, control):
    """Move one control by one step, the way a reader would."""
    tag = control.evaluate("e => e.tagName.toLowerCase()")
    classes = control.get_attribute("class") or ""
    if tag == "select":
        options = control.evaluate("e => Array.from(e.options).map(o => o.value)")
        current = control.evaluate("e => e.value")
        control.select_option(next(o for o in options if o != current))
    elif "widget-toggle-buttons" in classes:  # choose another button than the active one
        control.locator("button:not(.mod-active)").first.click()
    elif "noUi-handle" in classes:
        now, top = (control.get_attribute(a) for a in ("aria-valuenow", "aria-valuemax"))
        control.focus()
        page.keyboard.press("ArrowLeft" if now is not None and now == top else "ArrowRight")
    else:
        control.click()
    page.wait_for_timeout(250)


@pytest.mark.parametrize("docname", PAGES)
def test_page_in_browser(served, browser, docname):
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    watch = _Watch(page, served)
    try:
        page.goto(served + docname + ".html", wait_until="networkidle")
        if docname in REDIRECTS:
            page.wait_for_url(served + REDIRECTS[docname] + ".html")
            page.wait_for_load_state("networkidle")

        math = page.evaluate(MATH_STATE_JS)
        assert math["typeset"] == math["math"], f"{math['math'] - math['typeset']} of " \
            f"{math['math']} math elements not typeset (MathJax loaded: {math['loaded']})"

        views = page.locator('script[type="application/vnd.jupyter.widget-view+json"]').count()
        if views:
            page.wait_for_function(
                "n => Array.from(document.querySelectorAll('.widget-subarea'))"
                ".filter(e => e.querySelector('.jupyter-widgets')).length >= n", arg=views,
                timeout=20000)
            # the html-manager's icon font resolves next to its vendored module
            fonts = page.evaluate("() => document.fonts.load('900 16px \"Font Awesome 5 Free\"')"
                                  ".then(f => f.length, e => String(e))")
            assert fonts == 1, f"the widgets' icon font did not load ({fonts}): check the " \
                "require.config paths in book/_static/widgets-config.js"
        page.wait_for_load_state("networkidle")

        text = page.evaluate(VISIBLE_TEXT_JS)
        for raw in ("$$", "\\(", "\\[", "\\begin", "\\frac"):
            assert raw not in text, f"raw TeX {raw!r} left in the text: " \
                f"...{text[max(0, text.find(raw) - 60):text.find(raw) + 60]}..."
        assert "$" not in text, f"a '$' left in the text: ...{text[text.find('$') - 60:][:120]}..."

        SCREENSHOTS.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(SCREENSHOTS / (docname.replace("/", "__") + ".png")),
                        full_page=True)

        widgets = page.locator(".widget-subarea")
        assert widgets.count() == views, f"{views} widget views in the page, " \
            f"{widgets.count()} rendered"
        for i in range(views):
            widget = widgets.nth(i)
            widget.scroll_into_view_if_needed()
            controls = widget.locator(CONTROLS)
            assert controls.count() >= 1, f"widget {i} has no control to move"
            no_alt = widget.evaluate("w => Array.from(w.querySelectorAll('img'))"
                                     ".filter(im => !(im.getAttribute('alt') || '').trim()).length")
            assert no_alt == 0, f"widget {i}: {no_alt} picture(s) without alt text"
            for j in range(controls.count()):
                before = _figure_shot(page, widget)
                _move(page, controls.nth(j))
                after = _figure_shot(page, widget)
                assert before != after, f"widget {i}: moving control {j} left its figure unchanged"

        page.wait_for_load_state("networkidle")
        watch.assert_clean()
    finally:
        page.close()


SPEECH_JS = """async () => {
  await MathJax.startup.promise;
  MathJax.startup.document.menu.menu.pool.lookup('explorer').setValue(true);
  for (let i = 0; i < 100 && !(MathJax._.a11y && MathJax._.a11y.sre); i++) {
    await new Promise(r => setTimeout(r, 100));
  }
  const Sre = MathJax._.a11y.sre.Sre;
  await Sre.sreReady();
  return Sre.toSpeech('<math><msup><mi>x</mi><mn>2</mn></msup></math>');
}"""


def test_math_speech_works_offline(served, browser):
    """The MathJax menu's accessibility explorer loads the speech rules from the site itself."""
    page = browser.new_page()
    watch = _Watch(page, served)
    try:
        page.goto(served + "book/03-rotations/rotations.html", wait_until="networkidle")
        assert page.evaluate(SPEECH_JS) == "x squared"
        page.wait_for_load_state("networkidle")
        watch.assert_clean()
    finally:
        page.close()
