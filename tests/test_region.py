"""Two free parameters, sum rules on the whole plane: boxes of a window (issue 19).

DGL88 §5.1, corner cutting S(a, b) ((5.1)–(5.9)): f_{2i} = a f_i + (1-a) f_{i+1},
f_{2i+1} = b f_i + (1-b) f_{i+1}.  Its difference scheme has the rules (a-b) Δ_i and
b Δ_i + (1-a) Δ_{i+1} ((5.3)), so the 1-step norm is max{|a-b|, |b| + |1-a|}, which is
max{a-b, 1-(a-b)} < 1 for 1 >= a > b >= 0 ((5.4)–(5.5)): C^0 there.  The matrices of ΔS are
T_0 = [[1-a, 0], [b, a-b]], T_1 = [[a-b, 1-a], [0, b]] (JSR.md §1), with eigenvalues 1-a, a-b, b:
rho(T_e) >= 1 refutes C^0 on a <= 0, a >= 2, |a-b| >= 1, |b| >= 1 (JSR.md §2).
"""

from __future__ import annotations

import copy
import json
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from flint import fmpq, fmpq_mpoly_ctx

from cli_helpers import run_cli
from prover.algebra.bernstein2 import bernstein_rows, dense_rows
from prover.certificates.region import box_corners, region_plain
from prover.check import check_certificate
from prover.check.region import classify_point
from prover.errors import CheckFailure

GAP = "1/5"


@pytest.fixture(scope="module")
def region(tmp_path_factory):
    out = tmp_path_factory.mktemp("region")
    code, text, err = run_cli(["decide", "corner-cutting", "--smoothness", "0", "--area-gap", GAP, "--out", out,
                               "--json"])
    assert code == 0, err
    data = json.loads(text)
    cert = json.loads(Path(data["certificate"]).read_text())
    return out, data, cert


def _float_bounds(a, b, K=8):
    """An independent float computation: (max rho(P)^(1/k) over products of length <= K,
    min over L <= K of the L-step column-sum norm ^(1/L)) of T_0, T_1 above."""
    T = [np.array([[1 - a, 0], [b, a - b]]), np.array([[a - b, 1 - a], [0, b]])]
    level, lo, up = [np.eye(2)], 0.0, np.inf
    for k in range(1, K + 1):
        level = [M @ t for M in level for t in T]
        lo = max(lo, max(max(abs(np.linalg.eigvals(M))) for M in level) ** (1 / k))
        up = min(up, max(np.abs(M).sum(0).max() for M in level) ** (1 / k))
    return lo, up


def test_bernstein_bounds_values_and_corners():
    ctx = fmpq_mpoly_ctx.get(("a", "b"), "lex")
    a, b = ctx.gens()
    p = a ** 2 * b - 3 * a * b + b ** 2 / 2 - 1
    box = (fmpq(-1, 2), fmpq(1, 4), fmpq(1, 3), fmpq(1))
    beta = bernstein_rows(dense_rows([p.to_dict()], (2, 2)), (2, 2), box)[0]
    # tensor Bernstein form: the corner coefficients are the values at the corners (Farin)
    assert beta[0] == p(box[0], box[2]) and beta[2] == p(box[0], box[3])
    assert beta[6] == p(box[1], box[2]) and beta[8] == p(box[1], box[3])
    for x, y in [(fmpq(-1, 3), fmpq(1, 2)), (fmpq(0), fmpq(2, 3)), (fmpq(1, 5), fmpq(9, 10))]:
        assert min(beta) <= p(x, y) <= max(beta)
    # one variable: x^2 on [0, 1] has Bernstein coefficients 0, 0, 1
    assert bernstein_rows(dense_rows([{(2, 0): 1}], (2, 0)), (2, 0), (fmpq(0), fmpq(1), fmpq(0), fmpq(1)))[0] == \
        [0, 0, 1]


def test_default_window_and_accepted(region):
    out, data, cert = region
    # the strips |1-a| < 1, |a-b| < 1, |b| < 1 (the eigenvalues of T_0, T_1) have the bounding box [0,2] x [-1,1]
    assert cert["claim"]["window"] == [["a", "0", "2"], ["b", "-1", "1"]]
    assert check_certificate(cert)[-1].startswith("areas: proved")
    code, text, err = run_cli(["check", data["certificate"]])
    assert code == 0 and "ACCEPTED" in text, err
    code, text, err = run_cli(["render", data["certificate"], "--out", out / "md"])
    assert code == 0, err
    md = (out / "md" / Path(data["certificate"]).with_suffix(".md").name).read_text()
    assert "| window | 0 ≤ a ≤ 2, -1 ≤ b ≤ 1 (area 4) |" in md
    assert "| 0 | eigenvalue >= 1 | `-a^2 + a*b + a` |" in md  # det(I - T_0) = a (1 - a + b)


def test_areas_add_up(region):
    ar = region[2]["claim"]["areas"]
    assert Fraction(ar["proved"]) + Fraction(ar["refuted"]) + Fraction(ar["undecided"]) == Fraction(ar["window"]) == 4
    assert Fraction(ar["undecided_fraction"]) <= Fraction(GAP)
    # the exact C^0 region contains the rectangle |1-a| + |b| < 1, |a-b| < 1 of area 1 (the 1-step norm)
    # and lies inside the strips: proved area <= 4 - refuted area
    assert Fraction(ar["proved"]) > Fraction(1, 2)  # more than DGL88's triangle 1 >= a > b >= 0
    assert Fraction(ar["refuted"]) >= 2


def test_points_proved_refuted_never_both(region):
    cert = region[2]
    # DGL88 (5.4)-(5.5): well inside 1 >= a > b >= 0
    for p in [(Fraction(1, 2), Fraction(1, 4)), (Fraction(3, 4), Fraction(1, 4)), (Fraction(5, 8), Fraction(3, 8))]:
        assert classify_point(cert, p)[0] == "proved", p
    # rho(T_0) >= 1: a = 0 (eigenvalue 1 - a = 1), a - b = 1 (eigenvalue a - b = 1)
    for p in [(Fraction(0), Fraction(1, 2)), (Fraction(3, 2), Fraction(1, 2)), (Fraction(1, 4), Fraction(-7, 8))]:
        verdict, detail = classify_point(cert, p)
        assert verdict == "refuted", p
    # held-out points against the independent float computation: nothing proved where a product refutes
    for a in np.linspace(0.013, 1.987, 17):
        for b in np.linspace(-0.987, 0.987, 17):
            p = (Fraction(a).limit_denominator(1000), Fraction(b).limit_denominator(1000))
            verdict, _ = classify_point(cert, p)
            lo, up = _float_bounds(float(p[0]), float(p[1]))
            if verdict == "proved":
                assert lo < 1 - 1e-9, p
            elif verdict == "refuted":
                assert lo > 1 - 1e-9 and up > 1 - 1e-9, p


def test_plain_data(region):
    plain = region_plain(region[2])
    assert plain["params"] == ["a", "b"] and plain["window"] == [0, 2, -1, 1]
    total = sum((x1 - x0) * (y1 - y0) for k in ("proved", "refuted", "undecided") for x0, x1, y0, y1 in plain[k])
    assert total == 4
    assert box_corners((Fraction(0), Fraction(2), Fraction(-1), Fraction(1)), "3") == (1, 2, 0, 1)


def _rejects(cert, change, what):
    bad = copy.deepcopy(cert)
    change(bad)
    with pytest.raises(CheckFailure, match=what):
        check_certificate(bad)


def _leaves(cert):
    b = cert["boxes"]
    return ({p: ("proved", L) for p, L in b["proved"]} | {p: ("refuted", c) for p, c in b["refuted"]}
            | {p: ("undecided", None) for p in b["undecided"]})


def test_tampered_boxes_rejected(region):
    cert = region[2]
    window = (Fraction(0), Fraction(2), Fraction(-1), Fraction(1))

    # a refuted box claimed proved (it contains points with rho(T_e) >= 1)
    path, c = cert["boxes"]["refuted"][0]

    def refuted_as_proved(bad):
        bad["boxes"]["refuted"].remove([path, c])
        bad["boxes"]["proved"] = sorted(bad["boxes"]["proved"] + [[path, 1]])
    _rejects(cert, refuted_as_proved, "Bernstein bound >= 1")

    # a proved box enlarged past the boundary: a proved leaf grown to its ancestor at depth 1 (the quarter of the
    # window holding it), the leaves inside removed; each quarter has a corner where an eigenvalue 1-a, a-b or b of
    # T_0, T_1 has modulus >= 1, so every L-step norm, at least rho(T_e)^L, is >= 1 there
    p, L = next(e for e in cert["boxes"]["proved"] if isinstance(e[1], int))
    top = p[:1]
    x0, x1, y0, y1 = box_corners(window, top)
    assert any(max(abs(1 - a), abs(a - b), abs(b)) >= 1 for a in (x0, x1) for b in (y0, y1))

    def enlarged(bad):
        for key in ("proved", "refuted"):
            bad["boxes"][key] = [e for e in bad["boxes"][key] if not e[0].startswith(top)]
        bad["boxes"]["undecided"] = [q for q in bad["boxes"]["undecided"] if not q.startswith(top)]
        bad["boxes"]["proved"] = sorted(bad["boxes"]["proved"] + [[top, L]])
    _rejects(cert, enlarged, "Bernstein bound >= 1")

    # a changed L: L = 1 on a proved box whose centre has 1-step norm max{|a-b|, |b| + |1-a|} >= 1 (DGL88 (5.4))
    def one_step(p):
        x0, x1, y0, y1 = box_corners(window, p)
        a, b = (x0 + x1) / 2, (y0 + y1) / 2
        return max(abs(a - b), abs(b) + abs(1 - a))
    k, (p, L) = next((k, e) for k, e in enumerate(cert["boxes"]["proved"])
                     if isinstance(e[1], int) and e[1] > 1 and one_step(e[0]) >= 1)

    def changed_l(bad):
        bad["boxes"]["proved"][k][1] = 1
    _rejects(cert, changed_l, "Bernstein bound >= 1")

    # a leaf dropped, or repeated
    _rejects(cert, lambda bad: bad["boxes"]["undecided"].pop(0), "do not cover the window")
    _rejects(cert, lambda bad: bad["boxes"]["proved"].insert(0, [cert["boxes"]["proved"][0][0][:-1], 1]), "contains leaf")


def test_tampered_sets_and_areas_rejected(region):
    cert = region[2]

    def wrong_polynomial(bad):
        t = bad["refuted_sets"][0]["polynomial"][0]
        t[2] = str(Fraction(t[2]) * 2)
    _rejects(cert, wrong_polynomial, "is not the polynomial of")

    def wrong_test(bad):
        s = bad["refuted_sets"][0]
        s["test"] = "det >= 1" if s["test"] != "det >= 1" else "eigenvalue >= 1"
    _rejects(cert, wrong_test, "is not the polynomial of")

    def areas(bad):
        ar = bad["claim"]["areas"]
        ar["proved"], ar["undecided"] = ar["undecided"], ar["proved"]
    _rejects(cert, areas, "claim.areas")

    def window(bad):
        bad["claim"]["window"][0][2] = "3"
    _rejects(cert, window, "Bernstein bound >= 1|is not <= 0 on it|claim.areas|outside the open polytope")


def test_query_cli(region):
    path = region[1]["certificate"]
    code, text, err = run_cli(["query", path, "--at", "a=1/2,b=1/4", "--json"])
    assert code == 0, err
    data = json.loads(text)
    assert data["verdict"] == "proved" and data["condition"] is None
    code, text, err = run_cli(["query", path, "--at", "b=1/2,a=0", "--json"])
    data = json.loads(text)
    # a = 0: det(I - T_0) = a (1 - a + b) = 0 <= 0 (eigenvalue 1 - a = 1)
    assert data["verdict"] == "refuted" and data["condition"]["value"] == "0"
    code, text, err = run_cli(["query", path, "--at", "a=1/2,b=1/4"])
    assert code == 0 and text.startswith("a = 1/2, b = 1/4: proved")
    for bad in ["a=1/2", "a=1/2,c=1", "a=x,b=1", "a=1,a=2,b=0"]:
        code, text, err = run_cli(["query", path, "--at", bad])
        assert code == 2 and err.count("\n") == 1 and "Traceback" not in err, (bad, err)


def test_window_forms_and_errors(tmp_path):
    args = ["decide", "corner-cutting", "--smoothness", "0", "--area-gap", "1/2", "--json"]
    code, one, err = run_cli(args + ["--window", "a=1/4,3/4,b=0,1/2", "--out", tmp_path / "one"])
    assert code == 0, err
    code, two, err = run_cli(args + ["--window", "b=0,1/2", "--window", "a=1/4,3/4", "--out", tmp_path / "two"])
    assert code == 0, err
    c1 = Path(json.loads(one)["certificate"]).read_bytes()
    c2 = Path(json.loads(two)["certificate"]).read_bytes()
    assert c1 == c2  # the same window, deterministic bytes
    for bad in (["--window", "a=0,1"], ["--window", "a=1,0,b=0,1"], ["--window", "c=0,1,b=0,1"],
                ["--window", "a=0,1,a=0,2"], ["--window", "a=0,x,b=0,1"]):
        code, text, err = run_cli(args + bad + ["--out", tmp_path / "bad"])
        assert code == 2 and err.count("\n") == 1, (bad, err)
    assert not (tmp_path / "bad").exists()
    code, text, err = run_cli(["decide", "four-point", "--smoothness", "1", "--window", "w=0,1", "--out", tmp_path])
    assert code == 2 and "--window" in err
    # six-point-family C^1: the matrices are not triangular, no bounded default: ask for the window
    code, text, err = run_cli(["decide", "six-point-family", "--smoothness", "1", "--out", tmp_path / "six"])
    assert code == 2 and "--window b=LO,HI --window c=LO,HI" in err and err.count("\n") == 1
    assert not (tmp_path / "six").exists()


@pytest.fixture(scope="module")
def near_edge(tmp_path_factory):
    """A window near the edge a = 0 of the C^0 region, where rho(T_0) = 1 - a tends to 1 and the L-step
    norms converge slowly: invariant polytopes prove boxes there (JSR.md §3)."""
    out = tmp_path_factory.mktemp("edge")
    code, text, err = run_cli(["decide", "corner-cutting", "--smoothness", "0", "--window", "a=1/64,1/8,b=1/4,1/2",
                               "--area-gap", "1/10", "--out", out, "--json"])
    assert code == 0, err
    return json.loads(Path(json.loads(text)["certificate"]).read_text())


def test_polytope_boxes(near_edge):
    cert = near_edge
    polys = [k for k, (_, e) in enumerate(cert["boxes"]["proved"]) if isinstance(e, dict)]
    assert polys and Fraction(cert["claim"]["areas"]["undecided_fraction"]) <= Fraction(1, 10)
    k = polys[0]

    def moved_vertex(bad):
        v = bad["boxes"]["proved"][k][1]["vertices"][0]
        v[0] = str(Fraction(v[0]) * 3)
    _rejects(cert, moved_vertex, "maps it outside the open polytope|is singular")

    def dropped_basis(bad):
        bad["boxes"]["proved"][k][1]["bases"].pop()
    _rejects(cert, dropped_basis, "one basis per")

    def enlarged(bad):  # the polytope box grown to the whole window (it reaches a = 1/64 ... and beyond its box)
        bad["boxes"] = {"proved": [["", bad["boxes"]["proved"][k][1]]], "refuted": [], "undecided": []}
    bad = copy.deepcopy(cert)
    enlarged(bad)
    bad["claim"]["window"] = [["a", "0", "1/8"], ["b", "1/4", "1/2"]]  # a = 0: rho(T_0) = 1, no norm is < 1
    with pytest.raises(CheckFailure, match="outside the open polytope"):
        check_certificate(bad)


@pytest.mark.slow
def test_six_point_family_c1_slice_c0(tmp_path):
    """six-point-family (b, c) C^1 (the sum rules (1+z)^2 | alpha hold identically): on the line c = 0 it is
    the 4-point scheme with w = -b, C^1 exactly for 0 < w < w*, w* the real root of 32w^3 + 4w - 1
    (Hechler, Mößner, Reif, Linear Algebra Appl. 430 (2009); JSR.md §2).  The boxes must agree on the slice:
    no proved box meets c = 0 outside -w* < b < 0, no refuted box meets it inside."""
    code, text, err = run_cli(["decide", "six-point-family", "--smoothness", "1", "--window", "b=-1/4,0",
                               "--window", "c=-1/32,1/32", "--area-gap", "1/4", "--out", tmp_path, "--json"])
    assert code == 0, err
    cert = json.loads(Path(json.loads(text)["certificate"]).read_text())
    roots = [r.real for r in np.roots([32, 0, 4, -1]) if abs(r.imag) < 1e-12]
    w_star = roots[0]  # 0.19272...
    assert abs(w_star - 0.1927292) < 1e-6
    window = (Fraction(-1, 4), Fraction(0), Fraction(-1, 32), Fraction(1, 32))
    seen = {"proved": 0, "refuted": 0}
    for key in ("proved", "refuted"):
        for path, _ in cert["boxes"][key]:
            x0, x1, y0, y1 = box_corners(window, path)
            if not y0 <= 0 <= y1:
                continue
            seen[key] += 1
            if key == "proved":
                assert -w_star < x0 and x1 <= 0, (x0, x1)
            else:
                assert x1 <= -w_star or x0 >= 0, (x0, x1)
    assert seen["proved"] > 0


def test_work_limits_before_evaluation(region):
    """A hostile file gets a verdict at once: sizes and the Bernstein work are bounded before any evaluation
    (prover/check/limits.py MAX_REGION_*)."""
    cert = region[2]

    def big_l(bad):
        bad["boxes"]["proved"][0][1] = 11
    _rejects(cert, big_l, "MAX_REGION_STEPS")

    def deep(bad):
        bad["boxes"]["undecided"][0] = "0" * 25
    _rejects(cert, deep, "MAX_REGION_DEPTH")

    def many(bad):  # 4^8 leaves at L = 10: far above MAX_REGION_WORK
        paths = [""]
        for _ in range(8):
            paths = [p + d for p in paths for d in "0123"]
        bad["boxes"] = {"proved": [[p, 10] for p in paths], "refuted": [], "undecided": []}
    _rejects(cert, many, "MAX_REGION_WORK")


def test_box_domain_in_the_registry():
    """The box domain's evidence kinds enter through the registry (prover/methods/registry.py BOX) and point to the
    checker module registered for the format (prover/check/kinds.py)."""
    import importlib

    from prover.check import kinds
    from prover.methods import registry
    names = [e.name for e in registry.BOX]
    assert names == ["box-step-norm", "box-polytope", "box-product"]
    for e in registry.BOX:
        module, func = e.check.split(":")
        assert getattr(importlib.import_module(module), func) is kinds.FORMATS["prover-region-certificate"].walker
    assert "L-step operator of ΔD^0 S" in registry.entry("box-step-norm").statement_for(0)
