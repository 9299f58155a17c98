"""Which scheme a certificate is about, as a reader is told.

Only what the checker verifies is shown: a ``catalog:X`` source is the catalog
scheme ``X`` (the checker compares the coefficients with the catalog's), and
its name is ``X`` whatever the certificate's ``name`` field says; any other
source is a scheme read from a file, named by the certificate's ``digest`` of
its coefficient lists (``sha256:`` and 64 hex digits, which the checker
recomputes) and never by a catalog entry: ``file scheme sha256:263b4339f93d…``.
The file's own ``name`` is free text (it may say anything, "dd-8, proved C^3");
it is kept only as :attr:`Identity.label`, which documents show in quotes as
an unverified label, never as the scheme's name.  The file's path
(machine-specific) is not shown.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from prover.errors import CheckFailure
from prover.input.catalog import is_catalog_name

__all__ = ["Identity", "scheme_identity", "source_words", "SHORT_DIGEST"]

_DIGEST = re.compile(r"(?:sha256:)?([0-9a-f]{64})")
SHORT_DIGEST = 12  # hex digits of the digest in a file scheme's name (the full digest is in the Scheme section)
_MAX_LABEL = 80     # characters of the free-text label shown


@dataclass(frozen=True)
class Identity:
    kind: str              # "catalog" or "file"
    name: str              # what the scheme is called: the catalog name, or "file scheme sha256:<12 hex>…"
    digest: str | None     # "sha256:<hex>" of a file scheme, when the certificate records one
    label: str | None = None  # a file scheme's free-text ``name`` (not verified), if any

    @property
    def heading(self) -> str:
        """The name as a title starts: a catalog name as it is (``dd-6``), else capitalised."""
        return self.name if self.kind == "catalog" else self.name[:1].upper() + self.name[1:]

    def label_words(self) -> str | None:
        """``the file labels it “…”: free text, not verified``, or None."""
        if not self.label:
            return None
        text = self.label if len(self.label) <= _MAX_LABEL else self.label[:_MAX_LABEL - 1] + "…"
        return f"the file labels it “{text}”: free text, not verified"


def source_words(ident: Identity) -> str:
    """Plain words for where the scheme comes from: ``catalog scheme dd-4``, or ``file scheme with
    the digest sha256:<64 hex> of its coefficient lists`` and its quoted label."""
    if ident.kind == "catalog":
        return f"catalog scheme {ident.name}"
    text = (f"file scheme with the digest {ident.digest} of its coefficient lists" if ident.digest
            else "file scheme (no digest of its coefficient lists recorded)")
    return text + (f" ({ident.label_words()})" if ident.label else "")


def scheme_identity(scheme: dict) -> Identity:
    """The identity of the certificate's ``scheme`` (an unknown catalog name is a CheckFailure)."""
    source = str(scheme.get("source", ""))
    if source.startswith("catalog:"):
        name = source[len("catalog:"):]
        if not is_catalog_name(name):
            raise CheckFailure(f"render: {source!r} names no scheme of the catalog")
        return Identity("catalog", name, None)
    m = _DIGEST.fullmatch(str(scheme.get("digest", "")))
    digest = "sha256:" + m.group(1) if m else None
    name = f"file scheme sha256:{m.group(1)[:SHORT_DIGEST]}…" if m else "file scheme (no digest recorded)"
    label = " ".join(str(scheme.get("name", "")).split()) or None
    return Identity("file", name, digest, label)

