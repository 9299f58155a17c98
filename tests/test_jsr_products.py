"""Refutation by products: ρ(P) >= 1 decided exactly (JSR.md §2)."""

import sympy
from flint import fmpq

from prover.exact.algebraic import RealAlgebraic
from prover.certificates.dgl import algebraic_json
from prover.algebra.derive import charpoly
from prover.methods.jsr.matrices import MatrixFamily, scheme_matrices, word_product
from prover.methods.jsr.products import (analyse_word, critical_of, lyndon_words, matrix_degree, refute_by_products,
                                 refute_with_matrices)
from prover.exact.lineset import LineSet
from prover.methods.dgl.spectral import critical_polynomials, spectral_region

from conftest import poly

Q = RealAlgebraic.from_rational


def test_lyndon_words():
    # Binary Lyndon words by length: 2, 1, 2, 3, 6, 9, 18 (OEIS A001037); Duval's order within a length
    words = lyndon_words(7)
    assert [sum(len(w) == n for w in words) for n in range(1, 8)] == [2, 1, 2, 3, 6, 9, 18]
    assert words[:8] == ["0", "1", "01", "001", "011", "0001", "0011", "0111"]
    for w in words:  # strictly smaller than each proper rotation
        assert all(w < w[k:] + w[:k] for k in range(1, len(w)))


def test_pair_polynomial_is_the_resultant_without_its_square(four_point):
    # Res_λ(χ, λ^n χ(1/λ)) = (-1)^n χ(1) χ(-1) R², R = det(I - Λ²P) (prover/jsr/products.py), checked
    # against the sympy resultant of prover.methods.dgl.spectral.critical_polynomials
    mats = scheme_matrices(four_point.symbol, 1)
    fam = MatrixFamily.of(mats)
    for w in ("0", "01", "011"):
        P = word_product(mats, w)
        chi = charpoly(P)
        one, minus_one, R = critical_of(chi, fam, w, matrix_degree(P))
        res = critical_polynomials(chi)[2]
        assert res == (-1) ** (len(chi) - 1) * one * minus_one * R * R


def test_word_01_refutes_c1_from_omega_star(four_point):
    # P1 (Hechler, Mößner, Reif, Linear Algebra Appl. 430 (2009); JSR.md §2): T_0 T_1 of the 4-point
    # C^1 family has det(T_0 T_1 - I) = (32w^3 + 4w - 1)(32w^3 - 16w^2 - 1) and refutes C^1 from
    # w* ≈ 0.1927292, the real root of 32w^3 + 4w - 1, on.
    ref = refute_by_products(four_point.symbol, 1, 6, fmpq(0), fmpq(1, 4))
    wa = next(w for w in ref.words if w.word == "01")
    assert wa.critical[0] == poly(-1, 4, 0, 32) * poly(-1, 0, -16, 32)
    assert len(ref.pieces) == 1
    piece, word = ref.pieces[0]
    assert word == "01"
    assert piece.lower_closed and not piece.upper_closed and piece.upper == Q(fmpq(1, 4))
    e = algebraic_json(piece.lower)
    assert e["minpoly"] == [-1, 4, 0, 32] and e["isolating"] == ["0", "1"]
    assert e["decimal"].startswith("0.192729249264812")
    # nothing in (0, w*) is refuted by a product of length <= 6 (P1: C^1 there)
    assert ref.lineset.intersect(LineSet.open_interval(Q(fmpq(0)), piece.lower)).is_empty()
    assert ref.lineset.contains(piece.lower) and not ref.lineset.contains(Q(fmpq(19272, 100000)))


def test_whole_line_c1(four_point):
    # The single-matrix spectral condition (length-1 words) refutes C^1 for w <= 0 and w >= 1/4
    # (T_0 has eigenvalue 1 at w = 0 and 1/4: χ(1) = -4w(4w - 1)(2w + 1)); T_0 T_1 refutes [w*, 1/4)
    ref = refute_by_products(four_point.symbol, 1, 6)
    got = [(p.lower and p.lower.decimal(10), p.lower_closed, p.upper and p.upper.decimal(10), p.upper_closed, w)
           for p, w in ref.pieces]
    assert got == [(None, False, "0.000000000", True, "0"),
                   ("0.1927292493", True, "0.2500000000", False, "01"),
                   ("0.2500000000", True, None, False, "0")]


def test_c0_refuted_outside_half(four_point):
    # DGL88 (5.16): the eigenvalues 2w, -w of the ΔS control matrices give C^0 only for |w| < 1/2;
    # products up to length 6 refute nothing more in (-1, 1)
    ref = refute_by_products(four_point.symbol, 0, 6, fmpq(-1), fmpq(1))
    got = [(p.lower.decimal(6), p.lower_closed, p.upper.decimal(6), p.upper_closed, w) for p, w in ref.pieces]
    assert got == [("-1.00000", False, "-0.500000", True, "0"), ("0.500000", True, "1.00000", False, "0")]


def test_length_one_is_the_spectral_condition(four_point):
    # The DL matrices T_0, T_1 have the characteristic polynomials of DGL's control matrices of
    # ΔD^l S, so the length-1 refutation is the complement of P(l) (DGL88 Corollary 3.3)
    for l in (0, 1):
        ref = refute_by_products(four_point.symbol, l, 1)
        P = LineSet.from_region(spectral_region(four_point.symbol, l).region)
        comp = ref.lineset.complement()
        assert comp.points == P.points and comp.cells == P.cells and comp.at == P.at


def test_identically_vanishing_critical_polynomial():
    # T_0 = [[1, w], [0, w/2]] has the eigenvalue 1 for every w: χ(1) ≡ 0 gives no cut, and every cell
    # is refuted by its sample (ρ >= 1 everywhere)
    W = poly(0, 1)
    Z, ONE = poly(), poly(1)
    mats = ([[ONE, W], [Z, W / 2]], [[W / 4, Z], [Z, W / 4]])
    wa = analyse_word(mats, "0", fmpq(-1), fmpq(1))
    assert wa.critical[0].is_zero()
    assert all(c.refuted for c in wa.cells)
    assert len(wa.refuted) == 1 and wa.refuted[0].lower == Q(fmpq(-1)) and wa.refuted[0].upper == Q(fmpq(1))
    ref = refute_with_matrices(mats, 2, fmpq(-1), fmpq(1))
    assert [w for _, w in ref.pieces] == ["0"]


def test_attribution_prefers_the_shortest_word(four_point):
    # [1/4, 1/2) is refuted by T_0 (eigenvalue 1 at 1/4, length 1) and by longer words: it is credited to "0"
    ref = refute_by_products(four_point.symbol, 1, 4, fmpq(1, 5), fmpq(1, 2))
    assert [(w, p.lower.decimal(6)) for p, w in ref.pieces] == [("01", "0.200000"), ("0", "0.250000")]
    assert not ref.pieces[0][0].lower_closed and not ref.pieces[0][0].upper_closed
    assert ref.pieces[1][0].lower_closed


def test_pair_polynomial_values(four_point):
    # R = Π_{i<j} (1 - λ_i λ_j) (prover/jsr/products.py): interpolated from n(n-1)D + 1 exact values, its
    # degree is within that bound and its value matches the eigenvalues of P (sympy roots, 30 digits)
    mats = scheme_matrices(four_point.symbol, 1)
    fam = MatrixFamily.of(mats)
    P = word_product(mats, "000111")
    R = critical_of(charpoly(P), fam, "000111", matrix_degree(P))[2]
    assert R.degree() <= 4 * 3 * 6
    v = fmpq(3, 7)
    Pm = sympy.Matrix([[sympy.Rational(int(e(v).p), int(e(v).q)) for e in r] for r in P])
    lam = sympy.symbols("lam")
    roots = sympy.Poly(Pm.charpoly(lam).as_expr(), lam).all_roots()
    want = complex(sympy.N(sympy.prod([1 - roots[i] * roots[j] for i in range(4) for j in range(i + 1, 4)]), 30))
    assert abs(want - float(R(v))) < 1e-9 * max(1.0, abs(float(R(v))))


def test_pair_polynomial_of_charpoly_is_the_pair_determinant(four_point):
    # R = det(I - Λ²P) = Π_{i<j}(1 - λ_iλ_j) (prover/jsr/products.py): from χ by Newton's identities
    # equal to the interpolated determinants (n(n-1)D + 1 exact values), for words of the 4-point
    # C^1 family and of the 6-point scheme at l = 2 (7 x 7 matrices, R of degree 180 for 011111)
    from prover.input.spec import load_scheme
    from prover.methods.jsr.products import pair_polynomial, pair_polynomial_of_charpoly
    for symbol, l, words in ((four_point.symbol, 1, ("0", "01", "011", "000111")),
                             (load_scheme("six-point").scheme.symbol, 2, ("01", "011111"))):
        mats = scheme_matrices(symbol, l)
        fam = MatrixFamily.of(mats)
        for w in words:
            P = word_product(mats, w)
            R = pair_polynomial_of_charpoly(charpoly(P))
            assert R == pair_polynomial(fam, w, matrix_degree(P))
            assert not R.is_zero()


def test_checker_pair_poly_matches_its_determinant(four_point):
    # the checker's own R (prover/check/jsr_matrices.py pair_poly, Newton's identities on χ) equals its
    # det(I - Λ²P(v)) (pair_det) at rational values, for a product of the 4-point C^1 matrices
    from prover.check import jsr_matrices as J
    mats = scheme_matrices(four_point.symbol, 1)
    P = word_product(mats, "0011")
    R = J.pair_poly(charpoly(P))
    for v in (fmpq(0), fmpq(1, 7), fmpq(-3, 2), fmpq(5)):
        assert R(v) == J.pair_det(J.at(P, v))
