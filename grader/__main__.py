"""Command line of the instructor tooling: ``python -m grader --help``."""

import sys

from .cli import main

sys.exit(main())
