"""``prover certify``: prove the Cˡ region exactly and write the certificate.

:func:`run_certify` loads the scheme, runs
:func:`prover.methods.dgl.smoothness.analyse_smoothness` (DGL88 Theorem 3.4,
Corollary 3.3/3.4) and writes ``.json``, ``.md`` and ``.tex`` together
(:func:`prover.certificates.files.write_certificate_files`).  With a time
limit the analysis stops between (t, L) contributions and the certificate
claims only the completed ones (the rest of the line is then undecided);
``prover check`` accepts it as it stands.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from prover.algebra.matrices import paper_matrices
from prover.algebra.work import refuse_charpolys
from prover.certificates.dgl import build_certificate, dumps
from prover.certificates.files import certificate_stem, write_certificate_files
from prover.input.spec import SchemeSpec, load_scheme
from prover.methods.dgl.smoothness import SmoothnessAnalysis, analyse_smoothness, operator_residues
from prover.render import render_documents
from prover.workflows.common import check_residues, check_steps, deadline, fmpq_range, require_parameter, time_limit_text

__all__ = ["CertifyOptions", "CertifyResult", "load", "residues", "run_certify", "write_certificate"]


@dataclass(frozen=True)
class CertifyOptions:
    """One ``prover certify`` run: ``steps`` is L, or the largest L with ``max_steps``;
    ``diff`` one difference order t (None: every available t); ``param_range`` an open
    interval ``(LO, HI)``; ``time_limit`` seconds (None: no limit)."""

    scheme: str
    smoothness: int
    steps: int
    max_steps: bool = False
    diff: int | None = None
    sets: tuple[str, ...] = ()
    param_range: tuple[Fraction, Fraction] | None = None
    out: str = "certificates"
    time_limit: float | None = None


@dataclass
class CertifyResult:
    spec: SchemeSpec
    analysis: SmoothnessAnalysis
    cert: dict
    path: str                 # the .json file (.md, .tex beside it)
    stopped: str | None = None  # why the run ended early, and what it claims


def load(options: CertifyOptions) -> SchemeSpec:
    """The scheme of ``options``, with the options checked against it (nothing run yet)."""
    check_steps("--max-steps" if options.max_steps else "--steps", options.steps)
    spec = load_scheme(options.scheme, list(options.sets))
    check_residues("--max-steps" if options.max_steps else "--steps", options.steps, spec.scheme.arity)
    require_parameter(spec, options.param_range)
    fmpq_range(options.param_range)
    pm = paper_matrices(spec.scheme)
    refuse_charpolys({f"{x}_{e}": ms[e] for x, ms in (("A", pm.A_eps), ("C", pm.C_eps or ())) for e in range(len(ms))},
                     "DGL's matrices")
    return spec


def residues(options: CertifyOptions, spec: SchemeSpec) -> int:
    """The number of L-step residues the run works through (a progress bar's total)."""
    return operator_residues(spec.scheme, options.smoothness, options.steps, options.max_steps, options.diff)


def write_certificate(spec: SchemeSpec, analysis: SmoothnessAnalysis, out: str) -> tuple[dict, str]:
    """Build the certificate of ``analysis`` and write its three files (all or none)."""
    cert = build_certificate(spec, analysis)
    docs = render_documents(cert)  # checked once by the independent checker, then rendered from this dict
    texts = {".json": dumps(cert), ".md": docs["md"], ".tex": docs["tex"]}
    return cert, write_certificate_files(out, certificate_stem(cert), texts)


def stopped_text(options: CertifyOptions, analysis: SmoothnessAnalysis) -> str | None:
    """What a run stopped by the time limit claims, in one sentence (None if it was not stopped)."""
    if not analysis.stopped:
        return None
    L = max(analysis.steps_used)
    what = f"L <= {L}" if analysis.max_steps else f"L = {L}"
    if analysis.diff is not None and options.diff is None:
        what += f", t = {analysis.diff} only"
    asked = f"L <= {options.steps}" if options.max_steps else f"L = {options.steps}"
    why = time_limit_text(options.time_limit) if options.time_limit else "stopped"
    return f"{why}; proved with {what} (asked: {asked}), the rest is undecided"


def run_certify(options: CertifyOptions, *, spec: SchemeSpec | None = None, executor=None, tick=None,
                should_stop=None) -> CertifyResult:
    """Analyse, build and write the certificate.  ``spec``: the scheme if already loaded
    (:func:`load`); ``executor``: a :class:`concurrent.futures.Executor` for the covered
    rows; ``tick(k)``: progress in residues; ``should_stop()``: asked between (t, L)
    contributions (default: from ``options.time_limit``)."""
    spec = spec or load(options)
    if should_stop is None:
        should_stop = deadline(options.time_limit)
    analysis = analyse_smoothness(spec.scheme, options.smoothness, options.steps, max_steps=options.max_steps,
                                  diff=options.diff, param_range=fmpq_range(options.param_range),
                                  executor=executor, tick=tick, should_stop=should_stop)
    cert, path = write_certificate(spec, analysis, options.out)
    return CertifyResult(spec, analysis, cert, path, stopped_text(options, analysis))
