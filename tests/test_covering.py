"""Rows proved below 1 on a rational cover (prover/methods/dgl/covering.py) and their
place in contractivity regions and certificates (prover/methods/dgl/contract.py)."""

import copy
import json

import pytest
from flint import fmpq, fmpq_poly
from hypothesis import HealthCheck, given, settings, strategies as st

from prover.exact.algebraic import RealAlgebraic
from prover.certificates.dgl import build_certificate, dumps
from prover.check import check_certificate
from prover.methods.dgl.contract import contractivity_region
import numpy as np
from prover.methods.dgl.covering import FloatNorms, covering_depth, covering_depths, cover_of, plain_row, row_bound
from prover.algebra.derive import derived_symbol
from prover.errors import CheckFailure
from prover.exact.region import Interval
from prover.methods.dgl.smoothness import analyse_smoothness
from prover.input.spec import SchemeSpec, load_scheme
from test_random_schemes import parameterised_scheme

W = fmpq_poly([0, 1])  # the parameter


def four_point_gamma(t):
    return derived_symbol(load_scheme("four-point").scheme.symbol, 0, t)


def test_row_bound_is_an_upper_bound_and_tight_for_constants():
    # entries 1/4 and w - 1/2 on [0, 1]: max of 1/4 + |w - 1/2| is 3/4 at both ends
    entries = [fmpq_poly([fmpq(1, 4)]), W - fmpq(1, 2)]
    assert row_bound(entries, fmpq(0), fmpq(1)) == fmpq(3, 4)
    # w^2 on [-1, 1]: centred at 0 the bound is h^2 = 1, the true maximum
    assert row_bound([W * W], fmpq(-1), fmpq(1)) == 1
    # on [1, 3], w^2 - 4 w has max |.| = 4 at w = 2; the centred form gives 4 + 1
    assert row_bound([W * W - 4 * W], fmpq(1), fmpq(3)) == 5


@settings(max_examples=40, deadline=None)
@given(st.lists(st.fractions(-2, 2, max_denominator=9), min_size=1, max_size=5),
       st.fractions(-2, 2, max_denominator=16), st.fractions(0, 1, max_denominator=16))
def test_row_bound_dominates_the_norm_at_sample_points(cs, a, width):
    p = fmpq_poly([fmpq(c.numerator, c.denominator) for c in cs])
    lo = fmpq(a.numerator, a.denominator)
    hi = lo + fmpq(width.numerator, width.denominator)
    b = row_bound([p, 3 * p - 1], lo, hi)
    for k in range(5):
        x = lo + (hi - lo) * k / 4
        assert abs(p(x)) + abs(3 * p(x) - 1) <= b


def test_covering_depth_is_the_least_that_works():
    # N = |w| on [-3/4, 3/4]: one piece gives 3/4 < 1; N = |2w| needs pieces of
    # half-width < 1/2 around each point... and is 3/2 > 1 at the ends: never.
    cover = [(fmpq(-3, 4), fmpq(3, 4))]
    assert covering_depth([W], cover) == 0
    assert covering_depth([2 * W], cover) is None
    # N = 1/2 + w^2 on [-1/2, 1/2]: max 3/4; centred form on the whole piece 3/4
    assert covering_depth([fmpq(1, 2) + W * W], cover=[(fmpq(-1, 2), fmpq(1, 2))]) == 0
    # N = |w - 1/5| + |w + 1/5| on [-1/2, 1/2]: max 1 at the ends, not < 1
    assert covering_depth([W - fmpq(1, 5), W + fmpq(1, 5)], [(fmpq(-1, 2), fmpq(1, 2))]) is None
    # 9/10 (1 - w^2) on [-1/2, 1/2]: max 9/10, but the centred form needs pieces of
    # half-width 1/8 (9/10 (1 - m^2 + 2|m|h + h^2) < 1 for m = 1/8, 3/8; not for h = 1/4)
    assert covering_depth([fmpq(9, 10) * (1 - W * W)], [(fmpq(-1, 2), fmpq(1, 2))]) == 2


def test_covering_depths_takes_plain_data():
    # the picklable form used with --jobs: the same answers as on flint objects
    rows = [[W], [fmpq(1, 2) + W * W], [2 * W], [W / 3 - fmpq(1, 7), W * W / 5]]
    for cover in ([(fmpq(-3, 4), fmpq(3, 4))], [(fmpq(-1, 2), fmpq(1, 2)), (fmpq(1, 2), fmpq(2, 3))]):
        assert covering_depths([plain_row(r) for r in rows], cover) == [covering_depth(r, cover) for r in rows]


def test_cover_of_contains_the_closure_with_dyadic_ends():
    x = RealAlgebraic.from_rational(fmpq(1, 3))
    [(a, b)] = cover_of([Interval(RealAlgebraic.from_rational(fmpq(-1, 3)), x)])
    assert a <= fmpq(-1, 3) and b >= fmpq(1, 3) and b - a < fmpq(2, 3) + fmpq(1, 2**20)
    assert 2**24 % a.q == 0 and 2**24 % b.q == 0
    assert cover_of([Interval(None, x)]) is None
    assert cover_of([]) == []


@pytest.mark.parametrize("t,steps", [(1, 6), (2, 6), (1, 7)])
def test_four_point_region_is_the_same_with_and_without_the_cover(t, steps):
    # the cover changes the evidence, never the region (DGL88 Theorem 3.4 regions)
    g = four_point_gamma(t)
    full = contractivity_region(g, steps, cover_above=None)
    fast = contractivity_region(g, steps, cover_above=0)
    assert [(str(i.lower), str(i.upper)) for i in fast.region] == [(str(i.lower), str(i.upper)) for i in full.region]
    assert fast.covered and len(fast.rows) < len(full.rows) / 4
    assert not full.covered and not full.cover
    n = sum(len(r.row.residues) for r in fast.rows) + sum(len(c.row.residues) for c in fast.covered)
    assert n == 2**steps


@pytest.mark.parametrize("l,prange", [(0, (fmpq(-1, 2), fmpq(0))), (0, (fmpq(1, 4), fmpq(1, 2))), (1, None)])
def test_four_point_with_the_cover_on_every_operator(l, prange):
    # C^0 on parameter ranges (the cover inside the range) and C^1 (DGL88 (5.19) grows with L):
    # forced covers give the same answer as the full decomposition, and the checker accepts them
    spec = load_scheme("four-point")
    fast = analyse_smoothness(spec.scheme, l, 4, param_range=prange, cover_above=0)
    full = analyse_smoothness(spec.scheme, l, 4, param_range=prange, cover_above=None)
    assert repr(fast.region) == repr(full.region) and fast.region
    assert any(c.contractivity.covered for c in fast.contributions)
    check_certificate(json.loads(dumps(build_certificate(spec, fast))))


@pytest.mark.slow
@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(s=parameterised_scheme(), l=st.integers(0, 1), steps=st.integers(1, 3))
def test_random_schemes_with_the_cover_are_accepted_and_agree(s, l, steps):
    # every operator gets the cover (cover_above=0): same regions, certificate accepted
    spec = SchemeSpec(s, ("w",), (), "file:random.toml")
    fast = analyse_smoothness(s, l, steps, cover_above=0)
    full = analyse_smoothness(s, l, steps, cover_above=None)
    assert repr(fast.region) == repr(full.region)
    assert [repr(c.region) for c in fast.contributions] == [repr(c.region) for c in full.contributions]
    check_certificate(build_certificate(spec, fast))


# ---------------------------------------------------------------- the checker
@pytest.fixture(scope="module")
def covered_cert():
    # four-point C^0 at L = 6: 32 distinct rows per t, all but a few covered
    spec = load_scheme("four-point")
    return json.loads(dumps(build_certificate(spec, analyse_smoothness(spec.scheme, 0, 6))))


def contractivity(cert, t):
    return next(e for e in cert["evidence"] if e["kind"] == "contractivity" and e["t"] == t)


def test_covered_certificate_is_accepted(covered_cert):
    item = contractivity(covered_cert, 1)
    assert item["covered"] and item["cover"] and len(item["rows"]) <= 4
    assert any(g["depth"] > 0 for t in (1, 2) for g in contractivity(covered_cert, t)["covered"])
    check_certificate(covered_cert)


def _deepest(cert):
    return max(contractivity(cert, 1)["covered"] + contractivity(cert, 2)["covered"], key=lambda g: g["depth"])


def _move_decomposed_row(c):
    item = contractivity(c, 1)
    row = item["rows"].pop(item["binding"][0]["lower"]["rows"][0])  # a row with norm 1 at the end
    item["covered"].append({"residues": row["residues"], "depth": 8})


def _merge_groups(c):
    cov = contractivity(c, 1)["covered"]
    a, b = cov.pop(0), cov.pop(0)
    cov.append({"residues": a["residues"] + b["residues"], "depth": max(a["depth"], b["depth"])})


COVER_CORRUPTIONS = {
    "depth too small": (lambda c: _deepest(c).update(depth=0), "not < 1"),
    "cover widened": (lambda c: contractivity(c, 1)["cover"].__setitem__(0, ["-1", "1"]), "not < 1"),
    "cover shrunk": (lambda c: contractivity(c, 1)["cover"].__setitem__(0, ["-1/4", "1/4"]), "no cover interval"),
    "cover dropped": (lambda c: contractivity(c, 2).update(cover=[]), "no cover interval"),
    "empty cover interval": (lambda c: contractivity(c, 1)["cover"].__setitem__(0, ["1/4", "1/4"]), "empty cover"),
    "cover not rational": (lambda c: contractivity(c, 1)["cover"].__setitem__(0, ["-0.4", "0.4"]), "rational"),
    "covered residue dropped": (lambda c: contractivity(c, 1)["covered"].pop(), "in no row|residues, fewer than the"),
    "residue in two rows": (lambda c: contractivity(c, 1)["covered"][0]["residues"].append(
        contractivity(c, 1)["rows"][0]["residues"][0]), "each in one row once"),
    "decomposed row claimed covered": (_move_decomposed_row, "no cover interval|not < 1"),
    "different rows merged": (_merge_groups, "another multiset"),
    "depth not an integer": (lambda c: contractivity(c, 1)["covered"][0].update(depth="1"), "depth"),
    "depth too large": (lambda c: contractivity(c, 1)["covered"][0].update(depth=40), "limit MAX_COVER_DEPTH"),
    "cover without covered rows": (lambda c: contractivity(c, 1).update(covered=[]), "cover without covered"),
}


@pytest.mark.parametrize("name", sorted(COVER_CORRUPTIONS))
def test_corrupted_cover_is_rejected(covered_cert, name):
    corrupt, message = COVER_CORRUPTIONS[name]
    cert = copy.deepcopy(covered_cert)
    corrupt(cert)
    with pytest.raises(CheckFailure, match=message):
        check_certificate(cert)


def test_float_norms_match_exact_norms():
    # the guide is floats, but it must be the right floats: Σ|p_j| at each point
    rows = [(W, 1 - 2 * W), (), (fmpq(1, 3) * W * W,)]
    xs = [fmpq(-1, 2), fmpq(0), fmpq(3, 4)]
    got = FloatNorms(rows, chunk=2)(np.array([float(x) for x in xs]))
    for i, r in enumerate(rows):
        for j, x in enumerate(xs):
            assert got[i, j] == pytest.approx(float(sum((abs(p(x)) for p in r), fmpq(0))), abs=1e-15)
