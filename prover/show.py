"""Text report of a scheme's exact derivations (``prover show``)."""

from __future__ import annotations

import sympy
from flint import fmpq_poly

from .derive import (charpoly, consistency, control_matrices, derived_scheme, divisibility,
                     one_plus_z_multiplicity)
from .scheme import Laurent, Scheme, poly_str
from .spec import SchemeSpec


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
    a, b = s.rules()
    p = s.param
    return [f"a = [{', '.join(poly_str(c, p) for c in a)}]   (f_2i   = Σ_j a_j f_i+j)",
            f"b = [{', '.join(poly_str(c, p) for c in b)}]   (f_2i+1 = Σ_j b_j f_i+j)"]


def _sympy_poly(chi: list[fmpq_poly], param: str | None):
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


def show_text(spec: SchemeSpec, smoothness: int = 0) -> str:
    s = spec.scheme
    p = s.param
    out = [f"scheme {s.name} ({spec.source})"]
    out.append(f"  free parameter: {p or 'none'}" +
               (f"; substitutions: {', '.join(f'{n} = {e}' for n, e in spec.substitutions)}" if spec.substitutions else ""))
    out += ["  " + line for line in rules_text(s)]
    out.append(f"  symbol α(z) = {symbol_text(s.symbol, p)}")
    out.append(f"  consistency α(1) = 2 (DGL (2.21)): {consistency(s).describe(p)}")
    mult = one_plus_z_multiplicity(s)
    out.append(f"  (1+z)^k divides α identically for k <= {mult}")
    nxt = divisibility(s, mult + 1)
    out.append(f"  (1+z)^{mult + 1} | α: {nxt.describe(p)}")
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
        for e, m in enumerate(control_matrices(beta.symbol)):
            out.append(f"  control-point matrix C_{e} of {beta.name} (DGL (3.24)):")
            out += ["    " + line for line in matrix_text(m, p)]
            out.append(f"    det(λI - C_{e}) = {str(_sympy_poly(charpoly(m), p)).replace('**', '^')}")
    else:
        out.append(f"  ΔD^{l}S does not exist identically ((1+z)^{l + 1} does not divide α)")
    return "\n".join(out) + "\n"
