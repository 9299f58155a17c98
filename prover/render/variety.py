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
    l, curve, link = c["smoothness"], c["curve"], cert["on_curve"]["certificate"]
    x, sub = curve["solved_for"], curve["substitution"]
    m = s.get("arity", 2)
    sigma = "(1+z)" if m == 2 else "(" + " + ".join(["1", "z"] + [f"z^{k}" for k in range(2, m)]) + ")"
    out = [
        f"# C^{l} of `{s['name']}` only on the curve {curve['polynomial']} = 0",
        "",
        f"Scheme `{s['name']}` ({s['source']}), parameters {', '.join(s['params'])} (both free).",
        "",
        f"The sum rules of C^{l} (DGL88 (2.21), (4.22)), α(1) = {m} and {sigma}^{l + 1} | α(z), "
        "hold exactly on the curve",
        "",
        f"$$ {expr_latex(curve['polynomial'])} = 0, $$",
        "",
        f"so C^{l} is refuted off it.  On it, ${expr_latex(x)} = {expr_latex(sub)}$: "
        f"see [{link}]({link}).",
        "",
        "## Verified by `prover check`",
        "",
    ]
    out += [f"- {line}" for line in lines]
    return "\n".join(out) + "\n"


def curve_text(res) -> str:
    """The ``prover decide`` report for a two-parameter scheme: the curve, then the usual
    one-parameter report on it (``res``: a :class:`prover.workflows.decide_curve.CurveResult`)."""
    c = res.cert["claim"]
    shape = "line" if res.variety.f.degree() == 1 else "curve"
    head = (f"{res.spec.name}: C^{c['smoothness']} only on the {shape} {res.equation} (the sum rules fail off it, "
            f"DGL88 (2.21), (4.22)); on it, with {res.substitution}:")
    return head + "\n" + decide_text(res.on_curve) + f"  variety certificate: {res.path} (+ .md)\n"


def curve_json(res) -> dict:
    """The ``prover decide --json`` object for a two-parameter scheme."""
    return {"curve": {"equation": res.equation, "solved_for": res.variety.solved_for,
                      "substitution": res.substitution},
            "on_curve": decide_json(res.on_curve),
            "certificates": [res.path, res.on_curve.path]}
