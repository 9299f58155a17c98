"""Hostile certificates: every one gets a verdict, with bounded work and memory.

1. A crafted list (each once hung for minutes, exhausted memory or aborted the
   interpreter), run as ``python -m prover check`` subprocesses with a timeout:
   each is rejected (exit 1) naming the limit of prover/check/limits.py it breaks.
2. A structure-aware fuzz (hypothesis) over real certificates generated here
   (the demo certificate, a Fourier, a Fourier-range and a covered-row L = 6
   certificate): fields deleted, inserted, duplicated, retargeted, replaced by
   huge numbers or deep nesting.  Each mutant is checked in-process: accepted or
   rejected with a message naming a certificate field — never an uncaught error.
"""

import copy
import json
import os
import subprocess
import sys
from fractions import Fraction

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from prover.certificates.common import scheme_digest
from prover.certificates.dgl import build_certificate, dumps
from prover.check import check_certificate
from prover.cli.main import main
from prover.errors import CheckFailure
from prover.input.spec import load_scheme
from prover.methods.dgl.smoothness import analyse_smoothness
from prover.certificates.fourier import fourier_certificate
from prover.methods.kobbelt.criteria import analyse_fourier
from prover.certificates.fourier_range import range_certificate
from prover.methods.kobbelt.ranges import analyse_range

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TIMEOUT = 300  # a hang guard for the subprocesses only (no timing is asserted: the work is bounded by the
# limits of prover/check/limits.py, which each crafted certificate must name; timings: bench/)


def _json(cert):
    return json.loads(dumps(cert))


@pytest.fixture(scope="module")
def certs():
    """Small real certificates of every format, made with the prover API."""
    four = load_scheme("four-point")
    demo = _json(build_certificate(four, analyse_smoothness(four.scheme, 0, 2)))      # DGL88 (5.18)
    covered = _json(build_certificate(four, analyse_smoothness(four.scheme, 0, 6)))   # covered rows at L = 6
    assert any(e.get("covered") for e in covered["evidence"])
    dd4 = load_scheme("dd-4")
    fourier = _json(fourier_certificate(dd4, analyse_fourier(dd4.scheme, 2, cells=256)))
    rng = _json(range_certificate(four, analyse_range(four.scheme, 1, Fraction(1, 32), Fraction(1, 8), [2, 3],
                                                      cells=256)))
    assert rng["claim"]["proved"] == [["1/32", "1/8"]]  # C^1 of the 4-point scheme there (DGL88 (5.19))
    for c in (demo, covered, fourier, rng):
        check_certificate(c)
    return {"demo": demo, "covered": covered, "fourier": fourier, "range": rng}


# ------------------------------------------------------------------ 1. the crafted list
def _steps(n):
    def change(c):
        c["claim"].update(steps=n, steps_used=[n])
        for e in c["evidence"]:
            if "steps" in e:
                e["steps"] = n
    return change


_steps_40 = _steps(40)


def _file_rules(even, odd):
    def change(c):
        c["scheme"].update(even=even, odd=odd, source="file:hostile.toml",
                           digest=scheme_digest({"even": even, "odd": odd}))
    return change


def _range_work(c):
    c["covering"]["runs"][0]["cells"] = 2**16
    ends = [str(Fraction(1, 32) + Fraction(3, 32) * Fraction(k, 40)) for k in range(41)]
    c["claim"]["pieces"] = [{"lower": a, "upper": b, "proved": True, "steps": 64, "max_bound": "1.0E-100"}
                            for a, b in zip(ends, ends[1:])]


def _coefficient(text):
    def change(c):
        c["scheme"]["odd"][0] = text
    return change


def _endpoint_decimal(c):
    c["claim"]["region"][0]["upper"]["decimal"] = "0.39038820320220757e999999999"


def _cover_200x_depth_20(c):
    e = next(e for e in c["evidence"] if e.get("covered"))
    e["cover"] = e["cover"] * 200
    for g in e["covered"]:
        g["depth"] = 20


def _cover_64x_depth_8(c):
    e = next(e for e in c["evidence"] if e.get("covered"))
    e["cover"] = e["cover"] * 64
    for g in e["covered"]:
        g["depth"] = 8


def _deep(n):
    def change(c):
        c["notes"] = "DEEP"
        return json.dumps(c).replace('"DEEP"', "[" * n + "]" * n)
    return change


CRAFTED = [
    ("claim.steps = 40", "demo", _steps_40, "MAX_STEPS"),
    ("claim.steps = 20 with 4 residues listed", "demo", _steps(20), "fewer than the 2^20 = 1048576"),
    ("coefficient -w + 0*((w**1000)**1000)**1000", "demo", _coefficient("-w + 0*((w**1000)**1000)**1000"),
     "MAX_EXPONENT"),
    ("coefficient -w + 0*1e999999999", "demo", _coefficient("-w + 0*1e999999999"), "MAX_DECIMAL_EXPONENT"),
    ("coefficient (1+w)^64^64", "demo", _coefficient("-w + 0*((1+w)^64)^64"), "MAX_DEGREE"),
    ("coefficient 9^9^9", "demo", _coefficient("-w + 0*(9^64)^64"), "MAX_BITS"),
    ("endpoint decimal ...e999999999", "demo", _endpoint_decimal, "MAX_DECIMAL_EXPONENT"),
    ("Fourier max_bound 1E+999999999", "fourier",
     lambda c: c["claim"]["discrete"].update(max_bound="1E+999999999"), "MAX_DECIMAL_EXPONENT"),
    ("Fourier steps 10**6", "fourier", lambda c: c["claim"].update(steps=10**6), "MAX_FOURIER_STEPS"),
    ("Fourier 2^30 cells", "fourier", lambda c: c["covering"]["runs"][0].update(cells=2**30), "MAX_FOURIER_CELLS"),
    ("Fourier 2^20 cells", "fourier", lambda c: c["covering"]["runs"][0].update(cells=2**20), "MAX_FOURIER_CELLS"),
    ("Fourier-range 40 pieces x 2^16 cells x 64 steps", "range", _range_work, "MAX_RANGE_WORK"),
    ("cover repeated 200x at depth 20", "covered", _cover_200x_depth_20, "MAX_COVER_INTERVALS"),
    ("cover repeated 64x at depth 8", "covered", _cover_64x_depth_8, "MAX_COVER_PIECES_PER_ROW"),
    ("covered depth 20", "covered",
     lambda c: next(e for e in c["evidence"] if e.get("covered"))["covered"][0].update(depth=20), "MAX_COVER_DEPTH"),
    ("Fourier-range smoothness 10**30", "range", lambda c: c["claim"].update(smoothness=10**30), "MAX_SMOOTHNESS"),
    ("Fourier-range steps 10**6", "range", lambda c: c["claim"]["pieces"][0].update(steps=10**6),
     "MAX_RANGE_STEPS"),
    ("DGL smoothness 10**30", "demo", lambda c: c["claim"].update(smoothness=10**30), "MAX_SMOOTHNESS"),
    ("rules of 200 entries", "demo", _file_rules(["0"] * 200, ["1"] + ["0"] * 199), "MAX_RULE_LENGTH"),
    ("64 rules of degree 64", "demo", _file_rules(["w^64"] * 64, ["1/2 + w^64"] * 64), "MAX_MATRIX_WORK"),
    ("minimal polynomial of degree 10**4", "demo",
     lambda c: c["claim"]["region"][0]["upper"].update(minpoly=[-1] + [0] * 9999 + [1]), "MAX_MINPOLY_DEGREE"),
    ("rational of 10**5 digits", "demo",
     lambda c: c["claim"]["region"][0]["upper"].update(isolating=["0", "1" * 100_000]), "MAX_RATIONAL_LENGTH"),
    ("JSON nested 100 deep", "demo", _deep(100), "MAX_JSON_DEPTH"),
    ("JSON nested 1000 deep", "demo", _deep(1000), "MAX_JSON_DEPTH"),
    ("JSON nested 100000 deep", "demo", _deep(100_000), "MAX_JSON_DEPTH"),
]


def _run(paths):
    return subprocess.run([sys.executable, "-m", "prover", "check", "--quiet", *map(str, paths)], cwd=ROOT,
                          capture_output=True, text=True, timeout=TIMEOUT)


def _crafted(certs, base, mutate):
    cert = copy.deepcopy(certs[base])
    text = mutate(cert)
    return text if isinstance(text, str) else json.dumps(cert)


@pytest.mark.slow
def test_crafted_certificates_in_one_process(certs, tmp_path):
    # one `python -m prover check` over all of them: no abort (the FLINT one was exit 134), no
    # traceback, one verdict line each
    paths = []
    for i, (name, base, mutate, limit) in enumerate(CRAFTED):
        paths.append(tmp_path / f"hostile-{i}.json")
        paths[-1].write_text(_crafted(certs, base, mutate))
    p = _run(paths)
    assert p.returncode == 1 and "Traceback" not in p.stderr and p.stderr == "", p.stderr
    lines = p.stdout.splitlines()
    assert len(lines) == len(CRAFTED)
    for line, path, (name, _, _, limit) in zip(lines, paths, CRAFTED):
        assert line.startswith(f"{path}: REJECTED: ") and limit in line, (name, line)


@pytest.mark.parametrize("name,base,mutate,limit", CRAFTED, ids=[c[0] for c in CRAFTED])
def test_crafted_certificate_is_rejected_naming_the_limit(certs, tmp_path, capsys, name, base, mutate, limit):
    path = tmp_path / "hostile.json"
    path.write_text(_crafted(certs, base, mutate))
    assert main(["check", "--quiet", str(path)]) == 1
    assert limit in capsys.readouterr().out


@pytest.mark.slow
def test_dev_zero_and_a_huge_file(tmp_path):
    # the file is read up to MAX_CERTIFICATE_BYTES and no further
    from prover.check.limits import MAX_CERTIFICATE_BYTES
    huge = tmp_path / "huge.json"
    with open(huge, "wb") as f:
        f.truncate(MAX_CERTIFICATE_BYTES + 1)  # sparse: no disk used
    p = _run(["/dev/zero", huge])
    assert p.returncode == 1 and p.stdout.count("MAX_CERTIFICATE_BYTES") == 2 and "Traceback" not in p.stderr


@pytest.mark.slow
def test_several_files_each_get_a_verdict_and_the_worst_code(certs, tmp_path, capsys):
    good, bad, junk = tmp_path / "good.json", tmp_path / "bad.json", tmp_path / "junk.json"
    good.write_text(dumps(certs["demo"]))
    b = copy.deepcopy(certs["demo"])
    b["claim"]["region"] = []
    bad.write_text(dumps(b))
    junk.write_text("{not json")
    assert main(["check", "--quiet", str(good), str(bad)]) == 1
    out = capsys.readouterr().out.splitlines()
    assert out == [f"{good}: ACCEPTED", f"{bad}: REJECTED: claim.region: differs from the union of the proved "
                                        f"regions (-3/8, 0.39038820320220757)"]
    assert main(["check", "--quiet", str(junk), str(good), str(bad), "/nonexistent.json"]) == 2
    out, err = capsys.readouterr()
    lines = out.splitlines()  # a verdict for every file, in the order given
    assert lines[0] == f"{junk}: UNREADABLE" and lines[1] == f"{good}: ACCEPTED" and "REJECTED" in lines[2]
    assert lines[3] == "/nonexistent.json: UNREADABLE"
    assert len(err.splitlines()) == 2 and "junk.json" in err and "nonexistent.json" in err
    p = _run([good, bad, junk])
    assert p.returncode == 2 and "ACCEPTED" in p.stdout and "REJECTED" in p.stdout and "Traceback" not in p.stderr


# ------------------------------------------------------------------------- 2. the fuzz
def _paths(obj, path=()):
    """Every path into the JSON tree (keys and indices), the root first."""
    yield path
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from _paths(v, path + (k,))
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            yield from _paths(v, path + (i,))


def _get(obj, path):
    for p in path:
        obj = obj[p]
    return obj


HUGE = [10**30, -10**30, 2**64, 10**4000, "1e999999999", "9" * 5000 + "/7", "1/0", "0/1", "-0", 1e308, -1.5,
        float("inf"), True, None, "", "NaN", [], {}, "w" * 2000, "(" * 300 + "1" + ")" * 300, "w^64^64"]


@st.composite
def mutation(draw, cert):
    paths = list(_paths(cert))
    op = draw(st.sampled_from(["delete", "insert", "duplicate", "retarget", "huge", "nest", "type"]))
    target = draw(st.sampled_from(paths[1:]))
    source = draw(st.sampled_from(paths))
    value = draw(st.sampled_from(HUGE))
    key = draw(st.sampled_from(["kind", "steps", "depth", "extra", "region", "t", "latex", "claim"]))
    return op, target, source, value, key


def _apply(cert, op, target, source, value, key):
    c = copy.deepcopy(cert)
    parent, last = _get(c, target[:-1]), target[-1]
    if op == "delete":
        del parent[last]
    elif op == "insert":
        node = _get(c, target)
        if isinstance(node, dict):
            node[key] = value
        elif isinstance(node, list):
            node.insert(0, value)
        else:
            parent[last] = [node, value]
    elif op == "duplicate":
        if isinstance(parent, list):
            parent.insert(last, copy.deepcopy(parent[last]))
        else:
            parent[key] = copy.deepcopy(parent[last])
    elif op == "retarget":
        parent[last] = copy.deepcopy(_get(cert, source))
    elif op == "huge":
        parent[last] = value
    elif op == "nest":
        x = parent[last]
        for _ in range(80):
            x = [x]
        parent[last] = x
    else:  # type change
        v = parent[last]
        parent[last] = str(v) if not isinstance(v, str) else (int(v) if v.lstrip("-").isdigit() else [v])
    return c


def _verdict(c):
    """Check in-process: the checker accepts, or rejects naming a field (never a catch-all crash)."""
    try:
        check_certificate(c)
    except CheckFailure as e:
        msg = str(e)
        assert not msg.startswith("certificate could not be checked"), msg
        assert "\n" not in msg and len(msg) < 2000, msg


@pytest.mark.slow
@pytest.mark.parametrize("base", ["demo", "covered", "fourier", "range"])
def test_fuzz_mutated_certificates_get_a_clean_verdict(certs, base):
    cert = certs[base]

    @settings(max_examples=100, deadline=None, suppress_health_check=list(HealthCheck))
    @given(m=mutation(cert))
    def run(m):
        try:
            c = _apply(cert, *m)
        except (KeyError, IndexError, TypeError):  # the mutation does not apply here
            return
        _verdict(c)

    run()


@pytest.mark.slow
def test_fuzz_a_few_as_files_through_the_cli(certs, tmp_path):
    # mutants as text: duplicate keys, truncation, bad UTF-8; exit 0/1/2, one line, no traceback
    text = dumps(certs["demo"])
    mutants = [text[: len(text) // 2], text.replace('"kind"', '"kind": "x", "kind"', 1),
               text.encode().replace(b"w", b"\xff", 1), "[]", "null", "1e999999999", '{"format": 7}',
               '{"format": "prover-certificate", "version": 3}']
    paths = []
    for i, m in enumerate(mutants):
        path = tmp_path / f"m{i}.json"
        path.write_bytes(m if isinstance(m, bytes) else m.encode())
        paths.append(path)
    p = _run(paths)
    assert p.returncode in (1, 2) and "Traceback" not in p.stderr, p.stderr
    assert len(p.stdout.splitlines()) == len(mutants), p.stdout  # one verdict per file
    assert all(len(line) < 1000 for line in p.stderr.splitlines())  # each reason one line


@pytest.mark.parametrize("argv,limit", [
    (["fourier", "dd-4", "--steps", "201"], "MAX_FOURIER_STEPS = 200"),
    (["fourier", "four-point", "--param-range", "1/20,1/12", "--smoothness", "1", "--steps", "65"],
     "MAX_RANGE_STEPS = 64"),
    (["fourier", "four-point", "--param-range", "1/20,1/12", "--smoothness", "65", "--steps", "2"],
     "MAX_SMOOTHNESS = 64"),
    (["fourier", "dd-4", "--steps", "2", "--cells", str(2**17)], "MAX_FOURIER_CELLS = 65536"),
])
def test_the_prover_does_not_write_what_the_checker_rejects(argv, limit, tmp_path, capsys):
    out = tmp_path / "out"
    assert main(argv + ["--out", str(out)]) == 2
    _, err = capsys.readouterr()
    name, value = limit.split(" = ")
    assert len(err.splitlines()) == 1 and name in err and value in err and "Traceback" not in err
    assert not out.exists()
