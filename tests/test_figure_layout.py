"""Every committed report figure read as a reader reads it, from its layout report.

`make figures` writes, beside each figure file, the layout that matplotlib's renderer gave
it (hodolib.edition.figure_layout): which texts collide, which leave the canvas, which
legends cover data, how much of each panel its data fill, and whether the figure shows
shapes that need equal scales. This runs over the whole committed set, so that every
figure to come is held to it too.
"""

import json

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

from conftest import ROOT  # noqa: E402
from hodolib.edition.figure_layout import layout_problems, layout_report  # noqa: E402

FIGURES = sorted((ROOT / "figures").rglob("*.png"))

# Figures whose layout report still names problems, each to be redrawn with the primitives
# of hodolib.edition.drawing. The mark is strict: a figure that comes out clean fails here
# until it is taken off this list, so the list can only shrink.
AWAITING_REDRAW = frozenset(
    {
        "culp/fig-1.png",
        "culp/fig-12.png",
        "culp/fig-17a.png",
        "culp/fig-17b.png",
        "culp/fig-17c.png",
        "culp/fig-17d.png",
        "culp/fig-17e.png",
        "culp/fig-17f.png",
        "culp/fig-17g.png",
        "culp/fig-17h.png",
        "culp/fig-17i.png",
        "culp/fig-18.png",
        "culp/fig-18a.png",
        "culp/fig-18b.png",
        "culp/fig-18c.png",
        "culp/fig-18d.png",
        "culp/fig-18e.png",
        "culp/fig-18f.png",
        "culp/fig-18g.png",
        "culp/fig-18h.png",
        "culp/fig-18i.png",
        "culp/fig-18j.png",
        "culp/fig-19.png",
        "culp/fig-20.png",
        "culp/fig-21.png",
        "culp/fig-3.png",
        "culp/fig-4.png",
        "eades/fig-III.1.png",
        "eades/fig-III.2.png",
        "eades/fig-III.3.png",
        "eades/fig-III.4a.png",
        "eades/fig-III.4b.png",
        "eades/fig-III.5a.png",
        "eades/fig-III.5b.png",
        "eades/fig-III.6.png",
        "eades/fig-V.1.png",
    }
)


def _case(png):
    name = png.relative_to(ROOT / "figures").as_posix()
    if name in AWAITING_REDRAW:
        return pytest.param(
            png, id=name, marks=pytest.mark.xfail(strict=True, reason="awaiting its redraw")
        )
    return pytest.param(png, id=name)


@pytest.mark.parametrize("png", [_case(p) for p in FIGURES])
def test_figure_reads_cleanly(png):
    layout = png.with_suffix(".layout.json")
    assert layout.exists(), f"{layout.name} is missing: run `make figures` and commit it"
    report = json.loads(layout.read_text(encoding="utf-8"))
    problems = layout_problems(report, equal_aspect=report["equal_aspect"])
    assert not problems, "; ".join(problems)


def test_the_layout_test_sees_what_a_reader_sees():
    fig, (left, right) = plt.subplots(1, 2)
    left.plot([0, 1], [0, 1], label="a curve")
    left.legend(loc="center")  # over the middle of the line
    right.plot([0, 0.1], [0, 0.1])
    right.set_xlim(0, 1)  # the data in a tenth of the panel
    fig.text(0.99, 0.5, "a label off the edge")
    fig.text(0.3, 0.95, "one")
    fig.text(0.3, 0.95, "two")
    problems = layout_problems(layout_report(fig), equal_aspect=True)
    plt.close(fig)
    text = "; ".join(problems)
    assert "text 'one' and text 'two' overlap" in text
    assert "text 'a label off the edge' leaves the canvas" in text
    assert "panel 0: the legend covers" in text
    assert "panel 1: its data span 10% of its width" in text
    assert "unequal scales" in text
