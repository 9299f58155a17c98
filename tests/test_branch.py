"""A branch of F(w, mu) = 0 over a box, in ball arithmetic (prover/exact/branch.py)."""

from flint import arb, arb_mat, fmpq

from prover.exact.branch import (Curve, adjugate_column, adjugate_column_pair, below_one_at, curve_context,
                                 encloses_branch)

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


def test_adjugate_column_and_its_derivative():
    # A(t) = [[2 + t, 1], [3t, 4]]: adj(A) column 0 = (4, -3t), d/dt = (0, -3)
    t = arb(Q(1, 3))
    A = arb_mat([[2 + t, 1], [3 * t, 4]])
    dA = arb_mat([[1, 0], [3, 0]])
    col = adjugate_column(A, 0)
    v, (dv,) = adjugate_column_pair(A, [dA], 0)
    assert col[0, 0].contains(4) and col[1, 0].contains(-1) and v[1, 0].contains(-1)
    assert dv[0, 0].contains(0) and dv[1, 0].contains(-3)
