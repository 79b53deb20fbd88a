"""kinlab.view3d: the numbers a 3D view ships are the reference functions' own, in the order the
widget's controls select them, and nothing else (no code)."""

import json

import numpy as np
import pytest

from kinlab import view3d, widgets
from solutions.rotations import compose, rotx, roty, rotz, rpy


def _R(item):
    return np.array(item["R"]).reshape(3, 3)


def test_follow_ships_the_reference_matrices_in_control_order():
    funcs = {"x": rotx, "y": roty, "z": rotz}
    angles = np.radians([-90, 0, 30, 135])
    box = widgets.rotation_widget(funcs, angles=angles)
    v = view3d.follow(
        box,
        lambda axis, angle: [
            view3d.frame(np.eye(3), "A", alpha=0.4),
            view3d.frame(funcs[axis](angle), "B"),
        ],
        "Frame {B} in 3D",
    )
    data = json.loads(v.to_json())
    assert data["controls"] == [3, 4] and data["initial"] == [0, 2]
    combos = [(axis, a) for axis in funcs for a in angles]  # row-major, as the pictures
    assert len(data["states"]) == len(combos) == len(box.alts)
    for state, (axis, a), alt in zip(data["states"], combos, box.alts):
        pale, strong = state["panels"][0]
        assert np.allclose(_R(pale), np.eye(3)) and pale["alpha"] == 0.4 and "o" not in pale
        assert np.allclose(_R(strong), funcs[axis](a), atol=1e-3)
        assert state["text"] == alt and f"axis = {axis}" in alt


def test_rpy_panels_end_in_rpy_on_both_rows():
    for angles in [(0.3, -1.1, 2.0), (np.pi / 4, np.pi / 2, np.pi / 2)]:
        panels = view3d.rpy_panels(rotx, roty, rotz, compose, *angles)
        assert len(panels) == 6
        for last in (panels[2], panels[5]):
            assert np.allclose(_R(last[1]), rpy(*angles), atol=1e-3)
        turn = np.array(panels[4][2]["b"]) - np.array(panels[4][2]["a"])  # about the new y'
        assert np.allclose(turn / np.linalg.norm(turn), rotz(angles[2])[:, 1], atol=1e-3)


def test_a_transform_gives_its_rotation_and_origin():
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = rotz(np.pi / 2), [1, 2, 0]
    f = view3d.frame(T, "B")
    assert np.allclose(_R(f), rotz(np.pi / 2), atol=1e-3) and f["o"] == [1.0, 2.0, 0.0]


def test_json_is_plain_numbers_safe_in_a_script():
    v = view3d.view3d([view3d.point([-0.0, 1 / 3, 2], "</script>")], "label", "text", "fig")
    html = v._repr_html_()
    assert html.count("</script>") == 1 and html.endswith("</script>")
    assert json.loads(v.to_json())["states"][0]["panels"][0][0]["p"] == [0.0, 0.333, 2.0]


@pytest.mark.parametrize(
    "bad, match",
    [
        (dict(states=[]), "at least one state"),
        (dict(controls=[3]), "select 3 states"),
        (dict(controls=[1], initial=[1]), "does not fit"),
        (dict(titles=["a", "b"]), "2 titles for 1 panels"),
    ],
)
def test_view_rejects_what_does_not_fit(bad, match):
    args = dict(states=[[view3d.frame(np.eye(3))]], label="l")
    args.update(bad)
    with pytest.raises(ValueError, match=match):
        view3d.View3D(**args)


def test_items_reject_non_finite_or_misshapen_numbers():
    with pytest.raises(ValueError, match="shape"):
        view3d.frame(np.eye(2))
    with pytest.raises(ValueError, match="finite"):
        view3d.point([np.nan, 0, 0])
    with pytest.raises(ValueError, match="style"):
        view3d.line([0, 0, 0], [1, 1, 1], "wavy")
