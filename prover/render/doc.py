"""The document being built from one certificate: the certificate, its output
style, the scheme's identity, its parameter and smoothness, the numbers'
symbol table, and the small formula helpers (coefficients, rules, operators)
every view uses."""

from __future__ import annotations

from prover.render.expr import ExprError, expr_latex, name_latex, poly_latex, rule_latex
from prover.render.identity import scheme_identity
from prover.render.numbers import Numbers
from prover.render.style import Style

__all__ = ["Doc", "power", "sigma_latex"]


def power(base: str, k: int) -> str:
    return base if k == 1 else f"{base}^{{{k}}}"


def sigma_latex(m: int) -> str:
    """``σ_m(z) = 1 + z + … + z^{m-1}`` as it is printed: ``(1+z)``, ``(1+z+z^{2})``, …"""
    return "(" + "+".join(["1", "z"] + [f"z^{{{k}}}" for k in range(2, m)]) + ")"


class Doc:
    """One certificate seen in one output language."""

    def __init__(self, cert: dict, st: Style):
        self.cert = cert
        self.st = st
        scheme = cert.get("scheme", {})
        params = list(scheme.get("params") or [])
        self.param = params[0] if params else None
        self.var = name_latex(self.param, st.mathrm_escape) if self.param else None
        self.claim = cert.get("claim", {})
        self.l = int(self.claim.get("smoothness", 0))
        arity = scheme.get("arity", 2)  # the Fourier formats are binary and have no arity
        self.arity = arity if isinstance(arity, int) and not isinstance(arity, bool) and arity >= 2 else 2
        self.prange = self.claim.get("param_range")
        self.identity = scheme_identity(scheme)
        # numbers without a closed form are xi_1, xi_2, ...: rho names spectral radii (rho(P), rho_l)
        self.nums = Numbers(st, self.var, self.prange, "\\eta" if self.param in ("xi", "ξ") else "\\xi")

    def evidence(self, kind: str) -> list[dict]:
        return [e for e in self.cert.get("evidence", []) if e.get("kind") == kind]

    # coefficients and rules ----------------------------------------------------
    def name_math(self, name: str) -> str:
        return name_latex(name, self.st.mathrm_escape)

    def coef(self, text) -> str:
        """A coefficient string as math (unparseable text is shown verbatim)."""
        try:
            return expr_latex(str(text), self.name_math)
        except ExprError:
            return self.st.mathrm(text)

    def vec(self, coeffs) -> str:
        return "\\left(" + ",\\ ".join(self.coef(c) for c in coeffs) + "\\right)"

    def rules(self, even, odd, f="f") -> dict:
        fb = self.st.mathrm
        m = max(len(even), len(odd)) - 1
        return {
            "m": m,
            "a": self.st.m("a = " + self.vec(even)),
            "b": self.st.m("b = " + self.vec(odd)),
            "even": self.st.m(f"{f}_{{2i}} = " + rule_latex(even, self.name_math, fb, f)),
            "odd": self.st.m(f"{f}_{{2i+1}} = " + rule_latex(odd, self.name_math, fb, f)),
            "even_display": self.st.dm(f"{f}_{{2i}} = " + rule_latex(even, self.name_math, fb, f)),
            "odd_display": self.st.dm(f"{f}_{{2i+1}} = " + rule_latex(odd, self.name_math, fb, f)),
        }

    def rule_lists(self, rules, f="f") -> dict:
        """The m rules ``f_{mi+ε} = Σ_j r_ε[j] f_{i+j}`` of an m-ary scheme (each a display)."""
        fb, m = self.st.mathrm, len(rules)
        lines = []
        for e, rule in enumerate(rules):
            lhs = f"{f}_{{{m}i}}" if e == 0 else f"{f}_{{{m}i+{e}}}"
            lines.append({"inline": self.st.m(lhs + " = " + rule_latex(rule, self.name_math, fb, f)),
                          "display": self.st.dm(lhs + " = " + rule_latex(rule, self.name_math, fb, f)),
                          "vector": self.st.m(f"r_{{{e}}} = " + self.vec(rule))})
        return {"m": max((len(r) for r in rules), default=1) - 1, "lines": lines}

    def scheme_rules(self, entry: dict, f="f") -> dict:
        """The rules of a scheme or derived scheme entry of the certificate (``even``/``odd``
        or ``rules``), with ``binary`` saying which form the templates lay out."""
        if self.arity == 2:
            return dict(self.rules(list(entry.get("even") or []), list(entry.get("odd") or []), f), binary=True)
        return dict(self.rule_lists([list(r) for r in entry.get("rules") or []], f), binary=False)

    def poly(self, coeffs) -> str:
        """An evidence polynomial (ascending rationals), as raw math."""
        return poly_latex(coeffs, self.var)

    # operators -----------------------------------------------------------------
    def operator(self, t: int) -> str:
        """``\\Delta^t D^l S``."""
        d = "\\Delta" if t == 1 else f"\\Delta^{{{t}}}"
        dl = "" if self.l == 0 else " D" if self.l == 1 else f" D^{{{self.l}}}"
        return d + dl + " S"

    def dls(self, delta: bool = False, l: int | None = None) -> str:
        """``D^l S`` (``S`` when l = 0), or ``\\Delta D^l S`` with ``delta``."""
        l = self.l if l is None else l
        d = "" if l == 0 else "D " if l == 1 else f"D^{{{l}}} "
        return ("\\Delta " if delta else "") + d + "S"

    def sigma(self) -> str:
        """``(1+z)`` (binary), ``(1+z+z^{2})`` (ternary), …"""
        return sigma_latex(self.arity)

    def gamma(self, t: int) -> str:
        """The symbol of Delta^t D^l S, simplified for small exponents
        (``m^l z^{(l+t)(m-1)} α(z) / σ_m(z)^{l+t}``)."""
        l, m = self.l, self.arity
        two = "" if l == 0 else f"{m} " if l == 1 else f"{m}^{{{l}}} "
        return f"{two}{power('z', (l + t) * (m - 1))} \\alpha(z) / {power(self.sigma(), l + t)}"

    def arity_view(self) -> dict:
        """The words of the documents that depend on the arity m (binary: DGL88's, unchanged)."""
        m = self.arity
        return {
            "binary": m == 2,
            "m": str(m),
            "sigma": self.sigma(),
            "zexp": "l+t" if m == 2 else f"{m - 1}(l+t)",
            "Cs": ", ".join(f"$C_{e}$" for e in range(m)),
            "Cs_and": ", ".join(f"$C_{e}$" for e in range(m - 1)) + f" and $C_{m - 1}$",
            "As_and": ", ".join(f"$A_{e}$" for e in range(m - 1)) + f" and $A_{m - 1}$",
            "Ts": ", ".join(f"T_{e}" for e in range(m)),
            "Tnorms": ", ".join(f"$\\|T_{e}\\|_K < 1$" for e in range(m - 1)) + f" and $\\|T_{m - 1}\\|_K < 1$",
            "indices": ", ".join(str(e) for e in range(m)),
            "name": {3: "ternary", 4: "quaternary"}.get(m, f"{m}-ary"),
        }
