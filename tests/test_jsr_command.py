"""``prover jsr FILE.toml`` (issue 18 item 5): exact joint spectral radii over Q(mu), the bracket fallback,
the ``prover-jsr-certificate`` and its checker (prover/check/jsr_family.py), tampered certificates."""

import copy
from fractions import Fraction
import json
from pathlib import Path

import mpmath
import pytest

from prover.check import check_certificate
from prover.errors import CheckFailure
from tests.cli_helpers import run_cli
from tests.check_helpers import rejects

# SageMath's documented example (sage.matrix.matrix_double_dense / joint spectral radius: "A1^12 A2 is the
# spectrum maximising product", JSR ≈ 0.6596789089552835); Guglielmi-Protasov, Found. Comput. Math. 13 (2013)
SAGE = 'name = "sage"\nmatrices = [[["3/5", "0"], ["1/5", "3/5"]], [["3/5", "-3/5"], ["0", "-1/5"]]]\n'
# {I, [3 -3; 3 3]}: [3 -3; 3 3] = 3√2 times the rotation by 45°: JSR = 3√2 (complex leading eigenvalue)
ROTATION = 'name = "rotation"\nmatrices = [[[1, 0], [0, 1]], [[3, -3], [3, 3]]]\n'
# a Jordan block [1/2 1; 0 1/2]: JSR = 1/2, not attained by an extremal norm (defective)
JORDAN = 'name = "jordan"\nmatrices = [[["1/2", "1"], ["0", "1/2"]], [["1/3", "0"], ["0", "1/3"]]]\n'


def jsr(tmp_path, text, *extra):
    tmp_path.mkdir(parents=True, exist_ok=True)
    f = tmp_path / "family.toml"
    f.write_text(text, encoding="utf-8")
    code, out, err = run_cli(["jsr", f, "--json", "--out", tmp_path / "out", *extra])
    assert code == 0, err
    j = json.loads(out)
    return j, json.loads(Path(j["certificate"]).read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def sage(tmp_path_factory):
    return jsr(tmp_path_factory.mktemp("sage"), SAGE)


@pytest.fixture(scope="module")
def rotation(tmp_path_factory):
    return jsr(tmp_path_factory.mktemp("rot"), ROTATION)


def independent_sage_value():
    """rho(A1^12 A2)^(1/13) with mpmath at 50 digits (eigenvalues of the exact product)."""
    mpmath.mp.dps = 50
    A1 = mpmath.matrix([[3, 0], [1, 3]]) / 5
    A2 = mpmath.matrix([[3, -3], [0, -1]]) / 5
    P = A1 ** 12 * A2
    return max(abs(e) for e in mpmath.eig(P)[0]) ** (mpmath.mpf(1) / 13)


def test_sage_example_exact(sage):
    j, cert = sage
    assert j["product"] == "0000000000001"          # A1^12 A2 (our letters 0, 1)
    value = independent_sage_value()
    assert abs(float(value) - 0.6596789089552835) < 1e-15  # the documented number
    assert mpmath.mpf(j["lower"]) <= value <= mpmath.mpf(j["upper"])
    assert abs(mpmath.mpf(j["decimal"]) - value) < mpmath.mpf(10) ** -16
    assert len(j["minpoly"]) == 27                   # mu has degree 26: chi(x^13) is irreducible
    assert j["why_not_exact"] is None and j["exact"].startswith("root of ")
    assert check_certificate(cert)[-1].startswith("P(")


def test_rotation_exact_three_sqrt_two(rotation):
    j, cert = rotation
    assert j["exact"] == "3*sqrt(2)" and j["minpoly"] == [-18, 0, 1]
    assert j["product"] == "1"
    assert cert["evidence"][1]["word"] == "1" * 8   # (A/3√2)^8 = I on the plane: the orbit closes
    assert float(j["decimal"]) == pytest.approx(3 * 2 ** 0.5, rel=1e-15)


def test_defective_gives_a_bracket(tmp_path):
    j, cert = jsr(tmp_path, JORDAN)
    assert j["exact"] is None and "defective" in j["why_not_exact"]
    assert float(j["lower"]) <= 0.5 <= float(j["upper"]) < 0.51
    check_certificate(cert)


def test_deterministic(tmp_path):
    a = jsr(tmp_path / "a", ROTATION)[1]
    b = jsr(tmp_path / "b", ROTATION)[1]
    assert json.dumps(a, sort_keys=True) == json.dumps(b, sort_keys=True)


def test_markdown_from_checked_data(rotation):
    md = Path(rotation[0]["certificate"]).with_suffix(".md").read_text(encoding="utf-8")
    assert "3\\sqrt{2}" in md and "Verified by `prover check`" in md


# -- tampering ---------------------------------------------------------------------------

def test_changed_vertex_rejected(sage):
    cert = copy.deepcopy(sage[1])
    v = cert["evidence"][0]["vertices"][3][0]
    cert["evidence"][0]["vertices"][3][0] = v[:-1] + [str(int(v[-1].split("/")[0]) + 1) + (
        "/" + v[-1].split("/")[1] if "/" in v[-1] else "")] if v else ["1"]
    with pytest.raises(CheckFailure):
        check_certificate(cert)


def test_changed_cycle_vertex_rejected(rotation):
    cert = copy.deepcopy(rotation[1])
    cert["evidence"][0]["vertices"][0][0] = ["2"]    # v_0 = (1, 0) becomes (2, 0): no longer fixed
    with pytest.raises(CheckFailure):
        check_certificate(cert)


def test_wrong_product_rejected(sage):
    cert = copy.deepcopy(sage[1])
    cert["claim"]["product"] = "0000000000011"
    rejects(cert, "claim.charpoly")
    cert["claim"]["charpoly"] = None
    with pytest.raises(CheckFailure):
        check_certificate(cert)


def test_cycle_not_a_power_of_the_product(rotation):
    cert = copy.deepcopy(rotation[1])
    cert["evidence"][1]["word"] = "1111"            # (A/μ)^4 = −I on the plane: not μ^4 v
    rejects(cert, "is not mu^4")
    cert["evidence"][1]["word"] = "0"
    rejects(cert, "must be a power of claim.product")


def test_polytope_that_does_not_close(rotation):
    cert = copy.deepcopy(rotation[1])
    item = cert["evidence"][0]
    item["vertices"].pop()                            # the octagon loses a vertex pair
    item["pairs"] = [p for p in item["pairs"] if p["vertex"] < len(item["vertices"])]
    for p in item["pairs"]:
        p["basis"] = [b for b in p["basis"] if b < len(item["vertices"])]
    with pytest.raises(CheckFailure):
        check_certificate(cert)


def test_wrong_minimal_polynomial(rotation):
    cert = copy.deepcopy(rotation[1])
    for obj in (cert["claim"]["exact"], cert["evidence"][0]["field"]):
        obj["minpoly"] = [-17, 0, 1]
    with pytest.raises(CheckFailure):
        check_certificate(cert)
    cert = copy.deepcopy(rotation[1])
    cert["claim"]["exact"]["minpoly"] = [-17, 0, 1]   # only the claim: the field differs
    with pytest.raises(CheckFailure):
        check_certificate(cert)


def test_decimals_checked(rotation):
    cert = copy.deepcopy(rotation[1])
    cert["claim"]["upper"] = "4.242640687118"
    rejects(cert, "claim.upper")


def test_work_limit_before_work(rotation):
    cert = copy.deepcopy(rotation[1])
    cert["evidence"][0]["vertices"] = [[[], []]] * 1001
    rejects(cert, "MAX_JSR_VERTICES")


# -- bad input -----------------------------------------------------------------------------

@pytest.mark.parametrize("text, fragment", [
    ('matrices = [[["1", "0"]]]', "not 1 x 1"),
    ('matrices = [[["1"]], [["1", "0"], ["0", "1"]]]', "not 1 x 1"),
    ('matrices = [[["w"]]]', "unknown name 'w'"),
    ('matrices = [[[0.5]]]', "an entry is a string"),
    ('matrices = []', "non-empty list"),
    ('matrices = [[["1/0"]]]', "division by zero"),
    ('matrix = [[["1"]]]', "unknown key"),
    ('matrices = [[["__import__(\'os\')"]]]', ""),
])
def test_bad_input_one_line_exit_2(tmp_path, text, fragment):
    f = tmp_path / "bad.toml"
    f.write_text(text, encoding="utf-8")
    code, out, err = run_cli(["jsr", f, "--out", tmp_path / "out"])
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1 and fragment in err, err
    assert not (tmp_path / "out").exists()


# -- more families ---------------------------------------------------------------------------------

def test_fibonacci_pair_is_the_golden_ratio(tmp_path):
    # {[1 1; 0 1], [1 0; 1 1]}: JSR = rho(A_0 A_1)^(1/2) = (1 + √5)/2 (Jungers, The Joint Spectral Radius,
    # Springer LNCIS 385 (2009), the classical example), A_0 A_1 = [2 1; 1 1] has rho = φ²
    j, cert = jsr(tmp_path, 'matrices = [[[1, 1], [0, 1]], [[1, 0], [1, 1]]]\n')
    assert j["exact"] == "(1 + sqrt(5))/2" and j["product"] == "01" and j["minpoly"] == [-1, -1, 1]


def test_irrational_rotation_gives_a_bracket(tmp_path):
    # [3 -4; 4 3]/5 is a rotation by arctan(4/3), not a rational multiple of π: the orbit never closes;
    # the JSR is 1 (an orthogonal matrix), the bracket holds it
    j, cert = jsr(tmp_path, 'matrices = [[["3/5", "-4/5"], ["4/5", "3/5"]], [["1/2", "0"], ["0", "1/2"]]]\n')
    assert j["exact"] is None and "does not close" in j["why_not_exact"]
    assert float(j["lower"]) <= 1 <= float(j["upper"]) < 1.3


def test_bracket_when_the_search_is_too_short(tmp_path):
    # Sage's example with products of length <= 5 only: the s.m.p. A1^12 A2 is out of reach, the exact
    # search fails, and the bracket (from length 10) still holds the documented 0.6596789089552835
    j, cert = jsr(tmp_path, SAGE, "--max-length", "5")
    assert j["exact"] is None
    assert float(j["lower"]) <= 0.6596789089552835 <= float(j["upper"])
    assert [e["kind"] for e in cert["evidence"]] == ["jsr-polytope", "jsr-product"]
    c = copy.deepcopy(cert)
    c["evidence"][1]["mu"] = "2/3"                     # 2/3 > 0.6597: rho(P) >= (2/3)^10 is false
    rejects(c, "does not hold")
    c = copy.deepcopy(cert)
    c["evidence"][0]["lambda"] = "1/2"                 # a polytope bound below the JSR cannot verify
    with pytest.raises(CheckFailure):
        check_certificate(c)


def test_sage_certificate_is_deterministic(tmp_path, sage):
    again = jsr(tmp_path, SAGE)[1]
    assert json.dumps(again, sort_keys=True) == json.dumps(sage[1], sort_keys=True)


def test_python_api():
    import prover
    r = prover.jsr([[[1, 0], [0, 1]], [[3, -3], [3, 3]]])  # 3√2 (complex leading eigenvalue)
    assert r.exact == "3*sqrt(2)" and r.lower <= Fraction(4242640687119, 10**12) <= r.upper
    assert r.certificate["format"] == "prover-jsr-certificate" and r.path is None
    with pytest.raises(prover.InputError):
        prover.jsr([[[1.5]]])


def test_one_parameter_fixed_with_set(tmp_path):
    # params = ["t"], [t -t; t t] at t = 3 is the rotation case: 3√2; without --set: a one-line error
    text = 'name = "p"\nparams = ["t"]\nmatrices = [[[1, 0], [0, 1]], [["t", "-t"], ["t", "t"]]]\n'
    j, cert = jsr(tmp_path, text, "--set", "t=3")
    assert j["exact"] == "3*sqrt(2)" and Path(j["certificate"]).name == "p-t=3-jsr.json"
    f = tmp_path / "family.toml"
    for extra, fragment in (([], "must be fixed with --set t=VALUE"), (["--set", "u=1"], "declared: t"),
                            (["--set", "t=x"], "--set 't=x'")):
        code, out, err = run_cli(["jsr", f, "--out", tmp_path / "o2", *extra])
        assert code == 2 and fragment in err and len(err.strip().splitlines()) == 1, err
