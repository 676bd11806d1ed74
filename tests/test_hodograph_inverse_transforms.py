"""The inverse hodograph transforms against the maps and the direct transforms."""

import numpy as np
import pytest

from hodolib.hodograph.complex_maps import (
    acceleration_map,
    dt1_position_to_velocity,
    dt2_velocity_to_acceleration,
    dt3_position_to_acceleration,
    flight_path_angle,
    position_map,
    velocity_map,
)
from hodolib.hodograph.inverse_transforms import (
    hodograph_tangent_angle,
    it1_velocity_to_position,
    it2_acceleration_to_velocity,
    it3_acceleration_to_position,
)

ORBITS = [(1.0, 1e-4), (1.0, 0.5), (2.0, 1.98), (1.0, 1.5)]


def anomalies(C, R, n=41):
    if R < C:
        return np.linspace(-np.pi, np.pi, n)
    return np.linspace(-1, 1, n) * 0.9 * np.arccos(-C / R)


def tangent_of_acceleration(C, R, phi, mu):
    """d q / d phi of the ballistic acceleration map, by a central difference."""
    h = 1e-6
    return (acceleration_map(C, R, phi + h, mu) - acceleration_map(C, R, phi - h, mu)) / (2 * h)


@pytest.mark.parametrize("C, R", ORBITS)
@pytest.mark.parametrize("mu", [1.0, 3.5])
def test_inverse_transforms_recover_the_maps(C, R, mu):
    phi = anomalies(C, R)
    z, w, q = position_map(C, R, phi, mu), velocity_map(C, R, phi), acceleration_map(C, R, phi, mu)
    assert np.allclose(it3_acceleration_to_position(q, mu), z, rtol=1e-13, atol=0)
    w2 = it2_acceleration_to_velocity(q, tangent_of_acceleration(C, R, phi, mu), mu)
    assert np.max(np.abs(w2 - w)) < 1e-8 * np.max(np.abs(w))
    assert np.allclose(
        it1_velocity_to_position(w, -(C**2) * np.exp(1j * phi), mu), z, rtol=1e-12, atol=0
    )


@pytest.mark.parametrize("C, R", ORBITS)
def test_round_trips_through_the_direct_transforms(C, R):
    phi = anomalies(C, R)
    w, q = velocity_map(C, R, phi), acceleration_map(C, R, phi)
    z3 = it3_acceleration_to_position(q)
    assert np.allclose(dt3_position_to_acceleration(z3), q, rtol=1e-12, atol=0)
    z1 = it1_velocity_to_position(w, np.exp(1j * phi))
    assert np.allclose(dt1_position_to_velocity(z1, w), w, rtol=1e-12, atol=1e-15)
    assert np.allclose(dt2_velocity_to_acceleration(w, np.exp(1j * phi)), q, rtol=1e-12, atol=0)


def test_tangent_angle_is_twice_the_flight_path_tangent():
    C, R = 1.0, 0.7
    phi = np.linspace(-3.0, 3.0, 25)
    tp = hodograph_tangent_angle(
        acceleration_map(C, R, phi), tangent_of_acceleration(C, R, phi, 1.0)
    )
    assert np.allclose(np.tan(tp), 2 * np.tan(flight_path_angle(C, R, phi)), atol=1e-8)


def test_tangent_direction_length_and_orientation_do_not_matter():
    C, R = 1.0, 0.5
    phi = np.array([0.4, 2.5])
    w = velocity_map(C, R, phi)
    s = np.exp(1j * phi)
    assert np.allclose(it1_velocity_to_position(w, -3.0 * s), it1_velocity_to_position(w, s))
    q = acceleration_map(C, R, phi)
    dq = tangent_of_acceleration(C, R, phi, 1.0)
    assert np.allclose(
        it2_acceleration_to_velocity(q, -0.1 * dq), it2_acceleration_to_velocity(q, dq)
    )


def test_vectorised_million_points_fast():
    import time

    phi = np.linspace(-3.0, 3.0, 10**6)
    q = acceleration_map(1.0, 0.5, phi)
    dq = 1j * q * (1.0 - 0.2j)
    start = time.perf_counter()
    it3_acceleration_to_position(q)
    it2_acceleration_to_velocity(q, dq)
    it1_velocity_to_position(q, dq)
    assert time.perf_counter() - start < 1.5


def test_bad_input_names_the_value():
    with pytest.raises(ValueError, match="q must not be 0"):
        it3_acceleration_to_position([1.0, 0.0])
    with pytest.raises(ValueError, match="tangent must not be along q"):
        hodograph_tangent_angle(1j, 2j)
    with pytest.raises(ValueError, match="must not pass through the origin"):
        it1_velocity_to_position(1.0 + 1.0j, 1.0 + 1.0j)
    with pytest.raises(ValueError, match="mu must lie in"):
        it3_acceleration_to_position(1.0, mu=-1.0)
    with pytest.raises(ValueError, match="w must be finite"):
        it1_velocity_to_position(np.nan, 1.0)
