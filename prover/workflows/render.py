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

__all__ = ["RenderOptions", "render_file", "FORMATS"]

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
            cert = json.load(fh)
    except (OSError, UnicodeDecodeError, ValueError) as exc:
        raise InputError(f"cannot read certificate {path}: {getattr(exc, 'strerror', None) or exc}") from None
    if not isinstance(cert, dict) or cert.get("format") not in _RENDERERS:
        known = ", ".join(_RENDERERS)
        raise InputError(f"{path} is not a certificate that prover render lays out ({known})")
    return cert


def render_file(options: RenderOptions) -> list[str]:
    """Check the certificate, render the requested formats it has, write them; returns the paths."""
    path = options.certificate
    cert = _read(path)
    has, render = _RENDERERS[cert["format"]]
    missing = [f for f in options.formats if f not in has]
    if missing and options.explicit:
        raise InputError(f"{path}: a {cert['format']} has no {'/'.join(missing)} rendering "
                         f"(it has: {', '.join(has)})")
    formats = tuple(f for f in options.formats if f in has)
    stem = os.path.basename(path)
    stem = stem[:-5] if stem.endswith(".json") else stem
    # a regularity document names its own file in "How to check"
    texts = render(cert, formats, stem) if cert["format"] == "prover-regularity-certificate" else render(cert, formats)
    out = options.out if options.out is not None else (os.path.dirname(path) or ".")
    write_certificate_files(out, stem, {f".{f}": texts[f] for f in formats})
    return [os.path.join(out, f"{stem}.{f}") for f in formats]
