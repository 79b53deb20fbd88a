"""Sphinx extension: the theme's icon fonts cut down to the icons the site shows.

pydata-sphinx-theme draws its icons (search, menu, dark mode, admonitions) with the Font Awesome
6 web fonts, all ~2000 icons of them: the solid one alone is 156 KB, and a phone on a slow
network fetches it with the first paint (Lighthouse put it on the first paint's path of every
page: FCP 2.0 s without it, 2.7 s with it). When the build is finished, every font of
``_static/vendor/fontawesome/webfonts`` is written again from the theme's copy with only the
glyphs of

- the icons the pages name (a class ``fa-NAME`` in a page or in a script a page loads) and
- the characters the stylesheets the pages load show in that font outside Font Awesome's own
  catalogue of ``.fa-NAME:before`` rules (the theme's admonition and link icons, its variables).

>>> sorted(icon_names('<i class="fa-solid fa-sun"></i> <script>x("fa-xmark")</script>'))
['fa-solid', 'fa-sun', 'fa-xmark']
>>> css = '.fa-sun:before{content:"\\\\f185"}.fa-moon:before{content:"\\\\f186"}.x:after{content:"\\\\f107"}'
>>> [hex(c) for c in sorted(icon_codepoints(css, {"fa-sun"}))]
['0xf107', '0xf185']
"""

import html
import re
from pathlib import Path
from urllib.parse import urlsplit

from fontTools import subset
from fontTools.ttLib import TTFont
from sphinx.util import logging

WEBFONTS = Path("_static", "vendor", "fontawesome", "webfonts")
ICON_NAME = re.compile(r"\bfa-[a-z0-9]+(?:-[a-z0-9]+)*")
RULE = re.compile(r"([^{}]*)\{([^{}]*)\}")  # innermost rules: selectors { declarations }
CATALOGUE_SELECTOR = re.compile(r"\.(fa-[a-z0-9-]+)::?(?:before|after)")
STRING = re.compile(r'"((?:[^"\\]|\\.)*)"' + r"|'((?:[^'\\]|\\.)*)'")
ESCAPE = re.compile(r"\\([0-9a-fA-F]{1,6})\s?|\\(.)", re.S)
PRIVATE_USE = range(0xE000, 0xF900)  # where icon fonts put their glyphs
SCRIPT_SRC = re.compile(r"<script\b[^>]*?\bsrc=\"([^\"]+)\"")
STYLESHEET = re.compile(r"<link\b[^>]*?\brel=\"stylesheet\"[^>]*>")
HREF = re.compile(r"\bhref=\"([^\"]+)\"")

logger = logging.getLogger(__name__)


def icon_names(text):
    """The ``fa-...`` names in an HTML page or a script."""
    return set(ICON_NAME.findall(text))


def _characters(value):
    """The characters of the CSS string literals in ``value``, escapes resolved."""
    for double, single in STRING.findall(value):
        literal = ESCAPE.sub(lambda m: chr(int(m[1], 16)) if m[1] else m[2], double or single)
        yield from literal


def icon_codepoints(css, names):
    """Codepoints a stylesheet shows: of its catalogue rules for ``names``, and of every other
    rule the icon characters (private use area) in its strings."""
    kept = set()
    for selectors, declarations in RULE.findall(css):
        parts = [s.strip() for s in selectors.split(",")]
        catalogue = [CATALOGUE_SELECTOR.fullmatch(s) for s in parts]
        if parts and all(catalogue):
            if any(m[1] in names for m in catalogue):
                kept.update(ord(c) for c in _characters(declarations))
        else:
            kept.update(ord(c) for c in _characters(declarations) if ord(c) in PRIVATE_USE)
    return kept


def _local(page, url, outdir):
    """The file of the site a page's ``src``/``href`` points at, or None (another site)."""
    parts = urlsplit(url)
    if parts.scheme or parts.netloc or not parts.path:
        return None
    path = (page.parent / parts.path).resolve()
    return path if path.is_file() and path.is_relative_to(outdir.resolve()) else None


def site_codepoints(outdir):
    """Every codepoint of the icon fonts that a page of the built site ``outdir`` may show."""
    outdir = Path(outdir)
    names, scripts, sheets = set(), set(), set()
    for page in outdir.rglob("*.html"):
        text = _read(page)
        names |= icon_names(text)
        scripts |= {_local(page, src, outdir) for src in SCRIPT_SRC.findall(text)}
        for link in STYLESHEET.findall(text):
            href = HREF.search(link)
            sheets.add(href and _local(page, html.unescape(href[1]), outdir))
    for script in scripts - {None}:  # each script once, not once per page that loads it
        names |= icon_names(_read(script))
    kept = set()
    for sheet in sheets - {None}:
        kept |= icon_codepoints(_read(sheet), names)
    return kept


def _read(path):
    return path.read_text(encoding="utf-8", errors="replace")


def cut_font(source, target, codepoints):
    """Write ``source``'s glyphs for ``codepoints`` (those it has) to ``target``, same format."""
    font = TTFont(source)
    options = subset.Options()
    options.flavor = font.flavor  # woff2 stays woff2, ttf stays ttf
    options.name_IDs = ["*"]  # the names and the licence (SIL OFL 1.1) stay
    options.notdef_outline = True
    subsetter = subset.Subsetter(options)
    subsetter.populate(unicodes=set(codepoints) & set(font.getBestCmap()))
    subsetter.subset(font)
    font.save(target)


def _theme_copy(app, name):
    """The theme's own copy of a font of ``WEBFONTS`` (the site's may be cut already)."""
    for entry in app.builder.theme.get_theme_dirs():
        candidate = Path(entry, "static", *WEBFONTS.parts[1:], name)
        if candidate.is_file():
            return candidate
    return None


def on_finished(app, exception):
    if exception is not None or app.builder.format != "html" or not app.builder.theme:
        return
    fonts = Path(app.builder.outdir) / WEBFONTS
    if not fonts.is_dir():
        return
    codepoints = site_codepoints(app.builder.outdir)
    for target in sorted(fonts.iterdir()):
        source = _theme_copy(app, target.name)
        if source is None:
            logger.warning(f"grader.site.fonts: the theme has no {target.name}; left as it is")
            continue
        cut_font(source, target, codepoints)


def setup(app):
    app.connect("build-finished", on_finished)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
