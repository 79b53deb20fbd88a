"""Shared pytest configuration: one hypothesis profile for the whole suite, and the built site
served to one headless Chromium (``served``, ``browser``) for every browser test module.

``derandomize=True`` makes every property test draw the same examples on every run (a fixed seed),
and ``deadline=None`` keeps a slow first call (imports, BLAS warm-up) from failing a test. Tests
that need fewer or more examples say so with their own ``@settings(max_examples=...)``.
"""

import functools
import http.server
import json
import os
import threading
import uuid
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

from grader.site import build as site
from grader.site.browser import CHROMIUM_ARGS, ensure_chromium

WRONG = Path(__file__).parent / "corpus" / "wrong"

settings.register_profile(
    "kinematics",
    deadline=None,
    derandomize=True,
    max_examples=50,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.load_profile("kinematics")


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def wrong_notebooks(name, correct, folder):
    """The known-wrong corpus (``tests/corpus/wrong/<name>/``) as notebooks in ``folder``: each
    wrong definition is appended to the ``correct`` notebook (a dict), at most one wrong version
    of each function per notebook, so a handful of notebooks covers the corpus. Returns
    ``[(path, {function: corpus file}), ...]`` (empty without a corpus)."""
    from grader.bank import ASSIGNMENTS

    rounds = []
    for f in sorted((WRONG / name).glob("*.py")):
        function = next(
            line.split("(")[0][4:]
            for line in f.read_text().splitlines()
            if line.startswith("def ") and line.split("(")[0][4:] in ASSIGNMENTS[name].functions
        )
        spot = next((r for r in rounds if function not in r), None)
        if spot is None:
            spot = {}
            rounds.append(spot)
        spot[function] = f
    folder.mkdir(parents=True, exist_ok=True)
    out = []
    for k, chosen in enumerate(rounds):
        nb = json.loads(json.dumps(correct))
        nb["cells"] += [
            {
                "cell_type": "code",
                "metadata": {},
                "outputs": [],
                "execution_count": None,
                "source": f.read_text(),
            }
            for f in chosen.values()
        ]
        path = folder / f"wrong{k}.ipynb"
        path.write_text(json.dumps(nb))
        out.append((path, chosen))
    return out


@pytest.fixture(scope="session")
def wrong():
    """:func:`wrong_notebooks`, for test modules (they cannot import this file)."""
    return wrong_notebooks


@pytest.fixture(scope="session")
def our_processes():
    """A function listing the live processes this test session started, at any depth (graders,
    bubblewrap and what runs inside): each inherits a tag of this session in its environment.
    A test looks at its own processes only, not at another grading on the same machine."""
    tag = f"KINLAB_TEST_SESSION={uuid.uuid4().hex}".encode()
    os.environ["KINLAB_TEST_SESSION"] = tag.split(b"=")[1].decode()

    def alive():
        pids = []
        for pid in filter(str.isdigit, os.listdir("/proc")):
            try:
                environ = Path(f"/proc/{pid}/environ").read_bytes().split(b"\0")
                state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
            except OSError:
                continue
            if tag in environ and state != "Z" and int(pid) != os.getpid():
                pids.append(int(pid))
        return pids

    return alive


SITE_MODULES = {
    "test_site_build",
    "test_site_browser",
    "test_site_3d_browser",
    "test_site_widgets_browser",
    "test_leaks",
}
"""The modules that use the session's site (:func:`site_built`): one unit of work, one build."""
HEAVIEST_FIRST = (
    "site",
    "test_batch",
    "test_assign",
    "test_gradescope",
    "test_hostile",
    "test_sandbox_mounts",
    "test_hostile_class",
    "test_unprivileged",
    "test_value_questions",
)
"""Units of work that take a minute or more, longest first (``--durations`` of a full run): the
workers start on them, and the short ones fill in at the end."""


def _unit(item):
    module = Path(str(item.path)).stem
    return "site" if module in SITE_MODULES else module


@pytest.hookimpl(tryfirst=True)  # before xdist reads the groups
def pytest_collection_modifyitems(config, items):
    """Units of work for the two workers (``--dist loadgroup``): every test module is one (its
    module fixtures are made once), the site's modules together, the heaviest first."""
    for item in items:
        item.add_marker(pytest.mark.xdist_group(_unit(item)))
    rank = {unit: k for k, unit in enumerate(HEAVIEST_FIRST)}
    items.sort(key=lambda item: rank.get(_unit(item), len(rank)))


@pytest.fixture(scope="session")
def build_dir(tmp_path_factory):
    """The session's build folder, what ``_build/`` is to ``python -m grader build`` (the student
    folders, autograders, the site, venv caches): tests build here, never into the checkout's
    ``_build/``, so two test runs on one machine cannot meet. ``KINLAB_TEST_BUILD`` names a folder
    to reuse across runs instead (a faster loop while editing; CI never sets it), a subfolder
    per worker."""
    reuse = os.environ.get("KINLAB_TEST_BUILD")
    worker = os.environ.get("PYTEST_XDIST_WORKER", "main")
    path = (
        Path(reuse).resolve() / worker if reuse else tmp_path_factory.mktemp("project") / "_build"
    )
    path.mkdir(parents=True, exist_ok=True)
    return path


@pytest.fixture(scope="session")
def site_built(build_dir):
    """The real site, built once per session into ``build_dir`` (``build_site``, -W)."""
    return site.build_site(site.REPO, output=build_dir.parent)


@pytest.fixture(scope="session")
def screenshots(site_built):
    """Where the browser tests save what they saw, beside the session's site (to look at)."""
    folder = site_built.html.parent / "screenshots"
    folder.mkdir(parents=True, exist_ok=True)
    return folder


@pytest.fixture(scope="session")
def served(site_built):
    """The session's site, served on 127.0.0.1; yields the base URL."""
    built = site_built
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
