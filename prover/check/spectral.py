"""The necessary condition ``spectral`` (DGL88 Corollary 3.3): ``rho(C_e) < 1`` (e = 0..m-1) for ΔD^l S.

Evidence kinds ``spectral`` (P(l) on the whole range, when ΔD^l S exists identically)
and ``spectral-point`` (rational values where ΔD^l S exists only there).

``spectral``: the breakpoints are roots of the nonzero critical polynomials
``chi(1)``, ``chi(-1)``, ``Res(chi, lambda^n chi(1/lambda))`` of ``C_0`` and ``C_1``
(:func:`prover.check.derive.critical_polys`), for all m control matrices of an m-ary scheme;
none has a root inside a cell, so
membership in P(l) is constant on a cell and decided at its sample by Schur-Cohn;
at a breakpoint some eigenvalue has modulus >= 1, so P(l) is the union of the
``inside`` cells.  The condition fails exactly off P(l) (and at the ``spectral-point``
values with ``inside`` false).
"""

from prover.check import derive as D
from prover.check.algebraic import Alg, cmp_ext, no_root_between, schur_cohn
from prover.check.algebraic_json import alg_from_json
from prover.check.evidence import FailingSet, item_fields
from prover.check.exact import divides, fail, field
from prover.check.necessary import sum_rule_gcd
from prover.check.regions import Interval, fmt, layout, piece_disjoint, piece_within


def spectral_region(item, where, claim):
    """Verify a ``spectral`` item; return (P(l) inside the range, its breakpoints, a line)."""
    item_fields(item, where, ("smoothness", "breakpoints", "cells"))
    if field(item, "smoothness", where, int) != claim.l:
        fail(f"{where}.smoothness", f"is not the claim's {claim.l}")
    Cs = item_limits(item, where, claim)
    crit = [p for C in Cs for p in D.critical_polys(C, where) if not p.is_zero()]
    bps, cells = layout(item, where, claim.rng, ("inside",))
    for i, b in enumerate(bps):
        if not any(divides(b.poly, p) for p in crit):
            fail(f"{where}.breakpoints[{i}]", f"{b!r} is not a root of a nonzero critical polynomial")
    region = []
    for cell in cells:
        w = f"{where}.cells[{cell.index}]"
        for i, p in enumerate(crit):
            if not no_root_between(p, cell.lo, cell.hi):
                fail(w, f"the nonzero critical polynomial {i} has a root inside the cell")
        inside = inside_at(Cs, cell.sample)
        if field(cell.data, "inside", w, bool) != inside:
            fail(f"{w}.inside", f"is {inside} at the sample {cell.sample} (Schur-Cohn on every chi_e)")
        if inside:  # the breakpoints themselves are never in P(l)
            region.append(Interval(cell.lo, cell.hi))
    return region, bps, f"spectral P({claim.l}): {len(Cs[0])}x{len(Cs[0])} control matrices, {len(bps)} breakpoints, " \
                        f"P = {fmt(region)}"


def item_limits(item, where, claim):
    """The cheap limits of a ``spectral`` item, before its work: the work of every critical
    polynomial, and at most as many breakpoints as they can have roots; returns the C_e."""
    Cs = D.control_matrices(D.difference_symbol(claim.alpha, claim.l, 1, claim.arity), claim.arity)
    for C in Cs:
        D.matrix_work(where, *D.critical_args(C))
    roots = sum(2 * len(C) * D.degree_of(C) + 2 * len(C) ** 2 * D.degree_of(C) for C in Cs)
    if len(field(item, "breakpoints", where, list)) > roots:
        fail(f"{where}.breakpoints", f"more than the {roots} roots the critical polynomials can have")
    return Cs


def limits(claim, items):
    """:func:`item_limits` of the ``spectral`` item, before anything else is verified."""
    if claim.exists:
        for i, item in items["spectral"][:1]:
            item_limits(item, f"evidence[{i}] (spectral l={claim.l})", claim)


def inside_at(Cs, v):
    """rho(C_e(v)) < 1 for every control matrix C_e, decided exactly."""
    return all(schur_cohn(D.charpoly_at(C, v)) for C in Cs)


def spectral_points(items, claim):
    """Where ΔD^l S exists only at rational values: one item per such value in the range."""
    G = sum_rule_gcd(claim.alpha, claim.l, claim.arity)
    want = [] if claim.exists or G.is_zero() or G.degree() < 1 else sorted(
        -f.coeffs()[0] / f.coeffs()[1] for f, _ in G.factor()[1] if f.degree() == 1)
    want = [v for v in want if cmp_ext(claim.rng[0], Alg.of(v)) < 0 < cmp_ext(claim.rng[1], Alg.of(v))]
    got = {}
    for i, item in items:
        where = f"evidence[{i}] (spectral-point)"
        item_fields(item, where, ("value", "inside"))
        v = alg_from_json(field(item, "value", where, dict), where + ".value").q
        if v is None or v in got:
            fail(f"{where}.value", "must be a rational, listed once")
        if v not in want:
            fail(f"{where}.value", f"ΔD^{claim.l} S does not exist only at {v}: no spectral-point item there")
        m = claim.arity
        Cs = D.control_matrices(D.difference_symbol(D.normalise(D.substitute(claim.alpha, v), m), claim.l, 1, m), m)
        inside = inside_at(Cs, 0)
        if field(item, "inside", where, bool) != inside:
            fail(f"{where}.inside", f"is {inside} at {v}")
        got[v] = inside
    if sorted(got) != want:
        fail("evidence", f"spectral-point items for {sorted(map(str, got))}, expected {list(map(str, want))}")
    return got


def verify(claim, items, conditions):
    """The failing set of ``spectral`` from the ``spectral`` and ``spectral-point`` items."""
    regions = items["spectral"]
    if len(regions) != claim.exists:
        fail("evidence", f"{len(regions)} spectral items, expected {int(claim.exists)} "
                         f"(ΔD^{claim.l} S {'exists' if claim.exists else 'does not exist'} identically)")
    P, bps, lines = None, [], []
    for i, item in regions:
        P, bps, line = spectral_region(item, f"evidence[{i}] (spectral l={claim.l})", claim)
        lines.append(line)
    points = spectral_points(items["spectral-point"], claim)

    def fails_on(piece):
        v = piece.rational_point()
        return (P is not None and piece_disjoint(piece, P)) or (v is not None and points.get(v) is False)

    def clear_on(piece):
        if P is not None:
            return piece_within(piece, P)
        # irrational values where ΔD^l S exists are not decided: not known to fail
        return piece.is_point() and (piece.lo.q is None or points.get(piece.lo.q) is True)

    return FailingSet(fails_on, clear_on, P, bps, lines)
