"""The region picture from a checked region certificate and ``prover decide … --plot`` (issue 19 item 6).

Corner cutting S(a, b), DGL88 §5.1: C^1 needs a - b = 1/2 ((5.7)); C^0 is refuted where an
eigenvalue of T_1 = [[a-b, 1-a], [0, b]] (JSR.md §1-2) is >= 1.
The six-point family (issue 19, published.md P7) holds the 4-point scheme on c = 0 (w = -b) and
Weissman's family on b + 3c + 1/16 = 0 (theta = c).
"""

from __future__ import annotations

import copy
import json
from fractions import Fraction
from pathlib import Path

import pytest

from cli_helpers import run_cli
from prover.errors import CheckFailure, InputError
from prover.input.spec import load_scheme
from prover.workflows.region_figure import KnownLine, _verify, known_lines, region_picture_data

PNG = b"\x89PNG\r\n\x1a\n"
ARGS = ["decide", "corner-cutting", "--smoothness", "0", "--window", "a=0,1", "--window", "b=-1/2,1/2",
        "--area-gap", "1/4"]


@pytest.fixture(scope="module")
def pictured(tmp_path_factory):
    out = tmp_path_factory.mktemp("picture")
    code, text, err = run_cli(ARGS + ["--out", out / "c", "--plot", out / "one.png", "--json"])
    assert code == 0, err
    data = json.loads(text)
    return out, data, json.loads(Path(data["certificate"]).read_text())


def test_decide_plot_writes_a_deterministic_png(pictured, tmp_path):
    out, data, cert = pictured
    assert data["plot"] == str(out / "one.png")
    png = (out / "one.png").read_bytes()
    assert png.startswith(PNG) and len(png) > 10_000
    code, text, err = run_cli(ARGS + ["--out", tmp_path / "c", "--plot", tmp_path / "two.png"])
    assert code == 0, err
    assert f"picture: {tmp_path / 'two.png'}" in text
    assert (tmp_path / "two.png").read_bytes() == png  # same input, byte-identical picture


def test_picture_data_is_the_certificate(pictured):
    out, data, cert = pictured
    pic = region_picture_data(cert)
    assert pic["params"] == ["a", "b"]
    assert pic["window"] == [[0, 1], [Fraction(-1, 2), Fraction(1, 2)]]
    for key in ("proved", "refuted", "undecided"):
        assert len(pic[key]) == len(cert["boxes"][key])
    # the boxes tile the window: their exact areas add up to it (1 x 1)
    area = sum((x1 - x0) * (y1 - y0) for k in ("proved", "refuted", "undecided") for x0, x1, y0, y1 in pic[k])
    assert area == 1
    # a = 1/2, b = 1/4 has 1-step norm max{1/4, 3/4} < 1 (DGL88 (5.4)): inside a proved box
    assert any(x0 <= Fraction(1, 2) <= x1 and y0 <= Fraction(1, 4) <= y1 for x0, x1, y0, y1 in pic["proved"])
    labels = [c["label"] for c in pic["curves"]]
    assert "C^1 line a = b + 1/2 (DGL88 (5.7))" in labels
    line = pic["curves"][labels.index("C^1 line a = b + 1/2 (DGL88 (5.7))")]["polylines"]
    assert all(abs(x - y - 0.5) < 1e-9 for poly in line for x, y in poly)
    # the refuted set's boundary: det(I - T_1) = (1 - a + b)(1 - b) with T_1 = [[a-b, 1-a], [0, b]]
    # (eigenvalue a - b = 1 on the line a = b + 1, which crosses this window)
    assert [(s["word"], s["test"]) for s in cert["refuted_sets"]] == [("1", "eigenvalue >= 1")]
    assert "a*b - a - b^2 + 1 = 0" in labels
    edge = pic["curves"][labels.index("a*b - a - b^2 + 1 = 0")]["polylines"]
    assert all(abs((1 - x + y) * (1 - y)) < 1e-2 for poly in edge for x, y in poly)


def test_a_tampered_certificate_is_not_drawn(pictured):
    cert = copy.deepcopy(pictured[2])
    cert["claim"]["areas"]["proved"] = "1"
    with pytest.raises(CheckFailure):
        region_picture_data(cert)


def test_known_lines_are_verified():
    labels = [l for l, _ in known_lines(load_scheme("six-point-family", plane=True))]
    assert labels == ["4-point line c = 0 (w = -b)", "Weissman's line b + 3c + 1/16 = 0 (theta = c)"]
    six = load_scheme("six-point-family", plane=True)
    wrong = KnownLine("c = 0 with w = b", ("c", "0"), "catalog", entry="four-point",
                      entry_param=(Fraction(0), Fraction(1)))  # the 4-point scheme there has w = -b, not b
    from prover.input.grammar import parse_expression
    with pytest.raises(InputError, match="is not the catalog scheme"):
        _verify(six, wrong, parse_expression("c", six.params))
    cc = load_scheme("corner-cutting", plane=True)
    off = KnownLine("a = b", ("a", "b"), "variety", smoothness=1)  # the C^1 variety is a = b + 1/2
    with pytest.raises(InputError, match="is not the variety"):
        _verify(cc, off, parse_expression("a - b", cc.params))


def test_plot_outside_a_region_run_is_a_clean_error(tmp_path):
    for args, png in ((["decide", "four-point", "--smoothness", "1"], tmp_path / "x.png"),      # one parameter
                      (["decide", "corner-cutting", "--smoothness", "1"], tmp_path / "x.png"),  # C^1 on a line only
                      (ARGS + ["--out", tmp_path / "c"], tmp_path / "no" / "x.png")):         # no such directory
        code, text, err = run_cli(args + ["--plot", png])
        assert code == 2 and err.count("\n") == 1 and "Traceback" not in err, (args, err)
        assert not png.exists() and not (tmp_path / "c").exists()
    code, text, err = run_cli(ARGS + ["--out", tmp_path / "d", "--plot", tmp_path / "x.svg"])
    assert code == 2 and ".png" in err and not (tmp_path / "d").exists()
