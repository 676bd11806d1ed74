"""Tests of hodolib.hodograph.osculating: the osculating hodographs of powered flight."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hodolib.hodograph import hodograph_parameters, hodograph_state, thrust
from hodolib.hodograph.osculating import (
    cumulative_integral,
    generalised_integrals,
    integral_rates,
    osculating_hodograph,
    parameters_from_integrals,
    quadrature_points,
    rotating_frame_velocity,
    sampled_flight,
    thrust_vector,
)
from hodolib.hodograph.powered import integrate_cartesian
from hodolib.numerics.differences import central_difference
from hodolib.twobody.conics import propagate_kepler

P1 = thrust.constant_angle(0.01, 0.3, 1.0)


@settings(max_examples=25, deadline=None)
@given(
    C=st.floats(0.5, 2.0),
    e=st.floats(0.0, 1.8),
    Psi=st.floats(-3.0, 3.0),
    phi=st.floats(-1.0, 1.0),
)
def test_integrals_are_constants_of_the_ballistic_motion(C, e, Psi, phi):
    r0, v0 = hodograph_state(C, e * C, Psi, phi)
    r, v = propagate_kepler(r0, v0, np.linspace(0.0, 0.5, 5))
    K, h = generalised_integrals(r, v)
    assert np.allclose(K, 1.0 / C, rtol=1e-12)
    assert np.allclose(h, (e * C) ** 2 - C**2, atol=1e-11)
    C_back, R_back = parameters_from_integrals(K, h)
    assert np.allclose(C_back, C, rtol=1e-12)
    assert np.allclose(R_back, e * C, atol=1e-6)


def test_integral_rates_are_the_rates_along_a_powered_flight():
    r0, v0 = hodograph_state(1.0, 0.5, 0.0, 1.0)
    tt = np.array([1.0, 2.5])
    h = 2e-3
    states = sampled_flight(r0, v0, 1.0, P1, np.concatenate([tt + k * h for k in range(-2, 3)]))
    r, v, m = states(tt)
    T, gamma = P1(tt, r, v, m)
    rates = np.stack(integral_rates(r, v, thrust_vector(r, T, gamma), m), -1)
    measured = central_difference(
        lambda s: np.stack(generalised_integrals(*states(s)[:2]), -1), tt, h
    )
    assert np.allclose(measured, rates, atol=1e-9)


def test_thrust_vector_components():
    r = np.array([[0.0, 2.0], [3.0, 0.0]])
    vec = thrust_vector(r, [1.0, 2.0], [0.3, -0.4])
    j_r = r / np.linalg.norm(r, axis=1)[:, None]
    j_nu = np.stack([-j_r[:, 1], j_r[:, 0]], -1)
    assert np.allclose(np.sum(vec * j_r, 1), [np.sin(0.3), 2 * np.sin(-0.4)])
    assert np.allclose(np.sum(vec * j_nu, 1), [np.cos(0.3), 2 * np.cos(-0.4)])


def test_osculating_velocity_lies_on_its_circle():
    r0, v0 = hodograph_state(1.0, 0.5, 0.0, 1.0)
    flight = integrate_cartesian(r0, v0, 1.0, P1, np.linspace(0.0, 10.0, 11))
    o = osculating_hodograph(flight.r, flight.v)
    assert np.allclose(np.linalg.norm(flight.v - o.centre, axis=1), o.radius, atol=1e-12)
    hp = hodograph_parameters(flight.r, flight.v)
    assert np.allclose(o.C, hp.C) and np.allclose(o.R, hp.R)
    assert np.allclose(o.K, 1.0 / o.C)


def test_rotating_frame_velocity_without_turning_is_a_rotation():
    r = np.array([[1.0, 0.5]])
    v = np.array([[-0.2, 0.9]])
    w = rotating_frame_velocity(r, v, 0.7, 0.0)
    assert np.allclose(np.hypot(w.x, w.y), np.hypot(*r[0]))
    assert np.allclose(np.hypot(w.alpha, w.beta), np.hypot(*v[0]))
    assert np.allclose([w.xdot, w.ydot], [w.alpha, w.beta])
    turning = rotating_frame_velocity(r, v, 0.7, 0.3)
    assert np.allclose(turning.xdot - 0.3 * turning.y, turning.alpha)
    assert np.allclose(turning.ydot + 0.3 * turning.x, turning.beta)


def test_rotating_frame_rates_are_the_derivatives_of_the_coordinates():
    r0, v0 = np.array([1.0, 0.2]), np.array([-0.1, 1.1])

    def psi(s):
        return 0.4 + 0.3 * s + 0.05 * s**2

    def coords(s):
        r, v = propagate_kepler(r0, v0, s)
        w = rotating_frame_velocity(r, v, psi(s), 0.3 + 0.1 * s)
        return np.stack([w.x, w.y], -1)

    tt = np.array([0.3, 1.2])
    r, v = propagate_kepler(r0, v0, tt)
    w = rotating_frame_velocity(r, v, psi(tt), 0.3 + 0.1 * tt)
    assert np.allclose(
        central_difference(coords, tt, 1e-3), np.stack([w.xdot, w.ydot], -1), atol=1e-10
    )


def test_cumulative_integral():
    t = np.array([0.0, 0.5, 2.0, 3.0])
    assert np.allclose(cumulative_integral(np.exp, t), np.exp(t) - 1.0, atol=1e-14)
    values = cumulative_integral(lambda s: np.stack([s**3, np.ones_like(s)], -1), t, nodes=2)
    assert np.allclose(values, np.stack([t**4 / 4, t], -1))
    assert quadrature_points(t, nodes=3).shape == (9,)
    with pytest.raises(ValueError, match="increasing"):
        cumulative_integral(np.exp, [0.0, 0.0])
    with pytest.raises(ValueError, match="nodes"):
        cumulative_integral(np.exp, t, nodes=0)


def test_sampled_flight_matches_one_integration_and_refuses_other_times():
    r0, v0 = hodograph_state(1.0, 0.5, 0.0, 1.0)
    states = sampled_flight(r0, v0, 1.0, P1, [3.0, 1.0, 2.0])
    r, v, m = states(np.array([2.0, 1.0]))
    direct = integrate_cartesian(r0, v0, 1.0, P1, [0.0, 1.0, 2.0], rtol=1e-13, atol=1e-13)
    assert np.allclose(r, direct.r[[2, 1]], atol=1e-12)
    assert np.allclose(m, [0.98, 0.99])
    with pytest.raises(ValueError, match="among the integrated times"):
        states(np.array([1.5]))
    with pytest.raises(ValueError, match=">= 0"):
        sampled_flight(r0, v0, 1.0, P1, [-1.0])


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: parameters_from_integrals(-1.0, 0.0), "K must lie"),
        (lambda: parameters_from_integrals(1.0, -2.0), "h must satisfy"),
        (lambda: integral_rates([1.0, 0.0], [0.0, 1.0], [0.0, 0.1], -1.0), "m must lie"),
        (lambda: thrust_vector([0.0, 0.0], 1.0, 0.0), "r must be nonzero"),
        (lambda: generalised_integrals([1.0, 0.0], [0.0, 1.0], mu=0.0), "mu must lie"),
    ],
)
def test_bad_input(call, message):
    with pytest.raises(ValueError, match=message):
        call()
