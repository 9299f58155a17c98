"""A finite family of rational matrices from a TOML file (``prover jsr FILE.toml``).

    name = "sage-example"                # optional
    matrices = [[["3/5", "0"], ["1/5", "3/5"]],
                [["3/5", "-3/5"], ["0", "-1/5"]]]

Entries are strings in the scheme files' coefficient grammar (:func:`prover.input.grammar.parse_expression`,
never evaluated) or TOML integers.  One parameter may be declared (``params = ["t"]``) and must then be
fixed by ``--set t=VALUE`` (a rational constant): the JSR is computed at that value; or left free with
``--param-range LO,HI`` (:func:`load_family` with ``free=True``): the entries are then polynomials in it
(``Family.polynomials``: ascending coefficients per entry).  Every matrix is square and of the same order.  Bad input is an :class:`InputError`
with one line naming the entry.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

from prover.errors import InputError
from prover.input.grammar import Poly, parse_expression
from prover.input.spec import read_toml

__all__ = ["Family", "load_family", "MAX_FAMILY_SIZE", "MAX_FAMILY_COUNT"]

MAX_FAMILY_SIZE = 32    # N (the checker's MAX_SIZE)
MAX_FAMILY_COUNT = 10   # matrices (the checker's MAX_ARITY: words are digit strings)


@dataclass(frozen=True)
class Family:
    name: str
    matrices: tuple[tuple[tuple[Fraction, ...], ...], ...]
    source: str
    substitution: tuple[str, Fraction] | None = None   # (parameter, value) of --set
    param: str | None = None                            # the free parameter (``free=True``), else None
    polynomials: tuple | None = None                    # with ``param``: per matrix, row, entry its coefficients


def _entry(x, where: str, params: tuple[str, ...] = (), values: dict | None = None) -> Fraction:
    if isinstance(x, bool) or not isinstance(x, (str, int)):
        raise InputError(f"{where}: an entry is a string such as \"3/5\" or an integer, got {x!r}")
    if isinstance(x, int):
        return Fraction(x)
    try:
        poly = parse_expression(x, list(params)) if x.strip() else None
    except InputError as e:
        raise InputError(f"{where}: {e} (prover jsr takes rational constants or the declared parameter)") from None
    if poly is not None and values:
        poly = poly.substitute({p: Poly.constant(params, v) for p, v in values.items()})
    value = None if poly is None else poly.constant_value()
    if value is None:
        raise InputError(f"{where}: {x!r} is not a rational constant")
    return value


def _poly_entry(x, where: str, param: str) -> tuple[Fraction, ...]:
    """An entry as the ascending coefficients of a polynomial in ``param`` (exact, the grammar's)."""
    if isinstance(x, bool) or not isinstance(x, (str, int)):
        raise InputError(f"{where}: an entry is a string such as \"3/5\" or an integer, got {x!r}")
    if isinstance(x, int):
        return (Fraction(x),)
    try:
        poly = parse_expression(x, [param]) if x.strip() else None
    except InputError as e:
        raise InputError(f"{where}: {e} (prover jsr takes polynomials in the declared parameter)") from None
    if poly is None:
        raise InputError(f"{where}: {x!r} is empty")
    cs = poly.to_fmpq_poly(param).coeffs()
    return tuple(Fraction(int(c.p), int(c.q)) for c in cs) or (Fraction(0),)


def _parameter(table: dict, ref: str, sets, free: bool = False) -> tuple[tuple[str, ...], dict]:
    params = table.get("params", [])
    if not isinstance(params, list) or len(params) > 1 or any(not isinstance(p, str) or not p.isidentifier()
                                                                 for p in params):
        raise InputError(f"{ref}: params must be a list of at most one name (prover jsr takes one parameter)")
    values = {}
    for text in sets:
        target, eq, expr = text.partition("=")
        target = target.strip()
        if not eq or target not in params:
            declared = ", ".join(params) or "none"
            raise InputError(f"--set {text!r}: expected NAME=VALUE for a declared parameter (declared: {declared})")
        if target in values:
            raise InputError(f"--set {text!r}: {target!r} is set twice")
        try:
            v = parse_expression(expr, []).constant_value()
        except InputError as e:
            raise InputError(f"--set {text!r}: {e}") from None
        if v is None:
            raise InputError(f"--set {text!r}: the value must be a rational constant")
        values[target] = v
    if params and params[0] not in values and not free:
        raise InputError(f"{ref}: the parameter {params[0]!r} must be fixed with --set {params[0]}=VALUE "
                         "(the JSR over an interval is not supported by prover jsr)")
    return tuple(params), values


def load_family(ref: str, sets=(), free: bool = False) -> Family:
    """The family of the file; ``free``: its one declared parameter stays free (``--param-range``)."""
    table = read_toml(ref)
    unknown = sorted(set(table) - {"name", "matrices", "params"})
    if unknown:
        raise InputError(f"{ref}: unknown key {unknown[0]!r} (known: name, matrices, params)")
    params, values = _parameter(table, ref, sets, free)
    if free and (not params or sets):
        raise InputError(f"{ref}: --param-range needs one declared parameter (params = [\"t\"]) and no --set")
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
        if free:
            out.append(tuple(tuple(_poly_entry(x, f"{where}[{i}][{j}]", params[0]) for j, x in enumerate(r))
                             for i, r in enumerate(m)))
            continue
        out.append(tuple(tuple(_entry(x, f"{where}[{i}][{j}]", params, values) for j, x in enumerate(r))
                         for i, r in enumerate(m)))
    if free:
        if all(c == 0 for m in out for r in m for x in r for c in x):
            raise InputError(f"{ref}: every matrix is zero (the joint spectral radius is 0)")
        at0 = tuple(tuple(tuple(x[0] for x in r) for r in m) for m in out)
        return Family(name, at0, str(ref), None, params[0], tuple(out))
    if all(x == 0 for m in out for r in m for x in r):
        raise InputError(f"{ref}: every matrix is zero (the joint spectral radius is 0)")
    sub = (params[0], values[params[0]]) if params else None
    return Family(name, tuple(out), str(ref), sub)
