"""Timings of the exact regularity function (issue 18, item 4): ``prover regularity SCHEME --param-range LO,HI
--exact``, each run and checked (``prover check`` in a fresh process).  Measurements only, nothing is asserted;
the table (run and check seconds, function pieces and curve polytopes, the share of the window covered by exact
pieces, the breakpoints) goes to reports/performance-exact.md.

    .venv/bin/python bench/bench_regularity_function.py
"""

import json
import subprocess
import sys
import tempfile
import time
from fractions import Fraction
from pathlib import Path

from prover.cli.commands import run_argv

CASES = [
    ("four-point 0,1/16 (T_0)", ["four-point", "--param-range", "0,1/16"]),
    ("four-point 1/16,1/5 (T_0 T_1)", ["four-point", "--param-range", "1/16,1/5"]),
    ("four-point 0,1/5 (across 1/16)", ["four-point", "--param-range", "0,1/5"]),
    ("ternary-four-point 1/15,1/9", ["ternary-four-point", "--param-range", "1/15,1/9"]),
    ("dual-four-point 0,1/48 (not interpolatory)", ["dual-four-point", "--param-range", "0,1/48"]),
]


def main():
    tmp = Path(tempfile.mkdtemp())
    print(f"{'case':44} {'run s':>7} {'check s':>8} {'functions':>9} {'polytopes':>9} {'exact %':>8}  breakpoints")
    for label, argv in CASES:
        argv = ["regularity", *argv, "--exact", "--json", "--out", str(tmp)]
        t = time.perf_counter()
        run = run_argv(argv)
        run_s = time.perf_counter() - t
        j = json.loads(run.text)
        t = time.perf_counter()  # a fresh process: imports and no warm caches
        subprocess.run([sys.executable, "-m", "prover", "check", "--quiet", j["certificate"]], check=True,
                       capture_output=True)
        check_s = time.perf_counter() - t
        cert = json.loads(Path(j["certificate"]).read_text(encoding="utf-8"))
        lo, hi = (Fraction(x) for x in cert["claim"]["param_range"])
        covered = sum(Fraction(p["upper_end"]) - Fraction(p["lower_end"]) for p in cert["claim"]["pieces"]
                      if p.get("function"))
        polytopes = sum(len(f["pieces"]) for f in j["functions"])
        bps = ", ".join(f"{bp['at']['decimal'][:10]} ({bp['why']})" for bp in j["breakpoints"]) or "-"
        print(f"{label:44} {run_s:7.2f} {check_s:8.2f} {len(j['functions']):9d} {polytopes:9d} "
              f"{float(100 * covered / (hi - lo)):8.4f}  {bps}", flush=True)


if __name__ == "__main__":
    main()
