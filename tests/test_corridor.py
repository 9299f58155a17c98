"""K98 §5, Corollary 8: Cᵏ corridors for μ(x) = λ(x) - 1, decided exactly (prover/methods/kobbelt/corridor.py);
the figures (prover/render/kobbelt_figures.py draws, prover/workflows/figure_data.py computes)."""

import json
import math

import numpy as np
import pytest
from flint import fmpq

from prover.cli.main import main
from prover.errors import InputError
from prover.input.spec import load_scheme
from prover.methods.kobbelt.corridor import corridor, lower_polynomial, mu_coefficients
from prover.render.kobbelt_figures import corridor_figure, fig3_figure
from prover.workflows.figure_data import corridor_panel, fig3_panels, lower_bound_float, mu_float


def sch(name, *sets):
    return load_scheme(name, list(sets)).scheme


def test_mu_of_the_four_point_scheme():
    # K98 §5: λ = 1 + μ, μ(0) = 1, μ(1/4) = 0, odd harmonics only; w = 1/16: μ = 9/8 cos 2πx - 1/8 cos 6πx
    mu, order = mu_coefficients(sch("four-point", "w=1/16"))
    assert mu == (0, fmpq(9, 8), 0, fmpq(-1, 8)) and order == 4
    assert mu_float(mu, 0.0) == pytest.approx(1.0) and mu_float(mu, 0.25) == pytest.approx(0.0, abs=1e-15)
    mu, _ = mu_coefficients(sch("linear"))
    assert mu == (0, 1)  # linear interpolation: λ = 1 + cos 2πx (K98 §5, example)


@pytest.mark.parametrize("name,sets,k", [("four-point", ("w=1/16",), 1), ("four-point", ("w=1/16",), 0),
                                         ("dd-2", (), 0), ("dd-4", (), 1), ("dd-6", (), 2), ("dd-8", (), 3),
                                         ("dd-10", (), 4), ("dd-8", (), 1)])
def test_dd_schemes_lie_in_their_corridors(name, sets, k):
    # K98 Fig. 3 (l = k + 1): μ of the Deslauriers-Dubuc (2k+2)-point scheme lies in the C^k corridor
    res = corridor(sch(name, *sets), k)
    assert res.verdict == "PROVED" and res.N == 2 * k + 1 and res.witness is None


def test_lower_bound_refuted_with_witness():
    # w = -1/2: μ = cos 6πx drops below the C^0 corridor; the witness is exact (t = tan(πx/2) rational)
    res = corridor(sch("four-point", "w=-1/2"), 0)
    assert res.verdict == "REFUTED" and not res.lower.holds and res.upper.holds
    x = res.lower.witness_x
    assert 0 < x < 0.25 and mu_float(res.mu, x) < lower_bound_float(0, 1, x)
    t = fmpq(*map(int, res.lower.witness.split("= ")[-1].split("/")))
    assert lower_polynomial(res.mu, 0, 1)(t) < 0 and math.isclose(2 * math.atan(float(t)) / math.pi, x)


def test_upper_bound_refuted():
    # w = 1/8: μ > 1 near 0 (λ > 2): outside every corridor (μ <= 1)
    res = corridor(sch("four-point", "w=1/8"), 0)
    assert res.verdict == "REFUTED" and not res.upper.holds and mu_float(res.mu, res.upper.witness_x) > 1


def test_polynomial_matches_the_corridor_inequality():
    # (1+t²)^{2N+2d} F(x) = P(t) at t = tan(πx/2) (module docstring), compared in floats on a grid
    for name, k in (("dd-4", 1), ("dd-8", 3), ("dd-6", 0)):
        mu, _ = mu_coefficients(sch(name))
        N, d = 2 * k + 1, len(mu) - 1
        P = lower_polynomial(mu, k, N)
        for x in np.linspace(0.01, 0.24, 24):
            t = math.tan(math.pi * x / 2)
            s, c, m = math.sin(math.pi * x), math.cos(math.pi * x), mu_float(mu, x)
            F = 2.0 ** (1 - k) * math.sin(2 * math.pi * x) ** N - (1 + m) * s ** N - (1 - m) * c ** N
            tq = fmpq(round(t * 2**50), 2**50)
            assert float(P(tq)) / (1 + t * t) ** (2 * N + 2 * d) == pytest.approx(F, rel=1e-7, abs=1e-12)


def test_hypotheses_of_corollary_8():
    with pytest.raises(InputError, match="root of order"):
        corridor(sch("dd-4"), 2)                 # root order 4 < k + l + 1 = 6
    with pytest.raises(InputError, match="l >= k"):
        corridor(sch("dd-8"), 1, l=1)
    with pytest.raises(InputError, match="not interpolatory"):
        corridor(sch("bspline-3"), 0)


def test_cli_text_json_and_plot(tmp_path, capsys):
    png = tmp_path / "c.png"
    assert main(["corridor", "four-point", "--set", "w=1/16", "-k", "1", "--plot", str(png)]) == 0
    out = capsys.readouterr().out
    assert "PROVED" in out and "Corollary 8" in out and png.read_bytes()[:4] == b"\x89PNG"
    first = png.read_bytes()
    assert main(["corridor", "four-point", "--set", "w=1/16", "-k", "1", "--plot", str(png)]) == 0
    capsys.readouterr()
    assert png.read_bytes() == first  # deterministic PNG
    assert main(["corridor", "four-point", "--set", "w=-1/2", "-k", "0", "--json"]) == 0
    obj = json.loads(capsys.readouterr().out)
    assert obj["verdict"] == "REFUTED" and obj["lower"]["witness"] == "t = tan(πx/2) = 1/4"
    assert main(["corridor", "dd-4", "-k", "2"]) == 2
    assert "root of order" in capsys.readouterr().err


def test_figures(tmp_path):
    assert fig3_figure(str(tmp_path / "f.png"), fig3_panels()) == "f.png"
    mu, _ = mu_coefficients(sch("dd-6"))
    corridor_figure(str(tmp_path / "g.png"), [corridor_panel(2, 5, mu, "dd-6"), corridor_panel(0, 1, None, None),
                                            corridor_panel(1, 3, mu, None)])
    assert (tmp_path / "g.png").stat().st_size > 1000
