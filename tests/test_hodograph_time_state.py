"""Time state space (hodolib.hodograph.time_state) against integration and Kepler."""

import numpy as np
import pytest

from hodolib.hodograph.loci import time_since_periapsis
from hodolib.hodograph.parameters import hodograph_state
from hodolib.hodograph.time_laws import polar_slope
from hodolib.hodograph.time_state import (
    hodograph_from_apsidal_slopes,
    hodograph_from_time_locus,
    intercept_time_gap,
    isochrone_position,
    orbit_crossings,
    passage_time,
    perimetric_arc_length,
    perimetric_time_curve,
)
from hodolib.twobody.integrator import integrate_two_body


@pytest.mark.parametrize("C, R", [(1.0, 0.0), (1.0, 0.5), (1.2, 0.95), (1.0, 1.5)])
def test_polar_slope_is_dt_dphi_of_an_integrated_orbit(C, R):
    r0, v0 = hodograph_state(C, R, 0.0, 0.0)
    t = np.linspace(0.0, 1.0, 21)
    r, v = integrate_two_body(r0, v0, t)
    phi = np.arctan2(r[:, 1], r[:, 0])
    nudot = (r[:, 0] * v[:, 1] - r[:, 1] * v[:, 0]) / np.sum(r * r, 1)
    assert np.allclose(polar_slope(C, R, phi), 1.0 / nudot, rtol=1e-10)


def test_perimetric_curve_is_the_inverse_of_the_acceleration_hodograph():
    from hodolib.hodograph.acceleration import acceleration_hodograph_points
    from hodolib.numerics.plane_curves import invert_in_circle

    phi = np.linspace(-3.0, 3.0, 50)
    z = perimetric_time_curve(1.0, 0.5, phi, Psi=0.3)
    a = acceleration_hodograph_points(1.0, 0.5, phi, Psi=0.3)
    w = invert_in_circle(a, np.sqrt(1.0))
    assert np.allclose(np.stack([z.real, z.imag], -1), w, atol=1e-13)


def test_perimetric_time_and_perimeter():
    phi = np.linspace(0.0, 2 * np.pi, 4001)
    s, t = perimetric_arc_length(1.0, 0.5, phi)
    assert t[-1] == pytest.approx(2 * np.pi * (4 / 3) ** 1.5, rel=1e-10)
    assert s[-1] > 1.05 * t[-1]
    s0, t0 = perimetric_arc_length(1.0, 0.0, phi)
    assert np.allclose(s0, t0, atol=1e-12)
    with pytest.raises(ValueError, match="increasing"):
        perimetric_arc_length(1.0, 0.5, phi[::-1])


@pytest.mark.parametrize("C, R", [(1.0, 0.5), (0.8, 0.01), (1.3, 0.9)])
def test_apsidal_slopes_and_time_locus_give_back_the_orbit(C, R):
    fp, fa = polar_slope(C, R, 0.0), polar_slope(C, R, np.pi)
    assert np.allclose(hodograph_from_apsidal_slopes(fp, fa), (C, R), rtol=1e-12)
    phi = np.linspace(-2.0, 2 * np.pi, 600)
    got = hodograph_from_time_locus(phi - 0.4, time_since_periapsis(C, R, phi) + 7.0)
    assert np.allclose(got, (C, R, -0.4), atol=1e-6)


def test_time_locus_errors():
    with pytest.raises(ValueError, match="n >= 8"):
        hodograph_from_time_locus([0.0, 1.0], [0.0, 1.0])
    with pytest.raises(ValueError, match="f_apogee"):
        hodograph_from_apsidal_slopes(2.0, 1.0)


def test_crossings_intercept_and_isochrone_against_integration():
    o1 = (1.0, 0.0, 0.0, 0.0)
    o2 = (0.9, 0.4, np.radians(30.0))
    nus = orbit_crossings(*o1[:3], *o2)
    for nu in nus:
        r1 = 1.0 / (1.0 * (1.0 + 0.0))
        r2 = 1.0 / (0.9 * (0.9 + 0.4 * np.cos(nu - o2[2])))
        assert r1 == pytest.approx(r2, rel=1e-12)
    # choose spacecraft 2's periapsis time so that both reach the first crossing together
    t_end = passage_time(*o1, nus[0], revolution=1)
    tp2 = t_end - passage_time(*o2, 0.0, nus[0])
    assert abs(intercept_time_gap(o1, (*o2, tp2), nus[0], revolutions=(1, 0))) < 1e-12
    # integrate both from t = 0 to the crossing time: they meet
    pos = []
    for C, R, Psi, tp in (o1, (*o2, tp2)):
        start = isochrone_position(C, R, Psi, tp, 0.0)
        rp, vp = hodograph_state(C, R, Psi, np.arctan2(start[1], start[0]) - Psi)
        pos.append(integrate_two_body(rp, vp, [0.0, t_end])[0][-1])
    assert np.allclose(pos[0], pos[1], atol=1e-9)
    with pytest.raises(ValueError, match="do not cross"):
        orbit_crossings(1.0, 0.0, 0.0, 2.0, 0.1, 0.0)
