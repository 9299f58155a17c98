"""Exact Hölder regularity at a value (issue 18, the rational slice): a dominant spectrum-maximising
product with rational ``ρ(Π)^{1/p}`` and an exactly invariant polytope (prover/methods/jsr/extremal.py),
the certificate piece's ``exact`` field and its checker (prover/check/regularity.py)."""

import copy
import json
import math
from fractions import Fraction
from pathlib import Path

import pytest
from flint import fmpq, fmpq_poly

from prover.check import check_certificate
from prover.errors import CheckFailure
from prover.methods.jsr.extremal import dominant_rational_root, exact_root, extremal_polytope
from prover.methods.jsr.matrices import MatrixFamily
from tests.cli_helpers import run_cli

BEYOND = Path(__file__).resolve().parent.parent / "certificates" / "beyond"


def regularity(tmp_path, *args):
    code, out, err = run_cli(["regularity", *args, "--json", "--out", str(tmp_path)])
    assert code == 0, err
    j = json.loads(out)
    return j, json.loads(Path(j["certificate"]).read_text(encoding="utf-8"))


def rejects(cert, fragment):
    with pytest.raises(CheckFailure) as exc:
        check_certificate(cert)
    assert fragment in str(exc.value), str(exc.value)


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
