"""The checker of ``prover-regularity-certificate`` (docs/certificate-format.md, "Regularity certificates").

Re-derives from ``scheme`` (arity m, ``scheme.arity``) the m matrices ``T_0, …, T_{m−1}`` of ``ΔD^l S``
(:mod:`prover.check.jsr_matrices`) and, for every piece of the claim:

* ``holder-polytope``: the vertices span; each (matrix, vertex) pair's coordinates
  ``c(w)`` with ``Σ_k c_k v_k = T_i v_j`` identically (:func:`prover.check.polytope.representation`);
  at a value ``Σ_k |c_k| ≤ λ``; on a piece ``[a, b]`` the Bernstein coefficients
  ``b_m(c_k)`` of degree ``d`` (at least the matrices' degree) on ``[a, b]`` have
  ``Σ_k |b_m(c_k)| ≤ λ`` for every ``m`` (then ``Σ_k |c_k(w)| ≤ λ`` on ``[a, b]``, by
  convexity).  So ``‖T_i(w)‖_K ≤ λ`` and ``ρ_l ≤ λ`` there;
* ``holder-product``: ``ρ(P(word)(value)) ≥ μ^k`` (Schur–Cohn on ``χ(μ^k x)``), so ``ρ_l ≥ μ`` at the value;
* the decimals: ``lower ≤ min(l − log_m λ, l + 1)`` and ``upper ≥ l − log_m μ``, decided with arb
  balls (a comparison a ball cannot decide rejects);
* ``upper`` is given only when the scheme is interpolatory (rule 0 is ``f_{mi} = f_{i+s}``),
  the stability hypothesis of the theorem, which the checker decides from the coefficients.
"""

from math import comb

from flint import arb, ctx, fmpq, fmpq_poly

from prover.check import derive as D
from prover.check import jsr_matrices as J
from prover.check.algebraic import schur_cohn
from prover.check.exact import NONE, decimal, fail, field, integer, only_fields, rational, top_level, within
from prover.check.limits import MAX_PRODUCT_LENGTH
from prover.check.polytope import item_work, representation, vertices_of
from prover.check.scheme import check_scheme

FORMAT, VERSION = "prover-regularity-certificate", 2
THEOREM = ("Daubechies-Lagarias, SIAM J. Math. Anal. 23 (1992); Rioul, SIAM J. Math. Anal. 23 (1992); "
           "for arity m: Dyn-Levin, Acta Numerica 11 (2002): with rho_l < 1 the joint spectral radius of the m "
           "matrices of ΔD^l S, the scheme is C^l and its Hölder regularity is at least min(l - log_m rho_l, l + 1), "
           "and at most l - log_m rho_l when the integer shifts of the basic limit function are stable "
           "(interpolatory schemes)")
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


def _product(item, where, T, v, param):
    only_fields(item, where, ("kind", "piece", "word", "mu"))
    word = J.word_of(field(item, "word", where, str), f"{where}.word", len(T))
    if len(word) > MAX_PRODUCT_LENGTH:
        fail(f"{where}.word", f"longer than the limit MAX_PRODUCT_LENGTH = {MAX_PRODUCT_LENGTH}")
    mu = rational(field(item, "mu", where, str), f"{where}.mu")
    if not mu > 0:
        fail(f"{where}.mu", "must be positive")
    chi = J.at(J.product(T, word), v).charpoly()
    m = mu ** len(word)
    if schur_cohn(fmpq_poly([x * m**k for k, x in enumerate(chi.coeffs())])):
        fail(where, f"rho(P({word})) >= {mu}^{len(word)} does not hold at {v if param else 'the scheme'}")
    return word, mu


def _decimal(s, where):
    x = decimal(s, where)[0]
    return fmpq(x.numerator, x.denominator)


def _interpolatory(rule):
    nonzero = [c for c in rule if not c.is_zero()]
    return len(nonzero) == 1 and nonzero[0] == D.ONE


def check_work(items, T):
    """Refuse beyond MAX_POLYTOPE_WORK, from the items' sizes, before any of them is verified."""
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
    top_level(cert, _TOP)
    info = check_scheme(cert, with_arity=True)
    m, alpha, param = info.arity, D.scheme_symbol(info.rules), info.param
    cl = field(cert, "claim", "top level", dict)
    only_fields(cl, "claim", ("smoothness", "theorem", "interpolatory", "pieces"))
    l = integer(cl, "smoothness", "claim", 0, "MAX_SMOOTHNESS")
    if field(cl, "theorem", "claim", str) != THEOREM:
        fail("claim.theorem", f"is not the checker's theorem: {THEOREM!r}")
    if not ((D.at_one(alpha) - m).is_zero() and D.multiplicity(alpha, m) >= l + 1):
        fail("claim.smoothness", f"ΔD^{l} S does not exist identically (alpha(1) = {m} and sigma_{m}^{l + 1} | alpha)")
    T = J.dl_matrices(D.difference_symbol(alpha, l, 1, m), "scheme", m)
    interp = _interpolatory(info.rules[0])
    if field(cl, "interpolatory", "claim", bool) != interp:
        fail("claim.interpolatory", f"is {interp} for rule 0 of the scheme")
    pieces = field(cl, "pieces", "claim", list)
    if not pieces or (param is None and len(pieces) != 1):
        fail("claim.pieces", "one piece without a parameter, at least one with")
    items = field(cert, "evidence", "top level", list)
    if len(items) != 2 * len(pieces):
        fail("evidence", f"{len(items)} items for {len(pieces)} pieces (one holder-polytope and one holder-product each)")
    check_work(items, T)
    for k, pc in enumerate(pieces):
        w = f"claim.pieces[{k}]"
        only_fields(pc, w, ("lower_end", "upper_end", "value", "lower", "upper"))
        ends = [field(pc, e, w, str, NONE) for e in ("lower_end", "upper_end", "value")]
        if param is None:
            if ends != [None, None, None]:
                fail(w, "a scheme without parameter has no piece ends or value")
            a, b, v = fmpq(0), None, fmpq(0)
        else:
            if None in ends:
                fail(w, "needs lower_end, upper_end and value")
            a, b, v = (rational(x, f"{w}.{e}") for x, e in zip(ends, ("lower_end", "upper_end", "value")))
            if not a < b or not a <= v <= b:
                fail(w, f"needs lower_end < upper_end and the value in [{a}, {b}]")
        poly_item, prod_item = items[2 * k], items[2 * k + 1]
        for item, kind in ((poly_item, "holder-polytope"), (prod_item, "holder-product")):
            if field(item, "kind", "evidence", str) != kind or field(item, "piece", "evidence", int) != k:
                fail("evidence", f"item for piece {k} must be {kind!r} (in order: polytope, product per piece)")
        lam = rational(field(poly_item, "lambda", f"evidence[{2 * k}]", str), f"evidence[{2 * k}].lambda")
        if not 0 < lam < 1:
            fail(f"evidence[{2 * k}].lambda", f"{lam}: the theorem needs rho_{l} <= lambda < 1 (and lambda > 0)")
        nv = _polytope(poly_item, f"evidence[{2 * k}] (holder-polytope)", T, (a, b), lam)
        word, mu = _product(prod_item, f"evidence[{2 * k + 1}] (holder-product)", T, v, param)
        lower = _decimal(field(pc, "lower", w, str), f"{w}.lower")
        with ctx.workprec(200):
            below = arb(lower) <= _log_ball(l, lam, m)
        if not (lower <= l + 1 and below):
            fail(f"{w}.lower", f"{pc['lower']} is not certainly below min({l} - log_{m}({lam}), {l + 1})")
        upper = field(pc, "upper", w, str, NONE)
        if upper is not None:
            if not interp:
                fail(f"{w}.upper", "an upper end needs the stability hypothesis (an interpolatory scheme)")
            with ctx.workprec(200):
                above = arb(_decimal(upper, f"{w}.upper")) >= _log_ball(l, mu, m)
            if not above:
                fail(f"{w}.upper", f"{upper} is not certainly above {l} - log_{m}({mu})")
        where = "the scheme" if param is None else f"{param} in [{a}, {b}]"
        lines.append(f"regularity on {where}: rho_{l} <= {lam} ({nv} vertices) so >= {pc['lower']}"
                     + (f"; rho(P({word})) >= {mu}^{len(word)} so <= {upper}" + ("" if param is None else f" at {v}")
                        if upper is not None else ""))
    return lines
