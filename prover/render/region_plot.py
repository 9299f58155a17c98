"""The region picture of a two-parameter scheme (issue 19 item 6): a drawing of certified data.

:func:`plot_region` draws, in the window of the two parameters, the proved boxes (filled), the
refuted boxes (hatched), the undecided boxes (grey) and curves (float polylines: the curve on
which C^l lives, the one-parameter lines the registries know), with a legend, the parameters'
names on the axes and a caption saying what is exact and what is a drawing.  It computes
nothing: the boxes are the exact rational boxes of a certificate drawn at their float corners,
the curves are sampled by the caller (:func:`prover.workflows.figure_data.curve_polylines`).
Matplotlib through :mod:`prover.render.plotting` (deterministic PNG).
"""

from __future__ import annotations

from fractions import Fraction

from prover.render.figures import add_caption
from prover.render.plotting import new_figure, save_figure

__all__ = ["plot_region"]

PROVED, REFUTED, UNDECIDED = "tab:green", "firebrick", "0.85"
CURVE_COLORS = ("tab:blue", "tab:purple", "tab:orange", "black", "tab:brown", "tab:cyan")


def _float(x) -> float:
    """A rational (Fraction, fmpq, int, or the text ``"p/q"``) or a float, as a float."""
    if isinstance(x, str):
        return float(Fraction(x))
    if hasattr(x, "p") and hasattr(x, "q"):  # fmpq
        return int(x.p) / int(x.q)
    return float(x)


def _boxes(data: dict, key: str) -> list[tuple[float, float, float, float]]:
    out = []
    for k, box in enumerate(data.get(key) or []):
        if len(box) != 4:
            raise ValueError(f"{key}[{k}] must be [x0, x1, y0, y1], got {box!r}")
        x0, x1, y0, y1 = (_float(v) for v in box)
        if not (x0 <= x1 and y0 <= y1):
            raise ValueError(f"{key}[{k}] has x0 > x1 or y0 > y1: {box!r}")
        out.append((x0, x1, y0, y1))
    return out


def _rectangles(boxes, **style):
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Rectangle

    return PatchCollection([Rectangle((x0, y0), x1 - x0, y1 - y0) for x0, x1, y0, y1 in boxes],
                           match_original=False, **style)


def plot_region(data: dict, path: str) -> str:
    """Write the region picture of ``data`` to the PNG ``path``; returns its base name.

    ``data``: ``{"params": [x, y], "window": [[x0, x1], [y0, y1]]`` (rationals),
    ``"proved"``, ``"refuted"``, ``"undecided"``: lists of boxes ``[x0, x1, y0, y1]`` (rationals),
    ``"curves"``: ``[{"label": str, "points": [[x, y], …]}]`` or ``"polylines": [[[x, y], …], …]``
    (floats, a drawing), ``"smoothness"``: l, ``"caption"``: str (what the data is)}``.
    Raises ValueError on malformed data."""
    params = data.get("params")
    if not (isinstance(params, (list, tuple)) and len(params) == 2 and all(isinstance(p, str) for p in params)):
        raise ValueError(f"params must be two names, got {params!r}")
    window = data.get("window")
    if not (isinstance(window, (list, tuple)) and len(window) == 2 and all(len(w) == 2 for w in window)):
        raise ValueError(f"window must be [[x0, x1], [y0, y1]], got {window!r}")
    (x0, x1), (y0, y1) = [(_float(a), _float(b)) for a, b in window]
    if not (x0 < x1 and y0 < y1):
        raise ValueError(f"the window {window!r} is empty")
    l = data.get("smoothness")
    proved, refuted, undecided = (_boxes(data, k) for k in ("proved", "refuted", "undecided"))

    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    fig, ax = new_figure(figsize=(7.5, 6.4))
    if undecided:
        ax.add_collection(_rectangles(undecided, facecolor=UNDECIDED, edgecolor="0.6", linewidth=0.3))
    if proved:
        ax.add_collection(_rectangles(proved, facecolor=PROVED, alpha=0.55, edgecolor="darkgreen", linewidth=0.3))
    if refuted:
        ax.add_collection(_rectangles(refuted, facecolor="none", hatch="//", edgecolor=REFUTED, linewidth=0.3))
    handles = [Patch(facecolor=PROVED, alpha=0.55, edgecolor="darkgreen", label=f"proved C^{l} (boxes, exact)"),
               Patch(facecolor="none", hatch="//", edgecolor=REFUTED, label=f"refuted C^{l} (exact)"),
               Patch(facecolor=UNDECIDED, edgecolor="0.6", label="undecided")]
    curves = data.get("curves") or []
    for k, curve in enumerate(curves):
        label = curve.get("label")
        color = CURVE_COLORS[k % len(CURVE_COLORS)]
        lines = curve.get("polylines")
        if lines is None:
            lines = [curve.get("points") or []]
        for line in lines:
            if len(line) >= 2:
                xs, ys = [float(p[0]) for p in line], [float(p[1]) for p in line]
                ax.plot(xs, ys, color=color, lw=1.6)
        longest = max(lines, key=len, default=[])
        if label and len(longest) >= 2:
            mx, my = longest[len(longest) * (k + 1) // (len(curves) + 1)]  # labels spread along their curves
            ax.annotate(label, (float(mx), float(my)), xytext=(4, 4), textcoords="offset points",
                        fontsize=8, color=color)
        if label:
            handles.append(Line2D([], [], color=color, lw=1.6, label=label))
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_xlabel(params[0])
    ax.set_ylabel(params[1])
    ax.set_title(f"C^{l} in the ({params[0]}, {params[1]}) plane" if l is not None else
                 f"the ({params[0]}, {params[1]}) plane")
    ax.legend(handles=handles, fontsize=8, loc="upper right", framealpha=0.9)
    text = ("filled: proved boxes and hatched: refuted boxes, each exact (certified for every point of the box, "
            "drawn at its float corners); grey: undecided; curves: float drawings of exact equations "
            "(a picture, not a proof).")
    if data.get("caption"):
        text = f"{data['caption']} {text}"
    bottom = add_caption(fig, text)
    fig.tight_layout(rect=(0, bottom, 1, 1))
    return save_figure(fig, path)
