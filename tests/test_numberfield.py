"""Real number fields Q(θ) (prover/exact/numberfield.py): exact arithmetic, exact signs, p-th roots."""

import math

import pytest
from flint import fmpq, fmpq_poly

from prover.exact.algebraic import RealAlgebraic, real_roots
from prover.exact.numberfield import NumberField, compose_power, pth_root


def sqrt2_field():
    return NumberField(real_roots(fmpq_poly([-2, 0, 1]))[1])  # θ = +√2


def test_arithmetic_in_q_sqrt2():
    K = sqrt2_field()
    s = K.gen
    assert (1 + s) * (s - 1) == K(1)              # (1 + √2)(√2 − 1) = 1
    assert (1 + s).inverse() == s - 1
    assert s * s == K(2) and (s * s - 2).is_zero()
    assert (s ** 5).poly == fmpq_poly([0, 4])      # √2^5 = 4√2
    assert (K(3) / (s + 1)) * (s + 1) == K(3)
    with pytest.raises(ZeroDivisionError):
        (s - s).inverse()


def test_signs_are_exact():
    K = sqrt2_field()
    s = K.gen
    assert (3 - 2 * s).sign() == 1                 # 3 − 2√2 ≈ 0.1716
    assert (K(fmpq(99, 70)) - s).sign() == 1       # 99/70 = 1.414285… > √2 = 1.414213…
    assert (K(fmpq(140, 99)) - s).sign() == -1     # 140/99 = 1.414141… < √2
    assert (K(fmpq(665857, 470832)) - s).sign() == 1  # a convergent: √2 + 1.6e-12
    assert (s - s).sign() == 0
    assert abs(2 - 2 * s) == 2 * s - 2
    assert K(fmpq(577, 408)) > s > K(fmpq(1393, 985))


def test_negative_root_field():
    K = NumberField(real_roots(fmpq_poly([-2, 0, 1]))[0])  # θ = −√2
    assert K.gen.sign() == -1 and (K.gen + fmpq(3, 2)).sign() == 1


def test_float_of_element():
    K = sqrt2_field()
    assert float(3 - 2 * K.gen) == pytest.approx(3 - 2 * math.sqrt(2), rel=1e-15)


def test_compose_power():
    assert compose_power(fmpq_poly([-1, -1, 1]), 3) == fmpq_poly([-1, 0, 0, -1, 0, 0, 1])


def test_pth_root_minimal_polynomials():
    # μ = 18^(1/2) = 3√2: the positive root of x² − 18
    mu = pth_root(RealAlgebraic.from_rational(18), 2)
    assert mu.minpoly.coeffs() == [-18, 0, 1] and float(mu) == pytest.approx(3 * math.sqrt(2))
    # μ = φ^(1/3), φ the golden ratio: x⁶ − x³ − 1 (irreducible), its positive root
    phi = real_roots(fmpq_poly([-1, -1, 1]))[1]
    mu = pth_root(phi, 3)
    assert mu.minpoly.coeffs() == [-1, 0, 0, -1, 0, 0, 1]
    assert float(mu) == pytest.approx(((1 + math.sqrt(5)) / 2) ** (1 / 3), rel=1e-14)
    # 16^(1/4) = 2 is rational: x − 2
    assert pth_root(RealAlgebraic.from_rational(16), 4).minpoly.coeffs() == [-2, 1]
    # 4^(1/4) = √2: the factor x² − 2 of x⁴ − 4 = (x² − 2)(x² + 2)
    assert pth_root(RealAlgebraic.from_rational(4), 4).minpoly.coeffs() == [-2, 0, 1]
    with pytest.raises(ValueError):
        pth_root(RealAlgebraic.from_rational(-1), 3)


# -- the checker's own field (prover/check/numberfield.py) ---------------------------------------------

def _checker_sqrt2():
    from prover.check.algebraic import Alg
    from prover.check.numberfield import Field
    return Field(Alg(fmpq_poly([-2, 0, 1]), fmpq(1), fmpq(2)), "test")


def test_checker_field_arithmetic_and_signs():
    F = _checker_sqrt2()
    s = fmpq_poly([0, 1])
    assert F.reduce((1 + s) * (s - 1)) == fmpq_poly([1])
    assert F.reduce(F.inverse(1 + s) * (1 + s)) == fmpq_poly([1])
    assert F.sign(3 - 2 * s) == 1 and F.sign(fmpq_poly([fmpq(99, 70)]) - s) == 1
    assert F.sign(fmpq_poly([fmpq(140, 99)]) - s) == -1


def test_checker_sign_too_close_to_zero_is_undecided():
    # p/q − √2 for a convergent with |p/q − √2| ≈ 2^-5000: deciding its sign needs ~5000 bisections of
    # √2's interval, above MAX_SIGN_BISECTIONS: rejected as undecided (a hostile certificate's verdict
    # comes in bounded time)
    from prover.errors import CheckFailure
    p, q = 1, 1
    while q.bit_length() < 2600:
        p, q = p + 2 * q, p + q
    F = _checker_sqrt2()
    with pytest.raises(CheckFailure, match="MAX_SIGN_BISECTIONS"):
        F.sign(fmpq_poly([fmpq(p, q), -1]))
