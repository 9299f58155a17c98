"""``prover decide``: the two-sided Cˡ answer refined until the undecided pieces are short.

Three exact methods work together (docs/design.md, the evidence seam): the L-step
norms of DGL88 Theorem 3.4 for small L prove a first region; spectral radii of
products of the matrices of ``ΔDˡS`` (Lyndon words up to ``max_length``) refute
beyond the single-matrix condition of DGL88 Corollary 3.3; invariant polytopes
(Guglielmi–Protasov) prove the rest, built one after the other toward the ends of
the undecided pieces until each is shorter than ``gap`` or the time is up.
Which polytopes are tried is decided in floating point; what each proves is exact
and re-verified by ``prover check``.  One certificate (.json, .md, .tex).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from flint import fmpq

from prover.errors import InputError
from prover.input.spec import SchemeSpec
from prover.methods.dgl.smoothness import SmoothnessAnalysis, analyse_smoothness
from prover.workflows.certify import CertifyOptions, load, write_certificate
from prover.workflows.common import at_most, deadline, fmpq_range, time_limit_text
from prover.check.limits import MAX_PRODUCT_LENGTH, MAX_PRODUCT_WORDS

__all__ = ["DecideOptions", "DecideResult", "run_decide", "default_max_length", "DEFAULT_GAP", "DEFAULT_MAX_LENGTH",
           "DEFAULT_STEPS"]

DEFAULT_GAP = Fraction(1, 1000)
DEFAULT_MAX_LENGTH = 6
"""Binary: products of length <= 6.  For arity m the default keeps the number of words
about the same: the largest K with m^K <= 2^6 (:func:`default_max_length`)."""
DEFAULT_STEPS = 4  # the L-step norms tried first: L = 1..4 (cheap; the polytopes do the rest)


@dataclass(frozen=True)
class DecideOptions:
    """One ``prover decide`` run."""

    scheme: str
    smoothness: int
    sets: tuple[str, ...] = ()
    param_range: tuple[Fraction, Fraction] | None = None
    gap: Fraction = DEFAULT_GAP
    max_length: int | None = None  # None: default_max_length(arity)
    steps: int = DEFAULT_STEPS
    out: str = "certificates"
    time_limit: float | None = None


@dataclass
class DecideResult:
    spec: SchemeSpec
    analysis: SmoothnessAnalysis
    cert: dict
    path: str
    stopped: str | None = None     # why the run ended before the gap was reached
    attempts: list | None = None   # the polytopes tried (float search log; not evidence)


def default_max_length(arity: int) -> int:
    """The largest K with ``arity^K <= 2^DEFAULT_MAX_LENGTH`` (binary: DEFAULT_MAX_LENGTH)."""
    return max(k for k in range(1, DEFAULT_MAX_LENGTH + 1) if arity ** k <= 2 ** DEFAULT_MAX_LENGTH)


def check_options(options: DecideOptions) -> None:
    if not options.gap >= 0:
        raise InputError(f"--gap must be positive or 0 (exact), got {options.gap}")
    if options.max_length is None:
        return
    if options.max_length < 1:
        raise InputError(f"--max-length must be >= 1, got {options.max_length}")
    at_most("--max-length", options.max_length, MAX_PRODUCT_LENGTH, "MAX_PRODUCT_LENGTH",
            f" ({2 ** options.max_length} products of that length)")


def run_decide(options: DecideOptions, *, executor=None, tick=None, log=None) -> DecideResult:
    """Decide, build and write the certificate; ``log(line)`` gets one line per polytope tried."""
    check_options(options)
    spec = load(CertifyOptions(options.scheme, options.smoothness, options.steps, max_steps=True,
                               sets=options.sets, param_range=options.param_range, out=options.out))
    m = spec.scheme.arity
    max_length = default_max_length(m) if options.max_length is None else options.max_length
    if m != 2:
        at_most("--max-length", m ** max_length, MAX_PRODUCT_WORDS, "MAX_PRODUCT_WORDS",
                f" ({m}^{max_length} products of length {max_length} over {m} matrices)")
    should_stop = deadline(options.time_limit)
    analysis = analyse_smoothness(spec.scheme, options.smoothness, options.steps, max_steps=True,
                                  param_range=fmpq_range(options.param_range), executor=executor, tick=tick,
                                  should_stop=should_stop, max_length=max_length,
                                  gap=fmpq(options.gap.numerator, options.gap.denominator), log=log)
    cert, path = write_certificate(spec, analysis, options.out)
    stopped = None
    long_pieces = [p for p in analysis.undecided if not _shorter(p, options.gap)]
    if long_pieces:
        why = time_limit_text(options.time_limit) if should_stop is not None and should_stop() else \
            "no polytope found for them"
        if options.gap == 0:
            curve = [a for a in (analysis.facts.attempts or []) if a.get("curve") and a.get("error")]
            fails = [a["error"] for a in curve if a.get("open")] or [a["error"] for a in curve]
            why = why if not fails else "; ".join(fails)
            stopped = f"{len(long_pieces)} undecided piece(s) remain with --gap 0 ({why})"
        else:
            stopped = f"{why}; {len(long_pieces)} undecided piece(s) are still longer than --gap {options.gap}"
    return DecideResult(spec, analysis, cert, path, stopped, analysis.facts.attempts)


def _shorter(p, gap: Fraction) -> bool:
    """Whether a piece is shorter than ``gap`` (float lengths: the stopping rule, not a claim;
    with ``gap = 0`` no piece is)."""
    if gap == 0 or p.lower is None or p.upper is None:
        return False
    return float(p.upper) - float(p.lower) < float(gap)
