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

from prover.check.curve_polytope import MAX_START_WORK
from prover.exact.branch import curve_context
from prover.methods.jsr.matrices import MatrixFamily, PolyMatrix, alphabet, word_product, word_product_float
from prover.methods.jsr.polytope_search import Gauge, estimate_jsr, lp_support, spectral_radius
from prover.methods.jsr.products import lyndon_words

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
    normalised by :func:`normalise`; None if none is close."""
    best, score = None, None
    for f, _ in chi.factor()[1]:
        if f.degrees()[1] == 0:
            continue
        d = [(int(k[0]), int(k[1]), float(v)) for k, v in f.to_dict().items()]
        val = sum(c * w0**i * mu0**j for i, j, c in d)
        size = sum(abs(c) * abs(w0)**i * abs(mu0)**j for i, j, c in d)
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
    """Floats at ``w0``: ``starts`` = [(word, column)] (eigenvector starts), ``units`` = [(k, scale)]
    (constant starts ``scale · e_k``, numbered after the eigenvector starts), ``F``, ``vertices`` =
    [(start, word)] (``v = T_word x_start / μ^{|word|}``), and per pair ``("image", k)``,
    ``("equals", (k, ±1))`` or ``("basis", S)``."""

    def __init__(self, w0, mu0, F, starts, units, vertices, pairs, closed):
        self.w0, self.mu0, self.F, self.starts, self.units = w0, mu0, F, starts, units
        self.vertices, self.pairs, self.closed = vertices, pairs, closed

    def reduce(self, s: int, word: str) -> str:
        """The word of the vertex ``T_word x_s`` after the cycle identity (eigenvector starts only)."""
        return reduce_word(word, self.starts[s][0]) if s < len(self.starts) else word


def _orbit(Tf, mu0, V, names, new, reduce, max_vertices, gauge):
    """Extend ``V`` (and ``names``) by the Guglielmi–Protasov orbit of the vertices ``new``; True if
    it closed below ``max_vertices``."""
    while len(V) <= max_vertices:
        if not new:
            return True
        nxt = []
        for j in new:
            s, word = names[j]
            for i in range(len(Tf)):
                red = reduce(s, str(i) + word)
                if (s, red) in names:
                    continue
                y = Tf[i] @ V[j] / mu0
                if not gauge.at_most(y, INSIDE):
                    V.append(y)
                    names.append((s, red))
                    nxt.append(len(V) - 1)
        new = nxt
    return False


def propose(fam: MatrixFamily, mats: tuple[PolyMatrix, ...], w0: fmpq, *, max_length: int = 8,
            max_vertices: int = 120) -> Proposal | None:
    """The proposal at ``w0`` (module docstring); None when no factor or no closed orbit is found.
    When the orbit does not span, unit vectors (the largest scale ``2^-k`` of the largest vertex
    coordinate for which the orbit closes again) start orbits of their own."""
    Tf = fam.floats(float(w0))
    est = estimate_jsr(Tf, max_length)
    mu0 = est.rho
    words = list(est.ties or (est.word,))
    F = None
    starts = []
    for s in words:
        if len(s) * fam.size > MAX_START_WORK:  # the checker's limit (prover/check/curve_polytope.py)
            continue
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
    eig = [(s, c) for s, c, _ in starts]
    probe = Proposal(w0, mu0, F, eig, [], [], {}, False)
    V = [x for _, _, x in starts]
    names: list[tuple] = [(k, "") for k in range(len(starts))]
    if not _orbit(Tf, mu0, V, names, list(range(len(V))), probe.reduce, max_vertices, Gauge(V)):
        return None
    n = fam.size
    units = []
    if np.linalg.matrix_rank(np.array(V).T, tol=1e-10) < n:
        ks = []
        for k in range(n):
            M = np.column_stack(V + [np.eye(n)[:, u] for u in ks])
            rank = np.linalg.matrix_rank(M, tol=1e-10)
            if np.linalg.matrix_rank(np.column_stack([M, np.eye(n)[:, k]]), tol=1e-10) > rank:
                ks.append(k)
        top = max(float(np.max(np.abs(v))) for v in V)
        done = None
        for f in (1 / 2, 1 / 4, 1 / 16, 1 / 64, 1 / 256, 1 / 1024):
            sc = _dyadic(f * top)
            V2, names2 = list(V), list(names)
            units = [(k, sc) for k in ks]
            for u, (k, _) in enumerate(units):
                V2.append(np.eye(n)[:, k] * float(sc))
                names2.append((len(starts) + u, ""))
            probe.units = units
            first = len(V)
            if _orbit(Tf, mu0, V2, names2, list(range(first, len(V2))), probe.reduce, max_vertices, Gauge(V2)):
                done = (V2, names2)
                break
        if done is None:
            return None
        V, names = done
    prop = Proposal(w0, mu0, F, eig, units, list(names), {}, True)
    A = np.array(V).T
    pairs = {}
    for i in range(fam.count):
        for j in range(len(V)):
            s, word = names[j]
            red = prop.reduce(s, str(i) + word)
            if s < len(starts) and (s, red) in names:
                pairs[(i, j)] = ("image", names.index((s, red)))
                continue
            if s >= len(starts) and (s, red) in names:  # a unit's orbit: the image is that vertex
                pairs[(i, j)] = ("image", names.index((s, red)))
                continue
            y = Tf[i] @ V[j] / mu0
            same = _equal_vertex(V, y)
            if same is not None:  # on the boundary: T_i v_j / mu = ±v_k, an identity to be proved exactly
                pairs[(i, j)] = ("equals", same)
                continue
            S = list(lp_support(A, y))
            for k in range(len(V)):
                if len(S) >= n:
                    break
                if k not in S and np.linalg.matrix_rank(A[:, S + [k]], tol=1e-10) == len(S) + 1:
                    S.append(k)
            pairs[(i, j)] = ("basis", tuple(sorted(S[:n])))
    prop.pairs = pairs
    return prop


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


def end_study(fam: MatrixFamily, w: float, max_length: int = 6) -> str | None:
    """Why curve polytopes may not reach the end ``w`` (floats; a diagnosis for the user, never a
    claim): the Lyndon words of length ≤ ``max_length`` whose ``ρ(P)^{1/|P|}`` ties the largest
    one at ``w`` (relative 1e-9) and how many eigenvalues of the best product have that modulus.
    A text when the best product is not dominant there (more than the best word and its mirror
    image tie, or a second eigenvalue of the same modulus), else None."""
    Tf = fam.floats(w)
    scored = [(spectral_radius(word_product_float(Tf, u)) ** (1.0 / len(u)), u)
              for u in lyndon_words(max_length, alphabet(fam.count))]
    top = max(r for r, _ in scored)
    tied = [u for r, u in scored if r >= top * (1 - 1e-9)]
    best = min(tied, key=lambda u: (len(u), u))
    ev = np.abs(np.linalg.eigvals(word_product_float(Tf, best)))
    lead = int(np.sum(ev >= ev.max() * (1 - 1e-9)))
    if len(tied) <= 2 and lead == 1:
        return None
    return (f"at w = {w:.9g} (float study) {len(tied)} of the {len(scored)} products of length <= {max_length} reach "
            f"the largest rho(P)^(1/|P|) = {top:.9g} and T_{best} has {lead} eigenvalue(s) of that modulus: no "
            "dominant spectrum-maximising product there, so the images a curve polytope needs strictly inside "
            "approach its boundary; each polytope stops short of this end and the next needs longer vertex "
            "chains: finitely many curve polytopes cannot reach it")
