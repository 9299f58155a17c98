"""The invariant-polytope search, in floats: proposes, never decides.

Everything here is heuristic (IEEE doubles, scipy's HiGHS linear programs);
its only output is a *candidate*: rational vertices ``V`` and, for every
matrix ``T_i`` and vertex ``v_j``, bases ``S ⊆ V`` (a
:class:`prover.methods.jsr.polytope.Representation`).  Whether the candidate proves
anything is decided exactly by :mod:`prover.methods.jsr.polytope` (and re-verified by
:mod:`prover.check.polytope`).

1. **JSR estimate.**  ``ρ̂ = max ρ(P)^{1/k}`` over Lyndon words of length
   ``≤ k_max`` (a lower bound of the JSR in exact arithmetic; here a float
   estimate), attained by the *candidate spectrum-maximising product*; words
   tying with it are kept too.
2. **Guglielmi–Protasov algorithm** (Found. Comput. Math. 13 (2013);
   Mejstrik, ACM TOMS 46 (2020); JSR.md §3) for a symmetric polytope
   ``absco(V) = {Σ c_k v_k : Σ|c_k| ≤ 1}``: start from the leading
   eigenvectors of the candidate products (real and imaginary parts when the
   leading eigenvalue is not real; the Jordan chain, suitably scaled, when it
   is defective), map the new vertices by ``T / λ`` with ``λ`` a little above
   ``ρ̂``, and keep an image only if the linear program ``min Σ|c| s.t. Vc = x``
   shows it outside ``absco(V)`` (value > 1); stop when nothing new is kept, or
   at a vertex cap.  With ``λ > JSR`` every orbit shrinks geometrically, so the
   search ends once ``V`` spans ``R^N`` (unit vectors, scaled small, are added
   when the orbit does not span).  For a target interval ``[a, b]`` the
   matrices mapped are the Bernstein coefficients of ``T_0, T_1`` on it (for
   affine ``T(w)``: ``T(a), T(b)``).
3. **Rounding.**  Coordinates are rounded to a dyadic grid, and each pair
   ``(i, j)`` gets, per matrix mapped, the basis on which the LP for the image
   of ``v_j`` (with the rounded ``V``) is supported, completed to ``N``
   linearly independent vertices.

**Canonical form (exact rules, so that certificates are the same bytes on every
machine).**  Eigenvectors have no defined sign (nor, when complex, phase), and
LAPACK orders equal-modulus eigenvalues as it likes: the start vectors are
scaled so that their largest coordinate (complex: rotated real) is positive and
sorted, within the group of each product, before the search
(:func:`canonical_start`).  After rounding, every vertex is multiplied by
the sign that makes its first nonzero coordinate positive (``absco(V)`` is
symmetric, so the polytope is the same), duplicates and zero vectors are
removed and the vertices sorted by their exact rational tuples
(:func:`canonical_vertices`).  The bases are then chosen from these rational
vertices: the LP (fed the correctly rounded floats of exact images) only
proposes a support; its independence, the completion to ``N`` vertices
(largest exact distance to the span so far, ties to the lowest index) and the
acceptance of a cached basis (``Σ|c| ≤ bound`` exactly) are decided in exact
arithmetic.  No float of the orbit itself is rounded into the output either
(:func:`canonical_orbit`): λ and the start vectors are fixed on a coarse grid (start
eigenvectors by exact inverse iteration) before the float search, which only chooses which
images become vertices; the vertices are recomputed exactly from those choices.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from flint import fmpq, fmpq_mat, fmpz, fmpz_mat

from prover.algebra.scheme import Laurent

from prover.methods.jsr.matrices import (MatrixFamily, alphabet, family, float_matrix, word_product_at,
                                        word_product_float)
from prover.methods.jsr.polytope import BasisCache, Representation, column
from prover.methods.jsr.products import lyndon_words

INSIDE_TOL = 1e-9
"""An image with LP value ≤ 1 + INSIDE_TOL counts as inside (the exact check has
margin 1 − λ ≫ this)."""


# -- 1. the JSR estimate ----------------------------------------------------------

@dataclass(frozen=True)
class JsrEstimate:
    """``rho = ρ(P(word))^{1/len(word)}``, the largest over the Lyndon words tried
    (floats); ``ties`` are the words within a relative 1e-9 of it (at most four), by their
    estimate rounded to ``2^-30`` and then in the order of :func:`lyndon_words`; ``word`` is
    the first, so exact ties (e.g. a word and its mirror image) are not ordered by float noise."""

    rho: float
    word: str
    ties: tuple[str, ...] = ()


def spectral_radius(m: np.ndarray) -> float:
    return float(np.max(np.abs(np.linalg.eigvals(m)))) if m.size else 0.0


def estimate_jsr(mats: tuple[np.ndarray, ...], max_length: int = 10) -> JsrEstimate:
    """The best product ``ρ(P)^{1/k}`` over Lyndon words up to ``max_length`` over the
    ``m = len(mats)`` letters, shortened to the largest length ``k`` with ``m^k <= 2^max_length``
    (the binary budget) (floats)."""
    m = len(mats)
    length = max(k for k in range(1, max_length + 1) if m**k <= 2**max_length)  # binary: max_length
    scored = [(spectral_radius(word_product_float(mats, w)) ** (1.0 / len(w)), w)
              for w in lyndon_words(length, alphabet(m))]
    best = scored[0]
    for r, w in scored:
        if r > best[0] * (1 + 1e-12):
            best = (r, w)
    # the ties by their estimate on a 2^-30 grid (float noise does not reorder exact ties), then in
    # Lyndon order; the first is the word
    near = [(i, r, w) for i, (r, w) in enumerate(scored) if r >= best[0] * (1 - 1e-9)]
    near.sort(key=lambda irw: (-round(irw[1] * 2**30), irw[0]))
    ties = tuple(w for _, _, w in near[:4])
    return JsrEstimate(best[0], ties[0], ties)


# -- 2. the Guglielmi–Protasov search ------------------------------------------------

def lp_norm(V: np.ndarray, x: np.ndarray, *, basic: bool = False):
    """``min Σ|c|`` subject to ``V c = x`` (columns of ``V`` are the vertices):
    the gauge of ``absco(V)`` at ``x`` (``inf`` if ``x`` is outside the span).
    Returns ``(value, c)``; ``basic`` asks for a vertex solution (dual simplex,
    interior point as a fallback when HiGHS reports a numerical failure).  The
    solution is re-solved on its support (least squares), so the value is
    accurate far below HiGHS's feasibility tolerance (the margins near an end
    of a proved range are ~1e-7 and smaller)."""
    from scipy.optimize import linprog  # only here: scipy is imported by the commands that search polytopes

    n = V.shape[1]
    res = None
    for method in (("highs-ds", "highs-ipm") if basic else ("highs", "highs-ipm")):
        res = linprog(np.ones(2 * n), A_eq=np.hstack([V, -V]), b_eq=x, bounds=(0, None), method=method)
        if res.status != 4:  # 4: numerical difficulties
            break
    if res.status != 0:
        return math.inf, None
    c = res.x[:n] - res.x[n:]
    support = [int(k) for k in np.argsort(-np.abs(c), kind="stable")[:V.shape[0]] if abs(c[k]) > 1e-14]
    if support:
        cs, *_ = np.linalg.lstsq(V[:, support], x, rcond=None)
        if np.linalg.norm(V[:, support] @ cs - x) <= 1e-13 * max(np.linalg.norm(x), 1e-300):
            c = np.zeros(n)
            c[support] = cs
            return float(np.sum(np.abs(cs))), c
    return float(res.fun), c


def leading_vectors(m: np.ndarray, target: float | None = None) -> list[np.ndarray]:
    """Real vectors spanning the leading eigenspace of ``m`` (real and imaginary parts
    for a complex leading eigenvalue), each scaled to ∞-norm 1.

    For a real leading eigenvalue ``μ`` that looks defective (geometric
    multiplicity below the algebraic one, in floats) the Jordan chain
    ``(m − μ)u_{k+1} = u_k`` is added, ``u_{k+1}`` scaled by ``s^k`` with
    ``s = 0.9 (target − |μ|)``: then ``absco`` of the chain is mapped into
    ``target · absco`` by ``m``, and the search needs no long drift along the
    block (``target`` = the scaling ``λ^k`` used for this product)."""
    vals, vecs = np.linalg.eig(m)
    top = np.max(np.abs(vals))
    out: list[np.ndarray] = []
    for k in np.argsort(-np.abs(vals), kind="stable"):
        if abs(vals[k]) < top * (1 - 1e-9):
            break
        v = _canonical_phase(vecs[:, k])
        for part in ((v.real,) if abs(vals[k].imag) <= 1e-12 * max(top, 1e-300) else (v.real, v.imag)):
            if np.max(np.abs(part)) > 1e-12 and not _in_span(out, part):
                out.append(part / np.max(np.abs(part)))
    if target is not None and target > top > 0:
        out += _jordan_chain(m, vals, top, target, out)
    return out


def _canonical_phase(v: np.ndarray) -> np.ndarray:
    """``v`` times the unit scalar making its first coordinate of (nearly) largest modulus
    real and positive: an eigenvector's sign (complex: phase) is not defined by LAPACK."""
    a = np.abs(v)
    if not a.size or a.max() == 0:
        return v
    k = int(np.argmax(a >= a.max() * (1 - 1e-6)))
    return v * (np.conj(v[k]) / a[k])


def canonical_start(groups: list[list[np.ndarray]]) -> list[np.ndarray]:
    """The start vectors in a canonical form (floats): the groups (one per product, in the
    given order) each with its vectors scaled so that their first coordinate of (nearly)
    largest modulus is positive and sorted by ∞-norm (largest first) and then by their
    coordinates, all rounded to ``2^-20``; vectors in the span of the ones before are dropped.
    So neither the signs nor the order LAPACK gives change the search."""
    def key(x):
        return (-round(float(np.max(np.abs(x))) * 2**20), tuple(np.round(x * 2**20).astype(int).tolist()))

    out: list[np.ndarray] = []
    for group in groups:
        signed = [np.asarray(_canonical_phase(np.asarray(x, dtype=float)), dtype=float) for x in group]
        for x in sorted(signed, key=key):
            if np.max(np.abs(x)) > 0 and not _in_span(out, x):
                out.append(x)
    return out


def _jordan_chain(m: np.ndarray, vals: np.ndarray, top: float, target: float,
                  have: list[np.ndarray]) -> list[np.ndarray]:
    real = [x.real for x in vals if abs(abs(x) - top) <= 1e-6 * top and abs(x.imag) <= 1e-6 * top]
    if not real:
        return []
    mu = top if sum(1 for x in real if x > 0) >= sum(1 for x in real if x < 0) else -top
    algebraic = sum(1 for x in vals if abs(x - mu) <= 1e-6 * top)
    A = m - mu * np.eye(m.shape[0])
    _, sv, vt = np.linalg.svd(A)
    geometric = int(np.sum(sv <= 1e-9 * max(np.linalg.norm(m), 1e-300)))
    if geometric == 0 or geometric >= algebraic:
        return []
    s = 0.9 * (target - top)
    out: list[np.ndarray] = []
    u = vt[-1] / np.max(np.abs(vt[-1]))
    scale = 1.0
    for _ in range(algebraic - geometric):
        nxt = np.linalg.lstsq(A, u, rcond=None)[0]
        if np.linalg.norm(A @ nxt - u) > 1e-6 * np.linalg.norm(u):
            break
        scale *= s
        u = nxt
        x = u * scale
        if np.max(np.abs(x)) > 1e-300 and not _in_span(have + out, x):
            out.append(x)
    return out


def _in_span(vectors: list[np.ndarray], x: np.ndarray, tol: float = 1e-9) -> bool:
    if not vectors:
        return False
    A = np.array(vectors).T
    return np.linalg.matrix_rank(np.column_stack([A, x]), tol=tol) == np.linalg.matrix_rank(A, tol=tol)


@dataclass
class FloatPolytope:
    """The float outcome of the search: vertices (rows), ``closed`` if nothing new was
    kept before the cap."""

    vertices: np.ndarray
    lam: float
    closed: bool
    steps: int
    lps: int = 0
    origin: list = field(default_factory=list)  # per vertex: ("start", s) | ("image", parent, i) | ("unit", k, scale)


class Gauge:
    """The gauge ``min Σ|c|, Vc = x`` of ``absco(V)``, with a cache of recent LP bases
    (floats).  ``at_most(x, bound)`` first tries the cached bases (one N × N solve
    each: a representation with ``Σ|c| ≤ bound`` proves the gauge small enough) and
    runs the LP only when none does; the LP's basis joins the cache."""

    CACHE = 48

    def __init__(self, vertices: list[np.ndarray]):
        self.vertices = vertices  # grows; cached bases stay valid
        self.cache: list[tuple[tuple[int, ...], np.ndarray]] = []
        self.lps = 0

    def matrix(self) -> np.ndarray:
        return np.array(self.vertices).T

    def cached(self, x: np.ndarray, bound: float) -> tuple[int, ...] | None:
        for k, (basis, inv) in enumerate(self.cache):
            if np.sum(np.abs(inv @ x)) <= bound:
                if k:
                    self.cache.insert(0, self.cache.pop(k))
                return basis
        return None

    def remember(self, basis: tuple[int, ...]) -> None:
        if any(b == basis for b, _ in self.cache):
            return
        M = self.matrix()[:, list(basis)]
        if np.linalg.cond(M) > 1e6:  # float error of Σ|V_S⁻¹x| stays far below INSIDE_TOL
            return
        self.cache.insert(0, (basis, np.linalg.inv(M)))
        del self.cache[self.CACHE:]

    def at_most(self, x: np.ndarray, bound: float) -> bool:
        """Whether the gauge at ``x`` is ``≤ bound`` (floats)."""
        if self.cached(x, bound) is not None:
            return True
        self.lps += 1
        value, c = lp_norm(self.matrix(), x, basic=True)
        n = x.shape[0]
        if c is not None:
            support = tuple(sorted(int(k) for k in np.argsort(-np.abs(c), kind="stable")[:n] if abs(c[k]) > 1e-13))
            if len(support) == n:
                self.remember(support)
        return value <= bound


def invariant_polytope(mats: tuple[np.ndarray, ...], start: list[np.ndarray], lam: float,
                       max_vertices: int = 300, small: float = 1e-3, should_stop=None,
                       rank_tol: float = 1e-10) -> FloatPolytope:
    """Guglielmi–Protasov: a symmetric polytope ``absco(V)`` with
    ``T absco(V) ⊆ λ absco(V)`` for every matrix ``T`` of ``mats``, in floats
    (module docstring).  ``should_stop()`` is asked before every LP: yes ends the search
    with a polytope that is not closed.  ``rank_tol``: singular values below it (relative to the
    largest coordinate) count as zero when the orbit is asked whether it spans — rounded start
    vectors leave a common invariant subspace by about their grid, which is not a direction the
    polytope has."""
    n = mats[0].shape[0]
    V: list[np.ndarray] = [np.asarray(v, dtype=float) for v in start]
    origin: list = [("start", s) for s in range(len(V))]
    gauge = Gauge(V)
    new = list(range(len(V)))  # indices of the vertices whose images are next
    steps = 0
    closed = False
    while len(V) <= max_vertices:
        if should_stop is not None and should_stop():
            break
        if not new:
            top = max([float(np.max(np.abs(v))) for v in V] + [1e-300])
            tol = max(1e-10, rank_tol * top)
            rank = np.linalg.matrix_rank(np.array(V).T, tol=tol) if V else 0
            if rank == n:
                closed = True
                break
            units = _completion(V, n, small, tol)  # unit vectors, scaled small, up to full rank
            if not units:
                break  # nothing completes the rank at this tolerance: not closed
            new = list(range(len(V), len(V) + len(units)))
            origin += [("unit", int(np.argmax(np.abs(e))), float(np.max(np.abs(e)))) for e in units]
            V.extend(units)
            continue
        steps += 1
        images = [(j, i, m @ V[j] / lam) for j in new for i, m in enumerate(mats)]
        new = []
        for j, i, y in images:
            if should_stop is not None and should_stop():
                new = []
                break
            if np.max(np.abs(y)) < 1e-300:
                continue
            if not gauge.at_most(y, 1 + INSIDE_TOL):
                V.append(y)
                origin.append(("image", j, i))
                new.append(len(V) - 1)
    return FloatPolytope(np.array(V), lam, closed, steps, gauge.lps, origin)


def _completion(V: list[np.ndarray], n: int, small: float, tol: float = 1e-9) -> list[np.ndarray]:
    scale = small * max([np.max(np.abs(v)) for v in V] + [1.0])
    scale = math.ldexp(1.0, math.floor(math.log2(scale)))  # a power of two: the exact replay uses the same
    out: list[np.ndarray] = []
    for k in range(n):
        e = np.zeros(n)
        e[k] = scale
        if not _in_span(V + out, e, max(tol, 1e-9)):
            out.append(e)
    return out


# -- 2b. the canonical orbit: what the float search found, recomputed exactly -----------------

def coarse_bits(margin: float, bits: int) -> int:
    """The grid ``2^-c`` of the start vectors and of ``λ``: 8 bits finer than the margin (at least 16
    bits, at most ``bits``), coarse enough that float noise far below it rarely reaches a rounding
    boundary (the chance is about noise × 2^c per number)."""
    c = int(math.ceil(-math.log2(margin))) + 8 if margin > 0 else 16
    return min(max(16, c), bits)


def _round_relative(v: np.ndarray, dc: int) -> list[fmpq]:
    """``v`` rounded to the grid ``2^(e-c)``, ``2^e`` the least power of two ``>= max|v|`` (a Jordan
    chain's vectors are scaled small on purpose: the grid follows their size)."""
    top = float(np.max(np.abs(v))) if v.size else 0.0
    if top == 0:
        return [fmpq(0)] * len(v)
    e = int(math.ceil(math.log2(top)))
    unit = fmpq(2) ** e
    return [fmpq(int(round(math.ldexp(float(x), -e) * dc)), dc) * unit for x in v]


def _normalised(y: list[fmpq], d: int) -> list[fmpq]:
    """``y`` divided by its first coordinate of largest modulus, each coordinate to the nearest multiple
    of ``1/d`` (exact)."""
    top = max(abs(x) for x in y)
    k = next(i for i, x in enumerate(y) if abs(x) == top)
    return [_nearest(x / y[k], d) for x in y]


def refined_eigenvector(P: fmpq_mat, x: np.ndarray, c: int, bits: int, steps: int = 3) -> list[fmpq] | None:
    """The start vector ``x`` recomputed exactly when it is (in floats) a real eigenvector of the exact
    product ``P``: ``μ`` from the float Rayleigh quotient rounded to ``2^-c`` relative, then ``steps``
    steps of exact inverse iteration ``v ← (P − μI)⁻¹ v`` from ``x`` rounded to ``2^-c`` relative, each
    normalised (:func:`_normalised`, grid ``2^-bits``).  Float noise reaches the result only through
    the two coarse roundings.  None when ``x`` is not such an eigenvector (a real or imaginary part of
    a complex one, a Jordan chain vector)."""
    Pf = float_matrix(P)
    n = P.nrows()
    y = Pf @ x
    mu = float(x @ y) / float(x @ x)
    if mu == 0 or not np.max(np.abs(y - mu * x)) <= 1e-7 * abs(mu) * np.max(np.abs(x)):
        return None
    e = int(math.ceil(math.log2(abs(mu))))
    dc = 2**c
    mu_q = fmpq(int(round(math.ldexp(mu, -e) * dc)), dc) * fmpq(2) ** e
    v = _normalised(_round_relative(x, dc), 2**bits)
    eye = fmpq_mat(n, n, [fmpq(int(i == j)) for i in range(n) for j in range(n)])
    for shift in (fmpq(0), fmpq(2) ** (e - c - 2)):  # μ may be an eigenvalue exactly: then a shifted one
        try:
            A = P - (mu_q + shift) * eye
            for _ in range(steps):
                s = A.solve(fmpq_mat(n, 1, v))
                v = _normalised([s[r, 0] for r in range(n)], 2**bits)
            return v
        except ZeroDivisionError:
            continue
    return None


def _nearest(x: fmpq, d: int) -> fmpq:
    """The multiple of ``1/d`` nearest to the rational ``x`` (halves up), exactly."""
    return fmpq(int((x * d + fmpq(1, 2)).floor()), d)


def canonical_orbit(float_mats: tuple[np.ndarray, ...], exact_mats: tuple[fmpq_mat, ...], start: list[np.ndarray],
                    lam: float, margin: float, bits: int, *, products: list[fmpq_mat] = (), max_vertices: int = 300,
                    small: float = 1e-3, should_stop=None) -> tuple[FloatPolytope, list[list[fmpq]], fmpq]:
    """The search of :func:`invariant_polytope`, with every number that reaches a certificate fixed
    by an exact rule: a start vector that is a real eigenvector of one of the exact ``products`` is
    recomputed exactly (:func:`refined_eigenvector`); ``λ`` and the other start vectors are rounded to the grid ``2^-c``
    (:func:`coarse_bits`) before the float search runs on them; the search only chooses *which*
    images are vertices (its ``origin``: a start vector, ``T_i / λ`` of an earlier vertex, or a unit
    vector scaled by a power of two); the vertices are then recomputed from those choices in exact
    arithmetic, each image rounded to the nearest multiple of ``2^-bits`` of the exact
    ``T_i v / λ`` (``exact_mats`` in the order of ``float_mats``), and put in canonical form
    (:func:`canonical_vertices`).  So the last bits of BLAS/LAPACK reach the output only if they
    move a number across a rounding boundary of the coarse grid or flip a keep/drop decision of
    the orbit (an LP value within the noise of ``1 + INSIDE_TOL``).  Returns the float polytope,
    the canonical vertices and the exact ``λ``."""
    c = coarse_bits(margin, bits)
    dc, d = 2**c, 2**bits
    lam_q = fmpq(int(round(lam * dc)), dc)
    start_q, grid = [], bits
    for v in start:
        v = np.asarray(v, dtype=float)
        refined = next((r for P in products if (r := refined_eigenvector(P, v, c, bits)) is not None), None)
        if refined is None:
            refined, grid = _round_relative(v, dc), c
        start_q.append(refined)
    start_q = [v for v in start_q if any(x != 0 for x in v)]
    fp = invariant_polytope(float_mats, [np.array([float(x) for x in v]) for v in start_q], float(lam_q),
                            max_vertices, small, should_stop, rank_tol=16.0 * 2.0**-grid)
    N = exact_mats[0].nrows()
    scaled = [m / lam_q for m in exact_mats]
    exact: list[list[fmpq]] = []
    for o in fp.origin:
        if o[0] == "start":
            exact.append(start_q[o[1]])
        elif o[0] == "unit":
            scale = fmpq(2) ** int(math.floor(math.log2(o[2]))) if o[2] > 0 else fmpq(0)
            exact.append([scale if r == o[1] else fmpq(0) for r in range(N)])
        else:
            y = scaled[o[2]] * fmpq_mat(N, 1, exact[o[1]])
            exact.append([_nearest(y[r, 0], d) for r in range(N)])
    return fp, canonical_vertices(exact), lam_q


# -- 3. rounding and bases -----------------------------------------------------------

@dataclass
class CandidatePolytope:
    """A rational candidate: ``vertices[j]`` (length N each, ``fmpq``) and, for every
    ``(i, j)``, the :class:`Representation` of ``T_i v_j``.  ``values`` are the
    rational parameter values whose matrices built it (one value, or the ends of a
    target interval; ``[None]`` without parameter), ``lam`` the float scaling used,
    ``estimate`` the largest JSR estimate at those values.  Nothing here is proved."""

    values: list[fmpq | None]
    lam: float
    estimate: JsrEstimate
    vertices: list[list[fmpq]]
    bases: dict[tuple[int, int], Representation]
    closed: bool
    info: dict = field(default_factory=dict)


def round_vertices(V: np.ndarray, bits: int) -> list[list[fmpq]]:
    """Each coordinate to the nearest multiple of ``2^-bits``."""
    d = 2**bits
    return [[fmpq(int(round(x * d)), d) for x in row] for row in V]


def canonical_vertices(vertices: list[list[fmpq]]) -> list[list[fmpq]]:
    """The rounded vertices in canonical form (exact): each times the sign that makes its
    first nonzero coordinate positive (``absco(V) = absco(±V)``), zero vectors and
    duplicates removed, sorted by the rational tuples."""
    out = set()
    for v in vertices:
        first = next((x for x in v if x != 0), None)
        if first is not None:
            out.add(tuple(v) if first > 0 else tuple(-x for x in v))
    return [list(v) for v in sorted(out)]


def dyadic_above(x: float, bits: int = 40) -> fmpq:
    """The least multiple of ``2^-bits`` that is ``≥ x`` (a short exact bound)."""
    return fmpq(int(math.ceil(x * 2**bits)), 2**bits)


def lp_support(A: np.ndarray, x: np.ndarray) -> list[int]:
    """The support (increasing) of a basic optimal solution of ``min Σ|c|, Ac = x`` as
    HiGHS returns it (floats; empty if the LP fails)."""
    from scipy.optimize import linprog  # only here: scipy is imported by the commands that search polytopes
    n = A.shape[1]
    res = None
    for method in ("highs-ds", "highs-ipm"):
        res = linprog(np.ones(2 * n), A_eq=np.hstack([A, -A]), b_eq=x, bounds=(0, None), method=method)
        if res.status != 4:  # 4: numerical difficulties
            break
    if res.status != 0:
        return []
    c = res.x[:n] - res.x[n:]
    return [k for k in range(n) if abs(c[k]) > 1e-13]


def exact_sum(c: fmpq_mat) -> fmpq:
    return sum((abs(c[r, 0]) for r in range(c.nrows())), fmpq(0))


class ExactBases:
    """Bases of the rational vertices, every choice exact: the independence of an LP
    support and its completion (:meth:`complete`), and the acceptance of a recent basis
    (:meth:`recent_fit`).  Float inverses only skip bases far above the bound."""

    CACHE = 48
    MAX_CONDITION = 10**6  # exact ∞-condition number of a cached basis

    def __init__(self, vertices: list[list[fmpq]]):
        self.vertices = vertices
        self.n, self.N = len(vertices), len(vertices[0])
        self.V = vertex_floats(vertices)
        self.W = fmpq_mat(self.N, self.n, [vertices[j][r] for r in range(self.N) for j in range(self.n)])
        self.norms = [sum((x * x for x in v), fmpq(0)) for v in vertices]
        self.exact = BasisCache(vertices)
        self.recent: list[tuple[tuple[int, ...], np.ndarray]] = []
        self._completed: dict[tuple[int, ...], tuple[int, ...]] = {}
        self._Z = None

    def independent(self, support: list[int]) -> list[int]:
        """``support`` (in increasing order) without the vertices in the span of the ones
        kept before it (exact rank)."""
        chosen: list[int] = []
        for k in support:
            m = fmpq_mat(self.N, len(chosen) + 1, [self.vertices[c][r] for r in range(self.N) for c in chosen + [k]])
            if m.rank() == len(chosen) + 1:
                chosen.append(k)
        return chosen

    def complete(self, chosen: list[int]) -> tuple[int, ...]:
        """``chosen`` (independent) completed to ``N`` vertices, each time by the vertex
        farthest from the span so far (exact squared distance; ties: lowest index).

        Computed in integers: with the vertices scaled to integer vectors (one common
        denominator) the squared distance of ``v_k`` to the span of ``A = V_S`` is
        ``score_k / det G`` with ``G = AᵀA`` and ``score_k = det G·|v_k|² − p_kᵀ adj(G) p_k``,
        ``p_k = Aᵀv_k``; ``det G > 0`` is common to all ``k``, so the scores order the
        distances exactly (the same choice as projecting in rationals, far cheaper).
        Memoised per ``chosen``."""
        key = tuple(chosen)
        done = self._completed.get(key)
        if done is not None:
            return done
        chosen = list(chosen)
        Z, norms = self._integer_vertices()
        rows: list = []  # p-rows: v_c^T W for c in chosen, as lists of fmpz
        for c in chosen:
            rows.append(self._row(Z, c))
        while len(chosen) < self.N:
            if chosen:
                k = len(chosen)
                G = fmpz_mat(k, k, [rows[r][c] for r in range(k) for c in chosen])
                det = G.det()
                adj = _adjugate(G, det)
                P = fmpz_mat(k, self.n, [x for row in rows for x in row])
                Y = (adj * P).entries()
                Pe = P.entries()
                n = self.n
                score = [det * norms[j] - sum(Pe[r * n + j] * Y[r * n + j] for r in range(k)) for j in range(n)]
            else:
                score = list(norms)
            best = max(range(self.n), key=lambda j: (score[j], -j))
            if score[best] <= 0:
                raise ValueError("the vertices do not span R^N")
            chosen.append(best)
            rows.append(self._row(Z, best))
        out = self._completed[key] = tuple(sorted(chosen))
        return out

    def _integer_vertices(self):
        """The vertices times their common denominator (an ``N × n`` ``fmpz_mat``) and their
        squared norms (integers), computed once."""
        if self._Z is None:
            den = fmpz(1)
            for v in self.vertices:
                for x in v:
                    den = den * x.q // den.gcd(x.q)
            Z = fmpz_mat(self.N, self.n, [(self.vertices[j][r] * den).p for r in range(self.N) for j in range(self.n)])
            norms = [sum((((x * den).p) ** 2 for x in v), fmpz(0)) for v in self.vertices]
            self._Z = (Z, Z.transpose(), norms)
        return self._Z[0], self._Z[2]

    def _row(self, Z, c: int) -> list:
        """``v_c^T W`` (integers): the Gram row of vertex ``c`` against all vertices."""
        Zt = self._Z[1]
        row = fmpz_mat(1, self.N, [Zt[c, r] for r in range(self.N)]) * Z
        return row.entries()

    def recent_fit(self, x: fmpq_mat, xf: np.ndarray, bound: fmpq) -> tuple[int, ...] | None:
        """The first recent basis ``S`` with ``Σ|V_S⁻¹ x| ≤ bound`` exactly (moved to the
        front), else None."""
        skip = float(bound) * (1 + 1e-6)  # float error of the sum ≪ 1e-6 for condition ≤ 10^6
        for k, (basis, inv) in enumerate(self.recent):
            if np.sum(np.abs(inv @ xf)) > skip:
                continue
            if exact_sum(self.exact.inverse(basis) * x) <= bound:
                if k:
                    self.recent.insert(0, self.recent.pop(k))
                return basis
        return None

    def remember(self, basis: tuple[int, ...]) -> None:
        if any(b == basis for b, _ in self.recent):
            return
        inv = self.exact.inverse(basis)
        vs = [self.vertices[k] for k in basis]
        norm = max(sum((abs(x) for x in row), fmpq(0)) for row in zip(*vs))
        inv_norm = max(sum((abs(inv[r, c]) for c in range(self.N)), fmpq(0)) for r in range(self.N))
        if norm * inv_norm > self.MAX_CONDITION:
            return
        self.recent.insert(0, (basis, np.linalg.inv(self.V[:, list(basis)])))
        del self.recent[self.CACHE:]


def _adjugate(G: fmpz_mat, det: fmpz) -> fmpz_mat:
    """``det(G)·G⁻¹`` for an invertible integer matrix (exact, integer entries)."""
    k = G.nrows()
    inv = fmpq_mat(G).inv()
    return fmpz_mat(k, k, [(inv[r, c] * det).p for r in range(k) for c in range(k)])


def vertex_floats(vertices: list[list[fmpq]]) -> np.ndarray:
    """The ``N × n`` float matrix of the vertices (columns; correctly rounded)."""
    return np.array([[float(v[r]) for v in vertices] for r in range(len(vertices[0]))])


def choose_bases(vertices: list[list[fmpq]], controls: list[tuple[fmpq_mat, ...]], bound: fmpq,
                 bernstein: tuple[fmpq, fmpq] | None = None,
                 should_stop=None) -> dict[tuple[int, int], Representation] | None:
    """For every ``(i, j)`` and every matrix tuple of ``controls`` (exact: the matrices at
    one value, or their Bernstein coefficients on ``bernstein = (a, b)``): the first recent
    basis in which ``T_i v_j`` has ``Σ|c| ≤ bound`` (exactly), else the LP's support made
    independent and completed exactly (:class:`ExactBases`).  The LP sees the correctly
    rounded floats of the exact image, so the proposal does not depend on BLAS.  None when
    ``should_stop()`` says yes (asked per pair)."""
    eb = ExactBases(vertices)
    out = {}
    for i in range(len(controls[0])):
        for j in range(eb.n):
            if should_stop is not None and should_stop():
                return None
            bases = []
            for m in controls:
                x = m[i] * column(vertices[j])
                xf = np.array([float(x[r, 0]) for r in range(eb.N)])
                b = eb.recent_fit(x, xf, bound)
                if b is None:
                    b = eb.complete(eb.independent(lp_support(eb.V, xf)))
                    eb.remember(b)
                bases.append(b)
            if bernstein is None or len(set(bases)) == 1:  # one basis serves every w
                out[(i, j)] = Representation(None, (bases[0],))
            else:
                out[(i, j)] = Representation(bernstein, tuple(bases))
    return out


def as_rational(x) -> fmpq | None:
    if x is None or isinstance(x, fmpq):
        return x
    if hasattr(x, "denominator"):
        return fmpq(int(x.numerator), int(x.denominator))
    return fmpq(x)


def search_polytope(symbol: Laurent, l: int, value=None, *, interval=None, eta: float = 0.5,
                    lam: float | None = None, max_length: int = 10, max_vertices: int = 300,
                    bits: int | None = None, fam: MatrixFamily | None = None,
                    give_up_at: float | None = None, arity: int = 2, should_stop=None) -> CandidatePolytope:
    """A candidate polytope for ``ΔD^l S`` (heuristic), built at the rational ``value``
    or, with ``interval = (a, b)``, for the Bernstein coefficients of ``T_0, T_1`` on
    ``[a, b]`` together (for affine ``T(w)``: ``T(a)`` and ``T(b)``).  Every
    ``T_i(w)``, ``w ∈ [a, b]``, is a convex combination of those, so a polytope with
    ``B_{i,m} K ⊆ λK`` has ``T_i(w) K ⊆ λK`` on all of ``[a, b]``, and the Bernstein
    representations prove exactly that.

    ``λ = ρ̂ + eta·(1 − ρ̂)`` by default when ``ρ̂ < 1`` (else ``ρ̂(1 + 10^-3)``),
    ``ρ̂`` the largest JSR estimate of the coefficient pairs and at the midpoint:
    between the estimate and 1, so that the polytope, if it proves anything,
    proves contractivity with margin ``≈ (1 − eta)(1 − ρ̂)``.  ``bits`` (default
    from the margin) sets the rounding grid ``2^-bits``.  With ``give_up_at``
    (e.g. 1) no search is run when ``λ ≥ give_up_at``: an empty, not closed
    candidate.  ``should_stop()`` (a deadline) ends the float search early: a candidate
    that is not closed."""
    fam = fam or family(symbol, l, arity)
    bern = None
    if interval is not None and fam.degree > 0:
        a, b = as_rational(interval[0]), as_rational(interval[1])
        bern = (a, b)
        exact = fam.bernstein(a, b)
        controls = [tuple(float_matrix(exact[e][m]) for e in range(fam.count)) for m in range(fam.degree + 1)]
        probes = controls + [fam.floats(float((a + b) / 2))]
        built_at = [a, b]
    else:
        v = None if interval is None else (as_rational(interval[0]) + as_rational(interval[1])) / 2
        v = as_rational(value) if interval is None else v
        controls = probes = [fam.floats(0.0 if v is None else float(v))]
        built_at = [v]
    estimates = [estimate_jsr(m, max_length) for m in probes]
    est = max(estimates, key=lambda e: e.rho)
    if lam is None:
        lam = est.rho + eta * (1 - est.rho) if est.rho < 1 else est.rho * (1 + 1e-3)
    if give_up_at is not None and lam >= give_up_at:  # nothing to prove below it: do not search
        return CandidatePolytope(built_at, lam, est, [], {}, False, {"skipped": True, "vertices": 0})
    start = canonical_start([leading_vectors(word_product_float(mats, w), lam ** len(w))
                             for mats, e in zip(probes, estimates) for w in e.ties or (e.word,)])
    margins = [x for x in (1 - lam, lam - est.rho) if x > 0]
    if bits is None:
        bits = max(32, int(math.ceil(-math.log2(min(margins)))) + 24) if margins else 32
    if bern is not None:
        exact_controls = [tuple(exact[e][m] for e in range(fam.count)) for m in range(fam.degree + 1)]
        exact_probes = exact_controls + [fam.at((a + b) / 2)]
    else:
        exact_controls = exact_probes = [fam.at(fmpq(0) if v is None else v)]
    products = [word_product_at(mats, w) for mats, e in zip(exact_probes, estimates) for w in e.ties or (e.word,)]
    fp, verts, lam_q = canonical_orbit(tuple(m for ms in controls for m in ms),
                                       tuple(m for ms in exact_controls for m in ms), start, lam,
                                       min(margins) if margins else 2.0**-8, bits, products=products,
                                       max_vertices=max_vertices, should_stop=should_stop)
    lam = float(lam_q)
    if not fp.closed and should_stop is not None and should_stop():  # stopped: no bases, it proves nothing
        return CandidatePolytope(built_at, lam, est, [], {}, False, {"stopped": True, "vertices": len(fp.vertices)})
    bases = choose_bases(verts, exact_controls, dyadic_above(lam * (1 + INSIDE_TOL)), bern, should_stop) \
        if verts else {}
    if bases is None:  # stopped: it proves nothing
        return CandidatePolytope(built_at, lam, est, [], {}, False, {"stopped": True, "vertices": len(verts)})
    return CandidatePolytope(built_at, lam, est, verts, bases, fp.closed,
                             {"steps": fp.steps, "bits": bits, "vertices": len(verts), "lps": fp.lps})
