"""Hardening the user side: limits of options, safe file names, all-or-nothing writes,
multi-file check, look-alike and reserved names, an ASCII terminal, time limits, and
the faults a new user hit (sweep plot, integrate --toml, refine at a refuted value,
bracket ceiling, clean grid values)."""

import json
import os

import pytest

from cli_helpers import run_cli, run_cli_subprocess
from prover.check import check_file
from prover.check.limits import MAX_STEPS

SIX_POINT = """\
# Weissman's 6-point family: odd rule th(p_{i-2} + p_{i+3}) - (1/16 + 3 th)(p_{i-1} + p_{i+2})
# + (9/16 + 2 th)(p_i + p_{i+1}), even rule p_i
name = "six-point"
params = ["th"]
even = ["0", "0", "1", "0", "0", "0"]
odd = ["th", "-(1/16 + 3*th)", "9/16 + 2*th", "9/16 + 2*th", "-(1/16 + 3*th)", "th"]
"""


def one_line_error(code, out, err, needle):
    lines = err.strip().splitlines()
    assert code == 2 and out == "" and len(lines) == 1 and needle in lines[0] and "Traceback" not in err, err


# -- 3. limits: one line, exit 2, nothing run or written ------------------------------

@pytest.mark.parametrize("option, value, needle", [
    ("--steps", "30", "2^30 = 1073741824 rows, about 4 TB; the largest allowed is 20 (MAX_STEPS"),
    ("--steps", "1000000", "2^1000000 rows"),
    ("--steps", "99999999999999999999", "the largest allowed is 20"),
    ("--max-steps", "30", "--max-steps 30: the 30-step operator has 2^30"),
])
def test_certify_steps_are_capped_with_their_cost(option, value, needle, tmp_path):
    out_dir = tmp_path / "o"
    one_line_error(*run_cli(["certify", "four-point", "--smoothness", "0", option, value, "--out", out_dir]), needle)
    assert not out_dir.exists()
    assert MAX_STEPS == 20  # the checker refuses L > 20 too (prover/check/limits.py)


@pytest.mark.parametrize("argv, needle", [
    (["sweep", "four-point", "--smoothness", "0", "--steps", "1..30"], "the largest allowed is 20"),
    (["sweep", "four-point", "--smoothness", "0", "--steps", "1..40", "--numeric"], "MAX_NUMERIC_STEPS"),
    (["sweep", "four-point", "--smoothness", "0", "--steps", "1..3", "--numeric", "--points", "1000000"],
     "--points 1000000: too large; the largest allowed is 10001 (MAX_GRID_POINTS)"),
    (["bracket", "four-point", "--length", "30"], "(2^30 products per grid point); the largest allowed is 16"),
    (["refine", "four-point", "--set", "w=1/16", "--demo", "--levels", "40"], "MAX_REFINE_LEVELS"),
    (["fourier", "dd-4", "--steps", "1000"], "MAX_FOURIER_STEPS"),
    (["fourier", "dd-4", "--steps", "1", "--cells", "99999999999"], "MAX_FOURIER_CELLS"),
    (["fourier", "k98-implicit", "--smoothness", "1", "--param-range=0,1/5", "--max-steps", "100"],
     "MAX_RANGE_STEPS"),
    (["certify", "four-point", "--smoothness", "0", "--steps", "1", "--param-range=-1e999999,1"], "exponent"),
    (["certify", "four-point", "--smoothness", "0", "--steps", "1", "--param-range", "0," + "7" * 5000],
     "too many digits"),
    (["fourier", "dd-4", "--steps", "1", "--tolerance", "1e-99999"], "exponent"),
    (["certify", "four-point", "--smoothness", "0", "--steps", "1", "--time-limit", "-1"], "positive"),
    (["certify", "four-point", "--smoothness", "0", "--steps", "1", "--time-limit", "nan"], "positive"),
])
def test_other_limits(argv, needle, tmp_path):
    one_line_error(*run_cli(argv + ["--out", tmp_path / "o"] if argv[0] in ("certify", "sweep", "fourier")
                            else argv), needle)
    assert not (tmp_path / "o").exists()


def test_toml_nested_500_deep_and_set_past_the_degree_limit(tmp_path):
    deep = tmp_path / "deep.toml"
    deep.write_text('name = "x"\nparams = []\neven = ' + "[" * 500 + "]" * 500 + '\nodd = ["1"]\n')
    one_line_error(*run_cli(["show", deep]), "nested too deeply")
    big = tmp_path / "big.toml"
    big.write_text('name = "x"\nparams = ["a", "b"]\neven = ["0", "1", "0"]\nodd = ["a^64", "1-a^64", "0"]\n')
    one_line_error(*run_cli(["certify", big, "--set", "a=b^64", "--smoothness", "0", "--steps", "1",
                             "--out", tmp_path / "o"]), "degree up to 4096, above the limit 64")
    assert not (tmp_path / "o").exists()


# -- 4. files: safe names, all or nothing --------------------------------------------

def test_a_scheme_name_cannot_escape_out(tmp_path):
    f = tmp_path / "evil.toml"
    f.write_text('name = "../../escaped"\neven = ["0", "1", "0", "0"]\nodd = ["-1/16", "9/16", "9/16", "-1/16"]\n')
    out = tmp_path / "a" / "b" / "out"
    code, text, _ = run_cli(["fourier", f, "--steps", "1", "--cells", "256", "--out", out, "--json"])
    assert code == 0
    path = json.loads(text)["certificate"]
    assert os.path.dirname(path) == str(out) and os.path.basename(path) == "escaped-fourier-N4-r1.json"
    assert sorted(os.listdir(tmp_path)) == ["a", "evil.toml"] and sorted(os.listdir(tmp_path / "a")) == ["b"]
    code, text, _ = run_cli(["certify", f, "--smoothness", "0", "--steps", "1", "--out", out, "--json"])
    assert code == 0 and os.path.dirname(json.loads(text)["certificate"]) == str(out)


def test_a_failing_tex_render_leaves_nothing(tmp_path, monkeypatch):
    import prover.workflows.certify as wf

    def broken(cert):
        raise RuntimeError("simulated failure while rendering the .md/.tex")

    monkeypatch.setattr(wf, "render_documents", broken)
    out = tmp_path / "new" / "out"
    with pytest.raises(RuntimeError, match="simulated"):
        run_cli(["certify", "four-point", "--smoothness", "0", "--steps", "1", "--out", out])
    assert not (tmp_path / "new").exists()  # no .json, no .md, no temporary file, no directory


def test_a_failing_tex_write_leaves_nothing(tmp_path):
    out = tmp_path / "out"
    (out / "four-point-C0-L1.tex").mkdir(parents=True)  # the .tex cannot be written
    code, text, err = run_cli(["certify", "four-point", "--smoothness", "0", "--steps", "1", "--out", out])
    assert code == 2 and "cannot write the certificate" in err and len(err.strip().splitlines()) == 1
    assert os.listdir(out) == ["four-point-C0-L1.tex"]


def test_check_every_file_worst_code(tmp_path):
    code, text, _ = run_cli(["certify", "four-point", "--smoothness", "0", "--steps", "1", "--out", tmp_path,
                             "--json"])
    good = json.loads(text)["certificate"]
    cert = json.loads(open(good).read())
    cert["claim"]["region"][0]["upper"]["isolating"] = ["1/3", "1/3"]
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(cert))
    junk = tmp_path / "junk.json"
    junk.write_text("not json")
    code, out, err = run_cli(["check", good, bad, junk, good, "--quiet"])
    assert code == 2  # the worst: unreadable
    assert out.splitlines() == [f"{good}: ACCEPTED", out.splitlines()[1], f"{junk}: UNREADABLE", f"{good}: ACCEPTED"]
    assert out.splitlines()[1].startswith(f"{bad}: REJECTED: ")
    assert len(err.strip().splitlines()) == 1 and "junk.json" in err
    assert run_cli(["check", good, bad, "--quiet"])[0] == 1
    assert run_cli(["check", good, good, "--quiet"])[0] == 0


# -- 5. text: look-alikes, reserved names, an ASCII terminal ------------------------------

def test_look_alike_and_reserved_names(tmp_path):
    f = tmp_path / "wide.toml"
    f.write_text('name = "wide"\nparams = ["ｗ"]\neven = ["0", "1", "0", "0"]\nodd = ["-ｗ", "1/2+w", "1/2+ｗ", "-w"]\n')
    code, out, _ = run_cli(["certify", f, "--smoothness", "0", "--steps", "1", "--out", tmp_path / "o"])
    assert code == 0 and "proved: -1/4 < w < 1/4" in out  # DGL88 §5.3: |w| < 1/4 at L = 1
    for name, needle in (("t", "'t' is reserved"), ("x", "'x' is reserved"), ("lam", "'lam' is reserved"),
                         ("w_j", "indexed symbol")):
        g = tmp_path / f"{name}.toml"
        g.write_text(f'name = "r"\nparams = ["{name}"]\neven = ["1", "0"]\nodd = ["1/2", "1/2"]\n')
        one_line_error(*run_cli(["show", g]), needle)


@pytest.mark.slow
def test_ascii_terminal(tmp_path):
    env = {"PYTHONIOENCODING": "ascii"}
    code, out, err = run_cli_subprocess(["certify", "four-point", "--smoothness", "0", "--steps", "2",
                                         "--out", tmp_path], env=env)
    assert code == 0 and err == "" and out.isascii()
    assert "proved: -3/8 < w < (-1 + sqrt(17))/8" in out and "~ (-0.375" in out  # DGL88 (5.18)
    code, out, _ = run_cli_subprocess(["fourier", "dd-4", "--steps", "1", "--out", tmp_path], env=env)
    assert code == 0 and out.isascii() and "lam" in out
    code, out, err = run_cli_subprocess(["check", tmp_path / "dd-4-fourier-N4-r1.json",
                                         tmp_path / "four-point-C0-L2.json"], env=env)
    assert code == 0 and out.isascii() and out.count("ACCEPTED") == 2, (out, err)


# -- 6. long runs: --time-limit --------------------------------------------------------

def test_certify_time_limit_claims_what_it_completed(tmp_path):
    code, text, _ = run_cli(["certify", "four-point", "--smoothness", "0", "--max-steps", "16", "--time-limit",
                             "0.01", "--out", tmp_path, "--json"])
    obj = json.loads(text)
    assert code == 0 and obj["stopped"].startswith("the time limit of 0.01 s was reached")
    claim = json.loads(open(obj["certificate"]).read())["claim"]
    assert obj["undecided"] and claim["max_steps"] and claim["steps"] < 16  # only the step counts completed
    lines = check_file(obj["certificate"])
    assert any(line.startswith("claim C^0") for line in lines)
    code, text, _ = run_cli(["certify", "four-point", "--smoothness", "0", "--steps", "3", "--time-limit",
                             "0.001", "--out", tmp_path])
    assert code == 0 and "stopped early: the time limit of 0.001 s was reached; proved with L = 3, t = 1 only" in text
    assert "undecided: " in text and run_cli(["check", tmp_path / "four-point-C0-L3-t1.json", "--quiet"])[0] == 0


def test_fourier_range_time_limit(tmp_path):
    # the run that printed nothing for ten minutes: the Weissman family, C^1, r <= 6
    f = tmp_path / "six.toml"
    f.write_text(SIX_POINT)
    code, text, err = run_cli(["fourier", f, "--smoothness", "1", "--param-range=-0.05,0.1", "--max-steps", "6",
                               "--time-limit", "3", "--out", tmp_path, "--json"])
    obj = json.loads(text)
    assert code == 0 and obj["stopped"].endswith("the pieces not attempted are undecided")
    assert obj["undecided"] and obj["certificate"]
    assert any(line.startswith("claim C^1") for line in check_file(obj["certificate"]))


def test_sweep_time_limit_lists_the_rows_not_run(tmp_path):
    code, out, _ = run_cli(["sweep", "four-point", "--smoothness", "0", "--steps", "1..12", "--time-limit", "0.01",
                            "--out", tmp_path])
    assert code == 0 and "stopped early: the time limit of 0.01 s was reached; not run (undecided): " in out
    assert "(t = 2, L = 12)" in out


# -- 7. faults a new user hit ----------------------------------------------------------

def test_sweep_plot_with_isolated_rows_and_points_in_the_union(tmp_path):
    png = tmp_path / "s.png"
    code, out, err = run_cli(["sweep", "four-point", "--smoothness", "1", "--steps", "1..3", "--plot", png,
                              "--out", tmp_path])
    assert code == 0 and png.stat().st_size > 10_000
    row = next(line for line in out.splitlines() if line.startswith("| 1 | 1 |"))
    # C^1 at L = 1: nothing by t = 1, but w = 1/16 by t = 2 (DGL88 §5.3): the union holds it
    assert row.split(" | ")[4] == "w = 1/16"
    code, text, _ = run_cli(["sweep", "four-point", "--smoothness", "1", "--steps", "1", "--out", tmp_path, "--json"])
    (row,) = [r for r in json.loads(text) if r["t"] == 1]
    assert [p["isolating"] for p in row["union_all_t_points"]] == [["1/16", "1/16"]]


def test_integrate_toml_round_trip(tmp_path):
    code, toml, _ = run_cli(["integrate", "four-point", "--toml"])
    assert code == 0
    f = tmp_path / "i.toml"
    f.write_text(toml)
    code, out, _ = run_cli(["certify", f, "--smoothness", "1", "--steps", "2", "--out", tmp_path])
    # ∫(4-point) is C^1 where the 4-point scheme is C^0 (DGL88 Theorem 4.1, (5.20)): DGL88 (5.18) at L = 2
    assert code == 0 and "proved: -3/8 < w < (-1 + sqrt(17))/8" in out
    _, direct, _ = run_cli(["certify", "integrated-four-point", "--smoothness", "1", "--steps", "2",
                            "--out", tmp_path / "d"])
    assert out.splitlines()[1:4] == direct.splitlines()[1:4]


def test_refine_warns_at_a_refuted_value(tmp_path):
    code, out, err = run_cli(["refine", "four-point", "--set", "w=3/5", "--demo", "--levels", "2"])
    # w = 3/5 >= 1/2: the spectral condition fails (DGL88 (5.16)), no limit curve
    assert code == 0 and "warning: four-point at w = 3/5 does not converge" in out
    assert err.startswith("prover: warning: four-point at w = 3/5") and "Corollary 3.3" in err
    code, out, err = run_cli(["refine", "four-point", "--set", "w=1/16", "--demo", "--levels", "2"])
    assert code == 0 and "warning" not in out + err


def test_bracket_says_when_it_sits_at_the_ceiling():
    code, out, _ = run_cli(["bracket", "four-point", "--set", "w=1/16", "--smoothness", "1", "--steps", "12"])
    assert code == 0 and "note: the upper end reaches K + 1 = 2 at every grid point" in out
    assert "use --smoothness 2" in out
    code, out, _ = run_cli(["bracket", "four-point", "--set", "w=1/16", "--smoothness", "3", "--steps", "12"])
    # K = 3 at w = 1/16: [2, 2], the Hölder exponent 2 (README), below the ceiling 4
    assert code == 0 and "note:" not in out


def test_grid_values_are_clean():
    code, out, _ = run_cli(["bracket", "four-point", "--points", "101", "--steps", "4", "--length", "4"])
    assert code == 0 and "e-1" not in out and "| 0 |" in out
    code, text, _ = run_cli(["bracket", "four-point", "--points", "11", "--steps", "4", "--length", "4",
                             "--param-range=-1/2,1/2", "--json"])
    assert json.loads(text)["grid"] == [-0.5, -0.4, -0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3, 0.4, 0.5]


def test_an_undecided_fourier_run_is_an_answer(tmp_path):
    # den = 1 + cos 4πx vanishes at x = 1/4: the denominator is never certified nonzero
    f = tmp_path / "sing.toml"
    f.write_text('name = "sing"\nimplicit = ["1/2", "-1", "1", "-1", "1/2"]\nimplicit_offset = -2\n')
    code, out, err = run_cli(["fourier", f, "--steps", "1", "--cells", "64", "--out", tmp_path / "o"])
    assert code == 0 and err == "" and "undecided: the denominator" in out
    assert not (tmp_path / "o").exists()


def test_reproduce_time_limit_writes_no_report(tmp_path):
    code, out, _ = run_cli(["reproduce", "dgl88", "--out", tmp_path, "--time-limit", "0.01"])
    assert code == 0 and out.startswith("D1   reproduced") and "D12  not run (time limit)\n" in out
    assert "the report is not written" in out and not (tmp_path / "reports").exists()


def test_no_workflow_imports_the_command_line():
    # the seam: prover/workflows/ takes typed options, never argparse objects or prover.cli
    import ast
    import pathlib

    root = pathlib.Path(__file__).resolve().parent.parent / "prover" / "workflows"
    for path in root.glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            names = ([a.name for a in node.names] if isinstance(node, ast.Import) else
                     [node.module or ""] if isinstance(node, ast.ImportFrom) else [])
            assert not any(n.startswith("prover.cli") or n == "argparse" for n in names), (path.name, names)


def test_fourier_time_limit_keeps_the_last_covering(tmp_path):
    # K98 Table 1, k = 4, r = 20: the adaptive covering stops after its first 1024 cells
    code, text, _ = run_cli(["fourier", "dd-8", "--steps", "20", "--time-limit", "0.001", "--out", tmp_path, "--json"])
    obj = json.loads(text)
    assert code == 0 and "certified on 1024 cells" in obj["stopped"]
    assert check_file(obj["certificate"])
