"""The Python API of the main commands: :func:`certify`, :func:`decide`, :func:`regularity`,
:func:`report` and :func:`render`, with keyword arguments named after the command-line
options, returning typed results that display themselves in Jupyter.

A layer above :mod:`prover.workflows`, beside :mod:`prover.cli`: each function checks its
arguments as the command line does (the same one-line :class:`~prover.errors.InputError`,
naming the option), runs the command's workflow and returns what it wrote.  Every
certificate in a result has been accepted by the independent checker (the workflows check
before they render), and what a result shows is read from the checked certificate:

* :class:`Certificate` (``certify``, ``decide``, each certificate of a report): the
  certificate dict itself, with ``proved``, ``points``, ``refuted``, ``undecided`` read
  from its verified claim, ``path``, ``_repr_markdown_`` and ``_repr_latex_``;
* :class:`Regularity`: the certified Hölder bracket ``lower``, ``upper`` (and ``band``),
  its :class:`Certificate`, and ``_repr_png_`` when a band plot was drawn;
* :class:`Report`: the report's Markdown (its plots inline) and LaTeX, its certificates
  and plots;
* :class:`Rendered`: a checked certificate's Markdown and/or LaTeX.

Files: with ``out=None`` (the default) nothing is left on disk — the workflow writes into a
temporary directory that is read back into the result and removed, and ``path`` is None.
With ``out="DIR"`` the files are written there exactly as the command writes them (the
command line's default directories are ``certificates`` and, for ``report``, ``report``).

Arguments: ``scheme`` a catalog name or a TOML file; ``sets`` a mapping ``{"w": "1/16"}``
or strings ``["w=1/16"]`` (``--set``); ``param_range`` ``(LO, HI)`` of ``Fraction``,
``int`` or strings such as ``"-3/8"``, ``"0.25"`` (a float is read by its decimal text), or
``"LO,HI"``; ``gap``/``tolerance`` likewise.  Errors are those of the command line:
:class:`~prover.errors.InputError` (exit 2 there), :class:`~prover.errors.CheckFailure`
(exit 1) and :class:`~prover.errors.Undecided` (``regularity`` found no bound: an answer).

The workflows (numpy, scipy, sympy, jinja2, matplotlib behind them) are imported when a
function is called, not when :mod:`prover` is.
"""

from __future__ import annotations

import base64
import contextlib
import dataclasses
import json
import math
import os
import re
import tempfile
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Mapping

from prover.errors import InputError

__all__ = ["certify", "decide", "regularity", "report", "render", "jsr",
           "Certificate", "Regularity", "Report", "Rendered", "JointSpectralRadius"]

DEFAULT_GAP = Fraction(1, 1000)        # --gap of decide and report
DEFAULT_TOLERANCE = Fraction(1, 1000)  # --tolerance of regularity


# -- arguments, checked as the command line checks them ------------------------------

def _integer(name: str, value, least: int | None = 0) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise InputError(f"{name} must be an integer, not {value!r}")
    if least is not None and value < least:
        raise InputError(f"{name} must be >= {least}, got {value}")
    return value


def _rational(name: str, value) -> Fraction:
    from prover.input.grammar import parse_rational

    return parse_rational(str(value), name)


def _positive(name: str, value) -> Fraction:
    q = _rational(name, value)
    if q <= 0:
        raise InputError(f"{name} must be positive, got {str(value)!r}")
    return q


def _gap(value) -> Fraction:
    """``gap`` of :func:`decide`: a positive rational, or ``0`` / ``"exact"`` (the curve polytopes)."""
    if isinstance(value, str) and value.strip().lower() == "exact":
        return Fraction(0)
    q = _rational("--gap", value)
    if q < 0:
        raise InputError(f"--gap must be positive or 0 (exact), got {str(value)!r}")
    return q


def _param_range(value) -> tuple[Fraction, Fraction] | None:
    """``(LO, HI)`` or ``"LO,HI"`` -> two rationals with ``LO < HI`` (``--param-range``)."""
    if value is None:
        return None
    parts = value.split(",") if isinstance(value, str) else list(value)
    text = ",".join(str(p) for p in parts)
    if len(parts) != 2:
        raise InputError(f"--param-range needs LO,HI, got {text!r}")
    lo, hi = (_rational("--param-range", p) for p in parts)
    if not lo < hi:
        raise InputError(f"--param-range needs LO < HI, got {text!r}")
    return lo, hi


def _sets(value) -> tuple[str, ...]:
    """``{"w": "1/16"}``, ``["w=1/16"]`` or ``"w=1/16"`` -> the ``--set`` strings."""
    if not value:
        return ()
    if isinstance(value, Mapping):
        return tuple(f"{k}={v}" for k, v in value.items())
    if isinstance(value, str):
        return (value,)
    return tuple(str(s) for s in value)


def _seconds(value) -> float | None:
    from prover.workflows.common import finite_seconds

    return None if value is None else finite_seconds(str(value))


def _steps(name: str, value) -> int:
    from prover.workflows.common import check_steps

    return check_steps(name, _integer(name, value, None))


def _scheme(scheme) -> str:
    if isinstance(scheme, (str, os.PathLike)):
        return os.fspath(scheme)
    raise InputError(f"a scheme is a catalog name or a TOML file, not {scheme!r}")


@contextlib.contextmanager
def _directory(out):
    """``out`` itself, or (``out=None``) a temporary directory removed afterwards."""
    if out is not None:
        yield os.fspath(out)
        return
    with tempfile.TemporaryDirectory(prefix="prover-") as tmp:
        yield tmp


def _documents(json_path: str) -> dict[str, str]:
    """The ``.md`` / ``.tex`` written beside a certificate file."""
    stem = json_path[:-len(".json")] if json_path.endswith(".json") else json_path
    out = {}
    for fmt in ("md", "tex"):
        if os.path.exists(f"{stem}.{fmt}"):
            with open(f"{stem}.{fmt}", encoding="utf-8") as fh:
                out[fmt] = fh.read()
    return out


def _read_json(path: str) -> dict:
    with open(path, encoding="utf-8") as fh:
        return json.load(fh)


def _read_bytes(path: str) -> bytes:
    with open(path, "rb") as fh:
        return fh.read()


def _down(q: Fraction, digits: int = 6) -> str:
    """``q`` rounded down to ``digits`` decimals (a lower end is never shown larger)."""
    return _decimal(math.floor(q * 10 ** digits), digits)


def _up(q: Fraction, digits: int = 6) -> str:
    """``q`` rounded up (an upper end is never shown smaller)."""
    return _decimal(math.ceil(q * 10 ** digits), digits)


def _decimal(n: int, digits: int) -> str:
    sign, n = ("-" if n < 0 else ""), abs(n)
    return f"{sign}{n // 10 ** digits}.{n % 10 ** digits:0{digits}d}"


# -- results ---------------------------------------------------------------------------

class Certificate(dict):
    """A checked certificate: the certificate dict itself (``json.dumps``, :func:`prover.dumps`
    and the checker take it unchanged) with the documents written for it.

    ``proved`` (open intervals with :class:`~prover.exact.algebraic.RealAlgebraic` ends,
    None = infinite), ``points`` (isolated parameter values), ``refuted`` (pieces with the
    necessary condition that fails there), ``undecided`` (pieces) are read from the verified
    claim of a ``prover-certificate`` (None for other formats); ``path`` is the ``.json``
    file (None when kept in memory); ``stopped`` says why a run ended early (time limit).
    ``linked``: for a ``prover-variety-certificate`` (:func:`decide` on two free parameters),
    the certificate on its curve or at its point (None when C^l holds nowhere)."""

    def __init__(self, cert=(), *, documents: Mapping[str, str] | None = None, path: str | None = None,
                 stopped: str | None = None, linked: "Certificate | None" = None):
        super().__init__(cert)
        self.documents = dict(documents or {})
        self.path = path
        self.stopped = stopped
        self.linked = linked

    @property
    def cert(self) -> dict:
        """The certificate as a plain dict."""
        return dict(self)

    @property
    def kind(self) -> str | None:
        return self.get("format")

    def _claim(self) -> dict | None:
        return self["claim"] if self.kind == "prover-certificate" else None

    @property
    def smoothness(self) -> int | None:
        claim = self.get("claim")
        return claim.get("smoothness") if isinstance(claim, dict) else None

    @property
    def proved(self):
        """The proved open intervals (``list[Interval]``)."""
        from prover.exact.region import Interval

        claim = self._claim()
        if claim is None:
            return None
        return [Interval(_number(iv.get("lower")), _number(iv.get("upper"))) for iv in claim["region"]]

    @property
    def points(self):
        """Parameter values proved one by one (``list[RealAlgebraic]``)."""
        claim = self._claim()
        return None if claim is None else [_number(p) for p in claim.get("points") or []]

    @property
    def refuted(self):
        """The refuted pieces (``list[Refuted]``: ``.piece`` and ``.condition``)."""
        from prover.methods.dgl.smoothness import Refuted

        claim = self._claim()
        if claim is None:
            return None
        return [Refuted(_piece(p), p["condition"]) for p in claim.get("refuted") or []]

    @property
    def undecided(self):
        """The undecided pieces (``list[Piece]``)."""
        claim = self._claim()
        return None if claim is None else [_piece(p) for p in claim.get("undecided") or []]

    def _document(self, fmt: str) -> str | None:
        if fmt not in self.documents:
            from prover.workflows.render import render_certificate

            texts = render_certificate(dict(self), (fmt,))  # checked, then rendered
            if fmt not in texts:
                return None
            self.documents[fmt] = texts[fmt]
        return self.documents[fmt]

    def _repr_markdown_(self) -> str | None:
        return self._document("md")

    def _repr_latex_(self) -> str | None:
        """The LaTeX document, where the format has one (used by LaTeX/PDF export of a
        notebook; Jupyter's front ends prefer the Markdown form on screen)."""
        return self._document("tex")

    def markdown(self) -> str | None:
        return self._repr_markdown_()

    def latex(self) -> str | None:
        return self._repr_latex_()

    def __repr__(self) -> str:
        name = (self.get("scheme") or {}).get("name", "?")
        what = f"{self.kind}, {name}"
        if self.smoothness is not None:
            what += f", C^{self.smoothness}"
        if self.kind == "prover-certificate":
            what += f": proved {self.proved}"
            if self.points:
                what += f" and at {self.points}"
            what += f"; refuted {_pieces(self.refuted)}"
            what += f"; undecided {_pieces(self.undecided)}"
        return f"<Certificate {what}; path={self.path!r}>"

    def __reduce__(self):
        return (_rebuild, (dict(self), self.documents, self.path, self.stopped, self.linked))


def _rebuild(cert, documents, path, stopped, linked=None) -> Certificate:
    return Certificate(cert, documents=documents, path=path, stopped=stopped, linked=linked)


def _number(e):
    from prover.render.numbers import algebraic

    return None if e is None else algebraic(e)


def _piece(p: dict):
    from prover.exact.lineset import Piece

    return Piece(_number(p.get("lower")), _number(p.get("upper")), bool(p.get("lower_closed")),
                 bool(p.get("upper_closed")))


def _piece_text(p) -> str:
    lo = "-inf" if p.lower is None else p.lower.decimal(8)
    hi = "inf" if p.upper is None else p.upper.decimal(8)
    return f"{'[' if p.lower_closed else '('}{lo}, {hi}{']' if p.upper_closed else ')'}"


def _pieces(items) -> str:
    pieces = [getattr(x, "piece", x) for x in items or []]
    return "[" + ", ".join(_piece_text(p) for p in pieces) + "]"


@dataclass(repr=False)
class Regularity:
    """A certified bracket of the Hölder regularity (``prover regularity``).

    ``lower`` / ``upper`` are exact (``upper`` None without the stability hypothesis);
    over a parameter range they are the smallest lower and the largest upper end of the
    ``band`` ``[(a, b, lower, upper or None)]``; ``exact`` the exact value in closed form
    (``"log_2(64/9)"``) at a value where the checker verified that both ends meet, else None.  ``png`` is the band plot (float estimate
    beside the certified band, labelled numerical) when one was drawn, ``plot`` its file."""

    smoothness: int
    lower: Fraction
    upper: Fraction | None
    certificate: Certificate
    band: list | None = None
    png: bytes | None = None
    plot: str | None = None
    exact: str | None = None        # at a value where both ends meet: the exact value, "log_2(64/9)"

    @property
    def path(self) -> str | None:
        return self.certificate.path

    @property
    def cert(self) -> dict:
        return dict(self.certificate)

    def _repr_markdown_(self) -> str | None:
        return self.certificate._repr_markdown_()

    def _repr_latex_(self) -> str | None:
        return self.certificate._repr_latex_()

    def _repr_png_(self) -> bytes | None:
        return self.png

    def __repr__(self) -> str:
        name = self.certificate["scheme"]["name"]
        hi = "(no upper end)" if self.upper is None else f"<= {_up(self.upper)}"
        band = f", band of {len(self.band)} pieces" if self.band is not None else ""
        band += f", exactly {self.exact}" if self.exact else ""
        return f"<Regularity {name}, l = {self.smoothness}: {_down(self.lower)} <= Hölder {hi}{band}; path={self.path!r}>"


@dataclass(repr=False)
class Report:
    """A report on one scheme (``prover report``): its Markdown and LaTeX, the PNG plots by
    file name, every certificate it cites (each checked), the ``C^k`` answers
    (``decisions``, k = 0..max_smoothness), the certified Hölder band (None when nothing
    was certified: ``regularity_note`` says why), and ``path`` of the ``.md`` (None in memory)."""

    markdown: str
    latex: str
    plots: dict[str, bytes]
    certificates: list[Certificate]
    decisions: list[Certificate]
    regularity: Regularity | None = None
    notes: list[str] = field(default_factory=list)
    regularity_note: str | None = None
    path: str | None = None

    def _repr_markdown_(self) -> str:
        """The report's Markdown with its plots inline (data URIs instead of file names)."""
        text = self.markdown
        for name, png in self.plots.items():
            uri = "data:image/png;base64," + base64.b64encode(png).decode("ascii")
            text = text.replace(f"]({name})", f"]({uri})")
        return text

    def _repr_latex_(self) -> str:
        return self.latex

    def _repr_png_(self) -> bytes | None:
        """The first plot (the C^k answers along the parameter)."""
        return next(iter(self.plots.values()), None)

    def __repr__(self) -> str:
        name = self.certificates[0]["scheme"]["name"] if self.certificates else "?"
        return (f"<Report {name}: {len(self.certificates)} certificates, plots {list(self.plots)}; "
                f"path={self.path!r}>")


@dataclass(repr=False)
class Rendered:
    """A checked certificate's documents (``prover render``): ``documents`` ``{"md": ..., "tex": ...}``
    (those asked for that the format has) and the files written (``paths``; empty in memory)."""

    certificate: Certificate
    documents: dict[str, str]
    paths: list[str] = field(default_factory=list)

    @property
    def markdown(self) -> str | None:
        return self.documents.get("md")

    @property
    def latex(self) -> str | None:
        return self.documents.get("tex")

    def _repr_markdown_(self) -> str | None:
        return self.markdown

    def _repr_latex_(self) -> str | None:
        return self.latex

    def __repr__(self) -> str:
        return f"<Rendered {self.certificate.kind}: {sorted(self.documents)}; paths={self.paths!r}>"


def _certificate(cert: dict, path: str, keep: bool, stopped: str | None = None) -> Certificate:
    return Certificate(cert, documents=_documents(path), path=path if keep else None, stopped=stopped)


# -- the commands ----------------------------------------------------------------------

def certify(scheme, smoothness: int, steps: int, *, max_steps: bool = False, diff: int | None = None, sets=(),
            param_range=None, out=None, time_limit=None, executor=None) -> Certificate:
    """``prover certify``: the exact Cˡ region by DGL88's L-step norms (Theorem 3.4) with
    ``steps`` = L (``max_steps=True``: the union over 1..L), two-sided (refuted and
    undecided pieces too).  ``scheme`` may also be a loaded
    :class:`~prover.input.spec.SchemeSpec` (``sets`` are then ignored).  ``executor`` (any
    :class:`concurrent.futures.Executor`, e.g. a ``ProcessPoolExecutor``) bounds the covered
    rows in parallel (``--jobs``); the certificate does not change.

    >>> c = certify("four-point", 0, 2)            # doctest: +SKIP
    >>> c.proved[0].upper.latex()                  # doctest: +SKIP
    '\\\\frac{-1 + \\\\sqrt{17}}{8}'
    """
    from prover.input.spec import SchemeSpec
    from prover.workflows import certify as wf
    from prover.workflows.common import check_residues, fmpq_range, require_parameter

    name = "--max-steps" if max_steps else "--steps"
    options = wf.CertifyOptions("", _integer("--smoothness", smoothness), _steps(name, steps),
                                max_steps=bool(max_steps), diff=None if diff is None else _integer("--diff", diff, 1),
                                sets=_sets(sets), param_range=_param_range(param_range),
                                time_limit=_seconds(time_limit))
    if isinstance(scheme, SchemeSpec):
        spec = scheme
        check_residues(name, options.steps, spec.scheme.arity)
        require_parameter(spec, options.param_range)
        fmpq_range(options.param_range)
    else:
        options = dataclasses.replace(options, scheme=_scheme(scheme))
        spec = wf.load(options)
    with _directory(out) as directory:
        res = wf.run_certify(dataclasses.replace(options, out=directory), spec=spec, executor=executor)
        return _certificate(res.cert, res.path, out is not None, res.stopped)


def decide(scheme, smoothness: int, *, sets=(), param_range=None, gap=DEFAULT_GAP, max_length: int | None = None,
           steps: int = 4, window=None, area_gap=None, out=None, time_limit=None, executor=None,
           max_boxes: int | None = None) -> Certificate:
    """``prover decide``: the two-sided Cˡ answer, L-step norms (L = 1..``steps``), spectral
    radii of products of length <= ``max_length`` (default 6; m-ary: the largest K with
    m^K <= 2^6) that refute, invariant polytopes that prove, until every undecided piece is
    shorter than ``gap`` or ``time_limit`` seconds have passed (``stopped`` then says so);
    ``gap = 0`` (or ``"exact"``): then invariant polytopes on the curve of the leading eigenvalue
    close the pieces next to the ends (``JSR(w) = μ(w)`` exactly).

    A scheme with two free parameters and no ``sets`` gives its ``prover-variety-certificate``
    (C^l only on a curve, at a point, or nowhere), with the decision there as ``linked``:

    >>> c = decide("corner-cutting", 1)            # doctest: +SKIP
    >>> c["claim"]["curve"]["polynomial"], c.linked.proved   # doctest: +SKIP
    ('a - b - 1/2', [Interval(lower=0, upper=1/2)])

    Where the sum rules hold on the whole plane (corner cutting C⁰) it gives the
    ``prover-region-certificate`` of a window covered by boxes: ``window`` as ``--window``
    (``["a=0,2", "b=-1,1"]`` or ``"a=0,2,b=-1,1"``), ``area_gap`` as ``--area-gap`` (default 1/100).
    """
    from prover.workflows import decide as wf
    from prover.workflows import decide_curve

    options = wf.DecideOptions(_scheme(scheme), _integer("--smoothness", smoothness), sets=_sets(sets),
                               param_range=_param_range(param_range), gap=_gap(gap),
                               max_length=None if max_length is None else _integer("--max-length", max_length, 1),
                               steps=_steps("--steps", steps), time_limit=_seconds(time_limit))
    keep = out is not None
    plane = decide_curve.plane_spec(options)
    region = plane is not None and decide_curve.holds_identically(plane, options.smoothness)
    if (window is not None or area_gap is not None or max_boxes is not None) and not region:
        raise InputError("--window and --area-gap are for two free parameters where the sum rules hold on the "
                         "whole plane (e.g. prover decide corner-cutting --smoothness 0)")
    with _directory(out) as directory:
        if region:
            from prover.workflows import decide_region

            windows = [window] if isinstance(window, str) else list(window or [])
            res = decide_region.run_decide_region(
                plane, options.smoothness, windows,
                area_gap=decide_region.DEFAULT_AREA_GAP if area_gap is None else _positive("--area-gap", area_gap),
                out=directory, time_limit=options.time_limit,
                max_boxes=None if max_boxes is None else _integer("--max-boxes", max_boxes, 1), executor=executor)
            return _certificate(res.cert, res.path, keep, res.stopped)
        if plane is not None:
            res = decide_curve.run_decide_on_curve(dataclasses.replace(options, out=directory), plane,
                                                   executor=executor)
            on = res.on_curve
            cert = _certificate(res.cert, res.path, keep)
            cert.linked = None if on is None else _certificate(on.cert, on.path, keep, on.stopped)
            return cert
        res = wf.run_decide(dataclasses.replace(options, out=directory), executor=executor)
        return _certificate(res.cert, res.path, keep, res.stopped)


def regularity(scheme, *, sets=(), smoothness: int | None = None, tolerance=DEFAULT_TOLERANCE, param_range=None,
               points: int = 9, plot: bool | str = False, out=None, time_limit=None, exact: bool = False) -> Regularity:
    """``prover regularity``: a certified bracket of the Hölder regularity at a value (a
    scheme without free parameter, or fixed with ``sets``), narrowed to width ``tolerance``;
    with ``param_range`` a band over ``points`` pieces (the smoothness ``l`` chosen per piece
    unless ``smoothness`` is given); ``time_limit`` seconds bound the search.  ``plot``: True draws the band next
    to the float bracket (kept in memory, :attr:`Regularity.png`), a ``.png`` path also
    writes it there (``--plot``).  ``exact`` (with ``param_range``, ``--exact``): the exact regularity as a
    function of the parameter on the pieces where a curve polytope closes, brackets elsewhere.  Nothing certified
    raises :class:`~prover.errors.Undecided`."""
    from prover.workflows import regularity as wf
    from prover.workflows.common import check_plot_path

    prange = _param_range(param_range)
    if plot and prange is None:
        raise InputError("--plot draws a band: give --param-range LO,HI")
    plot_path = check_plot_path(os.fspath(plot)) if isinstance(plot, (str, os.PathLike)) else None
    options = wf.RegularityOptions(_scheme(scheme), _sets(sets),
                                   None if smoothness is None else _integer("--smoothness", smoothness),
                                   _positive("--tolerance", tolerance), prange, _integer("--points", points, 1),
                                   time_limit=_seconds(time_limit), exact=bool(exact))
    with _directory(out) as directory, tempfile.TemporaryDirectory(prefix="prover-plot-") as scratch:
        if plot and plot_path is None:
            plot_path = os.path.join(scratch, "regularity.png")
        res = wf.run_regularity(dataclasses.replace(options, out=directory, plot=plot_path))
        return _regularity(res, res.path, out is not None, keep_plot=isinstance(plot, (str, os.PathLike)))


def _fraction(q) -> Fraction | None:
    return None if q is None else Fraction(str(q))


@dataclass(repr=False)
class JointSpectralRadius:
    """The certified joint spectral radius of a rational family (``prover jsr``): ``lower`` and ``upper``
    (decimals rounded outward, as Fractions), ``exact`` the closed form (``"3*sqrt(2)"``) or the minimal
    polynomial with its isolating interval when the checker verified an exact value, else None (then
    ``why_not_exact`` says what the search found); ``product`` the product's word."""

    lower: Fraction
    upper: Fraction
    exact: str | None
    product: str
    certificate: Certificate
    why_not_exact: str | None = None

    @property
    def path(self) -> str | None:
        return self.certificate.path

    def __repr__(self) -> str:
        what = f"exactly {self.exact}" if self.exact else f"in [{self.lower}, {self.upper}]"
        return f"<JointSpectralRadius {what}, product P({self.product}); path={self.path!r}>"


def jsr(matrices, *, max_length: int = 13, out=None, time_limit=None) -> JointSpectralRadius:
    """``prover jsr``: ``matrices`` is a TOML file's path or a list of square matrices whose entries are
    integers, Fractions or strings of the scheme files' grammar (``"3/5"``); exact over ``Q(μ)`` where a
    dominant product's polytope closes, else a certified bracket.  Nothing found raises
    :class:`~prover.errors.Undecided`."""
    from prover.render.jsr import jsr_json
    from prover.workflows.jsr import JsrOptions, run_jsr

    with _directory(out) as directory, tempfile.TemporaryDirectory(prefix="prover-jsr-") as scratch:
        if isinstance(matrices, (str, os.PathLike)):
            path = os.fspath(matrices)
        else:
            if not isinstance(matrices, (list, tuple)):
                raise InputError("jsr: give a TOML file's path or a list of square matrices")
            rows = [[[f'"{x}"' if isinstance(x, (Fraction, str)) and not isinstance(x, bool) else
                      (str(x) if isinstance(x, int) and not isinstance(x, bool) else "?") for x in r] for r in m]
                    for m in matrices]
            if any(x == "?" or '"' in x[1:-1] for m in rows for r in m for x in r):
                raise InputError("jsr: an entry is an int, a Fraction or a string such as '3/5'")
            path = os.path.join(scratch, "family.toml")
            with open(path, "w", encoding="utf-8") as fh:
                fh.write('name = "family"\nmatrices = [' + ", ".join(
                    "[" + ", ".join("[" + ", ".join(r) + "]" for r in m) + "]" for m in rows) + "]\n")
        res = run_jsr(JsrOptions(path, _integer("--max-length", max_length, 1), directory, _seconds(time_limit)))
        j = jsr_json(res)
        return JointSpectralRadius(Fraction(j["lower"]), Fraction(j["upper"]), j["exact"], j["product"],
                                   _certificate(res.cert, res.path, out is not None), j["why_not_exact"])


def _regularity(res, path: str, keep: bool, keep_plot: bool = False) -> Regularity:
    png = _read_bytes(res.plot) if res.plot else None
    band = None if res.band is None else [(_fraction(p.a), _fraction(p.b), _fraction(p.lower), _fraction(p.upper))
                                          for p in res.band]
    from prover.render.regularity import exact_form
    exact = exact_form(res.cert) if band is None else None
    return Regularity(res.smoothness, _fraction(res.lower), _fraction(res.upper), _certificate(res.cert, path, keep),
                      band, png, res.plot if keep_plot else None, exact[1] if exact else None)


def report(scheme, *, sets=(), param_range=None, max_smoothness: int = 2, gap=DEFAULT_GAP, max_length: int = 2,
           steps: int = 4, time_limit=None, out=None) -> Report:
    """``prover report``: the Cˡ answers for l = 0..``max_smoothness`` (``decide``, products of
    length <= ``max_length``), the properties certificate, the certified Hölder band and the
    numerical pictures, every certificate checked before the report is written; a scheme
    with a free parameter needs ``param_range``.  ``time_limit`` bounds the decisions."""
    from prover.check.limits import MAX_PRODUCT_LENGTH, MAX_SMOOTHNESS
    from prover.workflows import report as wf
    from prover.workflows.common import at_most

    k = at_most("--max-smoothness", _integer("--max-smoothness", max_smoothness), MAX_SMOOTHNESS, "MAX_SMOOTHNESS")
    length = _integer("--max-length", max_length, 1)
    at_most("--max-length", length, MAX_PRODUCT_LENGTH, "MAX_PRODUCT_LENGTH", f" (2^{length} products)")
    options = wf.ReportOptions(_scheme(scheme), _sets(sets), _param_range(param_range), k, _positive("--gap", gap),
                               length, _steps("--steps", steps), _seconds(time_limit))
    with _directory(out) as directory:
        target = directory if out is not None else os.path.join(directory, "report")
        res = wf.run_report(dataclasses.replace(options, out=target))
        keep = out is not None
        certificates = [_certificate(_read_json(p), p, keep) for p in res.certificates]
        for c, d in zip(certificates, res.decisions):
            c.stopped = d.stopped
        band = None
        if res.regularity is not None:
            path = os.path.join(target, os.path.basename(res.regularity.path))
            band = _regularity(res.regularity, path, keep)
        with open(res.report, encoding="utf-8") as fh:
            md = fh.read()
        with open(res.report[:-len(".md")] + ".tex", encoding="utf-8") as fh:
            tex = fh.read()
        plots = {os.path.basename(p): _read_bytes(p) for p in res.plots}
        return Report(md, tex, plots, certificates, certificates[:len(res.decisions)], band, list(res.notes),
                      res.regularity_note, res.report if keep else None)


_FORMAT = re.compile(r"^(md|tex|both)$")


def render(certificate, *, format: str | None = None, out=None) -> Rendered:
    """``prover render``: check a certificate (its JSON file, or a certificate dict such as a
    :class:`Certificate`) with the independent checker and lay it out as Markdown and/or
    LaTeX (``format``: ``"md"``, ``"tex"``, ``"both"``; default: the documents its format
    has).  ``out``: write the documents into that directory under the file's stem
    (``prover render FILE --out DIR``); a dict is rendered in memory only."""
    from prover.workflows import render as wf

    if format is not None and not (isinstance(format, str) and _FORMAT.match(format)):
        raise InputError(f"argument --format: invalid choice: {format!r} (choose from 'md', 'tex', 'both')")
    formats = wf.FORMATS if format in (None, "both") else (format,)
    explicit = format in wf.FORMATS
    if isinstance(certificate, Mapping):
        if out is not None:
            raise InputError("render: out= needs the certificate's JSON file (a certificate dict is rendered "
                             "in memory)")
        cert = dict(certificate)
        texts = wf.render_certificate(cert, formats, explicit, name="the dict")
        return Rendered(Certificate(cert, documents=texts), texts)
    path = _scheme_file(certificate)
    with _directory(out) as directory:
        paths = wf.render_file(wf.RenderOptions(path, formats, explicit, directory))
        texts = {}
        for p in paths:
            with open(p, encoding="utf-8") as fh:
                texts[p.rsplit(".", 1)[1]] = fh.read()
        cert = _read_json(path)
        return Rendered(Certificate(cert, documents=texts, path=path), texts, paths if out is not None else [])


def _scheme_file(value) -> str:
    if isinstance(value, (str, os.PathLike)):
        return os.fspath(value)
    raise InputError(f"render: a certificate is a JSON file or a certificate dict, not {value!r}")
