"""The centre polytope with a ball inside (prover/methods/plane/ball_polytope.py) on the six-point family C¹.

At (b, c) = (-1/5, 1/100) the matrices of ΔDS (8 × 8) have JSR ≈ ρ(T_0 T_1)^{1/2} ≈ 0.9640 (issue 19: near
the 4-point boundary, where L-step norms L ≤ 8 stay above 1); on a box of side 1/1024 × 1/2560 around it the
centre polytope proves JSR < 1, and the checker's own polytope test accepts the result.
"""

from __future__ import annotations

import numpy as np
import pytest
from flint import fmpq

from prover.check.region import _check_polytope
from prover.errors import CheckFailure
from prover.input.spec import load_scheme
from prover.methods.jsr.polytope_search import estimate_jsr
from prover.methods.plane.ball_polytope import ball_polytope
from prover.methods.plane.family import FloatGuide, plane_family
from prover.methods.plane.polytope import BoxPolytope, control_matrices


@pytest.fixture(scope="module")
def fam():
    return plane_family(load_scheme("six-point-family", plane=True), 1)


def _box(depth):
    b, c = fmpq(-1, 5), fmpq(1, 100)
    hx, hy = fmpq(1, 4 * 2 ** depth), fmpq(1, 10 * 2 ** depth)
    return (b - hx / 2, b + hx / 2, c - hy / 2, c + hy / 2)


def test_centre_polytope_proves_a_small_box(fam):
    mats = FloatGuide(fam).at(-0.2, 0.01)
    est = estimate_jsr(tuple(mats), 6)
    assert est.word == "01" and abs(est.rho - 0.9640173) < 1e-6
    box = _box(8)
    controls = control_matrices(fam, box)
    poly = ball_polytope(controls, mats, est=est)
    assert isinstance(poly, BoxPolytope) and len(poly.bases) == len(controls) * 2 * len(poly.vertices)
    # the vertices hold the unit vectors' ball: they span R^8
    assert np.linalg.matrix_rank(np.array([[float(x) for x in v] for v in poly.vertices])) == 8
    # the checker's test (its own Bernstein coefficients of T_0, T_1 from the checker's matrices)
    entries, n = _checker_entries(fam), fam.size
    _check_polytope((poly.vertices, poly.bases), entries, 2, n, fam.degrees(), box, "boxes.proved[0]")
    # a vertex moved outward breaks it: rejected
    bad = [list(v) for v in poly.vertices]
    bad[0] = [3 * x for x in bad[0]]
    with pytest.raises(CheckFailure, match="maps it outside the open polytope"):
        _check_polytope((bad, poly.bases), entries, 2, n, fam.degrees(), box, "boxes.proved[0]")


def test_large_box_not_tried(fam):
    # depth 5: the coefficient matrices differ from the centre's by more than (1 - rho): None, no LP
    mats = FloatGuide(fam).at(-0.2, 0.01)
    assert ball_polytope(control_matrices(fam, _box(5)), mats) is None


def _checker_entries(fam):
    """T_0, T_1 entries as the checker's _matrices lays them out, from the coefficients of gamma."""
    from prover.check.grammar import MPoly
    from prover.check.region import _matrices

    names = fam.params
    g = [MPoly(names, {tuple(int(e) for e in m): c for m, c in p.to_dict().items()}) for p in fam.g]
    return [c for t in _matrices(g, names, 2) for row in t for c in row]
