"""Deciding the gap, and Hölder brackets, at the Python-API level.

:func:`decide_gap` splits a parameter range for ``C^l`` (DGL's route: the
uniform convergence of ``D^l S``, i.e. the contractivity of ``T = ΔD^l S``,
JSR.md §1) into

* **refuted** pieces: some product of length ≤ ``max_length`` has
  ``ρ(P) ≥ 1`` there (:mod:`prover.methods.jsr.products`; exact; the length-1 words are
  the single-matrix spectral condition, DGL88 Corollary 3.3);
* **proved** intervals: an invariant polytope gives ``‖T_i‖_K < 1`` for every
  matrix there (both for a binary scheme, m for arity m) (:mod:`prover.methods.jsr.polytope`; exact);
* **undecided** pieces: the rest.

Which polytopes to try is heuristic (floats, :mod:`prover.methods.jsr.polytope_search`):
a piece with both ends proved is attacked as a whole; next to a refuted end or
an open end of the range (where the JSR may tend to 1) the target interval
starts a little inside the proved neighbour and covers a fraction ``θ`` of the
distance to that end, so the targets shrink geometrically and a gap ``G``
needs ``O(log 1/G)`` polytopes (JSR.md §3).  ``θ`` grows after a success and
halves after a failure, per end.  Whatever the search does, each proved
interval is an exact consequence of its polytope.

The caller checks that ``α(1) = 2`` and ``(1+z)^{l+1} | α`` hold identically
(so that ``ΔD^l S`` exists; :func:`prover.algebra.derive.derived_symbol` raises
otherwise) — a polytope then proves ``C^l`` (DGL88 Theorems 3.2, 4.1).

Hölder regularity (JSR.md §4, §5): with ``ρ_l = JSR(T_0, …, T_{m−1})`` for ``T = ΔD^l S``,
the limit functions are ``C^l`` with ``l``-th derivative Hölder of exponent
``−log_m ρ_l`` (when ≤ 1; m the arity), so the regularity is ``≥ l − log_m λ`` for a
polytope bound ``ρ_l ≤ λ`` (:func:`holder_lower_bound`; Daubechies–Lagarias,
SIAM J. Math. Anal. 23 (1992); Rioul, same volume).  A product bound
``ρ_l ≥ μ`` (:func:`product_lower_bound`) is only a lower bound of the JSR here: which
``l`` gives an upper end of the regularity, and under which hypothesis, is stated
and applied in :mod:`prover.methods.jsr.holder` (:func:`~prover.methods.jsr.holder.upper_end`).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace
from fractions import Fraction

from flint import fmpq, fmpq_poly

from prover.check.limits import MAX_POLYTOPE_WORK
from prover.check.polytope import polytope_work
from prover.exact.algebraic import RealAlgebraic, rational_between
from prover.exact.lineset import LineSet, Piece
from prover.exact.region import Interval
from prover.algebra.derive import derived_symbol
from prover.algebra.scheme import Laurent
from prover.methods.dgl.spectral import all_roots_in_unit_disk

from prover.methods.jsr.matrices import family, word_product_at, word_product_float
from prover.methods.jsr.polytope import PolytopeEvidence, PolytopeProof, norm_bound_at, prove_polytope
from prover.methods.jsr.polytope_search import (CandidatePolytope, as_rational, estimate_jsr, search_polytope,
                                                spectral_radius)
from prover.methods.jsr.products import Refutation, as_endpoint, refute_by_products


@dataclass
class ProvedInterval:
    """An open interval on which one polytope proves ``JSR < 1`` exactly."""

    interval: Interval
    candidate: CandidatePolytope
    proof: PolytopeProof
    target: tuple[fmpq, fmpq] | None


@dataclass
class GapDecision:
    """The three-way split of ``(lower, upper)`` (see module docstring).

    ``refutation.pieces`` are the refuted pieces with their words; ``proved``
    the intervals with their polytopes (they may overlap; ``proved_set`` is
    their union); ``undecided`` the pieces left.  ``attempts``
    logs every polytope tried (target, outcome, vertices, seconds)."""

    l: int
    lower: RealAlgebraic | None
    upper: RealAlgebraic | None
    gap: Fraction
    refutation: Refutation
    proved: list[ProvedInterval]
    proved_set: LineSet
    undecided: list[Piece]
    attempts: list[dict] = field(default_factory=list)
    elapsed: float = 0.0

    @property
    def refuted(self) -> list[tuple[Piece, str]]:
        return self.refutation.pieces


def _f(x: RealAlgebraic | None, default: float) -> float:
    return default if x is None else float(x)


def piece_length(p: Piece) -> float:
    """Float length (a stopping rule only)."""
    if p.lower is None or p.upper is None:
        return math.inf
    return float(p.upper) - float(p.lower)


def dyadic(x: float, resolution: float) -> fmpq:
    """A dyadic rational within ``resolution`` of ``x`` (heuristic targets only)."""
    bits = max(8, int(math.ceil(-math.log2(max(resolution, 1e-300)))) + 4)
    return fmpq(int(round(x * 2**bits)), 2**bits)


def _interval_lineset(iv: Interval) -> LineSet:
    return LineSet.open_interval(iv.lower, iv.upper)


def decide_gap(symbol: Laurent, l: int, lower=None, upper=None, gap=Fraction(1, 1000), max_length: int = 6,
               time_limit: float | None = None, *, eta: float = 0.5, theta: float = 0.5,
               search_length: int = 10, max_vertices: int = 300, max_polytopes: int = 500,
               log=None, arity: int = 2) -> GapDecision:
    """Refuted, proved and undecided pieces of ``(lower, upper)`` for ``C^l`` by the
    joint spectral radius of ``ΔD^l S`` (module docstring; m matrices for arity m):
    products up to ``max_length`` refute, then :func:`prove_gaps` attacks the rest."""
    t0 = time.perf_counter()
    lower, upper = as_endpoint(lower), as_endpoint(upper)
    refutation = refute_by_products(symbol, l, max_length, lower, upper, arity=arity)
    universe = LineSet.open_interval(lower, upper).minus(refutation.lineset)
    end = None if time_limit is None else t0 + time_limit
    proved, attempts = prove_gaps(symbol, l, universe, lower, upper, gap,
                                  should_stop=None if end is None else (lambda: time.perf_counter() > end),
                                  eta=eta, theta=theta, search_length=search_length, max_vertices=max_vertices,
                                  max_polytopes=max_polytopes, log=log, arity=arity)
    proved_set = LineSet.empty()
    for pi in proved:
        proved_set = proved_set.union(_interval_lineset(pi.interval))
    return _finish(l, lower, upper, gap, refutation, proved, proved_set, universe, attempts, t0)


def prove_gaps(symbol: Laurent, l: int, universe: LineSet, lower=None, upper=None, gap=Fraction(1, 1000), *,
               known: list[Interval] = (), should_stop=None, eta: float = 0.5, theta: float = 0.5,
               search_length: int = 10, max_vertices: int = 300, max_polytopes: int = 500,
               log=None, arity: int = 2) -> tuple[list[ProvedInterval], list[dict]]:
    """Polytopes for the pieces of ``universe`` (the part of ``(lower, upper)`` not
    refuted and not yet proved; ``known`` are intervals proved already, whose ends
    are *soft*) until every piece left is shorter than ``gap`` (float lengths: a
    stopping rule, not a claim), ``should_stop()`` says yes, ``max_polytopes``
    attempts are made, or no piece can be attacked any more.  Returns the proved
    intervals (each an exact consequence of its polytope) and the log of attempts.
    ``eta`` places ``λ`` between the JSR estimate and 1 (raised towards ``ETA_MAX`` per target after a
    polytope that does not close), ``theta`` is the initial
    fraction of the distance to a hard end covered by one target; ``log`` (a
    callable) receives one line per attempt; ``arity``: the scheme's m (m matrices)."""
    lower, upper = as_endpoint(lower), as_endpoint(upper)
    gap = Fraction(int(gap.p), int(gap.q)) if isinstance(gap, fmpq) else Fraction(gap)
    fam = family(symbol, l, arity)
    proved: list[ProvedInterval] = []
    proved_set = LineSet.empty()
    attempts: list[dict] = []
    thetas: dict[tuple, float] = {}
    etas: dict[tuple, float] = {}  # per key: eta raised after a polytope that did not close
    stuck: set[tuple] = set()
    soft = list(known)
    work = [0]  # the checker's MAX_POLYTOPE_WORK, summed over the proved polytopes

    def attempt(target, probe, eta=eta) -> ProvedInterval | None:
        t = time.perf_counter()
        entry = {"target": target, "value": probe, "eta": eta}
        try:
            if target is None:
                cand = search_polytope(symbol, l, None if fam.degree == 0 else probe, eta=eta, max_length=search_length,
                                       max_vertices=max_vertices, fam=fam, should_stop=should_stop)
            else:
                cand = search_polytope(symbol, l, interval=target, eta=eta, max_length=search_length,
                                       max_vertices=max_vertices, fam=fam, give_up_at=1.0, should_stop=should_stop)
            entry.update(vertices=len(cand.vertices), closed=cand.closed, lam=cand.lam, rho=cand.estimate.rho,
                         skipped=bool(cand.info.get("skipped") or cand.info.get("stopped")))
            result = None
            cost = polytope_work(fam.size, len(cand.vertices), [len(r.bases) for r in cand.bases.values()], fam.degree)
            if cand.closed and cand.lam < 1 and work[0] + cost > MAX_POLYTOPE_WORK:
                entry["error"] = f"the checker's work {work[0] + cost} would exceed MAX_POLYTOPE_WORK"
                work[0] = MAX_POLYTOPE_WORK + 1  # no further polytope fits
            elif cand.closed and cand.lam < 1:
                proof = prove_polytope(symbol, l, cand.vertices, cand.bases, lower, upper, probe, fam)
                if proof.interval is not None:
                    result = ProvedInterval(proof.interval, cand, proof, target)
                    work[0] += cost
        except (ValueError, ArithmeticError, ZeroDivisionError) as exc:  # a bad candidate proves nothing
            entry["error"] = f"{type(exc).__name__}: {exc}"
            result = None
        entry["proved"] = None if result is None else (result.interval.lower, result.interval.upper)
        entry["seconds"] = time.perf_counter() - t
        attempts.append(entry)
        if log is not None:
            log(_describe(entry))
        return result

    if fam.degree == 0:  # parameter-free: one polytope decides the whole range
        if not universe.is_empty():
            res = attempt(None, rational_between(lower, upper))
            if res is not None:
                proved.append(res)
        return proved, attempts

    while len(attempts) < max_polytopes:
        if (should_stop is not None and should_stop()) or work[0] > MAX_POLYTOPE_WORK:
            break
        pieces = [p for p in universe.minus(proved_set).pieces()
                  if piece_length(p) >= float(gap) and _key(p) not in stuck]
        if not pieces:
            break
        p = max(pieces, key=piece_length)
        target, key, first = _target(p, _touches(soft, p.lower, "upper"), _touches(soft, p.upper, "lower"),
                                     thetas, theta, _is(p.lower, lower), _is(p.upper, upper))
        e = etas.get(key, eta)
        res = attempt(target, (target[0] + target[1]) / 2, e)
        th = thetas.get(key, first)
        if res is None:
            last = attempts[-1]
            if last.get("closed") is False and "error" not in last and e < ETA_MAX and not last.get("skipped"):
                etas[key] = 1 - (1 - e) / 2  # the polytope did not close under the vertex cap: λ nearer 1
                continue
            thetas[key] = th / 2
            if thetas[key] < 1 / 64:
                stuck.add(_key(p))
            continue
        proved.append(res)
        soft.append(res.interval)
        proved_set = proved_set.union(_interval_lineset(res.interval))
        if key[0] in ("lo", "hi"):
            thetas[key] = min(0.8, th * 1.25) if th <= 1 else theta
    return proved, attempts


ETA_MAX = 0.875
"""After a polytope that does not close under the vertex cap, the next attempt at the same
target places ``λ`` nearer 1 (``1 − η`` halved while ``η < ETA_MAX``: 0.5, 0.75, 0.875) before the target shrinks:
near a refuted end the orbit at ``λ = (ρ̂ + 1)/2`` needs more vertices than the cap, one nearer 1
closes (the six-point scheme at l = 2 next to its product end ≈ 0.04472).  A search heuristic:
what a polytope proves stays exact."""


def _finish(l, lower, upper, gap, refutation, proved, proved_set, universe, attempts, t0) -> GapDecision:
    proved.sort(key=lambda pi: _f(pi.interval.lower, -math.inf))
    undecided = universe.minus(proved_set).pieces()
    return GapDecision(l, lower, upper, gap, refutation, proved, proved_set, undecided, attempts,
                       time.perf_counter() - t0)


def _key(p: Piece) -> tuple:
    return (None if p.lower is None else p.lower.decimal(30), None if p.upper is None else p.upper.decimal(30))


def _end_id(x: RealAlgebraic | None):
    return None if x is None else x.decimal(30)


def _touches(proved: list[Interval], x: RealAlgebraic | None, which: str) -> bool:
    """Whether ``x`` is the ``which`` end of a proved interval."""
    if x is None:
        return False
    for iv in proved:
        e = iv.upper if which == "upper" else iv.lower
        if e is not None and e == x:
            return True
    return False


def _is(x: RealAlgebraic | None, end: RealAlgebraic | None) -> bool:
    return x is not None and end is not None and x == end


def _target(p: Piece, soft_lo: bool, soft_hi: bool, thetas: dict, theta: float,
            range_lo: bool = False, range_hi: bool = False):
    """The target interval (rationals) for the next polytope in the piece, the key
    of its ``θ`` in ``thetas`` and that key's initial ``θ`` (heuristic).

    A *soft* end is the end of a proved interval; a *hard* end is refuted or an
    end of the range.  Soft–soft: the whole piece (overlapping both neighbours),
    after failures a part next to the lower end.  Soft–hard: from just inside the
    proved neighbour over ``θ`` of the distance to the hard end; when that end is
    an end of the range (not refuted) the first try reaches beyond it (``θ = 9/8``:
    the JSR may stay below 1 there).  Hard–hard: the middle ``θ`` of the piece."""
    A, B = p.lower, p.upper
    a = _f(A, -math.inf)
    b = _f(B, math.inf)
    if A is None and B is None:
        a, b = -1.0, 1.0
    elif A is None:
        a = b - max(1.0, abs(b))
    elif B is None:
        b = a + max(1.0, abs(a))
    L = b - a
    res = L / 2**12
    if soft_lo and soft_hi:
        key = ("mid", _end_id(A), _end_id(B))
        th = thetas.get(key, 1.0)
        if th >= 1:
            return (dyadic(a - L / 8, res), dyadic(b + L / 8, res)), key, 1.0
        return (dyadic(a - th * L / 8, res), dyadic(a + th * L, res)), key, 1.0
    if soft_lo:  # hard end above
        key, first = ("hi", _end_id(B)), 9 / 8 if range_hi else theta
        th = thetas.get(key, first)
        return (dyadic(a - min(th, 1) * L / 8, res), dyadic(a + th * L, res)), key, first
    if soft_hi:  # hard end below
        key, first = ("lo", _end_id(A)), 9 / 8 if range_lo else theta
        th = thetas.get(key, first)
        return (dyadic(b - th * L, res), dyadic(b + min(th, 1) * L / 8, res)), key, first
    key = ("both", _end_id(A), _end_id(B))
    th = thetas.get(key, theta)
    m = (a + b) / 2
    return (dyadic(m - th * L / 2, res), dyadic(m + th * L / 2, res)), key, theta


def _describe(e: dict) -> str:
    tgt = "value" if e["target"] is None else f"[{float(e['target'][0]):.9g}, {float(e['target'][1]):.9g}]"
    got = "nothing" if e["proved"] is None else \
        f"({_f(e['proved'][0], -math.inf):.9g}, {_f(e['proved'][1], math.inf):.9g})"
    return (f"polytope at {tgt}: {e.get('vertices', '?')} vertices, proved {got} "
            f"in {e['seconds']:.2f} s" + (f" ({e['error']})" if "error" in e else ""))


# -- the proof method of the registry ------------------------------------------------

def polytope_evidence(problem, facts) -> list[PolytopeEvidence]:
    """Invariant polytopes for the part of the problem's range that the necessary
    conditions do not refute and the methods before did not prove (``facts.failing``,
    ``facts.proved``), until every undecided piece is shorter than ``problem.gap``
    or ``problem.should_stop()`` (``gap == 0``: :data:`EXACT_FIRST_GAP`).  Only when the problem asks
    for a gap, and only where ``ΔDˡS`` exists identically (DGL88 (2.21), (4.22))."""
    if problem.gap is None or facts.conditions.status != "identically":
        return []
    if len(derived_symbol(problem.scheme.symbol, problem.smoothness, 1, problem.scheme.arity).coeffs) < 2:
        return []  # ΔDˡS has a one-coefficient symbol: 0 x 0 matrices, no polytope to build (chaikin at l = 2)
    universe = problem.universe().minus(facts.failing).minus(facts.proved)
    known = [Interval(p.lower, p.upper) for p in facts.proved.pieces() if not (p.lower_closed and p.upper_closed)]
    gap = EXACT_FIRST_GAP if problem.gap == 0 else problem.gap  # gap 0: the curve polytopes close the rest
    proved, attempts = prove_gaps(problem.scheme.symbol, problem.smoothness, universe, problem.lower, problem.upper,
                                  gap, known=known, should_stop=problem.should_stop, log=problem.log,
                                  arity=problem.scheme.arity)
    facts.attempts.extend(attempts)
    out = []
    for pi in sorted(proved, key=lambda pi: _f(pi.interval.lower, -math.inf)):
        pf = pi.proof
        out.append(PolytopeEvidence(replace(pf, interval=short_inside(pf.interval, problem.lower, problem.upper))))
    return out


EXACT_FIRST_GAP = Fraction(1, 100)
"""With ``gap = 0`` (``--gap 0``) the fixed polytopes refine to this gap first; the curve polytopes
(:mod:`prover.methods.jsr.curve_polytope`, the next method of the registry) attack what is left."""

SHRINK = Fraction(1, 10**6)
"""A polytope's interval is claimed a little inside its exact region (by this fraction of
its width): its ends, roots of ``Σ±c_k = 1`` with long coefficients, become short rationals."""


def short_inside(iv: Interval, lower, upper) -> Interval:
    """``iv`` with each finite end that is not an end of the range replaced by the simplest
    rational inside it within ``SHRINK`` of the width (exact; the checker only needs the
    claimed interval to lie in the verified region)."""
    if iv.lower is None or iv.upper is None:
        return iv
    width = Fraction(float(iv.upper) - float(iv.lower)) * SHRINK
    d = fmpq(width.numerator, width.denominator)
    if d <= 0:
        return iv
    lo, hi = iv.lower.copy(), iv.upper.copy()
    for x in (lo, hi):
        while not x.is_rational() and x.hi - x.lo > d / 4:
            x.bisect()
    if not (lower is not None and lo == lower):
        ub = lo.rational() if lo.is_rational() else lo.hi
        lo = RealAlgebraic.from_rational(rational_between(lo, RealAlgebraic.from_rational(ub + d)))
    if not (upper is not None and hi == upper):
        lb = hi.rational() if hi.is_rational() else hi.lo
        hi = RealAlgebraic.from_rational(rational_between(RealAlgebraic.from_rational(lb - d), hi))
    return Interval(lo, hi) if lo < hi else iv


# -- Hölder brackets (JSR.md §4) ---------------------------------------------------------

@dataclass
class HolderBound:
    """``JSR(T_0, …, T_{m−1}) ≤ lam`` at ``value``: every pair has ``Σ|c_k| ≤ bound ≤ lam``
    (exact), so the Hölder regularity is ``≥ l − log_m lam`` (m the arity)."""

    l: int
    value: fmpq | None
    lam: fmpq
    bound: fmpq
    candidate: CandidatePolytope
    arity: int = 2

    @property
    def regularity(self) -> float:
        """``l − log_m lam`` (a float of an exact bound; round down when reporting)."""
        return self.l - math.log(float(self.lam), self.arity)


@dataclass
class ProductBound:
    """``ρ(P(word)) ≥ mu^k`` at ``value`` (exact Schur–Cohn), ``k = len(word)``: so
    ``JSR(T_0, …, T_{m−1}) ≥ mu`` for the matrices of ``ΔDˡS``."""

    l: int
    value: fmpq | None
    word: str
    mu: fmpq
    arity: int = 2


def holder_lower_bound(symbol: Laurent, l: int, value=None, *, delta: float = 1e-5, max_length: int = 10,
                       max_vertices: int = 400, tries: int = 6, arity: int = 2,
                       should_stop=None) -> HolderBound | None:
    """A rational ``λ`` with an exact polytope proof of ``JSR(T(value)) ≤ λ``.

    The search uses ``λ_float = ρ̂(1 + delta)`` (``delta`` multiplied by 8 after a
    failure, ``tries`` times); the returned ``lam`` is the exact bound
    ``max Σ|c_k|`` rounded up to a short dyadic rational.  None if every try fails.
    ``arity``: the scheme's m (m matrices); ``should_stop()`` (a deadline) ends the search: None."""
    fam = family(symbol, l, arity)
    v = as_rational(value)
    est = estimate_jsr(fam.floats(0.0 if v is None else float(v)), max_length)
    d = delta
    for _ in range(tries):
        if should_stop is not None and should_stop():
            return None
        cand = search_polytope(symbol, l, v, lam=est.rho * (1 + d), max_length=max_length,
                               max_vertices=max_vertices, fam=fam, arity=arity, should_stop=should_stop)
        if cand.closed:
            bound = norm_bound_at(symbol, l, cand.vertices, cand.bases, v, fam)
            lam = _round_up(bound, d)
            return HolderBound(l, v, lam, bound, cand, arity)
        d *= 8
    return None


def _round_up(x: fmpq, delta: float) -> fmpq:
    """A dyadic rational ``≥ x`` within about ``x·delta/100`` (``x`` itself when its
    denominator is no longer, e.g. ``1/3`` for a ternary B-spline)."""
    bits = max(8, int(math.ceil(-math.log2(max(float(x) * delta / 100, 1e-300)))))
    if x.q <= 2**bits:
        return x
    return fmpq(-((-x.p * 2**bits) // x.q), 2**bits)


def spectral_radius_at_least(chi: fmpq_poly, m: fmpq) -> bool:
    """``ρ ≥ m > 0`` for the roots of ``chi``, exactly: not all roots of ``χ(mλ)``
    in the open unit disk (Schur–Cohn)."""
    cs = chi.coeffs()
    return not all_roots_in_unit_disk(fmpq_poly([c * m**k for k, c in enumerate(cs)]))


def product_lower_bound(symbol: Laurent, l: int, value=None, *, max_length: int = 10,
                        arity: int = 2) -> ProductBound:
    """The largest verified rational ``μ`` with ``ρ(P)^{1/k} ≥ μ`` for the best product
    ``P`` up to ``max_length``, in a canonical form decided exactly: for each word the float
    estimate ties (:func:`estimate_jsr`), ``μ`` is the larger of the simple rationals just
    at or below its float estimate (continued-fraction convergents with denominator
    ``≤ 2^12``, e.g. ``1/3`` for a ternary B-spline) that pass, and the exact
    ``⌊ρ(P)^{1/k} 2^40⌋ / 2^40`` (found by exact bisection from the float guess); the word
    with the largest ``μ`` wins (ties: the first of ``ties``).  So the certificate's word
    and ``μ`` do not depend on the last bits of the floats.  ``arity``: the scheme's m."""
    fam = family(symbol, l, arity)
    v = as_rational(value)
    mats_f = fam.floats(0.0 if v is None else float(v))
    est = estimate_jsr(mats_f, max_length)
    at = fam.at(fmpq(0) if v is None else v)
    best_word, best = est.word, fmpq(0)
    for word in est.ties or (est.word,):
        rho = spectral_radius(word_product_float(mats_f, word)) ** (1.0 / len(word))
        mu = word_lower_bound(word_product_at(at, word).charpoly(), len(word), rho)
        if mu > best:
            best_word, best = word, mu
    return ProductBound(l, v, best_word, best, arity)


def word_lower_bound(chi: fmpq_poly, k: int, guess: float, bits: int = 40) -> fmpq:
    """The canonical ``μ ≤ ρ^{1/k}`` (``ρ`` the spectral radius of the roots of ``chi``) of
    :func:`product_lower_bound`: the largest of ``⌊ρ^{1/k} 2^bits⌋ / 2^bits`` and the passing
    convergents (denominator ``≤ 2^12``) of the float ``guess``; 0 when ``ρ = 0``.  Each
    comparison is Schur–Cohn (exact); the float only says where to start."""
    def holds(mu: fmpq) -> bool:
        return mu <= 0 or spectral_radius_at_least(chi, mu**k)

    step = fmpq(1, 2**bits)
    lo = fmpq(max(int(math.floor(guess * 2**bits)), 0), 2**bits)
    width = step
    while not holds(lo):  # exponential search downwards, then upwards, on the grid 2^-bits
        lo = max(lo - width, fmpq(0))
        width *= 2
    hi, width = lo + step, step
    while holds(hi):
        lo, hi = hi, hi + width
        width *= 2
    while hi - lo > step:  # holds(lo), not holds(hi), both on the grid
        mid = fmpq(((lo + hi) / 2 * 2**bits).floor(), 2**bits)
        lo, hi = (mid, hi) if holds(mid) else (lo, mid)
    best = lo
    for den in (2**e for e in range(2, 13, 2)):
        f = Fraction(guess).limit_denominator(den)
        c = fmpq(f.numerator, f.denominator)
        if c > best and holds(c):
            best = c
    return best

