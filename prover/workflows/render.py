"""Render a certificate file (``prover render CERT.json``): Markdown and/or LaTeX,
written only after the independent checker has accepted the certificate.

A rejected certificate raises the checker's :class:`~prover.errors.CheckFailure`
(exit 1) and writes nothing; an unreadable file, a JSON value that is not a
certificate or a format without that rendering is an
:class:`~prover.errors.InputError` (exit 2).  The documents are written beside
the certificate (or into ``out``) under the certificate file's stem, all of
them or none.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass

from prover.certificates.files import write_certificate_files
from prover.check import check_certificate
from prover.errors import InputError
from prover.render import render_documents
from prover.render.fourier import render_fourier_markdown
from prover.render.regularity import regularity_documents
from prover.render.properties import render_properties
from prover.render.region import region_markdown
from prover.render.variety import variety_markdown

__all__ = ["RenderOptions", "render_file", "render_certificate", "FORMATS"]

FORMATS = ("md", "tex")


def _fourier(cert: dict, formats) -> dict[str, str]:
    check_certificate(cert)
    return {"md": render_fourier_markdown(cert)}


# The renderings of each certificate format: (documents it has, function(cert, formats) -> {format: text}).
# Each function checks the certificate before it lays it out.
_RENDERERS = {
    "prover-certificate": (("md", "tex"), render_documents),
    "prover-fourier-certificate": (("md",), _fourier),
    "prover-regularity-certificate": (("md", "tex"), regularity_documents),
    "prover-properties-certificate": (("md", "tex"), render_properties),
    "prover-variety-certificate": (("md",), lambda cert, formats: {"md": variety_markdown(cert)}),
    "prover-region-certificate": (("md",), lambda cert, formats: {"md": region_markdown(cert)}),
}


@dataclass(frozen=True)
class RenderOptions:
    certificate: str                       # the certificate's JSON file
    formats: tuple[str, ...] = FORMATS     # "md", "tex" (a subset)
    explicit: bool = False                 # the formats were asked for (not the default "both")
    out: str | None = None                 # directory for the documents (default: the certificate's)


def _read(path: str) -> dict:
    try:
        with open(path, encoding="utf-8") as fh:
            return json.load(fh)
    except (OSError, UnicodeDecodeError, ValueError) as exc:
        raise InputError(f"cannot read certificate {path}: {getattr(exc, 'strerror', None) or exc}") from None


def render_certificate(cert, formats=FORMATS, explicit: bool = False, name: str = "the certificate",
                       stem: str | None = None) -> dict[str, str]:
    """Check ``cert`` (a dict) and render the requested ``formats`` that its format has:
    ``{format: text}``.  ``explicit``: a requested format it does not have is an error;
    ``name`` names the certificate in the one-line errors; ``stem`` the file a regularity
    document names in its "How to check"."""
    kind = cert.get("format") if isinstance(cert, dict) else None
    if not isinstance(kind, str) or kind not in _RENDERERS:
        known = ", ".join(_RENDERERS)
        raise InputError(f"{name} is not a certificate that prover render lays out ({known})")
    has, render = _RENDERERS[kind]
    missing = [f for f in formats if f not in has]
    if missing and explicit:
        raise InputError(f"{name}: a {kind} has no {'/'.join(missing)} rendering (it has: {', '.join(has)})")
    formats = tuple(f for f in formats if f in has)
    if not formats:
        return {}
    # a regularity document names its own file in "How to check"
    texts = render(cert, formats, stem) if kind == "prover-regularity-certificate" else render(cert, formats)
    return {f: texts[f] for f in formats}


def render_file(options: RenderOptions) -> list[str]:
    """Check the certificate, render the requested formats it has, write them; returns the paths."""
    path = options.certificate
    stem = os.path.basename(path)
    stem = stem[:-5] if stem.endswith(".json") else stem
    texts = render_certificate(_read(path), options.formats, options.explicit, path, stem)
    out = options.out if options.out is not None else (os.path.dirname(path) or ".")
    write_certificate_files(out, stem, {f".{f}": texts[f] for f in texts})
    return [os.path.join(out, f"{stem}.{f}") for f in texts]
