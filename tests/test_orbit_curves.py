"""The physical-orbit references of the configuration space against known geometry."""

import numpy as np
import pytest

from hodolib.busemann import configuration_space as cs
from hodolib.busemann import orbit_curves as oc
from hodolib.twobody import conics
from hodolib.twobody.integrator import integrate_two_body


def test_planar_state_and_elements_round_trip():
    p, e, argp, nu = 1.3, 0.4, 2.0, np.array([0.0, 1.0, 3.0])
    r, v = oc.planar_state(p, e, argp, nu)
    el = oc.orbit_elements(r, v)
    np.testing.assert_allclose(el, np.broadcast_to([p, e, argp], el.shape), rtol=1e-13)


def test_rotate():
    x = np.array([[1.0, 0.0], [0.0, 2.0]])
    np.testing.assert_allclose(oc.rotate(x, np.pi / 2), [[0.0, 1.0], [-2.0, 0.0]], atol=1e-15)


def test_angles_of_culps_notation_from_the_vectors():
    e, p = 0.6, 1.0 - 0.36
    nu = np.linspace(-3.0, 3.0, 13)
    r, v = conics.perifocal_state(p, e, nu)
    np.testing.assert_allclose(
        oc.flight_path_angle(r, v), conics.flight_path_angle(e, nu), atol=1e-14
    )
    focus = cs.orbit_point(r, v)[..., :2]
    delta = oc.angle_at_vacant_focus(focus, r)
    expected = np.mod(nu - 2 * conics.flight_path_angle(e, nu), 2 * np.pi)
    np.testing.assert_allclose(np.angle(np.exp(1j * (delta - expected))), 0.0, atol=1e-13)


def test_implicit_extremes_decide_crossing_and_nesting():
    circle = [[1.0, 0.0, 0.0]]
    low, high = oc.implicit_extremes(
        circle * 3, [[0.75, 0.5, 0.0], [3.0, 0.1, 1.0], [0.2, 0.1, 0.0]]
    )
    assert low[0] < 0 < high[0]  # crossing
    assert high[1] < 0  # the unit circle lies inside the larger orbit
    assert low[2] > 0  # and outside the small one
    # along the circle the implicit function of a tangent orbit touches zero
    r, v = oc.planar_state(1.0, 0.0, 0.0, 0.0)
    tangent = oc.orbit_elements(r, 1.1 * v)
    low_t, _ = oc.implicit_extremes(tangent[None], circle)
    assert abs(low_t[0]) < 1e-13


def test_fitted_focus_of_an_integrated_orbit():
    r0, v0 = np.array([1.2, 0.5]), np.array([-0.3, 0.8])
    t = np.linspace(0.0, 6.0, 400)
    x, _ = integrate_two_body(r0, v0, t)
    np.testing.assert_allclose(oc.fitted_focus(x), cs.orbit_point(r0, v0), atol=1e-9)


def test_bad_input_raises():
    with pytest.raises(ValueError, match="n >= 4"):
        oc.fitted_focus(np.zeros((3, 2)))
    with pytest.raises(ValueError, match="shape"):
        oc.rotate([1.0, 0.0, 0.0], 0.1)
