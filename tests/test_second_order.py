"""Tests of hodolib.relative.second_order: the closed-form second-order correction of Eades's
Appendix E against numerical integration of its equations and against the exact motion."""

import numpy as np
import pytest

from hodolib.relative import motion as rm
from hodolib.relative import second_order as so

RNG = np.random.default_rng(72)
#: Unit-size dimensionless states: radial, along-track, drift-free, out-of-plane, random.
STATES = np.vstack(
    [
        [1.0, 0, 0, 0, 0, 0],
        [0, 1.0, 0, 0, 0, 0],
        [0.5, 0.2, 0.1, 0.3, -1.0, 0.2],
        [0, 0, 0.6, 0, 0, 0.8],
        RNG.uniform(-1, 1, size=(4, 6)),
    ]
)


def test_matches_numerical_integration_of_E9():
    # DOP853 at rtol 1e-13 over two revolutions: global error well below 1e-10 of the scale.
    phi = np.linspace(0.05, 4 * np.pi, 30)
    _, second = so.integrate_second_order_equations(STATES, phi)
    closed = so.second_order_correction(STATES, phi[:, None])
    assert np.abs(closed - second).max() <= 1e-9 * np.abs(second).max()


def test_starts_from_rest():
    assert np.abs(so.second_order_correction(STATES, 0.0)).max() < 1e-13


def test_rates_are_derivatives_of_positions():
    # Central differences, step 1e-4: truncation O(h^2) ~ 1e-8 times the third derivative.
    phi, h = np.linspace(0.3, 9.0, 12), 1e-4
    plus = so.second_order_correction(STATES, (phi + h)[:, None])
    minus = so.second_order_correction(STATES, (phi - h)[:, None])
    rates = so.second_order_correction(STATES, phi[:, None])[..., 3:]
    np.testing.assert_allclose((plus - minus)[..., :3] / (2 * h), rates, atol=1e-6)


def test_quadratic_in_initial_state():
    phi = np.linspace(0, 7, 8)[:, None]
    lam = 3.7e-3
    np.testing.assert_allclose(
        so.second_order_correction(lam * STATES, phi),
        lam**2 * so.second_order_correction(STATES, phi),
        rtol=1e-12,
        atol=1e-18,
    )


def test_constants_K_eta_and_C_from_initial_conditions():
    k = so.second_order_constants(STATES)
    np.testing.assert_allclose(k["Keta"], -(k["K15"] + k["K17"]))
    np.testing.assert_allclose(k["C5"], -(k["K7"] + k["K10"] + 2 * k["K11"]))
    assert set(k) == set(so.SECOND_ORDER_CONSTANTS)


def test_error_against_exact_motion_is_third_order():
    # The linear error falls like eps^2, the corrected one like eps^3; fitted slopes over
    # a factor 9 in eps deviate from the orders by O(eps_max) ~ 1e-2 times a coefficient ratio.
    dirs = np.array([[0.5, 0.2, 0.1, 0.3, -1.0, 0.2], [0, 0, 0.6, 0.8, 0, 0]])
    seps = np.array([1e-3, 3e-3, 9e-3])
    t = np.array([np.pi, 2 * np.pi])
    lin, sec = [], []
    for e in seps:
        exact = rm.exact_relative_motion(e * dirs, t, 1.0, 1.0)
        lin.append(np.abs(rm.cw_propagate(e * dirs, t[:, None], 1.0) - exact).max(axis=(0, 2)))
        sec.append(
            np.abs(so.second_order_propagate(e * dirs, t[:, None], 1.0, 1.0) - exact).max(
                axis=(0, 2)
            )
        )
    order_lin = np.polyfit(np.log(seps), np.log(lin), 1)[0]
    order_sec = np.polyfit(np.log(seps), np.log(sec), 1)[0]
    np.testing.assert_allclose(order_lin, 2.0, atol=0.1)
    np.testing.assert_allclose(order_sec, 3.0, atol=0.1)


def test_dimensional_propagation_is_scale_free():
    n, a = 1.1e-3, 6878.137
    state0 = rm.dimensional_state(1e-3 * STATES[:3], n, a)
    t = np.array([0.0, 1000.0, 5000.0])[:, None]
    dimensional = so.second_order_propagate(state0, t, n, a)
    canonical = so.second_order_propagate(1e-3 * STATES[:3], n * t, 1.0, 1.0)
    np.testing.assert_allclose(
        dimensional, rm.dimensional_state(canonical, n, a), rtol=1e-12, atol=1e-12
    )


def test_broadcasting_shapes():
    assert so.second_order_correction(np.zeros(6), [0.0, 1.0, 2.0]).shape == (3, 6)
    assert so.second_order_correction(np.zeros((4, 6)), np.zeros((5, 1))).shape == (5, 4, 6)
    first, second = so.integrate_second_order_equations(np.zeros(6), [0.0, 1.0])
    assert first.shape == second.shape == (2, 6)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: so.second_order_correction(np.zeros(5), 0.0), "state0"),
        (lambda: so.second_order_correction(np.zeros(6), np.nan), "phi_T"),
        (lambda: so.second_order_correction(np.zeros((4, 6)), np.zeros(3)), "broadcast"),
        (lambda: so.second_order_propagate(np.zeros(6), 1.0, -1.0, 1.0), "n"),
        (lambda: so.second_order_propagate(np.zeros(6), 1.0, 1.0, 0.0), "a"),
        (lambda: so.integrate_second_order_equations(np.zeros(6), [-1.0]), "phi_T"),
        (lambda: so.integrate_second_order_equations(np.zeros((2, 2, 6)), [1.0]), "state0"),
    ],
)
def test_bad_input_raises(call, message):
    with pytest.raises(ValueError, match=message):
        call()
