"""The figures of ``prover report`` (through :mod:`prover.render.plotting`).

* :func:`smoothness_figure` — for each ``k``, the exact ``C^k`` answer of its checked
  certificate along the parameter: proved, refuted (hatched), undecided; drawn at the
  decimals of the exact endpoints;
* :func:`regularity_figure` — the Hölder exponent: the numerical bracket of
  ``prover bracket`` (not a proof) and, when present, the certified band;
* :func:`limit_figure` — the basic limit function and its first derivative at a few
  parameter values (refined delta sequences: numerical, not a proof).
"""

from __future__ import annotations

import numpy as np

from prover.render.expr import name_latex
from prover.render.numbers import decimal_of
from prover.render.plotting import new_figure, pyplot, save_figure

__all__ = ["smoothness_figure", "regularity_figure", "limit_figure", "window_of"]

_PROVED, _REFUTED, _UNDECIDED = "tab:green", "firebrick", "0.8"


def _x(e, default: float) -> float:
    return default if e is None else float(decimal_of(e))


def _param_label(data) -> str:
    """The parameter's name as matplotlib mathtext (``θ`` for ``theta``)."""
    return "$" + name_latex(data.param) + "$" if data.param else ""


def window_of(data) -> tuple[float, float]:
    """The parameter window drawn: the report's range."""
    pr = data.options.param_range
    return (float(pr[0]), float(pr[1])) if pr is not None else (-1.0, 1.0)


def smoothness_figure(path: str, data) -> str:
    certs = data.dgl()
    lo, hi = window_of(data)
    fig, ax = new_figure(figsize=(7.5, 1.1 + 0.55 * len(certs)))
    for c in certs:
        k, cl = c["claim"]["smoothness"], c["claim"]
        y = k
        if data.param is None:  # one value: a square per k
            colour = _PROVED if cl["region"] else _REFUTED if cl["refuted"] else _UNDECIDED
            ax.barh(y, 1.0, left=-0.5, height=0.6, color=colour, hatch="//" if colour == _REFUTED else None,
                    edgecolor="white" if colour == _REFUTED else colour)
            continue
        for iv in cl["region"]:
            a, b = _x(iv["lower"], lo), _x(iv["upper"], hi)
            ax.barh(y, b - a, left=a, height=0.6, color=_PROVED, lw=0)
        for p in cl["points"]:
            ax.plot([float(decimal_of(p))], [y], "o", color=_PROVED, ms=6, mec="black", mew=0.6)
        for p in cl["refuted"]:
            a, b = _x(p["lower"], lo), _x(p["upper"], hi)
            if b - a > 0:
                ax.barh(y, b - a, left=a, height=0.6, color="white", hatch="///", edgecolor=_REFUTED, lw=0)
            else:
                ax.plot([a], [y], "x", color=_REFUTED, ms=7, mew=1.5)
        for p in cl["undecided"]:
            a, b = _x(p["lower"], lo), _x(p["upper"], hi)
            if b - a > 0:
                ax.barh(y, b - a, left=a, height=0.6, color=_UNDECIDED, lw=0)
            else:
                ax.plot([a], [y], "s", color="0.5", ms=5)
    ax.set_yticks([c["claim"]["smoothness"] for c in certs],
                  [f"$C^{{{c['claim']['smoothness']}}}$" for c in certs])
    ax.set_ylim(-0.6, len(certs) - 0.4)
    if data.param is None:
        ax.set_xlim(-1, 1)
        ax.set_xticks([])
    else:
        ax.set_xlim(lo, hi)
        ax.set_xlabel(_param_label(data))
    handles = [pyplot().Rectangle((0, 0), 1, 1, color=_PROVED), pyplot().Rectangle(
        (0, 0), 1, 1, facecolor="white", hatch="///", edgecolor=_REFUTED), pyplot().Rectangle(
        (0, 0), 1, 1, color=_UNDECIDED)]
    ax.legend(handles, ["proved", "refuted", "undecided"], fontsize=8, loc="center left", bbox_to_anchor=(1.01, 0.5),
              frameon=False)
    ax.set_title(f"{data.spec_name}: the exact $C^k$ answers of the checked certificates", fontsize=10)
    fig.tight_layout()
    return save_figure(fig, path)


def regularity_figure(path: str, data) -> str:
    b = data.bracket
    lo_h, hi_h = b.holder
    K = b.smoothness
    fig, ax = new_figure(figsize=(7.5, 3.8))
    if data.param is not None:
        g = b.grid
        # no Hölder exponent where C^0 is refuted (a checked certificate): the bracket is not drawn there
        off = np.array([data.c0_refuted_at(float(x)) for x in g], dtype=bool)
        lo_h = np.where(off, np.nan, np.asarray(lo_h, dtype=float))
        hi_h = np.where(off, np.nan, np.asarray(hi_h, dtype=float))
        lo_c, hi_c = np.clip(lo_h, -1, K + 2), np.clip(hi_h, -1, K + 2)
        ax.fill_between(g, lo_c, hi_c, color="tab:blue", alpha=0.3, lw=0,
                        label="numerical bracket (not a proof)")
        ax.plot(g, lo_c, color="tab:blue", lw=1.0)
        ax.plot(g, hi_c, color="tab:blue", lw=1.0)
        ax.set_xlim(*window_of(data))
        ax.set_xlabel(_param_label(data))
    else:
        ax.errorbar([0], [(lo_h[0] + hi_h[0]) / 2], yerr=[[(hi_h[0] - lo_h[0]) / 2]], fmt="o", capsize=8,
                    label="numerical bracket (not a proof)")
        ax.set_xticks([0], [data.spec_name])
    for i, p in enumerate(data.band_pieces()):
        lower, upper = float(p["lower"]), None if p["upper"] is None else float(p["upper"])
        if p["lower_end"] is None:  # one value
            ax.plot([-0.3, 0.3], [lower, lower], color="darkgreen", lw=2.0, label="certified lower end")
            if upper is not None:
                ax.plot([-0.3, 0.3], [upper, upper], color="darkgreen", lw=1.0, ls="--",
                        label="certified upper end")
            continue
        a, b, v = float(p["lower_end"]), float(p["upper_end"]), float(p["value"])
        ax.plot([a, b], [lower, lower], color="darkgreen", lw=2.0,
                label="certified lower end (whole piece)" if i == 0 else None)
        ax.plot([a, b], [p["smoothness"] + 1] * 2, color="darkgreen", lw=0.8, ls="--",
                label="ceiling l + 1 of the piece's ΔD^l S" if i == 0 else None)
        if upper is not None:
            ax.plot([v, v], [lower, upper], color="darkgreen", lw=1.0)
            ax.plot([v], [upper], "v", color="darkgreen", ms=5,
                    label="certified upper end (at the value)" if i == 0 else None)
    finite = np.concatenate([lo_h[np.isfinite(lo_h)], hi_h[np.isfinite(hi_h)]] + [
        np.array([float(p[k]) for k in ("lower", "upper") if p[k] is not None] + [p["smoothness"] + 1.0])
        for p in data.band_pieces() if p["lower_end"] is not None] + [
        np.array([float(p[k]) for k in ("lower", "upper") if p[k] is not None]) for p in data.band_pieces()
        if p["lower_end"] is None])
    bottom, top = (float(finite.min()), float(finite.max())) if finite.size else (0.0, K + 1.0)
    bottom, top = max(bottom - 0.3, -1.0), min(top + 0.3, K + 2.0)
    ax.set_ylim(bottom, top)
    for k in range(int(np.floor(bottom)), int(np.ceil(top)) + 1):
        ax.axhline(k, color="grey", lw=0.5, ls=":")
    ax.set_ylabel("Hölder exponent")
    ax.set_title(f"{data.spec_name}: Hölder regularity of the limit functions", fontsize=10)
    ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    return save_figure(fig, path)


def limit_figure(path: str, data) -> str:
    curves = data.curves
    derivs = any(c.derivative is not None for c in curves)
    fig, axes = new_figure(1, 2 if derivs else 1, figsize=(11 if derivs else 6, 3.8), squeeze=False)
    colours = pyplot().get_cmap("viridis")(np.linspace(0.0, 0.85, max(len(curves), 1)))
    for c, colour in zip(curves, colours):
        label = "$" + name_latex(data.param) + f" = {c.value}$" if data.param and c.value is not None \
            else data.spec_name
        axes[0][0].plot(c.x, c.y, color=colour, lw=1.2, label=label)
        if derivs and c.derivative is not None:
            axes[0][1].plot(*c.derivative, color=colour, lw=1.2, label=label)
    axes[0][0].set_title("basic limit function φ (numerical)", fontsize=10)
    axes[0][0].set_xlabel("x (from its control point)")
    if derivs:
        axes[0][1].set_title("its derivative φ′ (numerical, where C¹ is proved)", fontsize=10)
        axes[0][1].set_xlabel("x (from its control point)")
    for ax in axes[0]:
        ax.axhline(0, color="grey", lw=0.5)
        ax.grid(True, lw=0.3, alpha=0.5)
        if data.param is not None:
            ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    return save_figure(fig, path)
