"""Exact real-root primitives: no floating point, no flint root finding.

1. counting distinct real roots on rational intervals (Descartes' rule of signs after a Möbius
   transform, with bisection: Vincent-Collins-Akritas), ends may be infinite (Cauchy bound)
2. real algebraic numbers :class:`Alg` ``(poly, [lo, hi])``: bisection, exact comparison,
   "q has no root strictly between two of them"
3. the Schur-Cohn test "all roots in the open unit disk"
"""

from flint import fmpq, fmpq_poly, fmpz_poly

from prover.check.exact import divides, fail, poly_text, sgn

# ----------------------------------------------------- 1. counting real roots
_SQUAREFREE = {}


def squarefree(p):
    """``p / gcd(p, p')``: the same roots, each simple (cached)."""
    key = str(p)  # exact and canonical, and far cheaper to hash than the coefficients
    if key not in _SQUAREFREE:
        if len(_SQUAREFREE) > 20_000:
            _SQUAREFREE.clear()
        q, r = divmod(p, p.gcd(p.derivative()))
        if not r.is_zero():
            fail("internal", f"p / gcd(p, p') is not exact for {poly_text(p)}")
        _SQUAREFREE[key] = q
    return _SQUAREFREE[key]


def _variations(cs):
    signs = [c > 0 for c in cs if c != 0]
    return sum(a != b for a, b in zip(signs, signs[1:]))


def _in_open(q, a, b):
    """Roots of the squarefree ``q`` in the open ``(a, b)``, ``a < b`` rational.

    ``q(a + (b − a)x)`` made a primitive integer polynomial (same roots, positive factor), then
    the roots in the open ``(0, 1)`` by :func:`_in_unit`."""
    if q.degree() < 1:
        return 0
    return _in_unit(_primitive(q(fmpq_poly([a, b - a])).numer()))


_X_PLUS_1 = fmpz_poly([1, 1])


def _primitive(z):
    c = z.content()
    return z if c == 1 else fmpz_poly([k // c for k in z.coeffs()])


def _in_unit(p):
    """Roots of the squarefree integer ``p`` in the open ``(0, 1)`` (Vincent-Collins-Akritas).

    Descartes' rule of signs on ``(1+t)^n p(1/(1+t))`` (the reversed coefficients shifted by 1),
    whose positive roots are those of ``p`` in ``(0, 1)``: no sign variation means no root, one
    variation exactly one; otherwise bisect: ``2^n p(x/2)`` has the roots of ``(0, 1/2)`` in
    ``(0, 1)``, its shift by 1 those of ``(1/2, 1)``, and ``p(1/2) = 0`` iff the first sums to 0
    (terminates for squarefree ``p``; all in integers)."""
    n = p.degree()
    v = _variations(fmpz_poly(p.coeffs()[::-1])(_X_PLUS_1).coeffs())
    if v <= 1:
        return v
    left = _primitive(fmpz_poly([c * 2 ** (n - i) for i, c in enumerate(p.coeffs())]))
    mid = sum(left.coeffs()) == 0
    return _in_unit(left) + mid + _in_unit(_primitive(left(_X_PLUS_1)))


def _bound(q):
    """A rational bound ``B`` with every real root of ``q`` in ``(-B, B)`` (Cauchy)."""
    cs = q.coeffs()
    return 2 + sum((abs(c) for c in cs[:-1]), fmpq(0)) / abs(cs[-1])


def count_roots(p, lo=None, hi=None, lo_closed=False, hi_closed=False):
    """Distinct real roots of ``p != 0`` between ``lo <= hi`` (rationals, ``None`` = infinite)."""
    if lo is not None and hi is not None and lo == hi:
        return int(lo_closed and hi_closed and p(lo) == 0)
    q = squarefree(p)
    if q.degree() < 1:
        return 0
    a = -_bound(q) if lo is None else lo
    b = _bound(q) if hi is None else hi
    if lo is None and hi is not None and a >= b:
        a = b - 1
    if hi is None and lo is not None and b <= a:
        b = a + 1
    n = _in_open(q, a, b)
    n += hi is not None and hi_closed and q(hi) == 0
    n += lo is not None and lo_closed and q(lo) == 0
    return n


# ---------------------------------------------------- 2. real algebraic numbers
class Alg:
    """The unique real root of the irreducible ``poly`` in the closed ``[lo, hi]``.

    ``poly`` is kept monic (a canonical form); ``q`` is the value of a rational.
    Refinement only shrinks the interval, so comparisons may refine an ``Alg``.
    """

    __slots__ = ("poly", "lo", "hi", "text", "q")

    def __init__(self, poly, lo, hi, text=None):
        self.poly, self.lo, self.hi, self.text = poly / poly.leading_coefficient(), lo, hi, text
        self.q = lo if poly.degree() == 1 else None

    @classmethod
    def of(cls, q):
        return cls(fmpq_poly([-fmpq(q), 1]), fmpq(q), fmpq(q), str(q))

    def __repr__(self):
        return str(self.q) if self.q is not None else self.text or \
            f"the root of {poly_text(self.poly)} in [{self.lo}, {self.hi}]"

    def refine(self):
        """Bisect; the sign at the rational midpoint (never 0 in degree >= 2) picks the half."""
        if self.q is None:
            mid = (self.lo + self.hi) / 2
            if sgn(self.poly(mid)) == sgn(self.poly(self.lo)):
                self.lo = mid
            else:
                self.hi = mid


def cmp_q(a, q):
    """Sign of ``a - q`` for an :class:`Alg` ``a`` and a rational ``q``."""
    if a.q is not None:
        return sgn(a.q - q)
    if not a.lo <= q <= a.hi:
        return 1 if q < a.lo else -1
    # the irreducible poly (degree >= 2) has no rational root: one sign change in [lo, hi]
    return -1 if sgn(a.poly(q)) != sgn(a.poly(a.lo)) else 1


def cmp_alg(a, b):
    """Sign of ``a - b``; exact: equal iff same minpoly and a common root in both intervals."""
    if b.q is not None:
        return cmp_q(a, b.q)
    if a.q is not None:
        return -cmp_q(b, a.q)
    lo, hi = max(a.lo, b.lo), min(a.hi, b.hi)
    if a.poly == b.poly and lo <= hi and count_roots(a.poly, lo, hi, True, True):
        return 0
    while True:  # distinct numbers: bisect until the intervals are disjoint
        if a.hi < b.lo or b.hi < a.lo:
            return -1 if a.hi < b.lo else 1
        (a if a.hi - a.lo >= b.hi - b.lo else b).refine()


NEG, POS = "-inf", "+inf"  # interval ends are an Alg or one of these


def cmp_ext(x, y):
    if isinstance(x, str) or isinstance(y, str):
        order = {NEG: -1, POS: 1}
        return sgn(order.get(x, 0) - order.get(y, 0)) if x != y else 0
    return cmp_alg(x, y)


def show(x):
    """An interval end for a message."""
    return x if isinstance(x, str) else repr(x)


def no_root_between(q, a, b):
    """True iff ``q`` has no root in the open ``(a, b)``; ``a < b`` are Alg or NEG/POS.

    ``q`` may vanish at ``a`` or ``b``: the factors of their minimal polynomials are
    removed and their intervals refined until the cofactor has no root in them;
    then counts the roots of ``q`` in the rational gap between the intervals.
    """
    if cmp_ext(a, b) >= 0:
        fail("internal", "no_root_between needs a < b")
    if q.is_zero():
        return False
    for beta in (a, b):
        if isinstance(beta, Alg):
            c = q
            while divides(beta.poly, c):
                c = divmod(c, beta.poly)[0]
            while beta.q is None and count_roots(c, beta.lo, beta.hi, True, True):
                beta.refine()
    while isinstance(a, Alg) and isinstance(b, Alg) and not a.hi < b.lo:
        a.refine(), b.refine()
    return count_roots(q, a.hi if isinstance(a, Alg) else None, b.lo if isinstance(b, Alg) else None) == 0


# ------------------------------------------------------------- 3. Schur-Cohn
def schur_cohn(p):
    """True iff every root of ``p != 0`` in Q[x] has modulus < 1.

    If ``|a_0| >= |a_n|`` some root has modulus >= 1 (|a_0/a_n| = product of moduli).
    Else ``(a_n p - a_0 p*)/x`` (``p*`` reversed) has degree n-1 and, by Rouche on the
    unit circle, all roots inside iff ``p`` has (a root on the circle is shared).
    """
    while p.degree() > 0:
        c = p.coeffs()
        if abs(c[0]) >= abs(c[-1]):
            return False
        p = fmpq_poly((c[-1] * p - c[0] * fmpq_poly(c[::-1])).coeffs()[1:])
        p = p / p.leading_coefficient()
    return True
