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

Site-packages directories are mounted under ``/opt/python/`` (:func:`python_paths_inside`), not
at their own paths, and the files that name where editable installs live (``__editable__*``,
``*.pth``, ``*.egg-link``, ``direct_url.json``) are hidden: nothing inside shows where the
instructor's checkout is.

The parent enforces a wall-clock timeout and an output cap and, when the run ends for any reason,
kills the sandbox's process group and every process left in its cgroup; ``--unshare-pid`` makes
the sandbox's PID 1 (bwrap's reaper) take every orphan and daemon down with it.

When bwrap runs as root it keeps capabilities, so the sandbox drops all but ``CAP_SETUID``,
``CAP_SETGID`` and ``CAP_KILL``: the program inside must give up root itself before it runs
anything untrusted (``grader.runner`` does, to a uid of its own from :func:`sandbox_uid`, so the
process rlimit counts that sandbox alone). Without root, bwrap uses an unprivileged user
namespace, and the process rlimit is left alone (it would count every process of the user).

>>> limits = Limits(wall=5)
>>> outcome = run([python_path(), "-I", "-S", "-c", "print(6 * 7)"],
...               limits=limits)  # doctest: +SKIP
>>> outcome.stdout, outcome.returncode  # doctest: +SKIP
(b'42\\n', 0)
"""

import atexit
import functools
import logging
import os
import random
import resource
import selectors
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from . import system

log = logging.getLogger(__name__)

BWRAP = system.BUBBLEWRAP.path
CHANNEL = "{channel}"
"""Placeholder in a task's argv for the number of the result channel's file descriptor: the
sandbox writes its report there (a pipe that is neither stdout nor stderr)."""
KEEP_OUTPUT = 64 * 1024
"""Bytes of stdout and of stderr kept for the report (reading goes on up to ``Limits.output``)."""


@dataclass(frozen=True)
class Limits:
    """Resource limits of one sandbox run (seconds, bytes, counts).

    >>> Limits(wall=10).cpu
    60
    """

    wall: float = 60.0
    cpu: int = 60
    memory: int = 1 << 30
    processes: int = 32
    file_size: int = 16 << 20
    open_files: int = 64
    tmpfs: int = 64 << 20
    output: int = 1 << 20
    channel: int = 16 << 20
    cpus: float = 1.0

    def __post_init__(self):
        for name in ("wall", "cpu", "memory", "processes", "file_size", "open_files", "tmpfs",
                     "output", "channel", "cpus"):
            value = getattr(self, name)
            if not isinstance(value, (int, float)) or not value > 0:
                raise ValueError(f"Limits.{name} must be a positive number, got {value!r}")


@dataclass
class Outcome:
    """What came out of one run: exit status, captured output, the result channel, and why it ended.

    ``returncode`` is negative (``-signal``) when the process was killed by a signal.
    ``ended`` is ``"exited"``, ``"timeout"``, ``"output"`` (stdout/stderr over the cap) or
    ``"channel"`` (result channel over the cap).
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


def python_roots() -> list[str]:
    """Directories the sandbox needs for Python: the install prefix and sys.path's site-packages.

    >>> python_roots()[0] == os.path.realpath(sys.base_prefix)
    True
    """
    roots = [os.path.realpath(sys.base_prefix)]
    for p in sys.path:
        if os.path.basename(p) in ("site-packages", "dist-packages") and os.path.isdir(p):
            real = os.path.realpath(p)
            if not any(real == r or real.startswith(r + os.sep) for r in roots):
                roots.append(real)
    return roots


def python_paths_inside() -> list[str]:
    """Where :func:`python_roots` are seen inside the sandbox: the install prefix at its own path,
    each site-packages directory as ``/opt/python/site-packages-<k>``.

    >>> python_paths_inside()[1:2] in ([], ["/opt/python/site-packages-1"])
    True
    """
    roots = python_roots()
    return roots[:1] + [f"/opt/python/site-packages-{k}" for k in range(1, len(roots))]


_REVEALING = ("__editable__*", "*.pth", "*.egg-link", "*.dist-info/direct_url.json")


@functools.cache
def _revealing_files(root):
    """Files in a site-packages directory (or the install's own) that name paths outside it."""
    dirs = [Path(root), *Path(root).glob("lib/python3*/site-packages")]
    return tuple(sorted({str(f) for d in dirs for pattern in _REVEALING for f in d.glob(pattern)
                         if f.is_file()}))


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
                ctl = (root / path.lstrip("/") / "cgroup.controllers")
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

def bwrap_command(argv: Sequence[str], *, binds: Iterable[tuple[str, str]] = (),
                  limits: Limits = Limits(), cwd: str = "/tmp") -> list[str]:
    """The bwrap command line that runs ``argv`` in a fresh sandbox.

    ``binds`` are ``(host_path, sandbox_path)`` pairs mounted read-only; Python's own directories
    (:func:`python_roots`) and the system libraries are always there.

    >>> cmd = bwrap_command(["/bin/true"])
    >>> "--unshare-net" in cmd and "--die-with-parent" in cmd
    True
    """
    cmd = [_bwrap(), "--unshare-ipc", "--unshare-pid", "--unshare-net", "--unshare-uts",
           "--unshare-cgroup-try", "--die-with-parent", "--new-session", "--clearenv"]
    if os.geteuid() == 0:  # privileged bwrap keeps capabilities: keep only what dropping root needs
        cmd += ["--cap-drop", "ALL", "--cap-add", "CAP_SETUID", "--cap-add", "CAP_SETGID",
                "--cap-add", "CAP_KILL"]
    mounts = [(lib, lib) for lib in ("/usr/lib", "/usr/lib64", "/usr/lib32") if os.path.isdir(lib)]
    hidden = []
    for root, inside in zip(python_roots(), python_paths_inside()):
        mounts.append((root, inside))
        hidden += [inside + f[len(root):] for f in _revealing_files(root)]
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
    env = {"HOME": "/tmp", "PATH": "/usr/bin:/bin", "LANG": "C.UTF-8", "PYTHONHASHSEED": "0",
           "PYTHONDONTWRITEBYTECODE": "1", "MPLBACKEND": "Agg", "MPLCONFIGDIR": "/tmp/.mpl",
           "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    for k, v in env.items():
        cmd += ["--setenv", k, v]
    cmd += ["--chdir", cwd, "--"]
    return cmd + list(argv)


def _limit_self(limits, cgroup_files):
    """preexec_fn: join the cgroup and set the rlimits (runs in the child before exec)."""
    for f in cgroup_files:
        fd = os.open(f, os.O_WRONLY)
        try:
            os.write(fd, b"0")  # "0" means the writing process
        finally:
            os.close(fd)
    for res, value in _rlimits(limits):
        resource.setrlimit(res, value)


def _rlimits(limits):
    """The (resource, (soft, hard)) pairs applied to the sandbox."""
    cpu = int(limits.cpu)
    pairs = [(resource.RLIMIT_CPU, (cpu, cpu + 1)),
             (resource.RLIMIT_AS, (limits.memory, limits.memory)),
             (resource.RLIMIT_FSIZE, (limits.file_size, limits.file_size)),
             (resource.RLIMIT_NOFILE, (limits.open_files, limits.open_files)),
             (resource.RLIMIT_CORE, (0, 0))]
    if os.geteuid() == 0:  # counted per uid: only useful once the sandbox runs as a uid of its own
        pairs.append((resource.RLIMIT_NPROC, (limits.processes, limits.processes)))
    return pairs


# --------------------------------------------------------------------------- running

class _Running:
    """One sandbox in flight: its process, pipes, buffers and deadline."""

    def __init__(self, task, sel):
        self.task = task
        self.limits = task.limits
        self.cgroup = Cgroup.create(task.limits)
        r_chan, w_chan = os.pipe()
        argv = [str(w_chan) if a == CHANNEL else a for a in task.argv]
        cmd = bwrap_command(argv, binds=task.binds, limits=task.limits, cwd=task.cwd)
        files = self.cgroup.join_files() if self.cgroup else []
        self.start = time.monotonic()
        try:
            self.proc = subprocess.Popen(
                cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                pass_fds=(w_chan,), start_new_session=True,
                preexec_fn=lambda: _limit_self(task.limits, files))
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
        for name, fd in (("stdout", self.proc.stdout.fileno()),
                         ("stderr", self.proc.stderr.fileno()), ("channel", r_chan)):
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
        outcome = Outcome(returncode=returncode, ended=self.ended or "exited",
                          stdout=bytes(self.bufs["stdout"]), stderr=bytes(self.bufs["stderr"]),
                          channel=bytes(self.bufs["channel"]), output_bytes=self.output_bytes,
                          wall=time.monotonic() - self.start, cgroup=self.cgroup is not None,
                          memory_peak=peak, leftovers=leftovers, cpu_throttled=throttled)
        log.debug("sandbox %r: %s, exit %s, %.2f s, peak memory %s", self.task.key, outcome.ended,
                  returncode, outcome.wall, peak)  # %r: the key may be an untrusted file name
        return outcome


def run_many(tasks: Iterable[Task], jobs: int | None = None) -> Iterator[tuple[object, Outcome]]:
    """Run tasks in sandboxes, ``jobs`` at a time; yield ``(task.key, Outcome)`` as each finishes.

    Single-threaded: one selector watches every sandbox's pipes, so ``preexec_fn`` is safe.

    >>> tasks = [Task(k, [python_path(), "-I", "-S", "-c", f"print({k})"]) for k in range(3)]
    >>> sorted(o.stdout for _, o in run_many(tasks, jobs=2))  # doctest: +SKIP
    [b'0\\n', b'1\\n', b'2\\n']
    """
    ensure_bwrap()
    jobs = max(1, int(jobs or os.cpu_count() or 1))
    queue = iter(tasks)
    running: list[_Running] = []
    with selectors.DefaultSelector() as sel:
        exhausted = False
        while True:
            while not exhausted and len(running) < jobs:
                task = next(queue, None)
                if task is None:
                    exhausted = True
                else:
                    running.append(_Running(task, sel))
            if not running:
                return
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


def run(argv: Sequence[str], stdin: bytes = b"", *, binds: Iterable[tuple[str, str]] = (),
        limits: Limits = Limits(), cwd: str = "/tmp") -> Outcome:
    """Run one command in a sandbox and return its :class:`Outcome` (see the module example)."""
    [(_, outcome)] = list(run_many([Task(None, list(argv), stdin, tuple(binds), limits, cwd)], 1))
    return outcome


def describe() -> str:
    """One line saying which isolation this machine gives (for reports and the benchmark)."""
    cg = Cgroup.create(Limits())
    if cg:
        cg.remove()
    root = os.geteuid() == 0
    parts = [f"bubblewrap {ensure_bwrap()}", "namespaces: mount, pid, net, ipc, uts",
             "rlimits: cpu, as, fsize, nofile" + (", nproc" if root else " (no nproc: not root)"),
             (f"cgroup: {' + '.join(sorted(cg.dirs))}" if cg else
              "cgroup: unavailable (rlimits only)"),
             "root dropped inside" if root else "unprivileged user namespace"]
    return "; ".join(parts)
