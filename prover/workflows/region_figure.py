"""The region picture of a checked ``prover-region-certificate`` (issue 19 item 6): its plain data.

:func:`region_picture_data` takes the certificate as the checker accepted it
(:class:`prover.check.accepted.Accepted`, handed on by ``decide``: checked once) or checks a plain
dict (:func:`prover.check.accepted.accept`), and turns it into the data :func:`prover.render.region_plot.plot_region` draws:

* the proved, refuted and undecided leaves as exact rational boxes
  (:func:`prover.certificates.region.box_corners` of their paths);
* the boundary curve ``f = 0`` of each refuted set ``{f <= 0}`` (the certificate's exact
  polynomial, sampled by :func:`prover.workflows.figure_data.curve_polylines`: a drawing);
* the one-parameter lines the project knows for a catalog scheme (:data:`KNOWN_LINES`), each
  verified exactly before it is drawn: a ``variety`` line is the exact zero set of the sum rules
  of C^l (:func:`prover.algebra.variety.sum_rule_variety`), a ``catalog`` line is one on which
  the scheme's symbol equals that of another catalog entry (compared coefficient by coefficient
  after the substitution).  A line that fails its verification is not drawn (an error: the table
  is wrong).

The boxes are exact; the curves are float drawings of exact equations.  Nothing here is a claim.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from fractions import Fraction

from flint import fmpq_poly

from prover.algebra.variety import sum_rule_variety
from prover.certificates.region import box_corners
from prover.check.accepted import accepted
from prover.errors import InputError
from prover.input.grammar import Poly, parse_expression
from prover.input.spec import PlaneSpec, load_scheme
from prover.render.region import set_equation
from prover.render.region_plot import plot_region
from prover.workflows.figure_data import curve_polylines

__all__ = ["KNOWN_LINES", "KnownLine", "check_picture_path", "known_lines", "region_picture_data", "write_region_picture"]


@dataclass(frozen=True)
class KnownLine:
    """A line of a two-parameter catalog scheme known from the one-parameter analyses.

    ``solve = (x, expr)``: the line is ``x = expr`` (grammar text in the other parameter).
    ``kind == "variety"``: it is the exact zero set of the sum rules of C^``smoothness``;
    ``kind == "catalog"``: on it the scheme is the catalog entry ``entry`` with its parameter
    equal to ``entry_param`` (coefficients ``[c0, c1]``: ``c0 + c1 * free``)."""

    label: str
    solve: tuple[str, str]
    kind: str
    smoothness: int | None = None
    entry: str | None = None
    entry_param: tuple[Fraction, Fraction] | None = None


KNOWN_LINES: dict[str, tuple[KnownLine, ...]] = {
    # DGL88 §5.1, (5.7): C^1 needs alpha - beta = 1/2
    "corner-cutting": (KnownLine("C^1 line a = b + 1/2 (DGL88 (5.7))", ("a", "1/2+b"), "variety", smoothness=1),),
    # published.md P7: the 4-point scheme on c = 0 (b = -w); Weissman's family on b = -1/16 - 3c (theta = c)
    "six-point-family": (
        KnownLine("4-point line c = 0 (w = -b)", ("c", "0"), "catalog", entry="four-point",
                  entry_param=(Fraction(0), Fraction(-1))),
        KnownLine("Weissman's line b + 3c + 1/16 = 0 (theta = c)", ("b", "-1/16-3*c"), "catalog",
                  entry="six-point", entry_param=(Fraction(0), Fraction(1))),
    ),
}


def _line_poly(spec: PlaneSpec, line: KnownLine) -> Poly:
    """``x - (expr)`` for ``line.solve = (x, expr)``, a Poly in the scheme's parameters (the grammar's parser)."""
    x, expr = line.solve
    return parse_expression(f"{x} - ({expr})", spec.params)


def _verify(spec: PlaneSpec, line: KnownLine, f: Poly) -> None:
    """Raise unless the line is what its table entry says (exact)."""
    name = spec.source.removeprefix("catalog:")
    if line.kind == "variety":
        v = sum_rule_variety(spec.mask, spec.params, spec.arity, line.smoothness)
        if v.status != "curve" or v.f is None:
            raise InputError(f"known line {line.label!r}: the sum rules of C^{line.smoothness} of {name} "
                             f"do not hold on a curve ({v.status})")
        g = v.f
        lead = dict(f.terms)
        scale = dict(g.terms)
        if set(lead) != set(scale) or len({scale[m] / lead[m] for m in lead}) != 1:
            raise InputError(f"known line {line.label!r} is not the variety of the sum rules of C^{line.smoothness}")
        return
    x, expr = line.solve
    mine = load_scheme(name, sets=[f"{x}={expr}"]).scheme.symbol
    other = load_scheme(line.entry).scheme.symbol
    c0, c1 = line.entry_param
    sub = fmpq_poly([c0.numerator, c1.numerator]) if c0.denominator == c1.denominator == 1 else \
        fmpq_poly([c0.numerator * c1.denominator, c1.numerator * c0.denominator], c0.denominator * c1.denominator)
    if mine.low != other.low or len(mine.coeffs) != len(other.coeffs) or \
            any(a != b(sub) for a, b in zip(mine.coeffs, other.coeffs)):
        raise InputError(f"known line {line.label!r}: {name} there is not the catalog scheme {line.entry!r}")


def known_lines(spec: PlaneSpec) -> list[tuple[str, Poly]]:
    """``[(label, f), …]``: the verified known lines ``f = 0`` of a catalog scheme (none for a file)."""
    if not spec.source.startswith("catalog:"):
        return []
    out = []
    for line in KNOWN_LINES.get(spec.source.removeprefix("catalog:"), ()):
        f = _line_poly(spec, line)
        _verify(spec, line, f)
        out.append((line.label, f))
    return out


def _plane_spec_of(cert: dict) -> PlaneSpec | None:
    src = cert["scheme"].get("source", "")
    if isinstance(src, str) and src.startswith("catalog:"):
        spec = load_scheme(src.removeprefix("catalog:"), plane=True)
        return spec if isinstance(spec, PlaneSpec) else None
    return None


def region_picture_data(cert, resolution: int = 200) -> dict:
    """The :func:`prover.render.region_plot.plot_region` data of a region certificate: an
    ``Accepted`` one as it is, a dict after the checker accepted it (a rejected one raises CheckFailure)."""
    cert = accepted(cert).cert
    cl = cert["claim"]
    (p, a0, a1), (q, b0, b1) = cl["window"]
    window = tuple(Fraction(v) for v in (a0, a1, b0, b1))
    boxes = cert["boxes"]
    data = {"params": [p, q], "window": [[window[0], window[1]], [window[2], window[3]]],
            "smoothness": cl["smoothness"],
            "proved": [list(box_corners(window, e[0])) for e in boxes["proved"]],
            "refuted": [list(box_corners(window, e[0])) for e in boxes["refuted"]],
            "undecided": [list(box_corners(window, path)) for path in boxes["undecided"]]}
    win = ((window[0], window[1]), (window[2], window[3]))
    curves = []
    for k, s in enumerate(cert["refuted_sets"]):
        terms = [(i, j, Fraction(c)) for i, j, c in s["polynomial"]]
        lines = curve_polylines(terms, win, resolution)
        if lines:
            eq = set_equation(s["polynomial"], (p, q))
            label = f"refuted set {k} ({s['word']}: {s['test']})" if len(eq) > 40 else f"{eq} = 0"
            curves.append({"label": label, "polylines": lines})
    spec = _plane_spec_of(cert)
    if spec is not None and tuple(spec.params) == (p, q):
        for label, f in known_lines(spec):
            lines = curve_polylines(f, win, resolution)
            if lines:
                curves.append({"label": label, "polylines": lines})
    data["curves"] = curves
    ar = cl["areas"]
    data["caption"] = (f"{cert['scheme']['name']}, C^{cl['smoothness']}: proved {float(Fraction(ar['proved_fraction'])):.1%}, "
                       f"refuted {float(Fraction(ar['refuted_fraction'])):.1%}, undecided "
                       f"{float(Fraction(ar['undecided_fraction'])):.1%} of the window (exact areas in the certificate).")
    return data


def check_picture_path(path: str) -> None:
    """Raise InputError (before any work) unless ``path`` is a ``.png`` in an existing directory."""
    if not path.lower().endswith(".png"):
        raise InputError(f"--plot {path!r}: the picture is a PNG; give a path ending in .png")
    parent = os.path.dirname(path) or "."
    if not os.path.isdir(parent):
        raise InputError(f"--plot {path!r}: the directory {parent!r} does not exist")


def write_region_picture(cert, path: str) -> str:
    """Draw the checked ``cert`` (``Accepted``, or a dict checked here) its region picture to the PNG ``path``; returns the path."""
    plot_region(region_picture_data(cert), path)
    return path
