"""Find the headless browser the site tests drive, installing Debian's Chromium when it is missing.

Playwright's own browser download needs the internet; we use Debian's ``chromium`` package instead
(``executable_path``) and the flags below, which keep Chromium from phoning home.

>>> CHROMIUM_ARGS[0]
'--no-sandbox'
"""

from .. import system

CHROMIUM = system.CHROMIUM.path
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]


def ensure_chromium() -> str:
    """Return the path of a Chromium executable, installing Debian's ``chromium`` (announced, as
    root) if missing (:func:`grader.system.ensure`).

    >>> ensure_chromium() == CHROMIUM  # doctest: +SKIP
    True
    """
    return system.ensure(system.CHROMIUM)
