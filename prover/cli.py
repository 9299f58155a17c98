"""The ``prover`` command line (``python -m prover`` works too).

Every user error is one line on stderr and exit code 2; a rejected
certificate exits 1; a completed analysis exits 0 whatever the region.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from fractions import Fraction

from flint import fmpq

from . import __version__
from .algebraic import algebraic_text
from .errors import InputError, ProverError

DESCRIPTION = """\
Exact proofs of convergence (C^0) and C^l smoothness ranges of binary
subdivision schemes with a parameter, after Dyn, Gregory & Levin (1988):
the L-step infinity-norm criterion (Theorem 3.4) on the difference schemes
Δ^t D^l S, with the spectral condition of Corollary 3.3 for t >= 2.
Every claim is decided in exact arithmetic and written as a certificate that
`prover check` re-verifies independently."""

SCHEME_HELP = ("a catalog name (four-point, integrated-four-point, linear, chaikin, bspline-N, dd-N, "
               "corner-cutting) or a TOML scheme file")


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2 (argparse prints usage otherwise)
        sys.stderr.write(f"prover: error: {message}\n")
        raise SystemExit(2)


def _positive_int(name):
    def parse(text):
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be an integer, not {text!r}")
        if v < 1:
            raise argparse.ArgumentTypeError(f"{name} must be >= 1, got {v}")
        return v
    return parse


def _nonneg_int(name):
    def parse(text):
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be an integer, not {text!r}")
        if v < 0:
            raise argparse.ArgumentTypeError(f"{name} must be >= 0, got {v}")
        return v
    return parse


def _rational(text: str) -> fmpq:
    try:
        f = Fraction(text.strip())
    except (ValueError, ZeroDivisionError):
        raise InputError(f"--param-range: {text!r} is not a rational number (use e.g. -1/2 or 0.25)")
    return fmpq(f.numerator, f.denominator)


def _param_range(text: str | None):
    if text is None:
        return None
    parts = text.split(",")
    if len(parts) != 2:
        raise InputError(f"--param-range needs LO,HI, got {text!r}")
    lo, hi = (_rational(p) for p in parts)
    if not lo < hi:
        raise InputError(f"--param-range needs LO < HI, got {text!r}")
    return lo, hi


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="prover", description=DESCRIPTION,
                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--version", action="version", version=f"prover {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    show = sub.add_parser("show", help="symbol, consistency, derived schemes, control matrices",
                          description="Print the symbol, the consistency and sum-rule conditions, the rules of "
                                      "the difference and divided-difference schemes, the control-point "
                                      "matrices of ΔS and their factored characteristic polynomials.")
    show.add_argument("scheme", help=SCHEME_HELP)
    show.add_argument("--set", action="append", default=[], metavar="NAME=EXPR",
                      help="substitute a parameter (repeatable), e.g. --set a=1/2+b or --set w=1/16")
    show.add_argument("--smoothness", type=_nonneg_int("--smoothness"), default=0, metavar="K",
                      help="also show D^K S and ΔD^K S (default 0)")

    cert = sub.add_parser("certify", help="prove the C^K region and write a certificate",
                          description="Prove exactly where the scheme is C^K by the L-step norm criterion and "
                                      "write the certificate as JSON, Markdown and LaTeX.")
    cert.add_argument("scheme", help=SCHEME_HELP)
    cert.add_argument("--smoothness", type=_nonneg_int("--smoothness"), required=True, metavar="K",
                      help="the smoothness K of C^K to prove (0 = convergence)")
    steps = cert.add_mutually_exclusive_group(required=True)
    steps.add_argument("--steps", type=_positive_int("--steps"), metavar="L", help="use exactly L steps")
    steps.add_argument("--max-steps", type=_positive_int("--max-steps"), metavar="L",
                       help="take the union over 1..L steps")
    cert.add_argument("--diff", type=_positive_int("--diff"), metavar="T",
                      help="use only the difference order t = T (default: every available t)")
    cert.add_argument("--set", action="append", default=[], metavar="NAME=EXPR",
                      help="substitute a parameter (repeatable)")
    cert.add_argument("--param-range", metavar="LO,HI", help="restrict to the open interval (LO, HI)")
    cert.add_argument("--out", default="certificates", metavar="DIR",
                      help="directory for the .json, .md and .tex certificate (default: certificates)")
    cert.add_argument("--json", action="store_true", help="print one JSON object instead of text")

    chk = sub.add_parser("check", help="independently re-verify a certificate",
                         description="Re-derive every claim of a certificate from its scheme with exact "
                                     "rationals. Exit 0 accepted, 1 rejected (naming the failed step), "
                                     "2 unreadable input.")
    chk.add_argument("certificate", nargs="+", help="certificate JSON file(s)")
    chk.add_argument("--quiet", action="store_true", help="print only the verdict")
    return p


def _join_negative_values(argv: list[str]) -> list[str]:
    """Let ``--param-range -1/2,1/2`` work (argparse takes ``-1/2,1/2`` for an option)."""
    out = []
    it = iter(argv)
    for a in it:
        if a in ("--param-range", "--set"):
            nxt = next(it, None)
            if nxt is None:
                out.append(a)
                break
            out.append(f"{a}={nxt}")
        else:
            out.append(a)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(_join_negative_values(sys.argv[1:] if argv is None else list(argv)))
    except SystemExit as e:  # --help (0) or a usage error (2, already printed on one line)
        return int(e.code or 0)
    try:
        if args.command == "show":
            return cmd_show(args)
        if args.command == "certify":
            return cmd_certify(args)
        if args.command == "check":
            return cmd_check(args)
    except ProverError as e:
        msg = " ".join(str(e).split("\n"))
        print(f"prover: error: {msg}", file=sys.stderr)
        return e.exit_code
    except KeyboardInterrupt:  # pragma: no cover
        print("prover: interrupted", file=sys.stderr)
        return 130
    return 2  # pragma: no cover


def cmd_show(args) -> int:
    from .spec import load_scheme
    from .show import show_text
    spec = load_scheme(args.scheme, args.set)
    sys.stdout.write(show_text(spec, args.smoothness))
    return 0


def interval_text(iv, param: str) -> str:
    lo = "-inf" if iv.lower is None else algebraic_text(iv.lower)
    hi = "inf" if iv.upper is None else algebraic_text(iv.upper)
    return f"{lo} < {param} < {hi}"


def region_text(region, param: str | None) -> str:
    if param is None:
        return "holds" if region else "not proved"
    if not region:
        return "empty"
    return " ∪ ".join(interval_text(iv, param) for iv in region)


def cmd_certify(args) -> int:
    from .certificate import build_certificate, dumps
    from .render import render_latex, render_markdown
    from .render.model import file_stem
    from .smoothness import analyse_smoothness
    from .spec import load_scheme

    spec = load_scheme(args.scheme, args.set)
    prange = _param_range(args.param_range)
    if prange is not None and spec.scheme.param is None:
        raise InputError("--param-range given but the scheme has no free parameter")
    steps = args.steps if args.steps is not None else args.max_steps
    analysis = analyse_smoothness(spec.scheme, args.smoothness, steps, max_steps=args.max_steps is not None,
                                  diff=args.diff, param_range=prange)
    cert = build_certificate(spec, analysis)
    texts = {".json": dumps(cert), ".md": render_markdown(cert), ".tex": render_latex(cert)}
    out_dir = args.out
    if os.path.exists(out_dir) and not os.path.isdir(out_dir):
        raise InputError(f"--out {out_dir!r} exists and is not a directory")
    try:
        os.makedirs(out_dir, exist_ok=True)
        stem = os.path.join(out_dir, file_stem(cert))
        for ext, text in texts.items():
            with open(stem + ext, "w", encoding="utf-8") as f:
                f.write(text)
    except OSError as e:
        raise InputError(f"cannot write the certificate into {out_dir!r}: {e.strerror}")
    path = stem + ".json"
    if args.json:
        out = {
            "scheme": cert["scheme"]["name"],
            "param": spec.scheme.param,
            "smoothness": args.smoothness,
            "region": cert["claim"]["region"],
            "points": cert["claim"]["points"],
            "contributions": [{"t": e["t"], "steps": e["steps"], "region": e["region"]}
                              for e in cert["evidence"] if e["kind"] == "contractivity"],
            "notes": cert["notes"],
            "certificate": path,
        }
        sys.stdout.write(json.dumps(out, indent=1, sort_keys=True, ensure_ascii=False) + "\n")
        return 0
    sys.stdout.write(certify_text(spec, analysis, path))
    return 0


def certify_text(spec, analysis, path: str) -> str:
    a = analysis
    p = spec.scheme.param
    steps = f"L <= {max(a.steps_used)}" if a.max_steps else f"L = {a.steps_used[0]}"
    lines = [f"{spec.scheme.name}: C^{a.smoothness} by the L-step norm criterion (DGL88 Theorem 3.4), {steps}"]
    if a.param_range is not None:
        lines.append(f"  within {a.param_range[0]} < {p} < {a.param_range[1]}")
    lines.append(f"  proved: {region_text(a.region, p)}")
    for iv in a.region:
        if p is not None:
            lo = "-inf" if iv.lower is None else iv.lower.decimal(17)
            hi = "inf" if iv.upper is None else iv.upper.decimal(17)
            lines.append(f"          ≈ ({lo}, {hi})")
    for v in a.points:
        lines.append(f"  proved at the isolated value {p} = {algebraic_text(v)}")
    lines.append("  contributions:")
    for c in a.contributions:
        lines.append(f"    t = {c.t}, L = {c.steps}: {region_text(c.region, p)}")
    for iv in a.isolated:
        lines.append(f"    {p} = {algebraic_text(iv.value)}, t = {iv.t}, L = {iv.steps}: norm {iv.norm}"
                     f"{'' if iv.spectral_inside is None else ', spectral radius < 1' if iv.spectral_inside else ', spectral radius >= 1'}"
                     f" -> {'proved' if iv.proved else 'not proved'}")
    if not a.contributions and not a.isolated:
        lines.append("    none")
    reason = a.reason_if_empty()
    if reason:
        lines.append(f"  nothing proved: {reason}")
    for v in a.unsupported:
        lines.append(f"  note: the conditions also hold at the irrational value {p} = {algebraic_text(v)}, "
                     "which is not analysed yet")
    lines.append(f"  certificate: {path} (+ .md, .tex)")
    return "\n".join(lines) + "\n"


def cmd_check(args) -> int:
    from .check import check_file
    from .errors import CheckFailure

    status = 0
    for path in args.certificate:
        try:
            lines = check_file(path)
        except CheckFailure as e:
            print(f"{path}: REJECTED: {e}")
            status = max(status, 1)
            continue
        if not args.quiet:
            for line in lines:
                print(f"  {line}")
        print(f"{path}: ACCEPTED")
    return status


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
