"""``prover-region-certificate``: C^l of a two-parameter scheme on the boxes of a window.

Re-derived from the ``scheme`` section (as :func:`prover.check.variety.read_scheme`: a catalog
entry or a file's digest), nothing taken on trust:

* the sum rules of C^l (``alpha(1) = m``, ``sigma_m^(l+1) | alpha``; DGL88 (2.21), (4.22)) hold
  identically in both parameters, and ``gamma = m^l alpha / sigma_m^(l+1)`` is the symbol of
  ``Delta D^l S``;
* the leaves (paths over ``0123`` from the window; digit d: x-half ``d & 1``, y-half ``d >> 1``)
  are prefix-free with ``sum 4^-depth = 1``: they tile the window;
* a **proved** leaf with L: for every residue r of the L-step symbol
  ``Gamma = gamma(z) gamma(z^m) ... gamma(z^(m^(L-1)))`` the row ``Gamma_{r + m^L j}`` has, from its
  tensor Bernstein coefficients on the closed box, bound < 1: entries with all coefficients >= 0
  (<= 0) enter a signed sum with +1 (-1), whose largest coefficient is added to the largest
  absolute coefficient of each remaining entry.  So the L-step operator has infinity norm < 1 at
  every point of the box: C^l there (DGL88 Theorems 3.4, 4.1);
* each **refuted set** (word, test, polynomial f) is recomputed from the matrices
  ``(T_e)_ij = g_{mi-j+e}``: ``eigenvalue >= 1``: f = det(I - P); ``eigenvalue <= -1``:
  f = det(I + P); ``det >= 1``: f = 1 - det P; ``det <= -1``: f = 1 + det P; ``pair product >= 1``
  (a complex pair, any order n): f = det(I - Lambda^2 P) = prod_{i<j} (1 - l_i l_j), recomputed from
  the characteristic polynomial of P (Faddeev-LeVerrier) by Newton's identities.  Where f <= 0,
  rho(P) >= 1 (chi_P is monic; rho^n >= |det|; Lambda^2 P is real with monic characteristic polynomial,
  so f <= 0 gives it a real eigenvalue l_i l_j >= 1 and rho(P)^2 >= 1), so the JSR is >= 1 and DGL's
  route to C^l is refuted (JSR.md §2, §8);
* a **proved** leaf with a polytope (rational vertices V, one basis S per Bernstein coefficient k,
  matrix e and vertex j): ``T_e(p)`` is a convex combination of the Bernstein coefficient matrices
  ``B_{e,k}`` of its entries on the box; every ``V_S^-1 B_{e,k} v_j`` has absolute sum < 1, so
  ``||T_e(p)||_K < 1`` for the norm of ``K = absco(V)`` (the bases span R^N) and the JSR is < 1 on
  the box (Guglielmi-Protasov 2013; JSR.md §3);
* a **refuted** leaf: every tensor Bernstein coefficient of its set's f on the box is <= 0;
* the areas (window, proved, refuted, undecided and their fractions) are the exact sums.
"""

from fractions import Fraction
from functools import lru_cache
from math import comb

from flint import fmpq, fmpq_mat, fmpq_mpoly_ctx

from prover.check import limits
from prover.check.exact import fail, field, integer, only_fields, rational, short, within
from prover.check.grammar import MPoly
from prover.check.variety import conditions, read_scheme

FORMAT, VERSION = "prover-region-certificate", 1
TESTS = ("eigenvalue >= 1", "eigenvalue <= -1", "det >= 1", "det <= -1", "pair product >= 1")
_TOP = {"format", "version", "scheme", "claim", "refuted_sets", "boxes", "generator"}
_CLAIM = {"smoothness", "window", "area_gap", "areas"}
_AREAS = {"window", "proved", "refuted", "undecided", "proved_fraction", "refuted_fraction", "undecided_fraction"}


# -- Bernstein coefficients on a box -------------------------------------------------

def _transform(lo, hi, d):
    h = hi - lo
    taylor = [[fmpq(comb(e, k)) * lo ** (e - k) * h ** k if e >= k else fmpq(0) for e in range(d + 1)]
              for k in range(d + 1)]
    to_bern = [[fmpq(comb(i, k), comb(d, k)) if k <= i else fmpq(0) for k in range(d + 1)] for i in range(d + 1)]
    return [[sum((to_bern[i][k] * taylor[k][e] for k in range(d + 1)), fmpq(0)) for e in range(d + 1)]
            for i in range(d + 1)]


def bernstein(dense, degrees, box):
    """``(N, q)``: the tensor Bernstein coefficients of the rows of ``dense`` on ``box`` are N / q."""
    dx, dy = degrees
    ax, ay = _transform(box[0], box[1], dx), _transform(box[2], box[3], dy)
    n = (dx + 1) * (dy + 1)
    k = fmpq_mat(n, n, [ax[i][e] * ay[j][f] for e in range(dx + 1) for f in range(dy + 1)
                        for i in range(dx + 1) for j in range(dy + 1)])
    num, den = (dense * k).numer_denom()
    flat = [int(v) for v in num.entries()]
    return [flat[r * n:(r + 1) * n] for r in range(dense.nrows())], int(den)


def _bernstein_grid(grid, degrees, box):
    """The tensor Bernstein coefficients on ``box`` of one polynomial given as its (dx+1) x (dy+1) grid of
    coefficients: ``A_x C A_y^T`` (the numbers of :func:`bernstein`, without the Kronecker matrix)."""
    dx, dy = degrees
    ax = fmpq_mat(dx + 1, dx + 1, [v for row in _transform(box[0], box[1], dx) for v in row])
    ay = fmpq_mat(dy + 1, dy + 1, [v for row in _transform(box[2], box[3], dy) for v in row])
    return (ax * grid * ay.transpose()).entries()


def _dense(polys, degrees):
    dx, dy = degrees
    out = []
    for p in polys:
        row = [fmpq(0)] * ((dx + 1) * (dy + 1))
        for (i, j), c in p.terms.items():
            row[i * (dy + 1) + j] = c
        out += row
    return fmpq_mat(len(polys), (dx + 1) * (dy + 1), out)


def _degrees(p):
    return (max((m[0] for m in p.terms), default=0), max((m[1] for m in p.terms), default=0))


# -- the scheme's derived symbol, rows, matrices ---------------------------------------

def derived_symbol(alpha, names, m, l):
    """``m^l alpha / sigma_m^(l+1)`` (the remainders are verified zero by the caller)."""
    cs = list(alpha)
    for _ in range(l + 1):
        q = [None] * (len(cs) - m + 1)
        for k in range(len(cs) - 1, m - 2, -1):
            q[k - m + 1] = c = cs[k]
            for i in range(k - m + 1, k + 1):
                cs[i] = cs[i] - c
        cs = q
    cs = [c * MPoly.constant(names, m ** l) for c in cs]
    while cs and not cs[-1].terms:
        cs.pop()
    while cs and not cs[0].terms:
        cs.pop(0)
    return cs


def step_rows(g, names, m, L):
    """The rows of the L-step symbol (nonzero entries, in order of j) for each residue."""
    out = [MPoly.constant(names, 1)]
    for k in range(L):
        s = m ** k
        new = [MPoly(names, {})] * (len(out) + s * (len(g) - 1))
        for i, c in enumerate(out):
            if c.terms:
                for j, d in enumerate(g):
                    if d.terms:
                        new[i + s * j] = new[i + s * j] + c * d
        out = new
    step = m ** L
    return [[c for c in out[r::step] if c.terms] for r in range(step)]


def _matrices(g, names, m):
    n, zero = len(g) - 1, MPoly(names, {})
    return [[[g[m * i - j + e] if 0 <= m * i - j + e <= n else zero for j in range(n)] for i in range(n)]
            for e in range(m)]


def _matmul(x, y, names):
    n = len(x)
    return [[sum((x[i][k] * y[k][j] for k in range(n)), MPoly(names, {})) for j in range(n)] for i in range(n)]


def _det(mat, names):
    n = len(mat)

    @lru_cache(maxsize=None)
    def minor(row, cols):
        if row == n:
            return MPoly.constant(names, 1)
        total, sign = MPoly(names, {}), 1
        for k, c in enumerate(cols):
            if mat[row][c].terms:
                t = mat[row][c] * minor(row + 1, cols[:k] + cols[k + 1:])
                total = total + t if sign > 0 else total - t
            sign = -sign
        return total
    return minor(0, tuple(range(n)))


def _flint(poly, ctx):
    return ctx.from_dict({m: c for m, c in poly.terms.items()})


def _pair_from_product(p, names):
    """``prod_{i<j} (1 - l_i l_j)`` for the MPoly matrix p (in flint's Q[names], converted back): the
    characteristic polynomial sum c_k z^k by Faddeev-LeVerrier, the power sums s_m of the eigenvalues
    by Newton, those of the pair products (s_m^2 - s_2m)/2, their elementary symmetric functions by
    Newton, and the alternating sum."""
    ctx = fmpq_mpoly_ctx.get(tuple(names), "lex")
    n = len(p)
    a = [[_flint(e, ctx) for e in row] for row in p]
    zero, one = ctx.from_dict({}), ctx.from_dict({(0,) * len(names): 1})
    coeff = {n: one}
    mk = [[one if i == j else zero for j in range(n)] for i in range(n)]
    for k in range(1, n + 1):
        am = [[sum((a[i][t] * mk[t][j] for t in range(n)), zero) for j in range(n)] for i in range(n)]
        coeff[n - k] = -sum((am[i][i] for i in range(n)), zero) / k
        mk = [[am[i][j] + (coeff[n - k] if i == j else zero) for j in range(n)] for i in range(n)]
    if n < 2:
        return MPoly.constant(names, 1)
    elem = [(-1) ** k * coeff[n - k] for k in range(n + 1)]
    half = n * (n - 1) // 2
    power = [zero]
    for m in range(1, 2 * half + 1):
        v = sum(((-1) ** (i - 1) * elem[i] * power[m - i] for i in range(1, min(m - 1, n) + 1)), zero)
        power.append(v + (-1) ** (m - 1) * m * elem[m] if m <= n else v)
    qs = [zero] + [(power[m] ** 2 - power[2 * m]) / 2 for m in range(1, half + 1)]
    big = [one]
    for k in range(1, half + 1):
        big.append(sum(((-1) ** (i - 1) * big[k - i] * qs[i] for i in range(1, k + 1)), zero) / k)
    f = sum(((-1) ** k * big[k] for k in range(half + 1)), zero)
    return MPoly(names, {tuple(int(e) for e in m): c for m, c in f.to_dict().items()})


def pair_work(n, word, top):
    """The checker's work count of a ``pair product >= 1`` set: (pairs)^2 products of polynomials of
    degree up to n(n-1) |word| top (top: the largest total degree of an entry of the matrices)."""
    return (n * (n - 1) // 2) ** 2 * (n * (n - 1) * len(word) * top + 1) ** 2


def refuting_polynomial(mats, names, word, test):
    p = mats[int(word[0])]
    for c in word[1:]:
        p = _matmul(p, mats[int(c)], names)
    n, one = len(p), MPoly.constant(names, 1)
    if test == "pair product >= 1":
        return _pair_from_product(p, names)
    if test in ("eigenvalue >= 1", "eigenvalue <= -1"):
        s = MPoly.constant(names, -1 if test == "eigenvalue >= 1" else 1)
        return _det([[(one if i == j else MPoly(names, {})) + s * p[i][j] for j in range(n)] for i in range(n)], names)
    d = _det(p, names)
    return one - d if test == "det >= 1" else one + d


# -- the walk ----------------------------------------------------------------------------

def _terms(lst, names, where):
    if not isinstance(lst, list):
        fail(where, "must be a list of [i, j, coefficient] terms")
    within(where, "a polynomial with terms", len(lst), "MAX_COEFFICIENTS", 64)
    out, seen = {}, []
    for k, t in enumerate(lst):
        if not (isinstance(t, list) and len(t) == 3 and all(isinstance(e, int) and not isinstance(e, bool)
                                                             and 0 <= e <= limits.MAX_DEGREE for e in t[:2])):
            fail(f"{where}[{k}]", f"not a term [i, j, coefficient]: {short(t)}")
        c = rational(t[2], f"{where}[{k}]")
        if c == 0 or (t[0], t[1]) in out:
            fail(f"{where}[{k}]", "a zero or repeated term")
        out[(t[0], t[1])] = c
        seen.append((t[0], t[1]))
    if seen != sorted(seen, reverse=True):
        fail(where, "terms must be sorted by falling exponents")
    return MPoly(names, out)


def _paths(boxes, key, count):
    lst = field(boxes, key, "boxes", list)
    out = []
    for k, e in enumerate(lst):
        where = f"boxes.{key}[{k}]"
        if count:
            if not (isinstance(e, list) and len(e) == 2 and isinstance(e[0], str) and
                    ((isinstance(e[1], int) and not isinstance(e[1], bool)) or (key == "proved" and isinstance(e[1], dict)))):
                fail(where, f"must be [path, integer]{' or [path, polytope]' if key == 'proved' else ''}, got {short(e)}")
            path, extra = e
        else:
            if not isinstance(e, str):
                fail(where, f"must be a path string, got {short(e)}")
            path, extra = e, None
        within(where, "a path of length", len(path), "MAX_REGION_DEPTH")
        if any(c not in "0123" for c in path):
            fail(where, f"path {short(path)} is not a string over 0123")
        out.append((path, extra))
    return out


def _box(window, path):
    x0, x1, y0, y1 = window
    for d in path:
        k = int(d)
        xm, ym = (x0 + x1) / 2, (y0 + y1) / 2
        x0, x1 = (xm, x1) if k & 1 else (x0, xm)
        y0, y1 = (ym, y1) if k >> 1 else (y0, ym)
    return (x0, x1, y0, y1)


def _row_bound_below_one(num, q, rows):
    lo = [min(b) for b in num]
    hi = [max(b) for b in num]
    for ids in rows:
        pos = [num[i] for i in ids if lo[i] >= 0]
        neg = [num[i] for i in ids if lo[i] < 0 and hi[i] <= 0]
        loose = sum(max(-lo[i], hi[i]) for i in ids if lo[i] < 0 < hi[i])
        best = max(sum(p[k] for p in pos) - sum(n[k] for n in neg) for k in range(len(num[0]))) if pos or neg else 0
        if best + loose >= q:
            return False
    return True


def _polytope(ev, n, controls, where):
    """``(vertices, bases)`` of a polytope box, shapes checked (no evaluation)."""
    only_fields(ev, where, {"vertices", "bases"})
    vs = field(ev, "vertices", where, list)
    within(where, "a polytope with vertices", len(vs), "MAX_COEFFICIENTS")
    verts = []
    for j, v in enumerate(vs):
        if not isinstance(v, list) or len(v) != n:
            fail(f"{where}.vertices[{j}]", f"must be a list of {n} rationals")
        verts.append([rational(x, f"{where}.vertices[{j}]") for x in v])
    bases = field(ev, "bases", where, list)
    if len(bases) != controls * len(verts):
        fail(f"{where}.bases", f"must hold one basis per (Bernstein coefficient, matrix, vertex): {controls * len(verts)}")
    for i, b in enumerate(bases):
        if not (isinstance(b, list) and len(b) == n and all(isinstance(x, int) and not isinstance(x, bool)
                                                            and 0 <= x < len(verts) for x in b) and len(set(b)) == n):
            fail(f"{where}.bases[{i}]", f"must be {n} distinct vertex indices")
    return verts, [tuple(b) for b in bases]


def _check_polytope(poly, entries, m, n, degrees, box, where):
    """Every ``V_S^-1 B_{e,k} v_j`` has absolute sum < 1 (B: Bernstein coefficient matrices of T_e on the box)."""
    verts, bases = poly
    num, q = bernstein(_dense(entries, degrees), degrees, box)
    count = (degrees[0] + 1) * (degrees[1] + 1)
    inverses = {}
    it = iter(bases)
    for k in range(count):
        for e in range(m):
            b = fmpq_mat(n, n, [fmpq(num[(e * n + i) * n + j][k], q) for i in range(n) for j in range(n)])
            for j, v in enumerate(verts):
                basis = next(it)
                if basis not in inverses:
                    vs = fmpq_mat(n, n, [verts[c][r] for r in range(n) for c in basis])
                    if vs.rank() != n:
                        fail(where, f"basis {list(basis)} of the polytope is singular")
                    inverses[basis] = vs.inv()
                c = inverses[basis] * (b * fmpq_mat(n, 1, v))
                if sum((abs(c[r, 0]) for r in range(n)), fmpq(0)) >= 1:
                    fail(where, f"vertex {j}: T_{e} (Bernstein coefficient {k}) maps it outside the open polytope")


def check_region(cert, version, kinds=None):
    only_fields(cert, "top level", _TOP)
    field(cert, "generator", "top level", dict)
    name, names, m, alpha = read_scheme(cert)
    cl = field(cert, "claim", "top level", dict)
    only_fields(cl, "claim", _CLAIM)
    l = integer(cl, "smoothness", "claim", 0, "MAX_SMOOTHNESS")
    if any(c.terms for c in conditions(alpha, names, m, l)):
        fail("claim.smoothness", f"the sum rules of C^{l} do not hold identically in {', '.join(names)}: "
                                 "a region certificate needs them on the whole plane")
    win = field(cl, "window", "claim", list)
    if len(win) != 2 or any(not isinstance(w, list) or len(w) != 3 for w in win) or [w[0] for w in win] != list(names):
        fail("claim.window", f"must be [[{names[0]}, LO, HI], [{names[1]}, LO, HI]]")
    window = []
    for k, (_, lo, hi) in enumerate(win):
        a, b = rational(lo, f"claim.window[{k}]"), rational(hi, f"claim.window[{k}]")
        if not a < b:
            fail(f"claim.window[{k}]", "LO must be below HI")
        window += [a, b]
    window = tuple(window)
    gap = rational(field(cl, "area_gap", "claim", str), "claim.area_gap")
    if not 0 < gap < 1:
        fail("claim.area_gap", "must lie strictly between 0 and 1")
    g = derived_symbol(alpha, names, m, l)
    if len(g) < 2:
        fail("scheme", "the derived symbol has fewer than two coefficients")
    n = len(g) - 1
    dx, dy = max(_degrees(c)[0] for c in g), max(_degrees(c)[1] for c in g)

    sets = field(cert, "refuted_sets", "top level", list)
    within("refuted_sets", "a list of length", len(sets), "MAX_COEFFICIENTS")
    parsed = []
    for k, s in enumerate(sets):
        where = f"refuted_sets[{k}]"
        if not isinstance(s, dict):
            fail(where, "must be an object")
        only_fields(s, where, {"word", "test", "polynomial"})
        word, test = field(s, "word", where, str), field(s, "test", where, str)
        within(where, "a word of length", len(word), "MAX_REGION_WORD")
        if not word or any(c not in "0123456789"[:m] for c in word):
            fail(f"{where}.word", f"{short(word)} is not a word over the {m} matrices")
        if test not in TESTS:
            fail(f"{where}.test", f"{short(test)} is not one of {', '.join(TESTS)}")
        parsed.append((word, test, _terms(s["polynomial"], names, f"{where}.polynomial")))

    boxes = field(cert, "boxes", "top level", dict)
    only_fields(boxes, "boxes", {"proved", "refuted", "undecided"})
    proved, refuted, undecided = _paths(boxes, "proved", True), _paths(boxes, "refuted", True), _paths(boxes, "undecided", False)
    leaves = proved + refuted + undecided
    within("boxes", "a number of leaves", len(leaves), "MAX_REGION_BOXES")
    for key, lst in (("proved", proved), ("refuted", refuted), ("undecided", undecided)):
        if [p for p, _ in lst] != sorted(p for p, _ in lst):
            fail(f"boxes.{key}", "paths must be sorted")
    allp = sorted(p for p, _ in leaves)
    for a, b in zip(allp, allp[1:]):
        if b.startswith(a):
            fail("boxes", f"leaf {short(a)} contains leaf {short(b)} (or repeats it): the leaves must not overlap")
    if sum(Fraction(1, 4 ** len(p)) for p in allp) != 1:
        fail("boxes", "the leaves do not cover the window (their areas do not add up to it)")

    # cheap work limits before any evaluation
    if n > limits.MAX_REGION_MATRIX and parsed:
        fail("refuted_sets", f"matrices of order {n} above the limit MAX_REGION_MATRIX = {limits.MAX_REGION_MATRIX}")
    work = 0
    polys = {}
    for k, (path, L) in enumerate(proved):
        if isinstance(L, dict):
            polys[k] = _polytope(L, n, m * (dx + 1) * (dy + 1), f"boxes.proved[{k}]")
            work += len(polys[k][1]) * (2 * n * n + 16) + len(set(polys[k][1])) * n ** 3  # products; inverses
            continue
        if not 1 <= L <= limits.MAX_REGION_STEPS:
            fail(f"boxes.proved[{k}]", f"L = {L} outside 1..MAX_REGION_STEPS = {limits.MAX_REGION_STEPS}")
        work += (1 + n * (m ** L - 1) // (m - 1)) * (L * dx + 1) * (L * dy + 1)
    for k, (path, c) in enumerate(refuted):
        if not 0 <= c < len(parsed):
            fail(f"boxes.refuted[{k}]", f"refers to refuted set {c}, not in the list")
        dfx, dfy = _degrees(parsed[c][2])
        work += (dfx + 1) * (dfy + 1)
    top = max(c.degree() for c in g)
    for word, test, _ in parsed:
        work += 4 ** len(word) * n ** 3  # a crude bound of the products and minors
        if test == "pair product >= 1":
            work += pair_work(n, word, top)
    within("boxes", "the Bernstein work of", work, "MAX_REGION_WORK")

    mats = _matrices(g, names, m)
    for k, (word, test, f) in enumerate(parsed):
        if refuting_polynomial(mats, names, word, test).terms != f.terms:
            fail(f"refuted_sets[{k}].polynomial", f"is not the polynomial of {test!r} for the product {word}")

    rows_cache = {}
    entries_t = [c for t in mats for row in t for c in row]
    for k, (path, L) in enumerate(proved):
        if k in polys:
            _check_polytope(polys[k], entries_t, m, n, (dx, dy), _box(window, path), f"boxes.proved[{k}]")
            continue
        if L not in rows_cache:
            rows = step_rows(g, names, m, L)
            index, entries, idx = {}, [], []
            for row in rows:
                ids = []
                for c in row:
                    key = tuple(sorted(c.terms.items()))
                    if key not in index:
                        index[key] = len(entries)
                        entries.append(c)
                    ids.append(index[key])
                idx.append(ids)
            degs = (L * dx, L * dy)
            rows_cache[L] = (degs, _dense(entries, degs), idx)
        degs, dense, idx = rows_cache[L]
        num, q = bernstein(dense, degs, _box(window, path))
        if not _row_bound_below_one(num, q, idx):
            fail(f"boxes.proved[{k}]", f"box {short(path)}: an L = {L} step row has Bernstein bound >= 1 on it")
    fgrid = {}
    for k, (path, c) in enumerate(refuted):
        if c not in fgrid:
            degs = _degrees(parsed[c][2])
            fgrid[c] = (degs, fmpq_mat(degs[0] + 1, degs[1] + 1, [parsed[c][2].terms.get((i, j), fmpq(0))
                                                                   for i in range(degs[0] + 1)
                                                                   for j in range(degs[1] + 1)]))
        degs, grid = fgrid[c]
        if any(v > 0 for v in _bernstein_grid(grid, degs, _box(window, path))):
            fail(f"boxes.refuted[{k}]", f"box {short(path)}: the polynomial of refuted set {c} is not <= 0 on it")

    w_area = (window[1] - window[0]) * (window[3] - window[2])
    got = {key: sum((fmpq(1, 4 ** len(p)) for p, _ in lst), fmpq(0))
           for key, lst in (("proved", proved), ("refuted", refuted), ("undecided", undecided))}
    want = {"window": w_area, **{k: v * w_area for k, v in got.items()}, **{k + "_fraction": v for k, v in got.items()}}
    areas = field(cl, "areas", "claim", dict)
    only_fields(areas, "claim.areas", _AREAS)
    for key in sorted(_AREAS):
        if rational(field(areas, key, "claim.areas", str), f"claim.areas.{key}") != want[key]:
            fail(f"claim.areas.{key}", f"is not the exact area {want[key]}")
    p, q = names
    return [f"format {FORMAT}, version {version}",
            f"scheme {name!r}: {'binary' if m == 2 else str(m) + '-ary'}, parameters {p}, {q}; source and coefficients verified",
            f"the sum rules of C^{l} hold identically; gamma = {m}^{l} alpha / sigma_{m}^{l + 1}, matrices {n} x {n}",
            f"window {win[0][1]} <= {p} <= {win[0][2]}, {win[1][1]} <= {q} <= {win[1][2]}: {len(leaves)} leaves tile it",
            f"{len(proved) - len(polys)} proved boxes: every L-step row has Bernstein bound < 1 (DGL88 Theorems 3.4, 4.1); "
            f"{len(polys)} by an invariant polytope of the Bernstein coefficient matrices (JSR < 1)",
            f"{len(parsed)} refuted sets re-derived from their products; {len(refuted)} refuted boxes inside them",
            f"areas: proved {want['proved_fraction']}, refuted {want['refuted_fraction']}, "
            f"undecided {want['undecided_fraction']} of the window (area {w_area})"]


def classify_point(cert, point):
    """``(verdict, detail)`` for a rational point ``(x, y)`` of a certificate that
    :func:`check_region` accepted: ``refuted`` if some refuted set has f(point) <= 0 (a theorem at
    every point, inside the window or not), ``proved`` if the point lies in a proved (closed) box,
    else ``undecided``.  Both at once would contradict JSR < 1 <= rho(P): rejected."""
    names = tuple(w[0] for w in cert["claim"]["window"])
    x, y = (fmpq(v.numerator, v.denominator) for v in point)
    refuted = None
    for k, s in enumerate(cert["refuted_sets"]):
        f = _terms(s["polynomial"], names, f"refuted_sets[{k}].polynomial")
        value = sum((c * x ** i * y ** j for (i, j), c in f.terms.items()), fmpq(0))
        if value <= 0:
            refuted = {"set": k, "word": s["word"], "test": s["test"], "value": str(value)}
            break
    window = tuple(rational(v, "claim.window") for w in cert["claim"]["window"] for v in w[1:])
    proved = None
    for path, L in cert["boxes"]["proved"]:
        x0, x1, y0, y1 = _box(window, path)
        if x0 <= x <= x1 and y0 <= y <= y1:
            proved = {"box": [str(x0), str(x1), str(y0), str(y1)],
                      "L": L if isinstance(L, int) else None, "polytope": not isinstance(L, int)}
            break
    if refuted and proved:
        fail("boxes.proved", f"the point is in proved box {proved['box']} and in refuted set {refuted['set']}")
    if refuted:
        return "refuted", refuted
    if proved:
        return "proved", proved
    inside = window[0] <= x <= window[1] and window[2] <= y <= window[3]
    return "undecided", {"inside_window": inside}
