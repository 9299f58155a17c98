"""The checker's own Daubechies–Lagarias matrices and products (no code of the
search or of ``prover.methods.jsr`` is used).

For ``T = ΔD^l S`` with symbol ``g(z) = Σ_{k=0}^{N} g_k z^k`` (shifted to start
at z^0) of an m-ary scheme: ``(T_ε)_{ij} = g_{mi−j+ε}``, ``i, j = 0..N−1``,
``ε = 0..m−1`` (binary m = 2); the product of a word ``ε_1…ε_k`` (a string of
digits ``0..m−1``) is ``T_{ε_1} ⋯ T_{ε_k}`` (JSR.md §1, §5).  Entries are
``fmpq_poly`` in the parameter w.
"""

import functools
from itertools import combinations

from flint import fmpq, fmpq_mat, fmpq_poly

from prover.errors import CheckFailure
from prover.check import derive as D
from prover.check.exact import fail

ZERO = fmpq_poly([])


def rejecting(check):
    """Any exception other than CheckFailure (evidence the shape checks missed) rejects
    too, as in :func:`prover.check.check_certificate`."""
    @functools.wraps(check)
    def run(*args, **kw):
        try:
            return check(*args, **kw)
        except CheckFailure:
            raise
        except Exception as exc:  # rejection is the safe answer
            raise CheckFailure(f"evidence could not be checked: {type(exc).__name__}: {exc}") from exc
    return run


def dl_matrices(gamma, where, m=2):
    """``(T_0, …, T_{m−1})`` of the symbol ``gamma`` (a :class:`~prover.check.derive.Laurent`)."""
    g = gamma.coeffs
    n = len(g) - 1
    if n < 1:
        fail(where, "the derived symbol has a single coefficient")

    def e(k):
        return g[k] if 0 <= k <= n else ZERO

    return tuple([[e(m * i - j + eps) for j in range(n)] for i in range(n)] for eps in range(m))


def claim_matrices(claim, where):
    """``(T_0, …, T_{m−1})`` of ``ΔD^l S`` for the claim's scheme (it must exist identically)."""
    if not claim.exists:
        fail(where, f"ΔD^{claim.l} S does not exist identically: no {where.split()[-1]} evidence possible")
    return dl_matrices(D.difference_symbol(claim.alpha, claim.l, 1, claim.arity), where, claim.arity)


def alphabet(m):
    """The letters of words over m matrices: ``'01'``, ``'012'``, …"""
    return "0123456789"[:m]


def word_of(w, where, m=2):
    if not isinstance(w, str) or not w or any(c not in alphabet(m) for c in w):
        fail(where, f"a word is a nonempty string over {alphabet(m)!r}, got {w!r}")
    return w


def product(T, word):
    out = T[int(word[0])]
    for c in word[1:]:
        out = D.matmul(out, T[int(c)])
    return out


def at(M, v):
    """The polynomial matrix at the rational ``v`` (any value for constants)."""
    return fmpq_mat(len(M), len(M[0]), [e(v) for r in M for e in r])


def degree(M):
    return max([e.degree() for r in M for e in r] + [0])


def pair_det(m):
    """``det(I − Λ²m) = Π_{i<j}(1 − λ_i λ_j)``; 1 for a 1 × 1 matrix."""
    n = m.nrows()
    if n < 2:
        return fmpq(1)
    ps = list(combinations(range(n), 2))
    k = len(ps)
    c = [m[i, a] * m[j, b] - m[i, b] * m[j, a] for i, j in ps for a, b in ps]
    return fmpq_mat(k, k, [(1 if r == s else 0) - c[r * k + s] for r in range(k) for s in range(k)]).det()


def pair_poly(chi):
    """``R = Π_{i<j}(1 − λ_i λ_j)`` for the monic ``chi`` (ascending coefficients in Q[w]), exactly.

    Symmetric functions: ``e_k = (−1)^k chi[n−k]``; Newton's identities give the power sums
    ``p_m = Σ λ_i^m`` (m ≤ n(n−1)); the products ``λ_iλ_j`` (i < j) have power sums
    ``(p_m² − p_{2m}) / 2``; Newton's identities back give their elementary functions ``E_k``;
    ``R = Σ_k (−1)^k E_k``.  (Equal to ``det(I − Λ²P)``, :func:`pair_det`, at every value.)"""
    n = len(chi) - 1
    if n < 2:
        return fmpq_poly([1])
    e = [(-1) ** k * chi[n - k] for k in range(n + 1)]
    M = n * (n - 1) // 2
    p = [ZERO]
    for m in range(1, 2 * M + 1):
        s = sum(((-1) ** (i - 1) * e[i] * p[m - i] for i in range(1, min(m - 1, n) + 1)), ZERO)
        p.append(s + ((-1) ** (m - 1) * m * e[m] if m <= n else ZERO))
    q = [ZERO] + [(p[m] * p[m] - p[2 * m]) / 2 for m in range(1, M + 1)]
    E = [fmpq_poly([1])]
    for k in range(1, M + 1):
        E.append(sum(((-1) ** (i - 1) * E[k - i] * q[i] for i in range(1, k + 1)), ZERO) / k)
    return sum(((-1) ** k * E[k] for k in range(M + 1)), ZERO)


def points(count):
    return [fmpq((k + 1) // 2 * (1 if k % 2 else -1)) for k in range(count)]


def vec_at(T_i, v, x):
    """``T_i(x) v`` as a list of rationals."""
    return [sum((e(x) * c for e, c in zip(row, v)), fmpq(0)) for row in T_i]


def vec_poly(T_i, v):
    """``T_i(w) v`` as a list of polynomials in w."""
    return [sum((e * c for e, c in zip(row, v) if c != 0), ZERO) for row in T_i]
