"""The ``prover-jsr-range-certificate`` (docs/certificate-format.md, "JSR range certificates"), version 1:
the joint spectral radius of a one-parameter family of matrices as an exact function per piece
(:mod:`prover.methods.jsr.family_function`).

Entries are ascending coefficient lists (canonical rational strings) in the parameter ``param``; ``scale``
``c``; per piece ``[lower_end, upper_end]``, the product, and decimals bounding ``JSR(t) = c μ(t)`` on the
piece; evidence one ``jsr-curve`` item per piece (the fields of a ``curve-polytope`` item, for ``A_i / c``).
"""

from __future__ import annotations

from fractions import Fraction

from prover.certificates.common import generator_info
from prover.certificates.jsr import outward_decimal as _outward
from prover.methods.jsr.curve_polytope import CurvePolytopeEvidence
from prover.exact.branch import box_mu_range

__all__ = ["FORMAT", "VERSION", "THEOREM", "jsr_range_certificate"]

FORMAT, VERSION = "prover-jsr-range-certificate", 1
THEOREM = ("Rota-Strang (1960): JSR >= rho(P)^(1/k) for every product P of k matrices; Guglielmi-Protasov, "
           "Found. Comput. Math. 13 (2013), with the eigenvalue as a variable on the curve F(t, mu) = 0: if the "
           "polytope of the vertices T_u v0(t, mu) / mu^|u| is mapped into mu times itself by every A_i(t) / c on "
           "boxes enclosing the branch mu(t), then JSR(A(t)) = c mu(t) there")


def jsr_range_certificate(family, scale, pieces, param_range) -> dict:
    """``family``: a :class:`~prover.input.family.Family` with a free parameter; ``pieces``:
    :class:`~prover.methods.jsr.family_function.JsrPiece` (sorted)."""
    c = Fraction(int(scale.p), int(scale.q))
    claim_pieces, evidence = [], []
    for k, p in enumerate(pieces):
        boxes = p.polytope.boxes
        mus = [box_mu_range(*bx) for bx in boxes]
        lo = min(Fraction(int(u.p), int(u.q)) for u, _ in mus) * c
        hi = max(Fraction(int(v.p), int(v.q)) for _, v in mus) * c
        claim_pieces.append({"lower_end": str(p.a), "upper_end": str(p.b), "product": p.word,
                             "lower": _outward(lo, up=False), "upper": _outward(hi, up=True)})
        item = CurvePolytopeEvidence(p.polytope).json()
        item.update(kind="jsr-curve", piece=k)
        evidence.append(item)
    return {
        "format": FORMAT, "version": VERSION,
        "param": family.param,
        "matrices": [[[[str(Fraction(x)) for x in e] for e in row] for row in m] for m in family.polynomials],
        "claim": {"theorem": THEOREM, "param_range": [str(param_range[0]), str(param_range[1])],
                  "scale": str(scale), "pieces": claim_pieces},
        "evidence": evidence,
        "notes": [],
        "generator": generator_info(),
    }
