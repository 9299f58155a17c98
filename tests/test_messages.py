"""Messages, help and docs a user reads (issue 17, "Inconsistent docs and messages"):
each names the real option, limit or file."""

from __future__ import annotations

import re
import sys
import types
from pathlib import Path

import pytest

import prover.cli
from prover.check.limits import MAX_STEPS
from tests.cli_helpers import run_cli

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.parametrize("args, message", [
    (["decide", "four-point", "--smoothness", "1", "--gap", "-1"], "--gap must be positive or 0 (exact)"),
    (["report", "four-point", "--gap", "0"], "--gap must be positive"),
    (["regularity", "dd-4", "--tolerance", "0"], "--tolerance must be positive"),
])
def test_positive_options_name_themselves(args, message):
    code, out, err = run_cli(args)
    assert code == 2 and out == ""
    assert message in err and err.count("\n") == 1


@pytest.mark.parametrize("args, message", [
    (["certify", "four-point", "--smothness", "1", "--steps", "2"],
     "unknown option --smothness (did you mean --smoothness?)"),
    (["report", "four-point", "--max-smothness", "1"], "unknown option --max-smothness (did you mean --max-smoothness?)"),
    (["--verison"], "unknown option --verison (did you mean --version?)"),
    (["certify", "four-point", "--smoothness", "1", "--steps", "2", "--zzzzzz"], "unknown option --zzzzzz"),
])
def test_unknown_option_suggests_the_closest(args, message):
    code, out, err = run_cli(args)
    assert code == 2 and out == ""
    assert err.strip() == f"prover: error: {message}"


def test_abbreviations_and_negative_values_still_parse(tmp_path):
    # argparse's unique prefixes stay accepted; a negative --param-range value is not an option
    code, out, err = run_cli(["certify", "four-point", "--smooth", "0", "--steps", "1",
                              "--param-range", "-1/10,1/5", "--out", tmp_path, "--quiet"])
    assert code == 0, err


def test_rule_sums_hint_at_a_typo(tmp_path):
    # DGL88 (2.21): each rule sums to 1; the odd rule here sums to 17/16 (9/16 typed as 10/16)
    f = tmp_path / "typo.toml"
    f.write_text('name = "typo"\neven = ["0", "1", "0", "0"]\nodd = ["-1/16", "9/16", "10/16", "-1/16"]\n')
    for cmd in (["certify", f, "--smoothness", "0", "--steps", "2"], ["decide", f, "--smoothness", "0"]):
        code, out, err = run_cli([*cmd, "--out", tmp_path, "--quiet"])
        assert code == 0, err
        assert "verdict: refuted (consistency fails" in out
        assert "hint: the rules sum to 1 and 17/16 (each must be 1, DGL88 (2.21)): likely a typo" in out
        assert "proved: not proved" not in out


# Ctrl-C while ``import prover`` itself runs (before any entry point) needs prover/__init__.py to
# import nothing heavy (the lazy-import work of issue 17 item 6); the entry point covers the rest.
def test_ctrl_c_while_importing_is_one_line(monkeypatch, capsys):
    # the entry point catches KeyboardInterrupt around the import of the command modules
    class Interrupting(types.ModuleType):
        def __getattr__(self, name):
            if name == "main":
                raise KeyboardInterrupt
            raise AttributeError(name)
    monkeypatch.setitem(sys.modules, "prover.cli.main", Interrupting("prover.cli.main"))
    assert prover.cli._entry(["--version"]) == 130
    assert capsys.readouterr().err == "prover: interrupted\n"


def test_ctrl_c_while_running_is_one_line(monkeypatch, capsys):
    cli_main = sys.modules["prover.cli.main"]  # the module (tests.cli_helpers imported it)

    def interrupted(*a, **k):
        raise KeyboardInterrupt
    monkeypatch.setattr(cli_main, "run_argv", interrupted)
    assert prover.cli._entry(["show", "four-point"]) == 130
    assert capsys.readouterr().err == "prover: interrupted\n"


def test_readme_limits_and_citations_are_real():
    readme = (ROOT / "README.md").read_text()
    m = re.search(r"`certify` and `sweep` at most (\d+)", readme)
    assert m and int(m.group(1)) == MAX_STEPS
    assert "published.md" not in readme and "grade [C]" not in readme
    for path in re.findall(r"`(prover/published/[a-z0-9]+\.toml)`", readme):
        assert (ROOT / path).is_file(), path


def test_help_and_description_list_the_commands():
    code, out, _ = run_cli(["--help"])
    assert code == 0
    text = " ".join(out.split())
    for cmd in ("certify", "decide", "regularity", "report", "render"):
        assert f"`prover {cmd}" in text, cmd
    assert "m-ary" in text
    doc = " ".join(prover.__doc__.split())
    for cmd in ("certify", "decide", "regularity", "report", "render"):
        assert f"``{cmd}``" in doc, cmd
    desc = re.search(r'^description = "(.*)"$', (ROOT / "pyproject.toml").read_text(), re.M).group(1)
    assert "m-ary" in desc and all(c in desc for c in ("decide", "regularity", "report", "render"))
