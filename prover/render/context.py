"""The view of a certificate that the templates lay out.

:func:`build_context` reads the certificate dict and returns plain dicts,
lists and strings, every piece of text already escaped and every formula
already typeset for one output language, described by a
:class:`~prover.render.style.Style`; the templates only arrange them.  The
registry (:mod:`prover.methods.registry`) gives the order of the evidence and
of the document's sections (one template pair each in ``templates/sections/``)
and the conditions' labels, statements and theorems.  The views are built in the order of the document, so that
the symbols of numbers without a closed form are numbered as they first appear.
"""

from __future__ import annotations

from prover.render.conclusion import conclusion_view, necessary_view, theorems_view
from prover.methods import registry
from prover.render.doc import Doc
from prover.render.evidence_view import evidence_views
from prover.render.matrices_view import matrices_view
from prover.render.provenance import checked_with
from prover.render.scheme_view import conditions_view, scheme_view, title_view
from prover.certificates.files import certificate_stem as file_stem
from prover.render.style import Style

__all__ = ["build_context"]


def build_context(cert: dict, style: Style) -> dict:
    """Everything the templates need, typeset for ``style``."""
    doc = Doc(cert, style)
    st = doc.st
    title = title_view(doc)
    conclusion = conclusion_view(doc)
    scheme = scheme_view(doc)
    conditions = conditions_view(doc)
    ev = evidence_views(doc)
    matrices = matrices_view(doc)
    return {
        "title": title,
        "var": st.m(doc.var) if doc.var else None,
        "var_raw": doc.var,
        "l": doc.l,
        "ar": doc.arity_view(),
        "C": st.m(f"C^{{{doc.l}}}"),
        "DlS": doc.dls(),
        "DlS_delta": doc.dls(delta=True),
        "max_length": (cert.get("claim") or {}).get("max_length"),
        "conclusion": conclusion,
        "numbers": doc.nums.definitions(),
        "scheme": scheme,
        "conditions": conditions,
        # the registry's sections in its order, each laid out by templates/sections/<name>.*.j2
        "sections": list(dict.fromkeys(e.section for e in registry.REGISTRY)),
        "ev": ev,
        "matrices": matrices,
        "theorems": theorems_view(doc, ev["isolated"]),
        "necessary": necessary_view(doc),
        "check": checked_with(cert, st, f"{file_stem(cert)}.json"),
        "stem": file_stem(cert),
        "format": st.text(f"{cert.get('format', '?')} version {cert.get('version', '?')}"),
        "brief": False,  # prover.render.document: True leaves out the matrices and the evidence
    }
