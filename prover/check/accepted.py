"""A certificate this checker accepted, handed on so that it is not checked again.

:func:`accept` checks a private deep copy of the certificate (:func:`prover.check.check_certificate`)
and returns an :class:`Accepted` holding that copy and the checker's lines: later changes to the
caller's dict cannot reach it.  Renderers and pictures that receive an ``Accepted`` use its data
as checked; given a plain dict they check it themselves.  (A region certificate at area gap 1/100
takes seconds to check: ``prover decide … --plot`` checks it once, not once per output.)
"""

from __future__ import annotations

import copy

from prover.check import check_certificate

__all__ = ["Accepted", "accept", "accepted"]

_KEY = object()


class Accepted:
    """A checked certificate (only :func:`accept` makes one): ``cert`` and the checker's ``lines``."""

    __slots__ = ("_cert", "_lines")

    def __init__(self, key, cert: dict, lines):
        if key is not _KEY:
            raise TypeError("an Accepted certificate is made by prover.check.accepted.accept only")
        self._cert, self._lines = cert, tuple(lines)

    @property
    def cert(self) -> dict:
        """The checked certificate (the checker's own copy: do not change it)."""
        return self._cert

    @property
    def lines(self) -> tuple:
        return self._lines


def accept(cert: dict) -> Accepted:
    """Check a deep copy of ``cert``; raise CheckFailure if it is rejected."""
    own = copy.deepcopy(cert)
    return Accepted(_KEY, own, check_certificate(own))


def accepted(cert) -> Accepted:
    """``cert`` if it is already :class:`Accepted`, else :func:`accept` of it."""
    return cert if isinstance(cert, Accepted) else accept(cert)
