"""Certificates of ``prover decide``: products (spectral-product) and polytopes (polytope)
accepted as produced, rejected when corrupted, each rejection naming the failed field."""

import copy
import json
from fractions import Fraction

import pytest
from flint import fmpq

from prover.certificates.dgl import build_certificate
from prover.check import check_certificate
from prover.input.spec import load_scheme
from prover.methods.dgl.smoothness import analyse_smoothness
from check_helpers import rejects


@pytest.fixture(scope="module")
def cert():
    # 4-point C^1 on (0, 1/4) with products up to length 4 and a coarse gap: T_0 T_1 refutes
    # from w* (root of 32w^3 + 4w - 1, Hechler-Mossner-Reif, LAA 430 (2009)), polytopes prove below
    spec = load_scheme("four-point")
    a = analyse_smoothness(spec.scheme, 1, 2, max_steps=True, param_range=(fmpq(0), fmpq(1, 4)),
                           max_length=4, gap=fmpq(1, 50))
    return json.loads(json.dumps(build_certificate(spec, a)))


def items(cert, kind):
    return [e for e in cert["evidence"] if e["kind"] == kind]


def test_accepted_and_refuted_from_w_star(cert):
    lines = check_certificate(cert)
    # Lyndon words of length 2..4: 01, 001, 011, 0001, 0011, 0111
    assert any(line.startswith("spectral-product: 6 products of length 2..4") for line in lines)
    prod = [r for r in cert["claim"]["refuted"] if r["condition"] == "spectral-product"]
    assert len(prod) == 1 and prod[0]["lower_closed"] and prod[0]["lower"]["minpoly"] == [-1, 4, 0, 32]
    assert items(cert, "polytope")


def test_a_vertex_moved(cert):
    c = copy.deepcopy(cert)
    p = items(c, "polytope")[0]
    p["vertices"][0][0] = str(Fraction(p["vertices"][0][0]) + Fraction(1, 7))
    rejects(c, "polytope")


def test_a_basis_swapped(cert):
    c = copy.deepcopy(cert)
    pair = items(c, "polytope")[0]["pairs"][0]
    b = pair["bases"][0]
    b[0], b[-1] = b[-1], b[0]
    pair["bases"][0] = [b[0]] * len(b)  # a singular "basis"
    rejects(c, "basis")


def test_an_interval_widened(cert):
    c = copy.deepcopy(cert)
    iv = items(c, "polytope")[-1]["interval"]
    iv["upper"] = {"decimal": "0.25000000000000000", "minpoly": [-1, 4], "isolating": ["1/4", "1/4"],
                   "latex": "\\frac{1}{4}"}
    rejects(c, "interval")


def test_a_product_word_changed(cert):
    c = copy.deepcopy(cert)
    items(c, "spectral-product")[0]["word"] = "10"  # a rotation: not a Lyndon word
    rejects(c, "spectral-product")


def test_a_cell_decision_flipped(cert):
    c = copy.deepcopy(cert)
    cell = items(c, "spectral-product")[0]["cells"][-1]
    cell["refuted"] = not cell["refuted"]
    rejects(c, "refuted")


def test_a_charpoly_coefficient_changed(cert):
    c = copy.deepcopy(cert)
    chi = items(c, "spectral-product")[0]["charpoly"]
    chi[0] = ["1"] + chi[0][1:] if chi[0] != ["1"] else ["2"]
    rejects(c, "charpoly")


def test_a_word_dropped(cert):
    c = copy.deepcopy(cert)
    c["evidence"] = [e for e in c["evidence"] if not (e["kind"] == "spectral-product" and e["word"] == "01")]
    rejects(c, "Lyndon words")


def test_a_polytope_dropped_leaves_the_claim_unproved(cert):
    c = copy.deepcopy(cert)
    c["evidence"] = [e for e in c["evidence"] if e["kind"] != "polytope"]
    rejects(c, "claim.region")


def test_a_pair_coefficient_changed(cert):
    c = copy.deepcopy(cert)
    pair = items(c, "polytope")[0]["pairs"][1]
    pair["coefficients"][0] = ["1/3"]
    rejects(c, "coefficients")


def word(cert, w):
    return next(e for e in items(cert, "spectral-product") if e["word"] == w)


def test_a_critical_polynomial_changed(cert):
    c = copy.deepcopy(cert)
    crit = word(c, "01")["critical"]
    crit[2] = crit[2][:-1]
    rejects(c, "critical")


def test_a_breakpoint_dropped(cert):
    c = copy.deepcopy(cert)
    w = word(c, "01")
    w["breakpoints"], w["cells"] = [], w["cells"][:1]
    rejects(c, "a cell contains a root")


def test_a_pair_cell_flipped(cert):
    c = copy.deepcopy(cert)
    cell = items(c, "polytope")[0]["pairs"][0]["cells"][0]
    cell["norm"] = ">1" if cell["norm"] == "<1" else "<1"
    rejects(c, "norm")


def test_a_bernstein_interval_moved(cert):
    c = copy.deepcopy(cert)
    pair = next((p for e in items(c, "polytope") for p in e["pairs"] if p["bernstein"] is not None), None)
    if pair is None:
        pytest.skip("no Bernstein pair in this certificate")
    pair["bernstein"][0] = str(Fraction(pair["bernstein"][0]) - Fraction(1, 97))
    rejects(c, "coefficients")


def test_a_pair_missing(cert):
    c = copy.deepcopy(cert)
    p = items(c, "polytope")[0]
    p["pairs"] = p["pairs"][:-1]
    rejects(c, "pairs")


def test_vertices_that_do_not_span(cert):
    c = copy.deepcopy(cert)
    for v in items(c, "polytope")[0]["vertices"]:
        v[-1] = "0"
    rejects(c, "span")


def test_a_refuted_piece_widened(cert):
    c = copy.deepcopy(cert)
    r = next(r for r in c["claim"]["refuted"] if r["condition"] == "spectral-product")
    r["lower"] = {"decimal": "0.19000000000000000", "minpoly": [-19, 100], "isolating": ["19/100", "19/100"],
                  "latex": "\\frac{19}{100}"}
    rejects(c, "claim")
