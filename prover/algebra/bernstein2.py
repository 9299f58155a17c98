"""Tensor Bernstein coefficients of polynomials in two variables on a rational box, exactly.

For ``p(x, y) = Σ c_{ij} x^i y^j`` of degree ≤ (dx, dy) and the box
``B = [x0, x1] × [y0, y1]``, put ``x = x0 + (x1 − x0) s``, ``y = y0 + (y1 − y0) t``; then

    p = Σ_{i ≤ dx, k ≤ dy} β_{ik} C(dx, i) s^i (1 − s)^{dx−i} C(dy, k) t^k (1 − t)^{dy−k},

and the Bernstein polynomials are nonnegative and sum to 1 on ``[0, 1]²``, so every value of
``p`` on B is a convex combination of the ``β_{ik}``: ``min β ≤ p ≤ max β`` on B (Farin,
*Curves and Surfaces for CAGD*; Garloff 1986 for the tensor form).  One variable is the
case ``dy = 0``: :func:`transform` is also the interval Bernstein form of the one-parameter code
(:meth:`prover.methods.jsr.matrices.MatrixFamily.bernstein`, :func:`prover.methods.jsr.holder.bernstein_coefficients`).

The coefficients are ``β = A_x C A_yᵀ`` with ``A = M S`` (``S`` the Taylor shift to the box,
``M`` the power-to-Bernstein change of basis); many polynomials of the same degree are done
in one ``fmpq_mat`` product: each polynomial is a row ``vec(C)`` and ``vec(β) = (A_x ⊗ A_y) vec(C)``.
Everything here is exact (``fmpq``); it decides signs and bounds, nothing is estimated.
"""

from __future__ import annotations

from fractions import Fraction
from math import comb

from flint import fmpq, fmpq_mat

__all__ = ["Box", "transform", "bernstein_rows", "dense_rows"]

Box = tuple[fmpq, fmpq, fmpq, fmpq]  # (x0, x1, y0, y1)


def transform(lo: fmpq, hi: fmpq, d: int) -> list[list[fmpq]]:
    """``A`` with ``β = A c`` for a polynomial of degree ≤ d in one variable on ``[lo, hi]``."""
    h = hi - lo
    taylor = [[fmpq(comb(e, k)) * lo ** (e - k) * h ** k if e >= k else fmpq(0) for e in range(d + 1)]
              for k in range(d + 1)]
    to_bern = [[fmpq(comb(i, k), comb(d, k)) if k <= i else fmpq(0) for k in range(d + 1)] for i in range(d + 1)]
    return [[sum((to_bern[i][k] * taylor[k][e] for k in range(d + 1)), fmpq(0)) for e in range(d + 1)]
            for i in range(d + 1)]


def _kron_t(ax: list[list[fmpq]], ay: list[list[fmpq]]) -> fmpq_mat:
    """``(A_x ⊗ A_y)ᵀ`` (rows: power monomials (e, f), columns: Bernstein indices (i, k))."""
    dx, dy = len(ax), len(ay)
    n = dx * dy
    entries = [ax[i][e] * ay[k][f] for e in range(dx) for f in range(dy) for i in range(dx) for k in range(dy)]
    return fmpq_mat(n, n, entries)


def dense_rows(polys, degrees: tuple[int, int]) -> fmpq_mat:
    """The polynomials (``{(i, j): coefficient}`` dicts) as rows ``vec(C)`` of one matrix."""
    dx, dy = degrees
    rows = []
    for p in polys:
        row = [fmpq(0)] * ((dx + 1) * (dy + 1))
        for (i, j), c in p.items():
            row[i * (dy + 1) + j] = c if isinstance(c, fmpq) else fmpq(Fraction(c).numerator, Fraction(c).denominator)
        rows.extend(row)
    return fmpq_mat(len(polys), (dx + 1) * (dy + 1), rows)


def bernstein_rows(dense: fmpq_mat, degrees: tuple[int, int], box: Box) -> list[list[fmpq]]:
    """The tensor Bernstein coefficients on ``box`` of every row of ``dense`` (:func:`dense_rows`)."""
    dx, dy = degrees
    x0, x1, y0, y1 = box
    k = _kron_t(transform(x0, x1, dx), transform(y0, y1, dy))
    out = (dense * k) if dense.nrows() else dense
    n = out.ncols()
    flat = out.entries()
    return [flat[r * n:(r + 1) * n] for r in range(out.nrows())]


def transform_float(lo: float, hi: float, d: int):
    """:func:`transform` in floats (search only: a filter before the exact test)."""
    import numpy as np
    h = hi - lo
    taylor = np.array([[comb(e, k) * lo ** (e - k) * h ** k if e >= k else 0.0 for e in range(d + 1)]
                       for k in range(d + 1)])
    to_bern = np.array([[comb(i, k) / comb(d, k) if k <= i else 0.0 for k in range(d + 1)] for i in range(d + 1)])
    return to_bern @ taylor


def bernstein_float(dense, degrees: tuple[int, int], box):
    """Float Bernstein coefficients of the rows of a float array ``dense`` (search only)."""
    import numpy as np
    dx, dy = degrees
    ax = transform_float(float(box[0]), float(box[1]), dx)
    ay = transform_float(float(box[2]), float(box[3]), dy)
    return dense @ np.kron(ax, ay).T


def bernstein_integers(dense: fmpq_mat, degrees: tuple[int, int], box: Box):
    """``(N, q)``: the exact Bernstein coefficients of the rows of ``dense`` are ``N / q``, with ``N``
    a list of rows of Python ints and ``q > 0`` one common denominator."""
    dx, dy = degrees
    x0, x1, y0, y1 = box
    out = dense * _kron_t(transform(x0, x1, dx), transform(y0, y1, dy))
    num, den = out.numer_denom()
    flat = [int(v) for v in num.entries()]
    n = out.ncols()
    return [flat[r * n:(r + 1) * n] for r in range(out.nrows())], int(den)


def bernstein_grid(dense: fmpq_mat, degrees: tuple[int, int], box: Box) -> list[fmpq]:
    """The tensor Bernstein coefficients on ``box`` of the one row of ``dense`` as ``A_x C A_yᵀ``
    (``C`` the (dx+1) × (dy+1) coefficient grid): the same numbers as :func:`bernstein_rows`, with two
    small products instead of the Kronecker matrix (for one polynomial of high degree)."""
    dx, dy = degrees
    x0, x1, y0, y1 = box
    c = fmpq_mat(dx + 1, dy + 1, dense.entries())
    ax = fmpq_mat(dx + 1, dx + 1, [v for row in transform(x0, x1, dx) for v in row])
    ay = fmpq_mat(dy + 1, dy + 1, [v for row in transform(y0, y1, dy) for v in row])
    return (ax * c * ay.transpose()).entries()
