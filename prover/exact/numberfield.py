"""Real number fields ``K = Q(θ)``: exact arithmetic and exact signs.

``θ`` is a real root of an irreducible ``f ∈ Q[x]``, given as a
:class:`~prover.exact.algebraic.RealAlgebraic` (``f`` and a rational interval
isolating ``θ``).  An element of ``K`` is a rational polynomial of degree
``< deg f``, read at ``θ`` (``fmpq_poly`` reduced mod ``f``): ``+``, ``−``, ``×``
are polynomial operations mod ``f``, the inverse comes from the extended
gcd with ``f`` (``f`` irreducible, so ``gcd(a, f) = 1`` for ``a ≠ 0``), and
``a = 0`` in ``K`` iff the reduced polynomial is zero.  The sign of a nonzero
element is decided by evaluating it on an arb ball that holds ``[lo, hi] ∋ θ``,
bisecting ``θ``'s interval (exact rational signs of ``f``) until the ball
excludes 0; this terminates because a nonzero element is not 0 at ``θ`` and
the ball shrinks to that value.  Everything is exact; arb only encloses.

>>> from prover.exact.algebraic import real_roots
>>> K = NumberField(real_roots(fmpq_poly([-2, 0, 1]))[1])    # Q(sqrt 2)
>>> s = K.gen
>>> (1 + s) * (s - 1) == K(1)
True
>>> (3 - 2 * s).sign(), (K(fmpq(99, 70)) - s).sign()
(1, 1)
"""

from __future__ import annotations

from flint import arb, ctx, fmpq, fmpq_poly

from prover.exact.algebraic import RealAlgebraic, real_roots

__all__ = ["NumberField", "Element", "pth_root", "compose_power"]


class NumberField:
    """``Q(θ)`` for the real algebraic number ``theta`` (its minimal polynomial is the field's)."""

    def __init__(self, theta: RealAlgebraic):
        self.theta = theta.copy()
        self.modulus = fmpq_poly(theta.minpoly)   # f, irreducible over Q (RealAlgebraic's contract)
        self.degree = theta.degree

    def __call__(self, x) -> "Element":
        if isinstance(x, Element):
            return x
        if isinstance(x, fmpq_poly):
            return Element(self, x % self.modulus if x.degree() >= self.degree else x)
        return Element(self, fmpq_poly([fmpq(x)]))

    @property
    def gen(self) -> "Element":
        """``θ`` itself."""
        return self(fmpq_poly([0, 1])) if self.degree > 1 else self(self.theta.rational())

    def is_rational(self) -> bool:
        return self.degree == 1

    def ball(self, prec: int) -> arb:
        """An arb ball holding ``θ``'s current isolating interval."""
        with ctx.workprec(prec):
            return arb(self.theta.lo).union(arb(self.theta.hi))

    def sign(self, a: fmpq_poly) -> int:
        """The sign of ``a(θ)`` (``a`` reduced mod ``f``), exactly."""
        if a.is_zero():
            return 0
        if a.degree() == 0 or self.degree == 1:
            v = a(self.theta.rational()) if self.degree == 1 else a[0]
            return (v > 0) - (v < 0)
        prec = 64
        while True:
            with ctx.workprec(prec):
                t = self.ball(prec)
                acc = arb(0)
                for c in reversed(a.coeffs()):  # Horner on the ball
                    acc = acc * t + arb(fmpq(c))
                if acc > 0:
                    return 1
                if acc < 0:
                    return -1
            for _ in range(16):
                self.theta.bisect()
            prec = min(prec * 2, 1 << 16) if self.theta.hi - self.theta.lo < fmpq(1, 2 ** (prec // 2)) else prec

    def __eq__(self, other) -> bool:
        return isinstance(other, NumberField) and self.modulus == other.modulus and \
            self.theta.compare(other.theta) == 0

    def __hash__(self):
        return hash(str(self.modulus))

    def __repr__(self) -> str:
        return f"NumberField({self.theta!r})"


class Element:
    """``poly(θ)`` in a :class:`NumberField` (``poly`` reduced mod the field's ``f``)."""

    __slots__ = ("field", "poly")

    def __init__(self, field: NumberField, poly: fmpq_poly):
        self.field = field
        self.poly = poly

    def _other(self, y) -> fmpq_poly:
        if isinstance(y, Element):
            return y.poly
        return fmpq_poly([fmpq(y)])

    def _make(self, p: fmpq_poly) -> "Element":
        return Element(self.field, p % self.field.modulus if p.degree() >= self.field.degree else p)

    def __add__(self, y):
        return self._make(self.poly + self._other(y))

    __radd__ = __add__

    def __sub__(self, y):
        return self._make(self.poly - self._other(y))

    def __rsub__(self, y):
        return self._make(self._other(y) - self.poly)

    def __neg__(self):
        return Element(self.field, -self.poly)

    def __mul__(self, y):
        if isinstance(y, (int, fmpq)):
            return Element(self.field, self.poly * y)
        return self._make(self.poly * self._other(y))

    __rmul__ = __mul__

    def inverse(self) -> "Element":
        """``1/a`` from ``s a + t f = 1`` (ZeroDivisionError for 0)."""
        if self.poly.is_zero():
            raise ZeroDivisionError("division by zero in a number field")
        if self.poly.degree() == 0:
            return Element(self.field, fmpq_poly([1 / self.poly[0]]))
        g, s, _ = self.poly.xgcd(self.field.modulus)
        if g != 1:  # f irreducible: impossible
            raise ArithmeticError(f"{self.field.modulus} is not irreducible")
        return self._make(s)

    def __truediv__(self, y):
        if isinstance(y, (int, fmpq)):
            return Element(self.field, self.poly / fmpq(y))
        return self * self.field(y).inverse() if isinstance(y, Element) else self / fmpq(y)

    def __rtruediv__(self, y):
        return self.inverse() * y

    def __pow__(self, k: int):
        if k < 0:
            return self.inverse() ** (-k)
        out, base = Element(self.field, fmpq_poly([1])), self
        while k:
            if k & 1:
                out = out * base
            base = base * base
            k >>= 1
        return out

    def is_zero(self) -> bool:
        return self.poly.is_zero()

    def sign(self) -> int:
        return self.field.sign(self.poly)

    def __abs__(self):
        return -self if self.sign() < 0 else self

    def __eq__(self, y) -> bool:
        return (self - y).is_zero()

    def __hash__(self):
        return hash(str(self.poly))

    def __lt__(self, y) -> bool:
        return (self - y).sign() < 0

    def __le__(self, y) -> bool:
        return (self - y).sign() <= 0

    def __gt__(self, y) -> bool:
        return (self - y).sign() > 0

    def __ge__(self, y) -> bool:
        return (self - y).sign() >= 0

    def is_rational(self) -> bool:
        return self.poly.degree() <= 0

    def rational(self) -> fmpq:
        assert self.is_rational()
        return fmpq(0) if self.poly.is_zero() else fmpq(self.poly[0])

    def ball(self, prec: int = 128) -> arb:
        """An enclosure of the value (at the current isolating interval of θ)."""
        with ctx.workprec(prec):
            t = self.field.ball(prec)
            acc = arb(0)
            for c in reversed(self.poly.coeffs()):
                acc = acc * t + arb(fmpq(c))
            return acc

    def __float__(self) -> float:
        if self.is_rational():
            return float(self.rational())
        prec = 128
        while True:  # a float only (search proposals): relative 1e-17, or the best a 2^16-bit ball gives
            b = self.ball(prec)
            if b.rad() < abs(b.mid()) * 1e-17 + 1e-300 or self.field.theta.lo == self.field.theta.hi or prec > 1 << 16:
                return float(b.mid())
            for _ in range(16):
                self.field.theta.bisect()
            prec *= 2

    def coefficients(self) -> list[fmpq]:
        """``[c_0, …, c_{d−1}]`` with the element ``Σ c_k θ^k`` (``d = deg f``, zeros padded)."""
        cs = [fmpq(c) for c in self.poly.coeffs()]
        return cs + [fmpq(0)] * (self.field.degree - len(cs))

    def __repr__(self) -> str:
        return f"Element({self.poly}) ≈ {float(self):.12g}"


def pth_root(alpha: RealAlgebraic, p: int) -> RealAlgebraic:
    """``μ = alpha^{1/p}`` for ``alpha > 0``, with its minimal polynomial: the irreducible factor
    of ``h(x^p)`` (``h`` the minimal polynomial of ``alpha``) having the positive root ``μ``,
    identified exactly (the only candidate whose ``[lo^p, hi^p]`` meets alpha's isolating interval,
    which holds no other root of ``h``)."""
    if alpha.compare_rational(fmpq(0)) <= 0:
        raise ValueError("pth_root needs a positive number")
    a = alpha.copy()
    h = fmpq_poly(a.minpoly)
    hp = compose_power(h, p)
    candidates = [r for r in real_roots(hp) if r.compare_rational(fmpq(0)) > 0]
    if a.is_rational():  # the positive root of x^p - alpha is unique
        (mu,) = candidates
        return mu
    while True:  # μ is among the candidates (μ^p = alpha is a root of h): the one whose [lo^p, hi^p] meets
        #          alpha's isolating interval once the candidates are fine enough
        inside = [r for r in candidates if not (r.hi ** p < a.lo or r.lo ** p > a.hi)]
        if len(inside) == 1:
            return inside[0]
        for r in candidates:
            r.bisect()


def compose_power(h: fmpq_poly, p: int) -> fmpq_poly:
    """``h(x^p)``."""
    cs = h.coeffs()
    out = [fmpq(0)] * ((len(cs) - 1) * p + 1)
    for j, c in enumerate(cs):
        out[j * p] = fmpq(c)
    return fmpq_poly(out)
