"""The Python API (prover/api.py): the documented session of docs/python-api.md, run as a
doctest (DGL88 (5.18), (5.16); Hechler-Mößner-Reif 2009; Daubechies-Lagarias 1992), the
displays of its results, and light imports: ``import prover``, ``prover --version``,
``--help`` and a usage error load none of numpy, scipy, sympy, jinja2, matplotlib."""

from __future__ import annotations

import doctest
import importlib
import pathlib
import pickle
import re
import subprocess
import sys
from fractions import Fraction

import pytest

import prover
from prover.errors import InputError

ROOT = pathlib.Path(__file__).resolve().parent.parent
HEAVY = ("numpy", "scipy", "sympy", "jinja2", "matplotlib")


def test_the_documented_session():
    result = doctest.testfile(str(ROOT / "docs" / "python-api.md"), module_relative=False, globs={},
                              optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert result.attempted >= 40  # the session was found and run
    assert result.failed == 0


def _imported(args: list[str]) -> set[str]:
    """The top-level packages a fresh interpreter imports for ``python -X importtime ARGS``."""
    run = subprocess.run([sys.executable, "-X", "importtime", *args], capture_output=True, text=True, cwd=ROOT)
    names = {line.rsplit("|", 1)[1].strip() for line in run.stderr.splitlines() if line.startswith("import time:")}
    assert "prover" in names  # the scan sees the imports
    return {n.split(".")[0] for n in names}


@pytest.mark.parametrize("args", [["-m", "prover", "--version"], ["-m", "prover", "--help"],
                                  ["-m", "prover", "certify", "--help"],
                                  ["-m", "prover", "certify", "four-point", "--smothness", "1", "--steps", "2"],
                                  ["-c", "import prover; prover.InputError"]])
def test_light_paths_import_no_heavy_library(args):
    assert sorted(_imported(args) & set(HEAVY)) == []


def test_the_import_scan_sees_a_heavy_import():
    # guards the test above: a command that runs loads them
    assert {"numpy", "jinja2"} <= _imported(["-c", "import prover; prover.certify('four-point', 0, 1)"])


def test_every_public_name_resolves():
    for name in prover.__all__:
        assert getattr(prover, name) is not None, name
    assert {"certify", "decide", "regularity", "report", "render", "Certificate", "Regularity", "Report",
            "Rendered"} <= set(prover.__all__)
    with pytest.raises(AttributeError):
        prover.no_such_name  # noqa: B018


def test_prover_render_stays_the_function():
    # importing the subpackage prover/render/ sets the attribute ``render`` of prover; it stays the API function
    sub = importlib.import_module("prover.render.jinja")
    assert sub is not None and prover.render is importlib.import_module("prover.api").render
    assert callable(prover.render) and importlib.import_module("prover.render").render_markdown
    from prover import render
    assert render is prover.render


def test_nothing_imports_the_render_subpackage_as_an_attribute():
    # ``import prover.render as X`` (and ``prover.render.X`` after ``import prover.render``) reach the API
    # function, not the subpackage: use ``from prover.render import ...`` or importlib
    pattern = re.compile(r"^\s*import prover\.render(\s+as\s+\w+)?\s*$", re.M)
    bad = [str(p.relative_to(ROOT)) for d in ("prover", "tests", "bench") for p in (ROOT / d).rglob("*.py")
           if pattern.search(p.read_text(encoding="utf-8"))]
    assert bad == []


def test_regularity_band_plot_is_a_png():
    # the tension family at w in (0, 1/16): a band of two pieces, lower ends below DD4's 2 (at w = 1/16)
    r = prover.regularity("four-point", param_range=("1/32", "1/16"), points=2, plot=True)
    assert r.png[:8] == b"\x89PNG\r\n\x1a\n" and r._repr_png_() is r.png and r.plot is None
    assert [(a, b) for a, b, *_ in r.band] == [(Fraction(1, 32), Fraction(3, 64)), (Fraction(3, 64), Fraction(1, 16))]
    assert all(lo <= 2 for *_, lo, _hi in r.band) and r.lower == min(lo for *_, lo, _hi in r.band)


def test_arguments_are_checked_like_the_options():
    with pytest.raises(InputError, match=r"^--smoothness must be an integer, not '1'$"):
        prover.certify("four-point", "1", 2)
    with pytest.raises(InputError, match=r"^--param-range needs LO,HI, got '0'$"):
        prover.certify("four-point", 0, 2, param_range=("0",))
    with pytest.raises(InputError, match=r"^--param-range: 'x' is not a rational number"):
        prover.decide("four-point", 0, param_range="x,1")
    with pytest.raises(InputError, match=r"^--time-limit must be a positive number of seconds, got '-1'$"):
        prover.decide("four-point", 0, time_limit=-1)
    with pytest.raises(InputError, match=r"^--max-length 99: too large \(2\^99 products\)"):
        prover.report("dd-4", max_length=99)
    with pytest.raises(InputError, match=r"^--plot draws a band: give --param-range LO,HI$"):
        prover.regularity("dd-4", plot=True)
    with pytest.raises(InputError, match=r"^argument --format: invalid choice: 'pdf'"):
        prover.render({}, format="pdf")


def test_sets_as_a_dict_or_strings_give_the_same_certificate():
    a = prover.certify("corner-cutting", 1, 1, sets={"a": "1/2+b"})
    b = prover.certify("corner-cutting", 1, 1, sets=["a=1/2+b"])
    assert a == b and [iv["lower"]["isolating"] for iv in a["claim"]["region"]] == [["0", "0"]]  # DGL88 (5.9): 0 < b


def test_a_certificate_pickles_with_its_documents():
    c = prover.certify("four-point", 0, 1)
    again = pickle.loads(pickle.dumps(c))
    assert again == c and again.documents == c.documents and again.path is None
    r = prover.regularity("dd-4")
    assert r._repr_markdown_().startswith("# Hölder regularity of dd-4")
    assert r.certificate.proved is None and r.certificate.kind == "prover-regularity-certificate"


def test_decide_on_two_parameters_links_the_decision(tmp_path):
    # DGL88 (5.7)–(5.9): corner cutting is C^1 only on a = b + 1/2, there for 0 < b < 1/2;
    # C^2 only at Chaikin (a, b) = (3/4, 1/4), refuted there
    import prover

    c = prover.decide("corner-cutting", 1, out=tmp_path)
    assert c.kind == "prover-variety-certificate" and c["claim"]["curve"]["polynomial"] == "a - b - 1/2"
    assert [(str(iv.lower.rational()), str(iv.upper.rational())) for iv in c.linked.proved] == [("0", "1/2")]
    assert c.path.endswith("corner-cutting-C1-variety.json") and c.linked.path.endswith("-decide.json")
    assert pickle.loads(pickle.dumps(c)).linked.proved == c.linked.proved
    p = prover.decide("corner-cutting", 2)
    assert p["claim"]["point"]["at"] == ["3/4", "1/4"] and p.linked.proved == [] and p.linked.refuted
    assert prover.decide("corner-cutting", 3).linked is None


def test_decide_on_a_plane_region():
    # DGL88 §5.1: corner cutting's C^0 sum rule holds on the whole plane; the window is covered by boxes
    import prover

    c = prover.decide("corner-cutting", 0, window="a=0,2,b=-1,1", area_gap="1/5")
    areas = c["claim"]["areas"]
    assert c.kind == "prover-region-certificate" and areas["window"] == "4"
    assert Fraction(areas["undecided_fraction"]) <= Fraction(1, 5)
    assert Fraction(areas["proved"]) + Fraction(areas["refuted"]) + Fraction(areas["undecided"]) == 4
    with pytest.raises(InputError, match="--window and --area-gap are for two free parameters"):
        prover.decide("four-point", 1, window="a=0,1")
