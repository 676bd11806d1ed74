"""Hodograph parameters of a planar Kepler motion (hodolib.hodograph, Altman 1.2-1.3)."""

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from hodolib.hodograph import (
    angular_momentum_constant,
    apsidal_unit_vectors,
    conic_to_hodograph,
    energy_constant,
    fit_circle,
    hodograph_parameters,
    hodograph_state,
    hodograph_to_conic,
    inertial_hodograph_circle,
    inertial_velocity,
    oriented_parameters,
    oriented_state,
    polar_hodograph_circle,
    polar_unit_vectors,
    polar_velocity,
    velocity_parameter_vectors,
)
from hodolib.hodograph.reference_cases import (
    REFERENCE_ORBITS,
    fitted_conic,
    measured_constants,
    polar_kinematics,
    reference_orbit,
)
from hodolib.numerics.lambdified import equation_sides
from hodolib.twobody.conics import elements_to_state, propagate_kepler
from hodolib.twobody.integrator import integrate_two_body

TAU = 2.0 * np.pi


def wrapped(a):
    """Angle difference wrapped into (-pi, pi]."""
    return np.angle(np.exp(1j * np.asarray(a)))


def inside(C, R, fraction):
    """A true anomaly a given fraction of the way to the asymptote (all of (-pi, pi) for R < C)."""
    limit = np.pi if R < C else np.arccos(-C / R)
    return fraction * limit


speeds = st.floats(0.2, 5.0)
ratios = st.floats(0.0, 3.0)
angles = st.floats(-np.pi, np.pi)
fractions = st.floats(-0.95, 0.95)
mus = st.floats(0.1, 10.0)


@settings(max_examples=200, deadline=None)
@given(C=speeds, ratio=ratios, Psi=angles, f=fractions, mu=mus)
def test_round_trip_parameters_state_parameters(C, ratio, Psi, f, mu):
    R = ratio * C
    phi = inside(C, R, f)
    r, v = hodograph_state(C, R, Psi, phi, mu)
    hp = hodograph_parameters(r, v, mu)
    assert hp.C == pytest.approx(C, rel=1e-12)
    assert hp.R == pytest.approx(R, rel=1e-9, abs=1e-12 * C)
    assert hp.h == pytest.approx(R**2 - C**2, rel=1e-9, abs=1e-12 * C**2)
    assert hp.ell == pytest.approx(mu / C, rel=1e-12)
    assert abs(wrapped(hp.nu - (phi + Psi))) < 1e-11
    if R > 1e-6 * C:  # the apsidal line of a near-circle is set by rounding
        assert abs(wrapped(hp.Psi - Psi)) < 1e-8 * C / R
        assert abs(wrapped(hp.phi - phi)) < 1e-8 * C / R


@settings(max_examples=200, deadline=None)
@given(
    x=st.floats(0.3, 3.0),
    ang=angles,
    vt=st.floats(0.2, 2.0),
    vr=st.floats(-1.5, 1.5),
    mu=mus,
)
def test_round_trip_state_parameters_state(x, ang, vt, vr, mu):
    j_r, j_nu = polar_unit_vectors(ang)
    r = x * j_r
    v = vr * j_r + vt * j_nu
    hp = hodograph_parameters(r, v, mu)
    r2, v2 = hodograph_state(hp.C, hp.R, hp.Psi, hp.phi, mu)
    scale_v = np.linalg.norm(v) + 1e-300
    assert np.allclose(r2, r, rtol=0, atol=1e-10 * x)
    assert np.allclose(v2, v, rtol=0, atol=1e-10 * scale_v)


@settings(max_examples=100, deadline=None)
@given(C=speeds, ratio=ratios, Psi=angles, f=fractions)
def test_velocity_forms_agree_and_lie_on_both_circles(C, ratio, Psi, f):
    R = ratio * C
    phi = inside(C, R, f)
    polar = polar_velocity(C, R, phi)
    inertial = inertial_velocity(C, R, Psi, phi)
    j_r, j_nu = polar_unit_vectors(phi + Psi)
    assert np.allclose(polar[0] * j_r + polar[1] * j_nu, inertial, atol=1e-12 * (C + R))
    centre, radius = inertial_hodograph_circle(C, R, Psi)
    assert np.linalg.norm(inertial - centre) == pytest.approx(radius, rel=1e-12)
    centre_p, radius_p = polar_hodograph_circle(C, R)
    assert np.linalg.norm(polar - centre_p) == pytest.approx(radius_p, abs=1e-12 * (C + R))
    C_vec, R_vec = velocity_parameter_vectors(C, R, Psi, phi)
    j_x, j_y = apsidal_unit_vectors(Psi)
    assert abs(R_vec @ j_x) < 1e-12 * (R + 1)  # R is perpendicular to the apsidal line
    assert abs(C_vec @ j_r) < 1e-12 * C  # C is perpendicular to the radius


@pytest.mark.parametrize(
    ("name", "C", "R"),
    [
        ("circle", 1.0, 0.0),
        ("near-circular", 1.0, 1e-9),
        ("e = 0.5", 1.0, 0.5),
        ("near-parabolic", 1.0, 1.0 - 1e-7),
        ("parabola", 1.0, 1.0),
        ("hyperbola", 1.0, 1.5),
    ],
)
def test_parameters_constant_along_integrated_orbit(name, C, R):
    """C, R, Psi, h, l/m are constants of the integrated motion; phi grows like nu."""
    Psi = 0.7
    r0, v0 = hodograph_state(C, R, Psi, -0.4)
    t = np.linspace(0.0, 3.0, 31)
    r, v = integrate_two_body(r0, v0, t, rtol=1e-13, atol=1e-13)
    hp = hodograph_parameters(r, v)
    assert np.allclose(hp.C, C, rtol=1e-10)
    assert np.allclose(hp.R, R, rtol=1e-9, atol=1e-10)
    assert np.allclose(hp.h, R**2 - C**2, atol=1e-10)
    if R > 1e-3:
        assert np.allclose(wrapped(hp.Psi - Psi), 0.0, atol=1e-9)
        assert np.allclose(wrapped(hp.nu - hp.phi - hp.Psi), 0.0, atol=1e-12)


@pytest.mark.parametrize("ratio", [0.0, 0.3, 0.5, 0.9, 1.0, 2.0])
def test_apsides(ratio):
    """At periapsis phi = 0, theta = 0, V = C + R; at apoapsis (ellipse) V = C - R."""
    C, Psi = 1.3, 2.0
    R = ratio * C
    r, v = hodograph_state(C, R, Psi, 0.0, mu=2.0)
    hp = hodograph_parameters(r, v, mu=2.0)
    assert np.linalg.norm(v) == pytest.approx(C + R, rel=1e-14)
    assert abs(hp.theta) < 1e-14
    assert np.linalg.norm(r) == pytest.approx(2.0 / (C * (C + R)), rel=1e-14)
    if 0 < ratio < 1:
        r, v = hodograph_state(C, R, Psi, np.pi, mu=2.0)
        hp = hodograph_parameters(r, v, mu=2.0)
        assert np.linalg.norm(v) == pytest.approx(C - R, rel=1e-13)
        assert abs(hp.theta) < 1e-13
        assert abs(wrapped(hp.phi - np.pi)) < 1e-12


def test_flight_path_angle_matches_kepler_propagation():
    """theta = atan2(V_r, V_nu), and phi advances as Kepler propagation says."""
    r0, v0 = hodograph_state(1.0, 0.5, 0.3, 0.0)
    t = np.linspace(0.0, 4.0, 9)
    r, v = propagate_kepler(r0, v0, t)
    hp = hodograph_parameters(r, v)
    vr, vnu = np.moveaxis(polar_velocity(hp.C, hp.R, hp.phi), -1, 0)
    assert np.allclose(np.tan(hp.theta), vr / vnu, atol=1e-12)
    assert np.allclose(np.sum(r * v, axis=-1) / np.linalg.norm(r, axis=-1), vr, atol=1e-12)


def test_conic_dictionary():
    p, e, a = hodograph_to_conic([1.0, 1.0, 2.0], [0.5, 1.0, 3.0], mu=4.0)
    assert np.allclose(p, [4.0, 4.0, 1.0])
    assert np.allclose(e, [0.5, 1.0, 1.5])
    assert a[0] == pytest.approx(4.0 / 0.75) and np.isinf(a[1]) and a[2] == pytest.approx(-0.8)
    C, R = conic_to_hodograph(p, e, mu=4.0)
    assert np.allclose(C, [1.0, 1.0, 2.0]) and np.allclose(R, [0.5, 1.0, 3.0])
    assert angular_momentum_constant(2.0, mu=4.0) == 2.0
    assert energy_constant(2.0, 3.0) == 5.0


def test_vectorised_shapes():
    C = np.array([1.0, 1.2])[:, None]
    phi = np.linspace(-1, 1, 5)
    r, v = hodograph_state(C, 0.5, 0.1, phi)
    assert r.shape == v.shape == (2, 5, 2)
    hp = hodograph_parameters(r, v)
    assert hp.C.shape == (2, 5)
    assert np.allclose(hp.C, np.broadcast_to(C, (2, 5)))


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: hodograph_state(-1.0, 0.5, 0.0, 0.0), "C must lie in"),
        (lambda: hodograph_state(1.0, -0.5, 0.0, 0.0), "R must lie in"),
        (lambda: hodograph_state(1.0, 2.0, 0.0, 2.5), "arccos"),
        (lambda: polar_velocity(1.0, 1.0, np.pi), "phi must satisfy"),
        (lambda: hodograph_parameters([1.0, 0.0], [0.0, -1.0]), "counterclockwise"),
        (lambda: hodograph_parameters([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]), "r must"),
        (lambda: hodograph_parameters([1.0, 0.0], [1.0, 0.0]), "rectilinear"),
        (lambda: hodograph_to_conic(1.0, 0.5, mu=0.0), "mu must lie in"),
        (lambda: conic_to_hodograph(1.0, -0.5), "e must lie in"),
    ],
)
def test_bad_input(call, message):
    with pytest.raises(ValueError, match=message):
        call()


# --- the measurement helpers of hodolib.hodograph (fit_circle, reference_cases) ---


@settings(max_examples=50, deadline=None)
@given(
    cx=st.floats(-5, 5),
    cy=st.floats(-5, 5),
    rad=st.floats(1e-3, 10),
    a0=angles,
    span=st.floats(0.5, TAU),
)
def test_fit_circle_recovers_circle(cx, cy, rad, a0, span):
    a = a0 + np.linspace(0.0, span, 25)
    pts = np.stack([cx + rad * np.cos(a), cy + rad * np.sin(a)], -1)
    centre, radius_, residual = fit_circle(pts)
    assert np.allclose(centre, [cx, cy], atol=1e-8 * (rad + abs(cx) + abs(cy)))
    assert radius_ == pytest.approx(rad, rel=1e-8)
    assert residual < 1e-8 * (rad + abs(cx) + abs(cy))


def test_fit_circle_residual_sees_an_ellipse():
    a = np.linspace(0, TAU, 50)
    _, _, residual = fit_circle(np.stack([2 * np.cos(a), np.sin(a)], -1))
    assert residual > 0.1
    with pytest.raises(ValueError, match="shape"):
        fit_circle([[0.0, 1.0], [1.0, 0.0]])


@pytest.mark.parametrize("case", list(REFERENCE_ORBITS))
def test_reference_orbits_measure_their_own_elements(case):
    o = reference_orbit(case)
    p, e, psi = fitted_conic(o["r"])
    assert p == pytest.approx(o["p"], rel=1e-9)
    assert e == pytest.approx(o["e"], rel=1e-6, abs=1e-10)
    assert o["C"] == pytest.approx(np.sqrt(o["mu"] / o["p"]), rel=1e-12)
    assert o["R"] == pytest.approx(o["e"] * o["C"], rel=1e-5, abs=1e-7)
    if o["e"] > 1e-3:
        assert abs(wrapped(psi - o["Psi"])) < 1e-8
    hp = hodograph_parameters(o["r"], o["v"], o["mu"])
    assert np.allclose(wrapped(hp.phi - o["phi"]), 0.0, atol=1e-8 / max(o["e"], 1e-3))


def test_polar_kinematics_on_a_kepler_orbit():
    o = reference_orbit("e = 0.5 (O1)", samples=9)
    k = polar_kinematics(o["kepler"], o["t"], 5e-4, 1.5e-3, o["mu"])
    assert np.allclose(k["rdot"], k["V_r"], atol=1e-9)
    assert np.allclose(k["r"] * k["nudot"], k["V_nu"], atol=1e-9)
    assert np.allclose(k["rddot"] - k["r"] * k["nudot"] ** 2, k["A_r"], atol=1e-7)
    assert np.allclose(2 * k["rdot"] * k["nudot"] + k["r"] * k["nuddot"], 0.0, atol=1e-7)


def test_equation_sides_and_constants():
    x, y, t = sp.symbols("x y t")
    xdot = sp.Symbol("xdot")
    lhs, rhs = equation_sides(
        sp.Eq(y, sp.Derivative(x**2, t)), {"x": 3.0, "xdot": 2.0, "y": 12.0}, rates={x: xdot}
    )
    assert lhs == rhs == 12.0
    jx = sp.Symbol("j")
    lhs, rhs = equation_sides(
        sp.Eq(sp.Symbol("v"), 2 * jx),
        {},
        vectors={"v": np.array([2.0, 4.0]), "j": np.array([1.0, 2.0])},
    )
    assert np.array_equal(lhs, rhs)
    vals = measured_constants(reference_orbit("hyperbolic", samples=5), m=3.0)
    assert vals["h"] == pytest.approx(3.0 * (1.5**2 - 1.0), rel=1e-12)
    with pytest.raises(ValueError, match="no measured value"):
        equation_sides(sp.Eq(y, x), {"y": 1.0})


# ---------------------------------------------------------------------------
# the orbit in space: the orientation angles of Figure 1-1

ORIENTED = st.tuples(
    st.floats(0.2, 3.0),  # C
    st.floats(0.0, 2.5),  # R / C
    st.floats(-7.0, 7.0),  # Psi
    st.floats(-0.95, 0.95),  # phi, as a fraction of the asymptote angle
    st.floats(0.0, np.pi),  # inclination
    st.floats(-7.0, 7.0),  # node
)


def _asymptote_safe(C, ratio, fraction):
    """A true anomaly inside the asymptotes of the orbit R = ratio C."""
    limit = np.pi if ratio < 1.0 else np.arccos(-1.0 / ratio)
    return fraction * limit


@settings(max_examples=200, deadline=None)
@given(ORIENTED)
def test_oriented_state_is_the_classical_elements_state(case):
    """The embedded planar state equals conics' perifocal-to-inertial rotation."""
    C, ratio, Psi, fraction, inc, node = case
    phi = _asymptote_safe(C, ratio, fraction)
    r, v = oriented_state(C, ratio * C, Psi, phi, inc, node)
    r_ref, v_ref = elements_to_state(1.0 / C**2, ratio, inc, node, Psi, phi)
    assert np.allclose(r, r_ref, rtol=1e-12, atol=1e-12 * np.linalg.norm(r_ref))
    assert np.allclose(v, v_ref, rtol=1e-12, atol=1e-12 * np.linalg.norm(v_ref))


@settings(max_examples=200, deadline=None)
@given(ORIENTED.filter(lambda c: 1e-3 < c[4] < np.pi - 1e-3 and c[1] > 1e-3))
def test_oriented_parameters_invert_oriented_state(case):
    """State and back: C, R, Psi, phi, inclination and node are recovered."""
    C, ratio, Psi, fraction, inc, node = case
    phi = _asymptote_safe(C, ratio, fraction)
    op = oriented_parameters(*oriented_state(C, ratio * C, Psi, phi, inc, node))
    assert np.isclose(op.planar.C, C, rtol=1e-11)
    assert np.isclose(op.planar.R, ratio * C, rtol=1e-9, atol=1e-11)
    assert abs(wrapped(op.planar.Psi - Psi)) < 1e-8 / ratio
    assert abs(wrapped(op.planar.phi - phi)) < 1e-8 / ratio
    assert np.isclose(op.inclination, inc, atol=1e-10)
    assert abs(wrapped(op.node - node)) < 1e-9 / np.sin(inc)


def test_oriented_parameters_equatorial_and_retrograde():
    """An equatorial plane takes node 0; a retrograde one keeps its motion counterclockwise."""
    r, v = oriented_state(1.0, 0.5, 0.7, 0.4, 0.0, 1.2)
    op = oriented_parameters(r, v)
    assert op.node == 0.0 and op.inclination == 0.0
    assert np.isclose(wrapped(op.planar.nu - (0.7 + 0.4 + 1.2)), 0.0, atol=1e-12)
    r, v = oriented_state(1.0, 0.5, 0.7, 0.4, 2.5, 1.2)
    op = oriented_parameters(r, v)
    assert np.isclose(op.inclination, 2.5) and np.isclose(op.node, 1.2)
    assert np.isclose(op.planar.ell, 1.0)


def test_oriented_bad_input_names_the_value():
    with pytest.raises(ValueError, match="inclination must lie in"):
        oriented_state(1.0, 0.5, 0.0, 0.0, -0.1, 0.0)
    with pytest.raises(ValueError, match="collinear"):
        oriented_parameters([1.0, 0.0, 0.0], [3.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="r must"):
        oriented_parameters([1.0, 0.0], [0.0, 1.0])
