"""The proof method ``polytope`` and the Hölder bounds (evidence kinds ``polytope``, ``holder``).

Invariant polytope (Guglielmi–Protasov, Found. Comput. Math. 13 (2013);
JSR.md §3): ``V = {v_1 … v_n}`` spans ``R^N`` and ``K = absco(V)``.  For every
matrix ``T_i`` and vertex ``v_j`` the evidence names one basis ``S``, or one
basis ``S_m`` per Bernstein coefficient ``B_{i,m}`` of ``T_i`` on an interval
``[a, b]`` (``T_i(a + (b−a)t) = Σ_m β_m(t) B_{i,m}``, ``β_m(t) = C(d,m) t^m
(1−t)^{d−m}``, d the degree of the matrices in w); the checker recomputes

    one basis:   c(w) = V_S⁻¹ T_i(w) v_j
    Bernstein:   c(w) = Σ_m β_m((w−a)/(b−a)) V_{S_m}⁻¹ B_{i,m} v_j

verifies ``Σ_k c_k(w) v_k = T_i(w) v_j`` identically in w, and decides
``Σ_k |c_k(w)| < 1`` exactly on the range by the contractivity-row cell check of
:func:`prover.check.contractivity.check_row` (signs at samples, exact root counts).  Then
``‖T_i(w)‖_K < 1`` for every matrix (m of them for an m-ary scheme) on the intersection of the pairs'
regions, so ``JSR < 1`` and ``T = ΔD^l S`` is contractive there; the claimed
interval must lie in that intersection.

The Hölder bounds of :mod:`prover.check.regularity` use the same representations.
"""

from math import comb

from flint import fmpq, fmpq_mat, fmpq_poly

from prover.check import jsr_matrices as J
from prover.check.algebraic import cmp_ext, show
from prover.check.algebraic_json import alg_from_json
from prover.check.contractivity import check_row
from prover.check.evidence import Proved, item_fields
from prover.check.exact import NONE, fail, field, only_fields, poly, rational, within
from prover.check.regions import Interval, fmt, intersect, union

ZERO = fmpq_poly([])


def polytope_work(N, vertices, bases_per_pair, d):
    """The work of verifying one polytope of ``vertices`` in ``R^N`` whose pairs name
    ``bases_per_pair`` bases, for matrices of degree ``d`` in w (counted from the sizes alone,
    before any parsing): ``(N^2 + 16) x (vertices + pairs + bases) x (d + 1)``.  The prover
    counts its polytopes with the same function."""
    return (N * N + 16) * (vertices + len(bases_per_pair) + sum(bases_per_pair)) * (d + 1)


def item_work(item, where, N, d):
    """:func:`polytope_work` of an evidence item, read from its list lengths only."""
    vs, pairs = field(item, "vertices", where, list), field(item, "pairs", where, list)
    return polytope_work(N, len(vs), [len(p["bases"]) if isinstance(p, dict) and isinstance(p.get("bases"), list)
                                      else 1 for p in pairs], d)


def vertices_of(ev, where, N):
    vs = field(ev, "vertices", where, list)
    out = []
    for j, v in enumerate(vs):
        if not isinstance(v, list) or len(v) != N:
            fail(f"{where} vertex {j}", f"a vertex is a list of {N} rationals")
        out.append([rational(x, f"{where} vertex {j}") for x in v])
    if not out or fmpq_mat(N, len(out), [out[j][k] for k in range(N) for j in range(len(out))]).rank() != N:
        fail(where + " vertices", f"the vertices do not span R^{N}")
    return out


def basis_inverse(V, basis, where, cache):
    N = len(V[0])
    if not isinstance(basis, list) or len(basis) != N or len(set(map(repr, basis))) != N or any(
            type(k) is not int or not 0 <= k < len(V) for k in basis):
        fail(where, f"a basis is a list of {N} distinct vertex indices, got {basis!r}")
    key = tuple(basis)
    if key not in cache:
        m = fmpq_mat(N, N, [V[c][r] for r in range(N) for c in basis])
        if m.det() == 0:
            fail(where, f"basis {basis} is singular")
        cache[key] = m.inv()
    return cache[key]


def bernstein_coefficients(T_i, a, b, d):
    """``B_m`` with ``T_i(a + (b−a)t) = Σ_m C(d,m) t^m (1−t)^{d−m} B_m`` (entrywise)."""
    out = [[[None] * len(T_i) for _ in T_i] for _ in range(d + 1)]
    for r, row in enumerate(T_i):
        for s, e in enumerate(row):
            p = e(fmpq_poly([a, b - a])).coeffs() if not e.is_zero() else []
            p = [fmpq(x) for x in p] + [fmpq(0)] * (d + 1 - len(p))
            for m in range(d + 1):
                out[m][r][s] = sum((p[k] * fmpq(comb(m, k), comb(d, k)) for k in range(m + 1)), fmpq(0))
    return out


def representation(pair, where, T, V, cache, d):
    """``{k: c_k(w)}`` (nonzero) with ``Σ c_k v_k = T_i(w) v_j`` verified identically."""
    i, j = field(pair, "matrix", where, int), field(pair, "vertex", where, int)
    if not 0 <= i < len(T) or not 0 <= j < len(V):
        fail(where, f"matrix {i} / vertex {j} out of range")
    bases, bern = field(pair, "bases", where, list), field(pair, "bernstein", where, list, type(None))
    Ti, vj, N = T[i], V[j], len(V[0])
    c = {}
    if bern is None:
        if len(bases) != 1:
            fail(where, "without a Bernstein interval there is exactly one basis")
        inv = basis_inverse(V, bases[0], where, cache)
        image = J.vec_poly(Ti, vj)
        for r, k in enumerate(bases[0]):
            c[k] = sum((inv[r, s] * image[s] for s in range(N)), ZERO)
    else:
        if len(bern) != 2:
            fail(where, "bernstein must be [a, b]")
        a, b = (rational(x, f"{where} bernstein") for x in bern)
        if not a < b or d < 1 or len(bases) != d + 1:
            fail(where, f"a Bernstein representation needs a < b and {d + 1} bases (degree {d} in w)")
        t = fmpq_poly([-a, 1]) / (b - a)
        for m, (B, basis) in enumerate(zip(bernstein_coefficients(Ti, a, b, d), bases)):
            inv = basis_inverse(V, basis, where, cache)
            beta = comb(d, m) * t ** m * (1 - t) ** (d - m)
            image = [sum((x * y for x, y in zip(row, vj)), fmpq(0)) for row in B]
            for r, k in enumerate(basis):
                c[k] = c.get(k, ZERO) + sum((inv[r, s] * image[s] for s in range(N)), fmpq(0)) * beta
    lhs = [sum((V[k][r] * p for k, p in c.items()), ZERO) for r in range(N)]
    if lhs != J.vec_poly(Ti, vj):
        fail(where, f"sum_k c_k(w) v_k is not T_{i}(w) v_{j} identically")
    return i, j, {k: p for k, p in sorted(c.items()) if not p.is_zero()}


_PAIR = ("matrix", "vertex", "bases", "bernstein", "support", "coefficients", "breakpoints", "cells",
         "at_breakpoints")


def polytope_interval(item, where, claim, T):
    """Verify one ``polytope`` item; return the verified open interval it proves and a line."""
    item_fields(item, where, ("vertices", "pairs", "interval"))
    N = len(T[0])
    V = vertices_of(item, where, N)
    pairs = field(item, "pairs", where, list)
    if len(pairs) != len(T) * len(V):
        fail(f"{where}.pairs", f"{len(pairs)} pairs for {len(T)} matrices and {len(V)} vertices")
    cache, region, d = {}, [Interval(*claim.rng)], max(J.degree(X) for X in T)
    for n, pair in enumerate(pairs):
        w = f"{where}.pairs[{n}]"
        only_fields(pair, w, _PAIR)
        i, j, c = representation(pair, w, T, V, cache, d)
        if (i, j) != divmod(n, len(V)):
            fail(w, f"pairs must be ordered matrix-major: expected {divmod(n, len(V))}, got {(i, j)}")
        if field(pair, "support", w, list) != list(c):
            fail(f"{w}.support", f"is {list(c)} for T_{i} v_{j}")
        given = [poly(p, f"{w}.coefficients") for p in field(pair, "coefficients", w, list)]
        if given != list(c.values()):
            fail(f"{w}.coefficients", f"are not the recomputed c_k(w) of T_{i} v_{j}")
        row = {"residues": [0], "entries": pair["coefficients"], "breakpoints": pair.get("breakpoints"),
               "cells": pair.get("cells"), "at_breakpoints": pair.get("at_breakpoints")}
        r, _ = check_row(row, w, [given], claim.rng, set())
        region = intersect(region, r)
    iv = field(item, "interval", where, dict)
    only_fields(iv, f"{where}.interval", ("lower", "upper"))
    lo, hi = field(iv, "lower", f"{where}.interval", dict, NONE), field(iv, "upper", f"{where}.interval", dict, NONE)
    lo = claim.rng[0] if lo is None else alg_from_json(lo, f"{where}.interval.lower")
    hi = claim.rng[1] if hi is None else alg_from_json(hi, f"{where}.interval.upper")
    if cmp_ext(lo, hi) >= 0 or not any(cmp_ext(a, lo) <= 0 and cmp_ext(hi, b) <= 0 for a, b in region):
        fail(f"{where}.interval", f"({show(lo)}, {show(hi)}) is not inside the verified region {fmt(region)}")
    return Interval(lo, hi), (f"polytope: {len(V)} vertices spanning R^{N}, {len(pairs)} pairs, sum |c| < 1 on "
                              f"{fmt(region)}; ΔD^{claim.l} S contractive on ({show(lo)}, {show(hi)})")


@J.rejecting
def limits(claim, items):
    """The work of all polytopes (:func:`item_work`, summed) within MAX_POLYTOPE_WORK, before
    any is verified; returns the matrices (None without polytope items)."""
    if not items["polytope"]:
        return None
    T = J.claim_matrices(claim, "evidence (polytope)")
    N, d = len(T[0]), max(J.degree(X) for X in T)
    within("evidence (polytope)", "the work of the invariant polytopes", sum(
        item_work(item, f"evidence[{i}] (polytope)", N, d) for i, item in items["polytope"]), "MAX_POLYTOPE_WORK")
    return T


@J.rejecting
def verify(claim, items, conditions):
    """The proof method ``polytope``: each item proves ``JSR < 1`` for ``ΔD^l S`` on its interval
    (DGL88 Theorems 3.4, 4.1: ``D^l S`` converges, ``S`` is ``C^l``)."""
    T, region, lines = limits(claim, items), [], []
    for i, item in items["polytope"]:
        where = f"evidence[{i}] (polytope)"
        iv, line = polytope_interval(item, where, claim, T)
        region.append(iv)
        lines.append(line)
    return Proved(union([[iv] for iv in region]), [], lines)
