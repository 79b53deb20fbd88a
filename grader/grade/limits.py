"""Every limit of grading a submission, in one record (seconds, bytes, counts).

One :class:`Limits` goes with each submission's sandbox task: the sandbox sets the resources of
its run from it (:mod:`.sandbox`: time, memory, processes, files, output), the job carries the
runner's share to the program inside (:meth:`Limits.job`: the time of a cell, of a call and of the
whole run; how much a worker may print and send; how often it may be started again), the report
read back is bounded by it (:mod:`.protocol`: cell errors, notes), and so is reading the
submission at all (:mod:`.submissions`: notebook and zip sizes, entries, names). The Gradescope
zip's run script reads the same record from the kit it ships. The texts inside a report (a
message of 300 characters...) are the data contract of :mod:`kinlab.schema`, which the student
side shares, and stay there; so does the runner's cap on the job it reads before it knows any.

>>> limits = Limits.grading(10)
>>> limits.cpu, limits.job()["call_timeout"], limits.job()["budget"], limits.output
(12, 2.5, 8.5, 2097152)
>>> Limits(wall=0)
Traceback (most recent call last):
...
ValueError: Limits.wall must be a positive number, got 0
"""

from dataclasses import dataclass, fields


@dataclass(frozen=True)
class Limits:
    """The limits of one sandbox run and of the grading around it (defaults: a generic sandbox run;
    :meth:`grading` gives those of a submission)."""

    # the sandbox: resources of the run
    wall: float = 60.0
    """Seconds the whole run may take (the submission's ``--timeout``)."""
    cpu: int = 60
    memory: int = 1 << 30
    processes: int = 32
    """Processes of one sandbox (its own pids cgroup, user namespace or uid)."""
    uid_processes: int = 64
    """Processes of the worker's uid where no sandbox counts them (a Gradescope container)."""
    file_size: int = 16 << 20
    open_files: int = 64
    tmpfs: int = 64 << 20
    output: int = 1 << 20
    """Bytes of the sandbox's stdout and stderr read (the rest is cut, and the row says so)."""
    channel: int = 16 << 20
    """Bytes of the report the sandbox may send back."""
    cpus: float = 1.0
    # the runner inside, carried in the job
    worker_output: int = 1 << 20
    """Bytes a worker may print before it is stopped."""
    output_kept: int = 16 << 10
    """Bytes of a worker's output kept for the report."""
    message: int = 32 << 20
    """Bytes of one line a worker sends its supervisor."""
    restarts: int = 12
    """Workers started again after one hung or died, at most."""
    # the report read back
    cell_errors: int = 500
    notes: int = 50
    # reading a submission
    notebook: int = 16 << 20
    zip: int = 64 << 20
    zip_entries: int = 1000
    unzipped: int = 256 << 20
    name: int = 100
    """Characters of a row's name (longer names end in a digest)."""

    def __post_init__(self):
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not value > 0:
                raise ValueError(f"Limits.{f.name} must be a positive number, got {value!r}")

    @classmethod
    def grading(cls, timeout=60.0, **changes):
        """The limits of grading one submission in ``timeout`` seconds: its CPU time is the wall
        time and 2 s more, and twice the default output is read (the runner's own lines)."""
        return cls(**{"wall": timeout, "cpu": int(timeout) + 2, "output": 2 << 20, **changes})

    @property
    def cell_timeout(self):
        """Seconds one code cell may take."""
        return min(20.0, self.wall / 2)

    @property
    def call_timeout(self):
        """Seconds one graded call may take."""
        return min(5.0, self.wall / 4)

    @property
    def budget(self):
        """Seconds the runner may spend in all, leaving the sandbox time to report."""
        return max(0.5, self.wall * 0.9 - 0.5)

    def job(self):
        """The runner's share, as the job carries it (:mod:`grader.grade.runner`)."""
        return {
            "cell_timeout": self.cell_timeout,
            "call_timeout": self.call_timeout,
            "budget": self.budget,
            "output": self.worker_output,
            "output_kept": self.output_kept,
            "message": self.message,
            "restarts": self.restarts,
        }
