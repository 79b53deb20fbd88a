"""Tests of kinlab.draw, and of the rule that keeps kinlab free of graded computations.

The purity rule, enforced by an AST scan (kinlab is shipped to students, who must write the
kinematics themselves):

1. No file in ``book/kinlab/`` imports ``solutions`` (in any form: ``import``, ``from ... import``,
   or a string ``"solutions"`` handed to ``__import__``/``importlib``).
2. ``draw.py`` and ``widgets.py`` contain no trigonometry and no matrix product: no ``@`` operator
   and no call to a function named ``sin, cos, tan, arcsin, arccos, arctan, arctan2, atan2, sinc,
   hypot, exp, dot, matmul, einsum, inner, cross, tensordot`` (whatever the module), and they import
   neither ``math``/``cmath`` nor ``scipy``/``spatialmath``/``pytransform3d``/``roboticstoolbox``.
   Drawing data you are given (``origin + scale * R[:, j]``, a ``Circle`` patch, matplotlib's own
   ``Affine2D`` placing the e-puck) is fine: nothing there computes a pose.
"""

import ast
import doctest
from pathlib import Path

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")
from matplotlib.figure import Figure  # noqa: E402

import kinlab  # noqa: E402
from kinlab import draw  # noqa: E402

KINLAB = Path(kinlab.__file__).resolve().parent
BANNED_CALLS = {
    "sin",
    "cos",
    "tan",
    "arcsin",
    "arccos",
    "arctan",
    "arctan2",
    "atan2",
    "sinc",
    "hypot",
    "exp",
    "dot",
    "matmul",
    "einsum",
    "inner",
    "cross",
    "tensordot",
}
BANNED_MODULES = {"math", "cmath", "scipy", "spatialmath", "pytransform3d", "roboticstoolbox"}


# ---------------------------------------------------------------------------- the purity scanner


def solutions_imports(source):
    """Lines that import ``solutions`` (statements or dynamic imports by name)."""
    hits = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            hits += [node.lineno for a in node.names if a.name.split(".")[0] == "solutions"]
        elif isinstance(node, ast.ImportFrom) and (node.module or "").split(".")[0] == "solutions":
            hits.append(node.lineno)
        elif isinstance(node, ast.Call) and any(
            isinstance(a, ast.Constant)
            and isinstance(a.value, str)
            and a.value.split(".")[0] == "solutions"
            for a in node.args
        ):
            hits.append(node.lineno)
    return sorted(hits)


def kinematics_formulas(source):
    """(line, what) for every trig call, matrix product or banned import in ``source``."""
    hits = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, (ast.BinOp, ast.AugAssign)) and isinstance(node.op, ast.MatMult):
            hits.append((node.lineno, "@"))
        elif isinstance(node, ast.Call):
            f = node.func
            name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", None)
            if name in BANNED_CALLS:
                hits.append((node.lineno, name))
        elif isinstance(node, ast.Import):
            hits += [
                (node.lineno, a.name) for a in node.names if a.name.split(".")[0] in BANNED_MODULES
            ]
        elif isinstance(node, ast.ImportFrom):
            if (node.module or "").split(".")[0] in BANNED_MODULES:
                hits.append((node.lineno, node.module))
            hits += [(node.lineno, a.name) for a in node.names if a.name in BANNED_CALLS]
    return sorted(hits)


def test_the_scanner_catches_what_it_must():
    formula = "import numpy as np\nx = l1 * np.cos(q1)\np = R @ q\nfrom math import sin\n"
    assert [what for _, what in kinematics_formulas(formula)] == ["cos", "@", "math", "sin"]
    assert solutions_imports(
        "import solutions.arm2r\nfrom solutions import rotations\n"
        "importlib.import_module('solutions.diffdrive')\n"
    ) == [1, 2, 3]
    assert kinematics_formulas("tip = origin + scale * R[:, j]\n") == []


def kinlab_files():
    files = sorted(KINLAB.glob("*.py"))
    assert {"__init__.py", "draw.py", "widgets.py"} <= {f.name for f in files}
    return files


@pytest.mark.parametrize("path", kinlab_files(), ids=lambda p: p.name)
def test_kinlab_never_imports_solutions(path):
    assert solutions_imports(path.read_text()) == [], f"{path.name} imports the reference"


@pytest.mark.parametrize("name", ["draw.py", "widgets.py"])
def test_drawing_code_holds_no_kinematics_formula(name):
    assert kinematics_formulas((KINLAB / name).read_text()) == []


def test_doctests():
    result = doctest.testmod(draw)
    assert result.attempted > 0 and result.failed == 0


# ------------------------------------------------------------------------------------- drawing


@pytest.fixture
def ax():
    return draw.plane(Figure().subplots(), 2.0)


def test_axis_styles_differ_in_colour_line_style_and_label():
    for key in ("color", "linestyle", "label"):
        assert len({style[key] for style in draw.AXIS_STYLE}) == 3
    assert [s["label"] for s in draw.AXIS_STYLE] == ["x", "y", "z"]
    assert all(s["color"] in draw.OKABE_ITO.values() for s in draw.AXIS_STYLE)


def test_frame_2d_draws_the_columns_it_is_given(ax):
    R = np.array([[0.0, -1.0], [1.0, 0.0]])
    lines = draw.draw_frame_2d(ax, R, origin=(0.5, -0.25), name="B", scale=0.8)
    for j, line in enumerate(lines):
        np.testing.assert_allclose(line.get_xydata(), [[0.5, -0.25], [0.5, -0.25] + 0.8 * R[:, j]])
        assert line.get_linestyle() == draw.AXIS_STYLE[j]["linestyle"]
        assert line.get_color() == draw.AXIS_STYLE[j]["color"]
    texts = {t.get_text() for t in ax.texts}
    assert {"$x_{B}$", "$y_{B}$", "{B}"} <= texts


def test_frame_3d_draws_three_distinct_axes():
    ax3 = draw.space(Figure().add_subplot(projection="3d"), 1.0)
    lines = draw.draw_frame_3d(ax3, np.eye(3)[:, [1, 2, 0]], origin=(1, 2, 3), name="C")
    assert [line.get_linestyle() for line in lines] == ["-", "--", ":"]
    xs, ys, zs = lines[2].get_data_3d()
    np.testing.assert_allclose([xs[1], ys[1], zs[1]], [2, 2, 3])  # z axis drawn along x
    assert {"$x_{C}$", "$y_{C}$", "$z_{C}$"} <= {t.get_text() for t in ax3.texts}


@pytest.mark.parametrize(
    "R, match", [(np.eye(3), "2x2"), ([1.0, 0.0], "2x2"), ([[1.0, np.nan], [0.0, 1.0]], "finite")]
)
def test_frame_2d_refuses_bad_matrices(ax, R, match):
    with pytest.raises(ValueError, match=match):
        draw.draw_frame_2d(ax, R)


def test_frame_origin_must_match_the_dimension(ax):
    with pytest.raises(ValueError, match=r"origin must have shape \(2\)"):
        draw.draw_frame_2d(ax, np.eye(2), origin=(0, 0, 0))


def test_arm_draws_exactly_the_points(ax):
    joints = np.array([[0.0, 0.0], [0.3, 0.4], [1.0, 0.9]])
    links = draw.draw_arm(ax, joints)
    np.testing.assert_allclose(links.get_xydata(), joints)
    with pytest.raises(ValueError, match="at least the base and the tip"):
        draw.draw_arm(ax, joints[:1])
    with pytest.raises(ValueError, match=r"joints must have shape \(N, 2\)"):
        draw.draw_arm(ax, joints.T)


def test_workspace_scatter_and_radii(ax):
    tips = np.array([[0.5, 0.0], [0.0, -1.2]])
    dots = draw.draw_workspace(ax, tips, inner=0.3, outer=1.7)
    np.testing.assert_allclose(dots.get_offsets(), tips)
    assert sorted(p.get_radius() for p in ax.patches) == [0.3, 1.7]
    assert draw.draw_workspace(ax, np.empty((0, 2))) is None
    with pytest.raises(ValueError, match="non-negative"):
        draw.draw_workspace(ax, tips, inner=-1.0)


def test_epuck_is_placed_at_the_pose_it_is_given(ax):
    x, y, theta = 0.4, -0.3, np.radians(120)
    body = draw.draw_epuck(ax, (x, y, theta))
    to_data = ax.transData.inverted()
    centre = to_data.transform(body.get_data_transform().transform((0.0, 0.0)))
    ahead = to_data.transform(body.get_data_transform().transform((0.01, 0.0)))
    np.testing.assert_allclose(centre, [x, y], atol=1e-12)
    np.testing.assert_allclose(
        ahead - centre, 0.01 * np.array([np.cos(theta), np.sin(theta)]), atol=1e-12
    )
    with pytest.raises(ValueError, match=r"pose must have shape \(3\)"):
        draw.draw_epuck(ax, (0.0, 0.0))


def test_path_takes_poses_or_points(ax):
    poses = np.array([[0.0, 0.0, 0.0], [0.1, 0.0, 0.2], [0.2, 0.05, 0.4]])
    np.testing.assert_allclose(draw.draw_path(ax, poses).get_xydata(), poses[:, :2])
    np.testing.assert_allclose(draw.draw_path(ax, poses[:, :2]).get_xydata(), poses[:, :2])


def test_plane_limits(ax):
    draw.plane(ax, (-1, 2, -0.5, 0.5))
    assert ax.get_xlim() == (-1, 2) and ax.get_ylim() == (-0.5, 0.5)
    with pytest.raises(ValueError, match="xmin < xmax"):
        draw.plane(ax, (1, -1, 0, 1))
