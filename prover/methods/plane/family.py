"""``ΔD^l S`` of a two-parameter scheme over Q[p1, p2]: its symbol, L-step rows and matrices.

With ``σ_m^{l+1} | α`` identically (the sum rules hold on the whole plane), the symbol of
``ΔD^l S`` is ``γ = m^l α / σ_m^{l+1}`` (DGL88 (4.18), (4.22); binary ``σ_2 = 1 + z``).  The
L-step symbol is ``Γ = γ(z) γ(z^m) ⋯ γ(z^{m^{L−1}})`` and its rows are the residue classes
``Γ_{r + m^L j}``, ``r = 0..m^L − 1`` (DGL88 Theorem 3.4: the L-step operator has ∞-norm
``max_r Σ_j |Γ_{r+m^L j}|``).  The matrices are ``(T_ε)_{ij} = g_{mi−j+ε}`` on the shifted
coefficients ``g`` of ``γ`` (JSR.md §1).  Exact (``fmpq_mpoly``), except :class:`FloatGuide`,
which only chooses what to try.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from flint import fmpq, fmpq_mpoly_ctx

from prover.errors import SchemeError
from prover.input.spec import PlaneSpec

__all__ = ["PlaneFamily", "plane_family", "FloatGuide"]


def _ctx(params):
    return fmpq_mpoly_ctx.get(tuple(params), "lex")


@dataclass
class PlaneFamily:
    """``g`` (the shifted coefficients of γ, fmpq_mpoly), the arity, ``l``, the parameter names."""

    params: tuple[str, str]
    arity: int
    l: int
    g: list

    @property
    def size(self) -> int:
        return len(self.g) - 1

    def degrees(self) -> tuple[int, int]:
        """The largest degree of a coefficient of γ in each parameter."""
        ds = [c.degrees() for c in self.g if not c.is_zero()]
        return (max(d[0] for d in ds), max(d[1] for d in ds))

    def step_symbol(self, L: int) -> list:
        """The coefficients of ``Γ = γ(z) γ(z^m) ⋯ γ(z^{m^{L−1}})``."""
        ctx = self.g[0].context()
        out = [ctx.from_dict({(0, 0): 1})]
        for k in range(L):
            s = self.arity ** k
            new = [ctx.from_dict({})] * (len(out) + s * (len(self.g) - 1))
            for i, c in enumerate(out):
                if c.is_zero():
                    continue
                for j, d in enumerate(self.g):
                    if not d.is_zero():
                        new[i + s * j] = new[i + s * j] + c * d
            out = new
        return out

    def rows(self, L: int) -> list[list]:
        """The L-step rows: for each residue r, the nonzero ``Γ_{r + m^L j}`` in order of j."""
        gamma, step = self.step_symbol(L), self.arity ** L
        return [[c for c in gamma[r::step] if not c.is_zero()] for r in range(step)]

    def matrices(self) -> list[list[list]]:
        """``T_0, …, T_{m−1}`` (lists of rows of fmpq_mpoly)."""
        n, ctx = self.size, self.g[0].context()
        zero = ctx.from_dict({})

        def entry(k):
            return self.g[k] if 0 <= k <= n else zero
        return [[[entry(self.arity * i - j + e) for j in range(n)] for i in range(n)] for e in range(self.arity)]


def plane_family(spec: PlaneSpec, l: int) -> PlaneFamily:
    """The family of ``ΔD^l S``; raises :class:`SchemeError` unless ``σ_m^{l+1} | α`` identically."""
    ctx = _ctx(spec.params)
    cs = [ctx.from_dict({m: fmpq(c.numerator, c.denominator) for m, c in p.terms}) for p in spec.mask]
    m = spec.arity
    for _ in range(l + 1):  # divide by sigma_m = 1 + z + ... + z^(m-1)
        q = [None] * (len(cs) - m + 1)
        for k in range(len(cs) - 1, m - 2, -1):
            c = cs[k]
            q[k - m + 1] = c
            for i in range(k - m + 1, k + 1):
                cs[i] = cs[i] - c
        if any(not c.is_zero() for c in cs[:m - 1]) or len(q) < 1:
            raise SchemeError(f"sigma_{m}^{l + 1} does not divide the symbol identically")
        cs = q
    cs = [c * m ** l for c in cs]
    while cs and cs[-1].is_zero():
        cs.pop()
    while cs and cs[0].is_zero():
        cs.pop(0)
    if len(cs) < 2:
        raise SchemeError("the derived symbol has fewer than two coefficients: no matrices")
    return PlaneFamily(spec.params, m, l, cs)


class FloatGuide:
    """The matrices in floats at a point (search only: which L, which product to try)."""

    def __init__(self, fam: PlaneFamily):
        self.fam = fam
        mats = fam.matrices()
        self._mats = [[[{(int(k[0]), int(k[1])): float(v) for k, v in e.to_dict().items()} for e in row] for row in m] for m in mats]

    def at(self, x: float, y: float) -> list[np.ndarray]:
        out = []
        for m in self._mats:
            a = np.array([[sum(v * x ** i * y ** j for (i, j), v in e.items()) for e in row] for row in m])
            out.append(a)
        return out

    def at_many(self, xs, ys) -> np.ndarray:
        """The matrices at the points ``(xs[k], ys[k])``: an array ``(m, points, n, n)``."""
        xs, ys = np.asarray(xs, float), np.asarray(ys, float)
        out = np.zeros((len(self._mats), len(xs), self.fam.size, self.fam.size))
        for e, m in enumerate(self._mats):
            for i, row in enumerate(m):
                for j, entry in enumerate(row):
                    for (p, q), v in entry.items():
                        out[e, :, i, j] += v * xs ** p * ys ** q
        return out

    @staticmethod
    def norms(mats: list[np.ndarray], max_steps: int) -> list[float]:
        """``max ‖T_w‖₁`` over the words of length L = 1..max_steps (the L-step norms)."""
        level, out = np.array(mats), []
        for L in range(1, max_steps + 1):
            if L > 1:
                level = np.einsum("aij,bjk->abik", level, np.array(mats)).reshape(-1, *level.shape[1:])
            out.append(float(np.abs(level).sum(axis=1).max()))
        return out
