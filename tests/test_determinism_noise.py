"""Certificates do not depend on the last bits of the float search (docs/design.md, "Determinism").

BLAS and LAPACK may differ in the last bits from machine to machine (blocking, FMA, SIMD): the
eigen-solver, the spectral radii that set λ and the float orbit of the polytope search.  Here
they get relative noise of 1e-12 (far above those last bits, far below every rounding grid of
the canonical rules): the eigenpairs, the eigenvalues, the determinants (which rank a region
box's refuting candidates), and the inputs and gauge values of the linear programs (which
decide which images of the orbit are kept, and propose bases).  The certificates must be the same bytes.
"""

from __future__ import annotations

import numpy as np
import pytest

from prover.methods.jsr import polytope_search
from tests.test_determinism import certificates

NOISE = 1e-12
_EIG, _EIGVALS, _DET, _LP_NORM, _LP_SUPPORT = (np.linalg.eig, np.linalg.eigvals, np.linalg.det,
                                               polytope_search.lp_norm, polytope_search.lp_support)


def _noise(rng, x):
    x = np.asarray(x)
    factor = 1 + NOISE * rng.uniform(-1, 1, size=x.shape)
    if np.iscomplexobj(x):
        factor = factor + 1j * NOISE * rng.uniform(-1, 1, size=x.shape)
    return x * factor


def perturb(monkeypatch, seed: int):
    rng = np.random.default_rng(seed)

    def eig(m):
        vals, vecs = _EIG(m)
        return _noise(rng, vals), _noise(rng, vecs)

    def lp_norm(V, x, **kw):
        value, c = _LP_NORM(V, _noise(rng, x), **kw)
        return value * (1 + NOISE * rng.uniform(-1, 1)), c

    monkeypatch.setattr(np.linalg, "eig", eig)
    monkeypatch.setattr(np.linalg, "eigvals", lambda m: _noise(rng, _EIGVALS(m)))
    monkeypatch.setattr(np.linalg, "det", lambda m: _noise(rng, _DET(m)))  # the region's refuting candidates
    monkeypatch.setattr(polytope_search, "lp_norm", lp_norm)
    monkeypatch.setattr(polytope_search, "lp_support", lambda A, x: _LP_SUPPORT(A, _noise(rng, x)))


CASES = {
    # one invariant polytope proves C^1 of the 4-point scheme on the window (DGL88 (5.19) ends at 0.154)
    "decide": ["decide", "four-point", "--smoothness", "1", "--param-range", "3/20,19/100"],
    # the polytope and product bounds at w = 1/16, the regularity-3 end of the family's C^1
    "regularity": ["regularity", "four-point", "--set", "w=1/16"],
    # corner cutting C^0 (DGL88 §5.1): boxes proved by L-step norms and by invariant polytopes
    "region": ["decide", "corner-cutting", "--smoothness", "0", "--window", "a=0,1", "--window", "b=-1/2,1/2",
               "--area-gap", "1/4"],
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_certificates_do_not_depend_on_float_noise(tmp_path, monkeypatch, case):
    plain = certificates(tmp_path, "plain", CASES[case])
    for seed in (1, 2):
        with monkeypatch.context() as m:
            perturb(m, seed)
            assert certificates(tmp_path, f"noisy{seed}", CASES[case]) == plain, seed


def test_the_noise_reaches_the_search(monkeypatch):
    # not vacuous: the patched routines really move the numbers (by about NOISE, not more)
    perturb(monkeypatch, 1)
    m = np.array([[0.5, 0.25], [0.125, 0.75]])
    vals = np.linalg.eigvals(m)
    exact = np.sort(_EIGVALS(m).real)
    assert np.all(np.sort(vals.real) != exact) and np.allclose(np.sort(vals.real), exact, rtol=1e-11)
