"""The proof method ``curve-polytope``: an invariant polytope on the curve ``F(w, μ) = 0``.

What is verified (JSR.md §6, §7; Guglielmi–Protasov, Found. Comput. Math. 13 (2013)):

1. ``F`` (terms in Q[w, μ], degree ≥ 1 in μ) divides ``det(μ^p I − Π_s(w))`` exactly for every
   start product ``Π_s = T_{word_s}`` (``p = |word_s|``; the checker's own matrices of ``ΔDˡS``,
   determinant by Bareiss over ``fmpq_mpoly``).  So where ``F = 0``, ``μ^p`` is an eigenvalue of
   ``Π_s`` and ``v0_s = adj(Π_s − μ^p I) e_c`` satisfies ``Π_s v0_s = μ^p v0_s``.
2. The vertices ``T_word x_s / μ^{|word|}``, ``x_s`` = ``v0_s`` or a constant start ``q e_k``
   (``units``, numbered after the eigenvector starts); an ``image`` pair ``(i, j) -> k`` is the word
   identity ``i·word_j`` (minus trailing ``word_s`` for an eigenvector start) = ``word_k``, same
   start: exact; an
   ``equals`` pair ``T_i v_j / μ = ±v_k`` is verified as ``F | (T_i P_j μ^{e_k} ∓ P_k μ^{e_j+1})``
   over Q[w, μ] (``v = P / μ^e``; the remainder by the single divisor F is 0 iff it divides).
3. The boxes ``[a, b, m1, m2, s]`` = ``{a ≤ w ≤ b, m1 ≤ μ − s(w − c) ≤ m2}``, ``c = (a + b)/2``
   (contiguous in w; four entries: ``s = 0``; ``μ > 0`` on the box): with ``arb`` balls,
   ``F(w, m1 + s(w − c))``, ``F(w, m2 + s(w − c))`` of strict opposite signs on ``[a, b]`` (mean-value
   form, derivative ``F_w + s F_μ``) and ``∂F/∂μ ≠ 0`` on the box — a unique continuous root ``μ(w)``
   with ``μ(w) − s(w − c) ∈ [m1, m2]``; and for every ``basis`` pair, on the whole box, ``V_S``
   invertible (ball solve) with ``Σ|V_S⁻¹T_i v_j/μ| < 1``: the vertices and images are the exact
   polynomial vectors ``P(w, μ)/μ^e`` (``P = T_word x_s`` over Q[w, μ]), enclosed in centred form in
   ``(w, δ = μ − s(w − c))``, and ``c`` by a mean-value enclosure from the centre, every solve
   preconditioned by an exact matrix ``R`` near ``V_S(centre)⁻¹`` (``V_S⁻¹y = (R V_S)⁻¹ R y``).
   Then ``T_i K ⊆ μ K`` for all i: ``JSR(w) ≤ μ(w)``; with 1., ``JSR(w) = μ(w)``.
4. Each claimed open interval lies in the boxes' range and ``μ(w) < 1`` on it: per box either
   ``m2 < 1``, or ``F(w, 1)`` has no root in the part of the interval in the box and
   ``F(q, m1)``, ``F(q, 1)`` have opposite signs at a rational ``q`` there (exact).
   ``JSR < 1`` there: ``ΔDˡS`` contractive, ``S`` is ``Cˡ`` (DGL88 Theorems 3.4, 4.1).

Any comparison a ball cannot decide rejects.  Work limits before any evaluation.
"""

from flint import arb, arb_mat, arb_poly, fmpq, fmpq_mpoly_ctx, fmpq_poly
from flint import ctx as flint_ctx

from prover.check import jsr_matrices as J
from prover.check.algebraic import Alg, cmp_ext, no_root_between, show
from prover.check.algebraic_json import alg_from_json
from prover.check.evidence import Proved, item_fields
from prover.check.exact import fail, field, only_fields, rational, within
from prover.check.regions import Interval, fmt, union

PRECISION = 128
MAX_F_DEGREE = 64          # degree of F in w and in mu
MAX_WORD = 64              # letters of a vertex word
MAX_START = 16             # letters of a start product
MAX_SIZE = 16              # N of the N x N matrices (the characteristic polynomials are Bareiss over Q[w, mu])
MAX_START_WORK = 64        # N x (letters of a start product): the degree in mu of its characteristic polynomial
MAX_STARTS = 8             # start products of one item
MAX_EQUALS = 256           # equals pairs (each an exact identity over Q[w, mu])
MAX_INTERVALS = 64         # claimed intervals of one item
WORK_SCALE = 10            # curve_work <= WORK_SCALE x MAX_POLYTOPE_WORK (about 0.4 us a unit: some 40 s)


def curve_work(N, vertices, pairs, boxes):
    """The work of one item from its list lengths: boxes x (pairs + vertices) x N^3."""
    return boxes * (pairs + vertices + 1) * (N ** 3 + 8)


def _ctx():
    return fmpq_mpoly_ctx.get(("w", "mu"))


def curve_of(item, where):
    c = field(item, "curve", where, dict)
    only_fields(c, f"{where}.curve", ("variables", "terms"))
    if field(c, "variables", f"{where}.curve", list) != ["w", "mu"]:
        fail(f"{where}.curve.variables", "must be ['w', 'mu']")
    terms = {}
    for t in field(c, "terms", f"{where}.curve", list):
        if not (isinstance(t, list) and len(t) == 3 and type(t[0]) is int and type(t[1]) is int
                and 0 <= t[0] <= MAX_F_DEGREE and 0 <= t[1] <= MAX_F_DEGREE):
            fail(f"{where}.curve.terms", f"a term is [i, j, coefficient] with 0 <= i, j <= {MAX_F_DEGREE}")
        if (t[0], t[1]) in terms:
            fail(f"{where}.curve.terms", f"term {t[:2]} twice")
        q = rational(t[2], f"{where}.curve.terms")
        if q != 0:
            terms[(t[0], t[1])] = q
    if not terms or max(j for _, j in terms) < 1:
        fail(f"{where}.curve", "F must have degree >= 1 in mu")
    return terms


def _mpoly(terms):
    return _ctx().from_dict(dict(terms))


def _lift(p):
    ctx = _ctx()
    w = ctx.gens()[0]
    out = ctx.from_dict({})
    for k, c in enumerate(p.coeffs()):
        out += fmpq(c) * w ** k
    return out


def _det(A):
    """Bareiss (exact divisions in Q[w, mu]; a non-exact one rejects)."""
    ctx = _ctx()
    n = len(A)
    A = [list(r) for r in A]
    sign, prev = 1, ctx.from_dict({(0, 0): 1})
    for k in range(n - 1):
        if A[k][k].is_zero():
            swap = next((r for r in range(k + 1, n) if not A[r][k].is_zero()), None)
            if swap is None:
                return ctx.from_dict({})
            A[k], A[swap] = A[swap], A[k]
            sign = -sign
        for i in range(k + 1, n):
            for j in range(k + 1, n):
                q, r = divmod(A[i][j] * A[k][k] - A[i][k] * A[k][j], prev)
                if not r.is_zero():
                    fail("curve-polytope", "internal: a Bareiss division is not exact")
                A[i][j] = q
        prev = A[k][k]
    return A[n - 1][n - 1] * sign


def divides_charpoly(F, T, word, where):
    ctx = _ctx()
    mu = ctx.gens()[1]
    P = J.product(T, word)
    n = len(P)
    chi = _det([[(mu ** len(word) if i == j else ctx.from_dict({})) - _lift(P[i][j]) for j in range(n)]
                for i in range(n)])
    q, r = divmod(chi, F)
    if not r.is_zero() or q * F != chi:
        fail(where, f"F does not divide det(mu^{len(word)} I - T_{word}(w))")


def reduce_word(word, start):
    while len(word) >= len(start) and word.endswith(start):
        word = word[:-len(start)]
    return word


def _ball(a, b):
    return arb(a).union(arb(b))


def _eval(terms, w, mu):
    s = arb(0)
    for (i, j), c in terms.items():
        s += arb(c) * w ** i * mu ** j
    return s


def _deriv(terms, var):
    out = {}
    for (i, j), c in terms.items():
        k = i if var == 0 else j
        if k:
            key = (i - 1, j) if var == 0 else (i, j - 1)
            out[key] = out.get(key, fmpq(0)) + c * k
    return out


class _Poly:
    """One exact polynomial of Q[w, mu] and its two partial derivatives, each as the coefficient
    polynomials in w of the powers of mu (``arb_poly``; Horner in mu over ``arb_poly`` in w)."""

    __slots__ = ("v", "dw", "dm")

    def __init__(self, p):
        d = {(int(k[0]), int(k[1])): fmpq(c) for k, c in p.to_dict().items()}
        self.v = _by_mu(d)
        self.dw = _by_mu({(i - 1, j): c * i for (i, j), c in d.items() if i})
        self.dm = _by_mu({(i, j - 1): c * j for (i, j), c in d.items() if j})


def _by_mu(d):
    if not d:
        return []
    out = []
    for j in range(max(j for _, j in d) + 1):
        row = {i: c for (i, jj), c in d.items() if jj == j}
        out.append(arb_poly([arb(row.get(i, fmpq(0))) for i in range(max(row) + 1)]) if row else None)
    return out


def _sum_terms(rows, w, mu):
    """``sum_j A_j(w) mu^j`` at balls (an enclosure)."""
    s = arb(0)
    for A in reversed(rows):
        s = s * mu + (A(w) if A is not None else arb(0))
    return s


class _Sheared:
    """The box ``{a <= w <= b, m1 <= mu - s (w - c) <= m2}`` (``c = (a + b)/2``) in the variables
    ``(w, d = mu - s (w - c))``: for ``v = P / mu^e`` the centre value and, on the box, ``v`` and its
    partial derivatives ``v_W = v_w + s v_mu`` and ``v_d = v_mu``."""

    def __init__(self, a, b, m1, m2, s):
        t = abs(s) * (b - a) / 2
        self.W, self.Mu = _ball(a, b), _ball(m1 - t, m2 + t)
        self.cw, self.cm, self.s = arb((a + b) / 2), arb((m1 + m2) / 2), arb(s)
        self.dW, self.dD = self.W - self.cw, _ball(m1, m2) - self.cm

    def vector(self, polys, e):
        """``(v(c), v(B), v_W(B), v_d(B))`` as column balls (mean value theorem on the convex box)."""
        vc, vb, vW, vd = [], [], [], []
        me, me1, mce = self.Mu ** e, self.Mu ** (e + 1), self.cm ** e
        for p in polys:
            pc = _sum_terms(p.v, self.cw, self.cm)
            pw, pm = _sum_terms(p.dw, self.W, self.Mu), _sum_terms(p.dm, self.W, self.Mu)
            pb = pc + (pw + self.s * pm) * self.dW + pm * self.dD
            dmu = pm / me - pb * arb(e) / me1
            vc.append(pc / mce)
            vb.append(pb / me)
            vW.append(pw / me + self.s * dmu)
            vd.append(dmu)
        col = lambda xs: arb_mat([[x] for x in xs])  # noqa: E731
        return col(vc), col(vb), col(vW), col(vd)


def _mid_inverse(M):
    """An exact (radius 0) matrix near ``M^-1`` (``M^-1 y = (R M)^-1 (R y)`` for any invertible ``R``)."""
    inv = M.inv()
    n = M.nrows()
    return arb_mat([[inv[r, k].mid() for k in range(n)] for r in range(n)])


def mu_range(box) -> tuple:
    """The μ range ``[m1 − |s|h/2, m2 + |s|h/2]`` of a box ``[a, b, m1, m2]`` or ``[a, b, m1, m2, s]``
    (sheared, ``h = b − a``; exact)."""
    a, b, m1, m2 = box[:4]
    t = abs(box[4]) * (b - a) / 2 if len(box) > 4 else 0
    return m1 - t, m2 + t


def check_box(where, terms, dw, dmu, polys, basis_pairs, a, b, m1, m2, s):
    """The box ``{a <= w <= b, m1 <= mu - s (w - c) <= m2}`` (module docstring, 3.): the enclosure of the
    branch (with ``G(w, d) = F(w, d + s (w - c))``: ``G(w, m1)``, ``G(w, m2)`` of strict opposite signs
    by the mean-value form ``G(c, m) + (F_w + s F_mu)(B) (W - c)``, and ``F_mu != 0`` on the box),
    then per basis pair the mean-value enclosure ``c(B) ⊂ c(centre) + c_W(B) dW + c_d(B) dd`` with
    ``c_W = V_S^-1 (y_W - V_S,W c)``, every solve preconditioned by an exact matrix ``R`` near
    ``V_S(centre)^-1`` (``V_S`` invertible on the whole box by the ball solve).  ``polys``: the exact
    vertices and images ``(polynomials, e)``, ``v = P / mu^e``."""
    if not a < b:
        fail(where, "a box needs a < b and m1 < m2")
    if not m1 < m2:
        fail(where, "a box needs a < b and m1 < m2")
    B = _Sheared(a, b, m1, m2, s)
    if not B.Mu > 0:
        fail(where, "mu must be positive on the box")
    sides = []
    for m in (m1, m2):
        line = arb(m) + B.s * B.dW
        sides.append(_eval(terms, B.cw, arb(m)) + (_eval(dw, B.W, line) + B.s * _eval(dmu, B.W, line)) * B.dW)
    lo, hi = sides
    if not ((lo < 0 and hi > 0) or (lo > 0 and hi < 0)):
        fail(where, "F(w, m1 + s(w - c)) and F(w, m2 + s(w - c)) are not proved of opposite signs on the box")
    d = _eval(dmu, B.W, B.Mu)
    if not (d > 0 or d < 0):
        fail(where, "dF/dmu is not proved nonzero on the box")
    memo = {}

    def vec(key):
        if key not in memo:
            memo[key] = B.vector(*polys[key])
        return memo[key]

    n = None
    for i, j, S in basis_pairs:
        cols = [vec(("v", k)) for k in S]
        n = len(S)
        V0, VW, Vd = (arb_mat([[cl[part][r, 0] for cl in cols] for r in range(n)]) for part in (0, 2, 3))
        y0, _, yW, yd = vec(("y", i, j))
        try:
            c0 = V0.solve(y0)
            R = _mid_inverse(V0)
            RW, Rd = R * VW, R * Vd
            A = R * V0 + RW * B.dW + Rd * B.dD
            cb = A.solve(R * y0 + (R * yW) * B.dW + (R * yd) * B.dD)
            cs = c0 + A.solve(R * yW - RW * cb) * B.dW + A.solve(R * yd - Rd * cb) * B.dD
        except (ZeroDivisionError, ValueError):
            fail(where, f"basis {S} of (T_{i}, v_{j}) is not proved invertible on the box")
        if not sum((abs(cs[r, 0]) for r in range(n)), arb(0)) < 1:
            fail(where, f"sum |c| < 1 is not proved for (T_{i}, v_{j}) on the box")


def box_polys(T, starts, units, vertices, basis_pairs):
    """``{("v", k): (polys, e), ("y", i, j): (polys, e)}``: the exact vertices ``v_k = P_k / mu^e`` of the
    bases and the images ``T_i v_j / mu = (T_i P_j) / mu^(e_j + 1)`` over Q[w, mu]."""
    need = {k for _, _, S in basis_pairs for k in S} | {j for _, j, _ in basis_pairs}
    V = exact_vertices(T, starts, units, vertices, need)
    ctx = _ctx()
    zero = ctx.from_dict({})
    n = len(T[0])
    TL = [[[_lift(e) for e in row] for row in M] for M in T]
    out = {}
    for k in need:
        P, e = V[k]
        out[("v", k)] = ([_Poly(p) for p in P], e)
    for i, j, _ in basis_pairs:
        P, e = V[j]
        img = [sum((TL[i][r][c] * P[c] for c in range(n) if not TL[i][r][c].is_zero()), zero) for r in range(n)]
        out[("y", i, j)] = ([_Poly(p) for p in img], e + 1)
    return out


def exact_vertices(T, starts, units, vertices, needed):
    """``{k: (P, e)}`` for the vertices ``needed``, ``v = P(w, mu) / mu^e`` over Q[w, mu]:
    ``P = T_word x_s`` (``x_s = adj(Pi - mu^p I) e_c`` or a unit start)."""
    ctx = _ctx()
    mu, zero, one = ctx.gens()[1], ctx.from_dict({}), ctx.from_dict({(0, 0): 1})
    n = len(T[0])
    TL = [[[_lift(e) for e in row] for row in M] for M in T]
    cols = []
    for word, c in starts:
        P = J.product(T, word)
        A = [[(mu ** len(word) if i == j else zero) - _lift(P[i][j]) for j in range(n)] for i in range(n)]
        cols.append([_det([[A[i][j] for j in range(n) if j != r] for i in range(n) if i != c])
                     * (-1) ** (r + c + n - 1) if n > 1 else one for r in range(n)])
    for k, q in units:
        cols.append([ctx.from_dict({(0, 0): q}) if r == k else zero for r in range(n)])
    memo = {}

    def value(s, word):
        if (s, word) not in memo:
            if not word:
                memo[(s, word)] = cols[s]
            else:
                x, M = value(s, word[1:]), TL[int(word[0])]
                memo[(s, word)] = [sum((M[r][k] * x[k] for k in range(n) if not M[r][k].is_zero()), zero)
                                   for r in range(n)]
        return memo[(s, word)]

    return {k: (value(*vertices[k]), len(vertices[k][1])) for k in sorted(needed)}


def check_equalities(F, T, starts, units, vertices, equal_pairs):
    """``T_i v_j / mu = sign v_k`` where ``F = 0``: ``F`` divides ``T_i P_j mu^{e_k} - sign P_k mu^{e_j+1}``
    (one divisor is a Groebner basis of its ideal: remainder 0 iff it divides)."""
    V = exact_vertices(T, starts, units, vertices, {x for _, _, j, k, _ in equal_pairs for x in (j, k)})
    ctx = _ctx()
    mu, zero = ctx.gens()[1], ctx.from_dict({})
    n = len(T[0])
    TL = [[[_lift(e) for e in row] for row in M] for M in T]
    for w, i, j, k, sign in equal_pairs:
        (Pj, ej), (Pk, ek) = V[j], V[k]
        for r in range(n):
            img = sum((TL[i][r][c] * Pj[c] for c in range(n) if not TL[i][r][c].is_zero()), zero)
            if not divmod(img * mu ** ek - Pk[r] * (sign * mu ** (ej + 1)), F)[1].is_zero():
                fail(w, f"T_{i} v_{j} / mu = {sign:+d} v_{k} is not an identity on F = 0")


def _inside_rational(lo, hi):
    """A rational strictly between the Alg ``lo < hi``."""
    while not (lo.hi < hi.lo):
        (lo if (lo.hi - lo.lo) >= (hi.hi - hi.lo) and lo.q is None else hi).refine()
        if lo.q is not None and hi.q is not None:
            break
    x, y = (lo.q if lo.q is not None else lo.hi), (hi.q if hi.q is not None else hi.lo)
    return (x + y) / 2


_ITEM = ("curve", "starts", "units", "vertices", "pairs", "boxes", "intervals")


def curve_interval(item, where, claim, T):
    item_fields(item, where, _ITEM)
    N, m = len(T[0]), len(T)
    if N > MAX_SIZE:
        fail(where, f"curve polytopes need matrices of size <= {MAX_SIZE}, got {N}")
    terms = curve_of(item, where)
    F = _mpoly(terms)
    starts = []
    for k, s in enumerate(field(item, "starts", where, list)):
        w = f"{where}.starts[{k}]"
        only_fields(s, w, ("word", "column"))
        word = J.word_of(field(s, "word", w, str), w, m)
        if len(word) > MAX_START or len(word) * N > MAX_START_WORK:
            fail(w, f"a start product has at most {MAX_START} letters and N x letters <= {MAX_START_WORK}")
        col = field(s, "column", w, int)
        if not 0 <= col < N:
            fail(w, f"column {col} out of range")
        starts.append((word, col))
    if not 1 <= len(starts) <= MAX_STARTS:
        fail(f"{where}.starts", f"1 to {MAX_STARTS} start products")
    units = []
    if len(field(item, "units", where, list)) > N:
        fail(f"{where}.units", f"at most {N} unit starts")
    for k, u in enumerate(field(item, "units", where, list)):
        w = f"{where}.units[{k}]"
        only_fields(u, w, ("unit", "scale"))
        e = field(u, "unit", w, int)
        if not 0 <= e < N:
            fail(w, f"unit {e} out of range")
        q = rational(field(u, "scale", w, str), w)
        if q == 0:
            fail(w, "a unit start needs a nonzero scale")
        units.append((e, q))
    vertices = []
    for k, v in enumerate(field(item, "vertices", where, list)):
        w = f"{where}.vertices[{k}]"
        only_fields(v, w, ("start", "word"))
        s_ = field(v, "start", w, int)
        if not 0 <= s_ < len(starts) + len(units):
            fail(w, f"start {s_} out of range")
        word = field(v, "word", w, str)
        if word:
            J.word_of(word, w, m)
        if len(word) > MAX_WORD:
            fail(w, f"a word has at most {MAX_WORD} letters")
        vertices.append((s_, word))
    pairs = field(item, "pairs", where, list)
    if len(pairs) != m * len(vertices):
        fail(f"{where}.pairs", f"{len(pairs)} pairs for {m} matrices and {len(vertices)} vertices")
    boxes = field(item, "boxes", where, list)
    within(where, "the work of the curve polytope", curve_work(N, len(vertices), len(pairs), len(boxes)),
           "MAX_POLYTOPE_WORK", WORK_SCALE)
    for word, _ in starts:
        divides_charpoly(F, T, word, f"{where}.curve")
    basis_pairs, equal_pairs = [], []
    for n_, p in enumerate(pairs):
        w = f"{where}.pairs[{n_}]"
        i, j = field(p, "matrix", w, int), field(p, "vertex", w, int)
        if (i, j) != divmod(n_, len(vertices)):
            fail(w, f"pairs must be ordered matrix-major: expected {divmod(n_, len(vertices))}")
        if "image" in p:
            only_fields(p, w, ("matrix", "vertex", "image"))
            k = field(p, "image", w, int)
            s_, word = vertices[j]
            want = (s_, reduce_word(str(i) + word, starts[s_][0]) if s_ < len(starts) else str(i) + word)
            if not 0 <= k < len(vertices) or vertices[k] != want:
                fail(w, f"T_{i} v_{j} / mu is not the vertex {k} by the word identity")
        elif "equals" in p:
            only_fields(p, w, ("matrix", "vertex", "equals", "sign"))
            k, sign = field(p, "equals", w, int), field(p, "sign", w, int)
            if not 0 <= k < len(vertices) or sign not in (1, -1):
                fail(w, "equals names a vertex and a sign +1 or -1")
            equal_pairs.append((w, i, j, k, sign))
        else:
            only_fields(p, w, ("matrix", "vertex", "basis"))
            S = field(p, "basis", w, list)
            if len(S) != N or len(set(map(repr, S))) != N or any(type(k) is not int or not 0 <= k < len(vertices)
                                                                 for k in S):
                fail(w, f"a basis is a list of {N} distinct vertex indices")
            basis_pairs.append((i, j, S))
    if not basis_pairs:
        fail(f"{where}.pairs", "no pair with a basis: the vertices are not proved to span")
    if len(equal_pairs) > MAX_EQUALS:
        fail(f"{where}.pairs", f"{len(equal_pairs)} equals pairs: at most {MAX_EQUALS}")
    if equal_pairs:
        check_equalities(F, T, starts, units, vertices, equal_pairs)
    dw, dmu = _deriv(terms, 0), _deriv(terms, 1)
    parsed = []
    old = flint_ctx.prec
    flint_ctx.prec = max(old, PRECISION)
    try:
        polys = box_polys(T, starts, units, vertices, basis_pairs)
        for k, bx in enumerate(boxes):
            w = f"{where}.boxes[{k}]"
            if not (isinstance(bx, list) and len(bx) in (4, 5)):
                fail(w, "a box is [a, b, m1, m2] or [a, b, m1, m2, slope]")
            a, b, m1, m2 = (rational(x, w) for x in bx[:4])
            sl = rational(bx[4], w) if len(bx) == 5 else fmpq(0)
            if parsed and parsed[-1][1] != a:
                fail(w, "the boxes must be contiguous in w")
            check_box(w, terms, dw, dmu, polys, basis_pairs, a, b, m1, m2, sl)
            parsed.append((a, b, m1, m2, sl))
    finally:
        flint_ctx.prec = old
    if not parsed:
        fail(f"{where}.boxes", "no box")
    f1 = fmpq_poly([sum((c for (i, _), c in terms.items() if i == d), fmpq(0))
                    for d in range(max(i for i, _ in terms) + 1)])
    out = []
    if len(field(item, "intervals", where, list)) > MAX_INTERVALS:
        fail(f"{where}.intervals", f"at most {MAX_INTERVALS} intervals")
    for k, iv in enumerate(field(item, "intervals", where, list)):
        w = f"{where}.intervals[{k}]"
        only_fields(iv, w, ("lower", "upper"))
        lo = alg_from_json(field(iv, "lower", w, dict), f"{w}.lower")
        hi = alg_from_json(field(iv, "upper", w, dict), f"{w}.upper")
        if cmp_ext(lo, hi) >= 0 or cmp_ext(Alg.of(parsed[0][0]), lo) > 0 or cmp_ext(hi, Alg.of(parsed[-1][1])) > 0:
            fail(w, f"({show(lo)}, {show(hi)}) is not an interval inside the boxes")
        for a, b, m1, m2, sl in parsed:
            A, B = Alg.of(a), Alg.of(b)
            x = lo if cmp_ext(lo, A) > 0 else A
            y = hi if cmp_ext(hi, B) < 0 else B
            top = m2 + abs(sl) * (b - a) / 2  # mu <= top on the sheared box
            if cmp_ext(x, y) >= 0 or top < 1:
                continue
            if f1.is_zero() or not no_root_between(f1, x, y):
                fail(w, f"mu < 1 is not proved on ({show(x)}, {show(y)})")
            q = _inside_rational(x, y)
            g = fmpq_poly([sum((c * q ** i for (i, jj), c in terms.items() if jj == d), fmpq(0))
                           for d in range(max(j for _, j in terms) + 1)])
            low = m1 + sl * (q - (a + b) / 2)  # mu(q) is the one root of g in [low, low + m2 - m1]
            if low + (m2 - m1) < 1:
                continue
            s1, s0 = g(fmpq(1)), g(low)
            if low >= 1 or s1 == 0 or (s1 > 0) == (s0 > 0):
                fail(w, f"mu < 1 is not proved at {q}")
        out.append(Interval(lo, hi))
    if not out:
        fail(f"{where}.intervals", "no interval claimed")
    line = (f"curve polytope: F of degree {max(j for _, j in terms)} in mu divides the characteristic polynomial "
            f"of {', '.join('T_' + s for s, _ in starts)}; {len(vertices)} vertices, {len(parsed)} boxes; "
            f"JSR = mu(w) there; mu < 1 on {fmt(out)}")
    return out, line


@J.rejecting
def limits(claim, items):
    if not items["curve-polytope"]:
        return None
    T = J.claim_matrices(claim, "evidence (curve-polytope)")
    N = len(T[0])
    total = 0
    for i, item in items["curve-polytope"]:
        w = f"evidence[{i}] (curve-polytope)"
        total += curve_work(N, len(field(item, "vertices", w, list)), len(field(item, "pairs", w, list)),
                            len(field(item, "boxes", w, list)))
    within("evidence (curve-polytope)", "the work of the curve polytopes", total, "MAX_POLYTOPE_WORK", WORK_SCALE)
    return T


@J.rejecting
def verify(claim, items, conditions):
    """The proof method ``curve-polytope``: each item proves ``JSR(w) = μ(w) < 1`` for ``ΔDˡS`` on
    its intervals (DGL88 Theorems 3.4, 4.1: ``S`` is ``Cˡ``)."""
    T, region, lines = limits(claim, items), [], []
    for i, item in items["curve-polytope"]:
        ivs, line = curve_interval(item, f"evidence[{i}] (curve-polytope)", claim, T)
        region.append(ivs)
        lines.append(line)
    return Proved(union(region), [], lines)
