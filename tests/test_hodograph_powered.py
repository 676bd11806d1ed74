"""Tests of the powered-flight core: thrust programs, derived rates, the integrators."""

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from hodolib.hodograph.parameters import hodograph_parameters, hodograph_state
from hodolib.hodograph.powered import (
    hodographic_rates,
    integrate_cartesian,
    integrate_hodographic,
    integrate_hodographic_phi,
)
from hodolib.hodograph.reference_cases import measured_hodograph_rates
from hodolib.hodograph.symbolic import (
    hodograph_symbols,
    in_true_anomaly,
    powered_state_equations,
)
from hodolib.hodograph.thrust import coast, constant_angle, retro, staged, tangential

S = hodograph_symbols()
O1 = dict(C0=1.0, R0=0.5, Psi0=0.0, phi0=1.0, m0=1.0)


def _programs():
    return {
        "constant angle": constant_angle(0.01, 0.3, 1.0, 0.0, 6.0),
        "tangential": tangential(0.02, 1.0, 0.0, 4.0),
        "retro": retro(0.03, 1.0, 0.0, 3.0),
        "staged": staged(
            [constant_angle(0.02, 0.3, 1.0, 0.0, 2.0), constant_angle(0.01, -0.4, 2.0, 2.0, 4.0)],
            drops=[0.2],
        ),
        "burn-coast-burn": staged(
            [tangential(0.03, 1.0, 0.0, 1.5), constant_angle(0.03, -0.5, 1.0, 3.0, 4.5)],
            drops=[0.0],
        ),
    }


# --- derived rates -----------------------------------------------------------------------


def test_rates_are_tables_1_4():
    s, rates = S, powered_state_equations()
    vn = s.C + s.R * sp.cos(s.phi)
    expected = {
        "R": s.T / s.m * (sp.cos(s.phi - s.gamma) + s.C / vn * sp.cos(s.phi) * sp.cos(s.gamma)),
        "C": -s.T / s.m * s.C / vn * sp.cos(s.gamma),
        "Psi": s.T / (s.m * s.R) * (s.C / vn * sp.sin(s.phi) * sp.cos(s.gamma)
                                    + sp.sin(s.phi - s.gamma)),
        "nu": s.C * vn**2 / s.mu,
        "m": -s.epsilon,
    }  # fmt: skip
    for k, e in expected.items():
        assert sp.simplify(sp.expand_trig(rates[k] - e)) == 0, k
    assert sp.simplify(rates["phi"] - rates["nu"] + rates["Psi"]) == 0


@settings(max_examples=30, deadline=None)
@given(
    C=st.floats(0.3, 2.0),
    e=st.floats(0.05, 1.8),
    phi=st.floats(-1.0, 1.0),
    gamma=st.floats(-3.0, 3.0),
    T=st.floats(0.0, 1.0),
    m=st.floats(0.2, 2.0),
)
def test_energy_rate_is_thrust_power(C, e, phi, gamma, T, m):
    # d(R**2 - C**2)/dt = d(V**2 - 2 mu / r)/dt = 2 V . (thrust acceleration)
    names, f = hodographic_rates()
    R = e * C
    rates = dict(zip(names, f(R, C, 0.0, phi, phi, m, T, gamma, 0.0, 1.0, 1.0), strict=True))
    power = 2 * (R * np.sin(phi) * np.sin(gamma) + (C + R * np.cos(phi)) * np.cos(gamma)) * T / m
    lhs = 2 * R * rates["R"] - 2 * C * rates["C"]
    assert lhs == pytest.approx(power, rel=1e-9, abs=1e-12)


def test_in_true_anomaly_divides_by_phi_rate():
    rates = powered_state_equations()
    d = in_true_anomaly(rates)
    assert set(d) == {"R", "C", "Psi", "nu", "m", "t"}
    assert sp.simplify(d["R"] * rates["phi"] - rates["R"]) == 0
    assert sp.simplify(d["t"] * rates["phi"] - 1) == 0
    with pytest.raises(ValueError, match="nonzero 'phi'"):
        in_true_anomaly({"R": S.R, "phi": 0})


def test_rates_reject_unknown_symbols():
    with pytest.raises(ValueError, match="uses 'k'"):
        hodographic_rates({"R": sp.Symbol("k"), "C": 0, "m": 0, "nu": 0, "Psi": 0}, independent="t")
    with pytest.raises(ValueError, match="independent must be"):
        hodographic_rates(independent="E")


# --- thrust programs -----------------------------------------------------------------------


def test_program_windows_and_mass_flow():
    p = constant_angle(0.02, 0.1, 2.0, 1.0, 3.0)
    t = np.array([0.5, 1.0, 2.9, 3.0])
    T, g = p(t, np.tile([1.0, 0.0], (4, 1)), np.tile([0.0, 1.0], (4, 1)), np.ones(4))
    assert T.tolist() == [0.0, 0.02, 0.02, 0.0]
    assert np.allclose(g, 0.1)
    assert p.mass_flow(t).tolist() == [0.0, 0.01, 0.01, 0.0]
    assert p.switch_times == (1.0, 3.0)


def test_tangential_and_retro_follow_velocity():
    r, v = hodograph_state(1.0, 0.5, 0.2, np.array([0.7, -2.0]))
    theta = hodograph_parameters(r, v).theta
    assert np.allclose(tangential(1.0, 1.0)(0.0, r, v, np.ones(2))[1], theta)
    assert np.allclose(retro(1.0, 1.0)(0.0, r, v, np.ones(2))[1], theta + np.pi)


def test_program_validation():
    with pytest.raises(ValueError, match="exhaust_speed"):
        constant_angle(0.1, 0.0, 0.0)
    with pytest.raises(ValueError, match="t_off must be greater"):
        tangential(0.1, 1.0, 2.0, 1.0)
    with pytest.raises(ValueError, match="stage 1 must start"):
        staged([constant_angle(0.1, 0, 1, 0, 2), constant_angle(0.1, 0, 1, 1, 3)], [0.1])
    with pytest.raises(ValueError, match="at most one fraction"):
        staged([constant_angle(0.1, 0, 1, 0, 2)], [0.1, 0.1])
    with pytest.raises(ValueError, match="finite t_off"):
        staged([constant_angle(0.1, 0, 1, 0)], [0.1])


# --- integrators ---------------------------------------------------------------------------


@pytest.mark.parametrize("name", list(_programs()))
def test_hodographic_agrees_with_cartesian(name):
    program = _programs()[name]
    r0, v0 = hodograph_state(O1["C0"], O1["R0"], O1["Psi0"], O1["phi0"])
    t = np.linspace(0.0, 6.0, 13)
    cart = integrate_cartesian(r0, v0, 1.0, program, t)
    hodo = integrate_hodographic(**O1, program=program, t=t)
    r, v = hodograph_state(hodo.C, hodo.R, hodo.Psi, hodo.phi)
    assert np.abs(r - cart.r).max() < 1e-9
    assert np.abs(v - cart.v).max() < 1e-9
    assert np.abs(hodo.m - cart.m).max() < 1e-12
    phi = np.linspace(O1["phi0"], hodo.phi[-1], 9)
    hphi = integrate_hodographic_phi(**O1, program=program, phi=phi)
    cart2 = integrate_cartesian(r0, v0, 1.0, program, hphi.t)
    r2, v2 = hodograph_state(hphi.C, hphi.R, hphi.Psi, hphi.phi)
    assert np.abs(r2 - cart2.r).max() < 1e-9
    assert np.abs(v2 - cart2.v).max() < 1e-9


def test_mass_drop_and_rocket_equation():
    program = _programs()["staged"]
    r0, v0 = hodograph_state(1.0, 0.5, 0.0, 1.0)
    f = integrate_cartesian(r0, v0, 1.0, program, np.array([0.0, 1.0, 2.0, 3.0, 5.0]))
    m_after = (1.0 - 0.02 * 2.0) * 0.8
    assert f.m.tolist() == pytest.approx([1.0, 0.98, m_after, m_after - 0.005, m_after - 0.01])


def test_batch_equals_single():
    program = tangential(0.05, 1.0, 0.0, 2.0)
    C0, R0, phi0 = np.array([1.0, 0.9]), np.array([0.5, 0.2]), np.array([1.0, -0.5])
    t = np.linspace(0.0, 3.0, 4)
    batch = integrate_hodographic(C0, R0, 0.0, phi0, 1.0, program, t)
    for k in range(2):
        one = integrate_hodographic(C0[k], R0[k], 0.0, phi0[k], 1.0, program, t)
        assert np.allclose(batch.C[:, k], one.C, rtol=1e-10)
    r0, v0 = hodograph_state(C0, R0, 0.0, phi0)
    cart = integrate_cartesian(r0, v0, np.ones(2), program, t)
    assert cart.r.shape == (4, 2, 2) and cart.m.shape == (4, 2)


def test_blocks_equal_one_system():
    """More trajectories than one block: each block's result is that of its members alone."""
    n = 1024 + 3
    phi0 = np.linspace(-2.0, 2.0, n)
    r0, v0 = hodograph_state(1.0, 0.5, 0.0, phi0)
    program = constant_angle(0.01, 0.3, 1.0, 0.0, 1.0)
    t = np.array([0.0, 1.0])
    many = integrate_cartesian(r0, v0, 1.0, program, t)
    assert many.r.shape == (2, n, 2) and many.m.shape == (2, n)
    for k in (0, 1023, 1024, n - 1):
        one = integrate_cartesian(r0[k], v0[k], 1.0, program, t)
        assert np.allclose(many.r[-1, k], one.r[-1], rtol=0, atol=1e-10)
        assert np.allclose(many.v[-1, k], one.v[-1], rtol=0, atol=1e-10)


def test_coast_is_kepler():
    period = 2 * np.pi * (4 / 3) ** 1.5
    f = integrate_hodographic(1.0, 0.5, 0.3, 0.0, 1.0, coast(), np.array([0.0, period / 2]))
    assert f.phi[-1] == pytest.approx(np.pi, abs=1e-9)
    assert f.Psi[-1] == pytest.approx(0.3, abs=1e-12)


def test_integrator_errors():
    r0, v0 = hodograph_state(1.0, 0.5, 0.0, 1.0)
    with pytest.raises(ValueError, match="mass must stay positive"):
        integrate_cartesian(r0, v0, 0.1, constant_angle(1.0, 0.0, 1.0), np.array([0.0, 0.2]))
    with pytest.raises(ValueError, match="increasing times"):
        integrate_cartesian(r0, v0, 1.0, coast(), np.array([1.0, 0.0]))
    with pytest.raises(ValueError, match="thrust program"):
        integrate_cartesian(r0, v0, 1.0, lambda t, r, v, m: (0, 0), np.array([0.0, 1.0]))
    with pytest.raises(ValueError, match="R0 must"):
        integrate_hodographic(1.0, 0.0, 0.0, 1.0, 1.0, coast(), np.array([0.0, 1.0]))
    with pytest.raises(ValueError, match="phi0 must equal"):
        integrate_hodographic_phi(1.0, 0.5, 0.0, 1.0, 1.0, coast(), np.array([0.0, 1.0]))
    # A strong retro burn at apoapsis turns the true anomaly back.
    with pytest.raises(ValueError, match="true anomaly must keep increasing"):
        integrate_hodographic_phi(
            1.0, 0.5, 0.0, np.pi, 1.0, constant_angle(0.5, np.pi / 2, 10.0),
            np.array([np.pi, np.pi + 0.5]),
        )  # fmt: skip


def test_measured_rates_obey_table_1_4():
    """Rates differenced on the Cartesian flight equal the derived hodographic rates."""
    program = constant_angle(0.05, 0.3, 1.0)
    r0, v0 = hodograph_state(1.0, 0.5, 0.0, 2.8)  # phi passes pi: the angles wrap
    k = measured_hodograph_rates(r0, v0, 1.0, program, np.linspace(0.2, 1.2, 6), 1e-3)
    names, f = hodographic_rates()
    R, C, phi, nu, m = (k[n] for n in ("R", "C", "phi", "nu", "m"))
    rates = dict(zip(names, f(R, C, nu - phi, nu, phi, m, 0.05, 0.3, 0.05, 1.0, 1.0), strict=True))
    for name in ("R", "C", "phi", "nu", "m"):
        assert np.allclose(k[name + "dot"], rates[name], rtol=0, atol=1e-8), name
    with pytest.raises(ValueError, match="greater than 2 h"):
        measured_hodograph_rates(r0, v0, 1.0, program, [0.001], 1e-3)
