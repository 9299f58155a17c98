"""The scheme of a certificate as a reader sees it: the title, its identity
(name and source), its rules and the status of the conditions
(consistency, sum rules, applicable difference orders)."""

from __future__ import annotations

from prover.methods import registry
from prover.render.doc import Doc, power

__all__ = ["title_view", "scheme_view", "conditions_view", "condition_status", "file_scheme_line"]


def title_view(doc: Doc) -> dict:
    c, st = doc.claim, doc.st
    used = c.get("steps_used") or [c.get("steps")]
    if c.get("max_steps"):
        steps = f"L \\le {max(used)}" if len(used) != 1 else f"L = {used[0]}"
        steps_words = f"the union over L = 1, ..., {max(used)} steps"
    else:
        steps = f"L = {c.get('steps')}"
        steps_words = f"L = {c.get('steps')} step{'' if c.get('steps') == 1 else 's'}"
    diff = c.get("diff")
    return {
        "methods": _methods(doc, steps_words),
        "name": st.text(doc.identity.name),
        "heading": st.text(doc.identity.heading),
        "file": file_scheme_line(doc),
        "claim": st.m(f"C^{{{doc.l}}}"),
        "steps": st.m(steps),
        "steps_words": st.text(steps_words),
        "diff": None if diff is None else st.m(f"t = {diff}"),
    }


def _methods(doc: Doc, steps_words: str) -> str:
    """What the certificate's evidence proves and refutes with, for the line under the title: the
    L-step norm criterion only when a contribution proves something, invariant polytopes when
    there are any (a ``prover decide`` certificate), products when one refutes."""
    st = doc.st
    norms = any(e.get("region") for e in doc.evidence("contractivity")) or any(
        e.get("proved") for e in doc.evidence("isolated"))
    polys = len(doc.evidence("polytope"))
    products = len(doc.evidence("spectral-product"))
    decide = doc.claim.get("max_length") is not None
    provers = []
    if norms or not (decide and polys):
        provers.append("the L-step norm criterion of Dyn, Gregory and Levin (1988), “DGL88” (" + steps_words + ")")
    if polys:
        provers.append(f"{polys} invariant polytope{'s' if polys != 1 else ''} (Guglielmi and Protasov 2013)")
    proved = st.text(" and ".join(provers))
    if not decide:
        return "Certificate of an exact proof by " + proved + "."
    refute = "necessary conditions (DGL88)"
    if products:
        refute += (f" and the spectral radii of {products} product{'s' if products != 1 else ''} of the matrices"
                   " (Rota and Strang 1960)")
    return ("Certificate of an exact two-sided answer (" + st.code("prover decide") + "): proved by " + proved
            + "; refuted by " + st.text(refute) + ".")


def file_scheme_line(doc: Doc) -> str | None:
    """For a file scheme, the line under the title: its rules and its free-text label, quoted
    as unverified (module :mod:`prover.render.identity`); None for a catalog scheme."""
    ident, st = doc.identity, doc.st
    if ident.kind == "catalog":
        return None
    rules = doc.scheme_rules(doc.cert.get("scheme", {}))
    shown = [rules["even"], rules["odd"]] if rules["binary"] else [r["inline"] for r in rules["lines"]]
    label = ident.label_words()
    return ("A scheme read from a file, named here by the digest of its coefficient lists: " + ", ".join(shown)
            + ("; " + st.text(label) if label else "") + ".")


def _digest(st, digest: str) -> str:
    """``sha256:<64 hex>`` as code; in LaTeX with break points every 8 digits."""
    if st.kind == "md":
        return st.code(digest)
    head, hexdigits = digest.split(":", 1)
    chunks = "\\allowbreak{}".join(hexdigits[i:i + 8] for i in range(0, 64, 8))
    return "\\texttt{" + head + ":\\allowbreak{}" + chunks + "}"


def scheme_view(doc: Doc) -> dict:
    st = doc.st
    s = doc.cert.get("scheme", {})
    rules = doc.scheme_rules(s)
    length = max((len(r) for r in ([s.get("even") or [], s.get("odd") or []] if doc.arity == 2
                                    else s.get("rules") or [])), default=1)
    declared = list(s.get("declared_params") or [])
    ident = doc.identity
    if ident.kind == "catalog":
        source = "catalog scheme " + st.code(ident.name)
    else:
        source = ("file scheme with the digest " + _digest(st, ident.digest) + " of its coefficient lists"
                  if ident.digest else "file scheme (no digest of its coefficient lists recorded)")
        if ident.label:
            source += " (" + st.text(ident.label_words()) + ")"
    normalised = None
    if ident.kind == "file":
        first = st.m("b_0" if doc.arity == 2 else f"r_{{{doc.arity - 1}}}[0]")
        normalised = ("The rules are shown as the checker reads them, normalised (DGL88 (2.1), Proposition 2.1): the "
                      "symbol is shifted so that " + first + " is not identically zero. A file whose "
                      + ("odd rule" if doc.arity == 2 else "last rule") + " starts with a zero therefore appears here "
                      "with its rules exchanged or its indices shifted: the same scheme, its limit functions "
                      "translated, with the same smoothness.")
    return {
        "normalised": normalised,
        "name": st.text(ident.name),
        "heading": st.text(ident.heading),
        "source": source,
        "param": st.m(doc.var) if doc.var else None,
        "declared": [st.m(doc.name_math(p)) for p in declared],
        "substitutions": [st.m(f"{doc.name_math(n)} = {doc.coef(e)}") for n, e in s.get("substitutions") or []],
        "rules": rules,
        "sum_m": st.m(f"j = 0, \\dots, {length - 1}"),
    }


def condition_status(doc: Doc, cond) -> dict:
    st, nums = doc.st, doc.nums
    status = (cond or {}).get("status", "?")
    values = [dict(nums.item(v), e=v) for v in (cond or {}).get("values") or []]
    if status == "identically":
        text = "holds identically" + (" in " + st.m(doc.var) if doc.var else "")
    elif status == "at":
        text = "holds only at " + ", ".join(
            f"{st.m(nums.at(x['e']))} ({st.approx} {x['short']})" for x in values)
    elif status == "never":
        text = "holds for no real " + st.m(doc.var) if doc.var else "does not hold"
    else:
        text = st.text(f"status {status!r}")
    return {"status": status, "text": text, "values": values}


def conditions_view(doc: Doc) -> dict:
    """The status of each necessary condition the certificate restates under ``conditions``
    (``consistency``, ``sum_rules``: the registry's name with ``_``), with the registry's label,
    statement and theorem; and the applicable difference orders."""
    st = doc.st
    c = doc.cert.get("conditions", {})
    items = []
    for e in registry.entries("condition"):
        key = e.name.replace("-", "_")
        if key in c:
            items.append(dict(condition_status(doc, c.get(key)), label=st.text(e.label),
                              statement=st.statement(e.statement_latex_for(doc.l, doc.arity)), theorem=st.text(e.theorem)))
    app = list(c.get("applicable_t") or [])
    return {
        "statuses": items,
        "sum_rules_power": st.m(power(doc.sigma(), doc.l + 1) + " \\mid \\alpha(z)"),
        "applicable": st.m("t = " + ", ".join(str(t) for t in app)) if app else None,
        "applicable_list": app,
    }
