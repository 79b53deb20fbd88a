"""The question overview (grader.questions) and the README's copy of it."""

from pathlib import Path

from grader.exercises import ASSIGNMENTS, all_cases
from grader.questions import questions, table

README = Path(__file__).resolve().parent.parent / "README.md"
START, END = "<!-- questions table -->\n", "<!-- end of questions table -->"


def test_readme_carries_the_current_table():
    text = README.read_text()
    assert START in text and END in text
    shown = text.split(START, 1)[1].split(END, 1)[0]
    assert shown.strip() == table().strip(), "README: paste grader.questions.table() between " \
                                             "the questions-table markers"


def test_every_question_is_listed_with_its_points_and_what_it_names():
    for name in ASSIGNMENTS:
        listed = questions(name)
        assert list(listed) == list(all_cases(name))
        for q in listed.values():
            assert q.points == sum(c["points"] for c in all_cases(name)[q.name]) > 0
            assert q.misconceptions, f"{q.name} names no misconception"
            assert q.instant in ("value (public inputs)", "value", "form",
                                 "value (example) + form")
