"""Random parameterised schemes: every certificate the prover writes is accepted.

This drives the search and the independent checker against each other on
schemes nobody chose (coincident roots, rows with N = 1 on a cell, empty
regions, isolated values).
"""


import pytest
from flint import fmpq, fmpq_poly
from hypothesis import HealthCheck, given, settings, strategies as st

from prover.certificates.dgl import build_certificate
from prover.check import check_certificate
from prover.algebra.scheme import Laurent, Scheme
from prover.methods.dgl.smoothness import analyse_smoothness
from prover.input.spec import SchemeSpec

small = st.fractions(min_value=-1, max_value=1, max_denominator=8)


@st.composite
def parameterised_scheme(draw):
    """α = (1+z)^k q(z) with q(1) = 2^{1-k} (so α(1) = 2), q affine in w."""
    k = draw(st.integers(1, 3))
    n = draw(st.integers(1, 4))
    cs = []
    for _ in range(n):
        a, b = draw(small), draw(small)
        cs.append(fmpq_poly([fmpq(a.numerator, a.denominator), fmpq(b.numerator, b.denominator)]))
    target = fmpq(2) ** (1 - k)
    cs.append(fmpq_poly([target]) - sum(cs, fmpq_poly([])))
    q = Laurent.make(0, cs)
    one_plus_z = Laurent(0, (fmpq_poly([1]), fmpq_poly([1])))
    alpha = q
    for _ in range(k):
        alpha = alpha * one_plus_z
    if alpha.is_zero():
        alpha = one_plus_z
    return Scheme("random", "w", alpha)


@pytest.mark.slow
@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(s=parameterised_scheme(), l=st.integers(0, 1), steps=st.integers(1, 2), max_steps=st.booleans())
def test_random_certificates_are_accepted(s, l, steps, max_steps):
    spec = SchemeSpec(s, ("w",), (), "file:random.toml")
    cert = build_certificate(spec, analyse_smoothness(s, l, steps, max_steps=max_steps))
    check_certificate(cert)
