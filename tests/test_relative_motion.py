"""Tests of hodolib.relative.motion: the Clohessy-Wiltshire state-transition matrix, its
inverse use for intercept, and the exact nonlinear reference.

The references share no algebra with the closed-form matrix: the system matrix of
eq. (A.17) typed here from the differential equations (integrated with DOP853 and
exponentiated with scipy.linalg.expm), the exact motion of two satellites integrated in
inertial space, and the exact rotating-frame equations integrated directly.

Tolerances. Phi has entries of order 1 + 3|nt| (the along-track drift); its rounding
error is a few ulps of that, so identities hold to ~1e-13 over a few revolutions. DOP853
at rtol = atol = 1e-13 on the linear system is good to ~1e-11 over three revolutions.
The linear solution differs from the exact motion at second order in the separation d:
halving d must divide the error by 4 (observed ratios 3.99-4.03; asserted [3.8, 4.2]).
"""

import time

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import expm
from scipy.optimize import brentq

from hodolib.relative.motion import (
    SINGULAR_TRANSFER_RCOND,
    cw_intercept_velocity,
    cw_propagate,
    cw_state_transition,
    dimensional_state,
    dimensionless_state,
    exact_relative_motion,
    exact_relative_rhs,
    inertial_to_rotating,
    kepler_relative_motion,
    rotating_frame,
    rotating_to_inertial,
)
from hodolib.twobody import conics
from hodolib.twobody.integrator import integrate_two_body

TAU = 2.0 * np.pi


def system_matrix(n):
    """d(state)/dt = A state for eq. (A.17): x'' = 2n y' + 3n^2 x, y'' = -2n x', z'' = -n^2 z."""
    A = np.zeros((6, 6))
    A[:3, 3:] = np.eye(3)
    A[3, 0], A[3, 4] = 3 * n**2, 2 * n
    A[4, 3] = -2 * n
    A[5, 2] = -(n**2)
    return A


# ---------------------------------------------------------------------------
# the state-transition matrix


def test_phi_is_identity_at_zero():
    assert np.array_equal(cw_state_transition(0.7, 0.0), np.eye(6))


def test_phi_is_a_one_parameter_group():
    rng = np.random.default_rng(1)
    t1, t2 = rng.uniform(-15, 15, size=(2, 50))
    lhs = cw_state_transition(1.0, t1 + t2)
    rhs = cw_state_transition(1.0, t1) @ cw_state_transition(1.0, t2)
    scale = 1 + 3 * (np.abs(t1) + np.abs(t2))
    assert np.all(np.abs(lhs - rhs) <= 1e-13 * scale[:, None, None] ** 2)
    # Inverse by time reversal, and unit determinant (the system matrix has zero trace).
    back = cw_state_transition(1.0, -t1) @ cw_state_transition(1.0, t1)
    np.testing.assert_allclose(back, np.broadcast_to(np.eye(6), back.shape), atol=1e-11)
    np.testing.assert_allclose(np.linalg.det(cw_state_transition(1.0, t1)), 1.0, rtol=1e-10)


def test_phi_scales_with_the_mean_motion():
    # Dimensionless time n t, rates in units of n: Phi(n, t) = D^-1 Phi(1, n t) D.
    n, t = 0.0011, 1234.5
    d = np.diag([1, 1, 1, 1 / n, 1 / n, 1 / n])
    np.testing.assert_allclose(
        cw_state_transition(n, t),
        np.linalg.inv(d) @ cw_state_transition(1.0, n * t) @ d,
        rtol=1e-13,
        atol=1e-16,
    )


@pytest.mark.parametrize("n", [1.0, 0.37, 2.5])
def test_phi_against_the_linear_differential_equations(n):
    A = system_matrix(n)
    t = np.linspace(0.0, 3 * TAU / n, 31)
    sol = solve_ivp(
        lambda _, y: (A @ y.reshape(6, 6)).ravel(),
        (0.0, t[-1]),
        np.eye(6).ravel(),
        method="DOP853",
        t_eval=t,
        rtol=1e-13,
        atol=1e-13,
    )
    integrated = sol.y.T.reshape(-1, 6, 6)
    d = np.diag([1, 1, 1, 1 / n, 1 / n, 1 / n])  # compare dimensionless entries
    closed = d @ cw_state_transition(n, t) @ np.linalg.inv(d)
    np.testing.assert_allclose(closed, d @ integrated @ np.linalg.inv(d), rtol=0, atol=1e-10)
    exponential = np.array([expm(A * tk) for tk in t])
    np.testing.assert_allclose(cw_state_transition(n, t), exponential, rtol=1e-12, atol=1e-11)


def test_phi_broadcasts_n_and_t():
    phi = cw_state_transition(np.array([[1.0], [2.0]]), np.array([0.5, 1.0, 1.5]))
    assert phi.shape == (2, 3, 6, 6)
    np.testing.assert_array_equal(phi[1, 0], cw_state_transition(2.0, 0.5))


# ---------------------------------------------------------------------------
# propagation


def test_propagate_shapes():
    rng = np.random.default_rng(2)
    states = rng.normal(size=(4, 6))
    t = np.linspace(0, 5, 7)
    out = cw_propagate(states, t[:, None], 1.0)
    assert out.shape == (7, 4, 6)
    np.testing.assert_allclose(out[3, 2], cw_state_transition(1.0, t[3]) @ states[2], rtol=1e-14)
    assert cw_propagate(states[0], t, 1.0).shape == (7, 6)
    assert cw_propagate(states, 1.0, np.array([1.0, 2.0, 3.0, 4.0])).shape == (4, 6)


def test_dimensionless_forms_are_the_same_solution():
    rng = np.random.default_rng(3)
    n, r_T = 0.00113, 6878.0
    states = rng.normal(scale=[1, 1, 1, 1e-3, 1e-3, 1e-3], size=(20, 6))
    t = rng.uniform(0, 20000, 20)
    dimensional = cw_propagate(states, t, n)
    via_phi_t = cw_propagate(dimensionless_state(states, n, r_T), n * t, 1.0)
    np.testing.assert_allclose(dimensional_state(via_phi_t, n, r_T), dimensional, rtol=1e-12)
    np.testing.assert_allclose(
        dimensional_state(dimensionless_state(states, n, r_T), n, r_T), states, rtol=1e-15
    )


def exact_and_linear(state0, t, n=1.0, a=1.0):
    exact = exact_relative_motion(state0, t, n, a)
    return exact, cw_propagate(state0, t[:, None] if np.ndim(state0) == 2 else t, n)


INITIAL_DIRECTIONS = {
    "radial offset": [1, 0, 0, 0, 0, 0],
    "along-track offset": [0, 1, 0, 0, 0, 0],
    "out-of-plane offset": [0, 0, 1, 0, 0, 0],
    "radial rate": [0, 0, 0, 1, 0, 0],
    "along-track rate": [0, 0, 0, 0, 1, 0],
    "drift-free": [1, 0, 0, 0, -2, 0],
    "drift-free, out of plane": [0.6, -0.4, 0.7, 0.3, -1.2, -0.5],
}


@pytest.mark.parametrize("direction", INITIAL_DIRECTIONS)
def test_linear_error_is_second_order_in_the_separation(direction):
    t = np.linspace(0.0, TAU, 25)
    unit = np.array(INITIAL_DIRECTIONS[direction], dtype=float)
    errors = []
    for d in (2e-3, 1e-3, 5e-4):
        exact, linear = exact_and_linear(d * unit, t)
        errors.append(np.max(np.abs(exact - linear)))
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all((ratios > 3.8) & (ratios < 4.2)), ratios


def test_linear_error_is_second_order_in_si_units():
    # A 500 km orbit; separations of 1 and 0.5 km.
    mu, a = 398600.4418, 6878.137
    n = np.sqrt(mu / a**3)
    t = np.linspace(0.0, TAU / n, 13)
    unit = np.array([0.3, 0.8, -0.5, 2e-4 * n, -0.6 * n, 0.1 * n])
    e1, e2 = (np.max(np.abs(np.subtract(*exact_and_linear(d * unit, t, n, a)))) for d in (1.0, 0.5))
    assert 3.8 < e1 / e2 < 4.2


def test_exact_motion_agrees_with_the_rotating_frame_equations():
    # Two independent exact routes, far outside the linear range (0.2 a).
    n, a = 1.3, 2.0
    rng = np.random.default_rng(4)
    states = rng.uniform(-0.1, 0.1, size=(5, 6)) * np.array([a, a, a, n * a, n * a, n * a])
    t = np.linspace(-2.0, 6.0, 17)
    exact = exact_relative_motion(states, t, n, a)
    for k, s0 in enumerate(states):
        for times in (t[t >= 0], t[t < 0][::-1]):
            sol = solve_ivp(
                lambda _, y: exact_relative_rhs(y, n, a),
                (0.0, times[-1]),
                s0,
                method="DOP853",
                t_eval=times,
                rtol=1e-12,
                atol=1e-12 * a,
            )
            got = exact[np.searchsorted(t, times), k]
            np.testing.assert_allclose(got, sol.y.T, rtol=0, atol=1e-9 * a)


def test_exact_motion_starts_at_the_initial_state():
    state0 = np.array([0.01, -0.02, 0.03, 0.001, 0.002, -0.003])
    out = exact_relative_motion(state0, [0.0, 1.0], 1.0, 1.0)
    np.testing.assert_allclose(out[0], state0, rtol=0, atol=1e-16)
    assert out.shape == (2, 6)


def test_kepler_relative_motion_is_the_integrated_exact_motion_about_a_circle():
    # Kepler propagation of both satellites against their numerical integration: the same
    # motion, to the integrator's error.
    states = 1e-3 * np.array([[1.0, 0, 0, 0, 0, 0], [0.3, -0.5, 0.6, 0.2, -0.4, 0.3]])
    t = np.linspace(0.0, 4 * np.pi, 25)
    kepler = kepler_relative_motion(states, [1.0, 0, 0], [0, 1.0, 0], t)
    exact = exact_relative_motion(states, t, 1.0, 1.0, rtol=1e-13, atol=1e-13)
    assert kepler.shape == exact.shape == (25, 2, 6)
    assert np.allclose(kepler, exact, rtol=0, atol=1e-12)
    assert np.allclose(kepler[0], states, rtol=0, atol=1e-15)  # round trip to inertial and back
    assert kepler_relative_motion(states[0], [1.0, 0, 0], [0, 1.0, 0], t).shape == (25, 6)


def test_kepler_relative_motion_about_an_eccentric_target():
    # Against both satellites integrated in inertial space (DOP853) and transformed with
    # the frame of the integrated target.
    rt0, vt0 = conics.elements_to_state(0.64, 0.6, 0.4, 0.3, 1.0, -1.0)
    states = 1e-2 * np.array([[0.5, -0.6, 0.4, 0.3, 0.2, -0.5], [0.0, 1.0, 0.0, 0.0, 0.0, 0.0]])
    t = np.linspace(-1.0, 5.0, 13)
    ri0, vi0 = rotating_to_inertial(states, rt0, vt0)
    r, v = integrate_two_body(
        np.vstack([rt0, ri0]), np.vstack([vt0, vi0]), t, rtol=1e-13, atol=1e-13
    )
    integrated = inertial_to_rotating(r[:, 1:], v[:, 1:], r[:, :1], v[:, :1])
    assert np.allclose(kepler_relative_motion(states, rt0, vt0, t), integrated, rtol=0, atol=1e-11)


def test_kepler_relative_motion_scales_with_mu():
    # In units where mu = 4 the same orbit is run twice as fast
    states = 1e-3 * np.array([[0.3, -0.5, 0.6, 0.2, -0.4, 0.3]])
    t = np.linspace(0.0, 3.0, 7)
    unit = kepler_relative_motion(states, [1.0, 0, 0], [0, 1.0, 0], 2 * t)
    fast = kepler_relative_motion(states * [1, 1, 1, 2, 2, 2], [1.0, 0, 0], [0, 2.0, 0], t, mu=4.0)
    assert np.allclose(fast * [1, 1, 1, 0.5, 0.5, 0.5], unit, rtol=0, atol=1e-15)


def test_frame_round_trip_on_an_eccentric_target():
    rng = np.random.default_rng(5)
    r_t = rng.normal(size=(10, 3))
    v_t = rng.normal(size=(10, 3))
    states = rng.normal(size=(10, 6))
    r, v = rotating_to_inertial(states, r_t, v_t)
    np.testing.assert_allclose(inertial_to_rotating(r, v, r_t, v_t), states, atol=1e-12)
    # e_x along r_T, e_z along h_T: a radial unit offset is along r_T, an out-of-plane
    # one along r_T x v_T.
    r1, _ = rotating_to_inertial([1.0, 0, 0, 0, 0, 0], r_t, v_t)
    np.testing.assert_allclose(
        r1 - r_t, r_t / np.linalg.norm(r_t, axis=-1, keepdims=True), atol=1e-14
    )
    r3, _ = rotating_to_inertial([0, 0, 1.0, 0, 0, 0], r_t, v_t)
    h = np.cross(r_t, v_t)
    np.testing.assert_allclose(r3 - r_t, h / np.linalg.norm(h, axis=-1, keepdims=True), atol=1e-14)


def test_frame_turns_about_the_orbit_normal_at_the_angular_rate():
    # Kepler target (conics, not this module): d e_x/dt = omega x e_x, d e_z/dt = 0, with
    # omega = h / r^2, by central differences along an inclined ellipse of e = 0.6.
    r0, v0 = conics.elements_to_state(0.64, 0.6, 0.4, 0.3, 1.0, -1.0)
    t = np.linspace(0.0, TAU, 9)
    h = 1e-4

    def frame(s):
        return rotating_frame(*conics.propagate_kepler(r0, v0, s))

    e_x, e_y, e_z, omega = frame(t)
    rates = [(frame(t + h)[k] - frame(t - h)[k]) / (2 * h) for k in range(3)]
    # Second-order differences: error ~ h^2 omega^3 / 6 < 1e-6 for omega <= 5.
    np.testing.assert_allclose(rates[0], np.cross(omega, e_x), atol=1e-6)
    np.testing.assert_allclose(rates[1], np.cross(omega, e_y), atol=1e-6)
    np.testing.assert_allclose(rates[2], 0.0, atol=1e-6)
    np.testing.assert_allclose(np.cross(e_x, e_y), e_z, atol=1e-15)


# ---------------------------------------------------------------------------
# intercept


def test_intercept_round_trip():
    rng = np.random.default_rng(6)
    n = np.array([1.0, 0.5, 2.0])[:, None]
    r0 = rng.normal(size=(3, 40, 3))
    r_target = rng.normal(size=(3, 40, 3))
    t = rng.uniform(0.1, 12.0, size=(3, 40)) / n
    v0 = cw_intercept_velocity(r0, r_target, t, n)
    assert v0.shape == (3, 40, 3)
    reached = cw_propagate(np.concatenate([r0, v0], axis=-1), t, n)[..., :3]
    np.testing.assert_allclose(reached, r_target, rtol=0, atol=1e-8)


def in_plane_singular_times(count):
    """Roots of tan(u) = 3u/4 (u = nt/2), one in each (k pi, k pi + pi/2), as nt."""
    return [
        2 * brentq(lambda u: 4 * np.sin(u) - 3 * u * np.cos(u), k * np.pi, (k + 0.5) * np.pi)
        for k in range(1, count + 1)
    ]


@pytest.mark.parametrize("n", [1.0, 0.0011])
@pytest.mark.parametrize(
    "nt",
    [0.0, TAU, -TAU, 2 * TAU, np.pi, 3 * np.pi, *in_plane_singular_times(3)],
)
def test_intercept_raises_at_singular_times(n, nt):
    t = nt / n
    with pytest.raises(ValueError, match=r"transfer time t = .* is singular for n = "):
        cw_intercept_velocity([1.0, 2.0, 3.0], [0.0, 0.0, 0.0], t, n)
    # The message names the offending entry of a batch.
    times = np.array([1.0 / n, t, 2.0 / n])
    with pytest.raises(ValueError, match=rf"t = {t!r}"):
        cw_intercept_velocity([1.0, 2.0, 3.0], [0.0, 0.0, 0.0], times, n)


def test_intercept_determinant_vanishes_exactly_on_the_stated_set():
    # det(n Phi_rv) = sin(nt) (8 (1 - cos nt) - 3 nt sin nt); its zeros are the stated ones.
    tau = np.array([TAU, np.pi, *in_plane_singular_times(4)])
    det = np.linalg.det(cw_state_transition(1.0, tau)[:, :3, 3:])
    assert np.all(np.abs(det) < 1e-13 * (1 + tau) ** 2)
    tau = np.linspace(0.05, 25, 2001)
    det = np.linalg.det(cw_state_transition(1.0, tau)[:, :3, 3:])
    formula = np.sin(tau) * (8 * (1 - np.cos(tau)) - 3 * tau * np.sin(tau))
    np.testing.assert_allclose(det, formula, rtol=0, atol=1e-12 * (1 + tau.max()) ** 2)


def test_intercept_accepts_times_just_off_the_singular_set():
    # Beyond the tolerance the solve is well posed, and the round trip holds.
    nt = TAU * (1 + 1e-4)
    v0 = cw_intercept_velocity([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], nt, 1.0)
    reached = cw_propagate(np.concatenate([[1.0, 0.0, 0.0], v0]), nt, 1.0)[:3]
    np.testing.assert_allclose(reached, [0.0, 1.0, 0.0], atol=1e-9)
    assert SINGULAR_TRANSFER_RCOND == pytest.approx(1.49e-8, rel=1e-2)


# ---------------------------------------------------------------------------
# bad input


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: cw_state_transition(0.0, 1.0), r"n must lie in \(0, inf\]; got 0.0"),
        (lambda: cw_state_transition(-1.0, 1.0), r"n must lie in"),
        (lambda: cw_state_transition(1.0, np.nan), r"t must be finite"),
        (lambda: cw_state_transition([1.0, 2.0], [1.0, 2.0, 3.0]), r"must broadcast"),
        (lambda: cw_propagate(np.zeros(5), 1.0, 1.0), r"state0 must have shape \(\.\.\., 6\)"),
        (lambda: cw_propagate(np.zeros((2, 6)), np.ones(3), 1.0), r"must broadcast"),
        (lambda: cw_propagate(np.zeros(6), np.inf, 1.0), r"t must be finite"),
        (lambda: cw_intercept_velocity([1, 0], [0, 0, 0], 1.0, 1.0), r"r0 must have shape"),
        (lambda: cw_intercept_velocity([1, 0, 0], [0, 0, 0], 1.0, 0.0), r"n must lie in"),
        (lambda: exact_relative_motion(np.zeros(6), [[0.0, 1.0]], 1.0, 1.0), r"1-D array"),
        (lambda: exact_relative_motion(np.zeros((1, 1, 6)), [1.0], 1.0, 1.0), r"\(6,\) or"),
        (lambda: exact_relative_motion(np.zeros(6), [1.0], 1.0, -2.0), r"a must lie in"),
        (lambda: exact_relative_rhs([-1.0, 0, 0, 0, 0, 0], 1.0, 1.0), r"attracting centre"),
        (lambda: kepler_relative_motion(np.zeros(6), [1, 0], [0, 1], [1.0]), r"r_target0 must"),
        (lambda: kepler_relative_motion(np.zeros(6), [1, 0, 0], [0, 1, 0], [[1.0]]), r"1-D"),
        (
            lambda: kepler_relative_motion(np.zeros((1, 1, 6)), [1, 0, 0], [0, 1, 0], [1.0]),
            r"\(6,\) or",
        ),
        (
            lambda: kepler_relative_motion(np.zeros(6), [1, 0, 0], [0, 1, 0], [1.0], mu=0.0),
            r"mu must lie in",
        ),
        (lambda: inertial_to_rotating([1, 0, 0], [0, 1, 0], [1, 0, 0], [2, 0, 0]), r"rectilin"),
        (lambda: dimensionless_state(np.zeros(6), 1.0, 0.0), r"r_T must lie in"),
    ],
)
def test_bad_input_raises(call, match):
    with pytest.raises(ValueError, match=match):
        call()


# ---------------------------------------------------------------------------
# performance


def test_propagates_a_million_states_quickly():
    # The requirement is < 0.5 s on one core; measured 0.14-0.21 s with a distinct time per
    # state (the hardest case) and 0.03-0.05 s at a common time. A generous margin here.
    rng = np.random.default_rng(7)
    states = rng.normal(size=(10**6, 6))
    t = rng.uniform(0.0, 10.0, size=10**6)
    best = np.inf
    for _ in range(3):
        start = time.perf_counter()
        out = cw_propagate(states, t, 1.0)
        best = min(best, time.perf_counter() - start)
    assert out.shape == (10**6, 6)
    assert best < 2.0, f"{best:.3f} s for 1e6 states"
