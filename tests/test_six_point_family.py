"""The six-point family's C¹/C² regions against the one-parameter answers on its lines (issue 19 item 8).

``six-point-family``: f_{2i+1} = c f_{i-2} + b f_{i-1} + (1/2 - b - c)(f_i + f_{i+1}) + b f_{i+2} + c f_{i+3}.
On c = 0 with b = -w it is the 4-point scheme (DGL88 (5.1)); on b = -1/16 - 3c with c = theta Weissman's
family (catalog ``six-point``, Weissman 1990); DD-6 (Deslauriers–Dubuc 1989) is theta = 3/256, i.e.
(b, c) = (-25/256, 3/256).  Each region certificate is checked (the workflow checks before it writes), each
point is classified by :func:`prover.check.region.classify_point` from the checked data, and compared with
the one-parameter decision on the line: no proved point where the line is refuted, no refuted point where
the line is proved.
"""

from __future__ import annotations

from fractions import Fraction

import pytest
from flint import fmpq

from prover import api
from prover.check.region import classify_point
from prover.exact.algebraic import RealAlgebraic
from prover.input.spec import load_scheme


def _status(line, t: Fraction) -> str:
    """``proved`` / ``refuted`` / ``undecided`` of the value t in a checked one-parameter certificate."""
    x = RealAlgebraic.from_rational(fmpq(t.numerator, t.denominator))
    for iv in line.proved:
        if (iv.lower is None or iv.lower < x) and (iv.upper is None or x < iv.upper):
            return "proved"
    if any(_in_piece(r.piece, x) for r in line.refuted):
        return "refuted"
    return "undecided"


def _in_piece(p, x) -> bool:
    lo = p.lower is None or (x.compare(p.lower) > 0 or (p.lower_closed and x.compare(p.lower) == 0))
    hi = p.upper is None or (x.compare(p.upper) < 0 or (p.upper_closed and x.compare(p.upper) == 0))
    return lo and hi


def _agree(region, line, points):
    """Every (t, (b, c)): the region's verdict does not contradict the line's; returns the verdict pairs."""
    out = []
    for t, point in points:
        verdict, _ = classify_point(region, point)
        status = _status(line, t)
        assert not (verdict == "proved" and status == "refuted"), (t, point)
        assert not (verdict == "refuted" and status == "proved"), (t, point)
        out.append((verdict, status))
    return out


def test_weissman_line_is_the_six_point_catalog_entry():
    # b = -1/16 - 3c, c = theta gives exactly Weissman's rules (catalog six-point: theta, -1/16-3 theta,
    # 9/16+2 theta): the substitution the slice tests use
    on_line = load_scheme("six-point-family", sets=["b=-1/16-3*c"]).scheme
    weissman = load_scheme("six-point").scheme
    assert on_line.symbol == weissman.symbol
    # and c = 0, b = -w is the 4-point scheme (DGL88 (5.1): -w, 1/2+w, 1/2+w, -w)
    c0, four = load_scheme("six-point-family", sets=["c=0"]).scheme, load_scheme("four-point").scheme
    for w in (fmpq(1, 16), fmpq(-3, 8), fmpq(1, 5)):
        assert c0.at(-w).symbol == four.at(w).symbol


@pytest.fixture(scope="module")
def four_point_region():
    return api.decide("six-point-family", 1, window=["b=-1/4,0", "c=-1/64,1/64"], area_gap="1/4")


def test_four_point_slice_of_the_c1_region(four_point_region):
    # c = 0: the 4-point C^1 range 0 < w < w*, 32 w*^3 + 4 w* - 1 = 0 (Hechler-Moessner-Reif 2009), in b = -w
    line = api.decide("six-point-family", 1, sets={"c": "0"}, gap="1/100")
    assert _status(line, Fraction(-1, 10)) == "proved" and _status(line, Fraction(-1, 5)) == "refuted"
    points = [(Fraction(-k, 128), (Fraction(-k, 128), Fraction(0))) for k in range(0, 33)]
    pairs = _agree(four_point_region, line, points)
    assert ("proved", "proved") in pairs and ("refuted", "refuted") in pairs
    # real values: w = 1/10 is C^1 (0.1 < w* ~ 0.19273), w = 1/4 is not (rho(T_0 T_1) >= 1 from w*)
    assert classify_point(four_point_region, (Fraction(-1, 10), Fraction(0)))[0] == "proved"
    assert classify_point(four_point_region, (Fraction(-1, 4), Fraction(0)))[0] == "refuted"


@pytest.mark.slow
def test_weissman_slice_of_the_c1_region():
    region = api.decide("six-point-family", 1, window=["b=-1/8,0", "c=-1/64,1/64"], area_gap="1/4")
    # Weissman's family is C^1 on all of -1/64 < theta < 1/64 (README: proved -0.0484548 < theta < 0.0996552)
    line = api.decide("six-point", 1, param_range=("-1/64", "1/64"), gap="1/100")
    thetas = [Fraction(k, 512) for k in range(-7, 8)]
    pairs = _agree(region, line, [(t, (Fraction(-1, 16) - 3 * t, t)) for t in thetas])
    assert all(s == "proved" for _, s in pairs)
    assert not any(v == "refuted" for v, _ in pairs)
    # DD-6 (theta = 3/256) is C^2, so C^1: proved in the region
    assert classify_point(region, (Fraction(-25, 256), Fraction(3, 256)))[0] == "proved"


@pytest.mark.slow
def test_dd6_inside_the_c2_curve():
    # C^2 needs (1+z)^3 | alpha: only on Weissman's line b + 3c + 1/16 = 0; there the decision proves
    # 0 < theta < 1/40, which holds DD-6 at theta = 3/256 (Deslauriers-Dubuc: C^2, regularity log2(64/9))
    cert = api.decide("six-point-family", 2, param_range=("0", "1/40"), gap="1/100")
    assert cert["claim"]["curve"]["polynomial"] == "b + 3*c + 1/16"
    assert cert["claim"]["curve"]["substitution"] == "-1/16 - 3*c"
    assert _status(cert.linked, Fraction(3, 256)) == "proved"
