"""``prover regularity``: a certified bracket of the Hölder regularity (JSR.md §4).

At a value (a scheme without free parameter, e.g. fixed with ``--set``): a polytope
bound ``ρ_l ≤ λ`` gives the lower end ``min(l − log₂ λ, l + 1)`` and, for an
interpolatory scheme (the stability hypothesis), a product bound ``ρ(P) ≥ μ^k``
the upper end ``l − log₂ μ``; narrowed until the width is at most ``tolerance``.
Over ``--param-range``: a band — on each of ``points`` pieces a lower end valid for
every parameter in the piece and a bracket at its midpoint — plotted next to the
float estimate of ``prover bracket`` (labelled "numerical, not a proof").
One certificate (``prover-regularity-certificate``, .json + .md), checked.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from prover.algebra.derive import consistency, one_plus_z_multiplicity, sigma_text
from prover.certificates.common import dumps
from prover.certificates.files import file_stem, write_certificate_files
from prover.certificates.regularity import regularity_certificate
from prover.check import check_certificate
from prover.check.limits import MAX_GRID_POINTS, MAX_POLYTOPE_WORK
from prover.check.polytope import polytope_work
from prover.errors import InputError, Undecided
from prover.input.spec import SchemeSpec, load_scheme
from prover.methods.explore.numeric import regularity_bracket, steps_for_arity
from prover.methods.jsr.holder import band, bracket_at, default_smoothness, interpolatory
from prover.methods.jsr.holder_function import FunctionPiece, exact_band
from prover.methods.jsr.matrices import family
from prover.render.figures import plot_regularity
from prover.render.regularity import regularity_documents
from prover.workflows.regularity_curves import breakpoint_values, function_curves
from prover.workflows.common import at_most, check_plot_path, deadline, draw, time_limit_text

__all__ = ["RegularityOptions", "RegularityResult", "BandPiece", "run_regularity"]


@dataclass(frozen=True)
class RegularityOptions:
    scheme: str
    sets: tuple[str, ...] = ()
    smoothness: int | None = None          # l of ΔD^l S (None: the largest with (1+z)^(l+1) | α identically)
    tolerance: Fraction = Fraction(1, 1000)
    param_range: tuple[Fraction, Fraction] | None = None
    points: int = 9                        # pieces of the band
    out: str = "certificates"
    plot: str | None = None
    time_limit: float | None = None        # seconds for the search (None: no limit)
    exact: bool = False                    # with param_range: exact function pieces (curve polytopes) where they close


@dataclass(frozen=True)
class BandPiece:
    """One certified piece of a band: on ``[a, b]`` the regularity is at least ``lower`` (from a
    polytope of ``ΔD^l S``, ``l = smoothness``: so ``C^l`` holds on the whole closed piece and the
    bound cannot exceed ``l + 1``), and at most ``upper`` at the midpoint (None: no upper end)."""

    a: Fraction
    b: Fraction
    smoothness: int
    lower: Fraction
    upper: Fraction | None
    function: dict | None = None    # an exact piece: {"product", "top_word"} (the certificate's, checked)


@dataclass
class RegularityResult:
    spec: SchemeSpec
    smoothness: int                 # l of ΔD^l S (over a range: the smallest l of the pieces)
    lower: Fraction                 # the smallest lower end (over the pieces)
    upper: Fraction | None          # the largest upper end, None without the stability hypothesis
    cert: dict
    path: str
    band: list | None = None        # [BandPiece] per certified piece, None at a value
    plot: str | None = None
    stopped: str | None = None      # why the run ended early, and what it claims
    why_not_exact: str | None = None  # at a value without an exact answer: what the exact search found (not a claim)
    notes: list | None = None       # --exact: what the exact search did not close, and why (search, not a claim)


def _smoothness(spec: SchemeSpec, asked: int | None, value=None) -> int:
    m = spec.scheme.arity
    if consistency(spec.scheme).status != "identically":
        raise InputError(f"{spec.scheme.name}: alpha(1) = {m} does not hold identically; fix the parameter with --set")
    top = one_plus_z_multiplicity(spec.scheme) - 1
    if asked is None:
        return default_smoothness(spec.scheme, max(top, 0), value)
    if asked > top:
        raise InputError(f"--smoothness {asked}: ΔD^{asked}S needs {sigma_text(m)}^{asked + 1} to divide the symbol "
                         f"identically; the largest available is {top}")
    return asked


def check_polytope_work(s, l: int) -> None:
    """Refuse up front when even the smallest polytope (N vertices spanning R^N, one basis per
    pair) and a product of length 1 cost the checker more than MAX_POLYTOPE_WORK."""
    fam = family(s.symbol, l, s.arity)
    N, d = fam.size, fam.degree
    least = polytope_work(N, N, [1] * (s.arity * N), d) + N ** 3 * (d + 1)
    if least > MAX_POLYTOPE_WORK:
        raise InputError(f"ΔD^{l}S of {s.name} has {s.arity} matrices of order {N}: the checker's work for a polytope "
                         f"of at least {N} vertices is {least:.3g}, above MAX_POLYTOPE_WORK = {MAX_POLYTOPE_WORK:.3g} "
                         "(prover/check/limits.py); try a larger --smoothness")


def pieces_work(s, pieces) -> int:
    """The checker's MAX_POLYTOPE_WORK count of the certificate's polytopes and products (each piece
    with the matrices of its own ``ΔD^l S``; products bounded by the largest matrices)."""
    work = 0
    for p in pieces:
        if isinstance(p, FunctionPiece):  # counted by the checker's curve-polytope limit
            continue
        fam = family(s.symbol, p.smoothness, s.arity)
        N, d = fam.size, fam.degree
        work += polytope_work(N, len(p.vertices), [len(r.bases) for r in p.bases.values()], d)
        if p.end is not None:
            work += len(p.end.word) * N ** 3 * (d + 1)
    return work


def run_regularity(options: RegularityOptions, *, tick=None) -> RegularityResult:
    """Search, certify, check and write; ``tick(k)``: progress, ``k`` pieces (or tries) done.
    With ``options.time_limit`` the search stops at the deadline and certifies the pieces
    found so far (the rest left out and said in ``stopped``)."""
    check_plot_path(options.plot)
    at_most("--points", options.points, MAX_GRID_POINTS, "MAX_GRID_POINTS")
    if not options.tolerance > 0:
        raise InputError(f"--tolerance must be positive, got {options.tolerance}")
    spec = load_scheme(options.scheme, list(options.sets))
    s = spec.scheme
    l = _smoothness(spec, options.smoothness, None)  # validates alpha(1) = m and --smoothness first
    check_polytope_work(s, l)
    if s.param is not None and options.smoothness is None:
        l = None  # over a range without --smoothness: chosen per piece
    stop = deadline(options.time_limit)

    def should_stop() -> bool:  # asked before every LP of the search: also the progress heartbeat
        if tick is not None:
            tick(0)
        return stop is not None and stop()

    breaks, notes = [], None
    if options.exact and options.param_range is None:
        raise InputError("--exact needs --param-range LO,HI (at a value the exact value is always tried)")
    if s.param is None:
        if options.param_range is not None:
            raise InputError("--param-range given but the scheme has no free parameter")
        piece = bracket_at(s, l, None, options.tolerance, should_stop=should_stop)
        if piece is None:
            why = (f"{time_limit_text(options.time_limit)} before an invariant polytope was found"
                   if should_stop() else "the joint spectral radius may be 1 or the search failed")
            raise Undecided(f"no invariant polytope found for ΔD^{l}S of {s.name}: {why}; nothing certified")
        pieces = [piece]
    else:
        if options.param_range is None:
            raise InputError(f"{s.name} has the free parameter {s.param}: fix it with --set {s.param}=VALUE "
                             "or give --param-range LO,HI for a band")
        lo, hi = options.param_range
        if options.exact:
            pieces, breaks, notes = exact_band(s, lo, hi, should_stop=should_stop, points=options.points,
                                               log=None if tick is None else (lambda line: tick(1)))
        else:
            pieces = band(s, l, lo, hi, options.points, should_stop=should_stop, tick=tick)
        if not pieces:
            why = (time_limit_text(options.time_limit) if should_stop() else
                   f"the joint spectral radius of ΔD^{'l' if l is None else l}S may reach 1 there, or the search failed")
            raise Undecided(f"no piece of [{lo}, {hi}] got a certified bound ({why})")
    stopped = None
    if should_stop():
        stopped = (f"{time_limit_text(options.time_limit)}; " +
                   (f"{len(pieces)} {'' if options.exact else f'of {options.points} '}pieces certified, the rest left out"
                    if s.param is not None
                    else "the bracket is as narrow as the search got"))
    work = pieces_work(s, pieces)
    if work > MAX_POLYTOPE_WORK:
        raise InputError(f"the polytopes found for {s.name} cost the checker {work:.3g}, above "
                         f"MAX_POLYTOPE_WORK = {MAX_POLYTOPE_WORK:.3g} (prover/check/limits.py); nothing written")
    interp = interpolatory(s)
    cert = regularity_certificate(spec, pieces, interp, options.param_range, breaks)
    l = cert["claim"]["smoothness"]
    check_certificate(cert)  # what is written and shown has been verified
    stem = file_stem(s.name, *[f"{k}={v.replace(' ', '')}" for k, v in spec.substitutions], "regularity",
                     f"C{l}", *([f"range={options.param_range[0]},{options.param_range[1]}"]
                                if options.param_range else []))
    docs = regularity_documents(cert, ("md", "tex"), stem)
    path = write_certificate_files(options.out, stem, {".json": dumps(cert), ".md": docs["md"], ".tex": docs["tex"]})
    lower = min(p.lower for p in pieces)
    uppers = [p.upper for p in pieces]
    upper = None if any(u is None for u in uppers) else max(uppers)
    bnd = None if s.param is None else [BandPiece(Fraction(str(c["lower_end"])), Fraction(str(c["upper_end"])),
                                                  c["smoothness"], p.lower, p.upper, c.get("function"))
                                        for p, c in zip(pieces, cert["claim"]["pieces"])]
    plot = None
    if options.plot:
        if bnd is None:
            raise InputError("--plot draws a band: give --param-range LO,HI")
        lo, hi = options.param_range
        grid = np.linspace(float(lo), float(hi), 201)
        top = max(p.smoothness for p in pieces)  # the float estimate with the largest l used (capped at top + 1)
        est = regularity_bracket(s, top, grid, max_steps=steps_for_arity(16, s.arity))
        curves, marks = function_curves(cert), breakpoint_values(cert)  # from the checked certificate
        plot = draw(options.plot, lambda: plot_regularity(options.plot, spec, top, bnd, grid, est.holder, curves, marks))
    why = pieces[0].why_not_exact if s.param is None and not pieces[0].exact and pieces[0].algebraic is None else None
    return RegularityResult(spec, l, lower, upper, cert, path, bnd, plot, stopped, why, notes)
