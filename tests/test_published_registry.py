"""The published-claims registry (prover/published/dgl88.toml): every check gives
the exact result the registry records (sources: the `where` of each claim)."""

import re
from pathlib import Path

import pytest

from prover.cli.commands import run_argv
from prover.workflows.reproduce import load_registry, run_check

CLAIMS = load_registry("dgl88")
CHECKS = [(c["id"], k, chk) for c in CLAIMS for k, chk in enumerate(c.get("check", []))]


def test_registry_covers_published_md():
    # every D-claim of shared/published.md has an entry, with its source
    ids = [c["id"] for c in CLAIMS]
    assert ids == [f"D{i}" for i in range(1, 13)]
    assert all(c["where"].startswith("DGL88") and c["printed"] for c in CLAIMS)
    published = Path(__file__).resolve().parents[2] / "shared" / "published.md"
    if published.exists():
        listed = re.findall(r"^\| (D\d+) \|", published.read_text(), re.M)
        assert listed == ids


@pytest.mark.parametrize("cid,k,check", CHECKS, ids=[f"{cid}-{k}" for cid, k, _ in CHECKS])
def test_registry_check(cid, k, check, tmp_path):
    result = run_check(check, str(tmp_path), run_argv)
    assert result.ok, (cid, k, result.got, result.expect)
    for path in result.certificates:
        from prover.check import check_file
        # a claim line (one-parameter certificates) or the variety's "C^l is refuted off/everywhere"
        assert any(line.startswith(("claim C^", "C^")) for line in check_file(path))
