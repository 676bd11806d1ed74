"""The time and mass loci of hodolib.hodograph.loci, against integrated orbits."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hodolib.hodograph import loci
from hodolib.hodograph.parameters import hodograph_state
from hodolib.twobody.integrator import integrate_two_body


@pytest.mark.parametrize("R", [1e-4, 0.5, 0.99, 1.0, 1.5])
def test_time_since_periapsis_against_integration(R):
    """The time law reaches the integrated state at the predicted true anomaly."""
    C = 1.0
    limit = np.pi if R < 1.0 else 0.8 * np.arccos(-C / R)
    phi = np.linspace(0.05, limit - 0.05, 7)
    t = loci.time_since_periapsis(C, R, phi)
    r0, v0 = hodograph_state(C, R, 0.0, 0.0)
    r, _ = integrate_two_body(r0, v0, np.r_[0.0, t])
    np.testing.assert_allclose(np.arctan2(r[1:, 1], r[1:, 0]), phi, atol=1e-9)


def test_circular_quarters_and_spiral():
    """Equal times per quarter revolution: t_pi = 2 t_pi/2, ... (Section 3.2)."""
    quarters = np.pi / 2 * np.arange(1, 9)
    t = np.abs(loci.time_locus(1.0, 0.0, quarters))
    np.testing.assert_allclose(t / t[0], np.arange(1, 9), rtol=1e-13)
    np.testing.assert_allclose(
        loci.time_locus(1.0, 0.0, quarters), loci.archimedes_spiral(1.0, quarters), atol=1e-12
    )


@settings(max_examples=30, deadline=None)
@given(st.floats(0.01, 0.95), st.integers(0, 3), st.floats(-1.0, 1.0))
def test_equal_period_spiral_meets_at_apsides(e, k, Psi):
    C = 1.3
    phi = np.array([k * np.pi])
    a = loci.time_locus(C, e * C, phi, Psi=Psi)
    b = loci.equal_period_spiral(C, e * C, phi, Psi=Psi)
    np.testing.assert_allclose(a, b, atol=1e-9 * (1 + float(np.abs(b[0]))))


@settings(max_examples=30, deadline=None)
@given(st.floats(0.0, 0.9), st.floats(0.1, 12.0))
def test_time_locus_grows_and_points_along_the_radius(e, span):
    """The locus spirals outward (|t| increasing) along the orbit point's central angle."""
    phi = np.linspace(0.0, span, 50)
    z = loci.time_locus(1.0, e, phi, Psi=0.3)
    assert np.all(np.diff(np.abs(z)) > 0)
    np.testing.assert_allclose(np.exp(1j * (phi[1:] + 0.3)), z[1:] / np.abs(z[1:]), atol=1e-12)


def test_errors_name_the_orbit():
    with pytest.raises(ValueError, match="hyperbola"):
        loci.time_locus(1.0, 2.0, 2.2)
    with pytest.raises(ValueError, match="parabola"):
        loci.time_since_periapsis(1.0, 1.0, -np.pi)
    with pytest.raises(ValueError, match="ellipse"):
        loci.equal_period_spiral(1.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="m must lie"):
        loci.mass_locus([1.0, 0.0], [0.0, 1.0])
    with pytest.raises(ValueError, match="C must lie"):
        loci.time_locus(0.0, 0.0, 1.0)


def test_mass_locus_is_a_circle_for_constant_mass():
    angle = np.linspace(0, 6, 20)
    np.testing.assert_allclose(np.abs(loci.mass_locus(0.7, angle)), 0.7, rtol=1e-15)
    assert loci.mass_locus(np.array([1.0, 0.9]), np.array([0.0, 1.0])).shape == (2,)
