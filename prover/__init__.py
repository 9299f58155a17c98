"""prover: exact proofs of convergence and smoothness ranges of binary and
m-ary subdivision schemes with at most one free parameter, with independently
checkable certificates.  The commands (``prover --help``): ``certify`` (the
C^k region by the L-step norm criterion), ``decide`` (the two-sided C^k
answer: norms, refuting products, invariant polytopes), ``regularity``
(certified Hölder brackets), ``report`` (a paper-ready report on a scheme),
``render`` (a checked certificate as Markdown/LaTeX), ``check`` (the
independent checker), ``fourier``, ``corridor``, ``reproduce`` and more.

Public API
----------
Input:        :func:`load_scheme`, :func:`parse_expression`, :class:`SchemeSpec`
Schemes:      :class:`Scheme`, :class:`Laurent`
Derivations:  :func:`derived_scheme`, :func:`step_rows`, :func:`control_matrices`,
              :func:`charpoly`, :func:`consistency`, :func:`divisibility`
Exact sets:   :class:`RealAlgebraic`, :func:`real_roots`
Regions:      :func:`contractivity_region` (DGL Theorem 3.4),
              :func:`spectral_region` (DGL Corollary 3.3),
              :func:`analyse_smoothness` (the certified C^l region)
Certificates: :func:`build_certificate`, :func:`dumps`, :func:`check_certificate`
DGL matrices: :func:`paper_matrices` (A, A_0, A_1, E_M, C, C_0, C_1 of DGL (2.9)–(3.24))
Limits:       :func:`limit_stencil` (exact limit / derivative weights, DGL Theorem 3.3, Remark 4.3)
Jupyter:      :func:`certify` (one call: scheme -> :class:`Certificate`, a dict that displays itself)
Fourier:      :func:`transfer_function`, :func:`analyse_fourier` (certified K98 Theorem 7 and (18)),
              :func:`fourier_certificate` (loaded on first use: numpy)
Errors:       :class:`ProverError`, :class:`InputError`, :class:`SchemeError`, :class:`CheckFailure`
"""

__version__ = "0.1.0"

import importlib  # noqa: E402

from prover.errors import CheckFailure, InputError, ProverError, SchemeError  # noqa: E402
from prover.algebra.scheme import Laurent, Scheme  # noqa: E402
from prover.exact.algebraic import RealAlgebraic, real_roots  # noqa: E402
from prover.algebra.derive import (charpoly, consistency, control_matrices, derived_scheme,  # noqa: E402
                                   divisibility, step_rows)
from prover.methods.dgl.contract import contractivity_region  # noqa: E402
from prover.methods.dgl.spectral import spectral_region  # noqa: E402
from prover.methods.dgl.smoothness import analyse_smoothness  # noqa: E402
from prover.input.spec import SchemeSpec, load_scheme, parse_expression  # noqa: E402
from prover.certificates.dgl import build_certificate, dumps  # noqa: E402
from prover.algebra.matrices import PaperMatrices, paper_matrices  # noqa: E402
from prover.algebra.stencils import LimitStencil, RatFunc, limit_stencil  # noqa: E402
from prover.workflows.display import Certificate, certify  # noqa: E402


_FOURIER = {"transfer_function": "prover.methods.kobbelt.transfer", "TransferFunction": "prover.methods.kobbelt.transfer",
            "analyse_fourier": "prover.methods.kobbelt.criteria", "FourierAnalysis": "prover.methods.kobbelt.criteria",
            "fourier_certificate": "prover.certificates.fourier"}


def __getattr__(name):
    """Lazy exports of the K98 Fourier modules (they import numpy)."""
    if name in _FOURIER:
        return getattr(importlib.import_module(_FOURIER[name]), name)
    raise AttributeError(f"module 'prover' has no attribute {name!r}")


def check_certificate(cert):
    """Verify a certificate dict with the independent checker (see :mod:`prover.check`)."""
    from prover.check import check_certificate as _check

    return _check(cert)


__all__ = [
    "ProverError", "InputError", "SchemeError", "CheckFailure",
    "Scheme", "Laurent", "RealAlgebraic", "real_roots",
    "charpoly", "consistency", "control_matrices", "derived_scheme", "divisibility", "step_rows",
    "contractivity_region", "spectral_region", "analyse_smoothness",
    "SchemeSpec", "load_scheme", "parse_expression",
    "build_certificate", "dumps", "check_certificate",
    "PaperMatrices", "paper_matrices", "LimitStencil", "RatFunc", "limit_stencil",
    "Certificate", "certify",
    *_FOURIER,
]
