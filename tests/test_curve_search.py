"""The float side of curve polytopes (prover/methods/jsr/curve_search.py): the diagnosis of an end."""

from prover.input.spec import load_scheme
from prover.methods.jsr.curve_search import end_study
from prover.methods.jsr.matrices import family


def test_no_dominant_product_at_the_four_point_c0_end_minus_one_half():
    # P0 (DGL88 (5.16)): at w = -1/2 the matrices of ΔS have det(x I - T_0) = (x - 1)(x + 1)(2x - 1)^2 (2x + 1)/8
    # (eigenvalues 1 and 2w = -1), and most products reach rho = 1: no dominant s.m.p., the reason
    # why curve polytopes stop short of -1/2
    fam = family(load_scheme("four-point").scheme.symbol, 0)
    text = end_study(fam, -0.5)
    assert text is not None and "no dominant spectrum-maximising product" in text
    assert "T_0 has 2 eigenvalue(s) of that modulus" in text


def test_a_dominant_end_has_no_diagnosis():
    # the 4-point C^0 end +1/2 (closed exactly by a curve polytope of T_0, mu = 2w) and the six-point C^1
    # end (-1 + sqrt(19))/32 ≈ 0.1049656 (P5): the best product and its mirror image only
    assert end_study(family(load_scheme("four-point").scheme.symbol, 0), 0.5) is None
    assert end_study(family(load_scheme("six-point").scheme.symbol, 1), 0.10496559198564605) is None


def test_t0_at_minus_one_half_has_the_eigenvalues_one_and_minus_one():
    # exact: det(x I - T_0(-1/2)) = (x - 1)(x + 1)(x - 1/2)^2 (x + 1/2) for the matrices of ΔS of the 4-point
    # scheme, so two eigenvalues of modulus 1 (the leading branch mu(w) = (1 + sqrt(1 - 16w))/4 and 2w meet
    # |.| = 1 at w = -1/2): the end point where the products tie
    from flint import fmpq, fmpq_mat, fmpq_poly
    from prover.methods.jsr.matrices import scheme_matrices
    [T0, _] = scheme_matrices(load_scheme("four-point").scheme.symbol, 0)
    M = fmpq_mat([[e(fmpq(-1, 2)) for e in row] for row in T0])
    x = fmpq_poly([0, 1])
    assert M.charpoly() == (x - 1) * (x + 1) * (x - fmpq(1, 2)) ** 2 * (x + fmpq(1, 2))
