"""``prover report`` for a scheme with two free parameters (issue 19 item 6).

For each smoothness l = 0..K (``--max-smoothness``) the two-parameter ``decide`` runs: where the
sum rules of C^l hold identically, the boxes of a window
(:func:`prover.workflows.decide_region.run_decide_region`, a ``prover-region-certificate``, and
its region picture, :mod:`prover.workflows.region_figure`); otherwise the exact variety of the
sum rules and the one-parameter decision on its curve or at its point
(:func:`prover.workflows.decide_curve.run_decide_on_curve`: a ``prover-variety-certificate`` and
a ``prover-certificate``), or nowhere.  Every certificate is then checked from its file by the
independent checker (:func:`prover.workflows.check.check_files`; a region certificate, seconds to
check, is checked once: its file is read back and must equal the certificate the checker accepted in
memory, :func:`prover.check.accepted.accept`); one not accepted stops the
report (CheckFailure, exit 1) before anything is written, and the report
(:func:`prover.render.plane_report.plane_report_markdown`, and its LaTeX
:func:`prover.render.plane_report_latex.plane_report_latex`) is laid out from the checked files only.  Built in a temporary directory and moved into ``--out`` at the end (nothing half-written).
"""

from __future__ import annotations

import os
import shutil
import tempfile
import time
from dataclasses import dataclass, field
from fractions import Fraction

from prover.check import read_certificate
from prover.check.limits import MAX_SMOOTHNESS
from prover.errors import CheckFailure, InputError
from prover.input.spec import PlaneSpec
from prover.render.plane_report import PlaneSection, plane_report_markdown, plane_report_stem
from prover.render.plane_report_latex import plane_report_latex
from prover.workflows.check import ACCEPTED, check_files
from prover.workflows.common import at_most
from prover.workflows.decide import DEFAULT_GAP, DecideOptions
from prover.workflows.decide_curve import holds_identically, run_decide_on_curve
from prover.workflows.decide_region import DEFAULT_AREA_GAP, run_decide_region
from prover.workflows.region_figure import write_region_picture

__all__ = ["PlaneReportOptions", "PlaneReportResult", "run_plane_report"]


@dataclass(frozen=True)
class PlaneReportOptions:
    """One ``prover report`` run on a two-parameter scheme."""

    scheme: str
    max_smoothness: int = 2
    windows: tuple[str, ...] = ()
    area_gap: Fraction = DEFAULT_AREA_GAP
    gap: Fraction = DEFAULT_GAP
    max_length: int | None = None
    steps: int = 4
    time_limit: float | None = None
    out: str = "report"


@dataclass
class PlaneReportResult:
    spec: PlaneSpec
    report: str                        # the .md file (the .tex beside it)
    certificates: list[str]            # every certificate .json in ``out``, in the report's order
    plots: list[str]
    kinds: list[str]                   # per smoothness: "region", "curve", "point" or "nowhere"
    seconds: dict = field(default_factory=dict)


def _share(end: float | None, parts: int) -> float | None:
    return None if end is None else max((end - time.monotonic()) / max(parts, 1), 0.0)


def run_plane_report(options: PlaneReportOptions, spec: PlaneSpec) -> PlaneReportResult:
    """Decide C^0..C^K on the plane, check every certificate, draw, render; move into ``options.out``."""
    if options.max_smoothness < 0:
        raise InputError(f"--max-smoothness must be >= 0, got {options.max_smoothness}")
    at_most("--max-smoothness", options.max_smoothness, MAX_SMOOTHNESS, "MAX_SMOOTHNESS")
    if os.path.exists(options.out) and not os.path.isdir(options.out):
        raise InputError(f"--out {options.out!r} exists and is not a directory")
    end = None if options.time_limit is None else time.monotonic() + options.time_limit
    staging = tempfile.mkdtemp(prefix="prover-plane-report-")
    seconds: dict = {}
    try:
        t0 = time.monotonic()
        runs = []  # (l, kind, [certificate paths], picture or None)
        in_memory = {}  # region certificate path -> the Accepted certificate written there
        for l in range(options.max_smoothness + 1):
            budget = _share(end, options.max_smoothness + 1 - l)
            if holds_identically(spec, l):
                res = run_decide_region(spec, l, list(options.windows) or None, area_gap=options.area_gap,
                                        out=staging, time_limit=budget)
                picture = os.path.join(staging, os.path.basename(res.path)[:-len(".json")] + ".png")
                write_region_picture(res.checked, picture)
                in_memory[res.path] = res.checked
                runs.append((l, "region", [res.path], picture))
            else:
                opts = DecideOptions(options.scheme, l, gap=options.gap, max_length=options.max_length,
                                     steps=options.steps, out=staging, time_limit=budget)
                curve = run_decide_on_curve(opts, spec)
                paths = [curve.path] + ([curve.on_curve.path] if curve.on_curve is not None else [])
                runs.append((l, curve.variety.status, paths, None))
        seconds["decide"] = time.monotonic() - t0

        t0 = time.monotonic()
        paths = [p for _, _, ps, _ in runs for p in ps]
        checked = {p: read_certificate(p) for p in paths}
        again = [p for p in paths if p not in in_memory or checked[p] != in_memory[p].cert]
        bad = [v for v in check_files(again) if v.verdict != ACCEPTED]
        if bad:
            v = bad[0]
            raise CheckFailure(f"{os.path.basename(v.path)} is {v.verdict}: {v.message}; the report is not written")
        seconds["check"] = time.monotonic() - t0

        sections = [PlaneSection(l, kind, [checked[p] for p in ps], [os.path.basename(p) for p in ps],
                                 os.path.basename(pic) if pic else None) for l, kind, ps, pic in runs]
        stem = plane_report_stem(checked[paths[0]])
        with open(os.path.join(staging, stem + ".md"), "w", encoding="utf-8") as fh:
            fh.write(plane_report_markdown(sections))
        with open(os.path.join(staging, stem + ".tex"), "w", encoding="utf-8") as fh:
            fh.write(plane_report_latex(sections))

        os.makedirs(options.out, exist_ok=True)
        for name in sorted(os.listdir(staging)):
            target = os.path.join(options.out, name)
            if os.path.isdir(target):
                shutil.rmtree(target)
            shutil.move(os.path.join(staging, name), target)
    except OSError as e:
        raise InputError(f"cannot write the report into {options.out!r}: {e.strerror or e}") from None
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    out = options.out
    return PlaneReportResult(spec, os.path.join(out, stem + ".md"),
                             [os.path.join(out, os.path.basename(p)) for p in paths],
                             [os.path.join(out, os.path.basename(pic)) for _, _, _, pic in runs if pic],
                             [kind for _, kind, _, _ in runs], seconds)
