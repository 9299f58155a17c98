"""The reproduction reports are typeset: every formula of reports/*.tex is in math mode.

The registries (prover/published/*.toml) write formulas between ``$`` signs in plain notation;
prover/render/plainmath.py typesets them and the exact results.  These tests scan the committed
reports (tests/test_artifacts.py keeps them current) and the converter itself.
"""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

import pytest

from prover.render.plainmath import MathSyntaxError, plain_math, prose
from prover.render.style import LATEX, MARKDOWN

ROOT = Path(__file__).resolve().parent.parent
REPORTS = sorted((ROOT / "reports").glob("*.tex"))


def outside_math(tex: str) -> str:
    """The text of a LaTeX document with its inline and display math removed."""
    tex = re.sub(r"(?<!\\)\$.*?(?<!\\)\$", " ", tex, flags=re.S)
    tex = re.sub(r"\\\[.*?\\\]", " ", tex, flags=re.S)
    return re.sub(r"\\begin\{(multline\*|align\*?|equation\*?)\}.*?\\end\{\1\}", " ", tex, flags=re.S)


def test_the_reports_exist():
    assert {p.name for p in REPORTS} == {"dgl88.tex", "k98.tex", "hids02.tex", "beyond.tex"}


@pytest.mark.parametrize("path", REPORTS, ids=lambda p: p.name)
def test_no_untypeset_math_in_the_reports(path):
    text = outside_math(path.read_text(encoding="utf-8"))
    for bad in ("\\textasciicircum", "^", "\\*", "\\textbar", "\\textless", "\\textgreater",
                "\\textasciitilde", "sqrt(", "<=", ">="):
        where = text.find(bad)
        assert where < 0, (bad, text[max(0, where - 80):where + 40])
    # an underscore outside math is an escaped one in a file or certificate name
    assert not re.search(r"(?<!\\)_", text)


@pytest.mark.slow
@pytest.mark.parametrize("path", REPORTS, ids=lambda p: p.name)
def test_the_reports_typeset_formulas(path):
    tex = path.read_text(encoding="utf-8")
    assert "\\usepackage{amsmath}" in tex
    least = {"hids02.tex": 60, "beyond.tex": 60}.get(path.name, 200)  # five-claim reports
    assert tex.count("$") > least and tex.count("$") % 2 == 0


def test_dgl88_prints_what_the_paper_prints():
    tex = (ROOT / "reports" / "dgl88.tex").read_text(encoding="utf-8")
    md = (ROOT / "reports" / "dgl88.md").read_text(encoding="utf-8")
    # DGL88 (5.18) and (4.25), typeset
    assert "(5.18): $-\\frac{3}{8} < \\omega < \\frac{-1 + \\sqrt{17}}{8} = 0.39$" in tex
    assert "The printed (4.25) has $b_{0} = b_{0}^{(1)}$" in tex
    assert "OCR" not in tex and "OCR" not in md
    # the "printed" column is filled from the registry: every check the paper prints something for
    claims = tomllib.loads((ROOT / "prover" / "published" / "dgl88.toml").read_text(encoding="utf-8"))["claim"]
    rows = [line for line in md.splitlines() if line.startswith("| ") and "`prover " in line]
    empty = [line for line in rows if line.split(" | ")[2] == "—"]
    assert len(rows) == sum(len(c.get("check", [])) for c in claims) and len(empty) <= 1, empty


@pytest.mark.parametrize("path", [ROOT / "reports" / f"{n}.md" for n in ("dgl88", "k98", "hids02", "beyond")],
                         ids=lambda p: p.name)
def test_markdown_reports_math_is_github_safe(path):
    md = path.read_text(encoding="utf-8")
    text = re.sub(r"`+[^`]*`+", "", md).replace("\\$", "")
    spans = [a or b for a, b in re.findall(r"\$\$(.+?)\$\$|\$(.+?)\$", text)]
    assert len(spans) > (40 if path.name in ("hids02.md", "beyond.md") else 100)
    for body in spans:
        for bad in ("<", ">", "|", "\\{", "\\}", "\\\\", "*", "&"):
            assert bad not in body, (bad, body)
    for block in re.findall(r"((?:^\|.*\n)+)", md, re.M):  # table rows keep their columns
        assert len({len(re.findall(r"(?<!\\)\|", line)) for line in block.splitlines()}) == 1, block


@pytest.mark.parametrize("paper", ["dgl88", "k98", "hids02", "beyond"])
def test_registry_texts_are_well_formed(paper):
    claims = tomllib.loads((ROOT / "prover" / "published" / f"{paper}.toml").read_text(encoding="utf-8"))["claim"]
    for c in claims:
        texts = [c.get("printed"), c.get("note")] + [x for k in c.get("check", []) for x in (k.get("label"),
                                                                                         k.get("printed"))]
        for t in texts:
            if t:
                assert t.count("$") % 2 == 0, t
                prose(t, LATEX), prose(t, MARKDOWN)


@pytest.mark.parametrize("text, latex", [
    ("1 >= α > β >= 0", "1 \\ge \\alpha > \\beta \\ge 0"),
    ("-3/8 < ω < (-1+sqrt(17))/8", "-\\frac{3}{8} < \\omega < \\frac{-1+\\sqrt{17}}{8}"),
    ("C^(n-1)", "C^{n-1}"),
    ("b_0^(1)/2", "b_{0}^{(1)}/2"),
    ("|λ_(6)(x)| = 1/(20 + 12 cos 4πx)", "|\\lambda_{(6)}(x)| = 1/(20 + 12 \\cos 4\\pi x)"),
    ("2^(1-2r)/(cos(2πx)^(2r) + 1)", "2^{1-2r}/(\\cos(2\\pi x)^{2r} + 1)"),
    ("w in (-inf, -1/2] ∪ w in [1/2, inf)", "w \\in (-\\infty, -\\frac{1}{2}] \\cup w \\in [\\frac{1}{2}, \\infty)"),
    ("-(w + λ)*(2*w - λ)/4", "-(w + \\lambda)(2w - \\lambda)/4"),
    ("||C0|| = max{α-β, 1}", "\\|C_{0}\\| = \\max\\{\\alpha-\\beta, 1\\}"),
    ("(-1)^k binom(2R, R+k)", "(-1)^{k} \\binom{2R}{R+k}"),
    ("root of 4x^3 - 1 in [0, 1]", "\\text{ root of } 4x^{3} - 1 \\text{ in } [0, 1]"),
    ("ΔD²S", "\\Delta D^{2}S"),
    ("C¹", "C^{1}"),
    ("β_{±1}", "\\beta_{\\pm 1}"),
    ("2^-r T_r <= max P_r", "2^{-r} T_{r} \\le \\max P_{r}"),
    ("x ↦ 2x mod 1", "x \\mapsto 2x \\bmod 1"),
    ("t ∈ (0, √2 - 1)", "t \\in (0, \\sqrt{2} - 1)"),
])
def test_plain_math(text, latex):
    assert plain_math(text) == latex


def test_plain_math_rejects_unbalanced_brackets():
    for bad in ("(1 + w", "1 + w)", "sqrt(2"):
        with pytest.raises(MathSyntaxError):
            plain_math(bad)
    with pytest.raises(MathSyntaxError):
        prose("an $unclosed formula", LATEX)


def test_prose_in_both_languages():
    text = "proved for $-1/4 < β < 3/4$, so $C⁰$"
    assert prose(text, LATEX) == "proved for $-\\frac{1}{4} < \\beta < \\frac{3}{4}$, so $C^{0}$"
    assert prose(text, MARKDOWN) == "proved for $-\\frac{1}{4} \\lt \\beta \\lt \\frac{3}{4}$, so $C^{0}$"
