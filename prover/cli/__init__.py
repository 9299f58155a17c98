"""The command line: ``prover ...`` (argparse, exit codes, terminal output).

:func:`main` is the console entry point.  It imports the command modules only
inside its own ``try``, so that Ctrl-C at any moment, even while the heavy
modules load, ends with one line and exit code 130 (128 + SIGINT), never a
traceback.
"""

import sys

__all__ = ["main"]


def _entry(argv=None) -> int:
    """Run ``prover`` (``argv``: the arguments, default ``sys.argv[1:]``); the exit code."""
    try:
        from prover.cli.main import main as run
    except KeyboardInterrupt:
        print("prover: interrupted", file=sys.stderr)
        return 130
    finally:
        # importing the submodule prover.cli.main binds the name ``main`` of this package to it:
        # ``prover.cli.main`` stays this function
        globals()["main"] = _entry
    try:
        return run(argv)
    except KeyboardInterrupt:
        print("prover: interrupted", file=sys.stderr)
        return 130


main = _entry
