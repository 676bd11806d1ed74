"""The families of orbits of Altman's Section 7: conversions, predicates, contours."""

import numpy as np
import pytest

from hodolib.hodograph.families import (
    CONSTRAINTS,
    apsidal_distances,
    axis_crossings,
    conic_family,
    constant_radius_speed,
    constant_speed_radius,
    constraint_residual,
    contour_anomalies,
    hodograph_family,
    hodograph_to_semi_major,
    polar_hodograph_turned,
    semi_major_to_hodograph,
    tangent_points,
)
from hodolib.hodograph.parameters import hodograph_state
from hodolib.hodograph.velocity import inertial_hodograph_circle, polar_hodograph_circle


@pytest.mark.parametrize("a, e", [(1.0, 0.0), (4 / 3, 0.5), (2.0, 0.99), (-1.0, 1.5)])
def test_conversions_round_trip(a, e):
    C, R = semi_major_to_hodograph(a, e, mu=2.0)
    e2, a2, n2, p2 = hodograph_to_semi_major(C, R, mu=2.0)
    assert np.isclose(e2, e) and np.isclose(a2, a)
    assert np.isclose(n2, np.sqrt(2.0 / abs(a) ** 3))
    assert np.isclose(p2, a * (1 - e**2))


def test_conversion_refuses_no_conic():
    with pytest.raises(ValueError, match="a \\(1 - e\\*\\*2\\) must be > 0"):
        semi_major_to_hodograph(1.0, 1.5)
    with pytest.raises(ValueError, match="R must differ from C"):
        hodograph_to_semi_major(1.0, 1.0)


def planes(C, R, Psi):
    ci, ri = inertial_hodograph_circle(C, R, 0.0 * Psi)
    cp, rp = polar_hodograph_circle(C, R)
    ct, rt = polar_hodograph_turned(C, R, Psi)
    ci_t, ri_t = inertial_hodograph_circle(C, R, Psi)
    return {
        "inertial": (ci, ri),
        "polar": (cp, rp),
        "polar turned": (ct, rt),
        "inertial turned": (ci_t, ri_t),
    }


FAMILY = {
    ("7-1", "a"): conic_family("e", [0.1, 0.3, 0.6], a=1.0),
    ("7-1", "b"): conic_family("a", [0.7, 1.0, 1.5], e=0.4),
    ("7-1", "c"): conic_family("Psi", [0.0, 1.0, 2.5], a=1.0, e=0.4),
    ("7-2", "a"): conic_family("e", [1.2, 1.5, 2.0], a=-1.0),
    ("7-2", "b"): conic_family("a", [-0.6, -1.0, -1.6], e=1.5),
    ("7-2", "c"): conic_family("Psi", [0.0, 1.0, 2.5], a=-1.0, e=1.5),
    ("7-3", "a"): hodograph_family("R", [0.2, 0.6, 1.3], C=1.0),
    ("7-3", "b"): hodograph_family("C", [0.6, 1.0, 1.4], R=0.5),
    ("7-3", "c"): hodograph_family("Psi", [0.0, 1.0, 2.5], C=1.0, R=0.5),
}


@pytest.mark.parametrize("cell", [c for c in CONSTRAINTS if c != ("7-2", "b", "inertial")])
def test_every_cell_holds_on_its_family(cell):
    table, row, plane = cell
    C, R, Psi = FAMILY[(table, row)]
    key = "inertial turned" if (plane == "inertial" and row == "c") else plane
    centre, radius = planes(C, R, Psi)[key]
    res = constraint_residual(cell, centre, radius, ratio=float(np.median(R / C)))
    assert res and max(res.values()) < 1e-12


def test_a_cell_fails_on_another_family():
    C, R, Psi = FAMILY[("7-1", "b")]  # fixed e, not fixed a
    centre, radius = inertial_hodograph_circle(C, R, Psi)
    res = constraint_residual(("7-1", "a", "inertial"), centre, radius)
    assert max(res.values()) > 1e-3


def test_hyperbolic_common_tangents_have_the_asymptotes_slope():
    C, R, Psi = FAMILY[("7-2", "b")]
    centre, radius = inertial_hodograph_circle(C, R, Psi)
    touch = tangent_points(centre, radius)
    assert np.allclose(np.abs(touch[..., 1] / touch[..., 0]), np.sqrt(1.5**2 - 1))


def test_class_is_checked():
    C, R, Psi = FAMILY[("7-1", "a")]
    centre, radius = inertial_hodograph_circle(C, R, Psi)
    with pytest.raises(ValueError, match="Table 7-2 is for hyperbolic orbits"):
        constraint_residual(("7-2", "a", "inertial"), centre, radius)
    with pytest.raises(ValueError, match="names a slope"):
        constraint_residual(("7-1", "b", "inertial"), centre, radius)
    with pytest.raises(ValueError, match="cell must be a key"):
        constraint_residual(("7-9", "a", "inertial"), centre, radius)


def test_circle_constructions():
    assert np.allclose(axis_crossings([[0.0, 0.5]], [1.0], 0), [[-np.sqrt(0.75), np.sqrt(0.75)]])
    inner, outer = apsidal_distances([[0.0, 1.5]], [1.0])
    assert np.allclose([inner, outer], [[0.5], [2.5]])
    p = tangent_points([3.0, 4.0], 3.0)
    assert np.allclose(np.hypot(*p.T), 4.0)
    assert np.allclose(np.sum((p - [3.0, 4.0]) * p, -1), 0.0)  # radius perpendicular to tangent


@pytest.mark.parametrize("C, R", [(1.0, 0.5), (1.0, 1.5), (0.8, 0.1)])
def test_contours_match_the_orbit(C, R):
    phi = np.linspace(-1.5, 1.5, 7)
    r, v = hodograph_state(C, R, 0.0, phi)
    rn, speed = np.hypot(*r.T), np.hypot(*v.T)
    assert np.allclose(constant_radius_speed(C, R, rn), speed)
    assert np.allclose(constant_speed_radius(C, R, speed), rn)
    assert np.allclose(np.abs(contour_anomalies(C, R, rn)[:, 1]), np.abs(phi))


def test_contours_refuse_what_the_orbit_never_reaches():
    with pytest.raises(ValueError, match="r must lie in"):
        constant_radius_speed(1.0, 0.5, 0.5)
    with pytest.raises(ValueError, match="V must lie in"):
        constant_speed_radius(1.0, 0.5, 0.4)
    with pytest.raises(ValueError, match="R must be > 0"):
        contour_anomalies(1.0, 0.0, 1.0)


def test_families_vectorised_fast():
    import time

    r = np.linspace(0.7, 1.9, 10**6)
    start = time.perf_counter()
    constant_radius_speed(1.0, 0.5, r)
    contour_anomalies(1.0, 0.5, r)
    assert time.perf_counter() - start < 1.5
