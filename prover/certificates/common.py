"""What every certificate shares: number and polynomial forms, the ``scheme`` and
``generator`` fields, deterministic JSON text and writing the files.

Used by the DGL88 certificates (:mod:`prover.certificates.dgl`) and the K98
Fourier certificates (:mod:`prover.certificates.fourier`,
:mod:`prover.certificates.fourier_range`); see docs/certificate-format.md.
"""

from __future__ import annotations

import hashlib
import json
import platform
from importlib import metadata

from prover.algebra.implicit import ImplicitScheme
from prover.algebra.scheme import as_poly, poly_str
from prover.certificates import files
from prover.exact.serial import algebraic_json, poly_json, q_str  # noqa: F401  (re-exported)
from prover.input.spec import SchemeSpec

__all__ = ["q_str", "poly_json", "algebraic_json", "rules_json", "scheme_coefficients", "scheme_digest", "scheme_header",
           "scheme_json", "generator_info",
           "write_certificate_files", "dumps"]


def rules_json(scheme) -> dict:
    """The rules of a (normalised) scheme as coefficient strings: ``even``/``odd`` for a binary
    scheme, ``arity`` and ``rules`` (m lists, ``f_{mi+ε} = Σ_j rules[ε][j] f_{i+j}``) otherwise."""
    rules = [[poly_str(c, scheme.param) for c in r] for r in scheme.rules()]
    if scheme.arity == 2:
        return {"even": rules[0], "odd": rules[1]}
    return {"arity": scheme.arity, "rules": rules}


def scheme_coefficients(spec) -> dict:
    """The coefficient lists of a certificate's ``scheme``: ``even``/``odd`` (binary),
    ``arity``/``rules`` (m-ary), or ``implicit`` and ``implicit_offset`` for an implicit
    scheme (K98 (2))."""
    s = spec.scheme
    if isinstance(s, ImplicitScheme):
        return {"implicit": [poly_str(as_poly(b), s.param) for b in s.beta], "implicit_offset": s.offset}
    return rules_json(s)


def scheme_digest(coefficients: dict) -> str:
    """``sha256:<hex>`` of the canonical JSON of the coefficient lists (docs/certificate-format.md,
    ``scheme.digest``); the checker recomputes it for a ``file:`` scheme."""
    text = json.dumps(coefficients, sort_keys=True, separators=(",", ":"))
    return "sha256:" + hashlib.sha256(text.encode()).hexdigest()


def scheme_header(spec) -> dict:
    """The part of a certificate's ``scheme`` that says where the scheme came from
    (with the ``digest`` of the coefficients for a ``file:`` scheme)."""
    s = spec.scheme
    header = {
        "name": s.name,
        "source": spec.source,
        "params": [s.param] if s.param else [],
        "declared_params": list(spec.declared_params),
        "substitutions": [list(x) for x in spec.substitutions],
    }
    if spec.source.startswith("file:"):
        header["digest"] = scheme_digest(scheme_coefficients(spec))
    return header


def scheme_json(spec: SchemeSpec) -> dict:
    return dict(scheme_header(spec), **scheme_coefficients(spec))


def generator_info() -> dict:
    def version(dist: str) -> str:
        try:
            return metadata.version(dist)
        except metadata.PackageNotFoundError:  # pragma: no cover
            return "unknown"

    return {
        "prover": version("subdivision-prover"),
        "python-flint": version("python-flint"),
        "sympy": version("sympy"),
        "python": platform.python_version(),
    }


write_certificate_files = files.write_certificate_files  # all of .json/.md/.tex or none


def dumps(cert: dict) -> str:
    """Deterministic JSON text: sorted keys, one-space indent, a list of numbers or strings on one line
    (a polytope's bases, a vertex, a polynomial's coefficients), final newline."""
    return _dump(cert, 0) + "\n"


def _dump(obj, level: int) -> str:
    if isinstance(obj, dict):
        if not obj:
            return "{}"
        pad = " " * (level + 1)
        items = [f"{pad}{json.dumps(k, ensure_ascii=False)}: {_dump(obj[k], level + 1)}" for k in sorted(obj)]
        return "{\n" + ",\n".join(items) + "\n" + " " * level + "}"
    if isinstance(obj, (list, tuple)):
        if all(not isinstance(x, (dict, list, tuple)) for x in obj):
            return json.dumps(list(obj), ensure_ascii=False)
        pad = " " * (level + 1)
        return "[\n" + ",\n".join(pad + _dump(x, level + 1) for x in obj) + "\n" + " " * level + "]"
    return json.dumps(obj, ensure_ascii=False)
