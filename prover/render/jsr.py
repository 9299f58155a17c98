"""Text, JSON and Markdown of a ``prover-jsr-certificate`` — from checked data only (the certificate
after :func:`prover.check.check_certificate` and the lines it returned)."""

from __future__ import annotations

from fractions import Fraction

from flint import fmpq, fmpz_poly

from prover.exact.algebraic import RealAlgebraic, algebraic_text
from prover.render.regularity import curve_terms_text

__all__ = ["jsr_json", "jsr_text", "jsr_markdown", "exact_text"]


def _poly(cs) -> str:
    terms = []
    for k in range(len(cs) - 1, -1, -1):
        c = cs[k]
        if c in (0, "0"):
            continue
        mon = "" if k == 0 else ("x" if k == 1 else f"x^{k}")
        terms.append(f"{c}{'*' if mon and str(c) not in ('1', '-1') else ''}{mon}" if str(c) not in ("1", "-1") or not mon
                     else ("-" if str(c) == "-1" else "") + mon)
    return " + ".join(terms).replace("+ -", "- ") or "0"


def exact_text(exact: dict | None) -> str | None:
    """The closed form (``3*sqrt(2)``) or ``root of <minimal polynomial> in [lo, hi] (≈ …)``, from the
    checker-verified minimal polynomial and isolating interval."""
    if exact is None:
        return None
    lo, hi = (fmpq(*map(int, x.split("/"))) for x in exact["isolating"])
    return algebraic_text(RealAlgebraic(fmpz_poly(exact["minpoly"]), lo, hi))


def jsr_json(res) -> dict:
    cl = res.cert["claim"]
    ex = cl["exact"]
    return {"family": res.family.name, "matrices": len(res.cert["matrices"]), "order": len(res.cert["matrices"][0]),
            "lower": cl["lower"], "upper": cl["upper"], "exact": exact_text(ex),
            "minpoly": None if ex is None else ex["minpoly"], "isolating": None if ex is None else ex["isolating"],
            "decimal": None if ex is None else ex["decimal"], "product": cl["product"],
            "charpoly": cl["charpoly"], "why_not_exact": res.reason, "certificate": res.path}


def jsr_text(res) -> str:
    j = jsr_json(res)
    lines = [f"{j['family']}: joint spectral radius of {j['matrices']} matrices of order {j['order']} (certified)"]
    if j["exact"] is not None:
        lines.append(f"  exact   JSR = {j['exact']} = rho(P({j['product']}))^(1/{len(j['product'])})")
        lines.append(f"          minimal polynomial {_poly(j['minpoly'])}, isolating [{j['isolating'][0]}, "
                     f"{j['isolating'][1]}], ≈ {j['decimal']}")
    else:
        lines.append(f"  no exact value: {j['why_not_exact']}")
    lines.append(f"  lower   {j['lower']}")
    lines.append(f"  upper   {j['upper']}")
    lines.append(f"  product P({j['product']}), length {len(j['product'])}")
    lines.append(f"  certificate {j['certificate']} (checked)")
    return "\n".join(lines) + "\n"


def jsr_markdown(cert: dict, lines: list[str]) -> str:
    cl = cert["claim"]
    out = ["# Joint spectral radius certificate", ""]
    for k, m in enumerate(cert["matrices"]):
        out.append(f"A_{k} = [" + "; ".join(" ".join(r) for r in m) + "]  ")
    out.append("")
    if cl["exact"] is not None:
        out.append(f"**JSR = ${cl['exact']['latex']}$** ≈ {cl['exact']['decimal']}, "
                   f"= ρ(P({cl['product']}))^(1/{len(cl['product'])}).")
    else:
        out.append(f"**{cl['lower']} ≤ JSR ≤ {cl['upper']}**.")
    out += ["", f"Theorem: {cl['theorem']}.", "", "Verified by `prover check`:", ""]
    out += [f"- {line}" for line in lines]
    return "\n".join(out) + "\n"


# -- one parameter: prover jsr FILE.toml --param-range LO,HI --------------------------------------


def _entry_text(cs: list[str], var: str) -> str:
    parts = []
    for k, c in enumerate(cs):
        q = Fraction(c)
        if q == 0:
            continue
        mono = "" if k == 0 else (var if k == 1 else f"{var}^{k}")
        body = mono if mono and abs(q) == 1 else str(abs(q)) + ("*" + mono if mono else "")
        parts.append(("-" if q < 0 else "+") + " " + body)
    if not parts:
        return "0"
    text = " ".join(parts)
    return text[2:] if text.startswith("+ ") else "-" + text[2:]


def _rho(word: str) -> str:
    return f"rho(P({word}))" if len(word) == 1 else f"rho(P({word}))^(1/{len(word)})"


def jsr_range_curve(cert: dict, k: int) -> str:
    """``G(t, x) = 0`` for ``x = JSR(t)`` on piece ``k`` of a checked range certificate: the item's
    ``F(t, μ)`` at ``μ = x / c`` (scaled so that the top coefficient is 1), as text."""
    c = Fraction(cert["claim"]["scale"])
    item = next(e for e in cert["evidence"] if e.get("piece") == k)
    terms = [(i, j, Fraction(q) / c ** j) for i, j, q in item["curve"]["terms"]]
    top = max(terms, key=lambda t: (t[1], t[0]))[2]
    name = "lambda" if cert["param"] in ("x", "lambda") else "x"
    return curve_terms_text([[i, j, str(q / top)] for i, j, q in terms], cert["param"], name, False), name


def jsr_range_groups(cert: dict) -> list[list[int]]:
    """Consecutive pieces with the same product and curve (one formula on the union of their ranges)."""
    pieces, groups = cert["claim"]["pieces"], []
    for k, p in enumerate(pieces):
        key = (p["product"], jsr_range_curve(cert, k)[0])
        if groups and pieces[groups[-1][-1]]["upper_end"] == p["lower_end"] and \
                (pieces[groups[-1][-1]]["product"], jsr_range_curve(cert, groups[-1][-1])[0]) == key:
            groups[-1].append(k)
        else:
            groups.append([k])
    return groups


def jsr_range_json(res) -> dict:
    cl, t = res.cert["claim"], res.cert["param"]
    return {"family": res.family.name, "param": t, "param_range": cl["param_range"], "scale": cl["scale"],
            "functions": [{"lower_end": cl["pieces"][g[0]]["lower_end"], "upper_end": cl["pieces"][g[-1]]["upper_end"],
                           "product": cl["pieces"][g[0]]["product"], "curve": jsr_range_curve(res.cert, g[0])[0],
                           "lower": min((cl["pieces"][k]["lower"] for k in g), key=float),
                           "upper": max((cl["pieces"][k]["upper"] for k in g), key=float), "pieces": g}
                          for g in jsr_range_groups(res.cert)],
            "notes": res.notes, "certificate": res.path}


def jsr_range_text(res) -> str:
    j = jsr_range_json(res)
    t = j["param"]
    lines = [f"{j['family']}: joint spectral radius on {t} in [{j['param_range'][0]}, {j['param_range'][1]}] "
             "(certified, exact per piece)"]
    for f in j["functions"]:
        name = jsr_range_curve(res.cert, f["pieces"][0])[1]
        lines.append(f"  [{_short(f['lower_end'])}, {_short(f['upper_end'])}]: JSR = {_rho(f['product'])} = {name} "
                     f"exactly, the root of {f['curve']} = 0 in the boxes (values in [{f['lower']}, {f['upper']}])")
    for n in j["notes"]:
        lines.append(f"  exact search: {n}")
    lines.append(f"  certificate: {j['certificate']} (+ .md)")
    return "\n".join(lines) + "\n"


def _short(q: str) -> str:
    return q if len(q) <= 12 else f"≈{float(Fraction(q)):.9g}"


def jsr_range_markdown(cert: dict, lines: list[str]) -> str:
    """The .md of a checked range certificate: the matrices (from the checked coefficient lists), the exact
    function per group of pieces (from the checked items), and the checker's lines."""
    cl, t = cert["claim"], cert["param"]
    out = ["# Joint spectral radius as a function of the parameter", ""]
    for k, m in enumerate(cert["matrices"]):
        out.append(f"A_{k}({t}) = [" + "; ".join(", ".join(_entry_text(e, t) for e in r) for r in m) + "]  ")
    out += ["", f"On each piece the joint spectral radius is exactly the root shown (checked: a curve polytope for "
                f"A_i/{cl['scale']}):", ""]
    for g in jsr_range_groups(cert):
        p, q = cl["pieces"][g[0]], cl["pieces"][g[-1]]
        curve, name = jsr_range_curve(cert, g[0])
        out.append(f"- {_short(p['lower_end'])} ≤ {t} ≤ {_short(q['upper_end'])}: **JSR = {_rho(p['product'])} = "
                   f"{name}** exactly, the root of {curve} = 0 in the certificate's boxes (values in "
                   f"[{min((cl['pieces'][k]['lower'] for k in g), key=float)}, "
                   f"{max((cl['pieces'][k]['upper'] for k in g), key=float)}]; {len(g)} curve polytope"
                   f"{'s' if len(g) > 1 else ''})")
    out += ["", f"Theorem: {cl['theorem']}.", "", "Verified by `prover check`:", ""]
    out += [f"- {line}" for line in lines]
    return "\n".join(out) + "\n"
