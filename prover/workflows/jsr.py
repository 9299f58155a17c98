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
from prover.certificates.jsr_range import jsr_range_certificate
from prover.check.curve_polytope import MAX_SIZE as MAX_CURVE_SIZE
from prover.methods.jsr.family_function import jsr_function
from prover.render.jsr import jsr_markdown, jsr_range_markdown
from prover.workflows.common import deadline

__all__ = ["JsrOptions", "JsrResult", "JsrRangeResult", "run_jsr", "run_jsr_range", "MAX_SEARCH_LENGTH"]

MAX_SEARCH_LENGTH = 16


@dataclass(frozen=True)
class JsrOptions:
    file: str
    max_length: int = 13            # products searched (binary budget: m^k <= 2^max_length)
    out: str = "certificates"
    time_limit: float | None = None
    sets: tuple[str, ...] = ()      # --set t=VALUE for a family with one parameter
    param_range: tuple | None = None  # (LO, HI): the exact JSR per piece of the free parameter


@dataclass
class JsrResult:
    family: Family
    cert: dict
    lines: list[str]                # what the checker verified
    path: str
    reason: str | None              # why there is no exact value (None: exact)


@dataclass
class JsrRangeResult:
    family: Family
    cert: dict
    lines: list[str]                # what the checker verified
    path: str
    notes: list[str]                # what the exact search did not close (search, not a claim)


def run_jsr_range(options: JsrOptions) -> JsrRangeResult:
    """``--param-range``: the exact JSR per piece (:mod:`prover.methods.jsr.family_function`), checked, written."""
    lo, hi = options.param_range
    if not lo < hi:
        raise InputError(f"--param-range needs LO < HI, got {lo},{hi}")
    fam = load_family(options.file, options.sets, free=True)
    if len(fam.matrices[0]) > MAX_CURVE_SIZE:
        raise InputError(f"{fam.name}: matrices of order {len(fam.matrices[0])}, above the curve polytopes' limit "
                         f"{MAX_CURVE_SIZE} (prover/check/curve_polytope.py)")
    scale, pieces, notes = jsr_function(fam.polynomials, lo, hi, should_stop=deadline(options.time_limit))
    if not pieces:
        raise Undecided(f"{fam.name}: no curve polytope closed on [{lo}, {hi}] ({'; '.join(notes) or 'nothing found'})")
    cert = jsr_range_certificate(fam, scale, pieces, (lo, hi))
    lines = check_certificate(cert)  # what is written and shown has been verified
    stem = file_stem(fam.name, "jsr", f"range={lo},{hi}")
    path = write_certificate_files(options.out, stem, {".json": dumps(cert),
                                                       ".md": lambda: jsr_range_markdown(cert, lines)})
    return JsrRangeResult(fam, cert, lines, path, notes)


def run_jsr(options: JsrOptions) -> JsrResult:
    if not 1 <= options.max_length <= MAX_SEARCH_LENGTH:
        raise InputError(f"--max-length must be in 1..{MAX_SEARCH_LENGTH}, got {options.max_length}")
    if options.param_range is not None:
        return run_jsr_range(options)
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
