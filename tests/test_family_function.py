"""The exact joint spectral radius of a one-parameter matrix family per piece (issue 18, item 5 with a
parameter): prover/methods/jsr/family_function.py, prover/certificates/jsr_range.py, prover/check/jsr_range.py,
``prover jsr FILE.toml --param-range``."""

import copy
import json
from pathlib import Path

import pytest

from prover.check import check_certificate
from tests.check_helpers import rejects
from tests.cli_helpers import run_cli

# the matrices T_0, T_1 of ΔDS of the 4-point scheme (DGL88 (2.1) with DS, JSR.md §1): for 0 < w < 1/16 the
# joint spectral radius is the leading root of x^2 - x + 4w (rho(T_0) = rho(T_1); tests/test_holder_function.py)
FAMILY = '''name = "four-point-DDS"
params = ["w"]
matrices = [[["-2*w", "0", "0", "0"], ["1 - 4*w", "4*w", "-2*w", "0"], ["-2*w", "4*w", "1 - 4*w", "4*w"],
             ["0", "0", "-2*w", "4*w"]],
            [["4*w", "-2*w", "0", "0"], ["4*w", "1 - 4*w", "4*w", "-2*w"], ["0", "-2*w", "4*w", "1 - 4*w"],
             ["0", "0", "0", "-2*w"]]]
'''


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("jsr-range")
    (tmp / "f.toml").write_text(FAMILY, encoding="utf-8")
    code, out, err = run_cli(["jsr", str(tmp / "f.toml"), "--param-range", "1/40,1/20", "--json", "--out", str(tmp)])
    assert code == 0, err
    j = json.loads(out)
    return tmp, j, json.loads(Path(j["certificate"]).read_text(encoding="utf-8"))


def test_the_jsr_function(run):
    tmp, j, cert = run
    check_certificate(cert)
    (f,) = j["functions"]
    assert f["product"] in ("0", "1") and f["curve"] == "x^2 - x + 4*w"
    assert (f["lower_end"], f["upper_end"]) == ("1/40", "1/20")
    # at w = 3/64 the root is 3/4; `prover jsr --set w=3/64` finds it exactly at the value
    assert float(f["lower"]) <= 0.75 <= float(f["upper"])
    code, out, err = run_cli(["jsr", str(tmp / "f.toml"), "--set", "w=3/64", "--json", "--out", str(tmp)])
    assert code == 0, err
    assert json.loads(out)["exact"] == "3/4"


def test_the_markdown_shows_the_checked_curve(run):
    tmp, j, cert = run
    md = Path(j["certificate"]).with_suffix(".md").read_text(encoding="utf-8")
    assert "x^2 - x + 4*w = 0" in md and "A_0(w) = [-2*w, 0, 0, 0;" in md


def test_rejects_tampering(run):
    _, _, cert = run
    c = copy.deepcopy(cert)
    c["claim"]["pieces"][0]["product"] = "01"
    rejects(c, "is not the first start product")
    c = copy.deepcopy(cert)
    c["claim"]["scale"] = "4"  # F no longer divides the characteristic polynomial of A_0/4
    rejects(c, "F does not divide")
    c = copy.deepcopy(cert)
    c["matrices"][0][0][0] = ["0", "-3"]  # an entry of A_0: its identities or its containments fail
    rejects(c, "evidence[0] (jsr-curve)")
    c = copy.deepcopy(cert)
    c["claim"]["pieces"][0]["upper_end"] = "1/16"
    c["claim"]["param_range"][1] = "1/16"
    rejects(c, "is not the range")
    c = copy.deepcopy(cert)
    c["claim"]["pieces"][0]["lower"] = "0.8"
    rejects(c, "is not below")


def test_bad_input(tmp_path):
    (tmp_path / "c.toml").write_text('matrices = [[["1/2"]]]\n', encoding="utf-8")
    code, out, err = run_cli(["jsr", str(tmp_path / "c.toml"), "--param-range", "0,1", "--out", str(tmp_path)])
    assert code == 2 and "needs one declared parameter" in err
