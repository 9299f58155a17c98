"""DGL88's matrices of a certificate's scheme as a reader sees them: A (2.9),
A_0, A_1 (2.11), C (3.12), C_0, C_1 (3.24), and their characteristic
polynomials factored over Q; and, for C^l with l >= 1, the control-point
matrices of ΔD^l S that the spectral condition P(l) is about, labelled so.

The scheme's matrices are the certificate's ``matrices`` section (the checker
recomputes every entry); those of ΔD^l S are derived from the scheme's rules by
the checker's own code (:mod:`prover.check.derive`, the derivation that
decides P(l)).  The factoring (sympy) is presentation of exact coefficients; a
product that sympy cannot split is shown expanded.
"""

from __future__ import annotations

from fractions import Fraction

from prover.check import derive
from prover.check.grammar import parse_expr
from prover.render.doc import Doc
from prover.render.expr import poly_latex, rational_latex

__all__ = ["MATRIX_LIMIT", "matrices_view"]


def _fractions(poly) -> list[Fraction]:
    return [Fraction(str(c)) for c in poly]


# Matrices larger than this are shown by their size only (the JSON has them all).
MATRIX_LIMIT = 12


def _trim(cs: list[Fraction]) -> list[Fraction]:
    cs = list(cs)
    while cs and cs[-1] == 0:
        cs.pop()
    return cs


def _lambda_poly_latex(cs: list[list[Fraction]], var: str | None, lam: str) -> str:
    """A polynomial in ``lam`` whose coefficients (ascending in ``lam``) are polynomials in
    the parameter (ascending), printed from the highest power of ``lam`` down."""
    v = var or "x"
    out = ""
    for k in range(len(cs) - 1, -1, -1):
        c = _trim(cs[k])
        if not c:
            continue
        mon = "" if k == 0 else lam if k == 1 else f"{lam}^{{{k}}}"
        nonzero = [(i, x) for i, x in enumerate(c) if x != 0]
        neg = nonzero[0][1] < 0
        mag = [-x for x in c] if neg else c
        if len(nonzero) == 1:
            coef = poly_latex(mag, v)
            body = mon if (coef == "1" and mon) else coef + (" " if mon and coef[-1:].isalpha() and
                                                              not mon.startswith("\\") else "") + mon
        elif mon:
            body = f"\\left({poly_latex(mag, v)}\\right){mon}"
        else:  # a constant term with several terms: as printed, its first sign outside
            body = poly_latex(c, v)
            neg, body = body.startswith("-"), body.lstrip("-")
        if not out:
            out = ("-" if neg else "") + body
        else:
            out += (" - " if neg else " + ") + body
    return out or "0"


_FACTORS: dict = {}


def _charpoly_factors(chi: list[list[Fraction]], parametric: bool):
    """Cached :func:`_factor_charpoly` (the same polynomials recur: A_0 and A_1, C_0 and C_1)."""
    key = (tuple(tuple(cs) for cs in chi), parametric)
    if key not in _FACTORS:
        _FACTORS[key] = _factor_charpoly(chi, parametric)
    return _FACTORS[key]


def _factor_charpoly(chi: list[list[Fraction]], parametric: bool):
    """``(constant, [(factor, multiplicity), ...])`` of ``chi`` (ascending in lambda, each
    coefficient ascending in the parameter) over Q, every factor monic in lambda and given
    in the same form as ``chi``; sorted by degree, then by coefficients.  None if sympy
    cannot factor it into factors monic up to a rational constant (presentation only)."""
    import sympy  # imported by the renderings that factor (not by ``import prover``)

    try:
        lam, p = sympy.symbols("lambda_ p_", real=True)
        expr = sum(sum(sympy.Rational(c.numerator, c.denominator) * p**i for i, c in enumerate(cs)) * lam**k
                   for k, cs in enumerate(chi))
        if expr == 0:
            return None
        const, factors = sympy.factor_list(sympy.expand(expr), lam, p) if parametric else \
            sympy.factor_list(sympy.expand(expr), lam)
        const = Fraction(str(sympy.Rational(const)))
        out = []
        for f, e in factors:
            P = sympy.Poly(f, lam)
            rows = []
            for c in reversed(P.all_coeffs()):  # ascending in lambda
                cq = sympy.Poly(c, p).all_coeffs() if parametric else [c]
                rows.append([Fraction(str(sympy.Rational(x))) for x in reversed(cq)])
            lead = _trim(rows[-1])
            if len(lead) != 1:
                return None  # leading coefficient depends on the parameter: not expected for det(λI - X)
            rows = [[x / lead[0] for x in r] for r in rows]
            const *= lead[0] ** int(e)
            out.append(([_trim(r) for r in rows], int(e)))
        out.sort(key=lambda fe: (len(fe[0]), max(len(r) for r in fe[0]),
                                 [[(x.numerator, x.denominator) for x in r] for r in fe[0]], fe[1]))
        return const, out
    except Exception:  # pragma: no cover - presentation falls back to the expanded polynomial
        return None


def _lam(doc: Doc) -> str:
    return "\\mu" if doc.var in ("\\lambda",) else "\\lambda"


def _matrix_display(doc: Doc, name: str, rows) -> str:
    """``name = (pmatrix)`` of rows of math as display math on several lines: each row ends with
    ``\\\\`` at the end of its line (where GitHub's Markdown leaves it alone)."""
    lines = []
    for i, row in enumerate(rows):
        cells = " & ".join(doc.st.fix(c) for c in row)
        lines.append("  " + cells + (" \\\\" if i < len(rows) - 1 else ""))
    body = doc.st.fix(name) + " = \\begin{pmatrix}\n" + "\n".join(lines) + "\n\\end{pmatrix}"
    if doc.st.kind == "md":
        return "$$\n" + body + "\n$$"
    return "\\[\n" + body + "\n\\]"


def _charpoly_parts(doc: Doc, chi) -> list[str]:
    """``det(λI - X)`` factored over Q (sympy; presentation of the verified coefficients),
    as the pieces of a product: the constant (if not 1), then the factors."""
    lam = _lam(doc)
    cs = [_fractions(c) for c in chi]
    fac = _charpoly_factors(cs, doc.param is not None)
    if fac is None:
        return [_lambda_poly_latex(cs, doc.var, lam)]
    const, factors = fac
    parts = []
    for f, e in factors:
        text = _lambda_poly_latex(f, doc.var, lam)
        bare = text == lam
        if e > 1:
            parts.append((text if bare else f"({text})") + f"^{{{e}}}")
        else:
            parts.append(text if bare or len(factors) == 1 else f"({text})")
    if not parts:
        return [rational_latex(const)]
    if const != 1:
        parts[0] = ("-" if const == -1 else rational_latex(const) + " ") + parts[0]
    return parts


def _charpoly_display(doc: Doc, name: str, chi) -> str:
    lam = _lam(doc)
    lhs = f"\\chi_{{{name}}}({lam}) = \\det({lam} I - {name}) = "
    parts = _charpoly_parts(doc, chi)
    if doc.st.kind == "md" or sum(len(p) for p in parts) <= 110:
        return doc.st.dm(lhs + "".join(parts))
    lines, cur = [], ""
    for p in parts:  # a long product in LaTeX: several lines of a multline* display
        if cur and len(cur) + len(p) > 110:
            lines.append(cur)
            cur = ""
        cur += p
    lines.append(cur)
    return ("\\begin{multline*}\n" + doc.st.fix(lhs + lines[0])
            + "".join(" \\\\\n  \\cdot " + doc.st.fix(x) for x in lines[1:]) + "\n\\end{multline*}")


def matrices_view(doc: Doc) -> dict | None:
    mx = doc.cert.get("matrices")
    if not isinstance(mx, dict) or not isinstance(mx.get("A"), list):
        return None
    M = int(mx.get("M") or len(mx["A"]))
    big = M > MATRIX_LIMIT
    m = doc.st.m
    consistent = mx.get("C") is not None
    # for l = 0 the spectral condition P(0) is about these C_0, C_1 (Proposition 3.2; M >= 3)
    l0 = doc.l == 0 and consistent and M >= 3 and bool(doc.evidence("spectral"))
    control = (", a control-point matrix of " + m("\\Delta S") + (" (used by the spectral condition)" if l0 else "")
               if consistent and M >= 3 else "")

    def rows_cols(r, c, of):
        return f"rows and columns {m(r)} of {m(of)}" if r == c else f"rows {m(r)}, columns {m(c)} of {m(of)}"

    ar = doc.arity
    W = M - ar + 1  # the window (DGL88's M - 1 for a binary scheme)

    binary = {("A", 0): ("1, \\dots, M-1", "1, \\dots, M-1"), ("A", 1): ("2, \\dots, M", "1, \\dots, M-1"),
              ("C", 0): ("1, \\dots, M-2", "1, \\dots, M-2"), ("C", 1): ("2, \\dots, M-1", "1, \\dots, M-2")}

    def rows_of(e: int, of: str) -> str:
        """Which rows and columns of A (or C) the e-th control matrix is (DGL88's wording when binary)."""
        if ar == 2:
            return rows_cols(*binary[(of, e)], of)
        size = "W" if of == "A" else "W-1"
        rows = f"1, \\dots, {size}" if e == 0 else f"{e + 1}, \\dots, {size}+{e}"
        return rows_cols(rows, f"1, \\dots, {size}", of)

    specs = [("A", "A", "(2.9)", "the generator matrix")]
    specs += [(f"A{e}", f"A_{e}", "(2.11)", rows_of(e, "A")) for e in range(ar)]
    specs.append(("C", "C", "(3.12)", rows_cols("1, \\dots, M-1", "1, \\dots, M-1", "E_M A E_M^{-1}")
                  + ", the generator matrix of " + m("\\Delta S") + " (Proposition 3.2)"))
    specs += [(f"C{e}", f"C_{e}", "(3.24)", rows_of(e, "C") + control) for e in range(ar)]
    blocks = []
    for key, name, eq, what in specs:
        rows = mx.get(key)
        if not isinstance(rows, list) or not all(isinstance(r, list) for r in rows):
            continue
        n = len(rows)
        blocks.append({
            "name": doc.st.m(name), "eq": eq, "what": what,
            "size": doc.st.m(f"{n} \\times {n}"),
            "display": None if big or n == 0 else _matrix_display(doc, name, [[doc.coef(c) for c in r] for r in rows]),
            "empty": n == 0,
        })
    chis = []
    for key, name in [(f"A{e}", f"A_{e}") for e in range(ar)] + [(f"C{e}", f"C_{e}") for e in range(ar)]:
        chi = (mx.get("charpolys") or {}).get(key)
        try:
            display = _charpoly_display(doc, name, chi) if isinstance(chi, list) else None
        except (ValueError, TypeError, ZeroDivisionError):  # not a list of polynomials: not shown
            display = None
        if display is not None:
            chis.append({"name": doc.st.m(f"\\chi_{{{name}}}"), "display": display})
    return {
        "M": M,
        "M_math": doc.st.m(f"M = {M}"),
        "big_math": doc.st.m(f"M = {M} > {MATRIX_LIMIT}"),
        "W_math": doc.st.m(f"W = {W}"),
        "big": big,
        "limit": MATRIX_LIMIT,
        "blocks": blocks,
        "charpolys": chis,
        "consistent": consistent,
        "lam": doc.st.m(_lam(doc)),
        "chi_def": doc.st.m(f"\\chi_X({_lam(doc)}) = \\det({_lam(doc)} I - X)"),
        "rel_328": doc.st.m(f"\\chi_{{A_i}}({_lam(doc)}) = ({_lam(doc)} - 1) \\chi_{{C_i}}({_lam(doc)})"),
        "l0": l0,
        "spectral": _spectral_matrices(doc),
    }


def _scheme_rules(doc: Doc) -> list:
    """The certificate's rules (``even``/``odd`` or ``rules``) as polynomials."""
    s = doc.cert["scheme"]
    if doc.arity == 2:
        return [[parse_expr(c, doc.param, f"scheme.{k}") for c in s[k]] for k in ("even", "odd")]
    return [[parse_expr(c, doc.param, "scheme.rules") for c in r] for r in s["rules"]]


def _spectral_matrices(doc: Doc) -> dict | None:
    """For l >= 1 with a ``spectral`` item: C_0 … C_{m-1} of ΔD^l S (symbol
    ``m^l z^{(l+1)(m-1)} α/σ_m^{l+1}``, DGL88 (2.9), (2.11)) and their characteristic
    polynomials, as the checker derives them."""
    if doc.l == 0 or not doc.evidence("spectral"):
        return None
    # the spectral item exists only where σ_m^{l+1} divides alpha identically (the checker verified it)
    m = doc.arity
    beta = derive.difference_symbol(derive.scheme_symbol(_scheme_rules(doc)), doc.l, 1, m)
    st, op = doc.st, doc.dls(delta=True)
    blocks, chis = [], []
    for name, C in zip([f"C_{e}" for e in range(m)], derive.control_matrices(beta, m)):
        n = len(C)
        rows = [[doc.poly([Fraction(str(c)) for c in e.coeffs()]) for e in r] for r in C]
        blocks.append({"name": st.m(name), "size": st.m(f"{n} \\times {n}"),
                       "display": None if n == 0 or n + 1 > MATRIX_LIMIT else _matrix_display(doc, name, rows)})
        chi = [[str(c) for c in p.coeffs()] for p in derive.charpoly(C, "render")]
        chis.append({"name": st.m(f"\\chi_{{{name}}}"), "display": _charpoly_display(doc, name, chi)})
    return {"op": st.m(op), "title": "Control-point matrices of " + st.m(op) + " (used by the spectral condition)",
            "beta": st.m("\\beta(z) = " + (f"{m} " if doc.l == 1 else f"{m}^{{{doc.l}}} ")
                         + f"z^{{{(doc.l + 1) * (m - 1)}}} \\alpha(z) / {doc.sigma()}^{{{doc.l + 1}}}"),
            "P": st.m(f"P({doc.l})"), "blocks": blocks, "charpolys": chis}
