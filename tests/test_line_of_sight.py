"""Tests of hodolib.relative.line_of_sight against angles measured between position vectors."""

import numpy as np
import pytest

from hodolib.relative import line_of_sight as los
from hodolib.relative import shell_coordinates as sc


def positions(xi, eta, phi_T=0.7):
    """Inertial positions (r_T = 1) of target and interceptor at relative (xi, eta)."""
    e_x = np.array([np.cos(phi_T), np.sin(phi_T), 0.0])
    e_y = np.array([-np.sin(phi_T), np.cos(phi_T), 0.0])
    r_t = e_x
    r_i = r_t + np.multiply.outer(xi, e_x) + np.multiply.outer(eta, e_y)
    return r_i, np.broadcast_to(r_t, r_i.shape)


rng = np.random.default_rng(5)
XI = rng.uniform(-0.3, 0.3, 200)
ETA = rng.uniform(-0.6, 0.6, 200)


def wrap(a):
    return np.angle(np.exp(1j * a))


def test_angles_match_positions_in_every_quadrant():
    r_i, r_t = positions(XI, ETA)
    ref_los, ref_LOS = los.line_of_sight_from_positions(r_i, r_t, [0, 0, 1.0])
    assert np.allclose(wrap(los.los_from_target(XI, ETA) - ref_los), 0, atol=1e-12)
    assert np.allclose(wrap(los.los_from_interceptor(XI, ETA) - ref_LOS), 0, atol=1e-12)


def test_shell_form_equals_cartesian_form():
    shell = sc.cartesian_to_shell(np.stack([XI, ETA, 0 * XI, 0 * XI], -1))
    assert np.allclose(
        wrap(
            los.los_from_interceptor_shell(shell[:, 0], shell[:, 1])
            - los.los_from_interceptor(XI, ETA)
        ),
        0,
        atol=1e-12,
    )


def test_range_above_the_target():
    above = np.hypot(1 + XI, ETA) > 1
    angle = los.los_from_interceptor(XI[above], ETA[above])
    assert np.all((angle > np.pi) & (angle < 2 * np.pi))


def test_printed_one_argument_form_is_off_by_pi_behind():
    xi, eta = 0.01, -0.02
    printed = np.pi + np.arctan(eta / (1 + xi)) + np.arctan(xi / eta)
    assert np.isclose(wrap(printed + np.pi - los.los_from_interceptor(xi, eta)), 0, atol=1e-14)


@pytest.mark.parametrize(
    ("func", "args", "match"),
    [
        (los.los_from_target, (0.0, 0.0), "zero separation"),
        (los.angular_offset, (-1.0, 0.0), "centre"),
        (los.los_from_interceptor_shell, (-1.0, 0.1), "lam"),
        (los.los_from_interceptor_shell, (0.0, 4.0), "sigma"),
        (los.line_of_sight_from_positions, ([1.0, 0, 0], [1.1, 0, 0], [0, 0, 0]), "normal"),
    ],
)
def test_bad_input(func, args, match):
    with pytest.raises(ValueError, match=match):
        func(*args)
