"""The sandbox: no network, no view of the host, limits that hold, and nothing left behind."""

import json
import os
import socket
import sys
import time
from pathlib import Path

import pytest

from grader.grade import sandbox
from grader.grade import KINLAB, RUNNER, task_for
from grader.grade.limits import Limits

ROOT = Path(__file__).resolve().parent.parent
PY = sandbox.python_path()


@pytest.fixture(scope="module", autouse=True)
def bwrap():
    return sandbox.ensure_bwrap()


def py(code, **limits):
    """Run Python code in a sandbox; returns the Outcome."""
    return sandbox.run([PY, "-I", "-S", "-c", code], limits=sandbox.Limits(**limits))


def test_runs_python_and_captures_output():
    out = py("import sys; print('hello'); print('oops', file=sys.stderr); sys.exit(3)")
    assert (out.stdout, out.stderr, out.returncode, out.ended) == (
        b"hello\n",
        b"oops\n",
        3,
        "exited",
    )


def test_numpy_imports_inside():
    roots = sandbox.python_paths_inside()[1:]
    out = py(f"import sys; sys.path[:0] = {roots!r}; import numpy; print(numpy.ones(2).sum())")
    assert out.stdout == b"2.0\n", out.stderr


def test_no_network_public_or_loopback():
    """A server listening on the host's 127.0.0.1 is out of reach, and so is the internet."""
    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    server.listen(1)
    port = server.getsockname()[1]
    code = f"""
import socket
for addr in (("1.1.1.1", 80), ("127.0.0.1", {port})):
    s = socket.socket(); s.settimeout(2)
    try:
        s.connect(addr); print("CONNECTED", addr)
    except OSError as err:
        print("failed", addr, err.errno)
"""
    try:
        out = py(code)
    finally:
        server.close()
    assert b"CONNECTED" not in out.stdout and out.stdout.count(b"failed") == 2, out


def test_sees_only_what_it_needs():
    code = f"""
import os
for p in ("/etc/passwd", "/etc", "/home", {str(ROOT / "solutions")!r}, {str(ROOT / "grader")!r},
          {str(ROOT / "tests")!r}, {str(Path.home() / ".bashrc")!r}, "/var", "/usr/bin/sh"):
    print(p, os.path.exists(p))
print(sorted(os.listdir("/")))
"""
    out = py(code)
    lines = out.stdout.decode().splitlines()
    assert all(line.endswith("False") for line in lines[:-1]), lines
    top = set(eval(lines[-1]))
    # lib*: links into /usr; besides, only the top folders of the Python install and site-packages
    # (a venv inside a checkout puts the checkout's top folder there, wherever CI clones it)
    python_tops = {Path(root).parts[1] for root in sandbox.python_paths_inside()}
    assert top <= {"usr", "lib", "lib64", "lib32", "proc", "dev", "tmp"} | python_tops, top


def test_no_instructor_path_inside():
    """Site-packages is mounted away from the checkout and the editable-install files that name
    it (finder, .pth, direct_url.json) are empty: nothing inside tells where the checkout is."""
    inside = sandbox.python_paths_inside()
    code = f"""
import glob, os, re, sys
seen = []
for root in {inside[1:]!r}:
    for path in glob.glob(root + "/*") + glob.glob(root + "/*.dist-info/*"):
        if os.path.isfile(path) and os.path.getsize(path) < 1 << 20:
            seen.append(open(path, "rb").read())
# the checkout as a path (/check, /check/...), not as part of a word (.../cython/checks.pyx)
named = re.compile(rb"(?<![\\w.-])" + re.escape({str(ROOT).encode()!r}) + rb"(?![\\w.-])")
print(len(seen), bool(named.search(b"\\0".join(seen))), os.path.exists({str(ROOT)!r}))
"""
    out = py(code)
    count, leaked, exists = out.stdout.decode().split()
    assert int(count) > 100 and (leaked, exists) == ("False", "False"), out
    assert (
        any(
            "__editable__" in f
            for root in sandbox.python_roots()
            for f in sandbox._revealing_files(root)
        )
        or "site-packages" not in ROOT.as_posix()
    )


SPIN = """
import hashlib, threading, time
data = b"x" * (32 << 20)
start, cpu = time.monotonic(), time.process_time()
def spin():
    while time.monotonic() - start < 2:
        hashlib.sha256(data).digest()  # releases the GIL: threads run on every core they get
threads = [threading.Thread(target=spin) for _ in range(4)]
for t in threads: t.start()
for t in threads: t.join()
print((time.process_time() - cpu) / (time.monotonic() - start))
"""


def test_one_submission_gets_one_processor():
    """Four busy threads in one sandbox get one processor's worth of time, not the machine's:
    with --jobs N, a submission cannot take its neighbours' processors (cgroup cpu quota)."""
    cg = sandbox.Cgroup.create(sandbox.Limits(cpus=1.5))
    if cg is None or "cpu" not in cg.dirs:
        pytest.skip("no writable cpu cgroup here")
    quota = (
        [
            cg.dirs["cpu"] / f
            for f in ("cpu.cfs_quota_us", "cpu.max")
            if (cg.dirs["cpu"] / f).exists()
        ][0]
        .read_text()
        .split()[0]
    )
    cg.remove()
    assert quota == "150000"  # 1.5 processors of every 100 ms period
    out = py(SPIN)
    assert out.cpu_throttled is not None, out
    # CPU seconds per wall second: one processor at most (a loaded machine gives less, never more)
    assert float(out.stdout) < 1.2, out
    assert "OPENBLAS_NUM_THREADS" in sandbox.bwrap_command(["x"])


def test_code_is_read_only_and_tmp_is_private():
    target = os.path.join(os.path.realpath(sys.base_prefix), "lib", "kinlab_probe.txt")
    first = py(f"""
open("/tmp/left-behind", "w").write("x")
try:
    open({target!r}, "w")
    print("WROTE")
except OSError as err:
    print("read-only", err.errno)
""")
    assert b"read-only" in first.stdout, first
    second = py("import os; print(os.path.exists('/tmp/left-behind'))")
    assert second.stdout == b"False\n"
    assert not os.path.exists(target)


def test_wall_timeout_kills_a_python_loop_and_a_c_loop():
    for code in ("while True: pass", "import re; re.match(r'(a+)+$', 'a' * 64 + 'b')"):
        start = time.monotonic()
        out = py(code, wall=1.5)
        assert out.ended == "timeout" and out.returncode < 0
        assert time.monotonic() - start < 5


def test_output_cap_stops_a_flood():
    out = py("import os\nwhile True: os.write(1, b'x' * 65536)", output=1 << 20)
    assert out.ended == "output"
    assert len(out.stdout) == sandbox.KEEP_OUTPUT and out.output_bytes > 1 << 20


def test_memory_and_file_size_and_open_files_are_limited():
    code = """
try:
    x = bytearray(3 << 30); print("ALLOCATED")
except MemoryError:
    print("memory limited")
try:
    with open("/tmp/big", "wb") as f:
        f.write(b"x" * (32 << 20)); f.flush()
    print("WROTE BIG")
except OSError as err:
    print("file size limited", err.errno)
files = []
try:
    for _ in range(10000):
        files.append(open("/dev/null"))
    print("OPENED ALL")
except OSError as err:
    print("open files limited", len(files) < 100)
"""
    out = py(code, memory=1 << 30, file_size=16 << 20, open_files=64)
    assert out.stdout.decode().split("\n")[:3] == [
        "memory limited",
        "file size limited 27",
        "open files limited True",
    ], out


def test_cpu_time_limit():
    out = py("while True: pass", wall=10, cpu=1)
    # killed by SIGXCPU (bwrap reports 128 + 24), well before the 10 s of wall time
    assert out.ended == "exited" and out.returncode in (-24, -9, 128 + 24, 128 + 9)
    assert out.wall < 6


def test_cgroup_when_available():
    cg = sandbox.Cgroup.create(sandbox.Limits())
    if cg is None:
        pytest.skip("no writable memory+pids cgroup here: rlimits only")
    cg.remove()
    out = py("print(1)")
    assert out.cgroup and out.memory_peak


def marker_processes(marker):
    found = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            if marker.encode() in Path(f"/proc/{pid}/cmdline").read_bytes():
                found.append(pid)
        except OSError:
            pass
    return found


DAEMON = """
import os, sys, time
if os.fork() == 0:
    os.setsid()
    if os.fork() == 0:
        os.execv(sys.executable, [sys.executable, "-c", "import time; time.sleep(600)", "{marker}"])
    os._exit(0)
time.sleep(0.5)
{tail}
"""


@pytest.mark.parametrize("tail", ["print('done')", "while True: pass"], ids=["exits", "killed"])
def test_daemons_and_orphans_do_not_survive(tail):
    marker = f"kinlab-daemon-{os.getpid()}-{time.monotonic_ns()}"
    out = py(DAEMON.format(marker=marker, tail=tail), wall=3)
    assert out.ended in ("exited", "timeout")
    time.sleep(0.3)
    assert marker_processes(marker) == []


def test_fork_bomb_is_contained():
    out = py(
        "import os\nwhile True:\n    try: os.fork()\n    except OSError: pass", wall=3, processes=16
    )
    assert out.ended == "timeout"
    time.sleep(0.3)
    assert marker_processes("while True:\n    try: os.fork()") == []


def run_job(cells, calls=()):
    task = task_for("k", cells, list(calls), Limits.grading(20))
    [(_, out)] = list(sandbox.run_many([task], 1))
    return out, json.loads(out.channel)


def test_runner_worker_is_not_root_and_has_no_capabilities():
    out, report = run_job(
        [
            "import os\nprint(os.getuid(), os.geteuid())\n"
            "print([x for x in open('/proc/self/status') if 'CapEff' in x])"
        ]
    )
    uid, euid = out.stdout.decode().split("\n")[0].split()
    assert uid == euid and int(uid) != 0
    assert "0000000000000000" in out.stdout.decode()
    assert report["results"] == {} and report["cell_errors"] == {}


def test_runner_gets_inputs_only():
    """The job sent into the sandbox holds the calls' inputs, never expected values."""
    from grader.grade import calls_of
    from grader.bank import all_cases

    questions = all_cases("rotations")
    calls = calls_of(questions)
    job = json.loads(task_for("k", ["x = 1"], calls, Limits.grading(20)).stdin)
    text = json.dumps(job)
    assert all(
        set(c) - {"kind"} == {"id", "function", "args", "kwargs", "hidden"} for c in job["calls"]
    )
    assert {c.get("kind") for c in job["calls"]} == {None, "value"}  # a value: read, not called
    hidden = [c["hidden"] for c in job["calls"]]
    assert hidden == sorted(hidden) and any(hidden)  # every public case first
    assert '"expect"' not in text and '"mistakes"' not in text and "hint" not in text


def test_binds_are_what_the_runner_needs():
    cmd = sandbox.bwrap_command(
        ["x"],
        binds=[(str(RUNNER), "/opt/grader/runner.py"), (str(KINLAB), "/opt/grader/lib/kinlab")],
    )
    sources = [cmd[i + 1] for i, a in enumerate(cmd) if a == "--ro-bind"]
    assert str(ROOT / "solutions") not in " ".join(sources)
    assert not any(s.startswith(str(ROOT / "grader")) and s != str(RUNNER) for s in sources)
    assert all(
        flag in cmd
        for flag in (
            "--unshare-net",
            "--unshare-pid",
            "--die-with-parent",
            "--new-session",
            "--clearenv",
        )
    )


def test_a_sandbox_that_cannot_start_does_not_stop_the_others(monkeypatch):
    """bwrap's fork fails (EAGAIN) for one task: it comes back ``unstarted`` with the reason,
    and every other task still runs."""
    import errno
    import subprocess

    real = subprocess.Popen

    def popen(cmd, *args, **kwargs):
        if "print('unstartable')" in cmd:
            raise OSError(errno.EAGAIN, os.strerror(errno.EAGAIN))
        return real(cmd, *args, **kwargs)

    monkeypatch.setattr(sandbox.subprocess, "Popen", popen)
    codes = {k: f"print({k!r})" for k in ("first", "unstartable", "third", "fourth")}
    tasks = [sandbox.Task(k, [PY, "-I", "-S", "-c", code]) for k, code in codes.items()]
    got = dict(sandbox.run_many(tasks, jobs=2))
    assert sorted(got) == sorted(codes)
    bad = got.pop("unstartable")
    assert (bad.ended, bad.returncode, bad.channel) == ("unstarted", -1, b"")
    assert b"Resource temporarily unavailable" in bad.stderr, bad
    assert {k: (o.ended, o.stdout) for k, o in got.items()} == {
        k: ("exited", f"{k}\n".encode()) for k in got
    }


def test_a_python_install_in_a_home_folder_is_told(monkeypatch, caplog):
    """The install is mounted at its own path and its files name it: grading warns, once, when
    that path is a home folder's (pyenv, conda), and says what names no one."""
    import logging
    import os
    import sys

    for prefix, told in (
        ("/usr", False),
        (os.path.expanduser("~/.pyenv/versions/3.11.7"), True),
        ("/home/prof/miniforge3", True),
        ("/opt/python3.11", False),
    ):
        sandbox.install_in_home.cache_clear()
        monkeypatch.setattr(sys, "base_prefix", prefix)
        caplog.clear()
        with caplog.at_level(logging.WARNING, logger="grader.grade.sandbox"):
            found = sandbox.install_in_home()
        assert (found is not None) == told, prefix
        assert bool([r for r in caplog.records if "home folder" in r.getMessage()]) == told
    sandbox.install_in_home.cache_clear()
