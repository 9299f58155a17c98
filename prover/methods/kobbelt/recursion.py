"""K98 Theorem 7 and criterion (18) as cell-to-cell recursions (outward-rounded floats),
their float estimates, the 1/3-cycle bound and the rounding of certified values.

**Theorem 7** (K98 §5): with a root of order ``N = k + l`` at ½, the scheme is
``C^k`` if for some ``r`` and ``q < 2^{-k}``

    max_{x in [0,1]} 2^{-r} sum_{h=0}^{2^r-1} prod_{s=1}^r |λ_(N)((x+h)/2^s)| <= q^r.

Its *value* — the supremum of the ``k`` it proves, K98 Table 1 column
"discr." — is ``D_r = -(1/r) log2 max_x 2^{-r} T_r(x)`` with
``T_r(x) = sum_h prod_s |λ_(N)((x+h)/2^s)|``.  Splitting ``h = h_0 + 2h'``
and using the 1-periodicity of λ_(N) gives the recursion (DESIGN.md)

    T_r(x) = sum_{h in {0,1}} |λ_(N)((x+h)/2)| T_{r-1}((x+h)/2),   T_0 = 1,

and ``T_r`` is 1-periodic.

**Criterion (18)** (K98 §6, Daubechies, *Ten Lectures*, Lemma 7.1.2): with
``λ_(N)(x) = 2^{1-N} L(2πx)`` (up to the unimodular factor ``z^N``),
``sup_y |prod_{s=1}^r L(2^{-s} y)| < 2^{r(N-k-1)}`` implies ``C^k``, so its
value is ``C_r = N - 1 - (1/r) log2 sup_y prod_{s=1}^r |L(2^{-s} y)|``.
With ``y = 2π 2^r u``, ``L(2^{-s} y) = 2^{N-1} λ_(N)(2^{r-s} u)``, hence

    C_r = -(1/r) log2 max_{u in [0,1]} P_r(u),  P_r(u) = prod_{t=0}^{r-1} |λ_(N)(2^t u)|.

*Why the sup over y in R is a max over a compact set:* each factor
``|λ_(N)(2^t u)|`` is 1-periodic in ``u`` (``2^t`` is an integer and λ_(N) is
1-periodic), so ``P_r`` is 1-periodic and continuous, and
``sup_{y in R} = sup_{u in R} P_r(u) = max_{u in [0,1]} P_r(u)``.  ``P_r``
satisfies ``P_r(u) = |λ_(N)(u)| P_{r-1}(2u mod 1)``, ``P_0 = 1``.

*K2 (Theorem 7 is at least as strong as (18))*: the ``h``-th product in
``T_r(x)`` is ``P_r((x+h)/2^r)``, so ``2^{-r} T_r(x) <= max P_r`` and
``D_r >= C_r`` (K98 §6).

**The cell recursions**, linear in ``r``, on a covering
(:mod:`prover.methods.kobbelt.cells`) with enclosures of ``|λ_(N)|``
(:mod:`prover.methods.kobbelt.enclosures`):
``U_r(c) = sum_h sup_{(c+h)/2} |λ_(N)| · max{U_{r-1}(c') : c' meets (c+h)/2}``
bounds ``T_r`` on ``c`` from above (induction: every point of the image cell
lies in a cell meeting it); ``L_r`` (inf, min) bounds it from below;
``V_r(c) = sup_c |λ_(N)| · max{V_{r-1}(c') : c' meets 2c mod 1}`` bounds
``P_r`` on ``c`` from above.  Every float operation is rounded outward
(``numpy.nextafter``), so the recursions are rigorous for nonnegative operands.
"""

from __future__ import annotations

import math
from decimal import ROUND_CEILING, ROUND_FLOOR, Context, Decimal
from fractions import Fraction

import numpy as np
from flint import arb, fmpq

from prover.methods.kobbelt.cells import CellGeometry
from prover.methods.kobbelt.transfer import TransferFunction

__all__ = ["discrete_upper", "discrete_lower", "continuous_upper", "estimate_discrete", "estimate_continuous",
           "cycle_third", "exceeds_cycle_bound", "value_lower", "value_upper", "proved_smoothness",
           "decimal_up", "decimal_down", "BOUND_DIGITS", "BOUND_PAD"]

BOUND_DIGITS = 12
"""Significant digits of the decimal bounds written into certificates."""
BOUND_PAD = Fraction(1, 10**9)
"""Relative padding of claimed bounds: the checker's own arb evaluation may differ by ulps."""


# ------------------------------------------------------------------ recursions
def _up(x):
    return np.nextafter(x, np.inf)


def _down(x):
    return np.maximum(np.nextafter(x, -np.inf), 0.0)


def _range_reduce(values: np.ndarray, start: np.ndarray, stop: np.ndarray, op, empty: float) -> np.ndarray:
    """``op`` (np.maximum / np.minimum) of ``values[start:stop]`` for every row; ``empty`` if the range is empty."""
    n = len(values)
    out = np.full(len(start), empty)
    length = stop - start
    for off in range(int(length.max()) if len(length) else 0):
        mask = off < length
        idx = np.minimum(start + off, n - 1)
        out = np.where(mask, op(out, values[idx]), out)
    return out


def discrete_upper(geom: CellGeometry, img_sup: list, r: int) -> float:
    """``max_c U_r(c) >= max T_r`` (rigorous); ``img_sup[h]``: sup of ``|λ_(N)|`` on the image cells."""
    U = np.ones(len(geom.lows))
    (s0, e0), (s1, e1) = geom.disc_nb
    for _ in range(r):
        u0 = _range_reduce(U, s0, e0, np.maximum, 0.0)
        u1 = _range_reduce(U, s1, e1, np.maximum, 0.0)
        U = _up(_up(img_sup[0] * u0) + _up(img_sup[1] * u1))
    return float(U.max())


def discrete_lower(geom: CellGeometry, img_inf: list, r: int) -> float:
    """``max_c L_r(c) <= max T_r`` (rigorous); ``img_inf[h]``: inf of ``|λ_(N)|`` on the image cells."""
    L = np.ones(len(geom.lows))
    (s0, e0), (s1, e1) = geom.disc_nb
    for _ in range(r):
        l0 = _range_reduce(L, s0, e0, np.minimum, np.inf)
        l1 = _range_reduce(L, s1, e1, np.minimum, np.inf)
        L = _down(_down(img_inf[0] * l0) + _down(img_inf[1] * l1))
    return float(L.max())


def continuous_upper(geom: CellGeometry, cell_sup: np.ndarray, r: int) -> float:
    """``max_c V_r(c) >= max P_r`` (rigorous); ``cell_sup``: sup of ``|λ_(N)|`` on the cells."""
    V = np.ones(len(geom.lows))
    s1, e1, s2, e2 = geom.cont_nb
    for _ in range(r):
        v = np.maximum(_range_reduce(V, s1, e1, np.maximum, 0.0), _range_reduce(V, s2, e2, np.maximum, 0.0))
        V = _up(cell_sup * v)
    return float(V.max())


# ------------------------------------------------------- numerical estimates
def estimate_discrete(tf: TransferFunction, r: int, grid: int) -> float:
    """``D_r`` from ``T_r`` on the float grid ``k/grid`` (periodic linear interpolation); not a proof."""
    x = np.arange(grid) / grid
    a = [tf.abs_float((x + h) / 2) for h in (0, 1)]
    T = np.ones(grid)
    xp = np.append(x, 1.0)
    for _ in range(r):
        Tp = np.append(T, T[0])
        T = sum(a[h] * np.interp((x + h) / 2, xp, Tp) for h in (0, 1))
    return float(1 - math.log2(T.max()) / r)


def _log_product(tf: TransferFunction, u: np.ndarray, r: int) -> np.ndarray:
    out = np.zeros_like(u)
    for t in range(r):
        with np.errstate(divide="ignore"):
            out += np.log2(tf.abs_float(np.mod(u * 2.0**t, 1.0)))
    return out


_ORBIT_GRIDS = tuple(2**k - 1 for k in range(10, 17))

TIE = 1e-9
"""Log-products within this of the largest count as ties, won by the first candidate (the
smallest point, the earlier grid): the witness is then the same on every machine, whatever
the last bits of the vectorised cos and log2 (exact ties are common: ``u`` and ``1 - u``)."""


def _near_max(vals: np.ndarray) -> list[int]:
    """The indices whose value is within :data:`TIE` of the largest (NaN ignored; [0] if none)."""
    with np.errstate(invalid="ignore"):
        top = np.nanmax(vals) if np.any(~np.isnan(vals)) else np.nan
        out = [int(j) for j in np.flatnonzero(vals >= top - TIE)] if not np.isnan(top) else []
    return out or [0]


def _first_near_max(vals: np.ndarray) -> int:
    """The first index whose value is within :data:`TIE` of the largest."""
    return _near_max(vals)[0]


def estimate_continuous(tf: TransferFunction, r: int) -> tuple[float, Fraction]:
    """``C_r`` from ``P_r`` on the grids ``k/G``, ``G = 2^K - 1`` (K = 10..16), then refined
    locally around the best point; returns ``(estimate, best point)``.  Not a proof.

    Doubling permutes ``k/G`` for odd ``G``, so ``P_r`` is computed along exact orbits
    (the grids hold every periodic point of period dividing some K); a dyadic grid
    would collapse to 0 after K doublings.
    """
    simple = sorted({Fraction(j, d) for d in range(1, 17) for j in range(d)})
    vals = _log_product(tf, np.array([float(t) for t in simple]), r)
    i = _first_near_max(vals)
    best_val, u0 = float(vals[i]), simple[i]
    for G in _ORBIT_GRIDS:
        with np.errstate(divide="ignore"):
            la = np.log2(tf.abs_float(np.arange(G) / G))
        k = np.arange(G)
        P = np.zeros(G)
        for _ in range(r):  # P_t(k/G) = |λ(k/G)| P_{t-1}(2k mod G / G)
            P = la + P[(2 * k) % G]
        i = _first_near_max(P)
        if P[i] > best_val + TIE:
            best_val, u0 = float(P[i]), Fraction(i, G)
    width = Fraction(1, 2**12)
    for _ in range(4):  # local refinement: 4097 samples in [u0 - width, u0 + width]
        ts = [(u0 + width * Fraction(i - 2048, 2048)) % 1 for i in range(4097)]
        vals = _log_product(tf, np.array([float(t) for t in ts]), r)
        i = min(_near_max(vals), key=lambda j: ts[j])
        if vals[i] > best_val + TIE:
            u0, best_val = ts[i], float(vals[i])
        width /= 64
    return float(-best_val / r), u0


# ------------------------------------------------------------ the 1/3 cycle
def cycle_third(tf: TransferFunction) -> Fraction:
    """``|λ_(N)(1/3)|²`` exactly (``cos(2πk/3)`` is 1 or -1/2).

    ``{1/3, 2/3}`` is a 2-cycle of doubling and ``|λ_(N)(2/3)| = |λ_(N)(1/3)|``, so
    ``P_r(1/3) = |λ_(N)(1/3)|^r`` and criterion (18) can never prove more than
    ``C_r <= -(1/2) log2 |λ_(N)(1/3)|²``, for every ``r``.
    """
    def at_third(series):
        return sum((Fraction(int(g.p), int(g.q)) * (1 if k % 3 == 0 else Fraction(-1, 2))
                    for k, g in enumerate(series)), Fraction(0))
    q = at_third(tf.modulus2)
    if tf.den_modulus2 is not None:
        q /= at_third(tf.den_modulus2)
    return q


def exceeds_cycle_bound(value: Fraction, q: Fraction) -> bool:
    """Exactly: ``value > -(1/2) log2 q`` (i.e. ``q^b 2^{2a} > 1`` for ``value = a/b``)."""
    if q <= 0:
        return False
    a, b = value.numerator, value.denominator
    lhs = q.numerator**b * (2 ** (2 * a) if a >= 0 else 1)
    rhs = q.denominator**b * (2 ** (-2 * a) if a < 0 else 1)
    return lhs > rhs


# --------------------------------------------------------- certified values
def _decimal(f: Fraction, rounding) -> str:
    ctx = Context(prec=BOUND_DIGITS, rounding=rounding)
    d = ctx.divide(Decimal(f.numerator), Decimal(f.denominator))
    return format(d, "E") if d != 0 else "0"


def decimal_up(f: Fraction) -> str:
    """``f`` rounded up to :data:`BOUND_DIGITS` significant digits, as a decimal string."""
    return _decimal(f, ROUND_CEILING)


def decimal_down(f: Fraction) -> str:
    """``f`` rounded down to :data:`BOUND_DIGITS` significant digits, as a decimal string."""
    return _decimal(f, ROUND_FLOOR)


def _pow2(e: Fraction) -> arb:
    return arb(2) ** arb(fmpq(e.numerator, e.denominator))


def _log2(f: Fraction) -> float:
    return math.log2(f.numerator) - math.log2(f.denominator)


def value_lower(bound: Fraction, r: int, offset: int = 0) -> str:
    """The largest 4-decimal ``v`` with ``v <= offset - log2(bound)/r``, decided with arb."""
    v = Fraction(math.floor((offset - _log2(bound) / r) * 10**4) + 1, 10**4)
    B = arb(fmpq(bound.numerator, bound.denominator))
    while not (_pow2(r * (offset - v)) >= B):
        v -= Fraction(1, 10**4)
    return _four(v)


def value_upper(bound: Fraction, r: int, offset: int = 0) -> str | None:
    """The smallest 4-decimal ``v`` with ``v >= offset - log2(bound)/r`` (None if bound = 0)."""
    if bound <= 0:
        return None
    v = Fraction(math.ceil((offset - _log2(bound) / r) * 10**4) - 1, 10**4)
    B = arb(fmpq(bound.numerator, bound.denominator))
    while not (_pow2(r * (offset - v)) <= B):
        v += Fraction(1, 10**4)
    return _four(v)


def _four(v: Fraction) -> str:
    n = v * 10**4
    assert n.denominator == 1
    return str(Decimal(n.numerator).scaleb(-4).quantize(Decimal("0.0001")))


def proved_smoothness(value: str) -> int:
    """The largest integer ``k < value`` (the criteria prove ``C^k`` for ``k`` strictly below the value)."""
    return math.ceil(Fraction(value)) - 1
