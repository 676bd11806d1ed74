"""Tests of hodolib.twobody.integrator, the numerical reference, and of its agreement with the
analytic propagator hodolib.twobody.conics.propagate_kepler.

Agreement tolerance. DOP853 at rtol = atol = 1e-12 keeps the local error per step near
1e-12 relative; over the ~10**3 steps of an orbit the global error grows, chiefly along
the track (a tiny energy error changes the period, so the phase drifts linearly in time),
and it grows with eccentricity because the periapsis passage is fast. Measured over
200 random ellipses with e <= 0.9 propagated one period forward and one backward, the
largest relative difference in r or v was 3.6e-9; we assert 2e-8. The error grows like
(1 - e)**-2.5 (1.4e-6 at e = 0.99, asserted 5e-6 in its own test). Hyperbolas and the
parabola leave the focus and are integrated far more easily: measured <= 2e-12 over
|t| <= 2 pi, asserted 1e-10.
"""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hodolib.twobody import conics
from hodolib.twobody.integrator import integrate_two_body, two_body_acceleration

TAU = 2.0 * np.pi
EPS = np.finfo(float).eps


def relative_difference(a, b):
    """Largest |a - b| / |b| over the leading axes, vectors along the last."""
    return np.max(np.linalg.norm(a - b, axis=-1) / np.linalg.norm(b, axis=-1))


# ---------------------------------------------------------------------------
# the acceleration


def test_acceleration_is_inverse_square_and_attractive():
    r = np.array([[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, -3.0]])
    a = two_body_acceleration(r, mu=2.0)
    np.testing.assert_allclose(a, [[-2.0, 0, 0], [0, -0.5, 0], [0, 0, 2 / 9]], rtol=4 * EPS)
    # Scaling r by k divides |a| by k**2 in any direction, planar or not.
    rng = np.random.default_rng(3)
    r = rng.normal(size=(10, 2))
    np.testing.assert_allclose(
        two_body_acceleration(3.0 * r), two_body_acceleration(r) / 9.0, rtol=8 * EPS
    )


def test_acceleration_broadcasts_mu_per_state():
    a = two_body_acceleration([[1.0, 0.0], [1.0, 0.0]], mu=np.array([1.0, 3.0]))
    np.testing.assert_allclose(a, [[-1.0, 0.0], [-3.0, 0.0]])


# ---------------------------------------------------------------------------
# agreement with the analytic propagator


@given(
    p=st.floats(0.5, 2.0),
    e=st.floats(0.0, 0.9),
    inc=st.floats(0.0, np.pi),
    raan=st.floats(0.0, TAU),
    argp=st.floats(0.0, TAU),
    nu=st.floats(-np.pi, np.pi),
)
@settings(max_examples=15, deadline=None)
def test_integrator_agrees_with_kepler_over_one_period_each_way(p, e, inc, raan, argp, nu):
    mu = 1.0
    r0, v0 = conics.elements_to_state(p, e, inc, raan, argp, nu, mu)
    period = TAU * np.sqrt((p / (1 - e * e)) ** 3 / mu)
    t = np.linspace(-period, period, 9)
    r_num, v_num = integrate_two_body(r0, v0, t, mu)
    r_ana, v_ana = conics.propagate_kepler(r0, v0, t, mu)
    assert relative_difference(r_num, r_ana) <= 2e-8
    assert relative_difference(v_num, v_ana) <= 2e-8


@pytest.mark.parametrize("e", [1.0, 1.2, 3.0])
def test_integrator_agrees_with_kepler_on_open_orbits(e):
    r0, v0 = conics.elements_to_state(1.0, e, 0.4, 1.0, 2.0, -0.5)
    t = np.linspace(-TAU, TAU, 7)
    r_num, v_num = integrate_two_body(r0, v0, t)
    r_ana, v_ana = conics.propagate_kepler(r0, v0, t)
    assert relative_difference(r_num, r_ana) <= 1e-10
    assert relative_difference(v_num, v_ana) <= 1e-10


def test_stacked_states_agree_with_kepler_and_keep_their_shape():
    rng = np.random.default_rng(5)
    n = 12
    e = rng.uniform(0.0, 0.8, n)
    p = rng.uniform(0.6, 1.6, n)
    r0, v0 = conics.elements_to_state(
        p, e, rng.uniform(0, np.pi, n), rng.uniform(0, TAU, n), rng.uniform(0, TAU, n), 0.0
    )
    t = np.linspace(0.0, 12.0, 7)
    r_num, v_num = integrate_two_body(r0, v0, t)
    assert r_num.shape == v_num.shape == (7, n, 3)
    r_ana, v_ana = conics.propagate_kepler(r0, v0, t[:, None])
    assert relative_difference(r_num, r_ana) <= 2e-8
    assert relative_difference(v_num, v_ana) <= 2e-8


def test_planar_state_gives_planar_output():
    r, v = integrate_two_body([1.0, 0.0], [0.0, 1.1], [0.5, 1.0])
    assert r.shape == v.shape == (2, 2)
    r_ana, _ = conics.propagate_kepler([1.0, 0.0], [0.0, 1.1], np.array([0.5, 1.0]))
    assert relative_difference(r, r_ana) <= 1e-10


def test_high_eccentricity_needs_a_looser_tolerance():
    # The integrator's error grows like (1 - e)**-2.5 (measured over +-1 period from
    # periapsis: 2.7e-8 at e = 0.95, 1.4e-6 at 0.99, 4e-4 at 0.999): at periapsis the
    # relative step error is amplified into the small orbital energy, hence the period.
    e = 0.99
    r0, v0 = conics.elements_to_state(1.0, e, 0.3, 0.0, 0.0, 0.0)
    period = TAU * (1 / (1 - e**2)) ** 1.5
    t = np.linspace(-1.0, 1.0, 17) * period
    r_num, v_num = integrate_two_body(r0, v0, t)
    r_ana, v_ana = conics.propagate_kepler(r0, v0, t)
    assert relative_difference(r_num, r_ana) <= 5e-6
    assert relative_difference(v_num, v_ana) <= 5e-6


# ---------------------------------------------------------------------------
# the integrator on its own


def test_integrals_conserved_over_ten_orbits():
    # Energy and angular momentum computed here directly, not through hodolib.twobody.conics.
    r0, v0 = np.array([1.0, 0.1, 0.0]), np.array([0.0, 1.1, 0.2])
    t = np.linspace(0.0, 10 * TAU * 2.0, 40)
    r, v = integrate_two_body(r0, v0, t)

    def energy(r, v):
        return 0.5 * np.sum(v * v, axis=-1) - 1.0 / np.linalg.norm(r, axis=-1)

    h0 = np.cross(r0, v0)
    assert np.max(np.abs(energy(r, v) - energy(r0, v0))) <= 1e-10
    assert np.max(np.linalg.norm(np.cross(r, v) - h0, axis=-1)) <= 1e-10
    assert np.ptp(r[:, 0]) > 1.0  # it moved


def test_time_order_sign_and_repeats_are_accepted():
    r0, v0 = np.array([1.0, 0.0]), np.array([0.0, 1.2])
    t = np.array([3.0, -1.0, 0.0, 3.0, 1.5, -2.5])
    r, v = integrate_two_body(r0, v0, t)
    np.testing.assert_array_equal(r[2], r0)
    np.testing.assert_array_equal(v[2], v0)
    np.testing.assert_array_equal(r[0], r[3])
    # Each sample agrees with a call at that time alone (separate integrations).
    for k in (0, 1, 4, 5):
        rk, vk = integrate_two_body(r0, v0, [t[k]])
        np.testing.assert_allclose(r[k], rk[0], rtol=0, atol=1e-10)
        np.testing.assert_allclose(v[k], vk[0], rtol=0, atol=1e-10)
    r_ana, _ = conics.propagate_kepler(r0, v0, t)
    assert relative_difference(r, r_ana) <= 1e-10


def test_empty_times():
    r, v = integrate_two_body([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [])
    assert r.shape == v.shape == (0, 3)


def test_perturbing_acceleration_that_cancels_gravity_gives_uniform_field_motion():
    # Gravity cancelled plus a constant field g: r = r0 + v0 t + g t^2 / 2 exactly, and
    # DOP853 (order 8) integrates a quadratic without truncation error.
    g = np.array([0.01, -0.02, 0.005])
    seen = []

    def acceleration(t, r, v):
        seen.append(r.shape)
        return r / np.linalg.norm(r) ** 3 + g

    r0, v0 = np.array([2.0, 0.0, 0.0]), np.array([0.0, 0.3, 0.1])
    t = np.array([1.0, 5.0, -3.0])
    r, v = integrate_two_body(r0, v0, t, acceleration=acceleration)
    exact = r0 + v0 * t[:, None] + 0.5 * g * t[:, None] ** 2
    np.testing.assert_allclose(r, exact, rtol=0, atol=1e-12)
    np.testing.assert_allclose(v, v0 + g * t[:, None], rtol=0, atol=1e-12)
    assert set(seen) == {(3,)}


def test_perturbing_acceleration_on_stacked_states_and_work_energy():
    # A uniform field g has potential -g . r, so E - g . r is conserved under gravity + g.
    g = np.array([0.0, 0.003])
    shapes = []

    def acceleration(t, r, v):
        shapes.append(r.shape)
        return np.broadcast_to(g, r.shape)

    r0 = np.array([[1.0, 0.0], [0.0, 1.5]])
    v0 = np.array([[0.0, 1.0], [-0.8, 0.0]])
    t = np.linspace(0.0, 20.0, 21)
    r, v = integrate_two_body(r0, v0, t, acceleration=acceleration)
    assert set(shapes) == {(2, 2)}
    jacobi = 0.5 * np.sum(v * v, -1) - 1 / np.linalg.norm(r, axis=-1) - r @ g
    assert np.max(np.abs(jacobi - jacobi[0])) <= 1e-10
    # The field does change the orbit's energy, so the check above is not vacuous.
    energy = 0.5 * np.sum(v * v, -1) - 1 / np.linalg.norm(r, axis=-1)
    assert np.max(np.abs(energy - energy[0])) > 1e-3


# ---------------------------------------------------------------------------
# bad input


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"r0": [1.0, 0.0, 0.0, 0.0]}, r"r0 must have shape \(\.\.\., 2\) or \(\.\.\., 3\)"),
        ({"v0": [0.0, 1.0, 0.0]}, r"r0 and v0 must have the same shape; got \(2,\) and \(3,\)"),
        ({"r0": np.ones((2, 2, 2)), "v0": np.ones((2, 2, 2))}, r"\(dim,\) or \(n, dim\)"),
        ({"r0": [0.0, 0.0]}, r"r0 must be nonzero"),
        ({"v0": [np.nan, 1.0]}, r"v0 must be finite; got nan"),
        ({"t": [[1.0, 2.0]]}, r"t must be a 1-D array of times; got shape \(1, 2\)"),
        ({"t": [1.0, np.inf]}, r"t must be finite; got inf"),
        ({"mu": -1.0}, r"mu must lie in \(0, inf\]; got -1\.0"),
        ({"mu": [1.0, 2.0]}, r"mu must be a scalar; got shape \(2,\)"),
        ({"rtol": 0.0}, r"rtol must lie in \(0, inf\]; got 0\.0"),
        ({"atol": np.nan}, r"atol must be finite; got nan"),
        ({"acceleration": lambda t, r, v: np.zeros(3)}, r"must return an array of shape \(2,\)"),
    ],
)
def test_bad_input_raises_value_error(kwargs, message):
    args = {"r0": [1.0, 0.0], "v0": [0.0, 1.0], "t": [1.0]} | kwargs
    with pytest.raises(ValueError, match=message):
        integrate_two_body(**args)


def test_non_callable_acceleration_is_a_type_error():
    with pytest.raises(TypeError, match=r"acceleration must be callable"):
        integrate_two_body([1.0, 0.0], [0.0, 1.0], [1.0], acceleration=3.0)


def test_acceleration_bad_input():
    with pytest.raises(ValueError, match=r"r must be nonzero"):
        two_body_acceleration([[1.0, 0.0], [0.0, 0.0]])
    with pytest.raises(ValueError, match=r"mu must lie in \(0, inf\]; got 0\.0"):
        two_body_acceleration([1.0, 0.0], mu=0.0)


def test_collision_raises_runtime_error_with_solver_message():
    # Radial fall from rest reaches the centre at t = pi / (2 sqrt 2) ~ 1.11.
    with pytest.raises(RuntimeError, match=r"two-body integration failed: Required step size"):
        integrate_two_body([1.0, 0.0], [0.0, 0.0], [2.0])
