"""The checker of ``prover-jsr-certificate`` (docs/certificate-format.md, "JSR certificates").

A finite family of rational ``N × N`` matrices ``A_0, …, A_{m−1}`` (``matrices``, restated exactly)
and its joint spectral radius: exactly ``μ`` (``claim.exact``, a real algebraic number
``{decimal, minpoly, isolating, latex}``), or a bracket ``[lower, upper]``.

Evidence:

* ``jsr-polytope``: vertices ``v_1 … v_n`` in ``K^N``, ``K = Q(θ)`` (``field``: the exact ``μ`` itself,
  or null for ``Q``), scale ``λ`` (``θ = μ`` for the exact claim, the rational ``lambda`` otherwise),
  and per (matrix ``i``, vertex ``j``) a basis ``S``: the checker solves ``Σ_{k∈S} c_k v_k = A_i v_j / λ``
  over ``K`` (exact elimination; it must be consistent with a unique solution) and decides
  ``Σ_k |c_k| ≤ 1`` by exact signs (:mod:`prover.check.numberfield`); the vertices span ``K^N``
  (rank ``N``).  Then ``‖A_i‖_{absco V} ≤ λ``, so ``JSR ≤ λ`` (Guglielmi–Protasov, Found. Comput.
  Math. 13 (2013); JSR.md §3, §6);
* ``jsr-cycle`` (exact claim): a word ``w`` that is a power of ``claim.product`` and a vertex ``j``
  with ``P(w) v_j = μ^{|w|} v_j``, ``v_j ≠ 0`` (exact in ``K``): ``P(w)`` has the eigenvalue
  ``μ^{|w|}``, so ``JSR ≥ ρ(P(w))^{1/|w|} ≥ μ`` (Rota–Strang); with the polytope, ``JSR = μ``.  Also
  re-derived: ``χ_{P(w)}(μ^{|w|}) = 0`` in ``K`` (μ's minimal polynomial divides ``χ_{P(w)}(x^{|w|})``);
* ``jsr-product`` (bracket): ``ρ(P(w)) ≥ μ^{|w|}`` for a rational ``μ`` (Schur–Cohn on
  ``χ(μ^{|w|} x)``), so ``JSR ≥ μ``;
* ``claim.lower ≤ μ_lower`` and ``claim.upper ≥ λ`` as decimals, exactly; ``claim.charpoly``
  is ``χ_{P(product)}``, re-derived.

Words are digit strings, ``P("ε_1…ε_k") = A_{ε_1} ⋯ A_{ε_k}``.  Work limits (``MAX_JSR_WORK``)
are checked before any arithmetic.
"""

from flint import fmpq, fmpq_mat, fmpq_poly

from prover.check import numberfield as NF
from prover.check.algebraic import Alg, cmp_q, schur_cohn
from prover.check.algebraic_json import alg_from_json
from prover.check.limits import MAX_JSR_SIZE, MAX_JSR_VERTICES, MAX_JSR_WORD
from prover.check.exact import NONE, decimal, fail, field, only_fields, poly_text, rational, short, top_level, within

FORMAT, VERSION = "prover-jsr-certificate", 1
THEOREM = ("Rota-Strang (1960): JSR >= rho(P)^(1/k) for every product P of k matrices; Guglielmi-Protasov, "
           "Found. Comput. Math. 13 (2013): if absco(V) spans R^N and A_i V is in lambda absco(V) for every i, "
           "then JSR <= lambda; an eigenvector of a product in V with eigenvalue lambda^k makes both ends meet")
_TOP = {"format", "version", "matrices", "claim", "evidence", "notes", "generator"}
MAX_SIZE, MAX_VERTICES, MAX_WORD = MAX_JSR_SIZE, MAX_JSR_VERTICES, MAX_JSR_WORD


def _matrices(cert):
    ms = field(cert, "matrices", "top level", list)
    if not ms:
        fail("matrices", "needs at least one matrix")
    within("matrices", "the number of matrices", len(ms), "MAX_ARITY")
    out = []
    N = None
    for k, m in enumerate(ms):
        w = f"matrices[{k}]"
        if not isinstance(m, list) or not m:
            fail(w, "must be a non-empty list of rows")
        if N is None:
            N = len(m)
            if N > MAX_SIZE:
                fail(w, f"order {N} is above the limit MAX_JSR_SIZE = {MAX_SIZE}")
        if len(m) != N or any(not isinstance(r, list) or len(r) != N for r in m):
            fail(w, f"must be {N} x {N} (every matrix of the family has the order of the first)")
        out.append(fmpq_mat(N, N, [rational(x, f"{w}[{i}][{j}]") for i, r in enumerate(m) for j, x in enumerate(r)]))
    return out


def _word(s, where, m):
    if not isinstance(s, str) or not s or any(c not in "0123456789"[:m] for c in s):
        fail(where, f"must be a non-empty word over the letters 0..{m - 1}, got {short(s)}")
    if len(s) > MAX_WORD:
        fail(where, f"{len(s)} letters, above the limit MAX_JSR_WORD = {MAX_WORD}")
    return s


def _product(A, word):
    P = A[int(word[0])]
    for c in word[1:]:
        P = P * A[int(c)]
    return P


def _element(F, e, where):
    if not isinstance(e, list) or len(e) > F.degree:
        fail(where, f"an element of the field is a list of at most {F.degree} rationals, got {short(e)}")
    cs = [rational(c, f"{where}[{i}]") for i, c in enumerate(e)]
    if cs and cs[-1] == 0:
        fail(where, "an element has no trailing zero coefficient")
    return fmpq_poly(cs)


def _apply(F, A, v):
    N = A.nrows()
    return [F.reduce(sum((v[j] * A[i, j] for j in range(N) if A[i, j] != 0 and not v[j].is_zero()), fmpq_poly([])))
            for i in range(N)]


def closure(item, where, A, F, lam):
    """Verify ``A_i v_j ∈ λ absco(V)`` for every pair; returns the vertices."""
    N = A[0].nrows()
    vs = field(item, "vertices", where, list)
    if not vs:
        fail(f"{where}.vertices", "needs at least one vertex")
    V = []
    for j, v in enumerate(vs):
        if not isinstance(v, list) or len(v) != N:
            fail(f"{where}.vertices[{j}]", f"must be {N} field elements")
        V.append([_element(F, x, f"{where}.vertices[{j}][{r}]") for r, x in enumerate(v)])
    if NF.rank(F, V) != N:
        fail(f"{where}.vertices", f"do not span: rank below {N}")
    pairs = field(item, "pairs", where, list)
    if len(pairs) != len(A) * len(V):
        fail(f"{where}.pairs", f"{len(pairs)} pairs for {len(A)} matrices and {len(V)} vertices")
    inv = F.inverse(lam)
    for n, pair in enumerate(pairs):
        w = f"{where}.pairs[{n}]"
        only_fields(pair, w, ("matrix", "vertex", "basis"))
        i, j = field(pair, "matrix", w, int), field(pair, "vertex", w, int)
        if (i, j) != divmod(n, len(V)):
            fail(w, f"pairs must be ordered matrix-major: expected {divmod(n, len(V))}, got {(i, j)}")
        basis = field(pair, "basis", w, list)
        if len(basis) > N or any(type(k) is not int or not 0 <= k < len(V) for k in basis) or \
                len(set(basis)) != len(basis):
            fail(f"{w}.basis", f"must be at most {N} distinct vertex indices, got {short(basis)}")
        x = [F.reduce(y * inv) for y in _apply(F, A[i], V[j])]
        if not basis:
            if any(not y.is_zero() for y in x):
                fail(w, f"an empty basis needs A_{i} v_{j} = 0")
            continue
        c = NF.solve(F, [V[k] for k in basis], x)
        if c is None:
            fail(w, f"A_{i} v_{j} / lambda is not a combination of the vertices {basis} (or they are dependent)")
        total = fmpq_poly([])
        for ck in c:
            total = total + F.abs(ck)
        if F.sign(total - fmpq_poly([1])) > 0:
            fail(w, f"sum |c_k| > 1 for A_{i} v_{j} / lambda on the basis {basis}: not in the polytope")
    return V


def work(item, where, N, m, degree):
    """The checker's work for a polytope item, from its sizes (before any arithmetic): (pairs + vertices)
    x N^2 x (degree + 1)^2 x (1 + the longest coefficient string / 64)."""
    vs = item.get("vertices") if isinstance(item, dict) else None
    n = len(vs) if isinstance(vs, list) else 0
    if n > MAX_VERTICES:
        fail(f"{where}.vertices", f"{n} vertices, above the limit MAX_JSR_VERTICES = {MAX_VERTICES}")
    longest = max((len(c) for v in vs for x in v if isinstance(x, list) for c in x if isinstance(c, str))
                  if n and all(isinstance(v, list) for v in vs) else [0], default=0)
    return (m * n + n) * N * N * (degree + 1) ** 2 * (1 + longest // 64)


def _dec(s, where):
    d = decimal(s, where)[0]
    return fmpq(d.numerator, d.denominator)


work_of = work


def check_jsr(cert, version=VERSION, kinds=None):
    top_level(cert, _TOP)
    A = _matrices(cert)
    m, N = len(A), A[0].nrows()
    cl = field(cert, "claim", "top level", dict)
    only_fields(cl, "claim", ("theorem", "product", "charpoly", "exact", "lower", "upper"))
    if field(cl, "theorem", "claim", str) != THEOREM:
        fail("claim.theorem", f"is not the checker's theorem: {THEOREM!r}")
    product = _word(field(cl, "product", "claim", str), "claim.product", m)
    chi = _product(A, product).charpoly()
    shown = field(cl, "charpoly", "claim", list)
    if shown != [str(fmpq(c)) for c in chi.coeffs()]:
        fail("claim.charpoly", f"is not the characteristic polynomial of P({product}): {chi}")
    exact = field(cl, "exact", "claim", dict, NONE)
    lower, upper = _dec(field(cl, "lower", "claim", str), "claim.lower"), _dec(field(cl, "upper", "claim", str),
                                                                              "claim.upper")
    items = field(cert, "evidence", "top level", list)
    kinds_expected = ["jsr-polytope", "jsr-cycle"] if exact is not None else ["jsr-polytope", "jsr-product"]
    if len(items) != 2 or any(not isinstance(it, dict) or it.get("kind") != k for it, k in zip(items, kinds_expected)):
        fail("evidence", f"must be the two items {kinds_expected} in this order")
    poly_item, second = items
    if exact is not None:
        mu = alg_from_json(exact, "claim.exact")
        if cmp_q(mu, fmpq(0)) <= 0:
            fail("claim.exact", "a joint spectral radius certified this way is positive")
        degree = mu.poly.degree()
    else:
        degree = 1
    words = len(product) + min(len(second.get("word")) if isinstance(second.get("word"), str) else 0, MAX_WORD + 1)
    work = work_of(poly_item, "evidence[0]", N, m, degree) + words * N ** 3 * m
    within("evidence", "the work of the polytope and the words", work, "MAX_JSR_WORK")
    lines = [f"format {FORMAT}, version {version}", f"{m} matrices of order {N}; P({product}) has characteristic "
             f"polynomial {chi}"]
    if exact is not None:
        only_fields(poly_item, "evidence[0]", ("kind", "field", "vertices", "pairs"))
        if field(poly_item, "field", "evidence[0]", dict) != exact:
            fail("evidence[0].field", "must be claim.exact: the polytope of the exact claim lives in Q(mu)")
        F = NF.Field(mu, "evidence[0]")
        theta = fmpq_poly([0, 1]) if degree > 1 else fmpq_poly([mu.q])
        V = closure(poly_item, "evidence[0] (jsr-polytope)", A, F, theta)
        only_fields(second, "evidence[1]", ("kind", "word", "vertex"))
        word = _word(field(second, "word", "evidence[1]", str), "evidence[1].word", m)
        if len(word) % len(product) or word != product * (len(word) // len(product)):
            fail("evidence[1].word", f"must be a power of claim.product {product!r}")
        j = field(second, "vertex", "evidence[1]", int)
        if not 0 <= j < len(V) or all(x.is_zero() for x in V[j]):
            fail("evidence[1].vertex", "must be the index of a nonzero vertex")
        image = _apply(F, _product(A, word), V[j])
        power = fmpq_poly([1])
        for _ in range(len(word)):
            power = F.reduce(power * theta)
        if any(not F.reduce(y - power * x).is_zero() for y, x in zip(image, V[j])):
            fail("evidence[1]", f"P({word}) v_{j} is not mu^{len(word)} v_{j}: mu is not reached by the product")
        at_power = fmpq_poly([])  # implied by the identity, re-derived: mu's minimal polynomial divides
        for c in reversed(_product(A, word).charpoly().coeffs()):  # chi_{P(word)}(x^|word|)
            at_power = F.reduce(at_power * power + fmpq_poly([c]))
        if not at_power.is_zero():
            fail("claim.exact.minpoly", f"mu^{len(word)} is not a root of the characteristic polynomial of P({word})")
        lo_ok = cmp_q(Alg(mu.poly, mu.lo, mu.hi), lower) >= 0
        hi_ok = cmp_q(Alg(mu.poly, mu.lo, mu.hi), upper) <= 0
        if not lo_ok:
            fail("claim.lower", f"{cl['lower']} is above the exact value")
        if not hi_ok:
            fail("claim.upper", f"{cl['upper']} is below the exact value")
        lines.append(f"invariant polytope: {len(V)} vertices in Q(mu)^{N}, [Q(mu):Q] = {degree}; every A_i v_j in "
                     f"mu absco(V), so JSR <= mu")
        lines.append(f"P({word}) v_{j} = mu^{len(word)} v_{j}, so JSR >= mu: JSR = mu exactly, the root of "
                     f"{poly_text(fmpq_poly(exact['minpoly']))} in [{exact['isolating'][0]}, {exact['isolating'][1]}] "
                     f"(≈ {exact['decimal']})")
        return lines
    only_fields(poly_item, "evidence[0]", ("kind", "field", "lambda", "vertices", "pairs"))
    if field(poly_item, "field", "evidence[0]", NONE) is not None:
        fail("evidence[0].field", "a bracket's polytope has rational vertices (field null)")
    lam = rational(field(poly_item, "lambda", "evidence[0]", str), "evidence[0].lambda")
    if not lam > 0:
        fail("evidence[0].lambda", "must be positive")
    F = NF.Field(Alg.of(lam), "evidence[0]")
    V = closure(poly_item, "evidence[0] (jsr-polytope)", A, F, fmpq_poly([lam]))
    only_fields(second, "evidence[1]", ("kind", "word", "mu"))
    word = _word(field(second, "word", "evidence[1]", str), "evidence[1].word", m)
    mu = rational(field(second, "mu", "evidence[1]", str), "evidence[1].mu")
    if not mu > 0:
        fail("evidence[1].mu", "must be positive")
    k = mu ** len(word)
    c = _product(A, word).charpoly()
    if schur_cohn(fmpq_poly([x * k ** e for e, x in enumerate(c.coeffs())])):
        fail("evidence[1]", f"rho(P({word})) >= ({mu})^{len(word)} does not hold")
    if not lower <= mu:
        fail("claim.lower", f"{cl['lower']} is above the product bound {mu}")
    if not upper >= lam:
        fail("claim.upper", f"{cl['upper']} is below the polytope bound {lam}")
    lines.append(f"invariant polytope: {len(V)} rational vertices; every A_i v_j in lambda absco(V), lambda = {lam}: "
                 f"JSR <= {cl['upper']}")
    lines.append(f"rho(P({word})) >= ({mu})^{len(word)}: JSR >= {cl['lower']}")
    return lines
