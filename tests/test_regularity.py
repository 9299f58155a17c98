"""Certified Hölder brackets (prover regularity; JSR.md §4) and their checker."""

import copy
import json
import math
from fractions import Fraction

import pytest

from prover.certificates.regularity import regularity_certificate
from prover.check import check_certificate
from prover.errors import CheckFailure
from prover.input.spec import load_scheme
from prover.methods.jsr.holder import band, bracket_at, interpolatory
from tests.cli_helpers import run_cli
from tests.check_helpers import rejects


def cert_of(name, sets, l):
    spec = load_scheme(name, sets)
    piece = bracket_at(spec.scheme, l)
    return json.loads(json.dumps(regularity_certificate(spec, [piece], interpolatory(spec.scheme))))


@pytest.fixture(scope="module")
def dd6():
    return cert_of("dd-6", [], 2)


def bracket(cert):
    p = cert["claim"]["pieces"][0]
    return Fraction(p["lower"]), None if p["upper"] is None else Fraction(p["upper"])


def test_dd6_contains_log2_64_9(dd6):
    # P2: the Deslauriers-Dubuc 6-point scheme has Hölder regularity log2(64/9) = 2.8300749985...
    # (Daubechies-Lagarias, SIAM J. Math. Anal. 23 (1992); Rioul, SIAM J. Math. Anal. 23 (1992))
    check_certificate(dd6)
    lo, hi = bracket(dd6)
    assert lo <= math.log2(64 / 9) <= hi and hi - lo <= Fraction(1, 1000)
    assert dd6["claim"]["interpolatory"]


def test_four_point_at_one_sixteenth_is_two():
    # P2: the 4-point scheme at w = 1/16 (DD 4-point) has Hölder regularity 2 (not attained)
    c = cert_of("four-point", ["w=1/16"], 1)
    check_certificate(c)
    lo, hi = bracket(c)
    assert lo <= 2 <= hi and hi - lo <= Fraction(1, 1000)


def test_cubic_bspline_is_exactly_three_below_and_has_no_upper_end():
    # the cubic B-spline is C^2 with Lipschitz second derivative: regularity 3; it is not
    # interpolatory, so the stability hypothesis of the upper end is not available
    c = cert_of("bspline-3", [], 2)
    check_certificate(c)
    assert bracket(c) == (3, None) and not c["claim"]["interpolatory"]


def test_lambda_too_small(dd6):
    # rho_2 = 9/16 exactly (the polytope is exactly invariant, prover/methods/jsr/extremal.py): below it, no
    c = copy.deepcopy(dd6)
    c["evidence"][0]["lambda"] = "17/32"
    rejects(c, "lambda")


def test_mu_too_large(dd6):
    c = copy.deepcopy(dd6)
    c["evidence"][1]["mu"] = "5"  # the upper end uses ΔD^5 S (K = 6): rho(T_0) = 9/2 < 5
    rejects(c, "does not hold")


def test_the_upper_end_uses_the_full_sum_rule_order(dd6):
    # issue 16: the product must be one of ΔD^(K-1) S, K = 6 the exact order of the sum rules of dd-6
    # ((1+z)^6 divides its symbol, (1+z)^7 does not); ΔD^2 S's matrices also carry 1/2, 1/4, 1/8
    assert dd6["evidence"][1]["smoothness"] == 5
    c = copy.deepcopy(dd6)
    c["evidence"][1]["smoothness"] = 2
    rejects(c, "must be K - 1 = 5")


def test_the_old_unsound_version_is_rejected_saying_why(dd6):
    c = copy.deepcopy(dd6)
    c["version"] = 2
    rejects(c, "no longer accepted")


def test_a_contradictory_bracket_is_rejected(dd6):
    # a lower end above the upper end cannot come from a sound pair of bounds
    c = copy.deepcopy(dd6)
    c["claim"]["pieces"][0]["lower"] = "2.829929"
    c["claim"]["pieces"][0]["upper"] = "2.829928"
    rejects(c, "upper")


def test_lower_raised(dd6):
    c = copy.deepcopy(dd6)
    c["claim"]["pieces"][0]["lower"] = "2.830080"  # above log2(64/9) = 2.8300749...
    rejects(c, "lower")


def test_upper_lowered(dd6):
    c = copy.deepcopy(dd6)
    c["claim"]["pieces"][0]["upper"] = "2.830070"
    rejects(c, "upper")


def test_a_vertex_moved(dd6):
    c = copy.deepcopy(dd6)
    c["evidence"][0]["vertices"][0][0] = str(Fraction(c["evidence"][0]["vertices"][0][0]) + Fraction(1, 3))
    with pytest.raises(CheckFailure):
        check_certificate(c)


def test_the_stability_hypothesis_is_decided_not_claimed():
    c = cert_of("bspline-3", [], 2)
    c["claim"]["interpolatory"] = True
    rejects(c, "interpolatory")
    c = cert_of("bspline-3", [], 2)
    c["claim"]["pieces"][0]["upper"] = "3.000001"
    rejects(c, "stability hypothesis")


def test_a_band_over_the_four_point_family():
    # 4-point C^1 range (P1): the band's lower ends are certified for every w in each piece
    spec = load_scheme("four-point")
    pieces = band(spec.scheme, 1, Fraction(1, 20), Fraction(3, 20), pieces=2)
    c = json.loads(json.dumps(regularity_certificate(spec, pieces, True, (Fraction(1, 20), Fraction(3, 20)))))
    check_certificate(c)
    assert all(1 < Fraction(p["lower"]) <= Fraction(p["upper"]) <= 2 for p in c["claim"]["pieces"])


def test_cli_json_and_errors(tmp_path):
    code, out, err = run_cli(["regularity", "dd-6", "--json", "--out", str(tmp_path)])
    j = json.loads(out)
    assert code == 0 and j["smoothness"] == 2 and Fraction(j["lower"]) <= math.log2(64 / 9) <= Fraction(j["upper"])
    code, _, _ = run_cli(["check", j["certificate"]])
    assert code == 0
    code, out, err = run_cli(["regularity", "four-point", "--out", str(tmp_path)])
    assert code == 2 and "--set w=VALUE" in err and len(err.strip().splitlines()) == 1


# -- arity m (JSR.md §5: log_m, m matrices) --------------------------------------------------

def test_ternary_cubic_bspline_is_exactly_three():
    # the m-ary B-spline of degree N is C^(N-1) with Lipschitz (N-1)-th derivative: regularity N
    # (its symbol is m^-N sigma_m^(N+1); Dyn-Levin, Acta Numerica 11 (2002) §3)
    c = cert_of("ternary-bspline-3", [], 2)
    check_certificate(c)
    assert c["scheme"]["arity"] == 3 and bracket(c) == (3, None)


def test_hids_ternary_four_point_at_one_eleventh_is_c2():
    # HIDS02 (Hassan, Ivrissimtzis, Dodgson, Sabin, CAGD 19 (2002)): C^2 for 1/15 < mu < 1/9, so
    # the regularity at mu = 1/11 lies in (2, 3); the scheme is interpolatory (rule 0 keeps f_i)
    c = cert_of("ternary-four-point", ["mu=1/11"], 2)
    check_certificate(c)
    lo, hi = bracket(c)
    assert 2 < lo <= hi < 3 and hi - lo <= Fraction(1, 1000) and c["claim"]["interpolatory"]


def test_the_arity_is_part_of_what_is_checked():
    c = cert_of("ternary-bspline-3", [], 2)
    c["scheme"]["arity"] = 2
    rejects(c, "arity")
    c = cert_of("ternary-bspline-3", [], 2)
    c["claim"]["pieces"][0]["lower"] = "3.000001"  # above 2 - log_3(1/3) = 3
    rejects(c, "lower")


def test_a_ternary_band_with_its_plot(tmp_path):
    # HIDS02: C^2 on (1/15, 1/9), so on [0.07, 0.1] the band lies between 2 and 3; the float
    # estimate of the plot uses at most m^L <= 2^16 coefficients (3^10 for a ternary scheme)
    png = tmp_path / "band.png"
    code, out, err = run_cli(["regularity", "ternary-four-point", "--param-range", "0.07,0.1", "--points", "2",
                              "--plot", str(png), "--json", "--out", str(tmp_path)])
    assert code == 0, err
    j = json.loads(out)
    assert 2 < Fraction(j["lower"]) <= Fraction(j["upper"]) < 3 and png.stat().st_size > 10000


# -- brackets at every l agree (issue 16: a sound upper end at any l) --------------------------------

def _independent_upper(rules, m, value_word):
    """``K − 1 − log_m ρ(P)^{1/k}`` for the product ``P`` of ``value_word`` of the matrices of the
    full-order difference scheme, built here with sympy from the rules (eigenvalues by numpy) (not with prover's code):
    an upper bound of the regularity of a stable scheme, equal to it when ``P`` is spectrum-maximising."""
    import sympy as sp
    z = sp.symbols("z")
    n = len(rules[0])
    alpha = sp.expand(sum(sp.Rational(c) * z ** (e - m * j + m * (n - 1)) for e, r in enumerate(rules)
                          for j, c in enumerate(r)))
    sigma = sum(z**k for k in range(m))
    K = 0
    while sp.rem(alpha, sigma, z) == 0:
        alpha, K = sp.quo(alpha, sigma, z), K + 1
    g = sp.Poly(sp.expand(alpha * m ** (K - 1)), z).all_coeffs()[::-1]
    while g and g[0] == 0:
        g = g[1:]
    N = len(g) - 1
    T = [sp.Matrix(N, N, lambda i, j: g[m * i - j + e] if 0 <= m * i - j + e <= N else 0) for e in range(m)]
    P = sp.eye(N)
    for c in value_word:
        P = P * T[int(c)]
    import numpy as np
    rho = max(abs(np.linalg.eigvals(np.array(P.tolist(), dtype=float))))
    return K - 1 - math.log(rho, m) / len(value_word)


# (scheme, sets, the l to run, the value: published or computed independently)
CONSISTENCY = [
    # Daubechies-Lagarias 1992: the DD 4-point scheme (= 4-point at w = 1/16) has regularity 2
    ("dd-4", [], (0, 1), 2.0),
    ("four-point", ["w=1/16"], (0, 1), 2.0),
    # Daubechies-Lagarias 1992, Rioul 1992: DD 6-point, log2(64/9)
    ("dd-6", [], (0, 1, 2), math.log2(64 / 9)),
    # HIDS02 at mu = 1/11: log_3(11) (issue 18); at mu = 1/12: 2.1215... (issue 16), 2 + log_3(8/7)
    ("ternary-four-point", ["mu=1/11"], (0, 1, 2), math.log(11, 3)),
    ("ternary-four-point", ["mu=1/12"], (0, 1, 2), None),
    # the quaternary DD cubic scheme: log_4(32/3) (issue 18)
    ("quaternary-four-point", [], (0, 1), math.log(32 / 3, 4)),
    ("four-point", ["w=1/10"], (0, 1), None),
]


@pytest.mark.parametrize("name,sets,ls,value", CONSISTENCY, ids=[f"{c[0]}{c[1]}" for c in CONSISTENCY])
def test_brackets_at_every_l_contain_the_value(name, sets, ls, value):
    spec = load_scheme(name, sets)
    brackets = []
    for l in ls:
        c = cert_of(name, sets, l)
        check_certificate(c)
        lo, hi = bracket(c)
        brackets.append((l, lo, hi))
        ev = [e for e in c["evidence"] if e["kind"] == "holder-product"]
        if value is None:  # the product the certificate names, recomputed independently
            rules = [[str(c(0)) for c in r] for r in spec.scheme.rules()]  # constants: the sets fix the parameter
            v = _independent_upper(rules, spec.scheme.arity, ev[0]["word"])
            assert abs(v - float(hi)) < 1e-5, (l, v, hi)
        else:
            v = value
        assert lo <= v + 1e-12 and (hi is None or v <= hi + 1e-12), (l, lo, hi, v)
    assert max(b[1] for b in brackets) <= min(b[2] for b in brackets if b[2] is not None)



# -- one answer per parameter (issue 17): l per piece, missing pieces said, C^k from the band ----------

def test_band_chooses_the_smoothness_per_piece(tmp_path):
    # HIDS02: the ternary 4-point family is C^1 for -1/5 < mu < 1/3 and C^2 exactly for 1/15 < mu < 1/9:
    # the piece [7/100, 1/10] lies inside the C^2 range and is bounded with ΔD^2 S (lower end > 2,
    # so C^2 on the whole closed piece), the others with ΔD^1 S; one certificate, checked
    code, out, err = run_cli(["regularity", "ternary-four-point", "--param-range=-1/20,1/10", "--points", "5",
                              "--json", "--out", str(tmp_path)])
    assert code == 0, err
    j = json.loads(out)
    ls = [p["smoothness"] for p in j["band"]]
    assert ls == [1, 1, 1, 1, 2] and j["smoothness"] == 1 and j["missing"] == []
    last = j["band"][-1]
    assert (last["lower_end"], last["upper_end"]) == ("7/100", "1/10") and Fraction(last["lower"]) > 2
    assert all(1 < Fraction(p["lower"]) <= 2 for p in j["band"][:-1])
    assert run_cli(["check", j["certificate"]])[0] == 0


@pytest.fixture(scope="module")
def four_point_band():
    # P1 (Hechler-Mößner-Reif 2009): the 4-point scheme is C^1 exactly for 0 < w < w* ≈ 0.1927; on
    # [3/20, 1/5] ∋ w* and [1/5, 1/4] the joint spectral radius of ΔDS reaches 1, so no polytope of ΔDS
    # (l = 1 asked) closes there
    spec = load_scheme("four-point")
    pieces = band(spec.scheme, 1, Fraction(1, 10), Fraction(1, 4), pieces=3)
    return json.loads(json.dumps(regularity_certificate(spec, pieces, True, (Fraction(1, 10), Fraction(1, 4)))))


def test_the_smoothness_falls_back_where_c1_fails():
    # without l: on [1/5, 1/4] (beyond w*, still C^0: DGL88 (5.16)) the piece is bounded with ΔS, in (0, 1]
    spec = load_scheme("four-point")
    (piece,) = band(spec.scheme, None, Fraction(1, 5), Fraction(1, 4), pieces=1)
    assert piece.smoothness == 0 and 0 < piece.lower <= 1


def test_missing_pieces_are_said(four_point_band):
    from prover.render.regularity import missing_pieces, regularity_markdown
    check_certificate(four_point_band)
    assert missing_pieces(four_point_band) == [(Fraction(3, 20), Fraction(1, 4))]
    md = regularity_markdown(four_point_band)
    assert "**Not certified**" in md and "\\frac{3}{20} \\le w \\le \\frac{1}{4}" in md


def test_a_piece_smoothness_or_window_tampered_is_rejected(four_point_band):
    c = copy.deepcopy(four_point_band)
    c["claim"]["pieces"][0]["smoothness"] = 0  # below claim.smoothness
    rejects(c, "smoothness")
    c = copy.deepcopy(four_point_band)
    c["claim"]["pieces"][0]["smoothness"] = 2  # (1+z)^3 does not divide the 4-point symbol identically
    rejects(c, "does not exist identically")
    c = copy.deepcopy(four_point_band)
    c["claim"]["param_range"] = ["1/10", "1/8"]  # the piece [1/10, 3/20] is not inside
    rejects(c, "param_range")


def test_band_proofs_reconcile_and_catch_a_contradiction():
    # a band piece with l >= k proves C^k on the closed piece (rho_l < 1 there, DGL88 Theorems 3.4, 4.1);
    # a decision refuting C^k inside such a piece would contradict it
    from types import SimpleNamespace

    from flint import fmpq

    from prover.errors import ProverError
    from prover.exact.algebraic import RealAlgebraic
    from prover.exact.lineset import Piece
    from prover.exact.region import Interval
    from prover.workflows.reconcile import band_proofs
    from prover.workflows.regularity import BandPiece

    q = lambda a, b: RealAlgebraic.from_rational(fmpq(a, b))  # noqa: E731
    pieces = [BandPiece(Fraction(1, 10), Fraction(1, 5), 1, Fraction(3, 2), None),
              BandPiece(Fraction(1, 5), Fraction(3, 10), 2, Fraction(21, 10), None)]
    undecided = SimpleNamespace(smoothness=2, region=[], refuted=[])
    proofs = band_proofs([undecided], pieces)
    assert [(p.k, p.a, p.b, p.smoothness) for p in proofs] == [(2, Fraction(1, 5), Fraction(3, 10), 2)]
    proved = SimpleNamespace(smoothness=1, region=[Interval(q(0, 1), q(1, 4))], refuted=[])
    assert [(p.a, p.b) for p in band_proofs([proved], pieces)] == [(Fraction(1, 5), Fraction(3, 10))]
    refuted = SimpleNamespace(smoothness=2, region=[], refuted=[SimpleNamespace(piece=Piece(q(1, 4), None, True, False))])
    with pytest.raises(ProverError, match="contradict"):
        band_proofs([refuted], pieces)
