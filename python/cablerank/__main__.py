"""The ``cablerank`` command, for the console script and ``python -m cablerank``.

It runs the same code as the Rust binary (``cablerank_cli::run``, through the native
module); the process exits with its exit code.
"""

from __future__ import annotations

import signal
import sys
import threading
from typing import Optional, Sequence

from . import _native


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Run ``cablerank`` with ``argv`` (the arguments after the program name; default
    ``sys.argv[1:]``) and return its exit code (the console script exits with it)."""
    args = list(sys.argv[1:] if argv is None else argv)
    # The command runs in Rust with the GIL released: let Ctrl-C end it as it ends the Rust
    # binary, instead of waiting for the command to return to Python.
    in_main_thread = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGINT, signal.SIG_DFL) if in_main_thread else None
    try:
        # Rust writes to the process's file descriptors directly: flush Python's first.
        sys.stdout.flush()
        sys.stderr.flush()
        return _native.main(["cablerank", *args])
    finally:
        if in_main_thread:
            signal.signal(signal.SIGINT, previous)


if __name__ == "__main__":
    sys.exit(main())
