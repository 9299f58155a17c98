"""A finite family of rational matrices from a TOML file (``prover jsr FILE.toml``).

    name = "sage-example"                # optional
    matrices = [[["3/5", "0"], ["1/5", "3/5"]],
                [["3/5", "-3/5"], ["0", "-1/5"]]]

Entries are strings in the scheme files' coefficient grammar (:func:`prover.input.grammar.parse_expression`,
never evaluated) or TOML integers; they must be constants (a parameter is not supported yet: rejected
by name).  Every matrix is square and of the same order.  Bad input is an :class:`InputError`
with one line naming the entry.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

from prover.errors import InputError
from prover.input.grammar import parse_expression
from prover.input.spec import read_toml

__all__ = ["Family", "load_family", "MAX_FAMILY_SIZE", "MAX_FAMILY_COUNT"]

MAX_FAMILY_SIZE = 32    # N (the checker's MAX_SIZE)
MAX_FAMILY_COUNT = 10   # matrices (the checker's MAX_ARITY: words are digit strings)


@dataclass(frozen=True)
class Family:
    name: str
    matrices: tuple[tuple[tuple[Fraction, ...], ...], ...]
    source: str


def _entry(x, where: str) -> Fraction:
    if isinstance(x, bool) or not isinstance(x, (str, int)):
        raise InputError(f"{where}: an entry is a string such as \"3/5\" or an integer, got {x!r}")
    if isinstance(x, int):
        return Fraction(x)
    try:
        value = parse_expression(x, []).constant_value() if x.strip() else None
    except InputError as e:
        raise InputError(f"{where}: {e} (prover jsr takes rational constants; a parameter is not supported)") from None
    if value is None:
        raise InputError(f"{where}: {x!r} is not a rational constant (a parameter is not supported by prover jsr)")
    return value


def load_family(ref: str) -> Family:
    table = read_toml(ref)
    unknown = sorted(set(table) - {"name", "matrices"})
    if unknown:
        raise InputError(f"{ref}: unknown key {unknown[0]!r} (known: name, matrices)")
    if "params" in table or "parameter" in table:  # pragma: no cover - caught above
        raise InputError(f"{ref}: a parameter is not supported by prover jsr")
    name = table.get("name", Path(ref).stem)
    if not isinstance(name, str) or not name:
        raise InputError(f"{ref}: name must be a non-empty string")
    ms = table.get("matrices")
    if not isinstance(ms, list) or not ms:
        raise InputError(f"{ref}: matrices must be a non-empty list of square matrices (lists of rows)")
    if len(ms) > MAX_FAMILY_COUNT:
        raise InputError(f"{ref}: {len(ms)} matrices, above the limit of {MAX_FAMILY_COUNT}")
    out, N = [], None
    for k, m in enumerate(ms):
        where = f"{ref}: matrices[{k}]"
        if not isinstance(m, list) or not m or any(not isinstance(r, list) for r in m):
            raise InputError(f"{where} must be a non-empty list of rows (lists of entries)")
        if N is None:
            N = len(m)
            if N > MAX_FAMILY_SIZE:
                raise InputError(f"{where} has order {N}, above the limit of {MAX_FAMILY_SIZE}")
        if len(m) != N or any(len(r) != N for r in m):
            raise InputError(f"{where} is not {N} x {N} (every matrix must be square, of the order of the first)")
        out.append(tuple(tuple(_entry(x, f"{where}[{i}][{j}]") for j, x in enumerate(r)) for i, r in enumerate(m)))
    if all(x == 0 for m in out for r in m for x in r):
        raise InputError(f"{ref}: every matrix is zero (the joint spectral radius is 0)")
    return Family(name, tuple(out), str(ref))
