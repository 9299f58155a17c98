"""Checker work bounded by bits and by file size (issue 16, item 4).

Three small crafted certificates once made ``prover check`` run for hours; each is now
rejected naming the limit of prover/check/limits.py it breaks, and the prover refuses
to produce the same (exit 2, one line naming the limit).  The subprocess timeout is
only a hang guard (no wall-clock assertion; timings belong in bench/).

1. a properties certificate whose vertex parameter is ``t = 1/p``, ``p = 1000000000039``:
   the binary period of ``t`` has ``ord_p(2)`` digits (MAX_EXPANSION_DIGITS);
2. a six-point certificate with ``θ^50`` coefficients: the spectral item's critical
   polynomials need 8101 Sylvester determinants of ~200k-bit values (MAX_MATRIX_WORK
   counts 64-bit words; checked before the matrices and before any evaluation);
3. a regularity certificate for ``10-ary-bspline-64`` with the 576 unit vectors as
   vertices: 5760 pairs of order 576, work m N^3 against a file of m N^2 (MAX_POLYTOPE_WORK).
"""

import json
import subprocess
import sys
from fractions import Fraction

import pytest

from prover.algebra.stencils import base_expansion
from prover.certificates.common import generator_info, scheme_json
from prover.certificates.dgl import build_certificate, dumps
from prover.certificates.properties import properties_certificate
from prover.certificates.regularity import FORMAT as REG_FORMAT, THEOREM, VERSION as REG_VERSION
from prover.check import check_certificate
from prover.check.limits import MAX_EXPANSION_DIGITS
from prover.check.properties import binary_expansion
from prover.errors import CheckFailure, InputError
from prover.input.spec import load_scheme
from prover.methods.dgl.smoothness import analyse_smoothness
from tests.cli_helpers import run_cli_subprocess

HANG_GUARD = 120  # seconds: a hang fails the test instead of stalling the suite

P = 1000000000039  # prime; ord_P(2) is about 5·10^11
# α(z) = (1+z)^2 ((1 - c) + c z)/2 with c = 1/P: α(1) = 2, (1+z)^2 | α, τ = α'(1)/2 = -1 + 1/P... so the
# vertex v = 1 has t = v + τ = 1/P (DGL88 Theorem 3.3: the stencil needs the digits of t)
TP_TOML = f"""name = "tp"
even = ["(1 + 1/{P})/2", "(1 - 1/{P})/2"]
odd = ["1/{2 * P}", "(2 - 1/{P})/2"]
"""
T3_TOML = """name = "t3"
even = ["(1 + 1/3)/2", "(1 - 1/3)/2"]
odd = ["1/6", "(2 - 1/3)/2"]
"""
SIX50_TOML = """name = "six50"
params = ["theta"]
even = ["0", "0", "1", "0", "0", "0"]
odd = ["theta^50", "-(1/16 + 3*theta^50)", "9/16 + 2*theta^50", "9/16 + 2*theta^50", "-(1/16 + 3*theta^50)", "theta^50"]
"""


def _check(path):
    p = subprocess.run([sys.executable, "-m", "prover", "check", "--quiet", str(path)], capture_output=True,
                       text=True, timeout=HANG_GUARD)
    return p.returncode, p.stdout, p.stderr


def _write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return path


# -- 1. periodic expansions -----------------------------------------------------------

def test_expansions_of_short_periods_are_exact():
    # 1/3 = 0.(01) in binary, 5/12 = 0.01(10); 1/7 = 0.(001)
    assert binary_expansion(Fraction(1, 3)) == ([], [0, 1])
    assert binary_expansion(Fraction(5, 12)) == ([0, 1], [1, 0])
    assert base_expansion(Fraction(1, 7), 2) == ([], [0, 0, 1])
    assert base_expansion(Fraction(1, 2), 2) == ([1], [0])


def test_long_periods_are_refused_on_both_sides():
    with pytest.raises(CheckFailure, match="MAX_EXPANSION_DIGITS"):
        binary_expansion(Fraction(1, P))
    with pytest.raises(InputError, match="MAX_EXPANSION_DIGITS"):
        base_expansion(Fraction(1, P), 2)
    # the limit is exact: 2^-(MAX - 1) has MAX digits (MAX - 1 of prefix, period [0]), 2^-MAX one more
    assert len(sum(binary_expansion(Fraction(1, 2 ** (MAX_EXPANSION_DIGITS - 1))), [])) == MAX_EXPANSION_DIGITS
    with pytest.raises(CheckFailure, match="MAX_EXPANSION_DIGITS"):
        binary_expansion(Fraction(1, 2 ** MAX_EXPANSION_DIGITS))


def test_properties_certificate_with_t_1_over_p_is_rejected(tmp_path):
    tp, t3 = load_scheme(str(_write(tmp_path, "tp.toml", TP_TOML))), load_scheme(str(_write(tmp_path, "t3.toml", T3_TOML)))
    from prover.certificates.properties import scheme_stencils
    stencil = properties_certificate(t3, stencils=scheme_stencils(t3))["claim"]["stencils"][0]
    assert (stencil["point"], stencil["period"]) == ("1/3", [0, 1])  # the same family at c = 1/3: t = 1/3
    cert = properties_certificate(tp, stencils=[])  # everything but the stencil is right
    stencil.update(shift=f"-{P - 1}/{P}", point=f"1/{P}")
    cert["claim"]["stencils"] = [stencil]
    path = _write(tmp_path, "tp.json", json.dumps(cert))
    assert path.stat().st_size < 2000
    code, out, err = _check(path)
    assert code == 1 and err == ""
    assert "REJECTED: claim.stencils[0].point" in out and "MAX_EXPANSION_DIGITS = 256" in out


def test_the_prover_refuses_the_stencil(tmp_path):
    path = _write(tmp_path, "tp.toml", TP_TOML)
    code, out, err = run_cli_subprocess(["limit", path], timeout=HANG_GUARD)
    assert code == 2 and "MAX_EXPANSION_DIGITS" in err and "Traceback" not in err and len(err.splitlines()) == 1


# -- 2. bit sizes in the matrix work ------------------------------------------------------

@pytest.fixture(scope="module")
def six50(tmp_path_factory):
    """The certificate the prover's search would build for C^0 of the six-point rules with θ
    replaced by θ^50 (its refusal switched off): 4 contractivity items and one spectral item."""
    path = tmp_path_factory.mktemp("six50") / "six50.toml"
    path.write_text(SIX50_TOML)
    spec = load_scheme(str(path))
    with pytest.MonkeyPatch.context() as mp:  # the prover refuses it (test below): build it anyway
        mp.setattr("prover.methods.dgl.spectral.refuse_critical", lambda *a: None)
        cert = build_certificate(spec, analyse_smoothness(spec.scheme, 0, 1))
    return path, json.loads(dumps(cert))


def test_six_point_theta_50_is_rejected_by_bits(six50, tmp_path):
    _, cert = six50
    assert [e["kind"] for e in cert["evidence"]].count("spectral") == 1
    code, out, err = _check(_write(tmp_path, "six50.json", json.dumps(cert)))
    assert code == 1 and err == ""
    # 2 n^2 d + 1 = 2 * 81 * 50 + 1 evaluations of the 18 x 18 Sylvester determinant (n = 9, DGL88 Cor. 3.3)
    assert "(spectral l=0): 8101 evaluations of a 18x18 determinant" in out and "MAX_MATRIX_WORK" in out


def test_breakpoints_beyond_the_root_count_are_rejected_before_the_work():
    # the four-point scheme's C_0, C_1 of ΔS (DGL88 (3.24)) are 5 x 5 of degree 1 in w: chi(±1) have
    # degree <= 5 and Res(chi, λ^5 chi(1/λ)) degree <= 2 * 25, so at most 2 * (5 + 5 + 50) = 120 breakpoints
    four = load_scheme("four-point")
    cert = json.loads(dumps(build_certificate(four, analyse_smoothness(four.scheme, 0, 1))))
    sp = next(e for e in cert["evidence"] if e["kind"] == "spectral")
    sp["breakpoints"] = sp["breakpoints"] * 100
    with pytest.raises(CheckFailure, match="breakpoints: more than the 120 roots the critical polynomials can have"):
        check_certificate(cert)


def test_the_prover_refuses_the_spectral_work(six50):
    path, _ = six50
    code, out, err = run_cli_subprocess(["certify", path, "--smoothness", "1", "--steps", "1", "--out",
                                         path.parent / "out"], timeout=HANG_GUARD)
    assert code == 2 and "MAX_MATRIX_WORK" in err and "Traceback" not in err
    assert not (path.parent / "out").exists()  # nothing written


# -- 3. polytope work against file size ------------------------------------------------------

def _identity_polytope_certificate():
    spec = load_scheme("10-ary-bspline-64")
    N, m = 576, 10  # ΔS of the 10-ary B-spline of degree 64: 10 matrices of order 576
    V = [["1" if k == j else "0" for k in range(N)] for j in range(N)]
    pairs = [{"matrix": i, "vertex": j, "bases": [list(range(N))], "bernstein": None} for i in range(m) for j in range(N)]
    piece = {"lower_end": None, "upper_end": None, "value": None, "smoothness": 0, "lower": "1.000000",
             "upper": None}
    return {"format": REG_FORMAT, "version": REG_VERSION, "scheme": dict(scheme_json(spec), arity=m),
            "claim": {"smoothness": 0, "theorem": THEOREM, "interpolatory": False, "param_range": None,
                      "pieces": [piece]},
            "evidence": [{"kind": "holder-polytope", "piece": 0, "lambda": "1/10", "vertices": V, "pairs": pairs}],
            "notes": [], "generator": generator_info()}


def test_identity_vertices_of_order_576_are_rejected_unread(tmp_path):
    path = tmp_path / "reg.json"
    path.write_text(json.dumps(_identity_polytope_certificate(), separators=(",", ":")))
    code, out, err = _check(path)
    assert code == 1 and err == ""
    # (576^2 + 16) x (576 vertices + 5760 pairs + 5760 bases) x 1 (no product: no upper end)
    assert f"the work of the polytopes and products {(576**2 + 16) * (576 + 2 * 5760)}" in out
    assert "MAX_POLYTOPE_WORK" in out


def test_the_prover_refuses_the_polytope_work(tmp_path):
    code, out, err = run_cli_subprocess(["regularity", "10-ary-bspline-64", "--smoothness", "0", "--out", tmp_path / "o"],
                                        timeout=HANG_GUARD)
    assert code == 2 and "MAX_POLYTOPE_WORK" in err and "order 576" in err
    assert not (tmp_path / "o").exists()
