"""Matplotlib drawing for the course-book: frames, points, the 2R arm, the e-puck, workspaces.

Every function here draws data it is given (axes as matrix columns, points, poses); none computes
a rotation, a transform, forward kinematics or odometry. Those are yours to write: pass their
results in.

Frames tell their axes apart three ways, so the pictures read in greyscale and for colour-blind
readers alike: x is a solid vermillion line, y a dashed bluish-green one, z a dotted blue one, and
each axis tip carries its label (``x_B``). Colours are the Okabe-Ito palette.

>>> import matplotlib
>>> matplotlib.use("Agg")
>>> from matplotlib.figure import Figure
>>> ax = plane(Figure().subplots(), 1.5)
>>> lines = draw_frame_2d(ax, [[0, -1], [1, 0]], origin=(0.5, 0.5), name="B")
>>> [line.get_linestyle() for line in lines]
['-', '--']
"""

import numpy as np
from matplotlib.patches import Circle, Polygon, Rectangle
from matplotlib.transforms import Affine2D

__all__ = [
    "OKABE_ITO",
    "AXIS_STYLE",
    "plane",
    "space",
    "draw_frame_2d",
    "draw_frame_3d",
    "draw_point",
    "draw_arm",
    "draw_workspace",
    "draw_epuck",
    "draw_path",
    "draw_linkage",
]

OKABE_ITO = {
    "black": "#000000",
    "orange": "#E69F00",
    "sky blue": "#56B4E9",
    "bluish green": "#009E73",
    "yellow": "#F0E442",
    "blue": "#0072B2",
    "vermillion": "#D55E00",
    "reddish purple": "#CC79A7",
    "grey": "#999999",
}
"""The Okabe-Ito colour-blind-safe palette (plus a neutral grey)."""

AXIS_STYLE = (
    {"label": "x", "color": OKABE_ITO["vermillion"], "linestyle": "-"},
    {"label": "y", "color": OKABE_ITO["bluish green"], "linestyle": "--"},
    {"label": "z", "color": OKABE_ITO["blue"], "linestyle": ":"},
)
"""How the x, y and z axes of a frame are drawn: colour, line style and label all differ."""


def _array(name, value, shape):
    """``value`` as a finite float array of the given shape (None in ``shape`` = any length)."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(
            f"{name} must be an array of real numbers; got {type(value).__name__} {value!r:.60}"
        ) from None
    if arr.ndim != len(shape) or any(w is not None and w != n for w, n in zip(shape, arr.shape)):
        want = "(" + ", ".join("N" if w is None else str(w) for w in shape) + ")"
        raise ValueError(f"{name} must have shape {want}; got shape {arr.shape}")
    if not np.isfinite(arr).all():
        raise ValueError(f"{name} must be finite; got {arr.tolist()!r:.80}")
    return arr


def _matrix(name, R, sizes):
    R = np.asarray(R, dtype=float)
    if R.ndim != 2 or R.shape[0] != R.shape[1] or R.shape[0] not in sizes:
        want = " or ".join(f"{n}x{n}" for n in sizes)
        raise ValueError(
            f"{name} must be a {want} matrix whose columns are the frame's axes; "
            f"got shape {R.shape}"
        )
    return _array(name, R, R.shape)


def plane(ax, limit, title=None, grid=True):
    """Prepare a 2D axes: equal aspect, limits ``[-limit, limit]`` or ``(xmin, xmax, ymin, ymax)``.

    Returns ``ax`` so calls chain.
    """
    if np.ndim(limit) == 0:
        xmin, xmax, ymin, ymax = -float(limit), float(limit), -float(limit), float(limit)
    else:
        lim = _array("limit", limit, (4,))
        xmin, xmax, ymin, ymax = lim
    if not (xmin < xmax and ymin < ymax):
        raise ValueError(f"limit must give xmin < xmax and ymin < ymax; got {limit!r}")
    ax.set_xlim(xmin, xmax)
    ax.set_ylim(ymin, ymax)
    ax.set_aspect("equal")
    if grid:
        ax.grid(True, color="#dddddd", linewidth=0.6)
        ax.set_axisbelow(True)
    if title:
        ax.set_title(title, fontsize=9)
    ax.tick_params(labelsize=7)
    return ax


def _axis_label(ax, at, style, name, alpha):
    """The label ``x_name`` (``style``'s letter and colour) of a frame's axis, centred at ``at``
    (2 or 3 coordinates: a 2D or a 3D axes)."""
    sub = f"_{{{name}}}" if name else ""
    ax.text(
        *at,
        f"${style['label']}{sub}$",
        color=style["color"],
        ha="center",
        va="center",
        fontsize=9,
        alpha=alpha,
    )


def draw_frame_2d(ax, R, origin=(0.0, 0.0), name="", scale=1.0, alpha=1.0, labels=True, tag=True):
    """Draw a planar frame whose axes are the columns of ``R`` (2x2), at ``origin``.

    The axes are arrows of length ``scale``; tips are labelled ``x_name``, ``y_name`` and, with
    ``tag``, the origin ``{name}``.
    Returns the two shaft lines (x then y).
    """
    R = _matrix("R", R, (2,))
    o = _array("origin", origin, (2,))
    shafts = []
    for j, style in enumerate(AXIS_STYLE[:2]):
        tip = o + scale * R[:, j]
        (line,) = ax.plot(
            [o[0], tip[0]],
            [o[1], tip[1]],
            color=style["color"],
            linestyle=style["linestyle"],
            linewidth=2,
            alpha=alpha,
            solid_capstyle="butt",
        )
        ax.annotate(
            "",
            xy=tip,
            xytext=o + 0.8 * scale * R[:, j],
            arrowprops={
                "arrowstyle": "-|>",
                "color": style["color"],
                "lw": 0,
                "alpha": alpha,
                "mutation_scale": 12,
                "shrinkA": 0,
                "shrinkB": 0,
            },
        )
        if labels:
            _axis_label(ax, o + 1.16 * scale * R[:, j], style, name, alpha)
        shafts.append(line)
    ax.plot(*o, "o", color=OKABE_ITO["black"], markersize=3, alpha=alpha)
    if name and labels and tag:
        ax.text(
            o[0] - 0.12 * scale,
            o[1] - 0.12 * scale,
            f"{{{name}}}",
            fontsize=9,
            ha="right",
            va="top",
            alpha=alpha,
        )
    return shafts


def draw_frame_3d(ax, R, origin=(0.0, 0.0, 0.0), name="", scale=1.0, alpha=1.0):
    """Draw a 3D frame (axes = columns of the 3x3 ``R``) at ``origin`` on a 3D axes.

    Returns the three axis lines (x, y, z).
    """
    R = _matrix("R", R, (3,))
    o = _array("origin", origin, (3,))
    lines = []
    for j, style in enumerate(AXIS_STYLE):
        tip = o + scale * R[:, j]
        (line,) = ax.plot(
            *zip(o, tip),
            color=style["color"],
            linestyle=style["linestyle"],
            linewidth=2.2,
            alpha=alpha,
        )
        ax.plot(*([c] for c in tip), marker="o", markersize=3.5, color=style["color"], alpha=alpha)
        _axis_label(ax, o + 1.18 * scale * R[:, j], style, name, alpha)
        lines.append(line)
    return lines


def space(ax, limit, title=None):
    """Prepare a 3D axes: a cube ``[-limit, limit]^3`` with equal aspect, light panes, no ticks."""
    limit = float(limit)
    if not limit > 0:
        raise ValueError(f"limit must be positive; got {limit}")
    for setter in (ax.set_xlim, ax.set_ylim, ax.set_zlim):
        setter(-limit, limit)
    ax.set_box_aspect((1, 1, 1))
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_ticklabels([])
        axis.set_pane_color((0.97, 0.97, 0.97, 1.0))
        axis._axinfo["grid"]["color"] = "#dddddd"
        axis._axinfo["grid"]["linewidth"] = 0.5
    if title:
        ax.set_title(title, fontsize=9)
    return ax


def draw_point(ax, p, label=None, color=OKABE_ITO["reddish purple"], marker="o", offset=(6, 6)):
    """Mark a point ``p`` (2 or 3 coordinates), with an optional label beside it."""
    p = np.asarray(p, dtype=float)
    p = _array("p", p, (p.shape[0] if p.ndim == 1 and p.shape[0] in (2, 3) else 2,))
    (mark,) = ax.plot(
        *([c] for c in p),
        marker=marker,
        color=color,
        markersize=7,
        markeredgecolor="black",
        markeredgewidth=0.6,
        linestyle="none",
    )
    if label:
        if p.size == 2:
            ax.annotate(
                label, p, xytext=offset, textcoords="offset points", fontsize=9, color="black"
            )
        else:
            ax.text(*p, " " + label, fontsize=9)
    return mark


def draw_arm(ax, joints, color=OKABE_ITO["blue"], alpha=1.0, label=None, linestyle="-"):
    """Draw a planar serial arm through ``joints``: an (n, 2) array, base first, tip last.

    Example: ``draw_arm(ax, joint_positions_2r(q1, q2, l1, l2))`` with your own
    ``joint_positions_2r``. Returns the link line.
    """
    pts = _array("joints", joints, (None, 2))
    if len(pts) < 2:
        raise ValueError(f"joints must hold at least the base and the tip (2 rows); got {len(pts)}")
    (links,) = ax.plot(
        pts[:, 0],
        pts[:, 1],
        color=color,
        linewidth=4,
        alpha=alpha,
        solid_capstyle="round",
        linestyle=linestyle,
        label=label,
        zorder=3,
    )
    ax.plot(
        pts[:-1, 0],
        pts[:-1, 1],
        "o",
        color="white",
        markeredgecolor="black",
        markersize=6,
        alpha=alpha,
        zorder=4,
    )
    ax.plot(
        pts[-1, 0],
        pts[-1, 1],
        "s",
        color=OKABE_ITO["orange"],
        markeredgecolor="black",
        markersize=6,
        alpha=alpha,
        zorder=4,
    )
    size = 0.06 * float(np.abs(pts).max() or 1.0)
    ax.add_patch(
        Polygon(
            [[-size, -1.6 * size], [size, -1.6 * size], [0, 0]],
            closed=True,
            color=OKABE_ITO["grey"],
            zorder=2,
            alpha=alpha,
        )
    )
    return links


def draw_linkage(ax, points, bars, joints, ground=(), color=OKABE_ITO["blue"]):
    """Draw a planar mechanism: ``points`` ``{name: (x, y)}``; ``bars`` pairs of point names (a
    bar of three or more names is one rigid body); ``joints`` ``{name: "R" or "P"}`` (a revolute
    joint is a white circle, a prismatic one a white square); ``ground`` the points fixed to the
    ground (a grey wedge under each). Returns the bar lines.

    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from matplotlib.figure import Figure
    >>> ax = Figure().subplots()
    >>> len(draw_linkage(ax, {"A": (0, 0), "B": (1, 0)}, [("A", "B")], {"A": "R"}, ground="A"))
    1
    """
    pts = {k: _array(f"points[{k!r}]", v, (2,)) for k, v in points.items()}
    lines = []
    for bar in bars:
        xy = np.array([pts[k] for k in bar] + ([pts[bar[0]]] if len(bar) > 2 else []))
        (line,) = ax.plot(
            xy[:, 0], xy[:, 1], color=color, linewidth=4, solid_capstyle="round", zorder=3
        )
        lines.append(line)
    span = max(float(np.ptp(np.array(list(pts.values())), axis=0).max()), 1e-9)
    for name in ground:
        x, y = pts[name]
        size = 0.05 * span
        ax.add_patch(
            Polygon(
                [[x - size, y - 1.6 * size], [x + size, y - 1.6 * size], [x, y]],
                closed=True,
                color=OKABE_ITO["grey"],
                zorder=2,
            )
        )
    for name, kind in joints.items():
        ax.plot(
            *pts[name],
            "o" if kind == "R" else "s",
            color="white",
            markeredgecolor="black",
            markersize=8 if kind == "R" else 10,
            zorder=4,
        )
    ax.set_aspect("equal")
    ax.axis("off")
    return lines


def draw_workspace(ax, tips, inner=None, outer=None, color=OKABE_ITO["sky blue"]):
    """Scatter sampled tip positions ``tips`` (N, 2); optionally outline the annulus radii.

    ``inner``/``outer`` are radii you computed (for the 2R arm, ``|l1 - l2|`` and ``l1 + l2``).
    With no tips, only the circles are drawn. Returns the scatter (or None).
    """
    pts = _array("tips", tips, (None, 2))
    dots = None
    if len(pts):
        dots = ax.scatter(
            pts[:, 0],
            pts[:, 1],
            s=1.5,
            color=color,
            alpha=0.5,
            linewidths=0,
            label=f"{len(pts)} FK samples",
            rasterized=True,
        )
    for radius, style in ((inner, ":"), (outer, "--")):
        if radius is not None:
            if not float(radius) >= 0:
                raise ValueError(f"workspace radii must be non-negative; got {radius}")
            ax.add_patch(
                Circle(
                    (0, 0), float(radius), fill=False, linestyle=style, color="black", linewidth=1.2
                )
            )
    return dots


def draw_epuck(
    ax,
    pose,
    radius=0.037,
    axle_length=0.052,
    wheel_radius=0.0205,
    color=OKABE_ITO["orange"],
    alpha=1.0,
    zorder=5,
):
    """Draw an e-puck seen from above at ``pose = (x, y, theta)``: body, two wheels, heading.

    The body is drawn in the robot frame (x forward) and placed by matplotlib's own transform,
    so nothing here computes where the robot is: ``pose`` is yours.
    """
    x, y, theta = _array("pose", pose, (3,))
    place = Affine2D().rotate(theta).translate(x, y) + ax.transData
    body = Circle(
        (0, 0),
        radius,
        facecolor=color,
        edgecolor="black",
        linewidth=0.8,
        alpha=alpha,
        transform=place,
        zorder=zorder,
    )
    ax.add_patch(body)
    half, w = axle_length / 2, 0.25 * wheel_radius
    for side in (-1, 1):
        ax.add_patch(
            Rectangle(
                (-wheel_radius, side * half - w),
                2 * wheel_radius,
                2 * w,
                facecolor="black",
                alpha=alpha,
                transform=place,
                zorder=zorder + 1,
            )
        )
    ax.add_patch(
        Polygon(
            [[0.9 * radius, 0], [0.1 * radius, 0.35 * radius], [0.1 * radius, -0.35 * radius]],
            closed=True,
            facecolor="white",
            edgecolor="black",
            linewidth=0.6,
            alpha=alpha,
            transform=place,
            zorder=zorder + 2,
        )
    )
    return body


def draw_path(ax, poses, label=None, color=OKABE_ITO["blue"], linestyle="-", linewidth=1.6):
    """Draw the path through ``poses`` (N, 3) or points (N, 2). Returns the line."""
    arr = np.asarray(poses, dtype=float)
    width = arr.shape[1] if arr.ndim == 2 and arr.shape[1] in (2, 3) else 3
    pts = _array("poses", arr, (None, width))
    (line,) = ax.plot(
        pts[:, 0], pts[:, 1], color=color, linestyle=linestyle, linewidth=linewidth, label=label
    )
    return line
