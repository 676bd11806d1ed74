"""Bitangents of the metric body against independent constructions."""

import numpy as np
import pytest
from scipy.optimize import linprog

from hodolib.busemann import bitangent as bt
from hodolib.busemann import metric_body as mb

ELL = 2.0


@pytest.fixture(scope="module")
def bodies():
    return {
        (e, n): mb.convex_portion(e, ELL, delta=n, psi=n) for e in (0.3, 0.9) for n in (180, 360)
    }


CASES = [(0.3, 30, 60), (0.3, 250, 20), (0.9, 120, 120), (0.9, 30, 60)]


@pytest.mark.parametrize("e, d_deg, p_deg", CASES)
def test_bitangent_passes_its_certificate(bodies, e, d_deg, p_deg):
    """Tangent at both ends (closed-form normals), on the point equation, both ends on the
    true hull (support function), and the sampled hull inside it by no more than its
    sampling error."""
    body = bodies[e, 360]
    p = mb.metric_body_surface(e, ELL, np.radians(d_deg), np.radians(p_deg))
    b = bt.bitangent_through(e, ELL, body, p)
    c = bt.certify_bitangent(e, ELL, body, p, b)
    assert 0.0 < b.lam < 1.0 and b.s > 1.0
    assert c.tangency.max() < 1e-2 * c.floor
    assert c.point_residual < 1e-2 * c.floor
    assert c.support_gap.max() < 1e-2 * c.support_bound
    assert 0.0 <= c.hull_gap < 0.1 * c.hull_bound


@pytest.mark.parametrize("e, d_deg, p_deg", CASES)
def test_bitangent_does_not_depend_on_the_start(bodies, e, d_deg, p_deg):
    """Hulls of 180 and 360 samples start SLSQP from different facets and send it along
    different paths; polished, both give one bitangent."""
    p = mb.metric_body_surface(e, ELL, np.radians(d_deg), np.radians(p_deg))
    coarse = bt.bitangent_through(e, ELL, bodies[e, 180], p)
    fine = bt.bitangent_through(e, ELL, bodies[e, 360], p)
    wrap = lambda a: np.angle(np.exp(1j * a))  # noqa: E731
    np.testing.assert_allclose(wrap(coarse.delta - fine.delta), 0.0, atol=1e-10)
    np.testing.assert_allclose(wrap(coarse.psi - fine.psi), 0.0, atol=1e-10)
    assert coarse.s == pytest.approx(fine.s, rel=1e-13)
    assert coarse.lam == pytest.approx(fine.lam, abs=1e-10)


def test_split_is_what_linear_programming_finds(bodies):
    """The cheapest combination of sampled impulses that reaches p (a linear program that
    knows nothing of hulls or tangency) costs at least the bitangent split, which uses the
    continuous body, and at most the sampled hull's sampling error more."""
    e = 0.3
    body = bodies[e, 180]
    samples = body.points.reshape(-1, 3)
    for d_deg, p_deg in [(60, 90), (200, 90)]:
        p = mb.metric_body_surface(e, ELL, np.radians(d_deg), np.radians(p_deg))
        b = bt.bitangent_through(e, ELL, body, p)
        c = bt.certify_bitangent(e, ELL, body, p, b)
        lp = linprog(np.ones(len(samples)), A_eq=samples.T, b_eq=p, bounds=(0, None))
        assert lp.status == 0
        assert 1.0 / b.s <= lp.fun * (1.0 + 1e-9)
        assert lp.fun - 1.0 / b.s < c.hull_bound / b.s


def test_ray_exit_lands_on_the_hull_surface(bodies):
    body = bodies[0.9, 180]
    u = np.random.default_rng(3).normal(size=(50, 3))
    facet, s = bt.ray_exit(body, u)
    assert facet.shape == s.shape == (50,) and np.all(s > 0)
    depth = mb.hull_depth(body, s[:, None] * u)
    np.testing.assert_allclose(depth, 0.0, atol=1e-12 * body.size)
    planes = body.hull.equations[facet]
    np.testing.assert_allclose(np.sum(planes[:, :3] * s[:, None] * u, axis=1), -planes[:, 3])


def test_bad_input_raises(bodies):
    body = bodies[0.3, 180]
    p = mb.metric_body_surface(0.3, ELL, 1.0, 1.5)
    with pytest.raises(ValueError, match="must lie in"):
        bt.bitangent_through(1.0, ELL, body, p)
    with pytest.raises(ValueError, match="shape"):
        bt.bitangent_through(0.3, ELL, body, p[:2])
    with pytest.raises(ValueError, match="must not vanish"):
        bt.ray_exit(body, [0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="shape"):
        bt.bitangent_conditions(0.3, ELL, p, [0.0] * 5)
