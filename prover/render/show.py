"""Text report of a scheme's exact derivations (``prover show``): the symbol, the
consistency and sum-rule conditions, the rules of the derived schemes, the control-point
matrices with factored characteristic polynomials, and (``--matrices``) DGL88's matrices.

sympy only factors the characteristic polynomials for display; nothing is decided here."""

from __future__ import annotations

from flint import fmpq_poly

from prover.algebra.derive import (charpoly, consistency, control_matrices, derived_scheme, divisibility,
                                   one_plus_z_multiplicity, sigma_text)
from prover.algebra.matrices import (corollary_3_1_holds, last_mask_coefficient, paper_matrices,
                                     proposition_2_2_holds)
from prover.algebra.scheme import Laurent, Scheme, poly_str
from prover.input.spec import SchemeSpec


def symbol_text(symbol: Laurent, param: str | None) -> str:
    terms = []
    for n, c in reversed(symbol.items()):
        cs = poly_str(c, param)
        coef = f"({cs})" if (" " in cs) else cs
        mon = "" if n == 0 else ("z" if n == 1 else f"z^{n}")
        if not mon:
            terms.append(coef)
        elif coef == "1":
            terms.append(mon)
        elif coef == "-1":
            terms.append(f"-{mon}")
        else:
            terms.append(f"{coef} {mon}")
    return " + ".join(terms).replace("+ -", "- ")


def rules_text(s: Scheme) -> list[str]:
    p, m = s.param, s.arity
    if m == 2:
        a, b = s.rules()
        return [f"a = [{', '.join(poly_str(c, p) for c in a)}]   (f_2i   = Σ_j a_j f_i+j)",
                f"b = [{', '.join(poly_str(c, p) for c in b)}]   (f_2i+1 = Σ_j b_j f_i+j)"]
    lhs = [f"f_{m}i" + (f"+{e}" if e else "") for e in range(m)]
    width = max(len(x) for x in lhs)
    return [f"r_{e} = [{', '.join(poly_str(c, p) for c in r)}]   ({lhs[e].ljust(width)} = Σ_j r_{e}[j] f_i+j)"
            for e, r in enumerate(s.rules())]


def _sympy_poly(chi: list[fmpq_poly], param: str | None):
    import sympy  # only for the factored display

    lam = sympy.Symbol("λ")
    w = sympy.Symbol(param or "w")
    expr = 0
    for k, c in enumerate(chi):
        expr += sum(sympy.Rational(int(x.p), int(x.q)) * w**i for i, x in enumerate(c.coeffs())) * lam**k
    return sympy.factor(sympy.expand(expr))


def matrix_text(m: list[list[fmpq_poly]], param: str | None) -> list[str]:
    cells = [[poly_str(c, param) for c in row] for row in m]
    width = max((len(c) for row in cells for c in row), default=1)
    return ["[ " + "  ".join(c.rjust(width) for c in row) + " ]" for row in cells]


def charpoly_text(m: list[list[fmpq_poly]], param: str | None) -> str:
    """The factored ``det(λI - m)``."""
    return str(_sympy_poly(charpoly(m), param)).replace('**', '^')


def matrices_text(s: Scheme) -> list[str]:
    """The matrices of DGL88 §2–§3 (``show --matrices``), see :mod:`prover.algebra.matrices`."""
    p = s.param
    pm = paper_matrices(s)
    if s.arity != 2:
        return _mary_matrices_text(s, pm)
    a, _ = s.rules()
    n1 = pm.M - 3
    why = (f"a_{s.m} = 0, n_1 = 2m - 2 = {n1}" if a[-1].is_zero() else f"a_{s.m} != 0, n_1 = 2m - 1 = {n1}")
    out = [f"  DGL88 matrices: m = {s.m}, {why}, M = n_1 + 3 = {pm.M}; "
           f"window f_{{i,k}} = [f_i .. f_{{i+{pm.M - 2}}}] (2.8)"]

    def block(title, m, chi=None):
        _block(out, title, m, p, chi)

    block("generator matrix A (2.9)", pm.A)
    block("A_0 = A[1..M-1; 1..M-1] (2.11)", pm.A0, "A_0")
    block("A_1 = A[2..M; 1..M-1] (2.11)", pm.A1, "A_1")
    lam = poly_str(last_mask_coefficient(s.symbol), p)
    ok = "holds" if proposition_2_2_holds(pm, s.symbol) else "FAILS"
    b0 = poly_str(s.rules()[1][0], p)
    out.append(f"    (2.19): det(λI - A_1)·(λ - ({lam})) = det(λI - A_0)·(λ - ({b0})) {ok}: "
               f"A_1 has A_0's eigenvalues with λ_M-1 = {lam} (the last mask coefficient) replaced by b_0")
    block(f"E_{pm.M} (3.13)", pm.E)
    block(f"E_{pm.M}^-1 (3.13)", pm.E_inv)
    block(f"E_{pm.M} A E_{pm.M}^-1", pm.EAE)
    if pm.C is None:
        out.append(f"    {pm.reason}")
        return out
    out.append(f"    last column = e^({pm.M}) (3.18): the scheme is consistent")
    block("C = (E_M A E_M^-1)[1..M-1; 1..M-1] (3.12), the generator matrix of ΔS (Proposition 3.2)", pm.C)
    block("C_0 = C[1..M-2; 1..M-2] (3.24)", pm.C0, "C_0")
    block("C_1 = C[2..M-1; 1..M-2] (3.24)", pm.C1, "C_1")
    ok = "holds" if corollary_3_1_holds(pm) else "FAILS"
    out.append(f"    (3.28): det(λI - A_i) = (λ - 1)·det(λI - C_i), i = 0, 1, {ok}: λ(C_i) = λ(A_i) \\ {{1}}")
    return out


def _block(out: list[str], title: str, m, param, chi: str | None = None) -> None:
    """``title:``, the matrix, and ``det(λI - chi)`` factored when ``chi`` names it."""
    out.append(f"  {title}:")
    out.extend("    " + line for line in matrix_text(m, param))
    if chi:
        out.append(f"    det(λI - {chi}) = {charpoly_text(m, param)}")


def _mary_matrices_text(s: Scheme, pm) -> list[str]:
    """DGL88's matrices for arity m (prover/algebra/matrices.py): A, the m matrices A_ε, E_M, C, C_ε."""
    p, m = s.param, s.arity
    W = len(pm.A_eps[0])
    out = [f"  DGL88 matrices for arity {m}: window W = {W} points f_{{i,k}} = [f_i .. f_{{i+{W - 1}}}], "
           f"A of order M = W + {m - 1} = {pm.M} (row p gives f_{m}i+p)"]

    def block(title, x, chi=None):
        _block(out, title, x, p, chi)

    block("generator matrix A (2.9)", pm.A)
    for e, x in enumerate(pm.A_eps):
        block(f"A_{e} = A[{e + 1}..{e + W}; 1..{W}] (2.11)", x, f"A_{e}")
    block(f"E_{pm.M} A E_{pm.M}^-1", pm.EAE)
    if pm.C is None:
        out.append(f"    {pm.reason}")
        return out
    out.append(f"    last column = e^({pm.M}) (3.18): the scheme is consistent")
    block("C = (E_M A E_M^-1)[1..M-1; 1..M-1] (3.12), the generator matrix of ΔS (Proposition 3.2)", pm.C)
    for e, x in enumerate(pm.C_eps):
        block(f"C_{e} = C[{e + 1}..{e + W - 1}; 1..{W - 1}] (3.24)", x, f"C_{e}")
    ok = "holds" if corollary_3_1_holds(pm) else "FAILS"
    out.append(f"    (3.28): det(λI - A_i) = (λ - 1)·det(λI - C_i), i = 0..{m - 1}, {ok}")
    return out


def show_text(spec: SchemeSpec, smoothness: int = 0, matrices: bool = False) -> str:
    s = spec.scheme
    p = s.param
    out = [f"scheme {s.name} ({spec.source})"]
    out.append(f"  free parameter: {p or 'none'}" +
               (f"; substitutions: {', '.join(f'{n} = {e}' for n, e in spec.substitutions)}" if spec.substitutions else ""))
    out += ["  " + line for line in rules_text(s)]
    out.append(f"  symbol α(z) = {symbol_text(s.symbol, p)}")
    m, sigma = s.arity, sigma_text(s.arity)
    if m != 2:
        out.append(f"  arity {m}: σ_{m}(z) = {sigma}")
    out.append(f"  consistency α(1) = {m} (DGL (2.21)): {consistency(s).describe(p)}")
    mult = one_plus_z_multiplicity(s)
    out.append(f"  {sigma}^k divides α identically for k <= {mult}")
    nxt = divisibility(s, mult + 1)
    out.append(f"  {sigma}^{mult + 1} | α: {nxt.describe(p)}")
    for l in range(0, smoothness + 1):
        for t in (0, 1, 2):
            if l == 0 and t == 0:
                continue
            if l + t > mult:
                continue
            d = derived_scheme(s, l, t)
            out.append(f"  {d.name}:")
            out += ["    " + line for line in rules_text(d)]
    l = smoothness
    if l + 1 <= mult:
        beta = derived_scheme(s, l, 1)
        for e, c in enumerate(control_matrices(beta.symbol, m)):
            out.append(f"  control-point matrix C_{e} of {beta.name} (DGL (3.24)):")
            out += ["    " + line for line in matrix_text(c, p)]
            out.append(f"    det(λI - C_{e}) = {str(_sympy_poly(charpoly(c), p)).replace('**', '^')}")
    else:
        out.append(f"  ΔD^{l}S does not exist identically ({sigma}^{l + 1} does not divide α)")
    if matrices:
        out += matrices_text(s)
    return "\n".join(out) + "\n"
