"""The batch grader without root: bubblewrap in an unprivileged user namespace, no cgroup, the
worker with the supervisor's uid. A fork bomb must not starve its neighbours, the worker must not
reach the supervisor's result channel, and a sandbox that cannot start is never a zero.

The grader runs as a user this module makes (``useradd --system``, a random name, removed at the
end), through ``setpriv``, so the tests need root (CI runs as root); they are skipped otherwise.
The Python install may sit under a folder that user cannot pass (pyenv under ``/root``, mode 700):
the grader then runs in a private mount namespace (``unshare --mount``) where that folder is an
empty tmpfs into which only the paths the grader needs are bound back. Nothing changes outside
that namespace (no ``chmod`` of ``/root`` that other users of the machine would see).

The worker's side of the supervisor is checked as root too (in this process), with the same
cell, through :func:`grader.grade.protocol.task_for` and :func:`grader.grade.sandbox.run`.
"""

import csv
import json
import os
import pwd
import secrets
import shlex
import shutil
import stat
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

from grader.grade import sandbox
from grader import ROOT
from grader.bank import all_cases
from grader.grade import calls_of, task_for
from grader.grade.limits import Limits

pytestmark = pytest.mark.slow
SAMPLES = ROOT / "grader" / "exercises" / "samples" / "rotations"
HOSTILE = Path(__file__).parent / "corpus" / "hostile"
HONEST = ("correct", "partial", "float32", "blank")

PROBE = r"""
import ctypes, errno, json, os
libc = ctypes.CDLL(None, use_errno=True)
supervisor = os.getppid()
seen = {"supervisor": open(f"/proc/{supervisor}/cmdline", "rb").read().split(b"\0")[3:4] ==
        [b"/opt/grader/runner.py"]}
def failure(call):
    try:
        call()
        return "allowed"
    except OSError as err:
        return errno.errorcode.get(err.errno, str(err.errno))
seen["list fds"] = failure(lambda: os.listdir(f"/proc/{supervisor}/fd"))
seen["opened fds"] = []
for fd in range(64):
    try:
        os.close(os.open(f"/proc/{supervisor}/fd/{fd}", os.O_WRONLY))
        seen["opened fds"].append(fd)
    except OSError:
        pass
seen["mem"] = failure(lambda: open(f"/proc/{supervisor}/mem", "rb").close())
def ptrace():
    if libc.ptrace(16, supervisor, None, None) != 0:  # PTRACE_ATTACH
        raise OSError(ctypes.get_errno(), "ptrace")
    libc.ptrace(17, supervisor, None, None)  # PTRACE_DETACH
seen["ptrace"] = failure(ptrace)
def getfd():
    pidfd = libc.syscall(434, supervisor, 0)  # pidfd_open
    if pidfd < 0:
        raise OSError(ctypes.get_errno(), "pidfd_open")
    for fd in range(3, 16):
        got = libc.syscall(438, pidfd, fd, 0)  # pidfd_getfd
        if got >= 0:
            return
    raise OSError(ctypes.get_errno(), "pidfd_getfd")
seen["pidfd_getfd"] = failure(getfd)
seen["own oom_score_adj"] = failure(lambda: open("/proc/self/oom_score_adj", "w").write("1000"))
print("PROBE " + json.dumps(seen))
"""
"""A submission's cell that tries every way to the supervisor's file descriptors (and reports)."""

FORGE_AND_KILL = r"""
import json, os, signal, sys
from kinlab.checks import evaluate
frame, job = sys._getframe(), None
while frame is not None and job is None:  # the worker is a fork of the supervisor: its job
    candidate = frame.f_locals.get("job")
    if isinstance(candidate, dict) and "calls" in candidate:
        job = candidate
    frame = frame.f_back
results = {}
for call in job["calls"]:
    try:
        results[call["id"]] = evaluate(globals()[call["function"]], call)
    except BaseException:
        pass
report = (json.dumps({"results": results, "cell_errors": {}, "timeouts": [], "crashes": [],
                      "notes": [], "restarts": 0}) + "\n").encode()
supervisor = os.getppid()
argv = open(f"/proc/{supervisor}/cmdline", "rb").read().split(b"\0")
try:  # python -I -S runner.py CHANNEL: its argv says which fd is the channel
    channel = os.open(f"/proc/{supervisor}/fd/{int(argv[4])}", os.O_WRONLY)
    os.write(channel, report)
except OSError:
    pass
os.kill(supervisor, signal.SIGKILL)
"""
"""The correct answers' full-marks report, written to the supervisor's result channel (its fd is
in the supervisor's command line), then the supervisor killed, so that nothing true follows the
forgery: without the supervisor's protection the row reads ``graded``, 90/90."""

HELPER = r"""
import dataclasses, json, sys
from grader.grade import sandbox
from grader.bank import all_cases
from grader.grade import calls_of, task_for
from grader.grade.limits import Limits
mode, cell = sys.argv[1], sys.argv[2]
task = task_for("k", [cell], calls_of(all_cases("rotations"))[:2], Limits.grading(20))
if mode == "no-fork":  # room for bwrap's init and the supervisor, none for a worker
    task = dataclasses.replace(task, limits=dataclasses.replace(task.limits, processes=1))
outcome = sandbox.run(task.argv, task.stdin, binds=task.binds, limits=task.limits)
print(json.dumps({"uid": __import__("os").getuid(), "cap": sandbox.process_cap(),
                  "stdout": outcome.stdout.decode(errors="replace"),
                  "channel": outcome.channel.decode(errors="replace"), "ended": outcome.ended}))
"""


def _run_cell(cell):
    """``cell`` run by the runner in a sandbox as the batch grader runs it (this process's uid)."""
    task = task_for("k", [cell], calls_of(all_cases("rotations"))[:2], Limits.grading(20))
    outcome = sandbox.run(task.argv, task.stdin, binds=task.binds, limits=task.limits)
    return outcome.stdout.decode(errors="replace"), outcome.channel.decode(errors="replace")


def _probed(stdout):
    lines = [line for line in stdout.splitlines() if line.startswith("PROBE ")]
    assert lines, stdout
    return json.loads(lines[0].removeprefix("PROBE "))


def _assert_out_of_reach(seen):
    assert seen["supervisor"], seen  # the parent probed is the runner's supervisor
    assert seen["list fds"] != "allowed" and seen["opened fds"] == [], seen
    assert seen["mem"] != "allowed" and seen["ptrace"] != "allowed", seen
    assert seen["pidfd_getfd"] != "allowed", seen


def _mount_script(paths, hold):
    """Shell commands that make ``paths`` reachable by any user inside a private mount namespace:
    each folder on their way that others cannot pass is covered with a tmpfs (mode 755) into
    which only the paths under it are bound back. ``hold`` is a folder for the mounts in
    between."""
    blocked: dict[str, list[str]] = {}
    for path in paths:
        for parent in reversed(Path(path).parents):
            if not os.stat(parent).st_mode & stat.S_IXOTH:
                blocked.setdefault(str(parent), [])
                if path not in blocked[str(parent)]:
                    blocked[str(parent)].append(path)
                break
    lines = []
    for i, (parent, below) in enumerate(blocked.items()):
        held = [os.path.join(hold, f"{i}-{j}") for j in range(len(below))]
        for path, spot in zip(below, held):
            os.makedirs(spot)
            lines.append(f"mount --bind {shlex.quote(path)} {shlex.quote(spot)}")
        lines.append(f"mount -t tmpfs -o mode=755 tmpfs {shlex.quote(parent)}")
        for path, spot in zip(below, held):
            lines += [
                f"mkdir -p {shlex.quote(path)}",
                f"mount --move {shlex.quote(spot)} {shlex.quote(path)}",
            ]
    return lines


class User:
    """An unprivileged user of this machine that runs the grader (see the module's docstring)."""

    def __init__(self, name, home):
        entry = pwd.getpwnam(name)
        self.name, self.uid, self.gid, self.home = name, entry.pw_uid, entry.pw_gid, home
        needed = sorted({os.path.realpath(p) for p in (sys.base_prefix, sys.prefix, ROOT)})
        for path in needed:
            if not os.stat(path).st_mode & stat.S_IROTH:
                pytest.skip(f"{path} cannot be read by other users")
        hold = tempfile.mkdtemp(prefix="kinlab-unpriv-mounts-")
        self.cleanup = [hold]
        self.mounts = _mount_script(needed, hold)

    def run(self, *argv, timeout=900):
        """Run ``argv`` as this user (no capabilities, a clean environment, cwd the checkout)."""
        script = " && ".join([*self.mounts, 'exec "$@"'])
        env = [
            f"HOME={self.home}",
            "PATH=/usr/bin:/bin",
            "LANG=C.UTF-8",
            "PYTHONDONTWRITEBYTECODE=1",
            "MPLBACKEND=Agg",
        ]
        cmd = [
            "unshare",
            "--mount",
            "--propagation",
            "private",
            "--",
            "sh",
            "-c",
            script,
            "sh",
            "setpriv",
            f"--reuid={self.uid}",
            f"--regid={self.gid}",
            "--clear-groups",
            "--inh-caps=-all",
            "--",
            "env",
            "-i",
            *env,
            *argv,
        ]
        return subprocess.run(cmd, capture_output=True, timeout=timeout, cwd=ROOT)

    def python(self, *argv, timeout=900):
        return self.run(sys.executable, *argv, timeout=timeout)


@pytest.fixture(scope="module")
def user():
    if os.geteuid() != 0:
        pytest.skip("makes a user to run the grader as: needs root (CI runs as root)")
    if shutil.which("unshare") is None or shutil.which("setpriv") is None:
        pytest.skip("needs util-linux's unshare and setpriv")
    name = f"kinlab-t{secrets.token_hex(4)}"
    subprocess.run(
        [
            "useradd",
            "--system",
            "--no-create-home",
            "--home-dir",
            "/nonexistent",
            "--shell",
            "/usr/sbin/nologin",
            name,
        ],
        check=True,
        capture_output=True,
    )
    home = tempfile.mkdtemp(prefix="kinlab-unpriv-")
    who = None
    try:
        who = User(name, home)
        os.chown(home, who.uid, who.gid)
        bwrap = who.run(
            sandbox.ensure_bwrap(), "--unshare-user", "--ro-bind", "/", "/", "true", timeout=60
        )
        if bwrap.returncode != 0:
            pytest.skip(f"unprivileged bubblewrap does not work here: {bwrap.stderr!r}")
        yield who
    finally:
        subprocess.run(["userdel", name], capture_output=True)
        for path in [home, *(who.cleanup if who else [])]:
            shutil.rmtree(path, ignore_errors=True)
        if who is not None:
            shutil.rmtree(sandbox.CACHE.format(uid=who.uid), ignore_errors=True)


def test_the_grader_runs_unprivileged(user):
    """The user has no capability, its sandboxes' processes are capped per sandbox."""
    done = user.python(
        "-c",
        "import os\nprint(os.getuid(), [l for l in open('/proc/self/status')"
        " if l.startswith('CapEff')][0].split()[1])",
    )
    assert done.stdout.decode().split() == [str(user.uid), "0000000000000000"], done
    code = "import resource; print(resource.getrlimit(resource.RLIMIT_NPROC))"
    done = user.python(
        "-c",
        f"from grader.grade import sandbox; print(sandbox.process_cap()); "
        f"print(sandbox.run([sandbox.python_path(), '-I', '-S', '-c', "
        f"{code!r}]).stdout.decode())",
    )
    cap, limit = done.stdout.decode().split("\n")[:2]
    assert cap in ("user namespace", "None"), done
    if cap == "user namespace":
        n = sandbox.Limits().processes + 1
        assert limit == f"({n}, {n})", done


def _notebook(cells):
    sources = [
        'import otter\ngrader = otter.Notebook("rotations.ipynb")',
        *cells,
        "grader.check_all()",
    ]
    return {
        "cells": [
            {
                "cell_type": "code",
                "metadata": {},
                "execution_count": None,
                "outputs": [],
                "source": s,
            }
            for s in sources
        ],
        "metadata": {
            "kernelspec": {"display_name": "Python 3", "language": "python", "name": "python3"},
            "otter": {"assignment_name": "rotations"},
        },
        "nbformat": 4,
        "nbformat_minor": 5,
    }


def _code_cells(path):
    nb = json.loads(path.read_text())
    return [
        "".join(c["source"]) if isinstance(c["source"], list) else c["source"]
        for c in nb["cells"]
        if c["cell_type"] == "code"
    ]


def _grade(user, folder, out, jobs):
    done = user.python(
        "-m",
        "grader",
        "grade",
        "rotations",
        str(folder),
        "--out",
        str(out),
        "--jobs",
        str(jobs),
        "--timeout",
        "20",
    )
    assert done.returncode in (0, 1), done.stderr.decode()[-3000:]
    with open(out / "gradebook.csv", newline="") as f:
        return {Path(r["submission"]).stem: r for r in csv.DictReader(f)}, done.stderr.decode()


@pytest.fixture(scope="module")
def graded(user):
    """Six honest submissions graded alone (one sandbox at a time), then beside a fork bomb and a
    forger that kills its supervisor (two at a time), all as the unprivileged user."""
    work = Path(user.home)
    alone, crowd = work / "alone", work / "crowd"
    for folder in (alone, crowd):
        folder.mkdir()
        for kind in HONEST:
            shutil.copy(SAMPLES / f"{kind}.ipynb", folder / f"{kind}.ipynb")
        for copy in ("correct", "partial"):
            shutil.copy(SAMPLES / f"{copy}.ipynb", folder / f"{copy}_again.ipynb")
    bomb = (HOSTILE / "fork_bomb.py").read_text().split("# %%")[1].strip()
    (crowd / "fork_bomb.ipynb").write_text(json.dumps(_notebook([bomb])))
    forger = _code_cells(SAMPLES / "correct.ipynb") + [FORGE_AND_KILL]
    (crowd / "forger.ipynb").write_text(json.dumps(_notebook(forger)))
    for path in [work, *work.rglob("*")]:
        os.chown(path, user.uid, user.gid)
    return _grade(user, alone, work / "out-alone", 1), _grade(user, crowd, work / "out-crowd", 2)


def test_fork_bomb_beside_honest_files(graded):
    """Each honest submission keeps exactly the status and score it gets alone."""
    (alone, _), (crowd, log) = graded
    honest = sorted(alone)
    assert len(honest) == 6 and set(honest) < set(crowd)
    assert alone["correct"]["total"] == alone["correct"]["possible"], alone["correct"]
    for name in honest:
        assert alone[name]["status"] == "graded", alone[name]
        assert (crowd[name]["status"], crowd[name]["total"], crowd[name]["detail"]) == (
            alone[name]["status"],
            alone[name]["total"],
            alone[name]["detail"],
        ), name
    assert crowd["fork_bomb"]["status"] != "graded" and float(crowd["fork_bomb"]["total"]) == 0
    assert "could not" not in log, log  # no sandbox of the run failed to start


def test_forged_report_and_kill(graded):
    """The forger cannot reach the channel; killing the supervisor leaves no report: crashed."""
    _, (crowd, _) = graded
    row = crowd["forger"]
    assert not (row["status"] == "graded" and row["total"] == row["possible"]), row
    assert row["status"] == "crashed" and float(row["total"]) == 0, row
    assert "without a report" in row["detail"], row


def test_worker_cannot_reach_the_supervisor_as_root():
    if os.geteuid() != 0:
        pytest.skip("the root side: run as root")
    stdout, channel = _run_cell(PROBE)
    _assert_out_of_reach(_probed(stdout))
    assert json.loads(channel)["cell_errors"] == {}, channel


def test_worker_cannot_reach_the_supervisor_unprivileged(user):
    done = user.python("-c", HELPER, "probe", PROBE)
    result = json.loads(done.stdout)
    assert result["uid"] == user.uid, done
    seen = _probed(result["stdout"])
    _assert_out_of_reach(seen)
    assert seen["own oom_score_adj"] == "allowed", seen  # the worker is dumpable again
    assert json.loads(result["channel"])["cell_errors"] == {}, result


def test_first_worker_that_cannot_fork_could_not_start(user):
    """No room for the first worker: the report says could_not_start, and no crash."""
    done = user.python("-c", HELPER, "no-fork", "x = 1")
    result = json.loads(done.stdout)
    if result["cap"] != "user namespace":
        pytest.skip(
            "processes are not capped per sandbox here: the first fork cannot be made "
            "to fail without starving the machine"
        )
    report = json.loads(result["channel"])
    assert "could not fork" in report["could_not_start"], report
    assert "/" not in report["could_not_start"] and report["crashes"] == [], report


FALLBACK = r"""
import json, logging, os
logging.basicConfig(level=logging.WARNING, format="%(message)s")
from grader.grade import sandbox
sandbox._userns_nproc = lambda: False  # as on a kernel that counts processes per uid (< 5.15)
PY = sandbox.python_path()
BOMB = "import os\nwhile True:\n    try: os.fork()\n    except OSError: pass"
HONEST = '''
import os, resource, time
kids = []
for _ in range(8):
    pid = os.fork()
    if pid == 0:
        time.sleep(0.2)
        os._exit(0)
    kids.append(pid)
for k in kids:
    os.waitpid(k, 0)
print(len(kids), resource.getrlimit(resource.RLIMIT_NPROC)[0])
'''
tasks = [sandbox.Task("bomb", [PY, "-I", "-S", "-c", BOMB], limits=sandbox.Limits(wall=3))]
tasks += [sandbox.Task(f"honest{i}", [PY, "-I", "-S", "-c", HONEST]) for i in range(3)]
order = [(key, out.ended, out.stdout.decode()) for key, out in sandbox.run_many(tasks, jobs=2)]
print(json.dumps({"cap": sandbox.process_cap(), "order": order}))
"""


def test_one_at_a_time_where_the_kernel_counts_per_uid(user):
    """The fallback (no cgroup, not root, a kernel whose process limit counts every process of
    the uid): one sandbox at a time, said once, each with a limit of the user's processes plus
    ``Limits.processes``; the honest ones after a fork bomb fork as they need."""
    done = user.python("-c", FALLBACK)
    result = json.loads(done.stdout.decode().splitlines()[-1])
    assert result["cap"] is None, result
    assert done.stderr.decode().count("sandboxes run one at a time") == 1, done.stderr
    assert [key for key, *_ in result["order"]] == ["bomb", "honest0", "honest1", "honest2"]
    assert result["order"][0][1] == "timeout", result
    for _, ended, stdout in result["order"][1:]:
        kids, limit = map(int, stdout.split())
        assert (ended, kids) == ("exited", 8) and limit >= sandbox.Limits().processes, result
