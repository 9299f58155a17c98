"""The ``prover report`` of a two-parameter scheme as Markdown, from checked certificates only.

A section per smoothness l, built from the certificates the workflow had ``prover check``
accept (:mod:`prover.workflows.plane_report`): for a region (sum rules on the whole plane) the
window, the exact areas, the refuted sets ``{f <= 0}`` with their products and tests, and the
region picture; for a curve the statement "C^l only on the curve f = 0, and there exactly for …"
(the curve from the variety certificate, the values from the one-parameter certificate's
claim); for a point the decision there; for nowhere the reason.  No free-text field is shown.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from prover.exact.algebraic import algebraic_text
from prover.input.grammar import parse_expression
from prover.render.numbers import algebraic
from prover.render.region import set_equation

__all__ = ["PlaneSection", "plane_report_markdown", "plane_report_text", "plane_report_stem", "claim_interval_text"]


@dataclass(frozen=True)
class PlaneSection:
    """One smoothness: ``kind`` is ``region``, ``curve``, ``point`` or ``nowhere``; ``certs`` the
    checked certificates (region; or variety then the one-parameter decision), ``files`` their names."""

    smoothness: int
    kind: str
    certs: list
    files: list
    picture: str | None = None


def _num(e) -> str:
    return algebraic_text(algebraic(e))


def claim_interval_text(piece: dict, param: str) -> str:
    """A claim piece ``{"lower", "upper"[, "lower_closed", "upper_closed"]}`` as ``0 < b < 1/2``,
    ``b <= 0``, ``b >= 1/2`` (open unless the piece says closed)."""
    lo, hi = piece.get("lower"), piece.get("upper")
    left = "<=" if piece.get("lower_closed") else "<"
    right = "<=" if piece.get("upper_closed") else "<"
    if lo is not None and hi is not None and piece.get("lower_closed") and piece.get("upper_closed") \
            and _num(lo) == _num(hi):
        return f"{param} = {_num(lo)}"
    if lo is None and hi is None:
        return f"every {param}"
    if lo is None:
        return f"{param} {right} {_num(hi)}"
    if hi is None:
        return f"{param} {'>=' if piece.get('lower_closed') else '>'} {_num(lo)}"
    return f"{_num(lo)} {left} {param} {right} {_num(hi)}"


def _pieces(pieces, points, param) -> str:
    parts = [claim_interval_text(p, param) for p in pieces] + [f"{param} = {_num(v)}" for v in points or []]
    return " ∪ ".join(parts) if parts else "nowhere"


def _frac(text) -> str:
    return f"{float(Fraction(text)):.2%}"


def _region(sec: PlaneSection) -> list[str]:
    cert, l = sec.certs[0], sec.smoothness
    cl = cert["claim"]
    (p, a0, a1), (q, b0, b1) = cl["window"]
    ar, boxes = cl["areas"], cert["boxes"]
    out = [f"## C^{l}: a region of the ({p}, {q}) plane", "",
           f"The sum rules of C^{l} hold for every ({p}, {q}).  On the window {a0} ≤ {p} ≤ {a1}, "
           f"{b0} ≤ {q} ≤ {b1} (area {ar['window']}), refined until the undecided area was at most "
           f"{cl['area_gap']} of it:", "",
           "| | boxes | area | fraction |", "|---|---|---|---|",
           f"| proved C^{l} | {len(boxes['proved'])} | {ar['proved']} | {_frac(ar['proved_fraction'])} |",
           f"| refuted | {len(boxes['refuted'])} | {ar['refuted']} | {_frac(ar['refuted_fraction'])} |",
           f"| undecided | {len(boxes['undecided'])} | {ar['undecided']} | {_frac(ar['undecided_fraction'])} |", ""]
    if cert["refuted_sets"]:
        out += [f"Refuted where f ≤ 0 (then ρ(P) ≥ 1 for the product P of the matrices of ΔD^{l} S, so the "
                "joint spectral radius is ≥ 1):", "", "| product | test | f |", "|---|---|---|"]
        out += [f"| {s['word']} | {s['test']} | `{set_equation(s['polynomial'], (p, q))}` |"
                for s in cert["refuted_sets"]]
        out.append("")
    if sec.picture:
        out += [f"![C^{l} region]({sec.picture})", ""]
    out += [f"Certificate: [{sec.files[0]}]({sec.files[0]}).", ""]
    return out


def _on_curve(sec: PlaneSection) -> list[str]:
    var, one = sec.certs
    l, c = sec.smoothness, var["claim"]
    x, expr, f = c["curve"]["solved_for"], c["curve"]["substitution"], c["curve"]["polynomial"]
    (param,) = one["scheme"]["params"]
    cl = one["claim"]
    proved = _pieces(cl["region"], cl.get("points"), param)
    refuted = _pieces(cl["refuted"], None, param)
    undecided = _pieces(cl["undecided"], None, param)
    shape = "line" if parse_expression(f, tuple(var["scheme"]["params"])).degree() == 1 else "curve"
    there = (f"there exactly for {proved}" if not cl["undecided"] else
             f"there proved for {proved}, undecided for {undecided}")
    return [f"## C^{l}: only on the {shape} {f} = 0", "",
            f"**C^{l} only on the {shape} {f} = 0, and {there}.**", "",
            f"The sum rules of C^{l} hold exactly on {f} = 0, so C^{l} is refuted off it.  On it, "
            f"{x} = {expr}:", "",
            f"- proved: {proved}", f"- refuted: {refuted}", f"- undecided: {undecided}", "",
            f"Certificates: [{sec.files[0]}]({sec.files[0]}) (the curve), [{sec.files[1]}]({sec.files[1]}) "
            "(on it).", ""]


def _at_point(sec: PlaneSection) -> list[str]:
    var, one = sec.certs
    l = sec.smoothness
    (p, q), (x, y) = var["scheme"]["params"], var["claim"]["point"]["at"]
    cl = one["claim"]
    verdict = "proved" if cl["region"] else ("undecided" if cl["undecided"] else "refuted")
    return [f"## C^{l}: only at the point {p} = {x}, {q} = {y}", "",
            f"**C^{l} only at {p} = {x}, {q} = {y}, and there {verdict}.**", "",
            f"The sum rules of C^{l} hold only at this point, so C^{l} is refuted everywhere else.", "",
            f"Certificates: [{sec.files[0]}]({sec.files[0]}) (the point), [{sec.files[1]}]({sec.files[1]}) "
            "(at it).", ""]


def _nowhere(sec: PlaneSection) -> list[str]:
    l = sec.smoothness
    return [f"## C^{l}: nowhere", "",
            f"**C^{l} nowhere in the plane**: the sum rules of C^{l} have no common zero.", "",
            f"Certificate: [{sec.files[0]}]({sec.files[0]}).", ""]


def plane_report_stem(cert: dict) -> str:
    """``NAME-report`` from a checked certificate's scheme section."""
    s = cert["scheme"]
    src = s.get("source", "")
    name = src.removeprefix("catalog:") if isinstance(src, str) and src.startswith("catalog:") else s["name"]
    return f"{name}-report"


def plane_report_markdown(sections: list[PlaneSection]) -> str:
    """The report: a header from the first certificate's scheme, then a section per smoothness."""
    s = sections[0].certs[0]["scheme"]
    p, q = s["params"]
    out = [f"# {s['name']}: smoothness in the ({p}, {q}) plane", "",
           f"Scheme `{s['name']}` ({s['source']}), two free parameters {p}, {q}.  Every statement below is "
           "read from a certificate in this directory that `prover check` accepted; the pictures draw the "
           "exact boxes at their float corners and the curves as float samples of exact equations.", "",
           "| smoothness | answer |", "|---|---|"]
    for sec in sections:
        out.append(f"| C^{sec.smoothness} | {_summary(sec)} |")
    out.append("")
    for sec in sections:
        out += {"region": _region, "curve": _on_curve, "point": _at_point, "nowhere": _nowhere}[sec.kind](sec)
    return "\n".join(out).rstrip("\n") + "\n"


def _summary(sec: PlaneSection) -> str:
    if sec.kind == "region":
        ar = sec.certs[0]["claim"]["areas"]
        return (f"a region: proved {_frac(ar['proved_fraction'])}, refuted {_frac(ar['refuted_fraction'])}, "
                f"undecided {_frac(ar['undecided_fraction'])} of the window")
    if sec.kind == "curve":
        return _on_curve(sec)[2].strip("*")
    if sec.kind == "point":
        return _at_point(sec)[2].strip("*")
    return "nowhere (the sum rules have no common zero)"


def plane_report_text(res) -> str:
    """The terminal lines of a two-parameter ``prover report`` (``res``: a PlaneReportResult)."""
    lines = [f"{res.spec.name}: report on the ({', '.join(res.spec.params)}) plane, C^0..C^{len(res.kinds) - 1}: "
             + ", ".join(f"C^{l} {k}" for l, k in enumerate(res.kinds)),
             f"  report: {res.report} (+ .tex)"]
    lines += [f"  picture: {p}" for p in res.plots]
    lines.append(f"  certificates: {len(res.certificates)} (all accepted by prover check)")
    return "\n".join(lines) + "\n"
