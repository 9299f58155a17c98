"""K98 figures: the Cᵏ corridors of Corollary 8 (Fig. 3 style) and the band-limited
scheme of §7.4 (Fig. 4 style).  Drawing only: the float curves they draw are computed in
:mod:`prover.workflows.figure_data` (:func:`~prover.workflows.figure_data.corridor_panel`,
:func:`~prover.workflows.figure_data.fig3_panels`, :func:`~prover.workflows.figure_data.bandlimited_data`);
pictures, nothing here decides a claim (the corridor verdicts are exact,
:mod:`prover.methods.kobbelt.corridor`)."""

from __future__ import annotations

import numpy as np

from prover.render.plotting import new_figure, save_figure

__all__ = ["corridor_figure", "fig3_figure", "bandlimited_figure"]


# ------------------------------------------------------------------ corridors (Fig. 3)
def _draw(ax, panel: dict, bandlimited: bool = False):
    """Fig. 3 style: the corridor (grey) on [0, ½] (mirrored through μ(x) = -μ(½ - x)) and μ.
    ``panel``: ``{"k", "N", "x", "low", "xs", "mu" (None: no curve), "label"}`` (floats)."""
    k, N, x, low = panel["k"], panel["N"], panel["x"], panel["low"]
    ax.fill_between(x, low, 1.0, color="0.8", lw=0)
    ax.fill_between(0.5 - x, -1.0, -low, color="0.8", lw=0)
    if panel["mu"] is not None:
        ax.plot(panel["xs"], panel["mu"], color="black", lw=1.3, label=panel["label"])
    if bandlimited:  # K98 §7.4: μ_∞ = 1 on [0, ¼), -1 on (¼, ½], passes through every corridor
        ax.plot([0, 0.25, 0.25, 0.5], [1, 1, -1, -1], color="tab:red", lw=1.0, ls="--", label=r"$\mu_\infty$ (K98 §7.4)")
    ax.axhline(0, color="0.5", lw=0.5)
    ax.axvline(0.25, color="0.5", lw=0.5, ls=":")
    ax.set_xlim(0, 0.5)
    ax.set_ylim(-1.05, 1.05)
    ax.set_xlabel("x")
    ax.set_title(f"$C^{k}$ corridor (l = {N - k}, N = {N})")


def corridor_figure(path: str, panels: list, bandlimited: bool = False) -> str:
    """Draw corridors; ``panels``: list of :func:`prover.workflows.figure_data.corridor_panel` data.
    Deterministic PNG."""
    n = len(panels)
    cols = min(n, 2)
    rows = (n + cols - 1) // cols
    fig, axes = new_figure(rows, cols, figsize=(5.2 * cols, 3.8 * rows), squeeze=False)
    for ax, panel in zip(axes.flat, panels):
        _draw(ax, panel, bandlimited)
        ax.set_ylabel("μ(x)")
        if panel["label"]:
            ax.legend(loc="upper right", fontsize=8)
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    fig.text(0.5, 0.005, "grey: the C^k corridor of K98 Corollary 8 on (0, 1/4),\nmirrored on (1/4, 1/2) by "
             "μ(x) = -μ(1/2 - x); black: μ(x) = λ(x) - 1" + ("; dashed: the band-limited μ_∞" if bandlimited
                                                           else ""), ha="center", fontsize=8)
    fig.tight_layout(rect=(0, 0.06 if rows == 1 else 0.035, 1, 1))
    return save_figure(fig, path)


def fig3_figure(path: str, panels: list) -> str:
    """K98 Fig. 3 style: the C^k corridors, k = 0..3, l = k + 1, with μ of dd-(2k+2) (each PROVED;
    ``panels`` from :func:`prover.workflows.figure_data.fig3_panels`) and the step μ_∞ of the
    band-limited scheme (K98 §7.4), dashed."""
    return corridor_figure(path, panels, bandlimited=True)


# ------------------------------------------------------------------ band-limited scheme (Fig. 4)
def bandlimited_figure(path: str, data: dict) -> str:
    """Fig. 4 style: the initial closed polygon, refinement levels 1..levels, and the limit
    (``data`` from :func:`prover.workflows.figure_data.bandlimited_data`)."""
    p0, lim, refined = data["polygon"], data["limit"], data["levels"]
    levels = len(refined)
    fig, axes = new_figure(1, levels + 2, figsize=(3.0 * (levels + 2), 3.3), sharex=True, sharey=True)

    def closed(a):
        return np.vstack([a, a[:1]])

    for i, ax in enumerate(axes):
        ax.plot(*closed(p0).T, color="0.6", lw=0.8, ls="--")
        if i == 0:
            ax.plot(*closed(p0).T, "o-", color="black", ms=4, lw=1)
            ax.set_title("$P_0$ (n = %d)" % len(p0))
        elif i <= levels:
            pm = refined[i - 1]
            ax.plot(*closed(pm).T, "o-", color="tab:blue", ms=2.5, lw=0.9)
            ax.plot(*p0.T, "o", color="black", ms=4)
            ax.set_title(f"$P_{i}$ ({len(pm)} points)")
        else:
            ax.plot(*closed(lim).T, color="tab:red", lw=1.2)
            ax.plot(*p0.T, "o", color="black", ms=4)
            ax.set_title(r"limit $P_\infty$")
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
    fig.text(0.5, 0.01, "K98 §7.4: the C^∞ band-limited scheme, refined by zero-padding the FFT; "
             "black dots: the original vertices (interpolated)", ha="center", fontsize=8)
    fig.tight_layout(rect=(0, 0.05, 1, 0.95))
    return save_figure(fig, path)
