"""The walk over a certificate (docs/certificate-format.md), re-deriving every claim.

Order: top level -> scheme -> claim -> applicable t -> spectral item (P(l)) ->
contractivity items -> isolated items -> claim.region and claim.points.
The first failed step raises CheckFailure naming it.
"""

from flint import fmpq, fmpq_poly

from . import derive as D
from .exact import (NEG, POS, Alg, alg_from_json, cmp_ext, cmp_q, const, fail,
                    no_root_between, parse_expr, poly, rational, schur_cohn, sgn)


# ------------------------------------------------------------------ JSON shape
def field(obj, key, where, *types):
    """``obj[key]``, which must exist and have one of ``types`` exactly (bool is not int)."""
    if not isinstance(obj, dict) or key not in obj:
        fail(where, f"missing field {key!r}")
    v = obj[key]
    if types and type(v) not in types:
        fail(where, f"field {key!r} has type {type(v).__name__}, expected {'/'.join(t.__name__ for t in types)}")
    return v


def strings(v, where):
    if not isinstance(v, list) or not all(isinstance(s, str) for s in v):
        fail(where, f"expected a list of strings, got {v!r}")
    return v


def divides(mp, p):
    return divmod(p, mp)[1].is_zero()


def show(x):
    return "-inf" if x == NEG else "+inf" if x == POS else repr(x)


# --------------------------------------------------------------------- regions
def region_from_json(lst, where):
    if not isinstance(lst, list):
        fail(where, f"a region must be a list, got {lst!r}")
    out = []
    for i, iv in enumerate(lst):
        w = f"{where}[{i}]"
        lo, hi = field(iv, "lower", w, dict, type(None)), field(iv, "upper", w, dict, type(None))
        lo = NEG if lo is None else alg_from_json(lo, w + " lower")
        hi = POS if hi is None else alg_from_json(hi, w + " upper")
        if cmp_ext(lo, hi) >= 0 or (out and cmp_ext(out[-1][1], lo) > 0):
            fail(w, "intervals must be nonempty, disjoint and sorted increasingly")
        out.append((lo, hi))
    return out


def region_eq(r1, r2):
    return len(r1) == len(r2) and all(cmp_ext(a, c) == 0 and cmp_ext(b, d) == 0
                                      for (a, b), (c, d) in zip(r1, r2))


def intersect(r1, r2):
    out, i, j = [], 0, 0
    while i < len(r1) and j < len(r2):
        lo = r1[i][0] if cmp_ext(r1[i][0], r2[j][0]) >= 0 else r2[j][0]
        hi = r1[i][1] if cmp_ext(r1[i][1], r2[j][1]) <= 0 else r2[j][1]
        if cmp_ext(lo, hi) < 0:
            out.append((lo, hi))
        if cmp_ext(r1[i][1], r2[j][1]) <= 0:
            i += 1
        else:
            j += 1
    return out


def union(regions):
    """Union of regions; intervals merge only when they overlap."""
    ivs = sorted([iv for r in regions for iv in r], key=_SortKey)
    out = []
    for lo, hi in ivs:
        if out and cmp_ext(lo, out[-1][1]) < 0:
            if cmp_ext(hi, out[-1][1]) > 0:
                out[-1] = (out[-1][0], hi)
        else:
            out.append((lo, hi))
    return out


class _SortKey:
    def __init__(self, iv):
        self.lo = iv[0]

    def __lt__(self, other):
        return cmp_ext(self.lo, other.lo) < 0


def fmt(region):
    return " U ".join(f"({show(a)}, {show(b)})" for a, b in region) or "empty"


def contains(region, v):
    return any(cmp_ext(a, Alg.of(v)) < 0 < cmp_ext(b, Alg.of(v)) for a, b in region)


# ------------------------------------------------------------------ cell layout
def breakpoints(lst, where, rng):
    if not isinstance(lst, list):
        fail(where, "breakpoints must be a list")
    bps = [alg_from_json(e, f"{where} breakpoint {i}") for i, e in enumerate(lst)]
    bounds = [rng[0]] + bps + [rng[1]]
    for i in range(len(bounds) - 1):
        if cmp_ext(bounds[i], bounds[i + 1]) >= 0:
            fail(where, f"breakpoints not strictly increasing inside the range at {show(bounds[i + 1])}")
    return bps, bounds


def cells(obj, where, bounds):
    cs = field(obj, "cells", where, list)
    if len(cs) != len(bounds) - 1:
        fail(where, f"{len(cs)} cells for {len(bounds) - 2} breakpoints")
    for j, cell in enumerate(cs):
        s = rational(field(cell, "sample", f"{where} cell {j}", str), f"{where} cell {j} sample")
        if not cmp_ext(bounds[j], Alg.of(s)) < 0 < cmp_ext(bounds[j + 1], Alg.of(s)):
            fail(f"{where} cell {j}", f"sample {s} is not inside ({show(bounds[j])}, {show(bounds[j + 1])})")
        yield j, cell, s, bounds[j], bounds[j + 1]


# -------------------------------------------------------------------- spectral
def check_spectral(item, where, alpha, rng):
    C0, C1 = D.control_matrices(D.difference_symbol(alpha, item["smoothness"], 1))
    crit = [p for C in (C0, C1) for p in D.critical_polys(C)]
    nonzero = [p for p in crit if not p.is_zero()]
    bps, bounds = breakpoints(field(item, "breakpoints", where, list), where, rng)
    for i, b in enumerate(bps):
        if not any(divides(b.poly, p) for p in nonzero):
            fail(f"{where} breakpoint {i}", f"{b!r} is not a root of a nonzero critical polynomial")
    region = []
    for j, cell, s, lo, hi in cells(item, where, bounds):
        w = f"{where} cell {j}"
        for i, p in enumerate(nonzero):
            if not no_root_between(p, lo, hi):
                fail(w, f"critical polynomial {i} has a root inside the cell")
        inside = schur_cohn(D.charpoly_at(C0, s)) and schur_cohn(D.charpoly_at(C1, s))
        if field(cell, "inside", w, bool) != inside:
            fail(w, f"inside is {inside} at the sample {s} (Schur-Cohn on chi_0, chi_1)")
        if inside:
            region.append((lo, hi))
    return region, f"{len(C0)}x{len(C0)} control matrices, {len(bps)} breakpoints"


# --------------------------------------------------------------- contractivity
def _mkey(p):
    return tuple(str(c) for c in p.coeffs())


def check_row(row, where, derived, rng, seen):
    res = field(row, "residues", where, list)
    where = f"{where} row residues {res}"
    if not res or any(type(r) is not int or not 0 <= r < len(derived) or r in seen for r in res):
        fail(where, f"residues must be distinct integers in 0..{len(derived) - 1} used once")
    seen.update(res)
    ents = [poly(p, f"{where} entry {i}") for i, p in enumerate(field(row, "entries", where, list))]
    if ents != derived[res[0]]:
        fail(where, f"entries are not the coefficients of residue {res[0]}: {[str(c) for c in derived[res[0]]]}")
    for r in res:
        if sorted(map(_mkey, derived[r])) != sorted(map(_mkey, ents)):
            fail(where, f"residue {r} has entries {[str(c) for c in derived[r]]}, another multiset")
    bps, bounds = breakpoints(field(row, "breakpoints", where, list), where, rng)
    norms, Ns = [], []
    for j, cell, s, lo, hi in cells(row, where, bounds):
        w = f"{where} cell {j}"
        signs = field(cell, "signs", w, list)
        if any(type(x) is not int for x in signs):
            fail(w, f"signs must be integers -1 or 1, got {signs!r}")
        actual = [sgn(e(s)) for e in ents]
        if signs != actual:
            fail(w, f"signs at the sample {s} are {actual}, not {signs}")
        N = sum((sg * e for sg, e in zip(signs, ents)), fmpq_poly([]))
        side = {1: ">1", -1: "<1", 0: "=1"}[sgn(N(s) - 1)]
        if field(cell, "norm", w, str) != side:
            fail(w, f"norm at the sample {s} is {N(s)} ({side}), not {cell['norm']}")
        for i, e in enumerate(ents):
            if not no_root_between(e, lo, hi):
                fail(w, f"entry {i} has a root inside the cell")
        if not no_root_between(N - 1, lo, hi):
            fail(w, "N - 1 has a root inside the cell")
        norms.append(side)
        Ns.append(N)
    at = field(row, "at_breakpoints", where, list)
    if len(at) != len(bps):
        fail(where, f"{len(at)} at_breakpoints for {len(bps)} breakpoints")
    for k, b in enumerate(bps):
        eq = divides(b.poly, Ns[k] - 1)
        if eq != divides(b.poly, Ns[k + 1] - 1) or (not eq and norms[k] != norms[k + 1]):
            fail(f"{where} breakpoint {k}", "the neighbouring cells disagree at the breakpoint")
        if at[k] != ("=1" if eq else norms[k]):
            fail(f"{where} breakpoint {k}", f"the norm there is {'=1' if eq else norms[k]}, not {at[k]!r}")
    region, start = [], None
    for j, side in enumerate(norms):
        if side == "<1":
            start = bounds[j] if start is None else start
            if j == len(bps) or at[j] != "<1":
                region.append((start, bounds[j + 1]))
                start = None
    return region


def check_contractivity(item, where, alpha, l, rng, P):
    t, L = item["t"], item["steps"]
    derived = D.lstep_rows(D.difference_symbol(alpha, l, t), L)
    seen, R = set(), [rng]
    rows = field(item, "rows", where, list)
    for row in rows:
        R = intersect(R, check_row(row, where, derived, rng, seen))
    if len(seen) != len(derived):
        fail(where, f"residues {sorted(set(range(len(derived))) - seen)} are in no row")
    if t >= 2:
        R = intersect(R, P)
    if not region_eq(region_from_json(field(item, "region", where, list), where + " region"), R):
        fail(where, f"region differs from the verified {fmt(R)}")
    return R, len(rows)


# -------------------------------------------------------------------- isolated
def isolated_expected(alpha, param, l, T, diff, steps, rng):
    """{(v, t, L)} for the rational values v where t (not identically applicable) holds."""
    t_min = diff if diff else T + 1
    if param is None or (diff and diff <= T):
        return set()
    G = sum(alpha[1], fmpq_poly([])) - 2
    for c in D.taylor_at_minus_one(alpha, l + t_min):
        G = G.gcd(c)
    out = set()
    for f, _ in G.factor()[1]:
        if f.degree() != 1:
            continue
        v = -f.coeffs()[0] / f.coeffs()[1]
        if rng[0] != NEG and not (cmp_ext(rng[0], Alg.of(v)) < 0 < cmp_ext(rng[1], Alg.of(v))):
            continue  # only values strictly inside the open param_range
        kv = D.multiplicity(D.substitute(alpha, v))
        ts = [diff] if diff else range(T + 1, kv - l + 1)
        out |= {(v, t, L) for t in ts if l + t <= kv for L in steps}
    return out


def isolated_values(alpha, v, l, t, L):
    """(norm, spectral_inside, proved) of Delta^t D^l S at w = v, all rational."""
    av = D.normalise(D.substitute(alpha, v))
    rows = D.lstep_rows(D.difference_symbol(av, l, t), L)
    norm = max(sum((abs(const(c)) for c in row), fmpq(0)) for row in rows)
    inside = None
    if t >= 2:
        C0, C1 = D.control_matrices(D.difference_symbol(av, l, 1))
        inside = schur_cohn(D.charpoly_at(C0, 0)) and schur_cohn(D.charpoly_at(C1, 0))
    return norm, inside, norm < 1 and (t == 1 or inside)


def check_isolated(item, where, alpha, l):
    a = alg_from_json(field(item, "value", where, dict), where + " value")
    t, L = item["t"], item["steps"]
    norm, inside, proved = isolated_values(alpha, a.q, l, t, L)
    if rational(field(item, "norm", where, str), where + " norm") != norm:
        fail(where, f"the {L}-step norm at {a.q} is {norm}, not {item['norm']}")
    if field(item, "spectral_inside", where, bool, type(None)) != inside:
        fail(where, f"spectral_inside at {a.q} is {inside}, not {item['spectral_inside']}")
    if field(item, "proved", where, bool) != proved:
        fail(where, f"proved is {proved}")
    return a.q, proved


# ------------------------------------------------------------------ the walk
def check(cert):
    lines = []
    if field(cert, "format", "top level", str) != "prover-certificate":
        fail("top level", f"format is {cert['format']!r}, not 'prover-certificate'")
    if field(cert, "version", "top level", int) != 1:
        fail("top level", f"unsupported version {cert['version']!r}")
    field(cert, "generator", "top level", dict)
    lines.append("format prover-certificate, version 1")

    # scheme
    sch = field(cert, "scheme", "top level", dict)
    for k in ("name", "source"):
        field(sch, k, "scheme", str)
    params = strings(field(sch, "params", "scheme", list), "scheme params")
    strings(field(sch, "declared_params", "scheme", list), "scheme declared_params")
    for s in field(sch, "substitutions", "scheme", list):
        if not (isinstance(s, list) and len(s) == 2 and all(isinstance(x, str) for x in s)):
            fail("scheme substitutions", f"{s!r} is not a [name, expr] pair")
    if len(params) > 1 or (params and not params[0].isidentifier()):
        fail("scheme params", f"{params!r}: at most one free parameter, a plain name")
    param = params[0] if params else None
    even = strings(field(sch, "even", "scheme", list), "scheme even")
    odd = strings(field(sch, "odd", "scheme", list), "scheme odd")
    if not even or len(even) != len(odd):
        fail("scheme", "even and odd must be nonempty and of equal length")
    ev = [parse_expr(c, param, f"scheme even[{i}]") for i, c in enumerate(even)]
    od = [parse_expr(c, param, f"scheme odd[{i}]") for i, c in enumerate(odd)]
    if od[0].is_zero():
        fail("scheme odd[0]", "b_0 is identically zero (scheme not normalised)")
    alpha = D.symbol(ev, od)
    lines.append(f"scheme {sch['name']!r}: {len(even)}+{len(odd)} coefficients parsed, "
                 f"parameter {param or 'none'}")

    # claim
    cl = field(cert, "claim", "top level", dict)
    l, L = field(cl, "smoothness", "claim", int), field(cl, "steps", "claim", int)
    diff = field(cl, "diff", "claim", int, type(None))
    if l < 0 or L < 1 or (diff is not None and diff < 1):
        fail("claim", "need smoothness >= 0, steps >= 1, diff >= 1 or null")
    steps = list(range(1, L + 1)) if field(cl, "max_steps", "claim", bool) else [L]
    if field(cl, "steps_used", "claim", list) != steps:
        fail("claim steps_used", f"expected {steps}")
    pr = field(cl, "param_range", "claim", list, type(None))
    rng = (NEG, POS)
    if pr is not None:
        if len(pr) != 2:
            fail("claim param_range", "must be [lo, hi]")
        lo, hi = (rational(x, "claim param_range") for x in pr)
        if lo >= hi:
            fail("claim param_range", f"empty range [{lo}, {hi}]")
        rng = (Alg.of(lo), Alg.of(hi))

    # applicable t
    consistent = (sum(alpha[1], fmpq_poly([])) - 2).is_zero()
    k = D.multiplicity(alpha)
    T = max(k - l, 0) if consistent else 0
    ts = [t for t in range(1, T + 1) if diff is None or t == diff]
    lines.append(f"alpha(1) = 2 {'identically' if consistent else 'not identically'}, "
                 f"(1+z)^{k} | alpha identically: applicable t = {ts}")

    # evidence
    evidence = field(cert, "evidence", "top level", list)
    kinds = {"spectral": [], "contractivity": [], "isolated": []}
    for i, item in enumerate(evidence):
        kind = field(item, "kind", f"evidence[{i}]", str)
        if kind not in kinds:
            fail(f"evidence[{i}]", f"unknown kind {kind!r}")
        if kind != "spectral":
            for key in ("t", "steps"):
                if field(item, key, f"evidence[{i}]", int) < 1:
                    fail(f"evidence[{i}]", f"{key} must be >= 1")
        kinds[kind].append((i, item))

    P = None
    need_spectral = any(t >= 2 for t in ts)
    if len(kinds["spectral"]) != int(need_spectral):
        fail("evidence", f"{len(kinds['spectral'])} spectral items, expected {int(need_spectral)}")
    for i, item in kinds["spectral"]:
        where = f"evidence[{i}] (spectral l={l})"
        if field(item, "smoothness", where, int) != l:
            fail(where, f"smoothness is not the claim's {l}")
        P, info = check_spectral(item, where, alpha, rng)
        lines.append(f"spectral P({l}): {info}, P = {fmt(P)}")

    want = {(t, s) for t in ts for s in steps}
    got = [(item["t"], item["steps"]) for _, item in kinds["contractivity"]]
    if len(set(got)) != len(got) or set(got) != want:
        fail("evidence", f"contractivity items for (t, L) = {sorted(got)}, expected {sorted(want)}")
    contributions = []
    for i, item in kinds["contractivity"]:
        where = f"evidence[{i}] (contractivity t={item['t']} L={item['steps']})"
        R, nrows = check_contractivity(item, where, alpha, l, rng, P)
        contributions.append(R)
        lines.append(f"contractivity t={item['t']} L={item['steps']}: {nrows} rows, region {fmt(R)}")

    want = isolated_expected(alpha, param, l, T, diff, steps, rng)
    got = []
    for i, item in kinds["isolated"]:
        a = alg_from_json(field(item, "value", f"evidence[{i}]", dict), f"evidence[{i}] value")
        got.append((a.q, item["t"], item["steps"]))
    if len(set(got)) != len(got) or set(got) != want:
        fail("evidence", f"isolated items for (value, t, L) = {sorted(map(str, got))}, "
                         f"expected {sorted(map(str, want))}")
    proved_values = set()
    for i, item in kinds["isolated"]:
        where = f"evidence[{i}] (isolated t={item['t']} L={item['steps']})"
        v, proved = check_isolated(item, where, alpha, l)
        if proved:
            proved_values.add(v)
        lines.append(f"isolated {param}={v} t={item['t']} L={item['steps']}: "
                     f"norm {item['norm']}, {'proved' if proved else 'not proved'}")

    region = union(contributions)
    if not region_eq(region_from_json(field(cl, "region", "claim", list), "claim region"), region):
        fail("claim region", f"differs from the union of the contributions {fmt(region)}")
    pts = sorted(v for v in proved_values if not contains(region, v))
    given = [alg_from_json(e, f"claim points[{i}]") for i, e in enumerate(field(cl, "points", "claim", list))]
    if len(given) != len(pts) or any(cmp_q(a, v) != 0 for a, v in zip(given, pts)):
        fail("claim points", f"expected the proved isolated values outside the region {[str(v) for v in pts]}")
    lines.append(f"claim C^{l}: region {fmt(region)}" + (f", points {[str(v) for v in pts]}" if pts else ""))
    return lines
