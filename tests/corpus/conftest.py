"""The corpora (hostile submissions, known-wrong functions and values) are data, never test code: pytest
(``--doctest-modules``) must not import them."""

collect_ignore_glob = ["hostile/*", "wrong/*", "values/*", "class/*"]
