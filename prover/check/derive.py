"""Re-derivation of the schemes a certificate talks about (trusted code).

A Laurent polynomial in z is ``(low, [c_low, c_low+1, ...])`` with coefficients
``fmpq_poly`` in the parameter w (constants for a parameter-free scheme or after
substituting a value), normalised: no zero coefficient at either end, and the
zero polynomial is ``(0, [])``.
"""

from flint import fmpq, fmpq_mat, fmpq_poly

ZERO, ONE = fmpq_poly([]), fmpq_poly([1])


# ------------------------------------------------------ Laurent polynomials in z
def laurent(low, cs):
    cs = list(cs)
    while cs and cs[-1].is_zero():
        cs.pop()
    i = 0
    while i < len(cs) and cs[i].is_zero():
        i += 1
    return (low + i, cs[i:]) if cs[i:] else (0, [])


def coeff(a, n):
    low, cs = a
    return cs[n - low] if 0 <= n - low < len(cs) else ZERO


def high(a):
    return a[0] + len(a[1]) - 1


def lmul(a, b):
    if not a[1] or not b[1]:
        return (0, [])
    out = [ZERO] * (len(a[1]) + len(b[1]) - 1)
    for i, x in enumerate(a[1]):
        for j, y in enumerate(b[1]):
            out[i + j] += x * y
    return laurent(a[0] + b[0], out)


def dilate(a, k):
    """``a(z^k)``."""
    out = [ZERO] * (k * (len(a[1]) - 1) + 1) if a[1] else []
    for i, c in enumerate(a[1]):
        out[k * i] = c
    return laurent(k * a[0], out)


def div_one_plus_z(a):
    """``(q, r)`` with ``a = (1+z) q + r z^low``; ``r`` is a polynomial in w."""
    low, cs = a
    if len(cs) <= 1:
        return (0, []), (cs[0] if cs else ZERO)
    q = [ZERO] * (len(cs) - 1)
    acc = cs[-1]
    q[-1] = acc
    for i in range(len(cs) - 2, 0, -1):
        acc = cs[i] - acc
        q[i - 1] = acc
    return laurent(low, q), cs[0] - acc


def substitute(a, v):
    """The Laurent polynomial at ``w = v`` (coefficients become constants)."""
    return laurent(a[0], [fmpq_poly([c(v)]) for c in a[1]])


# --------------------------------------------------------------- the schemes
def symbol(even, odd):
    """``alpha(z) = sum_l a_l z^{-2l} + b_l z^{1-2l}`` (DGL (2.1))."""
    m = len(even) - 1
    cs = {}
    for l, a in enumerate(even):
        cs[-2 * l] = a
    for l, b in enumerate(odd):
        cs[1 - 2 * l] = b
    low = -2 * m
    return laurent(low, [cs.get(n, ZERO) for n in range(low, 2)])


def normalise(a):
    """Shift so that the highest exponent is 1 (a translation of the limit)."""
    return (a[0] + 1 - high(a), a[1]) if a[1] else a


def multiplicity(a):
    """Largest k with (1+z)^k | a identically (a != 0)."""
    k = 0
    while True:
        q, r = div_one_plus_z(a)
        if not r.is_zero():
            return k
        a, k = q, k + 1


def taylor_at_minus_one(a, k):
    """The first k coefficients c_i of ``z^{-low} a = sum c_i (1+z)^i``."""
    out = []
    for _ in range(k):
        a, r = div_one_plus_z(a)
        out.append(r)
    return out


def difference_symbol(alpha, l, t):
    """``2^l z^{l+t} alpha(z) / (1+z)^{l+t}``: the symbol of Delta^t D^l S."""
    g = alpha
    for _ in range(l + t):
        g, r = div_one_plus_z(g)
        assert r.is_zero(), "(1+z)^(l+t) does not divide alpha"
    return laurent(g[0] + l + t, [c * 2 ** l for c in g[1]])


def lstep_rows(gamma, L):
    """Rows of the L-step rule: ``rows[r]`` = nonzero Gamma_n, n = r mod 2^L, increasing n."""
    G = (0, [ONE])
    for k in range(L):
        G = lmul(G, dilate(gamma, 2 ** k))
    rows = [[] for _ in range(2 ** L)]
    for i, c in enumerate(G[1]):
        if not c.is_zero():
            rows[(G[0] + i) % 2 ** L].append(c)
    return rows


def control_matrices(beta):
    """``C_0, C_1`` of the scheme with symbol ``beta`` (highest exponent <= 1), DGL (2.9), (2.11)."""
    m = (1 - beta[0]) // 2
    a = [coeff(beta, -2 * j) for j in range(m + 1)]
    b = [coeff(beta, 1 - 2 * j) for j in range(m + 1)]
    M = 2 * m + 2 if not a[m].is_zero() else 2 * m + 1
    A = [[ZERO] * M for _ in range(M)]
    for i in range(M):
        for j in range(m + 1):
            if 2 * i < M and i + j < M:
                A[2 * i][i + j] = a[j]
            if 2 * i + 1 < M and i + j < M:
                A[2 * i + 1][i + j] = b[j]
    return [row[:M - 1] for row in A[:M - 1]], [row[:M - 1] for row in A[1:M]]


# ------------------------------------------- characteristic polynomials in w
def at(C, v):
    n = len(C)
    return fmpq_mat(n, n, [e(v) for row in C for e in row])


def charpoly_at(C, v):
    """``det(lambda I - C(v))`` in Q[lambda]."""
    return at(C, v).charpoly() if C else ONE


def reciprocal_resultant(chi):
    """``Res_lambda(chi, lambda^n chi(1/lambda))`` by the Sylvester determinant (formal degree n)."""
    c = chi.coeffs()
    n = len(c) - 1
    if n == 0:
        return fmpq(1)
    top, rev = c[::-1], c  # coefficients from lambda^n down to lambda^0
    S = []
    for i in range(n):
        S.append([fmpq(0)] * i + top + [fmpq(0)] * (n - 1 - i))
    for i in range(n):
        S.append([fmpq(0)] * i + rev + [fmpq(0)] * (n - 1 - i))
    return fmpq_mat(2 * n, 2 * n, [x for row in S for x in row]).det()


def interpolate(xs, ys):
    """The polynomial of degree < len(xs) through the points (Newton form)."""
    c = list(ys)
    for j in range(1, len(xs)):
        for i in range(len(xs) - 1, j - 1, -1):
            c[i] = (c[i] - c[i - 1]) / (xs[i] - xs[i - j])
    p = fmpq_poly([c[-1]])
    for i in range(len(xs) - 2, -1, -1):
        p = p * fmpq_poly([-xs[i], 1]) + c[i]
    return p


def critical_polys(C):
    """``chi(1), chi(-1), Res(chi, lambda^n chi(1/lambda))`` as polynomials in w.

    With entries of degree <= d, the coefficient of lambda^{n-k} in chi has degree
    <= k d, chi(+-1) degree <= n d, and the 2n x 2n Sylvester determinant (every
    entry of degree <= n d) degree <= 2 n^2 d: so 2 n^2 d + 1 exact evaluations
    determine all three.
    """
    n = len(C)
    d = max([max(e.degree(), 0) for row in C for e in row] + [0])
    xs = [fmpq(k) for k in range(2 * n * n * d + 1)]
    vals = []
    for x in xs:
        chi = charpoly_at(C, x)
        vals.append((chi(1), chi(-1), reciprocal_resultant(chi)))
    return [interpolate(xs, [v[i] for v in vals]) for i in range(3)]
