"""Timings of the exact joint spectral radius over Q(mu) (issue 18 items 1, 2, 5): ``prover jsr`` on the
published peer cases and ``prover regularity`` where the value is an irrational exact number, each run
and checked (``prover check`` in a fresh process).  Measurements only, nothing is asserted; results go to reports/performance-exact.md.

    .venv/bin/python bench/bench_exact.py
"""

import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from prover.cli.commands import run_argv

SAGE = 'name = "sage"\nmatrices = [[["3/5", "0"], ["1/5", "3/5"]], [["3/5", "-3/5"], ["0", "-1/5"]]]\n'
ROTATION = 'name = "rotation"\nmatrices = [[[1, 0], [0, 1]], [[3, -3], [3, 3]]]\n'

CASES = [
    ("jsr sage (A1^12 A2)", ["jsr", "{sage}"]),
    ("jsr {I, [3 -3; 3 3]}", ["jsr", "{rot}"]),
    ("regularity four-point w=1/10", ["regularity", "four-point", "--set", "w=1/10"]),
    ("regularity four-point w=-1/4", ["regularity", "four-point", "--set", "w=-1/4"]),
    ("regularity dd-8", ["regularity", "dd-8"]),
    ("regularity dd-10", ["regularity", "dd-10"]),
    ("regularity four-point w=3/20", ["regularity", "four-point", "--set", "w=3/20"]),
    ("regularity four-point w=1/16 (defective)", ["regularity", "four-point", "--set", "w=1/16"]),
    ("regularity dd-6 (rational)", ["regularity", "dd-6"]),
]


def main():
    tmp = Path(tempfile.mkdtemp())
    (tmp / "sage.toml").write_text(SAGE, encoding="utf-8")
    (tmp / "rot.toml").write_text(ROTATION, encoding="utf-8")
    print(f"{'case':44} {'run s':>7} {'check s':>8}  exact")
    for label, argv in CASES:
        argv = [a.format(sage=tmp / "sage.toml", rot=tmp / "rot.toml") for a in argv] + ["--json", "--out", str(tmp)]
        t = time.perf_counter()
        run = run_argv(argv)
        run_s = time.perf_counter() - t
        j = json.loads(run.text)
        t = time.perf_counter()  # a fresh process: imports and no warm caches
        subprocess.run([sys.executable, "-m", "prover", "check", "--quiet", j["certificate"]], check=True,
                       capture_output=True)
        check_s = time.perf_counter() - t
        print(f"{label:44} {run_s:7.2f} {check_s:8.2f}  {j['exact']}", flush=True)


if __name__ == "__main__":
    main()
