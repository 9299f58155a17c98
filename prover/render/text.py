"""Terminal text and ``--json`` objects of the DGL commands (certify, sweep, bracket,
integrate, refine, check, reproduce).

Presentation only: every function here formats results that the workflows
(:mod:`prover.workflows`) computed; nothing is decided here.  Parameter
regions print in closed form (:func:`prover.exact.algebraic.algebraic_text`),
numerical tables say that they are numerical.
"""

from __future__ import annotations

from fractions import Fraction

import json
import math
import re
from decimal import Decimal, localcontext

import numpy as np

from flint import fmpq_poly

from prover.algebra.scheme import Scheme, poly_str
from prover.certificates.common import rules_json
from prover.certificates.dgl import endpoint_json, piece_json, refuted_json, region_json
from prover.exact.algebraic import algebraic_text
from prover.exact.lineset import LineSet, Piece
from prover.methods import registry
from prover.methods.explore.numeric import NOTE, product_length
from prover.render.numbers import bound_decimal
from prover.render.provenance import provenance_line
from prover.render.regularity import (breakpoint_text, exact_form, function_form, function_groups, log_closed_form,
                                     missing_pieces, point_reason)
from prover.render.show import rules_text, symbol_text

__all__ = ["short_rationals", "not_c0_text", "interval_text", "region_text", "piece_text", "pieces_text", "proved_text", "refuted_pieces",
           "certify_text", "certify_json", "rows_markdown", "rows_json", "numeric_markdown", "numeric_json",
           "grid_values", "integrate_text", "integrate_json", "integrate_toml", "refine_text", "refine_json",
           "json_text", "report_text"]


def json_text(obj, indent: int | None = 1, sort_keys: bool = True) -> str:
    """One JSON object on stdout (UTF-8 kept; the terminal layer degrades it if needed)."""
    return json.dumps(obj, indent=indent, sort_keys=sort_keys, ensure_ascii=False) + "\n"


# -- regions -----------------------------------------------------------------

def interval_text(iv, param: str) -> str:
    lo = "-inf" if iv.lower is None else algebraic_text(iv.lower)
    hi = "inf" if iv.upper is None else algebraic_text(iv.upper)
    return f"{lo} < {param} < {hi}"


def region_text(region, param: str | None) -> str:
    """``-3/8 < w < (-1 + √17)/8 ∪ …``, ``empty``; ``holds``/``not proved`` without a parameter."""
    if param is None:
        return "holds" if region else "not proved"
    if not region:
        return "empty"
    return " ∪ ".join(interval_text(iv, param) for iv in region)


def proved_text(region, points, param: str | None) -> str:
    """A region and isolated proved values: ``w = 1/16``, ``0 < w < 1/4 and w = 1/16``, ``empty``."""
    if not points or param is None:
        return region_text(region, param) if param is not None or not points else "holds"
    at = ", ".join(f"{param} = {algebraic_text(v)}" for v in points)
    return at if not region else f"{region_text(region, param)} and {at}"


def piece_text(piece: Piece, param: str | None) -> str:
    if param is None:
        return "the scheme"
    if piece.lower is None and piece.upper is None:
        return f"every {param}"
    if piece.lower is not None and piece.upper is not None and piece.lower == piece.upper:
        return f"{param} = {algebraic_text(piece.lower)}"
    lo = "(-inf" if piece.lower is None else ("[" if piece.lower_closed else "(") + algebraic_text(piece.lower)
    hi = "inf)" if piece.upper is None else algebraic_text(piece.upper) + ("]" if piece.upper_closed else ")")
    return f"{param} in {lo}, {hi}"


def pieces_text(pieces, param: str | None) -> str:
    return " ∪ ".join(piece_text(p, param) for p in pieces)


def refuted_pieces(analysis) -> list[Piece]:
    """The refuted pieces of an analysis merged into one set (whatever condition fails)."""
    merged = LineSet.empty()
    for r in analysis.refuted:
        merged = merged.union(LineSet.from_piece(r.piece))
    return merged.pieces()


# -- check -------------------------------------------------------------------

_LONG_RATIONAL = re.compile(r"(?<![\w/.])(-?\d+)/(\d+)(?![\w/.])")
LONG_DIGITS = 24  # a rational with more digits (numerator and denominator) is shown by a decimal


def short_rationals(line: str) -> str:
    """A checker line for the terminal: every rational of more than LONG_DIGITS digits written as
    ``≈`` and 10 significant digits (``8314779838…/4863574…`` -> ``≈0.1709602754``); the exact
    values stay in the certificate's JSON, and short rationals (``2139/11146``) stay exact."""
    def short(m: re.Match) -> str:
        p, q = m.group(1), m.group(2)
        if len(p.lstrip("-")) + len(q) <= LONG_DIGITS or int(q) == 0:
            return m.group(0)
        with localcontext() as ctx:
            ctx.prec = 10
            return "≈" + format(Decimal(int(p)) / Decimal(int(q)), "g")
    return _LONG_RATIONAL.sub(short, line)


# -- certify -----------------------------------------------------------------

def _steps_text(a) -> str:
    return f"L <= {max(a.steps_used)}" if a.max_steps else f"L = {a.steps_used[0]}"


def _proved_lines(a, p) -> list[str]:
    """The proved region of an analysis in closed form, its decimals, and its isolated values."""
    lines = [f"  proved: {region_text(a.region, p)}"]
    for iv in a.region:
        lo = "-inf" if iv.lower is None else iv.lower.decimal(17)
        hi = "inf" if iv.upper is None else iv.upper.decimal(17)
        lines.append(f"          ≈ ({lo}, {hi})")
    lines += [f"  proved at the isolated value {p} = {algebraic_text(v)}" for v in a.points]
    return lines


def _consistency_hint(scheme: Scheme, a) -> list[str]:
    """When consistency is refuted: the rule sums, each of which must be 1 (DGL88 (2.21)); a sum
    such as 17/16 is most likely a typo in one coefficient."""
    if not any(r.condition == "consistency" for r in a.refuted):
        return []
    sums = [poly_str(sum(rule, fmpq_poly()), scheme.param) for rule in scheme.rules()]
    return [f"  hint: the rules sum to {' and '.join(sums) if len(sums) == 2 else ', '.join(sums)} "
            "(each must be 1, DGL88 (2.21)): likely a typo in a coefficient"]


def verdict_text(a) -> str:
    """The answer for a scheme without parameter: ``proved``, ``refuted (consistency fails,
    DGL88 …)`` or ``undecided``."""
    if a.region or a.points:
        return "proved"
    if a.refuted:
        r = a.refuted[0]
        return f"refuted ({r.condition} fails, {registry.entry(r.condition).theorem})"
    return "undecided"


def certify_text(spec, analysis, path: str, stopped: str | None = None) -> str:
    """The ``prover certify`` report: proved, refuted (each piece with its failing condition),
    undecided, the contribution of every (t, L), and the certificate's path.  ``stopped``: why
    the run ended early (``--time-limit``); the rest is then undecided."""
    a = analysis
    p = spec.scheme.param
    lines = [f"{spec.scheme.name}: C^{a.smoothness} by the L-step norm criterion (DGL88 Theorem 3.4), {_steps_text(a)}"]
    if a.param_range is not None:
        lines.append(f"  within {a.param_range[0]} < {p} < {a.param_range[1]}")
    if stopped:
        lines.append(f"  stopped early: {stopped}")
    if p is None:
        lines.append(f"  verdict: {verdict_text(a)}")
    else:
        lines += _proved_lines(a, p)
        merged = refuted_pieces(a)
        lines.append(f"  refuted: {pieces_text(merged, p) if a.refuted else 'nowhere'}")
        for r in a.refuted:
            lines.append(f"    {piece_text(r.piece, p)}: {r.condition} fails ({registry.entry(r.condition).theorem})")
        lines.append(f"  undecided: {pieces_text(a.undecided, p) if a.undecided else 'nowhere'}")
    lines += _consistency_hint(spec.scheme, a)
    lines.append("  contributions:")
    for c in a.contributions:
        lines.append(f"    t = {c.t}, L = {c.steps}: {region_text(c.region, p)}")
    for iv in a.isolated:
        spectral = ("" if iv.spectral_inside is None else
                    ", spectral radius < 1" if iv.spectral_inside else ", spectral radius >= 1")
        lines.append(f"    {p} = {algebraic_text(iv.value)}, t = {iv.t}, L = {iv.steps}: norm {iv.norm}{spectral}"
                     f" -> {'proved' if iv.proved else 'not proved'}")
    if not a.contributions and not a.isolated:
        lines.append("    none")
    reason = a.reason_if_empty()
    if reason:
        lines.append(f"  nothing proved: {reason}")
    for v in a.unsupported:
        lines.append(f"  note: the conditions also hold at the irrational value {p} = {algebraic_text(v)}, "
                     "which is not analysed yet")
    lines.append(f"  certificate: {path} (+ .md, .tex)")
    return "\n".join(lines) + "\n"


def certify_json(spec, cert: dict, path: str, stopped: str | None = None) -> dict:
    """The ``prover certify --json`` object (README: region, proved, points, refuted, undecided,
    contributions, notes, certificate; ``stopped`` when ``--time-limit`` ended the run)."""
    claim = cert["claim"]
    return {
        "scheme": cert["scheme"]["name"],
        "arity": cert["scheme"]["arity"],
        "param": spec.scheme.param,
        "smoothness": claim["smoothness"],
        "region": claim["region"],
        "proved": claim["proved"],
        "points": claim["points"],
        "refuted": claim["refuted"],
        "undecided": claim["undecided"],
        "contributions": [{"t": e["t"], "steps": e["steps"], "region": e["region"]}
                          for e in cert["evidence"] if e["kind"] == "contractivity"],
        "notes": cert["notes"],
        "certificate": path,
        "stopped": stopped,
    }


# -- decide ------------------------------------------------------------------

def decide_json(res) -> dict:
    """The ``prover decide --json`` object: certify's fields, plus the polytopes, the product
    length and the longest undecided piece (a float: the stopping rule, not a claim)."""
    out = certify_json(res.spec, res.cert, res.path, res.stopped)
    ev = res.cert["evidence"]
    out.update({
        "max_length": res.cert["claim"].get("max_length"),
        "polytopes": [{"interval": e["interval"], "vertices": len(e["vertices"])}
                      for e in ev if e["kind"] == "polytope"],
        "curve_polytopes": [{"intervals": e["intervals"], "products": [st["word"] for st in e["starts"]],
                             "vertices": len(e["vertices"]), "boxes": len(e["boxes"])}
                            for e in ev if e["kind"] == "curve-polytope"],
        "products": sum(1 for e in ev if e["kind"] == "spectral-product"),
        "longest_undecided": _longest(res.analysis.undecided),
    })
    return out


def _longest(pieces) -> float | None:
    lengths = [float(p.upper) - float(p.lower) if p.lower is not None and p.upper is not None else float("inf")
               for p in pieces]
    return max(lengths) if lengths else None


def decide_text(res) -> str:
    """The ``prover decide`` report: the two-sided answer, then what proved and refuted it."""
    a, p = res.analysis, res.spec.scheme.param
    ev = res.cert["evidence"]
    polys = [e for e in ev if e["kind"] == "polytope"]
    words = [e["word"] for e in ev if e["kind"] == "spectral-product"]
    curves = [e for e in ev if e["kind"] == "curve-polytope"]
    lines = [f"{res.spec.scheme.name}: C^{a.smoothness} decided by L-step norms (L = 1..{max(a.steps_used)}), "
             f"{len(words)} products (length <= {res.cert['claim'].get('max_length')}) and {len(polys)} invariant "
             "polytopes" + (f" and {len(curves)} on the curve of the eigenvalue (JSR = mu(w) exactly)" if curves else "")]
    if a.param_range is not None:
        lines.append(f"  within {a.param_range[0]} < {p} < {a.param_range[1]}")
    if res.stopped:
        lines.append(f"  stopped early: {res.stopped}")
    if p is None:
        lines.append(f"  verdict: {verdict_text(a)}")
    else:
        lines += _proved_lines(a, p)
        lines.append(f"  refuted: {pieces_text(refuted_pieces(a), p) if a.refuted else 'nowhere'}")
        for r in a.refuted:
            lines.append(f"    {piece_text(r.piece, p)}: {r.condition} fails ({registry.entry(r.condition).theorem})")
        lines.append(f"  undecided: {pieces_text(a.undecided, p) if a.undecided else 'nowhere'}")
    lines += _consistency_hint(res.spec.scheme, a)
    longest = _longest(a.undecided)
    if longest is not None:
        lines.append(f"    longest undecided piece ≈ {longest:.3g}")
    lines.append(f"  certificate: {res.path} (+ .md, .tex)")
    return "\n".join(lines) + "\n"


# -- regularity --------------------------------------------------------------

def regularity_json(res) -> dict:
    """``prover regularity --json``: decimals rounded outward (strings); ``exact`` the closed form of
    the exact regularity at a value (``log_2(64/9)``) when the ends meet, else null; ``band`` per piece."""
    d = res.cert["claim"]["pieces"]
    return {"scheme": res.spec.scheme.name, "smoothness": res.smoothness,
            "lower": d[0]["lower"] if res.band is None else min(d, key=lambda p: Fraction(p["lower"]))["lower"],
            "upper": (d[0]["upper"] if res.band is None else
                      (None if res.upper is None else max(d, key=lambda p: Fraction(p["upper"]))["upper"])),
            "exact": (exact_form(res.cert) or (None, None))[1] if res.band is None else None,
            "interpolatory": res.cert["claim"]["interpolatory"],
            "band": None if res.band is None else d,
            "missing": [[str(a), str(b)] for a, b in missing_pieces(res.cert)],
            "functions": [{"lower_end": d[g[0]]["lower_end"], "upper_end": d[g[-1]]["upper_end"],
                           "smoothness": d[g[0]]["smoothness"], "product": d[g[0]]["function"]["product"],
                           "formula": function_form(res.cert, g[0])[1], "pieces": g}
                          for g in function_groups(res.cert)] if res.band is not None else [],
            "breakpoints": [{"at": bp["at"], "why": bp["why"], "left": bp["left"], "right": bp["right"]}
                            for bp in res.cert["claim"].get("breakpoints") or []],
            "exact_notes": getattr(res, "notes", None) or [],
            "certificate": res.path, "plot": res.plot, "stopped": getattr(res, "stopped", None),
            "why_not_exact": getattr(res, "why_not_exact", None)}


def _outward(q, side: str) -> str:
    """A certified end (a Fraction) with six decimals, rounded outward (``side`` "down"/"up")."""
    q = Fraction(q)
    with localcontext() as ctx:
        ctx.prec = 60
        return bound_decimal(Decimal(q.numerator) / Decimal(q.denominator), side, places=6)


def _upper_form(cert: dict) -> str | None:
    """The closed form ``l − log_m μ`` of a parameter-free certificate's upper end (``log_2(64/9)``)."""
    prods = [e for e in cert.get("evidence") or [] if e.get("kind") == "holder-product" and e.get("mu")]
    if len(prods) != 1 or cert["claim"]["pieces"][0].get("upper") is None:
        return None
    if len(str(prods[0]["mu"])) > 12:  # a long rational bound (a rounding of rho(P)), no closed form to show
        return None
    return log_closed_form(prods[0].get("smoothness", cert["claim"]["smoothness"]), Fraction(prods[0]["mu"]),
                           cert["scheme"].get("arity", 2))[1]


def _short_end(q: str) -> str:
    """A piece end: the rational when short, else its decimal to 9 significant digits (≈)."""
    return q if len(q) <= 12 else f"≈{float(Fraction(q)):.9g}"


def regularity_text(res) -> str:
    j = regularity_json(res)
    lines = [f"{j['scheme']}: Hölder regularity (certified; ΔD^{res.smoothness}S, polytope and product bounds)"]
    if res.band is None:
        up = j["upper"] if j["upper"] is not None else "inf (no upper end: not interpolatory)"
        form = _upper_form(res.cert) if j["upper"] is not None else None
        if j["exact"]:
            lines.append(f"  regularity = {j['exact']} exactly, in [{j['lower']}, {up}] (the ends meet)")
        else:
            lines.append(f"  regularity in [{j['lower']}, {up}]" + (f" (exact upper end {form})" if form else ""))
            if j.get("why_not_exact"):
                lines.append(f"  no exact value (search): {j['why_not_exact']}")
    else:
        lines.append(f"  band over {len(j['band'])} pieces (lower end on the whole piece, upper end at its value):")
        groups = {g[0]: g for g in function_groups(res.cert)}
        for k, p in enumerate(j["band"]):
            if k in groups:
                g = [j["band"][i] for i in groups[k]]
                lines.append(f"    [{_short_end(g[0]['lower_end'])}, {_short_end(g[-1]['upper_end'])}] exactly "
                             f"{function_form(res.cert, k)[1]} (values in [{min(x['lower'] for x in g)}, "
                             f"{max(x['upper'] for x in g)}]; {len(g)} curve polytope{'s' if len(g) > 1 else ''})")
                continue
            if p.get("function"):
                continue
            if p["lower_end"] == p["upper_end"]:
                lines.append(f"    at {p['value']} ({point_reason(res.cert, p['value'])}): in [{p['lower']}, "
                             f"{p['upper'] or 'inf'}]" + (f" (exactly {exact_form(res.cert, k)[1]})"
                                                          if exact_form(res.cert, k) else ""))
                continue
            short = _short_end if res.cert.get("version", 3) >= 4 else str  # version 3: as it always was printed
            lines.append(f"    [{short(p['lower_end'])}, {short(p['upper_end'])}] (ΔD^{p['smoothness']}S, so "
                         f"C^{p['smoothness']}): >= {p['lower']}"
                         + (f", <= {p['upper']} at {short(p['value'])}" if p["upper"] else ""))
        if j["missing"]:
            lines.append("  not certified (no polytope closed): " + ", ".join(f"[{a}, {b}]" for a, b in j["missing"]))
        for bp in res.cert["claim"].get("breakpoints") or []:
            lines.append(f"  breakpoint {breakpoint_text(bp)}")
        for n in getattr(res, "notes", None) or []:
            lines.append(f"  exact search: {n}")
    if getattr(res, "stopped", None):
        lines.append(f"  stopped: {res.stopped}")
    if res.plot:
        lines.append(f"  plot: {res.plot}")
    lines.append(f"  certificate: {res.path} (+ .md, .tex)")
    return "\n".join(lines) + "\n"


# -- report ------------------------------------------------------------------

def not_c0_text(a) -> str | None:
    """For a C^0 analysis that refutes the whole range (or the scheme): ``not C^0: refuted (spectral
    fails, DGL88 Corollary 3.3, …), so there is no Hölder exponent``; else None."""
    if a is None or a.smoothness != 0 or a.region or a.points or a.undecided or not a.refuted:
        return None
    conditions = list(dict.fromkeys(r.condition for r in a.refuted))
    return ("not C^0: refuted (" + "; ".join(f"{c} fails, {registry.entry(c).theorem}" for c in conditions)
            + "), so there is no Hölder exponent")


def report_text(res) -> str:
    """The ``prover report`` summary: each C^k answer, the files, the provenance (with the git
    commit when running from a checkout: shown here only, never written into a file)."""
    p = res.spec.scheme.param
    lines = [f"{res.spec.scheme.name}: report written to {res.report} (+ .tex)"]
    for d in res.decisions:
        a = d.analysis
        if p is None:
            lines.append(f"  C^{a.smoothness}: {verdict_text(a)}")
            continue
        lines.append(f"  C^{a.smoothness}: proved {proved_text(a.region, a.points, p)}; "
                     f"refuted {pieces_text(refuted_pieces(a), p) if a.refuted else 'nowhere'}; "
                     f"undecided {pieces_text(a.undecided, p) if a.undecided else 'nowhere'}")
    for bp in getattr(res, "band_proofs", []):  # the Hölder band proves C^k beyond the decision
        where = "the scheme" if bp.a is None else f"[{bp.a}, {bp.b}]"
        lines.append(f"  C^{bp.k}: also proved on {where} by the certified Hölder band (rho_{bp.smoothness} < 1)")
    for n in res.notes:
        lines.append(f"  stopped early: {n}")
    lines.append(f"  certificates ({len(res.certificates)}, every one ACCEPTED by the checker):")
    lines += [f"    {c}" for c in res.certificates]
    lines.append(f"  plots: {', '.join(res.plots) or 'none'}")
    not_c0 = not_c0_text(res.decisions[0].analysis) if res.decisions else None
    if not_c0:
        lines.append(f"  Hölder regularity: none ({not_c0})")
    elif res.regularity is None:
        lines.append(f"  Hölder regularity: no certified band ({res.regularity_note or 'not run'}); numerical bracket only")
    else:
        r = res.regularity
        low = _outward(r.lower, "down")
        if r.band is None:
            upper = "" if r.upper is None else f", at most {_outward(r.upper, 'up')}"
            exact = exact_form(r.cert)
            upper += f" (exactly {exact[1]})" if exact else ""
            lines.append(f"  Hölder regularity (certified, ΔD^{r.smoothness}S): at least {low}{upper}")
        else:  # a lower end holds on its whole piece, an upper end only at its piece's value
            values = sum(1 for piece in r.band if piece.upper is not None)
            upper = "" if r.upper is None or not values else \
                f"; upper ends (at most {_outward(r.upper, 'up')}) hold only at the {values} piece values"
            ls = sorted({piece.smoothness for piece in r.band})
            used = f"ΔD^{ls[0]}S" if len(ls) == 1 else f"ΔD^lS, l = {', '.join(map(str, ls))} per piece"
            lines.append(f"  Hölder regularity (certified, {used}): at least {low} on each of the "
                         f"{len(r.band)} certified pieces{upper}")
            missing = getattr(res, "missing", [])
            if missing:
                lines.append("  no certified Hölder piece on " + ", ".join(f"[{a}, {b}]" for a, b in missing))
    times = ", ".join(f"{k} {v:.1f} s" for k, v in res.seconds.items())
    lines.append(f"  time: {times}")
    lines.append(f"  generated by {provenance_line()}")
    return "\n".join(lines) + "\n"


# -- sweep -------------------------------------------------------------------

def rows_json(rows) -> list[dict]:
    """``prover sweep --json``: one object per (t, L) row."""
    out = []
    for r in rows:
        a = r.analysis
        out.append({
            "t": r.t, "steps": r.steps,
            "region": region_json(a.region),
            "points": [endpoint_json(v) for v in a.points],
            "union": region_json(r.union),
            "union_points": [endpoint_json(v) for v in r.union_points],
            "union_all_t": region_json(r.union_all),
            "union_all_t_points": [endpoint_json(v) for v in r.union_all_points],
            "refuted": [refuted_json(x, a.smoothness, a.scheme.arity) for x in a.refuted],
            "undecided": [piece_json(p) for p in r.undecided],
            "certificate": r.certificate,
        })
    return out


def rows_markdown(spec, smoothness: int, rows, not_run=(), stopped: str | None = None) -> str:
    """``prover sweep``: the Markdown table of the rows, the refuted set; rows ``not_run``
    (``--time-limit``) are listed after it."""
    p = spec.scheme.param
    lines = [f"{spec.scheme.name}: C^{smoothness} by the L-step norm criterion (DGL88 Theorem 3.4), exact", "",
             "| t | L | certified | union over L' <= L (this t) | union over L' <= L (all t) | undecided | certificate |",
             "|---|---|---|---|---|---|---|"]

    def cell(text: str) -> str:
        return text.replace("|", "\\|")

    for r in rows:
        reg = proved_text(r.analysis.region, r.analysis.points, p)
        und = pieces_text(r.undecided, p) if r.undecided else "nowhere"
        lines.append(f"| {r.t} | {r.steps} | {cell(reg)} | {cell(proved_text(r.union, r.union_points, p))} | "
                     f"{cell(proved_text(r.union_all, r.union_all_points, p))} | {cell(und)} | {cell(r.certificate)} |")
    if rows:
        ref = refuted_pieces(rows[-1].analysis)
        lines += ["", f"refuted (a necessary condition fails): {pieces_text(ref, p) if ref else 'nowhere'}"]
    if stopped:
        todo = ", ".join(f"(t = {t}, L = {L})" for t, L in not_run) or "none"
        lines += ["", f"stopped early: {stopped}; not run (undecided): {todo}"]
    return "\n".join(lines) + "\n"


# -- numerical tables (not a proof) ----------------------------------------------

def _sup(n: int) -> str:
    """Superscript of an exponent, empty for 1."""
    return "" if n == 1 else str(n).translate(str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹"))


def _grid_decimals(grid) -> int:
    """Decimals that show the grid's spacing (two significant digits of the step)."""
    if len(grid) < 2:
        return 6
    step = abs(float(grid[1]) - float(grid[0]))
    return 6 if step == 0 else max(0, 1 - math.floor(math.log10(step)))


def grid_values(grid) -> list[float]:
    """The grid rounded to its decimals (``0.0`` not ``-6.93889e-18``)."""
    d = _grid_decimals(grid)
    return [round(float(x), d) + 0.0 for x in grid]


def _f6(x: float) -> str:
    """Six decimals, never ``-0.000000``."""
    t = f"{x:.6f}"
    return t[1:] if t == "-0.000000" else t


def _grid_text(x: float) -> str:
    return f"{x:.12g}" if x != 0 else "0"


def numeric_json(spec, smoothness, steps, norms, bracket, grid, notes=()) -> dict:
    out = {"numerical": True, "note": NOTE, "scheme": spec.scheme.name, "param": spec.scheme.param,
           "smoothness": smoothness, "grid": grid_values(grid),
           "norms": [{"t": t, "steps": L, "norm_root": [float(x) for x in arr[L - 1]]}
                     for t, arr in norms.items() for L in range(steps[0], steps[1] + 1)],
           "notes": list(notes)}
    if bracket is not None:
        lo_h, hi_h = bracket.holder
        out["bracket"] = {"scheme": f"ΔD^{smoothness}S", "length": bracket.length,
                          "rho_lower": [float(x) for x in bracket.lower],
                          "rho_upper": [float(x) for x in bracket.upper],
                          "holder_lower": [float(x) for x in lo_h], "holder_upper": [float(x) for x in hi_h]}
    return out


def numeric_markdown(spec, smoothness, steps, norms, bracket, grid, rows: int = 21, notes=()) -> str:
    """The float norms and the bracket on (at most ``rows`` points of) the grid: NUMERICAL, NOT A PROOF."""
    p = spec.scheme.param or "-"
    idx = np.unique(np.linspace(0, len(grid) - 1, min(rows, len(grid))).round().astype(int))
    values = grid_values(grid)
    ts = list(norms)
    d = f"D{_sup(smoothness)}" if smoothness else ""
    head = [p] + [f"min_L ‖(Δ{_sup(t)}{d}S)^L‖^(1/L), L={steps[0]}..{steps[1]}" for t in ts]
    if bracket is not None:
        head += [f"ρ(Δ{d}S) in", "Hölder exponent in"]
    lines = [f"{spec.scheme.name}, C^{smoothness}: NUMERICAL, NOT A PROOF (floating point; never enters a certificate)",
             f"grid of {len(grid)} points, shown {len(idx)}; norms up to L = {steps[1]}"
             + (f"; ρ lower bound from products up to length {product_length(bracket.arity, bracket.length)}"
                if bracket is not None else ""), "",
             "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for i in idx:
        cells = [_grid_text(values[i]) if spec.scheme.param else "-"]
        for t in ts:
            cells.append(_f6(norms[t][steps[0] - 1:, i].min()))
        if bracket is not None:
            lo_h, hi_h = bracket.holder
            cells.append(f"[{_f6(bracket.lower[i])}, {_f6(bracket.upper[i])}]")
            cells.append(f"[{_f6(lo_h[i])}, {_f6(hi_h[i])}]")
        lines.append("| " + " | ".join(cells) + " |")
    lines += [f"note: {n}" for n in notes]
    return "\n".join(lines) + "\n"


# -- integrate ---------------------------------------------------------------

def integrate_text(original: Scheme, integrated: Scheme) -> str:
    p, m = original.param, original.arity
    sym, dsym = ("(1+z) α(z) / (2z), normalised (b_0 != 0)", "2z β(z)/(1+z)") if m == 2 else (
        f"σ_{m}(z) α(z) / ({m} z^{m - 1}), normalised (r_{m - 1}[0] != 0)", f"{m} z^{m - 1} β(z)/σ_{m}(z)")
    lines = [f"{integrated.name}: the integrated scheme ∫S of {original.name} (DGL88 Remark 4.5, (4.25))",
             f"  symbol {sym}"]
    lines += ["  " + line for line in rules_text(integrated)]
    lines.append(f"  symbol = {symbol_text(integrated.symbol, p)}")
    lines.append(f"  D(∫S) = S: the divided-difference scheme {dsym} of ∫S is {original.name} again "
                 "(checked exactly)")
    return "\n".join(lines) + "\n"


def integrate_json(integrated: Scheme) -> dict:
    """``{"name", "params", "even", "odd"}`` (m-ary: ``"arity", "rules"``): the table of a scheme
    file (see :func:`integrate_toml`)."""
    p = integrated.param
    return dict({"name": integrated.name, "params": [p] if p else []}, **rules_json(integrated))


def _toml_string(s: str) -> str:
    return json.dumps(s, ensure_ascii=False)  # a JSON string is a TOML basic string


def integrate_toml(integrated: Scheme, source: str) -> str:
    """The integrated scheme as a TOML scheme file that ``prover certify`` reads back."""
    t = integrate_json(integrated)
    lines = [f"# {integrated.name}: the integrated scheme of {source} (DGL88 Remark 4.5, (4.25))",
             f"name = {_toml_string(t['name'])}",
             f"params = [{', '.join(_toml_string(x) for x in t['params'])}]"]
    if "rules" in t:
        lines += [f"arity = {t['arity']}", "rules = ["]
        lines += [f"  [{', '.join(_toml_string(x) for x in r)}],   # r_{e}: f_{t['arity']}i+{e} = Σ_j r_{e}[j] f_i+j"
                  for e, r in enumerate(t["rules"])]
        return "\n".join(lines + ["]"]) + "\n"
    lines += [f"even = [{', '.join(_toml_string(x) for x in t['even'])}]   # a_j:  f_2i   = Σ_j a_j f_i+j",
              f"odd = [{', '.join(_toml_string(x) for x in t['odd'])}]    # b_j:  f_2i+1 = Σ_j b_j f_i+j"]
    return "\n".join(lines) + "\n"


# -- refine (floating point, a picture) --------------------------------------

def refine_text(spec, polys, limit, closed: bool, levels_limit: int, plot: str | None,
                warning: str | None = None) -> str:
    s = spec.scheme
    subs = "".join(f" {k}={v}" for k, v in spec.substitutions)
    counts = " -> ".join(str(len(p)) for p in polys)
    lines = [f"{s.name}{subs}: {'closed' if closed else 'open'} polygon of {len(polys[0])} points, "
             f"{len(polys) - 1} levels: {counts} points (floating point, not a proof)",
             f"  {'deep refinement (not a limit curve)' if warning else 'limit curve'}: {len(limit)} points "
             f"({levels_limit} levels)"]
    if warning:
        lines.append(f"  warning: {warning}")
    if plot:
        lines.append(f"  plot: {plot}")
    return "\n".join(lines) + "\n"


def refine_json(spec, polys, limit, closed: bool, plot: str | None, warning: str | None = None) -> dict:
    return {"scheme": spec.scheme.name, "substitutions": [list(x) for x in spec.substitutions],
            "closed": closed, "levels": [p.tolist() for p in polys], "limit_points": len(limit),
            "plot": plot, "note": "floating point, not a proof", "warning": warning}
