"""Timings of the JSR kernel (prover/jsr/): decide_gap against the gap, exact against float
verification of one polytope, Hölder brackets.  Measurements only, nothing is asserted.

    .venv/bin/python bench/bench_jsr.py            # 4-point C^1 at G = 1e-2 .. 1e-6, C^0 at 1e-3, Hölder
"""

import sys
import time

import numpy as np
from flint import fmpq

from prover.methods.jsr.decide import decide_gap
from prover.methods.jsr.holder import bracket_at
from prover.methods.jsr.matrices import family
from prover.methods.jsr.polytope import pair_norms_at, prove_polytope
from prover.methods.jsr.polytope_search import lp_norm, search_polytope
from prover.input.spec import load_scheme

W_STAR = 0.19272924926481203


def gap_runs(four):
    print("decide_gap, 4-point C^1 on (0, 1/4):")
    print(f"{'gap':>8} {'polytopes':>9} {'tried':>5} {'vertices (max/total)':>21} {'time':>7}  "
          f"{'w* - proved end':>15}  {'undecided (max length)':>22}")
    for k in (2, 3, 4, 6):
        gap = fmpq(1, 10**k)
        t = time.perf_counter()
        d = decide_gap(four.symbol, 1, fmpq(0), fmpq(1, 4), gap)
        dt = time.perf_counter() - t
        verts = [len(p.candidate.vertices) for p in d.proved]
        top = max(float(p.upper) for p in d.proved_set.pieces())
        und = max(float(p.upper) - float(p.lower) for p in d.undecided)
        print(f"{'1e-%d' % k:>8} {len(d.proved):>9} {len(d.attempts):>5} {max(verts):>10}/{sum(verts):<10} "
              f"{dt:>6.1f}s  {W_STAR - top:>15.3g}  {und:>22.3g}")


def c0_run(four):
    t = time.perf_counter()
    d = decide_gap(four.symbol, 0, fmpq(-1), fmpq(1), fmpq(1, 1000))
    dt = time.perf_counter() - t
    [p] = d.proved_set.pieces()
    verts = [len(x.candidate.vertices) for x in d.proved]
    print(f"decide_gap, 4-point C^0 on (-1, 1), gap 1e-3: {len(d.proved)} polytopes ({len(d.attempts)} tried), "
          f"vertices max {max(verts)}, proved ({float(p.lower):.7f}, {float(p.upper):.7f}) in {dt:.1f} s")


VALUE = fmpq(19172925, 10**8)  # w* - 1e-3


def value_checks(four, reps: int = 20):
    """One polytope built at ``VALUE`` for the 4-point ΔDS, verified there ``reps`` times exactly
    (flint) and by the float LP of the JSR toolboxes: ``(candidate, family, exact bound, float
    bound, exact seconds, float seconds)``, seconds per verification (also bench/bench_decide.py)."""
    fam = family(four.symbol, 1)
    cand = search_polytope(four.symbol, 1, VALUE, fam=fam)
    t = time.perf_counter()
    for _ in range(reps):
        exact = max(pair_norms_at(four.symbol, 1, cand.vertices, cand.bases, VALUE, fam).values())
    t_exact = (time.perf_counter() - t) / reps
    V = np.array([[float(x) for x in v] for v in cand.vertices]).T
    T = fam.floats(float(VALUE))
    t = time.perf_counter()
    for _ in range(reps):
        approx = max(lp_norm(V, T[i] @ V[:, j])[0] for i in (0, 1) for j in range(V.shape[1]))
    t_float = (time.perf_counter() - t) / reps
    return cand, fam, exact, approx, t_exact, t_float


def verification(four):
    cand, fam, exact, approx, t_exact, t_float = value_checks(four)
    t = time.perf_counter()
    proof = prove_polytope(four.symbol, 1, cand.vertices, cand.bases, fmpq(0), fmpq(1, 4), VALUE, fam)
    t_interval = time.perf_counter() - t
    print(f"one polytope at w* - 1e-3 ({len(cand.vertices)} vertices): exact value check {t_exact * 1e3:.2f} ms "
          f"(max sum|c| = {float(exact):.9f}), float LP check {t_float * 1e3:.2f} ms ({approx:.9f}), "
          f"exact interval proof {t_interval * 1e3:.0f} ms -> {proof.interval}")


def holder():
    for name, sets, l, value, want in (("dd-6", [], 2, None, "log2(64/9) = 2.8300750"),
                                       ("four-point", [], 1, fmpq(1, 16), "2")):
        s = load_scheme(name, sets).scheme
        t = time.perf_counter()
        piece = bracket_at(s, l, value)
        dt = time.perf_counter() - t
        print(f"Hölder {name} l={l} at {value}: [{float(piece.lower):.7f}, {float(piece.upper):.7f}] "
              f"(lambda = {piece.lam}, {len(piece.vertices)} vertices; mu = {piece.end.mu} from word {piece.end.word} "
              f"of ΔD^{piece.end.top}S) in {dt:.2f} s; published {want}")


if __name__ == "__main__":
    four = load_scheme("four-point").scheme
    verification(four)
    holder()
    c0_run(four)
    if "--quick" not in sys.argv:
        gap_runs(four)
