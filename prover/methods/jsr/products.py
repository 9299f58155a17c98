"""Refutation by products: the exact set ``{w : ρ(P(w)) ≥ 1}``.

For every product ``P = T_{ε_1} ⋯ T_{ε_k}`` of the matrices of ``T = ΔD^l S``
(two for a binary scheme, m for arity m: words over ``"01"``, resp. ``"01…(m−1)"``),
``JSR(T_0, T_1) ≥ ρ(P)^{1/k}`` (JSR.md §2), so ``ρ(P) ≥ 1`` means that ``T``
is not contractive and ``D^l S`` does not converge uniformly: DGL's route to
``C^l`` is refuted there (Daubechies–Lagarias 1992; for the 4-point scheme
Hechler, Mößner, Reif, Linear Algebra Appl. 430 (2009)).  Cyclic rotations
and powers of a word have the same ``ρ(P)^{1/k}``, so only Lyndon words are
enumerated (Duval's algorithm).

**Decision (exact).**  Let ``χ(λ; w) = det(λI − P(w))`` (monic, degree n) with
eigenvalues ``λ_1 … λ_n``.  An eigenvalue can reach the unit circle only where

* ``χ(1) = 0`` or ``χ(−1) = 0`` (a real eigenvalue ±1), or
* ``R(w) = det(I − Λ²P(w)) = Π_{i<j} (1 − λ_i λ_j) = 0`` (a pair with product 1;
  a non-real ``λ`` on the circle pairs with its conjugate).

``Res_λ(χ, λⁿχ(1/λ)) = Π_{i,j}(1 − λ_iλ_j) = (−1)ⁿ χ(1) χ(−1) R²`` (checked in
``tests/test_jsr_products.py``), so these are the critical polynomials of
:func:`prover.methods.dgl.spectral.critical_polynomials` with the square removed; ``R`` is
computed exactly from ``χ`` by Newton's identities (power sums of the λ_i, then of the
products λ_iλ_j; :func:`pair_polynomial_of_charpoly`) — far cheaper than a symbolic
resultant, and than the ``n(n−1)D + 1`` determinants of ``I − Λ²P`` at integers of
:func:`pair_polynomial` (kept as the definition it is tested against).

At every real root of a critical polynomial ``ρ(P) ≥ 1`` (an eigenvalue ±1, or
a pair with ``|λ_i λ_j| = 1``): every breakpoint is refuted, so the refuted
pieces have exact closed ends.  On an open cell between breakpoints no
eigenvalue meets the circle, so by continuity ``ρ < 1`` holds on the whole
cell or nowhere on it: an exact Schur–Cohn test of ``χ`` at one rational
sample decides the cell.  A critical polynomial vanishing identically gives
no cut (then ``ρ ≥ 1`` everywhere and every cell is refuted by its sample).
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

from flint import fmpq, fmpq_mat, fmpq_poly

from prover.exact.algebraic import RealAlgebraic, rational_between, real_roots
from prover.algebra.derive import charpoly, derived_symbol
from prover.algebra.work import refuse_product, refuse_word
from prover.exact.lineset import LineSet, Piece
from prover.exact.serial import algebraic_json, poly_json
from prover.algebra.scheme import ZERO, Laurent
from prover.methods.dgl.spectral import all_roots_in_unit_disk

from prover.methods.jsr.matrices import (MatrixFamily, PolyMatrix, alphabet, check_word, scheme_matrices, word_product,
                                        word_product_at)


# -- words ----------------------------------------------------------------------

def lyndon_words(max_length: int, alphabet: str = "01") -> list[str]:
    """Lyndon words of length ``1..max_length``, by length, then lexicographically
    (Duval's algorithm, J. Algorithms 4 (1983))."""
    out: list[str] = []
    k = len(alphabet)
    w = [-1]
    while w:
        w[-1] += 1
        if len(w) <= max_length:
            out.append("".join(alphabet[i] for i in w))
        m = len(w)
        while len(w) < max_length:
            w.append(w[len(w) - m])
        while w and w[-1] == k - 1:
            w.pop()
    return sorted(out, key=lambda s: (len(s), s))


# -- exact linear algebra at a value -----------------------------------------------

def second_compound(m: fmpq_mat) -> fmpq_mat:
    """``Λ²m``: the 2×2 minors ``m[{i,j},{k,l}]`` (i<j, k<l, lexicographic)."""
    n = m.nrows()
    pairs = list(combinations(range(n), 2))
    vals = [[m[i, k] for k in range(n)] for i in range(n)]
    entries = [vals[i][k] * vals[j][l] - vals[i][l] * vals[j][k] for i, j in pairs for k, l in pairs]
    return fmpq_mat(len(pairs), len(pairs), entries)


def pair_determinant(m: fmpq_mat) -> fmpq:
    """``det(I − Λ²m) = Π_{i<j} (1 − λ_iλ_j)`` (1 for n = 1)."""
    if m.nrows() < 2:
        return fmpq(1)
    c = second_compound(m)
    k = c.nrows()
    return (fmpq_mat(k, k, [1 if i == j else 0 for i in range(k) for j in range(k)]) - c).det()


def interpolation_points(count: int) -> list[fmpq]:
    """``0, 1, −1, 2, −2, …`` (``count`` distinct integers, small in absolute value)."""
    return [fmpq((k + 1) // 2 * (1 if k % 2 else -1)) for k in range(count)]


def interpolate(xs: list[fmpq], ys: list[fmpq]) -> fmpq_poly:
    """The polynomial of degree < len(xs) through the points (Newton, exact)."""
    c = list(ys)
    for j in range(1, len(xs)):
        for i in range(len(xs) - 1, j - 1, -1):
            c[i] = (c[i] - c[i - 1]) / (xs[i] - xs[i - j])
    p = fmpq_poly([c[-1]])
    for i in range(len(xs) - 2, -1, -1):
        p = p * fmpq_poly([-xs[i], 1]) + c[i]
    return p


def matrix_degree(m: PolyMatrix) -> int:
    return max([e.degree() for row in m for e in row] + [0])


def pair_polynomial(fam: MatrixFamily, word: str, degree: int) -> fmpq_poly:
    """``R(w) = det(I − Λ²P(w))`` for ``P`` of entry degree ≤ ``degree``, by evaluation
    at ``n(n−1)·degree + 1`` integers and interpolation (exact)."""
    n = fam.size
    xs = interpolation_points(n * (n - 1) * degree + 1)
    ys = [pair_determinant(word_product_at(fam.at(x), word)) for x in xs]
    return interpolate(xs, ys)


def pair_polynomial_of_charpoly(chi: list[fmpq_poly]) -> fmpq_poly:
    """``R = Π_{i<j} (1 − λ_iλ_j)`` from the monic ``χ = Σ_k chi[k] λ^k`` alone (exact, in Q[w]).

    The power sums ``p_m = Σ_i λ_i^m`` (``m ≤ n(n−1)``) follow from the coefficients by
    Newton's identities; the products ``μ = λ_iλ_j`` (``i < j``) have power sums
    ``(p_m² − p_{2m})/2``; Newton's identities again give their elementary symmetric
    functions ``e_k(μ)``, and ``R = Σ_k (−1)^k e_k(μ)``.  The same polynomial as
    :func:`pair_polynomial` (``det(I − Λ²P)``), with polynomial products of Q[w] instead of
    ``n(n−1)D + 1`` determinants of order ``n(n−1)/2``."""
    n = len(chi) - 1
    if n < 2:
        return fmpq_poly([1])
    e = [(-1) ** k * chi[n - k] for k in range(n + 1)]  # e_k(λ)
    M = n * (n - 1) // 2
    p: list[fmpq_poly] = [ZERO]
    for m in range(1, 2 * M + 1):
        s = ZERO
        for i in range(1, min(m - 1, n) + 1):
            s += (-1) ** (i - 1) * e[i] * p[m - i]
        if m <= n:
            s += (-1) ** (m - 1) * m * e[m]
        p.append(s)
    q = [ZERO] + [(p[m] * p[m] - p[2 * m]) / 2 for m in range(1, M + 1)]
    E = [fmpq_poly([1])]
    for k in range(1, M + 1):
        s = ZERO
        for i in range(1, k + 1):
            s += (-1) ** (i - 1) * E[k - i] * q[i]
        E.append(s / k)
    return sum(((-1) ** k * E[k] for k in range(M + 1)), ZERO)


def critical_of(chi: list[fmpq_poly], fam: MatrixFamily, word: str, degree: int) -> list[fmpq_poly]:
    """``[χ(1), χ(−1), R]`` as polynomials in w (``R`` from ``χ``:
    :func:`pair_polynomial_of_charpoly`; ``fam``, ``word`` and ``degree`` name the product)."""
    at_one = sum(chi, ZERO)
    at_minus_one = sum(((-1) ** k * c for k, c in enumerate(chi)), ZERO)
    return [at_one, at_minus_one, pair_polynomial_of_charpoly(chi)]


# -- one word -------------------------------------------------------------------

@dataclass
class ProductCell:
    """An open cell between consecutive breakpoints: ``ρ(P) ≥ 1`` there iff ``refuted``
    (decided by Schur–Cohn of ``χ`` at ``sample``)."""

    sample: fmpq
    refuted: bool


@dataclass
class WordAnalysis:
    """The exact decision of ``ρ(P(word)) ≥ 1`` inside ``(lower, upper)``.

    ``breakpoints`` are the distinct real roots of the nonzero critical
    polynomials strictly inside the range (all refuted); ``cells`` has one
    entry per open cell between ``lower``, the breakpoints and ``upper``;
    ``refuted`` the maximal pieces of the refuted set, with closed ends at
    breakpoints and open ends at the range ends."""

    word: str
    charpoly: list[fmpq_poly]
    critical: list[fmpq_poly]
    breakpoints: list[RealAlgebraic]
    cells: list[ProductCell]
    refuted: list[Piece]
    lower: RealAlgebraic | None
    upper: RealAlgebraic | None

    def lineset(self) -> LineSet:
        return refuted_lineset(self.breakpoints, [c.refuted for c in self.cells], self.lower, self.upper)


def as_endpoint(x) -> RealAlgebraic | None:
    """``None``, a :class:`RealAlgebraic`, or a rational (int, Fraction, fmpq)."""
    if x is None or isinstance(x, RealAlgebraic):
        return x
    if not isinstance(x, fmpq):
        x = fmpq(x.numerator, x.denominator) if hasattr(x, "denominator") else fmpq(x)
    return RealAlgebraic.from_rational(x)


def between(points, lower, upper):
    return [p for p in points if (lower is None or lower < p) and (upper is None or p < upper)]


def dedupe(points: list[RealAlgebraic]) -> list[RealAlgebraic]:
    out: list[RealAlgebraic] = []
    for p in sorted(points):
        if not out or out[-1] != p:
            out.append(p)
    return out


def refuted_lineset(breakpoints, cell_flags, lower, upper) -> LineSet:
    """Refuted cells and every breakpoint, inside the open ``(lower, upper)``."""
    points = ([lower] if lower is not None else []) + list(breakpoints) + ([upper] if upper is not None else [])
    cells = ([False] if lower is not None else []) + list(cell_flags) + ([False] if upper is not None else [])
    at = ([False] if lower is not None else []) + [True] * len(breakpoints) + ([False] if upper is not None else [])
    return LineSet(points, cells, at).normalised()


def analyse_word(mats: tuple[PolyMatrix, ...], word: str, lower=None, upper=None,
                 fam: MatrixFamily | None = None) -> WordAnalysis:
    """Decide ``{w ∈ (lower, upper) : ρ(P(word)(w)) ≥ 1}`` exactly (module docstring)."""
    check_word(word, len(mats))
    lower, upper = as_endpoint(lower), as_endpoint(upper)
    fam = fam or MatrixFamily.of(mats)
    refuse_word(mats, word)
    P = word_product(mats, word)
    refuse_product(P, word)
    chi = charpoly(P)
    crit = critical_of(chi, fam, word, matrix_degree(P))
    points = []
    for p in crit:
        if p.degree() > 0:
            points.extend(real_roots(p))
    breakpoints = dedupe(between(points, lower, upper))
    ends = [lower] + breakpoints + [upper]
    cells = []
    for a, b in zip(ends, ends[1:]):
        s = rational_between(a, b)
        cells.append(ProductCell(s, not all_roots_in_unit_disk(fmpq_poly([c(s) for c in chi]))))
    ls = refuted_lineset(breakpoints, [c.refuted for c in cells], lower, upper)
    return WordAnalysis(word, chi, crit, breakpoints, cells, ls.pieces(), lower, upper)


# -- all words up to a length ------------------------------------------------------

@dataclass
class Refutation:
    """Every Lyndon word up to ``max_length`` decided, and their union.

    ``pieces`` tile the union of the words' refuted sets; each is attributed to
    the first word (shortest, then lexicographic) refuting it, as
    ``(piece, word)`` sorted along the line."""

    max_length: int
    lower: RealAlgebraic | None
    upper: RealAlgebraic | None
    words: list[WordAnalysis]
    pieces: list[tuple[Piece, str]]
    lineset: LineSet


def refute_by_products(symbol: Laurent, l: int, max_length: int = 6, lower=None, upper=None,
                       words: list[str] | None = None, arity: int = 2) -> Refutation:
    """Where products of the matrices of ``ΔD^l S`` of length ≤ ``max_length``
    (Lyndon words, or the given ``words``) have ``ρ ≥ 1``, inside ``(lower, upper)``."""
    return refute_with_matrices(scheme_matrices(symbol, l, arity), max_length, lower, upper, words)


def refute_with_matrices(mats: tuple[PolyMatrix, ...], max_length: int = 6, lower=None, upper=None,
                         words: list[str] | None = None) -> Refutation:
    lower, upper = as_endpoint(lower), as_endpoint(upper)
    fam = MatrixFamily.of(mats)
    words = lyndon_words(max_length, alphabet(len(mats))) if words is None else \
        sorted(words, key=lambda s: (len(s), s))
    analyses = [analyse_word(mats, w, lower, upper, fam) for w in words]
    total = LineSet.empty()
    attributed: list[tuple[Piece, str]] = []
    for wa in analyses:
        new = wa.lineset().minus(total)
        attributed.extend((p, wa.word) for p in new.pieces())
        total = total.union(wa.lineset())
    attributed.sort(key=lambda pw: _PieceKey(pw[0]))
    return Refutation(max_length, lower, upper, analyses, attributed, total)


class _PieceKey:
    """Order pieces along the line (they are disjoint)."""

    def __init__(self, p: Piece):
        self.p = p

    def __lt__(self, other: "_PieceKey") -> bool:
        a, b = self.p, other.p
        if a.lower is None or b.lower is None:
            return a.lower is None and b.lower is not None
        c = a.lower.compare(b.lower)
        return c < 0 or (c == 0 and a.lower_closed and not b.lower_closed)


# -- the necessary condition of the registry ------------------------------------------

@dataclass
class ProductEvidence:
    """One word's decision as certificate evidence (kind ``spectral-product``)."""

    analysis: WordAnalysis
    kind = "spectral-product"

    def json(self, problem=None, facts=None) -> dict:
        wa = self.analysis
        return {"kind": self.kind, "word": wa.word,
                "charpoly": [poly_json(c) for c in wa.charpoly],
                "critical": [poly_json(c) for c in wa.critical],
                "breakpoints": [algebraic_json(b) for b in wa.breakpoints],
                "cells": [{"sample": str(c.sample), "refuted": c.refuted} for c in wa.cells]}


def products_failing(problem, facts):
    """``ρ(P) ≥ 1`` for a product ``P`` of length ``2..problem.max_length`` of the
    matrices of ``ΔDˡS`` (length 1 is the spectral condition, DGL88 Corollary 3.3):
    the failing set and one evidence item per Lyndon word.  Only where ``ΔDˡS``
    exists identically, and only when the problem asks for products."""
    if not problem.max_length or problem.max_length < 2 or facts.conditions.status != "identically":
        return LineSet.empty(), []
    m = problem.scheme.arity
    if len(derived_symbol(problem.scheme.symbol, problem.smoothness, 1, m).coeffs) < 2:
        return LineSet.empty(), []  # 0 x 0 matrices: no product (chaikin at l = 2; the spectral condition decides)
    words = [w for w in lyndon_words(problem.max_length, alphabet(m)) if len(w) >= 2]
    ref = refute_by_products(problem.scheme.symbol, problem.smoothness, problem.max_length,
                             problem.lower, problem.upper, words, m)
    return ref.lineset, [ProductEvidence(wa) for wa in ref.words]
