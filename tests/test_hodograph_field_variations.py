"""Tests of hodolib.hodograph.field_variations (Altman, Sections 8.4-8.8)."""

import time

import numpy as np
import pytest

from hodolib.hodograph.acceleration import (
    acceleration_hodograph_derivatives,
    acceleration_hodograph_radius,
)
from hodolib.hodograph.field_variations import (
    ballistic_hodograph_curvature,
    intrinsic_partials,
    log_mass_rate,
    polar_partials,
    propagate_variations,
    swept_area,
    tangent_angle_prime,
)
from hodolib.numerics.differences import central_difference
from hodolib.numerics.plane_curves import curvature

CASES = [(1.0, 1e-4), (1.0, 0.5), (1.3, 0.2), (1.0, 0.99), (1.0, 1.5)]


@pytest.mark.parametrize(("C", "R"), CASES)
def test_curvature_matches_the_sampled_curve(C, R):
    phi = np.linspace(-2.0, 2.0, 41)
    _, dq, ddq = acceleration_hodograph_derivatives(C, R, phi)
    assert np.allclose(ballistic_hodograph_curvature(C, R, phi), curvature(dq, ddq), rtol=1e-12)


@pytest.mark.parametrize(("C", "R"), CASES)
def test_polar_partials_are_derivatives(C, R):
    phi = np.linspace(-2.0, 2.0, 21)
    p = polar_partials(C, R, phi)
    h = 1e-5
    rho = acceleration_hodograph_radius
    fd = {
        "rho_C": central_difference(lambda x: rho(x, R, phi), np.array(C), h),
        "rho_phi": central_difference(lambda x: rho(C, R, x), phi, h),
        "theta_C": central_difference(lambda x: tangent_angle_prime(x, R, phi), np.array(C), h),
        "theta_phi": central_difference(lambda x: tangent_angle_prime(C, R, x), phi, h),
    }
    for k, v in fd.items():
        assert np.allclose(p[k], v, rtol=1e-8, atol=1e-9), k


def test_intrinsic_partials_are_derivatives():
    rho, th, phi = 1.7, 0.3, 1.1
    p = intrinsic_partials(rho, th, phi)

    def kappa(r, t, f):
        return intrinsic_partials(r, t, f)["kappa"]

    h = 1e-5
    assert np.isclose(p["kappa_theta"], central_difference(lambda x: kappa(rho, x, phi), th, h))
    assert np.isclose(p["kappa_phi"], central_difference(lambda x: kappa(rho, th, x), phi, h))
    assert np.isclose(p["kappa_rho"], central_difference(lambda x: kappa(x, th, phi), rho, h))


def test_propagation_is_first_order():
    miss = []
    for h in (2e-3, 1e-3):
        d = propagate_variations(1.0, 0.5, 1.0, h, 0.5 * h, h)
        actual = ballistic_hodograph_curvature(1.0 + h, 0.5 + 0.5 * h, 1.0 + h) - (
            ballistic_hodograph_curvature(1.0, 0.5, 1.0)
        )
        miss.append(abs(d["d_kappa"] - actual))
    assert 3.5 < miss[0] / miss[1] < 4.5


def test_errors_name_the_bad_value():
    with pytest.raises(ValueError, match="C \\+ R cos phi > 0"):
        ballistic_hodograph_curvature(1.0, 2.0, 3.0)
    with pytest.raises(ValueError, match="theta_p"):
        intrinsic_partials(1.0, 2.0, 1.0)
    with pytest.raises(ValueError, match="phi - gamma"):
        log_mass_rate(0.1, 0.1, 1.0, 1.0 - np.pi / 2)


def test_swept_area_of_a_sector():
    a = np.linspace(0.0, 1.0, 4001)
    arc = np.stack([np.cos(a), np.sin(a)], -1)
    radius = np.stack([np.linspace(1.0, 0.0, 3), np.zeros(3)], -1)
    ray = np.stack([np.linspace(0.0, np.cos(1.0), 3), np.linspace(0.0, np.sin(1.0), 3)], -1)
    assert np.isclose(swept_area(np.concatenate([radius, ray[1:]]), arc), 0.5, rtol=1e-6)


def test_million_points_in_half_a_second():
    phi = np.linspace(-3.0, 3.0, 1_000_000)
    start = time.perf_counter()
    ballistic_hodograph_curvature(1.0, 0.5, phi)
    polar_partials(1.0, 0.5, phi)
    elapsed = time.perf_counter() - start
    assert elapsed < 2.0  # 0.5 s on an idle core; slack for a shared machine
