"""Two free parameters: ``prover decide`` finds the curve of the sum rules and decides on it.

DGL88 §5.1, corner cutting S(α, β) ((5.1)–(5.9)): f_{2i} = a f_i + (1-a) f_{i+1},
f_{2i+1} = b f_i + (1-b) f_{i+1}; C^1 needs (1+z)^2 | α, i.e. a = b + 1/2 ((5.7), (5.8)),
and there it is C^1 exactly for 0 < b < 1/2 (5.9).
"""

from __future__ import annotations

import copy
import json
from fractions import Fraction
from pathlib import Path

import pytest

from cli_helpers import run_cli
from prover.algebra.variety import sum_rule_variety
from prover.check import check_certificate
from prover.errors import CheckFailure
from prover.input.grammar import format_expression
from prover.input.spec import PlaneSpec, load_scheme


@pytest.fixture(scope="module")
def corner(tmp_path_factory):
    out = tmp_path_factory.mktemp("corner")
    code, text, err = run_cli(["decide", "corner-cutting", "--smoothness", "1", "--out", out, "--json"])
    assert code == 0, err
    return out, json.loads(text)


def test_variety_of_corner_cutting():
    spec = load_scheme("corner-cutting", plane=True)
    assert isinstance(spec, PlaneSpec) and spec.params == ("a", "b")
    # C^0: alpha(1) = 2 and (1+z) | alpha hold for all a, b (DGL88 (5.2))
    assert sum_rule_variety(spec.mask, spec.params, 2, 0).status == "identically"
    # C^1: (1+z)^2 | alpha exactly on a = b + 1/2 (DGL88 (5.7), (5.8))
    v = sum_rule_variety(spec.mask, spec.params, 2, 1)
    assert (v.status, format_expression(v.f), v.solved_for, format_expression(v.solution)) == \
        ("curve", "-1/2 + a - b", "a", "1/2 + b")
    # C^2: (1+z)^3 | alpha only at Chaikin's a = 3/4, b = 1/4 (DGL88 (2.3)); C^3: nowhere
    v2 = sum_rule_variety(spec.mask, spec.params, 2, 2)
    assert (v2.status, v2.point) == ("point", (Fraction(3, 4), Fraction(1, 4)))
    assert sum_rule_variety(spec.mask, spec.params, 2, 3).status == "nowhere"


def test_decide_corner_cutting_c1_on_the_line(corner):
    out, data = corner
    assert data["curve"] == {"equation": "a - b - 1/2 = 0", "solved_for": "a", "substitution": "a = 1/2 + b"}
    on = data["on_curve"]
    # DGL88 (5.9): C^1 exactly for 0 < b < 1/2 on a = b + 1/2; both ends refuted
    cert = json.loads(Path(data["certificates"][1]).read_text())
    assert on["certificate"] == data["certificates"][1]
    region = cert["claim"]["region"]
    assert [(r["lower"]["isolating"], r["upper"]["isolating"]) for r in region] == [(["0", "0"], ["1/2", "1/2"])]
    ends = [(r["lower"] and r["lower"]["isolating"], r["lower_closed"], r["upper"] and r["upper"]["isolating"],
             r["upper_closed"]) for r in cert["claim"]["refuted"]]
    assert ends == [(None, False, ["0", "0"], True), (["1/2", "1/2"], True, None, False)]  # b <= 0, b >= 1/2
    assert cert["claim"]["undecided"] == []
    assert cert["scheme"]["substitutions"] == [["a", "1/2 + b"]]
    variety = json.loads(Path(data["certificates"][0]).read_text())
    assert variety["on_curve"]["certificate"] == Path(data["certificates"][1]).name
    for path in data["certificates"]:
        code, text, err = run_cli(["check", path])
        assert code == 0 and "ACCEPTED" in text, err
    md = Path(data["certificates"][0]).with_suffix(".md").read_text()
    assert "a - b - \\frac{1}{2} = 0" in md and variety["on_curve"]["certificate"] in md


def test_decide_text(tmp_path):
    code, text, err = run_cli(["decide", "corner-cutting", "--smoothness", "1", "--out", tmp_path])
    assert code == 0, err
    assert text.startswith("corner-cutting: C^1 only on the line a - b - 1/2 = 0 (the sum rules fail off it")
    assert "proved: 0 < b < 1/2" in text and "undecided: nowhere" in text


def _tampered(corner, change):
    cert = json.loads(Path(corner[1]["certificates"][0]).read_text())
    check_certificate(cert)  # the original is accepted
    bad = copy.deepcopy(cert)
    change(bad)
    with pytest.raises(CheckFailure) as e:
        check_certificate(bad)
    return str(e.value)


def test_variety_certificate_rejects_another_curve(corner):
    def change(c):
        c["claim"]["curve"]["polynomial"] = "a - b - 1/3"
        c["claim"]["curve"]["substitution"] = "1/3 + b"
    assert "not a rational multiple" in _tampered(corner, change)


def test_variety_certificate_rejects_a_wrong_substitution(corner):
    def change(c):
        c["claim"]["curve"]["substitution"] = "1/3 + b"
    assert "does not solve" in _tampered(corner, change)


def test_variety_certificate_rejects_a_non_solvable_parameter(corner):
    def change(c):
        c["claim"]["curve"]["polynomial"] = "2*a - 2*b - 1"
        c["claim"]["curve"]["solved_for"] = "z"
    assert "claim.curve.solved_for" in _tampered(corner, change)


def test_variety_certificate_rejects_another_scheme(corner):
    def change(c):  # a file scheme (digest right) whose C^1 conditions are not multiples of a - b - 1/2
        c["scheme"].update(source="file:x.toml", name="x", even=["a", "1-a"], odd=["b", "1-b-a^2"])
        from prover.check.scheme import scheme_digest
        c["scheme"]["digest"] = scheme_digest({"even": ["a", "1-a"], "odd": ["b", "1-b-a^2"]})
    assert "not a rational multiple" in _tampered(corner, change)


def test_variety_certificate_rejects_changed_coefficients(corner):
    def change(c):
        c["scheme"]["odd"] = ["b", "1 - 2*b"]
    assert "differ from the catalog" in _tampered(corner, change)


def test_smoothness_zero_is_a_plane_region(tmp_path):
    # C^0 of corner cutting: consistency holds identically in (a, b) (DGL88 (5.2)): a 2-D region,
    # covered by boxes (tests/test_region.py has the details)
    code, out, err = run_cli(["decide", "corner-cutting", "--smoothness", "0", "--area-gap", "1/5",
                              "--out", tmp_path])
    assert code == 0, err
    assert out.startswith("corner-cutting: C^0 on the window") and (tmp_path / "corner-cutting-C0-region.json").exists()


def test_c2_of_corner_cutting_lives_only_at_chaikin(tmp_path):
    # (1+z)^3 | α holds only at a = 3/4, b = 1/4 (DGL88 (5.1)–(5.7) with one more sum rule): the
    # Chaikin scheme, whose ΔD²S has a one-coefficient symbol and which is C¹ but not C²
    # (DGL88 §5.1; the spectral condition, Corollary 3.3, refutes it)
    code, text, err = run_cli(["decide", "corner-cutting", "--smoothness", "2", "--out", tmp_path, "--json"])
    assert code == 0, err
    data = json.loads(text)
    assert data["point"] == {"a": "3/4", "b": "1/4"}
    assert data["at_point"]["proved"] == [] and data["at_point"]["refuted"][0]["condition"] == "spectral"
    variety = json.loads(Path(data["certificates"][0]).read_text())
    assert variety["claim"]["point"]["at"] == ["3/4", "1/4"]
    code, out, _ = run_cli(["check", data["certificates"][0]])
    assert code == 0 and "C^2 is refuted off the point a = 3/4, b = 1/4" in out and "at the point:" in out


def test_c3_of_corner_cutting_is_nowhere(tmp_path):
    code, text, err = run_cli(["decide", "corner-cutting", "--smoothness", "3", "--out", tmp_path])
    assert code == 0, err
    assert text.startswith("corner-cutting: C^3 nowhere in the plane")
    (path,) = tmp_path.glob("*variety.json")
    code, out, _ = run_cli(["check", path])
    assert code == 0 and "C^3 is refuted everywhere in the plane" in out


def test_c4_of_the_six_point_family_lives_only_at_dd6(tmp_path):
    # σ^5 | α forces σ^6 | α for a symmetric interpolatory rule: only the DD 6-point scheme
    # (−25/256, 3/256) (published.md P7); its Hölder regularity is log2(64/9) < 3 (P2), so C^4 fails there
    code, text, err = run_cli(["decide", "six-point-family", "--smoothness", "4", "--out", tmp_path, "--json"])
    assert code == 0, err
    data = json.loads(text)
    assert data["point"] == {"b": "-25/256", "c": "3/256"}
    assert data["at_point"]["proved"] == [] and data["at_point"]["refuted"]


def _plane_cert(tmp_path, l):
    run_cli(["decide", "corner-cutting", "--smoothness", str(l), "--out", tmp_path])
    (path,) = tmp_path.glob(f"*C{l}-variety.json")
    return path, json.loads(path.read_text())


@pytest.mark.parametrize("l, change, message", [
    (2, lambda c: c["claim"]["point"].update(at=["1/2", "1/4"]), "claim.point.cofactors[0]"),
    (2, lambda c: c["claim"]["point"]["cofactors"][1].__setitem__(2, "1/3"), "claim.point.cofactors[1]"),
    (2, lambda c: c["claim"]["point"]["cofactors"].pop(), "two lists"),
    (3, lambda c: c["claim"]["nowhere"]["cofactors"].__setitem__(2, "2"), "do not combine the conditions of C^3 to 1"),
    (3, lambda c: c["claim"].update(smoothness=2), "must be a list of 4 rationals"),
    (3, lambda c: c.update(version=1), "no longer accepted"),
])
def test_point_and_nowhere_tampered(tmp_path, l, change, message):
    _, cert = _plane_cert(tmp_path, l)
    check_certificate(cert)
    change(cert)
    with pytest.raises(CheckFailure) as e:
        check_certificate(cert)
    assert message in str(e.value)


def test_point_link_must_be_the_point(tmp_path):
    path, cert = _plane_cert(tmp_path, 2)
    link = tmp_path / cert["at_point"]["certificate"]
    code, _, err = run_cli(["decide", "corner-cutting", "--set", "a=3/4", "--set", "b=1/5", "--smoothness", "2",
                            "--out", tmp_path / "other"])
    assert code == 0, err
    (other,) = (tmp_path / "other").glob("*.json")
    link.write_bytes(other.read_bytes())
    code, out, _ = run_cli(["check", path])
    assert code == 1 and "at_point.certificate" in out and "is not the C^2 certificate" in out


def test_curve_not_parametrised(tmp_path):
    # odd = (b, 1 - b - a^2 + ...): the C^1 condition 1 - 2a + 2b - ... is quadratic in both
    toml = tmp_path / "q.toml"
    toml.write_text('name = "q"\nparams = ["a", "b"]\neven = ["a", "1-a"]\nodd = ["b+a^2-b^2", "1-b-a^2+b^2"]\n')
    code, _, err = run_cli(["decide", toml, "--smoothness", "1", "--out", tmp_path / "o"])
    assert code == 2 and "cannot parametrise the variety" in err
    assert not (tmp_path / "o").exists()


def test_other_commands_keep_their_error():
    code, _, err = run_cli(["certify", "corner-cutting", "--smoothness", "1", "--steps", "1"])
    assert code == 2 and "fix all but one with --set NAME=EXPR (2-D regions are not supported yet)" in err


TERNARY = ('name = "tern3"\nparams = ["u", "v"]\narity = 3\n'
           # alpha = sigma_3(z) beta(z), beta = (u, v, 1/3, 2/3-u-v): sigma_3 | beta exactly when v = 1/3
           'mask = ["u", "u+v", "u+v+1/3", "1-u", "1-u-v", "2/3-u-v"]\noffset = -3\n')


def test_ternary_file_scheme_on_a_line(tmp_path):
    toml = tmp_path / "tern3.toml"
    toml.write_text(TERNARY)
    runs = []
    for d in ("o1", "o2"):
        code, text, err = run_cli(["decide", toml, "--smoothness", "1", "--out", tmp_path / d, "--json"])
        assert code == 0, err
        runs.append(json.loads(text))
    assert runs[0]["curve"] == {"equation": "v - 1/3 = 0", "solved_for": "v", "substitution": "v = 1/3"}
    texts = [Path(r["certificates"][0]).read_bytes() for r in runs]
    assert texts[0] == texts[1]  # deterministic
    cert = json.loads(texts[0])
    assert cert["scheme"]["arity"] == 3 and cert["scheme"]["rules"][0] == ["1 - u", "u"]  # r_e[j] = alpha_{e-3j}
    check_certificate(cert)
    bad = copy.deepcopy(cert)
    bad["scheme"]["rules"][0] = ["1 - u", "2*u"]
    with pytest.raises(CheckFailure, match="scheme.digest"):
        check_certificate(bad)


def test_check_file_verifies_the_linked_certificate(tmp_path):
    code, text, err = run_cli(["decide", "corner-cutting", "--smoothness", "1", "--out", tmp_path, "--json"])
    assert code == 0, err
    variety, on_curve = map(Path, json.loads(text)["certificates"])
    code, out, _ = run_cli(["check", variety])
    assert code == 0 and "the scheme restricted to a = 1/2 + b" in out
    # another one-parameter certificate under the link's name: a = 1/2 (b free), not the curve
    code, _, err = run_cli(["decide", "corner-cutting", "--smoothness", "1", "--set", "a=1/2", "--out", tmp_path / "x"])
    assert code == 0, err
    other = next((tmp_path / "x").glob("*.json"))
    on_curve.write_bytes(other.read_bytes())
    code, out, _ = run_cli(["check", variety])
    assert code == 1 and "on_curve.certificate" in out and "is not the C^1 certificate" in out
    on_curve.unlink()
    code, out, _ = run_cli(["check", variety])
    assert code == 1 and "on_curve.certificate" in out and "cannot read" in out


# -- the six-point family (issue 19): C^2 lives on Weissman's line ------------------------------

def test_variety_of_the_six_point_family():
    # f_{2i+1} = c(f_{i-2}+f_{i+3}) + b(f_{i-1}+f_{i+2}) + (1/2-b-c)(f_i+f_{i+1}): symmetric and interpolatory,
    # so (1+z)^2 divides alpha for all b, c (C^1 is a 2-D question); (1+z)^3 (for C^2) only on the line
    # b + 3c + 1/16 = 0, which is Weissman's family (theta = c) and holds the 4-point scheme at w = 1/16
    # (b = -1/16, c = 0) and DD 6-point (b = -25/256, c = 3/256)
    spec = load_scheme("six-point-family", plane=True)
    assert spec.params == ("b", "c")
    assert sum_rule_variety(spec.mask, spec.params, 2, 1).status == "identically"
    v = sum_rule_variety(spec.mask, spec.params, 2, 2)
    assert (v.status, format_expression(v.f), v.solved_for, format_expression(v.solution)) == \
        ("curve", "1/16 + b + 3*c", "b", "-1/16 - 3*c")


@pytest.mark.slow
def test_six_point_family_c2_slice_is_weissman(tmp_path):
    # the slice of the six-point family on its C^2 line is Weissman's family (catalog six-point, theta = c):
    # the two decisions on 0 < c < 1/20 must have the same proved and refuted ends (P5 of beyond.toml:
    # C^2 proved to 0.0406634, refuted from 0.0447159)
    args = ["--smoothness", "2", "--param-range=0,1/20", "--gap", "1/100", "--json"]
    code, text, err = run_cli(["decide", "six-point-family", *args, "--out", tmp_path / "plane"])
    assert code == 0, err
    plane = json.loads(text)
    assert plane["curve"]["substitution"] == "b = -1/16 - 3*c"
    code, text, err = run_cli(["decide", "six-point", *args, "--out", tmp_path / "line"])
    assert code == 0, err
    line = json.loads(text)
    ends = lambda j: ([(iv["lower"]["minpoly"], iv["upper"]["minpoly"]) for iv in j["proved"]],  # noqa: E731
                      [(p["lower"]["minpoly"], p["condition"]) for p in j["refuted"]])
    assert ends(plane["on_curve"]) == ends(line)
    assert abs(float(plane["on_curve"]["proved"][0]["upper"]["decimal"]) - 0.0406634) < 1e-7
    for cert in plane["certificates"]:
        assert run_cli(["check", cert])[0] == 0
