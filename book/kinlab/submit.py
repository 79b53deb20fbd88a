"""The export cell's helper: a quiet ``grader.export`` when all is well, a loud one when not.

otter's ``grader.export(run_tests=True)`` grades the exported zip in a fresh kernel and turns
whatever that kernel wrote on stderr into a ``RuntimeWarning``. ipykernel 7 always writes one
line there, "Kernel is running over TCP without encryption ...": harmless on a student's own
machine, but printed in red under the export cell, where it reads as "the export failed".
:func:`hide_kernel_tcp_warning` hides that warning when the kernel's own warning lines are the only
thing on stderr (the TCP line; "Parent appears to have exited, shutting down." when the grading
process ends before its kernel does, a race of a loaded machine); any other text (a traceback, a
real problem) still shows, the kernel's lines included.

>>> import warnings
>>> with warnings.catch_warnings(record=True) as seen:
...     warnings.simplefilter("always")
...     hide_kernel_tcp_warning()
...     warnings.warn(TCP_WARNING + "\\n", RuntimeWarning)
...     warnings.warn(TCP_WARNING + "\\n" + PARENT_EXITED + "\\n", RuntimeWarning)
...     warnings.warn(TCP_WARNING + "\\nTraceback (most recent call last): ...", RuntimeWarning)
>>> [str(w.message).splitlines()[-1] for w in seen]
['Traceback (most recent call last): ...']
"""

import warnings

__all__ = ["PARENT_EXITED", "TCP_WARNING", "hide_kernel_tcp_warning"]

TCP_WARNING = ("[IPKernelApp] WARNING | Kernel is running over TCP without encryption. All "
               "communication (including code and outputs) is sent in plain text and is "
               "susceptible to eavesdropping. Use IPC transport or launch with kernel "
               "manager-provisioned CurveZMQ keys to enable transport encryption.")
"""The line ipykernel 7.4 writes on stderr at every start over TCP (``kernelapp.py``)."""

PARENT_EXITED = "[IPKernelApp] WARNING | Parent appears to have exited, shutting down."
"""What ipykernel's parent poller logs when the process that started the kernel is gone first."""

_ONLY_KERNEL = r"\s*(\[IPKernelApp\] WARNING \| [^\n]*\s*)+\Z"
"""Only the kernel's own warning lines: never a line of the submission's or a traceback."""


def hide_kernel_tcp_warning():
    """Ignore the ``RuntimeWarning`` whose whole text is the kernel's warning lines (see above)."""
    warnings.filterwarnings("ignore", message=_ONLY_KERNEL, category=RuntimeWarning)
