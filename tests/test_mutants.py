"""Mutation test of the graded checks: every generated mutant of the correct solutions that
changes what the function computes loses points, most are explained, and no named cause is
contradicted by another failing case of the same function (:mod:`grader.grade.mutants`).

The counts are printed (``pytest -s``) and kept in benchmarks/README.md by
``benchmarks/mutation.py``, which also grades a sample through ``python -m grader grade``.
"""

import warnings
from functools import lru_cache

import pytest

from grader.grade.mutants import KINDS, run, summary


@lru_cache(maxsize=1)
def _run():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # mutants divide by zero and take sqrt of negatives
        return run()


def test_at_least_300_generated_mutants_over_the_five_assignments():
    outcomes = _run()
    assert len(outcomes) >= 300
    assert len({o.mutant.assignment for o in outcomes}) == 5
    operators = {o.mutant.operator for o in outcomes}
    for op in (
        "flipped sign",
        "sin for cos",
        "swapped index",
        "swapped argument",
        "transpose",
        "degrees for radians",
        "dropped term",
        "2 for 1",
        "* for @",
        "atan for atan2",
        "removed check",
    ):
        assert op in operators, f"no mutant made by {op!r}"


def test_every_mutant_that_changes_the_function_is_killed():
    s = summary(_run())
    print(
        f"\n{s['mutants']} mutants: {s['killed']} killed, {s['equivalent']} equivalent, "
        f"{len(s['survivors'])} survivors; feedback of the killed: "
        + ", ".join(f"{k} {s['kinds'][k]}" for k in KINDS)
        + f"; named {s['named']:.0%}, a cause {s['cause']:.0%}"
    )
    assert not s["survivors"], [(m.function, m.operator, m.line) for m in s["survivors"]]


def test_at_least_half_of_the_killed_mutants_are_explained():
    s = summary(_run())
    assert s["named"] >= 0.5, s["kinds"]


def test_no_named_cause_contradicts_another_failing_case():
    bad = summary(_run())["contradicted"]
    assert not bad, [(o.mutant.function, o.mutant.operator, o.contradictions[:1]) for o in bad]


@pytest.mark.parametrize("kind", ["mistake", "relation", "located", "check"])
def test_each_kind_of_explanation_occurs(kind):
    assert summary(_run())["kinds"][kind] > 0


def test_the_unmutated_solutions_score_full_marks():
    """Killing means something only if the solutions the mutants come from pass every case."""
    from grader.bank import ASSIGNMENTS, cases_of
    from grader.grade.mutants import Mutant, _solutions, judge_mutant

    for name in ASSIGNMENTS:
        for function, source in _solutions(name).items():
            judged = judge_mutant(
                Mutant(name, function, "none", 0, source), cases_of(name, function)
            )
            assert all(v.passed for _, _, v in judged), (
                function,
                [v.message for _, _, v in judged if not v.passed][:1],
            )
