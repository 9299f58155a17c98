"""An exact joint spectral radius at one value when ``ρ(Π)^{1/p}`` is irrational (issue 18 items 1, 5).

For rational matrices ``T_0, …, T_{m−1}`` and a product ``Π = P(w)`` of length ``p`` with
``μ = ρ(Π)^{1/p}``: always ``μ ≤ JSR``; and if ``K = absco(V)`` spans ``R^N`` and
``T_i v_j ∈ μ K`` for every matrix ``i`` and vertex ``v_j``, then ``JSR ≤ μ``: the JSR is ``μ``
(Guglielmi–Protasov, Found. Comput. Math. 13 (2013); Guglielmi–Wirth–Zennaro 2005 for complex
leading eigenvalues; JSR.md §6).  Here ``μ`` is a real algebraic number, ``K_μ = Q(μ)`` its
field (:mod:`prover.exact.numberfield`), and ``V ⊂ K_μ^N``:

* **real leading eigenvalue** ``r = ±μ^p ∈ K_μ``: the start vector is the exact nullspace of
  ``Π − rI`` over ``K_μ`` (the cycle word is ``w``, or ``ww`` when ``r < 0``);
* **complex leading pair** ``λ, λ̄`` whose factor ``q`` of ``χ_Π`` over ``Q`` is quadratic:
  ``μ^{2p} = q(0)``; the start vector spans the rational plane ``ker q(Π)``, and the orbit closes
  when ``Π/μ^p`` has finite order ``n`` there (a rotation by a rational angle, up to a change of
  basis): the cycle word is ``w^n`` (``{I, [3 −3; 3 3]}``: ``μ = 3√2``, an octagon in ``Q(√2)^2``);
* the orbit ``T_i v / μ`` is closed as in :mod:`prover.methods.jsr.extremal`: an image is kept
  out of ``V`` when it is exactly in ``absco(V)`` (the float LP proposes a support ``S``; the
  system ``V_S c = x`` is solved over ``K_μ`` and ``Σ|c_k| ≤ 1`` decided by exact signs).

What is proved (and re-verified by :mod:`prover.check.jsr_family`): ``P(cycle) v_0 = μ^{|cycle|} v_0``
(so ``μ ≤ JSR``) and every containment (so ``JSR ≤ μ``).  Floats only choose the product
(:func:`prover.methods.jsr.polytope_search.estimate_jsr`) and propose supports.  When no
exact answer is found the result is a :class:`NoExact` with a reason the caller prints:
a defective or multiple leading eigenvalue (the 4-point scheme at ``ω = 1/16``), tied
leading eigenvalues, an orbit that does not close, or a complex factor of degree > 2.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from flint import fmpq, fmpq_mat, fmpq_poly, fmpz_poly

from prover.check.limits import MAX_JSR_WORK
from prover.exact.algebraic import RealAlgebraic, real_roots
from prover.exact.numberfield import Element, NumberField, pth_root
from prover.methods.jsr.extremal import kernel_vector
from prover.methods.jsr.matrices import word_product_at
from prover.methods.jsr.polytope_search import estimate_jsr, lp_support

__all__ = ["FieldPolytope", "NoExact", "Leading", "leading_of", "field_polytope", "field_work", "solve_in_field",
           "SMALL"]

SMALL = fmpq(1, 64)      # the scale of unit vectors added when the orbit does not span R^N
MAX_ORDER = 64           # the largest order n of Π/μ^p on a complex leading plane that is tried
REL = 1e-9               # float moduli closer than this (relatively) count as tied (search only)


@dataclass(frozen=True)
class NoExact:
    """Why no exact value was found (a sentence), and the product tried (or None)."""

    reason: str
    word: str | None = None


@dataclass(frozen=True)
class Leading:
    """The leading eigenvalue of ``Π = P(word)``: ``μ = ρ(Π)^{1/p}``; real ``r = sign·μ^p`` or a
    complex pair with quadratic factor ``q``; ``start`` rational (complex) or None (real)."""

    word: str
    mu: RealAlgebraic
    sign: int                 # +1 / -1: the real eigenvalue ±μ^p; 0: a complex pair
    factor: fmpq_poly         # the irreducible factor of χ_Π over Q holding the leading eigenvalue


@dataclass
class FieldPolytope:
    """``JSR = mu`` exactly: ``P(cycle) v_{start} = mu^{|cycle|} v_{start}`` and ``T_i v_j ∈ mu·absco(V)``
    with the coordinates on ``bases[(i, j)]`` (a list of independent vertex indices)."""

    mu: RealAlgebraic
    field: NumberField
    word: str                         # the product Π found by the search
    cycle: str                        # a power of word (w, ww or w^n) fixing vertex ``start`` up to mu^|cycle|
    start: int
    vertices: list[list[Element]]
    bases: dict[tuple[int, int], list[int]]


def field_work(fp: "FieldPolytope", count: int) -> int:
    """The checker's work count of ``fp`` (:func:`prover.check.jsr_family.work`, compared with
    ``MAX_JSR_WORK``): (pairs + vertices) x N^2 x (degree + 1)^2 x (1 + longest coefficient / 64)."""
    n, N, d = len(fp.vertices), len(fp.vertices[0]), fp.field.degree
    longest = max((len(str(fmpq(c))) for v in fp.vertices for x in v for c in x.poly.coeffs()), default=0)
    return (count * n + n) * N * N * (d + 1) ** 2 * (1 + longest // 64) + (len(fp.word) + len(fp.cycle)) * N**3 * count


def _matrix_float(m: fmpq_mat) -> np.ndarray:
    return np.array([[float(m[i, j]) for j in range(m.ncols())] for i in range(m.nrows())])


def leading_of(P: fmpq_mat, word: str) -> Leading | NoExact:
    """The leading eigenvalue of ``P`` as a :class:`Leading`, or why it cannot start a proof."""
    chi = P.charpoly()
    _, factors = chi.factor()
    best = []  # (modulus, root, factor, multiplicity)
    for g, e in factors:
        for z, _m in g.complex_roots():
            best.append((abs(complex(z)), complex(z), g, e))
    top = max(b[0] for b in best)
    if top == 0:
        return NoExact(f"P({word}) is nilpotent", word)
    lead = [b for b in best if b[0] >= top * (1 - REL)]
    g, e = lead[0][2], lead[0][3]
    if any(b[2] != g for b in lead):
        return NoExact(f"the leading eigenvalues of P({word}) are tied (several factors of its characteristic "
                       "polynomial reach the spectral radius)", word)
    p = len(word)
    real = [b for b in lead if b[1].imag == 0]
    if e > 1:
        z = lead[0][1]
        kind = "defective (a Jordan block)" if real and _nullity(P, g) < e * g.degree() else "multiple"
        return NoExact(f"the leading eigenvalue of P({word}) (modulus {top:.10g}) is {kind}: no extremal polytope "
                       "norm, the value may not be attained"
                       if kind.startswith("defective") else
                       f"the leading eigenvalue of P({word}) (≈ {z:.6g}) has multiplicity {e}", word)
    if len(lead) == 1 and real:
        r = lead[0][1].real
        roots = real_roots(g)
        root = min(roots, key=lambda x: abs(float(x) - r))
        sign = 1 if r > 0 else -1
        alpha = root if sign > 0 else _negate(root)
        return Leading(word, pth_root(alpha, p), sign, g)
    if len(lead) == 2 and not real and g.degree() == 2:
        q0 = g[0] / g[2]  # |λ|^2
        return Leading(word, pth_root(RealAlgebraic.from_rational(q0), 2 * p), 0, g)
    if len(lead) == 2 and not real:
        return NoExact(f"the leading eigenvalues of P({word}) are a complex pair whose factor over Q has degree "
                       f"{g.degree()} > 2 (not handled)", word)
    return NoExact(f"P({word}) has {len(lead)} eigenvalues of the largest modulus {top:.10g} (tied)", word)


def _nullity(P: fmpq_mat, g: fmpq_poly) -> int:
    """``dim ker g(P)`` (exact)."""
    N = P.nrows()
    acc = fmpq_mat(N, N)
    for c in reversed(g.coeffs()):
        acc = acc * P + fmpq_mat(N, N, [fmpq(c) if i == j else fmpq(0) for i in range(N) for j in range(N)])
    return N - acc.rank()


def _negate(x: RealAlgebraic) -> RealAlgebraic:
    """``−x`` with its minimal polynomial ``±h(−t)``."""
    cs = [int(c) * (-1) ** k for k, c in enumerate(x.minpoly.coeffs())]
    if cs[-1] < 0:
        cs = [-c for c in cs]
    return RealAlgebraic(fmpz_poly(cs), -x.hi, -x.lo)


# -- exact linear algebra over K ------------------------------------------------------------

def _multiplication(x: Element) -> list[list[fmpq]]:
    """The ``d × d`` rational matrix of ``y ↦ x y`` on the power basis ``1, θ, …, θ^{d−1}`` (columns: ``x θ^j``)."""
    K = x.field
    cols, y = [], x
    for j in range(K.degree):
        cols.append(y.coefficients())
        if j + 1 < K.degree:
            y = y * K.gen
    return [[cols[j][i] for j in range(K.degree)] for i in range(K.degree)]


def _rational_system(columns: list[list[Element]]) -> fmpq_mat:
    """``V_S`` (``N × k`` over ``K``) as the ``Nd × kd`` rational matrix of the map ``c ↦ Σ c_k columns[k]``."""
    K = columns[0][0].field
    d, N, k = K.degree, len(columns[0]), len(columns)
    blocks = [[_multiplication(columns[c][r]) for c in range(k)] for r in range(N)]
    return fmpq_mat(N * d, k * d, [blocks[r][c][i][j] for r in range(N) for i in range(d)
                                   for c in range(k) for j in range(d)])


def solve_in_field(columns: list[list[Element]], x: list[Element]) -> list[Element] | None:
    """The unique ``c`` with ``Σ_k c_k columns[k] = x`` over the field, or None when the columns are
    dependent or ``x`` is not in their span.  Exact: the system is the rational ``Nd × kd`` system of
    the power-basis coordinates (a ``K``-linear map is ``Q``-linear), solved with flint's ``fmpq_mat``."""
    K = x[0].field
    d = K.degree
    A = _rational_system(columns)
    b = fmpq_mat(len(x) * d, 1, [c for e in x for c in e.coefficients()])
    if A.rank() != A.ncols():
        return None
    At = A.transpose()
    sol = (At * A).solve(At * b)
    if A * sol != b:
        return None
    return [K(fmpq_poly([sol[k * d + j, 0] for j in range(d)])) for k in range(len(columns))]


def field_rank(vectors: list[list[Element]]) -> int:
    """The rank of the vectors over the field (exact elimination over ``K``)."""
    if not vectors:
        return 0
    N = len(vectors[0])
    rows = [list(v) for v in vectors]
    rank = 0
    for c in range(N):
        piv = next((r for r in range(rank, len(rows)) if not rows[r][c].is_zero()), None)
        if piv is None:
            continue
        rows[rank], rows[piv] = rows[piv], rows[rank]
        inv = rows[rank][c].inverse()
        rows[rank] = [v * inv for v in rows[rank]]
        for r in range(rank + 1, len(rows)):
            if not rows[r][c].is_zero():
                f = rows[r][c]
                rows[r] = [a - f * b for a, b in zip(rows[r], rows[rank])]
        rank += 1
    return rank


def spans(vectors: list[list[Element]]) -> bool:
    """Whether the vectors span ``K^N`` (exact): ``N`` of them chosen by a float pivoted QR are checked as a
    square rational system first, the elimination over ``K`` decides otherwise."""
    if not vectors:
        return False
    N = len(vectors[0])
    if len(vectors) < N:
        return False
    from scipy.linalg import qr  # scipy is loaded by the search anyway (the LPs)
    F = np.array([[float(x) for x in v] for v in vectors]).T
    _, _, piv = qr(F, pivoting=True, mode="economic")
    if _rational_system([vectors[k] for k in sorted(piv[:N])]).rank() == N * vectors[0][0].field.degree:
        return True
    return field_rank(vectors) == N


def _apply(K: NumberField, A: fmpq_mat, v: list[Element]) -> list[Element]:
    N = A.nrows()
    out = []
    for i in range(N):
        acc = K(0)
        for j in range(N):
            a = A[i, j]
            if a != 0 and not v[j].is_zero():
                acc = acc + v[j] * a
        out.append(acc)
    return out


def _normalised(v: list[Element]) -> list[Element]:
    """``v`` scaled so that its first coordinate of largest modulus is 1 (exact comparisons)."""
    best = None
    for x in v:
        if not x.is_zero() and (best is None or abs(x) > abs(best)):
            best = x
    inv = best.inverse()
    return [x * inv for x in v]


def _eigenvector(K: NumberField, P: fmpq_mat, r: Element) -> list[Element] | None:
    """A nonzero ``v ∈ K^N`` with ``P v = r v`` (the nullspace of ``P − rI`` over K, rank N − 1)."""
    N = P.nrows()
    rows = [[K(P[i, j]) - (r if i == j else 0) for j in range(N)] for i in range(N)]
    pivots, row = [], 0
    for c in range(N):
        piv = next((k for k in range(row, N) if not rows[k][c].is_zero()), None)
        if piv is None:
            continue
        rows[row], rows[piv] = rows[piv], rows[row]
        inv = rows[row][c].inverse()
        rows[row] = [x * inv for x in rows[row]]
        for k in range(N):
            if k != row and not rows[k][c].is_zero():
                f = rows[k][c]
                rows[k] = [a - f * b for a, b in zip(rows[k], rows[row])]
        pivots.append(c)
        row += 1
    free = [c for c in range(N) if c not in pivots]
    if len(free) != 1:
        return None
    v = [K(0)] * N
    v[free[0]] = K(1)
    for k, c in enumerate(pivots):
        v[c] = -rows[k][free[0]]
    return _normalised(v)


def _plane_vector(K: NumberField, P: fmpq_mat, g: fmpq_poly) -> list[Element]:
    """A rational vector of the plane ``ker g(P)`` (the first of its rref basis)."""
    N = P.nrows()
    acc = fmpq_mat(N, N)
    for c in reversed(g.coeffs()):
        acc = acc * P + fmpq_mat(N, N, [fmpq(c) if i == j else fmpq(0) for i in range(N) for j in range(N)])
    return _normalised([K(x) for x in kernel_vector(acc)])


class _Hull:
    """``absco(V)`` of a growing list of vertices in ``K^N``, with the exact membership test."""

    def __init__(self, K: NumberField, N: int):
        self.K, self.N = K, N
        self.vertices: list[list[Element]] = []
        self.columns: list[np.ndarray] = []

    def add(self, v: list[Element]) -> int:
        self.vertices.append(v)
        self.columns.append(np.array([float(x) for x in v]))
        return len(self.vertices) - 1

    def inside(self, x: list[Element], xf: np.ndarray) -> list[int] | None:
        if not self.vertices:
            return None
        support = lp_support(np.column_stack(self.columns), xf)
        if not support:
            return None
        chosen: list[int] = []
        for k in support:  # independent (float rank proposes; the exact solve decides)
            if np.linalg.matrix_rank(np.column_stack([self.columns[c] for c in chosen + [k]])) == len(chosen) + 1:
                chosen.append(k)
        c = solve_in_field([self.vertices[k] for k in chosen], x)
        if c is None:
            return None
        total = self.K(0)
        for ck in c:
            total = total + abs(ck)
        return chosen if total <= 1 else None


def field_polytope(mats: tuple[fmpq_mat, ...], *, max_length: int = 13, max_vertices: int = 200,
                   max_degree: int = 64, should_stop=None) -> FieldPolytope | NoExact:
    """The exact JSR of the rational ``mats`` (module docstring), or why not."""
    N = mats[0].nrows()
    floats = tuple(_matrix_float(m) for m in mats)
    est = estimate_jsr(floats, max_length)
    if est.rho == 0:
        return NoExact("every product up to the search length is nilpotent")
    found: list[Leading] = []
    reasons: list[NoExact] = []
    for word in est.ties or (est.word,):
        lead = leading_of(word_product_at(mats, word), word)
        (found if isinstance(lead, Leading) else reasons).append(lead)
    if not found:
        return reasons[0]
    mu = max((f.mu for f in found), key=lambda x: x)
    tied = [f for f in found if f.mu.compare(mu) == 0]
    if mu.degree > max_degree:
        return NoExact(f"the minimal polynomial of rho(P({tied[0].word}))^(1/{len(tied[0].word)}) has degree "
                       f"{mu.degree} > {max_degree}", tied[0].word)
    K = NumberField(mu)
    m = K.gen
    start: list[tuple[str, list[Element]]] = []
    for f in tied:
        P = word_product_at(mats, f.word)
        p = len(f.word)
        if f.sign != 0:
            v = _eigenvector(K, P, m ** p * f.sign)
            if v is None:
                return NoExact(f"the leading eigenvalue of P({f.word}) has no one-dimensional eigenspace", f.word)
            start.append((f.word if f.sign > 0 else f.word * 2, v))
        else:
            v = _plane_vector(K, P, f.factor)
            scale = (m ** p).inverse()
            x = v
            for n in range(1, MAX_ORDER + 1):
                x = [y * scale for y in _apply(K, P, x)]
                if all((a - b).is_zero() for a, b in zip(x, v)):
                    start.append((f.word * n, v))
                    break
            else:
                return NoExact(f"the leading eigenvalues of P({f.word}) are complex and P/rho(P) has no finite order "
                               f"<= {MAX_ORDER} on their plane: the orbit does not close (irrational rotation)", f.word)
    inv = m.inverse()
    hull = _Hull(K, N)
    queue, cycle, first = [], None, None
    for c, v in start:
        if hull.inside(v, np.array([float(x) for x in v])) is None:
            k = hull.add(v)
            queue.append(k)
            if first is None:
                cycle, first = c, k
    support: dict[tuple[int, int], list[int]] = {}
    while True:
        new = []
        for j in queue:
            for i, A in enumerate(mats):
                if should_stop is not None and should_stop():
                    return NoExact("stopped at the time limit", tied[0].word)
                x = [y * inv for y in _apply(K, A, hull.vertices[j])]
                if all(y.is_zero() for y in x):
                    support[(i, j)] = []
                    continue
                xf = np.array([float(y) for y in x])
                s = hull.inside(x, xf)
                if s is None:
                    if len(hull.vertices) >= max_vertices:
                        why = (f"the polytope of P({tied[0].word})'s leading eigenvector did not close within "
                               f"{max_vertices} vertices")
                        defective = [r for r in reasons if "defective" in r.reason]
                        if defective:  # a tied product with a defective leading eigenvalue (4-point at 1/16)
                            return NoExact(f"{defective[0].reason} ({why})", defective[0].word)
                        return NoExact(f"{why} (the product may not be dominant)", tied[0].word)
                    k = hull.add(x)
                    new.append(k)
                    s = [k]
                support[(i, j)] = s
        queue = new
        if not queue:
            if spans(hull.vertices):
                break
            rank = field_rank(hull.vertices)
            for r in range(N):  # the missing directions, small
                e = [K(SMALL) if k == r else K(0) for k in range(N)]
                if field_rank(hull.vertices + [e]) > rank:
                    queue.append(hull.add(e))
                    rank += 1
    fp = FieldPolytope(mu, K, tied[0].word, cycle, first, hull.vertices, dict(sorted(support.items())))
    if field_work(fp, len(mats)) > MAX_JSR_WORK:
        return NoExact(f"the polytope over Q(mu) ({len(fp.vertices)} vertices, degree {K.degree}) is beyond the "
                       f"checker's MAX_JSR_WORK = {MAX_JSR_WORK}", fp.word)
    return fp
