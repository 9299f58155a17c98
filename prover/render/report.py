"""The reproduction report of a paper (``reports/<paper>.md`` and ``.tex``).

Side by side for every published claim: what the paper prints, what the
prover certifies exactly, the status, and links to the certificates.  The
registry's texts write formulas between ``$`` signs in plain notation
(:func:`prover.render.plainmath.prose` typesets them); the exact results are
marked up the same way here.
"""

from __future__ import annotations

import os
import re
from decimal import Decimal, localcontext
from fractions import Fraction

from prover.render.jinja import ENV
from prover.render.numbers import bound_decimal
from prover.render.plainmath import prose
from prover.render.style import LATEX, MARKDOWN
from prover.render.texts import md_code, md_text, tex_code, tex_text

_EXPECT_KEYS = ("equation", "verdict", "proved", "points", "refuted", "undecided", "contains")


_WORDS = {"empty", "nowhere", "none", "proved", "refuted", "undecided", "true", "false", "yes", "no"}


def formula(v) -> str:
    """A value as the registry compares it, marked as a formula (``$...$``) unless it is a word."""
    v = str(v)
    if v in _WORDS:
        return v
    if v.startswith("every "):
        return "every $" + v[len("every "):] + "$"
    return "$" + v + "$"


def _list_text(v) -> str:
    if isinstance(v, list):
        return ", ".join(_list_text(x) for x in v) if v else "none"
    if isinstance(v, bool):
        return "true" if v else "false"
    return "none" if v is None else str(v)


def _json_text(check) -> str:
    """A ``json`` expectation's fields as computed: a `limit` stencil as its weights at their
    points, an `integrate` result as its rules, other fields as ``key: value``."""
    want, got = check.expect.get("json") or {}, check.got.get("json") or {}
    command = check.args[0] if check.args else ""
    keys = list(want)
    parts = []
    if command == "limit" and "weights" in want:
        k = got.get("derivative") or 0
        lead = "weights" if not k else f"derivative {k} weights"
        parts.append(f"{lead}: {formula(_list_text(got.get('weights')))} at points "
                     f"{formula(_list_text(got.get('points')))}")
        if got.get("singular"):
            parts.append("1 is not a simple eigenvalue")
        keys = [key for key in keys if key not in ("weights", "points", "derivative", "singular")]
    elif command == "integrate" and ("even" in want or "odd" in want):
        parts.append(f"{got.get('name', '?')}: $a = [{_list_text(got.get('even'))}]$, "
                     f"$b = [{_list_text(got.get('odd'))}]$")
        keys = [key for key in keys if key not in ("even", "odd", "name", "params")]
    parts += [f"{key}: {_list_text(got.get(key))}" for key in keys]
    return "; ".join(parts)


def _bracket_end(value, side: str) -> str:
    """A certified end (a rational as text) as six decimals, rounded outward."""
    q = Fraction(str(value))
    with localcontext() as ctx:
        ctx.prec = 60
        return bound_decimal(Decimal(q.numerator) / Decimal(q.denominator), side, places=6)


def _regularity_text(check) -> str:
    """A ``prover regularity`` check: the certified bracket and each expectation, as computed."""
    got, want = check.got, check.expect
    low = _bracket_end(got["lower"], "down")
    up = "\\infty" if got.get("upper") is None else _bracket_end(got["upper"], "up")
    parts = [f"certified bracket ${'[' + low + ', ' + up + (']' if got.get('upper') is not None else ')')}$"]
    if "bracket_contains" in want:
        ok = got.get("bracket_contains") == want["bracket_contains"]
        parts.append(f"contains {want['bracket_contains']}: {'yes' if ok else 'no'}")
    if "exact" in want:
        parts.append(f"exact: {got.get('exact')}")
    if "width_at_most" in want:
        ok = got.get("width_at_most") == want["width_at_most"]
        parts.append(f"width at most ${want['width_at_most']}$: {'yes' if ok else 'no (' + str(got.get('width_at_most')) + ')'}")
    return "; ".join(parts)


def _result_text(check) -> str:
    """The exact result of a check, as the registry compares it (formulas marked with ``$``)."""
    if "json" in check.expect:
        return _json_text(check)
    if check.args and check.args[0] == "regularity" and "lower" in check.got:
        return _regularity_text(check)
    if "output" in check.got:
        return "; ".join(formula(x) for x in check.expect.get("contains", [])) if check.ok else "output differs"
    parts = []
    for key in _EXPECT_KEYS:
        if key in check.expect or (key == "proved" and "verdict" not in check.expect):
            value = check.got.get(key)
            if key == "points":
                value = ", ".join(formula(x) for x in value) if value else "none"
            elif key != "verdict":
                value = formula(value)
            parts.append(f"{key}: {value}")
    return "; ".join(parts)


def render_report(paper: str, title: str, results, figures: list[str], report_dir: str, out: str,
                  ext: str, ci_claims: tuple[str, ...] | None = None) -> str:
    """The reproduction report of ``paper`` (``ci_claims``: the claims CI regenerates, None: all)."""
    md = ext == "md"
    text, code = (md_text, md_code) if md else (tex_text, tex_code)
    st = MARKDOWN if md else LATEX
    claims = []
    for r in results:
        checks = []
        for c in r.checks:
            certs = [os.path.relpath(p, report_dir).replace(os.sep, "/") for p in c.certificates]
            checks.append({
                "label": prose(c.label, st),
                "command": code(c.command),
                "printed": prose(c.printed, st) if c.printed else "",
                "result": prose(_result_text(c), st),
                "agrees": c.agrees,
                "ok": c.ok,
                "certificates": [{"json": p, "md": p[:-5] + ".md", "name": text(os.path.basename(p)[:-5])}
                                 for p in certs],
            })
        claims.append({"id": r.id, "where": text(r.where), "printed": prose(r.printed, st),
                       "note": prose(r.note, st) if r.note else "", "status": r.status,
                       "anchor": r.id.lower(), "checks": checks})
    counts = {}
    for c in claims:
        counts[c["status"]] = counts.get(c["status"], 0) + 1
    template = ENV.get_template(f"report.{ext}.j2")
    doc = template.render(paper=paper, title=text(title), claims=claims, figures=figures,
                          counts=sorted(counts.items()), command=code(f"prover reproduce {paper}"),
                          ci_claims=", ".join(ci_claims) if ci_claims else None)
    doc = re.sub(r"[ \t]+\n", "\n", doc)
    return re.sub(r"\n{3,}", "\n\n", doc).rstrip("\n") + "\n"
