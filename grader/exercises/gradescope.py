"""Try an autograder zip on this machine the way Gradescope runs it (``python -m grader try-zip``).

Gradescope builds an image with the zip's ``setup.sh`` (Miniforge from a release host, then the
conda environment of ``environment.yml``, then ``playwright install chromium``) and, for every
submission, runs ``run_autograder`` in ``/autograder`` laid out as ``source/`` (the zip),
``submission/`` (what the student uploaded, a zip unpacked) and ``results/results.json``. Here:

- the environment is a venv made with pip alone from the pip part of ``environment.yml`` and its
  PyPI-installable conda packages (:func:`requirements`), with this machine's Python (the zip asks
  for 3.13; nothing in the checks depends on it), cached under ``_build/`` by a hash of the
  requirements: no Miniforge, no browser download, nothing but PyPI;
- the grading is the zip's own ``run_otter.py`` (:mod:`grader.exercises.gradescope_run`: the batch
  grader's trusted grading, the submission's code run as a uid of its own when this runs as
  root) on a temporary folder laid out like ``/autograder`` (:func:`run_like_gradescope`); it
  returns the ``results.json`` Gradescope would show.

>>> requirements({"dependencies": ["python=3.13", "pip", "jupyter_server",
...                                {"pip": ["otter-grader[grading,plugins]==7.0.0"]}]})
['jupyter_server', 'otter-grader[grading,plugins]==7.0.0']
"""

import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

import yaml

from .. import ROOT

NOT_FROM_PYPI = ("python", "pip")
"""Conda dependencies of otter's ``environment.yml`` that a venv already has."""

TIMEOUT = 300
"""Seconds allowed for one grading (the submission itself has 60 s; ~1 s is usual)."""


def requirements(environment):
    """The pip requirements of a conda ``environment`` (the parsed ``environment.yml``)."""
    out, pip = [], []
    for dep in environment.get("dependencies", ()):
        if isinstance(dep, dict):
            pip += dep.get("pip", [])
        elif str(dep).split("=")[0].split("<")[0].split(">")[0].strip() not in NOT_FROM_PYPI:
            out.append(str(dep))
    return out + pip


def zip_requirements(zip_path):
    """:func:`requirements` of the ``environment.yml`` inside an autograder zip."""
    with zipfile.ZipFile(zip_path) as zf:
        return requirements(yaml.safe_load(zf.read("environment.yml")))


def grading_venv(reqs, cache=ROOT / "_build", timeout=1800, progress=False):
    """A venv with ``reqs`` installed by pip, cached as ``cache/.gradescope-venv-<hash>``;
    returns its python. Built once (a minute or two), then reused; with ``progress``, what it is
    doing goes to stderr as it goes (pip's lines, one per package)."""
    text = "\n".join(reqs) + "\n"
    venv = Path(cache) / f".gradescope-venv-{hashlib.sha256(text.encode()).hexdigest()[:12]}"
    python = venv / "bin" / "python"
    if not (venv / ".complete").is_file():
        venv.parent.mkdir(parents=True, exist_ok=True)
        subprocess.run([sys.executable, "-m", "venv", "--clear", str(venv)], check=True)
        (venv / "requirements.txt").write_text(text)
        if progress:
            print(
                f"building the grading environment {venv} from the zip's environment.yml "
                f"(pip, once: a minute or two)",
                file=sys.stderr,
                flush=True,
            )
        proc = subprocess.run(
            [
                str(python),
                "-m",
                "pip",
                "install",
                "--progress-bar",
                "off",
                *([] if progress else ["--quiet"]),
                "-r",
                str(venv / "requirements.txt"),
            ],
            timeout=timeout,
            text=True,
            stdout=sys.stderr if progress else subprocess.PIPE,
            stderr=None if progress else subprocess.PIPE,
        )
        if proc.returncode != 0:
            raise RuntimeError(
                f"pip could not build the grading environment {venv}:\n"
                f"{(proc.stdout or '')[-2000:]}\n{(proc.stderr or '')[-2000:]}"
            )
        (venv / ".complete").write_text("ok\n")
    return python


def _submission(submission, folder):
    """Put the upload into ``folder`` as Gradescope does: a zip unpacked, a file copied."""
    folder.mkdir(parents=True)
    submission = Path(submission)
    if zipfile.is_zipfile(submission):
        with zipfile.ZipFile(submission) as zf:
            zf.extractall(folder)
    else:
        shutil.copy(submission, folder / submission.name)


def run_like_gradescope(
    zip_path, submission, python=None, keep=None, timeout=TIMEOUT, progress=False, isolation="auto"
):
    """Grade ``submission`` (a notebook or an otter export zip) with the autograder ``zip_path``
    as Gradescope would; returns the parsed ``results.json``.

    ``python`` is the grading environment's interpreter (default: :func:`grading_venv` of the
    zip's requirements); ``keep`` a folder to grade in and leave behind (default: a temporary
    one); ``isolation`` is passed to the zip's program (``auto``: bubblewrap where it works, as
    on Gradescope; ``uid``: never, as in Gradescope's containers, which refuse it). Raises
    ``RuntimeError`` with the run's output if no results.json came out.
    """
    python = Path(python or grading_venv(zip_requirements(zip_path), progress=progress))
    with tempfile.TemporaryDirectory(prefix="gradescope-") as tmp:
        root = Path(keep or tmp)
        if keep and Path(keep).exists() and any(Path(keep).iterdir()):
            raise RuntimeError(f"{keep} is not empty: give a new folder to grade in")
        with zipfile.ZipFile(zip_path) as zf:
            zf.extractall(root / "source")
        _submission(submission, root / "submission")
        (root / "results").mkdir()
        (root / "submission_metadata.json").write_text("{}\n")
        env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
        env["PATH"] = f"{python.parent}{os.pathsep}{env.get('PATH', '')}"  # its kernel, its jupyter
        try:
            proc = subprocess.run(
                [str(python), str(root / "source" / "run_otter.py"), str(root), isolation],
                cwd=root,
                env=env,
                capture_output=True,
                text=True,
                timeout=timeout,
            )
        except subprocess.TimeoutExpired:
            raise RuntimeError(f"grading {submission} did not finish in {timeout} s") from None
        results = root / "results" / "results.json"
        if not results.is_file():
            raise RuntimeError(
                f"no results.json from {zip_path} on {submission} (exit "
                f"{proc.returncode}):\n{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}"
            )
        return json.loads(results.read_text(encoding="utf-8"))


def describe(results):
    """Lines that show results.json as a student sees it right after submitting."""
    lines = []
    for test in results.get("tests", ()):
        score = f" {test['score']:g}/{test['max_score']:g}" if "max_score" in test else ""
        lines.append(f"[{test.get('visibility', 'visible')}] {test.get('name')}{score}")
    total = sum(t.get("score", 0) for t in results.get("tests", ()))
    possible = sum(t.get("max_score", 0) for t in results.get("tests", ()))
    lines.append(f"total {total:g} / {possible:g}")
    return lines
