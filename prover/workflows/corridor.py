"""``prover corridor``: decide K98 Corollary 8 for a scheme and optionally draw the corridor.

Typed options in, a typed result out; the command line builds the options and
prints the result (prover/render/kobbelt_text.py).
"""

from __future__ import annotations

from dataclasses import dataclass

from prover.input.spec import load_scheme
from prover.methods.kobbelt.corridor import CorridorResult, corridor
from prover.render.kobbelt_figures import corridor_figure
from prover.workflows.figure_data import corridor_panel
from prover.workflows.common import check_plot_path, draw, require_binary

__all__ = ["CorridorOptions", "CorridorRun", "run_corridor"]


@dataclass(frozen=True)
class CorridorOptions:
    """The scheme (with ``sets``, ``NAME=EXPR``), the smoothness ``k``, ``l`` (default ``k + 1``)
    and an optional PNG path for the Fig. 3 style plot."""

    scheme: str
    k: int
    l: int | None = None
    sets: tuple[str, ...] = ()
    plot: str | None = None


@dataclass(frozen=True)
class CorridorRun:
    result: CorridorResult
    plot: str | None     # the PNG written, if any


def run_corridor(options: CorridorOptions) -> CorridorRun:
    """K98 Corollary 8 (prover/methods/kobbelt/corridor.py), and the plot if asked."""
    check_plot_path(options.plot)
    spec = load_scheme(options.scheme, list(options.sets))
    require_binary(spec, "prover corridor")
    res = corridor(spec.scheme, options.k, options.l)
    plot = None
    if options.plot:
        label = spec.scheme.name + "".join(f" {s}" for s in options.sets)
        plot = draw(options.plot, lambda: corridor_figure(options.plot, [corridor_panel(res.k, res.N, res.mu, f"μ of {label}")]))
    return CorridorRun(res, plot)
