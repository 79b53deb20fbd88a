"""What students get: the exercise notebooks and the autograders built from the masters.

:mod:`.assign` runs otter assign on each master (the student notebook and folder, the Gradescope
zip with :mod:`.gradescope_run` as its ``run_otter.py`` and the grading kit), :mod:`.gradescope`
runs a zip the way Gradescope does (``python -m grader try-zip``), and :mod:`.samples` makes the
bundled sample submissions from otter's outputs. The questions come from :mod:`grader.bank`.
"""
