"""The time-angle ticks of the relative-motion figures."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

from hodolib.edition.figure_layout import layout_problems, layout_report
from hodolib.edition.trace_figures import phi_ticks, pi_label


@pytest.mark.parametrize(
    ("value", "text"),
    [
        (0.0, "0"),
        (np.pi / 4, "π/4"),
        (np.pi, "π"),
        (5 * np.pi / 2, "5π/2"),
        (4 * np.pi, "4π"),
        (-3 * np.pi / 4, "−3π/4"),
        (0.3 * np.pi, "0.3π"),
    ],
)
def test_pi_label(value, text):
    assert pi_label(value) == text


def test_pi_label_rejects_nonfinite():
    with pytest.raises(ValueError, match="value"):
        pi_label(np.nan)


def test_coincident_ticks_share_one_label():
    fig, ax = plt.subplots()
    t = np.linspace(0, 4 * np.pi, 400)
    ax.plot(np.cos(t), 2 * np.sin(t))
    ticks = np.arange(17) * np.pi / 4
    texts = phi_ticks(ax, np.cos(ticks), 2 * np.sin(ticks), ticks)
    labels = [x.get_text() for x in texts]
    assert len(labels) == 8
    assert labels[0] == "0, 2π, 4π"
    assert layout_problems(layout_report(fig)) == []
    plt.close(fig)


def test_labels_avoid_each_other_on_a_crowded_curve():
    fig, ax = plt.subplots(figsize=(4, 3))
    phi = np.linspace(0, 4 * np.pi, 33)
    x, y = phi - np.sin(phi), 1 - np.cos(phi)
    ax.plot(x, y)
    phi_ticks(ax, x, y, phi)
    overlaps = layout_report(fig)["overlaps"]
    assert overlaps == []
    plt.close(fig)


def test_phi_ticks_needs_one_angle_per_point():
    fig, ax = plt.subplots()
    with pytest.raises(ValueError):
        phi_ticks(ax, [0.0, 1.0], [0.0, 1.0], [0.0, 1.0, 2.0])
    plt.close(fig)
