"""What PyPI cannot install: Debian's ``chromium`` and ``bubblewrap``, the site's npm packages.

The project's one place for them. Every installation is announced before it runs (a WARNING that
names the package, why the project needs it and the command), ``python -m grader setup`` runs them
all ahead of time, and where this machine cannot install (not root, no ``apt-get``, no ``npm``) the
error gives the command to run by hand. Nothing here runs when the program is already there.

>>> [prog.package for prog in PROGRAMS]
['chromium', 'bubblewrap']
>>> " && ".join(" ".join(c) for c in apt_commands(BUBBLEWRAP))
'apt-get update && apt-get install -y --no-install-recommends bubblewrap'
"""

import json
import logging
import os
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

log = logging.getLogger(__name__)


class SetupError(RuntimeError):
    """A program or package is missing and could not be installed; the message says how to."""


@dataclass(frozen=True)
class Program:
    """An executable the project needs, the Debian package that provides it, and why."""

    path: str
    package: str
    why: str


CHROMIUM = Program(
    "/usr/bin/chromium", "chromium", "the browser tests drive the built site in headless Chromium"
)
BUBBLEWRAP = Program(
    "/usr/bin/bwrap", "bubblewrap", "the batch grader runs every submission in a bubblewrap sandbox"
)
PROGRAMS = (CHROMIUM, BUBBLEWRAP)
NPM_CI = ["ci", "--ignore-scripts", "--no-audit", "--no-fund"]


def apt_commands(program: Program) -> list[list[str]]:
    """The commands that install ``program`` (run as root)."""
    return [
        ["apt-get", "update"],
        ["apt-get", "install", "-y", "--no-install-recommends", program.package],
    ]


def find(program: Program) -> str | None:
    """The executable of ``program`` if this machine has it (at its path or on PATH), else None.

    >>> find(Program("/bin/sh", "dash", "a shell"))
    '/bin/sh'
    """
    if os.access(program.path, os.X_OK):
        return program.path
    return shutil.which(os.path.basename(program.path))


def ensure(program: Program) -> str:
    """The executable of ``program``, installing its Debian package first (announced) if missing.

    Raises :class:`SetupError` with the command to run when it cannot install.
    """
    found = find(program)
    if found:
        return found
    commands = " && ".join(" ".join(c) for c in apt_commands(program))
    if os.geteuid() != 0:
        raise SetupError(
            f"{program.path} is missing ({program.why}) and only root can install "
            f"it: run `{commands}` as root"
        )
    if shutil.which("apt-get") is None:
        raise SetupError(
            f"{program.path} is missing ({program.why}) and there is no apt-get: "
            f"install the package that provides it (Debian: `{commands}`)"
        )
    log.warning("installing Debian's %s: %s; running `%s`", program.package, program.why, commands)
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    for cmd in apt_commands(program):
        done = subprocess.run(cmd, env=env, capture_output=True, text=True)
        if done.returncode:
            raise SetupError(
                f"{' '.join(cmd)} failed with exit code {done.returncode}:\n"
                f"{(done.stdout + done.stderr)[-2000:]}"
            )
    if not os.access(program.path, os.X_OK):
        raise SetupError(
            f"apt-get installed {program.package} but {program.path} is still not executable"
        )
    log.info("installed %s: %s", program.package, program.path)
    return program.path


def npm_ci(assets: Path, workdir: Path) -> Path:
    """``npm ci`` the packages pinned in ``assets`` (package.json, package-lock.json) in
    ``workdir``, announced first; returns its node_modules.

    Keep ``workdir`` outside the repo or in a hidden folder: Jupyter Book globs every visible
    file under the source folder on each build, and node_modules holds thousands (the site
    assets' about 12,000: +9 s a build).
    """
    assets, workdir = Path(assets), Path(workdir)
    for name in ("package.json", "package-lock.json"):
        shutil.copy2(assets / name, workdir / name)
    spec = json.loads((assets / "package.json").read_text(encoding="utf-8"))
    packages = ", ".join(f"{k}@{v}" for k, v in spec.get("dependencies", {}).items())
    npm = shutil.which("npm")
    if npm is None:
        raise SetupError(
            f"npm was not found on PATH; it installs {packages} "
            f"({spec.get('description', assets)}): install Node.js and npm "
            "(Debian: `apt-get install -y nodejs npm`), then run "
            "`python -m grader setup`"
        )
    cmd = [npm, *NPM_CI]
    log.warning(
        "installing npm packages %s (%s): running `npm %s` in %s",
        packages,
        spec.get("description", assets),
        " ".join(NPM_CI),
        workdir,
    )
    done = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True)
    if done.returncode:
        raise SetupError(
            f"`{' '.join(cmd)}` for {assets / 'package-lock.json'} failed "
            f"({done.returncode}):\n" + (done.stdout + done.stderr)[-3000:]
        )
    return workdir / "node_modules"
