"""The convex portion of the metric body: Culp's slicing method against the support function."""

import numpy as np
import pytest

from hodolib.busemann import metric_body
from hodolib.busemann import necessary_condition as nc
from hodolib.twobody import conics

RNG = np.random.default_rng(19660715)


@pytest.mark.parametrize("e", [1e-3, 0.3, 0.7, 0.9])
def test_tangent_plane_contains_finite_difference_tangents(e):
    """c · ρ = 1 and c · ∂ρ = 0 with tangents by central differences (error O(h²))."""
    delta = RNG.uniform(0.05, np.pi - 0.05, 50)
    psi = RNG.uniform(-1.4, 1.4, 50)
    h = 1e-5
    c = nc.tangent_plane_coordinates(e, delta, psi)
    rho, _ = nc.unit_body(e, delta, psi)
    t_psi = (nc.unit_body(e, delta, psi + h)[0] - nc.unit_body(e, delta, psi - h)[0]) / (2 * h)
    t_delta = (nc.unit_body(e, delta + h, psi)[0] - nc.unit_body(e, delta - h, psi)[0]) / (2 * h)
    scale = np.linalg.norm(c, axis=-1)
    assert np.allclose(np.sum(c * rho, axis=-1), 1.0, rtol=0, atol=1e-9)
    assert np.all(np.abs(np.sum(c * t_psi, axis=-1)) <= 1e-7 * scale)
    assert np.all(np.abs(np.sum(c * t_delta, axis=-1)) <= 1e-7 * scale)


def test_symmetries_map_the_body_onto_itself():
    """Eqs. (29)-(32) on random points: images are body points at the mapped parameters."""
    e = RNG.uniform(0, 0.95, 200)
    delta = RNG.uniform(-np.pi, np.pi, 200)
    psi = RNG.uniform(-np.pi, np.pi, 200)
    rho = nc.unit_body(e, delta, psi)[0]
    mirrored = nc.unit_body(e, *nc.mirror_parameters(delta, psi))[0]
    rotated = nc.unit_body(e, *nc.bottom_parameters(delta, psi))[0]
    assert np.allclose(nc.mirror_xz(rho), mirrored, rtol=0, atol=1e-12 * np.abs(rho).max())
    assert np.allclose(nc.rotate_about_y(rho), rotated, rtol=0, atol=1e-12 * np.abs(rho).max())


@pytest.mark.parametrize("e", [0.05, 0.5, 0.9])
def test_slicing_and_support_methods_agree(e):
    """Every bitangent of the slicing method ends on the lip edge of the support method."""
    for level in (0.01, 0.1, 0.4):
        b = nc.slicing_bitangents(e, level, np.radians(np.arange(0.0, 180.001, 1.0)))
        if b.kind.size == 0:
            continue
        lip = nc.lip_boundaries(e, b.delta1)
        edge = np.where(b.kind == "top", lip.psi_top, lip.psi_mantle)
        assert np.all(np.abs(b.psi1 - edge) < 1e-9)
        gap = nc.support_gap(e, b.delta1, b.psi1)[0]
        assert np.all(gap < 1e-10)


def test_lip_is_a_supported_interval_between_horizontal_and_velocity():
    for e in (0.01, 0.4, 0.8):
        delta = np.radians(np.linspace(5, 175, 18))
        lip = nc.lip_boundaries(e, delta)
        gamma = np.arctan2(e * np.sin(delta), 1 - e * np.cos(delta))
        assert np.all((-gamma < lip.psi_mantle) & (lip.psi_mantle < lip.psi_top))
        assert np.all(lip.psi_top < 0)
        inside = 0.5 * (lip.psi_mantle + lip.psi_top)
        assert np.all(nc.support_gap(e, delta, inside)[0] <= nc.GAP_TOLERANCE)
        for edge, sign in ((lip.psi_top, 1), (lip.psi_mantle, -1)):
            assert np.all(nc.support_gap(e, delta, edge + sign * 1e-6)[0] > 0)


def test_sampled_hull_agrees_with_support_function_to_grid_resolution():
    """qhull on a 1° sample classifies points a grid step away from an edge correctly."""
    e = 0.5
    body = metric_body.convex_portion(e, 1.0, delta=360, psi=360)
    half = (body.delta > 0.1) & (body.delta < np.pi - 0.1)
    d = body.delta[half]
    lip = nc.lip_boundaries(e, d)
    step = body.psi[1]
    psi = np.angle(np.exp(1j * body.psi))
    clear_in = (psi > lip.psi_mantle[:, None] + step) & (psi < lip.psi_top[:, None] - step)
    clear_out = (psi < lip.psi_mantle[:, None] - step) | (psi > lip.psi_top[:, None] + step)
    upper = np.cos(body.psi) > 0
    on = body.on_hull[half]
    assert np.all(on[clear_in & upper[None, :]])
    assert not np.any(on[clear_out & upper[None, :]])


def test_region_symmetry_and_hohmann_group():
    e = np.array([0.0, 0.2, 0.6, 0.9])[:, None]
    theta = np.radians([0.0, 45.0, 180.0])[None, :]
    b = nc.necessary_condition_bounds(e, theta)
    m = nc.necessary_condition_bounds(e, -theta)
    assert np.allclose(m.psi_star_top, -b.psi_star_mantle, atol=1e-12)
    # γ(π) from the conic is a rounding error, ~1e-16 rad, not exactly 0
    assert np.allclose(b.psi_star_mantle[:, [0, 2]], 0, atol=1e-14)
    assert np.allclose(b.psi_star_top[0], 0, atol=1e-14)
    assert np.all(nc.satisfies_necessary_condition(e, theta[:, [0, 2]], 0.0))


def test_psi_star_bounds_lie_between_horizontal_and_velocity():
    theta = np.radians(np.linspace(3, 177, 30))
    for e in (0.1, 0.5, 0.9):
        b = nc.necessary_condition_bounds(e, theta)
        gamma = conics.flight_path_angle(e, theta)
        assert np.all((0 < b.psi_star_mantle) & (b.psi_star_top < gamma))


def test_lip_breaks_up_above_e_092():
    lip = nc.lip_boundaries(0.95, np.radians([1.0, 5.0, 40.0]))
    assert np.isnan(lip.psi_top[1]) and np.isfinite(lip.psi_top[[0, 2]]).all()


@pytest.mark.parametrize(
    "call, match",
    [
        (
            lambda: nc.necessary_condition_bounds(1.0, 0.0),
            r"e must lie in \[0, 1\) for an ellipse; got 1\.0",
        ),
        (
            lambda: nc.necessary_condition_bounds(-0.2, 0.0),
            r"e must lie in \[0, 1\) for an ellipse; got -0\.2",
        ),
        (lambda: nc.lip_boundaries(0.5, 4.0), r"delta must lie in \[0, 3.14159\]"),
        (lambda: nc.satisfies_necessary_condition(0.5, 0.0, -3.2), "psi_star must lie in"),
        (lambda: nc.tangent_plane_coordinates(0.5, np.nan, 0.0), "delta must be finite"),
        (lambda: nc.slicing_bitangents(0.0, 0.1), r"e must lie in \(0, 1\)"),
    ],
)
def test_bad_input_raises(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_bounds_of_many_orbits_at_once_are_those_of_each():
    """One call over an array of eccentricities (distinct search grids per row) gives the
    bounds of one call per eccentricity, exactly: the rows are independent."""
    e = np.array([0.2, 0.6, 0.6, 0.9, 0.93])
    theta = np.radians([30.0, 150.0, -150.0, 100.0, 120.0])
    together = nc.necessary_condition_bounds(e, theta)
    for k in range(e.size):
        alone = nc.necessary_condition_bounds(float(e[k]), theta[k])
        for a, b in zip(together, alone, strict=True):
            assert a[k] == b or (np.isnan(a[k]) and np.isnan(b))


def test_support_function_bounds_the_body():
    """h(n) is attained and no point of a dense sample rises above it."""
    e = 0.5
    rng = np.random.default_rng(4)
    n = rng.normal(size=(20, 3))
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    h, d, p = nc.support_function(e, n)
    attained, _ = nc.unit_body(e, d, p)
    np.testing.assert_allclose(np.sum(n * attained, axis=-1), h, atol=1e-14)
    dd, pp = np.meshgrid(np.linspace(0, 2 * np.pi, 721), np.linspace(0, 2 * np.pi, 361))
    sample = nc.unit_body(e, dd, pp)[0].reshape(-1, 3)
    assert np.all((sample @ n.T).max(axis=0) <= h + 1e-14)


@pytest.mark.parametrize("e", [0.0, 0.2, 0.6, 0.9])
def test_membership_agrees_with_the_bounds(e):
    """The point test (the support gap at the point) and the bisected bounds agree on every
    impulse farther than the bisection's resolution from an edge, on both bodies, and the
    array form (one search grid per eccentricity) equals the scalar one."""
    rng = np.random.default_rng(int(e * 10) + 7)
    theta = rng.uniform(-np.pi, np.pi, 400)
    b = nc.necessary_condition_bounds(e, theta)
    # half of the directions near the band, half anywhere; the reversed ones on the lower body
    psi = np.concatenate(
        [
            b.psi_star_mantle[:200] + rng.uniform(-0.05, 0.1, 200),
            rng.uniform(-np.pi, np.pi, 200),
        ]
    )
    psi = np.angle(np.exp(1j * np.concatenate([psi, psi + np.pi])))
    th = np.concatenate([theta, theta])
    lo, hi = np.tile(b.psi_star_mantle, 2), np.tile(b.psi_star_top, 2)
    expected = np.zeros(800, dtype=bool)
    clear = np.ones(800, dtype=bool)
    for upper in (psi, np.angle(np.exp(1j * (psi + np.pi)))):
        expected |= (lo <= upper) & (upper <= hi)
        clear &= np.minimum(np.abs(upper - lo), np.abs(upper - hi)) > 1e-9
    got = nc.satisfies_necessary_condition(e, th, psi)
    assert np.array_equal(got[clear], expected[clear])
    assert np.array_equal(nc.satisfies_necessary_condition(np.full(800, e), th, psi), got)


def test_unit_body_is_the_metric_body_of_size_one():
    """The written-out point and normal of the unit body are metric_body's eqs. (20)-(23)
    at ℓ = μ = 1 and the dv that makes R (1 - e²)^(1/2) = 1, to rounding."""
    rng = np.random.default_rng(23)
    e, delta, psi = rng.uniform(0, 0.95, 500), rng.uniform(-7, 7, 500), rng.uniform(-7, 7, 500)
    rho, n = nc.unit_body(e, delta, psi)
    dv = 1.0 / np.sqrt(2.0 * (1.0 - e * e))
    ref = metric_body.metric_body_surface(e, 1.0, delta, psi, dv=dv)
    normal = metric_body.metric_body_normal(e, 1.0, delta, psi, dv=dv)
    normal /= np.linalg.norm(normal, axis=-1, keepdims=True)
    normal *= np.sign(np.sum(normal * ref, axis=-1, keepdims=True))
    np.testing.assert_allclose(rho, ref, rtol=0, atol=1e-14)
    np.testing.assert_allclose(n, normal, rtol=0, atol=1e-13)
