"""The command line: every subcommand's help, and usage errors on stderr with exit status 2."""

import logging
import os
import subprocess
import sys
from pathlib import Path

import pytest

from grader import cli
from grader.bank import ASSIGNMENTS

ROOT = Path(__file__).resolve().parents[1]
COMMANDS = ["setup", "build", "site", "assign", "grade", "try-zip", "hand-scores"]


def grader(*args):
    return subprocess.run(
        [sys.executable, "-m", "grader", *args],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=120,
    )


def test_help_lists_every_subcommand():
    done = grader("--help")
    assert done.returncode == 0 and done.stderr == ""
    for command in COMMANDS:
        assert command in done.stdout
    assert "--verbose" in done.stdout


@pytest.mark.parametrize("command", COMMANDS)
def test_subcommand_help(command):
    done = grader(command, "--help")
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith(f"usage: python -m grader {command}")
    assert "--verbose" in done.stdout


@pytest.mark.parametrize("command", ["assign", "grade", "hand-scores"])
def test_help_names_the_assignments_from_the_registry(command):
    text = " ".join(grader(command, "--help").stdout.split())
    assert ", ".join(ASSIGNMENTS) in text


def test_defaults_come_from_the_functions():
    from grader.grade import grade

    args = cli.parser().parse_args(["grade", "rotations", "subs/"])
    assert args.timeout == cli.default(grade, "timeout") and args.jobs is None
    assert "default: 60.0" in " ".join(grader("grade", "--help").stdout.split())


@pytest.mark.parametrize(
    "args",
    [
        ["grade", "nope", "subs/"],
        ["assign", "rotations", "nope"],
        ["hand-scores", "nope", "folder"],
    ],
)
def test_bad_assignment_is_a_usage_error(args):
    done = grader(*args)
    assert done.returncode == 2 and done.stdout == ""
    assert "assignment must be one of" in done.stderr and "'nope'" in done.stderr
    assert f"usage: python -m grader {args[0]}" in done.stderr


@pytest.mark.parametrize(
    "args",
    [
        ["grade", "rotations", "subs/", "--bogus"],
        ["grade", "rotations", "subs/", "--timeout", "soon"],
        ["frobnicate"],
        [],
    ],
)
def test_bad_option_is_a_usage_error(args):
    done = grader(*args)
    assert done.returncode == 2 and done.stdout == ""
    assert "error:" in done.stderr


def test_subcommand_errors_go_to_stderr_with_2(tmp_path):
    """Errors found after parsing (a non-positive timeout, a missing gradebook) are usage errors."""
    bad = grader("grade", "rotations", str(tmp_path), "--timeout", "-1")
    assert bad.returncode == 2 and "timeout must be a positive number" in bad.stderr
    assert bad.stdout == ""
    missing = grader("hand-scores", "arm2r", str(tmp_path / "nowhere"))
    assert missing.returncode == 2 and missing.stdout == "" and "error:" in missing.stderr


def test_verbose_turns_on_debug():
    root = logging.getLogger()
    before = root.handlers[:], root.level
    try:
        cli.configure_logging(verbose=True)
        assert root.level == logging.DEBUG
        cli.configure_logging()
        assert root.level == logging.INFO
    finally:
        root.handlers[:], root.level = before[0], before[1]


def test_readme_shows_the_current_help():
    """The README quotes ``grade --help`` (at 100 columns): it must be what the parser prints."""
    done = subprocess.run(
        [sys.executable, "-m", "grader", "grade", "--help"],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=120,
        env={**os.environ, "COLUMNS": "100"},
    )
    assert done.returncode == 0
    assert f"$ python -m grader grade --help\n{done.stdout}```" in (ROOT / "README.md").read_text()


@pytest.mark.parametrize("command", [[], ["grade"]], ids=["top", "grade"])
def test_the_instructors_guide_quotes_the_help_as_printed(command):
    """docs/instructors.md quotes ``--help`` (at 100 columns): it must be what the parser prints."""
    done = subprocess.run(
        [sys.executable, "-m", "grader", *command, "--help"],
        text=True,
        capture_output=True,
        cwd=ROOT,
        timeout=120,
        env={**os.environ, "COLUMNS": "100"},
    )
    assert done.returncode == 0
    shown = " ".join(["python -m grader", *command, "--help"])
    assert f"$ {shown}\n{done.stdout}```" in (ROOT / "docs" / "instructors.md").read_text()
