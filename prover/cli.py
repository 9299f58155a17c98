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
    show.add_argument("--matrices", action="store_true",
                      help="also print DGL88's matrices A (2.9), A_0, A_1 (2.11), E_M, E_M^-1 (3.13), "
                           "C (3.12), C_0, C_1 (3.24) with factored characteristic polynomials")

    integ = sub.add_parser("integrate", help="the integrated scheme ∫S with D(∫S) = S (DGL88 (4.25))",
                           description="Print the integrated scheme of DGL88 Remark 4.5, (4.25): the symbol "
                                       "(1+z) α(z) / (2z), whose divided-difference scheme is S again.")
    integ.add_argument("scheme", help=SCHEME_HELP)
    integ.add_argument("--set", action="append", default=[], metavar="NAME=EXPR",
                       help="substitute a parameter (repeatable)")
    integ.add_argument("--json", action="store_true",
                       help='print one object {"name", "params", "even", "odd"} (a scheme-file table)')

    lim = sub.add_parser("limit", help="exact limit (or derivative) weights at a vertex (DGL88 Theorem 3.3)",
                         description="The left eigenvector y of A_0 (yᵀA_0 = yᵀ, yᵀe = 1) that gives the limit "
                                     "f(i/2^k) = yᵀ f_i,k (DGL88 Theorem 3.3), or for --derivative K that of "
                                     "D^K S (Remark 4.3), and the same value as weights on the control points "
                                     "around a vertex, exact in the parameter.")
    lim.add_argument("scheme", help=SCHEME_HELP)
    lim.add_argument("--set", action="append", default=[], metavar="NAME=EXPR",
                     help="substitute a parameter (repeatable), e.g. --set w=1/16")
    lim.add_argument("--derivative", type=_nonneg_int("--derivative"), default=0, metavar="K",
                     help="the order K of the derivative (default 0: the limit value)")
    lim.add_argument("--json", action="store_true", help="print one JSON object instead of text")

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

    fou = sub.add_parser("fourier", help="Kobbelt's Fourier criteria (K98 Theorem 7 and (18)), certified",
                         description="Certified values of Kobbelt's discrete-Fourier criterion (K98 Theorem 7) "
                                     "and the continuous criterion (18) (Daubechies, Lemma 7.1.2) for r steps: "
                                     "C^k is proved for every k below the value.  Each value is a proven lower "
                                     "bound (interval enclosures on a covering of [0, 1]), with a certified upper "
                                     "bound and a float estimate beside it; the certificate is re-verified by "
                                     "`prover check`.")
    fou.add_argument("scheme", help=SCHEME_HELP + " (parameter-free, or fixed with --set)")
    fou.add_argument("--steps", type=_positive_int("--steps"), required=True, metavar="R",
                     help="the number r of refinement steps combined")
    fou.add_argument("--order", type=_positive_int("--order"), metavar="N",
                     help="the difference order N <= root order of λ at 1/2 (default: the root order)")
    fou.add_argument("--set", action="append", default=[], metavar="NAME=EXPR",
                     help="substitute a parameter (repeatable), e.g. --set w=1/16")
    fou.add_argument("--cells", type=_positive_int("--cells"), metavar="M",
                     help="use M uniform cells (default: refine from 1024 until --tolerance is met)")
    fou.add_argument("--tolerance", default="1/1000", metavar="T",
                     help="target width of the certified enclosures (default 1/1000)")
    fou.add_argument("--out", default="certificates", metavar="DIR",
                     help="directory for the .json and .md certificate (default: certificates)")
    fou.add_argument("--json", action="store_true", help="print one JSON object instead of text")

    chk = sub.add_parser("check", help="independently re-verify a certificate",
                         description="Re-derive every claim of a certificate from its scheme with exact "
                                     "rationals. Exit 0 accepted, 1 rejected (naming the failed step), "
                                     "2 unreadable input.")
    chk.add_argument("certificate", nargs="+", help="certificate JSON file(s)")
    chk.add_argument("--quiet", action="store_true", help="print only the verdict")

    rep = sub.add_parser("reproduce", help="reproduce a paper's published claims (certificates + report)",
                         description="Run every command of the paper's published-claims registry, write the "
                                     "certificates under OUT/certificates/PAPER/ and the side-by-side report "
                                     "OUT/reports/PAPER.md (.tex, figures). Exit 1 if a result differs from "
                                     "the registry.")
    rep.add_argument("paper", choices=["dgl88", "k98"],
                     help="the paper: dgl88 (Dyn, Gregory & Levin 1988) or k98 (Kobbelt 1998)")
    rep.add_argument("--out", default=".", metavar="DIR", help="root for certificates/ and reports/ (default .)")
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
        if args.command == "integrate":
            return cmd_integrate(args)
        if args.command == "limit":
            return cmd_limit(args)
        if args.command == "certify":
            return cmd_certify(args)
        if args.command == "check":
            return cmd_check(args)
        if args.command == "fourier":
            return cmd_fourier(args)
        if args.command == "reproduce":
            return cmd_reproduce(args)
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
    sys.stdout.write(show_text(spec, args.smoothness, matrices=args.matrices))
    return 0


def cmd_integrate(args) -> int:
    from .derive import derived_scheme, integrated_symbol
    from .scheme import Scheme, poly_str
    from .show import rules_text, symbol_text
    from .spec import load_scheme

    s = load_scheme(args.scheme, args.set).scheme
    integ = Scheme(f"integrated-{s.name}", s.param, integrated_symbol(s.symbol))
    back = derived_scheme(integ, 1, 0)
    if back.symbol != s.symbol:  # pragma: no cover - (4.25) inverts (4.23) identically
        raise ProverError(f"internal error: D(∫{s.name}) != {s.name}")
    even, odd = integ.rules()
    if args.json:
        out = {"name": integ.name, "params": [s.param] if s.param else [],
               "even": [poly_str(c, s.param) for c in even], "odd": [poly_str(c, s.param) for c in odd]}
        sys.stdout.write(json.dumps(out, ensure_ascii=False) + "\n")
        return 0
    lines = [f"{integ.name}: the integrated scheme ∫S of {s.name} (DGL88 Remark 4.5, (4.25))",
             "  symbol (1+z) α(z) / (2z), normalised (b_0 != 0)"]
    lines += ["  " + line for line in rules_text(integ)]
    lines.append(f"  symbol = {symbol_text(integ.symbol, s.param)}")
    lines.append(f"  D(∫S) = S: the divided-difference scheme 2z β(z)/(1+z) of ∫S is {s.name} again (checked exactly)")
    sys.stdout.write("\n".join(lines) + "\n")
    return 0


def cmd_limit(args) -> int:
    from .limits import limit_json, limit_stencil, limit_text
    from .spec import load_scheme

    stencil = limit_stencil(load_scheme(args.scheme, args.set).scheme, args.derivative)
    if args.json:
        sys.stdout.write(json.dumps(limit_json(stencil), indent=1, ensure_ascii=False) + "\n")
    else:
        sys.stdout.write(limit_text(stencil))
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


def piece_text(piece, param: str | None) -> str:
    if param is None:
        return "the scheme"
    if piece.lower is None and piece.upper is None:
        return f"every {param}"
    if piece.lower is not None and piece.upper is not None and piece.lower == piece.upper:
        return f"{param} = {algebraic_text(piece.lower)}"
    lo = "(-inf" if piece.lower is None else ("[" if piece.lower_closed else "(") + algebraic_text(piece.lower)
    hi = "inf)" if piece.upper is None else algebraic_text(piece.upper) + ("]" if piece.upper_closed else ")")
    return f"{param} in {lo}, {hi}"


def pieces_text(pieces, param: str | None) -> str:
    return " ∪ ".join(piece_text(p, param) for p in pieces)


def run_certify(args):
    """Analyse, build and write a certificate; returns ``(spec, analysis, cert, json_path)``."""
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
    return spec, analysis, cert, stem + ".json"


def cmd_certify(args) -> int:
    spec, analysis, cert, path = run_certify(args)
    if args.json:
        out = {
            "scheme": cert["scheme"]["name"],
            "param": spec.scheme.param,
            "smoothness": args.smoothness,
            "region": cert["claim"]["region"],
            "proved": cert["claim"]["proved"],
            "points": cert["claim"]["points"],
            "refuted": cert["claim"]["refuted"],
            "undecided": cert["claim"]["undecided"],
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
    from .lineset import LineSet
    from .smoothness import NECESSARY

    a = analysis
    p = spec.scheme.param
    steps = f"L <= {max(a.steps_used)}" if a.max_steps else f"L = {a.steps_used[0]}"
    lines = [f"{spec.scheme.name}: C^{a.smoothness} by the L-step norm criterion (DGL88 Theorem 3.4), {steps}"]
    if a.param_range is not None:
        lines.append(f"  within {a.param_range[0]} < {p} < {a.param_range[1]}")
    if p is None:
        verdict = ("proved" if a.region else
                   f"refuted ({a.refuted[0].condition} fails, {NECESSARY[a.refuted[0].condition][1]})" if a.refuted
                   else "undecided")
        lines.append(f"  verdict: {verdict}")
    else:
        lines.append(f"  proved: {region_text(a.region, p)}")
        for iv in a.region:
            lo = "-inf" if iv.lower is None else iv.lower.decimal(17)
            hi = "inf" if iv.upper is None else iv.upper.decimal(17)
            lines.append(f"          ≈ ({lo}, {hi})")
        for v in a.points:
            lines.append(f"  proved at the isolated value {p} = {algebraic_text(v)}")
        merged = LineSet.empty()
        for r in a.refuted:
            merged = merged.union(LineSet.from_piece(r.piece))
        lines.append(f"  refuted: {pieces_text(merged.pieces(), p) if a.refuted else 'nowhere'}")
        for r in a.refuted:
            lines.append(f"    {piece_text(r.piece, p)}: {r.condition} fails ({NECESSARY[r.condition][1]})")
        lines.append(f"  undecided: {pieces_text(a.undecided, p) if a.undecided else 'nowhere'}")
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


def cmd_reproduce(args) -> int:
    from .reproduce import reproduce

    results = reproduce(args.paper, args.out)
    bad = 0
    for r in results:
        print(f"{r.id:4} {r.status:24} {r.where}")
        bad += r.status == "REGRESSION"
    print(f"report: {os.path.join(args.out, 'reports', args.paper + '.md')} (+ .tex)")
    return 1 if bad else 0


def run_fourier(args):
    """Analyse and write a Fourier certificate; returns ``(spec, analysis, cert, json_path)``."""
    from .certificate import dumps
    from .fourier import analyse_fourier, file_stem, fourier_certificate
    from .render.fourier import render_fourier_markdown
    from .spec import load_scheme

    try:
        tol = Fraction(args.tolerance.strip())
    except (ValueError, ZeroDivisionError):
        raise InputError(f"--tolerance: {args.tolerance!r} is not a rational number")
    if tol <= 0:
        raise InputError(f"--tolerance must be positive, got {args.tolerance!r}")
    spec = load_scheme(args.scheme, args.set)
    analysis = analyse_fourier(spec.scheme, args.steps, order=args.order, cells=args.cells, tolerance=tol)
    cert = fourier_certificate(spec, analysis)
    out_dir = args.out
    if os.path.exists(out_dir) and not os.path.isdir(out_dir):
        raise InputError(f"--out {out_dir!r} exists and is not a directory")
    stem = os.path.join(out_dir, file_stem(analysis))
    try:
        os.makedirs(out_dir, exist_ok=True)
        for ext, text in ((".json", dumps(cert)), (".md", render_fourier_markdown(cert))):
            with open(stem + ext, "w", encoding="utf-8") as f:
                f.write(text)
    except OSError as e:
        raise InputError(f"cannot write the certificate into {out_dir!r}: {e.strerror}")
    return spec, analysis, cert, stem + ".json"


def cmd_fourier(args) -> int:
    from .fourier import analysis_json, analysis_text

    _spec, analysis, _cert, path = run_fourier(args)
    if args.json:
        sys.stdout.write(json.dumps(analysis_json(analysis, path), indent=1, sort_keys=True,
                                    ensure_ascii=False) + "\n")
    else:
        sys.stdout.write(analysis_text(analysis, path))
    return 0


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
