"""Busemann's metric body against the real orbit change from an applied impulse."""

import time

import numpy as np
import pytest

from hodolib.busemann import metric_body
from hodolib.twobody import conics

EPS = np.finfo(float).eps
RNG = np.random.default_rng(20260613)
AWKWARD_E = [0.0, 1e-9, 1e-4, 0.3, 0.9, 0.95]


def _cases(n):
    """Eccentricities (awkward ones and random ones in [0, 0.95]), positions, directions."""
    e = np.concatenate([np.repeat(AWKWARD_E, 8), RNG.uniform(0.0, 0.95, n)])
    delta = RNG.uniform(0.0, 2 * np.pi, e.size)
    psi = RNG.uniform(0.0, 2 * np.pi, e.size)
    # both apses with the tangential and normal directions, for every awkward eccentricity
    n_awkward = 8 * len(AWKWARD_E)
    delta[:n_awkward] = np.tile(np.repeat([0.0, np.pi], 4), len(AWKWARD_E))
    psi[:n_awkward] = np.tile([0.0, np.pi / 2, np.pi, 1.5 * np.pi], 2 * len(AWKWARD_E))
    return e, delta, psi


def _speed_and_escape(e, ell, delta, mu=1.0):
    """v² and the escape speed² at the position, from the conic's state vector."""
    r, theta = metric_body.position_from_delta(e, ell, delta)
    rv, vv = conics.perifocal_state(0.5 * ell * (1 - e**2), e, theta, mu)
    return np.sum(vv**2, axis=-1), 2 * mu / np.linalg.norm(rv, axis=-1)


@pytest.mark.parametrize(("ell", "mu"), [(2.0, 1.0), (0.37, 1.0), (7.5, 3.0)])
def test_surface_is_the_first_order_orbit_change(ell, mu):
    """Eqs. (19)-(20) equal the central difference of the real orbit change, to O(dv²).

    The truncation is kappa dv² times the local size A = v l² / mu (leading term, see
    impulse_truncation_coefficient, whose derivation is independent of eq. (19)); twice that
    covers the O(dv⁴) remainder. Rounding in 1 / (2/r - v²/mu), amplified by
    ve² / (ve² - v²) = l / r, is divided by 2 dv.
    """
    e, delta, psi = _cases(300)
    dv = 1e-4 * np.sqrt(mu / ell)  # small against every speed scale of these orbits
    fd = (
        metric_body.impulse_displacement(e, ell, delta, psi, dv, mu)
        - metric_body.impulse_displacement(e, ell, delta, psi, -dv, mu)
    ) / (2 * dv)
    closed = metric_body.metric_body_surface(e, ell, delta, psi, mu=mu)
    v2, ve2 = _speed_and_escape(e, ell, delta, mu)
    kappa = metric_body.impulse_truncation_coefficient(e, ell, delta, mu)
    size = np.sqrt(v2) * ell**2 / mu
    roundoff = 1e3 * EPS * ell * ve2 / (ve2 - v2) / dv
    error = np.abs(fd - closed).max(axis=-1)
    assert np.all(error <= 2 * kappa * dv**2 * size + roundoff)
    # the bound is not vacuous: the tangential cases come within a factor 2 of it
    assert (error / (kappa * dv**2 * size)).max() > 0.5


def test_xi_is_the_change_of_major_axis_and_eta_the_rotation_of_f():
    """xi = dl (eq. (8)); (xi, eta) are the components of df along P->F and across it."""
    e, delta, psi = _cases(100)
    xi, eta = metric_body.metric_body_xi_eta(e, 2.0, delta, psi)
    rho = metric_body.metric_body_surface(e, 2.0, delta, psi)
    assert np.allclose(rho[..., 2], xi, rtol=0, atol=1e-14 * np.abs(xi).max())
    assert np.allclose(np.hypot(rho[..., 0], rho[..., 1]), np.hypot(xi, eta), rtol=1e-14)


def test_mu_and_dv_scale_the_body():
    """The body scales as dv / sqrt(mu), as eq. (19) says and the real impulse confirms."""
    d = metric_body.impulse_displacement(0.4, 3.0, 1.0, 0.5, 4e-5, mu=4.0)
    d0 = metric_body.impulse_displacement(0.4, 3.0, 1.0, 0.5, 2e-5, mu=1.0)
    # v scales as sqrt(mu): an impulse 2 dv at mu = 4 is the impulse dv at mu = 1
    assert np.allclose(d, d0, rtol=1e-9, atol=1e-15)
    rho = metric_body.metric_body_surface(0.4, 3.0, 1.0, 0.5, dv=4e-5, mu=4.0)
    assert np.allclose(rho, metric_body.metric_body_surface(0.4, 3.0, 1.0, 0.5, dv=2e-5))


def test_normal_is_the_cross_product_of_the_tangents():
    """Closed-form eq. (22) against central-difference tangents (step h, O(h²) error).

    The δ-derivatives grow like 1/Z with Z = (1 + e² - 2e cos δ)^(1/2) >= 1 - e >= 0.05,
    so the relative truncation of each tangent is below (h / 0.05)² = 4e-8 for h = 1e-5;
    rounding adds eps / h ~ 2e-11. The tolerance 1e-6 of |t_psi| |t_delta| covers both.
    """
    e, delta, psi = _cases(300)
    h = 1e-5

    def surface(d, p):
        return metric_body.metric_body_surface(e, 2.0, d, p)

    t_psi = (surface(delta, psi + h) - surface(delta, psi - h)) / (2 * h)
    t_delta = (surface(delta + h, psi) - surface(delta - h, psi)) / (2 * h)
    n = metric_body.metric_body_normal(e, 2.0, delta, psi)
    scale = np.linalg.norm(t_psi, axis=-1) * np.linalg.norm(t_delta, axis=-1)
    assert np.all(np.linalg.norm(n - np.cross(t_psi, t_delta), axis=-1) <= 1e-6 * scale)


def test_normal_vanishes_only_for_tangential_impulses_at_the_apses():
    n_apse = metric_body.metric_body_normal(0.6, 2.0, [0.0, np.pi], [[0.0], [np.pi]])
    assert np.abs(n_apse).max() < 1e-12
    n_circle = metric_body.metric_body_normal(0.0, 2.0, np.linspace(0, 6, 7), 0.0)
    assert np.abs(n_circle).max() < 1e-12
    e, delta, psi = _cases(200)
    off = np.abs(np.sin(psi)) > 1e-3
    n = metric_body.metric_body_normal(e[off], 2.0, delta[off], psi[off])
    assert np.all(np.linalg.norm(n, axis=-1) > 0)


def test_delta_is_the_angle_at_the_vacant_focus_of_the_real_triangle():
    """delta from the true anomaly against the triangle O F P of the conic's position."""
    e = np.concatenate([AWKWARD_E, RNG.uniform(0, 0.95, 200)])[:, None]
    theta = np.concatenate([[0.0, np.pi, 2 * np.pi - 1e-12], RNG.uniform(0, 2 * np.pi, 50)])
    ell = 2.0
    rv, _ = conics.perifocal_state(0.5 * ell * (1 - e**2), e, theta)
    focus = np.stack(np.broadcast_arrays(-ell * e, 0.0), axis=-1)
    fo, fp = -focus, rv - focus
    # For a circle F = O: the angle is measured from the periapsis direction (1, 0).
    ref = np.where(np.linalg.norm(fo, axis=-1, keepdims=True) > 0, fo, [1.0, 0.0])
    cross = ref[..., 0] * fp[..., 1] - ref[..., 1] * fp[..., 0]
    angle = np.mod(np.arctan2(cross, np.sum(ref * fp, axis=-1)), 2 * np.pi)
    delta = metric_body.delta_from_true_anomaly(e, theta)
    wrapped = np.angle(np.exp(1j * (delta - angle)))
    assert np.abs(wrapped).max() < 1e-12
    r, theta_back = metric_body.position_from_delta(e, ell, delta)
    assert np.allclose(r, np.linalg.norm(rv, axis=-1), rtol=1e-13)
    assert np.abs(np.angle(np.exp(1j * (theta_back - theta)))).max() < 1e-12


def test_delta_round_trip_and_range():
    e = np.concatenate([AWKWARD_E, [0.999]])[:, None]
    delta = np.concatenate([[0.0, np.pi, 2 * np.pi - 1e-9], RNG.uniform(0, 2 * np.pi, 100)])
    r, theta = metric_body.position_from_delta(e, 2.0, delta)
    assert np.all((theta >= 0) & (theta < 2 * np.pi))
    assert np.allclose(metric_body.delta_from_true_anomaly(e, theta), delta, rtol=0, atol=1e-12)
    # the law of cosines at F, the relation the report's eq. (15) rests on
    f = 2.0 * e
    assert np.allclose(r**2, f**2 + (2.0 - r) ** 2 - 2 * f * (2.0 - r) * np.cos(delta))
    assert np.allclose(theta[0], delta) and np.allclose(r[0], 1.0)  # the circle


def test_apply_impulse_is_covariant_under_rotation():
    point = np.array([-0.6 * 2.2, 0.0, 2.2])
    angle = 1.234
    c, s = np.cos(angle), np.sin(angle)
    rotated = np.array([c * point[0] - s * point[1], s * point[0] + c * point[1], point[2]])
    after = metric_body.apply_impulse(point, 0.7, 0.4, 0.05)
    after_rotated = metric_body.apply_impulse(rotated, 0.7, 0.4, 0.05)
    expected = np.array([c * after[0] - s * after[1], s * after[0] + c * after[1], after[2]])
    assert np.allclose(after_rotated, expected, rtol=0, atol=1e-13)
    assert np.allclose(metric_body.apply_impulse(point, 0.7, 0.4, 0.0), point, atol=1e-14)


def test_impulse_vector_is_outward_for_both_senses_of_motion():
    r = np.array([1.0, 0.0])
    for v in ([0.3, 1.1], [0.3, -1.1]):
        normal = metric_body.impulse_vector(r, v, np.pi / 2, 1.0)
        assert normal @ r > 0 and abs(normal @ np.array(v)) < 1e-15


def test_circular_orbit_convex_portion_is_the_rims():
    body = metric_body.convex_portion(0.0, 2.0, delta=90, psi=60)
    i, j = np.nonzero(body.on_hull)
    assert set(np.round(np.degrees(body.psi[j]), 9)) == {0.0, 180.0}
    assert np.array_equal(np.unique(i), np.arange(90))


def test_convex_portion_symmetry_and_tangential_points():
    """Mirror symmetry (29) of the convex portion; tangential points inside except at apses."""
    body = metric_body.convex_portion(0.5, 2.0, delta=360, psi=360)
    mirror = body.on_hull[(-np.arange(360)) % 360][:, (-np.arange(360)) % 360]
    assert np.array_equal(body.on_hull, mirror)
    depth = metric_body.hull_depth(body, body.points[:, 0])
    assert body.on_hull[[0, 180], 0].all() and np.abs(depth[[0, 180]]).max() < 1e-12
    away = np.abs(np.sin(body.delta)) > np.sin(np.radians(20))
    assert np.all(depth[away] > 1e-6 * body.size) and not body.on_hull[away, 0].any()


def test_convex_portion_agrees_with_the_depth_below_the_hull():
    """qhull's vertices and coplanar points are exactly the points at depth <= 1e-9 R."""
    for e in (0.0, 0.2, 0.8):
        body = metric_body.convex_portion(e, 2.0, delta=120, psi=120)
        depth = metric_body.hull_depth(body, body.points)
        assert depth.min() > -1e-12 * body.size
        assert np.array_equal(body.on_hull, depth <= 1e-9 * body.size)


def test_developable_surfaces_of_an_elliptic_orbit():
    body = metric_body.convex_portion(0.5, 2.0, delta=180, psi=180)
    labels = metric_body.developable_surfaces(body)
    assert set(labels) == {"lip", "top", "bottom", "mantle"}
    vertices = body.hull.simplices[labels == "lip"].ravel()
    assert body.on_hull.ravel()[vertices].all()


def test_hull_of_a_dense_grid_is_fast():
    start = time.perf_counter()
    metric_body.convex_portion(0.7, 2.0, delta=361, psi=181)
    assert time.perf_counter() - start < 5.0


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"e": 1.0}, r"e must lie in \[0, 1\) for an ellipse; got 1.0"),
        ({"e": -0.1}, r"e must lie in \[0, 1\) for an ellipse; got -0.1"),
        ({"e": float("nan")}, r"e must be finite; got nan"),
        ({"ell": 0.0}, r"ell must lie in \(0, inf\]; got 0.0"),
        ({"ell": -2.0}, r"ell must lie in \(0, inf\]; got -2.0"),
        ({"delta": float("inf")}, r"delta must be finite; got inf"),
        ({"psi": float("nan")}, r"psi must be finite; got nan"),
        ({"mu": 0.0}, r"mu must lie in \(0, inf\]; got 0.0"),
    ],
)
def test_bad_input_raises(kwargs, match):
    args = {"e": 0.3, "ell": 2.0, "delta": 0.1, "psi": 0.2} | kwargs
    mu = args.pop("mu", 1.0)
    for fun in (
        metric_body.metric_body_xi_eta,
        metric_body.metric_body_surface,
        metric_body.metric_body_normal,
    ):
        with pytest.raises(ValueError, match=match):
            fun(**args, mu=mu)
    with pytest.raises(ValueError, match=match):
        metric_body.impulse_displacement(**args, dv=1e-3, mu=mu)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"e": 1.0}, r"e must lie in \[0, 1\) for an ellipse; got 1.0"),
        ({"ell": 0.0}, r"ell must lie in \(0, inf\]; got 0.0"),
        ({"delta": 3}, r"delta must be an integer >= 4"),
        ({"psi": [0.0, 2.0, 1.0, 3.0]}, r"psi must be a strictly increasing"),
        ({"psi": [0.0, 1.0, 2.0, 7.0]}, r"psi must lie in \[0, 6.28319\); got 7.0"),
        ({"dv": 0.0}, r"dv must lie in \(0, inf\]; got 0.0"),
    ],
)
def test_convex_portion_bad_input(kwargs, match):
    args = {"e": 0.3, "ell": 2.0} | kwargs
    with pytest.raises(ValueError, match=match):
        metric_body.convex_portion(**args)


def test_position_and_delta_bad_input():
    with pytest.raises(ValueError, match=r"e must lie in \[0, 1\) for an ellipse; got 1.5"):
        metric_body.position_from_delta(1.5, 2.0, 0.0)
    with pytest.raises(ValueError, match=r"theta must be finite; got nan"):
        metric_body.delta_from_true_anomaly(0.2, float("nan"))
    with pytest.raises(ValueError, match=r"the configuration space holds ellipses only"):
        metric_body.apply_impulse([0.0, 0.0, 2.0], 0.0, 0.0, 0.5)


@pytest.mark.parametrize("e", [0.0, 0.3, 0.9])
def test_real_body_differences_meet_their_error_estimates(e):
    """The second- and fourth-order differences of real impulses against the closed form,
    within the estimates of impulse_difference_error; the fourth-order truncation estimate is
    tight where it dominates."""
    delta = np.array([0.0, 0.7, 2.0, np.pi, 4.5])[:, None]
    psi = np.array([0.0, 1.0, np.pi / 2, 2.5])[None, :]
    closed = metric_body.metric_body_surface(e, 2.0, delta, psi)
    r, _ = metric_body.position_from_delta(e, 2.0, delta)
    size = (np.sqrt(2 / r - 1) * 4.0)[..., None]  # v l^2 / mu at delta
    for order, truncation in ((2, 1e-9), (4, 1e-12)):
        dv = metric_body.impulse_difference_step(e, 2.0, delta, truncation, order=order)
        real = metric_body.metric_body_from_impulses(e, 2.0, delta, psi, dv, order=order)
        trunc, rnd = metric_body.impulse_difference_error(e, 2.0, delta, dv, order=order)
        np.testing.assert_allclose(trunc, truncation, rtol=1e-12)
        err = np.abs(real - closed) / size
        assert np.all(err <= (2 * trunc + rnd)[..., None])
    # at a larger step the fourth-order truncation dominates, and the estimate is within a
    # factor of two of it (the major axis' geometric series)
    dv = metric_body.impulse_difference_step(e, 2.0, delta, 1e-8, order=4)
    real = metric_body.metric_body_from_impulses(e, 2.0, delta, 0.0, dv, order=4)
    err = np.abs(real - metric_body.metric_body_surface(e, 2.0, delta, 0.0))[..., 2] / size[..., 0]
    assert 0.3e-8 < err.max() <= 2e-8


def test_anomaly_parameters_and_impulse_point():
    e, theta, psi_star = 0.6, np.array([0.0, 1.0, -2.0]), np.array([0.1, 0.2, 3.0])
    delta, psi = metric_body.anomaly_parameters(e, theta, psi_star)
    gamma = conics.flight_path_angle(e, theta)
    np.testing.assert_allclose(psi, psi_star - gamma)
    # delta at the vacant focus sees the position at the true anomaly theta
    np.testing.assert_allclose(
        np.angle(np.exp(1j * (metric_body.position_from_delta(e, 1.0, delta)[1] - theta))),
        0.0,
        atol=1e-13,
    )
    np.testing.assert_allclose(
        metric_body.impulse_point(e, 1.0, theta, psi_star),
        metric_body.metric_body_surface(e, 1.0, delta, psi),
    )


def test_spatial_body_of_a_planar_impulse_stays_in_the_plane():
    """An impulse in the orbital plane changes neither i nor Ω; one normal to it changes them
    and leaves a unchanged (the energy is quadratic in it)."""
    args = (1.3, 0.3, 0.5, 0.4, 0.6, 2.0)
    in_plane = metric_body.spatial_metric_body(*args, 0.7, 0.0)
    normal = metric_body.spatial_metric_body(*args, 0.0, np.pi / 2)
    np.testing.assert_allclose(in_plane[2:4], 0.0, atol=1e-8)
    assert abs(normal[0]) < 1e-8 and np.abs(normal[2:4]).min() > 1e-2
