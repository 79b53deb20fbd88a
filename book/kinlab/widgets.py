"""Function-driven widgets: you hand in the kinematics functions, the widget only draws.

Every widget here is a stack of pictures rendered once, when the widget is built, from the
functions you pass (the reference on the website, your own in an exercise notebook). Each slider's
``index`` is linked to a ``Stack``'s ``selected_index`` with ``jslink``, so moving the slider flips
pictures in the browser: it works on the static website with no kernel, and just the same in a
live notebook. Two controls make a stack of stacks (the outer one follows the first control, each
inner one the second).

Frames are small 16-colour palette PNGs sharing one ``Layout``, so a page with ~100 frames stays
a few hundred KB. Each frame is an ``<img>`` with its own ``alt`` text (the control settings and
what the picture shows), inside an ``HTML`` widget: the ``Image`` widget has no alt text.

>>> import numpy as np
>>> w = frame_stack(lambda fig, a: fig.subplots().plot([0, a]), [angle_control("a", [0, 1])])
>>> len(w.stacks[0].children), len(w.links)
(2, 1)
"""

import base64
import html
import io
from dataclasses import dataclass

import ipywidgets as W
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from PIL import Image

from . import draw as D

__all__ = [
    "Control",
    "angle_control",
    "value_control",
    "choice_control",
    "render_png",
    "FrameStack",
    "frame_stack",
    "rotation_widget",
    "nested_frames_widget",
    "arm_widget",
    "epuck_widget",
]


@dataclass(frozen=True)
class Control:
    """One control of a frame stack: its values (passed to the drawing) and their labels.

    ``kind`` is ``"slider"`` (a ``SelectionSlider``) or ``"buttons"`` (``ToggleButtons``).
    """

    description: str
    values: tuple
    labels: tuple
    kind: str = "slider"
    initial: int = 0

    def __post_init__(self):
        if len(self.values) == 0:
            raise ValueError(f"control {self.description!r} needs at least one value")
        if len(self.labels) != len(self.values):
            raise ValueError(
                f"control {self.description!r}: {len(self.labels)} labels for "
                f"{len(self.values)} values"
            )
        if len(set(self.labels)) != len(self.labels):
            raise ValueError(
                f"control {self.description!r}: labels must be distinct; got {list(self.labels)}"
            )
        if self.kind not in ("slider", "buttons"):
            raise ValueError(f"control kind must be 'slider' or 'buttons'; got {self.kind!r}")
        if not 0 <= self.initial < len(self.values):
            raise ValueError(
                f"control {self.description!r}: initial index {self.initial} is "
                f"outside 0..{len(self.values) - 1}"
            )

    def widget(self):
        options = list(zip(self.labels, self.values))
        style = {"description_width": "initial"}
        if self.kind == "buttons":
            return W.ToggleButtons(
                options=options, index=self.initial, description=self.description, style=style
            )
        return W.SelectionSlider(
            options=options,
            index=self.initial,
            description=self.description,
            continuous_update=True,
            readout=True,
            style=style,
            layout=W.Layout(width="min(100%, 420px)"),
        )


def _values(name, values):
    arr = np.asarray(values, dtype=float)
    if arr.ndim != 1 or arr.size == 0 or not np.isfinite(arr).all():
        raise ValueError(
            f"{name} must be a non-empty 1-D list of finite numbers; got "
            f"{np.asarray(values).tolist()!r:.80}"
        )
    return arr


def _nearest(values, target):
    return int(np.argmin(np.abs(values - target)))


def angle_control(description, angles, initial=0.0):
    """A slider over ``angles`` (radians), with the readout in degrees.

    ``initial`` is the angle (radians) the slider starts at (the nearest one in ``angles``).

    >>> angle_control("q1", np.radians([0, 90])).labels
    ('0°', '90°')
    """
    angles = _values("angles", angles)
    labels = tuple(f"{np.degrees(a):.0f}°" for a in angles)
    return Control(
        description, tuple(float(a) for a in angles), labels, initial=_nearest(angles, initial)
    )


def value_control(description, values, unit="", fmt="{:g}", initial=0.0):
    """A slider over numeric ``values`` labelled with ``fmt`` and ``unit`` (e.g. rad/s).

    >>> value_control("speed", [-1, 0, 1.5], "rad/s").labels
    ('-1 rad/s', '0 rad/s', '1.5 rad/s')
    """
    values = _values("values", values)
    labels = tuple((fmt.format(v) + (f" {unit}" if unit else "")) for v in values)
    return Control(
        description, tuple(float(v) for v in values), labels, initial=_nearest(values, initial)
    )


def choice_control(description, names, initial=0):
    """Toggle buttons choosing between ``names`` (the drawing receives the name).

    >>> choice_control("axis", ["x", "y", "z"]).kind
    'buttons'
    """
    names = tuple(str(n) for n in names)
    return Control(description, names, names, kind="buttons", initial=initial)


def _palette():
    """16 colours: white, greys, black, the Okabe-Ito colours and pale versions of four of them."""
    hexes = ["#ffffff", "#dddddd", "#999999", "#555555", "#000000"]
    hexes += [
        D.OKABE_ITO[k]
        for k in (
            "vermillion",
            "bluish green",
            "blue",
            "orange",
            "sky blue",
            "reddish purple",
            "yellow",
        )
    ]
    hexes += ["#eebb99", "#99d3c3", "#99c4e0", "#f5d899"]  # drawn with alpha over white
    rgb = [int(h[i : i + 2], 16) for h in hexes for i in (1, 3, 5)]
    pal = Image.new("P", (1, 1))
    pal.putpalette(rgb + rgb[:3] * (256 - len(hexes)))
    return pal


_PALETTE = _palette()


def render_png(draw, width=260, height=260, dpi=100):
    """Call ``draw(fig)`` on a fresh ``width`` x ``height`` px figure; return a palette PNG (bytes).

    Pixels are mapped (no dithering) to a fixed 16-colour palette of white, greys, black and the
    Okabe-Ito colours, which keeps the colours exact and line drawings ~1-4 KB.
    """
    if not (40 <= width <= 2000 and 40 <= height <= 2000):
        raise ValueError(f"width and height must be 40..2000 px; got {width} x {height}")
    fig = Figure(figsize=(width / dpi, height / dpi), dpi=dpi)
    FigureCanvasAgg(fig)
    draw(fig)
    raw = io.BytesIO()
    fig.savefig(raw, format="png", dpi=dpi, facecolor="white")
    img = Image.open(raw).convert("RGB").quantize(palette=_PALETTE, dither=Image.Dither.NONE)
    out = io.BytesIO()
    img.save(out, format="png", optimize=True, bits=4)  # 16 palette entries, not 256: -30%
    return out.getvalue()


class FrameStack(W.VBox):
    """The widget returned by :func:`frame_stack`: controls above, pictures below.

    Python attributes (not synced): ``controls`` (the control widgets), ``stacks`` (every Stack,
    outermost first), ``images`` (every frame's ``HTML`` widget, in row-major order of the control
    values), ``pngs`` (each frame's PNG bytes), ``alts`` (each frame's alt text) and ``links``
    (the jslinks between control indices and stack indices).
    """


def _img_tag(png, alt, width, height):
    """An ``<img>`` showing ``png`` inline (a data URI), with its alt text and size.

    >>> _img_tag(b"", "a <b>", 20, 10).split(" style=")[0]
    '<img src="data:image/png;base64," alt="a &lt;b&gt;" width="20" height="10"'
    """
    data = base64.b64encode(png).decode("ascii")
    return (
        f'<img src="data:image/png;base64,{data}" alt="{html.escape(alt)}" width="{width}" '
        f'height="{height}" style="max-width: 100%; height: auto; display: block">'
    )


def frame_stack(draw, controls, width=260, height=260, alt=""):
    """A widget showing ``draw(fig, v1, v2, ...)`` for every combination of control values.

    ``controls`` is a list of :class:`Control` (one or two, more work but multiply the frames).
    Each frame is rendered once, now; the controls flip between them with ``jslink``. Each
    picture's ``alt`` text (also in ``box.alts``, same order as ``box.images``) is ``alt``, the
    control settings, and whatever string ``draw`` returns (e.g. the numbers it printed in the
    picture). (Not a ``tooltip``: the widget manager's ``updateTooltip`` reads
    ``model.description.length``, which an Image or a Stack lacks, so the view fails to render.)
    """
    controls = list(controls)
    if not controls or not all(isinstance(c, Control) for c in controls):
        raise TypeError(
            "controls must be a non-empty list of Control (see angle_control, "
            "value_control, choice_control)"
        )
    image_layout = W.Layout(width=f"{width}px", max_width="100%", height="auto")
    stack_layout = W.Layout()
    widgets = [c.widget() for c in controls]
    box = FrameStack(children=[*widgets])
    box.controls, box.stacks, box.images, box.links, box.alts = widgets, [], [], [], []
    box.pngs = []

    def describe(labels, said):
        text = ", ".join(f"{c.description} = {label}" for c, label in zip(controls, labels))
        if isinstance(said, str) and said:
            text += ": " + said
        return f"{alt} ({text})" if alt else text

    def build(level, chosen, labels):
        control = controls[level]
        stack = W.Stack(layout=stack_layout)
        box.stacks.append(stack)
        children = []
        for value, label in zip(control.values, control.labels):
            if level < len(controls) - 1:
                children.append(build(level + 1, (*chosen, value), (*labels, label)))
                continue
            said = []
            png = render_png(lambda fig: said.append(draw(fig, *chosen, value)), width, height)
            text = describe((*labels, label), said[0])
            image = W.HTML(value=_img_tag(png, text, width, height), layout=image_layout)
            box.alts.append(text)
            box.pngs.append(png)
            box.images.append(image)
            children.append(image)
        stack.children = children
        stack.selected_index = control.initial
        box.links.append(W.jslink((widgets[level], "index"), (stack, "selected_index")))
        return stack

    box.children = [*widgets, build(0, (), ())]
    return box


def _shown(args):
    """Arguments as a short text for messages: numbers to 3 digits, arrays by their shape."""

    def one(a):
        if isinstance(a, np.ndarray):
            return f"array of shape {a.shape}"
        return f"{a:.3g}" if isinstance(a, (float, np.floating)) else repr(a)

    return ", ".join(one(a) for a in args)


def _call(fname, func, args, shape_ok, want):
    """Call a user's function and check the shape of what it returns, naming it if wrong."""
    try:
        out = np.asarray(func(*args), dtype=float)
    except Exception as err:  # a student's function failing: say which call failed
        raise RuntimeError(f"{fname}({_shown(args)}) raised {type(err).__name__}: {err}") from err
    if not shape_ok(out.shape):
        raise ValueError(f"{fname}({_shown(args)}) returned shape {out.shape}; expected {want}")
    if not np.isfinite(out).all():
        raise ValueError(
            f"{fname}({_shown(args)}) returned non-finite values: {out.tolist()!r:.80}"
        )
    return out


def _matrix_text(M):
    rows = [" ".join(f"{round(v, 2) + 0.0:+.2f}" for v in row) for row in M]  # no "-0.00"
    return "\n".join(rows)


def rotation_widget(rotations, angles=None, names=("A", "B"), width=None):
    """A frame {B} rotated from {A} by an angle: ``rotations`` maps an angle (rad) to ``R_AB``.

    ``rotations`` is one function (2x2 or 3x3 result) or a dict ``{label: function}`` (toggle
    buttons choose one, e.g. ``{"x": rotx, "y": roty, "z": rotz}``). The matrix is printed under
    the picture. ``angles`` default: -180..165 degrees in 15-degree steps (30 for 3D pictures,
    which weigh more).
    """
    funcs = rotations if isinstance(rotations, dict) else {"R": rotations}
    if not funcs or not all(callable(f) for f in funcs.values()):
        raise TypeError("rotations must be a function angle -> R_AB or a dict of such functions")
    a, b = names
    sizes = {}

    def rotation(label, angle):
        fname = getattr(funcs[label], "__name__", label)
        R = _call(
            fname,
            funcs[label],
            (float(angle),),
            lambda s: len(s) == 2 and s[0] == s[1] and s[0] in (2, 3),
            "a 2x2 or 3x3 rotation matrix",
        )
        sizes.setdefault(R.shape[0], fname)
        if len(sizes) > 1:
            raise ValueError(f"rotations mix 2D and 3D matrices ({sizes}); use one kind")
        return R

    planar = rotation(next(iter(funcs)), 0.0).shape[0] == 2
    if angles is None:
        angles = np.radians(np.arange(-180, 180, 15 if planar else 30))
    width = width or (260 if planar else 230)

    def picture(fig, label, angle):
        R = rotation(label, angle)
        title = f"{{{b}}} turned about {label}" if len(funcs) > 1 else None
        if R.shape[0] == 2:
            ax = D.plane(fig.add_axes((0.13, 0.24, 0.83, 0.70)), 1.45, title)
            D.draw_frame_2d(ax, np.eye(2), name=a, alpha=0.4, tag=False)
            D.draw_frame_2d(ax, R, name=b, tag=False)
        else:
            ax = D.space(fig.add_axes((0.0, 0.2, 1.0, 0.72), projection="3d"), 1.0)
            if title:
                fig.text(0.5, 0.95, title, ha="center", fontsize=9)
            ax.view_init(elev=22, azim=35)
            D.draw_frame_3d(ax, np.eye(3), name=a, alpha=0.4)
            D.draw_frame_3d(ax, R, name=b)
        fig.text(0.05, 0.1, f"$^{{{a}}}_{{{b}}}R$ =", fontsize=10, va="center")
        fig.text(0.28, 0.1, _matrix_text(R), family="monospace", fontsize=8.5, va="center")
        return "R_" + a + b + " = [" + "; ".join(_matrix_text(R).split("\n")) + "]"

    controls = [angle_control("angle", angles, initial=np.radians(30))]
    if len(funcs) > 1:
        controls.insert(0, choice_control("axis", list(funcs)))
        draw = picture
    else:

        def draw(fig, angle):
            return picture(fig, "R", angle)

    return frame_stack(
        draw,
        controls,
        width=width,
        height=int(width * 1.2),
        alt=f"Frame {{{b}}} (strong) rotated inside frame {{{a}}} (pale)",
    )


def nested_frames_widget(
    frame_B, transform_point, q_B, controls=None, limit=2.0, width=280, show_matrix=False
):
    """A point Q fixed in a frame {B} that moves inside {A}; shows ^B Q and the ^A Q you compute.

    ``frame_B(*values)`` returns the planar transform ``T_AB`` (3x3) for the control values (by
    default one slider, the angle of {B} in radians); ``transform_point(T_AB, q_B)`` returns Q in
    {A}. ``q_B`` is Q's (constant) coordinates in {B}. ``show_matrix`` prints ``T_AB`` too.
    """
    q_B = D._array("q_B", q_B, (2,))
    if controls is None:
        controls = [
            angle_control("θ of {B}", np.radians(np.arange(-180, 180, 15)), initial=np.radians(30))
        ]
    fname = getattr(frame_B, "__name__", "frame_B")
    tname = getattr(transform_point, "__name__", "transform_point")

    def draw(fig, *values):
        T = _call(
            fname,
            frame_B,
            tuple(float(v) for v in values),
            lambda s: s == (3, 3),
            "a 3x3 planar homogeneous transform T_AB",
        )
        q_A = _call(
            tname, transform_point, (T, q_B), lambda s: s == (2,), "the 2 coordinates of Q in {A}"
        )
        bottom = 0.3 if show_matrix else 0.2
        ax = D.plane(fig.add_axes((0.08, bottom, 0.88, 0.96 - bottom)), limit)
        D.draw_frame_2d(ax, np.eye(2), name="A", scale=0.6)
        D.draw_frame_2d(ax, T[:2, :2], origin=T[:2, 2], name="B", scale=0.6)
        ax.plot(*zip(T[:2, 2], q_A), color=D.OKABE_ITO["grey"], linestyle="-.", linewidth=1)
        ax.plot(
            *zip((0, 0), q_A), color=D.OKABE_ITO["reddish purple"], linestyle=":", linewidth=1.2
        )
        D.draw_point(ax, q_A, "Q")
        fig.text(
            0.03,
            bottom - 0.12,
            f"$^BQ$ = ({q_B[0]:.2f}, {q_B[1]:.2f})    $^AQ$ = ({q_A[0]:.2f}, {q_A[1]:.2f})",
            fontsize=9,
        )
        if show_matrix:
            fig.text(0.03, 0.08, "$^A_BT$ =", fontsize=10, va="center")
            fig.text(0.27, 0.08, _matrix_text(T), family="monospace", fontsize=8, va="center")
        return (
            f"origin of {{B}} at ({T[0, 2]:.2f}, {T[1, 2]:.2f}), B_Q = ({q_B[0]:.2f}, "
            f"{q_B[1]:.2f}), A_Q = ({q_A[0]:.2f}, {q_A[1]:.2f})"
        )

    height = int(width * (1.25 if show_matrix else 1.1))
    return frame_stack(
        draw,
        controls,
        width=width,
        height=height,
        alt="Frame {B} inside frame {A}, with a point Q fixed in {B}",
    )


def arm_widget(
    joint_positions,
    l1,
    l2,
    q1_values=None,
    q2_values=None,
    joint_space=False,
    is_singular=None,
    width=None,
):
    """The 2R arm for every (q1, q2): ``joint_positions(q1, q2, l1, l2)`` gives base, elbow, tip.

    With ``joint_space=True`` a second panel shows the same configuration as a point in joint
    space, next to the arm in Cartesian space. ``is_singular(q1, q2, l1, l2)`` (optional) flags
    singular configurations in the picture. Angle defaults: q1 0..315 in 45-degree steps and q2
    -150..180 in 30-degree steps (96 frames, about 300 KB of page).
    """
    l1, l2 = float(l1), float(l2)
    if not (l1 > 0 and l2 > 0):
        raise ValueError(f"link lengths l1, l2 must be positive; got {l1}, {l2}")
    q1_values = np.radians(np.arange(0, 360, 45)) if q1_values is None else q1_values
    q2_values = np.radians(np.arange(-150, 181, 30)) if q2_values is None else q2_values
    q1_deg, q2_deg = (
        np.degrees(_values("q1_values", q1_values)),
        np.degrees(_values("q2_values", q2_values)),
    )
    reach = 1.08 * (l1 + l2)
    name = getattr(joint_positions, "__name__", "joint_positions")
    width = width or (400 if joint_space else 220)
    height = 220 if joint_space else width

    def draw(fig, q1, q2):
        pts = _call(
            name,
            joint_positions,
            (q1, q2, l1, l2),
            lambda s: len(s) == 2 and s[1] == 2 and s[0] >= 2,
            "an (n, 2) array of points: base, elbow, tip",
        )
        if joint_space:
            jax = fig.add_axes((0.12, 0.24, 0.34, 0.66))
            jax.set_xlim(q1_deg.min() - 15, q1_deg.max() + 15)
            jax.set_ylim(q2_deg.min() - 15, q2_deg.max() + 15)
            jax.tick_params(labelsize=7)
            jax.grid(True, color="#dddddd", linewidth=0.6)
            jax.set_xlabel("q₁ (°)", fontsize=8, labelpad=1)
            jax.set_ylabel("q₂ (°)", fontsize=8, labelpad=0)
            jax.set_title("joint space", fontsize=9)
            jax.plot(
                np.degrees(q1),
                np.degrees(q2),
                "o",
                color=D.OKABE_ITO["blue"],
                markeredgecolor="black",
            )
            ax = D.plane(fig.add_axes((0.56, 0.24, 0.4, 0.66)), reach, "Cartesian space")
        else:
            ax = D.plane(fig.add_axes((0.04, 0.16, 0.92, 0.8)), reach)
        ax.set_xticklabels([])
        ax.set_yticklabels([])
        D.draw_arm(ax, pts)
        tip = pts[-1]
        text = f"tip ({tip[0]:+.2f}, {tip[1]:+.2f})"
        if is_singular is not None and bool(is_singular(q1, q2, l1, l2)):
            text += "  singular!"
        fig.text(0.5, 0.05, text, ha="center", fontsize=9)
        return text

    controls = [
        angle_control("q₁", q1_values, initial=np.radians(60)),
        angle_control("q₂", q2_values, initial=np.radians(60)),
    ]
    alt = "2R arm" + (" in joint space and in Cartesian space" if joint_space else "")
    return frame_stack(draw, controls, width=width, height=height, alt=alt)


def epuck_widget(integrate, r, d, speeds=None, duration=3.0, dt=0.064, limit=0.4, width=260):
    """The e-puck driving for ``duration`` s at constant wheel speeds, one frame per speed pair.

    ``integrate(dphi_l, dphi_r, r, d)`` turns per-step wheel increments (rad) into poses
    ``(N + 1, 3)``, as ``integrate_odometry`` does. ``speeds`` (rad/s) defaults to -6..6 in steps
    of 2 for each wheel (49 frames).
    """
    r, d, duration, dt = float(r), float(d), float(duration), float(dt)
    if not (r > 0 and d > 0 and duration > 0 and 0 < dt <= duration):
        raise ValueError(
            f"need r, d, duration > 0 and 0 < dt <= duration; got r={r}, d={d}, "
            f"duration={duration}, dt={dt}"
        )
    speeds = np.linspace(-6, 6, 7) if speeds is None else speeds
    steps = int(round(duration / dt))
    name = getattr(integrate, "__name__", "integrate")

    def draw(fig, wl, wr):
        poses = _call(
            name,
            integrate,
            (np.full(steps, wl * dt), np.full(steps, wr * dt), r, d),
            lambda s: s == (steps + 1, 3),
            f"poses of shape ({steps + 1}, 3)",
        )
        ax = D.plane(fig.add_axes((0.12, 0.2, 0.84, 0.76)), limit)
        D.draw_epuck(
            ax, poses[0], axle_length=d, wheel_radius=r, color=D.OKABE_ITO["grey"], alpha=0.5
        )
        D.draw_path(ax, poses)
        D.draw_epuck(ax, poses[-1], axle_length=d, wheel_radius=r)
        x, y, th = poses[-1]
        text = f"after {duration:g} s: x={x:+.2f} m, y={y:+.2f} m, θ={np.degrees(th):+.0f}°"
        fig.text(0.5, 0.05, text, ha="center", fontsize=8)
        return text

    controls = [
        value_control("left wheel", speeds, "rad/s", initial=2.0),
        value_control("right wheel", speeds, "rad/s", initial=4.0),
    ]
    return frame_stack(
        draw, controls, width=width, height=width, alt="Path of the e-puck from the grey start pose"
    )


# ------------------------------------------------- more widgets: RPY, ICC, drift, IK (issue 10)

from matplotlib.patches import Circle, Wedge  # noqa: E402

__all__ += ["rpy_widget", "icc_widget", "drift_widget", "ik_widget"]


def _pale_and_strong_3d(ax, before, now, name, turn_axis):
    """One step of a rotation sequence: the frame before (pale), after (strong), the turn axis."""
    D.draw_frame_3d(ax, before, alpha=0.25, scale=0.85)
    D.draw_frame_3d(ax, now, name=name, scale=0.85)
    a = 1.25 * np.asarray(turn_axis, dtype=float)
    ax.plot(*zip(-a, a), color=D.OKABE_ITO["black"], linewidth=0.8, linestyle="-.")


def rpy_widget(rotx, roty, rotz, compose, roll=None, pitch=None, yaw=None, width=400):
    """Roll, pitch and yaw read both ways: about the fixed axes, and about the moving axes.

    ``rotx``, ``roty``, ``rotz`` map an angle (rad) to a 3x3 rotation and ``compose(R1, R2)``
    multiplies. The top row builds ``rotz(yaw) @ roty(pitch) @ rotx(roll)`` from the right (roll
    about x, pitch about the fixed y, yaw about the fixed z), the bottom row from the left (yaw
    about z, pitch about the new y, roll about the newest x); the dash-dotted line is the axis of
    each turn. Both rows end in the same frame. Defaults: roll 0 and 45 degrees, yaw 0, 45 and 90,
    pitch -90, 0, 45 and 90 (24 frames: a picture of six 3D frames weighs about 8 KB); at pitch 90
    roll 45 with yaw 90 and roll 0 with yaw 45 show gimbal lock.
    """
    roll = np.radians([0, 45]) if roll is None else roll
    pitch = np.radians([-90, 0, 45, 90]) if pitch is None else pitch
    yaw = np.radians([0, 45, 90]) if yaw is None else yaw
    names = {
        f: getattr(f, "__name__", n)
        for f, n in ((rotx, "rotx"), (roty, "roty"), (rotz, "rotz"), (compose, "compose"))
    }
    is_3x3 = (lambda s: s == (3, 3)), "a 3x3 rotation matrix"

    def call(f, *args):
        return _call(names[f], f, args, *is_3x3)

    def draw(fig, a_roll, a_pitch, a_yaw):
        Rx, Ry, Rz = call(rotx, a_roll), call(roty, a_pitch), call(rotz, a_yaw)
        fixed_2 = call(compose, Ry, Rx)
        moving_2 = call(compose, Rz, Ry)
        fixed = [
            (np.eye(3), Rx, (1, 0, 0), "roll about x"),
            (Rx, fixed_2, (0, 1, 0), "pitch about fixed y"),
            (fixed_2, call(compose, Rz, fixed_2), (0, 0, 1), "yaw about fixed z"),
        ]
        moving = [
            (np.eye(3), Rz, (0, 0, 1), "yaw about z"),
            (Rz, moving_2, Rz[:, 1], "pitch about new y′"),
            (moving_2, call(compose, moving_2, Rx), moving_2[:, 0], "roll about newest x″"),
        ]
        for row, (sequence, label) in enumerate(((fixed, "fixed axes"), (moving, "moving axes"))):
            fig.text(0.01, 0.73 - 0.42 * row, label, rotation=90, fontsize=8, va="center")
            for k, (before, now, turn, title) in enumerate(sequence):
                ax = D.space(
                    fig.add_axes((0.04 + 0.32 * k, 0.52 - 0.42 * row, 0.31, 0.4), projection="3d"),
                    1.0,
                    f"{k + 1}. {title}",
                )
                ax.title.set_fontsize(7.5)
                ax.view_init(elev=22, azim=35)
                _pale_and_strong_3d(ax, before, now, "B" if k == 2 else "", turn)
        same = np.allclose(fixed[2][1], moving[2][1], atol=1e-9)
        text = "both rows end in the same frame" if same else "the rows end in DIFFERENT frames!"
        if np.isclose(abs(a_pitch), np.pi / 2):
            text += "\npitch ±90°: gimbal lock, roll and yaw turn about one axis"
        fig.text(0.5, 0.02, text, ha="center", fontsize=8)
        return text.replace("\n", "; ")

    controls = [
        angle_control("roll φ", roll, initial=np.radians(45)),
        angle_control("pitch ϑ", pitch, initial=np.radians(45)),
        angle_control("yaw ψ", yaw, initial=np.radians(45)),
    ]
    return frame_stack(
        draw,
        controls,
        width=width,
        height=int(width * 0.75),
        alt="Roll, pitch and yaw applied one after the other; top row about the "
        "fixed axes (x, then y, then z), bottom row about the moving axes (z, "
        "then the new y, then the newest x); pale frame before each turn, "
        "strong frame after it",
    )


def icc_widget(turning_radius, icc, r, d, speeds=None, limit=0.12, width=250):
    """The instantaneous centre of rotation (ICC) of a differential drive, for two wheel speeds.

    ``turning_radius(phi_dot_l, phi_dot_r, r, d)`` gives the signed radius (left positive, +-inf
    straight) and ``icc(pose, phi_dot_l, phi_dot_r, r, d)`` the centre (NaN when there is none).
    The robot sits at the origin facing +x; the arrows are the wheel and centre velocities (scaled),
    the dash-dotted line is the axle, the dotted line runs from the ICC through the arrow tips, and
    the dashed circle is the one the centre drives. ``speeds``
    default: -6..6 rad/s in steps of 2 for each wheel (49 frames).
    """
    r, d = float(r), float(d)
    if not (r > 0 and d > 0):
        raise ValueError(f"need r, d > 0; got r={r}, d={d}")
    speeds = np.linspace(-6, 6, 7) if speeds is None else speeds
    arrow = 0.8  # drawn length of an arrow per m/s of speed: the arrows are in seconds
    rname = getattr(turning_radius, "__name__", "turning_radius")
    cname = getattr(icc, "__name__", "icc")
    pose = np.zeros(3)

    def draw(fig, wl, wr):
        R = float(np.asarray(turning_radius(wl, wr, r, d), dtype=float))
        centre = np.asarray(icc(pose, wl, wr, r, d), dtype=float)
        if centre.shape != (2,):
            raise ValueError(f"{cname}(...) returned shape {centre.shape}; expected (2,)")
        ax = D.plane(fig.add_axes((0.12, 0.2, 0.84, 0.76)), limit)
        ax.axhline(0, color=D.OKABE_ITO["grey"], linewidth=0.6)
        ax.axvline(0, color=D.OKABE_ITO["black"], linewidth=0.9, linestyle="-.")  # the axle line
        D.draw_epuck(ax, pose, axle_length=d, wheel_radius=r, alpha=0.35, zorder=1)
        for y, w, color in ((d / 2, wl, "blue"), (-d / 2, wr, "vermillion"), (0.0, None, "black")):
            speed = r * (wl + wr) / 2 if w is None else r * w
            if speed:
                ax.annotate(
                    "",
                    xy=(arrow * speed, y),
                    xytext=(0, y),
                    arrowprops={"arrowstyle": "-|>", "color": D.OKABE_ITO[color], "lw": 2},
                )
        if np.isfinite(centre).all():
            ax.add_patch(
                Circle(
                    centre,
                    abs(R),
                    fill=False,
                    linestyle="--",
                    linewidth=1.2,
                    color=D.OKABE_ITO["bluish green"],
                )
            )
            tip = np.array([arrow * r * wr, -d / 2])  # the right wheel's arrow tip: on one line
            ax.plot(
                *zip(centre, centre + 3 * (tip - centre)),
                color=D.OKABE_ITO["grey"],
                linestyle=":",
                linewidth=1,
            )  # with the ICC and the other two tips
            D.draw_point(
                ax, centre, "ICC", color=D.OKABE_ITO["bluish green"], marker="X", offset=(9, -3)
            )
            text = f"R = {R * 1000:+.0f} mm" if abs(R) < 10 else f"R = {R:+.0f} m"
        elif np.isinf(R):
            text = "straight, R = ∞: no ICC"
        elif wl == wr == 0:
            text = "standing still: no ICC"
        else:
            raise ValueError(
                f"{cname}(...) returned {centre.tolist()} for a turning radius {rname}(...) = {R}"
            )
        fig.text(0.5, 0.05, f"wheels {wl:+.0f}, {wr:+.0f} rad/s: {text}", ha="center", fontsize=7.5)
        return text

    controls = [
        value_control("left wheel", speeds, "rad/s", initial=2.0),
        value_control("right wheel", speeds, "rad/s", initial=4.0),
    ]
    return frame_stack(
        draw,
        controls,
        width=width,
        height=width,
        alt="E-puck seen from above facing right, with the velocity arrows of its "
        "left wheel (top), right wheel (bottom) and centre, its instantaneous "
        "centre of rotation on the axle line and the circle the centre drives",
    )


def drift_widget(
    simulate,
    r,
    d,
    noise_values=None,
    distances=None,
    speed=4.0,
    dt=0.064,
    runs=150,
    seed=1,
    width=280,
):
    """Odometry drift: a straight drive repeated ``runs`` times with random wheel noise.

    ``simulate(dphi_l, dphi_r, r, d, runs, noise, slip, seed)`` gives the poses of every run,
    shape ``(runs, N + 1, 3)``, as ``simulate_drives`` does. Both wheels are commanded at ``speed``
    rad/s, so odometry always believes the robot drove straight along x (the grey line); the dots
    are where the runs really end. Controls: the noise (relative standard deviation per step) and
    the distance driven.
    """
    r, d, speed, dt = float(r), float(d), float(speed), float(dt)
    noise_values = [0.0, 0.01, 0.02, 0.05, 0.1] if noise_values is None else noise_values
    distances = [0.25, 0.5, 1.0, 2.0] if distances is None else distances
    name = getattr(simulate, "__name__", "simulate")
    longest = float(max(distances))
    steps = int(np.ceil(longest / (r * speed * dt)))
    commanded = np.full(steps, speed * dt)
    cache = {}

    def draw(fig, noise, distance):
        if noise not in cache:
            cache[noise] = _call(
                name,
                simulate,
                (commanded, commanded, r, d, runs, noise, 0.0, seed),
                lambda s: s == (runs, steps + 1, 3),
                f"({runs}, {steps + 1}, 3)",
            )
        k = int(round(distance / (r * speed * dt)))
        ends = cache[noise][:, k, :2]
        ax = fig.add_axes((0.2, 0.24, 0.76, 0.72))
        ax.set(xlim=(-0.05, longest * 1.08), ylim=(-0.2, 0.2))  # y stretched: the spread shows
        ax.grid(True, color="#dddddd", linewidth=0.6)
        ax.tick_params(labelsize=7)
        ax.set_ylabel("y (m)", fontsize=7, labelpad=1)
        ax.plot(
            [0, distance],
            [0, 0],
            color=D.OKABE_ITO["grey"],
            linewidth=2,
            label="what odometry believes",
        )
        ax.scatter(
            ends[:, 0],
            ends[:, 1],
            s=5,
            color=D.OKABE_ITO["blue"],
            linewidths=0,
            label=f"{runs} real runs",
        )
        ax.set_xlabel("x (m)", fontsize=7, labelpad=1)
        ax.legend(fontsize=6.5, loc="upper left")
        spread = ends.std(axis=0)
        text = (
            f"noise {noise:.0%}, {distance:g} m: spread {spread[0] * 1000:.0f} mm along, "
            f"{spread[1] * 1000:.0f} mm across"
        )
        fig.text(0.5, 0.04, text, ha="center", fontsize=7)
        return text

    controls = [
        value_control("noise", noise_values, fmt="{:.0%}", initial=0.02),
        value_control("distance", distances, "m", initial=1.0),
    ]
    return frame_stack(
        draw,
        controls,
        width=width,
        height=int(width * 0.8),
        alt="End points of many runs of the same straight drive, spread around the "
        "end that odometry believes",
    )


def ik_widget(
    ik, joint_positions, velocity_ellipse, l1, l2, xs=None, ys=None, scale=0.25, width=250
):
    """Inverse kinematics of the 2R arm for a target you move: both elbow branches, the region
    out of reach (grey), and the velocity ellipse at the tip for each branch.

    ``ik(px, py, l1, l2, elbow=...)`` gives ``(q1, q2)`` for ``elbow="down"`` and ``"up"``;
    ``joint_positions(q1, q2, l1, l2)`` the base, elbow and tip; ``velocity_ellipse(q1, q2, l1,
    l2)`` the tip velocities of unit joint rates, ``(n, 2)`` (drawn ``scale`` times their size).
    Targets: ``xs`` and ``ys`` default to -1.5..1.5 in steps of 0.5 (49 frames).
    """
    l1, l2 = float(l1), float(l2)
    if not (l1 > 0 and l2 > 0):
        raise ValueError(f"link lengths l1, l2 must be positive; got {l1}, {l2}")
    grid = np.round(np.arange(-1.5, 1.51, 0.5), 10) + 0.0  # + 0.0: no "-0.0" label
    xs = grid if xs is None else xs
    ys = grid if ys is None else ys
    inner, outer = abs(l1 - l2), l1 + l2
    names = [
        getattr(f, "__name__", n)
        for f, n in (
            (ik, "ik"),
            (joint_positions, "joint_positions"),
            (velocity_ellipse, "velocity_ellipse"),
        )
    ]
    styles = {"down": (D.OKABE_ITO["blue"], "-"), "up": (D.OKABE_ITO["vermillion"], "--")}

    def draw(fig, px, py):
        ax = D.plane(fig.add_axes((0.1, 0.17, 0.86, 0.8)), 1.08 * outer)
        ax.set_facecolor("#dddddd")  # out of reach, except the annulus drawn white on top
        ax.add_patch(
            Wedge(
                (0, 0),
                outer,
                0,
                360,
                width=outer - inner,
                facecolor="white",
                edgecolor="black",
                linewidth=0.8,
                zorder=0,
            )
        )
        reach2 = px * px + py * py
        reachable = inner**2 - 1e-12 <= reach2 <= outer**2 + 1e-12
        ax.plot(px, py, "*", color="black", markersize=12, zorder=6)
        if not reachable:
            text = f"target ({px:+.1f}, {py:+.1f}) is out of reach"
        else:
            said = []
            for elbow, (color, style) in styles.items():
                q = _call(
                    names[0],
                    lambda *a: ik(*a, elbow=elbow),
                    (px, py, l1, l2),
                    lambda s: s == (2,),
                    "the two joint angles (q1, q2)",
                )
                pts = _call(
                    names[1],
                    joint_positions,
                    (*q, l1, l2),
                    lambda s: len(s) == 2 and s[1] == 2,
                    "an (n, 2) array of points",
                )
                ell = _call(
                    names[2],
                    velocity_ellipse,
                    (*q, l1, l2),
                    lambda s: len(s) == 2 and s[1] == 2,
                    "(n, 2) tip velocities",
                )
                D.draw_arm(ax, pts, color=color, linestyle=style, alpha=0.9)
                ring = pts[-1] + scale * ell
                ax.fill(
                    ring[:, 0],
                    ring[:, 1],
                    facecolor="none",
                    edgecolor=color,
                    linewidth=1.2,
                    linestyle=style,
                    zorder=5,
                )
                said.append(f"{elbow}: q = ({np.degrees(q[0]):+.0f}°, {np.degrees(q[1]):+.0f}°)")
            text = "; ".join(said)
        ax.set_xticklabels([])
        ax.set_yticklabels([])
        fig.text(0.5, 0.07, text, ha="center", fontsize=7)
        return text

    controls = [
        value_control("target x", xs, "m", fmt="{:+.1f}", initial=1.0),
        value_control("target y", ys, "m", fmt="{:+.1f}", initial=0.5),
    ]
    return frame_stack(
        draw,
        controls,
        width=width,
        height=width,
        alt="2R arm reaching for a target (star): elbow-down branch solid, "
        "elbow-up dashed, each with its velocity ellipse at the tip; the grey "
        "region is out of reach",
    )
