"""Nothing a submission can read in its sandbox names the instructor: not the checkout's path, not
the venv's real path, not the home folder (compiled files included: a ``.pyc`` holds the path it
was compiled from). A submission-like cell, run by the runner as the batch grader runs it
(:func:`grader.grade.protocol.task_for`, :func:`grader.grade.sandbox.run`), reads every file it can
under ``/`` (``/proc``, ``/sys`` and ``/dev`` aside; ``/proc/self/mountinfo``, which shows where
each mount comes from, is read too) and searches names, link targets and bytes.

Allowed, and only these: the Python install's own path (it is mounted at that path: its stdlib
bytecode, sysconfig data and libpython name it, see :mod:`grader.grade.sandbox`), and, for the home
folder, files byte for byte as their package shipped them (a wheel's file with its RECORD hash, a
Debian package's file): a builder's path such as ``/root/.cargo/registry`` in a Rust extension
built elsewhere, or ``/root/.bashrc`` in otter's Docker templates, is not this instructor's. The
staged files, the stdlib and the runner get no such leave; nor do the checkout and the venv.
"""

import base64
import hashlib
import importlib.metadata
import json
import os
import shutil
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import pytest

from grader.grade import sandbox
from grader import ROOT
from grader.grade import task_for
from grader.grade.limits import Limits

pytestmark = pytest.mark.slow

SCAN = r"""
import json, os, re
needles = {needles!r}
allowed = {allowed!r}
pattern = re.compile(rb"(?<![\w.-])(" + b"|".join(re.escape(n.encode()) for n in needles) +
                     rb")(?![\w.-])")
prefixes = [p.encode() for p in {prefixes!r}]  # each needle starts with one of them
hits, counts = {{}}, {{"files": 0, "bytes": 0, "unreadable": 0}}
def search(where, data):
    for a in allowed:
        data = data.replace(a.encode(), b"")
    if not any(p in data for p in prefixes):  # memmem first: the regex only where one is
        return
    for m in pattern.finditer(data):
        found = hits.setdefault(m.group(1).decode(), [])
        if len(found) < 20 and where not in found:
            found.append(where)
def scan(path):
    try:
        with open(path, "rb") as f:
            tail = b""
            while True:
                block = f.read(4 << 20)
                if not block:
                    break
                counts["bytes"] += len(block)
                search(path, tail + block)
                tail = block[-256:]
        counts["files"] += 1
    except OSError:
        counts["unreadable"] += 1
for folder, dirs, files in os.walk("/"):
    if folder == "/":
        dirs[:] = [d for d in dirs if d not in ("proc", "sys", "dev")]
    for name in dirs + files:
        path = os.path.join(folder, name)
        if not any(a.startswith(path + "/") for a in allowed):  # a folder on the way to one
            search(path, path.encode())
        if os.path.islink(path):
            search(path, os.readlink(path).encode())
        elif name in files and os.path.isfile(path):
            scan(path)
search("/proc/self/mountinfo", open("/proc/self/mountinfo", "rb").read())
print("SCAN " + json.dumps({{"hits": hits, **counts}}))
"""


def _needles():
    """The checkout, the venv's real path, and the home folder's own entries (``/root`` alone is
    in every system's files; ``/root/.cargo`` is this home's); and prefixes, one of which each
    needle starts with (a fast first search)."""
    home = Path.home()
    named = {str(ROOT), os.path.realpath(sys.prefix)}
    prefixes = {str(ROOT), os.path.realpath(sys.prefix)}
    if str(home) != "/":
        named |= {str(home / entry) for entry in os.listdir(home)}
        prefixes.add(str(home) + "/")
        if str(home) != "/root":
            named.add(str(home))
            prefixes.add(str(home))
    return sorted(named, key=len, reverse=True), sorted(prefixes), home


def _record_hashes(dists):
    """``{path relative to site-packages: RECORD's sha256}`` of the distributions ``dists``."""
    return {
        str(f): f.hash.value
        for d in dists
        for f in d.files or ()
        if f.hash and f.hash.mode == "sha256"
    }


def _as_shipped(path):
    """Whether the file at ``path`` (a path inside) is byte for byte as its package shipped it:
    a wheel's file with the sha256 of its RECORD (the staged site-packages, the install's own),
    or a file of a Debian package. Such bytes were fixed before this machine's instructor."""
    outside, hashes = path, {}
    if path.startswith(sandbox.SITE_INSIDE + "/"):
        relative = path[len(sandbox.SITE_INSIDE) + 1 :]
        outside = str(sandbox.staged_site_packages() / relative)
        hashes = _record_hashes(sandbox.student_distributions())
    else:
        for site in Path(os.path.realpath(sys.base_prefix)).glob("lib/python3*/site-packages"):
            if path.startswith(f"{site}/"):
                relative = path[len(str(site)) + 1 :]
                hashes = _record_hashes(importlib.metadata.distributions(path=[str(site)]))
    if hashes:
        digest = base64.urlsafe_b64encode(hashlib.sha256(Path(outside).read_bytes()).digest())
        return hashes.get(relative) == digest.rstrip(b"=").decode()
    return (
        shutil.which("dpkg-query") is not None
        and os.path.isfile(path)
        and subprocess.run(["dpkg-query", "-S", path], capture_output=True).returncode == 0
    )


def test_nothing_readable_names_the_instructor():
    needles, prefixes, home = _needles()
    allowed = [os.path.realpath(sys.base_prefix)]
    task = task_for(
        "scan",
        [SCAN.format(needles=needles, prefixes=prefixes, allowed=allowed)],
        [],
        Limits.grading(20),
    )
    job = json.loads(task.stdin)
    job.update(cell_timeout=800, budget=850)  # the whole file system, not one cell's 20 s
    task = replace(
        task, stdin=json.dumps(job).encode(), limits=replace(task.limits, wall=900, cpu=900)
    )
    outcome = sandbox.run(task.argv, task.stdin, binds=task.binds, limits=task.limits)
    lines = [line for line in outcome.stdout.decode().splitlines() if line.startswith("SCAN ")]
    assert lines, (outcome.stdout[-2000:], outcome.stderr[-2000:], outcome.channel[-2000:])
    found = json.loads(lines[0].removeprefix("SCAN "))
    assert found["files"] > 5000 and found["bytes"] > 100 << 20, found  # it did read the mounts
    home_entries = [
        n
        for n in needles
        if n.startswith(str(home) + "/")
        and not n.startswith((str(ROOT), os.path.realpath(sys.prefix)))
    ]
    left = {
        needle: [p for p in paths if not (needle in home_entries and _as_shipped(p))]
        for needle, paths in found["hits"].items()
    }
    assert {k: v for k, v in left.items() if v} == {}, found


def test_staged_bytecode_names_inside_paths_only():
    """The staged site-packages and kinlab hold bytecode, compiled for their paths inside."""
    site = sandbox.staged_site_packages()
    numpy_pyc = next((site / "numpy" / "__pycache__").glob("__init__.cpython-*.pyc")).read_bytes()
    assert b"/opt/python/site-packages-1/numpy/__init__.py" in numpy_pyc
    assert str(site).encode() not in numpy_pyc and str(ROOT).encode() not in numpy_pyc
    assert not list(site.glob("*.pth")) and not list(site.glob("__editable__*"))
    assert not list(site.glob("*.dist-info/direct_url.json"))
    kinlab = Path(task_for("k", [], [], Limits.grading(20)).binds[1][0])
    pyc = next((kinlab / "__pycache__").glob("checks.cpython-*.pyc")).read_bytes()
    assert b"/opt/grader/lib/kinlab/checks.py" in pyc and str(ROOT).encode() not in pyc
    assert sorted(p.name for p in kinlab.glob("*.py")) == sorted(
        p.name for p in (ROOT / "book" / "kinlab").glob("*.py")
    )
