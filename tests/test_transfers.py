"""Impulsive transfers and their costs against independent constructions."""

import numpy as np
import pytest

from hodolib.busemann import configuration_space as cs
from hodolib.busemann import transfers as tr
from hodolib.twobody import conics
from hodolib.twobody.integrator import integrate_two_body


def test_rocket_packets_bracket_the_rocket_equation_and_converge_at_second_order():
    c, m0, m1 = 2.0, 1.0, 0.2
    exact = c * np.log(m0 / m1)
    gaps = []
    for n in (100, 200, 400):
        before, after = tr.rocket_packets(c, m0, m1, n)
        assert before <= exact <= after
        gaps.append(abs(0.5 * (before + after) - exact))
    # the mean is the trapezoidal rule: error c delta^2 (1/m1^2 - 1/m0^2) / 12
    delta = (m0 - m1) / 400
    assert gaps[-1] == pytest.approx(c * delta**2 / 12 * (1 / m1**2 - 1 / m0**2), rel=1e-3)
    assert gaps[0] / gaps[1] == pytest.approx(4.0, rel=1e-2)


def test_straight_line_burn_gains_the_mass_integral():
    gained, t, sol = tr.straight_line_burn(
        2.0, 0.5, lambda m: 1.0 + 0.2 * m, lambda t: 0.1 * (1 + 0.5 * np.sin(t))
    )
    # integral of c(m)/m dm from 0.5 to 2: ln 4 + 0.2 * 1.5
    assert gained == pytest.approx(np.log(4.0) + 0.3, rel=1e-10)
    assert sol(t)[0] == pytest.approx(0.5, abs=1e-10)


def test_short_finite_burn_tends_to_the_impulse_at_second_order():
    r0, v0 = conics.perifocal_state(1.0, 0.3, 1.0)
    u = np.array([np.cos(0.4), np.sin(0.4)])
    target = cs.orbit_point(r0, v0 + 0.05 * u)
    errors = []
    for duration in (0.02, 0.01):
        burn = tr.finite_burn(r0, v0, 0.05, lambda r, v: u, duration)
        errors.append(np.abs(cs.orbit_point(burn.r, burn.v) - target).max())
        np.testing.assert_allclose(burn.delta_v - burn.gravity, burn.thrust, atol=1e-11)
    assert errors[0] / errors[1] == pytest.approx(4.0, rel=0.02)


def test_escape_impulse_reaches_the_escape_speed():
    p, e = 1.2, 0.4
    nu, alpha = np.array([0.3, 2.0]), np.array([0.1, -1.0])
    s = tr.escape_impulse(p, e, nu, alpha)
    r, v = conics.perifocal_state(p, e, nu)
    t = v / np.linalg.norm(v, axis=-1, keepdims=True)
    n = np.stack([-t[:, 1], t[:, 0]], axis=-1)
    kick = s[:, None] * (np.cos(alpha)[:, None] * t + np.sin(alpha)[:, None] * n)
    np.testing.assert_allclose(
        np.linalg.norm(v + kick, axis=-1), np.sqrt(2 / np.linalg.norm(r, axis=-1)), rtol=1e-14
    )


@pytest.mark.parametrize("e", [0.2, 0.7, 0.95])
def test_searched_escape_impulse_is_the_periapsis_escape(e):
    point = cs.orbit_point_from_elements(2.0, e, 0.0)
    cost, nu, alpha = tr.searched_escape_impulse(1.0 - e * e, e)
    assert cost == pytest.approx(float(cs.minimum_escape_impulse(point)), rel=1e-12)
    assert abs(nu) < 1e-8 and abs(alpha) < 1e-8


def test_escape_legs_closed_forms_match_the_states():
    for p, e, argp in ((2.0, 1.5, 0.3), (1.0, 1.0, 1.0)):
        for radius in (10.0, 300.0):
            np.testing.assert_allclose(
                tr.escape_legs(p, e, radius, 1 / radius),
                tr.escape_legs_from_states(p, e, argp, radius, 1 / radius),
                rtol=1e-8,
            )


def test_escape_legs_fall_like_the_inverse_square_root_of_the_radius():
    radii = np.array([1e6, 1e8])
    total = tr.escape_legs(2.0, 1.5, radii, 1 / radii).sum(axis=-1)
    # the next term is R^(-1/2) relative: 1e-3 at R = 1e6
    assert total[0] / total[1] == pytest.approx(10.0, rel=3e-3)


def test_circle_transfers():
    # Hohmann from state vectors at the apses of the transfer ellipse
    ratio = 5.0
    e = (ratio - 1) / (ratio + 1)
    r, v = conics.perifocal_state(0.5 * (1 + ratio) * (1 - e * e), e, np.array([0.0, np.pi]))
    by_states = (np.linalg.norm(v[0]) - 1) + (np.sqrt(1 / ratio) - np.linalg.norm(v[1]))
    assert tr.hohmann_cost(ratio) == pytest.approx(by_states, rel=1e-13)
    assert tr.two_impulse_cost(1.0, ratio, ratio) == pytest.approx(by_states, rel=1e-13)
    assert tr.bi_elliptic_cost(ratio, ratio) == pytest.approx(by_states, rel=1e-13)
    assert tr.biparabolic_cost(ratio) == pytest.approx((np.sqrt(2) - 1) * (1 + ratio**-0.5))
    # a transfer ellipse that misses the outer circle has no cost
    assert np.isinf(tr.two_impulse_cost(1.0, 4.0, ratio))
    # the classical crossover of Hohmann and bi-parabolic near 11.94
    assert tr.hohmann_cost(11.9) < tr.biparabolic_cost(11.9)
    assert tr.hohmann_cost(12.0) > tr.biparabolic_cost(12.0)


def test_primer_of_the_hohmann_transfer():
    ratio = 4.0
    a, e = 0.5 * (1 + ratio), (ratio - 1) / (ratio + 1)
    r0, v0 = conics.perifocal_state(a * (1 - e * e), e, 0.0)
    _, vf = conics.perifocal_state(a * (1 - e * e), e, np.pi)
    pr = tr.primer_vector(r0, v0, np.pi * a**1.5, v0 / np.linalg.norm(v0), vf / np.linalg.norm(vf))
    np.testing.assert_allclose(pr.norm[[0, -1]], 1.0, atol=1e-7)
    assert np.all(pr.norm[1:-1] < 1.0)
    assert np.abs(pr.hamiltonian).max() < 1e-6
    # the end of the primer is the second impulse direction
    np.testing.assert_allclose(pr.end, vf / np.linalg.norm(vf), atol=1e-7)
    # the trajectory it was computed along
    r_end, _ = integrate_two_body(r0, v0, [np.pi * a**1.5])
    assert np.linalg.norm(r_end[0]) == pytest.approx(ratio, rel=1e-9)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: tr.rocket_packets(1.0, 1.0, 2.0, 10), "m1 must lie in"),
        (lambda: tr.rocket_packets(1.0, 1.0, 0.5, 0), "n must be an integer"),
        (lambda: tr.escape_impulse(1.0, 1.2, 0.0, 0.0), "e must lie in"),
        (lambda: tr.escape_legs(1.0, 0.5, 10.0, 0.1), "e must lie in"),
        (lambda: tr.hohmann_cost(0.5), "ratio must lie in"),
        (lambda: tr.bi_elliptic_cost(5.0, 3.0), "apoapsis must be at least"),
    ],
)
def test_bad_input_raises(call, message):
    with pytest.raises(ValueError, match=message):
        call()
