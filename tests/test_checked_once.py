"""A region certificate is checked once per command (issue 19 item 6: ``decide … --plot`` checked it
three times, 7.3 s each at area gap 1/100), and what is drawn or rendered is still checked data.

Corner cutting S(a, b), DGL88 §5.1: C^0 on a window of boxes; C^1 only on a - b = 1/2 ((5.7)).
"""

from __future__ import annotations

import copy
import json
from pathlib import Path

import pytest

from cli_helpers import run_cli
from prover.check import kinds
from prover.check.accepted import Accepted, accept, accepted
from prover.check.region import FORMAT
from prover.errors import CheckFailure
from prover.render.region import region_markdown
from prover.workflows.region_figure import region_picture_data

ARGS = ["--window", "a=0,1", "--window", "b=-1/2,1/2", "--area-gap", "1/4"]


@pytest.fixture
def region_checks(monkeypatch):
    """Counts the runs of the region checker's walker (every route to it passes kinds.FORMATS)."""
    calls = []
    fmt = kinds.FORMATS[FORMAT]

    def counted(cert, version, k):
        calls.append(1)
        return fmt.walker(cert, version, k)

    monkeypatch.setitem(kinds.FORMATS, FORMAT, fmt._replace(walker=counted))
    return calls


def test_decide_plot_checks_the_region_once(tmp_path, region_checks):
    code, text, err = run_cli(["decide", "corner-cutting", "--smoothness", "0", *ARGS, "--out", tmp_path,
                               "--plot", tmp_path / "r.png"])
    assert code == 0, err
    assert len(region_checks) == 1  # the certificate (json, md) and the picture: one check
    assert (tmp_path / "r.png").read_bytes().startswith(b"\x89PNG")
    assert (tmp_path / "corner-cutting-C0-region.md").exists()


def test_plane_report_checks_the_region_once(tmp_path, region_checks):
    code, text, err = run_cli(["report", "corner-cutting", "--max-smoothness", "1", *ARGS, "--out", tmp_path])
    assert code == 0, err
    assert "C^0 region, C^1 curve" in text
    assert len(region_checks) == 1  # decided, drawn, rendered and the file read back: one check


def test_accepted_is_a_checked_copy(tmp_path):
    code, text, err = run_cli(["decide", "corner-cutting", "--smoothness", "0", *ARGS, "--out", tmp_path, "--json"])
    assert code == 0, err
    cert = json.loads(Path(json.loads(text)["certificate"]).read_text())
    ok = accept(cert)
    assert accepted(ok) is ok and ok.cert == cert and ok.lines
    cert["claim"]["areas"]["proved"] = "1"       # the caller's dict changes after the check ...
    assert ok.cert["claim"]["areas"]["proved"] != "1"   # ... the checked copy does not
    with pytest.raises(CheckFailure):            # a plain dict is checked: the tampered area is rejected
        region_markdown(cert)
    with pytest.raises(CheckFailure):
        region_picture_data(copy.deepcopy(cert))
    with pytest.raises(TypeError):               # only accept() makes one
        Accepted(object(), cert, [])
    assert region_markdown(ok).startswith("# C^0 of corner-cutting")
