"""The band-limited C^∞ interpolatory scheme of K98 §7.4, refined through the FFT (Fig. 4).

K98 §7.4: the transfer function ``λ_∞(x) = 1 + μ_∞(x)`` is 2 on ``[0, ¼)`` and
``(¾, 1)``, 1 at ``x = ¼, ¾`` and 0 on ``(¼, ¾)``.  It passes through every
Cᵏ corridor of Corollary 8 (§5), and it introduces no new frequencies: the
limit of a closed polygon ``P_0 = [p_0, ..., p_{n-1}]`` is its minimally
band-limited (trigonometric) interpolant ``P_∞(i) = p_i``.

Refinement in the frequency domain (K98 §7.4, after (14)): with the DFT
``P̂_0`` (numpy's ``fft``), ``P̂_m`` has length ``n 2^m`` and holds
``2^m p̂_i`` for the low frequencies ``i < n/2`` and ``i > n/2`` (the latter at
the top end), zeros in between, and, for even ``n``, the Nyquist coefficient
split as ``2^{m-1} p̂_{n/2}`` at both ends (λ_∞(¼) = 1); then ``P_m`` is the
inverse FFT.  The factor ``2^m`` is numpy's ``1/len`` normalisation of the
inverse transform.  This is zero padding; it interpolates (``P_m[2^m i] =
p_i``) because the padded spectrum is periodic-summed back onto ``P̂_0``.

Points are complex numbers ``x + iy`` (or ``(n, 2)`` arrays); float results,
pictures, no proof (the picture: :func:`prover.render.kobbelt_figures.bandlimited_figure`
of :func:`prover.workflows.figure_data.bandlimited_data`; the registry check K8: :func:`prover.workflows.kobbelt_registry.bandlimited_check`).
"""

from __future__ import annotations

import numpy as np

__all__ = ["refine", "limit_curve", "FIG4_POLYGON"]

FIG4_POLYGON = ((0.0, 0.0), (2.0, 0.0), (2.0, 1.0), (1.0, 1.0), (1.0, 2.0), (0.0, 2.0))
"""An L-shaped closed hexagon for the Fig. 4 style picture (K98's own polygon is not printed)."""


def _as_complex(points) -> tuple[np.ndarray, bool]:
    p = np.asarray(points)
    if p.ndim == 2 and p.shape[1] == 2:
        return p[:, 0] + 1j * p[:, 1], True
    if p.ndim == 1:
        return p.astype(complex), False
    raise ValueError("points must be a 1-d array of complex numbers or an (n, 2) array")


def _back(z: np.ndarray, pairs: bool) -> np.ndarray:
    return np.column_stack([z.real, z.imag]) if pairs else z


def _pad(spec: np.ndarray, length: int) -> np.ndarray:
    """The spectrum of length ``n`` zero-padded to ``length`` (K98 §7.4, both parities of n)."""
    n = len(spec)
    if length < n:
        raise ValueError("cannot pad to a shorter length")
    out = np.zeros(length, dtype=complex)
    scale = length / n                     # 2^m: keeps the inverse-FFT normalisation
    if n % 2:                              # (2^m p̂_0 .. 2^m p̂_{(n-1)/2}, 0 .., 2^m p̂_{(n+1)/2} .. 2^m p̂_{n-1})
        h = (n + 1) // 2
        out[:h] = scale * spec[:h]
        out[length - (n - h):] = scale * spec[h:]
    else:                                  # the Nyquist term split in halves: λ_∞(¼) = 1
        h = n // 2
        out[:h] = scale * spec[:h]
        out[length - h + 1:] = scale * spec[h + 1:]
        if length == n:
            out[h] = spec[h]
        else:
            out[h] += scale * spec[h] / 2
            out[length - h] += scale * spec[h] / 2
    return out


def refine(points, levels: int = 1) -> np.ndarray:
    """``P_m`` (``m = levels``) of the band-limited scheme: ``n 2^m`` points, ``P_m[2^m i] = p_i``."""
    z, pairs = _as_complex(points)
    if levels < 0:
        raise ValueError("levels must be >= 0")
    spec = np.fft.fft(z)
    return _back(np.fft.ifft(_pad(spec, len(z) * 2**levels)), pairs)


def limit_curve(points, samples: int = 1024) -> np.ndarray:
    """The limit ``P_∞`` (the band-limited interpolant) sampled at ``samples`` equidistant
    parameters ``u = n j / samples`` (``samples >= n``)."""
    z, pairs = _as_complex(points)
    return _back(np.fft.ifft(_pad(np.fft.fft(z), samples)), pairs)
