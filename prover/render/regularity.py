"""Markdown of a ``prover-regularity-certificate``, laid out only after the checker accepts it."""

from __future__ import annotations

from prover.check import check_certificate
from prover.render.texts import md_code, md_text

__all__ = ["regularity_markdown"]


def regularity_markdown(cert: dict) -> str:
    check_certificate(cert)
    cl, sch = cert["claim"], cert["scheme"]
    l = cl["smoothness"]
    src = sch["source"]
    who = f"catalog scheme {src[len('catalog:'):]}" if src.startswith("catalog:") else \
        f"file scheme {sch['name']} ({sch.get('digest', 'no digest')})"
    subs = ", ".join(f"{k} = {v}" for k, v in sch.get("substitutions") or [])
    lines = [f"# Hölder regularity of {md_text(sch['name'])}", "",
             f"Scheme: {md_text(who)}" + (f", with {md_text(subs)}" if subs else "") + ".", "",
             f"Theorem used: {md_text(cl['theorem'])}.", "",
             f"Smoothness $l = {l}$: the matrices $T_0, T_1$ of $\\Delta D^{{{l}}} S$.  "
             + ("The scheme is interpolatory (one rule keeps the old points), so the integer shifts of its basic "
                "limit function are stable and the upper end holds." if cl["interpolatory"] else
                "The scheme is not interpolatory: the stability hypothesis is not verified, no upper end is given."),
             ""]
    param = (sch.get("params") or [None])[0]
    if param is None:
        p = cl["pieces"][0]
        up = p["upper"]
        bracket = f"[{p['lower']}, {up}]" if up else f"[{p['lower']}, \\infty)"
        lines += [f"**Certified:** the Hölder regularity lies in ${bracket}$.", ""]
    else:
        lines += ["| piece | regularity ≥ (whole piece) | at | regularity ≤ (at the value) |", "|---|---|---|---|"]
        for p in cl["pieces"]:
            lines.append(f"| [{p['lower_end']}, {p['upper_end']}] | {p['lower']} | {p['value']} | "
                         f"{p['upper'] if p['upper'] else '—'} |")
        lines.append("")
    ev = cert["evidence"]
    polys = [e for e in ev if e["kind"] == "holder-polytope"]
    prods = [e for e in ev if e["kind"] == "holder-product"]
    lines += ["## Evidence", "",
              f"{len(polys)} invariant polytope(s) ($\\rho_{{{l}}} \\le \\lambda$: "
              + ", ".join(f"$\\lambda = {e['lambda']}$ with {len(e['vertices'])} vertices" for e in polys) + "); "
              f"{len(prods)} product(s) ($\\rho(P) \\ge \\mu^k$ for the matrices of $\\Delta D^{{K-1}} S$ at the "
              "value, $K$ the exact order of the sum rules there: "
              + ", ".join("$P = " + " ".join(f"T_{{{c}}}" for c in e["word"]) + f"$ of $\\Delta D^{{{e['smoothness']}}} S$, "
                          f"$\\mu = {e['mu']}$" for e in prods) + ").", "",
              "## How to check", "", md_code("prover check <this file>.json"), ""]
    return "\n".join(lines)
