"""Busemann's configuration space against the geometry of the physical ellipses.

The reference curves here are built from the polar equation of a conic about its focus,
``r (1 + e cos(theta - omega)) = a (1 - e**2)``, and states from the perifocal velocity
``sqrt(mu / p) (-sin nu, e + cos nu)``; neither uses the vacant focus or the major-axis
coordinate of the module under test, so agreement is evidence, not repetition.
"""

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.optimize import minimize_scalar

from hodolib.busemann import configuration_space as cs

# Intersection search: samples along the curve, then bounded refinement of the extremes.
N_SAMPLES = 721
#: Pairs closer to tangency than this (relative to the major axes) are left to the
#: tangency tests: sampling cannot tell a graze from a crossing there.
MARGIN = 1e-6
#: Round-off of the closed forms, a few hundred ulps of the largest coordinate.
EPS = 1e-12

semi_major = st.floats(0.2, 5.0)
eccentricity = st.one_of(st.sampled_from([0.0, 1e-9, 0.9, 0.99]), st.floats(0.0, 0.99))
angle = st.floats(0.0, 2 * np.pi)
ellipse = st.tuples(semi_major, eccentricity, angle)


def polar_curve(a, e, omega, theta):
    """Points of the ellipse about O at polar angles ``theta``."""
    r = a * (1 - e**2) / (1 + e * np.cos(theta - omega))
    return np.stack([r * np.cos(theta), r * np.sin(theta)], axis=-1)


def implicit(a, e, omega, x):
    """``r + e (x . e_hat) - p``: negative inside the ellipse, zero on it, positive outside."""
    return (
        np.linalg.norm(x, axis=-1)
        + e * (x[..., 0] * np.cos(omega) + x[..., 1] * np.sin(omega))
        - a * (1 - e**2)
    )


def state(a, e, omega, nu, mu=1.0):
    """Position and velocity at true anomaly ``nu`` from the perifocal formulas."""
    p = a * (1 - e**2)
    r = p / (1 + e * np.cos(nu))
    c, s = np.cos(omega), np.sin(omega)
    rot = np.array([[c, -s], [s, c]])
    r_pf = np.array([r * np.cos(nu), r * np.sin(nu)])
    v_pf = np.sqrt(mu / p) * np.array([-np.sin(nu), e + np.cos(nu)])
    return rot @ r_pf, rot @ v_pf


def extremes_along(curve_of, g):
    """Refined min and max of ``g(curve_of(theta))`` over a turn of ``theta``."""
    theta = np.linspace(0.0, 2 * np.pi, N_SAMPLES)
    values = g(curve_of(theta))
    step = theta[1] - theta[0]
    out = []
    for sign in (1.0, -1.0):
        k = int(np.argmin(sign * values))
        res = minimize_scalar(
            lambda t, sign=sign: sign * g(curve_of(np.array([t])))[0],
            bounds=(theta[k] - step, theta[k] + step),
            method="bounded",
            options={"xatol": 1e-12},
        )
        out.append(sign * min(res.fun, sign * values[k]))
    return out


def point_of(el):
    a, e, omega = el
    return cs.orbit_point_from_elements(2 * a, e, omega)


# ---------------------------------------------------------------------------------------
# coordinates


@settings(max_examples=60, deadline=None)
@given(ellipse, st.floats(0.0, 2 * np.pi))
def test_orbit_point_from_state_is_vacant_focus_and_major_axis(el, nu):
    a, e, omega = el
    r, v = state(a, e, omega, nu)
    point = cs.orbit_point(r, v)
    # The focal property, on points of the curve drawn independently of the module.
    x = polar_curve(a, e, omega, np.linspace(0, 2 * np.pi, 50))
    focal_sum = np.linalg.norm(x, axis=-1) + np.linalg.norm(x - point[:2], axis=-1)
    np.testing.assert_allclose(focal_sum, point[2], rtol=EPS)
    np.testing.assert_allclose(point[2], 2 * a, rtol=EPS)
    np.testing.assert_allclose(point, point_of(el), atol=EPS * a)


@settings(max_examples=60, deadline=None)
@given(ellipse)
def test_elements_round_trip(el):
    a, e, omega = el
    ell, e_back, argp = cs.elements_from_orbit_point(point_of(el))
    np.testing.assert_allclose(ell, 2 * a, rtol=EPS)
    np.testing.assert_allclose(e_back, e, atol=EPS)
    if e > 1e-6:
        # The periapsis direction is defined only for a non-circular orbit.
        assert abs(np.angle(np.exp(1j * (argp - omega)))) < 1e-9 / e


def test_circle_and_degenerate_ellipse():
    ell, e, argp = cs.elements_from_orbit_point([[0.0, 0.0, 3.0], [3.0, 4.0, 5.0]])
    np.testing.assert_array_equal(e, [0.0, 1.0])
    assert argp[0] == 0.0
    np.testing.assert_allclose(argp[1], np.arctan2(-4.0, -3.0) + 2 * np.pi)
    sigma = cs.boundary_cone(np.array([0.5, 2.0])[:, None], np.linspace(0, 6, 7))
    np.testing.assert_array_equal(cs.elements_from_orbit_point(sigma)[1], 1.0)


def test_vectorised_shapes():
    r = np.array([[1.0, 0.0], [0.0, 2.0], [-1.5, 0.3]])
    v = np.array([[0.0, 1.1], [-0.6, 0.1], [0.2, -0.5]])
    points = cs.orbit_point(r, v)
    assert points.shape == (3, 3)
    for k in range(3):
        np.testing.assert_array_equal(points[k], cs.orbit_point(r[k], v[k]))
    assert cs.associated_cone(points[:, None, :], np.ones(5), np.zeros(5)).shape == (3, 5, 3)
    assert cs.tangency_residual(points[:, None, :], points[None, :, :]).shape == (3, 3)


# ---------------------------------------------------------------------------------------
# bad input


def test_escape_states_are_rejected():
    with pytest.raises(ValueError, match="ellipses only; state has specific energy ≥ 0"):
        cs.orbit_point([1.0, 0.0], [0.0, 1.5])
    with pytest.raises(ValueError, match="specific energy ≥ 0"):
        cs.orbit_point([[1.0, 0.0], [2.0, 0.0]], [[0.0, 1.0], [0.0, 1.0 + 1e-12]])


def test_points_outside_sigma_are_rejected():
    with pytest.raises(ValueError, match=r"ℓ = 4\.0 < \|f\| = 5\.0"):
        cs.elements_from_orbit_point([3.0, 4.0, 4.0])
    with pytest.raises(ValueError, match=r"point_b lies outside the boundary cone Σ"):
        cs.tangency_residual([0.0, 0.0, 1.0], [[0.0, 0.0, 1.0], [2.0, 0.0, 1.0]])
    with pytest.raises(ValueError, match=r"point major axis ℓ must lie in \(0, inf\]"):
        cs.associated_cone([0.0, 0.0, -1.0], 1.0, 0.0)


def test_bad_arguments_name_the_value_and_range():
    closed = r"e must lie in \[0, 1\] for an ellipse or its degenerate limit; got 1\.5"
    with pytest.raises(ValueError, match=closed):
        cs.orbit_point_from_elements(1.0, 1.5, 0.0)
    with pytest.raises(ValueError, match=r"ell must lie in \(0, inf\]; got 0\.0"):
        cs.orbit_point_from_elements(0.0, 0.5, 0.0)
    with pytest.raises(ValueError, match=r"s must lie in \[0, inf\]; got -1\.0"):
        cs.locus_through_point([1.0, 0.0], -1.0, 0.0)
    with pytest.raises(ValueError, match=r"mu must lie in \(0, inf\]"):
        cs.orbit_point([1.0, 0.0], [0.0, 1.0], mu=0.0)
    with pytest.raises(ValueError, match=r"r must have shape \(\.\.\., 2\)"):
        cs.orbit_point([1.0, 0.0, 0.0], [0.0, 1.0, 0.0])
    with pytest.raises(ValueError, match="psi must be finite"):
        cs.boundary_trace([0.0, 0.0, 2.0], np.nan)


# ---------------------------------------------------------------------------------------
# the claims of section I.c


@settings(max_examples=150, deadline=None)
@given(ellipse, ellipse)
def test_inequality_3_decides_intersection(el_a, el_b):
    """``|l' - l| <= |f' - f|`` exactly when the physical curves meet."""
    pa, pb = point_of(el_a), point_of(el_b)
    residual = float(cs.tangency_residual(pa, pb))
    assume(abs(residual) > MARGIN * max(pa[2], pb[2]))
    lo, hi = extremes_along(lambda t: polar_curve(*el_a, t), lambda x: implicit(*el_b, x))
    meet = lo <= 0.0 <= hi
    assert meet == (residual > 0)
    assert bool(cs.orbits_intersect(pa, pb)) == meet


@settings(max_examples=60, deadline=None)
@given(ellipse, st.floats(0.0, 2 * np.pi), st.floats(0.3, 1.3))
def test_equal_flight_path_angles_give_tangency(el, nu, speed_ratio):
    """Same position, parallel velocity: the equality in (3), and the curves only touch."""
    r, v = state(*el, nu)
    assume(abs(speed_ratio - 1) > 1e-2)
    assume(speed_ratio**2 * (v @ v) < 2 / np.linalg.norm(r) * (1 - 1e-3))
    pa, pb = cs.orbit_point(r, v), cs.orbit_point(r, speed_ratio * v)
    scale = max(pa[2], pb[2])
    assert abs(float(cs.tangency_residual(pa, pb))) <= EPS * scale
    # F, F' and P on one line, P outside the segment FF'.
    u, w = pa[:2] - r, pb[:2] - r
    assert abs(u[0] * w[1] - u[1] * w[0]) <= EPS * scale**2
    assert u @ w >= 0
    ell_b, e_b, w_b = cs.elements_from_orbit_point(pb)
    lo, hi = extremes_along(
        lambda t: polar_curve(*el, t), lambda x: implicit(ell_b / 2, e_b, w_b, x)
    )
    # A touch, no crossing: the faster orbit encloses E but for the contact (so E's points
    # are inside it, g <= 0), the slower one lies inside E (g >= 0 on E).
    tol = 1e-9 * scale
    if speed_ratio > 1:
        assert abs(hi) <= tol and lo < -tol
    else:
        assert abs(lo) <= tol and hi > tol


@settings(max_examples=100, deadline=None)
@given(
    ellipse,
    st.floats(0.05, 3.0),
    st.floats(0.0, 0.95),
    st.floats(0.0, 2 * np.pi),
    st.booleans(),
)
def test_associated_cone_divides_accessible_from_inaccessible(el, height, spread, psi, upper):
    """Inside the upper half cone: wholly outside E; inside the lower half: wholly inside."""
    pe = point_of(el)
    s = height if upper else -height
    other = pe + np.array([spread * height * np.cos(psi), spread * height * np.sin(psi), s])
    assume(other[2] > np.hypot(other[0], other[1]) * (1 + 1e-9))
    ell_o, e_o, w_o = cs.elements_from_orbit_point(other)
    curve = polar_curve(ell_o / 2, e_o, w_o, np.linspace(0, 2 * np.pi, N_SAMPLES))
    g = implicit(*el, curve)
    if upper:
        assert (g > 0).all() and cs.encloses(other, pe)
    else:
        assert (g < 0).all() and cs.encloses(pe, other)
    assert not cs.orbits_intersect(pe, other)


@settings(max_examples=100, deadline=None)
@given(
    st.floats(0.2, 5.0),
    st.floats(0.0, 2 * np.pi),
    st.floats(0.0, 0.999),
    st.floats(0.0, 2 * np.pi),
)
def test_orbits_through_a_point_lie_on_the_locus_cone(r_mag, theta, speed_fraction, direction):
    p = r_mag * np.array([np.cos(theta), np.sin(theta)])
    speed = speed_fraction * np.sqrt(2.0 / r_mag)
    point = cs.orbit_point(p, speed * np.array([np.cos(direction), np.sin(direction)]))
    s = point[2] - r_mag
    assert s >= -EPS * point[2]
    np.testing.assert_allclose(np.linalg.norm(point[:2] - p), s, atol=EPS * point[2])
    azimuth = np.arctan2(point[1] - p[1], point[0] - p[0])
    np.testing.assert_allclose(
        cs.locus_through_point(p, max(s, 0.0), azimuth), point, atol=1e-10 * point[2]
    )


@settings(max_examples=60, deadline=None)
@given(ellipse)
def test_boundary_trace_projects_onto_the_orbit(el):
    pe = point_of(el)
    trace = cs.boundary_trace(pe, np.linspace(0, 2 * np.pi, 181))
    a = el[0]
    np.testing.assert_allclose(implicit(*el, trace[:, :2]), 0.0, atol=EPS * a)
    # On Σ, and on the lower half of the associated cone of E.
    np.testing.assert_array_equal(trace[:, 2], np.hypot(trace[:, 0], trace[:, 1]))
    np.testing.assert_allclose(
        pe[2] - trace[:, 2], np.linalg.norm(trace[:, :2] - pe[:2], axis=-1), atol=EPS * a
    )
    # The degenerate ellipse at each point of E is tangent to E.
    assert (np.abs(cs.tangency_residual(pe, trace)) <= EPS * a).all()


def test_boundary_trace_of_a_degenerate_ellipse_is_its_vertex():
    pe = cs.degenerate_orbit_point([0.6, -0.8])
    np.testing.assert_array_equal(cs.boundary_trace(pe, [0.0, 1.0, 2.0, 4.0]), np.tile(pe, (4, 1)))


# ---------------------------------------------------------------------------------------
# escape and the four-impulse bound


@pytest.mark.parametrize("el", [(1.0, 0.0, 0.0), (2.0, 0.3, 1.0), (0.7, 0.95, 4.0)])
def test_minimum_escape_impulse_is_the_least_over_the_orbit(el):
    a, e, omega = el
    nu = np.linspace(-np.pi, np.pi, 20001)
    states = [state(a, e, omega, n) for n in nu]
    r = np.array([np.linalg.norm(s[0]) for s in states])
    v = np.array([np.linalg.norm(s[1]) for s in states])
    # At each point the least impulse to escape speed is along the velocity.
    brute = np.min(np.sqrt(2.0 / r) - v)
    assert float(cs.minimum_escape_impulse(point_of(el))) == pytest.approx(brute, rel=1e-12)


@pytest.mark.parametrize("r1, r2", [(1.0, 2.0), (1.0, 15.58), (3.0, 0.4)])
def test_four_impulse_bound_is_the_limit_of_bielliptic_transfers(r1, r2):
    """Three tangential impulses via an apoapsis R: their total tends to the bound."""

    def speed(r, a):
        return np.sqrt(2.0 / r - 1.0 / a)

    big = np.array([1e4, 1e6, 1e8, 1e10])
    total = (
        (speed(r1, (r1 + big) / 2) - speed(r1, r1))
        + (speed(big, (r2 + big) / 2) - speed(big, (r1 + big) / 2))
        + (speed(r2, (r2 + big) / 2) - speed(r2, r2))
    )
    bound = cs.four_impulse_bound([0.0, 0.0, 2 * r1], [0.0, 0.0, 2 * r2])
    gap = total - bound
    # The far impulse and the periapsis shortfalls vanish like R**-1/2.
    assert (np.abs(gap) < 3.0 / np.sqrt(big)).all()
    np.testing.assert_allclose(
        cs.minimum_escape_impulse(cs.degenerate_orbit_point([1.0, 0.0])), 0.0, atol=0.0
    )
