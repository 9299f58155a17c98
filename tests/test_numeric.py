"""Numerical norms and the regularity bracket (numerical, not a proof): agreement
with the exact rows, the 4-point scheme at w = 1/16 (Hölder exponent 2), the
L = 20 cascade, and the CLI (`sweep --numeric`, `bracket`)."""

import json

import numpy as np
import pytest
from flint import fmpq

from cli_helpers import run_cli
from prover.algebra.derive import derived_symbol, row_norm_at, step_rows
from prover.errors import InputError
from prover.methods.explore.numeric import (MAX_TERMS, NOTE, coefficient_array, jsr_lower, regularity_bracket,
                                            step_norms)
from prover.input.spec import load_scheme


@pytest.mark.parametrize("t", [1, 2])
def test_step_norms_agree_with_exact_rows(four_point, t):
    values = [fmpq(-3, 8), fmpq(0), fmpq(1, 16), fmpq(3, 10), fmpq(1, 2)]
    gamma = derived_symbol(four_point.symbol, 0, t)
    grid = np.array([float(v) for v in values])
    num = step_norms(coefficient_array(gamma, grid), 5)
    for L in range(1, 6):
        rows = step_rows(gamma, L)
        exact = [float(max(row_norm_at(r, v) for r in rows)) for v in values]
        assert np.allclose(num[L - 1], exact, rtol=1e-12, atol=1e-14)


def test_dgl88_discrepancy_value(four_point):
    # README: at w = 0.35 the ΔS two-step norm is 4w² + w + 1/4 = 1.09
    gamma = derived_symbol(four_point.symbol, 0, 1)
    assert step_norms(coefficient_array(gamma, np.array([0.35])), 2)[1, 0] == pytest.approx(1.09)


def test_jsr_lower_known():
    c0 = np.array([[[0.5, 1.0], [0.0, 0.25]]])
    c1 = np.array([[[0.25, 0.0], [1.0, 0.5]]])
    lo = jsr_lower(c0, c1, 6)
    # ρ(C_0) = 1/2; ρ(C_0 C_1)^{1/2} = sqrt(ρ([[1.125, .5], [.25, .125]])) > 1/2
    prod = c0[0] @ c1[0]
    assert lo[0] >= max(0.5, max(abs(np.linalg.eigvals(prod))) ** 0.5) - 1e-12
    # the bound never exceeds any norm bound: ‖C_i‖∞ <= 1.5
    assert lo[0] <= 1.5


def test_bracket_four_point_w_1_16_holder_2():
    # DD 4-point (w = 1/16): C¹, derivative Hölder 1 (critical exponent 2, Daubechies–Lagarias):
    # ρ(ΔDS) = 1/2, so the C⁰ bracket of the derivative scheme contains 1.
    spec = load_scheme("four-point", ["w=1/16"])
    b = regularity_bracket(spec.scheme, 1, np.array([0.0]), max_steps=16, length=10)
    assert b.lower[0] == pytest.approx(0.5, abs=1e-6) and b.lower[0] <= b.upper[0]
    assert 0.5 - 1e-6 <= 0.5 <= b.upper[0] and b.upper[0] < 0.62
    lo, hi = b.holder
    assert lo[0] <= 2 <= hi[0] + 1e-6 and lo[0] > 1.7
    assert (lo[0] - 1) <= 1 <= (hi[0] - 1) + 1e-6  # the derivative scheme's C⁰ bracket contains 1
    # with the largest K (ΔD³S exists at 1/16): the bracket is exactly [2, 2]
    b3 = regularity_bracket(spec.scheme, 3, np.array([0.0]), max_steps=8, length=6)
    assert b3.lower[0] == pytest.approx(2.0) and b3.upper[0] == pytest.approx(2.0)


def test_bracket_on_parameter_grid_is_ordered(four_point):
    grid = np.linspace(0.0, 0.2, 9)
    b = regularity_bracket(four_point, 1, grid, max_steps=10, length=8)
    assert np.all(b.lower <= b.upper + 1e-12)
    lo, hi = b.holder
    assert np.all(lo <= hi + 1e-12)
    assert hi[np.argmin(abs(grid - 0.0))] == pytest.approx(1.0, abs=1e-6)  # w = 0: linear interpolation


def test_bracket_needs_the_difference_scheme(four_point):
    with pytest.raises(InputError, match=r"\(1\+z\)\^3"):
        regularity_bracket(four_point, 2, np.array([0.0]))


def test_l20_cascade_within_the_work_limit(four_point):
    # counted work, not time (timings: bench/bench_numeric.py): L = 20 of the 4-point ΔS needs
    # 5 (2^20 - 1) + 1 coefficients per grid point (its symbol has 6), within MAX_TERMS, in chunks of at most
    # 2^23 numbers
    gamma = derived_symbol(four_point.symbol, 0, 1)
    grid = np.array([-0.4, 1 / 16, 0.45])
    coeffs = coefficient_array(gamma, grid)
    final = (coeffs.shape[1] - 1) * (2**20 - 1) + 1
    assert coeffs.shape[1] == 6 and final <= MAX_TERMS
    chunks = []
    norms = step_norms(coeffs, 20, tick=chunks.append)
    assert sum(chunks) == 3 and all(c * final <= 2**23 for c in chunks)
    root = norms[19] ** (1 / 20)
    assert np.all(root < 1)  # inside the necessary |w| < 1/2 these are contractive by L = 20
    assert 0.5 <= root[1] < 0.51  # ρ(ΔS) = 1/2 at w = 1/16 (approached like (c L)^{1/L} / 2)


def test_sweep_numeric_json():
    code, out, err = run_cli(["sweep", "four-point", "--smoothness", "0", "--steps", "1..6", "--numeric",
                              "--points", "11", "--param-range", "-1/2,1/2", "--json"])
    assert code == 0 and err == ""
    obj = json.loads(out)
    assert obj["numerical"] is True and obj["note"] == NOTE == "numerical, not a proof"
    assert len(obj["grid"]) == 11 and obj["grid"][0] == -0.5
    assert {(n["t"], n["steps"]) for n in obj["norms"]} == {(t, L) for t in (1, 2) for L in range(1, 7)}
    l1 = next(n for n in obj["norms"] if n["t"] == 1 and n["steps"] == 1)["norm_root"]
    assert l1[5] == pytest.approx(0.5)  # w = 0
    br = obj["bracket"]
    assert all(lo <= hi + 1e-12 for lo, hi in zip(br["rho_lower"], br["rho_upper"]))


def test_sweep_numeric_table_and_plot(tmp_path):
    png = tmp_path / "n.png"
    code, out, err = run_cli(["sweep", "four-point", "--smoothness", "1", "--steps", "1..8", "--numeric",
                              "--points", "21", "--plot", str(png), "--quiet"])
    assert code == 0 and err == ""
    assert "NUMERICAL, NOT A PROOF" in out and "Hölder exponent in" in out
    assert png.read_bytes()[:4] == b"\x89PNG"
    assert not list(tmp_path.glob("*.json"))  # numerical output writes no certificate


def test_bracket_cli(tmp_path):
    pngs = []
    for name in ("a.png", "b.png"):
        png = tmp_path / name
        code, out, err = run_cli(["bracket", "four-point", "--points", "21", "--steps", "10", "--length", "6",
                                  "--plot", str(png)])
        assert code == 0 and err == "" and "NUMERICAL, NOT A PROOF" in out and "ρ(ΔDS) in" in out
        pngs.append(png.read_bytes())
    assert pngs[0] == pngs[1]
    code, out, err = run_cli(["bracket", "four-point", "--set", "w=1/16", "--smoothness", "1", "--json"])
    obj = json.loads(out)
    assert obj["bracket"]["holder_lower"][0] <= 2 <= obj["bracket"]["holder_upper"][0] + 1e-6


@pytest.mark.parametrize("argv, needle", [
    (["bracket", "four-point", "--smoothness", "2"], "ΔD^2S needs (1+z)^3"),
    (["bracket", "four-point", "--steps", "40"], "2^40 coefficients per grid point); the largest allowed is 30"),
    (["bracket", "four-point", "--steps", "28"], "use fewer steps"),  # within MAX_NUMERIC_STEPS, over MAX_TERMS
    (["bracket", "four-point", "--set", "w=1/16", "--param-range", "0,1"], "no free parameter"),
    (["sweep", "four-point", "--smoothness", "2", "--steps", "1..3", "--numeric"], "--numeric needs"),
])
def test_numeric_bad_input(argv, needle):
    code, out, err = run_cli(argv)
    assert code == 2 and out == "" and err.count("\n") == 1 and needle in err
