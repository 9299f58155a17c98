"""An invariant polytope on a box: ``JSR < 1`` at every point of it, exactly (JSR.md §3, §8).

Let ``B_{e,k}`` be the tensor Bernstein coefficient matrices of ``T_e`` on the box (entrywise,
:mod:`prover.algebra.bernstein2`); every ``T_e(p)``, p in the box, is the convex combination
``Σ_k β_k(p) B_{e,k}``.  If the rational vertices V span Rᴺ and for every k, e and vertex ``v_j`` a
basis ``S ⊆ V`` gives ``c = V_S⁻¹ B_{e,k} v_j`` with ``Σ|c| < 1``, then ``‖B_{e,k}‖_K < 1`` for the
polytope norm of ``K = absco(V)``, hence ``‖T_e(p)‖_K < 1`` (convexity) and
``JSR(T_0(p), …) < 1``: ``ΔD^l S`` is contractive on the whole box (Guglielmi–Protasov 2013;
DGL88 Theorems 3.4, 4.1).  The float search (:func:`prover.methods.jsr.polytope_search.invariant_polytope`
on all ``B_{e,k}``) proposes V and the bases; :func:`box_polytope` verifies every sum exactly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from flint import fmpq, fmpq_mat

from prover.algebra.bernstein2 import bernstein_rows, dense_rows
from prover.methods.jsr.matrices import float_matrix, word_product_float
from prover.methods.jsr.polytope import BasisCache, column
from prover.methods.jsr.polytope_search import (INSIDE_TOL, canonical_start, canonical_vertices, choose_bases,
                                                dyadic_above, estimate_jsr, exact_sum, invariant_polytope,
                                                leading_vectors, round_vertices)
from prover.methods.plane.family import PlaneFamily

__all__ = ["BoxPolytope", "ReuseCache", "control_matrices", "box_polytope", "fit_polytope", "reuse_polytope"]


@dataclass(frozen=True)
class BoxPolytope:
    """Rational vertices and one basis per (k, e, j), in that order (k slowest)."""

    vertices: list[list[fmpq]]
    bases: list[tuple[int, ...]]


def control_matrices(fam: PlaneFamily, box) -> list[tuple[fmpq_mat, ...]]:
    """``[(B_{0,k}, …, B_{m−1,k}) for k]``: the Bernstein coefficient matrices on the box."""
    dx, dy = fam.degrees()
    mats, n = fam.matrices(), fam.size
    entries = [e.to_dict() for t in mats for row in t for e in row]
    beta = bernstein_rows(dense_rows(entries, (dx, dy)), (dx, dy), box)
    return [tuple(fmpq_mat(n, n, [beta[(e * n + i) * n + j][k] for i in range(n) for j in range(n)])
                  for e in range(fam.arity)) for k in range((dx + 1) * (dy + 1))]


def box_polytope(fam: PlaneFamily, box, centre_mats, *, max_vertices: int = 60, eta: float = 0.5) -> BoxPolytope | None:
    """A verified polytope for the box, or None (the search did not close, or a sum is not < 1)."""
    controls = control_matrices(fam, box)
    floats = [tuple(float_matrix(m) for m in tup) for tup in controls]
    probes = floats + [tuple(centre_mats)]
    estimates = [estimate_jsr(m, 6) for m in probes]
    rho = max(e.rho for e in estimates)
    if rho >= 1:
        return None
    lam = rho + eta * (1 - rho)
    start = canonical_start([leading_vectors(word_product_float(m, w), lam ** len(w))
                             for m, e in zip(probes, estimates) for w in (e.ties or (e.word,))])
    fp = invariant_polytope(tuple(m for tup in floats for m in tup), start, lam, max_vertices)
    if not fp.closed:
        return None
    bits = max(32, int(math.ceil(-math.log2(min(1 - lam, lam - rho)))) + 24)
    verts = canonical_vertices(round_vertices(fp.vertices, bits))
    if not verts:
        return None
    return fit_polytope(verts, controls, dyadic_above(lam * (1 + INSIDE_TOL)))


def fit_polytope(verts, controls, bound) -> BoxPolytope | None:
    """``verts`` with bases for these control matrices, every sum verified < 1 exactly, or None."""
    reps = choose_bases(verts, controls, bound, (fmpq(0), fmpq(1)))
    cache = BasisCache(verts)
    bases = []
    for k, tup in enumerate(controls):
        for e, mat in enumerate(tup):
            for j, v in enumerate(verts):
                rep = reps[(e, j)]
                basis = rep.bases[0] if rep.bernstein is None else rep.bases[k]
                try:
                    inv = cache.inverse(basis)
                except Exception:  # a singular basis: not a proof
                    return None
                if exact_sum(inv * (mat * column(v))) >= 1:
                    return None
                bases.append(tuple(basis))
    return BoxPolytope(verts, bases)


class ReuseCache:
    """A proved polytope kept for other boxes: the exact inverses of its bases (:class:`BasisCache`) and
    their float copies with the float vertices, which only skip bases (search side)."""

    def __init__(self, poly: BoxPolytope):
        self.poly = poly
        self.exact = BasisCache(poly.vertices)
        self.vf = [np.array([float(x) for x in v]) for v in poly.vertices]
        self.finv: dict[tuple[int, ...], np.ndarray] = {}

    def float_sum(self, basis, xf) -> float:
        inv = self.finv.get(basis)
        if inv is None:
            inv = self.finv[basis] = np.linalg.inv(np.array([self.vf[k] for k in basis]).T)
        return float(np.abs(inv @ xf).sum())


def reuse_polytope(poly: BoxPolytope, controls, cache: ReuseCache | None = None) -> BoxPolytope | None:
    """``poly``'s vertices on other control matrices, with only the bases it already uses (no LP):
    per (k, e, j) the first of them, its own basis for (e, j) first, with exact sum < 1; else None.
    With a :class:`ReuseCache` the inverses are kept, and a basis whose float sum is above 1 + 1e-6
    is not tried exactly (the exact sums decide)."""
    verts = poly.vertices
    cache = cache if cache is not None and cache.poly is poly else ReuseCache(poly)
    n_v, m = len(verts), len(controls[0])
    own = {}
    for idx, b in enumerate(poly.bases):
        own.setdefault((idx // n_v) % m * n_v + idx % n_v, b)
    pool = list(dict.fromkeys(poly.bases))
    bases = []
    for k, tup in enumerate(controls):
        for e, mat in enumerate(tup):
            mf = float_matrix(mat)
            for j, v in enumerate(verts):
                x, xf = None, mf @ cache.vf[j]
                first = own.get(e * n_v + j)
                for b in ([first] if first else []) + pool:
                    if cache.float_sum(b, xf) > 1 + 1e-6:
                        continue
                    x = mat * column(v) if x is None else x
                    if exact_sum(cache.exact.inverse(b) * x) < 1:
                        bases.append(b)
                        break
                else:
                    return None
    return BoxPolytope(verts, bases)
