"""The corpora (hostile and known-wrong submissions) are data, never test code: pytest
(``--doctest-modules``) must not import them."""

collect_ignore_glob = ["hostile/*", "wrong/*", "class/*"]
