"""The exact Hölder regularity as a function of the parameter (issue 18, item 4):
prover/methods/jsr/holder_function.py, the function and point pieces and breakpoints of the regularity
certificate (version 4, prover/certificates/regularity.py) and their checker (prover/check/regularity.py)."""

import copy
from decimal import Decimal
import json
import math
from pathlib import Path

import pytest
from flint import fmpq, fmpq_poly

from prover.certificates.regularity import regularity_certificate
from prover.check import check_certificate
from prover.check.algebraic import count_roots
from prover.input.spec import load_scheme
from prover.methods.jsr.holder_function import exact_band, jump_points, top_divides
from prover.methods.jsr.curve_search import char_poly_mu
from prover.methods.jsr.matrices import scheme_matrices
from tests.check_helpers import rejects
from tests.cli_helpers import run_cli

FOUR = load_scheme("four-point", [])


def _cert(lo, hi, max_runs=1):
    pieces, breaks, notes = exact_band(FOUR.scheme, fmpq(*lo), fmpq(*hi), max_runs=max_runs)
    return regularity_certificate(FOUR, pieces, True, (fmpq(*lo), fmpq(*hi)), breaks), pieces, breaks


@pytest.fixture(scope="module")
def left():
    """One curve polytope on the side w < 1/16 of the 4-point scheme, where T_0 and T_1 tie."""
    return _cert((1, 40), (1, 20))


@pytest.fixture(scope="module")
def across():
    """One curve polytope on each side of w = 1/16 (the order of the sum rules jumps there)."""
    return _cert((1, 20), (11, 80))  # the sample of the right side, (1/16 + 11/80)/2 = 1/10


def _function_pieces(cert):
    return [(k, p) for k, p in enumerate(cert["claim"]["pieces"]) if p.get("function")]


def _item(cert, k):
    return next(e for e in cert["evidence"] if e.get("piece") == k and e["kind"] == "holder-curve")


def _F_at(item, w):
    """F(w, .) in Q[mu] from the item's terms."""
    terms = item["curve"]["terms"]
    deg = max(j for _, j, _ in terms)
    cs = [fmpq(0)] * (deg + 1)
    for i, j, c in terms:
        cs[j] += fmpq(*map(int, c.split("/"))) * w ** i if "/" in c else fmpq(int(c)) * w ** i
    return fmpq_poly(cs)


def _box_at(item, w):
    """``[a, b, lo, hi]``: the box holding ``w`` and its μ range at ``w`` (``[m1, m2] + s(w − c)``, sheared)."""
    for box in item["boxes"]:
        a, b, m1, m2, s = [fmpq(*map(int, x.split("/"))) if "/" in x else fmpq(int(x)) for x in box + ["0"] * (5 - len(box))]
        if a <= w <= b:
            shift = s * (w - (a + b) / 2)
            return [a, b, m1 + shift, m2 + shift]
    return None


def test_jump_points():
    # DGL88 §5.3: (1+z)^4 divides the 4-point symbol only at w = 1/16 (cubic reproduction; `prover show`)
    assert [str(r.rational()) for r in jump_points(FOUR.scheme, fmpq(0), fmpq(1, 5))] == ["1/16"]
    assert jump_points(FOUR.scheme, fmpq(1, 10), fmpq(1, 5)) == []
    # HIDS02 (Hassan et al., CAGD 19 (2002)): the ternary 4-point scheme has (1+z+z^2)^4 | alpha only at mu = 1/27
    tern = load_scheme("ternary-four-point", []).scheme
    assert [str(r.rational()) for r in jump_points(tern, fmpq(0), fmpq(1, 9))] == ["1/27"]


def test_the_curves_of_the_four_point_scheme():
    # for w < 1/16 the leading eigenvalue of T_0 of ΔDS is the root of mu^2 - mu + 4w (mu = (1 + sqrt(1 - 16w))/2;
    # at w = 3/64 it is 3/4); for w > 1/16 mu^2 = rho(T_0 T_1), and 125 F(1/10, x) = 125x^4 - 25x^3 - 15x^2 - 10x - 4,
    # the minimal polynomial of the exact value at w = 1/10 (README, issue 18)
    s = FOUR.scheme
    chi0 = char_poly_mu(scheme_matrices(s.symbol, 1)[0], 1)
    ctx = chi0.context()
    w, mu = ctx.gens()
    F0 = mu**2 - mu + 4 * w
    assert divmod(chi0, F0)[1].is_zero()
    assert top_divides(F0, s.symbol, 1, 1, "0", 2) and top_divides(F0, s.symbol, 1, 1, "1", 2)
    assert not top_divides(F0, s.symbol, 1, 1, "01", 2)


def test_left_of_one_sixteenth_is_exact(left):
    cert, pieces, breaks = left
    check_certificate(cert)
    assert cert["version"] == 4 and not breaks
    fun = _function_pieces(cert)
    assert fun and all(p["function"]["product"] in ("0", "1") and p["smoothness"] == 1 for _, p in fun)
    # at w = 3/64 the exact value is 1 - log2(3/4) = 3 - log2 3 (rho(T_0) = 3/4, `prover regularity four-point
    # --set w=3/64` gives it exactly from a rational extremal polytope): the piece's function there is the root 3/4
    w = fmpq(3, 64)
    k, p = next((k, p) for k, p in fun if fmpq(*map(int, p["lower_end"].split("/"))) <= w
                <= fmpq(*map(int, p["upper_end"].split("/"))))
    item = _item(cert, k)
    a, b, m1, m2 = _box_at(item, w)
    assert _F_at(item, w)(fmpq(3, 4)) == 0 and m1 <= fmpq(3, 4) <= m2
    assert float(p["lower"]) <= 3 - math.log2(3) <= float(p["upper"])


@pytest.mark.slow
def test_across_one_sixteenth(across):
    cert, pieces, breaks = across
    check_certificate(cert)
    fun = _function_pieces(cert)
    words = {p["function"]["product"] for _, p in fun}
    assert words & {"0", "1"} and "01" in words  # T_0 (and T_1) below 1/16, T_0 T_1 above (issue 18)
    # the point 1/16 on its own: the bracket at the value (the defective leading eigenvalue; DD-4 regularity 2)
    (pt,) = [p for p in cert["claim"]["pieces"] if p["lower_end"] == p["upper_end"]]
    assert pt["value"] == "1/16" and float(pt["lower"]) <= 2 <= float(pt["upper"])
    (bp,) = cert["claim"]["breakpoints"]
    assert bp["why"] == "sum-rules" and bp["at"]["isolating"] == ["1/16", "1/16"]
    # the function at w = 1/10 is the one-value exact answer: 1 - log2 mu, mu the root of 125x^4 - 25x^3 - 15x^2
    # - 10x - 4 in [0, 1] (README; `prover regularity four-point --set w=1/10`)
    w = fmpq(1, 10)
    k, p = next((k, p) for k, p in fun if p["function"]["product"] == "01"
                and fmpq(*map(int, p["lower_end"].split("/"))) <= w <= fmpq(*map(int, p["upper_end"].split("/"))))
    item = _item(cert, k)
    minpoly = fmpq_poly([-4, -10, -15, -25, 125])
    assert _F_at(item, w) * 125 == minpoly
    a, b, m1, m2 = _box_at(item, w)
    assert count_roots(minpoly, m1, m2, True, True) == 1  # the branch at 1/10 is that root
    assert float(p["lower"]) <= 1.583705 <= float(p["upper"])


def test_the_one_value_answer_at_one_tenth_is_the_same_root(tmp_path):
    # `prover regularity four-point --set w=1/10` (issue 18): its exact rho is the root of 125x^4 - ... in [0, 1]
    code, out, err = run_cli(["regularity", "four-point", "--set", "w=1/10", "--json", "--out", str(tmp_path)])
    assert code == 0, err
    cert = json.loads(Path(json.loads(out)["certificate"]).read_text(encoding="utf-8"))
    rho = cert["claim"]["pieces"][0]["exact"]["rho"]
    assert rho["minpoly"] == [-4, -10, -15, -25, 125]
    assert abs(float(rho["decimal"]) - 2 ** (1 - 1.583705)) < 1e-5


# -- tampering -----------------------------------------------------------------------------


def test_rejects_a_wrong_product(left):
    cert = copy.deepcopy(left[0])
    k, p = _function_pieces(cert)[0]
    p["function"]["product"] = "01"
    rejects(cert, "is not the first start product")
    cert = copy.deepcopy(left[0])
    _item(cert, k)["starts"][0]["word"] = "01"
    rejects(cert, "F does not divide")


def test_rejects_a_wrong_polynomial(left):
    cert = copy.deepcopy(left[0])
    k, _ = _function_pieces(cert)[0]
    terms = _item(cert, k)["curve"]["terms"]
    t = next(t for t in terms if (t[0], t[1]) == (1, 0))  # 4w -> 5w
    t[2] = "5"
    rejects(cert, "F does not divide")


def test_rejects_a_piece_beyond_its_boxes(left):
    cert = copy.deepcopy(left[0])
    pieces = cert["claim"]["pieces"]
    k, p = _function_pieces(cert)[-1]
    end = p["upper_end"]
    beyond = str((fmpq(*map(int, end.split("/"))) + fmpq(1, 16)) / 2)  # halfway to the tie at 1/16
    p["upper_end"] = beyond
    cert["claim"]["param_range"][1] = "1/16"
    for q in pieces[k + 1:]:  # the bracket pieces after it, moved out of the way
        q["lower_end"] = max(q["lower_end"], beyond, key=lambda x: fmpq(*map(int, x.split("/"))))
    rejects(cert, "is not the range")
    cert = copy.deepcopy(left[0])
    k, p = _function_pieces(cert)[-1]
    _item(cert, k)["boxes"][-1][1] = beyond  # the last box stretched towards the tie: not proved there
    rejects(cert, "evidence[")


def test_rejects_a_lower_end_above_the_function(left):
    cert = copy.deepcopy(left[0])
    _, p = _function_pieces(cert)[0]
    p["lower"] = p["upper"]
    rejects(cert, "is not certainly below")


def test_rejects_version_3_with_function_pieces(left):
    cert = copy.deepcopy(left[0])
    cert["version"] = 3
    rejects(cert, "function pieces need version 4")


@pytest.mark.slow
def test_rejects_a_moved_breakpoint(across):
    seventeenth = {"decimal": "0.058823529411764706", "minpoly": [-1, 17], "isolating": ["1/17", "1/17"],
                   "latex": "\\frac{1}{17}"}
    cert = copy.deepcopy(across[0])
    bp = cert["claim"]["breakpoints"][0]
    assert fmpq(1, 17) < fmpq(*map(int, cert["claim"]["pieces"][bp["left"]]["upper_end"].split("/")))
    bp["at"] = seventeenth  # moved into the left function piece
    rejects(cert, "is not between the pieces")
    cert = copy.deepcopy(across[0])
    bp = cert["claim"]["breakpoints"][0]
    lo = fmpq(*map(int, cert["claim"]["pieces"][bp["left"]]["upper_end"].split("/")))
    q = (lo + fmpq(1, 16)) / 2  # inside the gap, but not where the order jumps
    bp["at"] = {"decimal": f"{Decimal(int(q.p)) / Decimal(int(q.q)):.18f}", "minpoly": [-int(q.p), int(q.q)], "isolating": [str(q), str(q)],
                "latex": f"\\frac{{{q.p}}}{{{q.q}}}"}
    rejects(cert, "is not a value where the order of the sum rules jumps")
    bp["why"] = "curves"  # nor where the two curves meet (they meet at 1/16: mu = 1/2 on both)
    rejects(cert, "is not the only real root of Res_mu")


# -- the command -----------------------------------------------------------------------------


def test_exact_needs_a_range(tmp_path):
    code, out, err = run_cli(["regularity", "four-point", "--set", "w=1/10", "--exact", "--out", str(tmp_path)])
    assert code == 2 and "--exact needs --param-range" in err and not list(tmp_path.iterdir())


@pytest.mark.slow
def test_ternary_four_point_exact_function(tmp_path):
    # HIDS02 (Hassan-Ivrissimtzis-Dodgson-Sabin, CAGD 19 (2002)): C^2 for 1/15 < mu < 1/9; issue 16 / README:
    # regularity log_3 11 at mu = 1/11 and 2 + log_3(8/7) at mu = 1/12.  On (1/15, 1/11) rho_2 = rho(T_1) =
    # 3/2 - 15 mu/2 (7/8 at 1/12), on (1/11, 1/9) rho_2 = rho(T_0) = 9 mu: the two lines meet at 1/11 (9/11)
    png = tmp_path / "t.png"
    code, out, err = run_cli(["regularity", "ternary-four-point", "--param-range", "1/15,1/9", "--exact", "--json",
                              "--plot", str(png), "--out", str(tmp_path)])
    assert code == 0, err
    j = json.loads(out)
    cert = json.loads(Path(j["certificate"]).read_text(encoding="utf-8"))
    check_certificate(cert)
    assert [f["product"] for f in j["functions"]] in (["1", "0"], ["1", "2"])
    (bp,) = j["breakpoints"]
    assert bp["why"] == "curves" and bp["at"]["isolating"] == ["1/11", "1/11"]
    (pt,) = [p for p in cert["claim"]["pieces"] if p["lower_end"] == p["upper_end"]]
    assert pt["value"] == "1/11" and pt["exact"] == {"smoothness": 2, "rho": "9/11"}
    w = fmpq(1, 12)
    k, p = next((k, p) for k, p in _function_pieces(cert) if fmpq(*map(int, p["lower_end"].split("/"))) <= w
                <= fmpq(*map(int, p["upper_end"].split("/"))))
    assert _F_at(_item(cert, k), w)(fmpq(7, 8)) == 0
    assert float(p["lower"]) <= 2 + math.log(8 / 7, 3) <= float(p["upper"])
    assert png.stat().st_size > 10_000


def test_documents_show_the_checked_function(left):
    from prover.render.regularity import regularity_documents

    docs = regularity_documents(left[0], ("md", "tex"), "x")
    # the curve of T_0 for w < 1/16 (see test_the_curves_of_the_four_point_scheme), from the checked item
    assert "\\mu^{2} - \\mu + 4w = 0" in docs["md"] and "**exactly**" in docs["md"]
    assert "1 - \\log_{2} \\rho(T_{0}(w))" in docs["md"] and "\\textbf{exactly}" in docs["tex"]
    cert = copy.deepcopy(left[0])
    _item(cert, _function_pieces(cert)[0][0])["curve"]["terms"][0][2] = "7"
    with pytest.raises(Exception):  # a tampered curve is never shown
        regularity_documents(cert, ("md",), "x")


def test_versions(left):
    cert = copy.deepcopy(left[0])
    cert["version"] = 5
    rejects(cert, "unsupported version 5")
    cert["version"] = 2
    rejects(cert, "no longer accepted")


def test_a_plain_band_keeps_version_3(tmp_path):
    # without --exact nothing of version 4 is used: the same bytes as before (committed artifacts unchanged)
    code, out, err = run_cli(["regularity", "ternary-four-point", "--param-range", "1/12,1/10", "--points", "1",
                              "--json", "--out", str(tmp_path)])
    assert code == 0, err
    cert = json.loads(Path(json.loads(out)["certificate"]).read_text(encoding="utf-8"))
    assert cert["version"] == 3 and "breakpoints" not in cert["claim"]
    check_certificate(cert)


@pytest.mark.slow
def test_negative_weights_give_the_same_function(tmp_path):
    # on [-1/4, -1/8] the regularity is exactly -log2 mu, mu^2 - mu/2 + w = 0 (rho(T_0) of ΔS: l = 0, the top
    # difference scheme ΔDS carries 2 mu), i.e. 2 - log2(1 + sqrt(1 - 16w)) as for 0 < w < 1/16; at w = -1/4 the
    # one-value answer 2 - log2(1 + sqrt 5) (README; `prover regularity four-point --set w=-1/4`), mu = (1 + sqrt 5)/4
    code, out, err = run_cli(["regularity", "four-point", "--param-range=-1/4,-1/8", "--exact", "--json",
                              "--out", str(tmp_path)])
    assert code == 0, err
    cert = json.loads(Path(json.loads(out)["certificate"]).read_text(encoding="utf-8"))
    check_certificate(cert)
    k, p = _function_pieces(cert)[0]
    assert p["lower_end"] == "-1/4" and p["smoothness"] == 0 and p["function"]["top_word"] in ("0", "1")
    item = _item(cert, k)
    assert _F_at(item, fmpq(-1, 4)) * 4 == fmpq_poly([-1, -2, 4])  # 4 mu^2 - 2 mu - 1
    a, b, m1, m2 = _box_at(item, fmpq(-1, 4))
    assert count_roots(fmpq_poly([-1, -2, 4]), m1, m2, True, True) == 1
    assert float(p["lower"]) <= 2 - math.log2(1 + math.sqrt(5)) <= float(p["upper"])


@pytest.mark.slow
def test_the_c1_end_is_an_exact_breakpoint():
    # Hechler-Mößner-Reif (2009), JSR.md §2: the 4-point scheme is C^1 iff 0 < w < w*, 32 w*^3 + 4 w* - 1 = 0;
    # the exact piece of ΔDS (T_0 T_1, l = 1) ends before w*, an exact piece of ΔS (l = 0) starts after it, and
    # F_left(w, 1) = 1 - 4w - 32w^3 has w* as its only root between them
    cert, pieces, breaks = _cert((9, 50), (1, 5), max_runs=2)
    check_certificate(cert)
    (bp,) = cert["claim"]["breakpoints"]
    assert bp["why"] == "smoothness" and bp["at"]["minpoly"] == [-1, 4, 0, 32]
    assert abs(float(bp["at"]["decimal"]) - 0.19272925) < 1e-8
    bad = copy.deepcopy(cert)
    q = fmpq(*map(int, bad["claim"]["pieces"][bp["left"]]["upper_end"].split("/")))
    bad["claim"]["breakpoints"][0]["at"] = {"decimal": f"{Decimal(int(q.p)) / Decimal(int(q.q)):.18f}", "minpoly": [-int(q.p), int(q.q)],
                                            "isolating": [str(q), str(q)], "latex": f"\\frac{{{q.p}}}{{{q.q}}}"}
    rejects(bad, "is not the only real root of F_left(w, 1)")
