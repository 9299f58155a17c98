"""The checker's own catalog of named schemes (``scheme.source = "catalog:NAME"``).

Written from the papers, independently of ``prover.input.catalog``; coefficients are
strings of the coefficient grammar in the declared parameters:

* ``four-point`` DGL88 (2.4), (5.14); ``integrated-four-point`` (5.20); ``linear`` (5.11);
  ``chaikin`` (2.3); ``corner-cutting`` (5.1), (5.2) with parameters a, b: rules
  ``even`` = a_0.., ``odd`` = b_0.. of DGL (2.1);
* ``dual-four-point`` (Dyn-Floater-Hormann 2005) with parameter w; ``six-point`` (Weissman
  1990) with parameter theta;
* ``bspline-N`` (N = 1..64): the mask ``binom(N+1, k)/2^N``, ``k = 0..N+1``, i.e. the symbol
  ``(1+z)^(N+1)/2^N`` from ``z^0``;
* ``dd-N`` (N = 2, 4, .., 64, Deslauriers-Dubuc): ``a = e_(N/2-1)`` (keep the old points),
  ``b_j`` = the Lagrange weights of the nodes ``0..N-1`` at ``(N-1)/2``;
* ``k98-implicit`` (K98 (19)) and ``k98-variational-R`` (R = 1..64, K98 (12):
  ``beta_k = (-1)^k binom(2R, R+k)``, ``k = -R..R``): implicit rules (K98 (2)) from ``implicit_offset``;
* ``ternary-four-point`` (arity 3, parameter mu; Hassan, Ivrissimtzis, Dodgson, Sabin, CAGD 19
  (2002), as /work/shared/published.md P4 writes it): ``p_{3i} = p_i``,
  ``p_{3i+1} = a_0 p_{i-1} + a_1 p_i + a_2 p_{i+1} + a_3 p_{i+2}``, ``p_{3i+2}`` the mirror image,
  ``a = (-1/18 - mu/6, 13/18 + mu/2, 7/18 - mu/2, -1/18 + mu/6)``; window ``p_{i-1..i+2}``;
* ``quaternary-four-point`` (arity 4; Deslauriers-Dubuc 1989): ``f_{4i+e}`` is the cubic
  interpolating ``f_i..f_{i+3}`` at the nodes -1, 0, 1, 2, evaluated at ``e/4``;
* ``M-ary-bspline-N`` (M = 2..10, N = 1..64; also ``ternary-bspline-N``, ``quaternary-bspline-N``
  for M = 3, 4; Dyn 1992): the mask of ``sigma_M(z)^(N+1) / M^N`` from ``z^0``,
  ``sigma_M = 1 + z + ... + z^(M-1)``.

A mask is normalised by the caller as every scheme is: shifted so that the
highest exponent of the symbol is 1 (``b_0`` not identically zero).
"""

import re
from fractions import Fraction
from math import comb

MAX_FAMILY_N = 64

_FIXED = {
    "four-point": {"params": ["w"], "even": ["0", "1", "0", "0"], "odd": ["-w", "1/2+w", "1/2+w", "-w"]},
    "integrated-four-point": {"params": ["w"], "even": ["-w/2", "3/4+w/2", "1/4+w/2", "-w/2"],
                              "odd": ["-w/2", "1/4+w/2", "3/4+w/2", "-w/2"]},
    "linear": {"params": [], "even": ["1", "0"], "odd": ["1/2", "1/2"]},
    "chaikin": {"params": [], "even": ["3/4", "1/4"], "odd": ["1/4", "3/4"]},
    "corner-cutting": {"params": ["a", "b"], "even": ["a", "1-a"], "odd": ["b", "1-b"]},
    # Dyn-Floater-Hormann 2005: p_2i = -7w p_(i-1) + (3/4+9w) p_i + (1/4+3w) p_(i+1) - 5w p_(i+2), mirrored
    "dual-four-point": {"params": ["w"], "even": ["-7*w", "3/4+9*w", "1/4+3*w", "-5*w"],
                        "odd": ["-5*w", "1/4+3*w", "3/4+9*w", "-7*w"]},
    # Weissman 1990: p_(2i+1) = theta(p_(i-2)+p_(i+3)) - (1/16+3theta)(p_(i-1)+p_(i+2)) + (9/16+2theta)(p_i+p_(i+1))
    "six-point": {"params": ["theta"], "even": ["0", "0", "1", "0", "0", "0"],
                  "odd": ["theta", "-1/16-3*theta", "9/16+2*theta", "9/16+2*theta", "-1/16-3*theta", "theta"]},
    # issue 19: p_(2i+1) = c(p_(i-2)+p_(i+3)) + b(p_(i-1)+p_(i+2)) + (1/2-b-c)(p_i+p_(i+1)); the 4-point scheme on
    # c = 0 (b = -w), Weissman's family on b = -1/16-3c, DD 6-point at (-25/256, 3/256)
    "six-point-family": {"params": ["b", "c"], "even": ["0", "0", "1", "0", "0", "0"],
                         "odd": ["c", "b", "1/2-b-c", "1/2-b-c", "b", "c"]},
    "k98-implicit": {"params": ["a"], "implicit_offset": -3,
                     "implicit": ["a", "-(16*a - 1)/6", "(5*a - 2)/3", "1", "(5*a - 2)/3", "-(16*a - 1)/6", "a"]},
}


def _lagrange_midpoint(n):
    """Weights at ``(n-1)/2`` of Lagrange interpolation on the nodes ``0..n-1``."""
    x = Fraction(n - 1, 2)
    out = []
    for j in range(n):
        w = Fraction(1)
        for k in range(n):
            if k != j:
                w *= (x - k) / (j - k)
        out.append(w)
    return out


def _ternary_four_point():
    a = ["-1/18-mu/6", "13/18+mu/2", "7/18-mu/2", "-1/18+mu/6"]
    return {"params": ["mu"], "arity": 3, "rules": [["0", "1", "0", "0"], a, a[::-1]]}


def _lagrange_at(nodes, x):
    """Weights of Lagrange interpolation on ``nodes`` at ``x``."""
    out = []
    for j in nodes:
        w = Fraction(1)
        for k in nodes:
            if k != j:
                w *= (x - k) / (j - k)
        out.append(w)
    return out


def _quaternary_four_point():
    return {"params": [], "arity": 4,
            "rules": [[str(w) for w in _lagrange_at([-1, 0, 1, 2], Fraction(e, 4))] for e in range(4)]}


def _mary_bspline(m, n):
    """Coefficients of sigma_m(z)^(n+1) / m^n, ascending: the number of ways to write k as a sum of
    n + 1 digits 0..m-1, divided by m^n."""
    counts = [1]
    for _ in range(n + 1):
        counts = [sum(counts[k - d] for d in range(m) if 0 <= k - d < len(counts)) for k in range(len(counts) + m - 1)]
    return {"params": [], "arity": m, "mask": [str(Fraction(c, m ** n)) for c in counts], "offset": 0}


def _bspline(n):
    return {"params": [], "mask": [str(Fraction(comb(n + 1, k), 2**n)) for k in range(n + 2)], "offset": 0}


def _dd(n):
    return {"params": [], "even": ["1" if j == n // 2 - 1 else "0" for j in range(n)],
            "odd": [str(c) for c in _lagrange_midpoint(n)]}


def _variational(r):
    return {"params": [], "implicit": [str((-1) ** k * comb(2 * r, r + k)) for k in range(-r, r + 1)],
            "implicit_offset": -r}


# prefix, smallest N, step, rules
_FAMILIES = (("bspline-", 1, 1, _bspline), ("dd-", 2, 2, _dd), ("k98-variational-", 1, 1, _variational))


_MARY = re.compile(r"(?:([2-9]|10)-ary|(ternary|quaternary))-bspline-([1-9][0-9]*)")


def catalog_scheme(name):
    """The table of the catalog scheme ``name`` (canonical spelling, e.g. ``dd-4``), or None."""
    if name in _FIXED:
        return _FIXED[name]
    if name == "ternary-four-point":
        return _ternary_four_point()
    if name == "quaternary-four-point":
        return _quaternary_four_point()
    match = _MARY.fullmatch(name)
    if match:
        m = int(match.group(1)) if match.group(1) else {"ternary": 3, "quaternary": 4}[match.group(2)]
        n = int(match.group(3))
        return _mary_bspline(m, n) if n <= MAX_FAMILY_N else None
    for prefix, low, step, rules in _FAMILIES:
        text = name[len(prefix):]
        if name.startswith(prefix) and re.fullmatch(r"[1-9][0-9]*", text):
            n = int(text)
            if low <= n <= MAX_FAMILY_N and (n - low) % step == 0:
                return rules(n)
    return None
