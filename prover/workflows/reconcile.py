"""One answer per parameter: the ``C^k`` decisions and the certified Hölder band, reconciled.

A band piece ``[a, b]`` bounded with ``ΔD^l S`` (a polytope with ``ρ_l ≤ λ < 1`` on the
whole closed piece) proves ``C^l`` there — and so ``C^k`` for every ``k ≤ l`` — by the same
theorem a ``polytope`` item of ``prover decide`` uses (DGL88 Theorems 3.4, 4.1).  A time
limit may leave ``decide`` undecided where the band has proved it; the report then states
both.  A band piece proving ``C^k`` at a value that a ``C^k`` certificate refutes would be
a contradiction between two accepted certificates: :func:`band_proofs` raises then (it
cannot happen unless a theorem is misapplied; this is the safety net).

Everything here is exact (rational piece ends against the real algebraic ends of the
decisions).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from flint import fmpq

from prover.errors import ProverError
from prover.exact.algebraic import RealAlgebraic

__all__ = ["BandProof", "band_proofs"]


@dataclass(frozen=True)
class BandProof:
    """``C^k`` on the closed piece ``[a, b]`` (None, None: the scheme without parameter),
    proved by the band's polytope of ``ΔD^l S``, ``l = smoothness ≥ k``."""

    k: int
    a: Fraction | None
    b: Fraction | None
    smoothness: int


def _q(x: Fraction) -> RealAlgebraic:
    return RealAlgebraic.from_rational(fmpq(x.numerator, x.denominator))


def _inside_open(region, a: Fraction, b: Fraction) -> bool:
    """``[a, b]`` lies inside one open interval of the region."""
    return any((iv.lower is None or iv.lower < _q(a)) and (iv.upper is None or _q(b) < iv.upper) for iv in region)


def _in_piece(piece, x: Fraction) -> bool:
    v = _q(x)
    low = piece.lower is None or piece.lower < v or (piece.lower_closed and piece.lower == v)
    high = piece.upper is None or v < piece.upper or (piece.upper_closed and piece.upper == v)
    return low and high


def band_proofs(analyses: list, band) -> list[BandProof]:
    """For each ``C^k`` analysis (``SmoothnessAnalysis``: ``smoothness``, ``region``, ``points``,
    ``refuted``) and each band piece (``a``, ``b``, ``smoothness``; ``band`` None or empty: none)
    with ``l ≥ k``: a :class:`BandProof` where the decision has not already proved the whole
    piece.  Raises :class:`ProverError` if a band piece's ends or midpoint lie in a refuted piece."""
    out = []
    for an in analyses:
        k = an.smoothness
        for p in band or []:
            if p.smoothness < k:
                continue
            if p.a is None:  # a scheme without parameter: the claim holds or not
                if an.refuted:
                    raise ProverError(f"C^{k} is refuted but the Hölder band proves rho_{p.smoothness} < 1: "
                                      "two accepted certificates contradict each other")
                if not an.region:
                    out.append(BandProof(k, None, None, p.smoothness))
                continue
            for x in (p.a, (p.a + p.b) / 2, p.b):
                if any(_in_piece(r.piece, x) for r in an.refuted):
                    raise ProverError(f"C^{k} is refuted at {x} but the Hölder band proves rho_{p.smoothness} < 1 "
                                      f"on [{p.a}, {p.b}]: two accepted certificates contradict each other")
            if not _inside_open(an.region, p.a, p.b):
                out.append(BandProof(k, p.a, p.b, p.smoothness))
    return out
