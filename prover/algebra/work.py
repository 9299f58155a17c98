"""The checker's work limits, applied by the prover before the work (so the prover never
writes a certificate its checker refuses for its size).

The counts are the checker's own (:mod:`prover.check.derive`: determinants and
interpolations in 64-bit words, within MAX_MATRIX_WORK); the prover evaluates them on
its matrices, which are the checker's matrices (the same definitions, DGL88 (2.11),
(3.24), JSR.md §1), and raises a one-line InputError naming the limit and the cost.
"""

from __future__ import annotations

from prover.check import derive as checker
from prover.check.limits import MAX_MATRIX_WORK
from prover.errors import InputError

__all__ = ["refuse_matrix_work", "refuse_charpolys", "refuse_critical", "refuse_product", "refuse_word"]


def refuse_matrix_work(what: str, args: tuple, hint: str = "") -> None:
    """An InputError when ``args`` (``(evaluations, order, bits, interpolations)``) cost the
    checker more than MAX_MATRIX_WORK."""
    work, value_bits = checker.work_count(*args)
    if work > MAX_MATRIX_WORK:
        evaluations, order = args[0], args[1]
        raise InputError(f"{what}: the checker would evaluate {evaluations} determinants of order {order} with "
                         f"values of up to {value_bits} bits, {work:.3g} word operations, above MAX_MATRIX_WORK = "
                         f"{MAX_MATRIX_WORK:.3g} (prover/check/limits.py){hint}")


def refuse_charpolys(matrices: dict, what: str) -> None:
    """The characteristic polynomials of ``{name: matrix}`` (the certificate's ``matrices``)."""
    for name, m in matrices.items():
        refuse_matrix_work(f"{what}: det(lambda I - {name})", checker.charpoly_args(m),
                           "; the coefficients' degree in the parameter or their size is too large")


def refuse_critical(matrices, what: str) -> None:
    """The critical polynomials of the control matrices (the ``spectral`` condition)."""
    for e, m in enumerate(matrices):
        refuse_matrix_work(f"{what}: the critical polynomials of C_{e}", checker.critical_args(m),
                           "; the coefficients' degree in the parameter or their size is too large")


def refuse_word(mats, word: str) -> None:
    """The product of ``word`` over ``mats``: ``len(word) x N^3 x (degree + 1)`` (``spectral-product``)."""
    n, d = len(mats[0]), max(checker.degree_of(m) for m in mats)
    if len(word) * n ** 3 * (d + 1) > MAX_MATRIX_WORK:
        raise InputError(f"the product {word}: {len(word)} products of {n}x{n} matrices of degree {d} are above "
                         f"MAX_MATRIX_WORK = {MAX_MATRIX_WORK:.3g} (prover/check/limits.py); use a smaller --max-length")


def refuse_product(P, word: str) -> None:
    """The characteristic and pair polynomials of the product ``P`` of ``word`` (``spectral-product``)."""
    hint = "; use a smaller --max-length"
    refuse_matrix_work(f"the product {word}", checker.charpoly_args(P), hint)
    refuse_matrix_work(f"the product {word}", checker.pair_args(P), hint)
