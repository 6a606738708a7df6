"""The `airbrush` command of a pip-installed package: runs the CLI program installed inside it."""

import os
import sys
from pathlib import Path


def main():
    """Replaces this process with airbrush/_bin/airbrush and the same arguments."""
    program = Path(__file__).with_name("_bin") / "airbrush"
    if not os.access(program, os.X_OK):
        sys.stderr.write(f"airbrush: {program}: the command-line program is not installed with this package "
                         "(pip install builds it; a build tree has it in build/bin)\n")
        return 2
    os.execv(program, ["airbrush", *sys.argv[1:]])
    return 1  # not reached: execv returns only by raising
