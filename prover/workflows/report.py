"""``prover report``: a short, paper-ready report on one scheme (Markdown + LaTeX + plots),
every result of it taken from a certificate in the output directory that the
independent checker accepts.

For ``k = 0..K`` (``--max-smoothness``) :func:`prover.workflows.decide.run_decide`
writes the two-sided ``C^k`` answer: first with the L-step norms alone (cheap); only
when that leaves an undecided piece, again with products of length
``≤ --max-length`` and invariant polytopes, until the undecided pieces are shorter than
``--gap`` or the time is up.  The properties certificate
(:mod:`prover.certificates.properties`: support, generation and reproduction degrees,
limit and tangent stencils) is written beside them, and the certified Hölder band of
``prover regularity`` (:func:`prover.workflows.regularity.run_regularity`, over
:data:`REGULARITY_PIECES` pieces of the range; when it certifies nothing the report
says so and shows the numerical bracket only).
Then every certificate is checked with :func:`prover.workflows.check.check_files`;
one that is not accepted stops the report (:class:`~prover.errors.CheckFailure`,
exit 1) before anything is written.

Numerical pictures, labelled as such and never part of a claim: the Hölder bracket of
``prover bracket`` over the parameter, and the basic limit function with its first
derivative at a few parameter values proved ``C^0`` resp. ``C^1``
(:mod:`prover.methods.explore.basic`).

Everything is built in a temporary directory and moved into ``--out`` at the end, so a
failed or refused run writes nothing there.  ``--time-limit`` is a budget for the whole
run, shared out between the ``C^k`` decisions (each is stopped between polytopes; what
is proved by then stays proved and the rest is undecided) and the Hölder band (the
pieces certified by then).
"""

from __future__ import annotations

import os
import shutil
import tempfile
import time
from dataclasses import dataclass, field
from fractions import Fraction

from flint import fmpq

from prover.certificates.common import dumps
from prover.certificates.files import write_certificate_files
from prover.certificates.properties import properties_certificate, properties_stem, scheme_stencils
from prover.check import read_certificate
from prover.check.limits import MAX_PRODUCT_LENGTH, MAX_SMOOTHNESS
from prover.errors import CheckFailure, InputError, Undecided
from prover.input.spec import SchemeSpec
from prover.methods.explore.basic import basic_limit_function, default_levels
from prover.methods.explore.numeric import steps_for_arity
from prover.render import render_documents
from prover.render.identity import scheme_identity
from prover.render.numbers import algebraic
from prover.render.properties import render_properties
from prover.render.scheme_report import LimitCurve, ReportData, render_scheme_report
from prover.render.text import not_c0_text
from prover.render.report_figures import limit_figure, regularity_figure, smoothness_figure
from prover.workflows.bracket import BracketOptions, run_bracket
from prover.workflows.check import ACCEPTED, check_files
from prover.workflows.common import at_most, time_limit_text
from prover.workflows.decide import DEFAULT_GAP, DecideOptions, DecideResult, run_decide
from prover.workflows.certify import CertifyOptions, load

from prover.workflows.reconcile import band_proofs
from prover.render.regularity import missing_pieces
from prover.workflows.regularity import BandPiece, RegularityOptions, run_regularity

__all__ = ["ReportOptions", "ReportResult", "run_report", "DEFAULT_MAX_LENGTH", "DEFAULT_MAX_SMOOTHNESS",
           "BRACKET_POINTS"]

DEFAULT_MAX_SMOOTHNESS = 2
DEFAULT_MAX_LENGTH = 2
"""Products of length 2 (the spectral condition is length 1): each longer word costs the checker minutes
for a six-point scheme (length 3: about 3 minutes for C^2 of examples/weissman-six-point.toml)."""
BRACKET_POINTS = 41        # parameter grid of the numerical Hölder bracket
BRACKET_STEPS = 14         # L of its norm upper bound (binary; arity m: the largest L with m^L ≤ 2^14)
BRACKET_LENGTH = 8         # longest product of its ρ lower bound
MAX_LIMIT_VALUES = 4       # parameter values drawn in the limit-function figure
REGULARITY_PIECES = 9      # pieces of the certified Hölder band (prover regularity --points)
_NO_GAP = Fraction(10) ** 9  # the first, norm-only decision never searches polytopes


@dataclass(frozen=True)
class ReportOptions:
    """One ``prover report`` run (``out``: the directory of the report and its certificates)."""

    scheme: str
    sets: tuple[str, ...] = ()
    param_range: tuple[Fraction, Fraction] | None = None
    max_smoothness: int = DEFAULT_MAX_SMOOTHNESS
    gap: Fraction = DEFAULT_GAP
    max_length: int = DEFAULT_MAX_LENGTH
    steps: int = 4
    time_limit: float | None = None
    out: str = "report"


@dataclass
class ReportResult:
    spec: SchemeSpec
    report: str                           # the .md file (the .tex beside it)
    certificates: list[str]               # every certificate .json in ``out``, in the report's order
    plots: list[str]
    decisions: list[DecideResult]         # one per k
    regularity: object | None = None      # the RegularityResult (certified band), None if nothing was certified
    notes: list[str] = field(default_factory=list)
    regularity_note: str | None = None    # why there is no certified band
    seconds: dict = field(default_factory=dict)
    band_proofs: list = field(default_factory=list)   # C^k proved by the band beyond the decisions (reconcile)
    missing: list = field(default_factory=list)       # [(a, b)] of the window without a certified Hölder piece


def check_options(options: ReportOptions) -> SchemeSpec:
    """The scheme, with every option checked before any work (one-line InputError)."""
    if options.max_smoothness < 0:
        raise InputError(f"--max-smoothness must be >= 0, got {options.max_smoothness}")
    at_most("--max-smoothness", options.max_smoothness, MAX_SMOOTHNESS, "MAX_SMOOTHNESS")
    if not options.gap > 0:
        raise InputError(f"--gap must be positive, got {options.gap}")
    if options.max_length < 1:
        raise InputError(f"--max-length must be >= 1, got {options.max_length}")
    at_most("--max-length", options.max_length, MAX_PRODUCT_LENGTH, "MAX_PRODUCT_LENGTH")
    if os.path.exists(options.out) and not os.path.isdir(options.out):
        raise InputError(f"--out {options.out!r} exists and is not a directory")
    spec = load(CertifyOptions(options.scheme, 0, options.steps, max_steps=True, sets=options.sets,
                               param_range=options.param_range))
    if spec.scheme.param is not None and options.param_range is None:
        raise InputError(f"{spec.scheme.name} has the free parameter {spec.scheme.param}: give the window of the "
                         f"report with --param-range=LO,HI (or fix it with --set {spec.scheme.param}=VALUE)")
    return spec


def _budget(end: float | None, parts: int) -> float | None:
    """An equal share of the time left for the next of ``parts`` runs (0 once it is up: a run
    then does only its first, cheapest step)."""
    if end is None:
        return None
    return max((end - time.monotonic()) / max(parts, 1), 0.0)


def _decide(options: ReportOptions, k: int, staging: str, end: float | None, log) -> DecideResult:
    """The ``C^k`` answer: the L-step norms alone, and only if they leave an undecided piece,
    products and polytopes too."""
    base = DecideOptions(options.scheme, k, sets=options.sets, param_range=options.param_range, gap=_NO_GAP,
                         max_length=1, steps=options.steps, out=os.path.join(staging, "norms"),
                         time_limit=_budget(end, 2 * (options.max_smoothness - k) + 2))
    first = _said(run_decide(base, log=log), base, options)
    if not first.analysis.undecided or (options.max_length == 1 and options.gap >= _NO_GAP):
        return first
    if end is not None and time.monotonic() >= end:  # the time is up: the norms' answer stands
        first.stopped = first.stopped or (f"{time_limit_text(options.time_limit)} before products and invariant "
                                          "polytopes were tried; the undecided pieces stay undecided")
        return first
    full = DecideOptions(options.scheme, k, sets=options.sets, param_range=options.param_range, gap=options.gap,
                         max_length=options.max_length, steps=options.steps, out=os.path.join(staging, "decide"),
                         time_limit=_budget(end, options.max_smoothness - k + 1))
    return _said(run_decide(full, log=log), full, options)


def _said(res, run_options, options: ReportOptions):
    """A run stopped by its share of the time says so with the report's own time limit."""
    if res.stopped and run_options.time_limit is not None and options.time_limit is not None:
        res.stopped = res.stopped.replace(time_limit_text(run_options.time_limit), time_limit_text(options.time_limit))
    return res


def _inside(pieces: list[dict], points: list[dict], value: Fraction) -> bool:
    """Whether ``value`` lies in a certificate's proved region or is one of its points (exact)."""
    q = value
    for iv in pieces:
        lo, hi = iv.get("lower"), iv.get("upper")
        above = lo is None or algebraic(lo).compare_rational(_fmpq(q)) < 0
        below = hi is None or algebraic(hi).compare_rational(_fmpq(q)) > 0
        if above and below:
            return True
    return any(algebraic(p).compare_rational(_fmpq(q)) == 0 for p in points)


def _fmpq(q: Fraction) -> fmpq:
    return fmpq(q.numerator, q.denominator)


def limit_values(spec: SchemeSpec, window: tuple[Fraction, Fraction] | None, properties: dict,
                 proved: dict) -> list[Fraction]:
    """Up to :data:`MAX_LIMIT_VALUES` parameter values for the limit-function figure, each proved
    ``C^0`` (by the ``C^0`` certificate): the rational values where a generation or reproduction
    degree or the support changes (from the properties certificate), then simple rationals spread
    over the window.  Empty without a parameter (one curve, if ``C^0`` is proved)."""
    if spec.scheme.param is None or window is None:
        return []
    lo, hi = window
    special = []
    cl = properties["claim"]
    for cond in cl["generation"] + cl["reproduction"] + [cl["ends"]["low"], cl["ends"]["high"]]:
        for v in cond.get("values") or []:
            if len(v["minpoly"]) == 2:
                q = Fraction(v["isolating"][0])
                if lo < q < hi and q not in special:
                    special.append(q)
    spread = [_simple(lo + (hi - lo) * Fraction(i, 8), (hi - lo) / 64) for i in (1, 4, 7, 2, 6, 3, 5)]
    out = []
    for q in special + spread:
        if q in out or not _proved_at(proved.get(0), q):
            continue
        if all(abs(q - p) > (hi - lo) / 20 for p in out):
            out.append(q)
        if len(out) == MAX_LIMIT_VALUES:
            break
    return sorted(out)


def _simple(x: Fraction, tol: Fraction) -> Fraction:
    """A rational with a small denominator within ``tol`` of ``x``."""
    for d in (1, 2, 4, 5, 8, 10, 16, 20, 25, 32, 40, 50, 64, 100, 128, 200, 256, 500, 1000):
        q = Fraction(round(x * d), d)
        if abs(q - x) <= tol:
            return q
    return x.limit_denominator(10**6)


def _proved_at(proved, value: Fraction | None) -> bool:
    """Whether a ``C^k`` certificate's ``(region, points)`` covers ``value`` (None: a scheme without
    parameter, whose region is the whole line when the claim holds)."""
    if proved is None:
        return False
    if value is None:
        return bool(proved[0])
    return _inside(*proved, value)


def _curves(spec: SchemeSpec, values: list[Fraction], proved: dict) -> list[LimitCurve]:
    """The basic limit function at each value proved ``C^0``, and its derivative where ``C^1`` is proved."""
    if spec.scheme.param is None:
        values = [None]
    out = []
    for v in values:
        if not _proved_at(proved.get(0), v):
            continue
        levels = default_levels(spec.scheme.arity)  # m^levels ≈ 2^10 points per unit
        x, y = basic_limit_function(spec.scheme, v, levels)
        d1 = basic_limit_function(spec.scheme, v, levels, derivative=1) if _proved_at(proved.get(1), v) \
            else None
        out.append(LimitCurve(v, x, y, d1))
    return out


def _not_c0(decisions) -> str | None:
    """Why the scheme is not C^0 on the whole window (its C^0 answer refutes everything), else None:
    then there is no Hölder exponent, and the regularity stage and its plot are skipped."""
    return not_c0_text(decisions[0].analysis) if decisions else None


def run_report(options: ReportOptions, *, log=None, tick=None) -> ReportResult:
    """Decide, certify, check, draw and render; move everything into ``options.out``.

    ``log(line)`` gets a line per polytope tried; ``tick(k)`` one per finished stage (and
    ``tick(0)``, a heartbeat, during the Hölder band).  ``options.time_limit`` bounds the
    decisions and the band (the band gets what is left); checking,
    numerics and rendering come after it (their time depends on what was found)."""
    spec = check_options(options)
    end = None if options.time_limit is None else time.monotonic() + options.time_limit
    seconds: dict = {}
    notes: list[str] = []
    staging = tempfile.mkdtemp(prefix="prover-report-")
    try:
        t0 = time.monotonic()
        decisions = []
        for k in range(options.max_smoothness + 1):
            res = _decide(options, k, staging, end, log)
            decisions.append(res)
            if res.stopped:
                notes.append(f"C^{k}: {res.stopped}")
            if tick:
                tick(1)
        seconds["decide"] = time.monotonic() - t0

        t0 = time.monotonic()
        final = os.path.join(staging, "final")
        os.makedirs(final)
        certificate_paths = []
        for res in decisions:  # the certificates the report cites (first runs superseded by a second stay out)
            stem = os.path.basename(res.path)[:-len(".json")]
            docs = render_documents(res.cert, brief=True)  # short .md/.tex; the evidence stays in the JSON
            write_certificate_files(final, stem, {".json": dumps(res.cert), ".md": docs["md"], ".tex": docs["tex"]})
            certificate_paths.append(os.path.join(final, stem + ".json"))
        props = properties_certificate(spec, stencils=scheme_stencils(spec))
        pstem = properties_stem(props)
        pdocs = render_properties(props)
        write_certificate_files(final, pstem, {".json": dumps(props), ".md": pdocs["md"], ".tex": pdocs["tex"]})
        certificate_paths.append(os.path.join(final, pstem + ".json"))
        seconds["properties"] = time.monotonic() - t0

        t0 = time.monotonic()
        regularity = regularity_index = regularity_note = None
        not_c0 = _not_c0(decisions)
        share = _budget(end, 1)
        if not_c0:  # no Hölder exponent to bracket: the report says why, and draws no empty plot
            regularity_note = not_c0
        else:
            try:  # the certified Hölder band
                regularity = run_regularity(RegularityOptions(options.scheme, sets=options.sets,
                                                              param_range=options.param_range,
                                                              points=REGULARITY_PIECES, out=final,
                                                              time_limit=share), tick=tick)
            except (Undecided, InputError) as e:  # nothing certified (e.g. no polytope): the report says why
                regularity_note = " ".join(str(e).split())
                if share is not None:
                    regularity_note = regularity_note.replace(time_limit_text(share),
                                                              time_limit_text(options.time_limit))
            else:
                regularity_index = len(certificate_paths)
                certificate_paths.append(regularity.path)
                if regularity.stopped:  # the time was up before every piece was tried
                    notes.append("Hölder band: " + regularity.stopped.replace(time_limit_text(share),
                                                                              time_limit_text(options.time_limit)))
        seconds["regularity"] = time.monotonic() - t0
        if regularity is None:
            band = []
        elif regularity.band is None:  # at a value: one piece without ends
            band = [BandPiece(None, None, regularity.smoothness, regularity.lower, regularity.upper)]
        else:
            band = regularity.band
        proofs = band_proofs([d.analysis for d in decisions], band)

        t0 = time.monotonic()
        verdicts = check_files(certificate_paths)
        bad = [v for v in verdicts if v.verdict != ACCEPTED]
        if bad:
            v = bad[0]
            raise CheckFailure(f"{os.path.basename(v.path)} is {v.verdict}: {v.message}; the report is not written")
        certs = [read_certificate(p) for p in certificate_paths]
        missing = [] if regularity_index is None else missing_pieces(certs[regularity_index])  # from the checked file
        seconds["check"] = time.monotonic() - t0

        t0 = time.monotonic()
        window = options.param_range
        steps = steps_for_arity(BRACKET_STEPS, spec.scheme.arity)
        bracket = run_bracket(BracketOptions(options.scheme, None, options.sets, window,
                                             BRACKET_POINTS if spec.scheme.param else 1, steps,
                                             BRACKET_LENGTH)).bracket
        proved = {c["claim"]["smoothness"]: (c["claim"]["region"], c["claim"]["points"])
                  for i, c in enumerate(certs) if c.get("format") == "prover-certificate" and i != regularity_index}
        values = limit_values(spec, window, props, proved)
        curves = _curves(spec, values, proved)
        seconds["numerics"] = time.monotonic() - t0

        t0 = time.monotonic()
        stem = properties_stem(props)[:-len("-properties")] + "-report"
        data = ReportData(spec_name=scheme_identity(certs[0]["scheme"]).name,  # verified, never a file's label
                          options=options, certificates=certs,
                          files=[os.path.basename(p) for p in certificate_paths],
                          verdicts=[len(v.lines) for v in verdicts], bracket=bracket, curves=curves,
                          regularity=regularity, regularity_index=regularity_index, regularity_note=regularity_note,
                          notes=notes, stem=stem, levels=default_levels(spec.scheme.arity),
                          band_proofs=proofs, missing=missing)
        plots = [smoothness_figure(os.path.join(final, f"{stem}-smoothness.png"), data),
                 None if not_c0 else regularity_figure(os.path.join(final, f"{stem}-regularity.png"), data)]
        if curves:
            plots.append(limit_figure(os.path.join(final, f"{stem}-limit.png"), data))
        data.plots = plots
        docs = render_scheme_report(data)
        write_certificate_files(final, stem, {".md": docs["md"], ".tex": docs["tex"]})
        seconds["render"] = time.monotonic() - t0

        os.makedirs(options.out, exist_ok=True)
        moved = []
        for name in sorted(os.listdir(final)):
            shutil.move(os.path.join(final, name), os.path.join(options.out, name))
            moved.append(name)
    except OSError as e:
        raise InputError(f"cannot write the report into {options.out!r}: {e.strerror or e}") from None
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    out = options.out
    for res in decisions:  # where the cited certificates are now
        res.path = os.path.join(out, os.path.basename(res.path))
    return ReportResult(spec, os.path.join(out, stem + ".md"),
                        [os.path.join(out, os.path.basename(p)) for p in certificate_paths],
                        [os.path.join(out, p) for p in plots if p], decisions, regularity=regularity, notes=notes,
                        regularity_note=regularity_note, seconds=seconds, band_proofs=proofs, missing=missing)
