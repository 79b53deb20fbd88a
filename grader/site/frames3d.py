"""Sphinx extension: pages with a 3D view (``book/kinlab/view3d.py``) load ``frames3d.js``.

A 3D figure's cell writes the numbers of its scene as ``<script type="application/json"
class="kinlab-3d">`` beside its picture; ``book/_static/frames3d.js`` turns it into a view the
reader can orbit (three.js, loaded only when the figure comes near the view). Only the pages
that have one get the script, deferred like every other (``grader.site.html``).

>>> needs_view_script('<script type="application/json" class="kinlab-3d" data-poster="f">{}'
...                   '</script>')
True
>>> needs_view_script('<p>class="kinlab-3d"</p>')
False
"""

import re

SCRIPT = "frames3d.js"
MARK = re.compile(r'<script type="application/json" class="kinlab-3d"')


def needs_view_script(body):
    """Whether a page's HTML body holds a 3D view's numbers."""
    return bool(MARK.search(body or ""))


def on_page(app, pagename, templatename, context, doctree):
    if app.builder.format == "html" and needs_view_script(context.get("body")):
        app.add_js_file(SCRIPT, defer="defer", priority=650)  # this page only (Sphinx >= 3.5)


def setup(app):
    app.connect("html-page-context", on_page, priority=500)  # before grader.site.html (900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
