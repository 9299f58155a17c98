"""The numbers of a certificate as a reader sees them: closed forms, decimals,
intervals and pieces in math.

Every number shown is derived from the two fields of a certificate's number
object that the checker verifies, ``minpoly`` and ``isolating`` (the one real
root of the minimal polynomial in the interval): its closed form is
:meth:`prover.exact.algebraic.RealAlgebraic.latex` of that root (degree <= 2),
its decimal is computed from it.  The certificate's ``latex`` and ``decimal``
strings are never shown.  A number of degree > 2 appears in formulas as a
symbol ``\\rho_{k}`` defined in the document by its polynomial and interval.
Comparisons between numbers (which breakpoint a binding endpoint is, in which
claim interval a contribution lies) are exact.
"""

from __future__ import annotations

import re
from decimal import ROUND_CEILING, ROUND_FLOOR, ROUND_HALF_EVEN, Decimal, InvalidOperation
from fractions import Fraction

from flint import fmpq, fmpz_poly

from prover.errors import CheckFailure
from prover.exact.algebraic import RealAlgebraic, canonical_interval
from prover.render.expr import poly_latex, rational_latex
from prover.render.style import Style

__all__ = ["algebraic", "decimal_of", "short_decimal", "bound_decimal", "Numbers", "merge_pieces", "is_point", "same_number"]

_CACHE: dict = {}  # (minpoly, lo, hi) -> RealAlgebraic
_DECIMALS: dict = {}  # (minpoly, lo, hi) -> 17 digits


def _key(e: dict) -> tuple:
    try:
        mp = tuple(int(c) for c in e["minpoly"])
        lo, hi = (Fraction(str(q)) for q in e["isolating"])
    except (KeyError, TypeError, ValueError, ZeroDivisionError) as exc:
        raise CheckFailure(f"render: not a number object: {e!r}") from exc
    return mp, lo, hi


def algebraic(e: dict) -> RealAlgebraic:
    """The number of a certificate's number object, from ``minpoly`` and ``isolating``.

    The checker has verified that the interval holds exactly one root of the
    irreducible polynomial; a malformed object is a :class:`CheckFailure`.
    """
    key = _key(e)
    if key not in _CACHE:
        mp, lo, hi = key
        if len(mp) < 2 or mp[-1] <= 0 or lo > hi:
            raise CheckFailure(f"render: not a number object: {e!r}")
        p = fmpz_poly(list(mp))
        flo, fhi = fmpq(lo.numerator, lo.denominator), fmpq(hi.numerator, hi.denominator)
        if p.degree() == 1 and (lo != hi or p(flo) != 0):
            raise CheckFailure(f"render: {e['isolating']} is not the rational root of {list(mp)}")
        _CACHE[key] = RealAlgebraic(p, flo, fhi)
    return _CACHE[key]


def decimal_of(e: dict) -> str:
    """The number's 17 significant digits, computed from ``minpoly`` and ``isolating``."""
    key = _key(e)
    if key not in _DECIMALS:
        _DECIMALS[key] = algebraic(e).copy().decimal(17)
    return _DECIMALS[key]


def _dec(e: dict) -> Decimal:
    return Decimal(decimal_of(e))


def short_decimal(text, digits: int = 6) -> str:
    """``"-0.44782196186948000"`` -> ``"-0.447822"`` (6 significant digits)."""
    try:
        d = Decimal(str(text))
    except InvalidOperation:
        return str(text)
    if d == 0:
        return "0"
    out = format(d, f".{digits}g")
    exp = None
    if "e" in out or "E" in out:
        out, exp = re.split(r"[eE]", out)
    if "." in out:
        out = out.rstrip("0").rstrip(".")
    return out if exp is None else f"{out}e{int(exp)}"


_ROUNDING = {"down": ROUND_FLOOR, "up": ROUND_CEILING, "nearest": ROUND_HALF_EVEN}


def bound_decimal(text, side: str, places: int | None = None, significant: int | None = None) -> str:
    """A decimal of a certificate (a bound the checker verified, e.g. ``"158356e-5"``), re-derived
    for display: read exactly, rounded outward (``side`` ``"down"`` for a lower bound, ``"up"`` for an
    upper bound, ``"nearest"`` for an estimate) to ``places`` digits after the point (kept, e.g.
    ``2.000000``) or to ``significant`` digits (trailing zeros dropped), and written in plain
    fixed-point notation: the file's own spelling is never shown."""
    try:
        d = Decimal(str(text).strip())
    except InvalidOperation:
        raise CheckFailure(f"render: {str(text)[:40]!r} is not a decimal") from None
    if not d.is_finite():
        raise CheckFailure(f"render: {str(text)[:40]!r} is not a finite decimal")
    rounding = _ROUNDING[side]
    if places is not None:
        q = d.quantize(Decimal(1).scaleb(-places), rounding=rounding)
        out = format(q, "f")
    else:
        exp = (d.adjusted() if d else 0) - ((significant or 6) - 1)
        q = d.quantize(Decimal(1).scaleb(exp), rounding=rounding)
        out = format(q, "f")
        if "." in out:
            out = out.rstrip("0").rstrip(".")
    return out[1:] if re.fullmatch(r"-0(\.0+)?", out) else out  # never "-0.000000"


def _rational_short(q) -> str:
    q = Fraction(str(q))
    return short_decimal(str(Decimal(q.numerator) / Decimal(q.denominator)))


def same_number(a: dict, b: dict) -> bool:
    """Whether two number objects are the same real number (decided exactly)."""
    return algebraic(a).compare(algebraic(b)) == 0


def find_breakpoint(bps: list, e: dict) -> int | None:
    """Index of the breakpoint equal to ``e``, or None."""
    return next((k for k, b in enumerate(bps) if same_number(b, e)), None)


def _piece(p: dict) -> dict:
    """A claim interval, a proved point or a PIECE as one shape (open ends unless marked closed)."""
    lo, hi = p.get("lower"), p.get("upper")
    return {"lower": lo, "upper": hi,
            "lower_closed": bool(p.get("lower_closed")) and lo is not None,
            "upper_closed": bool(p.get("upper_closed")) and hi is not None}


def is_point(p: dict) -> bool:
    lo, hi = p.get("lower"), p.get("upper")
    return (lo is not None and hi is not None and bool(p.get("lower_closed")) and bool(p.get("upper_closed"))
            and same_number(lo, hi))


_NEG_INF = Decimal("-Infinity")


def merge_pieces(pieces: list[dict]) -> list[dict]:
    """Pieces sorted and joined where they touch at a covered end (presentation only)."""
    def key(p):
        lo = p.get("lower")
        return (_NEG_INF if lo is None else _dec(lo), 0 if p.get("lower_closed") else 1)
    out: list[dict] = []
    for p in sorted((_piece(p) for p in pieces), key=key):
        if out:
            cur = out[-1]
            a, b = cur["upper"], p["lower"]
            if a is not None and b is not None and same_number(a, b) and (cur["upper_closed"] or p["lower_closed"]):
                cur["upper"], cur["upper_closed"] = p["upper"], p["upper_closed"]
                continue
        out.append(dict(p))
    return out


def _is_rational_end(e: dict, q) -> bool:
    """Whether the number ``e`` is the rational ``q`` (a parameter-range end)."""
    x = algebraic(e)
    q = Fraction(str(q))
    return x.is_rational() and x.rational() == fmpq(q.numerator, q.denominator)


def _breakable(digits: str) -> str:
    """A long integer with break points every 12 digits (LaTeX math)."""
    return "\\allowbreak{}".join(digits[i:i + 12] for i in range(0, len(digits), 12))


class Numbers:
    """Typesets the numbers of one document and keeps its symbols ``\\rho_{k}`` for the
    numbers without a closed form, numbered as they first appear."""

    def __init__(self, st: Style, var: str | None, prange, sym: str):
        self.st = st
        self.var = var
        self.prange = prange
        self.sym = sym
        self.symbols: dict = {}

    # one number ---------------------------------------------------------------
    def closed(self, e: dict) -> str | None:
        """The closed form (degree <= 2) as LaTeX math, or None."""
        x = algebraic(e)
        return x.latex() if x.degree <= 2 else None

    def num(self, e: dict) -> str:
        """A number inside a formula: its closed form, or a symbol ``\\rho_{k}``
        defined in the list of numbers (:meth:`definitions`) when it has none."""
        closed = self.closed(e)
        if closed is not None:
            return closed
        x = algebraic(e)
        key = (tuple(int(c) for c in x.minpoly.coeffs()), *canonical_interval(x))
        if key not in self.symbols:
            self.symbols[key] = (len(self.symbols) + 1, e)
        return f"{self.sym}_{{{self.symbols[key][0]}}}"

    def root_of(self, e: dict) -> tuple[str, str]:
        """``(minimal polynomial, isolating interval)`` as math; in LaTeX a long integer may
        break every 12 digits (a line breaks at the signs between terms anyway)."""
        poly = poly_latex(list(e["minpoly"]), "x", descending=True)
        iso = "[" + ", ".join(rational_latex(q) for q in e["isolating"]) + "]"
        if self.st.kind == "tex":
            poly, iso = (re.sub(r"\d{13,}", lambda m: _breakable(m.group(0)), x) for x in (poly, iso))
        return poly, iso

    def definitions(self) -> list[dict]:
        out = []
        for k, e in sorted(self.symbols.values(), key=lambda x: x[0]):
            poly, iso = self.root_of(e)
            out.append({"symbol": self.st.m(f"{self.sym}_{{{k}}}"),
                        "definition": (self.st.m(f"{self.sym}_{{{k}}}") + ": the real root of "
                                       + self.st.m(poly) + " in " + self.st.m(iso)),
                        "decimal": decimal_of(e)})
        return out

    def table(self, e: dict) -> str:
        """A number for a table: its closed form, or "root of P in [lo, hi]"."""
        closed = self.closed(e)
        if closed is not None:
            return closed
        poly, iso = self.root_of(e)
        return "\\text{root of } " + poly + " \\text{ in } " + iso

    def item(self, e: dict) -> dict:
        d = decimal_of(e)
        return {"math": self.st.m(self.table(e)), "decimal": d, "short": short_decimal(d)}

    def short(self, e: dict) -> str:
        return short_decimal(decimal_of(e))

    def at(self, e: dict) -> str:
        """``w = x`` as raw math."""
        return f"{self.var or 'x'} = {self.num(e)}"

    # intervals ----------------------------------------------------------------
    def between_raw(self, lo, hi) -> str:
        v = self.var or "x"
        if lo is None and hi is None:
            return f"-\\infty < {v} < \\infty"
        if lo is None:
            return f"{v} < {hi}"
        if hi is None:
            return f"{lo} < {v}"
        return f"{lo} < {v} < {hi}"

    def interval_raw(self, iv) -> str:
        """``lo < w < hi`` (raw math; the Style turns < into \\lt for Markdown)."""
        lo, hi = iv.get("lower"), iv.get("upper")
        return self.between_raw(None if lo is None else self.num(lo), None if hi is None else self.num(hi))

    def interval_decimals(self, iv) -> str:
        lo, hi = iv.get("lower"), iv.get("upper")
        los = "-" + self.st.infinity if lo is None else decimal_of(lo)
        his = self.st.infinity if hi is None else decimal_of(hi)
        if self.st.kind == "md":
            return f"({los}, {his})"
        return f"$({los}, {his})$"

    def region_items(self, region) -> list[dict]:
        return [{"math": self.st.m(self.interval_raw(iv)), "display": self.st.dm(self.interval_raw(iv)),
                 "decimals": self.interval_decimals(iv)} for iv in region]

    def range_bounds(self):
        if self.prange:
            return self.prange[0], self.prange[1]
        return None, None

    def cell_interval(self, bps, k: int) -> str:
        """Cell ``k`` between breakpoints, by short decimals."""
        lo_r, hi_r = self.range_bounds()
        if k == 0:
            lo = None if lo_r is None else _rational_short(lo_r)
        else:
            lo = self.short(bps[k - 1])
        if k == len(bps):
            hi = None if hi_r is None else _rational_short(hi_r)
        else:
            hi = self.short(bps[k])
        if self.st.kind == "md":
            return "(" + ("-∞" if lo is None else lo) + ", " + ("∞" if hi is None else hi) + ")"
        return "$(" + ("-\\infty" if lo is None else lo) + ", " + ("\\infty" if hi is None else hi) + ")$"

    def cell_bounds_raw(self, bps, k: int, labels: bool = False) -> tuple[str | None, str | None]:
        """The ends of cell ``k`` as math (``labels``: as ``b_{j}``, the breakpoint labels)."""
        lo_r, hi_r = self.range_bounds()

        def bp(j):
            return f"b_{{{j + 1}}}" if labels else self.num(bps[j])
        lo = (rational_latex(lo_r) if lo_r is not None else None) if k == 0 else bp(k - 1)
        hi = (rational_latex(hi_r) if hi_r is not None else None) if k == len(bps) else bp(k)
        return lo, hi

    # pieces of the two-sided answer ----------------------------------------------
    def piece_raw(self, p: dict, with_var: bool = True) -> str:
        """A piece in interval notation, brackets showing closedness: ``w \\in (-\\infty, \\frac{1}{2}]``;
        a single point as ``w = x`` (as a set, ``\\lbrace x \\rbrace``)."""
        v = self.var or "x"
        p = _piece(p)
        lo, hi = p["lower"], p["upper"]
        if is_point(p):
            return f"{v} = {self.num(lo)}" if with_var else f"\\lbrace {self.num(lo)} \\rbrace"
        body = (("[" if p["lower_closed"] else "(") + ("-\\infty" if lo is None else self.num(lo)) + ", "
                + ("\\infty" if hi is None else self.num(hi)) + ("]" if p["upper_closed"] else ")"))
        return f"{v} \\in {body}" if with_var else body

    def piece_decimals(self, p: dict) -> str | None:
        """The piece by short decimals, when one of its ends has no rational value."""
        p = _piece(p)
        ends = [e for e in (p["lower"], p["upper"]) if e is not None]
        if is_point(p) or all(algebraic(e).is_rational() for e in ends):
            return None
        lo = "-" + self.st.infinity if p["lower"] is None else self.short(p["lower"])
        hi = self.st.infinity if p["upper"] is None else self.short(p["upper"])
        text = ("[" if p["lower_closed"] else "(") + f"{lo}, {hi}" + ("]" if p["upper_closed"] else ")")
        return self.st.text(text) if self.st.kind == "md" else "$" + text + "$"

    def covers_range(self, merged: list[dict]) -> bool:
        """Whether merged pieces are the whole range (the line, or the open ``param_range``)."""
        if len(merged) != 1:
            return False
        p = merged[0]
        lo_r, hi_r = self.range_bounds()
        if lo_r is None:
            lo_ok = p["lower"] is None
        else:
            lo_ok = p["lower"] is not None and not p["lower_closed"] and _is_rational_end(p["lower"], lo_r)
        if hi_r is None:
            hi_ok = p["upper"] is None
        else:
            hi_ok = p["upper"] is not None and not p["upper_closed"] and _is_rational_end(p["upper"], hi_r)
        return lo_ok and hi_ok

    def set_summary(self, pieces: list[dict]) -> str:
        """``on (a, b] \\cup [c, \\infty)``, ``for every w`` or ``nowhere``."""
        merged = merge_pieces(pieces)
        if not merged:
            return "nowhere"
        if self.covers_range(merged):
            return "for every " + self.st.m(self.var or "x") + (" in the range" if self.prange else "")
        intervals = [p for p in merged if not is_point(p)]
        points = [p for p in merged if is_point(p)]
        parts = []
        if intervals:
            parts.append("on " + self.st.m(" \\cup ".join(self.piece_raw(p, with_var=False) for p in intervals)))
        if points:
            parts.append("at " + self.st.m(f"{self.var or 'x'} = " + ", ".join(self.num(p["lower"]) for p in points)))
        return " and ".join(parts)

    def midpoint(self, iv) -> Decimal:
        """A decimal inside the open interval ``iv`` (presentation: which claim interval holds it)."""
        lo = _dec(iv["lower"]) if iv.get("lower") else None
        hi = _dec(iv["upper"]) if iv.get("upper") else None
        if lo is not None and hi is not None:
            return (lo + hi) / 2
        if lo is not None:
            return lo + 1
        if hi is not None:
            return hi - 1
        return Decimal(0)

    @staticmethod
    def holds(iv, x: Decimal) -> bool:
        lo = _dec(iv["lower"]) if iv.get("lower") else None
        hi = _dec(iv["upper"]) if iv.get("upper") else None
        return (lo is None or lo <= x) and (hi is None or x <= hi)
