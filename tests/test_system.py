"""What PyPI cannot install: announced before it runs, or refused with the command to run."""

import logging
import subprocess

import pytest

from grader import system

MISSING = system.Program("/nonexistent/kinlab-test-tool", "kinlab-test-tool", "a test needs it")


def test_a_present_program_is_found_without_installing(monkeypatch):
    monkeypatch.setattr(subprocess, "run", lambda *a, **k: pytest.fail("nothing to install"))
    assert system.ensure(system.Program("/bin/sh", "dash", "a shell")) == "/bin/sh"


def test_not_root_fails_with_the_command(monkeypatch):
    monkeypatch.setattr(system.os, "geteuid", lambda: 1000)
    with pytest.raises(
        system.SetupError,
        match="only root can install it: run `apt-get update && "
        "apt-get install -y --no-install-recommends kinlab-test-tool` as root",
    ):
        system.ensure(MISSING)


def test_no_apt_get_fails_with_the_command(monkeypatch):
    monkeypatch.setattr(system.os, "geteuid", lambda: 0)
    monkeypatch.setattr(system.shutil, "which", lambda name: None)
    with pytest.raises(
        system.SetupError,
        match="there is no apt-get.*apt-get install -y --no-install-recommends kinlab-test-tool",
    ):
        system.ensure(MISSING)


def test_the_install_is_announced_before_it_runs(monkeypatch, caplog):
    monkeypatch.setattr(system.os, "geteuid", lambda: 0)
    monkeypatch.setattr(
        system.shutil, "which", lambda name: f"/usr/bin/{name}" if name == "apt-get" else None
    )
    seen = []

    def fake_run(cmd, **kwargs):
        seen.append((cmd, [r.getMessage() for r in caplog.records]))
        return subprocess.CompletedProcess(cmd, 0, "", "")

    monkeypatch.setattr(system.subprocess, "run", fake_run)
    with (
        caplog.at_level(logging.INFO, logger="grader.system"),
        pytest.raises(system.SetupError, match="still not executable"),
    ):
        system.ensure(MISSING)  # the fake apt-get installs nothing
    assert [cmd for cmd, _ in seen] == system.apt_commands(MISSING)
    announced = seen[0][1]
    assert len(announced) == 1 and "kinlab-test-tool" in announced[0]
    assert "a test needs it" in announced[0] and "apt-get install" in announced[0]
    assert caplog.records[0].levelno == logging.WARNING


def test_no_npm_fails_with_the_command(monkeypatch, tmp_path):
    from grader.site.build import ASSETS, REPO

    monkeypatch.setattr(system.shutil, "which", lambda name: None)
    with pytest.raises(
        system.SetupError,
        match=r"npm was not found.*mathjax@.*"
        r"apt-get install -y nodejs npm.*python -m grader setup",
    ):
        system.npm_ci(REPO / ASSETS, tmp_path)
