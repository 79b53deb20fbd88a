"""``python -m grader assign``: otter assign on the masters -> student notebooks and autograders.

For each assignment (see :data:`grader.bank.ASSIGNMENTS`) this

1. stages the master in a scratch folder as ``<assignment>.ipynb`` (otter names its outputs after
   the master, and the student's ``grader.check`` wants the assignment's file name), with its
   test cells regenerated from :func:`grader.bank.all_cases` (:func:`sync_master`), a copy of
   ``kinlab``, the public cases in ``cases/`` and the hidden cases in ``hidden/``;
2. runs ``otter assign`` on it (in a subprocess, with a timeout: widgets have hung otter before);
3. writes ``DIR/student/<assignment>/`` (the student notebook, stripped of widget state and
   outputs, plus ``kinlab``, the public cases, otter's public tests and a ``requirements.txt``
   with only the student requirements) and ``DIR/student/<assignment>.zip`` of it, and
   ``DIR/autograder/<assignment>-autograder.zip`` (Gradescope-ready: otter's zip with our
   ``run_otter.py``, see :mod:`grader.exercises.gradescope_run`) next to otter's full
   autograder folder ``DIR/autograder/<assignment>/`` (solutions notebook included: private).

The master's test cells are generated, never typed: ``python -m grader assign --sync`` rewrites
them in the committed masters, and ``tests/test_exercises.py`` fails if a master is out of sync.

>>> cells = render_tests("rotations")["elementary"]
>>> [c.splitlines()[0] for c in cells][1], [c.splitlines()[3] for c in cells][0]
('# HIDDEN', 'def test_elementary_public(rotx, roty, rotz):')
"""

import hashlib
import json
import re
import shutil
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

import nbformat
import yaml

from kinlab.checks import counted, groups, hidden_checks, joined

from .. import ROOT
from ..bank import ASSIGNMENTS, all_cases, assignment
from ..bank.cases import write_cases
from ..bank.question import is_practice

KINLAB = ROOT / "book" / "kinlab"
SOLUTIONS = ROOT / "solutions"

STUDENT_REQUIREMENTS = [
    "numpy==2.4.6",
    "matplotlib==3.11.2",
    "ipywidgets==8.1.9",
    "ipykernel==7.4.0",
    "otter-grader==7.0.0",
]
"""What a student notebook needs, pinned as in the project's requirements.txt (no solutions)."""

OTTER_TIMEOUT = 600
"""Seconds allowed for one ``otter assign`` run (it has hung on widgets in older versions)."""

_IGNORE = shutil.ignore_patterns("__pycache__", "*.pyc", ".ipynb_checkpoints")


# ----------------------------------------------------------------------------- test cells

TRUSTED_TIP_2R = '''\
def tip_2r(q1, q2, l1, l2):
    """Tip (px, py) of the 2R arm, l1 e^(i q1) + l2 e^(i (q1 + q2)): the trusted FK residual."""
    import numpy as np
    q1, q2 = np.asarray(q1, dtype=float), np.asarray(q2, dtype=float)
    z = l1 * np.exp(1j * q1) + l2 * np.exp(1j * (q1 + q2))
    return np.stack([z.real, z.imag], axis=-1)
'''
"""The FK that the hidden IK tests measure the residual with. It lives in those tests (autograder
only, never in ``kinlab``), because the zip must not ship ``solutions``: a submission on Gradescope
can import anything the zip holds. Written as a complex exponential, and checked against
``solutions.arm2r.fk_2r`` in ``tests/test_exercises.py``."""


def pass_note(cases):
    """What a passed public test did and did not check (otter shows it as the success message):
    its public cases, the answers whose form alone they check, and what the hidden tests check
    beyond them, in words (:func:`kinlab.checks.hidden_checks`).

    >>> pass_note(all_cases("frames")["to_coords"])  # doctest: +NORMALIZE_WHITESPACE
    'passed the 5 public cases; the hidden tests also check random inputs, edge cases, batches and
    bad input (ValueError)'
    >>> pass_note(all_cases("odometry")["circle_wheels"])  # doctest: +NORMALIZE_WHITESPACE
    'the value of circle_wheels_cw is not checked here, only its form; circle_wheels_practice is
    right; the hidden tests also check the value of circle_wheels_cw (the clockwise circle)'
    >>> pass_note(all_cases("odometry")["mobile_dof"])  # doctest: +NORMALIZE_WHITESPACE
    'the values are not checked here, only their form (dof_epuck, controls_epuck, dof_car and
    controls_car); the hidden tests also check the values of dof_epuck and controls_epuck (the
    e-puck) and the values of dof_car and controls_car (the car)'
    """
    public = [c for c in cases if not c["hidden"]]
    practice = [c["function"] for c in public if is_practice(c)]
    text = (
        f"{joined(practice)} {'are' if len(practice) > 1 else 'is'} right"
        if practice
        else "passed the public case"
        if len(public) == 1
        else f"passed the {counted(len(public), 'public case')}"
    )
    form_only = list(
        dict.fromkeys(c["function"] for c in public if c.get("compare", {}).get("how") == "form")
    )
    if form_only and all(c.get("compare", {}).get("how") == "form" for c in public):
        text = (
            "the values are not checked here, only their form"
            if len(form_only) > 1
            else "the value is not checked here, only its form"
        ) + f" ({joined(form_only)})"
    elif form_only:  # the first words say so: a green check must not read as a right answer
        value = "values" if len(form_only) > 1 else "value"
        text = (
            f"the {value} of {joined(form_only)} {'are' if len(form_only) > 1 else 'is'} "
            f"not checked here, only {'their' if len(form_only) > 1 else 'its'} form; {text}"
        )
    checks = hidden_checks(cases)
    return f"{text}; the hidden tests also check {joined(checks)}" if checks else text


def _case_file(name, hidden):
    return f"hidden/{name}.json" if hidden else f"cases/{name}.json"


def render_tests(name):
    """``{question: [test cell source, ...]}``: one otter test per group of cases."""
    out = {}
    for question, cases in all_cases(name).items():
        cells = []
        for group, _points, hidden in groups(cases):
            needs_tip = hidden and any(
                c["compare"].get("how") == "ik_2r" for c in cases if c["group"] == group
            )
            names = list(dict.fromkeys(c["function"] for c in cases if c["group"] == group))
            lines = (
                ["# HIDDEN"]
                if hidden
                else [
                    '""" # BEGIN TEST CONFIG',
                    f"success_message: {pass_note(cases)}",
                    '""" # END TEST CONFIG',
                ]
            )
            lines += [
                f"def test_{question}_{group}({', '.join(names)}):",
                "    from kinlab.checks import check_group",
            ]
            space = ", ".join(f'"{n}": {n}' for n in names)
            call = (
                f'    check_group({{{space}}}, "{_case_file(name, hidden)}", '
                f'"{question}", "{group}"'
            )
            if needs_tip:  # IK is graded by the FK residual: the tip formula, in the test itself
                lines += ["    " + line if line else "" for line in TRUSTED_TIP_2R.splitlines()]
                call += ', reference={"fk_2r": tip_2r}'
            lines += [call + ")", "", f"test_{question}_{group}({', '.join(names)})"]
            cells.append("\n".join(lines))
        out[question] = cells
    return out


def _config(cell):
    """(marker, YAML config) of a raw otter cell such as ``# BEGIN QUESTION``."""
    text = cell.source if isinstance(cell.source, str) else "".join(cell.source)
    first, _, rest = text.partition("\n")
    return first.strip().upper(), rest


_POINTS = re.compile(r" \(\d+(\.\d+)? points?\)$")


def with_points(prompt, points):
    """The prompt with its question's points at the end of its first line (the heading), so that
    the student sees them; ``points`` is a number or otter's list of per-test points.

    >>> with_points("## 1. Forward kinematics (3 points)\\n\\nWrite...", [2, 3, 4.5])
    '## 1. Forward kinematics (9.5 points)\\n\\nWrite...'
    """
    total = sum(points) if isinstance(points, list) else points
    first, newline, rest = prompt.partition("\n")
    return f"{_POINTS.sub('', first)} ({total:g} point{'s' * (total != 1)}){newline}{rest}"


def sync_master(nb, name):
    """Regenerate, in place, every question's test cells and point list from the cases.

    Each graded question (``# BEGIN QUESTION`` whose ``name`` is a graded question) gets
    ``points: [...]`` (one entry per test) and the cells between its ``# BEGIN TESTS`` and
    ``# END TESTS`` replaced; every question's prompt heading shows its points
    (:func:`with_points`). Returns ``nb``; raises ``ValueError`` if a graded question is
    missing from the master or has no test block.
    """
    cells_by_q = render_tests(name)
    points_by_q = {q: [p for _, p, _ in groups(c)] for q, c in all_cases(name).items()}
    out, seen, question, i = [], set(), None, 0
    cells = nb.cells
    while i < len(cells):
        cell = cells[i]
        marker, body = _config(cell) if cell.cell_type == "raw" else ("", "")
        if marker == "# BEGIN QUESTION":
            config = yaml.safe_load(body) or {}
            question = config.get("name") if config.get("name") in cells_by_q else None
            if question:
                config["points"] = [int(p) if p == int(p) else p for p in points_by_q[question]]
                cell.source = "# BEGIN QUESTION\n" + yaml.safe_dump(config, sort_keys=False)
            prompt = cells[i + 1] if i + 1 < len(cells) else None
            if prompt is not None and prompt.cell_type == "markdown" and "points" in config:
                prompt.source = with_points(prompt.source, config["points"])
        elif marker == "# END QUESTION":
            question = None
        elif marker == "# BEGIN TESTS" and question:
            out.append(cell)
            out += [nbformat.v4.new_code_cell(src) for src in cells_by_q[question]]
            while i < len(cells) and _config(cells[i])[0] != "# END TESTS":
                i += 1
            if i == len(cells):
                raise ValueError(f"{name}: question {question!r} has no '# END TESTS' cell")
            seen.add(question)
            cell = cells[i]
        out.append(cell)
        i += 1
    missing = sorted(set(cells_by_q) - seen)
    if missing:
        raise ValueError(
            f"{name}: the master has no question with a test block for {', '.join(missing)}"
        )
    nb.cells = out
    for cell in nb.cells:  # stable ids, so that a re-sync with no change changes no byte
        cell.pop("id", None)
    nb.nbformat, nb.nbformat_minor = 4, 4
    return nb


def solution_cells(nb):
    """Sources of the code cells inside raw ``# BEGIN SOLUTION`` / ``# END SOLUTION`` blocks."""
    inside, out = False, []
    for cell in nb.cells:
        marker = _config(cell)[0] if cell.cell_type == "raw" else ""
        if marker.startswith("# BEGIN SOLUTION"):
            inside = True
        elif marker.startswith("# END SOLUTION"):
            inside = False
        elif inside and cell.cell_type == "code":
            out.append(cell.source)
    return out


def solution_source(name):
    """The master's solution code of ``name`` as one module source (instructor-side only).

    >>> "def rotz(" in solution_source("rotations")
    True
    """
    return "import numpy as np\n\n\n" + "\n\n\n".join(solution_cells(read_master(name))) + "\n"


def read_master(name):
    """The committed master notebook of an assignment."""
    return nbformat.read(assignment(name).master, as_version=4)


def master_in_sync(name):
    """True if the committed master's test cells are those :func:`sync_master` generates."""
    nb = read_master(name)
    before = nbformat.writes(nb)
    return nbformat.writes(sync_master(nb, name)) == before


def write_master(name):
    """Rewrite the committed master with regenerated test cells (``--sync``)."""
    path = assignment(name).master
    nb = sync_master(read_master(name), name)
    for cell in nb.cells:  # committed without outputs
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = [], None
    path.write_text(nbformat.writes(nb) + "\n", encoding="utf-8")
    return path


# ----------------------------------------------------------------------------- staging


def master_config(nb):
    """The ``# ASSIGNMENT CONFIG`` of a master, as a dict."""
    for cell in nb.cells:
        if cell.cell_type == "raw" and _config(cell)[0] == "# ASSIGNMENT CONFIG":
            return yaml.safe_load(_config(cell)[1]) or {}
    raise ValueError("the master has no '# ASSIGNMENT CONFIG' raw cell")


def stage(name, folder):
    """Lay out everything otter assign needs for ``name`` in ``folder``; returns the notebook."""
    folder = Path(folder)
    nb = sync_master(read_master(name), name)
    config = master_config(nb)
    if config.get("name") != name:
        raise ValueError(
            f"{assignment(name).master}: ASSIGNMENT CONFIG name must be {name!r}; "
            f"got {config.get('name')!r}"
        )
    shutil.copytree(KINLAB, folder / "kinlab", ignore=_IGNORE)
    questions = all_cases(name)
    write_cases(name, questions, folder / _case_file(name, hidden=False), hidden=False)
    write_cases(name, questions, folder / _case_file(name, hidden=True), hidden=True)
    shipped = [*config.get("files", ()), *config.get("autograder_files", ())]
    if any(Path(f).parts[:1] == ("solutions",) for f in shipped):
        raise ValueError(
            f"{assignment(name).master}: the reference package must not be shipped "
            f"(files/autograder_files list 'solutions'): a submission can import "
            f"whatever the zip holds"
        )
    notebook = folder / f"{name}.ipynb"
    nbformat.write(nb, notebook)
    return notebook


def run_otter_assign(notebook, result, timeout=OTTER_TIMEOUT):
    """``otter assign notebook result`` in a subprocess; raises with otter's output on failure."""
    cmd = [sys.executable, "-m", "otter", "assign", str(notebook), str(result)]
    try:
        proc = subprocess.run(
            cmd, cwd=Path(notebook).parent, capture_output=True, text=True, timeout=timeout
        )
    except subprocess.TimeoutExpired:
        raise RuntimeError(
            f"otter assign on {notebook} did not finish in {timeout} s (a widget "
            f"cell waiting for input?)"
        ) from None
    if proc.returncode != 0:
        raise RuntimeError(
            f"otter assign failed on {notebook} (exit {proc.returncode}):\n"
            f"{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
        )
    return proc


def otter_run(zip_path, notebook, out, timeout=600):
    """otter's own grading: ``otter run -a zip_path notebook -o out``; returns its results.json.

    The reference that ``python -m grader grade`` is compared with (tests, benchmarks). Raises
    with otter's output if it fails or does not finish in ``timeout`` seconds.
    """
    Path(out).mkdir(parents=True, exist_ok=True)
    cmd = [sys.executable, "-m", "otter", "run", "-a", str(zip_path), str(notebook), "-o", str(out)]
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        raise RuntimeError(f"otter run on {notebook} did not finish in {timeout} s") from None
    if proc.returncode != 0:
        raise RuntimeError(
            f"otter run failed on {notebook} (exit {proc.returncode}):\n"
            f"{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}"
        )
    return json.loads((Path(out) / "results.json").read_text())


# ----------------------------------------------------------------------------- outputs

LEAKY_METADATA = ("widgets",)
"""Notebook metadata that the student copy never keeps (widget state is 100s of KB of frames)."""


SOLUTION_MARKERS = ("# BEGIN SOLUTION", "# END SOLUTION", "# SOLUTION", "# HIDDEN", "hidden/")
"""Text that must never reach a student notebook (otter left a solution or hidden test in)."""


def clean_student_notebook(path):
    """Strip widget state, outputs and execution counts from a student notebook, in place;
    refuse (``RuntimeError``) a notebook that still holds a solution or
    hidden-test marker."""
    nb = nbformat.read(path, as_version=4)
    text = nbformat.writes(nb)
    leaked = [m for m in SOLUTION_MARKERS if m in text]
    if leaked:
        raise RuntimeError(
            f"{path}: the student notebook still contains {leaked}: is every "
            f"solution cell inside a raw '# BEGIN SOLUTION' block?"
        )
    for key in LEAKY_METADATA:
        nb.metadata.pop(key, None)
    for cell in nb.cells:
        cell.metadata.pop("widgets", None)
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = [], None
    nbformat.validate(nb)
    nbformat.write(nb, path)
    return nb


def written_questions(nb):
    """``[{"name", "points"}]`` of a master's written questions (``manual: true``), in order.

    >>> written_questions(read_master("odometry"))
    [{'name': 'nonholonomic', 'points': 2}]
    """
    out = []
    for cell in nb.cells:
        marker, body = _config(cell) if cell.cell_type == "raw" else ("", "")
        config = yaml.safe_load(body) if marker == "# BEGIN QUESTION" else None
        if config and config.get("manual"):
            out.append({"name": config["name"], "points": config.get("points", 0)})
    return out


RUN_PROGRAM = Path(__file__).with_name("gradescope_run.py")
"""Shipped as the zip's ``run_otter.py`` (what Gradescope's ``run_autograder`` calls)."""
GRADE = Path(__file__).resolve().parents[1] / "grade"
KIT = {
    "__init__.py": '"""The batch grader\'s trusted code, as the Gradescope zip runs it."""\n',
    **{
        m: GRADE / m
        for m in ("limits.py", "protocol.py", "scoring.py", "reports.py", "submissions.py")
    },
    "runner.py": GRADE / "runner.py",
    "reference.py": TRUSTED_TIP_2R,
}
"""``grading/`` in the zip: the modules of :mod:`grader.grade` that read a submission, check what
comes back and judge it (no solutions: they import only kinlab), the runner, and the tip formula
of the hidden IK tests; ``cases.json`` (every case, expected values included) is added per
assignment. All of it stays root-only on Gradescope (:mod:`grader.exercises.gradescope_run`)."""
SETUP = """
# kinlab: the submission's code runs as a uid of its own (grading/runner.py gives up root); it
# reads the Python install under /root/miniforge3, so /root may be passed through (not listed)
chmod a+x /root
"""
"""Appended to otter's ``setup.sh``."""


def gradescope_zip(otter_zip, target, written, name):
    """Copy otter's autograder zip to ``target`` with our ``run_otter.py`` (:mod:`grader.
    gradescope_run`: the batch grader's trusted grading, scores visible at once, written answers
    shown), the grading kit (:data:`KIT`, and every case of ``name`` in ``grading/cases.json``),
    ``written.json`` and the set-up lines of :data:`SETUP`."""
    from .gradescope_run import KIT as FOLDER
    from .gradescope_run import WRITTEN

    target.unlink(missing_ok=True)
    with (
        zipfile.ZipFile(otter_zip) as src,
        zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as dst,
    ):
        for item in src.infolist():
            if item.filename == "setup.sh":
                dst.writestr(item, src.read(item).decode().rstrip("\n") + "\n" + SETUP)
            elif item.filename not in ("run_otter.py", WRITTEN):
                dst.writestr(item, src.read(item))
        dst.write(RUN_PROGRAM, "run_otter.py")
        dst.writestr(WRITTEN, json.dumps(written, indent=1) + "\n")
        for file, content in KIT.items():
            data = content.read_bytes() if isinstance(content, Path) else content.encode()
            dst.writestr(f"{FOLDER}/{file}", data)
        dst.writestr(
            f"{FOLDER}/cases.json",
            json.dumps({"assignment": name, "questions": all_cases(name)}, indent=None),
        )
    return target


def _zip_dir(folder, target, prefix):
    target.unlink(missing_ok=True)
    with zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as zf:
        for f in sorted(Path(folder).rglob("*")):
            if f.is_file():
                zf.write(f, Path(prefix) / f.relative_to(folder))
    return target


def assign_one(name, out):
    """Build the student folder and the autograder of one assignment under ``out``."""
    out = Path(out)
    student, autograder = out / "student" / name, out / "autograder"
    with tempfile.TemporaryDirectory(prefix=f"assign-{name}-") as tmp:
        notebook = stage(name, Path(tmp) / "src")
        run_otter_assign(notebook, Path(tmp) / "dist")
        dist = Path(tmp) / "dist"
        zips = sorted((dist / "autograder").glob(f"{name}-autograder_*.zip"))
        if len(zips) != 1:
            raise RuntimeError(f"otter assign made {len(zips)} autograder zips for {name}")
        shutil.rmtree(student, ignore_errors=True)
        shutil.copytree(dist / "student", student, ignore=_IGNORE)
        autograder.mkdir(parents=True, exist_ok=True)
        gradescope_zip(
            zips[0],
            autograder / f"{name}-autograder.zip",
            written_questions(nbformat.read(notebook, as_version=4)),
            name,
        )
        shutil.rmtree(autograder / name, ignore_errors=True)
        shutil.copytree(dist / "autograder", autograder / name, ignore=_IGNORE)
        (autograder / name / zips[0].name).unlink()
    clean_student_notebook(student / f"{name}.ipynb")
    (student / "requirements.txt").write_text("\n".join(STUDENT_REQUIREMENTS) + "\n")
    _zip_dir(student, out / "student" / f"{name}.zip", name)
    return student, autograder / f"{name}-autograder.zip"


def assign(names=None, out=ROOT / "_build"):
    """Run :func:`assign_one` for ``names`` (default: every assignment); returns the outputs."""
    names = list(names or ASSIGNMENTS)
    for n in names:
        assignment(n)  # fail on a typo before any slow work
    return {n: assign_one(n, out) for n in names}


INPUTS = (
    "requirements.txt",
    "book/kinlab",
    "solutions",
    "grader/__init__.py",
    "grader/bank",
    "grader/exercises",
    "grader/grade",
    "grader/site/exercises.py",
)
"""What shapes the exercise outputs besides the masters: these files, and every ``.py`` file under
these folders (the student package, the reference, the question bank, otter assign and the zip,
the grading kit the zip ships, the site extension that calls :func:`assign`)."""


def input_files(names=None, root=ROOT):
    """The files :func:`source_hash` reads under ``root``: the masters of ``names`` (default:
    every assignment), then :data:`INPUTS`, in a fixed order.

    >>> [str(f.relative_to(ROOT)) for f in input_files(["frames"])][:2]
    ['book/02-frames/frames-master.ipynb', 'requirements.txt']
    """
    root = Path(root)
    files = [root / assignment(n).master.relative_to(ROOT) for n in (names or ASSIGNMENTS)]
    for entry in INPUTS:
        path = root / entry
        files += [path] if path.is_file() else sorted(path.rglob("*.py"))
    return files


def source_hash(names=None, root=ROOT):
    """Hash of everything that shapes the exercise outputs (:func:`input_files`): ``python -m
    grader build`` and the site extension rebuild the notebooks and zips only when it changes."""
    h = hashlib.sha256()
    for f in input_files(names, root):
        h.update(str(f.relative_to(root)).encode())
        h.update(f.read_bytes())
    return h.hexdigest()
