"""The spectral condition P(l) (DGL88 Corollary 3.3) and its exact Schur–Cohn test."""

import pytest
from flint import fmpq, fmpq_poly

from prover.input.spec import load_scheme
from prover.methods.dgl.spectral import all_roots_in_unit_disk, spectral_region


def test_schur_cohn_known_polynomials():
    assert all_roots_in_unit_disk(fmpq_poly([0, fmpq(-1, 2), 1]))       # roots 0, 1/2
    assert not all_roots_in_unit_disk(fmpq_poly([1, 0, 1]))             # ±i on the circle
    assert not all_roots_in_unit_disk(fmpq_poly([-1, 1]))               # 1
    assert all_roots_in_unit_disk(fmpq_poly([fmpq(1, 4), 0, 1]))        # ±i/2


@pytest.mark.slow
def test_high_degree_stays_fast():
    # The Schur transform squares coefficient sizes unless normalised: dd-20's
    # control matrices (38 x 38) once took 18 GB. Deslauriers–Dubuc 20-point is C^2.
    s = load_scheme("dd-20").scheme
    assert spectral_region(s.symbol, 2).region  # parameter-free: the whole line
