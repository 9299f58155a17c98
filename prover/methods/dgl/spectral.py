"""Where the control-point matrices have spectral radius < 1, exactly.

DGL Corollary 3.3: convergence needs ``ρ(C_0) < 1`` and ``ρ(C_1) < 1`` for the
control-point matrices of ``ΔS``; for ``C^l`` the same for ``ΔD^l S``
(Remarks 4.2, 4.4); for an m-ary scheme ``ρ(C_ε) < 1`` for all m matrices
(:func:`prover.algebra.derive.control_matrices`).  With the characteristic polynomial ``χ(λ; w)`` monic in
λ, an eigenvalue can cross the unit circle only where ``χ(1) = 0``,
``χ(-1) = 0`` or ``Res_λ(χ, λⁿχ(1/λ)) = 0`` (a pair of eigenvalues with
product 1).  At such a point some eigenvalue has modulus >= 1, so the region
``P(l)`` is the union of the open cells between consecutive critical points
on which an exact Schur–Cohn test at a rational sample succeeds.  If a
critical polynomial vanishes identically, ``P(l)`` is empty.
"""

from __future__ import annotations

from dataclasses import dataclass

from flint import fmpq, fmpq_poly

from prover.exact.algebraic import RealAlgebraic, rational_between, real_roots
from prover.algebra.derive import charpoly, control_matrices, derived_symbol
from prover.algebra.work import refuse_critical
from prover.exact.region import Interval
from prover.exact.serial import algebraic_json, q_str
from prover.algebra.scheme import ZERO, Laurent


def all_roots_in_unit_disk(p: fmpq_poly) -> bool:
    """Schur–Cohn: all roots of ``p`` (degree >= 0, nonzero) have modulus < 1.

    If ``|a_0| >= |a_n|`` the product of the roots has modulus >= 1; otherwise
    ``p`` has all roots inside iff ``(a_n p - a_0 p*) / λ`` has, where ``p*``
    is the reversed polynomial (Schur transform).
    """
    while p.degree() > 0:
        cs = p.coeffs()
        a0, an = cs[0], cs[-1]
        if abs(a0) >= abs(an):
            return False
        rev = fmpq_poly(list(reversed(cs)))
        p = (an * p - a0 * rev).right_shift(1)
        p = p / p.leading_coefficient()  # monic: keeps the coefficients from squaring in size
    return True


def _at(chi: list[fmpq_poly], value: fmpq) -> fmpq_poly:
    return fmpq_poly([c(value) for c in chi])


def critical_polynomials(chi: list[fmpq_poly]) -> list[fmpq_poly]:
    """``χ(1)``, ``χ(-1)`` and ``Res_λ(χ, λⁿχ(1/λ))`` as polynomials in w."""
    at_one = sum(chi, ZERO)
    at_minus_one = sum(((-1) ** k * c for k, c in enumerate(chi)), ZERO)
    n = len(chi) - 1
    if n == 0:
        return [at_one, at_minus_one]
    import sympy  # only here (sympy's import takes a noticeable part of a second)

    lam, w = sympy.symbols("lam w")
    f = sympy.Poly(sum(_to_sympy(c, w) * lam**k for k, c in enumerate(chi)), lam)
    g = sympy.Poly(sum(_to_sympy(c, w) * lam**k for k, c in enumerate(reversed(chi))), lam)
    res = sympy.Poly(sympy.resultant(f, g), w)
    coeffs = [fmpq(int(c.p), int(c.q)) for c in (sympy.Rational(x) for x in reversed(res.all_coeffs()))]
    return [at_one, at_minus_one, fmpq_poly(coeffs)]


def _to_sympy(c: fmpq_poly, w):
    import sympy

    return sum(sympy.Rational(int(x.p), int(x.q)) * w**k for k, x in enumerate(c.coeffs()))


@dataclass
class SpectralCell:
    sample: fmpq
    inside: bool


@dataclass
class Spectral:
    """``P(l)`` within a range, with its decomposition."""

    smoothness: int
    charpolys: tuple[list[fmpq_poly], ...]
    breakpoints: list[RealAlgebraic]
    cells: list[SpectralCell]
    region: list[Interval]
    kind = "spectral"

    def json(self, problem=None, facts=None) -> dict:
        return {"kind": self.kind, "smoothness": self.smoothness,
                "breakpoints": [algebraic_json(b) for b in self.breakpoints],
                "cells": [{"sample": q_str(c.sample), "inside": c.inside} for c in self.cells]}


def spectral_region(symbol: Laurent, smoothness: int,
                    lower: RealAlgebraic | None = None,
                    upper: RealAlgebraic | None = None, arity: int = 2) -> Spectral:
    """``P(l) = {w : ρ(C_ε) < 1 for every ε}`` for the control-point matrices of
    ``ΔD^l S`` (DGL Corollary 3.3), inside ``(lower, upper)``."""
    beta = derived_symbol(symbol, smoothness, 1, arity)
    mats = control_matrices(beta, arity)
    refuse_critical(mats, f"the spectral condition of ΔD^{smoothness}S")
    chis = tuple(charpoly(m) for m in mats)
    crit = [p for chi in chis for p in critical_polynomials(chi)]
    # A critical polynomial that vanishes identically makes P(l) empty; the
    # cells are still cut at the roots of the others, as the checker expects.
    points: list[RealAlgebraic] = []
    for p in crit:
        if p.degree() > 0:
            points.extend(real_roots(p))
    points = sorted(p for p in points if (lower is None or lower < p) and (upper is None or p < upper))
    breakpoints: list[RealAlgebraic] = []
    for p in points:
        if not breakpoints or breakpoints[-1] != p:
            breakpoints.append(p)
    ends = [lower] + breakpoints + [upper]
    cells, region = [], []
    for a, b in zip(ends, ends[1:]):
        s = rational_between(a, b)
        inside = all(all_roots_in_unit_disk(_at(chi, s)) for chi in chis)
        cells.append(SpectralCell(s, inside))
        if inside:
            region.append(Interval(a, b))
    return Spectral(smoothness, chis, breakpoints, cells, region)
