"""Re-derivation of the schemes a certificate talks about (DGL88 §2-§4), of any arity m.

A :class:`Laurent` polynomial in z has ``fmpq_poly`` coefficients in the parameter w
(constants when there is none or after a value is substituted); no zero
coefficient at either end; zero is ``Laurent(0, [])``.

Arity m (``f_{mi+e} = sum_j r_e[j] f_{i+j}``, ``e = 0..m-1``; Dyn 1992): the mask is
``alpha_{e-mj} = r_e[j]``, normalised so that the highest exponent is ``m - 1``; every
binary statement holds with ``2`` replaced by ``m`` and ``1+z`` by
``sigma_m(z) = 1 + z + ... + z^{m-1}``.  Every function takes ``m`` (default 2).
"""

from typing import NamedTuple

from flint import fmpq, fmpq_mat, fmpq_poly

from prover.check.exact import fail, within

ZERO, ONE = fmpq_poly([]), fmpq_poly([1])


# ------------------------------------------------------ Laurent polynomials in z
class Laurent(NamedTuple):
    """``sum_i coeffs[i] z^(low + i)``."""
    low: int
    coeffs: list


def laurent(low, cs):
    i, j = 0, len(cs)
    while j > 0 and cs[j - 1].is_zero():
        j -= 1
    while i < j and cs[i].is_zero():
        i += 1
    return Laurent(low + i, list(cs[i:j])) if i < j else Laurent(0, [])


def coeff(a, n):
    return a.coeffs[n - a.low] if 0 <= n - a.low < len(a.coeffs) else ZERO


def at_one(a):
    """``a(1)``, a polynomial in w."""
    return sum(a.coeffs, ZERO)


def lmul(a, b):
    out = [ZERO] * max(len(a.coeffs) + len(b.coeffs) - 1, 0)
    ys = [(j, y) for j, y in enumerate(b.coeffs) if not y.is_zero()]
    for i, x in enumerate(a.coeffs):
        if not x.is_zero():
            for j, y in ys:
                out[i + j] += x * y
    return laurent(a.low + b.low, out)


def dilate(a, k):
    """``a(z^k)``."""
    out = [ZERO] * (k * (len(a.coeffs) - 1) + 1)
    out[::k] = a.coeffs
    return laurent(k * a.low, out)


def div_sigma(a, m):
    """``(q, [r_0..r_{m-2}])`` with ``a = sigma_m q + z^low sum_i r_i z^i`` (long division by the
    monic ``sigma_m``, from the highest coefficient); ``m = 2`` is :func:`div_one_plus_z`."""
    if m == 2:
        q, r = div_one_plus_z(a)
        return q, [r]
    cs = list(a.coeffs)
    if len(cs) < m:
        return Laurent(0, []), cs + [ZERO] * (m - 1 - len(cs))
    q = [ZERO] * (len(cs) - m + 1)
    for k in range(len(cs) - 1, m - 2, -1):
        c = cs[k]
        q[k - m + 1] = c
        for i in range(k - m + 1, k + 1):
            cs[i] = cs[i] - c
    return laurent(a.low, q), cs[:m - 1]


def div_one_plus_z(a):
    """``(q, r)`` with ``a = (1+z) q + r z^low``; ``r`` is a polynomial in w."""
    cs, q = a.coeffs, []
    acc = ZERO
    for c in reversed(cs[1:]):  # synthetic division by z + 1, highest coefficient first
        acc = c - acc
        q.append(acc)
    return laurent(a.low, q[::-1]), (cs[0] - acc if cs else ZERO)


def substitute(a, v):
    """The Laurent polynomial at ``w = v``."""
    return laurent(a.low, [fmpq_poly([c(v)]) for c in a.coeffs])


# --------------------------------------------------------------- the schemes
def symbol(even, odd):
    """``alpha(z) = sum_l a_l z^{-2l} + b_l z^{1-2l}`` (DGL (2.1)), lists of equal length."""
    cs = [ZERO] * (2 * len(even))
    cs[-1::-2], cs[-2::-2] = odd, even  # exponents 1, -1, -3, ... and 0, -2, -4, ...
    return laurent(2 - 2 * len(even), cs)


def rules_symbol(ev, od, where="scheme"):
    """The symbol (DGL (2.1)) of the rules ``a = ev``, ``b = od`` (polynomials); rejects
    unequal or empty lists and a non-normalised ``b_0 = 0``."""
    if not ev or len(ev) != len(od):
        fail(where, "even and odd must be nonempty and of equal length")
    if od[0].is_zero():
        fail(f"{where}.odd[0]", "b_0 is identically zero (the scheme is not normalised)")
    return symbol(ev, od)


def scheme_symbol(rules, where="scheme"):
    """The symbol ``alpha_{e - m j} = rules[e][j]`` of m >= 2 rules (lists of polynomials of one
    nonempty length); rejects unequal or empty lists and a non-normalised ``r_{m-1}[0] = 0``.
    For two rules it is :func:`rules_symbol`."""
    m = len(rules)
    if m == 2:
        return rules_symbol(rules[0], rules[1], where)
    n = len(rules[0]) if rules else 0
    if m < 2 or not n or any(len(r) != n for r in rules):
        fail(where, "the m >= 2 rules must be nonempty and of equal length")
    if rules[m - 1][0].is_zero():
        fail(f"{where}.rules[{m - 1}][0]", "is identically zero (the scheme is not normalised)")
    cs = [ZERO] * (m * n)  # exponents -m(n-1) .. m-1
    for e, rule in enumerate(rules):
        for j, c in enumerate(rule):
            cs[e - m * j + m * (n - 1)] = c
    return laurent(-m * (n - 1), cs)


def implicit_symbol(bs, offset, where="scheme"):
    """K98 (2), (11): the implicit rule with coefficients ``beta`` (polynomials, the first at
    ``offset``) as ``(num, den)``, ``H = num/den``: ``num_n = ±beta_{-n-offset}`` (minus for
    odd n), ``den_n = beta_{-n-offset}`` for even n only."""
    if not bs:
        fail(f"{where}.implicit", "empty")
    hi = offset + len(bs) - 1
    ns = range(-hi, -offset + 1)
    return (laurent(-hi, [bs[-n - offset] if n % 2 == 0 else -bs[-n - offset] for n in ns]),
            laurent(-hi, [bs[-n - offset] if n % 2 == 0 else ZERO for n in ns]))


def rules_of(a, m=2):
    """The rules ``r_e[j] = alpha_{e - m j}``, ``j = 0..J``, ``J = (m - 1 - lowest exponent) // m``,
    of a symbol whose highest exponent is ``m - 1``; binary: DGL's ``(a_l, b_l)``, ``l = 0..m``."""
    J = (m - 1 - a.low) // m
    return tuple([coeff(a, e - m * j) for j in range(J + 1)] for e in range(m))


def normalise(a, m=2):
    """Shift so that the highest exponent is ``m - 1`` (only translates the limit)."""
    return Laurent(m - len(a.coeffs), a.coeffs) if a.coeffs else a


def taylor_at_minus_one(a, k, m=2):
    """The remainders of k divisions by ``sigma_m`` (m - 1 each); binary: the first k coefficients
    c_i of ``z^{-low} a = sum c_i (1+z)^i``.  ``sigma_m^k | a`` exactly where all vanish."""
    out = []
    for _ in range(k):
        a, r = div_sigma(a, m)
        out += r
    return out


def multiplicity(a, m=2):
    """Largest k with sigma_m^k | a identically (``a != 0``; binary ``(1+z)^k``)."""
    if not a.coeffs:
        fail("scheme", "the symbol is identically zero")
    k = 0
    while True:
        a, r = div_sigma(a, m)
        if any(not x.is_zero() for x in r):
            return k
        k += 1


def difference_symbol(alpha, l, t, m=2):
    """``m^l z^{(l+t)(m-1)} alpha(z) / sigma_m(z)^{l+t}``: the symbol of Delta^t D^l S
    (binary ``2^l z^{l+t} alpha(z) / (1+z)^{l+t}``)."""
    g = alpha
    for _ in range(l + t):
        g, r = div_sigma(g, m)
        if any(not x.is_zero() for x in r):
            fail("internal", f"sigma_{m}^{l + t} does not divide alpha")
    return laurent(g.low + (l + t) * (m - 1), [c * m ** l for c in g.coeffs])


def lstep_rows(gamma, L, m=2):
    """``rows[r]`` = the nonzero Gamma_n with n = r (mod m^L), increasing n, of
    ``Gamma(z) = gamma(z) gamma(z^m) ... gamma(z^{m^{L-1}})``."""
    G = Laurent(0, [ONE])
    for k in range(L):
        G = lmul(G, dilate(gamma, m ** k))
    rows = [[] for _ in range(m ** L)]
    for i, c in enumerate(G.coeffs):
        if not c.is_zero():
            rows[(G.low + i) % m ** L].append(c)
    return rows


def lstep_norm_const(gamma, L, m=2):
    """``max_r sum |Gamma_n|`` (n = r mod m^L) for a symbol with constant coefficients: the
    product ``gamma(z) gamma(z^m) ... gamma(z^{m^{L-1}})`` as one rational polynomial in z."""
    cs = [c.coeffs()[0] if not c.is_zero() else fmpq(0) for c in gamma.coeffs]
    G = fmpq_poly([1])
    for k in range(L):
        spread = [fmpq(0)] * (m ** k * (len(cs) - 1) + 1)
        spread[::m ** k] = cs
        G *= fmpq_poly(spread)
    sums = [fmpq(0)] * m ** L
    low = gamma.low * sum(m ** k for k in range(L))  # the lowest exponent of Gamma
    for i, c in enumerate(G.coeffs()):
        sums[(low + i) % m ** L] += abs(c)
    return max(sums)


def window(alpha, m=2):
    """The number W of control points f_i..f_{i+W-1} (W >= 1) from which the rules give
    f_{mi+e}..f_{mi+e+W-1} for every e = 0..m-1: the new point at position p = e + k
    (k < W) is f_{m(i+q)+r}, q = p // m, r = p % m, and uses f_{i+q}..f_{i+q+J_r}
    (J_r the last index with r_r[j] not identically 0), so W - 1 >= q + J_r is needed for
    every p <= W + m - 2.  For m = 2 this is DGL's M - 1 (2.9): 2m+1 if a_m != 0, else 2m."""
    last = [max([j for j, c in enumerate(r) if not c.is_zero()] + [0]) for r in rules_of(alpha, m)]
    W = 1
    while max(p // m + last[p % m] for p in range(W + m - 1)) > W - 1:
        W += 1
    return W


def generator_matrix(alpha, m=2):
    """DGL (2.9) for a symbol with highest exponent ``m - 1``: order ``M = W + m - 1``
    (:func:`window`; binary: ``2m+2`` if ``a_m`` is not identically 0, else ``2m+1``, and
    at least 2), ``A[p][p // m + j] = r_{p % m}[j]`` (0-based; binary ``A[2i][i+j] = a_j``,
    ``A[2i+1][i+j] = b_j``), entries outside ``M x M`` dropped."""
    rules = rules_of(alpha, m)
    M = window(alpha, m) + m - 1
    A = [[ZERO] * M for _ in range(M)]
    for p in range(M):
        for j, c in enumerate(rules[p % m]):
            if p // m + j < M:
                A[p][p // m + j] = c
    return A


def e_matrix(M):
    """``E_M`` of DGL (3.13): -1 on the diagonal, 1 just above it."""
    return [[-ONE if j == i else ONE if j == i + 1 else ZERO for j in range(M)] for i in range(M)]


def e_matrix_inverse(M):
    """``E_M^{-1}`` of DGL (3.13): -1 on and above the diagonal."""
    return [[-ONE if j >= i else ZERO for j in range(M)] for i in range(M)]


def matmul(x, y):
    """Product of square matrices of polynomials (lists of rows)."""
    n = len(x)
    out = []
    for row in x:
        nonzero = [(k, a) for k, a in enumerate(row) if not a.is_zero()]
        out.append([sum((a * y[k][j] for k, a in nonzero), ZERO) for j in range(n)])
    return out


def control_matrices(beta, m=2):
    """``C_0, ..., C_{m-1}`` for the symbol ``beta`` (highest exponent m - 1): rows e..e+W-1 and
    columns 0..W-1 of its generator matrix (DGL (2.9), (2.11)), W = :func:`window`."""
    A, W = generator_matrix(beta, m), window(beta, m)
    return tuple([r[:W] for r in A[e:e + W]] for e in range(m))


# ------------------------------------------- characteristic polynomials in w
def charpoly_at(C, v):
    """``det(lambda I - C(v))`` in Q[lambda]."""
    n = len(C)
    return fmpq_mat(n, n, [e(v) for r in C for e in r]).charpoly() if n else ONE


def entry_bits(M, x_max):
    """A bound on the bits (numerator plus denominator) of one entry of the polynomial
    matrix ``M`` at an integer ``|x| <= x_max`` (read off the coefficients, no evaluation)."""
    lx, out = int(x_max).bit_length(), 1
    for r in M:
        for e in r:
            if not e.is_zero():
                d = e.degree()
                h = max(int(abs(c)).bit_length() for c in e.numer().coeffs())
                out = max(out, h + d * lx + (d + 1).bit_length() + int(e.denom()).bit_length())
    return out


def degree_of(M):
    return max([e.degree() for r in M for e in r] + [0])


def work_count(evaluations, order, bits, interpolations=1):
    """``(work, value_bits)`` of ``evaluations`` determinants of ``order`` whose entries have at
    most ``bits`` bits, then ``interpolations`` interpolations through them, in 64-bit words:
    ``evaluations x (order^3 + interpolations x evaluations) x words``, where a value has at most
    ``order x bits + order log2(order)`` bits and the divided differences add
    ``evaluations x log2(evaluations)`` bits of denominators."""
    value_bits = order * bits + order * order.bit_length() + evaluations * evaluations.bit_length()
    return evaluations * (order ** 3 + interpolations * evaluations) * (value_bits // 64 + 1), value_bits


def charpoly_args(C):
    """``(evaluations, order, bits, interpolations)`` of :func:`charpoly`: n d + 1 determinants
    of order n, one interpolation per coefficient (none without a parameter)."""
    n, d = len(C), degree_of(C)
    return n * d + 1, n, entry_bits(C, n * d) + 1, (n + 1) * (d > 0)


def critical_args(C):
    """``(evaluations, order, bits, interpolations)`` of :func:`critical_polys`: 2 n^2 d + 1
    Sylvester determinants of order 2n, whose entries (coefficients of chi) are sums of
    products of n entries of ``lambda I - C``; three interpolations."""
    n, d = len(C), degree_of(C)
    return 2 * n * n * d + 1, 2 * n, n * (entry_bits(C, 2 * n * n * d) + 1) + n, 3 * (d > 0)


def pair_args(P):
    """``(evaluations, order, bits, interpolations)`` of ``det(I - Λ²P)`` (spectral-product):
    n(n-1) d + 1 determinants of order n(n-1)/2 whose entries are 2 x 2 minors of ``P``."""
    n, d = len(P), degree_of(P)
    return n * (n - 1) * d + 1, n * (n - 1) // 2, 2 * entry_bits(P, n * (n - 1) * d) + 2, 1


def matrix_work(where, evaluations, order, bits=1, interpolations=1):
    """Refuse more than MAX_MATRIX_WORK (:func:`work_count`), before the work it bounds."""
    work, value_bits = work_count(evaluations, order, bits, interpolations)
    within(where, f"{evaluations} evaluations of a {order}x{order} determinant of {bits}-bit entries "
                  f"(values of up to {value_bits} bits): the work in 64-bit words", work, "MAX_MATRIX_WORK")


def charpoly_work(C, where):
    """Refuse :func:`charpoly` of ``C`` beyond MAX_MATRIX_WORK; return ``(n, d)``."""
    matrix_work(where, *charpoly_args(C))
    return len(C), degree_of(C)


def charpoly(C, where):
    """``det(lambda I - C)`` ascending in lambda, each coefficient a polynomial in w.

    The coefficient of lambda^k is a sum of products of n - k entries, of degree <= n d for
    entries of degree <= d: interpolated from n d + 1 exact evaluations.
    """
    n, d = charpoly_work(C, where)
    xs = [fmpq(k) for k in range(n * d + 1)]
    chis = [charpoly_at(C, x) for x in xs]
    return [interpolate(xs, [chi.coeffs()[k] for chi in chis]) for k in range(n + 1)]


def reciprocal_resultant(chi):
    """``Res(chi, lambda^n chi(1/lambda))``: Sylvester determinant, both of formal degree n."""
    c = chi.coeffs()
    n, z = len(c) - 1, [fmpq(0)]
    rows = [z * i + c[::-1] + z * (n - 1 - i) for i in range(n)]
    rows += [z * i + c + z * (n - 1 - i) for i in range(n)]
    return fmpq_mat(2 * n, 2 * n, [x for r in rows for x in r]).det() if n else fmpq(1)


def interpolate(xs, ys):
    """The polynomial of degree < len(xs) through the points (Newton's divided differences)."""
    c = list(ys)
    for j in range(1, len(xs)):
        for i in range(len(xs) - 1, j - 1, -1):
            c[i] = (c[i] - c[i - 1]) / (xs[i] - xs[i - j])
    p = fmpq_poly([c[-1]])
    for i in range(len(xs) - 2, -1, -1):
        p = p * fmpq_poly([-xs[i], 1]) + c[i]
    return p


def critical_polys(C, where):
    """``chi(1), chi(-1), Res(chi, lambda^n chi(1/lambda))`` as polynomials in w.

    Entries of degree <= d give coefficients of chi of degree <= n d, hence chi(+-1)
    of degree <= n d and the 2n x 2n Sylvester determinant of degree <= 2 n^2 d:
    2 n^2 d + 1 exact evaluations determine all three.
    """
    n, d = len(C), degree_of(C)
    matrix_work(where, *critical_args(C))
    xs = [fmpq(k) for k in range(2 * n * n * d + 1)]
    vals = [(chi(1), chi(-1), reciprocal_resultant(chi)) for chi in (charpoly_at(C, x) for x in xs)]
    return [interpolate(xs, [v[i] for v in vals]) for i in range(3)]
