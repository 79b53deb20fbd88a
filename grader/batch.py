"""The batch grader moved to :mod:`grader.grade` (submissions, protocol, scoring, reports,
command); this name stays importable for code written against it."""

from .grade import *  # noqa: F401,F403
from .grade import __all__  # noqa: F401
