"""``prover sweep``: certified regions over a range of step counts L and
difference orders t, their running union over L (isolated proved values
included), the refuted region and the undecided gap; optionally a float
picture of the norms (not a proof) and, with ``--numeric``, float norms and a
numerical regularity bracket instead (:mod:`prover.methods.explore.numeric`).

Every exact row is one ``certify --steps L --diff t`` run
(:func:`prover.workflows.certify.run_certify`), with its certificate written
under ``--out`` exactly as ``prover certify`` writes it.  With a time limit the
sweep stops between rows; the rows not run are listed (their region undecided).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np

from prover.algebra.derive import derived_symbol, one_plus_z_multiplicity, sigma_text, smoothness_conditions
from prover.check.limits import MAX_GRID_POINTS, MAX_NUMERIC_STEPS, MAX_PRODUCT_LENGTH
from prover.errors import InputError
from prover.exact.algebraic import RealAlgebraic
from prover.exact.lineset import LineSet, Piece
from prover.exact.region import Interval, contains, union
from prover.input.spec import SchemeSpec, load_scheme
from prover.methods.dgl.smoothness import SmoothnessAnalysis, analyse_smoothness
from prover.methods.explore.numeric import coefficient_array, regularity_bracket, step_norms
from prover.render.figures import plot_numeric, plot_sweep, plot_window, sweep_grid
from prover.workflows.figure_data import sweep_norm_curves
from prover.render.text import refuted_pieces
from prover.workflows.certify import CertifyOptions, run_certify, write_certificate
from prover.workflows.common import (at_most, check_plot_path, check_residues, check_steps, deadline, draw,
                                     fmpq_range, require_parameter, time_limit_text)

__all__ = ["SweepOptions", "SweepRow", "SweepResult", "NumericResult", "parse_range", "available_diffs", "load",
           "plan", "run_sweep", "run_numeric_sweep", "numeric_grid", "numeric_points"]

_RANGE = re.compile(r"^\s*(-?\d+)\s*(?:\.\.\s*(-?\d+)\s*)?$")


def parse_range(text: str, option: str, minimum: int = 1) -> tuple[int, int]:
    """``"A..B"`` (or ``"A"``) -> ``(A, B)`` with ``minimum <= A <= B``."""
    m = _RANGE.match(text or "")
    if not m:
        raise InputError(f"{option} needs A..B with integers A <= B (e.g. 1..4), got {text!r}")
    a = int(m.group(1))
    b = int(m.group(2)) if m.group(2) is not None else a
    if a < minimum:
        raise InputError(f"{option} must start at >= {minimum}, got {text!r}")
    if b < a:
        raise InputError(f"{option} needs A <= B, got {text!r}")
    return a, b


@dataclass(frozen=True)
class SweepOptions:
    """``steps = (A, B)``: L = A..B; ``diffs = (T1, T2)`` or None (every available t);
    ``numeric``: float norms and bracket on ``points`` grid points (products up to ``length``)."""

    scheme: str
    smoothness: int
    steps: tuple[int, int]
    diffs: tuple[int, int] | None = None
    sets: tuple[str, ...] = ()
    param_range: tuple[Fraction, Fraction] | None = None
    out: str = "certificates"
    plot: str | None = None
    numeric: bool = False
    points: int = 101
    length: int = 10
    time_limit: float | None = None


def available_diffs(scheme, smoothness: int, isolated: bool = False) -> list[int]:
    """The difference orders ``t`` with ``σ_m^{K+t}`` (binary ``(1+z)^{K+t}``) dividing the
    symbol identically (and ``alpha(1) = m``); with ``isolated``, also those available only at finitely many
    rational parameter values (e.g. t = 2 for C¹ of the 4-point scheme at w = 1/16),
    which ``analyse_smoothness`` decides at those values."""
    if smoothness_conditions(scheme, 1).status != "identically":  # alpha(1) = 2 identically?
        return []
    t_ident = max(one_plus_z_multiplicity(scheme) - smoothness, 0)
    t_max = t_ident
    if isolated:
        cond = smoothness_conditions(scheme, smoothness + t_ident + 1)
        if cond.status == "at":
            for v in cond.values:
                if v.is_rational():
                    at_v = scheme.at(v.rational())
                    t_max = max(t_max, one_plus_z_multiplicity(at_v) - smoothness)
    return list(range(1, t_max + 1))


def load(options: SweepOptions) -> SchemeSpec:
    """The scheme, with the options checked (nothing run yet)."""
    if options.numeric:
        at_most("--steps", options.steps[1], MAX_NUMERIC_STEPS, "MAX_NUMERIC_STEPS",
                f" (the float L-step cascade has about 2^{options.steps[1]} coefficients per grid point)")
        at_most("--points", options.points, MAX_GRID_POINTS, "MAX_GRID_POINTS")
        at_most("--length", options.length, MAX_PRODUCT_LENGTH, "MAX_PRODUCT_LENGTH",
                f" (2^{options.length} products per grid point)")
    else:
        check_steps("--steps", options.steps[1])
    check_plot_path(options.plot)
    spec = load_scheme(options.scheme, list(options.sets))
    m = spec.scheme.arity
    if options.numeric and m != 2:
        at_most("--steps", m ** options.steps[1], 2 ** MAX_NUMERIC_STEPS, "MAX_NUMERIC_STEPS",
                f" (the float L-step cascade has about {m}^{options.steps[1]} coefficients per grid point)")
    elif not options.numeric:
        check_residues("--steps", options.steps[1], m)
    require_parameter(spec, options.param_range)
    fmpq_range(options.param_range)
    return spec


def plan(options: SweepOptions, spec: SchemeSpec) -> tuple[list[int], list[int]]:
    """``(diffs, extra)``: the difference orders of every row, and those available only at
    isolated values (a row only where they prove a new value)."""
    K = options.smoothness
    avail = available_diffs(spec.scheme, K, isolated=not options.numeric)
    if options.diffs is not None:
        diffs = list(range(options.diffs[0], options.diffs[1] + 1))
        bad = [t for t in diffs if t not in avail]
        if bad:
            have = f"{avail[0]}..{avail[-1]}" if avail else "none"
            raise InputError(f"--diff {bad[0]} is not available for C^{K} of {spec.scheme.name}: "
                             f"{sigma_text(spec.scheme.arity)}^{K + bad[0]} does not divide the symbol (identically or at a rational value) "
                             f"(available: {have})")
        return diffs, []
    ident = available_diffs(spec.scheme, K)
    diffs = ident or [1]
    return diffs, [t for t in avail if t not in diffs]


@dataclass
class SweepRow:
    t: int
    steps: int
    analysis: SmoothnessAnalysis
    certificate: str
    union: list[Interval] = field(default_factory=list)        # this t, all L' <= L
    union_points: list[RealAlgebraic] = field(default_factory=list)      # isolated values proved, outside union
    union_all: list[Interval] = field(default_factory=list)    # every t of the sweep, all L' <= L
    union_all_points: list[RealAlgebraic] = field(default_factory=list)  # isolated values proved, outside union_all
    undecided: list[Piece] = field(default_factory=list)       # gap between union_all (+ points) and refuted


@dataclass
class SweepResult:
    spec: SchemeSpec
    smoothness: int
    rows: list[SweepRow]
    refuted: list[Piece]
    not_run: list[tuple[int, int]] = field(default_factory=list)  # (t, L) left out by the time limit
    stopped: str | None = None
    plot: str | None = None


def _points_outside(rows: list[SweepRow], region: list[Interval]) -> list[RealAlgebraic]:
    out: list[RealAlgebraic] = []
    for r in rows:
        for v in r.analysis.points:
            if not contains(region, v) and not any(v == w for w in out):
                out.append(v)
    return sorted(out)


class _RowStopped(Exception):
    """The deadline passed inside a row (not the first): the row is not run."""


def run_sweep(options: SweepOptions, *, spec: SchemeSpec | None = None, executor=None, tick=None,
              should_stop=None) -> SweepResult:
    """Run ``certify`` for every ``(t, L)``; rows ordered by L, then t.  ``tick(1)`` after
    each row of ``diffs``; ``should_stop()`` asked between rows and, after the first row,
    after every residue (a row stopped half-way is not run; default: from
    ``options.time_limit``)."""
    spec = spec or load(options)
    diffs, extra = plan(options, spec)
    if should_stop is None:
        should_stop = deadline(options.time_limit)
    rows: list[SweepRow] = []
    not_run: list[tuple[int, int]] = []
    prange = fmpq_range(options.param_range)

    def row_tick(k: int) -> None:  # after every residue of a row: a row running at the deadline is dropped
        if should_stop is not None and rows and should_stop():
            raise _RowStopped

    for L in range(options.steps[0], options.steps[1] + 1):
        for t in diffs + extra:
            if should_stop is not None and rows and should_stop():
                if t in diffs:
                    not_run.append((t, L))
                continue
            if t in diffs:
                try:
                    res = run_certify(CertifyOptions(options.scheme, options.smoothness, L, diff=t, sets=options.sets,
                                                     param_range=options.param_range, out=options.out),
                                      spec=spec, executor=executor, tick=row_tick)
                except _RowStopped:
                    not_run.append((t, L))
                    continue
                rows.append(SweepRow(t, L, res.analysis, res.path))
                if tick is not None:
                    tick(1)
                continue
            try:
                a = analyse_smoothness(spec.scheme, options.smoothness, L, diff=t, param_range=prange,
                                       executor=executor, tick=row_tick)
            except _RowStopped:
                continue
            covered = union([r.analysis.region for r in rows])
            old = [v for r in rows for v in r.analysis.points]
            if all(contains(covered, v) or any(v == w for w in old) for v in a.points):
                continue  # proves no value that no row so far proves
            _cert, path = write_certificate(spec, a, options.out)
            rows.append(SweepRow(t, L, a, path))
    lower = upper = None
    if prange is not None:
        lower, upper = (RealAlgebraic.from_rational(x) for x in prange)
    for row in rows:
        mine = [r for r in rows if r.t == row.t and r.steps <= row.steps]
        upto = [r for r in rows if r.steps <= row.steps]
        row.union = union([r.analysis.region for r in mine])
        row.union_points = _points_outside(mine, row.union)
        row.union_all = union([r.analysis.region for r in upto])
        row.union_all_points = _points_outside(upto, row.union_all)
        proved = LineSet.from_region(row.union_all).union(LineSet.finite(row.union_all_points))
        refuted = LineSet.empty()
        for r in row.analysis.refuted:
            refuted = refuted.union(LineSet.from_piece(r.piece))
        row.undecided = LineSet.open_interval(lower, upper).minus(proved).minus(refuted).pieces()
    stopped = None
    if not_run:
        stopped = time_limit_text(options.time_limit) if options.time_limit else "stopped"
    result = SweepResult(spec, options.smoothness, rows, refuted_pieces(rows[-1].analysis), not_run, stopped)
    if options.plot:
        grid = sweep_grid(rows, spec.scheme.param)
        curves = sweep_norm_curves(spec.scheme, options.smoothness, rows, grid)
        result.plot = draw(options.plot, lambda: plot_sweep(options.plot, spec, options.smoothness, rows,
                                                            result.refuted, grid, curves))
    return result


# -- numeric (not a proof) --------------------------------------------------

def _nice_step(raw: float) -> float:
    """The smallest of 1, 2, 2.5, 5 times a power of ten that is >= ``raw``."""
    e = math.floor(math.log10(raw))
    for m in (1, 2, 2.5, 5, 10):
        if m * 10**e >= raw * (1 - 1e-12):
            return m * 10**e
    return 10 ** (e + 1)  # pragma: no cover


def numeric_grid(spec: SchemeSpec, smoothness: int, param_range, points: int) -> np.ndarray:
    """The parameter grid: ``points`` values from LO to HI, or, without a range, a window
    around the exact pieces of L = 1 with a round step (grid values are short decimals)."""
    if spec.scheme.param is None:
        return np.array([0.0])
    if param_range is not None:
        return np.linspace(float(param_range[0]), float(param_range[1]), points)
    lo, hi = plot_window([analyse_smoothness(spec.scheme, smoothness, 1)])
    if points == 1:
        return np.array([round((lo + hi) / 2, 6)])
    step = _nice_step((hi - lo) / (points - 1))
    start = math.floor(lo / step) * step
    if start + step * (points - 1) < hi:  # the floor shifted the window: keep hi inside
        start = math.ceil(hi / step) * step - step * (points - 1)
    return start + step * np.arange(points)


@dataclass
class NumericResult:
    spec: SchemeSpec
    smoothness: int
    steps: tuple[int, int]
    grid: np.ndarray
    norms: dict            # t -> (L, G) array of ‖(ΔᵗDᴷS)^L‖∞^{1/L}
    bracket: object        # prover.methods.explore.numeric.Bracket or None
    plot: str | None = None


def numeric_points(options: SweepOptions, spec: SchemeSpec) -> int:
    """Work units of a numeric sweep (a progress bar's total)."""
    diffs, _ = plan(options, spec)
    n = 1 if spec.scheme.param is None else options.points
    return n * (len(diffs) + (1 in diffs))


def run_numeric_sweep(options: SweepOptions, *, spec: SchemeSpec | None = None, tick=None) -> NumericResult:
    """Float norms ‖(ΔᵗDᴷS)^L‖∞^{1/L} for L = A..B and the bracket of ρ(ΔDᴷS) (numerical, not a proof)."""
    spec = spec or load(options)
    diffs, _ = plan(options, spec)
    K = options.smoothness
    if 1 not in available_diffs(spec.scheme, K):
        raise InputError(f"--numeric needs ΔD^{K}S: {sigma_text(spec.scheme.arity)}^{K + 1} does not divide "
                         f"the symbol of {spec.scheme.name} identically")
    grid = numeric_grid(spec, K, options.param_range, options.points)
    B = options.steps[1]
    norms, raws = {}, {}
    for t in diffs:
        gamma = derived_symbol(spec.scheme.symbol, K, t, spec.scheme.arity)
        raws[t] = step_norms(coefficient_array(gamma, grid), B, tick, spec.scheme.arity)
        norms[t] = raws[t] ** (1.0 / np.arange(1, B + 1))[:, None]
    bracket = None
    if 1 in diffs:
        bracket = regularity_bracket(spec.scheme, K, grid, B, options.length, norms=raws[1], tick=tick)
    result = NumericResult(spec, K, options.steps, grid, norms, bracket)
    if options.plot:
        result.plot = draw(options.plot, lambda: plot_numeric(options.plot, spec, K, options.steps, norms, grid))
    return result
