"""The float proposal of a curve polytope (heuristic: it proposes, never decides).

At a sample value ``w0`` of the target interval: the spectrum-maximising products tied at
``w0`` (:func:`~prover.methods.jsr.polytope_search.estimate_jsr`), the factor ``F(w, μ)`` of
``χ_Π(μ^p; w)`` over Q that vanishes at ``(w0, ρ(Π(w0))^{1/p})`` (``fmpq_mpoly.factor``, exact),
for each start product the adjugate column of ``Π(w0) − μ0^p I`` of largest norm, and the
Guglielmi–Protasov orbit of those columns under ``T_i / μ0`` with every vertex named by its
word (:func:`orbit`).  Images whose word reduces (a trailing ``Π`` removed, JSR.md §6) to a
vertex's word are the cycle's identities and are not searched.  Bases for the other images:
the support of the LP ``min Σ|c|`` completed by the lowest indices that raise the rank.
What any of it proves is decided by :mod:`prover.methods.jsr.curve_polytope`.
"""

from __future__ import annotations

import numpy as np
from flint import fmpq, fmpq_mpoly

from prover.exact.branch import curve_context
from prover.methods.jsr.matrices import MatrixFamily, PolyMatrix, word_product, word_product_float
from prover.methods.jsr.polytope_search import Gauge, estimate_jsr, lp_norm, lp_support, spectral_radius

INSIDE = 1 + 1e-9


def reduce_word(word: str, start: str) -> str:
    """``word`` with trailing copies of ``start`` removed: ``T_u Π v0 / μ^{|u|+p} = T_u v0 / μ^{|u|}``
    when ``Π v0 = μ^p v0``."""
    while len(word) >= len(start) and word.endswith(start):
        word = word[:-len(start)]
    return word


def lift(p) -> fmpq_mpoly:
    ctx = curve_context()
    w = ctx.gens()[0]
    out = ctx.from_dict({})
    for k, c in enumerate(p.coeffs()):
        out += fmpq(c) * w**k
    return out


def char_poly_mu(P: PolyMatrix, p: int) -> fmpq_mpoly:
    """``det(μ^p I − Π(w))`` in Q[w, μ] (fraction-free elimination over the polynomial ring)."""
    ctx = curve_context()
    mu = ctx.gens()[1]
    n = len(P)
    A = [[(mu**p if i == j else ctx.from_dict({})) - lift(P[i][j]) for j in range(n)] for i in range(n)]
    return bareiss_det(A, ctx)


def bareiss_det(A, ctx):
    """Determinant by Bareiss' fraction-free elimination (exact divisions)."""
    n = len(A)
    A = [list(r) for r in A]
    sign, prev = 1, ctx.from_dict({(0, 0): 1})
    for k in range(n - 1):
        if A[k][k].is_zero():
            swap = next((r for r in range(k + 1, n) if not A[r][k].is_zero()), None)
            if swap is None:
                return ctx.from_dict({})
            A[k], A[swap] = A[swap], A[k]
            sign = -sign
        for i in range(k + 1, n):
            for j in range(k + 1, n):
                num = A[i][j] * A[k][k] - A[i][k] * A[k][j]
                q, r = divmod(num, prev)
                if not r.is_zero():
                    raise ArithmeticError("Bareiss division not exact")
                A[i][j] = q
        prev = A[k][k]
    return A[n - 1][n - 1] * sign


def leading_factor(chi: fmpq_mpoly, w0: float, mu0: float) -> fmpq_mpoly | None:
    """The irreducible factor of ``chi`` nearest to zero at ``(w0, μ0)`` (relative to its size),
    normalised to a primitive form with positive leading coefficient in μ; None if none is close."""
    best, score = None, None
    for f, _ in chi.factor()[1]:
        if f.degrees()[1] == 0:
            continue
        d = f.to_dict()
        val = sum(float(c) * w0**i * mu0**j for (i, j), c in ((tuple(map(int, k)), v) for k, v in d.items()))
        size = sum(abs(float(c)) * abs(w0)**i * abs(mu0)**j for (i, j), c in ((tuple(map(int, k)), v) for k, v in d.items()))
        s = abs(val) / max(size, 1e-300)
        if score is None or s < score:
            best, score = f, s
    if best is None or score > 1e-8:
        return None
    return normalise(best)


def normalise(f: fmpq_mpoly) -> fmpq_mpoly:
    """``f`` scaled so that the coefficient of its highest power of μ (then highest power of w)
    is 1 (a canonical choice by an exact rule)."""
    d = f.to_dict()
    top = max(d, key=lambda k: (k[1], k[0]))
    return f * (1 / fmpq(d[top]))


def adjugate_column_float(A: np.ndarray, c: int) -> np.ndarray:
    n = A.shape[0]
    out = np.zeros(n)
    for r in range(n):
        minor = np.delete(np.delete(A, c, axis=0), r, axis=1)
        out[r] = (-1) ** (r + c) * (np.linalg.det(minor) if n > 1 else 1.0)
    return out


class Proposal:
    """Floats at ``w0``: ``starts`` = [(word, column)], ``F``, ``vertices`` = [(start or None,
    word or unit index, scale)], and per pair ``("image", k)`` or ``("basis", S)``."""

    def __init__(self, w0, mu0, F, starts, vertices, pairs, closed):
        self.w0, self.mu0, self.F, self.starts = w0, mu0, F, starts
        self.vertices, self.pairs, self.closed = vertices, pairs, closed


def propose(fam: MatrixFamily, mats: tuple[PolyMatrix, ...], w0: fmpq, *, max_length: int = 8,
            max_vertices: int = 120) -> Proposal | None:
    """The proposal at ``w0`` (module docstring); None when no factor or no closed orbit is found."""
    Tf = fam.floats(float(w0))
    est = estimate_jsr(Tf, max_length)
    mu0 = est.rho
    words = list(est.ties or (est.word,))
    F = None
    starts = []
    for s in words:
        chi = char_poly_mu(word_product(mats, s), len(s))
        if F is None:
            F = leading_factor(chi, float(w0), mu0)
            if F is None:
                return None
        q, r = divmod(chi, F)
        if not r.is_zero():
            continue
        A = word_product_float(Tf, s) - mu0 ** len(s) * np.eye(fam.size)
        cols = [adjugate_column_float(A, c) for c in range(fam.size)]
        norms = [float(np.max(np.abs(x))) for x in cols]
        c = max(range(fam.size), key=lambda k: (round(norms[k] * 2**20), -k))
        if norms[c] <= 0:
            continue
        starts.append((s, c, cols[c]))
    if not starts:
        return None
    V = [x for _, _, x in starts]
    names: list[tuple] = [(k, "") for k in range(len(starts))]
    gauge = Gauge(V)
    new = list(range(len(V)))
    closed = False
    while len(V) <= max_vertices:
        if not new:
            closed = True
            break
        nxt = []
        for j in new:
            s, word = names[j]
            for i in range(fam.count):
                red = reduce_word(str(i) + word, starts[s][0])
                if (s, red) in names:
                    continue
                y = Tf[i] @ V[j] / mu0
                if not gauge.at_most(y, INSIDE):
                    V.append(y)
                    names.append((s, red))
                    nxt.append(len(V) - 1)
        new = nxt
    if not closed:
        return None
    A = np.array(V).T
    scales = {}
    if np.linalg.matrix_rank(A, tol=1e-10) < fam.size:  # unit vectors up to full rank, as large as fits
        top = max(float(np.max(np.abs(v))) for v in V)
        units = []
        for k in range(fam.size):
            e = np.zeros(fam.size)
            e[k] = 1.0
            if np.linalg.matrix_rank(np.column_stack([A] + [np.eye(fam.size)[:, u] for u in units] + [e]),
                                     tol=1e-10) > np.linalg.matrix_rank(np.column_stack([A] + [np.eye(fam.size)[:, u]
                                                                                         for u in units]), tol=1e-10):
                units.append(k)
        sc = None
        for f in (0.5, 0.25, 0.125, 1 / 16, 1 / 64, 1 / 256, 1 / 1024):  # the largest scale that closes
            trial = _dyadic(f * top)
            W = np.column_stack([A] + [np.eye(fam.size)[:, u] * float(trial) for u in units])
            if all(lp_norm(W, Tf[i] @ W[:, j] / mu0)[0] <= 1 - 1e-6 for i in range(fam.count)
                   for j in range(W.shape[1] - len(units), W.shape[1])):
                sc = trial
                break
        if sc is None:
            sc = _dyadic(top / 1024)
        for k in units:
            e = np.zeros(fam.size)
            e[k] = float(sc)
            A = np.column_stack([A, e])
            V.append(e)
            names.append((None, k))
            scales[k] = sc
    vertices = [(s, word, None) if s is not None else (None, word, scales[word]) for (s, word) in names]
    pairs = {}
    n = len(V)
    for i in range(fam.count):
        for j in range(n):
            s, word = names[j]
            if s is not None:
                red = reduce_word(str(i) + word, starts[s][0])
                if (s, red) in names:
                    pairs[(i, j)] = ("image", names.index((s, red)))
                    continue
            y = Tf[i] @ V[j] / mu0
            same = _equal_vertex(V, y)
            if same is not None:  # on the boundary: T_i v_j / mu = ±v_k, an identity to be proved exactly
                pairs[(i, j)] = ("equals", same)
                continue
            S = list(lp_support(A, y))
            for k in range(n):
                if len(S) >= fam.size:
                    break
                if k not in S and np.linalg.matrix_rank(A[:, S + [k]], tol=1e-10) == len(S) + 1:
                    S.append(k)
            pairs[(i, j)] = ("basis", tuple(sorted(S[:fam.size])))
    return Proposal(w0, mu0, F, [(s, c) for s, c, _ in starts], vertices, pairs, closed)


def _equal_vertex(V: list[np.ndarray], y: np.ndarray) -> tuple[int, int] | None:
    """``(k, ±1)`` with ``y ≈ ±V[k]`` (relative 1e-9; the first such k), else None (floats)."""
    scale = max(float(np.max(np.abs(y))), 1e-300)
    for k, v in enumerate(V):
        for sign in (1, -1):
            if float(np.max(np.abs(y - sign * v))) <= 1e-9 * scale:
                return k, sign
    return None


def _dyadic(x: float) -> fmpq:
    e = int(np.floor(np.log2(max(x, 1e-300))))
    return fmpq(1, 2**(-e)) if e < 0 else fmpq(2**e)


def mu_float(fam: MatrixFamily, word: str, w: float) -> float:
    return spectral_radius(word_product_float(fam.floats(w), word)) ** (1.0 / len(word))
