"""``python -m grader``: subcommands for instructors."""

import argparse
import importlib


def check_install():
    """Import every package of the project and report what was found; returns problems."""
    problems = []
    for name in ("numpy", "matplotlib", "ipywidgets", "otter", "jupyter_book", "solutions", "kinlab"):
        try:
            importlib.import_module(name)
        except Exception as err:  # report, do not crash: this is the diagnosis
            problems.append(f"cannot import {name}: {err}")
    return problems


def cmd_build(args):
    problems = check_install()
    for p in problems:
        print("error:", p)
    if problems:
        return 1
    print("install ok: numpy, matplotlib, ipywidgets, otter, jupyter_book, solutions, kinlab")
    from .site_exercises import refresh  # student notebooks, autograders: the site shows them

    try:
        done = refresh()  # otter assign on every master, skipped when nothing changed
    except (RuntimeError, ValueError) as err:
        print("error: otter assign failed:", err)
        return 1
    print(f"assign ok: {', '.join(done) + ' rebuilt' if done else 'all exercises current'}")
    if cmd_site(args):
        return 1
    from .grade import grade_samples  # last: grade the bundled sample submissions

    if grade_samples():
        return 1
    return 0


def cmd_site(args):
    """Build the static site into _build/html (offline assets, fresh outputs, -W)."""
    from .site import SiteBuildError, build_site

    try:
        done = build_site(fresh=getattr(args, "fresh", False))
    except SiteBuildError as err:
        print("error: site build failed:", err)
        return 1
    how = "every page re-executed" if done.refreshed else "incremental"
    print(f"site ok: {done.html} in {done.seconds:.1f} s ({how})")
    return 0


def parser():
    p = argparse.ArgumentParser(prog="python -m grader", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
    b = sub.add_parser("build", help="the main job: build the site, student notebooks and "
                       "autograders, and grade the bundled sample submissions")
    b.set_defaults(func=cmd_build)
    s = sub.add_parser("site", help="build the static site into _build/html (jupyter-book -W, "
                       "offline assets, outputs refreshed when solutions/ or kinlab/ change)")
    s.add_argument("--fresh", action="store_true", help="re-execute and re-render every page")
    s.set_defaults(func=cmd_site)
    from .assign import add_parser as add_assign_parser

    add_assign_parser(sub)
    from .grade import add_parser as add_grade_parser

    add_grade_parser(sub)
    from .gradescope import add_parser as add_try_zip_parser

    add_try_zip_parser(sub)
    from .written import add_parser as add_hand_scores_parser

    add_hand_scores_parser(sub)
    return p


def main(argv=None):
    args = parser().parse_args(argv)
    return args.func(args)
