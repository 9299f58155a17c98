"""The evidence items of a certificate as a reader sees them, one view per
evidence kind: contractivity (rows, cells, binding rows), spectral (the cells
of P(l)), spectral-point (single values) and isolated values.

Large operators stay short: beyond :data:`MAX_DETAILED_ROWS` distinct rows,
only the rows that bind at an endpoint get their cell tables (the JSON keeps
every row, and ``prover check`` verifies every one).
"""

from __future__ import annotations

from fractions import Fraction

from prover.errors import CheckFailure
from prover.methods import registry
from prover.render.doc import Doc
from prover.render.expr import poly_latex, rational_latex
from prover.render.numbers import find_breakpoint

__all__ = ["MAX_DETAILED_ROWS", "VIEWS", "evidence_views"]

MAX_DETAILED_ROWS = 16  # beyond this, only binding rows get cell tables in .md/.tex


def _fractions(poly) -> list[Fraction]:
    return [Fraction(str(c)) for c in poly]


def _poly_add(p: list[Fraction], q: list[Fraction], s: int = 1) -> list[Fraction]:
    n = max(len(p), len(q))
    out = [(p[k] if k < len(p) else 0) + s * (q[k] if k < len(q) else 0) for k in range(n)]
    while out and out[-1] == 0:
        out.pop()
    return out


# -- contractivity -------------------------------------------------------------

def _abs_sum(doc: Doc, entries) -> str:
    if not entries:
        return "0"
    return " + ".join(f"\\lvert {doc.poly(p)} \\rvert" for p in entries)


def _binding_row(doc: Doc, r, k, cell, bps, ci) -> dict:
    st, x = doc.st, doc.var or "x"
    entries = r.get("entries") or []
    out = {
        "index": k,
        "residues": ", ".join(str(x) for x in r.get("residues") or []),
        "entries": [st.m(doc.poly(p)) for p in entries],
        "norm": st.m(f"N_{{{k}}}({x}) = " + _abs_sum(doc, entries)),
        "cell": None,
    }
    if cell is not None and ci is not None:
        signs = cell.get("signs") or []
        n: list[Fraction] = []
        for s, p in zip(signs, entries):
            n = _poly_add(n, _fractions(p), 1 if s > 0 else -1)
        lo, hi = doc.nums.cell_bounds_raw(bps, ci)
        out["cell"] = {
            "where": st.m(doc.nums.between_raw(lo, hi)),
            "signs": st.signs(signs),
            "poly": st.m(f"N_{{{k}}}({x}) = " + poly_latex(n, doc.var)),
        }
    return out


def _endpoint(doc: Doc, item, e, why, side) -> dict | None:
    if e is None:
        return None
    why = why or {}
    rows_out = []
    for k in why.get("rows") or []:
        rows = item.get("rows") or []
        if not 0 <= k < len(rows):
            continue
        r = rows[k]
        bps = r.get("breakpoints") or []
        j = find_breakpoint(bps, e)
        cell = None
        if j is not None:
            ci = j + 1 if side == "lower" else j
            cells = r.get("cells") or []
            if 0 <= ci < len(cells):
                cell = cells[ci]
        rows_out.append(_binding_row(doc, r, k, cell, bps, None if j is None else (j + 1 if side == "lower" else j)))
    return {
        "at": doc.st.m(doc.nums.at(e)),
        "decimal": doc.nums.item(e)["decimal"],
        "rows": rows_out,
        "spectral": bool(why.get("spectral")),
        "range": bool(why.get("range")),
        "none": not rows_out and not why.get("spectral") and not why.get("range"),
    }


def _row_region_raw(doc: Doc, bps, at, cells) -> str:
    """Where N_r < 1: the "<1" cells, joined across "<1" breakpoints."""
    pieces, start = [], None
    for ci, c in enumerate(cells):
        if c.get("norm") == "<1":
            if start is None:
                start = ci
            joined = ci < len(bps) and ci < len(at) and at[ci] == "<1" and ci + 1 < len(cells) \
                and cells[ci + 1].get("norm") == "<1"
            if not joined:
                lo, _ = doc.nums.cell_bounds_raw(bps, start, labels=True)
                _, hi = doc.nums.cell_bounds_raw(bps, ci, labels=True)
                pieces.append(doc.nums.between_raw(lo, hi))
                start = None
    if not pieces:
        return "\\text{nowhere}"
    return " \\ \\text{or}\\ ".join(pieces)


def _row(doc: Doc, r, k) -> dict:
    st, nums = doc.st, doc.nums
    entries = r.get("entries") or []
    bps = r.get("breakpoints") or []
    at = r.get("at_breakpoints") or []
    cells = r.get("cells") or []
    cell_rows = []
    for ci, c in enumerate(cells):
        cell_rows.append({
            "kind": "cell", "label": f"c{ci}",
            "interval": nums.cell_interval(bps, ci),
            "sample": st.m(rational_latex(c.get("sample", "0"))),
            "signs": st.signs(c.get("signs") or []),
            "side": st.side(c.get("norm")),
            "inside": c.get("norm") == "<1",
        })
        if ci < len(bps):
            short = nums.short(bps[ci])
            cell_rows.append({
                "kind": "point", "label": f"b{ci + 1}",
                "interval": st.m(f"{doc.var or 'x'} = {short}") if st.kind == "tex" else short,
                "sample": "", "signs": "",
                "side": st.side(at[ci] if ci < len(at) else "?"),
                "inside": (at[ci] if ci < len(at) else None) == "<1",
            })
    const_norm = None
    if not doc.param:
        total = sum((abs(_fractions(p)[0]) if _fractions(p) else Fraction(0) for p in entries), Fraction(0))
        rel = {"<1": " < 1", ">1": " > 1", "=1": " = 1"}.get(cells[0].get("norm") if cells else None, "")
        terms = _abs_sum(doc, entries)
        const_norm = st.m(f"N_{{{k}}} = " + (terms + " = " if entries else "") + rational_latex(total) + rel)
    return {
        "index": k,
        "residues": ", ".join(str(x) for x in r.get("residues") or []),
        "nres": len(r.get("residues") or []),
        "entries": [st.m(doc.poly(p)) for p in entries],
        "nentries": len(entries),
        "norm": st.m(f"N_{{{k}}}({doc.var}) = " + _abs_sum(doc, entries)) if doc.param
        else st.m(f"N_{{{k}}} = " + _abs_sum(doc, entries)),
        "const_norm": const_norm,
        "breakpoints": [dict(nums.item(b), label=f"b{j + 1}", side=st.side(at[j] if j < len(at) else "?"))
                        for j, b in enumerate(bps)],
        "cells": cell_rows,
        "ncells": len(cells),
        "region": st.m(_row_region_raw(doc, bps, at, cells)) if doc.param else None,
    }


def contractivity_view(doc: Doc, items: list[dict]) -> list[dict]:
    """One contribution per ``contractivity`` item: its operator, region, binding rows and rows."""
    st, nums = doc.st, doc.nums
    derived = {d.get("t"): d for d in doc.cert.get("conditions", {}).get("derived") or []}
    out = []
    for idx, e in enumerate(items):
        t, L = e.get("t"), e.get("steps")
        d = derived.get(t)
        raw_rows = e.get("rows") or []
        # Large certificates: render the rows that bind at an endpoint, list the rest by count
        # (all of them are in the JSON, and `prover check` verifies every one).
        shown = set(range(len(raw_rows)))
        if len(raw_rows) > MAX_DETAILED_ROWS:
            shown = {k for why in e.get("binding") or [] for end in ("lower", "upper")
                     for k in ((why or {}).get(end) or {}).get("rows") or []}
        rows = [_row(doc, r, k) for k, r in enumerate(raw_rows) if k in shown]
        region = e.get("region") or []
        bindings = []
        for i, iv in enumerate(region):
            why = (e.get("binding") or [])[i] if i < len(e.get("binding") or []) else {}
            bindings.append({
                "interval": st.m(nums.interval_raw(iv)),
                "lower": _endpoint(doc, e, iv.get("lower"), (why or {}).get("lower"), "lower"),
                "upper": _endpoint(doc, e, iv.get("upper"), (why or {}).get("upper"), "upper"),
            })
        nres = sum(len(r.get("residues") or []) for r in e.get("rows") or [])
        covered = e.get("covered") or []
        depths: dict = {}
        for g in covered:
            depths[g.get("depth")] = depths.get(g.get("depth"), 0) + 1
        out.append({
            "index": idx,
            "t": t, "steps": L,
            "label": st.m(f"t = {t}") + ", " + st.m(f"L = {L}"),
            "anchor": f"t{t}-l{L}",
            "operator": st.m(doc.operator(t)),
            "gamma": st.m("\\gamma(z) = " + doc.gamma(t)),
            "rules": doc.scheme_rules(d, "g") if d else None,
            "region": nums.region_items(region),
            "holds": bool(region),
            "bindings": bindings,
            "rows": rows,
            "nrows": len(raw_rows),
            "omitted": len(raw_rows) - len(rows),
            "nresidues": nres,
            "ncovered": len(covered),
            "ncovered_residues": sum(len(g.get("residues") or []) for g in covered),
            "cover": ", ".join(st.m("[" + ", ".join(rational_latex(q) for q in iv) + "]")
                               for iv in e.get("cover") or []),
            "depths": [{"depth": d, "count": n, "pieces": 2**d if isinstance(d, int) else "?"}
                       for d, n in sorted(depths.items(), key=lambda x: str(x[0]))],
            "spectral": t is not None and t >= 2,
        })
    return out


# -- the spectral condition ------------------------------------------------------

def spectral_view(doc: Doc, items: list[dict]) -> dict | None:
    """The ``spectral`` item: the cells of P(l) (at most one item)."""
    st, nums = doc.st, doc.nums
    if not items:
        return None
    e = items[0]
    bps = e.get("breakpoints") or []
    cells = e.get("cells") or []
    inside = []
    for ci, c in enumerate(cells):
        if c.get("inside"):
            lo, hi = nums.cell_bounds_raw(bps, ci)
            inside.append(st.m(nums.between_raw(lo, hi)))
    rows = []
    for ci, c in enumerate(cells):
        rows.append({"kind": "cell", "label": f"c{ci}", "interval": nums.cell_interval(bps, ci),
                     "sample": st.m(rational_latex(c.get("sample", "0"))),
                     "inside": bool(c.get("inside"))})
    sl = e.get("smoothness", doc.l)
    entry = registry.entry("spectral")
    return {
        "l": sl,
        "P": st.m(f"P({sl})"),
        "op": st.m(doc.dls(delta=True, l=sl)),
        "statement": st.statement(entry.statement_latex_for(sl, doc.arity)),
        "theorem": st.text(entry.theorem),
        "inside": inside,
        "breakpoints": [dict(nums.item(b), label=f"b{j + 1}") for j, b in enumerate(bps)],
        "cells": rows,
        "holds": bool(cells) and all(c.get("inside") for c in cells),
        "fails": any(not c.get("inside") for c in cells),
    }


def spectral_point_view(doc: Doc, items: list[dict]) -> dict | None:
    """The ``spectral-point`` items: P(l) decided at single values where ΔD^l S exists only there."""
    st, nums = doc.st, doc.nums
    if not items:
        return None
    op = doc.dls(delta=True)
    points = []
    for pe in items:
        v = pe.get("value") or {}
        at = nums.at(v)
        ok = bool(pe.get("inside"))
        if ok:
            meaning = ("all eigenvalues of " + st.m("C_0") + ", " + st.m("C_1") + " of "
                       + st.m(op) + " at " + st.m(at) + " have modulus "
                       + st.m("< 1") + ": the spectral condition holds there")
        else:
            meaning = (st.m("\\rho(C_0) \\ge 1") + " or " + st.m("\\rho(C_1) \\ge 1") + " for "
                       + st.m(op) + " at " + st.m(at) + ": the spectral condition fails, "
                       + st.m(at) + " is refuted")
        points.append({"value": st.m(at), "decimal": nums.short(v), "inside": ok, "meaning": meaning})
    return {"points": points, "op": st.m(op),
            "rho": st.m("\\rho(C_0) < 1") + ", " + st.m("\\rho(C_1) < 1")}


# -- isolated values ----------------------------------------------------------------

def isolated_view(doc: Doc, items: list[dict]) -> list[dict]:
    st, nums = doc.st, doc.nums
    out = []
    for e in items:
        si = e.get("spectral_inside")
        v = e.get("value") or {}
        out.append({
            "value": st.m(nums.at(v)),
            "decimal": nums.short(v),
            "t": e.get("t"), "steps": e.get("steps"),
            "norm": st.m(rational_latex(e.get("norm", "0"))),
            "spectral": "n/a (t = 1)" if si is None else ("inside" if si else "outside"),
            "proved": bool(e.get("proved")),
        })
    return out


# -- products and polytopes (JSR.md §2, §3) --------------------------------------------

def _word_math(word: str) -> str:
    return " ".join(f"T_{{{c}}}" for c in word)


def products_view(doc: Doc, items: list[dict]) -> list[dict]:
    """One row per product: the word, the degree of its characteristic polynomial and where
    rho(P) >= 1 (the refuted cells and every breakpoint), by short decimals."""
    st, nums = doc.st, doc.nums
    out = []
    for e in items:
        bps = e.get("breakpoints") or []
        cells = e.get("cells") or []
        where = []
        for k, c in enumerate(cells):
            if c.get("refuted"):
                where.append(nums.cell_interval(bps, k))
        out.append({
            "word": st.m(_word_math(e.get("word", ""))),
            "degree": max(len(e.get("charpoly") or []) - 1, 0),
            "breakpoints": len(bps),
            "refuted_cells": ", ".join(where) if where else "none",
        })
    return out


def polytope_view(doc: Doc, items: list[dict]) -> list[dict]:
    """One row per polytope: the interval it proves (short decimals; exact ends in the JSON),
    its vertices and how many (matrix, vertex) pairs use Bernstein representations."""
    nums = doc.nums
    out = []
    for e in items:
        iv = e.get("interval") or {}
        pairs = e.get("pairs") or []
        out.append({
            "interval": nums.interval_decimals(iv),
            "vertices": len(e.get("vertices") or []),
            "pairs": len(pairs),
            "bernstein": sum(1 for p in pairs if p.get("bernstein") is not None),
        })
    return out


def _curve_math(terms: list) -> str:
    """``F(w, μ)`` as LaTeX from its ``[i, j, coefficient]`` terms (descending in μ, then in w)."""
    from fractions import Fraction
    parts = []
    for i, j, c in sorted(terms, key=lambda t: (-t[1], -t[0])):
        q = Fraction(c)
        mono = "".join(x for x in ((f"w^{{{i}}}" if i > 1 else "w" if i == 1 else ""),
                                   (f"\\mu^{{{j}}}" if j > 1 else "\\mu" if j == 1 else "")))
        mag = abs(q)
        coef = (f"\\tfrac{{{mag.numerator}}}{{{mag.denominator}}}" if mag.denominator != 1 else str(mag.numerator))
        body = mono if mono and mag == 1 else coef + mono
        parts.append(("-" if q < 0 else "+") + " " + body)
    text = " ".join(parts) if parts else "0"
    return text[2:] if text.startswith("+ ") else "-" + text[2:]


def curve_polytope_view(doc: Doc, items: list[dict]) -> list[dict]:
    """One row per curve polytope: its start products, the degree of F in mu, the vertices and
    boxes, the intervals where mu(w) < 1 (short decimals) and their irrational ends as the root of
    the minimal polynomial (all from the checked JSON)."""
    st, nums = doc.st, doc.nums
    out = []
    for e in items:
        ivs = e.get("intervals") or []
        ends = []
        for iv in ivs:
            for end in (iv.get("lower"), iv.get("upper")):
                if end is not None and len(end.get("minpoly") or []) > 2:
                    ends.append(st.m(nums.table(end)))
        out.append({
            "curve": st.m(_curve_math((e.get("curve") or {}).get("terms") or []) + " = 0"),
            "products": ", ".join(st.m(_word_math(s.get("word", ""))) for s in e.get("starts") or []),
            "degree": max([t[1] for t in (e.get("curve") or {}).get("terms") or []] + [0]),
            "vertices": len(e.get("vertices") or []),
            "boxes": len(e.get("boxes") or []),
            "intervals": ", ".join(nums.interval_decimals(iv) for iv in ivs),
            "ends": ", ".join(ends) if ends else "rational",
        })
    return out


# The view of each evidence kind (prover/methods/registry.py names the kinds and their order):
# adding a proof method is one line here and one section template pair in templates/sections/.
VIEWS = {
    "contractivity": contractivity_view,
    "spectral": spectral_view,
    "spectral-point": spectral_point_view,
    "isolated": isolated_view,
    "spectral-product": products_view,
    "polytope": polytope_view,
    "curve-polytope": curve_polytope_view,
}


def evidence_views(doc: Doc) -> dict:
    """``{kind: view}`` for every evidence kind of the registry, in its order (the views of kinds
    without items are empty); an evidence kind the registry does not know is a CheckFailure."""
    order = registry.evidence_order()
    for i, item in enumerate(doc.cert.get("evidence") or []):
        kind = item.get("kind") if isinstance(item, dict) else None
        if kind not in order:
            raise CheckFailure(f"render: evidence[{i}] has the unknown kind {kind!r}")
    return {kind: VIEWS[kind](doc, doc.evidence(kind)) for kind in order}
