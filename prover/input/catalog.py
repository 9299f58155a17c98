"""Named schemes, usable wherever a scheme file is.

Each entry is the table a TOML scheme file would hold (coefficients as strings
in the :mod:`prover.input.spec` grammar) plus a one-line description and the source
of the rules.  Families are generated on demand: ``bspline-N``, ``dd-N``,
``k98-variational-R`` and the m-ary B-splines ``M-ary-bspline-N``
(``ternary-bspline-N`` and ``quaternary-bspline-N`` are the same schemes for
M = 3 and 4 under readable names).

Sources: DGL88 = Dyn, Gregory, Levin, *Analysis of uniform binary subdivision
schemes for curve design* (1988/1991); K98 = Kobbelt, *Using the discrete
Fourier transform to analyze the convergence of subdivision schemes* (1998);
HIDS02 = Hassan, Ivrissimtzis, Dodgson, Sabin, *An interpolating 4-point C²
ternary stationary subdivision scheme*, Comput. Aided Geom. Design 19 (2002)
1–18 (rules as in /work/shared/published.md P4 and /work/tools/literature.md;
the paper itself was not read); DD89 = Deslauriers, Dubuc, *Symmetric iterative
interpolation processes*, Constr. Approx. 5 (1989) 49–68 (the interpolatory
schemes "by Lagrange polynomials indexed by the size of the mask and the
arity", as Mustafa and Bashir, Int. J. Math. Math. Sci. 2013:893414, state
it); Dyn92 = Dyn, *Subdivision schemes in CAGD* (1992) (m-ary B-splines:
symbol ``σ_m(z)^{N+1} / m^N``, ``σ_m = 1 + z + … + z^{m-1}``).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from fractions import Fraction
from math import comb, prod
from typing import Callable

from prover.check.limits import MAX_ARITY
from prover.errors import InputError

MAX_FAMILY_N = 64
"""Largest N accepted in ``bspline-N`` and ``dd-N``."""


@dataclass(frozen=True)
class CatalogEntry:
    """A named scheme: DGL (2.1) rules ``even``/``odd``, m-ary ``rules`` or a ``mask`` from ``offset``."""

    name: str
    description: str
    citation: str
    params: tuple[str, ...] = ()
    even: tuple[str, ...] | None = None
    odd: tuple[str, ...] | None = None
    mask: tuple[str, ...] | None = None
    offset: int | None = None
    implicit: tuple[str, ...] | None = None
    """K98 (2): ``sum_k beta_k p_{2i+1+k} = 0`` (prover.algebra.implicit), beta from ``implicit_offset``."""
    implicit_offset: int | None = None
    arity: int = 2
    rules: tuple[tuple[str, ...], ...] | None = None
    """m-ary rules ``f_{mi+ε} = Σ_j rules[ε][j] f_{i+j}`` (m = ``arity``)."""

    def table(self) -> dict:
        """The entry as the table of an equivalent TOML scheme file."""
        out: dict = {"name": self.name, "params": list(self.params)}
        if self.arity != 2:
            out["arity"] = self.arity
        if self.implicit is not None:
            out["implicit"], out["implicit_offset"] = list(self.implicit), self.implicit_offset
        elif self.mask is not None:
            out["mask"], out["offset"] = list(self.mask), self.offset
        elif self.rules is not None:
            out["rules"] = [list(r) for r in self.rules]
        else:
            out["even"], out["odd"] = list(self.even), list(self.odd)
        return out


_FIXED = {
    e.name: e
    for e in (
        CatalogEntry(
            "four-point",
            "4-point interpolatory scheme with tension w",
            "DGL88 (2.4), (5.14)",
            ("w",),
            even=("0", "1", "0", "0"),
            odd=("-w", "1/2+w", "1/2+w", "-w"),
        ),
        CatalogEntry(
            "integrated-four-point",
            "integral of the 4-point scheme; Chaikin at w = 0",
            "DGL88 (5.20)",
            ("w",),
            even=("-w/2", "3/4+w/2", "1/4+w/2", "-w/2"),
            odd=("-w/2", "1/4+w/2", "3/4+w/2", "-w/2"),
        ),
        CatalogEntry(
            "linear",
            "piecewise linear interpolation",
            "DGL88 (5.11)",
            even=("1", "0"),
            odd=("1/2", "1/2"),
        ),
        CatalogEntry(
            "chaikin",
            "Chaikin's algorithm (quadratic B-spline)",
            "DGL88 (2.3)",
            even=("3/4", "1/4"),
            odd=("1/4", "3/4"),
        ),
        CatalogEntry(
            "corner-cutting",
            "corner cutting with parameters a, b (fix one with --set)",
            "DGL88 (5.1), (5.2)",
            ("a", "b"),
            even=("a", "1-a"),
            odd=("b", "1-b"),
        ),
        CatalogEntry(
            "dual-four-point",
            "Dyn-Floater-Hormann dual 4-point family: Chaikin at w = 0, the C2 dual 4-point scheme at w = 1/128",
            "Dyn, Floater, Hormann, MMCS Tromsø 2004 (2005)",
            ("w",),
            even=("-7*w", "3/4+9*w", "1/4+3*w", "-5*w"),
            odd=("-5*w", "1/4+3*w", "3/4+9*w", "-7*w"),
        ),
        CatalogEntry(
            "six-point",
            "Weissman's 6-point interpolatory family: 4-point (w = 1/16) at theta = 0, DD 6-point at theta = 3/256",
            "Weissman, M.Sc. thesis, Tel Aviv 1990",
            ("theta",),
            even=("0", "0", "1", "0", "0", "0"),
            odd=("theta", "-1/16-3*theta", "9/16+2*theta", "9/16+2*theta", "-1/16-3*theta", "theta"),
        ),
        CatalogEntry(
            "six-point-family",
            "the symmetric interpolatory 6-point family with parameters b, c: the 4-point scheme on c = 0 (b = -w), "
            "Weissman's family on b = -1/16-3c, DD 6-point at (-25/256, 3/256)",
            "the two-parameter family of issue 19 (Weissman 1990; Deslauriers-Dubuc 1989)",
            ("b", "c"),
            even=("0", "0", "1", "0", "0", "0"),
            odd=("c", "b", "1/2-b-c", "1/2-b-c", "b", "c"),
        ),
        CatalogEntry(
            "ternary-four-point",
            "HIDS ternary interpolatory 4-point family with parameter mu",
            "HIDS02 (rules of published.md P4; C^2 reported for 1/15 < mu < 1/9)",
            ("mu",),
            arity=3,
            rules=(("0", "1", "0", "0"),
                   ("-1/18-mu/6", "13/18+mu/2", "7/18-mu/2", "-1/18+mu/6"),
                   ("-1/18+mu/6", "7/18-mu/2", "13/18+mu/2", "-1/18-mu/6")),
        ),
        CatalogEntry(
            "quaternary-four-point",
            "quaternary interpolatory 4-point scheme (cubic Lagrange, Deslauriers-Dubuc)",
            "DD89 (arity 4, 4 points); Lian, Appl. Appl. Math. 3 (2008) 18-29",
            arity=4,
            rules=(("0", "1", "0", "0"),
                   ("-7/128", "105/128", "35/128", "-5/128"),
                   ("-1/16", "9/16", "9/16", "-1/16"),
                   ("-5/128", "35/128", "105/128", "-7/128")),
        ),
        CatalogEntry(
            "k98-implicit",
            "implicit interpolatory family (19) with parameter a = α, β = (5α-2)/3 (prover fourier only)",
            "K98 §7.1, (19)",
            ("a",),
            implicit=("a", "-(16*a - 1)/6", "(5*a - 2)/3", "1", "(5*a - 2)/3", "-(16*a - 1)/6", "a"),
            implicit_offset=-3,
        ),
    )
}


def lagrange_weights(n: int) -> list[Fraction]:
    """Weights at ``x = (n-1)/2`` of Lagrange interpolation on the nodes ``0..n-1``."""
    x = Fraction(n - 1, 2)
    return [prod((x - k) / (j - k) for k in range(n) if k != j) for j in range(n)]


def _bspline_rules(n: int) -> dict:
    """Mask ``binomial(n+1, k) / 2^n``, ``k = 0..n+1``: the symbol ``(1+z)^(n+1) / 2^n``."""
    return {"mask": tuple(str(Fraction(comb(n + 1, k), 2**n)) for k in range(n + 2)), "offset": 0}


def _dd_rules(n: int) -> dict:
    """Keep the old points (one 1 in the even rule); the odd rule is the Lagrange midpoint value."""
    return {
        "even": tuple("1" if j == n // 2 - 1 else "0" for j in range(n)),
        "odd": tuple(str(c) for c in lagrange_weights(n)),
    }


@dataclass(frozen=True)
class _Family:
    """Entries ``PREFIX-N`` for ``N = low, low + step, ..., MAX_FAMILY_N``.

    ``description`` is a format string in ``n``; ``rules(n)`` gives the
    :class:`CatalogEntry` fields of the coefficients.
    """

    pattern: str
    kind: str
    low: int
    step: int
    description: str
    citation: str
    rules: Callable[[int], dict]

    def entry(self, n: int) -> CatalogEntry:
        """The member with ``N = n`` (``n`` already validated)."""
        return CatalogEntry(
            self.pattern[:-1] + str(n), self.description.format(n=n), self.citation, **self.rules(n)
        )


def _variational_rules(n: int) -> dict:
    """K98 (12): ``Δ^{2R} p_{2i+1-R} = 0``, i.e. ``beta_k = (-1)^k binom(2R, R+k)``, ``k = -R..R``."""
    return {"implicit": tuple(str((-1) ** k * comb(2 * n, n + k)) for k in range(-n, n + 1)),
            "implicit_offset": -n}


def _mary_bspline_rules(m: int, n: int) -> dict:
    """Mask of ``σ_m(z)^(n+1) / m^n`` from ``z^0`` (Dyn92: the m-ary uniform B-spline of degree n)."""
    coeffs = [1]
    for _ in range(n + 1):
        out = [0] * (len(coeffs) + m - 1)
        for i, c in enumerate(coeffs):
            for k in range(m):
                out[i + k] += c
        coeffs = out
    return {"arity": m, "mask": tuple(str(Fraction(c, m**n)) for c in coeffs), "offset": 0}


_MARY_NAMES = {3: "ternary", 4: "quaternary"}
"""Readable names of the arities with an alias family (``ternary-bspline-N`` = ``3-ary-bspline-N``)."""

_MARY_BSPLINE = re.compile(r"(?:([0-9]+)-ary|(ternary|quaternary))-bspline-(.*)")
MARY_BSPLINE_PATTERN = "M-ary-bspline-N"


def _mary_bspline(name: str) -> CatalogEntry | None:
    """The m-ary B-spline called ``name`` (``M-ary-bspline-N``, ``ternary-bspline-N``,
    ``quaternary-bspline-N``), None if ``name`` does not have that form; InputError for a
    bad M or N."""
    match = _MARY_BSPLINE.fullmatch(name)
    if match is None:
        return None
    digits, word, text = match.groups()
    if digits is not None:
        m = int(digits) if re.fullmatch(r"[1-9][0-9]*", digits) else None
        if m is None or not 2 <= m <= MAX_ARITY:
            raise InputError(f"{name!r}: in {MARY_BSPLINE_PATTERN}, M must be an integer from 2 to {MAX_ARITY}")
    else:
        m = {v: k for k, v in _MARY_NAMES.items()}[word]
    n = int(text) if re.fullmatch(r"[1-9][0-9]*", text) else None
    if n is None or n > MAX_FAMILY_N:
        raise InputError(f"{name!r}: in {MARY_BSPLINE_PATTERN}, N must be an integer from 1 to {MAX_FAMILY_N}")
    return CatalogEntry(name, f"{m}-ary uniform B-spline of degree {n}",
                        "Dyn92 (symbol sigma_m(z)^(N+1) / m^N)", **_mary_bspline_rules(m, n))


_FAMILIES = (
    _Family(
        "bspline-N", "an integer", 1, 1,
        "uniform B-spline of degree {n}",
        "DGL88 §5.2 (repeated integration; (5.13) for N = 3)",
        _bspline_rules,
    ),
    _Family(
        "dd-N", "an even integer", 2, 2,
        "Deslauriers-Dubuc {n}-point interpolatory scheme",
        "Deslauriers & Dubuc (1989); K98 Table 1 (order k = N/2)",
        _dd_rules,
    ),
    _Family(
        "k98-variational-R", "an integer", 1, 1,
        "variational implicit scheme minimising ||Δ^{n} P|| (Euler-Lagrange (12); prover fourier only)",
        "K98 §7.2, (12), (13)",
        _variational_rules,
    ),
)


def _family(name: str) -> tuple[_Family, str] | None:
    """``(family, N text)`` if ``name`` has the form ``PREFIX-N`` of a family, else ``None``."""
    for family in _FAMILIES:
        prefix = family.pattern[:-1]
        if name.startswith(prefix):
            return family, name[len(prefix):]
    return None


def catalog_names() -> list[str]:
    """The catalog's names, with the families as the patterns ``bspline-N``, ``dd-N``, …"""
    return [*_FIXED, *(f.pattern for f in _FAMILIES), MARY_BSPLINE_PATTERN,
            *(f"{w}-bspline-N" for w in _MARY_NAMES.values())]


def is_catalog_name(name: str) -> bool:
    """Whether ``name`` is a fixed entry or has the form of a family member (``bspline-…``)."""
    return name in _FIXED or _family(name) is not None or _MARY_BSPLINE.fullmatch(name) is not None


def catalog_entry(name: str) -> CatalogEntry:
    """The entry called ``name``; raises :class:`~prover.errors.InputError` if there is none.

    For a family, ``N`` must be a plain decimal integer of the right kind,
    at most :data:`MAX_FAMILY_N`.
    """
    if name in _FIXED:
        return _FIXED[name]
    mary = _mary_bspline(name)
    if mary is not None:
        return mary
    family = _family(name)
    if family is None:
        raise InputError(f"no scheme {name!r} in the catalog (names: {', '.join(catalog_names())})")
    family, text = family
    n = int(text) if re.fullmatch(r"[0-9]+", text) else None
    if n is None or not family.low <= n <= MAX_FAMILY_N or (n - family.low) % family.step:
        raise InputError(f"{name!r}: in {family.pattern}, N must be {family.kind} from {family.low} to {MAX_FAMILY_N}")
    return family.entry(n)


def catalog_help() -> str:
    """One line per catalog name with its description and source, for ``--help``."""
    rows = [(e.name, e.description, e.citation) for e in _FIXED.values()]
    rows += [(f.pattern, f.description.format(n="N"), f.citation) for f in _FAMILIES]
    rows.append((MARY_BSPLINE_PATTERN, "M-ary uniform B-spline of degree N (M = 2..10; "
                 "also ternary-bspline-N, quaternary-bspline-N)", "Dyn92"))
    width = max(len(r[0]) for r in rows)
    return "\n".join(f"{n.ljust(width)}  {d} [{c}]" for n, d, c in rows)
