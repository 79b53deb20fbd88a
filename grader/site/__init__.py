"""The course-book website: the Jupyter Book build and what it needs.

:mod:`.build` vendors the JavaScript (npm, pinned in ``assets/package-lock.json``), keeps the
executed pages fresh and runs Jupyter Book; its Sphinx extensions are :mod:`.exercises` (the
exercise pages and downloads, from :mod:`grader.exercises`), :mod:`.html` (page rewrites),
:mod:`.math` (math typeset at build time) and :mod:`.fonts` (the icon font cut to what is drawn);
:mod:`.browser` is the headless Chromium its tests and benchmarks drive; ``assets/`` holds the
templates and scripts.
"""
