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

The branch: the parameter interval is cut into boxes ``[a, b] × [m1, m2]`` on which
:func:`prover.exact.branch.encloses_branch` proves a unique continuous root ``μ(w)`` of
``F(w, ·)`` in ``[m1, m2]``; on each box the basis conditions are proved with balls (arb) for
all ``(w, μ)`` in the box at once (:func:`centered_failure`, a mean-value enclosure).  ``Cˡ``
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
from prover.exact.branch import (Curve, adjugate_column, adjugate_column_pair, ball, below_one_at, curve_context,
                                 encloses_branch, matrix_ball, matrix_pair, precision)
from prover.exact.region import Interval
from prover.exact.serial import endpoint_json, q_str
from prover.methods.jsr.curve_search import bareiss_det, lift, mu_float, propose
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
    ``("basis", S)``, the boxes ``(a, b, m1, m2)`` (contiguous), and the claimed open
    intervals where ``μ(w) < 1`` inside ``(boxes[0].a, boxes[-1].b)``."""

    F: fmpq_mpoly
    starts: list[tuple[str, int]]
    units: list[tuple[int, fmpq]]
    vertices: list[tuple]
    pairs: dict[tuple[int, int], tuple]
    boxes: list[tuple[fmpq, fmpq, fmpq, fmpq]]
    intervals: list[Interval] = field(default_factory=list)
    info: dict = field(default_factory=dict)


def _vertex_values(mats, cand, W: arb, Mu: arb, first_order: bool):
    """The vertices at the ball point ``(W, Mu)``: a list of ``(v, v_w, v_mu)`` (the derivatives
    None unless ``first_order``), and the matrices ``(T, T')``."""
    T = [matrix_pair(M, W) if first_order else (matrix_ball(M, W), None) for M in mats]
    n = T[0][0].nrows()
    zero = arb_mat(n, 1)
    eye = arb_mat([[1 if i == j else 0 for j in range(n)] for i in range(n)])
    starts = []
    for word, col in cand.starts:
        P, Pw = T[int(word[0])]
        for ch in word[1:]:
            Q, Qw = T[int(ch)]
            P, Pw = P * Q, (Pw * Q + P * Qw if first_order else None)
        p = len(word)
        A = P - eye * Mu ** p
        if first_order:
            v, (vw, vm) = adjugate_column_pair(A, [Pw, eye * (-p * Mu ** (p - 1))], col)
        else:
            v, vw, vm = adjugate_column(A, col), None, None
        starts.append((v, vw, vm))
    memo: dict = {}

    def value(s, word):
        key = (s, word)
        if key not in memo:
            if not word:
                memo[key] = starts[s]
            else:
                x, xw, xm = value(s, word[1:])
                M, Mw = T[int(word[0])]
                y = M * x
                if first_order:
                    memo[key] = (y / Mu, (Mw * x + M * xw) / Mu, M * xm / Mu - y / Mu**2)
                else:
                    memo[key] = (y / Mu, None, None)
        return memo[key]

    for k, scale in cand.units:  # constant starts scale * e_k, numbered after the eigenvector starts
        starts.append((arb_mat([[arb(scale) if r == k else arb(0)] for r in range(n)]), zero, zero) if first_order
                      else (arb_mat([[arb(scale) if r == k else arb(0)] for r in range(n)]), None, None))
    return [value(s, word) for s, word in cand.vertices], T


def centered_failure(mats, curve: Curve, cand, a, b, m1, m2) -> str | None:
    """Why the box ``[a, b] × [m1, m2]`` does not prove the polytope (None: it does): the branch
    enclosure, then for every basis pair, on the box,
    ``c = V_S⁻¹ y`` (``y = T_i v_j / μ``) lies in ``c(centre) + c_w(B)(W − c_w) + c_μ(B)(M − c_μ)``
    with ``c_w = V_S⁻¹(y_w − V_{S,w} c)`` (and ``μ``) evaluated on the whole box (mean value theorem;
    ``V_S`` invertible on the box by the ball solve).  None when it proves the box."""
    if not m1 > 0:
        return "the enclosure of mu must be positive"
    if not encloses_branch(curve, a, b, m1, m2):
        return "the box does not enclose a unique branch of F"
    with precision():
        W, Mu = ball(a, b), ball(m1, m2)
        cw, cm = arb((a + b) / 2), arb((m1 + m2) / 2)
        box, Tb = _vertex_values(mats, cand, W, Mu, True)
        mid, Tc = _vertex_values(mats, cand, cw, cm, False)
        n = Tb[0][0].nrows()
        based = 0
        for (i, j), (how, what) in sorted(cand.pairs.items()):
            if how != "basis":
                continue
            x, xw, xm = box[j]
            M, Mw = Tb[i]
            y = M * x / Mu
            yw = (Mw * x + M * xw) / Mu
            ym = M * xm / Mu - M * x / Mu**2
            VS = arb_mat([[box[k][0][r, 0] for k in what] for r in range(n)])
            VSw = arb_mat([[box[k][1][r, 0] for k in what] for r in range(n)])
            VSm = arb_mat([[box[k][2][r, 0] for k in what] for r in range(n)])
            V0 = arb_mat([[mid[k][0][r, 0] for k in what] for r in range(n)])
            y0 = Tc[i][0] * mid[j][0] / cm
            try:
                c_box = VS.solve(y)
                c0 = V0.solve(y0)
                dcw = VS.solve(yw - VSw * c_box)
                dcm = VS.solve(ym - VSm * c_box)
            except (ZeroDivisionError, ValueError):
                return f"basis {list(what)} of (T_{i}, v_{j}) not proved invertible"
            c = c0 + dcw * (W - cw) + dcm * (Mu - cm)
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


def _enclosure(values: BranchValues, a: fmpq, b: fmpq) -> tuple[fmpq, fmpq]:
    """The μ range proposed for the box (checked by :func:`centered_failure`): the exact ``μ(a)``,
    ``μ(b)`` widened by a quarter of their distance (and ``2^-60``), rounded outward to ``2^-64``;
    exact rules, so the same bytes on every machine."""
    (a1, a2), (b1, b2) = values.at(a), values.at(b)
    lo, hi = min(a1, b1), max(a2, b2)
    pad = (hi - lo) / 4 + fmpq(1, 2**60)
    grid = 2**64
    return fmpq(((lo - pad) * grid).floor(), grid), fmpq(-((-(hi + pad) * grid).floor()), grid)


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
            m1, m2 = _enclosure(values, a, b)
            reason = centered_failure(mats, curve, cand, a, b, m1, m2)
            if reason is None:
                boxes.append((a, b, m1, m2))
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
        box = next(bx for bx in boxes if bx[0] <= q <= bx[1])
        if below_one_at(curve, q, box[2], box[3]):
            if out and out[-1].upper == lo and False:
                pass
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
                "boxes": [[q_str(a), q_str(b), q_str(m1), q_str(m2)] for a, b, m1, m2 in cp.boxes],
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


def curve_evidence(problem, facts) -> list[CurvePolytopeEvidence]:
    """Curve polytopes for the pieces left undecided by the methods before (``facts``), only
    when the problem asks for the exact answer (``gap == 0``) and ``ΔDˡS`` exists identically.
    Each piece ``(x, y)`` is attacked on ``[x − L/4, y + L/4]`` (``L`` its length, rational ends
    next to it); the float search proposes, the boxes prove (module docstring)."""
    if problem.gap is None or problem.gap != 0 or facts.conditions.status != "identically":
        return []
    if len(mats_size(problem)) > MAX_SIZE:  # the checker's limit on the size of the matrices
        return []
    universe = problem.universe().minus(facts.failing).minus(facts.proved)
    out, work = [], 0
    for piece in universe.pieces():
        if problem.should_stop is not None and problem.should_stop():
            break
        if piece.lower is None or piece.upper is None:
            facts.attempts.append({"target": None, "value": None, "proved": None, "seconds": 0.0,
                                   "error": "curve polytope: an unbounded piece is not attacked"})
            continue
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
        for cp in cps:  # the checker's work limit (prover/check/curve_polytope.py), summed over the items
            cost = curve_work(len(mats_size(problem)), len(cp.vertices), len(cp.pairs), len(cp.boxes))
            if work + cost > WORK_SCALE * MAX_POLYTOPE_WORK:
                entry["error"] = "curve polytope: the checker's work would exceed its limit"
                continue
            work += cost
            out.append(CurvePolytopeEvidence(cp))
    return out


def mats_size(problem):
    return scheme_matrices(problem.scheme.symbol, problem.smoothness, problem.scheme.arity)[0]
