"""Timings of the float L-step norm cascade (prover/methods/explore/numeric.py), which the
tests bound by counted work only (tests/test_numeric.py).  Measurements only, nothing is asserted.

    .venv/bin/python bench/bench_numeric.py        # 4-point ΔS, L = 1..20 at 3 and 21 grid points
"""

import time

import numpy as np

from prover.algebra.derive import derived_symbol
from prover.input.spec import load_scheme
from prover.methods.explore.numeric import coefficient_array, step_norms

if __name__ == "__main__":
    four = load_scheme("four-point").scheme
    gamma = derived_symbol(four.symbol, 0, 1)
    for grid in (np.array([-0.4, 1 / 16, 0.45]), np.linspace(-0.5, 0.5, 21)):
        coeffs = coefficient_array(gamma, grid)
        t = time.perf_counter()
        step_norms(coeffs, 20)
        print(f"4-point ΔS, L = 1..20 at {len(grid)} grid points: {time.perf_counter() - t:.2f} s")
