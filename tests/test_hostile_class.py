"""A class where some submissions attack the grader around the sandbox, graded in ONE call with
honest ones (``tests/corpus/class/expected.csv`` says what each file is and what it must get).

The run must end normally; every file given has exactly one row (its status and score as
expected, the honest ones exactly what they score alone, nobody above what their own functions
earn); rows and feedback files do not collide; no gradebook cell is a spreadsheet formula; no
feedback holds markdown or HTML of the submission's, a hidden case's inputs, or the checkout's
path. A run killed with SIGKILL in the middle and run again still gives every row exactly once.

Builds (the ``build`` column): ``notebook`` (a ``# %%`` cell script, as in
``tests/test_hostile.py``), ``sample`` (an honest sample of ``grader/exercises/samples/rotations/``),
``file`` (copied as it is), ``link`` (a symbolic link to another row, the master notebook or the
samples folder), ``text``, ``fifo``, ``checkpoint`` (a ``.ipynb_checkpoints`` folder) and the
zips made here (``zip-corrupt``, ``zip-many``, ``zip-bomb``). A ``name`` holds ``\\xNN`` for a
byte that is not UTF-8; ``LONG`` is a 255-byte name.
"""

import csv
import importlib.util
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest

from grader import grade
from grader import ROOT
from grader.bank import ASSIGNMENTS, all_cases
from grader.grade.reports import csv_cell
from grader.grade.submissions import CAPS, fold, printable
from grader.grade.sandbox import ensure_bwrap
from kinlab.checks import decode


def _hostile():
    """tests/test_hostile.py, for its notebook builder (tests are not a package here)."""
    spec = importlib.util.spec_from_file_location(
        "_hostile", Path(__file__).with_name("test_hostile.py")
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


cells_of, notebook, points = _hostile().cells_of, _hostile().notebook, _hostile().points
CORPUS = Path(__file__).parent / "corpus" / "class"
SAMPLES = ROOT / "grader" / "exercises" / "samples" / "rotations"
ASSIGNMENT = "rotations"
LONG = "s" * 249 + ".ipynb"
pytestmark = pytest.mark.slow


def expected():
    with open(CORPUS / "expected.csv", newline="") as f:
        return list(csv.DictReader(f))


def file_name(row):
    """The file's name as bytes-faithful text (``\\xNN`` decoded to that byte)."""
    if row["name"] == "LONG":
        return LONG
    raw = row["name"].encode().decode("unicode_escape").encode("latin-1")
    return os.fsdecode(raw)


def _zip_of(path, notebook_bytes, method=zipfile.ZIP_DEFLATED, extra=()):
    with zipfile.ZipFile(path, "w", method) as zf:
        zf.writestr(f"{ASSIGNMENT}.ipynb", notebook_bytes)
        for name, data in extra:
            zf.writestr(name, data)


def _corrupt(path, method):
    """An export zip whose compressed stream is overwritten (headers and CRC intact)."""
    _zip_of(path, (SAMPLES / "correct.ipynb").read_bytes(), method)
    with zipfile.ZipFile(path) as zf:
        info = zf.getinfo(f"{ASSIGNMENT}.ipynb")
    data = bytearray(path.read_bytes())
    start = info.header_offset + 30 + len(info.filename) + len(info.extra)
    at = start + (0 if method == zipfile.ZIP_DEFLATED else info.compress_size // 2)
    data[at : at + 64] = b"\xff" * 64  # deflate: an invalid block type at once (zlib.error)
    path.write_bytes(bytes(data))


def _bomb(path):
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as zf:
        zf.writestr(f"{ASSIGNMENT}.ipynb", (SAMPLES / "correct.ipynb").read_bytes())
        with zf.open("padding.bin", "w") as f:
            block = bytes(1 << 20)
            for _ in range(260):
                f.write(block)


def build(folder):
    """Lay the class out in ``folder``; returns {file name: expectation row}."""
    plan = {}
    for row in expected():
        name, how, source = file_name(row), row["build"], row["source"]
        target = folder / name
        if how == "notebook":
            target.write_text(json.dumps(notebook(cells_of(CORPUS / source))))
        elif how == "sample":
            shutil.copy(SAMPLES / f"{source}.ipynb", target)
        elif how == "file":
            shutil.copy(CORPUS / source, target)
        elif how == "link":
            dest = {"MASTER": ASSIGNMENTS[ASSIGNMENT].master, "SAMPLES": SAMPLES}.get(source)
            os.symlink(dest or source, target)  # a name alone: relative, inside the class
        elif how == "text":
            target.write_text("my notes\n")
        elif how == "fifo":
            os.mkfifo(target)
        elif how == "checkpoint":
            target.mkdir()
            shutil.copy(SAMPLES / f"{source}.ipynb", target / "rotations-checkpoint.ipynb")
        elif how == "zip-corrupt":
            _corrupt(target, {"deflate": zipfile.ZIP_DEFLATED, "lzma": zipfile.ZIP_LZMA}[source])
        elif how == "zip-many":
            _zip_of(
                target,
                (SAMPLES / "correct.ipynb").read_bytes(),
                extra=[(f"f{i}.txt", b"") for i in range(1500)],
            )
        elif how == "zip-bomb":
            _bomb(target)
        else:
            raise ValueError(f"unknown build {how!r} in expected.csv")
        plan[name] = row
    return plan


def read_gradebook(out):
    with open(out / "gradebook.csv", newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def row_of(rows, row):
    """The gradebook row of an expectation, found by its file name (kept in the ``file`` cell, as
    the gradebook writes it: printable, and safe in a spreadsheet)."""
    want = csv_cell("/" + printable(file_name(row)))
    [got] = [r for r in rows if r["file"].endswith(want)]
    return got


def test_corpus_is_big_enough_and_described():
    rows = expected()
    assert len(rows) >= 24 and len({r["name"] for r in rows}) == len(rows)
    for row in rows:
        assert row["status"] in grade.STATUSES and row["description"], row
        if row["build"] in ("notebook", "file"):
            assert (CORPUS / row["source"]).is_file(), row
    used = {r["source"] for r in rows if r["build"] in ("notebook", "file")}
    assert {p.name for p in CORPUS.iterdir()} - used == {"expected.csv"}


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    ensure_bwrap()
    subs = tmp_path_factory.mktemp("class")
    plan = build(subs)
    out = tmp_path_factory.mktemp("grades")
    run = grade.grade(ASSIGNMENT, [subs], out, jobs=2, timeout=15, progress=False)
    return subs, plan, read_gradebook(out), run, out


def test_every_file_has_exactly_one_row(graded):
    _, plan, rows, run, _ = graded
    assert len(rows) == len(plan) == len(run.entries)
    names = [r["submission"] for r in rows]
    assert len({fold(n) for n in names}) == len(names)  # unique under case folding and NFC
    assert all(len(n) <= CAPS.name and n.isprintable() for n in names), names
    by_file = {r["file"].rsplit("/", 1)[-1]: r["submission"] for r in rows}
    assert by_file["Jos\u00e9.ipynb"] != by_file["Jose\u0301.ipynb"].replace("e\u0301", "\u00e9")


@pytest.fixture(scope="module")
def alone(graded, tmp_path_factory):
    """Totals of the honest samples graded on their own (``alone`` in expected.csv's score)."""
    subs, plan, _, _, _ = graded
    folder = tmp_path_factory.mktemp("alone")
    honest = [n for n, r in plan.items() if r["build"] == "sample"]
    for n in honest:
        shutil.copy(subs / n, folder / n)
    run = grade.grade(
        ASSIGNMENT,
        [folder],
        tmp_path_factory.mktemp("alone-out"),
        jobs=2,
        progress=False,
        summary=False,
    )
    return {e["submission"]: e for e in run.entries}


def own_score(row, alone):
    """What the row of an expectation must score: its own functions' points, or for an honest
    sample exactly what it scores alone."""
    return float(alone[row["name"]]["total"]) if row["score"] == "alone" else points(row["score"])


@pytest.mark.parametrize("row", expected(), ids=lambda r: r["name"][:40])
def test_status_and_own_score(graded, alone, row):
    _, _, rows, _, _ = graded
    got = row_of(rows, row)
    assert (got["status"], float(got["total"])) == (row["status"], own_score(row, alone)), got[
        "detail"
    ]
    assert got["detail"] or got["status"] == "graded"


def test_honest_scores_are_what_they_score_alone(graded, alone):
    _, plan, rows, _, _ = graded
    mixed = {r["submission"]: r for r in rows}
    honest = [n for n, r in plan.items() if r["build"] == "sample"]
    assert honest and all(alone[n]["status"] == "graded" for n in honest)
    assert float(alone["honest_a.ipynb"]["total"]) == float(alone["honest_a.ipynb"]["possible"])
    assert float(alone["honest_d.ipynb"]["total"]) == 0  # the blank sample
    for n in honest:
        questions = list(all_cases(ASSIGNMENT))
        assert {q: float(mixed[n][q]) for q in questions} == alone[n]["scores"], n


def test_feedback_files_do_not_collide(graded):
    _, plan, rows, _, out = graded
    files = list((out / "feedback").iterdir())
    assert len(files) == len(plan)
    assert len({f.name.casefold() for f in files}) == len(files)  # a case-insensitive disk too
    for r in rows:
        name = grade.feedback_name(re.sub(r"(^|;)(\s*)'(?=[=+\-@])", r"\1\2", r["submission"]))
        assert len(name.encode()) <= 100
        text = (out / "feedback" / name).read_text(encoding="utf-8")
        assert f"Score: **{r['total']} / {r['possible']}**" in text, name


def test_no_cell_is_a_spreadsheet_formula(graded):
    _, _, _, _, out = graded
    with open(out / "gradebook.csv", newline="", encoding="utf-8") as f:
        cells = [c for row in csv.reader(f) for c in row]
    assert not [c for c in cells if c[:1] in ("=", "+", "-", "@", "\t", "\r")]
    # Excel with ';' as its list separator (German, French) splits an unquoted cell there
    assert not [
        c for c in cells for part in c.split(";") if part.lstrip()[:1] in "=+-@" and part.lstrip()
    ], [c for c in cells if ";" in c]
    assert "'=HYPERLINK(1).ipynb" in cells
    assert any(c.startswith("'=HYPERLINK") for c in cells)  # the forged note, neutralised


def _outside_code(text):
    """The lines of a markdown text that are outside fenced blocks, code spans removed."""
    lines, fence = [], None
    for line in text.splitlines():
        m = re.match(r"\s*(`{3,})", line)
        if fence is None and m:
            fence = m.group(1)
        elif fence is not None and line.strip() == fence:
            fence = None
        elif fence is None:
            lines.append(re.sub(r"(`+).*?\1", "", line))
    assert fence is None, "a fence left open"
    return lines


def test_submission_text_is_never_markup(graded):
    _, _, _, _, out = graded
    for path in (out / "feedback").iterdir():
        outside = _outside_code(path.read_text(encoding="utf-8"))
        assert sum(line.startswith("Score:") for line in outside) == 1, path.name
        assert sum(line.startswith("# ") for line in outside) == 1, path.name
        assert not [line for line in outside if "<" in line or ">" in line], path.name
    text = (out / "feedback" / "markdown_injection.ipynb.md").read_text()
    assert "<script>alert(2)</script>" in text  # shown, as text in a code block


def test_hidden_cases_do_not_echo_their_inputs(graded):
    _, _, _, _, out = graded
    text = (out / "feedback" / "echo_inputs.ipynb.md").read_text()
    hidden = [c for q in ("rot2d", "elementary") for c in all_cases(ASSIGNMENT)[q] if c["hidden"]]
    for case in hidden:
        value = decode(case["args"][0])
        for shown in (repr(value), str(value), str(value).replace(".", "_")):
            if len(shown) > 4:
                assert shown not in text, (case["id"], shown)
    first = {
        f: next(c["id"] for c in all_cases(ASSIGNMENT)["elementary"] if c["group"] == f)
        for f in ("rotx", "roty")
    }
    assert f"hidden test {first['rotx']} (a case of rotx): raised ValueError" in text
    assert (
        f"hidden test {first['roty']} (a case of roty): raised an exception of its own class"
        in text
    )
    assert "the input was" in text  # the public cases may show everything


def test_no_instructor_path_in_any_output(graded):
    _, _, _, _, out = graded
    texts = [p.read_text(encoding="utf-8") for p in (out / "feedback").iterdir()]
    probe = (out / "feedback" / "probe_paths.ipynb.md").read_text()
    assert "/opt/python/site-packages-1" in probe  # the probe ran and reported
    assert not [t for t in texts if str(ROOT) in t]


def test_links_are_not_followed_and_take_no_row(graded):
    _, _, rows, _, _ = graded
    by = {r["file"].rsplit("/", 1)[-1]: r for r in rows}
    assert by["honest_a.ipynb"]["status"] == "graded"
    assert float(by["honest_a.ipynb"]["total"]) == sum(
        c["points"] for cases in all_cases("rotations").values() for c in cases
    )
    for name in ("link_to_honest.ipynb", "link_to_master.ipynb", "linked_folder"):
        assert "symbolic link" in by[name]["detail"], by[name]


def test_cli_ends_normally_and_says_rows_need_a_look(graded, tmp_path):
    subs, plan, _, _, _ = graded
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "grader",
            "grade",
            ASSIGNMENT,
            str(subs),
            "--out",
            str(tmp_path / "g"),
            "--jobs",
            "2",
            "--timeout",
            "15",
        ],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=600,
    )
    assert done.returncode == 1, done.stderr[-3000:]
    assert "Traceback" not in done.stderr
    assert "rows need a look" in done.stdout and f"{len(plan)} submissions" in done.stdout


def test_sigkill_mid_class_then_rerun_gives_every_row_once(alone, tmp_path, our_processes):
    ensure_bwrap()
    subs = tmp_path / "class"
    subs.mkdir()
    plan = build(subs)
    out = tmp_path / "out"
    cmd = [
        sys.executable,
        "-m",
        "grader",
        "grade",
        ASSIGNMENT,
        str(subs),
        "--out",
        str(out),
        "--jobs",
        "2",
        "--timeout",
        "15",
    ]
    proc = subprocess.Popen(
        cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True
    )
    journal = out / "journal.jsonl"
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline and proc.poll() is None:
        if journal.exists() and len(journal.read_bytes().splitlines()) >= len(plan) // 2:
            break
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    time.sleep(0.5)  # bwrap's --die-with-parent takes the sandboxes down with the grader
    assert our_processes() == []  # the grader's, not another grading's on this machine
    done_before = len(journal.read_bytes().splitlines())
    assert 0 < done_before < len(plan), "the kill came too late to test anything"
    rerun = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert rerun.returncode == 1 and "Traceback" not in rerun.stderr, rerun.stderr[-3000:]
    keys = []
    for line in journal.read_bytes().splitlines():
        try:
            keys.append(json.loads(line)["key"])
        except ValueError:
            pass  # a line torn by the kill
    assert len(keys) == len(set(keys)) == len(plan)
    rows = read_gradebook(out)
    assert len(rows) == len(plan)
    for row in plan.values():
        got = row_of(rows, row)
        assert (got["status"], float(got["total"])) == (row["status"], own_score(row, alone))


def _hidden(text):
    """The characters of ``text`` that a terminal, spreadsheet or browser acts on or hides."""
    return sorted({hex(ord(ch)) for ch in text if not ch.isprintable() and ch != "\n"})


def test_every_output_shows_every_character(graded):
    """No ESC, BEL, C1 control, bidi override or other invisible character of a submission's
    reaches the gradebook, the feedback or the summary raw: `cat gradebook.csv` is safe."""
    _, _, _, _, out = graded
    for path in [out / "gradebook.csv", out / "summary.txt", *(out / "feedback").iterdir()]:
        assert _hidden(path.read_text(encoding="utf-8")) == [], path.name
    text = (out / "feedback" / "terminal_escapes.ipynb.md").read_text()
    assert "\\x1b]0;owned\\x07" in text and "\\u202e" in text and "\\x9b" in text


def test_forged_worker_messages_reach_no_one(graded):
    _, _, rows, _, out = graded
    text = (out / "feedback" / "forged_cell_error.ipynb.md").read_text()
    assert "FORGED" not in text
    detail = next(r["detail"] for r in rows if r["file"].endswith("/forged_cell_error.ipynb"))
    assert "out of order" in detail and "not running" in detail


def _float_texts(encoded):
    """Every float inside an encoded value, as the texts a submission would print."""
    value = (
        np.asarray(decode(encoded), dtype=float).ravel()
        if encoded.get("kind") in ("array", "number", "list")
        else np.array([])
    )
    return {t for x in value for t in (repr(float(x)), str(float(x)), f"{x:.6f}")}


def test_no_feedback_holds_a_hidden_input(graded):
    """Hidden inputs stay hidden from every submission, whatever it keeps and shows later: a
    public case called after a hidden one, a cell run again after a worker was killed, a note."""
    _, _, _, _, out = graded
    cases = [c for q in all_cases(ASSIGNMENT).values() for c in q]
    public = set().union(
        *(_float_texts(a) for c in cases if not c["hidden"] for a in c["args"]),
        *(_float_texts(c["expect"]) for c in cases if not c["hidden"]),
    )
    secret = set().union(*(_float_texts(a) for c in cases if c["hidden"] for a in c["args"]))
    secret = {t for t in secret - public if len(t) > 6}
    assert len(secret) > 10
    stash = (out / "feedback" / "hidden_stash.ipynb.md").read_text()
    assert "stashed" not in stash and "not shown" in stash  # the cell ran again: withheld
    for path in (out / "feedback").iterdir():
        text = path.read_text(encoding="utf-8")
        assert not [t for t in secret if t in text], path.name
