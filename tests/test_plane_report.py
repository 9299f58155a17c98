"""``prover report`` on a scheme with two free parameters (issue 19 item 6).

Corner cutting S(a, b), DGL88 §5.1: the sum rules of C^0 hold on the whole plane (a region of
boxes); C^1 needs a - b = 1/2 ((5.7)) and there holds exactly for 0 < b < 1/2 ((5.8)-(5.9));
C^2 needs moreover a = 3/4, b = 1/4 — Chaikin's scheme, the quadratic B-spline, which is C^1 and
not C^2.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess

import pytest

from cli_helpers import run_cli
from prover.check import check_certificate
from prover.render.plane_report import PlaneSection
from prover.render.plane_report_latex import plane_report_latex, poly2_latex

ARGS = ["report", "corner-cutting", "--max-smoothness", "2", "--window", "a=0,1", "--window", "b=-1/2,1/2",
        "--area-gap", "1/4"]


def _files(d):
    return {p.name: p.read_bytes() for p in sorted(d.iterdir())}


def test_corner_cutting_report(tmp_path):
    code, text, err = run_cli(ARGS + ["--out", tmp_path / "one"])
    assert code == 0, err
    assert "C^0 region, C^1 curve, C^2 point" in text
    files = _files(tmp_path / "one")
    md = files["corner-cutting-report.md"].decode()
    assert "**C^1 only on the line a - b - 1/2 = 0, and there exactly for 0 < b < 1/2.**" in md  # DGL88 (5.7)-(5.9)
    assert "**C^2 only at a = 3/4, b = 1/4, and there refuted.**" in md
    assert "- refuted: b <= 0 ∪ b >= 1/2" in md
    region = json.loads(files["corner-cutting-C0-region.json"])
    check_certificate(region)
    ar = region["claim"]["areas"]
    assert f"| proved C^0 | {len(region['boxes']['proved'])} | {ar['proved']} |" in md
    # the refuted set of this window: det(I - T_1) = (1 - a + b)(1 - b) <= 0 (eigenvalue a - b >= 1)
    assert "| 1 | eigenvalue >= 1 | `a*b - a - b^2 + 1` |" in md
    assert "![C^0 region](corner-cutting-C0-region.png)" in md
    assert files["corner-cutting-C0-region.png"].startswith(b"\x89PNG\r\n\x1a\n")
    for name in files:
        if name.endswith(".json"):
            check_certificate(json.loads(files[name]))
    tex = files["corner-cutting-report.tex"].decode("ascii")  # pure ASCII for pdflatex
    assert ("\\textbf{$C^{1}$ only on the line $a - b - \\frac{1}{2} = 0$, and there exactly for "
            "$b \\in (0, \\frac{1}{2})$.}") in tex  # DGL88 (5.7)-(5.9), from the two checked certificates
    assert "\\textbf{$C^{2}$ only at $a = \\frac{3}{4}$, $b = \\frac{1}{4}$, and there refuted.}" in tex
    assert f"proved $C^{{0}}$ & {len(region['boxes']['proved'])} &" in tex
    assert "$f = a b - a - b^{2} + 1$" in tex and "\\includegraphics[width=0.8\\linewidth]{corner-cutting-C0-region.png}" in tex
    code, text, err = run_cli(ARGS + ["--out", tmp_path / "two"])
    assert code == 0, err
    assert _files(tmp_path / "two") == files  # deterministic: every file byte-identical
    _compile(tmp_path / "one", "corner-cutting-report")


def _compile(directory, stem) -> None:
    """pdflatex in ``directory`` (skipped without pdflatex unless PROVER_REQUIRE_PDFLATEX=1): it compiles,
    and nothing runs into the margin."""
    exe = shutil.which("pdflatex")
    if exe is None:
        if os.environ.get("PROVER_REQUIRE_PDFLATEX") == "1":
            pytest.fail("pdflatex is required (PROVER_REQUIRE_PDFLATEX=1) but not installed")
        pytest.skip("pdflatex is not installed (Debian: texlive-latex-base)")
    p = subprocess.run([exe, "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape", f"{stem}.tex"],
                       cwd=directory, stdin=subprocess.DEVNULL, capture_output=True, text=True, errors="replace",
                       timeout=300)
    assert p.returncode == 0, p.stdout[-3000:]
    log = (directory / f"{stem}.log").read_text(errors="replace")
    assert re.search(r"Output written on .*\(\d+ pages?", log)
    assert "Overfull \\hbox" not in log, log[-3000:]


def test_long_polynomials_wrap_inside_the_margin(tmp_path):
    """A refuted set's polynomial of the size the six-point family gives (det(I - T_0 T_1) of its C^1
    matrices has ~70 terms) and huge coefficients: typeset as inline math with a break after each sign
    and break points in long integers, so that pdflatex keeps it inside the margin (layout only: the
    renderer is handed certificate data)."""
    code, text, err = run_cli(["decide", "corner-cutting", "--smoothness", "0", "--window", "a=0,1", "--window",
                               "b=-1/2,1/2", "--area-gap", "1/4", "--out", tmp_path, "--json"])
    assert code == 0, err
    cert = json.loads(open(json.loads(text)["certificate"]).read())
    terms = [[i, j, str((-1) ** (i + j) * (7 ** (i + 3 * j) + 1))] for i in range(9) for j in range(9) if i + j <= 10]
    terms.append([0, 0, "-" + "1234567890" * 5 + "/3"])
    cert["refuted_sets"] = [{"word": "0110", "test": "eigenvalue <= -1", "polynomial": terms}] + cert["refuted_sets"]
    assert poly2_latex([[2, 1, "-3/4"], [0, 1, "1"], [0, 0, "-2"]], ("a", "b")) == "-\\frac{3}{4}\\, a^{2} b + b - 2"
    tex = plane_report_latex([PlaneSection(0, "region", [cert], ["corner-cutting-C0-region.json"], None)])
    assert "$f = \\det(I + P)$" in tex  # the test eigenvalue <= -1 is f = det(I + P) (prover.check.region)
    (tmp_path / "long.tex").write_text(tex, encoding="ascii")
    _compile(tmp_path, "long")


def test_plane_report_bad_input(tmp_path):
    code, text, err = run_cli(["report", "corner-cutting", "--param-range=0,1", "--out", tmp_path / "x"])
    assert code == 2 and "--window" in err and err.count("\n") == 1
    code, text, err = run_cli(["report", "four-point", "--param-range=0,1/8", "--window", "w=0,1",
                               "--out", tmp_path / "x"])
    assert code == 2 and "two free parameters" in err and err.count("\n") == 1
    code, text, err = run_cli(ARGS[:2] + ["--window", "a=0,1", "--out", tmp_path / "x"])
    assert code == 2 and "missing b" in err
    assert not (tmp_path / "x").exists()


def test_irrational_ends_are_defined_numbers(tmp_path):
    """Ends without a closed form appear as rho_k, defined under "Numbers" by the minimal polynomial and
    the isolating interval the checker verified (layout only: a corner-cutting curve section handed the
    4-point C^1 decision, whose refuted end is w* = the real root of 32w^3 + 4w - 1, Hechler-Mößner-Reif
    2009, and whose proved end at --gap 1/10 is a quartic root)."""
    code, text, err = run_cli(["decide", "corner-cutting", "--smoothness", "1", "--out", tmp_path, "--json"])
    assert code == 0, err
    variety = json.loads((tmp_path / "corner-cutting-C1-variety.json").read_text())
    code, text, err = run_cli(["decide", "four-point", "--smoothness", "1", "--gap", "1/10", "--out", tmp_path,
                               "--json"])
    assert code == 0, err
    one = json.loads((tmp_path / "four-point-C1-decide.json").read_text())
    for cert in (variety, one):
        check_certificate(cert)
    tex = plane_report_latex([PlaneSection(1, "curve", [variety, one], ["v.json", "d.json"])])
    assert "\\section*{Numbers}" in tex
    assert "the real root of $32x^{3} + 4x - 1$ in $[0, 1]$" in tex
    assert "$\\rho_{2}$: the real root of $32x^{3} + 4x - 1$" in tex  # numbered as they first appear
    # refuted: w <= 0 (spectral) and w >= w* (a product from w*, the spectral condition from 1/4: one set)
    assert "\\item refuted: $w \\in (-\\infty, 0]$ $\\cup$ $w \\in [\\rho_{2}, \\infty)$" in tex
    assert "\\item undecided: $w \\in [\\rho_{1}, \\rho_{2})$" in tex
    (tmp_path / "numbers.tex").write_text(tex, encoding="ascii")
    _compile(tmp_path, "numbers")
