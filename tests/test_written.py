"""Written answers for hand grading, and hand scores merged into the gradebook."""

import csv
import html
import json
import re
import shlex
from pathlib import Path

import pytest

from grader.exercises import samples
from grader.grade import written
from grader.grade.submissions import PLACEHOLDER, written_answers


def _with_answer(name, text):
    nb = json.loads((samples.FOLDER / name / "correct.ipynb").read_text())
    for cell in nb["cells"]:
        if cell["cell_type"] == "markdown" and PLACEHOLDER in "".join(cell["source"]):
            cell["source"] = text
    return nb


@pytest.mark.parametrize("name", ["odometry"])  # the assignments with a written question
def test_answers_are_found_under_their_question(name):
    questions = list(written.points(name))
    blank = json.loads((samples.FOLDER / name / "blank.ipynb").read_text())
    assert written_answers(blank, questions) == {questions[0]: ""}
    nb = _with_answer(name, "Two, *because* the tip moves in a plane.")
    assert written_answers(nb, questions) == {
        questions[0]: "Two, *because* the tip moves in a plane."
    }
    with pytest.raises(ValueError, match="1 written question"):
        written_answers(nb, questions + ["another"])


def _rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_collect_escapes_answers_and_keeps_scores_already_entered(tmp_path):
    subs = tmp_path / "subs"
    subs.mkdir()
    (subs / "ann.ipynb").write_text(
        json.dumps(_with_answer("odometry", "<script>alert(1)</script>"))
    )
    (subs / "bob.ipynb").write_text("{not json")
    out = tmp_path / "grades"
    page = written.collect(
        "odometry",
        _read("odometry", {"ann.ipynb": subs / "ann.ipynb", "bob.ipynb": subs / "bob.ipynb"}),
        out,
    ).read_text()
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in page and "<script>" not in page
    assert "bob.ipynb" in page and "could not be read" in page
    assert _rows(out / written.SCORES) == [
        {"submission": "ann.ipynb", "nonholonomic": ""},
        {"submission": "bob.ipynb", "nonholonomic": ""},
    ]
    (out / written.SCORES).write_text("submission,nonholonomic\nann.ipynb,2\nbob.ipynb,0.5\n")
    (subs / "cat.ipynb").write_text(json.dumps(_with_answer("odometry", "seven")))
    written.collect(
        "odometry",
        _read("odometry", {n: subs / n for n in ("ann.ipynb", "bob.ipynb", "cat.ipynb")}),
        out,
    )
    assert [r["nonholonomic"] for r in _rows(out / written.SCORES)] == ["2", "0.5", ""]
    assert (
        written.collect("rotations", _read("rotations", {"x.ipynb": subs / "ann.ipynb"}), out / "r")
        is None
    )


GRADEBOOK = (
    "submission,fk_2r,ik_2r,total,possible,status,detail\n"
    "ann.ipynb,14,14,28,28,ok,\n"
    'bob.ipynb,14,0,14,28,ok,"ik_2r: raised, then more"\n'
)


def test_merge_adds_the_columns_and_totals_and_merging_again_replaces_them(tmp_path):
    book, hand = tmp_path / "gradebook.csv", tmp_path / "hand.csv"
    book.write_text(GRADEBOOK)
    hand.write_text("submission,dof\nann.ipynb,1.5\nbob.ipynb,\n")
    assert written.merge(book, hand, {"dof": 2}) == [("bob.ipynb", "dof")]
    rows = _rows(book)
    assert list(rows[0]) == [
        "submission",
        "fk_2r",
        "ik_2r",
        "dof",
        "total",
        "possible",
        "status",
        "detail",
    ]
    assert [(r["dof"], r["total"], r["possible"]) for r in rows] == [
        ("1.5", "29.5", "30"),
        ("", "14", "30"),
    ]
    assert rows[1]["detail"] == "ik_2r: raised, then more"
    hand.write_text("submission,dof\nann.ipynb,2\nbob.ipynb,1\n")
    assert written.merge(book, hand, {"dof": 2}) == []
    assert [(r["dof"], r["total"], r["possible"]) for r in _rows(book)] == [
        ("2", "30", "30"),
        ("1", "15", "30"),
    ]


@pytest.mark.parametrize(
    "hand, message",
    [
        ("submission,dof\nann.ipynb,3\n", "outside 0..2"),
        ("submission,dof\nann.ipynb,nan\n", "not a number in plain decimals"),
        ("submission,dof\nann.ipynb,two\n", "not a number"),
        ("submission,dof\nzed.ipynb,1\n", "not in the gradebook: zed.ipynb"),
    ],
)
def test_merge_refuses_bad_scores_and_changes_nothing(tmp_path, hand, message):
    book, path = tmp_path / "gradebook.csv", tmp_path / "hand.csv"
    book.write_text(GRADEBOOK)
    path.write_text(hand)
    with pytest.raises(ValueError, match=message):
        written.merge(book, path, {"dof": 2})
    assert book.read_text() == GRADEBOOK


@pytest.mark.slow
def test_the_batch_grader_gathers_the_written_answers_next_to_its_gradebook(tmp_path):
    from grader import grade as batch

    subs = tmp_path / "subs"
    subs.mkdir()
    (subs / "ann.ipynb").write_text(json.dumps(_with_answer("odometry", "No: the path matters.")))
    run = batch.grade("odometry", [subs], tmp_path / "grades", jobs=1, progress=False)
    assert "No: the path matters." in (run.out / written.HTML).read_text()
    (run.out / written.SCORES).write_text("submission,nonholonomic\nann.ipynb,2\n")
    assert (
        written.merge(
            run.out / "gradebook.csv", run.out / written.SCORES, written.points("odometry")
        )
        == []
    )
    [row] = _rows(run.out / "gradebook.csv")
    assert row["nonholonomic"] == "2" and float(row["total"]) == float(row["possible"])


def test_written_answers_are_read_with_the_graders_refusals(tmp_path):
    """A zip with too many entries, a link to another notebook and a notebook of another
    assignment are refused with their reason, as the batch grader refuses them; the honest
    notebook beside them still gives its answers."""
    import zipfile

    name = "odometry"
    questions = written.points(name)
    honest = tmp_path / "honest.ipynb"
    honest.write_text((samples.FOLDER / name / "correct.ipynb").read_text())
    many = tmp_path / "many.zip"
    with zipfile.ZipFile(many, "w") as zf:
        for k in range(1500):
            zf.writestr(f"f{k}.txt", "")
    link = tmp_path / "link.ipynb"
    link.symlink_to(honest)
    other = tmp_path / "other.ipynb"
    other.write_text((samples.FOLDER / "arm2r" / "correct.ipynb").read_text())
    assert set(written.read_answers(honest, name, questions)) == set(questions)
    for path, reason in (
        (many, "more than 1000 entries"),
        (link, "symbolic link"),
        (other, "assignment 'arm2r'"),
    ):
        said = written.read_answers(path, name, questions)
        assert said.startswith("(the written answers could not be read: ") and reason in said


# --------------------------------------------------------------------------- as Excel saves it

BOOK = (
    "submission,fk_2r,total,possible,status,detail\n"
    "ann.ipynb,12,12,12,ok,\n"
    "bob.ipynb,10,10,12,ok,\n"
    "cat.ipynb,0,0,12,ok,\n"
)


def _read(name, files):
    """The written answers of ``files`` (``{row name: path}``), as the batch grader reads them."""
    return {n: written.read_answers(path, name, written.points(name)) for n, path in files.items()}


def _subs(tmp_path, names=("ann.ipynb", "bob.ipynb", "cat.ipynb")):
    folder = tmp_path / "subs"
    folder.mkdir(exist_ok=True)
    for n in names:
        (folder / n).write_text(json.dumps(_with_answer("odometry", f"answer of {n}")))
    return {n: folder / n for n in names}


def _book(path):
    return {r["submission"]: (r["nonholonomic"], r["total"], r["possible"]) for r in _rows(path)}


def test_a_german_excel_file_merges_and_collect_keeps_its_names_and_format(tmp_path):
    """BOM, CRLF, ``;`` and decimal commas (Excel in German or French): merged as 1.5, and the
    next ``grade`` run adds a row in the same format, every name still with its score."""
    out = tmp_path / "grades"
    subs = _subs(tmp_path)
    written.collect(
        "odometry", _read("odometry", {n: subs[n] for n in ("ann.ipynb", "bob.ipynb")}), out
    )
    (out / "gradebook.csv").write_text(BOOK)
    excel = "\ufeffsubmission;nonholonomic\r\nann.ipynb;1,5\r\nbob.ipynb;2\r\n".encode()
    (out / written.SCORES).write_bytes(excel)
    assert written.merge(
        out / "gradebook.csv", out / written.SCORES, written.points("odometry")
    ) == [("cat.ipynb", "nonholonomic")]
    assert _book(out / "gradebook.csv") == {
        "ann.ipynb": ("1.5", "13.5", "14"),
        "bob.ipynb": ("2", "12", "14"),
        "cat.ipynb": ("", "0", "14"),
    }
    written.collect(
        "odometry", _read("odometry", {n: subs[n] for n in ("ann.ipynb", "bob.ipynb")}), out
    )
    assert (out / written.SCORES).read_bytes() == excel  # nothing new: not touched
    written.collect("odometry", _read("odometry", subs), out)
    assert (out / written.SCORES).read_bytes() == excel + b"cat.ipynb;\r\n"
    (out / written.SCORES).write_bytes(excel + b"cat.ipynb;0,25\r\n")
    assert (
        written.merge(out / "gradebook.csv", out / written.SCORES, written.points("odometry")) == []
    )
    assert _book(out / "gradebook.csv")["cat.ipynb"] == ("0.25", "0.25", "14")


@pytest.mark.parametrize(
    "data",
    [
        "\ufeffsubmission,nonholonomic\nann.ipynb,1.5\n".encode(),  # a BOM ("CSV UTF-8")
        b"submission,nonholonomic\r\nann.ipynb,1.5\r\n",  # CRLF
        b"submission;nonholonomic\nann.ipynb;1,5\n",  # ; with a decimal comma
        b"submission;nonholonomic\nann.ipynb;1.5\n",  # ; with a decimal point
        b'"submission","nonholonomic"\r\n"ann.ipynb","1.5"\r\n',  # every cell quoted
        b"submission;nonholonomic;;\r\nann.ipynb;1,5;;\r\n;;;\r\n",  # empty cells Excel kept
        "\ufeffsubmission\tnonholonomic\r\nann.ipynb\t1,5\r\n".encode("utf-16-le"),  # Unicode text
    ],
)
def test_hand_scores_are_read_as_spreadsheets_save_them(tmp_path, data):
    (tmp_path / "gradebook.csv").write_text(BOOK)
    (tmp_path / written.SCORES).write_bytes(data)
    written.merge(tmp_path / "gradebook.csv", tmp_path / written.SCORES, {"nonholonomic": 2})
    assert _book(tmp_path / "gradebook.csv")["ann.ipynb"] == ("1.5", "13.5", "14")
    written.collect("odometry", _read("odometry", _subs(tmp_path, ["bob.ipynb"])), tmp_path)
    table = written.read_scores(tmp_path / written.SCORES)
    assert [row for _, row in table.rows][0]["submission"] == "ann.ipynb"
    assert [row["submission"] for _, row in table.rows] == ["ann.ipynb", "bob.ipynb"]
    written.merge(tmp_path / "gradebook.csv", tmp_path / written.SCORES, {"nonholonomic": 2})
    assert _book(tmp_path / "gradebook.csv")["ann.ipynb"] == ("1.5", "13.5", "14")


@pytest.mark.parametrize(
    "data, message",
    [
        (
            b"submission,nonholonomic\nb\xf6b.ipynb,1\n",
            r"line 2: not UTF-8 \(byte 0xf6\)",
        ),  # cp1252
        ("\ufeffsubmission\tx\n\ud800".encode("utf-16-le", "surrogatepass"), "line 2: not UTF-16"),
        (b"name,nonholonomic\nann.ipynb,1\n", "line 1: the header must start with 'submission'"),
        (b"submission|nonholonomic\nann.ipynb|1\n", "line 1: the header must start"),
        (b'submission,nonholonomic\nann.ipynb,1\nbob.ipynb,"2"x\n', "line 3: "),
        (b"submission,nonholonomic\nann.ipynb,1,2\n", "line 2: more cells than the header"),
        (b"submission,nonholonomic,nonholonomic\nann.ipynb,1,2\n", "line 1: column.* twice"),
        (b"submission,nonholonomic\n,1\n", "line 2: scores without a submission name"),
        (
            b"submission,nonholonomic\r\nann.ipynb,1\r\nbob.ipynb,\r\nann.ipynb,2\r\n",
            "ann.ipynb is on line 2 and on line 4",
        ),
        (
            b'submission,nonholonomic\n"ann\n.ipynb",1\nbob.ipynb,1\n"ann\n.ipynb",2\n',
            r"ann\\n.ipynb is on line 2 and on line 5",
        ),
    ],
)
def test_an_unreadable_hand_scores_file_is_refused_and_never_rewritten(tmp_path, data, message):
    """merge and collect both refuse it naming the file and the line; the gradebook and the
    file stay as they are (collect still writes the page)."""
    (tmp_path / "gradebook.csv").write_text(BOOK)
    (tmp_path / written.SCORES).write_bytes(data)
    with pytest.raises(ValueError, match=f"{written.SCORES}.*{message}"):
        written.merge(tmp_path / "gradebook.csv", tmp_path / written.SCORES, {"nonholonomic": 2})
    assert (tmp_path / "gradebook.csv").read_text() == BOOK
    with pytest.raises(ValueError, match=f"{written.SCORES}.*{message}"):
        written.collect("odometry", _read("odometry", _subs(tmp_path)), tmp_path)
    assert (tmp_path / written.SCORES).read_bytes() == data
    assert "answer of cat.ipynb" in (tmp_path / written.HTML).read_text()


def test_a_hand_scores_file_that_cannot_be_opened_is_left_alone(tmp_path):
    (tmp_path / written.SCORES).mkdir()
    with pytest.raises(ValueError, match=f"{written.SCORES}: cannot be read"):
        written.collect("odometry", _read("odometry", _subs(tmp_path)), tmp_path)
    assert (tmp_path / written.SCORES).is_dir()


# --------------------------------------------------------------------------- scores as typed


def test_scores_are_kept_as_typed_and_totals_are_exact(tmp_path):
    book, hand = tmp_path / "gradebook.csv", tmp_path / written.SCORES
    book.write_text(
        "submission,fk_2r,total,possible,status,detail\n"
        "ann.ipynb,0.1,0.1,1,ok,\nbob.ipynb,0,0,1,ok,\n"
    )
    hand.write_text("submission,dof\nann.ipynb,0.2\nbob.ipynb,1.23456789\n")
    assert written.merge(book, hand, {"dof": 2}) == []
    assert [(r["dof"], r["total"], r["possible"]) for r in _rows(book)] == [
        ("0.2", "0.3", "3"),
        ("1.23456789", "1.23456789", "3"),
    ]
    hand.write_text("submission,dof\nann.ipynb,0.7\nbob.ipynb,2.0\n")  # merged again
    written.merge(book, hand, {"dof": 2})
    assert [(r["dof"], r["total"], r["possible"]) for r in _rows(book)] == [
        ("0.7", "0.8", "3"),
        ("2.0", "2", "3"),
    ]


@pytest.mark.parametrize(
    "text, why",
    [
        ("-0", "not a number in plain decimals"),
        ("-1", "not a number in plain decimals"),
        ("+1", "not a number in plain decimals"),
        ("1_5e-1", "not a number in plain decimals"),
        ("1e0", "not a number in plain decimals"),
        ("\uff11", "not a number in plain decimals"),
        ("nan", "not a number in plain decimals"),
        ("inf", "not a number in plain decimals"),
        ("Infinity", "not a number in plain decimals"),
        ("0x1", "not a number in plain decimals"),
        ('"1,5"', "not a number in plain decimals"),  # a decimal comma in a , file: ambiguous
        ("1.", "not a number in plain decimals"),
        ("1.2.3", "not a number in plain decimals"),
        ("2.01", r"outside 0\.\.2"),
        ("3", r"outside 0\.\.2"),
    ],
)
def test_a_score_that_is_not_a_plain_decimal_in_range_is_refused(tmp_path, text, why):
    book, hand = tmp_path / "gradebook.csv", tmp_path / written.SCORES
    book.write_text(BOOK)
    hand.write_text(f"submission,dof\nann.ipynb,1\nbob.ipynb,{text}\n", encoding="utf-8")
    with pytest.raises(ValueError) as err:
        written.merge(book, hand, {"dof": 2})
    shown = text.strip('"')
    assert f"{hand}, line 3: submission bob.ipynb, question dof: '{shown}' " in str(err.value)
    assert re.search(why, str(err.value))
    assert book.read_text() == BOOK


def test_an_unknown_name_is_refused_with_its_line_and_shown_safely(tmp_path):
    book, hand = tmp_path / "gradebook.csv", tmp_path / written.SCORES
    book.write_text(BOOK)
    hand.write_text("submission,dof\nann.ipynb,1\nz\x1b]0;owned\x07\u202e.ipynb,1\n")
    with pytest.raises(ValueError) as err:
        written.merge(book, hand, {"dof": 2})
    message = str(err.value)
    assert "not in the gradebook: z\\x1b]0;owned\\x07\\u202e.ipynb (line 3)" in message
    assert not any(c in message for c in "\x1b\x07\u202e")
    assert book.read_text() == BOOK


# --------------------------------------------------------------------------- written.html


def test_the_page_shows_every_character_of_answers_and_names(tmp_path):
    answer = "bell\x07 esc\x1b[2J csi\x9b31m del\x7f \u202egnp.exe \u2066iso\u2069 zw\u200bj"
    subs = tmp_path / "subs"
    subs.mkdir()
    (subs / "ann.ipynb").write_text(json.dumps(_with_answer("odometry", answer)))
    page = written.collect(
        "odometry",
        _read("odometry", {"a\x1b[31mnn\u202e.ipynb": subs / "ann.ipynb"}),
        tmp_path / "out",
    ).read_text(encoding="utf-8")
    for raw, shown in [
        ("\x07", "\\x07"),
        ("\x1b", "\\x1b[2J"),
        ("\x9b", "\\x9b31m"),
        ("\x7f", "\\x7f"),
        ("\u202e", "\\u202egnp.exe"),
        ("\u2066", "\\u2066"),
        ("\u2069", "\\u2069"),
        ("\u200b", "\\u200bj"),
    ]:
        assert raw not in page and shown in page
    assert "a\\x1b[31mnn\\u202e.ipynb" in page


def test_the_page_gives_the_hand_scores_command_that_runs_as_written(tmp_path, monkeypatch):
    """The command names the assignment and the folder (absolute, quoted for the shell); run
    from the project as written, it merges the scores."""
    import subprocess
    import sys

    root = Path(written.__file__).resolve().parents[1]
    out = tmp_path / "my grades, 'odometry'"
    monkeypatch.chdir(tmp_path)  # a relative out folder is given as an absolute one
    page = written.collect(
        "odometry", _read("odometry", _subs(tmp_path, ["ann.ipynb"])), out.relative_to(tmp_path)
    ).read_text()
    [code] = re.findall(r"<code class='command'>(.*?)</code>", page)
    argv = shlex.split(html.unescape(code))
    assert argv[:5] == ["python", "-m", "grader", "hand-scores", "odometry"]
    assert argv[5:] == [str(out.resolve())]
    (out / "gradebook.csv").write_text(BOOK)
    (out / written.SCORES).write_text("submission,nonholonomic\nann.ipynb,2\n")
    done = subprocess.run(
        [sys.executable, *argv[1:]], cwd=root, capture_output=True, text=True, timeout=120
    )
    assert done.returncode == 0, done.stderr
    assert _book(out / "gradebook.csv")["ann.ipynb"] == ("2", "14", "14")


def test_a_gradebook_saved_again_by_a_spreadsheet_still_merges(tmp_path):
    """The gradebook opened in Excel (German) and saved as CSV: a BOM, ``;``, decimal commas and
    CRLF. The merge reads it as it reads hand scores and writes it back in the grader's format."""
    book, hand = tmp_path / "gradebook.csv", tmp_path / written.SCORES
    rows = [line.split(",") for line in BOOK.replace("10,10", "10.5,10.5").splitlines()]
    excel = "".join(
        ";".join(c.replace(".", ",") if re.fullmatch(r"[\d.]+", c) else c for c in row) + "\r\n"
        for row in rows
    )
    assert "10,5;10,5" in excel
    book.write_bytes(("\ufeff" + excel).encode("utf-8"))
    hand.write_text("submission,dof\nann.ipynb,1.5\nbob.ipynb,0.5\n")
    assert written.merge(book, hand, {"dof": 2}) == [("cat.ipynb", "dof")]
    merged = {r["submission"]: (r["dof"], r["total"], r["possible"]) for r in _rows(book)}
    plain = tmp_path / "plain.csv"
    plain.write_text(BOOK.replace("10,10", "10.5,10.5"))
    written.merge(plain, hand, {"dof": 2})
    assert merged == {r["submission"]: (r["dof"], r["total"], r["possible"]) for r in _rows(plain)}
    assert book.read_bytes() == plain.read_bytes()
