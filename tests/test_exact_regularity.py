"""Exact Hölder regularity at a value (issue 18, the rational slice): a dominant spectrum-maximising
product with rational ``ρ(Π)^{1/p}`` and an exactly invariant polytope (prover/methods/jsr/extremal.py),
the certificate piece's ``exact`` field and its checker (prover/check/regularity.py)."""

import copy
import itertools
import json
import math
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from flint import fmpq, fmpq_poly

from prover.check import check_certificate
from prover.errors import CheckFailure
from prover.methods.jsr.extremal import dominant_rational_root, exact_root, extremal_polytope
from prover.methods.jsr.matrices import MatrixFamily
from tests.cli_helpers import run_cli
from tests.check_helpers import rejects

BEYOND = Path(__file__).resolve().parent.parent / "certificates" / "beyond"


def regularity(tmp_path, *args):
    code, out, err = run_cli(["regularity", *args, "--json", "--out", str(tmp_path)])
    assert code == 0, err
    j = json.loads(out)
    return j, json.loads(Path(j["certificate"]).read_text(encoding="utf-8"))


# (scheme and --set, the exact value's closed form, its float, the piece's l and rho)
EXACT = [
    # Daubechies-Lagarias, SIAM J. Math. Anal. 23 (1992); Rioul, SIAM J. Math. Anal. 23 (1992): the DD
    # 6-point scheme has regularity log2(64/9) = 6 - 2 log2 3, rho(T_0) = 9/16 for ΔD^2 S (T_0, T_1 both)
    (["dd-6"], "log_2(64/9)", math.log2(64 / 9), 2, "9/16"),
    # issue 18: the quaternary DD cubic scheme, log_4(32/3) (rho_1 = 3/8, from T_1)
    (["quaternary-four-point"], "log_4(32/3)", math.log(32 / 3, 4), 1, "3/8"),
    # issue 18; HIDS02 (Hassan-Ivrissimtzis-Dodgson-Sabin, CAGD 19 (2002)): the ternary 4-point scheme at
    # mu = 1/11 has regularity log_3 11 (rho_2 = 9/11)
    (["ternary-four-point", "--set", "mu=1/11"], "log_3(11)", math.log(11, 3), 2, "9/11"),
    # issue 16: at mu = 1/12 the regularity is 2 + log_3(8/7) = 2.1215... (rho_2 = 7/8, from T_1)
    (["ternary-four-point", "--set", "mu=1/12"], "log_3(72/7)", 2 + math.log(8 / 7, 3), 2, "7/8"),
]


@pytest.mark.parametrize("args,form,value,l,rho", EXACT, ids=[" ".join(e[0]) for e in EXACT])
def test_exact_regularity(tmp_path, args, form, value, l, rho):
    j, cert = regularity(tmp_path, *args)
    assert j["exact"] == form and Fraction(j["lower"]) <= value <= Fraction(j["upper"])
    assert Fraction(j["upper"]) - Fraction(j["lower"]) <= Fraction(1, 10**6)  # both ends round l - log_m rho
    (piece,) = cert["claim"]["pieces"]
    assert piece["exact"] == {"smoothness": l, "rho": rho} and piece["smoothness"] == l
    assert cert["evidence"][0]["lambda"] == rho  # the polytope's lambda is the JSR itself
    check_certificate(cert)


@pytest.mark.parametrize("args", [["dd-4"], ["four-point", "--set", "w=1/16"]])
def test_a_defective_leading_eigenvalue_keeps_the_bracket(tmp_path, args):
    # Daubechies-Lagarias 1992: the DD 4-point scheme (= 4-point at w = 1/16) has regularity 2, not
    # attained: T_0 of ΔDS has the defective eigenvalue 1/2, so no invariant polytope with lambda = 1/2
    j, cert = regularity(tmp_path, *args)
    assert j["exact"] is None and "exact" not in cert["claim"]["pieces"][0]
    assert "P(0)" in j["why_not_exact"] and "defective" in j["why_not_exact"]  # said plainly (search, not a claim)
    assert Fraction(j["lower"]) <= 2 <= Fraction(j["upper"]) and Fraction(j["upper"]) - Fraction(j["lower"]) < 1e-3


def test_text_and_documents_say_exactly(tmp_path):
    code, out, err = run_cli(["regularity", "dd-6", "--out", str(tmp_path)])
    assert code == 0 and "regularity = log_2(64/9) exactly, in [2.830074, 2.830075]" in out, out + err
    md = (tmp_path / "dd-6-regularity-C2.md").read_text(encoding="utf-8")
    tex = (tmp_path / "dd-6-regularity-C2.tex").read_text(encoding="utf-8")
    assert "**The Hölder regularity of the limit functions is exactly $\\log_{2} \\frac{64}{9}$**" in md
    assert "is exactly $\\log_{2} \\frac{64}{9}$}" in tex


def test_the_committed_dd6_certificate_regenerated_has_the_exact_field(tmp_path):
    # certificates/beyond/P2/dd-6-regularity-C2.json is written by `prover regularity dd-6 --out DIR`:
    # regenerated, its piece states the exact value (the lead regenerates the committed artifacts)
    committed = BEYOND / "P2" / "dd-6-regularity-C2.json"
    j, cert = regularity(tmp_path, "dd-6")
    assert Path(j["certificate"]).name == committed.name
    assert cert["claim"]["pieces"][0]["exact"] == {"smoothness": 2, "rho": "9/16"}
    old = json.loads(committed.read_text(encoding="utf-8"))
    assert old["claim"]["pieces"][0]["smoothness"] == 2  # the same piece, now with its exact value


# -- tampering ------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def dd6(tmp_path_factory):
    return regularity(tmp_path_factory.mktemp("dd6"), "dd-6")[1]


def test_a_wrong_rho_is_rejected(dd6):
    # 5/8 >= 9/16 is a true bound of the polytope, and the lower end 2.6 is below 2 - log2(5/8), but
    # 5/8 * 2^3 = 5 is not mu = 9/2: the ends 2 - log2(5/8) and 5 - log2(9/2) do not meet
    c = copy.deepcopy(dd6)
    c["evidence"][0]["lambda"] = "5/8"
    c["claim"]["pieces"][0]["lower"] = "2.600000"
    c["claim"]["pieces"][0]["exact"]["rho"] = "5/8"
    rejects(c, "do not meet")


def test_a_rho_that_is_not_the_polytopes_lambda_is_rejected(dd6):
    c = copy.deepcopy(dd6)
    c["claim"]["pieces"][0]["exact"]["rho"] = "5/8"
    rejects(c, "is not the lambda 9/16")


def test_an_exact_field_without_upper_end_is_rejected(dd6):
    c = copy.deepcopy(dd6)
    c["claim"]["pieces"][0]["upper"] = None
    c["evidence"] = c["evidence"][:1]  # no holder-product for a piece without upper end
    rejects(c, "needs an upper end")


def test_a_wrong_smoothness_or_an_extra_field_is_rejected(dd6):
    c = copy.deepcopy(dd6)
    c["claim"]["pieces"][0]["exact"]["smoothness"] = 3
    rejects(c, "must be the piece's smoothness 2")
    c = copy.deepcopy(dd6)
    c["claim"]["pieces"][0]["exact"]["value"] = "2.83"
    rejects(c, "exact")
    c = copy.deepcopy(dd6)
    c["claim"]["pieces"][0]["exact"] = "log_2(64/9)"  # free text is not evidence
    rejects(c, "exact")


def test_a_capped_lower_end_is_not_exact():
    # lambda < 1/m: the lower end is l + 1, not l - log_m lambda, even when lambda m^(top - l) = mu
    from prover.check.regularity import _exact
    with pytest.raises(CheckFailure, match="capped"):
        _exact({"smoothness": 1, "rho": "1/4"}, "exact", 1, fmpq(1, 4), 2, 2, fmpq(1, 2))
    _exact({"smoothness": 1, "rho": "1/2"}, "exact", 1, fmpq(1, 2), 2, 2, fmpq(1))  # the ends meet: accepted


# -- the search ----------------------------------------------------------------------------------

def test_dominant_rational_root():
    x = fmpq_poly([0, 1])
    assert dominant_rational_root((x - fmpq(9, 16)) * (x - fmpq(1, 4)) * (x * x + fmpq(1, 4))) == fmpq(9, 16)
    assert dominant_rational_root((x + fmpq(3, 4)) * (x - fmpq(1, 2))) == fmpq(-3, 4)  # negative: |r| counts
    assert dominant_rational_root((x - fmpq(1, 2)) ** 2 * (x + fmpq(1, 4))) is None  # defective (4-point 1/16)
    assert dominant_rational_root((x - fmpq(9, 16)) * (x + fmpq(9, 16))) is None  # a tie in modulus
    assert dominant_rational_root((x - fmpq(1, 2)) * (x * x + 1)) is None  # a larger complex pair
    assert dominant_rational_root(x * x - 2) is None  # irrational
    assert exact_root(fmpq(9, 16), 2) == fmpq(3, 4) and exact_root(fmpq(1, 2), 2) is None


def test_a_product_of_length_two():
    # T_0 = [[0, 1], [0, 0]]/4, T_1 = [[0, 0], [1, 0]]/4: both nilpotent, T_0 T_1 = diag(1, 0)/16, so
    # JSR = rho(T_0 T_1)^(1/2) = 1/4 (a product of length 2 is the s.m.p.); the polytope {±e_1, ±e_2} closes
    c = [fmpq_poly([0]), fmpq_poly([fmpq(1, 4)])]
    fam = MatrixFamily.of(([[c[0], c[1]], [c[0], c[0]]], [[c[0], c[0]], [c[1], c[0]]]))
    ext = extremal_polytope(fam)
    assert ext is not None and ext.rho == fmpq(1, 4) and len(ext.word) == 2 and len(ext.vertices) == 2


def test_the_report_says_exactly(tmp_path):
    # prover report on dd-6 (parameter-free): its Hölder section gives the exact value (log2(64/9), DL92)
    code, out, err = run_cli(["report", "dd-6", "--max-smoothness", "0", "--out", str(tmp_path)])
    assert code == 0, err
    assert "at least 2.830074, at most 2.830075 (exactly log_2(64/9))" in out
    md = (tmp_path / "dd-6-report.md").read_text(encoding="utf-8")
    assert ("at most $\\log_{2} \\frac{64}{9} \\le 2.830075$: the two ends meet, it is exactly "
            "$\\log_{2} \\frac{64}{9}$") in md


def test_the_python_api_gives_the_exact_value():
    import prover
    r = prover.regularity("quaternary-four-point")  # issue 18: log_4(32/3)
    assert r.exact == "log_4(32/3)" and r.lower <= math.log(32 / 3, 4) <= r.upper and "exactly log_4(32/3)" in repr(r)
    assert prover.regularity("dd-4").exact is None  # DL92: 2, not attained


def test_a_short_upper_end_is_raised_to_the_exact_mu():
    # when the product search's canonical mu falls short of rho(P)^(1/k), the exact piece decides
    # rho(T_0) >= 9/2 for ΔD^5 S itself (Schur-Cohn), so the ends still meet at log2(64/9) (DL92)
    from prover.input.spec import load_scheme
    from prover.methods.jsr.holder import UpperEnd, exact_piece, regularity_upper
    s = load_scheme("dd-6").scheme
    short = UpperEnd(5, "0", fmpq(4), regularity_upper(5, fmpq(4)))
    piece = exact_piece(s, 2, None, short)
    assert piece.exact and piece.lam == fmpq(9, 16) and piece.end.mu == fmpq(9, 2) and piece.end.word == "0"
    # the cubic B-spline: rho_2 = 1/2 exactly (regularity 3), but no upper end (not interpolatory): not exact
    b3 = exact_piece(load_scheme("bspline-3").scheme, 2, None, None)
    assert b3.lam == fmpq(1, 2) and not b3.exact


# -- irrational exact values: a polytope over Q(mu) (prover/methods/jsr/extremal_field.py) -----------------

def _dl_matrices_float(odd, l):
    """The Daubechies-Lagarias matrices of ΔD^l S for the binary interpolatory scheme with odd rule
    ``f_{2i+1} = Σ_j odd[j] (f_{i-j} + f_{i+1+j})`` (floats, built here independently of the prover)."""
    n = len(odd)
    a = np.zeros(4 * n - 1)
    c = 2 * n - 1
    a[c] = 1.0
    for j, wj in enumerate(odd):
        a[c + 2 * j + 1] = a[c - 2 * j - 1] = wj
    g = a.copy()
    for _ in range(l + 1):  # divide by (1 + z): synthetic division, remainder 0 by the sum rules
        q = np.zeros(len(g) - 1)
        acc = 0.0
        for k in range(len(g) - 1):
            acc = g[k] - acc
            q[k] = acc
        g = q * 2.0 if _ < l else q
    N = len(g) - 1
    return [np.array([[g[2 * i - j + e] if 0 <= 2 * i - j + e < len(g) else 0.0 for j in range(N)] for i in range(N)])
            for e in (0, 1)]


def _jsr_float(mats, length=10):
    """max over all words of length <= ``length`` of rho(P)^(1/k) (a float lower estimate of the JSR)."""
    best = 0.0
    for k in range(1, length + 1):
        for bits in itertools.product((0, 1), repeat=k):
            P = np.eye(len(mats[0]))
            for b in bits:
                P = P @ mats[b]
            best = max(best, max(abs(np.linalg.eigvals(P))) ** (1.0 / k))
    return best


# (scheme and --set, the odd rule's weights, l, the closed form's start, the float value of the regularity)
ALGEBRAIC = [
    # issue 18 item 7: the 4-point scheme at w = 1/10 (DGL87 family), s.m.p. T_0 T_1 of ΔDS: 1 - log_2 mu,
    # mu = rho(T_0 T_1)^(1/2) a quartic irrationality
    (["four-point", "--set", "w=1/10"], [0.5 + 0.1, -0.1], 1,
     "1 - log_2(mu), mu = root of 125x^4 - 25x^3 - 15x^2 - 10x - 4"),
    # issue 18: the 4-point scheme at w = -1/4: rho_0 = rho(T_0) = (1 + sqrt 5)/4, so 2 - log_2(1 + sqrt 5)
    (["four-point", "--set", "w=-1/4"], [0.5 - 0.25, 0.25], 0, "2 - log_2(1 + sqrt(5))"),
    # DD 8-point scheme (Deslauriers-Dubuc 1989 weights (1225, -245, 49, -5)/2048): about 3.5511
    # (Rioul, SIAM J. Math. Anal. 23 (1992), Table; Daubechies-Lagarias 1992), rho_3 a cubic irrationality
    (["dd-8"], [1225 / 2048, -245 / 2048, 49 / 2048, -5 / 2048], 3,
     "3 - log_2(mu), mu = root of 4096x^3 - 1792x^2 - 868x + 125"),
]


@pytest.fixture(scope="module", params=ALGEBRAIC, ids=[" ".join(e[0]) for e in ALGEBRAIC])
def algebraic(request, tmp_path_factory):
    args, odd, l, form = request.param
    j, cert = regularity(tmp_path_factory.mktemp("alg"), *args)
    return j, cert, odd, l, form


def test_irrational_exact_regularity(algebraic):
    j, cert, odd, l, form = algebraic
    assert j["exact"].startswith(form), j["exact"]
    (piece,) = cert["claim"]["pieces"]
    mu = float(piece["exact"]["rho"]["decimal"])
    independent = _jsr_float(_dl_matrices_float(odd, l))  # float products of matrices built in this test
    assert abs(mu - independent) < 1e-12
    assert Fraction(j["lower"]) <= l - math.log2(independent) <= Fraction(j["upper"])
    assert Fraction(j["upper"]) - Fraction(j["lower"]) <= Fraction(1, 10**6)  # the decimals of the exact value
    assert [e["kind"] for e in cert["evidence"]] == ["holder-polytope", "holder-product", "holder-field-polytope"]
    check_certificate(cert)


def test_dd8_value_matches_the_literature(algebraic):
    j, cert, odd, l, form = algebraic
    if len(odd) == 4:
        assert abs(Fraction(j["lower"]) - Fraction("3.5511")) < Fraction(1, 1000)  # Rioul 1992: 3.551


def test_irrational_exact_closed_form_in_documents(tmp_path):
    code, out, err = run_cli(["regularity", "four-point", "--set", "w=-1/4", "--out", str(tmp_path)])
    assert code == 0 and "regularity = 2 - log_2(1 + sqrt(5)) exactly" in out, out + err
    md = next(tmp_path.glob("*.md")).read_text(encoding="utf-8")
    assert "2 - \\log_{2}(1 + \\sqrt{5})" in md


@pytest.fixture(scope="module")
def golden(tmp_path_factory):
    return regularity(tmp_path_factory.mktemp("golden"), "four-point", "--set", "w=-1/4")[1]


def test_tampered_number_field_vertex_rejected(golden):
    c = copy.deepcopy(golden)
    item = c["evidence"][2]
    v = item["vertices"][0]
    v[0] = ["2"] if v[0] != ["2"] else ["3"]
    with pytest.raises(CheckFailure):
        check_certificate(c)


def test_wrong_top_word_or_sign_rejected(golden):
    c = copy.deepcopy(golden)
    c["claim"]["pieces"][0]["exact"]["top_sign"] = -c["claim"]["pieces"][0]["exact"]["top_sign"]
    rejects(c, "does not vanish")
    c = copy.deepcopy(golden)
    c["claim"]["pieces"][0]["exact"]["top_word"] = "01"  # ("1" would do: T_1 has T_0's characteristic polynomial)
    rejects(c, "does not vanish")


def test_wrong_minimal_polynomial_of_rho_rejected(golden):
    c = copy.deepcopy(golden)
    rho = c["claim"]["pieces"][0]["exact"]["rho"]
    rho["minpoly"] = [-1, -3, 4]  # not (1 + sqrt 5)/4's
    with pytest.raises(CheckFailure):
        check_certificate(c)


def test_a_polytope_that_does_not_close_is_rejected(golden):
    c = copy.deepcopy(golden)
    item = c["evidence"][2]
    keep = len(item["vertices"]) - 1
    item["vertices"] = item["vertices"][:keep]
    item["pairs"] = [dict(p, basis=[b for b in p["basis"] if b < keep]) for p in item["pairs"] if p["vertex"] < keep]
    with pytest.raises(CheckFailure):
        check_certificate(c)


def test_a_missing_field_polytope_is_rejected(golden):
    c = copy.deepcopy(golden)
    c["evidence"] = c["evidence"][:2]
    rejects(c, "items for 1 pieces")


def test_irrational_exact_certificate_is_deterministic(tmp_path, golden):
    again = regularity(tmp_path, "four-point", "--set", "w=-1/4")[1]
    assert json.dumps(again, sort_keys=True) == json.dumps(golden, sort_keys=True)


def test_decimals_beside_an_irrational_value_are_checked_against_it(golden):
    # 2 - log2(1 + √5) = 0.30575808…: "0.305759" is not a lower end of it, "0.305758" not an upper end
    c = copy.deepcopy(golden)
    c["claim"]["pieces"][0]["lower"] = "0.305759"
    rejects(c, "nor below the exact value")
    c = copy.deepcopy(golden)
    c["claim"]["pieces"][0]["upper"] = "0.305758"
    rejects(c, "is not certainly above")
