"""Real algebraic numbers: exact root isolation, comparison and signs.

A :class:`RealAlgebraic` is a pair (minimal polynomial over Z, closed rational
isolating interval holding exactly that one real root).  python-flint's
``fmpz_poly.complex_roots`` (rigorous ball arithmetic) *proposes* isolating
intervals; every comparison is then decided exactly, by bisection with exact
rational sign evaluation.  No float decides anything here.

Examples
--------
>>> from flint import fmpz_poly
>>> r = real_roots(fmpz_poly([-1, 1, 4]))      # 4x^2 + x - 1
>>> [x.decimal(6) for x in r]
['-0.640388', '0.390388']
>>> r[1].latex()
'\\\\frac{-1 + \\\\sqrt{17}}{8}'
"""

from __future__ import annotations

import math
from decimal import Decimal, localcontext
from fractions import Fraction
from functools import lru_cache, total_ordering

from flint import arb, fmpq, fmpq_poly, fmpz, fmpz_poly


def primitive_z(p) -> fmpz_poly:
    """The primitive integer polynomial with positive leading coefficient
    having the same roots as the nonzero rational polynomial ``p``."""
    if isinstance(p, fmpq_poly):
        p = p.numer()
    cs = [int(c) for c in p.coeffs()]
    g = 0
    for c in cs:
        g = _gcd(g, c)
    if cs[-1] < 0:
        g = -g
    return fmpz_poly([c // g for c in cs])


def _gcd(a: int, b: int) -> int:
    while b:
        a, b = b, a % b
    return abs(a)


def _sign(x) -> int:
    return (x > 0) - (x < 0)


def _arb_to_fmpq(x: arb) -> fmpq:
    man, exp = x.man_exp()
    man, exp = int(man), int(exp)
    return fmpq(man * 2**exp) if exp >= 0 else fmpq(man, 2**-exp)


@total_ordering
class RealAlgebraic:
    """The unique root of an irreducible ``minpoly`` in ``[lo, hi]``.

    Construct through :func:`real_roots` or :meth:`from_rational`; the
    constructor trusts its arguments.
    """

    __slots__ = ("minpoly", "lo", "hi", "canonical")

    def __init__(self, minpoly: fmpz_poly, lo: fmpq, hi: fmpq):
        self.minpoly = minpoly
        self.lo = lo
        self.hi = hi
        self.canonical = None  # cache of canonical_interval

    @classmethod
    def from_rational(cls, q) -> "RealAlgebraic":
        q = fmpq(q) if not isinstance(q, fmpq) else q
        return cls(fmpz_poly([-int(q.p), int(q.q)]), q, q)

    @property
    def degree(self) -> int:
        return self.minpoly.degree()

    def is_rational(self) -> bool:
        return self.degree == 1

    def rational(self) -> fmpq:
        """The value, for a rational number."""
        assert self.is_rational()
        c0, c1 = self.minpoly.coeffs()
        return fmpq(-int(c0), int(c1))

    # -- refinement -----------------------------------------------------
    def bisect(self) -> None:
        """Halve the isolating interval (exactly)."""
        if self.lo == self.hi:
            return
        mid = (self.lo + self.hi) / 2
        s_mid = _sign(self.minpoly(mid))
        if s_mid == 0:
            self.lo = self.hi = mid
        elif s_mid == _sign(self.minpoly(self.lo)):
            self.lo = mid
        else:
            self.hi = mid

    def refine_to(self, width: fmpq) -> None:
        while self.hi - self.lo > width:
            self.bisect()

    # -- comparison -----------------------------------------------------
    def __eq__(self, other) -> bool:
        if not isinstance(other, RealAlgebraic):
            return NotImplemented
        return self.compare(other) == 0

    def __lt__(self, other: "RealAlgebraic") -> bool:
        return self.compare(other) < 0

    def __hash__(self):
        return hash(tuple(int(c) for c in self.minpoly.coeffs()))

    def compare(self, other: "RealAlgebraic") -> int:
        """-1, 0 or 1, decided exactly."""
        if self.is_rational() and other.is_rational():
            return _sign(self.rational() - other.rational())
        if self.minpoly == other.minpoly:
            # Same irreducible polynomial: equal iff the intervals share the root.
            lo, hi = max(self.lo, other.lo), min(self.hi, other.hi)
            if lo <= hi and _has_root_in_closed(self.minpoly, lo, hi):
                return 0
        while True:
            if self.hi < other.lo:
                return -1
            if other.hi < self.lo:
                return 1
            self.bisect()
            other.bisect()

    def compare_rational(self, q: fmpq) -> int:
        """Sign of ``self - q``, decided exactly."""
        if self.is_rational():
            return _sign(self.rational() - q)
        while True:
            if self.hi < q:
                return -1
            if q < self.lo:
                return 1
            if self.minpoly(q) == 0:  # impossible for degree >= 2; defensive
                return 0
            self.bisect()

    def sign_of(self, q: fmpq_poly) -> int:
        """Sign of the rational polynomial ``q`` at this number, exactly."""
        if q.is_zero():
            return 0
        if q.degree() <= 0:
            return _sign(q[0])
        if self.is_rational():
            return _sign(q(self.rational()))
        if q.degree() >= self.degree and (q % fmpq_poly(self.minpoly)).is_zero():
            return 0
        # q does not vanish here: refine until q has no root in the interval.
        qz = primitive_z(q)
        while qz(self.lo) == 0 or qz(self.hi) == 0 or _sturm_count(qz, self.lo, self.hi) > 0:
            for _ in range(4):
                self.bisect()
        return _sign(q(self.lo))

    # -- output ---------------------------------------------------------
    def decimal(self, digits: int = 17) -> str:
        """Decimal text with ``digits`` significant digits (last digit rounded)."""
        if self.is_rational():
            q = self.rational()
            return _fraction_text(Fraction(int(q.p), int(q.q)), digits)
        # Refine until the interval is far below the last digit's unit.
        while True:
            lo, hi = Fraction(int(self.lo.p), int(self.lo.q)), Fraction(int(self.hi.p), int(self.hi.q))
            a = _fraction_text(lo, digits)
            b = _fraction_text(hi, digits)
            if a == b:
                return a
            mag = max(abs(lo), abs(hi))
            if mag != 0 and (hi - lo) < mag * Fraction(1, 10 ** (digits + 6)):
                return _fraction_text((lo + hi) / 2, digits)
            for _ in range(8):
                self.bisect()

    def __float__(self) -> float:
        return float(self.decimal(20))

    def latex(self) -> str:
        return algebraic_latex(self)

    def __repr__(self) -> str:
        return f"RealAlgebraic({self.minpoly}, [{self.lo}, {self.hi}]) ≈ {self.decimal(8)}"

    def copy(self) -> "RealAlgebraic":
        return RealAlgebraic(self.minpoly, self.lo, self.hi)


def _has_root_in_closed(p: fmpz_poly, lo: fmpq, hi: fmpq) -> bool:
    """Whether the squarefree ``p`` has a root in ``[lo, hi]`` (exact)."""
    if p(lo) == 0 or p(hi) == 0:
        return True
    return _sturm_count(p, lo, hi) > 0


_STURM: dict[str, tuple] = {}


def _sturm_sequence(p: fmpz_poly) -> tuple:
    """The Sturm sequence of ``p`` (cached by its exact text), each term scaled by a positive
    rational to a primitive integer polynomial (the signs, all a Sturm count uses, are those of
    the rational remainders; the coefficients stay small: a primitive remainder sequence)."""
    key = str(p)
    seq = _STURM.get(key)
    if seq is None:
        if len(_STURM) > 50_000:
            _STURM.clear()
        q = fmpz_poly(p)
        chain = [q, q.derivative()]
        while not chain[-1].is_zero():
            r = -(fmpq_poly(chain[-2]) % fmpq_poly(chain[-1]))
            if r.is_zero():
                break
            n = r.numer()  # r = n / d with d > 0
            c = n.content()  # > 0
            chain.append(fmpz_poly([x // c for x in n.coeffs()]))
        seq = _STURM[key] = tuple(chain)
    return seq


def _sturm_count(p: fmpz_poly, lo: fmpq, hi: fmpq) -> int:
    """Number of distinct roots of ``p`` in ``(lo, hi]`` (Sturm)."""
    seq = _sturm_sequence(p)

    def changes(x):
        signs = [s for s in (_sign(f(x)) for f in seq) if s]
        return sum(1 for a, b in zip(signs, signs[1:]) if a != b)

    return changes(lo) - changes(hi)


def _fraction_text(x: Fraction, digits: int) -> str:
    """``x`` rounded to exactly ``digits`` significant digits (zeros kept)."""
    if x == 0:
        return "0." + "0" * (digits - 1)
    with localcontext() as ctx:
        ctx.prec = digits
        d = Decimal(x.numerator) / Decimal(x.denominator)
    adj = d.adjusted()
    if -8 <= adj < digits:
        return f"{d:.{digits - 1 - adj}f}"
    return f"{d:.{digits - 1}e}"


_FACTOR_ROOTS: dict[tuple, tuple] = {}
"""The sorted real roots of each irreducible factor met by :func:`_roots_cached` (by its
coefficients): :func:`canonical_interval` finds a root's neighbours here."""


@lru_cache(maxsize=4096)
def _roots_cached(coeffs: tuple) -> tuple:
    p = fmpz_poly(list(coeffs))
    out = []
    for fac, _mult in p.factor()[1]:
        fac = primitive_z(fac)
        if fac.degree() == 1:
            out.append(RealAlgebraic.from_rational(fmpq(-int(fac[0]), int(fac[1]))))
            continue
        out.extend(_irreducible_roots(fac))
    out.sort()
    return tuple(out)


def _irreducible_roots(fac: fmpz_poly) -> tuple:
    """The real roots of the primitive irreducible ``fac`` (degree >= 2), sorted (cached)."""
    key = tuple(int(c) for c in fac.coeffs())
    got = _FACTOR_ROOTS.get(key)
    if got is None:
        if len(_FACTOR_ROOTS) > 20_000:
            _FACTOR_ROOTS.clear()
        got = _FACTOR_ROOTS[key] = tuple(sorted(_isolate(fac)))
    return got


def _isolate(fac: fmpz_poly) -> list:
    out = []
    for root, _m in fac.complex_roots():
        if root.imag != 0:
            continue
        mid, rad = _arb_to_fmpq(root.real.mid()), _arb_to_fmpq(root.real.rad())
        lo, hi = mid - rad, mid + rad
        # flint's balls are rigorous and pairwise disjoint, so [lo, hi] isolates one
        # simple root of the irreducible factor; the sign change is a cheap exact
        # sanity check (the checker re-verifies every isolating interval anyway).
        if fac(lo) * fac(hi) >= 0:
            raise AssertionError(f"root isolation of {fac} failed")  # pragma: no cover
        out.append(RealAlgebraic(fac, lo, hi))
    return out


def real_roots(p) -> list[RealAlgebraic]:
    """The distinct real roots of a nonzero polynomial (fmpq_poly or fmpz_poly),
    sorted increasingly, each as a :class:`RealAlgebraic` with its minimal
    polynomial."""
    z = primitive_z(p)
    if z.degree() <= 0:
        return []
    return [r.copy() for r in _roots_cached(tuple(int(c) for c in z.coeffs()))]


def rational_between(a: RealAlgebraic | None, b: RealAlgebraic | None) -> fmpq:
    """A simple rational strictly between ``a < b`` (``None`` = infinity)."""
    if a is None and b is None:
        return fmpq(0)
    if a is None:
        b.refine_to(fmpq(1))
        return _simplest_below(b)
    if b is None:
        a.refine_to(fmpq(1))
        return _simplest_above(a)
    while not a.hi < b.lo:
        a.bisect()
        b.bisect()
    # a < a.hi <= b.lo < b (or the rational endpoints themselves).
    lo = a.rational() if a.is_rational() else a.hi
    hi = b.rational() if b.is_rational() else b.lo
    if lo == hi:  # a.hi == b.lo with both irrational: the point itself is strictly between
        return lo
    return simplest_rational_in(lo, hi)


def _simplest_below(b: RealAlgebraic) -> fmpq:
    x = fmpq(int(fmpz(b.lo.p) // fmpz(b.lo.q)) - 1)
    return x


def _simplest_above(a: RealAlgebraic) -> fmpq:
    return fmpq(int(fmpz(a.hi.p) // fmpz(a.hi.q)) + 1)


def simplest_rational_in(lo: fmpq, hi: fmpq) -> fmpq:
    """The simplest rational (least denominator, then least absolute value)
    in the open interval ``(lo, hi)``, ``lo < hi`` (Stern–Brocot descent)."""
    x = simplest_open(Fraction(int(lo.p), int(lo.q)), Fraction(int(hi.p), int(hi.q)))
    return fmpq(x.numerator, x.denominator)


def simplest_open(x: Fraction, y: Fraction) -> Fraction:
    if x < 0 < y:
        return Fraction(0)
    if y <= 0:
        return -simplest_open(-y, -x)
    f = math.floor(x)
    if f + 1 < y:
        return Fraction(f + 1)
    a, b = x - f, y - f  # 0 <= a < b <= 1
    inner = Fraction(math.floor(1 / b) + 1) if a == 0 else simplest_open(1 / b, 1 / a)
    return f + 1 / inner


def quadratic_form(x: RealAlgebraic) -> tuple[int, int, int, int]:
    """For a quadratic irrational: ``(c, k, d, den)`` with
    ``x = (c + k sqrt(d)) / den``, ``d`` squarefree, ``k != 0`` (sign included)."""
    c0, b, a = (int(v) for v in x.minpoly.coeffs())
    k, d = _split_square(b * b - 4 * a * c0)
    # roots (-b ± k sqrt d) / (2a) with a > 0: "+" is the larger root.
    if not _is_larger_root(x):
        k = -k
    num_c, den = -b, 2 * a
    g = _gcd(_gcd(num_c, abs(k)), den)
    return num_c // g, k // g, d, den // g


def algebraic_latex(x: RealAlgebraic) -> str:
    """Closed form for degree <= 2, else "the root of p in [lo, hi] ≈ …"."""
    if x.is_rational():
        return rational_latex(x.rational())
    if x.degree == 2:
        c, k, d, den = quadratic_form(x)
        root = f"\\sqrt{{{d}}}" if abs(k) == 1 else f"{abs(k)}\\sqrt{{{d}}}"
        num = (f"-{root}" if k < 0 else root) if c == 0 else f"{c} {'-' if k < 0 else '+'} {root}"
        return num if den == 1 else f"\\frac{{{num}}}{{{den}}}"
    poly = " ".join(_poly_terms(x.minpoly))
    lo, hi = canonical_interval(x)
    return (f"\\text{{the root of }} {poly} \\text{{ in }} [{rational_latex(lo)}, {rational_latex(hi)}] "
            f"\\approx {x.decimal(10)}")


def algebraic_text(x: RealAlgebraic) -> str:
    """Plain-text closed form: ``-3/8``, ``(-1 + sqrt(17))/8``, or
    ``root of 64x^3 + ... in [0, 1] (≈ 0.372)``."""
    if x.is_rational():
        return str(x.rational())
    if x.degree == 2:
        c, k, d, den = quadratic_form(x)
        root = f"sqrt({d})" if abs(k) == 1 else f"{abs(k)}*sqrt({d})"
        num = (f"-{root}" if k < 0 else root) if c == 0 else f"{c} {'-' if k < 0 else '+'} {root}"
        return num if den == 1 else f"({num})/{den}"
    poly = " ".join(_poly_terms(x.minpoly)).replace("{", "").replace("}", "")
    lo, hi = canonical_interval(x)
    return f"root of {poly} in [{lo}, {hi}] (≈ {x.decimal(10)})"


def _is_larger_root(x: RealAlgebraic) -> bool:
    c, b, a = (int(v) for v in x.minpoly.coeffs())
    # The vertex -b/(2a) separates the two roots.
    return x.compare_rational(fmpq(-b, 2 * a)) > 0


def _split_square(n: int) -> tuple[int, int]:
    """``n = k^2 d`` with ``d`` squarefree (n > 0)."""
    k, d = 1, 1
    for p, e in fmpz(n).factor() if n > 1 else []:
        p, e = int(p), int(e)
        k *= p ** (e // 2)
        d *= p ** (e % 2)
    return k, d


def rational_latex(q: fmpq) -> str:
    p, d = int(q.p), int(q.q)
    if d == 1:
        return str(p)
    sign = "-" if p < 0 else ""
    return f"{sign}\\frac{{{abs(p)}}}{{{d}}}"


def _poly_terms(p: fmpz_poly) -> list[str]:
    cs = [int(c) for c in p.coeffs()]
    out = []
    for k in range(len(cs) - 1, -1, -1):
        c = cs[k]
        if c == 0:
            continue
        mon = "" if k == 0 else ("x" if k == 1 else f"x^{{{k}}}")
        a = abs(c)
        body = (str(a) if (a != 1 or k == 0) else "") + mon
        sign = "-" if c < 0 else "+"
        out.append(body if not out and c > 0 else (f"-{body}" if not out else f"{sign} {body}"))
    return out


def canonical_interval(x: RealAlgebraic) -> tuple[fmpq, fmpq]:
    """A deterministic, short isolating interval of ``x``.

    The coarsest dyadic interval ``[k/2^j, (k+1)/2^j]`` holding ``x`` and no
    other root of its minimal polynomial; ``[x, x]`` for rationals.  It does
    not depend on how often ``x`` has been refined, so certificates are
    byte-identical across runs.
    """
    if x.canonical is not None:
        return x.canonical
    if x.is_rational():
        q = x.rational()
        return q, q
    fast = _canonical_by_neighbours(x)
    if fast is not None:
        x.canonical = fast
        return fast
    y = x.copy()
    j = 0
    while True:
        # k = floor(x * 2^j), decided exactly (x is irrational).
        k = int(fmpz(y.lo.p * (2**j)) // fmpz(y.lo.q))
        while y.compare_rational(fmpq(k + 1, 2**j)) > 0:
            k += 1
        while y.compare_rational(fmpq(k, 2**j)) < 0:
            k -= 1
        lo, hi = fmpq(k, 2**j), fmpq(k + 1, 2**j)
        if x.minpoly(lo) != 0 and x.minpoly(hi) != 0 and _sturm_count(x.minpoly, lo, hi) == 1:
            x.canonical = (lo, hi)
            return lo, hi
        j += 1


def _floor_dyadic(y: RealAlgebraic, j: int) -> int:
    """``floor(y 2^j)`` for an irrational ``y``, decided exactly (refines ``y``)."""
    k = int(fmpz(y.lo.p * (2**j)) // fmpz(y.lo.q))
    while y.compare_rational(fmpq(k + 1, 2**j)) > 0:
        k += 1
    while y.compare_rational(fmpq(k, 2**j)) < 0:
        k -= 1
    return k


def _canonical_by_neighbours(x: RealAlgebraic) -> tuple[fmpq, fmpq] | None:
    """The interval of :func:`canonical_interval` for an irrational ``x`` whose minimal
    polynomial is irreducible, from its two neighbouring real roots (exact): the dyadic cell
    ``[k/2^j, (k+1)/2^j]`` of ``x`` holds no other root of the minimal polynomial iff it holds
    neither neighbour (roots farther away lie beyond them), and the ends are never roots
    (irrational roots).  The same interval as the Sturm-count definition, with sign
    evaluations of one polynomial instead of a Sturm sequence per level.  None when the
    minimal polynomial is not irreducible (the caller falls back to Sturm counts)."""
    p = x.minpoly
    if p.degree() < 2:
        return None
    fac = p.factor()[1] if tuple(int(c) for c in primitive_z(p).coeffs()) not in _FACTOR_ROOTS else None
    if fac is not None and (len(fac) != 1 or fac[0][1] != 1):
        return None
    roots = [r.copy() for r in _irreducible_roots(primitive_z(p))]
    y = x.copy()
    while True:  # which root is x: the only one whose interval meets x's, after refinement
        hits = [i for i, r in enumerate(roots) if not (r.hi < y.lo or y.hi < r.lo)]
        if len(hits) == 1:
            break
        if not hits:  # pragma: no cover - x is a root of its minimal polynomial
            return None
        y.bisect()
        for i in hits:
            roots[i].bisect()
    i = hits[0]
    left = roots[i - 1] if i > 0 else None
    right = roots[i + 1] if i + 1 < len(roots) else None
    j = 0
    while True:
        k = _floor_dyadic(y, j)
        lo, hi = fmpq(k, 2**j), fmpq(k + 1, 2**j)
        if (left is None or left.compare_rational(lo) < 0) and (right is None or right.compare_rational(hi) > 0):
            return lo, hi
        j += 1
