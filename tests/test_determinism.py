"""Certificates do not depend on the float path (issue 17: on another machine LAPACK gave
every polytope vertex the opposite sign).  The eigenvector routine is perturbed the ways
LAPACK is free to differ — each eigenvector's sign (complex: its phase, by exact factors
±1, ±i) and the order of the eigenpairs — and the start vectors are permuted; the
certificates must be the same bytes."""

from __future__ import annotations

import numpy as np
import pytest
from flint import fmpq

from prover.methods.jsr import polytope_search
from prover.methods.jsr.polytope_search import canonical_vertices
from tests.cli_helpers import run_cli

_EIG = np.linalg.eig


def perturbed_eig(m):
    """``np.linalg.eig`` with the eigenpairs in reverse order and the vectors multiplied
    by ``-1, i, -i, -1, ...`` (exact factors: every eigenvector stays an eigenvector)."""
    vals, vecs = _EIG(m)
    vals, vecs = vals[::-1], vecs[:, ::-1].astype(complex)
    factors = [-1, 1j, -1j]
    for k in range(vecs.shape[1]):
        f = factors[k % 3] if np.iscomplexobj(vals) and abs(vals[k].imag) > 0 else -1
        vecs[:, k] = vecs[:, k] * f
    return vals, vecs


def perturb(monkeypatch):
    monkeypatch.setattr(polytope_search.np.linalg, "eig", perturbed_eig)
    original = polytope_search.leading_vectors
    monkeypatch.setattr(polytope_search, "leading_vectors", lambda *a, **k: original(*a, **k)[::-1])


def certificates(tmp_path, name, args):
    out = tmp_path / name
    code, _, err = run_cli([*args, "--out", out])
    assert code == 0, err
    files = sorted(p for p in out.iterdir() if p.suffix in (".json", ".md", ".tex"))
    assert any(p.suffix == ".json" for p in files)
    return {p.name: p.read_bytes() for p in files}


CASES = {
    # one invariant polytope proves C1 of the 4-point scheme on the window (DGL88 (5.19) ends at 0.154)
    "decide": ["decide", "four-point", "--smoothness", "1", "--param-range", "3/20,19/100"],
    # the polytope and product bounds at w = 1/16, the regularity-3 end of the family's C1 (issue 17's case)
    "regularity": ["regularity", "four-point", "--set", "w=1/16"],
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_certificates_do_not_depend_on_eigenvector_signs_and_orders(tmp_path, monkeypatch, case):
    plain = certificates(tmp_path, "plain", CASES[case])
    perturb(monkeypatch)
    assert certificates(tmp_path, "perturbed", CASES[case]) == plain


def test_the_perturbation_reaches_the_search(monkeypatch):
    # the test above is not vacuous: the perturbed routine really flips and reorders
    m = np.array([[2.0, 0.0], [0.0, 1.0]])
    vals, vecs = perturbed_eig(m)
    assert list(vals) == [1.0, 2.0] and vecs[0, 1] == -1 and vecs[1, 0] == -1


def test_canonical_vertices():
    q = fmpq
    got = canonical_vertices([[q(0), q(-1, 2)], [q(1), q(0)], [q(0), q(1, 2)], [q(-1), q(0)], [q(0), q(0)],
                              [q(-1, 4), q(3)]])
    # first nonzero coordinate positive, duplicates and the zero vector gone, sorted by the rationals
    assert got == [[q(0), q(1, 2)], [q(1, 4), q(-3)], [q(1), q(0)]]


def test_fourier_witness_does_not_depend_on_float_noise(monkeypatch):
    # K98 criterion (18): the witness u0 of the continuous lower bound is an argmax of float
    # log-products; |λ(u)| = |λ(1-u)| makes exact ties, which the last bits of a vectorised cos
    # used to break (dd-6, N = 6, r = 2 took 0.7005 rather than its mirror 0.2995).  Relative
    # noise of 1e-13 (far above those last bits) must leave the witness where it was.
    from prover.input.spec import load_scheme
    from prover.methods.kobbelt import recursion
    from prover.methods.kobbelt.transfer import TransferFunction, transfer_function

    tf = transfer_function(load_scheme("dd-6").scheme, 6)
    est, u0 = recursion.estimate_continuous(tf, 2)
    assert u0 < 1 - u0  # the first of the mirror pair
    plain = TransferFunction.abs_float

    def noisy(self, x):
        y = plain(self, x)
        return y * (1 + 1e-13 * np.cos(1e3 * np.asarray(x, dtype=float)))

    monkeypatch.setattr(TransferFunction, "abs_float", noisy)
    assert recursion.estimate_continuous(tf, 2)[1] == u0
