"""The instructor's side of the course-book, in four rooms and the command line on top.

- :mod:`grader.bank`: the question bank (every graded question, its cases and its mistakes);
- :mod:`grader.exercises`: what students get (otter assign, the Gradescope zip and its run
  script, the sample submissions, written answers);
- :mod:`grader.site`: the website build (Jupyter Book, its Sphinx extensions and assets);
- :mod:`grader.grade`: the batch grader (submissions, sandbox and runner, protocol, scoring,
  reports);
- :mod:`grader.cli` (``python -m grader``) and :mod:`grader.system` (what the machine installs).

A room imports only the rooms above it in this list (the bank imports none); ``ROOT`` is the
course-book checkout whose ``book/`` the rooms build from.
"""

from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
