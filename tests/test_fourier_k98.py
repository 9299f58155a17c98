"""K98 reproduction: the registry (prover/published/k98.toml), Table 1 row by row, and the
committed artifacts (certificates/k98/, reports/k98.*).

Source of every number: K98 = L. Kobbelt, ACHA 5 (1998), Table 1 (§7.3).
"""

import json
import os
import pathlib
import re
import shutil
from fractions import Fraction

import pytest

from prover.check import check_file
from prover.cli.commands import run_argv
from prover.workflows.reproduce import load_registry, reproduce

ROOT = pathlib.Path(__file__).resolve().parent.parent
TOL = Fraction(2, 1000)

TABLE1 = [  # K98 Table 1: order k, steps r, Diff'ty (cont.), Diff'ty (discr.)
    (2, 1, "1.415", "2.0"), (2, 2, "1.651", "2.0"), (2, 8, "1.667", "2.0"),
    (3, 1, "1.678", "2.541"), (3, 2, "2.212", "2.746"), (3, 8, "2.247", "2.804"),
    (4, 1, "1.871", "2.83"), (4, 2, "2.729", "3.39"), (4, 8, "2.785", "3.493"),
    (4, 15, "3.072", "3.52"), (4, 20, "3.2", "3.528"),
]
WRONG = {(4, 15), (4, 20)}  # printed continuous values refuted (tests/test_fourier.py::test_printed_continuous_k4_is_wrong)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("k98")
    bench = ROOT / "reports" / "k98-bench.json"
    if bench.exists():  # the report quotes the recorded benchmark
        (out / "reports").mkdir()
        shutil.copy(bench, out / "reports" / bench.name)
    return out, reproduce("k98", str(out), run_argv)


def k1_row(results, k, r):
    k1 = next(c for c in results if c.id == "K1")
    return next(c for c in k1.checks if c.args[:4] == ["fourier", f"dd-{2 * k}", "--steps", str(r)])


def test_registry_covers_published_md():
    claims = load_registry("k98")
    ids = [c["id"] for c in claims]
    assert ids == [f"K{i}" for i in range(1, 9)]
    assert all(c["where"].startswith("K98") and c["printed"] for c in claims)
    published = ROOT.parent / "shared" / "published.md"
    if published.exists():
        assert re.findall(r"^\| (K\d+) \|", published.read_text(), re.M) == ids
    k1 = claims[0]["check"]
    assert [(c["args"][1], int(c["args"][3])) for c in k1] == [(f"dd-{2 * k}", r) for k, r, _, _ in TABLE1]
    assert [(c["printed_continuous"], c["printed_discrete"]) for c in k1] == [(c, d) for _, _, c, d in TABLE1]


@pytest.mark.slow
@pytest.mark.parametrize("k,r,cont,disc", TABLE1, ids=[f"k{k}-r{r}" for k, r, _, _ in TABLE1])
def test_table1_row(run, k, r, cont, disc):
    # K98 Table 1, k = <k>, r = <r>: each certified value within 0.002 of the print, or the print refuted
    check = k1_row(run[1], k, r)
    assert check.ok, (check.got, check.expect)
    f = check.got["fourier"]
    d, c = f["discrete"], f["continuous"]
    assert f["order"] == 2 * k and f["steps"] == r
    assert abs(Fraction(d["value"]) - Fraction(disc)) <= TOL
    if (k, r) in WRONG:
        assert Fraction(cont) > Fraction(c["upper"]) + TOL and not check.agrees
    else:
        assert abs(Fraction(c["value"]) - Fraction(cont)) <= TOL and check.agrees
    assert Fraction(d["value"]) >= Fraction(c["upper"])  # K2 (K98 §6) on this row
    (path,) = check.certificates
    lines = check_file(path)
    assert lines[-1].startswith(f"claim C^k for every k < {d['value']}")


@pytest.mark.slow
def test_every_check_ok_and_accepted(run):
    results = run[1]
    status = {r.id: r.status for r in results}
    assert [status[i] for i in ("K1", "K2", "K3")] == ["differs, with evidence", "reproduced", "reproduced"]
    assert status["K7"] == status["K8"] == "reproduced"  # issue 4 §5: tests/test_corridor.py, test_bandlimited.py
    for r in results[1:3]:
        for c in r.checks:
            assert c.ok, (r.id, c.label, c.got, c.expect)
            for p in c.certificates:
                assert any(line.startswith("claim C^") for line in check_file(p))


@pytest.mark.slow
def test_report_side_by_side(run):
    md = (run[0] / "reports" / "k98.md").read_text()
    assert md.count("| 4 | `dd-8` | 8 |") == 5 and md.count("**printed value too large**") == 2
    assert "11 − 2 log₂ 17 ≈ 2.8251" in md
    tex = (run[0] / "reports" / "k98.tex").read_text()
    assert tex.isascii() and "\\begin{longtable}" in tex


@pytest.mark.slow
def test_k98_reproduction_is_current(run):
    # `prover reproduce k98` regenerates certificates/k98/ and reports/k98.* exactly
    out = run[0]
    if not (ROOT / "certificates" / "k98").exists():
        pytest.skip("certificates/k98 not generated yet (prover reproduce k98 --out .)")
    new = sorted(p.relative_to(out) for p in (out / "certificates" / "k98").rglob("*") if p.is_file())
    old = sorted(p.relative_to(ROOT) for p in (ROOT / "certificates" / "k98").rglob("*") if p.is_file())
    assert new == old, "run `prover reproduce k98 --out .`: the set of files differs"
    for f in new:
        a, b = (out / f).read_text(), (ROOT / f).read_text()
        if f.suffix == ".json":
            ja, jb = json.loads(a), json.loads(b)
            ja.pop("generator"), jb.pop("generator")
            assert ja == jb, f"{f} is stale"
        else:
            assert a == b, f"{f} is stale"
    for name in ("k98.md", "k98.tex"):
        assert (out / "reports" / name).read_text() == (ROOT / "reports" / name).read_text(), name


@pytest.mark.slow
def test_k98_report_compiles(run, tmp_path):
    import subprocess
    if shutil.which("pdflatex") is None:
        if os.environ.get("PROVER_REQUIRE_PDFLATEX") == "1":
            pytest.fail("pdflatex is required (PROVER_REQUIRE_PDFLATEX=1) but not installed")
        pytest.skip("pdflatex is not installed")
    shutil.copy(run[0] / "reports" / "k98.tex", tmp_path / "k98.tex")
    for png in (run[0] / "reports").glob("*.png"):  # K7/K8 figures (prover/methods/kobbelt/corridor.py, prover/methods/explore/bandlimited.py)
        shutil.copy(png, tmp_path / png.name)
    p = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "k98.tex"],
                       cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stdout[-2000:]
