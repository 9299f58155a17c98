"""The ``prover-regularity-certificate`` (docs/certificate-format.md, "Regularity certificates").

One claim: for smoothness ``l`` (``ΔDˡS`` exists identically) and each piece of the
parameter line (one piece without parameter), a certified lower end of the Hölder
regularity valid on the whole piece, and an upper end at the piece's ``value``
when the scheme is interpolatory (the stability hypothesis, JSR.md §4).  Evidence:
per piece one ``holder-polytope`` (``ρ_l ≤ λ``) and, when it has an upper end, one
``holder-product`` (``ρ(P) ≥ μ^k`` for the matrices of ``ΔD^{K−1} S`` at the value, ``K``
the exact order of the sum rules there: :func:`prover.methods.jsr.holder.upper_end`).
A piece whose two ends meet (``λ = ρ_l`` from an exactly invariant polytope, ``λ·m^{K−1−l} = μ``,
``λ ≥ 1/m``) also states ``exact = {smoothness: l, rho: λ}``: the regularity is ``l − log_m λ``.
An irrational ``ρ_l = μ`` states ``exact = {smoothness, rho: {minpoly, isolating, …}, top_word, top_sign}``
and one more item ``holder-field-polytope`` (vertices in ``Q(μ)^N``, a basis per pair) after the piece's others.
A *function piece* (:class:`prover.methods.jsr.holder_function.FunctionPiece`, version 4) states
``function = {product, top_word}`` and has one item ``holder-curve`` (a curve polytope: ``ρ_l(w) = μ(w)``
on its boxes): the regularity is exactly ``l − log_m μ(w)`` on the piece.  A point piece (``lower_end =
upper_end``, version 4) is the bracket at a value where the order of the sum rules jumps.  ``breakpoints``
(version 4) name the exact values between two function pieces where the order jumps or their curves meet.
Version 3 is written when none of these is present (version 2 used ``ΔDˡS`` at the claim's ``l`` for the
upper end: unsound).
"""

from __future__ import annotations

from prover.certificates.common import generator_info, scheme_json
from prover.certificates.jsr import field_element_json
from prover.exact.serial import algebraic_json
from prover.methods.jsr.curve_polytope import CurvePolytopeEvidence
from prover.methods.jsr.holder import DIGITS
from prover.methods.jsr.holder_function import FunctionPiece

__all__ = ["FORMAT", "VERSION", "THEOREM", "regularity_certificate"]

FORMAT = "prover-regularity-certificate"
VERSION = 4
PLAIN_VERSION = 3  # written when no version-4 feature is used (the same bytes as before)
THEOREM = ("Daubechies-Lagarias, SIAM J. Math. Anal. 23 (1992); Rioul, SIAM J. Math. Anal. 23 (1992); "
           "for arity m: Dyn-Levin, Acta Numerica 11 (2002): with rho_l < 1 the joint spectral radius of the m "
           "matrices of ΔD^l S, the scheme is C^l and its Hölder regularity is at least min(l - log_m rho_l, l + 1); "
           "when the integer shifts of the basic limit function are stable (interpolatory schemes) it is at most "
           "K - 1 - log_m rho(P)^(1/k) for every product P of k matrices of ΔD^(K-1) S, where K is the exact order "
           "of the sum rules at the value (sigma_m^K divides alpha, sigma_m^(K+1) does not)")


def _q(x) -> str | None:
    return None if x is None else str(x)


def regularity_certificate(spec, pieces: list, interpolatory: bool, param_range=None,
                           breakpoints: list | None = None) -> dict:
    """``claim.smoothness`` is the smallest ``l`` of the pieces (each piece states its own);
    ``param_range`` the window the pieces were sought in (None at a value): where it has no
    piece, nothing is certified.  ``pieces`` may mix :class:`HolderPiece` (a point piece has ``a = b``)
    and :class:`FunctionPiece`; ``breakpoints``: ``[(RealAlgebraic, left, right, why)]``."""
    evidence = []
    claim_pieces = []
    for k, p in enumerate(pieces):
        if isinstance(p, FunctionPiece):
            claim_pieces.append({"lower_end": _q(p.a), "upper_end": _q(p.b), "value": _q((p.a + p.b) / 2),
                                 "smoothness": p.smoothness, "lower": _dec(p.lower), "upper": _dec(p.upper),
                                 "function": {"product": p.word, "top_word": p.top_word}})
            item = CurvePolytopeEvidence(p.polytope).json()
            item.update(kind="holder-curve", piece=k)
            evidence.append(item)
            continue
        claim_pieces.append({"lower_end": _q(p.a), "upper_end": _q(p.b), "value": _q(p.value),
                             "smoothness": p.smoothness,
                             "lower": _dec(p.lower), "upper": None if p.upper is None else _dec(p.upper)})
        if p.exact:  # optional: the ends meet, the regularity is l - log_m rho exactly
            claim_pieces[-1]["exact"] = {"smoothness": p.smoothness, "rho": str(p.lam)}
        evidence.append({"kind": "holder-polytope", "piece": k, "lambda": str(p.lam),
                         "vertices": [[str(x) for x in v] for v in p.vertices],
                         "pairs": [{"matrix": i, "vertex": j, "bases": [list(map(int, b)) for b in rep.bases],
                                    "bernstein": None if rep.bernstein is None else [str(x) for x in rep.bernstein]}
                                   for (i, j), rep in sorted(p.bases.items())]})
        if p.end is not None:
            evidence.append({"kind": "holder-product", "piece": k, "smoothness": p.end.top, "word": p.end.word,
                             "mu": str(p.end.mu)})
        if p.algebraic is not None and p.end is not None:  # an irrational exact value: rho_l = mu in Q(mu)
            a = p.algebraic
            claim_pieces[-1]["exact"] = {"smoothness": p.smoothness, "rho": algebraic_json(a.closure.mu),
                                         "top_word": a.top_word, "top_sign": a.top_sign}
            evidence.append({"kind": "holder-field-polytope", "piece": k,
                             "vertices": [[field_element_json(x) for x in v] for v in a.closure.vertices],
                             "pairs": [{"matrix": i, "vertex": j, "basis": list(b)}
                                       for (i, j), b in sorted(a.closure.bases.items())]})
    new = breakpoints or any(isinstance(p, FunctionPiece) or (p.a is not None and p.a == p.b) for p in pieces)
    claim = {"smoothness": min(p.smoothness for p in pieces), "theorem": THEOREM, "interpolatory": interpolatory,
             "param_range": None if param_range is None else [_q(param_range[0]), _q(param_range[1])],
             "pieces": claim_pieces}
    if breakpoints:
        claim["breakpoints"] = [{"at": algebraic_json(x), "left": i, "right": j, "why": why}
                                for x, i, j, why in breakpoints]
    return {
        "format": FORMAT, "version": VERSION if new else PLAIN_VERSION,
        "scheme": dict(scheme_json(spec), arity=spec.scheme.arity),
        "claim": claim,
        "evidence": evidence,
        "notes": [],
        "generator": generator_info(),
    }


def _dec(x) -> str:
    """A decimal with the ``DIGITS`` of :mod:`prover.methods.jsr.holder` (exact: x has that many)."""
    sign = "-" if x < 0 else ""
    x = abs(x)
    whole = x.numerator // x.denominator
    frac = (x - whole) * 10**DIGITS
    return f"{sign}{whole}.{int(frac):0{DIGITS}d}"
