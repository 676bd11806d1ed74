"""Culp's rate equations (40)-(43) against real impulses added to the state vector."""

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from hodolib.busemann import configuration_space, metric_body
from hodolib.busemann import orbit_variation as ov
from hodolib.twobody import conics

E_SET = np.array([0.05, 0.3, 0.6, 0.9])
THETA_SET = np.radians([0.0, 45.0, 120.0, 180.0, 300.0])
PSI_STAR_SET = np.radians([0.0, 10.0, 90.0, -30.0, -90.0, 180.0])


def _wrap(angle):
    return np.angle(np.exp(1j * angle))


def _grid(ell=1.7):
    e, theta, psi_star = (
        a.ravel() for a in np.meshgrid(E_SET, THETA_SET, PSI_STAR_SET, indexing="ij")
    )
    return e, np.full_like(e, ell), theta, psi_star


def _sizes(e, ell, theta, psi_star, fraction):
    low, high = ov.admissible_impulse(e, ell, theta, psi_star)
    du = fraction * high
    ok = ~ov.circularizes(e, ell, theta, psi_star, du)
    return du, ok


@pytest.mark.parametrize("length_unit", [1.0, 0.4])
def test_rates_are_the_first_order_change_of_a_real_impulse(length_unit):
    """Central differences (h = 1e-6, O(h²) truncation below 1e-9) of impulse_exact."""
    e, ell, theta, psi_star = _grid()
    h = 1e-6
    kw = dict(length_unit=length_unit)
    plus = ov.impulse_exact(e, ell, theta, psi_star, h, **kw)
    minus = ov.impulse_exact(e, ell, theta, psi_star, -h, **kw)
    rates = ov.element_rates(e, ell, theta, psi_star, **kw)
    tol = dict(rtol=1e-8, atol=1e-8 * max(1.0, 1.0 / length_unit))
    np.testing.assert_allclose(rates.d_ell, (plus.ell - minus.ell) / (2 * h), **tol)
    np.testing.assert_allclose(rates.d_e, (plus.e - minus.e) / (2 * h), **tol)
    np.testing.assert_allclose(rates.d_theta, _wrap(plus.theta - minus.theta) / (2 * h), **tol)
    np.testing.assert_allclose(rates.d_beta, _wrap(plus.beta - minus.beta) / (2 * h), **tol)


def test_rates_scale_with_the_reference_length():
    """u = v (L/μ)^(1/2): measuring in a unit L/4 doubles du for the same dv."""
    e, ell, theta, psi_star = _grid()
    one = ov.element_rates(e, ell, theta, psi_star)
    quarter = ov.element_rates(e, ell, theta, psi_star, length_unit=0.25)
    np.testing.assert_allclose(quarter.d_ell, 2 * one.d_ell, rtol=1e-14, atol=1e-15)
    np.testing.assert_allclose(quarter.d_theta, 2 * one.d_theta, rtol=1e-14, atol=1e-15)


def test_exact_impulse_agrees_with_the_metric_body_route():
    """impulse_exact (ψ* from the horizontal) equals metric_body.apply_impulse (ψ = ψ* - γ)."""
    e, ell, theta, psi_star = _grid()
    du, ok = _sizes(e, ell, theta, psi_star, 0.5)
    e, ell, theta, psi_star, du = (x[ok] for x in (e, ell, theta, psi_star, du))
    out = ov.impulse_exact(e, ell, theta, psi_star, du)
    delta = metric_body.delta_from_true_anomaly(e, theta)
    psi = psi_star - conics.flight_path_angle(e, theta)
    start = configuration_space.orbit_point_from_elements(ell, e, 0.0)
    expected = metric_body.apply_impulse(start, delta, psi, du)
    got = configuration_space.orbit_point_from_elements(out.ell, out.e, out.beta)
    np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("fraction", [1e-3, 0.3, 0.8, -0.5])
def test_integrated_rates_reach_the_exact_orbit(fraction):
    """DOP853 at tolerance 1e-12 over finite impulses: global error well below 1e-9."""
    e, ell, theta, psi_star = _grid()
    low, high = ov.admissible_impulse(e, ell, theta, psi_star)
    du = fraction * (high if fraction > 0 else -low)
    ok = ~ov.circularizes(e, ell, theta, psi_star, du)
    args = tuple(x[ok] for x in (e, ell, theta, psi_star, du))
    got = ov.integrate_impulse(*args, beta0=0.7)
    want = ov.impulse_exact(*args, beta0=0.7)
    np.testing.assert_allclose(got.e, want.e, atol=1e-9)
    np.testing.assert_allclose(got.ell, want.ell, rtol=1e-9)
    np.testing.assert_allclose(_wrap(got.theta - want.theta), 0.0, atol=1e-9)
    np.testing.assert_allclose(_wrap(got.beta - want.beta), 0.0, atol=1e-9)


def test_euler_steps_are_first_order():
    """Halving Culp's Euler step (0.001) halves the error of the final elements."""
    args = (np.array([0.6, 0.3, 0.9]), 1.0, np.radians([150.0, 45.0, 300.0]),
            np.radians([10.0, -30.0, 90.0]), np.array([0.437, 0.2, 0.1]))  # fmt: skip
    exact = ov.impulse_exact(*args)
    errors = []
    for step in (1e-3, 5e-4, 2.5e-4):
        got = ov.integrate_impulse(*args, method="euler", step=step)
        errors.append(np.abs([got.e - exact.e, got.ell - exact.ell]))
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    np.testing.assert_allclose(ratios, 2.0, rtol=0.05)


@settings(max_examples=40, deadline=None)
@given(
    e=st.floats(0.02, 0.95),
    theta=st.floats(-np.pi, np.pi),
    psi_star=st.floats(-np.pi, np.pi),
    fraction=st.floats(0.01, 0.9),
)
def test_random_impulses(e, theta, psi_star, fraction):
    """Any position and direction: the rate equations carry the orbit to the exact one."""
    low, high = ov.admissible_impulse(e, 2.0, theta, psi_star)
    du = fraction * float(high)
    # through a circle the rate equations are singular (integrate_impulse refuses it)
    assume(not ov.circularizes(e, 2.0, theta, psi_star, du))
    path = ov.impulse_exact(e, 2.0, theta, psi_star, np.linspace(0, du, 41))
    assume(path.e.min() > 0.01)  # a near pass through a circle is stiff in θ
    got = ov.integrate_impulse(e, 2.0, theta, psi_star, du)
    assert abs(got.e - path.e[-1]) < 1e-9
    assert abs(got.ell / path.ell[-1] - 1) < 1e-9
    assert abs(_wrap(got.theta - path.theta[-1])) < 1e-9


@pytest.mark.parametrize("psi_star_deg", [0.0, 20.0, 90.0, 150.0, -60.0, 180.0])
def test_admissible_interval_ends_at_escape_or_at_reversal(psi_star_deg):
    """At each end the energy or the horizontal speed (angular momentum) reaches zero."""
    e, ell, theta, psi_star = 0.5, 2.0, 0.3, np.radians(psi_star_deg)
    low, high = ov.admissible_impulse(e, ell, theta, psi_star)
    assert low < 0 < high
    r, v = conics.perifocal_state(0.5 * ell * (1 - e * e), e, theta)
    radial = r / np.linalg.norm(r)
    horizontal = np.array([-radial[1], radial[0]])
    direction = np.sin(psi_star) * radial + np.cos(psi_star) * horizontal
    for end in (low, high):
        v_end = v + end * direction
        energy, h_speed = conics.specific_energy(r, v_end), np.dot(v_end, horizontal)
        escapes = abs(energy) < 1e-12 and h_speed > 0
        reverses = abs(h_speed) < 1e-12 and energy < 0
        assert escapes or reverses


def test_circularizes_where_the_exact_orbit_is_a_circle():
    e, ell = 0.2, 1.5
    radial_speed = e * np.sqrt(2 / (ell * (1 - e * e)))
    assert ov.circularizes(e, ell, np.pi / 2, -np.pi / 2, radial_speed)
    out = ov.impulse_exact(e, ell, np.pi / 2, -np.pi / 2, radial_speed)
    assert out.e < 1e-14
    assert not ov.circularizes(e, ell, np.pi / 2, -np.pi / 2, 0.9 * radial_speed)
    with pytest.raises(ValueError, match="circular during the impulse"):
        ov.integrate_impulse(e, ell, np.pi / 2, -np.pi / 2, radial_speed)
    with pytest.raises(ValueError, match="circular during the impulse"):
        ov.integrate_impulse(0.3, 1.0, np.pi, 0.0, 0.3, method="euler")


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        (dict(e=1.0), r"e must lie in \(0, 1\) for a noncircular ellipse; got 1.0"),
        (dict(e=1.5), r"e must lie in \(0, 1\) for a noncircular ellipse; got 1.5"),
        (dict(e=-0.1), r"e must lie in \(0, 1\) for a noncircular ellipse; got -0.1"),
        (dict(e=0.0), r"e must lie in \(0, 1\) for a noncircular ellipse; got 0.0"),
        (dict(psi_star=3.2), r"psi_star must lie in \[-3.14159, 3.14159\]; got 3.2"),
        (dict(psi_star=-4.0), r"psi_star must lie in \[-3.14159, 3.14159\]; got -4.0"),
        (dict(theta=np.nan), "theta must be finite; got nan"),
        (dict(ell=np.inf), "ell must be finite; got inf"),
        (dict(ell=-1.0), r"ell must lie in \(0, inf\]; got -1.0"),
    ],
)
def test_bad_input_to_the_rates(kwargs, message):
    call = dict(e=0.5, ell=1.0, theta=0.3, psi_star=0.1) | kwargs
    with pytest.raises(ValueError, match=message):
        ov.element_rates(**call)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        (dict(e0=1.0), r"e0 must lie in \(0, 1\) for a noncircular ellipse; got 1.0"),
        (dict(psi_star=np.radians(181.0)), r"psi_star must lie in \[-3.14159, 3.14159\]"),
        (dict(delta_u=np.inf), "delta_u must be finite; got inf"),
        (dict(delta_u=2.0), r"delta_u must lie in \(-2.4\d+, 0.37\d+\) at this position"),
        (dict(method="rk4"), "method must be 'DOP853' or 'euler'; got 'rk4'"),
        (dict(step=0.0), r"step must lie in \(0, inf\]; got 0.0"),
    ],
)
def test_bad_input_to_the_integration(kwargs, message):
    call = dict(e0=0.5, ell0=1.0, theta0=0.0, psi_star=0.0, delta_u=0.1) | kwargs
    with pytest.raises(ValueError, match=message):
        ov.integrate_impulse(**call)
    if "method" not in kwargs and "step" not in kwargs:
        with pytest.raises(ValueError, match=message):
            ov.impulse_exact(**call)


def test_given_rates_are_integrated_in_place_of_the_library_ones():
    """The library's own rates passed as ``rates`` give the default integration; scaled
    rates give a different orbit, so the argument is used."""

    def library(e, ell, theta, psi_star):
        out = ov.element_rates(e, ell, theta, psi_star)
        return out.d_ell, out.d_theta, out.d_e

    def doubled(e, ell, theta, psi_star):
        return tuple(2 * r for r in library(e, ell, theta, psi_star))

    args = (np.array([0.3, 0.6]), 1.2, np.array([0.4, 2.5]), np.array([0.1, -0.2]), 0.05)
    default = ov.integrate_impulse(*args)
    given = ov.integrate_impulse(*args, rates=library)
    for a, b in zip(default, given, strict=True):
        np.testing.assert_allclose(a, b, rtol=1e-13, atol=1e-13)
    twice = ov.integrate_impulse(*args, rates=doubled)
    assert np.all(np.abs(twice.ell - default.ell) > 1e-3)
    with pytest.raises(ValueError, match="rates must be a callable"):
        ov.integrate_impulse(*args, rates=3.0)
