"""A branch of an algebraic curve ``F(w, μ) = 0`` over a box, in rigorous ball arithmetic.

For a box ``[a, b] × [m1, m2]`` (rationals) :func:`encloses_branch` proves, with ``arb`` balls
(every comparison a ball cannot decide is answered *no*):

* ``F(w, m1)`` and ``F(w, m2)`` are nonzero of opposite signs for every ``w ∈ [a, b]``
  (mean-value form in ``w``: ``F(w, m) ∈ F(c, m) + F_w([a, b], m)([a, b] − c)``);
* ``∂F/∂μ ≠ 0`` on the whole box.

Then for every ``w ∈ [a, b]`` the polynomial ``F(w, ·)`` has exactly one root ``μ(w)`` in
``[m1, m2]`` (intermediate values and strict monotonicity), and ``w ↦ μ(w)`` is continuous
(implicit function theorem).  Whether ``μ(w) < 1`` at a rational ``q`` of a box with
``m1 < 1 ≤ m2`` is decided exactly (:func:`below_one_at`): iff ``F(q, m1)`` and ``F(q, 1)``
have opposite signs.  Everything here is a proof; no floats.
"""

from __future__ import annotations

from flint import arb, arb_mat, arb_poly, fmpq, fmpq_mpoly, fmpq_mpoly_ctx, fmpq_poly
from flint import ctx as flint_ctx

PRECISION = 128
"""Bits of the balls (``flint.ctx.prec`` is set to at least this while evaluating)."""

VARIABLES = ("w", "mu")


def curve_context() -> fmpq_mpoly_ctx:
    """The ring Q[w, μ] of the curve polynomials."""
    return fmpq_mpoly_ctx.get(VARIABLES)


def from_terms(terms: dict[tuple[int, int], fmpq]) -> fmpq_mpoly:
    return curve_context().from_dict({k: v for k, v in terms.items() if v != 0})


def ball(a: fmpq, b: fmpq) -> arb:
    """The ball containing ``[a, b]`` (rationals, outward)."""
    return arb(fmpq(a)).union(arb(fmpq(b)))


def eval_terms(terms: dict[tuple[int, int], fmpq], w: arb, mu: arb) -> arb:
    """``Σ c w^i μ^j`` at balls (an enclosure)."""
    s = arb(0)
    for (i, j), c in terms.items():
        s += arb(c) * w**i * mu**j
    return s


class Curve:
    """``F(w, μ)`` with its partial derivatives (as term dictionaries)."""

    def __init__(self, F: fmpq_mpoly):
        self.F = F
        self.terms = {tuple(map(int, k)): fmpq(v) for k, v in F.to_dict().items()}
        self.dw = {tuple(map(int, k)): fmpq(v) for k, v in F.derivative("w").to_dict().items()}
        self.dmu = {tuple(map(int, k)): fmpq(v) for k, v in F.derivative("mu").to_dict().items()}

    def at_w(self, q: fmpq) -> fmpq_poly:
        """``F(q, ·)`` in Q[μ] (exact)."""
        deg = max(j for _, j in self.terms) if self.terms else 0
        cs = [fmpq(0)] * (deg + 1)
        for (i, j), c in self.terms.items():
            cs[j] += c * fmpq(q) ** i
        return fmpq_poly(cs)

    def at_mu_one(self) -> fmpq_poly:
        """``F(w, 1)`` in Q[w] (exact)."""
        deg = max(i for i, _ in self.terms) if self.terms else 0
        cs = [fmpq(0)] * (deg + 1)
        for (i, _), c in self.terms.items():
            cs[i] += c
        return fmpq_poly(cs)

    def mean_value(self, a: fmpq, b: fmpq, mu: arb) -> arb:
        W, c = ball(a, b), arb((fmpq(a) + fmpq(b)) / 2)
        return eval_terms(self.terms, c, mu) + eval_terms(self.dw, W, mu) * (W - c)


def encloses_branch(curve: Curve, a: fmpq, b: fmpq, m1: fmpq, m2: fmpq) -> bool:
    """Whether the box proves a unique continuous root ``μ(w) ∈ [m1, m2]`` of ``F(w, ·)`` for
    every ``w ∈ [a, b]`` (module docstring; False when a ball cannot decide)."""
    if not (a < b and m1 < m2):
        return False
    with _precision():
        lo, hi = curve.mean_value(a, b, arb(m1)), curve.mean_value(a, b, arb(m2))
        if not ((lo < 0 and hi > 0) or (lo > 0 and hi < 0)):
            return False
        d = eval_terms(curve.dmu, ball(a, b), ball(m1, m2))
        return bool(d > 0 or d < 0)


def below_one_at(curve: Curve, q: fmpq, m1: fmpq, m2: fmpq) -> bool:
    """``μ(q) < 1`` for the root ``μ(q) ∈ [m1, m2]`` of a box enclosing the branch (exact)."""
    if m2 < 1:
        return True
    if m1 >= 1:
        return False
    f = curve.at_w(q)
    s1, s0 = f(fmpq(1)), f(fmpq(m1))
    return s1 != 0 and (s1 > 0) != (s0 > 0)


class _precision:
    def __enter__(self):
        self.old = flint_ctx.prec
        flint_ctx.prec = max(self.old, PRECISION)

    def __exit__(self, *exc):
        flint_ctx.prec = self.old


def precision():
    """A context manager: ball arithmetic at :data:`PRECISION` bits at least."""
    return _precision()


def poly_ball(p: fmpq_poly, w: arb) -> arb:
    """``p(w)`` at a ball (Horner, an enclosure)."""
    if p.is_zero():
        return arb(0)
    return arb_poly([arb(fmpq(c)) for c in p.coeffs()])(w)


def matrix_ball(M: list[list[fmpq_poly]], w: arb) -> arb_mat:
    return arb_mat([[poly_ball(e, w) for e in row] for row in M])


def adjugate_column(A: arb_mat, c: int) -> arb_mat:
    """Column ``c`` of ``adj(A)`` (cofactors, ball arithmetic): ``adj(A)_{r,c} = (−1)^{r+c} M_{c,r}``."""
    n = A.nrows()
    col = []
    for r in range(n):
        rows = [i for i in range(n) if i != c]
        cols = [j for j in range(n) if j != r]
        minor = arb_mat([[A[i, j] for j in cols] for i in rows]).det() if n > 1 else arb(1)
        col.append(minor * (-1) ** (r + c))
    return arb_mat([[x] for x in col])
