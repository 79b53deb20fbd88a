"""Shared pytest configuration: one hypothesis profile for the whole suite, and the built site
served to one headless Chromium (``served``, ``browser``) for every browser test module.

``derandomize=True`` makes every property test draw the same examples on every run (a fixed seed),
and ``deadline=None`` keeps a slow first call (imports, BLAS warm-up) from failing a test. Tests
that need fewer or more examples say so with their own ``@settings(max_examples=...)``.
"""

import functools
import http.server
import threading

import pytest
from hypothesis import HealthCheck, settings

from grader import site
from grader.browser import CHROMIUM_ARGS, ensure_chromium

settings.register_profile("kinematics", deadline=None, derandomize=True, max_examples=50,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("kinematics")


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="session")
def served():
    """Build the site once (-W), serve its HTML on 127.0.0.1; yields the base URL."""
    built = site.build_site(site.REPO)
    handler = functools.partial(_QuietHandler, directory=str(built.html))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}/"
    server.shutdown()
    server.server_close()


@pytest.fixture(scope="session")
def browser():
    from playwright.sync_api import sync_playwright

    executable = ensure_chromium()
    with sync_playwright() as p:
        chromium = p.chromium.launch(executable_path=executable, args=CHROMIUM_ARGS)
        yield chromium
        chromium.close()
