"""Ejected objects, intercept schedules and the small-arc approximation against the exact
two-body motion of both satellites."""

import numpy as np
import pytest
from scipy.optimize import brentq

from hodolib.relative import intercept as ic
from hodolib.relative import motion as rm

RNG = np.random.default_rng(72)


def test_ejected_object_is_the_linear_solution_and_broadcasts():
    impulses = RNG.normal(size=(4, 3))
    phi = np.linspace(-1.0, 7.0, 5)
    states = ic.ejected_object_state(impulses, phi[:, None], position=[0.1, -0.2, 0.3])
    assert states.shape == (5, 4, 6)
    state0 = np.concatenate([np.broadcast_to([0.1, -0.2, 0.3], (4, 3)), impulses], axis=-1)
    np.testing.assert_allclose(states, rm.cw_propagate(state0, phi[:, None], 1.0), atol=1e-14)


def test_ejected_object_error_against_exact_motion_is_second_order():
    # Halving the impulse must quarter the error of the linear solution (the neglected
    # terms are quadratic in the separation); 10% allows the cubic terms at 1e-4.
    phi = np.linspace(0.0, 2.0 * np.pi, 41)
    unit = np.array([[1.0, 0, 0], [0, 1.0, 0], [1.0, 1.0, 0], [1.0, 0, 1.0], [0, 1.0, 1.0]])
    errors = []
    for scale in (1e-4, 5e-5):
        state0 = np.concatenate([np.zeros((5, 3)), scale * unit], axis=-1)
        exact = rm.exact_relative_motion(state0, phi, 1.0, 1.0)
        errors.append(np.abs(ic.ejected_object_state(scale * unit, phi[:, None]) - exact))
    ratio = errors[0].max(axis=(0, 2)) / errors[1].max(axis=(0, 2))
    np.testing.assert_allclose(ratio, 4.0, rtol=0.1)


@pytest.mark.parametrize("phi_star", [0.3, 1.5, 4.0])
def test_intercept_miss_distance_scales_as_separation_squared(phi_star):
    directions = np.array([[1.0, 0, 0], [0, -1.0, 0], [0.6, 0.8, 0], [0.3, -0.5, 0.6]])
    misses = []
    for delta in (1e-4, 5e-5):
        r0 = delta * directions
        v0 = ic.intercept_velocity(r0, phi_star, 1.0)
        exact = rm.exact_relative_motion(np.concatenate([r0, v0], -1), [0, phi_star], 1.0, 1.0)
        misses.append(np.linalg.norm(exact[-1, :, :3], axis=-1) / delta)
    # The linear arc reaches the target exactly; the exact arc misses by O(delta^2), so the
    # miss over delta halves with delta (10%: the cubic terms at delta = 1e-4).
    np.testing.assert_allclose(misses[0] / misses[1], 2.0, rtol=0.1)


def test_impulse_schedule_brings_the_interceptor_to_rest_at_the_target():
    state0 = np.array([[1e-4, -2e-4, 0.5e-4, 1e-4, 0.0, -1e-4], [0, -1e-4, 0, 0, 0, 0]])
    dv0, dvf = ic.impulse_schedule(state0, 2.0, 1.0)
    after = state0.copy()
    after[:, 3:] += dv0
    linear = rm.cw_propagate(after, 2.0, 1.0)
    np.testing.assert_allclose(linear[:, :3], 0.0, atol=1e-18)
    np.testing.assert_allclose(linear[:, 3:] + dvf, 0.0, atol=1e-18)
    exact = rm.exact_relative_motion(after, [0.0, 2.0], 1.0, 1.0)[-1]
    # The final relative state of the real motion is of second order: |state| ~ 1e-8.
    assert np.abs(exact[:, 3:] + dvf).max() < 20 * 1e-8


def test_small_arc_is_the_leading_term_of_the_intercept_velocity():
    r0 = RNG.normal(size=(6, 3))
    errors = [
        np.abs(ic.small_arc_intercept_velocity(r0, t, 1.0) - ic.intercept_velocity(r0, t, 1.0))
        for t in (0.02, 0.01)
    ]
    # In plane the printed form leaves out the terms of first order in t*: the error halves.
    ratio = errors[0][:, :2].max() / errors[1][:, :2].max()
    assert abs(ratio - 2.0) < 0.01
    # Out of plane it keeps them: the error falls as t*^3.
    ratio_z = errors[0][:, 2].max() / errors[1][:, 2].max()
    assert abs(ratio_z - 8.0) < 0.05


def test_small_arc_dimensional_and_dimensionless_forms_agree():
    n, r_T = 1.1e-3, 6878.0
    r0 = np.array([0.3, -1.2, 0.4])
    dimensional = ic.small_arc_intercept_velocity(r0, 50.0, n)
    dimensionless = ic.small_arc_intercept_velocity(r0 / r_T, n * 50.0, 1.0)
    np.testing.assert_allclose(dimensional / (r_T * n), dimensionless, rtol=1e-13)


def test_bad_input_raises():
    with pytest.raises(ValueError, match="t_star must be != 0"):
        ic.small_arc_intercept_velocity([1.0, 0, 0], [0.1, 0.0], 1.0)
    with pytest.raises(ValueError, match="singular"):
        # The in-plane root of tan(phi/2) = 3 phi / 8 in (2 pi, 3 pi).
        root = brentq(lambda p: np.tan(p / 2) - 3 * p / 8, 2 * np.pi + 0.1, 3 * np.pi - 1e-9)
        ic.intercept_velocity([1.0, 0, 0], root, 1.0)
    with pytest.raises(ValueError, match="singular"):
        ic.impulse_schedule(np.zeros(6) + 1e-3, np.pi, 1.0)
    with pytest.raises(ValueError, match="impulse must have shape"):
        ic.ejected_object_state([1.0, 0.0], 1.0)
    with pytest.raises(ValueError, match="phi_T must be finite"):
        ic.ejected_object_state([1.0, 0.0, 0.0], np.nan)
    with pytest.raises(ValueError, match="n must lie in"):
        ic.small_arc_intercept_velocity([1.0, 0, 0], 0.1, -1.0)


def test_exact_intercept_meets_the_target_and_is_linear_to_second_order():
    r0 = np.array([[1.0, 0.0, 0.0], [0.3, -0.5, 0.6], [0.0, -1.0, 0.0]])
    angles = np.array([0.3, 1.5, 4.0])
    gaps = []
    for d in (1e-4, 5e-5):
        v0, arrival = ic.exact_intercept(d * r0, angles, miss=3e-14)
        # flown again, each start alone, it meets the target at its own transfer angle
        for k in range(len(r0)):
            end = rm.exact_relative_motion(
                np.r_[d * r0[k], v0[k]], [0.0, angles[k]], 1.0, 1.0, rtol=1e-13, atol=1e-13
            )[-1]
            assert np.abs(end[:3]).max() < 1e-13
            np.testing.assert_allclose(end[3:], arrival[k], atol=1e-12)
        gaps.append(np.abs(v0 - ic.intercept_velocity(d * r0, angles, 1.0)).max())
    # the linear intercept velocity is wrong at second order in the separation
    assert abs(np.log2(gaps[0] / gaps[1]) - 2.0) < 0.01


def test_exact_intercept_bad_input_raises():
    with pytest.raises(ValueError, match="phi_star must be a positive scalar"):
        ic.exact_intercept([1e-4, 0.0, 0.0], 0.0)
    with pytest.raises(ValueError, match="phi_star must be a positive scalar"):
        ic.exact_intercept([[1e-4, 0.0, 0.0]] * 2, [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="did not converge"):
        ic.exact_intercept([1e-4, 0.0, 0.0], 1.0, miss=1e-30, max_iterations=2)
    with pytest.raises(ValueError, match="singular"):
        ic.exact_intercept([1e-4, 0.0, 0.0], 2 * np.pi)
