"""Committed artifacts are current and accepted by the checker."""

import json
import pathlib

import pytest

from prover.check import check_file
from prover.cli.main import main

pytestmark = pytest.mark.slow  # reproductions and every committed certificate: make test-quick leaves them out

ROOT = pathlib.Path(__file__).resolve().parent.parent
COMMITTED = sorted((ROOT / "certificates").rglob("*.json"))


def test_demo_certificate_is_current(tmp_path, capsys):
    # `make demo` regenerates certificates/demo: the committed files must be byte-identical
    # (the JSON up to its `generator` field, which records the library versions).
    assert main(["certify", "four-point", "--smoothness", "0", "--steps", "2", "--out", str(tmp_path)]) == 0
    capsys.readouterr()
    demo = ROOT / "certificates" / "demo"
    for ext in (".md", ".tex"):
        assert (tmp_path / f"four-point-C0-L2{ext}").read_text() == (demo / f"four-point-C0-L2{ext}").read_text()
    new = json.loads((tmp_path / "four-point-C0-L2.json").read_text())
    old = json.loads((demo / "four-point-C0-L2.json").read_text())
    new.pop("generator"), old.pop("generator")
    assert new == old


@pytest.mark.parametrize("path", COMMITTED, ids=[str(p.relative_to(ROOT)) for p in COMMITTED])
def test_committed_certificates_check(path):
    lines = check_file(path)
    assert any(line.startswith(("claim C^", "regularity on", "C^")) for line in lines), lines[:3]


def _same_tree(new_root: pathlib.Path, old_root: pathlib.Path, rel: str):
    """Every file under new_root/rel equals the committed one (JSON up to `generator`)."""
    new_files = sorted(p.relative_to(new_root) for p in (new_root / rel).rglob("*") if p.is_file())
    old_files = sorted(p.relative_to(old_root) for p in (old_root / rel).rglob("*") if p.is_file())
    assert new_files == old_files, "run `make artifacts` and commit: the set of files differs"
    for f in new_files:
        a, b = (new_root / f).read_bytes(), (old_root / f).read_bytes()
        if f.suffix == ".json":
            ja, jb = json.loads(a), json.loads(b)
            ja.pop("generator", None), jb.pop("generator", None)
            assert ja == jb, f"{f} is stale: run `make artifacts`"
        else:
            assert a == b, f"{f} is stale: run `make artifacts`"


def test_dgl88_reproduction_is_current(tmp_path):
    # `prover reproduce dgl88` regenerates certificates/dgl88/ and reports/dgl88.* exactly
    from prover.cli.commands import run_argv
    from prover.workflows.reproduce import reproduce

    results = reproduce("dgl88", str(tmp_path), run_argv)
    assert all(r.status != "REGRESSION" for r in results)
    _same_tree(tmp_path, ROOT, "certificates/dgl88")
    for name in ("dgl88.md", "dgl88.tex", "dgl88-four-point-norms.png"):
        assert (tmp_path / "reports" / name).read_bytes() == (ROOT / "reports" / name).read_bytes(), name


@pytest.mark.parametrize("paper", ["dgl88", "k98", "hids02", "beyond"])
def test_reproduction_report_compiles(paper, tmp_path):
    # every reports/PAPER.tex typesets with the real pdflatex, nothing running into the margin
    import os
    import shutil
    import subprocess

    if shutil.which("pdflatex") is None:
        if os.environ.get("PROVER_REQUIRE_PDFLATEX") == "1":
            pytest.fail("pdflatex is required (PROVER_REQUIRE_PDFLATEX=1) but not installed")
        pytest.skip("pdflatex is not installed (Debian: texlive-latex-base)")
    shutil.copy(ROOT / "reports" / f"{paper}.tex", tmp_path)
    for png in (ROOT / "reports").glob(f"{paper}-*.png"):
        shutil.copy(png, tmp_path)
    p = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", f"{paper}.tex"],
                       cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stdout[-2000:]
    assert "Overfull \\hbox" not in (tmp_path / f"{paper}.log").read_text(errors="replace")


def test_k98_reproduction_is_current(tmp_path):
    # `prover reproduce k98` regenerates certificates/k98/ and reports/k98.* exactly
    import shutil

    from prover.cli.commands import run_argv
    from prover.workflows.reproduce import reproduce

    (tmp_path / "reports").mkdir()
    bench = ROOT / "reports" / "k98-bench.json"  # measured by bench/bench_table1.py, read by the report
    if bench.exists():
        shutil.copy(bench, tmp_path / "reports" / bench.name)
    results = reproduce("k98", str(tmp_path), run_argv)
    assert all(r.status != "REGRESSION" for r in results)
    _same_tree(tmp_path, ROOT, "certificates/k98")
    for name in ("k98.md", "k98.tex"):
        assert (tmp_path / "reports" / name).read_bytes() == (ROOT / "reports" / name).read_bytes(), name


def test_hids02_reproduction_is_current(tmp_path):
    # `prover reproduce hids02` (published.md P4) regenerates certificates/hids02/ and reports/hids02.*
    from prover.cli.commands import run_argv
    from prover.workflows.reproduce import reproduce

    results = reproduce("hids02", str(tmp_path), run_argv)
    assert all(r.status != "REGRESSION" for r in results)
    _same_tree(tmp_path, ROOT, "certificates/hids02")
    for name in ("hids02.md", "hids02.tex"):
        assert (tmp_path / "reports" / name).read_bytes() == (ROOT / "reports" / name).read_bytes(), name


def test_beyond_fast_claims_are_current(tmp_path):
    # `prover reproduce beyond` (published.md P0-P3, P5) takes minutes; CI regenerates the fast
    # claims (CI_CLAIMS: P1 = Hechler-Mößner-Reif 2009, P2 = Daubechies-Lagarias/Rioul 1992)
    # byte for byte, and test_committed_certificates_check verifies every committed one
    from prover.cli.commands import run_argv
    from prover.workflows.reproduce import CI_CLAIMS, load_registry, run_check

    claims = {c["id"]: c for c in load_registry("beyond")}
    for cid in CI_CLAIMS["beyond"]:
        cert_dir = tmp_path / "certificates" / "beyond" / cid
        assert all(run_check(c, str(cert_dir), run_argv).ok for c in claims[cid]["check"]), cid
        _same_tree(tmp_path, ROOT, f"certificates/beyond/{cid}")
    assert (ROOT / "reports" / "beyond.md").exists() and (ROOT / "reports" / "beyond.tex").exists()
