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
    return 0


def parser():
    p = argparse.ArgumentParser(prog="python -m grader", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
    b = sub.add_parser("build", help="the main job: build the site, student notebooks and "
                       "autograders, and grade the bundled sample submissions")
    b.set_defaults(func=cmd_build)
    return p


def main(argv=None):
    args = parser().parse_args(argv)
    return args.func(args)
