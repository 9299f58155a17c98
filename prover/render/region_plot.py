"""The region picture of a two-parameter scheme (issue 19 item 6): a drawing of certified data.

:func:`plot_region` draws, in the window of the two parameters, the proved boxes (filled), the
refuted boxes (hatched), the undecided boxes (grey) and curves (float polylines: the curve on
which C^l lives, the one-parameter lines the registries know), with a legend, the parameters'
names on the axes and a caption saying what is exact and what is a drawing.  Labels are placed
so that they do not collide (:func:`region_figure`): each curve has a letter; its full label is
written on the curve where it fits inside the axes without overlapping another label, else only
the letter, and the legend beside the axes (never over the data) names every letter.  It computes
nothing: the boxes are the exact rational boxes of a certificate drawn at their float corners,
the curves are sampled by the caller (:func:`prover.workflows.figure_data.curve_polylines`).
Matplotlib through :mod:`prover.render.plotting` (deterministic PNG).
"""

from __future__ import annotations

import textwrap
from fractions import Fraction

from prover.render.figures import add_caption
from prover.render.plotting import new_figure, save_figure

__all__ = ["plot_region", "region_figure", "LABEL_FRACTIONS"]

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


LABEL_FRACTIONS = (0.5, 0.35, 0.65, 0.2, 0.8, 0.1, 0.9, 0.27, 0.73, 0.43, 0.57, 0.05, 0.95)
"""Where along a curve (fractions of its longest piece) a label is tried, in this order."""

_OFFSETS = ((3, 3, "left", "bottom"), (-3, 3, "right", "bottom"), (3, -3, "left", "top"), (-3, -3, "right", "top"))
_PAD = 2.0  # pixels between labels, and inside the axes


def _validated(data: dict):
    params = data.get("params")
    if not (isinstance(params, (list, tuple)) and len(params) == 2 and all(isinstance(p, str) for p in params)):
        raise ValueError(f"params must be two names, got {params!r}")
    window = data.get("window")
    if not (isinstance(window, (list, tuple)) and len(window) == 2 and all(len(w) == 2 for w in window)):
        raise ValueError(f"window must be [[x0, x1], [y0, y1]], got {window!r}")
    (x0, x1), (y0, y1) = [(_float(a), _float(b)) for a, b in window]
    if not (x0 < x1 and y0 < y1):
        raise ValueError(f"the window {window!r} is empty")
    return params, (x0, x1, y0, y1), tuple(_boxes(data, k) for k in ("proved", "refuted", "undecided"))


def _tag(k: int) -> str:
    return chr(ord("A") + k) if k < 26 else f"C{k}"


def _fits(bb, inside, placed) -> bool:
    if bb.x0 < inside.x0 + _PAD or bb.x1 > inside.x1 - _PAD or bb.y0 < inside.y0 + _PAD or bb.y1 > inside.y1 - _PAD:
        return False
    return not any(bb.x0 < q.x1 + _PAD and q.x0 < bb.x1 + _PAD and bb.y0 < q.y1 + _PAD and q.y0 < bb.y1 + _PAD
                   for q in placed)


def _place(ax, renderer, text: str, points, color, inside, placed):
    """The first candidate (point along the curve, offset) where ``text`` fits; the annotation or None."""
    if len(points) < 1:
        return None
    ann = ax.annotate(text, (0.0, 0.0), xytext=(5, 5), textcoords="offset points", fontsize=8, color=color,
                      zorder=5, bbox={"boxstyle": "round,pad=0.15", "facecolor": "white", "edgecolor": color,
                                      "linewidth": 0.6, "alpha": 0.9})
    for f in LABEL_FRACTIONS:
        x, y = points[min(int(f * (len(points) - 1) + 0.5), len(points) - 1)]
        for dx, dy, ha, va in _OFFSETS:
            ann.xy = (float(x), float(y))
            ann.set_position((dx, dy))
            ann.set_ha(ha)
            ann.set_va(va)
            bb = ann.get_window_extent(renderer)
            if _fits(bb, inside, placed):
                placed.append(bb)
                return ann
    ann.remove()
    return None


def region_figure(data: dict):
    """The figure of :func:`plot_region` and its label layout, ``(fig, layout)``: per curve
    ``{"label", "tag", "inline": full label on the curve?, "shown": text on the curve or None,
    "bbox": (x0, y0, x1, y1) in pixels or None}``; ``layout["axes"]`` and ``layout["legend"]``
    are the pixel boxes of the axes and the legend.  Raises ValueError on malformed data."""
    params, (x0, x1, y0, y1), (proved, refuted, undecided) = _validated(data)
    l = data.get("smoothness")

    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    fig, ax = new_figure(figsize=(10.0, 6.4))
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
    drawn = []  # (k, label, colour, the points of its longest piece)
    for k, curve in enumerate(curves):
        label = curve.get("label")
        color = CURVE_COLORS[k % len(CURVE_COLORS)]
        lines = curve.get("polylines")
        if lines is None:
            lines = [curve.get("points") or []]
        for line in lines:
            if len(line) >= 2:
                ax.plot([float(p[0]) for p in line], [float(p[1]) for p in line], color=color, lw=1.6)
        longest = max(lines, key=len, default=[])
        inside = [p for p in longest if x0 <= float(p[0]) <= x1 and y0 <= float(p[1]) <= y1]
        if label:
            drawn.append((k, label, color, inside))
            handles.append(Line2D([], [], color=color, lw=1.6,
                                  label="\n".join(textwrap.wrap(f"{_tag(k)}: {label}", 44))))
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_xlabel(params[0])
    ax.set_ylabel(params[1])
    ax.set_title(f"C^{l} in the ({params[0]}, {params[1]}) plane" if l is not None else
                 f"the ({params[0]}, {params[1]}) plane")
    text = ("filled: proved boxes and hatched: refuted boxes, each exact (certified for every point of the box, "
            "drawn at its float corners); grey: undecided; curves: float drawings of exact equations "
            "(a picture, not a proof); each curve is named by its letter in the legend.")
    if data.get("caption"):
        text = f"{data['caption']} {text}"
    bottom = add_caption(fig, text)
    fig.subplots_adjust(left=0.08, right=0.62, top=0.93, bottom=bottom + 0.08)
    legend = ax.legend(handles=handles, fontsize=8, loc="upper left", bbox_to_anchor=(1.03, 1.0), borderaxespad=0.0,
                       framealpha=0.95)
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    box = ax.get_window_extent(renderer)
    placed: list = []
    layout: dict = {"curves": [], "axes": tuple(box.extents), "legend": tuple(legend.get_window_extent(renderer).extents)}
    for k, label, color, points in drawn:
        entry = {"label": label, "tag": _tag(k), "inline": False, "shown": None, "bbox": None}
        for text_shown in (f"{_tag(k)}: {label}", _tag(k)):
            ann = _place(ax, renderer, text_shown, points, color, box, placed)
            if ann is not None:
                entry.update(inline=text_shown != _tag(k), shown=text_shown, bbox=tuple(placed[-1].extents))
                break
        layout["curves"].append(entry)
    return fig, layout


def plot_region(data: dict, path: str) -> str:
    """Write the region picture of ``data`` to the PNG ``path``; returns its base name.

    ``data``: ``{"params": [x, y], "window": [[x0, x1], [y0, y1]]`` (rationals),
    ``"proved"``, ``"refuted"``, ``"undecided"``: lists of boxes ``[x0, x1, y0, y1]`` (rationals),
    ``"curves"``: ``[{"label": str, "points": [[x, y], …]}]`` or ``"polylines": [[[x, y], …], …]``
    (floats, a drawing), ``"smoothness"``: l, ``"caption"``: str (what the data is)}``.
    Raises ValueError on malformed data."""
    fig, _ = region_figure(data)
    return save_figure(fig, path)
