"""Committed artifacts are current and accepted by the checker."""

import json
import pathlib

import pytest

from prover.check import check_file
from prover.cli import main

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
    assert check_file(path)[-1].startswith("claim C^")
