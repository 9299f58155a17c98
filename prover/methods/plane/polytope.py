"""An invariant polytope on a box: ``JSR < 1`` at every point of it, exactly (JSR.md §3, §8).

Let ``B_{e,k}`` be the tensor Bernstein coefficient matrices of ``T_e`` on the box (entrywise,
:mod:`prover.algebra.bernstein2`); every ``T_e(p)``, p in the box, is the convex combination
``Σ_k β_k(p) B_{e,k}``.  If the rational vertices V span Rᴺ and for every k, e and vertex ``v_j`` a
basis ``S ⊆ V`` gives ``c = V_S⁻¹ B_{e,k} v_j`` with ``Σ|c| < 1``, then ``‖B_{e,k}‖_K < 1`` for the
polytope norm of ``K = absco(V)``, hence ``‖T_e(p)‖_K < 1`` (convexity) and
``JSR(T_0(p), …) < 1``: ``ΔD^l S`` is contractive on the whole box (Guglielmi–Protasov 2013;
DGL88 Theorems 3.4, 4.1).  The float search (:func:`prover.methods.jsr.polytope_search.invariant_polytope`
on all ``B_{e,k}``) proposes V and the bases; :func:`box_polytope` verifies every sum exactly.

For small orders (:func:`small_order`: at most :data:`SMALL_BASES` N-subsets of the vertices; corner
cutting's 2 × 2 matrices) :func:`box_polytope_small` proposes without linear programs: the gauge
``min Σ|c|, Vc = x`` of ``absco(V)`` is the least ``Σ|V_S⁻¹ x|`` over the bases S (a basic optimal
solution exists), evaluated for all S and many x at once (:class:`SmallGauge`); ``λ`` lies between 1 and
:func:`mixed_estimate` (products of all the ``B_{e,k}`` together, a lower bound of their JSR), vertices
inside the others' ``absco`` are dropped, and :func:`fit_small` accepts a basis only when its exact sum is
< 1.  Floats propose, exact sums decide, as above.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np

from flint import fmpq, fmpq_mat

from prover.algebra.bernstein2 import bernstein_rows, dense_rows
from prover.methods.jsr.matrices import float_matrix, word_product_at, word_product_float
from prover.methods.jsr.polytope import BasisCache, column
from prover.methods.jsr.polytope_search import (INSIDE_TOL, canonical_orbit, canonical_start, canonical_vertices,
                                                choose_bases, coarse_bits, dyadic_above, estimate_jsr, exact_sum,
                                                leading_vectors, round_vertices)
from prover.methods.plane.family import PlaneFamily

__all__ = ["BoxPolytope", "ReuseCache", "control_matrices", "box_polytope", "box_polytope_small", "fit_polytope",
           "fit_small", "mixed_estimate", "reuse_polytope", "small_order", "SmallGauge"]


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
    margin = min(1 - lam, lam - rho)
    bits = max(32, int(math.ceil(-math.log2(margin))) + 24)
    products = [word_product_at(m, w) for m, e in zip(controls, estimates) for w in (e.ties or (e.word,))]
    fp, verts, lam_q = canonical_orbit(tuple(m for tup in floats for m in tup), tuple(m for tup in controls for m in tup),
                                       start, lam, margin, bits, products=products, max_vertices=max_vertices)
    if not fp.closed or not verts:
        return None
    return fit_polytope(verts, controls, dyadic_above(float(lam_q) * (1 + INSIDE_TOL)))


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


# -- a small-order search without linear programs (floats: proposes, never decides) ----------------------

SMALL_BASES = 6000
"""Up to this many N-subsets of the vertices the gauge is the least ``Σ|V_S⁻¹ x|`` over all bases S
(a basic optimal solution of ``min Σ|c|, Vc = x`` exists), computed for many ``x`` at once in numpy."""


class SmallGauge:
    """``min Σ|c| s.t. Vc = x`` over all N-subsets of the columns of ``V`` (floats, search only)."""

    def __init__(self, V: np.ndarray):
        N, n = V.shape
        self.N = N
        self.V = V
        self.subsets = np.zeros((0, N), dtype=int)
        self.inv = np.zeros((0, N, N))
        if n >= N:
            self._join(np.array(list(itertools.combinations(range(n), N)), dtype=int))

    def _join(self, subs: np.ndarray) -> None:
        mats = self.V[:, subs].transpose(1, 0, 2)            # (s, N, N): columns are the vertices
        dets = np.abs(np.linalg.det(mats))
        scale = np.prod(np.abs(mats).max(axis=1) + 1e-300, axis=1)
        good = dets > 1e-10 * scale
        if good.any():
            self.subsets = np.concatenate([self.subsets, subs[good]])
            self.inv = np.concatenate([self.inv, np.linalg.inv(mats[good])])

    def add(self, v: np.ndarray) -> None:
        """One more vertex: the subsets holding it join."""
        N, n = self.N, self.V.shape[1]
        self.V = np.column_stack([self.V, v])
        if n + 1 >= N:
            self._join(np.array([c + (n,) for c in itertools.combinations(range(n), N - 1)], dtype=int))

    def values(self, X: np.ndarray, best: int = 0) -> tuple[np.ndarray, np.ndarray | None]:
        """``(gauge, order)`` for the columns of ``X``: the gauge of each (``inf`` outside the span) and, with
        ``best = b``, the ``b`` subsets of least ``Σ|c|`` for each column, in increasing order (ties: the lower
        index; rows of indices into :attr:`subsets`)."""
        q = X.shape[1]
        if not len(self.subsets):
            return np.full(q, np.inf), (np.zeros((0, q), int) if best else None)
        sums = np.abs(np.einsum("sij,jq->siq", self.inv, X)).sum(axis=1)    # (s, q)
        if not best:
            return sums.min(axis=0), None
        b = min(best, len(self.subsets))
        part = np.argpartition(sums, b - 1, axis=0)[:b] if b < len(self.subsets) else np.tile(np.arange(b)[:, None], (1, q))
        order = np.empty_like(part)
        for c in range(q):
            cand = part[:, c]
            order[:, c] = cand[np.lexsort((cand, sums[cand, c]))]
        return sums[order[0], np.arange(q)], order

    def value(self, x: np.ndarray, start: int = 0) -> float:
        """The least ``Σ|c|`` over the subsets from index ``start`` on."""
        if len(self.subsets) <= start:
            return math.inf
        return float(np.abs(self.inv[start:] @ x).sum(axis=1).min())


def small_order(n_vertices: int, N: int) -> bool:
    return math.comb(max(n_vertices, N), N) <= SMALL_BASES


def mixed_estimate(mats: list[np.ndarray], length: int = 3) -> float:
    """``max ρ(P)^{1/k}`` over all products of length ≤ ``length`` of ``mats`` (floats; a lower bound of
    their JSR)."""
    M = np.array(mats)
    best, level = 0.0, M
    for k in range(1, length + 1):
        if k > 1:
            if level.shape[0] * M.shape[0] > 20000:
                break
            level = np.einsum("aij,bjk->abik", level, M).reshape(-1, *M.shape[1:])
        rho = np.abs(np.linalg.eigvals(level)).max()
        best = max(best, float(rho) ** (1.0 / k))
    return best


def small_search(mats: list[np.ndarray], start: list[np.ndarray], lam: float, max_vertices: int,
                 tol: float = 1e-9) -> np.ndarray | None:
    """Guglielmi–Protasov for ``T/λ``, ``T`` in ``mats``, with :class:`SmallGauge` (floats): the vertices
    (rows) of a closed polytope, or None (the cap was reached first)."""
    N = mats[0].shape[0]
    V = [np.asarray(v, float) for v in start]
    gauge = SmallGauge(np.array(V).T)
    new = list(V)
    M = np.array(mats)
    while True:
        if not new:
            if np.linalg.matrix_rank(np.array(V).T, tol=1e-10) == N:
                break
            scale = 1e-3 * max(float(np.max(np.abs(v))) for v in V)
            for k in range(N):
                e = np.zeros(N)
                e[k] = scale
                if np.linalg.matrix_rank(np.column_stack(V + [e]), tol=1e-10) > np.linalg.matrix_rank(np.column_stack(V), tol=1e-10):
                    V.append(e)
                    new.append(e)
                    gauge.add(e)
            continue
        imgs = (np.einsum("mij,qj->qmi", M, np.array(new)) / lam).reshape(-1, N).T   # per new vertex, per matrix
        vals, _ = gauge.values(imgs)
        new = []
        before = len(gauge.subsets)  # the images are outside absco of the vertices up to here
        for q in np.nonzero(vals > 1 + tol)[0]:
            y = imgs[:, q]
            if new and gauge.value(y, before) <= 1 + tol:
                continue
            V.append(y)
            new.append(y)
            gauge.add(y)
            if len(V) > max_vertices:
                return None
    return _pruned(np.array(V))


def _pruned(V: np.ndarray) -> np.ndarray:
    """``V`` without the vertices inside ``absco`` of the others (they change nothing), last first."""
    g = SmallGauge(V.T)
    if not len(g.subsets):
        return V
    sums = np.abs(np.einsum("sij,jq->siq", g.inv, V.T)).sum(axis=1)          # (s, vertices)
    member = np.zeros((len(g.subsets), len(V)), dtype=bool)
    member[np.arange(len(g.subsets))[:, None], g.subsets] = True
    dropped = np.zeros(len(g.subsets), dtype=bool)
    keep = np.ones(len(V), dtype=bool)
    for j in range(len(V) - 1, -1, -1):
        ok = ~dropped & ~member[:, j]
        if ok.any() and sums[ok, j].min() < 1 - 1e-9:
            keep[j] = False
            dropped |= member[:, j]
    return V[keep]


def fit_small(verts, controls) -> BoxPolytope | None:
    """``verts`` with bases chosen by :class:`SmallGauge` (the best few in float order, each accepted only
    when its exact sum is < 1), or None."""
    N = len(verts[0])
    V = np.array([[float(x) for x in v] for v in verts]).T
    gauge = SmallGauge(V)
    if not len(gauge.subsets):
        return None
    cache = BasisCache(verts)
    bases = []
    for tup in controls:
        for mat in tup:
            imgs = [mat * column(v) for v in verts]
            X = np.array([[float(x[r, 0]) for x in imgs] for r in range(N)])
            vals, order = gauge.values(X, best=4)
            for j, x in enumerate(imgs):
                if not vals[j] < 1:
                    return None
                for s in order[:, j]:
                    basis = tuple(int(i) for i in gauge.subsets[s])
                    if exact_sum(cache.inverse(basis) * x) < 1:
                        bases.append(basis)
                        break
                else:
                    return None
    return BoxPolytope(verts, bases)


def box_polytope_small(fam: PlaneFamily, box, centre_mats, controls=None, *, max_vertices: int = 40,
                       etas=(0.5, 0.8)) -> tuple[BoxPolytope | None, list | None]:
    """:func:`box_polytope` without linear programs, for small orders (:func:`small_order`): ``λ`` from the
    mixed estimate of all Bernstein coefficient matrices (products of length ≤ 3), then ``λ`` nearer 1 if
    the search does not close.  Returns ``(polytope or None, the rational vertex set tried or None)``."""
    controls = controls or control_matrices(fam, box)
    floats = [float_matrix(m) for tup in controls for m in tup]
    probes = [tuple(centre_mats)]
    estimates = [estimate_jsr(tuple(centre_mats), 6)]
    rho = max(mixed_estimate(floats), estimates[0].rho)
    if rho >= 1 - 1e-9:
        return None, None
    tried = None
    for eta in etas:
        lam = rho + eta * (1 - rho)
        start = canonical_start([leading_vectors(word_product_float(m, w), lam ** len(w))
                                 for m, e in zip(probes, estimates) for w in (e.ties or (e.word,))])
        V = small_search(floats, start, lam, max_vertices)
        if V is None:
            continue
        margin = min(1 - lam, lam - rho)
        # the float orbit's vertices on the coarse grid of canonical_orbit's start vectors (8 bits finer
        # than the margin): float noise far below it rarely reaches a rounding boundary
        verts = canonical_vertices(round_vertices(V, coarse_bits(margin, max(32, int(math.ceil(-math.log2(margin))) + 24))))
        if not verts or len(verts) < len(verts[0]):
            continue
        tried = verts
        poly = fit_small(verts, controls)
        if poly is not None:
            return poly, verts
    return None, tried
