"""What Gradescope runs for each submission (shipped in the autograder zip as ``run_otter.py``).

Gradescope's ``run_autograder`` calls ``python /autograder/source/run_otter.py`` as root in a
fresh container. This program grades the way ``python -m grader grade`` does, so that what the
submission does in its own code cannot raise its score:

1. The autograder (``source/``: the cases with their expected values, the grading code, this
   program) and ``results/`` are made readable by root alone (mode 0700) before anything else.
   The cases are never copied next to the notebook, and otter's in-kernel tests are not run.
2. The submission's notebook is read here (:mod:`grading.submissions`, the batch grader's rules:
   sizes, kinds, the notebook of this assignment). Its code cells run in the batch grader's runner
   (``grading/runner.py``): a supervisor that never runs submitted code, and a worker that first
   gives up root for a uid of its own (:func:`student_uid`), with limits on time, memory,
   processes and file size, in an empty folder, on the cases' inputs only. Where the container
   allows namespaces, the runner also runs in bubblewrap (:func:`bwrap_prefix`: the system
   read-only, the autograder folder and ``/tmp`` hidden, no network, its own PID namespace);
   Gradescope's Docker containers usually refuse them, and then the uid and the limits are the
   isolation. ``results.json`` says which it was.
3. What comes back is checked against one schema (:mod:`grading.protocol`), judged here with the
   batch grader's judge and scoring rule (:mod:`grading.scoring`; the hidden IK cases measure
   the FK residual with the zip's own tip formula, :mod:`grading.reference`), and written to
   ``results/results.json`` in our words: one entry per question, visible at once, with the
   text of the batch grader's feedback (a hidden case shows the kind of case and the named
   mistake, never its inputs); one entry per written question with the student's answer, for
   whoever grades it by hand (a manually graded question on Gradescope).

Without root (``python -m grader try-zip`` run as a user) the worker cannot give up a uid it does
not hold: the run says so in its output and grades all the same (nothing is isolated then).

``python run_otter.py ROOT [auto|bwrap|uid]`` grades in ``ROOT`` (laid out like ``/autograder``)
instead, with bubblewrap where it works (``auto``, the default), always or never:
:mod:`grader.exercises.gradescope` uses that to try a zip locally.

>>> student_uid() >= 1_000_000
True
"""

import json
import os
import random
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

WRITTEN = "written.json"
"""The written questions of the assignment, ``[{"name": ..., "points": ...}, ...]``."""
KIT = "grading"
"""The folder of the zip that holds the grading code, the runner and ``cases.json``."""
MAX_ANSWER = 20_000
"""Characters of one written answer kept in results.json (the rest is cut, and says so)."""


def rlimits(limits):
    """The rlimits of the runner and its workers, from the grading kit's
    :class:`~grader.grade.limits.Limits` (CPU time is set from its wall time). The process limit
    counts the processes of the worker's own uid, which nothing else in the container uses."""
    return {
        resource.RLIMIT_AS: limits.memory,
        resource.RLIMIT_FSIZE: limits.file_size,
        resource.RLIMIT_NOFILE: limits.open_files,
        resource.RLIMIT_CORE: 0,
        resource.RLIMIT_NPROC: limits.uid_processes,
    }


def student_uid():
    """A uid that no account of the container holds: the worker's, once it has given up root."""
    return random.randrange(1_000_000, 2_000_000_000)


@dataclass
class Outcome:
    """How the runner ended (the fields :func:`grading.scoring.status_of` reads)."""

    returncode: int
    ended: str
    stdout: bytes
    stderr: bytes
    channel: bytes
    wall: float


def lock(*folders):
    """Make ``folders`` readable, writable and searchable by root alone."""
    if os.geteuid() == 0:
        for folder in folders:
            os.chmod(folder, 0o700)


def _limit(limits):
    def apply():
        resource.setrlimit(resource.RLIMIT_CPU, (limits.cpu, limits.cpu + 1))
        for res, value in rlimits(limits).items():
            if res != resource.RLIMIT_NPROC or os.geteuid() == 0:  # else: every process of ours
                resource.setrlimit(res, (value, value))

    return apply


ISOLATIONS = ("auto", "bwrap", "uid")


def bwrap_prefix(hide, binds):
    """The bubblewrap command that the runner is started under, or ``None`` where bubblewrap is
    missing or the container refuses it namespaces. The system is seen read-only, ``/tmp`` and
    the folders of ``hide`` are empty, ``binds`` (``(path, writable)``) are bound back at their own
    paths (the Python install among them: a venv under ``/tmp``, as in a checkout there, would
    vanish under the empty ``/tmp``); no network, a PID namespace of its own (the runner may kill
    every process it sees)."""
    bwrap = shutil.which("bwrap")
    if bwrap is None:
        return None
    cmd = [bwrap, "--ro-bind", "/", "/", "--dev", "/dev", "--proc", "/proc", "--tmpfs", "/tmp"]
    for folder in hide:
        if not Path(folder).is_relative_to("/tmp"):
            cmd += ["--tmpfs", str(folder)]
    for path, writable in binds:
        cmd += ["--bind" if writable else "--ro-bind", str(path), str(path)]
    cmd += [
        "--unshare-pid",
        "--unshare-net",
        "--unshare-ipc",
        "--unshare-uts",
        "--die-with-parent",
        "--new-session",
    ]
    if os.geteuid() == 0:  # what giving up root needs, and nothing else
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
    probe = subprocess.run([*cmd, "--", "/bin/true"], capture_output=True, timeout=30)
    return [*cmd, "--"] if probe.returncode == 0 else None


def run_runner(runner, job, limits, work, prefix=()):
    """Run ``runner`` (the batch grader's runner) on ``job`` as a child process in the folder
    ``work`` within ``limits``, under ``prefix`` (:func:`bwrap_prefix`) if given; returns an
    :class:`Outcome`.
    Its report goes to a file in a folder of root's alone, which the worker (another uid, and
    without the file's descriptor) cannot open."""
    channel = tempfile.mkdtemp(prefix="kinlab-channel-")
    report = Path(channel) / "report"
    fd = os.open(report, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    start = time.monotonic()
    proc = subprocess.Popen(
        [*prefix, sys.executable, "-I", "-S", str(runner), str(fd)],
        cwd=work,
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        pass_fds=(fd,),
        start_new_session=True,
        preexec_fn=_limit(limits),
        env={
            "HOME": work,
            "PATH": "/usr/bin:/bin",
            "LANG": "C.UTF-8",
            "MPLBACKEND": "Agg",
            "MPLCONFIGDIR": work,
            "PYTHONDONTWRITEBYTECODE": "1",
            "OPENBLAS_NUM_THREADS": "1",
            "OMP_NUM_THREADS": "1",
        },
    )
    os.close(fd)
    ended = "exited"
    try:
        out, err = proc.communicate(json.dumps(job).encode(), timeout=limits.wall)
    except subprocess.TimeoutExpired:
        ended = "timeout"
        os.killpg(proc.pid, signal.SIGKILL)
        out, err = proc.communicate()
    finally:
        if os.geteuid() == 0:  # the workers, and anything they left running
            from grading.runner import processes_of

            for pid in processes_of(job["uid"]):
                try:
                    os.kill(pid, signal.SIGKILL)
                except OSError:
                    pass
    outcome = Outcome(
        proc.returncode,
        ended,
        out[-(64 << 10) :],
        err[-(64 << 10) :],
        report.read_bytes()[: 16 << 20],
        time.monotonic() - start,
    )
    shutil.rmtree(channel, ignore_errors=True)
    return outcome


def _notebook(folder, name, submissions):
    """The submission's notebook (a dict): ``<name>.ipynb`` in what the student uploaded (an otter
    export, unpacked by Gradescope), else its one notebook or otter export zip."""
    files = sorted(p for p in Path(folder).iterdir() if p.is_file())
    mine = [p for p in files if p.name == f"{name}.ipynb"] or [
        p for p in files if submissions.kind_of(p) is not None
    ]
    if len(mine) != 1:
        raise submissions.Invalid(
            f"the submission holds {len(mine)} notebooks or otter exports (expected {name}.ipynb)"
        )
    return submissions.load_submission(mine[0], name)


def _written_entries(nb, written, submissions):
    from kinlab.checks import counted  # the zip's kinlab, on the path main() set

    names = [w["name"] for w in written]
    try:
        answers, problem = submissions.written_answers(nb or {}, names), None
    except ValueError as err:
        answers, problem = {}, f"The written answers could not be read: {err}"
    entries = []
    for w in written:
        answer = answers.get(w["name"], "")
        if len(answer) > MAX_ANSWER:
            answer = answer[:MAX_ANSWER] + f"\n\n[... cut at {MAX_ANSWER} characters]"
        entries.append(
            {
                "name": f"{w['name']} (written answer, {counted(w['points'], 'point')}, "
                "graded by hand)",
                "visibility": "visible",
                "output_format": "text",
                "output": problem or answer or "(no answer)",
            }
        )
    return entries


def grade(source, submission, lib, isolation="auto"):
    """``(tests, output, nb)``: the results' entries per question, the overall text and the
    notebook read (``None`` if it could not be). ``lib`` holds copies of kinlab and the runner
    that the worker may read; ``isolation`` is one of :data:`ISOLATIONS`."""
    from grading import protocol, reference, reports, scoring, submissions
    from grading.limits import Limits

    limits = Limits.grading()  # as python -m grader grade's default

    kit = json.loads((source / KIT / "cases.json").read_text(encoding="utf-8"))
    name, questions = kit["assignment"], kit["questions"]
    nb, prefix = None, None
    try:
        nb = _notebook(submission, name, submissions)
        cells = submissions.code_cells(nb)
    except submissions.Invalid as err:
        scores, possible, outcomes = scoring.score(questions, {})
        detail, status = reports.one_line(str(err)), "invalid"
    else:
        calls = protocol.calls_of(questions)
        paths = [str(lib)] + [p for p in sys.path if p.endswith("-packages")]
        job = protocol.job_for(
            cells,
            calls,
            limits,
            student_uid() if os.geteuid() == 0 else os.geteuid(),
            paths,
            [sys.prefix, str(lib), *paths],
        )
        work = tempfile.mkdtemp(prefix="kinlab-work-")  # the worker's own, and empty
        if os.geteuid() == 0:
            os.chown(work, job["uid"], job["uid"])
        python = [
            (folder, False)
            for folder in dict.fromkeys(os.path.realpath(f) for f in (sys.prefix, sys.base_prefix))
        ]  # seen again if hidden
        prefix = (
            None
            if isolation == "uid"
            else bwrap_prefix([source.parent], [(lib, False), (work, True), *python])
        )
        if prefix is None and isolation == "bwrap":
            raise RuntimeError("bubblewrap was asked for, but it is missing or refused here")
        job["pid_namespace"] = prefix is not None
        outcome = run_runner(lib / "runner.py", job, limits, work, prefix or ())
        shutil.rmtree(work, ignore_errors=True)
        report, problems = protocol.parse_report(outcome.channel, calls, limits)
        status, reasons = scoring.status_of(outcome, report, problems)
        scores, possible, outcomes = scoring.score(
            questions, report["results"] if report else {}, {"fk_2r": reference.tip_2r}
        )
        detail = reports.one_line("; ".join(reasons))
        if report and report["cell_errors"]:
            detail += "".join(
                f"\ncell {k}: {reports.one_line(v)}"
                for k, v in sorted(report["cell_errors"].items(), key=lambda kv: int(kv[0]))
            )
    tests = [
        {
            "name": q,
            "score": scores[q],
            "max_score": possible[q],
            "visibility": "visible",
            "output_format": "md",
            "output": "\n".join(reports.question_lines(outcomes[q])),
        }
        for q in questions
    ]
    how = (
        "not run as root: the code was not isolated"
        if os.geteuid()
        else "the code ran as a uid of its own" + (" in bubblewrap" if nb and prefix else "")
    )
    output = f"Status: {status} ({how})" + (f"\n\n{detail}" if detail else "")
    return tests, output, nb


def main(root="/autograder", isolation="auto"):
    """Grade the submission in ``root`` (laid out like ``/autograder``) into its results.json,
    with the ``isolation`` of :data:`ISOLATIONS`."""
    if isolation not in ISOLATIONS:
        raise SystemExit(f"isolation must be one of {', '.join(ISOLATIONS)}, got {isolation!r}")
    root = Path(root).resolve()
    source = Path(__file__).resolve().parent
    lock(source, root / "results", root / "submission")
    written_file = source / WRITTEN
    written = json.loads(written_file.read_text()) if written_file.is_file() else []
    lib = Path(tempfile.mkdtemp(prefix="kinlab-lib-"))  # what the worker may read
    shutil.copytree(
        source / "files" / "kinlab", lib / "kinlab", ignore=shutil.ignore_patterns("__pycache__")
    )
    shutil.copy(source / KIT / "runner.py", lib / "runner.py")
    os.chmod(lib, 0o755)
    sys.path[:0] = [str(source), str(lib)]  # the grading kit, and kinlab as students have it
    from grading import submissions

    tests, output, nb = grade(source, root / "submission", lib, isolation)
    tests += _written_entries(nb, written, submissions)
    results = {
        "score": sum(t.get("score", 0) for t in tests),
        "output": output,
        "visibility": "visible",
        "stdout_visibility": "hidden",
        "tests": tests,
    }
    (root / "results" / "results.json").write_text(json.dumps(results, indent=1), encoding="utf-8")
    shutil.rmtree(lib, ignore_errors=True)


if __name__ == "__main__":
    main(*sys.argv[1:3])
