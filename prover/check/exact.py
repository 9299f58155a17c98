"""Exact primitives of the checker (trusted code, no floating point anywhere).

1. rationals and polynomials in the certificate's text form
2. the scheme-coefficient grammar (``ast`` with a whitelist, never ``eval``)
3. Sturm sequences: counting distinct real roots on rational intervals
4. real algebraic numbers ``(minpoly, [lo, hi])``: validation, bisection,
   exact comparison, "q has no root strictly between two of them"
5. the Schur-Cohn test "all roots in the open unit disk"

Only python-flint's exact types are used; flint's root finders are not.
"""

import ast
import re
import unicodedata
from fractions import Fraction

from flint import fmpq, fmpq_poly, fmpz_poly

from ..errors import CheckFailure


def fail(where, msg):
    raise CheckFailure(f"{where}: {msg}")


def sgn(x):
    return (x > 0) - (x < 0)


# ---------------------------------------------------------------- 1. rationals
_RAT = re.compile(r"-?(0|[1-9][0-9]*)(/[1-9][0-9]*)?\Z")


def rational(s, where):
    """A rational string ``"p/q"`` or ``"p"`` in lowest terms with ``q > 0``."""
    if not isinstance(s, str) or not _RAT.match(s):
        fail(where, f"not a rational string: {s!r}")
    q = fmpq(*[int(part) for part in s.split("/")])
    if str(q) != s:
        fail(where, f"rational {s!r} is not in canonical lowest terms (expected {q})")
    return q


def poly(lst, where):
    """An ascending coefficient list of rationals; ``[]`` is zero, no trailing zero."""
    if not isinstance(lst, list):
        fail(where, f"polynomial must be a list of rationals, got {lst!r}")
    cs = [rational(c, f"{where} coefficient {i}") for i, c in enumerate(lst)]
    if cs and cs[-1] == 0:
        fail(where, f"polynomial {lst!r} has a trailing zero coefficient")
    return fmpq_poly(cs)


def const(p):
    """The value of a constant polynomial (``None`` if not constant)."""
    if p.degree() > 0:
        return None
    return fmpq(0) if p.is_zero() else p.coeffs()[0]


# ------------------------------------------------------ 2. coefficient grammar
def parse_expr(text, param, where):
    """Parse a coefficient string into an ``fmpq_poly`` in the parameter ``param``.

    Grammar: rationals / decimals, the parameter name, ``+ - * / ^ **``, parentheses.
    Division only by nonzero constants; powers only with integer constant exponents.
    """
    if not isinstance(text, str):
        fail(where, f"coefficient must be a string, got {text!r}")
    src = text.replace("^", "**")
    try:
        tree = ast.parse(src, mode="eval")
    except (SyntaxError, ValueError) as exc:
        fail(where, f"cannot parse {text!r}: {exc}")
    name = unicodedata.normalize("NFKC", param) if param else None

    def ev(node):
        if isinstance(node, ast.Constant) and type(node.value) is int:
            return fmpq_poly([node.value])
        if isinstance(node, ast.Constant) and type(node.value) is float:
            f = Fraction(ast.get_source_segment(src, node))  # the decimal text, exactly
            return fmpq_poly([fmpq(f.numerator, f.denominator)])
        if isinstance(node, ast.Name) and name is not None and node.id == name:
            return fmpq_poly([0, 1])
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.UAdd, ast.USub)):
            v = ev(node.operand)
            return -v if isinstance(node.op, ast.USub) else v
        if isinstance(node, ast.BinOp) and isinstance(node.op, (ast.Add, ast.Sub, ast.Mult)):
            a, b = ev(node.left), ev(node.right)
            return a + b if isinstance(node.op, ast.Add) else a - b if isinstance(node.op, ast.Sub) else a * b
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Div):
            a, b = ev(node.left), const(ev(node.right))
            if b is None or b == 0:
                fail(where, f"{text!r}: division by a non-constant or zero")
            return a / b
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Pow):
            a, e = ev(node.left), const(ev(node.right))
            if e is None or e.q != 1 or abs(int(e.p)) > 1000:
                fail(where, f"{text!r}: exponent must be a small integer constant")
            e = int(e.p)
            if e >= 0:
                return a ** e
            c = const(a)
            if c is None or c == 0:
                fail(where, f"{text!r}: negative power of a non-constant or zero")
            return fmpq_poly([c ** e])
        what = node.id if isinstance(node, ast.Name) else type(node).__name__
        fail(where, f"{text!r}: {what!r} is not allowed in a coefficient")

    return ev(tree.body)


# ------------------------------------------------------------- 3. Sturm counts
def _key(p):
    return tuple(p.coeffs())


_STURM = {}


def squarefree(p):
    q, r = divmod(p, p.gcd(p.derivative()))
    assert r.is_zero()
    return q


def sturm(p):
    """Sturm sequence of the squarefree part of the nonzero polynomial ``p``."""
    k = _key(p)
    if k not in _STURM:
        seq = [squarefree(p)]
        if seq[0].degree() > 0:
            seq.append(seq[0].derivative())
            while True:
                r = divmod(seq[-2], seq[-1])[1]
                if r.is_zero():
                    break
                seq.append(-r)
        _STURM[k] = seq
    return _STURM[k]


def _variations(seq, x, side):
    """Sign variations of the sequence at rational ``x`` (side 0), -inf (-1) or +inf (+1)."""
    if side:
        signs = [sgn(q.leading_coefficient()) * (side if q.degree() % 2 else 1) for q in seq]
    else:
        signs = [s for s in (sgn(q(x)) for q in seq) if s]
    return sum(1 for a, b in zip(signs, signs[1:]) if a != b)


def count_roots(p, lo=None, hi=None, lo_closed=False, hi_closed=False):
    """Number of distinct real roots of ``p != 0`` in the interval from ``lo`` to ``hi``.

    ``lo``/``hi`` are rationals or ``None`` (-inf / +inf); closedness only matters
    for finite ends.  Uses #roots in (a, b] = V(a) - V(b) (squarefree Sturm sequence).
    """
    if p.is_zero():
        raise ValueError("count_roots of the zero polynomial")
    if lo is not None and hi is not None:
        if lo > hi:
            raise ValueError("empty interval")
        if lo == hi:
            return int(lo_closed and hi_closed and p(lo) == 0)
    seq = sturm(p)
    n = _variations(seq, lo, -1 if lo is None else 0) - _variations(seq, hi, 1 if hi is None else 0)
    if hi is not None and not hi_closed and p(hi) == 0:
        n -= 1
    if lo is not None and lo_closed and p(lo) == 0:
        n += 1
    return n


# ---------------------------------------------------- 4. real algebraic numbers
class Alg:
    """The unique real root of the irreducible ``poly`` in the closed ``[lo, hi]``.

    ``q`` is the value when the number is rational (degree 1, ``lo == hi``).
    Refinement only shrinks the interval, so comparisons may mutate an ``Alg``.
    """

    def __init__(self, poly, lo, hi, text=None):
        self.poly, self.lo, self.hi, self.text = poly, lo, hi, text
        self.q = lo if poly.degree() == 1 else None

    @classmethod
    def of(cls, q):
        q = fmpq(q)
        return cls(fmpq_poly([-q, 1]), q, q, str(q))

    def __repr__(self):
        return self.text or f"root of {self.poly} in [{self.lo}, {self.hi}]"

    def refine(self):
        if self.q is None:
            mid = (self.lo + self.hi) / 2
            if sgn(self.poly(mid)) == sgn(self.poly(self.lo)):
                self.lo = mid
            else:
                self.hi = mid


_DEC = re.compile(r"-?([0-9]+)(?:\.([0-9]+))?(?:[eE]([+-]?[0-9]+))?\Z")


def alg_from_json(e, where):
    """Validate an ``E`` object completely and return it as an :class:`Alg`."""
    if not isinstance(e, dict) or not {"decimal", "minpoly", "isolating", "latex"} <= set(e):
        fail(where, f"not an algebraic number object: {e!r}")
    mp = e["minpoly"]
    if not isinstance(mp, list) or len(mp) < 2 or any(type(c) is not int for c in mp):
        fail(where, f"minpoly must be a list of at least two integers, got {mp!r}")
    z = fmpz_poly(mp)
    if mp[-1] <= 0 or z.content() != 1:
        fail(where, f"minpoly {mp} is not primitive with positive leading coefficient")
    if z.degree() > 1:
        _, factors = z.factor()
        if len(factors) != 1 or factors[0][1] != 1 or factors[0][0].degree() != z.degree():
            fail(where, f"minpoly {mp} is not irreducible")
    iso = e["isolating"]
    if not isinstance(iso, list) or len(iso) != 2:
        fail(where, f"isolating must be [lo, hi], got {iso!r}")
    lo, hi = rational(iso[0], f"{where} isolating lo"), rational(iso[1], f"{where} isolating hi")
    p = fmpq_poly(mp)
    if lo > hi or count_roots(p, lo, hi, True, True) != 1:
        fail(where, f"[{lo}, {hi}] does not contain exactly one root of minpoly {mp}")
    if z.degree() == 1 and lo != hi:
        fail(where, f"rational number given with isolating interval [{lo}, {hi}], lo != hi")
    if not isinstance(e["latex"], str):
        fail(where, "latex must be a string")
    a = Alg(p, lo, hi, e["decimal"])
    m = _DEC.match(e["decimal"]) if isinstance(e["decimal"], str) else None
    if not m:
        fail(where, f"decimal {e['decimal']!r} is not a decimal number")
    digits, frac = m.group(1) + (m.group(2) or ""), m.group(2) or ""
    unit = fmpq(10) ** (int(m.group(3) or 0) - len(frac))
    d = int(digits) * unit * (-1 if e["decimal"].startswith("-") else 1)
    if not (d == 0 and a.q == 0):  # an exact zero needs no digits
        if len(digits.lstrip("0")) < 15:
            fail(where, f"decimal {e['decimal']!r} has fewer than 15 significant digits")
        if cmp_q(a, d - unit) < 0 or cmp_q(a, d + unit) > 0:
            fail(where, f"decimal {e['decimal']!r} is not within one unit of its last digit")
    return a


def cmp_q(a, q):
    """Sign of ``a - q`` for an :class:`Alg` ``a`` and a rational ``q``."""
    if a.q is not None:
        return sgn(a.q - q)
    if q < a.lo:
        return 1
    if q > a.hi:
        return -1
    # lo <= q <= hi and the irreducible poly (degree >= 2) vanishes at no rational
    return -1 if sgn(a.poly(q)) != sgn(a.poly(a.lo)) else 1


def cmp_alg(a, b):
    """Sign of ``a - b`` for two :class:`Alg`; exact (equal iff same minpoly and root)."""
    if b.q is not None:
        return cmp_q(a, b.q)
    if a.q is not None:
        return -cmp_q(b, a.q)
    if a.poly == b.poly:
        lo, hi = max(a.lo, b.lo), min(a.hi, b.hi)
        if lo <= hi and count_roots(a.poly, lo, hi, True, True):
            return 0  # the common root lies in both intervals: it is both numbers
    while True:  # distinct numbers: bisect until the intervals are disjoint
        if a.hi < b.lo:
            return -1
        if b.hi < a.lo:
            return 1
        (a if a.hi - a.lo >= b.hi - b.lo else b).refine()


NEG, POS = "-inf", "+inf"  # interval ends: an Alg, or one of these sentinels


def cmp_ext(x, y):
    if x is y or (isinstance(x, str) and x == y):
        return 0
    if x == NEG or y == POS:
        return -1
    if x == POS or y == NEG:
        return 1
    return cmp_alg(x, y)


def _away(beta, q):
    """Refine ``beta`` until ``q`` has no root in its closed interval except ``beta``."""
    c = q
    while True:  # remove every factor of the minimal polynomial from q
        quo, rem = divmod(c, beta.poly)
        if not rem.is_zero():
            break
        c = quo
    while beta.q is None and count_roots(c, beta.lo, beta.hi, True, True):
        beta.refine()


def no_root_between(q, a, b):
    """True iff the polynomial ``q`` has no root in the open interval ``(a, b)``.

    ``a < b`` are :class:`Alg` or ``NEG``/``POS``; ``q`` may vanish at ``a`` or ``b``.
    """
    if q.is_zero():
        return False
    for beta in (a, b):
        if isinstance(beta, Alg):
            _away(beta, q)
    while isinstance(a, Alg) and isinstance(b, Alg) and not a.hi < b.lo:
        a.refine(), b.refine()  # a < b, so the intervals separate
    lo = a.hi if isinstance(a, Alg) else None
    hi = b.lo if isinstance(b, Alg) else None
    return count_roots(q, lo, hi) == 0


# ------------------------------------------------------------- 5. Schur-Cohn
def schur_cohn(p):
    """True iff every root of the nonzero ``p`` in Q[x] has modulus < 1.

    If ``|a_0| >= |a_n|`` some root has modulus >= 1; otherwise ``(a_n p - a_0 p*)/x``
    (``p*`` the reversed polynomial) has degree n-1 and, by Rouche, all roots in the
    open disk iff ``p`` has.
    """
    while p.degree() > 0:
        c = p.coeffs()
        if abs(c[0]) >= abs(c[-1]):
            return False
        q = c[-1] * p - c[0] * fmpq_poly(c[::-1])
        p = fmpq_poly(q.coeffs()[1:])
        p = p / p.leading_coefficient()
    return True
