"""A polytope for a box from its centre, made robust to the box by a ball inside it.

The invariant polytope of the box's Bernstein coefficient matrices (:func:`prover.methods.plane.polytope.
box_polytope`) can fail for large matrices even on tiny boxes: the extremal polytope of ``T_e(p₀)`` is
thin across its leading direction, and each slightly different coefficient matrix adds vertices
(six-point family C¹, 8 × 8: no polytope closed with 24 vertices on any box, nor with 400 on a box of
side 10⁻³).  Here the search runs on the **centre** matrices ``T_e(p₀)`` only, with ``λ = (ρ̂ + 1)/2``
and the start vectors the leading eigenvectors **plus the unit vectors scaled to half their size**: the
polytope then contains an ℓ¹ ball of radius ``r`` comparable to its vertices, so for a coefficient
matrix ``B = T_e(p₀) + E`` the gauge of ``B v`` is at most ``λ + ‖E v‖₁ / r``, below 1 when the box is
small against ``(1 − λ) r``.  Floats only propose; the vertices are rounded and put in canonical form
(exact rules of :mod:`prover.methods.jsr.polytope_search`), and :func:`prover.methods.plane.polytope.
fit_polytope` decides every ``Σ|V_S⁻¹ B_{e,k} v_j| < 1`` exactly on the box.  The evidence is the
ordinary box polytope (the checker's ``boxes.proved`` polytope entry), nothing new to check.
"""

from __future__ import annotations

import math

import numpy as np

from prover.methods.jsr.matrices import float_matrix, word_product_float
from prover.methods.jsr.polytope_search import (canonical_start, canonical_vertices, dyadic_above, estimate_jsr,
                                                invariant_polytope, leading_vectors, round_vertices)
from prover.methods.plane.polytope import BoxPolytope, fit_polytope

__all__ = ["BALL", "SPREAD", "ball_polytope"]

BALL = 0.5
"""The unit vectors start at this fraction of the largest coordinate of the leading eigenvectors."""

SPREAD = 1.0
"""Tried only when every coefficient matrix is within ``SPREAD (1 − ρ̂)`` of the centre's in the ∞-norm
(a float rule choosing what to try, decided by the search order alone)."""


def ball_polytope(controls, centre_mats, *, max_vertices: int = 60, eta: float = 0.5, est=None) -> BoxPolytope | None:
    """A verified polytope for the box of ``controls`` (:func:`~prover.methods.plane.polytope.control_matrices`)
    built from the float matrices at its centre, or None (module docstring); ``est`` is
    ``estimate_jsr(centre_mats, 6)`` if the caller has it."""
    mats = tuple(np.asarray(m, dtype=float) for m in centre_mats)
    est = est if est is not None else estimate_jsr(mats, 6)
    if not est.rho < 1:
        return None
    spread = max(float(np.max(np.abs(float_matrix(b) - m).sum(axis=1))) for tup in controls for b, m in zip(tup, mats))
    if spread > SPREAD * (1 - est.rho):  # the box is too large for the margin: not worth the LPs
        return None
    lam = est.rho + eta * (1 - est.rho)
    start = canonical_start([leading_vectors(word_product_float(mats, w), lam ** len(w))
                             for w in (est.ties or (est.word,))])
    if not start:
        return None
    scale = BALL * max(float(np.max(np.abs(v))) for v in start)
    n = mats[0].shape[0]
    start = start + [scale * np.eye(n)[i] for i in range(n)]
    fp = invariant_polytope(mats, start, lam, max_vertices)
    if not fp.closed:
        return None
    bits = max(32, int(math.ceil(-math.log2(min(1 - lam, lam - est.rho)))) + 24)
    verts = canonical_vertices(round_vertices(fp.vertices, bits))
    if not verts:
        return None
    return fit_polytope(verts, controls, dyadic_above((1 + lam) / 2))
