"""``prover report`` on a scheme with two free parameters (issue 19 item 6).

Corner cutting S(a, b), DGL88 §5.1: the sum rules of C^0 hold on the whole plane (a region of
boxes); C^1 needs a - b = 1/2 ((5.7)) and there holds exactly for 0 < b < 1/2 ((5.8)-(5.9));
C^2 needs moreover a = 3/4, b = 1/4 — Chaikin's scheme, the quadratic B-spline, which is C^1 and
not C^2.
"""

from __future__ import annotations

import json

from cli_helpers import run_cli
from prover.check import check_certificate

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
    code, text, err = run_cli(ARGS + ["--out", tmp_path / "two"])
    assert code == 0, err
    assert _files(tmp_path / "two") == files  # deterministic: every file byte-identical


def test_plane_report_bad_input(tmp_path):
    code, text, err = run_cli(["report", "corner-cutting", "--param-range=0,1", "--out", tmp_path / "x"])
    assert code == 2 and "--window" in err and err.count("\n") == 1
    code, text, err = run_cli(["report", "four-point", "--param-range=0,1/8", "--window", "w=0,1",
                               "--out", tmp_path / "x"])
    assert code == 2 and "two free parameters" in err and err.count("\n") == 1
    code, text, err = run_cli(ARGS[:2] + ["--window", "a=0,1", "--out", tmp_path / "x"])
    assert code == 2 and "missing b" in err
    assert not (tmp_path / "x").exists()
