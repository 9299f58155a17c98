"""Refuted sets in the plane, exactly: ``{p : f(p) ≤ 0}`` for a product ``P`` of the matrices.

For ``P = T_{ε_1} ⋯ T_{ε_k}`` of the matrices of ``ΔD^l S`` (n × n, entries in Q[p1, p2]),
``JSR ≥ ρ(P)^{1/k}`` (JSR.md §2), so ``ρ(P(p)) ≥ 1`` refutes DGL's route to C^l at p.  Three
polynomial tests, each a sufficient condition for ``ρ(P) ≥ 1`` (JSR.md §8):

* ``eigenvalue >= 1``:  ``f = det(I − P) = χ_P(1) ≤ 0``: χ_P is monic, so it has a real root ≥ 1;
* ``eigenvalue <= -1``: ``f = det(I + P) = (−1)^n χ_P(−1) ≤ 0``: a real root ≤ −1;
* ``|det| >= 1``:       ``f = 1 − det P ≤ 0`` or ``f = 1 + det P ≤ 0``: ``ρ(P)^n ≥ |det P| ≥ 1``
  (for n = 2 the three tests together are the Schur–Cohn–Jury conditions: complete).

A box is refuted when every tensor Bernstein coefficient of ``f`` on it is ≤ 0
(:mod:`prover.algebra.bernstein2`).  Determinants are exact (Laplace expansion with memoised
minors over ``fmpq_mpoly``).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

from prover.methods.plane.family import PlaneFamily

__all__ = ["TESTS", "Condition", "condition_polynomial", "determinant", "word_matrix"]

TESTS = ("eigenvalue >= 1", "eigenvalue <= -1", "det >= 1", "det <= -1")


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


def condition_polynomial(fam: PlaneFamily, word: str, test: str):
    """The ``f`` of ``test`` for the product of ``word`` (module docstring)."""
    p = word_matrix(fam, word)
    n, ctx = len(p), p[0][0].context()
    one = ctx.from_dict({(0, 0): 1})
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
