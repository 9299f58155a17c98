"""``prover query CERT.json --at a=…,b=…``: what a checked region certificate says about a point.

The certificate is verified by the checker first (:func:`prover.check.check_certificate`); the point is
then classified from the checked data by :func:`prover.check.region.classify_point` (exact
rationals): proved (in a proved box), refuted (a refuted set f ≤ 0 holds there, naming the
product and the test) or undecided.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from prover.check import check_certificate, read_certificate
from prover.check.region import FORMAT, classify_point
from prover.errors import InputError

__all__ = ["QueryResult", "parse_point", "run_query"]


@dataclass
class QueryResult:
    path: str
    params: tuple[str, str]
    point: tuple[Fraction, Fraction]
    verdict: str
    detail: dict


def parse_point(text: str, params) -> tuple[Fraction, Fraction]:
    """``a=1/2,b=1/4`` (both parameters, rationals or decimals) as ``(x, y)``."""
    got = {}
    for part in text.split(","):
        name, eq, value = part.partition("=")
        name = name.strip()
        if not eq:
            raise InputError(f"--at {text!r}: expected {params[0]}=VALUE,{params[1]}=VALUE")
        if name not in params:
            raise InputError(f"--at {text!r}: {name!r} is not a parameter of the certificate ({', '.join(params)})")
        if name in got:
            raise InputError(f"--at {text!r}: {name} is given twice")
        try:
            got[name] = Fraction(value.strip())
        except (ValueError, ZeroDivisionError):
            raise InputError(f"--at {text!r}: {value.strip()!r} is not a rational such as 1/3 or 0.25") from None
    missing = [p for p in params if p not in got]
    if missing:
        raise InputError(f"--at {text!r}: missing {', '.join(missing)}")
    return got[params[0]], got[params[1]]


def run_query(path: str, at: str) -> QueryResult:
    cert = read_certificate(path)
    if not isinstance(cert, dict) or cert.get("format") != FORMAT:
        raise InputError(f"{path}: not a {FORMAT} (prover query reads region certificates)")
    check_certificate(cert)
    params = tuple(w[0] for w in cert["claim"]["window"])
    point = parse_point(at, params)
    verdict, detail = classify_point(cert, point)
    return QueryResult(path, params, point, verdict, detail)
