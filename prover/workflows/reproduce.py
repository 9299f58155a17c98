"""Reproduce a paper's published claims from the registry (``prover reproduce``).

The registry (``prover/published/<paper>.toml``) lists each claim as printed,
with the prover commands that decide it and the exact results they must give.
:func:`reproduce` runs every command, writes the certificates under
``certificates/<paper>/<claim id>/`` and a side-by-side report under
``reports/<paper>.md`` / ``.tex`` (plus figures).  Everything written is
deterministic, so CI can regenerate it and compare.

**How registry commands run.**  A registry command is a command line
(``["certify", "four-point", ...]``), and only the command-line layer knows
that grammar, so the caller injects a runner: ``run_command(argv) ->``
:class:`CommandRun` (``prover.cli.commands.run_argv`` parses ``argv`` into the
command's typed options, runs its workflow and renders its output, printing
nothing).  This module never imports ``prover.cli``; it reads the typed
results: for ``certify`` a :class:`~prover.workflows.certify.CertifyResult`,
for ``fourier`` an object with ``analysis`` and ``path``, for ``corridor`` one
with ``result``, and the printed text (``--json``: a JSON object) for
``show``, ``limit`` and ``integrate``.

With a time limit the run stops between claims; the claims not
reached are listed as not run and the report is not written (a partial report
would look like a complete one).
"""

from __future__ import annotations

import json
import os
import tomllib
from dataclasses import dataclass, field
from fractions import Fraction
from importlib import resources
from typing import Callable

from flint import fmpq

from prover.errors import InputError
from prover.exact.algebraic import RealAlgebraic, algebraic_text
from prover.render.figures import four_point_norms_figure
from prover.workflows.figure_data import bandlimited_data, fig3_panels, four_point_norms_data
from prover.render.k98 import render_k98_report
from prover.render.kobbelt_figures import bandlimited_figure, fig3_figure
from prover.render.kobbelt_text import corridor_json, corridor_text
from prover.render.regularity import exact_form
from prover.render.report import render_report
from prover.render.text import piece_text, pieces_text, refuted_pieces, region_text
from prover.workflows.common import deadline, time_limit_text
from prover.workflows.kobbelt_registry import bandlimited_check, registry_summary

PAPERS = {"dgl88": "DGL88: N. Dyn, J. A. Gregory, D. Levin, Analysis of uniform binary subdivision schemes "
                   "for curve design (1988)",
          "k98": "K98: L. Kobbelt, Using the discrete Fourier transform to analyze the convergence of "
                 "subdivision schemes (1998)",
          "beyond": "Beyond the seeds: exact ranges and Hölder regularity from the later literature "
                    "(Hechler-Mößner-Reif 2009, Daubechies-Lagarias 1992, Rioul 1992, Dyn-Floater-Hormann 2005, "
                    "Weissman 1990)",
          "hids02": "HIDS02: M. F. Hassan, I. P. Ivrissimtzis, N. A. Dodgson, M. A. Sabin, An interpolating 4-point "
                    "C2 ternary stationary subdivision scheme, Comput. Aided Geom. Design 19 (2002)"}

CI_CLAIMS = {"beyond": ("P1", "P2")}
"""The claims whose certificates tests/test_artifacts.py regenerates and compares byte for byte,
where not all (the others take minutes; CI checks their committed certificates with the checker)."""


@dataclass
class CheckResult:
    label: str
    args: list[str]
    expect: dict
    got: dict
    printed: str | None
    agrees: bool           # the registry says the exact result agrees with the print
    certificates: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        """The exact result is the one the registry records: certify summaries and the
        fields of ``json`` (a subset of a ``--json`` object) compare exactly; ``contains``
        are substrings of the text output."""
        if "json" in self.expect:
            got = self.got.get("json")
            if not isinstance(got, dict) or not all(k in got and got[k] == v for k, v in self.expect["json"].items()):
                return False
        return all(self.got.get(k) == v for k, v in self.expect.items() if k not in ("contains", "json")) and \
            all(s in self.got.get("output", "") for s in self.expect.get("contains", []))

    @property
    def command(self) -> str:
        return "prover " + " ".join(_quote(a) for a in self.args)


@dataclass
class ClaimResult:
    id: str
    where: str
    printed: str
    note: str | None
    fixed_status: str | None
    checks: list[CheckResult]

    @property
    def status(self) -> str:
        if any(not c.ok for c in self.checks):
            return "REGRESSION"
        if self.fixed_status:
            return self.fixed_status
        return "reproduced" if all(c.agrees for c in self.checks) else "differs, with evidence"


def _quote(a: str) -> str:
    return a if a and all(ch.isalnum() or ch in "-_=./,+*^" for ch in a) else repr(a)


def load_registry(paper: str) -> list[dict]:
    if paper not in PAPERS:
        raise InputError(f"unknown paper {paper!r} (known: {', '.join(PAPERS)})")
    text = resources.files("prover.published").joinpath(f"{paper}.toml").read_text(encoding="utf-8")
    return tomllib.loads(text)["claim"]


def summary(spec, analysis) -> dict:
    """The text forms of a certify result that registry expectations compare."""
    a, p = analysis, spec.scheme.param
    out = {
        "proved": region_text(a.region, p),
        "points": [algebraic_text(v) for v in a.points],
        "refuted": pieces_text(refuted_pieces(a), p) if a.refuted else "nowhere",
        "undecided": pieces_text(a.undecided, p) if a.undecided else "nowhere",
        "refuted_pieces": [(piece_text(r.piece, p), r.condition) for r in a.refuted],
    }
    if p is None:
        out["verdict"] = "proved" if a.region else "refuted" if a.refuted else "undecided"
    return out


def decide_expectations(analysis, expect: dict) -> dict:
    """The checks of a ``decide`` entry that are not text forms: ``gap_below`` (every undecided
    piece shorter than it; float lengths of exact ends) and ``proved_contains`` ("LO,HI": the
    closed interval lies in the proved region, decided exactly)."""
    got = {}
    if "gap_below" in expect:
        g = Fraction(expect["gap_below"])
        longest = max((float(p.upper) - float(p.lower) if p.lower is not None and p.upper is not None
                       else float("inf") for p in analysis.undecided), default=0.0)
        got["gap_below"] = expect["gap_below"] if longest < g else f"longest undecided piece {longest:.3g}"
    if "proved_contains" in expect:
        lo, hi = (RealAlgebraic.from_rational(fmpq(q.numerator, q.denominator))
                  for q in map(Fraction, expect["proved_contains"].split(",")))
        inside = any((iv.lower is None or iv.lower < lo) and (iv.upper is None or hi < iv.upper)
                     for iv in analysis.region)
        got["proved_contains"] = expect["proved_contains"] if inside else "not inside the proved region"
    return got


def regularity_expectations(res, expect: dict) -> dict:
    """``bracket_contains`` (a decimal inside the certified bracket), ``width_at_most`` and ``exact``
    (the exact value's text form, ``log_2(64/9)``, or ``none``)."""
    got = {"lower": str(res.lower), "upper": None if res.upper is None else str(res.upper)}
    if "exact" in expect:  # the closed form of the checked certificate's exact value, or "none"
        form = exact_form(res.cert) if res.band is None else None
        got["exact"] = "none" if form is None else form[1]
    if "bracket_contains" in expect:
        x = Fraction(expect["bracket_contains"])
        ok = res.lower <= x and (res.upper is None or x <= res.upper)
        got["bracket_contains"] = expect["bracket_contains"] if ok else f"[{res.lower}, {res.upper}]"
    if "width_at_most" in expect:
        w = Fraction(expect["width_at_most"])
        ok = res.upper is not None and res.upper - res.lower <= w
        got["width_at_most"] = expect["width_at_most"] if ok else \
            ("no upper end" if res.upper is None else str(res.upper - res.lower))
    return got


@dataclass
class CommandRun:
    """What the injected runner returns for one registry command line: the command's
    name, its exit code, the text it would print, and its workflow's result."""

    command: str
    code: int
    text: str
    result: object = None
    stderr: list[str] = field(default_factory=list)  # lines for the terminal's stderr (warnings, errors)


RunCommand = Callable[[list[str]], CommandRun]


# Commands a registry check may run besides `certify`; those with --json give a JSON object.
TEXT_COMMANDS = ("show",)
JSON_COMMANDS = ("limit", "integrate")
WRITERS = ("certify", "fourier", "decide", "regularity")  # commands whose certificates go into the claim's directory


def run_check(check: dict, cert_dir: str, run_command: RunCommand) -> CheckResult:
    """Run one registry check and compare its result with the registry's expectation."""
    label = check.get("label", "")
    expect = dict(check.get("expect", {}))
    printed, agrees = check.get("printed"), bool(check.get("agrees", True))
    if check.get("kind") == "bandlimited":  # K98 §7.4 (K8): prover/methods/explore/bandlimited.py, no CLI command
        return CheckResult(label, ["reproduce", "k98"], expect, bandlimited_check(check), printed, agrees, [])
    args = list(check["args"])
    name = args[0] if args else ""
    if name not in WRITERS + ("corridor",) + TEXT_COMMANDS + JSON_COMMANDS:
        raise InputError(f"registry check {label or args!r}: unsupported command {name!r}")
    if name in JSON_COMMANDS + TEXT_COMMANDS and "json" in expect and "--json" not in args:
        raise InputError(f"registry check {label or args!r}: a json expectation needs --json")
    run = run_command(args + (["--out", cert_dir] if name in WRITERS else []))
    certs = []
    if name == "certify":
        got = summary(run.result.spec, run.result.analysis)
        certs.append(run.result.path)
    elif name == "fourier":  # K98 Theorem 7 and (18): prover/workflows/fourier.py, prover/published/k98.toml
        got = registry_summary(run.result.analysis, check, run.result.path)
        certs.append(run.result.path)
    elif name == "decide" and hasattr(run.result, "variety"):  # two free parameters (DGL88 §5.1)
        res = run.result
        got = {"variety": res.variety.status, "equation": res.equation}
        if res.on_curve is not None:
            got.update(summary(res.on_curve.spec, res.on_curve.analysis))
            got.update(decide_expectations(res.on_curve.analysis, expect))
        certs += [res.path] + ([] if res.on_curve is None else [res.on_curve.path])
    elif name == "decide":  # products and polytopes (prover/published/beyond.toml)
        got = summary(run.result.spec, run.result.analysis)
        got.update(decide_expectations(run.result.analysis, expect))
        certs.append(run.result.path)
    elif name == "regularity":  # certified Hölder brackets (prover/published/beyond.toml)
        got = regularity_expectations(run.result, expect)
        certs.append(run.result.path)
    elif name == "corridor":  # K98 Corollary 8 (K7): prover/methods/kobbelt/corridor.py
        res = run.result.result
        got = {"verdict": res.verdict, "corridor": corridor_json(res), "output": corridor_text(res)}
    else:
        got = {"output": run.text}
        if "--json" in args:
            got["json"] = json.loads(run.text)
    return CheckResult(label, args, expect, got, printed, agrees, certs)


@dataclass
class ReproduceOptions:
    paper: str
    out: str = "."
    time_limit: float | None = None


@dataclass
class ReproduceResult:
    claims: list[ClaimResult]
    not_run: list[str] = field(default_factory=list)   # claim ids left out by the time limit
    report: str | None = None                          # the .md report (None when stopped early)
    stopped: str | None = None


def checks_total(paper: str) -> int:
    """How many registry checks :func:`run_reproduce` runs (a progress bar's total)."""
    return sum(len(c.get("check", [])) for c in load_registry(paper))


def run_reproduce(options: ReproduceOptions, run_command: RunCommand, *, tick=None,
                  should_stop=None) -> ReproduceResult:
    """Run every check of the paper's registry, writing certificates, report and figures.
    ``tick(1)`` after each check; ``should_stop()`` asked between claims (default: from
    ``options.time_limit``)."""
    paper, out = options.paper, options.out
    registry = load_registry(paper)
    if should_stop is None:
        should_stop = deadline(options.time_limit)
    results, not_run = [], []
    for claim in registry:
        if should_stop is not None and results and should_stop():
            not_run.append(claim["id"])
            continue
        cert_dir = os.path.join(out, "certificates", paper, claim["id"])
        checks = []
        for c in claim.get("check", []):
            checks.append(run_check(c, cert_dir, run_command))
            if tick is not None:
                tick(1)
        results.append(ClaimResult(claim["id"], claim["where"], claim["printed"], claim.get("note"),
                                   claim.get("status"), checks))
    if not_run:
        why = time_limit_text(options.time_limit) if options.time_limit else "stopped"
        return ReproduceResult(results, not_run, None, why)
    report_dir = os.path.join(out, "reports")
    os.makedirs(report_dir, exist_ok=True)
    figures = []
    if paper == "dgl88":
        figures.append(four_point_norms_figure(os.path.join(report_dir, "dgl88-four-point-norms.png"),
                                               four_point_norms_data()))
    if paper == "k98":  # K7 (Fig. 3 corridors) and K8 (Fig. 4, band-limited scheme) figures
        figures.append(fig3_figure(os.path.join(report_dir, "k98-corridors.png"), fig3_panels()))
        figures.append(bandlimited_figure(os.path.join(report_dir, "k98-bandlimited.png"), bandlimited_data()))
    render = render_k98_report if paper == "k98" else render_report  # K98: Table 1 side by side
    for ext in ("md", "tex"):
        kw = {"ci_claims": CI_CLAIMS[paper]} if paper in CI_CLAIMS else {}
        text = render(paper, PAPERS[paper], results, figures, report_dir, out, ext, **kw)
        with open(os.path.join(report_dir, f"{paper}.{ext}"), "w", encoding="utf-8") as f:
            f.write(text)
    return ReproduceResult(results, [], os.path.join(report_dir, f"{paper}.md"))


def reproduce(paper: str, out: str, run_command: RunCommand) -> list[ClaimResult]:
    """Every claim of ``paper`` reproduced (no time limit): :func:`run_reproduce`'s claims."""
    return run_reproduce(ReproduceOptions(paper, out), run_command).claims
