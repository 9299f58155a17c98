"""The exact Hölder regularity as a function of the parameter (issue 18, item 4; JSR.md §6, §7).

On a parameter piece ``[a, b]`` where the sum rules have the same exact order ``K`` at every
value (``σ_m^K | α`` identically, ``σ_m^{K+1} ∤ α(·; w)`` for every ``w`` of the piece: the
values where the order jumps, roots of the remainders, are excluded), a **curve polytope**
(:mod:`prover.methods.jsr.curve_polytope`) for the matrices of ``ΔDˡS`` proves
``ρ_l(w) = μ(w)`` for every ``w`` of the piece, ``μ(w)`` the root of ``F(w, ·)`` in the boxes'
enclosures, ``F`` a factor of ``det(μ^p I − Π(w))`` for the start product ``Π``.  When moreover
``1/m ≤ μ(w) < 1`` on every box (``m1 ≥ 1/m``, ``m2 < 1``), ``F`` divides
``det((m^{K−1−l} μ)^q I − P(w))`` for a product ``P`` of ``q`` matrices of ``ΔD^{K−1}S`` (so
``ρ_{K−1}(w) ≥ m^{K−1−l} μ(w)``; for ``l = K − 1`` the start product itself) and the scheme is
interpolatory (the stability hypothesis), the two ends of the regularity theorem of
:mod:`prover.methods.jsr.holder` meet for every ``w``:

    s(w) = l − log_m μ(w) = l − (1/p) log_m ρ(Π(w))      exactly on [a, b].

The search (which products, where to sample, how to cut the range) is heuristic: floats propose
(:mod:`prover.methods.jsr.curve_search`), each kept piece is a proof, verified again by the checker
(``prover/check/regularity.py``).  Near a value where two products tie (the 4-point scheme at
ω = 1/16: ``T₀`` and ``T₀T₁`` at ½, ``T₀`` defective) or ``μ → 1`` the boxes shrink and the piece
stops short: what is left is bracketed (:func:`prover.methods.jsr.holder.band` pieces) or left
uncertified, and said so.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from fractions import Fraction

from flint import arb, ctx, fmpq, fmpq_mpoly, fmpq_poly

from prover.algebra.derive import divisibility, one_plus_z_multiplicity
from prover.algebra.scheme import Scheme
from prover.exact.algebraic import RealAlgebraic, rational_between, real_roots
from prover.exact.branch import Curve, box_mu_range, curve_context
from prover.methods.jsr.curve_polytope import CurvePolytope, below_one, prove_curve
from prover.methods.jsr.curve_search import bareiss_det, lift
from prover.methods.jsr.holder import band_piece, bracket_at, default_smoothness, interpolatory, round_outward
from prover.methods.jsr.matrices import family, scheme_matrices, word_product
from prover.methods.jsr.polytope_search import as_rational

__all__ = ["FunctionPiece", "cover", "jump_points", "exact_function", "exact_band", "top_divides", "function_bounds"]

MAX_RUNS = 12
"""Curve polytopes tried per stretch of constant order (a heuristic budget)."""
MIN_FRACTION = fmpq(1, 2**10)
MIN_PROGRESS = fmpq(1, 64)
"""A piece shorter than this fraction of its target ends the attack on that target (heuristic)."""
"""A leftover shorter than this fraction of the window is not attacked again (heuristic)."""


@dataclass
class FunctionPiece:
    """``s(w) = l − log_m μ(w)`` exactly on ``[a, b]`` (the boxes' range of ``polytope``): ``ρ_l = μ``
    by the curve polytope of ``ΔDˡS``, ``top`` = ``K − 1`` and ``top_word`` the product of the
    matrices of ``ΔD^{K−1}S`` whose characteristic polynomial ``F`` divides (module docstring);
    ``lower``/``upper``: the function's range on the piece, rounded outward to six decimals."""

    a: fmpq
    b: fmpq
    smoothness: int
    top: int
    top_word: str
    polytope: CurvePolytope
    lower: Fraction
    upper: Fraction
    info: dict = field(default_factory=dict)

    @property
    def word(self) -> str:
        return self.polytope.starts[0][0]


def jump_points(scheme: Scheme, lo: fmpq, hi: fmpq) -> list[RealAlgebraic]:
    """The values in ``[lo, hi]`` where ``σ_m^{K+1}`` divides the symbol, ``K`` its identical order
    (exact: real roots of the gcd of the remainders)."""
    K = one_plus_z_multiplicity(scheme)
    cond = divisibility(scheme, K + 1)
    if cond.status != "at":
        return []
    qa, qb = RealAlgebraic.from_rational(lo), RealAlgebraic.from_rational(hi)
    return [r for r in cond.values if qa <= r <= qb]


def top_divides(F: fmpq_mpoly, symbol, top: int, l: int, word: str, arity: int) -> bool:
    """``F(w, μ)`` divides ``det((m^{top−l} μ)^q I − P_word(w))`` in Q[w, μ], ``P`` a product of the
    matrices of ``ΔD^{top}S`` (exact)."""
    ctx_ = curve_context()
    mu = ctx_.gens()[1]
    P = word_product(scheme_matrices(symbol, top, arity), word)
    n = len(P)
    lam = (mu * fmpq(arity) ** (top - l)) ** len(word)
    chi = bareiss_det([[(lam if i == j else ctx_.from_dict({})) - lift(P[i][j]) for j in range(n)]
                       for i in range(n)], ctx_)
    return divmod(chi, F)[1].is_zero()


def function_bounds(l: int, boxes, m: int) -> tuple[Fraction, Fraction]:
    """``l − log_m m2`` (max over the boxes of ``m2``) rounded down and ``l − log_m m1`` (min ``m1``)
    rounded up: the function's range on the boxes (rigorous, arb)."""
    hi_mu = max(box_mu_range(*bx)[1] for bx in boxes)
    lo_mu = min(box_mu_range(*bx)[0] for bx in boxes)
    with ctx.workprec(200):
        low = arb(l) - arb(hi_mu).log() / arb(m).log()
        up = arb(l) - arb(lo_mu).log() / arb(m).log()
    return round_outward(low, up=False), round_outward(up, up=True)


def _usable(boxes, m: int, sample: fmpq) -> list:
    """The longest contiguous run of boxes containing ``sample`` with ``1/m ≤ m1`` and ``m2 < 1``."""
    ok = [lo >= fmpq(1, m) and hi < 1 for lo, hi in (box_mu_range(*bx) for bx in boxes)]
    k = next((i for i, bx in enumerate(boxes) if bx[0] <= sample <= bx[1]), None)
    if k is None or not ok[k]:
        return []
    i, j = k, k
    while i > 0 and ok[i - 1]:
        i -= 1
    while j + 1 < len(boxes) and ok[j + 1]:
        j += 1
    return boxes[i:j + 1]


def _one_piece(scheme: Scheme, top: int, a: fmpq, b: fmpq, sample: fmpq, should_stop) -> tuple[FunctionPiece | None, str]:
    m = scheme.arity
    l = default_smoothness(scheme, top, sample)
    t = time.perf_counter()
    try:
        cps, why = prove_curve(scheme.symbol, l, a, b, arity=m, sample=sample, should_stop=should_stop)
    except (ValueError, ArithmeticError, ZeroDivisionError) as exc:
        return None, f"{type(exc).__name__}: {exc}"
    if not cps:
        return None, why or "no curve polytope"
    cp = cps[0]
    boxes = _usable(cp.boxes, m, sample)
    if not boxes:
        return None, f"mu(w) is not proved in [1/{m}, 1) at {float(sample):.9g}"
    words = [s for s, _ in cp.starts]
    top_word = next((wd for wd in words if top_divides(cp.F, scheme.symbol, top, l, wd, m)), None)
    if top_word is None:
        return None, f"no start product of ΔD^{top}S has the eigenvalue ({m}^{top - l} mu)^p on F = 0"
    cp = CurvePolytope(cp.F, cp.starts, cp.units, cp.vertices, cp.pairs, boxes, info=dict(cp.info))
    cp.intervals = below_one(Curve(cp.F), boxes)
    lower, upper = function_bounds(l, boxes, m)
    piece = FunctionPiece(boxes[0][0], boxes[-1][1], l, top, top_word, cp, lower, upper,
                          {"seconds": time.perf_counter() - t, "why": why})
    return piece, why or ""


def _rational_inside(x: RealAlgebraic, towards: fmpq, d: fmpq) -> fmpq:
    """A short rational strictly between ``x`` and ``towards``, within ``d`` of ``x``."""
    if x.is_rational():
        base = x.rational()
    else:
        y = x.copy()
        y.refine_to(d / 8)
        base = y.hi if towards > y.hi else y.lo
    if towards > base:
        return rational_between(RealAlgebraic.from_rational(base), RealAlgebraic.from_rational(min(base + d, towards)))
    return rational_between(RealAlgebraic.from_rational(max(base - d, towards)), RealAlgebraic.from_rational(base))


def cover(a: fmpq, b: fmpq, attempt, d: fmpq, notes: list, should_stop=None, log=None, max_runs: int = MAX_RUNS) -> list:
    """Pieces inside ``[a, b]`` from ``attempt(x, y, sample) -> (piece with .a, .b, or None; why)``: first at the
    midpoint, then on the leftovers on both sides, sampled next to the piece (so that the new piece meets it),
    until ``max_runs`` attempts, a leftover shorter than ``d``, or a piece shorter than ``MIN_PROGRESS`` of its
    target (the boxes shrink there); what is left is said in ``notes`` (a heuristic schedule)."""
    out: list = []
    todo, runs = [(a, b, (a + b) / 2)], 0
    while todo and runs < max_runs:
        if should_stop is not None and should_stop():
            notes.append("stopped by the time limit")
            break
        x, y, s = todo.pop(0)
        runs += 1
        piece, why = attempt(x, y, s)
        if log is not None:
            log(f"exact piece on [{float(x):.9g}, {float(y):.9g}] from {float(s):.9g}: "
                + (f"[{float(piece.a):.9g}, {float(piece.b):.9g}]" if piece else "nothing") + (f" ({why})" if why else ""))
        if piece is None:
            notes.append(f"[{float(x):.6g}, {float(y):.6g}]: {why}")
            continue
        out.append(piece)
        small = (piece.b - piece.a) < (y - x) * MIN_PROGRESS  # the boxes shrink: not attacked again
        for u, v, at in ((x, piece.a, piece.a - min((piece.a - x) / 2, (piece.b - piece.a) / 4)),
                         (piece.b, y, piece.b + min((y - piece.b) / 2, (piece.b - piece.a) / 4))):
            if v - u > d and not small:
                todo.append((u, v, at))
            elif v > u:
                notes.append(f"[{float(u):.6g}, {float(v):.6g}]: left to a bracket ({why or 'the boxes shrink'})")
    for x, y, _ in todo:
        notes.append(f"[{float(x):.6g}, {float(y):.6g}]: not attacked (stopped after {runs} curve polytopes)")
    return out


def exact_function(scheme: Scheme, lo: fmpq, hi: fmpq, should_stop=None, log=None,
                   max_runs: int = MAX_RUNS) -> tuple[list[FunctionPiece], list[str]]:
    """Exact pieces inside ``[lo, hi]`` (sorted, disjoint) and notes on what was not closed.  Empty
    when the scheme is not interpolatory (no upper end, so no exact value)."""
    notes: list[str] = []
    if not interpolatory(scheme):
        return [], ["not interpolatory: no upper end, so no exact value (the stability hypothesis is not decided)"]
    top = one_plus_z_multiplicity(scheme) - 1
    if top < 0:
        return [], ["sigma_m does not divide the symbol identically"]
    lo, hi = as_rational(lo), as_rational(hi)
    width = hi - lo
    jumps = jump_points(scheme, lo, hi)
    cuts: list = [RealAlgebraic.from_rational(lo)] + jumps + [RealAlgebraic.from_rational(hi)]
    d = width * MIN_FRACTION
    stretches = []
    for x, y in zip(cuts, cuts[1:]):
        if not x < y:
            continue
        a = x.rational() if x.is_rational() and x.rational() == lo else _rational_inside(x, fmpq(y.hi), d / 4)
        b = y.rational() if y.is_rational() and y.rational() == hi else _rational_inside(y, fmpq(x.lo), d / 4)
        if a < b:
            stretches.append((a, b))
    out: list[FunctionPiece] = []
    for a, b in stretches:
        out += cover(a, b, lambda x, y, s: _one_piece(scheme, top, x, y, s, should_stop), d, notes, should_stop,
                     log, max_runs)
    out.sort(key=lambda p: p.a)
    return out, notes


def _gap_pieces(scheme: Scheme, u: fmpq, v: fmpq, values: list, should_stop) -> list:
    """Brackets on ``[u, v]`` (between exact pieces): a point piece at each rational of ``values`` in
    ``[u, v]`` (values where the order of the sum rules jumps or the formula changes: the bracket, or the
    exact value, at that value, :func:`holder.bracket_at`) and band pieces (:func:`holder.band_piece`) on
    the rest; the parts where no polytope closes are left out."""
    top = one_plus_z_multiplicity(scheme) - 1
    inside = sorted({q for q in values if u <= q <= v})
    cuts = sorted({u, v, *inside})
    out = []
    for x, y in zip(cuts, cuts[1:]):
        if should_stop is not None and should_stop():
            break
        if x in inside:
            out.append(_point_piece(scheme, top, x, should_stop))
        mid = (x + y) / 2
        first = default_smoothness(scheme, top, mid)
        for lk in [first] + ([first - 1] if first > 0 else []):
            piece = band_piece(scheme, lk, family(scheme.symbol, lk, scheme.arity), x, y, should_stop)
            if piece is not None:
                out.append(piece)
                break
    if v in inside and v != u:
        out.append(_point_piece(scheme, top, v, should_stop))
    return [p for p in out if p is not None]


def _is_point(p) -> bool:
    return p is not None and not isinstance(p, FunctionPiece) and p.a is not None and p.a == p.b


def _point_piece(scheme: Scheme, l: int, q: fmpq, should_stop):
    """The bracket at the value ``q`` as a point piece (``a = b = q``), or None."""
    p = bracket_at(scheme, l, q, should_stop=should_stop)
    if p is not None:
        p.a = p.b = q
    return p


def breakpoints_between(left: FunctionPiece, right: FunctionPiece, jumps: list) -> tuple[RealAlgebraic, str] | None:
    """The exact value between two function pieces where the formula changes: a jump of the sum-rule
    order in ``[left.b, right.a]``; else, when ``l`` drops by one, the only real root there of
    ``F_left(w, 1)`` (``ρ_l`` reaches 1); else the only real root there of ``Res_μ(F_left, F_right)``;
    None if none is unique (exact)."""
    qa, qb = RealAlgebraic.from_rational(left.b), RealAlgebraic.from_rational(right.a)
    inside = [j for j in jumps if qa <= j <= qb]
    if len(inside) == 1:
        return inside[0], "sum-rules"
    if inside:
        return None
    if left.smoothness == right.smoothness + 1:  # rho_l reaches 1 (the end of C^l): a root of F_left(w, 1)
        g = Curve(left.polytope.F).at_mu_one()
        roots = [r for r in real_roots(g) if qa <= r <= qb] if not g.is_zero() else []
        return (roots[0], "smoothness") if len(roots) == 1 else None
    if left.polytope.F == right.polytope.F:
        return None
    R = left.polytope.F.resultant(right.polytope.F, "mu")
    d = R.to_dict()
    if any(int(k[1]) for k in d):
        return None
    cs = [fmpq(0)] * (max((int(k[0]) for k in d), default=0) + 1)
    for k, c in d.items():
        cs[int(k[0])] += fmpq(c)
    g = fmpq_poly(cs)
    if g.is_zero() or g.degree() < 1:
        return None
    roots = [r for r in real_roots(g) if qa <= r <= qb]
    return (roots[0], "curves") if len(roots) == 1 else None


def exact_band(scheme: Scheme, lo: fmpq, hi: fmpq, should_stop=None, log=None,
               max_runs: int = MAX_RUNS, points: int = 8) -> tuple[list, list, list[str]]:
    """The pieces of ``prover regularity --param-range LO,HI --exact``: exact function pieces
    (:func:`exact_function`), brackets in the gaps (:func:`_gap_pieces`), sorted; the breakpoints
    ``(value, left index, right index, why)`` between consecutive function pieces whose curve or ``l``
    differ; and the notes (what was not closed, and why).  A gap wider than ``(hi − lo)/points`` is cut
    into that many band pieces."""
    lo, hi = as_rational(lo), as_rational(hi)
    fpieces, notes = exact_function(scheme, lo, hi, should_stop, log, max_runs)
    jumps = jump_points(scheme, lo, hi)
    values = [j.rational() for j in jumps if j.is_rational()]
    found = {}
    for left, right in zip(fpieces, fpieces[1:]):  # where the formula changes, between consecutive pieces
        if left.polytope.F == right.polytope.F and left.smoothness == right.smoothness:
            continue
        bp = breakpoints_between(left, right, jumps)
        if bp is not None:
            found[id(left)] = bp
            if bp[0].is_rational():
                values.append(bp[0].rational())
    pieces: list = []
    at = lo
    for fp in fpieces + [None]:
        end = hi if fp is None else fp.a
        if end > at:  # a gap: cut into pieces no wider than the window / points (a band piece is one polytope)
            n = max(1, int(((end - at) * points / (hi - lo)).ceil()))
            ends = [at + (end - at) * fmpq(k, n) for k in range(n + 1)]
            for u, v in zip(ends, ends[1:]):
                pieces += _gap_pieces(scheme, u, v, values, should_stop)
        if fp is not None:
            pieces.append(fp)
            at = fp.b
    pieces = [p for k, p in enumerate(pieces) if p is not None and not (  # one point piece per value
        k and _is_point(p) and _is_point(pieces[k - 1]) and pieces[k - 1].a == p.a)]
    breaks = []
    idx = [k for k, p in enumerate(pieces) if isinstance(p, FunctionPiece)]
    for i, j in zip(idx, idx[1:]):
        bp = found.get(id(pieces[i]))
        if bp is not None:
            breaks.append((bp[0], i, j, bp[1]))
    return pieces, breaks, notes
