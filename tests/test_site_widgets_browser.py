"""The chapters' newer widgets in headless Chromium: each one found by its alt text, every control
moved, the picture changed each time, and no request failed or left 127.0.0.1.

Reuses the site build, server, browser and helpers of ``test_site_browser`` (which checks every
page and widget generically); this module names the widgets and checks what each shows.
Screenshots of each widget at the start and after each move go to ``screenshots/widgets/`` of
the session's build folder (``KINLAB_TEST_BUILD`` to keep them).
"""

import importlib.util
import sys
from pathlib import Path

import pytest


def _shared_module(name="test_site_browser"):
    """``test_site_browser`` as pytest imports it (``--import-mode=importlib``: under its bare name,
    tests/ not on sys.path); loaded here first if this module is collected before it."""
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, Path(__file__).with_name(f"{name}.py"))
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
    return sys.modules[name]


_shared = _shared_module()
CONTROLS, _figure_shot, _load_widgets, _move, _Watch = (
    _shared.CONTROLS,
    _shared._figure_shot,
    _shared._load_widgets,
    _shared._move,
    _shared._Watch,
)

pytestmark = pytest.mark.slow

# name, page, the start of the alt text of the widget's pictures, the number of controls
WIDGETS = [
    ("rpy", "book/03-rotations/rotations", "Roll, pitch and yaw applied one after the other", 3),
    ("sbc", "book/03-rotations/rotations", "Frame {F} (strong) rotated inside frame {S}", 2),
    ("ik", "book/05-arm2r/arm2r", "2R arm reaching for a target", 2),
    ("icc", "book/06-odometry/odometry", "E-puck seen from above facing right", 2),
    ("drift", "book/06-odometry/odometry", "End points of many runs of the same straight drive", 2),
]
# The picture shown (a widget driving a 3D view keeps it, hidden, for print: its Stack holds the
# selected picture only)
SHOWN_ALT_JS = """w => Array.from(w.querySelectorAll('img'))
    .filter(im => im.offsetParent !== null || im.closest('.kinlab-3d-driven'))
    .map(im => im.getAttribute('alt'))"""


@pytest.mark.parametrize("name, docname, alt, n_controls", WIDGETS, ids=[w[0] for w in WIDGETS])
def test_widget_changes_when_driven(served, browser, name, docname, alt, n_controls, site_built):
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    watch = _Watch(page, served)
    try:
        page.goto(served + docname + ".html", wait_until="networkidle")
        _load_widgets(page)
        widget = page.locator(".widget-subarea").filter(has=page.locator(f'img[alt^="{alt}"]'))
        widget.first.wait_for(timeout=20000)
        assert widget.count() == 1, f"{widget.count()} widgets with pictures '{alt}...'"
        widget = widget.first
        widget.scroll_into_view_if_needed()
        controls = widget.locator(CONTROLS)
        assert controls.count() == n_controls
        folder = site_built.html.parent / "screenshots" / "widgets"
        folder.mkdir(parents=True, exist_ok=True)
        shown = [widget.evaluate(SHOWN_ALT_JS)]
        assert len(shown[0]) == 1 and shown[0][0].startswith(alt), shown[0]
        widget.screenshot(path=str(folder / f"{name}-start.png"))
        for j in range(n_controls):
            before = _figure_shot(page, widget)
            _move(page, controls.nth(j))
            after = _figure_shot(page, widget)
            assert before != after, f"moving control {j} left the picture unchanged"
            shown.append(widget.evaluate(SHOWN_ALT_JS))
            assert len(shown[-1]) == 1 and shown[-1] != shown[-2], (
                f"control {j}: not exactly one other frame shown: {shown[-1]}"
            )
            widget.screenshot(path=str(folder / f"{name}-moved-{j}.png"))
        page.wait_for_load_state("networkidle")
        watch.assert_clean()
    finally:
        page.close()
