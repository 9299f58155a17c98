"""Where the L-step operator is contractive: ``max_r Σ|p| < 1`` exactly.

DGL Theorem 3.4: a scheme whose difference scheme has an L-step operator of
infinity norm < 1 converges.  The norm is ``max_r N_r`` over the rows of the
L-step operator (:func:`prover.algebra.derive.step_rows`), ``N_r = Σ_j |p_j|``.

For one row the parameter line is cut at the real roots of its entries (a
*cell decomposition*); on each cell the signs of the entries are constant, so
``N_r`` is the polynomial ``Σ s_j p_j`` there, and the cell is cut again at
the roots of ``N_r - 1``.  On every resulting piece ``N_r - 1`` has one sign,
decided at a rational sample point.  The region is the intersection over the
rows (docs/design.md: cost linear in the number of distinct rows).

Large operators decompose only the rows a float guide finds near 1; the region
``X`` they leave is then covered by dyadic intervals on which every other row
is proved below 1 (:mod:`prover.methods.dgl.covering`), so the region is ``X`` exactly.

What is proved: every piece's sign claims and every cover bound are exact; the
certificate records them and :mod:`prover.check` re-verifies them (Sturm
sequences, exact rational bounds).  The float guide only decides which rows
get which kind of evidence.
"""

from __future__ import annotations

from collections.abc import Callable
from concurrent.futures import Executor
from dataclasses import dataclass, field

import numpy as np

from flint import fmpq, fmpq_poly

from prover.exact.algebraic import RealAlgebraic, rational_between, real_roots
from prover.methods.dgl.covering import FloatNorms, cover_of, covering_depth, covering_depths, plain_row
from prover.algebra.derive import Row, derived_symbol, step_rows
from prover.exact.region import Interval, intersect
from prover.exact.serial import algebraic_json, poly_json, q_str, region_json
from prover.algebra.scheme import Laurent
from prover.methods.dgl.problem import Facts, Problem


@dataclass
class Cell:
    """An open piece of a row's decomposition with its exact sign data."""

    sample: fmpq
    signs: tuple[int, ...]
    norm: str  # "<1", ">1" or "=1" (N - 1 identically zero on the piece)


@dataclass
class RowAnalysis:
    """The complete decomposition of the (restricted) line for one row."""

    row: Row
    breakpoints: list[RealAlgebraic]
    cells: list[Cell]  # len(breakpoints) + 1
    at_breakpoints: list[str]  # "<1", "=1", ">1"

    def region(self, lower: RealAlgebraic | None, upper: RealAlgebraic | None) -> list[Interval]:
        """Open set where ``N < 1`` inside ``(lower, upper)``."""
        pieces = []
        start = None  # left end of the current run of "<1"
        ends = [lower] + self.breakpoints + [upper]
        for k, cell in enumerate(self.cells):
            if cell.norm == "<1":
                if start is None:
                    start = (ends[k],)
                closes = k == len(self.cells) - 1 or self.at_breakpoints[k] != "<1"
                if closes:
                    pieces.append(Interval(start[0], ends[k + 1]))
                    start = None
            else:
                start = None
        return pieces

    def binding(self) -> list[RealAlgebraic]:
        """Breakpoints where the row's norm equals 1."""
        return [b for b, side in zip(self.breakpoints, self.at_breakpoints) if side == "=1"]


def _between(points: list[RealAlgebraic], lower, upper) -> list[RealAlgebraic]:
    return [p for p in points if (lower is None or lower < p) and (upper is None or p < upper)]


def _sign(x) -> int:
    return (x > 0) - (x < 0)


def analyse_row(row: Row, lower: RealAlgebraic | None = None, upper: RealAlgebraic | None = None) -> RowAnalysis:
    """Exact decomposition of ``(lower, upper)`` for one row (see module doc)."""
    entries = row.entries
    cuts: list[RealAlgebraic] = []
    for p in entries:
        if p.degree() > 0:
            cuts.extend(real_roots(p))
    cuts = _dedupe(sorted(_between(cuts, lower, upper)))
    ends = [lower] + cuts + [upper]
    breakpoints: list[RealAlgebraic] = []
    cells: list[Cell] = []
    at_breakpoints: list[str] = []
    for k in range(len(ends) - 1):
        a, b = ends[k], ends[k + 1]
        s = rational_between(a, b)
        signs = tuple(_sign(p(s)) for p in entries)
        q = sum((sg * p for sg, p in zip(signs, entries)), fmpq_poly([])) - 1
        inner = _between(real_roots(q), a, b) if not q.is_zero() and q.degree() > 0 else []
        sub_ends = [a] + inner + [b]
        for i in range(len(sub_ends) - 1):
            if q.is_zero():
                cells.append(Cell(s, signs, "=1"))
            else:
                ss = rational_between(sub_ends[i], sub_ends[i + 1])
                cells.append(Cell(ss, signs, "<1" if q(ss) < 0 else ">1"))
            if i + 1 < len(sub_ends) - 1:
                breakpoints.append(sub_ends[i + 1])
                at_breakpoints.append("=1")
        if k + 1 < len(ends) - 1:
            # A cut point b: N(b) = q(b) + 1 by continuity.
            breakpoints.append(b)
            at_breakpoints.append("=1" if b.sign_of(q) == 0 else None)
    # Sides at cut points that are not "=1" follow from the neighbours.
    for k, side in enumerate(at_breakpoints):
        if side is None:
            left, right = cells[k].norm, cells[k + 1].norm
            assert left == right and left != "=1", "continuity violated"  # IVT
            at_breakpoints[k] = left
    return RowAnalysis(row, breakpoints, cells, at_breakpoints)


def _dedupe(points: list[RealAlgebraic]) -> list[RealAlgebraic]:
    out: list[RealAlgebraic] = []
    for p in points:
        if not out or out[-1] != p:
            out.append(p)
    return out


@dataclass
class CoveredRow:
    """A row proved < 1 on the cover at this depth (:mod:`prover.methods.dgl.covering`)."""

    row: Row
    depth: int


@dataclass
class Contractivity:
    """``R = {param : ||L-step operator||_inf < 1}`` within a range, with evidence.

    ``rows`` are decomposed exactly; ``covered`` rows are proved < 1 on every
    interval of ``cover``, which contains the closure of ``region``, so they do
    not change it (module :mod:`prover.methods.dgl.covering`)."""

    steps: int
    rows: list[RowAnalysis]
    region: list[Interval]
    cover: list[tuple[fmpq, fmpq]] = field(default_factory=list)
    covered: list[CoveredRow] = field(default_factory=list)


COVER_ABOVE = 16
"""Operators with more distinct rows than this get the cover (fewer: every row
is decomposed, and the rendered certificate shows every decomposition)."""

GUIDE_MARGIN = 0.05
"""Float guide: rows whose norm comes within this of 1 where the operator looks
contractive are decomposed exactly rather than covered."""

GUIDE_POINTS = 129
GUIDE_TOP = 64  # rows followed when the float guide bisects for the ends of the region


def contractivity_region(symbol: Laurent, steps: int,
                         lower: RealAlgebraic | None = None,
                         upper: RealAlgebraic | None = None, *,
                         within: list[Interval] | None = None,
                         cover_above: int | None = COVER_ABOVE,
                         executor: Executor | None = None,
                         tick: Callable[[int], None] | None = None,
                         arity: int = 2) -> Contractivity:
    """Exact region where the L-step operator of the scheme with this symbol
    has infinity norm < 1, inside ``(lower, upper)`` and, if given, inside the
    open set ``within`` (DGL Theorem 3.4).

    With more than ``cover_above`` distinct rows (None: never) only the rows
    that come near 1 are decomposed; the others are covered, see
    :mod:`prover.methods.dgl.covering`.  The region is the same either way.  An
    ``executor`` (e.g. ``ProcessPoolExecutor`` or a ``dask.distributed``
    client's ``get_executor()``) bounds the covered rows in parallel;
    ``tick(k)`` (optional) is called as the rows of ``k`` residues are done.  ``arity``:
    the scheme's m (rows by residue mod ``m^L``)."""
    rows = step_rows(symbol, steps, arity)
    universe = [Interval(lower, upper)] if within is None else intersect([Interval(lower, upper)], within)
    tick = tick or (lambda k: None)
    if cover_above is None or len(rows) <= cover_above:
        analysed = []
        for r in rows:
            analysed.append(analyse_row(r, lower, upper))
            tick(len(r.residues))
        region = universe
        for ra in analysed:
            region = intersect(region, ra.region(lower, upper))
            if not region:
                break
        return Contractivity(steps, analysed, region)
    return _with_cover(rows, steps, lower, upper, universe, executor, tick)


def _with_cover(rows: list[Row], steps: int, lower, upper, universe: list[Interval], executor,
                tick) -> Contractivity:
    analysed: dict[int, RowAnalysis] = {}
    region = universe

    def decompose(i: int) -> None:
        nonlocal region
        analysed[i] = analyse_row(rows[i], lower, upper)
        region = intersect(region, analysed[i].region(lower, upper))

    for i in _guess_critical(rows, lower, upper, universe):
        decompose(i)
        tick(len(rows[i].residues))
    cover = cover_of(region)
    if cover is None:  # unbounded: decompose a row whose region is bounded first
        seed = _bounded_row(rows, analysed)
        if seed is None:
            for i in range(len(rows)):
                if i not in analysed:
                    decompose(i)
                    tick(len(rows[i].residues))
            return Contractivity(steps, [analysed[i] for i in sorted(analysed)], region)
        decompose(seed)
        tick(len(rows[seed].residues))
        cover = cover_of(region)
    covered = []
    todo = [i for i in range(len(rows)) if i not in analysed]
    for i, depth in zip(todo, _covering_depths([rows[i] for i in todo], cover, executor, tick)):
        if depth is None:
            decompose(i)  # the region only shrinks: the cover still contains it
        else:
            covered.append(CoveredRow(rows[i], depth))
    return Contractivity(steps, [analysed[i] for i in sorted(analysed)], region, cover if covered else [], covered)


CHUNK_ROWS = 256
"""Rows per task sent to an executor."""


def _covering_depths(rows: list[Row], cover, executor, tick) -> list[int | None]:
    """Depths in the order of ``rows``; ``tick`` as each row (or chunk) is done."""
    out = []
    if executor is None:
        for r in rows:
            out.append(covering_depth(list(r.entries), cover))
            tick(len(r.residues))
        return out
    parts = [rows[k:k + CHUNK_ROWS] for k in range(0, len(rows), CHUNK_ROWS)]
    chunks = [[plain_row(r.entries) for r in part] for part in parts]
    for part, depths in zip(parts, executor.map(covering_depths, chunks, [cover] * len(chunks))):
        out += depths
        tick(sum(len(r.residues) for r in part))
    return out


def _bounded_row(rows: list[Row], analysed) -> int | None:
    """A row with a nonconstant entry (its region is bounded), not yet decomposed."""
    for i, row in enumerate(rows):
        if i not in analysed and any(p.degree() > 0 for p in row.entries):
            return i
    return None


def _guess_critical(rows: list[Row], lower, upper, universe: list[Interval]) -> list[int]:
    """Rows to decompose exactly, guessed in floats (heuristic; see module
    :mod:`prover.methods.dgl.covering`): those within GUIDE_MARGIN of 1 where the operator
    looks contractive (on a grid and at the ends of that set, found by float
    bisection), and a few with norm >= 1 on the rest of the window."""
    seed = _bounded_row(rows, {})
    if seed is None:
        return list(range(len(rows)))
    window = intersect(universe, analyse_row(rows[seed], lower, upper).region(lower, upper))
    if not window:
        return [seed]
    norms_at = FloatNorms([r.entries for r in rows])
    grid = np.linspace(float(window[0].lower), float(window[-1].upper), GUIDE_POINTS)
    norms = norms_at(grid)
    inside = norms.max(axis=0) < 1
    ends = []
    for k in np.nonzero(inside[:-1] != inside[1:])[0]:
        a, b = (grid[k], grid[k + 1]) if inside[k] else (grid[k + 1], grid[k])
        top = np.argsort(-norms[:, k:k + 2].max(axis=1))[:GUIDE_TOP]  # the rows that can be largest there
        near_end = FloatNorms([rows[i].entries for i in top])
        for _ in range(40):  # a stays inside, b outside
            mid = (a + b) / 2
            if near_end(np.array([mid])).max() < 1:
                a = mid
            else:
                b = mid
        ends.append(a)
    chosen = set()
    if inside.any():
        score = norms[:, inside].max(axis=1)
        if ends:
            score = np.maximum(score, norms_at(np.array(ends)).max(axis=1))
        chosen |= {int(i) for i in np.nonzero(score >= 1 - GUIDE_MARGIN)[0]}
    outside = ~inside
    while outside.any():  # greedy: rows with norm >= 1 at the most remaining points
        i = int(np.argmax((norms[:, outside] >= 1).sum(axis=1)))
        chosen.add(i)
        outside &= norms[i] < 1
    return sorted(chosen)


# -- the proof method of the registry ----------------------------------------

@dataclass
class Contribution:
    """The region proved by one difference order ``t`` and step count ``L``
    (evidence kind ``contractivity``)."""

    t: int
    steps: int
    contractivity: Contractivity
    region: list[Interval]
    kind = "contractivity"

    @property
    def points(self) -> list[RealAlgebraic]:
        return []

    def json(self, problem: Problem, facts: Facts) -> dict:
        c = self.contractivity
        spectral_points = facts.spectral.breakpoints if facts.spectral is not None and self.t >= 2 else []
        range_points = [x for x in (problem.lower, problem.upper) if x is not None]
        return {
            "kind": self.kind, "t": self.t, "steps": self.steps,
            "region": region_json(self.region),
            "binding": [{"lower": _binding(iv.lower, c.rows, spectral_points, range_points),
                         "upper": _binding(iv.upper, c.rows, spectral_points, range_points)}
                        for iv in self.region],
            "rows": [_row_json(ra) for ra in c.rows],
            "cover": [[q_str(a), q_str(b)] for a, b in c.cover],
            "covered": [{"residues": list(cr.row.residues), "depth": cr.depth} for cr in c.covered],
        }


def _row_json(ra: RowAnalysis) -> dict:
    return {
        "residues": list(ra.row.residues),
        "entries": [poly_json(p) for p in ra.row.entries],
        "breakpoints": [algebraic_json(b) for b in ra.breakpoints],
        "cells": [{"sample": q_str(c.sample), "signs": list(c.signs), "norm": c.norm} for c in ra.cells],
        "at_breakpoints": list(ra.at_breakpoints),
    }


def _binding(x: RealAlgebraic | None, rows: list[RowAnalysis], spectral_points, range_points) -> dict | None:
    """Why an end of the region is where it is: binding rows (norm 1 there), a
    breakpoint of ``P(l)``, or an end of the range."""
    if x is None:
        return None
    bound = [i for i, ra in enumerate(rows) if any(b == x for b in ra.binding())]
    return {"rows": bound,
            "spectral": any(p == x for p in spectral_points),
            "range": any(p == x for p in range_points)}


class _Stopped(Exception):
    """The deadline passed inside an L-step operator (not the first): drop it."""


def contractivity_evidence(problem: Problem, facts: Facts) -> list[Contribution]:
    """DGL88 Theorem 3.4 / Corollary 3.4 for every applicable t and every L tried:
    the exact region where the L-step operator of ``Δᵗ Dˡ S`` has norm < 1
    (inside ``P(l)`` for ``t >= 2``).

    L runs outermost, so a stop (``problem.should_stop``, asked between operators and,
    after the first operator, after every row) leaves whole step counts done (an operator
    stopped half-way is dropped); the problem and facts are then narrowed to what was
    completed (:func:`completed`)."""
    out: list[Contribution] = []
    stopped = False

    def tick(k: int) -> None:
        if problem.tick is not None:
            problem.tick(k)
        if out and problem.stopped():
            raise _Stopped

    for L in problem.steps_used:
        for t in facts.applicable:
            if out and problem.stopped():
                stopped = True
                break
            gamma = derived_symbol(problem.scheme.symbol, problem.smoothness, t, problem.scheme.arity)
            within = facts.spectral.region if t >= 2 else None
            try:
                c = contractivity_region(gamma, L, problem.lower, problem.upper, within=within,
                                         cover_above=problem.cover_above, executor=problem.executor,
                                         tick=tick, arity=problem.scheme.arity)
            except _Stopped:  # the deadline inside this operator: it is dropped
                stopped = True
                break
            out.append(Contribution(t, L, c, c.region))
        if stopped:
            break
    out.sort(key=lambda c: (c.t, c.steps))
    if stopped:
        problem.steps_used, facts.applicable, problem.diff, out = completed(
            problem.steps_used, facts.applicable, problem.diff, out)
        facts.stopped = True
    return out


def completed(steps_used, applicable, diff, contributions):
    """What a stopped run claims: the step counts done for every t (a prefix 1..L' of
    ``--max-steps``), else only the first t at the first L (then ``diff = t``).
    Returns ``(steps_used, applicable, diff, contributions)``."""
    done = {(c.t, c.steps) for c in contributions}
    full = [L for L in steps_used if all((t, L) in done for t in applicable)]
    if full:
        return full, applicable, diff, [c for c in contributions if c.steps in full]
    t, L = applicable[0], steps_used[0]
    return [L], [t], t, [c for c in contributions if (c.t, c.steps) == (t, L)]
