"""The two-sided Cˡ answer: what the registered methods prove, what the conditions refute.

For smoothness ``l`` and difference order ``t >= 1`` (DGL Theorem 4.1,
Theorem 3.4, Corollary 3.4): if ``alpha(1) = 2``, ``(1+z)^{l+t}`` divides the
symbol and the L-step operator of ``Δᵗ Dˡ S`` has infinity norm < 1, then
``Dˡ S`` converges, hence ``S`` is ``Cˡ`` — for ``t >= 2`` provided also
``ρ(C_0), ρ(C_1) < 1`` for the control-point matrices of ``ΔDˡS``
(Theorem 3.2).  This module runs the entries of :mod:`prover.methods.registry`
— the necessary conditions first (they record what the methods need), then
the proof methods — and assembles proved, refuted and undecided parts of the
range.  Every piece is decided exactly by the entry that produced it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from flint import fmpq

from prover.algebra.derive import (Condition, consistency, one_plus_z_multiplicity, sigma_text,
                                   smoothness_conditions)
from prover.algebra.scheme import Scheme
from prover.errors import InputError
from prover.exact.algebraic import RealAlgebraic
from prover.exact.lineset import LineSet, Piece
from prover.exact.region import Interval, contains, union
from prover.methods import registry
from prover.methods.dgl.contract import COVER_ABOVE, Contribution
from prover.methods.dgl.isolated import IsolatedValue, irrational_values
from prover.methods.dgl.necessary import SpectralPoint
from prover.methods.dgl.problem import Facts, Problem
from prover.methods.dgl.spectral import Spectral


@dataclass
class Refuted:
    """A piece of the line where a necessary condition for ``Cˡ`` fails
    (``condition``: the name of a necessary condition of the registry)."""

    piece: Piece
    condition: str


@dataclass
class SmoothnessAnalysis:
    scheme: Scheme
    smoothness: int
    steps_used: list[int]
    max_steps: bool
    diff: int | None
    param_range: tuple[fmpq, fmpq] | None
    consistency: Condition
    conditions: Condition  # alpha(1) = 2 and (1+z)^{l+1} | alpha
    applicable: list[int]
    contributions: list[Contribution]
    spectral: Spectral | None
    isolated: list[IsolatedValue]
    unsupported: list[RealAlgebraic]
    region: list[Interval]
    points: list[RealAlgebraic] = field(default_factory=list)
    spectral_points: list[SpectralPoint] = field(default_factory=list)
    refuted: list[Refuted] = field(default_factory=list)
    undecided: list[Piece] = field(default_factory=list)
    problem: Problem | None = None
    facts: Facts | None = None
    evidence: list = field(default_factory=list)  # in registry order; each has .kind and .json(problem, facts)
    stopped: bool = False  # should_stop ended the run: steps_used/applicable/diff are what was completed

    def reason_if_empty(self) -> str | None:
        """Why nothing was proved, or None if something was."""
        if self.region or self.points:
            return None
        p, m = self.scheme.param, self.scheme.arity
        sigma = sigma_text(m)
        if self.conditions.status != "identically":
            return (f"the conditions for C^{self.smoothness} (alpha(1) = {m} and {sigma}^{self.smoothness + 1} | alpha, "
                    f"DGL (2.21), (4.22)) "
                    f"{self.conditions.describe(p).replace('holds', 'hold', 1)}")
        if not self.applicable:
            return f"no difference order t = {self.diff} is available ({sigma}^{self.smoothness + (self.diff or 1)} does not divide the symbol)"
        return "no L-step operator tried has infinity norm < 1 anywhere (DGL Theorem 3.4)"


def operator_residues(scheme: Scheme, smoothness: int, steps: int, max_steps: bool = False,
                      diff: int | None = None) -> int:
    """How many L-step residues :func:`analyse_smoothness` works through (for a progress bar)."""
    if consistency(scheme).status != "identically":
        return 0
    ts = [t for t in range(1, one_plus_z_multiplicity(scheme) - smoothness + 1) if diff in (None, t)]
    return len(ts) * sum(scheme.arity**L for L in (range(1, steps + 1) if max_steps else [steps]))


def establish(problem: Problem) -> Facts:
    """Consistency, sum rules and the difference orders available (DGL88 (2.21), (4.22))."""
    scheme, l = problem.scheme, problem.smoothness
    cons = consistency(scheme)
    conds = smoothness_conditions(scheme, l + 1)
    t_ident = max(one_plus_z_multiplicity(scheme) - l, 0) if cons.status == "identically" else 0
    applicable = [t for t in range(1, t_ident + 1) if problem.diff is None or t == problem.diff]
    return Facts(cons, conds, t_ident, applicable)


def analyse_smoothness(scheme: Scheme, smoothness: int, steps: int, *, max_steps: bool = False,
                       diff: int | None = None,
                       param_range: tuple[fmpq, fmpq] | None = None,
                       cover_above: int | None = COVER_ABOVE,
                       executor=None, tick=None, should_stop=None, max_length: int | None = None,
                       gap=None, log=None) -> SmoothnessAnalysis:
    """Exact two-sided Cˡ answer for ``scheme`` (see module docstring).

    ``cover_above``: operators with more distinct rows get the rational cover
    of :mod:`prover.methods.dgl.covering` for the rows far from 1 (None: decompose every row);
    ``executor``: a :class:`concurrent.futures.Executor` for that work
    (:func:`prover.methods.dgl.contract.contractivity_region`); ``tick(k)``: progress, ``k`` of
    the :func:`operator_residues` residues done; ``should_stop()``: asked between (t, L)
    contributions (after the first); when it says yes the analysis claims only what was
    completed (:func:`prover.methods.dgl.contract.completed`) and has ``stopped = True``;
    ``max_length``: refute also by products of length <= it (:mod:`prover.methods.jsr.products`);
    ``gap``: prove also by invariant polytopes until the undecided pieces are shorter
    (:mod:`prover.methods.jsr.decide`); ``log``: one line per polytope tried."""
    if smoothness < 0:
        raise InputError("--smoothness must be >= 0")
    if steps < 1:
        raise InputError("--steps must be >= 1")
    if diff is not None and diff < 1:
        raise InputError("--diff must be >= 1")
    if param_range is not None and not param_range[0] < param_range[1]:
        raise InputError("--param-range LO,HI needs LO < HI")
    problem = Problem(scheme, smoothness, list(range(1, steps + 1)) if max_steps else [steps], max_steps, diff,
                      param_range, cover_above, executor, tick, should_stop, max_length, gap, log)
    facts = establish(problem)
    failing: dict[str, LineSet] = {}
    found: dict[str, list] = {}
    for e in registry.entries("condition"):
        failing[e.name], found[e.name] = e.search(problem, facts)
        facts.failing = facts.failing.union(failing[e.name])
    for e in registry.entries("method"):
        found[e.name] = e.search(problem, facts)
        for item in found[e.name]:
            facts.proved = facts.proved.union(LineSet.from_region(item.region)).union(LineSet.finite(item.points))
    evidence = [item for e in registry.REGISTRY for item in found[e.name]]

    methods = [item for e in registry.entries("method") for item in found[e.name]]
    region = union([item.region for item in methods if item.region])
    points: list[RealAlgebraic] = []
    for item in methods:
        for v in item.points:
            if not contains(region, v) and not any(p == v for p in points):
                points.append(v)
    points.sort()
    refuted, undecided = _two_sided(problem, failing, region, points)
    contributions = [c for c in found["contractivity"]]
    return SmoothnessAnalysis(scheme, smoothness, problem.steps_used, max_steps, problem.diff, param_range,
                              facts.consistency, facts.conditions, facts.applicable, contributions, facts.spectral,
                              found["isolated"], irrational_values(problem, facts), region, points,
                              facts.spectral_points, refuted, undecided, problem, facts, evidence, facts.stopped)


def _two_sided(problem: Problem, failing: dict[str, LineSet], region, points):
    """Refuted pieces (each charged to the first failing condition, in registry
    order) and the undecided rest of the range."""
    refuted = []
    taken = LineSet.empty()
    for e in registry.entries("condition"):
        own = failing[e.name].minus(taken)
        taken = taken.union(own)
        refuted += [Refuted(p, e.name) for p in own.pieces()]
    refuted.sort(key=lambda r: _PieceKey(r.piece))
    proved = LineSet.from_region(region).union(LineSet.finite(points))
    undecided = problem.universe().minus(proved).minus(taken).pieces()
    return refuted, undecided


class _PieceKey:
    def __init__(self, p: Piece):
        self.p = p

    def __lt__(self, other: "_PieceKey") -> bool:
        a, b = self.p, other.p
        if a.lower is None or b.lower is None:
            return a.lower is None and b.lower is not None
        c = a.lower.compare(b.lower)
        return c < 0 or (c == 0 and a.lower_closed and not b.lower_closed)
