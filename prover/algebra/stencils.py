"""Exact limit values and derivatives at dyadic (m-adic) points (DGL88 Theorem 3.3, Remark 4.3).

**Theorem 3.3.** If ``S`` converges, ``f(i/2^k) = yᵀ f_{i,k}`` with the window
``f_{i,k} = [f_i^k, …, f_{i+M-2}^k]`` (2.8) and ``y`` the left eigenvector of
``A_0`` (2.11) with ``yᵀA_0 = yᵀ``, ``yᵀe = 1``.  Here ``t = i/2^k`` is the
parameter of DGL (2.5), in which ``f_{2i}^{k+1}`` replaces ``f_i^k``.

**Remark 4.3, for any K.**  With ``d^{(K)}_{n} = 2^{kK} Δ^K f_n^k`` the K-th
divided differences, ``f^{(K)}(i/2^k) = y^{(K)ᵀ} d^{(K)}_{i,k}`` where ``y^{(K)}``
is the normalised left 1-eigenvector of ``A_0^{(K)}``, the ``A_0`` of ``D^K S``
(whose window has ``M - K - 1`` entries).  Expanding ``Δ^K`` gives weights on
``f_i^k … f_{i+M-2}^k``: the same window as ``A_0``.

**Which point, relative to the control points.**  If ``(1+z)^2 | α`` (the
scheme maps linear data to linear data, DGL (4.18), Remark 4.1) the control
point ``f_n^k`` has the natural parameter ``(n + τ)/2^k`` with the shift
``τ = α'(1)/2`` (linear data ``f_n^k = (n + τ)/2^k`` are reproduced).  The
point ``t = i/2^k`` of Theorem 3.3 is then the natural position of index
``i - τ``: for the 4-point scheme (``τ = -2``) the vertex ``f_{i+2}``, for
``bspline-3`` (``τ = -1``) the vertex ``f_{i+1}``, for ``linear`` the vertex
``f_i``, but for ``chaikin`` (``τ = -1/2``) the midpoint of ``f_i`` and
``f_{i+1}``, where ``y = (1/2, 1/2, 0)``.

The **vertex stencil** is the value at the natural position of a control
point: at ``k = 0`` the vertex ``f_v`` with ``v = ⌈-τ⌉``, at ``t_v = v + τ`` in
``[0, 1)``.  If ``t_v`` is dyadic, ``t_v = 0.d_1…d_r`` in binary, the value is
``yᵀ A_{d_r} ⋯ A_{d_1} f_{0,0}`` (2.13); otherwise its binary expansion is
periodic from some digit on and ``y`` is replaced by the left 1-eigenvector of
the product over one period (the windows of the period converge to it).
For ``chaikin``, ``t_v = 1/2`` and the vertex stencil is
``yᵀA_1 = (1/8, 3/4, 1/8)`` on ``f_{v-1}, f_v, f_{v+1}``.  The stencil holds at
every level: ``f^{(K)}((n + τ)/2^k) = 2^{kK} Σ_j w_j f^k_{n + p_j}``.

When ``τ`` is not defined (``(1+z)^2`` does not divide ``α`` identically) or
depends on the parameter, the stencil is the Theorem 3.3 value at ``t = 0``
with offsets relative to the first point of the window ``f_{0,0}``.

Weights are exact rational functions of the parameter.  They are computed
whatever the parameter, but they are the limit only where ``S`` is ``C^K``
(``prover certify`` proves where); at the real roots of their denominator,
1 is a multiple eigenvalue and the scheme does not converge.

**Arity m** (the same proofs with 2 replaced by m; Dyn 1992): the window has
``W`` points (:func:`prover.algebra.derive.window_size`), ``f(i/m^k) = yᵀ f_{i,k}``
with ``y`` the normalised left 1-eigenvector of ``A_0``; divided differences are
``m^{kK} Δ^K f``; linear data ``(n + τ)/m^k`` are reproduced with
``τ = α'(1)/(m(m-1))`` (each residue class ``r`` has ``Σ_{j≡r} j α_j = α'(1)/m``
when ``σ_m^2 | α``, and ``τ = c/(m-1)`` solves ``(n - c)/m + τ = (n + τ)/m``); the
vertex's parameter ``t_v = v + τ`` is written in base m, and the digits pick
``A_0 … A_{m-1}``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from math import comb

from flint import fmpq, fmpq_mat, fmpq_poly

from prover.algebra.derive import control_matrices, derived_scheme, matmul, sigma_text, smoothness_conditions
from prover.algebra.ratfunc import RatFunc, primitive_poly
from prover.check.limits import MAX_EXPANSION_DIGITS
from prover.errors import InputError
from prover.algebra.scheme import ONE, ZERO, Scheme, poly_str

__all__ = ["LimitStencil", "RatFunc", "base_expansion", "binary_expansion", "limit_stencil", "natural_shift",
           "normalised_left_eigenvector"]

def _rf_matmul(x: list[list[RatFunc]], y: list[list[RatFunc]]) -> list[list[RatFunc]]:
    out = [[RatFunc(ZERO, ONE)] * len(y[0]) for _ in range(len(x))]
    for i, row in enumerate(x):
        for k, xik in enumerate(row):
            if xik.is_zero():
                continue
            for j, ykj in enumerate(y[k]):
                if not ykj.is_zero():
                    out[i][j] = out[i][j] + xik * ykj
    return out


def _constant_matrix(m) -> bool:
    return all(c.degree() <= 0 for row in m for c in row)


def normalised_left_eigenvector(matrix: list[list[fmpq_poly]]) -> list[RatFunc] | None:
    """The ``y`` with ``yᵀ P = yᵀ`` and ``yᵀ e = 1``, exactly over Q(param).

    ``P`` must satisfy ``P e = e``.  Then the equations ``(P - I)ᵀ y = 0`` sum
    to zero, so the last one is redundant and is replaced by ``yᵀe = 1``.
    The resulting system is nonsingular exactly when 1 is an algebraically
    simple eigenvalue of ``P`` for generic parameter values (a Jordan block
    for 1 forces ``yᵀe = 0``); otherwise ``None`` is returned.
    """
    n = len(matrix)
    # Rows of the system: (P - I)^T, last row replaced by e^T; rhs e_n.
    rows = [[matrix[j][i] - (ONE if i == j else ZERO) for j in range(n)] for i in range(n - 1)]
    rows.append([ONE] * n)
    rhs = [ZERO] * (n - 1) + [ONE]
    if _constant_matrix(rows):
        a = fmpq_mat(n, n, [c.coeffs()[0] if not c.is_zero() else 0 for row in rows for c in row])
        if a.det() == 0:
            return None
        b = fmpq_mat(n, 1, [c.coeffs()[0] if not c.is_zero() else 0 for c in rhs])
        x = a.solve(b)
        return [RatFunc.make(fmpq_poly([x[i, 0]])) for i in range(n)]
    aug = [[RatFunc.of(c) for c in row] + [RatFunc.of(r)] for row, r in zip(rows, rhs)]
    # Gauss–Jordan over Q(param); pivot on the lowest-degree nonzero entry.
    for col in range(n):
        cands = [r for r in range(col, n) if not aug[r][col].is_zero()]
        if not cands:
            return None
        piv = min(cands, key=lambda r: (aug[r][col].num.degree() + aug[r][col].den.degree(), r))
        aug[col], aug[piv] = aug[piv], aug[col]
        p = aug[col][col]
        aug[col] = [x / p for x in aug[col]]
        for r in range(n):
            if r != col and not aug[r][col].is_zero():
                f = aug[r][col]
                aug[r] = [x - f * y for x, y in zip(aug[r], aug[col])]
    return [aug[i][n] for i in range(n)]


# -- binary expansions --------------------------------------------------------


def binary_expansion(t: Fraction) -> tuple[list[int], list[int]]:
    """``(prefix, period)`` of the binary digits of ``0 <= t < 1``.

    ``t = 0.prefix (period)^∞``; a dyadic ``t`` has the period ``[0]``.
    """
    return base_expansion(t, 2)


def base_expansion(t: Fraction, base: int) -> tuple[list[int], list[int]]:
    """``(prefix, period)`` of the digits of ``0 <= t < 1`` in ``base`` (an m-adic ``t``
    has the period ``[0]``); an InputError beyond MAX_EXPANSION_DIGITS digits (the checker's limit)."""
    if not 0 <= t < 1:
        raise ValueError(f"{t} is not in [0, 1)")
    seen: dict[Fraction, int] = {}
    digits: list[int] = []
    x = t
    while x not in seen:
        if len(digits) >= MAX_EXPANSION_DIGITS:
            text = str(t) if len(str(t)) <= 60 else str(t)[:57] + "..."
            raise InputError(f"the vertex's parameter t = {text} has more than {MAX_EXPANSION_DIGITS} digits in "
                             f"base {base} (prefix and period; MAX_EXPANSION_DIGITS): its stencil is not computed")
        seen[x] = len(digits)
        x *= base
        d = int(x)  # floor: 0 <= x < base
        digits.append(d)
        x -= d
    start = seen[x]
    return digits[:start], digits[start:]


# -- the limit stencil ---------------------------------------------------------


@dataclass
class LimitStencil:
    """The exact limit (or K-th derivative) functional of a scheme.

    * ``eigenvector``: ``y^{(K)}`` of Theorem 3.3 / Remark 4.3, on the window
      ``d^{(K)}_{0,0} = [d_0, …, d_{M-K-2}]`` (``d^{(0)} = f``), at ``t = 0``.
    * ``window_weights``: the same value as weights on ``f_0 … f_{M-2}``.
    * ``weights``/``points``: the stencil at ``parameter_point`` with offsets
      relative to ``vertex`` (only the weights not identically zero):
      ``f^{(K)}(parameter_point) = Σ_j weights[j] f_{vertex + points[j]}`` for
      the initial mesh indexed so that the window of ``A_0`` is
      ``[f_0 … f_{M-2}]``.
    * ``shift``: ``τ`` of the natural parametrisation (``f_n^k`` at
      ``(n + τ)/m^k``), or ``None``.
    * ``M``: the window has ``M - 1`` points (DGL's M for a binary scheme; ``W + 1`` for
      arity m); ``arity``: m.
    * ``singular``: 1 is not a simple eigenvalue for generic parameter values;
      then there are no weights and ``notes`` explains.
    """

    scheme: Scheme
    derivative: int
    M: int
    shift: Fraction | None
    vertex: int
    parameter_point: Fraction
    digits: tuple[list[int], list[int]]
    eigenvector: list[RatFunc] | None
    window_weights: list[RatFunc] | None
    stencil: list[RatFunc] | None
    singular: bool = False
    notes: list[str] = field(default_factory=list)
    arity: int = 2

    @property
    def points(self) -> list[int]:
        if self.stencil is None:
            return []
        return [j - self.vertex for j, w in enumerate(self.stencil) if not w.is_zero()]

    @property
    def weights(self) -> list[RatFunc]:
        if self.stencil is None:
            return []
        return [w for w in self.stencil if not w.is_zero()]

    def denominator(self) -> fmpq_poly:
        """The lcm of the weights' denominators (poles: 1 is a multiple eigenvalue there)."""
        out = ONE
        for w in (self.stencil or []) + (self.eigenvector or []) + (self.window_weights or []):
            out = primitive_poly(out * (w.den // out.gcd(w.den)))
        return out


def natural_shift(scheme: Scheme) -> Fraction | None:
    """``τ = α'(1)/(m(m-1))`` (binary ``α'(1)/2``) if ``σ_m^2 | α`` identically and ``τ``
    does not depend on the parameter; ``None`` otherwise.  Then ``f_n^k`` sits at
    ``(n + τ)/m^k``."""
    if smoothness_conditions(scheme, 2).status != "identically":
        return None
    m = scheme.arity
    d = sum((c * n for n, c in scheme.symbol.items()), ZERO) / (m * (m - 1))
    if d.degree() > 0:
        return None
    c = d.coeffs()[0] if not d.is_zero() else fmpq(0)
    return Fraction(int(c.p), int(c.q))


def _d(K: int) -> str:
    return "" if K == 0 else "D" if K == 1 else f"D^{K}"


def _require(scheme: Scheme, k: int, what: str) -> None:
    cond = smoothness_conditions(scheme, k)
    if cond.status == "identically":
        return
    p, m = scheme.param, scheme.arity
    sigma = sigma_text(m)
    first = "α(-1) = 0" if m == 2 else f"{sigma} | α"
    need = f"consistency α(1) = {m}, {first} (DGL (2.21))" if k == 1 else \
        f"α(1) = {m} and {sigma}^{k} | α (DGL (4.22)) for {_d(k - 1)}S to be consistent"
    if cond.status == "never":
        raise InputError(f"{scheme.name}: {what} needs {need}, which never holds")
    vals = ", ".join(f"{p}={v.rational()}" if v.is_rational() else f"{p} = {v.decimal(8)}" for v in cond.values)
    hint = next((f"; use --set {p}={v.rational()}" for v in cond.values if v.is_rational()), "")
    raise InputError(f"{scheme.name}: {what} needs {need}, which holds only at {vals}{hint}")


def limit_stencil(scheme: Scheme, derivative: int = 0) -> LimitStencil:
    """The exact weights of ``f^{(K)}`` at a vertex (see the module docstring).

    Raises :class:`InputError` if the scheme is not consistent identically, or
    ``D^K S`` does not exist identically (``(1+z)^{K+1}`` must divide ``α``).
    """
    K = derivative
    if K < 0:
        raise InputError(f"--derivative must be >= 0, got {K}")
    what = "the limit value" if K == 0 else f"the derivative of order {K}"
    _require(scheme, 1, what)
    if K:
        _require(scheme, K + 1, what)
    notes: list[str] = []
    m = scheme.arity
    M = len(control_matrices(scheme.symbol, m)[0]) + 1
    dk = derived_scheme(scheme, K, 0) if K else scheme
    As = control_matrices(dk.symbol, m)
    A0 = As[0]
    tau = natural_shift(scheme)
    if tau is None:
        vertex, t = 0, Fraction(0)
        if smoothness_conditions(scheme, 2).status != "identically":
            notes.append(f"{sigma_text(m)}^2 does not divide α identically, so the scheme does not reproduce linear "
                         "data (DGL (4.18)) and control points have no natural parameter")
        else:
            d = sum((c * n for n, c in scheme.symbol.items()), ZERO) / (m * (m - 1))
            what = "α'(1)/2" if m == 2 else f"α'(1)/{m * (m - 1)}"
            notes.append(f"the shift τ = {what} = {poly_str(d, scheme.param)} of the natural parametrisation "
                         f"depends on {scheme.param}, so the vertex's parameter is not a fixed "
                         + ("dyadic" if m == 2 else f"{m}-adic") + " point")
    else:
        vertex = -((tau.numerator) // tau.denominator)  # ceil(-tau)
        t = vertex + tau
    prefix, period = base_expansion(t, m)
    y = normalised_left_eigenvector(A0)
    if period == [0]:  # m-adic t
        y_cycle = y
    else:  # P = A_{c_q} ⋯ A_{c_1} over one period; the windows P^n (…) converge to e y_Pᵀ (…)
        cycle = [[ONE if i == j else ZERO for j in range(len(A0))] for i in range(len(A0))]
        for d in period:
            cycle = matmul(As[d], cycle)
        y_cycle = normalised_left_eigenvector(cycle)
    if y is None or y_cycle is None:
        which = "A_0" if y is None else ("the period product P of A_0, A_1" if m == 2 else
                                         "the period product P of the A_ε")
        of = f" of {_d(K)}S" if K else ""
        generic = f" for generic {scheme.param}" if scheme.param else ""
        notes.append(f"1 is not a simple eigenvalue of {which}{of}{generic}: Theorem 3.3 does not determine "
                     f"a limit, and {_d(K)}S does not converge (DGL Remark 3.2){generic}"
                     + (f", so the scheme is not C^{K} there" if K else ""))
        return LimitStencil(scheme, K, M, tau, vertex, t, (prefix, period), y, None, None, True, notes, m)
    # f(t) = y_cycleᵀ A_{d_r} ⋯ A_{d_1} f_{0,0} (2.13): multiply by the last prefix digit first.
    row = [list(y_cycle)]
    for d in reversed(prefix):
        mat = [[RatFunc.of(c) for c in r] for r in As[d]]
        row = _rf_matmul(row, mat)
    window = _expand_differences(y, K, M)
    stencil = _expand_differences(row[0], K, M)
    return LimitStencil(scheme, K, M, tau, vertex, t, (prefix, period), y, window, stencil, False, notes, m)


def _expand_differences(weights: list[RatFunc], K: int, M: int) -> list[RatFunc]:
    """Weights on ``f_0 .. f_{M-2}`` of ``Σ_n weights[n] Δ^K f_n`` (level 0); longer if the
    window of ``D^K S`` plus ``K`` exceeds ``M - 1`` (possible for arity m >= 3)."""
    out = [RatFunc(ZERO, ONE)] * max(M - 1, len(weights) + K)
    for n, w in enumerate(weights):
        if w.is_zero():
            continue
        for r in range(K + 1):
            c = comb(K, r) * (-1) ** (K - r)
            out[n + r] = out[n + r] + w * RatFunc.of(fmpq(c))
    return out
