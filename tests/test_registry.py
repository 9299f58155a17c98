"""The registry of proof methods and necessary conditions (prover/methods/registry.py)."""

import importlib

import pytest

from prover.methods import registry


def test_conditions_are_charged_in_dgl_order():
    # DGL88: consistency (2.21) before the sum rules (4.22) before the spectral
    # condition (Corollary 3.3) -- a refuted point is charged to the first that fails.
    # (products of length >= 2 after the single matrices of Corollary 3.3, JSR.md §2)
    assert [e.name for e in registry.entries("condition")] == ["consistency", "sum-rules", "spectral",
                                                               "spectral-product"]
    # polytopes last: they attack what the L-step norms and the isolated values leave (JSR.md §3);
    # with --gap 0 the curve polytopes then close the pieces next to the ends (JSR.md §7)
    assert [e.name for e in registry.entries("method")] == ["contractivity", "isolated", "polytope",
                                                            "curve-polytope"]


def test_evidence_order_is_the_certificate_order():
    assert registry.evidence_order() == ("contractivity", "spectral", "spectral-point", "spectral-product",
                                         "isolated", "polytope", "curve-polytope")


@pytest.mark.parametrize("e", registry.REGISTRY, ids=lambda e: e.name)
def test_every_entry_names_a_search_a_checker_and_a_section(e):
    assert callable(e.search)
    module, _, function = e.check.partition(":")
    assert callable(getattr(importlib.import_module(module), function))
    assert e.role in ("method", "condition") and e.section and e.theorem and e.label


def test_statements_substitute_the_smoothness():
    assert registry.entry("sum-rules").statement_for(1) == "(1+z)^2 divides alpha(z), i.e. D^1 S is consistent"
    assert "1/2^1" in registry.entry("spectral").statement_for(1)
    assert registry.entry("spectral").statement_latex_for(0).endswith("\\text{ of } \\Delta S")
    assert "(1+z)^{3}" in registry.entry("sum-rules").statement_latex_for(2)


def test_unknown_name():
    with pytest.raises(KeyError, match="no proof method or necessary condition named 'fermat'"):
        registry.entry("fermat")


def test_the_registry_and_the_checker_know_the_same_kinds():
    from prover.check.kinds import DGL
    assert set(registry.evidence_order()) == set(DGL.evidence)
    assert [e.name for e in registry.entries("condition")] == list(DGL.necessary)
    assert sorted(e.name for e in registry.entries("method")) == sorted(DGL.methods)
    for e in registry.REGISTRY:
        module, _, function = e.check.partition(":")
        table = DGL.necessary if e.role == "condition" else DGL.methods
        assert table[e.name] is getattr(importlib.import_module(module), function)
