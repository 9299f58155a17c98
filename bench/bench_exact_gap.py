"""Benchmark of `prover decide --gap 0` (issue 18 item 3): measurements only.

`prover decide SCHEME --gap 0` + `prover check` against `--gap 1e-6` + `prover check`, each a fresh
process in the same run, with CPU time (user + sys of the child) beside the wall time (the machine
may be shared), the number of undecided pieces, fixed and curve polytopes, boxes and certificate
size.

    .venv/bin/python bench/bench_exact_gap.py                 # the four-point C^1 case
    .venv/bin/python bench/bench_exact_gap.py --all           # also dual-four-point C^2 on (0, 1/16)
    .venv/bin/python bench/bench_exact_gap.py --six           # the six-point (Weissman) C^1 and C^2 cases (P5),
                                                              # --gap 0 only (issue 18: <= 2 min run + check)
"""

from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PROVER = [sys.executable, "-m", "prover"]

GAPS = ("1e-6", "0")
CASES = [("four-point", ["--smoothness", "1"], GAPS)]
MORE = [("dual-four-point", ["--smoothness", "2", "--param-range=0,1/16"], GAPS),
        ("four-point", ["--smoothness", "0"], ("0",))]  # the end -1/2 stays open (README, P0)
SIX = [("six-point", ["--smoothness", "1", "--param-range=-1/10,1/5", "--max-length", "4"], ("0",)),
       ("six-point", ["--smoothness", "2", "--param-range=0,1/10", "--max-length", "4"], ("0",)),
       ("six-point", ["--smoothness", "2", "--param-range=0,1/10"], ("0",))]


def timed(args: list[str]) -> tuple[float, float, str]:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    p = subprocess.run(PROVER + args, capture_output=True, text=True, cwd=ROOT)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        raise SystemExit(f"failed: prover {' '.join(args)}\n{p.stderr}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, p.stdout


def run(scheme: str, opts: list[str], gap: str, out: str) -> dict:
    dw, dc, text = timed(["decide", scheme, *opts, "--gap", gap, "--out", out, "--json", "--quiet"])
    path = json.loads(text)["certificate"]
    cw, cc, _ = timed(["check", "--quiet", path])
    cert = json.loads(Path(path).read_text())
    ev = cert["evidence"]
    return {"scheme": scheme, "options": " ".join(opts), "gap": gap,
            "decide_s": dw, "decide_cpu_s": dc, "check_s": cw, "check_cpu_s": cc,
            "undecided": len(cert["claim"]["undecided"]),
            "polytopes": sum(1 for e in ev if e["kind"] == "polytope"),
            "curve_polytopes": sum(1 for e in ev if e["kind"] == "curve-polytope"),
            "boxes": sum(len(e["boxes"]) for e in ev if e["kind"] == "curve-polytope"),
            "bytes": os.path.getsize(path)}


def main(argv: list[str]) -> None:
    cases = ([] if "--six" in argv and "--all" not in argv else CASES) + (MORE if "--all" in argv else []) \
        + (SIX if "--six" in argv or "--all" in argv else [])
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for n, (scheme, opts, gaps) in enumerate(cases):
            for gap in gaps:
                rows.append(run(scheme, opts, gap, os.path.join(tmp, f"{n}-{gap}")))
    print("| scheme | options | --gap | decide s (cpu) | check s (cpu) | total s (cpu) | undecided | polytopes | "
          "curve polytopes | boxes | certificate bytes |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['scheme']} | {r['options']} | {r['gap']} | {r['decide_s']:.1f} ({r['decide_cpu_s']:.1f}) | "
              f"{r['check_s']:.1f} ({r['check_cpu_s']:.1f}) | {r['decide_s'] + r['check_s']:.1f} "
              f"({r['decide_cpu_s'] + r['check_cpu_s']:.1f}) | {r['undecided']} | {r['polytopes']} | "
              f"{r['curve_polytopes']} | {r['boxes']} | {r['bytes']} |")


if __name__ == "__main__":
    main(sys.argv[1:])
