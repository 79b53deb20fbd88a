"""Feedback that names the mistake: the corpus of known-wrong implementations, in-process.

Every file in ``tests/corpus/wrong/<assignment>/`` is a one-line description, ``# expect:``
lines (text the student's ``grader.check`` must print), and student-style wrong definitions.
Each must lose points on the assignment's cases, and the feedback of the *public* cases (what
``grader.check`` runs) must contain every expected phrase. The same files are run through otter
in ``tests/test_assign.py``.
"""

import re
from pathlib import Path

import numpy as np
import pytest

from grader.bank import REFERENCE, catalogue
from grader.bank.cases import make_case
from grader.bank import ASSIGNMENTS, all_cases, cases_of
from kinlab.checks import check_cases, evaluate, judge

CORPUS = Path(__file__).parent / "corpus" / "wrong"
FILES = sorted(CORPUS.glob("*/*.py"))

# The issue's list of mistakes, and text that proves the feedback recognised each one.
ISSUE_MISTAKES = {
    "the transpose (passive instead of active)": "the passive rotation instead of the active one",
    "the opposite angle sign": "the angle with the opposite sign",
    "degrees instead of radians": "likely mistake (degrees)",
    "q2 where q1 + q2 belongs": "likely mistake (q2 for q1 + q2)",
    "a missing l1/l2": "likely mistake (link lengths missing)",
    "swapped l1/l2": "likely mistake (l1 and l2 swapped)",
    "body velocity not rotated into the inertial frame": "needs it in the inertial frame",
    "the rotation applied with -theta": "likely mistake (rotated by -theta)",
    "half the axle length": "likely mistake (half axle)",
    "double the axle length": "likely mistake (double axle)",
    "left and right wheels swapped": "likely mistake (turn sign)",
    "returning a list": "returned a list",
    "the wrong shape": "returned shape",
    "NaN": "the result contains NaN",
    "None": "returned None",
}


def parse(path):
    """(description, expected phrases, namespace with the wrong definitions) of a corpus file."""
    lines = path.read_text().splitlines()
    assert lines[0].startswith("# ") and len(lines[0]) > 10, f"{path}: no description line"
    expect = [l.split(":", 1)[1].strip() for l in lines if l.startswith("# expect:")]
    assert expect, f"{path}: no '# expect:' line"
    namespace = {}
    exec(compile(path.read_text(), str(path), "exec"), namespace)
    return lines[0][2:], expect, namespace


def _defined(path, namespace):
    assignment = path.parent.name
    names = [n for n in ASSIGNMENTS[assignment].functions if callable(namespace.get(n))]
    assert names, f"{path} defines none of {ASSIGNMENTS[assignment].functions}"
    return assignment, names


def _feedback(namespace, cases):
    try:
        check_cases(namespace, cases)
    except AssertionError as err:
        return str(err)
    return ""


@pytest.mark.parametrize("path", FILES, ids=lambda p: f"{p.parent.name}/{p.stem}")
def test_wrong_implementation_fails_and_is_named(path):
    _, expect, namespace = parse(path)
    assignment, names = _defined(path, namespace)
    for name in names:
        cases = cases_of(assignment, name)
        verdicts = [judge(c, evaluate(namespace[name], c), REFERENCE) for c in cases]
        earned = sum(v.points for v in verdicts)
        assert earned < sum(c["points"] for c in cases), f"{path.name}: {name} got full marks"
    public = [c for n in names for c in cases_of(assignment, n) if not c["hidden"]]
    text = _feedback(namespace, public)
    assert text, f"{path.name}: the public checks (grader.check) passed a wrong implementation"
    for phrase in expect:
        assert phrase in text, f"{path.name}: {phrase!r} not in the feedback:\n{text}"


def test_corpus_covers_every_mistake_of_the_issue():
    phrases = [p for f in FILES for p in parse(f)[1]]
    missing = [m for m, text in ISSUE_MISTAKES.items() if not any(text in p for p in phrases)]
    assert not missing, f"no corpus file shows: {missing}"


def test_every_catalogued_mistake_is_recognisable_in_some_case():
    for assignment in ASSIGNMENTS:
        for function in ASSIGNMENTS[assignment].functions:
            named = {m["name"] for c in cases_of(assignment, function) for m in c["mistakes"]}
            listed = {m.name for m in catalogue(assignment).get(function, ())}
            assert listed <= named, f"{function}: no case tells apart {listed - named}"


def test_feedback_never_shows_reference_code():
    import inspect

    for path in FILES:
        _, _, namespace = parse(path)
        assignment, names = _defined(path, namespace)
        text = _feedback(namespace, [c for n in names for c in cases_of(assignment, n)])
        for name in names:
            body = inspect.getsource(REFERENCE[name]).splitlines()[1:]
            code = [l.strip() for l in body if len(l.strip()) > 25 and l.strip()[0] not in "#\"'>"]
            assert not [l for l in code if l in text], f"{path.name}: reference code in feedback"


def _ik_case(*args):
    arm = ASSIGNMENTS["arm2r"]
    return make_case(arm.question_of("ik_2r"), "ik_2r", arm.reference("ik_2r"), *args)


def test_expected_exception_passes_and_other_exceptions_fail():
    case = _ik_case(3.0, 0.0, 1.0, 0.5)

    def raises(exc):
        def ik(*a, **k):
            raise exc("out of reach")

        return ik

    assert judge(case, evaluate(raises(ValueError), case)).passed
    verdict = judge(case, evaluate(raises(TypeError), case))
    assert not verdict.passed and "expected ValueError" in verdict.message
    verdict = judge(case, evaluate(lambda *a, **k: (0.0, 0.0), case))
    assert not verdict.passed and "should raise ValueError" in verdict.message


def test_ik_residual_grading_accepts_equivalent_angles_and_survives_bad_ones():
    case = _ik_case(1.0, 0.5, 1.0, 0.5)
    q1, q2 = REFERENCE["ik_2r"](1.0, 0.5, 1.0, 0.5)
    assert judge(case, evaluate(lambda *a, **k: (q1 + 2 * np.pi, q2), case), REFERENCE).passed
    huge = judge(case, evaluate(lambda *a, **k: (1e308, np.inf), case), REFERENCE)
    assert not huge.passed


def test_hidden_cases_in_kernel_never_echo_inputs_or_submission_text():
    """``check_cases`` on hidden cases (what Gradescope shows for the hidden tests) reports the
    kind of case, the error type and the named mistake through ``hidden_feedback``: never the
    inputs, the expected value, the submission's exception message or its return value."""
    hidden = [c for c in cases_of("rotations", "rotx") if c["hidden"]]

    def echo(theta):
        raise ValueError(f"you gave me {theta!r}")

    def named_after(theta):
        raise type(f"E_{abs(float(np.ravel(theta)[0])):.6f}".replace(".", "_"), (Exception,), {})()

    def transposed(theta):
        return np.swapaxes(REFERENCE["rotx"](theta), -1, -2)

    for func in (echo, named_after, transposed, lambda theta: f"input {theta!r}"):
        with pytest.raises(AssertionError) as err:
            check_cases({"rotx": func}, hidden)
        text = str(err.value)
        # every case fails, except where a transpose is the answer (theta = 0 or pi)
        assert text.count("(a case of rotx") >= len(hidden) - (2 if func is transposed else 0)
        for case in hidden:
            value = np.ravel(case["args"][0]["value"])[0]
            assert f"{abs(value):.6f}"[:7] not in text.replace("_", "."), (func, text)
            assert "[[" not in text and "you gave me" not in text and "input " not in text
    with pytest.raises(AssertionError) as err:
        check_cases({"rotx": transposed}, hidden)
    assert "likely mistake (transpose)" in str(err.value)
    assert "raised an exception of its own class" in _message(check_cases, named_after, hidden)
    first = hidden[0]["id"]
    assert f"hidden test {first} (a case of rotx): raised ValueError" in _message(
        check_cases, echo, hidden
    )


def _message(run, func, cases):
    with pytest.raises(AssertionError) as err:
        run({"rotx": func}, cases)
    return str(err.value)


# --------------------------------------------------------------------------- diagnosis


def _all_feedback(assignment, namespace, hidden=True):
    """(messages of every failing case, verdicts) of ``namespace``'s functions on the cases of
    ``assignment``, judged with the whole question as context (as the batch grader does)."""
    messages, verdicts = [], []
    for name in namespace:
        chosen = [c for c in cases_of(assignment, name) if hidden or not c["hidden"]]
        results = [(c, evaluate(namespace[name], c)) for c in chosen]
        for case, got in results:
            v = judge(case, got, REFERENCE if case["hidden"] else None, results)
            verdicts.append((case, got, v))
            if not v.passed:
                messages.append(v.message)
    return "\n".join(messages), verdicts


def test_px_py_swapped_is_not_called_l1_l2_swapped():
    def fk_2r(q1, q2, l1, l2):
        return REFERENCE["fk_2r"](q1, q2, l1, l2)[..., [1, 0, 2]]

    for hidden in (False, True):
        text, _ = _all_feedback("arm2r", {"fk_2r": fk_2r}, hidden)
        assert "l1 and l2 swapped" not in text
        assert "px and py are swapped" in text


def test_sin_cos_swapped_in_body_to_inertial_is_not_called_not_rotated():
    def body_to_inertial(xi_R, theta):
        xi_R = np.asarray(xi_R, float)
        c, s = np.sin(theta), np.cos(theta)  # swapped
        vx, vy = xi_R[..., 0], xi_R[..., 1]
        return np.stack([c * vx - s * vy, s * vx + c * vy, xi_R[..., 2] + 0 * c], axis=-1)

    for hidden in (False, True):
        text, _ = _all_feedback("odometry", {"body_to_inertial": body_to_inertial}, hidden)
        assert "not rotated" not in text  # right at theta = pi/2 only: a coincidence
        assert "likely mistake (sin and cos swapped)" in text


def test_a_negated_turn_is_not_blamed_on_the_wheels_alone():
    def body_velocity(phi_dot_l, phi_dot_r, r, d):
        out = REFERENCE["body_velocity"](phi_dot_l, phi_dot_r, r, d)
        return out * [1, 1, -1]  # the sign of theta_dot flipped, wheels in the right order

    text, _ = _all_feedback("odometry", {"body_velocity": body_velocity})
    assert "wheels swapped" not in text.replace("the wheels swapped, or", "")
    assert "likely mistake (turn sign)" in text and "the difference taken the other way" in text

    def odometry_step(pose, dphi_l, dphi_r, r, d, method="euler"):
        new = REFERENCE["odometry_step"](pose, dphi_l, dphi_r, r, d, method)
        pose = np.asarray(pose, float)
        new[..., 2] = 2 * pose[..., 2] - new[..., 2]  # the heading turned the other way only
        return new

    text, verdicts = _all_feedback("odometry", {"odometry_step": odometry_step})
    assert "likely mistake (turn sign)" not in text  # the exact steps' x, y contradict it
    assert "theta is what the mistake 'turn sign' gives (the other entries are right)" in text


def test_a_flipped_roty_is_told_where_its_minus_sign_goes():
    def roty(theta):
        c, s = np.cos(theta), np.sin(theta)
        return np.array([[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]])

    text, _ = _all_feedback("rotations", {"roty": roty})
    assert "likely mistake (transpose)" in text and "row 2, column 0" in text
    assert "row 0 column 1" not in text and "row 0, column 1" not in text


def _named(verdicts):
    return {v.cause.split(": ", 1)[0] for _, _, v in verdicts if not v.passed and v.cause}


@pytest.mark.parametrize("assignment", list(ASSIGNMENTS))
def test_every_catalogued_mistake_is_named_on_every_case_it_fails(assignment):
    """Each catalogue entry, handed in as a student's function, is named in every failing case
    whose result is comparable, with no other single cause."""
    for function in ASSIGNMENTS[assignment].functions:
        for mistake in catalogue(assignment).get(function, ()):
            _, verdicts = _all_feedback(assignment, {function: mistake.wrong})
            failing = [
                (c, g, v)
                for c, g, v in verdicts
                if not v.passed
                and (": expected " in v.message.splitlines()[0] or "misses the target" in v.message)
            ]
            assert failing, f"{function}: {mistake.name} loses no points"
            for case, _, v in failing:
                assert v.cause and mistake.name in v.cause.split(": ", 1)[0].split(" or "), (
                    f"{function}: {mistake.name} not named in {case['id']}:\n{v.message}"
                )


def test_a_coincidence_at_one_input_names_nothing():
    """'not rotated' matches sin/cos swapped at theta = pi/2 only: one case alone names it, the
    two public cases together do not."""
    cases = [c for c in all_cases("odometry")["body_to_inertial"] if not c["hidden"]]

    def swapped(xi_R, theta):
        return REFERENCE["body_to_inertial"](xi_R, np.pi / 2 - np.asarray(theta, float))

    first = judge(cases[0], evaluate(swapped, cases[0]))
    assert "not rotated" in first.message  # alone, the coincidence fits
    results = [(c, evaluate(swapped, c)) for c in cases]
    together = judge(cases[0], results[0][1], None, results)
    assert "not rotated" not in together.message


def test_relations_without_a_catalogue_entry():
    def rot2d(theta):  # a scaled copy
        return 2 * REFERENCE["rot2d"](theta)

    def transform_point(T, q):  # x and y of the result swapped
        return REFERENCE["transform_point"](T, q)[..., [1, 0, *range(2, np.shape(q)[-1])]]

    def odometry_step(pose, dphi_l, dphi_r, r, d, method="euler"):  # the step's dx negated
        pose = np.asarray(pose, float)
        new = REFERENCE["odometry_step"](pose, dphi_l, dphi_r, r, d, method)
        new[..., 0] = 2 * pose[..., 0] - new[..., 0]
        return new

    text, _ = _all_feedback("rotations", {"rot2d": rot2d})
    assert "twice the expected value" in text
    text, _ = _all_feedback("transforms", {"transform_point": transform_point})
    assert "x and y are swapped" in text
    text, _ = _all_feedback("odometry", {"odometry_step": odometry_step})
    assert "the step (the change of the pose): x has the wrong sign" in text


def test_a_stub_is_not_written_yet_and_an_exception_shows_the_students_line(tmp_path):
    cell = tmp_path / "cell.py"  # a file, as the cells of a Jupyter kernel are (linecache)
    cell.write_text(
        "import numpy as np\n\ndef rotz(theta):\n    'Rotation about z.'\n    ...\n"
        "\ndef rotx(theta):\n    c = np.cos(theta)\n    return np.array([[1, 0], "
        "[0, c]]) @ np.ones(3)\n"
    )
    namespace = {}
    exec(compile(cell.read_text(), str(cell), "exec"), namespace)
    text = _feedback(namespace, [c for c in cases_of("rotations", "rotz") if not c["hidden"]])
    assert "your rotz is not written yet" in text and "return" not in text
    text = _feedback(namespace, [c for c in cases_of("rotations", "rotx") if not c["hidden"]])
    assert "at line 3 of your rotx" in text and "@ np.ones(3)" in text
    assert "`@` needs the inner sizes to agree" in text


def test_a_stub_in_a_question_of_several_functions_is_told_once():
    """elementary grades rotx, roty and rotz; its hidden case ids are elementary-<n>, not
    rotx-<n>: a stub rotx is still one line, and the wrong roty keeps its own feedback."""

    def rotx(theta):
        """Rotation about x."""
        ...

    def roty(theta):
        return np.swapaxes(REFERENCE["roty"](theta), -1, -2)

    cases = [c for c in all_cases("rotations")["elementary"] if c["function"] != "rotz"]
    text = _feedback({"rotx": rotx, "roty": roty}, cases)
    assert text.count("rotx") == 1 and "your rotx is not written yet" in text, text
    assert "your roty fails" in text and "likely mistake (transpose)" in text


# --------------------------------------------------------------------------- issue 23: the words

BLANK_ATTEMPT = """
import numpy as np
from grader.bank import all_cases
from kinlab.checks import check_cases

def rotx(theta):
    ...

def roty(theta):
    ...

answers = {v: ... for v in ("dof_epuck", "controls_epuck", "dof_car", "controls_car")}
for assignment, question, namespace in [("rotations", "elementary", {"rotx": rotx, "roty": roty}),
                                        ("odometry", "mobile_dof", answers)]:
    try:
        check_cases(namespace, all_cases(assignment)[question])
    except AssertionError as err:
        print(err)
"""


def test_messages_come_in_the_order_of_the_cases_whatever_the_hash_seed():
    """A blank attempt (two stubs, a function never defined, four answers left `...`): the same
    text under every PYTHONHASHSEED (the stubs were once listed in the order of a set)."""
    import os
    import subprocess
    import sys

    root = Path(__file__).resolve().parent.parent
    texts = set()
    for seed in ("0", "1", "2", "3", "12345"):
        env = dict(os.environ, PYTHONHASHSEED=seed)
        proc = subprocess.run(
            [sys.executable, "-c", BLANK_ATTEMPT],
            capture_output=True,
            text=True,
            env=env,
            cwd=root,
            timeout=120,
        )
        assert proc.returncode == 0, proc.stderr
        texts.add(proc.stdout)
    assert len(texts) == 1, texts
    lines = texts.pop().splitlines()
    assert lines[:3] == [
        "your rotx is not written yet: replace the `...` in its body with your code",
        "your roty is not written yet: replace the `...` in its body with your code",
        "rotz is not defined: run the cell that defines it",
    ]
    set_lines = [l.split(":")[0] for l in lines if l.endswith("is not set")]
    assert set_lines == [
        f"hidden test mobile_dof-{k} (the value of {v}, the {robot})"
        for k, v, robot in [
            (5, "dof_epuck", "e-puck"),
            (6, "controls_epuck", "e-puck"),
            (7, "dof_car", "car"),
            (8, "controls_car", "car"),
        ]
    ]


def test_every_group_is_said_in_words():
    """No hidden test is "a case of the kind 'cw'": every group of the exercises has words (in
    kinlab.checks) or is named after the function or the answer it checks."""
    from grader.bank import ASSIGNMENTS
    from kinlab.checks import _ANSWER_WORDS, _GROUP_WORDS, _case_kind

    for assignment in ASSIGNMENTS:
        for question, cases in all_cases(assignment).items():
            for case in (c for c in cases if c["hidden"]):
                group, kind = case["group"], _case_kind(case)
                if case.get("kind") == "value":
                    assert group in _ANSWER_WORDS or group in (case["function"], "value"), group
                    assert kind.startswith(f"the value of {case['function']}"), kind
                else:
                    assert group in _GROUP_WORDS or group == case["function"], (question, group)
                assert "of the kind" not in kind and "a case" != kind, kind


def test_pass_notes_say_what_the_hidden_tests_check_in_words():
    import re

    import yaml

    from grader.exercises.assign import pass_note
    from grader.bank import ASSIGNMENTS

    notes = {q: pass_note(cases) for a in ASSIGNMENTS for q, cases in all_cases(a).items()}
    assert notes["R_AB_drawn"] == (
        "the value of R_AB_drawn is not checked here, only its form; R_AB_practice is right; "
        "the hidden tests also check the value of R_AB_drawn"
    )
    assert notes["circle_wheels"] == (
        "the value of circle_wheels_cw is not checked here, only its "
        "form; circle_wheels_practice is right; the hidden tests also "
        "check the value of circle_wheels_cw (the clockwise circle)"
    )
    assert notes["axis_angle_of"].startswith(
        "the values of angle_R3 and axis_R3 are not checked here, only their form; "
        "angle_practice and axis_practice are right;"
    )
    assert notes["tricycle_constraints"].startswith(
        "the values are not checked here, only their form"
    )
    for q, cases in ((q, c) for a in ASSIGNMENTS for q, c in all_cases(a).items()):
        if any(c["compare"].get("how") == "form" for c in cases if not c["hidden"]):
            assert notes[q].startswith("the value"), notes[q]  # the first words say so
    assert notes["mobile_dof"].endswith(
        "the hidden tests also check the values of dof_epuck and "
        "controls_epuck (the e-puck) and the values of dof_car "
        "and controls_car (the car)"
    )
    assert notes["odometry_step"].endswith("bad input (ValueError) and method='midpoint'")
    assert notes["right_handed"].startswith("the value of right_handed is not checked here")
    for question, note in notes.items():
        assert yaml.safe_load(f"success_message: {note}") == {"success_message": note}, question
        assert not re.search(
            r"\b1 (points|cases|public cases)\b|also check (value|cw|targets|"
            r"human|epuck|car|midpoint)\b",
            note,
        ), note


def test_counts_agree_with_their_nouns():
    from kinlab.checks import _case_kind, counted

    assert [counted(n, "point") for n in (1, 1.0, 2, 0.5)] == [
        "1 point",
        "1 point",
        "2 points",
        "0.5 points",
    ]
    case = next(c for c in cases_of("rotations", "rot2d") if c["group"] == "batch")
    one = dict(case, args=[{"kind": "array", "dtype": "float64", "shape": [1], "value": [0.1]}])
    assert _case_kind(one).startswith("a batch of 1 input:")
    rotz = [c for c in cases_of("rotations", "rotz") if not c["hidden"]][:1]
    text = _feedback({"rotz": lambda theta: np.eye(3)}, rotz)
    assert text.startswith("your rotz fails 1 of 1 case:\n")


def _formula(text):
    """``text`` as a formula's characters say it: no spaces, ``*``, backticks or ``np.``."""
    return re.sub(r"np\.|numpy\.|[\s*`]", "", text)


def test_no_hint_hands_over_the_line_that_fixes_it():
    """A hint names the misconception and points at the idea; the line that fixes the answer is
    only in the solutions an instructor releases: no hint holds a line (or a returned
    expression) of a master's solution code, however it is spaced."""
    from grader.exercises.assign import solution_source

    lines = set()
    for name in ASSIGNMENTS:
        for line in solution_source(name).splitlines():
            code = line.strip().removeprefix("return ")
            if (
                not code.startswith(
                    ("def ", "#", '"""', "import ", "raise ", "if ", "elif ", "else", "for ")
                )
                and len(_formula(code)) >= 5
            ):
                lines.add(_formula(code))
    assert len(lines) > 50
    hints = {(f, m.name): m.hint for a in ASSIGNMENTS for f, ms in catalogue(a).items() for m in ms}
    assert len(hints) > 60
    assert [(k, h, line) for k, h in hints.items() for line in lines if line in _formula(h)] == []
    assert "R_AB@R_BC" in lines and "r(phi_r-phi_l)/d" not in _formula(" ".join(hints.values()))


def test_a_message_keeps_its_closing_quote():
    """A message that ends with a quoted answer (``got 'ACD'``) ends with its quote: the text is
    shown as it is (otter's own rendering stripped quotes from both ends)."""
    case = next(c for c in all_cases("frames")["right_handed"] if c.get("practice"))
    with pytest.raises(AssertionError) as err:
        check_cases({"right_handed_practice": "ACD"}, [case])
    assert type(err.value).__name__ == "Feedback" and "'ACD'" in str(err.value)


README = Path(__file__).resolve().parent.parent / "README.md"
README_EXAMPLES = (
    "frames/to_coords_no_transpose.py",
    "rotations/roty_sign.py",
    "rotations/compose_wrong_order.py",
    "transforms/camera_wrong_order.py",
    "arm2r/fk_sin_cos_swapped.py",
    "odometry/step_end_heading.py",
    "odometry/wheel_speeds_rim_speeds.py",
)
"""Corpus files whose public-case feedback the README shows, in this order."""
README_PRACTICE = ("rotations/axes_as_rows.py", "arm2r/only_zero_and_pi.py")
"""Practice attempts (``tests/corpus/values/``) whose feedback the README shows after them."""
START, END = "<!-- feedback examples -->\n```\n", "```\n<!-- end of feedback examples -->"


def feedback_examples():
    """The README's feedback examples: what ``grader.check`` says to each of
    :data:`README_EXAMPLES` (their public cases), one block after another."""
    blocks = []
    for rel in README_EXAMPLES:
        path = CORPUS / rel
        _, _, namespace = parse(path)
        assignment, names = _defined(path, namespace)
        public = [c for n in names for c in cases_of(assignment, n) if not c["hidden"]]
        blocks.append(_feedback(namespace, public).rstrip())
    for rel in README_PRACTICE:
        path = CORPUS.parent / "values" / rel
        _, _, namespace = parse(path)
        practice = [
            c
            for cases in all_cases(path.parent.name).values()
            for c in cases
            if c.get("practice") and c["function"] in namespace
        ]
        blocks.append(_feedback(namespace, practice).rstrip())
    return "\n\n".join(blocks) + "\n"


def test_readme_shows_the_current_feedback():
    text = README.read_text()
    assert START in text and END in text
    shown = text.split(START, 1)[1].split(END, 1)[0]
    assert shown == feedback_examples(), (
        "README: paste tests/test_feedback.py's "
        "feedback_examples() between the feedback-examples markers"
    )


def test_no_hint_prints_a_formula():
    """A hint names the misconception and points at the idea; a formula (terms joined by an
    operator, a transpose, a matrix product) is the line that fixes the answer, which only the
    solutions an instructor releases hold. Code names in backticks (`*`, `@`) are words here."""
    formula = re.compile(r"\S \+ \S|\S - \S|\S \* \S|\S / \S|@|\^T")
    found = [
        (a, k, m.name, m.hint)
        for a in ASSIGNMENTS
        for k, ms in catalogue(a).items()
        for m in ms
        if formula.search(re.sub(r"`[^`]*`", "", m.hint))
    ]
    assert found == [], found
    assert formula.search("px = l1 cos q1 + l2 cos(q1 + q2)") and formula.search("-R^T p")
