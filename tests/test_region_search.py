"""The box search of two-parameter regions (prover/methods/plane/quadtree.py, polytope.py): the all-bases
gauge, polytopes without linear programs, the float prefilter, ``--jobs`` and ``--max-boxes`` (issue 19).

Corner cutting C^0 (DGL88 §5.1): T_0 = [[1-a, 0], [b, a-b]], T_1 = [[a-b, 1-a], [0, b]] (the matrices of
ΔS, JSR.md §1), affine in (a, b), so their Bernstein coefficient matrices on a box are the matrices at its
four corners.
"""

from __future__ import annotations

import copy
import json
from concurrent.futures import ProcessPoolExecutor
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from flint import fmpq

from cli_helpers import run_cli
from prover.certificates.common import dumps
from prover.check import check_certificate
from prover.check.region import classify_point
from prover.errors import CheckFailure
from prover.input.spec import load_scheme
from prover.methods.jsr.polytope_search import lp_norm
from prover.methods.plane.family import plane_family
from prover.methods.plane.polytope import SmallGauge, box_polytope_small, control_matrices, fit_small, mixed_estimate
from prover.methods.plane.quadtree import Hints, RegionSearch, box_of
from prover.workflows.decide_region import run_decide_region


@pytest.fixture(scope="module")
def fam():
    return plane_family(load_scheme("corner-cutting", plane=True), 0)


def _T(a, b):
    return [np.array([[1 - a, 0], [b, a - b]]), np.array([[a - b, 1 - a], [0, b]])]


def test_small_gauge_is_the_lp_gauge():
    """min Σ|c| s.t. Vc = x has a basic optimal solution (LP theory), so it is the least Σ|V_S⁻¹ x| over
    the bases S: the all-bases gauge equals HiGHS's value."""
    rng = np.random.default_rng(7)
    for N, n in [(2, 7), (3, 6), (2, 2)]:
        V = rng.normal(size=(N, n))
        X = rng.normal(size=(N, 5))
        g = SmallGauge(V)
        vals, order = g.values(X, best=3)
        for q in range(5):
            want, _ = lp_norm(V, X[:, q])
            assert abs(vals[q] - want) < 1e-9 * max(1, want)
            s = order[0, q]
            assert abs(np.abs(g.inv[s] @ X[:, q]).sum() - vals[q]) < 1e-12
        # one more vertex: the gauge can only drop, and a vertex has gauge <= 1
        g.add(X[:, 0])
        assert g.value(X[:, 0]) <= 1 + 1e-12
        assert all(g.values(X)[0] <= vals + 1e-12)


def test_mixed_estimate_is_a_product_bound():
    # T_0 T_1 at (a, b) = (1/2, 1/4) in floats, and mixing two points can exceed each point's own estimate
    t = _T(0.5, 0.25)
    p = t[0] @ t[1]
    assert mixed_estimate(t, 2) >= max(abs(np.linalg.eigvals(p))) ** 0.5 - 1e-15
    assert mixed_estimate(t, 1) == pytest.approx(max(abs(np.linalg.eigvals(m)).max() for m in t))


def _single_box_certificate(fam_cert, box, poly):
    """A region certificate whose window is the box and whose one leaf ("") is proved by ``poly``."""
    cert = copy.deepcopy(fam_cert)
    cert["claim"]["window"] = [["a", str(Fraction(int(box[0].p), int(box[0].q))), str(Fraction(int(box[1].p), int(box[1].q)))],
                               ["b", str(Fraction(int(box[2].p), int(box[2].q))), str(Fraction(int(box[3].p), int(box[3].q)))]]
    area = (box[1] - box[0]) * (box[3] - box[2])
    cert["claim"]["areas"] = {"window": str(area), "proved": str(area), "refuted": "0", "undecided": "0",
                              "proved_fraction": "1", "refuted_fraction": "0", "undecided_fraction": "0"}
    cert["refuted_sets"] = []
    cert["boxes"] = {"proved": [["", {"vertices": [[str(x) for x in v] for v in poly.vertices],
                                      "bases": [list(b) for b in poly.bases]}]], "refuted": [], "undecided": []}
    return cert


@pytest.fixture(scope="module")
def small_cert(tmp_path_factory):
    out = tmp_path_factory.mktemp("small")
    res = run_decide_region(load_scheme("corner-cutting", plane=True), 0, ["a=1/64,1/8,b=1/4,1/2"],
                            area_gap=Fraction(1, 10), out=str(out))
    return res.cert


def test_polytope_without_lp_checked(fam, small_cert):
    """Near the edge a = 0 (ρ(T_0) = 1 - a → 1; L-step norms converge slowly) a box is proved by a polygon
    found without linear programs, and the independent checker accepts it on that box alone."""
    box = (fmpq(1, 32), fmpq(1, 16), fmpq(1, 4), fmpq(9, 32))
    centre = _T(3 / 64, 17 / 64)
    poly, tried = box_polytope_small(fam, box, centre)
    assert poly is not None and tried == poly.vertices
    assert len(poly.bases) == 4 * 2 * len(poly.vertices)  # one basis per (corner, matrix, vertex)
    cert = _single_box_certificate(small_cert, box, poly)
    assert check_certificate(cert)[-1].startswith("areas: proved 1")
    # the same vertices re-fitted on a sub-box (a hint for a child) still prove, with their own bases
    sub = (fmpq(1, 32), fmpq(3, 64), fmpq(1, 4), fmpq(17, 64))
    child = fit_small(poly.vertices, control_matrices(fam, sub))
    assert child is not None and check_certificate(_single_box_certificate(small_cert, sub, child))
    # tampered: the polytope moved to a box touching a = 0, where ρ(T_0) = 1; a basis swapped
    edge = (fmpq(0), fmpq(1, 32), fmpq(1, 4), fmpq(9, 32))
    with pytest.raises(CheckFailure, match="outside the open polytope"):
        check_certificate(_single_box_certificate(small_cert, edge, poly))
    bad = _single_box_certificate(small_cert, box, poly)
    bases = bad["boxes"]["proved"][0][1]["bases"]
    k = next(k for k, b in enumerate(bases) if b != bases[0])
    bases[k], bases[0] = bases[0], bases[k]
    with pytest.raises(CheckFailure, match="outside the open polytope|is singular"):
        check_certificate(bad)


def test_prefilter_no_proof_where_a_product_refutes(fam):
    """A box with a corner on a = 0 (ρ(T_0) = 1) is never proved: it is split (or refuted), whatever the hints."""
    s = RegionSearch(fam, (fmpq(0), fmpq(2), fmpq(-1), fmpq(1)), Fraction(1, 100))
    for path in ["000", "0020", "00200"]:
        x0 = box_of(s.window, path)[0]
        assert x0 == 0
        assert s.classify(path, Hints()).status in ("split", "refuted")
    # det(I - T_0) = a (1 - a + b) <= 0 on the box 0 ... : a box with a < 0 is refuted by T_0
    s2 = RegionSearch(fam, (fmpq(-1, 2), fmpq(-1, 4), fmpq(0), fmpq(1, 4)), Fraction(1, 100))
    out = s2.classify("", Hints())
    assert out.status == "refuted" and out.key == ("0", "eigenvalue >= 1")


def test_classify_depends_on_path_and_hints_only(fam):
    s = RegionSearch(fam, (fmpq(0), fmpq(2), fmpq(-1), fmpq(1)), Fraction(1, 100))
    path = "0122"  # a box inside 0 < a < 1 near b = 0 ... whatever it is, twice the same answer
    first = s.classify(path, Hints())
    s.classify("3", Hints())
    again = s.classify(path, Hints())
    assert (first.status, first.steps, first.key) == (again.status, again.steps, again.key)


def test_jobs_byte_identical(tmp_path):
    """--jobs: the boxes of a block are classified in worker processes, the results taken in path order:
    the same certificate bytes as without workers."""
    spec = load_scheme("corner-cutting", plane=True)
    one = run_decide_region(spec, 0, ["a=0,1", "b=-1/2,1/2"], area_gap=Fraction(1, 10), out=str(tmp_path / "one"))
    with ProcessPoolExecutor(max_workers=2) as pool:
        two = run_decide_region(spec, 0, ["a=0,1", "b=-1/2,1/2"], area_gap=Fraction(1, 10), out=str(tmp_path / "two"),
                                executor=pool)
    assert Path(one.path).read_bytes() == Path(two.path).read_bytes()
    assert dumps(one.cert) == dumps(two.cert)
    assert any(isinstance(e, dict) for _, e in one.cert["boxes"]["proved"])  # polytopes crossed the pickles
    assert len(one.cert["boxes"]["proved"]) + len(one.cert["boxes"]["refuted"]) > 64  # more than one block


def test_max_boxes_deterministic_budget(tmp_path):
    spec = load_scheme("corner-cutting", plane=True)
    a = run_decide_region(spec, 0, [], area_gap=Fraction(1, 100), out=str(tmp_path / "a"), max_boxes=100)
    b = run_decide_region(spec, 0, [], area_gap=Fraction(1, 100), out=str(tmp_path / "b"), max_boxes=100)
    assert a.stopped == "box limit" and a.cert["generator"]["stopped"] == "box limit"
    assert Path(a.path).read_bytes() == Path(b.path).read_bytes()
    assert Fraction(a.cert["claim"]["areas"]["undecided_fraction"]) > Fraction(1, 100)
    check_certificate(a.cert)
    # a larger budget decides more; the leaves still tile the window
    c = run_decide_region(spec, 0, [], area_gap=Fraction(1, 100), out=str(tmp_path / "c"), max_boxes=400)
    assert Fraction(c.cert["claim"]["areas"]["undecided_fraction"]) < Fraction(a.cert["claim"]["areas"]["undecided_fraction"])
    code, text, err = run_cli(["decide", "four-point", "--smoothness", "1", "--max-boxes", "10", "--out", tmp_path / "x"])
    assert code == 2 and "--max-boxes" in err and err.count("\n") == 1
    code, text, err = run_cli(["decide", "corner-cutting", "--smoothness", "0", "--max-boxes", "0", "--out", tmp_path / "x"])
    assert code == 2 and "--max-boxes" in err and err.count("\n") == 1
    assert not (tmp_path / "x").exists()


def _product_bound(a, b, K=10):
    """max ρ(P)^(1/k) over the products of length <= K of T_0, T_1 (floats; independent of the prover)."""
    T = _T(a, b)
    level, lo = [np.eye(2)], 0.0
    for k in range(1, K + 1):
        level = [M @ t for M in level for t in T]
        lo = max(lo, max(max(abs(np.linalg.eigvals(M))) for M in level) ** (1 / k))
    return lo


@pytest.mark.slow
def test_one_percent_soundness(tmp_path):
    """The issue-19 target run (≤ 1 % undecided on the default window): accepted, and on held-out points
    (a 15 × 15 grid, off the dyadic box corners) no proved point where a product of length <= 10 has
    ρ(P) >= 1, no refuted point where none has ρ(P)^(1/k) above 1 (JSR >= ρ(P)^(1/k), Rota-Strang)."""
    res = run_decide_region(load_scheme("corner-cutting", plane=True), 0, [], area_gap=Fraction(1, 100),
                            out=str(tmp_path))
    cert = res.cert
    assert Fraction(cert["claim"]["areas"]["undecided_fraction"]) <= Fraction(1, 100)
    assert res.stopped is None
    counts = {"proved": 0, "refuted": 0, "undecided": 0}
    for a in np.linspace(0.0123, 1.9877, 15):
        for b in np.linspace(-0.9877, 0.9877, 15):
            p = (Fraction(a).limit_denominator(10**4), Fraction(b).limit_denominator(10**4))
            verdict, _ = classify_point(cert, p)
            counts[verdict] += 1
            lo = _product_bound(float(p[0]), float(p[1]))
            if verdict == "proved":
                assert lo < 1 - 1e-9, p
            elif verdict == "refuted":
                assert lo > 1 - 1e-9, p
    assert counts["proved"] > 0.4 * 15 * 15 and counts["refuted"] > 0.5 * 15 * 15


def test_jobs_cli(tmp_path):
    args = ["decide", "corner-cutting", "--smoothness", "0", "--area-gap", "1/4", "--json"]
    code, one, err = run_cli(args + ["--out", tmp_path / "one"])
    assert code == 0, err
    code, two, err = run_cli(args + ["--jobs", "2", "--out", tmp_path / "two"])
    assert code == 0, err
    assert Path(json.loads(one)["certificate"]).read_bytes() == Path(json.loads(two)["certificate"]).read_bytes()


def test_time_limit_inside_a_block(tmp_path):
    """--time-limit is checked between boxes, also inside a block (a block of slow boxes must not overrun it):
    the boxes classified by then stay, the rest is undecided, and the certificate is accepted."""
    spec = load_scheme("corner-cutting", plane=True)
    res = run_decide_region(spec, 0, [], area_gap=Fraction(1, 1000), out=str(tmp_path), time_limit=1.0)
    assert res.stopped == "time limit"
    check_certificate(res.cert)
    b = res.cert["boxes"]
    assert b["proved"] and b["undecided"]
