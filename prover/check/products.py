"""The necessary condition ``spectral-product``: ``rho(P) < 1`` for products ``P`` of the
matrices ``T_0, …, T_{m−1}`` of ``ΔD^l S`` (evidence kind ``spectral-product``, one item per word).

For every word the checker re-derives ``P = T_{ε_1} ⋯ T_{ε_k}`` from the claim's
scheme (:mod:`prover.check.jsr_matrices`), recomputes its characteristic polynomial
and the critical polynomials ``χ(1)``, ``χ(−1)`` and ``R = det(I − Λ²P) =
Π_{i<j}(1 − λ_iλ_j)`` (R from χ by Newton's identities, :func:`prover.check.jsr_matrices.pair_poly`),
and then checks that

* every breakpoint is a root of a nonzero critical polynomial (there some
  eigenvalue is ±1 or a pair has ``|λ_iλ_j| = 1``, so ``ρ(P) >= 1``);
* no nonzero critical polynomial has a root inside a cell (each irreducible factor has exactly
  as many real roots in the range as breakpoints), so no
  eigenvalue meets the unit circle there and ``ρ(P) < 1`` holds on the whole
  cell or nowhere on it; the cell's flag is Schur–Cohn of ``χ`` at its sample.

The condition fails on the refuted cells and every breakpoint, over all words:
``ρ(P) >= 1`` gives ``JSR(T_0, T_1) >= ρ(P)^{1/k} >= 1``, so ``T`` is not
contractive and ``D^l S`` does not converge uniformly (JSR.md §2;
Daubechies–Lagarias 1992).  Words have length >= 2 (length 1 is the condition
``spectral``) and are Lyndon words (rotations have the same spectrum).
"""

from functools import cmp_to_key

from flint import fmpq_poly, fmpz_poly

from prover.check import derive as D
from prover.check import jsr_matrices as J
from prover.check.algebraic import cmp_ext, count_roots, schur_cohn
from prover.check.evidence import FailingSet, item_fields
from prover.check.exact import fail, field, poly, within
from prover.check.limits import MAX_PRODUCT_LENGTH
from prover.check.regions import layout


def critical_polys(P, chi, where):
    """``[χ(1), χ(−1), R]`` for the verified ``chi``; R from chi (:func:`J.pair_poly`)."""
    D.matrix_work(where, *D.pair_args(P))
    return [sum(chi, D.ZERO), sum(((-1) ** k * c for k, c in enumerate(chi)), D.ZERO), J.pair_poly(chi)]


def pieces_of(bps, flags, rng):
    """Maximal pieces of (refuted cells) ∪ (all breakpoints) inside the open range."""
    ends = [rng[0]] + bps + [rng[1]]
    seq = []  # (is point, index, refuted)
    for j, f in enumerate(flags):
        seq.append((False, j, f))
        if j < len(bps):
            seq.append((True, j, True))
    out, start = [], None
    for k, (is_pt, j, f) in enumerate(seq):
        if not f:
            continue
        if start is None:
            start = (bps[j], True) if is_pt else (ends[j], False)
        if k + 1 == len(seq) or not seq[k + 1][2]:
            end = (bps[j], True) if is_pt else (ends[j + 1], False)
            out.append((start[0], end[0], start[1], end[1]))
            start = None
    return out


def inside(p, q):
    """Piece ``p`` lies in piece ``q``."""
    lo, hi = cmp_ext(q[0], p[0]), cmp_ext(p[1], q[1])
    return (lo < 0 or (lo == 0 and (q[2] or not p[2]))) and (hi < 0 or (hi == 0 and (q[3] or not p[3])))


def _order(p, q):
    c = cmp_ext(p[0], q[0])
    return c if c else (p[2] < q[2]) - (p[2] > q[2])  # closed lower end first


def merge(pieces):
    """The union as maximal pieces, sorted."""
    out = []
    for p in sorted(pieces, key=cmp_to_key(_order)):
        if out:
            lo, hi, lc, hc = out[-1]
            c = cmp_ext(p[0], hi)
            if c < 0 or (c == 0 and (hc or p[2])):
                e = cmp_ext(p[1], hi)
                out[-1] = (lo, p[1], lc, p[3]) if e > 0 else (lo, hi, lc, hc or (e == 0 and p[3]))
                continue
        out.append(p)
    return out


def word_limits(item, where, T):
    """The cheap limits of one word's item, before its work: the word, the work of its
    product, of chi and of R, and at most as many breakpoints as chi(1), chi(-1) and R can
    have roots; returns ``(word, P)``."""
    w = J.word_of(field(item, "word", where, str), f"{where}.word", len(T))
    if len(w) > MAX_PRODUCT_LENGTH:
        fail(f"{where}.word", f"longer than the limit MAX_PRODUCT_LENGTH = {MAX_PRODUCT_LENGTH}")
    N, dT = len(T[0]), max(J.degree(X) for X in T)
    within(f"{where}.word", "the work of the product, len(word) x N^3 x (degree + 1),",
           len(w) * N ** 3 * (dT + 1), "MAX_MATRIX_WORK")
    P = J.product(T, w)
    D.charpoly_work(P, where)
    D.matrix_work(where, *D.pair_args(P))
    n, d = len(P), J.degree(P)
    if len(field(item, "breakpoints", where, list)) > (2 * n + n * (n - 1)) * d:
        fail(f"{where}.breakpoints", f"more than the {(2 * n + n * (n - 1)) * d} roots the critical polynomials "
                                     "can have")
    return w, P


@J.rejecting
def limits(claim, items):
    """:func:`word_limits` of every item, before any of them is verified."""
    if items["spectral-product"] and claim.exists:
        T = J.claim_matrices(claim, "evidence (spectral-product)")
        for i, item in items["spectral-product"]:
            word_limits(item, f"evidence[{i}] (spectral-product)", T)


def check_word(item, where, T, rng):
    """Verify one word's item; return (word, its refuted pieces)."""
    item_fields(item, where, ("word", "charpoly", "critical", "breakpoints", "cells"))
    w, P = word_limits(item, where, T)
    chi = D.charpoly(P, where)
    given = field(item, "charpoly", where, list)
    if len(given) != len(chi) or any(poly(p, f"{where}.charpoly[{k}]") != c for k, (p, c) in enumerate(zip(given, chi))):
        fail(f"{where}.charpoly", "is not det(lambda I - P(w)) of the product")
    crit = critical_polys(P, chi, where)
    given = field(item, "critical", where, list)
    if len(given) != 3 or any(poly(p, f"{where}.critical[{k}]") != c for k, (p, c) in enumerate(zip(given, crit))):
        fail(f"{where}.critical", "are not chi(1), chi(-1), det(I - Λ²P)")
    nonzero = [p for p in crit if not p.is_zero()]
    bps, cells = layout(item, where, rng, ("refuted",))
    for i, b in enumerate(bps):
        if not any(p.degree() > 0 and (p % b.poly).is_zero() for p in nonzero):
            fail(f"{where}.breakpoints[{i}]", f"{b!r} is not a root of a nonzero critical polynomial")
    # No critical root inside a cell: every real root in the range of each irreducible factor
    # is a breakpoint (one root count per factor, instead of one per factor and cell).
    lo, hi = (None if isinstance(e, str) else e.q for e in rng)
    for f in _irreducible_factors(nonzero):
        roots = count_roots(f, lo, hi)
        listed = sum(1 for b in bps if b.poly == f)
        if roots != listed:
            fail(where, f"a critical factor of degree {f.degree()} has {roots} real roots in the range but "
                        f"{listed} breakpoints: a cell contains a root")
    flags = []
    for cell in cells:
        c = f"{where}.cells[{cell.index}]"
        refuted = not schur_cohn(D.charpoly_at(P, cell.sample))
        if field(cell.data, "refuted", c, bool) != refuted:
            fail(f"{c}.refuted", f"is {refuted} at the sample {cell.sample} (Schur-Cohn on chi)")
        flags.append(refuted)
    return w, pieces_of(bps, flags, rng)


@J.rejecting
def verify(claim, items, conditions):
    """The failing set of ``spectral-product``: the union over the items' words of the
    verified sets ``{rho(P) >= 1}`` (each word once, a Lyndon word of length >= 2)."""
    T = None
    words, pieces, lines = set(), [], []
    if items["spectral-product"] and claim.max_length is None:
        fail("evidence", "spectral-product items need claim.max_length")
    for i, item in items["spectral-product"]:
        where = f"evidence[{i}] (spectral-product)"
        if T is None:
            T = J.claim_matrices(claim, where)
        w, ps = check_word(item, where, T, claim.rng)
        if w in words or len(w) < 2 or not _is_lyndon(w):
            fail(f"{where}.word", f"{w!r} is repeated, of length 1 (the spectral condition) or not a Lyndon word")
        words.add(w)
        pieces += ps
    want = set(_lyndon_words(claim.max_length, claim.arity)) if claim.max_length is not None else set()
    if claim.exists and len(D.difference_symbol(claim.alpha, claim.l, 1, claim.arity).coeffs) < 2:
        want = set()  # a one-coefficient ΔD^l S (chaikin at l = 2): 0 x 0 matrices, no products
    if claim.max_length is not None and claim.exists and words != want:
        missing = sorted(want - words, key=lambda w: (len(w), w))
        fail("evidence", f"spectral-product items must be the Lyndon words of length 2..{claim.max_length}: "
                         f"{'missing ' + repr(missing[0]) if missing else 'extra words'}")
    failing = merge(pieces)
    if words:
        n = len(T[0])
        lines.append(f"spectral-product: {len(words)} products of length 2..{max(map(len, words))} of the "
                     f"{n}x{n} matrices of ΔD^{claim.l} S, rho(P) >= 1 on {len(failing)} pieces")

    def fails_on(piece):
        return any(inside(tuple(piece), q) for q in failing)

    def clear_on(piece):
        return all(_disjoint(tuple(piece), q) for q in failing)

    return FailingSet(fails_on, clear_on, None, [], lines)


def _irreducible_factors(polys):
    """The distinct monic irreducible factors of positive degree (fmpz_poly.factor)."""
    out = []
    for p in polys:
        if p.degree() < 1:
            continue
        for f, _ in fmpz_poly(p.numer()).factor()[1]:
            g = fmpq_poly(f) / fmpq_poly(f).leading_coefficient()
            if g.degree() > 0 and g not in out:
                out.append(g)
    return out


def _lyndon_words(K, m=2):
    """Every Lyndon word over m letters '0'..'m-1' of length 2..K (by definition; K is at most
    MAX_PRODUCT_LENGTH, and the prover refuses m^K beyond MAX_PRODUCT_WORDS)."""
    out, layer = [], [""]
    for n in range(1, K + 1):
        layer = [w + c for w in layer for c in J.alphabet(m)]
        out += [w for w in layer if n >= 2 and _is_lyndon(w)]
    return out


def _is_lyndon(w):
    """Strictly smaller than each of its proper rotations."""
    return all(w < w[k:] + w[:k] for k in range(1, len(w)))


def _disjoint(p, q):
    """Pieces ``p`` and ``q`` share no point."""
    def before(a_hi, a_hc, b_lo, b_lc):
        c = cmp_ext(a_hi, b_lo)
        return c < 0 or (c == 0 and not (a_hc and b_lc))
    return before(p[1], p[3], q[0], q[2]) or before(q[1], q[3], p[0], p[2])
