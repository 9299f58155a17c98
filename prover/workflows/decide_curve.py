"""``prover decide`` for a scheme with two free parameters: find where C^l can live.

The sum-rule conditions of C^l are solved exactly over Q[p1, p2]
(:func:`prover.algebra.variety.sum_rule_variety`).  On a curve f = 0 solvable for one
parameter x = g(y)/c the restriction is decided by the one-parameter ``decide``
(:func:`prover.workflows.decide.run_decide`, exactly as ``--set x=g(y)/c``); at a single
point the parameter-free scheme there is decided (``--set`` of both); where the conditions
have no common zero nothing is left to decide.  A ``prover-variety-certificate`` (checked
before anything is written) records that C^l is refuted off the curve, off the point, or
everywhere.  Identically holding conditions (a 2-D region) and curves it cannot parametrise
are one-line errors (exit 2).
"""

from __future__ import annotations

import os
from dataclasses import dataclass, replace

from prover.algebra.variety import Variety, sum_rule_variety
from prover.certificates.common import dumps
from prover.certificates.files import file_stem, write_certificate_files
from prover.certificates.variety import (build_nowhere_certificate, build_point_certificate,
                                        build_variety_certificate, polynomial_text)
from prover.check import check_certificate
from prover.errors import SchemeError
from prover.input.grammar import format_expression
from prover.input.spec import PlaneSpec, load_scheme
from prover.render.variety import variety_markdown
from prover.workflows.decide import DecideOptions, DecideResult, check_options, run_decide

__all__ = ["CurveResult", "holds_identically", "plane_spec", "run_decide_on_curve"]


@dataclass
class CurveResult:
    """What ``decide`` found for a two-parameter scheme: ``variety.status`` is ``curve``
    (``on_curve`` decided with ``substitution``), ``point`` (``on_curve`` is the decision at the
    point) or ``nowhere`` (``on_curve`` is None)."""

    spec: PlaneSpec
    variety: Variety
    equation: str        # "a - b - 1/2 = 0", "a = 3/4, b = 1/4", "" (nowhere)
    substitution: str    # "a = 1/2 + b", "a = 3/4, b = 1/4", ""
    on_curve: DecideResult | None
    cert: dict
    path: str


def plane_spec(options: DecideOptions) -> PlaneSpec | None:
    """The scheme as a :class:`PlaneSpec` if it has two free parameters and no ``--set``."""
    if options.sets:
        return None
    spec = load_scheme(options.scheme, plane=True)
    return spec if isinstance(spec, PlaneSpec) else None


def holds_identically(spec: PlaneSpec, l: int) -> bool:
    """Whether the sum rules of C^l hold on the whole plane (then ``decide`` covers a window by boxes)."""
    return sum_rule_variety(spec.mask, spec.params, spec.arity, l).status == "identically"


def _refuse(spec: PlaneSpec, l: int, v: Variety) -> None:
    p, q = spec.params
    head = f"scheme {spec.name!r} has two free parameters ({p}, {q}): the sum rules of C^{l} (DGL88 (2.21), (4.22))"
    if v.status == "identically":
        raise SchemeError(f"{head} hold identically; 2-D regions are not supported yet: "
                          "fix one with --set NAME=EXPR")
    raise SchemeError(f"{head}: cannot parametrise the variety {format_expression(v.f)} = 0 yet; "
                      "fix one parameter with --set NAME=EXPR")


def run_decide_on_curve(options: DecideOptions, spec: PlaneSpec, *, executor=None, tick=None,
                        log=None) -> CurveResult:
    """Solve the sum rules, decide on the curve, write both certificates (the variety's checked first)."""
    check_options(options)
    l = options.smoothness
    v = sum_rule_variety(spec.mask, spec.params, spec.arity, l)
    if v.status == "point":
        return _decide_at_point(options, spec, v, executor=executor, tick=tick, log=log)
    if v.status == "nowhere":
        cert = build_nowhere_certificate(spec, l, v.cofactors[0])
        return CurveResult(spec, v, "", "", None, cert, _write(options, spec, l, cert))
    if v.status != "curve":
        _refuse(spec, l, v)
    x, solution = v.solved_for, format_expression(v.solution)
    check_certificate(build_variety_certificate(spec, l, v.f, x, v.solution, "pending.json"))
    res = run_decide(replace(options, sets=(f"{x}={solution}",)), executor=executor, tick=tick, log=log)
    cert = build_variety_certificate(spec, l, v.f, x, v.solution, os.path.basename(res.path))
    return CurveResult(spec, v, f"{polynomial_text(v.f, x)} = 0", f"{x} = {solution}", res, cert,
                       _write(options, spec, l, cert))


def _decide_at_point(options: DecideOptions, spec: PlaneSpec, v: Variety, *, executor=None, tick=None,
                     log=None) -> CurveResult:
    """C^l only at ``v.point``: decide the parameter-free scheme there, then the variety certificate."""
    (p, q), (x, y) = spec.params, v.point
    check_certificate(build_point_certificate(spec, options.smoothness, v.point, v.cofactors, "pending.json"))
    res = run_decide(replace(options, sets=(f"{p}={x}", f"{q}={y}")), executor=executor, tick=tick, log=log)
    cert = build_point_certificate(spec, options.smoothness, v.point, v.cofactors, os.path.basename(res.path))
    at = f"{p} = {x}, {q} = {y}"
    return CurveResult(spec, v, at, at, res, cert, _write(options, spec, options.smoothness, cert))


def _write(options: DecideOptions, spec: PlaneSpec, l: int, cert: dict) -> str:
    """Check ``cert`` (through its rendering) and write its ``.json`` and ``.md``."""
    md = variety_markdown(cert)  # checks it
    stem = file_stem(spec.source.removeprefix("catalog:") if spec.source.startswith("catalog:") else spec.name,
                     f"C{l}", "variety")
    return write_certificate_files(options.out, stem, {".json": dumps(cert), ".md": md})
