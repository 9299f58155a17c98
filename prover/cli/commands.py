"""One function per ``prover`` command: parsed arguments -> typed options -> workflow ->
the text to print and the exit code (a :class:`~prover.workflows.reproduce.CommandRun`).

Nothing here prints: :func:`run_argv` returns what :mod:`prover.cli.main`
prints, which is also how ``prover reproduce`` runs its registry's command
lines (the runner it is given).  Progress bars (stderr, terminals only, off
with ``--quiet``) and process pools (``--jobs``) are set up here.
"""

from __future__ import annotations

import contextlib
from typing import TYPE_CHECKING

from prover.cli.parser import build_parser, join_negative_values
from prover.cli.progress import Progress
from prover.errors import Undecided

# The workflows and renderers (numpy, scipy, sympy, jinja2, matplotlib behind them) are imported
# inside the command functions, so ``prover --help``, ``--version`` and a usage error load none
# of them (tests/test_imports.py).
if TYPE_CHECKING:
    from prover.workflows.fourier import FourierOptions
    from prover.workflows.reproduce import CommandRun

__all__ = ["COMMANDS", "run_argv", "run_args"]


def _progress(args, total: int | None, label: str, interactive: bool) -> Progress:
    """A progress bar on stderr: only interactively, on a terminal, without ``--quiet``."""
    quiet = getattr(args, "quiet", False) or not interactive
    return Progress(total, label, enabled=False if quiet else None)


@contextlib.contextmanager
def _executor(jobs: int):
    """A process pool for ``--jobs N > 1``, else None (work stays in this process)."""
    if jobs <= 1:
        yield None
        return
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(max_workers=jobs) as pool:
        yield pool


def _sets(args) -> tuple[str, ...]:
    return tuple(getattr(args, "set", None) or ())


# -- DGL commands ------------------------------------------------------------------

def cmd_show(args, interactive: bool) -> CommandRun:
    from prover.render.show import show_text
    from prover.workflows import show
    from prover.workflows.reproduce import CommandRun

    opts = show.ShowOptions(args.scheme, _sets(args), args.smoothness, args.matrices)
    spec = show.run_show(opts)
    return CommandRun("show", 0, show_text(spec, opts.smoothness, matrices=opts.matrices), spec)


def cmd_integrate(args, interactive: bool) -> CommandRun:
    from prover.render.text import integrate_json, integrate_text, integrate_toml, json_text
    from prover.workflows import integrate
    from prover.workflows.reproduce import CommandRun

    res = integrate.run_integrate(integrate.IntegrateOptions(args.scheme, _sets(args)))
    if args.json:
        text = json_text(integrate_json(res.integrated), indent=None, sort_keys=False)
    elif args.toml:
        text = integrate_toml(res.integrated, res.spec.source)
    else:
        text = integrate_text(res.original, res.integrated)
    return CommandRun("integrate", 0, text, res)


def cmd_limit(args, interactive: bool) -> CommandRun:
    from prover.render.stencils_text import limit_json, limit_text
    from prover.render.text import json_text
    from prover.workflows import limit
    from prover.workflows.reproduce import CommandRun

    stencil = limit.run_limit(limit.LimitOptions(args.scheme, _sets(args), args.derivative))
    text = json_text(limit_json(stencil), sort_keys=False) if args.json else limit_text(stencil)
    return CommandRun("limit", 0, text, stencil)


def cmd_certify(args, interactive: bool) -> CommandRun:
    from prover.render.text import certify_json, certify_text, json_text
    from prover.workflows import certify
    from prover.workflows.reproduce import CommandRun

    max_steps = args.max_steps is not None
    opts = certify.CertifyOptions(args.scheme, args.smoothness, args.max_steps if max_steps else args.steps,
                                  max_steps=max_steps, diff=args.diff, sets=_sets(args),
                                  param_range=args.param_range, out=args.out, time_limit=args.time_limit)
    spec = certify.load(opts)
    with _executor(args.jobs) as executor, \
            _progress(args, certify.residues(opts, spec), "residues", interactive) as bar:
        res = certify.run_certify(opts, spec=spec, executor=executor, tick=bar.step)
    if args.json:
        return CommandRun("certify", 0, json_text(certify_json(res.spec, res.cert, res.path, res.stopped)), res)
    return CommandRun("certify", 0, certify_text(res.spec, res.analysis, res.path, res.stopped), res)


def cmd_decide(args, interactive: bool) -> CommandRun:
    from prover.render.text import decide_json, decide_text, json_text
    from prover.workflows import decide
    from prover.workflows.reproduce import CommandRun

    opts = decide.DecideOptions(args.scheme, args.smoothness, sets=_sets(args), param_range=args.param_range,
                                gap=args.gap, max_length=args.max_length, steps=args.steps, out=args.out,
                                time_limit=args.time_limit)
    from prover.workflows import decide_curve
    plane = decide_curve.plane_spec(opts)
    if plane is not None and decide_curve.holds_identically(plane, opts.smoothness):  # boxes of a window
        from prover.render.region import region_json, region_text
        from prover.workflows import decide_region
        if args.plot:
            from prover.workflows.region_figure import check_picture_path
            check_picture_path(args.plot)
        with _executor(args.jobs) as executor:
            res = decide_region.run_decide_region(plane, opts.smoothness, args.window,
                                                  area_gap=args.area_gap or decide_region.DEFAULT_AREA_GAP,
                                                  out=args.out, time_limit=args.time_limit,
                                                  max_boxes=args.max_boxes, executor=executor)
        plot = None
        if args.plot:
            from prover.workflows.region_figure import write_region_picture
            plot = write_region_picture(res.checked, args.plot)
        if args.json:
            return CommandRun("decide", 0, json_text({**region_json(res), **({"plot": plot} if plot else {})}), res)
        text = region_text(res).rstrip("\n") + (f"\n  picture: {plot}" if plot else "")
        return CommandRun("decide", 0, text + "\n", res)
    if args.window or args.area_gap is not None or args.plot or args.max_boxes is not None:
        from prover.errors import InputError
        raise InputError("--window, --area-gap, --max-boxes and --plot are for two free parameters where the sum rules hold on "
                         "the whole plane (e.g. prover decide corner-cutting --smoothness 0)")
    if plane is not None:  # two free parameters: the curve of the sum rules, then decide on it
        from prover.render.variety import curve_json, curve_text
        with _executor(args.jobs) as executor, _progress(args, None, "polytopes", interactive) as bar:
            curve = decide_curve.run_decide_on_curve(opts, plane, executor=executor, log=lambda line: bar.step(1))
        if args.json:
            return CommandRun("decide", 0, json_text(curve_json(curve)), curve)
        return CommandRun("decide", 0, curve_text(curve), curve)
    with _executor(args.jobs) as executor, _progress(args, None, "polytopes", interactive) as bar:
        res = decide.run_decide(opts, executor=executor, log=lambda line: bar.step(1))
    if args.json:
        return CommandRun("decide", 0, json_text(decide_json(res)), res)
    return CommandRun("decide", 0, decide_text(res), res)


def cmd_regularity(args, interactive: bool) -> CommandRun:
    from prover.render.text import json_text, regularity_json, regularity_text
    from prover.workflows import regularity
    from prover.workflows.reproduce import CommandRun

    opts = regularity.RegularityOptions(args.scheme, _sets(args), args.smoothness, args.tolerance, args.param_range,
                                        args.points, args.out, args.plot, args.time_limit, args.exact)
    with _progress(args, args.points if args.param_range is not None and not args.exact else None,
                   "pieces" if args.param_range is not None else "searching", interactive) as bar:
        res = regularity.run_regularity(opts, tick=bar.step)
    if args.json:
        return CommandRun("regularity", 0, json_text(regularity_json(res)), res)
    return CommandRun("regularity", 0, regularity_text(res), res)


def cmd_report(args, interactive: bool) -> CommandRun:
    from prover.render.text import report_text
    from prover.workflows import report
    from prover.workflows.reproduce import CommandRun

    from prover.input.spec import PlaneSpec, load_scheme
    plane = None if _sets(args) else load_scheme(args.scheme, plane=True)
    if isinstance(plane, PlaneSpec):  # two free parameters: regions, curves, points (issue 19)
        from prover.render.plane_report import plane_report_text
        from prover.workflows import decide_region, plane_report
        if args.param_range is not None:
            from prover.errors import InputError
            raise InputError(f"{plane.name} has two free parameters ({', '.join(plane.params)}): give --window "
                             "NAME=LO,HI for each, not --param-range (or fix one with --set NAME=EXPR)")
        popts = plane_report.PlaneReportOptions(args.scheme, args.max_smoothness, tuple(args.window or ()),
                                                args.area_gap or decide_region.DEFAULT_AREA_GAP, args.gap,
                                                args.max_length, args.steps, args.time_limit, args.out)
        res = plane_report.run_plane_report(popts, plane)
        return CommandRun("report", 0, plane_report_text(res), res)
    if args.window or args.area_gap is not None:
        from prover.errors import InputError
        raise InputError("--window and --area-gap are for a scheme with two free parameters")
    opts = report.ReportOptions(args.scheme, _sets(args), args.param_range, args.max_smoothness, args.gap,
                                args.max_length, args.steps, args.time_limit, args.out)
    with _progress(args, None, "steps", interactive) as bar:  # polytopes tried, stages done, band pieces
        res = report.run_report(opts, log=lambda line: bar.step(1), tick=bar.step)
    return CommandRun("report", 0, report_text(res), res)


def cmd_sweep(args, interactive: bool) -> CommandRun:
    from prover.render.text import json_text, numeric_json, numeric_markdown, rows_json, rows_markdown
    from prover.workflows import sweep
    from prover.workflows.reproduce import CommandRun

    opts = sweep.SweepOptions(args.scheme, args.smoothness, sweep.parse_range(args.steps, "--steps"),
                              None if args.diff is None else sweep.parse_range(args.diff, "--diff"),
                              _sets(args), args.param_range, args.out, args.plot, args.numeric, args.points,
                              args.length, args.time_limit)
    spec = sweep.load(opts)
    plot_line = f"\nplot: {args.plot}\n" if args.plot else ""
    if args.numeric:
        with _progress(args, sweep.numeric_points(opts, spec), "grid points", interactive) as bar:
            res = sweep.run_numeric_sweep(opts, spec=spec, tick=bar.step)
        if args.json:
            out = numeric_json(spec, opts.smoothness, opts.steps, res.norms, res.bracket, res.grid)
            out["plot"] = res.plot
            return CommandRun("sweep", 0, json_text(out, indent=None, sort_keys=False), res)
        text = numeric_markdown(spec, opts.smoothness, opts.steps, res.norms, res.bracket, res.grid)
        return CommandRun("sweep", 0, text + plot_line, res)
    diffs, _extra = sweep.plan(opts, spec)
    total = (opts.steps[1] - opts.steps[0] + 1) * len(diffs)
    with _progress(args, total, "rows", interactive) as bar, _executor(args.jobs) as executor:
        res = sweep.run_sweep(opts, spec=spec, executor=executor, tick=bar.step)
    if args.json:
        return CommandRun("sweep", 0, json_text(rows_json(res.rows)), res)
    return CommandRun("sweep", 0, rows_markdown(spec, opts.smoothness, res.rows, res.not_run, res.stopped)
                      + plot_line, res)


def cmd_bracket(args, interactive: bool) -> CommandRun:
    from prover.render.text import json_text, numeric_json, numeric_markdown
    from prover.workflows import bracket
    from prover.workflows.reproduce import CommandRun

    opts = bracket.BracketOptions(args.scheme, args.smoothness, _sets(args), args.param_range, args.points,
                                  args.steps, args.length, args.plot)
    spec = bracket.load(opts)
    with _progress(args, bracket.grid_size(opts, spec), "grid points", interactive) as bar:
        res = bracket.run_bracket(opts, spec=spec, tick=bar.step)
    norms = {1: res.bracket.norms}
    if args.json:
        out = numeric_json(spec, res.smoothness, (1, res.bracket.max_steps), norms, res.bracket, res.grid, res.notes)
        out["plot"] = res.plot
        return CommandRun("bracket", 0, json_text(out, indent=None, sort_keys=False), res)
    text = numeric_markdown(spec, res.smoothness, (1, res.bracket.max_steps), norms, res.bracket, res.grid, notes=res.notes)
    return CommandRun("bracket", 0, text + (f"\nplot: {res.plot}\n" if res.plot else ""), res)


def cmd_refine(args, interactive: bool) -> CommandRun:
    from prover.render.text import json_text, refine_json, refine_text
    from prover.workflows import refine
    from prover.workflows.reproduce import CommandRun

    opts = refine.RefineOptions(args.scheme, args.levels, _sets(args), args.polygon, args.demo, args.closed,
                                args.plot)
    res = refine.run_refine(opts)
    warn = [f"prover: warning: {res.warning}"] if res.warning else []
    if args.json:
        text = json_text(refine_json(res.spec, res.polys, res.limit, opts.closed, res.plot, res.warning),
                         indent=None, sort_keys=False)
    else:
        text = refine_text(res.spec, res.polys, res.limit, opts.closed, res.limit_levels, res.plot, res.warning)
    return CommandRun("refine", 0, text, res, warn)


def cmd_check(args, interactive: bool) -> CommandRun:
    from prover.render.text import short_rationals
    from prover.workflows import check
    from prover.workflows.reproduce import CommandRun

    verdicts = check.check_files(args.certificate)
    lines, err = [], []
    for v in verdicts:
        if v.verdict == check.ACCEPTED:
            if not args.quiet:
                lines += [f"  {short_rationals(line)}" for line in v.lines]  # exact values: the JSON
            lines.append(f"{v.path}: ACCEPTED")
        elif v.verdict == check.REJECTED:
            lines.append(f"{v.path}: REJECTED: {v.message}")
        else:
            err.append(f"prover: error: {v.message}")
            lines.append(f"{v.path}: UNREADABLE")
    return CommandRun("check", check.worst(verdicts), "".join(f"{line}\n" for line in lines), verdicts, err)


def cmd_query(args, interactive: bool) -> CommandRun:
    from prover.render.text import json_text
    from prover.workflows import query
    from prover.workflows.reproduce import CommandRun

    res = query.run_query(args.certificate, args.at)
    p, q = res.params
    where = f"{p} = {res.point[0]}, {q} = {res.point[1]}"
    d = res.detail
    if args.json:
        out = {"verdict": res.verdict, "point": {p: str(res.point[0]), q: str(res.point[1])},
               "condition": ({"product": d["word"], "test": d["test"], "value": d["value"]}
                             if res.verdict == "refuted" else None)}
        if res.verdict == "proved":
            out["box"], out["L"], out["polytope"] = d["box"], d["L"], d["polytope"]
        return CommandRun("query", 0, json_text(out), res)
    if res.verdict == "proved":
        how = f"L = {d['L']}" if d["L"] else "an invariant polytope"
        text = f"{where}: proved (in the box {d['box'][0]} <= {p} <= {d['box'][1]}, {d['box'][2]} <= {q} <= {d['box'][3]}, {how})"
    elif res.verdict == "refuted":
        text = f"{where}: refuted (product {d['word']}: {d['test']}; its polynomial is {d['value']} <= 0 there)"
    else:
        text = f"{where}: undecided" + ("" if d["inside_window"] else " (outside the window)")
    return CommandRun("query", 0, text + "\n", res)


def cmd_render(args, interactive: bool) -> CommandRun:
    from prover.workflows import render
    from prover.workflows.reproduce import CommandRun

    formats = render.FORMATS if args.format in (None, "both") else (args.format,)
    paths = render.render_file(render.RenderOptions(args.certificate, formats, args.format in render.FORMATS, args.out))
    return CommandRun("render", 0, "".join(f"{p}\n" for p in paths), paths)


def cmd_reproduce(args, interactive: bool) -> CommandRun:
    from prover.workflows import reproduce
    from prover.workflows.reproduce import CommandRun

    opts = reproduce.ReproduceOptions(args.paper, args.out, args.time_limit)
    with _progress(args, reproduce.checks_total(opts.paper), "checks", interactive) as bar:
        res = reproduce.run_reproduce(opts, run_argv, tick=bar.step)
    lines = [f"{r.id:4} {r.status:24} {r.where}" for r in res.claims]
    lines += [f"{cid:4} not run (time limit)" for cid in res.not_run]
    if res.report:
        lines.append(f"report: {res.report} (+ .tex)")
    else:
        lines.append(f"stopped early: {res.stopped}; the report is not written (run without --time-limit)")
    bad = any(r.status == "REGRESSION" for r in res.claims)
    return CommandRun("reproduce", 1 if bad else 0, "".join(f"{line}\n" for line in lines), res)


# -- Kobbelt commands (K98) --------------------------------------------------------

def fourier_options(args) -> FourierOptions:
    """The typed options of ``prover fourier``."""
    from prover.workflows.fourier import FourierOptions

    return FourierOptions(args.scheme, _sets(args), steps=args.steps, order=args.order, cells=args.cells,
                          tolerance=args.tolerance, out=args.out, param_range=args.param_range,
                          smoothness=args.smoothness, max_steps=args.max_steps, time_limit=args.time_limit)


def cmd_fourier(args, interactive: bool) -> CommandRun:
    from prover.render.kobbelt_text import analysis_json, analysis_text, range_json, range_text
    from prover.render.text import json_text
    from prover.workflows.fourier import run_fourier
    from prover.workflows.reproduce import CommandRun

    options = fourier_options(args)
    if options.ranged:
        with _progress(args, None, "parameter pieces", interactive) as bar:
            run = run_fourier(options, bar.step)
        if args.json:
            out = range_json(run.analysis, run.path)
            out["stopped"] = run.stopped
            return CommandRun("fourier", 0, json_text(out), run)
        text = range_text(run.analysis, run.path)
        return CommandRun("fourier", 0, text + (f"  stopped early: {run.stopped}\n" if run.stopped else ""), run)
    try:
        run = run_fourier(options)
    except Undecided as e:  # an answer: nothing certified, no certificate (exit 0)
        reason = " ".join(str(e).split())
        if args.json:
            return CommandRun("fourier", 0, json_text({"scheme": args.scheme, "undecided": reason,
                                                       "certificate": None}), None)
        return CommandRun("fourier", 0, f"{args.scheme}: K98 Theorem 7 and (18): undecided: {reason}; "
                                        "no certificate written\n", None)
    if args.json:
        out = analysis_json(run.analysis, run.path)
        out["stopped"] = run.stopped
        return CommandRun("fourier", 0, json_text(out), run)
    return CommandRun("fourier", 0, analysis_text(run.analysis, run.path)
                      + (f"  stopped early: {run.stopped}\n" if run.stopped else ""), run)


def cmd_jsr(args, interactive: bool) -> CommandRun:
    from prover.render.jsr import jsr_json, jsr_text
    from prover.render.text import json_text
    from prover.workflows.jsr import JsrOptions, run_jsr
    from prover.workflows.reproduce import CommandRun

    res = run_jsr(JsrOptions(args.file, args.max_length, args.out, args.time_limit, _sets(args), args.param_range))
    if args.param_range is not None:
        from prover.render.jsr import jsr_range_json, jsr_range_text
        if args.json:
            return CommandRun("jsr", 0, json_text(jsr_range_json(res)), res)
        return CommandRun("jsr", 0, jsr_range_text(res), res)
    if args.json:
        return CommandRun("jsr", 0, json_text(jsr_json(res)), res)
    return CommandRun("jsr", 0, jsr_text(res), res)


def cmd_corridor(args, interactive: bool) -> CommandRun:
    from prover.render.kobbelt_text import corridor_json, corridor_text
    from prover.render.text import json_text
    from prover.workflows.corridor import CorridorOptions, run_corridor
    from prover.workflows.reproduce import CommandRun

    run = run_corridor(CorridorOptions(args.scheme, args.k, args.l, _sets(args), args.plot))
    if args.json:
        return CommandRun("corridor", 0, json_text(corridor_json(run.result, run.plot)), run)
    return CommandRun("corridor", 0, corridor_text(run.result, run.plot), run)


COMMANDS = {"show": cmd_show, "integrate": cmd_integrate, "limit": cmd_limit, "certify": cmd_certify, "decide": cmd_decide, "regularity": cmd_regularity,
            "check": cmd_check, "render": cmd_render, "fourier": cmd_fourier, "reproduce": cmd_reproduce, "corridor": cmd_corridor, "jsr": cmd_jsr,
            "query": cmd_query,
            "sweep": cmd_sweep, "bracket": cmd_bracket, "refine": cmd_refine, "report": cmd_report}


def run_args(args, interactive: bool = False) -> CommandRun:
    """Run parsed arguments (``build_parser().parse_args(...)``)."""
    return COMMANDS[args.command](args, interactive)


def run_argv(argv: list[str], interactive: bool = False) -> CommandRun:
    """Parse a command line and run it, printing nothing (the runner ``prover reproduce`` is given).
    A usage error is an :class:`~prover.errors.InputError`; ``--help`` raises ``SystemExit(0)``."""
    return run_args(build_parser().parse_args(join_negative_values(list(argv))), interactive)
