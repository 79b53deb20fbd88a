"""Find the headless browser the site tests drive, installing Debian's Chromium when it is missing.

Playwright's own browser download needs the internet; we use Debian's ``chromium`` package instead
(``executable_path``) and the flags below, which keep Chromium from phoning home.

>>> CHROMIUM_ARGS[0]
'--no-sandbox'
"""

import os
import shutil
import subprocess

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]


def _run(cmd):
    """Run an apt command, raising with its output when it fails."""
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    done = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if done.returncode:
        tail = (done.stdout + done.stderr)[-2000:]
        raise RuntimeError(f"{' '.join(cmd)} failed with exit code {done.returncode}:\n{tail}")


def ensure_chromium(path=CHROMIUM):
    """Return the path of a Chromium executable, installing Debian's ``chromium`` if missing.

    Needs root (``apt-get update`` then ``apt-get install -y chromium``) when it installs.

    >>> ensure_chromium() == CHROMIUM  # doctest: +SKIP
    True
    """
    if os.access(path, os.X_OK):
        return path
    if os.geteuid() != 0:
        raise RuntimeError(f"{path} is missing and only root can install it: "
                           "run `apt-get update && apt-get install -y chromium` as root")
    if shutil.which("apt-get") is None:
        raise RuntimeError(f"{path} is missing and there is no apt-get to install it with")
    _run(["apt-get", "update"])
    _run(["apt-get", "install", "-y", "--no-install-recommends", "chromium"])
    if not os.access(path, os.X_OK):
        raise RuntimeError(f"apt-get installed chromium but {path} is still not executable")
    return path
