"""Benchmark of `prover decide` on six-point schemes (issue 18, "Targets"): measurements only.

For each case: `prover decide … --json --quiet` (which also checks its certificate in-process
before rendering it) and then `prover check` of the certificate, each a fresh process; the table
gives wall-clock and CPU seconds (the machine may be shared: CPU seconds are the steadier
number), the number of invariant polytopes, and the longest undecided piece.

    .venv/bin/python bench/bench_six_point.py                 # all cases
    .venv/bin/python bench/bench_six_point.py --case six-point-l2
    PYTHONPATH=/path/to/other/tree .venv/bin/python bench/bench_six_point.py   # another version

The target (issue 18): six-point --smoothness 2 --param-range=-1/10,1/10 --gap 1e-3 in <= 2 min
run + check on a 2-core machine.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PROVER = [sys.executable, "-m", "prover"]

CASES = {
    "six-point-l2": ["decide", "six-point", "--smoothness", "2", "--param-range=-1/10,1/10", "--gap", "1e-3"],
    "six-point-l1": ["decide", "six-point", "--smoothness", "1"],
    "four-point-l1-1e-6": ["decide", "four-point", "--smoothness", "1", "--gap", "1e-6"],
}


def timed(args: list[str], timeout: float | None) -> tuple[float, float, str]:
    """Wall and CPU seconds (of the child) and stdout of one fresh ``prover`` process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    # run outside the tree: ``python -m prover`` puts the working directory first on sys.path, so a
    # PYTHONPATH pointing at another version of prover is only honoured elsewhere
    p = subprocess.run(PROVER + args, capture_output=True, text=True, cwd=tempfile.gettempdir(), timeout=timeout)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if p.returncode != 0:
        raise SystemExit(f"failed: prover {' '.join(args)}\n{p.stderr}")
    return wall, cpu, p.stdout


def run_case(name: str, out: str, timeout: float | None) -> dict:
    args = CASES[name]
    wall, cpu, text = timed(args + ["--out", out, "--json", "--quiet"], timeout)
    j = json.loads(text)
    cwall, ccpu, _ = timed(["check", "--quiet", j["certificate"]], timeout)
    return {"case": name, "command": "prover " + " ".join(args),
            "run_s": round(wall, 1), "run_cpu_s": round(cpu, 1),
            "check_s": round(cwall, 1), "check_cpu_s": round(ccpu, 1),
            "total_s": round(wall + cwall, 1), "total_cpu_s": round(cpu + ccpu, 1),
            "polytopes": len(j.get("polytopes") or []),
            "longest_undecided": j.get("longest_undecided"),
            "size_mb": round(os.path.getsize(j["certificate"]) / 1e6, 2)}


def table(rows: list[dict]) -> str:
    head = ("| command | run (s) | run CPU (s) | check (s) | check CPU (s) | total (s) | polytopes | "
            "longest undecided | certificate (MB) |\n|---|---|---|---|---|---|---|---|---|")
    body = [f"| `{r['command']}` | {r['run_s']} | {r['run_cpu_s']} | {r['check_s']} | {r['check_cpu_s']} | "
            f"{r['total_s']} | {r['polytopes']} | {r['longest_undecided']} | {r['size_mb']} |" for r in rows]
    return "\n".join([head] + body)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case", choices=sorted(CASES), action="append", help="run only these cases")
    ap.add_argument("--timeout", type=float, default=1800.0, help="seconds per process (default 1800)")
    ap.add_argument("--json", action="store_true", help="print the rows as JSON too")
    opts = ap.parse_args()
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"Machine: {platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}, "
          f"load average {load:.2f} at the start; prover from "
          f"{os.environ.get('PYTHONPATH') or ROOT}")
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for k, name in enumerate(opts.case or list(CASES)):
            rows.append(run_case(name, f"{tmp}/{k}", opts.timeout))
            print(table(rows[-1:]).splitlines()[-1], flush=True)
    print()
    print(table(rows))
    if opts.json:
        print(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
