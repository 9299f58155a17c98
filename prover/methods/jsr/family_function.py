"""The exact joint spectral radius of a one-parameter family of matrices, per piece (issue 18, item 5 with a
parameter; JSR.md §7): ``prover jsr FILE.toml --param-range LO,HI``.

The family ``A_i(t)`` (entries in Q[t]) is scaled by a power of two ``c`` at least twice its float JSR
estimate over the window (a heuristic choice; any ``c > 0`` is sound), so that the curve polytopes of
:mod:`prover.methods.jsr.curve_polytope` for ``A_i / c`` (``JSR = μ(t) < 1`` on their boxes) apply: on each
piece ``JSR(A(t)) = c μ(t) = ρ(Π(t))^{1/p}`` exactly, ``μ(t)`` the root of ``F(t, ·)`` in the boxes, ``F``
a factor of ``det(μ^p I − Π(t)/c^p)``.  The schedule of pieces is :func:`prover.methods.jsr.holder_function.cover`;
the checker is :mod:`prover.check.jsr_range`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from flint import fmpq, fmpq_poly

from prover.methods.jsr.curve_polytope import CurvePolytope, prove_curve
from prover.methods.jsr.holder_function import MIN_FRACTION, cover
from prover.methods.jsr.matrices import MatrixFamily
from prover.methods.jsr.polytope_search import as_rational, estimate_jsr

__all__ = ["JsrPiece", "family_matrices", "jsr_scale", "jsr_function"]


@dataclass
class JsrPiece:
    """``JSR(A(t)) = scale · μ(t)`` exactly on ``[a, b]`` (the boxes' range of ``polytope``, for ``A / scale``)."""

    a: fmpq
    b: fmpq
    polytope: CurvePolytope
    info: dict = field(default_factory=dict)

    @property
    def word(self) -> str:
        return self.polytope.starts[0][0]


def family_matrices(polynomials, scale: fmpq = fmpq(1)) -> tuple:
    """The matrices ``A_i(t) / scale`` over Q[t] from ``Family.polynomials`` (ascending coefficients)."""
    return tuple([[fmpq_poly([fmpq(c.numerator, c.denominator) for c in e]) / scale for e in row] for row in m]
                 for m in polynomials)


def jsr_scale(polynomials, lo: fmpq, hi: fmpq) -> fmpq:
    """The power of two ``c ≥ 2 max_t JSR`` over 9 float samples of the window (heuristic; exact output)."""
    fam = MatrixFamily.of(family_matrices(polynomials))
    top = max(estimate_jsr(fam.floats(float(t)), 8).rho for t in np.linspace(float(lo), float(hi), 9))
    e = math.ceil(math.log2(max(2 * top, 1e-300)))
    return fmpq(2) ** e if e >= 0 else fmpq(1, 2 ** -e)


def jsr_function(polynomials, lo, hi, should_stop=None, log=None, max_runs: int = 12) -> tuple[fmpq, list, list[str]]:
    """``(scale, pieces, notes)`` on ``[lo, hi]`` (module docstring)."""
    lo, hi = as_rational(lo), as_rational(hi)
    scale = jsr_scale(polynomials, lo, hi)
    mats = family_matrices(polynomials, scale)
    notes: list[str] = []

    def attempt(x, y, s):
        try:
            cps, why = prove_curve(None, 0, x, y, sample=s, should_stop=should_stop, mats=mats)
        except (ValueError, ArithmeticError, ZeroDivisionError) as exc:
            return None, f"{type(exc).__name__}: {exc}"
        if not cps:
            return None, why or "no curve polytope"
        cp = cps[0]
        if len(cp.intervals) != 1 or cp.intervals[0].lower.compare_rational(cp.boxes[0][0]) != 0 \
                or cp.intervals[0].upper.compare_rational(cp.boxes[-1][1]) != 0:
            return None, "mu(t) reaches 1 on the boxes (the scale is too small)"
        return JsrPiece(cp.boxes[0][0], cp.boxes[-1][1], cp), why or ""

    pieces = cover(lo, hi, attempt, (hi - lo) * MIN_FRACTION, notes, should_stop, log, max_runs)
    pieces.sort(key=lambda p: p.a)
    return scale, pieces, notes
