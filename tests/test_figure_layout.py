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


@pytest.mark.parametrize("png", FIGURES, ids=lambda p: p.relative_to(ROOT / "figures").as_posix())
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
