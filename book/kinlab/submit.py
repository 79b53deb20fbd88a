"""The export cell's helper: a quiet ``grader.export`` when all is well, a loud one when not.

otter's ``grader.export(run_tests=True)`` grades the exported zip in a fresh kernel and turns
whatever that process wrote on stderr into a ``RuntimeWarning``, printed in red under the export
cell, where it reads as "the export failed". ipykernel 7 always writes one line there ("Kernel is
running over TCP without encryption ..."), and on a loaded machine more of its own chatter as it
shuts down ("Parent appears to have exited", a ``zmq.error.ZMQError`` traceback from one of its
threads): harmless, and nothing the student can act on, once the grading came back. So
:func:`quiet_export` holds those warnings back while the export runs and drops them if it
succeeds; if it fails, they are shown (they explain why) and the error is raised as before. Other
warnings pass through either way.

>>> import warnings
>>> def export(fail=False):
...     warnings.warn_explicit(TCP_WARNING, RuntimeWarning, OTTER_FILE, 115)
...     warnings.warn("a warning of otter's own", UserWarning)
...     if fail:
...         raise EOFError("no results came back")
>>> with warnings.catch_warnings(record=True) as seen:
...     warnings.simplefilter("always")
...     with quiet_export():
...         export()
>>> [str(w.message) for w in seen]
["a warning of otter's own"]
>>> with warnings.catch_warnings(record=True) as seen:
...     warnings.simplefilter("always")
...     try:
...         with quiet_export():
...             export(fail=True)
...     except EOFError:
...         pass
>>> [str(w.message)[:30] for w in seen]
['[IPKernelApp] WARNING | Kernel', "a warning of otter's own"]
"""

import warnings
from contextlib import contextmanager

__all__ = ["OTTER_FILE", "TCP_WARNING", "quiet_export"]

TCP_WARNING = ("[IPKernelApp] WARNING | Kernel is running over TCP without encryption. All "
               "communication (including code and outputs) is sent in plain text and is "
               "susceptible to eavesdropping. Use IPC transport or launch with kernel "
               "manager-provisioned CurveZMQ keys to enable transport encryption.")
"""The line ipykernel 7.4 writes on stderr at every start over TCP (``kernelapp.py``)."""

OTTER_FILE = "site-packages/otter/check/utils.py"
"""Where otter's ``grade_zip_file`` warns with the grading process's stderr (its file's tail)."""


def _is_chatter(w):
    """The grading process's stderr, as otter warns it (a RuntimeWarning from its utils.py)."""
    return issubclass(w.category, RuntimeWarning) and \
        w.filename.replace("\\", "/").endswith(OTTER_FILE.split("site-packages/")[1])


@contextmanager
def quiet_export():
    """Run ``grader.export(...)`` inside: the grading process's stderr warning is dropped when the
    export succeeds and shown when it fails (see above)."""
    failed, seen = True, []
    try:
        with warnings.catch_warnings(record=True) as seen:
            warnings.simplefilter("always")
            yield
        failed = False
    finally:  # outside catch_warnings again: what is replayed is shown, not recorded
        for w in seen:
            if failed or not _is_chatter(w):
                warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
