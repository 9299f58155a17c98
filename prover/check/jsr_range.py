"""The checker of ``prover-jsr-range-certificate`` (docs/certificate-format.md, "JSR range certificates").

A family of ``N × N`` matrices ``A_0(t), …, A_{m−1}(t)`` with entries in Q[t] (``matrices``: ascending
coefficient lists; ``param`` the name of ``t``), a scale ``c > 0`` and pieces ``[a, b]`` of ``param_range``.
For each piece one ``jsr-curve`` item, verified as a ``curve-polytope`` item is
(:func:`prover.check.curve_polytope.curve_interval`) for the matrices ``T_i = A_i / c``: ``F`` divides
``det(μ^p I − T_word(t))`` for each start product, the boxes ``[a_k, b_k] × [m1, m2]`` enclose a unique branch
``μ(t)`` of ``F(t, ·)`` and prove the polytope on them, so ``JSR(T(t)) = μ(t)`` and
``JSR(A(t)) = c μ(t) = ρ(A_word(t))^{1/p}`` for every ``t`` of the boxes.  Besides: the boxes cover exactly
``[lower_end, upper_end]``; ``product`` is the first start word; ``lower ≤ c min m1`` and ``upper ≥ c max m2``
(exact rationals).  Work limits before any evaluation (``WORK_SCALE × MAX_POLYTOPE_WORK``).
"""


from flint import fmpq, fmpq_poly

from prover.check import curve_polytope as C
from prover.check.exact import decimal, fail, field, only_fields, rational, top_level, within

FORMAT, VERSION = "prover-jsr-range-certificate", 1
THEOREM = ("Rota-Strang (1960): JSR >= rho(P)^(1/k) for every product P of k matrices; Guglielmi-Protasov, "
           "Found. Comput. Math. 13 (2013), with the eigenvalue as a variable on the curve F(t, mu) = 0: if the "
           "polytope of the vertices T_u v0(t, mu) / mu^|u| is mapped into mu times itself by every A_i(t) / c on "
           "boxes enclosing the branch mu(t), then JSR(A(t)) = c mu(t) there")
_TOP = {"format", "version", "param", "matrices", "claim", "evidence", "notes", "generator"}
MAX_MATRICES = 10
MAX_DEGREE = 32


def _matrices(cert, c):
    ms = field(cert, "matrices", "top level", list)
    if not 1 <= len(ms) <= MAX_MATRICES:
        fail("matrices", f"1 to {MAX_MATRICES} matrices")
    N, out = None, []
    for k, m in enumerate(ms):
        w = f"matrices[{k}]"
        if not isinstance(m, list) or not m:
            fail(w, "must be a non-empty list of rows")
        N = len(m) if N is None else N
        if N > C.MAX_SIZE:
            fail(w, f"order {N} is above the curve polytopes' limit {C.MAX_SIZE}")
        if len(m) != N or any(not isinstance(r, list) or len(r) != N for r in m):
            fail(w, f"is not {N} x {N}")
        rows = []
        for i, r in enumerate(m):
            row = []
            for j, e in enumerate(r):
                we = f"{w}[{i}][{j}]"
                if not isinstance(e, list) or not 1 <= len(e) <= MAX_DEGREE + 1:
                    fail(we, f"an entry is a list of 1 to {MAX_DEGREE + 1} coefficients")
                row.append(fmpq_poly([rational(x, we) for x in e]) / c)
            rows.append(row)
        out.append(rows)
    return out


def _dec(s, where):
    x = decimal(s, where)[0]
    return fmpq(x.numerator, x.denominator)


def check_jsr_range(cert, version=VERSION, kinds=None):
    top_level(cert, _TOP)
    param = field(cert, "param", "top level", str)
    if not param.isidentifier():
        fail("param", "must be a name")
    cl = field(cert, "claim", "top level", dict)
    only_fields(cl, "claim", ("theorem", "param_range", "scale", "pieces"))
    if field(cl, "theorem", "claim", str) != THEOREM:
        fail("claim.theorem", f"is not the checker's theorem: {THEOREM!r}")
    c = rational(field(cl, "scale", "claim", str), "claim.scale")
    if not c > 0:
        fail("claim.scale", "must be positive")
    T = _matrices(cert, c)
    window = field(cl, "param_range", "claim", list)
    if len(window) != 2:
        fail("claim.param_range", "must be [lower, upper]")
    lo, hi = (rational(x, f"claim.param_range[{i}]") for i, x in enumerate(window))
    if not lo < hi:
        fail("claim.param_range", "needs lower < upper")
    pieces = field(cl, "pieces", "claim", list)
    items = field(cert, "evidence", "top level", list)
    if not pieces or len(items) != len(pieces):
        fail("evidence", f"one jsr-curve item per piece: {len(items)} items for {len(pieces)} pieces")
    N, total = len(T[0]), 0
    for n, it in enumerate(items):
        w = f"evidence[{n}]"
        if not isinstance(it, dict) or field(it, "kind", w, str) != "jsr-curve" or field(it, "piece", w, int) != n:
            fail(w, f"must be the jsr-curve item of piece {n}")
        total += C.curve_work(N, len(field(it, "vertices", w, list)), len(field(it, "pairs", w, list)),
                              len(field(it, "boxes", w, list)))
    within("evidence (jsr-curve)", "the work of the curve polytopes", total, "MAX_POLYTOPE_WORK", C.WORK_SCALE)
    lines = [f"format {FORMAT}, version {version}"]
    previous = lo
    for k, (pc, item) in enumerate(zip(pieces, items)):
        w, wi = f"claim.pieces[{k}]", f"evidence[{k}] (jsr-curve)"
        only_fields(pc, w, ("lower_end", "upper_end", "product", "lower", "upper"))
        a, b = (rational(field(pc, e, w, str), f"{w}.{e}") for e in ("lower_end", "upper_end"))
        if not (previous <= a < b <= hi):
            fail(w, "pieces must lie in claim.param_range, in increasing order, without overlap")
        previous = b
        _, line = C.curve_interval({x: v for x, v in item.items() if x != "piece"}, wi, None, T)
        boxes = [[rational(x, f"{wi}.boxes") for x in bx] for bx in item["boxes"]]
        if boxes[0][0] != a or boxes[-1][1] != b:
            fail(w, f"the piece [{a}, {b}] is not the range [{boxes[0][0]}, {boxes[-1][1]}] of its boxes")
        word = field(item["starts"][0], "word", f"{wi}.starts[0]", str)
        if field(pc, "product", w, str) != word:
            fail(f"{w}.product", f"is not the first start product {word!r} of the curve polytope")
        low, up = _dec(field(pc, "lower", w, str), f"{w}.lower"), _dec(field(pc, "upper", w, str), f"{w}.upper")
        if not low <= c * min(C.mu_range(bx)[0] for bx in boxes):
            fail(f"{w}.lower", f"{pc['lower']} is not below {c} mu(t) on the piece")
        if not up >= c * max(C.mu_range(bx)[1] for bx in boxes):
            fail(f"{w}.upper", f"{pc['upper']} is not above {c} mu(t) on the piece")
        lines.append(f"JSR on {param} in [{a}, {b}]: exactly {c} mu({param}) = rho(A_{word}({param}))^(1/{len(word)}), "
                     f"in [{pc['lower']}, {pc['upper']}] ({line})")
    return lines
