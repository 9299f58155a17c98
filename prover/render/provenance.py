"""Which program wrote a document, and with which program to check it.

* :func:`checked_with` — the "How to check" sentence of every certificate and report
  names the command and the package that provides it, ``subdivision-prover``, without a
  version.  The certificate's ``generator`` field (which program wrote it, with which
  libraries) is not verified by the checker (nothing could verify it: any writer can put
  any string there), so no rendered document shows it: shown = verified
  (docs/certificate-format.md, "Provenance").
* :func:`git_commit` — the commit of the source tree, read with ``git rev-parse HEAD``
  only when the package runs from a git checkout (a ``.git`` beside the ``prover``
  package).  It is **never written into a file**: certificates (JSON, .md, .tex) and
  reports must stay byte-identical from one commit to the next (``make artifacts``,
  tests/test_artifacts.py), so the commit appears only in terminal output
  (``prover report``, ``prover --version``).
"""

from __future__ import annotations

import os
import re
import subprocess
from importlib import metadata

__all__ = ["PACKAGE", "package_text", "checked_with", "git_commit", "provenance_line"]

PACKAGE = "subdivision-prover"
_COMMIT = re.compile(r"[0-9a-f]{40}")


def package_text(cert: dict, st) -> str:
    """``(the command of the Python package subdivision-prover, pip install subdivision-prover)``;
    ``cert`` is not read: its ``generator`` version is not verified (module docstring)."""
    return "(the command of the Python package " + st.text(PACKAGE) + ", " + st.code(f"pip install {PACKAGE}") + ")"


def checked_with(cert: dict, st, files: str) -> str:
    """``prover check FILES`` (the package subdivision-prover), typeset for ``st``."""
    return st.code(f"prover check {files}") + " " + package_text(cert, st)


def git_commit() -> str | None:
    """``git rev-parse HEAD`` of the checkout the package runs from, or None (installed from a
    wheel, no git, not a checkout, or any failure).  For terminal output only (module docstring)."""
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # above prover/
    if not os.path.exists(os.path.join(root, ".git")):
        return None
    try:
        out = subprocess.run(["git", "-C", root, "rev-parse", "HEAD"], capture_output=True, text=True, timeout=5,
                             check=False)
    except (OSError, subprocess.SubprocessError):
        return None
    commit = out.stdout.strip()
    return commit if out.returncode == 0 and _COMMIT.fullmatch(commit) else None


def provenance_line() -> str:
    """``subdivision-prover 0.1.0 (git commit 0123abc…)`` for the terminal."""
    commit = git_commit()
    try:
        version = metadata.version(PACKAGE)
    except metadata.PackageNotFoundError:  # pragma: no cover (running from an uninstalled tree)
        version = "unknown version"
    return f"{PACKAGE} {version}" + (f" (git commit {commit})" if commit else "")
