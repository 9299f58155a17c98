"""Tests of prover.input.catalog: the named schemes and their published rules."""

from fractions import Fraction

import pytest
from flint import fmpq_poly
from hypothesis import given, strategies as st

from prover.input.catalog import (
                                  MAX_FAMILY_N,
                                  catalog_entry,
                                  catalog_help,
                                  catalog_names,
                                  is_catalog_name,
                                  lagrange_weights,
                                  )
from prover.errors import InputError
from prover.algebra.scheme import one_plus_z_power
from prover.input.spec import load_scheme


def rules(ref, sets=()):
    return load_scheme(ref, sets).scheme.rules()


def q(x):
    """A constant fmpq_poly from a Fraction or int."""
    x = Fraction(x)
    return fmpq_poly([x.numerator]) / x.denominator


W = fmpq_poly([0, 1])


def test_names():
    assert catalog_names() == [
        "four-point",
        "integrated-four-point",
        "linear",
        "chaikin",
        "corner-cutting",
        "dual-four-point",
        "six-point",
        "six-point-family",
        "ternary-four-point",
        "quaternary-four-point",
        "k98-implicit",
        "bspline-N",
        "dd-N",
        "k98-variational-R",
        "M-ary-bspline-N",
        "ternary-bspline-N",
        "quaternary-bspline-N",
    ]
    assert all(is_catalog_name(n) for n in ("four-point", "bspline-7", "dd-x"))
    assert not is_catalog_name("four-points")
    help_text = catalog_help()
    for name in catalog_names():
        assert name in help_text
    assert "DGL88 (5.20)" in help_text


@pytest.mark.parametrize("name", ["four-point", "integrated-four-point", "linear", "chaikin", "bspline-5", "dd-8"])
def test_every_entry_loads_and_is_consistent(name):
    spec = load_scheme(name)
    assert spec.source == f"catalog:{name}"
    # DGL88 (2.21): alpha(1) = 2 and alpha(-1) = 0, identically in the parameter.
    assert spec.scheme.symbol.at_one() == 2
    assert spec.scheme.symbol.at_minus_one() == 0


def test_entries_have_citations():
    for name in ("four-point", "integrated-four-point", "linear", "chaikin", "corner-cutting", "bspline-3", "dd-4"):
        entry = catalog_entry(name)
        assert entry.description and entry.citation
        assert entry.name == name


def test_four_point():
    # DGL88 (2.4) / (5.14)
    a, b = rules("four-point")
    assert a == [0, 1, 0, 0]
    assert b == [-W, q(Fraction(1, 2)) + W, q(Fraction(1, 2)) + W, -W]


def test_integrated_four_point():
    # DGL88 (5.20)
    a, b = rules("integrated-four-point")
    h = W / 2
    assert a == [-h, q(Fraction(3, 4)) + h, q(Fraction(1, 4)) + h, -h]
    assert b == [-h, q(Fraction(1, 4)) + h, q(Fraction(3, 4)) + h, -h]
    # DGL88 (5.20): at w = 0 it is the quadratic B-spline (Chaikin).
    assert load_scheme("integrated-four-point", ["w=0"]).scheme.symbol == load_scheme("chaikin").scheme.symbol


def test_linear_and_chaikin():
    assert rules("linear") == ([1, 0], [q(Fraction(1, 2)), q(Fraction(1, 2))])  # DGL88 (5.11)
    assert rules("chaikin") == ([q(Fraction(3, 4)), q(Fraction(1, 4))], [q(Fraction(1, 4)), q(Fraction(3, 4))])  # DGL88 (2.3)


def test_corner_cutting():
    # DGL88 (5.1)/(5.2) with beta = 1/4, alpha = 3/4 is Chaikin (DGL88 §5.1).
    spec = load_scheme("corner-cutting", ["a=3/4", "b=1/4"])
    assert spec.scheme.rules() == rules("chaikin")
    assert catalog_entry("corner-cutting").params == ("a", "b")


def test_bsplines():
    assert rules("bspline-1") == rules("linear")  # DGL88 (5.11)
    assert rules("bspline-2") == rules("chaikin")  # DGL88 (2.3)
    # DGL88 (5.13): the cubic B-spline.
    assert rules("bspline-3") == (
        [q(Fraction(1, 2)), q(Fraction(1, 2)), 0],
        [q(Fraction(1, 8)), q(Fraction(3, 4)), q(Fraction(1, 8))],
    )


@given(st.integers(1, MAX_FAMILY_N))
def test_bspline_symbol(n):
    # The degree-n B-spline has symbol (1+z)^(n+1) / 2^n up to a shift (DGL88 §5.2).
    symbol = load_scheme(f"bspline-{n}").scheme.symbol
    expected = one_plus_z_power(n + 1).scale(q(Fraction(1, 2**n)))
    assert symbol.coeffs == expected.coeffs


def test_deslauriers_dubuc():
    assert rules("dd-2") == rules("linear")
    assert rules("dd-4") == rules("four-point", ["w=1/16"])
    assert rules("dd-4")[1] == [q(Fraction(-1, 16)), q(Fraction(9, 16)), q(Fraction(9, 16)), q(Fraction(-1, 16))]
    a, b = rules("dd-6")
    assert a == [0, 0, 1, 0, 0, 0]
    assert b == [q(Fraction(c)) for c in ("3/256", "-25/256", "75/128", "75/128", "-25/256", "3/256")]


@given(st.integers(1, MAX_FAMILY_N // 2))
def test_deslauriers_dubuc_properties(k):
    n = 2 * k
    weights = lagrange_weights(n)
    assert sum(weights) == 1
    assert weights == weights[::-1]
    # Exact on polynomials of degree < n: sum_j w_j j^d = ((n-1)/2)^d.
    for d in range(n):
        assert sum(w * j**d for j, w in enumerate(weights)) == Fraction(n - 1, 2) ** d
    even, _ = load_scheme(f"dd-{n}").scheme.rules()
    assert even == [1 if j == k - 1 else 0 for j in range(n)]  # interpolatory


@pytest.mark.parametrize(
    "name, fragment",
    [
        ("bspline-0", "N must be an integer from 1 to"),
        ("bspline-x", "N must be an integer from 1 to"),
        ("bspline--1", "N must be an integer"),
        ("bspline-", "N must be an integer"),
        (f"bspline-{MAX_FAMILY_N + 1}", f"to {MAX_FAMILY_N}"),
        ("dd-3", "N must be an even integer from 2 to"),
        ("dd-0", "N must be an even integer"),
        ("dd-N", "N must be an even integer"),
    ],
)
def test_bad_family_names(name, fragment):
    for lookup in (catalog_entry, load_scheme):
        with pytest.raises(InputError) as info:
            lookup(name)
        assert repr(name) in str(info.value)
        assert fragment in str(info.value)


def test_unknown_name():
    with pytest.raises(InputError, match="no scheme 'sixteen-point' in the catalog"):
        catalog_entry("sixteen-point")


def test_table_is_a_valid_file(tmp_path):
    # A catalog entry written out as TOML loads to the same scheme.
    entry = catalog_entry("integrated-four-point")
    table = entry.table()
    lines = [f'name = "{table["name"]}"', f"params = {table['params']!r}".replace("'", '"')]
    for key in ("even", "odd"):
        lines.append(f"{key} = [{', '.join(repr(c).replace(chr(39), chr(34)) for c in table[key])}]")
    path = tmp_path / "entry.toml"
    path.write_text("\n".join(lines) + "\n")
    assert load_scheme(str(path)).scheme == load_scheme("integrated-four-point").scheme
