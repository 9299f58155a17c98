"""Feeding the checker a certificate it must reject, in tests."""

from __future__ import annotations

import pytest

from prover.check import check_certificate
from prover.errors import CheckFailure


def rejects(cert, fragment):
    """``prover check`` rejects ``cert`` with a message containing ``fragment``."""
    with pytest.raises(CheckFailure) as exc:
        check_certificate(cert)
    assert fragment in str(exc.value), str(exc.value)
