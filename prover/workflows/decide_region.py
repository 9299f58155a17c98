"""``prover decide`` where the sum rules of C^l hold on the whole plane: boxes of a window.

The window (``--window``, or the default of :func:`default_window`) is covered by the quadtree
of :mod:`prover.methods.plane.quadtree` until the undecided area is at most ``--area-gap`` of it
(or the time limit); the ``prover-region-certificate`` is checked by :mod:`prover.check.region`
before anything is written (.json, .md).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from fractions import Fraction
from itertools import combinations

from flint import fmpq

from prover.certificates.common import dumps
from prover.certificates.files import file_stem, write_certificate_files
from prover.certificates.region import build_region_certificate
from prover.check.accepted import Accepted, accept
from prover.errors import InputError
from prover.input.spec import PlaneSpec
from prover.methods.plane.family import PlaneFamily, plane_family
from prover.methods.plane.quadtree import RegionSearch
from prover.render.region import region_markdown

__all__ = ["DEFAULT_AREA_GAP", "RegionResult", "default_window", "parse_windows", "run_decide_region"]

DEFAULT_AREA_GAP = Fraction(1, 100)


@dataclass
class RegionResult:
    spec: PlaneSpec
    cert: dict
    path: str
    seconds: float
    stopped: str | None
    checked: Accepted | None = None   # the certificate as the checker accepted it (checked once)


def parse_windows(texts, params) -> tuple[fmpq, fmpq, fmpq, fmpq] | None:
    """``--window a=LO,HI`` (twice) or ``--window a=LO,HI,b=LO,HI`` as ``(x0, x1, y0, y1)``."""
    if not texts:
        return None
    got: dict[str, tuple[Fraction, Fraction]] = {}
    for text in texts:
        parts = text.split(",")
        if len(parts) not in (2, 4):
            raise InputError(f"--window {text!r}: expected NAME=LO,HI (or NAME=LO,HI,NAME=LO,HI)")
        for k in range(0, len(parts), 2):
            name, eq, lo = parts[k].partition("=")
            name = name.strip()
            if not eq or name not in params:
                raise InputError(f"--window {text!r}: {name!r} is not a parameter ({', '.join(params)})")
            if name in got:
                raise InputError(f"--window {text!r}: {name} is given twice")
            try:
                a, b = Fraction(lo.strip()), Fraction(parts[k + 1].strip())
            except (ValueError, ZeroDivisionError):
                raise InputError(f"--window {text!r}: LO and HI must be rationals such as -1/2 or 0.25") from None
            if not a < b:
                raise InputError(f"--window {text!r}: LO must be below HI")
            got[name] = (a, b)
    missing = [p for p in params if p not in got]
    if missing:
        raise InputError(f"--window: give both parameters ({', '.join(params)}); missing {', '.join(missing)}")
    (x0, x1), (y0, y1) = got[params[0]], got[params[1]]
    return tuple(fmpq(v.numerator, v.denominator) for v in (x0, x1, y0, y1))


def default_window(fam: PlaneFamily):
    """The bounding box of ``{p : |T_e(p)_ii| < 1 for all e, i}`` when every matrix is triangular with
    affine diagonal entries (then these are the eigenvalues, and ρ(T_e) ≥ 1 refutes outside the
    strips) and the strips bound a set; else None.  (A default, not a claim.)"""
    mats = fam.matrices()
    n = fam.size
    lines = []
    for t in mats:
        upper = all(t[i][j].is_zero() for i in range(n) for j in range(i))
        lower = all(t[i][j].is_zero() for i in range(n) for j in range(i + 1, n))
        if not (upper or lower):
            return None
        for i in range(n):
            d = t[i][i].to_dict()
            if any(sum(m) > 1 for m in d):
                return None
            gx, gy, c = d.get((1, 0), fmpq(0)), d.get((0, 1), fmpq(0)), d.get((0, 0), fmpq(0))
            if gx or gy:
                lines.append((gx, gy, c))
    if not lines or all(a * lines[0][1] - b * lines[0][0] == 0 for a, b, _ in lines):
        return None  # the gradients do not span the plane: the strips are unbounded
    cons = [(gx, gy, c, s) for gx, gy, c in lines for s in (1, -1)]  # gx x + gy y + c = s
    pts = []
    for (a1, b1, c1, s1), (a2, b2, c2, s2) in combinations(cons, 2):
        det = a1 * b2 - a2 * b1
        if det == 0:
            continue
        x = ((s1 - c1) * b2 - (s2 - c2) * b1) / det
        y = (a1 * (s2 - c2) - a2 * (s1 - c1)) / det
        if all(-1 <= gx * x + gy * y + c <= 1 for gx, gy, c in lines):
            pts.append((x, y))
    if not pts:
        return None
    xs, ys = [p[0] for p in pts], [p[1] for p in pts]
    if min(xs) == max(xs) or min(ys) == max(ys):
        return None
    return (min(xs), max(xs), min(ys), max(ys))


def run_decide_region(spec: PlaneSpec, smoothness: int, windows, *, area_gap: Fraction = DEFAULT_AREA_GAP,
                      out: str = "certificates", time_limit: float | None = None, max_steps: int = 8,
                      max_length: int = 6, max_boxes: int | None = None, executor=None) -> RegionResult:
    """Cover the window, build and check the certificate, write .json and .md.  ``executor`` (a
    :class:`concurrent.futures.Executor`, e.g. a process pool or a dask client's ``get_executor()``) classifies
    the boxes of a block in parallel: the certificate is the same for every executor; ``max_boxes`` is a
    deterministic budget (``time_limit`` is not)."""
    if not 0 < area_gap < 1:
        raise InputError(f"--area-gap must lie strictly between 0 and 1, got {area_gap}")
    fam = plane_family(spec, smoothness)
    window = parse_windows(windows, spec.params)
    if window is None:
        window = default_window(fam)
        if window is None:
            raise InputError(f"scheme {spec.name!r}: give the window of both parameters, e.g. --window "
                             f"{spec.params[0]}=LO,HI --window {spec.params[1]}=LO,HI (no bounded default)")
    t0 = time.monotonic()
    if max_boxes is not None and max_boxes < 1:
        raise InputError(f"--max-boxes must be at least 1, got {max_boxes}")
    search = RegionSearch(fam, window, area_gap, max_steps=max_steps, max_length=max_length, time_limit=time_limit,
                          max_boxes=max_boxes)
    search.run(executor)
    cert = build_region_certificate(spec, smoothness, window, search, area_gap, search.stopped)
    checked = accept(cert)
    md = region_markdown(checked)
    name = spec.source.removeprefix("catalog:") if spec.source.startswith("catalog:") else spec.name
    path = write_certificate_files(out, file_stem(name, f"C{smoothness}", "region"), {".json": dumps(cert), ".md": md})
    return RegionResult(spec, cert, path, time.monotonic() - t0, search.stopped, checked)
