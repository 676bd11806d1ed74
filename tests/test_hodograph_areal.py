"""Tests of the areal map of time (hodolib.hodograph.areal), against independent computations."""

import time

import numpy as np
import pytest

from hodolib.hodograph.areal import (
    areal_map_point,
    areal_parameters,
    fit_cartesian_oval,
    fit_cassini_oval,
    integrated_areal_map,
    oval_extremes,
    sampled_areal_map,
)
from hodolib.hodograph.parameters import hodograph_state
from hodolib.numerics.polylines import polygon_area
from hodolib.twobody.conics import mean_to_eccentric


def _intersection(C, R, E):
    """F by a linear solve: the ray from O at M meets the line AP."""
    M = E - R / C * np.sin(E)
    d = np.array([np.sin(M), np.cos(M)])
    w = np.array([C * np.sin(E), C * np.cos(E) - R])
    s, _ = np.linalg.solve(np.stack([d, -w], -1), np.array([0.0, R]))
    return s * d


@pytest.mark.parametrize("C, R", [(1.0, 0.2), (1.0, 0.5), (2.0, 1.9), (1.3, 0.01)])
def test_map_point_is_the_intersection(C, R):
    for E in (0.3, 1.2, 2.9, 3.5, 5.9):
        F = areal_map_point(C, R, E)
        np.testing.assert_allclose(F, _intersection(C, R, E), rtol=0, atol=1e-9 * C)


def test_map_point_limits_at_the_apsides():
    C, R = 1.0, 0.5
    for E, y in ((1e-6, C**2 / (2 * C - R)), (np.pi - 1e-6, -(C**2) / (2 * C + R))):
        np.testing.assert_allclose(areal_map_point(C, R, E)[1], y, rtol=1e-9)
    np.testing.assert_allclose(areal_map_point(C, R, [0.0, np.pi])[:, 1], [2 / 3, -0.4])


def test_parameters_follow_the_triangle():
    C, R = 1.0, 0.6
    E = np.linspace(-7.0, 7.0, 57)
    xp, beta = areal_parameters(C, R, E)
    P = C * np.stack([np.sin(E), np.cos(E)], -1)
    np.testing.assert_allclose(xp, np.hypot(P[:, 0], P[:, 1] - R), rtol=1e-14)
    np.testing.assert_allclose(np.sin(beta), P[:, 0] / xp, atol=1e-14)
    assert np.all(np.abs(beta - E) < np.pi / 2)
    assert np.all(np.diff(beta) > 0)  # continuous through the revolutions


def test_the_swept_area_is_c2_m_over_2():
    C, R, E = 1.3, 0.4, 2.2
    th = np.linspace(0.0, E, 20001)
    region = np.concatenate([[[0.0, R]], C * np.stack([np.sin(th), np.cos(th)], -1)])
    M = E - R / C * np.sin(E)
    assert abs(-polygon_area(region) - C**2 * M / 2) < 1e-8


def test_sampled_map_against_kepler():
    C, R = 1.0, 0.7
    n = (C**2 - R**2) ** 1.5
    t = np.linspace(0.1, 9.0, 13)
    E_kepler = mean_to_eccentric(n * t, R / C)
    q = integrated_areal_map(C, R, samples=8)
    assert abs(q["period"] - 2 * np.pi / n) < 1e-10
    from hodolib.twobody.integrator import integrate_two_body

    r0, v0 = hodograph_state(C, R, 0.4, 0.0)  # a turned orbit
    r, v = integrate_two_body(r0, v0, t, rtol=1e-13, atol=1e-13)
    m = sampled_areal_map(r, v)
    np.testing.assert_allclose(np.mod(m["E"], 2 * np.pi), np.mod(E_kepler, 2 * np.pi), atol=1e-10)
    np.testing.assert_allclose(m["C"], C, rtol=1e-11)
    np.testing.assert_allclose(m["R"], R, rtol=1e-10)


def test_x_max_condition():
    C, R = 1.0, 0.8
    ext = oval_extremes(C, R)
    E = ext["E_x_max"]
    assert abs(2 * E - R / C * np.sin(E) - np.pi) < 1e-14
    E_grid = np.linspace(0.0, np.pi, 200001)
    assert abs(np.max(areal_map_point(C, R, E_grid)[:, 0]) - ext["x_max"]) < 1e-10


def test_oval_fits_recover_true_ovals_and_reject_the_locus():
    t = np.linspace(0, 2 * np.pi, 60, endpoint=False)
    rho2 = np.cos(2 * t) + np.sqrt(np.cos(2 * t) ** 2 + 1.5**4 - 1)
    assert fit_cassini_oval(np.sqrt(rho2) * np.sin(t), np.sqrt(rho2) * np.cos(t)).rms < 1e-10
    ellipse = fit_cartesian_oval(0.6 * np.sin(t), -0.3 + np.cos(t))
    assert ellipse.rms < 1e-10
    F = areal_map_point(1.0, 0.5, t)
    assert fit_cassini_oval(*F.T).rms > 1e-4
    assert fit_cartesian_oval(*F.T).rms > 1e-6


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: areal_parameters(1.0, 1.2, 0.1), "R/C must lie in \\[0, 1\\)"),
        (lambda: areal_map_point(1.0, 0.0, 0.1), "R/C must lie in \\(0, 1\\)"),
        (lambda: areal_map_point(-1.0, 0.5, 0.1), "C must"),
        (lambda: areal_parameters(1.0, 0.5, np.nan), "E must be finite"),
        (lambda: fit_cassini_oval([0.0] * 3, [1.0] * 3), "at least 8"),
        (lambda: oval_extremes(1.0, 1.0), "R/C must lie in \\(0, 1\\)"),
        (lambda: integrated_areal_map(1.0, 0.0), "R/C must lie in \\(0, 1\\)"),
    ],
)
def test_bad_input_is_named(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_a_million_points_quickly():
    # the target is 0.5 s on one unloaded core; the bound leaves room for a shared machine
    E = np.linspace(0.0, 2 * np.pi, 10**6)
    best = {}
    for name, f in (("map point", areal_map_point), ("parameters", areal_parameters)):
        times = []
        for _ in range(3):
            start = time.perf_counter()
            f(1.0, 0.5, E)
            times.append(time.perf_counter() - start)
        best[name] = min(times)
    assert max(best.values()) < 1.5, best
