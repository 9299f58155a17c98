"""The ``prover-jsr-certificate`` (docs/certificate-format.md, "JSR certificates"), version 1.

The family ``matrices`` (canonical rational strings), the product found, its characteristic
polynomial, and either the exact joint spectral radius ``μ`` (``claim.exact``: minimal polynomial,
isolating interval, decimal, closed form) with a ``jsr-polytope`` in ``Q(μ)^N`` and a ``jsr-cycle``
(an eigenvector identity), or a bracket with a rational ``jsr-polytope`` and a ``jsr-product``.
Field elements are ascending coefficient lists in the generator ``μ`` (no trailing zeros).
Deterministic: nothing here depends on floats except through the exact data the search returned.
"""

from __future__ import annotations

from fractions import Fraction

from flint import fmpq

from prover.certificates.common import generator_info
from prover.exact.serial import algebraic_json
from prover.methods.jsr.extremal_field import FieldPolytope
from prover.methods.jsr.family_bracket import FamilyBracket

__all__ = ["FORMAT", "VERSION", "THEOREM", "jsr_certificate", "field_element_json", "DIGITS"]

FORMAT, VERSION = "prover-jsr-certificate", 1
THEOREM = ("Rota-Strang (1960): JSR >= rho(P)^(1/k) for every product P of k matrices; Guglielmi-Protasov, "
           "Found. Comput. Math. 13 (2013): if absco(V) spans R^N and A_i V is in lambda absco(V) for every i, "
           "then JSR <= lambda; an eigenvector of a product in V with eigenvalue lambda^k makes both ends meet")
DIGITS = 12


def field_element_json(x) -> list[str]:
    """An element of ``Q(μ)`` as its ascending coefficients in ``μ`` (no trailing zeros)."""
    return _element(x)


def _element(x) -> list[str]:
    cs = [str(fmpq(c)) for c in x.poly.coeffs()]
    while cs and cs[-1] == "0":
        cs.pop()
    return cs


def _rational_element(q: fmpq) -> list[str]:
    return [] if q == 0 else [str(q)]


def _outward(x: Fraction, up: bool) -> str:
    scale = 10**DIGITS
    n = -((-x.numerator * scale) // x.denominator) if up else (x.numerator * scale) // x.denominator
    sign = "-" if n < 0 else ""
    n = abs(n)
    return f"{sign}{n // scale}.{n % scale:0{DIGITS}d}"


def _algebraic_ends(mu) -> tuple[str, str]:
    a = mu.copy()
    a.refine_to(fmpq(1, 10 ** (DIGITS + 4)))
    lo, hi = Fraction(int(a.lo.p), int(a.lo.q)), Fraction(int(a.hi.p), int(a.hi.q))
    return _outward(lo, up=False), _outward(hi, up=True)


def jsr_certificate(family, mats, product: str, result) -> dict:
    """``family``: the :class:`~prover.input.family.Family`; ``mats`` its fmpq matrices; ``result``
    a :class:`FieldPolytope` (exact) or a :class:`FamilyBracket`."""
    from_word = mats[int(product[0])]
    for c in product[1:]:
        from_word = from_word * mats[int(c)]
    chi = [str(fmpq(c)) for c in from_word.charpoly().coeffs()]
    matrices = [[[str(fmpq(x.numerator, x.denominator)) for x in row] for row in m] for m in family.matrices]
    if isinstance(result, FieldPolytope):
        exact = algebraic_json(result.mu)
        lower, upper = _algebraic_ends(result.mu)
        evidence = [{"kind": "jsr-polytope", "field": exact,
                     "vertices": [[_element(x) for x in v] for v in result.vertices],
                     "pairs": [{"matrix": i, "vertex": j, "basis": list(b)}
                               for (i, j), b in sorted(result.bases.items())]},
                    {"kind": "jsr-cycle", "word": result.cycle, "vertex": result.start}]
    else:
        assert isinstance(result, FamilyBracket)
        exact = None
        lower = _outward(Fraction(int(result.mu.p), int(result.mu.q)), up=False)
        upper = _outward(Fraction(int(result.lam.p), int(result.lam.q)), up=True)
        evidence = [{"kind": "jsr-polytope", "field": None, "lambda": str(result.lam),
                     "vertices": [[_rational_element(x) for x in v] for v in result.vertices],
                     "pairs": [{"matrix": i, "vertex": j, "basis": list(b)}
                               for (i, j), b in sorted(result.bases.items())]},
                    {"kind": "jsr-product", "word": result.word, "mu": str(result.mu)}]
    return {
        "format": FORMAT, "version": VERSION,
        "matrices": matrices,
        "claim": {"theorem": THEOREM, "product": product, "charpoly": chi, "exact": exact,
                  "lower": lower, "upper": upper},
        "evidence": evidence,
        "notes": [],
        "generator": generator_info(),
    }


outward_decimal = _outward
"""Public name of :func:`_outward` (a rational rounded outward to ``DIGITS`` decimals)."""
