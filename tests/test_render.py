"""Tests of prover.render: the Markdown and LaTeX renderings of certificates.

Certificates are produced by running the CLI in-process into pytest's
tmp_path and rendered by the public renderers, which check them first; the
tests of the layout of certificates the checker rejects (older or malformed
ones) call prover.render.document directly.  The LaTeX documents are compiled
with a real pdflatex; without one those tests are skipped, unless
PROVER_REQUIRE_PDFLATEX=1 makes that a failure.  tests/test_render_verified.py
tests that what is shown is what the checker verified.
"""

from __future__ import annotations

import copy
import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from prover.cli.main import main
from prover.errors import CheckFailure
from prover.render import render_latex, render_markdown
from prover.render.document import latex_document, markdown_document
from prover.render.expr import ExprError, expr_latex, name_latex, parse_expr, poly_latex, rule_latex
from prover.render.texts import md_math, md_text, tex_math, tex_text

ESCAPE_NAME = "a_b & c % d # $"


# -- helpers -----------------------------------------------------------------


def certify(out: Path, *args: str) -> dict:
    """Run ``prover certify ARGS --out OUT`` in-process; return the certificate."""
    out.mkdir(parents=True, exist_ok=True)
    before = set(out.glob("*.json"))
    assert main(["certify", *args, "--out", str(out)]) == 0
    new = sorted(set(out.glob("*.json")) - before)
    assert len(new) == 1, new
    return json.loads(new[0].read_text(encoding="utf-8"))


def pdflatex() -> str:
    exe = shutil.which("pdflatex")
    if exe is None:
        if os.environ.get("PROVER_REQUIRE_PDFLATEX") == "1":
            pytest.fail("pdflatex is not on PATH but PROVER_REQUIRE_PDFLATEX=1 requires it")
        pytest.skip("pdflatex is not on PATH (Debian: apt-get install texlive-latex-base); "
                    "set PROVER_REQUIRE_PDFLATEX=1 to make this a failure")
    return exe


def compile_tex(tex: str, where: Path, stem: str = "doc") -> Path:
    """Compile ``tex`` with pdflatex (twice, for references); return the PDF."""
    exe = pdflatex()
    where.mkdir(parents=True, exist_ok=True)
    src = where / f"{stem}.tex"
    src.write_text(tex, encoding="ascii")  # the renderer promises pure ASCII
    for _ in range(2):
        proc = subprocess.run(
            [exe, "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape", src.name],
            cwd=where, stdin=subprocess.DEVNULL, capture_output=True, text=True, errors="replace", timeout=300,
        )
        if proc.returncode != 0:
            log = (where / f"{stem}.log").read_text(errors="replace") if (where / f"{stem}.log").exists() else ""
            pytest.fail(f"pdflatex failed (exit {proc.returncode}):\n{proc.stdout[-3000:]}\n{log[-3000:]}")
    pdf = where / f"{stem}.pdf"
    assert pdf.exists() and pdf.stat().st_size > 0
    log = (where / f"{stem}.log").read_text(errors="replace")
    assert "undefined references" not in log
    return pdf


def inline_math(md: str) -> list[str]:
    """The bodies of all $...$ and $$...$$ spans outside code spans."""
    text = re.sub(r"`+[^`]*`+", "", md)
    text = text.replace("\\$", "")
    return [a or b for a, b in re.findall(r"\$\$(.+?)\$\$|\$(.+?)\$", text)]


# -- fixtures --------------------------------------------------------------------


@pytest.fixture(scope="module")
def certs(tmp_path_factory) -> dict[str, dict]:
    base = tmp_path_factory.mktemp("certs")
    scheme = base / "escape.toml"
    scheme.write_text(
        'name = "a_b & c % d # $"\n'
        'params = ["w"]\n'
        'even = ["0","1","0","0"]\n'
        'odd = ["-w","1/2+w","1/2+w","-w"]\n', encoding="utf-8")
    # alpha(1) = 2 only at w = 3/4: consistency fails everywhere else
    lopsided = base / "lopsided.toml"
    lopsided.write_text(
        'name = "lopsided"\n'
        'params = ["w"]\n'
        'even = ["3/4","1/4"]\n'
        'odd = ["w","1/4"]\n', encoding="utf-8")
    return {
        "fp": certify(base / "fp", "four-point", "--smoothness", "0", "--steps", "2"),
        "escape": certify(base / "escape", str(scheme), "--smoothness", "0", "--steps", "2"),
        "chaikin": certify(base / "chaikin", "chaikin", "--smoothness", "1", "--steps", "1"),
        "empty": certify(base / "empty", "four-point", "--smoothness", "2", "--steps", "2"),
        "range": certify(base / "range", "four-point", "--smoothness", "0", "--steps", "2",
                         "--param-range", "-1/8,1/8"),
        "max": certify(base / "max", "four-point", "--smoothness", "0", "--max-steps", "3"),
        "c1": certify(base / "c1", "four-point", "--smoothness", "1", "--steps", "2"),
        "chaikin2": certify(base / "chaikin2", "chaikin", "--smoothness", "2", "--steps", "1"),
        "corner": certify(base / "corner", "corner-cutting", "--set", "a=3/4", "--smoothness", "1",
                          "--steps", "1"),
        "half": certify(base / "half", "four-point", "--smoothness", "0", "--steps", "2",
                        "--param-range", "-1/2,0"),
        "lopsided": certify(base / "lopsided", str(lopsided), "--smoothness", "0", "--steps", "1"),
        "dd8": certify(base / "dd8", "dd-8", "--smoothness", "1", "--steps", "1"),  # M = 15: sizes only
    }


ALL = ["fp", "escape", "chaikin", "empty", "range", "max", "c1", "chaikin2", "corner", "half", "lopsided", "dd8"]


# -- the four-point scheme, DGL88 (5.18) -------------------------------------------


def test_markdown_four_point_closed_form_and_sections(certs):
    md = render_markdown(certs["fp"])
    assert md.startswith("# four-point: $C^{0}$, $L = 2$\n")
    # the conclusion comes first and states DGL88 (5.18) in closed form
    conclusion = md.split("## Conclusion", 1)[1].split("## Scheme", 1)[0]
    assert "$$-\\frac{3}{8} \\lt w \\lt \\frac{-1 + \\sqrt{17}}{8}$$" in conclusion
    assert "-0.37500000000000000" in conclusion and "0.39038820320220757" in conclusion
    # the fixed skeleton, then the registry's sections in its order (prover/methods/registry.py)
    assert md.index("## Conclusion") < md.index("## Scheme") < md.index("## Theorems used") \
        < md.index("## Conditions") < md.index("## Contributions") < md.index("## Spectral condition") \
        < md.index("## Isolated values") < md.index("## Matrices") < md.index("## Evidence")
    # the scheme and its rules
    assert "$a = \\left(0,\\ 1,\\ 0,\\ 0\\right)$" in md
    assert "\\left(\\frac{1}{2} + w\\right) f_{i+1}" in md
    # the theorems
    for thm in ("Theorem 3.4", "Theorem 3.2 / Corollary 3.4", "Corollary 3.3"):
        assert thm in md
    assert "Theorem 4.1" not in md  # l = 0
    # binding rows: t = 1 is bound by row 1 at -3/8 (where N_1 = 1/4 - 2w)
    assert "Binding rows of $-\\frac{3}{8} \\lt w \\lt \\frac{-1 + \\sqrt{13}}{8}$" in md
    assert "$N_{1}(w) = \\frac{1}{4} - 2w$" in md
    assert "**norm = 1 there**" in md
    # t = 2's upper end (-1 + sqrt 17)/8 by row 0, N_0 = w + 4w^2 next to it
    assert "$N_{0}(w) = w + 4w^{2}$" in md
    # the evidence: a row's entries, its breakpoint table and its cell table
    evidence = md.split("## Evidence", 1)[1]
    assert "<details>" in evidence and "</details>" in evidence
    assert "$\\frac{1}{4} + \\frac{1}{2}w - w^{2}$" in evidence
    assert "| c0 | (-∞, -0.447822) | $-2$ | + − − + | &gt; 1 |" in evidence
    assert "| b1 | $\\frac{1 - \\sqrt{21}}{8}$ | -0.44782196186948000 | = 1 |" in evidence
    # spectral condition and isolated values
    assert "$P(0)$ consists of: $-\\frac{1}{2} \\lt w \\lt \\frac{1}{2}$." in md
    assert "| $w = \\frac{1}{16}$ | 0.0625 | 3 | 2 | $\\frac{1}{16}$ | inside | yes |" in md
    assert "`prover check four-point-C0-L2.json`" in md


def test_latex_four_point_content_and_compiles(certs, tmp_path):
    tex = render_latex(certs["fp"])
    assert "\\documentclass" in tex and tex.rstrip().endswith("\\end{document}")
    assert "-\\frac{3}{8} < w < \\frac{-1 + \\sqrt{17}}{8}" in tex
    assert "$\\Delta^{2}$four-point" not in tex  # the operator is named once, as math: no "(Δ²four-point)"
    assert "$\\Delta^{2} S$" in tex
    assert "\\begin{longtable}" in tex
    compile_tex(tex, tmp_path)


@pytest.mark.parametrize("key", ALL)
def test_deterministic(certs, key):
    cert = certs[key]
    assert render_markdown(cert) == render_markdown(copy.deepcopy(cert))
    assert render_latex(cert) == render_latex(copy.deepcopy(cert))
    # the renderer does not modify the certificate
    snapshot = copy.deepcopy(cert)
    render_markdown(cert), render_latex(cert)
    assert cert == snapshot


def test_cli_writes_the_renderings(tmp_path):
    cert = certify(tmp_path, "four-point", "--smoothness", "0", "--steps", "2")
    assert (tmp_path / "four-point-C0-L2.md").read_text(encoding="utf-8") == render_markdown(cert)
    assert (tmp_path / "four-point-C0-L2.tex").read_text(encoding="utf-8") == render_latex(cert)


@pytest.mark.parametrize("key", ALL)
def test_latex_is_ascii(certs, key):
    tex = render_latex(certs[key])
    assert tex.isascii()
    assert "[U+" not in tex  # every character of these certificates has an ASCII spelling


@pytest.mark.parametrize("key", ALL)
def test_markdown_math_is_github_safe(certs, key):
    md = render_markdown(certs[key])
    spans = inline_math(md)
    assert spans
    for body in spans:
        assert not body.startswith(" ") and not body.endswith(" "), body
        for bad in ("<", ">", "|", "\\{", "\\}", "\\\\", "\\,", "\\;", "\\!", "*", "&"):
            assert bad not in body, (bad, body)
    # multi-line $$ blocks (the matrices): each row ends with \\ at the end of its line, where
    # GitHub's Markdown leaves it alone; & only between cells; nothing Markdown would reinterpret
    blocks = re.findall(r"^\$\$\n(.*?)\n\$\$$", md, re.M | re.S)
    assert blocks or key == "dd8"  # dd-8 (M = 15) lists its matrices by size only
    for block in blocks:
        lines = block.splitlines()
        assert lines[0].endswith("\\begin{pmatrix}") and lines[-1] == "\\end{pmatrix}", block
        for k, line in enumerate(lines[1:-1]):
            body = line.strip()
            assert body.endswith(" \\\\") == (k < len(lines) - 3), line
            body = body.removesuffix(" \\\\")
            assert not body.startswith(("- ", "+ ", "* ")), line
            for bad in ("<", ">", "|", "\\{", "\\}", "\\\\", "\\,", "\\;", "\\!", "*", "$"):
                assert bad not in body, (bad, line)
            assert all(cell.strip() and "&" not in cell for cell in body.split(" & ")), line
    # every line of a table has the same number of unescaped |
    for block in re.findall(r"((?:^\|.*\n)+)", md, re.M):
        counts = {len(re.findall(r"(?<!\\)\|", line)) for line in block.splitlines()}
        assert len(counts) == 1, block


# -- DGL88's matrices -------------------------------------------------------------------


def test_matrices_four_point_markdown(certs):
    # DGL88 (2.9), (2.11), (3.12), (3.24) and the factored characteristic polynomials; for C_0 the
    # eigenvalues of (5.16): 1/2, 2w, -w and the roots of λ² - λ/2 + w, i.e. (1 ± sqrt(1 - 16w))/4
    md = render_markdown(certs["fp"])
    assert md.index("## Isolated values") < md.index("## Matrices (DGL88 §2–3)") < md.index("## Evidence")
    section = md.split("## Matrices (DGL88 §2–3)", 1)[1].split("## Evidence", 1)[0]
    assert "of order $M = 7$" in section
    assert ("$$\nA = \\begin{pmatrix}\n  0 & 1 & 0 & 0 & 0 & 0 & 0 \\\\\n"
            "  -w & \\frac{1}{2} + w & \\frac{1}{2} + w & -w & 0 & 0 & 0 \\\\\n") in section
    for name, size in (("A", 7), ("A_0", 6), ("A_1", 6), ("C", 6), ("C_0", 5), ("C_1", 5)):
        assert f"${name}$ (" in section and f"${size} \\times {size}$" in section
        assert f"$$\n{name} = \\begin{{pmatrix}}\n" in section
    assert "  w & \\frac{1}{2} & -w & 0 & 0 \\\\\n  -w & \\frac{1}{2} & w & 0 & 0 \\\\\n" in section
    chi_c0 = ("$$\\chi_{C_0}(\\lambda) = \\det(\\lambda I - C_0) = (\\lambda - \\frac{1}{2})(\\lambda - 2w)"
              "(\\lambda + w)(\\lambda^{2} - \\frac{1}{2}\\lambda + w)$$")
    assert chi_c0 in section
    # (3.28): chi_{A_0} = (λ - 1) chi_{C_0}
    assert ("$$\\chi_{A_0}(\\lambda) = \\det(\\lambda I - A_0) = (\\lambda - 1)(\\lambda - \\frac{1}{2})"
            "(\\lambda - 2w)(\\lambda + w)(\\lambda^{2} - \\frac{1}{2}\\lambda + w)$$") in section
    assert "decide $P(0)$ ([Spectral condition](#spectral-condition))" in section


def test_matrices_four_point_latex(certs, tmp_path):
    tex = render_latex(certs["fp"])
    assert "\\setcounter{MaxMatrixCols}{20}" in tex
    assert "\\section{Matrices (DGL88 \\S2--3)}" in tex
    assert "\\[\nC_0 = \\begin{pmatrix}\n  w & \\frac{1}{2} & -w & 0 & 0 \\\\\n" in tex
    assert "(\\lambda - \\frac{1}{2})(\\lambda - 2w)(\\lambda + w)(\\lambda^{2} - \\frac{1}{2}\\lambda + w)\\]" in tex
    compile_tex(tex, tmp_path)


def test_matrices_parameter_free_and_large(certs, tmp_path):
    md = render_markdown(certs["chaikin"])
    assert "$$\nA = \\begin{pmatrix}\n  \\frac{3}{4} & \\frac{1}{4} & 0 & 0 \\\\\n" in md
    assert "\\det(\\lambda I - C_0) = (\\lambda - \\frac{1}{2})(\\lambda - \\frac{1}{4})$$" in md
    # dd-8: M = 15 > 12, the matrices by size only, the polynomials factored (a long one on several
    # lines of a multline* in LaTeX)
    md = render_markdown(certs["dd8"])
    section = md.split("## Matrices (DGL88 §2–3)", 1)[1].split("## Evidence", 1)[0]
    assert "With $M = 15 \\gt 12$ the matrices are listed by size only" in section
    assert "- $C_0$ (3.24), $13 \\times 13$:" in section and "pmatrix" not in section
    assert "\\det(\\lambda I - C_0) = (\\lambda - \\frac{1}{2})(\\lambda - \\frac{1}{4})" in section
    tex = render_latex(certs["dd8"])
    assert "\\begin{multline*}" in tex
    compile_tex(tex, tmp_path)


def test_matrices_used_by_the_spectral_condition_are_labelled(certs, tmp_path):
    # C^0: P(0) is about C_0, C_1 of ΔS, the scheme's own (3.24)
    md = render_markdown(certs["fp"])
    section = md.split("## Matrices (DGL88 §2–3)", 1)[1].split("## Evidence", 1)[0]
    assert "of $C$, a control-point matrix of $\\Delta S$ (used by the spectral condition)." in section
    assert "Control-point matrices of" not in section
    # C^1: P(1) is about ΔDS, whose rules are DGL88 (5.19)'s [4w, 4w], [-2w, 1 - 4w, -2w]; the
    # scheme's C_0, C_1 (of ΔS) are not what it uses
    md = render_markdown(certs["c1"])
    section = md.split("## Matrices (DGL88 §2–3)", 1)[1].split("## Evidence", 1)[0]
    assert "a control-point matrix of $\\Delta S$." in section and "(used by" not in section.split("###")[0]
    sub = section.split("### Control-point matrices of $\\Delta D S$ (used by the spectral condition)", 1)[1]
    assert "$$\nC_0 = \\begin{pmatrix}\n  4w & 4w & 0 & 0 \\\\\n  -2w & 1 - 4w & -2w & 0 \\\\\n" in sub
    assert ("$$\\chi_{C_0}(\\lambda) = \\det(\\lambda I - C_0) = (\\lambda - 4w)(\\lambda + 2w)"
            "(\\lambda^{2} - \\lambda + 4w)$$") in sub
    spectral = md.split("## Spectral condition", 1)[1].split("##", 1)[0]
    assert "the matrices are listed in [Matrices](#spectral-matrices)" in spectral
    tex = render_latex(certs["c1"])
    assert "\\subsection*{Control-point matrices of $\\Delta D S$ (used by the spectral condition)}" in tex
    compile_tex(tex, tmp_path)


@pytest.mark.slow
def test_long_minimal_polynomials_fit_the_margin(tmp_path):
    """L = 12 (DGL88's 4-point scheme): endpoints of degree 12 (e.g. 16777216x^12 + ... - 4095)
    stay inside the margin of the LaTeX document (no Overfull hbox wider than 20pt)."""
    cert = certify(tmp_path / "c", "four-point", "--smoothness", "0", "--steps", "12", "--quiet")
    assert max(len(e["minpoly"]) for e in cert["claim"]["region"][0].values() if e) == 13
    tex = (tmp_path / "c" / "four-point-C0-L12.tex").read_text(encoding="ascii")
    assert "16777216x^{12} + 4194304x^{11}" in tex
    compile_tex(tex, tmp_path / "tex")
    log = (tmp_path / "tex" / "doc.log").read_text(errors="replace")
    widths = [float(w) for w in re.findall(r"Overfull \\hbox \(([0-9.]+)pt too wide\)", log)]
    assert all(w <= 20 for w in widths), widths


def test_matrices_inconsistent_scheme(certs, tmp_path):
    # lopsided: alpha(1) = 2 only at w = 3/4, so C (3.12) is not defined; A_0, A_1 still are
    md = render_markdown(certs["lopsided"])
    section = md.split("## Matrices (DGL88 §2–3)", 1)[1].split("## Evidence", 1)[0]
    assert "is not $e^{(M)}$ (3.18), so $C$ (3.12), $C_0$ and $C_1$ (3.24) are not defined" in section
    assert "$$\nC = " not in section and "\\chi_{C_0}" not in section
    assert ("\\det(\\lambda I - A_1) = (\\lambda - w)(\\lambda^{2} - \\lambda + \\frac{3}{16} - \\frac{1}{4}w)$$"
            in section)
    compile_tex(render_latex(certs["lopsided"]), tmp_path)


def test_matrices_missing_or_malformed(certs):
    # the layout (prover.render.document) copes with what the checker rejects; the public renderers refuse it
    cert = copy.deepcopy(certs["fp"])
    del cert["matrices"]  # an older certificate
    with pytest.raises(CheckFailure, match="matrices"):
        render_markdown(cert)
    assert "## Matrices" not in markdown_document(cert) and "Matrices (DGL88" not in latex_document(cert)
    cert = copy.deepcopy(certs["fp"])
    cert["matrices"]["C1"] = "junk"
    cert["matrices"]["charpolys"]["C1"] = [["x"]]
    md = markdown_document(cert)
    assert "$$\nC_1 = " not in md and "\\chi_{C_1}" not in md and "$$\nC_0 = " in md


# -- escaping ----------------------------------------------------------------------------


def test_escaping_markdown(certs):
    md = render_markdown(certs["escape"])
    # a file scheme is titled by its digest; its name is only a quoted, unverified label
    assert re.match(r"# File scheme sha256:[0-9a-f]{12}…: \$C\^\{0\}\$", md)
    assert "the file labels it “a\\_b &amp; c % d \\# \\$”: free text, not verified" in md
    assert ESCAPE_NAME not in md
    assert "`prover check a_b_c_d-C0-L2.json`" in md


def test_escaping_latex_compiles(certs, tmp_path):
    tex = render_latex(certs["escape"])
    assert "a\\_b \\& c \\% d \\# \\$" in tex
    assert ESCAPE_NAME not in tex
    assert "$\\Delta$a\\_b" not in tex  # no derived name built from the free-text label
    compile_tex(tex, tmp_path)


def test_hostile_text_fields_compile(tmp_path):
    """Every special character and some Unicode in a file scheme's name and path: the certificate
    is real (the checker verifies name and digest), the renderers escape the name."""
    nasty = 'Δ²ω\\ {x} ~y^ <|> "q" é ß 中 `t` *s* [l](u) 50% #1 $2 &c_d'
    d = tmp_path / "dir with space"
    d.mkdir()
    f = d / "x_y%z#.toml"
    toml_name = nasty.replace("\\", "\\\\").replace('"', '\\"')
    f.write_text(f'name = "{toml_name}"\nparams = ["w"]\neven = ["0","1","0","0"]\n'
                 'odd = ["-w","1/2+w","1/2+w","-w"]\n', encoding="utf-8")
    cert = certify(tmp_path / "out", str(f), "--smoothness", "0", "--steps", "2")
    assert cert["scheme"]["name"] == nasty
    tex = render_latex(cert)
    assert tex.isascii()
    assert "$\\Delta^{2}\\omega$" in tex and "\\'{e}" in tex and "\\ss{}" in tex and "[U+4E2D]" in tex
    compile_tex(tex, tmp_path)
    md = render_markdown(cert)
    assert "\\*s\\*" in md and "&lt;\\|&gt;" in md and "\\[l\\](u)" in md
    assert nasty not in md


# -- special cases ----------------------------------------------------------------------


def test_parameter_free_scheme(certs, tmp_path):
    cert = certs["chaikin"]
    md = render_markdown(cert)
    assert "**Proved: chaikin is $C^{1}$** (the scheme has no free parameter: the claim holds)." in md
    assert "| holds |" in md
    assert "$N_{0} = \\lvert \\frac{1}{2} \\rvert = \\frac{1}{2} \\lt 1$." in md
    assert "Theorem 4.1" in md
    assert "\\infty \\lt" not in md  # no interval is printed for a parameter-free scheme
    tex = render_latex(cert)
    assert "holds" in tex
    compile_tex(tex, tmp_path)


def test_parameter_free_not_proved(certs, tmp_path):
    cert = copy.deepcopy(certs["chaikin"])
    cert["claim"]["region"] = []
    for e in cert["evidence"]:
        if e["kind"] == "contractivity":
            e["region"], e["binding"] = [], []
    md = markdown_document(cert)
    assert "**Not proved:** chaikin is not shown to be $C^{1}$" in md
    assert "| not proved |" in md
    compile_tex(latex_document(cert), tmp_path)


def test_empty_region(certs, tmp_path):
    cert = certs["empty"]
    assert cert["claim"]["region"] == []
    md = render_markdown(cert)
    conclusion = md.split("## Conclusion", 1)[1].split("## Scheme", 1)[0]
    assert "**Nothing proved:** the proved region is empty." in conclusion
    assert "> **Note:** nothing proved:" in conclusion
    assert "holds only at $w = \\frac{1}{16}$" in md
    assert "No contribution: no applicable difference order $t$." in md
    assert "| $w = \\frac{1}{16}$ | 0.0625 | 2 | 2 | $1$ | outside | no |" in md
    tex = render_latex(cert)
    assert "\\textbf{Nothing proved:}" in tex
    compile_tex(tex, tmp_path)


def test_param_range(certs, tmp_path):
    cert = certs["range"]
    md = render_markdown(cert)
    assert "Within the parameter range $-\\frac{1}{8} \\lt w \\lt \\frac{1}{8}$:" in md
    assert "$$-\\frac{1}{8} \\lt w \\lt \\frac{1}{8}$$" in md
    assert "end of the parameter range." in md
    # the outer cells end at the range, not at infinity
    assert "| c0 | (-0.125, 0) |" in md and "∞" not in md.split("## Evidence", 1)[1]
    compile_tex(render_latex(cert), tmp_path)


def test_max_steps_and_numbers_without_closed_form(certs, tmp_path):
    cert = certs["max"]
    md = render_markdown(cert)
    assert md.startswith("# four-point: $C^{0}$, $L \\le 3$")
    # the upper end is a root of a cubic: named and defined after the conclusion
    assert "$$\\frac{3 - \\sqrt{37}}{8} \\lt w \\lt \\xi_{1}$$" in md
    assert "- $\\xi_{1}$: the real root of $4x^{3} + 4x^{2} - 1$ in $[0, 1]$, ≈ 0.41964337760708057" in md
    for t in (1, 2):
        for L in (1, 2, 3):
            assert f"### Contribution $t = {t}$, $L = {L}$" in md
    compile_tex(render_latex(cert), tmp_path)


def test_smoothness_one(certs, tmp_path):
    cert = certs["c1"]
    md = render_markdown(cert)
    assert "$$0 \\lt w \\lt \\frac{-1 + \\sqrt{5}}{8}$$" in md
    assert "(ΔDfour-point)" not in md and "$\\Delta D S$" in md  # no derived name glued to the scheme's
    assert "$\\gamma(z) = 2 z^{2} \\alpha(z) / (1+z)^{2}$" in md
    assert "Theorem 4.1" in md
    compile_tex(render_latex(cert), tmp_path)


def test_missing_optional_parts(certs):
    """An older certificate without conditions.derived, notes or generator still renders."""
    cert = copy.deepcopy(certs["fp"])
    del cert["conditions"]["derived"]
    del cert["generator"]
    del cert["notes"]
    md = markdown_document(cert)
    assert "Its rules" not in md and "generated by" not in md
    assert latex_document(cert).isascii()


# -- the expression converter -------------------------------------------------------


@pytest.mark.parametrize("text, latex", [
    ("1/2 + w", "\\frac{1}{2} + w"),
    ("-3/4*w^2", "-\\frac{3}{4}w^{2}"),
    ("2*w", "2w"),
    ("1/2 - 2*w", "\\frac{1}{2} - 2w"),
    ("-w", "-w"),
    ("0", "0"),
    ("(1/2+w)^2", "\\left(\\frac{1}{2} + w\\right)^{2}"),
    ("-2^2", "-2^{2}"),
    ("(-2)^2", "\\left(-2\\right)^{2}"),
    ("2^3^2", "2^{3^{2}}"),
    ("2**3", "2^{3}"),
    ("3*(w+1)", "3\\left(w + 1\\right)"),
    ("w/2", "\\frac{w}{2}"),
    ("w*2", "w \\cdot 2"),
    ("-(w - 1)", "-\\left(w - 1\\right)"),
    ("1 + -w", "1 - w"),
    ("1 - -w", "1 + w"),
    ("w^-1", "w^{-1}"),
    ("0.25*w", "0.25w"),
    ("1e-3", "1 \\times 10^{-3}"),
    ("1/2 + b - 3*a*b^2", "\\frac{1}{2} + b - 3a b^{2}"),
    ("omega*w", "\\omega w"),
    ("2*omega^2", "2\\omega^{2}"),
])
def test_expr_latex(text, latex):
    assert expr_latex(text) == latex


@pytest.mark.parametrize("text", ["", "1 +", "(w", "w)", "__import__('os')", "w; 1", "f(w)", "w % 2", "1 2"])
def test_expr_rejects(text):
    with pytest.raises(ExprError):
        parse_expr(text)


def test_names():
    assert name_latex("w") == "w"
    assert name_latex("omega") == "\\omega"
    assert name_latex("ω") == "\\omega"
    assert name_latex("w_1") == "w_{1}"
    assert name_latex("theta2") == "\\theta_{2}"
    assert name_latex("foo") == "\\mathrm{foo}"


def test_poly_and_rules():
    assert poly_latex(["1/4", "1/2", "-1"], "w") == "\\frac{1}{4} + \\frac{1}{2}w - w^{2}"
    assert poly_latex([], "w") == "0"
    assert poly_latex(["0", "-1"], "w") == "-w"
    assert poly_latex(["-1", "0", "4", "4"], "x", descending=True) == "4x^{3} + 4x^{2} - 1"
    assert rule_latex(["0", "1", "0", "0"]) == "f_{i+1}"
    assert rule_latex(["-w", "1/2 + w"]) == "-w f_{i} + \\left(\\frac{1}{2} + w\\right) f_{i+1}"
    assert rule_latex(["0", "0"]) == "0"
    assert rule_latex(["2*w", "bad)"], fallback=lambda s: "?" + s) == "2w f_{i} + ?bad) f_{i+1}"


def test_escapers():
    assert tex_text(ESCAPE_NAME) == "a\\_b \\& c \\% d \\# \\$"
    assert tex_text("Δ²four-point") == "$\\Delta^{2}$four-point"
    assert tex_text("ΔD²x") == "$\\Delta$D$^{2}$x"
    assert tex_text("\\{}~^") == "\\textbackslash{}\\{\\}\\textasciitilde{}\\textasciicircum{}"
    assert tex_math("x ≈ ω²").isascii()
    assert md_text(ESCAPE_NAME) == "a\\_b &amp; c % d \\# \\$"
    assert md_math("a < b | c") == "a \\lt b \\vert c"


# -- the two-sided answer: proved, refuted, undecided ---------------------------------------


def conclusion_of(md: str) -> str:
    return md.split("## Conclusion", 1)[1].split("## Scheme", 1)[0]


def test_two_sided_four_point_c0(certs, tmp_path):
    """DGL88 (5.16), (5.18): proved on (-3/8, (-1+sqrt 17)/8), refuted outside (-1/2, 1/2)
    by the spectral condition (Corollary 3.3), undecided in between."""
    md = render_markdown(certs["fp"])
    conclusion = conclusion_of(md)
    proved = conclusion.index("**Proved: four-point is $C^{0}$ for**")
    refuted = conclusion.index("**Refuted** (a necessary condition for $S$ to converge")
    undecided = conclusion.index("**Undecided** (no necessary condition fails there")
    short = conclusion.index("**In short:**")
    assert proved < refuted < undecided < short
    refuted_part = conclusion[refuted:undecided]
    for piece in ("$w \\in (-\\infty, -\\frac{1}{2}]$", "$w \\in [\\frac{1}{2}, \\infty)$"):
        line = next(x for x in refuted_part.splitlines() if x.startswith("- " + piece))
        assert ("the necessary condition fails: $\\rho(C_0) \\lt 1$ and $\\rho(C_1) \\lt 1$ for the "
                "control-point matrices $C_0, C_1$ of $\\Delta S$ (spectral condition") in line
        assert "(spectral condition, DGL88 Corollary 3.3, Remarks 3.2, 4.2, 4.4)" in line
    undecided_part = conclusion[undecided:short]
    assert "- $w \\in (-\\frac{1}{2}, -\\frac{3}{8}]$\n" in undecided_part
    assert "- $w \\in [\\frac{-1 + \\sqrt{17}}{8}, \\frac{1}{2})$, ≈ \\[0.390388, 0.5)\n" in undecided_part
    assert ("**In short:** proved on $(-\\frac{3}{8}, \\frac{-1 + \\sqrt{17}}{8})$, "
            "refuted on $(-\\infty, -\\frac{1}{2}] \\cup [\\frac{1}{2}, \\infty)$, "
            "undecided on $(-\\frac{1}{2}, -\\frac{3}{8}] \\cup [\\frac{-1 + \\sqrt{17}}{8}, \\frac{1}{2})$.\n") in conclusion
    # the necessary conditions are explained under "Theorems used", in the order charged
    theorems = md.split("## Theorems used", 1)[1].split("## Contributions", 1)[0]
    assert '<a name="necessary-conditions"></a>\n**Necessary conditions.**' in theorems
    assert "charged to the first that fails" in theorems
    assert theorems.index("1. **consistency**") < theorems.index("2. **sum rules**") \
        < theorems.index("3. **spectral condition**")
    assert "(DGL88 Proposition 2.3, (2.21))" in theorems
    # the spectral section says what failing P(0) means
    assert "those values are refuted ([Necessary conditions](#necessary-conditions))" in md
    tex = render_latex(certs["fp"])
    assert "\\textbf{Refuted}" in tex and "\\textbf{Undecided}" in tex and "\\textbf{In short:}" in tex
    assert "$w \\in (-\\infty, -\\frac{1}{2}]$ --- the necessary condition fails: $\\rho(C_0) < 1$ and" in tex
    assert "$w \\in [\\frac{-1 + \\sqrt{17}}{8}, \\frac{1}{2})$, $\\approx$ $[0.390388, 0.5)$" in tex
    assert "\\paragraph{Necessary conditions.}" in tex and "\\label{sec:theorems}" in tex
    compile_tex(tex, tmp_path)


def test_two_sided_refuted_everywhere(certs, tmp_path):
    """DGL88 section 5.3, D8: the four-point scheme is C^2 for no w; the sum rules for C^2 hold
    only at w = 1/16, where the spectral condition fails."""
    md = render_markdown(certs["empty"])
    conclusion = conclusion_of(md)
    assert "**Refuted for every $w$** (a necessary condition for $D^{2} S$ to converge" in conclusion
    lines = conclusion.splitlines()
    for piece in ("$w \\in (-\\infty, \\frac{1}{16})$", "$w \\in (\\frac{1}{16}, \\infty)$"):
        line = next(x for x in lines if x.startswith("- " + piece))
        assert ("the necessary condition fails: $\\alpha(1) = 2$ and $(1+z)^{3} \\mid \\alpha(z)$, so that "
                "$\\Delta D^{2} S$ exists (sum rules, DGL88 (2.21), Proposition 4.1") in line
    point = next(x for x in lines if x.startswith("- $w = \\frac{1}{16}$"))
    assert "control-point matrices $C_0, C_1$ of $\\Delta D^{2} S$ (spectral condition, " in point
    assert "Corollary 3.3" in point
    assert "**Undecided:** nowhere." in conclusion
    assert "**In short:** proved nowhere, refuted for every $w$, undecided nowhere." in conclusion
    # the spectral-point evidence at w = 1/16
    spectral = md.split("## Spectral condition", 1)[1].split("## Isolated values", 1)[0]
    assert "$\\Delta D^{2} S$ exists only there" in spectral
    row = next(x for x in spectral.splitlines() if x.startswith("| $w = \\frac{1}{16}$ | 0.0625 | no |"))
    assert "$\\rho(C_0) \\ge 1$ or $\\rho(C_1) \\ge 1$ for $\\Delta D^{2} S$ at $w = \\frac{1}{16}$" in row
    assert "is refuted" in row
    # no spectral item, so no cell table and no P(2) region sentence
    assert "### Evidence for the spectral condition" not in md
    tex = render_latex(certs["empty"])
    assert "\\textbf{Refuted for every $w$}" in tex
    compile_tex(tex, tmp_path)


def test_two_sided_parameter_free_refuted(certs, tmp_path):
    md = render_markdown(certs["chaikin2"])
    conclusion = conclusion_of(md)
    assert ("**Refuted:** for chaikin, the necessary condition fails: $\\rho(C_0) \\lt 1$ and $\\rho(C_1) \\lt 1$ "
            "for the control-point matrices $C_0, C_1$ of $\\Delta D^{2} S$ "
            "(spectral condition, DGL88 Corollary 3.3, Remarks 3.2, 4.2, 4.4).") in conclusion
    assert "In short" not in conclusion and "\\infty" not in conclusion  # a single verdict
    assert "The condition $P(2)$ fails." in md and "the scheme is refuted" in md
    assert "**Necessary conditions.**" in md
    tex = render_latex(certs["chaikin2"])
    assert "\\textbf{Refuted:} for chaikin, the necessary condition fails: $\\rho(C_0) < 1$" in tex
    compile_tex(tex, tmp_path)


def test_two_sided_parameter_free_undecided(certs, tmp_path):
    cert = copy.deepcopy(certs["chaikin2"])
    keep = ("lower", "upper", "lower_closed", "upper_closed")
    cert["claim"]["undecided"] = [{k: p[k] for k in keep} for p in cert["claim"]["refuted"]]
    cert["claim"]["refuted"] = []
    md = markdown_document(cert)
    assert "**Undecided:** chaikin is not shown to be $C^{2}$ by this certificate, and no necessary condition fails" in md
    compile_tex(latex_document(cert), tmp_path)


def test_two_sided_proved_point(certs, tmp_path):
    """corner-cutting with a = 3/4 is C^1 only at b = 1/4 (the sum rules hold only there)."""
    md = render_markdown(certs["corner"])
    conclusion = conclusion_of(md)
    assert ("**In short:** proved at $b = \\frac{1}{4}$, refuted on "
            "$(-\\infty, \\frac{1}{4}) \\cup (\\frac{1}{4}, \\infty)$, undecided nowhere.") in conclusion
    assert "**Refuted** (a necessary condition for $D S$ to converge" in conclusion
    assert "Refuted for every" not in conclusion
    assert ", so that $\\Delta D^{1} S$ exists (sum rules" in conclusion
    assert "| $b = \\frac{1}{4}$ | 0.25 | yes | all eigenvalues of $C_0$, $C_1$ of $\\Delta D S$ at $b = \\frac{1}{4}$" in md
    compile_tex(render_latex(certs["corner"]), tmp_path)


def test_two_sided_param_range(certs, tmp_path):
    md = render_markdown(certs["half"])
    conclusion = conclusion_of(md)
    assert "**Refuted:** nowhere" in conclusion
    assert "- $w \\in (-\\frac{1}{2}, -\\frac{3}{8}]$\n" in conclusion
    assert ("**In short:** proved on $(-\\frac{3}{8}, 0)$, refuted nowhere, "
            "undecided on $(-\\frac{1}{2}, -\\frac{3}{8}]$.") in conclusion
    # P(0) is the whole range: nothing to say about failing there
    assert "those values are refuted" not in md
    compile_tex(render_latex(certs["half"]), tmp_path)


def test_two_sided_consistency(certs, tmp_path):
    md = render_markdown(certs["lopsided"])
    conclusion = conclusion_of(md)
    assert ("- $w \\in (-\\infty, \\frac{3}{4})$ — the necessary condition fails: $\\alpha(1) = 2$ "
            "(consistency, DGL88 Proposition 2.3, (2.21))") in conclusion
    assert "undecided at $w = \\frac{3}{4}$." in conclusion
    assert "- $w = \\frac{3}{4}$\n" in conclusion
    # statements and theorems come from the registry, never from the certificate's text
    assert "the certificate states it" not in md and "`alpha(1) = 2`" not in md
    assert "1. **consistency**: $\\alpha(1) = 2$ (DGL88 Proposition 2.3, (2.21))." in md
    tex = render_latex(certs["lopsided"])
    assert "the necessary condition fails: $\\alpha(1) = 2$ (consistency, DGL88 Proposition 2.3, (2.21))" in tex
    compile_tex(tex, tmp_path)


def test_older_certificate_without_two_sided_answer(certs):
    cert = copy.deepcopy(certs["fp"])
    del cert["claim"]["refuted"], cert["claim"]["undecided"]
    md = markdown_document(cert)
    for absent in ("**Refuted", "**Undecided", "In short", "Necessary conditions"):
        assert absent not in md
    assert "**Proved: four-point is $C^{0}$ for**" in md
    assert latex_document(cert).isascii()
