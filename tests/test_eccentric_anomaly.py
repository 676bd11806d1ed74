"""The velocity-space constructions of the eccentric anomaly against Kepler's equation."""

import numpy as np
import pytest

from hodolib.hodograph.eccentric_anomaly import circle_construction, projection_construction


def kepler_E(C, R, phi):
    """E from the true anomaly through the position on the ellipse and its auxiliary circle."""
    e = R / C
    x = np.cos(phi) * (1 - e**2) / (1 + e * np.cos(phi))  # r cos phi / a
    y = np.sin(phi) * (1 - e**2) / (1 + e * np.cos(phi))
    E = np.arccos(np.clip(e + x, -1.0, 1.0))  # the auxiliary circle: a cos E = ae + r cos phi
    return np.where(y >= 0, E, 2 * np.pi - E)


@pytest.mark.parametrize("C, R", [(1.0, 0.5), (1.0, 1e-3), (1.0, 0.97), (2.0, 0.3)])
def test_both_constructions_give_E(C, R):
    phi = np.linspace(0.01, 2 * np.pi - 0.01, 73)
    ref = kepler_E(C, R, phi)
    for c in (projection_construction(C, R, phi), circle_construction(C, R, phi)):
        assert np.allclose(c.E, ref, atol=1e-9)


def test_printed_clockwise_rotation_mirrors_the_lower_half():
    phi = np.radians([100.0, 260.0])
    cw = projection_construction(1.0, 0.5, phi, rotation="clockwise")
    good = projection_construction(1.0, 0.5, phi)
    assert cw.E[0] == pytest.approx(good.E[0])
    assert cw.E[1] == pytest.approx(2 * np.pi - good.E[1])


def test_points_and_errors():
    c = circle_construction(1.0, 0.5, 1.0)
    assert np.hypot(*(c.points["P"] - c.points["S"])) == pytest.approx(1.0)
    assert c.points["W"][1] == pytest.approx(c.points["P"][1])
    with pytest.raises(ValueError, match="rotation"):
        projection_construction(1.0, 0.5, 1.0, rotation="up")
    with pytest.raises(ValueError, match="ellipse"):
        circle_construction(1.0, 1.5, 1.0)
