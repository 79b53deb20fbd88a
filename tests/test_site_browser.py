"""Every page of the built site in headless Chromium, served from 127.0.0.1 with no network.

Checks per page: math is typeset by MathJax as a reader comes to it (no raw TeX left, none in
the first screen waiting), every widget renders once a
reader scrolls to it, moving each widget control changes the widget's figure, no request fails
or leaves 127.0.0.1, no console error. Saves a full-page screenshot of every page to
``screenshots/`` of the session's build folder (``KINLAB_TEST_BUILD`` keeps it). On a phone
(390 x 844): no display equation or code block is wider than its box, and the widgets of the
heaviest page work from the keyboard alone (a skip link, named sliders that speak their value,
a visible focus ring, the picture changing).
"""

from urllib.parse import urlsplit

import pytest

from grader.site import build as site
from grader.site.html import READ_ALL_MATH_JS, WIDE_BLOCKS_JS

pytestmark = pytest.mark.slow

ROOT = site.REPO
TOC = site.toc_pages(ROOT)
PAGES = TOC + ["index", "genindex", "search"]
REDIRECTS = {"index": TOC[0]}  # sphinx-external-toc writes index.html as a redirect to the root
PHONE = {"width": 390, "height": 844}
VIEW = 'script[type="application/vnd.jupyter.widget-view+json"]'
# A widget's box in the page (the view script's parent); the widget code loads when one is near.
WIDGET_BOX = f".cell_output:has(> {VIEW})"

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
# A widget's figure: the visible images (Image frames in a Stack), SVGs and canvases, or the 3D
# view the widget drives.
FIGURE_BOX_JS = """(root) => {
  const controls = Array.from(root.querySelectorAll('.widget-slider, .widget-dropdown, '
      + '.widget-toggle-buttons, .widget-checkbox, .widget-readout, .widget-label'));
  // a widget that drives a 3D view (book/_static/frames3d.js) shows its figure there
  const view = root.closest('.kinlab-3d-driven');
  const boxes = Array.from((view || root).querySelectorAll(view ? '.kinlab-3d-view canvas'
                                                                : 'img, svg, canvas'))
    .filter(e => !controls.some(c => c.contains(e)))
    .map(e => e.getBoundingClientRect())
    .filter(r => r.width > 4 && r.height > 4);
  if (!boxes.length) return null;
  const x0 = Math.min(...boxes.map(r => r.left)), y0 = Math.min(...boxes.map(r => r.top));
  const x1 = Math.max(...boxes.map(r => r.right)), y1 = Math.max(...boxes.map(r => r.bottom));
  return {x: x0 + window.scrollX, y: y0 + window.scrollY, width: x1 - x0, height: y1 - y0};
}"""


class _Watch:
    """Records every request, failure and console error of a page."""

    def __init__(self, page, base):
        self.origin = urlsplit(base).netloc
        self.outside, self.failed, self.errors, self.urls = [], [], [], []
        page.on("request", self._request)
        page.on("requestfailed", lambda r: self.failed.append(f"{r.url}: {r.failure}"))
        page.on(
            "response", lambda r: r.status >= 400 and self.failed.append(f"{r.url}: {r.status}")
        )
        page.on("console", lambda m: m.type == "error" and self.errors.append(m.text))
        page.on("pageerror", lambda e: self.errors.append(f"uncaught: {e}"))

    def assert_clean(self):
        """No request left 127.0.0.1, none failed, no console error."""
        assert self.outside == [], f"requests outside 127.0.0.1: {self.outside[:5]}"
        assert self.failed == [], f"failed requests: {self.failed[:5]}"
        assert self.errors == [], f"console errors: {self.errors[:5]}"

    def requested(self, name):
        """Whether the page has requested a URL with ``name`` in its path."""
        return any(name in urlsplit(url).path for url in self.urls)

    def _request(self, request):
        url = request.url
        self.urls.append(url)
        if url.startswith("data:"):
            return
        if url.startswith("blob:"):
            url = url[len("blob:") :]
        parts = urlsplit(url)
        if parts.scheme != "http" or parts.netloc != self.origin:
            self.outside.append(request.url)


def _load_widgets(page):
    """Bring the first widget near the view (widgets load only when a reader nears them), wait
    until every widget view of the page has rendered; returns how many views the page has."""
    views = page.locator(VIEW).count()
    if views:
        page.locator(WIDGET_BOX).first.scroll_into_view_if_needed()  # loads the widgets
        page.wait_for_function(
            "n => Array.from(document.querySelectorAll('.widget-subarea'))"
            ".filter(e => e.querySelector('.jupyter-widgets')).length >= n",
            arg=views,
            timeout=20000,
        )
    return views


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
def test_page_in_browser(served, browser, docname, site_built):
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    watch = _Watch(page, served)
    try:
        page.goto(served + docname + ".html", wait_until="networkidle")
        if docname in REDIRECTS:
            page.wait_for_url(served + REDIRECTS[docname] + ".html")
            page.wait_for_load_state("networkidle")

        assert page.evaluate(READ_ALL_MATH_JS) == 0, "math left untypeset in view"
        math = page.evaluate(MATH_STATE_JS)
        assert math["typeset"] == math["math"], (
            f"{math['math'] - math['typeset']} of "
            f"{math['math']} math elements not typeset (MathJax loaded: {math['loaded']})"
        )

        views = _load_widgets(page)
        if views:
            # the html-manager's icon font resolves next to its vendored module
            fonts = page.evaluate(
                "() => document.fonts.load('900 16px \"Font Awesome 5 Free\"')"
                ".then(f => f.length, e => String(e))"
            )
            assert fonts == 1, (
                f"the widgets' icon font did not load ({fonts}): check the "
                "require.config paths in book/_static/widgets-config.js"
            )
        page.wait_for_load_state("networkidle")

        text = page.evaluate(VISIBLE_TEXT_JS)
        for raw in ("$$", "\\(", "\\[", "\\begin", "\\frac"):
            assert raw not in text, (
                f"raw TeX {raw!r} left in the text: "
                f"...{text[max(0, text.find(raw) - 60) : text.find(raw) + 60]}..."
            )
        assert "$" not in text, f"a '$' left in the text: ...{text[text.find('$') - 60 :][:120]}..."

        shots = site_built.html.parent / "screenshots"
        shots.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(shots / (docname.replace("/", "__") + ".png")), full_page=True)

        widgets = page.locator(".widget-subarea")
        assert widgets.count() == views, (
            f"{views} widget views in the page, {widgets.count()} rendered"
        )
        assert page.locator("img.kinlab-poster").count() == 0, "a poster outlived its widget"
        for i in range(views):
            widget = widgets.nth(i)
            widget.scroll_into_view_if_needed()
            controls = widget.locator(CONTROLS)
            assert controls.count() >= 1, f"widget {i} has no control to move"
            no_alt = widget.evaluate(
                "w => Array.from(w.querySelectorAll('img'))"
                ".filter(im => !(im.getAttribute('alt') || '').trim()).length"
            )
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
  const mj = await window.kinlabMathJax();
  mj.startup.document.menu.menu.pool.lookup('explorer').setValue(true);
  for (let i = 0; i < 100 && !(MathJax._.a11y && MathJax._.a11y.sre); i++) {
    await new Promise(r => setTimeout(r, 100));
  }
  const Sre = MathJax._.a11y.sre.Sre;
  await Sre.sreReady();
  return Sre.toSpeech('<math><msup><mi>x</mi><mn>2</mn></msup></math>');
}"""


# The build's MathML of the math elements MathJax (in the browser) has typeset again, and
# MathJax's own for the same TeX.
MATHML_JS = """async () => {
  const mj = await window.kinlabMathJax();
  const parsed = m => { const t = document.createElement('template'); t.innerHTML = m;
                       return t.innerHTML; };  // as the browser writes it (no entities)
  const clean = m => parsed(m).replace(/ data-[a-z-]+="[^"]*"/g, '')
      .replace(/>\\s+</g, '><').trim();
  return Array.from(document.querySelectorAll('.math[data-tex]')).slice(0, 12).map(e => {
    const built = e.querySelector('mjx-assistive-mml math');
    const display = e.tagName === 'DIV';
    return [e.dataset.tex, clean(built ? built.outerHTML : ''),
            clean(mj.tex2mml(e.dataset.tex, {display}))];
  });
}"""


def test_math_menu_and_speech_load_on_demand_offline(served, browser):
    """No MathJax at load; a right click on an equation loads it from the site itself and
    opens its menu there; the menu's accessibility explorer loads the speech rules offline; the
    build's MathML is MathJax's own."""
    page = browser.new_page()
    watch = _Watch(page, served)
    try:
        page.goto(served + "book/03-rotations/rotations.html", wait_until="networkidle")
        assert not watch.requested("tex-chtml.js"), "MathJax loaded with the page"
        assert page.evaluate("() => !(window.MathJax && MathJax.version)")
        page.locator("div.math mjx-container").first.click(button="right")
        page.locator(".CtxtMenu_Menu").first.wait_for(state="visible", timeout=20000)
        assert watch.requested("tex-chtml.js")
        page.keyboard.press("Escape")
        for tex, built, mathjax in page.evaluate(MATHML_JS):
            assert built == mathjax, (
                f"the build's MathML of {tex!r} is not MathJax's:\n{built}\n{mathjax}"
            )
        assert page.evaluate(SPEECH_JS) == "x squared"
        page.wait_for_load_state("networkidle")
        watch.assert_clean()
    finally:
        page.close()


# The math elements in the first screen, those typeset, and all those still waiting.
FIRST_SCREEN_JS = """async () => {
  const inView = e => { const r = e.getBoundingClientRect();
                        return r.bottom > 0 && r.top < window.innerHeight; };
  const math = Array.from(document.querySelectorAll('.math'));
  return {inView: math.filter(inView).length,
          typesetInView: math.filter(e => inView(e) && e.querySelector('mjx-container')).length,
          waiting: math.filter(e => !e.querySelector('mjx-container')).length,
          math: math.length};
}"""


def test_math_typesets_as_it_comes_into_view(served, browser):
    """The first screen's math is typeset at load, the rest is put in place only when a reader
    nears it (typeset by the build: no MathJax loads)."""
    page = browser.new_page(viewport=PHONE)
    watch = _Watch(page, served)
    try:
        page.goto(served + "book/03-rotations/rotations.html", wait_until="networkidle")
        first = page.evaluate(FIRST_SCREEN_JS)
        assert first["inView"] > 0 and first["typesetInView"] == first["inView"], first
        assert first["waiting"] > first["math"] / 2, f"most math typeset at load: {first}"
        assert page.evaluate(READ_ALL_MATH_JS) == 0
        _typeset(page)
        assert page.evaluate(FIRST_SCREEN_JS)["waiting"] == 0
        page.wait_for_load_state("networkidle")
        assert not watch.requested("tex-chtml.js"), "MathJax loaded to typeset the page"
        watch.assert_clean()
    finally:
        page.close()


def test_math_all_typeset_before_printing(served, browser):
    """Printing (the browser's beforeprint event) typesets the math not yet near the view."""
    page = browser.new_page(viewport=PHONE)
    watch = _Watch(page, served)
    try:
        page.goto(served + "book/03-rotations/rotations.html", wait_until="networkidle")
        assert page.evaluate(FIRST_SCREEN_JS)["waiting"] > 0
        page.evaluate("window.dispatchEvent(new Event('beforeprint'))")
        page.wait_for_function(
            "() => Array.from(document.querySelectorAll('.math'))"
            ".every(e => e.querySelector('mjx-container'))",
            timeout=20000,
        )
        page.wait_for_load_state("networkidle")
        watch.assert_clean()
    finally:
        page.close()


def _typeset(page):
    """Wait until MathJax has typeset the page and math-fit.js has fitted its equations."""
    page.wait_for_function(
        "() => !(window.MathJax && MathJax.startup) "
        "|| document.documentElement.dataset.mathFit === 'done'",
        timeout=20000,
    )


@pytest.mark.parametrize("docname", TOC)
def test_page_fits_a_phone(served, browser, docname):
    """At 390 px no display equation or code/output block scrolls sideways or sticks out."""
    page = browser.new_page(viewport=PHONE)
    try:
        page.goto(served + docname + ".html", wait_until="networkidle")
        assert page.evaluate(READ_ALL_MATH_JS) == 0, "math left untypeset in view"
        _typeset(page)
        found = page.evaluate(WIDE_BLOCKS_JS)
        assert found["wide_equations"] == [], (
            f"{len(found['wide_equations'])} of "
            f"{found['equations']} display equations too wide: {found['wide_equations'][:3]}"
        )
        assert found["wide_code"] == [], (
            f"{len(found['wide_code'])} of {found['code']} code "
            f"blocks too wide: {found['wide_code'][:3]}"
        )
    finally:
        page.close()


def _heaviest_widget_page(html):
    """The docname whose widget state weighs most (the most frames)."""
    states = sorted(html.rglob("*.widgets.js"), key=lambda p: p.stat().st_size)
    assert states, "no page of the built site has widgets"
    return states[-1].relative_to(html).as_posix().removesuffix(".widgets.js")


FOCUSED_JS = """() => {
  const e = document.activeElement, s = getComputedStyle(e);
  return {cls: e.className || '', label: e.getAttribute('aria-label'),
          text: e.getAttribute('aria-valuetext'), now: e.getAttribute('aria-valuenow'),
          ring: s.outlineStyle !== 'none' && parseFloat(s.outlineWidth) >= 2,
          inWidget: !!e.closest('.widget-subarea')};
}"""


def test_heaviest_widgets_work_by_keyboard(served, browser, site_built):
    """Tab to the skip link, Enter, then each slider by Tab and arrow keys changes the picture."""
    docname = _heaviest_widget_page(site_built.html)
    page = browser.new_page(viewport=PHONE)
    watch = _Watch(page, served)
    try:
        page.goto(served + docname + ".html", wait_until="networkidle")
        for _ in range(3):
            page.keyboard.press("Tab")
            if "kinlab-skip-to-figure" in page.evaluate("document.activeElement.className"):
                break
        else:
            pytest.fail("the skip link to the interactive figure is not among the first 3 Tabs")
        page.keyboard.press("Enter")
        page.wait_for_function(
            "() => document.activeElement.closest('.widget-subarea')", timeout=20000
        )
        widget = page.locator(".widget-subarea").first
        sliders = widget.locator(".noUi-handle").count()
        assert sliders >= 1, f"{docname}: the first widget has no slider"
        for j in range(sliders):
            focused = page.evaluate(FOCUSED_JS)
            assert "noUi-handle" in focused["cls"], f"slider {j}: focus is on {focused}"
            assert focused["label"] and not focused["label"].isdigit(), (
                f"slider {j} has no name: {focused}"
            )
            assert focused["ring"], f"slider {j} shows no focus ring"
            before, spoken = _figure_shot(page, widget), focused["text"]
            top = page.evaluate("document.activeElement.getAttribute('aria-valuemax')")
            page.keyboard.press("ArrowLeft" if focused["now"] == top else "ArrowRight")
            page.wait_for_timeout(250)
            after = page.evaluate(FOCUSED_JS)
            assert after["text"] != spoken and not after["text"].replace(".", "").isdigit(), (
                f"slider {j} speaks {spoken!r} then {after['text']!r}, not its readout"
            )
            assert _figure_shot(page, widget) != before, f"slider {j}: the picture did not change"
            for _ in range(3):  # past the slider's readout (editable text) to the next slider
                page.keyboard.press("Tab")
                if "noUi-handle" in page.evaluate("document.activeElement.className"):
                    break
        page.wait_for_load_state("networkidle")
        watch.assert_clean()
    finally:
        page.close()


# Every character the page draws in an icon font (its elements' ::before and ::after, hidden
# ones too: computed styles do not need a layout), with the font file the page's @font-face
# rules serve for that family and weight.
ICONS_JS = """() => {
  const faces = [];
  for (const sheet of document.styleSheets) {
    let rules;
    try { rules = sheet.cssRules; } catch (e) { continue; }
    for (const rule of rules) {
      if (!(rule instanceof CSSFontFaceRule)) continue;
      const family = rule.style.getPropertyValue('font-family').replace(/["']/g, '').trim();
      const url = /url\\(["']?([^"')]+\\.woff2)/.exec(rule.style.getPropertyValue('src'));
      if (/Font Awesome/.test(family) && url) {
        faces.push({family, weight: rule.style.getPropertyValue('font-weight') || '400',
                    url: new URL(url[1], sheet.href || location.href).pathname});
      }
    }
  }
  const drawn = [];
  for (const e of document.querySelectorAll('*')) {
    for (const pseudo of ['::before', '::after']) {
      const s = getComputedStyle(e, pseudo);
      if (!/Font Awesome/.test(s.fontFamily) || !/^".*"$/s.test(s.content)) continue;
      const face = faces.find(f => s.fontFamily.includes(f.family) && f.weight == s.fontWeight);
      for (const ch of JSON.parse(s.content)) {
        drawn.push({url: face ? face.url : null, code: ch.codePointAt(0),
                    where: (e.className.baseVal ?? e.className) + pseudo});
      }
    }
  }
  return drawn;
}"""


@pytest.mark.parametrize(
    "docname", ["book/03-rotations/rotations", "book/05-arm2r/exercise", "search"]
)
def test_icon_fonts_hold_every_icon_drawn(served, browser, docname, site_built):
    """The cut icon fonts (grader/site/fonts.py) have a glyph for each icon a page draws, and
    are a few KB, not Font Awesome's whole 156 KB."""
    from fontTools.ttLib import TTFont

    page = browser.new_page(viewport=PHONE)
    try:
        page.goto(served + docname + ".html", wait_until="networkidle")
        drawn = page.evaluate(ICONS_JS)
    finally:
        page.close()
    assert len({d["code"] for d in drawn}) >= 5, f"too few icons found to test: {drawn}"
    html = site_built.html
    cmaps = {}
    for d in drawn:
        assert d["url"], f"no @font-face serves the font of {d}"
        if d["url"] not in cmaps:
            font = html / d["url"].lstrip("/")
            assert font.stat().st_size < 20_000, f"{font.name}: {font.stat().st_size} bytes"
            cmaps[d["url"]] = TTFont(font).getBestCmap()
        assert d["code"] in cmaps[d["url"]], (
            f"{d['where']} draws U+{d['code']:04X}, which {d['url']} does not have"
        )
