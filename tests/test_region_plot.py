"""The region picture (issue 19 item 6) and the curve sampler that feeds it (drawing only)."""

from fractions import Fraction as F

import pytest
from flint import fmpq, fmpq_mpoly_ctx

from prover.render.region_plot import plot_region
from prover.workflows.figure_data import curve_polylines, poly_terms

PNG = b"\x89PNG\r\n\x1a\n"


def _data():
    # corner cutting S(a, b) near DGL88 §5.1: C^1 only on the line a - b - 1/2 = 0 (DGL88 (5.7)-(5.9))
    window = [[F(0), F(1)], [F(0), F(1)]]
    line = curve_polylines([(1, 0, 1), (0, 1, -1), (0, 0, F(-1, 2))], window, 40)
    return {"params": ["a", "b"], "window": window,
            "proved": [[F(0), F(1, 2), F(0), F(1, 4)], [F(1, 2), F(1), F(0), F(1, 2)]],
            "refuted": [[F(0), F(1, 4), F(1, 2), F(1)]],
            "undecided": [[F(1, 4), F(1, 2), F(1, 2), F(3, 4)]],
            "curves": [{"label": "a - b - 1/2 = 0", "polylines": line}],
            "smoothness": 1, "caption": "corner cutting, synthetic boxes."}


def test_plot_region_writes_the_same_png_twice(tmp_path):
    a, b = tmp_path / "a.png", tmp_path / "b.png"
    assert plot_region(_data(), str(a)) == "a.png"
    plot_region(_data(), str(b))
    data = a.read_bytes()
    assert data.startswith(PNG) and len(data) > 10_000
    assert data == b.read_bytes()  # deterministic PNG (no date or software stamp)
    other = _data()
    other["proved"] = other["proved"][:1]
    plot_region(other, str(b))
    assert b.read_bytes() != data  # the boxes are drawn: dropping one changes the picture


def test_plot_region_points_form_and_bad_data(tmp_path):
    d = _data()
    d["curves"] = [{"label": "4-point line c = 0", "points": [[0.0, 0.0], [1.0, 0.0]]}]
    plot_region(d, str(tmp_path / "p.png"))
    assert (tmp_path / "p.png").read_bytes().startswith(PNG)
    for key, bad in (("window", [[F(1), F(0)], [F(0), F(1)]]), ("params", ["a"]),
                     ("proved", [[F(0), F(1), F(0)]]), ("refuted", [[F(1), F(0), F(0), F(1)]])):
        d = _data()
        d[key] = bad
        with pytest.raises(ValueError):
            plot_region(d, str(tmp_path / "x.png"))


def test_curve_polylines_follow_the_curve():
    # the line a - b - 1/2 = 0 crosses [0, 1]^2 from (1/2, 0) to (1, 1/2); the circle x^2 + y^2 = 1/4 is closed
    window = ((F(0), F(1)), (F(0), F(1)))
    (line,) = curve_polylines([(1, 0, 1), (0, 1, -1), (0, 0, F(-1, 2))], window, 50)
    ends = sorted([line[0], line[-1]])
    assert ends[0] == pytest.approx((0.5, 0.0)) and ends[1] == pytest.approx((1.0, 0.5))
    assert all(abs(x - y - 0.5) < 1e-12 for x, y in line)
    (circle,) = curve_polylines({(2, 0): 1, (0, 2): 1, (0, 0): F(-1, 4)}, ((-1, 1), (-1, 1)), 60)
    assert circle[0] == circle[-1] and len(circle) > 20
    assert all(abs((x * x + y * y) ** 0.5 - 0.5) < 2e-3 for x, y in circle)
    assert curve_polylines([(0, 0, 1)], window) == []  # f = 1: no zero
    assert curve_polylines([(2, 0, 1), (0, 0, 1)], window) == []  # x^2 + 1 > 0


def test_poly_terms_reads_the_variety_polynomials():
    ctx = fmpq_mpoly_ctx.get(("b", "c"), "lex")
    b, c = ctx.gens()
    f = b + 3 * c + fmpq(1, 16)  # Weissman's line b + 3c + 1/16 = 0 in the six-point family
    assert sorted(poly_terms(f)) == [(0, 0, 0.0625), (0, 1, 3.0), (1, 0, 1.0)]
    assert sorted(poly_terms([((1, 0), F(1)), ((0, 1), F(3)), ((0, 0), F(1, 16))])) == sorted(poly_terms(f))
    (line,) = curve_polylines(f, ((F(-1, 4), F(0)), (F(-1, 10), F(1, 10))), 80)
    assert all(abs(x + 3 * y + 1 / 16) < 1e-12 for x, y in line)


def _overlap(p, q) -> bool:
    return p[0] < q[2] and q[0] < p[2] and p[1] < q[3] and q[1] < p[3]


def test_labels_do_not_collide_and_the_legend_stays_off_the_data():
    # fourteen lines through one point with long labels (the corner-cutting C^0 picture has six curves,
    # four of them crossing near a = 1.2, b = -0.2): every label lies inside the axes and overlaps no
    # other; those that do not fit are the curve's letter, named in the legend beside the axes
    from prover.render.region_plot import region_figure

    window = [[F(0), F(1)], [F(0), F(1)]]
    curves = []
    for k in range(14):
        slope = F(k - 7, 4) if k != 7 else F(1, 100)
        terms = [(1, 0, slope), (0, 1, -1), (0, 0, F(1, 2) - slope / 2)]  # y - 1/2 = slope (x - 1/2)
        curves.append({"label": f"a long label for the line number {k} of this crowded picture, longer than most",
                       "polylines": curve_polylines(terms, window, 60)})
    data = {**_data(), "curves": curves}
    fig, layout = region_figure(data)
    ax_box, legend = layout["axes"], layout["legend"]
    assert legend[0] >= ax_box[2]  # the legend is to the right of the axes: it covers no data
    boxes = [c["bbox"] for c in layout["curves"]]
    assert all(b is not None for b in boxes)  # every curve is labelled, at least by its letter
    assert [c["tag"] for c in layout["curves"]] == list("ABCDEFGHIJKLMN")
    for i, b in enumerate(boxes):
        assert ax_box[0] <= b[0] and b[2] <= ax_box[2] and ax_box[1] <= b[1] and b[3] <= ax_box[3]
        assert not any(_overlap(b, c) for c in boxes[i + 1:])
    shown = [c["shown"] for c in layout["curves"]]
    assert any(s == c["tag"] for s, c in zip(shown, layout["curves"]))   # some fell back to the letter ...
    assert any(s.startswith(c["tag"] + ": a long label") for s, c in zip(shown, layout["curves"]))  # ... not all
    legend_texts = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert any(t.startswith("N: a long label for the line number 13") for t in legend_texts)
