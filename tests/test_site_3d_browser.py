"""The 3D views (book/_static/frames3d.js, book/kinlab/view3d.py) in headless Chromium.

Dragging and the arrow keys turn a view (its pixels and its camera change), + zooms, the reset
button brings the camera back; a widget's sliders change the frames of the view they drive and
leave its camera alone; every view is a named, focusable, described control, nothing of it
wider than a phone; no request leaves 127.0.0.1; with WebGL off (or in print) the picture, the
poster, stays. Reuses the site build, server, browser and helpers of ``test_site_browser``.
"""

import importlib.util
import sys
from pathlib import Path

import pytest

from grader.site.browser import CHROMIUM_ARGS, ensure_chromium


def _shared_module(name="test_site_browser"):
    """``test_site_browser`` as pytest imports it (see test_site_widgets_browser)."""
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, Path(__file__).with_name(f"{name}.py"))
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
    return sys.modules[name]


_shared = _shared_module()
PHONE, _load_widgets, _move, _Watch = (
    _shared.PHONE,
    _shared._load_widgets,
    _shared._move,
    _shared._Watch,
)

pytestmark = pytest.mark.slow

ROTATIONS = "book/03-rotations/rotations"
TRANSFORMS = "book/04-transforms/transforms"
PAGES = {ROTATIONS: 5, TRANSFORMS: 1}  # the 3D views of each page
SOURCE = "script.kinlab-3d"
# the cell of a view that a widget drives: the widget and the view's numbers
DRIVEN_CELL = (
    f".cell_output:has(> .output > {SOURCE})"
    ':has(> script[type="application/vnd.jupyter.widget-view+json"])'
)


def _open(browser, served, docname, viewport=None):
    page = browser.new_page(viewport=viewport or {"width": 1280, "height": 900})
    watch = _Watch(page, served)
    page.goto(served + docname + ".html", wait_until="networkidle")
    return page, watch


def _bring(page, poster):
    """Scroll the figure named ``poster`` into view; return its 3D view once drawn."""
    page.locator(f"#{poster}").scroll_into_view_if_needed()
    view = page.locator(f"#{poster} .kinlab-3d-view")
    view.wait_for(timeout=20000)
    page.wait_for_function("v => v.dataset.camera", arg=view.element_handle(), timeout=20000)
    return view


def _driven(page, k):
    """The ``k``-th view of the page that a widget drives, after the widgets have loaded."""
    _load_widgets(page)
    cell = page.locator(DRIVEN_CELL).nth(k)
    cell.scroll_into_view_if_needed()
    view = cell.locator(".kinlab-3d-view")
    view.wait_for(timeout=20000)
    page.wait_for_function("v => v.dataset.camera", arg=view.element_handle(), timeout=20000)
    return cell, view


# The view draws on the next animation frame (and writes data-camera then): wait for two.
DRAWN_JS = """v => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(
    () => r(v.dataset.camera))))"""


def _pixels(page, view):
    view.evaluate(DRAWN_JS)
    return view.locator("canvas").screenshot()


def _camera(view):
    return [float(v) for v in view.evaluate(DRAWN_JS).split()]


def test_drag_turns_the_view(served, browser, screenshots):
    page, watch = _open(browser, served, ROTATIONS)
    try:
        view = _bring(page, "fig-s-and-c")
        before, camera = _pixels(page, view), _camera(view)
        assert camera == [35.0, 22.0, 4.8], camera  # matplotlib's view_init(22, 35) of the poster
        box = view.bounding_box()
        x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
        page.mouse.move(x, y)
        page.mouse.down()
        for dx in range(10, 130, 10):
            page.mouse.move(x + dx, y + dx / 4)
        page.mouse.up()
        after = _pixels(page, view)
        assert after != before, "dragging left the picture unchanged"
        turned = _camera(view)
        assert abs(turned[0] - camera[0]) > 20 and turned[2] == pytest.approx(camera[2]), turned
        view.screenshot(path=str(screenshots / "3d-dragged.png"))
        page.locator("#fig-s-and-c .kinlab-3d-reset").click()
        assert _camera(view) == camera, "the reset button did not bring the camera back"
        assert not page.locator("#fig-s-and-c .kinlab-3d-hint").is_visible(), (
            "the hint still covers the drawing after the reader turned it"
        )
        page.wait_for_load_state("networkidle")
        watch.assert_clean()
    finally:
        page.close()


def test_keys_turn_and_zoom(served, browser):
    page, watch = _open(browser, served, TRANSFORMS)
    try:
        view = _bring(page, "fig-transform-3d")
        start, camera = _pixels(page, view), _camera(view)
        view.focus()
        page.keyboard.press("ArrowLeft")
        left = _pixels(page, view)
        assert left != start, "ArrowLeft left the picture unchanged"
        assert _camera(view)[0] == pytest.approx(camera[0] - 15, abs=0.2)
        page.keyboard.press("ArrowUp")
        assert _camera(view)[1] == pytest.approx(camera[1] + 15, abs=0.2)
        distance = _camera(view)[2]
        page.keyboard.press("+")
        closer = _pixels(page, view)
        assert _camera(view)[2] < distance and closer != left
        page.keyboard.press("-")
        assert _camera(view)[2] == pytest.approx(distance, abs=0.02)
        scroll = page.evaluate("window.scrollY")
        page.keyboard.press("ArrowDown")  # the view takes the arrow keys: the page stays
        assert page.evaluate("window.scrollY") == scroll
        page.wait_for_load_state("networkidle")
        watch.assert_clean()
    finally:
        page.close()


# the driven views of rotations, in page order: (the widget's first control's index, the number
# of controls, how many states)
DRIVEN = [(0, 2, 36), (1, 3, 24), (2, 2, 14)]


@pytest.mark.parametrize("k, controls, states", DRIVEN, ids=["xyz", "rpy", "sbc"])
def test_controls_change_frames_not_camera(served, browser, k, controls, states, screenshots):
    page, watch = _open(browser, served, ROTATIONS)
    try:
        cell, view = _driven(page, k)
        view.focus()
        page.keyboard.press("ArrowRight")
        page.keyboard.press("ArrowDown")
        camera, state = _camera(view), view.get_attribute("data-state")
        assert 0 <= int(state) < states
        handles = cell.locator(_shared.CONTROLS)
        assert handles.count() == controls
        for j in range(controls):
            before = _pixels(page, view)
            text = cell.locator(".kinlab-3d-text").inner_text()
            _move(page, handles.nth(j))
            after = _pixels(page, view)
            assert view.get_attribute("data-state") != state, f"control {j}: same scene"
            state = view.get_attribute("data-state")
            assert after != before, f"control {j} left the frames unchanged"
            assert cell.locator(".kinlab-3d-text").inner_text() != text, (
                f"control {j}: the description did not follow"
            )
            assert _camera(view) == camera, f"control {j} moved the camera"
        cell.screenshot(path=str(screenshots / f"3d-driven-{k}.png"))
        page.wait_for_load_state("networkidle")
        watch.assert_clean()
    finally:
        page.close()


@pytest.mark.parametrize("docname", list(PAGES))
def test_views_are_named_focusable_and_fit_a_phone(served, browser, docname, screenshots):
    page, watch = _open(browser, served, docname, viewport=PHONE)
    try:
        assert not watch.requested("vendor/three"), "three.js loaded before any 3D view was near"
        _load_widgets(page)
        height = page.evaluate("document.body.scrollHeight")
        for y in range(0, height, 500):  # a reader scrolling down the page
            page.evaluate(f"window.scrollTo(0, {y})")
            page.wait_for_timeout(100)
        views = page.locator(".kinlab-3d-view")
        page.wait_for_function(
            "n => document.querySelectorAll('.kinlab-3d-view[data-camera]').length >= n",
            arg=PAGES[docname],
            timeout=20000,
        )
        assert page.locator(SOURCE).count() == views.count() == PAGES[docname]
        assert watch.requested("three.module.min.js")
        for i in range(views.count()):
            view = views.nth(i)
            said = view.evaluate("""v => ({label: v.getAttribute('aria-label'),
                role: v.getAttribute('role'), tab: v.tabIndex,
                text: document.getElementById(v.getAttribute('aria-describedby')).textContent,
                right: v.closest('.kinlab-3d-figure').getBoundingClientRect().right})""")
            assert said["role"] == "application" and said["tab"] == 0, said
            assert "3D" in said["label"] and "arrow keys" in said["label"], said
            assert len(said["text"]) > 30, said
            assert said["right"] <= PHONE["width"], f"view {i} sticks out: {said}"
        assert page.evaluate("document.documentElement.scrollWidth") <= PHONE["width"]
        # the static pictures stay in the page (for print), hidden on screen
        assert (
            page.locator(".kinlab-3d-poster").count()
            == page.locator(f"{SOURCE}").count() - page.locator(".kinlab-3d-driven").count()
        )
        page.screenshot(
            path=str(screenshots / f"3d-phone-{docname.split('/')[-1]}.png"), full_page=True
        )
        page.wait_for_load_state("networkidle")
        watch.assert_clean()
    finally:
        page.close()


def test_dark_mode_recolours_the_view(served, browser):
    """The theme's switch (data-theme on <html>) redraws the frames in the dark palette."""
    page, watch = _open(browser, served, ROTATIONS)
    try:
        view = _bring(page, "fig-s-and-c")
        light = _pixels(page, view)
        page.evaluate("document.documentElement.dataset.theme = 'dark'")
        dark = _pixels(page, view)
        assert dark != light
        page.evaluate("document.documentElement.dataset.theme = 'light'")
        assert _pixels(page, view) == light
        watch.assert_clean()
    finally:
        page.close()


def test_print_shows_the_pictures(served, browser):
    page, watch = _open(browser, served, ROTATIONS)
    try:
        _bring(page, "fig-s-and-c")
        poster = page.locator("#fig-s-and-c img")
        assert not poster.is_visible()
        page.emulate_media(media="print")
        assert poster.is_visible() and not page.locator("#fig-s-and-c .kinlab-3d-view").is_visible()
        watch.assert_clean()
    finally:
        page.close()


def test_without_webgl_the_poster_stays(served, browser):
    """WebGL off (or missing): no view, no three.js; the pictures stay, posters included."""
    # a second Chromium of the same Playwright, with WebGL off
    chromium = browser.browser_type.launch(
        executable_path=ensure_chromium(),
        args=CHROMIUM_ARGS + ["--disable-webgl", "--disable-3d-apis"],
    )
    try:
        page = chromium.new_page(viewport={"width": 1280, "height": 900})
        watch = _Watch(page, served)
        page.goto(served + ROTATIONS + ".html", wait_until="networkidle")
        assert page.evaluate("() => !document.createElement('canvas').getContext('webgl')")
        for poster in ("fig-s-and-c", "fig-intermediate-b"):
            page.locator(f"#{poster}").scroll_into_view_if_needed()
            page.wait_for_timeout(500)
            image = page.locator(f"#{poster} img")
            assert image.is_visible() and image.bounding_box()["height"] > 100
        _load_widgets(page)
        page.locator(DRIVEN_CELL).first.scroll_into_view_if_needed()
        page.wait_for_timeout(500)
        assert page.locator(".kinlab-3d-view").count() == 0
        shown = page.locator(".widget-html img").first
        assert shown.is_visible(), "a widget's picture hidden with no 3D view"
        assert not watch.requested("vendor/three"), "three.js loaded without WebGL"
        page.wait_for_load_state("networkidle")
        watch.assert_clean()
    finally:
        chromium.close()
