"""The trusted, independent certificate checker.

Trust base — what a verdict of this package relies on, and nothing else:

* CPython: ``json`` (reading, with duplicate keys rejected), ``ast`` (parsing
  coefficient strings, walked with a whitelist, never evaluated), ``int`` and
  ``fractions.Fraction``, ``decimal`` (rounding of printed decimals), ``hashlib``
  (sha256 of file schemes), ``math`` (``comb``, ``gcd``; ``sqrt`` and ``nextafter`` only
  for floats that are then checked or rounded outward in the Fourier recursions),
  ``re``, ``unicodedata`` (NFKC names, as ``ast`` reads them), ``os.path`` (the certificate a
  variety certificate links, beside it);
* python-flint exact arithmetic: ``fmpq``, ``fmpq_poly``, ``fmpz_poly`` (+, -, *, divmod,
  gcd, derivative, evaluation, composition, content), ``fmpz_poly.factor``
  (irreducibility of minimal polynomials), ``fmpq_poly.factor`` (rational roots of a
  gcd), ``fmpz.factor`` (squarefree part of a quadratic's discriminant), ``fmpq_mat``
  ``charpoly`` and ``det`` (control matrices, resultants);
* python-flint ``arb`` ball arithmetic, in the Fourier checkers (``pi``,
  ``sin_cos_pi_fmpq``, ``cos_pi_fmpq``, +, *, /, ``sqrt``, powers, exact endpoints by
  ``man_exp``) and for the printed decimals of the Hölder bounds (``log``): a comparison
  a ball cannot decide rejects;
* ``fmpq_mat`` ``inv``, ``rank``, products (invariant polytopes);
* real number fields ``Q(θ)`` (:mod:`prover.check.numberfield`, exact JSR values and irrational Hölder
  exponents): elements are ``fmpq_poly`` reduced by ``divmod`` modulo the minimal polynomial of ``θ``
  (irreducible by ``fmpz_poly.factor``, its isolating interval counted exactly), inverses by
  ``fmpq_poly.xgcd``, zero tests exact, signs by ``arb`` Horner evaluation on a ball holding ``θ``'s
  interval, bisected with exact rational signs until the ball excludes 0 (capped: undecided rejects);
  linear systems by exact Gaussian elimination over the field.
* curve polytopes (``curve_polytope``): ``fmpq_mpoly`` in Q[w, mu] (+, -, *, powers, ``divmod`` by the
  one curve polynomial F: the characteristic polynomials by Bareiss with exact divisions, F dividing
  them, the identities of the cycle and the exact vertex polynomials), ``arb`` / ``arb_poly`` / ``arb_mat``
  balls (+, *, /, Horner evaluation, ``inv`` (its midpoint only preconditions), ``solve``) for the boxes
  in (w, mu), sheared along the branch: the branch enclosure and every strict containment (mean-value
  forms); a comparison a ball cannot decide rejects.
  The same items prove the exact regularity function (``regularity`` version 4: F dividing the characteristic
  polynomial of a product of the top difference scheme's matrices at the scaled eigenvalue, by the same Bareiss
  and ``divmod``) and the exact JSR of a one-parameter family (``jsr_range``); a breakpoint where two curves meet
  uses ``fmpq_mpoly.resultant`` in mu and an exact real-root count of the result.

Nothing from the rest of ``prover`` is used except ``prover.errors``; every decision
is exact (rationals, root counts by Descartes' rule with bisection, real algebraic numbers) or, in the Fourier
checkers and the Hölder decimals, rigorous (balls, outward rounding).  Resource limits
(:mod:`prover.check.limits`) are checked before the work they bound.

Module map:

* ``__init__``        reading a file (size, duplicate keys, nesting) and dispatch
* ``kinds``           the tables: format -> walker, evidence kind -> verifier (extension contract)
* ``limits``          the resource limits (data only; the prover reads it too)
* ``exact``           failing a step, reading fields, the one rational / decimal parser, polynomials
* ``grammar``         the coefficient grammar (``ast`` whitelist) and exact multivariate polynomials
* ``algebraic``       real-root counts (Descartes + bisection), real algebraic numbers, comparisons, Schur-Cohn
* ``algebraic_json``  the ``{decimal, minpoly, isolating, latex}`` objects and their closed forms
* ``regions``         intervals, regions, pieces and the cells of an item
* ``derive``          symbols, Δ^t D^l S, L-step rows, control matrices, critical polynomials
* ``catalog``         the checker's own catalog of named schemes
* ``scheme``          the ``scheme`` section: source, name, substitutions, digest, coefficients
* ``conditions``      the table of necessary conditions (statement, theorem)
* ``evidence``        the records the walk hands to the verifiers and gets back
* ``walk``            the walk over a ``prover-certificate``
* ``matrices``        its restated ``matrices`` and ``conditions`` sections
* ``necessary``       conditions ``consistency`` and ``sum-rules`` (from the symbol)
* ``spectral``        condition ``spectral``: evidence ``spectral`` and ``spectral-point``
* ``contractivity``   proof method ``contractivity``: rows, cells, binding (``cover``: covered rows)
* ``isolated``        proof method ``isolated``: rational values
* ``two_sided``       ``claim.refuted`` / ``claim.undecided`` and the tiling
* ``fourier_cells``   the Fourier checkers' covering, outward floats and recursions
* ``fourier``         ``prover-fourier-certificate`` (K98 Theorem 7 and (18))
* ``fourier_range``   ``prover-fourier-range-certificate`` (Theorem 7 on a parameter interval)
* ``jsr_matrices``    the Daubechies-Lagarias matrices T_0, T_1 of ΔD^l S and their products
* ``products``        condition ``spectral-product``: rho(P) >= 1 for products of T_0, T_1
* ``polytope``        proof method ``polytope``: invariant polytope norms, JSR < 1
* ``regularity``      ``prover-regularity-certificate`` (certified Hölder brackets, exact values)
* ``numberfield``     real number fields Q(θ): arithmetic, exact signs, elimination
* ``jsr_family``      ``prover-jsr-certificate`` (exact JSR over Q(mu) or a bracket; ``closure`` is shared)
* ``curve_polytope``  proof method ``curve-polytope``: a polytope on the curve of the eigenvalue, JSR = mu(w) < 1
* ``regularity``      ``prover-regularity-certificate`` (certified Hölder brackets)
* ``properties``      ``prover-properties-certificate`` (support, generation, reproduction, stencils)
* ``variety``         ``prover-variety-certificate`` (C^l of a two-parameter scheme only on a curve f = 0)
* ``accepted``        ``accept(cert)``: a checked copy handed on to renderers, so it is not checked again

    check_certificate(cert) -> list of lines verified, or raises CheckFailure
    check_file(path)        -> the same for a JSON file (InputError if unreadable)
"""

import json

from prover.check import kinds, limits, variety
from prover.check.exact import fail, field, short, within
from prover.errors import CheckFailure, InputError

__all__ = ["check_certificate", "check_file", "CheckFailure"]


class _Duplicate(dict):
    """A JSON object that had a key twice (reported with its path after parsing)."""
    key = None


def _object(pairs):
    obj = _Duplicate(pairs)
    if len(obj) != len(pairs):
        seen = set()
        obj.key = next(k for k, _ in pairs if k in seen or seen.add(k))
        return obj
    return dict(obj)


def _no_constant(name):
    raise ValueError(f"{name} is not a JSON number")


def _check_tree(cert):
    """Nesting at most MAX_JSON_DEPTH and no duplicate key, by an iterative walk."""
    stack = [(cert, "top level", 1)]
    while stack:
        obj, where, depth = stack.pop()
        within(where if len(where) < 80 else where[:60] + "...", "the JSON nesting depth", depth, "MAX_JSON_DEPTH")
        if isinstance(obj, _Duplicate):
            fail(where, f"duplicate key {short(obj.key)}")
        if isinstance(obj, dict):
            stack += [(v, k if where == "top level" else f"{where}.{k}", depth + 1) for k, v in obj.items()
                      if isinstance(v, (dict, list))]
        else:
            stack += [(v, f"{where}[{i}]", depth + 1) for i, v in enumerate(obj) if isinstance(v, (dict, list))]


def check_certificate(cert: dict) -> list[str]:
    """Verify every claim of the certificate; raise CheckFailure at the first failed step.

    Any other exception (a malformed certificate the shape checks missed) rejects too.
    """
    try:
        if not isinstance(cert, dict):
            fail("top level", "a certificate is a JSON object")
        _check_tree(cert)
        name = field(cert, "format", "top level", str)
        if name not in kinds.FORMATS:
            fail("format", f"unknown certificate format {short(name)} (known: {', '.join(kinds.FORMATS)})")
        fmt = kinds.FORMATS[name]
        version = field(cert, "version", "top level", int)
        if version in fmt.retired:
            fail("version", f"version {version} of {name} is no longer accepted: {fmt.retired[version]}")
        if version != fmt.version and version not in fmt.older:
            fail("version", f"unsupported version {version} of {name} (this checker reads version {fmt.version})")
        return fmt.walker(cert, version, fmt.kinds)
    except CheckFailure:
        raise
    except RecursionError:
        raise CheckFailure(f"top level: nested deeper than the checker can walk (limit MAX_JSON_DEPTH = "
                           f"{limits.MAX_JSON_DEPTH})") from None
    except Exception as exc:  # rejection is the safe answer
        raise CheckFailure(f"certificate could not be checked: {type(exc).__name__}: {short(str(exc), 200)}") from exc


def read_certificate(path):
    """The JSON object of a certificate file: at most MAX_CERTIFICATE_BYTES read, duplicate
    keys and nesting beyond MAX_JSON_DEPTH rejected (CheckFailure); InputError if it is
    unreadable or not JSON."""
    cap = limits.MAX_CERTIFICATE_BYTES
    try:
        with open(path, "rb") as fh:
            data = fh.read(cap + 1)
    except OSError as exc:
        raise InputError(f"cannot read certificate {path}: {exc.strerror or exc}") from None
    if len(data) > cap:
        raise CheckFailure(f"file: larger than the limit MAX_CERTIFICATE_BYTES = {cap} bytes "
                           "(prover/check/limits.py); not read further")
    try:
        cert = json.loads(data.decode("utf-8"), object_pairs_hook=_object, parse_constant=_no_constant)
    except RecursionError:
        raise CheckFailure(f"top level: JSON nested deeper than the limit MAX_JSON_DEPTH = "
                           f"{limits.MAX_JSON_DEPTH}") from None
    except (UnicodeDecodeError, ValueError) as exc:
        raise InputError(f"cannot read certificate {path}: {short(str(exc), 200)}") from None
    if not isinstance(cert, dict):
        raise InputError(f"{path} is not a certificate: the JSON is not an object")
    return cert


def check_file(path) -> list[str]:
    """Read a certificate JSON file and verify it."""
    cert = read_certificate(path)
    name = cert.get("format")
    if not (isinstance(name, str) and name in kinds.FORMATS) and not isinstance(cert, _Duplicate):
        shown = short(name) if name is None or isinstance(name, (str, int, float, bool)) else \
            f"a JSON {'object' if isinstance(name, dict) else 'array'}, not a string"
        raise InputError(f"{path} is not a certificate of a known format ({', '.join(kinds.FORMATS)}); "
                         f"format is {shown}")
    lines = check_certificate(cert)
    if name == variety.FORMAT:  # the certificate it links, beside it
        lines = lines + variety.check_linked(cert, path, check_certificate, read_certificate)
    return lines
