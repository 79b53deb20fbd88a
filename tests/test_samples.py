"""The bundled sample submissions (:mod:`grader.exercises.samples`): valid notebooks, and current."""

import json

import nbformat
import pytest

from grader.exercises import samples
from grader.bank import ASSIGNMENTS
from grader.site.exercises import refresh

NAMES = list(ASSIGNMENTS)


@pytest.mark.parametrize("name", NAMES)
def test_committed_samples_are_valid_notebooks(name):
    for kind in samples.KINDS:
        path = samples.FOLDER / name / f"{kind}.ipynb"
        nbformat.validate(nbformat.read(path, as_version=4))  # e.g. no tag twice on a cell


@pytest.mark.slow
@pytest.mark.parametrize("name", NAMES)
def test_committed_samples_are_those_made_from_the_current_build(name, build_dir):
    build = build_dir
    refresh(build)
    for kind, nb in samples.make(name, build).items():
        nbformat.validate(nbformat.from_dict(nb))
        committed = json.loads((samples.FOLDER / name / f"{kind}.ipynb").read_text())
        assert committed == nb, f"{name}/{kind}: run `python -m grader build` to regenerate"
