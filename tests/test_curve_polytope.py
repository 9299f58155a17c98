"""Curve polytopes: JSR(w) = mu(w) on an interval reaching the end where mu = 1 (JSR.md §6, §7).

P1 (Hechler–Mößner–Reif, Linear Algebra Appl. 430 (2009)): the 4-point scheme is C^1 iff
0 < w < w*, w* the real root of 32w^3 + 4w - 1.  det(T_0T_1 - mu^2 I) factors over Q into two
quartics in mu (JSR.md §2: det(T_0T_1 - I) = (32w^3+4w-1)(32w^3-16w^2-1) up to a constant); the
leading branch lies on the one with F(w, 1) = -(32w^3 + 4w - 1).
"""

import copy
import json

import pytest
from flint import fmpq

from prover.check import curve_polytope as C
from prover.errors import CheckFailure
from prover.exact.algebraic import RealAlgebraic
from prover.exact.serial import algebraic_json
from prover.methods.jsr.curve_polytope import CurvePolytopeEvidence, prove_curve
from prover.methods.jsr.matrices import scheme_matrices
from tests.cli_helpers import run_cli

W_STAR = 0.19272924926481203  # the real root of 32w^3 + 4w - 1 (P1)


@pytest.fixture(scope="module")
def near_end():
    from prover.input.spec import load_scheme
    symbol = load_scheme("four-point").scheme.symbol
    cps, _ = prove_curve(symbol, 1, fmpq(1920, 10000), fmpq(1930, 10000), sample=fmpq(1926, 10000))
    [cp] = cps
    return symbol, cp, CurvePolytopeEvidence(cp).json()


def verify(symbol, item):
    """The checker's verification of one item (its matrices: the prover's, the same exact T_i)."""
    return C.curve_interval(json.loads(json.dumps(item)), "item", None, scheme_matrices(symbol, 1))


def test_the_end_is_the_root_of_32w3_4w_1(near_end):
    symbol, cp, item = near_end
    # F(w, 1) = -(32w^3 + 4w - 1): the proved end is the refuted end (P1)
    w = cp.F.context().gens()[0]
    assert cp.F.subs({"mu": 1}) == -(32 * w**3 + 4 * w - 1)
    [iv] = cp.intervals
    assert iv.lower == iv.lower.from_rational(fmpq(1920, 10000))
    assert iv.upper.minpoly.coeffs() == [-1, 4, 0, 32] and abs(float(iv.upper) - W_STAR) < 1e-15
    assert [s for s, _ in cp.starts] == ["01"]  # the s.m.p. T_0 T_1 near w* (JSR.md §7)
    ivs, line = verify(symbol, item)
    assert len(ivs) == 1 and "JSR = mu(w)" in line


def rejects(symbol, item, needle):
    with pytest.raises(CheckFailure) as exc:
        verify(symbol, item)
    assert needle in str(exc.value), str(exc.value)


def test_a_changed_vertex_is_rejected(near_end):
    symbol, _, item = near_end
    bad = copy.deepcopy(item)
    k = next(k for k, v in enumerate(bad["vertices"]) if v.get("word"))
    bad["vertices"][k]["word"] = "1" + bad["vertices"][k]["word"]
    with pytest.raises(CheckFailure):
        verify(symbol, bad)


def test_a_wrong_product_is_rejected(near_end):
    symbol, _, item = near_end
    bad = copy.deepcopy(item)
    bad["starts"][0]["word"] = "0"  # F is not a factor of det(mu I - T_0)
    rejects(symbol, bad, "F does not divide")


def test_a_changed_curve_is_rejected(near_end):
    symbol, _, item = near_end
    bad = copy.deepcopy(item)
    t = bad["curve"]["terms"][0]
    t[2] = str(fmpq(t[2]) + 1)
    rejects(symbol, bad, "F does not divide")


def test_an_interval_beyond_the_end_is_rejected(near_end):
    symbol, _, item = near_end
    bad = copy.deepcopy(item)
    # claim mu < 1 up to 0.1929 > w*: mu(w) > 1 there (JSR > 1: T_0T_1 refutes)
    bad["intervals"][0]["upper"] = algebraic_json(RealAlgebraic.from_rational(fmpq(1929, 10000)))
    rejects(symbol, bad, "mu < 1 is not proved")


def test_an_interval_beyond_the_boxes_is_rejected(near_end):
    symbol, _, item = near_end
    bad = copy.deepcopy(item)
    bad["intervals"][0]["lower"] = algebraic_json(RealAlgebraic.from_rational(fmpq(19, 100)))
    rejects(symbol, bad, "not an interval inside the boxes")


def test_a_missing_or_faked_containment_is_rejected(near_end):
    symbol, _, item = near_end
    dropped = copy.deepcopy(item)
    del dropped["pairs"][-1]
    rejects(symbol, dropped, "pairs for 2 matrices")
    faked = copy.deepcopy(item)  # a strict containment claimed as an exact identity of the cycle
    k = next(k for k, p in enumerate(faked["pairs"]) if "basis" in p)
    faked["pairs"][k] = {"matrix": faked["pairs"][k]["matrix"], "vertex": faked["pairs"][k]["vertex"], "image": 0}
    rejects(symbol, faked, "by the word identity")


def test_a_wrong_basis_or_box_is_rejected(near_end):
    symbol, _, item = near_end
    bad = copy.deepcopy(item)
    k = next(k for k, p in enumerate(bad["pairs"]) if "basis" in p)
    bad["pairs"][k]["basis"] = list(range(len(bad["pairs"][k]["basis"])))  # 4 first vertices: not contained
    with pytest.raises(CheckFailure):
        verify(symbol, bad)
    wide = copy.deepcopy(item)  # a mu range that misses the branch
    wide["boxes"][0][3] = wide["boxes"][0][2]
    rejects(symbol, wide, "a box needs a < b and m1 < m2")
    gap = copy.deepcopy(item)
    del gap["boxes"][1]
    rejects(symbol, gap, "contiguous")


@pytest.mark.slow
def test_decide_four_point_c1_exact(tmp_path):
    # P1 exactly: C^1 iff 0 < w < w*, nothing undecided; the certificate passes the checker
    code, out, err = run_cli(["decide", "four-point", "--smoothness", "1", "--gap", "0", "--out", str(tmp_path),
                              "--json"])
    assert code == 0, err
    cert = json.loads((tmp_path / "four-point-C1-decide.json").read_text())
    assert cert["claim"]["undecided"] == []
    [region] = cert["claim"]["proved"]
    assert region["lower"]["minpoly"] == [0, 1] and region["upper"]["minpoly"] == [-1, 4, 0, 32]
    assert any(e["kind"] == "curve-polytope" for e in cert["evidence"])
    code, out, err = run_cli(["check", str(tmp_path / "four-point-C1-decide.json")])
    assert code == 0 and "ACCEPTED" in out, out + err
    # deterministic: the same bytes again (floats only propose; the enclosures are exact roots)
    again = tmp_path / "again"
    code, _, err = run_cli(["decide", "four-point", "--smoothness", "1", "--gap", "exact", "--out", str(again)])
    assert code == 0, err
    assert (again / "four-point-C1-decide.json").read_bytes() == (tmp_path / "four-point-C1-decide.json").read_bytes()


def test_gap_must_not_be_negative():
    code, _, err = run_cli(["decide", "four-point", "--smoothness", "1", "--gap", "-1"])
    assert code == 2 and "--gap must be positive or 0" in err and "Traceback" not in err


def test_a_huge_certificate_is_refused_before_any_work(near_end):
    symbol, _, item = near_end
    bad = copy.deepcopy(item)
    bad["boxes"] = bad["boxes"][:1] * 10**6  # a million boxes: the work limit, before any evaluation
    rejects(symbol, bad, "MAX_POLYTOPE_WORK")


def test_four_point_c0_end_one_half_with_unit_starts():
    # P0 (DGL88 (5.16)): the 4-point scheme is C^0 iff |w| < 1/2.  Near 1/2 the eigenvalue branch is
    # mu = 2w (F = mu - 2w divides the characteristic polynomial of T_0):
    # the end is exactly 1/2; the orbit does not span, so unit vectors start orbits of their own
    from prover.input.spec import load_scheme
    symbol = load_scheme("four-point").scheme.symbol
    [cp], _ = prove_curve(symbol, 0, fmpq(497, 1000), fmpq(501, 1000), sample=fmpq(499, 1000))
    w, mu = cp.F.context().gens()
    assert cp.F == mu - 2 * w and cp.units
    [iv] = cp.intervals
    assert iv.upper == iv.upper.from_rational(fmpq(1, 2))
    item = json.loads(json.dumps(CurvePolytopeEvidence(cp).json()))
    ivs, _ = C.curve_interval(item, "item", None, scheme_matrices(symbol, 0))
    assert len(ivs) == 1
    # an image on the boundary, T_i v_j / mu = ±v_k, is an exact identity on F = 0: a flipped sign is not
    k = next(k for k, p in enumerate(item["pairs"]) if "equals" in p)
    item["pairs"][k]["sign"] *= -1
    with pytest.raises(CheckFailure) as exc:
        C.curve_interval(item, "item", None, scheme_matrices(symbol, 0))
    assert "is not an identity on F = 0" in str(exc.value)


@pytest.fixture(scope="module")
def exact_cert():
    # the whole certificate of decide --gap 0 for the 4-point C^1 case on (0, 1/4) (P1)
    from prover.certificates.dgl import build_certificate
    from prover.input.spec import load_scheme
    from prover.methods.dgl.smoothness import analyse_smoothness
    spec = load_scheme("four-point")
    a = analyse_smoothness(spec.scheme, 1, 2, max_steps=True, param_range=(fmpq(0), fmpq(1, 4)),
                           max_length=4, gap=fmpq(0))
    assert a.undecided == []
    return json.loads(json.dumps(build_certificate(spec, a)))


def cert_rejects(cert, needle):
    from prover.check import check_certificate
    with pytest.raises(CheckFailure) as exc:
        check_certificate(cert)
    assert needle in str(exc.value), str(exc.value)


@pytest.mark.slow
def test_the_exact_certificate_is_accepted_and_guarded(exact_cert):
    from prover.check import check_certificate
    assert any("curve polytope" in line for line in check_certificate(copy.deepcopy(exact_cert)))
    dropped = copy.deepcopy(exact_cert)  # without the curve polytope the end piece is not proved
    dropped["evidence"] = [e for e in dropped["evidence"] if e["kind"] != "curve-polytope"]
    with pytest.raises(CheckFailure):
        check_certificate(dropped)
    wrong = copy.deepcopy(exact_cert)  # the curve of T_0 alone: F does not divide its characteristic polynomial
    next(e for e in wrong["evidence"] if e["kind"] == "curve-polytope")["starts"][0]["word"] = "0"
    cert_rejects(wrong, "F does not divide")


def test_a_changed_slope_or_a_malformed_box_is_rejected(near_end):
    symbol, _, item = near_end
    assert all(len(b) == 5 for b in item["boxes"])  # [a, b, m1, m2, slope]: sheared along the branch
    bent = copy.deepcopy(item)  # the box tilted away from the branch: it no longer encloses it
    bent["boxes"][0][4] = str(fmpq(bent["boxes"][0][4]) + 1)
    rejects(symbol, bent, "are not proved of opposite signs")
    long = copy.deepcopy(item)
    long["boxes"][0] = long["boxes"][0] + ["0"]
    rejects(symbol, long, "a box is [a, b, m1, m2] or [a, b, m1, m2, slope]")
    negative = copy.deepcopy(item)  # mu <= 0 in the box: the vertices divide by powers of mu
    negative["boxes"][0][2] = "-1"
    rejects(symbol, negative, "mu must be positive on the box")


def test_a_flat_box_is_what_a_slope_of_zero_means(near_end):
    # [a, b, m1, m2] is the slope-0 box: the same box with an explicit "0" checks the same way
    symbol, _, item = near_end
    k = len(item["boxes"]) - 1
    flat4, flat5 = copy.deepcopy(item), copy.deepcopy(item)
    for it in (flat4, flat5):
        a, b, m1, m2, s = (fmpq(x) for x in it["boxes"][k])
        t = abs(s) * (b - a) / 2  # the rectangle around the sheared box
        it["boxes"][k] = [str(a), str(b), str(m1 - t), str(m2 + t)] + (["0"] if it is flat5 else [])
    outcomes = []
    for it in (flat4, flat5):
        try:
            verify(symbol, it)
            outcomes.append("accepted")
        except CheckFailure as exc:
            outcomes.append(str(exc).split(": ", 1)[1])
    assert outcomes[0] == outcomes[1]


@pytest.fixture(scope="module")
def six_point():
    from prover.input.spec import load_scheme
    return load_scheme("six-point").scheme.symbol


def test_six_point_c1_right_end_is_exact(six_point):
    # Weissman's 6-point family (P5), C^1: the curve of T_0's leading eigenvalue is
    # F = mu^2 + mu/8 - 4 w mu - 64 w^2 (a factor of det(mu I - T_0)); F(w, 1) = -(512w^2 + 32w - 9)/8,
    # so the proved end is (-1 + sqrt(19))/32 ≈ 0.1049656, where the spectral condition refutes C^1
    cps, _ = prove_curve(six_point, 1, fmpq(104, 1000), fmpq(105, 1000), sample=fmpq(1045, 10000))
    [cp] = cps
    w, mu = cp.F.context().gens()
    assert cp.F == mu**2 + mu / 8 - 4 * w * mu - 64 * w**2
    [iv] = cp.intervals
    assert iv.upper.minpoly.coeffs() == [-9, 32, 512] and abs(float(iv.upper) - 0.10496559198564605) < 1e-15
    assert float(iv.lower) < 0.1045
    item = json.loads(json.dumps(CurvePolytopeEvidence(cp).json()))
    ivs, line = C.curve_interval(item, "item", None, scheme_matrices(six_point, 1))
    assert len(ivs) == 1 and "JSR = mu(w)" in line
    bad = copy.deepcopy(item)  # a basis pair that is not contained
    k = next(k for k, p in enumerate(bad["pairs"]) if "basis" in p)
    bad["pairs"][k]["basis"] = list(range(8))
    with pytest.raises(CheckFailure):
        C.curve_interval(bad, "item", None, scheme_matrices(six_point, 1))


def test_six_point_c2_end_is_exact(six_point):
    # P5, C^2: near the end the s.m.p. is T_0T_1; its curve has F(w, 1) = -(524288w^5 - 65536w^4 + 12800w^3
    # - 352w^2 + 61w - 3)/2, whose root ≈ 0.0447159 is where the product T_0T_1 refutes C^2
    cps, why = prove_curve(six_point, 2, fmpq(446, 10000), fmpq(448, 10000), sample=fmpq(447, 10000))
    [cp] = cps
    assert why is None and [s for s, _ in cp.starts] == ["01"]
    [iv] = cp.intervals
    assert iv.lower == iv.lower.from_rational(fmpq(446, 10000))
    assert iv.upper.minpoly.coeffs() == [-3, 61, -352, 12800, -65536, 524288]
    assert abs(float(iv.upper) - 0.04471586164368289) < 1e-15
    item = json.loads(json.dumps(CurvePolytopeEvidence(cp).json()))
    ivs, _ = C.curve_interval(item, "item", None, scheme_matrices(six_point, 2))
    assert len(ivs) == 1


def test_a_sheared_box_proves_where_the_rectangle_does_not(six_point):
    # P5, C^1 at theta = 0.1018 (the end (-1 + sqrt(19))/32 ≈ 0.1049656): the branch has slope ≈ 10.2 and
    # the worst image lies 3e-3 inside the polytope; off the curve c changes fast with mu, so the rectangle
    # around the box (10 times taller) pays that derivative: it proves nothing down to 2^-19, while the
    # box sheared along the branch proves a width of 2^-16 (floats propose, the boxes are exact proofs)
    from prover.exact.branch import Curve
    from prover.methods.jsr import curve_polytope as CP
    from prover.methods.jsr.curve_search import propose
    from prover.methods.jsr.matrices import family
    w0 = fmpq(1018, 10000)
    fam, mats = family(six_point, 1), scheme_matrices(six_point, 1)
    cand = propose(fam, mats, w0)
    curve = Curve(cand.F)
    values = CP.BranchValues(fam, curve, cand.starts[0][0])
    a, b = w0, w0 + fmpq(1, 2**16)
    m1, m2, s = CP._enclosure(values, curve, a, b)
    assert abs(float(s) - 10.2) < 0.1
    assert CP.centered_failure(mats, curve, cand, a, b, m1, m2, s) is None
    t = abs(s) * (b - a) / 2  # the rectangle around the same box
    assert "sum |c| < 1 not proved" in CP.centered_failure(mats, curve, cand, a, b, m1 - t, m2 + t)
