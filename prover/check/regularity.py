"""The checker of ``prover-regularity-certificate`` (docs/certificate-format.md, "Regularity certificates").

Re-derives from ``scheme`` (arity m, ``scheme.arity``) the m matrices ``T_0, …, T_{m−1}`` of ``ΔD^l S``
(:mod:`prover.check.jsr_matrices`) and, for every piece of the claim:

* ``holder-polytope``: the vertices span; each (matrix, vertex) pair's coordinates
  ``c(w)`` with ``Σ_k c_k v_k = T_i v_j`` identically (:func:`prover.check.polytope.representation`);
  at a value ``Σ_k |c_k| ≤ λ``; on a piece ``[a, b]`` the Bernstein coefficients
  ``b_m(c_k)`` of degree ``d`` (at least the matrices' degree) on ``[a, b]`` have
  ``Σ_k |b_m(c_k)| ≤ λ`` for every ``m`` (then ``Σ_k |c_k(w)| ≤ λ`` on ``[a, b]``, by
  convexity).  So ``‖T_i(w)‖_K ≤ λ`` and ``ρ_l ≤ λ`` there;
* ``holder-product`` (only for a piece with an upper end): at the piece's value ``v`` the checker
  computes the exact order ``K`` of the sum rules of ``α(z; v)`` (``σ_m^K | α``, ``σ_m^{K+1} ∤ α``),
  builds the matrices of ``ΔD^{K−1} S`` at ``v`` and decides ``ρ(P(word)) ≥ μ^k`` (Schur–Cohn on
  ``χ(μ^k x)``), so ``ρ_{K−1}(v) ≥ μ``.  The matrices of ``ΔD^l S`` for ``l < K − 1`` are not used:
  they also carry the eigenvalues ``m^{−1}, …, m^{−(K−1−l)}`` of polynomial generation (the
  factor ``σ_m^{K−1−l}`` left in their symbol), which say nothing about the smoothness;
* the decimals: ``lower ≤ min(l − log_m λ, l + 1)`` and ``upper ≥ (K − 1) − log_m μ``, decided with arb
  balls (a comparison a ball cannot decide rejects), and ``lower ≤ upper``;
* ``exact`` (optional, only with an upper end): ``{smoothness: l, rho: λ}`` with ``λ`` the polytope's,
  ``λ ≥ 1/m`` and ``λ·m^{(K−1)−l} = μ`` exactly, so both ends are ``l − log_m λ``: the regularity;
* ``upper`` is given only when the scheme is interpolatory (rule 0 is ``f_{mi} = f_{i+s}``),
  the stability hypothesis of the theorem, which the checker decides from the coefficients.

* ``holder-curve`` (version 4, a *function piece* ``{"function": {"product", "top_word"}}``): the item is a
  ``curve-polytope`` (:func:`prover.check.curve_polytope.curve_interval`: ``F | χ`` of every start, the boxes
  enclose a unique branch ``μ(w)`` and prove the polytope on them, so ``ρ_l(w) = μ(w)``) whose boxes cover
  exactly ``[lower_end, upper_end]`` with ``1/m ≤ m1`` and ``m2 < 1`` on every box; the scheme is
  interpolatory; the sum rules have the identical order ``K`` at every value of the closed piece (no root
  there of the remainders of ``σ_m^{K+1}``); ``F`` divides ``det((m^{K−1−l} μ)^q I − P(top_word))`` for the
  matrices of ``ΔD^{K−1}S`` over Q[w, μ] (so ``ρ_{K−1}(w) ≥ m^{K−1−l} μ(w)``).  Both ends of the theorem are
  then ``l − log_m μ(w)``: the regularity is exactly that function on the piece; ``lower``/``upper`` bound
  its range (``l − log_m`` of the largest ``m2`` and of the smallest ``m1``);
* point pieces (version 4): ``lower_end = upper_end = value``, the bracket at that value (a value where the
  order of the sum rules jumps, e.g. the 4-point scheme at ω = 1/16);
* ``claim.breakpoints`` (version 4): between two function pieces, a real algebraic number ``at`` where
  either the sum-rule order jumps (its minimal polynomial divides the gcd of the remainders), or the two
  curves ``F`` meet: ``at`` is the only real root of ``Res_μ(F_left, F_right)`` between the pieces, or (``l``
  drops by one) the left curve meets ``μ = 1``: ``at`` is the only real root of ``F_left(w, 1)`` between them.

Version 2 is retired: its upper end used the matrices of ``ΔD^l S`` at the claim's ``l``.  Version 3 (no
function pieces, point pieces or breakpoints) is still read.
"""

from math import comb

from flint import arb, ctx, fmpq, fmpq_poly

from prover.check import derive as D
from prover.check import jsr_matrices as J
from prover.check.algebraic import schur_cohn
from prover.check.exact import NONE, decimal, fail, field, integer, only_fields, poly_text, rational, top_level, within
from prover.check.limits import MAX_PRODUCT_LENGTH
from prover.check.polytope import item_work, representation, vertices_of
from prover.check.scheme import check_scheme
from prover.check import curve_polytope as C
from prover.check import jsr_family as JF
from prover.check.algebraic import count_roots, show
from prover.check import numberfield as NF
from prover.check.algebraic import Alg, cmp_q
from prover.check.algebraic_json import alg_from_json

FORMAT, VERSION = "prover-regularity-certificate", 4
OLDER = (3,)
RETIRED = {2: "its upper end l - log_m mu came from a product of the matrices of ΔD^l S at the claim's l, which "
              "also carry the eigenvalue 1/m of polynomial generation when sigma_m^(l+2) divides the symbol, so it "
              "could be false (e.g. 1 for dd-4 at l = 0, whose regularity is 2); regenerate it with this version"}
THEOREM = ("Daubechies-Lagarias, SIAM J. Math. Anal. 23 (1992); Rioul, SIAM J. Math. Anal. 23 (1992); "
           "for arity m: Dyn-Levin, Acta Numerica 11 (2002): with rho_l < 1 the joint spectral radius of the m "
           "matrices of ΔD^l S, the scheme is C^l and its Hölder regularity is at least min(l - log_m rho_l, l + 1); "
           "when the integer shifts of the basic limit function are stable (interpolatory schemes) it is at most "
           "K - 1 - log_m rho(P)^(1/k) for every product P of k matrices of ΔD^(K-1) S, where K is the exact order "
           "of the sum rules at the value (sigma_m^K divides alpha, sigma_m^(K+1) does not)")
_TOP = {"format", "version", "scheme", "claim", "evidence", "notes", "generator"}


def _exponent(n, m):
    """``e`` with ``n = m^e`` (``n >= 1``), else None."""
    e = 0
    while n % m == 0:
        n, e = n // m, e + 1
    return e if n == 1 else None


def _log_ball(l, x, m):
    """``l − log_m x`` as a ball; an exact point when ``x`` is an integer power of ``m``."""
    p, q = int(x.p), int(x.q)
    e = _exponent(q, m) if p == 1 else (_exponent(p, m) if q == 1 and p > 0 else None)
    if e is not None:
        return arb(l + e if p == 1 else l - e)
    with ctx.workprec(200):  # local: the global arb precision is left as it is
        return arb(l) - arb(x).log() / arb(m).log()


def _bernstein(p, a, b, d):
    q = p(fmpq_poly([a, b - a])) if p.degree() > 0 else p
    cs = [fmpq(c) for c in q.coeffs()] + [fmpq(0)] * (d + 1)
    return [sum((cs[i] * fmpq(comb(m, i), comb(d, i)) for i in range(m + 1)), fmpq(0)) for m in range(d + 1)]


def _polytope(item, where, T, piece, lam):
    """Verify ``ρ_l ≤ λ`` on the piece (``(a, b)``) or at the value (``(v, None)``)."""
    only_fields(item, where, ("kind", "piece", "lambda", "vertices", "pairs"))
    V = vertices_of(item, where, len(T[0]))
    pairs = field(item, "pairs", where, list)
    if len(pairs) != len(T) * len(V):
        fail(f"{where}.pairs", f"{len(pairs)} pairs for {len(T)} matrices and {len(V)} vertices")
    d0 = max(J.degree(t) for t in T)
    cache, worst = {}, fmpq(0)
    for n, pair in enumerate(pairs):
        w = f"{where}.pairs[{n}]"
        only_fields(pair, w, ("matrix", "vertex", "bases", "bernstein"))
        i, j, c = representation(pair, w, T, V, cache, d0)
        if (i, j) != divmod(n, len(V)):
            fail(w, f"pairs must be ordered matrix-major: expected {divmod(n, len(V))}, got {(i, j)}")
        a, b = piece
        if b is None:  # at one value
            worst = max(worst, sum((abs(p(a)) for p in c.values()), fmpq(0)))
        else:
            d = max([d0] + [p.degree() for p in c.values()])
            bs = [_bernstein(p, a, b, d) for p in c.values()]
            worst = max([worst] + [sum((abs(x[m]) for x in bs), fmpq(0)) for m in range(d + 1)])
    if not worst <= lam:
        fail(f"{where}.lambda", f"{lam} is below the verified bound {worst} of sum |c_k|")
    return len(V)


def _product(item, where, alpha, m, v, param):
    """Verify ``ρ(P(word)) ≥ μ^k`` for the matrices of ``ΔD^{K−1} S`` at ``v``, ``K`` the exact order
    of the sum rules there; returns ``(K − 1, word, μ)``."""
    only_fields(item, where, ("kind", "piece", "smoothness", "word", "mu"))
    at_v = D.substitute(alpha, v) if param is not None else alpha
    top = D.multiplicity(at_v, m) - 1
    if integer(item, "smoothness", where, 0, "MAX_SMOOTHNESS") != top:
        fail(f"{where}.smoothness", f"must be K - 1 = {top}: sigma_{m}^{top + 1} is the exact power dividing the "
                                    f"symbol at {v if param is not None else 'the scheme'}")
    word = J.word_of(field(item, "word", where, str), f"{where}.word", m)
    if len(word) > MAX_PRODUCT_LENGTH:
        fail(f"{where}.word", f"longer than the limit MAX_PRODUCT_LENGTH = {MAX_PRODUCT_LENGTH}")
    mu = rational(field(item, "mu", where, str), f"{where}.mu")
    if not mu > 0:
        fail(f"{where}.mu", "must be positive")
    T = J.dl_matrices(D.difference_symbol(at_v, top, 1, m), where, m)
    chi = J.at(J.product(T, word), v).charpoly()
    k = mu ** len(word)
    if schur_cohn(fmpq_poly([x * k**j for j, x in enumerate(chi.coeffs())])):
        fail(where, f"rho(P({word})) >= {mu}^{len(word)} does not hold for ΔD^{top} S at "
                    f"{v if param is not None else 'the scheme'}")
    return top, word, mu


def _exact(exact, where, l, lam, m, top, mu):
    """The regularity is exactly ``l − log_m λ``: the lower end ``min(l − log_m λ, l + 1)`` is
    ``l − log_m λ`` when ``λ ≥ 1/m``, and the upper end ``top − log_m μ`` equals it when
    ``λ·m^{top − l} = μ`` (exact rationals)."""
    only_fields(exact, where, ("smoothness", "rho"))
    if integer(exact, "smoothness", where, 0, "MAX_SMOOTHNESS") != l:
        fail(f"{where}.smoothness", f"must be the piece's smoothness {l}")
    rho = rational(field(exact, "rho", where, str), f"{where}.rho")
    if rho != lam:
        fail(f"{where}.rho", f"{rho} is not the lambda {lam} of the piece's holder-polytope")
    if not lam >= fmpq(1, m):
        fail(f"{where}.rho", f"{lam} < 1/{m}: the lower end is capped at {l} + 1, so the ends do not meet")
    if lam * fmpq(m) ** (top - l) != mu:
        fail(where, f"lambda * {m}^({top} - {l}) = {lam * fmpq(m) ** (top - l)} is not mu = {mu}: "
                    f"the ends {l} - log_{m}({lam}) and {top} - log_{m}({mu}) do not meet")


def _algebraic_exact(exact, where, item, item_where, l, T, m, alpha, v, param):
    """The regularity is exactly ``l − log_m μ``, ``μ`` irrational (``exact.rho`` an algebraic number):
    ``1/m ≤ μ < 1``; the ``holder-field-polytope`` has every ``T_i v_j`` in ``μ absco(V)`` over ``Q(μ)``
    (:func:`prover.check.jsr_family.closure`), so ``ρ_l ≤ μ`` and the lower end is ``l − log_m μ``; and
    ``χ`` of ``P(top_word)`` for the matrices of ``ΔD^{K−1} S`` at the value vanishes at
    ``top_sign·(μ m^{K−1−l})^{|top_word|}`` (exact in ``Q(μ)``), so ``ρ_{K−1} ≥ μ m^{K−1−l}`` and the upper
    end ``K − 1 − log_m ρ_{K−1}`` is at most ``l − log_m μ``.  Returns the verified μ object."""
    only_fields(exact, where, ("smoothness", "rho", "top_word", "top_sign"))
    if integer(exact, "smoothness", where, 0, "MAX_SMOOTHNESS") != l:
        fail(f"{where}.smoothness", f"must be the piece's smoothness {l}")
    mu = alg_from_json(field(exact, "rho", where, dict), f"{where}.rho")
    if mu.q is not None:
        fail(f"{where}.rho", "a rational rho is written as a string")
    if cmp_q(mu, fmpq(1)) >= 0 or cmp_q(mu, fmpq(1, m)) < 0:
        fail(f"{where}.rho", f"must lie in [1/{m}, 1): the theorem needs rho_l < 1 and no cap at l + 1")
    only_fields(item, item_where, ("kind", "piece", "vertices", "pairs"))
    within(item_where, "the work of the number-field polytope",
           JF.work(item, item_where, len(T[0]), m, mu.poly.degree()), "MAX_JSR_WORK")
    F = NF.Field(mu, item_where)
    theta = fmpq_poly([0, 1])
    JF.closure(item, item_where, [J.at(t, v) for t in T], F, theta)
    at_v = D.substitute(alpha, v) if param is not None else alpha
    top = D.multiplicity(at_v, m) - 1
    if top < l:
        fail(where, f"K - 1 = {top} < l = {l}")
    word = J.word_of(field(exact, "top_word", where, str), f"{where}.top_word", m)
    if len(word) > MAX_PRODUCT_LENGTH:
        fail(f"{where}.top_word", f"longer than the limit MAX_PRODUCT_LENGTH = {MAX_PRODUCT_LENGTH}")
    sign = field(exact, "top_sign", where, int)
    if sign not in (1, -1):
        fail(f"{where}.top_sign", "must be 1 or -1")
    Ttop = J.dl_matrices(D.difference_symbol(at_v, top, 1, m), where, m)
    chi = J.at(J.product(Ttop, word), v).charpoly()
    t = F.reduce(theta * fmpq(m) ** (top - l))
    x = fmpq_poly([sign])
    for _ in range(len(word)):
        x = F.reduce(x * t)
    acc = fmpq_poly([])
    for c in reversed(chi.coeffs()):
        acc = F.reduce(acc * x + fmpq_poly([c]))
    if not acc.is_zero():
        fail(f"{where}.top_word", f"chi of P({word}) for ΔD^{top} S does not vanish at "
                                  f"{'-' if sign < 0 else ''}(mu {m}^{top - l})^{len(word)}")
    return mu, top, word


def _alg_log_ball(l, mu, m):
    """``l − log_m μ`` as a ball, ``μ`` an :class:`~prover.check.algebraic.Alg` refined to width ``2^-160``."""
    a = Alg(mu.poly, mu.lo, mu.hi)
    while a.hi - a.lo > fmpq(1, 2**160):
        a.refine()
    with ctx.workprec(256):
        return arb(l) - arb(a.lo).union(arb(a.hi)).log() / arb(m).log()


def _decimal(s, where):
    x = decimal(s, where)[0]
    return fmpq(x.numerator, x.denominator)


def _interpolatory(rule):
    nonzero = [c for c in rule if not c.is_zero()]
    return len(nonzero) == 1 and nonzero[0] == D.ONE


def _jump_poly(alpha, m):
    """The gcd ``g(w)`` of the remainders of ``σ_m^{K+1}``, ``K`` the identical order: the sum-rule order
    exceeds ``K`` exactly at the real roots of ``g`` (``0`` when ``σ_m^{K+1}`` never divides)."""
    K = D.multiplicity(alpha, m)
    g = fmpq_poly([])
    for r in D.taylor_at_minus_one(alpha, K + 1, m):
        if not r.is_zero():
            g = r if g.is_zero() else g.gcd(r)
    return g


def _scaled_divides(F, T, word, scale, where):
    """``F`` divides ``det((scale μ)^q I − P(word))`` in Q[w, μ] (``q = |word|``; ``P`` over Q[w])."""
    cx = C._ctx()
    mu = cx.gens()[1]
    P = J.product(T, word)
    n = len(P)
    lam = (mu * scale) ** len(word)
    chi = C._det([[(lam if i == j else cx.from_dict({})) - C._lift(P[i][j]) for j in range(n)] for i in range(n)])
    if not divmod(chi, F)[1].is_zero():
        fail(where, f"F does not divide det(({scale} mu)^{len(word)} I - P({word})) for the matrices of the top "
                    "difference scheme")


def _log_q(l, x, m):
    with ctx.workprec(200):
        return arb(l) - arb(x).log() / arb(m).log()


def _function_piece(pc, w, item, item_where, l, T, Ttop, top, m, a, b, interp, jumps):
    """A version-4 function piece (module docstring): the regularity is exactly ``l − log_m μ(w)`` on
    ``[a, b]``.  Returns ``(F as an mpoly, the start word, the line)``."""
    fn = field(pc, "function", w, dict)
    only_fields(fn, f"{w}.function", ("product", "top_word"))
    if not interp:
        fail(f"{w}.function", "an exact value needs the stability hypothesis (an interpolatory scheme)")
    if top < l:
        fail(f"{w}.smoothness", f"K - 1 = {top} < l = {l}")
    sub = {k: v for k, v in item.items() if k != "piece"}
    _, line = C.curve_interval(sub, item_where, None, T)
    boxes = [[rational(x, f"{item_where}.boxes") for x in bx] for bx in item["boxes"]]
    if boxes[0][0] != a or boxes[-1][1] != b:
        fail(w, f"the piece [{a}, {b}] is not the range [{boxes[0][0]}, {boxes[-1][1]}] of its boxes")
    mus = [C.mu_range(bx) for bx in boxes]
    for k, (lo, hi) in enumerate(mus):
        if not (lo >= fmpq(1, m) and hi < 1):
            fail(f"{item_where}.boxes[{k}]", f"mu is not proved in [1/{m}, 1) on the box (mu in [{lo}, {hi}])")
    word = field(item["starts"][0], "word", f"{item_where}.starts[0]", str)
    if field(fn, "product", f"{w}.function", str) != word:
        fail(f"{w}.function.product", f"is not the first start product {word!r} of the curve polytope")
    if not jumps.is_zero() and count_roots(jumps, a, b, True, True):
        fail(w, f"the order of the sum rules jumps inside [{a}, {b}] (a root of {poly_text(jumps)})")
    tw = J.word_of(field(fn, "top_word", f"{w}.function", str), f"{w}.function.top_word", m)
    if len(tw) > C.MAX_START or len(tw) * len(Ttop[0]) > C.MAX_START_WORK:
        fail(f"{w}.function.top_word", f"at most {C.MAX_START} letters and N x letters <= {C.MAX_START_WORK}")
    F = C._mpoly(C.curve_of(item, item_where))
    _scaled_divides(F, Ttop, tw, fmpq(m) ** (top - l), f"{w}.function.top_word")
    lower = _decimal(field(pc, "lower", w, str), f"{w}.lower")
    if field(pc, "upper", w, str, NONE) is None:
        fail(f"{w}.upper", "a function piece states the largest value of its function")
    upper = _decimal(pc["upper"], f"{w}.upper")
    with ctx.workprec(200):
        if not arb(lower) <= _log_q(l, max(hi for _, hi in mus), m):
            fail(f"{w}.lower", f"{pc['lower']} is not certainly below {l} - log_{m}(mu) on the piece")
        if not arb(upper) >= _log_q(l, min(lo for lo, _ in mus), m):
            fail(f"{w}.upper", f"{pc['upper']} is not certainly above {l} - log_{m}(mu) on the piece")
    if upper < lower:
        fail(f"{w}.upper", "below the lower end")
    return F, word, (f"regularity on w in [{a}, {b}]: exactly {l} - log_{m} mu(w), mu(w) the root of F in the "
                     f"boxes (rho_{l} = mu by the {line}; P({tw}) of ΔD^{top} S has the eigenvalue "
                     f"({m}^{top - l} mu)^{len(tw)}), in [{pc['lower']}, {pc['upper']}]")


def _breakpoints(cl, pieces, curves, jumps, version):
    """``claim.breakpoints`` (version 4, module docstring)."""
    if "breakpoints" not in cl:  # optional (version 4)
        return []
    bps = field(cl, "breakpoints", "claim", list)
    if version < 4:
        fail("claim.breakpoints", "needs version 4")
    if len(bps) > C.MAX_INTERVALS:
        fail("claim.breakpoints", f"at most {C.MAX_INTERVALS}")
    lines = []
    for n, bp in enumerate(bps):
        w = f"claim.breakpoints[{n}]"
        only_fields(bp, w, ("at", "left", "right", "why"))
        x = alg_from_json(field(bp, "at", w, dict), f"{w}.at")
        k1, k2 = field(bp, "left", w, int), field(bp, "right", w, int)
        if not (0 <= k1 < k2 < len(pieces)) or k1 not in curves or k2 not in curves:
            fail(w, "left < right must name two function pieces")
        if any(k in curves for k in range(k1 + 1, k2)):
            fail(w, "another function piece lies between left and right")
        lo, hi = rational(pieces[k1]["upper_end"], w), rational(pieces[k2]["lower_end"], w)
        if cmp_q(x, lo) < 0 or cmp_q(x, hi) > 0:
            fail(f"{w}.at", f"is not between the pieces ([{lo}, {hi}])")
        why = field(bp, "why", w, str)
        if why == "sum-rules":
            if jumps.is_zero() or not (jumps % x.poly).is_zero():
                fail(f"{w}.at", "is not a value where the order of the sum rules jumps")
            lines.append(f"breakpoint {show(x)}: the order of the sum rules jumps there")
        elif why == "curves":
            F1, F2 = curves[k1], curves[k2]
            if F1 == F2:
                fail(w, "the two pieces have the same curve")
            R = F1.resultant(F2, "mu")
            cs = [fmpq(0)] * (R.degrees()[0] + 1)
            for (i, j), c in R.to_dict().items():
                if j:
                    fail(w, "internal: the resultant depends on mu")
                cs[i] += fmpq(c)
            g = fmpq_poly(cs)
            if g.is_zero() or not (g % x.poly).is_zero() or count_roots(g, lo, hi, True, True) != 1:
                fail(f"{w}.at", "is not the only real root of Res_mu(F_left, F_right) between the pieces")
            lines.append(f"breakpoint {show(x)}: the curves of pieces {k1} and {k2} meet only there between them")
        elif why == "smoothness":
            if pieces[k1].get("smoothness") != pieces[k2].get("smoothness", -9) + 1:
                fail(w, "the right piece's l must be the left piece's l - 1")
            cs = {}
            for (i, _), c in curves[k1].to_dict().items():
                cs[int(i)] = cs.get(int(i), fmpq(0)) + fmpq(c)
            g = fmpq_poly([cs.get(d, fmpq(0)) for d in range(max(cs) + 1)]) if cs else fmpq_poly([])
            if g.is_zero() or not (g % x.poly).is_zero() or count_roots(g, lo, hi, True, True) != 1:
                fail(f"{w}.at", "is not the only real root of F_left(w, 1) between the pieces")
            lines.append(f"breakpoint {show(x)}: the curve of piece {k1} meets mu = 1 only there between the pieces "
                         f"(rho_l reaches 1: the end of C^l)")
        else:
            fail(f"{w}.why", "must be 'sum-rules', 'curves' or 'smoothness'")
    return lines


def check_work(items, T, m=2):
    """Refuse beyond MAX_POLYTOPE_WORK, from the items' sizes, before any of them is verified
    (``T``: the largest matrices any item uses)."""
    N, d, work = len(T[0]), max(J.degree(t) for t in T), 0
    for k, item in enumerate(items):
        if not isinstance(item, dict):
            fail(f"evidence[{k}]", "must be an object")
        if item.get("kind") == "holder-polytope":
            work += item_work(item, f"evidence[{k}]", N, d)

        elif isinstance(item.get("word"), str):
            work += len(item["word"]) * N ** 3 * (d + 1)
    within("evidence", "the work of the polytopes and products", work, "MAX_POLYTOPE_WORK")


def check_regularity(cert, version=VERSION, kinds=None):
    lines = [f"format {FORMAT}, version {version}"]
    previous = None
    top_level(cert, _TOP)
    info = check_scheme(cert, with_arity=True)
    m, alpha, param = info.arity, D.scheme_symbol(info.rules), info.param
    cl = field(cert, "claim", "top level", dict)
    only_fields(cl, "claim", ("smoothness", "theorem", "interpolatory", "param_range", "pieces", "breakpoints"))
    l0 = integer(cl, "smoothness", "claim", 0, "MAX_SMOOTHNESS")
    if field(cl, "theorem", "claim", str) != THEOREM:
        fail("claim.theorem", f"is not the checker's theorem: {THEOREM!r}")
    if not (D.at_one(alpha) - m).is_zero():
        fail("scheme", f"alpha(1) = {m} does not hold identically")
    order = D.multiplicity(alpha, m)
    matrices = {}

    def matrices_of(l, where):
        """The matrices of ΔD^l S (it must exist identically)."""
        if l > order - 1:
            fail(where, f"ΔD^{l} S does not exist identically (sigma_{m}^{l + 1} does not divide alpha)")
        if l not in matrices:
            matrices[l] = J.dl_matrices(D.difference_symbol(alpha, l, 1, m), "scheme", m)
        return matrices[l]

    window = field(cl, "param_range", "claim", list, NONE)
    if (window is None) != (param is None):
        fail("claim.param_range", "is a [lower, upper] pair exactly when the scheme has a parameter")
    if window is not None:
        if len(window) != 2:
            fail("claim.param_range", "must be [lower, upper]")
        window = [rational(x, f"claim.param_range[{i}]") for i, x in enumerate(window)]
        if not window[0] < window[1]:
            fail("claim.param_range", "needs lower < upper")
    interp = _interpolatory(info.rules[0])
    if field(cl, "interpolatory", "claim", bool) != interp:
        fail("claim.interpolatory", f"is {interp} for rule 0 of the scheme")
    pieces = field(cl, "pieces", "claim", list)
    if not pieces or (param is None and len(pieces) != 1):
        fail("claim.pieces", "one piece without a parameter, at least one with")
    items = field(cert, "evidence", "top level", list)
    uppers = [field(pc, "upper", f"claim.pieces[{k}]", str, NONE) if isinstance(pc, dict) else None
              for k, pc in enumerate(pieces)]
    for k, upper in enumerate(uppers):
        if upper is not None and not interp:
            fail(f"claim.pieces[{k}].upper", "an upper end needs the stability hypothesis (an interpolatory scheme)")
    algebraic = [isinstance(pc, dict) and isinstance(pc.get("exact"), dict) and isinstance(pc["exact"].get("rho"), dict)
                 for pc in pieces]
    function = [isinstance(pc, dict) and "function" in pc for pc in pieces]
    if any(function) and version < 4:
        fail("claim.pieces", "function pieces need version 4")
    expected = [x for k in range(len(pieces))
                for x in ([(k, "holder-curve")] if function[k] else
                          [(k, "holder-polytope")] + ([(k, "holder-product")] if uppers[k] is not None else [])
                          + ([(k, "holder-field-polytope")] if algebraic[k] else []))]
    if len(items) != len(expected):
        fail("evidence", f"{len(items)} items for {len(pieces)} pieces (one holder-polytope per piece and one "
                         f"holder-product per piece with an upper end: {len(expected)})")
    for n, (item, (k, kind)) in enumerate(zip(items, expected)):
        if field(item, "kind", f"evidence[{n}]", str) != kind or field(item, "piece", f"evidence[{n}]", int) != k:
            fail(f"evidence[{n}]", f"must be the {kind!r} item of piece {k} (per piece: polytope, then the product "
                                   "when the piece has an upper end)")
    at = {(k, kind): (n, item) for n, (item, (k, kind)) in enumerate(zip(items, expected))}
    check_work([it for it in items if not (isinstance(it, dict) and it.get("kind") == "holder-curve")],
               matrices_of(l0, "claim.smoothness"), m)  # the largest matrices: l0 is the smallest l
    curve_items = [(n, it) for n, it in enumerate(items) if it.get("kind") == "holder-curve"]
    if curve_items:
        N0, total = len(matrices_of(l0, "claim.smoothness")[0]), 0
        for n, it in curve_items:
            wn = f"evidence[{n}] (holder-curve)"
            total += C.curve_work(N0, len(field(it, "vertices", wn, list)), len(field(it, "pairs", wn, list)),
                                  len(field(it, "boxes", wn, list)))
        within("evidence (holder-curve)", "the work of the curve polytopes", total, "MAX_POLYTOPE_WORK", C.WORK_SCALE)
    jumps = _jump_poly(alpha, m)
    curves = {}
    for k, pc in enumerate(pieces):
        w = f"claim.pieces[{k}]"
        only_fields(pc, w, ("lower_end", "upper_end", "value", "smoothness", "lower", "upper", "exact", "function"))
        l = integer(pc, "smoothness", w, 0, "MAX_SMOOTHNESS")
        if l < l0:
            fail(f"{w}.smoothness", f"{l} is below claim.smoothness = {l0} (the smallest l of the pieces)")
        T = matrices_of(l, f"{w}.smoothness")
        ends = [field(pc, e, w, str, NONE) for e in ("lower_end", "upper_end", "value")]
        if param is None:
            if ends != [None, None, None]:
                fail(w, "a scheme without parameter has no piece ends or value")
            a, b, v = fmpq(0), None, fmpq(0)
        else:
            if None in ends:
                fail(w, "needs lower_end, upper_end and value")
            a, b, v = (rational(x, f"{w}.{e}") for x, e in zip(ends, ("lower_end", "upper_end", "value")))
            if not (a < b or (a == b and version >= 4)) or not a <= v <= b:
                fail(w, f"needs lower_end < upper_end (or equal: a point piece, version 4) and the value in [{a}, {b}]")
            if not window[0] <= a or not b <= window[1] or (k and not previous <= a):
                fail(w, "pieces must lie in claim.param_range, in increasing order, without overlap")
            previous = b
        if function[k]:
            if param is None:
                fail(w, "a function piece needs a parameter")
            n, citem = at[(k, "holder-curve")]
            top_k = order - 1
            F, _, line = _function_piece(pc, w, citem, f"evidence[{n}] (holder-curve)", l, T,
                                         matrices_of(top_k, w), top_k, m, a, b, interp, jumps)
            curves[k] = F
            lines.append(line)
            continue
        if a == b:  # a point piece: the bracket at the value
            b = None
        n, poly_item = at[(k, "holder-polytope")]
        lam = rational(field(poly_item, "lambda", f"evidence[{n}]", str), f"evidence[{n}].lambda")
        if not 0 < lam < 1:
            fail(f"evidence[{n}].lambda", f"{lam}: the theorem needs rho_{l} <= lambda < 1 (and lambda > 0)")
        nv = _polytope(poly_item, f"evidence[{n}] (holder-polytope)", T, (a, b), lam)
        exact_ball = None  # l − log_m μ for an irrational exact value, verified first: the decimals may use it
        if algebraic[k] and uppers[k] is not None:
            n_f, fitem = at[(k, "holder-field-polytope")]
            rho, _, tw = _algebraic_exact(field(pc, "exact", w, dict), f"{w}.exact", fitem,
                                          f"evidence[{n_f}] (holder-field-polytope)", l, T, m, alpha, v, param)
            exact_ball = _alg_log_ball(l, rho, m)
        lower = _decimal(field(pc, "lower", w, str), f"{w}.lower")
        with ctx.workprec(200):
            below = arb(lower) <= (_log_ball(l, lam, m) if exact_ball is None else exact_ball)
        if not (lower <= l + 1 and below):
            fail(f"{w}.lower", f"{pc['lower']} is not certainly below min({l} - log_{m}({lam}), {l + 1})"
                 + ("" if exact_ball is None else " nor below the exact value"))
        where = "the scheme" if param is None else (f"{param} = {a}" if b is None else f"{param} in [{a}, {b}]")
        line = f"regularity on {where}: rho_{l} <= {lam} ({nv} vertices)" + (f" so >= {pc['lower']}" if exact_ball is None
                                                                             else "")
        upper = uppers[k]
        if upper is not None:
            n, prod_item = at[(k, "holder-product")]
            top, word, mu = _product(prod_item, f"evidence[{n}] (holder-product)", alpha, m, v, param)
            up = _decimal(upper, f"{w}.upper")
            with ctx.workprec(200):
                above = arb(up) >= (_log_ball(top, mu, m) if exact_ball is None else exact_ball)
            if not above:
                fail(f"{w}.upper", f"{upper} is not certainly above {top} - log_{m}({mu})")
            if up < lower:
                fail(f"{w}.upper", f"{upper} is below the lower end {pc['lower']}: a contradictory bracket")
            line += (f"; rho(P({word})) >= {mu}^{len(word)} for ΔD^{top} S" + (f" so <= {upper}" if exact_ball is None
                                                                                 else "")
                     + ("" if param is None else f" at {v}"))
        if "exact" in pc:  # optional; when present an object
            exact = field(pc, "exact", w, dict)
            if upper is None:
                fail(f"{w}.exact", "needs an upper end: without one the regularity is only bounded below")
            if algebraic[k]:  # verified above, before the decimals
                r = exact["rho"]
                line += (f"; rho_{l} = mu exactly, the root of {poly_text(fmpq_poly(r['minpoly']))} in "
                         f"[{r['isolating'][0]}, {r['isolating'][1]}] (≈ {r['decimal']}) (a polytope over Q(mu); chi of "
                         f"P({tw}) vanishes at the upper end's mu): exactly {l} - log_{m}(mu), in "
                         f"[{pc['lower']}, {upper}]"
                         + ("" if param is None else f" at {v}"))
            else:
                _exact(exact, f"{w}.exact", l, lam, m, top, mu)
                line += f"; the ends meet: exactly {l} - log_{m}({lam})" + ("" if param is None else f" at {v}")
        lines.append(line)
    lines += _breakpoints(cl, pieces, curves, jumps, version)
    return lines
