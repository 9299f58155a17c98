"""``prover-variety-certificate``: C^l of a two-parameter scheme can only hold on a curve f = 0,
at one point, or nowhere.

Re-derived from the ``scheme`` section (two free parameters, no substitutions; a catalog
scheme equal to the checker's catalog entry, a file scheme by its digest):

* the condition polynomials over Q[p1, p2] of C^l (DGL88 (2.21), (4.18), (4.22)):
  ``alpha(1) - m`` and the remainders of ``l + 1`` long divisions of the mask by
  ``sigma_m = 1 + z + ... + z^(m-1)`` (binary ``1 + z``);
* ``claim.curve.polynomial`` f is not constant, every condition is a rational multiple of f
  and at least one a nonzero multiple: the conditions hold exactly on f = 0, so C^l is
  refuted off it;
* ``claim.curve.substitution`` s (in the other parameter) solves f = 0 for
  ``claim.curve.solved_for`` x: f has degree 1 in x with a nonzero constant coefficient
  (so the solution is unique) and f(x := s) = 0 identically.

``on_curve.certificate`` (a plain ``.json`` file name): checking a file (``check_file``) also
verifies it, beside this one (:func:`check_linked`): the same source and l, the substitution
``[x, s]``, its normalised mask equal to this mask with x := s.

``claim.point`` instead: the conditions vanish at ``at = (x0, y0)`` and the cofactors
``q``, ``r`` (one rational per condition) give ``Σ q_i f_i = p1 - x0`` and
``Σ r_i f_i = p2 - y0`` identically, so every common zero is ``(x0, y0)``: C^l is refuted
elsewhere; ``at_point.certificate`` is verified beside it as the parameter-free certificate of
the scheme at the point.  ``claim.nowhere``: the cofactors give ``Σ q_i f_i = 1``, so the
conditions have no common zero and C^l is refuted everywhere (a Nullstellensatz certificate
of degree 0).
"""

import os

from flint import fmpq

from prover.check.catalog import catalog_scheme
from prover.check.exact import fail, field, integer, only_fields, short, strings, within
from prover.check.grammar import MPoly, parse_multi
from prover.check.limits import MAX_ARITY
from prover.check.scheme import scheme_digest
from prover.errors import InputError

FORMAT, VERSION = "prover-variety-certificate", 2
RETIRED = {1: "version 1 stated only curves; run `prover decide` again for version 2 (same curve claims)"}
_TOP = {"format", "version", "scheme", "claim", "on_curve", "at_point", "generator"}
_SCHEME = {"name", "source", "params", "declared_params", "substitutions", "arity", "even", "odd", "rules", "digest"}


def _mask(rules, names):
    """The normalised mask ``alpha_{e - m j} = rules[e][j]`` (ascending exponents up to m - 1)."""
    m, n = len(rules), len(rules[0])
    cs = [MPoly(names, {})] * (m * n)
    for e, rule in enumerate(rules):
        for j, c in enumerate(rule):
            cs[e - m * j + m * (n - 1)] = c
    return _strip(cs)


def _table_mask(table, names):
    """The normalised mask of the checker's catalog entry ``table`` (rules, even/odd or mask)."""
    lists = table["rules"] if "rules" in table else [table["even"], table["odd"]] if "even" in table else None
    if lists is None:
        return _strip([parse_multi(c, names, "catalog mask") for c in table["mask"]])
    return _mask([[parse_multi(c, names, "catalog rules") for c in r] for r in lists], names)


def _strip(cs):
    """``cs`` without identically zero coefficients at either end."""
    nonzero = [i for i, c in enumerate(cs) if c.terms]
    return cs[nonzero[0]:nonzero[-1] + 1] if nonzero else []


def _same(p, q):
    return p.terms == q.terms


def read_scheme(cert):
    """The verified two-parameter scheme: ``(name, (p1, p2), m, normalised mask)``."""
    sch = field(cert, "scheme", "top level", dict)
    only_fields(sch, "scheme", _SCHEME)
    name, source = field(sch, "name", "scheme", str), field(sch, "source", "scheme", str)
    params = strings(sch, "params", "scheme", "MAX_PARAMS")
    if len(params) != 2 or len(set(params)) != 2 or not all(p.isidentifier() for p in params):
        fail("scheme.params", f"must be two distinct parameter names, got {short(params)}")
    if field(sch, "declared_params", "scheme", list) != params or field(sch, "substitutions", "scheme", list):
        fail("scheme", "the two declared parameters must both be free (declared_params = params, no substitutions)")
    names = tuple(params)
    m = integer(sch, "arity", "scheme", 2, "MAX_ARITY") if "arity" in sch else 2
    if m > MAX_ARITY or (m == 2) != ("even" in sch):
        fail("scheme.arity", "a binary scheme has even/odd, an m-ary one (m > 2) arity and rules")
    texts = [strings(sch, "even", "scheme", "MAX_RULE_LENGTH"), strings(sch, "odd", "scheme", "MAX_RULE_LENGTH")] \
        if m == 2 else field(sch, "rules", "scheme", list)
    if len(texts) != m or any(not isinstance(r, list) or len(r) != len(texts[0]) or not r for r in texts):
        fail("scheme.rules", f"must be {m} nonempty coefficient lists of equal length")
    within("scheme.rules", "length", len(texts[0]), "MAX_RULE_LENGTH")
    rules = [[parse_multi(c, names, f"scheme.rules[{e}][{j}]") for j, c in enumerate(r)] for e, r in enumerate(texts)]
    if not rules[m - 1][0].terms:
        fail("scheme", "the last rule's first coefficient is identically zero (the scheme is not normalised)")
    alpha = _mask(rules, names)
    if source.startswith("catalog:"):
        table = catalog_scheme(source[len("catalog:"):])
        if table is None or name != source[len("catalog:"):] or table["params"] != params:
            fail("scheme.source", f"{short(source)} is not a two-parameter entry {short(name)} of the checker's catalog")
        want = _table_mask(table, names)
        if table.get("arity", 2) != m or len(want) != len(alpha) or not all(map(_same, want, alpha)):
            fail("scheme.even/odd" if m == 2 else "scheme.rules", f"differ from the catalog's {name}")
        if "digest" in sch:
            fail("scheme.digest", "a catalog scheme has no digest")
    elif source.startswith("file:"):
        coeffs = {"even": texts[0], "odd": texts[1]} if m == 2 else {"arity": m, "rules": texts}
        if field(sch, "digest", "scheme", str) != scheme_digest(coeffs):
            fail("scheme.digest", "is not the digest of the coefficient lists")
    else:
        fail("scheme.source", f"{short(source)} is neither 'catalog:NAME' nor 'file:PATH'")
    return name, names, m, alpha


def conditions(alpha, names, m, l):
    """``alpha(1) - m`` and the remainders of ``l + 1`` long divisions by ``sigma_m``."""
    out, cs = [sum(alpha, MPoly(names, {})) - MPoly.constant(names, m)], list(alpha)
    for _ in range(l + 1):
        if len(cs) < m:
            out += cs + [MPoly(names, {})] * (m - 1 - len(cs))
            cs = []
            continue
        q = [None] * (len(cs) - m + 1)
        for k in range(len(cs) - 1, m - 2, -1):
            q[k - m + 1] = c = cs[k]
            for i in range(k - m + 1, k + 1):
                cs[i] = cs[i] - c
        out += cs[:m - 1]
        cs = q
    return out


def multiple(p, f):
    """The rational r with p = r f, or None."""
    mono, c = next(iter(f.terms.items()))
    r = p.terms.get(mono, fmpq(0)) / c
    return r if _same(p, MPoly.constant(f.names, r) * f) else None


def _cofactors(data, where, names, count):
    """``count`` rationals (constants of the grammar) as MPoly constants."""
    if not isinstance(data, list) or len(data) != count or not all(isinstance(t, str) for t in data):
        fail(where, f"must be a list of {count} rationals, one per condition")
    out = []
    for k, t in enumerate(data):
        c = parse_multi(t, names, f"{where}[{k}]").constant_value()
        if c is None:
            fail(f"{where}[{k}]", f"{short(t)} is not a rational constant")
        out.append(c)
    return out


def _combination(qs, conds, names):
    total = MPoly(names, {})
    for q, f in zip(qs, conds):
        if q:
            total = total + MPoly.constant(names, q) * f
    return total


def _link(cert, key):
    on = field(cert, key, "top level", dict)
    only_fields(on, key, {"certificate"})
    link = field(on, "certificate", key, str)
    if not link.endswith(".json") or "/" in link or "\\" in link or link.startswith("."):
        fail(f"{key}.certificate", f"{short(link)} is not a plain .json file name")
    return link


def _check_point(cert, name, names, m, l, conds, head):
    pt = field(cert["claim"], "point", "claim", dict)
    only_fields(pt, "claim.point", {"at", "cofactors"})
    at = field(pt, "at", "claim.point", list)
    if len(at) != 2 or not all(isinstance(t, str) for t in at):
        fail("claim.point.at", "must be two rationals")
    x0, y0 = (parse_multi(t, names, "claim.point.at").constant_value() for t in at)
    if x0 is None or y0 is None:
        fail("claim.point.at", "must be two rational constants")
    qs = field(pt, "cofactors", "claim.point", list)
    if len(qs) != 2:
        fail("claim.point.cofactors", "must be two lists (for p1 - x0 and p2 - y0)")
    for k, (q, c) in enumerate(zip(qs, (x0, y0))):
        want = MPoly.variable(names, names[k]) - MPoly.constant(names, c)
        if not _same(_combination(_cofactors(q, f"claim.point.cofactors[{k}]", names, len(conds)), conds, names),
                     want):
            fail(f"claim.point.cofactors[{k}]", f"do not combine the conditions to {names[k]} - {c}")
    images = [MPoly.constant(names, x0), MPoly.constant(names, y0)]
    for k, f in enumerate(conds):
        if f.substitute(images, "claim.point.at").terms:
            fail("claim.point.at", f"condition {k} of C^{l} does not vanish at ({x0}, {y0})")
    if "on_curve" in cert:
        fail("on_curve", "a point claim links its certificate as at_point")
    link = _link(cert, "at_point")
    return head + [f"the cofactors write {names[0]} - {x0} and {names[1]} - {y0} as combinations of the "
                   f"{len(conds)} conditions of C^{l}, which vanish at ({x0}, {y0})",
                   f"C^{l} is refuted off the point {names[0]} = {x0}, {names[1]} = {y0} (sum rules, "
                   f"DGL88 (2.21), (4.22)); at it, see {link}"]


def _check_nowhere(cert, name, names, m, l, conds, head):
    nw = field(cert["claim"], "nowhere", "claim", dict)
    only_fields(nw, "claim.nowhere", {"cofactors"})
    qs = _cofactors(field(nw, "cofactors", "claim.nowhere", list), "claim.nowhere.cofactors", names, len(conds))
    if not _same(_combination(qs, conds, names), MPoly.constant(names, 1)):
        fail("claim.nowhere.cofactors", f"do not combine the conditions of C^{l} to 1")
    if "on_curve" in cert or "at_point" in cert:
        fail("claim.nowhere", "links no certificate")
    return head + [f"the cofactors write 1 as a combination of the {len(conds)} conditions of C^{l}: "
                   "they have no common zero",
                   f"C^{l} is refuted everywhere in the plane (sum rules, DGL88 (2.21), (4.22))"]


def check_variety(cert, version, kinds=None):
    only_fields(cert, "top level", _TOP)
    field(cert, "generator", "top level", dict)
    name, names, m, alpha = read_scheme(cert)
    cl = field(cert, "claim", "top level", dict)
    only_fields(cl, "claim", {"smoothness", "curve", "point", "nowhere"})
    l = integer(cl, "smoothness", "claim", 0, "MAX_SMOOTHNESS")
    shapes = [k for k in ("curve", "point", "nowhere") if k in cl]
    if len(shapes) != 1:
        fail("claim", "must state exactly one of curve, point, nowhere")
    head = [f"format {FORMAT}, version {version}",
            f"scheme {name!r}: {'binary' if m == 2 else str(m) + '-ary'}, parameters {', '.join(names)}; "
            "source and coefficients verified"]
    if shapes[0] == "point":
        return _check_point(cert, name, names, m, l, conditions(alpha, names, m, l), head)
    if shapes[0] == "nowhere":
        return _check_nowhere(cert, name, names, m, l, conditions(alpha, names, m, l), head)
    if "at_point" in cert:
        fail("at_point", "a curve claim links its certificate as on_curve")
    curve = field(cl, "curve", "claim", dict)
    only_fields(curve, "claim.curve", {"polynomial", "solved_for", "substitution"})
    f = parse_multi(field(curve, "polynomial", "claim.curve", str), names, "claim.curve.polynomial")
    if f.constant_value() is not None:
        fail("claim.curve.polynomial", "must not be a constant")
    ratios = [multiple(p, f) for p in conditions(alpha, names, m, l)]
    if None in ratios:
        fail("claim.curve.polynomial", f"condition {ratios.index(None)} of C^{l} (alpha(1) = {m}, sigma_{m}^{l + 1} | "
                                       "alpha) is not a rational multiple of it")
    if not any(ratios):
        fail("claim.curve.polynomial", f"the conditions of C^{l} hold identically, not only on the curve")
    x = field(curve, "solved_for", "claim.curve", str)
    if x not in names:
        fail("claim.curve.solved_for", f"{short(x)} is not a parameter {list(names)}")
    k = names.index(x)
    if any(e[k] > 1 or (e[k] == 1 and sum(e) > 1) for e in f.terms) or not any(e[k] for e in f.terms):
        fail("claim.curve.solved_for", f"the polynomial is not of degree 1 in {x} with a constant coefficient")
    text = field(curve, "substitution", "claim.curve", str)
    s = parse_multi(text, names, "claim.curve.substitution")
    if any(e[k] for e in s.terms):
        fail("claim.curve.substitution", f"must not contain {x}")
    images = [s if n == x else MPoly.variable(names, n) for n in names]
    if f.substitute(images, "claim.curve.substitution").terms:
        fail("claim.curve.substitution", f"{x} = {short(text)} does not solve {short(curve['polynomial'])} = 0")
    link = _link(cert, "on_curve")
    return head + [f"the {len(ratios)} conditions of C^{l} are rational multiples of f = {curve['polynomial']}, "
                   f"{sum(1 for r in ratios if r)} nonzero",
                   f"{x} = {text} solves f = 0",
                   f"C^{l} is refuted off the curve {curve['polynomial']} = 0 (sum rules, DGL88 (2.21), (4.22)); "
                   f"on it, see {link}"]


def check_linked(cert, path, check_certificate, read_certificate):
    """The lines of the linked certificate beside ``path`` (none for ``nowhere``), verified to be
    the restriction to the curve (``on_curve``) or the scheme at the point (``at_point``)."""
    name, names, m, alpha = read_scheme(cert)
    claim, l = cert["claim"], cert["claim"]["smoothness"]
    if "nowhere" in claim:
        return []
    if "curve" in claim:
        key, curve = "on_curve", claim["curve"]
        x, s = curve["solved_for"], parse_multi(curve["substitution"], names, "claim.curve.substitution")
        subs_want = {x: s}
        what = f"{x} = {curve['substitution']}"
    else:
        key, at = "at_point", claim["point"]["at"]
        subs_want = {n: parse_multi(t, names, "claim.point.at") for n, t in zip(names, at)}
        what = ", ".join(f"{n} = {t}" for n, t in zip(names, at))
    link = cert[key]["certificate"]
    try:
        other = read_certificate(os.path.join(os.path.dirname(path), link))
    except InputError as exc:
        fail(f"{key}.certificate", str(exc))
    if other.get("format") != "prover-certificate":
        fail(f"{key}.certificate", f"{short(link)} is not a prover-certificate")
    lines, sch = check_certificate(other), other["scheme"]
    subs = sch["substitutions"]
    got = (sch["source"], sch["declared_params"], other["claim"]["smoothness"], sorted(t for t, _ in subs))
    if got != (cert["scheme"]["source"], list(names), l, sorted(subs_want)) or \
            not all(_same(parse_multi(e, names, f"{key} substitution"), subs_want[t]) for t, e in subs):
        fail(f"{key}.certificate", f"{short(link)} is not the C^{l} certificate of {name} with {what}")
    images = [subs_want.get(n, MPoly.variable(names, n)) for n in names]
    want = _strip([c.substitute(images, key) for c in alpha])
    have = _mask([[parse_multi(c, names, f"{key} scheme") for c in r]
                  for r in ([sch["even"], sch["odd"]] if m == 2 else sch["rules"])], names)
    if len(want) != len(have) or not all(map(_same, want, have)):
        fail(f"{key}.certificate", f"the scheme of {short(link)} is not {name} with {what}")
    if key == "on_curve":
        return [f"on the curve: {link} verified ({len(lines)} steps), the scheme restricted to {what}"]
    return [f"at the point: {link} verified ({len(lines)} steps), the scheme at {what}"]
