"""Text, JSON and Markdown of a ``prover-jsr-certificate`` — from checked data only (the certificate
after :func:`prover.check.check_certificate` and the lines it returned)."""

from __future__ import annotations

from flint import fmpq, fmpz_poly

from prover.exact.algebraic import RealAlgebraic, algebraic_text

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
