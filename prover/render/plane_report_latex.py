"""The ``prover report`` of a two-parameter scheme as LaTeX (pdflatex), from checked certificates only.

The same sections as :func:`prover.render.plane_report.plane_report_markdown`, read from the same
certificates that ``prover check`` accepted: the region with its exact areas and refuted sets, the
curve with the one-parameter answer on it, the point, or nowhere.  Numbers are derived from their
minimal polynomials and isolating intervals (:class:`prover.render.numbers.Numbers`: closed forms
up to degree 2, a symbol ``\\rho_k`` defined at the end otherwise); polynomials from the
certificate's exact terms.  Long formulas stay inside the margins: polynomials are inline math (a
line breaks after each ``+``/``-``), long integers carry break points, tables have paragraph
columns.  Pure ASCII; packages amsmath, graphicx, array, geometry.
"""

from __future__ import annotations

import re
from fractions import Fraction

from prover.input.grammar import parse_expression
from prover.render.expr import expr_latex, name_latex, rational_latex
from prover.render.numbers import Numbers, merge_pieces
from prover.render.plane_report import PlaneSection
from prover.render.style import LATEX
from prover.render.texts import tex_code, tex_math, tex_text

__all__ = ["plane_report_latex", "poly2_latex", "TEST_LATEX"]

# what each refuted set's test says (prover.check.region: f = det(I - P), det(I + P), 1 - det P, 1 + det P)
TEST_LATEX = {
    "eigenvalue >= 1": ("f = \\det(I - P)", "an eigenvalue of $P$ is $\\ge 1$"),
    "eigenvalue <= -1": ("f = \\det(I + P)", "an eigenvalue of $P$ is $\\le -1$"),
    "det >= 1": ("f = 1 - \\det P", "$\\det P \\ge 1$"),
    "det <= -1": ("f = 1 + \\det P", "$\\det P \\le -1$"),
}

_LONG = re.compile(r"\d{13,}")


def _break_digits(s: str) -> str:
    """Break points every 12 digits in integers of 13 digits or more (math mode)."""
    return _LONG.sub(lambda m: "\\allowbreak{}".join(m.group(0)[i:i + 12] for i in range(0, len(m.group(0)), 12)), s)


def _rat(text) -> str:
    return _break_digits(rational_latex(Fraction(str(text))))


def _name(n: str) -> str:
    return name_latex(n, tex_text)


def poly2_latex(terms, names) -> str:
    """``[[i, j, c], …]`` (exact rational c of ``x^i y^j``) as LaTeX math, top-level ``+``/``-``
    between terms so that inline math breaks there."""
    out = ""
    x, y = (_name(n) for n in names)
    for k, (i, j, c) in enumerate(terms):
        c = Fraction(c)
        mono = " ".join(v if e == 1 else f"{v}^{{{e}}}" for v, e in ((x, i), (y, j)) if e)
        mag = abs(c)
        coef = _break_digits(rational_latex(mag))
        body = coef if not mono else (mono if mag == 1 else f"{coef}\\, {mono}")
        out += (("-" if c < 0 else "") + body) if k == 0 else ((" - " if c < 0 else " + ") + body)
    return out or "0"


def _expr(text: str, params) -> str:
    """A certificate's grammar text (a curve, a substitution) as math."""
    return _break_digits(expr_latex(text, _name))


def _file(name: str) -> str:
    """A certificate's file name in typewriter type, breakable after ``/ _ - =`` (typewriter type does
    not hyphenate: ``corner-cutting-a=3_4-b=1_4-C2-decide.json`` ran 8 pt into the margin)."""
    return tex_code(name).replace("-", "-\\allowbreak{}").replace("=", "=\\allowbreak{}")


def _pct(text) -> str:
    return tex_text(f"{float(Fraction(text)):.2%}")


class _Doc:
    def __init__(self):
        self.nums: dict[str, Numbers] = {}

    def numbers(self, param: str) -> Numbers:
        if param not in self.nums:
            self.nums[param] = Numbers(LATEX, param, None, "\\rho")
        return self.nums[param]

    def pieces(self, pieces, points, param: str, nums: Numbers) -> str:
        parts = [f"${nums.piece_raw(p)}$" for p in merge_pieces(list(pieces))]
        parts += [f"${_name(param)} = {nums.num(v)}$" for v in points or []]
        return " $\\cup$ ".join(parts) if parts else "nowhere"


def _region(doc: _Doc, sec: PlaneSection) -> list[str]:
    cert, l = sec.certs[0], sec.smoothness
    cl = cert["claim"]
    (p, a0, a1), (q, b0, b1) = cl["window"]
    P, Q = _name(p), _name(q)
    ar, boxes = cl["areas"], cert["boxes"]
    out = [f"\\section{{$C^{{{l}}}$: a region of the $({P}, {Q})$ plane}}", "",
           f"The sum rules of $C^{{{l}}}$ hold for every $({P}, {Q})$.  On the window "
           f"${_rat(a0)} \\le {P} \\le {_rat(a1)}$, ${_rat(b0)} \\le {Q} \\le {_rat(b1)}$ "
           f"(area ${_rat(ar['window'])}$), refined until the undecided area was at most "
           f"${_rat(cl['area_gap'])}$ of it:", "",
           "\\begin{center}\\begin{tabular}{lrrr}",
           "& boxes & area & fraction \\\\ \\hline",
           f"proved $C^{{{l}}}$ & {len(boxes['proved'])} & ${_rat(ar['proved'])}$ & {_pct(ar['proved_fraction'])} \\\\",
           f"refuted & {len(boxes['refuted'])} & ${_rat(ar['refuted'])}$ & {_pct(ar['refuted_fraction'])} \\\\",
           f"undecided & {len(boxes['undecided'])} & ${_rat(ar['undecided'])}$ & "
           f"{_pct(ar['undecided_fraction'])} \\\\",
           "\\end{tabular}\\end{center}", ""]
    if cert["refuted_sets"]:
        out += [f"Refuted where $f \\le 0$ (then $\\rho(P) \\ge 1$ for the product $P$ of the matrices of "
                f"$\\Delta D^{{{l}}} S$, so the joint spectral radius is $\\ge 1$):", "", "\\begin{itemize}"]
        for s in cert["refuted_sets"]:
            eq, says = TEST_LATEX[s["test"]]
            out.append(f"\\item product {tex_code(s['word'])}, ${eq}$ ($f \\le 0$ where {says}): "
                       f"$f = {poly2_latex(s['polynomial'], (p, q))}$")
        out += ["\\end{itemize}", ""]
    if sec.picture:
        out += ["\\begin{center}", f"\\includegraphics[width=0.8\\linewidth]{{{sec.picture}}}", "\\end{center}", ""]
    out += [f"Certificate: {_file(sec.files[0])}.", ""]
    return out


def _curve_words(var: dict, one: dict) -> tuple[str, str, str, str]:
    c = var["claim"]["curve"]
    names = tuple(var["scheme"]["params"])
    f = _expr(c["polynomial"], names)
    shape = "line" if parse_expression(c["polynomial"], names).degree() == 1 else "curve"
    return f, shape, _name(c["solved_for"]), _expr(c["substitution"], names)


def _on_curve(doc: _Doc, sec: PlaneSection) -> tuple[list[str], str]:
    var, one = sec.certs
    l = sec.smoothness
    f, shape, x, expr = _curve_words(var, one)
    (param,) = one["scheme"]["params"]
    nums = doc.numbers(param)
    cl = one["claim"]
    proved = doc.pieces(cl["region"], cl.get("points"), param, nums)
    refuted = doc.pieces(cl["refuted"], None, param, nums)
    undecided = doc.pieces(cl["undecided"], None, param, nums)
    there = (f"there exactly for {proved}" if not cl["undecided"] else
             f"there proved for {proved}, undecided for {undecided}")
    head = f"$C^{{{l}}}$ only on the {shape} ${f} = 0$, and {there}."
    return ([f"\\section{{$C^{{{l}}}$: only on the {shape} ${f} = 0$}}", "",
             f"\\textbf{{{head}}}", "",
             f"The sum rules of $C^{{{l}}}$ hold exactly on ${f} = 0$, so $C^{{{l}}}$ is refuted off it.  "
             f"On it, ${x} = {expr}$:", "",
             "\\begin{itemize}", f"\\item proved: {proved}", f"\\item refuted: {refuted}",
             f"\\item undecided: {undecided}", "\\end{itemize}", "",
             f"Certificates: {_file(sec.files[0])} (the curve), {_file(sec.files[1])} (on it).", ""], head)


def _at_point(doc: _Doc, sec: PlaneSection) -> tuple[list[str], str]:
    var, one = sec.certs
    l = sec.smoothness
    (p, q), (x, y) = var["scheme"]["params"], var["claim"]["point"]["at"]
    cl = one["claim"]
    verdict = "proved" if cl["region"] else ("undecided" if cl["undecided"] else "refuted")
    at = f"${_name(p)} = {_rat(x)}$, ${_name(q)} = {_rat(y)}$"
    head = f"$C^{{{l}}}$ only at {at}, and there {verdict}."
    return ([f"\\section{{$C^{{{l}}}$: only at the point {at}}}", "", f"\\textbf{{{head}}}", "",
             f"The sum rules of $C^{{{l}}}$ hold only at this point, so $C^{{{l}}}$ is refuted everywhere else.", "",
             f"Certificates: {_file(sec.files[0])} (the point), {_file(sec.files[1])} (at it).", ""], head)


def _nowhere(doc: _Doc, sec: PlaneSection) -> tuple[list[str], str]:
    l = sec.smoothness
    return ([f"\\section{{$C^{{{l}}}$: nowhere}}", "",
             f"\\textbf{{$C^{{{l}}}$ nowhere in the plane}}: the sum rules of $C^{{{l}}}$ have no common zero.", "",
             f"Certificate: {_file(sec.files[0])}.", ""], "nowhere (the sum rules have no common zero)")


def _region_summary(sec: PlaneSection) -> str:
    ar = sec.certs[0]["claim"]["areas"]
    return (f"a region: proved {_pct(ar['proved_fraction'])}, refuted {_pct(ar['refuted_fraction'])}, "
            f"undecided {_pct(ar['undecided_fraction'])} of the window")


def plane_report_latex(sections: list[PlaneSection]) -> str:
    """The report as a standalone LaTeX document (pure ASCII)."""
    doc = _Doc()
    s = sections[0].certs[0]["scheme"]
    p, q = (_name(n) for n in s["params"])
    body, rows = [], []
    for sec in sections:
        if sec.kind == "region":
            body += _region(doc, sec)
            rows.append((sec.smoothness, _region_summary(sec)))
        else:
            lines, head = {"curve": _on_curve, "point": _at_point, "nowhere": _nowhere}[sec.kind](doc, sec)
            body += lines
            rows.append((sec.smoothness, head.removesuffix(".")))
    defs = [d for n in doc.nums.values() for d in n.definitions()]
    out = ["\\documentclass[10pt,a4paper]{article}", "\\usepackage[margin=2.2cm]{geometry}",
           "\\usepackage{amsmath}", "\\usepackage{graphicx}", "\\usepackage{array}",
           "\\setlength{\\parindent}{0pt}", "\\setlength{\\parskip}{0.6ex plus 0.3ex}", "\\emergencystretch=3em",
           f"\\title{{{tex_text(s['name'])}: smoothness in the $({p}, {q})$ plane}}", "\\date{}",
           "\\begin{document}", "\\maketitle", "",
           f"Scheme {tex_code(s['name'])} ({tex_code(s['source'])}), two free parameters ${p}$, ${q}$.  Every "
           "statement below is read from a certificate in this directory that \\texttt{prover check} accepted; "
           "the pictures draw the exact boxes at their float corners and the curves as float samples of "
           "exact equations.", "",
           "\\begin{center}\\begin{tabular}{l>{\\raggedright\\arraybackslash}p{0.8\\linewidth}}",
           "smoothness & answer \\\\ \\hline"]
    out += [f"$C^{{{l}}}$ & {text} \\\\" for l, text in rows]
    out += ["\\end{tabular}\\end{center}", ""] + body
    if defs:
        out += ["\\section*{Numbers}", "", "\\begin{itemize}"]
        out += [f"\\item {d['definition']} ($\\approx {tex_math(d['decimal'][:12])}$)" for d in defs]
        out += ["\\end{itemize}", ""]
    out.append("\\end{document}")
    text = "\n".join(out) + "\n"
    return "".join(ch if ch.isascii() else f"[U+{ord(ch):04X}]" for ch in text)
