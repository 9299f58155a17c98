"""Certificates display themselves in Jupyter (prover.Certificate, prover.certify)."""

import json

import prover
from prover.render import render_latex, render_markdown


def test_certify_returns_displayable_certificate():
    c = prover.certify("four-point", 0, 2)
    assert isinstance(c, prover.Certificate) and isinstance(c, dict)
    (iv,) = c["claim"]["region"]
    assert iv["upper"]["latex"] == r"\frac{-1 + \sqrt{17}}{8}"  # DGL88 (5.18)
    md = c._repr_markdown_()
    assert md == render_markdown(dict(c)) and md.startswith("# four-point")
    assert c._repr_latex_() == render_latex(dict(c)) and c._repr_latex_().startswith("\\documentclass")
    assert prover.check_certificate(c)  # the checker accepts it unchanged
    assert json.loads(prover.dumps(c)) == json.loads(prover.dumps(dict(c)))


def test_certify_options():
    c = prover.certify("corner-cutting", 1, 1, sets=["a=1/2+b"])
    assert [iv["lower"]["isolating"] for iv in c["claim"]["region"]] == [["0", "0"]]
    c = prover.certify("four-point", 0, 2, diff=2, param_range=("0", "1/8"))
    assert c["claim"]["diff"] == 2
    assert prover.certify(prover.load_scheme("four-point"), 1, 3, max_steps=True)["claim"]["max_steps"]
