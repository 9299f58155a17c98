"""Zero gap at an end: an invariant polytope on the curve ``χ_Π(μ^p; w) = 0`` (JSR.md §6, §7).

Let ``Π_s = T_{word_s}`` (``s`` = 1..r, lengths ``p_s``) be products and ``F(w, μ)`` a polynomial
dividing ``det(μ^{p_s} I − Π_s(w))`` in Q[w, μ] for every ``s``.  Where ``F(w, μ) = 0`` each
``v0_s = adj(Π_s(w) − μ^{p_s} I) e_{c_s}`` (a column of the adjugate, polynomial in (w, μ)) has
``Π_s v0_s = μ^{p_s} v0_s`` (``(A) adj(A) = det(A) I = 0``).  The vertices are
``v = T_word x / μ^{|word|}`` for a start ``x``: some ``v0_s``, or a constant ``q e_k`` when the
orbits of the ``v0_s`` do not span; ``K(w) = absco(V)``.  For every matrix ``T_i`` and vertex ``v_j``:

* *image*: the word ``i·word_j`` (with trailing copies of ``word_s`` removed for a start ``v0_s``)
  is the word of a vertex ``v_k`` of the same start, so ``T_i v_j / μ = v_k`` on the curve (exact);
* *equals*: ``T_i v_j / μ = ±v_k`` on the curve: ``F`` divides the difference (exact,
  :func:`equalities_hold`);
* *basis* ``S``: ``c = V_S⁻¹ T_i v_j / μ`` has ``Σ|c_k| < 1``.

Then ``T_i(w) K ⊆ μ K`` for every ``i``, so ``JSR(w) ≤ μ``, and ``μ^{p_s}`` is an eigenvalue of
``Π_s(w)``, so ``JSR(w) ≥ μ``: **JSR(w) = μ(w) exactly** (Guglielmi–Protasov, Found. Comput.
Math. 13 (2013), with the eigenvalue as a variable; no dominance needs to be proved).

The branch: the parameter interval is cut into boxes ``{a ≤ w ≤ b, m1 ≤ μ − s(w − c) ≤ m2}``
(sheared along the branch's slope ``s``, ``c = (a + b)/2``) on which
:func:`prover.exact.branch.encloses_branch` proves a unique continuous root ``μ(w)`` of
``F(w, ·)`` there; on each box the basis conditions are proved with balls (arb) for all
``(w, μ)`` in the box at once (:func:`centered_failure`, a mean-value enclosure of exact
polynomial vertices).  Why not rectangles: off the curve the vertices ``adj(Π − μ^p I) e_c`` are
no eigenvectors, and the partial derivatives of ``c`` cancel only along the curve (six-point C¹
at θ = −0.0545, floats: ``|∂c/∂w| ≈ 210`` at fixed ``μ``, ``|∂c/∂μ| ≈ 28``, but ``|dc/dw| ≈ 15``
along the curve, whose slope is ``≈ −7.8``); a rectangle of width ``h`` around that branch pays
``≈ (210 + 8·28) h``, the sheared box ``≈ 15 h`` plus ``28`` times its thickness (``O(h²)``).  Exact
polynomial vertices avoid the wrapping of ball products along long words and of ball
determinants (the adjugate), and the preconditioned solves that of nearly singular bases
(condition numbers up to ``10³`` here).  ``Cˡ``
holds where ``μ(w) < 1``: its ends are roots of ``F(w, 1)``, the same algebraic numbers where
products refute (JSR.md §2).

The float proposal is :mod:`prover.methods.jsr.curve_search`; everything here is a proof.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from flint import arb, arb_mat, fmpq, fmpq_mpoly

from prover.check.curve_polytope import MAX_EQUALS, MAX_SIZE, WORK_SCALE, curve_work
from prover.check.limits import MAX_POLYTOPE_WORK
from prover.exact.algebraic import RealAlgebraic, rational_between, real_roots
from prover.exact.branch import (Curve, Powers, PolyVector, ball, below_one_at, box_mu_range, centred_vector,
                                 curve_context, encloses_branch, precision)
from prover.exact.lineset import LineSet
from prover.exact.region import Interval
from prover.exact.serial import endpoint_json, q_str
from prover.methods.jsr.curve_search import bareiss_det, end_study, lift, mu_float, propose
from prover.methods.jsr.matrices import MatrixFamily, PolyMatrix, family, scheme_matrices, word_product

MIN_WIDTH_BITS = 24
"""Boxes are bisected down to ``2^-24`` of the target's width at most."""
MAX_BOX_CHECKS = 1500
"""Box checks per side of a run at most (a heuristic budget: where the boxes must be tiny, some image
lies on or next to the boundary of the polytope, and growing further is too slow)."""


@dataclass
class CurvePolytope:
    """A curve polytope (module docstring): ``F``, the start ``(word, column)`` pairs, the
    constant starts ``(k, scale)`` (numbered after them), the vertices ``(start, word)``, per pair
    ``("image", k)``, ``("equals", (k, ±1))`` or
    ``("basis", S)``, the sheared boxes ``(a, b, m1, m2, s)`` (contiguous; ``μ − s(w − (a+b)/2) ∈ [m1, m2]``,
    :func:`centered_failure`), and the claimed open
    intervals where ``μ(w) < 1`` inside ``(boxes[0].a, boxes[-1].b)``."""

    F: fmpq_mpoly
    starts: list[tuple[str, int]]
    units: list[tuple[int, fmpq]]
    vertices: list[tuple]
    pairs: dict[tuple[int, int], tuple]
    boxes: list[tuple[fmpq, fmpq, fmpq, fmpq]]
    intervals: list[Interval] = field(default_factory=list)
    info: dict = field(default_factory=dict)


class BoxData:
    """The exact polynomial vectors of a proposal, for centred enclosures on boxes: each vertex
    ``v_j = P_j / μ^{e_j}`` and each basis pair's image ``T_i v_j / μ = (T_i P_j) / μ^{e_j + 1}``
    (:func:`exact_vertices`; products of exact polynomials, so no wrapping along words)."""

    def __init__(self, mats, cand):
        ctx = curve_context()
        zero = ctx.from_dict({})
        n = len(mats[0])
        T = [[[lift(e) for e in row] for row in M] for M in mats]
        V = exact_vertices(mats, cand)
        with precision():  # the coefficients as balls of PRECISION bits
            self._build(T, V, cand, n, zero)

    def _build(self, T, V, cand, n, zero):
        self.vertices = [(PolyVector(P), e) for P, e in V]
        self.images = {}
        for (i, j), (how, what) in cand.pairs.items():
            if how != "basis":
                continue
            P, e = V[j]
            img = [sum((T[i][r][k] * P[k] for k in range(n) if not T[i][r][k].is_zero()), zero) for r in range(n)]
            self.images[(i, j)] = (PolyVector(img), e + 1)


def box_data(mats, cand) -> BoxData:
    """:class:`BoxData` of ``cand``, computed once (kept on the proposal)."""
    data = getattr(cand, "box_data", None)
    if data is None:
        data = BoxData(mats, cand)
        cand.box_data = data
    return data


def _scaled(vec, e: int, cm: arb, Mu: arb, s: arb):
    """``v = P / μ^e`` on the sheared box from ``P``'s centred enclosure in ``(w, δ)``
    (``μ = δ + s(w − c)``): ``(v(c), v(B), v_W(B), v_δ(B))`` with the total derivative
    ``v_W = v_w + s v_μ`` and ``v_δ = v_μ``."""
    Pc, PB, Pw, Pm = vec
    me, me1 = Mu ** e, Mu ** (e + 1)
    vm = Pm / me - PB * arb(e) / me1
    return Pc / cm ** e, PB / me, Pw / me + s * vm, vm


def _approximate_inverse(V: arb_mat) -> arb_mat:
    """The midpoint of a ball inverse of ``V`` as an exact matrix of balls of radius 0 (any
    invertible ``R`` gives ``V⁻¹y = (RV)⁻¹(Ry)``; a good one makes ``RV`` nearly the identity)."""
    inv = V.inv()
    n = V.nrows()
    return arb_mat([[inv[r, k].mid() for k in range(n)] for r in range(n)])


def centered_failure(mats, curve: Curve, cand, a, b, m1, m2, slope=fmpq(0)) -> str | None:
    """Why the sheared box ``{a ≤ w ≤ b, m1 ≤ μ − s(w − c_w) ≤ m2}`` (``s = slope``; 0: the
    rectangle ``[a, b] × [m1, m2]``) does not prove the polytope (None: it does): the branch
    enclosure, then for every basis pair, on the box, in the variables ``(w, δ = μ − s(w − c_w))``,
    ``c = V_S⁻¹ y`` (``y = T_i v_j / μ``) lies in ``c(centre) + c_W(B)(W − c_w) + c_δ(B)(Δ − c_δ)``
    with ``c_W = V_S⁻¹(y_W − V_{S,W} c)`` (and ``δ``) on the whole box (mean value theorem;
    ``V_S`` invertible on the box by the ball solve), every solve preconditioned by an
    approximate inverse ``R`` of ``V_S`` at the centre (``V_S = V_S(c) + V_{S,W} dW + V_{S,δ} dδ``
    with ``R`` applied to the derivatives first, so the wrapping of a nearly singular basis is not
    paid for twice).  The vertices and images are exact
    polynomial vectors over ``μ`` powers, enclosed in centred form (:func:`~prover.exact.branch.centred_vector`);
    along the curve's slope the large partial derivatives in ``μ`` multiply only the box's
    thickness ``m2 − m1``."""
    r1, r2 = box_mu_range(a, b, m1, m2, slope)
    if not r1 > 0:
        return "the enclosure of mu must be positive"
    if not encloses_branch(curve, a, b, m1, m2, slope):
        return "the box does not enclose a unique branch of F"
    data = box_data(mats, cand)
    with precision():
        W, Mu, D = ball(a, b), ball(r1, r2), ball(m1, m2)
        cw, cm, s = arb((a + b) / 2), arb((m1 + m2) / 2), arb(fmpq(slope))
        dW, dD = W - cw, D - cm
        at_c, on_b = Powers(cw, cm), Powers(W, Mu)

        def enclose(pv, e):
            Pc, _, Pw, Pm = centred_vector(pv, at_c, on_b, dW, dD)
            PW = Pw + Pm * s
            return _scaled((Pc, Pc + PW * dW + Pm * dD, Pw, Pm), e, cm, Mu, s)

        verts: dict = {}
        n = len(mats[0])
        based = 0
        for (i, j), (how, what) in sorted(cand.pairs.items()):
            if how != "basis":
                continue
            for k in what:
                if k not in verts:
                    verts[k] = enclose(*data.vertices[k])
            y0, _, yW, yD = enclose(*data.images[(i, j)])
            V0, _, VW, VD = (arb_mat([[verts[k][part][r, 0] for k in what] for r in range(n)]) for part in range(4))
            try:
                c0 = V0.solve(y0)
                R = _approximate_inverse(V0)
                RW, RD = R * VW, R * VD  # the derivatives preconditioned before they meet dW, dD
                A = R * V0 + RW * dW + RD * dD  # R V_S(B) ≈ I
                c_box = A.solve(R * y0 + (R * yW) * dW + (R * yD) * dD)
                dcw = A.solve(R * yW - RW * c_box)
                dcm = A.solve(R * yD - RD * c_box)
            except (ZeroDivisionError, ValueError):
                return f"basis {list(what)} of (T_{i}, v_{j}) not proved invertible"
            c = c0 + dcw * dW + dcm * dD
            total = sum((abs(c[r, 0]) for r in range(n)), arb(0))
            if not total < 1:
                return f"sum |c| < 1 not proved for (T_{i}, v_{j})"
            based += 1
        if not based:
            return "no pair with a basis: the vertices are not proved to span"
    return None


def image_pairs_hold(cand) -> bool:
    """Every ``image`` pair is the exact word identity (module docstring)."""
    for (i, j), (how, what) in cand.pairs.items():
        if how != "image":
            continue
        s, word = cand.vertices[j]
        if cand.vertices[what] != (s, cand.reduce(s, str(i) + word)):
            return False
    return True


def exact_vertices(mats: tuple[PolyMatrix, ...], cand) -> list[tuple]:
    """Each vertex as ``(P, e)`` with ``v = P(w, μ) / μ^e``, ``P`` a vector over Q[w, μ] (exact):
    ``P = T_word adj(Π_s − μ^p I) e_c``, ``e = |word|``; a unit vertex ``(q e_k, 0)``."""
    ctx = curve_context()
    mu = ctx.gens()[1]
    zero = ctx.from_dict({})
    n = len(mats[0])
    T = [[[lift(e) for e in row] for row in M] for M in mats]
    cols = []
    for word, c in cand.starts:
        P = word_product(mats, word)
        A = [[(mu ** len(word) if i == j else zero) - lift(P[i][j]) for j in range(n)] for i in range(n)]
        # adj(Π − μ^p I) = (−1)^{n−1} adj(μ^p I − Π)
        col = []
        for r in range(n):
            minor = [[A[i][j] for j in range(n) if j != r] for i in range(n) if i != c]
            col.append(bareiss_det(minor, ctx) * ((-1) ** (r + c + n - 1)) if n > 1 else ctx.from_dict({(0, 0): 1}))
        cols.append(col)
    memo: dict = {}

    def value(s, word):
        if (s, word) not in memo:
            if not word:
                memo[(s, word)] = cols[s]
            else:
                x = value(s, word[1:])
                M = T[int(word[0])]
                memo[(s, word)] = [sum((M[r][k] * x[k] for k in range(n) if not M[r][k].is_zero()), zero)
                                   for r in range(n)]
        return memo[(s, word)]

    for k, scale in cand.units:
        cols.append([ctx.from_dict({(0, 0): scale}) if r == k else zero for r in range(n)])
    return [(value(s, word), len(word)) for s, word in cand.vertices]


def equalities_hold(mats, cand) -> list[tuple[int, int]]:
    """The ``equals`` pairs ``T_i v_j / μ = σ v_k`` that are *not* identities on the curve
    (exact: ``F`` divides ``T_i P_j μ^{e_k} − σ P_k μ^{e_j + 1}``, a single divisor being a Gröbner
    basis of its ideal, so the remainder is 0 iff it divides)."""
    pairs = [(ij, what) for ij, (how, what) in sorted(cand.pairs.items()) if how == "equals"]
    if not pairs:
        return []
    V = exact_vertices(mats, cand)
    ctx = curve_context()
    mu = ctx.gens()[1]
    T = [[[lift(e) for e in row] for row in M] for M in mats]
    n = len(mats[0])
    bad = []
    for (i, j), (k, sign) in pairs:
        (Pj, ej), (Pk, ek) = V[j], V[k]
        for r in range(n):
            img = sum((T[i][r][c] * Pj[c] for c in range(n) if not T[i][r][c].is_zero()), ctx.from_dict({}))
            H = img * mu ** ek - Pk[r] * (sign * mu ** (ej + 1))
            if not divmod(H, cand.F)[1].is_zero():
                bad.append((i, j))
                break
    return bad


class BranchValues:
    """``μ(q)`` at rational ``q`` exactly: the real root of ``F(q, ·)`` nearest to the float
    ``ρ(Π(q))^{1/p}`` (the float only picks among the exact roots), cached per ``q``."""

    def __init__(self, fam: MatrixFamily, curve: Curve, word: str):
        self.fam, self.curve, self.word, self.cache = fam, curve, word, {}

    def at(self, q: fmpq) -> tuple[fmpq, fmpq]:
        if q not in self.cache:
            guess = mu_float(self.fam, self.word, float(q))
            roots = real_roots(self.curve.at_w(q))
            if not roots:
                raise ArithmeticError(f"F(w, .) has no real root at w = {q}")
            r = min(roots, key=lambda x: abs(float(x) - guess))
            r.refine_to(fmpq(1, 2**70))
            self.cache[q] = (r.rational(), r.rational()) if r.is_rational() else (r.lo, r.hi)
        return self.cache[q]


SLOPE_GRID = 2**32
"""The slope of a sheared box is a multiple of ``2^-32`` (an exact rounding rule)."""


def _enclosure(values: BranchValues, curve: Curve, a: fmpq, b: fmpq) -> tuple[fmpq, fmpq, fmpq]:
    """The sheared box proposed for ``[a, b]`` (checked by :func:`centered_failure`): the slope
    ``s`` of the chord from ``μ(a)`` to ``μ(b)`` (exact values, rounded to :data:`SLOPE_GRID`) and
    the range of ``δ = μ − s(w − c)`` at ``a``, ``c``, ``b`` widened by ``4^k`` times its width (the
    curve's sagitta; the least ``k ≤ 10`` for which :func:`~prover.exact.branch.encloses_branch`
    holds) and ``2^-60``, rounded outward to ``2^-64``; exact rules, so the same bytes on every
    machine.  Returns ``(m1, m2, s)``."""
    c = (a + b) / 2
    (a1, a2), (c1, c2), (b1, b2) = values.at(a), values.at(c), values.at(b)
    s = fmpq(((b1 - a1) / (b - a) * SLOPE_GRID).floor(), SLOPE_GRID)
    ds = [(a1 - s * (a - c), a2 - s * (a - c)), (c1, c2), (b1 - s * (b - c), b2 - s * (b - c))]
    lo, hi = min(x for x, _ in ds), max(y for _, y in ds)
    grid = 2**64
    for k in range(11):
        pad = (hi - lo) * 4**k + fmpq(1, 2**60)
        m1, m2 = fmpq(((lo - pad) * grid).floor(), grid), fmpq(-((-(hi + pad) * grid).floor()), grid)
        if encloses_branch(curve, a, b, m1, m2, s):
            break
    return m1, m2, s


def grow_run(mats, fam: MatrixFamily, curve: Curve, cand, s: fmpq, lo: fmpq, hi: fmpq,
             should_stop=None) -> tuple[list[tuple], str | None]:
    """Boxes grown from the sample ``s`` to both sides inside ``[lo, hi]``: a box of width ``h`` is
    kept when :func:`centered_failure` proves it (then ``h`` doubles), else ``h`` halves, down to
    ``2^-MIN_WIDTH_BITS (hi − lo)`` (a heuristic stopping rule; each kept box is a proof).
    Returns the contiguous boxes (sorted) and why the growth stopped short of ``lo`` or ``hi``."""
    values = BranchValues(fam, curve, cand.starts[0][0])
    h0 = (hi - lo) / 64
    hmin = (hi - lo) / 2**MIN_WIDTH_BITS
    why = None
    sides = []
    for direction in (1, -1):
        boxes, x, h, checks = [], s, h0, 0
        while (x < hi if direction > 0 else x > lo):
            checks += 1
            if checks > MAX_BOX_CHECKS:
                why = why or (f"at {float(x):.9g}: boxes of width {float(h):.3g} after {MAX_BOX_CHECKS} checks "
                              "(an image next to the boundary of the polytope?)")
                break
            if should_stop is not None and should_stop():
                why = why or "stopped by the time limit"
                break
            y = min(x + h, hi) if direction > 0 else max(x - h, lo)
            a, b = (x, y) if direction > 0 else (y, x)
            m1, m2, sl = _enclosure(values, curve, a, b)
            reason = centered_failure(mats, curve, cand, a, b, m1, m2, sl)
            if reason is None:
                boxes.append((a, b, m1, m2, sl))
                x, h = y, h * 2
            elif h / 2 >= hmin:
                h /= 2
            else:
                why = why or f"at {float(x):.9g}: {reason}"
                break
        sides.append(boxes)
    return sorted(sides[1]) + sides[0], why


def prove_curve(symbol, l: int, a: fmpq, b: fmpq, *, arity: int = 2, sample: fmpq | None = None,
                should_stop=None, mats: tuple | None = None) -> tuple[list[CurvePolytope], str | None]:
    """A curve polytope inside ``[a, b]`` (rationals): the float proposal at ``sample`` (default: the
    midpoint), then boxes grown from it (:func:`grow_run`).  Returns the :class:`CurvePolytope`
    (a list of one, or empty) with its claimed intervals, and why the boxes stopped short of
    ``a`` or ``b`` (None if they cover ``[a, b]``)."""
    fam = family(symbol, l, arity) if mats is None else MatrixFamily.of(mats)  # ``mats``: any family over Q[w]
    mats = scheme_matrices(symbol, l, arity) if mats is None else mats
    w0 = sample if sample is not None else (a + b) / 2
    cand = propose(fam, mats, w0)
    if cand is None:
        return [], f"no spectrum-maximising product with a closed orbit at {float(w0):.9g}"
    if not image_pairs_hold(cand):
        return [], "the proposal's identities are not exact"
    if sum(1 for how, _ in cand.pairs.values() if how == "equals") > MAX_EQUALS:
        return [], "too many images on the boundary for the checker's limit"
    for ij in equalities_hold(mats, cand):  # not an identity: then it must be a strict containment
        return [], f"T_{ij[0]} v_{ij[1]} / mu lies on the boundary but is no vertex identically"
    curve = Curve(cand.F)
    run, why = grow_run(mats, fam, curve, cand, w0, a, b, should_stop)
    if not run:
        return [], why
    cp = CurvePolytope(cand.F, cand.starts, cand.units, cand.vertices, cand.pairs, run,
                       info={"sample": w0, "mu": cand.mu0, "boxes": len(run)})
    cp.intervals = below_one(curve, run)
    return ([cp] if cp.intervals else []), why


def below_one(curve: Curve, boxes) -> list[Interval]:
    """The open intervals inside ``(boxes[0].a, boxes[-1].b)`` where ``μ(w) < 1``: cut at the
    roots of ``F(w, 1)`` and decided at a rational of each piece (exact)."""
    A, B = boxes[0][0], boxes[-1][1]
    qa, qb = RealAlgebraic.from_rational(A), RealAlgebraic.from_rational(B)
    f1 = curve.at_mu_one()
    cuts = [qa] + ([r for r in real_roots(f1) if qa < r < qb] if not f1.is_zero() else []) + [qb]
    out = []
    for lo, hi in zip(cuts, cuts[1:]):
        q = rational_between(lo, hi)
        a, b, m1, m2, sl = next(bx for bx in boxes if bx[0] <= q <= bx[1])
        if below_one_at(curve, q, m1, m2, sl, (a + b) / 2):
            out.append(Interval(lo, hi))
    return out


# -- the evidence ------------------------------------------------------------------------

@dataclass
class CurvePolytopeEvidence:
    """Evidence kind ``curve-polytope``: ``JSR(w) = μ(w)`` on the boxes, ``Cˡ`` where ``μ < 1``."""

    polytope: CurvePolytope
    kind = "curve-polytope"

    @property
    def region(self) -> list[Interval]:
        return list(self.polytope.intervals)

    @property
    def points(self) -> list:
        return []

    def json(self, problem=None, facts=None) -> dict:
        cp = self.polytope
        terms = sorted(((int(i), int(j), q_str(fmpq(c))) for (i, j), c in cp.F.to_dict().items()),
                       key=lambda t: (t[1], t[0]))
        verts = []
        for s, word in cp.vertices:
            verts.append({"start": s, "word": word})
        pairs = []
        for (i, j), (how, what) in sorted(cp.pairs.items()):
            if how == "image":
                pairs.append({"matrix": i, "vertex": j, "image": what})
            elif how == "equals":
                pairs.append({"matrix": i, "vertex": j, "equals": int(what[0]), "sign": int(what[1])})
            else:
                pairs.append({"matrix": i, "vertex": j, "basis": list(map(int, what))})
        return {"kind": self.kind,
                "curve": {"variables": ["w", "mu"], "terms": [list(t) for t in terms]},
                "starts": [{"word": w, "column": c} for w, c in cp.starts],
                "units": [{"unit": int(k), "scale": q_str(q)} for k, q in cp.units],
                "vertices": verts,
                "pairs": pairs,
                "boxes": [[q_str(a), q_str(b), q_str(m1), q_str(m2), q_str(sl)] for a, b, m1, m2, sl in cp.boxes],
                "intervals": [{"lower": endpoint_json(iv.lower), "upper": endpoint_json(iv.upper)}
                              for iv in cp.intervals]}


# -- the proof method of the registry ------------------------------------------------

def _rational_near(x: RealAlgebraic, d: fmpq, below: bool) -> fmpq:
    """A short rational within ``d`` of ``x``, strictly below (``below``) or above it."""
    y = x.copy()
    while not y.is_rational() and y.hi - y.lo > d / 4:
        y.bisect()
    if below:
        ub = y.rational() if y.is_rational() else y.lo
        return rational_between(RealAlgebraic.from_rational(ub - d), RealAlgebraic.from_rational(ub))
    lb = y.rational() if y.is_rational() else y.hi
    return rational_between(RealAlgebraic.from_rational(lb), RealAlgebraic.from_rational(lb + d))


MAX_CURVE_ATTEMPTS = 6
"""Curve polytopes tried per undecided piece at most (the first at its middle, then one at the
middle of each part still open; a heuristic budget)."""


def curve_evidence(problem, facts) -> list[CurvePolytopeEvidence]:
    """Curve polytopes for the pieces left undecided by the methods before (``facts``), only
    when the problem asks for the exact answer (``gap == 0``) and ``ΔDˡS`` exists identically.
    Each piece ``(x, y)`` is attacked on ``[x − L/4, y + L/4]`` (``L`` its length, rational ends
    next to it); what stays open of it is attacked again the same way (a new proposal at its
    middle: the polytope's combinatorics may change along the branch), up to
    :data:`MAX_CURVE_ATTEMPTS` per piece.  The float search proposes, the boxes prove (module
    docstring)."""
    if problem.gap is None or problem.gap != 0 or facts.conditions.status != "identically":
        return []
    if len(mats_size(problem)) > MAX_SIZE:  # the checker's limit on the size of the matrices
        return []
    universe = problem.universe().minus(facts.failing).minus(facts.proved)
    out, work = [], 0
    pending = [(piece, n) for n, piece in enumerate(universe.pieces())]
    tries: dict[int, int] = {}
    while pending:
        piece, root = pending.pop(0)
        if problem.should_stop is not None and problem.should_stop():
            break
        if piece.lower is None or piece.upper is None:
            facts.attempts.append({"target": None, "value": None, "proved": None, "seconds": 0.0,
                                   "error": "curve polytope: an unbounded piece is not attacked"})
            continue
        tries[root] = tries.get(root, 0) + 1
        width = float(piece.upper) - float(piece.lower)
        d = fmpq(max(int(width / 4 * 2**60), 1), 2**60)
        a = _rational_near(piece.lower, d, True)
        b = _rational_near(piece.upper, d, False)
        t = time.perf_counter()
        try:
            cps, why = prove_curve(problem.scheme.symbol, problem.smoothness, a, b, arity=problem.scheme.arity,
                                   should_stop=problem.should_stop)
        except (ValueError, ArithmeticError, ZeroDivisionError) as exc:
            cps, why = [], f"{type(exc).__name__}: {exc}"
        entry = {"target": (a, b), "value": (a + b) / 2, "curve": True, "seconds": time.perf_counter() - t,
                 "proved": [(iv.lower, iv.upper) for cp in cps for iv in cp.intervals] or None}
        if why:
            entry["error"] = "curve polytope: " + why
        facts.attempts.append(entry)
        if problem.log is not None:
            problem.log(f"curve polytope on [{float(a):.9g}, {float(b):.9g}]: "
                        + (", ".join(f"({float(iv.lower):.9g}, {float(iv.upper):.9g})" for cp in cps
                                     for iv in cp.intervals) or "nothing")
                        + f" in {entry['seconds']:.2f} s" + (f" ({why})" if why else ""))
        kept = []
        for cp in cps:  # the checker's work limit (prover/check/curve_polytope.py), summed over the items
            cost = curve_work(len(mats_size(problem)), len(cp.vertices), len(cp.pairs), len(cp.boxes))
            if work + cost > WORK_SCALE * MAX_POLYTOPE_WORK:
                entry["error"] = "curve polytope: the checker's work would exceed its limit"
                continue
            work += cost
            out.append(CurvePolytopeEvidence(cp))
            kept.extend(cp.intervals)
        rest = LineSet.from_piece(piece).minus(LineSet.from_region(kept)).pieces() if kept else [piece]
        if kept and tries[root] < MAX_CURVE_ATTEMPTS:
            pending.extend((p, root) for p in rest)
            continue
        for p in rest:  # stays open: say which piece and why (the last failure, and a float study of its ends)
            fam = family(problem.scheme.symbol, problem.smoothness, problem.scheme.arity)
            notes = [n for e in (p.lower, p.upper) if e is not None
                     for n in [end_study(fam, float(e))] if n is not None]
            facts.attempts.append({"target": None, "value": None, "proved": None, "seconds": 0.0, "curve": True,
                                   "open": True,
                                   "error": f"curve polytope: [{float(p.lower):.9g}, {float(p.upper):.9g}] stays open "
                                            f"after {tries[root]} attempt(s) (last: {why or 'nothing proved'})"
                                            + (f"; {notes[0]}" if notes else "")})
    return out


def mats_size(problem):
    return scheme_matrices(problem.scheme.symbol, problem.smoothness, problem.scheme.arity)[0]
