"""The conclusion of a certificate as a reader sees it: proved (region, points),
refuted (pieces with the necessary condition that fails there), undecided,
the one-line summary, the "Necessary conditions" paragraph and the list of
theorems used."""

from __future__ import annotations

from decimal import Decimal

from prover.errors import CheckFailure
from prover.methods import registry
from prover.render.doc import Doc, power
from prover.render.expr import rational_latex
from prover.render.numbers import decimal_of, merge_pieces
from prover.render.scheme_view import condition_status

__all__ = ["conclusion_view", "necessary_view", "theorems_view", "condition_entry"]

def _sources(doc: Doc) -> list[str | None]:
    """For each claim interval, what proved its parts, as words: the contributions (t, L) of the
    L-step norm criterion and the invariant polytopes whose region lies in it (presentation: each
    located by a decimal inside it); None when nothing is recorded."""
    st, nums = doc.st, doc.nums
    claim_region = doc.claim.get("region") or []
    norms: list[list[str]] = [[] for _ in claim_region]
    polys: list[list[str]] = [[] for _ in claim_region]

    def credit(iv, label, into):
        x = nums.midpoint(iv)
        for i, civ in enumerate(claim_region):
            if nums.holds(civ, x):
                if label not in into[i]:
                    into[i].append(label)
                return

    for e in doc.evidence("contractivity"):
        for iv in e.get("region") or []:
            credit(iv, st.m(f"t = {e.get('t')}") + ", " + st.m(f"L = {e.get('steps')}"), norms)
    for e in doc.evidence("polytope"):
        iv = e.get("interval") or {}
        if iv.get("lower") and iv.get("upper"):
            credit(iv, st.m(f"({nums.short(iv['lower'])}, {nums.short(iv['upper'])})"), polys)
    out = []
    for n, p in zip(norms, polys):
        parts = []
        if n:
            parts.append("the L-step norm criterion (" + "; ".join(n) + ")")
        if p:
            parts.append(("an invariant polytope on " if len(p) == 1 else "invariant polytopes on ") + ", ".join(p))
        out.append("by " + " and by ".join(parts) if parts else None)
    return out


def _dec(e: dict) -> Decimal:
    return Decimal(decimal_of(e))


def _overlaps(lo, hi, cell_lo, cell_hi) -> bool:
    """Whether the open cell ``(cell_lo, cell_hi)`` meets the piece ``(lo, hi)`` (None: infinite)."""
    return (cell_hi is None or lo is None or cell_hi > lo) and (cell_lo is None or hi is None or cell_lo < hi)


def refuting_products(doc: Doc, piece: dict) -> list[str]:
    """The words of the products whose verified cells with ρ(P) ≥ 1 meet the refuted ``piece``
    (presentation: compared by 17-digit decimals of the exact ends)."""
    lo = None if piece.get("lower") is None else _dec(piece["lower"])
    hi = None if piece.get("upper") is None else _dec(piece["upper"])
    words = []
    for e in doc.evidence("spectral-product"):
        bps = [_dec(b) for b in e.get("breakpoints") or []]
        cells = e.get("cells") or []
        if doc.param is None:
            hit = any(c.get("refuted") for c in cells)
        else:
            hit = any(c.get("refuted") and _overlaps(lo, hi, bps[k - 1] if k else None,
                                                     bps[k] if k < len(bps) else None)
                      for k, c in enumerate(cells))
        if hit and e.get("word") not in words:
            words.append(e.get("word"))
    return words


def condition_entry(name) -> registry.Entry:
    """The registry's necessary condition ``name``; any other name is a CheckFailure."""
    try:
        e = registry.entry(str(name))
    except KeyError:
        e = None
    if e is None or e.role != "condition":
        raise CheckFailure(f"render: {name!r} is not a necessary condition of the registry")
    return e


def _refuted_item(doc: Doc, p: dict) -> dict:
    """A refuted piece: where it is, and the necessary condition (label, statement and theorem
    from the registry by the piece's condition name) that fails there."""
    e = condition_entry(p.get("condition"))
    words = "the necessary condition fails: " + doc.st.statement(e.statement_latex_for(doc.l, doc.arity))
    if e.name == "spectral-product":
        found = refuting_products(doc, p)
        if found:
            shown = [doc.st.m("P = " + " ".join(f"T_{{{c}}}" for c in w)) for w in found[:3]]
            more = f" (and {len(found) - 3} more products)" if len(found) > 3 else ""
            words += "; it fails for " + " and ".join(shown) + more + ", where " + doc.st.m(r"\rho(P) \ge 1")
    return {
        "math": _where(doc, p),
        "decimals": doc.nums.piece_decimals(p) if doc.param else None,
        "condition": e.name,
        "words": words,
        "label": doc.st.text(e.label),
        "theorem": doc.st.text(e.theorem),
    }


def _where(doc: Doc, p: dict) -> str:
    """Where a piece is: an interval of the parameter, or "the scheme" when it has none (not the
    meaningless ``x ∈ (−∞, ∞)``)."""
    return doc.st.m(doc.nums.piece_raw(p)) if doc.param else doc.st.text("the scheme")


def _undecided_item(doc: Doc, p: dict) -> dict:
    return {"math": _where(doc, p), "decimals": doc.nums.piece_decimals(p) if doc.param else None}


def _notes(doc: Doc) -> list[str]:
    """Why nothing is proved, derived from what the checker verified (conditions, applicable t);
    the certificate's own ``notes`` are free text and are not shown."""
    claim, st = doc.claim, doc.st
    if claim.get("region") or claim.get("points"):
        return []
    conds = doc.cert.get("conditions", {})
    sum_rules = conds.get("sum_rules") or {}
    diff = claim.get("diff")
    if sum_rules.get("status") != "identically":
        e = condition_entry("sum-rules")
        why = ("the condition " + st.statement(e.statement_latex_for(doc.l, doc.arity)) + " (" + st.text(e.label) + ", "
               + st.text(e.theorem) + ") " + condition_status(doc, sum_rules)["text"])
    elif not conds.get("applicable_t"):
        why = ("no difference order " + st.m("t" if diff is None else f"t = {diff}") + " is available: "
               + st.m(power(doc.sigma(), doc.l + (diff or 1))) + " does not divide " + st.m("\\alpha(z)"))
    else:
        why = "no L-step operator tried has infinity norm " + st.m("< 1") + " anywhere (DGL88 Theorem 3.4)"
    return ["nothing proved: " + why]


def conclusion_view(doc: Doc) -> dict:
    st, nums, claim = doc.st, doc.nums, doc.claim
    region = claim.get("region") or []
    items = nums.region_items(region)
    for item, src in zip(items, _sources(doc)):
        item["sources"] = src
    points = []
    for p in claim.get("points") or []:
        points.append(dict(nums.item(p), eq=st.m(nums.at(p))))
    pr = doc.prange
    # the two-sided answer (absent from older certificates)
    two_sided = "refuted" in claim or "undecided" in claim
    refuted = list(claim.get("refuted") or [])
    undecided = list(claim.get("undecided") or [])
    refuted_items = [_refuted_item(doc, p) for p in refuted]
    undecided_items = [_undecided_item(doc, p) for p in undecided]
    proved_pieces = [dict(iv) for iv in region] + [
        {"lower": p, "upper": p, "lower_closed": True, "upper_closed": True}
        for p in claim.get("points") or []]
    summary = None
    if two_sided and doc.param is not None:
        summary = ("proved " + nums.set_summary(proved_pieces) + ", refuted " + nums.set_summary(refuted)
                   + ", undecided " + nums.set_summary(undecided) + ".")
    if region:
        verdict = "proved"
    elif refuted:
        verdict = "refuted"
    elif undecided:
        verdict = "undecided"
    else:
        verdict = None  # an older certificate, or nothing at all
    return {
        "parametric": doc.param is not None,
        "holds": bool(region),
        "region": items,
        "points": points,
        "nothing": not region and not points,
        "notes": _notes(doc),
        "range": st.m(f"{rational_latex(pr[0])} < {doc.var or 'x'} < {rational_latex(pr[1])}") if pr else None,
        "two_sided": two_sided,
        "refuted": refuted_items,
        "refuted_all": bool(refuted) and nums.covers_range(merge_pieces(refuted)),
        "undecided": undecided_items,
        "summary": summary,
        "verdict": verdict,
        "verdict_refuted": refuted_items[0] if refuted_items and not region else None,
        "DlS": st.m(doc.dls()),
        "every": "for every " + st.m(doc.var or "x") + (" in the range" if pr else ""),
    }


_COUNT = {1: "one", 2: "two", 3: "three", 4: "four", 5: "five", 6: "six", 7: "seven", 8: "eight", 9: "nine"}


def necessary_view(doc: Doc) -> dict:
    """The "Necessary conditions" paragraph: the registry's conditions, in the order charged."""
    st = doc.st
    kinds = {item.get("kind") for item in doc.cert.get("evidence") or []}
    used = [e for e in registry.entries("condition")  # conditions with evidence kinds only when they have items
            if not e.evidence_kinds() or e.name == "spectral" or set(e.evidence_kinds()) & kinds]
    items = [{"name": st.text(e.label), "text": st.statement(e.statement_latex_for(doc.l, doc.arity)),
              "theorem": st.text(e.theorem)} for e in used]
    return {"conds": items, "count": _COUNT.get(len(items), str(len(items))), "DlS": st.m(doc.dls()),
            "shown": "refuted" in doc.claim or "undecided" in doc.claim}


def theorems_view(doc: Doc, isolated: list[dict]) -> dict:
    ts = set(doc.cert.get("conditions", {}).get("applicable_t") or [])
    ts |= {i["t"] for i in isolated if i.get("t") is not None}
    return {"t1": 1 in ts, "t2": any(t >= 2 for t in ts), "l": doc.l, "lpos": doc.l >= 1,
            "any": bool(ts)}
