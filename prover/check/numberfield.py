"""The checker's own real number field ``Q(θ)`` (independent of ``prover.exact.numberfield``).

``θ`` is an :class:`~prover.check.algebraic.Alg` (irreducible minimal polynomial ``f``, verified by
:func:`prover.check.algebraic_json.alg_from_json`, and an interval isolating one root).  An
element is an ``fmpq_poly`` of degree ``< deg f``: ``+``, ``−``, ``×`` modulo ``f``
(``fmpq_poly`` divmod), inverse by ``fmpq_poly.xgcd`` (``gcd = 1`` since ``f`` is irreducible), zero
iff the reduced polynomial is zero.  The sign of a nonzero element: its value on an arb ball
holding ``[lo, hi] ∋ θ`` (Horner), bisecting the interval (exact rational signs of ``f``) until the
ball excludes 0.  A nonzero element is not 0 at ``θ``, so this ends; a sign needing more than
``MAX_SIGN_BISECTIONS`` bisections rejects the certificate (undecided, never guessed).
"""

from flint import arb, ctx, fmpq, fmpq_poly

from prover.check.algebraic import Alg
from prover.check.exact import fail

MAX_SIGN_BISECTIONS = 4000  # per field: bits of θ the signs may ask for (honest certificates: tens)


class Field:
    def __init__(self, theta: Alg, where: str):
        self.theta = Alg(theta.poly, theta.lo, theta.hi)
        self.f = theta.poly
        self.degree = theta.poly.degree()
        self.where = where
        self.bisections = 0

    def reduce(self, p):
        return p % self.f if p.degree() >= self.degree else p

    def of(self, q):
        return fmpq_poly([fmpq(q)])

    def inverse(self, a):
        if a.is_zero():
            fail(self.where, "division by zero in the number field")
        if a.degree() == 0:
            return fmpq_poly([1 / a[0]])
        g, s, _ = a.xgcd(self.f)
        if g != 1:
            fail(self.where, "the minimal polynomial is not irreducible (an element has no inverse)")
        return self.reduce(s)

    def sign(self, a) -> int:
        if a.is_zero():
            return 0
        if a.degree() == 0:
            c = a[0]
            return (c > 0) - (c < 0)
        if self.theta.q is not None:
            v = a(self.theta.q)
            return (v > 0) - (v < 0)
        while True:
            width = self.theta.hi - self.theta.lo
            prec = 64 + max(0, -int(width.p.bit_length() - width.q.bit_length())) if width != 0 else 64
            with ctx.workprec(min(prec + 64, 1 << 17)):
                t = arb(self.theta.lo).union(arb(self.theta.hi))
                acc = arb(0)
                for c in reversed(a.coeffs()):
                    acc = acc * t + arb(fmpq(c))
                if acc > 0:
                    return 1
                if acc < 0:
                    return -1
            for _ in range(8):
                self.theta.refine()
            self.bisections += 8
            if self.bisections > MAX_SIGN_BISECTIONS:
                fail(self.where, f"a sign in the number field needs more than MAX_SIGN_BISECTIONS = "
                                 f"{MAX_SIGN_BISECTIONS} bisections of the generator (undecided)")

    def abs(self, a):
        return -a if self.sign(a) < 0 else a


def solve(F: Field, columns, x):
    """The unique ``c`` with ``Σ_k c_k columns[k] = x`` over ``F`` (exact elimination), or None when
    the columns are dependent or ``x`` is not in their span."""
    N, k = len(x), len(columns)
    rows = [[columns[c][r] for c in range(k)] + [x[r]] for r in range(N)]
    row = 0
    for c in range(k):
        piv = next((r for r in range(row, N) if not rows[r][c].is_zero()), None)
        if piv is None:
            return None
        rows[row], rows[piv] = rows[piv], rows[row]
        inv = F.inverse(rows[row][c])
        rows[row] = [F.reduce(v * inv) for v in rows[row]]
        for r in range(N):
            if r != row and not rows[r][c].is_zero():
                f = rows[r][c]
                rows[r] = [F.reduce(a - f * b) for a, b in zip(rows[r], rows[row])]
        row += 1
    if any(not rows[r][k].is_zero() for r in range(row, N)):
        return None
    return [rows[i][k] for i in range(k)]


def rank(F: Field, vectors) -> int:
    rows = [list(v) for v in vectors]
    N = len(rows[0]) if rows else 0
    r = 0
    for c in range(N):
        piv = next((i for i in range(r, len(rows)) if not rows[i][c].is_zero()), None)
        if piv is None:
            continue
        rows[r], rows[piv] = rows[piv], rows[r]
        inv = F.inverse(rows[r][c])
        rows[r] = [F.reduce(v * inv) for v in rows[r]]
        for i in range(r + 1, len(rows)):
            if not rows[i][c].is_zero():
                f = rows[i][c]
                rows[i] = [F.reduce(a - f * b) for a, b in zip(rows[i], rows[r])]
        r += 1
    return r
