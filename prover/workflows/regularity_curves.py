"""Drawing data of the exact regularity function from a *checked* regularity certificate (floats, for
pictures only: the claims are the certificate's).

For each function piece (``function`` in ``claim.pieces``, its ``holder-curve`` item): on ``samples`` values
``w`` of the piece, ``μ(w)`` = the real root of ``F(w, ·)`` inside the μ range of the box holding ``w`` (``[m1, m2]`` shifted by ``s(w − c)`` in a sheared box)
(numpy roots; the box holds exactly one, as the checker proved), and ``s(w) = l − log_m μ(w)``.  The
breakpoints are the floats of the checked algebraic numbers.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

__all__ = ["function_curves", "breakpoint_values"]


def _q(x: str) -> float:
    return float(Fraction(x))


def _branch(terms, w: float, m1: float, m2: float) -> float | None:
    deg = max(j for _, j, _ in terms)
    cs = np.zeros(deg + 1)
    for i, j, c in terms:
        cs[j] += _q(c) * w ** i
    roots = np.roots(cs[::-1])
    real = [r.real for r in roots if abs(r.imag) <= 1e-9 * max(1.0, abs(r))]
    pad = 1e-9 * max(1.0, abs(m2))
    inside = [r for r in real if m1 - pad <= r <= m2 + pad]
    return min(inside, key=lambda r: abs(r - (m1 + m2) / 2)) if inside else None


def function_curves(cert: dict, samples: int = 60) -> list[tuple[np.ndarray, np.ndarray]]:
    """``[(w, s)]`` per function piece of the checked certificate (module docstring)."""
    m = cert["scheme"].get("arity", 2)
    out = []
    for k, p in enumerate(cert["claim"]["pieces"]):
        if not p.get("function"):
            continue
        item = next(e for e in cert["evidence"] if e.get("kind") == "holder-curve" and e.get("piece") == k)
        terms, boxes = item["curve"]["terms"], [[_q(x) for x in bx] for bx in item["boxes"]]
        ws, ss = [], []
        edges = np.array([bx[0] for bx in boxes] + [boxes[-1][1]])
        for w in np.linspace(_q(p["lower_end"]), _q(p["upper_end"]), samples):
            j = min(max(int(np.searchsorted(edges, w, side="right")) - 1, 0), len(boxes) - 1)
            a, b, m1, m2 = boxes[j][:4]
            shift = (boxes[j][4] if len(boxes[j]) > 4 else 0) * (w - (a + b) / 2)  # a sheared box
            mu = _branch(terms, float(w), m1 + shift, m2 + shift)
            if mu is not None and mu > 0:
                ws.append(float(w))
                ss.append(p["smoothness"] - np.log(mu) / np.log(m))
        if ws:
            out.append((np.array(ws), np.array(ss)))
    return out


def breakpoint_values(cert: dict) -> list[float]:
    return [float(bp["at"]["decimal"]) for bp in cert["claim"].get("breakpoints") or []]
