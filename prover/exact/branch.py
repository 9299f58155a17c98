"""A branch of an algebraic curve ``F(w, μ) = 0`` over a box, in rigorous ball arithmetic.

For a box ``{a ≤ w ≤ b, m1 ≤ μ − s(w − c) ≤ m2}`` (rationals, ``c = (a + b)/2``; ``s = 0`` the
rectangle ``[a, b] × [m1, m2]``, a slope ``s`` shears it along the branch) :func:`encloses_branch`
proves, with ``arb`` balls (every comparison a ball cannot decide is answered *no*), with
``G(w, δ) = F(w, δ + s(w − c))``:

* ``G(w, m1)`` and ``G(w, m2)`` are nonzero of opposite signs for every ``w ∈ [a, b]``
  (mean-value form in ``w``, ``G_w = F_w + s F_μ``);
* ``∂F/∂μ ≠ 0`` on the whole box.

Then for every ``w ∈ [a, b]`` the polynomial ``F(w, ·)`` has exactly one root ``μ(w)`` with
``μ(w) − s(w − c) ∈ [m1, m2]`` (intermediate values and strict monotonicity), and ``w ↦ μ(w)`` is
continuous (implicit function theorem).  Whether ``μ(w) < 1`` at a rational ``q`` of a box is
decided exactly (:func:`below_one_at`) by the signs of ``F(q, ·)`` at the ends of the box's μ range at
``q`` and at 1.  The centred forms (:func:`nested`, :func:`centred_vector`) enclose exact
polynomials in ``(w, μ)`` on a box.  Everything here is a proof; no floats.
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


def box_mu_range(a: fmpq, b: fmpq, m1: fmpq, m2: fmpq, slope: fmpq = fmpq(0)) -> tuple[fmpq, fmpq]:
    """The μ range ``[m1 − |s|h/2, m2 + |s|h/2]`` of the sheared box (``h = b − a``; exact)."""
    t = abs(fmpq(slope)) * (fmpq(b) - fmpq(a)) / 2
    return fmpq(m1) - t, fmpq(m2) + t


def encloses_branch(curve: Curve, a: fmpq, b: fmpq, m1: fmpq, m2: fmpq, slope: fmpq = fmpq(0)) -> bool:
    """Whether the sheared box ``{(w, μ): a ≤ w ≤ b, m1 ≤ μ − s(w − c) ≤ m2}`` (``s = slope``,
    ``c = (a + b)/2``; ``s = 0``: the rectangle) proves a unique continuous root ``μ(w)`` of
    ``F(w, ·)`` with ``μ(w) − s(w − c) ∈ [m1, m2]`` for every ``w ∈ [a, b]``: with
    ``G(w, δ) = F(w, δ + s(w − c))``, ``G(w, m1)`` and ``G(w, m2)`` of strict opposite signs on
    ``[a, b]`` (mean-value form, ``G_w = F_w + s F_μ``) and ``∂G/∂δ = F_μ ≠ 0`` on the box
    (module docstring; False when a ball cannot decide)."""
    if not (a < b and m1 < m2):
        return False
    s = fmpq(slope)
    with _precision():
        W, c = ball(a, b), arb((fmpq(a) + fmpq(b)) / 2)
        dW = W - c

        def side(m):
            at_c = eval_terms(curve.terms, c, arb(m))
            mu_w = arb(m) + arb(s) * dW
            return at_c + (eval_terms(curve.dw, W, mu_w) + arb(s) * eval_terms(curve.dmu, W, mu_w)) * dW

        lo, hi = side(fmpq(m1)), side(fmpq(m2))
        if not ((lo < 0 and hi > 0) or (lo > 0 and hi < 0)):
            return False
        r1, r2 = box_mu_range(a, b, m1, m2, s)
        d = eval_terms(curve.dmu, W, ball(r1, r2))
        return bool(d > 0 or d < 0)


def below_one_at(curve: Curve, q: fmpq, m1: fmpq, m2: fmpq, slope: fmpq = fmpq(0),
                 centre: fmpq = fmpq(0)) -> bool:
    """``μ(q) < 1`` for the root ``μ(q) ∈ [m1 + s(q − c), m2 + s(q − c)]`` of a (sheared) box
    enclosing the branch (``s = slope``, ``c = centre``; exact)."""
    shift = fmpq(slope) * (fmpq(q) - fmpq(centre))
    lo, hi = fmpq(m1) + shift, fmpq(m2) + shift
    if hi < 1:
        return True
    if lo >= 1:
        return False
    f = curve.at_w(q)
    s1, s0 = f(fmpq(1)), f(lo)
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


# -- centred forms of exact polynomials in (w, μ) ---------------------------------------------
#
# A vector whose coordinates are exact polynomials ``P(w, μ)`` (``fmpq_mpoly``) is enclosed on a
# box B with centre c by ``P(c) + P_w(B)(W − c_w) + P_μ(B)(M − c_μ)`` (mean value theorem): the
# value at the centre is a thin ball, the derivatives are evaluated term by term on B.  Unlike
# products of ball matrices (wrapping grows with the length of a word) or ball determinants (an
# adjugate of an interval matrix), the overestimation is of the order of the box's width only.


def nested(p) -> list:
    """``p(w, μ) = Σ_j A_j(w) μ^j`` as the list of ``A_j`` (``arb_poly``, exact rational
    coefficients as balls), for Horner evaluation in ``μ`` over ``arb_poly`` evaluation in ``w``."""
    by_mu: dict[int, dict[int, fmpq]] = {}
    for k, c in p.to_dict().items():
        by_mu.setdefault(int(k[1]), {})[int(k[0])] = fmpq(c)
    top = max(by_mu, default=-1)
    out = []
    for j in range(top + 1):
        cs = by_mu.get(j)
        if not cs:
            out.append(None)
            continue
        out.append(arb_poly([arb(cs.get(i, fmpq(0))) for i in range(max(cs) + 1)]))
    return out


def nested_eval(nest: list, W: arb, M: arb) -> arb:
    """``Σ_j A_j(W) M^j`` (Horner in ``M``; an enclosure of the values on ``W × M``)."""
    s = arb(0)
    for A in reversed(nest):
        s = s * M + (A(W) if A is not None else arb(0))
    return s


class PolyVector:
    """Coordinates ``P_r(w, μ)`` (``fmpq_mpoly`` over :func:`curve_context`) with their partial
    derivatives, nested for ball evaluation (:func:`nested`)."""

    def __init__(self, coords):
        self.value = [nested(p) for p in coords]
        self.dw = [nested(p.derivative("w")) for p in coords]
        self.dmu = [nested(p.derivative("mu")) for p in coords]


class Powers:
    """A point of evaluation: the balls ``W`` and ``M``."""

    def __init__(self, W: arb, M: arb):
        self.W, self.M = W, M

    def eval(self, nest) -> arb:
        return nested_eval(nest, self.W, self.M)


def centred_vector(pv: PolyVector, centre: Powers, box: Powers, dW: arb, dM: arb):
    """``(P(c), P(B), P_w(B), P_μ(B))`` as column balls: ``P(B) ⊂ P(c) + P_w(B) dW + P_μ(B) dM``
    with ``dW = W − c_w``, ``dM = M − c_μ`` (mean value theorem on the convex box)."""
    at_c = [centre.eval(t) for t in pv.value]
    dw = [box.eval(t) for t in pv.dw]
    dm = [box.eval(t) for t in pv.dmu]
    val = [v + a * dW + b * dM for v, a, b in zip(at_c, dw, dm)]
    return _column(at_c), _column(val), _column(dw), _column(dm)


def _column(xs) -> arb_mat:
    return arb_mat([[x] for x in xs])
