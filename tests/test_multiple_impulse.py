"""Culp's multiple-impulse construction (II.g) against independent computations."""

import re

import numpy as np
import pytest

from hodolib.busemann import configuration_space, orbit_variation, transfers
from hodolib.busemann import multiple_impulse as mi
from hodolib.busemann import necessary_condition as nc
from hodolib.twobody import conics

E_SET = [1e-6, 0.05, 0.3, 0.6, 0.9, 0.99]


@pytest.mark.parametrize("e", E_SET)
@pytest.mark.parametrize("ell", [1.0, 3.7])
def test_minimum_escape_impulse_is_the_brute_force_minimum(e, ell):
    """Eq. (53) against a search over every position and direction (grid, Nelder-Mead and
    Newton's method on the gradient, from state vectors)."""
    searched, _, _ = transfers.searched_escape_impulse(0.5 * ell * (1.0 - e * e), e)
    assert mi.minimum_escape_impulse(e, ell) == pytest.approx(searched, abs=1e-9)


def test_minimum_escape_impulse_matches_configuration_space():
    e = np.array(E_SET)
    point = configuration_space.orbit_point_from_elements(2.5, e, 0.3)
    np.testing.assert_allclose(
        mi.minimum_escape_impulse(e, 2.5, length_unit=0.4),
        configuration_space.minimum_escape_impulse(point) * np.sqrt(0.4),
        rtol=1e-13,
    )


def test_lip_margin_agrees_with_the_necessary_condition():
    theta = np.radians(np.linspace(-179.0, 179.0, 37))
    psi = np.radians(np.linspace(-179.5, 179.5, 72))
    th, ps = np.meshgrid(theta, psi, indexing="ij")
    for e in (0.2, 0.6):
        m, _ = mi.lip_margin(e, th, ps)
        inside = nc.satisfies_necessary_condition(e, th, ps)
        clear = np.abs(m) > 1e-9
        assert np.array_equal((m > 0)[clear], inside[clear])
        assert inside.any()


def test_lip_margin_of_many_orbits_at_once_is_that_of_each():
    """The margin over an array of eccentricities (one search grid per orbit) equals the
    margins computed one orbit at a time."""
    e = np.array([0.2, 0.523, 0.6, 0.6, 0.93])
    theta = np.radians([40.0, -80.0, 150.0, 150.0, 120.0])
    psi = np.radians([3.0, -8.0, 10.0, -170.0, 20.0])
    m, edge = mi.lip_margin(e, theta, psi)
    for k in range(e.size):
        mk, ek = mi.lip_margin(float(e[k]), theta[k], psi[k])
        assert (m[k] == mk or (np.isinf(m[k]) and np.isinf(mk))) and edge[k] == ek
    assert np.isinf(m[-1]) and np.isfinite(m[:-1]).all()


def test_partner_is_a_bitangent_endpoint():
    """Both endpoints have one tangent plane (c1 = -c1', c2 = c2', c3 = -c3' for a mantle
    bitangent by eq. (30)), and the partner lies on an edge of its own lip."""
    e = 0.523
    for theta_deg in (40.0, 80.0, 130.0, -80.0):
        theta = np.radians(theta_deg)
        b = nc.necessary_condition_bounds(e, theta)
        psi = float(b.psi_star_mantle if theta > 0 else b.psi_star_top)
        c = mi.bitangent_partner(e, theta, psi, "mantle")
        m, edge = mi.lip_margin(e, c.theta, c.psi_star)
        assert abs(m) < 1e-8 and edge == "mantle"
        back = mi.bitangent_partner(e, c.theta, c.psi_star, "mantle")
        assert back.theta == pytest.approx(theta, abs=1e-6)
        assert back.psi_star == pytest.approx(psi, abs=1e-6)
        g1 = conics.flight_path_angle(e, theta)
        g2 = conics.flight_path_angle(e, c.theta)
        d1 = np.mod(theta - 2 * g1, 2 * np.pi)
        d2 = np.mod(c.theta - 2 * g2, 2 * np.pi)
        t1 = nc.tangent_plane_coordinates(e, d1, psi - g1)
        t2 = nc.tangent_plane_coordinates(e, d2, c.psi_star - g2)
        np.testing.assert_allclose(t1, t2, atol=1e-6 * np.abs(t1).max())


def test_exact_arc_end_matches_integration_and_a_fine_scan():
    arc = mi.follow_impulse(0.6, 1.0, np.radians(150.0), np.radians(10.0))
    ode = orbit_variation.integrate_impulse(
        0.6, 1.0, np.radians(150.0), np.radians(10.0), arc.u[-1]
    )
    assert float(ode.e) == pytest.approx(arc.e[-1], abs=1e-10)
    assert float(ode.ell) == pytest.approx(arc.ell[-1], abs=1e-10)
    m_end, _ = mi.lip_margin(float(arc.e[-1]), arc.theta[-1], arc.psi_star)
    assert abs(m_end) < 1e-9
    # A scan of the margin every .01 in u: the end lies in the first interval that leaves.
    u = np.arange(0.01, 0.6, 0.01)
    s = orbit_variation.impulse_exact(0.6, 1.0, np.radians(150.0), np.radians(10.0), u)
    m, _ = mi.lip_margin(s.e, s.theta, np.radians(10.0))
    k = int(np.argmax(m < 0))
    assert u[k - 1] <= arc.u[-1] <= u[k]


def test_euler_arc_converges_to_the_exact_arc_at_first_order():
    args = (0.6, 1.0, np.radians(150.0), np.radians(10.0))
    exact = mi.follow_impulse(*args)
    ends = [mi.follow_impulse(*args, method="euler", step=h) for h in (2e-3, 1e-3, 5e-4)]
    err = np.array([abs(a.ell[-1] - exact.ell[-1]) for a in ends])
    ratio = err[:-1] / err[1:]
    assert np.all((ratio > 1.6) & (ratio < 2.5))


def test_tangential_impulse_at_an_apse_stays_on_the_lip_until_escape():
    for theta in (0.0, np.pi):
        arc = mi.follow_impulse(0.4, 1.0, theta, 0.0, samples=11)
        assert arc.end == "escape"
        low, high = orbit_variation.admissible_impulse(0.4, 1.0, theta, 0.0)
        assert arc.u[-1] == pytest.approx(float(high), rel=1e-8)


def test_sample_maneuver_overtaking_point_balances_the_costs():
    m = mi.multiple_impulse_maneuver(0.6, 1.0, np.radians(150.0), np.radians(10.0))
    k, u, e, ell, theta, beta = m.overtaken
    spent = m.arcs[0].u[-1] + u
    assert spent == pytest.approx(
        mi.minimum_escape_impulse(0.6, 1.0) + mi.minimum_escape_impulse(e, ell), abs=1e-9
    )
    # Before c the generated maneuver is the cheaper one at every sample.
    before = np.concatenate([m.cost[0], m.cost[1][m.arcs[1].u < u]])
    four = np.concatenate([m.four_impulse[0], m.four_impulse[1][m.arcs[1].u < u]])
    assert np.all(before < four)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(e0=1.0), "e0 must lie in (0, 1)"),
        (dict(e0=0.0), "e0 must lie in (0, 1)"),
        (dict(psi_star=3.5), "psi_star must lie in [-3.14159, 3.14159]"),
        (dict(psi_star=np.radians(30.0)), "not on the convex portion"),
        (dict(ell0=-1.0), "ell0 must lie in (0, inf]"),
        (dict(max_impulses=0), "max_impulses must be an integer >= 1"),
    ],
)
def test_bad_input_raises(kwargs, message):
    args = dict(e0=0.6, ell0=1.0, theta0=np.radians(150.0), psi_star=np.radians(10.0))
    args.update(kwargs)
    extra = {"max_impulses": args.pop("max_impulses")} if "max_impulses" in args else {}
    with pytest.raises(ValueError, match=re.escape(message)):
        mi.multiple_impulse_maneuver(
            args["e0"], args["ell0"], args["theta0"], args["psi_star"], **extra
        )


def test_bitangent_partner_rejects_a_wrong_edge():
    with pytest.raises(ValueError, match="does not bound the upper body"):
        mi.bitangent_partner(0.5, 1.0, 0.1, "bottom")
    with pytest.raises(ValueError, match="edge must be"):
        mi.bitangent_partner(0.5, 1.0, 0.1, "side")
