"""Renderers of certificates: Markdown (GitHub) and LaTeX (pdflatex).

Shown = verified: a certificate is rendered only after the independent
checker (:func:`prover.check.check_certificate`) has accepted it, and what the
documents show is derived from what the checker verified (numbers from their
minimal polynomials and isolating intervals, statements and theorems from the
registry, the scheme's identity from its source; see :mod:`.numbers`,
:mod:`.identity`).  A rejected certificate raises the checker's
:class:`~prover.errors.CheckFailure`.  Rendering is deterministic: the same
dict gives the same text (no dates; the certificate's ``generator`` field,
which the checker cannot verify, is not shown).

The documents are jinja2 templates in ``templates/`` (environment in
:mod:`.jinja`, one section template pair per registry section in
``templates/sections/``); :mod:`.context` turns the certificate into the
values they lay out, assembling the views of :mod:`.scheme_view`,
:mod:`.conclusion`, :mod:`.evidence_view` and :mod:`.matrices_view`, with
:mod:`.numbers` typesetting the numbers, :mod:`.expr` the coefficient strings
and polynomials and :mod:`.texts` escaping for each language (:mod:`.style`).
"""

from __future__ import annotations

from prover.check import check_certificate
from prover.render.document import latex_document, markdown_document

__all__ = ["render_markdown", "render_latex", "render_documents"]

_LAYOUTS = {"md": markdown_document, "tex": latex_document}


def render_documents(cert: dict, formats=("md", "tex"), brief: bool = False) -> dict[str, str]:
    """``{format: text}`` for ``formats`` (``"md"``, ``"tex"``), the certificate checked once.

    ``brief``: without DGL88's matrices and the evidence appendix (both stay in the JSON;
    ``prover render`` lays them out), as ``prover report`` writes its certificates."""
    unknown = [f for f in formats if f not in _LAYOUTS]
    if unknown:
        raise ValueError(f"unknown document format(s) {unknown} (known: {', '.join(_LAYOUTS)})")
    check_certificate(cert)
    return {f: _LAYOUTS[f](cert, brief) for f in formats}


def render_markdown(cert: dict) -> str:
    """The checked certificate as a GitHub Markdown document."""
    return render_documents(cert, ("md",))["md"]


def render_latex(cert: dict) -> str:
    """The checked certificate as a standalone LaTeX document (pure ASCII, pdflatex)."""
    return render_documents(cert, ("tex",))["tex"]
