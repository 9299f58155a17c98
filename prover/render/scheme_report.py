"""The report of ``prover report`` on one scheme: Markdown (GitHub) and LaTeX (pdflatex),
laid out by ``templates/report_scheme.{md,tex}.j2``.

Shown = verified: :func:`render_scheme_report` receives the certificates *after* the
workflow had every one accepted by the checker, and it checks each again before laying
it out; every exact statement of the report is read from them — the ``C^k`` answers
(closed forms from the verified minimal polynomials, the failing conditions' statements
from the registry by name, :mod:`.conclusion`), the scheme and its conditions, the
generation and reproduction degrees and the stencils (:mod:`.properties`).  The Hölder
bracket and the limit functions are floating-point pictures and are labelled as such.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np

from prover.check import check_certificate
from prover.render.conclusion import conclusion_view
from prover.render.doc import Doc
from prover.render.expr import rational_latex
from prover.render.jinja import ENV, tidy
from prover.render.numbers import Numbers, bound_decimal, decimal_of
from prover.render.properties import properties_view
from prover.render.regularity import exact_form, log_closed_form
from prover.render.provenance import checked_with
from prover.render.scheme_view import condition_status, scheme_view
from prover.render.style import LATEX, MARKDOWN

__all__ = ["LimitCurve", "ReportData", "render_scheme_report", "report_context", "REFERENCES"]

REFERENCES = [
    "N. Dyn, J. A. Gregory, D. Levin, Analysis of uniform binary subdivision schemes for curve design, "
    "Constructive Approximation 7 (1991) 127-147",
    "C. Conti, K. Hormann, Polynomial reproduction for univariate subdivision schemes of any arity, "
    "J. Approx. Theory 163 (2011)",
    "N. Guglielmi, V. Protasov, Exact computation of joint spectral characteristics of linear operators, "
    "Found. Comput. Math. 13 (2013) 37-97",
    "O. Rioul, Simple regularity criteria for subdivision schemes, SIAM J. Math. Anal. 23 (1992) 1544-1576",
]

_PROVERS = "prover-certificate", "prover-properties-certificate", "prover-regularity-certificate"


@dataclass
class LimitCurve:
    """The basic limit function at ``value`` (``x``, ``y``) and its derivative ``(x, y)`` or None."""

    value: Fraction | None
    x: np.ndarray
    y: np.ndarray
    derivative: tuple | None = None


@dataclass
class ReportData:
    """What the workflow hands the renderer: the checked certificates and the numerical pictures."""

    spec_name: str                       # the verified name: catalog name or "file scheme sha256:…" (render.identity)
    options: object                      # the workflow's ReportOptions (param_range, gap, ...)
    certificates: list[dict]             # every certificate of the report, each accepted by the checker
    files: list[str]                     # their file names, in the same order
    verdicts: list[int]                  # the number of steps the checker verified, per certificate
    bracket: object                      # prover.methods.explore.numeric.Bracket (numerical)
    curves: list[LimitCurve]
    regularity: object | None = None     # a RegularityResult (certified band), or None
    regularity_index: int | None = None  # the index of its certificate in ``certificates``
    regularity_note: str | None = None   # why there is no certified band
    notes: list[str] = field(default_factory=list)
    stem: str = "report"
    plots: list[str] = field(default_factory=list)
    levels: int = 10                     # refinement levels of the basic limit function curves
    band_proofs: list = field(default_factory=list)  # prover.workflows.reconcile.BandProof: C^k by the band
    missing: list = field(default_factory=list)      # [(a, b)]: parts of the window without a Hölder piece

    def dgl(self) -> list[dict]:
        """The ``C^k`` certificates, by increasing k."""
        return sorted((c for i, c in enumerate(self.certificates)
                       if c.get("format") == "prover-certificate" and i != self.regularity_index),
                      key=lambda c: c["claim"]["smoothness"])

    def properties(self) -> dict:
        return next(c for i, c in enumerate(self.certificates)
                    if c.get("format") == "prover-properties-certificate" and i != self.regularity_index)

    @property
    def param(self) -> str | None:
        params = self.certificates[0]["scheme"].get("params") or []
        return params[0] if params else None

    def regularity_certificate(self) -> dict | None:
        return None if self.regularity_index is None else self.certificates[self.regularity_index]

    def band_pieces(self) -> list[dict]:
        """The verified pieces of the regularity certificate: ``lower_end``, ``upper_end``, ``value``
        (rationals or None without a parameter), ``lower`` (on the whole piece) and ``upper`` (at the
        value, or None) as Fractions."""
        cert = self.regularity_certificate()
        if cert is None:
            return []
        out = []
        for p in cert["claim"]["pieces"]:
            piece = {k: None if p.get(k) is None else Fraction(p[k])
                     for k in ("lower_end", "upper_end", "value", "lower", "upper")}
            # the certified decimals re-derived for display (never the file's spelling, e.g. "158356e-5")
            piece.update(lower_text=bound_decimal(p["lower"], "down", places=6),
                         upper_text=None if p.get("upper") is None else bound_decimal(p["upper"], "up", places=6),
                         smoothness=p["smoothness"])
            out.append(piece)
        return out

    def c0_refuted_at(self, x: float) -> bool:
        """Whether the checked C^0 certificate refutes C^0 at the float ``x`` (presentation)."""
        dgl = self.dgl()
        return bool(dgl) and dgl[0]["claim"]["smoothness"] == 0 and _refuted_at(dgl[0], x)

    def value_label(self, v) -> str:
        return self.spec_name if v is None else f"{self.param} = {v}"


def _symbol(doc: Doc, rules: list[list]) -> str:
    """``α(z) = Σ α_n z^n`` written out as a display, highest power first (``α_{ε−mj} = r_ε[j]``
    for the m rules; binary ``α_{-2l} = a_l``, ``α_{1-2l} = b_l``); in LaTeX a long symbol is a
    ``multline*`` of four terms per line."""
    m = len(rules)
    terms = []
    for l in range(len(rules[0])):
        for n, c in ((e - m * l, rules[e][l]) for e in reversed(range(m))):
            if str(c).strip() in ("0", ""):
                continue
            coef = doc.coef(c)
            z = "" if n == 0 else "z" if n == 1 else f"z^{{{n}}}"
            if not z:
                terms.append(coef)
            elif coef == "1":
                terms.append(z)
            elif coef == "-1":
                terms.append("-" + z)
            else:
                needs = any(op in coef[1:] for op in "+-")
                terms.append(("\\left(" + coef + "\\right)" if needs else coef) + " " + z)
    st = doc.st
    if st.kind == "md" or len(terms) <= 6:
        return st.dm("\\alpha(z) = " + " + ".join(terms).replace("+ -", "- "))
    lines = [" + ".join(terms[i:i + 4]) for i in range(0, len(terms), 4)]
    body = " \\\\\n  ".join(st.fix(("\\alpha(z) = " if k == 0 else "+ ") + x).replace("+ -", "- ")
                               for k, x in enumerate(lines))
    return "\\begin{multline*}\n  " + body + "\n\\end{multline*}"


def _theorem(st, text: str) -> str:
    """The checker's theorem statement, verbatim: code in Markdown (no ``\\_``, ``&lt;`` escapes),
    text in LaTeX."""
    return st.code(text) if st.kind == "md" else st.text(text)


def _code(st, text: str) -> str:
    """Code that may break after ``/ - , =`` in LaTeX (long file names and command lines)."""
    out = st.code(text)
    if st.kind == "tex":
        out = re.sub(r"([-,=])(?!\\allowbreak)", r"\1\\allowbreak{}", out)
    return out


def _intervals(doc: Doc, region: list[dict]) -> list[dict]:
    """Proved intervals in closed form, with decimals only when an end is irrational."""
    if doc.param is None:  # the claim holds for the scheme (no interval "-inf < x < inf")
        return [{"math": doc.st.text("the scheme"), "decimals": None} for _ in region[:1]]
    out = []
    for iv in region:
        piece = {"lower": iv.get("lower"), "upper": iv.get("upper"), "lower_closed": False, "upper_closed": False}
        out.append({"math": doc.st.m(doc.nums.interval_raw(iv)), "decimals": doc.nums.piece_decimals(piece)})
    return out


def _command(data) -> str:
    o = data.options
    parts = ["prover report", o.scheme]
    parts += [f"--set {s}" for s in o.sets]
    if o.param_range is not None:
        parts.append(f"--param-range={o.param_range[0]},{o.param_range[1]}")
    parts += [f"--max-smoothness {o.max_smoothness}", f"--gap {o.gap}", f"--max-length {o.max_length}"]
    if o.time_limit is not None:
        parts.append(f"--time-limit {o.time_limit:g}")
    return " ".join(parts)


def _methods(st, cert: dict) -> str:
    """The proof methods of a ``C^k`` certificate, from its (verified) evidence."""
    ev = cert.get("evidence") or []
    cl = cert["claim"]
    L = max(cl.get("steps_used") or [cl.get("steps")])
    parts = ["L-step norms " + st.m(f"L \\le {L}")]
    words = sum(1 for e in ev if e.get("kind") == "spectral-product")
    polys = sum(1 for e in ev if e.get("kind") == "polytope")
    if cl.get("max_length"):
        parts.append(f"{words} product{'s' if words != 1 else ''} of length " + st.m(f"\\le {cl['max_length']}"))
    if polys:
        parts.append(f"{polys} invariant polytope{'s' if polys != 1 else ''}")
    return ", ".join(parts)


def _pieces(cl: dict) -> list[dict]:
    return [dict(iv) for iv in cl.get("region") or []] + [
        {"lower": p, "upper": p, "lower_closed": True, "upper_closed": True} for p in cl.get("points") or []]


def _what(st, cert: dict, regularity: bool) -> str:
    fmt = cert.get("format")
    if regularity:
        return "the certified Hölder regularity band"
    if fmt == "prover-certificate":
        cl = cert["claim"]
        return "the two-sided " + st.m(f"C^{{{cl['smoothness']}}}") + " answer (" + _methods(st, cert) + ")"
    if cert["scheme"].get("arity", 2) != 2:
        return "support, generation and reproduction degrees"
    return "support, generation and reproduction degrees, limit and tangent stencils"


def _bracket_rows(st, data, rows: int = 9) -> list[dict]:
    b = data.bracket
    lo, hi = b.holder
    idx = np.unique(np.linspace(0, len(b.grid) - 1, min(rows, len(b.grid))).round().astype(int))
    out = []
    c0 = data.dgl()[0] if data.dgl() and data.dgl()[0]["claim"]["smoothness"] == 0 else None
    for i in idx:
        v = "" if data.param is None else f"{b.grid[i]:.6g}"
        row = {"value": st.m(v) if v else st.text(data.spec_name), "low": f"{lo[i]:.3f}", "high": f"{hi[i]:.3f}"}
        if c0 is not None and data.param is not None and _refuted_at(c0, float(b.grid[i])):
            row["low"] = row["high"] = "none: not " + st.m("C^{0}") + " (refuted)"  # no exponent below 0
        out.append(row)
    return out


def _band_rows(st, data, var) -> list[dict]:
    out = []
    cert = data.regularity_certificate()
    for k, p in enumerate(data.band_pieces()):
        if p["lower_end"] is None:
            where, at = st.text(data.spec_name), ""
            # without a parameter: the upper end in closed form too (log_2(64/9) for the DD 6-point scheme)
            prod = next((e for e in cert.get("evidence") or []
                         if e.get("kind") == "holder-product" and e.get("piece") == k), {})
            mu = prod.get("mu")
            if mu and p["upper"] is not None:  # K - 1 - log_m mu, with K - 1 the product item's smoothness
                form = log_closed_form(prod.get("smoothness", cert["claim"]["smoothness"]), Fraction(mu),
                                       cert["scheme"].get("arity", 2))[0]
                exact = exact_form(cert, k)  # the checker verified that the ends meet
                out.append({"where": where, "lower": st.m(p["lower_text"]), "has_upper": True, "at": at,
                            "upper": st.m(f"{form} \\le {p['upper_text']}"),
                            "exact": st.m(exact[0]) if exact else None})
                continue
        else:
            where = st.m(f"{rational_latex(p['lower_end'])} \\le {var} \\le {rational_latex(p['upper_end'])}")
            at = st.m(f"{var} = {rational_latex(p['value'])}")
        out.append({"where": where, "lower": st.m(p["lower_text"]), "has_upper": p["upper"] is not None,
                    "upper": st.m(p["upper_text"]) if p["upper"] is not None else st.text("none"),
                    "at": at, "exact": None, "l": st.m(str(p["smoothness"])),
                    "proves": st.m(f"C^{{{p['smoothness']}}}"),
                    "ceiling": st.m(str(p["smoothness"] + 1))})
    return out


def _band_smoothness(st, data) -> str | None:
    """``ΔD^l S`` of the band, or ``ΔD^l S`` with ``l`` per piece when the pieces differ."""
    ls = sorted({p["smoothness"] for p in data.band_pieces()})
    if not ls:
        return None
    if len(ls) == 1:
        return st.m("\\Delta D^{%d} S" % ls[0] if ls[0] else "\\Delta S")
    return st.m("\\Delta D^{l} S") + st.text(f" (l = {', '.join(map(str, ls))}, per piece)")


def _band_proof_items(st, data, k, var) -> list:
    """Where the band proves ``C^k`` beyond the decision (closed pieces), typeset."""
    out = []
    for bp in data.band_proofs:
        if bp.k != k:
            continue
        where = st.text(data.spec_name) if bp.a is None else \
            st.m(f"{rational_latex(bp.a)} \\le {var} \\le {rational_latex(bp.b)}")
        l = bp.smoothness
        out.append({"where": where, "derived": st.m("\\Delta D^{%d} S" % l if l else "\\Delta S")})
    return out


# what a refuting condition proves about the matrices of ΔD^k S (the Hölder exponent needs JSR < 1)
_JSR_WORDS = {
    "consistency": "the difference scheme does not exist",
    "sum-rules": "the difference scheme does not exist",
    "spectral": "a control-point matrix of the difference scheme has spectral radius at least 1, so the joint "
                "spectral radius of its matrices is proved to be at least 1",
    "spectral-product": "a product P of the matrices of the difference scheme has spectral radius at least 1, so "
                        "their joint spectral radius is proved to be at least 1",
}


def refuted_everywhere(doc: Doc, c: dict, st) -> str | None:
    """When the checked ``C^k`` certificate refutes ``C^k`` on the whole range (or for the scheme,
    without a parameter): the words saying why, from the failing conditions (registry) — else None."""
    if not c["refuted_all"] or c["holds"] or c["points"]:
        return None
    seen, parts = [], []
    for r in c["refuted"]:
        if r["condition"] in seen:
            continue
        seen.append(r["condition"])
        parts.append(r["label"] + " (" + r["theorem"] + ")" + (": " + st.text(_JSR_WORDS[r["condition"]])
                                                             if r["condition"] in _JSR_WORDS else ""))
    return "; ".join(parts)


def _refuted_at(cert: dict, x: float) -> bool:
    """Whether the float ``x`` lies in a refuted piece of a checked certificate (presentation: a
    numerical table's row, compared by the 17-digit decimals of the exact ends)."""
    ends = [float(Fraction(e)) for e in cert["claim"].get("param_range") or []]  # the open window's ends:
    for p in cert["claim"].get("refuted") or []:                              # a grid point there joins its piece
        lo = None if p.get("lower") is None else float(decimal_of(p["lower"]))
        hi = None if p.get("upper") is None else float(decimal_of(p["upper"]))
        if (lo is None or lo < x or (lo == x and (p.get("lower_closed") or lo in ends))) and \
                (hi is None or x < hi or (hi == x and (p.get("upper_closed") or hi in ends))):
            return True
    return False


def report_context(data: ReportData, st) -> dict:
    """Everything the templates lay out, typeset for ``st``."""
    certs = data.certificates
    dgl, props = data.dgl(), data.properties()
    first = Doc(dgl[0], st)
    nums = Numbers(st, first.var, first.prange, first.nums.sym)

    def summary(pieces):  # a scheme without parameter: the claim holds or not ("for every x" says nothing)
        return nums.set_summary(pieces) if first.var else ("yes" if pieces else "no")

    rows = []
    for cert in dgl:
        doc = Doc(cert, st)
        doc.nums = nums
        c = conclusion_view(doc)
        cl = cert["claim"]
        rows.append({
            "not": refuted_everywhere(doc, c, st),
            "k": cl["smoothness"], "C": st.m(f"C^{{{cl['smoothness']}}}"),
            "proved": summary(_pieces(cl)),
            "proved_items": _intervals(doc, cl.get("region") or []), "points": c["points"],
            "refuted": summary(cl.get("refuted") or []), "refuted_items": c["refuted"],
            "undecided": summary(cl.get("undecided") or []), "undecided_items": c["undecided"],
            "sum_rules": condition_status(doc, cert["conditions"]["sum_rules"])["text"],
            "sum_rules_power": st.m(f"{doc.sigma()}^{{{cl['smoothness'] + 1}}} \\mid \\alpha(z)"),
            "methods": _methods(st, cert),
            "band_proves": _band_proof_items(st, data, cl["smoothness"], first.var or "x"),
            "file": _code(st, data.files[certs.index(cert)]),
            "link": data.files[certs.index(cert)][:-5] + ".md",
        })
    scheme = scheme_view(first)
    s = dgl[0]["scheme"]

    def unlabelled(note: str) -> str:
        """A workflow's note names the scheme as the user did; a file scheme's label is not its name."""
        label = first.identity.label
        return note.replace(label, first.identity.name) if first.identity.kind == "file" and label else note

    pv = properties_view(props, st, nums)
    not_c0 = rows[0]["not"] if rows and rows[0]["k"] == 0 else None
    refuted_k = {r["k"]: r["not"] for r in rows}
    for stencil in pv["stencils"]:  # no stencil "where the scheme is C^K" when C^K is refuted everywhere
        stencil["refuted"] = refuted_k.get(stencil.get("K"))
    consistency = condition_status(first, dgl[0]["conditions"]["consistency"])["text"]
    table = [{"file": _code(st, name), "link": name[:-5] + ".md", "what": _what(st, cert, i == data.regularity_index),
              "steps": steps} for i, (name, cert, steps) in enumerate(zip(data.files, certs, data.verdicts))]
    b = data.bracket
    derived = "\\Delta S" if b.smoothness == 0 else ("\\Delta D S" if b.smoothness == 1
                                                     else f"\\Delta D^{{{b.smoothness}}} S")
    return {
        "name": st.text(data.spec_name),
        "heading": st.text(first.identity.heading),
        "command": _code(st, _command(data)),
        "check": checked_with(dgl[0], st, "*.json"),
        "scheme": scheme,
        "var": st.m(first.var) if first.var else None,
        "range": (st.m(f"{rational_latex(data.options.param_range[0])} < {first.var} < "
                       f"{rational_latex(data.options.param_range[1])}") if data.options.param_range else None),
        "symbol": _symbol(first, [s["even"], s["odd"]] if first.arity == 2 else s["rules"]),
        "ar": first.arity_view(),
        "levels": data.levels,
        "consistency": consistency,
        "rows": rows,
        "props": pv,
        "gap": st.m(rational_latex(data.options.gap)),
        "max_length": data.options.max_length,
        "not_c0": not_c0,
        "bracket": None if not_c0 else {"K": b.smoothness, "derived": st.m(derived), "rows": _bracket_rows(st, data),
                    "steps": b.max_steps, "length": b.length,
                    "formula": st.m(f"{b.smoothness} - \\log_{{{first.arity}}} \\rho({derived})")},
        "band": _band_rows(st, data, first.var or "x"),
        "band_missing": [st.m(f"{rational_latex(a)} \\le {first.var or 'x'} \\le {rational_latex(b)}")
                         for a, b in data.missing],
        "band_file": (_code(st, data.files[data.regularity_index]) if data.regularity_index is not None else None),
        "band_theorem": (_theorem(st, data.regularity_certificate()["claim"]["theorem"])
                         if data.regularity_index is not None else None),
        "band_smoothness": _band_smoothness(st, data),
        "regularity_note": st.text(unlabelled(data.regularity_note)) if data.regularity_note else None,
        "curves": [st.m(f"{first.var} = {rational_latex(c.value)}") if c.value is not None else st.text(data.spec_name)
                   for c in data.curves],
        "curves_c1": [st.m(f"{first.var} = {rational_latex(c.value)}") if c.value is not None
                      else st.text(data.spec_name) for c in data.curves if c.derivative is not None],
        "plots": {"smoothness": data.plots[0] if data.plots else None,
                  "regularity": data.plots[1] if len(data.plots) > 1 else None,
                  "limit": data.plots[2] if len(data.plots) > 2 else None},
        "notes": [st.text(unlabelled(n)) for n in data.notes],
        "numbers": nums.definitions(),
        "table": table,
        "references": [st.text(r) for r in REFERENCES],
    }


def render_scheme_report(data: ReportData) -> dict[str, str]:
    """``{"md": ..., "tex": ...}``; every certificate is checked (again) first."""
    for i, cert in enumerate(data.certificates):
        if cert.get("format") not in _PROVERS and i != data.regularity_index:
            raise ValueError(f"a report cites no {cert.get('format')!r}")
        check_certificate(cert)
    out = {}
    for ext, st in (("md", MARKDOWN), ("tex", LATEX)):
        text = tidy(ENV.get_template(f"report_scheme.{ext}.j2").render(**report_context(data, st)))
        out[ext] = text if ext == "md" else "".join(ch if ch.isascii() else f"[U+{ord(ch):04X}]" for ch in text)
    return out
