"""``prover report``: the paper-ready report on one scheme.

The acceptance run is a fast version of the issue's example (examples/weissman-six-point.toml,
--param-range=-0.02,0.06 --max-smoothness 2, a coarse --gap): Markdown, LaTeX that compiles
with the real pdflatex (no skip when PROVER_REQUIRE_PDFLATEX=1) to at most 12 pages, at least
two plots that are real pictures, every certificate in the directory accepted by the checker.
"""

import json
import os
import re
import shutil
import subprocess
from fractions import Fraction
from pathlib import Path

import pytest

from cli_helpers import run_cli
from prover.errors import CheckFailure, Undecided
from prover.render.provenance import git_commit
from prover.workflows import report
from prover.workflows.check import ACCEPTED, check_files
from prover.workflows.report import ReportOptions, run_report

WEISSMAN = "examples/weissman-six-point.toml"
MAX_PAGES = 12


def pdflatex() -> str:
    exe = shutil.which("pdflatex")
    if exe is None:
        if os.environ.get("PROVER_REQUIRE_PDFLATEX") == "1":
            pytest.fail("pdflatex is not on PATH but PROVER_REQUIRE_PDFLATEX=1 requires it")
        pytest.skip("pdflatex is not on PATH; set PROVER_REQUIRE_PDFLATEX=1 to make this a failure")
    return exe


def compile_in_place(tex: Path) -> int:
    """Compile the report where it is (its PNGs beside it); the page count from the log."""
    exe = pdflatex()
    for _ in range(2):
        proc = subprocess.run([exe, "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape", tex.name],
                              cwd=tex.parent, stdin=subprocess.DEVNULL, capture_output=True, text=True,
                              errors="replace", timeout=300)
        assert proc.returncode == 0, proc.stdout[-3000:]
    log = tex.with_suffix(".log").read_text(errors="replace")
    m = re.search(r"Output written on .*?\((\d+) pages?", log, re.S)
    assert m, log[-2000:]
    assert "Overfull \\hbox" not in log  # nothing runs into the margin
    return int(m.group(1))


def nontrivial_png(path: str) -> None:
    """A real picture: many distinct colours, not a constant image."""
    import matplotlib.image as mpimg
    import numpy as np

    img = mpimg.imread(path)
    assert img.ndim == 3 and img.shape[0] > 100 and img.shape[1] > 100
    colours = np.unique((img[..., :3] * 255).astype(np.uint8).reshape(-1, 3), axis=0)
    assert len(colours) > 16, f"{path}: only {len(colours)} colours"
    assert float(img[..., :3].std()) > 0.02


@pytest.fixture(scope="module")
def weissman(tmp_path_factory):
    out = tmp_path_factory.mktemp("weissman") / "report"
    res = run_report(ReportOptions(WEISSMAN, param_range=(Fraction(-1, 50), Fraction(3, 50)), max_smoothness=2,
                                   gap=Fraction(1, 20), out=str(out)))
    return res, out


@pytest.mark.slow
def test_weissman_files(weissman):
    res, out = weissman
    names = sorted(os.listdir(out))
    assert "weissman-six-point-report.md" in names and "weissman-six-point-report.tex" in names
    jsons = [out / n for n in names if n.endswith(".json")]
    assert len(jsons) == 5  # C^0, C^1, C^2, the properties and the Hölder band
    verdicts = check_files([str(p) for p in jsons])
    assert [v.verdict for v in verdicts] == [ACCEPTED] * 5
    assert sorted(res.certificates) == sorted(str(p) for p in jsons)
    for name in names:  # each certificate keeps its .md (and .tex, but for the regularity band) beside the JSON
        if name.endswith(".json"):
            assert (out / (name[:-5] + ".md")).exists()
            assert (out / (name[:-5] + ".tex")).exists() or "-regularity-" in name


@pytest.mark.slow
def test_weissman_plots(weissman):
    res, out = weissman
    assert len(res.plots) >= 2
    for p in res.plots:
        nontrivial_png(p)


@pytest.mark.slow
def test_weissman_latex_compiles_within_the_page_bound(weissman):
    _, out = weissman
    pages = compile_in_place(out / "weissman-six-point-report.tex")
    assert 1 <= pages <= MAX_PAGES


@pytest.mark.slow
def test_weissman_results(weissman):
    res, out = weissman
    c = {d.analysis.smoothness: json.loads(Path(d.path).read_text()) for d in res.decisions}
    # C^0 and C^1 for the whole window by the L-step norms (DGL88 Theorem 3.4).
    for k in (0, 1):
        assert len(c[k]["claim"]["region"]) == 1 and not c[k]["claim"]["undecided"]
    # C^2: θ = 3/256 (the DD 6-point scheme, Hölder 2.83, Rioul 1992) is proved; θ <= 0 is refuted by
    # the spectral condition (θ = 0 is the DD 4-point scheme, Hölder exactly 2: not C^2).
    region = c[2]["claim"]["region"]
    assert region[0]["lower"]["isolating"] == ["0", "0"]
    assert Fraction(region[0]["upper"]["decimal"]) > Fraction(3, 256)
    assert c[2]["claim"]["refuted"][0]["condition"] == "spectral"
    assert c[2]["claim"]["refuted"][0]["upper"]["latex"] == "0"
    md = (out / "weissman-six-point-report.md").read_text()
    assert ("reproduces polynomials of degree $\\le 3$ for every $\\theta$, of degree $\\le 5$ only at "
            "$\\theta = \\frac{3}{256}$") in md
    assert "*Numerical, not a proof*" in md
    # The certified band (prover regularity): θ = 1/50 lies in the piece [7/450, 11/450], where the
    # regularity is at least 2.45 on the whole piece and at most 2.833 at θ = 1/50 (DD 6-point nearby: 2.83).
    band = json.loads(next(out.glob("*-regularity-*.json")).read_text())["claim"]["pieces"]
    piece = next(p for p in band if Fraction(p["lower_end"]) <= Fraction(1, 50) <= Fraction(p["upper_end"]))
    assert 2.4 < float(piece["lower"]) <= float(piece["upper"]) < 2.9
    assert f"| ${piece['lower']}$ | ${piece['upper']}$ |" in md
    # the writer's version (certificate.generator) is not verified, so it is not shown (docs: Provenance)
    assert "subdivision-prover 0.1.0" not in md and "`pip install subdivision-prover`" in md
    commit = git_commit()  # shown on the terminal only, never written into a file (README: How to cite prover)
    assert "git commit" not in md
    if commit is not None:  # running from a git checkout
        assert commit not in "".join(p.read_text() for p in out.iterdir() if p.suffix in (".json", ".tex", ".md"))


@pytest.mark.slow
def test_weissman_links_resolve(weissman):
    _, out = weissman
    md = (out / "weissman-six-point-report.md").read_text()
    for target in re.findall(r"\]\(([^)]+)\)", md):
        assert (out / target).exists(), target


@pytest.mark.slow
def test_deterministic(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    for d in (a, b):
        run_report(ReportOptions("dd-6", max_smoothness=3, out=str(d)))
    names = sorted(os.listdir(a))
    assert names == sorted(os.listdir(b)) and any(n.endswith(".png") for n in names)
    for n in names:
        assert (a / n).read_bytes() == (b / n).read_bytes(), n


@pytest.mark.parametrize("args,message", [
    (["four-point"], "give the window of the report with --param-range"),
    (["four-point", "--param-range=0,1", "--max-smoothness", "-1"], "--max-smoothness must be >= 0"),
    (["four-point", "--param-range=0,1", "--gap", "0"], "must be positive"),
    (["four-point", "--param-range=1,0"], "LO < HI"),
    (["no-such-scheme", "--param-range=0,1"], "no-such-scheme"),
    (["dd-6", "--param-range=0,1"], "no free parameter"),
    (["four-point", "--param-range=0,1", "--max-length", "99"], "MAX_PRODUCT_LENGTH"),
])
def test_bad_input(tmp_path, args, message):
    out = tmp_path / "never"
    code, stdout, stderr = run_cli(["report", *args, "--out", out])
    assert code == 2 and stdout == ""
    assert stderr.count("\n") == 1 and message in stderr and "Traceback" not in stderr
    assert not out.exists()


def test_terminal_output_names_the_version_and_commit(tmp_path):
    code, stdout, _ = run_cli(["report", "dd-6", "--max-smoothness", "1", "--out", tmp_path / "r"])
    assert code == 0
    assert "  C^0: proved\n" in stdout and "every one ACCEPTED by the checker" in stdout
    commit = git_commit()
    assert "generated by subdivision-prover 0.1.0" + (f" (git commit {commit})" if commit else "") in stdout


def test_out_is_a_file(tmp_path):
    f = tmp_path / "file"
    f.write_text("x")
    code, _, stderr = run_cli(["report", "dd-6", "--out", f])
    assert code == 2 and "is not a directory" in stderr and f.read_text() == "x"


# -- the hook for the certified Hölder band (prover.workflows.regularity) -------------------

class FakeRegularity:
    """Stands in for ``RegularityResult`` (spec, smoothness, lower, upper, cert, path, band)."""

    def __init__(self, path, band):
        self.path, self.band = path, band
        self.lower, self.upper, self.smoothness, self.cert, self.spec = Fraction(1), None, 1, None, None
        self.stopped = None  # not stopped by a time limit


def test_no_certified_band(tmp_path, monkeypatch):
    # When prover regularity certifies nothing (Undecided), the report says why and shows the bracket.
    def undecided(opts, **kw):
        raise Undecided("no piece of the range got a certified bound")

    monkeypatch.setattr(report, "run_regularity", undecided)
    res = run_report(ReportOptions("dd-6", max_smoothness=1, out=str(tmp_path / "r")))
    md = Path(res.report).read_text()
    assert "No certified Hölder band in this report: no piece of the range got a certified bound." in md
    assert res.regularity is None and len(res.certificates) == 3


@pytest.mark.slow
def test_refuses_a_rejected_certificate(tmp_path, monkeypatch):
    # A certificate the checker rejects (here: a properties certificate with a wrong τ) stops the report:
    # exit 1, nothing written into --out.
    def fake_run(opts, **kw):
        cert = json.loads((Path(opts["out"]) / "dd-6-properties.json").read_text())
        cert["claim"]["tau"] = ["-3"]
        dst = Path(opts["out"]) / "bogus-regularity.json"
        dst.write_text(json.dumps(cert))
        return FakeRegularity(str(dst), None)

    monkeypatch.setattr(report, "RegularityOptions", lambda scheme, **kw: kw)
    monkeypatch.setattr(report, "run_regularity", fake_run)  # the certificate it "writes" is tampered
    out = tmp_path / "r"
    with pytest.raises(CheckFailure, match="bogus-regularity.json is REJECTED"):
        run_report(ReportOptions("dd-6", max_smoothness=1, out=str(out)))
    assert not out.exists()
    code, _, stderr = run_cli(["report", "dd-6", "--max-smoothness", "1", "--out", out])
    assert code == 1 and stderr.count("\n") == 1 and not out.exists()


@pytest.mark.slow
def test_a_ternary_report(tmp_path):
    # HIDS02 (published.md P4) over -1/10 < mu < 1/5: C^0 and C^1 on the whole range, C^2 exactly on
    # (1/15, 1/9) (the quoted range, ends refuted); generation/reproduction by Conti-Hormann for
    # arity 3; the stencils are binary only and the report says so; the LaTeX compiles
    out = tmp_path / "report"
    res = run_report(ReportOptions("ternary-four-point", param_range=(Fraction(-1, 10), Fraction(1, 5)),
                                   max_smoothness=2, out=str(out)))
    jsons = sorted(str(p) for p in out.glob("*.json"))
    assert len(jsons) == 5 and [v.verdict for v in check_files(jsons)] == [ACCEPTED] * 5
    md = (out / "ternary-four-point-report.md").read_text()
    assert "| 2 | holds identically in $\\mu$ | on $(\\frac{1}{15}, \\frac{1}{9})$ |" in md
    assert "A ternary scheme (arity $m = 3$)" in md and "computed for binary schemes only" in md
    assert "of degree $\\le 3$ only at $\\mu = \\frac{1}{27}$" in md
    assert compile_in_place(out / "ternary-four-point-report.tex") <= MAX_PAGES
    for p in res.plots:
        nontrivial_png(p)


@pytest.mark.slow
def test_a_quaternary_report_without_parameter(tmp_path):
    # the 4-ary Deslauriers-Dubuc cubic scheme (catalog quaternary-four-point): C^1, not C^2; its
    # numerical bracket uses 4^L <= 2^14 (L = 7), and every certificate is accepted
    out = tmp_path / "report"
    run_report(ReportOptions("quaternary-four-point", max_smoothness=2, out=str(out)))
    jsons = sorted(str(p) for p in out.glob("*.json"))
    assert [v.verdict for v in check_files(jsons)] == [ACCEPTED] * len(jsons) and len(jsons) == 5
    md = (out / "quaternary-four-point-report.md").read_text()
    assert "A quaternary scheme (arity $m = 4$)" in md and "L \\le 7" in md
    assert "| 1 | holds identically | yes | no | no |" in md and "| 2 | holds identically | no | yes | no |" in md
