"""K98 §7.4: the band-limited C^∞ interpolatory scheme, refined through the FFT (prover/methods/explore/bandlimited.py);
its figure (prover/render/kobbelt_figures.py) and registry check (prover/workflows/kobbelt_registry.py)."""

import numpy as np
import pytest

from prover.methods.explore.bandlimited import FIG4_POLYGON, _pad, limit_curve, refine
from prover.render.kobbelt_figures import bandlimited_figure
from prover.workflows.figure_data import bandlimited_data
from prover.workflows.kobbelt_registry import bandlimited_check


@pytest.mark.parametrize("n", [3, 4, 5, 6, 9])
@pytest.mark.parametrize("m", [0, 1, 3])
def test_interpolates_the_vertices(n, m):
    rng = np.random.default_rng(n)
    p = rng.normal(size=(n, 2))
    pm = refine(p, m)
    assert pm.shape == (n * 2**m, 2)
    assert np.allclose(pm[:: 2**m], p, atol=1e-13)
    # every level interpolates the previous one (P_{m+1} even points = P_m) and the spectrum is fixed
    assert np.allclose(refine(p, m + 1)[::2], pm, atol=1e-13)
    assert np.allclose(refine(pm, 1), refine(p, m + 1), atol=1e-12)


@pytest.mark.parametrize("n", [5, 6, 8])
def test_reproduces_a_band_limited_curve(n):
    # a trigonometric curve with frequencies < n/2 (and, for even n, the real Nyquist term cos(π u)),
    # sampled at u = 0..n-1, is refined into its own samples at u = j / 2^m
    def curve(u):
        w = 2j * np.pi * u / n
        out = (1 + 0.4j) * np.exp(w) - 0.3 * np.exp(-w) + 0.2j * np.exp(2 * w)
        return out + (0.7 * np.cos(np.pi * u) if n % 2 == 0 else 0)

    m = 4
    assert np.allclose(refine(curve(np.arange(n)), m), curve(np.arange(n * 2**m) / 2**m), atol=1e-12)
    assert np.allclose(limit_curve(curve(np.arange(n)), 1000), curve(np.arange(1000) * n / 1000), atol=1e-12)


def test_spectrum_is_zero_padded_as_in_k98():
    # K98 §7.4: (2^m p̂_0 .. 2^m p̂_{n/2-1}, 2^{m-1} p̂_{n/2}, 0 .. 0, 2^{m-1} p̂_{n/2}, 2^m p̂_{n/2+1} ..)
    spec = np.arange(1, 7, dtype=complex)
    out = _pad(spec, 24)
    assert list(out[:3]) == [4, 8, 12] and out[3] == 8 and out[21] == 8 and list(out[22:]) == [20, 24]
    assert np.count_nonzero(out) == 7
    odd = _pad(np.arange(1, 6, dtype=complex), 10)
    assert list(odd) == [2, 4, 6, 0, 0, 0, 0, 0, 8, 10]


def test_real_input_and_registry_check(tmp_path):
    z = np.array([0, 1, 1j, -1 + 0.5j])
    assert np.allclose(refine(z, 2)[::4], z)
    got = bandlimited_check({"levels": 4, "tolerance": 1e-12, "curve_vertices": 7})
    assert got["interpolates"] == "yes" and got["reproduces"] == "yes" and got["bandlimited"]["points"] == 96
    path = tmp_path / "b.png"
    assert bandlimited_figure(str(path), bandlimited_data(FIG4_POLYGON, 2)) == "b.png"
    first = path.read_bytes()
    bandlimited_figure(str(path), bandlimited_data(FIG4_POLYGON, 2))
    assert path.read_bytes() == first
    with pytest.raises(ValueError):
        refine(z, -1)
