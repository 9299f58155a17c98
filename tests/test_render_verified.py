"""Shown = verified: what a certificate's .md/.tex show is derived from what the checker verified.

A certificate is rendered only after ``prover.check`` accepts it; closed forms and decimals are
derived from ``minpoly`` + ``isolating``; statements and theorems come from the registry by
condition name; the scheme's identity from its source.  A tampered free-text field either makes
the checker (or the renderer) refuse the certificate, or does not appear in the output — never
both accepted and shown.
"""

from __future__ import annotations

import copy
import glob
import json
import importlib
import os
from pathlib import Path

import pytest

render = importlib.import_module("prover.render")  # the subpackage (prover.render is the API function)
from prover.cli.main import main
from prover.errors import CheckFailure
from prover.methods import registry
from prover.render import render_documents, render_latex, render_markdown
from prover.render.document import markdown_document
from prover.render.evidence_view import VIEWS
from prover.render.numbers import Numbers, decimal_of
from prover.render.style import MARKDOWN

ROOT = Path(__file__).resolve().parent.parent
DEMO = ROOT / "certificates" / "demo" / "four-point-C0-L2.json"
MARK = "TAMPEREDxq"


def demo() -> dict:
    return json.loads(DEMO.read_text(encoding="utf-8"))


def numbers_in(obj):
    """Every number object ``E`` inside a certificate."""
    if isinstance(obj, dict):
        if {"minpoly", "isolating", "decimal", "latex"} <= set(obj):
            yield obj
        for v in obj.values():
            yield from numbers_in(v)
    elif isinstance(obj, list):
        for v in obj:
            yield from numbers_in(v)


def rendered_or_refused(cert: dict) -> tuple[str, str] | None:
    """Both documents, or None when the certificate is refused (CheckFailure)."""
    try:
        docs = render_documents(cert)
    except CheckFailure:
        return None
    return docs["md"], docs["tex"]


# -- tampered free text never reaches a reader ---------------------------------------------------


def _set_all(obj, key, value):
    if isinstance(obj, dict):
        for k in list(obj):
            if k == key:
                obj[k] = value
            else:
                _set_all(obj[k], key, value)
    elif isinstance(obj, list):
        for v in obj:
            _set_all(v, key, value)


def _tamper_latex(c):
    _set_all(c, "latex", f"\\text{{{MARK}}}")


def _tamper_statement(c):
    for p in c["claim"]["refuted"]:
        p["statement"] = f"{MARK} holds"


def _tamper_theorem(c):
    for p in c["claim"]["refuted"]:
        p["theorem"] = f"{MARK} Theorem 9.9"


def _tamper_name(c):
    c["scheme"]["name"] = MARK


def _tamper_catalog_source(c):
    c["scheme"]["source"] = f"catalog:{MARK}"


def _tamper_file_source(c):
    c["scheme"]["source"] = f"file:/{MARK}/scheme.toml"


def _tamper_derived_name(c):
    for d in c["conditions"]["derived"]:
        d["name"] = MARK


def _tamper_notes(c):
    c["notes"] = [f"{MARK}: proved everywhere"]


def _tamper_generator(c):
    c["generator"]["prover"] = MARK


@pytest.mark.parametrize("tamper", [_tamper_latex, _tamper_statement, _tamper_theorem, _tamper_name,
                                    _tamper_catalog_source, _tamper_file_source, _tamper_derived_name,
                                    _tamper_notes, _tamper_generator], ids=lambda f: f.__name__[8:])
def test_tampered_text_is_refused_or_not_shown(tamper):
    cert = demo()
    tamper(cert)
    out = rendered_or_refused(cert)
    if out is None:
        return  # refused: nothing rendered
    for doc in out:
        assert MARK not in doc
    md, tex = out
    # what is shown instead is derived: DGL88 (5.18)'s upper end from its minpoly 4w^2 + w - 1 ...
    assert "\\frac{-1 + \\sqrt{17}}{8}" in md and "\\frac{-1 + \\sqrt{17}}{8}" in tex
    # ... the registry's statement and theorem of the spectral condition (DGL88 Corollary 3.3) ...
    spectral = registry.entry("spectral")
    assert spectral.theorem in md
    assert "$\\rho(C_0) \\lt 1$ and $\\rho(C_1) \\lt 1$ for the control-point matrices $C_0, C_1$ of" in md
    # ... and the scheme as its source names it
    if tamper is _tamper_file_source:
        assert "file scheme four-point (no digest of the file recorded)" in md and "catalog scheme" not in md
    else:
        assert "- source: catalog scheme `four-point`" in md and "# four-point:" in md


def test_an_unknown_catalog_source_is_refused():
    cert = demo()
    _tamper_catalog_source(cert)
    with pytest.raises(CheckFailure, match="catalog"):  # the checker refuses it before the renderer would
        render_markdown(cert)


def test_a_file_scheme_shows_its_digest_never_a_catalog_entry():
    cert = demo()
    cert["scheme"]["source"] = "file:schemes/mine.toml"
    cert["scheme"]["digest"] = "sha256:" + "0123456789abcdef" * 4
    md = markdown_document(cert)  # layout only: the digest field is the checker's to verify (format v3)
    assert ("- source: file scheme with the digest `sha256:" + "0123456789abcdef" * 4 + "` of its coefficient lists"
            " (the file labels it “four-point”: free text, not verified)") in md
    assert md.startswith("# File scheme sha256:0123456789ab…: $C^{0}$")
    assert "catalog" not in md and "mine.toml" not in md
    tex = render.document.latex_document(cert)
    assert "\\texttt{sha256:\\allowbreak{}01234567\\allowbreak{}89abcdef\\allowbreak{}01234567" in tex


def test_decimals_are_derived_not_copied():
    # the checker accepts a decimal within one unit of its last digit; the renderer computes its own
    cert = demo()
    up = cert["claim"]["region"][0]["upper"]
    assert up["decimal"] == "0.39038820320220757"
    for e in numbers_in(cert):
        if e["decimal"] == "0.39038820320220757":
            e["decimal"] = "0.39038820320220756"
    out = rendered_or_refused(cert)
    assert out is not None
    for doc in out:
        assert "0.39038820320220756" not in doc and "0.39038820320220757" in doc


def test_derived_numbers_agree_with_every_committed_certificate():
    # RealAlgebraic(minpoly, isolating).latex() and .decimal(17) are what the prover wrote
    nums = Numbers(MARKDOWN, "w", None, "\\rho")
    seen = 0
    for path in sorted(glob.glob(str(ROOT / "certificates" / "**" / "*.json"), recursive=True)):
        cert = json.loads(Path(path).read_text(encoding="utf-8"))
        if cert.get("format") != "prover-certificate":
            continue
        for e in numbers_in(cert):
            assert decimal_of(e) == e["decimal"], (path, e)
            if len(e["minpoly"]) <= 3:
                assert nums.closed(e) == e["latex"], (path, e)
            else:
                assert nums.closed(e) is None
            seen += 1
    assert seen > 400


# -- the checker runs first, once ---------------------------------------------------------------


def test_rendering_refuses_a_rejected_certificate():
    cert = demo()
    cert["claim"]["region"][0]["upper"] = cert["claim"]["region"][0]["lower"]
    for fn in (render_markdown, render_latex):
        with pytest.raises(CheckFailure):
            fn(cert)


def test_certify_checks_once_and_renders_that_dict(tmp_path, monkeypatch):
    calls = []
    real = render.check_certificate

    def counting(cert):
        calls.append(cert)
        return real(cert)

    monkeypatch.setattr(render, "check_certificate", counting)
    assert main(["certify", "four-point", "--smoothness", "1", "--steps", "2", "--out", str(tmp_path)]) == 0
    assert len(calls) == 1
    cert = json.loads((tmp_path / "four-point-C1-L2.json").read_text(encoding="utf-8"))
    assert calls[0] == cert
    assert (tmp_path / "four-point-C1-L2.md").read_text(encoding="utf-8") == markdown_document(cert)


# -- the registry drives the sections ---------------------------------------------------------------


def test_every_registry_kind_has_a_view_and_every_section_its_templates():
    assert set(VIEWS) == set(registry.evidence_order())
    templates = ROOT / "prover" / "render" / "templates" / "sections"
    for e in registry.REGISTRY:
        for ext in ("md", "tex"):
            assert (templates / f"{e.section}.{ext}.j2").is_file(), (e.name, ext)


def test_unknown_evidence_kind_or_condition_is_an_error():
    cert = demo()
    cert["evidence"].append({"kind": "bogus"})
    with pytest.raises(CheckFailure):
        render_markdown(cert)  # the checker rejects it
    with pytest.raises(CheckFailure, match="unknown kind 'bogus'"):
        markdown_document(cert)  # and so does the layout
    cert = demo()
    cert["claim"]["refuted"][0]["condition"] = "bogus"
    with pytest.raises(CheckFailure, match="'bogus' is not a necessary condition"):
        markdown_document(cert)


def test_necessary_conditions_follow_the_registry():
    md = render_markdown(demo())
    para = md.split("**Necessary conditions.**", 1)[1].split("Where none of them fails", 1)[0]
    # the certify certificate has no products: the conditions it uses (spectral-product needs evidence)
    conds = [e for e in registry.entries("condition") if e.name != "spectral-product"]
    assert f"rests on {['', 'one', 'two', 'three', 'four'][len(conds)]} conditions" in para
    positions = [para.index(f"**{e.label}**") for e in conds]
    assert positions == sorted(positions)
    for e in conds:
        assert e.theorem in para
    # the raw plain-text statements ("1/2, ..., 1/2^0") never reach the documents
    assert "1/2^" not in md and "1/2, ..., " not in md


# -- prover render ---------------------------------------------------------------------------------------


def test_prover_render_reproduces_the_committed_documents(tmp_path, capsys):
    src = tmp_path / "four-point-C0-L2.json"
    src.write_text(DEMO.read_text(encoding="utf-8"), encoding="utf-8")
    assert main(["render", str(src)]) == 0
    assert capsys.readouterr().out.split() == [str(tmp_path / "four-point-C0-L2.md"),
                                               str(tmp_path / "four-point-C0-L2.tex")]
    for ext in ("md", "tex"):
        committed = (DEMO.parent / f"four-point-C0-L2.{ext}").read_text(encoding="utf-8")
        assert (tmp_path / f"four-point-C0-L2.{ext}").read_text(encoding="utf-8") == committed
    out = tmp_path / "only"
    assert main(["render", str(src), "--format", "tex", "--out", str(out)]) == 0
    assert sorted(os.listdir(out)) == ["four-point-C0-L2.tex"]


def test_prover_render_refuses_a_rejected_certificate(tmp_path, capsys):
    cert = demo()
    cert["claim"]["region"][0]["upper"] = cert["claim"]["region"][0]["lower"]  # an empty interval
    src = tmp_path / "bad.json"
    src.write_text(json.dumps(cert), encoding="utf-8")
    assert main(["render", str(src)]) == 1
    err = capsys.readouterr().err
    assert err.startswith("prover: error: ") and err.count("\n") == 1
    assert sorted(os.listdir(tmp_path)) == ["bad.json"]  # nothing written


@pytest.mark.parametrize("content, message", [
    (None, "cannot read certificate"),
    ("{not json", "cannot read certificate"),
    ("[1, 2]", "is not a certificate"),
    ('{"format": "something-else"}', "is not a certificate"),
])
def test_prover_render_unreadable_input_exits_2(tmp_path, capsys, content, message):
    src = tmp_path / "c.json"
    if content is not None:
        src.write_text(content, encoding="utf-8")
    assert main(["render", str(src)]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and "Traceback" not in err


def test_prover_render_fourier_certificate_has_markdown_only(tmp_path, capsys):
    src_dir = ROOT / "certificates" / "k98" / "K1"
    src = tmp_path / "dd-4-fourier-N4-r1.json"
    src.write_text((src_dir / "dd-4-fourier-N4-r1.json").read_text(encoding="utf-8"), encoding="utf-8")
    assert main(["render", str(src)]) == 0
    assert (tmp_path / "dd-4-fourier-N4-r1.md").read_text(encoding="utf-8") == \
        (src_dir / "dd-4-fourier-N4-r1.md").read_text(encoding="utf-8")
    assert main(["render", str(src), "--format", "both"]) == 0  # both: the documents it has
    assert main(["render", str(src), "--format", "tex"]) == 2
    assert "has no tex rendering" in capsys.readouterr().err


def test_copy_is_not_modified_by_rendering():
    cert = demo()
    snapshot = copy.deepcopy(cert)
    render_documents(cert)
    assert cert == snapshot
