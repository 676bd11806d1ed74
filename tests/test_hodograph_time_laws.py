"""The time laws and the time locus transformation of hodolib.hodograph.time_laws."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hodolib.hodograph import loci, time_laws
from hodolib.twobody.conics import perifocal_state, true_to_eccentric
from hodolib.twobody.integrator import integrate_two_body


@pytest.mark.parametrize("e", [1e-4, 0.5, 0.99, 1.5, 3.0])
def test_elapsed_time_against_integration(e):
    """The integrated orbit reaches the true anomaly phi at the time the law gives."""
    p, mu = 1.3, 1.7
    C = np.sqrt(mu / p)
    limit = np.pi if e < 1 else 0.8 * np.arccos(-1 / e)
    phi = np.linspace(-limit + 0.05, limit - 0.05, 9)
    t = loci.time_since_periapsis(C, e * C, phi, mu)
    r, _ = integrate_two_body(*perifocal_state(p, e, 0.0, mu), t, mu)
    np.testing.assert_allclose(np.arctan2(r[:, 1], r[:, 0]), phi, atol=1e-8)


def test_parabola_is_the_limit():
    phi = np.linspace(-2.5, 2.5, 11)
    par = loci.time_since_periapsis(1.0, 1.0, phi)
    for R in (1 - 1e-7, 1 + 1e-7):
        np.testing.assert_allclose(loci.time_since_periapsis(1.0, R, phi), par, atol=1e-5)


@settings(max_examples=40, deadline=None)
@given(st.floats(0.0, 0.95), st.floats(-12.0, 12.0), st.floats(0.3, 3.0))
def test_true_and_eccentric_forms_agree_over_revolutions(e, phi, mu):
    C = 1.1
    E = true_to_eccentric(phi, e)
    a = loci.time_since_periapsis(C, e * C, phi, mu)
    b = time_laws.elapsed_time_eccentric(C, e * C, E, mu)
    np.testing.assert_allclose(a, b, rtol=1e-10, atol=1e-10)


def test_conic_form_is_the_hodograph_form():
    phi = np.linspace(-2.0, 2.0, 7)
    for a, e in ((4 / 3, 0.5), (-0.8, 1.5)):
        p = a * (1 - e**2)
        C = np.sqrt(1 / p)
        np.testing.assert_allclose(
            time_laws.elapsed_time_conic(a, e, phi), loci.time_since_periapsis(C, e * C, phi)
        )


def test_period_and_polar_slope():
    p, e, mu = 1.5, 0.3, 2.0
    C = np.sqrt(mu / p)
    tau = time_laws.orbital_period(C, e * C, mu)
    r, _ = integrate_two_body(*perifocal_state(p, e, 0.0, mu), np.array([tau]), mu)
    np.testing.assert_allclose(r[0], perifocal_state(p, e, 0.0, mu)[0], atol=1e-9)
    phi = np.linspace(-3, 3, 13)
    h = 1e-5
    rate = (
        loci.time_since_periapsis(C, e * C, phi + h, mu)
        - loci.time_since_periapsis(C, e * C, phi - h, mu)
    ) / (2 * h)
    np.testing.assert_allclose(time_laws.polar_slope(C, e * C, phi, mu), rate, rtol=1e-8)


def test_transform_is_the_time_locus():
    """The pedal construction (5-40A/B), along phi, is the time locus of Section 3."""
    C, R = 1.0, 0.5
    phi = np.linspace(0.1, 12.0, 40)
    E = true_to_eccentric(phi, R / C)
    z = time_laws.time_locus_transform(C, R, E, along="phi", Psi=0.3)
    np.testing.assert_allclose(z, loci.time_locus(C, R, phi, Psi=0.3), atol=1e-10)
    zE = time_laws.time_locus_transform(C, R, E)
    np.testing.assert_allclose(np.angle(zE / np.exp(1j * E)), 0.0, atol=1e-12)
    k, C_B, P = time_laws.pseudo_hodograph(C, R)
    np.testing.assert_allclose(k * time_laws.involute_pedal_spiral(C_B, P, E), zE)


def test_involute_pedal_spiral_is_the_pedal():
    """The pedal of the translated involute, constructed as perpendicular feet."""
    C_B, P = 1.2, 0.5
    x = np.linspace(0.2, 9.0, 30)
    z = time_laws.circle_involute(C_B, x) - 1j * P
    dz = 1j * C_B * x * np.exp(1j * x)  # the involute's tangent: perpendicular to the cord
    unit = dz / np.abs(dz)
    foot = z - np.real(z * np.conj(unit)) * unit
    np.testing.assert_allclose(foot, time_laws.involute_pedal_spiral(C_B, P, x), atol=1e-12)


def test_errors_name_the_bad_value():
    with pytest.raises(ValueError, match="R/C must lie in"):
        time_laws.orbital_period(1.0, 1.2)
    with pytest.raises(ValueError, match="hyperbola"):
        loci.time_since_periapsis(1.0, 2.0, 2.2)
    with pytest.raises(ValueError, match="parabola has no eccentric"):
        time_laws.elapsed_time_eccentric(1.0, 1.0, 0.5)
    with pytest.raises(ValueError, match="P must lie"):
        time_laws.involute_pedal_spiral(1.0, -0.1, 1.0)
    with pytest.raises(ValueError, match="along must be"):
        time_laws.time_locus_transform(1.0, 0.5, 1.0, along="x")
    with pytest.raises(ValueError, match="C must lie"):
        time_laws.polar_slope(0.0, 0.5, 1.0)


def test_vectorised_shapes():
    C = np.array([1.0, 1.0, 1.0])
    R = np.array([0.5, 1.0, 2.0])
    out = loci.time_since_periapsis(C, R, 0.5)
    assert out.shape == (3,)
    assert np.all(np.diff(out) < 0)  # a faster conic reaches phi = 0.5 sooner
