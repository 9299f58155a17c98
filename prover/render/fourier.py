"""Markdown views of the Fourier certificates (``prover fourier`` writes them beside the JSON):
one ``r`` (:func:`render_fourier_markdown`) and a parameter interval (:func:`range_markdown`).

Presentation only: everything shown is read from the certificate dict; its decimals are
re-derived (read exactly, rounded outward, plain notation) before they are shown.
"""

from __future__ import annotations

from prover.render.identity import scheme_identity, source_words
from prover.render.numbers import bound_decimal
from prover.render.provenance import package_text
from prover.render.style import MARKDOWN
from prover.render.texts import md_text


def lo(text) -> str:
    """A verified lower bound, re-derived for display (12 significant digits, rounded down)."""
    return bound_decimal(text, "down", significant=12)


def up(text) -> str:
    """A verified upper bound, re-derived for display (12 significant digits, rounded up)."""
    return bound_decimal(text, "up", significant=12)


def est(text) -> str:
    """A float estimate (labelled numerical), 6 significant digits."""
    try:
        return bound_decimal(text, "nearest", significant=6)
    except Exception:  # an estimate is free text (not verified): shown as "?" if it is no number
        return "?"


def render_fourier_markdown(cert: dict) -> str:
    s, t, cl = cert["scheme"], cert["transfer"], cert["claim"]
    d, c = cl["discrete"], cl["continuous"]
    n, r = cl["order"], cl["steps"]
    runs = cert["covering"]["runs"]
    cover = ", ".join(f"{x['cells']} cells on [{x['lower']}, {x['upper']}]" for x in runs)
    subs = ", ".join(f"{k} = {v}" for k, v in s["substitutions"])
    ident = scheme_identity(s)
    lines = [
        f"# Fourier certificate: {md_text(ident.name)}, N = {n}, r = {r}",
        "",
        f"Scheme: {md_text(source_words(ident))}{', ' + md_text(subs) if subs else ''}: "
        + (f"implicit rule (K98 (2)) `[{', '.join(s['implicit'])}]` from beta_{s['implicit_offset']}."
         if "implicit" in s else
         f"even rule `[{', '.join(s['even'])}]`, odd rule `[{', '.join(s['odd'])}]`."),
        "",
        f"* Transfer function (K98 §6, λ(0) = 2): λ(x) = {md_text(t['lambda'])}"
        + (f" (mask centred at {t['lambda_centre']})" if t.get("lambda_centre") else ""),
        f"* Root order of λ at x = ½: {t['root_order']}; difference order N = {n}",
        f"* λ\\_({n})(x) = λ(x)/(e^(j2πx)+1)^{n} is the symbol of Δ^{n}S; "
        f"\\|λ\\_({n})(x)\\|² = Σ g\\_k cos 2πkx with g = [{', '.join(t['modulus_squared_cosine'])}]",
        *([f"* Implicit scheme: λ\\_({n}) = numerator/denominator, \\|denominator\\|² = Σ h\\_k cos 2πkx with "
           f"h = [{', '.join(t['denominator_modulus_squared_cosine'])}], certified > 0 on every cell"]
          if "denominator" in t else []),
        f"* Covering of [0, 1]: {cover}; enclosures: Taylor form with Lagrange remainder, arb balls",
        "",
        "| criterion | proves C^k for k < | exact value in | bound | numerical estimate |",
        "|---|---|---|---|---|",
        f"| Theorem 7 (discrete) | {lo(d['value'])} | [{lo(d['value'])}, {up(d['value_upper'])}] | "
        f"max 2^(-r) T\\_r ≤ {up(d['max_bound'])} | {est(cert['numerical']['discrete'])} |",
        f"| (18) (continuous) | {lo(c['value'])} | [{lo(c['value'])}, {up(c['value_upper'])}] | "
        f"sup \\|Π L(2^(-s) y)\\| ≤ {up(c['sup_bound'])} | {est(cert['numerical']['continuous'])} |",
        "",
        f"Lower ends: max 2^(-r) T\\_r ≥ {lo(d['max_lower'])} (cell recursion with infima); "
        f"sup \\|Π L\\| ≥ {lo(c['sup_lower'])} at the witness u = {c['witness']}.",
        "",
        "**How to check:** `prover check` on this certificate's JSON file " + package_text(cert, MARKDOWN)
        + " re-derives λ\\_(N) from the scheme, re-evaluates every enclosure on the covering and recomputes both "
        "recursions with outward rounding.",
        "",
    ]
    return "\n".join(lines)


def range_markdown(cert: dict) -> str:
    """Markdown view of a range certificate (presentation only)."""
    cl, sch = cert["claim"], cert["scheme"]
    p = sch["params"][0]
    rule = (f"implicit rule (K98 (2)) `[{', '.join(sch['implicit'])}]` from beta_{sch['implicit_offset']}"
            if "implicit" in sch else f"even rule `[{', '.join(sch['even'])}]`, odd rule `[{', '.join(sch['odd'])}]`")
    ident = scheme_identity(sch)
    lines = [
        f"# Fourier range certificate: {md_text(ident.name)}, C^{cl['smoothness']} for {p} in "
        f"[{cl['param_range'][0]}, {cl['param_range'][1]}]",
        "",
        f"Scheme: {md_text(source_words(ident))}: {rule}.",
        "",
        f"K98 Theorem 7 with N = {cl['order']}: on every proved piece, max_x 2^(-r) T\\_r(x; {p}) ≤ max_bound "
        f"< 2^(-{cl['smoothness']} r) for every {p} in the piece (interval boxes cell × piece, "
        f"{cert['covering']['runs'][0]['cells']} cells, denominator certified > 0).",
        "",
        "| piece | proved | r | max_bound |",
        "|---|---|---|---|",
    ]
    for x in cl["pieces"]:
        lines.append(f"| [{x['lower']}, {x['upper']}] | {'yes' if x['proved'] else 'undecided'} | "
                     f"{x['steps'] or ''} | {up(x['max_bound']) if x['max_bound'] else ''} |")
    lines += ["", f"Proved: {', '.join(f'[{a}, {b}]' for a, b in cl['proved']) or 'nothing'}; "
              f"undecided: {', '.join(f'[{a}, {b}]' for a, b in cl['undecided']) or 'nowhere'}.",
              "", "**How to check:** `prover check` on this certificate's JSON file "
              + package_text(cert, MARKDOWN) + ".", ""]
    return "\n".join(lines)
