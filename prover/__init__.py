"""prover: exact proofs of convergence and smoothness ranges of binary and
m-ary subdivision schemes with one free parameter (``decide``: two, where the
sum rules of C^k hold on a curve), with independently checkable certificates.
The commands (``prover --help``): ``certify`` (the C^k region by the L-step norm
criterion), ``decide`` (the two-sided C^k answer: norms, refuting products,
invariant polytopes), ``regularity``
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

# Nothing heavy is imported here: ``import prover`` (and so ``prover --version``) loads only the
# errors; every other public name is imported from its module on first use (``__getattr__``).

import importlib  # noqa: E402
import types  # noqa: E402

from prover.errors import CheckFailure, InputError, ProverError, SchemeError, Undecided  # noqa: E402

_API = ("certify", "decide", "regularity", "report", "render", "jsr", "Certificate", "Regularity", "Report",
        "Rendered", "JointSpectralRadius")
_LAZY = {
    **dict.fromkeys(("Scheme", "Laurent"), "prover.algebra.scheme"),
    **dict.fromkeys(("RealAlgebraic", "real_roots"), "prover.exact.algebraic"),
    **dict.fromkeys(("charpoly", "consistency", "control_matrices", "derived_scheme", "divisibility",
                     "step_rows"), "prover.algebra.derive"),
    "contractivity_region": "prover.methods.dgl.contract",
    "spectral_region": "prover.methods.dgl.spectral",
    "analyse_smoothness": "prover.methods.dgl.smoothness",
    **dict.fromkeys(("SchemeSpec", "load_scheme", "parse_expression"), "prover.input.spec"),
    **dict.fromkeys(("build_certificate", "dumps"), "prover.certificates.dgl"),
    **dict.fromkeys(("PaperMatrices", "paper_matrices"), "prover.algebra.matrices"),
    **dict.fromkeys(("LimitStencil", "RatFunc", "limit_stencil"), "prover.algebra.stencils"),
    **dict.fromkeys(_API, "prover.api"),
}
_FOURIER = {"transfer_function": "prover.methods.kobbelt.transfer", "TransferFunction": "prover.methods.kobbelt.transfer",
            "analyse_fourier": "prover.methods.kobbelt.criteria", "FourierAnalysis": "prover.methods.kobbelt.criteria",
            "fourier_certificate": "prover.certificates.fourier"}
_LAZY.update(_FOURIER)


def __getattr__(name):
    """The public names, imported from their modules on first use (numpy, scipy, sympy, jinja2
    are loaded only by the modules that need them)."""
    if name in _LAZY:
        value = getattr(importlib.import_module(_LAZY[name]), name)
        if name != "render":  # cached; ``render`` is the property of _Package below
            globals()[name] = value
        return value
    raise AttributeError(f"module 'prover' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(__all__))


def check_certificate(cert):
    """Verify a certificate dict with the independent checker (see :mod:`prover.check`)."""
    from prover.check import check_certificate as _check

    return _check(cert)


class _Package(types.ModuleType):
    """The ``prover`` module: ``prover.render`` stays the API function :func:`prover.api.render`
    after the subpackage ``prover/render/`` is imported (the import system then sets the
    attribute ``render`` of its parent to the subpackage; that is ignored here).  The
    subpackage is reached by ``from prover.render import ...`` or
    ``importlib.import_module("prover.render")``, never by ``import prover.render as X``."""

    @property
    def render(self):
        override = self.__dict__.get("_render_override")
        return override if override is not None else __getattr__("render")

    @render.setter
    def render(self, value):
        if not isinstance(value, types.ModuleType):  # e.g. monkeypatch.setattr(prover, "render", ...)
            self.__dict__["_render_override"] = value

    @render.deleter
    def render(self):
        self.__dict__.pop("_render_override", None)


__all__ = [
    "ProverError", "InputError", "SchemeError", "CheckFailure", "Undecided",
    "Scheme", "Laurent", "RealAlgebraic", "real_roots",
    "charpoly", "consistency", "control_matrices", "derived_scheme", "divisibility", "step_rows",
    "contractivity_region", "spectral_region", "analyse_smoothness",
    "SchemeSpec", "load_scheme", "parse_expression",
    "build_certificate", "dumps", "check_certificate",
    "PaperMatrices", "paper_matrices", "LimitStencil", "RatFunc", "limit_stencil",
    *_API,
    *_FOURIER,
]

import sys  # noqa: E402

sys.modules[__name__].__class__ = _Package
