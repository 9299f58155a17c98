"""A branch of F(w, mu) = 0 over a box, in ball arithmetic (prover/exact/branch.py)."""

from flint import arb, fmpq

from prover.exact.branch import (Curve, Powers, PolyVector, below_one_at,
                                 box_mu_range, centred_vector, curve_context, encloses_branch)

Q = fmpq


def sqrt_curve():
    w, mu = curve_context().gens()
    return Curve(mu**2 - w)  # the branch mu(w) = sqrt(w)


def test_a_box_around_sqrt_encloses_the_branch():
    c = sqrt_curve()
    # sqrt([1, 2]) = [1, 1.4142...] lies inside [9/10, 3/2]: one root, dF/dmu = 2 mu > 0
    assert encloses_branch(c, Q(1), Q(2), Q(9, 10), Q(3, 2))
    # [11/10, 3/2] misses sqrt(1) = 1: F(1, 11/10) > 0 but F(2, 11/10) < 0, no constant sign
    assert not encloses_branch(c, Q(1), Q(2), Q(11, 10), Q(3, 2))
    # [-3/2, 3/2] holds both roots +-sqrt(w): dF/dmu vanishes at mu = 0
    assert not encloses_branch(c, Q(1), Q(2), Q(-3, 2), Q(3, 2))


def test_below_one_is_decided_exactly():
    c = sqrt_curve()
    assert below_one_at(c, Q(1, 2), Q(1, 2), Q(3, 2))       # sqrt(1/2) < 1
    assert not below_one_at(c, Q(3, 2), Q(1, 2), Q(3, 2))   # sqrt(3/2) > 1
    assert not below_one_at(c, Q(1), Q(1, 2), Q(3, 2))      # sqrt(1) = 1 is not < 1
    assert c.at_mu_one().coeffs() == [1, -1]                # F(w, 1) = 1 - w: the end w = 1


def test_a_sheared_box_follows_the_branch():
    c = sqrt_curve()
    # along w in [1, 11/10] the branch sqrt(w) rises by 0.0488; with slope 1/2 about the centre 21/20,
    # delta = sqrt(w) - (w - 21/20)/2 stays in [1.0238, 1.0250] (1.025 at w = 1, 1.0238 at 11/10)
    assert encloses_branch(c, Q(1), Q(11, 10), Q(102, 100), Q(103, 100), Q(1, 2))
    # the same thickness without the slope misses the branch (sqrt(1) = 1 < 1.02)
    assert not encloses_branch(c, Q(1), Q(11, 10), Q(102, 100), Q(103, 100))
    # a wrong slope misses it too: delta(1) = 1 + 1/20 > 1.03
    assert not encloses_branch(c, Q(1), Q(11, 10), Q(102, 100), Q(103, 100), Q(1))
    assert box_mu_range(Q(1), Q(11, 10), Q(102, 100), Q(103, 100), Q(1, 2)) == (Q(199, 200), Q(211, 200))


def test_below_one_on_a_sheared_box():
    c = sqrt_curve()
    # [9/10, 11/10], slope 1/2 about 1: delta = sqrt(w) - (w - 1)/2 in [0.9986, 1]
    box = (Q(99, 100), Q(101, 100), Q(1, 2), Q(1))
    assert encloses_branch(c, Q(9, 10), Q(11, 10), *box[:3])
    assert below_one_at(c, Q(19, 20), *box)       # sqrt(19/20) < 1
    assert not below_one_at(c, Q(21, 20), *box)   # sqrt(21/20) > 1
    assert not below_one_at(c, Q(1), *box)        # sqrt(1) = 1 is not < 1


def test_the_centred_form_encloses_a_polynomial_vector_tightly():
    w, mu = curve_context().gens()
    P = [w**2 * mu - 3 * w * mu**3 + Q(1, 7), mu - w]
    pv = PolyVector(P)
    a, b, m1, m2 = Q(1, 3), Q(1, 3) + Q(1, 1000), Q(1, 2), Q(1, 2) + Q(1, 1000)
    W, M = arb(a).union(arb(b)), arb(m1).union(arb(m2))
    cw, cm = arb((a + b) / 2), arb((m1 + m2) / 2)
    at_c, on_b = Powers(cw, cm), Powers(W, M)
    Pc, PB, Pw, Pm = centred_vector(pv, at_c, on_b, W - cw, M - cm)
    naive = Powers(W, M).eval(pv.value[0])
    for x in (a, b, (a + b) / 2):
        for y in (m1, m2):
            exact = fmpq(P[0].subs({"w": x, "mu": y}).to_dict().get((0, 0), 0))
            assert PB[0, 0].contains(exact) and PB[1, 0].contains(y - x)
            # d/dw (w^2 mu - 3 w mu^3) = 2 w mu - 3 mu^3
            assert Pw[0, 0].contains(2 * x * y - 3 * y**3)
    assert Pc[1, 0].contains(cm - cw) and Pc[1, 0].rad() < 1e-12  # the centre: a thin ball
    assert PB[0, 0].rad() < naive.rad()  # the centred form is the tighter enclosure
