"""The hostile corpus is data, never test code: pytest (``--doctest-modules``) must not import it."""

collect_ignore_glob = ["hostile/*"]
