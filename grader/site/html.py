"""Sphinx extension: the site's pages as a phone on a slow network needs them.

Runs on every page (``html-page-context``, after myst-nb and the theme):

- every script with a ``src`` is deferred, except ``documentation_options.js`` (inline scripts
  of the page set its fields), so that no script blocks the first paint;
- the widget state (frames as base64 PNGs, hundreds of KB) leaves the page's ``<head>`` for a
  file of its own, ``<page>.widgets.js``, which ``book/_static/widgets-loader.js`` loads with the
  widget code only when a reader nears a widget; until then each widget shows its first
  picture (a *poster*, from the state), in the space the widget will take;
- every image of the body gets its ``width`` and ``height`` (nothing shifts while loading), all
  but the first load lazily, and each figure links to itself (tap to see it full size);
- the page gets a ``<meta name="description">``: its first paragraph of plain text;
- the sidebar's expand buttons (``<summary>``, empty but for an icon) get a name.

>>> meta_description('<h1>T</h1><p>Short.</p><p>A frame is a point and three axes, '
...                  'drawn as arrows in the plane or in space.</p>')
'A frame is a point and three axes, drawn as arrows in the plane or in space.'
"""

import html
import json
import re
from html.parser import HTMLParser
from pathlib import Path

from PIL import Image

STATE_MIME = "application/vnd.jupyter.widget-state+json"
VIEW_SCRIPT = re.compile(
    r'<script type="application/vnd\.jupyter\.widget-view\+json">(.*?)</script>', re.S
)
LOADER = "widgets-loader.js"
KEEP_BLOCKING = ("documentation_options.js",)  # inline scripts of the page write its fields
DESCRIPTION_LENGTH = 160
FIXED_DESCRIPTIONS = {
    "genindex": "Index of the terms of the {title} course-book.",
    "search": "Search the pages of the {title} course-book.",
}
# px a control takes above the picture (ipywidgets 8, measured at 390 and 1280 px: a slider
# 29-30; toggle buttons 67 on a desktop, 96 on a phone, where they wrap)
CONTROL_HEIGHTS = {
    "SelectionSliderModel": 30,
    "IntSliderModel": 30,
    "FloatSliderModel": 30,
    "DropdownModel": 32,
    "CheckboxModel": 32,
    "ToggleButtonsModel": 80,
}


STATE_PREFIX = "window.kinlabWidgetState = "  # <page>.widgets.js: this, the JSON, ";\n"

# Display equations and code blocks wider than their box (they scroll sideways or stick out),
# in the page as it is now: shared by tests/test_site_browser.py and benchmarks/page_speed.py.
WIDE_BLOCKS_JS = """() => {
  const page = document.documentElement.clientWidth;
  const wide = e => !!e && (e.scrollWidth > e.clientWidth + 1
      || e.getBoundingClientRect().right > page + 1);
  const eqs = Array.from(document.querySelectorAll('mjx-container[display="true"]'));
  const code = Array.from(document.querySelectorAll('main pre'));
  const said = e => (e.getAttribute('aria-label') || e.textContent).slice(0, 80);
  return {equations: eqs.length, code: code.length,
          wide_equations: eqs.filter(e => wide(e) || wide(e.closest('.math'))).map(said),
          wide_code: code.filter(e => wide(e)).map(said)};
}"""

# A reader going through the page to every math element not typeset yet (the build typesets
# the math, grader/site/math.py, and book/_static/math-fit.js puts it in place as a reader comes
# near; older builds had MathJax typeset it as it came near), each one until it is; back at the
# top, it returns how many of those in the page's layout are left (0; math in a hidden part, a
# closed dropdown say, waits until it is opened). For tests/ and benchmarks/ alike.
READ_ALL_MATH_JS = """async () => {
  const pause = ms => new Promise(r => setTimeout(r, ms));
  const waiting = () => Array.from(document.querySelectorAll('.math'))
      .filter(e => !e.querySelector('mjx-container') && e.getClientRects().length);
  for (let next; (next = waiting()[0]); ) {
    next.scrollIntoView({block: 'center'});
    for (let i = 0; i < 200 && !next.querySelector('mjx-container'); i++) await pause(50);
    if (!next.querySelector('mjx-container')) break;  // not in 10 s: the caller sees it left
  }
  window.scrollTo(0, 0);
  return waiting().length;
}"""


def read_widget_state(path):
    """The widget state (a dict) in a ``<page>.widgets.js`` file written by :func:`on_page`."""
    text = Path(path).read_text(encoding="utf-8")
    if not text.startswith(STATE_PREFIX):
        raise ValueError(f"{path} does not start with {STATE_PREFIX!r}")
    return json.loads(text[len(STATE_PREFIX) :].rstrip().removesuffix(";"))


def _text(fragment):
    """Plain text of an HTML fragment: tags dropped, entities decoded, spaces collapsed."""
    return " ".join(html.unescape(re.sub(r"<[^>]+>", " ", fragment)).split())


def meta_description(body, fallback=""):
    """The first paragraph of ``body`` with no math in it and at least 60 characters.

    Cut at a word before ``DESCRIPTION_LENGTH`` characters (with an ellipsis).

    >>> meta_description('<p>See \\\\(x\\\\) <span class="math">\\\\(x\\\\)</span> here, '
    ...                  'in a sentence long enough to be a description.</p>', 'F')
    'F'
    >>> len(meta_description('<p>' + 'word ' * 100 + '</p>'))
    155
    """
    for para in re.findall(r"<p>(.*?)</p>", body, re.S):
        if 'class="math' in para or "\\(" in para:
            continue
        text = _text(para)
        if len(text) < 60 or text.endswith(":"):  # "...as follows:" needs what follows
            continue
        if len(text) > DESCRIPTION_LENGTH:
            text = text[: DESCRIPTION_LENGTH - 1].rsplit(" ", 1)[0].rstrip(",;:") + "…"
        return text
    return fallback


class _Attrs(HTMLParser):
    def __init__(self, tag):
        super().__init__()
        self.attrs = None
        self.feed(tag)

    def handle_starttag(self, tag, attrs):
        if self.attrs is None:
            self.attrs = dict(attrs)


def _tag(name, attrs):
    return f"<{name} " + " ".join(f'{k}="{html.escape(str(v))}"' for k, v in attrs.items()) + ">"


def sized_images(body, size_of):
    """``body`` with ``width``/``height`` on each ``<img>`` that ``size_of(src)`` can measure.

    Every image but the first also gets ``loading="lazy"``.

    >>> sized_images('<img src="a.png" /><img src="b.png" />', lambda src: (40, 30))
    '<img src="a.png" width="40" height="30"><img src="b.png" width="40" height="30" loading="lazy">'
    """
    count = 0

    def one(match):
        nonlocal count
        attrs = _Attrs(match.group(0)).attrs or {}
        count += 1
        if "width" not in attrs and "height" not in attrs:
            size = size_of(attrs.get("src", ""))
            if size is None:
                return match.group(0)
            attrs["width"], attrs["height"] = size
        if count > 1:
            attrs.setdefault("loading", "lazy")
        return _tag("img", attrs)

    return re.sub(r"<img\b[^>]*>", one, body)


def full_size_links(body):
    """``body`` with each picture of ``_images/`` inside a link to itself: tap to see it whole.

    On a phone a figure shrinks to the screen; the link opens it at full size (and zoomable).

    >>> full_size_links('<p><img alt="A" src="../_images/a.png" /></p>')
    '<p><a class="kinlab-full-size" href="../_images/a.png"><img alt="A" src="../_images/a.png" /></a></p>'
    >>> full_size_links('<a href="x"><img src="_images/a.png"></a>')
    '<a href="x"><img src="_images/a.png"></a>'
    """

    def one(match):
        if match.group(1):
            return match.group(0)
        return f'<a class="kinlab-full-size" href="{match.group(3)}">{match.group(2)}</a>'

    return re.sub(r'(<a\b[^>]*>\s*)?(<img\b[^>]*\bsrc="([^"]*_images/[^"]+)"[^>]*>)', one, body)


def _poster(models, model_id):
    """(first picture's ``<img>`` tag, px of the controls above it) of a widget, or None."""
    model = models.get(model_id)
    if model is None:
        return None
    state = model.get("state", {})
    name = model.get("model_name")
    if name == "HTMLModel" and state.get("value", "").lstrip().startswith("<img"):
        return state["value"], 0
    children = [c.removeprefix("IPY_MODEL_") for c in state.get("children", [])]
    if name == "StackModel":
        index = state.get("selected_index")
        return _poster(models, children[index]) if index is not None and children else None
    controls = 0
    for child in children:
        found = _poster(models, child)
        if found is not None:
            return found[0], controls + found[1]
        controls += CONTROL_HEIGHTS.get(models.get(child, {}).get("model_name"), 0)
    return None


def widget_posters(body, state):
    """``body`` with each widget view preceded by its first picture, until the widget renders.

    ``widgets-loader.js`` removes it once the widget shows a picture. The poster sits below a
    padding the size of the widget's controls, so the text after it does not move.

    >>> st = {"state": {"v": {"model_name": "VBoxModel", "state": {"children": ["IPY_MODEL_s",
    ...       "IPY_MODEL_h"]}}, "s": {"model_name": "SelectionSliderModel", "state": {}},
    ...       "h": {"model_name": "HTMLModel", "state": {"value": '<img src="x.png" alt="A">'}}}}
    >>> widget_posters('<script type="application/vnd.jupyter.widget-view+json">'
    ...                '{"model_id": "v"}</script>', st)[:95]
    '<img src="x.png" alt="A" class="jupyter-widget kinlab-poster" style="padding-top: 30px"><script'
    """
    models = state.get("state", {})

    def one(match):
        try:
            found = _poster(models, json.loads(match.group(1))["model_id"])
        except (ValueError, KeyError, TypeError, IndexError):
            found = None
        if found is None:
            return match.group(0)
        attrs = _Attrs(found[0]).attrs or {}
        attrs["class"] = "jupyter-widget kinlab-poster"
        attrs["style"] = f"padding-top: {found[1]}px"
        return _tag("img", attrs) + match.group(0)

    return VIEW_SCRIPT.sub(one, body)


def label_toc_toggles(fragment):
    """Name each sidebar ``<summary>`` (an expand button with only an icon) after its section.

    >>> label_toc_toggles('<li><a href="f.html">2. Frames</a><details><summary><span>'
    ...                   '</span></summary></details></li>')[43:87]
    '<summary aria-label="Sections of 2. Frames">'
    """
    from bs4 import BeautifulSoup

    if "<summary" not in str(fragment):
        return fragment
    soup = BeautifulSoup(str(fragment), "html.parser")
    for summary in soup.find_all("summary"):
        if summary.get_text(strip=True) or summary.get("aria-label"):
            continue
        li = summary.find_parent("li")
        link = li.find("a") if li is not None else None
        title = link.get_text(" ", strip=True) if link is not None else "this part"
        summary["aria-label"] = f"Sections of {title}"
    return str(soup)


def defer(script):
    """The same script (a Sphinx ``_JavaScript``) deferred, if it has a ``src`` to defer."""
    attrs = dict(script.attributes)
    name = str(script.filename or "")
    if (
        not name
        or "async" in attrs
        or "defer" in attrs
        or attrs.get("type") == STATE_MIME
        or name.endswith(KEEP_BLOCKING)
    ):
        return script
    attrs["defer"] = "defer"
    return type(script)(script.filename, priority=script.priority, **attrs)


def mark_script(scripts, name, **data):
    """Give the script ``name`` of a page's ``scripts`` the attributes ``data-KEY``."""
    for i, js in enumerate(scripts):
        if str(js.filename or "").endswith(name):
            attrs = dict(js.attributes, **{f"data-{key}": value for key, value in data.items()})
            scripts[i] = type(js)(js.filename, priority=js.priority, **attrs)


def _image_sizes(app):
    """A function ``src -> (width, height)`` for the images Sphinx copies to ``_images``."""
    by_name = {dest: Path(app.srcdir) / src for src, dest in app.builder.images.items()}

    def size_of(src):
        name = src.rsplit("/", 1)[-1]
        path = by_name.get(name)
        if "_images/" not in src or path is None or not path.is_file():
            return None
        with Image.open(path) as img:
            return img.size

    return size_of


def on_page(app, pagename, templatename, context, doctree):
    if app.builder.format != "html":
        return
    scripts = context.get("script_files")
    body = context.get("body", "")
    if scripts is not None:
        state = next((js for js in scripts if js.attributes.get("type") == STATE_MIME), None)
        scripts[:] = [defer(js) for js in scripts if js is not state]
        if state is not None:
            page = Path(app.builder.outdir) / f"{pagename}.widgets.js"
            page.parent.mkdir(parents=True, exist_ok=True)
            text = state.attributes["body"]
            page.write_text(f"{STATE_PREFIX}{text};\n", encoding="utf-8")
            body = widget_posters(body, json.loads(text))
            mark_script(scripts, LOADER, state=page.name)
    if body:
        context["body"] = full_size_links(sized_images(body, _image_sizes(app)))
    title = app.config.project or app.config.html_title or ""
    fixed = FIXED_DESCRIPTIONS.get(pagename, "")
    description = (
        fixed.format(title=title)
        if fixed
        else meta_description(
            body, f"{_text(context.get('title', ''))}, a chapter of the {title} course-book."
        )
    )
    context["metatags"] = (
        context.get("metatags", "")
        + f'\n<meta name="description" content="{html.escape(description)}" />'
    )
    toctree = context.get("generate_toctree_html")
    if toctree is not None and not getattr(toctree, "_labelled", False):

        def labelled(*args, **kwargs):
            return label_toc_toggles(toctree(*args, **kwargs))

        labelled._labelled = True
        context["generate_toctree_html"] = labelled


def setup(app):
    app.connect("html-page-context", on_page, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
