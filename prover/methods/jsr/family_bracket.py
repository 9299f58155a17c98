"""A certified bracket of the joint spectral radius of rational matrices when no exact value is found.

* **Lower end (proved).**  ``ρ(P) ≥ μ^k`` for the best product ``P`` of the float search and a
  short dyadic ``μ`` just below ``ρ(P)^{1/k}``, decided by Schur–Cohn on ``χ_P(μ^k x)``
  (:func:`prover.methods.dgl.spectral.all_roots_in_unit_disk`): ``JSR ≥ μ`` (Rota–Strang).
* **Upper end (proved).**  A float invariant polytope for ``A_i / λ̂`` with ``λ̂ = ρ̂ (1 + δ)``
  (:func:`prover.methods.jsr.polytope_search.invariant_polytope`), its vertices rounded to
  dyadic rationals; for every pair the LP proposes a support, the exact solve gives
  ``c`` with ``Σ_k c_k v_k = A_i v_j``, and ``λ`` is a short dyadic ``≥ max Σ|c|`` (exact):
  ``‖A_i‖_{absco V} ≤ λ``, so ``JSR ≤ λ`` (Guglielmi–Protasov 2013; JSR.md §3).

Floats choose the product, ``δ``, the vertices and the supports; the bounds are exact.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from flint import fmpq, fmpq_mat, fmpq_poly

from prover.methods.dgl.spectral import all_roots_in_unit_disk
from prover.methods.jsr.matrices import word_product_at, word_product_float
from prover.methods.jsr.polytope_search import (ExactBases, canonical_orbit, canonical_start, estimate_jsr,
                                                leading_vectors, lp_support)

__all__ = ["FamilyBracket", "family_bracket", "product_bound"]


@dataclass(frozen=True)
class FamilyBracket:
    word: str
    mu: fmpq                              # ρ(P(word)) ≥ mu^|word|
    lam: fmpq                             # A_i v_j ∈ lam·absco(vertices) on the basis bases[(i, j)]
    vertices: list[list[fmpq]]
    bases: dict[tuple[int, int], list[int]]


def _dyadic(x: float, bits: int, up: bool) -> fmpq:
    d = 2**bits
    return fmpq(int(math.ceil(x * d)) if up else int(math.floor(x * d)), d)


def product_bound(P: fmpq_mat, k: int, estimate: float) -> fmpq | None:
    """A short dyadic ``μ ≤ ρ(P)^{1/k}`` with ``ρ(P) ≥ μ^k`` decided exactly, or None."""
    chi = P.charpoly()
    for bits in (40, 30, 20):
        mu = _dyadic(estimate * (1 - 1e-12), bits, up=False)
        if mu <= 0:
            return None
        s = mu ** k
        if not all_roots_in_unit_disk(fmpq_poly([c * s**e for e, c in enumerate(chi.coeffs())])):
            return mu
    return None


def _solve(vs: list[list[fmpq]], x: list[fmpq]) -> list[fmpq] | None:
    N = len(x)
    A = fmpq_mat(N, len(vs), [v[r] for r in range(N) for v in vs])
    if A.rank() != len(vs):
        return None
    At = A.transpose()
    xc = fmpq_mat(N, 1, x)
    c = (At * A).inv() * (At * xc)
    return [c[k, 0] for k in range(len(vs))] if A * c == xc else None


def family_bracket(mats: tuple[fmpq_mat, ...], *, max_length: int = 10, should_stop=None) -> FamilyBracket | None:
    N = mats[0].nrows()
    floats = tuple(np.array([[float(m[i, j]) for j in range(N)] for i in range(N)]) for m in mats)
    est = estimate_jsr(floats, max_length)
    if est.rho <= 0:
        return None
    mu = product_bound(word_product_at(mats, est.word), len(est.word), est.rho)
    if mu is None:
        return None
    for delta in (1e-3, 1e-2, 5e-2, 0.1, 0.25):  # coarser when the product search fell short of the JSR
        lam_f = est.rho * (1 + delta)
        start = canonical_start([leading_vectors(word_product_float(floats, w), lam_f ** len(w))
                                 for w in est.ties or (est.word,)])
        poly, V, _ = canonical_orbit(floats, tuple(mats), start, lam_f, lam_f - est.rho, 30, max_vertices=300,
                                     products=[word_product_at(mats, w) for w in est.ties or (est.word,)],
                                     should_stop=should_stop)
        if not poly.closed:
            continue
        if not V or fmpq_mat(N, len(V), [v[r] for r in range(N) for v in V]).rank() != N:
            continue
        eb = ExactBases(V)
        cols = eb.V
        worst, bases = fmpq(0), {}
        for i, A in enumerate(mats):
            for j, v in enumerate(V):
                y = A * fmpq_mat(N, 1, v)
                x = [y[r, 0] for r in range(N)]
                if all(c == 0 for c in x):
                    bases[(i, j)] = []
                    continue
                chosen = list(eb.complete(eb.independent(lp_support(cols, np.array([float(c) for c in x])))))
                c = _solve([V[k] for k in chosen], x)
                if c is None:
                    break
                bases[(i, j)] = chosen
                worst = max(worst, sum((abs(ck) for ck in c), fmpq(0)))
            else:
                continue
            break
        else:
            lam = _dyadic(float(worst) * (1 + 1e-9), 30, up=True)
            while lam < worst:
                lam += fmpq(1, 2**30)
            return FamilyBracket(est.word, mu, lam, V, bases)
    return None
