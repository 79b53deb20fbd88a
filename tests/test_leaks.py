"""The privacy invariant (docs/design.md section 4), tested on every public output.

No line of a master's solution block, no hidden test (its code, its case file, its random
inputs) and no line of a ``solutions`` function body may appear in the student folders, the
exercise views and downloads, or the built site (HTML with its markup stripped, downloads,
``_sources`` if any, ``searchindex.js``), nor in notebook metadata.
"""

import ast
import html
import inspect
import json
import re
import textwrap
import zipfile

import nbformat
import numpy as np
import pytest

import solutions
from grader.exercises.assign import read_master, render_tests
from grader.bank import ASSIGNMENTS, all_cases
from grader.site.exercises import refresh, view_paths

pytestmark = pytest.mark.slow
MIN_CODE = 22  # shorter lines (``return T``, ``c, s = ...``) are too generic to be evidence


_BOILERPLATE = re.compile(r"^\w+ = np\.asarray\(\w+(, dtype=float)?\)$|^raise |^f?\"")
"""Input conversion and error-message lines: shared by any numpy code, not a solution."""


def _code_lines(source):
    lines = [l.strip() for l in source.splitlines()]
    return {
        l
        for l in lines
        if len(l) >= MIN_CODE
        and not l.startswith(("#", '"""', "'''"))
        and not _BOILERPLATE.match(l)
        and not l.endswith(("(", "[", "{"))  # the head of a call split over lines says nothing
    }


def solution_block_lines():
    """Lines of every solution block of every master (code and written answers)."""
    out = set()
    for name in ASSIGNMENTS:
        inside = False
        for cell in read_master(name).cells:
            text = cell.source.strip().upper()
            if cell.cell_type == "raw" and text.startswith("# BEGIN SOLUTION"):
                inside = True
            elif cell.cell_type == "raw" and text.startswith("# END SOLUTION"):
                inside = False
            elif cell.cell_type == "code" and "# BEGIN SOLUTION" in cell.source:
                body = cell.source.split("# BEGIN SOLUTION", 1)[1].split("# END SOLUTION")[0]
                out |= _code_lines(body)
            elif inside and cell.cell_type == "markdown":
                out |= {l.strip() for l in cell.source.splitlines() if len(l.strip()) > 40}
    return out


def _statements(source):
    """The simple statements of ``source`` (a function), each on one line, whitespace collapsed:
    what a line of code says, however a formatter splits it over lines."""
    tree = ast.parse(textwrap.dedent(source))
    compound = (ast.FunctionDef, ast.If, ast.For, ast.While, ast.With, ast.Try, ast.ClassDef)
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.stmt) and not isinstance(node, compound):
            if isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant):
                continue  # a docstring
            out.add(" ".join(ast.get_source_segment(textwrap.dedent(source), node).split()))
    return out


def reference_body_lines():
    """The statements of the bodies of every function in the ``solutions`` package, each on one
    line (:func:`_statements`; matched with the whitespace left out, :func:`_leaks`)."""
    out = set()
    for module in (
        solutions.frames,
        solutions.rotations,
        solutions.transforms,
        solutions.arm2r,
        solutions.diffdrive,
        solutions.mobility,
        solutions.scara,
        solutions.steered,
    ):  # not _validate: input checks only
        for _, func in inspect.getmembers(module, inspect.isfunction):
            if func.__module__ == module.__name__:
                out |= {
                    line
                    for line in _statements(inspect.getsource(func))
                    if len(line) >= MIN_CODE and not _BOILERPLATE.match(line)
                }
    return out


def hidden_markers():
    """Text only a hidden test carries: its code, its file name, its random inputs."""
    out = set()
    for name in ASSIGNMENTS:
        out.add(f"hidden/{name}.json")
        for _question, cells in render_tests(name).items():
            for cell in cells:
                if cell.startswith("# HIDDEN"):
                    out.add(cell.splitlines()[1].split("(")[0])  # def test_<q>_<group>
        for cases in all_cases(name).values():
            for case in cases:
                if case["hidden"] and case["group"] == "random":
                    out.add(repr(_first_float(case["args"])))
    return {m for m in out if m != "None"}


def _first_float(data):
    if isinstance(data, float) and len(repr(data)) > 12:
        return data
    if isinstance(data, dict):
        data = list(data.values())
    if isinstance(data, list):
        for item in data:
            found = _first_float(item)
            if found is not None:
                return found
    return None


def _number_forms(values):
    """A list of numbers as a student would type it: ``[0.0974, -0.131]`` to 3 and 4 significant
    digits, whole numbers as ints (``[1, 1, 2]``), with and without the brackets' spaces."""
    out = set()
    for digits in (3, 4):
        items = [f"{v:.{digits}g}" if not float(v).is_integer() else str(int(v)) for v in values]
        out |= {"[" + ", ".join(items) + "]", "[" + ",".join(items) + "]"}
    return out


def value_answer_forms():
    """Every hidden answer of a value question that a file could give away, in the forms a student
    writes it: a set of two or more letters, a list of two or more numbers, a matrix. (A single
    number or letter, 7 or "C", is too common a text to search for; its question's prompt shows
    the data, never the answer.)"""
    from kinlab.checks import decode

    out = set()
    for name in ASSIGNMENTS:
        for cases in all_cases(name).values():
            for case in cases:
                if case.get("kind") != "value" or not case["hidden"]:
                    continue
                want = decode(case["expect"])
                if isinstance(want, list) and len(want) >= 2:
                    out |= {"{" + ", ".join(f"{q}{w}{q}" for w in want) + "}" for q in "'\""}
                elif hasattr(want, "ndim") and want.ndim == 1 and want.size >= 2:
                    out |= _number_forms(want)
                elif hasattr(want, "ndim") and want.ndim == 2:
                    rows = [sorted(_number_forms(row), key=len) for row in np.round(want, 6) + 0.0]
                    out |= {
                        "[" + ", ".join(r[0] for r in rows) + "]",  # [[0,-1,0], ...]
                        "[" + ", ".join(r[1] for r in rows) + "]",
                    }  # [[0, -1, 0], ...]
    return out


def _texts(path):
    """(label, text) of a file, of each member of a zip, HTML with its tags stripped."""
    if path.suffix == ".zip":
        with zipfile.ZipFile(path) as zf:
            for member in zf.namelist():
                text = zf.read(member).decode("utf-8", "ignore")
                if member.endswith(".ipynb"):  # as a notebook: JSON escapes quotes and newlines
                    text = "\n".join(c.source for c in nbformat.reads(text, as_version=4).cells)
                yield f"{path}!{member}", text
        return
    if path.suffix in (
        ".png",
        ".jpg",
        ".svg",
        ".woff",
        ".woff2",
        ".ttf",
        ".eot",
        ".ico",
        ".gif",
        ".pyc",
    ):
        return
    text = path.read_text("utf-8", "ignore")
    if path.suffix == ".ipynb":  # JSON escapes quotes and backslashes
        text = "\n".join(c.source for c in nbformat.reads(text, as_version=4).cells)
    elif path.suffix == ".html":
        text = html.unescape(re.sub(r"<[^>]+>", "", text))
    yield str(path), text


def public_files(build, include_site):
    files = [p for p in (build / "student").rglob("*") if p.is_file()]
    for name in ASSIGNMENTS:
        files += list(view_paths(name))
    if include_site:
        files += [p for p in (build / "html").rglob("*") if p.is_file()]
    return files


@pytest.fixture(scope="module")
def public(build_dir, site_built):
    refresh(build_dir)
    return public_files(build_dir, include_site=True)


def _leaks(files, needles, squash=False):
    """Where a needle is found in a file; with ``squash``, whitespace left out on both sides."""
    found = []
    for path in files:
        for label, text in _texts(path):
            if squash:
                text = re.sub(r"\s+", "", text)
            found += [
                f"{label}: {n!r}"
                for n in needles
                if (re.sub(r"\s+", "", n) if squash else n) in text
            ]
    return found


def test_secrets_are_nontrivial():
    """The needles exist (a leak test over an empty set would pass on anything)."""
    assert len(solution_block_lines()) > 50
    assert len(reference_body_lines()) > 100
    assert len(hidden_markers()) > 50


def test_the_detector_finds_a_planted_leak_in_a_notebook_a_zip_and_highlighted_html(tmp_path):
    line = sorted(solution_block_lines())[0]
    secret = sorted(hidden_markers())[0]
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("x = 1\n    " + line)])
    nbformat.write(nb, tmp_path / "leaky.ipynb")
    with zipfile.ZipFile(tmp_path / "leaky.zip", "w") as zf:
        zf.writestr("a/b.py", f"print({secret})")
    tokens = "".join(f'<span class="n">{html.escape(ch)}</span>' for ch in line)
    (tmp_path / "leaky.html").write_text(f"<pre>{tokens}</pre>")
    found = _leaks(sorted(tmp_path.iterdir()), {line, secret})
    assert len(found) == 3, found


def test_no_hidden_value_answer_in_public_outputs(public, tmp_path):
    """No student file, exercise view or page of the site holds the answer of a value question
    that the hidden tests check, as a student would write it (the detector finds one planted)."""
    forms = value_answer_forms()
    assert len(forms) > 20 and "[1, 1, 2, 3, 6]" in forms, sorted(forms)[:5]
    (tmp_path / "planted.html").write_text("<p>mobility = [1, 1, 2, 3, 6]</p>")
    assert _leaks([tmp_path / "planted.html"], forms)
    assert not _leaks(public, forms)


def test_no_solution_line_in_public_outputs(public):
    assert not _leaks(public, solution_block_lines())


def test_no_reference_body_line_in_public_outputs(public):
    assert not _leaks(public, reference_body_lines(), squash=True)


def test_no_hidden_test_in_public_outputs(public):
    assert not _leaks(public, hidden_markers())


def test_the_site_shows_the_exercises_and_offers_the_download(public, site_built):
    assert {p.name for p in public if p.suffix == ".html"}
    for a in ASSIGNMENTS.values():
        page = site_built.html / "book" / a.chapter / "exercise.html"
        text = page.read_text()
        assert f"{a.name}-student.zip" in text and "grader.check" in text
        assert list((site_built.html / "_downloads").rglob(f"{a.name}-student.zip"))


def test_student_notebook_metadata_holds_nothing_private(public):
    allowed_cell_keys = {"tags", "deletable", "editable", "otter"}
    for path in public:
        if path.suffix != ".ipynb":
            continue
        nb = nbformat.read(path, as_version=4)
        assert set(nb.metadata) <= {"kernelspec", "language_info", "otter", "mystnb"}, path
        assert "widgets" not in nb.metadata
        assert set(nb.metadata.get("otter", {})) <= {"assignment_name"}, path
        for cell in nb.cells:
            assert set(cell.metadata) <= allowed_cell_keys, (path, dict(cell.metadata))
            assert not cell.get("outputs")
        assert json.dumps(nb.metadata).find("hidden") < 0


def test_a_reference_statement_is_found_however_it_is_split(tmp_path):
    """A statement of a reference body, pasted with other line breaks and spaces, is found."""
    line = max((s for s in reference_body_lines() if ", " in s), key=len)
    cell = nbformat.v4.new_code_cell("x = 1\n" + line.replace(", ", ",\n    ") + "\n")
    nbformat.write(nbformat.v4.new_notebook(cells=[cell]), tmp_path / "x.ipynb")
    assert _leaks([tmp_path / "x.ipynb"], [line], squash=True)
    assert not _leaks([tmp_path / "x.ipynb"], [line])  # the plain match would miss it
