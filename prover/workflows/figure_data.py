"""The numbers the figures draw, computed here so that :mod:`prover.render.figures` only draws.

* :func:`four_point_norms_data` — the DGL88 report's figure: float L-step norms of ΔS and Δ²S
  of the 4-point scheme on a grid, and the exact certified intervals of each L (at their float
  endpoints);
* :func:`sweep_norm_curves` — ``prover sweep --plot``: ‖L-step of ΔᵗDᴷS‖∞ on a grid per t;
* :func:`corridor_panel`, :func:`fig3_panels`, :func:`bandlimited_data` — the K98 figures of
  :mod:`prover.render.kobbelt_figures` (Corollary 8's corridors with μ, §7.4's band-limited scheme);
* :func:`curve_polylines` — a curve f(x, y) = 0 sampled in a window (the region picture).

Curves are float evaluations of the exact symbols (pictures, not proofs); the intervals are
the exact regions of :func:`prover.methods.dgl.contract.contractivity_region` (intersected with
the exact spectral region for Δ²S, DGL88 Corollary 3.3) drawn at their decimal endpoints.
"""

from __future__ import annotations

import numpy as np

from prover.algebra.derive import derived_symbol, step_rows
from prover.exact.region import intersect
from prover.input.spec import load_scheme
from prover.methods.dgl.contract import contractivity_region
from prover.methods.dgl.spectral import spectral_region
from prover.methods.explore.bandlimited import FIG4_POLYGON, limit_curve, refine
from prover.methods.explore.numeric import coefficient_array, step_norms
from prover.methods.kobbelt.corridor import mu_coefficients

FOUR_POINT_WINDOW = (-0.6, 0.6)


def row_norm_curve(rows, grid: np.ndarray) -> np.ndarray:
    """``max_r Σ_j |row_r,j(w)|`` at the grid's floats (a picture of an exact norm)."""
    out = np.zeros_like(grid)
    for row in rows:
        total = np.zeros_like(grid)
        for p in row.entries:
            cs = [float(c) for c in p.coeffs()]
            total += np.abs(np.polyval(cs[::-1], grid)) if cs else 0.0
        out = np.maximum(out, total)
    return out


def four_point_norms_data(max_steps: int = 6, points: int = 1201) -> dict:
    """``{"window", "grid", "panels": [{"t", "curves": [array per L], "bars": [[(lo, hi), …] per L]}]}``
    for the 4-point scheme's ΔS (t = 1) and Δ²S (t = 2), L = 1..max_steps; the bars are the exact
    certified intervals clipped to the window (floats of exact ends)."""
    scheme = load_scheme("four-point").scheme
    lo_w, hi_w = FOUR_POINT_WINDOW
    grid = np.linspace(lo_w, hi_w, points)
    P = spectral_region(scheme.symbol, 0).region
    panels = []
    for t in (1, 2):
        gamma = derived_symbol(scheme.symbol, 0, t)
        curves, bars = [], []
        for L in range(1, max_steps + 1):
            curves.append(row_norm_curve(step_rows(gamma, L), grid))
            region = contractivity_region(gamma, L).region
            if t >= 2:
                region = intersect(region, P)
            bars.append([(lo_w if iv.lower is None else max(float(iv.lower), lo_w),
                          hi_w if iv.upper is None else min(float(iv.upper), hi_w)) for iv in region])
        panels.append({"t": t, "curves": curves, "bars": bars})
    return {"window": FOUR_POINT_WINDOW, "grid": grid, "panels": panels}


def sweep_norm_curves(scheme, smoothness: int, rows, grid: np.ndarray) -> dict:
    """``{t: (L_max, G) array of ‖L-step of ΔᵗDᴷS‖∞ at the grid}`` for each t of the sweep's
    rows, None where ΔᵗDᴷS does not exist identically (floats; a picture)."""
    out = {}
    for t in sorted({r.t for r in rows}):
        mine = [r for r in rows if r.t == t]
        if all(r.analysis.applicable for r in mine):
            gamma = derived_symbol(scheme.symbol, smoothness, t, scheme.arity)
            out[t] = step_norms(coefficient_array(gamma, grid), max(r.steps for r in mine), arity=scheme.arity)
        else:
            out[t] = None
    return out


# -- K98 figures (floats, pictures only) ---------------------------------------------------------

FIG3_SCHEMES = ((0, "dd-2"), (1, "dd-4"), (2, "dd-6"), (3, "dd-8"))
"""K98 Fig. 3: corridors k = 0..3 with l = k + 1; μ of the Deslauriers-Dubuc (2k+2)-point scheme in each."""


def mu_float(mu: tuple, x):
    """``μ(x) = sum_n mu[n] cos 2πnx`` in floats."""
    x = np.asarray(x, dtype=float)
    return sum(float(c) * np.cos(2 * np.pi * n * x) for n, c in enumerate(mu) if c != 0)


def lower_bound_float(k: int, N: int, x):
    """The lower corridor bound of Corollary 8 on (0, ¼) (floats, for the figure)."""
    x = np.asarray(x, dtype=float)
    s, c = np.sin(np.pi * x) ** N, np.cos(np.pi * x) ** N
    with np.errstate(divide="ignore", invalid="ignore"):
        return (2.0 ** (1 - k) * np.sin(2 * np.pi * x) ** N - s - c) / (s - c)


def corridor_panel(k: int, N: int, mu: tuple | None, label: str | None) -> dict:
    """One panel of :func:`prover.render.kobbelt_figures.corridor_figure`: the corridor's lower
    bound on a grid of (0, ¼) clipped to [-1, 1], and μ on [0, ½] (None without μ)."""
    x = np.linspace(0, 0.25, 801)[1:-1]
    xs = np.linspace(0, 0.5, 1001)
    return {"k": k, "N": N, "label": label, "x": x, "low": np.clip(lower_bound_float(k, N, x), -1.0, 1.0),
            "xs": xs, "mu": None if mu is None else mu_float(mu, xs)}


def fig3_panels() -> list[dict]:
    """K98 Fig. 3: the C^k corridor with l = k + 1 and μ of dd-(2k+2), k = 0..3."""
    panels = []
    for k, name in FIG3_SCHEMES:
        mu, _ = mu_coefficients(load_scheme(name).scheme)
        panels.append(corridor_panel(k, 2 * k + 1, mu, f"μ of {name}"))
    return panels


def bandlimited_data(polygon=FIG4_POLYGON, levels: int = 3) -> dict:
    """K98 §7.4 (Fig. 4 style): the polygon, its refinements 1..levels and the limit (2048 points)."""
    p0 = np.asarray(polygon, dtype=float)
    return {"polygon": p0, "levels": [refine(p0, i) for i in range(1, levels + 1)], "limit": limit_curve(p0, 2048)}


# -- curves f(x, y) = 0 in a window (for drawing only) ------------------------------------------

def poly_terms(f) -> list[tuple[int, int, float]]:
    """``[(i, j, c), …]`` with ``f = Σ c x^i y^j`` (floats of exact coefficients), from a
    :class:`prover.input.grammar.Poly` in two parameters (``.terms``: ``((i, j), c)``), an
    ``fmpq_mpoly`` in two variables (``.to_dict()``), a dict ``{(i, j): c}``, or a list of
    tuples ``(i, j, c)`` or ``((i, j), c)``."""
    if hasattr(f, "terms") and not callable(f.terms):
        items = list(f.terms)
    elif hasattr(f, "to_dict"):
        items = list(f.to_dict().items())
    elif isinstance(f, dict):
        items = list(f.items())
    else:
        items = list(f)
    out = []
    for t in items:
        if len(t) == 3:
            i, j, c = t
        elif len(t) == 2 and len(t[0]) == 2:
            (i, j), c = t
        else:
            raise ValueError(f"a term of a curve is (i, j, c) or ((i, j), c), got {t!r}")
        i, j = int(i), int(j)
        if i < 0 or j < 0:
            raise ValueError(f"a term of a curve has a negative exponent: {t!r}")
        c = int(c.p) / int(c.q) if hasattr(c, "p") and hasattr(c, "q") else float(c)
        if c != 0:
            out.append((i, j, c))
    return out


def _evaluate(terms, X: np.ndarray, Y: np.ndarray) -> np.ndarray:
    out = np.zeros_like(X)
    for i, j, c in terms:
        out += c * X**i * Y**j
    return out


def curve_polylines(f, window, resolution: int = 200) -> list[list[tuple[float, float]]]:
    """The zero set of ``f(x, y)`` (any form :func:`poly_terms` reads) inside ``window =
    ((x0, x1), (y0, y1))`` as float polylines, for drawing only (never a claim): marching
    squares on a ``resolution × resolution`` grid (a zero at a grid node counts as positive),
    crossings by linear interpolation on the cell edges, segments chained through shared edges
    (saddle cells split by the sign at the centre).  Deterministic (no randomness, fixed order)."""
    terms = poly_terms(f)
    (x0, x1), (y0, y1) = [(float(a), float(b)) for a, b in window]
    if not terms or not (x0 < x1 and y0 < y1):
        return []
    n = max(2, int(resolution))
    xs, ys = np.linspace(x0, x1, n + 1), np.linspace(y0, y1, n + 1)
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    F = _evaluate(terms, X, Y)
    pos = F >= 0

    def crossing(edge):
        kind, i, j = edge  # ("h", i, j): (i, j)-(i+1, j); ("v", i, j): (i, j)-(i, j+1)
        a, b = (F[i, j], F[i + 1, j]) if kind == "h" else (F[i, j], F[i, j + 1])
        t = 0.5 if a == b else min(1.0, max(0.0, a / (a - b)))
        if kind == "h":
            return float(xs[i] + t * (xs[i + 1] - xs[i])), float(ys[j])
        return float(xs[i]), float(ys[j] + t * (ys[j + 1] - ys[j]))

    neighbours: dict[tuple, list[tuple]] = {}
    for i in range(n):
        for j in range(n):
            edges = [e for e, (p, q) in ((("h", i, j), (pos[i, j], pos[i + 1, j])),
                                         (("v", i + 1, j), (pos[i + 1, j], pos[i + 1, j + 1])),
                                         (("h", i, j + 1), (pos[i, j + 1], pos[i + 1, j + 1])),
                                         (("v", i, j), (pos[i, j], pos[i, j + 1]))) if p != q]
            if len(edges) == 2:
                pairs = [(edges[0], edges[1])]
            elif len(edges) == 4:  # saddle: the centre's sign says which corners are joined
                centre = _evaluate(terms, np.array([(xs[i] + xs[i + 1]) / 2]), np.array([(ys[j] + ys[j + 1]) / 2]))[0]
                pairs = [(edges[0], edges[1]), (edges[2], edges[3])] if (centre >= 0) == pos[i, j] else \
                    [(edges[0], edges[3]), (edges[1], edges[2])]
            else:
                pairs = []
            for a, b in pairs:
                neighbours.setdefault(a, []).append(b)
                neighbours.setdefault(b, []).append(a)
    lines, seen = [], set()
    starts = sorted(e for e, nb in neighbours.items() if len(nb) == 1) + sorted(neighbours)
    for start in starts:
        if start in seen:
            continue
        chain, prev, cur = [start], None, start
        seen.add(start)
        while True:
            nxt = [e for e in neighbours[cur] if e != prev and e not in seen]
            if not nxt:
                closing = [e for e in neighbours[cur] if e == start and prev is not None and len(chain) > 2]
                if closing:
                    chain.append(start)
                break
            prev, cur = cur, nxt[0]
            seen.add(cur)
            chain.append(cur)
        lines.append([crossing(e) for e in chain])
    return lines
