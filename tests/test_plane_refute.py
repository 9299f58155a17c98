"""Refuted sets in the plane (prover/methods/plane/refute.py, check/region.py): the complex-pair test.

``pair product >= 1``: f = det(I - Lambda^2 P) = prod_{i<j} (1 - l_i l_j) <= 0 gives rho(P) >= 1 for a
matrix of any order (JSR.md §8; the critical polynomial of prover/methods/jsr/products.py).  On the
six-point family C^1 (8 x 8 matrices) near (b, c) = (-2/25, -9/100) the matrix T_0 has a complex pair
outside the unit disc that none of the real tests (det(I - P), det(I + P), 1 -+ det P) sees.
"""

from __future__ import annotations

import copy
from fractions import Fraction

import pytest
from flint import fmpq, fmpq_mat, fmpq_poly

from check_helpers import rejects
from prover.certificates.region import build_region_certificate
from prover.check import check_certificate
from prover.check.region import classify_point
from prover.input.spec import load_scheme
from prover.methods.dgl.spectral import all_roots_in_unit_disk
from prover.methods.jsr.products import pair_determinant
from prover.methods.plane.family import plane_family
from prover.methods.plane.quadtree import RegionSearch
from prover.methods.plane.refute import (MAX_PAIR_DEGREE, characteristic_polynomial, condition_polynomial,
                                         pair_degree, word_matrix)

WINDOW = (fmpq(-9, 100), fmpq(-7, 100), fmpq(-1, 10), fmpq(-8, 100))
CENTRE = (fmpq(-2, 25), fmpq(-9, 100))


@pytest.fixture(scope="module")
def spec():
    return load_scheme("six-point-family", plane=True)


@pytest.fixture(scope="module")
def fam(spec):
    return plane_family(spec, 1)


def _at(mat, x, y):
    n = len(mat)
    return fmpq_mat(n, n, [e(x, y) for row in mat for e in row])


def test_characteristic_and_pair_polynomials_at_points(fam):
    # exact identities at rational points: chi_P by Faddeev-LeVerrier = flint's charpoly of P(p), and the
    # pair polynomial = det(I - Lambda^2 P(p)) (the definition, prover.methods.jsr.products.pair_determinant)
    for word in ("0", "01"):
        p = word_matrix(fam, word)
        chi = characteristic_polynomial(p)
        f = condition_polynomial(fam, word, "pair product >= 1")
        for x, y in ((fmpq(-1, 15), fmpq(-1, 15)), (fmpq(1, 7), fmpq(-2, 9)), CENTRE):
            m = _at(p, x, y)
            assert [c(x, y) for c in chi] == list(m.charpoly().coeffs())
            assert f(x, y) == pair_determinant(m)
    # degrees: n(n-1) = 56 times the degree of the product, so words of length <= 2 for 8 x 8 (MAX_PAIR_DEGREE)
    assert (pair_degree(fam, "0"), pair_degree(fam, "01"), pair_degree(fam, "001")) == (56, 112, 168)
    assert pair_degree(fam, "01") <= MAX_PAIR_DEGREE < pair_degree(fam, "001")


def test_a_complex_pair_that_only_the_pair_test_sees(fam):
    x, y = CENTRE
    t0 = _at(word_matrix(fam, "0"), x, y)
    chi = t0.charpoly()
    # rho(T_0) >= 1 exactly: chi has a root outside the open unit disc (Schur-Cohn on the exact polynomial)
    assert not all_roots_in_unit_disk(fmpq_poly(list(chi.coeffs())))
    # but no real test: chi(1) > 0, (-1)^8 chi(-1) > 0, |det T_0| < 1, so the pair is complex
    one = fmpq_mat(8, 8, [int(i == j) for i in range(8) for j in range(8)])
    assert (one - t0).det() > 0 and (one + t0).det() > 0 and abs(t0.det()) < 1
    for test in ("eigenvalue >= 1", "eigenvalue <= -1", "det >= 1", "det <= -1"):
        assert condition_polynomial(fam, "0", test)(x, y) > 0
    assert condition_polynomial(fam, "0", "pair product >= 1")(x, y) < 0


@pytest.fixture(scope="module")
def pair_cert(spec, fam):
    search = RegionSearch(fam, WINDOW, Fraction(1, 4), max_length=1)
    search.run()
    return build_region_certificate(spec, 1, WINDOW, search, Fraction(1, 4), search.stopped)


def test_window_refuted_by_the_pair_test_and_checked(pair_cert):
    check_certificate(pair_cert)
    assert [(s["word"], s["test"]) for s in pair_cert["refuted_sets"]] == [("0", "pair product >= 1")]
    assert pair_cert["boxes"]["refuted"] == [["", 0]] and pair_cert["claim"]["areas"]["refuted_fraction"] == "1"
    verdict, detail = classify_point(pair_cert, (Fraction(-2, 25), Fraction(-9, 100)))
    assert verdict == "refuted" and detail["test"] == "pair product >= 1"


def test_tampered_pair_sets_rejected(pair_cert, fam):
    def changed(change):
        bad = copy.deepcopy(pair_cert)
        change(bad)
        return bad

    def coefficient(bad):  # a wrong refuting polynomial: one coefficient off
        term = bad["refuted_sets"][0]["polynomial"][0]
        term[2] = str(Fraction(term[2]) + 1)
    rejects(changed(coefficient), "is not the polynomial of 'pair product >= 1' for the product 0")

    def other_test(bad):  # the same polynomial claimed for a real test
        bad["refuted_sets"][0]["test"] = "det >= 1"
    rejects(changed(other_test), "is not the polynomial of 'det >= 1'")

    def other_word(bad):
        bad["refuted_sets"][0]["word"] = "01"
    rejects(changed(other_word), "is not the polynomial of 'pair product >= 1' for the product 01")
    # (the word 1 gives the same polynomial: the family is symmetric, T_1 = J T_0 J with J the reversal,
    # so chi is the same and the changed certificate is still true, and accepted)
    mirrored = changed(lambda bad: bad["refuted_sets"][0].update(word="1"))
    check_certificate(mirrored)

    # a box claimed refuted where it is not: the same leaf on a window reaching c = -1/20, where
    # rho(T_0) < 1 (f > 0 there): the checker's Bernstein coefficients of f on it are not all <= 0
    def wider(bad):
        bad["claim"]["window"][1] = ["c", "-1/10", "-1/20"]
    rejects(changed(wider), "the polynomial of refuted set 0 is not <= 0 on it")
    assert condition_polynomial(fam, "0", "pair product >= 1")(fmpq(-9, 100), fmpq(-1, 20)) > 0
