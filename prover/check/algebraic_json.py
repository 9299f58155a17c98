"""Real algebraic numbers as certificates write them: ``{decimal, minpoly, isolating, latex}``.

:func:`alg_from_json` validates the minimal polynomial (primitive, positive leading
coefficient, irreducible by ``fmpz_poly.factor``) and the isolating interval (exactly
one root, counted exactly), checks the ``decimal`` to within one unit of its last digit, and
requires ``latex`` to be the checker's own canonical closed form (:func:`closed_form`):

* rationals: ``3``, ``-3``, ``\\frac{3}{8}``, ``-\\frac{3}{8}``;
* quadratic irrationals ``(c ± k√d)/den`` with ``d`` squarefree (``fmpz.factor``),
  ``+`` for the larger root, ``gcd(c, k, den) = 1``: ``\\frac{-1 + \\sqrt{17}}{8}``,
  ``-\\sqrt{2}``, ``\\frac{1 - 3\\sqrt{5}}{4}``;
* higher degree: ``\\text{the root of } <poly> \\text{ in } [lo, hi] \\approx <decimal>``
  with the coarsest dyadic isolating interval ``[k/2^j, (k+1)/2^j]`` (``j = 0, 1, ...``)
  and the number rounded to 10 significant digits (half-even).
"""

import math
from decimal import Decimal, localcontext

from flint import fmpq, fmpq_poly, fmpz, fmpz_poly

from prover.check.algebraic import Alg, cmp_q, count_roots
from prover.check.exact import decimal, fail, fraction, rational, short, within

_CHECKED = {}  # (minpoly, lo, hi, latex) already verified


def alg_from_json(e, where):
    """Validate an ``E`` object (minpoly, isolating interval, decimal, latex) into an :class:`Alg`."""
    if not isinstance(e, dict) or set(e) != {"decimal", "minpoly", "isolating", "latex"}:
        fail(where, f"not an algebraic number object {{decimal, minpoly, isolating, latex}}: {short(e)}")
    mp, iso, latex = e["minpoly"], e["isolating"], e["latex"]
    if not isinstance(mp, list) or len(mp) < 2 or any(type(c) is not int for c in mp):
        fail(f"{where}.minpoly", f"must be a list of at least two integers, got {short(mp)}")
    within(f"{where}.minpoly", "degree", len(mp) - 1, "MAX_MINPOLY_DEGREE")
    within(f"{where}.minpoly", "a coefficient of bit size", max(abs(c).bit_length() for c in mp),
           "MAX_MINPOLY_BITS")
    if not isinstance(iso, list) or len(iso) != 2:
        fail(f"{where}.isolating", f"must be [lo, hi], got {short(iso)}")
    lo, hi = rational(iso[0], f"{where}.isolating[0]"), rational(iso[1], f"{where}.isolating[1]")
    if not isinstance(latex, str) or not isinstance(e["decimal"], str):
        fail(where, "decimal and latex must be strings")
    key = (tuple(mp), lo, hi)
    if key not in _CHECKED:
        z = fmpz_poly(mp)
        if mp[-1] <= 0 or z.content() != 1:
            fail(f"{where}.minpoly", f"{mp} is not primitive with positive leading coefficient")
        factors = z.factor()[1]
        if z.degree() > 1 and (len(factors) != 1 or factors[0][1] != 1):
            fail(f"{where}.minpoly", f"{mp} is not irreducible")
        if lo > hi or count_roots(fmpq_poly(mp), lo, hi, True, True) != 1:
            fail(f"{where}.isolating", f"[{lo}, {hi}] does not contain exactly one root of minpoly {mp}")
        if z.degree() == 1 and lo != hi:
            fail(f"{where}.isolating", f"a rational number needs lo == hi, got [{lo}, {hi}]")
        _CHECKED[key] = closed_form(Alg(fmpq_poly(mp), lo, hi), mp, f"{where}.minpoly")
    if latex != _CHECKED[key]:
        fail(f"{where}.latex", f"{short(latex)} is not the closed form {_CHECKED[key]!r} of the number")
    a = Alg(fmpq_poly(mp), lo, hi, e["decimal"])
    d, unit, digits = decimal(e["decimal"], f"{where}.decimal")
    if d == 0 and a.q == 0:
        return a  # an exact zero needs no digits
    if digits < 15:
        fail(f"{where}.decimal", f"{e['decimal']!r} has fewer than 15 significant digits")
    if cmp_q(a, fmpq(d.numerator, d.denominator) - _q(unit)) < 0 or \
            cmp_q(a, fmpq(d.numerator, d.denominator) + _q(unit)) > 0:
        fail(f"{where}.decimal", f"{e['decimal']!r} is not within one unit of its last digit of the number")
    return a


def _q(f):
    return fmpq(f.numerator, f.denominator)


# ------------------------------------------------------------------ closed forms
def rational_latex(q):
    p, d = int(q.p), int(q.q)
    if d == 1:
        return str(p)
    return f"{'-' if p < 0 else ''}\\frac{{{abs(p)}}}{{{d}}}"


def closed_form(a, cs, where):
    """The canonical LaTeX of the number ``a``, root of the primitive ``cs`` (module docstring)."""
    if a.q is not None:
        return rational_latex(a.q)
    if len(cs) == 3:
        return _quadratic(a, cs, where)
    lo, hi = canonical_interval(a)
    return (f"\\text{{the root of }} {_poly_latex(cs)} \\text{{ in }} [{rational_latex(lo)}, {rational_latex(hi)}] "
            f"\\approx {_decimal10(a)}")


def _quadratic(a, cs, where):
    """``(c ± k sqrt d)/den`` for the root of ``c0 + b x + a2 x^2`` (``a2 > 0``)."""
    c0, b, a2 = cs
    disc = b * b - 4 * a2 * c0
    within(where, "a discriminant of bit size", disc.bit_length(), "MAX_DISCRIMINANT_BITS")
    k, d = 1, 1
    for p, e in fmpz(disc).factor():
        k, d = k * int(p) ** (int(e) // 2), d * int(p) ** (int(e) % 2)
    if cmp_q(a, fmpq(-b, 2 * a2)) < 0:  # the smaller root: (-b - k sqrt d) / (2 a2)
        k = -k
    g = math.gcd(-b, k, 2 * a2)
    c, k, den = -b // g, k // g, 2 * a2 // g
    root = f"\\sqrt{{{d}}}" if abs(k) == 1 else f"{abs(k)}\\sqrt{{{d}}}"
    num = (f"-{root}" if k < 0 else root) if c == 0 else f"{c} {'-' if k < 0 else '+'} {root}"
    return num if den == 1 else f"\\frac{{{num}}}{{{den}}}"


def _poly_latex(cs):
    """``4x^{2} + x - 1`` from ascending integer coefficients."""
    out = []
    for k in range(len(cs) - 1, -1, -1):
        c = cs[k]
        if c == 0:
            continue
        mon = "" if k == 0 else "x" if k == 1 else f"x^{{{k}}}"
        body = (str(abs(c)) if abs(c) != 1 or k == 0 else "") + mon
        out.append(body if not out and c > 0 else f"-{body}" if not out else f"{'-' if c < 0 else '+'} {body}")
    return " ".join(out)


def canonical_interval(a):
    """The coarsest dyadic ``[k/2^j, (k+1)/2^j]`` (``j = 0, 1, ...``) isolating the irrational ``a``.

    The cells of ``a`` are nested (``C_{j+1} ⊂ C_j``, ``a`` is never a dyadic end), so once
    ``C_j`` holds no other root neither does any finer one: the least such ``j`` is found by a
    search from a level near the given interval's width (doubling up, then bisecting down),
    with root counts at about ``2 log2 j`` levels instead of ``j``."""
    b = Alg(a.poly, a.lo, a.hi)
    cells = {}

    def cell(j):
        if j not in cells:
            s = fmpq(2) ** j
            while (b.lo * s).floor() != (b.hi * s).floor():
                b.refine()  # until [lo, hi] lies inside one dyadic cell of width 2^-j
            k = (b.lo * s).floor()
            cells[j] = (fmpq(k) / s, fmpq(k + 1) / s)
        return cells[j]

    def isolates(j):
        lo, hi = cell(j)
        return count_roots(a.poly, lo, hi, True, True) == 1

    width = a.hi - a.lo
    top = 0
    while width > 0 and fmpq(1, 2 ** top) > width:
        top += 1
    bottom = -1  # a level known not to isolate (-1: none)
    while not isolates(top):
        bottom, top = top, 2 * top + 1
    while top - bottom > 1:  # isolates(top); not isolates(bottom) (or bottom = -1)
        mid = (top + bottom) // 2
        if isolates(mid):
            top = mid
        else:
            bottom = mid
    return cell(top)


def _decimal10(a):
    """``a`` rounded to 10 significant digits as the prover prints it (half-even)."""
    b = Alg(a.poly, a.lo, a.hi)
    while True:
        x, y = _fraction_text(fraction(b.lo)), _fraction_text(fraction(b.hi))
        if x == y:
            return x
        b.refine()


def _fraction_text(x, digits=10):
    if x == 0:
        return "0." + "0" * (digits - 1)
    with localcontext() as ctx:
        ctx.prec = digits
        d = Decimal(x.numerator) / Decimal(x.denominator)
    adj = d.adjusted()
    if -8 <= adj < digits:
        return f"{d:.{digits - 1 - adj}f}"
    return f"{d:.{digits - 1}e}"
