"""The ``prover`` argument parser: commands, options, their types and limits, help texts.

Every option value is checked here, before anything runs: a bad value is a
one-line error (exit 2).  Integer options have the limits of
:mod:`prover.check.limits` (``--steps`` at most ``MAX_STEPS``, so ``certify``
never writes what ``check`` refuses) and say what a larger value would cost.
"""

from __future__ import annotations

import argparse
import difflib
from fractions import Fraction

from prover import __version__
from prover.check.limits import (MAX_FOURIER_CELLS, MAX_FOURIER_STEPS, MAX_GRID_POINTS, MAX_NUMERIC_STEPS,
                                 MAX_PRODUCT_LENGTH, MAX_REFINE_LEVELS, MAX_SMOOTHNESS)
from prover.errors import InputError
from prover.input.catalog import catalog_names
from prover.input.grammar import parse_rational
from prover.workflows.common import at_most, check_steps, finite_seconds

__all__ = ["build_parser", "join_negative_values", "MAX_JOBS"]

DESCRIPTION = """\
Exact proofs of convergence (C^0) and C^l smoothness ranges of subdivision
schemes (binary and m-ary, with one free parameter; decide: two, as a region
of boxes in the plane, or on the curve or point where the sum rules hold),
after Dyn, Gregory & Levin (1988): the L-step infinity-norm criterion
(Theorem 3.4) on the difference schemes Δ^t D^l S, with the spectral condition
of Corollary 3.3 for t >= 2 (`prover certify`); the two-sided answer with
products that refute and invariant polytopes that prove, exact to the end
with --gap 0 (`prover decide`); certified Hölder regularity, exact where an
extremal polytope exists (`prover regularity`); the exact joint spectral
radius of rational matrices (`prover jsr`); a paper-ready report on a scheme
(`prover report`).  Kobbelt's Fourier criteria (1998, Theorem 7 and (18)) are
certified with rigorous interval enclosures (`prover fourier`, `prover
corridor`).  Every claim is decided exactly (or rigorously, never by a bare
float) and written as a certificate that `prover check` re-verifies
independently; `prover render` lays a checked certificate out as Markdown and
LaTeX, `prover query` reads a point's verdict from a checked region.
Examples: `prover certify four-point --smoothness 0 --steps 2`,
`prover decide four-point --smoothness 1 --gap 0`, `prover regularity dd-6`,
`prover decide corner-cutting --smoothness 0`, `prover jsr family.toml`,
`prover report four-point --param-range=-1/10,1/5`, `prover reproduce dgl88`."""

SCHEME_HELP = ("a catalog name (" + ", ".join(catalog_names()) + "; N a number) or a TOML scheme file")
JOBS_HELP = ("worker processes for the rows proved by rational covers (default 1: none); the certificate "
             "is the same for every N")
TIME_HELP = ("stop cleanly after SECONDS and report what is proved so far (the rest undecided); "
             "the certificate written claims only what was completed")
QUIET_HELP = "no progress bar on stderr (it appears only on a terminal, for runs over a second)"
SET_HELP = "substitute a parameter (repeatable), e.g. --set a=1/2+b or --set w=1/16"
MAX_JOBS = 256


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2 (argparse prints usage otherwise)
        raise InputError(message)

    def parse_known_args(self, args=None, namespace=None):
        _unknown_options(self, args)
        return super().parse_known_args(args, namespace)


def _unknown_options(parser: argparse.ArgumentParser, args) -> None:
    """An option this parser does not know (nor abbreviates) is one line naming it, with the
    closest known option (difflib), before argparse reports a missing required one instead."""
    if args is None:
        return
    known = [s for s in parser._option_string_actions if s.startswith("--")]
    nested = parser._subparsers is not None  # the top level: the command's own options come after it
    for tok in args:
        if tok == "--" or (nested and not tok.startswith("-")):
            return
        if not tok.startswith("--"):
            continue
        name = tok.split("=", 1)[0]
        if name in known or (parser.allow_abbrev and any(k.startswith(name) for k in known)):
            continue
        close = difflib.get_close_matches(name, known, n=1)
        raise InputError(f"unknown option {name}" + (f" (did you mean {close[0]}?)" if close else ""))


def _typed(parse):
    """An argparse type from ``parse`` (``InputError`` -> a one-line argparse error)."""
    def typed(text):
        try:
            return parse(text)
        except InputError as e:
            raise argparse.ArgumentTypeError(str(e)) from None
    typed.__name__ = getattr(parse, "__name__", "value")
    return typed


def _integer(name: str, text: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise InputError(f"{name} must be an integer, not {text!r}") from None


def _int_in(name: str, least: int, most: int | None = None, limit: str = "", cost=None):
    """argparse type: an integer in ``[least, most]``; ``cost(v)`` says what a too large ``v`` costs."""
    def parse(text):
        v = _integer(name, text)
        if v < least:
            raise InputError(f"{name} must be >= {least}, got {v}")
        if most is not None:
            at_most(name, v, most, limit, cost(v) if cost else "")
        return v
    return _typed(parse)


def _positive_int(name: str):
    return _int_in(name, 1)


def _nonneg_int(name: str):
    return _int_in(name, 0)


def _dgl_steps(name: str):
    """``--steps``/``--max-steps`` of certify: 1..MAX_STEPS (2^L rows)."""
    return _typed(lambda text: check_steps(name, _integer(name, text)))


def _cascade_cost(steps: int) -> str:
    return f" (the float L-step cascade has about 2^{steps} coefficients per grid point)"


def _jobs(text: str) -> int:
    n = _int_in("--jobs", 1)(text)
    if n > MAX_JOBS:
        raise argparse.ArgumentTypeError(f"--jobs must be at most {MAX_JOBS}, got {n}")
    return n


def _param_range(text: str) -> tuple[Fraction, Fraction]:
    """``LO,HI`` -> two rationals with ``LO < HI`` (grammar limits on their size)."""
    parts = text.split(",")
    if len(parts) != 2:
        raise InputError(f"--param-range needs LO,HI, got {text!r}")
    lo, hi = (parse_rational(p, "--param-range") for p in parts)
    if not lo < hi:
        raise InputError(f"--param-range needs LO < HI, got {text!r}")
    return lo, hi


def _positive_rational(name: str):
    """argparse type: a positive rational, the errors naming the option ``name``."""
    def parse(text: str) -> Fraction:
        value = parse_rational(text, name)
        if value <= 0:
            raise InputError(f"{name} must be positive, got {text!r}")
        return value
    return _typed(parse)


def _gap_value(text: str) -> Fraction:
    """``--gap`` of decide: a positive rational, or ``0`` / ``exact`` (no gap)."""
    if text.strip().lower() == "exact":
        return Fraction(0)
    value = parse_rational(text, "--gap")
    if value < 0:
        raise InputError(f"--gap must be positive or 0 (exact), got {text!r}")
    return value


_gap = _typed(_gap_value)


def _add_set(p) -> None:
    p.add_argument("--set", action="append", default=[], metavar="NAME=EXPR", help=SET_HELP)


def _add_time(p, what: str = "") -> None:
    p.add_argument("--time-limit", type=_typed(finite_seconds), metavar="SECONDS", help=TIME_HELP + what)
    p.add_argument("--quiet", action="store_true", help=QUIET_HELP)


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="prover", description=DESCRIPTION, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--version", action="version", version=f"prover {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    show = sub.add_parser("show", help="symbol, consistency, derived schemes, control matrices",
                          description="Print the symbol, the consistency and sum-rule conditions, the rules of "
                                      "the difference and divided-difference schemes, the control-point "
                                      "matrices of ΔS and their factored characteristic polynomials.")
    show.add_argument("scheme", help=SCHEME_HELP)
    _add_set(show)
    show.add_argument("--smoothness", type=_nonneg_int("--smoothness"), default=0, metavar="K",
                      help="also show D^K S and ΔD^K S (default 0)")
    show.add_argument("--matrices", action="store_true",
                      help="also print DGL88's matrices A (2.9), A_0, A_1 (2.11), E_M, E_M^-1 (3.13), "
                           "C (3.12), C_0, C_1 (3.24) with factored characteristic polynomials")

    integ = sub.add_parser("integrate", help="the integrated scheme ∫S with D(∫S) = S (DGL88 (4.25))",
                           description="Print the integrated scheme of DGL88 Remark 4.5, (4.25): the symbol "
                                       "(1+z) α(z) / (2z), whose divided-difference scheme is S again.")
    integ.add_argument("scheme", help=SCHEME_HELP)
    _add_set(integ)
    fmt = integ.add_mutually_exclusive_group()
    fmt.add_argument("--json", action="store_true",
                     help='print one JSON object {"name", "params", "even", "odd"} (the table of a scheme file)')
    fmt.add_argument("--toml", action="store_true",
                     help="print the integrated scheme as a TOML scheme file (prover integrate S --toml > i.toml; "
                          "prover certify i.toml ...)")

    lim = sub.add_parser("limit", help="exact limit (or derivative) weights at a vertex (DGL88 Theorem 3.3)",
                         description="The left eigenvector y of A_0 (yᵀA_0 = yᵀ, yᵀe = 1) that gives the limit "
                                     "f(i/2^k) = yᵀ f_i,k (DGL88 Theorem 3.3), or for --derivative K that of "
                                     "D^K S (Remark 4.3), and the same value as weights on the control points "
                                     "around a vertex, exact in the parameter.")
    lim.add_argument("scheme", help=SCHEME_HELP)
    _add_set(lim)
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
    steps.add_argument("--steps", type=_dgl_steps("--steps"), metavar="L", help="use exactly L steps")
    steps.add_argument("--max-steps", type=_dgl_steps("--max-steps"), metavar="L",
                       help="take the union over 1..L steps")
    cert.add_argument("--diff", type=_positive_int("--diff"), metavar="T",
                      help="use only the difference order t = T (default: every available t)")
    _add_set(cert)
    cert.add_argument("--param-range", type=_typed(_param_range), metavar="LO,HI",
                      help="restrict to the open interval (LO, HI)")
    cert.add_argument("--out", default="certificates", metavar="DIR",
                      help="directory for the .json, .md and .tex certificate (default: certificates)")
    cert.add_argument("--jobs", type=_jobs, default=1, metavar="N", help=JOBS_HELP)
    _add_time(cert, " (checked between (t, L) contributions)")
    cert.add_argument("--json", action="store_true", help="print one JSON object instead of text")

    dec = sub.add_parser("decide", help="decide the C^K range: L-step norms, products and invariant polytopes",
                         description="The two-sided C^K answer refined until every undecided piece is shorter "
                                     "than --gap: L-step norms (DGL88 Theorem 3.4, L = 1..--steps) and invariant "
                                     "polytopes (Guglielmi-Protasov 2013; JSR < 1 of the matrices of ΔD^K S) "
                                     "prove, spectral radii of products of length <= --max-length refute "
                                     "(JSR >= rho(P)^(1/k)).  Floats choose which polytopes to try; every claim "
                                     "is exact and re-verified by `prover check`.  One certificate (.json, .md, "
                                     ".tex).  A scheme with two free parameters and no --set: the sum rules are "
                                     "solved exactly; on a line (a curve solvable for one parameter) the "
                                     "restriction is decided and a variety certificate written "
                                     "(prover decide corner-cutting --smoothness 1).  "
                                     "Example: prover decide four-point --smoothness 1 --gap 1e-3")
    dec.add_argument("scheme", help=SCHEME_HELP)
    dec.add_argument("--smoothness", type=_nonneg_int("--smoothness"), required=True, metavar="K",
                     help="the smoothness K of C^K (0 = convergence)")
    _add_set(dec)
    dec.add_argument("--param-range", type=_typed(_param_range), metavar="LO,HI",
                     help="decide inside the open interval (LO, HI) (default: the whole line)")
    dec.add_argument("--gap", type=_gap, default=Fraction(1, 1000), metavar="G",
                     help="refine until every undecided piece is shorter than G (default 1/1000); 0 or 'exact': "
                          "then close the pieces left by invariant polytopes on the curve of the leading "
                          "eigenvalue (JSR = mu(w) exactly), saying which piece stays open and why")
    dec.add_argument("--max-length", type=_positive_int("--max-length"), default=None, metavar="K",
                     help="refute by products of length <= K (Lyndon words; default 6, for an m-ary scheme "
                          "the largest K with m^K <= 2^6: 3 for m = 3, 4)"),
    dec.add_argument("--steps", type=_dgl_steps("--steps"), default=4, metavar="L",
                     help="L-step norms for L = 1..L first (default 4)")
    dec.add_argument("--out", default="certificates", metavar="DIR",
                     help="directory for the .json, .md and .tex certificate (default: certificates)")
    dec.add_argument("--jobs", type=_jobs, default=1, metavar="N",
                     help=JOBS_HELP + "; two free parameters: worker processes for the boxes")
    dec.add_argument("--window", action="append", metavar="NAME=LO,HI",
                     help="two free parameters, sum rules on the whole plane: the window of one parameter; give it "
                          "twice (--window a=0,2 --window b=-1,1) or once for both (--window a=0,2,b=-1,1); "
                          "default: the bounded set left by rho(T_e) < 1 where the matrices are triangular")
    dec.add_argument("--area-gap", type=_positive_rational("--area-gap"), default=None, metavar="G",
                     help="two free parameters: refine boxes until the undecided area is at most G of the window "
                          "(default 1/100); reproducible: the same certificate bytes on every machine, while a run "
                          "stopped by --time-limit depends on the machine's speed")
    dec.add_argument("--max-boxes", type=_positive_int("--max-boxes"), default=None, metavar="N",
                     help="two free parameters: stop after N boxes are classified (a deterministic budget: the "
                          "same certificate on every run and for every --jobs, unlike --time-limit)")
    dec.add_argument("--plot", metavar="PNG",
                     help="two free parameters, sum rules on the whole plane: draw the region picture of the checked "
                          "certificate (proved, refuted, undecided boxes; refuted sets' boundaries; known lines)")
    _add_time(dec, " (checked between polytopes; what is proved by then stays proved)")
    dec.add_argument("--json", action="store_true", help="print one JSON object (shaped like certify's)")

    reg = sub.add_parser("regularity", help="a certified bracket of the Hölder regularity",
                         description="Certified Hölder regularity: a polytope bound rho_l <= lambda for the "
                                     "matrices of ΔD^l S gives the lower end min(l - log2 lambda, l + 1); for an "
                                     "interpolatory scheme (stable integer shifts: the hypothesis is checked) a "
                                     "product bound rho(P) >= mu^k gives the upper end l - log2 mu (Daubechies-"
                                     "Lagarias 1992, Rioul 1992; for an m-ary scheme the m matrices and log_m, "
                                     "Dyn-Levin 2002).  Decimals are rounded outward.  With "
                                     "--param-range a band over --points pieces.  Example: prover regularity dd-6")
    reg.add_argument("scheme", help=SCHEME_HELP)
    _add_set(reg)
    reg.add_argument("--smoothness", type=_nonneg_int("--smoothness"), metavar="L",
                     help="the l of ΔD^l S (default: chosen from a float estimate of the joint spectral radius, "
                          "at most the largest l with sigma_m^(l+1) | alpha identically; (1+z) when binary)")
    reg.add_argument("--tolerance", type=_positive_rational("--tolerance"), default=Fraction(1, 1000), metavar="T",
                     help="narrow the bracket to width T at a value (default 1/1000)")
    reg.add_argument("--param-range", type=_typed(_param_range), metavar="LO,HI", help="a band over (LO, HI)")
    reg.add_argument("--points", type=_positive_int("--points"), default=9, metavar="N",
                     help="pieces of the band (default 9)")
    reg.add_argument("--exact", action="store_true",
                     help="with --param-range: the exact regularity l - log_m mu(w) as a function of the parameter "
                          "on the pieces where a curve polytope closes (mu^p an eigenvalue of the dominant product), "
                          "brackets elsewhere, breakpoints exact")
    reg.add_argument("--plot", metavar="PNG", help="draw the band next to the float bracket")
    reg.add_argument("--out", default="certificates", metavar="DIR",
                     help="directory for the .json, .md and .tex certificate (default: certificates)")
    reg.add_argument("--json", action="store_true", help="print one JSON object")
    _add_time(reg, " (the search stops then and certifies the pieces found so far)")

    rpt = sub.add_parser("report", help="a paper-ready report on a scheme: C^k ranges, regularity, reproduction, "
                                        "stencils, plots (Markdown + LaTeX, every result certified)",
                         description="For k = 0..K the two-sided C^k answer of `prover decide` (a certificate each), "
                                     "the support, generation and reproduction degrees (Conti-Hormann 2011) and the "
                                     "limit and tangent stencils (one properties certificate), the Hölder regularity "
                                     "(numerical bracket, and the certified band when available) and the basic limit "
                                     "function (numerical), as a short Markdown and LaTeX report with plots.  Every "
                                     "certificate is checked by the independent checker before the report is written "
                                     "(exit 1 and nothing written if one is rejected).  Example: prover report "
                                     "examples/weissman-six-point.toml --param-range=-0.02,0.06 --max-smoothness 2")
    rpt.add_argument("scheme", help=SCHEME_HELP)
    _add_set(rpt)
    rpt.add_argument("--param-range", type=_typed(_param_range), metavar="LO,HI",
                     help="the open parameter interval of the report (needed when the scheme has a free parameter)")
    rpt.add_argument("--max-smoothness", type=_int_in("--max-smoothness", 0, MAX_SMOOTHNESS, "MAX_SMOOTHNESS"),
                     default=2, metavar="K", help="decide C^0, ..., C^K (default 2)")
    rpt.add_argument("--gap", type=_positive_rational("--gap"), default=Fraction(1, 1000), metavar="G",
                     help="refine each C^k answer until every undecided piece is shorter than G (default 1/1000)")
    rpt.add_argument("--max-length", type=_int_in("--max-length", 1, MAX_PRODUCT_LENGTH, "MAX_PRODUCT_LENGTH",
                                                  lambda v: f" (2^{v} products)"),
                     default=2, metavar="L", help="refute by products of length <= L (default 2; each longer word "
                                                  "costs the checker minutes for six-point schemes)")
    rpt.add_argument("--steps", type=_dgl_steps("--steps"), default=4, metavar="L",
                     help="L-step norms for L = 1..L first (default 4)")
    rpt.add_argument("--window", action="append", metavar="NAME=LO,HI",
                     help="two free parameters: the window of the C^k regions where the sum rules hold on the whole "
                          "plane (as for decide; default: decide's)")
    rpt.add_argument("--area-gap", type=_positive_rational("--area-gap"), default=None, metavar="G",
                     help="two free parameters: refine each region until the undecided area is at most G of the "
                          "window (default 1/100; reproducible, unlike a region stopped by --time-limit)")
    rpt.add_argument("--out", default="report", metavar="DIR",
                     help="directory for the report, its plots and its certificates (default: report)")
    _add_time(rpt, " (a budget for the whole run, shared between the C^k decisions)")

    fou = sub.add_parser("fourier", help="Kobbelt's Fourier criteria (K98 Theorem 7 and (18)), certified",
                         description="Certified values of Kobbelt's discrete-Fourier criterion (K98 Theorem 7) "
                                     "and the continuous criterion (18) (Daubechies, Lemma 7.1.2) for r steps: "
                                     "C^k is proved for every k below the value.  Each value is a proven lower "
                                     "bound (interval enclosures on a covering of [0, 1]), with a certified upper "
                                     "bound and a float estimate beside it; the certificate is re-verified by "
                                     "`prover check`.")
    fou.add_argument("scheme", help=SCHEME_HELP + " (parameter-free, or fixed with --set)")
    fou.add_argument("--steps", type=_int_in("--steps", 1, MAX_FOURIER_STEPS, "MAX_FOURIER_STEPS"), metavar="R",
                     help="the number r of refinement steps combined")
    fou.add_argument("--order", type=_positive_int("--order"), metavar="N",
                     help="the difference order N <= root order of λ at 1/2 (default: the root order)")
    _add_set(fou)
    fou.add_argument("--cells", type=_int_in("--cells", 1, MAX_FOURIER_CELLS, "MAX_FOURIER_CELLS"), metavar="M",
                     help="use M uniform cells (default: refine from 1024 until --tolerance is met)")
    fou.add_argument("--tolerance", type=_positive_rational("--tolerance"), default=Fraction(1, 1000), metavar="T",
                     help="target width of the certified enclosures (default 1/1000)")
    fou.add_argument("--out", default="certificates", metavar="DIR",
                     help="directory for the .json and .md certificate (default: certificates)")
    fou.add_argument("--json", action="store_true", help="print one JSON object instead of text")
    fou.add_argument("--param-range", type=_typed(_param_range), metavar="LO,HI",
                     help="prove Theorem 7 with q < 2^-K for every parameter value in [LO, HI] at once "
                          "(interval boxes, adaptive subdivision; needs --smoothness K)")
    fou.add_argument("--smoothness", type=_nonneg_int("--smoothness"), metavar="K",
                     help="with --param-range: the C^K to prove")
    fou.add_argument("--max-steps", type=_positive_int("--max-steps"), metavar="R",
                     help="with --param-range: try r = 1..R on each piece (instead of --steps)")
    _add_time(fou, " (checked between refinements of the covering; with --param-range between parameter "
                   "pieces, the rest undecided)")

    cor = sub.add_parser("corridor", help="K98 Corollary 8: is μ = λ - 1 inside the C^k corridor? (exact)",
                         description="Decide exactly whether μ(x) = λ(x) - 1 of a geometrically meaningful "
                                     "interpolatory scheme lies in Kobbelt's C^k corridor on (0, 1/4) "
                                     "(K98 §5, Corollary 8, Fig. 3): PROVED (the scheme is C^k) or REFUTED "
                                     "with a witness x where μ leaves the corridor.")
    cor.add_argument("scheme", help=SCHEME_HELP + " (parameter-free, or fixed with --set)")
    cor.add_argument("-k", type=_nonneg_int("-k"), required=True, metavar="K", help="the smoothness order k")
    cor.add_argument("-l", type=_positive_int("-l"), metavar="L",
                     help="l >= k + 1 (default k + 1, as in K98 Fig. 3); N = k + l")
    _add_set(cor)
    cor.add_argument("--plot", metavar="FILE.png", help="draw the corridor and μ (Fig. 3 style) into FILE.png")
    cor.add_argument("--json", action="store_true", help="print one JSON object instead of text")

    jsr = sub.add_parser("jsr", help="the joint spectral radius of rational matrices (TOML), certified",
                         description="Exact joint spectral radius of a finite family of rational matrices where a "
                                     "dominant product closes an invariant polytope over Q(mu) (Guglielmi-Protasov "
                                     "2013), else a certified bracket.  FILE.toml: matrices = [[[\"3/5\", \"0\"], "
                                     "[\"1/5\", \"3/5\"]], ...] (entries as in scheme files).  Example: "
                                     "prover jsr family.toml")
    jsr.add_argument("file", metavar="FILE.toml", help="the matrices (key 'matrices'; optional 'name', 'params')")
    _add_set(jsr)
    jsr.add_argument("--param-range", type=_typed(_param_range), metavar="LO,HI",
                     help="a family with one declared parameter left free: the exact JSR as a function of it on the "
                          "pieces where a curve polytope closes (rho(P(t))^(1/p), the curve shown)")
    jsr.add_argument("--max-length", type=_int_in("--max-length", 1, 16, "MAX_SEARCH_LENGTH"), default=13, metavar="K",
                     help="products searched up to length K (binary budget m^k <= 2^K; default 13)")
    jsr.add_argument("--out", default="certificates", metavar="DIR",
                     help="directory for the .json and .md certificate (default: certificates)")
    jsr.add_argument("--json", action="store_true", help="print one JSON object")
    _add_time(jsr, " (the search stops then)")

    chk = sub.add_parser("check", help="independently re-verify certificates",
                         description="Re-derive every claim of each certificate from its scheme with exact "
                                     "rationals, print a verdict per file and exit with the worst: 0 all "
                                     "accepted, 1 some rejected (naming the failed step), 2 some unreadable.")
    chk.add_argument("certificate", nargs="+", help="certificate JSON file(s)")
    chk.add_argument("--quiet", action="store_true", help="print only the verdicts")

    qry = sub.add_parser("query", help="what a region certificate says about a point (checked first)",
                         description="Check a prover-region-certificate with the independent checker, then say "
                                     "whether the point is proved (in a proved box), refuted (a refuted set "
                                     "f <= 0 holds there: rho(P) >= 1 for a product) or undecided, in exact "
                                     "rationals.  Exit 0 answered, 1 certificate rejected, 2 bad input.  "
                                     "Example: prover query certificates/corner-cutting-C0-region.json --at a=1/2,b=1/4")
    qry.add_argument("certificate", help="a prover-region-certificate JSON file")
    qry.add_argument("--at", required=True, metavar="P=X,Q=Y", help="the point, both parameters (a=1/2,b=1/4)")
    qry.add_argument("--json", action="store_true",
                     help='print {"verdict": "proved"|"refuted"|"undecided", "condition": ..., ...}')

    ren = sub.add_parser("render", help="render a certificate as Markdown and/or LaTeX (checked first)",
                         description="Check a certificate with the independent checker and, if it is accepted, "
                                     "write its Markdown and/or LaTeX rendering (beside the JSON file unless "
                                     "--out is given). Exit 0 rendered, 1 rejected (nothing written), "
                                     "2 unreadable input.")
    ren.add_argument("certificate", help="certificate JSON file")
    ren.add_argument("--format", choices=["md", "tex", "both"], default=None,
                     help="which documents (default: both, or those the certificate's format has)")
    ren.add_argument("--out", metavar="DIR", help="directory for the documents (default: the certificate's)")

    rep = sub.add_parser("reproduce", help="reproduce a paper's published claims (certificates + report)",
                         description="Run every command of the paper's published-claims registry, write the "
                                     "certificates under OUT/certificates/PAPER/ and the side-by-side report "
                                     "OUT/reports/PAPER.md (.tex, figures). Exit 1 if a result differs from "
                                     "the registry.")
    rep.add_argument("paper", choices=["dgl88", "k98", "beyond", "hids02"],
                     help="the paper: dgl88 (Dyn, Gregory & Levin 1988), k98 (Kobbelt 1998), beyond (later results: "
                          "exact ranges, Hölder regularity) or hids02 (the ternary 4-point family, Hassan, "
                          "Ivrissimtzis, Dodgson & Sabin 2002)")
    rep.add_argument("--out", default=".", metavar="DIR", help="root for certificates/ and reports/ (default .)")
    _add_time(rep, " (checked between claims; the report is written only by a complete run)")
    _add_explore_parsers(sub)
    return p


def _add_explore_parsers(sub) -> None:
    """``sweep``, ``bracket`` and ``refine`` (prover/workflows/sweep.py, bracket.py, refine.py)."""
    sw = sub.add_parser("sweep", help="certified regions for a range of L (and t), their union, refuted and gap",
                        description="For every difference order t and step count L of the ranges, the exact "
                                    "certified C^K region (one `certify --steps L --diff t` each, certificates "
                                    "written under --out), the running union over L, the refuted region and the "
                                    "undecided gap, as a Markdown table (or --json).  With --numeric: float norms "
                                    "and a regularity bracket on a grid instead (numerical, not a proof; no "
                                    "certificate).")
    sw.add_argument("scheme", help=SCHEME_HELP)
    sw.add_argument("--smoothness", type=_nonneg_int("--smoothness"), required=True, metavar="K",
                    help="the smoothness K of C^K (0 = convergence)")
    sw.add_argument("--steps", required=True, metavar="A..B", help="the step counts L = A..B (e.g. 1..4)")
    sw.add_argument("--diff", metavar="T1..T2", help="difference orders t = T1..T2 (default: every available t)")
    _add_set(sw)
    sw.add_argument("--param-range", type=_typed(_param_range), metavar="LO,HI",
                    help="restrict to the open interval (LO, HI)")
    sw.add_argument("--plot", metavar="FILE.png",
                    help="draw ‖L-step‖∞^(1/L) against the parameter with the certified/refuted regions")
    sw.add_argument("--out", default="certificates", metavar="DIR",
                    help="directory for the rows' certificates (default: certificates)")
    sw.add_argument("--json", action="store_true", help="print a JSON list of rows instead of the table")
    sw.add_argument("--jobs", type=_jobs, default=1, metavar="N", help=JOBS_HELP + " (exact rows only)")
    _add_time(sw, " (checked between rows; the rows not run are listed)")
    sw.add_argument("--numeric", action="store_true",
                    help="float norms on a grid (L up to 20 in seconds) and the bracket of the joint spectral "
                         "radius of ΔD^K S: numerical, not a proof, no certificate")
    sw.add_argument("--points", type=_int_in("--points", 1, MAX_GRID_POINTS, "MAX_GRID_POINTS"), default=101,
                    metavar="N", help="grid points for --numeric (default 101)")
    sw.add_argument("--length", type=_int_in("--length", 1, MAX_PRODUCT_LENGTH, "MAX_PRODUCT_LENGTH",
                                             lambda v: f" (2^{v} products per grid point)"),
                    default=10, metavar="ℓ",
                    help="longest product of control matrices for the ρ lower bound (--numeric; default 10)")

    br = sub.add_parser("bracket", help="numerical bracket of the Hölder regularity (not a proof)",
                        description="For ΔD^K S: lower bound max ρ(P)^(1/ℓ) over products of its control-point "
                                    "matrices (ℓ <= --length), upper bound min_L ‖(ΔD^K S)^L‖∞^(1/L) (L <= --steps), "
                                    "hence the Hölder exponent K - log2 ρ in a bracket, on a parameter grid. "
                                    "Numerical, not a proof; nothing enters a certificate.  The bracket of ΔD^K S "
                                    "never exceeds K + 1 (its eigenvalue 1/2); the output says when it reaches it.")
    br.add_argument("scheme", help=SCHEME_HELP)
    br.add_argument("--smoothness", type=_nonneg_int("--smoothness"), metavar="K",
                    help="use ΔD^K S (default: the largest K with (1+z)^(K+1) dividing the symbol identically)")
    _add_set(br)
    br.add_argument("--param-range", type=_typed(_param_range), metavar="LO,HI",
                    help="the parameter window (default: around the exact pieces)")
    br.add_argument("--points", type=_int_in("--points", 1, MAX_GRID_POINTS, "MAX_GRID_POINTS"), default=101,
                    metavar="N", help="grid points (default 101)")
    br.add_argument("--steps", type=_int_in("--steps", 1, MAX_NUMERIC_STEPS, "MAX_NUMERIC_STEPS", _cascade_cost),
                    default=None,
                    metavar="L", help="largest L of the norm upper bound (default 16; for an m-ary scheme the "
                                      "largest L with m^L <= 2^16)")
    br.add_argument("--length", type=_int_in("--length", 1, MAX_PRODUCT_LENGTH, "MAX_PRODUCT_LENGTH",
                                             lambda v: f" (2^{v} products per grid point)"),
                    default=10, metavar="ℓ", help="longest product for the ρ lower bound (default 10)")
    br.add_argument("--plot", metavar="FILE.png", help="draw the bracket against the parameter")
    br.add_argument("--json", action="store_true", help="print one JSON object instead of the table")
    br.add_argument("--quiet", action="store_true", help=QUIET_HELP)

    rf = sub.add_parser("refine", help="refine a polygon with the scheme and draw it (K98 Fig. 1 style)",
                        description="Apply the scheme's rules (DGL88 (2.1)) --levels times to an open or closed "
                                    "polygon and draw the initial polygon, the refined polygons and the limit "
                                    "curve.  FILE: JSON list of [x, y] pairs, or text with one 'x y' (or 'x, y') "
                                    "per line, '#' comments.  Floating point, a picture; a warning says when the "
                                    "scheme is proved not to converge at the value.")
    rf.add_argument("scheme", help=SCHEME_HELP + " (parameter-free, or fixed with --set)")
    _add_set(rf)
    src = rf.add_mutually_exclusive_group(required=True)
    src.add_argument("--polygon", metavar="FILE", help="the initial polygon (JSON or text, see above)")
    src.add_argument("--demo", action="store_true", help="use a built-in 8-point polygon")
    rf.add_argument("--levels", type=_int_in("--levels", 1, MAX_REFINE_LEVELS, "MAX_REFINE_LEVELS",
                                             lambda v: f" (n·2^{v} points per polygon)"),
                    required=True, metavar="K", help="refinement levels drawn (the limit curve uses max(K, 8))")
    rf.add_argument("--closed", action="store_true", help="treat the polygon as closed (periodic)")
    rf.add_argument("--plot", metavar="FILE.png", help="draw the polygons and the limit curve")
    rf.add_argument("--json", action="store_true", help="print the polygons as JSON")


def join_negative_values(argv: list[str]) -> list[str]:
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
