"""Rendering a ``prover-region-certificate`` (checked first): Markdown, terminal text, JSON.

Everything shown comes from the checked certificate: the window, the areas, the box counts and
the refuted sets as equations ``f = 0`` bounding ``{f <= 0}``.
"""

from __future__ import annotations

from collections import Counter
from fractions import Fraction

from prover.check.accepted import accepted

__all__ = ["region_markdown", "region_text", "region_json", "set_equation"]


def _monomial(i: int, j: int, names) -> str:
    parts = [n if e == 1 else f"{n}^{e}" for n, e in zip(names, (i, j)) if e]
    return "*".join(parts)


def set_equation(terms, names) -> str:
    """The polynomial ``[[i, j, c], ...]`` as grammar text (``-a^2 + a*b + a``)."""
    out = ""
    for k, (i, j, c) in enumerate(terms):
        c = Fraction(c)
        mono = _monomial(i, j, names)
        mag = abs(c)
        body = (str(mag) if not mono else mono if mag == 1 else f"{mag}*{mono}")
        out += ("-" if c < 0 else "") + body if k == 0 else (" - " if c < 0 else " + ") + body
    return out or "0"


def _summary(cert):
    cl = cert["claim"]
    (p, a0, a1), (q, b0, b1) = cl["window"]
    names = (p, q)
    sets = [(s["word"], s["test"], set_equation(s["polynomial"], names)) for s in cert["refuted_sets"]]
    used = Counter(c for _, c in cert["boxes"]["refuted"])
    return cl, names, (a0, a1, b0, b1), sets, used


def region_markdown(cert) -> str:
    """The Markdown of a region certificate: an :class:`~prover.check.accepted.Accepted` one as it
    is, a dict after the checker accepted it."""
    cert = accepted(cert).cert
    cl, (p, q), (a0, a1, b0, b1), sets, used = _summary(cert)
    ar, boxes = cl["areas"], cert["boxes"]
    l = cl["smoothness"]
    lines = [f"# C^{l} of {cert['scheme']['name']} on a window of ({p}, {q})", "",
             "Checked by `prover check` (prover-region-certificate v1).", "",
             "| | |", "|---|---|",
             f"| window | {a0} ≤ {p} ≤ {a1}, {b0} ≤ {q} ≤ {b1} (area {ar['window']}) |",
             f"| proved (C^{l}: L-step norms or an invariant polytope, < 1 on boxes) | {len(boxes['proved'])} boxes, area {ar['proved']} "
             f"({float(Fraction(ar['proved_fraction'])):.2%}) |",
             f"| refuted (ρ(P) ≥ 1 for a product) | {len(boxes['refuted'])} boxes, area {ar['refuted']} "
             f"({float(Fraction(ar['refuted_fraction'])):.2%}) |",
             f"| undecided | {len(boxes['undecided'])} boxes, area {ar['undecided']} "
             f"({float(Fraction(ar['undecided_fraction'])):.2%}) |", "",
             f"Refuted sets (ρ(P) ≥ 1 where f ≤ 0, so the JSR of the matrices of ΔD^{l} S is ≥ 1):", "",
             "| product | test | f ≤ 0 with f = | boxes |", "|---|---|---|---|"]
    for k, (w, t, eq) in enumerate(sets):
        lines.append(f"| {w} | {t} | `{eq}` | {used[k]} |")
    return "\n".join(lines) + "\n"


def region_text(res) -> str:
    cert = res.cert
    cl, (p, q), (a0, a1, b0, b1), sets, used = _summary(cert)
    ar, boxes = cl["areas"], cert["boxes"]
    pct = {k: float(Fraction(ar[k + "_fraction"])) for k in ("proved", "refuted", "undecided")}
    out = [f"{cert['scheme']['name']}: C^{cl['smoothness']} on the window {a0} <= {p} <= {a1}, {b0} <= {q} <= {b1} "
           f"(the sum rules hold on the whole plane)",
           f"  proved:    {pct['proved']:.2%} of the window ({len(boxes['proved'])} boxes: L-step norms < 1, "
           f"{sum(1 for _, e in boxes['proved'] if isinstance(e, dict))} of them by an invariant polytope)",
           f"  refuted:   {pct['refuted']:.2%} ({len(boxes['refuted'])} boxes inside {len(sets)} exact sets rho(P) >= 1)",
           f"  undecided: {pct['undecided']:.2%} ({len(boxes['undecided'])} boxes)"
           + (f"; stopped by the {res.stopped}" if res.stopped else "")]
    for w, t, eq in sets:
        text = eq if len(eq) <= 100 else eq[:97] + "..."
        out.append(f"  refuted where {text} <= 0  (product {w}: {t})")
    out.append(f"  certificate: {res.path}  ({res.seconds:.1f} s)")
    return "\n".join(out)


def region_json(res) -> dict:
    cert = res.cert
    cl, names, window, sets, used = _summary(cert)
    return {"scheme": cert["scheme"]["name"], "smoothness": cl["smoothness"], "params": list(names),
            "window": cl["window"], "areas": cl["areas"],
            "boxes": {k: len(v) for k, v in cert["boxes"].items()},
            "refuted_sets": [{"word": w, "test": t, "polynomial": eq, "refuted_where": f"{eq} <= 0"} for w, t, eq in sets],
            "certificate": res.path, "stopped": res.stopped}
