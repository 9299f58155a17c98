"""The walk over a ``prover-certificate`` (docs/certificate-format.md), re-deriving every claim.

Top level, scheme (:mod:`prover.check.scheme`), DGL's matrices and the restated
conditions (:mod:`prover.check.matrices`), the claim and its applicable difference
orders; then the evidence through the tables of :mod:`prover.check.kinds` — first the
necessary conditions (each returns where it fails), then the proof methods (each
returns what it proves); ``claim.region`` is the union of the proved regions,
``claim.points`` the proved values outside it, and the two-sided answer
(:mod:`prover.check.two_sided`) tiles the range.  The first failed step raises
CheckFailure naming the certificate field.
"""

from prover.check import derive as D
from prover.check.algebraic import NEG, POS, Alg, cmp_q
from prover.check.algebraic_json import alg_from_json
from prover.check.evidence import Claim
from prover.check.exact import NONE, fail, field, integer, only_fields, rational, short, top_level, within
from prover.check.limits import MAX_RESIDUES
from prover.check.matrices import check_conditions, check_matrices
from prover.check.regions import contains, fmt, region_eq, region_from_json, union
from prover.check.scheme import check_scheme
from prover.check.two_sided import check_two_sided

FORMAT, VERSION = "prover-certificate", 4
_TOP = {"format", "version", "scheme", "matrices", "claim", "conditions", "evidence", "notes", "generator"}
_CLAIM = {"smoothness", "steps", "max_steps", "steps_used", "diff", "param_range", "region", "proved", "points",
          "refuted", "undecided", "max_length"}


def read_claim(cert, alpha, param, m=2):
    """The claim's parameters, within the limits, and what the symbol (arity m) implies for them."""
    cl = field(cert, "claim", "top level", dict)
    only_fields(cl, "claim", _CLAIM)
    l = integer(cl, "smoothness", "claim", 0, "MAX_SMOOTHNESS")
    L = integer(cl, "steps", "claim", 1, "MAX_STEPS")
    diff, pr = field(cl, "diff", "claim", int, NONE), field(cl, "param_range", "claim", list, NONE)
    if m ** L > MAX_RESIDUES:
        fail("claim.steps", f"the {L}-step operator of a {m}-ary scheme has {m}^{L} rows, above the limit "
                            f"MAX_RESIDUES = {MAX_RESIDUES}")
    steps = list(range(1, L + 1)) if field(cl, "max_steps", "claim", bool) else [L]
    if field(cl, "steps_used", "claim", list) != steps:
        fail("claim.steps_used", f"must be {steps}")
    rng = (NEG, POS)
    if pr is not None:
        if param is None or len(pr) != 2:
            fail("claim.param_range", "must be [LO, HI] for a scheme with a free parameter")
        lo, hi = rational(pr[0], "claim.param_range[0]"), rational(pr[1], "claim.param_range[1]")
        if lo >= hi:
            fail("claim.param_range", f"empty range ({lo}, {hi})")
        rng = (Alg.of(lo), Alg.of(hi))
    consistent = (D.at_one(alpha) - m).is_zero()
    k = D.multiplicity(alpha, m)
    if diff is not None and not 1 <= diff <= len(alpha.coeffs):
        fail("claim.diff", f"must be null or a difference order in 1..{len(alpha.coeffs)}, got {diff}")
    T = max(k - l, 0) if consistent else 0
    ts = [t for t in range(1, T + 1) if diff in (None, t)]
    K = None
    if "max_length" in cl:  # optional: products of length 2..K are part of the evidence
        K = integer(cl, "max_length", "claim", 2, "MAX_PRODUCT_LENGTH")
        within("claim.max_length", f"the number {m}^{K} of words of length {K} over {m} matrices", m ** K,
               "MAX_PRODUCT_WORDS")
    return cl, Claim(alpha, param, l, steps, diff, rng, consistent, k, T, ts, consistent and k >= l + 1, K, m)


def evidence_items(cert, kinds):
    """The evidence items grouped by kind; an unknown kind is rejected by name."""
    items = {kind: [] for kind in kinds.evidence}
    for i, item in enumerate(field(cert, "evidence", "top level", list)):
        kind = field(item, "kind", f"evidence[{i}]", str)
        if kind not in items:
            fail(f"evidence[{i}].kind", f"unknown evidence kind {short(kind)} (known: {', '.join(kinds.evidence)})")
        items[kind].append((i, item))
    return items


def owned(items, kinds, name):
    """The items of the evidence kinds whose verifier is ``name``."""
    return {kind: items[kind] for kind, owner in kinds.evidence.items() if owner == name}


def check(cert, version, kinds):
    lines = [f"format {FORMAT}, version {version}"]
    top_level(cert, _TOP)

    info = check_scheme(cert, with_arity=True)
    m = info.arity
    alpha = D.scheme_symbol(list(info.rules))
    counts = "+".join(str(len(r)) for r in info.rules)
    lines.append(f"scheme {info.name!r}" + (f" (arity {m})" if m != 2 else "") + f": {counts} coefficients parsed, "
                 f"parameter {info.param}; source and name verified")
    cl, claim = read_claim(cert, alpha, info.param, m)
    items = evidence_items(cert, kinds)
    for name, limits in kinds.limits.items():  # the cheap work limits, before anything is evaluated
        limits(claim, owned(items, kinds, name))
    lines.append(check_matrices(cert, alpha, info.param, m))
    sigma = "(1+z)" if m == 2 else f"sigma_{m}"
    lines.append(f"alpha(1) = {m} {'identically' if claim.consistent else 'not identically'}, {sigma}^{claim.k} | "
                 f"alpha identically: applicable t = {claim.ts}")
    check_conditions(cert, claim, info.name)
    lines.append("conditions: consistency, sum rules and derived rules restated correctly")

    conditions = {}
    for name, verify in kinds.necessary.items():
        conditions[name] = verify(claim, owned(items, kinds, name), conditions)
        lines += conditions[name].lines
    proved = []
    for name, verify in kinds.methods.items():
        proved.append(verify(claim, owned(items, kinds, name), conditions))
        lines += proved[-1].lines

    region = union([p.region for p in proved])
    if not region_eq(region_from_json(field(cl, "region", "claim", list), "claim.region"), region):
        fail("claim.region", f"differs from the union of the proved regions {fmt(region)}")
    pts = sorted({v for p in proved for v in p.points if not contains(region, v)})
    given = [alg_from_json(e, f"claim.points[{i}]") for i, e in enumerate(field(cl, "points", "claim", list))]
    if len(given) != len(pts) or any(cmp_q(a, v) != 0 for a, v in zip(given, pts)):
        fail("claim.points", f"must be the proved isolated values outside the region: {[str(v) for v in pts]}")
    lines.append(f"claim C^{claim.l}: region {fmt(region)}" + (f", points {[str(v) for v in pts]}" if pts else ""))
    if not region_eq(region_from_json(field(cl, "proved", "claim", list), "claim.proved"), region):
        fail("claim.proved", "must equal claim.region")
    check_two_sided(cl, claim, region, pts, conditions)
    lines.append(f"two-sided answer: {len(cl['refuted'])} refuted and {len(cl['undecided'])} undecided pieces "
                 "verified (statements and theorems are the checker's own); with the proved part they tile the range")
    return lines
