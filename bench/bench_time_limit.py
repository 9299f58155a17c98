"""Benchmark for issue 17 item 3 ("time limits hold"): measurements only.

Every long command is run with ``--time-limit T`` for T = 1 and 5 s, in a fresh process
(imports, search, in-process check, rendering and writing included), and its wall time is
compared with the stated slack: ``T + SLACK`` seconds (SLACK = 10 s on a 2-core machine).
The slack is what comes after the deadline: the current step of the search (one L-step
contribution, one polytope LP, one band piece's exact bound), building the certificate,
the in-process check of what was found, rendering and writing; and the interpreter start
(about 1-3 s).  Each run's output certificate(s) are then checked with ``prover check``
(not timed).

    .venv/bin/python bench/bench_time_limit.py                # prints the table
    .venv/bin/python bench/bench_time_limit.py --write        # and writes reports/performance-time-limit.md
    .venv/bin/python bench/bench_time_limit.py --limits 1 --only decide
"""

from __future__ import annotations

import argparse
import glob
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SLACK = 10.0
HANG_GUARD = 900  # seconds: a run this long is reported as a hang

COMMANDS = [  # (name, arguments before --time-limit); --out DIR is added
    ("certify", ["certify", "four-point", "--smoothness", "0", "--max-steps", "16"]),
    ("sweep", ["sweep", "four-point", "--smoothness", "0", "--steps", "1..16"]),
    ("fourier", ["fourier", "dd-8", "--steps", "20", "--tolerance", "1/100000"]),
    ("decide", ["decide", "dual-four-point", "--smoothness", "2", "--param-range=0,1/16"]),
    ("decide", ["decide", "four-point", "--smoothness", "0", "--gap", "1/100000"]),
    ("regularity", ["regularity", "dd-6", "--smoothness", "1"]),
    ("regularity", ["regularity", "six-point", "--param-range=0,1/20", "--smoothness", "1"]),
    ("report", ["report", "examples/weissman-six-point.toml", "--param-range=-0.02,0.06", "--max-smoothness", "2"]),
    ("reproduce", ["reproduce", "dgl88"]),
]


def run(args: list[str], limit: float, out: str) -> tuple[float, int, str]:
    """``(seconds, exit code, last stderr line)`` of ``prover ARGS --time-limit LIMIT --out OUT``."""
    t = time.perf_counter()
    try:
        p = subprocess.run([sys.executable, "-m", "prover", *args, "--time-limit", str(limit), "--out", out],
                           cwd=ROOT, capture_output=True, text=True, timeout=HANG_GUARD)
    except subprocess.TimeoutExpired:
        return time.perf_counter() - t, -1, f"killed after {HANG_GUARD} s"
    err = [line for line in p.stderr.splitlines() if line.strip()]
    return time.perf_counter() - t, p.returncode, err[-1] if err else ""


def checked(out: str) -> str:
    """``prover check`` over every certificate written (accepted count / total)."""
    files = sorted(glob.glob(os.path.join(out, "**", "*.json"), recursive=True))
    files = [f for f in files if not f.endswith(("claims.json", "registry.json"))]
    if not files:
        return "none written"
    p = subprocess.run([sys.executable, "-m", "prover", "check", "--quiet", *files], cwd=ROOT, capture_output=True,
                       text=True, timeout=HANG_GUARD)
    ok = sum(1 for line in p.stdout.splitlines() if line.endswith("ACCEPTED"))
    return f"{ok}/{len(files)} accepted"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--limits", default="1,5", help="comma-separated time limits in seconds (default 1,5)")
    ap.add_argument("--only", help="run only the commands of this name (e.g. decide)")
    ap.add_argument("--write", action="store_true", help="write reports/performance-time-limit.md")
    a = ap.parse_args()
    limits = [float(x) for x in a.limits.split(",")]
    rows = []
    header = "| command | limit (s) | wall (s) | within T + 10 s | exit | certificates |"
    print(header)
    print("|---|---|---|---|---|---|")
    for name, args in COMMANDS:
        if a.only and name != a.only:
            continue
        for limit in limits:
            with tempfile.TemporaryDirectory(prefix="bench-time-") as out:
                seconds, code, last = run(args, limit, out)
                certs = checked(out) if code in (0, 1) else last
            within = "yes" if seconds <= limit + SLACK else "**no**"
            row = f"| `prover {' '.join(args)}` | {limit:g} | {seconds:.1f} | {within} | {code} | {certs} |"
            rows.append(row)
            print(row, flush=True)
    if a.write:
        cores = os.cpu_count()
        text = ["# `--time-limit` holds: wall time of whole commands", "",
                f"`bench/bench_time_limit.py` on {platform.machine()}, {cores} cores, Python "
                f"{platform.python_version()}, {time.strftime('%Y-%m-%d')} (machine shared with other jobs).",
                "", f"Stated slack: a command with `--time-limit T` ends within T + {SLACK:g} s on a 2-core machine "
                "(the interpreter start, the step running at the deadline, building, checking in-process, "
                "rendering and writing what was found).  Every certificate written is then checked with "
                "`prover check` (not timed).", "", header, "|---|---|---|---|---|---|", *rows, ""]
        path = ROOT / "reports" / "performance-time-limit.md"
        path.write_text("\n".join(text))
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
