"""Sphinx extension: the student view of every exercise, on the site, from a plain
``jupyter-book build .``.

On ``config-inited`` (before the table of contents is read) it makes sure that
``book/<chapter>/exercise.ipynb`` (the student notebook: statement, skeleton, public checks; no
solution, no hidden test) and ``book/<chapter>/<assignment>-student.zip`` (the student folder for
download) are current. They are regenerated with :func:`grader.exercises.assign.assign` only when the
masters, the cases or the code that shapes them changed (a hash in ``_build/``), so a rebuild
with no change costs a hash of a few files. The views are not executed at build time
(``mystnb: execution_mode: 'off'``): a skeleton's ``...`` has nothing to show.

Enable it in ``_config.yml`` with ``sphinx: extra_extensions: [grader.site.exercises]``.
"""

import fcntl
import shutil
from pathlib import Path

import nbformat

from .. import ROOT
from ..bank import ASSIGNMENTS
from ..exercises.assign import assign, source_hash

STAMP = ".exercises.sha256"
VIEW = "exercise.ipynb"


def view_paths(name):
    """(exercise notebook, download zip) of the site view of assignment ``name``."""
    folder = ASSIGNMENTS[name].folder
    return folder / VIEW, folder / f"{name}-student.zip"


def download_cell(name):
    """The Markdown cell that offers the student folder for download."""
    zip_name = view_paths(name)[1].name
    return nbformat.v4.new_markdown_cell(
        f"```{{note}}\nThis is the exercise as students get it. "
        f"{{download}}`Download the notebook with its checks <{zip_name}>` (a zip), unpack it, "
        f"`pip install -r requirements.txt`, and open `{name}.ipynb` in Jupyter: each "
        f"`grader.check(...)` cell then tests your function and names the likely mistake.\n```"
    )


def write_view(name, out):
    """Write the site view of ``name`` from the student folder under ``out`` (``_build``)."""
    student = Path(out) / "student"
    nb = nbformat.read(student / name / f"{name}.ipynb", as_version=4)
    first_md = next(i for i, c in enumerate(nb.cells) if c.cell_type == "markdown")
    title = nb.cells.pop(first_md)  # the page opens with its title, then otter's init cell
    nb.cells[:0] = [title, download_cell(name)]
    nb.metadata["mystnb"] = {"execution_mode": "off"}
    for cell in nb.cells:
        cell.pop("id", None)
    nb.nbformat_minor = 4
    notebook, zip_path = view_paths(name)
    nbformat.write(nb, notebook)
    shutil.copy(student / f"{name}.zip", zip_path)
    return notebook


def refresh(out=ROOT / "_build", force=False):
    """Regenerate the student folders and the site views if their sources changed.

    Returns the assignments regenerated (empty when everything was current).
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / ".exercises.lock", "w") as lock:  # one regeneration at a time
        fcntl.flock(lock, fcntl.LOCK_EX)
        digest = source_hash()
        stamp = out / STAMP
        current = (
            stamp.is_file()
            and stamp.read_text().strip() == digest
            and all(p.is_file() for n in ASSIGNMENTS for p in view_paths(n))
            and all((out / "student" / n / f"{n}.ipynb").is_file() for n in ASSIGNMENTS)
        )
        if current and not force:
            return []
        stamp.unlink(missing_ok=True)
        assign(out=out)
        for name in ASSIGNMENTS:
            write_view(name, out)
        stamp.write_text(digest + "\n")
        return list(ASSIGNMENTS)


def check_source(srcdir):
    """Refuse to build the exercises of another checkout than the one ``grader`` comes from.

    The views are generated from, and written into, the checkout of the imported ``grader``: a
    build of another folder would get that checkout's exercises, or none.

    >>> check_source(ROOT)
    >>> check_source("/elsewhere")
    Traceback (most recent call last):
    ...
    ValueError: the book in /elsewhere is built with the grader package of ...
    """
    if Path(srcdir).resolve() != ROOT.resolve():
        raise ValueError(
            f"the book in {srcdir} is built with the grader package of {ROOT}, "
            f"which would generate that checkout's exercises and write them there; "
            f"build from the environment of {srcdir} (pip install -e {srcdir}) or "
            f"remove grader.site.exercises from its _config.yml"
        )


def _on_config_inited(app, config):
    from sphinx.errors import ExtensionError
    from sphinx.util import logging

    out = Path(app.outdir).parent if Path(app.outdir).name == "html" else Path(app.outdir)
    try:
        check_source(app.srcdir)
        done = refresh(out)
    except Exception as err:  # an otter failure must fail the build, loudly
        raise ExtensionError(
            f"grader.site.exercises: could not build the exercises: {err}"
        ) from err
    if done:
        logging.getLogger(__name__).info(f"[exercises] regenerated {', '.join(done)}")


def setup(app):
    """Register the extension (runs before sphinx-external-toc reads ``_toc.yml``)."""
    app.connect("config-inited", _on_config_inited, priority=100)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
