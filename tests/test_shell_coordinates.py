"""Tests of hodolib.relative.shell_coordinates: conversions, exact and linear shell motion, the
modified solution, the first integrals."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from hodolib.relative import motion as rm
from hodolib.relative import shell_coordinates as sc

PHI = np.linspace(0.0, 2 * np.pi, 21)


def exact_shell(shell0):
    return sc.exact_shell_motion(shell0, PHI)


@settings(max_examples=50, deadline=None)
@given(
    st.floats(-0.5, 0.5),
    st.floats(-3.0, 3.0),
    st.floats(-0.1, 0.1),
    st.floats(-0.1, 0.1),
    st.floats(0.5, 8000.0),
)
def test_round_trip(lam, sigma, lamp, sigp, r_T):
    shell = np.array([lam, sigma, lamp, sigp]) * [r_T, r_T, r_T, r_T]
    back = sc.cartesian_to_shell(sc.shell_to_cartesian(shell, r_T), r_T)
    assert np.allclose(back, shell, rtol=1e-12, atol=1e-12 * r_T)


def test_conversion_is_homogeneous():
    cart = np.array([[0.3, -20.0, 0.01, -0.02], [-5.0, 700.0, 0.0, 0.005]])
    r_T = 6878.0
    scaled = sc.cartesian_to_shell(cart / r_T)
    assert np.allclose(sc.cartesian_to_shell(cart, r_T) / r_T, scaled, rtol=1e-13, atol=1e-17)


def test_rates_are_derivatives_of_the_coordinates():
    # A Cartesian trajectory (any smooth one) and its shell image: the shell rates must be
    # the time derivatives of the shell coordinates.
    def cart(t):
        return np.stack([0.1 * np.sin(t), 0.5 * t - 0.2, 0.1 * np.cos(t), 0.5 + 0 * t], -1)

    t, h = np.linspace(0.1, 2.0, 7), 1e-4
    fd = (sc.cartesian_to_shell(cart(t + h)) - sc.cartesian_to_shell(cart(t - h))) / (2 * h)
    assert np.allclose(sc.cartesian_to_shell(cart(t))[..., 2:], fd[..., :2], atol=1e-7)


def test_exact_rhs_reproduces_exact_motion():
    s0 = np.array([[0.02, 0.0, 0.01, -0.03], [0.0, 1.0, 0.0, 0.0], [-0.03, -0.5, 0.02, 0.05]])
    sol = solve_ivp(
        lambda _, y: sc.shell_exact_rhs(y.reshape(-1, 4)).ravel(),
        (0, PHI[-1]),
        s0.ravel(),
        method="DOP853",
        t_eval=PHI,
        rtol=1e-12,
        atol=1e-14,
    )
    assert np.allclose(sol.y.T.reshape(len(PHI), -1, 4), exact_shell(s0), atol=1e-9)


def test_linear_solution_is_second_order():
    unit = np.array([[1.0, 0, 0, 0], [0, 0, 1.0, 0], [0.3, 1.0 / 1e-3, -0.5, 0.4]])
    errs = []
    for d in (1e-3, 5e-4):
        s0 = d * unit
        errs.append(np.abs(sc.shell_linear_propagate(s0, PHI[:, None]) - exact_shell(s0)).max())
    assert 1.9 < np.log2(errs[0] / errs[1]) < 2.1


def test_linear_solution_matches_cartesian_form():
    s0 = np.array([1e-3, 2e-3, -1e-3, 5e-4])
    cart = np.zeros(6)
    cart[[0, 1, 3, 4]] = s0
    assert np.allclose(
        sc.shell_linear_propagate(s0, PHI[:, None]),
        rm.cw_propagate(cart, PHI[:, None], 1.0)[..., [0, 1, 3, 4]],
        atol=1e-15,
    )


def test_momentum_and_energy_are_integrals_of_the_exact_motion():
    s0 = np.array([[0.05, 0.3, 0.02, -0.07], [-0.02, 0.0, 0.01, 0.04]])
    ex = exact_shell(s0)
    for f in (sc.momentum_ratio, sc.energy_ratio):
        v = f(ex)
        assert np.allclose(v, v[0], atol=1e-11)
    assert sc.energy_ratio([0.0, 0.0, 0.0, 0.0]) == -1.0


def test_modified_solution_second_order_and_starts_at_initial_state():
    unit = np.array([[1.0, 0, 0, 0], [0, 0, 1.0, 0], [0.3, 0, -0.5, 0.4]])
    errs = []
    for d in (1e-3, 5e-4):
        s0 = d * unit
        m = sc.modified_shell_propagate(s0, PHI[:, None])
        assert np.allclose(m[0, :, :3], s0[:, :3], atol=1e-18)
        errs.append(np.abs(m - exact_shell(s0)).max())
    assert 1.9 < np.log2(errs[0] / errs[1]) < 2.1


def test_modified_solution_reduces_to_linear_when_H_is_one():
    # H = 1, A = 1: lambda, sigma, lambda' coincide; sigma' = H / (1 + lambda)^2 - 1 keeps
    # the nonlinear momentum relation, so it differs at second order.
    s0 = np.array([0.0, 0.1, 1e-3, 0.0])
    mod = sc.modified_shell_propagate(s0, PHI[:, None])
    lin = sc.shell_linear_propagate(s0, PHI[:, None])
    assert np.allclose(mod[..., :3], lin[..., :3], atol=1e-15)
    assert np.abs(mod[..., 3] - lin[..., 3]).max() < 4 * 1e-3**2


def test_exact_shell_motion_is_the_integrated_exact_motion_converted():
    # the conversion done by hand: shell -> rotating frame -> both satellites integrated ->
    # rotating frame -> shell
    s0 = np.array([[0.02, 0.3, 0.01, -0.03], [-0.01, -1.0, 0.0, 0.02]])
    cart0 = np.zeros((2, 6))
    cart0[:, [0, 1, 3, 4]] = sc.shell_to_cartesian(s0)
    by_hand = sc.cartesian_to_shell(
        rm.exact_relative_motion(cart0, PHI, 1.0, 1.0, rtol=1e-13, atol=1e-13)[..., [0, 1, 3, 4]]
    )
    assert np.array_equal(sc.exact_shell_motion(s0, PHI), by_hand)
    assert sc.exact_shell_motion(s0[0], PHI).shape == (len(PHI), 4)
    # the initial state comes back through the round trip to a few ulps
    assert np.allclose(sc.exact_shell_motion(s0, [0.0])[0], s0, rtol=0, atol=1e-15)


def test_exact_shell_motion_is_invariant_along_the_track():
    # the exact shell equations do not contain sigma: shifting sigma_0 shifts sigma only
    s0 = np.array([0.01, 0.0, 0.005, -0.004])
    shifted = s0 + [0.0, 0.8, 0.0, 0.0]
    a, b = sc.exact_shell_motion(s0, PHI), sc.exact_shell_motion(shifted, PHI)
    assert np.allclose(b - a, [0.0, 0.8, 0.0, 0.0], rtol=0, atol=1e-12)


def test_exact_shell_motion_tolerance_matters():
    s0 = np.array([1e-3, 0.0, 0.0, 0.0])
    tight = sc.exact_shell_motion(s0, PHI)
    loose = sc.exact_shell_motion(s0, PHI, rtol=1e-8, atol=1e-8)
    assert 0 < np.abs(tight - loose).max() < 1e-6


def test_cw_shell_propagate_is_the_cartesian_solution_in_shell_coordinates():
    s0 = np.array([[1e-3, 0.2, 5e-4, -1e-3], [0.0, -0.5, 0.0, 2e-3]])
    cart0 = np.zeros((2, 6))
    cart0[:, [0, 1, 3, 4]] = sc.shell_to_cartesian(s0)
    cw = rm.cw_propagate(cart0, PHI[:, None], 1.0)[..., [0, 1, 3, 4]]
    assert np.allclose(
        sc.cw_shell_propagate(s0, PHI[:, None]), sc.cartesian_to_shell(cw), rtol=0, atol=1e-15
    )
    # at phi = 0 it is the initial state
    assert np.allclose(sc.cw_shell_propagate(s0, 0.0), s0, rtol=0, atol=1e-15)


def test_cw_shell_propagate_degrades_along_the_track_and_shell_solution_does_not():
    # The Cartesian solution's straight axes leave the circle: its error grows with the
    # along-track separation, the linear shell solution's does not.
    unit = np.array([1e-3, 0.0, 0.0, 0.0])
    errors = {}
    for sigma0 in (0.0, 1.0):
        s0 = unit + [0.0, sigma0, 0.0, 0.0]
        exact = exact_shell(s0)
        errors[sigma0] = (
            np.abs(sc.cw_shell_propagate(s0, PHI) - exact).max(),
            np.abs(sc.shell_linear_propagate(s0, PHI) - exact).max(),
        )
    assert errors[1.0][0] > 100 * errors[0.0][0]
    assert errors[1.0][1] == pytest.approx(errors[0.0][1], rel=1e-6)


@pytest.mark.parametrize(
    ("func", "args", "match"),
    [
        (sc.cartesian_to_shell, ([-1.0, 0.0, 0.0, 0.0],), "centre"),
        (sc.cartesian_to_shell, ([0.0, 0.0, 0.0],), "state"),
        (sc.cartesian_to_shell, ([0.1, 0.0, 0.0, 0.0], -1.0), "r_T"),
        (sc.shell_to_cartesian, ([-2.0, 0.0, 0.0, 0.0],), "rho / r_T"),
        (sc.shell_exact_rhs, ([-1.0, 0.0, 0.0, 0.0],), "lambda"),
        (sc.shell_linear_propagate, ([0.0, 0.0, 0.0, 0.0], np.nan), "phi"),
        (sc.modified_shell_propagate, ([0.0, 0.0, 0.0, -0.5], 1.0), "H"),
        (sc.energy_ratio, ([-1.5, 0.0, 0.0, 0.0],), "lambda"),
        (sc.exact_shell_motion, ([0.0, 0.0, 0.0], [0.0, 1.0]), "shell0"),
        (sc.exact_shell_motion, ([-1.5, 0.0, 0.0, 0.0], [0.0, 1.0]), "rho / r_T"),
        (sc.exact_shell_motion, ([0.0, 0.0, 0.0, 0.0], [[0.0, 1.0]]), "1-D"),
        (sc.cw_shell_propagate, ([0.0, 0.0, 0.0, 0.0], np.inf), "phi"),
        (sc.cw_shell_propagate, ([0.0, 0.0, 0.0], 1.0), "shell0"),
    ],
)
def test_bad_input(func, args, match):
    with pytest.raises(ValueError, match=match):
        func(*args)
