"""The ``prover-variety-certificate``: C^l of a two-parameter scheme only on the curve f = 0,
only at one point, or nowhere in the plane.

Holds the scheme (both parameters free), the smoothness l and one of: the curve polynomial f
(a string of the coefficient grammar), the parameter it is solved for and the solution, and the
file name of the one-parameter certificate on the curve; the point, the cofactors that write
``p1 - x0`` and ``p2 - y0`` as combinations of the conditions, and the file name of the
parameter-free certificate at the point; or the cofactors that write 1 as such a combination.
:mod:`prover.check.variety` re-derives the sum-rule conditions and verifies them
(docs/certificate-format.md).
"""

from __future__ import annotations

from prover.certificates.common import generator_info, scheme_digest
from prover.input.grammar import Poly, format_expression
from prover.input.spec import PlaneSpec

__all__ = ["FORMAT", "VERSION", "polynomial_text", "plane_scheme_json", "build_variety_certificate",
           "build_point_certificate", "build_nowhere_certificate"]

FORMAT, VERSION = "prover-variety-certificate", 2


def polynomial_text(f: Poly, first: str) -> str:
    """``f`` as grammar text with the terms in ``first`` leading, then by falling degree
    (``a - b - 1/2``)."""
    k = f.params.index(first)
    terms = sorted(f.terms, key=lambda t: (-t[0][k], -sum(t[0]), t[0]))
    out = ""
    for i, (m, c) in enumerate(terms):
        body = format_expression(Poly(f.params, ((m, abs(c)),)))
        out += (("-" if c < 0 else "") + body) if i == 0 else (" - " if c < 0 else " + ") + body
    return out or "0"


def plane_scheme_json(spec: PlaneSpec) -> dict:
    """The ``scheme`` section: name, source, both parameters free, the rules in Q[p1, p2]."""
    rules = [[format_expression(c) for c in r] for r in spec.rules()]
    coeffs = {"even": rules[0], "odd": rules[1]} if spec.arity == 2 else {"arity": spec.arity, "rules": rules}
    out = {"name": spec.name, "source": spec.source, "params": list(spec.params),
           "declared_params": list(spec.params), "substitutions": [], **coeffs}
    if spec.source.startswith("file:"):
        out["digest"] = scheme_digest(coeffs)
    return out


def build_variety_certificate(spec: PlaneSpec, smoothness: int, f: Poly, solved_for: str, solution: Poly,
                              on_curve: str) -> dict:
    """The certificate dict (``on_curve``: the one-parameter certificate's file name)."""
    return {
        "format": FORMAT,
        "version": VERSION,
        "scheme": plane_scheme_json(spec),
        "claim": {"smoothness": smoothness,
                  "curve": {"polynomial": polynomial_text(f, solved_for), "solved_for": solved_for,
                            "substitution": format_expression(solution)}},
        "on_curve": {"certificate": on_curve},
        "generator": generator_info(),
    }


def _rationals(qs) -> list[str]:
    return [str(q) for q in qs]


def build_point_certificate(spec: PlaneSpec, smoothness: int, point, cofactors, at_point: str) -> dict:
    """C^l only at ``point`` (two Fractions); ``cofactors``: the two lists of
    :class:`prover.algebra.variety.Variety`; ``at_point``: the parameter-free certificate's file name."""
    return {
        "format": FORMAT,
        "version": VERSION,
        "scheme": plane_scheme_json(spec),
        "claim": {"smoothness": smoothness,
                  "point": {"at": _rationals(point), "cofactors": [_rationals(q) for q in cofactors]}},
        "at_point": {"certificate": at_point},
        "generator": generator_info(),
    }


def build_nowhere_certificate(spec: PlaneSpec, smoothness: int, cofactors) -> dict:
    """C^l nowhere in the plane: ``cofactors`` write 1 as a combination of the conditions."""
    return {
        "format": FORMAT,
        "version": VERSION,
        "scheme": plane_scheme_json(spec),
        "claim": {"smoothness": smoothness, "nowhere": {"cofactors": _rationals(cofactors)}},
        "generator": generator_info(),
    }
