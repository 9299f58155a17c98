"""An exact joint spectral radius at one value from a dominant spectrum-maximising product
(issue 18, the rational case).

For matrices ``T_0, …, T_{m−1}`` (rational, at one value) and a product ``Π = T_{w_1}⋯T_{w_p}``:
``ρ(Π)^{1/p} ≤ JSR`` always, and if a symmetric polytope ``K = absco(V)`` spanning ``R^N`` has
``T_i K ⊆ λK`` for every ``i`` then ``JSR ≤ λ``.  With ``λ = ρ(Π)^{1/p}`` both meet: the JSR is
``λ`` exactly (Guglielmi–Protasov, Found. Comput. Math. 13 (2013); Möller–Reif 2014; JSR.md §3).
Such a ``K`` is built from the leading eigenvector of ``Π`` and its images under
``T_i / λ`` (the invariant-polytope algorithm), which closes when ``Π`` is a *dominant*
spectrum-maximising product (its leading eigenvalue simple, every other product strictly smaller).

What is proved here (exact rationals throughout): ``λ`` is rational (``ρ(Π)`` a rational root of
``χ_Π``, simple and of strictly largest modulus — :func:`dominant_rational_root` — and a perfect
``p``-th power); the leading eigenvector is the exact nullspace of ``Π − rI``; every image ``T_i v / λ``
kept out of ``V`` is exactly inside ``absco(V)`` (``Σ|c_k| ≤ 1`` in an exact solve on a support), and
each (matrix, vertex) pair gets the basis of that proof, so ``Σ|c| ≤ λ`` for ``T_i v_j`` exactly
(re-verified by :func:`prover.methods.jsr.polytope.norm_bound_at`).  The float part is only the
choice of the product (:func:`prover.methods.jsr.polytope_search.estimate_jsr`) and the LP that
proposes each support (:func:`prover.methods.jsr.polytope_search.lp_support`); a wrong proposal
only adds a vertex.  None when any step fails: no rational dominant product of length at most
``max_length``, a defective or tied leading eigenvalue (the 4-point scheme at ``ω = 1/16``), or
no closure within ``max_vertices``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from flint import fmpq, fmpq_mat, fmpq_poly, fmpz

from prover.methods.dgl.spectral import all_roots_in_unit_disk
from prover.methods.jsr.matrices import MatrixFamily, word_product_at
from prover.methods.jsr.polytope import Representation, norm_bound_at
from prover.methods.jsr.polytope_search import ExactBases, estimate_jsr, lp_support

__all__ = ["ExtremalPolytope", "dominant_rational_root", "exact_root", "extremal_polytope", "kernel_vector"]

SMALL = fmpq(1, 64)  # the scale of the unit vectors added when the orbit does not span R^N


@dataclass(frozen=True)
class ExtremalPolytope:
    """``JSR(T_0, …) = rho`` exactly at ``value``: ``ρ(P(word)) = rho^{len(word)}`` and the polytope
    ``absco(vertices)`` has ``Σ|c| ≤ rho`` for every pair in ``bases`` (one basis each)."""

    word: str
    rho: fmpq
    vertices: list[list[fmpq]]
    bases: dict[tuple[int, int], Representation]


def dominant_rational_root(chi: fmpq_poly) -> fmpq | None:
    """The root ``r`` of ``chi`` of largest modulus when it is rational, nonzero, simple and
    dominant (every other root of strictly smaller modulus), else None (exact: the rational roots
    from the factorisation, the others by Schur–Cohn on ``(χ/(x − r))(|r| x)``)."""
    _, factors = chi.factor()
    roots = [(-f.coeffs()[0] / f.coeffs()[1], e) for f, e in factors if f.degree() == 1]
    if not roots:
        return None
    r, e = max(roots, key=lambda re: (abs(re[0]), re[0]))
    if e != 1 or r == 0:
        return None
    rest = chi // fmpq_poly([-r, 1])
    a = abs(r)
    return r if all_roots_in_unit_disk(fmpq_poly([c * a**k for k, c in enumerate(rest.coeffs())])) else None


def exact_root(x: fmpq, p: int) -> fmpq | None:
    """``x^{1/p}`` when it is rational (``x > 0``), else None."""
    if not x > 0:
        return None
    num, den = fmpz(x.p).root(p), fmpz(x.q).root(p)
    return fmpq(num, den) if num**p == x.p and den**p == x.q else None


def kernel_vector(A: fmpq_mat) -> list[fmpq]:
    """The first vector of the rref basis of ``ker A`` (exact; ``A`` singular): 1 at the first free
    column, minus that column of the reduced rows at the pivots."""
    N = A.ncols()
    R, rank = A.rref()
    pivots, row = [], 0
    for c in range(N):
        if row < rank and R[row, c] != 0:
            pivots.append(c)
            row += 1
    free = next(c for c in range(N) if c not in pivots)
    v = [fmpq(0)] * N
    v[free] = fmpq(1)
    for k, c in enumerate(pivots):
        v[c] = -R[k, free]
    return v


def _eigenvector(P: fmpq_mat, r: fmpq) -> list[fmpq]:
    """The eigenvector of the simple eigenvalue ``r`` (exact, :func:`kernel_vector` of ``P − rI``),
    scaled so that its first coordinate of largest modulus is 1."""
    N = P.nrows()
    v = kernel_vector(P - r * fmpq_mat(N, N, [fmpq(int(i == j)) for i in range(N) for j in range(N)]))
    big = max(abs(x) for x in v)
    top = next(x for x in v if abs(x) == big)
    return [x / top for x in v]


def _floats(v: list[fmpq]) -> np.ndarray:
    return np.array([float(x) for x in v])


class _Hull:
    """``absco(V)`` of a growing list of exact vertices, with the exact membership test."""

    def __init__(self, N: int):
        self.N = N
        self.vertices: list[list[fmpq]] = []
        self.columns: list[np.ndarray] = []

    def add(self, v: list[fmpq]) -> int:
        self.vertices.append(v)
        self.columns.append(_floats(v))
        return len(self.vertices) - 1

    def matrix(self, columns: list[int], extra: list[list[fmpq]] = ()) -> fmpq_mat:
        """The ``N × k`` matrix of the vertices ``columns`` (then the vectors ``extra``)."""
        vs = [self.vertices[c] for c in columns] + list(extra)
        return fmpq_mat(self.N, len(vs), [v[r] for r in range(self.N) for v in vs])

    def rank(self) -> int:
        return self.matrix(list(range(len(self.vertices)))).rank()

    def inside(self, x: list[fmpq]) -> list[int] | None:
        """A support ``S`` (independent vertices) with ``x = Σ_{k∈S} c_k v_k`` and ``Σ|c_k| ≤ 1``
        exactly, proposed by the LP ``min Σ|c|``; None when the proposal does not prove it."""
        if not self.vertices:
            return None
        support = lp_support(np.column_stack(self.columns), _floats(x))
        if not support:
            return None
        chosen: list[int] = []
        for k in support:  # independent, exactly
            if self.matrix(chosen + [k]).rank() == len(chosen) + 1:
                chosen.append(k)
        A = self.matrix(chosen)
        At = A.transpose()
        xc = fmpq_mat(self.N, 1, x)
        c = (At * A).inv() * (At * xc)
        if A * c != xc or sum((abs(c[k, 0]) for k in range(len(chosen))), fmpq(0)) > 1:
            return None
        return chosen


def _closure(mats: tuple[fmpq_mat, ...], lam: fmpq, start: list[list[fmpq]], max_vertices: int,
             should_stop=None) -> tuple[list[list[fmpq]], dict[tuple[int, int], list[int]]] | None:
    """The orbit of the ``start`` vectors under ``T_i / lam``, kept exactly-inside images dropped; unit vectors
    scaled by ``SMALL`` added (and mapped) when the orbit closes without spanning.  Returns the
    vertices and, per (matrix, vertex), the support proving ``T_i v_j / lam ∈ absco(V)``; None at the
    vertex cap or when ``should_stop()`` says yes."""
    N = mats[0].nrows()
    scaled = [m / lam for m in mats]
    hull = _Hull(N)
    queue = []
    for x in start:  # a start vector inside the ones before is not a vertex
        if hull.inside(x) is None:
            queue.append(hull.add(x))
    support: dict[tuple[int, int], list[int]] = {}
    while True:
        new = []
        for j in queue:
            for i, A in enumerate(scaled):
                if should_stop is not None and should_stop():
                    return None
                y = A * fmpq_mat(N, 1, hull.vertices[j])
                x = [y[r, 0] for r in range(N)]
                if all(c == 0 for c in x):
                    support[(i, j)] = []
                    continue
                s = hull.inside(x)
                if s is None:
                    if len(hull.vertices) >= max_vertices:
                        return None
                    k = hull.add(x)
                    new.append(k)
                    s = [k]
                support[(i, j)] = s
        queue = new
        if not queue:
            rank = hull.rank()
            if rank == N:
                return hull.vertices, support
            for r in range(N):  # the missing directions, small
                e = [SMALL if k == r else fmpq(0) for k in range(N)]
                if hull.matrix(list(range(len(hull.vertices))), [e]).rank() > rank:
                    queue.append(hull.add(e))
                    rank += 1


def extremal_polytope(fam: MatrixFamily, value=None, *, max_length: int = 2, max_vertices: int = 200,
                      should_stop=None) -> ExtremalPolytope | None:
    """The exact JSR of ``fam`` at ``value`` (None: a family without parameter) when a dominant
    spectrum-maximising product of length ``≤ max_length`` with a rational ``ρ(Π)^{1/p}`` exists and
    its polytope closes within ``max_vertices`` (module docstring); else None."""
    v = fmpq(0) if value is None else fmpq(value)
    at = fam.at(v)
    est = estimate_jsr(fam.floats(float(v)), 10)
    found: list[tuple[fmpq, str, fmpq_mat, fmpq]] = []  # (λ, word, Π, its leading eigenvalue)
    for word in est.ties or (est.word,):
        if len(word) > max_length:
            continue
        P = word_product_at(at, word)
        r = dominant_rational_root(P.charpoly())
        lam = None if r is None else exact_root(abs(r), len(word))
        if lam is not None:
            found.append((lam, word, P, r))
    if not found:
        return None
    lam = max(f[0] for f in found)
    tied = [f for f in found if f[0] == lam]  # several dominant products (a word and its mirror): all start
    closed = _closure(at, lam, [_eigenvector(P, r) for _, _, P, r in tied], max_vertices, should_stop)
    if closed is None:
        return None
    vertices, supports = closed
    eb = ExactBases(vertices)
    bases = {pair: Representation(None, (eb.complete(s),)) for pair, s in sorted(supports.items())}
    if not norm_bound_at(None, 0, vertices, bases, v, fam) <= lam:  # a self-check: proved above
        return None
    return ExtremalPolytope(tied[0][1], lam, vertices, bases)
