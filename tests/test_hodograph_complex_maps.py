"""The complex maps z, w, q of an orbit and the direct transforms DT1-DT3 (Altman, Sec. 4)."""

import numpy as np
import pytest

from hodolib.hodograph.complex_maps import (
    acceleration_argument,
    acceleration_map,
    dt1_position_to_velocity,
    dt2_velocity_to_acceleration,
    dt3_position_to_acceleration,
    flight_path_angle,
    lifted_angle,
    position_map,
    reference_maps,
    sampled_maps,
    slope_direction,
    velocity_argument,
    velocity_map,
)
from hodolib.hodograph.parameters import hodograph_state
from hodolib.twobody.conics import propagate_kepler

# ellipse, near-circular, near-parabolic and hyperbolic orbits, with their true anomalies
ORBITS = [
    (1.0, 0.5, np.linspace(-np.pi, np.pi, 13)),
    (0.8, 1e-4, np.linspace(0.0, 2 * np.pi, 9)),
    (1.0, 0.99, np.linspace(-2.5, 2.5, 11)),
    (1.2, 1.8, np.linspace(-2.0, 2.0, 9)),
]


@pytest.mark.parametrize("C, R, phi", ORBITS)
def test_maps_match_the_state_of_the_orbit(C, R, phi):
    mu = 1.7
    r, v = hodograph_state(C, R, 0.0, phi, mu)
    z = r[..., 0] + 1j * r[..., 1]
    vel = v[..., 0] + 1j * v[..., 1]
    np.testing.assert_allclose(position_map(C, R, phi, mu), z, rtol=1e-13, atol=1e-13)
    np.testing.assert_allclose(velocity_map(C, R, phi), C * vel, rtol=1e-13, atol=1e-13)
    np.testing.assert_allclose(
        acceleration_map(C, R, phi, mu), -mu * z / np.abs(z) ** 3, rtol=1e-12, atol=1e-13
    )


@pytest.mark.parametrize("C, R, phi", ORBITS)
def test_arguments(C, R, phi):
    w = velocity_map(C, R, phi, Psi=0.4)
    np.testing.assert_allclose(np.exp(1j * velocity_argument(C, R, phi, 0.4)), w / np.abs(w))
    q = acceleration_map(C, R, phi, Psi=0.4)
    np.testing.assert_allclose(np.exp(1j * acceleration_argument(phi, 0.4)), q / np.abs(q))
    theta = flight_path_angle(C, R, phi)
    assert np.all(np.abs(theta) < np.pi / 2)


def test_apsidal_angle_turns_every_map():
    phi = np.linspace(0.0, 6.0, 7)
    for f in (position_map, velocity_map, acceleration_map):
        np.testing.assert_allclose(f(1.0, 0.3, phi, Psi=0.7), np.exp(0.7j) * f(1.0, 0.3, phi))


@pytest.mark.parametrize("C, R, phi", ORBITS)
def test_direct_transforms_everywhere_apsides_included(C, R, phi):
    mu = 0.9
    phi = np.concatenate([phi, [0.0]] + ([[np.pi]] if R < C else []))
    z, w, q = position_map(C, R, phi, mu), velocity_map(C, R, phi), acceleration_map(C, R, phi, mu)
    # tangents: the velocity for z, d w/d phi ~ exp(i phi) for w; any length or orientation
    np.testing.assert_allclose(dt1_position_to_velocity(z, -3.0 * w, mu), w, rtol=1e-12, atol=1e-13)
    s = -2.5 * np.exp(1j * phi)
    np.testing.assert_allclose(dt2_velocity_to_acceleration(w, s, mu), q, rtol=1e-12, atol=1e-13)
    np.testing.assert_allclose(dt3_position_to_acceleration(z, mu), q, rtol=1e-12, atol=1e-13)


def test_printed_dt2_has_the_wrong_sign_where_cos_phi_is_negative():
    C, R, mu = 1.0, 0.5, 1.0
    phi = np.array([0.5, 2.5])  # cos > 0, cos < 0
    w, q = velocity_map(C, R, phi), acceleration_map(C, R, phi, mu)
    u, v, vp = w.real, w.imag, np.tan(phi)
    printed = (v - u * vp) ** 2 / (mu * (1 + vp**2) ** 1.5) * (-1 - 1j * vp)  # eq. 4-46B
    np.testing.assert_allclose(printed, [q[0], -q[1]], rtol=1e-12)


def test_slope_direction_and_slope_form_of_dt1():
    C, R, phi = 1.0, 0.5, np.array([0.4, 2.0, 4.0])
    z, w = position_map(C, R, phi), velocity_map(C, R, phi)
    yprime = w.imag / w.real
    np.testing.assert_allclose(dt1_position_to_velocity(z, slope_direction(yprime)), w)
    np.testing.assert_allclose(slope_direction([np.inf, -np.inf]), [1j, 1j])


def test_sampled_maps_measure_the_maps_of_kepler_motion():
    C, R, mu = 1.0, 0.5, 1.0
    r0, v0 = hodograph_state(C, R, 0.0, 1.0, mu)
    t = np.linspace(0.0, 5.0, 6)
    m = sampled_maps(lambda tt: propagate_kepler(r0, v0, tt, mu), t, 5e-4, 1.5e-3, mu)
    np.testing.assert_allclose(m["q"], -mu * m["z"] / np.abs(m["z"]) ** 3, atol=1e-8)
    np.testing.assert_allclose(np.abs(m["w"] - 1j * C * R), C**2, atol=1e-12)
    np.testing.assert_allclose(dt1_position_to_velocity(m["z"], m["dz"], mu), m["w"], atol=1e-9)


def test_reference_maps_include_the_apsides():
    m = reference_maps("e = 0.5 (O1)", samples=5)
    phi = np.mod(m["phi"], 2 * np.pi)
    assert np.min(np.abs(phi)) < 1e-9 or np.min(np.abs(phi - 2 * np.pi)) < 1e-9
    assert np.min(np.abs(phi - np.pi)) < 1e-9
    np.testing.assert_allclose(m["phi_z"], m["phi"], atol=1e-8)
    with pytest.raises(ValueError, match="case must be one of"):
        reference_maps("parabola")


def test_lifted_angle():
    np.testing.assert_allclose(
        lifted_angle(np.array([-3.0, 0.1]), np.array([3.0, 2 * np.pi])),
        [-3.0 + 2 * np.pi, 0.1 + 2 * np.pi],
    )


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: position_map(1.0, 1.5, 3.0), "C \\+ R cos\\(phi\\) > 0"),
        (lambda: velocity_map(-1.0, 0.5, 0.0), "C must lie in"),
        (lambda: acceleration_map(1.0, 0.5, 0.0, mu=0.0), "mu must lie in"),
        (lambda: dt1_position_to_velocity(1.0 + 1j, 1.0 + 1j), "must not pass through the origin"),
        (lambda: dt1_position_to_velocity(1.0, 0.0), "tangent must not be 0"),
        (lambda: dt2_velocity_to_acceleration(np.nan, 1.0), "w must be finite"),
        (lambda: dt3_position_to_acceleration([1.0, 0.0]), "z must not be 0"),
        (lambda: slope_direction(np.nan), "slope must not be NaN"),
    ],
)
def test_bad_input_is_named(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_million_points_vectorised():
    phi = np.linspace(0.0, 2 * np.pi, 10**6)
    z = position_map(1.0, 0.5, phi)
    w = velocity_map(1.0, 0.5, phi)
    q = dt2_velocity_to_acceleration(w, np.exp(1j * phi))
    assert z.shape == w.shape == q.shape == phi.shape
    np.testing.assert_allclose(dt1_position_to_velocity(z, w), w, atol=1e-12)
