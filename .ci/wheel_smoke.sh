#!/usr/bin/env bash
# What `pip install` gives works: build the wheel, install it into a clean venv outside the
# source tree, and run the main commands (certify, check, decide, regularity, render, report)
# from a directory outside the tree.  Any failure fails CI.
#   bash .ci/wheel_smoke.sh [PYTHON]     (default: the project's .venv/bin/python, else python3)
set -euo pipefail
SRC="$(cd "$(dirname "$0")/.." && pwd)"
PY="${1:-}"
if [ -z "$PY" ]; then
    if [ -x "$SRC/.venv/bin/python" ]; then PY="$SRC/.venv/bin/python"; else PY=python3; fi
fi
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT

step() { echo "wheel smoke: $*"; }

step "building the wheel"
# from a clean copy of what the wheel is made of: no stale build/ of the tree can fill a gap
mkdir "$WORK/src"
tar -C "$SRC" --exclude=__pycache__ -cf - pyproject.toml README.md prover | tar -C "$WORK/src" -xf -
"$PY" -m pip wheel --no-deps --quiet -w "$WORK/dist" "$WORK/src"
step "installing $(basename "$WORK"/dist/*.whl) into a clean venv"
"$PY" -m venv "$WORK/venv"
"$WORK/venv/bin/python" -m pip install --quiet "$WORK"/dist/*.whl

cd "$WORK"  # outside the source tree: nothing can come from it
P="$WORK/venv/bin/prover"
"$WORK/venv/bin/python" - "$SRC" <<'PY'
import sys, prover
assert not prover.__file__.startswith(sys.argv[1] + "/"), f"prover imported from the source tree: {prover.__file__}"
PY

step certify;    "$P" certify four-point --smoothness 0 --steps 2 --out D >/dev/null
step check;      "$P" check D/four-point-C0-L2.json
step decide;     "$P" decide four-point --smoothness 1 --param-range 3/20,19/100 --out D --quiet >/dev/null
                 "$P" check --quiet D/four-point-C1-decide-range=3_20,19_100.json
step regularity; "$P" regularity dd-4 --out D >/dev/null
                 "$P" check --quiet D/dd-4-regularity-C1.json
step render;     "$P" render D/four-point-C0-L2.json --out R >/dev/null
                 test -s R/four-point-C0-L2.md && test -s R/four-point-C0-L2.tex
step report;     "$P" report chaikin --max-smoothness 1 --out REP --quiet >/dev/null
                 test -s REP/chaikin-report.md && test -s REP/chaikin-report.tex && test -s REP/chaikin-report-regularity.png
step "all commands ran from the installed wheel"
