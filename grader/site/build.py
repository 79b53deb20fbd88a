"""Build the course-book website: vendor its JavaScript, keep outputs fresh, run Jupyter Book.

The site must work with no network (docs/design.md section 7), so MathJax 3, RequireJS and the
Jupyter widgets HTML manager come from pinned npm packages (``grader/site/assets/package-lock.json``),
installed with ``npm ci`` (:func:`grader.system.npm_ci`) in a temporary folder and copied into
``book/_static/vendor/``
(gitignored); only when that copy is missing or older than the lock file.

Jupyter Book's execution cache keys on a notebook's code cells only: a change in ``solutions/`` or
``book/kinlab/`` would ship stale figures. :func:`build_site` hashes those inputs and, when the
hash changes, wipes the cache and rebuilds every page.

>>> VENDORED["mathjax/tex-chtml.js"]
'mathjax/es5/tex-chtml.js'
"""

import fcntl
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from ..system import npm_ci  # announced, fails with the command to run (benchmarks use it too)

REPO = Path(__file__).resolve().parents[2]
ASSETS = Path("grader/site/assets")  # package.json and package-lock.json (committed)
VENDOR = Path("book/_static/vendor")  # what the site serves as _static/vendor/

# destination under VENDOR -> source under node_modules. Folders are copied whole.
VENDORED = {
    "mathjax/tex-chtml.js": "mathjax/es5/tex-chtml.js",
    # MathJax for Node.js: grader/site/math.py typesets the pages' math with it (not served)
    "mathjax/node-main.js": "mathjax/es5/node-main.js",
    "mathjax/input": "mathjax/es5/input",
    "mathjax/output": "mathjax/es5/output",  # output/chtml/fonts/woff-v2 holds the math fonts
    "mathjax/ui": "mathjax/es5/ui",
    "mathjax/a11y": "mathjax/es5/a11y",
    "mathjax/sre": "mathjax/es5/sre",  # the speech rules the menu's accessibility options load
    "mathjax/adaptors": "mathjax/es5/adaptors",
    "mathjax/LICENSE": "mathjax/LICENSE",
    "requirejs/require.js": "requirejs/require.js",
    "html-manager/embed-amd.js": "@jupyter-widgets/html-manager/dist/embed-amd.js",
    "html-manager/LICENSE.txt": "@jupyter-widgets/html-manager/dist/embed.js.LICENSE.txt",
    # three.js for the 3D views (book/_static/frames3d.js): the WebGL build and OrbitControls
    "three/three.module.min.js": "three/build/three.module.min.js",
    "three/three.core.min.js": "three/build/three.core.min.js",
    "three/OrbitControls.js": "three/examples/jsm/controls/OrbitControls.js",
    "three/LICENSE": "three/LICENSE",
}
# Vendored files whose bare module imports must name the vendored file (no import map needed).
REWRITES = {"three/OrbitControls.js": ("} from 'three';", "} from './three.module.min.js';")}
# The html-manager's icon fonts, found next to its module URL (see book/_static/widgets-config.js).
FONT_SUFFIXES = (".woff2", ".woff", ".ttf", ".eot", ".svg")
FONT_DIR = "@jupyter-widgets/html-manager/dist"

# Inputs of the executed pages that Sphinx does not track: any file here changes figures.
DEPENDENCIES = ("solutions", "book/kinlab", "requirements.txt")
DEPS_STAMP = ".site-dependencies.sha256"  # in the build folder, beside .jupyter_cache
# The site's own static files (scripts, favicon, vendored assets) and what rewrites its pages
# (grader/site/html.py, math.py and its typeset-math.js, fonts.py, the theme
# templates): a change re-writes every page.
STATIC = (
    "book/_static",
    "grader/site/html.py",
    "grader/site/math.py",
    "grader/site/fonts.py",
    "grader/site/frames3d.py",
    "grader/site/assets/typeset-math.js",
    "grader/site/assets/templates",
)
STATIC_STAMP = ".site-static.sha256"
# A kernel that could not start because its port was taken meanwhile: worth one retry.
KERNEL_RACE = re.compile(r"ZMQError: Address already in use|Kernel didn't respond in \d+ seconds")


class SiteBuildError(RuntimeError):
    """The site could not be built; the message says which step failed and why."""


def _sha256_files(root, names):
    """Hash the relative names and contents of the files under ``root/name`` (files or folders).

    >>> _sha256_files(REPO, []) == hashlib.sha256().hexdigest()
    True
    """
    root = Path(root)
    files = []
    for name in names:
        path = root / name
        if path.is_dir():
            files.extend(f for f in path.rglob("*") if f.is_file())
        elif path.is_file():
            files.append(path)
    digest = hashlib.sha256()
    for f in sorted(files):
        if "__pycache__" in f.parts or f.suffix in (".pyc", ".pyo"):
            continue
        digest.update(f.relative_to(root).as_posix().encode() + b"\0" + f.read_bytes() + b"\0")
    return digest.hexdigest()


def dependency_hash(root=REPO):
    """The hash of everything the executed pages depend on that Sphinx does not track.

    >>> len(dependency_hash())
    64
    """
    return _sha256_files(root, DEPENDENCIES)


def _copy(src, dst):
    if src.is_dir():
        shutil.copytree(src, dst)
    else:
        dst.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(src, dst)


def vendor_assets(root=REPO, force=False):
    """Copy the site's pinned JavaScript into ``book/_static/vendor``; return True if it copied.

    Idempotent: does nothing (and needs neither npm nor the network) when the vendored folder
    already matches the lock file.

    >>> vendor_assets() in (True, False)  # doctest: +SKIP
    True
    """
    root = Path(root)
    assets, vendor = root / ASSETS, root / VENDOR
    lock = assets / "package-lock.json"
    if not lock.is_file():
        raise SiteBuildError(f"{lock} is missing: the site's JavaScript must be pinned there")
    spec = {
        "lock": hashlib.sha256(lock.read_bytes()).hexdigest(),
        "files": VENDORED,
        "fonts": [FONT_DIR, list(FONT_SUFFIXES)],
        "rewrites": {dst: list(change) for dst, change in REWRITES.items()},
    }
    stamp = vendor / ".stamp.json"
    if (
        not force
        and stamp.is_file()
        and json.loads(stamp.read_text()) == spec
        and all((vendor / dst).exists() for dst in VENDORED)
    ):
        return False
    with tempfile.TemporaryDirectory(prefix="site-assets-npm-") as workdir:
        modules = npm_ci(assets, workdir)
        missing = [src for src in VENDORED.values() if not (modules / src).exists()]
        if missing:
            raise SiteBuildError(
                f"the npm packages pinned in {lock} lack {missing}: "
                "check the versions in package.json"
            )
        fonts = sorted(f for f in (modules / FONT_DIR).iterdir() if f.suffix in FONT_SUFFIXES)
        if not fonts:
            raise SiteBuildError(f"no font files in {modules / FONT_DIR}")
        staging = vendor.with_name(vendor.name + ".tmp")
        shutil.rmtree(staging, ignore_errors=True)
        for dst, src in VENDORED.items():
            _copy(modules / src, staging / dst)
        for font in fonts:
            _copy(font, staging / "html-manager" / font.name)
        for dst, (old, new) in REWRITES.items():
            text = (staging / dst).read_text(encoding="utf-8")
            if old not in text:
                raise SiteBuildError(f"{dst}: {old!r} not found; check the pinned version")
            (staging / dst).write_text(text.replace(old, new), encoding="utf-8")
    (staging / ".stamp.json").write_text(json.dumps(spec, indent=1) + "\n")
    shutil.rmtree(vendor, ignore_errors=True)
    staging.rename(vendor)
    return True


def toc_pages(root=REPO):
    """The docnames of the site's pages, in the order of ``_toc.yml``.

    >>> toc_pages()[0]
    'book/index'
    """
    from sphinx_external_toc.parsing import parse_toc_yaml

    site_map = parse_toc_yaml(Path(root) / "_toc.yml")
    names, todo = [], [site_map.root]
    while todo:  # depth-first, in document order
        doc = todo.pop(0)
        names.append(doc.docname)
        todo[:0] = [
            site_map[name] for sub in doc.subtrees for name in sub.items if isinstance(name, str)
        ]
    return names


def _jupyter_book():
    """The command that runs this venv's Jupyter Book."""
    exe = Path(sys.executable).with_name("jupyter-book")
    if exe.is_file():
        return [str(exe)]
    return [sys.executable, "-c", "from jupyter_book.cli.main import main; main()"]


@dataclass
class SiteBuild:
    """What :func:`build_site` did: the HTML folder, the seconds it took, what it refreshed."""

    html: Path
    seconds: float
    vendored: bool
    refreshed: bool  # the dependency hash changed: cache wiped and every page re-executed
    log: str


def build_site(root=REPO, output=None, fresh=False, quiet=True):
    """Vendor the assets, refresh stale outputs and run ``jupyter-book build ROOT -W``.

    ``output`` is the folder that gets ``_build/`` (default: ``root``). ``fresh`` rebuilds every
    page from scratch. Raises :class:`SiteBuildError` with the build log when the build fails,
    which includes any warning (``-W``) and any error in a notebook.

    >>> build_site().html.name  # doctest: +SKIP
    'html'
    """
    start = time.perf_counter()
    root = Path(root).resolve()
    for name in ("_config.yml", "_toc.yml"):
        if not (root / name).is_file():
            raise SiteBuildError(f"{root} has no {name}: not a Jupyter Book project")
    output = Path(output).resolve() if output is not None else root
    build = output / "_build"
    build.mkdir(parents=True, exist_ok=True)
    with open(build / ".site-build.lock", "w") as lock:  # one build at a time per folder
        fcntl.flock(lock, fcntl.LOCK_EX)
        return _build_locked(root, output, build, fresh, quiet, start)


def _build_locked(root, output, build, fresh, quiet, start):
    vendored = vendor_assets(root)

    stamp, static_stamp = build / DEPS_STAMP, build / STATIC_STAMP
    deps, static = dependency_hash(root), _sha256_files(root, STATIC)
    refreshed = fresh or not stamp.is_file() or stamp.read_text().strip() != deps
    if refreshed:  # outputs may be stale: execute every notebook again, re-read every page
        shutil.rmtree(build / ".jupyter_cache", ignore_errors=True)
        stamp.unlink(missing_ok=True)
    # Sphinx copies static files only when some page is out of date: a changed script in
    # book/_static (or a new vendored version) alone would never reach the site.
    restatic = not static_stamp.is_file() or static_stamp.read_text().strip() != static
    static_stamp.unlink(missing_ok=True)

    cmd = _jupyter_book() + ["build", str(root), "--path-output", str(output), "-W", "--keep-going"]
    if refreshed or restatic:
        cmd.append("--all")  # re-read and re-write every page; the jupyter cache is kept
    if quiet:
        cmd.append("-q")
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    env["PATH"] = str(Path(sys.executable).parent) + os.pathsep + env.get("PATH", "")
    # The kernels import this root's solutions and kinlab, also in a copy of the repo (the
    # editable install points at the original).
    env["PYTHONPATH"] = os.pathsep.join(
        [str(root), str(root / "book")] + [p for p in [env.get("PYTHONPATH")] if p]
    )
    done = subprocess.run(cmd, cwd=root, env=env, capture_output=True, text=True)
    log = done.stdout + done.stderr
    if done.returncode and KERNEL_RACE.search(log):
        # jupyter_client picks a free TCP port, closes it, then the kernel binds it: on a busy
        # machine another process can take it first. Executed pages are cached; run once more.
        done = subprocess.run(cmd, cwd=root, env=env, capture_output=True, text=True)
        log += "\n[site] a kernel did not start (port race); retried once\n"
        log += done.stdout + done.stderr
    if done.returncode:
        raise SiteBuildError(
            f"`{' '.join(cmd)}` failed with exit code {done.returncode}:\n" + log[-8000:]
        )
    stamp.write_text(deps + "\n")
    static_stamp.write_text(static + "\n")
    return SiteBuild(build / "html", time.perf_counter() - start, vendored, refreshed, log)


# What a build reads; copy_project() copies these (and nothing of _build or node_modules).
PROJECT_FILES = ("_config.yml", "_toc.yml", "requirements.txt", "solutions", "book", "grader")
"""The grader package comes whole: a copy builds with its own extensions, templates and assets
(a ``grader/`` folder holding only the assets would be a namespace package on the build's
``PYTHONPATH``, in front of the installed one)."""


def copy_project(dest, root=REPO, drop_extensions=()):
    """Copy what a site build needs from ``root`` into ``dest`` (for tests and benchmarks).

    The vendored assets come along, so a build of the copy needs neither npm nor the network.
    ``drop_extensions`` removes those Sphinx extensions from the copy's ``_config.yml`` (e.g.
    ``grader.site.exercises``, which writes into the original repo, not into the copy).

    >>> copy_project("/tmp/site-copy").joinpath("_toc.yml").is_file()  # doctest: +SKIP
    True
    """
    root, dest = Path(root), Path(dest)
    vendor_assets(root)
    ignore = shutil.ignore_patterns(
        "_build", "__pycache__", "*.pyc", ".ipynb_checkpoints", "node_modules", "*.tmp"
    )
    for name in PROJECT_FILES:
        src = root / name
        if src.is_dir():
            shutil.copytree(src, dest / name, ignore=ignore, dirs_exist_ok=True)
        elif src.is_file():
            (dest / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / name)
        else:
            raise SiteBuildError(f"{src} is missing: cannot copy the project")
    config = dest / "_config.yml"
    text = config.read_text()
    for name in drop_extensions:
        text, n = re.subn(rf"(?m)^[ \t]*- {re.escape(name)}[ \t]*\n", "", text)
        if n > 1:
            raise SiteBuildError(f"{config}: extension {name!r} is listed {n} times")
    config.write_text(text)
    return dest
