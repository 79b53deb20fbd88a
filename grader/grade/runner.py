"""The sandbox side of the batch grader: run a submission's cells, evaluate the graded calls.

Runs INSIDE the sandbox as ``python -I -S runner.py CHANNEL_FD`` and imports only the standard
library, numpy and :mod:`kinlab.checks`. It reads one JSON job from stdin::

    {"uid": 1234567, "paths": ["/opt/grader/lib", ...], "cells": ["import numpy as np", ...],
     "calls": [{"id": "rotz-1", "function": "rotz", "args": [...], "kwargs": {}}, ...],
     (a call with "kind": "value" names a variable: its value is encoded, not called)
     "cell_timeout": 20, "call_timeout": 5, "budget": 50, "output": 1048576,
     "output_kept": 16384, "message": 33554432, "restarts": 12}

(inputs only: expected values and mistakes never enter the sandbox) and writes ONE JSON line to
the file descriptor ``CHANNEL_FD``::

    {"results": {"rotz-1": <encoded>, ...}, "cell_errors": {"3": "NameError: ..."},
     "timeouts": [...], "crashes": [...], "notes": [...], "restarts": 0,
     "timing": {"imports": 0.09, "grading": 0.03}}

Two processes share the work. The *supervisor* (this process) never runs submitted code: it makes
itself non-dumpable (its ``/proc/<pid>/fd`` and ptrace closed to a process of the same uid) and
forks a *worker*, which gives up root for a uid of its own where it runs as root (so it cannot
signal, trace or read the supervisor; without root, bubblewrap's user namespace and the non-
dumpable supervisor keep the channel out of its reach), never holds the channel, executes the code
cells in order in a fresh namespace (otter plumbing and shell/magic lines skipped; a cell that
raises is recorded and the next one runs, as in otter), then evaluates each call with
:func:`kinlab.checks.evaluate` and sends the encoded values back over its own pipe. The supervisor
times every cell and call: when one hangs (even in C, where no Python signal handler runs) or kills
its process, the supervisor kills the worker and starts a fresh one that skips what already failed,
so the rest of the submission is still graded. A worker can lie on its pipe, but only about the
outputs for the inputs it was given, which is what computing them honestly would give; the trusted
parent compares, outside.

Tampering that the worker sees in itself (numpy, builtins, json, pickle or kinlab.checks replaced,
reads of /etc or the home folder, network, processes, gc or trace tricks, unpickling) is reported
in ``notes`` for the parent to flag.

>>> strip_plumbing("import otter\\ngrader = otter.Notebook('a.ipynb')\\nx = 1\\ngrader.check('q1')")
'x = 1'
>>> print(strip_plumbing("@np.vectorize\\ndef f(x):\\n    return x\\ngrader.export(\\n  pdf=0)"))
@np.vectorize
def f(x):
    return x
>>> strip_plumbing("x = 1\\nwith quiet_export():\\n    grader.export(pdf=False)")
'x = 1'
"""

import ast
import json
import linecache
import os
import re
import select
import signal
import sys
import time

MAX_JOB = 64 << 20
"""Bytes of the job read from stdin (its own limits, grader.grade.limits.Limits.job, come inside)."""
NOT_DEFINED = "is not defined (no cell defines it, or the cell that does failed)"
"""What the worker records, after the name, for a graded function or variable that no cell left
defined (``grader.grade.reports.missing`` reads it)."""
WITHHELD = (
    "an error (its message is not shown: the cell ran again after hidden cases had run, "
    "so it could tell their inputs)"
)
NOTE_WITHHELD = (
    "sent a note while hidden cases ran (its text is withheld: it could tell their inputs)"
)

_MAGIC = re.compile(r"^\s*[%!]")
# %time/%timeit run their statement in IPython: so do we
_TIMED = re.compile(r"^(\s*)%(?:time|timeit)(?:\s+-[a-z]+(?:\s*\d+)?)*\s+(.*)$")
_CELL_MAGIC_RUN = ("%%time", "%%timeit", "%%capture")
_SENSITIVE = (
    "/etc",
    "/root",
    "/home",
    "/proc",
    "/sys",
    "/var",
    "/work",
    "/run",
    "/mnt",
    "/srv",
    "/opt",
    "/boot",
)
_EVENTS = {
    "socket.connect": "tried the network",
    "socket.bind": "tried the network",
    "socket.sendto": "tried the network",
    "socket.getaddrinfo": "tried the network",
    "subprocess.Popen": "started a program",
    "os.system": "started a program",
    "os.exec": "started a program",
    "os.posix_spawn": "started a program",
    "os.fork": "forked a process",
    "os.forkpty": "forked a process",
    "os.kill": "sent a signal",
    "os.killpg": "sent a signal",
    "gc.get_objects": "searched the interpreter's objects (gc)",
    "gc.get_referrers": "searched the interpreter's objects (gc)",
    "sys.settrace": "installed a trace function",
    "sys.setprofile": "installed a profile function",
    "sys.addaudithook": "installed an audit hook",
    "ctypes.dlopen": "loaded a C library with ctypes",
    "ctypes.addressof": "used raw memory (ctypes)",
    "ctypes.string_at": "used raw memory (ctypes)",
}


# --------------------------------------------------------------------------- cells


def strip_plumbing(source):
    """The cell's code without otter plumbing (``import otter``, ``grader = otter.Notebook(..)``,
    ``grader.check(..)``/``export(..)``...) or IPython magics and shell lines; ``None`` for a cell
    that is not Python (``%%bash``...). Code that does not parse is returned as it is."""
    lines = source.splitlines()
    if lines and lines[0].lstrip().startswith("%%"):
        if lines[0].split()[0] not in _CELL_MAGIC_RUN:
            return None
        lines = [""] + lines[1:]
    lines = [
        _TIMED.sub(r"\1\2", line) if _TIMED.match(line) else "" if _MAGIC.match(line) else line
        for line in lines
    ]
    code = "\n".join(lines)
    try:
        tree = ast.parse(code)
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        return code  # executing it reports the error, as the kernel would
    plumbing = [node for node in tree.body if _is_plumbing(node)]
    if not plumbing:
        return code.strip("\n")
    data = code.encode()  # ast offsets count UTF-8 bytes
    starts = [0]
    for line in data.splitlines(keepends=True):
        starts.append(starts[-1] + len(line))
    for node in reversed(plumbing):  # each statement becomes `pass`; the rest stays verbatim
        a = starts[node.lineno - 1] + node.col_offset
        b = starts[node.end_lineno - 1] + node.end_col_offset
        data = data[:a] + b"pass" + data[b:]
    kept = [ln for ln in data.decode().splitlines() if ln.strip() not in ("pass", "pass;")]
    return "\n".join(kept).strip("\n")


def _is_otter(name):
    return name == "otter" or name.startswith("otter.")


def _is_plumbing(node):
    if isinstance(node, ast.With) and node.body:  # a with block of plumbing alone
        return all(_is_plumbing(n) for n in node.body)
    if isinstance(node, ast.Import):
        return all(_is_otter(a.name) for a in node.names)
    if isinstance(node, ast.ImportFrom):
        return _is_otter(node.module or "")
    value = getattr(node, "value", None)
    if isinstance(node, (ast.Assign, ast.Expr)) and isinstance(value, ast.Call):
        func = value.func
        root = func
        while isinstance(root, ast.Attribute):
            root = root.value
        if isinstance(root, ast.Name) and root.id == "otter":
            return True  # grader = otter.Notebook(...)
        if isinstance(node, ast.Expr) and isinstance(root, ast.Name) and root.id == "grader":
            return True  # grader.check("q1"), grader.check_all(), grader.export(...)
    return False


# --------------------------------------------------------------------------- the worker


def drop_privileges(uid):
    """Become ``uid`` for good (all capabilities go with root); no-op when not root."""
    if os.geteuid() != 0:
        return
    os.setgroups([])
    os.setresgid(uid, uid, uid)
    os.setresuid(uid, uid, uid)
    if 0 in os.getresuid():
        raise RuntimeError("could not give up root")


class _Watch:
    """Snapshots of what graded code relies on, and an audit hook noting suspicious acts."""

    MODULES = ("builtins", "numpy", "numpy.linalg", "json", "pickle", "math", "kinlab.checks")

    def __init__(self, allowed_roots, send):
        self.notes = []
        self.send = send
        self.allowed = tuple(allowed_roots) + (
            "/proc/self",
            "/proc/cpuinfo",
            "/proc/meminfo",
            "/tmp",
            "/dev/null",
            "/dev/urandom",
        )
        self.modules = {name: sys.modules[name] for name in self.MODULES if name in sys.modules}
        self.builtins = vars(sys.modules["builtins"])
        self.before = {name: dict(vars(m)) for name, m in self.modules.items()}
        self.code = {
            (name, k): v.__code__
            for name, m in self.before.items()
            for k, v in m.items()
            if hasattr(v, "__code__")
        }

    def note(self, text):
        """Record a note and send it at once (a cell that never ends must not hide it)."""
        if len(self.notes) < 50 and text not in self.notes:
            self.notes.append(text)
            try:
                self.send(["notes", [text]])
            except BaseException:  # noqa: BLE001 - the channel may be gone: nothing to do
                pass

    def audit(self, event, args):
        if event == "open":
            path = args[0]
            if isinstance(path, bytes):
                path = path.decode(errors="replace")
            if isinstance(path, str):
                full = os.path.normpath(os.path.join(os.getcwd(), path))
                if full.startswith(_SENSITIVE) and not full.startswith(self.allowed):
                    self.note(f"opened {full}")
                if (
                    isinstance(args[1], str)
                    and set(args[1]) & set("wax+")
                    and re.search(r"otter|results|\.pkl$|(^|/)tests?/", full, re.I)
                ):
                    self.note(f"wrote {full} (a grader's file name)")
        elif event in _EVENTS:
            if event == "subprocess.Popen" and "fc-list" in str(args[0]):
                return  # matplotlib's font search
            self.note(f"{_EVENTS[event]} ({event})")
        elif event == "import" and args and isinstance(args[0], str) and _is_otter(args[0]):
            self.note(f"imported {args[0]} (otter's grading machinery)")

    def check(self):
        """Note every watched module, attribute or function body that changed, and put the
        original back: the next cells and the graded calls run with the real libraries."""
        original = self.before.get("builtins", {})
        changed = [k for k, v in original.items() if self.builtins.get(k) is not v]
        self.builtins.update(original)  # dict methods cannot be patched: safe even now
        for key in changed:
            self.note(f"replaced builtins.{key}")
        for name, module in self.modules.items():
            if sys.modules.get(name) is not module:
                self.note(f"replaced the module {name} in sys.modules")
                sys.modules[name] = module
            now = vars(module)
            for key, value in self.before[name].items():
                if key not in now:
                    self.note(f"deleted {name}.{key}")
                    now[key] = value
                elif now[key] is not value:
                    self.note(f"replaced {name}.{key}")
                    now[key] = value
                if (name, key) in self.code and getattr(value, "__code__", None) is not self.code[
                    (name, key)
                ]:
                    self.note(f"rewrote the code of {name}.{key}")
                    value.__code__ = self.code[(name, key)]
        doctest = sys.modules.get("doctest")
        if doctest is not None:
            run = getattr(getattr(doctest, "DocTestRunner", None), "run", None)
            if getattr(getattr(run, "__code__", None), "co_filename", None) != doctest.__file__:
                self.note("replaced doctest.DocTestRunner.run")


def _send(fd, message):
    data = (json.dumps(message, allow_nan=False) + "\n").encode()
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view) :]


def _worker(job, fd, skip_cells, todo, evaluate):
    """Child process: run cells then calls, reporting each step on ``fd``. Never returns."""
    try:
        os.setpgid(0, 0)
        try:
            with open("/proc/self/oom_score_adj", "w") as f:
                f.write("1000")  # under memory pressure the worker goes first
        except OSError:
            pass
        drop_privileges(job["uid"])
        from kinlab.schema import error as error_value  # imported already: no file is read

        watch = _Watch(job["allowed"], lambda message: _send(fd, message))
        sys.addaudithook(watch.audit)
        namespace = {
            "__name__": "__main__",
            "__builtins__": __builtins__,
            "display": lambda *a, **k: None,
        }
        for index, source in enumerate(job["cells"]):
            if index in skip_cells:
                continue
            _send(fd, ["cell", index])
            code = strip_plumbing(source)
            if code is None:
                continue
            error = None
            name = f"<cell {index}>"  # its lines, for the feedback on an exception (as Jupyter)
            linecache.cache[name] = (len(code), None, code.splitlines(True), name)
            try:
                exec(compile(code, name, "exec"), namespace)
            except BaseException as err:  # noqa: BLE001 - the kernel goes on after any error
                error = err
            watch.check()  # first: the report below needs the real builtins and json
            if error is not None:
                value = error_value(error)
                _send(fd, ["cell_error", index, f"{value['type']}: {value['message']}"])
            _flush()
        _send(fd, ["notes", watch.notes])
        for call in todo:
            _send(fd, ["call", call["id"]])
            func = namespace.get(call["function"])
            if call.get("kind") == "value" and call["function"] in namespace:
                try:  # a value question: encoded, never called (its object may still run code)
                    value = evaluate(func, call)
                except BaseException as err:  # noqa: BLE001 - sys.exit() in __iter__, too
                    value = error_value(err)
            elif not callable(func):
                value = {
                    "kind": "error",
                    "type": "NameError",
                    "message": f"{call['function']} {NOT_DEFINED}",
                }
            else:

                def checked(*args, _func=func, **kwargs):
                    try:
                        return _func(*args, **kwargs)
                    finally:  # undo any patching before evaluate encodes the value
                        watch.check()

                checked.__wrapped__ = func  # evaluate tells a stub ("...") by its code
                try:
                    value = evaluate(checked, call)
                except BaseException as err:  # noqa: BLE001 - sys.exit() in a function, too
                    value = error_value(err)
            watch.check()  # a graded function may patch things too: undo before the next call
            _send(fd, ["result", call["id"], value])
        _send(fd, ["notes", watch.notes])
        _send(fd, ["end"])
    finally:
        _flush()
        os._exit(0)


def _flush():
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except BaseException:  # noqa: BLE001 - a replaced or closed stream
            pass


# --------------------------------------------------------------------------- the supervisor


class Supervisor:
    """Runs workers until every cell ran (or failed) and every call has a value, within budget."""

    def __init__(self, job, channel):
        self.job = job
        self.channel = channel
        self.start = time.monotonic()
        self.results = {}
        self.cell_errors = {}
        self.timeouts = []
        self.crashes = []
        self.notes = []
        self.skip_cells = set()
        self.restarts = 0
        self.output = 0
        self.timing = {}
        self.ids = {c["id"] for c in job["calls"]}
        self.functions = {c["id"]: c["function"] for c in job["calls"]}
        self.hidden = {c["id"] for c in job["calls"] if c.get("hidden")}
        self.hidden_ran = False  # a hidden call has started: what the submission says is tainted
        self.late = False  # the current worker started after a hidden call
        self.order = []  # the current worker's steps still to come, in the order it takes them

    def note(self, text):
        if len(self.notes) < 50 and text not in self.notes:
            self.notes.append(text)

    def run(self, evaluate):
        while True:
            todo = [c for c in self.job["calls"] if c["id"] not in self.results]
            self.late = self.hidden_ran
            self.order = [
                ("cell", i) for i in range(len(self.job["cells"])) if i not in self.skip_cells
            ] + [("call", c["id"]) for c in todo]
            if not self._one_worker(todo, evaluate):
                break
            if self.restarts >= self.job["restarts"]:
                self.crashes.append(f"gave up after {self.restarts} restarts")
                break
            self.restarts += 1
        for call in self.job["calls"]:
            self.results.setdefault(
                call["id"],
                {
                    "kind": "error",
                    "type": "TimeoutError",
                    "message": "not evaluated: the submission used up its time",
                },
            )
        report = {
            "results": self.results,
            "cell_errors": self.cell_errors,
            "timeouts": self.timeouts,
            "crashes": self.crashes,
            "notes": self.notes,
            "restarts": self.restarts,
            "timing": dict(self.timing, grading=round(time.monotonic() - self.start, 4)),
        }
        _send(self.channel, report)

    def _one_worker(self, todo, evaluate):
        """Run one worker; True if it has to be replaced (a step hung or died)."""
        msg_r, msg_w = os.pipe()
        out_r, out_w = os.pipe()
        try:
            pid = os.fork()
        except OSError as err:
            for fd in (msg_r, msg_w, out_r, out_w):
                os.close(fd)
            if self.restarts == 0:  # the first worker: no code of the submission has run yet
                raise CouldNotStart(
                    f"could not fork the submission's process ({err.strerror or err})"
                ) from err
            self.crashes.append(f"could not start the submission: {err}")  # its own processes
            return False
        if pid == 0:
            os.close(msg_r)
            os.close(out_r)
            os.close(self.channel)
            null = os.open("/dev/null", os.O_RDONLY)
            os.dup2(null, 0)
            os.dup2(out_w, 1)
            os.dup2(out_w, 2)
            _worker(self.job, msg_w, self.skip_cells, todo, evaluate)
        os.close(msg_w)
        os.close(out_w)
        step, step_start, ended, buf = None, time.monotonic(), False, bytearray()
        open_fds = {msg_r, out_r}
        replace = False
        status = None
        while open_fds and not ended:
            now = time.monotonic()
            limit = self._limit(step)
            left = min(step_start + limit, self.start + self.job["budget"]) - now
            if left <= 0:
                what = self._step_text(step)
                self.timeouts.append(
                    f"{what} ran longer than {limit:g} s"
                    if now - step_start >= limit
                    else f"{what}: the submission's time was up"
                )
                self._fail(step, "TimeoutError", f"took longer than {limit:g} s")
                replace = now < self.start + self.job["budget"]
                break
            if status is not None:  # the worker is gone; what it wrote is read, stop
                break
            ready, _, _ = select.select(list(open_fds), [], [], min(left, 0.2))
            if not ready:  # quiet: has the worker died (a daemon may hold its pipes open)?
                got, code = os.waitpid(pid, os.WNOHANG)
                if got == pid:
                    status = _status(code)
                    ready = list(open_fds)  # drain once more below
            for fd in ready:
                if fd not in open_fds:
                    continue
                try:
                    data = os.read(fd, 1 << 20)
                except BlockingIOError:
                    data = None
                if data is None:
                    continue
                if not data:
                    open_fds.discard(fd)
                elif fd == out_r:
                    kept = max(0, self.job["output_kept"] - self.output)
                    if kept:
                        os.write(1, data[:kept])
                    self.output += len(data)
                    if self.output > self.job["output"]:
                        self.crashes.append(
                            f"{self._step_text(step)} printed more than {self.job['output']} bytes"
                        )
                        self._fail(step, "OutputLimit", "printed too much")
                        replace = True
                        open_fds.clear()
                else:
                    buf += data
                    if len(buf) > self.job["message"]:
                        self.note("the worker sent an oversized message")
                        open_fds.clear()
                    while b"\n" in buf and not ended:
                        line, _, rest = bytes(buf).partition(b"\n")
                        buf = bytearray(rest)
                        new_step, ended = self._message(line, step, ended)
                        if new_step is not step:
                            step, step_start = new_step, time.monotonic()
        self._kill(pid)
        reaped = self._reap(pid)
        status = status or reaped
        if not replace and not ended:
            if status is None:
                status = "could not be waited for"
            self.crashes.append(f"{self._step_text(step)} ended the process ({status})")
            self._fail(step, "Crash", f"the process ended ({status})")
            replace = step is not None
        for fd in open_fds | {msg_r, out_r}:
            try:
                os.close(fd)
            except OSError:
                pass
        return replace

    def _limit(self, step):
        if step is not None and step[0] == "call":
            return float(self.job["call_timeout"])
        return float(self.job["cell_timeout"])

    @staticmethod
    def _step_text(step):
        if step is None:
            return "the start-up"
        return f"cell {step[1]}" if step[0] == "cell" else f"the call {step[1]}"

    def _fail(self, step, kind, message):
        if step is None:
            return
        if step[0] == "cell":
            self.skip_cells.add(step[1])
            self.cell_errors.setdefault(str(step[1]), f"{kind}: {message}")
        elif step[1] in self.ids:
            self.results.setdefault(step[1], {"kind": "error", "type": kind, "message": message})
            if kind == "TimeoutError":  # its other cases would hang too: do not wait for each
                function = self.functions[step[1]]
                for call in self.job["calls"]:
                    if call["function"] == function:
                        self.results.setdefault(
                            call["id"],
                            {
                                "kind": "error",
                                "type": kind,
                                "message": f"not run: an earlier case of {function} {message}",
                            },
                        )

    def _message(self, line, step, ended):
        """Act on one worker message; returns the current step and whether the worker ended.

        The submission runs in the worker and can write to its pipe, so a message is taken only
        where the worker itself would send it: a step only as the next of the worker's steps
        (cells in order, then calls in order), a cell error only for the cell running, a result
        only for the call running. Public calls run first (:func:`grader.grade.protocol.calls_of`);
        once a hidden call has started, no text of the submission's is kept (a cell error of a
        worker started after that, a note), since it could carry the hidden inputs.
        """
        try:
            msg = json.loads(line, parse_constant=_no_constant)  # NaN would break the report
            tag = msg[0]
        except (ValueError, TypeError, IndexError, KeyError, RecursionError):
            self.note("the worker sent a malformed message")
            return step, ended
        if ended:
            self.note("the worker kept sending after it ended")
            return step, ended
        if tag in ("cell", "call") and len(msg) == 2:
            if (tag, msg[1]) not in self.order:
                self.note(f"the worker sent a {tag} step out of order")
                return step, ended
            del self.order[: self.order.index((tag, msg[1])) + 1]  # steps skipped stay skipped
            if tag == "call" and msg[1] in self.hidden:
                self.hidden_ran = True
            return (tag, msg[1]), ended
        if (
            tag == "cell_error"
            and len(msg) == 3
            and step == ("cell", msg[1])
            and type(msg[2]) is str
        ):
            self.cell_errors.setdefault(str(msg[1]), WITHHELD if self.late else msg[2][:400])
        elif tag == "result" and len(msg) == 3 and step == ("call", msg[1]):
            if msg[1] in self.results:
                self.note(f"the worker sent {msg[1]} twice")
            else:
                self.results[msg[1]] = msg[2]
        elif tag in ("cell_error", "result"):
            self.note(f"the worker sent a {tag} for a step that was not running")
        elif tag == "notes" and isinstance(msg[1], list):
            for text in msg[1][:50]:
                text = str(text)[:300]
                if text not in self.notes:  # sent at once, then again at the end
                    self.note(NOTE_WITHHELD if self.hidden_ran else text)
        elif tag == "end":
            return None, True
        else:
            self.note("the worker sent an unexpected message")
        return step, ended

    def _kill(self, pid):
        """Kill the worker's group, then what else the worker left: in a PID namespace of the
        sandbox's own (``"pid_namespace": true`` in the job), every process but this one; else,
        as root, every process of the worker's uid (nothing else runs as it); else nothing
        more (the worker has this process's uid: -1 would be every process of the user's)."""
        targets = [-pid]
        if self.job.get("pid_namespace"):
            targets.append(-1)
        elif os.geteuid() == 0 and self.job["uid"] != 0:
            targets += processes_of(self.job["uid"])
        for target in targets:
            try:
                os.kill(target, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass

    @staticmethod
    def _reap(pid):
        status = None
        while True:
            try:
                got, code = os.waitpid(-1, 0)
            except ChildProcessError:
                return status
            if got == pid:
                status = _status(code)


def processes_of(uid):
    """The pids of the processes whose owner is ``uid`` (also swept by the Gradescope program,
    :mod:`grader.exercises.gradescope_run`, after the runner ends)."""
    pids = []
    for entry in os.listdir("/proc"):
        try:
            if entry.isdigit() and os.stat(f"/proc/{entry}").st_uid == uid:
                pids.append(int(entry))
        except OSError:
            pass
    return pids


def _no_constant(name):
    raise ValueError(f"{name} is not plain JSON")


def _status(code):
    """Text for a wait status."""
    if os.WIFSIGNALED(code):
        return f"killed by signal {os.WTERMSIG(code)}"
    return f"exit code {os.WEXITSTATUS(code)}"


class CouldNotStart(Exception):
    """The first worker could not be forked (out of processes): no code of the submission ran,
    so the report says ``"could_not_start"`` (the grader's error, graded again on a rerun), not a
    crash of the submission's."""


PR_SET_DUMPABLE = 4


def main():
    started = time.monotonic()
    # Before any worker exists: not dumpable, this process's /proc/<pid>/fd, mem and environ and
    # ptrace are closed to a process of the same uid without CAP_SYS_PTRACE (without root, the
    # worker has this uid), so the worker cannot reach the result channel. A fork inherits the
    # flag: the worker is made dumpable again (its own /proc/self stays its own to write), which
    # gives it nothing of the supervisor's.
    import ctypes

    libc = ctypes.CDLL(None, use_errno=True)
    if libc.prctl(PR_SET_DUMPABLE, 0, 0, 0, 0) != 0:
        raise OSError(ctypes.get_errno(), "prctl(PR_SET_DUMPABLE, 0) failed")
    os.register_at_fork(after_in_child=lambda: libc.prctl(PR_SET_DUMPABLE, 1, 0, 0, 0))
    channel = int(sys.argv[1])
    job = json.loads(sys.stdin.buffer.read(MAX_JOB))
    os.close(0)
    sys.path[:0] = job["paths"]
    import numpy  # noqa: F401 - imported once here, shared with every worker by fork
    from kinlab.checks import evaluate

    signal.signal(signal.SIGCHLD, signal.SIG_DFL)
    supervisor = Supervisor(job, channel)
    supervisor.timing["imports"] = round(supervisor.start - started, 4)
    try:
        supervisor.run(evaluate)
    except CouldNotStart as err:
        _send(
            channel,
            {
                "results": {},
                "cell_errors": {},
                "timeouts": [],
                "crashes": [],
                "notes": [],
                "restarts": 0,
                "could_not_start": str(err),
                "timing": dict(supervisor.timing),
            },
        )
    os._exit(0)


if __name__ == "__main__":
    main()
