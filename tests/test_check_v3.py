"""What format version 3 (and the Fourier formats' version 2) adds to the checker: every shown
closed form, statement, theorem, scheme name and source is verified; duplicate keys and unknown
kinds are rejected by name.  Each tampering makes `prover check` exit 1 naming the field."""

import copy
import json

import pytest
from flint import fmpq, fmpq_poly, fmpz_poly

from prover.certificates.dgl import build_certificate, dumps, refuted_json
from prover.check import check_certificate
from prover.check.algebraic import Alg
from prover.check.algebraic_json import closed_form
from prover.check.conditions import CONDITIONS, statement
from prover.check.scheme import check_scheme
from prover.cli.main import main
from prover.errors import CheckFailure
from prover.exact.algebraic import real_roots
from prover.exact.lineset import Piece
from prover.input.spec import load_scheme
from prover.methods import registry
from prover.methods.dgl.smoothness import Refuted, analyse_smoothness
from prover.certificates.common import scheme_json


def certificate(name, sets, l, L):
    spec = load_scheme(name, sets)
    return json.loads(dumps(build_certificate(spec, analyse_smoothness(spec.scheme, l, L))))


@pytest.fixture(scope="module")
def demo():
    return certificate("four-point", [], 0, 2)  # DGL88 (5.18)


def exit_code(cert, tmp_path, capsys, text=None):
    path = tmp_path / "c.json"
    path.write_text(text if text is not None else dumps(cert))
    code = main(["check", "--quiet", str(path)])
    return code, capsys.readouterr().out


def rejected(cert, tmp_path, capsys, needle, text=None):
    code, out = exit_code(cert, tmp_path, capsys, text)
    assert code == 1 and "REJECTED" in out and needle in out, out
    return out


# ------------------------------------------------------------------ tamperings that must exit 1
def test_demo_is_accepted(demo, tmp_path, capsys):
    assert exit_code(demo, tmp_path, capsys)[0] == 0


def test_tampered_latex(demo, tmp_path, capsys):
    # the upper end (-1+√17)/8 of DGL88 (5.18) written as the ΔS-only end (-1+√13)/8
    bad = copy.deepcopy(demo)
    assert bad["claim"]["region"][0]["upper"]["latex"] == "\\frac{-1 + \\sqrt{17}}{8}"
    bad["claim"]["region"][0]["upper"]["latex"] = "\\frac{-1+\\sqrt{13}}{8}"
    out = rejected(bad, tmp_path, capsys, "claim.region[0].upper.latex")
    assert "\\\\frac{-1 + \\\\sqrt{17}}{8}" in out  # the checker's own closed form is named


def test_tampered_statement_and_theorem(demo, tmp_path, capsys):
    bad = copy.deepcopy(demo)
    bad["claim"]["refuted"][0]["statement"] = "rho(C_0) < 2"
    rejected(bad, tmp_path, capsys, "claim.refuted[0].statement")
    bad = copy.deepcopy(demo)
    bad["claim"]["refuted"][1]["theorem"] = "DGL88 Theorem 9.9"
    rejected(bad, tmp_path, capsys, "claim.refuted[1].theorem")
    bad = copy.deepcopy(demo)
    bad["claim"]["refuted"][1]["condition"] = "positivity"
    rejected(bad, tmp_path, capsys, "unknown necessary condition 'positivity'")


def test_tampered_name(demo, tmp_path, capsys):
    bad = copy.deepcopy(demo)
    bad["scheme"]["name"] = "six-point"
    rejected(bad, tmp_path, capsys, "scheme.name: 'six-point' is not the catalog name 'four-point'")


def test_tampered_source(demo, tmp_path, capsys):
    bad = copy.deepcopy(demo)
    bad["scheme"]["source"] = "four-point.toml"
    rejected(bad, tmp_path, capsys, "scheme.source")
    bad["scheme"]["source"] = "catalog:dd-4"
    rejected(bad, tmp_path, capsys, "scheme.name: 'four-point' is not the catalog name 'dd-4'")


def test_duplicate_claim_key(demo, tmp_path, capsys):
    # a second, different claim before the real one: json keeps the last, a reader keeping the first
    # would show the other
    text = dumps(demo)
    i = text.index('\n "claim"')
    text = text[:i] + '\n "claim": {"smoothness": 5},' + text[i:]
    assert json.loads(text)["claim"] == demo["claim"]
    rejected(demo, tmp_path, capsys, "top level: duplicate key 'claim'", text=text)
    nested = text.replace('"max_steps": false', '"max_steps": false, "max_steps": true', 1)
    rejected(demo, tmp_path, capsys, "duplicate key", text=nested)


def test_unknown_kind_and_format_by_name(demo):
    bad = copy.deepcopy(demo)
    bad["evidence"][0]["kind"] = "foo"
    with pytest.raises(CheckFailure, match="evidence.0..kind: unknown evidence kind 'foo'"):
        check_certificate(bad)
    with pytest.raises(CheckFailure, match="unknown certificate format 'foo'"):
        check_certificate(dict(demo, format="foo"))


@pytest.mark.parametrize("fmt, shown", [({"a": [1]}, "a JSON object, not a string"),
                                        (["prover-certificate"], "a JSON array, not a string"), (3, "3")])
def test_non_string_format_rejected_in_one_line(demo, tmp_path, capsys, fmt, shown):
    # issue 17: a dict format ended in "TypeError: unhashable type: 'dict'"
    path = tmp_path / "c.json"
    path.write_text(json.dumps(dict(demo, format=fmt)))
    assert main(["check", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.strip().splitlines() == [f"prover: error: {path} is not a certificate of a known format "
                                        "(prover-certificate, prover-fourier-certificate, prover-fourier-range-certificate, "
                                        "prover-regularity-certificate, prover-properties-certificate, "
                                        "prover-variety-certificate, prover-jsr-certificate, prover-jsr-range-certificate, "
                                        "prover-region-certificate); "
                                        f"format is {shown}"]
    with pytest.raises(CheckFailure, match="format"):
        check_certificate(dict(demo, format=fmt))


# ---------------------------------------------------------------------- scheme identity
FAKE_FOUR_POINT = ('name = "four-point"\nparams = ["w"]\neven = ["0", "1", "0", "0"]\n'
                   'odd = ["-w", "1/2+2*w", "1/2", "-w"]\n')


def test_file_scheme_named_like_a_catalog_scheme(tmp_path, capsys):
    # a user's scheme called four-point with other coefficients: fine as a file scheme, shown as one ...
    f = tmp_path / "mine.toml"
    f.write_text(FAKE_FOUR_POINT)
    spec = load_scheme(str(f))
    cert = json.loads(dumps(build_certificate(spec, analyse_smoothness(spec.scheme, 0, 1))))
    assert cert["scheme"]["source"] == f"file:{f}" and cert["scheme"]["digest"].startswith("sha256:")
    assert exit_code(cert, tmp_path, capsys)[0] == 0
    # ... but it may not claim to be the catalog's
    bad = copy.deepcopy(cert)
    bad["scheme"]["source"] = "catalog:four-point"
    rejected(bad, tmp_path, capsys, "scheme.digest: a catalog scheme has no digest")
    del bad["scheme"]["digest"]
    rejected(bad, tmp_path, capsys, "scheme.even/odd: differ from the catalog's four-point")
    # and its digest binds its coefficients
    bad = copy.deepcopy(cert)
    bad["scheme"]["odd"][2] = "1/2 + w"
    rejected(bad, tmp_path, capsys, "scheme.digest")
    bad = copy.deepcopy(cert)
    del bad["scheme"]["digest"]
    rejected(bad, tmp_path, capsys, "missing field 'digest'")


def test_edited_substitution(tmp_path, capsys):
    # DGL88 (5.9): corner cutting with a = 1/2 + b; the substitution is re-applied to the catalog's rules
    cert = certificate("corner-cutting", ["a=1/2+b"], 1, 1)
    assert cert["scheme"]["substitutions"] == [["a", "1/2 + b"]]
    assert exit_code(cert, tmp_path, capsys)[0] == 0
    for subs, needle in [([["a", "1/2 - b"]], "scheme.even/odd: differ from the catalog's corner-cutting"),
                         ([["a", "1/2 + b"], ["b", "1/4"]], "scheme.params"),
                         ([["c", "1/2 + b"]], "scheme.substitutions"),
                         ([["a", "1/2 + c"]], "scheme.substitutions[0][1]")]:
        bad = copy.deepcopy(cert)
        bad["scheme"]["substitutions"] = subs
        rejected(bad, tmp_path, capsys, needle)
    bad = copy.deepcopy(cert)
    bad["scheme"]["declared_params"] = ["b", "a"]
    rejected(bad, tmp_path, capsys, "scheme.declared_params")


@pytest.mark.parametrize("name,sets", [
    ("four-point", []), ("four-point", ["w=1/16"]), ("integrated-four-point", []), ("linear", []),
    ("chaikin", []), ("corner-cutting", ["a=3/4"]), ("corner-cutting", ["b=1/4"]),
    ("corner-cutting", ["a=3/4", "b=1/4"]), ("corner-cutting", ["a=1/2+b"]), ("corner-cutting", ["b=a-1/2"]),
    ("corner-cutting", ["a=1", "b=0"]),                          # b_0 = 0: normalised by a shift
    ("bspline-1", []), ("bspline-3", []), ("bspline-8", []), ("dd-2", []), ("dd-4", []), ("dd-10", []),
])
def test_the_two_catalogs_agree(name, sets):
    # the checker's own catalog (prover/check/catalog.py) against prover.input.catalog
    check_scheme({"scheme": scheme_json(load_scheme(name, sets))})


@pytest.mark.parametrize("name,sets", [("k98-implicit", []), ("k98-implicit", ["a=-1/20"]),
                                       ("k98-variational-1", []), ("k98-variational-4", [])])
def test_the_two_catalogs_agree_on_implicit_schemes(name, sets):
    info = check_scheme({"scheme": scheme_json(load_scheme(name, sets, implicit=True))},
                        implicit_allowed=True)
    assert info.implicit is not None


def test_catalog_names_are_canonical(demo):
    assert load_scheme("bspline-03").source == "catalog:bspline-3"  # the prover writes the canonical name
    bad = copy.deepcopy(demo)
    bad["scheme"].update(source="catalog:no-such", name="no-such")
    with pytest.raises(CheckFailure, match="no scheme 'no-such' in the checker's catalog"):
        check_certificate(bad)


# ------------------------------------------------------------------------------ closed forms
def alg(mp, lo, hi):
    return Alg(fmpq_poly(mp), fmpq(*lo), fmpq(*hi))


@pytest.mark.parametrize("mp,lo,hi,latex", [
    ([-3, 1], (3, 1), (3, 1), "3"), ([3, 1], (-3, 1), (-3, 1), "-3"), ([0, 1], (0, 1), (0, 1), "0"),
    ([-3, 8], (3, 8), (3, 8), "\\frac{3}{8}"), ([3, 8], (-3, 8), (-3, 8), "-\\frac{3}{8}"),
    ([-1, 1, 4], (0, 1), (1, 1), "\\frac{-1 + \\sqrt{17}}{8}"),       # DGL88 (5.18)
    ([-1, 1, 4], (-1, 1), (0, 1), "\\frac{-1 - \\sqrt{17}}{8}"),
    ([-1, 2, 16], (0, 1), (1, 1), "\\frac{-1 + \\sqrt{17}}{16}"),
    ([-1, 4, 16], (0, 1), (1, 1), "\\frac{-1 + \\sqrt{5}}{8}"),        # DGL88 (5.19)
    ([-2, 0, 1], (1, 1), (2, 1), "\\sqrt{2}"), ([-2, 0, 1], (-2, 1), (-1, 1), "-\\sqrt{2}"),
    ([-8, 0, 1], (2, 1), (3, 1), "2\\sqrt{2}"), ([-8, 0, 9], (0, 1), (1, 1), "\\frac{2\\sqrt{2}}{3}"),
    ([-44, -2, 1], (-10, 1), (0, 1), "1 - 3\\sqrt{5}"),
])
def test_closed_forms(mp, lo, hi, latex):
    assert closed_form(alg(mp, lo, hi), mp, "t") == latex


def test_closed_forms_agree_with_the_prover():
    # every real root of these polynomials: the checker's closed form is the prover's algebraic_latex
    for cs in ([-1, 1, 4], [-4095, -48, 880, -7680, 32256, -57344, 28672], [1, -3, 0, 1], [-2, 0, 0, 0, 1],
               [-1, 0, 0, 0, 0, 1, 1], [3, -5, 0, 2], [-7, 0, 0, 1000]):
        for f, _ in fmpz_poly(cs).factor()[1]:
            for r in real_roots(f):
                mp = [int(c) for c in r.minpoly.coeffs()]
                a = Alg(fmpq_poly(mp), r.lo, r.hi)
                assert closed_form(a, mp, "t") == r.latex(), (cs, r)


# ------------------------------------------------------------------- the table of conditions
@pytest.mark.parametrize("l", range(6))
def test_condition_statements_agree_with_the_prover(l):
    # prover/check/conditions.py against the prover's registry and its rendering (refuted_json)
    names = [e.name for e in registry.entries("condition")]
    assert list(CONDITIONS) == names  # the same conditions, in the order a point is charged
    for name in names:
        x = real_roots(fmpz_poly([0, 1]))[0]
        shown = refuted_json(Refuted(Piece(x, x, True, True), name), l)
        assert shown["statement"] == statement(name, l) and shown["theorem"] == CONDITIONS[name].theorem
    assert statement("sum-rules", 2) == "(1+z)^3 divides alpha(z), i.e. D^2 S is consistent"
