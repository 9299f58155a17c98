"""Markdown and LaTeX of a ``prover-regularity-certificate``, laid out only after the checker
accepts it (``templates/regularity.{md,tex}.j2``).

Shown = verified: the scheme's name and rules come from :mod:`.scheme_view` (a file scheme by its
digest, its free-text name only as a quoted label); the theorem is the checker's own statement
(``claim.theorem`` must equal it), quoted verbatim; the bounds are the checker's: at least
``min(l − log_m λ, l + 1)`` with ``ρ_l ≤ λ`` (an invariant polytope) and, for interpolatory schemes,
at most ``l − log_m μ`` with ``ρ(P) ≥ μ^k`` (a product of ``k`` matrices), both shown in closed
form (``log_2(64/9)``) beside the certified decimals, which are re-derived from the file (read
exactly, rounded outward to six digits) and never shown as written.  A piece with ``exact`` (the
checker verified that both ends meet) says "exactly ``l − log_m ρ``" in closed form.
"""

from __future__ import annotations

from fractions import Fraction

from flint import fmpq, fmpz_poly

from prover.check import check_certificate
from prover.exact.algebraic import RealAlgebraic, algebraic_latex, algebraic_text, quadratic_form
from prover.render.doc import Doc
from prover.render.expr import rational_latex
from prover.render.jinja import ENV, tidy
from prover.render.numbers import bound_decimal
from prover.render.provenance import checked_with, package_text
from prover.render.scheme_view import file_scheme_line, scheme_view
from prover.render.style import LATEX, MARKDOWN

__all__ = ["regularity_markdown", "regularity_latex", "regularity_documents", "log_closed_form", "exact_form",
           "missing_pieces", "function_form", "function_groups", "breakpoint_text", "point_reason"]


def missing_pieces(cert: dict) -> list[tuple[Fraction, Fraction]]:
    """The parts of the (checked) certificate's ``param_range`` that no piece covers: nothing is
    certified there (no polytope closed: the joint spectral radius may reach 1, or the search failed)."""
    cl = cert["claim"]
    if cl.get("param_range") is None:
        return []
    lo, hi = (Fraction(x) for x in cl["param_range"])
    out, at = [], lo
    for p in cl["pieces"]:
        a, b = Fraction(p["lower_end"]), Fraction(p["upper_end"])
        if a > at:
            out.append((at, a))
        at = max(at, b)
    if at < hi:
        out.append((at, hi))
    return out


def _power_of(n: int, m: int) -> int | None:
    """``e`` with ``n = m^e`` (``n >= 1``), else None."""
    e = 0
    while n > 1 and n % m == 0:
        n, e = n // m, e + 1
    return e if n == 1 else None


def log_closed_form(l: int, x: Fraction, m: int) -> tuple[str, str]:
    """``l − log_m x`` exactly, as (LaTeX, plain text): ``log_m(m^l / x)``, an integer when that is a
    power of m (``2 − log_2(9/16) = log_2(64/9)``; ``1 − log_2(1/2) = 2``)."""
    q = Fraction(m) ** l / x
    if q.denominator == 1 and _power_of(q.numerator, m) is not None:
        e = str(_power_of(q.numerator, m))
        return e, e
    if q.numerator == 1 and _power_of(q.denominator, m) is not None:
        e = str(-_power_of(q.denominator, m))
        return e, e
    return f"\\log_{{{m}}} {rational_latex(q)}", f"log_{m}({q})"


def exact_form(cert: dict, k: int = 0) -> tuple[str, str] | None:
    """The exact regularity ``l − log_m ρ`` of piece ``k`` of a checked certificate, as (LaTeX, plain
    text) (``log_2(64/9)``), when the piece states ``exact`` (the checker verified that both ends
    meet there); else None."""
    pieces = cert["claim"]["pieces"]
    exact = pieces[k].get("exact") if k < len(pieces) else None
    if not exact:
        return None
    if isinstance(exact["rho"], dict):
        return algebraic_log_form(exact["smoothness"], exact["rho"], cert["scheme"].get("arity", 2))
    return log_closed_form(exact["smoothness"], Fraction(exact["rho"]), cert["scheme"].get("arity", 2))


def algebraic_log_form(l: int, rho: dict, m: int) -> tuple[str, str]:
    """``l − log_m μ`` for the checker-verified irrational ``μ`` (``{minpoly, isolating, …}``), as (LaTeX,
    text): ``2 − log_2(1 + sqrt(5))`` for ``μ = (1 + √5)/4`` (a denominator ``m^e`` moves into the
    integer part), else ``l − log_m μ`` with ``μ``'s minimal polynomial and isolating interval."""
    lo, hi = (fmpq(*map(int, x.split("/"))) for x in rho["isolating"])
    mu = RealAlgebraic(fmpz_poly(rho["minpoly"]), lo, hi)
    if mu.degree == 2:
        c, k, d, den = quadratic_form(mu)
        e = _power_of(den, m)
        root_t = f"sqrt({d})" if abs(k) == 1 else f"{abs(k)}*sqrt({d})"
        root_l = f"\\sqrt{{{d}}}" if abs(k) == 1 else f"{abs(k)}\\sqrt{{{d}}}"
        num_t = (f"-{root_t}" if k < 0 else root_t) if c == 0 else f"{c} {'-' if k < 0 else '+'} {root_t}"
        num_l = (f"-{root_l}" if k < 0 else root_l) if c == 0 else f"{c} {'-' if k < 0 else '+'} {root_l}"
        if e is not None:  # l − log_m((c + k√d)/m^e) = (l + e) − log_m(c + k√d)
            n = l + e
            head = "-" if n == 0 else f"{n} - "
            return f"{head}\\log_{{{m}}}({num_l})", f"{head}log_{m}({num_t})"
        return (f"{l} - \\log_{{{m}}}\\frac{{{num_l}}}{{{den}}}", f"{l} - log_{m}(({num_t})/{den})")
    return (f"{l} - \\log_{{{m}}} \\mu,\\ \\mu = {algebraic_latex(mu)}",
            f"{l} - log_{m}(mu), mu = {algebraic_text(mu)}")


def curve_terms_text(terms: list, pvar: str, evar: str, latex: bool) -> str:
    """``F(w, μ)`` from its checked ``[i, j, coefficient]`` terms (descending in the eigenvalue, then in the
    parameter), as LaTeX or plain text, with the parameter ``pvar`` and the eigenvalue ``evar``."""
    parts = []
    for i, j, c in sorted(terms, key=lambda t: (-t[1], -t[0])):
        q = Fraction(c)
        if latex:
            mono = "".join(x for x in ((f"{pvar}^{{{i}}}" if i > 1 else pvar if i == 1 else ""),
                                       (f"{evar}^{{{j}}}" if j > 1 else evar if j == 1 else "")))
        else:
            mono = "*".join(x for x in ((f"{pvar}^{i}" if i > 1 else pvar if i == 1 else ""),
                                        (f"{evar}^{j}" if j > 1 else evar if j == 1 else "")) if x)
        mag = abs(q)
        coef = ((f"\\tfrac{{{mag.numerator}}}{{{mag.denominator}}}" if latex else str(mag))
                if mag.denominator != 1 else str(mag.numerator))
        body = mono if mono and mag == 1 else (coef + ("" if latex or not mono else "*") + mono)
        parts.append(("-" if q < 0 else "+") + " " + body)
    text = " ".join(parts) if parts else "0"
    return text[2:] if text.startswith("+ ") else "-" + text[2:]


def _names(cert: dict) -> tuple[str, str, str, str]:
    """(parameter, eigenvalue) names as (LaTeX, text): ``μ`` for the eigenvalue, ``λ`` when the parameter
    is itself called mu (the ternary 4-point scheme)."""
    doc = Doc(cert, MARKDOWN)
    raw, var = doc.param or "x", doc.var or "x"
    if raw in ("mu", "μ"):
        return var, "\\lambda", raw, "lambda"
    return var, "\\mu", raw, "mu"


def function_form(cert: dict, k: int) -> tuple[str, str] | None:
    """The exact function ``l − log_m μ(w)`` of function piece ``k`` of a checked certificate, as (LaTeX,
    text), with ``F`` and the product ``Π`` (``μ^p`` an eigenvalue of ``Π(w)``), from the checked
    ``holder-curve`` item; None for another piece."""
    pieces = cert["claim"]["pieces"]
    if k >= len(pieces) or not pieces[k].get("function"):
        return None
    p, item = pieces[k], _evidence(cert, k, "holder-curve")
    l, m, word = p["smoothness"], cert["scheme"].get("arity", 2), p["function"]["product"]
    pl, el, pt, et = _names(cert)
    terms = (item.get("curve") or {}).get("terms") or []
    power_l = el if len(word) == 1 else f"{el}^{{{len(word)}}}"
    power_t = et if len(word) == 1 else f"{et}^{len(word)}"
    p_ = len(word)
    frac_l = "" if p_ == 1 else f"\\tfrac{{1}}{{{p_}}}"
    frac_t = "" if p_ == 1 else f"(1/{p_}) "
    head_l, head_t = ("-" if l == 0 else f"{l} - "), ("-" if l == 0 else f"{l} - ")
    of_l = "\\Delta S" if l == 0 else f"\\Delta D^{{{l}}} S"
    latex = (f"{head_l}{frac_l}\\log_{{{m}}} \\rho({_word(word)}({pl})),\\ \\rho({_word(word)}({pl})) = {power_l}:\\ "
             f"{curve_terms_text(terms, pl, el, True)} = 0\\ \\text{{(the matrices of }} {of_l}\\text{{)}}")
    text = (f"{head_t}{frac_t}log_{m} rho(T_{word}({pt})), rho(T_{word}({pt})) = {power_t}, "
            f"{curve_terms_text(terms, pt, et, False)} = 0 (the matrices of {'ΔS' if l == 0 else f'ΔD^{l}S'})")
    return latex, text


def point_reason(cert: dict, value: str) -> str:
    """Why a point piece of a checked certificate stands on its own, from the checked breakpoints: the order
    of the sum rules jumps there, or two exact pieces' curves meet there; else a value treated on its own."""
    for bp in cert["claim"].get("breakpoints") or []:
        if bp["at"]["isolating"] == [value, value]:
            return {"sum-rules": "the order of the sum rules jumps", "curves": "the curves of the exact pieces meet",
                    "smoothness": "the joint spectral radius of the left piece's ΔD^l S reaches 1"}[bp["why"]]
    return "a value treated on its own"


def breakpoint_text(bp: dict) -> str:
    """A checked breakpoint as text: its value (closed form from minpoly and isolating interval) and why."""
    lo, hi = (fmpq(*map(int, x.split("/"))) for x in bp["at"]["isolating"])
    x = RealAlgebraic(fmpz_poly(bp["at"]["minpoly"]), lo, hi)
    why = {"sum-rules": "the order of the sum rules jumps",
           "curves": "the curves of the exact pieces on both sides meet (the only root between them)",
           "smoothness": "the curve of the exact piece on its left meets mu = 1 (rho_l reaches 1: the end of C^l; "
                         "l drops by one)"}[bp["why"]]
    return f"{algebraic_text(x)}: {why}"


def _evidence(cert: dict, k: int, kind: str) -> dict:
    return next((e for e in cert.get("evidence") or [] if e.get("kind") == kind and e.get("piece") == k), {})


def _word(word: str) -> str:
    return " ".join(f"T_{{{c}}}" for c in word)


def _end(q) -> str:
    """A rational piece end as LaTeX: exact when short, else its decimal to 9 places (rounded; the end itself
    is the checked rational in the JSON)."""
    text = str(q)
    if len(text) <= 12:
        return rational_latex(text)
    x = float(Fraction(text))
    if x != 0 and abs(x) < 1e-4:
        mant, exp = f"{x:.6e}".split("e")
        return f"{mant} \\cdot 10^{{{int(exp)}}}"
    return f"{x:.9f}".rstrip("0")


def function_groups(cert: dict) -> list[list[int]]:
    """The indices of the function pieces of a checked certificate, consecutive pieces with the same ``l``,
    product and curve in one group (one formula on the union of their ranges, which meet)."""
    pieces = cert["claim"]["pieces"]

    def key(k):
        return (pieces[k]["smoothness"], pieces[k]["function"]["product"],
                str(_evidence(cert, k, "holder-curve").get("curve")))

    groups: list[list[int]] = []
    for k, p in enumerate(pieces):
        if not p.get("function"):
            continue
        if groups and groups[-1][-1] == k - 1 and key(k - 1) == key(k) and pieces[k - 1]["upper_end"] == p["lower_end"]:
            groups[-1].append(k)
        else:
            groups.append([k])
    return groups


def _functions(doc: Doc) -> list[dict]:
    """The function pieces of a checked certificate, consecutive ones with the same curve, ``l`` and product
    grouped: where, the formula (:func:`function_form`), the range of values, how many curve polytopes and boxes."""
    st, cert = doc.st, doc.cert
    var = doc.var or "x"
    pieces = cert["claim"]["pieces"]
    groups = function_groups(cert)
    out = []
    for g in groups:
        first, last = pieces[g[0]], pieces[g[-1]]
        latex, _ = function_form(cert, g[0])
        out.append({
            "where": st.m(f"{_end(first['lower_end'])} \\le {var} \\le {_end(last['upper_end'])}"),
            "formula": st.m(latex),
            "range": st.m("[" + min((bound_decimal(pieces[k]["lower"], "down", places=6) for k in g), key=float)
                           + ", " + max((bound_decimal(pieces[k]["upper"], "up", places=6) for k in g), key=float)
                           + "]"),
            "polytopes": len(g),
            "boxes": sum(len(_evidence(cert, k, "holder-curve").get("boxes") or []) for k in g),
            "vertices": max(len(_evidence(cert, k, "holder-curve").get("vertices") or []) for k in g),
            "l": first["smoothness"],
        })
    return out


def _breakpoints(doc: Doc) -> list[str]:
    st, out = doc.st, []
    for bp in doc.cert["claim"].get("breakpoints") or []:
        lo, hi = (fmpq(*map(int, x.split("/"))) for x in bp["at"]["isolating"])
        x = RealAlgebraic(fmpz_poly(bp["at"]["minpoly"]), lo, hi)
        value = st.m(f"{doc.var or 'x'} = {algebraic_latex(x)}" + ("" if x.is_rational() else f" \\approx {float(x):.9f}"))
        why = st.text({"sum-rules": "the order of the sum rules jumps there",
                       "curves": "the curves of the two pieces meet there (the only root of their resultant between them)",
                       "smoothness": "the left curve meets mu = 1 there (the joint spectral radius of its ΔD^l S "
                                     "reaches 1: the end of C^l; l drops by one)"}[bp["why"]])
        out.append(f"{value}: {why}")
    return out


def _pieces(doc: Doc) -> list[dict]:
    st, cert, l, m = doc.st, doc.cert, doc.l, doc.arity
    var = doc.var or "x"
    out = []
    for k, p in enumerate(cert["claim"]["pieces"]):
        if p.get("function"):
            continue
        poly, prod = _evidence(cert, k, "holder-polytope"), _evidence(cert, k, "holder-product")
        lam = Fraction(poly["lambda"]) if poly.get("lambda") else None
        mu = Fraction(prod["mu"]) if prod.get("mu") else None
        lower = bound_decimal(p["lower"], "down", places=6)
        upper = None if p.get("upper") is None else bound_decimal(p["upper"], "up", places=6)
        lp = p.get("smoothness", l)  # the l of this piece's polytope
        low_form = log_closed_form(lp, lam, m)[0] if lam else None
        top = prod.get("smoothness", l)  # the upper end is K - 1 - log_m mu (ΔD^(K-1) S at the value)
        up_form = log_closed_form(top, mu, m)[0] if (mu and upper is not None) else None
        exact = exact_form(cert, k)
        where = at = None
        if p.get("lower_end") is not None and p["lower_end"] == p["upper_end"]:
            where = st.m(f"{var} = {rational_latex(p['value'])}") + " " + st.text(f"({point_reason(cert, p['value'])})")
            at = st.m(f"{var} = {rational_latex(p['value'])}")
        elif p.get("lower_end") is not None and cert.get("version", 3) < 4:  # version 3: as it always was shown
            where = st.m(f"{rational_latex(p['lower_end'])} \\le {var} \\le {rational_latex(p['upper_end'])}")
            at = st.m(f"{var} = {rational_latex(p['value'])}")
        elif p.get("lower_end") is not None:  # version 4: long box ends as decimals (exact in the JSON)
            where = st.m(f"{_end(p['lower_end'])} \\le {var} \\le {_end(p['upper_end'])}")
            rel = "=" if len(str(p["value"])) <= 12 else "\\approx"
            at = st.m(f"{var} {rel} {_end(p['value'])}")
        out.append({
            "where": where, "at": at,
            "lower": st.m(lower), "upper": st.m(upper) if upper is not None else None,
            "exact": st.m(exact[0]) if exact else None,
            "lower_form": st.m(f"\\min\\left({low_form}, {lp + 1}\\right) \\ge {lower}") if low_form else None,
            "upper_form": st.m(f"{up_form} \\le {upper}") if up_form else None,
            "bracket": st.m(f"[{lower}, {upper}]" if upper is not None else f"[{lower}, \\infty)"),
            "exact_bracket": (st.m(f"\\left[\\min\\left({low_form}, {lp + 1}\\right), {up_form}\\right]")
                              if low_form and up_form else None),
            "lambda": st.m(f"\\rho_{{{lp}}} \\le \\lambda = {rational_latex(lam)}") if lam else None,
            "l": lp, "ceiling": lp + 1,
            "vertices": len(poly.get("vertices") or []),
            "product": (st.m(f"P = {_word(prod['word'])}") if prod.get("word") else None),
            "product_of": (st.m("\\Delta D^{%d} S" % top if top else "\\Delta S") if prod.get("word") else None),
            "mu": (st.m(("\\rho(P) \\ge \\mu" if len(prod["word"]) == 1 else f"\\rho(P) \\ge \\mu^{{{len(prod['word'])}}}")
                        + f",\\ \\mu = {rational_latex(mu)}")
                   if mu and prod.get("word") else None),
        })
    return out


def regularity_context(cert: dict, st, stem: str | None = None) -> dict:
    doc = Doc(cert, st)
    cl = cert["claim"]
    l, m = doc.l, doc.arity
    ident = doc.identity
    theorem = str(cl.get("theorem", ""))
    return {
        "heading": st.text(ident.heading),
        "file": file_scheme_line(doc),
        "check": (checked_with(cert, st, f"{stem}.json") if stem else
                  st.code("prover check") + " " + package_text(cert, st) + " on this certificate's JSON file"),
        "scheme": scheme_view(doc),
        "ar": doc.arity_view(),
        "var": st.m(doc.var) if doc.var else None,
        "l": l,
        # the checker's own statement, verbatim (claim.theorem must equal it)
        "theorem": st.code(theorem) if st.kind == "md" else st.text(theorem),
        "matrices": st.m(", ".join(f"T_{{{e}}}" for e in range(m))) + " of " + st.m(doc.dls(delta=True)),
        "interpolatory": bool(cl.get("interpolatory")),
        "parametric": doc.param is not None,
        "pieces": _pieces(doc),
        "functions": _functions(doc),
        "ev": st.m(_names(cert)[1]),
        "ev_power": st.m(f"{_names(cert)[1]}^p = \\rho(\\Pi)"),
        "ev_range": st.m(f"1/m \\le {_names(cert)[1]} < 1"),
        "breakpoints": _breakpoints(doc),
        "missing": [st.m(f"{rational_latex(a)} \\le {doc.var or 'x'} \\le {rational_latex(b)}")
                    for a, b in missing_pieces(cert)],
        "format": st.text(f"{cert.get('format', '?')} version {cert.get('version', '?')}"),
    }


def regularity_documents(cert: dict, formats=("md", "tex"), stem: str | None = None) -> dict[str, str]:
    """``{format: text}``; the certificate is checked first (a rejected one raises CheckFailure).
    ``stem``: the file name (without ``.json``) the "How to check" line names."""
    check_certificate(cert)
    out = {}
    for f in formats:
        st = MARKDOWN if f == "md" else LATEX
        text = tidy(ENV.get_template(f"regularity.{f}.j2").render(**regularity_context(cert, st, stem)))
        out[f] = text if f == "md" else "".join(ch if ch.isascii() else f"[U+{ord(ch):04X}]" for ch in text)
    return out


def regularity_markdown(cert: dict, stem: str | None = None) -> str:
    return regularity_documents(cert, ("md",), stem)["md"]


def regularity_latex(cert: dict, stem: str | None = None) -> str:
    return regularity_documents(cert, ("tex",), stem)["tex"]
