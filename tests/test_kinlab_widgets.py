"""Tests of kinlab.widgets: frame stacks built from the reference functions, as on the website.

What the static site relies on: the right number of frames, frames that change with the controls,
a ``jslink`` from every control's ``index`` to the ``selected_index`` of its stacks (kept in the
embedded widget state), small palette PNGs sharing one Layout, and clear errors when a student's
function returns the wrong thing. Angle lists are kept short so the module runs in seconds.
"""

import base64
import doctest
import io
import json

import ipywidgets as W
import numpy as np
import pytest
from ipywidgets.embed import dependency_state, embed_data
from PIL import Image

from kinlab import widgets
from solutions.arm2r import is_singular_2r, joint_positions_2r
from solutions.diffdrive import EPUCK, integrate_odometry
from solutions.rotations import rot2d, rotx, roty, rotz
from solutions.transforms import homogeneous, transform_point

QUARTERS = np.radians([0, 90, 180, 270])


def frames_differ(box):
    return len(set(box.pngs)) == len(box.pngs) == len(box.images)


def assert_linked(box):
    """Every link joins a control's index to a stack's selected_index, level by level."""
    levels = [0] + [1] * (len(box.stacks) - 1) if len(box.controls) == 2 else [0]
    assert len(box.links) == len(box.stacks) == len(levels)
    linked = {(id(link.source[0]), id(link.target[0])) for link in box.links}
    for stack, level in zip(box.stacks, levels):
        assert (id(box.controls[level]), id(stack)) in linked
    for link in box.links:
        assert link.source[1] == "index" and link.target[1] == "selected_index"


def test_doctests():
    result = doctest.testmod(widgets)
    assert result.attempted > 0 and result.failed == 0


def test_rotation_widget_2d():
    box = widgets.rotation_widget(rot2d, QUARTERS)
    assert len(box.images) == 4 and len(box.stacks) == 1
    assert_linked(box)
    assert frames_differ(box)
    slider = box.controls[0]
    assert isinstance(slider, W.SelectionSlider)
    labels, values = zip(*slider.options)
    assert labels == ("0°", "90°", "180°", "270°")  # degrees in the readout ...
    np.testing.assert_allclose(values, QUARTERS)  # ... radians for the functions
    assert box.children[-1] is box.stacks[0]


def test_frames_are_small_palette_pngs_sharing_one_layout():
    box = widgets.rotation_widget(rot2d, QUARTERS, width=200)
    for raw in box.pngs:
        png = Image.open(io.BytesIO(raw))
        assert png.format == "PNG" and png.mode == "P" and png.width == 200
        assert len(png.getcolors()) <= 16
        assert len(raw) < 8000
    assert len({id(im.layout) for im in box.images}) == 1


def test_rotation_widget_3d_with_axis_buttons():
    box = widgets.rotation_widget({"x": rotx, "y": roty, "z": rotz}, np.radians([0, 90]))
    assert isinstance(box.controls[0], W.ToggleButtons) and len(box.controls) == 2
    assert len(box.images) == 6 and len(box.stacks) == 1 + 3
    assert_linked(box)
    assert frames_differ(box)  # the title names the axis, so even angle 0 differs


def test_embedded_state_keeps_the_links_and_stays_small():
    box = widgets.rotation_widget(rot2d)  # the page's 24 frames
    assert len(box.images) == 24
    state = embed_data(views=[box], state=dependency_state([box]))["manager_state"]["state"]
    links = [s["state"] for s in state.values() if s["model_name"] == "LinkModel"]
    assert len(links) == 1
    src, dst = links[0]["source"], links[0]["target"]
    assert src == [f"IPY_MODEL_{box.controls[0].model_id}", "index"]
    assert dst == [f"IPY_MODEL_{box.stacks[0].model_id}", "selected_index"]
    assert len(json.dumps(state)) < 150_000


def test_nested_frames_widget_uses_the_functions_it_is_given():
    calls = []

    def frame_B(theta):
        calls.append(theta)
        return homogeneous(rot2d(theta), [1.0, 0.5])

    box = widgets.nested_frames_widget(
        frame_B, transform_point, [0.8, 0.3], controls=[widgets.angle_control("θ", QUARTERS)]
    )
    np.testing.assert_allclose(calls, QUARTERS)
    assert len(box.images) == 4 and frames_differ(box)
    assert_linked(box)


def test_nested_frames_widget_with_two_controls():
    controls = [widgets.angle_control("θ", QUARTERS[:2]), widgets.value_control("x", [0, 1], "m")]
    box = widgets.nested_frames_widget(
        lambda t, x: homogeneous(rot2d(t), [x, 0.0]),
        transform_point,
        [0.5, 0.0],
        controls=controls,
        show_matrix=True,
    )
    assert len(box.images) == 4 and len(box.stacks) == 3
    assert_linked(box)
    assert frames_differ(box)


def test_arm_widget_two_sliders_stack_of_stacks():
    q1s, q2s = np.radians([0, 60, 120]), np.radians([0, 90])
    box = widgets.arm_widget(joint_positions_2r, 1.0, 0.7, q1s, q2s, is_singular=is_singular_2r)
    assert len(box.images) == 6 and len(box.stacks) == 1 + 3
    outer = box.stacks[0]
    assert [len(inner.children) for inner in outer.children] == [2, 2, 2]
    assert_linked(box)
    assert frames_differ(box)
    # the sliders start where the stacks do
    assert box.controls[0].index == outer.selected_index
    assert all(inner.selected_index == box.controls[1].index for inner in outer.children)


def test_arm_widget_joint_space_panel():
    box = widgets.arm_widget(
        joint_positions_2r, 1.0, 0.7, QUARTERS[:2], QUARTERS[:2], joint_space=True
    )
    assert Image.open(io.BytesIO(box.pngs[0])).width == 400
    assert frames_differ(box)


def test_epuck_widget_feeds_constant_wheel_increments():
    seen = []

    def integrate(dphi_l, dphi_r, r, d):
        seen.append((dphi_l.copy(), dphi_r.copy(), r, d))
        return integrate_odometry(dphi_l, dphi_r, r, d)

    r, d = EPUCK.wheel_radius, EPUCK.axle_length
    box = widgets.epuck_widget(integrate, r, d, speeds=[-2.0, 3.0], duration=1.28, dt=0.064)
    assert len(box.images) == 4 and len(box.stacks) == 3
    assert_linked(box)
    assert frames_differ(box)
    dl, dr, rr, dd = seen[1]  # left -2 rad/s, right 3 rad/s
    assert dl.shape == dr.shape == (20,) and (rr, dd) == (r, d)
    np.testing.assert_allclose(dl, -2.0 * 0.064)
    np.testing.assert_allclose(dr, 3.0 * 0.064)


def test_a_students_wrong_function_is_drawn_as_it_is():
    reference = widgets.rotation_widget(rot2d, QUARTERS)
    transposed = widgets.rotation_widget(lambda t: rot2d(t).T, QUARTERS)
    same = [a == b for a, b in zip(reference.pngs, transposed.pngs)]
    assert same == [True, False, True, False]  # R^T = R only at 0 and 180 degrees


@pytest.mark.parametrize(
    "bad, match",
    [
        (lambda t: np.zeros(3), r"returned shape \(3,\); expected a 2x2 or 3x3"),
        (lambda t: np.full((2, 2), np.nan), "non-finite"),
    ],
)
def test_bad_student_output_is_named(bad, match):
    with pytest.raises(ValueError, match=match):
        widgets.rotation_widget(bad, QUARTERS[:1])


def test_a_failing_student_function_is_named():
    def fk(q1, q2, l1, l2):
        raise ZeroDivisionError("oops")

    with pytest.raises(RuntimeError, match=r"fk\(0, 0, 1, 0\.7\) raised ZeroDivisionError: oops"):
        widgets.arm_widget(fk, 1.0, 0.7, [0.0], [0.0])


def test_integrate_with_the_wrong_shape_is_named():
    with pytest.raises(ValueError, match=r"returned shape \(3,\); expected poses of shape"):
        widgets.epuck_widget(lambda *a: np.zeros(3), 0.02, 0.05, speeds=[1.0])


def test_control_validation():
    with pytest.raises(ValueError, match="2 labels for 3 values"):
        widgets.Control("a", (1, 2, 3), ("x", "y"))
    with pytest.raises(ValueError, match="labels must be distinct"):
        widgets.Control("a", (1, 2), ("x", "x"))
    with pytest.raises(ValueError, match="non-empty 1-D"):
        widgets.angle_control("a", [])
    with pytest.raises(TypeError, match="non-empty list of Control"):
        widgets.frame_stack(lambda fig: None, [])
    with pytest.raises(ValueError, match="link lengths"):
        widgets.arm_widget(joint_positions_2r, -1.0, 0.7)
    assert widgets.angle_control("a", QUARTERS, initial=np.radians(170)).initial == 2


def test_every_frame_has_a_text_alternative():
    box = widgets.arm_widget(
        joint_positions_2r, 1.0, 0.7, [0.0], np.radians([0, 90]), is_singular=is_singular_2r
    )
    assert all(im.tooltip is None for im in box.images)  # a tooltip breaks the offline page
    for im, png, alt in zip(box.images, box.pngs, box.alts):  # the alt text is on the <img>
        assert f'alt="{alt}"' in im.value and base64.b64encode(png).decode() in im.value
    assert box.alts == [
        "2R arm (q₁ = 0°, q₂ = 0°: tip (+1.70, +0.00)  singular!)",
        "2R arm (q₁ = 0°, q₂ = 90°: tip (+1.00, +0.70))",
    ]


# -------------------------------------------------- RPY, ICC, drift and IK widgets (issue 10)

from solutions.arm2r import ik_2r, velocity_ellipse_2r  # noqa: E402
from solutions.diffdrive import icc, simulate_drives, turning_radius  # noqa: E402
from solutions.rotations import compose, rpy  # noqa: E402


def test_rpy_widget_three_controls_and_both_readings_agree():
    calls = []

    def compose_watched(*Rs):
        calls.append(Rs)
        return compose(*Rs)

    box = widgets.rpy_widget(
        rotx,
        roty,
        rotz,
        compose_watched,
        roll=np.radians([0, 45]),
        pitch=np.radians([0, 90]),
        yaw=np.radians([30]),
    )
    assert len(box.images) == 4 and len(box.controls) == 3
    assert len(box.links) == len(box.stacks) == 1 + 2 + 4  # a stack of stacks of stacks
    assert frames_differ(box)
    assert all("both rows end in the same frame" in a for a in box.alts)
    assert ["gimbal lock" in a for a in box.alts] == [False, True, False, True]
    # the last product of each frame is the moving-axes reading: rotz @ roty, then @ rotx
    final = compose(*calls[3])
    np.testing.assert_allclose(final, rpy(0.0, 0.0, np.radians(30)), atol=1e-12)


def test_rpy_widget_names_a_wrong_composition():
    # the rows are Rz (Ry Rx) and (Rz Ry) Rx: any associative product agrees with itself, even
    # reversed; one that transposes its second factor does not
    box = widgets.rpy_widget(
        rotx, roty, rotz, lambda A, B: A @ B.T, roll=[0.5], pitch=[0.4], yaw=[0.3]
    )
    assert "DIFFERENT" in box.alts[0]


def test_icc_widget_radius_and_special_cases():
    r, d = EPUCK.wheel_radius, EPUCK.axle_length
    box = widgets.icc_widget(turning_radius, icc, r, d, speeds=[0.0, 2.0])
    assert len(box.images) == 4 and frames_differ(box)
    assert_linked(box)
    texts = [a.rsplit("rad/s: ", 1)[-1].rstrip(")") for a in box.alts]
    assert texts == [
        "standing still: no ICC",
        f"R = +{1000 * d / 2:.0f} mm",
        f"R = -{1000 * d / 2:.0f} mm",
        "straight, R = ∞: no ICC",
    ]


def test_icc_widget_refuses_a_centre_without_a_radius():
    with pytest.raises(ValueError, match=r"icc_wrong\(\.\.\.\) returned \[nan, nan\]"):

        def icc_wrong(pose, wl, wr, r, d):
            return np.full(2, np.nan)

        widgets.icc_widget(turning_radius, icc_wrong, 0.02, 0.05, speeds=[1.0, 2.0])


def test_drift_widget_spreads_with_noise_and_distance():
    r, d = EPUCK.wheel_radius, EPUCK.axle_length
    box = widgets.drift_widget(
        simulate_drives, r, d, noise_values=[0.0, 0.05], distances=[0.5, 1.0], runs=40
    )
    assert len(box.images) == 4 and frames_differ(box)
    spreads = [float(a.rsplit(" mm across", 1)[0].rsplit(" ", 1)[1]) for a in box.alts]
    assert spreads[0] == spreads[1] == 0.0  # no noise: every run on the line
    assert 0 < spreads[2] < spreads[3]  # noise: the cloud widens with distance


def test_drift_widget_refuses_the_wrong_shape():
    with pytest.raises(ValueError, match=r"returned shape \(3,\)"):
        widgets.drift_widget(
            lambda *a: np.zeros(3), 0.02, 0.05, noise_values=[0.0], distances=[0.1]
        )


def test_ik_widget_both_branches_and_out_of_reach():
    box = widgets.ik_widget(
        ik_2r, joint_positions_2r, velocity_ellipse_2r, 1.0, 0.7, xs=[0.0, 0.8], ys=[0.0, 0.8]
    )
    assert len(box.images) == 4 and frames_differ(box)
    assert_linked(box)
    assert "out of reach" in box.alts[0]  # the base: inside |l1 - l2|
    assert "down: q = (+7°, +99°); up: q = (+83°, -99°)" in box.alts[3]


def test_ik_widget_draws_a_students_branches_as_they_are():
    def swapped(px, py, l1, l2, elbow="down"):
        return ik_2r(px, py, l1, l2, elbow={"down": "up", "up": "down"}[elbow])

    ref = widgets.ik_widget(ik_2r, joint_positions_2r, velocity_ellipse_2r, 1.0, 0.7, [0.8], [0.8])
    wrong = widgets.ik_widget(
        swapped, joint_positions_2r, velocity_ellipse_2r, 1.0, 0.7, [0.8], [0.8]
    )
    assert ref.pngs != wrong.pngs and "down: q = (+83°, -99°)" in wrong.alts[0]
