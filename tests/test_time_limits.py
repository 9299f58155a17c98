"""``--time-limit`` bounds whole commands and what they write is still checked (issue 17, item 3).

The outcome is asserted, not the timing (the wall times are measured by
bench/bench_time_limit.py, reports/performance-time-limit.md): a run stopped by its
deadline certifies what it completed, says so, leaves the rest undecided (or out of the
band), and ``prover check`` accepts what it wrote.  Deadlines are made deterministic by
replacing the workflow's ``deadline`` with a stop after a fixed amount of work; the CLI
runs use a generous subprocess timeout as a hang guard only.
"""

import glob
import json
import os
from fractions import Fraction

import pytest

from prover.check import check_certificate
from prover.errors import Undecided
from prover.workflows import decide as decide_workflow
from prover.workflows import regularity as regularity_workflow
from prover.workflows.decide import DecideOptions, run_decide
from prover.workflows.regularity import RegularityOptions, run_regularity
from tests.cli_helpers import run_cli, run_cli_subprocess

HANG_GUARD = 600


def _checked(paths):
    code, out, err = run_cli_subprocess(["check", "--quiet", *paths], timeout=HANG_GUARD)
    assert code == 0 and out.count("ACCEPTED") == len(paths), out + err


def test_band_stopped_after_two_pieces_certifies_those(monkeypatch, tmp_path):
    # the 4-point scheme is C^1 with Hölder regularity > 1 on (0, (-1+sqrt 5)/8) (DGL88 (5.19)):
    # every piece of [1/32, 1/8] gets a bound; the deadline after two pieces keeps two
    done = []
    monkeypatch.setattr(regularity_workflow, "deadline", lambda seconds: (lambda: len(done) >= 2))
    res = run_regularity(RegularityOptions("four-point", smoothness=1, param_range=(Fraction(1, 32), Fraction(1, 8)),
                                           points=4, out=str(tmp_path), time_limit=5),
                         tick=lambda k: done.extend([1] * k))
    assert [(str(p.a), str(p.b)) for p in res.band] == [("1/32", "7/128"), ("7/128", "5/64")]
    assert res.stopped == "the time limit of 5 s was reached; 2 of 4 pieces certified, the rest left out"
    assert all(p.lower > 1 and p.smoothness == 1 for p in res.band)  # C^1 with a Hölder exponent of the derivative > 0
    _checked([res.path])


def test_band_stopped_before_any_piece_certifies_nothing(monkeypatch, tmp_path):
    monkeypatch.setattr(regularity_workflow, "deadline", lambda seconds: (lambda: True))
    with pytest.raises(Undecided, match="time limit of 3 s was reached"):
        run_regularity(RegularityOptions("four-point", smoothness=1, param_range=(Fraction(1, 32), Fraction(1, 8)),
                                         points=4, out=str(tmp_path), time_limit=3))
    assert os.listdir(tmp_path) == []  # nothing written


def test_regularity_at_a_value_stopped_says_so(tmp_path):
    # dd-6 with ΔD^1 S needs a large polytope (the unbounded run took 35 minutes)
    code, out, err = run_cli_subprocess(["regularity", "dd-6", "--smoothness", "1", "--time-limit", "1",
                                         "--out", tmp_path], timeout=HANG_GUARD)
    assert code == 0 and out.startswith("undecided: ") and "time limit of 1 s was reached" in out, out + err
    assert os.listdir(tmp_path) == []


def test_decide_stopped_at_once_certifies_the_first_step(monkeypatch, tmp_path):
    monkeypatch.setattr(decide_workflow, "deadline", lambda seconds: (lambda: True))
    res = run_decide(DecideOptions("dual-four-point", 2, param_range=(Fraction(0), Fraction(1, 16)),
                                   out=str(tmp_path), time_limit=2))
    assert res.stopped.startswith("the time limit of 2 s was reached")
    assert res.analysis.undecided  # the polytopes were never tried
    assert res.cert["claim"]["steps_used"] == [1]  # the first L-step contribution only
    assert not [e for e in res.cert["evidence"] if e["kind"] == "polytope"]
    check_certificate(json.loads(open(res.path).read()))
    _checked([res.path])


def test_report_with_one_second(tmp_path):
    out = tmp_path / "rep"
    code, text, err = run_cli_subprocess(["report", "examples/weissman-six-point.toml", "--param-range=-0.02,0.06",
                                          "--max-smoothness", "2", "--time-limit", "1", "--out", out],
                                         cwd=os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                         timeout=HANG_GUARD)
    assert code == 0, err
    assert "time limit of 1 s was reached" in text  # the report's own limit, not a share of it
    _checked(sorted(glob.glob(str(out / "*.json"))))


def test_regularity_time_limit_is_an_option(tmp_path):
    code, out, err = run_cli(["regularity", "four-point", "--smoothness", "1", "--time-limit", "0",
                              "--param-range=1/32,1/8", "--out", tmp_path])
    assert code == 2 and "--time-limit must be a positive number of seconds" in err


def test_progress_heartbeat_shows_the_label_and_the_time(monkeypatch):
    # regularity at a value counts nothing: its bar is "searching" and the time, redrawn by step(0)
    import io
    from prover.cli import progress
    monkeypatch.setattr(progress, "DELAY", 0.0)
    buf = io.StringIO()
    with progress.Progress(None, "searching", enabled=True, stream=buf) as bar:
        bar.step(0)
    assert buf.getvalue().startswith("\rsearching  0.") and buf.getvalue().endswith(" s\n")


def test_certify_stopped_inside_an_operator_drops_it(tmp_path):
    # a deadline that passes during the L-step operators (asked after every row once one operator
    # is done): the operator running then is dropped, the claim is the step counts completed
    from prover.workflows.certify import CertifyOptions, run_certify
    calls = [0]

    def stop():
        calls[0] += 1
        return calls[0] > 60

    res = run_certify(CertifyOptions("four-point", 0, 8, max_steps=True, out=str(tmp_path)), should_stop=stop)
    used = res.cert["claim"]["steps_used"]
    assert used == list(range(1, len(used) + 1)) and 1 <= len(used) < 8
    assert res.stopped.startswith("stopped; proved with L <= ")
    _checked([res.path])
