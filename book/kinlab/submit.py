"""The export cell's helper: a quiet ``grader.export`` when all is well, a loud one when not.

otter's ``grader.export(run_tests=True)`` grades the exported zip in a fresh kernel and turns
whatever that process wrote on stderr into a ``RuntimeWarning``, printed in red under the export
cell, where it reads as "the export failed". ipykernel 7 always writes one line there ("Kernel is
running over TCP without encryption ..."), and on a loaded machine more of its own chatter ("Parent
appears to have exited, shutting down.", "IOStream.flush timed out"): harmless, and nothing the
student can act on. A real failure never shows only there: when the grading kernel dies, otter finds
no results and raises, and the kernel's traceback is in the warning. So :func:`hide_kernel_chatter`
hides that one warning unless it holds a traceback; the student's own warnings (numpy's
``RuntimeWarning`` included) are untouched, and a traceback still shows in full.

>>> import warnings
>>> with warnings.catch_warnings(record=True) as seen:
...     warnings.simplefilter("always")
...     hide_kernel_chatter()
...     for text in (TCP_WARNING, "IOStream.flush timed out", "Traceback (most recent call last): ..."):
...         warnings.warn_explicit(text, RuntimeWarning, "utils.py", 115, module=OTTER_MODULE)
...     warnings.warn("divide by zero encountered in divide", RuntimeWarning)
>>> [str(w.message) for w in seen]
['Traceback (most recent call last): ...', 'divide by zero encountered in divide']
"""

import warnings

__all__ = ["OTTER_MODULE", "TCP_WARNING", "hide_kernel_chatter"]

TCP_WARNING = ("[IPKernelApp] WARNING | Kernel is running over TCP without encryption. All "
               "communication (including code and outputs) is sent in plain text and is "
               "susceptible to eavesdropping. Use IPC transport or launch with kernel "
               "manager-provisioned CurveZMQ keys to enable transport encryption.")
"""The line ipykernel 7.4 writes on stderr at every start over TCP (``kernelapp.py``)."""

OTTER_MODULE = "otter.check.utils"
"""The module whose ``grade_zip_file`` warns with the grading process's stderr."""

_NO_TRACEBACK = r"(?s)(?!.*Traceback \(most recent call last\))"
"""Matches (at the start) any text that holds no Python traceback."""


def hide_kernel_chatter():
    """Ignore otter's stderr ``RuntimeWarning`` of the export's grading, unless it is a traceback."""
    warnings.filterwarnings("ignore", message=_NO_TRACEBACK, category=RuntimeWarning,
                            module=OTTER_MODULE.replace(".", r"\.") + r"\Z")
