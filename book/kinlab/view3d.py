"""3D views a reader can turn on the static site: the numbers of a scene, no code.

A figure drawn in 3D (frames, points, the axis of a turn) is, on the website, also a *view* that
the reader can orbit and zoom (``book/_static/frames3d.js``, three.js). This module turns what
the caller computed with the reference functions (rotation matrices, origins, points) into the
plain numbers that view needs, written as JSON beside the figure's picture when the page is built:
the page ships no code, and the picture stays the poster and the fallback (no WebGL, print).

A scene is a list of *panels* (one picture each, side by side), a panel a list of *items* made by
:func:`frame`, :func:`point` and :func:`line`. A figure whose pictures a widget's controls choose
(:func:`kinlab.widgets.frame_stack`) gets one scene per combination of the control values, in the
widget's row-major order (:func:`follow`): the view listens to the controls, swaps the scene and
keeps its camera.

>>> import numpy as np
>>> v = View3D([[frame(np.eye(3), "A", alpha=0.4), point([0.5, 0, 0], "Q")]],
...            label="Frame {A} and a point Q", description="Q lies on x_A.")
>>> v.data["states"][0]["panels"][0][0]["R"]
[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
>>> '<script type="application/json" class="kinlab-3d">' in v._repr_html_()
True
"""

import html
import itertools
import json

import numpy as np

__all__ = ["frame", "point", "line", "View3D", "view3d", "follow", "rpy_panels"]

DIGITS = 3  # numbers in the JSON: 3 decimals, a tenth of a pixel in a 300 px view


def _numbers(name, value, shape):
    arr = np.asarray(value, dtype=float)
    if arr.shape != shape or not np.isfinite(arr).all():
        raise ValueError(
            f"{name} must be finite numbers of shape {shape}; got "
            f"{np.asarray(value).tolist()!r:.80}"
        )
    return [round(float(v), DIGITS) + 0.0 for v in arr.ravel()]  # + 0.0: no "-0.0"


def frame(R, name="", origin=(0.0, 0.0, 0.0), scale=1.0, alpha=1.0):
    """A frame: its axes are the columns of the 3x3 rotation ``R``, drawn from ``origin``.

    ``R`` goes row by row into the JSON (9 numbers). ``alpha`` below 1 draws it pale, as the
    pictures draw a reference frame. Fields at their defaults are left out.

    >>> frame(np.eye(3), "S", scale=0.8)
    {'kind': 'frame', 'R': [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0], 'name': 'S', 'scale': 0.8}
    """
    R = np.asarray(R, dtype=float)
    if R.shape == (4, 4):  # a homogeneous transform: its rotation and its origin
        R, origin = R[:3, :3], R[:3, 3]
    item = {
        "kind": "frame",
        "R": _numbers("R", R, (3, 3)),
        "o": _numbers("origin", origin, (3,)),
        "name": str(name),
        "scale": float(scale),
        "alpha": float(alpha),
    }
    for key, default in (("o", [0.0] * 3), ("name", ""), ("scale", 1.0), ("alpha", 1.0)):
        if item[key] == default:  # left out: frames3d.js knows the defaults
            del item[key]
    return item


def point(p, name="", dot=True):
    """A point ``p`` (3 numbers) with its name beside it.

    >>> point([1, 2, 0], "P")
    {'kind': 'point', 'p': [1.0, 2.0, 0.0], 'name': 'P'}
    """
    return {"kind": "point", "p": _numbers("p", p, (3,)), "name": str(name)}


def line(a, b, style="dashdot"):
    """A thin line from ``a`` to ``b``: ``"dashdot"`` (the axis of a turn), ``"dotted"`` (a link
    between points) or ``"solid"``.

    >>> line([0, 0, -1], [0, 0, 1])["style"]
    'dashdot'
    """
    if style not in ("dashdot", "dotted", "solid"):
        raise ValueError(f"style must be 'dashdot', 'dotted' or 'solid'; got {style!r}")
    return {
        "kind": "line",
        "a": _numbers("a", a, (3,)),
        "b": _numbers("b", b, (3,)),
        "style": style,
    }


def _panels(scene):
    """A scene as a list of panels (lists of items); a single list of items is one panel."""
    scene = list(scene)
    if scene and isinstance(scene[0], dict):
        scene = [scene]
    for panel in scene:
        if not all(isinstance(item, dict) and "kind" in item for item in panel):
            raise TypeError("a panel is a list of items made by frame(), point() and line()")
    return [list(panel) for panel in scene]


def _middle(states):
    """The middle of the box around everything the states draw (axes with their labels).

    >>> _middle([[[frame(np.eye(3))]]])
    array([0.585, 0.585, 0.585])
    """
    pts = []
    for panels in states:
        for items in panels:
            for item in items:
                if item["kind"] == "frame":
                    o, R = np.array(item.get("o", [0.0] * 3)), np.array(item["R"]).reshape(3, 3)
                    pts += [o] + [o + 1.17 * item.get("scale", 1.0) * R[:, j] for j in range(3)]
                elif item["kind"] == "point":
                    pts.append(np.array(item["p"]))
                else:
                    pts += [np.array(item["a"]), np.array(item["b"])]
    if not pts:
        return np.zeros(3)
    pts = np.array(pts)
    return ((pts.min(axis=0) + pts.max(axis=0)) / 2).round(DIGITS) + 0.0


class View3D:
    """The numbers of a 3D view, shown in a notebook as nothing but a JSON script.

    ``states`` is a list of scenes (one, or one per combination of the controls' values),
    ``descriptions`` their texts (one per state, or one for all), ``titles`` the panels' titles.
    ``controls`` (the number of values of each control) and ``initial`` (the index of each at
    the start) say which state the controls select; ``camera`` is ``(elevation, azimuth)`` in
    degrees, as matplotlib's ``view_init``; ``centre`` and ``extent`` the box the camera frames
    (the camera turns about the centre; default: the middle of what every state draws).
    ``width`` (px) and ``aspect`` (height / width) size the view where it has no poster to
    take them from; ``cols`` is the number of panels side by side (default: all), ``rows``
    labels for the rows of panels. ``poster``
    names the figure (its ``name``, the HTML id) whose picture the view stands in for; without
    it, the view follows the widget displayed before it in the same cell (:func:`follow`).
    """

    def __init__(
        self,
        states,
        label,
        description="",
        titles=(),
        controls=(),
        initial=(),
        camera=(22.0, 35.0),
        centre=None,
        extent=1.0,
        width=None,
        aspect=None,
        descriptions=None,
        cols=None,
        poster=None,
        rows=(),
    ):
        states = [_panels(s) for s in states]
        if not states:
            raise ValueError("a view needs at least one state")
        n_panels = {len(s) for s in states}
        if len(n_panels) != 1:
            raise ValueError(f"every state must have the same number of panels; got {n_panels}")
        controls, initial = [int(n) for n in controls], [int(i) for i in initial]
        if int(np.prod(controls)) != len(states):
            raise ValueError(
                f"controls {controls} select {int(np.prod(controls))} states; got {len(states)}"
            )
        if len(initial) != len(controls) or not all(0 <= i < n for i, n in zip(initial, controls)):
            raise ValueError(f"initial {initial} does not fit the controls {controls}")
        if descriptions is None:
            descriptions = [description] * len(states)
        if len(descriptions) != len(states):
            raise ValueError(f"{len(descriptions)} descriptions for {len(states)} states")
        if centre is None:
            centre = _middle(states)
        titles = [str(t) for t in titles]
        if titles and len(titles) != n_panels.pop():
            raise ValueError(f"{len(titles)} titles for {len(states[0])} panels")
        self.data = {
            "label": str(label),
            "titles": titles,
            "controls": controls,
            "initial": initial,
            "camera": [float(c) for c in camera],
            "centre": _numbers("centre", centre, (3,)),
            "extent": float(extent),
            "states": [{"panels": s, "text": str(d)} for s, d in zip(states, descriptions)],
        }
        if rows:
            self.data["rows"] = [str(r) for r in rows]
        if poster is not None:
            self.data["poster"] = str(poster)
        if cols is not None:
            self.data["cols"] = int(cols)
        if width is not None:
            self.data["width"] = int(width)
        if aspect is not None:
            self.data["aspect"] = float(aspect)

    def to_json(self):
        """The JSON, safe inside a ``<script>`` element (no ``</`` in it)."""
        return json.dumps(self.data, separators=(",", ":"), ensure_ascii=False).replace(
            "</", "<\\/"
        )

    def _repr_html_(self):
        poster = self.data.get("poster")
        mark = f' data-poster="{html.escape(poster)}"' if poster else ""
        return f'<script type="application/json" class="kinlab-3d"{mark}>{self.to_json()}</script>'


def view3d(scene, label, description, poster, **options):
    """A view of one scene (no controls) in place of the picture of the figure named ``poster``.

    Display it in a cell of its own after the figure's (myst-nb makes every output of a cell
    with figure options a figure).

    >>> view3d([frame(np.eye(3), "S")], "Frame {S}", "The frame {S}.", "fig-s").data["poster"]
    'fig-s'
    """
    return View3D([scene], label, description, poster=poster, **options)


def _control_values(widget):
    """The values of a control widget (SelectionSlider, ToggleButtons), in their order."""
    return [value for _, value in widget.options]


def follow(stack, scene, label, **options):
    """A view driven by the controls of a frame stack: ``scene(*values)`` for every combination.

    ``stack`` is what :func:`kinlab.widgets.frame_stack` (or a widget made with it) returned;
    the states come in its row-major order, so that the controls' indices select the same state
    as they select a picture. Each state's text is its picture's alt text. Display the stack,
    then this view (:func:`IPython.display.display` both, or return them from the cell).
    """
    values = [_control_values(w) for w in stack.controls]
    states = [scene(*combo) for combo in itertools.product(*values)]
    initial = [w.index for w in stack.controls]
    return View3D(
        states,
        label,
        controls=[len(v) for v in values],
        initial=initial,
        descriptions=list(stack.alts),
        **options,
    )


def rpy_panels(rotx, roty, rotz, compose, roll, pitch, yaw):
    """The six panels of the roll-pitch-yaw figure (:func:`kinlab.widgets.rpy_widget`).

    Top row: roll about x, pitch about the fixed y, yaw about the fixed z; bottom row: yaw about
    z, pitch about the new y', roll about the newest x''. Each panel: the frame before the turn
    (pale), after it (strong), and the axis of the turn (dash-dotted).

    >>> from scipy.spatial.transform import Rotation
    >>> rot = {a: (lambda t, a=a: Rotation.from_euler(a, t).as_matrix()) for a in "xyz"}
    >>> panels = rpy_panels(rot["x"], rot["y"], rot["z"], np.matmul, 0.1, 0.2, 0.3)
    >>> len(panels), panels[2][1]["R"] == panels[5][1]["R"]
    (6, True)
    """
    Rx, Ry, Rz = (
        np.asarray(f(a), dtype=float) for f, a in ((rotx, roll), (roty, pitch), (rotz, yaw))
    )
    fixed_2 = np.asarray(compose(Ry, Rx), dtype=float)
    moving_2 = np.asarray(compose(Rz, Ry), dtype=float)
    steps = [
        (np.eye(3), Rx, (1, 0, 0)),
        (Rx, fixed_2, (0, 1, 0)),
        (fixed_2, compose(Rz, fixed_2), (0, 0, 1)),
        (np.eye(3), Rz, (0, 0, 1)),
        (Rz, moving_2, Rz[:, 1]),
        (moving_2, compose(moving_2, Rx), moving_2[:, 0]),
    ]
    panels = []
    for k, (before, now, turn) in enumerate(steps):
        a = 1.25 * np.asarray(turn, dtype=float)
        panels.append(
            [
                frame(before, alpha=0.25, scale=0.85),
                frame(now, "B" if k % 3 == 2 else "", scale=0.85),
                line(-a, a),
            ]
        )
    return panels


RPY_TITLES = (
    "1. roll about x",
    "2. pitch about fixed y",
    "3. yaw about fixed z",
    "1. yaw about z",
    "2. pitch about new y′",
    "3. roll about newest x″",
)
