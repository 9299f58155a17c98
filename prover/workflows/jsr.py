"""``prover jsr FILE.toml``: the joint spectral radius of a finite family of rational matrices.

Exact where a dominant product's leading eigenvector closes an invariant polytope over ``Q(μ)``
(:mod:`prover.methods.jsr.extremal_field`), else a certified bracket
(:mod:`prover.methods.jsr.family_bracket`).  One certificate (``prover-jsr-certificate``, .json + .md),
checked by :mod:`prover.check.jsr_family` before anything is written or shown.
"""

from __future__ import annotations

from dataclasses import dataclass

from flint import fmpq, fmpq_mat

from prover.certificates.common import dumps
from prover.certificates.files import file_stem, write_certificate_files
from prover.certificates.jsr import jsr_certificate
from prover.check import check_certificate
from prover.errors import InputError, Undecided
from prover.input.family import Family, load_family
from prover.methods.jsr.extremal_field import FieldPolytope, NoExact, field_polytope
from prover.methods.jsr.family_bracket import family_bracket
from prover.render.jsr import jsr_markdown
from prover.workflows.common import deadline

__all__ = ["JsrOptions", "JsrResult", "run_jsr", "MAX_SEARCH_LENGTH"]

MAX_SEARCH_LENGTH = 16


@dataclass(frozen=True)
class JsrOptions:
    file: str
    max_length: int = 13            # products searched (binary budget: m^k <= 2^max_length)
    out: str = "certificates"
    time_limit: float | None = None
    sets: tuple[str, ...] = ()      # --set t=VALUE for a family with one parameter


@dataclass
class JsrResult:
    family: Family
    cert: dict
    lines: list[str]                # what the checker verified
    path: str
    reason: str | None              # why there is no exact value (None: exact)


def run_jsr(options: JsrOptions) -> JsrResult:
    if not 1 <= options.max_length <= MAX_SEARCH_LENGTH:
        raise InputError(f"--max-length must be in 1..{MAX_SEARCH_LENGTH}, got {options.max_length}")
    fam = load_family(options.file, options.sets)
    N = len(fam.matrices[0])
    mats = tuple(fmpq_mat(N, N, [fmpq(x.numerator, x.denominator) for row in m for x in row]) for m in fam.matrices)
    stop = deadline(options.time_limit)
    result = field_polytope(mats, max_length=options.max_length, should_stop=stop)
    reason = None
    if isinstance(result, NoExact):
        reason = result.reason
        result = family_bracket(mats, max_length=max(options.max_length, 10), should_stop=stop)
        if result is None:
            raise Undecided(f"{fam.name}: no exact value ({reason}) and no certified bracket found")
        product = result.word
    else:
        assert isinstance(result, FieldPolytope)
        product = result.word
    cert = jsr_certificate(fam, mats, product, result)
    lines = check_certificate(cert)  # what is written and shown has been verified
    sub = () if fam.substitution is None else (f"{fam.substitution[0]}={fam.substitution[1]}",)
    stem = file_stem(fam.name, *sub, "jsr")
    path = write_certificate_files(options.out, stem, {".json": dumps(cert), ".md": lambda: jsr_markdown(cert, lines)})
    return JsrResult(fam, cert, lines, path, reason)
