"""The ``prover-variety-certificate`` as Markdown, from the checked certificate only.

Every formula shown (the scheme's name and parameters, the curve equation, the solution, the
link) is a field the checker verified; the verified lines are the checker's own.
"""

from __future__ import annotations

from prover.check import check_certificate
from prover.render.expr import expr_latex
from prover.render.text import decide_json, decide_text

__all__ = ["variety_markdown", "curve_text", "curve_json"]


def variety_markdown(cert: dict) -> str:
    """Check ``cert`` and lay it out as GitHub Markdown."""
    lines = check_certificate(cert)
    s, c = cert["scheme"], cert["claim"]
    l, m = c["smoothness"], s.get("arity", 2)
    sigma = "(1+z)" if m == 2 else "(" + " + ".join(["1", "z"] + [f"z^{k}" for k in range(2, m)]) + ")"
    rules = (f"The sum rules of C^{l} (DGL88 (2.21), (4.22)), α(1) = {m} and {sigma}^{l + 1} | α(z), ")
    scheme = f"Scheme `{s['name']}` ({s['source']}), parameters {', '.join(s['params'])} (both free)."
    if "curve" in c:
        curve, link = c["curve"], cert["on_curve"]["certificate"]
        x, sub = curve["solved_for"], curve["substitution"]
        out = [f"# C^{l} of `{s['name']}` only on the curve {curve['polynomial']} = 0", "", scheme, "",
               rules + "hold exactly on the curve", "", f"$$ {expr_latex(curve['polynomial'])} = 0, $$", "",
               f"so C^{l} is refuted off it.  On it, ${expr_latex(x)} = {expr_latex(sub)}$: "
               f"see [{link}]({link}).", ""]
    elif "point" in c:
        (p, q), (x, y) = s["params"], c["point"]["at"]
        link = cert["at_point"]["certificate"]
        out = [f"# C^{l} of `{s['name']}` only at {p} = {x}, {q} = {y}", "", scheme, "",
               rules + "hold only at the point", "",
               f"$$ {expr_latex(p)} = {expr_latex(x)}, \\quad {expr_latex(q)} = {expr_latex(y)} $$", "",
               f"(the cofactors write {p} − {x} and {q} − {y} as combinations of the conditions), so C^{l} "
               f"is refuted everywhere else.  At the point: see [{link}]({link}).", ""]
    else:
        out = [f"# C^{l} of `{s['name']}` nowhere in the plane", "", scheme, "",
               rules + "have no common zero: the cofactors write 1 as a combination of them, so C^{l} "
               "is refuted for every value of the parameters.", ""]
    out += ["## Verified by `prover check`", ""]
    out += [f"- {line}" for line in lines]
    return "\n".join(out) + "\n"


def curve_text(res) -> str:
    """The ``prover decide`` report for a two-parameter scheme: the curve (or point), then the
    usual one-parameter report there (``res``: a :class:`prover.workflows.decide_curve.CurveResult`)."""
    c = res.cert["claim"]
    tail = f"  variety certificate: {res.path} (+ .md)\n"
    if res.variety.status == "nowhere":
        return (f"{res.spec.name}: C^{c['smoothness']} nowhere in the plane: the sum rules have no common zero "
                f"(DGL88 (2.21), (4.22))\n" + tail)
    if res.variety.status == "point":
        head = (f"{res.spec.name}: C^{c['smoothness']} only at the point {res.equation} (the sum rules fail "
                f"elsewhere, DGL88 (2.21), (4.22)); there:")
    else:
        shape = "line" if res.variety.f.degree() == 1 else "curve"
        head = (f"{res.spec.name}: C^{c['smoothness']} only on the {shape} {res.equation} (the sum rules fail off "
                f"it, DGL88 (2.21), (4.22)); on it, with {res.substitution}:")
    return head + "\n" + decide_text(res.on_curve) + tail


def curve_json(res) -> dict:
    """The ``prover decide --json`` object for a two-parameter scheme."""
    if res.variety.status == "nowhere":
        return {"nowhere": True, "certificates": [res.path]}
    if res.variety.status == "point":
        p, q = res.spec.params
        x, y = res.variety.point
        return {"point": {p: str(x), q: str(y)}, "at_point": decide_json(res.on_curve),
                "certificates": [res.path, res.on_curve.path]}
    return {"curve": {"equation": res.equation, "solved_for": res.variety.solved_for,
                      "substitution": res.substitution},
            "on_curve": decide_json(res.on_curve),
            "certificates": [res.path, res.on_curve.path]}
