"""Figures (matplotlib through :mod:`prover.render.plotting`; pictures only, no proof).

* :func:`four_point_norms_figure` — the DGL88 reproduction report's figure;
* :func:`plot_sweep`, :func:`plot_numeric` — ``prover sweep --plot``;
* :func:`plot_bracket` — ``prover bracket --plot``;
* :func:`plot_refine` — ``prover refine --plot``.

The curves are float evaluations of the exact symbols; shaded intervals and
bars are the exact certified regions drawn at their decimal endpoints,
hatching the exact refuted set.  Every caption says which is which.  Nothing is
computed here: the callers (:mod:`prover.workflows`, e.g. :mod:`prover.workflows.figure_data`)
pass the curves' floats and the certified intervals.
"""

from __future__ import annotations

import textwrap

import numpy as np

from prover.exact.algebraic import algebraic_text
from prover.render.plotting import new_figure, pyplot, save_figure

__all__ = ["four_point_norms_figure", "plot_sweep", "plot_numeric", "plot_bracket", "plot_refine", "plot_window"]


def add_caption(fig, text: str) -> float:
    """Put ``text`` under the axes, wrapped to the figure's width (8 pt text: about 15
    characters per inch); returns the fraction of the height it takes."""
    width_in, height_in = fig.get_size_inches()
    lines = textwrap.wrap(text, max(40, int(15 * width_in)))
    fig.text(0.5, 0.01, "\n".join(lines), ha="center", va="bottom", fontsize=8)
    return 0.02 + len(lines) * 8 * 1.25 / 72 / height_in


def _sup(n: int) -> str:
    """Superscript of an exponent, empty for 1."""
    return "" if n == 1 else str(n).translate(str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹"))


def four_point_norms_figure(path: str, data: dict) -> str:
    """The 4-point scheme's L-step norms of ΔS and Δ²S against ω (DGL88 §5.3),
    certified intervals shaded per L, the refuted region |ω| >= 1/2 hatched.  ``data``:
    :func:`prover.workflows.figure_data.four_point_norms_data` (grid, curves, bars)."""
    grid, (lo_w, hi_w) = data["grid"], data["window"]
    max_steps = len(data["panels"][0]["curves"])
    fig, axes = new_figure(1, 2, figsize=(11, 4.2), sharey=True)
    colors = pyplot().get_cmap("viridis")(np.linspace(0.0, 0.9, max_steps))
    for ax, panel in zip(axes, data["panels"]):
        t = panel["t"]
        for L, (curve, bars) in enumerate(zip(panel["curves"], panel["bars"]), 1):
            ax.plot(grid, curve, color=colors[L - 1], lw=1.3, label=f"L = {L}")
            for lo, hi in bars:
                ax.plot([lo, hi], [0.06 * L, 0.06 * L], color=colors[L - 1], lw=5, solid_capstyle="butt")
        ax.axhline(1.0, color="black", lw=0.8, ls="--")
        for lo, hi in ((lo_w, -0.5), (0.5, hi_w)):
            ax.axvspan(lo, hi, facecolor="none", hatch="//", edgecolor="firebrick", lw=0)
        ax.set_xlim(lo_w, hi_w)
        ax.set_ylim(0, 2)
        ax.set_xlabel("ω")
        ax.set_title(("ΔS" if t == 1 else "Δ²S") + ": L-step ∞-norm")
    axes[0].set_ylabel("‖L-step operator‖∞")
    axes[1].legend(loc="upper center", fontsize=8, ncol=2)
    fig.text(0.5, 0.005, "bars: certified intervals (norm < 1) for each L; hatched: refuted |ω| ≥ 1/2 "
             "(DGL88 Corollary 3.3, (5.16)); dashed: threshold 1", ha="center", fontsize=8)
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    return save_figure(fig, path)


def plot_window(analysis_list, param_range=None) -> tuple[float, float]:
    """A parameter window showing every finite endpoint of the given analyses' pieces."""
    if param_range is not None:
        return float(param_range[0]), float(param_range[1])
    xs = []
    for a in analysis_list:
        for iv in a.region:
            xs += [float(e) for e in (iv.lower, iv.upper) if e is not None]
        xs += [float(v) for v in a.points]
        for p in [r.piece for r in a.refuted] + list(a.undecided):
            xs += [float(e) for e in (p.lower, p.upper) if e is not None]
    if not xs:
        return -1.0, 1.0
    lo, hi = min(xs), max(xs)
    pad = 0.2 * (hi - lo) if hi > lo else 0.5
    return lo - pad, hi + pad


def sweep_grid(rows, param: str | None, points: int = 801) -> np.ndarray:
    """The floats at which :func:`plot_sweep` draws the norms (its window, ``points`` values)."""
    lo, hi = plot_window([r.analysis for r in rows], rows[0].analysis.param_range)
    return np.linspace(lo, hi, points) if param else np.array([0.0])


def plot_sweep(path: str, spec, smoothness: int, rows, refuted, grid: np.ndarray, curves: dict) -> str:
    """‖L-step of ΔᵗDᴷS‖∞^{1/L} against the parameter (float evaluation of the exact
    symbol: a picture, not a proof), one panel per t; the certified intervals of each row
    shaded and drawn as bars, isolated proved values as dots, the refuted pieces hatched.
    ``grid`` is :func:`sweep_grid`; ``curves[t]`` the ``(L, G)`` float L-step norms at it (None:
    no curve), :func:`prover.workflows.figure_data.sweep_norm_curves`."""
    scheme = spec.scheme
    p = scheme.param or "parameter"
    a0 = rows[0].analysis
    lo, hi = plot_window([r.analysis for r in rows], a0.param_range)
    ts = sorted({r.t for r in rows})
    steps = sorted({r.steps for r in rows})
    fig, axes = new_figure(1, len(ts), figsize=(5.5 * len(ts), 4.4), sharey=True, squeeze=False)
    colors = pyplot().get_cmap("viridis")(np.linspace(0.0, 0.9, max(len(steps), 1)))
    for ax, t in zip(axes[0], ts):
        mine = [r for r in rows if r.t == t]
        norms = curves.get(t)  # None: t only at isolated values (e.g. t = 2 at w = 1/16 for C^1): no curve
        for row in mine:
            k = steps.index(row.steps)
            L = row.steps
            if norms is not None and scheme.param:
                ax.plot(grid, norms[L - 1] ** (1.0 / L), color=colors[k], lw=1.2, label=f"L = {L}")
            for iv in row.analysis.region:
                x0 = lo if iv.lower is None else max(float(iv.lower), lo)
                x1 = hi if iv.upper is None else min(float(iv.upper), hi)
                ax.axvspan(x0, x1, color=colors[k], alpha=0.12, lw=0)
                ax.plot([x0, x1], [0.05 * (k + 1)] * 2, color=colors[k], lw=5, solid_capstyle="butt")
            for v in row.analysis.points:
                ax.plot([float(v)], [0.05 * (k + 1)], "o", color=colors[k], ms=6,
                        label=f"L = {L}: {p} = {algebraic_text(v)}" if norms is None else None)
        for piece in refuted:
            x0 = lo if piece.lower is None else max(float(piece.lower), lo)
            x1 = hi if piece.upper is None else min(float(piece.upper), hi)
            if x1 > x0:
                ax.axvspan(x0, x1, facecolor="none", hatch="//", edgecolor="firebrick", lw=0)
        ax.axhline(1.0, color="black", lw=0.8, ls="--")
        ax.set_xlim(lo, hi)
        ax.set_ylim(0, 2)
        ax.set_xlabel(p)
        ax.set_title(f"Δ{_sup(t)}D{_sup(smoothness)}S: ‖L-step‖∞^(1/L)" if smoothness else
                     f"Δ{_sup(t)}S: ‖L-step‖∞^(1/L)")
        if scheme.param and ax.get_legend_handles_labels()[0]:
            ax.legend(loc="upper center", fontsize=8, ncol=2)
    axes[0][0].set_ylabel("‖L-step operator‖∞^(1/L)")
    bottom = add_caption(fig, f"{scheme.name}, C^{smoothness}: curves are float evaluations (a picture, not a proof); "
                      "shaded/bars: certified intervals per L; dots: isolated proved values; hatched: refuted; "
                      "dashed: threshold 1")
    fig.tight_layout(rect=(0, bottom, 1, 1))
    return save_figure(fig, path)


def plot_numeric(path: str, spec, smoothness: int, steps: tuple[int, int], norms: dict, grid) -> str:
    """Float norms ‖(ΔᵗDᴷS)^L‖∞^{1/L} against the parameter, threshold 1 (numerical, not a proof)."""
    ts = list(norms)
    fig, axes = new_figure(1, len(ts), figsize=(5.5 * len(ts), 4.4), sharey=True, squeeze=False)
    Ls = list(range(steps[0], steps[1] + 1))
    colors = pyplot().get_cmap("viridis")(np.linspace(0.0, 0.9, len(Ls)))
    x = grid if spec.scheme.param else np.arange(1)
    for ax, t in zip(axes[0], ts):
        for k, L in enumerate(Ls):
            if spec.scheme.param:
                ax.plot(x, norms[t][L - 1], color=colors[k], lw=1.0, label=f"L = {L}" if len(Ls) <= 12 or
                        k in (0, len(Ls) - 1) else None)
            else:
                ax.plot([L], norms[t][L - 1], "o", color=colors[k])
        ax.axhline(1.0, color="black", lw=0.8, ls="--")
        ax.set_ylim(0, 2)
        ax.set_xlabel(spec.scheme.param or "L")
        ax.set_title(f"Δ{_sup(t)}" + (f"D{_sup(smoothness)}" if smoothness else "") + "S: ‖L-step‖∞^(1/L)")
        if spec.scheme.param:
            ax.legend(fontsize=7, ncol=2, loc="upper center")
    axes[0][0].set_ylabel("‖L-step operator‖∞^(1/L)")
    bottom = add_caption(fig, f"{spec.scheme.name}, C^{smoothness}: NUMERICAL, NOT A PROOF (float cascade); "
                      "dashed: threshold 1")
    fig.tight_layout(rect=(0, bottom, 1, 1))
    return save_figure(fig, path)


def plot_bracket(path: str, spec, bracket) -> str:
    """The Hölder-exponent bracket ``[K − log_m upper, K − log_m lower]`` against the parameter (m the arity)."""
    lo_h, hi_h = bracket.holder
    fig, ax = new_figure(figsize=(7, 4.4))
    g = bracket.grid
    if spec.scheme.param:
        lo_c = np.clip(lo_h, -1, bracket.smoothness + 4)
        hi_c = np.clip(hi_h, -1, bracket.smoothness + 4)
        ax.fill_between(g, lo_c, hi_c, color="tab:blue", alpha=0.3, lw=0, label="bracket")
        log = "log₂" if bracket.arity == 2 else f"log_{bracket.arity}"
        ax.plot(g, lo_c, color="tab:blue", lw=1.0, label=f"K − {log} min_L ‖(ΔD^KS)^L‖^(1/L), L ≤ {bracket.max_steps}")
        ax.plot(g, hi_c, color="tab:orange", lw=1.0, label=f"K − {log} max ρ(P)^(1/ℓ), ℓ ≤ {bracket.length}")
        ax.set_xlabel(spec.scheme.param)
    else:
        ax.errorbar([0], [(lo_h[0] + hi_h[0]) / 2], yerr=[[(hi_h[0] - lo_h[0]) / 2]], fmt="o", capsize=8)
        ax.set_xticks([0], [spec.scheme.name])
    for k in range(0, bracket.smoothness + 3):
        ax.axhline(k, color="grey", lw=0.5, ls=":")
    ax.axhline(bracket.smoothness + 1, color="firebrick", lw=0.8, ls="--",
               label=f"ceiling K + 1 = {bracket.smoothness + 1} of ΔD^KS")
    ax.set_ylabel("Hölder exponent of the limit functions")
    ax.set_title(f"{spec.scheme.name}: regularity bracket (numerical, not a proof), K = {bracket.smoothness}")
    if spec.scheme.param:
        ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    return save_figure(fig, path)


def plot_refine(path: str, title: str, polys: list[np.ndarray], limit: np.ndarray, closed: bool,
                warning: str | None = None) -> str:
    """Initial polygon, refined polygons and the limit curve (K98 Fig. 1 style)."""
    def closed_path(p):
        return np.vstack([p, p[:1]]) if closed else p

    fig, ax = new_figure(figsize=(7.5, 5))
    colors = pyplot().get_cmap("viridis")(np.linspace(0.25, 0.85, max(len(polys) - 1, 1)))
    p0 = closed_path(polys[0])
    ax.plot(p0[:, 0], p0[:, 1], "o-", color="black", lw=1.2, ms=5, label="initial polygon")
    for k, p in enumerate(polys[1:], 1):
        q = closed_path(p)
        ax.plot(q[:, 0], q[:, 1], ".-", color=colors[k - 1], lw=0.8, ms=3, label=f"level {k}")
    lc = closed_path(limit)
    label = "deep refinement (NOT a limit curve)" if warning else "limit curve"
    ax.plot(lc[:, 0], lc[:, 1], "-", color="firebrick", lw=2.0, alpha=0.8, label=label)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_title(title)
    ax.legend(fontsize=8, loc="best")
    caption = "floating-point refinement: a picture, not a proof" + (f". WARNING: {warning}" if warning else "")
    bottom = add_caption(fig, caption)
    fig.tight_layout(rect=(0, bottom, 1, 1))
    return save_figure(fig, path)


def plot_regularity(path: str, spec, l: int, band, grid: np.ndarray, holder, curves=None, breaks=None) -> str:
    """The certified band of the Hölder regularity against the parameter: on each piece a
    lower end valid for every parameter in it (a step), the certified upper end at its
    midpoint (a point, interpolatory schemes only), and the float bracket of ``prover
    bracket`` between them (numerical, not a proof).  ``curves``: ``[(w, s)]`` arrays of the exact
    function pieces (``s = l − log_m μ(w)`` sampled from the checked curves, drawn over the bracket);
    ``breaks``: the exact breakpoints (floats), marked; a point piece (``a = b``) is drawn as its bracket."""
    fig, ax = new_figure(figsize=(7.5, 4.6))
    lo_h, hi_h = holder
    ax.fill_between(grid, np.clip(lo_h, -1, l + 3), np.clip(hi_h, -1, l + 3), color="tab:grey", alpha=0.25, lw=0,
                    label="float bracket (numerical, not a proof)")
    for k, (ws, ss) in enumerate(curves or []):
        ax.plot(ws, ss, color="black", lw=1.8, label="exact l − log_m μ(w) (checked curve polytopes)" if k == 0 else None)
    for k, x in enumerate(breaks or []):
        ax.axvline(x, color="tab:purple", lw=0.9, ls=":", label="exact breakpoint" if k == 0 else None)
    seen: set = set()

    def once(text):
        if text in seen:
            return None
        seen.add(text)
        return text

    for k, p in enumerate(band):
        if getattr(p, "function", None):  # drawn as its exact curve
            continue
        a, b, lower, upper = p.a, p.b, p.lower, p.upper
        if a == b:  # a point piece: the bracket at the value
            ax.plot([float(a)] * 2, [float(lower), float(upper if upper is not None else lower)], color="tab:red",
                    lw=2.0, marker="_", ms=8, label=once("certified bracket at a value"))
            continue
        ax.plot([float(a), float(b)], [float(lower)] * 2, color="tab:blue", lw=2.2,
                label=once("certified lower end on the piece"))
        ax.plot([float(a), float(b)], [p.smoothness + 1] * 2, color="tab:blue", lw=0.8, ls="--",
                label=once("ceiling l + 1 of the piece's ΔD^l S"))
        if upper is not None:
            ax.plot([(float(a) + float(b)) / 2], [float(upper)], "v", color="tab:red", ms=6,
                    label=once("certified upper end at the midpoint"))
    ax.set_xlabel(spec.scheme.param)
    ax.set_ylabel("Hölder regularity")
    ax.set_title(f"{spec.scheme.name}: exact Hölder regularity where proved, certified brackets elsewhere" if curves else
                 f"{spec.scheme.name}: certified Hölder band (ΔD^l S, l per piece; float estimate with l = {l})",
                 fontsize=10 if curves else None)
    ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    return save_figure(fig, path)
