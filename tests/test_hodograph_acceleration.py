"""The acceleration hodograph (hodolib.hodograph.acceleration, Altman 1.4)."""

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from hodolib.hodograph import hodograph_parameters, hodograph_state, polar_unit_vectors
from hodolib.hodograph.acceleration import (
    acceleration_hodograph_derivatives,
    acceleration_hodograph_points,
    acceleration_hodograph_radius,
    apsidal_acceleration,
    apsidal_rate,
    ballistic_polar_acceleration,
    polar_acceleration,
)
from hodolib.hodograph.reference_cases import (
    PERIAPSIS_ARC,
    POWERED_ARC,
    measured_kinematics,
    measured_program_kinematics,
    periapsis_arc_states,
    powered_states,
    thrust_acceleration,
)
from hodolib.numerics.differences import central_difference
from hodolib.numerics.plane_curves import curvature
from hodolib.twobody.integrator import two_body_acceleration

orbit = st.tuples(
    st.floats(0.3, 3.0), st.floats(0.0, 2.5), st.floats(-3.0, 3.0), st.floats(-3.0, 3.0)
).filter(lambda p: p[0] + p[1] * np.cos(p[3]) > 0.05 * p[0])


@settings(max_examples=60, deadline=None)
@given(p=orbit, mu=st.floats(0.5, 4.0))
def test_ballistic_hodograph_is_gravity(p, mu):
    C, R, Psi, phi = p
    r, v = hodograph_state(C, R, Psi, phi, mu)
    gravity = two_body_acceleration(r, mu)
    scale = np.linalg.norm(gravity)
    np.testing.assert_allclose(
        acceleration_hodograph_points(C, R, phi, Psi, mu), gravity, atol=1e-12 * scale
    )
    assert acceleration_hodograph_radius(C, R, phi, mu) == pytest.approx(scale, rel=1e-12)
    j_r, j_nu = polar_unit_vectors(phi + Psi)
    polar = ballistic_polar_acceleration(C, R, phi, mu)
    np.testing.assert_allclose(polar, [gravity @ j_r, gravity @ j_nu], atol=1e-12 * scale)
    # the general forms with zero rates and nudot = V_nu / r
    nudot = (C + R * np.cos(phi)) / np.linalg.norm(r)
    np.testing.assert_allclose(
        polar_acceleration(C, R, phi, 0.0, 0.0, 0.0, nudot), polar, atol=1e-12 * scale
    )
    j_x, j_y = polar_unit_vectors(Psi)
    np.testing.assert_allclose(
        apsidal_acceleration(C, R, phi, 0.0, 0.0, 0.0, nudot),
        [gravity @ j_x, gravity @ j_y],
        atol=1e-12 * scale,
    )


def test_powered_arc_acceleration_and_constraint():
    t = np.linspace(0.5, POWERED_ARC["T"] - 0.5, 15)
    k = measured_kinematics(powered_states, t, 1e-3, 5e-3, thrust=thrust_acceleration)
    rates = [k[s] for s in ("C", "R", "phi", "Cdot", "Rdot", "Psidot", "nudot")]
    polar = polar_acceleration(*rates)
    np.testing.assert_allclose(polar[:, 0], k["A_r"], atol=1e-8)
    np.testing.assert_allclose(polar[:, 1], k["A_nu"], atol=1e-8)
    apsidal = apsidal_acceleration(*rates)
    np.testing.assert_allclose(apsidal, np.stack([k["A_x"], k["A_y"]], -1), atol=1e-8)
    # the measured apsidal axes turn at the measured apsidal rate (1-47B, 1-48B)
    np.testing.assert_allclose(k["jdot_x"], k["jbar_y"] * k["Psidot"][:, None], atol=1e-8)
    away = np.abs(np.sin(k["phi"])) > 0.2
    np.testing.assert_allclose(
        apsidal_rate(k["C"], k["R"], k["phi"], k["Cdot"], k["Rdot"])[away],
        k["Psidot"][away],
        atol=1e-7,
    )


def test_periapsis_arc_passes_the_apsis():
    r, v = periapsis_arc_states(np.linspace(0.0, PERIAPSIS_ARC["T"], 9))
    phi = hodograph_parameters(r, v).phi
    assert phi[0] < 0 < phi[-1]
    assert np.all(np.diff(phi) > 0)


def test_curvature_of_the_hodograph_against_differences():
    C, R, Psi, mu = 1.0, 0.5, 0.3, 1.0
    phi = np.linspace(-3.0, 3.0, 13)
    _, dq, ddq = acceleration_hodograph_derivatives(C, R, phi, Psi, mu)

    def points(f):
        return acceleration_hodograph_points(C, R, f, Psi, mu)

    d1 = central_difference(points, phi, 1e-3)
    d2 = central_difference(points, phi, 2e-3, derivative=2)
    np.testing.assert_allclose(dq, d1, atol=1e-9)
    np.testing.assert_allclose(ddq, d2, atol=1e-7)
    np.testing.assert_allclose(curvature(dq, ddq), curvature(d1, d2), rtol=1e-7)


def test_bad_inputs():
    with pytest.raises(ValueError, match="mu must lie"):
        acceleration_hodograph_radius(1.0, 0.5, 0.0, mu=-1.0)
    with pytest.raises(ValueError, match="asymptotes"):
        acceleration_hodograph_points(1.0, 2.0, 2.5)
    with pytest.raises(ValueError, match="apsis"):
        apsidal_rate(1.0, 0.5, np.pi, 0.1, 0.0)
    with pytest.raises(ValueError, match="apsis"):
        apsidal_rate(1.0, 0.0, 1.0, 0.1, 0.0)
    with pytest.raises(ValueError, match="broadcast"):
        polar_acceleration(1.0, 0.5, [0.0, 1.0], [0.0, 0.0, 0.0], 0.0, 0.0, 1.0)
    with pytest.raises(ValueError, match="C must lie"):
        polar_acceleration(0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 1.0)


def test_program_kinematics_with_mass_flow():
    from hodolib.hodograph.thrust import tangential

    r0, v0 = hodograph_state(1.0, 0.5, 0.0, 1.0)
    program = tangential(0.05, 1.0)
    k = measured_program_kinematics(r0, v0, 1.0, program, np.linspace(0.5, 4.0, 8), 1e-3, 5e-3)
    np.testing.assert_allclose(k["m"], 1.0 - 0.05 * np.linspace(0.5, 4.0, 8), rtol=1e-12)
    rates = [k[s] for s in ("C", "R", "phi", "Cdot", "Rdot", "Psidot", "nudot")]
    polar = polar_acceleration(*rates)
    np.testing.assert_allclose(polar, np.stack([k["A_r"], k["A_nu"]], -1), atol=1e-8)
    with pytest.raises(ValueError, match="later than"):
        measured_program_kinematics(r0, v0, 1.0, program, [0.001, 1.0], 1e-3, 5e-3)


def test_integral_flight_measures_the_thrust_it_flies():
    from hodolib.hodograph.reference_cases import (
        RXT,
        RXV,
        TDV,
        flight_point_values,
        flight_quadratures,
        measured_integral_flight,
    )

    f = measured_integral_flight("S1", samples=9)
    k = f["values"]
    # the thrust implied by the measured acceleration is the program's, across a staging
    np.testing.assert_allclose(k["thrust_fd"], k["tvec"], atol=1e-7)
    # the torque moves the angular momentum: d(r x V)/dt = (r x T)/m
    np.testing.assert_allclose(k[RXV + "dot"], k[RXT] / k["m"], atol=1e-9)
    # the power moves the energy: V**2 - 2 mu/r = h_0 + 2 int (T . V)/m dt
    tau = sp.Symbol("tau")
    power = sp.Function(TDV)(tau) / sp.Function("m")(tau)
    _, q = flight_quadratures(sp.Integral(power, (tau, 0, sp.Symbol("t"))), f)
    b0 = flight_point_values(f, np.array([0.0]))
    h0 = b0["V"][0] ** 2 - 2 / b0["r"][0]
    np.testing.assert_allclose(k["V"] ** 2 - 2 / k["r"], h0 + 2 * q["quadrature_0"], atol=1e-11)
    with pytest.raises(ValueError, match="case must be one of"):
        measured_integral_flight("P9")


def test_state_rates_give_the_apsidal_acceleration():
    from hodolib.hodograph.reference_cases import measured_state_rates, program_states
    from hodolib.hodograph.thrust import constant_angle

    r0, v0 = hodograph_state(1.0, 0.5, 0.0, 1.0)
    program = constant_angle(0.02, 0.3, 1.0)
    k = measured_state_rates(
        program_states(r0, v0, 1.0, program), np.linspace(0.5, 4.0, 8), program
    )
    rates = [k[s] for s in ("C", "R", "phi", "Cdot", "Rdot", "Psidot", "nudot")]
    np.testing.assert_allclose(
        apsidal_acceleration(*rates), np.stack([k["xddot"], k["yddot"]], -1), atol=1e-8
    )
    np.testing.assert_allclose(k["m"], 1.0 - 0.02 * k["t"], rtol=1e-12)
    np.testing.assert_allclose(k["int_dm"], k["m"] - 1.0, atol=1e-10)
    np.testing.assert_allclose(np.hypot(k["T_x"], k["T_y"]), 0.02, atol=1e-8)


def test_extremal_arc_keeps_its_hamiltonian():
    from hodolib.hodograph.reference_cases import EXTREMAL_ARCS, measured_extremal_arc

    k = measured_extremal_arc("burn on O1", np.linspace(0.1, 3.1, 5))
    np.testing.assert_allclose(k["dH/dt"], 0.0, atol=1e-8)
    np.testing.assert_allclose(k["H"], k["K"], atol=1e-10)
    assert k["epsilon"] == EXTREMAL_ARCS["burn on O1"][2]
    with pytest.raises(ValueError, match="case must be one of"):
        measured_extremal_arc("burn", [0.5])
