"""Install a program from Debian's packages when it is missing (Chromium, bubblewrap).

The tests and the sandbox need programs that PyPI does not ship; this is the project's one way of
getting them: ``apt-get update`` then ``apt-get install -y``, as root, from the registry.
"""

import os
import shutil
import subprocess


def ensure_program(path, package):
    """Return the executable ``path``, installing the Debian ``package`` that provides it if missing.

    >>> ensure_program("/bin/sh", "dash")
    '/bin/sh'
    """
    if os.access(path, os.X_OK):
        return path
    found = shutil.which(os.path.basename(path))
    if found:
        return found
    if os.geteuid() != 0:
        raise RuntimeError(f"{path} is missing and only root can install it: "
                           f"run `apt-get update && apt-get install -y {package}` as root")
    if shutil.which("apt-get") is None:
        raise RuntimeError(f"{path} is missing and there is no apt-get to install {package} with")
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    for cmd in (["apt-get", "update"],
                ["apt-get", "install", "-y", "--no-install-recommends", package]):
        done = subprocess.run(cmd, env=env, capture_output=True, text=True)
        if done.returncode:
            raise RuntimeError(f"{' '.join(cmd)} failed with exit code {done.returncode}:\n"
                               f"{(done.stdout + done.stderr)[-2000:]}")
    if not os.access(path, os.X_OK):
        raise RuntimeError(f"apt-get installed {package} but {path} is still not executable")
    return path
