"""The naive baseline a user would write with sympy alone (issue 5 benchmark).

For the 4-point scheme's Δ²S at L steps: build the L-step rows symbolically,
solve Σ|p| < 1 for each row with ``solve_univariate_inequality`` and intersect.
Run: ``python bench/naive_sympy.py [L]`` (default 3); prints the set and the time.
"""

import sys
import time

import sympy as sp


def main(steps: int = 3) -> None:
    w, z = sp.symbols("w z", real=True)
    # DGL88 (5.17): Δ²S = S([2w, 2w], [-w, 1/2 - 2w, -w]); symbol γ(z) = Σ a_l z^{-2l} + b_l z^{1-2l}
    a = [2 * w, 2 * w]
    b = [-w, sp.Rational(1, 2) - 2 * w, -w]
    gamma = sum(c * z ** (-2 * l) for l, c in enumerate(a)) + sum(c * z ** (1 - 2 * l) for l, c in enumerate(b))
    big = sp.expand(sp.prod([gamma.subs(z, z ** (2**k)) for k in range(steps)]))
    shift = 4 * 2**steps  # make it a polynomial in z
    coeffs: dict[int, list] = {}
    for (e,), c in sp.Poly(sp.expand(big * z**shift), z).terms():
        coeffs.setdefault((e - shift) % 2**steps, []).append(sp.expand(c))
    t0 = time.perf_counter()
    region = sp.S.Reals
    for r in sorted(coeffs):
        norm = sum(sp.Abs(c) for c in coeffs[r])
        region = region.intersect(sp.solve_univariate_inequality(norm < 1, w, relational=False))
    print(f"L = {steps}: {region}")
    print(f"time: {time.perf_counter() - t0:.2f} s for {len(coeffs)} rows")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 3)
