"""``prover-properties-certificate``: the exact algebraic properties of one scheme.

Every field is re-derived from the verified ``scheme`` section:

* ``claim.mask``: the first and last exponent ``n_0``, ``n_1`` of the normalised symbol
  (coefficients not identically zero); ``claim.ends``: where ``α_{n_0}`` and ``α_{n_1}``
  vanish (the basic limit function is zero outside ``[n_0, n_1]``, shorter there);
* ``claim.tau``: ``τ = α'(1)/m`` (m = ``scheme.arity``), a polynomial in the parameter;
* ``claim.generation[d]``: where ``α(1) = m`` and ``σ_m^{d+1} | α`` (generation of
  degree d, Conti–Hormann 2011), for ``d = 0, 1, …`` up to the first that holds nowhere;
* ``claim.reproduction[d]``: where moreover ``α^{(j)}(1) = m τ(τ−1)⋯(τ−j+1)`` for
  ``j = 2..d`` (reproduction of degree d, Conti–Hormann 2011, any arity);
* ``claim.stencils`` (binary schemes only; empty for m > 2): the limit (derivative ``K = 0``) and derivative functionals at a
  vertex (DGL88 Theorem 3.3, Remark 4.3): the left eigenvector ``y`` of ``A_0`` of
  ``D^K S`` with ``yᵀA_0 = yᵀ``, ``yᵀe = 1`` — unique because the linear system
  ``(A_0 − I)ᵀ y = 0`` with its last equation replaced by ``eᵀy = 1`` is nonsingular
  for generic parameter values (a nonzero determinant at a sample value) — then, at
  the vertex of the natural parametrisation with ``t_v = v + τ`` (binary digits
  ``prefix``, ``period``), the weights ``y_Pᵀ A_{d_r}⋯A_{d_1}`` expanded from the
  differences ``Δ^K`` to the control points ``f_0 … f_{M−2}``.

Each condition ``{status, values}`` is verified as in the ``conditions`` section of a
``prover-certificate`` (gcd, Sturm count, the listed roots).
"""

from math import comb

from flint import fmpq, fmpq_mat

from prover.check import derive as D
from prover.check.exact import NONE, fail, field, integer, only_fields, poly, poly_gcd, short, within
from prover.check.limits import MAX_EXPANSION_DIGITS
from prover.check.matrices import check_condition
from prover.check.scheme import check_scheme

FORMAT, VERSION = "prover-properties-certificate", 2
_TOP = {"format", "version", "scheme", "claim", "generator"}
_CLAIM = {"mask", "ends", "tau", "generation", "reproduction", "stencils"}
_STENCIL = {"derivative", "shift", "vertex", "point", "prefix", "period", "eigenvector", "cycle_eigenvector",
            "weights"}
ZERO, ONE = D.ZERO, D.ONE


def derivative_at_one(alpha, j):
    """``α^{(j)}(1) = Σ_n n(n−1)⋯(n−j+1) α_n``."""
    total = ZERO
    for i, c in enumerate(alpha.coeffs):
        n, f = alpha.low + i, 1
        for k in range(j):
            f *= n - k
        total += c * f
    return total


def generation_polys(alpha, d, m=2):
    return [D.at_one(alpha) - m] + D.taylor_at_minus_one(alpha, d + 1, m)


def reproduction_polys(alpha, d, m=2):
    tau = derivative_at_one(alpha, 1) / m
    out, falling = generation_polys(alpha, d, m), m * tau
    for j in range(2, d + 1):
        falling = falling * (tau - (j - 1))
        out.append(derivative_at_one(alpha, j) - falling)
    return out


def _conditions(cl, key, alpha, polys_of, var, m):
    conds = field(cl, key, "claim", list)
    n = len(alpha.coeffs)
    if not 1 <= len(conds) <= n:
        fail(f"claim.{key}", f"must list degrees 0, 1, ... up to the first that holds nowhere (at most {n})")
    for d, c in enumerate(conds):
        check_condition(c, f"claim.{key}[{d}]", polys_of(alpha, d, m), var)
    return [c["status"] for c in conds]


def binary_expansion(t, where="claim.stencils"):
    """``(prefix, period)`` of the binary digits of ``0 <= t < 1`` (a dyadic ``t``: period ``[0]``);
    refused beyond MAX_EXPANSION_DIGITS digits (prefix and period together)."""
    seen, digits, x = {}, [], t
    while x not in seen:
        if len(digits) >= MAX_EXPANSION_DIGITS:
            fail(where, f"the binary expansion of t = {short(str(t))} has more than MAX_EXPANSION_DIGITS = "
                        f"{MAX_EXPANSION_DIGITS} digits (prefix and period; prover/check/limits.py)")
        seen[x] = len(digits)
        x *= 2
        d = 1 if x >= 1 else 0
        digits.append(d)
        x -= d
    return digits[:seen[x]], digits[seen[x]:]


def natural_point(alpha):
    """``(τ, v, t_v)``: ``τ`` when ``α(1) = 2``, ``(1+z)^2 | α`` identically and ``τ`` is constant
    (else None, and the point is ``t = 0`` of the window), the vertex ``v = ⌈−τ⌉``, ``t_v = v + τ``."""
    if poly_gcd(generation_polys(alpha, 1)).is_zero():
        tau = derivative_at_one(alpha, 1) / 2
        if tau.degree() <= 0:
            q = tau.coeffs()[0] if not tau.is_zero() else fmpq(0)
            v = -(int(q.p) // int(q.q))  # ceil(-tau)
            return q, v, q + v
    return None, 0, fmpq(0)


# ---------------------------------------------------------- rational functions
def rational_function(obj, where):
    """``{"num": POLY, "den": POLY}`` with ``den != 0``, as ``(num, den)``."""
    only_fields(obj, where, ("num", "den"))
    num, den = poly(field(obj, "num", where, list), f"{where}.num"), poly(field(obj, "den", where, list), f"{where}.den")
    if den.is_zero():
        fail(f"{where}.den", "is zero")
    return num, den


def _vector(lst, where, n):
    if not isinstance(lst, list) or len(lst) != n:
        fail(where, f"must be a list of {n} rational functions")
    return [rational_function(x, f"{where}[{i}]") for i, x in enumerate(lst)]


def _lcm(ds):
    out = ONE
    for d in ds:
        out = out * d / out.gcd(d)
    return out


def _common(vec):
    """``(N, L)``: numerators over the common denominator ``L`` of the vector."""
    L = _lcm([d for _, d in vec])
    return [n * (L / d) for n, d in vec], L


def row_times(vec, P):
    """``vecᵀ P`` for a vector of rational functions and a matrix of polynomials."""
    N, L = _common(vec)
    return [(sum((N[i] * P[i][j] for i in range(len(P))), ZERO), L) for j in range(len(P[0]))]


def same(a, b):
    return a[0] * b[1] == b[0] * a[1]


def _identity(n):
    return [[ONE if i == j else ZERO for j in range(n)] for i in range(n)]


def _system_nonsingular(P):
    """Whether ``(P − I)ᵀ`` with its last row replaced by ``eᵀ`` is nonsingular for generic
    parameter values: its determinant, a polynomial of degree <= n d, is nonzero at one of
    n d + 1 sample values."""
    n, d = len(P), max([e.degree() for r in P for e in r] + [0])
    D.matrix_work("claim.stencils", n * d + 1, n, D.entry_bits(P, n * d) + 1)
    rows = [[P[j][i] - (ONE if i == j else ZERO) for j in range(n)] for i in range(n - 1)] + [[ONE] * n]
    return any(fmpq_mat(n, n, [e(fmpq(x)) for r in rows for e in r]).det() != 0 for x in range(n * d + 1))


def _eigenvector(st, key, where, P):
    """The verified unique ``y`` with ``yᵀP = yᵀ``, ``yᵀe = 1`` (``None``: ``P`` has no unique one,
    and the field must be null)."""
    given = field(st, key, where, list, NONE)
    if not _system_nonsingular(P):
        if given is not None:
            fail(f"{where}.{key}", "must be null: 1 is not a simple eigenvalue for generic parameter values")
        return None
    if given is None:
        fail(f"{where}.{key}", "is null, but 1 is a simple eigenvalue for generic parameter values")
    y = _vector(given, f"{where}.{key}", len(P))
    N, L = _common(y)
    if sum(N, ZERO) != L:
        fail(f"{where}.{key}", "the weights do not sum to 1")
    for j, v in enumerate(row_times(y, P)):
        if not same(v, y[j]):
            fail(f"{where}.{key}[{j}]", "y^T A_0 = y^T fails in this entry (the left 1-eigenvector)")
    return y


def check_stencil(st, where, alpha):
    only_fields(st, where, _STENCIL)
    K = integer(st, "derivative", where, 0, "MAX_SMOOTHNESS")
    if not poly_gcd(generation_polys(alpha, K)).is_zero():
        fail(f"{where}.derivative", f"D^{K} S needs alpha(1) = 2 and (1+z)^{K + 1} | alpha identically")
    tau, v, t = natural_point(alpha)
    prefix, period = binary_expansion(t, f"{where}.point")
    shift = field(st, "shift", where, str, NONE)
    if (None if tau is None else str(tau)) != shift:
        fail(f"{where}.shift", f"must be {None if tau is None else str(tau)!r} (tau = alpha'(1)/2 when it is "
                               "a constant and (1+z)^2 | alpha identically)")
    if field(st, "vertex", where, int) != v or field(st, "point", where, str) != str(t):
        fail(f"{where}.vertex", f"the vertex is f_{v} at t = {t} (v = ceil(-tau), t = v + tau)")
    if field(st, "prefix", where, list) != prefix or field(st, "period", where, list) != period:
        fail(f"{where}.prefix", f"the binary digits of t = {t} are {prefix} then {period} repeated")
    A0, A1 = D.control_matrices(D.difference_symbol(alpha, K, 0))
    y = _eigenvector(st, "eigenvector", where, A0)
    if period == [0]:
        cycle = y
        if field(st, "cycle_eigenvector", where, list, NONE) is not None:
            fail(f"{where}.cycle_eigenvector", "must be null for a dyadic point")
    else:
        n, deg = len(A0), max(D.degree_of(A0), D.degree_of(A1))
        within(f"{where}.period", "the work of the period product, len(period) x n^3 x (degree + 1),",
               len(period) * n ** 3 * (deg + 1), "MAX_MATRIX_WORK")
        P = _identity(len(A0))
        for d in period:
            P = D.matmul(A1 if d else A0, P)
        cycle = _eigenvector(st, "cycle_eigenvector", where, P)
    weights = field(st, "weights", where, list, NONE)
    if y is None or cycle is None:
        if weights is not None:
            fail(f"{where}.weights", "must be null when there is no unique eigenvector")
        return K, None
    row = cycle
    for d in reversed(prefix):
        row = row_times(row, A1 if d else A0)
    M = len(D.control_matrices(alpha)[0]) + 1
    want = [(ZERO, ONE)] * (M - 1)
    for n, (num, den) in enumerate(row):
        for r in range(K + 1):
            c = comb(K, r) * (-1) ** (K - r)
            a = want[n + r]
            want[n + r] = (a[0] * den + num * c * a[1], a[1] * den)
    got = _vector(weights, f"{where}.weights", M - 1)
    for j, (g, w) in enumerate(zip(got, want)):
        if not same(g, w):
            fail(f"{where}.weights[{j}]", "is not the weight of f_j in y_P^T A_(d_r) ... A_(d_1) Delta^K f")
    return K, got


def check_properties(cert, version, kinds=None):
    lines = [f"format {FORMAT}, version {version}"]
    only_fields(cert, "top level", _TOP)
    field(cert, "generator", "top level", dict)
    info = check_scheme(cert, with_arity=True)
    m, alpha = info.arity, D.scheme_symbol(info.rules)
    var = info.param or "x"
    lines.append(f"scheme {info.name!r}: coefficients parsed, parameter {info.param}; source and name verified")
    cl = field(cert, "claim", "top level", dict)
    only_fields(cl, "claim", _CLAIM)
    mask = field(cl, "mask", "claim", dict)
    only_fields(mask, "claim.mask", ("low", "high"))
    if (field(mask, "low", "claim.mask", int), field(mask, "high", "claim.mask", int)) != (alpha.low, m - 1):
        fail("claim.mask", f"the symbol's exponents run from {alpha.low} to {m - 1}")
    ends = field(cl, "ends", "claim", dict)
    only_fields(ends, "claim.ends", ("low", "high"))
    check_condition(field(ends, "low", "claim.ends", dict), "claim.ends.low", [alpha.coeffs[0]], var)
    check_condition(field(ends, "high", "claim.ends", dict), "claim.ends.high", [alpha.coeffs[-1]], var)
    lines.append(f"mask alpha_n, n = {alpha.low}..{m - 1}, and where its end coefficients vanish")
    if poly(field(cl, "tau", "claim", list), "claim.tau") != derivative_at_one(alpha, 1) / m:
        fail("claim.tau", f"is not alpha'(1)/{m}")
    gen = _conditions(cl, "generation", alpha, generation_polys, var, m)
    rep = _conditions(cl, "reproduction", alpha, reproduction_polys, var, m)
    if len(rep) != len(gen) or gen[-1] != "never" or "never" in gen[:-1]:
        fail("claim.generation", "must list the degrees up to the first generated nowhere, reproduction alike")
    lines.append(f"generation and reproduction (Conti-Hormann 2011) for degrees 0..{len(gen) - 1}, tau verified")
    seen = set()
    stencils = field(cl, "stencils", "claim", list)
    if m != 2 and stencils:
        fail("claim.stencils", f"must be empty: stencils are checked for binary schemes only (arity {m})")
    if len(stencils) > 4:
        fail("claim.stencils", "at most 4 stencils (derivatives 0..3)")
    for i, st in enumerate(stencils):
        K, w = check_stencil(st, f"claim.stencils[{i}]", alpha)
        if K in seen:
            fail(f"claim.stencils[{i}].derivative", f"derivative {K} is listed twice")
        seen.add(K)
        lines.append(f"stencil of derivative {K}: " + ("left eigenvector and weights verified" if w is not None
                                                      else "no unique eigenvector (verified)"))
    return lines
