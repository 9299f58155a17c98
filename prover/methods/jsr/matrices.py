"""The Daubechies–Lagarias matrices of a scheme and products of words.

For a symbol ``g(z) = Σ_{k=0}^{N} g_k z^k`` (any Laurent symbol, shifted so
that its support starts at ``z^0``; a shift changes no norm or spectrum) of a
scheme of arity m the m ``N × N`` matrices are (JSR.md §1, §5;
Daubechies–Lagarias, SIAM J. Math. Anal. 23 (1992))

    (T_ε)_{ij} = g_{mi−j+ε},   i, j = 0..N−1,   ε ∈ {0, …, m−1}

(binary: m = 2).  Everything below is stated for m = 2 and holds for any m
with ``2`` replaced by ``m`` (the window ``N`` is larger than needed for
m ≥ 3, about ``N/(m−1)`` would do, but every product's column sums are still
the L-step rows: the proof below does not use ``m = 2``).

**Products are L-step rules.**  With ``Γ(z) = g(z) g(z²) ⋯ g(z^{2^{L−1}})``
(the L-step symbol, support ``0..N(2^L−1)``) and ``e = ε_1ε_2…ε_L`` read as a
binary number (``ε_1`` most significant),

    (T_{ε_1} T_{ε_2} ⋯ T_{ε_L})_{ij} = Γ_{2^L i − j + e}

(induction on L; tested exactly in ``tests/test_jsr_matrices.py``).  Column
``j`` therefore holds every coefficient of ``Γ`` in the residue class
``e − j (mod 2^L)`` — all of them, since ``0 ≤ j ≤ N−1`` — and each class
occurs for some ``(ε, j)``.  Hence the largest column-sum norm ``‖·‖₁`` over
the ``2^L`` products is DGL's L-step ∞-norm ``max_r Σ_j |Γ_{r+2^L j}|``
(JSR.md §1 fact 1; :func:`products_norm_at`).  It is the column-sum norm: the
row-sum norm of the same products differs in general (tested).

A *word* is a string over ``"01"`` (over ``"012…"`` for arity m); its product is read left to right,
``P("ε_1…ε_k") = T_{ε_1} T_{ε_2} ⋯ T_{ε_k}``.  (Spectral radii are invariant
under cyclic rotation, and the set of all products of a length is invariant
under reversal, so nothing here depends on the reading direction.)

Entries are ``fmpq_poly`` in the scheme's parameter (constants without one);
everything is exact except :func:`float_matrices`, which only feeds the
search (:mod:`prover.methods.jsr.polytope_search`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from flint import fmpq, fmpq_mat, fmpq_poly

from prover.algebra.bernstein2 import transform
from prover.algebra.derive import derived_symbol
from prover.errors import SchemeError
from prover.algebra.scheme import ZERO, Laurent

PolyMatrix = list[list[fmpq_poly]]


def shifted_coefficients(symbol: Laurent) -> list[fmpq_poly]:
    """``[g_0, …, g_N]``: the coefficients of ``z^{-low} g(z)``."""
    if symbol.is_zero():
        raise SchemeError("the zero symbol has no Daubechies–Lagarias matrices")
    return list(symbol.coeffs)


def dl_matrices(symbol: Laurent, arity: int = 2) -> tuple[PolyMatrix, ...]:
    """``(T_0, …, T_{m−1})`` over Q[w] for this symbol (module docstring)."""
    g = shifted_coefficients(symbol)
    n = len(g) - 1
    if n < 1:
        raise SchemeError("a symbol with one coefficient has 0 x 0 Daubechies–Lagarias matrices")

    def entry(k: int) -> fmpq_poly:
        return g[k] if 0 <= k <= n else ZERO

    return tuple([[entry(arity * i - j + e) for j in range(n)] for i in range(n)] for e in range(arity))


def scheme_matrices(symbol: Laurent, l: int, arity: int = 2) -> tuple[PolyMatrix, ...]:
    """``(T_0, …, T_{m−1})`` of ``T = ΔD^l S`` (symbol ``derived_symbol(symbol, l, 1, m)``);
    raises :class:`SchemeError` unless ``σ_m^{l+1}`` divides the symbol identically."""
    return dl_matrices(derived_symbol(symbol, l, 1, arity), arity)


@dataclass(frozen=True)
class MatrixFamily:
    """``T_0(w), …, T_{m−1}(w)`` stored as coefficient matrices: ``T_ε(w) = Σ_d w^d M[ε][d]``,
    for fast exact evaluation at rational values and float evaluation."""

    size: int
    degree: int
    coefficients: tuple[tuple[fmpq_mat, ...], ...]

    @property
    def count(self) -> int:
        """The number of matrices (the arity m)."""
        return len(self.coefficients)

    @classmethod
    def of(cls, mats: tuple[PolyMatrix, ...]) -> "MatrixFamily":
        n = len(mats[0])
        deg = max([e.degree() for m in mats for row in m for e in row] + [0])
        coeffs = []
        for m in mats:
            per_degree = []
            for d in range(deg + 1):
                per_degree.append(fmpq_mat(n, n, [_coeff(e, d) for row in m for e in row]))
            coeffs.append(tuple(per_degree))
        return cls(n, deg, tuple(coeffs))

    def at(self, value) -> tuple[fmpq_mat, ...]:
        """``(T_0(value), …)`` as exact rational matrices."""
        v = fmpq(value) if not isinstance(value, fmpq) else value
        out = []
        for per_degree in self.coefficients:
            acc = per_degree[-1]
            for m in reversed(per_degree[:-1]):  # Horner in w
                acc = acc * v + m
            out.append(acc)
        return tuple(out)

    def bernstein(self, a, b) -> tuple[list[fmpq_mat], ...]:
        """The Bernstein coefficients of ``T_ε`` on ``[a, b]`` (degree ``self.degree``):
        ``T_ε(a + (b−a)t) = Σ_m C(d,m) t^m (1−t)^{d−m} B[ε][m]``, exactly.  For
        ``w ∈ [a, b]``, ``T_ε(w)`` is a convex combination of the ``B[ε][m]``
        (for ``d = 1`` they are ``T_ε(a), T_ε(b)``)."""
        A = transform(fmpq(a), fmpq(b), self.degree)  # the one-variable case of algebra/bernstein2
        out = []
        for per_degree in self.coefficients:
            out.append([sum((per_degree[e] * A[m][e] for e in range(1, len(per_degree)) if A[m][e] != 0),
                            per_degree[0] * A[m][0]) for m in range(self.degree + 1)])
        return tuple(out)

    def floats(self, value: float) -> tuple[np.ndarray, ...]:
        """``(T_0(value), …)`` in IEEE doubles (search only)."""
        out = []
        for per_degree in self.coefficients:
            acc = np.zeros((self.size, self.size))
            for m in reversed(per_degree):
                acc = acc * value + float_matrix(m)
            out.append(acc)
        return tuple(out)


def _coeff(p: fmpq_poly, d: int) -> fmpq:
    cs = p.coeffs()
    return fmpq(cs[d]) if d < len(cs) else fmpq(0)


def float_matrix(m: fmpq_mat) -> np.ndarray:
    return np.array([[float(m[i, j]) for j in range(m.ncols())] for i in range(m.nrows())])


def family(symbol: Laurent, l: int, arity: int = 2) -> MatrixFamily:
    """:class:`MatrixFamily` of ``T = ΔD^l S``."""
    return MatrixFamily.of(scheme_matrices(symbol, l, arity))


def float_matrices(symbol: Laurent, l: int, value: float, arity: int = 2) -> tuple[np.ndarray, ...]:
    """``T_0, …, T_{m−1}`` of ``ΔD^l S`` at a float value, as numpy arrays (search only)."""
    return family(symbol, l, arity).floats(value)


# -- products -----------------------------------------------------------------

def alphabet(count: int) -> str:
    """The letters of words over ``count`` matrices: ``"01"``, ``"012"``, …"""
    return "0123456789"[:count]


def check_word(word: str, count: int = 10) -> str:
    """``word`` if it is a nonempty string of digits below ``count`` (the number of matrices)."""
    if not word or any(c not in alphabet(count) for c in word):
        raise ValueError(f"a word is a nonempty string over {alphabet(min(count, 10))!r}, got {word!r}")
    return word


def poly_matmul(x: PolyMatrix, y: PolyMatrix) -> PolyMatrix:
    """Product of square matrices over Q[w]."""
    n = len(x)
    out = [[ZERO] * n for _ in range(n)]
    for i in range(n):
        for k in range(n):
            a = x[i][k]
            if a.is_zero():
                continue
            for j in range(n):
                b = y[k][j]
                if not b.is_zero():
                    out[i][j] += a * b
    return out


def word_product(mats: tuple[PolyMatrix, ...], word: str) -> PolyMatrix:
    """``P(word) = T_{ε_1} ⋯ T_{ε_k}`` over Q[w]."""
    check_word(word, len(mats))
    out = mats[int(word[0])]
    for c in word[1:]:
        out = poly_matmul(out, mats[int(c)])
    return [list(r) for r in out]


def word_product_at(mats_at: tuple[fmpq_mat, ...], word: str) -> fmpq_mat:
    """``P(word)`` from matrices already evaluated (exact)."""
    check_word(word, len(mats_at))
    out = mats_at[int(word[0])]
    for c in word[1:]:
        out = out * mats_at[int(c)]
    return out


def word_product_float(mats: tuple[np.ndarray, ...], word: str) -> np.ndarray:
    check_word(word, len(mats))
    out = mats[int(word[0])]
    for c in word[1:]:
        out = out @ mats[int(c)]
    return out


def column_sum_norm(m: fmpq_mat) -> fmpq:
    """``‖m‖₁ = max_j Σ_i |m_ij|``, exactly."""
    return max(sum((abs(m[i, j]) for i in range(m.nrows())), fmpq(0)) for j in range(m.ncols()))


def products_norm_at(symbol: Laurent, steps: int, value, arity: int = 2) -> fmpq:
    """``max_{ε ∈ {0..m−1}^L} ‖T_{ε_1} ⋯ T_{ε_L}‖₁`` at a rational value, for the
    matrices of this symbol (JSR.md §1: equal to the L-step ∞-norm)."""
    fam = MatrixFamily.of(dl_matrices(symbol, arity))
    t = fam.at(value)
    level = list(t)
    for _ in range(steps - 1):
        level = [m * t[e] for m in level for e in range(arity)]
    return max(column_sum_norm(m) for m in level)
