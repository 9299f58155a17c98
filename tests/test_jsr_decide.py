"""decide_gap and the Hölder brackets (JSR.md §2–4)."""

import math
from fractions import Fraction

import pytest

from flint import fmpq

from prover.exact.algebraic import RealAlgebraic
from prover.methods.jsr.decide import decide_gap, product_lower_bound
from prover.methods.jsr.holder import bracket_at, upper_end
from prover.methods.jsr.polytope import proves_at
from prover.exact.lineset import LineSet
from prover.input.spec import load_scheme

Q = RealAlgebraic.from_rational
W_STAR = 0.19272924926481203  # real root of 32w^3 + 4w - 1 (P1, Hechler–Mößner–Reif 2009)


def tiles(d, lower, upper):
    """proved ∪ refuted ∪ undecided = (lower, upper), pairwise disjoint."""
    refuted = d.refutation.lineset
    undecided = LineSet.empty()
    for p in d.undecided:
        undecided = undecided.union(LineSet.from_piece(p))
    whole = LineSet.open_interval(Q(lower), Q(upper))
    union = d.proved_set.union(refuted).union(undecided)
    return (union.minus(whole).is_empty() and whole.minus(union).is_empty()
            and d.proved_set.intersect(refuted).is_empty() and d.proved_set.intersect(undecided).is_empty()
            and refuted.intersect(undecided).is_empty())


@pytest.mark.slow
def test_four_point_c1_gap(four_point):
    # P1: the 4-point scheme is C^1 exactly for 0 < w < w*.  Products up to length 6 refute [w*, 1/4)
    # (T_0 T_1); polytopes prove up to within 1e-3 of w*; the gap left is shorter than 1e-3.
    d = decide_gap(four_point.symbol, 1, fmpq(0), fmpq(1, 4), fmpq(1, 1000))
    assert tiles(d, fmpq(0), fmpq(1, 4))
    [(piece, word)] = d.refuted
    assert word == "01" and piece.lower_closed and piece.lower.minpoly.coeffs() == [-1, 4, 0, 32]
    [proved] = d.proved_set.pieces()
    assert W_STAR - 1e-3 < float(proved.upper) < W_STAR and proved.upper < piece.lower
    assert all(float(p.upper) - float(p.lower) < 1e-3 for p in d.undecided)
    # Near 0 the scheme tends to linear interpolation (not C^1: T_0(0) has the eigenvalue 1, so w <= 0
    # is refuted by the single-matrix spectral condition): with the range open at 0 nothing is refuted
    # there and a short undecided piece (0, a] is left, 0 < a < 1e-3
    lowest = d.undecided[0]
    assert lowest.lower == Q(fmpq(0)) and not lowest.lower_closed and 0 < float(lowest.upper) < 1e-3
    assert len(d.proved) <= 2 * math.ceil(math.log2(1000)) + 2  # O(log 1/G) polytopes
    for pi in d.proved:  # every polytope re-proved at the midpoint of its interval
        lo, hi = pi.interval.lower, pi.interval.upper
        lo.refine_to(fmpq(1, 10**9))
        hi.refine_to(fmpq(1, 10**9))
        mid = (lo.hi + hi.lo) / 2
        assert proves_at(four_point.symbol, 1, pi.candidate.vertices, pi.candidate.bases, mid)


@pytest.mark.slow
def test_four_point_c0_gap(four_point):
    # DGL88 (5.16): C^0 is refuted for |w| >= 1/2 (single-matrix spectral condition); the polytopes
    # prove C^0 up to within 1e-3 of -1/2 and of 1/2
    d = decide_gap(four_point.symbol, 0, fmpq(-1), fmpq(1), fmpq(1, 1000))
    assert tiles(d, fmpq(-1), fmpq(1))
    assert [(p.upper.decimal(6) if p.lower.compare_rational(fmpq(-1)) == 0 else p.lower.decimal(6), w)
            for p, w in d.refuted] == [("-0.500000", "0"), ("0.500000", "0")]
    [proved] = d.proved_set.pieces()
    assert -0.5 < float(proved.lower) < -0.5 + 1e-3 and 0.5 - 1e-3 < float(proved.upper) < 0.5
    assert all(float(p.upper) - float(p.lower) < 1e-3 for p in d.undecided)


@pytest.mark.slow
def test_decide_gap_is_deterministic(four_point):
    runs = [decide_gap(four_point.symbol, 1, fmpq(0), fmpq(1, 4), fmpq(1, 50)) for _ in range(2)]
    a, b = ([(pi.interval.lower.decimal(25), pi.interval.upper.decimal(25), pi.candidate.vertices)
             for pi in d.proved] for d in runs)
    assert a == b


def test_holder_bracket_dd6():
    # P2 (Daubechies–Lagarias 1992; Rioul 1992): the Deslauriers–Dubuc 6-point scheme has Hölder
    # regularity log2(64/9) ≈ 2.8300750; with l = 2 the bracket contains it and is at most 1e-3 wide.
    # The upper end (dd-6 is interpolatory, so stable) comes from ΔD^5 S, K = 6 the exact sum-rule order:
    # ρ(T_0) = 9/2 there, 5 - log2(9/2) = log2(64/9)
    s = load_scheme("dd-6").scheme
    piece = bracket_at(s, 2)
    assert piece.end.top == 5 and piece.end.word == "0" and piece.end.mu == fmpq(9, 2)
    # ρ_2 = ρ(T_0) = 9/16 is attained by an exactly invariant polytope (issue 18): λ is the JSR itself
    assert piece.lam == fmpq(9, 16) and piece.exact
    assert piece.lower <= math.log2(64 / 9) <= piece.upper
    assert piece.upper - piece.lower <= Fraction(1, 1000)


def test_holder_bracket_four_point_at_one_sixteenth(four_point):
    # P2: the 4-point scheme at w = 1/16 (= dd-4) has Hölder regularity 2 (Daubechies–Lagarias 1992); l = 1.
    # T_0 has a defective double eigenvalue 1/2 (no extremal norm): the search starts from its Jordan chain.
    # At w = 1/16 the sum rules have order K = 4 (only there): the upper end uses ΔD^3 S, ρ(T_0) = 2
    piece = bracket_at(four_point, 1, fmpq(1, 16))
    assert piece.end.top == 3 and piece.end.mu == 2
    assert piece.lower <= 2 <= piece.upper and piece.upper - piece.lower <= Fraction(1, 1000)


def test_generation_eigenvalue_is_no_upper_end():
    # issue 16: at l = 0 the matrices of ΔS of dd-4 carry the eigenvalue 1/2 of polynomial generation
    # ((1+z)^3 is left in the symbol of ΔS): ρ(T_0) = 1/2 would "give" regularity <= 1, but the value is 2.
    # The product bound of ΔS is only a JSR bound; the upper end is built from ΔD^3 S
    s = load_scheme("dd-4").scheme
    assert product_lower_bound(s.symbol, 0).mu == fmpq(1, 2)
    end = upper_end(s, None)
    assert end.top == 3 and end.upper == 2


def test_product_bound_is_exact(four_point):
    # ρ(T_0 T_1)^(1/2) at w = 1/5 is > 1 (P1: 1/5 > w*); the bound is decided by Schur–Cohn
    pb = product_lower_bound(four_point.symbol, 1, fmpq(1, 5))
    assert pb.word == "01" and pb.mu > 1


def test_a_polytope_that_does_not_close_is_retried_nearer_one(four_point):
    # prove_gaps (prover/methods/jsr/decide.py, ETA_MAX): under a vertex cap too small for any polytope of the
    # 4-point C^1 family next to w* ≈ 0.19273 (Hechler–Mößner–Reif 2009), the same target is tried with
    # eta = 0.5, 0.75, 0.875 (λ nearer 1) before the target shrinks
    from prover.exact.region import Interval
    from prover.methods.jsr.decide import ETA_MAX, prove_gaps
    lo, hi = RealAlgebraic.from_rational(fmpq(18, 100)), RealAlgebraic.from_rational(fmpq(19, 100))
    proved, attempts = prove_gaps(four_point.symbol, 1, LineSet.open_interval(lo, hi), fmpq(0), fmpq(1, 4),
                                  Fraction(1, 10**6), known=[Interval(RealAlgebraic.from_rational(fmpq(0)), lo)],
                                  max_vertices=3, max_polytopes=4)
    assert proved == [] and ETA_MAX == 0.875
    assert [a["eta"] for a in attempts] == [0.5, 0.75, 0.875, 0.875]
    assert attempts[0]["target"] == attempts[1]["target"] == attempts[2]["target"] != attempts[3]["target"]
    assert not any(a["closed"] for a in attempts)
