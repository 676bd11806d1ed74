"""Tests of hodolib.relative.thrusting: the constant-thrust linear solution against the matrix
exponential of the thrusting equations (D.1), the intercept thrust against propagation,
and the linear solution against the exact thrusting motion (second order)."""

import numpy as np
import pytest
from scipy.linalg import expm

from hodolib.relative import motion as rm
from hodolib.relative import thrusting as th


def augmented_exponential(n, t):
    """exp of the augmented system [[A, B], [0, 0]] t: its upper-right 6 x 3 block is the
    forced response int_0^t exp(A (t - s)) B ds to a constant input (Van Loan)."""
    a = np.zeros((9, 9))
    a[:3, 3:6] = np.eye(3)
    a[3, 0], a[3, 4] = 3 * n**2, 2 * n
    a[4, 3] = -2 * n
    a[5, 2] = -(n**2)
    a[3:6, 6:9] = np.eye(3)
    return expm(a * t)


@pytest.mark.parametrize(
    "n, t", [(1.0, 0.3), (1.0, 7.9), (2.5e-3, 900.0), (1.0, -2.0), (1.0, 1e-3)]
)
def test_response_matches_matrix_exponential(n, t):
    full = augmented_exponential(n, t)
    gamma = th.thrust_response_matrix(n, t)
    # Entries of Gamma scale as t**2 (positions) and t (rates): compare relative to those.
    scale = np.r_[np.full(3, t * t), np.full(3, abs(t))][:, None]
    np.testing.assert_allclose(gamma / scale, full[:6, 6:] / scale, rtol=0, atol=1e-11)
    np.testing.assert_allclose(rm.cw_state_transition(n, t), full[:6, :6], atol=1e-9)


def test_small_angle_series_keeps_relative_accuracy():
    # phi - sin(phi) at phi = 1e-4 is 1.7e-13: the direct difference keeps ~3 digits only.
    phi = np.array([1e-6, 1e-4, 0.05, 0.0999, 0.1001])
    gamma = th.thrust_response_matrix(1.0, phi)
    exact = np.array([float(augmented_exponential(1.0, p)[0, 7]) for p in phi])
    np.testing.assert_allclose(gamma[:, 0, 1], exact, rtol=1e-12)


def test_propagate_is_linear_and_vectorised():
    rng = np.random.default_rng(5)
    states, thrusts = rng.normal(size=(4, 6)), rng.normal(size=(4, 3))
    t = np.linspace(-3, 9, 7)
    out = th.thrusting_propagate(states, thrusts, t[:, None], 1.3)
    assert out.shape == (7, 4, 6)
    parts = th.thrusting_propagate(states, 0 * thrusts, t[:, None], 1.3) + th.thrusting_propagate(
        0 * states, thrusts, t[:, None], 1.3
    )
    np.testing.assert_allclose(out, parts, atol=1e-12)
    np.testing.assert_allclose(th.thrusting_propagate(states, thrusts, 0.0, 1.3), states)


def test_dimensionless_form_is_the_dimensional_one_with_n_1():
    n, r_T = 1.1e-3, 6878.137
    state = np.array([0.7, -2.0, 0.3, 1e-3, -4e-4, 2e-4])
    thrust = np.array([2e-6, -1e-6, 5e-7])
    t = np.array([100.0, 3000.0, 9000.0])
    dim = th.thrusting_propagate(state, thrust, t[:, None], n)
    nd = th.thrusting_propagate(
        rm.dimensionless_state(state, n, r_T),
        th.dimensionless_thrust(thrust, n, r_T),
        n * t[:, None],
        1.0,
    )
    np.testing.assert_allclose(rm.dimensional_state(nd, n, r_T), dim, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(
        th.dimensional_thrust(th.dimensionless_thrust(thrust, n, r_T), n, r_T), thrust
    )


def test_intercept_thrust_nulls_the_displacement():
    rng = np.random.default_rng(7)
    states = rng.normal(size=(5, 6))
    t = np.array([0.4, 2.0, 4.0, 9.0, 20.0])
    thrust = th.intercept_thrust(states, t, 1.0)
    final = th.thrusting_propagate(states, thrust, t, 1.0)
    np.testing.assert_allclose(final[:, :3], 0.0, atol=1e-11 * np.abs(states).max() * 400)
    assert np.abs(final[:, 3:]).max() > 1e-3  # the speeds at intercept are not zero


@pytest.mark.parametrize("t", [2 * np.pi, 0.0, -4 * np.pi])
def test_intercept_thrust_rejects_singular_times(t):
    with pytest.raises(ValueError, match="is singular for n"):
        th.intercept_thrust(np.ones(6), t, 1.0)


@pytest.mark.parametrize(
    "call, match",
    [
        (
            lambda: th.thrusting_propagate(np.zeros(5), np.zeros(3), 1.0, 1.0),
            "state0 must have shape",
        ),
        (
            lambda: th.thrusting_propagate(np.zeros(6), np.zeros(3), 1.0, -1.0),
            r"n must lie in \(0, inf\]",
        ),
        (
            lambda: th.thrusting_propagate(np.zeros(6), [np.nan, 0, 0], 1.0, 1.0),
            "thrust must be finite",
        ),
        (
            lambda: th.thrusting_propagate(np.zeros((2, 6)), np.zeros((3, 3)), 1.0, 1.0),
            "must broadcast",
        ),
        (lambda: th.dimensionless_thrust([1.0, 0, 0], 1.0, 0.0), r"r_T must lie in \(0, inf\]"),
        (
            lambda: th.exact_thrusting_motion(np.zeros(6), np.zeros(3), [[1.0]], 1.0, 1.0),
            "1-D array",
        ),
    ],
)
def test_bad_input_raises(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_exact_motion_without_thrust_is_the_coasting_reference():
    state = np.array([1e-3, -2e-3, 5e-4, 2e-4, -1e-3, 0.0])
    t = np.array([0.0, 1.0, 5.0])
    np.testing.assert_allclose(
        th.exact_thrusting_motion(state, np.zeros(3), t, 1.0, 1.0),
        rm.exact_relative_motion(state, t, 1.0, 1.0),
        atol=1e-13,
    )


def test_linear_error_is_second_order_in_separation_and_thrust():
    # Separation and thrust both scale with delta: the neglected terms are O(delta**2), so
    # halving delta quarters the error (measured order within 0.1 of 2).
    base_state = np.array([[1.0, -2.0, 0.5, 0.3, -1.0, 0.2], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]])
    base_thrust = np.array([[0.2, -0.3, 0.1], [1.0, 1.0, 1.0]])
    t = np.array([np.pi, 2 * np.pi])
    errors = []
    for delta in (2e-3, 1e-3):
        exact = th.exact_thrusting_motion(delta * base_state, delta * base_thrust, t, 1.0, 1.0)
        linear = th.thrusting_propagate(delta * base_state, delta * base_thrust, t[:, None], 1.0)
        errors.append(np.abs(exact - linear).max(axis=(0, 2)))
    order = np.log2(errors[0] / errors[1])
    np.testing.assert_allclose(order, 2.0, atol=0.1)


def test_exact_thrust_direction_follows_the_rotating_axes():
    # A constant along-track thrust on a circular target's frame, in dimensional units:
    # the exact model and the linear one agree to second order (checked in physical units).
    n, a = 1.1e-3, 6878.137
    thrust = np.array([0.0, 1e-7, 0.0])  # 0.1 mm/s**2
    t = np.array([2000.0, 5000.0])
    exact = th.exact_thrusting_motion(np.zeros(6), thrust, t, n, a)
    linear = th.thrusting_propagate(np.zeros(6), thrust, t, n)
    assert np.abs(exact - linear)[:, :3].max() < 1e-3 * np.abs(linear[:, :3]).max()


def test_scaled_exact_motion_tends_to_the_linear_solution():
    # In the units of the unit case the exact motion differs from the linear one by
    # O(scale): halving the scale halves the difference (first order within 5%).
    state0 = np.array([[0.0, 0.0, 0.0, 1.0, 0.5, 0.2], [0.3, -0.2, 0.1, 0.0, 0.0, 0.0]])
    tau = np.array([0.0, 0.0, 0.0])
    phi = np.linspace(0.0, 2 * np.pi, 9)
    for thrust in (tau, np.array([0.2, -0.1, 0.3])):
        linear = th.thrusting_propagate(state0, thrust, phi[:, None], 1.0)
        diffs = [
            np.abs(th.scaled_exact_motion(state0, thrust, phi, s) - linear).max()
            for s in (1e-4, 5e-5)
        ]
        assert diffs[0] / diffs[1] == pytest.approx(2.0, rel=0.05)
    coasting = th.scaled_exact_motion(state0, tau, phi, 1e-3)
    np.testing.assert_allclose(
        coasting, rm.exact_relative_motion(1e-3 * state0, phi, 1.0, 1.0) / 1e-3, atol=1e-12
    )
    with pytest.raises(ValueError, match="scale must lie in"):
        th.scaled_exact_motion(state0, tau, phi, -1.0)


def test_symbolic_solution_is_the_library_propagation():
    # The dsolve solution and the matrix form of the library share no algebra.
    import sympy as sp

    sol = th.symbolic_solution()
    fn = sp.lambdify((sol["phi"], *sol["state0"], *sol["taus"]), sol["solution"])
    rng = np.random.default_rng(5)
    state0, tau = rng.normal(size=6), rng.normal(size=3)
    for phi in (0.0, 0.7, 5.3):
        expected = th.thrusting_propagate(state0, tau, phi, 1.0)
        np.testing.assert_allclose(fn(phi, *state0, *tau), expected, rtol=1e-12, atol=1e-12)


def test_symbolic_solution_satisfies_the_thrusting_equations():
    import sympy as sp

    sol = th.symbolic_solution()
    phi, (tx, te, tz) = sol["phi"], sol["taus"]
    x, y, z, xd, yd, zd = sol["solution"]
    residuals = (
        xd.diff(phi) - 2 * yd - 3 * x - tx,
        yd.diff(phi) + 2 * xd - te,
        zd.diff(phi) + z - tz,
    )
    assert all(sp.simplify(r) == 0 for r in residuals)
    assert th.symbolic_solution() is sol


def test_integrated_linear_equations_match_the_closed_form():
    rng = np.random.default_rng(9)
    state0, tau = rng.normal(size=(3, 6)), rng.normal(size=(3, 3))
    phi = np.linspace(0.0, 4 * np.pi, 9)
    out = th.integrate_linear_thrusting(state0, tau, phi)
    assert out.shape == (9, 3, 6)
    expected = th.thrusting_propagate(state0, tau, phi[:, None], 1.0)
    np.testing.assert_allclose(out, expected, atol=1e-10 * np.abs(expected).max())


def test_integrate_linear_thrusting_rejects_mismatched_thrusts():
    with pytest.raises(ValueError, match="does not match state0"):
        th.integrate_linear_thrusting(np.zeros((2, 6)), np.zeros((3, 3)), [0.0, 1.0])
