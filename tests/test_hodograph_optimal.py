"""The optimal-control machinery of Altman's Section 2 against Lawden's primer vector."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hodolib.examples.altman_min_fuel import MIN_FUEL_CASE, its_point, min_fuel_example
from hodolib.hodograph.optimal import (
    adjoint_rates,
    hamiltonian,
    integrate_extremal,
    optimal_thrust_angle,
    switching_function,
    thrust_angle_condition,
)
from hodolib.hodograph.primer import (
    cartesian_costates,
    hodographic_adjoints,
    integrate_primer,
    measured_extremal,
    primer_hamiltonian,
)

X0 = np.array([0.5, 1.0, 1.0, 1.0, 1.0])
TAU0 = np.array([0.3, -0.4, 0.2, 0.1, 0.8])


@pytest.mark.parametrize("eps", [0.0, 0.02])
def test_extremal_matches_primer(eps):
    t = np.linspace(0.0, 3.0, 7)
    arc = integrate_extremal(X0, TAU0, t, epsilon=eps, V_e=1.0)
    assert np.ptp(arc.hamiltonian) < 1e-10
    cart, lam = cartesian_costates(arc.state, arc.adjoint)
    p = integrate_primer(
        cart[0, :2],
        cart[0, 2:4],
        cart[0, 4],
        lam[0, :2],
        lam[0, 2:4],
        lam[0, 4],
        t,
        epsilon=eps,
        V_e=1.0,
    )
    primer = np.concatenate([p.lambda_r, p.lambda_v, p.lambda_m[:, None]], 1)
    assert np.max(np.abs(primer - lam)) < 1e-9
    y = np.concatenate([p.r, p.v, p.m[:, None], p.lambda_r, p.lambda_v, p.lambda_m[:, None]], 1)
    assert np.allclose(primer_hamiltonian(y, epsilon=eps, V_e=1.0), arc.hamiltonian, atol=1e-9)


def test_backward_integration_returns():
    t = np.linspace(0.0, 2.0, 3)
    fwd = integrate_extremal(X0, TAU0, t, epsilon=0.02, V_e=1.0)
    back = integrate_extremal(fwd.state[-1], fwd.adjoint[-1], t[::-1], epsilon=0.02, V_e=1.0)
    assert np.allclose(back.adjoint[-1], TAU0, atol=1e-9)


@settings(max_examples=25, deadline=None)
@given(
    st.floats(0.05, 1.4),
    st.floats(-1.2, 1.2),
    st.floats(-3, 3),
    st.lists(st.floats(-2, 2), min_size=5, max_size=5),
)
def test_optimal_angle_maximises(R, phi, nu, tau):
    x = np.array([R, 1.0, phi, nu, 0.9])
    g = optimal_thrust_angle(x, tau)
    grid = np.linspace(-np.pi, np.pi, 721)
    H = hamiltonian(np.broadcast_to(x, (721, 5)), np.broadcast_to(tau, (721, 5)), grid, 0.01, 1.0)
    assert hamiltonian(x, tau, g, 0.01, 1.0) >= H.max() - 1e-12
    assert abs(thrust_angle_condition(x, tau, g, 0.01, 1.0)) < 1e-12


def test_round_trip_and_switching():
    x, tau = np.array([0.5, 1.0, 0.4, 0.9, 2.0]), np.array([0.1, 0.2, 0.3, 0.4, 0.7])
    c, lam = cartesian_costates(x, tau)
    from hodolib.hodograph.primer import PrimerArc

    arc = PrimerArc(
        np.zeros(1),
        c[None, :2],
        c[None, 2:4],
        c[None, 4],
        lam[None, :2],
        lam[None, 2:4],
        lam[None, 4],
    )
    s_, t_, g_ = hodographic_adjoints(arc)
    assert np.allclose(s_[0], x) and np.allclose(t_[0], tau)
    S = switching_function(x, tau, g_[0], 1.5)
    assert np.isclose(S, np.linalg.norm(lam[2:4]) * 1.5 / x[4] - lam[4])
    assert adjoint_rates(x, tau, 0.1, 0.0, 1.0)[3] == 0.0


def test_bad_inputs():
    with pytest.raises(ValueError, match="C \\+ R cos"):
        hamiltonian([1.5, 1.0, 2.5, 0.0, 1.0], np.zeros(5), 0.0, 0.0, 1.0)
    with pytest.raises(ValueError, match="m must"):
        hamiltonian([0.5, 1.0, 0.0, 0.0, -1.0], np.zeros(5), 0.0, 0.0, 1.0)
    with pytest.raises(ValueError, match="monotonic"):
        integrate_extremal(X0, TAU0, [0.0, 1.0, 0.5], epsilon=0.0, V_e=1.0)
    with pytest.raises(ValueError, match="last axis"):
        cartesian_costates(np.zeros(4), np.zeros(5))


def test_min_fuel_example():
    out = min_fuel_example()
    assert all(out["within_tolerance"].values())
    assert abs(its_point(**MIN_FUEL_CASE, gamma=0.3)["tau3_rate"]) > 1e-4


@pytest.mark.parametrize("eps", [0.0, 0.02])
def test_measured_extremal_rates_obey_the_adjoint_equations(eps):
    """The rates measured on the primer arc equal the generated canonical equations."""
    times = np.linspace(0.5, 2.5, 5)
    ex = measured_extremal(X0, TAU0, times, 1e-3, epsilon=eps, V_e=1.0)
    assert np.allclose(
        ex.adjoint_rate, adjoint_rates(ex.state, ex.adjoint, ex.gamma, eps, 1.0), rtol=0, atol=1e-8
    )
    assert ex.stencil[0].shape == (5, times.size, 5)
    assert np.allclose(ex.state, ex.stencil[0][2])
    with pytest.raises(ValueError, match="increasing"):
        measured_extremal(X0, TAU0, times[::-1], 1e-3, epsilon=eps, V_e=1.0)
