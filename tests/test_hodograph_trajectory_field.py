"""Tests of the acceleration-space geometry of Altman's Section 8."""

import numpy as np
import pytest

from hodolib.hodograph.acceleration import acceleration_hodograph_points
from hodolib.hodograph.parameters import hodograph_state
from hodolib.hodograph.trajectory_field import (
    acceleration_hodograph_arc_length,
    acceleration_hodograph_frame,
    hodograph_tangent_angle,
    measured_acceleration_hodograph,
    space_curve_frame,
    state_from_hodograph_point,
    unit_vector_sets,
)
from hodolib.numerics.plane_curves import arc_length
from hodolib.twobody.conics import propagate_kepler


def test_frame_against_polygon_and_differences():
    phi = np.linspace(0.2, 2.9, 7)
    f = acceleration_hodograph_frame(1.0, 0.5, phi, 0.3)
    h = 1e-4
    ahead = acceleration_hodograph_points(1.0, 0.5, phi + h, 0.3)
    behind = acceleration_hodograph_points(1.0, 0.5, phi - h, 0.3)
    d1 = (ahead - behind) / (2 * h)
    assert np.allclose(f.tangent, d1 / np.linalg.norm(d1, axis=1)[:, None], atol=1e-7)
    assert np.allclose(f.speed, np.linalg.norm(d1, axis=1), rtol=1e-7)
    assert np.allclose(f.normal, np.stack([-f.tangent[:, 1], f.tangent[:, 0]], -1))


def test_arc_length_matches_polygon():
    phi = np.linspace(0.0, 2 * np.pi, 33)
    s = acceleration_hodograph_arc_length(1.0, 0.5, phi)
    pts = acceleration_hodograph_points(1.0, 0.5, np.linspace(0.0, 2 * np.pi, 2**15 + 1))
    assert s[-1] == pytest.approx(arc_length(pts)[-1], rel=1e-8)


def test_unit_vector_sets_agree_with_ballistic_frame():
    phi = np.linspace(-3.0, 3.0, 13)
    sets = unit_vector_sets(phi, hodograph_tangent_angle(1.0, 0.5, phi), 0.4)
    frame = acceleration_hodograph_frame(1.0, 0.5, phi, 0.4)
    assert np.allclose(sets["j_T"], frame.tangent, atol=1e-12)
    assert np.allclose(sets["j_K"], frame.normal, atol=1e-12)
    assert np.allclose(sets["j_r'"], -sets["j_r"])
    assert np.allclose(np.sum(sets["j_R"] * sets["j_e"], -1), 0.0)


def test_measured_hodograph_against_closed_form():
    r0, v0 = hodograph_state(1.0, 0.5, 0.0, 1.0)
    t = np.array([0.3, 1.1])
    g = measured_acceleration_hodograph(lambda tt: propagate_kepler(r0, v0, tt), t, 1e-3)
    from hodolib.hodograph.parameters import hodograph_parameters

    hp = hodograph_parameters(*propagate_kepler(r0, v0, t))
    frame = acceleration_hodograph_frame(hp.C, hp.R, hp.phi, hp.Psi)
    assert np.allclose(g["kappa"], frame.curvature, rtol=1e-7)
    assert np.allclose(g["theta_p"], hodograph_tangent_angle(hp.C, hp.R, hp.phi), atol=1e-8)


def test_state_from_point_round_trip_and_speed_ambiguity():
    for C, R, Psi, phi in ((1.0, 0.5, 0.3, 1.0), (0.8, 1.4, -1.0, -0.7), (1.2, 0.1, 2.0, 2.5)):
        f = acceleration_hodograph_frame(C, R, phi, Psi)
        back = state_from_hodograph_point(f.point, hodograph_tangent_angle(C, R, phi), f.curvature)
        assert np.allclose(back, (C, R, Psi, phi), atol=1e-10)
    with pytest.raises(ValueError, match="theta_p"):
        state_from_hodograph_point([1.0, 0.0], 0.0, 1.0)


def test_space_curve_frame_helix_and_errors():
    t = np.linspace(0.0, 3.0, 5)
    a, c = 2.0, 0.5
    d1 = np.stack([-a * np.sin(t), a * np.cos(t), c + 0 * t], -1)
    d2 = np.stack([-a * np.cos(t), -a * np.sin(t), 0 * t], -1)
    d3 = np.stack([a * np.sin(t), -a * np.cos(t), 0 * t], -1)
    f = space_curve_frame(d1, d2, d3)
    assert np.allclose(f.curvature, a / (a**2 + c**2))
    assert np.allclose(f.torsion, c / (a**2 + c**2))
    assert np.allclose(np.cross(f.tangent, f.normal), f.binormal)
    with pytest.raises(ValueError, match="d1"):
        space_curve_frame([1.0, 0.0], [0.0, 1.0], [0.0, 0.0])


def test_errors_name_the_value():
    with pytest.raises(ValueError, match="theta_p must lie"):
        unit_vector_sets(0.0, 1.6)
    with pytest.raises(ValueError, match="phi must satisfy"):
        acceleration_hodograph_frame(1.0, 2.0, 2.5)
