"""``python -m grader``: the instructor's command line, every subcommand and option in one place.

Each subcommand is a parser here and a plain function in its module (``assign.assign``,
``grade.grade``, ...); a default is taken from that function's signature, never typed twice, and
the assignment names come from :data:`grader.bank.ASSIGNMENTS`. Results go to stdout, log
lines (INFO, or DEBUG with ``-v``) and errors to stderr; a bad command line exits with status 2.

>>> parser().parse_args(["grade", "rotations", "subs/"]).timeout  # grade()'s own default
60.0
"""

import argparse
import importlib
import inspect
import logging
import shlex
import sys
import zipfile
from pathlib import Path

from . import ROOT, system
from .bank import ASSIGNMENTS, assignment
from .exercises import assign, gradescope
from .grade import written
from .site import build as site

log = logging.getLogger(__name__)

PACKAGES = ("numpy", "matplotlib", "ipywidgets", "otter", "jupyter_book", "solutions", "kinlab")
"""What ``build`` imports first, to diagnose an incomplete ``pip install``."""


class UsageError(Exception):
    """A bad command line found after parsing (exit status 2, the message on stderr)."""


def default(func, name):
    """The default of parameter ``name`` of ``func``: the one place a CLI default comes from.

    >>> default(assign.assign, "out").name
    '_build'
    """
    return inspect.signature(func).parameters[name].default


def assignment_name(text):
    """argparse ``type`` of an assignment argument: the name, or a usage error listing the names.

    >>> assignment_name("arm2r")
    'arm2r'
    """
    try:
        return assignment(text).name
    except ValueError as err:
        raise argparse.ArgumentTypeError(str(err)) from None


def check_install():
    """Import every package of the project; returns the problems found (empty when all import)."""
    problems = []
    for name in PACKAGES:
        try:
            importlib.import_module(name)
        except Exception as err:  # noqa: BLE001 - report, do not crash: this is the diagnosis
            problems.append(f"cannot import {name}: {err}")
    return problems


# --------------------------------------------------------------------------- the subcommands


def setup():
    """Install everything the tests and the build need that PyPI cannot (:mod:`grader.system`)
    and vendor the site's assets; returns one line per item saying where it is."""
    lines = [f"{prog.package} ok: {system.ensure(prog)}" for prog in system.PROGRAMS]
    how = "vendored now" if site.vendor_assets() else "already vendored"
    lines.append(f"site assets ok: {site.VENDOR} ({how})")
    return lines


def cmd_setup(args):
    """``python -m grader setup``: :func:`setup`, announcing each step."""
    for line in setup():
        print(line)
    return 0


def cmd_build(args):
    problems = check_install()
    if problems:
        raise RuntimeError("; ".join(problems))
    print(f"install ok: {', '.join(PACKAGES)}")
    cmd_setup(args)
    from .site.exercises import refresh  # student notebooks, autograders: the site shows them

    try:
        done = refresh()  # otter assign on every master, skipped when nothing changed
    except (RuntimeError, ValueError) as err:
        raise RuntimeError(f"otter assign failed: {err}") from err
    print(f"assign ok: {', '.join(done) + ' rebuilt' if done else 'all exercises current'}")
    if cmd_site(args):
        return 1
    from .grade import grade_samples  # last: grade the bundled sample submissions

    return 1 if grade_samples() else 0


def cmd_site(args):
    try:
        done = site.build_site(fresh=getattr(args, "fresh", False))
    except site.SiteBuildError as err:
        raise RuntimeError(f"site build failed: {err}") from err
    how = "every page re-executed" if done.refreshed else "incremental"
    print(f"site ok: {done.html} in {done.seconds:.1f} s ({how})")
    return 0


def cmd_assign(args):
    names = args.assignments or list(ASSIGNMENTS)
    if args.sync:
        for n in names:
            print("synced", assign.write_master(n).relative_to(ROOT))
        return 0
    for n, (student, zip_path) in assign.assign(names, args.out).items():
        print(f"{n}: {student}/{n}.ipynb, {zip_path}")
    return 0


def cmd_grade(args):
    """0 if every row is graded, 1 if some row needs a look."""
    from kinlab.checks import counted

    from .grade import grade

    try:
        run = grade(args.assignment, args.submissions, args.out, args.jobs, args.timeout)
    except ValueError as err:
        raise UsageError(str(err)) from err
    print(run.summary, end="")
    print(
        f"gradebook: {run.out / 'gradebook.csv'} ({run.graded_now} graded now, "
        f"{run.skipped} already in the journal, {run.seconds:.1f} s)"
    )
    if run.written:
        print(
            f"written answers: {run.written}; put their scores in "
            f"{run.written.with_name(written.SCORES)}, then run: python -m grader hand-scores "
            f"{args.assignment} {shlex.quote(str(run.out))}"
        )
    look = {s: n for s, n in run.statuses.items() if n and s != "graded"}
    if look:
        k = sum(look.values())
        print(
            f"{k} of {counted(len(run.entries), 'row')} need{'s' * (k == 1)} a look ("
            + ", ".join(f"{n} {s}" for s, n in look.items())
            + "): see their detail column"
        )
        return 1
    return 0


def cmd_try_zip(args):
    try:
        results = gradescope.run_like_gradescope(
            args.zip, args.submission, keep=args.keep, progress=True
        )
    except (OSError, KeyError, zipfile.BadZipFile) as err:
        raise RuntimeError(str(err)) from err
    print("\n".join(gradescope.describe(results)))
    if args.keep:
        print(f"results: {Path(args.keep) / 'results' / 'results.json'}")
    return 0


def cmd_hand_scores(args):
    folder = Path(args.folder)
    try:
        ungraded = written.merge(
            folder / "gradebook.csv", folder / written.SCORES, written.points(args.assignment)
        )
    except (ValueError, OSError) as err:
        raise UsageError(str(err)) from err
    print(f"merged {folder / written.SCORES} into {folder / 'gradebook.csv'}")
    if ungraded:
        print(
            f"not graded yet (counted as 0): {len(ungraded)}: "
            + ", ".join(f"{s} {q}" for s, q in ungraded[:10])
        )
    return 0


# --------------------------------------------------------------------------- the parser


def parser():
    """The parser of every subcommand (``--help`` of each lists its options and defaults)."""
    from .grade import grade

    names = ", ".join(ASSIGNMENTS)
    verbose = argparse.ArgumentParser(add_help=False)
    verbose.add_argument(
        "-v",
        "--verbose",
        action="store_true",
        default=argparse.SUPPRESS,
        help="log every step (DEBUG) instead of the main ones (INFO)",
    )
    p = argparse.ArgumentParser(
        prog="python -m grader",
        parents=[verbose],
        description="The course-book's instructor tooling: build the site "
        "and the exercises, grade submissions, merge hand scores.",
    )
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    def command(name, func, help, **kw):
        s = sub.add_parser(name, help=help, description=help, parents=[verbose], **kw)
        s.set_defaults(func=func)
        return s

    command(
        "setup",
        cmd_setup,
        "install what PyPI cannot, saying what and why first: "
        + "; ".join(f"{prog.package} ({prog.why})" for prog in system.PROGRAMS)
        + "; the npm packages of the site's offline JavaScript",
    )
    command(
        "build",
        cmd_build,
        "the main job: set up, build the student notebooks, autograders "
        "and site, and grade the bundled sample submissions",
    )
    s = command(
        "site",
        cmd_site,
        "build the static site into _build/html (jupyter-book -W, "
        "offline assets, outputs refreshed when solutions/ or kinlab/ change)",
    )
    s.add_argument("--fresh", action="store_true", help="re-execute and re-render every page")

    a = command(
        "assign",
        cmd_assign,
        "run otter assign on the exercise masters: student notebooks and Gradescope autograders",
    )
    a.add_argument(
        "assignments",
        nargs="*",
        metavar="ASSIGNMENT",
        type=assignment_name,
        help=f"assignments to build (default: all of {names})",
    )
    a.add_argument(
        "--out",
        type=Path,
        default=default(assign.assign, "out"),
        metavar="DIR",
        help="output folder (default: _build/ in the checkout)",
    )
    a.add_argument(
        "--sync",
        action="store_true",
        help="only regenerate the test cells of the committed masters from the cases",
    )

    g = command("grade", cmd_grade, "grade submissions in sandboxes: gradebook, feedback, summary")
    g.add_argument("assignment", metavar="ASSIGNMENT", type=assignment_name, help=f"one of {names}")
    g.add_argument(
        "submissions",
        nargs="+",
        metavar="SUBMISSION",
        help=".ipynb files, otter export zips, or folders of them",
    )
    g.add_argument(
        "--out",
        type=Path,
        default=default(grade, "out"),
        metavar="DIR",
        help="output folder (default: _build/grades/ASSIGNMENT/)",
    )
    g.add_argument(
        "--jobs",
        type=int,
        default=default(grade, "jobs"),
        metavar="N",
        help="sandboxes at once (default: one per core)",
    )
    g.add_argument(
        "--timeout",
        type=float,
        default=default(grade, "timeout"),
        metavar="SECONDS",
        help="seconds allowed per submission (default: %(default)s)",
    )

    t = command(
        "try-zip",
        cmd_try_zip,
        "grade one submission with an autograder zip the way "
        "Gradescope runs it (a pip-only venv, otter's run_autograder on a folder laid "
        "out like /autograder)",
    )
    t.add_argument(
        "zip",
        type=Path,
        help=f"the autograder zip, e.g. _build/autograder/{next(iter(ASSIGNMENTS))}-autograder.zip",
    )
    t.add_argument("submission", type=Path, help="a notebook or an otter export zip")
    t.add_argument(
        "--keep",
        type=Path,
        metavar="DIR",
        default=default(gradescope.run_like_gradescope, "keep"),
        help="grade in DIR and leave it (source/, submission/, results/results.json)",
    )

    h = command(
        "hand-scores",
        cmd_hand_scores,
        "merge the hand scores of the written "
        f"questions ({written.SCORES}, next to {written.HTML}) into gradebook.csv",
    )
    h.add_argument("assignment", metavar="ASSIGNMENT", type=assignment_name, help=f"one of {names}")
    h.add_argument("folder", type=Path, help="the grade folder, e.g. _build/grades/ASSIGNMENT")
    return p


class _Formatter(logging.Formatter):
    """Plain message for INFO and DEBUG, ``warning: ...``/``error: ...`` above."""

    def format(self, record):
        text = super().format(record)
        return text if record.levelno < logging.WARNING else f"{record.levelname.lower()}: {text}"


def configure_logging(verbose=False):
    """Log to stderr: INFO by default, DEBUG (with the logger's name) when ``verbose``."""
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(_Formatter("%(name)s: %(message)s" if verbose else "%(message)s"))
    root = logging.getLogger()
    root.handlers[:] = [handler]
    root.setLevel(logging.DEBUG if verbose else logging.INFO)
    for noisy in ("matplotlib", "PIL", "asyncio", "urllib3", "fontTools"):
        logging.getLogger(noisy).setLevel(logging.WARNING)


NEEDS_BOOK = ("build", "site", "assign")
"""The subcommands that build from the chapters and masters under ``ROOT / "book"``."""


def main(argv=None):
    """Run the command line; returns the exit status (2 for a bad command line)."""
    p = parser()
    args = p.parse_args(argv)
    configure_logging(getattr(args, "verbose", False))
    try:
        if args.command in NEEDS_BOOK and not (ROOT / "book").is_dir():
            raise UsageError(
                f"{ROOT} holds no book/: run `python -m grader {args.command}` in a "
                "checkout of the course-book (an installed grader has no chapters)"
            )
        return args.func(args)
    except UsageError as err:
        p.exit(2, f"{p.prog} {args.command}: error: {err}\n")
    except (RuntimeError, system.SetupError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 1
