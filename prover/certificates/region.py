"""The ``prover-region-certificate``: C^l of a two-parameter scheme on boxes of a window.

Holds the scheme (both parameters free), l, the window, the refuted sets (a product word, the
test and its exact polynomial ``f``, refuted where ``f ≤ 0``), the leaves of the quadtree (paths
over ``"0123"``) as proved (with L), refuted (with the index of the set) or undecided, and the
exact areas; :mod:`prover.check.region` re-derives all of it (docs/certificate-format.md).
:func:`region_plain` is the plain data a picture needs (boxes as rational corners).
"""

from __future__ import annotations

from fractions import Fraction

from prover.certificates.common import generator_info
from prover.certificates.variety import plane_scheme_json
from prover.input.spec import PlaneSpec
from prover.methods.plane.quadtree import box_of

__all__ = ["FORMAT", "VERSION", "build_region_certificate", "polynomial_terms", "region_plain", "box_corners"]

FORMAT, VERSION = "prover-region-certificate", 1


def _q(x) -> str:
    return str(Fraction(int(x.p), int(x.q)) if hasattr(x, "p") else Fraction(x))


def polynomial_terms(f) -> list[list]:
    """An ``fmpq_mpoly`` in two variables as ``[[i, j, "c"], ...]``, by falling (i, j)."""
    return [[int(m[0]), int(m[1]), str(c)] for m, c in sorted(f.to_dict().items(), key=lambda t: (-t[0][0], -t[0][1]))]


def build_region_certificate(spec: PlaneSpec, l: int, window, search, area_gap: Fraction,
                             stopped: str | None) -> dict:
    """The certificate dict from a finished :class:`prover.methods.plane.quadtree.RegionSearch`."""
    (x0, x1, y0, y1) = window
    w_area = Fraction(_q(x1)) - Fraction(_q(x0))
    w_area *= Fraction(_q(y1)) - Fraction(_q(y0))
    areas = {"proved": Fraction(0), "refuted": Fraction(0), "undecided": Fraction(0)}
    proved, refuted, undecided = [], [], []
    for leaf in search.leaves:
        areas[leaf.status] += Fraction(1, 4 ** len(leaf.path))
        if leaf.status == "proved" and leaf.polytope is not None:
            proved.append([leaf.path, {"vertices": [[str(x) for x in v] for v in leaf.polytope.vertices],
                                       "bases": [list(b) for b in leaf.polytope.bases]}])
        elif leaf.status == "proved":
            proved.append([leaf.path, leaf.steps])
        elif leaf.status == "refuted":
            refuted.append([leaf.path, leaf.condition])
        else:
            undecided.append(leaf.path)
    p, q = spec.params
    return {
        "format": FORMAT,
        "version": VERSION,
        "scheme": plane_scheme_json(spec),
        "claim": {
            "smoothness": l,
            "window": [[p, _q(x0), _q(x1)], [q, _q(y0), _q(y1)]],
            "area_gap": str(area_gap),
            "areas": {"window": str(w_area),
                      **{k: str(v * w_area) for k, v in areas.items()},
                      **{k + "_fraction": str(v) for k, v in areas.items()}},
        },
        "refuted_sets": [{"word": c.word, "test": c.test, "polynomial": polynomial_terms(c.f)}
                         for c in search.conditions],
        "boxes": {"proved": proved, "refuted": refuted, "undecided": undecided},
        "generator": {**generator_info(), **({"stopped": stopped} if stopped else {})},
    }


def box_corners(window, path: str) -> tuple[Fraction, Fraction, Fraction, Fraction]:
    """``(x0, x1, y0, y1)`` of the box ``path`` in ``window = (x0, x1, y0, y1)`` (Fractions): the
    quadtree's own rule (:func:`prover.methods.plane.quadtree.box_of`)."""
    return box_of(window, path)


def region_plain(cert: dict) -> dict:
    """Plain data for a picture, from a (checked) region certificate: the parameter names, the
    window ``[x0, x1, y0, y1]`` and the proved, refuted and undecided boxes as ``[x0, x1, y0, y1]``
    (Fractions), the refuted sets as ``{"word", "test", "terms": [[i, j, Fraction]]}`` (refuted
    where the polynomial is ≤ 0), and ``curves`` (none yet)."""
    (p, a0, a1), (q, b0, b1) = cert["claim"]["window"]
    window = (Fraction(a0), Fraction(a1), Fraction(b0), Fraction(b1))
    boxes = cert["boxes"]
    return {
        "params": [p, q],
        "window": list(window),
        "proved": [list(box_corners(window, path)) for path, _ in boxes["proved"]],
        "refuted": [list(box_corners(window, path)) for path, _ in boxes["refuted"]],
        "undecided": [list(box_corners(window, path)) for path in boxes["undecided"]],
        "refuted_sets": [{"word": s["word"], "test": s["test"],
                          "terms": [[i, j, Fraction(c)] for i, j, c in s["polynomial"]]}
                         for s in cert["refuted_sets"]],
        "curves": [],
    }
