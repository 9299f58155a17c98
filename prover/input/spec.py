"""Scheme input: TOML scheme files, catalog lookup, ``--set``; produces a :class:`SchemeSpec`.

Coefficients are parsed by the safe grammar of :mod:`prover.input.grammar`
into exact polynomials (:class:`~prover.input.grammar.Poly`), which become a
``flint.fmpq_poly`` in the one free parameter once ``--set`` substitutions
have been applied.

**Parameter names.**  Declared names and ``--set`` targets get the same NFKC
normalisation as expressions (``ｗ`` is ``w``, as Python's parser reads it),
so a name is usable exactly when it is declared.  Names that the outputs use
for their own symbols are refused (:data:`RESERVED`: ``z``, ``x``, ``t``,
``λ``/``lam``, …, and indexed names like ``w_j`` or ``a_0``), so a printed
formula never mixes a parameter with a symbol of the same spelling.

A scheme file (TOML) looks like::

    name = "four-point"
    params = ["w"]
    even = ["0", "1", "0", "0"]            # a_0..a_m, DGL (2.1)
    odd  = ["-w", "1/2+w", "1/2+w", "-w"]  # b_0..b_m

or gives ``mask = [...]`` (alpha_offset, alpha_{offset+1}, ...) and
``offset = n`` instead of ``even``/``odd``.  An m-ary scheme (Dyn 1992;
``f_{mi+ε} = Σ_j r_ε[j] f_{i+j}``, ``ε = 0..m-1``) says ``arity = m`` (default
2, at most ``MAX_ARITY``) and gives ``rules = [r_0, …, r_{m-1}]`` (m lists of
equal length) or ``mask``/``offset`` (``f^{k+1}_n = Σ_i alpha_{n-mi} f^k_i``)::

    name = "ternary-four-point"
    params = ["mu"]
    arity = 3
    rules = [["0", "1", "0", "0"],
             ["-1/18-mu/6", "13/18+mu/2", "7/18-mu/2", "-1/18+mu/6"],
             ["-1/18+mu/6", "7/18-mu/2", "13/18+mu/2", "-1/18-mu/6"]]

``rules`` with ``arity = 2`` is ``[even, odd]``; ``even``/``odd`` need arity 2.
Catalog names (:mod:`prover.input.catalog`) are accepted wherever a file is.

Every error is a :class:`~prover.errors.InputError` (or its subclass
:class:`~prover.errors.SchemeError`) with a one-line message.
"""

from __future__ import annotations

import keyword
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

from flint import fmpq_poly

from prover.algebra.implicit import ImplicitScheme
from prover.algebra.scheme import Scheme
from prover.check.limits import MAX_ARITY, MAX_BITS, MAX_DEGREE, MAX_NESTING
from prover.errors import InputError, SchemeError
from prover.input import catalog
from prover.input.grammar import Poly, format_expression, normalise, parse_expression

__all__ = ["SchemeSpec", "PlaneSpec", "load_scheme", "RESERVED", "Poly", "parse_expression", "format_expression"]

RESERVED = {
    "z": "the symbol variable of α(z)",
    "x": "the variable of the transfer function λ(x) and of μ(x)",
    "t": "the parameter t = i/2^k, the difference order t and t = tan(πx/2)",
    "j": "the imaginary unit in e^(-2πjx)",
    "e": "e^(-2πjx)",
    "pi": "π", "π": "π",
    "lam": "λ (eigenvalues, transfer function; 'lam' in ASCII output)", "λ": "λ (eigenvalues, transfer function)",
    "alpha": "the symbol α(z)", "α": "the symbol α(z)",
    "tau": "the shift τ of the natural parametrisation", "τ": "the shift τ of the natural parametrisation",
    "Delta": "the difference operator Δ", "Δ": "the difference operator Δ",
}
"""Parameter names refused because the outputs use them for their own symbols (name -> what)."""

_INDEXED = re.compile(r"^[^\W\d_]_\w+$")
"""``w_j``, ``a_0``, ``c_1``: the weights and rule coefficients the outputs index."""

# -- schemes -------------------------------------------------------------


@dataclass(frozen=True)
class SchemeSpec:
    """A loaded scheme and how it was obtained.

    ``scheme`` has coefficients in the one free parameter (``scheme.param``);
    ``declared_params`` are the parameters the source declares;
    ``substitutions`` the ``--set`` pairs ``(name, canonical expression)`` in
    the order given; ``source`` is ``"catalog:NAME"`` or ``"file:" +`` the file path as given.
    """

    scheme: Scheme
    declared_params: tuple[str, ...]
    substitutions: tuple[tuple[str, str], ...]
    source: str


_KEYS = ("name", "params", "arity", "even", "odd", "rules", "mask", "offset", "implicit", "implicit_offset")


def _read_toml(ref: str) -> dict:
    """The table of the TOML file ``ref``."""
    try:
        data = Path(ref).read_bytes()
    except OSError as e:
        raise InputError(f"cannot read scheme file {ref!r}: {e.strerror or e}") from None
    try:
        table = tomllib.loads(data.decode("utf-8"))
    except UnicodeDecodeError:
        raise InputError(f"{ref}: not a UTF-8 text file") from None
    except tomllib.TOMLDecodeError as e:
        raise InputError(f"{ref}: invalid TOML: {' '.join(str(e).split())}") from None
    except (RecursionError, MemoryError):
        raise InputError(f"{ref}: invalid TOML: nested too deeply") from None
    if _depth(table) > MAX_NESTING:
        raise InputError(f"{ref}: invalid TOML: nested too deeply (more than {MAX_NESTING} levels, MAX_NESTING)")
    return table


def read_toml(ref: str) -> dict:
    """The table of the TOML file ``ref`` (one-line InputError when unreadable or invalid)."""
    return _read_toml(ref)


def _depth(value) -> int:
    """How deeply lists and tables nest in a parsed TOML value (iteratively: no recursion)."""
    deepest, stack = 0, [(value, 0)]
    while stack:
        v, d = stack.pop()
        deepest = max(deepest, d)
        if isinstance(v, dict):
            stack.extend((x, d + 1) for x in v.values())
        elif isinstance(v, list):
            stack.extend((x, d + 1) for x in v)
    return deepest


def _resolve(ref: str) -> tuple[dict, str]:
    """The scheme table named by ``ref`` and its source label."""
    if Path(ref).is_file() or ref.endswith(".toml"):
        return _read_toml(ref), "file:" + ref
    if catalog.is_catalog_name(ref):
        entry = catalog.catalog_entry(ref)
        return entry.table(), f"catalog:{entry.name}"
    raise InputError(
        f"unknown scheme {ref!r}: no such file, and not a catalog name "
        f"(catalog: {', '.join(catalog.catalog_names())})"
    )


def _check_params(params, where: str) -> tuple[str, ...]:
    """The declared parameter names (NFKC-normalised): distinct identifiers, none of :data:`RESERVED`."""
    if not isinstance(params, list):
        raise InputError(f"{where}: 'params' must be a list of names")
    seen: list[str] = []
    for given in params:
        p = normalise(given) if isinstance(given, str) else given
        if not isinstance(p, str) or not p.isidentifier() or keyword.iskeyword(p):
            raise InputError(f"{where}: parameter name {given!r} is not an identifier")
        if p in RESERVED:
            raise InputError(f"{where}: parameter name {given!r} is reserved for {RESERVED[p]}; choose another name")
        if _INDEXED.match(p):
            raise InputError(f"{where}: parameter name {given!r} looks like an indexed symbol of the output "
                             "(weights w_j, coefficients a_j, b_j); choose a name without '_'")
        if p in seen:
            what = f"{given!r}" if p == given else f"{given!r} (read as {p!r})"
            raise InputError(f"{where}: parameter {what} is declared twice")
        seen.append(p)
    return tuple(seen)


def _arity(table: dict, where: str) -> int:
    """``arity`` (default 2): an integer from 2 to MAX_ARITY."""
    m = table.get("arity", 2)
    if isinstance(m, bool) or not isinstance(m, int):
        raise InputError(f"{where}: 'arity' must be an integer, not {m!r}")
    if not 2 <= m <= MAX_ARITY:
        raise InputError(f"{where}: 'arity' must be from 2 to {MAX_ARITY} (MAX_ARITY), not {m}")
    return m


def _rule_lists(table: dict, arity: int, where: str) -> list:
    """``rules``: ``arity`` lists of equal length."""
    rules = table["rules"]
    if not isinstance(rules, list) or not all(isinstance(r, list) for r in rules):
        raise InputError(f"{where}: 'rules' must be a list of {arity} lists of coefficients")
    if len(rules) != arity:
        given = "" if "arity" in table else " (the default)"
        raise InputError(f"{where}: 'rules' has {len(rules)} lists but 'arity' is {arity}{given}; "
                         f"an m-ary scheme has m rules")
    lengths = {len(r) for r in rules}
    if len(lengths) > 1:
        raise InputError(f"{where}: the rules have different lengths {[len(r) for r in rules]}; "
                         "give every rule the same length (pad with \"0\")")
    return rules


def _entries(table: dict, key: str, params: tuple[str, ...], where: str) -> list[Poly]:
    """Parse the coefficient list ``table[key]`` (``key`` may be ``rules[ε]``: one list of ``rules``)."""
    values = table[key] if key in table else table["rules"][int(key[len("rules["):-1])]
    if not isinstance(values, list):
        raise InputError(f"{where}: {key!r} must be a list of coefficients")
    if not values:
        raise InputError(f"{where}: {key!r} is empty")
    out = []
    for i, v in enumerate(values):
        label = f"{where}: {key}[{i}]"
        if isinstance(v, float):
            raise InputError(f'{label}: {v!r} is a TOML float; write {v!r} as a string "{v!r}" so it is read exactly')
        if isinstance(v, bool) or not isinstance(v, (int, str)):
            raise InputError(f"{label}: {v!r} must be a string expression or an integer")
        if isinstance(v, int):
            out.append(Poly.constant(params, v))
            continue
        try:
            out.append(parse_expression(v, params))
        except InputError as e:
            raise InputError(f"{label}: {e}") from None
    return out


def _parse_sets(sets: Sequence[str], name: str, params: tuple[str, ...]) -> dict[str, Poly]:
    """The ``--set NAME=EXPR`` substitutions, in the order given."""
    out: dict[str, Poly] = {}
    given: dict[str, str] = {}
    declared = ", ".join(params) if params else "none"
    for s in sets:
        target, eq, expr = s.partition("=")
        target = normalise(target).strip()
        if not eq or not target.isidentifier():
            raise InputError(f"--set {s!r}: expected NAME=EXPR")
        if target not in params:
            raise InputError(f"--set {s!r}: {target!r} is not a parameter of scheme {name!r} (declared parameters: {declared})")
        if target in out:
            raise InputError(f"--set {s!r}: parameter {target!r} is set twice")
        try:
            out[target] = parse_expression(expr, params)
        except InputError as e:
            raise InputError(f"--set {s!r}: {e}") from None
        given[target] = s
    for target, value in out.items():
        used = [p for p in value.variables() if p in out]
        if used:
            what = "itself" if used == [target] else ", ".join(repr(p) for p in used) + ", which is also set"
            raise InputError(
                f"--set {given[target]!r}: the value uses {what}; "
                "write every value in the parameters that are not set"
            )
    return out


def _substituted(poly: Poly, substitutions: dict[str, Poly], label: str) -> Poly:
    """``poly`` with the ``--set`` values substituted, refused before any work if the result
    would exceed the grammar's degree limit (``a^64`` with ``a = b^64``) or after it if its
    coefficients exceed the bit limit."""
    if not substitutions:
        return poly
    degrees = [substitutions[p].degree() if p in substitutions else 1 for p in poly.params]
    bound = max((sum(e * d for e, d in zip(m, degrees)) for m, _ in poly.terms), default=0)
    if bound > MAX_DEGREE:
        raise InputError(f"{label}: with the --set values substituted it has degree up to {bound}, "
                         f"above the limit {MAX_DEGREE}")
    out = poly.substitute(substitutions)
    if out.bits() > MAX_BITS:
        raise InputError(f"{label}: with the --set values substituted its coefficients are too large "
                         f"(over {MAX_BITS} bits)")
    return out


def load_scheme(ref: str, sets: Sequence[str] = (), implicit: bool = False,
                plane: bool = False) -> "SchemeSpec | PlaneSpec":
    """Load a scheme from a catalog name or a TOML file and apply ``--set`` values.

    ``ref`` is a file if it names an existing file or ends in ``.toml``,
    otherwise a catalog name.  ``sets`` are ``"NAME=EXPR"`` strings,
    substituted simultaneously; at most one declared parameter may remain
    free, and it becomes the scheme's parameter (``None`` if none remains).
    Raises :class:`~prover.errors.InputError` for bad input and
    :class:`~prover.errors.SchemeError` for two or more free parameters or an
    all-zero mask.

    ``implicit = [beta_o, ...]`` with ``implicit_offset = o`` instead of the rules
    gives an implicit scheme (K98 (2), :class:`prover.algebra.implicit.ImplicitScheme`);
    only callers passing ``implicit=True`` (``prover fourier``) accept one.

    ``plane=True`` (``prover decide`` only): a scheme with exactly two declared parameters
    and no ``--set`` is returned as a :class:`PlaneSpec` (its mask in both parameters).
    """
    table, source = _resolve(ref)
    where = source.removeprefix("file:")
    unknown = [k for k in table if k not in _KEYS]
    if unknown:
        raise InputError(f"{where}: unknown key {unknown[0]!r} (allowed: {', '.join(_KEYS)})")
    name = table.get("name")
    if name is None:
        raise InputError(f"{where}: missing key 'name'")
    if not isinstance(name, str) or not name.strip():
        raise InputError(f"{where}: 'name' must be a non-empty string")
    params = _check_params(table.get("params", []), where)
    arity = _arity(table, where)

    listed = "rules" in table
    rules = "even" in table or "odd" in table
    masked = "mask" in table or "offset" in table
    implicit_rule = "implicit" in table or "implicit_offset" in table
    if listed and (rules or masked or implicit_rule):
        raise InputError(f"{where}: give 'rules' alone, without 'even'/'odd'/'mask'/'implicit'")
    if rules and arity != 2:
        raise InputError(f"{where}: 'even'/'odd' are the rules of a binary scheme; "
                         f"with arity = {arity} give 'rules' (a list of {arity} rules) or 'mask' and 'offset'")
    if implicit_rule and arity != 2:
        raise InputError(f"{where}: implicit schemes (K98 (2)) are binary; 'arity' must be 2")
    if listed:
        _rule_lists(table, arity, where)
        rules = True
    if implicit_rule and (rules or masked):
        raise InputError(f"{where}: give 'implicit' and 'implicit_offset' alone, without 'even'/'odd'/'mask'")
    if implicit_rule:
        for key in ("implicit", "implicit_offset"):
            if key not in table:
                raise InputError(f"{where}: missing key {key!r}")
        if not implicit:
            raise InputError(f"{where}: {name!r} is an implicit scheme (K98 (2)); only `prover fourier` "
                             "analyses implicit schemes")
        rules = masked = True  # checked below
    if rules and masked and not implicit_rule:
        what = "'rules'" if listed else "'even' and 'odd'"
        raise InputError(f"{where}: give either {what} or 'mask' and 'offset', not both")
    if not rules and not masked:
        what = "'even' and 'odd'" if arity == 2 else f"'rules' (a list of {arity} rules)"
        raise InputError(f"{where}: missing keys: give either {what} or 'mask' and 'offset'")
    for key in () if implicit_rule or listed else ("even", "odd") if rules else ("mask", "offset"):
        if key not in table:
            raise InputError(f"{where}: missing key {key!r}")

    substitutions = _parse_sets(sets, name, params)
    free = [p for p in params if p not in substitutions]
    if plane and len(free) == 2 and not substitutions and not implicit_rule:
        return _plane_spec(table, name, params, arity, listed, rules, where, source)
    if len(free) > 1:
        raise SchemeError(
            f"scheme {name!r} has {len(free)} free parameters ({', '.join(free)}); "
            "fix all but one with --set NAME=EXPR (2-D regions are not supported yet)"
        )
    param = free[0] if free else None

    def coefficients(key: str) -> list[fmpq_poly]:
        """The list ``table[key]`` after substitution, in the free parameter."""
        out = []
        for i, c in enumerate(_entries(table, key, params, where)):
            out.append(_substituted(c, substitutions, f"{where}: {key}[{i}]").to_fmpq_poly(param))
        return out

    if implicit_rule:
        offset = table["implicit_offset"]
        if isinstance(offset, bool) or not isinstance(offset, int):
            raise InputError(f"{where}: 'implicit_offset' must be an integer, not {offset!r}")
        scheme = ImplicitScheme(name, param, tuple(coefficients("implicit")), offset)
    elif listed:
        scheme = Scheme.from_rule_lists(name, param, [coefficients(f"rules[{e}]") for e in range(arity)])
    elif rules:
        even, odd = coefficients("even"), coefficients("odd")
        if len(even) != len(odd):
            raise InputError(f"{where}: 'even' has {len(even)} entries but 'odd' has {len(odd)}; they must have the same length")
        scheme = Scheme.from_rules(name, param, even, odd)
    else:
        offset = table["offset"]
        if isinstance(offset, bool) or not isinstance(offset, int):
            raise InputError(f"{where}: 'offset' must be an integer, not {offset!r}")
        scheme = Scheme.from_mask(name, param, coefficients("mask"), offset, arity)
    return SchemeSpec(
        scheme=scheme,
        declared_params=params,
        substitutions=tuple((k, format_expression(v)) for k, v in substitutions.items()),
        source=source,
    )


# -- two free parameters (prover decide only) -----------------------------


@dataclass(frozen=True)
class PlaneSpec:
    """A scheme with two free parameters: its normalised mask ``alpha_n``, ``n = low..m-1``,
    with coefficients in Q[p1, p2] (:class:`Poly` in ``params``), and where it came from."""

    name: str
    params: tuple[str, str]
    arity: int
    low: int
    mask: tuple[Poly, ...]
    source: str

    def rules(self) -> list[list[Poly]]:
        """The m rules ``r_e[j] = alpha_{e - m j}``, ``j = 0..(m - 1 - low) // m``."""
        m, zero = self.arity, Poly.constant(self.params, 0)

        def at(n: int) -> Poly:
            return self.mask[n - self.low] if 0 <= n - self.low < len(self.mask) else zero
        return [[at(e - m * j) for j in range((m - 1 - self.low) // m + 1)] for e in range(m)]


def _plane_spec(table: dict, name: str, params: tuple[str, ...], arity: int, listed: bool, rules: bool,
                where: str, source: str) -> PlaneSpec:
    """The :class:`PlaneSpec` of a validated table with two free parameters."""
    zero = Poly.constant(params, 0)
    if listed or rules:
        keys = [f"rules[{e}]" for e in range(arity)] if listed else ["even", "odd"]
        lists = [_entries(table, k, params, where) for k in keys]
        if len({len(r) for r in lists}) > 1:
            raise InputError(f"{where}: the rules have different lengths {[len(r) for r in lists]}")
        n = len(lists[0])
        cs = [zero] * (arity * n)
        for e, rule in enumerate(lists):
            for j, c in enumerate(rule):
                cs[e - arity * j + arity * (n - 1)] = c
        low = -arity * (n - 1)
    else:
        offset = table["offset"]
        if isinstance(offset, bool) or not isinstance(offset, int):
            raise InputError(f"{where}: 'offset' must be an integer, not {offset!r}")
        cs, low = _entries(table, "mask", params, where), offset
    while cs and not cs[-1].terms:
        cs.pop()
    while cs and not cs[0].terms:
        cs.pop(0)
        low += 1
    if not cs:
        raise SchemeError(f"{where}: the mask is identically zero")
    low = arity - len(cs)  # normalised: the highest exponent is m - 1
    return PlaneSpec(name, (params[0], params[1]), arity, low, tuple(cs), source)
