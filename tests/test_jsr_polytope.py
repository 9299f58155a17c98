"""Invariant polytopes: float search, exact proofs (JSR.md §3; Guglielmi–Protasov 2013)."""


import numpy as np
import pytest
from flint import fmpq

from prover.exact.algebraic import RealAlgebraic
from prover.methods.jsr.matrices import family
from prover.methods.jsr.polytope import (BasisCache, Representation, norm_bound_at, pair_norms_at, prove_polytope,
                                 proves_at, representation_polys)
from prover.methods.jsr.polytope_search import estimate_jsr, lp_norm, search_polytope

Q = RealAlgebraic.from_rational
W_STAR_MINUS = fmpq(19172925, 10**8)  # w* - 10^-3 rounded, w* ≈ 0.1927292493 (P1, Hechler–Mößner–Reif 2009)


@pytest.mark.parametrize("value", [fmpq(19, 100), W_STAR_MINUS])
def test_polytope_proves_an_interval_around_the_value(four_point, value):
    # P1: the 4-point scheme is C^1 on (0, w*); a polytope built at the value proves exactly an open
    # interval containing it (JSR.md §3 measured 28 vertices at w* - 1e-3 with a float prototype)
    cand = search_polytope(four_point.symbol, 1, value)
    assert cand.closed and cand.estimate.word == "01" and len(cand.vertices) <= 40
    proof = prove_polytope(four_point.symbol, 1, cand.vertices, cand.bases, fmpq(0), fmpq(1, 4), value)
    iv = proof.interval
    assert iv is not None and iv.lower < Q(value) < iv.upper
    assert iv.upper < RealAlgebraic.from_rational(fmpq(19272925, 10**8))  # never beyond w*
    assert proves_at(four_point.symbol, 1, cand.vertices, cand.bases, value)


def test_bound_at_a_value_is_at_least_the_jsr(four_point):
    # ||T_i||_K >= JSR >= ρ(T_0 T_1)^{1/2}: a polytope never proves past w* (P1), at any value
    cand = search_polytope(four_point.symbol, 1, fmpq(19, 100))
    for v in (fmpq(193, 1000), fmpq(1, 5), fmpq(1, 4)):
        assert norm_bound_at(four_point.symbol, 1, cand.vertices, cand.bases, v) >= 1


def test_interval_target_is_proved_whole(four_point):
    # T(w) is affine in w, so a polytope invariant for T_i(a), T_i(b) (the Bernstein coefficients) with
    # the Bernstein representations proves all of [a, b] (prover/jsr/polytope_search.py)
    a, b = fmpq(18, 100), fmpq(19, 100)
    cand = search_polytope(four_point.symbol, 1, interval=(a, b))
    assert cand.closed
    proof = prove_polytope(four_point.symbol, 1, cand.vertices, cand.bases, fmpq(0), fmpq(1, 4), (a + b) / 2)
    assert proof.interval.lower < Q(a) and Q(b) < proof.interval.upper
    assert any(r.bernstein == (a, b) and len(r.bases) == 2 for r in cand.bases.values())


def test_bernstein_representation_is_exact(four_point):
    # Σ_k c_k(w) v_k = T_i(w) v_j identically (verified inside representation_polys), checked here at a value
    fam = family(four_point.symbol, 1)
    cand = search_polytope(four_point.symbol, 1, interval=(fmpq(1, 10), fmpq(3, 20)), fam=fam)
    cache = BasisCache(cand.vertices)
    (i, j), rep = next((k, r) for k, r in cand.bases.items() if r.bernstein is not None)
    cs = representation_polys(fam, cache, i, j, rep)
    v = fmpq(2, 15)
    Tv = fam.at(v)[i]
    lhs = [sum((cand.vertices[k][r] * p(v) for k, p in cs.items()), fmpq(0)) for r in range(4)]
    rhs = [sum((Tv[r, s] * cand.vertices[j][s] for s in range(4)), fmpq(0)) for r in range(4)]
    assert lhs == rhs
    with pytest.raises(ValueError):  # a Bernstein representation needs degree + 1 = 2 bases
        representation_polys(fam, cache, i, j, Representation(rep.bernstein, rep.bases[:1]))


def test_quadratic_parameter_dependence(four_point):
    # w = t^2 makes T quadratic in t: the Bernstein coefficients on [a, b] (three per matrix) hold every
    # T(t), t in [a, b], in their convex hull, so the target is proved whole (P1: C^1 for 0 < t^2 < w*)
    from flint import fmpq_poly
    sym = four_point.symbol.map_coeffs(lambda c: c(fmpq_poly([0, 0, 1])))
    a, b = fmpq(2, 5), fmpq(41, 100)
    cand = search_polytope(sym, 1, interval=(a, b))
    assert cand.closed and any(len(r.bases) == 3 for r in cand.bases.values())
    proof = prove_polytope(sym, 1, cand.vertices, cand.bases, fmpq(0), fmpq(1, 2), (a + b) / 2)
    assert proof.interval.lower < Q(a) and Q(b) < proof.interval.upper


def test_c0_near_half(four_point):
    # DGL88 (5.16) refutes C^0 for |w| >= 1/2; JSR.md §3 reports 15-105 vertices at w = ±0.499
    for v in (fmpq(499, 1000), fmpq(-499, 1000)):
        cand = search_polytope(four_point.symbol, 0, v)
        assert cand.closed and len(cand.vertices) <= 120
        assert proves_at(four_point.symbol, 0, cand.vertices, cand.bases, v)


def test_bad_candidates_are_rejected(four_point):
    cand = search_polytope(four_point.symbol, 1, fmpq(1, 10))
    with pytest.raises(ValueError):  # a vertex set that does not span R^4
        prove_polytope(four_point.symbol, 1, cand.vertices[:2], cand.bases)
    bases = dict(cand.bases)
    bases[(0, 0)] = Representation(None, ((0, 0, 1, 2),))
    with pytest.raises(ValueError):
        prove_polytope(four_point.symbol, 1, cand.vertices, bases)


def test_exact_check_at_a_value_agrees_with_the_float_lp(four_point):
    # the exact single-value verification (fmpq_mat, V_S^-1 once per basis) and a float-only one by
    # LPs (scipy HiGHS, as the JSR toolboxes do) give the same norm; their timings: bench/bench_jsr.py
    value = W_STAR_MINUS
    cand = search_polytope(four_point.symbol, 1, value)
    fam = family(four_point.symbol, 1)
    cache = BasisCache(cand.vertices)
    exact = max(pair_norms_at(four_point.symbol, 1, cand.vertices, cand.bases, value, fam, cache).values())
    V = np.array([[float(x) for x in v] for v in cand.vertices]).T
    T = fam.floats(float(value))
    approx = max(lp_norm(V, T[i] @ V[:, j])[0] for i in (0, 1) for j in range(V.shape[1]))
    assert exact < 1 and abs(float(exact) - approx) < 1e-6
    # counted work: one exact inverse per distinct basis, not one per (matrix, vertex) pair
    assert len(cache.inverses) == len({rep.bases[0] for rep in cand.bases.values()}) <= len(cand.bases)


def test_jsr_estimate_of_dd6():
    # P2 (Daubechies–Lagarias 1992, Rioul 1992): dd-6 has Hölder regularity log2(64/9), so with l = 2
    # the JSR of ΔD^2 S is 2^(2 - log2(64/9)) = 9/16, attained by T_0 (its leading eigenvalue)
    from prover.input.spec import load_scheme
    fam = family(load_scheme("dd-6").scheme.symbol, 2)
    est = estimate_jsr(fam.floats(0.0), 8)
    assert abs(est.rho - 9 / 16) < 1e-12 and est.word == "0"


def test_orbit_that_does_not_span_is_completed():
    # T_0 = diag(1/2, 1/4), T_1 = diag(1/4, 1/8): the orbit of the leading eigenvector e_1 stays on the
    # e_1 axis, so small unit vectors complete V to a spanning set (prover/jsr/polytope_search.py)
    from prover.methods.jsr.polytope_search import invariant_polytope, leading_vectors
    T = (np.diag([0.5, 0.25]), np.diag([0.25, 0.125]))
    fp = invariant_polytope(T, leading_vectors(T[0]), 0.6)
    assert fp.closed and np.linalg.matrix_rank(fp.vertices.T) == 2


def test_complex_leading_eigenvalue():
    # A rotation by 1 radian scaled by 0.9 has complex leading eigenvalues: the search starts from a real
    # basis of the invariant plane and closes for λ = 0.95 (every image lies in λ absco(V))
    from prover.methods.jsr.polytope_search import invariant_polytope, leading_vectors
    c, s = np.cos(1.0), np.sin(1.0)
    T = (0.9 * np.array([[c, -s], [s, c]]), 0.5 * np.eye(2))
    start = leading_vectors(T[0])
    assert len(start) == 2
    fp = invariant_polytope(T, start, 0.95)
    assert fp.closed
    V = fp.vertices.T
    assert max(lp_norm(V, m @ V[:, j])[0] for m in T for j in range(V.shape[1])) <= 0.95 * (1 + 1e-9)
