"""Benchmark for issue 19 (two parameters, boxes): measurements only, never a test.

`prover decide corner-cutting --smoothness 0` (default window 0 <= a <= 2, -1 <= b <= 1) with
`--area-gap G` for G in 1/10, 1/20, 1/50, 1/100 (and `--time-limit T`), then `prover check`, each in a
fresh process; the table gives the boxes (proved / by polytope / refuted / undecided), the areas,
the CPU seconds (user + sys of the child: the machine is shared, wall time is also printed) and the
certificate size.

    .venv/bin/python bench/bench_region.py                    # prints the table
    .venv/bin/python bench/bench_region.py --gaps 1/10,1/20 --time-limit 300
    .venv/bin/python bench/bench_region.py --gaps 1/100 --jobs 2       # boxes in two worker processes
    .venv/bin/python bench/bench_region.py --case six-point-family-C1 --gaps 1/10,1/20,1/50

With ``--jobs N`` the CPU column adds the workers' time (they are children of the child); the certificate is
the same bytes for every N (the table prints its SHA-256 prefix).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from fractions import Fraction
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def run(args: list[str]) -> tuple[float, float]:
    """(CPU seconds of the child, wall seconds) of ``python -m prover ARGS``."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    p = subprocess.run([sys.executable, "-m", "prover", *args], capture_output=True, text=True,
                       env=dict(os.environ, PYTHONPATH=str(ROOT)))
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        raise SystemExit(f"prover {' '.join(args)} failed:\n{p.stderr[-2000:]}")
    return after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime, wall


CASES = {  # --case NAME: scheme, smoothness, windows (issue 19 Targets)
    "corner-cutting-C0": ("corner-cutting", "0", []),
    # around the 4-point line c = 0, b = -w, 0 < w < w* ~ 0.19273 (32w^3 + 4w - 1 = 0): b from -1/4 (past
    # -w*) to 0 (the other end), c up to +-1/20 (Weissman's line b = -1/16 - 3c crosses it, DD-6 inside)
    "six-point-family-C1": ("six-point-family", "1", ["b=-1/4,0", "c=-1/20,1/20"]),
}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--gaps", default="1/10,1/20,1/50,1/100")
    ap.add_argument("--time-limit", default="600")
    ap.add_argument("--scheme", default="corner-cutting")
    ap.add_argument("--smoothness", default="0")
    ap.add_argument("--window", action="append", default=[])
    ap.add_argument("--jobs", default="1")
    ap.add_argument("--max-boxes", default=None)
    ap.add_argument("--case", choices=sorted(CASES), help="a preset scheme, smoothness and window")
    a = ap.parse_args()
    if a.case:
        a.scheme, a.smoothness, a.window = CASES[a.case]
    print("| area gap | jobs | proved | polytope | refuted | undecided | undecided fraction | decide CPU s (wall) "
          "| check CPU s (wall) | run + check CPU s | certificate KB | sha256 | stopped |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for gap in a.gaps.split(","):
        with tempfile.TemporaryDirectory() as out:
            args = ["decide", a.scheme, "--smoothness", a.smoothness, "--area-gap", gap, "--out", out,
                    "--time-limit", a.time_limit, "--json", "--jobs", a.jobs] + [x for w in a.window for x in ("--window", w)]
            if a.max_boxes:
                args += ["--max-boxes", a.max_boxes]
            cpu, wall = run(args)
            path = next(Path(out).glob("*-region.json"))
            cert = json.loads(path.read_text())
            ccpu, cwall = run(["check", str(path), "--quiet"])
            b = cert["boxes"]
            poly = sum(1 for _, e in b["proved"] if isinstance(e, dict))
            und = Fraction(cert["claim"]["areas"]["undecided_fraction"])
            digest = hashlib.sha256(path.read_bytes()).hexdigest()[:12]
            print(f"| {gap} | {a.jobs} | {len(b['proved'])} | {poly} | {len(b['refuted'])} | {len(b['undecided'])} | "
                  f"{float(und):.4f} | {cpu:.1f} ({wall:.1f}) | {ccpu:.1f} ({cwall:.1f}) | {cpu + ccpu:.1f} | "
                  f"{path.stat().st_size / 1024:.0f} | {digest} | {cert['generator'].get('stopped', '')} |", flush=True)


if __name__ == "__main__":
    main()
