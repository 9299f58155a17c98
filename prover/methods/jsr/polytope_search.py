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

Deterministic on a given platform: no randomness, fixed orders, HiGHS dual
simplex (numpy/BLAS and HiGHS builds may differ across platforms; the proofs
do not depend on them).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from flint import fmpq
from scipy.optimize import linprog

from prover.algebra.scheme import Laurent

from prover.methods.jsr.matrices import MatrixFamily, alphabet, family, float_matrix, word_product_float
from prover.methods.jsr.polytope import Representation
from prover.methods.jsr.products import lyndon_words

INSIDE_TOL = 1e-9
"""An image with LP value ≤ 1 + INSIDE_TOL counts as inside (the exact check has
margin 1 − λ ≫ this)."""


# -- 1. the JSR estimate ----------------------------------------------------------

@dataclass(frozen=True)
class JsrEstimate:
    """``rho = ρ(P(word))^{1/len(word)}``, the largest over the Lyndon words tried
    (floats); ``ties`` are the words (at most four, ``word`` first) within a
    relative 1e-9 of it."""

    rho: float
    word: str
    ties: tuple[str, ...] = ()


def spectral_radius(m: np.ndarray) -> float:
    return float(np.max(np.abs(np.linalg.eigvals(m)))) if m.size else 0.0


def estimate_jsr(mats: tuple[np.ndarray, ...], max_length: int = 10) -> JsrEstimate:
    """The best product ``ρ(P)^{1/k}`` over Lyndon words up to ``max_length`` over the
    ``m = len(mats)`` letters, shortened to the largest length ``k`` with ``m^k <= 2^max_length``
    (the binary budget) (floats; the first, i.e. shortest, word wins ties within a relative
    1e-12)."""
    m = len(mats)
    length = max(k for k in range(1, max_length + 1) if m**k <= 2**max_length)  # binary: max_length
    scored = [(spectral_radius(word_product_float(mats, w)) ** (1.0 / len(w)), w)
              for w in lyndon_words(length, alphabet(m))]
    best = scored[0]
    for r, w in scored:
        if r > best[0] * (1 + 1e-12):
            best = (r, w)
    ties = [best[1]] + [w for r, w in scored if w != best[1] and r >= best[0] * (1 - 1e-9)]
    return JsrEstimate(best[0], best[1], tuple(ties[:4]))


# -- 2. the Guglielmi–Protasov search ------------------------------------------------

def lp_norm(V: np.ndarray, x: np.ndarray, *, basic: bool = False):
    """``min Σ|c|`` subject to ``V c = x`` (columns of ``V`` are the vertices):
    the gauge of ``absco(V)`` at ``x`` (``inf`` if ``x`` is outside the span).
    Returns ``(value, c)``; ``basic`` asks for a vertex solution (dual simplex,
    interior point as a fallback when HiGHS reports a numerical failure).  The
    solution is re-solved on its support (least squares), so the value is
    accurate far below HiGHS's feasibility tolerance (the margins near an end
    of a proved range are ~1e-7 and smaller)."""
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
        v = vecs[:, k]
        for part in ((v.real,) if abs(vals[k].imag) <= 1e-12 * max(top, 1e-300) else (v.real, v.imag)):
            if np.max(np.abs(part)) > 1e-12 and not _in_span(out, part):
                out.append(part / np.max(np.abs(part)))
    if target is not None and target > top > 0:
        out += _jordan_chain(m, vals, top, target, out)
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


def _in_span(vectors: list[np.ndarray], x: np.ndarray) -> bool:
    if not vectors:
        return False
    A = np.array(vectors).T
    return np.linalg.matrix_rank(np.column_stack([A, x]), tol=1e-9) == np.linalg.matrix_rank(A, tol=1e-9)


@dataclass
class FloatPolytope:
    """The float outcome of the search: vertices (rows), ``closed`` if nothing new was
    kept before the cap."""

    vertices: np.ndarray
    lam: float
    closed: bool
    steps: int
    lps: int = 0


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
                       max_vertices: int = 300, small: float = 1e-3, should_stop=None) -> FloatPolytope:
    """Guglielmi–Protasov: a symmetric polytope ``absco(V)`` with
    ``T absco(V) ⊆ λ absco(V)`` for every matrix ``T`` of ``mats``, in floats
    (module docstring).  ``should_stop()`` is asked before every LP: yes ends the search
    with a polytope that is not closed."""
    n = mats[0].shape[0]
    V: list[np.ndarray] = [np.asarray(v, dtype=float) for v in start]
    gauge = Gauge(V)
    new = list(V)
    steps = 0
    closed = False
    while len(V) <= max_vertices:
        if should_stop is not None and should_stop():
            break
        if not new:
            rank = np.linalg.matrix_rank(np.array(V).T, tol=1e-10) if V else 0
            if rank == n:
                closed = True
                break
            new = _completion(V, n, small)  # unit vectors, scaled small, up to full rank
            V.extend(new)
            continue
        steps += 1
        images = [m @ x / lam for x in new for m in mats]
        new = []
        for y in images:
            if should_stop is not None and should_stop():
                new = []
                break
            if np.max(np.abs(y)) < 1e-300:
                continue
            if not gauge.at_most(y, 1 + INSIDE_TOL):
                V.append(y)
                new.append(y)
    return FloatPolytope(np.array(V), lam, closed, steps, gauge.lps)


def _completion(V: list[np.ndarray], n: int, small: float) -> list[np.ndarray]:
    scale = small * max([np.max(np.abs(v)) for v in V] + [1.0])
    out: list[np.ndarray] = []
    for k in range(n):
        e = np.zeros(n)
        e[k] = scale
        if not _in_span(V + out, e):
            out.append(e)
    return out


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


def lp_basis(A: np.ndarray, x: np.ndarray) -> list[int]:
    """The support of a basic optimal solution of ``min Σ|c|, Ac = x`` completed to
    ``N`` independent columns."""
    _, c = lp_norm(A, x, basic=True)
    n = A.shape[0]
    support = [] if c is None else [int(k) for k in np.argsort(-np.abs(c), kind="stable") if abs(c[k]) > 1e-13][:n]
    return sorted(_complete_basis(A, support))


def choose_bases(V: np.ndarray, controls: list[tuple[np.ndarray, np.ndarray]], bound: float = 1.0,
                 bernstein: tuple[fmpq, fmpq] | None = None,
                 should_stop=None) -> dict[tuple[int, int], Representation] | None:
    """For every ``(i, j)`` and every matrix pair of ``controls`` (one value, or the
    Bernstein coefficients on ``bernstein = (a, b)``): a basis in which
    ``T_i v_j`` has ``Σ|c| ≤ bound`` if a cached one does (see :class:`Gauge`),
    else the LP basis (floats).  None when ``should_stop()`` says yes (asked per pair)."""
    A = V.T
    gauge = Gauge([v for v in V])
    out = {}
    for i in range(len(controls[0])):
        for j in range(V.shape[0]):
            if should_stop is not None and should_stop():
                return None
            bases = []
            for m in controls:
                x = m[i] @ V[j]
                b = gauge.cached(x, bound)
                if b is None:
                    b = tuple(lp_basis(A, x))
                    gauge.remember(b)
                bases.append(b)
            if bernstein is None or len(set(bases)) == 1:  # one basis serves every w
                out[(i, j)] = Representation(None, (bases[0],))
            else:
                out[(i, j)] = Representation(bernstein, tuple(bases))
    return out


def _complete_basis(A: np.ndarray, support: list[int]) -> list[int]:
    """``support`` made independent, then completed greedily (largest smallest
    singular value) to ``N`` columns."""
    n, count = A.shape
    chosen: list[int] = []
    for k in support:
        if np.linalg.matrix_rank(A[:, chosen + [k]], tol=1e-10) == len(chosen) + 1:
            chosen.append(k)
    while len(chosen) < n:
        best, best_s = None, -1.0
        for k in range(count):
            if k in chosen:
                continue
            s = np.linalg.svd(A[:, chosen + [k]], compute_uv=False)[-1]
            if s > best_s * (1 + 1e-12):
                best, best_s = k, s
        if best is None or best_s < 1e-12:
            raise ValueError("the vertices do not span R^N")
        chosen.append(best)
    return chosen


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
    start: list[np.ndarray] = []
    for mats, e in zip(probes, estimates):
        for w in e.ties or (e.word,):
            for x in leading_vectors(word_product_float(mats, w), lam ** len(w)):
                if not _in_span(start, x):
                    start.append(x)
    fp = invariant_polytope(tuple(m for ms in controls for m in ms), start, lam, max_vertices,
                            should_stop=should_stop)
    if not fp.closed and should_stop is not None and should_stop():  # stopped: no bases, it proves nothing
        return CandidatePolytope(built_at, lam, est, [], {}, False, {"stopped": True, "vertices": len(fp.vertices)})
    if bits is None:
        margins = [x for x in (1 - lam, lam - est.rho) if x > 0]
        bits = max(32, int(math.ceil(-math.log2(min(margins)))) + 24) if margins else 32
    verts = round_vertices(fp.vertices, bits)
    Vr = np.array([[float(x) for x in row] for row in verts])
    bases = choose_bases(Vr, controls, lam * (1 + INSIDE_TOL), bern, should_stop)
    if bases is None:  # stopped: it proves nothing
        return CandidatePolytope(built_at, lam, est, [], {}, False, {"stopped": True, "vertices": len(verts)})
    return CandidatePolytope(built_at, lam, est, verts, bases, fp.closed,
                             {"steps": fp.steps, "bits": bits, "vertices": len(verts), "lps": fp.lps})
