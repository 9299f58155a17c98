"""Certified Hölder brackets of a scheme's limit functions (JSR.md §4).

For a scheme of arity m (binary: m = 2, ``σ_2 = 1+z``), with ``α(1) = m`` and
``σ_m^{l+1} | α`` and ``ρ_l = JSR(T_0, …, T_{m−1})`` for the matrices of ``T = ΔDˡS``:
if ``ρ_l < 1`` the scheme is ``Cˡ`` and the l-th derivative of its limits is Hölder
continuous with exponent ``−log_m ρ_l`` when that is at most 1 (Daubechies–Lagarias,
SIAM J. Math. Anal. 23 (1992); Rioul, SIAM J. Math. Anal. 23 (1992); for arity m the
m-adic dilation, JSR.md §5), so the Hölder regularity is at least
``min(l − log_m ρ_l, l + 1)``.

* **Lower end (proved).**  A polytope norm with ``‖T_i‖_K ≤ λ`` gives ``ρ_l ≤ λ``
  (:mod:`prover.methods.jsr.polytope`).  At one value: ``Σ_k |c_k| ≤ λ`` exactly for
  every (matrix, vertex) pair.  On a parameter piece ``[a, b]``: each coordinate
  ``c_k(w)`` is a polynomial, ``|c_k(w)| ≤ max_m |b_m(c_k)|`` for its Bernstein
  coefficients on ``[a, b]``, so ``λ = max Σ_k max_m |b_m(c_k)|`` bounds ``ρ_l`` on the
  whole piece.
* **Upper end (proved under a hypothesis).**  Let ``K`` be the exact order of the sum
  rules at the value (``σ_m^K | α``, ``σ_m^{K+1} ∤ α``).  When the integer shifts of the
  basic limit function are stable, its Hölder regularity is exactly
  ``K − 1 − log_m ρ_{K−1}`` (same references; Rioul 1992 for binary schemes), so a
  product of the matrices of ``ΔD^{K−1} S`` with ``ρ(P) ≥ μ^k`` gives the upper end
  ``K − 1 − log_m μ``.  The matrices of ``ΔDˡS`` for ``l < K − 1`` must not be used: their
  symbol keeps the factor ``σ_m^{K−1−l}``, so they also carry the eigenvalues
  ``m^{−1}, …, m^{−(K−1−l)}`` of polynomial generation (``ρ_l = max(ρ_{l+1}/m, 1/m)``),
  and a product reaching ``1/m`` bounds nothing (for dd-4 at ``l = 0`` it would "prove"
  regularity ≤ 1; the value is 2).  ``K`` is computed at the value, so it may exceed
  the identical order (the 4-point scheme: ``K = 4`` at ``ω = 1/16`` only).  The
  hypothesis checked here: the scheme is *interpolatory* (rule 0 is
  ``f_{mi} = f_{i+s}``), so the basic limit function ``φ`` (continuous, since the lower
  end proves ``Cˡ``) has ``φ(k) = δ_{k,0}`` and its shifts are linearly independent.
  Otherwise the upper end is not given.

Decimals are rounded outward (arb, then exact rationals); which polytopes and
products to try is decided in floating point.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

from flint import arb, ctx, fmpq, fmpq_poly

from prover.algebra.bernstein2 import transform
from prover.algebra.derive import one_plus_z_multiplicity
from prover.algebra.scheme import Scheme
from prover.check.limits import MAX_POLYTOPE_WORK, MAX_RATIONAL_LENGTH
from prover.check.polytope import polytope_work
from prover.errors import SchemeError
from prover.methods.jsr.decide import holder_lower_bound, product_lower_bound, spectral_radius_at_least
from prover.methods.jsr.extremal import extremal_polytope
from prover.methods.jsr.extremal_field import FieldPolytope, NoExact, field_polytope
from prover.methods.jsr.matrices import family, word_product_at
from prover.methods.jsr.polytope import BasisCache, column, representation_polys
from prover.methods.jsr.polytope_search import as_rational, estimate_jsr, search_polytope

__all__ = ["HolderPiece", "UpperEnd", "AlgebraicExact", "algebraic_exact", "interpolatory", "upper_end", "exact_piece", "bracket_at", "band", "DIGITS",
           "regularity_lower", "regularity_upper"]

DIGITS = 6  # decimals of the printed bracket (rounded outward)


def interpolatory(scheme: Scheme) -> bool:
    """Rule 0 keeps the old points: ``f_{mi} = f_{i+s}`` identically (the even rule when m = 2)."""
    even = scheme.rules()[0]
    nonzero = [c for c in even if not c.is_zero()]
    return len(nonzero) == 1 and nonzero[0] == fmpq_poly([1])


def _log_bound(l: int, x: fmpq, m: int) -> arb:
    with ctx.workprec(200):  # local: the global arb precision is left as it is
        return arb(l) - arb(x).log() / arb(m).log()


def _round(x: arb, up: bool) -> Fraction:
    """An outward rounding of the ball ``x`` to ``DIGITS`` decimals: ``v ≥ x`` (``up``) or
    ``v ≤ x``, decided by arb comparisons (true for every point of the ball)."""
    scale = 10**DIGITS
    v = Fraction(math.ceil(float(x.mid()) * scale) if up else math.floor(float(x.mid()) * scale), scale)
    step = Fraction(1, scale) if up else -Fraction(1, scale)
    with ctx.workprec(200):
        while not ((arb(fmpq(v.numerator, v.denominator)) >= x) if up else (arb(fmpq(v.numerator, v.denominator)) <= x)):
            v += step
    return v


def _power_of(n: int, m: int) -> int | None:
    """``e`` with ``n = m^e`` (``n ≥ 1``), else None."""
    e = 0
    while n % m == 0:
        n, e = n // m, e + 1
    return e if n == 1 else None


def _exact_log(x: fmpq, m: int) -> int | None:
    """``log_m x`` when ``x`` is an integer power of ``m`` (then the bound is exact), else None."""
    p, q = int(x.p), int(x.q)
    if p == 1:
        return None if (e := _power_of(q, m)) is None else -e
    return _power_of(p, m) if q == 1 and p > 0 else None


def regularity_lower(l: int, lam: fmpq, m: int = 2) -> Fraction:
    """``min(l − log_m λ, l + 1)`` rounded down to ``DIGITS`` decimals (rigorous)."""
    e = _exact_log(lam, m)
    low = Fraction(l - e) if e is not None else _round(_log_bound(l, lam, m), up=False)
    return min(low, Fraction(l + 1))


def regularity_upper(l: int, mu: fmpq, m: int = 2) -> Fraction:
    """``l − log_m μ`` rounded up to ``DIGITS`` decimals (rigorous)."""
    e = _exact_log(mu, m)
    return Fraction(l - e) if e is not None else _round(_log_bound(l, mu, m), up=True)


@dataclass(frozen=True)
class UpperEnd:
    """``ρ(P(word)) ≥ mu^{|word|}`` for the matrices of ``ΔD^{top} S`` at the value, ``top = K − 1``
    with ``K`` the exact order of the sum rules there: the regularity is at most ``upper``."""

    top: int
    word: str
    mu: fmpq
    upper: Fraction


def upper_end(scheme: Scheme, value: fmpq | None) -> UpperEnd | None:
    """The upper end at ``value`` (None: a scheme without parameter), or None when the scheme
    is not interpolatory, ``ΔD^{K−1} S`` has no matrices or no product bound was found."""
    if not interpolatory(scheme):
        return None
    at_value = scheme if value is None else scheme.at(value)
    top = one_plus_z_multiplicity(at_value) - 1
    if top < 0:
        return None
    try:
        product = product_lower_bound(at_value.symbol, top, None, arity=scheme.arity)
    except SchemeError:  # a one-coefficient ΔD^{K−1} S (the linear B-spline): no matrices
        return None
    if not product.mu > 0:
        return None
    return UpperEnd(top, product.word, product.mu, regularity_upper(top, product.mu, scheme.arity))


@dataclass
class HolderPiece:
    """A certified bracket on the parameter piece ``[a, b]`` (both None: at a value or for a
    scheme without parameter): ``ρ_l ≤ lam`` on the piece by the polytope (``vertices``,
    ``bases``), and at ``value`` (the piece's midpoint) the upper end ``end`` (or None)."""

    a: fmpq | None
    b: fmpq | None
    value: fmpq | None
    lam: fmpq
    vertices: list
    bases: dict
    end: UpperEnd | None
    lower: Fraction
    smoothness: int = 0             # the l of ΔDˡS whose polytope gives ``lower``
    exact: bool = False             # ``lam = ρ_l`` and ``lam·m^{top−l} = end.mu``, ``lam ≥ 1/m``: the
    #                                 regularity is ``l − log_m lam`` exactly (:func:`exact_piece`)
    algebraic: "AlgebraicExact | None" = None  # an irrational exact value (:func:`algebraic_exact`)
    why_not_exact: str | None = None          # why :func:`algebraic_exact` found none (when it was tried)

    exact_upper: Fraction | None = None       # with ``algebraic``: the upper decimal of ``l − log_m μ`` itself

    @property
    def upper(self) -> Fraction | None:
        if self.exact_upper is not None:
            return self.exact_upper
        return None if self.end is None else self.end.upper


def bernstein_coefficients(p: fmpq_poly, a: fmpq, b: fmpq, d: int) -> list[fmpq]:
    """``b_0..b_d`` with ``p(a + (b−a)t) = Σ_m C(d,m) t^m (1−t)^{d−m} b_m`` (``deg p ≤ d``)."""
    A = transform(fmpq(a), fmpq(b), d)  # the one-variable case of algebra/bernstein2
    cs = [fmpq(c) for c in p.coeffs()] + [fmpq(0)] * (d + 1)
    return [sum((A[m][e] * cs[e] for e in range(d + 1)), fmpq(0)) for m in range(d + 1)]


def piece_bound(symbol, l: int, vertices, bases, a: fmpq, b: fmpq, fam=None) -> fmpq:
    """An exact ``λ`` with ``Σ_k |c_k(w)| ≤ λ`` for every pair and every ``w ∈ [a, b]``, so
    ``ρ_l ≤ λ`` on the piece.  A Bernstein pair on ``[a, b]`` has ``c(w) = Σ_m β_m(w) c_m``
    with ``β_m ≥ 0``, ``Σ β_m = 1``: its bound is ``max_m Σ_k |c_{m,k}|``; a one-basis pair
    has polynomial ``c_k`` of degree ``≤ d``: with their Bernstein coefficients
    ``c_k = Σ_m β_m b_m(c_k)`` the same convexity gives ``max_m Σ_k |b_m(c_k)|``."""
    fam = fam or family(symbol, l)  # binary unless the caller passes the m-ary family
    cache = BasisCache(vertices)
    best = fmpq(0)
    for (i, j), rep in bases.items():
        if rep.bernstein is not None:
            if tuple(rep.bernstein) != (a, b):
                raise ValueError("a Bernstein pair on another interval")
            v = column(vertices[j])
            for B, basis in zip(fam.bernstein(a, b)[i], rep.bases):
                c = cache.inverse(basis) * (B * v)
                best = max(best, sum((abs(c[r, 0]) for r in range(c.nrows())), fmpq(0)))
        else:
            cs = representation_polys(fam, cache, i, j, rep)
            d = max([c.degree() for c in cs.values()] + [0])
            coeffs = [bernstein_coefficients(c, a, b, d) for c in cs.values()]
            best = max([best] + [sum((abs(bc[m]) for bc in coeffs), fmpq(0)) for m in range(d + 1)])
    return best


def _tidy_up(x: fmpq, rel: float) -> fmpq:
    """A short dyadic rational ``≥ x`` within about ``x·rel`` (``x`` itself when its
    denominator is no longer)."""
    bits = max(8, int(math.ceil(-math.log2(max(float(x) * rel, 1e-300)))))
    if x.q <= 2**bits:
        return x
    return fmpq(-((-x.p * 2**bits) // x.q), 2**bits)


def exact_piece(scheme: Scheme, l: int, value: fmpq | None, end: UpperEnd | None,
                should_stop=None) -> HolderPiece | None:
    """The piece at ``value`` from an exactly invariant polytope (:mod:`prover.methods.jsr.extremal`:
    ``ρ_l = λ`` exactly, so ``lam = λ``), or None when there is none with ``λ < 1``.  It is *exact*
    when also ``λ ≥ 1/m`` (no cap at ``l + 1``) and ``ρ(P) ≥ μ^k`` holds for ``μ = λ·m^{top−l}`` and a
    product ``P`` of the matrices of ``ΔD^{top} S`` (decided by Schur–Cohn; the upper end is then
    ``top − log_m μ = l − log_m λ``, the lower end's value): the regularity is ``l − log_m λ``."""

    m = scheme.arity
    fam = family(scheme.symbol, l, m)
    try:
        ext = extremal_polytope(fam, value, should_stop=should_stop)
    except (ValueError, ArithmeticError):
        ext = None
    if ext is None or not ext.rho < 1:
        return None
    if (polytope_work(fam.size, len(ext.vertices), [1] * len(ext.bases), fam.degree) > MAX_POLYTOPE_WORK // 2
            or any(len(str(x)) > MAX_RATIONAL_LENGTH // 4 for v in ext.vertices for x in v)):
        return None  # more than the checker's limits allow beside the product: the float search's polytope
    exact = False
    if end is not None and ext.rho >= fmpq(1, m) and end.top >= l:
        mu = ext.rho * fmpq(m) ** (end.top - l)
        if end.mu == mu:
            exact = True
        else:  # the canonical μ of the product search fell short of ρ(P)^{1/k}: try μ itself
            at_value = scheme if value is None else scheme.at(value)
            mats = family(at_value.symbol, end.top, m).at(fmpq(0))
            for word in dict.fromkeys((end.word, ext.word)):
                if spectral_radius_at_least(word_product_at(mats, word).charpoly(), mu ** len(word)):
                    end = UpperEnd(end.top, word, mu, regularity_upper(end.top, mu, m))
                    exact = True
                    break
    return HolderPiece(None, None, value, ext.rho, ext.vertices, ext.bases, end, regularity_lower(l, ext.rho, m), l,
                       exact)


@dataclass(frozen=True)
class AlgebraicExact:
    """``ρ_l = μ`` exactly at the value, ``μ`` irrational, ``1/m ≤ μ < 1``: the polytope ``closure`` (over
    ``Q(μ)``, :mod:`prover.methods.jsr.extremal_field`) gives ``ρ_l ≤ μ``, and ``χ_{P(top_word)}`` of the
    matrices of ``ΔD^{top} S`` vanishes at ``top_sign·(μ m^{top−l})^{|top_word|}`` (``ρ_top ≥ μ m^{top−l}``):
    with the stability hypothesis the regularity is ``l − log_m μ`` exactly."""

    closure: FieldPolytope
    top: int
    top_word: str
    top_sign: int


def algebraic_exact(scheme: Scheme, l: int, value: fmpq | None, top: int, should_stop=None,
                    max_length: int = 10) -> AlgebraicExact | NoExact:
    """The irrational exact value at ``value`` (see :class:`AlgebraicExact`), or why not."""
    m = scheme.arity
    v = fmpq(0) if value is None else fmpq(value)
    fam = family(scheme.symbol, l, m)
    try:
        fp = field_polytope(fam.at(v), max_length=max_length, should_stop=should_stop)
    except (ValueError, ArithmeticError) as e:
        return NoExact(f"the number-field polytope failed: {e}")
    if isinstance(fp, NoExact):
        return fp
    if fp.mu.compare_rational(fmpq(1)) >= 0 or fp.mu.compare_rational(fmpq(1, m)) < 0:
        return NoExact(f"rho_{l} = {float(fp.mu):.10g} is not in [1/{m}, 1)", fp.word)
    at_value = scheme if value is None else scheme.at(value)
    mats = family(at_value.symbol, top, m).at(fmpq(0))
    K = fp.field
    target = K.gen * fmpq(m) ** (top - l)
    for word in dict.fromkeys((fp.word, fp.cycle)):
        chi = word_product_at(mats, word).charpoly()
        t = target ** len(word)
        for sign in (1, -1):
            acc = K(0)
            for c in reversed(chi.coeffs()):
                acc = acc * (t * sign) + fmpq(c)
            if acc.is_zero():
                return AlgebraicExact(fp, top, word, sign)
    return NoExact(f"no product of the matrices of ΔD^{top}S reaches {float(fp.mu):.10g}·{m}^{top - l}", fp.word)


def bracket_at(scheme: Scheme, l: int, value: fmpq | None = None, tolerance: Fraction = Fraction(1, 1000),
               tries: int = 4, should_stop=None) -> HolderPiece | None:
    """A certified bracket at ``value`` (None: a scheme without parameter): the exact piece when
    :func:`exact_piece` finds one, else narrowed until its width is at most ``tolerance`` (when the
    upper end exists), ``tries`` are used or ``should_stop()`` (a deadline) says yes.

    When the float JSR estimate of ``ΔDˡS`` is the generation eigenvalue ``1/m`` (``l`` below the
    smoothness: the family is reducible, ``ρ_l = max(ρ_{l+1}/m, 1/m)``) a polytope for
    ``λ = ρ̂(1 + δ)`` closes only slowly as ``δ → 0``, and the lower end cannot pass ``l + 1``
    anyway: then, unless the upper end is within ``tolerance`` of ``l + 1`` (dd-4 at ``l = 1``),
    ``δ = 1/20, 1/100`` only, coarse to fine (a heuristic choice of what to try; whatever closes
    is verified exactly)."""
    m = scheme.arity
    end = upper_end(scheme, value)
    exact = exact_piece(scheme, l, value, end, should_stop)
    if exact is not None:
        return exact
    algebraic, why_not_exact = None, []
    if end is not None and end.top >= l:  # the upper end's hypothesis holds: try an irrational exact value
        found = algebraic_exact(scheme, l, value, end.top, should_stop)
        if isinstance(found, AlgebraicExact):
            algebraic = found
            tries = 1  # the bracket beside the exact value need not be narrow
        else:
            why_not_exact.append(found.reason)
    upper = None if end is None else end.upper
    rho = estimate_jsr(family(scheme.symbol, l, m).floats(0.0 if value is None else float(value)), 8).rho
    unreachable = upper is None or upper > l + 1 + tolerance  # the ceiling l + 1 keeps the width above tolerance
    coarse = rho <= (1 + 1e-9) / m and unreachable
    schedule = (0.05, 0.01) if coarse else tuple(1e-4 / 30**k for k in range(tries))
    best = None
    for delta in schedule:
        if should_stop is not None and should_stop():
            break
        try:
            hb = holder_lower_bound(scheme.symbol, l, value, delta=delta, arity=m, should_stop=should_stop)
        except (ValueError, ArithmeticError):  # the float search found no spanning polytope
            hb = None
        if hb is not None and hb.lam < 1:
            lower = regularity_lower(l, hb.lam, m)
            best = HolderPiece(None, None, value, hb.lam, hb.candidate.vertices, hb.candidate.bases, end, lower, l,
                               algebraic=algebraic)
            if upper is None or upper - lower <= tolerance:
                break
    if best is not None and best.algebraic is None and why_not_exact:
        best.why_not_exact = why_not_exact[0]
    if best is not None and best.algebraic is not None:  # the decimals of l − log_m μ itself (the checker verifies
        best.lower, best.exact_upper = algebraic_bounds(l, best.algebraic.closure.mu, m)  # them against μ)
    return best


def algebraic_bounds(l: int, mu, m: int) -> tuple[Fraction, Fraction]:
    """``l − log_m μ`` rounded down and up to ``DIGITS`` decimals (rigorous: arb on a ball holding μ)."""
    a = mu.copy()
    a.refine_to(fmpq(1, 2**160))
    with ctx.workprec(256):
        x = arb(l) - arb(a.lo).union(arb(a.hi)).log() / arb(m).log()
    return _round(x, up=False), _round(x, up=True)


def band(scheme: Scheme, l: int | None, lo: Fraction, hi: Fraction, pieces: int = 8,
         tolerance: Fraction = Fraction(1, 100), should_stop=None, tick=None) -> list[HolderPiece]:
    """Certified lower ends on ``pieces`` equal pieces of ``[lo, hi]`` (each valid for every
    parameter in its piece) and a bracket at each piece's midpoint; pieces where no polytope
    closes (the JSR reaches 1, or the search fails) are left out.  ``l`` None: the smoothness
    is chosen per piece (:func:`default_smoothness` at its midpoint, then one less if that
    fails; a heuristic choice, each piece states its ``l``), so that a piece where the scheme is
    ``C²`` is bounded with ``ΔD²S`` and not capped at ``l + 1`` by a smaller ``l``."""
    m = scheme.arity
    top = one_plus_z_multiplicity(scheme) - 1
    families: dict[int, object] = {}
    out = []
    for k in range(pieces):
        if should_stop is not None and should_stop():  # a deadline: the pieces certified so far
            break
        a = as_rational(lo) + (as_rational(hi) - as_rational(lo)) * fmpq(k, pieces)
        b = as_rational(lo) + (as_rational(hi) - as_rational(lo)) * fmpq(k + 1, pieces)
        mid = (a + b) / 2
        if l is None:
            first = default_smoothness(scheme, top, mid)
            tries = [first] + ([first - 1] if first > 0 else [])
        else:
            tries = [l]
        for lk in tries:
            if lk not in families:
                families[lk] = family(scheme.symbol, lk, m)
            piece = _piece(scheme, lk, families[lk], a, b, should_stop)
            if piece is not None:
                out.append(piece)
                break
        if tick is not None:
            tick(1)
    return out


def _piece(scheme: Scheme, l: int, fam, a: fmpq, b: fmpq, should_stop=None) -> HolderPiece | None:
    """The certified lower end of ``ΔDˡS`` on ``[a, b]`` and the upper end at its midpoint, or None."""
    m = scheme.arity
    cand = None
    for eta in (0.05, 0.25):  # λ = ρ̂ + eta (1 − ρ̂), ρ̂ the largest estimate over the piece
        try:
            cand = search_polytope(scheme.symbol, l, interval=(a, b), eta=eta, fam=fam, give_up_at=1.0, arity=m,
                                   should_stop=should_stop)
        except (ValueError, ArithmeticError):
            cand = None
        if cand is not None and cand.closed:
            break
    if cand is None or not cand.closed:
        return None
    try:
        lam = _tidy_up(piece_bound(scheme.symbol, l, cand.vertices, cand.bases, a, b, fam), 1e-6)
    except (ValueError, ArithmeticError):
        return None
    if not lam < 1:  # the theorem needs rho_l < 1 on the piece
        return None
    mid = (a + b) / 2
    return HolderPiece(a, b, mid, lam, cand.vertices, cand.bases, upper_end(scheme, mid),
                       regularity_lower(l, lam, m), l)


def default_smoothness(scheme: Scheme, top: int, value=None) -> int:
    """The ``l`` whose ``ρ_l`` should lie in ``[1/2, 1)`` (float estimate at the largest ``l ≤ top``
    whose ``ΔDˡS`` has matrices; ``ρ_{l-1} = m ρ_l`` for the difference schemes): a heuristic
    choice only — the certificate states and the checker verifies whatever ``l`` is used."""
    m = scheme.arity
    for l in range(top, -1, -1):
        try:
            fam = family(scheme.symbol, l, m)
        except SchemeError:  # a one-coefficient ΔDˡS has no matrices
            continue
        if fam.size == 0:
            continue
        rho = estimate_jsr(fam.floats(0.0 if value is None else float(value)), 8).rho
        if rho <= 0:
            return l
        return max(0, min(l, math.ceil(l - math.log(rho, m) - 1e-9) - 1))
    return 0


round_outward = _round
"""Public name of :func:`_round` (the outward rounding of a ball to ``DIGITS`` decimals)."""
band_piece = _piece
"""Public name of :func:`_piece` (the certified lower end on a piece, the upper end at its midpoint)."""
