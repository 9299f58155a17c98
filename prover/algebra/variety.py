"""Where the sum rules of a two-parameter scheme hold: their variety in the plane, exactly.

C^l needs ``alpha(1) = m`` and ``sigma_m^(l+1) | alpha`` (DGL88 (2.21), (4.18), (4.22); binary
``(1+z)^(l+1)``): polynomial equations in the two parameters (the remainders of ``l + 1`` long
divisions of the mask by ``sigma_m``, as :func:`prover.algebra.derive.remainders_one_plus_z`
does over Q[param]), here over Q[p1, p2] (``flint.fmpq_mpoly``).  The slice solves only:

* ``identically``: every condition is zero (a 2-D region: not analysed yet);
* ``curve``: every nonzero condition is a rational multiple of one f of degree 1 in a
  parameter x with a constant coefficient: f = c x - g(y), parametrised by x = g(y)/c;
* ``point``: linear conditions with one common zero (linear algebra), with the cofactors
  that write ``p1 - x0`` and ``p2 - y0`` as combinations of the conditions (so no other
  common zero exists);
* ``nowhere``: a nonzero constant, or inconsistent linear conditions, with the cofactors
  that write ``1`` as a combination of the conditions (so no common zero exists);
* ``unsolved``: anything else (reported, never dropped).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from flint import fmpq, fmpq_mat, fmpq_mpoly_ctx

from prover.input.grammar import Poly

__all__ = ["Variety", "sum_rule_conditions", "sum_rule_variety", "to_poly"]


@dataclass(frozen=True)
class Variety:
    """The common zeros of the conditions: ``status`` is ``identically``, ``curve``, ``point``,
    ``nowhere`` or ``unsolved``; ``f`` the curve (or the first unsolved condition), ``solved_for``
    and ``solution`` (a :class:`Poly` in the other parameter) for a curve, ``point`` for a point.
    ``cofactors``: rational multipliers ``q``, one per condition of :func:`sum_rule_conditions`
    (zeros included), with ``Σ q_i f_i = 1`` (``nowhere``), or two such lists giving
    ``p1 - x0`` and ``p2 - y0`` (``point``): the exact reason no other zero exists."""

    status: str
    f: Poly | None = None
    solved_for: str | None = None
    solution: Poly | None = None
    point: tuple[Fraction, Fraction] | None = None
    cofactors: tuple[tuple[Fraction, ...], ...] = ()


def _ctx(params):
    return fmpq_mpoly_ctx.get(tuple(params), "lex")


def _to_mpoly(p: Poly, ctx):
    return ctx.from_dict({m: fmpq(c.numerator, c.denominator) for m, c in p.terms})


def to_poly(q, params) -> Poly:
    """An ``fmpq_mpoly`` as a :class:`Poly` in ``params``."""
    return Poly.from_dict(params, {tuple(m): Fraction(int(c.p), int(c.q)) for m, c in q.to_dict().items()})


def sum_rule_conditions(mask, params, arity: int, l: int) -> list:
    """``alpha(1) - m`` and the remainders of ``l + 1`` divisions by ``sigma_m`` (fmpq_mpoly)."""
    ctx = _ctx(params)
    cs = [_to_mpoly(c, ctx) for c in mask]
    out = [sum(cs, ctx.from_dict({})) - arity]
    m = arity
    for _ in range(l + 1):
        if len(cs) < m:
            out += cs + [ctx.from_dict({})] * (m - 1 - len(cs))
            cs = []
            continue
        q = [None] * (len(cs) - m + 1)
        for k in range(len(cs) - 1, m - 2, -1):  # long division by the monic sigma_m
            c = cs[k]
            q[k - m + 1] = c
            for i in range(k - m + 1, k + 1):
                cs[i] = cs[i] - c
        out += cs[:m - 1]
        cs = q
    return out


def _proportional(p, f) -> bool:
    lp, lf = p.leading_coefficient(), f.leading_coefficient()
    return p * lf == f * lp


def _frac(q: fmpq) -> Fraction:
    return Fraction(int(q.p), int(q.q))


def _combination(rows, target) -> list[fmpq] | None:
    """Rationals ``q`` with ``Σ q_i rows_i = target`` (lists of fmpq), or None: a basis of the
    rows is picked greedily and ``q`` solved on it (``(R Rᵀ) q = R t``, ``R`` of full row rank)."""
    basis: list[int] = []
    for i in range(len(rows)):
        if fmpq_mat([rows[k] for k in basis + [i]]).rank() > len(basis):
            basis.append(i)
    if not basis or fmpq_mat([rows[k] for k in basis] + [target]).rank() > len(basis):
        return None
    R = fmpq_mat([rows[k] for k in basis])
    sol = (R * R.transpose()).solve(R * fmpq_mat([[t] for t in target]))
    q = [fmpq(0)] * len(rows)
    for k, i in enumerate(basis):
        q[i] = sol[k, 0]
    return q


def _solve_linear(polys, params) -> Variety:
    """Linear conditions (``polys``: all of them, zeros included): one common zero, none, or
    (rank <= 1) not handled here; with the cofactors of :class:`Variety`."""
    rows = []
    for p in polys:
        d = p.to_dict()
        rows.append([d.get((1, 0), fmpq(0)), d.get((0, 1), fmpq(0)), d.get((0, 0), fmpq(0))])
    A, Ab = fmpq_mat([r[:2] for r in rows]), fmpq_mat(rows)
    if A.rank() < Ab.rank():
        q = _combination(rows, [fmpq(0), fmpq(0), fmpq(1)])
        return Variety("nowhere", cofactors=(tuple(map(_frac, q)),))
    if A.rank() < 2:
        return Variety("unsolved", to_poly(next(p for p in polys if not p.is_zero()), params))
    pick = next((i, j) for i in range(len(rows)) for j in range(i + 1, len(rows))
                if fmpq_mat([rows[i][:2], rows[j][:2]]).det() != 0)
    sol = fmpq_mat([rows[k][:2] for k in pick]).solve(fmpq_mat([[-rows[k][2]] for k in pick]))
    x0, y0 = sol[0, 0], sol[1, 0]
    qx = _combination(rows, [fmpq(1), fmpq(0), -x0])
    qy = _combination(rows, [fmpq(0), fmpq(1), -y0])
    return Variety("point", point=(_frac(x0), _frac(y0)),
                   cofactors=(tuple(map(_frac, qx)), tuple(map(_frac, qy))))


def sum_rule_variety(mask, params, arity: int, l: int) -> Variety:
    """The exact common zero set of :func:`sum_rule_conditions`, for the cases of the module docstring."""
    conditions = sum_rule_conditions(mask, params, arity, l)
    polys = [p for p in conditions if not p.is_zero()]
    if not polys:
        return Variety("identically")
    for k, p in enumerate(conditions):
        if not p.is_zero() and p.is_constant():
            q = [Fraction(0)] * len(conditions)
            q[k] = 1 / _frac(p.to_dict()[(0, 0)])
            return Variety("nowhere", cofactors=(tuple(q),))
    f = polys[0]
    if all(_proportional(p, f) for p in polys):
        f = f / f.leading_coefficient()
        for k, x in enumerate(params):
            terms = f.to_dict()
            linear = [m for m in terms if m[k]]
            if linear and all(m[k] == 1 and sum(m) == 1 for m in linear):
                c = terms[linear[0]]
                f = f / c  # f = x - g(y)
                rest = to_poly(f, params) - Poly.variable(params, x)
                return Variety("curve", to_poly(f, params), x, -rest)
        return Variety("unsolved", to_poly(f, params))
    if all(p.total_degree() <= 1 for p in polys):
        return _solve_linear(conditions, params)
    return Variety("unsolved", to_poly(f, params))
