"""Refuted sets in the plane, exactly: ``{p : f(p) ≤ 0}`` for a product ``P`` of the matrices.

For ``P = T_{ε_1} ⋯ T_{ε_k}`` of the matrices of ``ΔD^l S`` (n × n, entries in Q[p1, p2]),
``JSR ≥ ρ(P)^{1/k}`` (JSR.md §2), so ``ρ(P(p)) ≥ 1`` refutes DGL's route to C^l at p.  Three
polynomial tests, each a sufficient condition for ``ρ(P) ≥ 1`` (JSR.md §8):

* ``eigenvalue >= 1``:  ``f = det(I − P) = χ_P(1) ≤ 0``: χ_P is monic, so it has a real root ≥ 1;
* ``eigenvalue <= -1``: ``f = det(I + P) = (−1)^n χ_P(−1) ≤ 0``: a real root ≤ −1;
* ``|det| >= 1``:       ``f = 1 − det P ≤ 0`` or ``f = 1 + det P ≤ 0``: ``ρ(P)^n ≥ |det P| ≥ 1``
  (for n = 2 the three tests together are the Schur–Cohn–Jury conditions: complete);
* ``pair product >= 1`` (a complex pair, any n): ``f = det(I − Λ²P) = Π_{i<j} (1 − λ_iλ_j) ≤ 0``.
  ``Λ²P`` (the second compound, eigenvalues ``λ_iλ_j``) is a real matrix with monic characteristic
  polynomial, so ``f = χ_{Λ²P}(1) ≤ 0`` gives it a real eigenvalue ``λ_iλ_j ≥ 1``, and
  ``ρ(P)² ≥ |λ_iλ_j| ≥ 1``.  Where a complex pair ``λ, λ̄`` leaves the unit disc first, its factor
  ``1 − |λ|²`` is the only one to change sign (the others are ``|1 − λμ|² > 0`` or products of numbers of
  modulus < 1), so ``{f ≤ 0}`` is the refuted side of that boundary: the Schur–Cohn condition of the pair.
  ``Res(χ, z^n χ(1/z)) = (−1)^n χ(1) χ(−1) f²`` (JSR.md §8; :mod:`prover.methods.jsr.products`), so f is
  the critical polynomial of the one-parameter engine.  Computed from ``χ_P`` (Faddeev–LeVerrier over
  Q[p1, p2]) by Newton's identities (:func:`pair_polynomial`); its degree is ``n(n − 1)`` times that of
  P, so it is tried for short products only (:data:`MAX_PAIR_DEGREE`).

A box is refuted when every tensor Bernstein coefficient of ``f`` on it is ≤ 0
(:mod:`prover.algebra.bernstein2`).  Determinants are exact (Laplace expansion with memoised
minors over ``fmpq_mpoly``).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

from prover.methods.plane.family import PlaneFamily

__all__ = ["MAX_PAIR_DEGREE", "TESTS", "Condition", "characteristic_polynomial", "condition_polynomial",
           "determinant", "pair_degree", "pair_polynomial", "word_matrix"]

TESTS = ("eigenvalue >= 1", "eigenvalue <= -1", "det >= 1", "det <= -1", "pair product >= 1")

MAX_PAIR_DEGREE = 120
"""``pair product >= 1`` is tried only when ``n(n − 1)`` times the total degree of P is at most this
(six-point family C¹, 8 × 8 affine matrices: words of length ≤ 2)."""


@dataclass(frozen=True)
class Condition:
    """``f ≤ 0`` refutes: ``word``, ``test`` (one of :data:`TESTS`), ``f`` (fmpq_mpoly)."""

    word: str
    test: str
    f: object


def _matmul(x, y):
    n = len(x)
    ctx = x[0][0].context()
    return [[sum((x[i][k] * y[k][j] for k in range(n)), ctx.from_dict({})) for j in range(n)] for i in range(n)]


def word_matrix(fam: PlaneFamily, word: str):
    """``P(word) = T_{ε_1} ⋯ T_{ε_k}`` over Q[p1, p2]."""
    mats = fam.matrices()
    out = mats[int(word[0])]
    for c in word[1:]:
        out = _matmul(out, mats[int(c)])
    return out


def determinant(m):
    """``det m`` by Laplace expansion along the first rows, minors memoised by their column sets."""
    n = len(m)
    ctx = m[0][0].context()

    @lru_cache(maxsize=None)
    def minor(row: int, cols: tuple[int, ...]):
        if row == n:
            return ctx.from_dict({(0, 0): 1})
        total, sign = ctx.from_dict({}), 1
        for k, c in enumerate(cols):
            e = m[row][c]
            if not e.is_zero():
                sub = minor(row + 1, cols[:k] + cols[k + 1:])
                total = total + e * sub if sign > 0 else total - e * sub
            sign = -sign
        return total
    return minor(0, tuple(range(n)))


def characteristic_polynomial(m) -> list:
    """``[c_0, …, c_n]`` with ``det(zI − m) = Σ c_k z^k`` over Q[p1, p2] (Faddeev–LeVerrier:
    ``M_k = m M_{k−1} + c_{n−k+1} I``, ``c_{n−k} = −tr(m M_k)/k``; divisions by integers only)."""
    n, ctx = len(m), m[0][0].context()
    zero, one = ctx.from_dict({}), ctx.from_dict({(0, 0): 1})
    c = [zero] * n + [one]
    cur = [[one if i == j else zero for j in range(n)] for i in range(n)]
    for k in range(1, n + 1):
        prod = [[sum((m[i][t] * cur[t][j] for t in range(n) if not m[i][t].is_zero()), zero) for j in range(n)]
                for i in range(n)]
        c[n - k] = -sum((prod[i][i] for i in range(n)), zero) / k
        cur = [[prod[i][j] + c[n - k] if i == j else prod[i][j] for j in range(n)] for i in range(n)]
    return c


def pair_polynomial(chi: list):
    """``Π_{i<j} (1 − λ_iλ_j) = det(I − Λ²P)`` from ``χ = Σ chi[k] z^k`` (monic, degree n) over
    Q[p1, p2]: power sums ``p_m`` of the λ_i by Newton's identities, those of the products
    ``(p_m² − p_{2m})/2``, their elementary symmetric functions ``E_k`` by Newton again, and
    ``Σ_k (−1)^k E_k`` (the one-parameter :func:`prover.methods.jsr.products.pair_polynomial_of_charpoly`)."""
    n = len(chi) - 1
    ctx = chi[0].context()
    zero, one = ctx.from_dict({}), ctx.from_dict({(0, 0): 1})
    if n < 2:
        return one
    e = [chi[n - k] if k % 2 == 0 else -chi[n - k] for k in range(n + 1)]
    pairs = n * (n - 1) // 2
    p = [zero]
    for m in range(1, 2 * pairs + 1):
        s = zero
        for i in range(1, min(m - 1, n) + 1):
            s = s + e[i] * p[m - i] if i % 2 else s - e[i] * p[m - i]
        if m <= n:
            s = s + m * e[m] if m % 2 else s - m * e[m]
        p.append(s)
    q = [zero] + [(p[m] * p[m] - p[2 * m]) / 2 for m in range(1, pairs + 1)]
    big = [one]
    for k in range(1, pairs + 1):
        s = zero
        for i in range(1, k + 1):
            s = s + big[k - i] * q[i] if i % 2 else s - big[k - i] * q[i]
        big.append(s / k)
    return sum((big[k] if k % 2 == 0 else -big[k] for k in range(pairs + 1)), zero)


def pair_degree(fam: PlaneFamily, word: str) -> int:
    """``n(n − 1)`` times the total degree of the product of ``word`` (a bound of the degree of f)."""
    top = max(sum(mono) for c in fam.g if not c.is_zero() for mono in c.to_dict())
    return fam.size * (fam.size - 1) * top * len(word)


def condition_polynomial(fam: PlaneFamily, word: str, test: str):
    """The ``f`` of ``test`` for the product of ``word`` (module docstring)."""
    p = word_matrix(fam, word)
    n, ctx = len(p), p[0][0].context()
    one = ctx.from_dict({(0, 0): 1})
    if test == "pair product >= 1":
        return pair_polynomial(characteristic_polynomial(p))
    if test in ("eigenvalue >= 1", "eigenvalue <= -1"):
        s = -1 if test == "eigenvalue >= 1" else 1
        return determinant([[(one if i == j else ctx.from_dict({})) + s * p[i][j] for j in range(n)]
                            for i in range(n)])
    d = determinant(p)
    if test == "det >= 1":
        return one - d
    if test == "det <= -1":
        return one + d
    raise ValueError(f"unknown test {test!r}")
