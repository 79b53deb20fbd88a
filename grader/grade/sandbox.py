"""Run untrusted code in a fresh bubblewrap sandbox, with limits, and leave nothing behind.

Each run gets its own mount, PID, network, IPC and UTS namespaces: no network (``--unshare-net``),
a read-only view of only the Python install, the site-packages directories and the paths the
caller binds (never ``solutions/``, ``grader/``, ``tests/``, other submissions, the home folder or
``/etc``), a private size-limited ``/tmp``, and rlimits on CPU time, address space, processes,
file size and open files. Where a cgroup can be created (root, cgroup v1 or v2 with the memory and
pids controllers) it caps memory and the number of processes of the whole sandbox too, and, with
the cpu controller, its share of the processors (``Limits.cpus``, one by default), so that with
several sandboxes at once no submission's threads slow its neighbours; BLAS and OpenMP are told
to use one thread.

Nothing compiled that names the instructor is mounted. The sandbox's site-packages
(``/opt/python/site-packages-1``, :func:`python_paths_inside`) is not the grader's: it is a copy
(hard links where the file system allows) of only the distributions a student notebook needs
(:func:`student_distributions`), without ``__pycache__``, ``.pth``, editable-install or
``direct_url.json`` files, compiled with the path it has inside (:func:`staged_site_packages`,
made once per machine and user in ``/var/tmp/kinlab-sandbox-<uid>``). The runner and kinlab are
staged the same way, once per process (:func:`staged_sources`), and nothing is mounted from the
checkout or the home folder (``/proc/self/mountinfo`` shows where mounts come from). What is left
is the Python install itself, mounted at its own path: its stdlib bytecode, its ``sysconfig``
data and its libpython (and the interpreter's RUNPATH) name that path, so a pyenv install under
the home folder shows the home folder's name; mounting it elsewhere would not change those bytes,
so it stays where it is.

The parent enforces a wall-clock timeout and an output cap and, when the run ends for any reason,
kills the sandbox's process group and every process left in its cgroup; ``--unshare-pid`` makes
the sandbox's PID 1 (bwrap's reaper) take every orphan and daemon down with it.

When bwrap runs as root it keeps capabilities, so the sandbox drops all but ``CAP_SETUID``,
``CAP_SETGID`` and ``CAP_KILL``: the program inside must give up root itself before it runs
anything untrusted (``grader.grade.runner`` does, to a uid of its own from :func:`sandbox_uid`, so the
process rlimit counts that sandbox alone). Without root, bwrap uses an unprivileged user
namespace of its own for each sandbox; the kernel (5.15 and later) counts ``RLIMIT_NPROC`` per user
namespace and uid, so a process limit set inside the sandbox (``prlimit``, before the command
starts) counts that sandbox alone and sandboxes still run side by side (:func:`process_cap`
checks it once). Where neither that, nor root, nor a pids cgroup caps a sandbox's processes,
:func:`run_many` runs one sandbox at a time, each with a process limit of the processes the user
has now plus ``Limits.processes``: one submission's fork bomb cannot starve another's start.

>>> limits = Limits(wall=5)
>>> outcome = run([python_path(), "-I", "-S", "-c", "print(6 * 7)"],
...               limits=limits)  # doctest: +SKIP
>>> outcome.stdout, outcome.returncode  # doctest: +SKIP
(b'42\\n', 0)
"""

import atexit
import compileall
import fcntl
import fnmatch
import functools
import hashlib
import importlib.metadata
import inspect
import logging
import os
import random
import re
import resource
import selectors
import shutil
import signal
import stat
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from .. import system
from .limits import Limits

log = logging.getLogger(__name__)

BWRAP = system.BUBBLEWRAP.path
CHANNEL = "{channel}"
"""Placeholder in a task's argv for the number of the result channel's file descriptor: the
sandbox writes its report there (a pipe that is neither stdout nor stderr)."""
KEEP_OUTPUT = 64 * 1024
"""Bytes of stdout and of stderr kept for the report (reading goes on up to ``Limits.output``)."""


@dataclass
class Outcome:
    """What came out of one run: exit status, captured output, the result channel, and why it ended.

    ``returncode`` is negative (``-signal``) when the process was killed by a signal.
    ``ended`` is ``"exited"``, ``"timeout"``, ``"output"`` (stdout/stderr over the cap),
    ``"channel"`` (result channel over the cap) or ``"unstarted"``: bwrap could not be started
    (``returncode`` -1, the reason in ``stderr``, nothing of the task ran; a row made of it is an
    ``error`` to grade again, never the student's zero).
    """

    returncode: int
    ended: str
    stdout: bytes
    stderr: bytes
    channel: bytes
    output_bytes: int
    wall: float
    cgroup: bool
    memory_peak: int | None = None
    leftovers: int = 0
    cpu_throttled: int | None = None
    """Times the cgroup's processor quota held the sandbox back (``None``: no cpu controller)."""


@dataclass
class Task:
    """One sandbox run for :func:`run_many`: a key for the caller, the command and its input."""

    key: object
    argv: list
    stdin: bytes = b""
    binds: tuple = ()
    limits: Limits = field(default_factory=Limits)
    cwd: str = "/tmp"


# --------------------------------------------------------------------------- installation


def ensure_bwrap() -> str:
    """Return the bwrap executable, installing Debian's ``bubblewrap`` (announced, as root) when it
    is missing: called at the start of every :func:`run_many`, never while building a command.

    >>> ensure_bwrap().endswith("bwrap")  # doctest: +SKIP
    True
    """
    return system.ensure(system.BUBBLEWRAP)


def _bwrap() -> str:
    found = system.find(system.BUBBLEWRAP)
    if found is None:
        raise system.SetupError(f"{BWRAP} is missing: run `python -m grader setup` first")
    return found


def python_path() -> str:
    """The real interpreter behind ``sys.executable`` (a venv's python is only a symlink)."""
    return os.path.realpath(sys.executable)


SITE_INSIDE = "/opt/python/site-packages-1"
"""Where the sandbox sees its site-packages (:func:`staged_site_packages`)."""
STAGING_FORMAT = 1
"""Bumped when what :func:`staged_site_packages` puts in a folder changes (a new cache key)."""


def python_roots() -> list[str]:
    """Directories the sandbox needs for Python: the install prefix and the staged site-packages
    (:func:`staged_site_packages`; staged now if this machine has not staged it yet).

    >>> python_roots()[0] == os.path.realpath(sys.base_prefix)
    True
    """
    return [os.path.realpath(sys.base_prefix), str(staged_site_packages())]


def python_paths_inside() -> list[str]:
    """Where :func:`python_roots` are seen inside the sandbox: the install prefix at its own path,
    the staged site-packages as ``/opt/python/site-packages-1``.

    >>> python_paths_inside()[1:2] in ([], ["/opt/python/site-packages-1"])
    True
    """
    return [os.path.realpath(sys.base_prefix), SITE_INSIDE]


def _canonical(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def student_distributions() -> list[importlib.metadata.Distribution]:
    """The installed distributions a student notebook needs: the closure of
    :data:`grader.exercises.assign.STUDENT_REQUIREMENTS` (extras and markers as pip would read them) and
    numpy, which the runner imports. A requirement that is not installed is left out (logged);
    numpy missing is an error.

    >>> "numpy" in {d.metadata["Name"].lower() for d in student_distributions()}
    True
    """
    from packaging.requirements import Requirement

    from ..exercises.assign import STUDENT_REQUIREMENTS

    found: dict[str, importlib.metadata.Distribution] = {}
    done: set[tuple[str, str]] = set()
    todo = [(Requirement(r), "") for r in [*STUDENT_REQUIREMENTS, "numpy"]]
    while todo:
        req, extra = todo.pop()
        name = _canonical(req.name)
        if (name, extra) in done:
            continue
        done.add((name, extra))
        try:
            dist = found.get(name) or importlib.metadata.distribution(req.name)
        except importlib.metadata.PackageNotFoundError:
            if name == "numpy":
                raise system.SetupError(
                    "numpy is not installed: the sandbox's runner needs it"
                ) from None
            log.warning("%s is not installed: the sandbox does without it", req.name)
            continue
        found[name] = dist
        for extra_wanted in {extra} | set(req.extras):
            for line in dist.requires or []:
                sub = Requirement(line)
                if sub.marker is None or sub.marker.evaluate({"extra": extra_wanted}):
                    todo.append((sub, ""))
    return [found[k] for k in sorted(found)]


_SKIPPED = ("__editable__*", "*.pth", "*.egg-link", "direct_url.json", "*.pyc", "*.pyo")


def _staged_files(dist):
    """``(source, relative path)`` of the files of ``dist`` that go into the staged folder:
    those inside its site-packages, no bytecode, nothing that names where things are."""
    for f in dist.files or ():
        parts = Path(str(f)).parts
        if (
            not parts
            or Path(str(f)).is_absolute()
            or ".." in parts
            or "__pycache__" in parts
            or any(fnmatch.fnmatch(parts[-1], pattern) for pattern in _SKIPPED)
        ):
            continue
        source = Path(str(dist.locate_file(f)))
        if source.is_file():
            yield source, Path(*parts)


def _readable(tree: Path) -> None:
    """Folders 0755 and new bytecode 0644 (a umask of 077 must not hide them from the sandbox's
    uid); hard-linked files are the installed ones and keep their own mode."""
    tree.chmod(0o755)
    for folder, dirs, files in os.walk(tree):
        for d in dirs:
            os.chmod(os.path.join(folder, d), 0o755)
        if os.path.basename(folder) == "__pycache__":
            for f in files:
                os.chmod(os.path.join(folder, f), 0o644)


def _compile(tree: Path, inside: str, workers: int = 1) -> None:
    """Compile every module of ``tree`` as it is seen inside, at ``inside``: the bytecode names
    those paths only (``co_filename``), never the folder outside. Files that do not compile
    (test data of some packages) are left as they are."""
    compileall.compile_dir(
        str(tree), quiet=2, stripdir=str(tree), prependdir=inside, workers=workers, optimize=0
    )


CACHE = "/var/tmp/kinlab-sandbox-{uid}"
"""Where :func:`staged_site_packages` keeps its folders: outside the home folder, since the
sandbox's ``/proc/self/mountinfo`` shows the path a mount comes from (``/var/tmp`` persists
across reboots and is usually on the file system of the install, so hard links work)."""


def _cache_root() -> Path:
    """This user's folder for staged site-packages (:data:`CACHE`), private to it; a temporary
    folder for this process when it cannot be had (someone else made it, say)."""
    root = Path(CACHE.format(uid=os.geteuid()))
    try:
        root.mkdir(mode=0o700, exist_ok=True)
        st = os.lstat(root)
        if not stat.S_ISDIR(st.st_mode) or st.st_uid != os.geteuid() or st.st_mode & 0o077:
            raise PermissionError(f"{root} is not a private folder of this user")
        return root
    except OSError as err:
        log.warning(
            "no cache for the sandbox's site-packages (%s): staged for this process only", err
        )
        return Path(_temporary("kinlab-sandbox-cache-"))


def _temporary(prefix: str) -> str:
    """A new folder removed when this process ends (not when a fork of it does)."""
    path = tempfile.mkdtemp(prefix=prefix)
    owner = os.getpid()

    def remove() -> None:
        if os.getpid() == owner:
            shutil.rmtree(path, ignore_errors=True)

    atexit.register(remove)
    return path


@functools.cache
def staged_site_packages() -> Path:
    """The sandbox's site-packages: :func:`student_distributions` copied (hard links where the
    file system allows) into a folder of :data:`CACHE`, compiled for ``SITE_INSIDE``; made once
    per machine, user and set of installed versions (the key), reused after.

    The folder holds no ``__pycache__`` of the install (its bytecode names the venv's real path),
    no ``.pth``, editable-install or ``direct_url.json`` file, and no file outside site-packages
    (scripts); its bytecode names only ``/opt/python/site-packages-1/...``. Several graders may
    stage at once: one does under a lock, the folder appears whole (a rename) or not at all.
    """
    dists = student_distributions()
    key = hashlib.sha256(
        repr(
            (
                STAGING_FORMAT,
                sys.version,
                python_path(),
                SITE_INSIDE,
                [
                    (
                        d.metadata["Name"],
                        d.version,
                        d.read_text("RECORD") or d.read_text("installed-files.txt"),
                    )
                    for d in dists
                ],
            )
        ).encode()
    ).hexdigest()[:20]
    root = _cache_root()
    final = root / f"site-packages-{key}"
    if final.is_dir():
        os.utime(final)  # in use: not stale (see prune_staged)
        prune_staged(root, keep=final)
        return final
    with open(root / f".{key}.lock", "a") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if final.is_dir():
            return final
        start = time.monotonic()
        log.info(
            "staging the sandbox's site-packages (%d distributions), once: %s", len(dists), final
        )
        work = Path(tempfile.mkdtemp(prefix=f".site-packages-{key}-", dir=root))
        try:
            link, count = True, 0
            for dist in dists:
                for source, relative in _staged_files(dist):
                    target = work / relative
                    target.parent.mkdir(parents=True, exist_ok=True)
                    if target.exists():
                        continue
                    if link:
                        try:
                            os.link(source, target)
                        except OSError:
                            link = False  # another file system, or not ours (protected links)
                    if not link:
                        shutil.copy2(source, target)
                    count += 1
            _compile(work, SITE_INSIDE, os.cpu_count() or 1)
            _readable(work)
            os.rename(work, final)
        except BaseException:
            shutil.rmtree(work, ignore_errors=True)
            raise
        log.info(
            "staged %d files (%s) in %.1f s",
            count,
            "hard links" if link else "copies",
            time.monotonic() - start,
        )
    prune_staged(root, keep=final)
    return final


STALE_DAYS = 30
"""A staged site-packages folder that no grading has used for this long is removed."""


def prune_staged(root, keep, days=STALE_DAYS):
    """Remove the staged site-packages folders of ``root`` (other installs, older versions) that
    no grading used for ``days`` days, but ``keep``; one being staged (its lock held) is left.
    Returns the folders removed.

    >>> import tempfile
    >>> root = Path(tempfile.mkdtemp())
    >>> old, new = root / "site-packages-old", root / "site-packages-new"
    >>> old.mkdir(); new.mkdir(); os.utime(old, (0, 0))
    >>> [p.name for p in prune_staged(root, keep=new)], sorted(p.name for p in root.glob("s*"))
    (['site-packages-old'], ['site-packages-new'])
    """
    removed, cutoff = [], time.time() - days * 86400
    for folder in Path(root).glob("site-packages-*"):
        if folder == keep or not folder.is_dir() or folder.stat().st_mtime > cutoff:
            continue
        key = folder.name.removeprefix("site-packages-")
        with open(Path(root) / f".{key}.lock", "a") as lock:
            try:
                fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                continue  # being staged or pruned by another grader
            shutil.rmtree(folder, ignore_errors=True)  # the lock file stays: unlinking it
        removed.append(folder)  # could let two graders stage one key under two locks
    if removed:
        log.info("removed %d staged site-packages unused for %d days", len(removed), days)
    return removed


@functools.cache
def staged_sources(source: str, inside: str) -> str:
    """A copy, made once per process, of the package folder ``source`` holding only its ``.py``
    files (no ``__pycache__``: the bytecode there names ``source``), compiled for ``inside``,
    where the sandbox mounts it; or of the file ``source`` (a script: never compiled). The copy
    lives in a temporary folder whose name tells nothing (the sandbox's ``/proc/self/mountinfo``
    shows it); later edits of ``source`` are not seen.

    >>> folder = staged_sources(os.path.dirname(__file__), "/opt/grader/lib/grader")
    >>> os.path.isfile(os.path.join(folder, "sandbox.py")), "__pycache__" in os.listdir(folder)
    (True, True)
    >>> staged_sources(__file__, "/opt/grader/sandbox.py").endswith("/sandbox.py")
    True
    """
    folder = Path(_temporary("kinlab-sandbox-src-"))
    if os.path.isfile(source):
        files = [(Path(source), Path(os.path.basename(source)))]
    else:
        files = [
            (path, path.relative_to(source))
            for path in sorted(Path(source).rglob("*.py"))
            if "__pycache__" not in path.relative_to(source).parts
        ]
    for path, relative in files:
        (folder / relative).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(path, folder / relative)
        shutil.copystat(path, folder / relative)  # the bytecode checks the source's mtime
        os.chmod(folder / relative, 0o644)
    if os.path.isfile(source):
        folder.chmod(0o755)
        return str(folder / files[0][1])
    _compile(folder, inside)
    _readable(folder)
    return str(folder)


_REVEALING = ("__editable__*", "*.pth", "*.egg-link", "*.dist-info/direct_url.json")


@functools.cache
def _revealing_files(root):
    """Files in a site-packages directory (the install's own) that name paths outside it; the
    staged site-packages has none (:func:`staged_site_packages` leaves them out)."""
    dirs = [Path(root), *Path(root).glob("lib/python3*/site-packages")]
    return tuple(
        sorted(
            {str(f) for d in dirs for pattern in _REVEALING for f in d.glob(pattern) if f.is_file()}
        )
    )


@functools.cache
def _empty_file():
    """An empty read-only file to mount over hidden files (a device node would not open there)."""
    fd, path = tempfile.mkstemp(prefix="kinlab-sandbox-empty-")
    os.close(fd)
    os.chmod(path, 0o444)
    atexit.register(os.unlink, path)
    return path


def sandbox_uid() -> int:
    """A fresh unprivileged uid for one sandbox, so its process rlimit counts it alone."""
    return random.randrange(1_000_000, 2_000_000_000)


# --------------------------------------------------------------------------- cgroups


def _cgroup_dirs():
    """Where this process's memory and pids cgroups live, as {controller: directory}, v1 or v2."""
    dirs = {}
    try:
        lines = Path("/proc/self/cgroup").read_text().splitlines()
    except OSError:
        return dirs
    for line in lines:
        _, controllers, path = line.split(":", 2)
        if controllers == "":  # cgroup v2, used only when it is the whole hierarchy
            root = Path("/sys/fs/cgroup")
            if (root / "cgroup.controllers").exists():
                ctl = root / path.lstrip("/") / "cgroup.controllers"
                have = ctl.read_text().split() if ctl.exists() else []
                for c in _CONTROLLERS:
                    if c in have:
                        dirs.setdefault(c, root / path.lstrip("/"))
            continue
        for c in controllers.split(","):
            if c in _CONTROLLERS and Path("/sys/fs/cgroup", c).is_dir():
                dirs[c] = Path("/sys/fs/cgroup", c, path.lstrip("/"))
    return dirs


_CONTROLLERS = ("memory", "pids", "cpu")
_SWEPT: set[Path] = set()


def _sweep(base):
    """Remove empty sandbox cgroups left by graders that were killed (once per process)."""
    for d in set(base.values()) - _SWEPT:
        _SWEPT.add(d)
        for stale in d.glob("kinlab-sandbox-*"):
            pid = stale.name.split("-")[2]
            if pid.isdigit() and not Path(f"/proc/{pid}").exists():
                try:
                    stale.rmdir()  # fails, harmlessly, if a process is still inside
                except OSError:
                    pass


def _cgroup_memory(limits):
    """Memory cap of the whole sandbox: each process may map ``limits.memory``, all 1.5x that."""
    return int(limits.memory * 1.5)


class Cgroup:
    """A private memory + pids (+ cpu, where there is one) cgroup for one sandbox, or nothing when
    the system will not allow it.

    >>> cg = Cgroup.create(Limits())
    >>> cg is None or cg.procs() == []
    True
    >>> cg is None or cg.remove() is None
    True
    """

    def __init__(self, dirs: dict[str, Path]) -> None:
        self.dirs = dirs

    @classmethod
    def create(cls, limits: Limits) -> "Cgroup | None":
        """Make the cgroup and set its limits; ``None`` if either controller is unavailable."""
        base = _cgroup_dirs()
        if not {"memory", "pids"} <= set(base):
            return None
        _sweep(base)
        name = f"kinlab-sandbox-{os.getpid()}-{random.randrange(1 << 30)}"
        made: dict[str, Path] = {}
        try:
            for c, d in base.items():
                path = d / name
                if path not in made.values():
                    path.mkdir()
                made[c] = path
            mem, pids = made["memory"], made["pids"]
            if (mem / "memory.limit_in_bytes").exists():  # v1
                (mem / "memory.limit_in_bytes").write_text(str(_cgroup_memory(limits)))
                swap = mem / "memory.memsw.limit_in_bytes"
                if swap.exists():
                    swap.write_text(str(_cgroup_memory(limits)))
            else:  # v2
                (mem / "memory.max").write_text(str(_cgroup_memory(limits)))
                if (mem / "memory.swap.max").exists():
                    (mem / "memory.swap.max").write_text("0")
            (pids / "pids.max").write_text(str(limits.processes + 4))  # + bwrap and its reaper
            cpu = made.get("cpu")
            if cpu is not None:
                period = 100_000
                quota = str(max(1000, int(limits.cpus * period)))
                if (cpu / "cpu.cfs_quota_us").exists():  # v1
                    (cpu / "cpu.cfs_period_us").write_text(str(period))
                    (cpu / "cpu.cfs_quota_us").write_text(quota)
                else:  # v2
                    (cpu / "cpu.max").write_text(f"{quota} {period}")
        except OSError:
            cls(made).remove()
            return None
        return cls(made)

    def join_files(self) -> list[str]:
        """The ``cgroup.procs`` files a new process writes its pid to."""
        return sorted({str(d / "cgroup.procs") for d in self.dirs.values()})

    def procs(self) -> list[int]:
        """PIDs still in the cgroup."""
        pids: set[int] = set()
        for d in self.dirs.values():
            try:
                pids.update(int(x) for x in (d / "cgroup.procs").read_text().split())
            except OSError:
                pass
        return sorted(pids)

    def throttled(self) -> int | None:
        """How many times the processor quota held the sandbox back, if there is a quota."""
        cpu = self.dirs.get("cpu")
        if cpu is None:
            return None
        try:
            lines = (line.split() for line in (cpu / "cpu.stat").read_text().splitlines())
            stats = {key: value for key, value in lines}
            return int(stats["nr_throttled"])
        except (OSError, ValueError, KeyError):
            return None

    def memory_peak(self) -> int | None:
        """Peak memory use in bytes, if the kernel tells."""
        mem = self.dirs.get("memory")
        if mem is None:
            return None
        for name in ("memory.max_usage_in_bytes", "memory.peak"):
            try:
                return int((mem / name).read_text())
            except (OSError, ValueError):
                continue
        return None

    def kill_all(self) -> int:
        """SIGKILL every process in the cgroup until none is left; returns how many were found."""
        found = 0
        for _ in range(200):
            pids = self.procs()
            if not pids:
                break
            found = max(found, len(pids))
            for pid in pids:
                try:
                    os.kill(pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
            time.sleep(0.005)
        return found

    def remove(self) -> None:
        for d in set(self.dirs.values()):
            for _ in range(100):
                try:
                    d.rmdir()
                    break
                except FileNotFoundError:
                    break
                except OSError:
                    time.sleep(0.01)


# --------------------------------------------------------------------------- the command


def bwrap_command(
    argv: Sequence[str],
    *,
    binds: Iterable[tuple[str, str]] = (),
    limits: Limits = Limits(),
    cwd: str = "/tmp",
) -> list[str]:
    """The bwrap command line that runs ``argv`` in a fresh sandbox.

    ``binds`` are ``(host_path, sandbox_path)`` pairs mounted read-only; Python's own directories
    (:func:`python_roots`) and the system libraries are always there. Without root, where the
    kernel counts processes per user namespace, ``argv`` runs under ``prlimit --nproc``
    (:func:`process_cap`).

    >>> cmd = bwrap_command(["/bin/true"])
    >>> "--unshare-net" in cmd and "--die-with-parent" in cmd
    True
    """
    return _command(argv, binds, limits, cwd, _userns_nproc())


def _command(argv, binds, limits, cwd, nproc_inside):
    cmd = [
        _bwrap(),
        "--unshare-ipc",
        "--unshare-pid",
        "--unshare-net",
        "--unshare-uts",
        "--unshare-cgroup-try",
        "--die-with-parent",
        "--new-session",
        "--clearenv",
    ]
    if os.geteuid() == 0:  # privileged bwrap keeps capabilities: keep only what dropping root needs
        cmd += [
            "--cap-drop",
            "ALL",
            "--cap-add",
            "CAP_SETUID",
            "--cap-add",
            "CAP_SETGID",
            "--cap-add",
            "CAP_KILL",
        ]
    mounts = [(lib, lib) for lib in ("/usr/lib", "/usr/lib64", "/usr/lib32") if os.path.isdir(lib)]
    if nproc_inside:
        argv, extra = _nproc_inside(argv, limits)
        mounts += extra
    hidden = []
    for root, inside in zip(python_roots(), python_paths_inside()):
        mounts.append((root, inside))
        hidden += [inside + f[len(root) :] for f in _revealing_files(root)]
    for src, dst in binds:
        if not os.path.exists(src):
            raise FileNotFoundError(f"sandbox bind source {src} does not exist")
        mounts.append((os.path.realpath(src), dst))
    parents = []  # bwrap would create them 0700: an unprivileged uid could not pass through
    for _, dst in mounts:
        for parent in reversed(Path(dst).parents[:-1]):
            if str(parent) not in parents:
                parents.append(str(parent))
    # the private /tmp first: binds below it (a venv under /tmp) must land on top of it
    cmd += ["--size", str(limits.tmpfs), "--tmpfs", "/tmp", "--chmod", "1777", "/tmp"]
    for parent in parents:
        if parent != "/tmp":
            cmd += ["--perms", "0755", "--dir", parent]
    for link in ("/lib", "/lib64", "/lib32"):
        if os.path.islink(link):
            cmd += ["--symlink", os.readlink(link), link]
        elif os.path.isdir(link):
            mounts.append((link, link))
    for src, dst in mounts:
        cmd += ["--ro-bind", src, dst]
    for dst in hidden:  # after the mounts they sit in
        cmd += ["--ro-bind", _empty_file(), dst]
    cmd += ["--proc", "/proc", "--dev", "/dev", "--remount-ro", "/"]
    env = {
        "HOME": "/tmp",
        "PATH": "/usr/bin:/bin",
        "LANG": "C.UTF-8",
        "PYTHONHASHSEED": "0",
        "PYTHONDONTWRITEBYTECODE": "1",
        "MPLBACKEND": "Agg",
        "MPLCONFIGDIR": "/tmp/.mpl",
        "OPENBLAS_NUM_THREADS": "1",
        "OMP_NUM_THREADS": "1",
        "MKL_NUM_THREADS": "1",
    }
    for k, v in env.items():
        cmd += ["--setenv", k, v]
    cmd += ["--chdir", cwd, "--"]
    return cmd + list(argv)


def _limit_self(limits, cgroup_files, nproc=None):
    """preexec_fn: join the cgroup and set the rlimits (runs in the child before exec)."""
    for f in cgroup_files:
        fd = os.open(f, os.O_WRONLY)
        try:
            os.write(fd, b"0")  # "0" means the writing process
        finally:
            os.close(fd)
    for res, value in _rlimits(limits, nproc):
        resource.setrlimit(res, value)


def _rlimits(limits, nproc=None):
    """The (resource, (soft, hard)) pairs applied to the sandbox; ``nproc`` is the process limit
    of one sandbox at a time (:func:`run_many` without a per-sandbox cap), counted for the uid."""
    cpu = int(limits.cpu)
    pairs = [
        (resource.RLIMIT_CPU, (cpu, cpu + 1)),
        (resource.RLIMIT_AS, (limits.memory, limits.memory)),
        (resource.RLIMIT_FSIZE, (limits.file_size, limits.file_size)),
        (resource.RLIMIT_NOFILE, (limits.open_files, limits.open_files)),
        (resource.RLIMIT_CORE, (0, 0)),
    ]
    if os.geteuid() == 0:  # counted per uid: only useful once the sandbox runs as a uid of its own
        pairs.append((resource.RLIMIT_NPROC, (limits.processes, limits.processes)))
    elif nproc is not None:
        hard = resource.getrlimit(resource.RLIMIT_NPROC)[1]
        if hard != resource.RLIM_INFINITY:
            nproc = min(nproc, hard)
        pairs.append((resource.RLIMIT_NPROC, (nproc, nproc)))
    return pairs


# --------------------------------------------------------------------------- processes

PRLIMIT = "/usr/bin/prlimit"
"""Where util-linux's ``prlimit`` is mounted inside (it sets the process limit, then execs)."""
_LAUNCH = (
    "import os, resource, sys; n = int(sys.argv[1]); "
    "resource.setrlimit(resource.RLIMIT_NPROC, (n, n)); os.execvp(sys.argv[2], sys.argv[2:])"
)


def _nproc_inside(argv, limits):
    """``argv`` behind a launcher that sets ``RLIMIT_NPROC`` inside the sandbox, once bwrap has
    made its user namespace (counted there: this sandbox's processes alone, bwrap's init and the
    command's included), and the mounts the launcher needs: ``prlimit``, or Python where there is
    no ``prlimit``."""
    n = limits.processes + 1
    prlimit = shutil.which("prlimit", path="/usr/bin:/bin")
    if prlimit:
        return [PRLIMIT, f"--nproc={n}:{n}", "--", *argv], [(os.path.realpath(prlimit), PRLIMIT)]
    return [python_path(), "-I", "-S", "-c", _LAUNCH, str(n), *argv], []


def _tasks_of(uid):
    """How many tasks (threads: what ``RLIMIT_NPROC`` counts) of real uid ``uid`` /proc shows."""
    tasks = 0
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/status") as f:
                fields = dict(line.split(":", 1) for line in f if ":" in line)
            if int(fields["Uid"].split()[0]) == uid:
                tasks += int(fields["Threads"])
        except (OSError, KeyError, ValueError):
            continue
    return tasks


_PROBE = (
    inspect.getsource(_tasks_of)
    + """
import resource
n = _tasks_of(os.getuid()) + 1
resource.setrlimit(resource.RLIMIT_NPROC, (n, n))
try:
    pid = os.fork()
except OSError:
    print("per uid")
else:
    if pid == 0:
        os._exit(0)
    os.waitpid(pid, 0)
    print("per user namespace")
"""
)
"""Run in a sandbox: a process limit of the tasks it sees + 1 lets it fork once if the kernel
counts per user namespace (5.15 and later), not if it counts every process of the uid (the
grader and bwrap, outside, are more)."""


@functools.cache
def _userns_nproc() -> bool:
    """Whether a process limit set inside an unprivileged sandbox counts that sandbox alone."""
    if os.geteuid() == 0:
        return False
    cmd = _command(
        [python_path(), "-I", "-S", "-c", "import os\n" + _PROBE], (), Limits(), "/tmp", False
    )
    try:
        done = subprocess.run(cmd, capture_output=True, timeout=30, start_new_session=True)
    except (OSError, subprocess.SubprocessError) as err:
        log.warning("could not test how this kernel counts processes: %s", err)
        return False
    log.debug("the process limit counts %s", done.stdout.decode(errors="replace").strip())
    return done.stdout == b"per user namespace\n"


@functools.cache
def process_cap() -> str | None:
    """What caps the number of processes of one sandbox here, or ``None``:

    - ``"cgroup"``: a pids cgroup of its own (:class:`Cgroup`);
    - ``"uid"`` (root, no cgroup): ``grader.grade.runner`` gives up root for a uid of its own and the
      process rlimit counts that uid (a command that stays root is not capped);
    - ``"user namespace"`` (not root): ``prlimit`` inside, counted in the sandbox's own user
      namespace;
    - ``None`` (not root, no cgroup, a kernel that counts per uid): :func:`run_many` then runs one
      sandbox at a time, each limited to the processes the user has plus ``Limits.processes``.
    """
    if os.geteuid() != 0 and _userns_nproc():
        return "user namespace"
    cg = Cgroup.create(Limits())
    if cg is not None:
        cg.remove()
        return "cgroup"
    return "uid" if os.geteuid() == 0 else None


@functools.cache
def _one_at_a_time() -> None:
    log.warning(
        "no cgroup and not root (and this kernel counts processes per user, not per "
        "sandbox): sandboxes run one at a time, so one submission's processes cannot "
        "starve another's"
    )


# --------------------------------------------------------------------------- running


class _Running:
    """One sandbox in flight: its process, pipes, buffers and deadline."""

    def __init__(self, task, sel):
        self.task = task
        self.limits = task.limits
        self.cgroup = Cgroup.create(task.limits)
        try:
            r_chan, w_chan = os.pipe()
        except OSError as err:
            if self.cgroup:
                self.cgroup.remove()
            raise _Unstarted(err) from err
        argv = [str(w_chan) if a == CHANNEL else a for a in task.argv]
        files = self.cgroup.join_files() if self.cgroup else []
        try:
            cmd = bwrap_command(argv, binds=task.binds, limits=task.limits, cwd=task.cwd)
            nproc = None
            if self.cgroup is None and process_cap() is None:  # one sandbox at a time
                nproc = _tasks_of(os.getuid()) + task.limits.processes + 2  # + bwrap, its init
            self.start = time.monotonic()
            try:
                self.proc = subprocess.Popen(
                    cmd,
                    stdin=subprocess.PIPE,
                    stdout=subprocess.PIPE,
                    stderr=subprocess.PIPE,
                    pass_fds=(w_chan,),
                    start_new_session=True,
                    preexec_fn=lambda: _limit_self(task.limits, files, nproc),
                )
            except (OSError, subprocess.SubprocessError) as err:
                raise _Unstarted(err) from err
        except BaseException:
            os.close(r_chan)
            os.close(w_chan)
            if self.cgroup:
                self.cgroup.remove()
            raise
        os.close(w_chan)
        self.deadline = self.start + task.limits.wall
        self.sel = sel
        self.bufs = {"stdout": bytearray(), "stderr": bytearray(), "channel": bytearray()}
        self.output_bytes = 0
        self.ended = None
        self.pending = memoryview(task.stdin)
        self.open = 0
        for name, fd in (
            ("stdout", self.proc.stdout.fileno()),
            ("stderr", self.proc.stderr.fileno()),
            ("channel", r_chan),
        ):
            os.set_blocking(fd, False)
            sel.register(fd, selectors.EVENT_READ, (self, name))
            self.open += 1
        self.chan_r = r_chan
        self.stdin_fd = self.proc.stdin.fileno()
        os.set_blocking(self.stdin_fd, False)
        if self.pending:
            sel.register(self.stdin_fd, selectors.EVENT_WRITE, (self, "stdin"))
        else:
            self._close_stdin()

    def _close_stdin(self):
        try:
            self.proc.stdin.close()
        except OSError:
            pass

    def on_event(self, name, fd):
        if name == "stdin":
            try:
                n = os.write(fd, self.pending[:65536])
                self.pending = self.pending[n:]
            except (BrokenPipeError, OSError):
                self.pending = self.pending[:0]
            if not self.pending:
                self.sel.unregister(fd)
                self._close_stdin()
            return
        try:
            data = os.read(fd, 65536)
        except BlockingIOError:
            return
        except OSError:
            data = b""
        if not data:
            self.sel.unregister(fd)
            self.open -= 1
            return
        buf = self.bufs[name]
        if name == "channel":
            if len(buf) + len(data) > self.limits.channel:
                self.ended = self.ended or "channel"
            else:
                buf += data
            return
        self.output_bytes += len(data)
        room = KEEP_OUTPUT - len(buf)
        if room > 0:
            buf += data[:room]
        if self.output_bytes > self.limits.output:
            self.ended = self.ended or "output"

    def finished(self, now):
        if self.ended is None and now >= self.deadline:
            self.ended = "timeout"
        if self.ended is not None:
            return True
        return self.open == 0 and self.proc.poll() is not None

    def finish(self):
        """Kill what is left, collect the exit status, release every resource."""
        try:
            os.killpg(self.proc.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
        returncode = self.proc.wait()
        leftovers = self.cgroup.kill_all() if self.cgroup else 0
        for key in list(self.sel.get_map().values()):
            if key.data[0] is self:
                self.sel.unregister(key.fd)
        for f in (self.proc.stdout, self.proc.stderr):
            f.close()
        self._close_stdin()
        os.close(self.chan_r)
        peak = throttled = None
        if self.cgroup:
            peak = self.cgroup.memory_peak()
            throttled = self.cgroup.throttled()
            self.cgroup.remove()
        outcome = Outcome(
            returncode=returncode,
            ended=self.ended or "exited",
            stdout=bytes(self.bufs["stdout"]),
            stderr=bytes(self.bufs["stderr"]),
            channel=bytes(self.bufs["channel"]),
            output_bytes=self.output_bytes,
            wall=time.monotonic() - self.start,
            cgroup=self.cgroup is not None,
            memory_peak=peak,
            leftovers=leftovers,
            cpu_throttled=throttled,
        )
        log.debug(
            "sandbox %r: %s, exit %s, %.2f s, peak memory %s",
            self.task.key,
            outcome.ended,
            returncode,
            outcome.wall,
            peak,
        )  # %r: the key may be an untrusted file name
        return outcome


class _Unstarted(Exception):
    """bwrap could not be started (no pipe, no process: EAGAIN, EMFILE...)."""


def _unstarted(err):
    """The :class:`Outcome` of a sandbox that never started: no code of the task ran."""
    cause = err.__cause__ or err
    reason = f"the sandbox could not be started ({type(cause).__name__}: {cause})"
    return Outcome(
        returncode=-1,
        ended="unstarted",
        stdout=b"",
        stderr=reason.encode(),
        channel=b"",
        output_bytes=0,
        wall=0.0,
        cgroup=False,
    )


@functools.cache
def install_in_home() -> str | None:
    """The Python install's path when it lies in a home folder (pyenv, conda, uv), else ``None``;
    warns once. The install is mounted at its own path, and its own files (the interpreter's
    library search path, its bytecode, ``sysconfig``) name that path, so a submission can read
    the home folder's name: a system Python (``/usr``) or one under ``/opt`` names no one.

    >>> install_in_home() in (None, os.path.realpath(sys.base_prefix))
    True
    """
    prefix = os.path.realpath(sys.base_prefix)
    homes = {os.path.realpath(os.path.expanduser("~")), "/root", "/home"}
    if not any(prefix == h or prefix.startswith(h.rstrip("/") + "/") for h in homes):
        return None
    log.warning(
        "the Python install %s is in a home folder: the sandbox mounts it at that path, "
        "so a submission can read the folder's name (a system Python, or one under /opt, "
        "names no one)",
        prefix,
    )
    return prefix


def run_many(tasks: Iterable[Task], jobs: int | None = None) -> Iterator[tuple[object, Outcome]]:
    """Run tasks in sandboxes, ``jobs`` at a time; yield ``(task.key, Outcome)`` as each finishes.

    Single-threaded: one selector watches every sandbox's pipes, so ``preexec_fn`` is safe.

    A task whose sandbox cannot be started (bwrap's fork or its pipes fail: out of processes or
    files) does not stop the run: its outcome is ``ended="unstarted"``, the reason in ``stderr``
    (the submission never ran: the caller's row is an error to grade again, not a zero), and the
    next task starts once a running one has finished. Where nothing caps one sandbox's processes
    (:func:`process_cap` is ``None``), sandboxes run one at a time, whatever ``jobs`` says.

    >>> tasks = [Task(k, [python_path(), "-I", "-S", "-c", f"print({k})"]) for k in range(3)]
    >>> sorted(o.stdout for _, o in run_many(tasks, jobs=2))  # doctest: +SKIP
    [b'0\\n', b'1\\n', b'2\\n']
    """
    ensure_bwrap()
    install_in_home()
    jobs = max(1, int(jobs or os.cpu_count() or 1))
    if process_cap() is None:
        if jobs > 1:
            _one_at_a_time()
        jobs = 1
    queue = iter(tasks)
    running: list[_Running] = []
    with selectors.DefaultSelector() as sel:
        exhausted = False
        while True:
            failed = False
            while not exhausted and not failed and len(running) < jobs:
                task = next(queue, None)
                if task is None:
                    exhausted = True
                    break
                try:
                    running.append(_Running(task, sel))
                except _Unstarted as err:
                    outcome = _unstarted(err)
                    log.warning("sandbox %r: %s", task.key, outcome.stderr.decode())
                    yield task.key, outcome
                    failed = bool(running)  # try the next one once a running sandbox is done
            if not running:
                if exhausted:
                    return
                continue
            now = time.monotonic()
            timeout = max(0.0, min(r.deadline for r in running) - now)
            if all(r.open == 0 for r in running):
                timeout = min(timeout, 0.01)  # only waiting for exits: poll them
            for key, _ in sel.select(min(timeout, 0.5)):
                owner, name = key.data
                owner.on_event(name, key.fd)
            now = time.monotonic()
            for r in [r for r in running if r.finished(now)]:
                running.remove(r)
                yield r.task.key, r.finish()


def run(
    argv: Sequence[str],
    stdin: bytes = b"",
    *,
    binds: Iterable[tuple[str, str]] = (),
    limits: Limits = Limits(),
    cwd: str = "/tmp",
) -> Outcome:
    """Run one command in a sandbox and return its :class:`Outcome` (see the module example)."""
    [(_, outcome)] = list(run_many([Task(None, list(argv), stdin, tuple(binds), limits, cwd)], 1))
    return outcome


def describe() -> str:
    """One line saying which isolation this machine gives (for reports and the benchmark)."""
    cg = Cgroup.create(Limits())
    if cg:
        cg.remove()
    root = os.geteuid() == 0
    cap = process_cap()
    nproc = (
        ", nproc"
        if root
        else {
            "user namespace": ", nproc (per user namespace)",
            None: ", nproc (one sandbox at a time)",
        }.get(cap, "")
    )
    parts = [
        f"bubblewrap {ensure_bwrap()}",
        "namespaces: mount, pid, net, ipc, uts",
        "rlimits: cpu, as, fsize, nofile" + nproc,
        (f"cgroup: {' + '.join(sorted(cg.dirs))}" if cg else "cgroup: unavailable (rlimits only)"),
        "root dropped inside" if root else "unprivileged user namespace",
    ]
    return "; ".join(parts)
